// End-to-end test of the page's calibration section (www/calibration.js): the system's
// Chromium, driven by playwright-core, against scripts/serve.py on 127.0.0.1, as e2e.test.mjs.
//
// What is compared with what:
// - the result the section shows (window.padsCalibration.shown(), computed by Pads.calibration
//   in the page's calibration worker) against the native CLI's `pads calibration --format json`
//   on the same document, every number of the JSON (σ ratios, information eigenvalues and rank,
//   null residuals, contributions, the σ(t) history; counts and texts exactly). Tolerance: 1e-9
//   relative plus 1e-12 absolute. The wasm and native builds run the same Rust; they differ
//   only in libm's last bit (sin, cos, exp of the orbit and the transition matrices), which the
//   18-state filter carries through ~100 updates to ~3e-12 relative at most (measured); 1e-9
//   leaves room and still catches any difference of input or model. Two kinds of figure are
//   round-off by design and compared on their own scale: the information's eigenvalues of the
//   null space (~1e-16 of the largest: all eigenvalues to 1e-9 of the largest) and the null
//   residuals (~1e-15: the absolute 1e-12); and the time of the best σ ratio of a barely
//   determined state (best ratio > 0.99: its ratio is flat to 1 % over the run, so where it is
//   smallest is decided by round-off; its ratio itself is compared). The tables' cells against
//   the same CLI numbers at their printed precision (3 decimals);
// - add a manoeuvre in the editor: the document (and the link) gets it, the result changes (the
//   roll scale factor becomes observable) and equals the CLI on the new
//   document; remove it: the result equals the first one again;
// - a negative rate is accepted (as the core allows); a rate of 20°/s and a negative prior are
//   refused in words at their control (the control's name, the allowed range from the engine's
//   rules, the value entered) and the result on screen stays the last valid one;
// - the downloads (CSV of the observability table, SVG of the chart) hold the figures shown;
// - at 390 × 844 px: the section computes and draws its chart without an error, its tables fit
//   or scroll inside their box, and the page does not scroll sideways;
// - a long run (10 days of LEO sightings, ~11 500 updates, seconds in the worker): its progress
//   bar takes values strictly between 0 and 1, never going back, and ends at 1; Cancel during
//   such a run stops it (the worker is terminated: no more progress, the status stays
//   "Cancelled." and the result shown stays the last one).
// Screenshots: target/e2e/calibration-*.png.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, OUT, PADS, pollUntil, startServer } from './lib.mjs';


let server;
let baseUrl;
let userDataDir;
let context;
let page;
const consoleErrors = [];

/** Polls `f` in the page until it returns a truthy value; that value. */
const until = (f, arg, what, timeoutMs = 90_000) => pollUntil(page, f, arg, what, timeoutMs);

const ready = async () => {
  await page.waitForSelector('body[data-ready="true"]', { timeout: 90_000 });
  await page.evaluate(() => window.padsSections.loadAll()); // every section (www/lazy.js)
};

/** The CLI's calibration JSON of a document. */
const cli = (doc) => JSON.parse(execFileSync(PADS, ['calibration', '--format', 'json'], {
  input: JSON.stringify(doc), encoding: 'utf8', maxBuffer: 64 << 20,
}));

/** Waits until every view is drawn and the section shows the result of the document drawn;
 *  that result and document. */
async function shownResult() {
  await page.locator('[data-testid="calibration"]').scrollIntoViewIfNeeded();
  return until(() => {
    const s = window.padsState;
    const c = window.padsCalibration.shown();
    if (s.renderedRevision !== s.revision || !s.lastValid || !c) return null;
    return c.doc === JSON.stringify(s.lastValid) && !window.padsCalibration.busy()
      ? { result: c.result, doc: s.lastValid } : null;
  }, null, 'the calibration result of the document drawn');
}

/** A state whose best σ ratio is above this is barely determined (module header). */
const FLAT_RATIO = 0.99;

/** Every number of `got` equals `want` (module header's tolerance); keys and texts exactly. */
function assertSame(got, want, where = 'result', scale = 0) {
  if (typeof want === 'number') {
    assert.equal(typeof got, 'number', where);
    const tol = 1e-9 * Math.max(Math.abs(got), Math.abs(want), scale) + 1e-12;
    assert.ok(Math.abs(got - want) <= tol, `${where}: page ${got}, CLI ${want}`);
    return;
  }
  if (want === null || typeof want !== 'object') {
    assert.equal(got, want, where);
    return;
  }
  assert.equal(Array.isArray(got), Array.isArray(want), where);
  assert.deepEqual(Object.keys(got).sort(), Object.keys(want).sort(), where);
  for (const k of Object.keys(want)) {
    // A barely determined state's σ ratio is flat to ~1 % over the run: where it is smallest
    // is decided by round-off (module header).
    if (k === 'best_ratio_t_s' && want.best_sigma_ratio > FLAT_RATIO) continue;
    // The eigenvalues of the null space are round-off of the largest: compared on its scale.
    const s = k === 'scaled_eigenvalues' ? Math.max(...want[k].map(Math.abs)) : scale;
    assertSame(got[k], want[k], `${where}.${k}`, s);
  }
}

