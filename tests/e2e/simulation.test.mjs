// End-to-end test of proof by simulation on the page (issue 15): the attitude chart's simulated
// error trace and the Monte-Carlo card's "nonlinear truth + EKF" runs (Debian's Chromium driven
// by playwright-core, against scripts/serve.py).
//
// What is compared with what:
// - the trace: the attitude chart's SVG has the error panel with one polyline per axis in the
//   axis colours inside its plot, and the legend names the seed shown; the readout at a pixel of
//   the error panel is the engine's pick there, and its nearest sample equals the native CLI's
//   `pads simulate --runs 1 --seed S` first run at that index (time to 1e-14 relative, the
//   last bit of the pass geometry's trigonometry; the errors to
//   1e-9 relative of the sample's σ — the wasm build's libm (sin, cos, ln of the normal draws)
//   may differ from glibc's in the last bit, and the stable filter carries such a difference
//   along without growth; the run's whole history is compared, and the largest difference
//   found is printed: 2.5e-10 on the default scenario);
// - "New sample" shows a new seed and a different trace, equal to the engine's one-run
//   simulation with that seed; the toggle hides the panel;
// - the Monte-Carlo card's truth + EKF: N runs with seed S and rate R give, in the JSON
//   download, exactly the CLI's `pads simulate --runs N --seed S --gyro-rate-hz R` figures
//   (mean NEES, its bounds, RMS error, covariance σ, ratio per axis: same tolerance as above);
//   progress moves per run and Cancel stops the worker at once; bad inputs are refused in words
//   naming the field.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const OUT = path.join(ROOT, 'target', 'e2e');
// The debug CLI scripts/test-e2e.sh has built (same numbers as release).
const PADS = path.join(ROOT, 'target', 'debug', 'pads');
const COLOURS = ['#0072B2', '#009E73', '#E69F00'];
let server;
let url;
let browser;
let page;

/** `pads simulate` on a scenario document (standard input). */
const simulateCli = (doc, args) => JSON.parse(execFileSync(PADS, ['simulate', ...args], {
  cwd: ROOT, input: JSON.stringify(doc), encoding: 'utf8', maxBuffer: 256 << 20,
}));

before(async () => {
  mkdirSync(OUT, { recursive: true });
  server = spawn('python3', [path.join(ROOT, 'scripts', 'serve.py'), '--port', '0'], { stdio: ['ignore', 'ignore', 'pipe'] });
  url = await new Promise((resolve, reject) => {
    let buf = '';
    server.stderr.on('data', (d) => {
      buf += d.toString();
      const m = buf.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) resolve(m[0]);
    });
    server.on('exit', (c) => reject(new Error(`serve.py exited ${c}: ${buf}`)));
  });
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu'] });
  page = await browser.newPage({ viewport: { width: 1440, height: 900 }, acceptDownloads: true });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 120000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
});

after(async () => {
  await browser?.close();
  server?.kill();
});

const settled = () => page.waitForFunction(() => window.padsState.renderedRevision === window.padsState.revision
  && window.padsState.revision > 0 && window.padsInteractive.get('attitude').layout, null, { timeout: 120000 });
const seedShown = async () => Number((await page.textContent('[data-testid="sim-trace-seed"]')).replace(/\D+/g, ''));
const layoutOf = (name) => page.evaluate((n) => window.padsInteractive.get(n).layout, name);
const toPx = (p, x, y) => [
  p.x.px_at_lo + ((x - p.x.lo) / (p.x.hi - p.x.lo)) * (p.x.px_at_hi - p.x.px_at_lo),
  p.y.px_at_lo + ((y - p.y.lo) / (p.y.hi - p.y.lo)) * (p.y.px_at_hi - p.y.px_at_lo),
];

