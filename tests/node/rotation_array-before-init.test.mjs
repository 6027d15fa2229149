// Before init() resolves, the batch entry points say to await it, each
// naming itself (this file never calls init(), so its process has no core).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Rotation, RotationArray, convert, memory } from 'rotcalc';

test('before init(): memory, RotationArray, convert, Davenport angles and groups say to await it, naming the call', () => {
  const calls = {
    'memory.alloc': () => memory.alloc(1),
    'memory.byteLength': () => memory.byteLength,
    'RotationArray.identity': () => RotationArray.identity(1),
    'RotationArray.concat': () => RotationArray.concat([]),
    'RotationArray.fromRotations': () => RotationArray.fromRotations([]),
    'RotationArray.fromMatrices': () => RotationArray.fromMatrices([1, 0, 0, 0, 1, 0, 0, 0, 1]),
    convert: () => convert('quaternion', [1, 0, 0, 0], 'matrix'),
    'Rotation.fromDavenport': () => Rotation.fromDavenport([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'extrinsic', [0, 0, 0]),
    'Rotation.createGroup': () => Rotation.createGroup('O'),
  };
  for (const [where, call] of Object.entries(calls)) {
    assert.throws(call, (e) => e.constructor === Error && e.message === `${where}: call and await init() before using rotcalc`, where);
  }
});
