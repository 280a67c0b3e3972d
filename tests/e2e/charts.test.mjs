// End-to-end test of the interactive charts and the tracker kinds on the page (Debian's
// Chromium driven by playwright-core, against scripts/serve.py).
//
// What is compared with what: the readout shown beside a chart after hovering at a known chart
// pixel, against the engine's own `pickChart` of the same chart, document and view called
// through the page's engine (the readout must be that pick, field for field), and against the
// engine's results: the nearest update of the attitude readout is the covariance run's update
// at that index; the star read on the gap chart at a sighting's marker is that sighting's star
// (name, HIP, orbit angle). Zoom: the wheel narrows the attitude chart's x range (the layout the
// worker sent back), reset gives back the whole run. Keyboard: ArrowRight moves the readout
// point to a later time. The celestial view, every tracker kind's view and editor (an
// out-of-range head field shows the engine's error naming the field and the range), and no
// chart error or cut-off table at 320 × 640 and 390 × 844. Screenshots: target/e2e/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const OUT = path.join(ROOT, 'target', 'e2e');
let server;
let url;
let browser;
let page;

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
  page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 120000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
});

after(async () => {
  await browser?.close();
  server?.kill();
});

/** Waits until every view of the latest revision is drawn. */
const settled = () => page.waitForFunction(() => window.padsState.renderedRevision === window.padsState.revision
  && window.padsState.revision > 0, null, { timeout: 60000 });

/** The client position of chart pixel (x, y) of chart box `name`. */
async function clientOf(name, x, y) {
  return page.evaluate(([name, x, y]) => {
    const it = window.padsInteractive.get(name);
    const r = it.surface().getBoundingClientRect();
    return { cx: r.left + (x / it.layout.width_px) * r.width, cy: r.top + (y / it.layout.height_px) * r.height };
  }, [name, x, y]);
}

/** Hovers chart pixel (x, y) of `name`; returns the readout shown (parsed) and its text. The
 *  page may still be settling (a readout above growing by a line): the move is retried. */
async function hover(name, x, y) {
  for (let attempt = 0; ; attempt++) {
    await page.locator(`#chart-${name}`).scrollIntoViewIfNeeded();
    const { cx, cy } = await clientOf(name, x, y);
    await page.mouse.move(cx + (attempt % 2) * 0.01, cy);
    try {
      return await readoutAt(name, x, y, attempt < 4 ? 4000 : 20000);
    } catch (e) {
      if (attempt >= 4) throw e;
    }
  }
}

/** The readout of `name` once it is for chart pixel (x, y) (to 0.5 px). */
async function readoutAt(name, x, y, timeout = 20000) {
  const sel = `[data-testid="chart-readout"][data-chart="${name}"]`;
  await page.waitForFunction(([sel, x, y]) => {
    const el = document.querySelector(sel);
    return el && el.dataset.readout && Math.abs(Number(el.dataset.x) - x) < 0.5 && Math.abs(Number(el.dataset.y) - y) < 0.5;
  }, [sel, x, y], { timeout }).catch(async (e) => {
    const el = await page.evaluate((sel) => { const e = document.querySelector(sel); return e && { text: e.textContent, ...e.dataset }; }, sel);
    throw new Error(`${e.message}; the readout of ${name} at ${x}, ${y}: ${JSON.stringify(el)}`);
  });
  return page.evaluate((sel) => {
    const el = document.querySelector(sel);
    return { r: JSON.parse(el.dataset.readout), text: el.textContent, x: Number(el.dataset.x), y: Number(el.dataset.y) };
  }, sel);
}

/** The engine's own pick of chart `chart` (box `box`) at (x, y) in the view on screen. */
const enginePick = (box, x, y) => page.evaluate(([box, x, y]) => {
  const it = window.padsInteractive.get(box);
  const view = { width: it.layout.width_px, height: it.layout.height_px, ...it.spec() };
  return window.padsApi.pickChart(it.name, it.doc, view, x, y);
}, [box, x, y]);

