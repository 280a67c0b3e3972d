// End-to-end test of the page's "Compare designs (A/B)" section (www/pins.js): the system's
// Chromium, driven by playwright-core, against scripts/serve.py on 127.0.0.1, as e2e.test.mjs.
//
// What is compared with what: the Δ (and baseline, current) columns of the availability,
// covariance and budget tables against the engine's own `diff(baseline, current)` called in
// the page's worker — the cell's value exactly (data-value, the number as JavaScript prints
// it) and its text at the printed precision; the overlay in each chart (attitude, gaps, gyro)
// by its legend entry and its dashed series (the first overlay colour) in the chart's SVG,
// absent without pins; the 5th pin refused with a sentence; rename, switch, remove; the pins
// after a reload (localStorage and link) and in a fresh browser from the link alone, equal to
// the pins before (deep equality of the documents); a bad pin in a link reported and dropped.
// Screenshots at 1440×900 and 390×844: target/e2e/pins-*.png.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, OUT, pollUntil, startServer } from './lib.mjs';

/** The first overlay colour (pads-charts overlay::OVERLAY_COLOURS[0]). */
const OVERLAY = '#606060';

let server;
let baseUrl;
let userDataDir;
let context;
let page;
const consoleErrors = [];

/** Polls `f` in the page until it returns a truthy value; that value. */
const until = (f, arg, what, timeoutMs = 60_000) => pollUntil(page, f, arg, what, timeoutMs);

