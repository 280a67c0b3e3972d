// End-to-end test of the page: the system's Chromium (never a downloaded browser), driven by
// playwright-core, against scripts/serve.py (the server `make serve` runs) on 127.0.0.1.
//
// What is compared with what: the sighting count and largest gap the page shows, against the
// `pads availability` CLI (native build of the same core) for the same scenario document — the
// default, then the default with the gimbal freedom ±30°. The largest gap is compared at the
// page's printed precision (2 decimals); the count exactly. The invalid-input message is the
// engine's own text for the field (field, value, allowed range). Screenshots and timings are
// written to target/e2e/ (CI artefacts; not committed).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { brotliDecompressSync, gunzipSync } from 'node:zlib';
import http from 'node:http';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const OUT = path.join(ROOT, 'target', 'e2e');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

let server;
let baseUrl;
let userDataDir;
let context;
let page;
const consoleErrors = [];
let serverLog = '';
let serverStart = '';

/** Runs the native CLI on a scenario document and returns its JSON output. */
function cli(args, scenario) {
  const out = execFileSync(path.join(ROOT, 'target', 'debug', 'pads'), args, {
    cwd: ROOT,
    input: scenario === undefined ? '' : JSON.stringify(scenario),
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
  return JSON.parse(out);
}

function startServer() {
  return new Promise((resolve, reject) => {
    const p = spawn('python3', [path.join(ROOT, 'scripts', 'serve.py'), '--port', '0'], {
      stdio: ['ignore', 'ignore', 'pipe'],
    });
    let buf = '';
    const onData = (d) => {
      buf += d.toString();
      const m = buf.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) {
        serverStart = buf;
        p.stderr.off('data', onData);
        // Keep the request log (one line per request: bytes sent and their coding).
        p.stderr.on('data', (x) => { serverLog += x.toString(); });
        resolve({ proc: p, url: `http://127.0.0.1:${m[1]}/` });
      }
    };
    p.stderr.on('data', onData);
    p.on('exit', (code) => reject(new Error(`serve.py exited (${code}): ${buf}`)));
  });
}

async function recomputes() {
  return Number(await page.getAttribute('body', 'data-recomputes'));
}

/** Fills an input and waits until the page has recomputed. */
async function change(selector, value) {
  const before = await recomputes();
  await page.fill(selector, value);
  await page.waitForFunction((n) => Number(document.body.dataset.recomputes) > n, before);
}

async function shown() {
  return {
    count: (await page.textContent('#sighting-count')).trim(),
    maxGap: (await page.textContent('#max-gap')).trim(),
  };
}

const gapText = (deg) => `${deg.toFixed(2)}°`;

/** Clicks a download button and returns the downloaded file's bytes. */
async function downloadedBytes(selector) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  const file = await download.path();
  return readFileSync(file);
}

const downloaded = async (selector) => (await downloadedBytes(selector)).toString('utf8');

/** Edits two controls back and forth (each edit waits until every view of its revision is
 *  drawn) and returns the medians of the page's breakdown: input → charts in the viewport,
 *  → every view, the worker's engine and painting time per view, and the long tasks. */
async function measureEdits(p) {
  return p.evaluate(async () => {
    const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
    const waitDrawn = (rev) => new Promise((resolve) => {
      const check = () => (window.padsState.renderedRevision >= rev ? resolve() : setTimeout(check, 0));
      check();
    });
    window.scrollTo(0, 0);
    await new Promise((r) => setTimeout(r, 300)); // the viewport's cards observed
    const longBefore = window.padsLongTasks.length;
    const t0All = performance.now();
    const runs = {};
    // Toggled values (as the issue measured: the engine's cache answers the analyses) and
    // fresh ones (every edit a new analysis).
    const fresh = Array.from({ length: 30 }, (_, i) => (30 + (i + 1) / 10).toFixed(1));
    for (const [label, id, values] of [['gimbal ±30/31', 'gimbal-freedom', ['31', '30']], ['mag 3.5/3.6', 'mag-limit', ['3.6', '3.5']],
      ['gimbal fresh', 'gimbal-freedom', fresh]]) {
      const el = document.getElementById(id);
      const rows = [];
      for (let i = 0; i < 30; i++) {
        const t0 = performance.now();
        el.value = values[i % values.length];
        el.dispatchEvent(new Event('input', { bubbles: true }));
        const inputMs = performance.now() - t0;
        await waitDrawn(window.padsState.revision);
        const b = window.padsState.breakdown;
        rows.push({ inputMs, chartsInViewMs: b.viewportChartsMs, viewportMs: b.viewportMs, allMs: b.allMs, validateMs: b.validateMs, views: b.views, inViewport: b.inViewport });
      }
      const views = {};
      for (const name of Object.keys(rows[rows.length - 1].views)) {
        const got = rows.map((r) => r.views[name]).filter((v) => v && !v.skipped);
        views[name] = got.length
          ? { engineMs: median(got.map((v) => v.engineMs)), paintMs: median(got.map((v) => v.drawMs)), domMs: median(got.map((v) => v.domMs ?? 0)), shownMs: median(got.map((v) => v.doneMs)) }
          : 'unchanged (not redrawn)';
      }
      runs[label] = {
        chartsInViewMedianMs: median(rows.map((r) => r.chartsInViewMs)),
        viewportMedianMs: median(rows.map((r) => r.viewportMs)),
        wholePageMedianMs: median(rows.map((r) => r.allMs)),
        inputHandlerMedianMs: median(rows.map((r) => r.inputMs)),
        validateMedianMs: median(rows.map((r) => r.validateMs)),
        inViewport: rows[0].inViewport,
        views,
      };
    }
    const longTasks = window.padsLongTasks.slice(longBefore).filter((t) => t.start >= t0All);
    return { summary: Object.fromEntries(Object.entries(runs).map(([k, v]) => [k, { chartsInViewMs: v.chartsInViewMedianMs, viewportMs: v.viewportMedianMs, wholePageMs: v.wholePageMedianMs }])), runs, longTasks };
  });
}

before(async () => {
  mkdirSync(OUT, { recursive: true });
  const s = await startServer();
  server = s.proc;
  baseUrl = s.url;
  userDataDir = mkdtempSync(path.join(tmpdir(), 'pads-e2e-'));
  // A fresh profile directory per run (playwright passes it as --user-data-dir).
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
    viewport: { width: 1280, height: 800 },
  });
  page = context.pages()[0] || await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('requestfailed', (r) => {
    // Loads the page itself abandoned are not failures: a chart image replaced before it
    // finished loading, a cancelled worker's script. (4xx/5xx answers show as console errors.)
    const aborted = /ERR_ABORTED/.test(r.failure()?.errorText ?? '');
    if (!aborted) consoleErrors.push(`request failed: ${r.url()} (${r.failure()?.errorText})`);
  });
  page.on('request', (r) => {
    if (!r.url().startsWith(baseUrl) && !r.url().startsWith('blob:') && !r.url().startsWith('data:')) {
      consoleErrors.push(`request outside the page's own assets: ${r.url()}`);
    }
  });
});

after(async () => {
  if (context) await context.close();
  if (server) {
    server.kill('SIGTERM');
    await new Promise((r) => server.once('exit', r));
  }
  if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
});

