// Text the paste box and the CLI read as a rotation: rigid transforms
// (4x4 and 3x4) and the count of typed significant digits.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseRotationText } from '../../src/js/parse.mjs';
import { codeFor } from '../../web/code.mjs';

test('a 4x4 homogeneous transform: its rotation block is the rotation, its translation is kept', () => {
  // Rx(90°) with t = (5, 6, 7), as NumPy prints it and as plain rows.
  const numpy = 'array([[ 1.,  0.,  0.,  5.],\n       [ 0.,  0., -1.,  6.],\n       [ 0.,  1.,  0.,  7.],\n       [ 0.,  0.,  0.,  1.]])';
  for (const text of [numpy, '1 0 0 5\n0 0 -1 6\n0 1 0 7\n0 0 0 1']) {
    const p = parseRotationText(text);
    assert.equal(p.kind, 'matrix');
    assert.equal(p.transform, '4x4');
    assert.deepEqual(p.values, [1, 0, 0, 0, 0, -1, 0, 1, 0]);
    assert.deepEqual(p.translation, [5, 6, 7]);
  }
  const three = parseRotationText('[[1, 0, 0, 0.5], [0, 1, 0, -2], [0, 0, 1, 3]]');
  assert.equal(three.transform, '3x4');
  assert.deepEqual(three.translation, [0.5, -2, 3]);
  assert.deepEqual(parseRotationText('1 0 0 5 0 0 -1 6 0 1 0 7 0 0 0 1', { kind: 'matrix' }).values, [1, 0, 0, 0, 0, -1, 0, 1, 0]);
  assert.throws(() => parseRotationText('1 0 0 5 0 1 0 6 0 0 1 7 1 0 0 1'), /last row must be 0 0 0 1, got 1 0 0 1/);
  assert.throws(() => parseRotationText('1 0 0 5 0 1 0 6 0 0 1 7 0 0 0 1', { kind: 'quaternion' }), /takes 4 numbers/);
});

test('the translation of a pasted transform is kept in the URDF and NumPy code', () => {
  const input = { quaternion: [1, 0, 0, 0], matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], json: {}, rpy: [0, 0, 0], translation: [5, 6, 7] };
  assert.match(codeFor('urdf', input), /<origin xyz="5 6 7" rpy="0 0 0"\/>/);
  assert.match(codeFor('numpy', input), /T = np\.array\(\[\[1, 0, 0, 5\],\s+\[0, 1, 0, 6\],\s+\[0, 0, 1, 7\],\s+\[0, 0, 0, 1\]\]\)/);
  assert.match(codeFor('urdf', { ...input, translation: null }), /xyz="0 0 0"/);
});

test('pi in a degrees field is converted exactly where the expression is a multiple of pi', async () => {
  const { parseExpression } = await import('../../src/js/parse.mjs');
  const deg = { degrees: true };
  // 11pi and pi/7: where (x / fl(pi)) * 180 rounds away from k * 180; with "rad" written out too.
  for (const [text, value] of [['pi/6', 30], ['2pi/3', 120], ['pi/3', 60], ['-3π/4', -135], ['π', 180], ['pi/2 rad', 90],
    ['11pi', 1980], ['11pi rad', 1980], ['11 pi radians', 1980], ['pi/7 rad', 180 / 7]]) {
    assert.equal(parseExpression(text, deg), value, text);
  }
  // Not a multiple of pi: (x / pi) * 180 of the value in radians.
  assert.equal(parseExpression('pi*pi', deg), ((Math.PI * Math.PI) / Math.PI) * 180);
  assert.equal(parseExpression('90°'), Math.PI / 2);
  assert.equal(parseExpression('45 deg'), Math.PI / 4);
});

test('named JSON with typographic minus signs, and inherited names are no options', async () => {
  const { init } = await import('rotcalc');
  const { Rotation } = await init();
  const p = parseRotationText('{"quaternion": [0.5, \u22120.5, 0.5, \u22120.5]}');
  assert.equal(p.kind, 'quaternion');
  assert.deepEqual(p.values, [0.5, -0.5, 0.5, -0.5]);
  assert.throws(() => Rotation.fromQuaternion([1, 0, 0, 0], { toString: 1 }), /unknown option "toString"/);
});
