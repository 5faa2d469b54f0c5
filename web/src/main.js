// The report page: reads the data block, draws every figure, and drives the 3D view.
import { readReportData, decodeNetwork, fmt } from './data.js';
import { plot, missing, figures, setRunName, toImage, logAxisIfWide, rightAxis, powerScaled, STRAIN_GREYS } from './plots.js';
import { renderTable } from './tables.js';
import { NetworkView, CLUSTER_COLOURS } from './network_view.js';
import { drawForceScale } from './force_scale.js';
import { clustersAt, percolationCurve } from './percolation.js';
import { drawBreakage } from './breakage.js';

const $ = (id) => document.getElementById(id);
const report = { figures, toImage, ready: false };
window.gougeReport = report;

const range = (n) => Array.from({ length: n }, (_, k) => k);
const MPA = 1e-6, MM = 1e3;

function greyScale(t) { // dark to light with strain, as the paper's Fig. 5
  const v = Math.round(30 + 190 * Math.min(Math.max(t, 0), 1));
  return `rgb(${v},${v},${v})`;
}

// --- Timeseries: shear rows only, as columns ---------------------------------------------
function shearSeries(data) {
  const ts = data.timeseries;
  if (!ts) return null;
  const cols = ts.columns;
  const keep = range(ts.rows).filter((k) => !ts.stage || ts.stage[k] === 1);
  const out = {};
  for (const [name, values] of Object.entries(cols)) out[name] = keep.map((k) => values[k]);
  out.rows = keep.length;
  return out;
}

function drawMechanics(ts, win) {
  if (!ts || ts.rows === 0) { missing('fig-mechanics', 'No timeseries.csv rows in the shear stage.'); return; }
  const x = ts.shear_strain;
  const inertial = powerScaled(ts.inertial_number);
  const line = (y, name, axis, extra = {}) => ({ x, y, name, type: 'scatter', mode: 'lines',
    xaxis: 'x', yaxis: axis, hovertemplate: `%{y:.4g}<extra>${name}</extra>`, ...extra });
  const traces = [
    line(ts.friction_top, 'friction top', 'y', { line: { width: 1, color: '#3b7ddd' } }),
    line(ts.friction_bottom, 'friction bottom', 'y', { line: { width: 1, color: '#e8b523' } }),
    line(ts.friction, 'friction (mean)', 'y', { line: { width: 1.6, color: '#1b1f24' } }),
    line(ts.normal_stress_pa.map((v) => v * MPA), 'normal stress (MPa)', 'y2', { line: { color: '#b3261e' } }),
    line(ts.thickness_m.map((v) => v * MM), 'thickness (mm)', 'y3', { line: { color: '#3fae5a' } }),
    line(inertial.values, `inertial number${inertial.suffix}`, 'y4', { line: { color: '#9b59d0' } }),
  ];
  const band = win ? [{ type: 'rect', xref: 'x', yref: 'paper', x0: win[0], x1: win[1], y0: 0, y1: 1,
    fillcolor: 'rgba(179,38,30,0.08)', line: { color: 'rgba(179,38,30,0.8)', width: 1 } }] : [];
  plot('fig-mechanics', traces, {
    title: { text: 'Friction, normal stress, thickness and inertial number against shear strain' },
    xaxis: { title: { text: 'engineering shear strain' }, anchor: 'y4' },
    yaxis: { title: { text: 'friction τ/σ' }, domain: [0.76, 1] },
    yaxis2: { title: { text: 'σ_n (MPa)' }, domain: [0.51, 0.73] },
    yaxis3: { title: { text: 'thickness (mm)' }, domain: [0.26, 0.48] },
    // (the unit on a second line: one line is taller than the panel and ran into the next title)
    yaxis4: logAxisIfWide(inertial.values, { title: { text: `inertial number I${inertial.suffix ? `<br>${inertial.suffix.trim()}` : ''}` },
      domain: [0, 0.23] }),
    shapes: band,
  }, 'mechanics');
}

