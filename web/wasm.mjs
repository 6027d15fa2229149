// The page's loader of the WASM core, used only in the page as built by
// scripts/build-page.mjs: there the facade's import of dist/rotcalc_wasm.mjs
// resolves to this file. It wraps the streaming build of the same module
// (dist/web/rotcalc_wasm.mjs, no SINGLE_FILE) and gives it the .wasm bytes,
// which the build writes into the page, gzip-compressed and as base64 text,
// in a data block <script type="text/plain" id="rotcalc-wasm">: the page
// needs no second request.
//
// Measured here, in fresh loads: the browser's parser took about 10 ms for
// the 106 KB of base64 of the plain .wasm (compressed: 43 KB), and the same
// text as a string literal inside the JS made V8's compile 6 ms slower.
//
// Why no request and no asynchronous compile: each request of a fresh page
// costs a round trip to the server, and each asynchronous step that needs a
// task waits for the main thread, which after parsing is busy with the first
// layout and the browser's own DOMContentLoaded work (40-70 ms in traces
// here). Decompressing from an in-memory stream completes in microtasks, and
// `new WebAssembly.Module` compiled these 80 KB in about 3 ms (instantiating:
// under 1 ms), so the facade is ready, and the first result computed, in the
// task that runs the page's script, before the first layout.
import createStreamingModule from '../dist/web/rotcalc_wasm.mjs';

async function wasmBytes() {
  const block = document.getElementById('rotcalc-wasm');
  const text = block.textContent;
  block.remove(); // the page no longer needs the text
  const gzipped = Uint8Array.fromBase64 ? Uint8Array.fromBase64(text) : Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
  const reader = new ReadableStream({ start(c) { c.enqueue(gzipped); c.close(); } })
    .pipeThrough(new DecompressionStream('gzip')).getReader();
  const chunks = [];
  let length = 0;
  for (let r = await reader.read(); !r.done; r = await reader.read()) {
    chunks.push(r.value);
    length += r.value.length;
  }
  const bytes = new Uint8Array(length);
  let offset = 0;
  for (const chunk of chunks) {
    bytes.set(chunk, offset);
    offset += chunk.length;
  }
  return bytes;
}

let loading = null;
let compiled = null;

/**
 * The compiled WebAssembly.Module once the core has started (else null): the
 * file converter's worker instantiates this same module (web/file/worker-wasm.mjs).
 */
export function compiledModule() {
  return compiled;
}

/**
 * The facade's factory (as dist/rotcalc_wasm.mjs's default export: a
 * promise of the module). It rejects when the core cannot start: Emscripten
 * 3.1.6's glue catches an exception thrown from instantiateWasm, logs it and
 * never settles its promise, so every failure here rejects `failed` instead
 * and the page can say why (e.g. a browser without WebAssembly SIMD, whose
 * compiler rejects the module with a CompileError).
 */
export default async function createRotcalcModule(options = {}) {
  const bytes = await (loading ??= wasmBytes());
  let fail;
  const failed = new Promise((_, reject) => { fail = reject; });
  const ready = createStreamingModule({
    ...options,
    instantiateWasm(imports, receive) {
      let module;
      try {
        module = new WebAssembly.Module(bytes);
      } catch (error) {
        if (error instanceof WebAssembly.CompileError) {
          fail(error);
        } else {
          // A browser that refuses to compile on the main thread: the asynchronous way.
          WebAssembly.instantiate(bytes, imports).then((result) => {
            compiled = result.module;
            receive(result.instance, result.module);
          }, fail);
        }
        return {};
      }
      compiled = module;
      try {
        receive(new WebAssembly.Instance(module, imports), module);
      } catch (error) {
        fail(error);
      }
      return {};
    },
  });
  return Promise.race([ready, failed]);
}
