// RotationArray: every method against the single-value Rotation API element
// by element (same core kernels, so agreement is exact), out arguments,
// broadcasting and length mismatches, a bad element in the middle (its index
// in the message), empty arrays, and 10^6-element round trips. slerp and
// mean have no single-value counterpart here; they are checked against
// hand-derived rotations about one axis and chapter identities.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, ALL_CONVENTIONS, assertClose, random } from './helpers.mjs';

const { Rotation, RotationArray, memory } = await init();

const N = 257; // more than one element of everything, fewer than a chunk
const next = random(6);
const uniform = (count, scale = 1) => Float64Array.from({ length: count }, () => scale * (2 * next() - 1));
const Q = uniform(4 * N); // not unit, either sign
const E = uniform(3 * N, 4); // rotation vectors up to |e| ~ 7 (beyond pi)
const V = uniform(3 * N, 10);
const rs = RotationArray.fromQuaternions(Q);
const singles = Array.from({ length: N }, (_, i) => Rotation.fromQuaternion(Q.subarray(4 * i, 4 * i + 4)));

const slice = (a, i, w) => Array.from(a.subarray(i * w, (i + 1) * w));
function throwsWith(fn, Class, pattern) {
  assert.throws(fn, (e) => e instanceof Class && pattern.test(e.message), `expected ${Class.name} matching ${pattern}`);
}
/** The numbers of element i of a flat output equal `expected` exactly. */
function sameElements(actual, width, expectedOf, label) {
  assert.equal(actual.length % width, 0);
  for (let i = 0; i < actual.length / width; ++i) assert.deepEqual(slice(actual, i, width), expectedOf(i), `${label} element ${i}`);
}

test('init exports RotationArray next to Rotation; no public constructor; frozen', () => {
  assert.equal(typeof RotationArray.fromQuaternions, 'function');
  throwsWith(() => new RotationArray(), TypeError, /use RotationArray\.fromQuaternions/);
  assert.ok(Object.isFrozen(rs));
  assert.equal(rs.length, N);
  assert.equal(String(rs), `RotationArray(length=${N})`);
});

test('fromQuaternions (both orders) and toQuaternions agree with Rotation exactly', () => {
  sameElements(rs.toQuaternions(), 4, (i) => singles[i].toQuaternion(), 'toQuaternions');
  sameElements(rs.toQuaternions({ scalarFirst: false }), 4, (i) => singles[i].toQuaternion({ scalarFirst: false }), 'scalar last');
  const last = RotationArray.fromQuaternions(Q, { scalarFirst: false });
  sameElements(last.toQuaternions(), 4, (i) => Rotation.fromQuaternion(slice(Q, i, 4), { scalarFirst: false }).toQuaternion(), 'from scalar last');
  // Plain arrays and other numeric typed arrays are converted.
  assert.deepEqual(RotationArray.fromQuaternions(Array.from(Q)).toQuaternions(), rs.toQuaternions());
  const f32 = Float32Array.from(Q.subarray(0, 8));
  assert.deepEqual(RotationArray.fromQuaternions(f32).toQuaternions(),
    Float64Array.from([...Rotation.fromQuaternion(f32.subarray(0, 4)).toQuaternion(), ...Rotation.fromQuaternion(f32.subarray(4, 8)).toQuaternion()]));
});

test('at(i) returns the Rotation; negative i counts from the end', () => {
  for (let i = 0; i < N; i += 17) assert.deepEqual(rs.at(i).toQuaternion(), singles[i].toQuaternion());
  assert.ok(rs.at(0) instanceof Rotation);
  assert.deepEqual(rs.at(-1).toQuaternion(), singles[N - 1].toQuaternion());
  assert.deepEqual(rs.at(-N).toQuaternion(), singles[0].toQuaternion());
  throwsWith(() => rs.at(N), RangeError, new RegExp(`index ${N} is outside \\[-${N}, ${N - 1}\\]`));
  throwsWith(() => rs.at(-N - 1), RangeError, /outside/);
  throwsWith(() => rs.at(1.5), TypeError, /index must be an integer, got 1\.5/);
  throwsWith(() => rs.at('1'), TypeError, /index must be an integer/);
});

