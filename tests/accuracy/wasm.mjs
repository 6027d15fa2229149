// The WASM side of the accuracy report: a coprocess of
// build/accuracy/rotcalc_accuracy (started by it, never by hand). It loads
// dist/rotcalc_wasm.mjs, reads the harness's inputs on stdin, runs each route
// as the same chain of the module's batch functions that the facade calls
// (src/bindings/bindings.cpp -> src/core/batch.hpp), and writes the outputs
// back on stdout. It only moves numbers; every error is measured by the
// harness against its quad reference, on identical inputs.
//
// Protocol (little endian): request = int32 route, axis0, axis1, axis2,
// intrinsic, n, then n * inputSize doubles; reply = int32 status, int32 0,
// then n * outputSize doubles. Route 0 ends the session.
import createRotcalcModule from '../../dist/rotcalc_wasm.mjs';

const m = await createRotcalcModule();
const scratch = m.scratch_address();
const capacity = m.scratch_doubles();
// Three regions of the scratch buffer: input, intermediate quaternions, output.
const region = Math.floor(capacity / 3);
const chunk = Math.floor(region / 10); // the largest layout is 10 doubles
const A = scratch, B = scratch + region * 8, C = scratch + 2 * region * 8;

const tolerance = 1e-6; // the facade's default for fromMatrix
// Davenport axes by index, as davenport_axes_table in accuracy.cpp.
const DAVENPORT = [
  [1, 1, 0, 0, 0, 1, 1, -1, 0],
  [1, 2, 3, 3, 0, -1, 1, 5, 3],
  [1, 2, 3, 3, 0, -1, 1, 2, 3],
];
const axesAt = B; // the axes are written at the start of region B, before each Davenport call
function davenport(s) {
  m.HEAPF64.set(DAVENPORT[s[0]], axesAt / 8);
  return axesAt;
}
// A keyframe problem (as accuracy.cpp): 5 times, 5 quaternions, 8 times.
const KEYS = 5, TIMES = 8, KF_IN = KEYS + 4 * KEYS + TIMES, KF_COEFF = 9 * (KEYS - 1);
function keyframes(n, spline) {
  const outSize = 4 * TIMES + (spline ? KF_COEFF : 0);
  for (let i = 0; i < n; ++i) {
    const p = A + 8 * KF_IN * i, times = p, keys = p + 8 * KEYS, t = p + 8 * 5 * KEYS;
    const o = C + 8 * outSize * i;
    let status;
    if (spline) {
      const c = o + 8 * 4 * TIMES;
      status = m.spline_coefficients(times, keys, KEYS, c) || m.spline_evaluate(times, keys, c, KEYS, t, TIMES, 0, o);
    } else {
      m.segment_rotation_vectors(keys, KEYS, B);
      status = m.keyframe_slerp(times, keys, B, KEYS, t, TIMES, o);
    }
    if (status) return status;
  }
  return 0;
}
// route id -> [input size, output size, (n, seq) => status]; ids as in accuracy.cpp.
const routes = {
  1: [9, 4, (n) => m.from_matrices(A, n, tolerance, false, C, 0)],
  2: [4, 9, (n) => m.from_quaternions(A, n, true, B) || (m.to_matrices(B, n, C), 0)],
  3: [9, 9, (n) => m.from_matrices(A, n, tolerance, false, B, 0) || (m.to_matrices(B, n, C), 0)],
  4: [4, 4, (n) => m.from_quaternions(A, n, true, C) || (m.to_matrices(C, n, B), 0) ||
    m.from_matrices(B, n, tolerance, false, C, 0)],
  5: [9, 3, (n) => m.from_matrices(A, n, tolerance, false, B, 0) || (m.to_rotation_vectors(B, n, 1, C), 0)],
  6: [4, 3, (n) => m.from_quaternions(A, n, true, B) || (m.to_rotation_vectors(B, n, 1, C), 0)],
  7: [3, 9, (n) => m.from_rotation_vectors(A, n, 1, B) || (m.to_matrices(B, n, C), 0)],
  8: [3, 3, (n) => m.from_rotation_vectors(A, n, 1, B) || (m.to_rotation_vectors(B, n, 1, C), 0)],
  9: [4, 4, (n) => m.from_quaternions(A, n, true, B) || (m.to_angle_axis(B, n, 1, C), 0)],
  10: [9, 4, (n) => m.from_matrices(A, n, tolerance, false, B, 0) || (m.to_angle_axis(B, n, 1, C), 0)],
  11: [4, 4, (n) => m.from_angle_axis(A, n, 1, B) || (m.to_angle_axis(B, n, 1, C), 0)],
  12: [4, 10, (n) => m.from_quaternions(A, n, true, B) || (m.to_angle_axis_pairs(B, n, 1, C), 0)],
  13: [3, 4, (n, s) => m.from_euler(s[0], s[1], s[2], s[3], A, n, 1, C)],
  14: [4, 3, (n, s) => m.from_quaternions(A, n, true, B) ||
    (m.to_euler(s[0], s[1], s[2], s[3], B, n, 1, C, 0), 0)],
  15: [9, 3, (n, s) => m.from_matrices(A, n, tolerance, false, B, 0) ||
    (m.to_euler(s[0], s[1], s[2], s[3], B, n, 1, C, 0), 0)],
  16: [9, 9, (n) => m.from_matrices(A, n, 0, true, B, 0) || (m.to_matrices(B, n, C), 0)],
  17: [4, 9, (n) => m.convert(0, A, n, 1, true, 1, tolerance, false, C)],
  18: [3, 4, (n, s) => m.from_davenport(davenport(s), s[3], A, n, 1, C)],
  19: [4, 3, (n, s) => m.from_quaternions(A, n, true, B + 8 * 16) ||
    m.to_davenport(davenport(s), s[3], B + 8 * 16, n, 1, C, 0)],
  20: [KF_IN, 4 * TIMES, (n) => keyframes(n, false)],
  21: [KF_IN, 4 * TIMES + KF_COEFF, (n) => keyframes(n, true)],
};

