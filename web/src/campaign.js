// The campaign page: reads the data block that `gouge campaign` wrote and draws the paper's
// cross-run figures (docs/campaign.md). Reuses the run report's plotting and tables.
import { readReportData } from './data.js';
import { plot, missing, figures, setRunName, toImage } from './plots.js';
import { renderTable } from './tables.js';

const $ = (id) => document.getElementById(id);
const page = { figures, toImage, ready: false };
window.gougeCampaign = page;

const num = (v) => (v === '' || v === null || v === undefined ? NaN : Number(v));
const OURS = '#1b1f24', PAPER = '#b3261e';
const PALETTE = ['#3b7ddd', '#e8b523', '#3fae5a', '#9b59d0', '#b3261e', '#1b9aaa', '#e07a5f',
  '#6c757d', '#8d6e63', '#2a9d8f', '#f4a261', '#264653'];

// Table rows as objects keyed by column, numbers where the column is numeric.
function records(table) {
  if (!table) return [];
  return table.rows.map((row) => {
    const r = {};
    table.columns.forEach((c, k) => { r[c] = row[k]; });
    return r;
  });
}

function drawFrictionStrain(data) {
  const series = (data.friction_series || []).filter((s) => s && s.shear_strain.length);
  if (!series.length) { missing('fig-friction-strain', 'No finished run yet.'); return; }
  const traces = series.map((s, k) => ({
    x: s.shear_strain, y: s.friction, name: s.run, type: 'scatter', mode: 'lines',
    line: { width: 1.2, color: PALETTE[k % PALETTE.length] },
    hovertemplate: `%{x:.3f}: %{y:.3f}<extra>${s.run}</extra>`,
  }));
  const g = data.campaign.steady_state_strain;
  plot('fig-friction-strain', traces, {
    title: { text: 'Friction against shear strain (shear stage)' },
    xaxis: { title: { text: 'engineering shear strain' } },
    yaxis: { title: { text: 'friction τ/σ' } },
    shapes: [{ type: 'line', xref: 'x', yref: 'paper', x0: g, x1: g, y0: 0, y1: 1,
      line: { color: '#999', dash: 'dot', width: 1 } }],
  }, 'friction-strain');
}

function oursAndPaper(id, rows, key, keyStd, paperKey, paperStd, title, yTitle, yType) {
  const have = rows.filter((r) => !Number.isNaN(num(r[key])) || !Number.isNaN(num(r[paperKey])));
  if (!have.length) { missing(id, 'No finished run with this measure yet.'); return; }
  const x = have.map((r) => r.run);
  const traces = [
    { x, y: have.map((r) => num(r[key])), name: 'gouge', type: 'scatter', mode: 'markers',
      marker: { color: OURS, size: 9 },
      error_y: keyStd ? { type: 'data', array: have.map((r) => num(r[keyStd])), visible: true } : undefined },
    { x, y: have.map((r) => num(r[paperKey])), name: 'paper', type: 'scatter', mode: 'markers',
      marker: { color: PAPER, size: 9, symbol: 'diamond-open' },
      error_y: paperStd ? { type: 'data', array: have.map((r) => num(r[paperStd])), visible: true } : undefined },
  ];
  plot(id, traces, { title: { text: title }, xaxis: { type: 'category', tickangle: -45 },
    yaxis: { title: { text: yTitle }, type: yType || 'linear' }, margin: { b: 110 } }, id.replace(/^fig-/, ''));
}

// The paper's relative rate 0.0005 is I = 1e-3 (the campaign's mapping, docs/campaign.md).
const paperRateToI = (rate) => (Number.isNaN(rate) ? NaN : 1e-3 * rate / 0.0005);

