// The SIMD build against the scalar build (ROTCALC_SIMD=OFF), bit for bit:
// every kernel with an f64x2 path (quaternion -> matrix, one rotation
// applied to many vectors, one rotation per vector, slerp, and the matrix
// check with Shepperd's quaternion, Euler angles, rotation vectors and the
// exp map, both through convert() and through RotationArray's kernels) on 10^6 random inputs and a set of edge inputs, odd
// counts included (the scalar tail of each kernel). Quaternions are of mixed scale; matrices
// are rotations (from random quaternions, the edge ones exact: axis turns,
// half turns, pivot ties), some perturbed within the tolerance, and every
// chunk has one bad matrix at a different place, so the status, the index
// and the elements written before it are compared too; so for a NaN or an
// infinity among apply's vectors.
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

// Rotation matrices (row-major), 9 per element: random rotations, every 13th
// an exact edge one, every 7th perturbed by up to 1e-8 per entry (within the
// default tolerance 1e-6), and one bad matrix (a NaN, a reflection, a
// non-orthogonal one, by turns) near the end, at a place that moves from
// chunk to chunk (the kernels stop there).
const exact = [
  [1, 0, 0, 0, 1, 0, 0, 0, 1], [1, 0, 0, 0, -1, 0, 0, 0, -1], [-1, 0, 0, 0, 1, 0, 0, 0, -1],
  [-1, 0, 0, 0, -1, 0, 0, 0, 1], [0, -1, 0, 1, 0, 0, 0, 0, 1], [0, 0, 1, 0, 1, 0, -1, 0, 0],
  [1, 0, 0, 0, 0, -1, 0, 1, 0], [0, 0, 1, 1, 0, 0, 0, 1, 0], [0, 1, 0, 0, 0, 1, 1, 0, 0],
  [0, 1, 0, 1, 0, 0, 0, 0, -1], [-1, 0, 0, 0, 0, 1, 0, 1, 0], [0, 0, -1, 0, -1, 0, -1, 0, 0],
];
const bad = [[NaN, 0, 0, 0, 1, 0, 0, 0, 1], [-1, 0, 0, 0, 1, 0, 0, 0, 1], [1.1, 0, 0, 0, 1, 0, 0, 0, 1]];
let chunkNumber = 0;
function matrices(n) {
  const m = new Float64Array(9 * n);
  for (let i = 0; i < n; ++i) {
    const o = 9 * i;
    if (i % 13 === 5) {
      m.set(exact[(i / 13 | 0) % exact.length], o);
      continue;
    }
    let w = next(), x = next(), y = next(), z = next();
    if (i % 29 === 3) y = z = 0; // a turn about x: pivot ties in the diagonal
    const l = Math.hypot(w, x, y, z);
    w /= l, x /= l, y /= l, z /= l;
    m.set([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], o);
    if (i % 7 === 0) for (let k = 0; k < 9; ++k) m[o + k] += 1e-8 * next();
  }
  const at = n - 1 - ((chunkNumber * 7919) % Math.min(n, 1000)); // odd and even places
  m.set(bad[chunkNumber % bad.length], 9 * at);
  chunkNumber++;
  return m;
}

// Rotation vectors, 3 per element: random directions with angles of every
// range the exp kernel distinguishes (below 1e-4, up to pi/2, pi/2 to 3pi/2,
// a hair either side of pi, beyond 3pi/2, up to 1e3), some exact zeros and
// axis vectors.
function rotationVectors(n) {
  const e = new Float64Array(3 * n);
  const angles = [() => 1e-4 * Math.abs(next()), () => 1e-9 * next(), () => Math.PI / 2 * next(),
    () => Math.PI / 2 + Math.PI * Math.abs(next()), () => Math.PI * (1 + 1e-12 * next()), () => 2 * Math.PI * next(),
    () => 1e3 * next(), () => 0, () => Math.PI, () => Math.PI / 2];
  for (let i = 0; i < n; ++i) {
    let x = next(), y = next(), z = next();
    if (i % 11 === 4) y = z = 0;
    const l = Math.hypot(x, y, z) || 1;
    const angle = angles[i % angles.length]();
    e.set([(x / l) * angle, (y / l) * angle, (z / l) * angle], 3 * i);
  }
  return e;
}

