// HeapArray, memory and convert(): every convert() pair against the
// single-value Rotation API element by element (the same core kernels, so
// the bits agree; quaternion -> matrix, which skips the normalisation, is
// checked against the textbook matrix of the unit quaternion instead),
// HeapArrays in place against plain arrays bit for bit, views after memory
// growth, freed, doubly freed and foreign handles, a bad element in the
// middle of a chunk, and the heap's size over many allocations and long
// plain-array conversions.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { bits, EPS, random, sameBits } from './helpers.mjs';

const { Rotation, RotationArray, HeapArray, memory, convert } = await init();

const next = random(13);
const N = 300;
const uniform = (count, scale = 1) => Float64Array.from({ length: count }, () => scale * (2 * next() - 1));
function throwsWith(fn, Class, pattern) {
  assert.throws(fn, (e) => e instanceof Class && pattern.test(e.message), `expected ${Class.name} matching ${pattern}`);
}
/** A HeapArray holding a copy of `values`. */
function onHeap(values) {
  const h = memory.alloc(values.length);
  h.array.set(values);
  return h;
}

// Inputs of every kind: random quaternions, plus the identity, half turns
// and a gimbal lock, written out in each representation through the
// single-value API (as data; each pair is then checked against it).
const special = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0.6, 0.8, 0], [Math.SQRT1_2, 0, Math.SQRT1_2, 0]];
const rotations = [...special.map((q) => Rotation.fromQuaternion(q)),
  ...Array.from({ length: N - special.length }, () => Rotation.fromQuaternion(Array.from(uniform(4))))];

// Per kind: how many numbers per element, the single-value constructor and export.
const KINDS = {
  quaternion: [4, (x, o) => Rotation.fromQuaternion(x, { scalarFirst: o.scalarFirst }), (r, o) => r.toQuaternion({ scalarFirst: o.scalarFirst })],
  matrix: [9, (x, o) => Rotation.fromMatrix(x, { tolerance: o.tolerance, orthonormalize: o.orthonormalize }), (r) => r.toMatrix().flat()],
  angleAxis: [4, (x, o) => Rotation.fromAngleAxis(x[0], x.slice(1), { degrees: o.degrees }),
    (r, o) => { const a = r.toAngleAxis({ degrees: o.degrees }); return [a.angle, ...a.axis]; }],
  rotationVector: [3, (x, o) => Rotation.fromRotationVector(x, { degrees: o.degrees }), (r, o) => r.toRotationVector({ degrees: o.degrees })],
  mrp: [3, (x) => Rotation.fromMRP(x), (r) => r.toMRP()],
  rodrigues: [3, (x) => Rotation.fromRodrigues(x), (r) => r.toRodrigues()],
  'euler:ZYX': [3, (x, o) => Rotation.fromEuler('ZYX', x, { degrees: o.degrees }), (r, o) => r.toEuler('ZYX', { degrees: o.degrees }).angles],
  'euler:zxz': [3, (x, o) => Rotation.fromEuler('zxz', x, { degrees: o.degrees }), (r, o) => r.toEuler('zxz', { degrees: o.degrees }).angles],
};
/** The rotations as kind `kind` (no half turns for rodrigues), flat. */
function written(kind, options, list = rotations) {
  const [width, , to] = KINDS[kind];
  const usable = kind === 'rodrigues' ? list.filter((r) => Math.abs(r.toQuaternion()[0]) > 1e-3) : list;
  const out = new Float64Array(width * usable.length);
  usable.forEach((r, i) => out.set(to(r, options), width * i));
  return out;
}

const OPTIONS = [
  { degrees: false, scalarFirst: true, tolerance: 1e-6, orthonormalize: false },
  { degrees: true, scalarFirst: false, tolerance: 1e-6, orthonormalize: true },
];

