// Operations against identities, not against the code: compose with inverse,
// slerp's ends and midpoint, the mean of equal rotations, alignment of
// noise-free vectors, the two-vector rotation, the nearest rotation.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { EPS, assertClose, matmul, norm, random, transpose, unit } from './helpers.mjs';

const { Rotation } = await init();
const rand = random(17);
const randomAxis = () => unit([rand() - 0.5, rand() - 0.5, rand() - 0.5]);
const rotations = Array.from({ length: 30 }, () => Rotation.fromAngleAxis(rand() * Math.PI, randomAxis()));
const I = Rotation.identity();
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const mv = (M, v) => M.map((row) => dot(row, v));
const det3 = (M) => dot(M[0], [M[1][1] * M[2][2] - M[1][2] * M[2][1], M[1][2] * M[2][0] - M[1][0] * M[2][2], M[1][0] * M[2][1] - M[1][1] * M[2][0]]);

test('compose with inverse is the identity, both ways', () => {
  for (const r of rotations) {
    assert.ok(r.multiply(r.inverse()).equals(I, 4 * EPS));
    assert.ok(r.inverse().multiply(r).equals(I, 4 * EPS));
  }
});

test('magnitude is the rotation angle', () => {
  assertClose(Rotation.fromAngleAxis(Math.PI / 2, [0, 0, 1]).magnitude(), Math.PI / 2, EPS);
  assertClose(Rotation.fromAngleAxis(-1, [1, 1, 0]).magnitude({ degrees: true }), 180 / Math.PI, 1e-13);
  assert.equal(I.magnitude(), 0);
  assertClose(Rotation.fromAngleAxis(1e-12, [0, 1, 0]).magnitude(), 1e-12, 1e-12 * 4 * EPS);
});

test('apply and applyInverse, one vector or many, equal R v and R^T v by hand', () => {
  const vs = Array.from({ length: 5 }, () => [rand() * 4 - 2, rand() * 4 - 2, rand() * 4 - 2]);
  for (const r of rotations) {
    const R = r.toMatrix();
    const many = r.apply(vs), back = r.applyInverse(vs);
    assert.equal(many.length, vs.length);
    vs.forEach((v, i) => {
      assertClose(many[i], mv(R, v), 16 * EPS);
      assertClose(r.apply(v), mv(R, v), 16 * EPS);
      assertClose(back[i], mv(transpose(R), v), 16 * EPS);
      assertClose(r.applyInverse(r.apply(v)), v, 16 * EPS);
    });
  }
  assert.deepEqual(I.apply([]), []);
  assertClose(I.apply([new Float64Array([1, 2, 3])]), [[1, 2, 3]], 0);
  // More vectors than one pass through the scratch buffer holds.
  const r = rotations[3], R = r.toMatrix();
  const big = Array.from({ length: 50000 }, (_, i) => [Math.sin(i), Math.cos(i), i / 50000]);
  const out = r.apply(big);
  for (const i of [0, 21844, 21845, 49999]) assertClose(out[i], mv(R, big[i]), 16 * EPS, `vector ${i}`);
});

test('power: angle scaling about the same axis, squares, roots and the inverse', () => {
  for (const r of rotations) {
    const { angle, axis } = r.toAngleAxis();
    for (const t of [0, 0.5, 2, -1, 1 / 3, -2.5]) {
      assert.ok(r.power(t).equals(Rotation.fromAngleAxis(t * angle, axis), 16 * EPS), `t = ${t}`);
    }
    assert.ok(r.power(0.5).multiply(r.power(0.5)).equals(r, 16 * EPS));
    assert.ok(r.power(2).equals(r.multiply(r), 16 * EPS));
    assert.ok(r.power(-1).equals(r.inverse(), 8 * EPS));
    assert.ok(r.power(0).equals(I, 0));
  }
  // A half turn: the canonical axis, so the square root is a quarter turn about it.
  assert.ok(Rotation.fromQuaternion([0, 0, 0, 1]).power(0.5).equals(Rotation.fromAngleAxis(Math.PI / 2, [0, 0, 1]), 4 * EPS));
});

