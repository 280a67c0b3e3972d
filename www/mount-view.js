// @ts-check
// The "Where to mount" view (issue 18 §4): the mounting map of the scenario's first head over
// every body direction (Hammer–Aitoff, body frame, the reference directions labelled; as
// `pads mount-map`), computed in a pool of Web Workers (one `Pads` each, engine-worker.js's
// protocol through WorkerRunner) in pieces of the direction lattice, with a progress bar, the
// map redrawn from the directions so far as pieces arrive (in the shared engine worker, on the
// canvas like every chart), and Cancel (terminates the pool). The scenario's fixed heads are
// drawn on it; hover reads a direction's figures (mountMapPick); a click sets the chosen head's
// boresight there through the document (validated, in the link, every view recomputed); the
// joint availability of the fixed heads (≥ 1 and ≥ 2 heads available) is shown in words and
// follows every edit. The map is recomputed by itself when an edit changes its figures (the
// plan's key). Options (resolution, dates, span) are validated by the engine and refused in
// words under their field. Downloads: the map as SVG/PNG, its directions as CSV/JSON.

import { ChartView } from './charts.js';
import { csvCell, download } from './charts-io.js';
import { parseNumberText, writeControls } from './controls.js';
import { Cancelled, engine, errorText, isOvertaken, WorkerRunner } from './engine.js';
import { state } from './state.js';
import { $ } from './tables.js';
import { registerView, submit } from './views.js';
import { latestPicks, throttledRedraw } from './progressive.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').MountPlan} MountPlan */
/** @typedef {import('./pkg/pads_web.js').MountDirection} MountDirection */
/** @typedef {import('./pkg/pads_web.js').MountReadout} MountReadout */
/** @typedef {import('./pkg/pads_web.js').MountJoint} MountJoint */

/** The pool: one runner per core (at most 4: the map is 2–3 s of work in all). */
const POOL_SIZE = Math.max(1, Math.min(4, navigator.hardwareConcurrency || 2));
const pool = Array.from({ length: POOL_SIZE }, (_, i) => new WorkerRunner(`mount-${i + 1}`));
/** Pieces per worker (a worker that finishes early takes the next one). */
const PIECES_PER_WORKER = 4;
/** The option inputs: id suffix, option name. */
const OPTION_FIELDS = /** @type {[string, 'resolution_deg' | 'dates' | 'span_days'][]} */ ([
  ['resolution', 'resolution_deg'], ['dates', 'dates'], ['span', 'span_days'],
]);

/** @type {ChartView} */
let chart;
/**
 * The map on screen: its options (JSON text), plan, the directions so far (by lattice index),
 * their JSON text as last drawn, the chart's layout and SVG width as last drawn, timing.
 * @type {{optionsText: string, plan: MountPlan, directions: (MountDirection | undefined)[], count: number,
 *   dirsText: string, layout: import('./charts.js').Layout | null, svgWidth: number, drawnDoc: Scenario | null, run: number,
 *   startedAt: number, ms: number, done: boolean, finished: boolean, cancelled: boolean} | null}
 */
let map = null;
/** Bumped by every run and cancel: a piece of an older run is dropped. */
let runId = 0;
/** The options of the last valid run (the joint availability uses its dates). */
let lastOptionsText = '{}';
/** The newest valid document this view has run on (`state.lastValid` becomes it only once
 *  every view of its pass is drawn, after this view's own recompute or redraw starts). */
let currentDoc = /** @type {Scenario | null} */ (null);
const docNow = () => currentDoc || state.lastValid;

const info = {
  poolSize: POOL_SIZE,
  /** @returns {{run: number, running: boolean, done: number, total: number, ms: number, cancelled: boolean, key: string, optionsText: string, directions: MountDirection[]} | null} */
  get map() {
    if (!map) return null;
    return {
      run: map.run, running: !map.finished, done: map.count, total: map.plan.directions, ms: map.ms, cancelled: map.cancelled,
      key: map.plan.key, optionsText: map.optionsText, directions: gathered(),
    };
  },
  /** @type {MountJoint | null} */
  joint: null,
  draws: 0,
};
window.padsMount = info;

