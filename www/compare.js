// @ts-check
// Compare trackers: the single-axis gimbal, a two-axis gimbal and fixed heads on the scenario
// (the numbers of `pads compare`: accuracy beside each kind's mass and power), as a table and a
// chart, in its own worker; with a pinned baseline, each kind's Δ against the baseline's same kind.

import { download } from './charts-io.js';
import { ChartView, tableDownloads } from './charts.js';
import { Cancelled, errorText, WorkerRunner } from './engine.js';
import { compareText } from './interpret.js';
import { baselinePin } from './pins.js';
import { state } from './state.js';
import { $, axisColumns, csvText, fillTable, fmt } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').CompareResult} CompareResult */
/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */

const KIND_LABEL = /** @type {Record<string, string>} */ ({ single_gimbal: 'single-axis gimbal', two_axis: 'two-axis gimbal', fixed_head: 'fixed heads' });
const runner = new WorkerRunner('compare');
/** @type {ChartView} */
let chart;
/** The baseline's comparison, by the baseline document's text (computed once per baseline).
 * @type {{doc: string, name: string, result: CompareResult} | null} */
let baselineCompare = null;

/** The pinned baseline's comparison (null: none pinned, or it failed). @returns {Promise<{name: string, result: CompareResult} | null>} */
async function baselineResult() {
  const pin = baselinePin();
  if (!pin) return null;
  const text = JSON.stringify(pin.scenario);
  if (!baselineCompare || baselineCompare.doc !== text) {
    baselineCompare = { doc: text, name: pin.name, result: await runner.call('compareTrackers', [pin.scenario]) };
  }
  return { name: pin.name, result: baselineCompare.result };
}

/** A difference with its sign (+ when it rounds above zero). */
const signed = (/** @type {number} */ x, /** @type {number} */ d) => (Number(x.toFixed(d)) > 0 ? `+${fmt(x, d)}` : fmt(x, d));

