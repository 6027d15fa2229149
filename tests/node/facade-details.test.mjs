// Facade details each pinned by hand: fromFrameAxes and its figures and
// messages, fromMatrix's digits option on both sides of its range, nearest's
// figures, null weights, an argument read once, the messages that name an
// option or give the remedy.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';
import { assertClose } from './helpers.mjs';

const { Rotation, so3 } = await init();
const H = Math.SQRT1_2;

test('fromFrameAxes: two columns of R; not quite orthogonal, the nearest rotation and how far', () => {
  const exact = Rotation.fromFrameAxes({ x: [0, 2, 0], y: [-3, 0, 0] }); // x -> y, y -> -x: Rz(90°)
  assertClose(exact.rotation.toQuaternion(), [H, 0, 0, H], 2.3e-16);
  assert.deepEqual([exact.angle, exact.distance], [0, 0]);
  assertClose(Rotation.fromFrameAxes({ y: [0, 0, 1], z: [0, -1, 0] }).rotation.toQuaternion(), [H, H, 0, 0], 2.3e-16); // Rx(90°)
  // x = e1 and y at 45° from it, (1, 1, 0)/sqrt 2: m = [x, y, x × y] with x × y = (0, 0, 1/sqrt 2).
  // In the plane the nearest rotation splits the 45°: Rz(-22.5°), each column
  // 22.5° from its own, so ||R - m||_F^2 = 2 * 2 (1 - cos 22.5°) + (1 - 1/sqrt 2)^2.
  const skew = Rotation.fromFrameAxes({ x: [1, 0, 0], y: [1, 1, 0] });
  assertClose(skew.rotation.toQuaternion(), [Math.cos(Math.PI / 16), 0, 0, -Math.sin(Math.PI / 16)], 2e-16);
  assertClose(skew.distance, Math.sqrt(4 * (1 - Math.cos(Math.PI / 8)) + (1 - H) ** 2), 4e-16);
  assert.ok(skew.angle > Math.PI / 8 && skew.angle < Math.PI / 2, String(skew.angle)); // the basis directions give 22.5°
  const degrees = Rotation.fromFrameAxes({ x: [1, 0, 0], y: [1, 1, 0] }, { degrees: true });
  assertClose(degrees.angle, (skew.angle * 180) / Math.PI, 1e-13);
  assert.equal(degrees.distance, skew.distance);
});

test('fromFrameAxes: each wrong shape and degenerate pair is named', () => {
  const fails = (axes, type, message) => assert.throws(() => Rotation.fromFrameAxes(axes), { name: type, message: `Rotation.fromFrameAxes: ${message}` });
  const what = "axes must be an object with two of x, y, z (the rotated frame's axes), got";
  fails('x', 'TypeError', `${what} "x"`);
  fails(null, 'TypeError', `${what} null`);
  fails([[1, 0, 0], [0, 1, 0]], 'TypeError', `${what} [[1, 0, 0], [0, 1, 0]]`);
  fails({ x: [1, 0, 0], w: [0, 1, 0] }, 'TypeError', 'unknown axis "w" (give two of x, y, z)');
  fails({ x: [1, 0, 0] }, 'TypeError', 'give exactly two of the axes x, y, z, got x');
  fails({}, 'TypeError', 'give exactly two of the axes x, y, z, got none');
  fails({ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] }, 'TypeError', 'give exactly two of the axes x, y, z, got x, y, z');
  assert.throws(() => Rotation.fromFrameAxes({ x: 'a', y: [0, 1, 0] }), /^TypeError: Rotation\.fromFrameAxes: axes\.x /);
  assert.throws(() => Rotation.fromFrameAxes({ x: [1, 0, 0], z: 'a' }), /^TypeError: Rotation\.fromFrameAxes: axes\.z /);
  fails({ x: [0, 0, 0], y: [0, 1, 0] }, 'RangeError', 'axes.x has zero length and so no direction: [0, 0, 0]');
  fails({ x: [1, 0, 0], z: [0, 0, 0] }, 'RangeError', 'axes.z has zero length and so no direction: [0, 0, 0]');
  fails({ y: [0, 1, 0], z: [0, 2, 0] }, 'RangeError', 'axes.y and axes.z are parallel, so they fix no frame: [0, 1, 0], [0, 2, 0]');
});

test('fromMatrix { digits }: a whole number from 1 to 17, 0 for none; the remedy is named', () => {
  const I = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (const digits of [0, 1, 6, 17]) assert.deepEqual(Rotation.fromMatrix(I, { digits }).toQuaternion(), [1, 0, 0, 0], String(digits));
  for (const digits of [18, -1, 1.5, 0.5, '6']) {
    assert.throws(() => Rotation.fromMatrix(I, { digits }), {
      name: digits === '6' ? 'TypeError' : 'RangeError',
      message: digits === '6' ? /Rotation\.fromMatrix: options\.digits/
        : `Rotation.fromMatrix: options.digits must be a whole number of significant digits from 1 to 17, got ${digits}`,
    });
  }
  assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1.1]]), {
    name: 'RangeError',
    message: 'Rotation.fromMatrix: m is not a rotation matrix: ||R^T R - I||_F = 0.21 exceeds the tolerance 0.000001 (det R = 1.1); ' +
      'pass { orthonormalize: true } for the nearest rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1.1]]',
  });
  // 1.1^2 - 1 = 0.21: accepted with that tolerance, refused just below it.
  assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1.1]], { tolerance: 0.2 }), /exceeds the tolerance 0\.2 /);
});

test('nearest: the rotation, the angle and the distance ||R - m||_F', () => {
  const scaled = Rotation.nearest([[2, 0, 0], [0, 2, 0], [0, 0, 2]]); // a positive multiple of I: angle 0, distance sqrt 3
  assert.deepEqual([scaled.rotation.toQuaternion(), scaled.angle, scaled.distance], [[1, 0, 0, 0], 0, Math.sqrt(3)]);
  const turned = Rotation.nearest([[0, -3, 0], [3, 0, 0], [0, 0, 3]], { degrees: true }); // 3 Rz(90°)
  assertClose(turned.rotation.toQuaternion(), [H, 0, 0, H], 2.3e-16);
  assert.equal(turned.angle, 0);
  assertClose(turned.distance, Math.sqrt(12), 1e-15); // three unit columns, each 2 too long
});

test('null weights are all 1; an element is read once', () => {
  const a = [[0, 1, 0], [-2, 0, 0]];
  const b = [[1, 0, 0], [0, 2, 0]];
  assert.deepEqual(Rotation.alignVectors(a, b, null).rotation.toQuaternion(), Rotation.alignVectors(a, b).rotation.toQuaternion());
  assert.deepEqual(Rotation.mean([Rotation.identity()], null).toQuaternion(), [1, 0, 0, 0]);
  // A list whose first element changes between reads: the vector checked is the vector used.
  let reads = 0;
  const list = [null, [0, 0, 1]];
  Object.defineProperty(list, 0, { get: () => (++reads === 1 ? [1, 0, 0] : [NaN, 0, 0]) });
  const out = Rotation.fromQuaternion([H, 0, 0, H]).apply(list);
  assertClose(out[0], [0, 1, 0], 2.3e-16);
  assert.equal(reads, 1);
});

test('so3 options are named in their messages', () => {
  assert.throws(() => so3.logMap([[1, 0, 0], [0, 1, 0], [0, 0, 1]], { tolerance: -1 }),
    { name: 'RangeError', message: 'so3.logMap: options.tolerance must be a finite number >= 0, got -1' });
});
