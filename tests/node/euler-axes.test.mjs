// One- and two-axis Euler sequences (fromEuler('z', [a]), fromEuler('zx', [a, b])),
// against SciPy itself (Debian's SciPy 1.10 in /usr/bin/python3), against the
// three-axis sequence with a zero angle, exact cases in degrees, and errors.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';
import { scipy } from './helpers.mjs';

const { Rotation, RotationArray } = await init();

const SHORT = [];
for (const a of 'xyz') {
  SHORT.push(a, a.toUpperCase());
  for (const b of 'xyz') if (b !== a) SHORT.push(a + b, (a + b).toUpperCase());
}

function sameRotation(actual, expected, tolerance, what) {
  const dot = actual.reduce((s, x, k) => s + x * expected[k], 0);
  const sign = dot < 0 ? -1 : 1;
  for (let k = 0; k < 4; ++k) {
    assert.ok(Math.abs(actual[k] - sign * expected[k]) <= tolerance, `${what}: ${actual} vs SciPy ${expected}`);
  }
}

test('every 1- and 2-axis sequence, both cases, radians and degrees, equals SciPy from_euler', () => {
  const jobs = [];
  let s = 12345;
  const next = () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; };
  for (const seq of SHORT) {
    for (const degrees of [false, true]) {
      const span = degrees ? 720 : 4 * Math.PI;
      jobs.push({ seq, degrees, angles: Array.from({ length: seq.length }, () => (next() - 0.5) * span) });
    }
  }
  const expected = scipy(`
import json, sys
from scipy.spatial.transform import Rotation
out = []
for j in json.load(sys.stdin):
    q = Rotation.from_euler(j['seq'], j['angles'], degrees=j['degrees']).as_quat().reshape(-1, 4)[0]
    out.append([q[3], q[0], q[1], q[2]])
print(json.dumps(out))
`, jobs);
  jobs.forEach((j, i) => {
    const r = Rotation.fromEuler(j.seq, j.angles, { degrees: j.degrees });
    sameRotation(r.toQuaternion(), expected[i], 4e-16, `${j.seq} ${j.angles}`);
    const batch = RotationArray.fromEuler(j.seq, [...j.angles, ...j.angles], { degrees: j.degrees });
    assert.equal(batch.length, 2);
    assert.deepEqual(batch.at(1).toQuaternion(), r.toQuaternion(), `${j.seq}: RotationArray`);
  });
});

test('a short sequence is the three-axis one with the missing angles 0, to the last bit', () => {
  const angles = [0.7, -2.1];
  assert.deepEqual(Rotation.fromEuler('zx', angles).toQuaternion(), Rotation.fromEuler('zxy', [...angles, 0]).toQuaternion());
  assert.deepEqual(Rotation.fromEuler('ZX', angles).toQuaternion(), Rotation.fromEuler('ZXZ', [...angles, 0]).toQuaternion());
  assert.ok(Rotation.fromEuler('y', [1.3]).equals(Rotation.fromAngleAxis(1.3, [0, 1, 0]), 1e-15));
  assert.deepEqual(Rotation.fromEuler('y', 1.3).toQuaternion(), Rotation.fromEuler('Y', [1.3]).toQuaternion());
});

test('extrinsic and intrinsic two-axis sequences compose in opposite orders', () => {
  const a = 0.4, b = 1.1;
  const z = Rotation.fromAngleAxis(a, [0, 0, 1]);
  const x = Rotation.fromAngleAxis(b, [1, 0, 0]);
  // extrinsic zx: about fixed z, then fixed x: R = Rx Rz; intrinsic ZX: R = Rz Rx.
  assert.ok(Rotation.fromEuler('zx', [a, b]).equals(x.multiply(z), 1e-15));
  assert.ok(Rotation.fromEuler('ZX', [a, b]).equals(z.multiply(x), 1e-15));
});

test('degrees go through the exact-degree path: quarter and half turns are exact', () => {
  const h = Math.SQRT1_2;
  assert.deepEqual(Rotation.fromEuler('z', [90], { degrees: true }).toQuaternion(), [0.7071067811865476, 0, 0, 0.7071067811865476]);
  assert.deepEqual(Rotation.fromEuler('x', [180], { degrees: true }).toQuaternion(), [0, 1, 0, 0]);
  assert.deepEqual(Rotation.fromEuler('Z', [360], { degrees: true }).toQuaternion(), [1, 0, 0, 0]);
  // ZX (90, 90): (h + h k)(h + h i) = (1/2)(1 + i + j + k), every component exactly 1/2.
  const q = Rotation.fromEuler('ZX', [90, 90], { degrees: true }).toQuaternion();
  assert.deepEqual(q, [0.5, 0.5, 0.5, 0.5]);
  assert.ok(h > 0);
});

test('bad sequences and wrong numbers of angles name the value', () => {
  assert.throws(() => Rotation.fromEuler('', []), { name: 'RangeError', message: /Rotation\.fromEuler: seq must be 1 to 3 letters of x, y, z, got ""/ });
  assert.throws(() => Rotation.fromEuler('zyxz', [0, 0, 0, 0]), { name: 'RangeError', message: /seq must be 1 to 3 letters of x, y, z, got "zyxz"/ });
  assert.throws(() => Rotation.fromEuler('zz', [0, 0]), { name: 'RangeError', message: /seq "zz" repeats an axis in consecutive positions/ });
  assert.throws(() => Rotation.fromEuler('zX', [0, 0]), { name: 'RangeError', message: /seq "zX" mixes cases/ });
  assert.throws(() => Rotation.fromEuler('zw', [0, 0]), { name: 'RangeError', message: /got "zw"/ });
  assert.throws(() => Rotation.fromEuler('zx', [1, 2, 3]), { name: 'TypeError', message: /angles must be an array of 2 numbers, one per axis of seq "zx", got \[1, 2, 3\]/ });
  assert.throws(() => Rotation.fromEuler('z', [1, 2]), { name: 'TypeError', message: /angles must be an array of 1 numbers, one per axis of seq "z", got \[1, 2\]/ });
  assert.throws(() => Rotation.fromEuler('zx', 1), { name: 'TypeError', message: /angles must be an array of 2 numbers, got 1/ });
  assert.throws(() => Rotation.fromEuler('z', [NaN]), { name: 'RangeError', message: /angles\[0\] must be finite|finite/ });
  assert.throws(() => Rotation.fromEuler('zx', [0, Infinity]), RangeError);
  assert.throws(() => RotationArray.fromEuler('zx', [1, 2, 3]), { name: 'TypeError', message: /RotationArray\.fromEuler: angles/ });
  assert.throws(() => RotationArray.fromEuler('zx', [1, NaN]), { name: 'RangeError', message: /RotationArray\.fromEuler/ });
  // toEuler stays three-axis.
  assert.throws(() => Rotation.identity().toEuler('zx'), { name: 'RangeError', message: /Rotation\.toEuler: seq must be 3 letters of x, y, z, got "zx"/ });
});
