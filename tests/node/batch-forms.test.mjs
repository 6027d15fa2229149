// The batch forms of the single-value methods on RotationArray: each element
// bit for bit what the single-value Rotation method gives (the same core
// kernels), values known by hand, the container tools, and their errors.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';

const { Rotation, RotationArray } = await init();
const H = Math.SQRT1_2;

// A quarter turn about z, a half turn about x, the identity, and a general one.
const angleAxis = [Math.PI / 2, 0, 0, 1, Math.PI, 1, 0, 0, 0, 0, 1, 0, 2.1, 1, -2, 3];
const singles = [0, 1, 2, 3].map((i) => Rotation.fromAngleAxis(angleAxis[4 * i], angleAxis.slice(4 * i + 1, 4 * i + 4)));

test('fromAngleAxis / toAngleAxis, fromMRP / toMRP, fromRodrigues: element by element as the single values', () => {
  const rs = RotationArray.fromAngleAxis(angleAxis);
  singles.forEach((r, i) => assert.deepEqual(rs.at(i).toQuaternion(), r.toQuaternion()));
  const aa = rs.toAngleAxis();
  singles.forEach((r, i) => {
    const { angle, axis } = r.toAngleAxis();
    assert.deepEqual(Array.from(aa.subarray(4 * i, 4 * i + 4)), [angle, ...axis]);
  });
  assert.deepEqual(Array.from(rs.toAngleAxis({ degrees: true }).subarray(0, 4)), [90, 0, 0, 1]);
  const p = rs.toMRP();
  singles.forEach((r, i) => assert.deepEqual(Array.from(p.subarray(3 * i, 3 * i + 3)), r.toMRP()));
  // Quarter turn about z: p = z tan(pi/8) = sqrt(2) - 1, g = z tan(pi/4) = 1, by hand.
  assert.ok(Math.abs(p[2] - (Math.SQRT2 - 1)) <= 2.3e-16, `${p[2]}`); // two ulps
  const back = RotationArray.fromMRP(p);
  singles.forEach((r, i) => {
    assert.deepEqual(back.at(i).toQuaternion(), Rotation.fromMRP(Array.from(p.subarray(3 * i, 3 * i + 3))).toQuaternion());
    assert.ok(back.at(i).angleTo(r) < 1e-15);
  });
  const quarter = RotationArray.fromRodrigues([0, 0, 1]);
  Array.from(quarter.toQuaternions()).forEach((x, i) => assert.ok(Math.abs(x - [H, 0, 0, H][i]) <= 1.2e-16, `${x}`));
  assert.deepEqual(Array.from(quarter.toQuaternions()), Rotation.fromRodrigues([0, 0, 1]).toQuaternion());
  assert.deepEqual(Array.from(quarter.toRodrigues()), Rotation.fromRodrigues([0, 0, 1]).toRodrigues());
  assert.deepEqual(Array.from(rs.angleTo(Rotation.identity())), singles.map((r) => r.angleTo(Rotation.identity())));
  assert.deepEqual(Array.from(rs.angleTo(rs)), [0, 0, 0, 0]);
  assert.deepEqual(Array.from(rs.angleTo(Rotation.identity(), { degrees: true })).slice(0, 3), [90, 180, 0]);
  assert.deepEqual(Array.from(rs.equals(Rotation.identity())), [0, 0, 1, 0]);
  assert.deepEqual(Array.from(rs.equals(rs)), [1, 1, 1, 1]);
});

