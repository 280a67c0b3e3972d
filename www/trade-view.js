// @ts-check
// The trade study view: one to three varied inputs of the current scenario (from the engine's
// tradeFields: labels, units, allowed ranges, a default range each), the metric, and the study
// run in a pool of Web Workers (navigator.hardwareConcurrency, one `Pads` each, engine-worker.js's
// protocol through WorkerRunner). The points are split into pieces along the plan's groups
// (points sharing a star schedule stay on one worker); each worker takes the next piece when it
// is done; the chart is redrawn from the points so far as they arrive (drawn in the shared
// engine worker, on the canvas like every chart), with a progress bar; Cancel terminates the
// pool. Hover reads the point under the cursor (tradeChartPick: every metric, or its error);
// click loads that design into the controls through the page's document path. The definition
// (inputs, values, metric, axis) is kept in the link (`&t=`) and in localStorage; the grid
// downloads as CSV/JSON, the chart as SVG/PNG.

import { ChartView } from './charts.js';
import { download } from './charts-io.js';
import { Cancelled, engine, errorText, WorkerRunner } from './engine.js';
import { state } from './state.js';
import { linkPart, registerLinkPart, save } from './storage.js';
import { $ } from './tables.js';
import { clearReadout, gridCsv, gridJson, METRICS, placeReadout, showReadout } from './trade-readout.js';
import { registerView } from './views.js';
import { latestPicks, throttledRedraw } from './progressive.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').TradeFieldInfo} TradeFieldInfo */
/** @typedef {import('./pkg/pads_web.js').TradePlan} TradePlan */
/** @typedef {import('./pkg/pads_web.js').TradePoint} TradePoint */
/** @typedef {import('./pkg/pads_web.js').TradeReadout} TradeReadout */
/** @typedef {import('./pkg/pads_web.js').TradeMetric} TradeMetric */
/** @typedef {import('./pkg/pads_web.js').PointMetrics} PointMetrics */
/** The view's own definition (what the link and localStorage keep): the varied inputs as the
 *  user wrote them, the metric and the heat map's axis.
 * @typedef {{vary: {path: string, values: string}[], metric: TradeMetric, component: string}} TradeForm */

export const TRADE_STORAGE_KEY = 'pads.trade.v1';
/** At most this many inputs (the engine's MAX_TRADE_AXES). */
const MAX_INPUTS = 3;
const DEFAULT_FORM = /** @type {TradeForm} */ ({
  vary: [{ path: 'tracker.gimbal_freedom_deg', values: '' }],
  metric: 'budget_total_arcsec',
  component: 'max',
});

/** The pool: one runner (worker, `Pads`) per core. */
const POOL_SIZE = Math.max(1, Math.min(8, navigator.hardwareConcurrency || 2));
const pool = Array.from({ length: POOL_SIZE }, (_, i) => new WorkerRunner(`trade-${i + 1}`));

/** @type {ChartView} */
let chart;
/** @type {TradeFieldInfo[]} */
let fields = [];
/** @type {(doc: Scenario) => void} */
let loadDocument = () => {};

/**
 * The study on screen: its definition (JSON text, as the workers got it), plan, the points so
 * far (by index), options, the chart's size as last drawn and its SVG width.
 * @type {{defText: string, plan: TradePlan, points: Map<number, TradePoint>, options: {metric: TradeMetric, component: string},
 *   layout: import('./charts.js').Layout | null, svgWidth: number, svgHeight: number, pointsText: string, run: number,
 *   startedAt: number, ms: number, done: boolean, stale: boolean} | null}
 */
let study = null;
/** Bumped by every run and cancel: a piece's result of an older run is dropped. */
let runId = 0;

/** Exposed for the console and the browser tests. */
const info = {
  poolSize: POOL_SIZE,
  /** @returns {{run: number, running: boolean, done: number, total: number, ms: number, defText: string, points: TradePoint[]} | null} */
  get study() {
    if (!study) return null;
    return {
      run: study.run, running: !study.done, done: study.points.size, total: study.plan.points, ms: study.ms,
      defText: study.defText, points: [...study.points.values()],
    };
  },
  draws: 0,
};
window.padsTrade = info;

// ---------- the form ----------

/** @param {string} path */
const fieldOf = (path) => fields.find((f) => f.path === path);

/** A field's label with its unit. @param {TradeFieldInfo} f */
const fieldLabel = (f) => (f.unit && f.unit !== '—' ? `${f.label} (${f.unit})` : f.label);

