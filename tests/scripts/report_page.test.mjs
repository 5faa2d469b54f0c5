// Browser test of `gouge report`: a synthetic run folder (make_fixture_run.py), the page opened
// from file:// in Debian's chromium, every figure and the 3D view checked against the numbers the
// fixture itself generated. Run by CTest: node --test tests/scripts/report_page.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { GOUGE, SOURCE, openPage, plotTraces } from './browser_page.mjs';
import { tickLabelMismatches, horizontalOverflow, networkFill, triadPixels, polarLabelsOnData, boxEdgesExtent, litPixelCount }
  from './page_layout.mjs';

let dir, expected, browser, page;
let problems = [];

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'gouge-report-test-'));
  const run = join(dir, 'fixture_run');
  execFileSync('/usr/bin/python3', [join(SOURCE, 'tests/scripts/make_fixture_run.py'), run]);
  expected = JSON.parse(readFileSync(join(run, 'expected.json'), 'utf8'));
  execFileSync(GOUGE, ['report', run, '--network-min-force', '0']);
  ({ browser, page, problems } = await openPage(join(run, 'report.html'),
    () => window.gougeReport && (window.gougeReport.ready || window.gougeReport.error)));
});

after(async () => {
  if (browser) await browser.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

const traces = (id) => plotTraces(page, id);

test('page loads from file:// without errors or network requests', async () => {
  assert.equal(await page.evaluate(() => window.gougeReport.error || null), null);
  assert.deepEqual(problems, []);
});

test('mechanics figure holds every shear row of timeseries.csv in six curves', async () => {
  const t = await traces('fig-mechanics');
  assert.equal(t.length, 6);
  for (const tr of t) assert.equal(tr.n, expected.shear_rows, tr.name);
});

test('orientation roses have one outline per snapshot, 36 mirrored bins each', async () => {
  for (const id of ['fig-orientation-xz', 'fig-orientation-xy']) {
    const t = await traces(id);
    assert.equal(t.length, expected.snapshots.length, id);
    for (const tr of t) assert.equal(tr.n, 4 * 36 + 1);
  }
});

test('percolation figures hold one point per snapshot and friction per shear row', async () => {
  const t = await traces('fig-percolation-strain');
  assert.equal(t[0].n, expected.snapshots.length);
  assert.equal(t[1].n, expected.snapshots.length);
  assert.equal(t[2].n, expected.shear_rows);
  const kp1 = await page.evaluate(() => document.getElementById('fig-percolation-strain').data[0].y);
  assert.deepEqual(kp1, expected.snapshots.map((s) => s.k_plus_1));
  assert.equal((await traces('fig-k-vs-fc'))[0].n, expected.snapshots.length);
  assert.equal((await traces('fig-forces-strain')).length, 3);
});

test('snapshot figures: P(F/F_mean) in 100 bins, percolation curve, cluster shapes', async () => {
  assert.equal((await traces('fig-force-distribution'))[0].n, 100);
  const curve = await traces('fig-percolation-curve');
  assert.equal(curve.length, 2);
  assert.equal(curve[0].n, 41);
  const last = expected.snapshots[expected.snapshots.length - 1];
  assert.equal((await traces('fig-cluster-shapes'))[0].n, last.thresholds[0].spanning_clusters);
});

test('tables and configuration are shown', async () => {
  const rows = await page.evaluate(() => ['table1', 'table2'].map((id) => document.querySelectorAll(`#${id} tbody tr`).length));
  assert.deepEqual(rows, [1, 1]);
  assert.match(await page.textContent('#config-text'), /normal_stress_pa = 15000000/);
});

test('Table 2 headers are words with units, not the CSV column names', async () => {
  const headers = await page.$$eval('#table2 th', (th) => th.map((h) => h.textContent));
  assert.equal(headers.length, 15);
  for (const raw of ['Fc_abs_mean', 'Kp1_std', 'F_max_max', 'step_increment']) assert.ok(!headers.includes(raw), raw);
  for (const unit of ['F_mean (N)', 'F_c mean (N)', 'F_c stdev (N)', 'K+1 mean (particles)', 'K+1 stdev (particles)']) {
    assert.ok(headers.includes(unit), `${unit} in ${headers.join(' | ')}`);
  }
  assert.ok(headers.some((h) => h.startsWith('F_c(rel)') && !/\(N\)/.test(h)), 'F_c(rel) without a unit');
});

test('at 1400 px the page does not scroll sideways and the configuration wraps in its box', async () => {
  const overflow = await horizontalOverflow(page);
  assert.equal(overflow.viewport, 1400);
  assert.equal(overflow.page, 0, `the page scrolls ${overflow.page} px sideways`);
  const config = await page.$eval('#config-text', (el) => [el.scrollWidth, el.clientWidth]);
  assert.ok(config[0] <= config[1], `configuration text ${config[0]} px wide in a ${config[1]} px box`);
});

test('every tick label of every figure is its tick value', async () => {
  const { checked, bad } = await tickLabelMismatches(page);
  assert.ok(checked > 60, `${checked} tick labels read`);
  assert.deepEqual(bad, []);
});

test('no radial label of the roses sits on an outline', async () => {
  assert.deepEqual(await polarLabelsOnData(page, ['fig-orientation-xz', 'fig-orientation-xy']), []);
});

test('every figure can be exported as PNG and SVG', async () => {
  const ids = await page.evaluate(() => Object.keys(window.gougeReport.figures));
  assert.equal(ids.length, 10);
  for (const id of ids) {
    const buttons = await page.evaluate((i) => ['Download plot as SVG', 'Download plot as a png'].map((t) =>
      document.querySelectorAll(`#${i} .modebar-btn[data-title="${t}" i]`).length), id);
    assert.deepEqual(buttons, [1, 1], id);
  }
  const [svg, png] = await page.evaluate(async () => [await window.gougeReport.toImage('fig-mechanics', 'svg'),
    await window.gougeReport.toImage('fig-k-vs-fc', 'png')]);
  assert.match(svg, /^data:image\/svg\+xml/);
  assert.match(png, /^data:image\/png;base64,/);
});

const nonBlankPixels = () => litPixelCount(page);

test('3D view renders the network in the side and the top view', async () => {
  for (const which of ['side', 'top', 'orbit']) {
    await page.evaluate((w) => window.gougeReport.setView(w), which);
    // The box's edges alone light pixels too: the network must add to them.
    const withNetwork = await nonBlankPixels();
    await page.evaluate(() => { const g = window.gougeReport; g.setThreshold(2 * g.view.meta.f_max_n, 'all'); }); // none
    const boxOnly = await nonBlankPixels();
    await page.evaluate(() => window.gougeReport.setThresholdRel(0, 'all'));
    assert.ok(withNetwork - boxOnly > 500, `${which}: ${withNetwork - boxOnly} pixels lit by the network`);
  }
});

test('side and top views are orthographic and the network fills them; the 3D view is in perspective', async () => {
  for (const which of ['side', 'top']) {
    const fill = await networkFill(page, which);
    assert.ok(fill.orthographic, `${which} view orthographic`);
    // The fixture's network runs plate to plate and across the cell: it spans the limiting
    // dimension of the view but for the margin, and never more than the view.
    assert.ok(Math.max(fill.width, fill.height) > 0.75, `${which}: network spans ${fill.width} x ${fill.height} of the view`);
    assert.ok(fill.width <= 1 && fill.height <= 1);
  }
  const orbit = await networkFill(page, 'orbit');
  assert.ok(!orbit.orthographic);
  assert.ok(Math.max(orbit.width, orbit.height) > 0.5, `3D: network spans ${orbit.width} x ${orbit.height}`);
});

test('the 3D view has an axis triad and a force scale in newtons', async () => {
  for (const which of ['side', 'orbit']) {
    await page.evaluate((w) => window.gougeReport.setView(w), which);
    assert.ok(await triadPixels(page, 150) > 100, `${which}: the triad's white arrows in the lower left corner`);
  }
  await page.evaluate(() => window.gougeReport.setView('side'));
  const last = expected.snapshots[expected.snapshots.length - 1];
  await page.evaluate((k) => window.gougeReport.setNetwork(k), expected.snapshots.length - 1);
  const scale = await page.textContent('#net-scale');
  assert.match(scale, new RegExp(`F_max = ${Number(last.f_max.toPrecision(3))} N`), scale);
  // The scale's F_max line is as wide on the screen as a cylinder at F_max, i.e. the mean gouge
  // particle radius (docs/report.md), at the side view's pixels per metre: the box's length in x
  // as drawn, over the fixture's box length.
  // (the scale is redrawn by the view's next render, an animation frame after setView: wait
  // for it, or the line may still be the orbit view's)
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const edges = await boxEdgesExtent(page, 150);
  const line = await page.$eval('#net-scale .scale-line', (el) => el.getBoundingClientRect().height);
  const cssPerMetre = edges.span / (expected.box.hi[0] - expected.box.lo[0]) * edges.cssWidth / edges.canvasWidth;
  const cylinder = cssPerMetre * last.mean_gouge_radius;
  assert.ok(Math.abs(line - cylinder) < 0.03 * cylinder + 1.5, `F_max line ${line} px, cylinder ${cylinder} px`);
});

// A threshold halfway between two neighbouring forces, so that float rounding cannot matter.
function between(forces, k) {
  const f = [...forces].sort((a, b) => b - a);
  return 0.5 * (f[k] + f[k + 1]);
}

test('slider draws exactly the contacts with F >= F_t, in every embedded snapshot', async () => {
  for (let s = 0; s < expected.snapshots.length; s++) {
    const snap = expected.snapshots[s];
    await page.evaluate((k) => window.gougeReport.setNetwork(k), s);
    // The analysis network file holds F >= F_cut; the one built from the snapshot holds all.
    const forces = snap.network_file ? snap.network_force : snap.force;
    for (const k of [0, 5, Math.floor(forces.length / 3), forces.length - 2]) {
      const ft = between(forces, k);
      const drawn = await page.evaluate(([rel]) => window.gougeReport.setThresholdRel(rel, 'all'), [ft / snap.f_max]);
      assert.equal(drawn.cylinders, forces.filter((f) => f >= ft).length, `snapshot ${snap.step}, F_t=${ft}`);
    }
  }
});

test('at F_c and below, spanning mode draws the spanning clusters of the analysis labels', async () => {
  for (let s = 0; s < expected.snapshots.length; s++) {
    const snap = expected.snapshots[s];
    await page.evaluate((k) => window.gougeReport.setNetwork(k), s);
    for (const t of snap.thresholds) {
      const drawn = await page.evaluate(([ft]) => window.gougeReport.setThreshold(ft, 'spanning'), [t.F_t]);
      assert.deepEqual(drawn.spanningSizes, t.spanning_sizes, `snapshot ${snap.step} ${t.name}`);
      assert.equal(drawn.faintCylinders, 0);
      if (snap.spanning_contacts_at) assert.equal(drawn.spanningCylinders, snap.spanning_contacts_at[t.name]);
    }
    const atFc = await page.evaluate(([ft]) => window.gougeReport.setThreshold(ft, 'spanning'), [snap.f_c]);
    assert.equal(atFc.spanningSizes[0], snap.k_plus_1);
    // Just above F_c nothing spans.
    const above = await page.evaluate(([ft]) => window.gougeReport.setThreshold(ft * (1 + 1e-9), 'spanning'), [snap.f_c]);
    assert.equal(above.spanningClusters, 0);
  }
});
