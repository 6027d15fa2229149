// RotationArray and convert() details that the mutation run of
// rotation_array.mjs found unchecked: argument forms (typed-array indices,
// options in out's place, a negative index for set), the default tolerance
// of equals pinned on both sides, and the messages of per-element t,
// broadcast vectors and freed or foreign operands. Expected values are by
// hand: quarter and half turns about the axes, cos and sin of half angles.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';

const { Rotation, RotationArray, convert, memory } = await init();
const H = Math.SQRT1_2;

function throwsWith(fn, Class, pattern) {
  assert.throws(fn, (e) => e instanceof Class && pattern.test(e.message), `expected ${Class.name} matching ${pattern}`);
}
/** Rounded to 12 digits, -0 as 0: for quaternions known by hand. */
const round = (a) => Array.from(a, (x) => Math.round(x * 1e12) / 1e12 + 0);

// A quarter turn about z and a half turn about x, by hand: [w, x, y, z].
const QZ = [H, 0, 0, H];
const HX = [0, 1, 0, 0];

test('take accepts a typed array of indices, negative from the end; anything else is a TypeError naming it', () => {
  const rs = RotationArray.fromQuaternions([...QZ, ...HX]);
  assert.deepEqual(round(rs.take(Int32Array.of(1, -2)).toQuaternions()), round([...HX, ...QZ]));
  throwsWith(() => rs.take('0'), TypeError, /RotationArray\.take: indices must be an array of integers, got "0"/);
  throwsWith(() => rs.take(1), TypeError, /indices must be an array of integers, got 1/);
});

test('set with a negative index replaces from the end; slice clamps and counts from the end', () => {
  const rs = RotationArray.fromQuaternions([...QZ, ...HX]);
  assert.deepEqual(round(rs.set(-1, Rotation.identity()).toQuaternions()), round([...QZ, 1, 0, 0, 0]));
  assert.deepEqual(round(rs.set(-2, Rotation.identity()).toQuaternions()), round([1, 0, 0, 0, ...HX]));
  assert.deepEqual(round(rs.slice(-1).toQuaternions()), round(HX));
  assert.deepEqual(round(rs.slice(1).toQuaternions()), round(HX));
  assert.deepEqual(round(rs.slice(0, -1).toQuaternions()), round(QZ));
  assert.deepEqual(round(rs.slice(-5, 9).toQuaternions()), round([...QZ, ...HX]));
  assert.equal(rs.slice(2).length, 0);
  throwsWith(() => rs.slice(0, 1.5), TypeError, /RotationArray\.slice: end must be an integer, got 1\.5/);
});

test('equals: the default tolerance is 1e-12 rad, pinned on both sides; a bad tolerance is named', () => {
  const I = Rotation.identity();
  // About z by 5e-13 and 2e-12 rad: the angle to the identity is that angle
  // (to a few ulps), inside and outside the default 1e-12.
  const rs = RotationArray.fromRotationVectors([0, 0, 5e-13, 0, 0, 2e-12]);
  assert.deepEqual(Array.from(rs.equals(I)), [1, 0]);
  assert.deepEqual(Array.from(rs.equals(I, 3e-12)), [1, 1]);
  assert.deepEqual(Array.from(rs.equals(I, 0)), [0, 0]);
  for (const bad of [NaN, '1', -1e-300]) {
    throwsWith(() => rs.equals(I, bad), RangeError, /RotationArray\.equals: tolerance must be a number >= 0, got/);
  }
});

test('per-element t and broadcast vectors: a non-finite entry is named by its index', () => {
  const rs = RotationArray.fromQuaternions([...QZ, ...HX]);
  throwsWith(() => rs.power([1, NaN]), RangeError, /RotationArray\.power: t\[1\] must be a finite number, got NaN/);
  throwsWith(() => rs.power(Infinity), RangeError, /RotationArray\.power: t must be a finite number, got Infinity/);
  throwsWith(() => rs.slerp(rs, [0, Infinity]), RangeError, /RotationArray\.slerp: t\[1\] must be a finite number, got Infinity/);
  throwsWith(() => rs.apply([1, NaN, 0]), RangeError, /RotationArray\.apply: vectors\[1\] must be a finite number, got NaN in \[1, NaN, 0\]/);
  throwsWith(() => rs.apply([Infinity, 0, 0]), RangeError, /^RotationArray\.apply: vectors\[0\] must be a finite number, got Infinity in \[Infinity, 0, 0\]$/);
  // One vector to both: x by a quarter turn about z is y, by a half turn about x is x.
  assert.deepEqual(round(rs.apply([1, 0, 0])), [0, 1, 0, 1, 0, 0]);
});

