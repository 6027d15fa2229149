// Every facade function names itself and the argument in its errors
// ("Rotation.fromMatrix: m ..."), as docs/API.md promises, and each option
// has its documented default. One bad call per function and argument.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';

const { Rotation, so3, frames } = await init();
const r = Rotation.fromQuaternion([0.5, 0.5, 0.5, 0.5]);
const named = (f, type, prefix) => assert.throws(f, (e) => {
  assert.equal(e.name, type, prefix);
  assert.ok(e.message.startsWith(prefix), `${JSON.stringify(e.message)} starts with ${JSON.stringify(prefix)}`);
  return true;
});

test('constructors: the function and the argument name the problem', () => {
  named(() => Rotation.fromQuaternion('x'), 'TypeError', 'Rotation.fromQuaternion: q ');
  named(() => Rotation.fromQuaternion([0, 0, 0, 0]), 'RangeError', 'Rotation.fromQuaternion: q has zero length and names no rotation: [0, 0, 0, 0]');
  named(() => Rotation.fromMatrix('x'), 'TypeError', 'Rotation.fromMatrix: m ');
  named(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 2]]), 'RangeError', 'Rotation.fromMatrix: m is not a rotation matrix: ');
  named(() => Rotation.fromAngleAxis('x', [0, 0, 1]), 'TypeError', 'Rotation.fromAngleAxis: angle ');
  named(() => Rotation.fromAngleAxis(1, 'x'), 'TypeError', 'Rotation.fromAngleAxis: axis ');
  named(() => Rotation.fromAngleAxis(1, [0, 0, 0]), 'RangeError', 'Rotation.fromAngleAxis: axis has zero length and names no rotation: [0, 0, 0]');
  named(() => Rotation.fromRotationVector('x'), 'TypeError', 'Rotation.fromRotationVector: e ');
  named(() => Rotation.fromRotationVector([1.7e308, 1.7e308, 1.7e308]), 'RangeError', 'Rotation.fromRotationVector: the length of e overflows a double: [1.7e+308, 1.7e+308, 1.7e+308]');
  named(() => Rotation.fromEuler('zyx', 'x'), 'TypeError', 'Rotation.fromEuler: angles ');
  named(() => Rotation.fromEuler('zzz', [0, 0, 0]), 'RangeError', 'Rotation.fromEuler: ');
  named(() => Rotation.inspectMatrix('x'), 'TypeError', 'Rotation.inspectMatrix: m ');
  named(() => Rotation.inspectQuaternion('x'), 'TypeError', 'Rotation.inspectQuaternion: q ');
  named(() => Rotation.fromMRP('x'), 'TypeError', 'Rotation.fromMRP: p ');
  named(() => Rotation.fromRodrigues('x'), 'TypeError', 'Rotation.fromRodrigues: g ');
  named(() => Rotation.fromTwoVectors('x', [1, 0, 0]), 'TypeError', 'Rotation.fromTwoVectors: from ');
  named(() => Rotation.fromTwoVectors([1, 0, 0], 'x'), 'TypeError', 'Rotation.fromTwoVectors: to ');
  named(() => Rotation.fromTwoVectors([0, 0, 0], [1, 0, 0]), 'RangeError', 'Rotation.fromTwoVectors: from has zero length and so no direction: [0, 0, 0]');
  named(() => Rotation.fromTwoVectors([1, 0, 0], [0, 0, 0]), 'RangeError', 'Rotation.fromTwoVectors: to has zero length and so no direction: [0, 0, 0]');
  named(() => Rotation.nearest('x'), 'TypeError', 'Rotation.nearest: m ');
  named(() => Rotation.fromFrameAxes('x'), 'TypeError', 'Rotation.fromFrameAxes: ');
  named(() => Rotation.mean('x'), 'TypeError', 'Rotation.mean: rotations must be an array of Rotation objects, got "x"');
  named(() => Rotation.mean([]), 'RangeError', 'Rotation.mean: rotations is empty; the mean of no rotations is undefined');
  named(() => Rotation.mean([r, 'x']), 'TypeError', 'Rotation.mean: rotations[1] ');
  named(() => Rotation.alignVectors('x', [[1, 0, 0]]), 'TypeError', 'Rotation.alignVectors: a ');
  named(() => Rotation.alignVectors([[1, 0, 0]], 'x'), 'TypeError', 'Rotation.alignVectors: b ');
  named(() => Rotation.alignVectors([[1, 0, 0]], [[1, 0, 0], [0, 1, 0]]), 'TypeError', 'Rotation.alignVectors: a and b must hold the same number of vectors, got 1 and 2');
  named(() => Rotation.alignVectors([[0, 0, 0]], [[0, 0, 0]]), 'RangeError', 'Rotation.alignVectors: the vectors determine no rotation: sum_i w_i a_i b_i^T = 0 (zero vectors, or weight only on zero vectors)');
  named(() => Rotation.random(-1), 'RangeError', 'Rotation.random: count ');
  named(() => Rotation.random(1, -1), 'RangeError', 'Rotation.random: seed ');
});