test('fromRotations', () => {
  const back = RotationArray.fromRotations(singles);
  assert.deepEqual(back.toQuaternions(), rs.toQuaternions());
  throwsWith(() => RotationArray.fromRotations([singles[0], [1, 0, 0, 0]]), TypeError, /rotations\[1\] must be a Rotation, got \[1, 0, 0, 0\]/);
  throwsWith(() => RotationArray.fromRotations(singles[0]), TypeError, /must be an array of Rotation/);
  assert.equal(RotationArray.fromRotations([]).length, 0);
});

test('fromMatrices and toMatrices agree with Rotation exactly (strict, loose tolerance, orthonormalize)', () => {
  const M = rs.toMatrices();
  sameElements(M, 9, (i) => singles[i].toMatrix().flat(), 'toMatrices');
  const back = RotationArray.fromMatrices(M);
  sameElements(back.toQuaternions(), 4, (i) => Rotation.fromMatrix(slice(M, i, 9)).toQuaternion(), 'fromMatrices');
  // Perturbed: rejected at the default tolerance, accepted at 1e-2 or orthonormalised, as Rotation does.
  const P = M.map((x) => x + 1e-4 * (2 * next() - 1));
  for (const options of [{ tolerance: 1e-2 }, { orthonormalize: true }]) {
    const a = RotationArray.fromMatrices(P, options);
    sameElements(a.toQuaternions(), 4, (i) => Rotation.fromMatrix(slice(P, i, 9), options).toQuaternion(), JSON.stringify(options));
  }
});

test('fromRotationVectors and toRotationVectors (radians, degrees) agree with Rotation exactly', () => {
  const a = RotationArray.fromRotationVectors(E);
  sameElements(a.toQuaternions(), 4, (i) => Rotation.fromRotationVector(slice(E, i, 3)).toQuaternion(), 'fromRotationVectors');
  const d = RotationArray.fromRotationVectors(E, { degrees: true });
  sameElements(d.toQuaternions(), 4, (i) => Rotation.fromRotationVector(slice(E, i, 3), { degrees: true }).toQuaternion(), 'degrees');
  sameElements(rs.toRotationVectors(), 3, (i) => singles[i].toRotationVector(), 'toRotationVectors');
  sameElements(rs.toRotationVectors({ degrees: true }), 3, (i) => singles[i].toRotationVector({ degrees: true }), 'toRotationVectors degrees');
});

test('fromEuler and toEuler agree with Rotation exactly in all 24 conventions', () => {
  const angles = uniform(3 * 40, 3.5);
  for (const seq of ALL_CONVENTIONS) {
    const a = RotationArray.fromEuler(seq, angles);
    sameElements(a.toQuaternions(), 4, (i) => Rotation.fromEuler(seq, slice(angles, i, 3)).toQuaternion(), `fromEuler ${seq}`);
    sameElements(rs.toEuler(seq), 3, (i) => singles[i].toEuler(seq).angles, `toEuler ${seq}`);
  }
  const deg = RotationArray.fromEuler('ZYX', angles.map((x) => x * 50), { degrees: true });
  sameElements(deg.toQuaternions(), 4, (i) => Rotation.fromEuler('ZYX', slice(angles, i, 3).map((x) => x * 50), { degrees: true }).toQuaternion(), 'degrees');
  sameElements(rs.toEuler('xzx', { degrees: true }), 3, (i) => singles[i].toEuler('xzx', { degrees: true }).angles, 'toEuler degrees');
});