test('toString, concat and fromRotations: freed, foreign and mistyped operands are named', () => {
  const one = RotationArray.fromQuaternions(QZ);
  assert.equal(String(one), 'RotationArray(length=1)');
  one.free();
  assert.equal(String(one), 'RotationArray(length=1, freed)');
  throwsWith(() => RotationArray.concat([one]), TypeError, /RotationArray\.concat: list\[0\] is a RotationArray that was freed/);
  throwsWith(() => RotationArray.fromRotations('x'), TypeError, /RotationArray\.fromRotations: rotations must be an array of Rotation values, got "x"/);
  throwsWith(() => RotationArray.fromRotations([Rotation.identity(), 3]), TypeError, /RotationArray\.fromRotations: rotations\[1\] must be a Rotation, got 3/);
  assert.deepEqual(round(RotationArray.concat([]).toQuaternions()), []);
});

test('inputs: other numeric typed arrays are converted; a DataView is refused', () => {
  // [2, 0, 0, 0] as integers is the identity once normalised.
  assert.deepEqual(Array.from(RotationArray.fromQuaternions(Int32Array.of(2, 0, 0, 0)).toQuaternions()), [1, 0, 0, 0]);
  assert.deepEqual(round(RotationArray.fromRotationVectors(Float32Array.of(0, 0, 0)).toQuaternions()), [1, 0, 0, 0]);
  throwsWith(() => RotationArray.fromQuaternions(new DataView(new ArrayBuffer(32))), TypeError,
    /RotationArray\.fromQuaternions: q must be a Float64Array, a HeapArray \(or an array of numbers\) of 4 numbers per quaternion/);
});

test('convert: options in the place of out; its result is what the options ask', () => {
  // A quarter turn about z as a rotation vector, to [x, y, z, w]: [0, 0, sin 45deg, cos 45deg].
  assert.deepEqual(round(convert('rotationVector', [0, 0, Math.PI / 2], 'quaternion', { scalarFirst: false })), round([0, 0, H, H]));
  assert.deepEqual(round(convert('rotationVector', [0, 0, 90], 'quaternion', { degrees: true })), round(QZ));
  assert.deepEqual(round(convert('rotationVector', [0, 0, 90], 'quaternion', undefined, { degrees: true })), round(QZ));
});

