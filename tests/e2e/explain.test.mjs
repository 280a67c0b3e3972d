// End-to-end test of "a page that explains itself" (issue 14 §1–§3): the controls as a view of
// the document (control-view.js), undo/redo (history.js), the verdict bar and the section
// navigation (verdict.js); the system's Chromium, driven by playwright-core, against
// scripts/serve.py.
//
// What is compared with what: every control's shown value against the document and, for the
// fields the document leaves out, against `pads validate` (the CLI's resolution of the same
// document) — the value as JavaScript prints the CLI's number (altitude: radius − earth radius
// to the metre, the page's rounding); the preset selects against the preset whose resolution
// (`pads validate` of a one-field document) equals the document's; for every report case of the
// preset list and every gyro preset. The verdict bar against `pads batch` for the same document
// (budget totals at the printed 0.01″, pass/fail per axis, sightings, largest gap at 0.1°) and
// against the budget table on the page. Undo/redo against the documents before each edit
// (deep equality). Screenshots: target/e2e/explain-*.png.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { OUT, ROOT, cli, drawn, launch, open, startServer } from './lib.mjs';

let server;
let url;
let b;
let page;

before(async () => {
  mkdirSync(OUT, { recursive: true });
  const s = await startServer();
  server = s.proc;
  url = s.url;
  b = await launch();
  page = b.watch(await b.browser.newPage({ viewport: { width: 1440, height: 900 } }));
});

after(async () => {
  if (b) await b.browser.close();
  if (server) server.kill();
});

/** Types into an input (one input event) and waits until the page has drawn the edit. */
async function type(selector, value) {
  await page.fill(selector, value);
  await drawn(page);
}

const doc = () => page.evaluate(() => structuredClone(window.padsState.scenario));
const get = (o, p) => p.split('.').reduce((x, k) => (x == null ? undefined : x[k]), o);

/** The resolved scenario of a document, as the CLI resolves it. */
const resolvedOf = (d) => cli(['validate'], d);

/** The test's own reading of a resolved scenario for each control the page derives. */
const FROM_RESOLVED = {
  'orbit-altitude': (r) => Math.round((r.orbit.radius_km - r.orbit.earth_radius_km) * 1000) / 1000,
  'orbit-inclination': (r) => r.orbit.inclination_deg,
  'boresight-deg': (r) => r.tracker.boresight_deg,
  // (±G: the default limits are symmetric; a document's own limits are checked when symmetric.)
  'gimbal-freedom': (r) => r.tracker.gimbal_max_deg,
  'mag-limit': (r) => r.tracker.mag_limit,
  'sun-exclusion': (r) => r.tracker.sun_exclusion_deg,
  'sigma-v': (r) => r.gyro.sigma_v_arcsec_per_sqrt_s,
  'sigma-u': (r) => r.gyro.sigma_u_arcsec_per_s3_2,
};

/** Each preset select's presets and the figures that identify them, from the CLI. */
let presetFigures;
function figuresOf(kind, r) {
  if (kind === 'orbit') return JSON.stringify([r.orbit.radius_km, r.orbit.mu_km3_s2, r.orbit.earth_radius_km, r.orbit.inclination_deg]);
  if (kind === 'boresight') return JSON.stringify(r.tracker.boresight_deg);
  return JSON.stringify([r.gyro.sigma_v_arcsec_per_sqrt_s, r.gyro.sigma_u_arcsec_per_s3_2, r.gyro.angle_white_noise_arcsec, r.gyro.quantization_arcsec]);
}

/** Every derived control and preset select agrees with the document and its resolution. */
async function checkControls(what) {
  const d = await doc();
  const r = resolvedOf(d);
  const shown = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('[data-path]')].map((el) => [el.id, /** @type {HTMLInputElement} */ (el).value])));
  const ids = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('[data-path]')].map((el) => [el.id, /** @type {HTMLElement} */ (el).dataset.path])));
  for (const [id, f] of Object.entries(FROM_RESOLVED)) {
    const own = get(d, ids[id]);
    const want = own === undefined ? String(f(r)) : String(own);
    assert.equal(shown[id], want, `${what}: #${id} shows ${shown[id]}, the engine uses ${want}`);
  }
  for (const [id, kind, p] of [['orbit-preset', 'orbit', 'orbit.preset'], ['boresight', 'boresight', 'tracker.boresight'], ['gyro-preset', 'gyro', 'gyro.preset']]) {
    const own = get(d, p);
    const want = own !== undefined ? own : (presetFigures[kind].get(figuresOf(kind, r)) ?? '');
    assert.equal(shown[id], want, `${what}: #${id} shows "${shown[id]}", expected "${want}"`);
  }
}