async function ready(p = page) {
  await p.waitForSelector('body[data-ready="true"]', { timeout: 90_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await p.evaluate(() => window.padsSections.loadAll());
}

/** Fills an input and waits until the page has recomputed. */
async function change(selector, value) {
  const before = Number(await page.getAttribute('body', 'data-recomputes'));
  await page.fill(selector, value);
  await page.waitForFunction((n) => Number(document.body.dataset.recomputes) > n, before);
}

const pinNames = () => page.$$eval('[data-testid="pin"] .pin-name', (xs) => xs.map((x) => /** @type {HTMLInputElement} */ (x).value));

/** The chart's SVG once it contains `text`. */
const chartWith = (name, text) => until(async ([n, t]) => {
  const svg = await window.padsCharts.svg(n);
  return svg && svg.includes(t) ? svg : null;
}, [name, text], `chart ${name} with "${text}"`);

/** Every Δ-table row of the page: {table, figure, baseline, current, delta, deltaText}. */
const shownRows = () => page.$$eval('table.ab tbody tr', (trs) => trs.map((tr) => {
  const cell = (k) => tr.querySelector(`td[data-col="${k}"]`);
  const num = (k) => (cell(k).dataset.value === '' ? null : Number(cell(k).dataset.value));
  return {
    table: tr.closest('table').dataset.testid, figure: tr.dataset.figure, baseline: num('baseline'),
    current: num('current'), delta: num('delta'), deltaText: cell('delta').textContent,
    hidden: tr.closest('.ab-wrap').hidden,
  };
}));

/** Waits until the Δ tables show the engine's diff of the baseline pin against the current
 *  document, and checks every cell against it. Returns the diff. */
async function checkDelta() {
  const d = await until(async () => {
    const p = window.padsPins;
    if (p.baseline < 0 || window.padsState.renderedRevision !== window.padsState.revision) return null;
    const diff = await window.padsEngine.call('diff', p.list[p.baseline].scenario, window.padsState.scenario);
    // The tables are drawn from the same diff: wait until they show it.
    const shown = [...document.querySelectorAll('table.ab tbody tr')].map((tr) => [tr.dataset.figure, tr.querySelector('td[data-col="delta"]').dataset.value]);
    const want = new Map(diff.rows.map((r) => [r.figure, r.delta === null ? '' : String(r.delta)]));
    return shown.length && shown.every(([f, v]) => want.get(f) === v) ? diff : null;
  }, null, 'the Δ tables to show the engine diff');
  const rows = await shownRows();
  const byFigure = new Map(d.rows.map((r) => [r.figure, r]));
  for (const t of ['ab-availability', 'ab-covariance', 'ab-budget']) {
    assert.ok(rows.some((r) => r.table === t && !r.hidden), `${t} shown`);
  }
  for (const figure of ['sightings_per_orbit', 'max_gap_deg', 'mean_sigma_arcsec.pitch', 'final_bias_sigma_deg_per_h.roll', 'budget_total_arcsec.yaw', 'pass']) {
    assert.ok(rows.some((r) => r.figure === figure), `${figure} in a table`);
  }
  for (const r of rows) {
    const e = byFigure.get(r.figure);
    assert.ok(e, r.figure);
    assert.equal(r.baseline, e.baseline, `${r.figure} baseline`);
    assert.equal(r.current, e.current, `${r.figure} current`);
    assert.equal(r.delta, e.delta, `${r.figure} Δ`);
    const decimals = { arcsec: 2, deg: 2, s: 1, 'deg/h': 4, '': 0 }[e.unit] ?? 2;
    if (e.delta !== null) {
      const t = e.delta.toFixed(decimals);
      assert.equal(r.deltaText, e.delta > 0 ? `+${t}` : (Number(t) === 0 ? t.replace('-', '') : t), `${r.figure} Δ text`);
    }
  }
  return d;
}

before(async () => {
  mkdirSync(OUT, { recursive: true });
  ({ proc: server, url: baseUrl } = await startServer());
  userDataDir = mkdtempSync(path.join(tmpdir(), 'pads-pins-'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM, headless: true, viewport: { width: 1440, height: 900 },
    args: ['--no-sandbox', '--disable-gpu'],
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

test('pin, overlay, Δ from the engine, rename, switch, remove, 5th refused, reload, link', async () => {
  await page.goto(baseUrl);
  await ready();
  // No pins: no overlay in the charts, no Δ tables.
  const plain = await chartWith('attitude', 'RSS');
  assert.ok(!plain.includes(`stroke="${OVERLAY}"`), 'no overlay without pins');
  assert.equal((await shownRows()).length, 0);

  // Pin the design on screen, then change the current one.
  await page.click('#pin-current');
  assert.deepEqual(await pinNames(), ['Design A']);
  await change('#mag-limit', '3');
  const d1 = await checkDelta();
  const sightings = d1.rows.find((r) => r.figure === 'sightings_per_orbit');
  assert.ok(sightings.delta < 0, `fewer sightings at magnitude 3: Δ ${sightings.delta}`);

  // Every overlaid chart names the pin and draws it in the overlay colour.
  const att = await chartWith('attitude', 'Design A (baseline) (RSS)');
  assert.ok(att.split(`stroke="${OVERLAY}"`).length - 1 > 20, 'attitude: dashes of the pinned RSS');
  const gaps = await chartWith('gaps', `Design A (baseline): ${sightings.baseline} sightings`);
  assert.ok(gaps.includes(`fill="none" stroke="${OVERLAY}"`), 'gaps: rings of the pinned sightings');
  await chartWith('gyro', 'Design A (baseline)');
  const bars = await chartWith('budget', 'Design A (baseline)');
  assert.ok(bars.includes(`fill="${OVERLAY}"`), 'budget: the pinned design\'s bars');
  await page.screenshot({ path: path.join(OUT, 'pins-1440x900.png'), fullPage: true });
  for (const card of ['card-pins', 'card-summary', 'card-attitude', 'card-budget']) {
    await page.locator(`#${card}`).screenshot({ path: path.join(OUT, `pins-1440-${card}.png`) });
  }
  for (const chart of ['gaps', 'gyro']) {
    await page.locator(`#chart-${chart}`).screenshot({ path: path.join(OUT, `pins-1440-${chart}.png`) });
  }

  // Rename: the legends and the table header follow.
  await page.fill('[data-testid="pin"] .pin-name', 'Spring baseline');
  await page.press('[data-testid="pin"] .pin-name', 'Enter');
  await chartWith('attitude', 'Spring baseline (baseline) (RSS)');
  await until(() => [...document.querySelectorAll('table.ab th')].some((th) => th.textContent === 'baseline: Spring baseline'), null, 'the renamed header');

  // Pin the current design: it becomes the baseline, Δ is zero everywhere.
  await page.click('#pin-current');
  assert.deepEqual(await pinNames(), ['Spring baseline', 'Design A']);
  const d2 = await checkDelta();
  assert.ok(d2.rows.every((r) => r.delta === null || r.delta === 0), 'Δ of a design with itself is 0');
  await chartWith('attitude', 'Design A (baseline) (RSS)');
  // Switch the baseline back to the first pin: Δ is the first diff again.
  await page.check('[data-testid="pin"]:nth-child(1) input[type="radio"]');
  const d3 = await checkDelta();
  assert.deepEqual(d3, d1);
  await chartWith('attitude', 'Spring baseline (baseline) (RSS)');

  // Up to 4; the 5th is refused in words.
  await page.click('#pin-current');
  await page.click('#pin-current');
  assert.equal((await pinNames()).length, 4);
  await page.click('#pin-current');
  assert.equal((await pinNames()).length, 4);
  assert.match(await page.textContent('#pins-message'), /At most 4 designs can be pinned/);

  // Remove the last two.
  await page.click('[data-testid="pin"]:nth-child(4) [data-testid="pin-remove"]');
  await page.click('[data-testid="pin"]:nth-child(3) [data-testid="pin-remove"]');
  assert.deepEqual(await pinNames(), ['Spring baseline', 'Design A']);
  const two = await chartWith('attitude', 'Design A (RSS)');
  assert.ok(!two.includes('Design C'), 'a removed pin leaves the chart');
  const before = await page.evaluate(() => JSON.stringify({ list: window.padsPins.list, baseline: window.padsPins.baseline }));

  // Reload: the pins, their names and the baseline are kept, the Δ is the engine's.
  await page.reload();
  await ready();
  assert.equal(await page.evaluate(() => JSON.stringify({ list: window.padsPins.list, baseline: window.padsPins.baseline })), before);
  assert.deepEqual(await checkDelta(), d1);
  const link = page.url();
  assert.match(link, /&p=/);
  // The bare page (no link): the pins saved in localStorage.
  await page.goto(baseUrl);
  await ready();
  assert.equal(await page.evaluate(() => JSON.stringify({ list: window.padsPins.list, baseline: window.padsPins.baseline })), before);

  // The link alone, in a fresh browser profile (no localStorage): the same pins exactly.
  const fresh = await chromium.launch({ executablePath: CHROMIUM, args: ['--no-sandbox', '--disable-gpu'] });
  try {
    const p2 = await (await fresh.newContext({ viewport: { width: 390, height: 844 } })).newPage();
    await p2.goto(link);
    await ready(p2);
    assert.equal(await p2.evaluate(() => JSON.stringify({ list: window.padsPins.list, baseline: window.padsPins.baseline })), before);
    await p2.waitForFunction(() => document.querySelectorAll('table.ab tbody tr').length > 0);
    await p2.screenshot({ path: path.join(OUT, 'pins-390x844.png'), fullPage: true });
    await p2.screenshot({ path: path.join(OUT, 'pins-390x844-top.png') });
  } finally {
    await fresh.close();
  }
  assert.deepEqual(consoleErrors, []);
});

test('a bad pin in a link is reported in words and dropped; the page still works', async () => {
  const scenario = await page.evaluate(() => window.padsState.scenario);
  const good = { name: 'good', scenario };
  const bad = { name: 'too faint', scenario: { ...scenario, tracker: { ...scenario.tracker, mag_limit: -40 } } };
  const p = { pins: [good, bad, { name: '', scenario }, 'junk'], baseline: 0 };
  const s = encodeURIComponent(JSON.stringify(scenario));
  // A full load of the link (about:blank first: a hash change alone is no load, and a reload
  // would let the leaving page write its own link first).
  const open = async (url) => {
    await page.goto('about:blank');
    await page.goto(url);
    await ready();
  };
  await open(`${baseUrl}#s=${s}&p=${encodeURIComponent(JSON.stringify(p))}`);
  assert.deepEqual(await pinNames(), ['good']);
  const msg = await page.textContent('#pins-message');
  assert.match(msg, /“too faint” of the link was dropped: tracker\.mag_limit/);
  assert.match(msg, /Pinned design 3 of the link was dropped: it needs a name/);
  assert.match(msg, /Pinned design 4 of the link was dropped/);
  await checkDelta();
  // Unreadable pins: reported, none pinned, the scenario still shown.
  await open(`${baseUrl}#s=${s}&p=%7Bnot-json`);
  assert.deepEqual(await pinNames(), []);
  assert.match(await page.textContent('#pins-message'), /cannot be read/);
  assert.equal(await page.textContent('#status'), 'Up to date.');
  assert.deepEqual(consoleErrors, []);
});