test('messages name the method, the argument and the layout: out of the wrong length, input of the wrong width', () => {
  const rs = RotationArray.fromQuaternions([...QZ, ...HX]);
  const outs = {
    'RotationArray.toQuaternions': [(o) => rs.toQuaternions(o), 8, '4 per rotation'],
    'RotationArray.toMatrices': [(o) => rs.toMatrices(o), 18, '9 per rotation'],
    'RotationArray.toRotationVectors': [(o) => rs.toRotationVectors(o), 6, '3 per rotation'],
    'RotationArray.toEuler': [(o) => rs.toEuler('ZYX', o), 6, '3 per rotation'],
    'RotationArray.toAngleAxis': [(o) => rs.toAngleAxis(o), 8, '4 per rotation'],
    'RotationArray.toMRP': [(o) => rs.toMRP(o), 6, '3 per rotation'],
    'RotationArray.toRodrigues': [(o) => rs.toRodrigues(o), 6, '3 per rotation'],
    'RotationArray.magnitudes': [(o) => rs.magnitudes(o), 2, '1 per rotation'],
    'RotationArray.apply': [(o) => rs.apply([1, 0, 0], o), 6, '3 per result vector'],
  };
  for (const [where, [call, length, what]] of Object.entries(outs)) {
    assert.throws(() => call(new Float64Array(length + 1)), (e) => e instanceof TypeError &&
      e.message === `${where}: out must be a Float64Array or a HeapArray of length ${length} (${what}), got length ${length + 1}`, where);
  }
  const inputs = {
    'RotationArray.fromQuaternions': [(x) => RotationArray.fromQuaternions(x), 'q', 4, 'quaternion'],
    'RotationArray.fromMatrices': [(x) => RotationArray.fromMatrices(x), 'm', 9, 'matrix'],
    'RotationArray.fromRotationVectors': [(x) => RotationArray.fromRotationVectors(x), 'e', 3, 'rotation vector'],
    'RotationArray.fromEuler': [(x) => RotationArray.fromEuler('ZYX', x), 'angles', 3, 'angle triple'],
    'RotationArray.fromAngleAxis': [(x) => RotationArray.fromAngleAxis(x), 'angleAxis', 4, 'angle-axis'],
    'RotationArray.fromMRP': [(x) => RotationArray.fromMRP(x), 'p', 3, 'MRP vector'],
    'RotationArray.fromRodrigues': [(x) => RotationArray.fromRodrigues(x), 'g', 3, 'Rodrigues vector'],
    'RotationArray.apply': [(x) => rs.apply(x), 'vectors', 3, 'vector'],
  };
  for (const [where, [call, name, width, what]] of Object.entries(inputs)) {
    assert.throws(() => call(new Float64Array(width + 1)), (e) => e instanceof TypeError &&
      e.message === `${where}: ${name} must hold ${width} numbers per ${what}; its length ${width + 1} is not a multiple of ${width}`, where);
  }
  // One-axis and two-axis sequences read one or two angles per rotation.
  assert.throws(() => RotationArray.fromEuler('ZY', [1, 2, 3]), (e) => e instanceof TypeError &&
    e.message === 'RotationArray.fromEuler: angles must hold 2 numbers per angle pair; its length 3 is not a multiple of 2');
  assert.throws(() => RotationArray.fromEuler('x', ['1']), (e) => e instanceof TypeError &&
    e.message.startsWith('RotationArray.fromEuler: angles[0] must be a number, got "1"'));
  // z then y by 90 degrees (intrinsic): the missing third angle is 0, as for 'ZYX' with [90, 90, 0].
  assert.deepEqual(round(RotationArray.fromEuler('ZY', [90, 90, 10, 0], { degrees: true }).toQuaternions()),
    round([...Rotation.fromEuler('ZYX', [90, 90, 0], { degrees: true }).toQuaternion(), ...Rotation.fromEuler('ZYX', [10, 0, 0], { degrees: true }).toQuaternion()]));
  assert.deepEqual(round(RotationArray.fromEuler('y', [180, 90], { degrees: true }).toQuaternions()), round([0, 0, 1, 0, H, 0, H, 0]));
});