/** The rows of the inputs: a select of fields, its values and a hint each. */
function buildInputs() {
  const box = $('trade-inputs');
  box.textContent = '';
  for (let i = 0; i < MAX_INPUTS; i++) {
    const row = document.createElement('div');
    row.className = 'row trade-input';
    const label = document.createElement('label');
    label.htmlFor = `trade-field-${i}`;
    label.textContent = `Input ${i + 1}`;
    const sel = document.createElement('select');
    sel.id = `trade-field-${i}`;
    sel.dataset.testid = `trade-field-${i}`;
    const none = document.createElement('option');
    none.value = '';
    none.textContent = i === 0 ? '(choose an input)' : '(none)';
    sel.appendChild(none);
    for (const f of fields) {
      const o = document.createElement('option');
      o.value = f.path;
      o.textContent = fieldLabel(f);
      sel.appendChild(o);
    }
    const values = document.createElement('input');
    values.id = `trade-values-${i}`;
    values.dataset.testid = `trade-values-${i}`;
    values.type = 'text';
    values.spellcheck = false;
    values.setAttribute('aria-label', `Values of input ${i + 1} (start:stop:step or a list)`);
    const hint = document.createElement('span');
    hint.className = 'hint';
    hint.id = `trade-hint-${i}`;
    sel.addEventListener('change', () => {
      const f = fieldOf(sel.value);
      values.value = f ? f.default_spec : '';
      showHint(i);
      formChanged();
    });
    values.addEventListener('change', formChanged);
    row.append(label, sel, values, hint);
    box.appendChild(row);
  }
}

/** The hint of input `i`: the allowed range (names), the default, the current design's value.
 * @param {number} i */
function showHint(i) {
  const f = fieldOf($(`trade-field-${i}`).value);
  const values = /** @type {HTMLInputElement} */ ($(`trade-values-${i}`));
  values.disabled = !f;
  values.placeholder = f ? f.default_spec : '';
  const current = f && f.current !== null ? `; this design: ${f.current}` : '';
  $(`trade-hint-${i}`).textContent = f
    ? (f.kind === 'choice' ? `one of ${f.choices.join(', ')}${current}` : `allowed ${f.allowed}; e.g. ${f.default_spec}${current}`)
    : '';
}

/** The form as a definition (the link's and storage's form). @returns {TradeForm} */
function readForm() {
  /** @type {TradeForm['vary']} */
  const vary = [];
  for (let i = 0; i < MAX_INPUTS; i++) {
    const path = $(`trade-field-${i}`).value;
    if (path) vary.push({ path, values: String($(`trade-values-${i}`).value).trim() });
  }
  return { vary, metric: /** @type {TradeMetric} */ ($('trade-metric').value), component: $('trade-component').value };
}

/** Writes a definition into the form (unknown paths are kept out). @param {TradeForm} form */
function writeForm(form) {
  for (let i = 0; i < MAX_INPUTS; i++) {
    const v = form.vary[i];
    const known = v && fieldOf(v.path);
    $(`trade-field-${i}`).value = known ? v.path : '';
    $(`trade-values-${i}`).value = known ? (v.values || known.default_spec) : '';
    showHint(i);
  }
  if (METRICS.some((m) => m.name === form.metric)) $('trade-metric').value = form.metric;
  if (['max', 'roll', 'pitch', 'yaw'].includes(form.component)) $('trade-component').value = form.component;
}

/** A stored or linked definition, if it is one. @param {string | null} text @returns {TradeForm | null} */
function parseForm(text) {
  if (!text) return null;
  try {
    const f = JSON.parse(text);
    if (!f || !Array.isArray(f.vary) || f.vary.length > MAX_INPUTS) return null;
    const vary = f.vary.filter((/** @type {any} */ v) => v && typeof v.path === 'string' && typeof v.values === 'string')
      .map((/** @type {any} */ v) => ({ path: v.path, values: v.values }));
    return { vary, metric: /** @type {TradeMetric} */ (String(f.metric || DEFAULT_FORM.metric)), component: String(f.component || 'max') };
  } catch (_) {
    return null;
  }
}

/** The definition as the link and localStorage keep it. */
function formText() {
  return JSON.stringify(readForm());
}

function formChanged() {
  save();
  try {
    localStorage.setItem(TRADE_STORAGE_KEY, formText());
  } catch (_) { /* storage full or disabled: the link still holds it */ }
  // A new metric or axis: the same points drawn again.
  if (study && study.points.size) {
    const f = readForm();
    if (f.metric !== study.options.metric || f.component !== study.options.component) {
      study.options = { metric: f.metric, component: f.component };
      redraw();
    }
  }
}

