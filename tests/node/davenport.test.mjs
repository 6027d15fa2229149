// Davenport angles. SciPy 1.10 here has no from_davenport, so the cases are
// identities: with the coordinate axes Davenport angles are SciPy's Euler
// angles (from_euler / as_euler, run here) in all 12 sequences and both
// orders; round trips on tilted axes; gimbal lock worked by hand; and every
// error.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';
import { scipy } from './helpers.mjs';

const { Rotation } = await init();
const E = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

let seed = 99;
const next = () => { seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0; return seed / 2 ** 32; };

function chord(a, b) {
  const minus = Math.hypot(...a.map((x, k) => x - b[k]));
  const plus = Math.hypot(...a.map((x, k) => x + b[k]));
  return Math.min(minus, plus);
}

const SEQUENCES = [];
for (const i of 'xyz') for (const j of 'xyz') for (const k of 'xyz') if (i !== j && j !== k) SEQUENCES.push(i + j + k);

test('with the coordinate axes: SciPy\'s from_euler and as_euler, 12 sequences x 2 orders', () => {
  const jobs = [];
  for (const s of SEQUENCES) {
    for (const intrinsic of [false, true]) {
      for (let n = 0; n < 4; ++n) {
        const angles = [(next() - 0.5) * 2 * Math.PI, (next() - 0.5) * Math.PI, (next() - 0.5) * 2 * Math.PI];
        jobs.push({ seq: intrinsic ? s.toUpperCase() : s, axes: Array.from(s, (c) => E['xyz'.indexOf(c)]), intrinsic, angles });
      }
    }
  }
  const expected = scipy(`
import json, sys
from scipy.spatial.transform import Rotation
out = []
for j in json.load(sys.stdin):
    r = Rotation.from_euler(j['seq'], j['angles'])
    q = r.as_quat()
    out.append({'q': [q[3], q[0], q[1], q[2]], 'euler': r.as_euler(j['seq']).tolist()})
print(json.dumps(out))
`, jobs);
  jobs.forEach((j, n) => {
    const order = j.intrinsic ? 'intrinsic' : 'extrinsic';
    const r = Rotation.fromDavenport(j.axes, order, j.angles);
    assert.ok(chord(r.toQuaternion(), expected[n].q) < 1e-15, `${j.seq} ${j.angles}`);
    const d = r.toDavenport(j.axes, order);
    assert.equal(d.gimbalLock, false);
    d.angles.forEach((a, k) => assert.ok(Math.abs(a - expected[n].euler[k]) < 1e-13, `${j.seq}: ${d.angles} vs SciPy ${expected[n].euler}`));
    // And rotcalc's own toEuler, gimbal-lock flag included.
    const e = r.toEuler(j.seq);
    d.angles.forEach((a, k) => assert.ok(Math.abs(a - e.angles[k]) < 1e-13));
  });
});

test('tilted axes: round trips of random angles within the range, both orders, radians and degrees', () => {
  // n1 and n3 at angle t about n2 (n2 orthogonal to both), t from 20 to 160 degrees.
  for (let n = 0; n < 40; ++n) {
    const t = (20 + 140 * next()) * Math.PI / 180;
    const n2 = [0, 0, 1];
    const n1 = [1, 0, 0];
    const n3 = [Math.cos(t), -Math.sin(t), 0]; // n3 . (n1 x n2) = sin t: lambda = t
    const axes = [n1, n2, n3];
    for (const order of ['extrinsic', 'intrinsic']) {
      // The documented range of the middle angle: from -lambda towards
      // -lambda + pi sign(lambda), lambda = atan2(n3 . (n1 x n2), n3 . n1)
      // with n1 and n3 exchanged for 'intrinsic': here t and -t.
      const lambda = order === 'extrinsic' ? t : -t;
      const middle = -lambda + Math.sign(lambda) * Math.PI * (0.01 + 0.98 * next());
      const angles = [(next() - 0.5) * 2 * Math.PI, middle, (next() - 0.5) * 2 * Math.PI];
      const r = Rotation.fromDavenport(axes, order, angles);
      const d = r.toDavenport(axes, order);
      d.angles.forEach((a, k) => assert.ok(Math.abs(a - angles[k]) < 1e-12, `${order} t=${t}: ${d.angles} vs ${angles}`));
      const deg = r.toDavenport(axes, order, { degrees: true }).angles;
      deg.forEach((a, k) => assert.ok(Math.abs(a - angles[k] * 180 / Math.PI) < 1e-10));
      const back = Rotation.fromDavenport(axes, order, deg, { degrees: true });
      assert.ok(chord(back.toQuaternion(), r.toQuaternion()) < 1e-14);
    }
  }
});

