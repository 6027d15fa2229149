// frames.basis, frames.change and Rotation.changeBasis through the facade,
// quickly (frames.test.mjs holds the 10^6-rotation property runs): P and Q
// written out by hand as M_to^T M_from from the bases of docs/API.md, the
// change of a known rotation, the cache of preset pairs, and each message.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';

const { Rotation, frames } = await init();
const H = Math.SQRT1_2;
// ned: world N E D = +y +x -z, body F R D = +x -y -z; unity: R U F = -y +z +x (columns).
const NED_P = [[0, 1, 0], [1, 0, 0], [0, 0, -1]];
const NED_Q = [[1, 0, 0], [0, -1, 0], [0, 0, -1]];
const UNITY_P = [[0, -1, 0], [0, 0, 1], [1, 0, 0]];
const I = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

test('frames.basis: P = M_to^T M_from of the world, or of the body with { of: "body" }', () => {
  assert.deepEqual(frames.basis('ros', 'ned'), NED_P);
  assert.deepEqual(frames.basis('ros', 'ned', { of: 'world' }), NED_P);
  assert.deepEqual(frames.basis('ros', 'ned', { of: 'body' }), NED_Q);
  assert.deepEqual(frames.basis('ros', 'unity'), UNITY_P);
  assert.deepEqual(frames.basis('unity', 'unity'), I);
  assert.throws(() => frames.basis('ros', 'ros', { of: 'sideways' }),
    { name: 'RangeError', message: 'frames.basis: options.of must be \'world\' or \'body\', got "sideways"' });
});

test('frames.change: P, Q, their determinants, whether it is a conjugation, and the conventions as text', () => {
  assert.deepEqual(frames.change('ros', 'ned'), {
    P: NED_P, Q: NED_Q, determinantP: 1, determinantQ: 1, conjugation: false, world: 'ros -> ned', body: 'ros -> ned',
  });
  assert.deepEqual(frames.change('ros', 'unity'), {
    P: UNITY_P, Q: UNITY_P, determinantP: -1, determinantQ: -1, conjugation: true, world: 'ros -> unity', body: 'ros -> unity',
  });
  // Preset pairs are cached by both names: asked again, and after another pair, each is its own.
  assert.deepEqual(frames.change('ros', 'ned').P, NED_P);
  assert.deepEqual(frames.change('ned', 'ros').P, NED_P); // a permutation that is its own inverse
  assert.deepEqual(frames.change('ros', 'unity').P, UNITY_P);
  assert.deepEqual(frames.change('unity', 'ros').P, [[0, 0, 1], [-1, 0, 0], [0, 1, 0]]); // UNITY_P^T
  assert.deepEqual(frames.change({ world: ['ros', 'unity'], body: ['ros', 'unity'] }).P, UNITY_P);
  const world = frames.change({ world: ['ros', 'ned'] });
  assert.deepEqual([world.P, world.Q, world.conjugation, world.world, world.body], [NED_P, I, false, 'ros -> ned', 'unchanged']);
  assert.deepEqual(frames.change({ body: ['ros', 'enu'] }).conjugation, true);
  assert.deepEqual(frames.list().map((p) => p.name), ['ros', 'ned', 'enu', 'opencv', 'opengl', 'unity', 'unreal', 'blender']);
});

test('a basis that is not orthogonal is named with its side, its figures and its numbers', () => {
  const bad = [[1, 0, 0], [0, 1, 0.1], [0, 0, 1]];
  const figures = 'is not an orthogonal basis: ||M^T M - I||_F = 0.141774 exceeds the tolerance 1e-6 (det M = 1): [1, 0, 0, 0, 1, 0.1, 0, 0, 1]';
  assert.throws(() => frames.basis('unity', bad), { name: 'RangeError', message: `frames.basis: the world convention [[1, 0, 0], [0, 1, 0.1], [0, 0, 1]] ${figures}` });
  assert.throws(() => frames.basis(bad, 'unity'), { name: 'RangeError', message: `frames.basis: the world convention [[1, 0, 0], [0, 1, 0.1], [0, 0, 1]] ${figures}` });
  assert.throws(() => frames.change({ body: ['ros', bad] }), { name: 'RangeError', message: `frames.change: the body convention [[1, 0, 0], [0, 1, 0.1], [0, 0, 1]] ${figures}` });
  assert.throws(() => frames.change({ body: [bad, 'ros'] }), { name: 'RangeError', message: `frames.change: the body convention [[1, 0, 0], [0, 1, 0.1], [0, 0, 1]] ${figures}` });
  // The other side is not the one named: its label differs.
  assert.throws(() => frames.basis('unity', bad), (e) => !/convention unity/.test(e.message));
  assert.throws(() => frames.basis(bad, 'unity'), (e) => !/convention unity/.test(e.message));
});

test('world and body changing handedness apart is refused, saying which does what', () => {
  const tail = "so R' = P R Q^T would be a reflection, not a rotation: give world and body conventions that change handedness together";
  assert.throws(() => frames.change({ world: ['ros', 'unity'], body: ['ros', 'opencv'] }), {
    name: 'RangeError',
    message: `frames.change: the world changes handedness (det P = -1: ros -> unity) but the body keeps its handedness (det Q = 1: ros -> opencv), ${tail}`,
  });
  assert.throws(() => frames.change({ world: ['ros', 'opencv'], body: ['ros', 'unity'] }), {
    name: 'RangeError',
    message: `frames.change: the world keeps its handedness (det P = 1: ros -> opencv) but the body changes handedness (det Q = -1: ros -> unity), ${tail}`,
  });
  assert.throws(() => Rotation.identity().changeBasis({ world: ['ros', 'unity'] }), /^RangeError: Rotation\.changeBasis: the world changes handedness/);
});

test('Rotation.changeBasis: R\' = P R Q^T for rotations known by hand', () => {
  // ROS identity seen as NED/FRD: P Q^T = Rz(90°), yaw +90.
  assert.deepEqual(Rotation.identity().changeBasis('ros', 'ned').toQuaternion(), [H, 0, 0, H]);
  // +90° about ros up is -90° about unity's y (up), unity being left-handed.
  const turned = Rotation.fromAngleAxis(Math.PI / 2, [0, 0, 1]).changeBasis('ros', 'unity').toQuaternion();
  assert.ok(Math.abs(turned[0] - H) <= 1.2e-16 && turned[1] === 0 && Math.abs(turned[2] + H) <= 1.2e-16 && turned[3] === 0, JSON.stringify(turned));
  // Twice from the cache, the same answer.
  assert.deepEqual(Rotation.identity().changeBasis('ros', 'ned').toQuaternion(), [H, 0, 0, H]);
  assert.deepEqual(Rotation.identity().changeBasis('ros', 'enu').toQuaternion(), [1, 0, 0, 0]);
});
