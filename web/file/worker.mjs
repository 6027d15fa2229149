// The page's file converter, in a Web Worker: reads the File as a stream,
// converts it chunk by chunk (convert.mjs, through RotationArray) and builds
// the result as a Blob, so the page stays responsive and the worker's memory
// stays bounded by the chunks, not the file: output is handed to Blobs
// (held by the browser, not this heap) every few megabytes.
//
// A large CSV file with a header line (written as CSV, JSON or .npy) is
// converted in two halves at once: this worker takes the rows up to a line
// break near the middle, a second worker (this same script, started from
// here) the rest after a copy of the header line. The halves' Blobs are
// joined in order, so the result is the same bytes as from one pass (the
// .npy header, which counts the rows, written for both); the second half's
// line numbers are counted on from the first's.
//
// Messages in: { type: 'start', module (WebAssembly.Module), file (File), settings (the page's options, see optionsOf) }.
// Out: { type: 'progress', bytes, rows, text }, { type: 'preview', preview },
// { type: 'done', blob, ending (.csv, .npy, .json), preview, and for people:
// rate, status, bad (the listed bad rows) } or { type: 'error', message }.
// Between the two workers: { type: 'part', module, file (the second half), header, options };
// back { type: 'part-progress', bytes, rows, skipped }, { type: 'part-done', blob, stats }
// or { type: 'part-error', message, file }.
// Cancel: the page terminates the worker (and with it the second one).
import { init } from '../../src/js/index.mjs';
import { provideModule } from './worker-wasm.mjs';
import { createConverter, FileError, MAX_REPORTED } from './convert.mjs';

const BLOB_BYTES = 4 << 20; // output gathered into one Blob part per 4 MiB
const PROGRESS_MS = 100;
const PIECE_BYTES = 1 << 16;
const SPLIT_BYTES = 8 << 20; // CSV files from this size are converted in two halves at once
const YIELD_MS = 20;

// A task of its own (a message to itself): the worker's event loop runs its
// waiting tasks. The stream's reads resolve as microtasks while its next
// chunk is ready, so without this a conversion never lets a task run: a
// second worker started from here did not even start until the first had
// finished its half, and its progress messages waited as long.
const channel = new MessageChannel();
const waiting = [];
channel.port1.onmessage = () => waiting.shift()?.();
const nextTask = () => new Promise((resolve) => {
  waiting.push(resolve);
  channel.port2.postMessage(0);
});

/**
 * Converts the bytes of `source` (a Blob) with conv, after `prelude` bytes:
 * { head, blobs, bytes }. onChunk(bytes so far) after each piece.
 */
async function run(conv, source, { prelude = null, onChunk = () => {} } = {}) {
  // The converter's pieces are copied (its memory is reused) and gathered
  // into one Blob part per few megabytes.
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
  if (prelude) keep(conv.write(prelude));
  const reader = source.stream().getReader();
  let bytes = 0;
  let yielded = performance.now();
  for (;;) {
    if (performance.now() - yielded >= YIELD_MS) {
      await nextTask();
      yielded = performance.now();
    }
    const { done, value } = await reader.read();
    if (done) break;
    bytes += value.length;
    // In pieces of 64 KiB: the text decoded from each is a string V8 can
    // collect young (the stream's chunks may be megabytes, whose strings
    // would go to the old generation and stay until a full collection).
    for (let at = 0; at < value.length; at += PIECE_BYTES) keep(conv.write(value.subarray(at, at + PIECE_BYTES)));
    onChunk(bytes);
  }
  const { parts, head } = conv.end();
  keep(parts);
  blobs.push(new Blob(gathered));
  return { head, blobs, bytes };
}

/**
 * Where to cut the file for two workers, or null to convert it in one: the
 * file is large and its first line is the header (read by a
 * trial converter on the first 64 KiB, which also says it is text); the cut
 * follows the first line break from the middle on.
 */
async function splitPoint(lib, file, options) {
  if (file.size < SPLIT_BYTES) return null;
  const start = new Uint8Array(await file.slice(0, 65536).arrayBuffer());
  const nl = start.indexOf(10);
  if (nl < 0 || start[0] <= 32 || start[0] === 35 || start[0] === 37 || start[0] === 0xef) return null; // blank, comment, byte-order mark
  try {
    const trial = createConverter(lib, options);
    trial.write(start);
    if (trial.stats.format !== 'text' || !trial.stats.header) return null;
  } catch {
    return null; // the one-worker pass reports it
  }
  const middle = Math.floor(file.size / 2);
  const around = new Uint8Array(await file.slice(middle, middle + (1 << 20)).arrayBuffer());
  const k = around.indexOf(10);
  if (k < 0 || middle + k + 1 >= file.size) return null;
  return { cut: middle + k + 1, header: start.slice(0, nl + 1) };
}

