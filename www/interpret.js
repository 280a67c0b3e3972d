// @ts-check
// One or two sentences under a result card that say what it means, from the card's own numbers:
// where the availability is lost, which axis is worst and why, what in the budget would move
// the verdict, why a tracker kind with more measurements can still be worse. Pure functions of
// the engine's results (no DOM), so each sentence is checked against the numbers it quotes.

/** @typedef {import('./pkg/pads_web.js').AvailabilityResult} AvailabilityResult */
/** @typedef {import('./pkg/pads_web.js').CovarianceResult} CovarianceResult */
/** @typedef {import('./pkg/pads_web.js').BudgetResult} BudgetResult */
/** @typedef {import('./pkg/pads_web.js').CompareResult} CompareResult */

const AXES = ['roll', 'pitch', 'yaw'];
const f = (/** @type {number} */ x, /** @type {number} */ d) => x.toFixed(d);

/** The availability card. @param {AvailabilityResult} a */
export function availabilityText(a) {
  const r = a.rejections;
  const causes = /** @type {[string, number][]} */ ([['the magnitude limit', r.magnitude], ['the sun exclusion', r.sun], ['the gimbal limits', r.gimbal], ['the earth', r.earth], ['the moon', r.moon]]);
  const [cause, count] = causes.reduce((m, c) => (c[1] > m[1] ? c : m));
  const gap = `The longest gap is ${f(a.gaps.max_deg, 1)}° of orbit (${f(a.gaps.max_s / 60, 1)} min): for that long the gyros alone carry the attitude, which is where the attitude σ peaks.`;
  return count > 0 ? `${gap} Most candidate stars are lost to ${cause} (${count}): that is the strongest lever on the count.` : gap;
}

/** The attitude card. @param {CovarianceResult} c */
export function attitudeText(c) {
  const m = c.mean_sigma_arcsec;
  const worst = m.indexOf(Math.max(...m));
  const best = m.indexOf(Math.min(...m));
  return `${AXES[worst][0].toUpperCase()}${AXES[worst].slice(1)} is the worst axis (${f(m[worst], 2)}″ mean after settling, ${f(m[worst] / m[best], 1)}× ${AXES[best]}): `
    + 'σ grows between star updates at the rate the gyro noise and the bias uncertainty set, and each update pulls it down only along the directions that star measures.';
}

/**
 * The budget card: the verdict, and what halving the largest contribution on the worst axis would do.
 * @param {BudgetResult} b
 */
export function budgetText(b) {
  const margin = b.margin_arcsec;
  const worst = margin.indexOf(Math.min(...margin));
  const top = b.rows.reduce((m, r) => (r.sigma_arcsec[worst] > m.sigma_arcsec[worst] ? r : m));
  const t = b.total_arcsec[worst];
  const s = top.sigma_arcsec[worst];
  const halved = Math.sqrt(Math.max(0, t * t - s * s + (s / 2) * (s / 2)));
  const failing = AXES.filter((_, i) => !b.meets_goal[i]);
  const verdict = failing.length === 0
    ? `Meets the ${f(b.goal_arcsec, 2)}″ goal on every axis; the least margin is ${AXES[worst]} (${f(margin[worst], 2)}″).`
    : `Fails the ${f(b.goal_arcsec, 2)}″ goal in ${failing.join(', ')}.`;
  return `${verdict} The largest term on ${AXES[worst]} is ${top.name} (${f(s, 2)}″ of ${f(t, 2)}″ RSS): halving it would give ${f(halved, 2)}″.`;
}

/**
 * The tracker comparison: a kind with more measurements than the single gimbal that is still
 * worse on some axis (the two-axis gimbal taking the brightest star keeps measuring similar
 * directions, so one axis — often pitch — is rarely observed).
 * @param {CompareResult} r
 */
export function compareText(r) {
  const single = r.kinds.find((k) => k.kind === 'single_gimbal');
  const out = [];
  for (const k of r.kinds) {
    if (!single || k === single || k.sightings_per_orbit <= single.sightings_per_orbit) continue;
    const worse = AXES.filter((_, i) => k.mean_sigma_arcsec[i] > single.mean_sigma_arcsec[i]);
    if (worse.length === 0) continue;
    const times = f(k.sightings_per_orbit / single.sightings_per_orbit, 1);
    out.push(k.kind === 'two_axis'
      ? `The two-axis gimbal makes ${times}× the single gimbal's measurements but its ${worse.join(' and ')} σ is worse: `
        + 'what matters is which directions the stars measure, not how many updates there are — taking the brightest star keeps measuring nearly the same direction and leaves an axis poorly observed; the best-conditioned selection avoids it.'
      : `The fixed heads make ${times}× the single gimbal's measurements but their ${worse.join(' and ')} σ is worse: `
        + 'a head measures poorly about its own boresight (its roll noise-equivalent angle); a second head at a wide angle, or a better NEA, removes it.');
  }
  return out.join(' ');
}
