// End-to-end test of the "Reproduce the report" guide (www/guide.js) and of the 1974 mode's
// account of its inputs and erratum (www/report-mode.js): the system's Chromium, driven by
// playwright-core, against scripts/serve.py on 127.0.0.1, as e2e.test.mjs.
//
// What is compared with what:
// - the one-click ("use the report's catalog, orbit and season") on a 1974-mode document with
//   Hipparcos, a date and the corrected GEO: the document then has the report's list, orbit and
//   spring, the link holds it, and the sightings per orbit and largest gap on the page equal
//   the printed Table 3-1 row "S, 3.5, ±45°, spring" (`pads table31 --format json`: the count
//   exactly, the gap to 1°, the table's whole degrees); Undo restores the document before it;
// - the erratum paragraph's numbers against `fidelityComparison` of the document on screen
//   (the same numbers at the table's 2 decimals, and the pitch verdict against 3.6″);
// - every guide step: its printed values against the core's transcription as the CLI prints it
//   (Table 3-1: `pads table31 --format json`; App. B.2: tests/fixtures/b2-rows.json; Table
//   3-5: `pads seed-report --table-3-5-only`), exactly; its computed values against the CLI
//   run on the step's scenario (`pads availability`, `pads covariance`) to 1e-9 relative (the
//   same code natively and in wasm; only the last bits of the libm may differ);
// - the B.2 markers: the attitude chart's SVG has the printed-σ legend entry and a ring per
//   printed value inside the view (3 per row) more than without the guide;
// - keyboard (ArrowRight/ArrowLeft, Enter on Next) and the phone width (390 × 844: the guide's
//   buttons in view, no horizontal scrolling). Screenshots: target/e2e/guide-*.png.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, OUT, PADS, ROOT, pollUntil, startServer } from './lib.mjs';


let server;
let baseUrl;
let userDataDir;
let context;
let page;
const consoleErrors = [];

const cli = (args, input) => execFileSync(PADS, args, { cwd: ROOT, input, encoding: 'utf8', maxBuffer: 64 << 20 });
const cliJson = (args, doc) => JSON.parse(cli(args, JSON.stringify(doc)));

/** Polls `f` in the page until it returns a truthy value; that value. */
const until = (f, arg, what, timeoutMs = 60_000) => pollUntil(page, f, arg, what, timeoutMs);

const settled = () => until(() => window.padsState.renderedRevision === window.padsState.revision, null, 'the page to draw');

/** Relative agreement of two numbers (1e-9). */
const close = (a, b, what) => assert.ok(Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b)), `${what}: page ${a}, CLI ${b}`);

before(async () => {
  mkdirSync(OUT, { recursive: true });
  ({ proc: server, url: baseUrl } = await startServer());
  userDataDir = mkdtempSync(path.join(tmpdir(), 'pads-guide-'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM, headless: true, viewport: { width: 1440, height: 900 },
    args: ['--no-sandbox', '--disable-gpu'],
  });
  page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  await page.goto(baseUrl);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 90_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
});

after(async () => {
  await context?.close();
  server?.kill();
  if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
});

