// createGroup and reduce beyond groups.test.mjs, from the mutation run of
// groups.mjs: results longer than one core call (createGroup hands out
// 16384 elements a call, reduce takes 10922 rotations a call), the axis
// letters, and the errors. Values by hand: element k of C_n about z is the
// turn 2 pi k / n about z; C4 on the left takes a turn about z to the
// nearest multiple of 90 degrees.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';

const { Rotation, RotationArray } = await init();
const DEG = Math.PI / 180;

/** q and -q are the same rotation: compare up to sign. */
function sameRotation(actual, expected, tolerance, label) {
  const s = Math.sign(actual[0] * expected[0] + actual[1] * expected[1] + actual[2] * expected[2] + actual[3] * expected[3]) || 1;
  for (let k = 0; k < 4; ++k) {
    assert.ok(Math.abs(s * actual[k] - expected[k]) <= tolerance, `${label}: [${k}] is ${s * actual[k]}, expected ${expected[k]}`);
  }
}

function throwsWith(call, Class, pattern) {
  assert.throws(call, (e) => e instanceof Class && pattern.test(e.message), `${Class.name} ${pattern}`);
}

test('C20000 (two core calls): element k is the turn 2 pi k / 20000 about z, also past the first call', () => {
  const n = 20000;
  const g = Rotation.createGroup(`C${n}`);
  assert.ok(g instanceof RotationArray);
  assert.equal(g.length, n);
  const q = g.toQuaternions();
  for (const k of [0, 1, 16383, 16384, 16385, 19999]) {
    sameRotation(q.subarray(4 * k, 4 * k + 4), [Math.cos(Math.PI * k / n), 0, 0, Math.sin(Math.PI * k / n)], 1e-15, `element ${k}`);
  }
  // D20000 has the 20000 turns about z, then 20000 half turns about axes in the xy plane.
  const d = Rotation.createGroup(`D${n}`);
  assert.equal(d.length, 2 * n);
  const dq = d.toQuaternions();
  for (const k of [16384, 19999]) sameRotation(dq.subarray(4 * k, 4 * k + 4), Array.from(q.subarray(4 * k, 4 * k + 4)), 1e-15, `D: element ${k}`);
  for (const k of [n, n + 16383, 2 * n - 1]) {
    assert.ok(Math.abs(dq[4 * k]) < 1e-15 && Math.abs(dq[4 * k + 3]) < 1e-15, `D: element ${k} is a half turn about an axis in the xy plane`);
  }
});

test('the main axis: X, Y, Z in either case', () => {
  const H = Math.SQRT1_2;
  for (const [axis, expected] of [['x', [H, H, 0, 0]], ['X', [H, H, 0, 0]], ['y', [H, 0, H, 0]], ['Y', [H, 0, H, 0]], ['z', [H, 0, 0, H]], ['Z', [H, 0, 0, H]]]) {
    const q = Rotation.createGroup('C4', axis).toQuaternions();
    sameRotation(q.subarray(4, 8), expected, 1e-16, `C4 about ${axis}: element 1`);
  }
  const q = Rotation.createGroup('C4').toQuaternions();
  sameRotation(q.subarray(4, 8), [H, 0, 0, H], 1e-16, 'C4 about the default axis (Z)');
});

