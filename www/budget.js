// @ts-check
// The error budget (report Table 3-2): rows by group, subtotals, the total and the verdict
// against the goal per axis.

import { ChartView } from './charts.js';
import { errorText } from './engine.js';
import { budgetText } from './interpret.js';
import { pinOverlay } from './pins.js';
import { $, fillTable, fmt } from './tables.js';
import { registerChart, registerView } from './views.js';

/** @typedef {import('./pkg/pads_web.js').BudgetResult} BudgetResult */
/** @typedef {import('./tables.js').Row} Row */

/** @param {BudgetResult} b */
function render(b) {
  const groups = { star_tracker: 'Star tracker', gyro_reference: 'Gyro reference', computation: 'Computation' };
  const cells = (/** @type {number[]} */ v) => v.map((x) => fmt(x, 2));
  /** @type {Row[]} */
  const rows = [];
  for (const [g, label] of Object.entries(groups)) {
    for (const r of b.rows.filter((x) => x.group === g)) {
      rows.push([label, { text: r.name, note: r.note }, ...cells(r.sigma_arcsec), r.source, r.report_arcsec ?? '—']);
    }
    const sub = b.subtotals.find((x) => x.group === g);
    if (sub) rows.push({ cls: 'subtotal', cells: [label, 'subtotal, RSS', ...cells(sub.rss_arcsec), '', ''] });
  }
  rows.push({ cls: 'total', cells: ['', { text: 'total, RSS', th: true }, ...cells(b.total_arcsec), '', ''] });
  const verdict = b.meets_goal.map((ok, i) => ({ text: `${ok ? 'pass' : 'fail'} (${fmt(b.margin_arcsec[i], 2)})`, cls: ok ? 'pass' : 'fail' }));
  rows.push({ cls: 'goal', cells: ['', { text: `goal ${fmt(b.goal_arcsec, 2)}″: margin`, th: true }, ...verdict, '', ''] });
  fillTable($('budget-rows'), rows);
  $('budget-note').textContent = b.notes.join(' ');
  $('interpret-budget').textContent = budgetText(b);
}

export function initBudget() {
  registerView({
    id: 'budget',
    card: $('card-budget'),
    async run(doc, ctx) {
      render(await ctx.call('budget', [doc]));
    },
    fail(e) {
      fillTable($('budget-rows'), []);
      $('budget-note').textContent = errorText(e);
    },
  });
  registerChart(new ChartView('budget', 0.45), 'budgetChartSvg', pinOverlay());
}
