// @ts-check
// The Encoder section of the page: the gimbal encoder readout simulator (report §2.2).
//
// Its own document (the encoder document of `pads encoder`, `{}` = the defaults), its own
// controls (data-enc-path, so that the scenario controls never see them) and its own views:
// the configuration comparison table, the reading histograms (report Fig. 2-4), the coarse
// error vs gimbal angle (Figs. 2-2, 2-3) and the report's figures beside the simulated ones.
// Every number comes from the engine (`encoder()` in the section's own worker, whose engine
// caches results per document, so a redraw does not simulate again); the charts are drawn
// on their canvases by the page's engine worker; every string is put into the DOM as text.
//
// Hook: app.js calls `initEncoder(rules)` once the engine is loaded. The first simulation runs
// when the section is first scrolled into view, so the page's first paint does not wait for it.

import { csvCell, download } from './charts-io.js';
import { ChartView } from './charts.js';
import { getPath, setPath } from './doc-paths.js';
import { errorText, isOvertaken, WorkerRunner } from './engine.js';
import { $, fmt } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').EncoderResult} EncoderResult */
/** @typedef {import('./pkg/pads_web.js').EncoderInput} EncoderInput */
/** @typedef {import('./pkg/pads_web.js').RuleDoc} RuleDoc */
/** @typedef {import('./pkg/pads_web.js').ScenarioError} ScenarioError */

const STORAGE_KEY = 'pads.encoder.v1';
const DEBOUNCE_MS = 250;
/** The charts: engine method and aspect ratio. */
const CHARTS = /** @type {Record<string, {method: string, aspect: number}>} */ ({
  'encoder-histogram': { method: 'encoderHistogramSvg', aspect: 0.5 },
  'encoder-error': { method: 'encoderErrorCurveSvg', aspect: 0.45 },
});
/** The report check shown beside each configuration (its `quantity`, from the engine). */
const REPORT_CHECK = /** @type {Record<string, string>} */ ({
  as_built: 'present noise performance',
  passive_phase_shifter: 'passive phase shifter: width of the distribution',
  quiet_amplifiers: 'quiet_amplifiers: one fix alone',
  crystal_vco: 'crystal_vco: one fix alone',
  both_fixes: "both fixes, ideal phase meter (the report's assumption)",
});
const LABELS = /** @type {Record<string, string>} */ ({
  as_built: 'as built',
  passive_phase_shifter: 'passive phase shifter',
  quiet_amplifiers: 'quiet amplifiers',
  crystal_vco: 'crystal VCO',
  both_fixes: 'both fixes',
});

export const encoderState = {
  /** the encoder document being edited (may be invalid) */
  doc: /** @type {EncoderInput} */ ({}),
  /** the last valid result on screen, and its document */
  result: /** @type {EncoderResult | null} */ (null),
  resultDoc: /** @type {EncoderInput | null} */ (null),
  /** updates done (valid or not): the browser tests wait on it */
  runs: 0,
  /** engine time of each valid update, ms */
  timings: /** @type {{simulateMs: number, chartsMs: number}[]} */ ([]),
};
const state = encoderState;
const runner = new WorkerRunner('encoder');
/** @type {Record<string, ChartView>} */
const views = {};
let started = false;
let timer = 0;
let requestId = 0;

const controls = () => /** @type {HTMLInputElement[]} */ ([...document.querySelectorAll('[data-enc-path]')]);

/** The document of the controls: a number where the text parses, else the text (the engine
 *  then names the field and its type); an empty control leaves its field out. */
function readControls() {
  const doc = {};
  for (const el of controls()) {
    const t = el.value.trim();
    if (t === '') continue;
    const n = Number(t);
    setPath(doc, el.dataset.encPath || '', Number.isFinite(n) ? n : t);
  }
  return doc;
}

function writeControls() {
  for (const el of controls()) {
    const v = getPath(state.doc, el.dataset.encPath || '');
    el.value = v === undefined || v === null ? '' : String(v);
  }
}

/** Units, ranges and defaults from the engine's rules, next to each control (as app.js). */
function decorate(rules) {
  for (const el of controls()) {
    const rule = rules.get(el.dataset.encPath || '');
    const field = /** @type {HTMLElement} */ (el.closest('.field'));
    el.type = 'text';
    el.inputMode = 'decimal';
    if (rule) {
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.textContent = rule.unit;
      el.after(unit);
      const hint = document.createElement('p');
      hint.className = 'hint';
      hint.id = `${el.id}-rule`;
      hint.textContent = `${rule.allowed}; default ${rule.default}`;
      field.appendChild(hint);
      el.placeholder = rule.default;
      el.title = rule.description;
    }
    const err = document.createElement('p');
    err.className = 'error';
    err.id = `${el.id}-error`;
    err.setAttribute('role', 'alert');
    err.dataset.testid = `error-${el.id}`;
    field.appendChild(err);
    el.setAttribute('aria-describedby', [`${el.id}-rule`, err.id].filter((id) => $(id)).join(' '));
  }
}

