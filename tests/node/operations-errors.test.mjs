// Error paths of the operations API (compose, inverse, apply, slerp, mean, align...): the right class, a message naming the
// argument and the value, nothing NaN, and a module that keeps working.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, assertClose } from './helpers.mjs';

const { Rotation, RotationArray } = await init();
const r = Rotation.fromAngleAxis(1, [0, 0, 1]);
const I = Rotation.identity();

function throwsWith(fn, Class, pattern) {
  assert.throws(fn, (e) => e instanceof Class && pattern.test(e.message), `expected ${Class.name} matching ${pattern}`);
}

test('toRodrigues of a half turn, and MRP/Rodrigues inputs', () => {
  throwsWith(() => Rotation.fromQuaternion([0, 0, 0, 1]).toRodrigues(), RangeError, /half turn \(angle pi\) has no Rodrigues \(Gibbs\) vector/);
  throwsWith(() => Rotation.fromMatrix([[-1, 0, 0], [0, -1, 0], [0, 0, 1]]).toRodrigues(), RangeError, /half turn/);
  throwsWith(() => Rotation.fromQuaternion([5e-324, 1, 0, 0]).toRodrigues(), RangeError, /half turn \(\|w\| = 5e-324 <= 2\^-50, within rounding of angle pi\)/);
  // The band's edge: |w| = 2^-50 has no vector, 2^-49 has g = (1/w) x.
  throwsWith(() => Rotation.fromQuaternion([2 ** -50, 1, 0, 0]).toRodrigues(), RangeError, /half turn/);
  assert.deepEqual(Rotation.fromQuaternion([2 ** -49, 1, 0, 0]).toRodrigues(), [2 ** 49, 0, 0]);
  throwsWith(() => Rotation.fromMRP([0, NaN, 0]), RangeError, /fromMRP: p\[1\] must be a finite number, got NaN/);
  throwsWith(() => Rotation.fromMRP([0, 0]), TypeError, /fromMRP: p must be an array of 3 numbers/);
  throwsWith(() => Rotation.fromRodrigues([Infinity, 0, 0]), RangeError, /fromRodrigues: g\[0\]/);
  throwsWith(() => Rotation.fromRodrigues('g'), TypeError, /g must be an array of 3 numbers, got "g"/);
});

test('toEuler options', () => {
  throwsWith(() => r.toEuler('ZYX', { alternative: 'yes' }), TypeError, /options\.alternative must be a boolean/);
  throwsWith(() => r.toEuler('ZYX', { alternate: true }), TypeError, /unknown option "alternate" \(known: degrees, alternative\)/);
});

test('power and slerp', () => {
  throwsWith(() => r.power(NaN), RangeError, /power: t must be finite, got NaN/);
  throwsWith(() => r.power('2'), TypeError, /power: t must be a number, got "2"/);
  throwsWith(() => Rotation.fromAngleAxis(3, [0, 0, 1]).power(1e308), RangeError, /t times the angle overflows a double: t = 1e\+308/);
  // 1e308 rad is meaningless but still a turn about z: unit, x = y = 0.
  const huge = r.power(1e308).toQuaternion();
  assert.equal(huge[1], 0);
  assert.equal(huge[2], 0);
  assertClose(Math.hypot(...huge), 1, 2 * EPS);
  assertClose(r.power(-1).toQuaternion(), r.inverse().toQuaternion(), 2 * EPS);
  assertClose(r.power(0.5).toQuaternion(), [Math.cos(0.25), 0, 0, Math.sin(0.25)], 2 * EPS);
  throwsWith(() => r.slerp([1, 0, 0, 0], 0.5), TypeError, /slerp: other must be a Rotation/);
  throwsWith(() => r.slerp(I, Infinity), RangeError, /slerp: t must be finite, got Infinity/);
  // Nearly a half turn apart, t * angle overflows for t above ~1.1e308: an error, never a made-up rotation.
  const far = Rotation.fromAngleAxis(Math.PI - 1e-9, [0, 0, 1]);
  throwsWith(() => I.slerp(far, 1.2e308), RangeError, /Rotation\.slerp: t is too large to extrapolate: t = 1\.2e\+308/);
  const farArray = RotationArray.fromRotations([far, far]);
  throwsWith(() => RotationArray.fromRotations([I, I]).slerp(farArray, Float64Array.of(0.5, -1.2e308)), RangeError,
    /RotationArray\.slerp: t = -1\.2e\+308 is too large to extrapolate \(element 1\)/);
  throwsWith(() => r.slerp(I), TypeError, /slerp: t must be a number, got undefined/);
});