// --- Snapshots in the strain window -------------------------------------------------------
// The window's fields show 3 significant digits (0.5, not 0.500004: the last snapshot's strain);
// a field still showing the value the page put there stands for that value, unrounded, so
// that "whole run" keeps the last snapshot.
const WINDOW_DIGITS = 3;
function windowText(v) { return Number.isFinite(v) ? String(Number(v.toPrecision(WINDOW_DIGITS))) : ''; }
function inWindow(strain, win) { return strain >= win[0] && strain <= win[1]; }

function snapshotsIn(data, win) {
  const s = data.snapshots;
  if (!s) return [];
  return range(s.step.length).filter((k) => inWindow(s.shear_strain[k], win));
}

function roseTrace(values, binDeg, colour, name) {
  const theta = [], r = [];
  const bins = values.length;
  for (let half = 0; half < 2; half++) {
    for (let b = 0; b < bins; b++) {
      const t0 = half * 180 + b * binDeg;
      theta.push(t0, t0 + binDeg); r.push(values[b], values[b]);
    }
  }
  theta.push(theta[0]); r.push(r[0]);
  return { type: 'scatterpolar', mode: 'lines', theta, r, name, line: { color: colour, width: 1.2 },
    hovertemplate: `%{theta:.0f}°: %{r:.3g}<extra>${name}</extra>` };
}

// The radial axis of a rose: its labels along the direction (0-180 degrees) in which the
// outlines reach least far, and only on the rings beyond every outline there by more than half a
// label (the rings inside keep their circles, unlabelled), so that no label sits on the data.
function radialTicks(histograms, binDeg) {
  const bins = histograms[0].length;
  const reachAt = (b) => { // a bin and its neighbours: a label is wider than one bin
    let reach = 0;
    for (const h of histograms) for (const d of [-1, 0, 1]) reach = Math.max(reach, h[(b + d + bins) % bins]);
    return reach;
  };
  let best = 0;
  for (let b = 1; b < bins; b++) if (reachAt(b) < reachAt(best)) best = b;
  const top = Math.max(...histograms.flat());
  const step = niceStep(top / 4);
  const ticks = range(Math.floor(top / step) + 1).map((k) => k * step).filter((v) => v > 0);
  return { angle: (best + 0.5) * binDeg, tickangle: 0, range: [0, 1.05 * top], tickvals: ticks,
    ticktext: ticks.map((v) => (v > reachAt(best) + 0.12 * top ? fmt(v, 3) : '')) };
}

// 1, 2 or 5 times a power of ten, the nearest to `rough`.
function niceStep(rough) {
  if (!(rough > 0)) return 1;
  const p = 10 ** Math.floor(Math.log10(rough));
  return [1, 2, 5, 10].map((m) => m * p).reduce((a, b) => (Math.abs(Math.log(b / rough)) < Math.abs(Math.log(a / rough)) ? b : a));
}