test('every method on a freed array, and freed or foreign operands, name the method', () => {
  const live = RotationArray.fromQuaternions(QZ);
  const gone = RotationArray.fromQuaternions(QZ);
  gone.free();
  const uses = {
    'RotationArray.at': () => gone.at(0),
    'RotationArray.toQuaternions': () => gone.toQuaternions(),
    'RotationArray.toMatrices': () => gone.toMatrices(),
    'RotationArray.toRotationVectors': () => gone.toRotationVectors(),
    'RotationArray.toEuler': () => gone.toEuler('xyz'),
    'RotationArray.toAngleAxis': () => gone.toAngleAxis(),
    'RotationArray.toMRP': () => gone.toMRP(),
    'RotationArray.toRodrigues': () => gone.toRodrigues(),
    'RotationArray.angleTo': () => gone.angleTo(live),
    'RotationArray.take': () => gone.take([0]),
    'RotationArray.power': () => gone.power(2),
    'RotationArray.magnitudes': () => gone.magnitudes(),
    'RotationArray.inverse': () => gone.inverse(),
    'RotationArray.multiply': () => gone.multiply(live),
    'RotationArray.apply': () => gone.apply([1, 0, 0]),
    'RotationArray.slerp': () => gone.slerp(live, 0.5),
    'RotationArray.mean': () => gone.mean(),
  };
  for (const [where, use] of Object.entries(uses)) {
    assert.throws(use, (e) => e instanceof TypeError && e.message === `${where}: this RotationArray was freed`, where);
  }
  assert.throws(() => live.angleTo(gone), (e) => e.message === 'RotationArray.angleTo: other is a RotationArray that was freed');
  assert.throws(() => live.slerp(gone, 0.5), (e) => e.message === 'RotationArray.slerp: other is a RotationArray that was freed');
  assert.throws(() => live.angleTo([1, 0, 0, 0]), (e) => e instanceof TypeError &&
    e.message === 'RotationArray.angleTo: other must be a RotationArray or a Rotation, got [1, 0, 0, 0]');
  assert.throws(() => live.slerp(QZ, 0.5), (e) => e.message.startsWith('RotationArray.slerp: other must be a RotationArray or a Rotation'));
  assert.throws(() => live.power('2'), (e) => e instanceof TypeError && e.message.startsWith('RotationArray.power: t must be a number, or one number per element'));
  assert.throws(() => live.set(0, QZ), (e) => e.message === 'RotationArray.set: rotation must be a Rotation, got [0.7071067811865476, 0, 0, 0.7071067811865476]');
  assert.throws(() => live.set(1, Rotation.identity()), (e) => e instanceof RangeError && e.message === 'RotationArray.at: index 1 is outside [-1, 0] (length 1)');
  assert.throws(() => live.take([-2]), (e) => e instanceof RangeError && e.message === 'RotationArray.take: indices[0] = -2 is not an index of this array (length 1)');
  assert.throws(() => gone.free(), (e) => e.message === 'RotationArray.free: this RotationArray was already freed');
  assert.equal(gone.freed, true);
  assert.equal(live.freed, false);
});

test('lengths that do not fit name each operand, for angleTo and power too', () => {
  const two = RotationArray.fromQuaternions([...QZ, ...HX]);
  const three = RotationArray.identity(3);
  assert.throws(() => two.angleTo(three), (e) => e instanceof TypeError &&
    e.message === 'RotationArray.angleTo: lengths do not match (this has 2, other has 3); they must be equal, or 1 for one used with every element');
  assert.throws(() => two.power([1, 2, 3]), (e) => e instanceof TypeError &&
    e.message === 'RotationArray.power: lengths do not match (this has 2, t has 3); they must be equal, or 1 for one used with every element');
});

test('operands broadcast by value (a Rotation, one t) give the rotations derived by hand', () => {
  const rs = RotationArray.fromQuaternions([...QZ, ...HX]);
  const c8 = Math.cos(Math.PI / 8), s8 = Math.sin(Math.PI / 8);
  // (quarter about z)(quarter about z) = half about z; (half about x)(quarter about z):
  // w = 0 - (1, 0, 0).(0, 0, H) = 0, v = H (1, 0, 0) + (1, 0, 0) x (0, 0, H) = (H, -H, 0).
  assert.deepEqual(round(rs.multiply(Rotation.fromQuaternion(QZ)).toQuaternions()), round([0, 0, 0, 1, 0, H, -H, 0]));
  // Square roots: an eighth turn about z, a quarter turn about x.
  assert.deepEqual(round(rs.power(0.5).toQuaternions()), round([c8, 0, 0, s8, H, H, 0, 0]));
  // Half way from the identity to a quarter turn about z: an eighth turn, for each element.
  assert.deepEqual(round(RotationArray.identity(3).slerp(Rotation.fromQuaternion(QZ), 0.5).toQuaternions()),
    round([c8, 0, 0, s8, c8, 0, 0, s8, c8, 0, 0, s8]));
  assert.deepEqual(round(rs.angleTo(Rotation.identity())), round([Math.PI / 2, Math.PI]));
  // One rotation, one vector: the length-1 path, and its own message for a bad entry.
  const one = RotationArray.fromQuaternions(QZ);
  assert.deepEqual(round(one.apply([1, 0, 0])), [0, 1, 0]);
  assert.throws(() => one.apply([1, NaN, 0]), (e) => e instanceof RangeError &&
    e.message === 'RotationArray.apply: vector 0 (vectors[0..2]): vectors[1] must be a finite number, got NaN in [1, NaN, 0]');
  assert.deepEqual(Array.from(one.equals(one, 0)), [1]);
});

