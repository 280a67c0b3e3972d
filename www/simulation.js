// @ts-check
// Proof by simulation on the page (issue 15): the attitude chart's simulated estimation-error
// trace (one nonlinear truth + EKF run of the scenario, seeded: `pads simulate --runs 1
// --seed S`'s first run) in the ±1σ envelope, with "new sample" and a toggle; and the
// Monte-Carlo card's "nonlinear truth + EKF" choice: N seeded runs in their own worker
// (`pads simulate --runs N --seed S --gyro-rate-hz R`), progress per run, cancel, the NEES
// against its 95 % χ² bounds, RMS error per axis vs the covariance σ and their ratio, its
// table (CSV/JSON) and chart (SVG/PNG).

import { download } from './charts-io.js';
import { ChartView, tableDownloads } from './charts.js';
import { Cancelled, errorText, WorkerRunner } from './engine.js';
import { state } from './state.js';
import { $, csvText, fillTable, fmt } from './tables.js';
import { redraw } from './views.js';

/** @typedef {import('./pkg/pads_web.js').SimulationResult} SimulationResult */
/** @typedef {import('./pkg/pads_web.js').Validation} Validation */
/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */

/** The trace drawn on the attitude chart: shown or not, and its seed. */
// Off until asked for: a trace costs the engine one simulated run per edit before the attitude
// chart draws (0.2–0.3 s on GEO), and an edit's charts should show within a frame.
const trace = { show: false, seed: 1 };

/** The view fields of the attitude chart's trace (none when hidden). */
function traceView() {
  return trace.show ? { simulation: { seed: trace.seed } } : {};
}

function showTraceState() {
  $('sim-trace-seed').textContent = trace.show ? `seed ${trace.seed}` : 'hidden';
  /** @type {HTMLButtonElement} */ ($('sim-trace-new')).disabled = !trace.show;
}

/**
 * The attitude chart's registration options with the trace: its view carries the trace's
 * seed, and its key the trace's state (a new sample redraws it).
 * @param {ChartView} view
 * @param {{args?: (doc: Scenario) => unknown[], key?: (v: Validation) => unknown}} opts
 */
export function withTrace(view, opts) {
  view.viewExtra = traceView;
  return { ...opts, key: (/** @type {Validation} */ v) => [opts.key ? opts.key(v) : v.resolved, traceView()] };
}

// ---------- the Monte-Carlo card's truth + EKF runs ----------

const runner = new WorkerRunner('simulation');
/** @type {ChartView} */
let chart;
let timer = 0;
/** @type {{result: SimulationResult, doc: string} | null} */
let last = null;

function finish() {
  clearInterval(timer);
  /** @type {HTMLButtonElement} */ ($('mc-run')).disabled = false;
  /** @type {HTMLButtonElement} */ ($('mc-cancel')).disabled = true;
  /** @type {HTMLProgressElement} */ ($('mc-progress')).value = 0;
}

/** Whether the card runs the nonlinear truth + EKF. */
export function simulationChosen() {
  return /** @type {HTMLSelectElement} */ ($('mc-mode')).value === 'ekf';
}

/** The runs field's value per choice (a linear check takes thousands, a simulation tens). */
const runsOf = { linear: '1000', ekf: '20' };
let mode = 'linear';

function showMode() {
  const ekf = simulationChosen();
  const runs = /** @type {HTMLInputElement} */ ($('mc-runs'));
  const next = ekf ? 'ekf' : 'linear';
  if (next !== mode) {
    runsOf[/** @type {'linear' | 'ekf'} */ (mode)] = runs.value;
    runs.value = runsOf[next];
    mode = next;
  }
  $('mc-linear').hidden = ekf;
  $('sim-result').hidden = !ekf;
  $('mc-rate-field').hidden = !ekf;
  $('mc-stale').hidden = true;
}

