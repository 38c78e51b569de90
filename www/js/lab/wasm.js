// The wasm package, loaded once for every <pathmanifold-lab> on the page.
//
// `wasm()` returns one shared promise, created on first use: it checks that the browser
// runs WebAssembly SIMD (the package needs it), compiles the module once, instantiates it
// on the main thread, and resolves with { pm, module, memory }: `pm` the package's exports
// (every element's Playback lives in this one instance), `module` the compiled
// WebAssembly.Module that each element posts to its workers, which instantiate it without
// compiling again, and `memory` the main-thread instance's memory (for diagnostics).
// It is the only module-level state of the lab, and it is immutable once resolved.

import init, * as pm from '../../pkg/pathmanifold_web.js';

/** The smallest module using a SIMD instruction (i8x16.popcnt), as wasm-feature-detect has it. */
const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);

const WASM_URL = new URL('../../pkg/pathmanifold_web_bg.wasm', import.meta.url);

let shared = null;

async function load() {
  if (!WebAssembly.validate(SIMD_PROBE)) {
    throw new Error('this browser does not run WebAssembly SIMD, which the simulator needs (Chrome or Edge 91, Firefox 89, Safari 16.4 or later)');
  }
  const module = await WebAssembly.compileStreaming(fetch(WASM_URL));
  const { memory } = await init({ module_or_path: module });
  return { pm, module, memory };
}

/** The shared, lazily created promise of { pm, module, memory }. */
export function wasm() {
  shared ??= load();
  return shared;
}