// slerp's operands, 9 per element: q0 (4 n), q1 (4 n), t (n). Unit
// quaternions, every 9th pair equal, opposite or a hair apart; t of every
// branch (0, up to and past 1/2, 1, extrapolation both ways), and near the
// end of each chunk a t that is NaN or too large to extrapolate.
function slerpOperands(n) {
  const x = new Float64Array(9 * n);
  const unit = (o) => {
    for (let k = 0; k < 4; ++k) x[o + k] = next();
    const l = Math.hypot(x[o], x[o + 1], x[o + 2], x[o + 3]);
    for (let k = 0; k < 4; ++k) x[o + k] /= l;
  };
  const ts = [0, 0.3, 0.5, 0.5000000001, 0.7, 1, -0.5, 1.5, 0.25];
  for (let i = 0; i < n; ++i) {
    unit(4 * i);
    unit(4 * n + 4 * i);
    const kind = i % 9;
    if (kind === 1) for (let k = 0; k < 4; ++k) x[4 * n + 4 * i + k] = x[4 * i + k];
    if (kind === 2) for (let k = 0; k < 4; ++k) x[4 * n + 4 * i + k] = -x[4 * i + k];
    if (kind === 3) for (let k = 0; k < 4; ++k) x[4 * n + 4 * i + k] = x[4 * i + k] + 1e-9 * next();
    x[8 * n + i] = ts[(i * 7) % ts.length] + (i % 5 === 0 ? 0 : 0.01 * next());
  }
  x[8 * n + n - 1 - ((chunkNumber * 7919) % Math.min(n, 1000))] = chunkNumber++ % 2 ? NaN : 1e308;
  return x;
}

