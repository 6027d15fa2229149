// The page's file converter, in a Web Worker: reads the File as a stream,
// converts it chunk by chunk (convert.mjs, through RotationArray) and builds
// the result as a Blob, so the page stays responsive and the worker's memory
// stays bounded by the chunks, not the file: output is handed to Blobs
// (held by the browser, not this heap) every few megabytes.
//
// Messages in: { type: 'start', module (WebAssembly.Module), file (File), options }.
// Out: { type: 'progress', bytes, rows, skipped, ms }, { type: 'preview', preview, stats },
// { type: 'done', blob, stats, preview, ms } or { type: 'error', message }.
// Cancel: the page terminates the worker.
import { init } from '../../src/js/index.mjs';
import { provideModule } from './worker-wasm.mjs';
import { createConverter, FileError } from './convert.mjs';

const BLOB_BYTES = 4 << 20; // output gathered into one Blob part per 4 MiB
const PROGRESS_MS = 100;

async function convert({ module, file, options }) {
  provideModule(module);
  const lib = await init();
  const started = performance.now();
  const conv = createConverter(lib, options);
  // The converter's pieces are copied (its memory is reused) and gathered
  // into one Blob part per few megabytes: the Blob holds them outside this
  // heap, so the worker holds a few megabytes however large the output.
  const blobs = [];
  let gathered = [];
  let gatheredBytes = 0;
  const keep = (pieces) => {
    for (const p of pieces) {
      gathered.push(p.slice());
      gatheredBytes += p.length;
    }
    if (gatheredBytes >= BLOB_BYTES) {
      blobs.push(new Blob(gathered));
      gathered = [];
      gatheredBytes = 0;
    }
  };
  const reader = file.stream().getReader();
  let bytes = 0;
  let lastProgress = started;
  let previewSent = false;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    bytes += value.length;
    keep(conv.write(value));
    if (!previewSent && conv.preview.after.rows.length > 0) {
      postMessage({ type: 'preview', preview: conv.preview, stats: conv.stats });
      previewSent = true;
    }
    const now = performance.now();
    if (now - lastProgress >= PROGRESS_MS) {
      postMessage({ type: 'progress', bytes, rows: conv.stats.rows, skipped: conv.stats.skipped, ms: now - started });
      lastProgress = now;
    }
  }
  const { parts, head } = conv.end();
  keep(parts);
  blobs.push(new Blob(gathered));
  const [type] = conv.type;
  const blob = new Blob([head, ...blobs], { type });
  postMessage({ type: 'done', blob, stats: conv.stats, preview: conv.preview, ms: performance.now() - started, bytes });
}

self.onmessage = (event) => {
  const message = event.data;
  if (message?.type !== 'start') return;
  convert(message).catch((e) => {
    postMessage({ type: 'error', message: e instanceof FileError ? e.message : `the conversion failed: ${e?.message ?? e}`, file: e instanceof FileError });
  });
};
