// @ts-check
// The Monte-Carlo check of the covariance, in its own worker: runs and seed (the numbers of
// `pads montecarlo --runs N --seed S`), the NEES against its χ² interval, the variance ratios,
// MC RMS vs covariance σ per axis, its chart and CSV/JSON.

import { download } from './charts-io.js';
import { ChartView, tableDownloads } from './charts.js';
import { Cancelled, engine, errorText, WorkerRunner } from './engine.js';
import { runSimulation, simulationChosen, simulationScenarioDrawn } from './simulation.js';
import { state } from './state.js';
import { $, axisColumns, csvText, fillTable, fmt } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').MonteCarloResult} MonteCarloResult */
/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */

const runner = new WorkerRunner('montecarlo');
/** @type {ChartView} */
let chart;
let timer = 0;

function finish() {
  clearInterval(timer);
  $('mc-run').disabled = false;
  $('mc-cancel').disabled = true;
  $('mc-progress').value = 0;
}

async function runMonteCarlo() {
  if (simulationChosen()) return runSimulation();
  const doc = state.lastValid;
  if (!doc) return;
  runner.cancel();
  finish();
  const runs = Number($('mc-runs').value);
  const seed = Number($('mc-seed').value);
  let size;
  try {
    size = await engine.call('montecarloSize', [doc]);
  } catch (e) {
    $('mc-status').textContent = errorText(e);
    return;
  }
  const layout = chart.layout();
  const docText = JSON.stringify(doc);
  $('mc-run').disabled = true;
  $('mc-cancel').disabled = false;
  $('mc-progress').removeAttribute('value');
  const t0 = performance.now();
  const steps = runs * size.updates;
  const running = () => `Running ${runs} runs × ${size.updates} updates (${steps} steps): ${((performance.now() - t0) / 1000).toFixed(1)} s…`;
  $('mc-status').textContent = running();
  timer = window.setInterval(() => { $('mc-status').textContent = running(); }, 250);
  try {
    /** @type {MonteCarloResult} */
    const result = await runner.call('montecarlo', [doc, runs, seed], {
      onProgress: (done, total) => { if (done > 0) $('mc-progress').value = done / total; },
    });
    const d = await runner.call('chart', ['montecarlo', doc, { runs, seed, width: layout.width, height: layout.height }]);
    state.montecarlo = { result, doc: docText };
    tableDownloads(['download-mc-csv', 'download-mc-json'], true);
    render(result);
    await chart.drawSvg(d.svg, layout);
    chart.setSource({ runner, chart: 'montecarlo', doc, spec: { runs, seed }, layout: d.layout });
    $('mc-stale').hidden = docText === JSON.stringify(state.lastValid);
    finish();
    $('mc-status').textContent = `${runs} runs × ${size.updates} updates in ${((performance.now() - t0) / 1000).toFixed(1)} s (seed ${seed}).`;
  } catch (e) {
    if (e instanceof Cancelled) return;
    finish();
    $('mc-status').textContent = errorText(e);
  }
}

/** @param {MonteCarloResult} r */
function render(r) {
  $('mc-nees').textContent = `${fmt(r.mean_nees, 3)} (${r.nees_dof})`;
  $('mc-bound').textContent = `${fmt(r.nees_interval_95[0], 3)} – ${fmt(r.nees_interval_95[1], 3)}`;
  $('mc-inside').textContent = `${fmt(100 * r.fraction_pre_nees_inside_95, 1)} % / ${fmt(100 * r.fraction_post_nees_inside_95, 1)} %`;
  const [lo, hi] = r.variance_ratio_bounds_99_family;
  $('mc-ratio').textContent = `${r.all_variance_ratios_within_bounds ? 'all within' : 'NOT all within'} ${fmt(lo, 3)}–${fmt(hi, 3)} (99 % family); largest |s²/σ² − 1| ${fmt(r.max_variance_ratio_deviation, 3)}`;
  const last = r.updates[r.updates.length - 1];
  fillTable($('mc-axes'), last ? ['roll', 'pitch', 'yaw'].map((axis, i) => [{ text: axis, th: true },
    fmt(last.covariance_post_sigma_arcsec[i], 3), fmt(last.sample_post_rms_arcsec[i], 3),
    fmt(last.sample_post_rms_arcsec[i] / last.covariance_post_sigma_arcsec[i], 3),
    fmt(last.covariance_post_bias_sigma_deg_per_h[i], 5), fmt(last.sample_post_bias_rms_deg_per_h[i], 5)]) : []);
}

/** @param {MonteCarloResult} r */
function montecarloCsv(r) {
  const head = ['t_s', ...axisColumns('covariance_pre_sigma_arcsec'), ...axisColumns('sample_pre_rms_arcsec'),
    ...axisColumns('covariance_post_sigma_arcsec'), ...axisColumns('sample_post_rms_arcsec'),
    ...axisColumns('covariance_post_bias_sigma_deg_per_h'), ...axisColumns('sample_post_bias_rms_deg_per_h'), 'nees_pre', 'nees_post'];
  return csvText(head, r.updates.map((u) => [u.t_s, ...u.covariance_pre_sigma_arcsec, ...u.sample_pre_rms_arcsec,
    ...u.covariance_post_sigma_arcsec, ...u.sample_post_rms_arcsec, ...u.covariance_post_bias_sigma_deg_per_h,
    ...u.sample_post_bias_rms_deg_per_h, u.nees_pre, u.nees_post]));
}

/** After every drawn revision: marks the result stale when the scenario changed.
 * @param {Scenario} doc */
export function montecarloScenarioDrawn(doc) {
  if (simulationChosen()) return simulationScenarioDrawn(doc);
  $('mc-stale').hidden = !state.montecarlo || state.montecarlo.doc === JSON.stringify(doc);
}

export function initMonteCarlo() {
  tableDownloads(['download-mc-csv', 'download-mc-json'], false);
  chart = new ChartView('montecarlo', 0.62);
  $('mc-run').addEventListener('click', runMonteCarlo);
  $('mc-cancel').addEventListener('click', () => {
    if (!runner.busy) return;
    runner.cancel();
    finish();
    $('mc-status').textContent = 'Cancelled.';
  });
  $('download-mc-csv').addEventListener('click', () => {
    if (state.montecarlo) download('pads-montecarlo.csv', 'text/csv', montecarloCsv(state.montecarlo.result));
  });
  $('download-mc-json').addEventListener('click', () => {
    if (state.montecarlo) download('pads-montecarlo.json', 'application/json', JSON.stringify(state.montecarlo.result, null, 2));
  });
}