function drawOrientations(data, idx, win) {
  const o = data.orientation;
  if (!o || idx.length === 0) {
    const msg = 'No snapshots with strong contacts in the strain window.';
    missing('fig-orientation-xz', msg); missing('fig-orientation-xy', msg); return;
  }
  const s = data.snapshots;
  const binDeg = 180 / o.bins;
  const span = win[1] - win[0] || 1;
  for (const [plane, id, label] of [['xz', 'fig-orientation-xz', 'x-z (side view)'],
    ['xy', 'fig-orientation-xy', 'x-y (top view)']]) {
    const traces = idx.map((k) => roseTrace(o[plane][k], binDeg, greyScale((s.shear_strain[k] - win[0]) / span),
      `γ=${fmt(s.shear_strain[k], 3)}`));
    plot(id, traces, {
      title: { text: `Strong-force orientations, ${label}` },
      margin: { l: 48, r: 48, t: 64, b: 32 }, // the title clear of the 90° label
      showlegend: false,
      polar: { angularaxis: { rotation: 0, direction: 'counterclockwise', dtick: 30 },
        radialaxis: radialTicks(idx.map((k) => o[plane][k]), binDeg) },
      annotations: [{ text: 'radius: F-weighted fraction', xref: 'paper', yref: 'paper', x: 0, y: 0,
        xanchor: 'left', yanchor: 'bottom', showarrow: false, font: { color: '#5b6470' } }],
    }, `orientation-${plane}`);
  }
  const angles = o.fabric_angle_deg;
  if (angles) {
    plot('fig-fabric-angle', [{
      x: idx.map((k) => s.shear_strain[k]), y: idx.map((k) => angles[k]), type: 'scatter',
      mode: 'lines+markers', name: 'principal direction (x-z)',
      hovertemplate: 'γ=%{x:.4g}: %{y:.1f}°<extra></extra>',
    }], {
      // gouge's angle (from +x, the top plate's motion); the paper's, seen with the top plate
      // moving left, is 180 degrees minus it (gouge figures draws that one).
      title: { text: 'Principal direction of the strong-force fabric in x-z, from +x (the top plate\'s motion); the paper\'s angle to shear is 180° − this' },
      xaxis: { title: { text: 'engineering shear strain' } },
      yaxis: { title: { text: 'angle from +x towards +z (°)' } },
    }, 'fabric-angle');
  }
}

