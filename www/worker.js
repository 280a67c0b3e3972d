// Long analyses off the main thread: season sweeps and Monte-Carlo checks. One job per worker;
// the page cancels a job by terminating its worker. `userCatalog` ({name, text} or null) is the
// page's user catalog, loaded into this worker's engine first.
//
// Messages in:  {job: 'sweep', scenario, days, width, height, userCatalog}
//               {job: 'montecarlo', scenario, runs, seed, width, height, userCatalog}
// Messages out: {type: 'progress', done, total} · {type: 'done', result, svg} ·
//               {type: 'error', message, kind, field}

import init, * as pads from './pkg/pads_web.js';

const ready = init();

self.onmessage = async (ev) => {
  const m = ev.data;
  try {
    await ready;
    if (m.userCatalog) pads.loadUserCatalog(m.userCatalog.text, m.userCatalog.name);
    if (m.job === 'montecarlo') {
      const result = pads.montecarlo(m.scenario, m.runs, m.seed, (done, total) => {
        self.postMessage({ type: 'progress', done, total });
      });
      const svg = pads.montecarloChartSvg(m.scenario, m.runs, m.seed, m.width, m.height);
      self.postMessage({ type: 'done', result, svg });
      return;
    }
    if (m.job !== 'sweep') throw new Error(`unknown job ${m.job}`);
    let last = 0;
    const result = pads.sweep(m.scenario, m.days, (done, total) => {
      const now = performance.now();
      if (done === total || now - last > 50) {
        last = now;
        self.postMessage({ type: 'progress', done, total });
      }
    });
    // The chart of the sweep just computed (the engine keeps it).
    const svg = pads.sweepChartSvg(m.scenario, m.days, m.width, m.height);
    self.postMessage({ type: 'done', result, svg });
  } catch (e) {
    self.postMessage({ type: 'error', message: e && e.message ? e.message : String(e), kind: e && e.kind, field: e && e.field });
  }
};