test('the controls show the values the engine uses, for every report case and gyro preset', async () => {
  await open(page, url);
  const options = (id) => page.$$eval(`#${id} option`, (os) => os.map((o) => o.value).filter((v) => v !== ''));
  presetFigures = { orbit: new Map(), boresight: new Map(), gyro: new Map() };
  for (const p of await options('orbit-preset')) presetFigures.orbit.set(figuresOf('orbit', resolvedOf({ orbit: { preset: p } })), p);
  for (const p of await options('boresight')) presetFigures.boresight.set(figuresOf('boresight', resolvedOf({ tracker: { boresight: p } })), p);
  for (const p of await options('gyro-preset')) presetFigures.gyro.set(figuresOf('gyro', resolvedOf({ gyro: { preset: p } })), p);

  // The default scenario: boresight −90° is "S", its gyro the report's case 1.
  await checkControls('default');
  assert.equal(await page.inputValue('#boresight'), 'S');
  assert.equal(await page.inputValue('#gyro-preset'), 'report_case1');

  // Boresight N: the greyed angle box shows N's angle.
  await page.selectOption('#boresight', 'N');
  await drawn(page);
  assert.equal(await page.inputValue('#boresight-deg'), '90');
  assert.equal(await page.isDisabled('#boresight-deg'), true);
  await checkControls('boresight N');

  // Every gyro preset: the σ boxes show its values (not the default's, not empty).
  for (const g of await options('gyro-preset')) {
    await page.selectOption('#gyro-preset', g);
    await drawn(page);
    await checkControls(`gyro ${g}`);
  }
  // "custom" keeps the preset's values, now the document's own; edited away → custom; back → the preset.
  await page.selectOption('#gyro-preset', 'stim300');
  await drawn(page);
  const stim = resolvedOf(await doc()).gyro;
  await page.selectOption('#gyro-preset', '');
  await drawn(page);
  const custom = await doc();
  assert.equal(custom.gyro.preset, undefined);
  assert.equal(custom.gyro.sigma_v_arcsec_per_sqrt_s, stim.sigma_v_arcsec_per_sqrt_s, 'custom starts from the preset\'s σ_v');
  await type('#sigma-v', '0.5');
  assert.equal(await page.inputValue('#gyro-preset'), '', 'edited away from the preset: custom');
  await type('#sigma-v', String(stim.sigma_v_arcsec_per_sqrt_s));
  assert.equal(await page.inputValue('#gyro-preset'), 'stim300', 'the preset\'s values again: the preset');

  // Every case of the 1974 report's preset list.
  const cases = await options('preset');
  assert.ok(cases.length >= 10, `${cases.length} report cases`);
  for (const c of cases) {
    await page.selectOption('#preset', c);
    await drawn(page);
    await checkControls(`report case ${c}`);
    assert.equal(await page.inputValue('#preset'), c);
  }
  // A link and a reload show the same.
  const link = await page.evaluate(() => location.href);
  await open(page, link);
  await checkControls('the link of the last case');
  assert.equal(await page.inputValue('#preset'), cases[cases.length - 1], 'the link of a case shows the case');
  await type('#mag-limit', '4.5');
  assert.equal(await page.inputValue('#preset'), '', 'edited away from the case');
  // An imported file shows its values (boresight N's angle, STIM300's σ in the boxes).
  const file = path.join(OUT, 'explain-import.json');
  writeFileSync(file, JSON.stringify({ tracker: { boresight: 'N' }, gyro: { preset: 'stim300' } }));
  await page.setInputFiles('#import-scenario', file);
  await page.waitForFunction(() => window.padsState.scenario.gyro?.preset === 'stim300');
  await drawn(page);
  await checkControls('an imported file');
  assert.equal(await page.inputValue('#boresight-deg'), '90');
  await page.screenshot({ path: path.join(OUT, 'explain-controls-1440.png') });
  assert.deepEqual(b.consoleErrors, []);
});