test('methods and so3: the method and the argument name the problem', () => {
  for (const method of ['toQuaternion', 'toAngleAxis', 'angleAxisPairs', 'toRotationVector', 'magnitude', 'explain']) {
    named(() => r[method]({ colour: 1 }), 'TypeError', `Rotation.${method}: unknown option "colour"`);
  }
  named(() => r.toEuler('abc'), 'RangeError', 'Rotation.toEuler: ');
  named(() => r.toEuler('zyx', { colour: 1 }), 'TypeError', 'Rotation.toEuler: unknown option "colour"');
  named(() => r.multiply('x'), 'TypeError', 'Rotation.multiply: other ');
  named(() => r.changeBasis('mars', 'ros'), 'RangeError', 'Rotation.changeBasis: from ');
  named(() => r.power('x'), 'TypeError', 'Rotation.power: t ');
  named(() => r.slerp('x', 0.5), 'TypeError', 'Rotation.slerp: other ');
  named(() => r.slerp(r, 'x'), 'TypeError', 'Rotation.slerp: t ');
  named(() => r.angleTo('x'), 'TypeError', 'Rotation.angleTo: other ');
  named(() => r.angleTo(r, { colour: 1 }), 'TypeError', 'Rotation.angleTo: unknown option "colour"');
  named(() => r.equals('x'), 'TypeError', 'Rotation.equals: other ');
  named(() => r.equals(r, -1), 'RangeError', 'Rotation.equals: tolerance ');
  named(() => r.eulerFamily('abc'), 'RangeError', 'Rotation.eulerFamily: ');
  named(() => r.apply('x'), 'TypeError', 'Rotation.apply: v ');
  named(() => r.applyInverse('x'), 'TypeError', 'Rotation.applyInverse: v ');
  named(() => so3.hat('x'), 'TypeError', 'so3.hat: ');
  named(() => so3.vee('x'), 'TypeError', 'so3.vee: ');
  named(() => so3.expMap('x'), 'TypeError', 'so3.expMap: ');
  named(() => so3.logMap('x'), 'TypeError', 'so3.logMap: ');
  for (const name of ['leftJacobian', 'rightJacobian', 'leftJacobianInverse', 'rightJacobianInverse']) {
    named(() => so3[name]('x'), 'TypeError', `so3.${name}: `);
  }
  named(() => frames.basis('mars', 'ros'), 'RangeError', 'frames.basis: from ');
});

test('option defaults: radians and scalar first', () => {
  const quarter = Rotation.fromAngleAxis(Math.PI / 2, [0, 0, 1]);
  assert.equal(quarter.magnitude(), Math.PI / 2);
  assert.equal(quarter.magnitude({}), Math.PI / 2);
  assert.equal(quarter.magnitude({ degrees: true }), 90);
  assert.equal(quarter.angleTo(Rotation.identity()), Math.PI / 2);
  assert.equal(quarter.angleTo(Rotation.identity(), { degrees: true }), 90);
  assert.deepEqual(r.toQuaternion(), [0.5, 0.5, 0.5, 0.5]);
  assert.deepEqual(Rotation.fromQuaternion([0.5, 0.5, 0.5, -0.5]).toQuaternion({ scalarFirst: false }), [0.5, 0.5, -0.5, 0.5]);
  assert.equal(quarter.toAngleAxis().angle, Math.PI / 2);
  assert.equal(quarter.toAngleAxis({ degrees: true }).angle, 90);
  assert.equal(quarter.explain().angle, Math.PI / 2);
  assert.equal(quarter.explain({}).angle, Math.PI / 2);
  assert.equal(quarter.explain({ degrees: true }).angle, 90);
});
