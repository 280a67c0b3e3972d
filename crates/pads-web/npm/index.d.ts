// Declarations of pads-web's entry point (index.js). Every analysis type (Scenario,
// AvailabilityResult, CovarianceResult, TradeChunk, …) and the engine's methods are
// wasm-bindgen's declarations of the Rust API, in ./pads_web.d.ts.
import { Pads as WasmPads, InitInput, InitOutput } from './pads_web.js';

export * from './pads_web.js';

/** Where to load the wasm module from (default: this package's pads_web_bg.wasm). */
export interface InitOptions {
  module_or_path?: InitInput | Promise<InitInput>;
}

/** Loads and instantiates the wasm module once; later calls return the same promise. */
export function init(options?: InitOptions): Promise<InitOutput>;

/** The engine, with `Pads.create()` to load the module and make an engine in one step. */
export class Pads extends WasmPads {
  /** Loads the module (once) and returns a new engine. */
  static create(options?: InitOptions): Promise<Pads>;
}

export default init;
