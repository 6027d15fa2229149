// Every error path: the right class, a message naming the argument and the
// value, and a module that keeps working afterwards. Nothing returns NaN.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, assertClose } from './helpers.mjs';

const { Rotation } = await init();
const I = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

function throwsWith(fn, Class, pattern) {
  assert.throws(fn, (e) => e instanceof Class && pattern.test(e.message), `expected ${Class.name} matching ${pattern}`);
}

test('fromQuaternion', () => {
  throwsWith(() => Rotation.fromQuaternion([0, 0, 0, 0]), RangeError, /q has zero length.*\[0, 0, 0, 0\]/);
  throwsWith(() => Rotation.fromQuaternion([1, NaN, 0, 0]), RangeError, /q\[1\] must be a finite number, got NaN/);
  throwsWith(() => Rotation.fromQuaternion([1, 0, Infinity, 0]), RangeError, /q\[2\].*Infinity/);
  throwsWith(() => Rotation.fromQuaternion([1, 0, 0]), TypeError, /q must be an array of 4 numbers, got \[1, 0, 0\]/);
  throwsWith(() => Rotation.fromQuaternion('1 0 0 0'), TypeError, /q must be an array of 4 numbers, got "1 0 0 0"/);
  throwsWith(() => Rotation.fromQuaternion([1, '0', 0, 0]), TypeError, /q\[1\] must be a number, got "0"/);
  throwsWith(() => Rotation.fromQuaternion([1, 0, 0, 0], { scalarFirst: 'yes' }), TypeError, /options\.scalarFirst must be a boolean/);
  throwsWith(() => Rotation.fromQuaternion([1, 0, 0, 0], { scalar_first: true }), TypeError, /unknown option "scalar_first"/);
});

test('fromMatrix: non-finite, reflection, non-orthogonal, shape', () => {
  throwsWith(() => Rotation.fromMatrix([[1, 0, 0], [0, NaN, 0], [0, 0, 1]]), RangeError, /m\[1\]\[1\] must be a finite number, got NaN/);
  throwsWith(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]]), RangeError, /det R = -1 is not positive \(a reflection/);
  throwsWith(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]], { orthonormalize: true }), RangeError, /det R = -1/);
  throwsWith(() => Rotation.fromMatrix([[0, 0, 0], [0, 0, 0], [0, 0, 0]], { orthonormalize: true }), RangeError, /det R = 0 is not positive \(singular/);
  throwsWith(() => Rotation.fromMatrix([[1, 1e-3, 0], [0, 1, 0], [0, 0, 1]]), RangeError, /\|\|R\^T R - I\|\|_F = 0\.00141421 exceeds the tolerance 0\.000001 \(det R = 1\)/);
  // Regression fixture: an entry of -1.0000001 is within the default tolerance
  // (||R^T R - I||_F = 2e-7) and becomes an exact half turn about z; with a
  // tighter tolerance it is rejected. Never NaN.
  const near = [[-1.0000001, 0, 0], [0, -1, 0], [0, 0, 1]];
  assert.deepEqual(Rotation.fromMatrix(near).toQuaternion(), [0, 0, 0, 1]);
  throwsWith(() => Rotation.fromMatrix(near, { tolerance: 1e-8 }), RangeError, /not a rotation matrix: \|\|R\^T R - I\|\|_F = 2e-7/);
  throwsWith(() => Rotation.fromMatrix([[1, 0], [0, 1]]), TypeError, /3x3 array of rows or 9 numbers/);
  throwsWith(() => Rotation.fromMatrix([[1, 0, 0], [0, 1], [0, 0, 1]]), TypeError, /m\[1\] must be a row of 3 numbers/);
  throwsWith(() => Rotation.fromMatrix(I, { tolerance: -1 }), RangeError, /options\.tolerance must be a finite number >= 0, got -1/);
  throwsWith(() => Rotation.fromMatrix(I, { tolerance: NaN }), RangeError, /tolerance/);
  // A looser tolerance accepts, and the result is still an exact rotation.
  const r = Rotation.fromMatrix([[1, 1e-3, 0], [0, 1, 0], [0, 0, 1]], { tolerance: 1e-2 });
  const q = r.toQuaternion();
  assert.ok(Math.abs(Math.hypot(...q) - 1) <= 2.3e-16);
});

test('orthonormalize returns the nearest rotation and never a reflection', () => {
  const m = [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]];
  const r = Rotation.fromMatrix(m, { orthonormalize: true });
  const R = r.toMatrix();
  // Nearest rotation of [[1, t], [0, 1]] in the plane is a rotation by atan(t/2) (polar decomposition).
  const phi = Math.atan(0.05);
  const expected = [[Math.cos(phi), Math.sin(phi), 0], [-Math.sin(phi), Math.cos(phi), 0], [0, 0, 1]];
  for (let i = 0; i < 3; ++i) for (let j = 0; j < 3; ++j) assert.ok(Math.abs(R[i][j] - expected[i][j]) < 1e-15);
});

