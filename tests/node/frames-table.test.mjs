// The coordinate-convention table and its reader (src/js/frames.mjs) on its
// own, without the core: each basis written out by hand from the directions
// docs/API.md gives (columns = the convention's x, y, z as signed axes of
// ros's x forward, y left, z up), and every message. frames.test.mjs checks
// what the core does with them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { KNOWN_CONVENTIONS, convention, conventionPairs, isPreset, presetList } from '../../src/js/frames.mjs';

const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
// [world, body], row-major, by hand: a column holding +-1 in row x, y or z.
const BASES = {
  ros: [I, I],
  ned: [[0, 1, 0, 1, 0, 0, 0, 0, -1], [1, 0, 0, 0, -1, 0, 0, 0, -1]], // N E D = +y +x -z; F R D = +x -y -z
  enu: [I, I],
  opencv: [[0, 0, 1, -1, 0, 0, 0, -1, 0], [0, 0, 1, -1, 0, 0, 0, -1, 0]], // R D F = -y -z +x
  opengl: [[0, 0, -1, -1, 0, 0, 0, 1, 0], [0, 0, -1, -1, 0, 0, 0, 1, 0]], // R U B = -y +z -x
  unity: [[0, 0, 1, -1, 0, 0, 0, 1, 0], [0, 0, 1, -1, 0, 0, 0, 1, 0]], // R U F = -y +z +x
  unreal: [[1, 0, 0, 0, -1, 0, 0, 0, 1], [1, 0, 0, 0, -1, 0, 0, 0, 1]], // F R U = +x -y +z
  blender: [[0, -1, 0, 1, 0, 0, 0, 0, 1], [0, -1, 0, 1, 0, 0, 0, 0, 1]], // L B U = +y -x +z
};
const list = (m) => Array.from(m);

test('every preset: its world and body bases, column by column, and its label', () => {
  for (const [name, [world, body]] of Object.entries(BASES)) {
    const c = convention('f', 'from', name);
    assert.deepEqual([list(c.world), list(c.body), c.label], [world, body, name], name);
    assert.deepEqual(list(convention('f', 'from', name.toUpperCase()).world), world, 'names in any case');
  }
});

test('frames.list: the table of docs/API.md, a fresh copy each call', () => {
  const table = presetList();
  assert.deepEqual(table.map((p) => [p.name, p.handedness, p.world.axes, p.body.axes, p.world.directions.join(' '), p.body.directions.join(' ')]), [
    ['ros', 'right', '+x+y+z', '+x+y+z', 'east north up', 'forward left up'],
    ['ned', 'right', '+y+x-z', '+x-y-z', 'north east down', 'forward right down'],
    ['enu', 'right', '+x+y+z', '+x+y+z', 'east north up', 'forward left up'],
    ['opencv', 'right', '-y-z+x', '-y-z+x', 'right down forward', 'right down forward'],
    ['opengl', 'right', '-y+z-x', '-y+z-x', 'right up back', 'right up back'],
    ['unity', 'left', '-y+z+x', '-y+z+x', 'right up forward', 'right up forward'],
    ['unreal', 'left', '+x-y+z', '+x-y+z', 'forward right up', 'forward right up'],
    ['blender', 'right', '+y-x+z', '+y-x+z', 'left back up', 'left back up'],
  ]);
  assert.deepEqual(table[1], {
    name: 'ned', handedness: 'right',
    world: { axes: '+y+x-z', directions: ['north', 'east', 'down'] },
    body: { axes: '+x-y-z', directions: ['forward', 'right', 'down'] },
    description: 'aerospace: world NED, body FRD', source: 'MAVLink ATTITUDE_QUATERNION; MAVROS',
  });
  assert.deepEqual(table.map((p) => p.description), [
    'ROS: world ENU, body FLU', 'aerospace: world NED, body FRD', 'world ENU, body FLU (as ros)',
    'OpenCV camera, ROS optical frames', 'OpenGL, WebGL, three.js cameras (look down -z)', 'Unity', 'Unreal Engine',
    'Blender (a model faces -y)',
  ]);
  assert.deepEqual(table.map((p) => p.source), [
    'REP 103', 'MAVLink ATTITUDE_QUATERNION; MAVROS', 'REP 103', 'OpenCV pinhole model; REP 103 (_optical)',
    'OpenGL eye coordinates; three.js Camera', 'Unity Manual; ROS-TCP-Connector (RUF)', 'Unreal Engine documentation; rclUE',
    'Blender Manual; glTF 2.0 and its Blender exporter',
  ]);
  table[0].world.directions.push('x');
  table[0].name = 'changed';
  assert.deepEqual(presetList()[0].world.directions, ['east', 'north', 'up']);
  assert.equal(presetList()[0].name, 'ros');
});