test('slerp: the ends at t = 0 and 1, the geodesic midpoint at 1/2, constant speed', () => {
  for (let i = 0; i + 1 < rotations.length; i += 2) {
    const a = rotations[i], b = rotations[i + 1], total = a.angleTo(b);
    assert.ok(a.slerp(b, 0).equals(a, 4 * EPS));
    assert.ok(a.slerp(b, 1).equals(b, 4 * EPS));
    const mid = a.slerp(b, 0.5);
    assertClose(mid.angleTo(a), total / 2, 16 * EPS);
    assertClose(mid.angleTo(b), total / 2, 16 * EPS);
    for (const t of [0.1, 0.3, 0.8]) assertClose(a.slerp(b, t).angleTo(a), t * total, 16 * EPS, `t = ${t}`);
  }
});

test('slerp is robust for tiny and near-pi separations and never returns the start', () => {
  const a = rotations[0], axis = randomAxis();
  for (const sep of [1e-3, 1e-8, 1e-12, 1e-15, Math.PI - 1e-6, Math.PI - 1e-9]) {
    const b = a.multiply(Rotation.fromAngleAxis(sep, axis));
    const total = a.angleTo(b);
    const mid = a.slerp(b, 0.5);
    // Angles are read off stored doubles: about an ulp of absolute error each.
    assertClose(mid.angleTo(a), total / 2, 8 * EPS, `separation ${sep}`);
    assertClose(mid.angleTo(b), total / 2, 8 * EPS, `separation ${sep}`);
    if (sep >= 1e-12) assert.ok(!mid.equals(a, 0), `slerp returned the start for separation ${sep}`);
  }
  // Shorter arc: 0.3 and 2 pi - 0.3 about one axis are 0.6 apart, not 2 pi - 0.6.
  const p = Rotation.fromAngleAxis(0.3, [0, 0, 1]), q = Rotation.fromAngleAxis(-0.3, [0, 0, 1]);
  assert.ok(p.slerp(q, 0.5).equals(I, 4 * EPS));
  // Extrapolation continues along the same great circle.
  assert.ok(I.slerp(p, 3).equals(Rotation.fromAngleAxis(0.9, [0, 0, 1]), 8 * EPS));
});

test('mean: of one rotation is itself, of {R, R} is R, weights, symmetric pairs', () => {
  for (const r of rotations) {
    assert.ok(Rotation.mean([r]).equals(r, 8 * EPS));
    assert.ok(Rotation.mean([r, r]).equals(r, 8 * EPS));
    assert.ok(Rotation.mean([r, r], [0.1, 7]).equals(r, 8 * EPS));
    assert.ok(Rotation.mean([r, I], [1, 0]).equals(r, 8 * EPS)); // zero weight: ignored
  }
  // Turns by 0.8 -+ d about one axis, equal weights: by symmetry the mean is the turn by 0.8.
  const axis = randomAxis();
  for (const d of [1e-9, 0.3, 1.2]) {
    const m = Rotation.mean([Rotation.fromAngleAxis(0.8 - d, axis), Rotation.fromAngleAxis(0.8 + d, axis)]);
    assert.ok(m.equals(Rotation.fromAngleAxis(0.8, axis), 8 * EPS), `d = ${d}`);
  }
  // +-0.5 about x and about y: the identity; and with more rotations than one chunk.
  const four = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]].map((v) => Rotation.fromRotationVector(v.map((x) => x * 0.5)));
  assert.ok(Rotation.mean(four).equals(I, 8 * EPS));
  const many = Array.from({ length: 20000 }, (_, i) => four[i % 4]);
  assert.ok(Rotation.mean(many).equals(I, 64 * EPS));
  assert.ok(Rotation.mean(many, new Float64Array(20000).fill(3)).equals(I, 64 * EPS));
});

