// @ts-check
// Calibration on the page: the scenario's `calibration` section (priors, stabilities and the
// manoeuvre list) edited as ordinary `[data-path]` controls, and the 18-state in-flight
// calibration filter run in its own worker (`Pads.calibration`, the JSON of
// `pads calibration --format json`): the observability of the calibration states (σ ratios),
// the information rank and the null directions, the attitude error by source with the
// calibration terms' share, the budget rows the filter feeds, and the σ(t) chart of the
// calibration states. A scenario without the section is analysed with the default one (as
// the CLI does). The run follows every drawn revision while the section is near the viewport
// (latest wins in its worker lane); Cancel stops it.

import { download, csvCell } from './charts-io.js';
import { ChartView } from './charts.js';
import { afterWriteControls, decorateControl, readControl } from './controls.js';
import { getPath } from './doc-paths.js';
import { Cancelled, errorText, isOvertaken, WorkerRunner } from './engine.js';
import { state } from './state.js';
import { $, fillTable, fmt } from './tables.js';
import { submit } from './views.js';

/** @typedef {import('./pkg/pads_web.js').RuleDoc} RuleDoc */
/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').CalibrationResult} CalibrationResult */
/** @typedef {import('./pkg/pads_web.js').CalibrationBudget} CalibrationBudget */

/** Samples of the σ(t) history asked for (the CLI's default `--history-points`). */
export const HISTORY_POINTS = 1000;

/** The manoeuvre fields the editor shows: field, label, kind. */
const MANEUVER_FIELDS = /** @type {[string, string, string][]} */ ([
  ['axis', 'axis', 'enum'],
  ['start_s', 'start', 'number'],
  ['rate_deg_per_s', 'rate', 'number'],
  ['turns', 'turns', 'number'],
]);

/** The attitude error's sources (CalibrationResult.contributions): key, label, calibration term. */
const SOURCES = /** @type {[string, string, boolean][]} */ ([
  ['initial_uncertainty_arcsec', 'initial uncertainty', false],
  ['tracker_noise_arcsec', 'tracker noise', false],
  ['gyro_angle_random_walk_arcsec', 'gyro angle random walk', false],
  ['gyro_rate_random_walk_arcsec', 'gyro rate random walk', false],
  ['gyro_scale_factor_arcsec', 'gyro scale factors', true],
  ['gyro_misalignment_arcsec', 'gyro misalignments', true],
  ['tracker_misalignment_arcsec', 'tracker misalignment', true],
]);

const runner = new WorkerRunner('calibration');
/** @type {Map<string, RuleDoc>} */
let rules = new Map();
/** @type {ChartView} */
let chart;
let shownManeuvers = -1;
let timer = 0;
let seq = 0;
let nearViewport = false;
/** the document text of the result shown (or being computed) */
let wanted = '';
/** @type {{result: CalibrationResult, budget: CalibrationBudget, doc: string} | null} */
let shown = null;

/** The manoeuvres of the document as edited. */
const docManeuvers = () => /** @type {Record<string, unknown>[] | undefined} */ (getPath(state.scenario, 'calibration.maneuvers'));

/** Makes `calibration.maneuvers` an array (of objects). */
function ensureManeuvers() {
  const doc = /** @type {Record<string, any>} */ (state.scenario);
  doc.calibration = doc.calibration && typeof doc.calibration === 'object' ? doc.calibration : {};
  if (!Array.isArray(doc.calibration.maneuvers)) doc.calibration.maneuvers = [];
  const list = doc.calibration.maneuvers;
  for (let k = 0; k < list.length; k++) if (list[k] == null || typeof list[k] !== 'object') list[k] = {};
  return /** @type {Record<string, unknown>[]} */ (list);
}

/** One input of manoeuvre `i`. @param {number} i @param {string} field @param {string} label @param {string} kind */
function maneuverField(i, field, label, kind) {
  const id = `cal-m${i}-${field.replace(/_/g, '-')}`;
  const wrap = document.createElement('div');
  wrap.className = 'field';
  const l = document.createElement('label');
  l.htmlFor = id;
  l.textContent = label;
  const input = /** @type {HTMLInputElement} */ (document.createElement(kind === 'enum' ? 'select' : 'input'));
  if (kind === 'enum') {
    for (const a of ['roll', 'pitch', 'yaw']) {
      const o = document.createElement('option');
      o.value = a;
      o.textContent = a;
      input.appendChild(o);
    }
  }
  input.id = id;
  input.dataset.path = `calibration.maneuvers.${i}.${field}`;
  input.dataset.kind = kind;
  input.dataset.rule = `calibration.maneuvers[].${field}`;
  input.dataset.label = `Manoeuvre ${i + 1} ${label}`;
  wrap.append(l, input);
  return wrap;
}

