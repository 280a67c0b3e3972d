// @ts-check
// The user's own star catalog: "Load CSV catalog" reads a CSV file into every engine worker
// (as the catalog of scenarios with "catalog": "user"), keeps it in localStorage when it is
// small enough, and the line under the Catalog control says which catalog is active.

import { engine, errorText, WorkerRunner } from './engine.js';
import { deletePath } from './doc-paths.js';
import { state } from './state.js';
import { $ } from './tables.js';

/** @typedef {import('./pkg/pads_web.js').InputLimits} InputLimits */

// Kept under its own key when it is at most this many characters (localStorage holds about
// 5 M characters per site); a larger one is used for the session only, and the page says so.
const CATALOG_KEY = 'pads.userCatalog.v1';
const CATALOG_STORE_MAX_CHARS = 4 * 1024 * 1024;

/** The text of a user-catalog error: line, column and value of the bad cell.
 * @param {any} e */
function catalogErrorText(e) {
  if (e && e.kind === 'catalog') {
    const where = [e.line ? `line ${e.line}` : '', e.column ? `column ${e.column}` : ''].filter(Boolean).join(', ');
    return `${where ? `${where}: ` : ''}${e.reason}: “${e.value}” (expected: ${e.expected})`;
  }
  return errorText(e);
}

/** The catalog the analyses use, and the user catalog's controls. */
export function showCatalogState() {
  const u = state.userCatalog;
  const opt = $('catalog-user-option');
  opt.disabled = !u;
  opt.textContent = u ? `user: ${u.info.name} (${u.info.star_count} stars)` : 'user catalog (load a CSV file)';
  $('user-catalog-clear').disabled = !u;
  const c = state.scenario.catalog;
  const shipped = /** @type {Record<string, string>} */ ({ hipparcos: 'the shipped Hipparcos extract', seed1974: 'the shipped 1974 list' });
  let text;
  if (c === 'user') {
    text = u
      ? `Active: your catalog “${u.info.name}”, ${u.info.star_count} stars (${u.info.magnitude_system} magnitudes)`
        + (u.stored ? ', kept in this browser.' : '; too large to keep in this browser: load it again after a reload.')
      : 'Active: a user catalog, but none is loaded: load its CSV file, or choose a shipped catalog.';
  } else {
    text = `Active: ${(c && shipped[c]) || 'the catalog of the fidelity (Hipparcos; the 1974 list in 1974 mode)'}.`
      + (u ? ` Your catalog “${u.info.name}” is loaded: choose “user” to use it.` : '');
  }
  $('catalog-active').textContent = text;
  $('export-note').textContent = c === 'user'
    ? 'The exported scenario says "catalog": "user": keep your catalog\'s CSV file with it.'
    : '';
}

/** Makes a catalog the engines' user catalog; keeps it in localStorage when `persist` and it
 *  is small enough. Throws the engine's error (nothing changes then).
 * @param {string} name @param {string} text @param {boolean} persist */
async function useUserCatalog(name, text, persist) {
  const info = await engine.call('loadUserCatalog', [text, name]);
  WorkerRunner.setupAll('userCatalog', ['loadUserCatalog', [text, name]], engine);
  let stored = !persist;
  if (persist) {
    try {
      if (text.length <= CATALOG_STORE_MAX_CHARS) {
        localStorage.setItem(CATALOG_KEY, JSON.stringify({ name, text }));
        stored = true;
      } else {
        localStorage.removeItem(CATALOG_KEY);
      }
    } catch (_) {
      try { localStorage.removeItem(CATALOG_KEY); } catch (_) { /* storage disabled */ }
    }
  }
  state.userCatalog = { name, text, info, stored };
}

/**
 * Wires the catalog controls; `changed()` is called after the catalog changed (the document
 * and the controls updated: a new revision is due).
 * @param {InputLimits} limits @param {() => void} changed
 */
export function attachCatalog(limits, changed) {
  $('user-catalog-file').addEventListener('change', async (/** @type {Event} */ ev) => {
    const input = /** @type {HTMLInputElement} */ (ev.target);
    const file = input.files && input.files[0];
    input.value = '';
    if (!file) return;
    $('user-catalog-error').textContent = '';
    if (file.size > limits.user_catalog_bytes) {
      $('user-catalog-error').textContent = `${file.name}: ${file.size} bytes: a user catalog may have at most ${limits.user_catalog_bytes} bytes`;
      return;
    }
    const text = await file.text();
    const name = file.name.replace(/\.[^.]*$/, '') || 'user';
    try {
      await useUserCatalog(name, text, true);
    } catch (e) {
      $('user-catalog-error').textContent = `${file.name}: ${catalogErrorText(e)}`;
      return;
    }
    state.scenario.catalog = 'user';
    changed();
  });
  $('user-catalog-clear').addEventListener('click', () => {
    // Sent before the revision below: the engine worker runs calls in order.
    engine.call('clearUserCatalog', []).catch((e) => console.error(e));
    WorkerRunner.setupAll('userCatalog', ['clearUserCatalog', []], engine);
    try { localStorage.removeItem(CATALOG_KEY); } catch (_) { /* storage disabled */ }
    state.userCatalog = null;
    $('user-catalog-error').textContent = '';
    if (state.scenario.catalog === 'user') deletePath(state.scenario, 'catalog');
    changed();
  });
}

/** The user catalog kept by an earlier visit, if any. */
export async function restoreUserCatalog() {
  let saved = null;
  try { saved = JSON.parse(localStorage.getItem(CATALOG_KEY) || 'null'); } catch (_) { saved = null; }
  if (!saved || typeof saved.text !== 'string' || typeof saved.name !== 'string') return;
  try {
    await useUserCatalog(saved.name, saved.text, false);
  } catch (e) {
    $('user-catalog-error').textContent = `The user catalog kept in this browser cannot be read: ${catalogErrorText(e)}`;
  }
}