test('reduce of 12000 rotations (two core calls): each taken to within 45 degrees, with its index', () => {
  const n = 12000;
  // 100 degrees about z up to 10999, then 200 degrees: C4 (0, 90, 180, 270 degrees) takes
  // 100 to 10 by its 270-degree element (index 3) and 200 to 20 by its half turn (index 2).
  const rv = new Float64Array(3 * n);
  for (let i = 0; i < n; ++i) rv[3 * i + 2] = (i < 11000 ? 100 : 200) * DEG;
  const { rotation, left, right } = RotationArray.fromRotationVectors(rv).reduce({ left: Rotation.createGroup('C4') });
  assert.equal(right, null);
  assert.ok(left instanceof Uint32Array);
  assert.equal(left.length, n);
  const v = rotation.toRotationVectors();
  for (const i of [0, 10921, 10922, 10999, 11000, 11999]) {
    const degrees = i < 11000 ? 10 : 20;
    assert.equal(left[i], i < 11000 ? 3 : 2, `left[${i}]`);
    assert.ok(Math.abs(v[3 * i]) < 1e-15 && Math.abs(v[3 * i + 1]) < 1e-15, `rotation ${i}: about z`);
    assert.ok(Math.abs(v[3 * i + 2] - degrees * DEG) < 1e-15, `rotation ${i}: ${v[3 * i + 2] / DEG} degrees, expected ${degrees}`);
  }
  // The right side alone, C2 (0 and 180 degrees): 100 degrees about z times 180 on the
  // right is 280, i.e. -80, and 200 is 380, i.e. 20 (both the half turn, index 1).
  const r = RotationArray.fromRotationVectors(rv.subarray(0, 3 * 11001)).reduce({ right: Rotation.createGroup('C2') });
  assert.equal(r.left, null);
  assert.ok(r.right instanceof Uint32Array);
  for (const i of [0, 10922, 11000]) {
    assert.equal(r.right[i], 1, `right[${i}]`);
    const z = r.rotation.toRotationVectors()[3 * i + 2] / DEG;
    assert.ok(Math.abs(z - (i < 11000 ? -80 : 20)) < 1e-13, `rotation ${i}: ${z} degrees`);
  }
});

test('errors name the argument and the value', () => {
  throwsWith(() => Rotation.createGroup('I', 'xy'), RangeError, /^Rotation\.createGroup: axis must be one of 'X', 'Y', 'Z' \(or lower case\), got "xy"$/);
  throwsWith(() => Rotation.createGroup('I', ''), RangeError, /axis must be one of .* got ""$/);
  throwsWith(() => Rotation.createGroup('D0'), RangeError, /^Rotation\.createGroup: the order n of "D0" must be from 1 to 1000000, got 0$/);
  throwsWith(() => Rotation.createGroup(' C4'), RangeError, /group must be 'I' .* got " C4"$/);
  throwsWith(() => Rotation.createGroup('C4 '), RangeError, /got "C4 "$/);
  throwsWith(() => Rotation.createGroup('IO'), RangeError, /got "IO"$/);
  throwsWith(() => Rotation.createGroup(null), TypeError, /^Rotation\.createGroup: group must be a string: 'I', 'O', 'T', 'Cn' or 'Dn' \(n >= 1\), got null$/);
  assert.equal(Rotation.createGroup('C1000000').length, 1000000);
  assert.equal(Rotation.createGroup('D1').length, 2);
  const p = Rotation.fromAngleAxis(1, [0, 0, 1]);
  throwsWith(() => p.reduce(null), TypeError, /^Rotation\.reduce: options must be an object \{ left, right \}, got null$/);
  throwsWith(() => p.reduce([]), TypeError, /options must be an object/);
  throwsWith(() => p.reduce({ left: Rotation.createGroup('O'), right: 'O' }), TypeError, /^Rotation\.reduce: options\.right must be a RotationArray \(a group, e\.g\. Rotation\.createGroup\('O'\)\) or a Rotation, got "O"$/);
  throwsWith(() => p.reduce({ left: RotationArray.identity(0) }), RangeError, /^Rotation\.reduce: options\.left is an empty RotationArray: it has no rotation to choose$/);
  // 4096 times 4096 pairs is the most tried; one more right rotation is too many.
  const c4096 = Rotation.createGroup('C4096');
  const c4097 = Rotation.createGroup('C4097');
  const most = p.reduce({ left: c4096, right: c4096 }).rotation;
  assert.ok(most.magnitude() <= Math.PI / 4096 + 1e-15, `${most.magnitude()}`);
  throwsWith(() => p.reduce({ left: c4096, right: c4097 }), RangeError, /^Rotation\.reduce: 4096 left times 4097 right rotations are 16781312 pairs to try for each rotation; at most 16777216 are tried$/);
});
