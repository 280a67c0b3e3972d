// @ts-check
// Compare designs (A/B): "Pin as baseline" keeps the design on screen (at most MAX_PINS,
// each named, removable); one pin is the baseline. Every pinned design is drawn over the
// charts that take overlays (the attitude σ history, the gaps, the gyro curves: the engine's
// `…OverlaySvg` methods), and the summary tables of the availability, covariance and budget
// cards show baseline, current and Δ — the engine's `diff` (as `pads diff`), never recomputed
// here. The pins are kept in localStorage and in the link (`#s=…&p=…`, storage.js); a pin of a
// link or of the storage that cannot be read or does not validate is reported and dropped.

import { download } from './charts-io.js';
import { engine, errorText } from './engine.js';
import { state } from './state.js';
import { registerLinkPart, save } from './storage.js';
import { tableDownloads } from './charts.js';
import { $, csvText, fmt, scrollableTables } from './tables.js';
import { redraw, registerView } from './views.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').DiffResult} DiffResult */
/** @typedef {import('./pkg/pads_web.js').PinnedDesign} PinnedDesign */
/** @typedef {import('./pkg/pads_web.js').Validation} Validation */
/** @typedef {{name: string, scenario: Scenario}} Pin */
/** @typedef {DiffResult['rows'][number]} DiffRow */

/** Most pinned designs (the engine's overlay limit). */
export const MAX_PINS = 4;
/** Longest name of a pinned design, characters (the engine takes labels up to 80). */
export const MAX_PIN_NAME_CHARS = 60;
export const PINS_STORAGE_KEY = 'pads.pins.v1';

/** The pinned designs and the index of the baseline (-1: none). `window.padsPins`. */
export const pins = {
  list: /** @type {Pin[]} */ ([]),
  baseline: -1,
  /** the last diff drawn (baseline vs current), for the downloads and the tests */
  diff: /** @type {DiffResult | null} */ (null),
};
window.padsPins = pins;

/** The summary tables that show baseline, current and Δ: the card, and which figures. */
const TABLES = [
  { id: 'availability', card: 'card-summary', after: '[data-testid="summary"]',
    figures: /^(sightings_per_orbit|max_gap_deg|max_gap_s|mean_gap_deg|period_s)$/ },
  { id: 'covariance', card: 'card-attitude', after: '[data-testid="covariance-summary"]',
    figures: /^(mean_sigma_arcsec|rms_sigma_arcsec|worst_sigma_arcsec|final_attitude_sigma_arcsec|final_bias_sigma_deg_per_h)\.|^(updates|rss_mean_sigma_arcsec)$/ },
  { id: 'budget', card: 'card-budget', after: '.table-wrap',
    figures: /^(budget_total_arcsec|margin_arcsec)\.|^(goal_arcsec|pass)$/ },
];
/** Decimals shown per unit. */
const DECIMALS = /** @type {Record<string, number>} */ ({ arcsec: 2, deg: 2, s: 1, 'deg/h': 4, '': 0 });

// ---------- the pins as data: labels for the charts, the link, the storage ----------

/** The baseline design (the pin chosen as baseline), or null when none is pinned.
 * @returns {Pin | null} */
export function baselinePin() {
  return pins.baseline >= 0 && pins.baseline < pins.list.length ? pins.list[pins.baseline] : null;
}

/** The pins as the engine's overlay methods take them. @returns {PinnedDesign[]} */
export function overlayPins() {
  return pins.list.map((p, i) => ({ label: i === pins.baseline ? `${p.name} (baseline)` : p.name, scenario: p.scenario }));
}

/**
 * Options of `registerChart` for a chart drawn with the pinned designs over it: the engine
 * method `…OverlaySvg(doc, pins, width, height)` (no pins: exactly the plain chart), rerun
 * when the pins change. @param {(v: Validation) => unknown} [key] what the chart depends on
 */
export function pinOverlay(key) {
  return {
    args: (/** @type {Scenario} */ doc) => [doc, overlayPins()],
    key: (/** @type {Validation} */ v) => [key ? key(v) : v.resolved, overlayPins()],
  };
}