test('axes need not be unit length; degrees are exact for quarter turns', () => {
  const r = Rotation.fromDavenport([[0, 0, 2], [0, 5, 0], [3, 0, 0]], 'intrinsic', [90, 0, 0], { degrees: true });
  assert.deepEqual(r.toQuaternion(), [0.7071067811865476, 0, 0, 0.7071067811865476]);
  // A half turn about the diagonal axis (1, 1, 0)/sqrt 2, then nothing.
  const h = Rotation.fromDavenport([[1, 1, 0], [0, 0, 1], [1, 1, 0]], 'extrinsic', [180, 0, 0], { degrees: true }).toQuaternion();
  assert.ok(chord(h, [0, Math.SQRT1_2, Math.SQRT1_2, 0]) < 1e-16);
});

test('gimbal lock by hand: the middle angle at its singular values', () => {
  // Axes z, x, z (proper): middle 0 -> only a + c is defined, given to the first.
  const zxz = [[0, 0, 1], [1, 0, 0], [0, 0, 1]];
  const locked = Rotation.fromDavenport(zxz, 'extrinsic', [0.5, 0, 0.25]).toDavenport(zxz, 'extrinsic');
  assert.equal(locked.gimbalLock, true);
  assert.ok(Math.abs(locked.angles[0] - 0.75) < 1e-15);
  assert.deepEqual(locked.angles.slice(1), [0, 0]);
  // Middle exactly a half turn (degrees are exact): Rz(c) Rx(180) Rz(a) = Rz(c - a) Rx(180)
  // = Rx(180) Rz(a - c): only a - c is defined, given to the first angle.
  const flipped = Rotation.fromDavenport(zxz, 'extrinsic', [30, 180, 15], { degrees: true }).toDavenport(zxz, 'extrinsic', { degrees: true });
  assert.equal(flipped.gimbalLock, true);
  assert.equal(flipped.angles[1], 180);
  assert.ok(Math.abs(flipped.angles[0] - 15) < 1e-13 && flipped.angles[2] === 0, `${flipped.angles}`);
  // Tilted axes: the middle angle at -lambda makes n3 turned onto n1.
  const t = 1.0;
  const axes = [[1, 0, 0], [0, 0, 1], [Math.cos(t), -Math.sin(t), 0]];
  // (lambda = t extrinsic, -t intrinsic: the singular middle angles are -lambda and -lambda + pi sign(lambda).)
  for (const [order, middle] of [['extrinsic', -t], ['extrinsic', Math.PI - t], ['intrinsic', t], ['intrinsic', t - Math.PI]]) {
    const l = Rotation.fromDavenport(axes, order, [0.3, middle, 0.2]).toDavenport(axes, order);
    assert.equal(l.gimbalLock, true, `${order} ${middle}`);
    assert.ok(Math.abs(l.angles[1] - middle) < 1e-7);
  }
  assert.equal(Rotation.fromDavenport(axes, 'intrinsic', [0.3, -t, 0.2]).toDavenport(axes, 'intrinsic').gimbalLock, false);
  // Just outside the 1e-7 band: no lock reported.
  const free = Rotation.fromDavenport(zxz, 'extrinsic', [0.5, 2e-7, 0.25]).toDavenport(zxz, 'extrinsic');
  assert.equal(free.gimbalLock, false);
  const inside = Rotation.fromDavenport(zxz, 'extrinsic', [0.5, 5e-8, 0.25]).toDavenport(zxz, 'extrinsic');
  assert.equal(inside.gimbalLock, true);
});