// Unit quaternions, 4 per element, w >= 0 as RotationArray holds them:
// random ones, and every 13th an edge one (the identity, half turns with
// w = 0, quarter turns, gimbal lock of 'ZYX' and 'XYZ' at +-90 degrees,
// the 120-degree turns about a diagonal).
const H = Math.SQRT1_2;
const edgeRotations = [
  [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [H, H, 0, 0], [H, 0, H, 0], [H, 0, -H, 0], [H, 0, 0, H],
  [0.5, 0.5, 0.5, 0.5], [0.5, -0.5, 0.5, -0.5], [0.5, 0.5, 0.5, -0.5], [0, H, H, 0], [0, H, 0, -H],
];
function unitQuaternions(n) {
  const q = new Float64Array(4 * n);
  for (let i = 0; i < n; ++i) {
    if (i % 13 === 6) {
      q.set(edgeRotations[(i / 13 | 0) % edgeRotations.length], 4 * i);
      continue;
    }
    let w = next(), x = next(), y = next(), z = next();
    if (i % 31 === 2) x = 0; // on a coordinate plane
    if (i % 37 === 1) w = 1e-9 * w; // close to a half turn
    const l = Math.hypot(w, x, y, z) * Math.sign(w || 1);
    q.set([w / l, x / l, y / l, z / l], 4 * i);
  }
  return q;
}

// Representation codes of the binding's convert(): kind | axes << 4, 6, 8 | intrinsic << 10.
const QUATERNION = 0, MATRIX = 1, ROTATION_VECTOR = 3;
const euler = (a0, a1, a2, intrinsic) => 6 | (a0 << 4) | (a1 << 6) | (a2 << 8) | (intrinsic ? 1 << 10 : 0);
const DEGREE = Math.PI / 180;

const N = 1e6 + 1; // odd
const CHUNK = 50001;
const kernels = {
  'quaternion -> matrix (to_matrices)': [4, 9, (M, i, n, o) => M.to_matrices(i, n, o)],
  'convert quaternion -> matrix': [4, 9, (M, i, n, o) => M.convert(0, i, n, 1, true, 1, 1e-6, false, o)],
  'one rotation per vector (apply_checked)': [7, 3, (M, i, n, o) => M.apply_checked(i, 4, i + 32 * n, 3, n, o)],
  'one rotation, many vectors (apply_checked)': [7, 3, (M, i, n, o) => M.apply_checked(i, 0, i + 32 * n, 3, n, o)],
  'apply_checked with a NaN or inf vector per chunk': [-7, 3, (M, i, n, o) => M.apply_checked(i, 4, i + 32 * n, 3, n, o)],
  'one rotation, a NaN or inf vector per chunk': [-7, 3, (M, i, n, o) => M.apply_checked(i, 0, i + 32 * n, 3, n, o)],
  'slerp (RotationArray.slerp), t per element': [-9, 4, (M, i, n, o) => M.slerp(i, 4, i + 32 * n, 4, i + 64 * n, 1, n, o)],
  'slerp, one q0 and one t for all': [-9, 4, (M, i, n, o) => M.slerp(i, 0, i + 32 * n, 4, i + 64 * n + 8, 0, n, o)],
  'convert quaternion (x, y, z, w) -> matrix': [4, 9, (M, i, n, o) => M.convert(QUATERNION, i, n, MATRIX, false, 1, 1e-6, false, o)],
  'convert matrix -> quaternion': [9, 4, (M, i, n, o) => M.convert(MATRIX, i, n, QUATERNION, true, 1, 1e-6, false, o)],
  "convert matrix -> euler 'ZYX'": [9, 3, (M, i, n, o) => M.convert(MATRIX, i, n, euler(2, 1, 0, true), true, 1, 1e-6, false, o)],
  "convert matrix -> euler 'xyz' degrees": [9, 3, (M, i, n, o) => M.convert(MATRIX, i, n, euler(0, 1, 2, false), true, DEGREE, 1e-6, false, o)],
  "convert matrix -> euler 'ZXZ'": [9, 3, (M, i, n, o) => M.convert(MATRIX, i, n, euler(2, 0, 2, true), true, 1, 1e-6, false, o)],
  "convert matrix -> euler 'yxy'": [9, 3, (M, i, n, o) => M.convert(MATRIX, i, n, euler(1, 0, 1, false), true, 1, 1e-6, false, o)],
  "convert quaternion -> euler 'YZX'": [4, 3, (M, i, n, o) => M.convert(QUATERNION, i, n, euler(1, 2, 0, true), true, 1, 1e-6, false, o)],
  'convert matrix -> rotation vector': [9, 3, (M, i, n, o) => M.convert(MATRIX, i, n, ROTATION_VECTOR, true, 1, 1e-6, false, o)],
  'convert rotation vector -> matrix (exp)': [-3, 9, (M, i, n, o) => M.convert(ROTATION_VECTOR, i, n, MATRIX, true, 1, 1e-6, false, o)],
  'convert rotation vector -> quaternion': [-3, 4, (M, i, n, o) => M.convert(ROTATION_VECTOR, i, n, QUATERNION, true, 1, 1e-6, false, o)],
  'convert quaternion -> rotation vector degrees': [4, 3, (M, i, n, o) => M.convert(QUATERNION, i, n, ROTATION_VECTOR, true, DEGREE, 1e-6, false, o)],
  // The RotationArray kernels (fromMatrices, fromRotationVectors, toEuler, toRotationVectors).
  'from_matrices (RotationArray.fromMatrices)': [9, 4, (M, i, n, o) => M.from_matrices(i, n, 1e-6, false, o, 0)],
  'from_matrices, tolerance 1e-9': [9, 4, (M, i, n, o) => M.from_matrices(i, n, 1e-9, false, o, 0)],
  'from_rotation_vectors (fromRotationVectors)': [-3, 4, (M, i, n, o) => M.from_rotation_vectors(i, n, 1, o)],
  "to_euler 'ZYX' (rs.toEuler)": [-4, 3, (M, i, n, o) => M.to_euler(2, 1, 0, true, i, n, 1, o, 0)],
  "to_euler 'xyz' degrees": [-4, 3, (M, i, n, o) => M.to_euler(0, 1, 2, false, i, n, DEGREE, o, 0)],
  "to_euler 'ZXZ'": [-4, 3, (M, i, n, o) => M.to_euler(2, 0, 2, true, i, n, 1, o, 0)],
  "to_euler 'yzy' degrees": [-4, 3, (M, i, n, o) => M.to_euler(1, 2, 1, false, i, n, DEGREE, o, 0)],
  'to_rotation_vectors (rs.toRotationVectors)': [-4, 3, (M, i, n, o) => M.to_rotation_vectors(i, n, 1, o)],
  'to_rotation_vectors degrees': [-4, 3, (M, i, n, o) => M.to_rotation_vectors(i, n, DEGREE, o)],
};
let failures = 0;
for (const [name, [kind, outWidth, call]] of Object.entries(kernels)) {
  const width = Math.abs(kind); // -3: rotation vectors
  let compared = 0, differ = 0, statusDiffer = 0;
  for (let start = 0; start < N; start += CHUNK) {
    const n = Math.min(CHUNK, N - start);
    const input = kind === 9 ? matrices(n) : kind === -9 ? slerpOperands(n) : kind === -3 ? rotationVectors(n)
      : kind === -4 ? unitQuaternions(n) : numbers(width * n);
    if (width === 7) {
      // Unit quaternions for apply (4 n doubles), then the vectors (3 n).
      for (let i = 0; i < n; ++i) {
        const q = input.subarray(4 * i, 4 * i + 4);
        for (let k = 0; k < 4; ++k) q[k] = next();
        const l = Math.hypot(...q);
        for (let k = 0; k < 4; ++k) q[k] /= l;
      }
      if (kind === -7) input[4 * n + 3 * (n - 1 - ((chunkNumber * 7919) % Math.min(n, 1000))) + (chunkNumber++ % 3)] = chunkNumber % 2 ? NaN : -Infinity;
    }
    const outs = modules.map((M) => {
      const at = M.heap_alloc(width * n), out = M.heap_alloc(outWidth * n);
      M.HEAPF64.set(input, at / 8);
      M.HEAPF64.fill(0, out / 8, out / 8 + outWidth * n);
      const code = call(M, at, n, out) ?? 0;
      const status = code ? `${code}@${M.error_index()},${M.error_detail(0)}` : '0';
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