/** The link's `p` part (`&p=…`): the pins and the baseline; null when no design is pinned. */
function hashPart() {
  if (!pins.list.length) return null;
  return JSON.stringify({ pins: pins.list, baseline: pins.baseline });
}

function store() {
  try {
    if (pins.list.length) localStorage.setItem(PINS_STORAGE_KEY, JSON.stringify({ pins: pins.list, baseline: pins.baseline }));
    else localStorage.removeItem(PINS_STORAGE_KEY);
  } catch (_) { /* storage full or disabled: the link still holds the pins */ }
}

/** A name: trimmed, at most MAX_PIN_NAME_CHARS. @param {unknown} v */
const cleanName = (v) => (typeof v === 'string' ? [...v.trim()].slice(0, MAX_PIN_NAME_CHARS).join('') : '');

/**
 * Reads pins from JSON text (the link's or the storage's): within the engine's size and nesting
 * limits, `{pins: [{name, scenario}], baseline}`; every pin must have a name and a scenario that
 * validates. Returns the pins kept and a sentence for each one dropped.
 * @param {string} text @param {string} where "link" or "saved pins"
 * @returns {Promise<{list: Pin[], baseline: number, problems: string[]}>}
 */
async function readPins(text, where) {
  const problems = [];
  /** @type {any} */
  let data;
  try {
    await engine.call('checkScenarioText', [text]);
    data = JSON.parse(text);
  } catch (e) {
    return { list: [], baseline: -1, problems: [`The pinned designs in the ${where} cannot be read (${errorText(e)}); none are pinned.`] };
  }
  const raw = data && typeof data === 'object' && Array.isArray(data.pins) ? data.pins : null;
  if (!raw) return { list: [], baseline: -1, problems: [`The pinned designs in the ${where} are not a list of designs; none are pinned.`] };
  /** @type {Pin[]} */
  const list = [];
  let baseline = -1;
  for (let i = 0; i < raw.length; i++) {
    const p = raw[i];
    const name = cleanName(p && p.name);
    if (list.length >= MAX_PINS) {
      problems.push(`Pinned design ${i + 1} of the ${where} was dropped: at most ${MAX_PINS} designs can be pinned.`);
      continue;
    }
    if (!name || !p.scenario || typeof p.scenario !== 'object' || Array.isArray(p.scenario)) {
      problems.push(`Pinned design ${i + 1} of the ${where} was dropped: it needs a name and a scenario document.`);
      continue;
    }
    /** @type {Validation} */
    let v;
    try {
      v = await engine.call('validate', [p.scenario]);
    } catch (e) {
      v = { valid: false, errors: [{ field: '(document)', value: '', allowed: '', reason: errorText(e) }], resolved: null };
    }
    if (!v.valid) {
      const first = v.errors[0];
      problems.push(`Pinned design “${name}” of the ${where} was dropped: ${first ? `${first.field} = ${first.value}: ${first.reason}${first.allowed ? ` (allowed: ${first.allowed})` : ''}` : 'its scenario is invalid'}.`);
      continue;
    }
    if (data.baseline === i) baseline = list.length;
    list.push({ name, scenario: p.scenario });
  }
  if (baseline < 0 && list.length) baseline = 0;
  return { list, baseline, problems };
}

/** The pins of the link (`&p=…`), else the saved ones. Call before the first pass. */
export async function restorePins() {
  const m = location.hash.match(/&p=([^&]*)/);
  let text = null;
  let where = 'link';
  if (m) {
    try {
      text = decodeURIComponent(m[1]);
    } catch (_) {
      text = '';
    }
  } else if (!location.hash.startsWith('#s=')) {
    // A link with a scenario and no pins has none; otherwise the saved pins.
    try {
      text = localStorage.getItem(PINS_STORAGE_KEY);
    } catch (_) { text = null; }
    where = 'saved pins';
  }
  if (text === null) return;
  const r = await readPins(text, where);
  pins.list = r.list;
  pins.baseline = r.baseline;
  if (r.problems.length) message(r.problems.join(' '), true);
}

// ---------- the section ----------