/** Each field error at its control (the page's wording), the others below the controls. */
function showErrors(errors) {
  for (const el of controls()) {
    el.removeAttribute('aria-invalid');
    $(`${el.id}-error`).textContent = '';
  }
  const unplaced = [];
  for (const e of errors) {
    const msg = `${e.field} = ${e.value}: ${e.reason} (allowed: ${e.allowed})`;
    const el = controls().find((c) => c.dataset.encPath === e.field);
    if (el) {
      el.setAttribute('aria-invalid', 'true');
      const box = $(`${el.id}-error`);
      box.textContent = box.textContent ? `${box.textContent}\n${msg}` : msg;
    } else {
      unplaced.push(msg);
    }
  }
  $('encoder-other-errors').textContent = unplaced.join('\n');
}

function save() {
  try { localStorage.setItem(STORAGE_KEY, JSON.stringify(state.doc)); } catch (_) { /* storage off */ }
}

function restore() {
  try {
    const d = JSON.parse(localStorage.getItem(STORAGE_KEY) || 'null');
    return d && typeof d === 'object' && !Array.isArray(d) ? d : {};
  } catch (_) {
    return {};
  }
}

// ---------- views ----------

function cell(row, text, tag = 'td') {
  const c = /** @type {HTMLTableCellElement} */ (document.createElement(tag));
  c.textContent = text;
  if (tag === 'th') c.scope = 'row';
  row.appendChild(c);
  return c;
}

/** One row per configuration: the table the CSV/JSON downloads hold. */
function tableRows(r) {
  return r.configurations.map((c) => {
    const check = r.report_checks.find((k) => k.quantity === REPORT_CHECK[c.name]);
    return {
      configuration: c.name,
      description: c.description,
      std_counts: c.std_counts,
      peak_to_peak_counts: c.peak_to_peak_counts,
      half_width_counts: c.half_width_counts,
      std_arcsec: c.std_arcsec,
      half_width_arcsec: c.half_width_arcsec,
      noise_quantization_1sigma_arcsec: c.noise_quantization_1sigma_arcsec,
      report: check ? check.report : null,
      report_simulated: check ? check.simulated : null,
      report_agrees: check ? check.agrees : null,
    };
  });
}

function renderTable(r) {
  const body = $('encoder-rows');
  body.textContent = '';
  for (const row of tableRows(r)) {
    const tr = document.createElement('tr');
    tr.dataset.configuration = row.configuration;
    cell(tr, LABELS[row.configuration] || row.configuration, 'th').title = row.description;
    cell(tr, fmt(row.std_counts, 2));
    cell(tr, fmt(row.peak_to_peak_counts, 1));
    cell(tr, `±${fmt(row.half_width_counts, 1)}`);
    cell(tr, fmt(row.std_arcsec, 2));
    cell(tr, fmt(row.noise_quantization_1sigma_arcsec, 2));
    const rep = cell(tr, row.report === null ? '—' : row.report);
    if (row.report_agrees !== null) {
      rep.className = row.report_agrees ? 'pass' : 'fail';
      rep.textContent = `${row.report} (simulated ${row.report_simulated}: ${row.report_agrees ? 'agrees' : 'differs'})`;
    }
    body.appendChild(tr);
  }
  const checks = $('encoder-checks');
  checks.textContent = '';
  for (const k of r.report_checks) {
    const tr = document.createElement('tr');
    cell(tr, k.quantity, 'th');
    cell(tr, k.report);
    cell(tr, k.simulated);
    cell(tr, k.basis);
    const a = cell(tr, k.agrees === null ? '—' : (k.agrees ? 'yes' : 'no'));
    if (k.agrees !== null) a.className = k.agrees ? 'pass' : 'fail';
    cell(tr, k.comparison);
    checks.appendChild(tr);
  }
  const t = r.timing;
  const fa = r.fixed_angle;
  $('encoder-summary').textContent = `${r.config.readings} readings per configuration at ${fmt(fa.angle_deg, 2)}° `
    + `(${fa.channel_speed}-speed electrical ${fmt(fa.electrical_phase_deg, 2)}°, gate ${fmt(fa.gate_fraction_of_pulse, 2)} of a count pulse past a whole one); `
    + `1 count = ${fmt(t.lsb_arcsec, 3)}″ on that channel, ${fmt(t.lsb_arcsec_fine, 3)}″ on the ${r.config.static_errors.multi_speed}-speed channel; `
    + `excitation ${fmt(t.excitation_hz, 1)} Hz, ${fmt(t.reading_rate_hz, 1)} readings/s. `
    + `Both fixes with an ideal phase meter: ±${fmt(r.both_fixes_unquantized.peak_to_peak_counts / 2, 2)} counts.`;
}

/** The layouts of the charts (read before anything is written). */
const layouts = () => Object.fromEntries(Object.keys(CHARTS).map((n) => [n, views[n].layout()]));

