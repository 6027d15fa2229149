// alignVectors as SciPy 1.15's align_vectors: a weight of Infinity makes its
// pair primary (aligned exactly), the others choose the turn about it; rssd
// beside rmsd; sensitivity null where it does not exist. Expectations: SciPy
// 1.15's docs and tests written in as data, and cases worked by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, assertClose, norm, random, unit } from './helpers.mjs';

const { Rotation } = await init();
const rand = random(41);
const sub = (a, b) => a.map((x, i) => x - b[i]);

test('SciPy 1.15 docs: the Kabsch example, rssd 0.141421356237308 and its sensitivity', () => {
  const a = [[0, 1, 0], [0, 1, 1], [0, 1, 1]];
  const b = [[1, 0, 0], [1, 1.1, 0], [1, 0.9, 0]];
  const fit = Rotation.alignVectors(a, b);
  assertClose(fit.rotation.toMatrix(), [[0, 0, 1], [1, 0, 0], [0, 1, 0]], 1e-15);
  // SciPy prints 15 digits; by hand rssd = sqrt(0.1^2 + 0.1^2) = sqrt(0.02).
  assertClose(fit.rssd, 0.141421356237308, 5e-15);
  assertClose(fit.rssd, Math.sqrt(0.02), 4 * EPS);
  assertClose(fit.rmsd, Math.sqrt(0.02 / 3), 4 * EPS);
  assertClose(fit.sensitivity, [[0.2, 0, 0], [0, 1.5, 1], [0, 1, 1]], 1e-14);
  assert.equal(fit.determined, true);
  // rssd = rmsd sqrt(sum w), weighted too.
  const w = [1, 2, 3];
  const weighted = Rotation.alignVectors(a, b, w);
  assertClose(weighted.rssd, weighted.rmsd * Math.sqrt(6), 4 * EPS);
});

test('SciPy 1.15 docs and tests: one Infinity weight, secondary exact and best-fit', () => {
  const expected = [[0, 0, 1], [1, 0, 0], [0, 1, 0]];
  const exact = Rotation.alignVectors([[0, 1, 0], [0, 1, 1]], [[1, 0, 0], [1, 1, 0]], [Infinity, 1]);
  assertClose(exact.rotation.toMatrix(), expected, 1e-15);
  assert.ok(exact.rssd <= 1e-15);
  assert.equal(exact.sensitivity, null);
  assert.equal(exact.determined, true);
  const fitted = Rotation.alignVectors([[0, 1, 0], [0, 1, 1]], [[1, 0, 0], [1, 2, 0]], [Infinity, 1]);
  assertClose(fitted.rotation.toMatrix(), expected, 1e-15);
  assertClose(fitted.rotation.apply([[1, 0, 0], [1, 2, 0]]), [[0, 1, 0], [0, 1, 2]], 1e-15);
  assertClose(fitted.rssd, 1, 4 * EPS);
  // test_align_vectors_align_constrain's random vectors: SciPy's rssd
  // 1.3101595297515016; to 50 digits (max over the turn of sum w a . R b in
  // closed form, with mpmath) 1.31015952975150262777.
  const r = Rotation.alignVectors([[-1, 3, 2], [1, -1, 2]], [[1, 2, 3], [-2, 3, -1]], [Infinity, 1]);
  assertClose(r.rssd, 1.3101595297515016, 4e-15);
  assertClose(r.rssd, 1.31015952975150262777, 2e-15);
  assertClose(r.rotation.apply([1, 2, 3]), [-1, 3, 2], 4 * EPS * Math.sqrt(14));
});

test('SciPy 1.15 tests: parallel and anti-parallel primaries', () => {
  // The secondary b along the primary b: the turn is free, least angle taken.
  const free = Rotation.alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [0, 1, 0]], [Infinity, 1]);
  assertClose(free.rotation.toMatrix(), [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], 1e-15);
  assert.equal(free.determined, false);
  assertClose(Rotation.alignVectors([[1, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 0, 0]], [Infinity, 1]).rotation.toMatrix(),
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 1e-15);
  for (const [p, s] of [[[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [1, 0, 0]], [[0, 0, 1], [0, 1, 0]]]) {
    const half = Rotation.alignVectors([p, s], [p.map((x) => -x), s], [Infinity, 1]);
    assertClose(half.rotation.magnitude(), Math.PI, 4 * EPS);
    assertClose(half.rotation.apply(p.map((x) => -x)), p, 4 * EPS);
  }
});

test('by hand: primary z -> z, secondaries turned by alpha_i about z: R = Rz(atan2(sum w sin, sum w cos))', () => {
  const a1 = 0.3, a2 = 1.1, w1 = 2, w2 = 5;
  const fit = Rotation.alignVectors(
    [[0, 0, 2], [Math.cos(a1), Math.sin(a1), 7], [3 * Math.cos(a2), 3 * Math.sin(a2), -1]],
    [[0, 0, 0.5], [1, 0, 4], [3, 0, 2]], [Infinity, w1, w2 / 9]); // w2 / 9: those projections have length 3
  const phi = Math.atan2(w1 * Math.sin(a1) + w2 * Math.sin(a2), w1 * Math.cos(a1) + w2 * Math.cos(a2));
  assert.ok(fit.rotation.equals(Rotation.fromAngleAxis(phi, [0, 0, 1]), 4 * EPS), `${fit.rotation.angleTo(Rotation.fromAngleAxis(phi, [0, 0, 1]))}`);
  // The primary need not come first.
  const later = Rotation.alignVectors([[Math.cos(a2), Math.sin(a2), 0], [0, 0, 1]], [[1, 0, 0], [0, 0, 1]], [1, Infinity]);
  assert.ok(later.rotation.equals(Rotation.fromAngleAxis(a2, [0, 0, 1]), 4 * EPS));
});

