// @ts-check
// Help in place: a "?" button beside every scenario control (`data-help-for` = the document
// path it edits) opens a short explanation under the control — what the quantity is physically
// (the engine's rule description), where it comes from in the 1974 report, typical values of
// real hardware, and what raising it does to the results. Keyboard (Enter / Space, Escape
// closes) and touch reachable; one open at a time.

import { $ } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').RuleDoc} RuleDoc */

/**
 * What the rules do not say: the report's section, typical values, the effect of raising it.
 * @type {Record<string, {what?: string, report: string, typical: string, raise: string}>}
 */
export const HELP = {
  name: { what: 'a name for this design: shown in the title, the pins, the exports', report: '—', typical: '"GEO baseline, ±45°"', raise: 'no effect on the results' },
  'orbit.preset': { what: 'the orbit as one of the report\'s cases or a modern one', report: 'report §3 (synchronous orbit); LOOK1 inputs', typical: 'GEO for the report\'s mission; LEO 500 km sun-synchronous for most small satellites today', raise: 'a lower orbit turns faster (shorter period, more sightings per hour) but the earth blocks more of the sky' },
  'orbit.altitude_km': { report: 'report §3: 35 786 km (synchronous)', typical: '500–800 km (LEO), 20 200 km (GNSS), 35 786 km (GEO)', raise: 'a higher orbit: a smaller earth disc (more sky visible), a slower orbit rate, longer gaps in time' },
  'orbit.inclination_deg': { report: 'report: equatorial GEO (0°)', typical: '0° (GEO), 51.6° (ISS), 97–98° (sun-synchronous)', raise: 'changes where the orbit normal points, hence which stars the gimbal sweeps and where the sun falls' },
  'orbit.raan_deg': { report: '—', typical: 'any; for sun-synchronous orbits it sets the local time of the node', raise: 'turns the orbit about the pole: moves the sun relative to the orbit plane' },
  sun_longitude_deg: { report: 'report Table 3-1: spring, summer, winter seasons', typical: '0 spring, 90 summer, 180 autumn, 270 winter', raise: 'moves the sun along the ecliptic: the sun-excluded part of the sky moves with the season' },
  epoch_utc: { what: 'the date and time of the start of the run: the sun and the moon from an almanac, the sky moving during the run', report: 'not in the report (it used fixed seasons)', typical: 'the launch window or any date of the mission', raise: 'a later date moves the sun about 1° per day' },
  catalog: { what: 'which star catalog the tracker can see', report: 'report: its own 1974 list (about 250 stars, S-20 magnitudes)', typical: 'Hipparcos (V) for a modern analysis; the 1974 list to reproduce the report', raise: '—' },
  'tracker.boresight': { what: 'the direction of the tracker\'s gimbal axis in the orbit frame', report: 'report Table 3-1: zenith, 45°N, N, 45°S, S', typical: 'S (−90°): the report\'s baseline, the gimbal plane along the orbit normal', raise: 'tilting toward the orbit normal sweeps a different band of sky' },
  'tracker.boresight_deg': { report: 'report Table 3-1 boresights', typical: '−90° (S) … +90° (N)', raise: 'tilts the gimbal plane from zenith toward the orbit normal' },
  'tracker.gimbal_max_deg': { report: 'report Table 3-1: ±20°, ±30°, ±45°', typical: '±20° to ±45° for a gimballed tracker', raise: 'more gimbal freedom sees more stars per orbit: shorter gaps, a smaller σ; more mass and a larger mechanism' },
  'tracker.gimbal_min_deg': { report: 'report Table 3-1', typical: '−20° to −45°', raise: 'a more negative lower limit widens the band the gimbal sweeps' },
  'tracker.mag_limit': { report: 'report Table 3-1: magnitude 3.5 and 4.0', typical: '3.5–4 (1970s image dissector); 6–7 for modern CCD/CMOS trackers', raise: 'a fainter limit (larger number) sees many more stars: shorter gaps, a smaller attitude σ' },
  'tracker.sun_exclusion_deg': { report: 'report LOOK1: 45°', typical: '25–45° (with a baffle); fixed-head trackers 30–45°', raise: 'a larger exclusion blinds the tracker over more of the orbit: longer gaps' },
  'tracker.earth_margin_deg': { report: 'report LOOK1: the earth disc', typical: '0–20° beyond the limb (atmosphere, earth-shine)', raise: 'a larger margin blocks more sky near the earth' },
  'tracker.moon_exclusion_deg': { report: 'not in the report', typical: '10–25°', raise: 'a larger exclusion blinds the tracker near the moon (needs a date)' },
  'tracker.noise_arcsec': { what: '1σ noise of each measured star angle (cross-scan and along-scan)', report: 'report App. B.2: 1–5″; Table 3-2 tracker noise', typical: '1–5″ per axis (modern trackers 1–10″ cross-boresight per star)', raise: 'a noisier tracker: a larger σ after every update' },
  'tracker.kind': { what: 'the instrument: the report\'s single-axis gimbal, a two-axis gimbal or fixed heads', report: 'the report studies the single-axis gimbal', typical: 'fixed heads for most spacecraft today', raise: '—' },
  'tracker.cross_scan_fov_deg': { report: 'report §2: the image dissector\'s field', typical: '1–8°', raise: 'a wider field sees each star for longer: more measurements per pass' },
  'tracker.measurements_per_pass': { report: 'report §2 (one measurement per star crossing)', typical: '1–10', raise: 'more measurements per crossing: a smaller σ after each pass' },
  'tracker.two_axis.inner_min_deg': { report: 'not in the report', typical: '−10° to −30°', raise: 'a wider inner gimbal reaches more stars off the gimbal plane' },
  'tracker.two_axis.inner_max_deg': { report: 'not in the report', typical: '+10° to +30°', raise: 'a wider inner gimbal reaches more stars off the gimbal plane' },
  'tracker.two_axis.update_period_s': { report: 'not in the report', typical: '60–600 s', raise: 'longer between star acquisitions: the gyros carry the attitude longer, a larger σ' },
  'tracker.two_axis.selection': { what: 'which star the two-axis tracker chooses at each update', report: 'not in the report', typical: 'best-conditioned (the star that most reduces the attitude uncertainty)', raise: 'the brightest star is often near the same direction every time, which leaves one axis (often pitch) poorly observed' },
  'gyro.preset': { what: 'a gyro grade: the report\'s case 1 or a modern unit from its datasheet', report: 'report Table 3-4, App. B.2', typical: 'tactical MEMS (STIM300), FOG (Astrix 200), navigation grade', raise: '—' },
  'gyro.sigma_v_arcsec_per_sqrt_s': { report: 'report Table 3-4, App. B.2 σ_v', typical: '0.1″/√s (report case 1); 0.0006–0.003 (FOG); 0.15–0.5 (MEMS)', raise: 'a noisier gyro: the attitude σ grows faster between star updates' },
  'gyro.arw_deg_per_sqrt_h': { report: 'datasheet angle random walk', typical: '0.0001–0.005 °/√h (FOG); 0.15 °/√h (STIM300)', raise: 'the same as σ_v = 60 × ARW' },
  'gyro.sigma_u_arcsec_per_s3_2': { report: 'report Table 3-4, App. B.2 σ_u', typical: '3e-5 ″/s^1.5 (report case 1); 1e-7–1e-5 (FOG)', raise: 'a wandering bias: the bias estimate settles higher, the σ between updates grows faster' },
  'gyro.rrw_deg_per_h3_2': { report: 'datasheet rate random walk', typical: '0.001–0.1 °/h^1.5', raise: 'the same as σ_u = RRW ÷ 60' },
  'gyro.bias_stability_deg_per_h': { report: 'datasheet bias (in-run) stability', typical: '0.001–0.05 °/h (FOG); 0.5 °/h (STIM300)', raise: 'a larger bias instability acts like a larger σ_u' },
  'filter.initial_attitude_sigma_arcsec': { report: 'report App. B.2: initial attitude σ', typical: '10–100″ (after coarse acquisition)', raise: 'a larger initial σ takes longer to settle; after settling it does not matter' },
  'filter.initial_bias_sigma_deg_per_h': { report: 'report App. B.2: initial bias σ', typical: '0.01–1 °/h', raise: 'a larger initial bias σ settles more slowly' },
  'filter.duration_s': { report: 'report: 24 h runs', typical: '1 day; up to 30 days with a date (the sky moves)', raise: 'a longer run covers more of the year\'s geometry' },
  'filter.settle_s': { report: 'report: the mean after the first hours', typical: '6 h', raise: 'a later start of the measured window excludes more of the initial transient' },
  'tracker.heads[].boresight_body': { what: 'where the head points, as a vector in the body frame (x_r along −velocity, y_r orbit normal, z_r nadir)', report: 'not in the report (fixed heads)', typical: 'away from the sun and the earth: e.g. [0, ±0.7, −0.7] (zenith-ward, off the orbit plane)', raise: '—' },
  'tracker.heads[].fov_deg': { report: 'not in the report', typical: '8–25° full cone', raise: 'a wider field holds more stars (fewer outages) with a larger noise per star' },
  'tracker.heads[].mag_limit': { report: 'not in the report', typical: '5.5–7 (modern CMOS heads)', raise: 'a fainter limit: more stars in the field, fewer "too few stars" outages' },
  'tracker.heads[].min_stars': { report: 'not in the report', typical: '2–4 for a lost-in-space solution, 1–2 tracking', raise: 'more stars needed: more outages in sparse sky' },
  'tracker.heads[].nea_cross_arcsec': { report: 'not in the report', typical: '1–10″ (datasheet noise-equivalent angle, cross-boresight)', raise: 'a noisier head: a larger attitude σ after each update' },
  'tracker.heads[].nea_roll_arcsec': { report: 'not in the report', typical: '10–60″ about the boresight (6–10 × the cross value)', raise: 'a larger roll noise about this head\'s boresight; a second head at an angle removes it' },
  'tracker.heads[].update_period_s': { report: 'not in the report', typical: '0.1–1 s (1–10 Hz) for modern heads; longer to model a slow filter', raise: 'fewer updates: the gyros carry the attitude longer' },
  'tracker.heads[].sun_exclusion_deg': { report: 'not in the report', typical: '25–45°', raise: 'a larger exclusion blinds the head over more of the orbit' },
  'tracker.heads[].earth_margin_deg': { report: 'not in the report', typical: '10–30° beyond the limb', raise: 'a larger margin blinds the head near the earth more often' },
  'tracker.heads[].moon_exclusion_deg': { report: 'not in the report', typical: '10–20°', raise: 'a larger exclusion blinds the head near the moon (needs a date)' },
  fidelity: { what: 'corrected analysis, or the 1974 program\'s arithmetic with its defects', report: 'the report\'s PADSCO as printed (the gimbal angle in degrees fed to sin/cos)', typical: 'corrected for design work; 1974 to reproduce the printed tables', raise: '—' },
};

