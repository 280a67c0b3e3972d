// @ts-check
// The controls as a view of the document: what each control shows is the value the engine
// uses. A field the document leaves out shows the resolved value (from a preset, or the
// default) in its box, marked as derived; a preset select shows the preset whose values the
// document has — chosen by name or not (the default scenario's −90° boresight is "S", its gyro
// the report's case 1), "custom" when no preset matches. One function, `showResolved`, maps
// (document, resolved scenario) → controls; controls.js writes the document's own values.

import { getPath } from './doc-paths.js';
import { engine } from './engine.js';
import { state } from './state.js';
import { $ } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').ResolvedScenario} ResolvedScenario */
/** @typedef {import('./pkg/pads_web.js').GyroPresetInfo} GyroPresetInfo */
/** @typedef {import('./pkg/pads_web.js').Preset} Preset */

/** The report's cases: the document of each (JSON) → the case, for the "Report cases" select. */
const CASES = /** @type {Map<string, Preset>} */ (new Map());

/** A document path → the resolved scenario's value for it (absent: the control has none). */
const RESOLVED = /** @type {Record<string, (r: ResolvedScenario) => unknown>} */ ({
  'orbit.altitude_km': (r) => round(r.orbit.radius_km - r.orbit.earth_radius_km),
  'orbit.inclination_deg': (r) => r.orbit.inclination_deg,
  'orbit.raan_deg': (r) => r.orbit.raan_deg,
  sun_longitude_deg: (r) => r.sun_longitude_deg,
  'tracker.boresight_deg': (r) => r.tracker.boresight_deg,
  'tracker.gimbal_min_deg': (r) => r.tracker.gimbal_min_deg,
  'tracker.gimbal_max_deg': (r) => r.tracker.gimbal_max_deg,
  'tracker.mag_limit': (r) => r.tracker.mag_limit,
  'tracker.sun_exclusion_deg': (r) => r.tracker.sun_exclusion_deg,
  'tracker.earth_margin_deg': (r) => r.tracker.earth_margin_deg,
  'tracker.moon_exclusion_deg': (r) => r.tracker.moon_exclusion_deg ?? undefined,
  'tracker.cross_scan_fov_deg': (r) => r.tracker.cross_scan_fov_deg ?? undefined,
  'tracker.measurements_per_pass': (r) => r.tracker_kinds.passes.measurements_per_pass,
  'tracker.two_axis.inner_min_deg': (r) => r.tracker_kinds.two_axis.inner_min_deg,
  'tracker.two_axis.inner_max_deg': (r) => r.tracker_kinds.two_axis.inner_max_deg,
  'tracker.two_axis.update_period_s': (r) => r.tracker_kinds.two_axis.update_period_s,
  'gyro.sigma_v_arcsec_per_sqrt_s': (r) => r.gyro.sigma_v_arcsec_per_sqrt_s,
  'gyro.sigma_u_arcsec_per_s3_2': (r) => r.gyro.sigma_u_arcsec_per_s3_2,
  'filter.initial_bias_sigma_deg_per_h': (r) => r.filter.initial_bias_sigma_deg_per_h,
  'filter.duration_s': (r) => r.filter.duration_s,
  'filter.settle_s': (r) => r.filter.settle_s,
});

/** Rounds away the float noise of a difference (km to the metre). @param {number} x */
const round = (x) => Math.round(x * 1000) / 1000;

/**
 * The presets a select stands for: its value → the resolved figures it implies, and how to read
 * those figures from a resolved scenario. Filled by `initControlView` from the engine.
 * @type {{id: string, path: string, figures: (r: ResolvedScenario) => unknown, presets: Map<string, string>}[]}
 */
const SELECTS = [];

/** The figures as a comparable key. @param {unknown} v */
const key = (v) => JSON.stringify(v);

/**
 * Learns each preset's figures from the engine (a one-field document resolved per preset).
 * @param {GyroPresetInfo[]} gyros @param {Preset[]} cases the report's cases
 */