const layoutOf = (name) => page.evaluate((n) => window.padsInteractive.get(n).layout, name);
const xRange = (name) => page.getAttribute(`#chart-${name}`, 'data-x-range');
/** Pixel of data (x, y) in a panel (linear axes). */
const toPx = (p, x, y) => [
  p.x.px_at_lo + ((x - p.x.lo) / (p.x.hi - p.x.lo)) * (p.x.px_at_hi - p.x.px_at_lo),
  p.y.scale === 'log10'
    ? p.y.px_at_lo + ((Math.log10(y) - Math.log10(p.y.lo)) / (Math.log10(p.y.hi) - Math.log10(p.y.lo))) * (p.y.px_at_hi - p.y.px_at_lo)
    : p.y.px_at_lo + ((y - p.y.lo) / (p.y.hi - p.y.lo)) * (p.y.px_at_hi - p.y.px_at_lo),
];

test('the attitude readout is the engine pick and the covariance run', async () => {
  await settled();
  const l = await layoutOf('attitude');
  const p = l.panels.find((q) => q.id === 'attitude');
  const [x, y] = toPx(p, 5.5, Math.sqrt(p.y.lo * p.y.hi));
  const shown = await hover('attitude', x, y);
  assert.deepEqual(shown.r, await enginePick('attitude', shown.x, shown.y));
  assert.ok(Math.abs(shown.r.t_h - 5.5) < 0.05, `t ${shown.r.t_h}`);
  const c = await page.evaluate(() => window.padsEngine.call('covariance', window.padsState.lastValid));
  const u = c.history[shown.r.nearest_update.index];
  assert.ok(Math.abs(u.t_s / 3600 - shown.r.nearest_update.t_h) < 1e-9);
  assert.match(shown.text, /σ roll [\d.]+″, pitch [\d.]+″, yaw [\d.]+″/);
  // The worker's time of one pick of each chart (reported, not asserted).
  const times = await page.evaluate(async () => {
    const out = {};
    for (const [name, it] of window.padsInteractive) {
      if (!it.layout || it.view.source) continue;
      const p = it.layout.panels[0];
      const ms = [];
      for (let i = 0; i < 7; i++) {
        ms.push((await window.padsEngine.timed('pickView', name, p.plot_px.left + (i + 1) * p.plot_px.width / 8, p.plot_px.top + p.plot_px.height / 2)).ms);
      }
      out[name] = ms.sort((a, b) => a - b)[3].toFixed(2);
    }
    return out;
  });
  console.log(`pick in the worker, median ms: ${JSON.stringify(times)}`);
  // The keyboard moves the point to a later time.
  await page.focus('#chart-attitude');
  await page.keyboard.press('ArrowRight');
  const moved = await readoutAt('attitude', x + Math.max(1, p.plot_px.width / 100), y);
  assert.ok(moved.r.t_h > shown.r.t_h, `${moved.r.t_h} > ${shown.r.t_h}`);
});

test('zoom narrows the time axis and reset restores it', async () => {
  const whole = await xRange('attitude');
  const l = await layoutOf('attitude');
  const p = l.panels[0];
  const { cx, cy } = await clientOf('attitude', p.plot_px.left + p.plot_px.width / 2, p.plot_px.top + p.plot_px.height / 2);
  await page.mouse.move(cx, cy);
  await page.mouse.wheel(0, -300);
  await page.waitForFunction((w) => document.getElementById('chart-attitude').dataset.xRange !== w, whole, { timeout: 20000 });
  const [lo, hi] = (await xRange('attitude')).split(',').map(Number);
  const [wlo, whi] = whole.split(',').map(Number);
  assert.ok(hi - lo < whi - wlo && lo >= wlo && hi <= whi, `${lo}–${hi} inside ${whole}`);
  // The zoomed readout is still the engine's pick in the zoomed view.
  const z = await hover('attitude', p.plot_px.left + 10, p.plot_px.top + 20);
  assert.deepEqual(z.r, await enginePick('attitude', z.x, z.y));
  await page.click('[data-testid="zoom-reset"][data-chart="attitude"]');
  await page.waitForFunction((w) => document.getElementById('chart-attitude').dataset.xRange === w, whole, { timeout: 20000 });
});

