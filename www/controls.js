// @ts-check
// The scenario controls: each `[data-path]` input edits one path of `state.scenario` (an empty
// input removes the field, so that the engine's default applies); units, ranges and defaults
// come from the engine's rules; each field error is shown at its control.
//
// Kinds (`data-kind`): number, text, enum (a select), triple (one value or three, comma
// separated), symmetric (the gimbal freedom ±G: both gimbal limits).

import { deletePath, getPath, setPath } from './doc-paths.js';
import { state } from './state.js';
import { $ } from './tables.js';
import { showCatalogState } from './catalog.js';
import { customValues, setTyping, showResolved } from './control-view.js';

/** @typedef {import('./pkg/pads_web.js').RuleDoc} RuleDoc */
/** @typedef {import('./pkg/pads_web.js').ScenarioError} ScenarioError */

/** @returns {HTMLInputElement[]} every scenario control (inputs and selects) */
export const controls = () => /** @type {HTMLInputElement[]} */ ([...document.querySelectorAll('[data-path]')]);

/** Text of an input → the JSON value it stands for (a number when it parses, else the text
 *  itself, which the engine then reports as a wrong type), or undefined when empty.
 * @param {string} text */
export function parseNumberText(text) {
  const t = text.trim();
  if (t === '') return undefined;
  const n = Number(t);
  return Number.isFinite(n) ? n : t;
}

/** @param {unknown} v */
const formatNumber = (v) => (v === undefined || v === null ? '' : String(v));

/** The gyro: a preset, or one way of giving each noise term (a choice clears the others). */
const GYRO_ALTERNATIVES = /** @type {Record<string, string[]>} */ ({
  'gyro.sigma_v_arcsec_per_sqrt_s': ['gyro.arw_deg_per_sqrt_h'],
  'gyro.arw_deg_per_sqrt_h': ['gyro.sigma_v_arcsec_per_sqrt_s'],
  'gyro.sigma_u_arcsec_per_s3_2': ['gyro.rrw_deg_per_h3_2', 'gyro.bias_stability_deg_per_h'],
  'gyro.rrw_deg_per_h3_2': ['gyro.sigma_u_arcsec_per_s3_2', 'gyro.bias_stability_deg_per_h'],
  'gyro.bias_stability_deg_per_h': ['gyro.sigma_u_arcsec_per_s3_2', 'gyro.rrw_deg_per_h3_2'],
});

/** Writes one control's value into the document. @param {HTMLInputElement} el */
export function readControl(el) {
  const path = /** @type {string} */ (el.dataset.path);
  const kind = el.dataset.kind;
  const doc = /** @type {Record<string, any>} */ (state.scenario);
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
  const v = kind === 'number' ? parseNumberText(el.value) : (el.value === '' ? undefined : el.value);
  if (v === undefined) deletePath(doc, path);
  else setPath(doc, path, v);
  if (v === undefined) {
    // "custom" in a preset select: the preset's values stay, now the document's own.
    if (el.tagName === 'SELECT') for (const [p, x] of customValues(path)) setPath(doc, p, x);
    return;
  }
  // Mutually exclusive fields: a choice clears its alternative.
  if (path === 'orbit.preset') {
    deletePath(doc, 'orbit.altitude_km');
    deletePath(doc, 'orbit.radius_km');
  }
  if (path === 'orbit.altitude_km' || path === 'orbit.radius_km') deletePath(doc, 'orbit.preset');
  if (path === 'tracker.boresight') deletePath(doc, 'tracker.boresight_deg');
  if (path === 'tracker.boresight_deg') deletePath(doc, 'tracker.boresight');
  if (path === 'gyro.preset') for (const p of Object.keys(GYRO_ALTERNATIVES)) deletePath(doc, p);
  if (GYRO_ALTERNATIVES[path]) {
    deletePath(doc, 'gyro.preset');
    for (const p of GYRO_ALTERNATIVES[path]) deletePath(doc, p);
  }
}

/** The symmetric ±G text of the document's gimbal limits ('' when they are not symmetric). */
function symmetricText() {
  const lo = getPath(state.scenario, 'tracker.gimbal_min_deg');
  const hi = getPath(state.scenario, 'tracker.gimbal_max_deg');
  return typeof hi === 'number' && lo === -hi ? String(hi) : '';
}