test('undo and redo step through the edits; a burst of typing is one step', async () => {
  await open(page, url);
  await page.click('#reset');
  await drawn(page);
  const d0 = await doc();
  const steps0 = await page.evaluate(() => window.padsHistory.past.length);
  // Typing "4.25" key by key into one box: one step.
  await page.click('#mag-limit');
  await page.fill('#mag-limit', '');
  await page.keyboard.type('4.25', { delay: 30 });
  await drawn(page);
  const d1 = await doc();
  assert.equal(d1.tracker.mag_limit, 4.25);
  await type('#gimbal-freedom', '60');
  const d2 = await doc();
  assert.equal(await page.isDisabled('#redo'), true);
  await page.click('#undo');
  await drawn(page);
  assert.deepEqual(await doc(), d1, 'one undo: before the gimbal edit');
  assert.equal(await page.inputValue('#gimbal-freedom'), '45');
  await page.locator('body').press('Control+z');
  await drawn(page);
  assert.deepEqual(await doc(), d0, 'two undos: before the typing (one step)');
  assert.equal(await page.evaluate(() => window.padsHistory.past.length), steps0, 'two steps undone: the history before them');
  await page.locator('body').press('Control+Shift+Z');
  await drawn(page);
  assert.deepEqual(await doc(), d1);
  await page.click('#redo');
  await drawn(page);
  assert.deepEqual(await doc(), d2);
  // The results follow: the budget is the redone document's.
  const native = cli(['batch'], d2);
  assert.equal(await page.textContent('#verdict-sightings'), String(native.availability.sightings_per_orbit));
  // The history is bounded: 105 edits alternating between two boxes (no burst) keep 100 steps.
  await page.evaluate(() => {
    for (let i = 0; i < 105; i++) {
      const el = /** @type {HTMLInputElement} */ (document.getElementById(i % 2 ? 'mag-limit' : 'sun-exclusion'));
      el.value = String(i % 2 ? 3 + i / 100 : 30 + i / 10);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }
  });
  await drawn(page);
  assert.equal(await page.evaluate(() => window.padsHistory.past.length), 100);
  // A new edit after an undo drops the redo steps.
  await page.click('#undo');
  await drawn(page);
  await type('#sun-exclusion', '50');
  assert.equal(await page.isDisabled('#redo'), true);
  assert.deepEqual(b.consoleErrors, []);
});

test('the verdict bar equals the budget and follows every change; navigation and skip link', async () => {
  await open(page, url);
  await page.click('#reset');
  await drawn(page);
  for (const mag of ['3.5', '5.5']) {
    await type('#mag-limit', mag);
    const d = await doc();
    const native = cli(['batch'], d);
    const axes = await page.$$eval('[data-testid="verdict-axes"] li', (ls) => ls.map((l) => ({ axis: l.dataset.axis, cls: l.className, text: l.textContent })));
    assert.deepEqual(axes.map((a) => a.axis), ['roll', 'pitch', 'yaw']);
    axes.forEach((a, i) => {
      const ok = native.budget.meets_goal[i];
      assert.equal(a.cls, ok ? 'pass' : 'fail', `${mag}: ${a.axis} colour class`);
      assert.equal(a.text, `${a.axis} ${ok ? '✓ pass' : '✗ fail'} ${native.budget.total_arcsec[i].toFixed(2)}″`);
    });
    assert.equal(await page.textContent('#verdict-overall'), native.budget.meets_goal.every(Boolean) ? 'PASS' : 'FAIL');
    assert.equal(await page.textContent('#verdict-sightings'), String(native.availability.sightings_per_orbit));
    assert.equal(await page.textContent('#verdict-gap'), `${native.availability.max_gap_deg.toFixed(1)}° (${(native.availability.max_gap_s / 60).toFixed(1)} min)`);
    assert.equal(await page.textContent('#verdict-sigma'), `${native.covariance.mean_sigma_arcsec.map((x) => x.toFixed(2)).join(' / ')} ″`);
    // The budget table's total row says the same.
    const total = await page.$$eval('#budget-rows tr.total td', (tds) => tds.slice(1, 4).map((t) => t.textContent));
    assert.deepEqual(total, native.budget.total_arcsec.map((x) => x.toFixed(2)));
  }
  // Sticky on a wide screen: still in view far down the page.
  await page.evaluate(() => window.scrollTo(0, 3000));
  await page.waitForTimeout(200);
  const top = await page.evaluate(() => document.querySelector('[data-testid="verdict"]').getBoundingClientRect().top);
  assert.ok(top >= 0 && top < 60, `the verdict stays at the top (${top} px)`);
  await page.screenshot({ path: path.join(OUT, 'explain-verdict-1440-scrolled.png') });
  // Every section link leads to a section.
  const targets = await page.$$eval('[data-testid="toc"] a', (as) => as.map((a) => a.getAttribute('href')));
  assert.ok(targets.length >= 10);
  for (const t of targets) assert.ok(await page.$(t), `${t} exists`);
  // The skip link is the first stop of the keyboard and lands on the results.
  await open(page, url);
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.textContent), 'Skip to the results');
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'results');
  // A phone: the verdict is the top of the results.
  await page.setViewportSize({ width: 390, height: 844 });
  await open(page, url);
  const v = await page.evaluate(() => document.querySelector('[data-testid="verdict"]').getBoundingClientRect());
  const first = await page.evaluate(() => document.querySelector('main .card').getBoundingClientRect().top);
  assert.ok(v.bottom <= first && v.right <= 390, `verdict above the first card, within the width (${JSON.stringify(v)})`);
  await page.screenshot({ path: path.join(OUT, 'explain-verdict-390.png') });
  await page.setViewportSize({ width: 1440, height: 900 });
  assert.deepEqual(b.consoleErrors, []);
});

