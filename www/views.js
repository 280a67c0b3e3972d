// @ts-check
// The scenario views and the pipeline that keeps them up to date.
//
// Every accepted edit is a revision (`state.revision`). A revision is validated by the engine
// worker, then every registered view whose inputs changed runs — the views in the viewport
// first, in registration order (cheap views first) — and each is drawn as soon as its result
// arrives. When all are drawn, `state.renderedRevision` is the revision. A newer edit
// supersedes the calls still queued for an older one (latest wins), and results of an older
// revision are never drawn over a newer one.
//
// Adding a view (the pattern every section follows):
//
//   registerView({
//     id: 'budget', card: $('card-budget'),
//     key: (v) => v.resolved.gyro,                  // what it depends on (default: the whole
//                                                   // document); same key → not rerun
//     async run(doc, ctx) {                         // its engine calls, then its DOM
//       renderBudget(await ctx.call('budget', [doc]));
//     },
//     fail(e) { … },                                // the engine's error, to show in place
//   });
//   registerChart(new ChartView('sky', 0.52), 'skyMapSvg');   // a chart: drawn in the worker
//
// `ctx.call` rejects with `Superseded` once the revision is outdated, so a view never draws
// stale results; the pipeline ignores that rejection.

import { engine, isOvertaken, Superseded } from './engine.js';
import { state } from './state.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').Validation} Validation */
/** @typedef {import('./charts.js').ChartView} ChartView */
/** @typedef {import('./engine.js').Reply} Reply */
/**
 * @typedef {object} RunContext
 * @property {number} revision the edit being drawn
 * @property {() => boolean} stale whether a newer pass has started
 * @property {(method: string, args: unknown[]) => Promise<any>} call an engine call of this pass
 * @property {(chart: ChartView, method: string, args: unknown[]) => Promise<Reply>} draw draws a chart of this pass
 */
/**
 * @typedef {object} View
 * @property {string} id a unique name (timings are reported under it)
 * @property {Element} card the element whose visibility puts the view first
 * @property {(v: Validation) => unknown} [key] what the view depends on, from the validation
 *   (default: the whole document; such a view starts without waiting for the validation)
 * @property {ChartView[]} [charts] charts it draws (their layout joins the key)
 * @property {(doc: Scenario, ctx: RunContext) => Promise<unknown>} run its calls and its DOM
 * @property {(e: unknown) => void} [fail] shows the engine's error in place of the view
 */
/**
 * @typedef {object} Hooks
 * @property {(v: Validation, doc: Scenario) => void} validated after validation (errors, title)
 * @property {(doc: Scenario, valid: boolean) => void} rendered after every view of a pass
 */

/** @type {View[]} */
const views = [];
/** view → the key it is drawn with (absent: must run) */
const drawnKeys = /** @type {Map<View, string>} */ (new Map());
/** cards in (or near) the viewport */
const visible = /** @type {Set<Element>} */ (new Set());
const observer = new IntersectionObserver((entries) => {
  for (const e of entries) {
    if (e.isIntersecting) visible.add(e.target);
    else visible.delete(e.target);
  }
});
/** @type {Hooks} */
const hooks = { validated: () => {}, rendered: () => {} };
/** Passes started (the scenario lane's sequence number). */
let pass = 0;
/** Bumped when something outside the document changes every result (the user catalog). */
let epoch = 0;

/** Registers a view (see the pattern above). @param {View} view */
export function registerView(view) {
  views.push(view);
  observer.observe(view.card);
}

/**
 * Registers a chart drawn by the engine method `method(...args(doc), width, height)`.
 * @param {ChartView} chart
 * @param {string} method
 * @param {{key?: (v: Validation) => unknown, args?: (doc: Scenario) => unknown[]}} [opts]
 */
export function registerChart(chart, method, opts = {}) {
  registerView({
    id: chart.name,
    card: /** @type {Element} */ (chart.box.closest('.card') || chart.box),
    charts: [chart],
    key: opts.key,
    run: (doc, ctx) => ctx.draw(chart, method, opts.args ? opts.args(doc) : [doc]),
    fail: (e) => chart.showError(e),
  });
}

/** @param {Partial<Hooks>} h */
export function setHooks(h) {
  Object.assign(hooks, h);
}

/** Every result changes (a new user catalog): views rerun on the next pass. */
export function invalidateAll() {
  epoch += 1;
}

/** An accepted edit of `state.scenario`: a new revision, drawn as soon as possible. */
export function submit() {
  state.revision += 1;
  for (const f of submitListeners) f();
  return runPass(structuredClone(state.scenario), state.revision);
}

/** Called on every accepted edit, before its pass (history.js records the document). */
const submitListeners = /** @type {(() => void)[]} */ ([]);
/** @param {() => void} f */
export function onSubmit(f) {
  submitListeners.push(f);
}

