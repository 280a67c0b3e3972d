// @ts-check
// Covariance views: the summary (mean σ after settling, final bias σ, updates), the attitude σ
// history chart (report Fig. 3-5), the gyro chart (Fig. 3-3, which depends on the gyro model
// only), and the covariance history's CSV/JSON downloads.

import { download } from './charts-io.js';
import { ChartView, tableDownloads } from './charts.js';
import { errorText } from './engine.js';
import { attitudeText } from './interpret.js';
import { pinOverlay } from './pins.js';
import { withTrace } from './simulation.js';
import { state } from './state.js';
import { $, csvText, fmt } from './tables.js';
import { registerChart, registerView } from './views.js';

/** @typedef {import('./pkg/pads_web.js').CovarianceResult} CovarianceResult */

/** @param {CovarianceResult} c */
function render(c) {
  const f = (/** @type {number[]} */ v) => v.map((x) => fmt(x, 2)).join(' / ');
  $('cov-mean').textContent = `${f(c.performance.mean_sigma_arcsec)} ″`;
  $('cov-bias').textContent = `${c.final_bias_sigma_deg_per_h.map((x) => fmt(x, 4)).join(' / ')} °/h`;
  $('cov-updates').textContent = `${c.updates} (${c.sightings_per_period} per ${fmt(c.period_s, 0)} s)`;
  $('interpret-attitude').textContent = attitudeText(c);
}

/** @param {CovarianceResult} c */
function covarianceCsv(c) {
  const head = ['t_s', 'sighting_index', 'period_index', 'gimbal_deg', 'pre_roll_arcsec', 'pre_pitch_arcsec', 'pre_yaw_arcsec', 'post_roll_arcsec', 'post_pitch_arcsec', 'post_yaw_arcsec', 'pre_rss_arcsec', 'post_rss_arcsec', 'bias_roll_deg_per_h', 'bias_pitch_deg_per_h', 'bias_yaw_deg_per_h'];
  return csvText(head, c.history.map((r) => [r.t_s, r.sighting_index, r.period_index, r.gimbal_deg, ...r.pre_sigma_arcsec, ...r.post_sigma_arcsec, r.pre_rss_arcsec, r.post_rss_arcsec, ...r.post_bias_sigma_deg_per_h]));
}

const COV_DOWNLOADS = ['download-covariance-csv', 'download-covariance-json'];

export function initCovariance() {
  tableDownloads(COV_DOWNLOADS, false);
  const attitude = new ChartView('attitude', 0.55);
  registerChart(attitude, 'attitudeHistoryOverlaySvg', withTrace(attitude, pinOverlay()));
  registerView({
    id: 'covariance',
    card: $('card-attitude'),
    async run(doc, ctx) {
      const c = await ctx.call('covariance', [doc]);
      state.covariance = c;
      render(c);
      tableDownloads(COV_DOWNLOADS, true);
    },
    fail(e) {
      state.covariance = null;
      tableDownloads(COV_DOWNLOADS, false);
      $('cov-mean').textContent = errorText(e);
    },
  });
  // The gyro chart depends on the resolved gyro model only.
  registerChart(new ChartView('gyro', 0.42), 'gyroCurveOverlaySvg', pinOverlay((v) => v.resolved && v.resolved.gyro));
  $('download-covariance-csv').addEventListener('click', () => {
    if (state.covariance) download('pads-covariance.csv', 'text/csv', covarianceCsv(state.covariance));
  });
  $('download-covariance-json').addEventListener('click', () => {
    if (state.covariance) download('pads-covariance.json', 'application/json', JSON.stringify(state.covariance, null, 2));
  });
}