test('mean minimises sum_i w_i ||R - R_i||_F^2 (no nearby rotation does better)', () => {
  const rs = rotations.slice(0, 6), w = [1, 2, 0.5, 3, 1, 0.25];
  const m = Rotation.mean(rs, w);
  const cost = (q) => rs.reduce((c, r, i) => c + w[i] * q.toMatrix().flat().reduce((s, x, k) => s + (x - r.toMatrix().flat()[k]) ** 2, 0), 0);
  const best = cost(m);
  for (let k = 0; k < 50; ++k) assert.ok(cost(Rotation.fromRotationVector(randomAxis().map((x) => x * 1e-4)).multiply(m)) >= best);
});

test('alignVectors: a = R b (noise-free) returns R with rmsd ~ 0 and a sensitivity matrix', () => {
  for (const r of rotations) {
    const b = Array.from({ length: 5 }, () => [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1]);
    const a = b.map((v) => mv(r.toMatrix(), v));
    const fit = Rotation.alignVectors(a, b);
    assert.ok(fit.rotation.equals(r, 64 * EPS), `${fit.rotation.angleTo(r)}`);
    assert.ok(fit.rmsd <= 32 * EPS, `rmsd ${fit.rmsd}`);
    assert.equal(fit.sensitivity.length, 3);
    // b = R a is mapped onto a by R^-1.
    assert.ok(Rotation.alignVectors(b, a).rotation.equals(r.inverse(), 64 * EPS));
    // Weights do not matter without noise.
    assert.ok(Rotation.alignVectors(a, b, [1, 2, 3, 4, 5]).rotation.equals(r, 64 * EPS));
  }
});

test('alignVectors: rmsd and sensitivity by hand', () => {
  // Three orthonormal pairs, a = b: B = I, s = (1, 1, 1): SciPy's sensitivity
  // mean(w)/zeta (kappa I + B B^T) = (3 I + I)/8 = I/2.
  const e = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const fit = Rotation.alignVectors(e, e);
  assertClose(fit.sensitivity, [[0.5, 0, 0], [0, 0.5, 0], [0, 0, 0.5]], 4 * EPS);
  // One pair off by a known amount: a = (1, 0, 0), (0, 1, 0) and (0, 0, 1)
  // against b = (1, 0, 0), (0, 1, 0) and (0, 0, -1), a reflection of one axis.
  // No proper rotation does better than trace(R^T B) = 1: rmsd^2 = (6 - 2)/3.
  const mirrored = Rotation.alignVectors(e, [[1, 0, 0], [0, 1, 0], [0, 0, -1]]);
  assertClose(mirrored.rmsd, Math.sqrt(4 / 3), 8 * EPS);
  assertClose(det3(mirrored.rotation.toMatrix()), 1, 8 * EPS); // never a reflection
});

test('alignVectors: one pair and anti-parallel pairs give the least-angle rotation, no sensitivity', () => {
  const b = [1, 2, 3], a = [-2, 0.5, 1];
  const fit = Rotation.alignVectors([a], [b]);
  assert.ok(fit.rotation.equals(Rotation.fromTwoVectors(b, a), 16 * EPS));
  assert.equal(fit.sensitivity, null); // present and null: one pair has none
  assert.equal(fit.determined, false);
  assertClose(fit.rmsd, norm(a.map((x, i) => x - unit(a)[i] * norm(b))), 32 * EPS); // |a - |b| a/|a||
  const flip = Rotation.alignVectors([[-1, -2, -3]], [b]);
  assertClose(flip.rotation.apply(b), [-1, -2, -3], 32 * EPS);
  assertClose(flip.rotation.magnitude(), Math.PI, 8 * EPS);
  assertClose(det3(flip.rotation.toMatrix()), 1, 8 * EPS);
  // Many pairs, all parallel: the rotation about their direction is free; the least angle is taken.
  const par = Rotation.alignVectors([a, a.map((x) => -2 * x)], [b, b.map((x) => -x)]);
  assert.ok(par.rotation.equals(Rotation.fromTwoVectors(b, a), 16 * EPS));
});

