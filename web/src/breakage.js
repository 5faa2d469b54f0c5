// The section of a run of breakable grains (docs/report.md, "Breakable grains"): bonds broken and
// the fractal dimension D against strain beside friction, the fragment sizes N(>=d) at a few
// strains with their fitted power laws, and the percolation measures at each network level.
// A run without bonds has no data.breakage: the section stays hidden.
import { plot, logAxisIfWide, rightAxis } from './plots.js';

const LEVEL_COLOURS = { contacts: '#1b1f24', particles: '#3b7ddd', fragments: '#e6372e' };

function drawBreakageStrain(b, ts) {
  const traces = [];
  if (ts && ts.rows) {
    traces.push({ x: ts.shear_strain, y: ts.friction, name: 'friction', type: 'scatter', mode: 'lines',
      yaxis: 'y', line: { color: '#1b1f24', width: 1 }, hovertemplate: 'γ=%{x:.4g}: μ=%{y:.4g}<extra></extra>' });
    if (ts.intact_bonds) {
      const all = ts.intact_bonds.map((v, k) => v + ts.broken_bonds_tension[k] + ts.broken_bonds_shear[k]);
      const share = (col) => col.map((v, k) => (all[k] > 0 ? (100 * v) / all[k] : null));
      const broken = ts.broken_bonds_tension.map((v, k) => v + ts.broken_bonds_shear[k]);
      for (const [name, y, dash] of [['broken bonds: all', share(broken), 'solid'],
        ['in tension', share(ts.broken_bonds_tension), 'dash'], ['in shear', share(ts.broken_bonds_shear), 'dot']])
        traces.push({ x: ts.shear_strain, y, name, type: 'scatter', mode: 'lines', yaxis: 'y2',
          line: { color: '#b3261e', dash, width: 1.2 }, hovertemplate: `γ=%{x:.4g}: %{y:.3g} %<extra>${name}</extra>` });
    }
  }
  const f = b.fragments;
  if (f) {
    traces.push({ x: f.shear_strain, y: f.D, name: 'D (max. likelihood)', type: 'scatter', mode: 'lines+markers',
      yaxis: 'y3', line: { color: '#3fae5a' }, error_y: { type: 'data', array: f.D_error, visible: true, thickness: 1 },
      hovertemplate: 'γ=%{x:.4g}: D=%{y:.3g}<extra></extra>' });
    traces.push({ x: f.shear_strain, y: f.D_lsq, name: 'D (least squares)', type: 'scatter', mode: 'markers',
      yaxis: 'y3', marker: { color: '#3fae5a', symbol: 'square-open' }, hovertemplate: 'γ=%{x:.4g}: D_lsq=%{y:.3g}<extra></extra>' });
  }
  plot('fig-breakage-strain', traces, {
    title: { text: 'Friction, bonds broken and the fractal dimension D against shear strain' },
    xaxis: { title: { text: 'engineering shear strain' }, anchor: 'y3' },
    yaxis: { title: { text: 'friction τ/σ' }, domain: [0.7, 1] },
    yaxis2: { title: { text: 'bonds broken (%)' }, domain: [0.37, 0.63] },
    yaxis3: { title: { text: 'D of N(>d) ~ d^-D' }, domain: [0, 0.3] },
  }, 'breakage-strain');
}

function drawSizeDistribution(b) {
  const traces = [];
  (b.sizes || []).forEach((s, k) => {
    const d = s.diameter_um;
    const colour = `hsl(${(k * 360) / Math.max(1, b.sizes.length)}, 60%, 40%)`;
    // N(>=d): every fragment at least d across (equal diameters all count).
    const n = d.map((v) => d.filter((w) => w >= v).length);
    traces.push({ x: d, y: n, name: `γ = ${Number(s.shear_strain).toPrecision(3)}`, type: 'scatter', mode: 'lines+markers',
      marker: { size: 3, color: colour }, line: { color: colour, width: 1 },
      hovertemplate: 'd=%{x:.3g} µm: N=%{y}<extra></extra>' });
    if (Number.isFinite(s.D) && Number.isFinite(s.x_min_um) && s.n_tail > 0) {
      const top = Math.max(...d);
      const xs = Array.from({ length: 30 }, (_, i) => s.x_min_um * (top / s.x_min_um) ** (i / 29));
      traces.push({ x: xs, y: xs.map((x) => s.n_tail * (x / s.x_min_um) ** -s.D), name: `fit D = ${s.D.toFixed(2)}`,
        type: 'scatter', mode: 'lines', line: { color: colour, dash: 'dash', width: 1 },
        hovertemplate: 'd=%{x:.3g} µm: fit %{y:.3g}<extra></extra>' });
    }
  });
  const all = (b.sizes || []).flatMap((s) => s.diameter_um);
  plot('fig-size-distribution', traces, {
    title: { text: 'Fragment sizes N(≥d) with the fitted power law' },
    xaxis: logAxisIfWide(all, { type: 'log', title: { text: 'fragment diameter d (µm)' } }),
    yaxis: { type: 'log', title: { text: 'N(≥d) (fragments)' } },
  }, 'size-distribution');
}

function drawNetworkLevels(b) {
  const traces = [];
  const particles = [];
  const names = Object.keys(b.levels || {});
  const order = ['contacts', 'particles', 'fragments'].filter((n) => names.includes(n))
    .concat(names.filter((n) => !LEVEL_COLOURS[n]));
  for (const name of order) {
    const s = b.levels[name];
    const colour = LEVEL_COLOURS[name] || '#888';
    traces.push({ x: s.shear_strain, y: s.F_c_rel, name: `F_c/F_max: ${name}`, type: 'scatter', mode: 'lines+markers',
      yaxis: 'y', line: { color: colour }, hovertemplate: `γ=%{x:.4g}: F_c/F_max=%{y:.3g}<extra>${name}</extra>` });
    traces.push({ x: s.shear_strain, y: s.K_plus_1_particles, name: `K+1 (particles): ${name}`, type: 'scatter',
      mode: 'lines+markers', yaxis: 'y2', line: { color: colour, dash: 'dot' }, marker: { symbol: 'square-open' },
      hovertemplate: `γ=%{x:.4g}: K+1=%{y} particles<extra>${name}</extra>` });
    particles.push(...s.K_plus_1_particles);
  }
  plot('fig-network-levels', traces, {
    title: { text: 'F_c/F_max and K+1 at each network level against shear strain' },
    xaxis: { title: { text: 'engineering shear strain' }, domain: [0, 0.9] },
    yaxis: { title: { text: 'F_c / F_max' } },
    yaxis2: rightAxis(logAxisIfWide(particles, { title: { text: 'K+1 (particles)' }, anchor: 'x' })),
  }, 'network-levels');
}

export function drawBreakage(data, ts) {
  const b = data.breakage;
  const section = document.getElementById('breakage');
  if (!b || !section) return;
  section.hidden = false;
  drawBreakageStrain(b, ts);
  if (b.sizes && b.sizes.length) drawSizeDistribution(b);
  else document.getElementById('fig-size-distribution').hidden = true;
  if (b.levels) drawNetworkLevels(b);
  else document.getElementById('fig-network-levels').hidden = true;
}
