// @ts-check
// The 1974 mode tells the truth: with fidelity "1974 program", the page lists the inputs the
// report's cases used beside the document's (`Pads.reportInputs`) and offers the report's
// catalog, orbit and season in one click (a document change: validated, in the link; "Undo"
// restores the document before it). Below the 1974-vs-corrected table, a paragraph explains the
// erratum with the comparison's own numbers for the scenario on screen.

import { whenComparison } from './availability.js';
import { errorText } from './engine.js';
import { state } from './state.js';
import { $, fmt } from './tables.js';
import { registerView } from './views.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').ReportInputs} ReportInputs */
/** @typedef {import('./pkg/pads_web.js').FidelitySummary} FidelitySummary */

/** The report's attitude goal, arcsec per axis (report §1: "3.6 arc seconds"): the claim the
 *  erratum paragraph tests, whatever goal the scenario's budget sets. */
export const REPORT_GOAL_ARCSEC = 3.6;

const AXES = ['roll', 'pitch', 'yaw'];

/** The paragraph explaining the erratum with this scenario's numbers.
 * @param {FidelitySummary[]} list */
export function erratumText(list) {
  const old = list.find((c) => c.fidelity === 'seed1974');
  const cor = list.find((c) => c.fidelity === 'corrected');
  if (!old || !cor) return '';
  const s3 = (/** @type {number[]} */ v) => v.map((x) => fmt(x, 2)).join(' / ');
  const over = cor.mean_sigma_arcsec.map((v, i) => [AXES[i], v]).filter(([, v]) => Number(v) > REPORT_GOAL_ARCSEC);
  const oldOver = old.mean_sigma_arcsec.filter((v) => v > REPORT_GOAL_ARCSEC).length;
  const pitch = cor.mean_sigma_arcsec[1];
  return 'The erratum: the 1974 program stores the gimbal angle in degrees and passes it to sin and cos '
    + 'as if it were radians, so every star update measures along a scrambled direction; its printed '
    + `histories are reproduced only with that defect. For this scenario the 1974 arithmetic gives a mean σ of ${s3(old.mean_sigma_arcsec)}″ `
    + `(roll / pitch / yaw; ${old.count} sightings per orbit, ${old.catalog})${oldOver === 0 ? `, within the report's ${REPORT_GOAL_ARCSEC}″ on every axis` : ''}; `
    + `corrected, ${s3(cor.mean_sigma_arcsec)}″ (${cor.count} sightings, ${cor.catalog}). `
    + (over.length
      ? `Once corrected the report's ${REPORT_GOAL_ARCSEC}″ claim fails in ${over.map(([a, v]) => `${a} (${fmt(v, 2)}″)`).join(', ')}.`
      : `Corrected, every axis stays within the report's ${REPORT_GOAL_ARCSEC}″ here (pitch ${fmt(pitch, 2)}″).`);
}

/** @param {ReportInputs} r @param {(doc: Scenario) => void} load */
function render(r, load) {
  const list = $('report-inputs');
  list.textContent = '';
  for (const i of r.inputs) {
    const li = document.createElement('li');
    li.className = i.same ? 'same' : 'differs';
    li.dataset.input = i.path;
    li.dataset.same = String(i.same);
    li.textContent = `${i.input}: the report used ${i.report}; ${i.same ? 'so does this scenario' : `this scenario: ${i.current}`}`;
    list.appendChild(li);
  }
  const needed = r.inputs.some((i) => i.one_click && !i.same);
  const button = $('use-report-inputs');
  button.disabled = !needed;
  button.onclick = () => {
    previous = structuredClone(state.scenario);
    $('undo-report-inputs').hidden = false;
    load(structuredClone(r.document));
  };
}

/** The document before the one-click (for "Undo"). @type {Scenario | null} */
let previous = null;

/** @param {(doc: Scenario) => void} load */
export function initReportMode(load) {
  const box = $('report-mode');
  $('undo-report-inputs').addEventListener('click', () => {
    if (previous) load(previous);
    previous = null;
    $('undo-report-inputs').hidden = true;
  });
  registerView({
    id: 'report-mode',
    card: box.closest('fieldset') || box,
    async run(doc, ctx) {
      box.hidden = doc.fidelity !== 'seed1974';
      if (!box.hidden) render(await ctx.call('reportInputs', [doc]), load);
    },
    fail(e) { $('report-inputs').textContent = errorText(e); },
  });
  whenComparison((list) => { $('erratum').textContent = erratumText(list); });
}