test('the gap chart reads the sighted star at its marker', async () => {
  const a = await page.evaluate(() => window.padsEngine.call('availability', window.padsState.lastValid));
  const s = a.sightings[Math.floor(a.sightings.length / 3)];
  const l = await layoutOf('gaps');
  const p = l.panels.find((q) => q.id === 'sightings');
  const [x, y] = toPx(p, s.orbit_angle_deg, s.gimbal_relative_deg);
  const shown = await hover('gaps', x, y);
  assert.deepEqual(shown.r, await enginePick('gaps', shown.x, shown.y));
  assert.equal(shown.r.nearest.sighting.orbit_angle_deg, s.orbit_angle_deg);
  assert.equal(shown.r.nearest.id, s.star.id);
  assert.ok(shown.text.includes(`HIP ${s.star.id}`) && shown.text.includes(s.star.name), shown.text);
});

test('the gyro readout gives τ and σ; the sky reads a star; the celestial view switches', async () => {
  const g = (await layoutOf('gyro')).panels[0];
  const gx = g.plot_px.left + g.plot_px.width / 2;
  const gy = g.plot_px.top + g.plot_px.height / 2;
  const gr = await hover('gyro', gx, gy);
  assert.deepEqual(gr.r, await enginePick('gyro', gr.x, gr.y));
  assert.match(gr.text, /s: /);
  const sky = (await layoutOf('sky')).panels[0];
  const sr = await hover('sky', sky.plot_px.left + sky.plot_px.width / 2, sky.plot_px.top + sky.plot_px.height / 2);
  assert.ok('orbit_lon_deg' in sr.r);
  const before = await page.evaluate(() => window.padsCharts.svg('sky'));
  await page.selectOption('#sky-frame', 'celestial');
  await page.waitForFunction((b) => window.padsCharts.svg('sky').then((s) => s !== b), before, { timeout: 20000 });
  await page.waitForFunction(() => window.padsInteractive.get('sky').layout.panels[0].x.hi < 10, null, { timeout: 20000 });
  const svg = await page.evaluate(() => window.padsCharts.svg('sky'));
  assert.ok(svg.startsWith('<svg') && svg.includes('RA'), 'the exported SVG is the RA/Dec map');
  const c = (await layoutOf('sky')).panels[0];
  const cr = await hover('sky', c.plot_px.left + c.plot_px.width / 2, c.plot_px.top + c.plot_px.height / 2);
  assert.ok('ra_deg' in cr.r, JSON.stringify(cr.r));
  assert.deepEqual(cr.r, await enginePick('sky', cr.x, cr.y));
  await page.locator('#chart-sky').screenshot({ path: path.join(OUT, 'charts-celestial-1440.png') });
  await page.selectOption('#sky-frame', 'sky');
});