/** The observability table's cells as shown. */
const stateRows = () => page.$$eval('[data-testid="cal-states"] tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));

before(async () => {
  mkdirSync(OUT, { recursive: true });
  ({ proc: server, url: baseUrl } = await startServer());
  userDataDir = mkdtempSync(path.join(tmpdir(), 'pads-calibration-'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM, headless: true, viewport: { width: 1440, height: 900 },
    args: ['--no-sandbox', '--disable-gpu'], acceptDownloads: true,
  });
  page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
});

after(async () => {
  await context?.close();
  server?.kill();
  if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
});

test('the section equals pads calibration; add and remove a manoeuvre; downloads', async () => {
  await page.goto(baseUrl);
  await ready();
  // A document with its own section (a pitch manoeuvre turning the negative way) by link.
  const base = await page.evaluate(() => window.padsEngine.call('defaultScenario'));
  const doc = {
    ...base,
    calibration: { gyro_scale_factor_sigma_ppm: 200, maneuvers: [{ start_s: 3600, axis: 'pitch', rate_deg_per_s: -0.5, turns: 1 }] },
  };
  await page.goto(`${baseUrl}#s=${encodeURIComponent(JSON.stringify(doc))}`);
  await page.reload();
  await ready();
  const first = await shownResult();
  assert.deepEqual(first.doc.calibration, doc.calibration);
  const want = cli(first.doc);
  console.log(`calibration on the page: ${await page.textContent('[data-testid="cal-status"]')}`);
  assertSame(first.result, want);
  // The controls show the document.
  assert.equal(await page.inputValue('#cal-sf-sigma'), '200');
  assert.equal(await page.inputValue('#cal-m0-rate-deg-per-s'), '-0.5');
  assert.equal(await page.inputValue('#cal-m0-axis'), 'pitch');
  // The tables at their printed precision.
  const rows = await stateRows();
  assert.equal(rows.length, 12);
  want.states.forEach((s, i) => {
    assert.equal(rows[i][0], s.state);
    assert.equal(rows[i][4], s.final_sigma.toFixed(3), `${s.state} final σ`);
    assert.equal(rows[i][5], s.sigma_ratio.toFixed(3), `${s.state} ratio`);
    assert.equal(rows[i][7], s.observable ? 'yes' : 'no');
  });
  assert.equal(await page.textContent('[data-testid="cal-rank"]'), `${want.information.rank} of 18`);
  const nulls = await page.$$eval('[data-testid="cal-nulls"] tbody tr', (trs) => trs.length);
  assert.equal(nulls, want.information.null_checks.length);
  const total = await page.$$eval('[data-testid="cal-contributions"] tbody tr.total td', (tds) => tds.map((t) => t.textContent));
  assert.deepEqual(total.slice(0, 3), want.contributions.total_rms_arcsec.map((x) => x.toFixed(3)));
  // The budget rows it feeds: the budget of the same document, row for row.
  const budget = JSON.parse(execFileSync(PADS, ['budget'], { input: JSON.stringify(first.doc), encoding: 'utf8' }));
  const fed = await page.$$eval('[data-testid="cal-budget"] tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.firstChild?.textContent ?? '')));
  for (const name of ['alignment stability', 'scale factor stability', 'tracker alignment']) {
    const r = budget.rows.find((x) => x.name === name);
    const shown = fed.find((x) => x[0] === name);
    assert.ok(r && shown, name);
    assert.deepEqual(shown.slice(1, 4), r.sigma_arcsec.map((x) => x.toFixed(3)), name);
  }
  // Downloads: the observability CSV holds the CLI's figures, the chart's SVG its caption.
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('[data-cal-download="states:csv"]')]);
  const csvText = readFileSync(await csv.path(), 'utf8').split('\n');
  assert.equal(csvText[0], 'state,group,unit,prior_sigma,open_loop_sigma,final_sigma,sigma_ratio,best_sigma_ratio,best_ratio_t_s,observable');
  assert.equal(Number(csvText[1].split(',').at(-4)), first.result.states[0].sigma_ratio);
  await until(() => document.querySelector('[data-cal-download="chart:svg"]') && !document.querySelector('[data-cal-download="chart:svg"]').disabled, null, 'SVG enabled');
  const [svg] = await Promise.all([page.waitForEvent('download'), page.click('[data-cal-download="chart:svg"]')]);
  assert.match(readFileSync(await svg.path(), 'utf8'), /In-flight calibration: σ of the calibration states, 1 manoeuvre\(s\)/);
  await page.screenshot({ path: path.join(OUT, 'calibration-desktop.png'), fullPage: false });

  // Add a manoeuvre (roll, after the first): the document, the link and the result follow.
  await page.click('[data-testid="cal-maneuver-add"]');
  const added = await shownResult();
  assert.equal(added.doc.calibration.maneuvers.length, 2);
  assert.equal(added.doc.calibration.maneuvers[1].axis, 'roll');
  assert.match(decodeURIComponent(await page.evaluate(() => location.hash)), /"axis":"roll"/);
  assertSame(added.result, cli(added.doc));
  const roll = (r) => r.states.find((s) => s.state === 'gyro scale factor, roll');
  assert.ok(roll(added.result).best_sigma_ratio < roll(first.result).best_sigma_ratio, 'roll scale factor better determined');
  assert.deepEqual([roll(first.result).observable, roll(added.result).observable], [false, true], 'roll scale factor observable');
  // Remove it again: the first result.
  await page.locator('[data-testid="cal-maneuver-remove"]').nth(1).click();
  const removed = await shownResult();
  assert.deepEqual(removed.doc.calibration, doc.calibration);
  assertSame(removed.result, first.result);
  assert.deepEqual(consoleErrors, []);
});