test('1974 mode: the report\'s inputs listed, the one-click reproduces Table 3-1, undo', async () => {
  const doc = { fidelity: 'seed1974', catalog: 'hipparcos', orbit: { preset: 'geo' }, epoch_utc: '2026-06-01T00:00:00Z' };
  // The link put in the address bar: followed in place, then kept through a reload.
  await page.evaluate((d) => { location.hash = `#s=${encodeURIComponent(JSON.stringify(d))}`; }, doc);
  await until((d) => JSON.stringify(window.padsState.scenario) === d, JSON.stringify(doc), 'the link followed');
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { timeout: 90_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
  await settled();
  await page.waitForSelector('[data-testid="report-mode"]:not([hidden])');
  const differs = await page.$$eval('#report-inputs li[data-same="false"]', (xs) => xs.map((x) => x.dataset.input));
  for (const p of ['catalog', 'orbit.preset', 'sun_longitude_deg']) assert.ok(differs.includes(p), `${p} listed as differing: ${differs}`);
  await page.click('[data-testid="use-report-inputs"]');
  await until(() => window.padsState.scenario.catalog === 'seed1974' && window.padsState.renderedRevision === window.padsState.revision, null, 'the one-click');
  const s = await page.evaluate(() => window.padsState.scenario);
  assert.equal(s.fidelity, 'seed1974');
  assert.deepEqual(s.orbit, { preset: 'geo1974' });
  assert.equal(s.sun_longitude_deg, 0);
  assert.equal(s.epoch_utc, undefined);
  assert.ok((await page.evaluate(() => decodeURIComponent(location.hash))).includes('"catalog":"seed1974"'), 'the link holds the document');
  // The printed Table 3-1 row of this case, as the CLI prints it.
  const row = cliJson(['table31', '--format', 'json'], {}).find((r) => r.case.boresight === 'S' && r.case.mag_limit === 3.5
    && r.case.gimbal_freedom_deg === 45 && r.case.season === 'spring');
  assert.ok(row, 'the S ±45° spring row');
  const count = Number(await page.textContent('[data-testid="sighting-count"]'));
  assert.equal(count, row.case.printed_count);
  const gap = parseFloat(await page.textContent('[data-testid="max-gap"]'));
  assert.ok(Math.abs(gap - row.case.printed_max_gap_deg) <= 1, `largest gap ${gap}° vs printed ${row.case.printed_max_gap_deg}°`);
  assert.equal(await page.$$eval('#report-inputs li[data-same="false"]', (xs) => xs.length), 0, 'every input now the report\'s');
  // Undo: the document before the click.
  await page.click('[data-testid="undo-report-inputs"]');
  await until(() => window.padsState.scenario.catalog === 'hipparcos', null, 'undo');
  assert.deepEqual(await page.evaluate(() => window.padsState.scenario), doc);
});

test('the erratum paragraph carries the fidelity comparison\'s numbers', async () => {
  await page.selectOption('#fidelity', 'seed1974');
  await settled();
  const text = await until(() => {
    const t = document.getElementById('erratum').textContent;
    return t && window.padsState.renderedRevision === window.padsState.revision ? t : null;
  }, null, 'the erratum paragraph');
  const list = await page.evaluate(() => window.padsEngine.call('fidelityComparison', window.padsState.scenario));
  assert.match(text, /degrees and passes it to sin and cos/);
  for (const c of list) {
    assert.ok(text.includes(c.mean_sigma_arcsec.map((x) => x.toFixed(2)).join(' / ')), `${c.fidelity} σ in "${text}"`);
    assert.ok(text.includes(`${c.count} sightings`), `${c.fidelity} count`);
  }
  const pitch = list.find((c) => c.fidelity === 'corrected').mean_sigma_arcsec[1];
  const failsInPitch = text.includes('claim fails in') && text.includes(`pitch (${pitch.toFixed(2)}″)`);
  assert.equal(failsInPitch, pitch > 3.6, `pitch ${pitch} against 3.6″: "${text}"`);
});

test('the guide: every step\'s printed values are the core\'s, its computed ones the CLI\'s; B.2 rings', async () => {
  const t31 = cliJson(['table31', '--format', 'json'], {});
  const b2 = JSON.parse(readFileSync(path.join(ROOT, 'tests', 'fixtures', 'b2-rows.json'), 'utf8')).cases;
  const t35 = new Map(cli(['seed-report', '--table-3-5-only'], '').split('\n')
    .map((l) => l.split('|').map((c) => c.trim()))
    .filter((c) => /^\d+$/.test(c[1] || ''))
    .map((c) => [Number(c[1]), { attitude: c[5], bias: c[8] }]));
  const steps = await page.evaluate(() => window.padsEngine.call('guideSteps'));
  assert.equal(steps.length, t31.length + b2.length + t35.size);
  const plain = await page.evaluate(() => window.padsCharts.svg('attitude'));
  await page.click('[data-testid="guide-start"]');
  for (let i = 0; i < steps.length; i++) {
    const step = steps[i];
    await until((id) => window.padsGuide && window.padsGuide.step === id
      && window.padsState.renderedRevision === window.padsState.revision, step.id, `step ${step.id}`);
    assert.equal(await page.textContent('[data-testid="guide-counter"]'), `Step ${i + 1} of ${steps.length} · ${step.group}`);
    assert.deepEqual(await page.evaluate(() => window.padsState.scenario), step.scenario, `${step.id} loaded`);
    const c = await page.evaluate(() => window.padsGuide.comparison);
    const printed = c.rows.map((r) => r.printed.values);
    const computed = c.rows.map((r) => r.computed);
    if (step.group === 'Table 3-1') {
      const r = t31[i].case;
      const note = t31[i].note;
      const want = [];
      if (r.printed_count !== null) want.push([r.printed_count]);
      if (r.printed_max_gap_deg !== null) want.push([r.printed_max_gap_deg]);
      assert.deepEqual(printed, want, step.id);
      const a = cliJson(['availability'], step.scenario);
      const got = [];
      if (r.printed_count !== null) got.push([a.sightings.length]);
      if (r.printed_max_gap_deg !== null) got.push([a.gaps.max_deg]);
      computed.forEach((v, k) => close(v[0], got[k][0], `${step.id} row ${k}`));
      assert.equal(c.explanation, c.agreeing === c.rows.length ? '' : note, `${step.id} explanation`);
    } else if (step.group === 'App. B.2') {
      const fixture = b2.find((x) => x.case === step.b2_case);
      const rows = fixture.rows.filter((r) => r.T1 !== null && r.T2 !== null && r.T3 !== null);
      assert.deepEqual(printed, rows.map((r) => [r.T1, r.T2, r.T3]), step.id);
      const cov = cliJson(['covariance', '--dense-points', '0'], step.scenario);
      rows.forEach((r, k) => {
        const rec = cov.history.filter((h) => Math.abs(h.t_s - r.t) <= 0.06 && (r.idx === null || h.sighting_index + 1 === r.idx))
          .sort((x, y) => Math.max(...x.post_sigma_arcsec.map((v, j) => Math.abs(v - printed[k][j])))
            - Math.max(...y.post_sigma_arcsec.map((v, j) => Math.abs(v - printed[k][j]))))[0];
        assert.ok(rec, `${step.id} t = ${r.t}`);
        computed[k].forEach((v, j) => close(v, rec.post_sigma_arcsec[j], `${step.id} t = ${r.t} axis ${j}`));
      });
      // The printed σ drawn as rings: the legend entry, and 3 rings per printed row in view.
      const svg = await until(() => window.padsCharts.svg('attitude').then((s) => (s && s.includes('printed σ after update') ? s : null)), null, `${step.id} rings`);
      const rings = (x) => (x.match(/<circle/g) || []).length;
      assert.ok(rings(svg) - rings(plain || '') >= 3 * rows.length, `${step.id}: ${rings(svg)} circles for ${rows.length} rows`);
      // Most validated values agree at the printed precision (the core's B.2 tests: ≥ 98 %).
      assert.ok(c.agreeing >= 0.9 * c.rows.length, `${step.id}: ${c.agreeing} of ${c.rows.length} agree`);
    } else {
      const n = Number(step.id.replace('t35-r', ''));
      const row = t35.get(n);
      const parse = (t) => t.split('/').map(Number);
      assert.deepEqual(printed, [parse(row.attitude), parse(row.bias)], step.id);
      const cov = cliJson(['covariance', '--dense-points', '0'], step.scenario);
      computed[0].forEach((v, j) => close(v, cov.performance.mean_sigma_arcsec[j], `${step.id} σ axis ${j}`));
      computed[1].forEach((v, j) => close(v, cov.final_bias_sigma_deg_per_h[j], `${step.id} bias axis ${j}`));
    }
    // The table shows the same rows.
    assert.equal(await page.$$eval('#guide-rows tr', (trs) => trs.length), c.rows.length, `${step.id} table rows`);
    if (i === t31.length) await page.screenshot({ path: path.join(OUT, 'guide-b2-1440x900.png') });
    if (i < steps.length - 1) await page.click('[data-testid="guide-next"]');
  }
  assert.ok(await page.isDisabled('[data-testid="guide-next"]'), 'Next disabled at the last step');
  // The end removes the rings.
  await page.click('[data-testid="guide-end"]');
  await until(() => window.padsCharts.svg('attitude').then((s) => s && !s.includes('printed σ after update')), null, 'rings removed');
  assert.deepEqual(consoleErrors, []);
});

test('the guide by keyboard and at phone width', async () => {
  if (await page.isVisible('[data-testid="guide-end"]')) await page.click('[data-testid="guide-end"]');
  await page.click('[data-testid="guide-start"]');
  await until(() => document.getElementById('guide-counter').textContent.startsWith('Step 1 of'), null, 'step 1');
  await page.focus('[data-testid="guide-next"]');
  await page.keyboard.press('Enter');
  await until(() => document.getElementById('guide-counter').textContent.startsWith('Step 2 of'), null, 'Enter on Next');
  await page.keyboard.press('ArrowRight');
  await until(() => document.getElementById('guide-counter').textContent.startsWith('Step 3 of'), null, 'ArrowRight');
  await page.keyboard.press('ArrowLeft');
  await until(() => document.getElementById('guide-counter').textContent.startsWith('Step 2 of'), null, 'ArrowLeft');
  await page.setViewportSize({ width: 390, height: 844 });
  await page.locator('[data-testid="guide-next"]').scrollIntoViewIfNeeded();
  for (const id of ['guide-prev', 'guide-next', 'guide-end']) {
    const b = await page.locator(`[data-testid="${id}"]`).boundingBox();
    assert.ok(b && b.x >= 0 && b.x + b.width <= 390, `${id} inside the phone width: ${JSON.stringify(b)}`);
  }
  const wide = await page.evaluate(() => document.getElementById('card-guide').scrollWidth > document.getElementById('card-guide').clientWidth + 1);
  assert.ok(!wide, 'the guide card does not scroll sideways');
  await page.screenshot({ path: path.join(OUT, 'guide-390x844.png') });
  await page.setViewportSize({ width: 1440, height: 900 });
});
