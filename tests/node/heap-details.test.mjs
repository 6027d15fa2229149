// HeapArray, views on WASM memory and convert() beyond heap.test.mjs, from
// the mutation run of rotation_array.mjs: look-alike handles, inputs that are
// no array at all, kinds that are no string, out and options in each other's
// place, ranges of WASM memory that touch or overlap, and the batch
// Davenport and Euler-family defaults. Values by hand: a quarter turn about
// z is q = [sqrt 1/2, 0, 0, sqrt 1/2], R = [0 -1 0; 1 0 0; 0 0 1], Euler or
// Davenport angles about x, y, z (extrinsic) [0, 0, pi/2], MRP
// [0, 0, tan(pi/8)].
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';

const { RotationArray, memory, convert } = await init();
const H = Math.SQRT1_2;
const QZ = [H, 0, 0, H];
const RZ = [0, -1, 0, 1, 0, 0, 0, 0, 1];
const E = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

function throwsWith(call, Class, pattern) {
  assert.throws(call, (e) => e instanceof Class && pattern.test(e.message), `${Class.name} ${pattern}`);
}
function near(actual, expected, tolerance, label) {
  assert.equal(actual.length, expected.length, `${label}: length`);
  for (let k = 0; k < expected.length; ++k) {
    assert.ok(Math.abs(actual[k] - expected[k]) <= tolerance, `${label}: [${k}] is ${actual[k]}, expected ${expected[k]}`);
  }
}

test('a freed HeapArray says so in its text', () => {
  const h = memory.alloc(3);
  assert.equal(String(h), 'HeapArray(length=3)');
  h.free();
  assert.equal(String(h), 'HeapArray(length=3, freed)');
});

test('a look-alike with array and free is a foreign handle; with only one of them, or no object at all, it is a wrong input', () => {
  const q = 'RotationArray.fromQuaternions: q';
  const wrong = `${q} must be a Float64Array, a HeapArray (or an array of numbers) of 4 numbers per quaternion, got `;
  const escape = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  throwsWith(() => RotationArray.fromQuaternions({ array: new Float64Array(4), free() {} }), TypeError,
    /^RotationArray\.fromQuaternions: q is not a HeapArray of this rotcalc module, got \{"array": \[0, 0, 0, 0\], "free": a function\}$/);
  throwsWith(() => RotationArray.fromQuaternions({ array: new Float64Array(4) }), TypeError, new RegExp(`^${escape(wrong)}\\{"array"`));
  throwsWith(() => RotationArray.fromQuaternions({ free() {} }), TypeError, new RegExp(`^${escape(wrong)}\\{"free"`));
  throwsWith(() => RotationArray.fromQuaternions(null), TypeError, new RegExp(`^${escape(wrong)}null$`));
  throwsWith(() => RotationArray.fromQuaternions(5), TypeError, new RegExp(`^${escape(wrong)}5$`));
  throwsWith(() => convert('quaternion', [1, 0, 0, 0], 'matrix', { array: new Float64Array(9), free() {} }), TypeError,
    /^convert: out is not a HeapArray of this rotcalc module, got \{"array": \[0, 0, 0, 0, 0, 0, 0, 0, 0\], "free": a function\}$/);
});

test('convert: a kind that is no string is refused by name, even when its text is a kind', () => {
  const kinds = "'quaternion', 'matrix', 'angleAxis', 'rotationVector', 'mrp', 'rodrigues' or 'euler:SEQ' \\(such as 'euler:ZYX'\\)";
  throwsWith(() => convert(5, [1, 0, 0, 0], 'matrix'), TypeError, new RegExp(`^convert: from must be one of ${kinds}, got 5$`));
  throwsWith(() => convert({ toString: () => 'quaternion' }, [1, 0, 0, 0], 'matrix'), TypeError, /^convert: from must be one of .* got \{"toString": a function\}$/);
  throwsWith(() => convert('quaternion', [1, 0, 0, 0], { toString: () => 'euler:ZYX' }), TypeError, /^convert: to must be one of .* got \{"toString": a function\}$/);
  throwsWith(() => convert('quaternion', [1, 0, 0, 0], 'bogus'), TypeError, new RegExp(`^convert: to must be one of ${kinds}, got "bogus"$`));
});

test('convert: out is filled and returned; options only take the place of out when they are a plain object', () => {
  const out = new Float64Array(9);
  assert.equal(convert('quaternion', QZ, 'matrix', out), out);
  assert.deepEqual(Array.from(out), RZ);
  const h = memory.alloc(9);
  assert.equal(convert('quaternion', QZ, 'matrix', h), h); // a plain input into a HeapArray
  assert.deepEqual(Array.from(h.array), RZ);
  const back = new Float64Array(4);
  convert('matrix', h, 'quaternion', back); // a HeapArray into a Float64Array
  near(back, QZ, 4e-16, 'matrix -> quaternion');
  h.free();
  // In the place of out: degrees read from the options.
  near(convert('quaternion', QZ, 'euler:ZYX', { degrees: true }), [90, 0, 0], 1e-13, 'options as the fourth argument');
  // Both given: the fourth is out, and a plain object is no out.
  throwsWith(() => convert('quaternion', QZ, 'matrix', { degrees: true }, { degrees: false }), TypeError,
    /^convert: out must be a Float64Array or a HeapArray of length 9 \(9 per rotation\), got \{"degrees": true\}$/);
  throwsWith(() => convert('quaternion', QZ, 'matrix', null), TypeError, /^convert: out must be a Float64Array or a HeapArray of length 9 \(9 per rotation\), got null$/);
  throwsWith(() => convert('quaternion', QZ, 'matrix', 'x'), TypeError, /^convert: options must be an object, got "x"$/);
  throwsWith(() => convert('quaternion', [...QZ, ...QZ], 'rotationVector', new Float64Array(3)), TypeError,
    /^convert: out must be a Float64Array or a HeapArray of length 6 \(3 per rotation\), got length 3$/);
  throwsWith(() => convert('matrix', [1, 0, 0, 0, 1, 0, 0, 0, 1.001], 'quaternion'), RangeError,
    /^convert: matrix 0 \(input\[0\.\.8\]\) is not a rotation matrix: \|\|R\^T R - I\|\|_F = 0\.002001 exceeds the tolerance 0\.000001 \(det R = 1\.001\); pass \{ orthonormalize: true \} for the nearest rotation: \[1, 0, 0, 0, 1, 0, 0, 0, 1\.001\]$/);
});

