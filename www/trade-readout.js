// @ts-check
// The trade study view's readout (every metric of the point under the cursor) and its grid as
// CSV/JSON: what trade-view.js shows and downloads, as functions of the study's plan and points.

import { csvCell } from './charts-io.js';
import { $ } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').TradePlan} TradePlan */
/** @typedef {import('./pkg/pads_web.js').TradePoint} TradePoint */
/** @typedef {import('./pkg/pads_web.js').TradeReadout} TradeReadout */
/** @typedef {import('./pkg/pads_web.js').TradeMetric} TradeMetric */

/** The metrics, their labels and units, in the order the readout lists them. */
export const METRICS = /** @type {{name: TradeMetric, label: string, unit: string}[]} */ ([
  { name: 'budget_total_arcsec', label: 'Budget total', unit: 'arcsec' },
  { name: 'margin_arcsec', label: 'Margin to the goal', unit: 'arcsec' },
  { name: 'pass', label: 'Meets the goal', unit: '' },
  { name: 'mean_sigma_arcsec', label: 'Mean attitude σ', unit: 'arcsec' },
  { name: 'rss_mean_sigma_arcsec', label: 'RSS of mean σ', unit: 'arcsec' },
  { name: 'worst_sigma_arcsec', label: 'Worst pre-update σ', unit: 'arcsec' },
  { name: 'final_bias_sigma_deg_per_h', label: 'Final bias σ', unit: 'deg/h' },
  { name: 'sightings_per_orbit', label: 'Sightings per orbit', unit: '' },
  { name: 'max_gap_deg', label: 'Largest gap', unit: 'deg' },
  { name: 'mean_gap_deg', label: 'Mean gap', unit: 'deg' },
  { name: 'mass_kg', label: 'Hardware mass', unit: 'kg' },
  { name: 'power_w', label: 'Hardware power', unit: 'W' },
]);
/** A metric's value as shown: 4 significant digits; `pass` as yes/no. @param {unknown} v */
export function metricText(v) {
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v !== 'number' || !Number.isFinite(v)) return '—';
  return Number.isInteger(v) ? String(v) : String(Number(v.toPrecision(4)));
}

/** Empties and hides the readout. */
export function clearReadout() {
  const box = $('trade-readout');
  box.textContent = '';
  box.hidden = true;
  delete box.dataset.index;
}

/** Places the readout beside the cursor (CSS px from the plot box's top left), inside the plot's
 *  box (left of it on the right half, above it on the lower half). @param {{x: number, y: number}} cursor */
export function placeReadout(cursor) {
  const box = $('trade-readout');
  const plot = $('trade-plot');
  const w = plot.clientWidth;
  const h = plot.clientHeight;
  const bw = box.offsetWidth;
  const bh = box.offsetHeight;
  const x = cursor.x > w / 2 ? cursor.x - bw - 16 : cursor.x + 16;
  const y = cursor.y > h / 2 ? cursor.y - bh - 12 : cursor.y + 12;
  box.style.left = `${Math.max(0, Math.min(w - bw, x))}px`;
  box.style.top = `${Math.max(0, Math.min(Math.max(0, h - bh), y))}px`;
}

/** Shows every metric of a point (or its error, or that it is not computed yet). @param {TradeReadout} r */
export function showReadout(r) {
  const box = $('trade-readout');
  box.hidden = false;
  box.textContent = '';
  box.dataset.index = String(r.index);
  box.dataset.status = r.status;
  const title = document.createElement('p');
  title.className = 'trade-point';
  title.textContent = `Point ${r.index + 1}: ${r.inputs.map((x) => `${x.label} = ${x.value}${x.unit && x.unit !== '—' ? ` ${x.unit}` : ''}`).join(', ')}`
    + (r.status === 'computed' ? ' — click to load this design' : '');
  box.appendChild(title);
  if (r.status === 'pending') {
    box.appendChild(Object.assign(document.createElement('p'), { className: 'note', textContent: 'Not computed yet.' }));
    return;
  }
  if (r.error) {
    const p = document.createElement('p');
    p.className = 'error';
    p.dataset.testid = 'trade-readout-error';
    p.textContent = `Invalid design: ${r.error.field} = ${r.error.value}: ${r.error.reason} (allowed: ${r.error.allowed})`;
    box.appendChild(p);
    return;
  }
  const m = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (r.metrics || {}));
  const table = document.createElement('table');
  table.className = 'trade-metrics';
  const head = table.createTHead().insertRow();
  for (const h of ['metric', 'value / roll', 'pitch', 'yaw', 'unit']) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = h;
    head.appendChild(th);
  }
  const body = table.createTBody();
  for (const def of METRICS) {
    if (!(def.name in m)) continue;
    const row = body.insertRow();
    row.dataset.metric = def.name;
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = def.label;
    row.appendChild(th);
    const v = m[def.name];
    const cells = Array.isArray(v) ? v : [v, null, null];
    for (const x of cells) row.insertCell().textContent = x === null ? '' : metricText(x);
    row.insertCell().textContent = def.unit;
  }
  box.appendChild(table);
}


/** The grid as JSON: axes, metrics and the points so far in grid order.
 * @param {{plan: TradePlan, points: Map<number, TradePoint>}} s */
export function gridJson(s) {
  const points = [...s.points.values()].sort((a, b) => a.index - b.index);
  return { axes: s.plan.axes.map((a) => ({ path: a.path, values: a.values })), metrics: s.plan.metrics, points };
}

/** The grid as CSV: one line per point, per-axis metrics in three columns, errors in four.
 * @param {{plan: TradePlan, points: Map<number, TradePoint>}} s */
export function gridCsv(s) {
  const g = gridJson(s);
  const cols = /** @type {string[]} */ ([]);
  for (const m of g.metrics) {
    if (['mean_sigma_arcsec', 'worst_sigma_arcsec', 'final_bias_sigma_deg_per_h', 'budget_total_arcsec', 'margin_arcsec'].includes(m)) {
      cols.push(`${m}_roll`, `${m}_pitch`, `${m}_yaw`);
    } else cols.push(m);
  }
  const header = ['index', ...g.axes.map((a) => a.path), ...cols, 'error_field', 'error_value', 'error_allowed', 'error_reason'];
  const lines = [header.map(csvCell).join(',')];
  for (const p of g.points) {
    /** @type {unknown[]} */
    const row = [p.index, ...p.values];
    if ('metrics' in p) {
      const m = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (p.metrics));
      for (const name of g.metrics) {
        const v = m[name];
        if (Array.isArray(v)) row.push(...v);
        else if (['mean_sigma_arcsec', 'worst_sigma_arcsec', 'final_bias_sigma_deg_per_h', 'budget_total_arcsec', 'margin_arcsec'].includes(name)) row.push('', '', '');
        else row.push(v ?? '');
      }
      row.push('', '', '', '');
    } else {
      row.push(...cols.map(() => ''), p.error.field, p.error.value, p.error.allowed, p.error.reason);
    }
    lines.push(row.map(csvCell).join(','));
  }
  return `${lines.join('\n')}\n`;
}