test('the page loads, matches the CLI, keeps its state and reports invalid input', async () => {
  const defaultDoc = cli(['scenario', '--default']);
  const native45 = cli(['availability'], defaultDoc);

  await page.goto(baseUrl);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
  const load = await page.evaluate(() => window.padsLoad);
  assert.deepEqual(await page.evaluate(() => window.padsState.scenario), defaultDoc,
    'the page starts from the default document');
  assert.deepEqual(await shown(), {
    count: String(native45.sightings.length),
    maxGap: `${gapText(native45.gaps.max_deg)} (${(native45.gaps.max_s / 60).toFixed(1)} min)`,
  });
  assert.equal(await page.inputValue('#gimbal-freedom'), '45');
  assert.ok(await page.isVisible('#chart-sky canvas'), 'sky map drawn');
  assert.ok(await page.isVisible('#chart-gaps canvas'), 'gap chart drawn');
  await page.screenshot({ path: path.join(OUT, '01-default.png'), fullPage: true });

  // Gimbal freedom ±45° → ±30°.
  await change('#gimbal-freedom', '30');
  const doc30 = structuredClone(defaultDoc);
  doc30.tracker.gimbal_min_deg = -30;
  doc30.tracker.gimbal_max_deg = 30;
  assert.deepEqual(await page.evaluate(() => window.padsState.scenario), doc30,
    'the control edits exactly the two gimbal fields');
  const native30 = cli(['availability'], doc30);
  assert.notEqual(native30.sightings.length, native45.sightings.length, 'the change matters');
  const s30 = await shown();
  assert.equal(s30.count, String(native30.sightings.length));
  assert.ok(s30.maxGap.startsWith(gapText(native30.gaps.max_deg)), `${s30.maxGap}`);
  assert.equal(await page.locator('#sightings tr').count(), native30.sightings.length);
  await page.screenshot({ path: path.join(OUT, '02-gimbal-30.png'), fullPage: true });

  // An invalid value: the engine's message at the control; the last valid result stays.
  await change('#mag-limit', '99');
  const message = 'Magnitude limit must be between −2 and 20 mag; you entered 99.0. (tracker.mag_limit: out of range)';
  assert.equal((await page.textContent('#mag-limit-error')).trim(), message);
  assert.equal(await page.getAttribute('#mag-limit', 'aria-invalid'), 'true');
  assert.deepEqual(await shown(), s30);
  assert.equal(await page.isVisible('#stale'), true);
  await page.screenshot({ path: path.join(OUT, '03-invalid.png'), fullPage: true });

  // Reload: the same document, the same message, the same (last valid) result.
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
  assert.equal(await page.inputValue('#gimbal-freedom'), '30');
  assert.equal(await page.inputValue('#mag-limit'), '99');
  assert.equal((await page.textContent('#mag-limit-error')).trim(), message);
  assert.deepEqual(await shown(), s30);
  await page.screenshot({ path: path.join(OUT, '04-reloaded.png'), fullPage: true });

  // Fix the value: results follow again.
  await change('#mag-limit', '3.5');
  assert.deepEqual(await shown(), s30);
  assert.equal(await page.isVisible('#stale'), false);

  // Downloads: the scenario JSON is the document; the sightings CSV has one row per sighting;
  // a chart's SVG is the engine's, byte for byte (the CLI draws the same function).
  const saved = await downloaded('#export-scenario');
  assert.deepEqual(JSON.parse(saved), doc30);
  const csv = (await downloaded('#download-sightings-csv')).trim().split('\n');
  assert.equal(csv.length, native30.sightings.length + 1);
  assert.ok(csv[0].startsWith('index,t_s,orbit_angle_deg,'));
  assert.equal(await downloaded('[data-download="sky"][data-format="svg"]'),
    await page.evaluate(() => window.padsCharts.svg('sky')));
  const png = await downloadedBytes('[data-download="gaps"][data-format="png"]');
  assert.deepEqual([...png.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], 'a PNG file');

  // Import: a file replaces the document; the controls show it.
  const importFile = path.join(OUT, 'import.json');
  writeFileSync(importFile, JSON.stringify({ fidelity: 'seed1974' }));
  const beforeImport = await recomputes();
  await page.setInputFiles('#import-scenario', importFile);
  await page.waitForFunction((n) => Number(document.body.dataset.recomputes) > n, beforeImport);
  assert.equal(await page.inputValue('#fidelity'), 'seed1974');
  assert.equal((await page.textContent('#sighting-count')).trim(), '104');
  await page.setInputFiles('#import-scenario', []);
  // Back to the ±30° document for what follows.
  writeFileSync(importFile, JSON.stringify(doc30));
  const beforeBack = await recomputes();
  await page.setInputFiles('#import-scenario', importFile);
  await page.waitForFunction((n) => Number(document.body.dataset.recomputes) > n, beforeBack);
  assert.deepEqual(await shown(), s30);

  // A season sweep in the Web Worker: the numbers are the CLI's; a long one can be cancelled.
  const days30 = cli(['sweep', '--days', '30', '--format', 'json'], doc30);
  const worst = days30.reduce((w, d) => (d.max_gap_deg > w.max_gap_deg ? d : w));
  const sweep30 = {
    min_count: Math.min(...days30.map((d) => d.count)),
    max_count: Math.max(...days30.map((d) => d.count)),
    worst_max_gap_deg: worst.max_gap_deg,
    worst_day: worst.day,
  };
  await page.fill('#sweep-days', '30');
  await page.click('#sweep-run');
  await page.waitForFunction(() => /days:/.test(document.getElementById('sweep-status').textContent), null, { timeout: 60_000 });
  assert.equal((await page.textContent('#sweep-status')).trim(),
    `30 days: ${sweep30.min_count}–${sweep30.max_count} sightings per orbit, worst gap ${sweep30.worst_max_gap_deg.toFixed(2)}° on day ${sweep30.worst_day}.`);
  assert.ok(await page.isVisible('#chart-sweep canvas'), 'sweep chart drawn');
  // A 3660-day sweep takes about a second (most of it the worker decoding the catalog), faster
  // than a click: start and cancel it in one task, then check that the terminated worker never
  // reports.
  await page.fill('#sweep-days', '3660');
  await page.evaluate(() => {
    document.getElementById('sweep-run').click();
    document.getElementById('sweep-cancel').click();
  });
  assert.equal((await page.textContent('#sweep-status')).trim(), 'Cancelled.');
  await page.waitForTimeout(3000);
  assert.equal((await page.textContent('#sweep-status')).trim(), 'Cancelled.');
  assert.equal(await page.isDisabled('#sweep-run'), false);
  await page.screenshot({ path: path.join(OUT, '05-sweep.png'), fullPage: true });

  // Timings (printed, not asserted): a control change → the charts in the viewport drawn, and
  // → every view drawn (window.padsState.breakdown of each revision: the worker's engine and
  // painting times, and when each view was shown), over 30 changes of the gimbal freedom and
  // 30 of the magnitude limit; main-thread tasks over 50 ms during them (long-task timing).
  const timing = await measureEdits(page);
  const report = { load, edits: timing, userAgent: await page.evaluate(() => navigator.userAgent) };
  writeFileSync(path.join(OUT, 'timings.json'), `${JSON.stringify(report, null, 2)}\n`);
  console.log(`timings: ${JSON.stringify({ load, edits: timing.summary })}`);
  console.log(`long tasks during the edits: ${JSON.stringify(timing.longTasks)}`);

  assert.deepEqual(consoleErrors, [], 'no console errors, no foreign requests');
});