/** Hovers chart pixel (x, y) of the attitude chart; the readout shown for it. */
async function hover(x, y) {
  const sel = '[data-testid="chart-readout"][data-chart="attitude"]';
  for (let attempt = 0; ; attempt++) {
    await page.locator('#chart-attitude').scrollIntoViewIfNeeded();
    const { cx, cy } = await page.evaluate(([x, y]) => {
      const it = window.padsInteractive.get('attitude');
      const r = it.surface().getBoundingClientRect();
      return { cx: r.left + (x / it.layout.width_px) * r.width, cy: r.top + (y / it.layout.height_px) * r.height };
    }, [x, y]);
    await page.mouse.move(cx + (attempt % 2) * 0.01, cy);
    try {
      await page.waitForFunction(([sel, x, y]) => {
        const el = document.querySelector(sel);
        return el && el.dataset.readout && Math.abs(Number(el.dataset.x) - x) < 0.5 && Math.abs(Number(el.dataset.y) - y) < 0.5;
      }, [sel, x, y], { timeout: attempt < 4 ? 4000 : 30000 });
      return page.evaluate((sel) => {
        const el = document.querySelector(sel);
        return { r: JSON.parse(el.dataset.readout), text: el.textContent, x: Number(el.dataset.x), y: Number(el.dataset.y) };
      }, sel);
    } catch (e) {
      if (attempt >= 4) throw e;
    }
  }
}