/** @param {string} text @param {boolean} [error] */
function message(text, error = false) {
  const el = $('pins-message');
  el.textContent = text;
  el.classList.toggle('error', error);
}

/** The pins changed: list, link, storage, every view that depends on them. */
function changed() {
  renderList();
  store();
  save();
  redraw();
}

/** Next free default name: "Design A", "Design B", … */
function defaultName() {
  for (const letter of 'ABCDEFGH') {
    const n = `Design ${letter}`;
    if (!pins.list.some((p) => p.name === n)) return n;
  }
  return `Design ${pins.list.length + 1}`;
}

function pinCurrent() {
  if (pins.list.length >= MAX_PINS) {
    message(`At most ${MAX_PINS} designs can be pinned: remove one to pin this design.`, true);
    return;
  }
  const doc = state.lastValid;
  if (!doc) {
    message('There is no valid design on screen to pin: fix the highlighted inputs first.', true);
    return;
  }
  const name = cleanName(doc.name) && !pins.list.some((p) => p.name === cleanName(doc.name)) ? cleanName(doc.name) : defaultName();
  pins.list.push({ name, scenario: structuredClone(doc) });
  pins.baseline = pins.list.length - 1;
  message(`Pinned “${name}” as the baseline (${pins.list.length} of ${MAX_PINS}).`);
  changed();
}

/** @type {(doc: Scenario) => void} */
let loadDesign = () => {};

function renderList() {
  const ul = $('pins-list');
  ul.textContent = '';
  pins.list.forEach((p, i) => {
    const li = document.createElement('li');
    li.dataset.testid = 'pin';
    li.className = i === pins.baseline ? 'pin baseline' : 'pin';
    const radio = document.createElement('input');
    radio.type = 'radio';
    radio.name = 'pins-baseline';
    radio.checked = i === pins.baseline;
    radio.setAttribute('aria-label', `Use “${p.name}” as the baseline`);
    radio.addEventListener('change', () => {
      pins.baseline = i;
      message(`“${p.name}” is the baseline.`);
      changed();
    });
    const name = document.createElement('input');
    name.type = 'text';
    name.value = p.name;
    name.maxLength = MAX_PIN_NAME_CHARS;
    name.className = 'pin-name';
    name.setAttribute('aria-label', `Name of pinned design ${i + 1}`);
    name.addEventListener('change', () => {
      const n = cleanName(name.value);
      if (!n) {
        name.value = p.name;
        message('A pinned design needs a name.', true);
        return;
      }
      p.name = n;
      message(`Renamed to “${n}”.`);
      changed();
    });
    const load = document.createElement('button');
    load.type = 'button';
    load.textContent = 'Load';
    load.title = 'Load this design into the controls';
    load.addEventListener('click', () => loadDesign(structuredClone(p.scenario)));
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.textContent = 'Remove';
    remove.dataset.testid = 'pin-remove';
    remove.addEventListener('click', () => {
      pins.list.splice(i, 1);
      if (pins.baseline === i) pins.baseline = pins.list.length ? 0 : -1;
      else if (pins.baseline > i) pins.baseline -= 1;
      message(`Removed “${p.name}”.`);
      changed();
    });
    const tag = document.createElement('span');
    tag.className = 'pin-tag';
    tag.textContent = i === pins.baseline ? 'baseline' : '';
    li.append(radio, name, tag, load, remove);
    ul.appendChild(li);
  });
  $('pins-empty').hidden = pins.list.length > 0;
  $('pin-current').disabled = false;
  $('pins-count').textContent = `${pins.list.length} of ${MAX_PINS} pinned`;
}

// ---------- baseline / current / Δ tables (the engine's diff) ----------

/** @param {number | null} v @param {string} unit @param {boolean} [signed] */
function cellText(v, unit, signed = false) {
  if (v === null || v === undefined) return '—';
  if (unit === 'pass = 1' && !signed) return v === 1 ? 'pass' : 'fail';
  const d = DECIMALS[unit] ?? 2;
  const t = fmt(v, d);
  return signed && v > 0 ? `+${t}` : t;
}

