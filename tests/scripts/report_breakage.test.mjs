// Browser test of the report's section of breakable grains (docs/report.md, web/src/breakage.js):
// the synthetic run of make_fixture_run.py without bonds keeps it hidden; given bond columns in
// timeseries.csv, analysis/fragments.csv with fragment tables and network levels in
// snapshots.jsonl (values made here), the page draws each of them as written.
// Run by CTest: node --test tests/scripts/report_breakage.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { GOUGE, SOURCE, openPage } from './browser_page.mjs';

let dir, run;
const ready = () => window.gougeReport && (window.gougeReport.ready || window.gougeReport.error);
const figure = (page, id) => page.evaluate((i) => {
  const gd = document.getElementById(i);
  return gd && gd.data ? gd.data.map((t) => ({ name: t.name, x: t.x, y: t.y })) : null;
}, id);

before(() => {
  dir = mkdtempSync(join(tmpdir(), 'gouge-breakage-report-'));
  run = join(dir, 'fixture_run');
  execFileSync('/usr/bin/python3', [join(SOURCE, 'tests/scripts/make_fixture_run.py'), run]);
});

after(() => { if (dir) rmSync(dir, { recursive: true, force: true }); });

test('a run without bonds keeps the section hidden', async () => {
  execFileSync(GOUGE, ['report', run]);
  const { browser, page, problems } = await openPage(join(run, 'report.html'), ready);
  try {
    assert.equal(await page.evaluate(() => window.gougeReport.error || null), null);
    assert.deepEqual(problems, []);
    assert.equal(await page.evaluate(() => document.getElementById('breakage').hidden), true);
    assert.equal(await figure(page, 'fig-breakage-strain'), null);
  } finally { await browser.close(); }
});

test('a run with bonds gets bonds broken, D, the sizes and the network levels as written', async () => {
  // timeseries.csv: 1000 bonds, k of them broken by row k (a third in tension).
  const lines = readFileSync(join(run, 'timeseries.csv'), 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  const stage = header.indexOf('stage'), strainCol = header.indexOf('shear_strain');
  const shear = [];
  const rows = lines.slice(1).map((line, k) => {
    const c = line.split(',');
    const tension = Math.floor(k / 3), sh = k - tension;
    if (c[stage] === 'shear') shear.push({ strain: +c[strainCol], all: (100 * k) / 1000, tension: (100 * tension) / 1000 });
    return `${line},${1000 - k},${tension},${sh}`;
  });
  writeFileSync(join(run, 'timeseries.csv'),
    [`${lines[0]},intact_bonds,broken_bonds_tension,broken_bonds_shear`, ...rows].join('\n') + '\n');
  // snapshots.jsonl: two levels each; fragments.csv and a table for every snapshot.
  const jsonl = readFileSync(join(run, 'analysis', 'snapshots.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  const cols = 'step,time_s,shear_strain,gouge_particles,intact_bonds,fragments,largest_fragment_particles,'
    + 'largest_fragment_mass_fraction,D,D_error,x_min_m,n_tail,ks_distance,D_lsq,lognormal_mu,lognormal_sigma,'
    + 'loglik_ratio,vuong_z,vuong_p,grains,broken_grains,splitting_grains,abrasion_grains,splitting_share,'
    + 'splitting_area_share,file';
  const fr = [cols];
  mkdirSync(join(run, 'analysis', 'fragments'), { recursive: true });
  const diameters = [4e-4, 3e-4, 3e-4, 2e-4, 1e-4];
  jsonl.forEach((o, k) => {
    o.network_levels = [
      { level: 'contacts', F_c: 2, F_c_rel: 0.5 + 0.01 * k, K_plus_1: 10 + k, K_plus_1_particles: 10 + k },
      { level: 'fragments', F_c: 3, F_c_rel: 0.4 + 0.01 * k, K_plus_1: 3, K_plus_1_particles: 30 + k }];
    const name = `snapshot_${String(o.step).padStart(12, '0')}`;
    fr.push([o.step, 0, o.shear_strain, 100, 50, 5, 20, 0.2, 2.5 + 0.1 * k, 0.2, 2e-4, 4, 0.05, 2.1 + 0.1 * k,
      0, 0, 0, 0, 0, 10, 3, 2, 1, 0.5, '', `snapshots/${name}.h5`].join(','));
    writeFileSync(join(run, 'analysis', 'fragments', `${name}.csv`),
      'rank,particles,volume_m3,diameter_m\n' + diameters.map((d, r) => `${r + 1},1,1,${d}`).join('\n') + '\n');
  });
  writeFileSync(join(run, 'analysis', 'snapshots.jsonl'), jsonl.map((o) => JSON.stringify(o)).join('\n') + '\n');
  writeFileSync(join(run, 'analysis', 'fragments.csv'), fr.join('\n') + '\n');
  execFileSync(GOUGE, ['report', run]);

  const { browser, page, problems } = await openPage(join(run, 'report.html'), ready);
  try {
    assert.equal(await page.evaluate(() => window.gougeReport.error || null), null);
    assert.deepEqual(problems, []);
    assert.equal(await page.evaluate(() => document.getElementById('breakage').hidden), false);
    const strain = await figure(page, 'fig-breakage-strain');
    const by = (name) => strain.find((t) => t.name === name);
    // (the page's numbers have 6 significant digits)
    const near = (a, b) => Math.abs(a - b) <= 1e-5 * Math.max(1, Math.abs(b));
    assert.equal(by('broken bonds: all').x.length, shear.length);
    by('broken bonds: all').x.forEach((v, k) => assert.ok(near(v, shear[k].strain), `row ${k}`));
    by('broken bonds: all').y.forEach((v, k) => assert.ok(near(v, shear[k].all), `row ${k}: ${v}`));
    by('in tension').y.forEach((v, k) => assert.ok(near(v, shear[k].tension), `row ${k}: ${v}`));
    assert.deepEqual(by('D (max. likelihood)').y, jsonl.map((_, k) => +(2.5 + 0.1 * k).toPrecision(6)));
    assert.deepEqual(by('D (least squares)').y, jsonl.map((_, k) => +(2.1 + 0.1 * k).toPrecision(6)));

    const sizes = await figure(page, 'fig-size-distribution');
    const counts = sizes.filter((t) => t.name.startsWith('γ'));
    assert.equal(counts.length, Math.min(4, jsonl.length));
    for (const t of counts) {
      assert.deepEqual(t.x, diameters.map((d) => d * 1e6));
      assert.deepEqual(t.y, [1, 3, 3, 4, 5]); // N(>=d), the tie counted twice
    }
    const fit = sizes.find((t) => t.name === 'fit D = 2.50');
    assert.ok(fit && Math.abs(fit.x[0] - 200) < 1e-9 && Math.abs(fit.y[0] - 4) < 1e-9);

    const levels = await figure(page, 'fig-network-levels');
    assert.deepEqual(levels.map((t) => t.name), ['F_c/F_max: contacts', 'K+1 (particles): contacts',
      'F_c/F_max: fragments', 'K+1 (particles): fragments']);
    assert.deepEqual(levels[3].y, jsonl.map((_, k) => 30 + k));
    levels[0].y.forEach((v, k) => assert.ok(Math.abs(v - (0.5 + 0.01 * k)) < 1e-9));
  } finally { await browser.close(); }
});
