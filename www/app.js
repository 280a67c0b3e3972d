// @ts-check
// The pads page: controls ↔ scenario document ↔ the engine worker ↔ views.
//
// The scenario document is the single state (state.js). Each control edits one path of it
// (controls.js); every edit is a revision that the views pipeline (views.js) validates and
// draws in the engine worker (engine.js, engine-worker.js), viewport first, latest edit wins.
// The document is kept in the URL and in localStorage (storage.js). This file only starts the
// engine, wires the sections in their order (cheap views first) and reports the timings. The
// main thread loads no WebAssembly: every number and every chart comes from the worker.
//
// A new page section: an ES module with an init function that registers its views (see
// views.js) or its own worker runner (see sweep.js), its markup in index.html, and its init
// call below.

import { initAvailability, initFidelityComparison } from './availability.js';
import { initBudget } from './budget.js';
import { attachCatalog, restoreUserCatalog } from './catalog.js';
import { whenChartsResize, wireChartDownloads } from './charts.js';
import { attachControls, decorateControls, showErrors, writeControls } from './controls.js';
import { initControlView, setTyping, showResolved } from './control-view.js';
import { initCovariance } from './covariance.js';
import { initDocumentIo } from './document-io.js';
import { engine, errorText } from './engine.js';
import { initSimulation } from './simulation.js';
import { lazySection, loadedSection } from './lazy.js';
import { initPins, restorePins } from './pins.js';
import { initVerdict } from './verdict.js';
import { initHistory } from './history.js';
import { initHelp } from './help.js';
import { initSightings } from './sightings.js';
import { state } from './state.js';
import { attachStorage, linkPart, registerLinkPart, restore, save } from './storage.js';
import { initInteractive } from './interactive.js';
import { initReportMode } from './report-mode.js';
import { initTrackers } from './trackers.js';
import { $, scrollableTables } from './tables.js';
import { invalidateAll, redraw, runPass, setHooks, submit } from './views.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').GyroPresetInfo} GyroPresetInfo */

// Main-thread tasks longer than 50 ms (the browser tests report them).
window.padsLongTasks = [];
try {
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.padsLongTasks.push({ start: e.startTime, duration: e.duration });
  }).observe({ type: 'longtask', buffered: true });
} catch (_) { /* no long-task timing in this browser */ }

/** Replaces the document (a preset, an import, the default). @param {Scenario} doc */
function loadDocument(doc) {
  state.scenario = doc;
  setTyping(null);
  writeControls();
  submit();
}

/** @param {GyroPresetInfo[]} gyros */
function fillGyroPresets(gyros) {
  const sel = $('gyro-preset');
  for (const g of gyros) {
    const o = document.createElement('option');
    o.value = g.preset;
    o.textContent = g.name;
    sel.appendChild(o);
  }
  sel.addEventListener('change', () => {
    const g = gyros.find((x) => x.preset === sel.value);
    $('gyro-preset-source').textContent = g ? `${g.source}; σ_u: ${g.sigma_u_from}` : '';
  });
}

/** On a narrow screen the controls are a drawer over the results (style.css). */
function attachDrawer() {
  const button = $('controls-toggle');
  const narrow = window.matchMedia('(max-width: 899px)');
  const set = (/** @type {boolean} */ open) => {
    document.body.classList.toggle('controls-open', open);
    button.setAttribute('aria-expanded', String(open));
    button.textContent = open ? 'Show results' : 'Edit scenario';
    $('controls').inert = narrow.matches && !open;
  };
  button.addEventListener('click', () => set(!document.body.classList.contains('controls-open')));
  narrow.addEventListener('change', () => set(false));
  document.addEventListener('keydown', (ev) => { if (ev.key === 'Escape' && narrow.matches) set(false); });
  set(false);
}

function setViewHooks() {
  setHooks({
    validated(v, doc) {
      $('scenario-title').textContent = typeof doc.name === 'string' && doc.name !== '' ? `Scenario: ${doc.name}` : '';
      showErrors(v.errors);
      if (v.resolved) state.resolved = v.resolved;
      showResolved();
      if (!v.valid) $('stale').hidden = state.lastValid === null;
      $('status').textContent = v.valid ? 'Updating…'
        : `${v.errors.length} invalid input${v.errors.length > 1 ? 's' : ''}: see the highlighted fields.`;
    },
    rendered(doc, valid) {
      if (valid) {
        $('stale').hidden = true;
        $('status').textContent = 'Up to date.';
        loadedSection('montecarlo')?.montecarloScenarioDrawn(doc);
        loadedSection('calibration')?.calibrationScenarioDrawn(doc);
        loadedSection('compare')?.compareScenarioDrawn(doc);
      }
      save();
      const b = state.breakdown;
      if (b && b.valid) {
        $('timing').textContent = `last update: charts in view ${b.viewportChartsMs.toFixed(1)} ms, whole page ${b.allMs.toFixed(1)} ms `
          + '(availability, covariance, budget, charts and the 1974/corrected comparison in the engine worker)';
      }
    },
  });
}