/** Rebuilds the manoeuvre editor when the number of manoeuvres changed; shows the values. */
function renderManeuvers() {
  const list = docManeuvers();
  const count = Array.isArray(list) ? list.length : 0;
  if (count !== shownManeuvers) {
    shownManeuvers = count;
    const box = $('cal-maneuvers');
    box.textContent = '';
    for (let i = 0; i < count; i++) {
      const f = document.createElement('fieldset');
      f.className = 'maneuver';
      f.dataset.testid = 'cal-maneuver';
      const legend = document.createElement('legend');
      legend.textContent = `Manoeuvre ${i + 1}`;
      f.appendChild(legend);
      const fields = MANEUVER_FIELDS.map(([field, label, kind]) => maneuverField(i, field, label, kind));
      f.append(...fields);
      const remove = document.createElement('button');
      remove.type = 'button';
      remove.textContent = `Remove manoeuvre ${i + 1}`;
      remove.dataset.testid = 'cal-maneuver-remove';
      remove.addEventListener('click', () => {
        ensureManeuvers().splice(i, 1);
        renderManeuvers();
        submit();
      });
      f.appendChild(remove);
      box.appendChild(f);
      for (const w of fields) {
        const el = /** @type {HTMLInputElement} */ (w.querySelector('[data-path]'));
        decorateControl(el, rules.get(/** @type {string} */ (el.dataset.rule)));
      }
    }
  }
  for (const el of /** @type {HTMLInputElement[]} */ ([...$('cal-maneuvers').querySelectorAll('[data-path]')])) {
    const v = getPath(state.scenario, /** @type {string} */ (el.dataset.path));
    el.value = v === undefined || v === null ? (el.tagName === 'SELECT' ? 'roll' : '') : String(v);
  }
  $('cal-maneuvers-note').textContent = count
    ? `${count} manoeuvre${count > 1 ? 's' : ''} in time order, not overlapping, each ending within the run (filter duration); a negative rate turns the other way.`
    : 'No manoeuvre: the sightings alone (at the constant orbit rate) calibrate what they can.';
}

/** A new manoeuvre after the last one (10 min later) or at 1 h: one turn about roll at 0.5°/s. */
function addManeuver() {
  const list = ensureManeuvers();
  const last = list[list.length - 1];
  let start = 3600;
  if (last && typeof last.start_s === 'number' && typeof last.rate_deg_per_s === 'number' && last.rate_deg_per_s !== 0) {
    const turns = typeof last.turns === 'number' ? last.turns : 1;
    start = Math.ceil(last.start_s + (360 * turns) / Math.abs(last.rate_deg_per_s) + 600);
  }
  list.push({ start_s: start, axis: 'roll', rate_deg_per_s: 0.5, turns: 1 });
  renderManeuvers();
  submit();
}

/** σ per axis with `d` decimals. @param {number[]} v @param {number} d */
const axes = (v, d) => v.map((x) => fmt(x, d));

/** Share of the attitude error variance per axis from the calibration terms, %.
 * @param {CalibrationResult} r */
export function calibrationShare(r) {
  const c = /** @type {Record<string, number[]>} */ (/** @type {unknown} */ (r.contributions));
  return [0, 1, 2].map((a) => {
    const cal = SOURCES.filter(([, , isCal]) => isCal).reduce((s, [k]) => s + c[k][a] ** 2, 0);
    const total = c.total_rms_arcsec[a] ** 2;
    return total > 0 ? (100 * cal) / total : 0;
  });
}

