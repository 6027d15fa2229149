// "Copy as code" (web/code.mjs), checked by numbers: each snippet is run by
// its real target where one is at hand (SciPy and NumPy with Debian's
// /usr/bin/python3, Eigen through g++, three.js and gl-matrix in Node) and the
// rotation it builds is compared with the input within 1e-15; where no target
// runs here (MATLAB, ROS YAML, URDF, tf2) the snippet is read number by number,
// or compiled against a stub that has the target's constructor signature.
// A missing tool fails its test with what to install; nothing is skipped.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import vm from 'node:vm';
import * as THREE from 'three';
import { glMatrix, mat3, quat } from 'gl-matrix';
import { init } from '../../src/js/index.mjs';
import { FORMATS, codeFor } from '../../web/code.mjs';

const { Rotation, frames } = await init();
const TOL = 1e-15;
// Debian's Python, where python3-scipy lives; the python3 on PATH may be
// another one (pyenv) without SciPy.
const PYTHON = '/usr/bin/python3';

// What the page passes: the facade's numbers, rpy for URDF (extrinsic x, y, z).
const input = (r) => ({
  quaternion: r.toQuaternion(),
  matrix: r.toMatrix(),
  json: r.toJSON(),
  rpy: r.toEuler('xyz').angles,
});

const ROTATIONS = [
  // 2.1 rad about (1, -2, 3): x, y, z, w all different and R far from
  // symmetric, so a swapped pair or a transposed R shows.
  ['general', Rotation.fromAngleAxis(2.1, [1, -2, 3])],
  // 0.48^2 + 0.6^2 + 0.64^2 = 1: an exact half turn, w = 0.
  ['half turn', Rotation.fromQuaternion([0, 0.48, 0.6, 0.64])],
  ['identity', Rotation.identity()],
  // Components far below 1e-15, down to the smallest subnormal.
  ['tiny', Rotation.fromQuaternion([1, 2e-9, -3e-17, 5e-324])],
].map(([name, r]) => ({ name, r, ...input(r) }));

test('the rotations used here are the ones described', () => {
  const [general, half, identity, tiny] = ROTATIONS;
  const [, x, y, z] = general.quaternion;
  assert.ok(Math.abs(x - y) > 0.1 && Math.abs(y - z) > 0.1 && Math.abs(x - z) > 0.1);
  const R = general.matrix;
  assert.ok(Math.abs(R[0][1] - R[1][0]) > 0.5, 'R is not symmetric');
  assert.equal(half.quaternion[0], 0);
  assert.deepEqual(identity.quaternion, [1, 0, 0, 0]);
  assert.deepEqual(tiny.quaternion, [1, 2e-9, -3e-17, 5e-324]);
});

// ------------------------------------------------------------------ helpers

/** Runs a tool; a missing one or a failed run fails the test with why. */
function run(command, args, { input: stdin, hint, cwd } = {}) {
  const result = spawnSync(command, args, { input: stdin, cwd, encoding: 'utf8', maxBuffer: 1 << 24 });
  if (result.error?.code === 'ENOENT') {
    assert.fail(`${command} is not installed: ${hint} (./scripts/setup installs it)`);
  }
  if (result.error) throw result.error;
  if (result.status !== 0) {
    const missing = /No module named/.test(result.stderr) ? `\n  a Python module is missing: ${hint} (./scripts/setup installs it)` : '';
    assert.fail(`${command} ${args.join(' ')} exited with ${result.status}${missing}\n${result.stderr}`);
  }
  return result.stdout;
}

// Each job: Python code, then an expression evaluated in its namespace whose
// value (plain lists of floats) comes back as JSON: Python writes a float as
// its shortest round-trip text, so the doubles come back exactly.
const PYTHON_DRIVER = `
import json, sys, types
# geometry_msgs is not installed here: a stand-in with the message's fields,
# given by keyword like the generated ROS class.
msg = types.ModuleType('geometry_msgs.msg')
class Quaternion:
    def __init__(self, *, x=0.0, y=0.0, z=0.0, w=1.0):
        self.x, self.y, self.z, self.w = x, y, z, w
msg.Quaternion = Quaternion
pkg = types.ModuleType('geometry_msgs')
pkg.msg = msg
sys.modules['geometry_msgs'] = pkg
sys.modules['geometry_msgs.msg'] = msg
out = []
for job in json.load(sys.stdin):
    ns = {}
    exec(job['code'], ns)
    out.append(eval(job['result'], ns))
print(json.dumps(out))
`;

