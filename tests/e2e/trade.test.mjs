// End-to-end test of the page's Trade study view (www/trade-view.js): the system's Chromium,
// driven by playwright-core, against scripts/serve.py on 127.0.0.1, as e2e.test.mjs.
//
// What is compared with what:
// - 1-D and 2-D studies run to the end in the worker pool (every point of the plan computed,
//   the chart drawn on its canvas, the downloads enabled only then).
// - Hover: the readout's numbers against the engine's own `trade()` of that point (the shared
//   engine worker, a different `Pads` instance than the pool's) at the readout's printed
//   precision (4 significant digits: relative 5e-4 plus the last digit's half).
// - Click-to-load: the gimbal-freedom control shows the point's value and the page's sighting
//   count (the scenario views, recomputed through the ordinary edit path) equals the point's
//   sightings_per_orbit.
// - Cancel: the pool stops (no point is added after the cancel), fewer than all points done.
// - The definition in the link: a fresh browser profile opening the link shows the same inputs,
//   values, metric and axis (exactly); a reload without the link restores it from
//   localStorage.
// - Bad input: a value outside a field's rule is refused before running, in words naming the
//   field and its allowed range as the engine's tradeFields gives it; a malformed range names
//   the field too.
// - Downloads: the CSV has a row per point, the JSON every point, the SVG is the chart on screen.
// The 20×20 grid (gimbal freedom × gyro σ_v, default scenario) is timed with performance.now()
// in the page (printed and written to target/e2e/trade-timings.json; not an assertion).
// Screenshots at 1440×900 and 390×844 go to target/e2e/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, OUT, startServer } from './lib.mjs';

const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'];

let server;
let baseUrl;
const dirs = [];
let context;
let page;
const consoleErrors = [];

async function browserContext() {
  const dir = mkdtempSync(path.join(tmpdir(), 'pads-e2e-trade-'));
  dirs.push(dir);
  const ctx = await chromium.launchPersistentContext(dir, {
    executablePath: CHROMIUM, headless: true, args: ARGS, viewport: { width: 1440, height: 900 }, acceptDownloads: true,
  });
  const p = ctx.pages()[0] || await ctx.newPage();
  p.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  p.on('pageerror', (e) => consoleErrors.push(String(e)));
  return { ctx, p };
}

