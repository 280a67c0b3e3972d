// End-to-end test of the page's "Where to mount" view (www/mount-view.js): the system's Chromium,
// driven by playwright-core, against scripts/serve.py on 127.0.0.1, as e2e.test.mjs.
//
// What is compared with what:
// - The default map (4°: 2 578 directions, one orbit) computed in the worker pool: every
//   direction gathered, the chart drawn on its canvas without a chart error, the downloads
//   enabled only then.
// - wasm against native: every direction of the pool's map against `pads mount-map` (the
//   native CLI) on the same document — same count, the lattice directions within 1e-15 (the
//   wasm and native sin/cos differ in the last bit), fractions within 1e-12 and outages within
//   1e-6 s (that rounding carried through; the pieces' equality with the core map is exact in
//   the Rust test of pads-web, in-process).
// - Hover: the readout's printed figures (available %, worst date %, longest outage, the four
//   causes in s, mean stars) against that direction of the CLI's JSON and of the shared engine
//   worker's own mountMapPart (another `Pads` than the pool's), at the printed precision.
// - Click-to-place: with fixed heads, a click sets the chosen head's boresight in the document
//   to the lattice direction under the cursor (the control shows it, the link carries it), and
//   the joint availability shown equals the engine's mountJoint of the new document (and
//   differs from before).
// - Wrong input: a resolution out of range (0.5°, 31°) or a fractional date count is refused in
//   words naming the field, the value and the allowed range, and nothing runs.
// - Edits: a head's boresight redraws the rings only (the map's run unchanged); the first head's
//   field recomputes the map by itself, whose directions are then the engine's for the new
//   document (exactly: the same wasm code).
// - Timings (printed, and written to target/e2e/mount-timings.json; not assertions): the first
//   default map (the pool's workers started by it), three more (warm pool), one over 12 dates.
// - Cancel: the pool stops (no direction added after it), fewer than all directions done.
// - Phone width (390 × 844): the map draws without a chart error, inside the viewport.
// Screenshots go to target/e2e/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, OUT, cli, startServer } from './lib.mjs';

const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'];

let server;
let baseUrl;
const dirs = [];
let context;
let page;
const consoleErrors = [];
/** The first default map's time (workers started by it). */
const first = { ms: 0 };

/** Runs the native CLI on a scenario document and returns its JSON output. */
async function browserContext(viewport) {
  const dir = mkdtempSync(path.join(tmpdir(), 'pads-e2e-mount-'));
  dirs.push(dir);
  const ctx = await chromium.launchPersistentContext(dir, {
    executablePath: CHROMIUM, headless: true, args: ARGS, viewport, acceptDownloads: true,
  });
  const p = ctx.pages()[0] || await ctx.newPage();
  p.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  p.on('pageerror', (e) => consoleErrors.push(String(e)));
  return { ctx, p };
}

const settled = (p) => p.waitForFunction(() => window.padsState.renderedRevision === window.padsState.revision
  && window.padsState.revision > 0, null, { timeout: 60_000 });

