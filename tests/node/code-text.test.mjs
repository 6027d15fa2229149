// "Copy as code" as text: each snippet written out in full, by hand, for one
// rotation given by hand, so that a changed order, a dropped comment line, a
// lost translation or a "-0" shows at once. (code.test.mjs runs each snippet
// by its target and compares the numbers; this file needs no WASM, no Python.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { FORMATS, codeFor } from '../../web/code.mjs';

// q = (w, x, y, z) = (0.5, 0.5, -0.5, 0.5): 120 degrees about (1, -1, 1)/sqrt(3).
// R by chapter eq. 1.17 with these components (every entry 0 or +-1); the
// -0 entries are how a computed matrix may hold its zeros.
const r = {
  quaternion: [0.5, 0.5, -0.5, 0.5],
  matrix: [[0, -1, -0], [-0, 0, -1], [1, 0, 0]],
  json: { quaternion: [0.5, 0.5, -0.5, 0.5] },
  rpy: [-Math.PI / 2, -0, Math.PI / 2],
};
const withTranslation = { ...r, translation: [1.5, -0, -2] };

test('FORMATS: the ids, button texts and labels the page shows, in its order', () => {
  assert.deepEqual(FORMATS, [
    { id: 'scipy', short: 'SciPy', label: 'SciPy (Python)' },
    { id: 'numpy', short: 'NumPy', label: 'NumPy matrix (Python)' },
    { id: 'eigen', short: 'Eigen', label: 'Eigen (C++)' },
    { id: 'three', short: 'three.js', label: 'three.js' },
    { id: 'glmatrix', short: 'gl-matrix', label: 'gl-matrix' },
    { id: 'matlab', short: 'MATLAB', label: 'MATLAB' },
    { id: 'ros', short: 'ROS (x, y, z, w)', label: 'ROS (geometry_msgs/Quaternion, x, y, z, w)' },
    { id: 'tf2cpp', short: 'tf2 C++', label: 'ROS tf2 C++' },
    { id: 'tf2py', short: 'tf2 Python', label: 'ROS tf2 Python' },
    { id: 'urdf', short: 'URDF rpy', label: 'URDF rpy origin' },
    { id: 'json', short: 'JSON', label: 'JSON (rotcalc)' },
  ]);
});

const SNIPPETS = {
  scipy: `from scipy.spatial.transform import Rotation
# x, y, z, w (w last): the order every SciPy with Rotation reads
r = Rotation.from_quat([0.5, -0.5, 0.5, 0.5])`,
  numpy: `import numpy as np
# rotation matrix, row-major: R[i, j] is row i, column j;
# acts on column vectors: v2 = R @ v
R = np.array([[0, -1, 0],
              [0, 0, -1],
              [1, 0, 0]])`,
  eigen: `#include <Eigen/Geometry>
// Eigen::Quaterniond(w, x, y, z): the constructor takes w first,
// while q.coeffs() stores x, y, z, w.
Eigen::Quaterniond q(0.5, 0.5, -0.5, 0.5);
Eigen::Matrix3d R = q.toRotationMatrix();  // acts on column vectors`,
  three: `// THREE.Quaternion(x, y, z, w): w last.
const q = new THREE.Quaternion(0.5, -0.5, 0.5, 0.5);
object.quaternion.copy(q);`,
  glmatrix: `// gl-matrix quat is [x, y, z, w]: w last. It stores Float32Array (7 digits)
// unless glMatrix.setMatrixArrayType(Array) was called first.
const q = quat.fromValues(0.5, -0.5, 0.5, 0.5);`,
  matlab: `% rotation matrix, rows as written; acts on column vectors: v2 = R * v
R = [0 -1 0; 0 0 -1; 1 0 0];
% quaternion object (Navigation/Sensor Fusion Toolbox), w first
q = quaternion(0.5, 0.5, -0.5, 0.5);`,
  ros: `orientation:
  x: 0.5
  y: -0.5
  z: 0.5
  w: 0.5`,
  tf2cpp: `#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Matrix3x3.h>
// tf2::Quaternion(x, y, z, w): w last, as in geometry_msgs.
tf2::Quaternion q(0.5, -0.5, 0.5, 0.5);
// R[i][j] is row i, column j; acts on column vectors.
tf2::Matrix3x3 R(q);`,
  tf2py: `from geometry_msgs.msg import Quaternion
from scipy.spatial.transform import Rotation
# geometry_msgs/Quaternion fields x, y, z, w (w last), given by name;
# e.g. t.transform.rotation = q in a TransformStamped for tf2_ros.
q = Quaternion(x=0.5, y=-0.5, z=0.5, w=0.5)
# its matrix without tf_transformations (SciPy takes x, y, z, w, too):
R = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()`,
  urdf: `<!-- URDF rpy, radians: roll about the fixed x axis, then pitch about the
     fixed y, then yaw about the fixed z (extrinsic x, y, z):
     R = Rz(yaw) Ry(pitch) Rx(roll). -->
<origin xyz="0 0 0" rpy="-1.5707963267948966 0 1.5707963267948966"/>`,
  json: '{"quaternion":[0.5,0.5,-0.5,0.5]}',
};

test('each snippet, written out: the numbers in the order its comment states, zeros without a sign', () => {
  for (const { id } of FORMATS) assert.equal(codeFor(id, r), SNIPPETS[id], id);
});

test('a pasted transform keeps its translation in NumPy (T = [R t; 0 0 0 1]) and the URDF origin', () => {
  assert.equal(codeFor('numpy', withTranslation), `${SNIPPETS.numpy}
# the homogeneous transform it came with: T = [R t; 0 0 0 1]
T = np.array([[0, -1, 0, 1.5],
              [0, 0, -1, 0],
              [1, 0, 0, -2],
              [0, 0, 0, 1]])`);
  assert.equal(codeFor('urdf', withTranslation).split('\n')[3], '<origin xyz="1.5 0 -2" rpy="-1.5707963267948966 0 1.5707963267948966"/>');
  // Only those two: the quaternion snippets have no place for it.
  for (const id of ['scipy', 'eigen', 'three', 'glmatrix', 'matlab', 'ros', 'tf2cpp', 'tf2py', 'json']) {
    assert.equal(codeFor(id, withTranslation), SNIPPETS[id], id);
  }
});

test('the URDF snippet names what it needs and what it got; an unknown id names itself', () => {
  const { rpy, ...noRpy } = r;
  assert.equal(rpy.length, 3);
  assert.throws(() => codeFor('urdf', noRpy), {
    name: 'TypeError',
    message: "the URDF snippet needs rpy: [roll, pitch, yaw] in radians (r.toEuler('xyz').angles), got undefined",
  });
  assert.throws(() => codeFor('urdf', { ...noRpy, rpy: [1, 2] }), { name: 'TypeError', message: /, got \[1,2\]$/ });
  assert.throws(() => codeFor('urdf', { ...noRpy, rpy: { length: 3 } }), { name: 'TypeError', message: /, got \{"length":3\}$/ });
  assert.throws(() => codeFor('fortran', r), { name: 'RangeError', message: 'unknown code format "fortran"' });
});
