// @ts-check
// The tracker kinds on the page: the kind selector's settings shown for the chosen kind (the
// single gimbal's passes, the two-axis gimbal's inner gimbal and star choice, the fixed heads'
// editor), and the kind's own view (the heads' outage timeline by cause with the stars in each
// field; the two-axis gimbal's chosen star per update with its gimbal angles), drawn in the
// engine worker like every chart. The heads editor's inputs are ordinary `[data-path]` controls
// (`tracker.heads.<i>.<field>`, rules `tracker.heads[].<field>`), so edits, errors and the
// document follow the controls' path.

import { ChartView } from './charts.js';
import { afterWriteControls, readControl } from './controls.js';
import { getPath } from './doc-paths.js';
import { state } from './state.js';
import { $ } from './tables.js';
import { registerView, submit } from './views.js';

/** @typedef {import('./pkg/pads_web.js').RuleDoc} RuleDoc */

/** The head fields the editor shows: field, label, control kind. */
const HEAD_FIELDS = /** @type {[string, string, string][]} */ ([
  ['boresight_body', 'Boresight (body x, y, z)', 'triple'],
  ['fov_deg', 'Field of view', 'number'],
  ['mag_limit', 'Magnitude limit', 'number'],
  ['min_stars', 'Fewest stars', 'number'],
  ['nea_cross_arcsec', 'NEA across boresight', 'number'],
  ['nea_roll_arcsec', 'NEA about boresight', 'number'],
  ['update_period_s', 'Update period', 'number'],
  ['sun_exclusion_deg', 'Sun exclusion', 'number'],
  ['earth_margin_deg', 'Earth margin', 'number'],
  ['moon_exclusion_deg', 'Moon exclusion', 'number'],
]);

/** @type {Map<string, RuleDoc>} */
let rules = new Map();
let shownHeads = -1;

/** The kind of a document (default: the single gimbal). @param {unknown} doc */
export const kindOf = (doc) => /** @type {string} */ (getPath(doc, 'tracker.kind') || 'single_gimbal');

/** The heads of the document as edited (an array, or undefined: the default head). */
const docHeads = () => /** @type {unknown[] | undefined} */ (getPath(state.scenario, 'tracker.heads'));

/** Makes `tracker.heads` an array with at least `count` entries (the default head first). @param {number} count */
function ensureHeads(count) {
  const doc = /** @type {Record<string, any>} */ (state.scenario);
  doc.tracker = doc.tracker || {};
  if (!Array.isArray(doc.tracker.heads)) doc.tracker.heads = [];
  while (doc.tracker.heads.length < count) doc.tracker.heads.push({});
}

/** One input of head `i`. @param {number} i @param {string} field @param {string} label @param {string} kind */
function headField(i, field, label, kind) {
  const id = `head-${i}-${field.replace(/_/g, '-')}`;
  const wrap = document.createElement('div');
  wrap.className = 'field';
  const l = document.createElement('label');
  l.htmlFor = id;
  l.textContent = label;
  const input = document.createElement('input');
  input.id = id;
  input.type = 'text';
  input.inputMode = 'decimal';
  input.dataset.path = `tracker.heads.${i}.${field}`;
  input.dataset.kind = kind;
  const ruleName = `tracker.heads[].${field}${kind === 'triple' ? '[]' : ''}`;
  input.dataset.rule = ruleName;
  // The edit is written here (not by the form's listener): the document gets its heads first,
  // and a head whose every field was cleared stays an empty head (the defaults), not a hole.
  input.addEventListener('input', (ev) => {
    ev.stopPropagation();
    ensureHeads(i + 1);
    readControl(input);
    ensureHeads(i + 1);
    const hs = /** @type {unknown[]} */ (docHeads());
    for (let k = 0; k < hs.length; k++) if (hs[k] == null) hs[k] = {};
    submit();
  });
  wrap.append(l, input);
  const rule = rules.get(ruleName);
  if (rule) {
    const unit = document.createElement('span');
    unit.className = 'unit';
    unit.textContent = rule.unit;
    input.after(unit);
    input.placeholder = rule.default;
    input.title = rule.description;
    const hint = document.createElement('p');
    hint.className = 'hint';
    hint.id = `${id}-rule`;
    hint.textContent = `${rule.allowed}; default ${rule.default}`;
    wrap.appendChild(hint);
  }
  const err = document.createElement('p');
  err.className = 'error';
  err.id = `${id}-error`;
  err.setAttribute('role', 'alert');
  err.dataset.testid = `error-${id}`;
  wrap.appendChild(err);
  input.setAttribute('aria-describedby', [`${id}-rule`, err.id].join(' '));
  const v = getPath(state.scenario, input.dataset.path);
  input.value = Array.isArray(v) ? v.join(', ') : v === undefined ? '' : String(v);
  return wrap;
}