test('mean: empty, not rotations, weights of the wrong length, NaN, negative, all zero', () => {
  throwsWith(() => Rotation.mean([]), RangeError, /mean: rotations is empty/);
  throwsWith(() => Rotation.mean(r), TypeError, /mean: rotations must be an array of Rotation objects/);
  throwsWith(() => Rotation.mean([r, [1, 0, 0, 0]]), TypeError, /mean: rotations\[1\] must be a Rotation, got \[1, 0, 0, 0\]/);
  throwsWith(() => Rotation.mean([r, I], [1]), TypeError, /weights must be an array of 2 numbers, one per rotation, got \[1\] \(1 numbers\)/);
  throwsWith(() => Rotation.mean([r, I], [1, NaN]), RangeError, /weights\[1\] must be a finite number, got NaN/);
  throwsWith(() => Rotation.mean([r, I], [1, -2]), RangeError, /weights\[1\] must be >= 0, got -2/);
  throwsWith(() => Rotation.mean([r, I], [0, 0]), RangeError, /weights are all zero/);
  throwsWith(() => Rotation.mean([r, I], [1, '1']), TypeError, /weights\[1\] must be a number, got "1"/);
  assert.ok(Rotation.mean([r, I], null).equals(Rotation.mean([r, I]), 0)); // null: all weights 1
});

