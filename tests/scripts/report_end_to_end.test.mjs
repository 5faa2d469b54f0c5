// End to end: the real binary simulates a tiny shear cell (`gouge run`), analyses it
// (`gouge analyze`) and writes the report (`gouge report`); the page, opened from file:// in
// Debian's chromium, must show what the run folder holds. Every expected number is computed here
// from the run's own files (timeseries.csv, analysis/per_snapshot.csv, the network JSON files),
// the spanning cluster at F_c also by this file's own union-find. Run by CTest:
//   node --test tests/scripts/report_end_to_end.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { GOUGE, SOURCE, openPage, plotTraces } from './browser_page.mjs';
import { tickLabelMismatches, horizontalOverflow, networkFill } from './page_layout.mjs';

// 300 particles, a few thousand steps: about 2 s of simulation, four snapshots, and the in-run
// series at every timeseries.csv row (analysis_series.csv).
const SERIES_EVERY_STEPS = 200;
const TINY_CELL = ['cell.particles=300', 'cell.length_x_diameters=8', 'cell.width_y_diameters=5',
  'run.shear_strain=0.05', 'output.snapshot_every_steps=3000', 'loading.approach_velocity_m_per_s=10',
  `analysis.every_steps=${SERIES_EVERY_STEPS}`];

let dir, run, browser, page;
let problems = [];

// A CSV file as {columns, rows: [[string]]}: gouge writes no quoted fields.
function readCsv(path) {
  const lines = readFileSync(path, 'utf8').split('\n').filter((l) => l.length);
  return { columns: lines[0].split(','), rows: lines.slice(1).map((l) => l.split(',')) };
}

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'gouge-e2e-'));
  run = join(dir, 'tiny_run');
  execFileSync(GOUGE, ['run', '-q', '--threads', '1', '-o', run, ...TINY_CELL.flatMap((s) => ['--set', s])]);
  execFileSync(GOUGE, ['analyze', '-q', '--threads', '1', run]);
  execFileSync(GOUGE, ['report', run]);
  ({ browser, page, problems } = await openPage(join(run, 'report.html'),
    () => window.gougeReport && (window.gougeReport.ready || window.gougeReport.error)));
});

