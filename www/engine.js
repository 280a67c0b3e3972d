// @ts-check
// The one way the page talks to the engine: `WorkerRunner`, a Web Worker running
// engine-worker.js (a `Pads` instance) behind promises. The scenario views use the shared
// `engine`; the season sweep, the Monte-Carlo, the tracker comparison and the Encoder section
// each have their own runner, so that a long job neither delays an edit nor survives its Cancel.
//
//   const r = new WorkerRunner('sweep');
//   const result = await r.call('sweep', [doc, days], { progress: true, onProgress });
//   r.cancel();                          // terminates the worker; pending calls reject Cancelled
//   await engine.call('availability', [doc], { lane: 'scenario', seq: revision });
//
// A call with a lane supersedes the queued calls of that lane with a smaller seq (they reject
// with `Superseded`): latest wins. Setup calls registered with `WorkerRunner.setupAll` (the
// user catalog) are sent to every running worker and replayed first on every new one.

/** @typedef {{lane?: string, seq?: number, onProgress?: (done: number, total: number) => void, transfer?: Transferable[]}} CallOptions */
/** @typedef {{ok: any, ms: number, end: number}} Reply */
/** @typedef {{resolve: (r: Reply) => void, reject: (e: unknown) => void, onProgress?: (done: number, total: number) => void}} Pending */

/** A call dropped unrun because a newer one of its lane came in. */
export class Superseded extends Error {}
/** A call whose worker was terminated by `cancel()`. */
export class Cancelled extends Error {}

/** The engine's error (a plain object from the worker) as an Error with its properties.
 * @param {Record<string, any>} plain @returns {Error & Record<string, any>} */
function toError(plain) {
  const e = Object.assign(new Error(plain.message), plain);
  e.name = plain.name || 'Error';
  return e;
}

/** @type {Set<WorkerRunner>} */
const runners = new Set();
/** key → [method, args]: replayed on every new worker. */
const setups = /** @type {Map<string, [string, unknown[]]>} */ (new Map());

export class WorkerRunner {
  /** @param {string} name a label for messages */
  constructor(name) {
    this.name = name;
    /** @type {Worker | null} */
    this.worker = null;
    this.nextId = 1;
    /** @type {Map<number, Pending>} */
    this.pending = new Map();
    /** when the current worker was started (performance.now()) */
    this.startedAt = 0;
    runners.add(this);
  }

  /** Whether calls are outstanding. */
  get busy() {
    return this.pending.size > 0;
  }

  /** The worker, started on first use (with the setup calls first). @returns {Worker} */
  start() {
    if (this.worker) return this.worker;
    const w = new Worker(new URL('./engine-worker.js', import.meta.url), { type: 'module', name: this.name });
    this.worker = w;
    this.startedAt = performance.now();
    w.onmessage = (ev) => this.receive(ev.data);
    w.onerror = (ev) => {
      ev.preventDefault();
      this.failAll(new Error(`the ${this.name} worker failed: ${ev.message || 'could not start'}`));
    };
    for (const [key, [method, args]] of setups) {
      this.post(method, args, {}).catch((e) => console.warn(`setup ${key} in ${this.name}:`, e));
    }
    return w;
  }

  /**
   * Calls `method(...args)` in the worker; resolves with the result.
   * @param {string} method @param {unknown[]} [args] @param {CallOptions} [opts]
   * @returns {Promise<any>}
   */
  async call(method, args = [], opts = {}) {
    return (await this.post(method, args, opts)).ok;
  }

  /**
   * As `call`, with the worker's timing: `{ok, ms, end}` (`end`: ms since the epoch).
   * @param {string} method @param {unknown[]} args @param {CallOptions} opts
   * @returns {Promise<Reply>}
   */
  post(method, args, opts) {
    const w = this.start();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, onProgress: opts.onProgress });
      const msg = { id, method, args, lane: opts.lane, seq: opts.seq, progress: !!opts.onProgress };
      w.postMessage(msg, opts.transfer ?? []);
    });
  }

  /** @param {{id: number, ok?: unknown, ms?: number, end?: number, err?: Record<string, any>, progress?: [number, number], superseded?: boolean}} m */
  receive(m) {
    const p = this.pending.get(m.id);
    if (!p) return;
    if (m.progress) {
      if (p.onProgress) p.onProgress(m.progress[0], m.progress[1]);
      return;
    }
    this.pending.delete(m.id);
    if (m.superseded) p.reject(new Superseded('superseded'));
    else if (m.err) p.reject(toError(m.err));
    else p.resolve({ ok: m.ok, ms: m.ms ?? 0, end: m.end ?? 0 });
  }

  /** @param {unknown} e */
  failAll(e) {
    const all = [...this.pending.values()];
    this.pending.clear();
    for (const p of all) p.reject(e);
  }

  /** Stops the worker now: every pending call rejects with `Cancelled`; the next call starts a
   * fresh worker. */
  cancel() {
    if (!this.worker) return;
    this.worker.terminate();
    this.worker = null;
    this.failAll(new Cancelled('cancelled'));
  }

  /**
   * Registers a setup call (e.g. the user catalog) for every runner: sent now to each running
   * worker except `except`, and first to every worker started later. `null` removes it.
   * @param {string} key @param {[string, unknown[]] | null} call @param {WorkerRunner} [except]
   */
  static setupAll(key, call, except) {
    if (call) setups.set(key, call);
    else setups.delete(key);
    for (const r of runners) {
      if (r !== except && r.worker && call) r.post(call[0], call[1], {}).catch((e) => console.warn(`setup ${key}:`, e));
    }
  }
}

/** The engine of the scenario views (and of every chart canvas), started at once: index.html
 *  loads this module ahead of app.js, so the worker and its wasm load while the page's other
 *  modules do. */
export const engine = new WorkerRunner('engine');
engine.start();

/** The text of an error (its message). @param {unknown} e */
export function errorText(e) {
  return e && typeof e === 'object' && 'message' in e ? String(e.message) : String(e);
}

/** Whether an error only says that the call was overtaken (nothing to show). @param {unknown} e */
export function isOvertaken(e) {
  return e instanceof Superseded || e instanceof Cancelled;
}