/** Called at the end of `writeControls` (trackers.js: the kind's settings and heads). */
export const afterWriteControls = /** @type {(() => void)[]} */ ([]);

/** Shows the document in every control. */
export function writeControls() {
  const doc = /** @type {Record<string, any>} */ (state.scenario);
  for (const el of controls()) {
    const path = /** @type {string} */ (el.dataset.path);
    const kind = el.dataset.kind;
    const v = getPath(doc, path);
    if (kind === 'symmetric') el.value = symmetricText();
    else if (kind === 'triple') {
      el.value = Array.isArray(v)
        ? (v.length === 3 && v.every((x) => x === v[0]) ? String(v[0]) : v.join(', '))
        : '';
    } else if (kind === 'number' || kind === 'text') el.value = formatNumber(v);
    else el.value = v === undefined ? '' : v;
  }
  $('boresight-deg').disabled = getPath(doc, 'tracker.boresight') !== undefined;
  $('orbit-altitude').disabled = getPath(doc, 'orbit.preset') !== undefined;
  const dateMode = doc.epoch_utc !== undefined;
  $('time-mode').value = dateMode ? 'date' : 'sun';
  for (const el of /** @type {HTMLElement[]} */ ([...document.querySelectorAll('[data-when]')])) {
    el.hidden = el.dataset.when !== (dateMode ? 'date' : 'sun');
  }
  const sl = doc.sun_longitude_deg;
  $('season').value = [0, 90, 180, 270].includes(sl) ? String(sl) : (sl === undefined ? '0' : '');
  showCatalogState();
  showResolved();
  for (const f of afterWriteControls) f();
}

/** Units, ranges and defaults from the engine's rules next to each control, and a box for
 * its errors. @param {Map<string, RuleDoc>} rules */
export function decorateControls(rules) {
  for (const el of controls()) decorateControl(el, rules.get(el.dataset.rule || el.dataset.path || ''));
}

/** One control's unit, range and default (from its rule, if any) and its error box (the
 * control sits in a `.field`). @param {HTMLInputElement} el @param {RuleDoc | undefined} rule */