test('fromAngleAxis, fromRotationVector, fromEuler', () => {
  throwsWith(() => Rotation.fromAngleAxis(1, [0, 0, 0]), RangeError, /axis has zero length.*\[0, 0, 0\]/);
  throwsWith(() => Rotation.fromAngleAxis(NaN, [0, 0, 1]), RangeError, /angle must be finite, got NaN/);
  throwsWith(() => Rotation.fromAngleAxis('90', [0, 0, 1]), TypeError, /angle must be a number, got "90"/);
  throwsWith(() => Rotation.fromAngleAxis(1, [0, 0, 1], { degree: true }), TypeError, /unknown option "degree" \(known: degrees\)/);
  throwsWith(() => Rotation.fromRotationVector([0, -Infinity, 0]), RangeError, /e\[1\]/);
  throwsWith(() => Rotation.fromRotationVector([1.5e308, 1.5e308, 0]), RangeError, /length of e overflows/);
  assert.ok(Rotation.fromRotationVector([1e308, 1e308, 1e308]).toQuaternion().every(Number.isFinite));
  throwsWith(() => Rotation.fromEuler('xyw', [0, 0, 0]), RangeError, /seq must be 1 to 3 letters of x, y, z, got "xyw"/);
  throwsWith(() => Rotation.fromEuler('xYz', [0, 0, 0]), RangeError, /mixes cases/);
  throwsWith(() => Rotation.fromEuler('xxy', [0, 0, 0]), RangeError, /repeats an axis/);
  throwsWith(() => Rotation.fromEuler(3, [0, 0, 0]), TypeError, /seq must be a string/);
  throwsWith(() => Rotation.fromEuler('xyz', [0, 0]), TypeError, /angles must be an array of 3 numbers/);
  throwsWith(() => Rotation.identity().toEuler('abc'), RangeError, /toEuler: seq/);
});

test('operations reject non-rotations', () => {
  const r = Rotation.identity();
  throwsWith(() => r.multiply([1, 0, 0, 0]), TypeError, /other must be a Rotation/);
  throwsWith(() => r.angleTo(null), TypeError, /other must be a Rotation, got null/);
  throwsWith(() => r.apply([1, 2]), TypeError, /v must be an array of 3 numbers/);
  throwsWith(() => r.apply([1, 2, NaN]), RangeError, /v\[2\]/);
  throwsWith(() => r.equals(r, -1), RangeError, /tolerance/);
});

test('the module keeps working after errors, and no result is NaN', () => {
  for (let i = 0; i < 100; ++i) {
    assert.throws(() => Rotation.fromQuaternion([0, 0, 0, 0]));
    assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]]));
  }
  const r = Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]);
  const all = [r.toQuaternion(), r.toMatrix().flat(), r.toRotationVector(), r.toEuler('xyz').angles,
    r.toAngleAxis().axis, [r.toAngleAxis().angle]].flat();
  assert.ok(all.every(Number.isFinite));
  // Extreme but valid inputs give the rotation their direction names, found by
  // hand: only the direction of q (or of the axis) matters, never its size.
  // (1, 0, 0, 1)/sqrt 2: a quarter turn about z.
  assertClose(Rotation.fromQuaternion([1e-300, 0, 0, 1e-300]).toMatrix(), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], 2 * EPS);
  // (1, 1, -1, 1)/2: 120 degrees about (1, -1, 1)/sqrt 3; the quaternion's
  // matrix (the textbook formula with w = x = z = 1/2, y = -1/2) maps x -> z, y -> -x, z -> -y.
  assertClose(Rotation.fromQuaternion([1e300, 1e300, -1e300, 1e300]).toMatrix(), [[0, -1, 0], [0, 0, -1], [1, 0, 0]], 2 * EPS);
  // The smallest subnormal w alone: the identity, exactly.
  assert.deepEqual(Rotation.fromQuaternion([5e-324, 0, 0, 0]).toQuaternion(), [1, 0, 0, 0]);
  assert.deepEqual(Rotation.fromQuaternion([5e-324, 0, 0, 0]).toMatrix(), I);
  // A subnormal axis still names x: [cos(1/2), sin(1/2), 0, 0].
  assertClose(Rotation.fromAngleAxis(1, [1e-320, 0, 0]).toQuaternion(), [Math.cos(0.5), Math.sin(0.5), 0, 0], 2 * EPS);
  assertClose(Rotation.fromAngleAxis(-1, [0, -1e-320, 0]).toQuaternion(), [Math.cos(0.5), 0, Math.sin(0.5), 0], 2 * EPS);
  // An angle of 1e300 rad is meaningless but still a rotation about z: unit, x = y = 0.
  const huge = Rotation.fromAngleAxis(1e300, [0, 0, 1]).toQuaternion();
  assert.equal(huge[1], 0);
  assert.equal(huge[2], 0);
  assertClose(Math.hypot(...huge), 1, 2 * EPS);
});