test('alignVectors over more pairs than one pass of the scratch buffer', () => {
  const r = rotations[7], R = r.toMatrix();
  const b = Array.from({ length: 30000 }, (_, i) => [Math.sin(i), Math.cos(3 * i), Math.sin(7 * i)]);
  const a = b.map((v) => mv(R, v));
  const fit = Rotation.alignVectors(a, b);
  assert.ok(fit.rotation.equals(r, 64 * EPS));
  assert.ok(fit.rmsd <= 64 * EPS, `rmsd ${fit.rmsd}`);
});

test('fromTwoVectors(a, b) applied to a gives b, including anti-parallel, nearly so, and tiny vectors', () => {
  const pairs = [
    [[1, 0, 0], [0, 1, 0]], [[1, 2, 3], [-3, 1, 0.5]], [[1, 2, 3], [2, 4, 6]],
    [[1, 0, 0], [-1, 0, 0]], [[1, 2, 3], [-1, -2, -3]], [[0, 0, 1], [0, 0, -5]],
    [[1e-300, 2e-300, 0], [0, 0, 1e300]],
  ];
  const v = unit([1, 2, 3]), n = unit([2, -1, 0]);
  for (const d of [1e-6, 1e-9, 1e-12, 1e-15]) {
    pairs.push([v, v.map((x, i) => Math.cos(d) * x + Math.sin(d) * n[i])]);
    pairs.push([v, v.map((x, i) => -Math.cos(d) * x + Math.sin(d) * n[i])]);
  }
  for (const [from, to] of pairs) {
    const r = Rotation.fromTwoVectors(from, to);
    const u = unit(from.map((x) => x / Math.max(...from.map(Math.abs))));
    const w = unit(to.map((x) => x / Math.max(...to.map(Math.abs))));
    assertClose(r.apply(u), w, 8 * EPS, `${from} -> ${to}`);
    // The least angle: exactly the angle between the directions.
    assertClose(r.magnitude(), 2 * Math.atan2(norm(u.map((x, i) => x - w[i])), norm(u.map((x, i) => x + w[i]))), 8 * EPS);
  }
});

test('nearest: the rotation of fromMatrix(m, { orthonormalize: true }) and how far m was from it', () => {
  const m = [[2, 0, 0], [0, 1, 0], [0, 0, 0.5]];
  const n = Rotation.nearest(m);
  assert.ok(n.rotation.equals(I, 0));
  // The largest angle between m x and x: in the (x, z) plane, tan = (2 - 0.5)/(2 sqrt(2 * 0.5)).
  assertClose(n.angle, Math.atan2(1.5, 2), 4 * EPS);
  assertClose(Rotation.nearest(m, { degrees: true }).angle, Math.atan2(1.5, 2) * 180 / Math.PI, 1e-13);
  assertClose(n.distance, Math.hypot(1, 0, 0.5), 4 * EPS);
  for (const r of rotations.slice(0, 5)) {
    const scaled = r.toMatrix().map((row) => row.map((x) => 3 * x));
    const s = Rotation.nearest(scaled);
    assert.ok(s.rotation.equals(r, 8 * EPS));
    assertClose(s.angle, 0, 8 * EPS);
    assertClose(s.distance, 2 * Math.sqrt(3), 16 * EPS);
    const noisy = matmul(r.toMatrix(), [[1, 1e-3, 0], [0, 1, 0], [0, 0, 1]]);
    assert.ok(Rotation.nearest(noisy).rotation.equals(Rotation.fromMatrix(noisy, { orthonormalize: true }), 0));
  }
});