// The package's fromMatrices, fromRotationVectors, toEuler and
// toRotationVectors take two elements per step (f64x2) and hand a pair with
// an element off the common path to the scalar code: each edge case below
// sits in lane 0 and in lane 1 of a pair, next to a plain rotation, and as
// the odd last element, and every result must be the single value's bits.
test('edge inputs in either lane of a pair: fromMatrices, fromRotationVectors, toEuler, toRotationVectors are the single value bit for bit', () => {
  const H = Math.SQRT1_2, plain = [0.8, 0.1, -0.4, 0.2];
  const edges = [
    [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], // identity and half turns (w = 0)
    [H, H, 0, 0], [H, 0, H, 0], [H, 0, -H, 0], [H, 0, 0, H], // quarter turns; ZYX gimbal lock at +-90 degrees
    [0.5, 0.5, 0.5, 0.5], [0.5, -0.5, 0.5, -0.5], [1e-300, 1, 0, 0], [1, 1e-300, 0, 0], [1, 1e-9, -1e-9, 0],
  ];
  const layouts = [];
  for (const e of edges) layouts.push([e, plain], [plain, e], [plain, plain, e]); // lane 0, lane 1, the odd last
  for (const quats of layouts) {
    const r = RotationArray.fromQuaternions(quats.flat());
    const single = quats.map((q) => Rotation.fromQuaternion(q));
    const label = JSON.stringify(quats);
    for (const seq of ['ZYX', 'xyz', 'ZXZ', 'yxy']) {
      sameElements(r.toEuler(seq), 3, (i) => single[i].toEuler(seq).angles, `toEuler ${seq} ${label}`);
      sameElements(r.toEuler(seq, { degrees: true }), 3, (i) => single[i].toEuler(seq, { degrees: true }).angles, `degrees ${label}`);
    }
    sameElements(r.toRotationVectors(), 3, (i) => single[i].toRotationVector(), `toRotationVectors ${label}`);
    sameElements(r.toRotationVectors({ degrees: true }), 3, (i) => single[i].toRotationVector({ degrees: true }), `degrees ${label}`);
    const m = r.toMatrices();
    sameElements(RotationArray.fromMatrices(m).toQuaternions(), 4, (i) => Rotation.fromMatrix(slice(m, i, 9)).toQuaternion(), `fromMatrices ${label}`);
    // Exact axis matrices: pivot ties in Shepperd's choice.
    const e = r.toRotationVectors();
    sameElements(RotationArray.fromRotationVectors(e).toQuaternions(), 4, (i) => Rotation.fromRotationVector(slice(e, i, 3)).toQuaternion(), `fromRotationVectors ${label}`);
  }
  // Rotation vectors of every range the exp kernel tells apart: tiny, below
  // and beyond pi / 2 of the half angle, a hair either side of pi, large.
  const angles = [0, 1e-9, 5e-5, 1e-4, 1, Math.PI / 2, Math.PI - 1e-12, Math.PI, Math.PI + 1e-12, 4.7, 2 * Math.PI, 1e3];
  const vectors = angles.flatMap((a) => [a * 0.6, -a * 0.8, 0, a, 0, 0]);
  vectors.push(0, 0, 1e-200); // odd count
  sameElements(RotationArray.fromRotationVectors(vectors).toQuaternions(), 4,
    (i) => Rotation.fromRotationVector(slice(Float64Array.from(vectors), i, 3)).toQuaternion(), 'rotation vectors by range');
  // Matrices the fast check does not settle (within the tolerance only after
  // scaling, or off it), in either lane: accepted or rejected as Rotation does.
  const I = [1, 0, 0, 0, 1, 0, 0, 0, 1], near = I.map((x, k) => x + (k === 1 ? 4e-7 : 0));
  for (const [a, b] of [[near, I], [I, near]]) {
    sameElements(RotationArray.fromMatrices([...a, ...b]).toQuaternions(), 4, (i) => Rotation.fromMatrix(i ? b : a).toQuaternion(), 'near the tolerance');
  }
  for (const at of [0, 1, 2]) {
    const m = [I, I, I].map((x, k) => (k === at ? [1, 0, 0, 0, 1, 0, 0, 0, -1] : x)).flat();
    throwsWith(() => RotationArray.fromMatrices(m), RangeError, new RegExp(`matrix ${at} \\(m\\[${9 * at}\\.\\.${9 * at + 8}\\]\\) is not a rotation matrix: det R = -1`));
  }
});