// The second worker is started ahead, when this one starts (and again after
// each use), and waits for its half: started only when a large file came, it
// began its half several hundred milliseconds after this one (its script
// fetched and compiled meanwhile) and the whole waited for it.
const PART = 'rotcalc-file-part'; // the second worker's name
let spare = null; // { worker, failed }

function startSpare() {
  if (self.name === PART || spare) return;
  let worker;
  try {
    worker = new Worker(self.location.href, { name: PART });
  } catch {
    return; // a policy without worker-src 'self': one worker does both halves
  }
  const s = { worker, failed: false };
  worker.onerror = (event) => {
    event.preventDefault?.();
    s.failed = true;
  };
  spare = s;
}

/**
 * The second half in the second worker: { worker, bytes, rows, skipped,
 * result (a promise of its last message) }, or null when there is none.
 */
function startPart(module, file, header, options) {
  const s = spare;
  spare = null;
  if (!s || s.failed) {
    s?.worker.terminate();
    return null;
  }
  const { worker } = s;
  const part = { worker, bytes: 0, rows: 0, skipped: 0, result: null };
  part.result = new Promise((resolve) => {
    worker.onmessage = (event) => {
      const m = event.data;
      if (m.type === 'part-progress') Object.assign(part, { bytes: m.bytes, rows: m.rows, skipped: m.skipped });
      else resolve(m);
    };
    worker.onerror = (event) => {
      event.preventDefault?.();
      resolve({ type: 'part-failed' }); // it did not load (a policy without worker-src 'self') or broke
    };
  });
  worker.postMessage({ type: 'part', module, file, header, options });
  return part;
}

/**
 * The converter's options from the page's (those its link holds, see
 * web/hash.mjs FILE_KEYS): input kind, columns, quaternion order, Euler
 * sequence and degrees in and out, output kinds, format, digits, coordinate
 * conventions ('' is none; one alone names both) and skip bad rows.
 */
export function optionsOf(s) {
  const from = s.fcf || s.fct;
  const to = s.fct || s.fcf;
  return {
    input: { kind: s.fk, columns: s.fc, scalarFirst: s.fio === 'wxyz', seq: s.fis, degrees: s.fid === '1' },
    output: {
      kinds: s.fo, scalarFirst: s.foo === 'wxyz', seq: s.fos, degrees: s.fod === '1', format: s.fof, precision: s.fd === 'full' ? 'full' : Number(s.fd),
    },
    frames: from ? { from, to } : null,
    skipBad: s.fsk === '1',
  };
}