/** Redraws the views whose size changed (a resize): the current revision again (unchanged
 *  views are skipped by their keys). */
export function redraw() {
  return runPass(structuredClone(state.scenario), state.revision);
}

/**
 * One pass over the views for `doc`.
 * @param {Scenario} doc @param {number} revision @param {boolean} [isEdit] the document is the
 *   edit's own (false: the last valid document shown on start-up before an invalid edit's
 *   errors; its errors are not shown and it does not become the last valid one)
 */
export async function runPass(doc, revision, isEdit = true) {
  const seq = ++pass;
  const t0 = performance.now();
  const stale = () => seq !== pass;
  const lane = { lane: 'scenario', seq };
  /** @type {Record<string, {engineMs: number, drawMs: number, doneMs: number, domMs?: number, skipped?: boolean}>} */
  const times = {};
  const inView = views.filter((x) => visible.has(x.card));
  const order = [...inView, ...views.filter((x) => !visible.has(x.card))];
  const docText = JSON.stringify(doc);
  // Views that depend on the whole document start at once, behind the validation in the
  // worker's queue (one hop less); an invalid document makes their calls fail, which is then
  // not shown (the errors are). Views with a key wait for the validation (their key needs the
  // resolved scenario).
  const validation = engine.call('validate', [doc], lane);
  let valid = true;
  /** @param {View} view @param {string} key */
  const start = async (view, key) => {
    if (drawnKeys.get(view) === key) {
      times[view.id] = { engineMs: 0, drawMs: 0, doneMs: 0, skipped: true };
      return;
    }
    const t = { engineMs: 0, drawMs: 0, doneMs: 0, domMs: 0 };
    try {
      await view.run(doc, context(t));
      drawnKeys.set(view, key);
      // A DOM view is shown once its run has written the DOM (now, on this thread).
      if (!view.charts) {
        t.domMs = performance.now() - t0 - t.doneMs;
        t.doneMs = performance.now() - t0;
      }
      times[view.id] = t;
    } catch (e) {
      drawnKeys.delete(view);
      if (isOvertaken(e) || stale() || !valid) return;
      times[view.id] = { ...t, doneMs: performance.now() - t0 };
      if (view.fail) view.fail(e);
      else console.error(view.id, e);
    }
  };
  /** The context of one view: its calls, and the worker's time they took.
   * @param {{engineMs: number, drawMs: number, doneMs: number}} t @returns {RunContext} */
  const context = (t) => ({
    revision,
    stale,
    call: async (method, args) => {
      const r = await engine.post(method, args, lane);
      if (stale()) throw new Superseded('superseded');
      t.engineMs += r.ms;
      t.doneMs = r.end - performance.timeOrigin - t0;
      return r.ok;
    },
    draw: async (chart, method, args) => {
      const r = await chart.draw(method, args, lane);
      if (stale()) throw new Superseded('superseded');
      t.engineMs += r.ok.engineMs;
      t.drawMs += r.ok.drawMs;
      // A chart is shown when the worker has painted it (its clock → ours).
      t.doneMs = r.end - performance.timeOrigin - t0;
      return r;
    },
  });
  const layoutKey = (/** @type {View} */ x) => (x.charts || []).map((c) => c.layout());
  const runs = isEdit ? order.filter((x) => !x.key).map((x) => start(x, JSON.stringify([epoch, docText, layoutKey(x)]))) : [];
  /** @type {Validation} */
  let v;
  try {
    v = await validation;
  } catch (e) {
    if (!isOvertaken(e)) console.error(e);
    return;
  }
  valid = v.valid;
  if (stale()) return;
  const validateMs = performance.now() - t0;
  if (isEdit) hooks.validated(v, doc);
  if (v.valid) {
    const later = order.filter((x) => x.key || !isEdit)
      .map((x) => start(x, JSON.stringify([epoch, x.key ? x.key(v) : docText, layoutKey(x)])));
    await Promise.all([...runs, ...later]);
    if (stale()) return;
    if (isEdit) state.lastValid = doc;
  } else {
    await Promise.allSettled(runs);
  }
  if (stale()) return;
  const done = (/** @type {View[]} */ vs) => Math.max(0, ...vs.map((x) => times[x.id]?.doneMs ?? 0));
  state.breakdown = {
    revision, valid: v.valid, validateMs, startMs: t0,
    // the charts in the viewport shown; every view in the viewport; every view of the page
    viewportChartsMs: done(inView.filter((x) => x.charts)), viewportMs: done(inView),
    allMs: performance.now() - t0,
    inViewport: inView.map((x) => x.id), views: times,
  };
  hooks.rendered(doc, v.valid);
  state.renderedRevision = revision;
  document.body.dataset.recomputes = String(revision);
}
