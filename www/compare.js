// @ts-check
// Compare trackers: the single-axis gimbal, a two-axis gimbal and fixed heads on the scenario
// (the numbers of `pads compare`), as a table and a chart, in its own worker.

import { download } from './charts-io.js';
import { ChartView } from './charts.js';
import { Cancelled, errorText, WorkerRunner } from './engine.js';
import { state } from './state.js';
import { $, axisColumns, csvText, fillTable, fmt } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').CompareResult} CompareResult */
/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */

const KIND_LABEL = /** @type {Record<string, string>} */ ({ single_gimbal: 'single-axis gimbal', two_axis: 'two-axis gimbal', fixed_head: 'fixed heads' });
const runner = new WorkerRunner('compare');
/** @type {ChartView} */
let chart;

async function runCompare() {
  const doc = state.lastValid;
  if (!doc) return;
  runner.cancel();
  const layout = chart.layout();
  const t0 = performance.now();
  $('compare-status').textContent = 'Comparing…';
  /** @type {CompareResult} */
  let r;
  try {
    r = await runner.call('compareTrackers', [doc]);
  } catch (e) {
    if (e instanceof Cancelled) return;
    state.compare = null;
    fillTable($('compare-rows'), []);
    $('compare-status').textContent = errorText(e);
    return;
  }
  state.compare = { result: r, doc: JSON.stringify(doc) };
  const axes = (/** @type {number[]} */ v, /** @type {number} */ d) => `${v.map((x) => fmt(x, d)).join(' / ')} ″`;
  fillTable($('compare-rows'), r.kinds.map((k) => [{ text: KIND_LABEL[k.kind] || k.kind, th: true },
    k.sightings_per_orbit, `${fmt(k.max_gap_deg, 2)}° (${fmt(k.max_gap_s / 60, 1)} min)`,
    axes(k.mean_sigma_arcsec, 2), axes(k.budget_total_arcsec, 2),
    { text: k.meets_goal.map((ok) => (ok ? 'pass' : 'fail')).join(' / '), cls: k.meets_goal.every(Boolean) ? 'pass' : 'fail' }]));
  $('compare-notes').textContent = [`goal ${fmt(r.goal_arcsec, 2)}″ per axis.`, ...r.notes, ...r.kinds.flatMap((k) => k.notes.map((n) => `${KIND_LABEL[k.kind]}: ${n}`))].join(' ');
  try {
    const d = await runner.call('chart', ['compare', doc, { width: layout.width, height: layout.height }]);
    await chart.drawSvg(d.svg, layout);
    chart.setSource({ runner, chart: 'compare', doc, spec: {}, layout: d.layout });
  } catch (e) {
    if (e instanceof Cancelled) return;
    chart.showError(e);
  }
  $('compare-status').textContent = `Compared in ${(performance.now() - t0).toFixed(0)} ms.`;
}

/** @param {CompareResult} r */
function compareCsv(r) {
  const head = ['kind', 'sightings_per_orbit', 'max_gap_deg', 'max_gap_s', ...axisColumns('mean_sigma_arcsec'), ...axisColumns('rms_sigma_arcsec'),
    ...axisColumns('max_pre_sigma_after_settle_arcsec'), ...axisColumns('final_bias_sigma_deg_per_h'), ...axisColumns('budget_total_arcsec'), ...axisColumns('meets_goal')];
  return csvText(head, r.kinds.map((k) => [k.kind, k.sightings_per_orbit, k.max_gap_deg, k.max_gap_s, ...k.mean_sigma_arcsec, ...k.rms_sigma_arcsec,
    ...k.max_pre_sigma_after_settle_arcsec, ...k.final_bias_sigma_deg_per_h, ...k.budget_total_arcsec, ...k.meets_goal]));
}

/** After every drawn revision: says so when the comparison is of an earlier scenario.
 * @param {Scenario} doc */
export function compareScenarioDrawn(doc) {
  if (state.compare && state.compare.doc !== JSON.stringify(doc)) {
    $('compare-status').textContent = 'Computed for an earlier version of the scenario: compare again to update.';
  }
}

export function initCompare() {
  chart = new ChartView('compare', 0.5);
  $('compare-run').addEventListener('click', runCompare);
  $('download-compare-csv').addEventListener('click', () => {
    if (state.compare) download('pads-compare-trackers.csv', 'text/csv', compareCsv(state.compare.result));
  });
  $('download-compare-json').addEventListener('click', () => {
    if (state.compare) download('pads-compare-trackers.json', 'application/json', JSON.stringify(state.compare.result, null, 2));
  });
}
