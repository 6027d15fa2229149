// The facade's argument checks (src/js/validate.mjs): how a value is shown in
// a message, which shapes pass, and where each check's boundary lies.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { check, describe, parseSequence, readOptions } from '../../src/js/validate.mjs';

const { Rotation } = await init();

test('describe shows any value safely and briefly', () => {
  assert.equal(describe('a"b'), '"a\\"b"');
  assert.equal(describe(5n), '5n');
  assert.equal(describe(() => 1), 'a function');
  assert.equal(describe(Symbol('s')), 'Symbol(s)');
  assert.equal(describe(undefined), 'undefined');
  assert.equal(describe(null), 'null');
  assert.equal(describe(NaN), 'NaN');
  assert.equal(describe(-0), '0');
  assert.equal(describe([1, [2, 'x'], undefined]), '[1, [2, "x"], undefined]');
  assert.equal(describe(Float64Array.of(1.5, -Infinity)), '[1.5, -Infinity]');
  assert.equal(describe({ a: 1 }), '{"a": 1}');
  const loop = {};
  loop.self = loop;
  assert.equal(describe(loop), '{"self": {"self": {"self": {...}}}}'); // a cycle: depth-bounded, no throw
  // At most 120 characters: longer texts end in "...".
  const exactly = 'x'.repeat(118); // 120 with its quotes
  assert.equal(describe(exactly), `"${exactly}"`);
  assert.equal(describe(`${exactly}y`), `"${exactly.slice(0, 116)}...`);
  assert.equal(describe(`${exactly}y`).length, 120);
});

test('vectors: arrays and typed arrays of the right length, never a DataView or array-like object', () => {
  assert.deepEqual(Rotation.fromQuaternion(Float64Array.of(2, 0, 0, 0)).toQuaternion(), [1, 0, 0, 0]);
  assert.deepEqual(Rotation.fromQuaternion(Int8Array.of(0, 0, 0, -3)).toQuaternion(), [0, 0, 0, 1]);
  assert.throws(() => Rotation.fromQuaternion(new DataView(new ArrayBuffer(32))), { name: 'TypeError', message: 'Rotation.fromQuaternion: q must be an array of 4 numbers, got a DataView of 32 bytes' });
  assert.throws(() => Rotation.fromQuaternion({ length: 4, 0: 1, 1: 0, 2: 0, 3: 0 }), /q must be an array of 4 numbers, got \{"0": 1/);
  assert.throws(() => Rotation.fromQuaternion([1, 0, 0, 0, 0]), /q must be an array of 4 numbers, got \[1, 0, 0, 0, 0\]/);
  assert.throws(() => Rotation.fromQuaternion([1, 0, 0, -Infinity]), /q\[3\] must be a finite number, got -Infinity in \[1, 0, 0, -Infinity\]/);
  // Matrices: 9 numbers (any array-like) or three rows of 3.
  assert.deepEqual(Rotation.fromMatrix(Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1)).toQuaternion(), [1, 0, 0, 0]);
  assert.deepEqual(Rotation.fromMatrix([Float64Array.of(1, 0, 0), [0, 1, 0], [0, 0, 1]]).toQuaternion(), [1, 0, 0, 0]);
  assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]]), /m must be a 3x3 array of rows or 9 numbers in row-major order/);
  assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], 'abc']), /m must be a 3x3 array/);
  assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1, 0]]), /m\[2\] must be a row of 3 numbers, got \[0, 0, 1, 0\]/);
  assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, '1', 0], [0, 0, 1]]), /m\[1\]\[1\] must be a number, got "1"/);
  assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -Infinity]]), /m\[2\]\[2\] must be a finite number, got -Infinity in \[1, 0, 0, 0, 1, 0, 0, 0, -Infinity\]/);
});

test('scalars, non-negative numbers and integers: where each check draws its line', () => {
  assert.equal(check.scalar('f', 'x', -0), -0);
  assert.throws(() => check.scalar('f', 'x', Infinity), /f: x must be finite, got Infinity/);
  assert.throws(() => check.scalar('f', 'x', 1n), /f: x must be a number, got 1n/);
  assert.equal(check.nonNegative('f', 'x', 0), 0);
  assert.equal(check.nonNegative('f', 'x', Number.MAX_VALUE), Number.MAX_VALUE);
  for (const bad of [-Number.MIN_VALUE, Infinity, NaN]) {
    assert.throws(() => check.nonNegative('f', 'x', bad), new RegExp(`f: x must be a finite number >= 0, got ${bad}`), String(bad));
  }
  assert.throws(() => check.nonNegative('f', 'x', '1'), /f: x must be a number, got "1"/);
  assert.equal(check.integer('f', 'n', 3, 3, 5), 3);
  assert.equal(check.integer('f', 'n', 5, 3, 5), 5);
  assert.throws(() => check.integer('f', 'n', 2, 3, 5), /f: n must be an integer from 3 to 5, got 2/);
  assert.throws(() => check.integer('f', 'n', 6, 3, 5), /got 6/);
  assert.throws(() => check.integer('f', 'n', 4.5, 3, 5), /got 4\.5/);
  assert.throws(() => check.integer('f', 'n', '4', 3, 5), TypeError);
});

