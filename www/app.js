// The pads page: controls ↔ scenario document ↔ the wasm engine ↔ views.
//
// The scenario document is the single state. Each control edits one path of it (an empty
// input removes the field, so the engine's default applies), every change validates and
// recomputes, and the document is kept in the URL (#s=…) and in localStorage together with the
// last valid document, whose results stay on screen while an input is invalid. Every number
// shown comes from the engine; this file only moves values and draws tables.

import init, * as pads from './pkg/pads_web.js';
import { initEncoder } from './encoder.js';
import { chartView, csvCell, download, downloadChart } from './charts-io.js';
import { deletePath, getPath, setPath } from './doc-paths.js';

const $ = (id) => document.getElementById(id);
const STORAGE_KEY = 'pads.scenario.v1';
// The user catalog (CSV text and name) is kept under its own key when it is at most this many
// characters (localStorage holds about 5 M characters per site); a larger one is used for the
// session only, and the page says so.
const CATALOG_KEY = 'pads.userCatalog.v1';
const CATALOG_STORE_MAX_CHARS = 4 * 1024 * 1024;
const CHARTS = {
  sky: { fn: (s, w, h) => engine.skyMapSvg(s, w, h), aspect: 0.52 },
  gaps: { fn: (s, w, h) => engine.gapChartSvg(s, w, h), aspect: 0.55 },
  attitude: { fn: (s, w, h) => engine.attitudeHistorySvg(s, w, h), aspect: 0.55 },
  gyro: { fn: (s, w, h) => engine.gyroCurveSvg(s, w, h), aspect: 0.42 },
};

const state = {
  scenario: {},      // the document being edited (may be invalid)
  lastValid: null,   // the last document that validated (its results are on screen)
  availability: null,
  svgs: {},          // chart name → SVG text on screen
  timings: [],       // recompute durations, ms
  userCatalog: null, // {name, text, info, stored} of the loaded user catalog
  montecarlo: null,  // the last Monte-Carlo result on screen
};
const { showSvg, showNote } = chartView(state.svgs);
let limits = null;
/** The engine (a `Pads` instance: its catalogs, user catalog and result cache). */
let engine = null;
let rules = new Map();
let presets = [];

// ---------- document paths ----------




// ---------- controls ----------

const controls = () => [...document.querySelectorAll('[data-path]')];

/** Text of an input → the JSON value it stands for (a number when it parses, else the text
 *  itself, which the engine then reports as a wrong type), or undefined when empty. */
function parseNumberText(text) {
  const t = text.trim();
  if (t === '') return undefined;
  const n = Number(t);
  return Number.isFinite(n) ? n : t;
}

function formatNumber(v) {
  return v === undefined || v === null ? '' : String(v);
}

function readControl(el) {
  const path = el.dataset.path;
  const kind = el.dataset.kind;
  const doc = state.scenario;
  if (kind === 'symmetric') {
    const g = parseNumberText(el.value);
    if (g === undefined) {
      deletePath(doc, 'tracker.gimbal_min_deg');
      deletePath(doc, 'tracker.gimbal_max_deg');
    } else {
      setPath(doc, 'tracker.gimbal_min_deg', typeof g === 'number' ? -g : g);
      setPath(doc, 'tracker.gimbal_max_deg', g);
    }
    return;
  }
  if (kind === 'triple') {
    const parts = el.value.split(',').map((p) => p.trim()).filter((p) => p !== '');
    if (parts.length === 0) deletePath(doc, path);
    else {
      const vals = parts.map(parseNumberText);
      setPath(doc, path, vals.length === 1 ? [vals[0], vals[0], vals[0]] : vals);
    }
    return;
  }
  let v;
  if (kind === 'number') v = parseNumberText(el.value);
  else v = el.value === '' ? undefined : el.value;
  if (v === undefined) deletePath(doc, path);
  else setPath(doc, path, v);
  // Mutually exclusive fields: a choice clears its alternative.
  if (path === 'orbit.preset' && v !== undefined) {
    deletePath(doc, 'orbit.altitude_km');
    deletePath(doc, 'orbit.radius_km');
  }
  if ((path === 'orbit.altitude_km' || path === 'orbit.radius_km') && v !== undefined) {
    deletePath(doc, 'orbit.preset');
  }
  if (path === 'tracker.boresight' && v !== undefined) deletePath(doc, 'tracker.boresight_deg');
  // The gyro: a preset, or one way of giving each noise term.
  const GYRO_ALTERNATIVES = {
    'gyro.sigma_v_arcsec_per_sqrt_s': ['gyro.arw_deg_per_sqrt_h'],
    'gyro.arw_deg_per_sqrt_h': ['gyro.sigma_v_arcsec_per_sqrt_s'],
    'gyro.sigma_u_arcsec_per_s3_2': ['gyro.rrw_deg_per_h3_2', 'gyro.bias_stability_deg_per_h'],
    'gyro.rrw_deg_per_h3_2': ['gyro.sigma_u_arcsec_per_s3_2', 'gyro.bias_stability_deg_per_h'],
    'gyro.bias_stability_deg_per_h': ['gyro.sigma_u_arcsec_per_s3_2', 'gyro.rrw_deg_per_h3_2'],
  };
  if (v !== undefined && path === 'gyro.preset') {
    for (const p of Object.keys(GYRO_ALTERNATIVES)) deletePath(doc, p);
  }
  if (v !== undefined && GYRO_ALTERNATIVES[path]) {
    deletePath(doc, 'gyro.preset');
    for (const p of GYRO_ALTERNATIVES[path]) deletePath(doc, p);
  }
  if (path === 'tracker.boresight_deg' && v !== undefined) deletePath(doc, 'tracker.boresight');
}

