// End-to-end test of the page's Encoder section (www/encoder.js): the system's Chromium, driven
// by playwright-core, against scripts/serve.py on 127.0.0.1, as e2e.test.mjs.
//
// What is compared with what: the configuration table the page shows against `pads encoder`
// (the native build of the same core) for the same encoder document — the defaults, then the
// front-end jitter changed — at the page's printed precision (std to 2 decimals, p-p to 1, std
// in arcsec to 2); the report's figure against the CLI's report_checks text; an invalid value's
// message against the CLI's own error text for it; a downloaded chart SVG against
// `pads chart encoder-histogram` at the same size, byte for byte. The wasm simulation time
// (performance.now() around `encoder()` for fresh documents) is written to
// target/e2e/encoder-timings.json and printed.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, OUT, PADS, ROOT, startServer } from './lib.mjs';


let server;
let baseUrl;
let userDataDir;
let context;
let page;
const consoleErrors = [];

/** Runs the native CLI with `input` on standard input; its standard output. */
function cliText(args, input) {
  return execFileSync(PADS, args, { cwd: ROOT, input, encoding: 'utf8', maxBuffer: 64 << 20 });
}

const encoderCli = (doc) => JSON.parse(cliText(['encoder', '--compact'], JSON.stringify(doc)));

/** The CLI's error for an invalid encoder document (exit status 2, JSON on standard error). */
function encoderCliError(doc) {
  const r = spawnSync(PADS, ['encoder'], { cwd: ROOT, input: JSON.stringify(doc), encoding: 'utf8' });
  assert.equal(r.status, 2, `pads encoder refuses ${JSON.stringify(doc)}`);
  return JSON.parse(r.stderr);
}

const runs = async () => Number(await page.getAttribute('#encoder', 'data-runs') || '0');

/** Fills an encoder input and waits until the section has updated. */
async function change(selector, value) {
  const n = await runs();
  await page.fill(selector, value);
  await page.waitForFunction((k) => Number(document.getElementById('encoder').dataset.runs || 0) > k, n,
    { timeout: 60_000 });
}

/** The table as shown: configuration → its cells. */
async function table() {
  return page.$$eval('#encoder-rows tr', (rows) => Object.fromEntries(rows.map((r) => [
    r.dataset.configuration, [...r.children].map((c) => c.textContent.trim()),
  ])));
}

const REPORT_CHECK = {
  as_built: 'present noise performance',
  passive_phase_shifter: 'passive phase shifter: width of the distribution',
  quiet_amplifiers: 'quiet_amplifiers: one fix alone',
  crystal_vco: 'crystal_vco: one fix alone',
  both_fixes: "both fixes, ideal phase meter (the report's assumption)",
};

/** The table's numbers and report texts must be the CLI's at the printed precision. */
function assertTableIsTheClis(shown, native) {
  assert.deepEqual(Object.keys(shown), native.configurations.map((c) => c.name),
    'five configurations, in the CLI order');
  assert.equal(Object.keys(shown).length, 5);
  for (const c of native.configurations) {
    const cells = shown[c.name];
    assert.equal(cells[1], c.std_counts.toFixed(2), `${c.name} std counts`);
    assert.equal(cells[2], c.peak_to_peak_counts.toFixed(1), `${c.name} p-p counts`);
    assert.equal(cells[3], `±${c.half_width_counts.toFixed(1)}`, `${c.name} half-width`);
    assert.equal(cells[4], c.std_arcsec.toFixed(2), `${c.name} std arcsec`);
    assert.equal(cells[5], c.noise_quantization_1sigma_arcsec.toFixed(2), `${c.name} 1σ arcsec`);
    const check = native.report_checks.find((k) => k.quantity === REPORT_CHECK[c.name]);
    assert.ok(check, `${c.name}: the CLI has its report check`);
    assert.ok(cells[6].startsWith(check.report), `${c.name} report: ${cells[6]}`);
  }
}