/** Opens the page and waits until it and the trade view's fields are ready. */
async function open(p, url) {
  await p.goto(url);
  await p.waitForSelector('body[data-ready="true"]', { timeout: 120_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await p.evaluate(() => window.padsSections.loadAll());
  await p.locator('#card-trade').scrollIntoViewIfNeeded();
  await p.waitForFunction(() => document.querySelectorAll('#trade-field-0 option').length > 5, null, { timeout: 60_000 });
}

/** Sets input `i` to a field and its values. */
async function setInput(i, fieldPath, values) {
  await page.selectOption(`#trade-field-${i}`, fieldPath);
  await page.fill(`#trade-values-${i}`, values);
  await page.dispatchEvent(`#trade-values-${i}`, 'change');
}

/** Runs the study and waits for its end; the page's info on it. */
async function runStudy() {
  await page.click('#trade-run');
  await page.waitForFunction(() => window.padsTrade.study && !window.padsTrade.study.running
    && window.padsTrade.study.done === window.padsTrade.study.total, null, { timeout: 180_000 });
  await page.waitForFunction(() => !document.getElementById('trade-csv').disabled);
  return page.evaluate(() => window.padsTrade.study);
}

/** Hovers the canvas at a fraction of its box and returns the readout as shown. */
async function hoverAt(fx, fy) {
  await page.locator('#chart-trade canvas').scrollIntoViewIfNeeded();
  const box = await page.locator('#chart-trade canvas').boundingBox();
  const before = await page.getAttribute('#trade-readout', 'data-index');
  await page.mouse.move(box.x + box.width * fx, box.y + box.height * fy);
  await page.waitForFunction((b) => {
    const el = document.getElementById('trade-readout');
    return el.dataset.index !== undefined && (el.dataset.index !== b || b === null) && el.childElementCount > 0;
  }, before, { timeout: 20_000 }).catch(() => {});
  return page.evaluate(() => {
    const el = document.getElementById('trade-readout');
    const rows = {};
    for (const tr of el.querySelectorAll('tr[data-metric]')) {
      rows[tr.dataset.metric] = [...tr.querySelectorAll('td')].slice(0, 3).map((td) => td.textContent);
    }
    return { index: Number(el.dataset.index), status: el.dataset.status, text: el.textContent, rows };
  });
}

/** The shown text of a metric value equals the engine's number at the printed precision. */
function assertShown(shown, value, what) {
  if (typeof value === 'boolean') {
    assert.equal(shown, value ? 'yes' : 'no', what);
    return;
  }
  const x = Number(shown);
  assert.ok(Number.isFinite(x), `${what}: "${shown}"`);
  const tol = Math.abs(value) * 5e-4 + 1e-12;
  assert.ok(Math.abs(x - value) <= tol, `${what}: shown ${shown}, engine ${value}`);
}

/** Every metric of the readout against the engine's trade() of the same point. */
async function checkReadout(r, defText) {
  assert.equal(r.status, 'computed', r.text);
  const chunk = await page.evaluate(([d, i]) => window.padsEngine.call('trade', d, { points: [i] }), [defText, r.index]);
  const m = chunk.points[0].metrics;
  assert.ok(m, 'the engine computed the point');
  const names = Object.keys(m);
  const metrics = (await page.evaluate((d) => window.padsEngine.call('tradePlan', d), defText)).metrics;
  assert.deepEqual([...names].sort(), [...metrics].sort(), 'every metric of the study');
  for (const name of names) {
    const shown = r.rows[name];
    assert.ok(shown, `${name} is in the readout`);
    const v = m[name];
    if (Array.isArray(v)) v.forEach((x, k) => assertShown(shown[k], x, `${name}[${k}]`));
    else assertShown(shown[0], v, name);
  }
}

async function downloaded(selector) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return readFileSync(await d.path());
}

before(async () => {
  mkdirSync(OUT, { recursive: true });
  const s = await startServer();
  server = s.proc;
  baseUrl = s.url;
  ({ ctx: context, p: page } = await browserContext());
});

after(async () => {
  if (context) await context.close();
  if (server) server.kill();
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
});

test('bad input is refused in words naming the field and its allowed range', async () => {
  await open(page, baseUrl);
  for (const id of ['#trade-svg', '#trade-png', '#trade-csv', '#trade-json']) {
    assert.equal(await page.isDisabled(id), true, `${id} disabled before a result`);
  }
  const fields = await page.evaluate(() => window.padsEngine.call('tradeFields', window.padsState.scenario));
  const freedom = fields.find((f) => f.path === 'tracker.gimbal_freedom_deg');
  await setInput(0, 'tracker.gimbal_freedom_deg', '30,200');
  await page.click('#trade-run');
  await page.waitForFunction(() => document.getElementById('trade-error').textContent !== '');
  let err = await page.textContent('#trade-error');
  assert.ok(err.includes(freedom.label) && err.includes('200') && err.includes(freedom.allowed), err);
  await setInput(0, 'tracker.gimbal_freedom_deg', '20:90');
  await page.click('#trade-run');
  // (The page clears the previous error when the run starts: wait for the new one.)
  await page.waitForFunction((e) => {
    const t = document.getElementById('trade-error').textContent;
    return t !== '' && t !== e;
  }, err);
  err = await page.textContent('#trade-error');
  assert.ok(err.includes(freedom.label), err);
  assert.equal(await page.evaluate(() => window.padsTrade.study), null, 'nothing ran');
});

test('1-D study: every point, hover readout equals the engine, downloads', async () => {
  await setInput(0, 'tracker.gimbal_freedom_deg', '20:90:10');
  await page.selectOption('#trade-metric', 'budget_total_arcsec');
  const s = await runStudy();
  assert.equal(s.total, 8);
  assert.equal(s.points.length, 8);
  const r = await hoverAt(0.5, 0.55);
  await checkReadout(r, s.defText);
  const csv = (await downloaded('#trade-csv')).toString('utf8').trim().split('\n');
  assert.equal(csv.length, 9, 'header and a row per point');
  assert.ok(csv[0].startsWith('index,tracker.gimbal_freedom_deg,'));
  const json = JSON.parse((await downloaded('#trade-json')).toString('utf8'));
  assert.equal(json.points.length, 8);
  const svg = (await downloaded('#trade-svg')).toString('utf8');
  assert.equal(svg, await page.evaluate(() => window.padsCharts.svg('trade')));
  assert.ok(svg.includes('Budget total (arcsec) over Gimbal freedom'));
});

test('the definition round-trips through the link and localStorage', async () => {
  await setInput(1, 'gyro.sigma_v_arcsec_per_sqrt_s', '0.05,0.1,0.2');
  await page.selectOption('#trade-metric', 'mean_sigma_arcsec');
  await page.selectOption('#trade-component', 'pitch');
  const form = async (p) => p.evaluate(() => [0, 1, 2].map((i) => [document.getElementById(`trade-field-${i}`).value,
    document.getElementById(`trade-values-${i}`).value]).concat([[document.getElementById('trade-metric').value,
    document.getElementById('trade-component').value]]));
  const want = await form(page);
  await page.waitForFunction(() => location.hash.includes('&t='));
  const url = page.url();
  const { ctx, p } = await browserContext();
  try {
    await open(p, url);
    assert.deepEqual(await form(p), want, 'from the link, in a fresh profile');
  } finally {
    await ctx.close();
  }
  await page.evaluate(() => { history.replaceState(null, '', location.pathname); });
  await open(page, baseUrl);
  assert.deepEqual(await form(page), want, 'from localStorage');
});

test('2-D study: partial draws, hover, click loads the design', async () => {
  await setInput(0, 'tracker.gimbal_freedom_deg', '20:90:10');
  await setInput(1, 'gyro.sigma_v_arcsec_per_sqrt_s', '0.05,0.1,0.2,0.4');
  await page.selectOption('#trade-metric', 'budget_total_arcsec');
  await page.selectOption('#trade-component', 'max');
  const drawsBefore = await page.evaluate(() => window.padsTrade.draws);
  const s = await runStudy();
  assert.equal(s.total, 32);
  const draws = await page.evaluate(() => window.padsTrade.draws) - drawsBefore;
  assert.ok(draws >= 2, `drawn as pieces arrived (${draws} draws)`);
  const r = await hoverAt(0.45, 0.6);
  await checkReadout(r, s.defText);
  const point = s.points.find((p) => p.index === r.index);
  await page.screenshot({ path: path.join(OUT, 'trade-1440x900.png') });
  await page.locator('#card-trade').screenshot({ path: path.join(OUT, 'trade-card-1440.png') });
  // Click: the design goes into the controls and the scenario views recompute for it.
  const rev = await page.evaluate(() => window.padsState.renderedRevision);
  await page.locator('#chart-trade canvas').scrollIntoViewIfNeeded();
  const box = await page.locator('#chart-trade canvas').boundingBox();
  await page.mouse.click(box.x + box.width * 0.45, box.y + box.height * 0.6);
  await page.waitForFunction((n) => window.padsState.renderedRevision > n, rev, { timeout: 60_000 });
  assert.equal(Number(await page.inputValue('#gimbal-freedom')), point.values[0]);
  const doc = await page.evaluate(() => window.padsState.scenario);
  assert.equal(doc.gyro.sigma_v_arcsec_per_sqrt_s, point.values[1]);
  assert.equal(Number(await page.textContent('#sighting-count')), point.metrics.sightings_per_orbit);
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(800);
  await page.locator('#card-trade').scrollIntoViewIfNeeded();
  await page.screenshot({ path: path.join(OUT, 'trade-390x844.png') });
  await page.locator('#card-trade').screenshot({ path: path.join(OUT, 'trade-card-390.png') });
  await page.setViewportSize({ width: 1440, height: 900 });
});

test('cancel stops the pool', async () => {
  await setInput(0, 'tracker.gimbal_freedom_deg', '14:90:4');
  await setInput(1, 'gyro.sigma_v_arcsec_per_sqrt_s', '0.01:0.2:0.01');
  await setInput(2, 'tracker.mag_limit', '4,5,6');
  await page.click('#trade-run');
  await page.waitForFunction(() => window.padsTrade.study && window.padsTrade.study.done > 0, null, { timeout: 60_000 });
  await page.click('#trade-cancel');
  const at = await page.evaluate(() => window.padsTrade.study);
  assert.equal(at.running, false);
  assert.ok(at.done < at.total, `${at.done} of ${at.total}`);
  assert.match(await page.textContent('#trade-status'), /Cancelled/);
  await page.waitForTimeout(1500);
  assert.equal((await page.evaluate(() => window.padsTrade.study)).done, at.done, 'nothing after the cancel');
  assert.equal(await page.isDisabled('#trade-run'), false);
  await page.selectOption('#trade-field-2', '');
});

test('20×20 grid on the default scenario (timed, not asserted)', async () => {
  await page.evaluate(() => { history.replaceState(null, '', location.pathname); localStorage.clear(); });
  await open(page, baseUrl);
  await setInput(0, 'tracker.gimbal_freedom_deg', '14:90:4');
  await setInput(1, 'gyro.sigma_v_arcsec_per_sqrt_s', '0.01:0.2:0.01');
  const timings = [];
  for (let k = 0; k < 3; k++) {
    const t = await page.evaluate(async () => {
      const t0 = performance.now();
      const before = window.padsTrade.study ? window.padsTrade.study.run : 0;
      document.getElementById('trade-run').click();
      await new Promise((resolve) => {
        const check = () => {
          const s = window.padsTrade.study;
          if (s && s.run !== before && !s.running && s.done === s.total && !document.getElementById('trade-csv').disabled) resolve(null);
          else setTimeout(check, 5);
        };
        check();
      });
      return { points: window.padsTrade.study.total, computedMs: window.padsTrade.study.ms, drawnMs: performance.now() - t0, workers: window.padsTrade.poolSize };
    });
    timings.push(t);
  }
  assert.equal(timings[0].points, 400);
  const out = { grid: '20×20 tracker.gimbal_freedom_deg=14:90:4 × gyro.sigma_v_arcsec_per_sqrt_s=0.01:0.2:0.01, default scenario', runs: timings };
  writeFileSync(path.join(OUT, 'trade-timings.json'), `${JSON.stringify(out, null, 2)}\n`);
  console.log(`trade 20×20: ${timings.map((t) => `${t.drawnMs.toFixed(0)} ms (computed ${t.computedMs.toFixed(0)} ms)`).join(', ')} on ${timings[0].workers} workers`);
  assert.deepEqual(consoleErrors, []);
});