function drawFrictionRate(rows) {
  const g = rows.filter((r) => r.psd === 'gaussian' && !Number.isNaN(num(r.inertial_number)));
  const groups = new Map();
  for (const r of g) {
    const key = `${r.diameter_um} um, ${r.sigma_n_mpa} MPa`;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(r);
  }
  const series = [...groups.entries()].filter(([, rs]) => new Set(rs.map((r) => r.inertial_number)).size > 1);
  if (!series.length) { missing('fig-friction-rate', 'No rate series (runs at several inertial numbers under the same conditions).'); return; }
  const traces = [];
  series.forEach(([key, rs], k) => {
    rs = [...rs].sort((a, b) => num(a.inertial_number) - num(b.inertial_number));
    const colour = PALETTE[k % PALETTE.length];
    traces.push({ x: rs.map((r) => num(r.inertial_number)), y: rs.map((r) => num(r.friction_mean)),
      error_y: { type: 'data', array: rs.map((r) => num(r.friction_std)), visible: true },
      text: rs.map((r) => r.run), name: `gouge ${key}`, mode: 'lines+markers', type: 'scatter',
      line: { color: colour }, hovertemplate: '%{text}: I %{x:.0e}, %{y:.3f}<extra></extra>' });
    traces.push({ x: rs.map((r) => paperRateToI(num(r.paper_shear_rate))),
      y: rs.map((r) => num(r.paper_friction_mean)),
      error_y: { type: 'data', array: rs.map((r) => num(r.paper_friction_std)), visible: true },
      text: rs.map((r) => r.paper_row), name: `paper ${key}`, mode: 'lines+markers', type: 'scatter',
      line: { color: colour, dash: 'dash' }, marker: { symbol: 'diamond-open' },
      hovertemplate: '%{text}: I %{x:.0e}, %{y:.3f}<extra></extra>' });
  });
  plot('fig-friction-rate', traces, { title: { text: 'Friction against inertial number' },
    xaxis: { title: { text: 'inertial number I (paper: its rate x 2)' }, type: 'log', exponentformat: 'power' },
    yaxis: { title: { text: 'friction mean ± std' } } }, 'friction-rate');
}

function drawRatios(rows) {
  const have = rows.filter((r) => !Number.isNaN(num(r.Fc_rel_mean)) || !Number.isNaN(num(r.paper_Fc_rel_mean)));
  if (!have.length) { missing('fig-ratios-runs', 'No analysed run yet.'); return; }
  const x = have.map((r) => r.run);
  const m = (key, name, colour, symbol, err) => ({ x, y: have.map((r) => num(r[key])), name, type: 'scatter',
    mode: 'markers', marker: { color: colour, size: 8, symbol },
    error_y: err ? { type: 'data', array: have.map((r) => num(r[err])), visible: true } : undefined });
  plot('fig-ratios-runs', [
    m('Fc_rel_mean', 'F_c/F_max gouge', OURS, 'circle', 'Fc_rel_std'),
    m('paper_Fc_rel_mean', 'F_c/F_max paper', PAPER, 'diamond-open', 'paper_Fc_rel_std'),
    m('Fc_over_F_mean', 'F_c/F_mean gouge', '#3b7ddd', 'square'),
    m('paper_Fc_over_F_mean', 'F_c/F_mean paper', '#e8b523', 'square-open'),
  ], { title: { text: 'Dimensionless percolation thresholds per run' }, xaxis: { type: 'category', tickangle: -45 },
    yaxis: { title: { text: 'ratio' } }, margin: { b: 110 } }, 'ratios');
}

function bySize(rows) {
  const sizes = new Map();
  for (const r of rows) {
    const d = r.diameter_um;
    if (!sizes.has(d)) sizes.set(d, []);
    sizes.get(d).push(r);
  }
  for (const rs of sizes.values()) rs.sort((a, b) => num(a.sigma_n_mpa) - num(b.sigma_n_mpa));
  return [...sizes.entries()].sort((a, b) => num(a[0]) - num(b[0]));
}

function drawS1(rows) {
  if (!rows.length) { missing('fig-s1', 'No run of Figs S1/S2 in this campaign.'); return; }
  const traces = [];
  bySize(rows).forEach(([d, rs], k) => {
    const colour = PALETTE[k % PALETTE.length];
    const s = rs.map((r) => num(r.sigma_n_mpa));
    traces.push({ x: s, y: rs.map((r) => num(r.Kp1_mean)), name: `gouge ${d} um`, mode: 'lines+markers',
      type: 'scatter', line: { color: colour }, text: rs.map((r) => r.run),
      error_y: { type: 'data', array: rs.map((r) => num(r.Kp1_std)), visible: true } });
    traces.push({ x: s, y: rs.map((r) => num(r.paper_Kp1_mean)), name: `paper ${d} um`, mode: 'lines+markers',
      type: 'scatter', line: { color: colour, dash: 'dash' }, marker: { symbol: 'diamond-open' },
      text: rs.map((r) => r.paper_row),
      error_y: { type: 'data', array: rs.map((r) => num(r.paper_Kp1_std)), visible: true } });
  });
  plot('fig-s1', traces, { title: { text: 'Fig. S1: K+1 against normal stress' },
    xaxis: { title: { text: 'normal stress (MPa)' } },
    yaxis: { title: { text: 'K+1 (particles in the percolating chain)' }, type: 'log' } }, 's1');
}

