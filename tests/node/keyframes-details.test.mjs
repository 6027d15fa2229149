// Slerp and RotationSpline beyond keyframes.test.mjs, from the mutation run
// of keyframes.mjs: the kinds of times and query times accepted, the
// results' kinds, a query longer than one core call (4096 times), the
// copies handed out, and the errors. Values by hand: a quarter turn about z
// between two keyframes turns at a constant rate, so at a fraction f of the
// way it is the turn f * 90 degrees about z, q = [cos(f pi/4), 0, 0, sin(f pi/4)].
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';

const { Rotation, RotationArray, Slerp, RotationSpline } = await init();

const quarter = RotationArray.fromRotationVectors([0, 0, 0, 0, 0, Math.PI / 2]);
/** The quaternion of f * 90 degrees about z. */
const about = (f) => [Math.cos(f * Math.PI / 4), 0, 0, Math.sin(f * Math.PI / 4)];

function near(actual, expected, tolerance, label) {
  assert.equal(actual.length, expected.length, `${label}: length`);
  for (let k = 0; k < expected.length; ++k) {
    assert.ok(Math.abs(actual[k] - expected[k]) <= tolerance, `${label}: [${k}] is ${actual[k]}, expected ${expected[k]}`);
  }
}

function throwsWith(call, Class, pattern) {
  assert.throws(call, (e) => e instanceof Class && pattern.test(e.message), `${Class.name} ${pattern}`);
}

test('times as BigInts, a Float64Array or a mixed array; query times as a Float64Array', () => {
  for (const times of [[0n, 2n], Float64Array.of(0, 2), [0n, 2]]) {
    const s = new Slerp(times, quarter);
    assert.ok(s.times instanceof Float64Array);
    assert.deepEqual(Array.from(s.times), [0, 2]);
    const one = s.at(1);
    assert.ok(one instanceof Rotation);
    near(one.toQuaternion(), about(0.5), 4e-16, `${times.constructor.name} at 1`);
    const many = s.at(Float64Array.of(0, 0.5, 2));
    assert.ok(many instanceof RotationArray);
    near(many.toQuaternions(), [...about(0), ...about(0.25), ...about(1)], 4e-16, 'at [0, 0.5, 2]');
  }
});

test('a query of more than one chunk (4096 times): every time in its place', () => {
  const n = 5000;
  const t = Float64Array.from({ length: n }, (_, i) => (2 * i) / (n - 1));
  for (const s of [new Slerp([0, 2], quarter), new RotationSpline([0, 2], quarter)]) {
    const q = s.at(t).toQuaternions();
    assert.equal(q.length, 4 * n);
    for (const i of [0, 1, 4095, 4096, 4097, 4999]) {
      near(q.subarray(4 * i, 4 * i + 4), about(t[i] / 2), 4e-16, `${s.constructor.name} at t[${i}]`);
    }
  }
});

test('RotationSpline.at: rotations, rates and accelerations for one time and for many', () => {
  // Two keyframes 10 apart, a quarter turn about z: the rate is pi/20 about z, the acceleration 0.
  const spline = new RotationSpline([0, 10], quarter);
  const rate = spline.at(2.5, 1);
  assert.ok(Array.isArray(rate));
  near(rate, [0, 0, Math.PI / 20], 4e-16, 'rate at 2.5');
  const rates = spline.at([0, 2.5, 10], 1);
  assert.ok(rates instanceof Float64Array);
  near(rates, [0, 0, Math.PI / 20, 0, 0, Math.PI / 20, 0, 0, Math.PI / 20], 1e-15, 'rates');
  const accelerations = spline.at(Float64Array.of(0, 5), 2);
  assert.ok(accelerations instanceof Float64Array);
  near(accelerations, [0, 0, 0, 0, 0, 0], 4e-16, 'accelerations');
  near(spline.at(2.5, 2), [0, 0, 0], 4e-16, 'acceleration at 2.5');
  const rotations = spline.at([2.5, 5]);
  assert.ok(rotations instanceof RotationArray);
  near(rotations.toQuaternions(), [...about(0.25), ...about(0.5)], 4e-16, 'rotations');
  assert.ok(spline.at(5, 0) instanceof Rotation);
  near(spline.at(7.5).toQuaternion(), about(0.75), 4e-16, 'at 7.5');
});

