// @ts-check
// Availability views: the summary (sightings per orbit, gaps, period, catalog, rejections),
// the 1974-vs-corrected comparison, the sky map and the sightings-along-the-orbit chart.

import { ChartView } from './charts.js';
import { errorText } from './engine.js';
import { pinOverlay } from './pins.js';
import { state } from './state.js';
import { availabilityText } from './interpret.js';
import { $, fillTable, fmt } from './tables.js';
import { registerChart, registerView } from './views.js';

/** @typedef {import('./pkg/pads_web.js').AvailabilityResult} AvailabilityResult */
/** @typedef {import('./pkg/pads_web.js').FidelitySummary} FidelitySummary */

/** @param {AvailabilityResult} a */
function renderSummary(a) {
  $('sighting-count').textContent = String(a.sightings.length);
  $('max-gap').textContent = `${fmt(a.gaps.max_deg, 2)}° (${fmt(a.gaps.max_s / 60, 1)} min)`;
  $('mean-gap').textContent = `${fmt(a.gaps.mean_deg, 2)}°`;
  $('period').textContent = `${fmt(a.orbit_period_s, 1)} s`;
  $('catalog-info').textContent = `${a.catalog.name}, ${a.catalog.star_count} stars`;
  const r = a.rejections;
  $('rejections').textContent = `mag ${r.magnitude}, sun ${r.sun}, gimbal ${r.gimbal}, earth ${r.earth}, moon ${r.moon}`;
  $('interpret-availability').textContent = availabilityText(a);
}

/** @param {FidelitySummary[]} list */
function renderComparison(list) {
  const label = { seed1974: '1974 program', corrected: 'corrected' };
  fillTable($('comparison'), list.map((c) => [{ text: label[c.fidelity], th: true }, c.catalog, c.count,
    `${fmt(c.max_gap_deg, 2)}°`, `${fmt(c.mean_gap_deg, 2)}°`, `${fmt(c.orbit_period_s, 1)} s`,
    `${c.mean_sigma_arcsec.map((x) => fmt(x, 2)).join(' / ')} ″`,
    `${fmt(Math.max(...c.final_bias_sigma_deg_per_h), 4)} °/h`]));
}

/** Listeners of a new 1974-vs-corrected comparison (the erratum paragraph, report-mode.js). */
const onComparison = /** @type {((list: FidelitySummary[]) => void)[]} */ ([]);

/** Calls `f` with every comparison drawn. @param {(list: FidelitySummary[]) => void} f */
export function whenComparison(f) {
  onComparison.push(f);
}

/** Listeners of a new availability result (the sightings table). */
const onAvailability = /** @type {((a: AvailabilityResult) => void)[]} */ ([]);

/** Calls `f` with every availability result drawn. @param {(a: AvailabilityResult) => void} f */
export function whenAvailability(f) {
  onAvailability.push(f);
}

export function initAvailability() {
  const card = $('card-summary');
  registerView({
    id: 'availability',
    card,
    async run(doc, ctx) {
      const a = await ctx.call('availability', [doc]);
      state.availability = a;
      renderSummary(a);
      for (const f of onAvailability) f(a);
    },
    fail(e) { $('sighting-count').textContent = errorText(e); },
  });
  registerChart(new ChartView('sky', 0.52), 'skyMapSvg');
  registerChart(new ChartView('gaps', 0.55), 'gapChartOverlaySvg', pinOverlay());
}

/** The 1974-vs-corrected comparison (two more availability and covariance runs: after the
 *  cheaper views). */
export function initFidelityComparison() {
  registerView({
    id: 'comparison',
    card: $('card-summary'),
    async run(doc, ctx) {
      const list = await ctx.call('fidelityComparison', [doc]);
      renderComparison(list);
      for (const f of onComparison) f(list);
    },
    fail(e) { fillTable($('comparison'), [[{ text: errorText(e), colspan: 8 }]]); },
  });
}