let open = /** @type {HTMLButtonElement | null} */ (null);

/** @param {HTMLButtonElement} button */
function close(button) {
  button.setAttribute('aria-expanded', 'false');
  const panel = document.getElementById(/** @type {string} */ (button.getAttribute('aria-controls')));
  if (panel) panel.hidden = true;
  if (open === button) open = null;
}

/**
 * Adds the help buttons and their panels to every scenario control.
 * @param {Map<string, RuleDoc>} rules the engine's rules (units, ranges, descriptions)
 */
export function initHelp(rules) {
  addHelpButtons(rules);
  // The heads editor renders its fields again with the document: their buttons follow.
  new MutationObserver(() => addHelpButtons(rules)).observe($('controls'), { childList: true, subtree: true });
  document.addEventListener('keydown', (ev) => {
    if (ev.key === 'Escape' && open) {
      const b = open;
      close(b);
      b.focus();
    }
  });
  $('controls').classList.add('with-help');
}

/** The help of a path: a head's field (`tracker.heads.1.fov_deg`) is the heads' `tracker.heads[].fov_deg`. @param {string} path */
const helpKey = (path) => path.replace(/\.(\d+)\./g, '[].');

/** A help button and its panel for every control that has none yet. @param {Map<string, RuleDoc>} rules */
function addHelpButtons(rules) {
  for (const el of /** @type {HTMLElement[]} */ ([...document.querySelectorAll('#controls [data-path]')])) {
    const path = /** @type {string} */ (el.dataset.path);
    const key = helpKey(path);
    const help = HELP[key];
    const field = el.closest('.field');
    if (!help || !field || field.querySelector(`.help-button[data-help-for="${path}"]`)) continue;
    const rule = rules.get(el.dataset.rule || key) || rules.get(`${key}[]`);
    const label = field.querySelector('label')?.textContent?.trim() || path;
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'help-button';
    button.textContent = '?';
    button.dataset.helpFor = path;
    button.setAttribute('aria-label', `Help: ${label}`);
    button.setAttribute('aria-expanded', 'false');
    const panel = document.createElement('div');
    panel.className = 'help';
    panel.id = `${el.id}-help`;
    panel.hidden = true;
    panel.setAttribute('role', 'note');
    button.setAttribute('aria-controls', panel.id);
    const line = (/** @type {string} */ head, /** @type {string} */ text) => {
      const p = document.createElement('p');
      const b = document.createElement('strong');
      b.textContent = `${head}: `;
      p.append(b, text);
      panel.appendChild(p);
    };
    line(label, help.what || rule?.description || path);
    if (rule) line('Allowed', `${rule.allowed}; default ${rule.default}`);
    line('In the report', help.report);
    line('Typical', help.typical);
    line('Raising it', help.raise);
    const path_ = document.createElement('p');
    path_.className = 'hint';
    path_.textContent = `document path: ${path}`;
    panel.appendChild(path_);
    button.addEventListener('click', () => {
      const show = button.getAttribute('aria-expanded') !== 'true';
      if (open && open !== button) close(open);
      button.setAttribute('aria-expanded', String(show));
      panel.hidden = !show;
      open = show ? button : null;
    });
    button.addEventListener('keydown', (ev) => { if (ev.key === 'Escape') close(button); });
    // After the unit, so that the grid keeps label | box | unit | ? on one row.
    const unit = el.nextElementSibling?.classList.contains('unit') ? el.nextElementSibling : null;
    (unit || el).after(button);
    field.appendChild(panel);
  }
}