const gathered = () => (map ? /** @type {MountDirection[]} */ (map.directions.filter((d) => d)) : []);

// ---------- options ----------

/** The options as typed: numbers (or the text, refused here in words), absent when empty.
 * @returns {{options: Record<string, number>, errors: [string, string][]}} */
function readOptions() {
  /** @type {Record<string, number>} */
  const options = {};
  /** @type {[string, string][]} */
  const errors = [];
  for (const [id, name] of OPTION_FIELDS) {
    const v = parseNumberText(/** @type {HTMLInputElement} */ ($(`mount-${id}`)).value);
    if (v === undefined) continue;
    if (typeof v === 'number') options[name] = v;
    else errors.push([name, `${name}: "${v}" is not a number`]);
  }
  return { options, errors };
}

/** Shows field errors under their inputs (empty: clears them). @param {[string, string][]} errors */
function showOptionErrors(errors) {
  for (const [id, name] of OPTION_FIELDS) {
    const msgs = errors.filter(([f]) => f === name).map(([, m]) => m);
    const other = name === 'resolution_deg' ? errors.filter(([f]) => !OPTION_FIELDS.some(([, n]) => n === f)).map(([, m]) => m) : [];
    const all = [...msgs, ...other];
    $(`mount-${id}-error`).textContent = all.join('\n');
    const input = $(`mount-${id}`);
    if (all.length) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  }
}

/** The engine's refusal as field errors (each named, with its value and allowed range).
 * @param {unknown} e @returns {[string, string][]} */
function fieldErrors(e) {
  const list = /** @type {{field: string, value: string, allowed: string, reason: string}[]} */ (
    (e && typeof e === 'object' && 'errors' in e && Array.isArray(e.errors)) ? e.errors : []);
  if (!list.length) return [['(mount-map)', errorText(e)]];
  return list.map((x) => [x.field, `${x.field} = ${x.value}: allowed ${x.allowed} (${x.reason})`]);
}

// ---------- the run ----------

function setRunning(/** @type {boolean} */ running) {
  /** @type {HTMLButtonElement} */ ($('mount-run')).disabled = running;
  /** @type {HTMLButtonElement} */ ($('mount-cancel')).disabled = !running;
}
function setDownloads(/** @type {boolean} */ enabled) {
  for (const id of ['mount-svg', 'mount-png', 'mount-csv', 'mount-json']) /** @type {HTMLButtonElement} */ ($(id)).disabled = !enabled;
}