async function runCompare() {
  const doc = state.lastValid;
  if (!doc) return;
  runner.cancel();
  const layout = chart.layout();
  const t0 = performance.now();
  $('compare-status').textContent = 'Comparing…';
  /** @type {CompareResult} */
  let r;
  /** @type {{name: string, result: CompareResult} | null} */
  let base = null;
  try {
    r = await runner.call('compareTrackers', [doc]);
    base = await baselineResult();
  } catch (e) {
    if (e instanceof Cancelled) return;
    state.compare = null;
    tableDownloads(COMPARE_DOWNLOADS, false);
    fillTable($('compare-rows'), []);
    $('compare-status').textContent = errorText(e);
    return;
  }
  state.compare = { result: r, doc: JSON.stringify(doc), baseline: base };
  tableDownloads(COMPARE_DOWNLOADS, true);
  const axes = (/** @type {number[]} */ v, /** @type {number} */ d) => `${v.map((x) => fmt(x, d)).join(' / ')} ″`;
  const frontier = (/** @type {CompareResult['kinds'][number]} */ k) => [k.on_mass_frontier ? 'mass' : '', k.on_power_frontier ? 'power' : ''].filter(Boolean).join(', ') || '—';
  $('compare-delta-head').hidden = !base;
  $('compare-delta-head').textContent = base ? `Δ budget vs baseline “${base.name}”` : '';
  fillTable($('compare-rows'), r.kinds.map((k) => {
    const b = base?.result.kinds.find((x) => x.kind === k.kind);
    const delta = b ? `${k.budget_total_arcsec.map((x, i) => signed(x - b.budget_total_arcsec[i], 2)).join(' / ')} ″, ${signed(k.hardware.mass_kg - b.hardware.mass_kg, 1)} kg` : null;
    return [{ text: KIND_LABEL[k.kind] || k.kind, th: true },
      k.sightings_per_orbit, `${fmt(k.max_gap_deg, 2)}° (${fmt(k.max_gap_s / 60, 1)} min)`,
      axes(k.mean_sigma_arcsec, 2), axes(k.budget_total_arcsec, 2),
      { text: k.meets_goal.map((ok) => (ok ? 'pass' : 'fail')).join(' / '), cls: k.meets_goal.every(Boolean) ? 'pass' : 'fail' },
      `${fmt(k.hardware.mass_kg, 1)} kg`, `${fmt(k.hardware.power_w, 0)} W`, frontier(k),
      ...(delta === null ? (base ? ['—'] : []) : [delta])];
  }));
  $('interpret-compare').textContent = compareText(r);
  $('compare-notes').textContent = [`goal ${fmt(r.goal_arcsec, 2)}″ per axis.`,
    'Mass and power: the scenario\'s hardware section (report Table 2-1 for the single gimbal); "frontier": no other kind is both lighter (or uses less power) and more accurate (RSS of the mean σ).',
    ...r.notes, ...r.kinds.flatMap((k) => k.notes.map((n) => `${KIND_LABEL[k.kind]}: ${n}`))].join(' ');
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

/** The table as CSV (with the baseline's Δ columns when a baseline was compared).
 * @param {CompareResult} r @param {CompareResult | null} base */
function compareCsv(r, base) {
  const head = ['kind', 'sightings_per_orbit', 'max_gap_deg', 'max_gap_s', ...axisColumns('mean_sigma_arcsec'), ...axisColumns('rms_sigma_arcsec'),
    ...axisColumns('max_pre_sigma_after_settle_arcsec'), ...axisColumns('final_bias_sigma_deg_per_h'), ...axisColumns('budget_total_arcsec'), ...axisColumns('meets_goal'),
    'mass_kg', 'power_w', 'volume_l', 'on_mass_frontier', 'on_power_frontier',
    ...(base ? [...axisColumns('delta_budget_total_arcsec'), 'delta_mass_kg', 'delta_power_w'] : [])];
  return csvText(head, r.kinds.map((k) => {
    const b = base?.kinds.find((x) => x.kind === k.kind);
    return [k.kind, k.sightings_per_orbit, k.max_gap_deg, k.max_gap_s, ...k.mean_sigma_arcsec, ...k.rms_sigma_arcsec,
      ...k.max_pre_sigma_after_settle_arcsec, ...k.final_bias_sigma_deg_per_h, ...k.budget_total_arcsec, ...k.meets_goal,
      k.hardware.mass_kg, k.hardware.power_w, k.hardware.volume_l, k.on_mass_frontier, k.on_power_frontier,
      ...(base ? (b ? [...k.budget_total_arcsec.map((x, i) => x - b.budget_total_arcsec[i]), k.hardware.mass_kg - b.hardware.mass_kg, k.hardware.power_w - b.hardware.power_w] : ['', '', '', '', '']) : [])];
  }));
}

/** After every drawn revision: says so when the comparison is of an earlier scenario.
 * @param {Scenario} doc */
export function compareScenarioDrawn(doc) {
  if (state.compare && state.compare.doc !== JSON.stringify(doc)) {
    $('compare-status').textContent = 'Computed for an earlier version of the scenario: compare again to update.';
  } else if (state.compare && (baselinePin()?.name ?? null) !== (state.compare.baseline?.name ?? null)) {
    $('compare-status').textContent = 'Computed against another baseline: compare again to update.';
  }
}

const COMPARE_DOWNLOADS = ['download-compare-csv', 'download-compare-json'];

export function initCompare() {
  tableDownloads(COMPARE_DOWNLOADS, false);
  chart = new ChartView('compare', 0.5);
  $('compare-run').addEventListener('click', runCompare);
  $('download-compare-csv').addEventListener('click', () => {
    if (state.compare) download('pads-compare-trackers.csv', 'text/csv', compareCsv(state.compare.result, state.compare.baseline?.result ?? null));
  });
  $('download-compare-json').addEventListener('click', () => {
    if (state.compare) {
      const base = state.compare.baseline;
      download('pads-compare-trackers.json', 'application/json', JSON.stringify(base ? { ...state.compare.result, baseline: { name: base.name, ...base.result } } : state.compare.result, null, 2));
    }
  });
}
