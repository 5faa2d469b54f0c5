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

// The height of plotly's mode bar (its buttons, top right of every figure) with its margin.
const MODEBAR_PX = 32;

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
  // The title below the mode bar, which sits over the figure's top right corner: on a half-width
  // figure a centred title ran under its buttons. The top margin grows by the bar's height.
  if (full.title) {
    const title = typeof full.title === 'string' ? { text: full.title } : full.title;
    full.title = { yref: 'container', y: 1, yanchor: 'top', pad: { t: MODEBAR_PX }, ...title };
    full.margin = { ...full.margin, t: (full.margin.t || 0) + MODEBAR_PX };
  }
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

// Values on a linear axis far from 1 (an inertial number of 1.000-1.008e-3 gave tick labels
// such as 0.001008): {values, suffix}, the values in units of a power of ten and the unit as
// text for the axis title (" (×10⁻³)"); as they are where a log axis will show them (a decade or
// more) or where they are near 1.
export function powerScaled(values) {
  const finite = (values || []).filter((v) => Number.isFinite(v));
  const positive = finite.filter((v) => v > 0);
  const top = Math.max(0, ...finite.map(Math.abs));
  const wide = positive.length > 0 && Math.max(...positive) >= 10 * Math.min(...positive);
  if (!(top > 0) || wide || (top >= 1e-2 && top < 1e4)) return { values, suffix: '' };
  const p = Math.floor(Math.log10(top));
  const sup = String(p).replace('-', '⁻').replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[+d]);
  return { values: values.map((v) => (Number.isFinite(v) ? v / 10 ** p : v)), suffix: ` (×10${sup})` };
}

// Strain as grey, dark to light (as the paper's Fig. 5 and the roses): never white, the
// page's background.
export const STRAIN_GREYS = [[0, 'rgb(30,30,30)'], [1, 'rgb(220,220,220)']];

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