async function main() {
  const t0 = performance.now();
  const [rules, limits, presets, gyros, encoderRules, defaultDoc] = await Promise.all(
    ['rules', 'inputLimits', 'presets', 'gyroPresets', 'encoderRules', 'defaultScenario'].map((m) => engine.call(m, [])),
  );
  const engineReadyMs = performance.now();
  const ruleMap = new Map(rules.map((/** @type {{field: string}} */ r) => [r.field, r]));
  decorateControls(ruleMap);
  await initControlView(gyros, presets);
  initHelp(ruleMap);
  fillGyroPresets(gyros);
  initDocumentIo(presets, limits, loadDocument);
  attachCatalog(limits, () => { invalidateAll(); writeControls(); submit(); });
  await restoreUserCatalog();
  const restored = await restore();
  state.scenario = restored.scenario || defaultDoc;
  state.lastValid = restored.lastValid || null;
  await restorePins();
  writeControls();
  // The views, cheap ones first (the order they are drawn in when all are in view).
  initAvailability();
  initCovariance();
  initBudget();
  initPins(loadDocument);
  initFidelityComparison();
  initSightings();
  // The sections below the first screens load with their card (lazy.js); a trade study in the
  // link loads its section at once (and its part of the link is kept until then).
  registerLinkPart('t', () => linkPart('t'));
  // A section loaded during start-up joins the first passes' end (a redraw then would supersede
  // the pass that shows the last valid result); later, it draws at once.
  let started = false;
  let pending = false;
  const joined = () => {
    if (started) redraw();
    else pending = true;
  };
  const section = (/** @type {string} */ name, /** @type {string} */ card, /** @type {() => Promise<any>} */ load) => lazySection(name, $(card), load, joined);
  section('sweep', 'card-sweep', async () => { const m = await import('./sweep.js'); m.initSweep(); return m; });
  const trade = section('trade', 'card-trade', async () => { const m = await import('./trade-view.js'); m.initTrade(loadDocument); return m; });
  if (linkPart('t') !== null) trade();
  section('mount', 'card-mount', async () => { const m = await import('./mount-view.js'); m.initMount(); return m; });
  section('compare', 'card-compare', async () => { const m = await import('./compare.js'); m.initCompare(); return m; });
  section('montecarlo', 'card-mc', async () => { const m = await import('./montecarlo.js'); m.initMonteCarlo(); return m; });
  initSimulation();
  initTrackers(ruleMap);
  // Last of the views: always in view, it runs after the charts in the viewport (the engine's
  // cached analyses make it cheap then).
  initVerdict();
  section('calibration', 'calibration', async () => { const m = await import('./calibration.js'); m.initCalibration(ruleMap); return m; });
  initInteractive();
  initReportMode(loadDocument);
  section('guide', 'card-guide', async () => {
    const [m, steps] = await Promise.all([import('./guide.js'), engine.call('guideSteps', [])]);
    m.initGuide(steps, loadDocument);
    return m;
  });
  wireChartDownloads();
  scrollableTables();
  setViewHooks();
  // Show the last valid result first (what was on screen), then the document's own state.
  if (state.lastValid && !(await engine.call('validate', [state.scenario])).valid) {
    await runPass(structuredClone(state.lastValid), 0, false);
  }
  initHistory(loadDocument);
  await submit();
  attachControls(submit);
  attachStorage(loadDocument);
  attachDrawer();
  whenChartsResize(redraw);
  section('encoder', 'encoder', async () => { const m = await import('./encoder.js'); m.initEncoder(encoderRules); return m; });
  // Since navigation start: this module running, the engine's first answer (wasm loaded in the
  // worker), every view of the first revision drawn.
  const done = performance.now();
  const boot = await engine.call('bootTimes', []);
  window.padsLoad = {
    appStartMs: t0, workerStartMs: boot.scriptStart - performance.timeOrigin, workerEngineReadyMs: boot.engineReady - performance.timeOrigin,
    engineReadyMs, initToFirstChartMs: done - t0, navigationToFirstChartMs: done,
    navigationToChartsInViewMs: state.breakdown ? state.breakdown.startMs + state.breakdown.viewportChartsMs : done,
  };
  started = true;
  if (pending) redraw();
  document.body.dataset.ready = 'true';
}

// For the console and the browser tests: the engine's functions and methods, asynchronously.
window.padsEngine = {
  call: (method, ...args) => engine.call(method, args),
  timed: async (method, ...args) => {
    const r = await engine.post(method, args, {});
    return { ok: r.ok, ms: r.ms };
  },
};
window.padsApi = new Proxy({}, { get: (_, method) => (/** @type {unknown[]} */ ...args) => engine.call(String(method), args) });
main().catch((e) => {
  $('status').textContent = `The analysis engine failed to start: ${errorText(e)}`;
});
