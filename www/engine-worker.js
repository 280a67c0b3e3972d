// @ts-check
// The engine worker: one `Pads` instance (its catalogs, user catalog and result cache) and the
// page's chart canvases, off the main thread. Every page section talks to it through
// engine.js's `WorkerRunner`, with one generic message protocol:
//
//   in:  {id, method, args, lane?, seq?, progress?}
//   out: {id, ok, ms, end}            the result (structured-cloned), the call's time in the
//                                     worker, ms, and when it ended (ms since the epoch)
//        {id, err}                    a thrown error as a plain object (name, message, kind,
//                                     field, value, allowed, reason, errors, line, column, …)
//        {id, progress: [done, total]} (calls sent with progress: true; a callback is appended
//                                     to the arguments)
//        {id, superseded: true}       dropped unrun: a newer call of the same lane came in
//
// `method` is looked up in WORKER_METHODS below (canvases and charts), then on the `Pads`
// instance (availability, covariance, skyMapSvg, …), then among the module's free functions
// (validate, rules, presets, …). So a new engine method needs no change here.
//
// Latest wins: calls are queued and run one per task; a call with a `lane` drops every queued,
// not yet started call of the same lane with a smaller `seq` (the page's edits use the lane
// "scenario" and the revision as seq). A call that has started runs to its end (wasm cannot be
// interrupted); a runner that must stop one terminates the worker.

// No static imports: the module's fetch and the wasm's start together, as soon as this script
// runs (a static import would be loaded first).
/** When this worker started and when its engine was ready, ms since the epoch. */
const boot = { scriptStart: performance.timeOrigin + performance.now(), engineReady: 0 };
const wasmFetch = fetch(new URL('./pkg/pads_web_bg.wasm', import.meta.url));
const painterModule = import('./svg-canvas.js');
/** @type {typeof import('./pkg/pads_web.js')} */
let wasm;
/** @type {typeof import('./svg-canvas.js')} */
let painter;

/** @typedef {{id: number, method: string, args: unknown[], lane?: string, seq?: number, progress?: boolean}} Call */
/** @typedef {{width: number, height: number, cssWidth: number, dpr: number}} Layout */

/** @type {Pads | null} */
let engine = null;
const ready = import('./pkg/pads_web.js').then(async (m) => {
  await m.default({ module_or_path: wasmFetch });
  wasm = m;
  painter = await painterModule;
  engine = new m.Pads();
  boot.engineReady = performance.timeOrigin + performance.now();
  return engine;
});
/** @type {Call[]} */
const queue = [];
let scheduled = false;
/** chart name → its canvas (transferred from the page) */
const canvases = /** @type {Map<string, OffscreenCanvas>} */ (new Map());
/** chart name → the SVG on it (the chart's exported form) */
const svgs = /** @type {Map<string, string>} */ (new Map());
/** chart name → the interactive chart drawn on it (for picks) */
const drawnViews = /** @type {Map<string, {chart: string, doc: unknown, view: Record<string, unknown>}>} */ (new Map());

/** @typedef {import('./pkg/pads_web.js').Pads} Pads */

/**
 * Paints `svg` on the canvas `name` at the page's layout.
 * @param {string} name @param {string} svg @param {Layout} layout
 */
function paint(name, svg, layout) {
  const canvas = canvases.get(name);
  if (!canvas) throw new Error(`no canvas "${name}"`);
  const { width, height } = painter.svgSize(svg);
  const w = Math.max(1, Math.round(layout.cssWidth * layout.dpr));
  const h = Math.max(1, Math.round((w * height) / width));
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  const ctx = /** @type {OffscreenCanvasRenderingContext2D} */ (canvas.getContext('2d', { alpha: false }));
  painter.drawSvg(ctx, svg, w / width);
  svgs.set(name, svg);
}