export function decorateControl(el, rule) {
  const field = /** @type {HTMLElement} */ (el.closest('.field'));
  if (el.tagName === 'INPUT' && el.dataset.kind !== 'text') {
    el.type = 'text';
    el.inputMode = 'decimal';
  }
  if (rule) {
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
  const err = document.createElement('p');
  err.className = 'error';
  err.id = `${el.id}-error`;
  err.setAttribute('role', 'alert');
  err.dataset.testid = `error-${el.id}`;
  field.appendChild(err);
  el.setAttribute('aria-describedby', [`${el.id}-rule`, err.id].filter((id) => $(id)).join(' '));
}

const NUM = String.raw`[−-]?[\d.]+(?:e[−+-]?\d+)?`;
/** The engine's allowed range ("0 ≤ x ≤ 180 deg") in words ("between 0 and 180 deg"). @param {string} allowed */
export function allowedInWords(allowed) {
  const forms = /** @type {[RegExp, (a: string, b: string, u: string) => string][]} */ ([
    [new RegExp(`^(${NUM}) ≤ x ≤ (${NUM})\\s*(.*)$`), (a, b, u) => `between ${a} and ${b}${u ? ` ${u}` : ''}`],
    [new RegExp(`^(${NUM}) < x ≤ (${NUM})\\s*(.*)$`), (a, b, u) => `greater than ${a} and at most ${b}${u ? ` ${u}` : ''}`],
    [new RegExp(`^(${NUM}) ≤ x < (${NUM})\\s*(.*)$`), (a, b, u) => `at least ${a} and less than ${b}${u ? ` ${u}` : ''}`],
    [new RegExp(`^(${NUM}) < x < (${NUM})\\s*(.*)$`), (a, b, u) => `strictly between ${a} and ${b}${u ? ` ${u}` : ''}`],
  ]);
  for (const [re, words] of forms) {
    const m = allowed.match(re);
    if (m) return words(m[1], m[2], m[3]);
  }
  return allowed;
}

/**
 * A field error in words, control first, then the document path: "Sun exclusion must be between
 * 0 and 180 deg; you entered 200. (tracker.sun_exclusion_deg: out of range)".
 * @param {ScenarioError} e @param {string} [label] the control's label (none: the path leads)
 */
export function errorInWords(e, label) {
  const who = label || e.field;
  const entered = e.value === '' ? '' : `; you entered ${e.value}`;
  const rule = /^(a|an|one|at|the|valid) /.test(e.allowed) ? e.allowed : allowedInWords(e.allowed);
  return `${who} must be ${rule}${entered}. (${e.field}: ${e.reason})`;
}

/** Each field error at the control editing it, the others below the controls.
 * @param {ScenarioError[]} errors */
export function showErrors(errors) {
  const all = controls();
  for (const el of all) {
    el.removeAttribute('aria-invalid');
    $(`${el.id}-error`).textContent = '';
  }
  const unplaced = [];
  for (const e of errors) {
    // The control editing this field (array elements belong to the array's control).
    // (`tracker.heads[1].fov_deg` is edited at the path `tracker.heads.1.fov_deg`.)
    const field = e.field.replace(/\[(\d+)\]\./g, '.$1.').replace(/\[\d+\]$/, '');
    const el = all.find((c) => c.dataset.path === field && c.dataset.kind !== 'symmetric')
      || all.find((c) => field.startsWith(`${c.dataset.path}.`));
    const placed = el && !el.disabled && !el.closest('[hidden]') ? el : null;
    // The control's name: its `data-label` (the calibration's manoeuvre rows), else its label.
    const label = placed?.dataset.label || placed?.closest('.field')?.querySelector('label')?.textContent?.trim();
    const msg = errorInWords(e, label);
    if (el && placed) {
      el.setAttribute('aria-invalid', 'true');
      const box = $(`${el.id}-error`);
      box.textContent = box.textContent ? `${box.textContent}\n${msg}` : msg;
      if (field.startsWith('tracker.gimbal_')) {
        $('gimbal-freedom').setAttribute('aria-invalid', 'true');
        $('gimbal-freedom-error').textContent = msg;
      }
    } else {
      unplaced.push(msg);
    }
  }
  $('other-errors').textContent = unplaced.join('\n');
}

/** Wires the controls: every edit goes into the document, then `submit()` (a new revision).
 * @param {() => unknown} submit */
export function attachControls(submit) {
  const form = $('controls');
  form.addEventListener('input', (/** @type {Event} */ ev) => {
    const el = /** @type {HTMLInputElement} */ (ev.target);
    if (!el.dataset.path) return;
    setTyping(el.tagName === 'INPUT' ? el : null);
    readControl(el);
    if (el.tagName === 'SELECT') writeControls();
    else if (el.dataset.kind === 'symmetric') {
      $('gimbal-min').value = formatNumber(getPath(state.scenario, 'tracker.gimbal_min_deg'));
      $('gimbal-max').value = formatNumber(getPath(state.scenario, 'tracker.gimbal_max_deg'));
    } else if (el.id === 'gimbal-min' || el.id === 'gimbal-max') {
      $('gimbal-freedom').value = symmetricText();
    }
    submit();
  });
  form.addEventListener('submit', (/** @type {Event} */ ev) => ev.preventDefault());
  $('time-mode').addEventListener('change', () => {
    const doc = /** @type {Record<string, any>} */ (state.scenario);
    if ($('time-mode').value === 'date') {
      deletePath(doc, 'sun_longitude_deg');
      if (doc.epoch_utc === undefined) doc.epoch_utc = '2026-03-20T00:00:00Z';
    } else {
      deletePath(doc, 'epoch_utc');
      deletePath(doc, 'tracker.moon_exclusion_deg');
    }
    writeControls();
    submit();
  });
  $('season').addEventListener('change', () => {
    const v = $('season').value;
    if (v !== '') state.scenario.sun_longitude_deg = Number(v);
    writeControls();
    submit();
  });
}
