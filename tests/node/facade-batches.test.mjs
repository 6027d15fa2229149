// Rotation's list methods (mean, alignVectors, random, apply on a list) go
// through the core's scratch buffer in chunks; each is checked here across a
// chunk boundary, where a lost, repeated or stale chunk would change the
// answer. The chunk sizes are not API: the lists are made long enough to
// cross them (mean 13107 rotations a chunk, alignVectors 9362 pairs, random
// 16384, apply 21844 vectors), and the answers are derived by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';
import { assertClose } from './helpers.mjs';

const { Rotation } = await init();
const H = Math.SQRT1_2;

test('init() is loaded once: every call returns the same promise and the same API', async () => {
  assert.equal(init(), init());
  assert.equal(await init(), await init());
});

test('mean across chunks: n - 1 identities and one quarter turn about z weigh in as atan(w / (n - 1))', () => {
  // Chordal L2 mean: the principal eigenvector of sum w_i q_i q_i^T. In the
  // (w, z) plane, with q = (1, 0) n - 1 times and (c, s) = (cos 45°, sin 45°)
  // once with weight w: tan(2 phi) = 2 w c s / (n - 1 + w (c^2 - s^2)) =
  // w / (n - 1), and the mean is a turn of 2 phi about z.
  const quarter = Rotation.fromQuaternion([H, 0, 0, H]);
  for (const n of [13107, 13108, 2 * 13107 + 5]) {
    const list = Array.from({ length: n }, (_, i) => (i === n - 1 ? quarter : Rotation.identity()));
    const angle = Math.atan(1 / (n - 1));
    assertClose(Rotation.mean(list).toQuaternion(), [Math.cos(angle / 2), 0, 0, Math.sin(angle / 2)], 1e-15, `n = ${n}`);
    const weights = Array.from({ length: n }, (_, i) => (i === n - 1 ? 3 : 1));
    const weighted = Math.atan(3 / (n - 1));
    assertClose(Rotation.mean(list, weights).toQuaternion(), [Math.cos(weighted / 2), 0, 0, Math.sin(weighted / 2)], 1e-15, `n = ${n}, weighted`);
  }
  // The odd one first instead: the first chunk counts as much as the last.
  const n = 13110;
  const first = Array.from({ length: n }, (_, i) => (i === 0 ? quarter : Rotation.identity()));
  const angle = Math.atan(1 / (n - 1));
  assertClose(Rotation.mean(first).toQuaternion(), [Math.cos(angle / 2), 0, 0, Math.sin(angle / 2)], 1e-15);
  // A zero weight in the second chunk is named by its index.
  const zeros = Array.from({ length: n }, () => 0);
  assert.throws(() => Rotation.mean(first, zeros), /^RangeError: Rotation\.mean: weights are all zero, so nothing is weighed: \[0, 0, 0, /);
  const negative = Array.from({ length: n }, (_, i) => (i === 13108 ? -1 : 1));
  assert.throws(() => Rotation.mean(first, negative), /Rotation\.mean: weights\[13108\]/);
});

test('alignVectors across chunks: a_i = 2 Rz(90°) b_i, so R = Rz(90°) and rmsd = sqrt(mean |b_i|^2)', () => {
  // B = sum a_i b_i^T = 2 R sum b_i b_i^T: R is the rotation of its polar
  // decomposition, and each residual |a_i - R b_i| = |R b_i| = |b_i|.
  for (const [n, long] of [[9372, 10], [9362 * 2 + 3, 40]]) {
    const b = Array.from({ length: n }, (_, i) => {
      const length = i >= n - long ? 3 : 1; // the last pairs are longer
      return i % 2 === 0 ? [length, 0, 0] : [0, length, 0];
    });
    const a = b.map(([x, y]) => [-2 * y, 2 * x, 0]); // 2 Rz(90°) b
    const { rotation, rmsd, sensitivity } = Rotation.alignVectors(a, b);
    assertClose(rotation.toQuaternion(), [H, 0, 0, H], 1e-15, `n = ${n}`);
    assertClose(rmsd, Math.sqrt((n - long + 9 * long) / n), 1e-12, `n = ${n}`);
    assert.ok(sensitivity, 'two directions determine the rotation');
    // Weights, also across the chunks: weight 2 on the long pairs.
    const w = b.map((_, i) => (i >= n - long ? 2 : 1));
    assertClose(Rotation.alignVectors(a, b, w).rmsd, Math.sqrt((n - long + 18 * long) / (n + long)), 1e-12, `n = ${n}, weighted`);
  }
  const bad = Array.from({ length: 9370 }, (_, i) => [1, i % 2, 0]);
  bad[9365] = [NaN, 0, 0];
  assert.throws(() => Rotation.alignVectors(bad, bad), /Rotation\.alignVectors: a\[9365\]\[0\] must be a finite number, got NaN/);
});

test('random across chunks: random(n, s) is the first n of random(n + k, s), and has n rotations', () => {
  const long = Rotation.random(16384 + 20, 7);
  assert.equal(long.length, 16404);
  const short = Rotation.random(16386, 7);
  assert.equal(short.length, 16386);
  for (const i of [0, 1, 16383, 16384, 16385]) assert.deepEqual(short[i].toQuaternion(), long[i].toQuaternion(), `element ${i}`);
  assert.deepEqual(Rotation.random(3, 7).map((r) => r.toQuaternion()), long.slice(0, 3).map((r) => r.toQuaternion()));
  for (const r of [long[16384], long[16403]]) assertClose(Math.hypot(...r.toQuaternion()), 1, 4e-16);
  assert.deepEqual(Rotation.random(0, 7), []);
  assert.ok(Rotation.random(null, 7) instanceof Rotation);
  assert.deepEqual(Rotation.random(undefined, 7).toQuaternion(), long[0].toQuaternion());
  // Without a seed, a fresh one each time: two draws of 4 quaternions differ.
  const q1 = Rotation.random(4).map((r) => r.toQuaternion()).flat();
  const q2 = Rotation.random(4, null).map((r) => r.toQuaternion()).flat();
  assert.notDeepEqual(q1, q2);
});

test('apply on a list across chunks: each vector as the single apply gives it, inverse too', () => {
  const r = Rotation.fromQuaternion([H, 0, 0, H]); // Rz(90°): (x, y, z) -> (-y, x, z)
  const n = 21844 + 7;
  const v = Array.from({ length: n }, (_, i) => [i, 1, -i]);
  const out = r.apply(v);
  assert.equal(out.length, n);
  for (const i of [0, 1, 21843, 21844, n - 1]) {
    assertClose(out[i], [-1, i, -i], 4e-12 * (i + 1), `v[${i}]`);
  }
  const back = r.applyInverse(v);
  for (const i of [0, 21844, n - 1]) assertClose(back[i], [1, -i, -i], 4e-12 * (i + 1), `inverse v[${i}]`);
});