test('bad input is refused in words at its control; a negative rate is accepted', async () => {
  const before = await shownResult();
  const rules = new Map((await page.evaluate(() => window.padsEngine.call('rules'))).map((r) => [r.field, r]));
  await page.fill('#cal-m0-rate-deg-per-s', '20');
  const msg = await until(() => document.getElementById('cal-m0-rate-deg-per-s-error')?.textContent || null, null, 'the rate error');
  assert.ok(msg.startsWith('Manoeuvre 1 rate must be '), msg);
  assert.ok(msg.includes('you entered 20'), msg);
  // The range in words (controls.js allowedInWords) from the rule: e.g. −10 ≤ x ≤ 10 deg/s.
  const rr = rules.get('calibration.maneuvers[].rate_deg_per_s');
  assert.ok(msg.includes(`must be between ${String(rr.min).replace('-', '−')} and ${rr.max} ${rr.unit}; you entered 20.0.`), msg);
  assert.equal(await page.getAttribute('#cal-m0-rate-deg-per-s', 'aria-invalid'), 'true');
  await page.fill('#cal-m0-rate-deg-per-s', '-2');
  await until(() => document.getElementById('cal-m0-rate-deg-per-s-error')?.textContent === '', null, 'the error cleared');
  const negative = await shownResult();
  assert.equal(negative.result.config.maneuvers[0].rate_deg_per_s, -2);
  assert.notDeepEqual(negative.result.states, before.result.states);
  await page.fill('#cal-sf-sigma', '-1');
  const prior = await until(() => document.getElementById('cal-sf-sigma-error')?.textContent || null, null, 'the prior error');
  const rule = rules.get('calibration.gyro_scale_factor_sigma_ppm');
  assert.ok(prior.startsWith('Gyro scale-factor prior must be ') && prior.includes(`${rule.max} ${rule.unit}; you entered -1`), prior);
  // The result on screen stays the last valid one.
  const c = await page.evaluate(() => window.padsCalibration.shown());
  assert.equal(c.result.config.maneuvers[0].rate_deg_per_s, -2);
  await page.fill('#cal-sf-sigma', '');
  await shownResult();
  assert.deepEqual(consoleErrors, []);
});

test('phone width 390 px: computed, chart drawn, tables not cut', async () => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.reload();
  await ready();
  await shownResult();
  await until(() => window.padsCharts.charts.get('calibration').showing === 'canvas', null, 'the chart drawn');
  const problems = await page.evaluate(() => {
    const out = [];
    const section = document.querySelector('[data-testid="calibration"]');
    if (section.querySelector('[data-testid="chart-error"]:not([hidden])')) out.push('chart error');
    for (const wrap of section.querySelectorAll('.table-wrap')) {
      const overflowX = getComputedStyle(wrap).overflowX;
      if (wrap.scrollWidth > wrap.clientWidth + 1 && !['auto', 'scroll'].includes(overflowX)) out.push(`${wrap.firstElementChild.dataset.testid}: cut off`);
      if (wrap.getBoundingClientRect().right > window.innerWidth + 1) out.push(`${wrap.firstElementChild.dataset.testid}: beyond the screen`);
    }
    if (document.documentElement.scrollWidth > window.innerWidth + 1) out.push('the page scrolls sideways');
    return out;
  });
  assert.deepEqual(problems, []);
  await page.locator('[data-testid="calibration"]').screenshot({ path: path.join(OUT, 'calibration-phone.png') });
  assert.deepEqual(consoleErrors, []);
});

