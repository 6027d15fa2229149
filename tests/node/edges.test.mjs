// Round trips at the chapter's special cases: theta near 0, near and at pi,
// and gimbal lock in all 24 Euler conventions.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, ALL_CONVENTIONS, assertClose, eulerMatrix, unit } from './helpers.mjs';

const { Rotation } = await init();
const v = unit([1, 2, 3]);

test('theta = 1e-12 keeps full relative precision through every representation', () => {
  const r = Rotation.fromAngleAxis(1e-12, v);
  assertClose(r.toAngleAxis().angle, 1e-12, 1e-12 * 4 * EPS);
  assertClose(r.toAngleAxis().axis, v, 8 * EPS);
  assertClose(r.toRotationVector(), v.map((x) => x * 1e-12), 1e-12 * 4 * EPS);
  const fromVec = Rotation.fromRotationVector(v.map((x) => x * 1e-12));
  assertClose(fromVec.toRotationVector(), v.map((x) => x * 1e-12), 1e-12 * 4 * EPS);
  const fromM = Rotation.fromMatrix(r.toMatrix());
  assertClose(fromM.toAngleAxis().angle, 1e-12, 1e-12 * 1e-3); // R holds theta to ~1e-16 absolute
  assertClose(r.angleTo(Rotation.identity()), 1e-12, 1e-12 * 4 * EPS);
});

test('theta = pi - 1e-12 round trips', () => {
  const t = Math.PI - 1e-12;
  const r = Rotation.fromAngleAxis(t, v);
  assertClose(r.toAngleAxis().angle, t, 4 * EPS);
  assertClose(r.toAngleAxis().axis, v, 1e-10);
  assertClose(Rotation.fromRotationVector(r.toRotationVector()).angleTo(r), 0, 8 * EPS);
  assertClose(Rotation.fromMatrix(r.toMatrix()).angleTo(r), 0, 8 * EPS);
});

test('exactly pi about a general axis: either axis sign reproduces the rotation', () => {
  const R = [0, 1, 2].map((i) => [0, 1, 2].map((j) => 2 * v[i] * v[j] - (i === j ? 1 : 0)));
  const r = Rotation.fromMatrix(R);
  assertClose(r.toMatrix(), R, 8 * EPS);
  const { kind, pairs } = r.angleAxisPairs();
  assert.equal(kind, 'half-turn');
  for (const p of pairs) assertClose(Rotation.fromAngleAxis(p.angle, p.axis).toMatrix(), R, 8 * EPS);
  const e = r.toRotationVector();
  assertClose(Math.hypot(...e), Math.PI, 4 * EPS);
  assertClose(Rotation.fromRotationVector(e).toMatrix(), R, 8 * EPS);
  assertClose(Rotation.fromRotationVector(e.map((x) => -x)).toMatrix(), R, 8 * EPS);
  // fromAngleAxis(fl(pi)) is 1e-16 short of a half turn: still consistent.
  const near = Rotation.fromAngleAxis(Math.PI, v);
  assertClose(near.toAngleAxis().angle, Math.PI, 4 * EPS);
});

test('gimbal lock in all 24 conventions: flagged, and the triple reproduces the rotation', () => {
  for (const seq of ALL_CONVENTIONS) {
    const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
    for (const middle of proper ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2]) {
      for (const offset of [0, 1e-15, 1e-10, 5e-8]) {
        const b = proper && middle === Math.PI ? middle - offset : middle + (middle > 0 ? -offset : offset);
        const input = [0.4, b, -1.3];
        const r = Rotation.fromEuler(seq, input);
        const { angles, gimbalLock } = r.toEuler(seq);
        assert.equal(gimbalLock, true, `${seq} middle ${b}`);
        assertClose(eulerMatrix(seq, angles), r.toMatrix(), 8 * EPS, `${seq} middle ${b}`);
        assert.ok(Rotation.fromEuler(seq, angles).angleTo(r) <= 8 * EPS, seq);
      }
      const away = Rotation.fromEuler(seq, [0.4, proper ? 1e-6 : Math.PI / 2 - 1e-6, -1.3]);
      assert.equal(away.toEuler(seq).gimbalLock, false, seq);
    }
  }
});

test('exact gimbal lock: the third angle is 0 and the first carries the rotation', () => {
  const r = Rotation.fromAngleAxis(0.7, [0, 0, 1]);
  const e = r.toEuler('zxz');
  assert.deepEqual(e.angles.map((x) => Math.abs(x) < 1e-300 ? 0 : x).slice(1), [0, 0]);
  assertClose(e.angles[0], 0.7, 4 * EPS);
  assert.equal(e.gimbalLock, true);
});

test('w = -0.0 quaternion is a half turn with a positive canonical sign', () => {
  const r = Rotation.fromQuaternion([-0, -1, 0, 0]);
  assert.deepEqual(r.toQuaternion(), [0, 1, 0, 0]);
  assert.equal(r.angleAxisPairs().kind, 'half-turn');
});