test('help in place opens by keyboard and by tap; errors say the control and the range in words', async () => {
  await open(page, url);
  // Every scenario control has its help button, carrying the document path it explains.
  const missing = await page.$$eval('#controls [data-path]', (els) => els
    .filter((el) => !el.closest('.field')?.querySelector(`.help-button[data-help-for="${el.dataset.path}"]`))
    .map((el) => el.id));
  assert.deepEqual(missing, [], 'controls without help');
  const n = await page.locator('#controls .help-button').count();
  assert.ok(n >= 30, `${n} help buttons`);
  // Keyboard: focus, Enter opens (what it is, the range, the report, typical, raising it), Escape closes.
  const button = page.locator('.help-button[data-help-for="tracker.sun_exclusion_deg"]');
  await button.focus();
  await page.keyboard.press('Enter');
  const panel = page.locator('#sun-exclusion-help');
  assert.equal(await panel.isVisible(), true);
  const text = await panel.textContent();
  for (const part of ['Allowed:', 'In the report:', 'Typical:', 'Raising it:', 'tracker.sun_exclusion_deg']) assert.ok(text.includes(part), `${part} in "${text}"`);
  assert.equal(await button.getAttribute('aria-expanded'), 'true');
  await page.keyboard.press('Escape');
  assert.equal(await panel.isVisible(), false);
  assert.equal(await page.evaluate(() => document.activeElement?.getAttribute('data-help-for')), 'tracker.sun_exclusion_deg', 'focus stays on the button');
  // An error in words: the control's label, the range, what was typed; then the path.
  const rules = cli(['rules']);
  const rule = rules[0].rules.find((r) => r.field === 'tracker.sun_exclusion_deg');
  await type('#sun-exclusion', '200');
  const err = (await page.textContent('#sun-exclusion-error')).trim();
  assert.deepEqual([rule.min, rule.min_bound, rule.max, rule.max_bound, rule.unit], [0, 'inclusive', 180, 'exclusive', 'deg']);
  assert.equal(err, 'Sun exclusion must be at least 0 and less than 180 deg; you entered 200.0. (tracker.sun_exclusion_deg: out of range)');
  await type('#sun-exclusion', '45');
  // Touch: a phone taps the button open.
  const phone = await b.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const p = b.watch(await phone.newPage());
  await open(p, url);
  await p.tap('#controls-toggle');
  await p.waitForTimeout(300);
  await p.tap('.help-button[data-help-for="tracker.mag_limit"]');
  assert.equal(await p.isVisible('#mag-limit-help'), true);
  await p.screenshot({ path: path.join(OUT, 'explain-help-390.png') });
  await phone.close();
  assert.deepEqual(b.consoleErrors, []);
});

/** axe-core's violations of `impact` serious or critical in the page (or under `selector`). */
async function axeViolations(p, selector) {
  await p.evaluate(readFileSync(path.join(ROOT, 'tests', 'e2e', 'node_modules', 'axe-core', 'axe.min.js'), 'utf8'));
  const all = await p.evaluate(async (sel) => (await window.axe.run(sel ? { include: [sel] } : document, { resultTypes: ['violations'] }))
    .violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.slice(0, 5).map((n) => n.target.join(' ')) })), selector ?? null);
  return all.filter((v) => v.impact === 'serious' || v.impact === 'critical');
}