function drawPercolationStrain(data, ts, idx, win) {
  const p = data.percolation;
  if (!p || p.step.length === 0) {
    const msg = 'No percolation results: run `gouge analyze RUN_DIR`, then `gouge report RUN_DIR` again.';
    missing('fig-percolation-strain', msg); missing('fig-k-vs-fc', msg); missing('fig-forces-strain', msg);
    return;
  }
  const pk = range(p.step.length).filter((k) => inWindow(p.shear_strain[k], win));
  const x = pk.map((k) => p.shear_strain[k]);
  // The in-run series ([analysis] every_steps): every sample as a line, the snapshots as
  // markers on top (drawn after), so that the two can be compared.
  const series = data.analysis_series;
  const sk = series ? range(series.step.length).filter((k) => inWindow(series.shear_strain[k], win)) : [];
  const withSeries = sk.length > 0;
  const every = withSeries && series.every_steps ? ` (every ${series.every_steps} steps)` : ' (in-run series)';
  const sx = sk.map((k) => series.shear_strain[k]);
  const mode = withSeries ? 'markers' : 'lines+markers';
  const traces = [];
  if (withSeries) {
    const seriesLine = (key, name, axis, line) => ({ x: sx, y: sk.map((k) => series[key][k]), name: `${name}${every}`,
      type: 'scatter', mode: 'lines', yaxis: axis, line: { width: 1, ...line },
      hovertemplate: `γ=%{x:.4g}: ${name}=%{y:.4g}<extra>${every.trim()}</extra>` });
    traces.push(seriesLine('k_plus_1', 'K+1', 'y', { color: '#e6372e' }));
    if (series.backbone.some((v) => v !== null)) {
      traces.push(seriesLine('backbone', 'backbone', 'y', { color: '#e6372e', dash: 'dash' }),
        seriesLine('chain_length', 'chain length', 'y', { color: '#e6372e', dash: 'dot' }));
    }
    traces.push(seriesLine('f_c_rel', 'F_c/F_max', 'y2', { color: '#3b7ddd' }));
  }
  // (with the series the snapshots are outlined markers; without it, as before the series)
  const marked = (colour, symbol) => (withSeries ? { marker: { color: colour, symbol, line: { width: 1, color: '#1b1f24' } } } : {});
  traces.push(
    { x, y: pk.map((k) => p.k_plus_1[k]), name: 'K+1', type: 'scatter', mode, yaxis: 'y',
      line: { color: '#e6372e' }, ...marked('#e6372e', 'circle'),
      hovertemplate: 'γ=%{x:.4g}: K+1=%{y}<extra></extra>' },
  );
  // Inside the K+1 cluster (analysis.md): the particles on some bottom-to-top path, and the
  // fewest on one; on K+1's axis. (Absent from analyses made before they were measured.)
  if (p.backbone && p.backbone.some((v) => v !== null)) {
    traces.push(
      { x, y: pk.map((k) => p.backbone[k]), name: 'backbone', type: 'scatter', mode,
        yaxis: 'y', line: { color: '#e6372e', dash: 'dash' }, marker: { symbol: 'square-open' },
        hovertemplate: 'γ=%{x:.4g}: backbone=%{y}<extra></extra>' },
      { x, y: pk.map((k) => p.chain_length[k]), name: 'chain length', type: 'scatter', mode,
        yaxis: 'y', line: { color: '#e6372e', dash: 'dot' }, marker: { symbol: 'triangle-up-open' },
        hovertemplate: 'γ=%{x:.4g}: chain length=%{y}<extra></extra>' });
  }
  traces.push(
    { x, y: pk.map((k) => p.f_c_rel[k]), name: 'F_c(rel) = F_c/F_max', type: 'scatter', mode,
      yaxis: 'y2', line: { color: '#3b7ddd' }, ...marked('#3b7ddd', 'square'),
      hovertemplate: 'γ=%{x:.4g}: F_c/F_max=%{y:.4g}<extra></extra>' });
  if (ts && ts.rows) {
    const tk = range(ts.rows).filter((k) => inWindow(ts.shear_strain[k], win));
    traces.push({ x: tk.map((k) => ts.shear_strain[k]), y: tk.map((k) => ts.friction[k]), name: 'friction',
      type: 'scatter', mode: 'lines', yaxis: 'y3', line: { color: '#1b1f24', width: 1 },
      hovertemplate: 'γ=%{x:.4g}: μ=%{y:.4g}<extra></extra>' });
  }
  plot('fig-percolation-strain', traces, {
    title: { text: 'K+1 (with its backbone and chain length), F_c(rel) and friction against shear strain' },
    xaxis: { title: { text: 'engineering shear strain' }, domain: [0, 0.86] },
    yaxis: { title: { text: 'K+1, backbone, chain (particles)', font: { color: '#e6372e' } } },
    yaxis2: rightAxis({ title: { text: 'F_c / F_max' }, anchor: 'x' }),
    yaxis3: rightAxis({ title: { text: 'friction' }, position: 0.95, anchor: 'free' }),
    // (twice the entries with the series: two rows, at the figure's foot, below the axis title)
    ...(withSeries ? { legend: { orientation: 'h', yref: 'container', y: 0, yanchor: 'bottom' },
      margin: { l: 64, r: 24, t: 36, b: 112 } } : {}),
  }, 'percolation-strain');
  // Every percolating sample of the series as a small point under the snapshots, one strain scale.
  const kvs = [];
  const allStrains = x.concat(withSeries ? sx : []);
  const scale = { cmin: Math.min(...allStrains), cmax: Math.max(...allStrains) };
  if (withSeries) {
    const ok = sk.filter((k) => series.k_plus_1[k] !== null && series.f_c_rel[k] !== null);
    kvs.push({ x: ok.map((k) => series.f_c_rel[k]), y: ok.map((k) => series.k_plus_1[k]), type: 'scatter',
      mode: 'markers', name: `samples${every}`,
      marker: { size: 4, color: ok.map((k) => series.shear_strain[k]), colorscale: STRAIN_GREYS, ...scale },
      text: ok.map((k) => `γ=${fmt(series.shear_strain[k], 4)}`),
      hovertemplate: '%{text}: F_c/F_max=%{x:.4g}, K+1=%{y}<extra>sample</extra>' });
  }
  kvs.push({
    x: pk.map((k) => p.f_c_rel[k]), y: pk.map((k) => p.k_plus_1[k]), type: 'scatter', mode: 'markers',
    marker: { size: 8, color: x, colorscale: STRAIN_GREYS, showscale: true, ...(withSeries ? scale : {}),
      colorbar: { title: { text: 'strain' } }, line: { width: 1, color: '#1b1f24' } },
    text: x.map((v) => `γ=${fmt(v, 4)}`), name: 'snapshots',
    hovertemplate: '%{text}: F_c/F_max=%{x:.4g}, K+1=%{y}<extra></extra>',
  });
  plot('fig-k-vs-fc', kvs, {
    title: { text: 'K+1 against F_c(rel)' }, ...(withSeries ? { showlegend: true } : {}),
    xaxis: { title: { text: 'F_c / F_max' } }, yaxis: { title: { text: 'K+1 (particles)' } },
  }, 'k-vs-fc');
  const forceTrace = (key, name, colour) => ({ x, y: pk.map((k) => p[key][k]), name, type: 'scatter',
    mode: 'lines+markers', line: { color: colour }, hovertemplate: `γ=%{x:.4g}: %{y:.4g} N<extra>${name}</extra>` });
  plot('fig-forces-strain', [
    forceTrace('f_max_n', 'F_max', '#b3261e'), forceTrace('f_c_n', 'F_c (abs)', '#3b7ddd'),
    forceTrace('f_mean_n', 'F_mean', '#5b6470'),
  ], {
    title: { text: 'F_max, F_c and F_mean against shear strain' },
    xaxis: { title: { text: 'engineering shear strain' } },
    yaxis: logAxisIfWide(['f_max_n', 'f_c_n', 'f_mean_n'].flatMap((key) => pk.map((k) => p[key][k])),
      { title: { text: 'force (N)' } }),
  }, 'forces-strain');
}