/** Computes the map of the current scenario and options in the pool. */
async function runMap() {
  $('mount-error').textContent = '';
  const doc = docNow();
  if (!doc) {
    $('mount-error').textContent = 'The scenario is invalid: correct the highlighted fields first.';
    return;
  }
  const { options, errors } = readOptions();
  showOptionErrors(errors);
  if (errors.length) return;
  const optionsText = JSON.stringify(options);
  /** @type {MountPlan} */
  let plan;
  try {
    plan = await engine.call('mountMapPlan', [doc, optionsText]);
  } catch (e) {
    showOptionErrors(fieldErrors(e));
    return;
  }
  lastOptionsText = optionsText;
  // A run in progress is stopped (its workers terminated); idle workers are kept (warm).
  if (map && !map.done) cancelRuns();
  const run = ++runId;
  const docText = JSON.stringify(doc);
  map = {
    optionsText, plan, directions: new Array(plan.directions), count: 0, dirsText: '[]', layout: null, svgWidth: 0, drawnDoc: null,
    run, startedAt: performance.now(), ms: 0, done: false, finished: false, cancelled: false,
  };
  clearReadout();
  setRunning(true);
  setDownloads(false);
  const bar = /** @type {HTMLProgressElement} */ ($('mount-progress'));
  bar.value = 0;
  $('mount-status').textContent = `Computing ${plan.directions} directions × ${plan.dates} date${plan.dates > 1 ? 's' : ''} on ${POOL_SIZE} workers…`;
  const n = plan.directions;
  const size = Math.max(1, Math.ceil(n / (POOL_SIZE * PIECES_PER_WORKER)));
  const queue = [];
  for (let s = 0; s < n; s += size) queue.push([s, Math.min(size, n - s)]);
  const partial = new Array(POOL_SIZE).fill(0);
  const progress = () => {
    if (map && map.run === run) bar.value = (map.count + partial.reduce((a, b) => a + b, 0)) / n;
  };
  const worker = async (/** @type {number} */ w) => {
    for (;;) {
      const piece = queue.shift();
      if (!piece || run !== runId) return;
      /** @type {MountDirection[]} */
      const part = await pool[w].call('mountMapPart', [docText, optionsText, piece[0], piece[1]], {
        onProgress: (d) => { partial[w] = d; progress(); },
      });
      partial[w] = 0;
      if (run !== runId || !map) return;
      part.forEach((d, k) => { /** @type {NonNullable<typeof map>} */ (map).directions[piece[0] + k] = d; });
      map.count += part.length;
      progress();
      redraw();
    }
  };
  try {
    await Promise.all(pool.map((_, w) => worker(w)));
  } catch (e) {
    if (e instanceof Cancelled || run !== runId) return;
    cancelRuns();
    setRunning(false);
    $('mount-error').textContent = `The map failed: ${errorText(e)}`;
    return;
  }
  if (run !== runId || !map) return;
  map.done = true;
  await redraw();
  if (run !== runId || !map) return;
  map.ms = performance.now() - map.startedAt;
  map.finished = true;
  setRunning(false);
  setDownloads(true);
  $('mount-status').textContent = `${n} directions × ${plan.dates} date${plan.dates > 1 ? 's' : ''} in ${(map.ms / 1000).toFixed(2)} s on ${POOL_SIZE} workers.`;
}

function cancelRuns() {
  runId += 1;
  for (const r of pool) r.cancel();
}

function cancelMap() {
  if (!map || map.done) return;
  cancelRuns();
  setRunning(false);
  map.done = true;
  map.finished = true;
  map.cancelled = true;
  $('mount-status').textContent = `Cancelled: ${map.count} of ${map.plan.directions} directions computed.`;
  if (map.count) setDownloads(true);
}

// ---------- drawing ----------

/** Partial draws start at least this far apart while the pool runs, ms. */
const PARTIAL_DRAW_GAP_MS = 250;
/** Draws the map (the directions so far and the current heads); one draw at a time. */
const redraw = throttledRedraw(drawNow, () => !!map && !map.done, PARTIAL_DRAW_GAP_MS);

async function drawNow() {
  const m = map;
  const doc = docNow();
  if (!m || !m.count || !doc) return;
  const layout = chart.layout();
  const dirsText = JSON.stringify(gathered());
  try {
    const r = await chart.draw('mountMapSvg', [doc, m.optionsText, dirsText], {}, layout);
    m.layout = layout;
    m.dirsText = dirsText;
    m.drawnDoc = doc;
    m.svgWidth = r.ok.width || layout.width;
    info.draws += 1;
  } catch (e) {
    if (!isOvertaken(e)) chart.showError(e);
  }
}

// ---------- hover and click ----------

/** Chart pixels of a mouse event on the canvas. @param {MouseEvent} ev @returns {[number, number]} */
function chartPixels(ev) {
  const c = /** @type {HTMLCanvasElement} */ (chart.canvas);
  const r = c.getBoundingClientRect();
  const scale = (map?.svgWidth || r.width) / r.width;
  return [(ev.clientX - r.left) * scale, (ev.clientY - r.top) * scale];
}

/** The direction under chart pixel (x, y). @param {number} x @param {number} y @returns {Promise<MountReadout | null>} */
async function pick(x, y) {
  const m = map;
  const doc = m?.drawnDoc;
  if (!m || !m.layout || !doc) return null;
  return engine.call('mountMapPick', [doc, m.optionsText, m.dirsText, m.layout.width, m.layout.height, x, y]);
}