test('accessibility: axe-core finds no serious or critical violation; exports named and disabled until their result', async () => {
  for (const [w, h] of [[1440, 900], [390, 844]]) {
    await page.setViewportSize({ width: w, height: h });
    await open(page, url);
    // Before any run: the on-demand charts' and tables' exports are disabled, every one named.
    const exports = await page.$$eval('[data-download], [data-enc-download], [id^="download-"]', (bs) => bs.map((x) => ({
      id: x.id || `${x.dataset.download || x.dataset.encDownload}.${x.dataset.format}`, name: x.getAttribute('aria-label') || '', disabled: x.disabled })));
    for (const e of exports) assert.match(e.name, /^Download the /, `${e.id} has a name: "${e.name}"`);
    for (const id of ['sweep.svg', 'compare.png', 'montecarlo.svg', 'download-compare-csv', 'download-mc-json']) {
      assert.equal(exports.find((e) => e.id === id)?.disabled, true, `${id} disabled before its result`);
    }
    assert.equal(exports.find((e) => e.id === 'attitude.svg')?.disabled, false, 'a drawn chart exports');
    assert.equal(exports.find((e) => e.id === 'attitude.svg')?.name, 'Download the chart “Attitude sigma over time” as SVG'.replace('Attitude sigma over time', await page.getAttribute('#chart-attitude', 'aria-label')));
    assert.deepEqual(await axeViolations(page), [], `${w}×${h}: the page`);
    await page.locator('#encoder').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => window.padsEncoderState.runs > 0, null, { timeout: 60_000 });
    assert.deepEqual(await axeViolations(page, '#encoder'), [], `${w}×${h}: the encoder section`);
    // The file inputs are reachable by keyboard and their label shows the focus.
    if (w < 900) {
      await page.click('#controls-toggle'); // the controls are a drawer on a phone
      await page.waitForTimeout(300);
    }
    await page.focus('#import-scenario');
    const ring = await page.$eval('label[for="import-scenario"]', (l) => getComputedStyle(l).outlineStyle);
    assert.equal(ring, 'solid', 'the focused file input\'s label has a focus ring');
  }
  await page.setViewportSize({ width: 1440, height: 900 });
  assert.deepEqual(b.consoleErrors, []);
});

test('each result card says what it means, with the numbers of the CLI', async () => {
  await open(page, url);
  await page.click('#reset');
  await drawn(page);
  const d = await doc();
  // The budget: the worst axis (least margin), its largest row, and the total with that row halved.
  const bud = cli(['budget'], d);
  const w = bud.margin_arcsec.indexOf(Math.min(...bud.margin_arcsec));
  const axis = ['roll', 'pitch', 'yaw'][w];
  const top = bud.rows.reduce((m, r) => (r.sigma_arcsec[w] > m.sigma_arcsec[w] ? r : m));
  const t = bud.total_arcsec[w];
  const s = top.sigma_arcsec[w];
  const halved = Math.sqrt(t * t - s * s + s * s / 4);
  const text = await page.textContent('[data-testid="interpret-budget"]');
  assert.ok(text.includes(`The largest term on ${axis} is ${top.name} (${s.toFixed(2)}″ of ${t.toFixed(2)}″ RSS): halving it would give ${halved.toFixed(2)}″.`), text);
  assert.ok(text.startsWith(bud.meets_goal.every(Boolean) ? 'Meets' : 'Fails'), text);
  // The availability: the longest gap, and the rejection that loses the most stars.
  const av = cli(['availability'], d);
  const a = await page.textContent('[data-testid="interpret-availability"]');
  assert.ok(a.includes(`The longest gap is ${av.gaps.max_deg.toFixed(1)}° of orbit (${(av.gaps.max_s / 60).toFixed(1)} min)`), a);
  assert.ok(a.includes(`the magnitude limit (${av.rejections.magnitude})`), a);
  // The comparison: the two-axis gimbal takes more measurements but is worse in pitch (and yaw).
  const cmp = cli(['compare'], d);
  const single = cmp.kinds.find((k) => k.kind === 'single_gimbal');
  const two = cmp.kinds.find((k) => k.kind === 'two_axis');
  const worse = ['roll', 'pitch', 'yaw'].filter((_, i) => two.mean_sigma_arcsec[i] > single.mean_sigma_arcsec[i]);
  assert.ok(worse.includes('pitch') && two.sightings_per_orbit > single.sightings_per_orbit, 'the default shows the effect');
  await page.click('#compare-run');
  await page.waitForFunction(() => /^Compared in/.test(document.getElementById('compare-status').textContent), null, { timeout: 60_000 });
  const c = await page.textContent('[data-testid="interpret-compare"]');
  assert.ok(c.startsWith(`The two-axis gimbal makes ${(two.sightings_per_orbit / single.sightings_per_orbit).toFixed(1)}× the single gimbal's measurements but its ${worse.join(' and ')} σ is worse`), c);
  await page.locator('#card-budget').screenshot({ path: path.join(OUT, 'explain-budget-card.png') });
  assert.deepEqual(b.consoleErrors, []);
});