function writeControls() {
  const doc = state.scenario;
  for (const el of controls()) {
    const path = el.dataset.path;
    const kind = el.dataset.kind;
    if (kind === 'symmetric') {
      const lo = getPath(doc, 'tracker.gimbal_min_deg');
      const hi = getPath(doc, 'tracker.gimbal_max_deg');
      el.value = typeof hi === 'number' && lo === -hi ? String(hi) : '';
    } else if (kind === 'triple') {
      const v = getPath(doc, path);
      el.value = Array.isArray(v)
        ? (v.length === 3 && v.every((x) => x === v[0]) ? String(v[0]) : v.join(', '))
        : '';
    } else if (kind === 'number' || kind === 'text') {
      el.value = formatNumber(getPath(doc, path));
    } else {
      const v = getPath(doc, path);
      el.value = v === undefined ? '' : v;
    }
  }
  $('boresight-deg').disabled = getPath(doc, 'tracker.boresight') !== undefined;
  $('orbit-altitude').disabled = getPath(doc, 'orbit.preset') !== undefined;
  const dateMode = doc.epoch_utc !== undefined;
  $('time-mode').value = dateMode ? 'date' : 'sun';
  for (const el of document.querySelectorAll('[data-when]')) {
    el.hidden = el.dataset.when !== (dateMode ? 'date' : 'sun');
  }
  const sl = doc.sun_longitude_deg;
  $('season').value = [0, 90, 180, 270].includes(sl) ? String(sl) : (sl === undefined ? '0' : '');
  showCatalogState();
}

/** The catalog the analyses use, and the user catalog's controls. */
function showCatalogState() {
  const u = state.userCatalog;
  const opt = $('catalog-user-option');
  opt.disabled = !u;
  opt.textContent = u ? `user: ${u.info.name} (${u.info.star_count} stars)` : 'user catalog (load a CSV file)';
  $('user-catalog-clear').disabled = !u;
  const c = state.scenario.catalog;
  const shipped = { hipparcos: 'the shipped Hipparcos extract', seed1974: 'the shipped 1974 list' };
  let text;
  if (c === 'user') {
    text = u
      ? `Active: your catalog “${u.info.name}”, ${u.info.star_count} stars (${u.info.magnitude_system} magnitudes)`
        + (u.stored ? ', kept in this browser.' : '; too large to keep in this browser: load it again after a reload.')
      : 'Active: a user catalog, but none is loaded: load its CSV file, or choose a shipped catalog.';
  } else {
    text = `Active: ${shipped[c] || 'the catalog of the fidelity (Hipparcos; the 1974 list in 1974 mode)'}.`
      + (u ? ` Your catalog “${u.info.name}” is loaded: choose “user” to use it.` : '');
  }
  $('catalog-active').textContent = text;
  $('export-note').textContent = c === 'user'
    ? 'The exported scenario says "catalog": "user": keep your catalog\'s CSV file with it.'
    : '';
}

/** Units, ranges and defaults from the engine's rules, next to each control. */
function decorateControls() {
  for (const el of controls()) {
    const rule = rules.get(el.dataset.rule || el.dataset.path);
    const field = el.closest('.field');
    if (el.tagName === 'INPUT' && el.dataset.kind !== 'text') {
      el.type = 'text';
      el.inputMode = 'decimal';
    }
    if (!rule) continue;
    const hint = document.createElement('p');
    hint.className = 'hint';
    hint.id = `${el.id}-rule`;
    hint.textContent = el.dataset.kind === 'symmetric'
      ? `0 < G ≤ 180 ${rule.unit}`
      : `${rule.allowed}; default ${rule.default}`;
    field.appendChild(hint);
    const unit = document.createElement('span');
    unit.className = 'unit';
    unit.textContent = rule.unit;
    el.after(unit);
    if (el.dataset.kind !== 'symmetric') el.placeholder = rule.default;
    el.title = rule.description;
  }
  for (const el of controls()) {
    const err = document.createElement('p');
    err.className = 'error';
    err.id = `${el.id}-error`;
    err.setAttribute('role', 'alert');
    err.dataset.testid = `error-${el.id}`;
    el.closest('.field').appendChild(err);
    const ids = [`${el.id}-rule`, err.id].filter((id) => $(id));
    el.setAttribute('aria-describedby', ids.join(' '));
  }
}

function showErrors(errors) {
  for (const el of controls()) {
    el.removeAttribute('aria-invalid');
    $(`${el.id}-error`).textContent = '';
  }
  const unplaced = [];
  for (const e of errors) {
    const msg = `${e.field} = ${e.value}: ${e.reason} (allowed: ${e.allowed})`;
    // The control editing this field (array elements belong to the array's control).
    const field = e.field.replace(/\[\d+\]$/, '');
    const el = controls().find((c) => c.dataset.path === field && c.dataset.kind !== 'symmetric')
      || controls().find((c) => field.startsWith(`${c.dataset.path}.`));
    if (el && !el.disabled && !el.closest('[hidden]')) {
      el.setAttribute('aria-invalid', 'true');
      const box = $(`${el.id}-error`);
      box.textContent = box.textContent ? `${box.textContent}\n${msg}` : msg;
      if (field.startsWith('tracker.gimbal_')) {
        const g = $('gimbal-freedom');
        g.setAttribute('aria-invalid', 'true');
        $('gimbal-freedom-error').textContent = msg;
      }
    } else {
      unplaced.push(msg);
    }
  }
  $('other-errors').textContent = unplaced.join('\n');
}