/** Runs N truth + EKF simulations of the last valid scenario in the card's worker. */
export async function runSimulation() {
  const doc = state.lastValid;
  if (!doc) return;
  runner.cancel();
  finish();
  const runs = Number(/** @type {HTMLInputElement} */ ($('mc-runs')).value);
  const seed = Number(/** @type {HTMLInputElement} */ ($('mc-seed')).value);
  const rate = Number(/** @type {HTMLInputElement} */ ($('mc-gyro-rate')).value);
  const layout = chart.layout();
  const docText = JSON.stringify(doc);
  /** @type {HTMLButtonElement} */ ($('mc-run')).disabled = true;
  /** @type {HTMLButtonElement} */ ($('mc-cancel')).disabled = false;
  const bar = /** @type {HTMLProgressElement} */ ($('mc-progress'));
  bar.value = 0;
  const t0 = performance.now();
  let done = 0;
  const running = () => `Simulating: ${done} of ${runs} runs (truth + EKF at ${rate} Hz), ${((performance.now() - t0) / 1000).toFixed(1)} s…`;
  $('mc-status').textContent = running();
  timer = window.setInterval(() => { $('mc-status').textContent = running(); }, 250);
  try {
    /** @type {SimulationResult} */
    const result = await runner.call('simulate', [doc, runs, seed, rate], {
      onProgress: (d, total) => { done = d; bar.value = total ? d / total : 0; },
    });
    const spec = { runs, seed, gyro_rate_hz: rate };
    const d = await runner.call('chart', ['simulation', doc, { ...spec, width: layout.width, height: layout.height }]);
    last = { result, doc: docText };
    tableDownloads(['download-sim-csv', 'download-sim-json'], true);
    render(result);
    await chart.drawSvg(d.svg, layout);
    chart.setSource({ runner, chart: 'simulation', doc, spec, layout: d.layout });
    finish();
    const ms = performance.now() - t0;
    $('mc-status').textContent = `${runs} runs × ${result.gyro_samples_per_run} gyro samples and ${result.updates_per_run} updates in ${(ms / 1000).toFixed(1)} s (${fmt(runs / (ms / 1000), 2)} runs/s; seed ${seed}).`;
    $('mc-status').dataset.runsPerS = String(runs / (ms / 1000));
  } catch (e) {
    if (e instanceof Cancelled) return;
    finish();
    $('mc-status').textContent = errorText(e);
  }
}

/** The axis table's rows. @param {SimulationResult} r */
function axisRows(r) {
  return ['roll', 'pitch', 'yaw'].map((axis, i) => [axis, r.error_rms_arcsec[i], r.covariance_sigma_arcsec[i], r.ratio[i],
    r.ratio_bounds_95[0], r.ratio_bounds_95[1], r.ekf_sigma_arcsec[i]]);
}
const AXIS_HEAD = ['axis', 'error_rms_arcsec', 'covariance_sigma_arcsec', 'ratio', 'ratio_low_95', 'ratio_high_95', 'ekf_sigma_arcsec'];

/** @param {SimulationResult} r */
function render(r) {
  $('sim-nees').textContent = `${fmt(r.mean_nees, 3)} (${r.nees_dof} dof)`;
  $('sim-bound').textContent = `${fmt(r.nees_bounds_95[0], 3)} – ${fmt(r.nees_bounds_95[1], 3)}`;
  const inside = r.mean_nees >= r.nees_bounds_95[0] && r.mean_nees <= r.nees_bounds_95[1];
  $('sim-verdict').textContent = `${inside ? 'inside' : 'OUTSIDE'} the bound; ${fmt(100 * r.fraction_nees_inside_95, 1)} % of samples inside; the EKF's own NEES ${fmt(r.mean_ekf_nees, 3)}`;
  $('sim-size').textContent = `${r.runs} runs (seed ${r.seed}), ${r.gyro_samples_per_run} gyro samples at ${r.gyro_rate_hz} Hz and ${r.updates_per_run} updates per run, ${r.ekf_states} EKF states`;
  fillTable($('sim-axes'), axisRows(r).map(([axis, ...v]) => [{ text: String(axis), th: true },
    ...v.slice(0, 3).map((x) => fmt(/** @type {number} */ (x), 3)), `${fmt(/** @type {number} */ (v[3]), 3)}–${fmt(/** @type {number} */ (v[4]), 3)}`, fmt(/** @type {number} */ (v[5]), 3)]));
  $('sim-notes').textContent = r.notes.join(' ');
}

/** After every drawn revision: marks the result stale when the scenario changed.
 * @param {Scenario} doc */
export function simulationScenarioDrawn(doc) {
  if (simulationChosen()) $('mc-stale').hidden = !last || last.doc === JSON.stringify(doc);
}

export function initSimulation() {
  $('sim-trace-show').addEventListener('change', () => {
    trace.show = /** @type {HTMLInputElement} */ ($('sim-trace-show')).checked;
    showTraceState();
    redraw();
  });
  $('sim-trace-new').addEventListener('click', () => {
    let s = trace.seed;
    while (s === trace.seed) s = 1 + Math.floor(Math.random() * 2147483646);
    trace.seed = s;
    // A new sample is asked for: show it.
    trace.show = true;
    /** @type {HTMLInputElement} */ ($('sim-trace-show')).checked = true;
    showTraceState();
    redraw();
  });
  showTraceState();
  chart = new ChartView('simulation', 0.5625);
  $('mc-mode').addEventListener('change', showMode);
  showMode();
  $('mc-cancel').addEventListener('click', () => {
    if (!runner.busy) return;
    runner.cancel();
    finish();
    $('mc-status').textContent = 'Cancelled.';
  });
  tableDownloads(['download-sim-csv', 'download-sim-json'], false);
  $('download-sim-csv').addEventListener('click', () => {
    if (last) download('pads-simulation.csv', 'text/csv', csvText(AXIS_HEAD, axisRows(last.result)));
  });
  $('download-sim-json').addEventListener('click', () => {
    if (last) download('pads-simulation.json', 'application/json', JSON.stringify(last.result, null, 2));
  });
}
