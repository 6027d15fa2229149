// Every constructor and exporter against values derived by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import {
  EPS, SQRT_HALF, ALL_CONVENTIONS, assertClose, elementary, eulerMatrix, matmul, unit,
} from './helpers.mjs';

const { Rotation } = await init();
const Rz90 = [[0, -1, 0], [1, 0, 0], [0, 0, 1]];

test('init loads once and returns the same module', async () => {
  const again = await init();
  assert.equal(again.Rotation, Rotation);
  assert.match(again.version, /^\d+\.\d+\.\d+$/);
});

test('identity', () => {
  const r = Rotation.identity();
  assert.deepEqual(r.toQuaternion(), [1, 0, 0, 0]);
  assert.deepEqual(r.toMatrix(), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
  assert.deepEqual(r.toRotationVector(), [0, 0, 0]);
  assert.deepEqual(r.toAngleAxis(), { angle: 0, axis: [1, 0, 0] });
});

test('90 degrees about z: q = [sqrt(1/2), 0, 0, sqrt(1/2)], R = [[0,-1,0],[1,0,0],[0,0,1]]', () => {
  const r = Rotation.fromAngleAxis(Math.PI / 2, [0, 0, 1]);
  assertClose(r.toQuaternion(), [SQRT_HALF, 0, 0, SQRT_HALF], EPS);
  assertClose(r.toMatrix(), Rz90, 2 * EPS);
  assertClose(Rotation.fromAngleAxis(90, [0, 0, 7], { degrees: true }).toMatrix(), Rz90, 2 * EPS);
  assertClose(Rotation.fromQuaternion([SQRT_HALF, 0, 0, SQRT_HALF]).toMatrix(), Rz90, 2 * EPS);
  assertClose(Rotation.fromQuaternion([0, 0, 1, 1], { scalarFirst: false }).toMatrix(), Rz90, 2 * EPS);
  assertClose(Rotation.fromMatrix(Rz90).toQuaternion(), [SQRT_HALF, 0, 0, SQRT_HALF], EPS);
  assertClose(Rotation.fromMatrix(Rz90.flat()).toQuaternion(), [SQRT_HALF, 0, 0, SQRT_HALF], EPS);
  assertClose(Rotation.fromRotationVector([0, 0, Math.PI / 2]).toMatrix(), Rz90, 2 * EPS);
  assertClose(Rotation.fromRotationVector([0, 0, 90], { degrees: true }).toMatrix(), Rz90, 2 * EPS);
  assertClose(r.toRotationVector(), [0, 0, Math.PI / 2], 2 * EPS);
  assertClose(r.toRotationVector({ degrees: true }), [0, 0, 90], 1e-13);
  const aa = r.toAngleAxis({ degrees: true });
  assertClose(aa.angle, 90, 1e-13);
  assert.deepEqual(aa.axis, [0, 0, 1]);
  assertClose(r.toEuler('ZYX', { degrees: true }).angles, [90, 0, 0], 1e-13);
  assertClose(r.toEuler('xyz').angles, [0, 0, Math.PI / 2], 2 * EPS);
});

test('toQuaternion orders and canonical sign', () => {
  const r = Rotation.fromQuaternion([-0.5, 0.5, -0.5, 0.5]); // -q names the same rotation
  assert.deepEqual(r.toQuaternion(), [0.5, -0.5, 0.5, -0.5]);
  assert.deepEqual(r.toQuaternion({ scalarFirst: false }), [-0.5, 0.5, -0.5, 0.5]);
  // w == 0: the first non-zero of x, y, z is made positive; -0 becomes +0.
  const half = Rotation.fromQuaternion([-0, 0, -3, 4]);
  assert.deepEqual(half.toQuaternion(), [0, 0, 0.6, -0.8]);
  assert.ok(!Object.is(half.toQuaternion()[0], -0));
  assertClose(Rotation.fromQuaternion([2, 0, 0, 0]).toQuaternion(), [1, 0, 0, 0], 0);
});

test("fromEuler('ZYX', [a,b,c]) = Rz(a) Ry(b) Rx(c); 'zyx' = Rx(c) Ry(b) Rz(a)", () => {
  const [a, b, c] = [0.3, -0.4, 1.2];
  const Rz = elementary('z', a), Ry = elementary('y', b), Rx = elementary('x', c);
  assertClose(Rotation.fromEuler('ZYX', [a, b, c]).toMatrix(), matmul(matmul(Rz, Ry), Rx), 4 * EPS);
  const Rx2 = elementary('x', c), Rz2 = elementary('z', a);
  assertClose(Rotation.fromEuler('zyx', [a, b, c]).toMatrix(), matmul(matmul(Rx2, Ry), Rz2), 4 * EPS);
});

test('fromEuler / toEuler for all 24 conventions against hand-composed matrices', () => {
  const angles = [0.7, -0.2, 2.1];
  for (const seq of ALL_CONVENTIONS) {
    const input = seq[0] === seq[2] || seq[0] === seq[2].toUpperCase() ? [0.7, 0.9, 2.1] : angles;
    const r = Rotation.fromEuler(seq, input);
    assertClose(r.toMatrix(), eulerMatrix(seq, input), 8 * EPS, seq);
    const { angles: back, gimbalLock } = r.toEuler(seq);
    assert.equal(gimbalLock, false, seq);
    assertClose(back, input, 16 * EPS, seq); // inside the ranges: the same triple
    const deg = Rotation.fromEuler(seq, input.map((x) => (x * 180) / Math.PI), { degrees: true });
    assert.ok(deg.angleTo(r) < 8 * EPS, seq);
  }
});

test('Euler ranges are SciPy\'s', () => {
  const r = Rotation.fromQuaternion([0.1, -0.7, 0.3, 0.64]);
  for (const seq of ALL_CONVENTIONS) {
    const [a, b, c] = r.toEuler(seq).angles;
    assert.ok(Math.abs(a) <= Math.PI && Math.abs(c) <= Math.PI, seq);
    const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
    if (proper) assert.ok(b >= 0 && b <= Math.PI, seq);
    else assert.ok(Math.abs(b) <= Math.PI / 2, seq);
  }
});

test('angle-axis: toAngleAxis angle in [0, pi], axis unit', () => {
  const v = unit([1, -2, 2]);
  const r = Rotation.fromAngleAxis(-2.5, v); // = [2.5, -v]
  const { angle, axis } = r.toAngleAxis();
  assertClose(angle, 2.5, 4 * EPS);
  assertClose(axis, v.map((x) => -x), 4 * EPS);
  // Angles beyond pi wrap to the same rotation.
  assert.ok(Rotation.fromAngleAxis(2 * Math.PI - 0.5, v).angleTo(Rotation.fromAngleAxis(-0.5, v)) < 8 * EPS);
});

test('angleAxisPairs: general, half-turn and identity as the chapter defines them', () => {
  const v = unit([2, 3, 6]);
  const g = Rotation.fromAngleAxis(1, v).angleAxisPairs();
  assert.equal(g.kind, 'general');
  assert.equal(g.pairs.length, 2);
  assertClose(g.pairs[0].angle, 1, 2 * EPS);
  assertClose(g.pairs[0].axis, v, 4 * EPS);
  assert.equal(g.pairs[1].angle, -g.pairs[0].angle);
  assert.deepEqual(g.pairs[1].axis, g.pairs[0].axis.map((x) => -x));

  // A half turn built from R = 2 v v^T - I (eq. 1.30): w is exactly 0.
  const R = [0, 1, 2].map((i) => [0, 1, 2].map((j) => 2 * v[i] * v[j] - (i === j ? 1 : 0)));
  const h = Rotation.fromMatrix(R).angleAxisPairs({ degrees: true });
  assert.equal(h.kind, 'half-turn');
  assert.equal(h.pairs[0].angle, 180);
  assert.equal(h.pairs[1].angle, 180);
  assertClose(h.pairs[0].axis, v, 4 * EPS);
  assert.deepEqual(h.pairs[1].axis, h.pairs[0].axis.map((x) => -x));
  const i = Rotation.identity().angleAxisPairs();
  assert.equal(i.kind, 'identity');
  assert.equal(i.pairs[0].angle, 0);
});

test('compose, inverse, apply, angleTo, equals', () => {
  const a = Rotation.fromAngleAxis(Math.PI / 2, [0, 0, 1]);
  const b = Rotation.fromAngleAxis(Math.PI / 2, [1, 0, 0]);
  // a.multiply(b) applies b first: x -> x (b) -> y (a).
  assertClose(a.multiply(b).apply([1, 0, 0]), [0, 1, 0], 4 * EPS);
  // y -> z (b) -> z (a).
  assertClose(a.multiply(b).apply([0, 1, 0]), [0, 0, 1], 4 * EPS);
  assertClose(a.multiply(b).toMatrix(), matmul(a.toMatrix(), b.toMatrix()), 4 * EPS);
  assertClose(a.apply([1, 2, 3]), [-2, 1, 3], 4 * EPS);
  assertClose(a.inverse().apply([1, 2, 3]), [2, -1, 3], 4 * EPS);
  assert.ok(a.multiply(a.inverse()).equals(Rotation.identity(), 4 * EPS));
  assertClose(a.angleTo(b), (2 * Math.PI) / 3, 4 * EPS); // z90 then x90 is 120 deg about the diagonal
  assertClose(a.angleTo(b, { degrees: true }), 120, 1e-12);
  assert.ok(!a.equals(b));
  assert.ok(a.equals(Rotation.fromQuaternion(a.toQuaternion().map((x) => -x))));
  const tiny = Rotation.fromAngleAxis(1e-12, [0, 1, 0]);
  assertClose(Rotation.identity().angleTo(tiny), 1e-12, 1e-12 * 4 * EPS);
});

test('Rotation objects are immutable plain values', () => {
  const r = Rotation.fromEuler('xyz', [1, 2, 3]);
  const before = r.toQuaternion();
  assert.deepEqual(Reflect.ownKeys(r), []); // the state is private
  // Nothing a caller can assign reaches the state (the object is not frozen:
  // freezing each value cost a third of a single conversion).
  r.quaternion = [1, 0, 0, 0];
  r.w = 0;
  assert.deepEqual(r.toQuaternion(), before);
  assert.deepEqual(JSON.parse(JSON.stringify(r)).quaternion, before);
  delete r.quaternion;
  delete r.w;
  const q = r.toQuaternion();
  q[0] = 99;
  assert.notEqual(r.toQuaternion()[0], 99);
  assert.deepEqual(JSON.parse(JSON.stringify(r)), { quaternion: r.toQuaternion() });
  assert.throws(() => new Rotation(), /use Rotation\.identity/);
});
