// @ts-check
// The verdict at a glance: a bar above the results (sticky on a wide screen, at the top of the
// results on a phone) with pass/fail per axis against the budget's goal (colour and text), the
// largest gap, the sightings per orbit and the mean σ — the engine's `summary` of the design
// (the figures of `pads batch`), updated with every revision. Also the section navigation.

import { errorText } from './engine.js';
import { $, fmt } from './tables.js';
import { registerView } from './views.js';

/** @typedef {import('./pkg/pads_web.js').PointAnalysis} PointAnalysis */

const AXES = ['roll', 'pitch', 'yaw'];

/** The verdict's text parts (also what the tests read). @param {PointAnalysis} s */
export function verdictParts(s) {
  const b = s.budget;
  const a = s.availability;
  const c = s.covariance;
  return {
    pass: b ? b.meets_goal.every(Boolean) : null,
    axes: AXES.map((axis, i) => ({
      axis,
      pass: b ? b.meets_goal[i] : null,
      total: b ? b.total_arcsec[i] : null,
    })),
    goal: b ? b.goal_arcsec : null,
    maxGap: `${fmt(a.max_gap_deg, 1)}° (${fmt(a.max_gap_s / 60, 1)} min)`,
    sightings: a.sightings_per_orbit,
    meanSigma: c ? c.mean_sigma_arcsec.map((x) => fmt(x, 2)).join(' / ') : '—',
  };
}

/** @param {PointAnalysis} s */
function render(s) {
  const v = verdictParts(s);
  const bar = $('verdict');
  bar.classList.toggle('pass', v.pass === true);
  bar.classList.toggle('fail', v.pass === false);
  $('verdict-overall').textContent = v.pass === null ? 'no budget' : v.pass ? 'PASS' : 'FAIL';
  $('verdict-goal').textContent = v.goal === null ? '' : `goal ${fmt(v.goal, 2)}″ per axis:`;
  const list = $('verdict-axes');
  list.textContent = '';
  for (const a of v.axes) {
    const li = document.createElement('li');
    li.dataset.axis = a.axis;
    li.className = a.pass === null ? '' : a.pass ? 'pass' : 'fail';
    // Colour and text: the mark and the word say it without the colour.
    li.textContent = a.pass === null ? `${a.axis} —` : `${a.axis} ${a.pass ? '✓ pass' : '✗ fail'} ${fmt(a.total, 2)}″`;
    list.appendChild(li);
  }
  $('verdict-gap').textContent = v.maxGap;
  $('verdict-sightings').textContent = String(v.sightings);
  $('verdict-sigma').textContent = `${v.meanSigma} ″`;
  $('verdict-error').textContent = '';
  bar.dataset.state = 'ok';
}

export function initVerdict() {
  registerView({
    id: 'verdict',
    card: $('verdict'),
    async run(doc, ctx) {
      render(await ctx.call('summary', [doc]));
    },
    fail(e) {
      const bar = $('verdict');
      bar.classList.remove('pass', 'fail');
      bar.dataset.state = 'error';
      $('verdict-overall').textContent = '—';
      $('verdict-error').textContent = errorText(e);
    },
  });
}