test('power and applyInverse: element by element as the single values', () => {
  const rs = RotationArray.fromAngleAxis(angleAxis);
  const half = rs.power(0.5);
  singles.forEach((r, i) => assert.deepEqual(half.at(i).toQuaternion(), r.power(0.5).toQuaternion()));
  const each = rs.power([2, -1, 3, 0]);
  [2, -1, 3, 0].forEach((t, i) => assert.deepEqual(each.at(i).toQuaternion(), singles[i].power(t).toQuaternion()));
  // A quarter turn about z squared: a half turn, w = 0 by hand, up to the
  // rounding of pi/2 and of the exp (a few 1e-16).
  assert.ok(Math.abs(rs.power(2).at(0).toQuaternion()[0]) < 5e-16);
  const v = [1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 3];
  const back = rs.applyInverse(v);
  singles.forEach((r, i) => assert.deepEqual(Array.from(back.subarray(3 * i, 3 * i + 3)), r.applyInverse(v.slice(3 * i, 3 * i + 3))));
  // The quarter turn about z undone on x: x goes to -y.
  assert.deepEqual(Array.from(rs.applyInverse([1, 0, 0]).subarray(0, 3)).map((x) => Math.round(x * 1e12) / 1e12 + 0), [0, -1, 0]);
  assert.throws(() => rs.power(NaN), /t must be a finite number, got NaN/);
  assert.throws(() => rs.power([1, 2]), TypeError);
  assert.throws(() => rs.power(1e308), /overflows a double: t = 1e\+308/);
});

test('the container tools: identity, concat, slice, take, set, iteration', () => {
  const rs = RotationArray.fromAngleAxis(angleAxis);
  assert.deepEqual(Array.from(RotationArray.identity(2).toQuaternions()), [1, 0, 0, 0, 1, 0, 0, 0]);
  assert.equal(RotationArray.identity(0).length, 0);
  const all = RotationArray.concat([rs, Rotation.identity(), rs.slice(0, 1)]);
  assert.equal(all.length, 6);
  assert.deepEqual(all.at(4).toQuaternion(), [1, 0, 0, 0]);
  assert.deepEqual(all.at(5).toQuaternion(), singles[0].toQuaternion());
  assert.deepEqual(rs.slice(1, 3).toQuaternions(), RotationArray.fromRotations([singles[1], singles[2]]).toQuaternions());
  assert.equal(rs.slice(-1).length, 1);
  assert.equal(rs.slice(3, 1).length, 0);
  assert.deepEqual(rs.take([3, 0, -1]).toQuaternions(), RotationArray.fromRotations([singles[3], singles[0], singles[3]]).toQuaternions());
  const changed = rs.set(0, Rotation.identity());
  assert.deepEqual(changed.at(0).toQuaternion(), [1, 0, 0, 0]);
  assert.deepEqual(rs.at(0).toQuaternion(), singles[0].toQuaternion(), 'the original is unchanged');
  const seen = [];
  for (const r of rs) seen.push(r.toQuaternion());
  assert.deepEqual(seen, singles.map((r) => r.toQuaternion()));
});

test('errors name the problem and the value', () => {
  const rs = RotationArray.fromAngleAxis(angleAxis);
  const cases = [
    [() => rs.toRodrigues(), RangeError, /rotation 1 is a half turn .* no Rodrigues \(Gibbs\) vector/],
    [() => RotationArray.fromAngleAxis([1, 0, 0, 0]), RangeError, /RotationArray.fromAngleAxis/],
    [() => RotationArray.identity(-1), RangeError, /n must be a whole number >= 0, got -1/],
    [() => RotationArray.identity(1.5), RangeError, /got 1.5/],
    [() => RotationArray.concat(rs), TypeError, /list must be an array/],
    [() => RotationArray.concat([rs, [1, 0, 0, 0]]), TypeError, /list\[1\] must be a RotationArray or a Rotation/],
    [() => rs.take([0, 4]), RangeError, /indices\[1\] = 4 is not an index of this array \(length 4\)/],
    [() => rs.take([0.5]), RangeError, /indices\[0\] = 0.5/],
    [() => rs.slice('1'), TypeError, /start must be an integer, got "1"/],
    [() => rs.set(4, Rotation.identity()), RangeError, /index 4 is outside \[-4, 3\]/],
    [() => rs.set(0, [1, 0, 0, 0]), TypeError, /rotation must be a Rotation/],
    [() => rs.angleTo(RotationArray.identity(2)), TypeError, /this|other/],
    [() => rs.equals(rs, -1), RangeError, /tolerance must be a number >= 0, got -1/],
  ];
  for (const [call, type, message] of cases) assert.throws(call, (e) => e instanceof type && message.test(e.message), String(message));
});