function drawS2(rows) {
  const holder = $('fig-s2-row');
  holder.innerHTML = '';
  if (!rows.length) return;
  bySize(rows).forEach(([d, rs]) => {
    const id = `fig-s2-${String(d).replace(/[^0-9a-z]/gi, '_')}`;
    const div = document.createElement('div');
    div.className = 'fig square';
    div.id = id;
    holder.appendChild(div);
    const s = rs.map((r) => num(r.sigma_n_mpa));
    const ours = (key, name, colour, err) => ({ x: s, y: rs.map((r) => num(r[key])), name: `${name} gouge (N)`,
      mode: 'lines+markers', type: 'scatter', line: { color: colour }, yaxis: 'y',
      error_y: err ? { type: 'data', array: rs.map((r) => num(r[err])), visible: true } : undefined });
    const paper = (key, name, colour, err) => ({ x: s, y: rs.map((r) => num(r[key])), name: `${name} paper`,
      mode: 'lines+markers', type: 'scatter', line: { color: colour, dash: 'dash' },
      marker: { symbol: 'diamond-open' }, yaxis: 'y2',
      error_y: err ? { type: 'data', array: rs.map((r) => num(r[err])), visible: true } : undefined });
    plot(id, [
      ours('F_max_n', 'F_max', '#b3261e'), ours('Fc_abs_mean_n', 'F_c', '#1b1f24', 'Fc_abs_std_n'),
      ours('F_mean_n', 'F_mean', '#3b7ddd'),
      paper('paper_F_max', 'F_max', '#b3261e'), paper('paper_Fc_abs_mean', 'F_c', '#1b1f24', 'paper_Fc_abs_std'),
      paper('paper_F_mean', 'F_mean', '#3b7ddd'),
    ], { title: { text: `Fig. S2: forces against normal stress, ${d} um` },
      xaxis: { title: { text: 'normal stress (MPa)' } },
      yaxis: { title: { text: 'gouge force (N)' }, type: 'log' },
      yaxis2: { title: { text: 'paper force (its units)' }, type: 'log', overlaying: 'y', side: 'right' },
      margin: { r: 64 } }, `s2-${d}um`);
  });
}

function main() {
  const data = readReportData();
  if (!data) { document.body.insertAdjacentHTML('afterbegin', '<p class="missing">No data in this page (the bare template).</p>'); return; }
  const c = data.campaign;
  setRunName(c.name);
  $('campaign-name').textContent = c.name;
  document.title = `gouge campaign: ${c.name}`;
  const finished = data.status.filter((s) => s.state === 'finished').length;
  $('campaign-summary').textContent = `${finished} of ${data.status.length} runs finished; ${c.folder}; `
    + `campaign file ${c.file}; written ${c.generated}; friction statistics from shear strain ${c.steady_state_strain}.`;
  renderTable('status-table', {
    columns: ['run', 'paper row', 'state', 'strain', 'this invocation', 'config', 'overrides', 'message'],
    rows: data.status.map((s) => [s.run, s.paper_row, s.state, s.shear_strain, s.action, s.config,
      (s.overrides || []).join(' '), s.message]),
  }, 'No runs.');
  const t1 = records(data.table1), t2 = records(data.table2), s = records(data.figs_s1_s2);
  drawFrictionStrain(data);
  oursAndPaper('fig-friction-runs', t1, 'friction_mean', 'friction_std', 'paper_friction_mean',
    'paper_friction_std', 'Steady-state friction per run', 'friction mean ± std');
  drawFrictionRate(t1);
  renderTable('table1', data.table1, 'No runs.');
  oursAndPaper('fig-kp1-runs', t2, 'Kp1_mean', 'Kp1_std', 'paper_Kp1_mean', 'paper_Kp1_std',
    'K+1 per run', 'K+1', 'log');
  drawRatios(t2);
  renderTable('table2', data.table2, 'No runs.');
  drawS1(s);
  drawS2(s);
  renderTable('figs-s1-s2-table', data.figs_s1_s2, 'No run of Figs S1/S2 in this campaign.');
  renderTable('figs-7-8-table', data.figs_7_8, 'No run of Figs 7/8 in this campaign.');
  if (data.statements) renderTable('statements-table', data.statements, 'No runs.');
  $('footer').textContent = 'gouge campaign page: every figure zooms, shows values on hover and exports PNG/SVG from its mode bar.';
  page.ready = true;
}

main();