test('a long run shows its progress; Cancel stops it', async () => {
  await page.setViewportSize({ width: 1440, height: 900 });
  const base = await page.evaluate(() => window.padsEngine.call('defaultScenario'));
  // 10 days in a 500 km orbit: ~11 500 updates of the 18-state filter (the core reports every
  // ~1 %; the worker forwards a report at most every 50 ms).
  const doc = { ...base, orbit: { preset: 'leo500' }, filter: { ...base.filter, duration_s: 10 * 86400 }, calibration: {} };
  await page.goto(`${baseUrl}#s=${encodeURIComponent(JSON.stringify(doc))}`);
  await page.reload();
  await ready();
  const first = await shownResult();
  assert.ok(first.result.updates > 10_000, `${first.result.updates} updates`);
  /** Records every value the progress bar takes (null: indeterminate); with `cancelAtFraction`
   *  clicks Cancel at the first value strictly between 0 and 1. */
  const watch = (cancelAtFraction) => page.evaluate((cancel) => {
    const el = /** @type {HTMLProgressElement} */ (document.getElementById('cal-progress'));
    const w = { values: [], cancelledAt: -1 };
    window.calProgressWatch?.observer.disconnect();
    w.observer = new MutationObserver(() => {
      const v = el.hasAttribute('value') ? el.value : null;
      w.values.push(v);
      if (cancel && w.cancelledAt < 0 && v !== null && v > 0 && v < 1) {
        w.cancelledAt = w.values.length;
        document.getElementById('cal-cancel').click();
      }
    });
    w.observer.observe(el, { attributes: true, attributeFilter: ['value'] });
    window.calProgressWatch = w;
  }, cancelAtFraction);
  const watched = () => page.evaluate(() => ({ values: window.calProgressWatch.values, cancelledAt: window.calProgressWatch.cancelledAt }));

  // An edit recomputes: the bar shows fractions of the run, in order, then 1.
  await watch(false);
  const t0 = Date.now();
  await page.fill('#cal-sf-sigma', '150');
  const second = await shownResult();
  const ms = Date.now() - t0;
  assert.equal(second.doc.calibration.gyro_scale_factor_sigma_ppm, 150);
  const { values } = await watched();
  const fractions = values.filter((v) => v !== null && v > 0 && v < 1);
  console.log(`calibration of ${second.result.updates} updates in ${ms} ms: progress ${JSON.stringify(values.map((v) => (v === null ? v : Number(v.toFixed(3)))))}`);
  assert.ok(fractions.length >= 1, `a value strictly between 0 and 1: ${JSON.stringify(values)}`);
  const shownValues = values.filter((v) => v !== null);
  assert.ok(shownValues.every((v, i) => i === 0 || v >= shownValues[i - 1]), `never backwards: ${JSON.stringify(values)}`);
  assert.equal(values.at(-1), 1, 'done');
  assert.equal(await page.isDisabled('#cal-cancel'), true);

  // Another edit, cancelled at its first fraction: the worker stops (no more progress), the
  // status stays "Cancelled." and the result shown stays the last one.
  await watch(true);
  await page.fill('#cal-sf-sigma', '160');
  await until(() => window.calProgressWatch.cancelledAt > 0, null, 'a fraction, then Cancel');
  assert.equal((await page.textContent('[data-testid="cal-status"]')).trim(), 'Cancelled.');
  assert.equal(await page.evaluate(() => window.padsCalibration.busy()), false);
  assert.equal(await page.isDisabled('#cal-cancel'), true);
  const atCancel = (await watched()).values.length;
  await page.waitForTimeout(3000);
  const after = await watched();
  // Only the bar's reset by Cancel itself (to the result shown) after the click.
  assert.ok(after.values.length <= atCancel + 1, `no progress after Cancel: ${JSON.stringify(after.values.slice(after.cancelledAt))}`);
  assert.ok(after.values.slice(after.cancelledAt).every((v) => v === 1), JSON.stringify(after.values));
  assert.equal((await page.textContent('[data-testid="cal-status"]')).trim(), 'Cancelled.');
  const still = await page.evaluate(() => window.padsCalibration.shown());
  assert.equal(still.doc, JSON.stringify(second.doc), 'the last result stays');
  assert.equal(await page.evaluate(() => window.padsCalibration.busy()), false);
  assert.deepEqual(consoleErrors, []);
});