test('convert: every pair of kinds equals the single-value constructor and export, bit for bit', () => {
  for (const options of OPTIONS) {
    for (const from of Object.keys(KINDS)) {
      const [wi, build] = KINDS[from];
      const input = written(from, options);
      const n = input.length / wi;
      for (const to of Object.keys(KINDS)) {
        if (from === 'quaternion' && to === 'matrix') continue; // next test
        const [wo, , exportAs] = KINDS[to];
        if (to === 'rodrigues' && from !== 'rodrigues') continue; // half turns among the inputs: below
        const expected = new Float64Array(wo * n);
        for (let i = 0; i < n; ++i) expected.set(exportAs(build(Array.from(input.subarray(wi * i, wi * i + wi)), options), options), wo * i);
        sameBits(convert(from, input, to, options), expected, `${from} -> ${to} ${JSON.stringify(options)}`);
      }
    }
  }
  // To Gibbs vectors, from inputs without half turns.
  const fine = rotations.filter((r) => Math.abs(r.toQuaternion()[0]) > 1e-3);
  for (const from of Object.keys(KINDS)) {
    const [wi, build] = KINDS[from];
    const input = written(from, OPTIONS[0], fine);
    const expected = new Float64Array(3 * fine.length);
    for (let i = 0; i < fine.length; ++i) expected.set(build(Array.from(input.subarray(wi * i, wi * i + wi)), OPTIONS[0]).toRodrigues(), 3 * i);
    sameBits(convert(from, input, 'rodrigues'), expected, `${from} -> rodrigues`);
  }
});

