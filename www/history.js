// @ts-check
// Undo and redo of the scenario's edits: every accepted edit (views.js `submit`) is a step of a
// bounded history of documents; a burst of edits of one control (typing "3.55") is one step.
// Ctrl-Z / Cmd-Z undoes, Ctrl-Shift-Z, Cmd-Shift-Z and Ctrl-Y redo (anywhere but in the text
// boxes of other sections, whose own undo stays the browser's), and so do the two buttons.

import { state } from './state.js';
import { $ } from './tables.js';
import { onSubmit } from './views.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */

/** Most steps kept (the oldest go first). */
export const MAX_HISTORY = 100;
/** Edits of one control closer together than this are one step, ms. */
const BURST_MS = 1000;

export const history = {
  /** documents before the current one (JSON), oldest first */
  past: /** @type {string[]} */ ([]),
  /** documents undone (JSON), the next redo last */
  future: /** @type {string[]} */ ([]),
  /** the current document as last recorded */
  current: '',
};
window.padsHistory = history;

let lastEditAt = 0;
let lastSource = /** @type {EventTarget | null} */ (null);
/** The control of the edit being submitted (set by the input listener; null: a load, a preset). */
let source = /** @type {EventTarget | null} */ (null);
let replaying = false;

function record() {
  const text = JSON.stringify(state.scenario);
  if (replaying || text === history.current) {
    source = null;
    return;
  }
  const now = performance.now();
  const burst = source !== null && source === lastSource && now - lastEditAt < BURST_MS && history.past.length > 0;
  if (!burst && history.current !== '') {
    history.past.push(history.current);
    if (history.past.length > MAX_HISTORY) history.past.shift();
  }
  history.current = text;
  history.future = [];
  lastEditAt = now;
  lastSource = source;
  source = null;
  showButtons();
}

function showButtons() {
  /** @type {HTMLButtonElement} */ ($('undo')).disabled = history.past.length === 0;
  /** @type {HTMLButtonElement} */ ($('redo')).disabled = history.future.length === 0;
}

/** @param {(doc: Scenario) => void} load @param {string[]} from @param {string[]} to */
function step(load, from, to) {
  const text = from.pop();
  if (text === undefined) return;
  to.push(history.current);
  history.current = text;
  lastSource = null;
  replaying = true;
  try {
    load(JSON.parse(text));
  } finally {
    replaying = false;
  }
  showButtons();
}

/**
 * Starts the history at the current document and wires the buttons and keys.
 * @param {(doc: Scenario) => void} load replaces the document (controls and a new revision)
 */
export function initHistory(load) {
  history.current = JSON.stringify(state.scenario);
  onSubmit(record);
  // Which control an edit comes from (capture: before the control's own listener submits it).
  document.addEventListener('input', (ev) => { source = ev.target; }, true);
  document.addEventListener('change', (ev) => { source = ev.target; }, true);
  const undo = () => step(load, history.past, history.future);
  const redo = () => step(load, history.future, history.past);
  $('undo').addEventListener('click', undo);
  $('redo').addEventListener('click', redo);
  document.addEventListener('keydown', (ev) => {
    if (!(ev.ctrlKey || ev.metaKey) || ev.altKey) return;
    const k = ev.key.toLowerCase();
    const isUndo = k === 'z' && !ev.shiftKey;
    const isRedo = (k === 'z' && ev.shiftKey) || (k === 'y' && !ev.shiftKey);
    if (!isUndo && !isRedo) return;
    // The text boxes of other sections (trade study, encoder, pins' names) keep their own undo.
    const t = /** @type {HTMLElement} */ (ev.target);
    if (t.matches?.('input, textarea') && !t.closest('#controls')) return;
    ev.preventDefault();
    (isUndo ? undo : redo)();
  });
  showButtons();
}
