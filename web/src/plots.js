// Plotly figures with the same behaviour everywhere: zoom, values on hover, and export as
// PNG (camera button) or SVG (the extra button), named after the run and the figure.
import Plotly from './plotly_partial.js';

export const figures = {};
let runName = 'gouge';
export function setRunName(name) { runName = name || 'gouge'; }

const svgIcon = {
  width: 1000, height: 1000,
  path: 'M100 100h800v800h-800z M200 650l200-250 150 180 100-120 150 190z',
};

export function plot(id, traces, layout, figureName) {
  const div = document.getElementById(id);
  if (!div) return null;
  const filename = `${runName}-${figureName || id.replace(/^fig-/, '')}`;
  const config = {
    responsive: true,
    displaylogo: false,
    toImageButtonOptions: { format: 'png', filename, scale: 2 },
    modeBarButtonsToAdd: [{
      name: 'Download plot as SVG',
      icon: svgIcon,
      click: (gd) => Plotly.downloadImage(gd, { format: 'svg', filename }),
    }],
  };
  const base = {
    margin: { l: 64, r: 24, t: 36, b: 48 },
    hovermode: 'closest',
    legend: { orientation: 'h', y: -0.16 },
    font: { family: 'system-ui, sans-serif', size: 12 },
  };
  const full = { ...base, ...layout };
  // Long tick labels push the axis title outwards instead of running into it.
  for (const [key, axis] of Object.entries(full)) {
    if (/^[xy]axis\d*$/.test(key) && axis.automargin === undefined) full[key] = { automargin: true, ...axis };
  }
  Plotly.react(div, traces, full, config);
  figures[id] = div;
  return div;
}

// A value axis whose every tick label is the tick's value. Log only where the positive values
// span at least a decade: over less, a log axis has ticks such as 20, 30, 40 labelled by their
// first digit ("2 3 4") or labels too long for the margin. Within 0.01 .. 10 000 the ticks are
// 1, 2, 5, 10, 20, ... written out in full; beyond, powers of ten only, written as such.
export function logAxisIfWide(values, props = {}) {
  const positive = (values || []).filter((v) => Number.isFinite(v) && v > 0);
  const lo = Math.min(...positive), hi = Math.max(...positive);
  if (positive.length === 0 || hi < 10 * lo) return { type: 'linear', ...props };
  if (lo < 1e-2 || hi > 1e4) return { type: 'log', tickmode: 'linear', dtick: 1, exponentformat: 'power', ...props };
  return { type: 'log', tickmode: 'linear', dtick: 'D2', minorloglabels: 'complete', exponentformat: 'none', ...props };
}

// A y axis drawn over another one, on the right: its own ticks at round values of its own
// range (plotly's default for an overlaying axis puts them at the other axis' tick positions,
// i.e. at odd values) and no grid of its own.
export function rightAxis(props) {
  return { overlaying: 'y', side: 'right', tickmode: 'auto', showgrid: false, ...props };
}

export function missing(id, message) {
  const div = document.getElementById(id);
  if (!div) return;
  if (div.data) Plotly.purge(div);
  div.innerHTML = '';
  div.classList.add('missing');
  div.style.height = 'auto';
  div.textContent = message;
  delete figures[id];
}

export { Plotly };

// A figure as a data URL, 'png' or 'svg' (what the mode-bar buttons download).
export function toImage(id, format) {
  return Plotly.toImage(figures[id], { format, scale: format === 'png' ? 2 : 1 });
}
