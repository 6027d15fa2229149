// Rotation.random: reproducible from a seed, identical to the native build,
// and distributed by Haar measure.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';

const { Rotation } = await init();

test('one Rotation without a count, an array with one; the same seed gives the same stream', () => {
  assert.ok(Rotation.random() instanceof Rotation);
  assert.ok(Rotation.random(null, 3) instanceof Rotation);
  assert.deepEqual(Rotation.random(0, 3), []);
  const five = Rotation.random(5, 99).map((r) => r.toQuaternion());
  assert.deepEqual(Rotation.random(5, 99).map((r) => r.toQuaternion()), five);
  assert.deepEqual(Rotation.random(3, 99).map((r) => r.toQuaternion()), five.slice(0, 3)); // a prefix
  assert.deepEqual(Rotation.random(undefined, 99).toQuaternion(), five[0]);
  assert.notDeepEqual(Rotation.random(5, 100).map((r) => r.toQuaternion()), five);
  // Without a seed, two calls differ (with probability 1 - 2^-53).
  assert.notDeepEqual(Rotation.random().toQuaternion(), Rotation.random().toQuaternion());
  // Largest seed; more than one pass of the scratch buffer (16384 rotations).
  assert.equal(Rotation.random(2, Number.MAX_SAFE_INTEGER).length, 2);
  const big = Rotation.random(40000, 7);
  assert.deepEqual(big[16384].toQuaternion(), Rotation.random(16385, 7)[16384].toQuaternion());
});

test('cross-build fixture: the native suite asserts the same bits (tests/native/test_random.cpp)', () => {
  const q = Rotation.random(2, 2024).flatMap((r) => r.toQuaternion());
  const expected = [
    '0x1.1837cec985983p-1', '-0x1.05403de70cc2dp-1', '-0x1.0ee57d19a8a01p-2', '-0x1.377c71b25ff4dp-1',
    '0x1.b42cd9190f0dp-2', '0x1.88fb9c5902796p-1', '-0x1.2be6916bb02f1p-3', '-0x1.d303047a0545ap-2',
  ].map(hexFloat);
  assert.deepEqual(q, expected);
});

test('Haar: the mean matrix is near zero and angles follow (1 - cos t)/pi', () => {
  const N = 20000;
  const rs = Rotation.random(N, 12345);
  const sum = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  const bins = 18, count = new Array(bins).fill(0);
  for (const r of rs) {
    r.toMatrix().forEach((row, i) => row.forEach((x, j) => { sum[i][j] += x; }));
    count[Math.min(bins - 1, Math.floor((r.magnitude() / Math.PI) * bins))] += 1;
  }
  // E[R] = 0 and each entry has variance 1/3: the mean's sd is sqrt(1/(3N)) ~ 0.0041.
  const sd = Math.sqrt(1 / (3 * N));
  for (const row of sum) for (const x of row) assert.ok(Math.abs(x / N) < 5 * sd, `mean entry ${x / N}`);
  // P(t < x) = (x - sin x)/pi. Chi-square with 17 degrees of freedom: P(> 40.8) = 0.001.
  let chi2 = 0;
  for (let k = 0; k < bins; ++k) {
    const lo = (Math.PI * k) / bins, hi = (Math.PI * (k + 1)) / bins;
    const expected = (N * (hi - Math.sin(hi) - (lo - Math.sin(lo)))) / Math.PI;
    chi2 += (count[k] - expected) ** 2 / expected;
  }
  assert.ok(chi2 < 40.8, `chi-square ${chi2}`);
  // Each rotation axis component is uniform in [-1, 1] (the axis is uniform on the sphere): mean ~ 0.
  const z = rs.reduce((s, r) => s + r.toAngleAxis().axis[2], 0) / N;
  assert.ok(Math.abs(z) < 5 * Math.sqrt(1 / (3 * N)), `axis z mean ${z}`);
});

/** Parse C's %a notation, e.g. -0x1.05403de70cc2dp-1. */
function hexFloat(text) {
  const m = /^(-?)0x1\.([0-9a-f]+)p(-?\d+)$/.exec(text);
  const mantissa = 1 + parseInt(m[2], 16) / 16 ** m[2].length;
  return (m[1] ? -1 : 1) * mantissa * 2 ** Number(m[3]);
}