async function open(p, url) {
  await p.goto(url);
  await p.waitForSelector('body[data-ready="true"]', { timeout: 120_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await p.evaluate(() => window.padsSections.loadAll());
  await p.locator('#card-mount').scrollIntoViewIfNeeded();
}

/** Computes the map with the options as typed and waits for its end; the page's info on it. */
async function runMap(p) {
  const prev = await p.evaluate(() => window.padsMount.map?.run ?? 0);
  await p.click('#mount-run');
  await p.waitForFunction((r) => window.padsMount.map && window.padsMount.map.run > r && !window.padsMount.map.running
    && window.padsMount.map.done === window.padsMount.map.total, prev, { timeout: 180_000 });
  await p.waitForFunction(() => !document.getElementById('mount-csv').disabled);
  return p.evaluate(() => window.padsMount.map);
}

/** Hovers the map canvas at a fraction of its box; the readout's index and text, and where. */
async function hoverAt(fx, fy) {
  const canvas = page.locator('#chart-mount canvas');
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  const at = { x: box.x + box.width * fx, y: box.y + box.height * fy };
  await page.evaluate(() => { delete document.getElementById('mount-readout').dataset.index; });
  await page.mouse.move(at.x, at.y);
  await page.waitForFunction(() => document.getElementById('mount-readout').dataset.index !== undefined, null, { timeout: 20_000 });
  const r = await page.evaluate(() => {
    const el = document.getElementById('mount-readout');
    return { index: Number(el.dataset.index), text: el.textContent };
  });
  return { ...r, at };
}

/** The readout's printed figures. */
function parseReadout(text) {
  const num = (re) => {
    const m = text.match(re);
    assert.ok(m, `${re} in "${text}"`);
    return Number(m[1]);
  };
  return {
    available: num(/available ([\d.]+) % \(worst/),
    worst: num(/worst date ([\d.]+) %/),
    maxOutage: num(/longest outage (\d+) s/),
    sun: num(/sun (\d+) s/),
    earth: num(/earth (\d+) s/),
    moon: num(/moon (\d+) s/),
    stars: num(/too few stars (\d+) s/),
    meanStars: num(/([\d.]+) stars in the field/),
  };
}

/** The printed figures against a direction's numbers, at the printed precision. */
function assertFigures(shown, d, what) {
  const near = (a, b, tol, name) => assert.ok(Math.abs(a - b) <= tol, `${what} ${name}: shown ${a}, engine ${b}`);
  near(shown.available, 100 * d.available_fraction, 0.05 + 1e-9, 'available');
  near(shown.worst, 100 * d.worst_available_fraction, 0.05 + 1e-9, 'worst date');
  near(shown.maxOutage, d.max_outage_s, 0.5 + 1e-9, 'longest outage');
  near(shown.sun, d.outage_by_cause.sun_s, 0.5 + 1e-9, 'sun');
  near(shown.earth, d.outage_by_cause.earth_s, 0.5 + 1e-9, 'earth');
  near(shown.moon, d.outage_by_cause.moon_s, 0.5 + 1e-9, 'moon');
  near(shown.stars, d.outage_by_cause.too_few_stars_s, 0.5 + 1e-9, 'too few stars');
  near(shown.meanStars, d.mean_stars_in_fov, 0.05 + 1e-9, 'mean stars');
}

before(async () => {
  mkdirSync(OUT, { recursive: true });
  const s = await startServer();
  server = s.proc;
  baseUrl = s.url;
  ({ ctx: context, p: page } = await browserContext({ width: 1440, height: 900 }));
});

after(async () => {
  if (context) await context.close();
  if (server) server.kill();
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
});

test('wrong input is refused in words naming the field, the value and the range', async () => {
  await open(page, baseUrl);
  for (const id of ['#mount-svg', '#mount-png', '#mount-csv', '#mount-json']) {
    assert.equal(await page.isDisabled(id), true, `${id} disabled before a map`);
  }
  for (const [field, value, re] of [
    ['#mount-resolution', '0.5', /resolution_deg = 0\.5: allowed 1 ≤ x ≤ 30 deg/],
    ['#mount-resolution', '31', /resolution_deg = 31(\.0)?: allowed 1 ≤ x ≤ 30 deg/],
    ['#mount-resolution', 'fine', /resolution_deg: "fine" is not a number/],
  ]) {
    await page.fill(field, value);
    await page.click('#mount-run');
    await page.waitForFunction(() => document.getElementById('mount-resolution-error').textContent !== '');
    const err = await page.textContent('#mount-resolution-error');
    assert.match(err, re);
    assert.equal(await page.getAttribute('#mount-resolution', 'aria-invalid'), 'true');
  }
  await page.fill('#mount-resolution', '');
  await page.fill('#mount-dates', '2.5');
  await page.click('#mount-run');
  await page.waitForFunction(() => document.getElementById('mount-dates-error').textContent !== '');
  assert.match(await page.textContent('#mount-dates-error'), /dates = 2\.5: allowed/);
  assert.equal(await page.textContent('#mount-resolution-error'), '');
  await page.fill('#mount-dates', '');
  assert.equal(await page.evaluate(() => window.padsMount.map), null, 'nothing ran');
});

test('the default map: drawn, equal to the native CLI, hover readout equals the engine', async () => {
  for (const id of ['#mount-resolution', '#mount-dates', '#mount-span']) await page.fill(id, '');
  await page.selectOption('#tracker-kind', 'fixed_head');
  await settled(page);
  await page.click('[data-testid="head-add"]');
  await settled(page);
  const m = await runMap(page);
  assert.equal(m.total, 2578, 'the 4° lattice');
  assert.equal(m.directions.length, 2578);
  assert.equal(await page.locator('#chart-mount [data-testid="chart-error"]:visible').count(), 0);
  assert.equal(await page.isVisible('#chart-mount canvas'), true);
  first.ms = m.ms;

  const doc = await page.evaluate(() => window.padsState.scenario);
  const native = cli(['mount-map', '--format', 'json'], doc);
  assert.equal(native.directions.length, m.directions.length);
  let maxFrac = 0;
  let maxOut = 0;
  let maxDir = 0;
  m.directions.forEach((d, i) => {
    const n = native.directions[i];
    const dv = Math.max(...d.boresight_body.map((x, k) => Math.abs(x - n.boresight_body[k])));
    assert.ok(dv <= 1e-15, `direction ${i}: ${d.boresight_body} against ${n.boresight_body}`);
    maxDir = Math.max(maxDir, dv);
    maxFrac = Math.max(maxFrac, Math.abs(d.available_fraction - n.available_fraction), Math.abs(d.worst_available_fraction - n.worst_available_fraction));
    maxOut = Math.max(maxOut, Math.abs(d.max_outage_s - n.max_outage_s));
  });
  assert.ok(maxFrac <= 1e-12, `fractions differ by ${maxFrac}`);
  assert.ok(maxOut <= 1e-6, `outages differ by ${maxOut} s`);
  console.log(`wasm against native: directions within ${maxDir}, fractions within ${maxFrac}, outages within ${maxOut} s`);

  for (const [fx, fy] of [[0.5, 0.55], [0.3, 0.5], [0.62, 0.8]]) {
    const r = await hoverAt(fx, fy);
    const shown = parseReadout(r.text);
    assertFigures(shown, native.directions[r.index], `CLI direction ${r.index}`);
    const [own] = await page.evaluate(([d, i]) => window.padsEngine.call('mountMapPart', d, '{}', i, 1), [doc, r.index]);
    assertFigures(shown, own, `engine direction ${r.index}`);
  }
  await page.locator('#card-mount').screenshot({ path: path.join(OUT, 'mount-1440.png') });
  assert.deepEqual(consoleErrors, []);
});

test('click places the chosen head there; the joint availability follows', async () => {
  await page.waitForFunction(() => document.getElementById('mount-joint').dataset.atLeastOne !== undefined);
  const before = await page.evaluate(() => window.padsMount.joint);
  assert.equal(before.heads.length, 2);
  await page.selectOption('#mount-head', '1');
  const r = await hoverAt(0.35, 0.45);
  const target = (await page.evaluate(() => window.padsMount.map.directions))[r.index];
  const rev = await page.evaluate(() => window.padsState.revision);
  await page.mouse.click(r.at.x, r.at.y);
  await page.waitForFunction((v) => window.padsState.revision > v, rev);
  await settled(page);
  const heads = await page.evaluate(() => window.padsState.scenario.tracker.heads);
  assert.deepEqual(heads[1].boresight_body, target.boresight_body, 'head 2 points at the direction clicked');
  assert.notDeepEqual(heads[0].boresight_body, target.boresight_body);
  const shownBore = await page.inputValue('#head-1-boresight-body');
  assert.deepEqual(shownBore.split(',').map(Number), target.boresight_body, 'the control shows it');
  await page.waitForFunction(() => window.padsMount.joint && window.padsMount.joint.heads[1]
    && document.getElementById('mount-joint').dataset.atLeastOne === String(window.padsMount.joint.joint.at_least_one_fraction));
  const doc = await page.evaluate(() => window.padsState.scenario);
  const engineJoint = await page.evaluate((d) => window.padsEngine.call('mountJoint', d, '{}'), doc);
  const shown = await page.evaluate(() => window.padsMount.joint);
  assert.deepEqual(shown, engineJoint);
  const text = await page.textContent('#mount-joint');
  assert.ok(text.includes(`at least one available ${(100 * engineJoint.joint.at_least_one_fraction).toFixed(1)} %`), text);
  assert.ok(text.includes(`at least two ${(100 * engineJoint.joint.at_least_two_fraction).toFixed(1)} %`), text);
  // Head 2 alone is the map's direction exactly (the same figures as the map gave there).
  assert.deepEqual(engineJoint.heads[1].available_fraction, target.available_fraction);
  assert.notDeepEqual(engineJoint.joint, before.joint, 'the joint figures changed');
  // The link carries the placement.
  assert.ok(await page.evaluate(() => location.hash.length > 1 || location.search.length > 1));
  assert.deepEqual(consoleErrors, []);
});

test('an edit of a boresight redraws the heads; an edit of the first head field of view recomputes the map', async () => {
  const m0 = await page.evaluate(() => ({ run: window.padsMount.map.run, draws: window.padsMount.draws }));
  await page.fill('#head-0-boresight-body', '0, 0.6, -0.8');
  await settled(page);
  await page.waitForFunction((d) => window.padsMount.draws > d, m0.draws);
  assert.equal(await page.evaluate(() => window.padsMount.map.run), m0.run, 'a boresight does not change the map');
  await page.fill('#head-0-fov-deg', '15');
  await settled(page);
  await page.waitForFunction((r) => window.padsMount.map.run > r && !window.padsMount.map.running
    && window.padsMount.map.done === window.padsMount.map.total, m0.run, { timeout: 120_000 });
  const doc = await page.evaluate(() => window.padsState.scenario);
  const m = await page.evaluate(() => window.padsMount.map);
  const own = await page.evaluate((d) => window.padsEngine.call('mountMapPart', d, '{}', 0, 40), doc);
  assert.deepEqual(m.directions.slice(0, 40), own, 'the recomputed map is the new head\'s');
  await page.fill('#head-0-fov-deg', '');
  await settled(page);
});

test('timings: the default map again (warm pool) and over 12 dates', async () => {
  const warm = [];
  for (let i = 0; i < 3; i++) warm.push((await runMap(page)).ms);
  await page.fill('#mount-dates', '12');
  const dates12 = (await runMap(page)).ms;
  await page.fill('#mount-dates', '');
  const t = { cold_default_map_ms: first.ms, warm_default_map_ms: warm, dates12_ms: dates12, pool: await page.evaluate(() => window.padsMount.poolSize) };
  console.log(`mount map on the page: ${JSON.stringify(t)}`);
  writeFileSync(path.join(OUT, 'mount-timings.json'), `${JSON.stringify(t, null, 2)}\n`);
  assert.equal(await page.locator('#chart-mount [data-testid="chart-error"]:visible').count(), 0);
});

test('cancel stops the pool: fewer than all directions, no direction added after it', async () => {
  await page.fill('#mount-dates', '24');
  await page.click('#mount-run');
  await page.waitForFunction(() => window.padsMount.map && window.padsMount.map.running && window.padsMount.map.done > 0, null, { timeout: 60_000 });
  await page.click('#mount-cancel');
  const m = await page.evaluate(() => window.padsMount.map);
  assert.equal(m.cancelled, true);
  assert.ok(m.done < m.total, `${m.done} of ${m.total}`);
  assert.match(await page.textContent('#mount-status'), new RegExp(`Cancelled: ${m.done} of ${m.total} directions`));
  await new Promise((r) => setTimeout(r, 1500));
  assert.equal(await page.evaluate(() => window.padsMount.map.done), m.done, 'nothing added after the cancel');
  assert.equal(await page.isDisabled('#mount-cancel'), true);
  await page.fill('#mount-dates', '');
});

test('phone width 390 px: the map draws without a chart error', async () => {
  const { ctx, p } = await browserContext({ width: 390, height: 844 });
  try {
    await open(p, baseUrl);
    await p.fill('#mount-resolution', '8');
    await runMap(p);
    assert.equal(await p.locator('#chart-mount [data-testid="chart-error"]:visible').count(), 0);
    const box = await p.locator('#chart-mount canvas').boundingBox();
    assert.ok(box && box.width > 300 && box.x >= 0 && box.x + box.width <= 390 + 1, JSON.stringify(box));
    await p.locator('#card-mount').screenshot({ path: path.join(OUT, 'mount-390.png') });
  } finally {
    await ctx.close();
  }
});