/** Rebuilds the heads editor when the number of heads changed. */
function renderHeads() {
  const heads = docHeads();
  const count = Array.isArray(heads) ? heads.length : 1;
  if (count === shownHeads) return;
  shownHeads = count;
  const box = $('heads-editor');
  box.textContent = '';
  for (let i = 0; i < count; i++) {
    const f = document.createElement('fieldset');
    f.className = 'head';
    f.dataset.testid = 'head';
    const legend = document.createElement('legend');
    legend.textContent = `Head ${i + 1}`;
    f.appendChild(legend);
    for (const [field, label, kind] of HEAD_FIELDS) f.appendChild(headField(i, field, label, kind));
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.textContent = `Remove head ${i + 1}`;
    remove.dataset.testid = 'head-remove';
    remove.disabled = count <= 1;
    remove.addEventListener('click', () => {
      ensureHeads(count);
      /** @type {unknown[]} */ (docHeads()).splice(i, 1);
      renderHeads();
      submit();
    });
    f.appendChild(remove);
    box.appendChild(f);
  }
  $('heads-note').textContent = Array.isArray(heads)
    ? `${count} head${count > 1 ? 's' : ''} (1 to 4); empty fields take the default shown.`
    : 'One default head; edit it or add heads (1 to 4).';
}

/** Shows the settings and the view of the chosen kind. */
function showKind() {
  const kind = kindOf(state.scenario);
  for (const el of /** @type {HTMLElement[]} */ ([...document.querySelectorAll('[data-tracker-kind]')])) {
    el.hidden = el.dataset.trackerKind !== kind;
  }
  for (const el of /** @type {HTMLElement[]} */ ([...document.querySelectorAll('[data-kind-view]')])) {
    el.hidden = el.dataset.kindView !== kind;
  }
  $('card-kind-view').hidden = kind === 'single_gimbal';
  $('h-kind-view').textContent = kind === 'fixed_head'
    ? 'Fixed heads: outages by cause and stars in each field'
    : 'Two-axis gimbal: chosen star per update, outer and inner gimbal angles';
  renderHeads();
}

/** Registers the kind views and wires the editor. @param {Map<string, RuleDoc>} fieldRules */
export function initTrackers(fieldRules) {
  rules = fieldRules;
  const heads = new ChartView('heads', 0.55);
  const twoAxis = new ChartView('two-axis', 0.55);
  for (const [chart, kind] of /** @type {[ChartView, string][]} */ ([[heads, 'fixed_head'], [twoAxis, 'two_axis']])) {
    registerView({
      id: chart.name,
      card: $('card-kind-view'),
      charts: [chart],
      // Not drawn (and not rerun) while another kind is chosen.
      key: (v) => (v.resolved && kindOf({ tracker: { kind: v.resolved.tracker_kinds.kind } }) === kind ? v.resolved : 'other kind'),
      run: async (doc, ctx) => {
        if (kindOf(doc) !== kind) return;
        await ctx.draw(chart, '', [doc]);
      },
      fail: (e) => chart.showError(e),
    });
  }
  $('head-add').addEventListener('click', () => {
    const n = docHeads();
    ensureHeads((Array.isArray(n) ? n.length : 1) + 1);
    renderHeads();
    submit();
  });
  $('tracker-kind').addEventListener('change', showKind);
  afterWriteControls.push(showKind);
  showKind();
}
