// The worker's loader of the WASM core: in the worker bundle (see
// scripts/build-page.mjs) the facade's import of dist/rotcalc_wasm.mjs
// resolves to this file. The page hands over the WebAssembly.Module it
// compiled itself (web/wasm.mjs): the worker runs the same module, compiled
// once, and needs no request and no copy of the bytes.
import createStreamingModule from '../../dist/web/rotcalc_wasm.mjs';

let compiled = null;

/** Called by the worker before init(), with the page's compiled module. */
export function provideModule(module) {
  compiled = module;
}

/** The facade's factory (a promise of the module); it rejects when the core cannot start. */
export default function createRotcalcModule(options = {}) {
  if (!(compiled instanceof WebAssembly.Module)) return Promise.reject(new Error('the worker was given no WebAssembly module'));
  let fail;
  const failed = new Promise((_, reject) => { fail = reject; });
  const ready = createStreamingModule({
    ...options,
    instantiateWasm(imports, receive) {
      // Emscripten 3.1.6's glue swallows an exception thrown here: reject instead.
      WebAssembly.instantiate(compiled, imports).then((instance) => receive(instance, compiled), fail);
      return {};
    },
  });
  return Promise.race([ready, failed]);
}