// ---------- validation ----------

/** Whether `x` satisfies the field's rule. @param {NonNullable<TradeFieldInfo['rule']>} r @param {number} x */
function inRule(r, x) {
  const lo = r.min_bound === 'exclusive' ? x > r.min : x >= r.min;
  const hi = r.max_bound === 'exclusive' ? x < r.max : x <= r.max;
  return lo && hi && (!r.integer || Number.isInteger(x));
}

/**
 * The definition sent to the engine, or the worded errors of the form (each naming the field
 * and what is allowed). The engine checks the syntax (its plan); this checks every value
 * against the field's rule.
 * @param {TradeForm} form @param {Scenario} doc
 * @returns {Promise<{errors: string[], def?: object, plan?: TradePlan}>}
 */
async function checkForm(form, doc) {
  /** @type {string[]} */
  const errors = [];
  if (!form.vary.length) return { errors: ['Choose at least one input to vary.'] };
  const seen = new Set();
  for (const v of form.vary) {
    const f = /** @type {TradeFieldInfo} */ (fieldOf(v.path));
    if (seen.has(v.path)) errors.push(`${fieldLabel(f)} is chosen twice: vary each input once.`);
    seen.add(v.path);
    if (!v.values) errors.push(`${fieldLabel(f)}: give values as start:stop:step or a list (e.g. ${f.default_spec}).`);
  }
  if (errors.length) return { errors };
  const def = { scenario: doc, vary: form.vary.map((v) => ({ path: v.path, values: v.values })) };
  /** @type {TradePlan} */
  let plan;
  try {
    plan = await engine.call('tradePlan', [def]);
  } catch (e) {
    const list = /** @type {any} */ (e).errors?.length ? /** @type {any} */ (e).errors : [e];
    for (const x of list) {
      const m = String(x.field || '').match(/^vary\[(\d+)\]/);
      const f = m ? fieldOf(form.vary[Number(m[1])]?.path ?? '') : undefined;
      const what = f ? fieldLabel(f) : (x.field || 'The study');
      const allowed = f ? (f.kind === 'choice' ? `one of ${f.choices.join(', ')}` : `start:stop:step or a list of numbers, each ${f.allowed}`) : x.allowed;
      errors.push(`${what}: ${x.value ? `"${x.value}" ` : ''}${x.reason || errorText(x)}${allowed ? ` (allowed: ${allowed})` : ''}.`);
    }
    return { errors };
  }
  plan.axes.forEach((a, i) => {
    const f = /** @type {TradeFieldInfo} */ (fieldOf(a.path));
    if (f.kind === 'number' && f.rule) {
      const bad = a.values.filter((x) => typeof x !== 'number' || !inRule(/** @type {any} */ (f.rule), x));
      if (bad.length) {
        errors.push(`${fieldLabel(f)}: ${bad.slice(0, 3).join(', ')}${bad.length > 3 ? ', …' : ''} outside the allowed range ${f.allowed}.`);
      }
    } else if (f.kind === 'choice') {
      const bad = a.values.filter((x) => !f.choices.includes(String(x)));
      if (bad.length) errors.push(`${fieldLabel(f)}: ${bad.join(', ')} is not one of ${f.choices.join(', ')}.`);
    }
    if (i === 2 && a.values.length > 12) errors.push(`${fieldLabel(f)}: at most 12 values for the third input (one chart panel each), not ${a.values.length}.`);
  });
  return { errors, def, plan };
}

// ---------- the run ----------

/** The pieces of a plan: its groups (points sharing a star schedule) split so that every
 *  worker gets several. @param {TradePlan} plan @returns {number[][]} */
function pieces(plan) {
  const size = Math.max(1, Math.ceil(plan.points / (4 * POOL_SIZE)));
  /** @type {number[][]} */
  const out = [];
  for (const g of plan.groups) {
    for (let i = 0; i < g.length; i += size) out.push(g.slice(i, i + size));
  }
  return out;
}

/** @param {boolean} running */
function setRunning(running) {
  $('trade-run').disabled = running;
  $('trade-cancel').disabled = !running;
}

/** @param {boolean} enabled */
function setDownloads(enabled) {
  for (const id of ['trade-svg', 'trade-png', 'trade-csv', 'trade-json']) $(id).disabled = !enabled;
}