/** Methods of the worker itself (the canvases); everything else is the engine's. */
const WORKER_METHODS = {
  /** Takes over a canvas of the page (`canvas.transferControlToOffscreen()`).
   * @param {string} name @param {OffscreenCanvas} canvas */
  attachCanvas(name, canvas) {
    canvases.set(name, canvas);
    svgs.delete(name);
    return true;
  },
  /** Draws the chart `method(...args, width, height)` of the engine on the canvas `name`.
   * Returns the chart's pixel size and the engine / painting times; when the SVG cannot be
   * painted here, `{svg}` (the page shows it as an image).
   * @param {string} name @param {string} method @param {unknown[]} args @param {Layout} layout */
  drawChart(name, method, args, layout) {
    const t0 = performance.now();
    const svg = /** @type {string} */ (callEngine(method, [...args, layout.width, layout.height]));
    const t1 = performance.now();
    return paintOrReturn(name, svg, layout, t1 - t0, t1);
  },
  /** Draws the interactive chart `chart` ("sky", "attitude", …: `Pads.chart`) of `doc` in the
   * view `spec` (x range, days, …) on the canvas `name`, and keeps what it drew for `pickView`.
   * Returns what `drawChart` does and the chart's layout (`chartLayout`).
   * @param {string} name @param {string} chart @param {unknown} doc @param {Record<string, unknown>} spec @param {Layout} layout */
  drawView(name, chart, doc, spec, layout) {
    const t0 = performance.now();
    const view = { ...spec, width: layout.width, height: layout.height };
    const d = /** @type {{svg: string, layout: unknown}} */ (callEngine('chart', [chart, doc, view]));
    const t1 = performance.now();
    drawnViews.set(name, { chart, doc, view });
    return { ...paintOrReturn(name, d.svg, layout, t1 - t0, t1), chartLayout: d.layout };
  },
  /** The readout of the chart last drawn by `drawView` on the canvas `name` at chart pixel
   * (x, y) (`Pads.pickChart`), or null. @param {string} name @param {number} x @param {number} y */
  pickView(name, x, y) {
    const v = drawnViews.get(name);
    return v ? callEngine('pickChart', [v.chart, v.doc, v.view, x, y]) : null;
  },
  /** Draws a chart SVG made elsewhere (another worker) on the canvas `name`.
   * @param {string} name @param {string} svg @param {Layout} layout */
  drawSvg(name, svg, layout) {
    const t1 = performance.now();
    return paintOrReturn(name, svg, layout, 0, t1);
  },
  /** The SVG on the canvas `name` (for downloads), or null. @param {string} name */
  chartSvg(name) {
    return svgs.get(name) ?? null;
  },
  /** When the worker's script started and its engine was ready (ms since the epoch). */
  bootTimes() {
    return boot;
  },
  /** Forgets the chart on the canvas `name` (the page shows a note instead). @param {string} name */
  clearChart(name) {
    svgs.delete(name);
    return true;
  },
};

/** @param {string} name @param {string} svg @param {Layout} layout @param {number} engineMs @param {number} t1 */
function paintOrReturn(name, svg, layout, engineMs, t1) {
  try {
    paint(name, svg, layout);
  } catch (e) {
    if (!(e instanceof painter.UnsupportedSvg)) throw e;
    svgs.set(name, svg);
    return { engineMs, drawMs: performance.now() - t1, svg };
  }
  return { engineMs, drawMs: performance.now() - t1, ...painter.svgSize(svg) };
}

/** @param {string} method @param {unknown[]} args */
function callEngine(method, args) {
  const e = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (engine));
  const m = e[method];
  if (typeof m === 'function' && method !== 'constructor' && method !== 'free') return m.apply(engine, args);
  const f = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (wasm))[method];
  if (typeof f === 'function' && method !== 'default' && method !== 'initSync') return f(...args);
  throw Object.assign(new Error(`unknown engine method "${method}"`), { kind: 'argument' });
}

/** A thrown value as a plain, cloneable object (PadsError properties kept). @param {unknown} e */
function plainError(e) {
  const src = /** @type {Record<string, unknown>} */ (e && typeof e === 'object' ? e : { message: String(e) });
  /** @type {Record<string, unknown>} */
  const out = { name: src.name ?? 'Error', message: src.message ?? String(e) };
  for (const k of ['kind', 'field', 'value', 'allowed', 'reason', 'line', 'column', 'expected']) {
    if (src[k] !== undefined) out[k] = src[k];
  }
  out.errors = Array.isArray(src.errors) ? src.errors.map((x) => ({ ...x })) : [];
  return out;
}

/** @param {Call} call */
async function run(call) {
  const { id, method } = call;
  const args = [...(call.args ?? [])];
  if (call.progress) {
    let last = 0;
    args.push((/** @type {number} */ done, /** @type {number} */ total) => {
      const now = performance.now();
      if (done === total || done === 0 || now - last > 50) {
        last = now;
        self.postMessage({ id, progress: [done, total] });
      }
    });
  }
  try {
    await ready;
    const t0 = performance.now();
    const own = /** @type {Record<string, (...a: unknown[]) => unknown>} */ (/** @type {unknown} */ (WORKER_METHODS))[method];
    const ok = Object.hasOwn(WORKER_METHODS, method) ? own(...args) : callEngine(method, args);
    const end = performance.now();
    self.postMessage({ id, ok, ms: end - t0, end: performance.timeOrigin + end });
  } catch (e) {
    self.postMessage({ id, err: plainError(e) });
  }
}

/** Runs the next queued call, one per task, so that newer messages are queued (and can
 * supersede older calls) between two calls. */
const tick = new MessageChannel();
let running = false;
function schedule() {
  if (scheduled || running || !queue.length) return;
  scheduled = true;
  tick.port2.postMessage(0);
}
tick.port1.onmessage = async () => {
  scheduled = false;
  const call = queue.shift();
  if (!call) return;
  running = true;
  try {
    await run(call);
  } finally {
    running = false;
    schedule();
  }
};

self.onmessage = (/** @type {MessageEvent<Call>} */ ev) => {
  const call = ev.data;
  if (call.lane !== undefined) {
    for (let i = queue.length - 1; i >= 0; i--) {
      const q = queue[i];
      if (q.lane === call.lane && (q.seq ?? 0) < (call.seq ?? 0)) {
        queue.splice(i, 1);
        self.postMessage({ id: q.id, superseded: true });
      }
    }
  }
  queue.push(call);
  schedule();
};