/** @param {CalibrationResult} r @param {CalibrationBudget} b */
function render(r, b) {
  fillTable($('cal-states'), r.states.map((s) => [{ text: s.state, th: true }, s.unit, fmt(s.prior_sigma, 3),
    fmt(s.open_loop_sigma, 3), fmt(s.final_sigma, 3), fmt(s.sigma_ratio, 3), fmt(s.best_sigma_ratio, 3),
    { text: s.observable ? 'yes' : 'no', cls: s.observable ? 'pass' : 'fail' }]));
  const i = r.information;
  $('cal-rank').textContent = `${i.rank} of 18`;
  $('cal-unobservable').textContent = String(i.unobservable_directions);
  $('cal-updates').textContent = `${r.updates} (${r.skipped_sightings.length} skipped inside manoeuvres)`;
  const share = calibrationShare(r);
  $('cal-share').textContent = share.map((x) => `${fmt(x, 1)} %`).join(' / ');
  fillTable($('cal-nulls'), i.null_checks.map((n) => [{ text: n.direction, th: true }, n.relative_residual.toExponential(2),
    { text: n.relative_residual < 1e-9 ? 'null (unobservable)' : 'observed', cls: n.relative_residual < 1e-9 ? 'fail' : 'pass' }]));
  const c = /** @type {Record<string, number[]>} */ (/** @type {unknown} */ (r.contributions));
  fillTable($('cal-contributions'), [
    ...SOURCES.map(([k, label, isCal]) => ({ cls: isCal ? 'calibration-term' : '', cells: [{ text: label, th: true }, ...axes(c[k], 3), isCal ? 'calibration' : ''] })),
    { cls: 'total', cells: [{ text: 'total (RSS)', th: true }, ...axes(c.total_rms_arcsec, 3), ''] },
    { cls: 'subtotal', cells: [{ text: 'calibration share of the variance', th: true }, ...share.map((x) => `${fmt(x, 1)} %`), ''] },
  ]);
  fillTable($('cal-budget'), [
    ...b.rows.map((row) => [{ text: row.name, th: true, note: row.note }, ...axes(row.sigma_arcsec, 3), row.source]),
    { cls: 'total', cells: [{ text: 'budget total (RSS)', th: true }, ...axes(b.total_arcsec, 3), ''] },
    { cls: 'goal', cells: [{ text: `goal ${fmt(b.goal_arcsec, 2)}″`, th: true },
      ...b.meets_goal.map((ok) => ({ text: ok ? 'pass' : 'fail', cls: ok ? 'pass' : 'fail' })), ''] },
  ]);
  $('cal-notes').textContent = r.notes.join(' ');
}

function finish() {
  clearInterval(timer);
  $('cal-cancel').disabled = true;
  $('cal-progress').value = shown ? 1 : 0;
}

/** Runs the calibration of `doc` (a valid document) unless its result is shown or coming.
 * @param {Scenario} doc @param {boolean} [force] */
async function compute(doc, force = false) {
  const docText = JSON.stringify(doc);
  if (!force && docText === wanted) return;
  wanted = docText;
  const my = ++seq;
  const t0 = performance.now();
  const running = () => `Computing the 18-state calibration filter: ${((performance.now() - t0) / 1000).toFixed(1)} s…`;
  clearInterval(timer);
  $('cal-status').textContent = running();
  timer = window.setInterval(() => { $('cal-status').textContent = running(); }, 250);
  $('cal-cancel').disabled = false;
  $('cal-progress').removeAttribute('value');
  const opts = { lane: 'calibration', seq: my };
  try {
    /** @type {CalibrationResult} */
    const result = await runner.call('calibration', [doc, HISTORY_POINTS], {
      ...opts,
      onProgress: (done, total) => { if (done > 0) $('cal-progress').value = done / total; },
    });
    /** @type {CalibrationBudget} */
    const budget = await runner.call('calibrationBudget', [doc], opts);
    const layout = chart.layout();
    const svg = await runner.call('calibrationChartSvg', [result, layout.width, layout.height], opts);
    if (my !== seq) return;
    shown = { result, budget, doc: docText };
    render(result, budget);
    await chart.drawSvg(svg, layout);
    finish();
    for (const b of /** @type {HTMLButtonElement[]} */ ([...$('calibration').querySelectorAll('[data-cal-download]')])) b.disabled = false;
    $('cal-stale').hidden = docText === JSON.stringify(state.lastValid);
    $('cal-status').textContent = `${result.updates} updates, ${result.config.maneuvers.length} manoeuvre(s), in ${((performance.now() - t0) / 1000).toFixed(1)} s (the numbers of pads calibration).`;
    $('calibration').dataset.doc = docText;
  } catch (e) {
    if (my !== seq || isOvertaken(e)) return;
    finish();
    wanted = '';
    $('cal-status').textContent = errorText(e);
    chart.showError(e);
  }
}

/** After every drawn revision: recomputes (when near the viewport) or marks the result stale.
 * @param {Scenario} doc */
export function calibrationScenarioDrawn(doc) {
  const docText = JSON.stringify(doc);
  $('cal-stale').hidden = !shown || shown.doc === docText;
  if (nearViewport) compute(doc);
}

