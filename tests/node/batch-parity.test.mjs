// The batch forms of Davenport angles, eulerFamily and reduce, and
// RotationArray.fromEuler's one- and two-axis sequences from a HeapArray:
// each element bit for bit the single value, identities from the chapter
// (Davenport about the coordinate axes is Euler), cases by hand, and every
// error naming its index and value.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, random } from './helpers.mjs';

const { Rotation, RotationArray, memory } = await init();
const rand = random(23);
const n = 40;
const angles = Float64Array.from({ length: 3 * n }, () => (rand() * 2 - 1) * Math.PI);
const C = Math.SQRT1_2;
const AXES = [
  [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
  [[0, 0, 1], [0, 1, 0], [0, 0, 1]], // proper Euler: n3 = n1
  [[C, C, 0], [0, 0, 1], [1, 2, 0]], // tilted, n1 . n3 != 0, n3 not unit
  [[1, 0, 0], [0, C, -C], [1, 1, 1]],
];
const quats = (rs) => Array.from({ length: rs.length }, (_, i) => rs.at(i).toQuaternion());

test('RotationArray.fromDavenport: each element is Rotation.fromDavenport bit for bit, any input kind', () => {
  for (const axes of AXES) {
    for (const order of ['extrinsic', 'intrinsic']) {
      for (const degrees of [false, true]) {
        const a = degrees ? angles.map((x) => x * 57) : angles;
        const rs = RotationArray.fromDavenport(axes, order, a, { degrees });
        assert.equal(rs.length, n);
        const single = Array.from({ length: n }, (_, i) => Rotation.fromDavenport(axes, order, Array.from(a.subarray(3 * i, 3 * i + 3)), { degrees }).toQuaternion());
        assert.deepEqual(quats(rs), single, `${JSON.stringify(axes)} ${order} degrees ${degrees}`);
        assert.deepEqual(quats(RotationArray.fromDavenport(axes, order, Array.from(a), { degrees })), single);
        const h = memory.alloc(3 * n);
        h.array.set(a);
        assert.deepEqual(quats(RotationArray.fromDavenport(axes, order, h, { degrees })), single);
        h.free();
      }
    }
  }
  assert.equal(RotationArray.fromDavenport(AXES[0], 'extrinsic', []).length, 0);
});

test('Davenport about the coordinate axes is Euler (chapter identity): batch against fromEuler', () => {
  const x = [1, 0, 0], y = [0, 1, 0], z = [0, 0, 1];
  for (const [seq, axes] of [['xyz', [x, y, z]], ['zyx', [z, y, x]], ['zxz', [z, x, z]]]) {
    const d = RotationArray.fromDavenport(axes, 'extrinsic', angles);
    const e = RotationArray.fromEuler(seq, angles);
    const di = RotationArray.fromDavenport(axes, 'intrinsic', angles);
    const ei = RotationArray.fromEuler(seq.toUpperCase(), angles);
    for (let i = 0; i < n; ++i) {
      assert.ok(d.at(i).equals(e.at(i), 8 * EPS), `${seq} ${i}`);
      assert.ok(di.at(i).equals(ei.at(i), 8 * EPS), `${seq.toUpperCase()} ${i}`);
    }
  }
  // By hand: a quarter turn about x, then (fixed axes) a quarter turn about y: R = Ry(90) Rx(90).
  const rs = RotationArray.fromDavenport([x, y, z], 'extrinsic', [90, 90, 0], { degrees: true });
  assert.deepEqual(rs.at(0).toMatrix().map((r) => r.map((v) => Math.round(v))), [[0, 1, 0], [0, 0, -1], [-1, 0, 0]]);
});

test('rs.toDavenport: each triple is r.toDavenport(...).angles bit for bit; out, options, round trip', () => {
  const rs = RotationArray.fromQuaternions(Float64Array.from({ length: 4 * n }, () => rand() * 2 - 1));
  for (const axes of AXES) {
    for (const order of ['extrinsic', 'intrinsic']) {
      for (const degrees of [false, true]) {
        const got = rs.toDavenport(axes, order, { degrees });
        const single = Array.from({ length: n }, (_, i) => rs.at(i).toDavenport(axes, order, { degrees }).angles);
        assert.deepEqual(Array.from({ length: n }, (_, i) => Array.from(got.subarray(3 * i, 3 * i + 3))), single);
        const back = RotationArray.fromDavenport(axes, order, got, { degrees });
        for (let i = 0; i < n; ++i) assert.ok(back.at(i).equals(rs.at(i), 64 * EPS), `round trip ${i}`);
      }
    }
  }
  const out = new Float64Array(3 * n);
  assert.equal(rs.toDavenport(AXES[1], 'intrinsic', out), out);
  assert.deepEqual(out, rs.toDavenport(AXES[1], 'intrinsic'));
  const h = memory.alloc(3 * n);
  assert.equal(rs.toDavenport(AXES[2], 'extrinsic', { degrees: true }, h), h);
  assert.deepEqual(Float64Array.from(h.array), rs.toDavenport(AXES[2], 'extrinsic', { degrees: true }));
  h.free();
});

test('rs.eulerFamily: each element is r.eulerFamily; the gimbal lock of ZYX at pitch 90 by hand', () => {
  const locked = Rotation.fromEuler('ZYX', [30, 90, 10], { degrees: true });
  const rs = RotationArray.concat([RotationArray.fromEuler('xyz', angles), locked, Rotation.fromEuler('zyz', [10, 0, 20], { degrees: true })]);
  for (const seq of ['xyz', 'ZYX', 'zyz', 'XZX']) {
    for (const degrees of [false, true]) {
      const f = rs.eulerFamily(seq, { degrees });
      assert.ok(f.gimbalLock instanceof Uint8Array && f.value instanceof Float64Array);
      for (let i = 0; i < rs.length; ++i) {
        const one = rs.at(i).eulerFamily(seq, { degrees });
        assert.deepEqual(
          { gimbalLock: f.gimbalLock[i] === 1, fixed: f.coefficient[i] > 0 ? 'sum' : 'difference', coefficient: f.coefficient[i], value: f.value[i], middle: f.middle[i] },
          one, `${seq} ${i}`);
      }
    }
  }
  // Rz(a) Ry(90°) Rx(c) depends on a - c only: a - c = 20°.
  const f = rs.eulerFamily('ZYX', { degrees: true });
  assert.equal(f.gimbalLock[n], 1);
  assert.equal(f.coefficient[n], -1);
  assert.ok(Math.abs(f.value[n] - 20) <= 1e-12 && Math.abs(f.middle[n] - 90) <= 1e-12);
  // zyz with middle 0: the sum a + c = 30° is fixed.
  const g = rs.eulerFamily('zyz', { degrees: true });
  assert.equal(g.gimbalLock[n + 1], 1);
  assert.equal(g.coefficient[n + 1], 1);
  assert.ok(Math.abs(g.value[n + 1] - 30) <= 1e-12);
  assert.equal(RotationArray.identity(0).eulerFamily('xyz').value.length, 0);
  assert.throws(() => rs.eulerFamily('xyq'), { name: 'RangeError', message: /RotationArray\.eulerFamily: .*xyq/ });
});

test('rs.reduce: each element is r.reduce bit for bit, with Uint32Array indices; never a larger angle', () => {
  const O = Rotation.createGroup('O'), D3 = Rotation.createGroup('D3', 'X');
  const rs = RotationArray.fromRotationVectors(Float64Array.from({ length: 3 * n }, () => (rand() * 2 - 1) * 2));
  for (const options of [{ left: O }, { right: D3 }, { left: O, right: D3 }, {}, undefined, { left: Rotation.fromEuler('x', [1]) }]) {
    const red = rs.reduce(options);
    assert.ok(red.rotation instanceof RotationArray);
    assert.equal(red.rotation.length, n);
    for (const side of ['left', 'right']) {
      if (options?.[side]) assert.ok(red[side] instanceof Uint32Array && red[side].length === n);
      else assert.equal(red[side], null);
    }
    const mags = red.rotation.magnitudes(), before = rs.magnitudes();
    for (let i = 0; i < n; ++i) {
      const one = rs.at(i).reduce(options);
      assert.deepEqual(red.rotation.at(i).toQuaternion(), one.rotation.toQuaternion(), `${i}`);
      assert.equal(red.left ? red.left[i] : null, one.left);
      assert.equal(red.right ? red.right[i] : null, one.right);
      // A group holds the identity, so reducing by one never makes the angle larger.
      if (!(options?.left instanceof Rotation)) assert.ok(mags[i] <= before[i] + 4 * EPS);
    }
  }
  // By hand: a quarter turn about z reduced by the octahedral group is the identity (angle 0).
  const quarter = RotationArray.fromEuler('z', [Math.PI / 2, 0.25]);
  const r = quarter.reduce({ left: O });
  assert.ok(r.rotation.magnitudes()[0] <= 4 * EPS);
  assert.ok(O.at(r.left[0]).multiply(quarter.at(0)).equals(Rotation.identity(), 4 * EPS));
  assert.ok(Math.abs(r.rotation.magnitudes()[1] - 0.25) <= 4 * EPS); // 0.25 rad: already the smallest
  assert.throws(() => rs.reduce({ left: [1, 0, 0, 0] }), { name: 'TypeError', message: /RotationArray\.reduce: options\.left must be a RotationArray/ });
  assert.throws(() => rs.reduce({ middle: O }), { name: 'TypeError', message: /RotationArray\.reduce: unknown option "middle"/ });
  assert.throws(() => rs.reduce({ left: RotationArray.identity(0) }), { name: 'RangeError', message: /RotationArray\.reduce: options\.left is an empty RotationArray/ });
});

test('RotationArray.fromEuler with one or two letters takes a HeapArray; each element the single value', () => {
  for (const seq of ['z', 'X', 'zx', 'YZ']) {
    const k = seq.length;
    const a = angles.subarray(0, k * 10);
    const h = memory.alloc(k * 10);
    h.array.set(a);
    for (const degrees of [false, true]) {
      const fromHeap = RotationArray.fromEuler(seq, h, { degrees });
      const single = Array.from({ length: 10 }, (_, i) => Rotation.fromEuler(seq, Array.from(a.subarray(k * i, k * i + k)), { degrees }).toQuaternion());
      assert.deepEqual(quats(fromHeap), single, `${seq} degrees ${degrees}`);
      assert.deepEqual(quats(RotationArray.fromEuler(seq, a, { degrees })), single);
      assert.deepEqual(quats(RotationArray.fromEuler(seq, Array.from(a), { degrees })), single);
    }
    h.free();
  }
  // By hand: 'zx' by (90°, 90°) extrinsic is Rx(90) Rz(90).
  assert.deepEqual(RotationArray.fromEuler('zx', memoryOf([90, 90]), { degrees: true }).at(0).toMatrix().map((r) => r.map((v) => Math.round(v) + 0)),
    [[0, -1, 0], [0, 0, -1], [1, 0, 0]]);
});

function memoryOf(values) {
  const h = memory.alloc(values.length);
  h.array.set(values);
  return h;
}

test('errors name the index and the value', () => {
  const axes = AXES[0];
  assert.throws(() => RotationArray.fromDavenport(axes, 'extrinsic', [1, 2, 3, 4, NaN, 6]),
    { name: 'RangeError', message: 'RotationArray.fromDavenport: angle triple 1 (angles[3..5]): angles[4] must be a finite number, got NaN in [4, NaN, 6]' });
  assert.throws(() => RotationArray.fromDavenport(axes, 'extrinsic', [1, 2, 3, 4]),
    { name: 'TypeError', message: /RotationArray\.fromDavenport: angles must hold 3 numbers per angle triple; its length 4/ });
  // Axes are checked even with no angles to turn by.
  assert.throws(() => RotationArray.fromDavenport([[1, 0, 0], [1, 1, 0], [0, 0, 1]], 'intrinsic', []),
    { name: 'RangeError', message: /RotationArray\.fromDavenport: consecutive axes must be orthogonal, but axes\[0\] and axes\[1\] have cosine 0\.7071/ });
  assert.throws(() => RotationArray.fromDavenport([[1, 0, 0], [0, 0, 0], [0, 0, 1]], 'extrinsic', []),
    { name: 'RangeError', message: /RotationArray\.fromDavenport: axes\[1\] has zero length/ });
  assert.throws(() => RotationArray.fromDavenport(axes, 'sideways', []), { name: 'RangeError', message: /RotationArray\.fromDavenport: order must be 'extrinsic'.*got "sideways"/ });
  assert.throws(() => RotationArray.fromDavenport([[1, 0, 0]], 'extrinsic', []), { name: 'TypeError', message: /RotationArray\.fromDavenport: axes must be an array of 3 axis vectors/ });
  const rs = RotationArray.identity(3);
  assert.throws(() => rs.toDavenport([[1, 0, 0], [0, 1, 0], [0, 1, 1]], 'extrinsic'),
    { name: 'RangeError', message: /RotationArray\.toDavenport: consecutive axes must be orthogonal, but axes\[1\] and axes\[2\]/ });
  assert.throws(() => rs.toDavenport(axes, 'extrinsic', new Float64Array(8)), { name: 'TypeError', message: /RotationArray\.toDavenport: out must be a Float64Array or a HeapArray of length 9/ });
  assert.throws(() => RotationArray.fromEuler('zx', [1, 2, 3, NaN]),
    { name: 'RangeError', message: 'RotationArray.fromEuler: angle pair 1 (angles[2..3]): angles[3] must be a finite number, got NaN in [3, NaN]' });
  assert.throws(() => RotationArray.fromEuler('z', memoryOf([0, Infinity])),
    { name: 'RangeError', message: 'RotationArray.fromEuler: angle 1 (angles[1..1]): angles[1] must be a finite number, got Infinity in [Infinity]' });
  assert.throws(() => RotationArray.fromEuler('zx', memoryOf([1, 2, 3])), { name: 'TypeError', message: /angles must hold 2 numbers per angle pair; its length 3/ });
  const freed = RotationArray.identity(2);
  freed.free();
  assert.throws(() => freed.toDavenport(axes, 'extrinsic'), { name: 'TypeError', message: /RotationArray\.toDavenport: this RotationArray was freed/ });
  assert.throws(() => freed.eulerFamily('xyz'), { name: 'TypeError', message: /RotationArray\.eulerFamily: this RotationArray was freed/ });
  assert.throws(() => freed.reduce({}), { name: 'TypeError', message: /RotationArray\.reduce: this RotationArray was freed/ });
});
