// @ts-check
// Keeping the user's work: the scenario document in the URL (#s=…, a shareable link) and in
// localStorage together with the last valid document (whose results a reload shows first).
// The URL is updated as soon as a revision is drawn, localStorage when the browser is idle
// after it (at most 1 s later); both are flushed before the page is hidden or left.

import { engine, errorText } from './engine.js';
import { state } from './state.js';
import { $ } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */

export const STORAGE_KEY = 'pads.scenario.v1';

let storeHandle = 0;

/** Other parts of the link (`&name=text`, e.g. the trade study's `t`): name → its text now. */
const linkParts = /** @type {Map<string, () => string | null>} */ (new Map());
/** Adds a part to the link, written with the document. @param {string} name @param {() => string | null} get */
export function registerLinkPart(name, get) {
  linkParts.set(name, get);
}
/** The text of a part of the link as it is now, or null. @param {string} name */
export function linkPart(name) {
  const m = location.hash.match(new RegExp(`[#&]${name}=([^&]*)`));
  try {
    return m ? decodeURIComponent(m[1]) : null;
  } catch (_) {
    return null;
  }
}

/** The document in the URL now, in localStorage soon. */
export function save() {
  let hash = `#s=${encodeURIComponent(JSON.stringify(state.scenario))}`;
  for (const [name, get] of linkParts) {
    const text = get();
    if (text !== null) hash += `&${name}=${encodeURIComponent(text)}`;
  }
  if (location.hash !== hash) history.replaceState(null, '', hash);
  if (!storeHandle) {
    storeHandle = typeof requestIdleCallback === 'function'
      ? requestIdleCallback(store, { timeout: 1000 })
      : setTimeout(store, 100);
  }
}

function store() {
  if (storeHandle) (typeof cancelIdleCallback === 'function' ? cancelIdleCallback : clearTimeout)(storeHandle);
  storeHandle = 0;
  try {
    localStorage.setItem(STORAGE_KEY, JSON.stringify({ scenario: state.scenario, lastValid: state.lastValid }));
  } catch (_) { /* storage full or disabled: the URL still holds the state */ }
  document.body.dataset.stored = document.body.dataset.recomputes || '0';
}

/** Writes localStorage now if a write is due. */
export function flushStore() {
  if (storeHandle) store();
}

/** Reads JSON text within the engine's size and nesting limits (checked before parsing); a
 *  document must be an object. @param {string} text @returns {Promise<Scenario>} */
export async function parseDocument(text) {
  await engine.call('checkScenarioText', [text]);
  const doc = JSON.parse(text);
  if (doc === null || typeof doc !== 'object' || Array.isArray(doc)) throw new Error('a scenario is a JSON object');
  return doc;
}

/** The document of the link, else the stored one: `{scenario, lastValid}` (nulls if none).
 * @returns {Promise<{scenario: Scenario | null, lastValid: Scenario | null}>} */
export async function restore() {
  /** @type {{scenario: Scenario | null, lastValid: Scenario | null} | null} */
  let stored = null;
  try {
    const text = localStorage.getItem(STORAGE_KEY);
    if (text !== null) {
      await engine.call('checkScenarioText', [text]);
      stored = JSON.parse(text);
    }
  } catch (_) { stored = null; }
  const m = location.hash.match(/^#s=([^&]*)/);
  if (m) {
    try {
      // The same size and nesting limits as an imported file, before parsing.
      const doc = await parseDocument(decodeURIComponent(m[1]));
      // The stored last-valid result belongs to this link only if it was saved with it.
      const sameDoc = stored && JSON.stringify(stored.scenario) === JSON.stringify(doc);
      return { scenario: doc, lastValid: sameDoc && stored ? stored.lastValid : null };
    } catch (e) {
      $('import-error').textContent = `The scenario in the link cannot be read (${errorText(e)}); showing the saved or default scenario.`;
    }
  }
  if (stored && stored.scenario && typeof stored.scenario === 'object') return stored;
  return { scenario: null, lastValid: null };
}

/** Flushes on leaving or hiding the page. */
export function attachStorage() {
  window.addEventListener('pagehide', () => { save(); flushStore(); });
  document.addEventListener('visibilitychange', () => {
    if (document.visibilityState === 'hidden') flushStore();
  });
}