/** The tables as CSV rows. @param {CalibrationResult} r @param {CalibrationBudget} b @param {string} which */
function tableCsv(r, b, which) {
  const lines = /** @type {unknown[][]} */ ([]);
  if (which === 'states') {
    lines.push(['state', 'group', 'unit', 'prior_sigma', 'open_loop_sigma', 'final_sigma', 'sigma_ratio', 'best_sigma_ratio', 'best_ratio_t_s', 'observable']);
    for (const s of r.states) lines.push([s.state, s.group, s.unit, s.prior_sigma, s.open_loop_sigma, s.final_sigma, s.sigma_ratio, s.best_sigma_ratio, s.best_ratio_t_s, s.observable]);
    lines.push([]);
    lines.push(['information_rank', r.information.rank, 'unobservable_directions', r.information.unobservable_directions]);
    lines.push(['null_direction', 'relative_residual']);
    for (const n of r.information.null_checks) lines.push([n.direction, n.relative_residual]);
  } else if (which === 'contributions') {
    const c = /** @type {Record<string, number[]>} */ (/** @type {unknown} */ (r.contributions));
    lines.push(['source', 'roll_arcsec', 'pitch_arcsec', 'yaw_arcsec', 'calibration_term']);
    for (const [k, label, isCal] of SOURCES) lines.push([label, ...c[k], isCal]);
    lines.push(['total (RSS)', ...c.total_rms_arcsec, '']);
    lines.push(['calibration share of the variance, %', ...calibrationShare(r), '']);
  } else {
    lines.push(['row', 'group', 'roll_arcsec', 'pitch_arcsec', 'yaw_arcsec', 'source', 'note']);
    for (const row of b.rows) lines.push([row.name, row.group, ...row.sigma_arcsec, row.source, row.note ?? '']);
    lines.push(['budget total (RSS)', '', ...b.total_arcsec, '', '']);
    lines.push(['goal', '', b.goal_arcsec, b.goal_arcsec, b.goal_arcsec, '', b.meets_goal.map((ok) => (ok ? 'pass' : 'fail')).join(' ')]);
  }
  return lines.map((l) => l.map(csvCell).join(',')).join('\n') + '\n';
}

/** The JSON of a table. @param {CalibrationResult} r @param {CalibrationBudget} b @param {string} which */
function tableJson(r, b, which) {
  const v = which === 'states' ? { states: r.states, information: r.information }
    : which === 'contributions' ? { contributions: r.contributions, calibration_share_percent: calibrationShare(r) }
      : which === 'budget' ? b : r;
  return JSON.stringify(v, null, 2);
}

/** Wires the section. @param {Map<string, RuleDoc>} fieldRules */
export function initCalibration(fieldRules) {
  rules = fieldRules;
  chart = new ChartView('calibration', 0.8);
  const form = $('calibration-controls');
  form.addEventListener('input', (/** @type {Event} */ ev) => {
    const el = /** @type {HTMLInputElement} */ (ev.target);
    if (!el.dataset.path) return;
    if (el.dataset.path.startsWith('calibration.maneuvers.')) ensureManeuvers();
    readControl(el);
    if (el.dataset.path.startsWith('calibration.maneuvers.')) ensureManeuvers();
    submit();
  });
  form.addEventListener('submit', (/** @type {Event} */ ev) => ev.preventDefault());
  $('cal-maneuver-add').addEventListener('click', addManeuver);
  $('cal-run').addEventListener('click', () => { if (state.lastValid) compute(state.lastValid, true); });
  $('cal-cancel').addEventListener('click', () => {
    if (!runner.busy) return;
    runner.cancel();
    seq++;
    wanted = '';
    finish();
    $('cal-status').textContent = 'Cancelled.';
  });
  for (const b of /** @type {HTMLButtonElement[]} */ ([...$('calibration').querySelectorAll('[data-cal-download]')])) {
    b.disabled = true;
    b.addEventListener('click', async () => {
      if (!shown) return;
      const [which, format] = /** @type {string} */ (b.dataset.calDownload).split(':');
      const { result: r, budget } = shown;
      if (format === 'csv') download(`pads-calibration-${which}.csv`, 'text/csv', tableCsv(r, budget, which));
      else if (format === 'json') download(`pads-calibration-${which}.json`, 'application/json', tableJson(r, budget, which));
    });
  }
  afterWriteControls.push(renderManeuvers);
  renderManeuvers();
  new IntersectionObserver((entries) => {
    nearViewport = entries.some((e) => e.isIntersecting);
    if (nearViewport && state.lastValid && state.renderedRevision === state.revision) compute(state.lastValid);
  }, { rootMargin: '400px' }).observe($('calibration'));
}

window.padsCalibration = {
  /** The result on screen and its document, or null. */
  shown: () => shown,
  /** Whether a run is outstanding. */
  busy: () => runner.busy,
  Cancelled,
};