test('random pairs: the primary aligned to 1e-15, the secondaries optimal in the remaining turn', () => {
  const v = () => [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
  for (let trial = 0; trial < 50; ++trial) {
    const a = [v(), v(), v()], b = [v(), v(), v()], w = [rand() + 0.5, Infinity, rand() + 0.5];
    const fit = Rotation.alignVectors(a, b, w);
    assertClose(fit.rotation.apply(unit(b[1])), unit(a[1]), 1e-15, `trial ${trial}`);
    const loss = (t) => {
      const q = Rotation.fromAngleAxis(t, a[1]).multiply(fit.rotation);
      return [0, 2].reduce((s, i) => s + w[i] * norm(sub(a[i], q.apply(b[i]))) ** 2, 0);
    };
    const l0 = loss(0);
    assert.ok(loss(1e-4) > l0 && loss(-1e-4) > l0, `trial ${trial}: not a minimum`);
    assertClose(fit.rssd, Math.sqrt(l0), 1e-13 * Math.sqrt(l0));
    assertClose(fit.rmsd, Math.sqrt(l0 / (w[0] + w[2])), 1e-13);
    // SciPy's test_align_vectors_near_inf: 1e10 in place of Infinity, to 1e-4.
    const near = Rotation.alignVectors(a, b, [w[0], 1e10, w[2]]);
    assert.ok(near.rotation.angleTo(fit.rotation) <= 1e-4);
    assert.notEqual(near.sensitivity, null); // finite weights: the matrix exists
  }
});

test('one pair, any finite weight: the least-angle rotation, rssd with its weight, sensitivity null', () => {
  const fit = Rotation.alignVectors([[2, 0, 0]], [[0, 1, 0]], [4]);
  assertClose(fit.rotation.toMatrix(), [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], 1e-15);
  assertClose(fit.rmsd, 1, 2 * EPS);
  assertClose(fit.rssd, 2, 4 * EPS); // sqrt(4) * |(2, 0, 0) - (1, 0, 0)|
  assert.equal(fit.sensitivity, null);
  assert.equal(fit.determined, false);
  // SciPy 1.15's test_align_vectors_primary_only: R b = a for unit vectors, rssd 0.
  for (let k = 0; k < 20; ++k) {
    const a = unit([rand() - 0.5, rand() - 0.5, rand() - 0.5]), b = unit([rand() - 0.5, rand() - 0.5, rand() - 0.5]);
    const one = Rotation.alignVectors([a], [b]);
    assertClose(one.rotation.apply(b), a, 1e-15);
    assert.ok(one.rssd <= 1e-15);
    const primary = Rotation.alignVectors([a], [b], [Infinity]);
    assert.deepEqual(primary.rotation.toQuaternion(), one.rotation.toQuaternion());
    assert.equal(primary.rssd, 0);
  }
  // Only the primary carries weight: rmsd and rssd 0 (nothing else to fit).
  const alone = Rotation.alignVectors([[1, 2, 3], [1, 0, 0]], [[3, 1, 2], [0, 1, 0]], [Infinity, 0]);
  assert.equal(alone.rssd, 0);
  assert.equal(alone.rmsd, 0);
  assert.equal(alone.determined, false);
});

test('errors: two Infinity weights, a zero primary vector, -Infinity and NaN weights', () => {
  const a = [[1, 2, 3], [4, 5, 6]];
  assert.throws(() => Rotation.alignVectors(a, a, [Infinity, Infinity]),
    { name: 'RangeError', message: /Rotation\.alignVectors: weights\[0\] and weights\[1\] are both Infinity; at most one pair can be primary/ });
  assert.throws(() => Rotation.alignVectors([[0, 0, 0], [1, 0, 0]], a, [Infinity, 1]),
    { name: 'RangeError', message: /a\[0\] and b\[0\] are the primary pair \(weights\[0\] = Infinity\), aligned exactly, so neither may be zero, got \[0, 0, 0\]/ });
  assert.throws(() => Rotation.alignVectors(a, [[1, 0, 0], [0, 0, 0]], [1, Infinity]),
    { name: 'RangeError', message: /a\[1\] and b\[1\] are the primary pair/ });
  assert.throws(() => Rotation.alignVectors(a, a, [-Infinity, 1]), { name: 'RangeError', message: /weights\[0\] must be a finite number or Infinity, got -Infinity/ });
  assert.throws(() => Rotation.alignVectors(a, a, [NaN, 1]), { name: 'RangeError', message: /weights\[0\] must be a finite number or Infinity, got NaN/ });
  // Rotation.mean keeps finite weights only.
  const r = Rotation.identity();
  assert.throws(() => Rotation.mean([r, r], [Infinity, 1]), { name: 'RangeError', message: /weights\[0\] must be a finite number, got Infinity/ });
});