// ---------- persistence ----------

function encodeDoc(doc) {
  return encodeURIComponent(JSON.stringify(doc));
}

/** Keeps the document: the URL at once (a reload reads it), localStorage when the browser is
 *  idle after the update has been drawn (at most 1 s later), and in any case before the page is
 *  hidden or left — `pagehide` and `visibilitychange` flush it. */
let storeHandle = 0;
function save() {
  const hash = `#s=${encodeDoc(state.scenario)}`;
  if (location.hash !== hash) history.replaceState(null, '', hash);
  if (!storeHandle) {
    storeHandle = window.requestIdleCallback
      ? requestIdleCallback(store, { timeout: 1000 })
      : setTimeout(store, 100);
  }
}

function store() {
  if (storeHandle) (window.cancelIdleCallback || clearTimeout)(storeHandle);
  storeHandle = 0;
  try {
    localStorage.setItem(STORAGE_KEY, JSON.stringify({
      scenario: state.scenario, lastValid: state.lastValid,
    }));
  } catch (_) { /* storage full or disabled: the URL still holds the state */ }
  document.body.dataset.stored = document.body.dataset.recomputes || '0';
}

function flushStore() {
  if (storeHandle) store();
}

function restore() {
  let stored = null;
  try {
    const text = localStorage.getItem(STORAGE_KEY) || 'null';
    pads.checkScenarioText(text);
    stored = JSON.parse(text);
  } catch (_) { stored = null; }
  const m = location.hash.match(/^#s=(.*)$/);
  if (m) {
    try {
      const text = decodeURIComponent(m[1]);
      // The same size and nesting limits as an imported file, before parsing.
      pads.checkScenarioText(text);
      const doc = JSON.parse(text);
      if (doc === null || typeof doc !== 'object' || Array.isArray(doc)) throw new Error('not a JSON object');
      // The stored last-valid result belongs to this link only if it was saved with it.
      const sameDoc = stored && JSON.stringify(stored.scenario) === JSON.stringify(doc);
      return { scenario: doc, lastValid: sameDoc ? stored.lastValid : null };
    } catch (e) {
      $('import-error').textContent = `The scenario in the link cannot be read (${errorText(e)}); showing the saved or default scenario.`;
    }
  }
  if (stored && stored.scenario && typeof stored.scenario === 'object') return stored;
  return { scenario: null, lastValid: null };
}

// ---------- views ----------

const fmt = (v, d) => (typeof v === 'number' ? v.toFixed(d) : '—');

function chartSize(name) {
  const box = $(`chart-${name}`);
  const w = Math.max(320, Math.min(1600, Math.round(box.clientWidth / 10) * 10 || 800));
  return [w, Math.round(w * CHARTS[name].aspect)];
}



/** Fills a tbody with rows, reusing the row and cell elements already there (a recompute
 *  changes texts, rarely the table's shape). A row is an array of cells or {cls, cells}; a cell
 *  is a value (the text of a <td>) or {text, th, cls, note, colspan}. Text only: no value
 *  reaches the DOM as markup. */
function fillTable(tbody, rows) {
  const trs = tbody.rows;
  for (let i = 0; i < rows.length; i++) {
    const cells = Array.isArray(rows[i]) ? rows[i] : rows[i].cells;
    const rowCls = Array.isArray(rows[i]) ? '' : (rows[i].cls || '');
    const tr = trs[i] || tbody.insertRow();
    if (tr.className !== rowCls) tr.className = rowCls;
    for (let j = 0; j < cells.length; j++) {
      const c = cells[j] !== null && typeof cells[j] === 'object' ? cells[j] : { text: cells[j] };
      const tag = c.th ? 'TH' : 'TD';
      let cell = tr.cells[j];
      if (!cell || cell.tagName !== tag) {
        const fresh = document.createElement(tag);
        if (c.th) fresh.scope = 'row';
        if (cell) cell.replaceWith(fresh);
        else tr.appendChild(fresh);
        cell = fresh;
      }
      setCell(cell, c);
    }
    while (tr.cells.length > cells.length) tr.deleteCell(-1);
  }
  while (trs.length > rows.length) tbody.deleteRow(-1);
}

function setCell(cell, c) {
  const text = c.text === null || c.text === undefined ? '' : String(c.text);
  if (c.note) {
    cell.textContent = text;
    const span = document.createElement('span');
    span.className = 'row-note';
    span.textContent = c.note;
    cell.appendChild(span);
  } else if (cell.firstElementChild || cell.textContent !== text) {
    cell.textContent = text;
  }
  const cls = c.cls || '';
  if (cell.className !== cls) cell.className = cls;
  const span = c.colspan || 1;
  if (cell.colSpan !== span) cell.colSpan = span;
}

function renderAvailability(a) {
  state.availability = a;
  $('sighting-count').textContent = String(a.sightings.length);
  $('max-gap').textContent = `${fmt(a.gaps.max_deg, 2)}° (${fmt(a.gaps.max_s / 60, 1)} min)`;
  $('mean-gap').textContent = `${fmt(a.gaps.mean_deg, 2)}°`;
  $('period').textContent = `${fmt(a.orbit_period_s, 1)} s`;
  $('catalog-info').textContent = `${a.catalog.name}, ${a.catalog.star_count} stars`;
  const r = a.rejections;
  $('rejections').textContent = `mag ${r.magnitude}, sun ${r.sun}, gimbal ${r.gimbal}, earth ${r.earth}, moon ${r.moon}`;
  fillTable($('sightings'), a.sightings.map((s, i) => [i + 1, fmt(s.t_s, 1), fmt(s.orbit_angle_deg, 3),
    fmt(s.gimbal_relative_deg, 2), s.crossing, s.star.name, fmt(s.star.mag, 2), fmt(s.gap_after_deg, 2),
    fmt(s.margins.sun_deg, 1)]));
}

function renderCovariance(c) {
  const f = (v) => v.map((x) => fmt(x, 2)).join(' / ');
  $('cov-mean').textContent = `${f(c.performance.mean_sigma_arcsec)} ″`;
  $('cov-bias').textContent = `${c.final_bias_sigma_deg_per_h.map((x) => fmt(x, 4)).join(' / ')} °/h`;
  $('cov-updates').textContent = `${c.updates} (${c.sightings_per_period} per ${fmt(c.period_s, 0)} s)`;
}

function renderBudget(b) {
  const groups = { star_tracker: 'Star tracker', gyro_reference: 'Gyro reference', computation: 'Computation' };
  const cells = (v) => v.map((x) => fmt(x, 2));
  const rows = [];
  for (const [g, label] of Object.entries(groups)) {
    for (const r of b.rows.filter((x) => x.group === g)) {
      rows.push([label, { text: r.name, note: r.note }, ...cells(r.sigma_arcsec), r.source, r.report_arcsec ?? '—']);
    }
    const sub = b.subtotals.find((x) => x.group === g);
    if (sub) rows.push({ cls: 'subtotal', cells: [label, 'subtotal, RSS', ...cells(sub.rss_arcsec), '', ''] });
  }
  rows.push({ cls: 'total', cells: ['', { text: 'total, RSS', th: true }, ...cells(b.total_arcsec), '', ''] });
  const verdict = b.meets_goal.map((ok, i) => ({ text: `${ok ? 'pass' : 'fail'} (${fmt(b.margin_arcsec[i], 2)})`, cls: ok ? 'pass' : 'fail' }));
  rows.push({ cls: 'goal', cells: ['', { text: `goal ${fmt(b.goal_arcsec, 2)}″: margin`, th: true }, ...verdict, '', ''] });
  fillTable($('budget-rows'), rows);
  $('budget-note').textContent = b.notes.join(' ');
}

function renderComparison(list) {
  const label = { seed1974: '1974 program', corrected: 'corrected' };
  fillTable($('comparison'), list.map((c) => [{ text: label[c.fidelity], th: true }, c.catalog, c.count,
    `${fmt(c.max_gap_deg, 2)}°`, `${fmt(c.mean_gap_deg, 2)}°`, `${fmt(c.orbit_period_s, 1)} s`,
    `${c.mean_sigma_arcsec.map((x) => fmt(x, 2)).join(' / ')} ″`,
    `${fmt(Math.max(...c.final_bias_sigma_deg_per_h), 4)} °/h`]));
}

function errorText(e) {
  return e && e.message ? e.message : String(e);
}

/** A value or the error thrown computing it. */
function attempt(f) {
  try { return { ok: f() }; } catch (e) { return { err: e }; }
}


/** Runs every analysis of a valid document (engine phase), then redraws (DOM phase). */
function renderAll(doc) {
  // Read every size before writing anything (no forced layouts in between).
  const sizes = Object.fromEntries(Object.keys(CHARTS).map((n) => [n, chartSize(n)]));
  const times = {};
  const timed = (name, f) => {
    const t = performance.now();
    const r = f();
    times[name] = performance.now() - t;
    return r;
  };
  const t0 = performance.now();
  const a = timed('availabilityMs', () => engine.availability(doc));
  const charts = Object.fromEntries(Object.keys(CHARTS).map((n) => [n, timed(`${n}SvgMs`, () => attempt(() => CHARTS[n].fn(doc, ...sizes[n])))]));
  const comparison = timed('comparisonMs', () => attempt(() => engine.fidelityComparison(doc)));
  const cov = timed('covarianceMs', () => attempt(() => engine.covariance(doc)));
  const budget = timed('budgetMs', () => attempt(() => engine.budget(doc)));
  const t1 = performance.now();
  renderAvailability(a);
  const t2 = performance.now();
  const marks = {};
  for (const [name, r] of Object.entries(charts)) {
    const tc = performance.now();
    if ('ok' in r) showSvg(name, r.ok);
    else showNote(name, errorText(r.err));
    marks[name] = performance.now() - tc;
  }
  if ('ok' in comparison) renderComparison(comparison.ok);
  else fillTable($('comparison'), [[{ text: errorText(comparison.err), colspan: 8 }]]);
  if ('ok' in cov) {
    state.covariance = cov.ok;
    renderCovariance(cov.ok);
  } else {
    state.covariance = null;
    $('cov-mean').textContent = errorText(cov.err);
  }
  if ('ok' in budget) renderBudget(budget.ok);
  else {
    fillTable($('budget-rows'), []);
    $('budget-note').textContent = errorText(budget.err);
  }
  state.breakdown = { engineMs: t1 - t0, ...times, domMs: performance.now() - t1, tableMs: t2 - t1, ...marks };
}

function recompute() {
  const t0 = performance.now();
  const doc = state.scenario;
  $('scenario-title').textContent = typeof doc.name === 'string' && doc.name !== '' ? `Scenario: ${doc.name}` : '';
  const v = pads.validate(doc);
  showErrors(v.errors);
  const tv = performance.now();
  if (v.valid) {
    try {
      renderAll(doc);
      state.lastValid = structuredClone(doc);
      $('stale').hidden = true;
      $('mc-stale').hidden = !state.montecarlo || state.montecarlo.doc === JSON.stringify(doc);
      if (state.compare && state.compareDoc !== JSON.stringify(doc)) {
        $('compare-status').textContent = 'Computed for an earlier version of the scenario: compare again to update.';
      }
    } catch (e) {
      $('other-errors').textContent = errorText(e);
      $('stale').hidden = state.lastValid === null;
    }
  } else {
    $('stale').hidden = state.lastValid === null;
  }
  const ts = performance.now();
  save();
  const ms = performance.now() - t0;
  if (state.breakdown) Object.assign(state.breakdown, { validateMs: tv - t0, saveMs: performance.now() - ts });
  state.timings.push(ms);
  const b = state.breakdown;
  $('timing').textContent = `last recomputation ${ms.toFixed(1)} ms`
    + (b ? ` (engine ${b.engineMs.toFixed(1)} ms: availability, covariance, budget, charts, 1974/corrected comparison; page ${b.domMs.toFixed(1)} ms)` : '');
  $('status').textContent = v.valid ? 'Up to date.' : `${v.errors.length} invalid input${v.errors.length > 1 ? 's' : ''}: see the highlighted fields.`;
  document.body.dataset.recomputes = String(state.timings.length);
}

// ---------- downloads ----------



function sightingsCsv(a) {
  const head = ['index', 't_s', 'orbit_angle_deg', 'gimbal_deg', 'gimbal_relative_deg', 'crossing', 'star_id', 'star_name', 'mag', 'gap_after_deg', 'margin_gimbal_deg', 'margin_sun_deg', 'margin_earth_deg', 'margin_moon_deg', 'pass_duration_s'];
  const rows = a.sightings.map((s, i) => [i + 1, s.t_s, s.orbit_angle_deg, s.gimbal_deg, s.gimbal_relative_deg, s.crossing, s.star.id, s.star.name, s.star.mag, s.gap_after_deg, s.margins.gimbal_deg, s.margins.sun_deg, s.margins.earth_deg, s.margins.moon_deg, s.pass_duration_s].map(csvCell).join(','));
  return [head.join(','), ...rows].join('\n') + '\n';
}

function covarianceCsv(c) {
  const head = ['t_s', 'sighting_index', 'period_index', 'gimbal_deg', 'pre_roll_arcsec', 'pre_pitch_arcsec', 'pre_yaw_arcsec', 'post_roll_arcsec', 'post_pitch_arcsec', 'post_yaw_arcsec', 'pre_rss_arcsec', 'post_rss_arcsec', 'bias_roll_deg_per_h', 'bias_pitch_deg_per_h', 'bias_yaw_deg_per_h'];
  const rows = c.history.map((r) => [r.t_s, r.sighting_index, r.period_index, r.gimbal_deg, ...r.pre_sigma_arcsec, ...r.post_sigma_arcsec, r.pre_rss_arcsec, r.post_rss_arcsec, ...r.post_bias_sigma_deg_per_h].join(','));
  return [head.join(','), ...rows].join('\n') + '\n';
}


// ---------- the season sweep, in a worker ----------

let worker = null;

function runSweep() {
  const days = Number($('sweep-days').value);
  const doc = state.lastValid;
  if (!doc) return;
  cancelSweep();
  worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  const [w, h] = chartSize('gaps');
  $('sweep-run').disabled = true;
  $('sweep-cancel').disabled = false;
  $('sweep-progress').removeAttribute('value');
  $('sweep-status').textContent = 'Running…';
  worker.onmessage = (ev) => {
    const m = ev.data;
    if (m.type === 'progress') {
      $('sweep-progress').value = m.done / m.total;
      return;
    }
    if (m.type === 'done') {
      showSvg('sweep', m.svg);
      const r = m.result;
      $('sweep-status').textContent = `${r.days.length} days: ${r.min_count}–${r.max_count} sightings per orbit, worst gap ${fmt(r.worst_max_gap_deg, 2)}° on day ${r.worst_day}.`;
    } else if (m.type === 'error') {
      $('sweep-status').textContent = m.message;
    }
    finishSweep();
  };
  worker.onerror = (e) => {
    $('sweep-status').textContent = `The sweep worker failed: ${e.message}`;
    finishSweep();
  };
  worker.postMessage({ job: 'sweep', scenario: doc, days, width: w, height: h, userCatalog: workerCatalog() });
}

function finishSweep() {
  if (worker) worker.terminate();
  worker = null;
  $('sweep-run').disabled = false;
  $('sweep-cancel').disabled = true;
  $('sweep-progress').value = 0;
}

function cancelSweep() {
  if (!worker) return;
  finishSweep();
  $('sweep-status').textContent = 'Cancelled.';
}

// ---------- the user catalog ----------

/** The text of a user-catalog error: line, column and value of the bad cell. */
function catalogErrorText(e) {
  if (e && e.kind === 'catalog') {
    const where = [e.line ? `line ${e.line}` : '', e.column ? `column ${e.column}` : ''].filter(Boolean).join(', ');
    return `${where ? `${where}: ` : ''}${e.reason}: “${e.value}” (expected: ${e.expected})`;
  }
  return errorText(e);
}

/** Makes a catalog the engine's user catalog; keeps it in localStorage when `persist` and it is
 *  small enough. Throws the engine's error (nothing changes then). */
function useUserCatalog(name, text, persist) {
  const info = engine.loadUserCatalog(text, name);
  let stored = !persist;
  if (persist) {
    try {
      if (text.length <= CATALOG_STORE_MAX_CHARS) {
        localStorage.setItem(CATALOG_KEY, JSON.stringify({ name, text }));
        stored = true;
      } else {
        localStorage.removeItem(CATALOG_KEY);
      }
    } catch (_) {
      try { localStorage.removeItem(CATALOG_KEY); } catch (_) { /* storage disabled */ }
    }
  }
  state.userCatalog = { name, text, info, stored };
}

async function loadCatalogFile(file) {
  $('user-catalog-error').textContent = '';
  if (file.size > limits.user_catalog_bytes) {
    $('user-catalog-error').textContent = `${file.name}: ${file.size} bytes: a user catalog may have at most ${limits.user_catalog_bytes} bytes`;
    return;
  }
  const text = await file.text();
  const name = file.name.replace(/\.[^.]*$/, '') || 'user';
  try {
    useUserCatalog(name, text, true);
  } catch (e) {
    $('user-catalog-error').textContent = `${file.name}: ${catalogErrorText(e)}`;
    return;
  }
  state.scenario.catalog = 'user';
  writeControls();
  recompute();
}

function clearUserCatalog() {
  engine.clearUserCatalog();
  try { localStorage.removeItem(CATALOG_KEY); } catch (_) { /* storage disabled */ }
  state.userCatalog = null;
  $('user-catalog-error').textContent = '';
  if (state.scenario.catalog === 'user') deletePath(state.scenario, 'catalog');
  writeControls();
  recompute();
}

/** The user catalog kept by an earlier visit, if any. */
function restoreUserCatalog() {
  let saved = null;
  try { saved = JSON.parse(localStorage.getItem(CATALOG_KEY) || 'null'); } catch (_) { saved = null; }
  if (!saved || typeof saved.text !== 'string' || typeof saved.name !== 'string') return;
  try {
    useUserCatalog(saved.name, saved.text, false);
  } catch (e) {
    $('user-catalog-error').textContent = `The user catalog kept in this browser cannot be read: ${catalogErrorText(e)}`;
  }
}

/** What a worker needs to analyse the document as the page does. */
function workerCatalog() {
  const u = state.userCatalog;
  return u ? { name: u.name, text: u.text } : null;
}

// ---------- the Monte-Carlo check, in a worker ----------

let mcWorker = null;
let mcTimer = 0;

function runMonteCarlo() {
  const doc = state.lastValid;
  if (!doc) return;
  stopMonteCarlo();
  const runs = Number($('mc-runs').value);
  const seed = Number($('mc-seed').value);
  let size;
  try {
    size = engine.montecarloSize(doc);
  } catch (e) {
    $('mc-status').textContent = errorText(e);
    return;
  }
  const box = $('chart-montecarlo');
  const w = Math.max(320, Math.min(1600, Math.round(box.clientWidth / 10) * 10 || 800));
  const h = Math.round(w * 0.62);
  const docText = JSON.stringify(doc);
  mcWorker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  $('mc-run').disabled = true;
  $('mc-cancel').disabled = false;
  $('mc-progress').removeAttribute('value');
  const t0 = performance.now();
  const steps = runs * size.updates;
  const running = () => `Running ${runs} runs × ${size.updates} updates (${steps} steps): ${((performance.now() - t0) / 1000).toFixed(1)} s…`;
  $('mc-status').textContent = running();
  mcTimer = setInterval(() => { $('mc-status').textContent = running(); }, 250);
  mcWorker.onmessage = (ev) => {
    const m = ev.data;
    if (m.type === 'progress') {
      if (m.done > 0) $('mc-progress').value = m.done / m.total;
      return;
    }
    if (m.type === 'done') {
      state.montecarlo = { result: m.result, doc: docText };
      renderMonteCarlo(m.result);
      showSvg('montecarlo', m.svg);
      $('mc-stale').hidden = docText === JSON.stringify(state.lastValid);
      stopMonteCarlo();
      $('mc-status').textContent = `${runs} runs × ${size.updates} updates in ${((performance.now() - t0) / 1000).toFixed(1)} s (seed ${seed}).`;
      return;
    }
    stopMonteCarlo();
    $('mc-status').textContent = m.message;
  };
  mcWorker.onerror = (e) => {
    stopMonteCarlo();
    $('mc-status').textContent = `The Monte-Carlo worker failed: ${e.message}`;
  };
  mcWorker.postMessage({ job: 'montecarlo', scenario: doc, runs, seed, width: w, height: h, userCatalog: workerCatalog() });
}

function stopMonteCarlo() {
  if (mcWorker) mcWorker.terminate();
  mcWorker = null;
  clearInterval(mcTimer);
  $('mc-run').disabled = false;
  $('mc-cancel').disabled = true;
  $('mc-progress').value = 0;
}

function cancelMonteCarlo() {
  if (!mcWorker) return;
  stopMonteCarlo();
  $('mc-status').textContent = 'Cancelled.';
}

function renderMonteCarlo(r) {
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

function montecarloCsv(r) {
  const axes = (p) => ['roll', 'pitch', 'yaw'].map((a) => `${p}_${a}`);
  const head = ['t_s', ...axes('covariance_pre_sigma_arcsec'), ...axes('sample_pre_rms_arcsec'),
    ...axes('covariance_post_sigma_arcsec'), ...axes('sample_post_rms_arcsec'),
    ...axes('covariance_post_bias_sigma_deg_per_h'), ...axes('sample_post_bias_rms_deg_per_h'), 'nees_pre', 'nees_post'];
  const rows = r.updates.map((u) => [u.t_s, ...u.covariance_pre_sigma_arcsec, ...u.sample_pre_rms_arcsec,
    ...u.covariance_post_sigma_arcsec, ...u.sample_post_rms_arcsec, ...u.covariance_post_bias_sigma_deg_per_h,
    ...u.sample_post_bias_rms_deg_per_h, u.nees_pre, u.nees_post].join(','));
  return [head.join(','), ...rows].join('\n') + '\n';
}

// ---------- tracker kinds compared ----------

const KIND_LABEL = { single_gimbal: 'single-axis gimbal', two_axis: 'two-axis gimbal', fixed_head: 'fixed heads' };

function runCompare() {
  const doc = state.lastValid;
  if (!doc) return;
  const t0 = performance.now();
  let r;
  try {
    r = engine.compareTrackers(doc);
  } catch (e) {
    state.compare = null;
    fillTable($('compare-rows'), []);
    $('compare-status').textContent = errorText(e);
    return;
  }
  state.compare = r;
  state.compareDoc = JSON.stringify(doc);
  const box = $('chart-compare');
  const w = Math.max(320, Math.min(1600, Math.round(box.clientWidth / 10) * 10 || 800));
  const chart = attempt(() => engine.compareChartSvg(doc, w, Math.round(w * 0.5)));
  if ('ok' in chart) showSvg('compare', chart.ok);
  else showNote('compare', errorText(chart.err));
  const axes = (v, d) => `${v.map((x) => fmt(x, d)).join(' / ')} ″`;
  fillTable($('compare-rows'), r.kinds.map((k) => [{ text: KIND_LABEL[k.kind] || k.kind, th: true },
    k.sightings_per_orbit, `${fmt(k.max_gap_deg, 2)}° (${fmt(k.max_gap_s / 60, 1)} min)`,
    axes(k.mean_sigma_arcsec, 2), axes(k.budget_total_arcsec, 2),
    { text: k.meets_goal.map((ok) => (ok ? 'pass' : 'fail')).join(' / '), cls: k.meets_goal.every(Boolean) ? 'pass' : 'fail' }]));
  $('compare-notes').textContent = [`goal ${fmt(r.goal_arcsec, 2)}″ per axis.`, ...r.notes, ...r.kinds.flatMap((k) => k.notes.map((n) => `${KIND_LABEL[k.kind]}: ${n}`))].join(' ');
  $('compare-status').textContent = `Compared in ${(performance.now() - t0).toFixed(0)} ms.`;
}

function compareCsv(r) {
  const axes = (p) => ['roll', 'pitch', 'yaw'].map((a) => `${p}_${a}`);
  const head = ['kind', 'sightings_per_orbit', 'max_gap_deg', 'max_gap_s', ...axes('mean_sigma_arcsec'), ...axes('rms_sigma_arcsec'),
    ...axes('max_pre_sigma_after_settle_arcsec'), ...axes('final_bias_sigma_deg_per_h'), ...axes('budget_total_arcsec'), ...axes('meets_goal')];
  const rows = r.kinds.map((k) => [k.kind, k.sightings_per_orbit, k.max_gap_deg, k.max_gap_s, ...k.mean_sigma_arcsec, ...k.rms_sigma_arcsec,
    ...k.max_pre_sigma_after_settle_arcsec, ...k.final_bias_sigma_deg_per_h, ...k.budget_total_arcsec, ...k.meets_goal].join(','));
  return [head.join(','), ...rows].join('\n') + '\n';
}

// ---------- wiring ----------

function loadDocument(doc) {
  state.scenario = doc;
  writeControls();
  recompute();
}

function attach() {
  $('controls').addEventListener('input', (ev) => {
    const el = ev.target;
    if (!el.dataset.path) return;
    readControl(el);
    if (el.tagName === 'SELECT') writeControls();
    else if (el.dataset.kind === 'symmetric') {
      $('gimbal-min').value = formatNumber(getPath(state.scenario, 'tracker.gimbal_min_deg'));
      $('gimbal-max').value = formatNumber(getPath(state.scenario, 'tracker.gimbal_max_deg'));
    } else if (el.id === 'gimbal-min' || el.id === 'gimbal-max') {
      const g = $('gimbal-freedom');
      const lo = getPath(state.scenario, 'tracker.gimbal_min_deg');
      const hi = getPath(state.scenario, 'tracker.gimbal_max_deg');
      g.value = typeof hi === 'number' && lo === -hi ? String(hi) : '';
    }
    recompute();
  });
  $('controls').addEventListener('submit', (ev) => ev.preventDefault());
  $('time-mode').addEventListener('change', () => {
    if ($('time-mode').value === 'date') {
      deletePath(state.scenario, 'sun_longitude_deg');
      if (state.scenario.epoch_utc === undefined) state.scenario.epoch_utc = '2026-03-20T00:00:00Z';
    } else {
      deletePath(state.scenario, 'epoch_utc');
      deletePath(state.scenario, 'tracker.moon_exclusion_deg');
    }
    writeControls();
    recompute();
  });
  $('season').addEventListener('change', () => {
    const v = $('season').value;
    if (v !== '') state.scenario.sun_longitude_deg = Number(v);
    writeControls();
    recompute();
  });
  $('preset').addEventListener('change', () => {
    const p = presets.find((x) => x.id === $('preset').value);
    $('preset-printed').textContent = p ? `Report: ${p.printed}` : '';
    $('printed-result').textContent = p ? `Printed in the 1974 report for this case: ${p.printed}` : '';
    if (p) loadDocument(structuredClone(p.scenario));
  });
  $('reset').addEventListener('click', () => {
    $('preset').value = '';
    $('printed-result').textContent = '';
    loadDocument(pads.defaultScenario());
  });
  $('export-scenario').addEventListener('click', () => {
    download('pads-scenario.json', 'application/json', `${JSON.stringify(state.scenario, null, 2)}\n`);
  });
  $('import-scenario').addEventListener('change', async (ev) => {
    const file = ev.target.files[0];
    ev.target.value = '';
    if (!file) return;
    $('import-error').textContent = '';
    try {
      // Limits before reading and parsing: the file's size, then the JSON nesting depth.
      if (file.size > limits.scenario_bytes) {
        throw new Error(`${file.size} bytes: a scenario file may have at most ${limits.scenario_bytes} bytes`);
      }
      const text = await file.text();
      pads.checkScenarioText(text);
      const doc = JSON.parse(text);
      if (doc === null || typeof doc !== 'object' || Array.isArray(doc)) throw new Error('a scenario is a JSON object');
      loadDocument(doc);
    } catch (e) {
      $('import-error').textContent = `${file.name}: ${errorText(e)}`;
    }
  });
  $('download-sightings-csv').addEventListener('click', () => {
    if (state.availability) download('pads-sightings.csv', 'text/csv', sightingsCsv(state.availability));
  });
  $('download-sightings-json').addEventListener('click', () => {
    if (state.availability) download('pads-availability.json', 'application/json', JSON.stringify(state.availability, null, 2));
  });
  $('download-covariance-csv').addEventListener('click', () => {
    if (state.covariance) download('pads-covariance.csv', 'text/csv', covarianceCsv(state.covariance));
  });
  $('download-covariance-json').addEventListener('click', () => {
    if (state.covariance) download('pads-covariance.json', 'application/json', JSON.stringify(state.covariance, null, 2));
  });
  for (const b of document.querySelectorAll('[data-download]')) {
    b.addEventListener('click', () => downloadChart(state.svgs[b.dataset.download], b.dataset.download, b.dataset.format));
  }
  window.addEventListener('pagehide', flushStore);
  document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flushStore(); });
  $('sweep-run').addEventListener('click', runSweep);
  $('compare-run').addEventListener('click', runCompare);
  $('download-compare-csv').addEventListener('click', () => {
    if (state.compare) download('pads-compare-trackers.csv', 'text/csv', compareCsv(state.compare));
  });
  $('download-compare-json').addEventListener('click', () => {
    if (state.compare) download('pads-compare-trackers.json', 'application/json', JSON.stringify(state.compare, null, 2));
  });
  $('mc-run').addEventListener('click', runMonteCarlo);
  $('mc-cancel').addEventListener('click', cancelMonteCarlo);
  $('download-mc-csv').addEventListener('click', () => {
    if (state.montecarlo) download('pads-montecarlo.csv', 'text/csv', montecarloCsv(state.montecarlo.result));
  });
  $('download-mc-json').addEventListener('click', () => {
    if (state.montecarlo) download('pads-montecarlo.json', 'application/json', JSON.stringify(state.montecarlo.result, null, 2));
  });
  $('user-catalog-file').addEventListener('change', async (ev) => {
    const file = ev.target.files[0];
    ev.target.value = '';
    if (file) await loadCatalogFile(file);
  });
  $('user-catalog-clear').addEventListener('click', clearUserCatalog);
  $('sweep-cancel').addEventListener('click', cancelSweep);
  let resizeTimer = 0;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(() => { if (state.lastValid) renderAll(state.lastValid); }, 150);
  });
}