test('isPreset: the preset names exactly as listed (the cache key), nothing else', () => {
  for (const name of Object.keys(BASES)) assert.equal(isPreset(name), true, name);
  for (const value of ['NED', 'Unity', 'flu', '-y+z+x', '', 'constructor', 'toString', 5, null, undefined, ['ros']]) {
    assert.equal(isPreset(value), false, String(value));
  }
});

test('custom conventions: signed axes and direction letters, spaces ignored, any case; a matrix as given', () => {
  const unity = BASES.unity[0];
  for (const text of ['-y+z+x', '-Y+Z+X', ' -y +z +x ', 'RUF', 'ruf', 'r u f']) {
    const c = convention('f', 'to', text);
    assert.deepEqual([list(c.world), list(c.body), c.label], [unity, unity, JSON.stringify(text)], text);
  }
  assert.deepEqual(list(convention('f', 'to', 'FLU').world), I);
  assert.deepEqual(list(convention('f', 'to', 'BRU').world), [-1, 0, 0, 0, -1, 0, 0, 0, 1]); // back right up = -x -y +z
  assert.deepEqual(list(convention('f', 'to', 'DLF').world), [0, 0, 1, 0, 1, 0, -1, 0, 0]); // down left forward = -z +y +x
  const m = [[0, 1, 0], [1, 0, 0], [0, 0, -1]];
  const c = convention('f', 'to', m);
  assert.ok(c.world instanceof Float64Array);
  assert.deepEqual([list(c.world), list(c.body), c.label], [BASES.ned[0], BASES.ned[0], '[[0, 1, 0], [1, 0, 0], [0, 0, -1]]']);
  assert.deepEqual(list(convention('f', 'to', Float64Array.from(BASES.opencv[0])).world), BASES.opencv[0]);
});

test('a convention that is none: the message names the argument and the value, and lists the known ones', () => {
  assert.equal(KNOWN_CONVENTIONS, "ros, ned, enu, opencv, opengl, unity, unreal, blender; or signed axes of ros's (x forward, y left, z up) such as '-y+z+x', letters such as 'RUF', or a 3x3 matrix");
  const known = ` (known: ${KNOWN_CONVENTIONS})`;
  const fails = (value, type, message) => assert.throws(() => convention('frames.basis', 'to', value), { name: type, message });
  fails('ros2', 'RangeError', `frames.basis: to is not a known coordinate convention: "ros2"${known}`);
  fails('', 'RangeError', `frames.basis: to is not a known coordinate convention: ""${known}`);
  fails('FL', 'RangeError', `frames.basis: to is not a known coordinate convention: "FL"${known}`);
  fails('+x+y', 'RangeError', `frames.basis: to "+x+y" is not three signed axes: write each of x, y and z once with its sign, such as '+x-z+y'${known}`);
  fails('x-y+z', 'RangeError', `frames.basis: to "x-y+z" is not three signed axes: write each of x, y and z once with its sign, such as '+x-z+y'${known}`);
  fails('+x+y+z+x', 'RangeError', /is not three signed axes/);
  const twice = (axis) => `names the ${axis} axis twice: each of x, y and z must appear once (forward/back, left/right and up/down once each)`;
  fails('+x-x+z', 'RangeError', `frames.basis: to "+x-x+z" ${twice('x')}`);
  fails('+z+y+y', 'RangeError', `frames.basis: to "+z+y+y" ${twice('y')}`);
  fails('UFD', 'RangeError', `frames.basis: to "UFD" ${twice('z')}`); // up and down
  fails('LRU', 'RangeError', /names the y axis twice/);
  // Letters and signed axes only as the whole text.
  for (const text of ['XRUF', 'RUFX', '1+x', '+xyz']) fails(text, 'RangeError', `frames.basis: to is not a known coordinate convention: ${JSON.stringify(text)}${known}`);
  fails(5, 'TypeError', `frames.basis: to must be a coordinate convention (a name, signed axes or a 3x3 matrix), got 5${known}`);
  fails({ world: 'ros' }, 'TypeError', /to must be a coordinate convention .*, got \{"world": "ros"\}/);
  fails(null, 'TypeError', /got null/);
  fails([[1, 0], [0, 1]], 'TypeError', 'frames.basis: to must be a 3x3 array of rows or 9 numbers in row-major order, got [[1, 0], [0, 1]]');
});