/** Loads the page (optionally at a URL suffix) and waits until it is ready. */
async function open(suffix = '') {
  await page.goto('about:blank'); // a real load even when only the fragment differs
  await page.goto(`${baseUrl}${suffix}`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
}

/** Imports a scenario file through the page's file input; waits for the recompute. */
async function importFile(file) {
  const n = await recomputes();
  await page.setInputFiles('#import-scenario', file);
  await page.waitForFunction((k) => Number(document.body.dataset.recomputes) > k, n);
  await page.setInputFiles('#import-scenario', []);
}

/** Loads a user catalog file through the page's file input and waits for its effect. */
async function loadCatalog(file) {
  const n = await recomputes();
  await page.setInputFiles('#user-catalog-file', file);
  await page.waitForFunction((k) => Number(document.body.dataset.recomputes) > k
    || document.getElementById('user-catalog-error').textContent !== '', n);
  await page.setInputFiles('#user-catalog-file', []);
}

const USER_CSV = path.join(ROOT, 'crates', 'pads-web', 'tests', 'user-catalog', 'stars.csv');

test('files and links are read within size and nesting limits', async () => {
  const errors = consoleErrors.length;
  await open();
  const before = await page.evaluate(() => JSON.stringify(window.padsState.scenario));
  const limits = await page.evaluate(() => window.padsApi.inputLimits());
  assert.equal(limits.scenario_bytes, 4 * 1024 * 1024);
  assert.equal(limits.json_depth, 32);

  // Too large: refused by size before it is read.
  const big = path.join(OUT, 'too-large.json');
  writeFileSync(big, `{"name": "${'x'.repeat(limits.scenario_bytes)}"}`);
  await page.setInputFiles('#import-scenario', big);
  await page.waitForFunction(() => document.getElementById('import-error').textContent !== '');
  assert.match(await page.textContent('#import-error'),
    new RegExp(`^too-large\\.json: \\d+ bytes: a scenario file may have at most ${limits.scenario_bytes} bytes$`));
  await page.setInputFiles('#import-scenario', []);

  // Nested too deeply (small, but 10 000 levels): refused before JSON.parse.
  const deep = path.join(OUT, 'too-deep.json');
  writeFileSync(deep, `{"name": ${'['.repeat(10_000)}1${']'.repeat(10_000)}}`);
  await page.setInputFiles('#import-scenario', deep);
  await page.waitForFunction(() => /nested/.test(document.getElementById('import-error').textContent));
  assert.equal((await page.textContent('#import-error')).trim(),
    'too-deep.json: (document) = nesting depth > 32: scenario file nested too deeply (allowed: at most 32 nested arrays and objects)');
  await page.setInputFiles('#import-scenario', []);
  assert.equal(await page.evaluate(() => JSON.stringify(window.padsState.scenario)), before,
    'a refused file changes nothing');

  // The same limit on a link.
  await open(`#s=${encodeURIComponent(`{"name": ${'['.repeat(100)}${']'.repeat(100)}}`)}`);
  assert.match(await page.textContent('#import-error'), /^The scenario in the link cannot be read \(.*at most 32 nested arrays and objects\)/);

  // A user catalog over its size limit: refused before it is read.
  const bigCsv = path.join(OUT, 'too-large.csv');
  writeFileSync(bigCsv, `ra_deg,dec_deg,vmag\n${'1,2,3\n'.repeat(Math.ceil(limits.user_catalog_bytes / 6) + 1)}`);
  await loadCatalog(bigCsv);
  assert.match(await page.textContent('#user-catalog-error'),
    new RegExp(`^too-large\\.csv: \\d+ bytes: a user catalog may have at most ${limits.user_catalog_bytes} bytes$`));
  rmSync(bigCsv);
  rmSync(big);
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors, no foreign requests');
});

test('no user string reaches the page as markup', async () => {
  const errors = consoleErrors.length;
  await open();
  // Every string a user controls that the page shows: the scenario name, budget row names and
  // notes, star names of a user catalog (sightings table), the catalog's file name (active
  // catalog line), an invalid value (its error message) and a bad catalog cell (its error).
  const evil = (tag) => `<img src=x onerror="window.__pwned='${tag}'"><b>${tag}</b>`;
  const dir = mkdtempSync(path.join(OUT, 'xss-'));
  const csvName = '<img src=x onerror=alert(1)>.csv';
  // Every star named with markup (the sighted ones then show it in the sightings table).
  const csv = readFileSync(USER_CSV, 'utf8').trim().split('\n')
    .map((line, i) => (i === 0 ? line : line.replace(/"[^"]*"/, `"${evil('star').replace(/"/g, '""')}"`)));
  writeFileSync(path.join(dir, csvName), `${csv.join('\n')}\n`);
  await loadCatalog(path.join(dir, csvName));
  assert.equal(await page.textContent('#user-catalog-error'), '');
  const doc = {
    name: evil('name'),
    catalog: 'user',
    fidelity: 'seed1974',
    budget: { rows: [{ group: 'computation', name: evil('row'), sigma_arcsec: 1, note: evil('note') }] },
  };
  const file = path.join(dir, 'scenario.json');
  writeFileSync(file, JSON.stringify(doc));
  await importFile(file);
  assert.equal(await page.evaluate(() => window.padsState.lastValid !== null && document.getElementById('stale').hidden), true);
  assert.equal(await page.textContent('#scenario-title'), `Scenario: ${evil('name')}`);
  const budget = await page.textContent('#budget-rows');
  assert.ok(budget.includes(evil('row')) && budget.includes(evil('note')), budget);
  assert.ok((await page.textContent('#sightings')).includes(evil('star')), 'the star name as text');
  assert.ok((await page.textContent('#catalog-active')).includes('<img src=x onerror=alert(1)>'));
  await change('#mag-limit', evil('value'));
  assert.ok((await page.textContent('#mag-limit-error')).includes('<img src=x onerror'));
  const bad = path.join(dir, 'bad.csv');
  writeFileSync(bad, `ra_deg,dec_deg,vmag\n1,${evil('cell').replace(/"/g, '""').replace(/^/, '"')}",3\n`);
  await page.setInputFiles('#user-catalog-file', bad);
  await page.waitForFunction(() => document.getElementById('user-catalog-error').textContent !== '');
  assert.ok((await page.textContent('#user-catalog-error')).includes('<b>cell</b>'));
  // Nothing was injected: no <img> outside the chart boxes, no <b> at all, no handler ran.
  const injected = await page.evaluate(() => ({
    imgs: [...document.querySelectorAll('img')].filter((i) => !i.parentElement.classList.contains('chart')).length,
    bolds: document.querySelectorAll('b').length,
    pwned: window.__pwned ?? null,
  }));
  await page.waitForTimeout(300); // an onerror would have fired by now
  assert.deepEqual(injected, { imgs: 0, bolds: 0, pwned: null });
  assert.equal(await page.evaluate(() => window.__pwned ?? null), null);
  await page.screenshot({ path: path.join(OUT, '06-markup-as-text.png'), fullPage: true });
  // Back to the shipped catalog for what follows.
  const n = await recomputes();
  await page.click('#user-catalog-clear');
  await page.waitForFunction((k) => Number(document.body.dataset.recomputes) > k, n);
  rmSync(dir, { recursive: true, force: true });
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors, no foreign requests');
});

/** A small seeded PRNG (mulberry32): the same 50 scenarios on every run. */
function prng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A random scenario from the engine's rules: each field present or absent, a value drawn
 *  uniformly inside its rule's bounds (full double precision), mutually exclusive fields never
 *  together. The cost drivers are drawn from narrower ranges than their rules allow
 *  (magnitude limit ≤ 4.5, duration ≤ 1 day) so that 50 recomputes stay within seconds, and the
 *  gyro's rate random walk stays at the report's size (σ_u ≤ 3e-5″/s^3/2, the report's presets):
 *  the core's error budget takes over a minute for σ_u ≥ 1e-4 (the LN-200S, STIM300 and Astrix
 *  120 presets), which would freeze the page. Some cross-field rules (settle_s < duration_s)
 *  are left to validation, which filters. */
function randomScenario(rand, rules, gyroPresets) {
  const rule = (f) => rules.find((r) => r.field === f);
  const value = (f, lo, hi) => {
    const r = rule(f);
    const min = Math.max(r.min, lo ?? -Infinity);
    const max = Math.min(r.max, hi ?? Infinity);
    let v;
    do { v = min + (max - min) * rand(); } while ((r.min_bound === 'exclusive' && v <= r.min) || (r.max_bound === 'exclusive' && v >= r.max));
    return r.integer ? Math.round(v) : v;
  };
  const maybe = (p = 0.5) => rand() < p;
  const pick = (xs) => xs[Math.floor(rand() * xs.length)];
  const set = (doc, f, v) => {
    const keys = f.split('.');
    let o = doc;
    for (const k of keys.slice(0, -1)) o = (o[k] ??= {});
    o[keys[keys.length - 1]] = v;
  };
  const doc = {};
  const text = () => pick(['GEO trade #1', 'Ünïcödé ★ σ 3.6″', 'a "quoted" & <tagged> % name', 'x'.repeat(200), '']);
  if (maybe()) doc.name = text();
  if (maybe()) set(doc, 'orbit.preset', pick(['geo', 'geo1974', 'leo500']));
  else if (maybe()) set(doc, 'orbit.altitude_km', value('orbit.altitude_km', 500, 36000));
  else if (maybe()) set(doc, 'orbit.radius_km', value('orbit.radius_km', 7000, 43000));
  for (const f of ['orbit.inclination_deg', 'orbit.raan_deg']) if (maybe(0.3)) set(doc, f, value(f));
  const dated = maybe(0.4);
  if (dated) {
    const t = Date.UTC(1900, 0, 1) + rand() * (Date.UTC(2100, 0, 1) - Date.UTC(1900, 0, 1));
    doc.epoch_utc = new Date(Math.floor(t / 1000) * 1000).toISOString().replace('.000Z', 'Z');
    if (maybe(0.3)) set(doc, 'tracker.moon_exclusion_deg', value('tracker.moon_exclusion_deg', 0, 30));
  } else if (maybe()) doc.sun_longitude_deg = value('sun_longitude_deg');
  if (maybe(0.3)) doc.catalog = pick(['hipparcos', 'seed1974']);
  if (maybe(0.3)) doc.fidelity = pick(['corrected', 'seed1974']);
  if (maybe()) set(doc, 'tracker.boresight', pick(['zenith', '45N', 'N', '45S', 'S']));
  else if (maybe()) set(doc, 'tracker.boresight_deg', value('tracker.boresight_deg'));
  if (maybe()) {
    const lo = value('tracker.gimbal_min_deg', -90, 0);
    set(doc, 'tracker.gimbal_min_deg', lo);
    set(doc, 'tracker.gimbal_max_deg', value('tracker.gimbal_max_deg', lo + 1, 90));
  }
  if (maybe()) set(doc, 'tracker.mag_limit', value('tracker.mag_limit', 1, 4.5));
  for (const f of ['tracker.sun_exclusion_deg', 'tracker.earth_margin_deg', 'tracker.cross_scan_fov_deg']) {
    if (maybe(0.3)) set(doc, f, value(f, 0, 60));
  }
  if (maybe(0.3)) set(doc, 'tracker.noise_arcsec', value('tracker.noise_arcsec', 0, 60));
  else if (maybe(0.3)) {
    set(doc, 'tracker.noise_cross_scan_arcsec', value('tracker.noise_cross_scan_arcsec', 0, 60));
    set(doc, 'tracker.noise_along_scan_arcsec', value('tracker.noise_along_scan_arcsec', 0, 60));
  }
  if (maybe(0.3)) set(doc, 'gyro.preset', pick(gyroPresets.filter((g) => /^(report_case|k7g|bendix)/.test(g))));
  else {
    if (maybe(0.3)) set(doc, 'gyro.sigma_v_arcsec_per_sqrt_s', value('gyro.sigma_v_arcsec_per_sqrt_s', 0, 1));
    else if (maybe(0.3)) set(doc, 'gyro.arw_deg_per_sqrt_h', value('gyro.arw_deg_per_sqrt_h', 0, 0.02));
    const u = pick(['gyro.sigma_u_arcsec_per_s3_2', 'gyro.rrw_deg_per_h3_2', 'gyro.bias_stability_deg_per_h', null]);
    if (u) set(doc, u, value(u, 0, u === 'gyro.sigma_u_arcsec_per_s3_2' ? 3e-5 : 60 * 3e-5));
    for (const f of ['gyro.angle_white_noise_arcsec', 'gyro.quantization_arcsec']) if (maybe(0.2)) set(doc, f, value(f, 0, 5));
  }
  if (maybe(0.4)) {
    const a = rule('filter.initial_attitude_sigma_arcsec[]');
    const draw = () => a.min + (Math.min(a.max, 7200) - a.min) * (rand() || 0.5);
    set(doc, 'filter.initial_attitude_sigma_arcsec', [draw(), draw(), draw()]);
  }
  if (maybe(0.3)) set(doc, 'filter.initial_bias_sigma_deg_per_h', value('filter.initial_bias_sigma_deg_per_h', 0, 10));
  if (maybe(0.4)) {
    const d = value('filter.duration_s', 3600, 86_400);
    set(doc, 'filter.duration_s', d);
    if (maybe()) set(doc, 'filter.settle_s', value('filter.settle_s', 0, d));
  }
  if (maybe(0.3)) {
    set(doc, 'budget.goal_arcsec', value('budget.goal_arcsec', 0, 30));
    if (maybe()) {
      set(doc, 'budget.rows', [
        { group: 'star_tracker', name: text() || 'row', sigma_arcsec: value('budget.rows[].sigma_arcsec', 0, 5) },
        { group: 'computation', name: 'from covariance', from_covariance: 'tracker_noise', note: text() },
      ]);
    }
  }
  return doc;
}

test('a link put in the address bar is followed in place; Back, undo, a bad link, leaving at once', async () => {
  const errors = consoleErrors.length;
  const a = { name: 'A', tracker: { mag_limit: 3.0 } };
  const b = { name: 'B', tracker: { mag_limit: 4.0 } };
  const link = (d) => `#s=${encodeURIComponent(JSON.stringify(d))}`;
  const now = () => page.evaluate(() => ({
    scenario: window.padsState.scenario,
    drawn: window.padsState.renderedRevision === window.padsState.revision,
    link: decodeURIComponent(location.hash),
  }));
  const until = async (want, what) => {
    await page.waitForFunction((w) => JSON.stringify(window.padsState.scenario) === w
      && window.padsState.renderedRevision === window.padsState.revision, JSON.stringify(want), { timeout: 60_000 })
      .catch(async (e) => assert.fail(`${what}: ${e.message}; the page: ${JSON.stringify(await now())}`));
  };
  await open(link(a));
  // Typed or pasted (a same-document navigation: no reload): the page loads the document, draws
  // it (the CLI's count) and the link is the document's.
  await page.evaluate((h) => { location.hash = h; }, link(b));
  await until(b, 'the pasted link');
  assert.equal(await page.textContent('#sighting-count'), String(cli(['availability'], b).sightings.length));
  // (the page's trade study joins the link: a link without one keeps the page's)
  assert.equal((await now()).link.split('&')[0], decodeURIComponent(link(b)));
  // Back: the document before; undo after that returns to B (following a link is an edit).
  await page.goBack();
  await until(a, 'Back');
  await page.click('#undo');
  await until(b, 'undo');
  // An unreadable link: said in words; the scenario on screen stays.
  await page.evaluate(() => { location.hash = '#s=%7B%22name%22%3A'; });
  await page.waitForFunction(() => document.getElementById('import-error').textContent !== '');
  assert.match(await page.textContent('#import-error'), /^The scenario in the link cannot be read \(.+\); keeping the scenario on screen\.$/);
  assert.deepEqual((await now()).scenario, b);
  // A link typed and the page reloaded at once (before it is followed): the reload opens the link.
  await page.evaluate((h) => { location.hash = h; }, link(a));
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  await until(a, 'the link after an immediate reload');
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors, no foreign requests');
});

test('random valid scenarios round-trip exactly through the link, localStorage and export/import', async () => {
  const errors = consoleErrors.length;
  await open();
  const rules = await page.evaluate(() => window.padsApi.rules());
  const gyros = (await page.evaluate(() => window.padsApi.gyroPresets())).map((g) => g.preset);
  const rand = prng(20260315);
  const docs = [];
  let tried = 0;
  while (docs.length < 50 && tried < 1000) {
    tried++;
    const doc = randomScenario(rand, rules, gyros);
    if (await page.evaluate(async (d) => (await window.padsApi.validate(d)).valid, doc)) docs.push(doc);
  }
  assert.equal(docs.length, 50, `50 valid scenarios from ${tried} drawn`);
  const dir = mkdtempSync(path.join(OUT, 'roundtrip-'));
  const stateNow = async () => {
    // localStorage is written when the page is idle after drawing (or when it is left).
    await page.waitForFunction(() => document.body.dataset.stored === document.body.dataset.recomputes);
    return stateNowRaw();
  };
  const stateNowRaw = () => page.evaluate(() => ({
    scenario: window.padsState.scenario,
    link: JSON.parse(decodeURIComponent(location.hash.replace(/^#s=/, '').split('&')[0])),
    stored: JSON.parse(localStorage.getItem('pads.scenario.v1')).scenario,
    valid: document.getElementById('stale').hidden && window.padsState.lastValid !== null,
  }));
  for (const [i, doc] of docs.entries()) {
    const file = path.join(dir, `${i}.json`);
    writeFileSync(file, JSON.stringify(doc));
    await importFile(file);
    const imported = await stateNow();
    assert.deepEqual(imported, { scenario: doc, link: doc, stored: doc, valid: true }, `#${i} imported`);
    assert.deepEqual(JSON.parse(await downloaded('#export-scenario')), doc, `#${i} exported`);
    // Every fifth scenario also through a page load (about 1.5 s each on the shared machine):
    // the link alone (as in a fresh tab, without storage), then the storage alone.
    if (i % 5 !== 0) continue;
    const hash = await page.evaluate(() => location.hash);
    await page.evaluate(() => localStorage.removeItem('pads.scenario.v1'));
    await open(hash);
    assert.deepEqual((await stateNow()).scenario, doc, `#${i} from the link`);
    // Storage alone (the page without a link).
    await open();
    assert.deepEqual((await stateNow()).scenario, doc, `#${i} from localStorage`);
  }
  rmSync(dir, { recursive: true, force: true });
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors, no foreign requests');
});

test('a user catalog replaces the shipped one, is kept, and can be dropped', async () => {
  const errors = consoleErrors.length;
  await open();
  await page.evaluate(() => localStorage.removeItem('pads.userCatalog.v1'));
  await open();
  const doc = { tracker: { gimbal_min_deg: -40, gimbal_max_deg: 40 } };
  const file = path.join(OUT, 'user-catalog-scenario.json');
  writeFileSync(file, JSON.stringify(doc));
  await importFile(file);
  const shipped = cli(['availability'], doc);
  assert.equal((await page.textContent('#sighting-count')).trim(), String(shipped.sightings.length));

  // A bad file: line, column and value; nothing changes.
  const bad = path.join(OUT, 'bad-catalog.csv');
  writeFileSync(bad, 'ra_deg,dec_deg,vmag\n10,20,3\n400,20,3\n');
  await loadCatalog(bad);
  assert.match(await page.textContent('#user-catalog-error'), /^bad-catalog\.csv: line 3, column ra_deg: .*“400”/);
  assert.equal(await page.isDisabled('#catalog-user-option'), true);

  await loadCatalog(USER_CSV);
  assert.equal(await page.textContent('#user-catalog-error'), '');
  const withUser = { ...doc, catalog: 'user' };
  assert.deepEqual(await page.evaluate(() => window.padsState.scenario), withUser);
  assert.equal(await page.inputValue('#catalog'), 'user');
  assert.match(await page.textContent('#catalog-active'), /^Active: your catalog “stars”, 250 stars .*kept in this browser\.$/);
  const native = execFileSync('cargo', ['run', '-q', '-p', 'pads-cli', '--', 'availability', '--catalog-csv', USER_CSV], {
    cwd: ROOT, input: JSON.stringify(withUser), encoding: 'utf8', maxBuffer: 64 << 20,
  });
  const user = JSON.parse(native);
  assert.notEqual(user.sightings.length, shipped.sightings.length, 'the catalog matters');
  const shown1 = await shown();
  assert.deepEqual(shown1, {
    count: String(user.sightings.length),
    maxGap: `${gapText(user.gaps.max_deg)} (${(user.gaps.max_s / 60).toFixed(1)} min)`,
  });
  assert.equal((await page.textContent('#catalog-info')).trim(), 'stars, 250 stars');
  assert.match(await page.textContent('#export-note'), /"catalog": "user"/);
  assert.equal(JSON.parse(await downloaded('#export-scenario')).catalog, 'user');

  // A season sweep in the worker uses the same catalog (the CLI's numbers).
  const days = JSON.parse(execFileSync('cargo', ['run', '-q', '-p', 'pads-cli', '--', 'sweep', '--days', '3', '--format', 'json', '--catalog-csv', USER_CSV], {
    cwd: ROOT, input: JSON.stringify(withUser), encoding: 'utf8',
  }));
  await page.fill('#sweep-days', '3');
  await page.click('#sweep-run');
  await page.waitForFunction(() => /days:/.test(document.getElementById('sweep-status').textContent), null, { timeout: 60_000 });
  assert.match(await page.textContent('#sweep-status'), new RegExp(`^3 days: ${Math.min(...days.map((d) => d.count))}–`));

  // Kept across a reload.
  await open();
  assert.deepEqual(await shown(), shown1);
  assert.equal(await page.inputValue('#catalog'), 'user');

  // Back to the shipped catalog: the field goes, the fidelity's default applies.
  const beforeClear = await recomputes();
  await page.click('#user-catalog-clear');
  await page.waitForFunction((k) => Number(document.body.dataset.recomputes) > k, beforeClear);
  assert.deepEqual(await page.evaluate(() => window.padsState.scenario), doc);
  assert.equal((await page.textContent('#sighting-count')).trim(), String(shipped.sightings.length));
  assert.match(await page.textContent('#catalog-active'), /^Active: the catalog of the fidelity/);
  await open();
  assert.equal(await page.isDisabled('#catalog-user-option'), true, 'forgotten after a reload');
  rmSync(bad);
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors, no foreign requests');
});

test('a Monte-Carlo runs in the worker, matches the CLI, shows progress and can be cancelled', async () => {
  const errors = consoleErrors.length;
  await open();
  const doc = { fidelity: 'seed1974' };
  const file = path.join(OUT, 'mc-scenario.json');
  writeFileSync(file, JSON.stringify(doc));
  await importFile(file);
  const native = cli(['montecarlo', '--runs', '200', '--seed', '5'], doc);
  await page.fill('#mc-runs', '200');
  await page.fill('#mc-seed', '5');
  await page.click('#mc-run');
  await page.waitForFunction(() => / in [\d.]+ s \(seed 5\)\.$/.test(document.getElementById('mc-status').textContent), null, { timeout: 60_000 });
  assert.match(await page.textContent('#mc-status'), new RegExp(`^200 runs × ${native.updates.length} updates in`));
  assert.equal((await page.textContent('#mc-nees')).trim(), `${native.mean_nees.toFixed(3)} (6)`);
  assert.equal((await page.textContent('#mc-bound')).trim(),
    `${native.nees_interval_95[0].toFixed(3)} – ${native.nees_interval_95[1].toFixed(3)}`);
  const last = native.updates[native.updates.length - 1];
  const roll = await page.$$eval('#mc-axes tr:first-child td', (tds) => tds.map((t) => t.textContent));
  assert.deepEqual(roll.slice(0, 2), [last.covariance_post_sigma_arcsec[0].toFixed(3), last.sample_post_rms_arcsec[0].toFixed(3)]);
  assert.ok(await page.isVisible('#chart-montecarlo canvas'), 'Monte-Carlo chart drawn');
  const csv = (await downloaded('#download-mc-csv')).trim().split('\n');
  assert.equal(csv.length, native.updates.length + 1);
  assert.ok(csv[0].startsWith('t_s,covariance_pre_sigma_arcsec_roll,'));
  const json = JSON.parse(await downloaded('#download-mc-json'));
  assert.equal(json.updates.length, native.updates.length);
  // The numbers are the CLI's (wasm libm vs the C library: last-bit differences only).
  for (const [k, u] of json.updates.entries()) {
    const n = native.updates[k];
    assert.ok(Math.abs(u.nees_post - n.nees_post) <= 1e-9 * n.nees_post, `update ${k}`);
  }
  const svg = await downloaded('[data-download="montecarlo"][data-format="svg"]');
  assert.ok(svg.startsWith('<svg') && svg.includes('Monte-Carlo, 200 runs (seed 5)'));
  await page.screenshot({ path: path.join(OUT, '07-montecarlo.png'), fullPage: true });

  // A long one (100 000 runs × the updates, several seconds): progress moves, Cancel stops it
  // and the terminated worker never reports.
  await page.fill('#mc-runs', '100000');
  await page.click('#mc-run');
  await page.waitForFunction(() => /^Running 100000 runs × \d+ updates \(\d+ steps\): [\d.]+ s…$/.test(document.getElementById('mc-status').textContent));
  // The bar moves with the runs (the core reports each; the worker thins them to 50 ms).
  await page.waitForFunction(() => {
    const bar = /** @type {HTMLProgressElement} */ (document.getElementById('mc-progress'));
    return bar.hasAttribute('value') && bar.value > 0 && bar.value < 1;
  }, null, { timeout: 60_000 });
  const t1 = await page.textContent('#mc-status');
  await page.waitForFunction((t) => document.getElementById('mc-status').textContent !== t, t1);
  assert.equal(await page.isDisabled('#mc-run'), true);
  await page.click('#mc-cancel');
  assert.equal((await page.textContent('#mc-status')).trim(), 'Cancelled.');
  await page.waitForTimeout(3000);
  assert.equal((await page.textContent('#mc-status')).trim(), 'Cancelled.');
  assert.equal(await page.isDisabled('#mc-run'), false);
  assert.equal((await page.textContent('#mc-nees')).trim(), `${native.mean_nees.toFixed(3)} (6)`, 'the last result stays');
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors, no foreign requests');
});

test('the tracker kinds compared on the scenario are the CLI\'s', async () => {
  const errors = consoleErrors.length;
  await open();
  const doc = { tracker: { gimbal_min_deg: -30, gimbal_max_deg: 30 } };
  const file = path.join(OUT, 'compare-scenario.json');
  writeFileSync(file, JSON.stringify(doc));
  await importFile(file);
  const native = cli(['compare'], doc);
  await page.click('#compare-run');
  await page.waitForFunction(() => /^Compared in/.test(document.getElementById('compare-status').textContent));
  const rows = await page.$$eval('#compare-rows tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  assert.deepEqual(rows.map((r) => r.slice(0, 3)), native.kinds.map((k) => [
    { single_gimbal: 'single-axis gimbal', two_axis: 'two-axis gimbal', fixed_head: 'fixed heads' }[k.kind],
    String(k.sightings_per_orbit), `${k.max_gap_deg.toFixed(2)}° (${(k.max_gap_s / 60).toFixed(1)} min)`]));
  assert.deepEqual(rows.map((r) => r[3]), native.kinds.map((k) => `${k.mean_sigma_arcsec.map((x) => x.toFixed(2)).join(' / ')} ″`));
  // Mass and power beside the accuracy: the CLI's hardware totals (printed to 0.1 kg, 1 W).
  assert.deepEqual(rows.map((r) => r.slice(6, 8)), native.kinds.map((k) => [`${k.hardware.mass_kg.toFixed(1)} kg`, `${k.hardware.power_w.toFixed(0)} W`]));
  assert.equal(rows[0][6], '31.8 kg', 'single gimbal: report Table 2-1, 70 lb');
  assert.ok((await downloaded('[data-download="compare"][data-format="svg"]')).includes('two-axis gimbal'), 'comparison chart');
  const csv = (await downloaded('#download-compare-csv')).trim().split('\n');
  assert.equal(csv.length, 4);
  assert.deepEqual(JSON.parse(await downloaded('#download-compare-json')).kinds.map((k) => k.kind), native.kinds.map((k) => k.kind));
  // Pinned as baseline, then a wider gimbal: each kind's Δ is the difference of the two CLI runs.
  await page.click('#pin-current');
  await change('#gimbal-freedom', '60');
  const wider = { tracker: { gimbal_min_deg: -60, gimbal_max_deg: 60 } };
  const after = cli(['compare'], wider);
  await page.click('#compare-run');
  await page.waitForFunction(() => /^Compared in/.test(document.getElementById('compare-status').textContent));
  assert.match(await page.textContent('#compare-delta-head'), /Δ budget vs baseline/);
  const deltas = await page.$$eval('#compare-rows tr', (trs) => trs.map((tr) => tr.cells[9].textContent));
  const sig = (x, d) => (Number(x.toFixed(d)) > 0 ? `+${x.toFixed(d)}` : x.toFixed(d));
  assert.deepEqual(deltas, after.kinds.map((k, i) => `${k.budget_total_arcsec.map((x, a) => sig(x - native.kinds[i].budget_total_arcsec[a], 2)).join(' / ')} ″, ${sig(k.hardware.mass_kg - native.kinds[i].hardware.mass_kg, 1)} kg`));
  const csvDelta = (await downloaded('#download-compare-csv')).trim().split('\n');
  assert.ok(csvDelta[0].endsWith('delta_mass_kg,delta_power_w'), csvDelta[0]);
  await page.click('[data-testid="pin-remove"]');
  await change('#gimbal-freedom', '31');
  assert.match(await page.textContent('#compare-status'), /earlier version/);
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors, no foreign requests');
});

test('the README\'s embed example works as written', async () => {
  // The example in README.md is www/embed.html, verbatim.
  const example = readFileSync(path.join(ROOT, 'www', 'embed.html'), 'utf8');
  const readme = readFileSync(path.join(ROOT, 'README.md'), 'utf8');
  assert.ok(readme.includes(example), 'README.md shows www/embed.html verbatim');

  const doc = { tracker: { gimbal_min_deg: -30, gimbal_max_deg: 30 } };
  const native = cli(['availability'], doc);
  const errors = consoleErrors.length;
  await page.goto(`${baseUrl}embed.html`);
  await page.waitForFunction(() => document.getElementById('out').textContent !== 'loading…');
  assert.equal((await page.textContent('#out')).trim(),
    `${native.sightings.length} sightings per orbit, largest gap ${native.gaps.max_deg.toFixed(2)}°`);
  assert.ok(await page.$('#sky svg'), 'the sky map is in the page');
  assert.equal(consoleErrors.length, errors, `no console errors: ${consoleErrors.slice(errors)}`);
});

/** A GET of the server with the given request headers: status, headers, body bytes. */
function get(url, headers) {
  return new Promise((resolve, reject) => {
    http.get(url, { headers }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
    }).on('error', reject);
  });
}

test('the server sends compressed files that decode to the files, and revalidates', async () => {
  // What is compared: each compressed response, decoded with node's zlib, against the file's
  // bytes; then a revalidation with its ETag answers 304 (no body).
  const files = ['index.html', 'app.js', 'engine-worker.js', 'style.css', 'pkg/pads_web.js', 'pkg/pads_web_bg.wasm'];
  // scripts/test-e2e.sh installs the brotli module; without it the server sends gzip (it says
  // so when it starts) and the first load is about 1.11 MB.
  const brotli = !/no brotli module/.test(serverStart);
  const codings = [['br, gzip', brotli ? 'br' : 'gzip', brotli ? brotliDecompressSync : gunzipSync], ['gzip', 'gzip', gunzipSync]];
  for (const f of files) {
    const bytes = readFileSync(path.join(ROOT, 'www', f));
    for (const [accept, coding, decode] of codings) {
      const r = await get(`${baseUrl}${f}`, { 'Accept-Encoding': accept });
      assert.equal(r.status, 200, f);
      assert.equal(r.headers['content-encoding'], coding, `${f} ${accept}`);
      assert.match(r.headers.vary, /Accept-Encoding/);
      assert.ok(r.body.length < bytes.length, `${f}: ${r.body.length} < ${bytes.length} bytes`);
      assert.ok(decode(r.body).equals(bytes), `${f} (${coding}) decodes to the file`);
      const again = await get(`${baseUrl}${f}`, { 'Accept-Encoding': accept, 'If-None-Match': r.headers.etag });
      assert.equal(again.status, 304, `${f}: revalidated`);
      assert.equal(again.body.length, 0);
    }
    const plain = await get(`${baseUrl}${f}`, {});
    assert.equal(plain.headers['content-encoding'], undefined, `${f} uncompressed when not accepted`);
    assert.ok(plain.body.equals(bytes));
  }
  assert.equal((await get(`${baseUrl}pkg/pads_web_bg.wasm`, {})).headers['content-type'], 'application/wasm');

  // A first load in the browser (cache cleared): the bytes the server sent, from its log.
  const cdp = await context.newCDPSession(page);
  await cdp.send('Network.clearBrowserCache');
  await page.goto('about:blank');
  const from = serverLog.length;
  await page.goto(baseUrl);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  await page.waitForTimeout(500);
  const lines = serverLog.slice(from).split('\n').filter((l) => /" 200 \d+ /.test(l));
  const sent = lines.map((l) => Number(l.match(/" 200 (\d+) /)[1]));
  const total = sent.reduce((a, b) => a + b, 0);
  const wasm = lines.filter((l) => l.includes('.wasm'));
  console.log(`first load: ${lines.length} files, ${total} bytes sent (${wasm.length} wasm fetch: ${wasm.map((l) => l.match(/" 200 (\d+) (\w+)/).slice(1).join(' ')).join(', ')})`);
  writeFileSync(path.join(OUT, 'transfer.json'), `${JSON.stringify({ files: lines.length, bytes: total, lines }, null, 2)}\n`);
  if (brotli) assert.ok(total <= 1.1e6, `first load ${total} bytes ≤ 1.1 MB`);
  else console.log('no brotli module on this machine: the 1.1 MB budget is not checked');
  assert.ok(total <= 1.2e6, `first load ${total} bytes ≤ 1.2 MB`);
  // Reload: every file revalidated (304), nothing sent again.
  const from2 = serverLog.length;
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  const resent = serverLog.slice(from2).split('\n').filter((l) => /" 200 \d+ /.test(l)).map((l) => Number(l.match(/" 200 (\d+) /)[1]));
  console.log(`reload: ${resent.reduce((a, b) => a + b, 0)} bytes sent again`);
});

test('latest wins: after rapid edits the page shows the last edit\'s result', async () => {
  // What is compared: after ten edits in one task (each superseding the last), the sighting
  // count and largest gap shown, against the CLI's availability of the last document; the
  // superseded revisions are not all drawn.
  const errors = consoleErrors.length;
  await open();
  const file = path.join(OUT, 'latest-scenario.json');
  writeFileSync(file, JSON.stringify({}));
  await importFile(file);
  const last = '3.3';
  const drawn = await page.evaluate(async (lastValue) => {
    const el = document.getElementById('mag-limit');
    const seen = new Set();
    const obs = setInterval(() => seen.add(window.padsState.renderedRevision), 0);
    for (const v of ['3.0', '3.1', '3.2', '3.4', '3.5', '3.6', '3.7', '3.8', '3.9', lastValue]) {
      el.value = v;
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }
    const rev = window.padsState.revision;
    while (window.padsState.renderedRevision < rev) await new Promise((r) => setTimeout(r, 5));
    clearInterval(obs);
    return { rev, seen: [...seen] };
  }, last);
  const doc = { tracker: { mag_limit: Number(last) } };
  assert.deepEqual(await page.evaluate(() => window.padsState.scenario), doc);
  const native = cli(['availability'], doc);
  assert.deepEqual(await shown(), {
    count: String(native.sightings.length),
    maxGap: `${gapText(native.gaps.max_deg)} (${(native.gaps.max_s / 60).toFixed(1)} min)`,
  });
  assert.equal(await page.evaluate(() => window.padsState.breakdown.revision), drawn.rev);
  assert.ok(drawn.seen.filter((r) => r > drawn.rev - 10 && r < drawn.rev).length < 9, `superseded revisions skipped: ${drawn.seen}`);
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors');
});

/** Every chart and table of the page at the current viewport: chart errors shown, charts not
 *  drawn, table columns that cannot be reached, and the page's horizontal overflow. */
function layoutProblems(p) {
  return p.evaluate(() => {
    const problems = [];
    for (const note of document.querySelectorAll('[data-testid="chart-error"]')) {
      if (!note.hidden) problems.push(`chart error in ${note.parentElement.id}: ${note.textContent}`);
    }
    for (const box of document.querySelectorAll('.chart')) {
      const c = box.querySelector('canvas');
      if (c && !c.hidden && c.getBoundingClientRect().width > box.getBoundingClientRect().width + 1) {
        problems.push(`${box.id} wider than its box`);
      }
    }
    for (const table of document.querySelectorAll('main table')) {
      const wrap = table.closest('.table-wrap');
      const name = table.dataset.testid || table.className;
      if (!wrap) { problems.push(`${name}: not in a scrolling wrapper`); continue; }
      if (wrap.getClientRects().length === 0) continue; // hidden (e.g. the Δ tables without pins)
      const card = wrap.closest('.card').getBoundingClientRect();
      const w = wrap.getBoundingClientRect();
      if (w.right > card.right + 0.5 || w.left < card.left - 0.5) problems.push(`${name}: wrapper outside its card`);
      const overflowX = getComputedStyle(wrap).overflowX;
      if (wrap.scrollWidth > wrap.clientWidth + 1 && !['auto', 'scroll'].includes(overflowX)) problems.push(`${name}: cut off`);
      // Scrolled to its end, the last column is inside the wrapper.
      const before = wrap.scrollLeft;
      wrap.scrollLeft = wrap.scrollWidth;
      const cells = table.querySelectorAll('thead th');
      const lastCell = cells[cells.length - 1];
      if (lastCell && table.getBoundingClientRect().width > 0) {
        const r = lastCell.getBoundingClientRect();
        if (r.right > wrap.getBoundingClientRect().right + 1) problems.push(`${name}: last column "${lastCell.textContent}" unreachable`);
      }
      wrap.scrollLeft = before;
    }
    if (document.documentElement.scrollWidth > window.innerWidth + 1) {
      problems.push(`the page scrolls sideways: ${document.documentElement.scrollWidth} > ${window.innerWidth}`);
    }
    return problems;
  });
}

test('every chart and table fits a phone; the controls are a drawer', async () => {
  const errors = consoleErrors.length;
  for (const [w, h] of [[320, 640], [390, 844], [1440, 900]]) {
    await page.setViewportSize({ width: w, height: h });
    await open();
    const phone = w < 900;
    // The charts run on demand too: a comparison, a short sweep, a small Monte-Carlo.
    await page.fill('#sweep-days', '3');
    await page.click('#sweep-run');
    await page.waitForFunction(() => /days:/.test(document.getElementById('sweep-status').textContent), null, { timeout: 60_000 });
    await page.click('#compare-run');
    await page.waitForFunction(() => /^Compared in/.test(document.getElementById('compare-status').textContent), null, { timeout: 60_000 });
    await page.fill('#mc-runs', '20');
    await page.click('#mc-run');
    await page.waitForFunction(() => /\(seed \d+\)\.$/.test(document.getElementById('mc-status').textContent), null, { timeout: 60_000 });
    await page.locator('#encoder').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => window.padsEncoderState.runs > 0, null, { timeout: 60_000 });
    // The calibration section computes (and draws) when in view.
    await page.locator('#calibration').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => window.padsCharts.charts.get('calibration').showing === 'canvas', null, { timeout: 60_000 });
    // A pinned design: its Δ tables (figure, baseline, current, Δ) are checked too.
    await page.click('#pin-current');
    await page.waitForFunction(() => document.querySelectorAll('table.ab tbody tr').length > 0
      && [...document.querySelectorAll('.ab-wrap')].every((w) => !w.hidden), null, { timeout: 60_000 });
    await page.evaluate(() => window.scrollTo(0, 0));
    assert.deepEqual(await layoutProblems(page), [], `${w}×${h}`);
    const drawn = await page.$$eval('.chart canvas', (cs) => cs.filter((c) => !c.hidden).map((c) => c.parentElement.id));
    // (The budget's bars are a chart when a design is pinned.)
    assert.deepEqual(drawn.sort(), ['chart-attitude', 'chart-budget', 'chart-calibration', 'chart-compare', 'chart-encoder-error', 'chart-encoder-histogram',
      'chart-gaps', 'chart-gyro', 'chart-montecarlo', 'chart-sky', 'chart-sweep'], `${w}×${h}: every chart drawn`);
    await page.screenshot({ path: path.join(OUT, `layout-${w}x${h}.png`) });
    await page.screenshot({ path: path.join(OUT, `layout-${w}x${h}-full.png`), fullPage: true });
    if (phone) {
      // The first result is in the first screen; the controls are one tap away.
      const top = await page.evaluate(() => document.getElementById('sighting-count').getBoundingClientRect().bottom);
      assert.ok(top < h, `the first result is on the first screen (${top} px)`);
      assert.equal(await page.isVisible('#controls-toggle'), true);
      await page.click('#controls-toggle');
      await page.waitForTimeout(300);
      const field = await page.evaluate(() => document.getElementById('preset').getBoundingClientRect().top);
      assert.ok(field >= 0 && field < h, `a control in view after one tap (${field} px)`);
      await page.screenshot({ path: path.join(OUT, `layout-${w}x${h}-controls.png`) });
      await page.click('#controls-toggle');
    }
    await page.click('[data-testid="pin-remove"]');
  }
  await page.setViewportSize({ width: 1280, height: 800 });
  assert.deepEqual(consoleErrors.slice(errors), [], 'no console errors');
});