function python(jobs) {
  const text = run(PYTHON, ['-c', PYTHON_DRIVER], {
    input: JSON.stringify(jobs), hint: "Debian's python3-scipy and python3-numpy for /usr/bin/python3",
  });
  return JSON.parse(text);
}

const maxDiff = (a, b) => Math.max(...a.flat().map((v, i) => Math.abs(v - b.flat()[i])));

function assertMatrix(actual, expected, what) {
  assert.equal(actual.length, 3, what);
  actual.forEach((row) => assert.equal(row.length, 3, what));
  const d = maxDiff(actual, expected);
  assert.ok(d <= TOL, `${what}: max |difference| = ${d} > ${TOL}\n  got:      ${JSON.stringify(actual)}\n  expected: ${JSON.stringify(expected)}`);
}

/** Element-wise within 1e-15, with either sign (q and -q are one rotation). */
function assertQuaternion(actual, expected, what) {
  const d = Math.min(maxDiff([actual], [expected]), maxDiff([actual.map((c) => -c)], [expected]));
  assert.ok(d <= TOL, `${what}: max |difference| = ${d} > ${TOL} (up to sign)\n  got:      ${JSON.stringify(actual)}\n  expected: ${JSON.stringify(expected)}`);
}

/** Exactly the same doubles (0 and -0 count as equal: the snippets write 0). */
function assertExact(actual, expected, what) {
  assert.equal(actual.length, expected.length, what);
  actual.forEach((v, i) => assert.ok(v === expected[i], `${what}[${i}]: ${v} written, ${expected[i]} given`));
}