export async function initControlView(gyros, cases) {
  for (const c of cases) CASES.set(JSON.stringify(c.scenario), c);
  const resolve = async (/** @type {object} */ doc) => /** @type {ResolvedScenario} */ ((await engine.call('validate', [doc])).resolved);
  const options = (/** @type {string} */ id) => [...(/** @type {HTMLSelectElement} */ ($(id))).options].map((o) => o.value).filter((v) => v !== '');
  const orbitFigures = (/** @type {ResolvedScenario} */ r) => [r.orbit.radius_km, r.orbit.mu_km3_s2, r.orbit.earth_radius_km, r.orbit.inclination_deg];
  const boresightFigures = (/** @type {ResolvedScenario} */ r) => r.tracker.boresight_deg;
  // Every preset's resolution at once (the engine worker answers them in one go).
  const learn = (/** @type {string} */ id, /** @type {(p: string) => object} */ doc, /** @type {(r: ResolvedScenario) => unknown} */ figures) =>
    Promise.all(options(id).map(async (p) => /** @type {[string, string]} */ ([key(figures(await resolve(doc(p)))), p])));
  const [orbit, boresight] = await Promise.all([
    learn('orbit-preset', (p) => ({ orbit: { preset: p } }), orbitFigures),
    learn('boresight', (p) => ({ tracker: { boresight: p } }), boresightFigures),
  ]);
  SELECTS.push({ id: 'orbit-preset', path: 'orbit.preset', figures: orbitFigures, presets: new Map(orbit) });
  SELECTS.push({ id: 'boresight', path: 'tracker.boresight', figures: boresightFigures, presets: new Map(boresight) });
  const gyroFigures = (/** @type {ResolvedScenario} */ r) => [r.gyro.sigma_v_arcsec_per_sqrt_s, r.gyro.sigma_u_arcsec_per_s3_2, r.gyro.angle_white_noise_arcsec, r.gyro.quantization_arcsec];
  const gyro = new Map();
  for (const g of gyros) gyro.set(key([g.model.sigma_v_arcsec_per_sqrt_s, g.model.sigma_u_arcsec_per_s3_2, g.model.angle_white_noise_arcsec, g.model.quantization_arcsec]), g.preset);
  SELECTS.push({ id: 'gyro-preset', path: 'gyro.preset', figures: gyroFigures, presets: gyro });
}

/** The preset a select shows for the document and its resolution (its own value when the
 *  document names one). @param {string} id @returns {string | undefined} */
export function shownPreset(id) {
  const s = SELECTS.find((x) => x.id === id);
  if (!s) return undefined;
  const named = getPath(state.scenario, s.path);
  if (named !== undefined) return String(named);
  return state.resolved ? (s.presets.get(key(s.figures(state.resolved))) ?? '') : '';
}

/**
 * Choosing "custom" in a preset select keeps the values the preset gave (written into the
 * document, to edit from there) instead of falling back to the defaults.
 * @param {string} path the select's path @returns {[string, unknown][]} paths and values to set
 */
export function customValues(path) {
  const r = state.resolved;
  if (!r) return [];
  if (path === 'orbit.preset') return [['orbit.altitude_km', RESOLVED['orbit.altitude_km'](r)]];
  if (path === 'tracker.boresight') return [['tracker.boresight_deg', r.tracker.boresight_deg]];
  if (path === 'gyro.preset') {
    return [['gyro.sigma_v_arcsec_per_sqrt_s', r.gyro.sigma_v_arcsec_per_sqrt_s], ['gyro.sigma_u_arcsec_per_s3_2', r.gyro.sigma_u_arcsec_per_s3_2],
      ['gyro.angle_white_noise_arcsec', r.gyro.angle_white_noise_arcsec], ['gyro.quantization_arcsec', r.gyro.quantization_arcsec]];
  }
  return [];
}

/** The box the user is typing in (its text is theirs until they leave it); null after a load. */
let typingIn = /** @type {Element | null} */ (null);
/** @param {Element | null} el */
export function setTyping(el) {
  typingIn = el;
}

/** Shows the resolved values in the controls the document leaves empty, and the presets the
 *  document's values match. The box being typed in is left alone. */
export function showResolved() {
  const r = state.resolved;
  const focused = typingIn !== null && typingIn === document.activeElement ? typingIn : null;
  for (const el of /** @type {HTMLInputElement[]} */ ([...document.querySelectorAll('input[data-path]')])) {
    const path = /** @type {string} */ (el.dataset.path);
    const derived = el.dataset.kind !== 'symmetric' && getPath(state.scenario, path) === undefined && r !== null && RESOLVED[path] !== undefined;
    const value = derived && r ? RESOLVED[path](r) : undefined;
    const show = derived && value !== undefined && value !== null;
    el.classList.toggle('derived', show);
    if (show && el !== focused) el.value = String(value);
  }
  // The gimbal freedom ±G of limits the document leaves to the default.
  const g = /** @type {HTMLInputElement} */ ($('gimbal-freedom'));
  const limitsDerived = r !== null && getPath(state.scenario, 'tracker.gimbal_min_deg') === undefined
    && getPath(state.scenario, 'tracker.gimbal_max_deg') === undefined && r.tracker.gimbal_min_deg === -r.tracker.gimbal_max_deg;
  g.classList.toggle('derived', limitsDerived);
  if (limitsDerived && r && g !== focused) g.value = String(r.tracker.gimbal_max_deg);
  // The report case whose document this is (a link or a reload of a case shows the case).
  const sel = /** @type {HTMLSelectElement} */ ($('preset'));
  const c = CASES.get(JSON.stringify(state.scenario));
  if (sel !== document.activeElement || c) sel.value = c ? c.id : '';
  $('preset-printed').textContent = c ? `Report: ${c.printed}` : '';
  for (const s of SELECTS) {
    const sel = /** @type {HTMLSelectElement} */ ($(s.id));
    if (sel !== focused) sel.value = shownPreset(s.id) ?? '';
  }
}