async function main() {
  const t0 = performance.now();
  await init();
  engine = new pads.Pads();
  window.padsEngine = engine; // the page's engine, for the console and the browser tests
  rules = new Map(pads.rules().map((r) => [r.field, r]));
  limits = pads.inputLimits();
  restoreUserCatalog();
  presets = pads.presets();
  const gyros = pads.gyroPresets();
  for (const g of gyros) {
    const o = document.createElement('option');
    o.value = g.preset;
    o.textContent = g.name;
    $('gyro-preset').appendChild(o);
  }
  $('gyro-preset').addEventListener('change', () => {
    const g = gyros.find((x) => x.preset === $('gyro-preset').value);
    $('gyro-preset-source').textContent = g ? `${g.source}; σ_u: ${g.sigma_u_from}` : '';
  });
  const sel = $('preset');
  for (const group of [...new Set(presets.map((p) => p.group))]) {
    const og = document.createElement('optgroup');
    og.label = group;
    for (const p of presets.filter((x) => x.group === group)) {
      const o = document.createElement('option');
      o.value = p.id;
      o.textContent = p.label;
      og.appendChild(o);
    }
    sel.appendChild(og);
  }
  decorateControls();
  const restored = restore();
  state.scenario = restored.scenario || pads.defaultScenario();
  state.lastValid = restored.lastValid || null;
  writeControls();
  // Show the last valid result first (what was on screen), then the document's own state.
  if (state.lastValid && !pads.validate(state.scenario).valid) {
    try { renderAll(state.lastValid); } catch (e) { $('other-errors').textContent = errorText(e); }
  }
  recompute();
  attach();
  initEncoder(pads);
  const ms = performance.now() - t0;
  window.padsLoad = { initToFirstChartMs: ms, navigationToFirstChartMs: performance.now() };
  document.body.dataset.ready = 'true';
}

window.padsState = state;
window.padsApi = pads; // for the console and the browser tests (stateless functions)
main().catch((e) => {
  $('status').textContent = `The analysis engine failed to start: ${errorText(e)}`;
});
