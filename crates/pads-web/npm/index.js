// pads-web: the pads engine (Rust compiled to WebAssembly) as an ES module, for browsers (no
// bundler: `<script type="module">` with an import map) and Node ≥ 18.
//
//   import { Pads } from 'pads-web';
//   const pads = await Pads.create();          // loads the wasm (once) and makes an engine
//   pads.availability({}).sightings.length;
//
// `Pads.create()` loads `pads_web_bg.wasm` from this package: in a browser by fetching it next
// to this module (`import.meta.url`), in Node by reading the file. `init()` does only the
// loading (pass `{ module_or_path }` to load the module from elsewhere); every other export is
// the wasm-bindgen module's (`validate`, `rules`, `defaultScenario`, …).

import __wbg_init, { Pads as WasmPads } from './pads_web.js';

export * from './pads_web.js';

let loading;

/** True in Node (and runtimes that read files rather than fetch them). */
function isNode() {
  return typeof process !== 'undefined' && !!(process.versions && process.versions.node);
}

/**
 * Loads and instantiates the wasm module once; later calls return the same promise.
 * @param {{ module_or_path?: any }} [options]
 */
export function init(options) {
  if (loading === undefined) {
    loading = (async () => {
      if (options && options.module_or_path !== undefined) {
        return __wbg_init(options);
      }
      const url = new URL('./pads_web_bg.wasm', import.meta.url);
      if (isNode() && url.protocol === 'file:') {
        const { readFile } = await import('node:fs/promises');
        return __wbg_init({ module_or_path: await readFile(url) });
      }
      return __wbg_init({ module_or_path: url });
    })();
  }
  return loading;
}

/** The engine: wasm-bindgen's `Pads` with `Pads.create()`, which loads the module first. */
export class Pads extends WasmPads {
  /**
   * Loads the module (once) and returns a new engine.
   * @param {{ module_or_path?: any }} [options]
   * @returns {Promise<Pads>}
   */
  static async create(options) {
    await init(options);
    return new Pads();
  }
}

export default init;
