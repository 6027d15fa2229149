// MRP, Rodrigues (Gibbs) vectors and the second Euler solution, against
// hand-derived values and formulas written out independently here.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, ALL_CONVENTIONS, add, assertClose, eulerMatrix, hat, identity3, matmul, norm, random, scale, unit } from './helpers.mjs';

const { Rotation } = await init();
const rand = random(5);
const cases = Array.from({ length: 40 }, () => ({
  angle: rand() * Math.PI,
  axis: unit([rand() - 0.5, rand() - 0.5, rand() - 0.5]),
}));

test('90 degrees about z: MRP = [0, 0, tan(22.5 deg)], Gibbs = [0, 0, tan(45 deg)] = [0, 0, 1]', () => {
  const r = Rotation.fromAngleAxis(Math.PI / 2, [0, 0, 1]);
  assertClose(r.toMRP(), [0, 0, Math.SQRT2 - 1], EPS); // tan(pi/8) = sqrt 2 - 1
  assertClose(r.toRodrigues(), [0, 0, 1], 2 * EPS);
  assertClose(Rotation.fromMRP([0, 0, Math.SQRT2 - 1]).toMatrix(), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], 4 * EPS);
  assertClose(Rotation.fromRodrigues([0, 0, 1]).toMatrix(), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], 4 * EPS);
  assert.deepEqual(Rotation.identity().toMRP(), [0, 0, 0]);
  assert.deepEqual(Rotation.identity().toRodrigues(), [0, 0, 0]);
});

test('MRP is axis * tan(angle/4), the shorter of the pair (|p| <= 1), and the shadow names the same rotation', () => {
  for (const { angle, axis } of cases) {
    const r = Rotation.fromAngleAxis(angle, axis);
    const p = r.toMRP();
    assertClose(p, axis.map((v) => v * Math.tan(angle / 4)), 4 * EPS);
    assert.ok(norm(p) <= 1 + EPS);
    // The other angle-axis pair, [-(2 pi - angle), axis], gives the shadow -p/|p|^2, |shadow| >= 1.
    const shadow = p.map((v) => -v / (norm(p) ** 2));
    assertClose(Rotation.fromMRP(shadow).angleTo(r), 0, 8 * EPS);
    // Shuster's formula for the rotation matrix of p (active form):
    // R = I + (8 [p]x^2 + 4 (1 - |p|^2) [p]x) / (1 + |p|^2)^2.
    const P = hat(p), s = norm(p) ** 2;
    const R = add(identity3(), scale(add(scale(matmul(P, P), 8), scale(P, 4 * (1 - s))), 1 / (1 + s) ** 2));
    assertClose(Rotation.fromMRP(p).toMatrix(), R, 8 * EPS);
  }
  // A half turn: |p| = 1.
  assertClose(Rotation.fromQuaternion([0, 0, 0, 1]).toMRP(), [0, 0, 1], 0);
});

test('Gibbs vector is axis * tan(angle/2); its matrix is the Cayley form I + 2([g]x + [g]x^2)/(1 + |g|^2)', () => {
  for (const { angle, axis } of cases) {
    const g = Rotation.fromAngleAxis(angle, axis).toRodrigues();
    const expected = axis.map((v) => v * Math.tan(angle / 2));
    assertClose(g, expected, 8 * EPS * Math.max(1, norm(expected)));
    const G = hat(g);
    const R = add(identity3(), scale(add(G, matmul(G, G)), 2 / (1 + norm(g) ** 2)));
    assertClose(Rotation.fromRodrigues(g).toMatrix(), R, 8 * EPS * Math.max(1, norm(g)));
  }
  // Large g approaches the half turn; theta = 1e-12 keeps its relative precision.
  assertClose(Rotation.fromRodrigues([0, 1e300, 0]).toQuaternion(), [0, 0, 1, 0], EPS);
  const tiny = Rotation.fromAngleAxis(1e-12, [0, 0, 1]);
  assertClose(tiny.toRodrigues()[2], 5e-13, 5e-13 * 4 * EPS);
  assertClose(tiny.toMRP()[2], 2.5e-13, 2.5e-13 * 4 * EPS);
});

test('toEuler alternative: the second triple reproduces the rotation in the complementary range, all 24 conventions', () => {
  for (const seq of ALL_CONVENTIONS) {
    const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
    for (let n = 0; n < 20; ++n) {
      const angles = [(rand() * 2 - 1) * Math.PI, (rand() * 2 - 1) * Math.PI, (rand() * 2 - 1) * Math.PI];
      const r = Rotation.fromEuler(seq, angles);
      const first = r.toEuler(seq);
      const second = r.toEuler(seq, { alternative: true });
      assertClose(eulerMatrix(seq, second.angles), r.toMatrix(), 8 * EPS, seq);
      assert.equal(second.gimbalLock, first.gimbalLock);
      // By hand: (a + pi, pi - b, c + pi) or (a + pi, -b, c + pi), up to 2 pi.
      const wrap = (x) => Math.atan2(Math.sin(x), Math.cos(x));
      const expected = [first.angles[0] + Math.PI, proper ? -first.angles[1] : Math.PI - first.angles[1], first.angles[2] + Math.PI];
      for (let k = 0; k < 3; ++k) assertClose(wrap(second.angles[k] - expected[k]), 0, 8 * EPS, `${seq} angle ${k}`);
      for (const a of second.angles) assert.ok(Math.abs(a) <= Math.PI);
      if (proper) assert.ok(second.angles[1] <= 0, seq);
      else assert.ok(Math.abs(second.angles[1]) >= Math.PI / 2, seq);
    }
  }
  // In degrees too.
  const r = Rotation.fromEuler('ZYX', [10, 20, 30], { degrees: true });
  assertClose(r.toEuler('ZYX', { alternative: true, degrees: true }).angles, [-170, 160, -150], 1e-12);
});

test('toEuler alternative at gimbal lock: inside the band a second triple, exactly at lock the primary', () => {
  for (const seq of ALL_CONVENTIONS) {
    const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
    const singular = proper ? 0 : Math.PI / 2;
    const near = Rotation.fromEuler(seq, [0.4, singular + (proper ? 1e-9 : -1e-9), -1.3]);
    const second = near.toEuler(seq, { alternative: true });
    assert.equal(second.gimbalLock, true, seq);
    assertClose(eulerMatrix(seq, second.angles), near.toMatrix(), 8 * EPS, seq);
  }
  // Exactly degenerate: a single turn about the sequence's first (= third) axis.
  const r = Rotation.fromAngleAxis(0.7, [0, 0, 1]);
  assert.deepEqual(r.toEuler('ZYZ', { alternative: true }), r.toEuler('ZYZ'));
  const lock = Rotation.fromQuaternion([Math.cos(0.35), 0, 0, Math.sin(0.35)]);
  assert.equal(lock.toEuler('zxz', { alternative: true }).gimbalLock, true);
});