test('weights: one per item, finite, >= 0, not all zero', () => {
  assert.deepEqual([...check.weights('f', 'w', [0, 1e-320], 2, 'item')], [0, 1e-320]); // read once into a copy
  assert.throws(() => check.weights('f', 'w', [1], 2, 'item'), /f: w must be an array of 2 numbers, one per item, got \[1\] \(1 numbers\)$/);
  assert.throws(() => check.weights('f', 'w', 'ab', 2, 'item'), /one per item, got "ab"$/);
  assert.throws(() => check.weights('f', 'w', [1, -0.5], 2, 'item'), /f: w\[1\] must be >= 0, got -0\.5 in \[1, -0\.5\]/);
  assert.throws(() => check.weights('f', 'w', [0, -0], 2, 'item'), /f: w are all zero, so nothing is weighed: \[0, 0\]/);
  assert.throws(() => check.vectors('f', 'a', []), /f: a is empty; at least one vector is needed/);
  assert.throws(() => check.vectors('f', 'a', [[1, 2, 3], [1, 2]]), /f: a\[1\] must be an array of 3 numbers/);
});

test('options: defaults when absent, unknown or mistyped keys refused, undefined values ignored', () => {
  const defaults = Object.freeze({ degrees: false, tolerance: 1e-6 });
  assert.equal(readOptions('f', undefined, defaults), defaults);
  assert.equal(readOptions('f', null, defaults), defaults);
  assert.deepEqual(readOptions('f', { degrees: undefined, tolerance: 0 }, defaults), { degrees: false, tolerance: 0 });
  assert.throws(() => readOptions('f', [], defaults), /f: options must be an object, got \[\]/);
  assert.throws(() => readOptions('f', 'degrees', defaults), /f: options must be an object, got "degrees"/);
  assert.throws(() => readOptions('f', { degree: true }, defaults), /f: unknown option "degree" \(known: degrees, tolerance\)/);
  assert.throws(() => readOptions('f', { tolerance: '1' }, defaults), /f: options\.tolerance must be a number, got "1"/);
});

test('Euler sequences: SciPy\'s rule', () => {
  assert.deepEqual(parseSequence('f', 'xyz'), { axes: [0, 1, 2], intrinsic: false, count: 3 });
  assert.deepEqual(parseSequence('f', 'ZYX'), { axes: [2, 1, 0], intrinsic: true, count: 3 });
  assert.deepEqual(parseSequence('f', 'yzy'), { axes: [1, 2, 1], intrinsic: false, count: 3 }); // proper Euler: the first axis again, not in a row
  assert.throws(() => parseSequence('f', 'xy'), /f: seq must be 3 letters of x, y, z, got "xy"/);
  // fromEuler's short sequences: completed to three axes whose added angles are 0.
  assert.deepEqual(parseSequence('f', 'zx', true), { axes: [2, 0, 2], intrinsic: false, count: 2 });
  assert.deepEqual(parseSequence('f', 'Y', true), { axes: [1, 2, 1], intrinsic: true, count: 1 });
  assert.throws(() => parseSequence('f', 'xyzx', true), /f: seq must be 1 to 3 letters of x, y, z, got "xyzx"/);
  assert.throws(() => parseSequence('f', 'xyzx'), /got "xyzx"/);
  assert.throws(() => parseSequence('f', 'xyy'), /f: seq "xyy" repeats an axis in consecutive positions/);
  assert.throws(() => parseSequence('f', 'XXY'), /repeats an axis/);
  assert.throws(() => parseSequence('f', 'Xyz'), /f: seq "Xyz" mixes cases/);
  assert.throws(() => parseSequence('f', ['x', 'y', 'z']), /f: seq must be a string of 3 axis letters such as 'ZYX' or 'xyz', got \["x", "y", "z"\]/);
});
