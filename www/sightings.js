// @ts-check
// The sightings table (one row per sighting of the orbit) and its CSV/JSON downloads.

import { download, csvCell } from './charts-io.js';
import { whenAvailability } from './availability.js';
import { tableDownloads } from './charts.js';
import { state } from './state.js';
import { $, fillTable, fmt } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').AvailabilityResult} AvailabilityResult */

/** @param {AvailabilityResult} a */
function render(a) {
  fillTable($('sightings'), a.sightings.map((s, i) => [i + 1, fmt(s.t_s, 1), fmt(s.orbit_angle_deg, 3),
    fmt(s.gimbal_relative_deg, 2), s.crossing, s.star.name, fmt(s.star.mag, 2), fmt(s.gap_after_deg, 2),
    fmt(s.margins.sun_deg, 1)]));
}

/** @param {AvailabilityResult} a */
function sightingsCsv(a) {
  const head = ['index', 't_s', 'orbit_angle_deg', 'gimbal_deg', 'gimbal_relative_deg', 'crossing', 'star_id', 'star_name', 'mag', 'gap_after_deg', 'margin_gimbal_deg', 'margin_sun_deg', 'margin_earth_deg', 'margin_moon_deg', 'pass_duration_s'];
  const rows = a.sightings.map((s, i) => [i + 1, s.t_s, s.orbit_angle_deg, s.gimbal_deg, s.gimbal_relative_deg, s.crossing, s.star.id, s.star.name, s.star.mag, s.gap_after_deg, s.margins.gimbal_deg, s.margins.sun_deg, s.margins.earth_deg, s.margins.moon_deg, s.pass_duration_s].map(csvCell).join(','));
  return [head.join(','), ...rows].join('\n') + '\n';
}

export function initSightings() {
  const ids = ['download-sightings-csv', 'download-sightings-json'];
  tableDownloads(ids, false);
  whenAvailability((a) => {
    render(a);
    tableDownloads(ids, true);
  });
  $('download-sightings-csv').addEventListener('click', () => {
    if (state.availability) download('pads-sightings.csv', 'text/csv', sightingsCsv(state.availability));
  });
  $('download-sightings-json').addEventListener('click', () => {
    if (state.availability) download('pads-availability.json', 'application/json', JSON.stringify(state.availability, null, 2));
  });
}
