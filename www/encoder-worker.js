// The Encoder section's simulations off the main thread (a default run takes a few hundred ms
// in wasm). One request at a time per message; the page ignores answers to superseded requests.
//
// Message in:  {id, doc, sizes: {chartName: [width, height]}, charts: boolean}
// Message out: {id, result, charts: {chartName: {ok: svg} | {err: message}}, simulateMs, chartsMs}
//              or {id, error: {message, errors}} for an invalid document.

import init, * as pads from './pkg/pads_web.js';

// One engine per worker (its own result cache).
const ready = init().then(() => new pads.Pads());
let engine = null;
const CHARTS = {
  'encoder-histogram': (d, w, h) => engine.encoderHistogramSvg(d, w, h),
  'encoder-error': (d, w, h) => engine.encoderErrorCurveSvg(d, w, h),
};

self.onmessage = async (ev) => {
  const { id, doc, sizes, charts: wantResult } = ev.data;
  engine = await ready;
  const t0 = performance.now();
  let result = null;
  if (wantResult !== false) {
    try {
      result = engine.encoder(doc);
    } catch (e) {
      const errors = e && Array.isArray(e.errors) ? e.errors.map((x) => ({ ...x })) : [];
      self.postMessage({ id, error: { message: e && e.message ? e.message : String(e), errors } });
      return;
    }
  }
  const t1 = performance.now();
  const charts = {};
  for (const [name, [w, h]] of Object.entries(sizes)) {
    try {
      charts[name] = { ok: CHARTS[name](doc, w, h) };
    } catch (e) {
      charts[name] = { err: e && e.message ? e.message : String(e) };
    }
  }
  self.postMessage({ id, result, charts, simulateMs: t1 - t0, chartsMs: performance.now() - t1 });
};
