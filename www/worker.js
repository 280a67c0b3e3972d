// Long analyses off the main thread: season sweeps and Monte-Carlo checks. One job per worker;
// the page cancels a job by terminating its worker. `userCatalog` ({name, text} or null) is the
// page's user catalog, loaded into this worker's engine first.
//
// Messages in:  {job: 'sweep', scenario, days, width, height, userCatalog}
//               {job: 'montecarlo', scenario, runs, seed, width, height, userCatalog}
// Messages out: {type: 'progress', done, total} · {type: 'done', result, svg} ·
//               {type: 'error', message, kind, field}

import init, * as pads from './pkg/pads_web.js';

// One engine per worker (its own catalogs and cache).
const ready = init().then(() => new pads.Pads());

self.onmessage = async (ev) => {
  const m = ev.data;
  try {
    const engine = await ready;
    if (m.userCatalog) engine.loadUserCatalog(m.userCatalog.text, m.userCatalog.name);
    if (m.job === 'montecarlo') {
      const result = engine.montecarlo(m.scenario, m.runs, m.seed, (done, total) => {
        self.postMessage({ type: 'progress', done, total });
      });
      const svg = engine.montecarloChartSvg(m.scenario, m.runs, m.seed, m.width, m.height);
      self.postMessage({ type: 'done', result, svg });
      return;
    }
    if (m.job !== 'sweep') throw new Error(`unknown job ${m.job}`);
    let last = 0;
    const result = engine.sweep(m.scenario, m.days, (done, total) => {
      const now = performance.now();
      if (done === total || now - last > 50) {
        last = now;
        self.postMessage({ type: 'progress', done, total });
      }
    });
    // The chart of the sweep just computed (the engine keeps it).
    const svg = engine.sweepChartSvg(m.scenario, m.days, m.width, m.height);
    self.postMessage({ type: 'done', result, svg });
  } catch (e) {
    self.postMessage({ type: 'error', message: e && e.message ? e.message : String(e), kind: e && e.kind, field: e && e.field });
  }
};