before(async () => {
  mkdirSync(OUT, { recursive: true });
  const s = await startServer();
  server = s.proc;
  baseUrl = s.url;
  userDataDir = mkdtempSync(path.join(tmpdir(), 'pads-e2e-encoder-'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
    viewport: { width: 1280, height: 800 },
    acceptDownloads: true,
  });
  page = context.pages()[0] || await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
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

/** Byte-identical SVG; a failure names the first differing line (both files in target/e2e/). */
function assertSameSvg(page, native) {
  if (page === native) return;
  const a = page.split('\n');
  const b = native.split('\n');
  const i = a.findIndex((line, k) => line !== b[k]);
  assert.fail(`the page's chart differs from the CLI's at line ${i + 1}:\npage ${a[i]}\ncli  ${b[i]}`);
}

async function downloadedBytes(selector) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return readFileSync(await download.path());
}

test('the Encoder section shows the CLI numbers, follows a change and reports invalid input', async () => {
  const nativeDefault = encoderCli({});
  await page.goto(baseUrl);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
  await page.waitForSelector('#encoder[data-ready="true"]');
  // The simulation starts when the section is shown.
  await page.locator('#encoder').scrollIntoViewIfNeeded();
  await page.waitForSelector('#encoder-rows tr', { timeout: 60_000 });
  assertTableIsTheClis(await table(), nativeDefault);
  await page.waitForFunction(() => window.padsEncoderState.runs > 0);
  assert.ok(await page.isVisible('#chart-encoder-histogram canvas'), 'histogram drawn');
  assert.ok(await page.isVisible('#chart-encoder-error canvas'), 'error curve drawn');
  assert.equal(await page.locator('#encoder-checks tr').count(), nativeDefault.report_checks.length);
  await page.locator('#encoder').screenshot({ path: path.join(OUT, 'encoder-01-default.png') });

  // The histogram SVG on screen is the CLI's at the same size, byte for byte.
  const svg = await page.evaluate(() => window.padsCharts.svg('encoder-histogram'));
  const [w, h] = [svg.match(/width="(\d+)"/)[1], svg.match(/height="(\d+)"/)[1]];
  const nativeSvg = cliText(['chart', 'encoder-histogram', '--width', w, '--height', h], '{}');
  writeFileSync(path.join(OUT, 'encoder-histogram.page.svg'), svg);
  writeFileSync(path.join(OUT, 'encoder-histogram.cli.svg'), nativeSvg);
  assertSameSvg(svg, nativeSvg.replace(/\n$/, ''));
  const downloaded = (await downloadedBytes('[data-enc-download="encoder-histogram"][data-format="svg"]')).toString('utf8');
  assert.equal(downloaded, svg);
  const png = await downloadedBytes('[data-enc-download="encoder-error"][data-format="png"]');
  assert.deepEqual([...png.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], 'a PNG file');
  const csv = (await downloadedBytes('#encoder-csv')).toString('utf8').trim().split('\n');
  assert.equal(csv.length, 6, 'a header and five configurations');
  assert.ok(csv[0].startsWith('configuration,description,std_counts,peak_to_peak_counts,'), csv[0]);
  const json = JSON.parse((await downloadedBytes('#encoder-json')).toString('utf8'));
  assert.deepEqual(json.configurations.map((c) => c.std_counts),
    nativeDefault.configurations.map((c) => c.std_counts), 'the table JSON holds the engine values');

  // A parameter: the front-end jitter 75 → 30 ns; the table follows, and is the CLI's.
  await change('#enc-fe-jitter', '30');
  const doc30 = { noise: { front_end_jitter_rms_ns: 30 } };
  assert.deepEqual(await page.evaluate(() => window.padsEncoderState.doc), doc30);
  const native30 = encoderCli(doc30);
  assert.notEqual(native30.configurations[0].std_counts.toFixed(2),
    nativeDefault.configurations[0].std_counts.toFixed(2), 'the change matters');
  const shown30 = await table();
  assertTableIsTheClis(shown30, native30);
  await page.locator('#encoder').screenshot({ path: path.join(OUT, 'encoder-02-jitter-30.png') });

  // An invalid value: the engine's message at the control (the CLI's text for the same
  // document); the last valid table stays, marked stale.
  await change('#enc-fe-jitter', '-5');
  const err = encoderCliError({ noise: { front_end_jitter_rms_ns: -5 } });
  const expected = err.message.split('\n')[1];
  assert.equal(expected, 'noise.front_end_jitter_rms_ns = -5.0: out of range (allowed: 0 ≤ x ≤ 10000 ns)');
  assert.equal((await page.textContent('#enc-fe-jitter-error')).trim(), expected);
  assert.equal(await page.getAttribute('#enc-fe-jitter', 'aria-invalid'), 'true');
  assert.deepEqual(await table(), shown30);
  assert.equal(await page.isVisible('#encoder-stale'), true);
  await page.locator('#encoder').screenshot({ path: path.join(OUT, 'encoder-03-invalid.png') });

  // A cross-field rule lands at its control too (histogram batch larger than the run).
  await change('#enc-fe-jitter', '');
  await change('#enc-readings', '200');
  await change('#enc-batch', '500');
  const cross = encoderCliError({ readings: 200, histogram_samples: 500 }).message.split('\n')[1];
  assert.equal((await page.textContent('#enc-batch-error')).trim(), cross);
  await change('#enc-batch', '');
  await change('#enc-readings', '');
  assertTableIsTheClis(await table(), nativeDefault);
  assert.equal(await page.isVisible('#encoder-stale'), false);

  // The wasm simulation time: fresh documents (other seeds), so that the cache cannot answer.
  // Timed in the engine worker (the call alone, without the messages).
  const timings = await page.evaluate(async () => {
    const ms = [];
    for (let seed = 1; seed <= 5; seed++) ms.push((await window.padsEngine.timed('encoder', { seed })).ms);
    const cachedMs = (await window.padsEngine.timed('encoder', { seed: 5 })).ms;
    return { simulateMs: ms, cachedMs, page: window.padsEncoderState.timings };
  });
  writeFileSync(path.join(OUT, 'encoder-timings.json'), `${JSON.stringify(timings, null, 2)}\n`);
  const sorted = [...timings.simulateMs].sort((a, b) => a - b);
  console.log(`wasm encoder() default simulation: ${sorted.map((t) => t.toFixed(1)).join(', ')} ms; cached ${timings.cachedMs.toFixed(2)} ms`);
  assert.ok(timings.cachedMs < sorted[0], 'the cache answers without simulating');
  assert.deepEqual(consoleErrors, []);
});