/** Simulates the document in the section's worker (its engine caches recent results) and
 * draws everything when the answer to the latest request arrives; the page stays responsive
 * meanwhile. A newer request supersedes an older one still queued. */
async function update() {
  clearTimeout(timer);
  timer = 0;
  const doc = structuredClone(state.doc);
  const sizes = layouts();
  const id = ++requestId;
  const lane = { lane: 'encoder', seq: id };
  $('encoder-status').textContent = 'Simulating…';
  let reply;
  try {
    reply = await runner.post('encoder', [doc], lane);
  } catch (e) {
    if (isOvertaken(e) || id !== requestId) return;
    const err = /** @type {any} */ (e);
    const errors = err && err.errors && err.errors.length ? err.errors
      : [{ field: '(document)', value: '', reason: errorText(e), allowed: '' }];
    showErrors(errors);
    $('encoder-stale').hidden = state.result === null;
    $('encoder-status').textContent = 'Invalid input: see the highlighted field.';
    finish();
    return;
  }
  if (id !== requestId) return;
  showErrors([]);
  state.result = reply.ok;
  state.resultDoc = doc;
  renderTable(reply.ok);
  const chartsMs = await drawCharts(doc, sizes, lane);
  if (chartsMs === null || id !== requestId) return;
  $('encoder-stale').hidden = true;
  state.timings.push({ simulateMs: reply.ms, chartsMs });
  $('encoder-status').textContent = `Engine ${fmt(reply.ms, 1)} ms (simulation or cached result, in a Web Worker), charts ${fmt(chartsMs, 1)} ms.`;
  finish();
}

/**
 * Both charts of `doc` (from the worker's cached result), drawn on their canvases; the
 * engine time, or null when superseded.
 * @param {EncoderInput} doc @param {Record<string, import('./charts.js').Layout>} sizes
 * @param {{lane?: string, seq?: number}} lane
 */
async function drawCharts(doc, sizes, lane) {
  let ms = 0;
  for (const [name, c] of Object.entries(CHARTS)) {
    const l = sizes[name];
    try {
      const r = await runner.post(c.method, [doc, l.width, l.height], lane);
      ms += r.ms;
      await views[name].drawSvg(r.ok, l);
    } catch (e) {
      if (isOvertaken(e)) return null;
      views[name].showError(e);
    }
  }
  return ms;
}

function finish() {
  save();
  state.runs += 1;
  $('encoder').dataset.runs = String(state.runs);
}

/** Redraws the charts at the current size from the shown result (the worker's cache: no new
 * simulation). */
function redraw() {
  if (!state.resultDoc) return;
  drawCharts(state.resultDoc, layouts(), { lane: 'encoder', seq: ++requestId });
}

// ---------- downloads ----------



function tableCsv(r) {
  const rows = tableRows(r);
  const head = Object.keys(rows[0]);
  return [head.join(','), ...rows.map((row) => head.map((k) => csvCell(row[k])).join(','))].join('\n') + '\n';
}


// ---------- wiring ----------

function start() {
  if (started) return;
  started = true;
  update();
}

/** Sets up the section with the engine's encoder rules. @param {RuleDoc[]} rules */
export function initEncoder(rules) {
  const section = $('encoder');
  if (!section) return;
  for (const [name, c] of Object.entries(CHARTS)) views[name] = new ChartView(name, c.aspect);
  decorate(new Map(rules.map((r) => [r.field, r])));
  state.doc = restore();
  writeControls();
  $('encoder-controls').addEventListener('submit', (/** @type {Event} */ ev) => ev.preventDefault());
  $('encoder-controls').addEventListener('input', (/** @type {Event} */ ev) => {
    if (!(/** @type {HTMLElement} */ (ev.target)).dataset.encPath) return;
    state.doc = readControls();
    started = true;
    clearTimeout(timer);
    timer = window.setTimeout(update, DEBOUNCE_MS);
  });
  $('encoder-reset').addEventListener('click', () => {
    state.doc = {};
    writeControls();
    started = true;
    update();
  });
  $('encoder-csv').addEventListener('click', () => {
    if (state.result) download('pads-encoder-configurations.csv', 'text/csv', tableCsv(state.result));
  });
  $('encoder-json').addEventListener('click', () => {
    if (state.result) {
      download('pads-encoder-configurations.json', 'application/json',
        `${JSON.stringify({ config: state.result.config, configurations: tableRows(state.result) }, null, 2)}\n`);
    }
  });
  $('encoder-result-json').addEventListener('click', () => {
    if (state.result) download('pads-encoder-result.json', 'application/json', `${JSON.stringify(state.result, null, 2)}\n`);
  });
  let resizeTimer = 0;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = window.setTimeout(redraw, 150);
  });
  const io = new IntersectionObserver((entries) => {
    if (entries.some((e) => e.isIntersecting)) {
      io.disconnect();
      start();
    }
  });
  io.observe(section);
  section.dataset.ready = 'true';
}

window.padsEncoderState = state; // for the console and the browser tests