// --- One snapshot: force distribution, percolation curve, cluster shapes -------------------
function drawSnapshotStatistics(data, k) {
  const fd = data.force_distribution;
  const s = data.snapshots;
  if (fd && fd.density[k]) {
    const w = fd.bin_width;
    const dens = fd.density[k];
    plot('fig-force-distribution', [{
      x: dens.map((_, b) => (b + 0.5) * w), y: dens, type: 'scatter', mode: 'lines+markers',
      name: 'P(F/F_mean)', marker: { size: 4 }, hovertemplate: 'F/F_mean=%{x:.3g}: %{y:.3g}<extra></extra>',
    }], {
      title: { text: `P(F/F_mean), step ${s.step[k]} (γ=${fmt(s.shear_strain[k], 4)})` },
      xaxis: { title: { text: 'F / F_mean' } },
      yaxis: logAxisIfWide(dens, { title: { text: 'probability density' } }),
      shapes: [{ type: 'line', x0: 1, x1: 1, yref: 'paper', y0: 0, y1: 1, line: { dash: 'dot', color: '#b3261e' } }],
    }, `force-distribution-${s.step[k]}`);
  } else missing('fig-force-distribution', 'No force distribution for this snapshot.');

  const curve = curveFor(data, s.step[k]);
  if (curve) {
    plot('fig-percolation-curve', [
      { x: curve.f_t_rel, y: curve.spanning_clusters, name: 'spanning clusters', type: 'scatter',
        mode: 'lines', line: { shape: 'hv', color: '#e6372e' }, yaxis: 'y',
        hovertemplate: 'F_t/F_max=%{x:.4g}: %{y} spanning<extra></extra>' },
      { x: curve.f_t_rel, y: curve.largest_cluster, name: 'largest cluster (particles)', type: 'scatter',
        mode: 'lines', line: { shape: 'hv', color: '#3b7ddd' }, yaxis: 'y2',
        hovertemplate: 'F_t/F_max=%{x:.4g}: %{y} particles<extra></extra>' },
    ], {
      title: { text: `Percolation curve, step ${s.step[k]}${curve.source ? ` (${curve.source})` : ''}` },
      xaxis: { title: { text: 'F_t / F_max' } }, // increasing to the right, as gouge figures' PNG
      // a count: whole-number ticks (as the PNG's), not 0.2, 0.4, ...
      yaxis: { title: { text: 'spanning clusters' }, tickmode: 'linear', tick0: 0,
        dtick: Math.max(1, Math.ceil(Math.max(0, ...curve.spanning_clusters) / 6)) },
      yaxis2: rightAxis(logAxisIfWide(curve.largest_cluster, { title: { text: 'largest cluster (particles)' } })),
    }, `percolation-curve-${s.step[k]}`);
  } else missing('fig-percolation-curve', 'No percolation curve for this snapshot (no analysis and no embedded network).');

  const entries = (data.cluster_shapes || []).filter((c) => c.step === s.step[k]);
  const shapes = entries.find((e) => e.size.length);
  if (shapes) {
    const labels = shapes.size.map((_, c) => `cluster ${c + 1} (${shapes.size[c]} particles)`);
    const bar = (key, name, colour) => ({ x: labels, y: shapes[key], name, type: 'bar', marker: { color: colour },
      hovertemplate: `%{x}: ${name} %{y:.3f}<extra></extra>` });
    plot('fig-cluster-shapes', [bar('linear', 'linear', '#e6372e'), bar('planar', 'planar', '#3b7ddd'),
      bar('isotropic', 'isotropic', '#e8b523')], {
      title: { text: `Shape of the spanning clusters at ${shapes.name} (F_t/F_max = ${fmt(shapes.f_t_rel, 4)}), step ${s.step[k]}` },
      barmode: 'group', yaxis: { title: { text: 'measure' }, range: [0, 1] },
    }, `cluster-shapes-${s.step[k]}`);
    const rows = [];
    for (const e of entries) {
      e.size.forEach((n, c) => rows.push([e.name, e.f_t_rel, c + 1, n, e.linear[c], e.planar[c], e.isotropic[c], e.angle_deg[c]]));
    }
    renderTable('cluster-shape-table', {
      columns: ['threshold', 'F_t/F_max', 'cluster', 'particles', 'linear', 'planar', 'isotropic', 'long axis to x (°)'],
      rows,
    }, '');
  } else {
    missing('fig-cluster-shapes', 'No spanning cluster shapes for this snapshot: run `gouge analyze RUN_DIR`.');
    $('cluster-shape-table').innerHTML = '';
  }
}

