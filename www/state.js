// @ts-check
// The page's state: the scenario document being edited (the single source of truth of the
// controls), the last valid document (its results are on screen), the revision counters the
// browser tests and benchmarks wait on, and the results kept for the downloads.
// `window.padsState` is this object (for the console and the tests).

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').AvailabilityResult} AvailabilityResult */
/** @typedef {import('./pkg/pads_web.js').CovarianceResult} CovarianceResult */
/** @typedef {import('./pkg/pads_web.js').CompareResult} CompareResult */
/** @typedef {import('./pkg/pads_web.js').MonteCarloResult} MonteCarloResult */
/** @typedef {import('./pkg/pads_web.js').CatalogInfo} CatalogInfo */

export const state = {
  /** the document being edited (may be invalid) */
  scenario: /** @type {Scenario} */ ({}),
  /** the engine's resolution of the last document that validated (what the controls show for
   *  the fields the document leaves out: control-view.js) */
  resolved: /** @type {import('./pkg/pads_web.js').ResolvedScenario | null} */ (null),
  /** the last document that validated and was drawn */
  lastValid: /** @type {Scenario | null} */ (null),
  /** bumped on every accepted edit */
  revision: 0,
  /** the revision whose every view is drawn */
  renderedRevision: 0,
  availability: /** @type {AvailabilityResult | null} */ (null),
  covariance: /** @type {CovarianceResult | null} */ (null),
  compare: /** @type {{result: CompareResult, doc: string, baseline: {name: string, result: CompareResult} | null} | null} */ (null),
  montecarlo: /** @type {{result: MonteCarloResult, doc: string} | null} */ (null),
  /** the loaded user catalog: its CSV text, name, summary, and whether it is kept */
  userCatalog: /** @type {{name: string, text: string, info: CatalogInfo, stored: boolean} | null} */ (null),
  /** the last pass's timings (views.js) */
  breakdown: /** @type {Record<string, any> | null} */ (null),
};

window.padsState = state;