/** The matrix of a unit quaternion [w, x, y, z], chapter's textbook form. */
function matrixOf([w, x, y, z]) {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

const xyzw = ([w, x, y, z]) => [x, y, z, w];

/** Splits a C++ snippet into its #include lines and its statements. */
function cppParts(code) {
  const lines = code.split('\n');
  return {
    includes: lines.filter((l) => l.startsWith('#include')).join('\n'),
    body: lines.filter((l) => !l.startsWith('#include')).join('\n'),
  };
}

/** Compiles and runs a C++ program; prints one line of 9 numbers per block. */
function cpp(source, extraFiles = {}) {
  const dir = mkdtempSync(join(tmpdir(), 'rotcalc-code-'));
  try {
    for (const [path, text] of Object.entries(extraFiles)) {
      mkdirSync(join(dir, path, '..'), { recursive: true });
      writeFileSync(join(dir, path), text);
    }
    writeFileSync(join(dir, 'main.cpp'), source);
    run('g++', ['-std=c++17', '-Wall', '-Werror', '-I/usr/include/eigen3', `-I${dir}`, 'main.cpp', '-o', 'main'], {
      cwd: dir, hint: "Debian's g++ and libeigen3-dev",
    });
    const out = run(join(dir, 'main'), [], { hint: 'the compiled program' });
    return out.trim().split('\n').map((line) => {
      const v = line.trim().split(/\s+/).map(Number);
      assert.equal(v.length, 9, `a printed matrix has 9 numbers: ${line}`);
      return [v.slice(0, 3), v.slice(3, 6), v.slice(6, 9)];
    });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

const PRINT_R = (at) => `std::printf("${Array(9).fill('%.17g').join(' ')}\\n", ${
  [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => at(i, j))).join(', ')});`;

// ------------------------------------------------------------------ the list

test('FORMATS: the published ids, each with a label, and a snippet for each', () => {
  const ids = FORMATS.map((f) => f.id);
  assert.equal(new Set(ids).size, ids.length, 'ids are unique');
  for (const id of ['scipy', 'eigen', 'three', 'glmatrix', 'matlab', 'ros', 'json', 'tf2cpp', 'tf2py', 'urdf', 'numpy']) {
    assert.ok(ids.includes(id), `${id} is offered`);
  }
  for (const f of FORMATS) {
    assert.ok(f.short && f.label, `${f.id} has a button text and a label`);
    for (const { name, ...r } of ROTATIONS) {
      const code = codeFor(f.id, r);
      assert.ok(typeof code === 'string' && code.length > 0, `${f.id}, ${name}`);
    }
  }
  assert.throws(() => codeFor('fortran', ROTATIONS[0]), { name: 'RangeError', message: /unknown code format "fortran"/ });
});

test('every snippet states its order', () => {
  const [r] = ROTATIONS;
  const says = {
    scipy: /x, y, z, w/, numpy: /row-major/, eigen: /w, x, y, z/, three: /x, y, z, w/, glmatrix: /x, y, z, w/,
    matlab: /rows as written[^]*w first/, tf2cpp: /x, y, z, w/, tf2py: /x, y, z, w/, urdf: /Rz\(yaw\) Ry\(pitch\) Rx\(roll\)/,
  };
  for (const [id, phrase] of Object.entries(says)) assert.match(codeFor(id, r), phrase, id);
  // ROS YAML and JSON name each component (x:, ... / "quaternion" [w, x, y, z] as in docs/API.md).
  assert.match(codeFor('ros', r), /x: .*\n.*y: .*\n.*z: .*\n.*w: /);
});

test('no snippet writes -0, and the URDF one asks for its rpy', () => {
  const signed = {
    quaternion: [1, -0, 0, -0],
    matrix: [[1, -0, 0], [-0, 1, -0], [0, -0, 1]],
    json: { quaternion: [1, -0, 0, -0] },
    rpy: [-0, -0, 0],
  };
  for (const { id } of FORMATS) {
    assert.doesNotMatch(codeFor(id, signed), /(^|[^\w.])-0(?![\w.])/, id);
  }
  const { rpy, ...noRpy } = ROTATIONS[0];
  assert.throws(() => codeFor('urdf', noRpy), { name: 'TypeError', message: /URDF snippet needs rpy: \[roll, pitch, yaw\]/ });
  assert.throws(() => codeFor('urdf', { ...noRpy, rpy: [1, 2] }), TypeError);
});

// ------------------------------------------------------------- run for real

test('SciPy: /usr/bin/python3 runs the snippet; its matrix and quaternion are the input', () => {
  for (const { quaternion } of ROTATIONS) {
    assert.doesNotMatch(codeFor('scipy', { quaternion }), /scalar_first/, 'SciPy before 1.14 has no scalar_first');
  }
  const results = python(ROTATIONS.map((r) => ({
    code: codeFor('scipy', r), result: '[r.as_matrix().tolist(), r.as_quat().tolist()]',
  })));
  ROTATIONS.forEach(({ name, matrix, quaternion }, k) => {
    const [R, q] = results[k];
    assertMatrix(R, matrix, `SciPy, ${name}: r.as_matrix()`);
    assertQuaternion(q, xyzw(quaternion), `SciPy, ${name}: r.as_quat() (x, y, z, w)`);
  });
});

test('NumPy: np.array of the snippet is the input matrix, row for row, every double exact', () => {
  const results = python(ROTATIONS.map((r) => ({ code: codeFor('numpy', r), result: '[R.tolist(), list(R.shape)]' })));
  ROTATIONS.forEach(({ name, matrix }, k) => {
    const [R, shape] = results[k];
    assert.deepEqual(shape, [3, 3]);
    R.forEach((row, i) => assertExact(row, matrix[i], `NumPy, ${name}, row ${i}`));
  });
});

test('URDF: Rz(yaw) Ry(pitch) Rx(roll) of the written rpy, composed with NumPy, is the input', () => {
  const jobs = ROTATIONS.map((r) => {
    const code = codeFor('urdf', r);
    const origin = code.match(/<origin xyz="([^"]*)" rpy="([^"]*)"\/>/);
    assert.ok(origin, `an <origin xyz="…" rpy="…"/> element:\n${code}`);
    assert.deepEqual(origin[1].split(' ').map(Number), [0, 0, 0]);
    const rpy = origin[2].split(' ').map(Number);
    assertExact(rpy, r.rpy, `URDF ${r.name}: rpy at full precision`);
    // URDF: roll about fixed x, then pitch about fixed y, then yaw about fixed z.
    return {
      code: `import numpy as np
from scipy.spatial.transform import Rotation
roll, pitch, yaw = ${JSON.stringify(rpy)}
c, s = np.cos, np.sin
Rx = np.array([[1, 0, 0], [0, c(roll), -s(roll)], [0, s(roll), c(roll)]])
Ry = np.array([[c(pitch), 0, s(pitch)], [0, 1, 0], [-s(pitch), 0, c(pitch)]])
Rz = np.array([[c(yaw), -s(yaw), 0], [s(yaw), c(yaw), 0], [0, 0, 1]])
R = Rz @ Ry @ Rx
# SciPy's lower-case 'xyz' is the same extrinsic sequence
S = Rotation.from_euler('xyz', [roll, pitch, yaw]).as_matrix()`,
      result: '[R.tolist(), S.tolist()]',
    };
  });
  const results = python(jobs);
  ROTATIONS.forEach(({ name, matrix }, k) => {
    assertMatrix(results[k][0], matrix, `URDF, ${name}: Rz Ry Rx of rpy`);
    assertMatrix(results[k][1], matrix, `URDF, ${name}: SciPy from_euler('xyz', rpy)`);
  });
});

test('tf2 Python: the snippet runs (geometry_msgs stand-in); its fields and matrix are the input', () => {
  const results = python(ROTATIONS.map((r) => ({
    code: codeFor('tf2py', r), result: '[[q.x, q.y, q.z, q.w], R.tolist()]',
  })));
  ROTATIONS.forEach(({ name, quaternion, matrix }, k) => {
    const [q, R] = results[k];
    assertExact(q, xyzw(quaternion), `tf2 Python, ${name}: Quaternion(x=, y=, z=, w=)`);
    assertMatrix(R, matrix, `tf2 Python, ${name}: its matrix`);
  });
});

test('Eigen: g++ compiles and runs the snippet; q.toRotationMatrix() is the input', () => {
  const blocks = ROTATIONS.map((r) => {
    const { body } = cppParts(codeFor('eigen', r));
    return `{\n${body}\n${PRINT_R((i, j) => `R(${i}, ${j})`)}\n}`;
  });
  const { includes } = cppParts(codeFor('eigen', ROTATIONS[0]));
  assert.match(includes, /#include <Eigen\/Geometry>/);
  const printed = cpp(`${includes}\n#include <cstdio>\nint main() {\n${blocks.join('\n')}\n}\n`);
  assert.equal(printed.length, ROTATIONS.length);
  ROTATIONS.forEach(({ name, matrix }, k) => assertMatrix(printed[k], matrix, `Eigen, ${name}`));
});

// tf2 is not installed here: headers with tf2's signatures, the matrix taken
// from Eigen with its w-first constructor.
const TF2_STUB = {
  'tf2/LinearMath/Quaternion.h': `#pragma once
namespace tf2 {
// tf2::Quaternion(x, y, z, w), as in tf2/LinearMath/Quaternion.h.
class Quaternion {
 public:
  Quaternion(double x, double y, double z, double w) : x_(x), y_(y), z_(z), w_(w) {}
  double x() const { return x_; }
  double y() const { return y_; }
  double z() const { return z_; }
  double w() const { return w_; }
 private:
  double x_, y_, z_, w_;
};
}  // namespace tf2
`,
  'tf2/LinearMath/Matrix3x3.h': `#pragma once
#include <array>
#include <Eigen/Geometry>
#include "tf2/LinearMath/Quaternion.h"
namespace tf2 {
// Matrix3x3(q) is setRotation(q): the matrix of q / |q|; R[i][j] is row i, column j.
class Matrix3x3 {
 public:
  explicit Matrix3x3(const Quaternion& q) {
    const Eigen::Matrix3d m = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rows_[i][j] = m(i, j);
  }
  const std::array<double, 3>& operator[](int i) const { return rows_[i]; }
 private:
  std::array<std::array<double, 3>, 3> rows_;
};
}  // namespace tf2
`,
};

test('tf2 C++: compiled against headers with tf2\'s signatures; Matrix3x3(q) is the input', () => {
  const { includes } = cppParts(codeFor('tf2cpp', ROTATIONS[0]));
  assert.match(includes, /#include <tf2\/LinearMath\/Quaternion.h>\n#include <tf2\/LinearMath\/Matrix3x3.h>/);
  const blocks = ROTATIONS.map((r) => {
    const { body } = cppParts(codeFor('tf2cpp', r));
    return `{\n${body}\n${PRINT_R((i, j) => `R[${i}][${j}]`)}\n}`;
  });
  const printed = cpp(`${includes}\n#include <cstdio>\nint main() {\n${blocks.join('\n')}\n}\n`, TF2_STUB);
  assert.equal(printed.length, ROTATIONS.length);
  ROTATIONS.forEach(({ name, matrix }, k) => assertMatrix(printed[k], matrix, `tf2 C++, ${name}`));
});

/** three.js's column-major Matrix4 elements to the 3 × 3 rows. */
const rowsOf4 = (e) => [0, 1, 2].map((i) => [0, 1, 2].map((j) => e[4 * j + i]));
const rowsOf3 = (e) => [0, 1, 2].map((i) => [0, 1, 2].map((j) => e[3 * j + i]));

test('three.js: the snippet run with THREE sets object.quaternion to the input', () => {
  for (const { name, quaternion, matrix, ...r } of ROTATIONS) {
    const object = new THREE.Object3D();
    vm.runInNewContext(codeFor('three', { quaternion, matrix, ...r }), { THREE, object });
    const q = object.quaternion;
    assertExact([q.x, q.y, q.z, q.w], xyzw(quaternion), `three.js, ${name}: object.quaternion`);
    const R = rowsOf4(new THREE.Matrix4().makeRotationFromQuaternion(q).elements);
    assertMatrix(R, matrix, `three.js, ${name}: makeRotationFromQuaternion`);
  }
});

test('gl-matrix: the snippet run with quat gives the input (array type Array, as its comment says)', () => {
  glMatrix.setMatrixArrayType(Array);
  for (const { name, quaternion, matrix, ...r } of ROTATIONS) {
    const q = vm.runInNewContext(`${codeFor('glmatrix', { quaternion, matrix, ...r })}\nq;`, { quat });
    assertExact([...q], xyzw(quaternion), `gl-matrix, ${name}: q`);
    const R = rowsOf3(mat3.fromQuat(mat3.create(), q));
    assertMatrix(R, matrix, `gl-matrix, ${name}: mat3.fromQuat`);
  }
});

// ------------------------------------------------- read number by number

test('MATLAB: R as written is the input row for row (not transposed), and q is w, x, y, z of the same rotation', () => {
  for (const { name, quaternion, matrix, ...r } of ROTATIONS) {
    const code = codeFor('matlab', { quaternion, matrix, ...r });
    const Rtext = code.match(/^R = \[([^\]]*)\];$/m);
    assert.ok(Rtext, `a line R = [...];\n${code}`);
    const R = Rtext[1].split(';').map((row) => row.trim().split(/\s+/).map(Number));
    assert.equal(R.length, 3);
    R.forEach((row, i) => assertExact(row, matrix[i], `MATLAB, ${name}: row ${i} of R`));
    const qtext = code.match(/^q = quaternion\(([^)]*)\);$/m);
    assert.ok(qtext, `a line q = quaternion(...);\n${code}`);
    const q = qtext[1].split(',').map(Number);
    assertExact(q, quaternion, `MATLAB, ${name}: quaternion(w, x, y, z)`);
    // rotmat(q, 'point') is the matrix of the textbook formula: R agrees with q.
    assertMatrix(matrixOf(q), R, `MATLAB, ${name}: R against q`);
  }
});

test('ROS YAML: orientation x, y, z, w read by name are the input', () => {
  for (const { name, quaternion, matrix, ...r } of ROTATIONS) {
    const code = codeFor('ros', { quaternion, matrix, ...r });
    const lines = code.split('\n');
    assert.equal(lines[0], 'orientation:');
    const fields = Object.fromEntries(lines.slice(1).map((line) => {
      const m = line.match(/^ {2}([xyzw]): (\S+)$/);
      assert.ok(m, `a field line: ${JSON.stringify(line)}`);
      return [m[1], Number(m[2])];
    }));
    assert.deepEqual(Object.keys(fields).sort(), ['w', 'x', 'y', 'z']);
    assertExact([fields.w, fields.x, fields.y, fields.z], quaternion, `ROS YAML, ${name}`);
  }
});

test('JSON: rotcalc reads its own snippet back to the same rotation', () => {
  for (const { name, r: rotation, ...r } of ROTATIONS) {
    const json = JSON.parse(codeFor('json', r));
    assertExact(json.quaternion, r.quaternion, `JSON, ${name}: quaternion [w, x, y, z]`);
    assert.ok(Rotation.fromQuaternion(json.quaternion).equals(rotation), name);
  }
});

// ------------------------------------------- with a change of convention
// The page passes frames.change(from, to) with the names and, for the targets
// that compute nothing, the facade's R'. Every expectation below is derived
// by hand from the conventions' axes (docs/API.md), never from rotcalc:
// ros: world x east, y north, z up; body x forward, y left, z up; at rest the
// body faces east. ned: world x north, y east, z down; body x forward, y right,
// z down. unity (left-handed): x right, y up, z forward, for world and body.

const H = Math.SQRT1_2;
const deg = { degrees: true };
// P and Q: v_to = P v_from. ros -> ned: world (e, n, u) -> (n, e, -u); body (f, l, u) -> (f, -l, -u).
// ros -> unity: (f, l, u) -> (right, up, forward) = (-l, u, f), for world and body alike.
const P_ROS_NED = [[0, 1, 0], [1, 0, 0], [0, 0, -1]];
const Q_ROS_NED = [[1, 0, 0], [0, -1, 0], [0, 0, -1]];
const P_ROS_UNITY = [[0, -1, 0], [0, 0, 1], [1, 0, 0]];
const CONVERSIONS = [
  // At rest in ros the body faces east: in ned forward is east (its y), right is
  // south (-x), down is its z: columns (0, 1, 0), (-1, 0, 0), (0, 0, 1), a yaw of +90°.
  { name: 'ros identity -> ned', from: 'ros', to: 'ned', r: Rotation.identity(),
    P: P_ROS_NED, Q: Q_ROS_NED, matrix: [[0, -1, 0], [1, 0, 0], [0, 0, 1]], quaternion: [H, 0, 0, H] },
  // Yaw +90° in ros faces north: forward = north, right = east, down = down, ned's axes: the identity.
  { name: 'ros yaw +90° -> ned', from: 'ros', to: 'ned', r: Rotation.fromEuler('ZYX', [90, 0, 0], deg),
    P: P_ROS_NED, Q: Q_ROS_NED, matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], quaternion: [1, 0, 0, 0] },
  // Roll +90° in ros: forward = east, left = up, up = south. In ned: forward = east (0, 1, 0),
  // right = down (0, 0, 1), down = north (1, 0, 0): 120° about (1, 1, 1), q = (1/2, 1/2, 1/2, 1/2).
  { name: 'ros roll +90° -> ned', from: 'ros', to: 'ned', r: Rotation.fromAngleAxis(90, [1, 0, 0], deg),
    P: P_ROS_NED, Q: Q_ROS_NED, matrix: [[0, 0, 1], [1, 0, 0], [0, 1, 0]], quaternion: [0.5, 0.5, 0.5, 0.5] },
  // Yaw +90° in ros: forward = left (+y), left = back, up = up. In unity's (right, up, forward) = (-y, z, x):
  // body right = +x -> (0, 0, 1), up -> (0, 1, 0), forward = +y -> (-1, 0, 0): Ry(-90°),
  // q = (cos 45°, 0, -sin 45°, 0): left-handed unity says -90° about up.
  { name: 'ros yaw +90° -> unity', from: 'ros', to: 'unity', r: Rotation.fromEuler('ZYX', [90, 0, 0], deg),
    P: P_ROS_UNITY, Q: P_ROS_UNITY, matrix: [[0, 0, -1], [0, 1, 0], [1, 0, 0]], quaternion: [H, 0, -H, 0] },
].map((c) => {
  const after = c.r.changeBasis(c.from, c.to);
  const change = {
    ...frames.change(c.from, c.to), from: c.from, to: c.to,
    result: { quaternion: after.toQuaternion(), json: after.toJSON(), rpy: after.toEuler('xyz').angles },
  };
  return { ...c, input: { ...input(c.r), change } };
});

test('converted snippets write P and Q as exact integers and the formula; without a change nothing is added', () => {
  for (const c of CONVERSIONS) {
    for (const { id } of FORMATS) {
      const code = codeFor(id, c.input);
      if (id !== 'json') {
        assert.match(code, new RegExp(`${c.from} -> ${c.to}: R' = P R Q\\^T`), `${id}, ${c.name}: the formula`);
      }
      // P and Q as integers, in the target's own way of writing a matrix row by row.
      for (const M of [c.P, c.Q]) {
        const forms = [JSON.stringify(M), JSON.stringify(M).replace(/,/g, ', '), M.flat().join(', '), M.map((row) => row.join(' ')).join('; '),
          M.map((row) => [...row, 0].join(', ')).join(',  ')];
        assert.ok(forms.some((f) => code.includes(f)), `${id}, ${c.name}: ${JSON.stringify(M)} written exactly\n${code}`);
      }
      assert.doesNotMatch(codeFor(id, { ...c.input, change: null }), /P R Q|\bP =|P @/, `${id} without a change`);
    }
    assert.ok(codeFor('scipy', c.input).includes(`P = np.array(${JSON.stringify(c.P).replace(/,/g, ', ')})`), c.name);
    assert.ok(codeFor('scipy', c.input).includes(`Q = np.array(${JSON.stringify(c.Q).replace(/,/g, ', ')})`), c.name);
    assert.ok(codeFor('eigen', c.input).includes(`P << ${c.P.flat().join(', ')};`), c.name);
    assert.ok(codeFor('tf2cpp', c.input).includes(`const tf2::Matrix3x3 Q(${c.Q.flat().join(', ')});`), c.name);
  }
  // P = Q is said to be a conjugation; the left-handed change says det = -1 and the pseudovector rule.
  const unity = codeFor('numpy', CONVERSIONS[3].input);
  assert.match(unity, /P = Q: a conjugation/);
  assert.match(unity, /det P = det Q = -1[^]*v' = det\(P\) P v/);
  assert.doesNotMatch(codeFor('numpy', CONVERSIONS[0].input), /conjugation|det P/);
});

test('converted SciPy, NumPy and tf2 Python run in /usr/bin/python3 and give R\' as derived by hand', () => {
  const jobs = CONVERSIONS.flatMap((c) => [
    { code: codeFor('scipy', c.input), result: '[r.as_matrix().tolist(), r.as_quat().tolist()]' },
    { code: codeFor('numpy', c.input), result: '[R.tolist(), P.tolist(), Q.tolist()]' },
    { code: codeFor('tf2py', c.input), result: '[[q.x, q.y, q.z, q.w], R.tolist()]' },
  ]);
  const results = python(jobs);
  CONVERSIONS.forEach((c, k) => {
    const [scipy, numpy, tf2py] = results.slice(3 * k, 3 * k + 3);
    assertMatrix(scipy[0], c.matrix, `SciPy, ${c.name}`);
    assertQuaternion(scipy[1], xyzw(c.quaternion), `SciPy, ${c.name}: as_quat`);
    // A signed permutation on both sides only moves and negates entries of R: exact.
    assertMatrix(numpy[0], c.matrix, `NumPy, ${c.name}: P R Q^T`);
    assert.deepEqual([numpy[1], numpy[2]], [c.P, c.Q], `NumPy, ${c.name}: P and Q`);
    assertQuaternion(tf2py[0], xyzw(c.quaternion), `tf2 Python, ${c.name}: Quaternion fields`);
    assertMatrix(tf2py[1], c.matrix, `tf2 Python, ${c.name}`);
  });
});

test('converted NumPy with a pasted translation moves it as a world vector, t\' = P t', () => {
  const c = CONVERSIONS[0];
  // (1, 2, 3) in ros (east 1, north 2, up 3) is (north 2, east 1, down -3) in ned.
  const [[T]] = [python([{ code: codeFor('numpy', { ...c.input, translation: [1, 2, 3] }), result: '[T.tolist()]' }])[0]];
  assert.deepEqual(T, [[0, -1, 0, 2], [1, 0, 0, 1], [0, 0, 1, -3], [0, 0, 0, 1]]);
});

// tf2's Matrix3x3 beyond the quaternion constructor: the 9-number row-major
// constructor, the product, transpose and getRotation, as in tf2/LinearMath.
const TF2_STUB_CHANGE = {
  ...TF2_STUB,
  'tf2/LinearMath/Matrix3x3.h': `#pragma once
#include <array>
#include <Eigen/Geometry>
#include "tf2/LinearMath/Quaternion.h"
namespace tf2 {
class Matrix3x3 {
 public:
  explicit Matrix3x3(const Quaternion& q) {
    const Eigen::Matrix3d m = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rows_[i][j] = m(i, j);
  }
  Matrix3x3(double xx, double xy, double xz, double yx, double yy, double yz, double zx, double zy, double zz)
      : rows_{{{xx, xy, xz}, {yx, yy, yz}, {zx, zy, zz}}} {}
  const std::array<double, 3>& operator[](int i) const { return rows_[i]; }
  Matrix3x3 transpose() const {
    return Matrix3x3(rows_[0][0], rows_[1][0], rows_[2][0], rows_[0][1], rows_[1][1], rows_[2][1], rows_[0][2], rows_[1][2], rows_[2][2]);
  }
  Matrix3x3 operator*(const Matrix3x3& b) const {
    Matrix3x3 c = *this;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c.rows_[i][j] = rows_[i][0] * b[0][j] + rows_[i][1] * b[1][j] + rows_[i][2] * b[2][j];
    return c;
  }
  void getRotation(Quaternion& q) const {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = rows_[i][j];
    const Eigen::Quaterniond e(m);
    q = Quaternion(e.x(), e.y(), e.z(), e.w());
  }
 private:
  std::array<std::array<double, 3>, 3> rows_;
};
}  // namespace tf2
`,
};

test('converted Eigen and tf2 C++ compile and run with g++; R and the converted q are as derived by hand', () => {
  const block = (id, at) => CONVERSIONS.map((c) => `{\n${cppParts(codeFor(id, c.input)).body}\n${PRINT_R(at)}\n` +
    `std::printf("%.17g %.17g %.17g %.17g 0 0 0 0 0\\n", q.w(), q.x(), q.y(), q.z());\n}`).join('\n');
  const check = (printed, what) => {
    assert.equal(printed.length, 2 * CONVERSIONS.length);
    CONVERSIONS.forEach((c, k) => {
      assertMatrix(printed[2 * k], c.matrix, `${what}, ${c.name}: R`);
      assertQuaternion(printed[2 * k + 1].flat().slice(0, 4), c.quaternion, `${what}, ${c.name}: q (w, x, y, z)`);
    });
  };
  const eigen = cppParts(codeFor('eigen', CONVERSIONS[0].input)).includes;
  check(cpp(`${eigen}\n#include <cstdio>\nint main() {\n${block('eigen', (i, j) => `R(${i}, ${j})`)}\n}\n`), 'Eigen');
  const tf2 = cppParts(codeFor('tf2cpp', CONVERSIONS[0].input)).includes;
  check(cpp(`${tf2}\n#include <cstdio>\nint main() {\n${block('tf2cpp', (i, j) => `R[${i}][${j}]`)}\n}\n`, TF2_STUB_CHANGE), 'tf2 C++');
});

test('converted three.js and gl-matrix run in Node and give q\' as derived by hand', () => {
  glMatrix.setMatrixArrayType(Array);
  for (const c of CONVERSIONS) {
    const object = new THREE.Object3D();
    vm.runInNewContext(codeFor('three', c.input), { THREE, object });
    const q = object.quaternion;
    assertQuaternion([q.x, q.y, q.z, q.w], xyzw(c.quaternion), `three.js, ${c.name}`);
    assertMatrix(rowsOf4(new THREE.Matrix4().makeRotationFromQuaternion(q).elements), c.matrix, `three.js, ${c.name}: its matrix`);
    const g = vm.runInNewContext(`${codeFor('glmatrix', c.input)}\nq;`, { quat, mat3 });
    assertQuaternion([...g], xyzw(c.quaternion), `gl-matrix, ${c.name}`);
  }
});

test('converted MATLAB: R, P and Q read back exactly, and P * R * Q\' is R\' as derived by hand', () => {
  const read = (code, name) => {
    const m = code.match(new RegExp(`^${name} = \\[([^\\]]*)\\];$`, 'm'));
    assert.ok(m, `a line ${name} = [...];\n${code}`);
    return m[1].split(';').map((row) => row.trim().split(/\s+/).map(Number));
  };
  const times = (a, b) => a.map((row) => b[0].map((_, j) => row.reduce((sum, v, k) => sum + v * b[k][j], 0)));
  for (const c of CONVERSIONS) {
    const code = codeFor('matlab', c.input);
    const R = read(code, 'R');
    R.forEach((row, i) => assertExact(row, c.input.matrix[i], `MATLAB, ${c.name}: row ${i} of R`));
    assert.deepEqual([read(code, 'P'), read(code, 'Q')], [c.P, c.Q], `MATLAB, ${c.name}: P and Q`);
    assert.match(code, /^R = P \* R \* Q';$/m);
    assert.match(code, /^q = quaternion\(R, 'rotmat', 'point'\);$/m);
    // What MATLAB does with the lines above.
    const Qt = c.Q[0].map((_, j) => c.Q.map((row) => row[j]));
    assertMatrix(times(times(c.P, R), Qt), c.matrix, `MATLAB, ${c.name}: P R Q'`);
  }
});

test('converted ROS YAML, URDF and JSON show R\' (they compute nothing) with P, Q and the rotation before', () => {
  const urdfJobs = [];
  for (const c of CONVERSIONS) {
    const yaml = codeFor('ros', c.input);
    const fields = Object.fromEntries([...yaml.matchAll(/^ {2}([xyzw]): (\S+)$/gm)].map((m) => [m[1], Number(m[2])]));
    assertQuaternion([fields.w, fields.x, fields.y, fields.z], c.quaternion, `ROS YAML, ${c.name}`);
    assert.ok(yaml.includes(`# P = ${JSON.stringify(c.P).replace(/,/g, ', ')}`), `ROS YAML, ${c.name}: P\n${yaml}`);
    assert.match(yaml, new RegExp(`# in ${c.from}: x `));
    const json = JSON.parse(codeFor('json', c.input));
    assertQuaternion(json.quaternion, c.quaternion, `JSON, ${c.name}`);
    assert.deepEqual([json.changeBasis.P, json.changeBasis.Q, json.changeBasis.formula], [c.P, c.Q, "R' = P R Q^T"]);
    assertExact(json.changeBasis.quaternionBefore, c.input.quaternion, `JSON, ${c.name}: before`);
    const urdf = codeFor('urdf', c.input);
    assert.match(urdf, /P = \[\[/);
    const rpy = urdf.match(/<origin xyz="0 0 0" rpy="([^"]*)"\/>/)[1].split(' ').map(Number);
    urdfJobs.push({
      code: `from scipy.spatial.transform import Rotation\nS = Rotation.from_euler('xyz', ${JSON.stringify(rpy)}).as_matrix()`,
      result: 'S.tolist()',
    });
  }
  python(urdfJobs).forEach((S, k) => assertMatrix(S, CONVERSIONS[k].matrix, `URDF, ${CONVERSIONS[k].name}: rpy of R'`));
});
