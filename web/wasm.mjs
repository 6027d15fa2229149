// The page's loader of the WASM core, used only in the page as built by
// scripts/build-page.mjs: there the facade's import of dist/rotcalc_wasm.mjs
// resolves to this file. It wraps the streaming build of the same module
// (dist/web/rotcalc_wasm.mjs, no SINGLE_FILE) and gives it the .wasm bytes,
// which the build writes into the page as base64 text in a data block,
// <script type="text/plain" id="rotcalc-wasm">: the page needs no second
// request. (Inside the JS, as a string literal, the same text made V8's
// compile of the page's script 6 ms slower in Chromium here.)
//
// Why synchronously: every request of a fresh page costs a round trip to
// the server, and each asynchronous compile or fetch step waits for the
// main thread, which after parsing is busy with the first layout and the
// browser's own DOMContentLoaded work (40-70 ms in traces here). Compiling
// these 80 KB with `new WebAssembly.Module` took about 3 ms here (medians
// of fresh loads), instantiating under 1 ms; done this way the facade is
// ready, and the first result computed, in the same task that runs the
// page's script, before the first layout.
import createStreamingModule from '../dist/web/rotcalc_wasm.mjs';

function wasmBytes() {
  const block = document.getElementById('rotcalc-wasm');
  const text = block.textContent;
  block.remove(); // 110 KB of text the page no longer needs
  return Uint8Array.fromBase64 ? Uint8Array.fromBase64(text) : Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
}

let bytes = null;

/** The facade's factory (same signature as dist/rotcalc_wasm.mjs's default export). */
export default function createRotcalcModule(options = {}) {
  bytes ??= wasmBytes();
  return createStreamingModule({
    ...options,
    instantiateWasm(imports, receive) {
      let module;
      try {
        module = new WebAssembly.Module(bytes);
      } catch {
        // A browser that refuses to compile on the main thread: the asynchronous way.
        WebAssembly.instantiate(bytes, imports).then((result) => receive(result.instance, result.module));
        return {};
      }
      receive(new WebAssembly.Instance(module, imports), module);
      return {};
    },
  });
}