test('magnitudes are toAngleAxis().angle; inverse and multiply agree with Rotation exactly', () => {
  sameElements(rs.magnitudes(), 1, (i) => [singles[i].toAngleAxis().angle], 'magnitudes');
  sameElements(rs.inverse().toQuaternions(), 4, (i) => singles[i].inverse().toQuaternion(), 'inverse');
  const other = RotationArray.fromRotationVectors(E);
  const others = Array.from({ length: N }, (_, i) => other.at(i));
  sameElements(rs.multiply(other).toQuaternions(), 4, (i) => singles[i].multiply(others[i]).toQuaternion(), 'multiply');
  // One rotation with every element, on either side.
  const r = others[5];
  sameElements(rs.multiply(r).toQuaternions(), 4, (i) => singles[i].multiply(r).toQuaternion(), 'multiply Rotation');
  sameElements(RotationArray.fromRotations([r]).multiply(rs).toQuaternions(), 4, (i) => r.multiply(singles[i]).toQuaternion(), 'length-1 array times');
  sameElements(rs.multiply(RotationArray.fromRotations([r])).toQuaternions(), 4, (i) => singles[i].multiply(r).toQuaternion(), 'times length-1 array');
});

test('apply: each rotation its vector, one vector by each, one rotation to many', () => {
  sameElements(rs.apply(V), 3, (i) => singles[i].apply(slice(V, i, 3)), 'each');
  const v = [1, -2, 3];
  sameElements(rs.apply(v), 3, (i) => singles[i].apply(v), 'one vector');
  const one = RotationArray.fromRotations([singles[3]]);
  sameElements(one.apply(V), 3, (i) => singles[3].apply(slice(V, i, 3)), 'one rotation');
  assert.equal(one.apply(v).length, 3);
});

test('apply: a non-finite entry at any place of a pair of vectors is named (the kernels take two vectors per step)', () => {
  const one = RotationArray.fromRotations([singles[3]]);
  const each = RotationArray.fromQuaternions(Q.subarray(0, 4 * 7));
  for (const [label, r] of [['one rotation', one], ['one rotation each', each]]) {
    for (let i = 0; i < 7; ++i) {
      for (let k = 0; k < 3; ++k) {
        const v = V.slice(0, 3 * 7);
        v[3 * i + k] = k === 1 ? -Infinity : NaN;
        throwsWith(() => r.apply(v), RangeError,
          new RegExp(`vector ${i} \\(vectors\\[${3 * i}\\.\\.${3 * i + 2}\\]\\): vectors\\[${3 * i + k}\\] must be a finite number`));
      }
    }
    // Odd and even counts: every element, the last one of an odd count too.
    for (const n of [1, 2, 3, 6, 7]) {
      const v = V.subarray(0, 3 * n);
      const rot = r === one ? one : RotationArray.fromQuaternions(Q.subarray(0, 4 * n));
      sameElements(rot.apply(v), 3, (i) => singles[r === one ? 3 : i].apply(slice(v, i, 3)), `${label}, n = ${n}`);
    }
  }
});

test('out arguments: written, returned, checked; apply may work in place', () => {
  const outs = {
    toQuaternions: [new Float64Array(4 * N), (o) => rs.toQuaternions(o), () => rs.toQuaternions()],
    toQuaternionsLast: [new Float64Array(4 * N), (o) => rs.toQuaternions({ scalarFirst: false }, o), () => rs.toQuaternions({ scalarFirst: false })],
    toMatrices: [new Float64Array(9 * N), (o) => rs.toMatrices(o), () => rs.toMatrices()],
    toRotationVectors: [new Float64Array(3 * N), (o) => rs.toRotationVectors({ degrees: true }, o), () => rs.toRotationVectors({ degrees: true })],
    toRotationVectorsOutOnly: [new Float64Array(3 * N), (o) => rs.toRotationVectors(o), () => rs.toRotationVectors()],
    toEuler: [new Float64Array(3 * N), (o) => rs.toEuler('YXY', {}, o), () => rs.toEuler('YXY')],
    toEulerOutOnly: [new Float64Array(3 * N), (o) => rs.toEuler('zyx', o), () => rs.toEuler('zyx')],
    magnitudes: [new Float64Array(N), (o) => rs.magnitudes(o), () => rs.magnitudes()],
    apply: [new Float64Array(3 * N), (o) => rs.apply(V, o), () => rs.apply(V)],
  };
  for (const [name, [out, withOut, fresh]] of Object.entries(outs)) {
    assert.equal(withOut(out), out, `${name} returns out`);
    assert.deepEqual(out, fresh(), name);
  }
  throwsWith(() => rs.toMatrices(new Float64Array(9 * N - 1)), TypeError, new RegExp(`out must be a Float64Array or a HeapArray of length ${9 * N} \\(9 per rotation\\), got length ${9 * N - 1}`));
  throwsWith(() => rs.toMatrices(new Array(9 * N).fill(0)), TypeError, /out must be a Float64Array/);
  throwsWith(() => rs.magnitudes(new Float32Array(N)), TypeError, /out must be a Float64Array/);
  const inPlace = Float64Array.from(V);
  assert.equal(rs.apply(inPlace, inPlace), inPlace);
  assert.deepEqual(inPlace, rs.apply(V));
});