const pct = (/** @type {number} */ f) => `${(100 * f).toFixed(1)} %`;
const sec = (/** @type {number} */ s) => `${Math.round(s)} s`;

/** A direction's figures in words. @param {MountDirection} d */
export function directionText(d) {
  const c = d.outage_by_cause;
  const [x, y, z] = d.boresight_body.map((v) => v.toFixed(3));
  return `azimuth ${d.azimuth_deg.toFixed(1)}°, elevation ${d.elevation_deg.toFixed(1)}° (body ${x}, ${y}, ${z}): `
    + `available ${pct(d.available_fraction)} (worst date ${pct(d.worst_available_fraction)}), longest outage ${sec(d.max_outage_s)}; `
    + `outage per orbit: sun ${sec(c.sun_s)}, earth ${sec(c.earth_s)}, moon ${sec(c.moon_s)}, too few stars ${sec(c.too_few_stars_s)}; `
    + `${d.mean_stars_in_fov.toFixed(1)} stars in the field on average.`;
}

function clearReadout() {
  const box = $('mount-readout');
  box.textContent = 'Hover the map for a direction’s figures; click to point the chosen head there.';
  delete box.dataset.index;
}

/** @param {MountReadout} r */
function showReadout(r) {
  const box = $('mount-readout');
  box.textContent = `${r.class}: ${directionText(r.direction)}`;
  box.dataset.index = String(r.index);
}

const hovers = latestPicks(pick, (/** @type {MountReadout | null} */ r) => { if (r) showReadout(r); }, 'mount');

/** Points the chosen head at the direction under the cursor (an edit of the document). @param {MouseEvent} ev */
async function clickPlace(ev) {
  const [x, y] = chartPixels(ev);
  const r = await pick(x, y);
  if (!r) return;
  const doc = /** @type {Record<string, any>} */ (state.scenario);
  if ((doc.tracker?.kind || 'single_gimbal') !== 'fixed_head') {
    $('mount-status').textContent = 'Choose “Fixed heads” as the tracker kind to place heads on the map.';
    return;
  }
  const i = Number(/** @type {HTMLSelectElement} */ ($('mount-head')).value) || 0;
  doc.tracker.heads = Array.isArray(doc.tracker.heads) ? doc.tracker.heads : [];
  while (doc.tracker.heads.length <= i) doc.tracker.heads.push({});
  for (let k = 0; k < doc.tracker.heads.length; k++) if (doc.tracker.heads[k] == null) doc.tracker.heads[k] = {};
  doc.tracker.heads[i].boresight_body = [...r.direction.boresight_body];
  writeControls();
  submit();
  $('mount-status').textContent = `Head ${i + 1} pointed at azimuth ${r.direction.azimuth_deg.toFixed(1)}°, elevation ${r.direction.elevation_deg.toFixed(1)}° (alone: available ${pct(r.direction.available_fraction)}).`;
}

// ---------- the heads and their joint availability ----------

/** The chosen-head selector for `count` heads (keeps the choice). @param {number} count */
function showHeadChoice(count) {
  const sel = /** @type {HTMLSelectElement} */ ($('mount-head'));
  const keep = sel.value;
  if (sel.options.length !== count) {
    sel.textContent = '';
    for (let i = 0; i < count; i++) {
      const o = document.createElement('option');
      o.value = String(i);
      o.textContent = `Head ${i + 1}`;
      sel.appendChild(o);
    }
    sel.value = keep !== '' && Number(keep) < count ? keep : '0';
  }
  sel.disabled = count === 0;
}

