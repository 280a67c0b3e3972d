// @ts-check
// A chart fed by a computation that runs in a pool (the trade study, the mounting map): its
// draws and its hover picks, each one at a time, the latest wins.

/**
 * The redraw of such a chart: one draw at a time, and a draw asked for while one runs happens
 * once after it (with the data of then). While the computation runs, draws start at least
 * `gapMs` apart (each parses every result so far and paints in the engine worker, which shares
 * the cores with the pool); once it has ended, the next draw starts at once.
 * @param {() => Promise<void>} drawNow draws the results so far
 * @param {() => boolean} running whether the computation still runs
 * @param {number} gapMs
 * @returns {() => Promise<void>} redraw: resolves when the draws asked for so far are done
 */
export function throttledRedraw(drawNow, running, gapMs) {
  let drawing = /** @type {Promise<void> | null} */ (null);
  let drawAgain = false;
  let lastDrawStart = -Infinity;
  /** Ends the wait before a partial draw (the computation has ended: draw now). */
  let wake = () => {};
  return function redraw() {
    if (drawing) {
      drawAgain = true;
      if (!running()) wake();
      return drawing;
    }
    drawing = (async () => {
      do {
        drawAgain = false;
        const wait = lastDrawStart + gapMs - performance.now();
        if (running() && wait > 0) {
          await new Promise((r) => { wake = () => r(null); setTimeout(r, wait); });
        }
        lastDrawStart = performance.now();
        await drawNow();
      } while (drawAgain);
      drawing = null;
    })();
    return drawing;
  };
}

/**
 * Hover picks, one engine call at a time: positions that arrive during a pick replace each
 * other, and only the last is picked next.
 * @template T
 * @param {(x: number, y: number) => Promise<T>} pick the readout at chart pixel (x, y)
 * @param {(r: T) => void} show shows a pick's readout
 * @param {string} what the chart's name (a failed pick is logged as a warning)
 * @returns {{hover: (at: [number, number]) => Promise<void>, clear: () => void}} `clear` drops
 *   the position not yet picked (the pointer left)
 */
export function latestPicks(pick, show, what) {
  let busy = false;
  /** @type {[number, number] | null} */
  let next = null;
  return {
    async hover(at) {
      next = at;
      if (busy) return;
      busy = true;
      try {
        while (next) {
          const [x, y] = next;
          next = null;
          show(await pick(x, y));
        }
      } catch (e) {
        console.warn(`${what} pick:`, e);
      } finally {
        busy = false;
      }
    },
    clear() { next = null; },
  };
}