test('fromMatrices: the tolerance is a finite number >= 0; 0 accepts an exact rotation', () => {
  const I9 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  assert.deepEqual(Array.from(RotationArray.fromMatrices(I9, { tolerance: 0 }).toQuaternions()), [1, 0, 0, 0]);
  for (const bad of [Infinity, NaN, -1e-9]) {
    assert.throws(() => RotationArray.fromMatrices(I9, { tolerance: bad }), (e) => e instanceof RangeError &&
      e.message === `RotationArray.fromMatrices: options.tolerance must be a finite number >= 0, got ${bad}`, String(bad));
  }
});

test('applyInverse gives the inverse it makes back: 40 calls on 10^5 rotations leave the memory as it was', () => {
  const rs = RotationArray.identity(1e5);
  rs.applyInverse([1, 2, 3]);
  const size = memory.byteLength;
  for (let i = 0; i < 40; ++i) rs.applyInverse([1, 2, 3]);
  assert.equal(memory.byteLength, size);
  rs.free();
});

test('a constructor that fails gives its memory back: 40 failed 10^5-element builds leave the memory as it was', () => {
  const q = new Float64Array(4 * 1e5).fill(0.5);
  q.fill(0, 4 * (1e5 - 1)); // the last quaternion is zero
  const fails = () => assert.throws(() => RotationArray.fromQuaternions(q), /quaternion 99999 .*has zero length/);
  fails();
  const size = memory.byteLength;
  for (let i = 0; i < 40; ++i) fails();
  assert.equal(memory.byteLength, size);
});

test('a long plain-array convert goes chunk by chunk through the scratch buffer: other arrays are untouched', () => {
  const n = 3e5;
  const keep = RotationArray.fromQuaternions(Float64Array.from({ length: 4 * 1000 }, (_, k) => QZ[k % 4]));
  const q = Float64Array.from({ length: 4 * n }, (_, k) => (k % 4) + 1); // [1, 2, 3, 4] each
  const m = convert('quaternion', q, 'matrix');
  // R of [1, 2, 3, 4] / sqrt(30), by hand: w^2 + x^2 - y^2 - z^2 = -20, 2 (xy - wz) = 4, ...
  const R = [-20, 4, 22, 20, -10, 20, 10, 28, 4].map((x) => x / 30);
  for (const i of [0, 1, 4095, 4096, n - 1]) {
    assert.deepEqual(round(m.subarray(9 * i, 9 * i + 9)), round(R), `matrix ${i}`);
  }
  const held = keep.toQuaternions();
  for (let i = 0; i < 1000; ++i) assert.deepEqual(round(held.subarray(4 * i, 4 * i + 4)), round(QZ), `kept rotation ${i}`);
  keep.free();
});

test('out that is not a Float64Array or has length 0 is described as given', () => {
  const rs = RotationArray.fromQuaternions([...QZ, ...HX]);
  assert.throws(() => rs.toMRP([0, 0, 0, 0, 0, 0]), (e) => e instanceof TypeError &&
    e.message === 'RotationArray.toMRP: out must be a Float64Array or a HeapArray of length 6 (3 per rotation), got [0, 0, 0, 0, 0, 0]');
  assert.throws(() => rs.toMRP(new Float64Array(0)), (e) => e instanceof TypeError &&
    e.message === 'RotationArray.toMRP: out must be a Float64Array or a HeapArray of length 6 (3 per rotation), got length 0');
});