// The analysis's curve when it wrote one, else the sweep on the embedded network (exact down to
// the lowest embedded force).
function curveFor(data, step) {
  const pc = data.percolation_curves;
  const found = pc && pc.find((c) => c.step === step);
  if (found) return found;
  const ni = (data.networks || []).findIndex((n) => n.step === step);
  if (ni < 0) return null;
  const meta = data.networks[ni];
  const net = decodeNetwork(meta);
  const lo = Math.max(meta.embedded_min_force_n / meta.f_max_n, 0);
  const n = 101;
  const rel = range(n).map((t) => 1 - (1 - lo) * t / (n - 1));
  const pts = percolationCurve(net, rel.map((r) => r * meta.f_max_n));
  return { f_t_rel: rel, spanning_clusters: pts.map((p) => p.spanning), largest_cluster: pts.map((p) => p.largest),
    source: 'from the embedded network' };
}

// --- The 3D network ------------------------------------------------------------------------
function setupNetwork(data) {
  const nets = data.networks || [];
  const select = $('net-snapshot');
  if (nets.length === 0) {
    $('net-canvas-holder').outerHTML = '<div class="missing">No network snapshot in this report (no snapshots in the run folder).</div>';
    return;
  }
  nets.forEach((n, k) => select.add(new Option(`step ${n.step}, γ=${fmt(n.shear_strain, 4)} (${n.contacts.count} contacts)`, k)));
  let view;
  try { view = new NetworkView($('net-canvas')); } catch (e) {
    $('net-canvas-holder').outerHTML = `<div class="missing">The 3D view needs WebGL: ${e.message}</div>`;
    return;
  }
  report.view = view;
  view.onRender((v) => drawForceScale($('net-scale'), v));
  const slider = $('net-threshold'), mode = $('net-mode');
  let fcRel = null, fcForce = null;
  let exactFt = null; // a preset's F_t in newtons, exact; null: the slider's value
  const update = () => {
    const meta = nets[+select.value];
    const ft = exactFt ?? +slider.value * meta.f_max_n;
    const rel = ft / meta.f_max_n;
    const drawn = view.setThreshold(ft, mode.value);
    $('net-threshold-value').textContent = `F_t = ${fmt(rel * meta.f_max_n, 4)} N = ${fmt(rel * meta.f_max_n / meta.f_mean_n, 3)} F_mean`;
    $('net-info').textContent = `${drawn.cylinders} cylinders drawn (${drawn.spanningCylinders} in spanning clusters), `
      + `${drawn.spanningClusters} spanning cluster${drawn.spanningClusters === 1 ? '' : 's'}`
      + (drawn.spanningSizes.length ? ` of ${drawn.spanningSizes.join(', ')} particles` : '')
      + `; largest cluster ${drawn.largestCluster} particles; F_c/F_max = ${fmt(fcRel, 4)}`
      + `; F_max = ${fmt(meta.f_max_n, 4)} N; ${meta.contacts.count} of ${meta.contacts_total} contacts embedded`
      + (meta.embedded_min_force_n > 0 ? ` (F ≥ ${fmt(meta.embedded_min_force_n, 3)} N)` : '') + '.';
    $('net-legend').innerHTML = drawn.spanningSizes.slice(0, 12).map((n, c) =>
      `<div><span class="swatch" style="background:${CLUSTER_COLOURS[c % CLUSTER_COLOURS.length]}"></span>cluster ${c + 1}: ${n}</div>`).join('')
      || '<div>no spanning cluster at this F_t</div>';
    report.drawn = drawn;
  };
  const show = () => {
    const meta = nets[+select.value];
    const net = decodeNetwork(meta);
    view.setNetwork(meta, net);
    const fc = meta.f_c_n ?? clustersAt(net, 0).fcForce;
    fcForce = fc ?? null;
    fcRel = fcForce !== null ? fcForce / meta.f_max_n : null;
    slider.min = String(Math.min(1, Math.max(0, Math.floor(1000 * meta.embedded_min_force_n / meta.f_max_n) / 1000)));
    slider.value = String(fcRel ?? 0.5);
    exactFt = fcForce;
    const presets = $('net-presets');
    presets.innerHTML = '';
    for (const t of meta.thresholds || []) {
      if (t.F_t === null || t.F_t === undefined || t.name === '1Fc') continue;
      const b = document.createElement('button');
      b.textContent = `F_t = ${t.name}`;
      b.title = `the analysis's threshold ${t.name}: F_t = ${fmt(t.F_t, 4)} N, ${t.spanning_clusters} spanning`;
      b.addEventListener('click', () => setExact(t.F_t));
      presets.appendChild(b);
    }
    update();
  };
  const setExact = (ft) => {
    exactFt = ft;
    slider.value = String(ft / nets[+select.value].f_max_n);
    update();
  };
  select.addEventListener('change', show);
  let sliderPending = false; // coalesce a fast drag of the slider into one update a frame
  slider.addEventListener('input', () => {
    exactFt = null;
    if (sliderPending) return;
    sliderPending = true;
    requestAnimationFrame(() => { sliderPending = false; update(); });
  });
  mode.addEventListener('change', update);
  $('net-at-fc').addEventListener('click', () => { if (fcForce !== null) setExact(fcForce); });
  $('net-view-side').addEventListener('click', () => view.setView('side'));
  $('net-view-top').addEventListener('click', () => view.setView('top'));
  $('net-view-orbit').addEventListener('click', () => view.setView('orbit'));
  $('net-png').addEventListener('click', () => {
    const a = document.createElement('a');
    a.href = view.png(); a.download = `${data.run.name}-network-step${nets[+select.value].step}.png`; a.click();
  });
  select.value = String(nets.length - 1);
  show();
  report.setNetwork = (k) => { select.value = String(k); show(); };
  report.setThresholdRel = (rel, m) => { if (m) mode.value = m; exactFt = null; slider.value = String(rel); update(); return report.drawn; };
  report.setThreshold = (ftNewtons, m) => { if (m) mode.value = m; setExact(ftNewtons); return report.drawn; };
  report.setView = (which) => view.setView(which);
}

