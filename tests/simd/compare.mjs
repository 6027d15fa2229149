// The SIMD build against the scalar build (ROTCALC_SIMD=OFF), bit for bit:
// every kernel with an f64x2 path (quaternion -> matrix, one rotation
// applied to many vectors, one rotation per vector) on 10^6 random inputs
// of mixed scale and a set of edge inputs, odd counts included (the scalar
// tail of each kernel).
//   node tests/simd/compare.mjs SIMD_BUILD.mjs SCALAR_BUILD.mjs
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';

const [simdPath, scalarPath] = process.argv.slice(2);
const load = async (p) => (await import(pathToFileURL(resolve(p)).href)).default();
const modules = [await load(simdPath), await load(scalarPath)];

let seed = 12345;
const next = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
const scales = [1, 1, 1, 1e-3, 1e3, 1e-160, 1e160, 1e300];
const edges = [0, -0, 1, -1, 0.5, Math.SQRT1_2, 1e-308, 5e-324, 1.7e308, -1.7e308];

/** count doubles: random of mixed scale, every 17th an edge value. */
function numbers(count) {
  const a = new Float64Array(count);
  for (let i = 0; i < count; ++i) a[i] = i % 17 === 0 ? edges[(i / 17) % edges.length | 0] : next() * scales[i % scales.length];
  return a;
}

const N = 1e6 + 1; // odd
const CHUNK = 50001;
const kernels = {
  'quaternion -> matrix (to_matrices)': [4, 9, (M, i, n, o) => M.to_matrices(i, n, o)],
  'convert quaternion -> matrix': [4, 9, (M, i, n, o) => M.convert(0, i, n, 1, true, 1, 1e-6, false, o)],
  'one rotation per vector (apply_checked)': [7, 3, (M, i, n, o) => M.apply_checked(i, 4, i + 32 * n, 3, n, o)],
  'one rotation, many vectors (apply_checked)': [7, 3, (M, i, n, o) => M.apply_checked(i, 0, i + 32 * n, 3, n, o)],
};
let failures = 0;
for (const [name, [width, outWidth, call]] of Object.entries(kernels)) {
  let compared = 0, differ = 0, statusDiffer = 0;
  for (let start = 0; start < N; start += CHUNK) {
    const n = Math.min(CHUNK, N - start);
    const input = numbers(width * n);
    if (width === 7) {
      // Unit quaternions for apply (4 n doubles), then the vectors (3 n).
      for (let i = 0; i < n; ++i) {
        const q = input.subarray(4 * i, 4 * i + 4);
        for (let k = 0; k < 4; ++k) q[k] = next();
        const l = Math.hypot(...q);
        for (let k = 0; k < 4; ++k) q[k] /= l;
      }
    }
    const outs = modules.map((M) => {
      const at = M.heap_alloc(width * n), out = M.heap_alloc(outWidth * n);
      M.HEAPF64.set(input, at / 8);
      M.HEAPF64.fill(0, out / 8, out / 8 + outWidth * n);
      const status = call(M, at, n, out) ?? 0;
      const bits = new BigUint64Array(M.HEAPF64.buffer.slice(out, out + 8 * outWidth * n));
      M.heap_free(at);
      M.heap_free(out);
      return { status, bits };
    });
    if (outs[0].status !== outs[1].status) statusDiffer++;
    for (let k = 0; k < outWidth * n; ++k) if (outs[0].bits[k] !== outs[1].bits[k]) differ++;
    compared += outWidth * n;
  }
  console.log(`${name.padEnd(44)} ${compared} doubles, ${differ} differ${statusDiffer ? `, status differs in ${statusDiffer} chunks` : ''}`);
  failures += differ + statusDiffer;
}
if (failures) {
  console.error('simd-check: the SIMD and scalar builds disagree');
  process.exit(1);
}
console.log('simd-check: the SIMD and scalar builds agree bit for bit');