test('lengths that do not fit together are TypeErrors naming both', () => {
  const short = RotationArray.fromQuaternions(Q.subarray(0, 8));
  throwsWith(() => rs.multiply(short), TypeError, new RegExp(`lengths do not match \\(this has ${N}, other has 2\\)`));
  throwsWith(() => rs.apply(V.subarray(0, 6)), TypeError, new RegExp(`this has ${N}, vectors has 2`));
  throwsWith(() => rs.slerp(rs, new Float64Array(2)), TypeError, new RegExp(`this has ${N}, other has ${N}, t has 2`));
  throwsWith(() => rs.mean(new Float64Array(N - 1)), TypeError, new RegExp(`weights must hold one number per rotation \\(${N}\\), got ${N - 1}`));
  throwsWith(() => RotationArray.fromQuaternions(new Float64Array(10)), TypeError, /4 numbers per quaternion; its length 10 is not a multiple of 4/);
  throwsWith(() => RotationArray.fromMatrices(new Float64Array(10)), TypeError, /9 numbers per matrix/);
  throwsWith(() => rs.apply(new Float64Array(4)), TypeError, /3 numbers per vector/);
  throwsWith(() => RotationArray.fromQuaternions([[1, 0, 0, 0]]), TypeError, /q\[0\] must be a number, got \[1, 0, 0, 0\] \(q is flat/);
  throwsWith(() => RotationArray.fromQuaternions([1, 0, '0', 0]), TypeError, /q\[2\] must be a number, got "0"/);
  throwsWith(() => RotationArray.fromQuaternions('1 0 0 0'), TypeError, /q must be a Float64Array/);
  throwsWith(() => RotationArray.fromQuaternions(new BigInt64Array(4)), TypeError, /q must be a Float64Array/);
  throwsWith(() => rs.multiply([1, 0, 0, 0]), TypeError, /other must be a RotationArray or a Rotation/);
  throwsWith(() => RotationArray.fromQuaternions(Q, { scalar_first: true }), TypeError, /unknown option "scalar_first"/);
  throwsWith(() => rs.toEuler('ZYZX'), RangeError, /seq must be 3 letters/);
  throwsWith(() => rs.toRotationVectors(new Float64Array(3 * N), new Float64Array(3 * N)), TypeError, /pass \(out\), \(options\) or \(options, out\)/);
  throwsWith(() => rs.slerp(rs, '0.5'), TypeError, /t must be a number, or one number per element/);
  throwsWith(() => rs.mean('1'), TypeError, /weights must be a Float64Array, a HeapArray \(or an array of numbers\) of one number per rotation/);
});

test('a bad element in the middle: RangeError naming its index and value; nothing returned; the module keeps working', () => {
  // Index 5000 lies beyond the first chunk, so chunk offsets are tested too.
  const n = 6000, bad = 5000;
  const q = new Float64Array(4 * n).fill(0.5);
  q.set([0, 0, 0, 0], 4 * bad);
  throwsWith(() => RotationArray.fromQuaternions(q), RangeError,
    /fromQuaternions: quaternion 5000 \(q\[20000\.\.20003\]\) has zero length and names no rotation: \[0, 0, 0, 0\]/);
  q.set([0.5, NaN, 0.5, 0.5], 4 * bad);
  throwsWith(() => RotationArray.fromQuaternions(q), RangeError, /quaternion 5000 \(q\[20000\.\.20003\]\): q\[20001\] must be a finite number, got NaN in \[0\.5, NaN, 0\.5, 0\.5\]/);

  const m = RotationArray.fromQuaternions(new Float64Array(4 * n).fill(0.5)).toMatrices();
  m.set([1, 0, 0, 0, 1, 0, 0, 0, -1], 9 * bad);
  throwsWith(() => RotationArray.fromMatrices(m), RangeError, /matrix 5000 \(m\[45000\.\.45008\]\) is not a rotation matrix: det R = -1 is not positive \(a reflection/);
  throwsWith(() => RotationArray.fromMatrices(m, { orthonormalize: true }), RangeError, /matrix 5000 .*det R = -1/);
  m.set([1, 1e-3, 0, 0, 1, 0, 0, 0, 1], 9 * bad);
  throwsWith(() => RotationArray.fromMatrices(m), RangeError, /matrix 5000 .*\|\|R\^T R - I\|\|_F = 0\.00141421 exceeds the tolerance 0\.000001/);
  m[9 * bad + 4] = Infinity;
  throwsWith(() => RotationArray.fromMatrices(m), RangeError, /matrix 5000 \(m\[45000\.\.45008\]\): m\[45004\] must be a finite number, got Infinity/);

  const e = new Float64Array(3 * n);
  e[3 * bad + 2] = -Infinity;
  throwsWith(() => RotationArray.fromRotationVectors(e), RangeError, /rotation vector 5000 \(e\[15000\.\.15002\]\): e\[15002\] must be a finite number, got -Infinity/);
  e[3 * bad + 2] = 1.5e308;
  e[3 * bad + 1] = 1.5e308;
  throwsWith(() => RotationArray.fromRotationVectors(e), RangeError, /rotation vector 5000 .*its length overflows a double: \[0, 1\.5e\+308, 1\.5e\+308\]/);
  assert.equal(RotationArray.fromEuler('xyz', e).length, n); // any finite angle names a rotation
  e[3 * bad] = NaN;
  throwsWith(() => RotationArray.fromEuler('xyz', e), RangeError, /angle triple 5000 \(angles\[15000\.\.15002\]\): angles\[15000\] must be a finite number, got NaN/);

  const rsn = RotationArray.fromQuaternions(new Float64Array(4 * n).fill(0.5));
  const v = new Float64Array(3 * n).fill(1);
  v[3 * bad + 1] = NaN;
  const out = new Float64Array(3 * n).fill(7);
  throwsWith(() => rsn.apply(v, out), RangeError, /vector 5000 \(vectors\[15000\.\.15002\]\): vectors\[15001\] must be a finite number, got NaN in \[1, NaN, 1\]/);
  // The documented contract for out: nothing from the bad element on is written.
  assert.ok(out.subarray(3 * bad).every((x) => x === 7));
  throwsWith(() => rsn.apply([1, Infinity, 0]), RangeError, /vectors\[1\] must be a finite number, got Infinity/);

  const t = new Float64Array(n).fill(0.5);
  t[bad] = NaN;
  throwsWith(() => rsn.slerp(rsn, t), RangeError, /t\[5000\] must be a finite number, got NaN/);
  throwsWith(() => rsn.slerp(rsn, Infinity), RangeError, /t must be a finite number, got Infinity/);
  const w = new Float64Array(n).fill(1);
  w[bad] = -2;
  throwsWith(() => rsn.mean(w), RangeError, /weights\[5000\] must be >= 0, got -2/);
  w[bad] = NaN;
  throwsWith(() => rsn.mean(w), RangeError, /weights\[5000\] must be finite, got NaN/);
  throwsWith(() => rsn.mean(new Float64Array(n)), RangeError, /every weight is 0/);
  // Weights near the largest double do not overflow: the core scales by the
  // largest weight, so equal huge weights give the unweighted mean.
  assert.ok(rsn.mean(new Float64Array(n).fill(1e308)).angleTo(rsn.mean()) <= 8 * EPS);
  // Still working, and the heap has not grown.
  assert.deepEqual(RotationArray.fromQuaternions([2, 0, 0, 0]).toQuaternions(), Float64Array.of(1, 0, 0, 0));
  assert.deepEqual(Rotation.fromQuaternion([0, 0, 0, 3]).toQuaternion(), [0, 0, 0, 1]);
});

test('empty arrays', () => {
  const empty = new Float64Array(0);
  for (const a of [RotationArray.fromQuaternions(empty), RotationArray.fromMatrices([]), RotationArray.fromRotationVectors(empty),
    RotationArray.fromEuler('ZYX', empty), RotationArray.fromRotations([])]) {
    assert.equal(a.length, 0);
    for (const out of [a.toQuaternions(), a.toMatrices(), a.toRotationVectors(), a.toEuler('xyz'), a.magnitudes(),
      a.inverse().toQuaternions(), a.multiply(a).toQuaternions(), a.multiply(singles[0]).toQuaternions(), a.apply(empty),
      a.apply([1, 2, 3]), a.slerp(a, 0.5).toQuaternions(), a.slerp(singles[0], empty).toQuaternions()]) {
      assert.ok(out instanceof Float64Array && out.length === 0);
    }
    throwsWith(() => a.at(0), RangeError, /index 0 is outside the array \(length 0\)/);
    throwsWith(() => a.mean(), RangeError, /mean of an empty RotationArray is undefined/);
  }
  assert.equal(RotationArray.fromRotations([singles[0]]).apply(empty).length, 0);
});

// ------------------------------------------------------------------ slerp

const aboutZ = (angles) => RotationArray.fromRotationVectors(Float64Array.from(angles.flatMap((a) => [0, 0, a])));
const zAngle = (r) => r.toRotationVector()[2];

test('slerp about one axis is linear in the angle; endpoints exact; the shorter arc', () => {
  const a = aboutZ([0.2]), b = aboutZ([1.4]);
  const ts = [0, 0.25, 0.3, 0.5, 1, -0.5, 1.5];
  const s = a.slerp(b, Float64Array.from(ts));
  ts.forEach((t, i) => assertClose(zAngle(s.at(i)), 0.2 + 1.2 * t, 4 * EPS, `t = ${t}`));
  assert.deepEqual(s.at(0).toQuaternion(), a.at(0).toQuaternion());
  assert.deepEqual(s.at(4).toQuaternion(), b.at(0).toQuaternion());
  // From 170 to -170 degrees about z the shorter arc passes through 180.
  const far = aboutZ([170 * Math.PI / 180]).slerp(aboutZ([-170 * Math.PI / 180]), 0.5);
  assertClose(far.at(0).toAngleAxis({ degrees: true }).angle, 180, 1e-12);
});

test('slerp(a, b, t) = a (a^-1 b)^t, built from the single-value API', () => {
  const b = RotationArray.fromRotationVectors(E);
  for (const t of [0.3, 0.7, -0.2]) {
    const s = rs.slerp(b, t);
    for (let i = 0; i < N; i += 7) {
      const a = singles[i];
      const step = a.inverse().multiply(b.at(i)).toRotationVector().map((x) => x * t);
      const expected = a.multiply(Rotation.fromRotationVector(step));
      assertClose(s.at(i).angleTo(expected), 0, 32 * EPS, `element ${i}, t = ${t}`);
    }
  }
});

test('slerp near 0 and near a half turn keeps full precision', () => {
  const tiny = aboutZ([0]).slerp(aboutZ([2e-12]), 0.5).at(0);
  assertClose(tiny.toAngleAxis().angle, 1e-12, 1e-12 * 4 * EPS);
  const half = aboutZ([0]).slerp(aboutZ([Math.PI - 1e-9]), 0.5).at(0);
  assertClose(zAngle(half), (Math.PI - 1e-9) / 2, 4 * EPS);
});

test('slerp broadcasting: a Rotation, a length-1 array, one pair at many t; agrees with the expanded form exactly', () => {
  const b = RotationArray.fromRotationVectors(E);
  const t = uniform(N, 1).map((x) => (x + 1) / 2);
  const full = rs.slerp(b, t);
  for (let i = 0; i < N; i += 11) {
    const one = RotationArray.fromRotations([singles[i]]).slerp(b.at(i), t[i]);
    assert.deepEqual(one.at(0).toQuaternion(), full.at(i).toQuaternion(), `element ${i}`);
  }
  const r = b.at(3);
  const toOne = rs.slerp(r, 0.25);
  const toOneArray = rs.slerp(RotationArray.fromRotations([r]), 0.25);
  assert.deepEqual(toOne.toQuaternions(), toOneArray.toQuaternions());
  const path = RotationArray.fromRotations([singles[0]]).slerp(r, t);
  assert.equal(path.length, N);
  for (let i = 0; i < N; i += 13) {
    assert.deepEqual(path.at(i).toQuaternion(), RotationArray.fromRotations([singles[0]]).slerp(r, t[i]).at(0).toQuaternion());
  }
});

// ------------------------------------------------------------------ mean

test('mean: the bisector of two, weights, one rotation, equivariance under a common rotation', () => {
  assertClose(zAngle(aboutZ([0.3, 1.1]).mean()), 0.7, 8 * EPS);
  // Weights 3 and 1 on +-a about z: tan(x) = (3 - 1) sin(a) / ((3 + 1) cos(a)) (chordal L2 mean).
  const a = 0.6;
  assertClose(zAngle(aboutZ([a, -a]).mean([3, 1])), Math.atan2(2 * Math.sin(a), 4 * Math.cos(a)), 8 * EPS);
  assertClose(zAngle(aboutZ([a, -a]).mean(Float64Array.of(0, 5))), -a, 8 * EPS);
  assertClose(RotationArray.fromRotations([singles[9]]).mean().angleTo(singles[9]), 0, 8 * EPS);
  // mean(R r_i) = R mean(r_i): the chordal mean commutes with a common rotation.
  const R = singles[1];
  const moved = RotationArray.fromRotations([R]).multiply(rs.slerp(singles[2], 0.8));
  assertClose(moved.mean().angleTo(R.multiply(rs.slerp(singles[2], 0.8).mean())), 0, 1e-13);
});

test('mean accumulates chunk by chunk: 10^5 copies of two rotations give their bisector', () => {
  const n = 1e5;
  const e = new Float64Array(3 * n);
  for (let i = 0; i < n; ++i) e[3 * i + 2] = i % 2 ? 0.3 : 1.1;
  assertClose(zAngle(RotationArray.fromRotationVectors(e).mean()), 0.7, 8 * EPS);
});

// ------------------------------------------------------------------ big

test('10^6-element round trips; freed arrays give their memory back for the next ones', () => {
  const n = 1e6;
  const q = uniform(4 * n);
  const roundTrips = () => {
    const made = [];
    const keep = (rs) => (made.push(rs), rs);
    const a = keep(RotationArray.fromQuaternions(q));
    const qa = a.toQuaternions();
    const viaMatrices = keep(RotationArray.fromMatrices(a.toMatrices())).toQuaternions();
    const viaVectors = keep(RotationArray.fromRotationVectors(a.toRotationVectors())).toQuaternions();
    const viaEuler = keep(RotationArray.fromEuler('zxz', a.toEuler('zxz'))).toQuaternions();
    let worst = 0;
    for (let k = 0; k < 4 * n; ++k) {
      worst = Math.max(worst, Math.abs(viaMatrices[k] - qa[k]), Math.abs(viaVectors[k] - qa[k]), Math.abs(viaEuler[k] - qa[k]));
    }
    assert.ok(worst < 1e-14, `worst round-trip difference ${worst}`);
    const back = keep(keep(a.inverse()) && a.multiply(made.at(-1))).magnitudes();
    assert.ok(back.every((x) => x < 1e-14));
    for (const rs of made) rs.free();
  };
  roundTrips();
  const heap = memory.byteLength;
  roundTrips();
  assert.equal(memory.byteLength, heap);
});