test('conventionPairs: (from, to) changes world and body alike', () => {
  const p = conventionPairs('w', 'ros', 'ned', 2);
  assert.deepEqual([list(p.world.from), list(p.world.to), p.world.label], [I, BASES.ned[0], 'ros -> ned']);
  assert.deepEqual([list(p.body.from), list(p.body.to), p.body.label], [I, BASES.ned[1], 'ros -> ned']);
  assert.equal(conventionPairs('w', 'RUF', [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 2).world.label, '"RUF" -> [[1, 0, 0], [0, 1, 0], [0, 0, 1]]');
});

test('conventionPairs: { world, body } each on its own; one left out is unchanged', () => {
  const both = conventionPairs('w', { world: ['ros', 'ned'], body: ['opencv', 'unity'] }, undefined, 1);
  assert.deepEqual([list(both.world.from), list(both.world.to), both.world.label], [I, BASES.ned[0], 'ros -> ned']);
  assert.deepEqual([list(both.body.from), list(both.body.to), both.body.label], [BASES.opencv[1], BASES.unity[1], 'opencv -> unity']);
  const world = conventionPairs('w', { world: ['ned', 'ros'] }, undefined, 1);
  assert.deepEqual([list(world.world.from), list(world.world.to), world.world.label], [BASES.ned[0], I, 'ned -> ros']);
  assert.deepEqual([list(world.body.from), list(world.body.to), world.body.label], [I, I, 'unchanged']);
  const body = conventionPairs('w', { body: ['ros', 'ned'] }, undefined, 1);
  assert.deepEqual([list(body.world.from), list(body.world.to), body.world.label], [I, I, 'unchanged']);
  assert.deepEqual([list(body.body.from), list(body.body.to), body.body.label], [I, BASES.ned[1], 'ros -> ned']);
  // The body of a change is the body basis of each side: ned's FRD, not its NED.
  assert.deepEqual(list(conventionPairs('w', { body: ['ned', 'ros'] }, undefined, 1).body.from), BASES.ned[1]);
});

test('conventionPairs: wrong shapes are named', () => {
  const fails = (args, type, message) => assert.throws(() => conventionPairs('Rotation.changeBasis', ...args), { name: type, message });
  fails([{}, undefined, 1], 'TypeError', 'Rotation.changeBasis: give world: [from, to], body: [from, to] or both');
  fails([{ world: ['ros', 'ned'], camera: ['ros', 'ned'] }, undefined, 1], 'TypeError',
    'Rotation.changeBasis: unknown key "camera" (known: world, body), each [from, to]');
  fails([{ world: 'ros' }, undefined, 1], 'TypeError', 'Rotation.changeBasis: world must be [from, to], two coordinate conventions, got "ros"');
  fails([{ body: ['ros'] }, undefined, 1], 'TypeError', 'Rotation.changeBasis: body must be [from, to], two coordinate conventions, got ["ros"]');
  fails([{ body: ['ros', 'ned', 'enu'] }, undefined, 1], 'TypeError', /body must be \[from, to\]/);
  fails([{ world: ['ros', 'mars'] }, undefined, 1], 'RangeError', /Rotation\.changeBasis: world\[1\] is not a known coordinate convention: "mars"/);
  fails([{ world: ['mars', 'ros'] }, undefined, 1], 'RangeError', /world\[0\] is not a known/);
  const passTwo = 'Rotation.changeBasis: pass (from, to), two coordinate conventions, or ({ world: [from, to], body: [from, to] }), got';
  fails(['ros', undefined, 1], 'TypeError', `${passTwo} 1 argument`);
  fails([undefined, undefined, 0], 'TypeError', `${passTwo} 0 arguments`);
  fails([null, undefined, 2], 'TypeError', `${passTwo} 2 arguments`);
  fails([[[1, 0, 0], [0, 1, 0], [0, 0, 1]], undefined, 1], 'TypeError', `${passTwo} 1 argument`);
  fails([Float64Array.from(I), undefined, 1], 'TypeError', `${passTwo} 1 argument`);
  fails(['ros', 'mars', 2], 'RangeError', /Rotation\.changeBasis: to is not a known/);
  fails(['mars', 'ros', 2], 'RangeError', /Rotation\.changeBasis: from is not a known/);
  // With two arguments an object is no { world, body } form but a wrong convention.
  fails([{ world: ['ros', 'ned'] }, 'ros', 2], 'TypeError', /^Rotation\.changeBasis: from must be a coordinate convention/);
});
