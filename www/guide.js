// @ts-check
// "Reproduce the report": a step-by-step tour through the report's cases — Table 3-1 rows,
// App. B.2 cases, Table 3-5 rows (`Pads.guideSteps`). Each step loads its scenario into the
// page (a document change: validated, in the link, the controls show it) and shows the values
// the report printed beside the ones computed for the document on screen (`Pads.guideCompare`),
// with the difference and the core's explanation where they differ; an App. B.2 step draws
// the printed σ as rings on the attitude chart (the chart view's `b2_case`).

import { viewExtras } from './charts.js';
import { errorText } from './engine.js';
import { $, fillTable, fmt } from './tables.js';
import { invalidateAll, redraw, registerView } from './views.js';

/** @typedef {import('./pkg/pads_web.js').GuideStep} GuideStep */
/** @typedef {import('./pkg/pads_web.js').GuideComparison} GuideComparison */
/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */

/** The guide: its steps and the step shown (-1: closed). */
const guide = { steps: /** @type {GuideStep[]} */ ([]), at: -1 };

/** Decimals of a printed value's precision. @param {number} tol */
const decimals = (tol) => (tol === 0 ? 0 : tol >= 0.04 ? 2 : tol >= 0.004 ? 3 : tol >= 0.0004 ? 5 : 6);

/** @param {(number | null)[]} v @param {number} d */
const triple = (v, d) => v.map((x) => fmt(x, d)).join(' / ');

/** @param {GuideComparison} c */
function renderComparison(c) {
  const step = guide.steps[guide.at];
  // For the browser tests: the comparison on screen.
  window.padsGuide = { step: step.id, comparison: c };
  fillTable($('guide-rows'), c.rows.map((r) => {
    const d = decimals(r.printed.tolerance);
    const unit = r.printed.unit === 'deg' ? '°' : r.printed.unit === 'arcsec' ? '″' : r.printed.unit === 'deg/h' ? ' °/h' : '';
    return {
      cls: r.agrees ? 'agrees' : 'differs',
      cells: [
        { text: r.printed.quantity, th: true, note: r.printed.validated ? null : 'OCR reading not confirmed' },
        `${r.printed.text}${unit}`,
        `${triple(r.computed, d)}${unit}`,
        // (no "-0.00": a difference below the shown digits is 0)
        triple(r.difference.map((x) => (x === null ? null : Math.abs(x) < 0.5 * 10 ** -d ? 0 : x)), d),
        { text: r.agrees ? 'agrees' : 'differs', cls: r.agrees ? 'pass' : 'fail' },
      ],
    };
  }));
  const n = c.rows.length;
  $('guide-agreement').textContent = n === 0
    ? `The report printed no number for this case: "${step.printed_text}".`
    : `${c.agreeing} of ${n} printed value${n > 1 ? 's' : ''} reproduced within the printed precision.`;
  $('guide-explanation').textContent = c.explanation ? `Why they differ: ${c.explanation}` : '';
}

/** The step `i` into the page. @param {number} i @param {(doc: Scenario) => void} load */
function show(i, load) {
  guide.at = Math.max(0, Math.min(guide.steps.length - 1, i));
  const s = guide.steps[guide.at];
  $('guide-body').hidden = false;
  $('guide-start').hidden = true;
  $('guide-end').hidden = false;
  $('guide-counter').textContent = `Step ${guide.at + 1} of ${guide.steps.length} · ${s.group}`;
  $('guide-title').textContent = s.title;
  $('guide-description').textContent = s.description;
  $('guide-printed-text').textContent = s.printed_text ? `Printed: "${s.printed_text}"` : '';
  $('guide-prev').disabled = guide.at === 0;
  $('guide-next').disabled = guide.at === guide.steps.length - 1;
  $('guide-markers').textContent = s.b2_case
    ? `The attitude chart shows the printed σ of case ${s.b2_case} as rings in each axis's colour.` : '';
  fillTable($('guide-rows'), []);
  $('guide-agreement').textContent = 'Computing…';
  $('guide-explanation').textContent = '';
  load(structuredClone(s.scenario));
}

function end() {
  guide.at = -1;
  $('guide-body').hidden = true;
  $('guide-start').hidden = false;
  $('guide-end').hidden = true;
  invalidateAll();
  redraw();
}

/** @param {GuideStep[]} steps @param {(doc: Scenario) => void} load */
export function initGuide(steps, load) {
  guide.steps = steps;
  const card = $('card-guide');
  $('guide-count').textContent = `${steps.length} cases: ${['Table 3-1', 'App. B.2', 'Table 3-5']
    .map((g) => `${steps.filter((s) => s.group === g).length} of ${g}`).join(', ')}.`;
  $('guide-start').addEventListener('click', () => { show(0, load); $('guide-next').focus(); });
  $('guide-prev').addEventListener('click', () => show(guide.at - 1, load));
  $('guide-next').addEventListener('click', () => show(guide.at + 1, load));
  $('guide-end').addEventListener('click', () => { end(); $('guide-start').focus(); });
  card.addEventListener('keydown', (/** @type {KeyboardEvent} */ ev) => {
    if (guide.at < 0 || ev.target instanceof HTMLInputElement || ev.target instanceof HTMLSelectElement) return;
    if (ev.key === 'ArrowRight' && guide.at < steps.length - 1) { show(guide.at + 1, load); ev.preventDefault(); }
    if (ev.key === 'ArrowLeft' && guide.at > 0) { show(guide.at - 1, load); ev.preventDefault(); }
  });
  // The printed App. B.2 σ travel in the attitude chart's view while such a step is shown.
  viewExtras.set('attitude', () => {
    const s = guide.steps[guide.at];
    return s && s.b2_case ? { b2_case: s.b2_case } : {};
  });
  registerView({
    id: 'guide',
    card,
    key: (v) => [v.resolved, guide.at],
    async run(doc, ctx) {
      if (guide.at < 0) return;
      renderComparison(await ctx.call('guideCompare', [guide.steps[guide.at].id, doc]));
    },
    fail(e) { $('guide-agreement').textContent = errorText(e); },
  });
}