/** Waits until the attitude chart the worker drew satisfies `ok(svg)`. */
async function drawnWith(ok) {
  for (let i = 0; i < 600; i++) {
    const svg = await page.evaluate(() => window.padsEngine.call('chartSvg', 'attitude'));
    if (svg && ok(svg)) return svg;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error('the attitude chart was not redrawn');
}

/** Largest |a − b| / σ over a run's history (σ: the covariance σ of the sample). */
function largestDifference(a, b) {
  assert.equal(a.t_s.length, b.t_s.length);
  let worst = 0;
  for (let k = 0; k < a.t_s.length; k++) {
    assert.ok(Math.abs(a.t_s[k] - b.t_s[k]) <= T_TOL * b.t_s[k], `time of sample ${k}: ${a.t_s[k]} vs ${b.t_s[k]}`);
    for (let i = 0; i < 3; i++) worst = Math.max(worst, Math.abs(a.error_arcsec[k][i] - b.error_arcsec[k][i]) / b.covariance_sigma_arcsec[k][i]);
  }
  return worst;
}
const TOL = 1e-9;
// Update times come from the pass geometry (trigonometry): the last bit may differ.
const T_TOL = 1e-14;

test('the attitude chart draws the simulated error trace, equal to pads simulate', async () => {
  await settled();
  // Off by default (an edit's charts come first); the toggle turns it on.
  assert.equal(await page.isChecked('#sim-trace-show'), false);
  await page.click('#sim-trace-show');
  await page.waitForFunction(() => window.padsInteractive.get('attitude').layout?.panels.some((q) => q.id === 'error'), null, { timeout: 120000 });
  const seed = await seedShown();
  assert.ok(seed >= 1, `seed shown ${seed}`);
  const l = await layoutOf('attitude');
  const p = l.panels.find((q) => q.id === 'error');
  assert.ok(p, `an error panel: ${l.panels.map((q) => q.id)}`);
  const doc = await page.evaluate(() => window.padsState.lastValid);
  const view = { width: l.width_px, height: l.height_px, simulation: { seed } };
  const svg = (await page.evaluate(([d, v]) => window.padsApi.chart('attitude', d, v), [doc, view])).svg;
  assert.ok(svg.includes(`simulated error, seed ${seed}`), 'the legend names the seed');
  for (const c of COLOURS) {
    const inside = [...svg.matchAll(new RegExp(`stroke="${c}" stroke-width="1" points="([^"]+)"`, 'g'))]
      .map((m) => m[1].trim().split(/\s+/).map((s) => s.split(',').map(Number)))
      .filter((pts) => pts.length > 20 && pts.every(([, y]) => y >= p.plot_px.top - 1 && y <= p.plot_px.top + p.plot_px.height + 1));
    assert.ok(inside.length >= 1, `a trace polyline of ${c} in the error panel`);
  }
  // The chart on the page is that drawing (the worker keeps its SVG for the downloads).
  const shownSvg = await page.evaluate(() => window.padsEngine.call('chartSvg', 'attitude'));
  assert.equal(shownSvg, svg);
  const [x, y] = toPx(p, 5.5, 0);
  const shown = await hover(x, y);
  const pick = await page.evaluate(([d, v, x, y]) => window.padsApi.pickChart('attitude', d, v, x, y), [doc, view, shown.x, shown.y]);
  assert.deepEqual(shown.r, pick, 'the readout is the engine pick');
  assert.match(shown.text, /simulated error roll -?[\d.]+″, pitch -?[\d.]+″, yaw -?[\d.]+″/);
  const s = shown.r.simulated.sample;
  assert.ok(Math.abs(s.t_s / 3600 - 5.5) < 0.5, `nearest sample at ${s.t_s} s`);
  const cli = simulateCli(doc, ['--runs', '1', '--seed', String(seed)]).first_run;
  assert.ok(Math.abs(s.t_s - cli.t_s[s.index]) <= T_TOL * cli.t_s[s.index], `t ${s.t_s} vs ${cli.t_s[s.index]}`);
  assert.equal(s.post_update, cli.post_update[s.index]);
  for (let i = 0; i < 3; i++) {
    assert.ok(Math.abs(s.error_arcsec[i] - cli.error_arcsec[s.index][i]) <= TOL * cli.covariance_sigma_arcsec[s.index][i],
      `axis ${i}: page ${s.error_arcsec[i]}, CLI ${cli.error_arcsec[s.index][i]}`);
    assert.ok(Math.abs(s.sigma_arcsec[i] - cli.covariance_sigma_arcsec[s.index][i]) <= TOL * cli.covariance_sigma_arcsec[s.index][i]);
  }
  const page1 = await page.evaluate(([d, seed]) => window.padsApi.simulate(d, 1, seed, 10), [doc, seed]);
  const worst = largestDifference(page1.first_run, cli);
  console.log(`wasm vs native, whole first run (${cli.t_s.length} samples): largest |Δ error| / σ = ${worst}`);
  assert.ok(worst <= TOL, `largest difference ${worst}`);

  // New sample: a new seed, a different trace, that seed's run.
  await page.click('#sim-trace-new');
  await page.waitForFunction((s) => Number(document.querySelector('[data-testid="sim-trace-seed"]').textContent.replace(/\D+/g, '')) !== s, seed);
  const seed2 = await seedShown();
  assert.notEqual(seed2, seed);
  // A redraw keeps the revision: wait for the drawing of the new seed itself.
  await drawnWith((svg) => svg.includes(`simulated error, seed ${seed2}`));
  const l2 = await layoutOf('attitude');
  const p2 = l2.panels.find((q) => q.id === 'error');
  const [x2, y2] = toPx(p2, 5.5, 0);
  const again = await hover(x2 + 0.25, y2);
  const run2 = await page.evaluate(([d, seed]) => window.padsApi.simulate(d, 1, seed, 10), [doc, seed2]);
  const s2 = again.r.simulated.sample;
  assert.deepEqual(s2.error_arcsec, run2.first_run.error_arcsec[s2.index]);
  assert.notDeepEqual(s2.error_arcsec, page1.first_run.error_arcsec[s2.index], 'another sample');
  const svg2 = await page.evaluate(() => window.padsEngine.call('chartSvg', 'attitude'));
  assert.ok(svg2.includes(`simulated error, seed ${seed2}`));
  await page.screenshot({ path: path.join(OUT, 'simulation-trace.png'), fullPage: false });

  // The toggle hides the traces.
  await page.click('#sim-trace-show');
  await drawnWith((svg) => !svg.includes('simulated error'));
  await page.waitForFunction(() => !window.padsInteractive.get('attitude').layout.panels.some((q) => q.id === 'error'), null, { timeout: 60000 });
  assert.equal(await page.textContent('[data-testid="sim-trace-seed"]'), 'hidden');
  await page.click('#sim-trace-show');
  await drawnWith((svg) => svg.includes(`simulated error, seed ${seed2}`));
});

/** Sets the Monte-Carlo card's inputs. */
async function mcInputs(mode, runs, seed, rate) {
  await page.selectOption('#mc-mode', mode);
  await page.fill('#mc-runs', String(runs));
  await page.fill('#mc-seed', String(seed));
  if (rate !== undefined) await page.fill('#mc-gyro-rate', String(rate));
}

test('the truth + EKF Monte-Carlo equals pads simulate, with progress, cancel and errors in words', async () => {
  await settled();
  const doc = await page.evaluate(() => window.padsState.lastValid);
  await page.locator('#mc-run').scrollIntoViewIfNeeded();
  await mcInputs('ekf', 3, 7, 2);
  assert.ok(await page.isVisible('#sim-result'));
  assert.ok(!(await page.isVisible('#mc-linear')));
  await page.click('#mc-run');
  await page.waitForFunction(() => /runs × \d+ gyro samples/.test(document.getElementById('mc-status').textContent), null, { timeout: 120000 });
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#download-sim-json')]);
  const r = JSON.parse(readFileSync(await dl.path(), 'utf8'));
  const cli = simulateCli(doc, ['--runs', '3', '--seed', '7', '--gyro-rate-hz', '2']);
  assert.equal(r.runs, 3);
  assert.equal(r.seed, 7);
  assert.deepEqual(r.nees_bounds_95, cli.nees_bounds_95);
  const near = (a, b, what) => assert.ok(Math.abs(a - b) <= TOL * Math.abs(b), `${what}: page ${a}, CLI ${b}`);
  near(r.mean_nees, cli.mean_nees, 'mean NEES');
  for (let i = 0; i < 3; i++) {
    near(r.error_rms_arcsec[i], cli.error_rms_arcsec[i], `RMS ${i}`);
    near(r.covariance_sigma_arcsec[i], cli.covariance_sigma_arcsec[i], `σ ${i}`);
    near(r.ratio[i], cli.ratio[i], `ratio ${i}`);
  }
  const rows = await page.$$eval('#sim-axes tr', (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
  assert.equal(rows.length, 3);
  assert.equal(rows[0][0], 'roll');
  assert.equal(Number(rows[0][3]).toFixed(3), cli.ratio[0].toFixed(3));
  const chart = await page.evaluate(() => window.padsInteractive.get('simulation').layout);
  assert.deepEqual(chart.panels.map((q) => q.id), ['rms', 'consistency']);
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#download-sim-csv')]);
  const csvText = readFileSync(await csv.path(), 'utf8').trim().split('\n');
  assert.equal(csvText.length, 4);
  assert.match(csvText[0], /^axis,error_rms_arcsec,covariance_sigma_arcsec,ratio/);

  // The speed on the page (reported for BENCHMARKS.md, not asserted): 5 runs at 10 Hz.
  await mcInputs('ekf', 5, 11, 10);
  await page.click('#mc-run');
  await page.waitForFunction(() => /^5 runs × \d+ gyro samples/.test(document.getElementById('mc-status').textContent), null, { timeout: 120000 });
  const speed = await page.evaluate(() => ({ text: document.getElementById('mc-status').textContent, runsPerS: Number(document.getElementById('mc-status').dataset.runsPerS) }));
  console.log(`truth + EKF on the page: ${speed.text} — ${speed.runsPerS.toFixed(2)} runs/s; uptime: ${execFileSync('uptime', { encoding: 'utf8' }).trim()}`);

  // Progress per run, and a prompt cancel.
  await mcInputs('ekf', 200, 3, 10);
  await page.click('#mc-run');
  await page.waitForFunction(() => document.getElementById('mc-progress').value > 0, null, { timeout: 120000 });
  const first = await page.evaluate(() => document.getElementById('mc-progress').value);
  await page.waitForFunction((v) => document.getElementById('mc-progress').value > v, first, { timeout: 120000 });
  const t0 = Date.now();
  await page.click('#mc-cancel');
  await page.waitForFunction(() => document.getElementById('mc-status').textContent === 'Cancelled.'
    && !document.getElementById('mc-run').disabled, null, { timeout: 2000 });
  console.log(`cancel shown after ${Date.now() - t0} ms (progress had reached ${first} and more)`);

  // Bad input, refused in words naming the field.
  for (const [runs, rate, words] of [[0, 10, /simulate\.runs/], [2, 500, /simulate\.gyro_rate_hz/], [2.5, 10, /simulate\.runs/],
    [5000, 10, /runs × gyro samples per run/]]) {
    await mcInputs('ekf', runs, 1, rate);
    await page.click('#mc-run');
    await page.waitForFunction((re) => new RegExp(re).test(document.getElementById('mc-status').textContent), words.source, { timeout: 30000 });
  }
  await mcInputs('linear', 1000, 1);
  assert.ok(await page.isVisible('#mc-linear'));
});
