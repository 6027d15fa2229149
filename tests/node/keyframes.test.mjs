// Slerp and RotationSpline against SciPy itself (Debian's SciPy 1.10 in
// /usr/bin/python3 computes the same keyframes here, and the numbers are
// compared), SciPy's own test cases written in as data, cases known by hand,
// and every error path.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';
import { scipy } from './helpers.mjs';

const { Rotation, RotationArray, Slerp, RotationSpline } = await init();
const DEG = Math.PI / 180;

// Keyframes from a fixed LCG: unit quaternions far from each other, times uneven.
function keyframes(n, seed) {
  let s = seed >>> 0;
  const next = () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; };
  const q = [];
  for (let k = 0; k < n; ++k) {
    const v = [next() - 0.5, next() - 0.5, next() - 0.5, next() - 0.5];
    const norm = Math.hypot(...v);
    q.push(...v.map((x) => x / norm));
  }
  const times = [0.25];
  for (let k = 1; k < n; ++k) times.push(times[k - 1] + 0.2 + 2 * next());
  const queries = [...times];
  for (let k = 0; k + 1 < n; ++k) for (const a of [0.1, 0.37, 0.5, 0.93]) queries.push(times[k] + a * (times[k + 1] - times[k]));
  return { q, times, queries };
}

const SCIPY_KEYFRAMES = `
import json, sys
import numpy as np
from scipy.spatial.transform import Rotation, Slerp, RotationSpline
out = []
for job in json.load(sys.stdin):
    q = np.array(job['q']).reshape(-1, 4)
    r = Rotation.from_quat(q[:, [1, 2, 3, 0]])  # SciPy: x, y, z, w
    t = np.array(job['queries'])
    spline = RotationSpline(job['times'], r)
    out.append({
        'slerp': Slerp(job['times'], r)(t).as_quat()[:, [3, 0, 1, 2]].tolist(),
        'spline': spline(t).as_quat()[:, [3, 0, 1, 2]].tolist(),
        'rate': spline(t, 1).tolist(),
        'acceleration': spline(t, 2).tolist(),
    })
print(json.dumps(out))
`;

// The same rotation up to the sign of q, component by component.
function assertSameRotations(actual, expected, tolerance, what) {
  for (let i = 0; i < expected.length; ++i) {
    const a = Array.from(actual.subarray(4 * i, 4 * i + 4));
    const e = expected[i];
    const sign = a.reduce((s, x, k) => s + x * e[k], 0) < 0 ? -1 : 1;
    const d = Math.max(...a.map((x, k) => Math.abs(sign * x - e[k])));
    assert.ok(d <= tolerance, `${what} ${i}: |q - q_SciPy| = ${d}\n  ${a}\n  ${e}`);
  }
}

function assertClose(actual, expected, tolerance, what) {
  const flat = expected.flat();
  for (let i = 0; i < flat.length; ++i) {
    const d = Math.abs(actual[i] - flat[i]);
    assert.ok(d <= tolerance * (1 + Math.abs(flat[i])), `${what} [${i}]: ${actual[i]} vs SciPy ${flat[i]} (difference ${d})`);
  }
}

test('Slerp and RotationSpline give SciPy\'s numbers (SciPy 1.10 run here) to 1e-12', () => {
  const jobs = [[2, 1], [3, 2], [6, 3], [12, 4], [40, 5]].map(([n, seed]) => keyframes(n, seed));
  const expected = scipy(SCIPY_KEYFRAMES, jobs);
  jobs.forEach((job, j) => {
    const rotations = RotationArray.fromQuaternions(job.q);
    const what = `${job.times.length} keyframes`;
    assertSameRotations(new Slerp(job.times, rotations).at(job.queries).toQuaternions(), expected[j].slerp, 1e-13, `${what}: slerp`);
    const spline = new RotationSpline(job.times, rotations);
    assertSameRotations(spline.at(job.queries).toQuaternions(), expected[j].spline, 1e-12, `${what}: spline`);
    assertClose(spline.at(job.queries, 1), expected[j].rate, 1e-12, `${what}: angular rate`);
    assertClose(spline.at(job.queries, 2), expected[j].acceleration, 1e-11, `${what}: angular acceleration`);
  });
});

test('SciPy\'s spline test cases, written in as data', () => {
  // test_spline_properties: the spline passes through its keyframes.
  const times = [0, 5, 15, 27];
  const angles = [[-5, 10, 27], [3, 5, 38], [-12, 10, 25], [-15, 20, 11]];
  const rotations = RotationArray.fromEuler('xyz', angles.flat(), { degrees: true });
  const spline = new RotationSpline(times, rotations);
  const back = spline.at(times).toEuler('xyz', { degrees: true });
  angles.flat().forEach((a, i) => assert.ok(Math.abs(back[i] - a) < 1e-12, `${back[i]} vs ${a}`));
  // test_constant_attitude: ten equal keyframes, rate and acceleration 0.
  const still = RotationArray.fromRotationVectors(new Array(30).fill(1));
  const flat = new RotationSpline([0, 1, 2, 3, 4, 5, 6, 7, 8, 9], still);
  for (const t of [0, 2.5, 5.5, 9]) {
    flat.at(t).toRotationVector().forEach((x) => assert.ok(Math.abs(x - 1) < 1e-15));
    assert.deepEqual(flat.at(t, 1).map((x) => Math.abs(x) < 1e-17), [true, true, true]);
    assert.deepEqual(flat.at(t, 2).map((x) => Math.abs(x) < 1e-17), [true, true, true]);
  }
  // test_spline_2_rotations: two keyframes, a constant rate rv / 10.
  const pair = RotationArray.fromEuler('xyz', [0, 0, 0, 10, -20, 30], { degrees: true });
  const rv = Rotation.fromEuler('xyz', [10, -20, 30], { degrees: true }).toRotationVector();
  const two = new RotationSpline([0, 10], pair);
  two.at(5).toRotationVector().forEach((x, i) => assert.ok(Math.abs(x - rv[i] / 2) < 1e-15));
  two.at(5, 1).forEach((x, i) => assert.ok(Math.abs(x - rv[i] / 10) < 1e-16));
  two.at(5, 2).forEach((x) => assert.ok(Math.abs(x) <= 1e-16));
  // test_slerp_call_scalar_time: 0 and 80 degrees about X, at t = 0.25: 20 degrees.
  const s = new Slerp([0, 1], RotationArray.fromEuler('XYZ', [0, 0, 0, 80, 0, 0], { degrees: true }));
  assert.ok(s.at(0.25).angleTo(Rotation.fromEuler('XYZ', [20, 0, 0], { degrees: true })) < 1e-15);
});