test('t per element is flat numbers; fromAngleAxis reads degrees when asked', () => {
  const rs = RotationArray.fromQuaternions([...QZ, ...HX]);
  assert.throws(() => rs.power([1, '2']), (e) => e instanceof TypeError && e.message === 'RotationArray.power: t[1] must be a number, got "2"');
  assert.throws(() => rs.power([1, [2]]), (e) => e instanceof TypeError &&
    e.message === 'RotationArray.power: t[1] must be a number, got [2] (t is flat: one number per element, one after another)');
  assert.deepEqual(round(RotationArray.fromAngleAxis([90, 0, 0, 1, 180, 2, 0, 0], { degrees: true }).toQuaternions()), round([...QZ, ...HX]));
  assert.deepEqual(round(RotationArray.fromAngleAxis([Math.PI / 2, 0, 0, 1]).toQuaternions()), round(QZ));
});

test('convert: each kind names its element in a message; the default tolerance refuses a matrix 1e-3 off', () => {
  const cases = [
    ['quaternion', [0, NaN, 0, 0], 'quaternion 0 (input[0..3]): input[1] must be a finite number, got NaN in [0, NaN, 0, 0]'],
    ['matrix', [1, 0, 0, 0, 1, 0, 0, 0, NaN], 'matrix 0 (input[0..8]): input[8] must be a finite number, got NaN in [1, 0, 0, 0, 1, 0, 0, 0, NaN]'],
    ['angleAxis', [1, 0, NaN, 1], 'angle-axis 0 (input[0..3]): input[2] must be a finite number, got NaN in [1, 0, NaN, 1]'],
    ['rotationVector', [0, 0, NaN], 'rotation vector 0 (input[0..2]): input[2] must be a finite number, got NaN in [0, 0, NaN]'],
    ['mrp', [0, NaN, 0], 'MRP vector 0 (input[0..2]): input[1] must be a finite number, got NaN in [0, NaN, 0]'],
    ['rodrigues', [NaN, 0, 0], 'Rodrigues vector 0 (input[0..2]): input[0] must be a finite number, got NaN in [NaN, 0, 0]'],
    ['euler:ZYX', [0, NaN, 0], 'angle triple 0 (input[0..2]): input[1] must be a finite number, got NaN in [0, NaN, 0]'],
  ];
  for (const [kind, input, message] of cases) {
    assert.throws(() => convert(kind, input, 'matrix'), (e) => e instanceof RangeError && e.message === `convert: ${message}`, kind);
  }
  assert.throws(() => convert('quaternion', [0, 0, 0, 0], 'matrix'), (e) => e instanceof RangeError &&
    e.message === 'convert: quaternion 0 (input[0..3]) has zero length and names no rotation: [0, 0, 0, 0]');
  const off = [1, 1e-3, 0, 0, 1, 0, 0, 0, 1];
  assert.throws(() => convert('matrix', off, 'quaternion'), /convert: matrix 0 \(input\[0\.\.8\]\) is not a rotation matrix/);
  assert.equal(convert('matrix', off, 'quaternion', { orthonormalize: true }).length, 4);
});

test('one- and two-axis Euler sequences name a bad angle in the caller\'s layout, not the completed triples', () => {
  assert.throws(() => RotationArray.fromEuler('ZY', [1, 2, NaN, 4]), (e) => e instanceof RangeError &&
    e.message === 'RotationArray.fromEuler: angle pair 1 (angles[2..3]): angles[2] must be a finite number, got NaN in [NaN, 4]');
  assert.throws(() => RotationArray.fromEuler('x', [1, Infinity]), (e) => e instanceof RangeError &&
    e.message === 'RotationArray.fromEuler: angle 1 (angles[1..1]): angles[1] must be a finite number, got Infinity in [Infinity]');
  assert.throws(() => RotationArray.fromEuler('xyz', [0, 0, 0, 0, -Infinity, 0]), (e) => e instanceof RangeError &&
    e.message === 'RotationArray.fromEuler: angle triple 1 (angles[3..5]): angles[4] must be a finite number, got -Infinity in [0, -Infinity, 0]');
});

test('concat copies every element of each RotationArray, in order', () => {
  const two = RotationArray.fromQuaternions([...QZ, ...HX]);
  const all = RotationArray.concat([two, Rotation.identity(), two]);
  assert.deepEqual(round(all.toQuaternions()), round([...QZ, ...HX, 1, 0, 0, 0, ...QZ, ...HX]));
});