/** The joint availability in words. @param {MountJoint | null} j */
function showJoint(j) {
  const box = $('mount-joint');
  info.joint = j;
  if (!j) {
    box.textContent = 'Joint availability: the tracker kind is not fixed heads (choose “Fixed heads” to place heads on the map).';
    delete box.dataset.atLeastOne;
    return;
  }
  const n = j.heads.length;
  const each = j.heads.map((h, i) => `head ${i + 1} ${pct(h.available_fraction)}`).join(', ');
  box.textContent = `${n} head${n > 1 ? 's' : ''}: at least one available ${pct(j.joint.at_least_one_fraction)} of the time`
    + `${n > 1 ? `, at least two ${pct(j.joint.at_least_two_fraction)}` : ''}; worst date ${pct(j.joint.worst_at_least_one_fraction)}; `
    + `longest time with no head ${sec(j.joint.max_combined_outage_s)} (alone: ${each}).`;
  box.dataset.atLeastOne = String(j.joint.at_least_one_fraction);
  box.dataset.atLeastTwo = String(j.joint.at_least_two_fraction);
}

// ---------- downloads ----------

const CSV_HEAD = ['x', 'y', 'z', 'azimuth_deg', 'elevation_deg', 'available_fraction', 'worst_available_fraction', 'worst_date',
  'max_outage_s', 'sun_s', 'earth_s', 'moon_s', 'too_few_stars_s', 'mean_stars_in_fov'];

/** The directions as CSV (the columns of `pads mount-map --format csv`). @param {MountDirection[]} ds */
export function directionsCsv(ds) {
  const rows = ds.map((d) => {
    const c = d.outage_by_cause;
    return [...d.boresight_body, d.azimuth_deg, d.elevation_deg, d.available_fraction, d.worst_available_fraction, d.worst_date,
      d.max_outage_s, c.sun_s, c.earth_s, c.moon_s, c.too_few_stars_s, d.mean_stars_in_fov].map(csvCell).join(',');
  });
  return `${[CSV_HEAD.join(','), ...rows].join('\n')}\n`;
}

// ---------- start ----------

/** The view: the options, the run, the map and the heads' joint availability. */
export function initMount() {
  chart = new ChartView('mount', 0.58);
  clearReadout();
  $('mount-run').addEventListener('click', () => { runMap(); });
  $('mount-cancel').addEventListener('click', cancelMap);
  $('mount-csv').addEventListener('click', () => { if (map) download('pads-mount-map.csv', 'text/csv', directionsCsv(gathered())); });
  $('mount-json').addEventListener('click', () => {
    if (!map) return;
    const body = { resolution_deg: map.plan.resolution_deg, dates: map.plan.dates, complete: map.count === map.plan.directions, directions: gathered() };
    download('pads-mount-map.json', 'application/json', `${JSON.stringify(body, null, 2)}\n`);
  });
  for (const [id] of OPTION_FIELDS) $(`mount-${id}`).addEventListener('input', () => showOptionErrors(readOptions().errors));
  const box = chart.box;
  box.addEventListener('mousemove', (ev) => {
    if (map && chart.canvas && ev.target === chart.canvas) hovers.hover(chartPixels(ev));
  });
  box.addEventListener('click', (ev) => {
    if (map && chart.canvas && ev.target === chart.canvas) clickPlace(ev).catch((e) => { $('mount-error').textContent = errorText(e); });
  });
  let resizeTimer = 0;
  new ResizeObserver(() => {
    clearTimeout(resizeTimer);
    resizeTimer = window.setTimeout(() => {
      if (map && map.layout && chart.layout().width !== map.layout.width) redraw();
    }, 150);
  }).observe(chart.box);
  registerView({
    id: 'mount-joint',
    card: $('card-mount'),
    key: (v) => v.resolved,
    async run(doc, ctx) {
      currentDoc = doc;
      const plan = /** @type {MountPlan} */ (await ctx.call('mountMapPlan', [doc, lastOptionsText]));
      showHeadChoice(plan.heads.length);
      showJoint(await ctx.call('mountJoint', [doc, lastOptionsText]));
      if (!map) return;
      if (plan.key !== map.plan.key) {
        // The edit changed the map's figures (orbit, date, the head's settings): recompute.
        if (map.done && !map.cancelled) runMap();
      } else if (map.done) {
        await redraw(); // the heads as edited
      }
    },
    fail: (e) => { $('mount-joint').textContent = `Joint availability: ${errorText(e)}`; },
  });
}
