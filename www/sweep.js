// @ts-check
// The season sweep: sighting count and largest gap per day, in its own worker (progress,
// Cancel terminates it).

import { ChartView } from './charts.js';
import { Cancelled, errorText, WorkerRunner } from './engine.js';
import { state } from './state.js';
import { $, fmt } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').SweepResult} SweepResult */

const runner = new WorkerRunner('sweep');
/** @type {ChartView} */
let chart;

function finish() {
  $('sweep-run').disabled = false;
  $('sweep-cancel').disabled = true;
  $('sweep-progress').value = 0;
}

async function runSweep() {
  const days = Number($('sweep-days').value);
  const doc = state.lastValid;
  if (!doc) return;
  runner.cancel();
  const layout = chart.layout();
  $('sweep-run').disabled = true;
  $('sweep-cancel').disabled = false;
  $('sweep-progress').removeAttribute('value');
  $('sweep-status').textContent = 'Running…';
  try {
    /** @type {SweepResult} */
    const r = await runner.call('sweep', [doc, days], {
      onProgress: (done, total) => { $('sweep-progress').value = done / total; },
    });
    // The chart of the sweep just computed (the worker's engine keeps it).
    const d = await runner.call('chart', ['sweep', doc, { days, width: layout.width, height: layout.height }]);
    await chart.drawSvg(d.svg, layout);
    chart.setSource({ runner, chart: 'sweep', doc, spec: { days }, layout: d.layout });
    $('sweep-status').textContent = `${r.days.length} days: ${r.min_count}–${r.max_count} sightings per orbit, worst gap ${fmt(r.worst_max_gap_deg, 2)}° on day ${r.worst_day}.`;
  } catch (e) {
    if (e instanceof Cancelled) return;
    $('sweep-status').textContent = errorText(e);
  }
  finish();
}

export function initSweep() {
  chart = new ChartView('sweep', 0.55);
  $('sweep-run').addEventListener('click', runSweep);
  $('sweep-cancel').addEventListener('click', () => {
    if (!runner.busy) return;
    runner.cancel();
    finish();
    $('sweep-status').textContent = 'Cancelled.';
  });
}