test('alignVectors: empty, mismatched lengths, zero vectors, NaN, bad weights', () => {
  throwsWith(() => Rotation.alignVectors([], []), RangeError, /alignVectors: a is empty/);
  throwsWith(() => Rotation.alignVectors([[1, 0, 0]], []), RangeError, /alignVectors: b is empty/);
  throwsWith(() => Rotation.alignVectors([[1, 0, 0], [0, 1, 0]], [[1, 0, 0]]), TypeError, /a and b must hold the same number of vectors, got 2 and 1/);
  throwsWith(() => Rotation.alignVectors([[0, 0, 0]], [[1, 0, 0]]), RangeError, /the vectors determine no rotation/);
  throwsWith(() => Rotation.alignVectors([[0, 0, 0], [0, 0, 0]], [[1, 0, 0], [0, 1, 0]]), RangeError, /determine no rotation/);
  throwsWith(() => Rotation.alignVectors([[1, 0, 0], [0, 0, 0]], [[1, 0, 0], [0, 1, 0]], [0, 1]), RangeError, /determine no rotation/);
  throwsWith(() => Rotation.alignVectors([[1, 0, NaN]], [[1, 0, 0]]), RangeError, /a\[0\]\[2\] must be a finite number, got NaN/);
  throwsWith(() => Rotation.alignVectors([[1, 0]], [[1, 0, 0]]), TypeError, /a\[0\] must be an array of 3 numbers/);
  throwsWith(() => Rotation.alignVectors([1, 0, 0], [[1, 0, 0]]), TypeError, /a\[0\] must be an array of 3 numbers, got 1/);
  throwsWith(() => Rotation.alignVectors('a', [[1, 0, 0]]), TypeError, /a must be an array of \[x, y, z\] vectors/);
  throwsWith(() => Rotation.alignVectors([[1, 0, 0]], [[1, 0, 0]], [NaN]), RangeError, /weights\[0\] must be a finite number or Infinity, got NaN/);
  throwsWith(() => Rotation.alignVectors([[1, 0, 0]], [[1, 0, 0]], [0]), RangeError, /weights are all zero/);
  throwsWith(() => Rotation.alignVectors([[1, 0, 0]], [[1, 0, 0]], [1, 1]), TypeError, /one per vector pair/);
  // A zero vector among others is harmless: it adds the same |b|^2 to every candidate's loss.
  const fit = Rotation.alignVectors([[0, 1, 0], [-1, 0, 0], [0, 0, 0]], [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
  assert.ok(fit.rotation.equals(Rotation.fromAngleAxis(Math.PI / 2, [0, 0, 1]), 1e-15));
});

test('fromTwoVectors: zero vectors have no direction', () => {
  throwsWith(() => Rotation.fromTwoVectors([0, 0, 0], [1, 0, 0]), RangeError, /fromTwoVectors: from has zero length and so no direction: \[0, 0, 0\]/);
  throwsWith(() => Rotation.fromTwoVectors([1, 0, 0], [0, 0, 0]), RangeError, /fromTwoVectors: to has zero length/);
  throwsWith(() => Rotation.fromTwoVectors([1, 0, 0], [0, NaN, 0]), RangeError, /to\[1\] must be a finite number/);
  throwsWith(() => Rotation.fromTwoVectors([1, 0, 0]), TypeError, /to must be an array of 3 numbers, got undefined/);
});

test('random: count and seed', () => {
  throwsWith(() => Rotation.random(-1), RangeError, /random: count must be an integer from 0 to 4294967295, got -1/);
  throwsWith(() => Rotation.random(1.5), RangeError, /count must be an integer/);
  throwsWith(() => Rotation.random('3'), TypeError, /count must be an integer, got "3"/);
  throwsWith(() => Rotation.random(1, -1), RangeError, /seed must be an integer from 0 to 9007199254740991, got -1/);
  throwsWith(() => Rotation.random(1, 2 ** 53), RangeError, /seed must be an integer/);
  throwsWith(() => Rotation.random(1, NaN), RangeError, /seed must be an integer/);
});

test('nearest, apply, magnitude', () => {
  throwsWith(() => Rotation.nearest([[1, 0, 0], [0, 1, 0], [0, 0, -1]]), RangeError, /nearest: m is not a rotation matrix: det R = -1 is not positive \(a reflection/);
  throwsWith(() => Rotation.nearest([[0, 0, 0], [0, 0, 0], [0, 0, 0]]), RangeError, /det R = 0 is not positive \(singular/);
  throwsWith(() => Rotation.nearest([[1, 0, 0], [0, 1, 0]]), TypeError, /nearest: m must be a 3x3/);
  throwsWith(() => Rotation.nearest(I.toMatrix(), { degree: true }), TypeError, /unknown option "degree"/);
  throwsWith(() => r.apply([[1, 2, 3], [1, 2]]), TypeError, /apply: v\[1\] must be an array of 3 numbers, got \[1, 2\]/);
  throwsWith(() => r.applyInverse([[1, 2, 3], [1, 2, NaN]]), RangeError, /applyInverse: v\[1\]\[2\] must be a finite number, got NaN/);
  throwsWith(() => r.applyInverse([1, 2]), TypeError, /applyInverse: v must be an array of 3 numbers/);
  throwsWith(() => r.magnitude({ degrees: 1 }), TypeError, /options\.degrees must be a boolean/);
});

test('the module keeps working after errors, and no result is NaN', () => {
  for (let i = 0; i < 50; ++i) {
    assert.throws(() => Rotation.mean([r, I], [0, 0]));
    assert.throws(() => Rotation.alignVectors([[0, 0, 0]], [[1, 0, 0]]));
    assert.throws(() => Rotation.fromQuaternion([0, 0, 0, 1]).toRodrigues());
  }
  const values = [
    r.toMRP(), r.toRodrigues(), r.toEuler('XYZ', { alternative: true }).angles, r.power(0.3).toQuaternion(),
    r.slerp(I, 0.4).toQuaternion(), Rotation.mean([r, I]).toQuaternion(), [r.magnitude()],
    Rotation.alignVectors([[1, 0, 0]], [[0, 1, 0]]).rotation.toQuaternion(),
    Rotation.fromTwoVectors([1, 0, 0], [-1, 1e-300, 0]).toQuaternion(), Rotation.random(undefined, 1).toQuaternion(),
  ].flat();
  assert.ok(values.every(Number.isFinite), JSON.stringify(values));
  // Extreme but valid inputs, each with its answer found by hand.
  // MRP p = v tan(angle/4): |p| -> infinity is angle -> 2 pi, the identity;
  // q = [(1 - |p|^2), 2p] / (1 + |p|^2), sign-flipped to w > 0: x = y = z = -2e308/3e616 = -(2/3) 1e-308.
  const mrp = Rotation.fromMRP([1e308, 1e308, 1e308]).toQuaternion();
  assert.equal(mrp[0], 1);
  for (const c of mrp.slice(1)) assert.ok(Math.abs(c + (2 / 3) * 1e-308) <= 1e-322, String(mrp));
  // Gibbs g = v tan(angle/2): |g| = sqrt(3) 1e308 is a half turn about (1, -1, 1)/sqrt 3, to within
  // w = 1/sqrt(1 + |g|^2) = 1/(sqrt(3) 1e308).
  const gibbs = Rotation.fromRodrigues([1e308, -1e308, 1e308]).toQuaternion();
  const third = 1 / Math.sqrt(3);
  assertClose(gibbs.slice(1), [third, -third, third], 2 * EPS);
  assert.ok(Math.abs(gibbs[0] - 1 / (Math.sqrt(3) * 1e308)) <= 1e-322, String(gibbs));
  // R b = a (SciPy's align_vectors) with b = (y, -x), a = (x, y), whatever the
  // lengths: y -> x, so a quarter turn about -z.
  const quarter = Rotation.fromAngleAxis(-Math.PI / 2, [0, 0, 1]);
  const tiny = Rotation.alignVectors([[1e300, 0, 0], [0, 1e300, 0]], [[0, 1e-300, 0], [-1e-300, 0, 0]]);
  assertClose(tiny.rotation.toQuaternion(), [Math.SQRT1_2, 0, 0, -Math.SQRT1_2], 2 * EPS);
  assert.ok(tiny.rotation.equals(quarter, 1e-15));
  // Two equal weights, however large: the rotation halfway, 0.5 rad about z.
  assertClose(Rotation.mean([r, I], [1e308, 1e308]).toQuaternion(), [Math.cos(0.25), 0, 0, Math.sin(0.25)], 2 * EPS);
  assertClose(Rotation.mean([r, I], [5e-324, 5e-324]).toQuaternion(), [Math.cos(0.25), 0, 0, Math.sin(0.25)], 2 * EPS);
  // 1e300-scale vectors fit exactly: rmsd is relative to their size.
  const fit = Rotation.alignVectors([[1e300, 0, 0], [0, 1e300, 0]], [[0, 1e300, 0], [-1e300, 0, 0]]);
  assert.ok(fit.rmsd <= 1e300 * 1e-15);
  assert.ok(fit.rotation.equals(Rotation.fromAngleAxis(-Math.PI / 2, [0, 0, 1]), 1e-15));
});