// --- Everything ------------------------------------------------------------------------------
function main() {
  const data = readReportData();
  if (!data) {
    document.querySelector('main').innerHTML = '<p class="missing">This is the bare report template: `gouge report RUN_DIR` fills it with a run.</p>';
    return;
  }
  report.data = data;
  setRunName(data.run.name);
  document.title = `gouge report: ${data.run.name}`;
  $('run-name').textContent = data.run.name;
  $('run-summary').textContent = data.summary || '';
  $('footer').textContent = `Written by gouge ${data.gouge_version} from ${data.run.path}.`;
  $('config-text').textContent = data.config_toml || '(no config.toml in the run folder)';
  renderTable('table1', data.table1, 'No Table 1 row: timeseries.csv has no shear rows.');
  renderTable('table2', data.table2, 'No Table 2 row: run `gouge analyze RUN_DIR` first.');

  const ts = shearSeries(data);
  const strains = (data.snapshots && data.snapshots.shear_strain) || [];
  const allStrains = strains.concat(ts ? ts.shear_strain : []);
  const full = allStrains.length ? [Math.min(...allStrains), Math.max(...allStrains)] : [0, 1];
  const initial = data.strain_window || full;
  const from = $('window-from'), to = $('window-to');
  let shown = initial; // the window the page last put in the fields, unrounded
  const setWindow = (w) => { shown = w; from.value = windowText(w[0]); to.value = windowText(w[1]); };
  setWindow(initial);
  const redraw = () => {
    const win = [from.value === windowText(shown[0]) ? shown[0] : +from.value,
      to.value === windowText(shown[1]) ? shown[1] : +to.value];
    const idx = snapshotsIn(data, win);
    $('window-info').textContent = `${idx.length} snapshot${idx.length === 1 ? '' : 's'} in [${fmt(win[0], 4)}, ${fmt(win[1], 4)}]`;
    drawMechanics(ts, win);
    drawOrientations(data, idx, win);
    drawPercolationStrain(data, ts, idx, win);
  };
  from.addEventListener('change', redraw); to.addEventListener('change', redraw);
  $('window-all').addEventListener('click', () => { setWindow(full); redraw(); });
  redraw();

  const stat = $('stat-snapshot');
  const s = data.snapshots;
  if (s && s.step.length) {
    s.step.forEach((step, k) => stat.add(new Option(`step ${step}, γ=${fmt(s.shear_strain[k], 4)}`, k)));
    stat.value = String(s.step.length - 1);
    stat.addEventListener('change', () => drawSnapshotStatistics(data, +stat.value));
    drawSnapshotStatistics(data, s.step.length - 1);
  } else {
    for (const id of ['fig-force-distribution', 'fig-percolation-curve', 'fig-cluster-shapes']) missing(id, 'No snapshots in the run folder.');
  }
  drawBreakage(data, ts); // breakable grains only
  report.figuresMs = performance.now();
  setupNetwork(data);
  report.readyMs = performance.now(); // since navigation start
  report.ready = true;
}

try { main(); } catch (e) {
  console.error(e);
  report.error = String(e && e.stack || e);
}