after(async () => {
  if (browser) await browser.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

const traces = (id) => plotTraces(page, id);

test('the page loads without console errors', async () => {
  assert.equal(await page.evaluate(() => window.gougeReport.error || null), null);
  assert.deepEqual(problems, []);
});

test('friction trace: one point per shear row of timeseries.csv', async () => {
  const ts = readCsv(join(run, 'timeseries.csv'));
  const stage = ts.columns.indexOf('stage');
  const shearRows = ts.rows.filter((r) => r[stage] === 'shear').length;
  assert.ok(shearRows > 10 && shearRows < ts.rows.length, `${shearRows} shear rows of ${ts.rows.length}`);
  const mechanics = await traces('fig-mechanics');
  const friction = mechanics.find((t) => t.name === 'friction (mean)');
  assert.equal(friction.n, shearRows);
  const percolation = await traces('fig-percolation-strain');
  assert.equal(percolation.find((t) => t.name === 'friction').n, shearRows);
});

test('per-snapshot figures: one point per row of analysis/per_snapshot.csv', async () => {
  const per = readCsv(join(run, 'analysis', 'per_snapshot.csv'));
  const n = per.rows.length;
  assert.equal(n, readdirSync(join(run, 'snapshots')).filter((f) => f.endsWith('.h5')).length);
  const percolation = await traces('fig-percolation-strain');
  assert.equal(percolation.find((t) => t.name === 'K+1').n, n);
  assert.equal(percolation.find((t) => t.name.startsWith('F_c(rel)')).n, n);
  assert.equal((await traces('fig-k-vs-fc')).find((t) => t.name === 'snapshots').n, n);
  for (const t of await traces('fig-forces-strain')) assert.equal(t.n, n, t.name);
  assert.equal((await traces('fig-fabric-angle'))[0].n, n);
  // And the values: K+1 as the CSV has it, snapshot by snapshot.
  const k = per.columns.indexOf('K_plus_1');
  const shown = await page.evaluate(() => document.getElementById('fig-percolation-strain').data.find((t) => t.name === 'K+1').y);
  assert.deepEqual(shown, per.rows.map((r) => Number(r[k])));
});

test('the in-run series: every shear sample of analysis_series.csv under the snapshots, joined by step', async () => {
  const series = readCsv(join(run, 'analysis_series.csv'));
  const ts = readCsv(join(run, 'timeseries.csv'));
  const shear = new Map(ts.rows.filter((r) => r[ts.columns.indexOf('stage')] === 'shear')
    .map((r) => [r[ts.columns.indexOf('step')], Number(r[ts.columns.indexOf('shear_strain')])]));
  const rows = series.rows.filter((r) => shear.has(r[0]));
  assert.ok(rows.length > 10 && rows.length < series.rows.length, `${rows.length} shear samples of ${series.rows.length}`);
  const cell = (r, name) => { const v = r[series.columns.indexOf(name)]; return v === '' ? null : Number(v); };
  const drawn = await page.evaluate(() => document.getElementById('fig-percolation-strain').data
    .map((t) => ({ name: t.name, x: t.x, y: t.y, mode: t.mode })));
  const byName = (name) => drawn.find((t) => t.name === name);
  const every = ` (every ${SERIES_EVERY_STEPS} steps)`;
  const sameDigits = (v) => (v === null ? null : Number(v.toPrecision(6))); // the report's rounding
  for (const [name, column] of [['K+1', 'K_plus_1'], ['backbone', 'backbone'], ['chain length', 'chain_length'],
    ['F_c/F_max', 'F_c_rel']]) {
    const t = byName(name + every);
    assert.ok(t, `${name}${every} among ${drawn.map((d) => d.name).join(', ')}`);
    assert.equal(t.mode, 'lines');
    assert.deepEqual(t.y, rows.map((r) => sameDigits(cell(r, column))), name);
    assert.deepEqual(t.x, rows.map((r) => sameDigits(shear.get(r[0]))), name);
  }
  // The snapshots as markers, drawn after (on top of) the series' lines.
  const k = drawn.findIndex((t) => t.name === 'K+1');
  assert.equal(drawn[k].mode, 'markers');
  assert.ok(k > drawn.findIndex((t) => t.name === 'K+1' + every));
  const kvs = await page.evaluate(() => document.getElementById('fig-k-vs-fc').data.map((t) => ({ name: t.name, n: t.x.length })));
  assert.deepEqual(kvs.map((t) => t.name), ['samples' + every, 'snapshots']);
  assert.equal(kvs[0].n, rows.filter((r) => cell(r, 'K_plus_1') !== null && cell(r, 'F_c_rel') !== null).length);
});

// The spanning cluster at F_t = F_c of one network file, two ways: the analysis's labels, and
// this test's own union-find over the file's contacts (docs/analysis.md: gouge particles are
// the nodes; plate particles and walls only mark a cluster as touching top or bottom).
function spanningAtFc(net) {
  const { role } = net.particles, { i, j, F, labels } = net.contacts;
  const fc = net.F_c;
  const spanningLabels = net.thresholds[0].spanning_clusters; // thresholds[0] is 1Fc
  const byLabels = labels[0].filter((l) => l >= 0 && l < spanningLabels).length;

  const parent = role.map((_, a) => a), size = role.map((r) => (r === 0 ? 1 : 0)), mask = role.map(() => 0);
  const find = (a) => { while (parent[a] !== a) a = parent[a] = parent[parent[a]]; return a; };
  const TOP = 1, BOTTOM = 2;
  for (let k = 0; k < F.length; k++) {
    if (!(F[k] >= fc)) continue;
    const a = i[k], b = j[k];
    const boundary = b === -2 ? TOP : b === -1 ? BOTTOM : role[b] === 1 ? TOP : role[b] === 2 ? BOTTOM : 0;
    if (boundary) { mask[find(a)] |= boundary; continue; }
    let ra = find(a), rb = find(b);
    if (ra === rb) continue;
    parent[rb] = ra; size[ra] += size[rb]; mask[ra] |= mask[rb];
  }
  const spanningRoots = new Set(role.map((_, a) => a).filter((a) => find(a) === a && mask[a] === 3 && size[a] > 0));
  let contacts = 0, atOrAbove = 0;
  for (let k = 0; k < F.length; k++) {
    if (!(F[k] >= fc)) continue;
    atOrAbove++;
    if (spanningRoots.has(find(i[k]))) contacts++;
  }
  const sizes = [...spanningRoots].map((r) => size[r]).sort((x, y) => y - x);
  return { byLabels, contacts, sizes, atOrAbove };
}

// Lit pixels of the 3D view (not the background) and, of them, those in the first cluster's red.
function pixels() {
  return page.evaluate(() => {
    const view = window.gougeReport.view;
    view.render();
    const c = document.createElement('canvas');
    c.width = view.canvas.width; c.height = view.canvas.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(view.canvas, 0, 0);
    const px = ctx.getImageData(0, 0, c.width, c.height).data;
    let lit = 0, red = 0;
    for (let k = 0; k < px.length; k += 4) {
      if (Math.abs(px[k] - 0x11) + Math.abs(px[k + 1] - 0x15) + Math.abs(px[k + 2] - 0x1a) > 30) lit++;
      if (px[k] > 120 && px[k] > 2.5 * px[k + 1] && px[k] > 2.5 * px[k + 2]) red++;
    }
    return { lit, red };
  });
}

test('3D view at F_t = F_c: the spanning cluster of the network file, drawn and non-blank', async () => {
  const files = readdirSync(join(run, 'analysis', 'network')).filter((f) => f.endsWith('.json')).sort();
  const steps = await page.evaluate(() => window.gougeReport.data.networks.map((n) => n.step));
  assert.equal(steps.length, files.length);
  let checked = 0;
  for (const file of files) {
    const net = JSON.parse(readFileSync(join(run, 'analysis', 'network', file), 'utf8'));
    if (net.F_c === null) continue; // never percolates: nothing to compare at F_c
    const own = spanningAtFc(net);
    assert.equal(own.contacts, own.byLabels, `${file}: union-find and the analysis's labels disagree`);
    // Through the page's controls: pick the snapshot, press "F_t = F_c".
    await page.selectOption('#net-snapshot', String(steps.indexOf(net.step)));
    await page.click('#net-at-fc');
    const drawn = await page.evaluate(() => window.gougeReport.drawn);
    assert.equal(drawn.spanningCylinders, own.contacts, `${file}: contacts drawn in the spanning cluster`);
    assert.equal(drawn.cylinders, own.atOrAbove, `${file}: contacts drawn with F >= F_c`);
    assert.deepEqual(drawn.spanningSizes, own.sizes, `${file}: K+1`);
    assert.deepEqual(drawn.spanningSizes, net.thresholds[0].spanning_sizes);
    const { lit, red } = await pixels();
    // The box's edges alone light pixels too: the network must add to them.
    await page.evaluate(() => { const g = window.gougeReport; g.setThreshold(2 * g.view.meta.f_max_n, 'all'); }); // none
    const boxOnly = await pixels();
    assert.equal(boxOnly.red, 0);
    assert.ok(lit - boxOnly.lit > 500, `${file}: ${lit - boxOnly.lit} pixels lit by the network`);
    assert.ok(red > 50, `${file}: ${red} pixels in the spanning cluster's red`);
    checked++;
  }
  assert.ok(checked > 0, 'no network file percolates');
});

test('a real run: tick labels are their values, no sideways scroll, the network fills the side view', async () => {
  const { checked, bad } = await tickLabelMismatches(page);
  assert.ok(checked > 60, `${checked} tick labels read`);
  assert.deepEqual(bad, []);
  assert.equal((await horizontalOverflow(page)).page, 0);
  // The last snapshot percolates (checked above): its network runs from plate to plate.
  await page.evaluate((k) => window.gougeReport.setNetwork(k), (await page.evaluate(() => window.gougeReport.data.networks.length)) - 1);
  const fill = await networkFill(page, 'side');
  assert.ok(fill.orthographic);
  assert.ok(Math.max(fill.width, fill.height) > 0.7, `network spans ${fill.width} x ${fill.height} of the side view`);
});

// What the page draws, read back from the drawn SVG and the DOM (docs/report.md): titles, the
// strain colours, the axes' direction, number formats.
test('every figure title is drawn inside its figure and clear of the mode bar', async () => {
  const placed = await page.evaluate(() => Object.entries(window.gougeReport.figures).map(([id, gd]) => {
    const box = (el) => { const r = el.getBoundingClientRect(); return { l: r.left, r: r.right, t: r.top, b: r.bottom }; };
    const title = gd.querySelector('.infolayer .gtitle');
    const bar = gd.querySelector('.modebar');
    return { id, text: title ? title.textContent : null, title: title && box(title), bar: bar && box(bar), fig: box(gd) };
  }));
  assert.ok(placed.length >= 10, `${placed.length} figures`);
  for (const p of placed) {
    assert.ok(p.text && p.title && p.bar, `${p.id}: a title and a mode bar`);
    assert.ok(p.bar.r - p.bar.l > 100, `${p.id}: the mode bar is laid out`);
    const overlap = p.title.l < p.bar.r && p.bar.l < p.title.r && p.title.t < p.bar.b && p.bar.t < p.title.b;
    assert.ok(!overlap, `${p.id}: the title "${p.text}" ${JSON.stringify(p.title)} under the mode bar ${JSON.stringify(p.bar)}`);
    assert.ok(p.title.l >= p.fig.l && p.title.r <= p.fig.r, `${p.id}: the title "${p.text}" wider than its figure`);
  }
});

test('K+1 against F_c(rel): every point, the strain-0 one too, is drawn in a grey darker than the page', async () => {
  const per = readCsv(join(run, 'analysis', 'per_snapshot.csv'));
  const strain = per.columns.indexOf('shear_strain');
  assert.equal(Number(per.rows[0][strain]), 0); // the snapshot at the end of compaction
  const fills = await page.$$eval('#fig-k-vs-fc .scatterlayer path.point', (points) => points.map((p) => getComputedStyle(p).fill));
  const snapshotPoints = await page.$$eval('#fig-k-vs-fc .scatterlayer g.trace:last-of-type path.point', (points) => points.length);
  assert.equal(snapshotPoints, per.rows.length); // the snapshots, drawn last (over the series' samples)
  assert.ok(fills.length > per.rows.length, `${fills.length} points: the series' samples too`);
  const background = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  assert.equal(background, 'rgb(255, 255, 255)');
  for (const f of fills) {
    const [r, g, b] = f.match(/\d+/g).map(Number);
    assert.ok(0.2126 * r + 0.7152 * g + 0.0722 * b < 235, `a point filled ${f} on the white page`);
  }
});

test('the percolation curve runs to larger F_t/F_max to the right, as gouge figures draws it', async () => {
  const ticks = await page.$$eval('#fig-percolation-curve .xaxislayer-above g.xtick > text',
    (labels) => labels.map((t) => ({ value: Number(t.textContent), x: t.getBoundingClientRect().left })));
  assert.ok(ticks.length >= 3, `${ticks.length} ticks`);
  ticks.sort((a, b) => a.x - b.x);
  for (let k = 1; k < ticks.length; k++) assert.ok(ticks[k].value > ticks[k - 1].value, JSON.stringify(ticks));
});

test('numbers are short: the inertial number in units of 1e-3, the window fields to 3 digits', async () => {
  const drawn = await page.evaluate(() => {
    const gd = document.getElementById('fig-mechanics');
    return { ticks: [...gd.querySelectorAll('.yaxislayer-above g.y4tick > text')].map((t) => t.textContent),
      title: gd.querySelector('.g-y4title').textContent,
      from: document.getElementById('window-from').value, to: document.getElementById('window-to').value,
      info: document.getElementById('window-info').textContent };
  });
  assert.match(drawn.title, /^inertial number I\s*\(×10⁻³\)$/);
  assert.ok(drawn.ticks.length >= 2, drawn.ticks.join(' '));
  for (const t of drawn.ticks) assert.ok(t.length <= 6, `inertial number tick "${t}"`);
  const per = readCsv(join(run, 'analysis', 'per_snapshot.csv'));
  const strains = per.rows.map((r) => Number(r[per.columns.indexOf('shear_strain')]));
  const last = Math.max(...strains);
  assert.ok(last > 0.05 && last < 0.0505, `the last snapshot at ${last}, past 0.05 by a little`);
  assert.deepEqual([drawn.from, drawn.to], ['0', '0.05']);
  // The rounded bound still takes in the last snapshot: the whole run is in the window.
  assert.match(drawn.info, new RegExp(`^${per.rows.length} snapshots in `));
  const percolation = await traces('fig-percolation-strain');
  assert.equal(percolation.find((t) => t.name === 'K+1').n, per.rows.length);
});
