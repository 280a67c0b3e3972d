// @ts-check
// Sections loaded when needed: a section's module (and what only it imports) is fetched when
// its card comes near the viewport, or at the first interaction with it, so a first load sends
// only what the first screen shows (the 1.1 MB budget, BENCHMARKS.md). A click, input or change
// inside the card before its module is there is held and replayed once the module has wired
// the card. `whenLoaded(name)` is the module once loaded (its hooks: `…ScenarioDrawn`).

/** @type {Map<string, Promise<any>>} */
const started = new Map();
/** @type {Map<string, any>} */
const loaded = new Map();
/** @type {Map<string, () => Promise<any>>} */
const starts = new Map();

/**
 * @param {string} name the section's name (for `loadedSection`)
 * @param {Element} card the section's card
 * @param {() => Promise<any>} load imports and initialises the module; resolves with it
 * @param {() => void} [after] called once it is initialised (e.g. a redraw for its views)
 */
export function lazySection(name, card, load, after = () => {}) {
  const start = () => {
    let p = started.get(name);
    if (!p) {
      p = load().then((m) => {
        loaded.set(name, m);
        card.removeAttribute('data-lazy');
        after();
        return m;
      });
      started.set(name, p);
    }
    return p;
  };
  starts.set(name, start);
  card.setAttribute('data-lazy', 'pending');
  const io = new IntersectionObserver((entries) => {
    if (entries.some((e) => e.isIntersecting)) {
      io.disconnect();
      start();
    }
  }, { rootMargin: '800px 0px' });
  io.observe(card);
  const hold = (/** @type {Event} */ ev) => {
    if (loaded.has(name) || !ev.isTrusted) return;
    ev.preventDefault();
    ev.stopImmediatePropagation();
    const target = /** @type {EventTarget} */ (ev.target);
    const Ctor = /** @type {typeof Event} */ (ev.constructor);
    start().then(() => target.dispatchEvent(new Ctor(ev.type, ev)));
  };
  for (const type of ['click', 'input', 'change']) card.addEventListener(type, hold, true);
  return start;
}

/** The section's module once loaded, else null. @param {string} name */
export function loadedSection(name) {
  return loaded.get(name) ?? null;
}

/** Loads every section now (scripts and tests that drive them all: `window.padsSections`). */
export function loadAllSections() {
  return Promise.all([...starts.values()].map((f) => f()));
}

window.padsSections = { loadAll: loadAllSections, loaded: (/** @type {string} */ n) => loaded.has(n) };