test('views on WASM memory: ranges that touch are fine, ranges that overlap are refused, the same place and width is in place', () => {
  const h = memory.alloc(40);
  const a = h.array;
  a.set(QZ, 0);
  // out just after the input, and just before it.
  assert.deepEqual(Array.from(convert('quaternion', a.subarray(0, 4), 'matrix', a.subarray(4, 13))), RZ);
  a.set(QZ, 9);
  assert.deepEqual(Array.from(convert('quaternion', a.subarray(9, 13), 'matrix', a.subarray(0, 9))), RZ);
  // One double in common.
  a.set(QZ, 0);
  throwsWith(() => convert('quaternion', a.subarray(0, 4), 'matrix', a.subarray(3, 12)), TypeError,
    /^convert: out overlaps the input in WASM memory \(in place, out may only be the input itself\)$/);
  throwsWith(() => convert('matrix', a.subarray(4, 13), 'quaternion', a.subarray(12, 16)), TypeError, /^convert: out overlaps the input/);
  // The same width, shifted by one double: overlapping, not in place.
  a.set([0, 0, Math.PI / 2], 20);
  throwsWith(() => convert('rotationVector', a.subarray(20, 23), 'mrp', a.subarray(21, 24)), TypeError, /^convert: out overlaps the input/);
  // In place: a rotation vector turned into its MRP where it stands.
  a.set([0, 0, Math.PI / 2], 20);
  const v = a.subarray(20, 23);
  assert.equal(convert('rotationVector', v, 'mrp', v), v);
  near(Array.from(a.subarray(20, 23)), [0, 0, Math.tan(Math.PI / 8)], 4e-16, 'MRP in place');
  // A view as input where the values are copied out first (one-axis Euler) and where an element is named.
  a.set([0, Math.PI / 2], 24);
  near(RotationArray.fromEuler('z', a.subarray(24, 26)).toQuaternions(), [1, 0, 0, 0, ...QZ], 4e-16, 'fromEuler z from a view');
  a.set([1, 2, 3, 4, NaN, 6], 30);
  throwsWith(() => RotationArray.fromDavenport(E, 'extrinsic', a.subarray(30, 36)), RangeError,
    /^RotationArray\.fromDavenport: angle triple 1 \(angles\[3\.\.5\]\): angles\[4\] must be a finite number, got NaN in \[4, NaN, 6\]$/);
  h.free();
});

test('toDavenport and eulerFamily read radians unless degrees are asked for', () => {
  const rs = RotationArray.fromRotationVectors([0, 0, Math.PI / 2]);
  near(rs.toDavenport(E, 'extrinsic'), [0, 0, Math.PI / 2], 1e-15, 'toDavenport, no options');
  const out = new Float64Array(3);
  assert.equal(rs.toDavenport(E, 'extrinsic', out), out);
  near(out, [0, 0, Math.PI / 2], 1e-15, 'toDavenport into out');
  near(rs.toDavenport(E, 'extrinsic', { degrees: true }), [0, 0, 90], 1e-13, 'toDavenport in degrees');
  throwsWith(() => rs.toDavenport(E, 'extrinsic', new Float64Array(4)), TypeError,
    /^RotationArray\.toDavenport: out must be a Float64Array or a HeapArray of length 3 \(3 per rotation\), got length 4$/);
  // ZYX of a pure yaw: no gimbal lock, the value is the yaw.
  const f = rs.eulerFamily('ZYX');
  assert.equal(f.gimbalLock[0], 0);
  near(f.value, [Math.PI / 2], 1e-15, 'eulerFamily value, no options');
  near(rs.eulerFamily('ZYX', { degrees: true }).value, [90], 1e-13, 'eulerFamily value in degrees');
});

test('RotationArray.changeBasis names itself in its errors', () => {
  const rs = RotationArray.fromRotationVectors([0, 0, Math.PI / 2]);
  throwsWith(() => rs.changeBasis('ros', 'mars'), RangeError, /^RotationArray\.changeBasis: to is not a known coordinate convention: "mars" \(known: /);
  throwsWith(() => rs.changeBasis('ros'), TypeError, /^RotationArray\.changeBasis: pass \(from, to\), two coordinate conventions, or \(\{ world: \[from, to\], body: \[from, to\] \}\), got 1 argument$/);
});