test('every tracker kind: settings, editor, views', async () => {
  await page.selectOption('#tracker-kind', 'fixed_head');
  await settled();
  assert.equal(await page.isVisible('#card-kind-view'), true);
  assert.equal(await page.isVisible('#chart-heads'), true);
  assert.equal(await page.locator('#chart-heads [data-testid="chart-error"]:visible').count(), 0);
  assert.equal(await page.locator('[data-testid="head"]').count(), 1);
  await page.click('[data-testid="head-add"]');
  await settled();
  assert.equal(await page.locator('[data-testid="head"]').count(), 2);
  assert.deepEqual(await page.evaluate(() => window.padsState.scenario.tracker.heads.length), 2);
  await page.fill('#head-1-fov-deg', '90');
  await page.waitForFunction(() => document.getElementById('head-1-fov-deg-error').textContent !== '');
  const err = await page.textContent('#head-1-fov-deg-error');
  // In words, the control first, then the document path (issue 14 §4).
  assert.equal(err, 'Field of view must be greater than 0 and at most 60 deg; you entered 90.0. (tracker.heads[1].fov_deg: out of range)');
  await page.fill('#head-1-fov-deg', '15');
  await page.fill('#head-1-boresight-body', '0, 0.707, -0.707');
  await settled();
  const hl = await layoutOf('heads');
  assert.equal(hl.panels.length, 2);
  const hp = hl.panels[0];
  const hr = await hover('heads', hp.plot_px.left + hp.plot_px.width / 2, hp.plot_px.top + hp.plot_px.height / 4);
  assert.deepEqual(hr.r, await enginePick('heads', hr.x, hr.y));
  assert.equal(hr.r.head, 0);
  assert.equal(hr.r.stars_in_field.length, 2);
  assert.match(hr.text, /^head 1 at orbit angle/);
  await page.locator('#card-kind-view').screenshot({ path: path.join(OUT, 'charts-heads-1440.png') });
  await page.click('[data-testid="head-remove"] >> nth=1');
  await settled();
  assert.equal(await page.locator('[data-testid="head"]').count(), 1);

  await page.selectOption('#tracker-kind', 'two_axis');
  await settled();
  assert.equal(await page.isVisible('#chart-two-axis'), true);
  assert.equal(await page.isVisible('#inner-max'), true);
  assert.equal(await page.isVisible('#head-add'), false);
  const tl = await layoutOf('two-axis');
  const tp = tl.panels[1];
  const tr = await hover('two-axis', tp.plot_px.left + tp.plot_px.width / 3, tp.plot_px.top + tp.plot_px.height / 2);
  assert.deepEqual(tr.r, await enginePick('two-axis', tr.x, tr.y));
  assert.match(tr.text, /^update at t = \d+ s .*HIP \d+.*candidates/);
  await page.locator('#card-kind-view').screenshot({ path: path.join(OUT, 'charts-two-axis-1440.png') });
  const cov = await page.evaluate(() => window.padsEngine.call('covariance', window.padsState.lastValid));
  assert.ok(cov.history.length > 0);

  await page.selectOption('#tracker-kind', '');
  await settled();
  assert.equal(await page.isVisible('#card-kind-view'), false);
  assert.equal(await page.isVisible('#measurements-per-pass'), true);
  await page.screenshot({ path: path.join(OUT, 'charts-1440x900.png') });
});

for (const [w, h] of [[320, 640], [390, 844]]) {
  test(`no chart error, no cut-off table at ${w}×${h}`, async () => {
    await page.setViewportSize({ width: w, height: h });
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(400);
    await settled();
    const errors = await page.locator('[data-testid="chart-error"]:visible').allTextContents();
    assert.deepEqual(errors, []);
    // Every table fits its card or scrolls inside it (no column beyond the card's edge).
    const cut = await page.evaluate(() => [...document.querySelectorAll('main table')].filter((t) => {
      if (!t.offsetParent) return false;
      let el = t.parentElement;
      while (el && el !== document.body) {
        const o = getComputedStyle(el).overflowX;
        if ((o === 'auto' || o === 'scroll') && el.clientWidth < t.scrollWidth) return false;
        el = el.parentElement;
      }
      return t.getBoundingClientRect().right > document.documentElement.clientWidth + 1;
    }).map((t) => t.id || t.className || 'table'));
    assert.deepEqual(cut, []);
    // The readouts fit the screen.
    const wide = await page.evaluate(() => [...document.querySelectorAll('[data-testid="chart-readout"]')]
      .filter((e) => e.offsetParent && e.getBoundingClientRect().right > document.documentElement.clientWidth + 1).length);
    assert.equal(wide, 0);
    if (w === 390) {
      await page.locator('#chart-attitude').scrollIntoViewIfNeeded();
      const l = await layoutOf('attitude');
      const p = l.panels[0];
      const { cx, cy } = await clientOf('attitude', p.plot_px.left + p.plot_px.width / 2, p.plot_px.top + p.plot_px.height / 2);
      await page.mouse.move(cx, cy);
      await page.waitForTimeout(300);
      await page.screenshot({ path: path.join(OUT, 'charts-390x844.png') });
    }
  });
}