test('convert: quaternion -> matrix is R(q) over |q|^2, from q as given', () => {
  // (1, 0, 0, 1): 90 degrees about z, not normalised: the exact matrix, and
  // so for 2^k times it, also where its squares would overflow or underflow.
  const q = Float64Array.of(1, 0, 0, 1, 2 ** 600, 0, 0, 2 ** 600, 2 ** -600, 0, 0, 2 ** -600, 3, 0, 0, 3);
  const m = convert('quaternion', q, 'matrix');
  for (let i = 0; i < 4; ++i) assert.deepEqual(Array.from(m.subarray(9 * i, 9 * i + 9)), [0, -1, 0, 1, 0, 0, 0, 0, 1], `element ${i}`);
  // The quarter turn from the rounded sqrt(1/2) (one reciprocal of |q|^2,
  // times 2: the products round to exactly 1 and 0).
  const h = Math.SQRT1_2;
  assert.deepEqual(Array.from(convert('quaternion', [h, 0, 0, h], 'matrix')), [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  assert.deepEqual(Array.from(convert('quaternion', [h, h, 0, 0], 'matrix')), [1, 0, 0, 0, 0, -1, 0, 1, 0]);
  // (1, 1, 1, 1): 120 degrees about (1, 1, 1), the cyclic permutation, exactly.
  assert.deepEqual(Array.from(convert('quaternion', [1, 1, 1, 1], 'matrix')), [0, 0, 1, 1, 0, 0, 0, 1, 0]);
  // scalar last
  assert.deepEqual(Array.from(convert('quaternion', [0, 0, 1, 1], 'matrix', { scalarFirst: false })), [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  // Random q: the textbook matrix of q/|q| (chapter eq. 1.25), within a few ulps.
  const raw = uniform(4 * N);
  const got = convert('quaternion', raw, 'matrix');
  let worst = 0;
  for (let i = 0; i < N; ++i) {
    const [w, x, y, z] = raw.subarray(4 * i, 4 * i + 4);
    const n2 = w * w + x * x + y * y + z * z;
    const R = [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
      2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
      2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z].map((v) => v / n2);
    for (let k = 0; k < 9; ++k) worst = Math.max(worst, Math.abs(got[9 * i + k] - R[k]));
  }
  assert.ok(worst <= 4 * EPS, `worst entry difference ${worst / EPS} eps`);
  throwsWith(() => convert('quaternion', [1, 0, 0, 0, 0, 0, 0, 0], 'matrix'), RangeError, /quaternion 1 \(input\[4\.\.7\]\) has zero length/);
  throwsWith(() => convert('quaternion', [1, 0, NaN, 0], 'matrix'), RangeError, /input\[2\] must be a finite number, got NaN/);
});

test('HeapArrays in and out give the plain arrays\' bits, in place', () => {
  const q = uniform(4 * N);
  const hq = onHeap(q);
  for (const to of ['matrix', 'euler:ZYX', 'rotationVector', 'quaternion', 'mrp', 'angleAxis']) {
    const plain = convert('quaternion', q, to);
    const h = memory.alloc(plain.length);
    assert.equal(convert('quaternion', hq, to, h), h, 'returns out');
    sameBits(h.array, plain, `quaternion -> ${to}, HeapArray out`);
    sameBits(convert('quaternion', hq, to), plain, `quaternion -> ${to}, HeapArray in`);
    sameBits(convert('quaternion', hq.array, to), plain, `quaternion -> ${to}, a view on WASM memory in`);
    h.free();
  }
  // In place: a HeapArray converted into itself (same numbers per element).
  const e = uniform(3 * N, 3);
  const he = onHeap(e);
  convert('rotationVector', he, 'mrp', he);
  sameBits(he.array, convert('rotationVector', e, 'mrp'), 'rotation vectors -> MRP in place');
  throwsWith(() => convert('quaternion', hq, 'matrix', hq), TypeError, /out must be a Float64Array or a HeapArray of length 2700/);
  const overlap = memory.alloc(9 * N + 4);
  overlap.array.set(q, 0);
  throwsWith(() => convert('quaternion', overlap.array.subarray(0, 4 * N), 'matrix', overlap.array.subarray(4, 4 + 9 * N)), TypeError, /out overlaps the input/);

  // RotationArray: every entry point with HeapArrays equals the plain arrays.
  const rs = RotationArray.fromQuaternions(q);
  const rh = RotationArray.fromQuaternions(hq);
  sameBits(rh.toQuaternions(), rs.toQuaternions(), 'fromQuaternions(HeapArray)');
  const m = rs.toMatrices();
  const hm = memory.alloc(9 * N);
  rs.toMatrices(hm);
  sameBits(hm.array, m, 'toMatrices(HeapArray)');
  sameBits(RotationArray.fromMatrices(hm).toQuaternions(), RotationArray.fromMatrices(m).toQuaternions(), 'fromMatrices(HeapArray)');
  const he2 = memory.alloc(3 * N);
  sameBits(rs.toEuler('xyz', { degrees: true }, he2).array, rs.toEuler('xyz', { degrees: true }), 'toEuler(HeapArray)');
  sameBits(RotationArray.fromEuler('xyz', he2, { degrees: true }).toQuaternions(),
    RotationArray.fromEuler('xyz', rs.toEuler('xyz', { degrees: true }), { degrees: true }).toQuaternions(), 'fromEuler(HeapArray)');
  sameBits(rs.toRotationVectors(he2).array, rs.toRotationVectors(), 'toRotationVectors(HeapArray)');
  sameBits(RotationArray.fromRotationVectors(he2).toQuaternions(), RotationArray.fromRotationVectors(rs.toRotationVectors()).toQuaternions(), 'fromRotationVectors(HeapArray)');
  const hq2 = memory.alloc(4 * N);
  sameBits(rs.toQuaternions({ scalarFirst: false }, hq2).array, rs.toQuaternions({ scalarFirst: false }), 'toQuaternions(HeapArray)');
  const v = uniform(3 * N, 5);
  const hv = onHeap(v);
  const hout = memory.alloc(3 * N);
  sameBits(rs.apply(hv, hout).array, rs.apply(v), 'apply(HeapArray, HeapArray)');
  sameBits(rs.apply(hv), rs.apply(v), 'apply(HeapArray)');
  rs.apply(hv, hv);
  sameBits(hv.array, rs.apply(v), 'apply in place');
  const one = RotationArray.fromQuaternions(q.subarray(0, 4));
  sameBits(one.apply(onHeap(v)), one.apply(v), 'apply 1 -> N, HeapArray');
  const t = onHeap(uniform(N));
  const other = RotationArray.fromQuaternions(uniform(4 * N));
  sameBits(rs.slerp(other, t).toQuaternions(), rs.slerp(other, t.array.slice()).toQuaternions(), 'slerp(t HeapArray)');
  const w = onHeap(uniform(N).map(Math.abs));
  assert.deepEqual(rs.mean(w).toQuaternion(), rs.mean(w.array.slice()).toQuaternion(), 'mean(HeapArray weights)');
  const mags = memory.alloc(N);
  sameBits(rs.magnitudes(mags).array, rs.magnitudes(), 'magnitudes(HeapArray)');
  for (const x of [hq, he, overlap, hm, he2, hq2, hv, hout, t, w, mags]) x.free();
  for (const x of [rs, rh, one, other]) x.free();
});

test('RotationArray results agree with Rotation element by element, also when made from HeapArrays', () => {
  const q = uniform(4 * N);
  const h = onHeap(q);
  const rs = RotationArray.fromQuaternions(h);
  const m = rs.toMatrices(memory.alloc(9 * N));
  const back = RotationArray.fromMatrices(m);
  for (let i = 0; i < N; ++i) {
    const r = Rotation.fromQuaternion(Array.from(q.subarray(4 * i, 4 * i + 4)));
    assert.deepEqual(rs.at(i).toQuaternion(), r.toQuaternion(), `element ${i}`);
    assert.deepEqual(Array.from(m.array.subarray(9 * i, 9 * i + 9)), r.toMatrix().flat(), `matrix ${i}`);
    assert.deepEqual(back.at(i).toQuaternion(), Rotation.fromMatrix(r.toMatrix()).toQuaternion(), `back ${i}`);
  }
  for (const x of [h, m, rs, back]) x.free();
});

test('a HeapArray view is re-derived after memory grows; the old view is detached', () => {
  const h = onHeap([1, 2, 3]);
  const before = h.array;
  const size = memory.byteLength;
  const big = memory.alloc(size / 8); // more than all of memory now: it must grow
  assert.ok(memory.byteLength > size, 'memory grew');
  assert.equal(before.length, 0, 'the old view is detached');
  assert.deepEqual(Array.from(h.array), [1, 2, 3], 'the new view sees the same numbers');
  assert.equal(h.array, h.array, 'one view until memory grows again');
  const out = memory.alloc(9);
  convert('quaternion', onHeap([1, 0, 0, 0]), 'matrix', out);
  assert.deepEqual(Array.from(out.array), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  big.free();
  h.free();
  out.free();
});

test('a freed HeapArray or RotationArray, a second free and a foreign handle are TypeErrors', () => {
  const h = onHeap([1, 0, 0, 0]);
  h.free();
  assert.equal(h.freed, true);
  assert.equal(String(h), 'HeapArray(length=4, freed)');
  throwsWith(() => h.array, TypeError, /HeapArray\.array: this HeapArray was freed/);
  throwsWith(() => h.free(), TypeError, /HeapArray\.free: this HeapArray was already freed/);
  throwsWith(() => convert('quaternion', h, 'matrix'), TypeError, /convert: input is a HeapArray that was freed/);
  throwsWith(() => convert('matrix', new Float64Array(9), 'quaternion', h), TypeError, /convert: out is a HeapArray that was freed/);
  throwsWith(() => RotationArray.fromQuaternions(h), TypeError, /RotationArray\.fromQuaternions: q is a HeapArray that was freed/);

  const rs = RotationArray.fromQuaternions([1, 0, 0, 0]);
  rs.free();
  assert.equal(rs.freed, true);
  for (const use of [() => rs.toMatrices(), () => rs.at(0), () => rs.apply([1, 0, 0]), () => rs.mean(), () => rs.inverse()]) {
    throwsWith(use, TypeError, /this RotationArray was freed/);
  }
  throwsWith(() => RotationArray.fromQuaternions([1, 0, 0, 0]).multiply(rs), TypeError, /other is a RotationArray that was freed/);
  throwsWith(() => rs.free(), TypeError, /RotationArray\.free: this RotationArray was already freed/);

  // Not made by memory.alloc: look-alikes and the constructor.
  const fake = { array: new Float64Array(4), length: 4, free() {} };
  throwsWith(() => convert('quaternion', fake, 'matrix'), TypeError, /convert: input is not a HeapArray of this rotcalc module/);
  throwsWith(() => RotationArray.fromQuaternions([1, 0, 0, 0]).toMatrices(fake), TypeError, /out is not a HeapArray of this rotcalc module/);
  throwsWith(() => HeapArray.prototype.free.call(fake), TypeError, /HeapArray\.free: this is not a HeapArray of this rotcalc module/);
  throwsWith(() => new HeapArray(), TypeError, /use memory\.alloc\(length\)/);
  for (const bad of [-1, 1.5, '4', 2 ** 28 + 1, NaN]) {
    throwsWith(() => memory.alloc(bad), RangeError, /memory\.alloc: length must be a whole number of doubles from 0 to 2\^28/);
  }
  assert.equal(memory.alloc(0).length, 0);
  // 2^28 doubles (2 GiB) on top of what is allocated exceeds WASM's 2 GiB.
  throwsWith(() => memory.alloc(2 ** 28), RangeError, /memory\.alloc: cannot allocate 268435456 doubles: WASM memory is full \(2 GiB at most\)/);
  memory.alloc(8).free(); // and memory still works
});

test('convert: a bad element mid-chunk is named by index and value; out is untouched from it on', () => {
  // 5000 matrices: two chunks of the scratch buffer; the bad one is in the
  // middle of the first (plain out: nothing written) and of the second.
  const n = 5000;
  const m = convert('quaternion', uniform(4 * n), 'matrix');
  for (const bad of [1234, 3777]) {
    const input = m.slice();
    input[9 * bad + 4] = 7; // not a rotation
    const out = new Float64Array(4 * n).fill(-9);
    throwsWith(() => convert('matrix', input, 'quaternion', out), RangeError,
      new RegExp(`convert: matrix ${bad} \\(input\\[${9 * bad}\\.\\.${9 * bad + 8}\\]\\) is not a rotation matrix`));
    const first = bad < 2000 ? 0 : out.findIndex((x) => x === -9);
    assert.ok(first <= 4 * bad, 'nothing at or after the bad element was written');
    assert.ok(out.subarray(4 * bad).every((x) => x === -9), 'from the bad element on, out is untouched');
    if (bad < 2000) assert.ok(out.every((x) => x === -9), 'a plain out is untouched when the bad element is in the first chunk');
    const h = onHeap(input);
    const ho = memory.alloc(4 * n);
    ho.array.fill(-9);
    throwsWith(() => convert('matrix', h, 'quaternion', ho), RangeError, new RegExp(`convert: matrix ${bad} `));
    assert.ok(ho.array.subarray(4 * bad).every((x) => x === -9), 'HeapArray out: untouched from the bad element on');
    h.free();
    ho.free();
  }
  throwsWith(() => convert('rotationVector', [0, 0, 0, 1, Infinity, 0], 'matrix'), RangeError, /rotation vector 1 \(input\[3\.\.5\]\): input\[4\] must be a finite number, got Infinity/);
  throwsWith(() => convert('quaternion', [1, 0, 0, 0, 0, 1, 0, 0], 'rodrigues'), RangeError, /convert: rotation 1 \(input\[4\.\.7\]\) is a half turn, which has no Rodrigues/);
  throwsWith(() => convert('quat', [1, 0, 0, 0], 'matrix'), TypeError, /convert: from must be one of 'quaternion', 'matrix'.*or 'euler:SEQ'/);
  throwsWith(() => convert('quaternion', [1, 0, 0, 0], 'euler:ZZX'), RangeError, /repeats an axis/);
  throwsWith(() => convert('quaternion', [1, 0, 0], 'matrix'), TypeError, /4 numbers per quaternion; its length 3/);
  throwsWith(() => convert('quaternion', [1, 0, 0, 0], 'matrix', new Float64Array(8)), TypeError, /out must be a Float64Array or a HeapArray of length 9/);
  throwsWith(() => convert('matrix', m.subarray(0, 9), 'quaternion', { tolerance: -1 }), RangeError, /options\.tolerance must be a finite number >= 0/);
  throwsWith(() => convert('matrix', m.subarray(0, 9), 'quaternion', { digits: 3 }), TypeError, /unknown option "digits"/);
});

test('memory: alloc and free of 10^5 arrays do not grow it; plain-array convert of 10^6 rotations does not either', () => {
  const size = memory.byteLength;
  for (let i = 0; i < 1e5; ++i) memory.alloc(4 + (i % 64)).free();
  const live = Array.from({ length: 1000 }, (_, i) => memory.alloc(9 + i % 7));
  for (const h of live) h.free();
  assert.equal(memory.byteLength, size);
  const n = 1e6;
  const q = uniform(4 * n);
  const m = convert('quaternion', q, 'matrix');
  const back = convert('matrix', m, 'euler:ZYX');
  convert('euler:ZYX', back, 'quaternion', q);
  assert.equal(memory.byteLength, size);
});