async function runStudy() {
  $('trade-error').textContent = '';
  const doc = state.lastValid;
  if (!doc) {
    $('trade-error').textContent = 'The scenario is invalid: correct the highlighted fields first.';
    return;
  }
  const form = readForm();
  const { errors, def, plan } = await checkForm(form, doc);
  if (errors.length || !def || !plan) {
    $('trade-error').textContent = errors.join('\n');
    return;
  }
  cancelRuns();
  const run = ++runId;
  const defText = JSON.stringify(def);
  study = {
    defText, plan, points: new Map(), options: { metric: form.metric, component: form.component },
    layout: null, svgWidth: 0, svgHeight: 0, pointsText: '[]', run, startedAt: performance.now(), ms: 0, done: false, stale: false,
  };
  clearReadout();
  setRunning(true);
  setDownloads(false);
  const bar = /** @type {HTMLProgressElement} */ ($('trade-progress'));
  bar.value = 0;
  $('trade-status').textContent = `Running ${plan.points} points on ${POOL_SIZE} workers…`;
  const queue = pieces(plan);
  /** points done within each worker's current piece */
  const partial = new Array(POOL_SIZE).fill(0);
  const progress = () => {
    if (!study || study.run !== run) return;
    const done = study.points.size + partial.reduce((a, b) => a + b, 0);
    bar.value = done / plan.points;
  };
  const worker = async (/** @type {number} */ w) => {
    for (;;) {
      const piece = queue.shift();
      if (!piece || run !== runId) return;
      const chunk = await pool[w].call('trade', [defText, { points: piece }], {
        onProgress: (d) => { partial[w] = d; progress(); },
      });
      partial[w] = 0;
      if (run !== runId || !study) return;
      for (const p of chunk.points) study.points.set(p.index, p);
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
    $('trade-error').textContent = `The study failed: ${errorText(e)}`;
    return;
  }
  if (run !== runId || !study) return;
  study.ms = performance.now() - study.startedAt;
  study.done = true;
  setRunning(false);
  const invalid = [...study.points.values()].filter((p) => 'error' in p).length;
  $('trade-status').textContent = `${plan.points} points in ${(study.ms / 1000).toFixed(2)} s on ${POOL_SIZE} workers`
    + `${invalid ? `; ${invalid} invalid (hatched; hover for the reason)` : ''}.`;
  await redraw();
  setDownloads(true);
}

/** Stops the pool's workers (their pending calls reject Cancelled). */
function cancelRuns() {
  runId += 1;
  for (const r of pool) r.cancel();
}

function cancelStudy() {
  if (!study || study.done) return;
  cancelRuns();
  setRunning(false);
  study.done = true;
  $('trade-status').textContent = `Cancelled: ${study.points.size} of ${study.plan.points} points computed.`;
  if (study.points.size) setDownloads(true);
}

/** While a study runs, partial draws start at least this far apart, ms (each parses every
 *  point so far and paints every cell in the engine worker, which shares the cores with the
 *  pool); the last draw follows at once. */
const PARTIAL_DRAW_GAP_MS = 250;
/** One draw at a time; a draw asked for while one runs happens after it (the latest points). */
const redraw = throttledRedraw(drawNow, () => !!study && !study.done, PARTIAL_DRAW_GAP_MS);

async function drawNow() {
  const s = study;
  if (!s || !s.points.size) return;
  const layout = chart.layout();
  const pointsText = JSON.stringify([...s.points.values()]);
  try {
    const r = await chart.draw('tradeChartSvg', [s.defText, pointsText, s.options], {}, layout);
    s.layout = layout;
    s.pointsText = pointsText;
    s.svgWidth = r.ok.width || layout.width;
    s.svgHeight = r.ok.height || layout.height;
    info.draws += 1;
  } catch (e) {
    chart.showError(e);
  }
}

// ---------- hover and click ----------

/** Chart pixels of a mouse event on the canvas. @param {MouseEvent} ev @returns {[number, number]} */
function chartPixels(ev) {
  const c = /** @type {HTMLCanvasElement} */ (chart.canvas);
  const r = c.getBoundingClientRect();
  const scale = (study?.svgWidth || r.width) / r.width;
  return [(ev.clientX - r.left) * scale, (ev.clientY - r.top) * scale];
}

/** The point under chart pixel (x, y). @param {number} x @param {number} y @returns {Promise<TradeReadout | null>} */
async function pick(x, y) {
  const s = study;
  if (!s || !s.layout) return null;
  return engine.call('tradeChartPick', [s.defText, s.pointsText, s.options, s.layout.width, s.layout.height, x, y]);
}

const hovers = latestPicks(pick, (/** @type {TradeReadout | null} */ r) => {
  if (r) {
    showReadout(r);
    placeReadout(cursor);
  } else $('trade-readout').hidden = true;
}, 'trade');

/** The cursor over the plot, CSS px from its box's top left (where the readout goes). */
const cursor = { x: 0, y: 0 };

/** Loads the design under the cursor into the controls. @param {MouseEvent} ev */
async function clickLoad(ev) {
  const [x, y] = chartPixels(ev);
  const r = await pick(x, y);
  const s = study;
  if (!r || !s || r.status !== 'computed') return;
  const doc = await engine.call('tradeScenario', [s.defText, r.index]);
  // The study stays the same (the loaded design is one of its points); its current design is
  // now the loaded one.
  const def = JSON.parse(s.defText);
  def.scenario = doc;
  s.defText = JSON.stringify(def);
  s.stale = false;
  loadDocument(doc);
  $('trade-status').textContent = `Loaded point ${r.index + 1} (${r.inputs.map((i) => `${i.label} = ${i.value}`).join(', ')}) into the controls.`;
  await redraw();
}

// ---------- start ----------

/** The view: the trade fields of the current scenario (labels, ranges, its own values), and a
 *  note when the scenario changed under a result. @param {(doc: Scenario) => void} load */
export function initTrade(load) {
  loadDocument = load;
  chart = new ChartView('trade', 0.6);
  const metric = $('trade-metric');
  for (const m of METRICS) {
    const o = document.createElement('option');
    o.value = m.name;
    o.textContent = m.unit ? `${m.label} (${m.unit})` : m.label;
    metric.appendChild(o);
  }
  metric.addEventListener('change', formChanged);
  $('trade-component').addEventListener('change', formChanged);
  $('trade-run').addEventListener('click', () => { runStudy(); });
  $('trade-cancel').addEventListener('click', cancelStudy);
  $('trade-csv').addEventListener('click', () => { if (study) download('pads-trade.csv', 'text/csv', gridCsv(study)); });
  $('trade-json').addEventListener('click', () => {
    if (study) download('pads-trade.json', 'application/json', `${JSON.stringify(gridJson(study), null, 2)}\n`);
  });
  const box = chart.box;
  box.addEventListener('mousemove', (ev) => {
    if (!study || !chart.canvas || ev.target !== chart.canvas) return;
    const r = $('trade-plot').getBoundingClientRect();
    cursor.x = ev.clientX - r.left;
    cursor.y = ev.clientY - r.top;
    hovers.hover(chartPixels(ev));
  });
  box.addEventListener('mouseleave', () => { hovers.clear(); $('trade-readout').hidden = true; });
  box.addEventListener('click', (ev) => {
    if (study && chart.canvas && ev.target === chart.canvas) clickLoad(ev).catch((e) => { $('trade-error').textContent = errorText(e); });
  });
  // A new layout width (a resize, a phone turned): the points drawn again at it.
  let resizeTimer = 0;
  new ResizeObserver(() => {
    clearTimeout(resizeTimer);
    resizeTimer = window.setTimeout(() => {
      if (study && study.layout && chart.layout().width !== study.layout.width) redraw();
    }, 150);
  }).observe(chart.box);
  registerLinkPart('t', () => (fields.length ? formText() : linkPart('t')));
  let restored = false;
  registerView({
    id: 'trade-fields',
    card: $('card-trade'),
    async run(doc, ctx) {
      fields = await ctx.call('tradeFields', [doc]);
      if (!restored) {
        restored = true;
        buildInputs();
        let stored = null;
        try { stored = localStorage.getItem(TRADE_STORAGE_KEY); } catch (_) { /* no storage */ }
        writeForm(parseForm(linkPart('t')) || parseForm(stored) || DEFAULT_FORM);
        save();
      } else {
        for (let i = 0; i < MAX_INPUTS; i++) showHint(i);
      }
      if (study && study.done && JSON.stringify(JSON.parse(study.defText).scenario) !== JSON.stringify(doc)) {
        study.stale = true;
        $('trade-status').textContent = 'The scenario changed since this study was run: Run study to update it.';
      }
    },
    fail: (e) => { $('trade-error').textContent = errorText(e); },
  });
}