test('by hand: slerp through 0, 90 and 270 degrees about z at t = 0, 1, 3', () => {
  const rotations = RotationArray.fromRotationVectors([0, 0, 0, 0, 0, 90 * DEG, 0, 0, 270 * DEG]);
  const s = new Slerp([0, 1, 3], rotations);
  // At 0.5: 45 degrees; at 2, half way through a half turn: 180 degrees.
  const q = s.at(0.5).toQuaternion();
  assert.ok(Math.abs(q[0] - Math.cos(22.5 * DEG)) < 1e-15 && Math.abs(q[3] - Math.sin(22.5 * DEG)) < 1e-15);
  assert.ok(Math.abs(s.at(2).toAngleAxis().angle - Math.PI) < 1e-15);
  // The keyframes themselves, and the single value equal to the array's element bit for bit.
  assert.ok(s.at(3).angleTo(Rotation.fromAngleAxis(-90 * DEG, [0, 0, 1])) < 1e-15);
  const many = s.at([0.5, 2]);
  assert.deepEqual(many.at(0).toQuaternion(), s.at(0.5).toQuaternion());
  assert.deepEqual(Array.from(s.times), [0, 1, 3]);
  // A spline through two keyframes is the slerp.
  const pair = RotationArray.fromEuler('ZYX', [0, 0, 0, 40, -30, 70], { degrees: true });
  const lin = new Slerp([1, 2], pair), cubic = new RotationSpline([1, 2], pair);
  for (const t of [1, 1.2, 1.5, 2]) assert.ok(cubic.at(t).angleTo(lin.at(t)) < 1e-15, `t = ${t}`);
});

test('errors name the argument and the value', () => {
  const three = RotationArray.fromEuler('ZYX', [0, 0, 0, 10, 0, 0, 20, 0, 0], { degrees: true });
  const cases = [
    [() => new Slerp([0, 1, 2], [1, 2, 3]), TypeError, /new Slerp: rotations must be a RotationArray/],
    [() => new Slerp([0], RotationArray.fromQuaternions([1, 0, 0, 0])), RangeError, /at least 2 key rotations are needed, got 1/],
    [() => new Slerp([0, 1], three), RangeError, /times has 2 entries and rotations 3/],
    [() => new RotationSpline([0, 1, 1], three), RangeError, /strictly increasing: times\[2\] = 1 is not above times\[1\] = 1/],
    [() => new RotationSpline([0, 2, 1], three), RangeError, /times\[2\] = 1 is not above times\[1\] = 2/],
    [() => new Slerp([0, Infinity, 2], three), RangeError, /times\[1\] must be finite, got Infinity/],
    [() => new Slerp([0, '1', 2], three), TypeError, /times\[1\] must be a number, got "1"/],
    [() => new Slerp('012', three), TypeError, /times must be an array of numbers/],
    [() => new Slerp([0, 1, 2], three).at(2.5), RangeError, /Slerp.at: t = 2.5 is outside the keyframes' times \[0, 2\]/],
    [() => new Slerp([0, 1, 2], three).at([0, -0.1]), RangeError, /t\[1\] = -0.1 is outside/],
    [() => new Slerp([0, 1, 2], three).at(NaN), RangeError, /t = NaN is not a number/],
    [() => new RotationSpline([0, 1, 2], three).at(1, 3), RangeError, /order must be 0 \(rotations\), 1 \(angular rates\) or 2/],
    [() => new RotationSpline([0, 1, 2], three).at(null), TypeError, /t must be a number or an array of numbers, got null/],
  ];
  for (const [call, type, message] of cases) assert.throws(call, (e) => e instanceof type && message.test(e.message), String(message));
  // Both ends of the range are inside it.
  const s = new Slerp([0, 1, 2], three);
  assert.ok(s.at(0).angleTo(Rotation.identity()) === 0);
  assert.ok(Math.abs(s.at(2).toEuler('ZYX', { degrees: true }).angles[0] - 20) < 1e-13);
});

test('many keyframes and many times: a 10^4-keyframe trajectory, 10^5 query times', () => {
  const n = 10000;
  const angles = Array.from({ length: n }, (_, k) => [0.001 * k, 0, 0]).flat();
  const rotations = RotationArray.fromEuler('ZYX', angles);
  const times = Array.from({ length: n }, (_, k) => k);
  const spline = new RotationSpline(times, rotations);
  const t = Float64Array.from({ length: 100000 }, (_, i) => (i * (n - 1)) / 99999);
  const rates = spline.at(t, 1);
  assert.equal(rates.length, 3e5);
  // A constant yaw rate of 0.001 rad per unit of time about z, everywhere.
  for (let i = 0; i < t.length; i += 997) assert.ok(Math.abs(rates[3 * i + 2] - 0.001) < 1e-12, `${rates[3 * i + 2]}`);
});