async function convert({ module, file, settings }) {
  const options = optionsOf(settings);
  provideModule(module);
  const lib = await init();
  const started = performance.now();
  const split = await splitPoint(lib, file, options);
  const part = split ? startPart(module, file.slice(split.cut), split.header, options) : null;
  if (split && !part) split.cut = file.size; // no second worker: all of it here
  const conv = createConverter(lib, part ? { ...options, first: true } : options);
  let lastProgress = started;
  let previewSent = false;
  const onChunk = (bytes) => {
    if (!previewSent && conv.preview.after.rows.length > 0) {
      postMessage({ type: 'preview', preview: conv.preview });
      previewSent = true;
    }
    const now = performance.now();
    if (now - lastProgress >= PROGRESS_MS) {
      const rows = conv.stats.rows + (part?.rows ?? 0);
      const skipped = conv.stats.skipped + (part?.skipped ?? 0);
      postMessage({
        type: 'progress',
        bytes: bytes + (part?.bytes ?? 0),
        rows,
        text: `${rows.toLocaleString('en')} rows, ${perSecond(rows, now - started)}${skipped ? `, ${skipped.toLocaleString('en')} skipped` : ''}`,
      });
      lastProgress = now;
    }
  };
  let mine;
  try {
    mine = await run(conv, split ? file.slice(0, split.cut) : file, { onChunk });
  } catch (e) {
    part?.worker.terminate();
    throw e;
  }
  const stats = conv.stats;
  let blobs = [mine.head, ...mine.blobs];
  if (part) {
    let theirs = await part.result;
    part.worker.terminate();
    if (theirs.type === 'part-failed') { // the second half here, after the first
      try {
        theirs = await convertRest(lib, file.slice(split.cut), split.header, options);
      } catch (e) {
        if (!(e instanceof FileError)) throw e;
        theirs = { type: 'part-error', message: e.message, file: true };
      }
    }
    // The second half's line 1 is the copy of the header; its line n is the file's line n - 1 + (lines of the first half).
    const offset = conv.lines - 1;
    const renumber = (text) => text
      .replace(/^line (\d+)/, (_, n) => `line ${Number(n) + offset}`)
      .replace(/after line (\d+) \(byte (\d+)/, (_, n, b) => `after line ${Number(n) + offset} (byte ${Number(b) + split.cut - split.header.length}`);
    if (theirs.type === 'part-error') throw theirs.file ? new FileError(renumber(theirs.message)) : new Error(theirs.message);
    stats.skipped += theirs.stats.skipped;
    for (const b of theirs.stats.bad) if (stats.bad.length < MAX_REPORTED) stats.bad.push({ ...b, where: renumber(b.where) });
    // JSON: the second half's rows each start with ",\n" and it closes the
    // array; when the first half wrote no row, the array opens here instead.
    // .npy: the header says the rows of both.
    const json = options.output.format === 'json';
    if (json && stats.rows === 0) blobs = [theirs.stats.rows ? '[\n' : '[]\n', theirs.blob.slice(theirs.stats.rows ? 2 : theirs.blob.size)];
    else blobs = [conv.head(stats.rows + theirs.stats.rows), ...mine.blobs, theirs.blob];
    stats.rows += theirs.stats.rows;
  }
  const [type] = conv.type;
  const blob = new Blob(blobs, { type });
  const ms = performance.now() - started;
  const skipped = stats.skipped ? ` ${stats.skipped.toLocaleString('en')} bad ${stats.skipped === 1 ? 'row was' : 'rows were'} skipped${stats.skipped > stats.bad.length ? ` (the first ${stats.bad.length} are listed)` : ''}.` : '';
  postMessage({
    type: 'done',
    blob,
    ending: conv.type[1],
    preview: conv.preview,
    rate: `${stats.rows.toLocaleString('en')} rows in ${(ms / 1000).toFixed(2)} s, ${perSecond(stats.rows, ms)}`,
    status: `Converted ${stats.rows.toLocaleString('en')} ${stats.rows === 1 ? 'row' : 'rows'} (${describeInput(stats)}).${skipped}`,
    bad: stats.bad.map((b) => `${b.where} skipped: ${b.message}: ${b.text}`),
  });
}

const perSecond = (rows, ms) => (ms > 0 ? `${Math.round((rows / ms) * 1000).toLocaleString('en')} rows/s` : '');

/** What was read, in words, for the page's status: "CSV; quaternion [w, x, y, z] from columns qw, qx, qy, qz". */
function describeInput(s) {
  const kind = { quaternion: `quaternion [${s.scalarFirst ? 'w, x, y, z' : 'x, y, z, w'}]`, matrix: 'rotation matrix', euler: `Euler ${s.seq}`, rotvec: 'rotation vector', angleAxis: 'angle-axis', mrp: 'modified Rodrigues parameters', rodrigues: 'Rodrigues (Gibbs) vector' }[s.kind] ?? s.kind;
  const unit = s.degrees === null ? '' : s.degrees ? ', degrees' : ', radians';
  const from = { text: s.delimiter === 'whitespace' ? 'text in columns' : s.delimiter === '\t' ? 'TSV' : s.delimiter === ';' ? 'text with semicolons' : 'CSV', npy: '.npy', json: 'JSON' }[s.format];
  return `${from}; ${kind}${unit} from ${s.columns.length === 1 ? `the value ${s.columns[0]}` : `columns ${s.columns.join(', ')}`}`;
}

/** The second half (after a copy of the header line): { type: 'part-done', blob, stats }; onProgress(message) now and then. */
async function convertRest(lib, file, header, options, onProgress = () => {}) {
  const conv = createConverter(lib, { ...options, continued: true });
  let lastProgress = performance.now();
  const onChunk = (bytes) => {
    const now = performance.now();
    if (now - lastProgress >= PROGRESS_MS) {
      onProgress({ type: 'part-progress', bytes, rows: conv.stats.rows, skipped: conv.stats.skipped });
      lastProgress = now;
    }
  };
  const { head, blobs } = await run(conv, file, { prelude: header, onChunk });
  return { type: 'part-done', blob: new Blob([head, ...blobs]), stats: conv.stats };
}

/** The second worker's work. */
async function convertPart({ module, file, header, options }) {
  provideModule(module);
  const lib = await init();
  postMessage(await convertRest(lib, file, header, options, postMessage));
}

const failure = (e) => ({ message: e instanceof FileError ? e.message : `the conversion failed: ${e?.message ?? e}`, file: e instanceof FileError });

self.onmessage = (event) => {
  const message = event.data;
  if (message?.type === 'start') convert(message).catch((e) => postMessage({ type: 'error', ...failure(e) })).finally(startSpare);
  else if (message?.type === 'part') convertPart(message).catch((e) => postMessage({ type: 'part-error', ...failure(e) }));
};
startSpare();