// Buffered exact-length reads from stdin.
const chunks = [];
let buffered = 0;
let ended = false;
let wake = null;
process.stdin.on('data', (d) => {
  chunks.push(d);
  buffered += d.length;
  if (wake) wake();
});
process.stdin.on('end', () => {
  ended = true;
  if (wake) wake();
});
async function read(bytes) {
  while (buffered < bytes) {
    if (ended) return null;
    await new Promise((resolve) => (wake = resolve));
    wake = null;
  }
  const out = new Uint8Array(bytes);
  let filled = 0;
  while (filled < bytes) {
    const head = chunks[0];
    const take = Math.min(head.length, bytes - filled);
    out.set(head.subarray(0, take), filled);
    filled += take;
    if (take === head.length) chunks.shift();
    else chunks[0] = head.subarray(take);
  }
  buffered -= bytes;
  return out;
}

function write(bytes) {
  return new Promise((resolve) => {
    if (process.stdout.write(bytes)) resolve();
    else process.stdout.once('drain', resolve);
  });
}

for (;;) {
  const header = await read(24);
  if (!header) break;
  const [route, a0, a1, a2, intrinsic, n] = new Int32Array(header.buffer);
  if (route === 0) break;
  const [inSize, outSize, run] = routes[route];
  const input = new Float64Array((await read(n * inSize * 8)).buffer);
  const output = new Float64Array(n * outSize);
  const seq = [a0, a1, a2, intrinsic === 1];
  let status = 0;
  // Elements per pass: a region holds a pass's inputs, outputs or (region B,
  // after 16 doubles of Davenport axes) quaternions; keyframe problems are larger than 10.
  const per = Math.min(chunk, Math.floor((region - 16) / Math.max(inSize, outSize)));
  for (let start = 0; start < n && status === 0; start += per) {
    const k = Math.min(per, n - start);
    m.HEAPF64.set(input.subarray(start * inSize, (start + k) * inSize), A / 8);
    status = run(k, seq);
    output.set(m.HEAPF64.subarray(C / 8, C / 8 + k * outSize), start * outSize);
  }
  const reply = new Uint8Array(8 + output.byteLength);
  new Int32Array(reply.buffer, 0, 2).set([status, 0]);
  reply.set(new Uint8Array(output.buffer), 8);
  await write(reply);
}
process.exit(0);
