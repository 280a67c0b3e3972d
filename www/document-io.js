// @ts-check
// The "Report cases" controls: the presets of the 1974 report, the default scenario, and the
// scenario file (export as JSON, import within the engine's size and nesting limits).

import { download } from './charts-io.js';
import { engine, errorText } from './engine.js';
import { state } from './state.js';
import { parseDocument } from './storage.js';
import { $ } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').Preset} Preset */
/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */
/** @typedef {import('./pkg/pads_web.js').InputLimits} InputLimits */

/**
 * Fills the preset list and wires the buttons; `load(doc)` replaces the document.
 * @param {Preset[]} presets @param {InputLimits} limits @param {(doc: Scenario) => void} load
 */
export function initDocumentIo(presets, limits, load) {
  const sel = $('preset');
  for (const group of [...new Set(presets.map((p) => p.group))]) {
    const og = document.createElement('optgroup');
    og.label = group;
    for (const p of presets.filter((x) => x.group === group)) {
      const o = document.createElement('option');
      o.value = p.id;
      o.textContent = p.label;
      og.appendChild(o);
    }
    sel.appendChild(og);
  }
  sel.addEventListener('change', () => {
    const p = presets.find((x) => x.id === sel.value);
    $('preset-printed').textContent = p ? `Report: ${p.printed}` : '';
    $('printed-result').textContent = p ? `Printed in the 1974 report for this case: ${p.printed}` : '';
    if (p) load(structuredClone(p.scenario));
  });
  $('reset').addEventListener('click', async () => {
    sel.value = '';
    $('printed-result').textContent = '';
    load(await engine.call('defaultScenario', []));
  });
  $('export-scenario').addEventListener('click', () => {
    download('pads-scenario.json', 'application/json', `${JSON.stringify(state.scenario, null, 2)}\n`);
  });
  $('import-scenario').addEventListener('change', async (/** @type {Event} */ ev) => {
    const input = /** @type {HTMLInputElement} */ (ev.target);
    const file = input.files && input.files[0];
    input.value = '';
    if (!file) return;
    $('import-error').textContent = '';
    try {
      // Limits before reading and parsing: the file's size, then the JSON nesting depth.
      if (file.size > limits.scenario_bytes) {
        throw new Error(`${file.size} bytes: a scenario file may have at most ${limits.scenario_bytes} bytes`);
      }
      load(await parseDocument(await file.text()));
    } catch (e) {
      $('import-error').textContent = `${file.name}: ${errorText(e)}`;
    }
  });
}
