// The facade's page helpers: inspectMatrix, inspectQuaternion, explain and
// eulerFamily, against hand-derived values and the chapter's identities.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, SQRT_HALF, assertClose, add, elementary, hat, identity3, matmul, outer, scale, transpose, unit } from './helpers.mjs';

const { Rotation } = await init();

test('inspectMatrix: det and ||M^T M - I||_F of any finite matrix, by hand', () => {
  assert.deepEqual(Rotation.inspectMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), { orthogonalityError: 0, determinant: 1 });
  // A reflection: orthogonal, det -1.
  assert.deepEqual(Rotation.inspectMatrix([1, 0, 0, 0, 1, 0, 0, 0, -1]), { orthogonalityError: 0, determinant: -1 });
  // 2 I: M^T M - I = 3 I, Frobenius norm 3 sqrt(3); det 8.
  const twice = Rotation.inspectMatrix([2, 0, 0, 0, 2, 0, 0, 0, 2]);
  assertClose(twice.orthogonalityError, 3 * Math.sqrt(3), 4 * EPS);
  assert.equal(twice.determinant, 8);
  // Singular: diag(1, 1, 0): M^T M - I = diag(0, 0, -1).
  assert.deepEqual(Rotation.inspectMatrix([1, 0, 0, 0, 1, 0, 0, 0, 0]), { orthogonalityError: 1, determinant: 0 });
  assert.throws(() => Rotation.inspectMatrix([1, 0, 0]), (e) => e instanceof TypeError && /Rotation\.inspectMatrix: m must be a 3x3/.test(e.message));
  assert.throws(() => Rotation.inspectMatrix([1, 0, 0, 0, NaN, 0, 0, 0, 1]), (e) => e instanceof RangeError && /m\[4\].*NaN/.test(e.message));
});

test('inspectQuaternion: the norm before normalisation', () => {
  assert.deepEqual(Rotation.inspectQuaternion([0, 3, 0, 4]), { norm: 5 });
  assert.deepEqual(Rotation.inspectQuaternion([0, 0, 0, 0]), { norm: 0 });
  assertClose(Rotation.inspectQuaternion([1e300, 0, 1e300, 0]).norm / 1e300, Math.SQRT2, 4 * EPS);
  assert.throws(() => Rotation.inspectQuaternion([1, 0, 0]), TypeError);
  assert.throws(() => Rotation.inspectQuaternion([1, 0, Infinity, 0]), RangeError);
});

test('explain: 90 degrees about z, every step by hand', () => {
  const x = Rotation.fromQuaternion([SQRT_HALF, 0, 0, SQRT_HALF]).explain({ degrees: true });
  const Rz = [[0, -1, 0], [1, 0, 0], [0, 0, 1]];
  const t = 4 * EPS;
  assertClose(x.matrix, Rz, t);
  assertClose(x.trace, 1, t);
  assertClose(x.cosFromTrace, 0, t);
  assertClose(x.antisymmetric, [[0, -2, 0], [2, 0, 0], [0, 0, 0]], t);
  assertClose(x.sinAxis, [0, 0, 1], t);
  assertClose(x.sinNorm, 1, t);
  assert.equal(x.kind, 'general');
  assertClose(x.angle, 90, 1e-13);
  assertClose(x.axis, [0, 0, 1], t);
  assertClose([x.cosAngle, x.sinAngle], [0, 1], t);
  assertClose(x.parallel, [[0, 0, 0], [0, 0, 0], [0, 0, 1]], t);
  assertClose(x.perpendicular, [[1, 0, 0], [0, 1, 0], [0, 0, 0]], t);
  assertClose(x.cross, [[0, -1, 0], [1, 0, 0], [0, 0, 0]], t);
  assertClose(x.rodrigues, Rz, t);
  assertClose(x.rotationVector, [0, 0, 90], 1e-13);
  assertClose(x.rotationVectorHat, [[0, -Math.PI / 2, 0], [Math.PI / 2, 0, 0], [0, 0, 0]], t);
  assertClose(x.exponential, Rz, t);
});

test('explain: the chapter identities hold for a general rotation, a half turn and the identity', () => {
  const v = unit([1, -2, 3]);
  const theta = 1.234;
  const R = add(add(scale(identity3(), Math.cos(theta)), scale(outer(v, v), 1 - Math.cos(theta))), scale(hat(v), Math.sin(theta))); // eq. 1.22
  const x = Rotation.fromAngleAxis(theta, v).explain();
  assertClose(x.matrix, R, 8 * EPS);
  assertClose(x.antisymmetric, add(R, scale(transpose(R), -1)), 8 * EPS);
  assertClose(x.sinAxis, v.map((c) => Math.sin(theta) * c), 8 * EPS);
  assertClose(x.parallel, outer(v, v), 8 * EPS);
  assertClose(x.cross, hat(v), 8 * EPS);
  assertClose(x.rotationVector, v.map((c) => theta * c), 8 * EPS);

  const half = Rotation.fromQuaternion([0, 0, 1, 0]).explain(); // pi about y
  assert.equal(half.kind, 'half-turn');
  assert.equal(half.sinNorm, 0);
  assertClose(half.symmetricHalf, [[0, 0, 0], [0, 1, 0], [0, 0, 0]], EPS); // v v^T, eq. 1.30
  assertClose(half.matrix, elementary('y', Math.PI), 2 * EPS);

  const id = Rotation.identity().explain();
  assert.equal(id.kind, 'identity');
  assert.equal(id.trace, 3);
  assert.deepEqual(id.rotationVector, [0, 0, 0]);
  assert.throws(() => Rotation.identity().explain({ degree: true }), /unknown option "degree"/);
});

test('eulerFamily: which sum or difference a gimbal lock fixes, by hand', () => {
  // Rz(a) Ry(90 deg) Rx(c) = Rz(a - c) Ry(90 deg).
  let f = Rotation.fromEuler('ZYX', [50, 90, 20], { degrees: true }).eulerFamily('ZYX', { degrees: true });
  assert.equal(f.gimbalLock, true);
  assert.equal(f.fixed, 'difference');
  assert.equal(f.coefficient, -1);
  assertClose(f.value, 30, 1e-9);
  assertClose(f.middle, 90, 1e-12);
  // Rx(a) Ry(90 deg) Rz(c) = Rx(a + c) Ry(90 deg).
  f = Rotation.fromEuler('XYZ', [50, 90, 20], { degrees: true }).eulerFamily('XYZ', { degrees: true });
  assert.equal(f.fixed, 'sum');
  assertClose(f.value, 70, 1e-9);
  // Proper Euler at 0: Rz(a) Rz(c).
  f = Rotation.fromEuler('ZXZ', [0.3, 0, 0.2]).eulerFamily('ZXZ');
  assert.equal(f.fixed, 'sum');
  assertClose(f.value, 0.5, 1e-15);
  assert.equal(f.middle, 0);
  assert.equal(Rotation.fromEuler('zyx', [0.1, 0.2, 0.3]).eulerFamily('zyx').gimbalLock, false);
  assert.throws(() => Rotation.identity().eulerFamily('xxy'), RangeError);
});