/** The Δ table of each summary card (made on first use, after the card's summary). */
function tableOf(/** @type {typeof TABLES[number]} */ t) {
  const id = `ab-${t.id}`;
  let wrap = document.getElementById(id);
  if (wrap) return wrap;
  const card = $(t.card);
  wrap = document.createElement('div');
  wrap.id = id;
  wrap.className = 'table-wrap ab-wrap';
  const table = document.createElement('table');
  table.className = 'ab';
  table.dataset.testid = id;
  const head = table.createTHead().insertRow();
  for (const h of ['figure', 'baseline', 'current', 'Δ']) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = h;
    if (h === 'Δ') th.title = 'current − baseline';
    head.appendChild(th);
  }
  table.createTBody();
  wrap.appendChild(table);
  const anchor = card.querySelector(t.after);
  if (anchor) anchor.after(wrap);
  else card.appendChild(wrap);
  scrollableTables();
  return wrap;
}

/** @param {DiffResult | null} d @param {string} baselineName */
function renderDiff(d, baselineName) {
  for (const t of TABLES) {
    const wrap = tableOf(t);
    wrap.hidden = !d;
    if (!d) continue;
    const table = /** @type {HTMLTableElement} */ (wrap.querySelector('table'));
    /** @type {HTMLTableCellElement} */ (table.tHead?.rows[0].cells[1]).textContent = `baseline: ${baselineName}`;
    const body = table.tBodies[0];
    body.textContent = '';
    for (const r of d.rows.filter((x) => t.figures.test(x.figure))) {
      const tr = body.insertRow();
      tr.dataset.figure = r.figure;
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = r.unit && r.unit !== 'pass = 1' ? `${r.label}, ${r.unit.replace('arcsec', '″').replace('deg/h', '°/h').replace('deg', '°')}` : r.label;
      tr.appendChild(th);
      for (const [k, v] of /** @type {[string, number | null][]} */ ([['baseline', r.baseline], ['current', r.current], ['delta', r.delta]])) {
        const td = tr.insertCell();
        td.dataset.col = k;
        td.dataset.value = v === null ? '' : String(v);
        td.textContent = cellText(v, r.unit, k === 'delta');
        if (k === 'delta' && v) td.className = 'changed';
      }
    }
  }
  $('pins-downloads').hidden = !d;
  tableDownloads(['download-pins-csv', 'download-pins-json'], !!d);
}

/** @param {DiffResult} d */
function diffCsv(d) {
  return csvText(['figure', 'unit', 'baseline', 'current', 'delta'],
    d.rows.map((r) => [r.figure, r.unit, r.baseline ?? '', r.current ?? '', r.delta ?? '']));
}

/**
 * The section: the pin button, the list, the diff view (after the views registered before it).
 * @param {(doc: Scenario) => void} onLoad loads a pinned design into the controls
 */
export function initPins(onLoad) {
  loadDesign = onLoad;
  registerLinkPart('p', hashPart);
  $('pin-current').addEventListener('click', pinCurrent);
  $('download-pins-csv').addEventListener('click', () => {
    if (pins.diff) download('pads-diff.csv', 'text/csv', diffCsv(pins.diff));
  });
  $('download-pins-json').addEventListener('click', () => {
    if (pins.diff) download('pads-diff.json', 'application/json', JSON.stringify(pins.diff, null, 2));
  });
  renderList();
  registerView({
    id: 'pins-diff',
    card: $('card-pins'),
    key: (v) => [v.resolved, pins.baseline >= 0 ? pins.list[pins.baseline] : null],
    async run(doc, ctx) {
      const base = pins.baseline >= 0 ? pins.list[pins.baseline] : null;
      if (!base) {
        pins.diff = null;
        renderDiff(null, '');
        return;
      }
      const d = /** @type {DiffResult} */ (await ctx.call('diff', [base.scenario, doc]));
      pins.diff = d;
      renderDiff(d, base.name);
    },
    fail(e) {
      pins.diff = null;
      renderDiff(null, '');
      message(`The comparison with the baseline failed: ${errorText(e)}`, true);
    },
  });
}
