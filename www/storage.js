// @ts-check
// Keeping the user's work: the scenario document in the URL (#s=…, a shareable link) and in
// localStorage together with the last valid document (whose results a reload shows first).
// The URL is updated as soon as a revision is drawn, localStorage when the browser is idle
// after it (at most 1 s later); both are flushed before the page is hidden or left. A link
// typed or pasted into the address bar (or reached with Back/Forward) is followed: its document
// loads in place (an edit: undo returns to the one before); a link whose trade study or pins
// differ from the page's loads the page anew. Leaving the page never overwrites such a link.

import { engine, errorText } from './engine.js';
import { state } from './state.js';
import { $ } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').Scenario} Scenario */

export const STORAGE_KEY = 'pads.scenario.v1';

let storeHandle = 0;
/** The link the page's state stands for (read at start-up, written by `save`, or followed); a
 *  different one in the address bar is the user's, not yet followed. */
let shownHash = '';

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
  // A link the user put in the address bar, not yet followed, is theirs: not overwritten.
  if (location.hash === shownHash) {
    shownHash = hash;
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }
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

/** The document of a link's `#s=` part (null if it has none), read within the limits of an
 *  imported file. @param {string} hash @returns {Promise<Scenario | null>} */
async function linkDocument(hash) {
  const m = hash.match(/^#s=([^&]*)/);
  return m ? parseDocument(decodeURIComponent(m[1])) : null;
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
  shownHash = location.hash;
  if (location.hash.startsWith('#s=')) {
    try {
      const doc = /** @type {Scenario} */ (await linkDocument(location.hash));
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

/** Follows a link the user put in the address bar (see the top of this file).
 * @param {(doc: Scenario) => void} load */
async function followLink(load) {
  const hash = location.hash;
  // A trade study or pins of the link that are not the page's: the page loads anew (start-up
  // reads every part of a link; parts absent from the link keep the page's).
  if ([...linkParts].some(([name, get]) => linkPart(name) !== null && linkPart(name) !== get())) {
    location.reload();
    return;
  }
  try {
    const doc = await linkDocument(hash);
    if (location.hash !== hash) return; // a newer link is being followed
    shownHash = hash;
    $('import-error').textContent = '';
    if (doc && JSON.stringify(doc) !== JSON.stringify(state.scenario)) load(doc);
  } catch (e) {
    if (location.hash !== hash) return;
    shownHash = hash;
    $('import-error').textContent = `The scenario in the link cannot be read (${errorText(e)}); keeping the scenario on screen.`;
  }
}

/** Follows links put in the address bar; flushes on leaving or hiding the page.
 * @param {(doc: Scenario) => void} load loads a document (an edit) */
export function attachStorage(load) {
  window.addEventListener('hashchange', () => {
    if (location.hash !== shownHash) followLink(load);
  });
  window.addEventListener('pagehide', () => { save(); flushStore(); });
  document.addEventListener('visibilitychange', () => {
    if (document.visibilityState === 'hidden') flushStore();
  });
}