test('errors name the argument and the value', () => {
  const ok = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  assert.throws(() => Rotation.fromDavenport([[1, 0, 0], [0.1, 1, 0], [0, 0, 1]], 'extrinsic', [0, 0, 0]),
    { name: 'RangeError', message: /Rotation\.fromDavenport: consecutive axes must be orthogonal, but axes\[0\] and axes\[1\] have cosine 0\.0995037\d* \(at most 1e-7 in size is accepted\): \[\[1, 0, 0\], \[0\.1, 1, 0\], \[0, 0, 1\]\]/ });
  assert.throws(() => Rotation.identity().toDavenport([[1, 0, 0], [0, 1, 0], [0, 1, 1]], 'intrinsic'),
    { name: 'RangeError', message: /Rotation\.toDavenport: consecutive axes must be orthogonal, but axes\[1\] and axes\[2\]/ });
  // Just inside and outside the 1e-7 bound.
  assert.doesNotThrow(() => Rotation.fromDavenport([[1, 0, 0], [0.9e-7, 1, 0], [0, 0, 1]], 'extrinsic', [0, 0, 0]));
  assert.throws(() => Rotation.fromDavenport([[1, 0, 0], [1.1e-7, 1, 0], [0, 0, 1]], 'extrinsic', [0, 0, 0]), RangeError);
  assert.throws(() => Rotation.fromDavenport([[1, 0, 0], [0, 0, 0], [0, 0, 1]], 'extrinsic', [0, 0, 0]),
    { name: 'RangeError', message: /axes\[1\] has zero length and names no axis: \[0, 0, 0\]/ });
  assert.throws(() => Rotation.fromDavenport([[1, 0, 0], [0, 1, 0]], 'extrinsic', [0, 0, 0]),
    { name: 'TypeError', message: /axes must be an array of 3 axis vectors \[n1, n2, n3\], got \[\[1, 0, 0\], \[0, 1, 0\]\]/ });
  assert.throws(() => Rotation.fromDavenport([[1, 0, 0], [0, 1], [0, 0, 1]], 'extrinsic', [0, 0, 0]), { name: 'TypeError', message: /axes\[1\] must be an array of 3 numbers/ });
  assert.throws(() => Rotation.fromDavenport([[1, 0, 0], [0, NaN, 0], [0, 0, 1]], 'extrinsic', [0, 0, 0]), { name: 'RangeError', message: /axes\[1\]/ });
  assert.throws(() => Rotation.fromDavenport(ok, 'Extrinsic', [0, 0, 0]),
    { name: 'RangeError', message: /order must be 'extrinsic' \(fixed axes\) or 'intrinsic' \(moving axes\), got "Extrinsic"/ });
  assert.throws(() => Rotation.fromDavenport(ok, true, [0, 0, 0]), { name: 'TypeError', message: /order must be/ });
  assert.throws(() => Rotation.fromDavenport(ok, 'intrinsic', [0, 0]), { name: 'TypeError', message: /angles must be an array of 3 numbers/ });
  assert.throws(() => Rotation.fromDavenport(ok, 'intrinsic', [0, Infinity, 0]), { name: 'RangeError', message: /angles\[1\]/ });
  assert.throws(() => Rotation.fromDavenport(ok, 'intrinsic', [0, 0, 0], { degree: true }), { name: 'TypeError', message: /unknown option "degree"/ });
  assert.throws(() => Rotation.identity().toDavenport(ok, 'sideways'), { name: 'RangeError', message: /got "sideways"/ });
});