test('times hands out a copy: changing it changes neither the keyframes nor the next copy', () => {
  for (const s of [new Slerp([0, 2], quarter), new RotationSpline([0, 2], quarter)]) {
    const t = s.times;
    t[0] = 1;
    t[1] = 5;
    assert.deepEqual(Array.from(s.times), [0, 2]);
    near(s.at(1).toQuaternion(), about(0.5), 4e-16, `${s.constructor.name} after the copy was changed`);
    throwsWith(() => s.at(3), RangeError, /t = 3 is outside the keyframes' times \[0, 2\]/);
  }
  // The keyframes given are copied too.
  const times = [0, 2];
  const s = new Slerp(times, quarter);
  times[1] = 4;
  near(s.at(2).toQuaternion(), about(1), 4e-16, 'after the caller changed its times');
});

test('each interpolator keeps its own segments: another one made in between does not change its answers', () => {
  // 0, 90 and 180 degrees about z at t = 0, 1, 2 turn at a constant rate: 135 degrees at 1.5
  // (a constant rate is a cubic with zero acceleration, so the spline is it too).
  const z = RotationArray.fromRotationVectors([0, 0, 0, 0, 0, Math.PI / 2, 0, 0, Math.PI]);
  const x = RotationArray.fromRotationVectors([0, 0, 0, 1, 0, 0, 2, 0, 0]);
  const s = new Slerp([0, 1, 2], z);
  const spline = new RotationSpline([0, 1, 2], z);
  const others = [new Slerp([0, 1, 2], x), new RotationSpline([0, 1, 2], x)];
  near(s.at(1.5).toQuaternion(), about(1.5), 4e-16, 'Slerp at 1.5');
  near(spline.at(1.5).toQuaternion(), about(1.5), 1e-15, 'RotationSpline at 1.5');
  near(spline.at(1.5, 1), [0, 0, Math.PI / 2], 1e-14, 'RotationSpline rate at 1.5');
  assert.ok(others[0].at(1.5).angleTo(others[1].at(1.5)) < 1e-12);
});

test('errors name the argument and the value', () => {
  throwsWith(() => new Slerp([0, 1], Rotation.identity()), TypeError, /^new Slerp: rotations must be a RotationArray \(the key rotations\), got /);
  throwsWith(() => new RotationSpline([0, 1], [1, 0, 0, 0]), TypeError, /^new RotationSpline: rotations must be a RotationArray/);
  throwsWith(() => new RotationSpline([0], RotationArray.identity(1)), RangeError, /^new RotationSpline: at least 2 key rotations are needed, got 1$/);
  throwsWith(() => new Slerp(new DataView(new ArrayBuffer(16)), quarter), TypeError, /^new Slerp: times must be an array of numbers, got /);
  throwsWith(() => new Slerp({ length: 2, 0: 0, 1: 1 }, quarter), TypeError, /^new Slerp: times must be an array of numbers/);
  throwsWith(() => new Slerp([0, 1, 2], quarter), RangeError, /^new Slerp: times has 3 entries and rotations 2: one time per key rotation$/);
  throwsWith(() => new Slerp([NaN, 1], quarter), RangeError, /^new Slerp: times\[0\] must be finite, got NaN$/);
  throwsWith(() => new RotationSpline([0, -Infinity], quarter), RangeError, /^new RotationSpline: times\[1\] must be finite, got -Infinity$/);
  throwsWith(() => new RotationSpline([0, null], quarter), TypeError, /^new RotationSpline: times\[1\] must be a number, got null$/);
  throwsWith(() => new RotationSpline([1, 1], quarter), RangeError, /^new RotationSpline: times must be strictly increasing: times\[1\] = 1 is not above times\[0\] = 1$/);
  // The spline's coefficients divide by the interval's cube: a tiny interval overflows.
  throwsWith(() => new RotationSpline([0, 1e-110], quarter), RangeError,
    /^new RotationSpline: times\[0\] = 0 and times\[1\] = 1e-110 are too close: the spline's coefficients overflow$/);
  // Just inside: an interval of 1e-100 has a cube of 1e-300, and its
  // quarter turn's coefficients (about r/h^3 = 1.6e300) are finite.
  assert.equal(new RotationSpline([0, 1e-100], quarter).at(0).equals(Rotation.identity()), true);
  // The solve couples the intervals, so the overflow shows first in the wide
  // one before: the message names the tiny one, times[1] to times[2].
  throwsWith(() => new RotationSpline([-1, 0, 5e-324], RotationArray.identity(3)), RangeError,
    /^new RotationSpline: times\[1\] = 0 and times\[2\] = 5e-324 are too close: the spline's coefficients overflow$/);
  const s = new Slerp([0, 2], quarter);
  throwsWith(() => s.at([0, 'x']), TypeError, /^Slerp\.at: t\[1\] must be a number, got "x"$/);
  throwsWith(() => s.at('1'), TypeError, /^Slerp\.at: t must be a number or an array of numbers, got "1"$/);
  throwsWith(() => s.at(new DataView(new ArrayBuffer(8))), TypeError, /^Slerp\.at: t must be a number or an array of numbers/);
  throwsWith(() => s.at([1, NaN]), RangeError, /^Slerp\.at: t\[1\] = NaN is not a number, so not within the keyframes' times \[0, 2\]$/);
  throwsWith(() => s.at(-1e-300), RangeError, /^Slerp\.at: t = -1e-300 is outside the keyframes' times \[0, 2\]$/);
  throwsWith(() => s.at([2, 2.0000000000000004]), RangeError, /^Slerp\.at: t\[1\] = 2.0000000000000004 is outside/);
  const spline = new RotationSpline([0, 2], quarter);
  throwsWith(() => spline.at(1, -1), RangeError, /^RotationSpline\.at: order must be 0 \(rotations\), 1 \(angular rates\) or 2 \(angular accelerations\), got -1$/);
  throwsWith(() => spline.at(1, '1'), RangeError, /^RotationSpline\.at: order must be .* got "1"$/);
  throwsWith(() => spline.at([0, 3], 1), RangeError, /^RotationSpline\.at: t\[1\] = 3 is outside the keyframes' times \[0, 2\]$/);
});
