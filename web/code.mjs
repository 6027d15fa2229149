// "Copy as code": the current rotation written for other tools, at full
// precision (String(x) is the shortest text that reads back to the same
// double in every one of these languages). Every order is stated in the
// snippet itself. Only text here; the numbers come from the facade.

const n = (x) => (x === 0 ? '0' : String(x)); // no "-0"
const join = (values) => values.map(n).join(', ');
// "<!--" written whole in this file would reach the page's inline script,
// where HTML reads it as the start of a comment; joined at run time it does not.
const XML_COMMENT = ['<', '!--'].join('');
const rows = (matrix) => matrix.map((row) => `[${join(row)}]`).join(',\n              ');

export const FORMATS = [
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
];

/**
 * @param {string} id one of FORMATS
 * @param {{ quaternion: number[], matrix: number[][], json: object, rpy?: number[] }} r
 *   quaternion: [w, x, y, z] (canonical sign), r.toQuaternion();
 *   matrix: its rows, r.toMatrix();
 *   json: the facade's r.toJSON();
 *   rpy: [roll, pitch, yaw] in radians, r.toEuler('xyz').angles (extrinsic
 *   x, y, z, which is URDF's rpy); needed by 'urdf' only;
 *   translation: optional [tx, ty, tz] of a pasted homogeneous transform,
 *   kept in the URDF origin and as NumPy's 4x4 T.
 *   change: optional coordinate-convention change (frames.change(from, to)
 *   with from, to and, for the targets that compute nothing (ROS YAML,
 *   URDF, JSON), result: the same fields of r.changeBasis(from, to)). The
 *   snippet then writes P and Q as literal matrices and computes
 *   R' = P R Q^T in its own language (those three show R' and say so).
 * @returns {string} the snippet
 */
export function codeFor(id, r) {
  return r.change ? converted(id, r) : plain(id, r);
}

function plain(id, { quaternion, matrix, json, rpy, translation = null }) {
  const [w, x, y, z] = quaternion;
  switch (id) {
    case 'scipy':
      return [
        'from scipy.spatial.transform import Rotation',
        '# x, y, z, w (w last): the order every SciPy with Rotation reads',
        `r = Rotation.from_quat([${join([x, y, z, w])}])`,
      ].join('\n');
    case 'numpy':
      return [
        'import numpy as np',
        '# rotation matrix, row-major: R[i, j] is row i, column j;',
        '# acts on column vectors: v2 = R @ v',
        `R = np.array([${rows(matrix)}])`,
        ...(translation ? [
          '# the homogeneous transform it came with: T = [R t; 0 0 0 1]',
          `T = np.array([${rows([...matrix.map((row, i) => [...row, translation[i]]), [0, 0, 0, 1]])}])`,
        ] : []),
      ].join('\n');
    case 'eigen':
      return [
        '#include <Eigen/Geometry>',
        '// Eigen::Quaterniond(w, x, y, z): the constructor takes w first,',
        '// while q.coeffs() stores x, y, z, w.',
        `Eigen::Quaterniond q(${join([w, x, y, z])});`,
        'Eigen::Matrix3d R = q.toRotationMatrix();  // acts on column vectors',
      ].join('\n');
    case 'three':
      return [
        '// THREE.Quaternion(x, y, z, w): w last.',
        `const q = new THREE.Quaternion(${join([x, y, z, w])});`,
        'object.quaternion.copy(q);',
      ].join('\n');
    case 'glmatrix':
      return [
        '// gl-matrix quat is [x, y, z, w]: w last. It stores Float32Array (7 digits)',
        '// unless glMatrix.setMatrixArrayType(Array) was called first.',
        `const q = quat.fromValues(${join([x, y, z, w])});`,
      ].join('\n');
    case 'matlab':
      return [
        '% rotation matrix, rows as written; acts on column vectors: v2 = R * v',
        `R = [${matrix.map((row) => row.map(n).join(' ')).join('; ')}];`,
        '% quaternion object (Navigation/Sensor Fusion Toolbox), w first',
        `q = quaternion(${join([w, x, y, z])});`,
      ].join('\n');
    case 'ros':
      return ['orientation:', `  x: ${n(x)}`, `  y: ${n(y)}`, `  z: ${n(z)}`, `  w: ${n(w)}`].join('\n');
    case 'tf2cpp':
      return [
        '#include <tf2/LinearMath/Quaternion.h>',
        '#include <tf2/LinearMath/Matrix3x3.h>',
        '// tf2::Quaternion(x, y, z, w): w last, as in geometry_msgs.',
        `tf2::Quaternion q(${join([x, y, z, w])});`,
        '// R[i][j] is row i, column j; acts on column vectors.',
        'tf2::Matrix3x3 R(q);',
      ].join('\n');
    case 'tf2py':
      return [
        'from geometry_msgs.msg import Quaternion',
        'from scipy.spatial.transform import Rotation',
        '# geometry_msgs/Quaternion fields x, y, z, w (w last), given by name;',
        '# e.g. t.transform.rotation = q in a TransformStamped for tf2_ros.',
        `q = Quaternion(x=${n(x)}, y=${n(y)}, z=${n(z)}, w=${n(w)})`,
        '# its matrix without tf_transformations (SciPy takes x, y, z, w, too):',
        'R = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()',
      ].join('\n');
    case 'urdf': {
      if (!Array.isArray(rpy) || rpy.length !== 3) {
        throw new TypeError(`the URDF snippet needs rpy: [roll, pitch, yaw] in radians (r.toEuler('xyz').angles), got ${JSON.stringify(rpy)}`);
      }
      return [
        `${XML_COMMENT} URDF rpy, radians: roll about the fixed x axis, then pitch about the`,
        '     fixed y, then yaw about the fixed z (extrinsic x, y, z):',
        '     R = Rz(yaw) Ry(pitch) Rx(roll). -->',
        `<origin xyz="${(translation ?? [0, 0, 0]).map(n).join(' ')}" rpy="${rpy.map(n).join(' ')}"/>`,
      ].join('\n');
    }
    case 'json':
      return JSON.stringify(json);
    default:
      throw new RangeError(`unknown code format ${JSON.stringify(id)}`);
  }
}

// ------------------------------------------------ with a change of convention

/** Rows of a matrix as "[a, b, c], [d, e, f], ..." (signed permutations print as 0, 1, -1). */
const nested = (m) => `[${m.map((row) => `[${join(row)}]`).join(', ')}]`;
const flat = (m) => join(m.flat());

/**
 * The comment lines every converted snippet starts its conversion with:
 * the formula with the conventions' names, and what P = Q or det P = -1 means.
 */
function why(c) {
  const lines = [
    `${c.from} -> ${c.to}: R' = P R Q^T, P re-expresses the world's coordinates`,
    `(v_${c.to} = P v_${c.from}) and Q the body's (R takes body to world coordinates).`,
  ];
  if (c.conjugation) lines.push('Here P = Q: a conjugation, R\' = P R P^T.');
  if (c.determinantP < 0) {
    lines.push('det P = det Q = -1: the handedness changes, so R\' is still a rotation and the',
      'quaternion\'s vector part turns as a pseudovector, v\' = det(P) P v.');
  }
  return lines;
}

function converted(id, { quaternion, matrix, rpy, translation = null, change: c }) {
  const [w, x, y, z] = quaternion;
  const comment = (prefix) => why(c).map((line) => `${prefix} ${line}`);
  const result = c.result;
  switch (id) {
    case 'scipy':
      return [
        'import numpy as np',
        'from scipy.spatial.transform import Rotation',
        '# x, y, z, w (w last): the order every SciPy with Rotation reads',
        `r = Rotation.from_quat([${join([x, y, z, w])}])  # in ${c.from}`,
        ...comment('#'),
        `P = np.array(${nested(c.P)})`,
        `Q = np.array(${nested(c.Q)})`,
        `r = Rotation.from_matrix(P @ r.as_matrix() @ Q.T)  # in ${c.to}`,
      ].join('\n');
    case 'numpy':
      return [
        'import numpy as np',
        '# rotation matrix, row-major: R[i, j] is row i, column j;',
        '# acts on column vectors: v2 = R @ v',
        `R = np.array([${rows(matrix)}])  # in ${c.from}`,
        ...comment('#'),
        `P = np.array(${nested(c.P)})`,
        `Q = np.array(${nested(c.Q)})`,
        `R = P @ R @ Q.T  # in ${c.to}`,
        ...(translation ? [
          '# the translation it came with is a world vector: t\' = P t',
          `t = P @ np.array([${join(translation)}])`,
          '# the homogeneous transform: T = [R t; 0 0 0 1]',
          'T = np.eye(4)',
          'T[:3, :3] = R',
          'T[:3, 3] = t',
        ] : []),
      ].join('\n');
    case 'eigen':
      return [
        '#include <Eigen/Geometry>',
        '// Eigen::Quaterniond(w, x, y, z): the constructor takes w first,',
        '// while q.coeffs() stores x, y, z, w.',
        `Eigen::Quaterniond q(${join([w, x, y, z])});  // in ${c.from}`,
        ...comment('//'),
        '// The comma initializer reads row by row.',
        'Eigen::Matrix3d P, Q;',
        `P << ${flat(c.P)};`,
        `Q << ${flat(c.Q)};`,
        `Eigen::Matrix3d R = P * q.toRotationMatrix() * Q.transpose();  // in ${c.to}, acts on column vectors`,
        'q = Eigen::Quaterniond(R);',
      ].join('\n');
    case 'three': {
      const four = (m) => [...m.map((row) => join([...row, 0])), '0, 0, 0, 1'].join(',  ');
      return [
        '// THREE.Quaternion(x, y, z, w): w last.',
        `const q = new THREE.Quaternion(${join([x, y, z, w])}); // in ${c.from}`,
        ...comment('//'),
        '// Matrix4.set takes the entries row by row.',
        `const P = new THREE.Matrix4().set(${four(c.P)});`,
        `const Q = new THREE.Matrix4().set(${four(c.Q)});`,
        'const R = new THREE.Matrix4().makeRotationFromQuaternion(q).premultiply(P).multiply(Q.clone().transpose());',
        `q.setFromRotationMatrix(R); // in ${c.to}`,
        'object.quaternion.copy(q);',
      ].join('\n');
    }
    case 'glmatrix':
      return [
        '// gl-matrix quat is [x, y, z, w]: w last. It stores Float32Array (7 digits)',
        '// unless glMatrix.setMatrixArrayType(Array) was called first.',
        `const q = quat.fromValues(${join([x, y, z, w])}); // in ${c.from}`,
        ...comment('//'),
        '// mat3.fromValues reads column by column: transposed, P and Q are as written, row by row.',
        `const P = mat3.transpose(mat3.create(), mat3.fromValues(${flat(c.P)}));`,
        `const Q = mat3.transpose(mat3.create(), mat3.fromValues(${flat(c.Q)}));`,
        'const R = mat3.fromQuat(mat3.create(), q);',
        'mat3.multiply(R, P, R); // P R',
        'mat3.multiply(R, R, mat3.transpose(mat3.create(), Q)); // P R Q^T',
        `quat.normalize(q, quat.fromMat3(q, R)); // in ${c.to}`,
      ].join('\n');
    case 'matlab':
      return [
        `% rotation matrix in ${c.from}, rows as written; acts on column vectors: v2 = R * v`,
        `R = [${matrix.map((row) => row.map(n).join(' ')).join('; ')}];`,
        ...comment('%'),
        `P = [${c.P.map((row) => row.map(n).join(' ')).join('; ')}];`,
        `Q = [${c.Q.map((row) => row.map(n).join(' ')).join('; ')}];`,
        `R = P * R * Q';`,
        `% quaternion object in ${c.to} (Navigation/Sensor Fusion Toolbox), w first`,
        "q = quaternion(R, 'rotmat', 'point');",
      ].join('\n');
    case 'ros': {
      const [rw, rx, ry, rz] = result.quaternion;
      return [
        ...comment('#'),
        `# P = ${nested(c.P)}`,
        `# Q = ${nested(c.Q)}`,
        `# in ${c.from}: x ${n(x)}, y ${n(y)}, z ${n(z)}, w ${n(w)}`,
        `# in ${c.to} (YAML computes nothing: R' as rotcalc computed it):`,
        'orientation:', `  x: ${n(rx)}`, `  y: ${n(ry)}`, `  z: ${n(rz)}`, `  w: ${n(rw)}`,
      ].join('\n');
    }
    case 'tf2cpp':
      return [
        '#include <tf2/LinearMath/Quaternion.h>',
        '#include <tf2/LinearMath/Matrix3x3.h>',
        '// tf2::Quaternion(x, y, z, w): w last, as in geometry_msgs.',
        `tf2::Quaternion q(${join([x, y, z, w])});  // in ${c.from}`,
        ...comment('//'),
        '// tf2::Matrix3x3(xx, xy, xz, yx, ...) takes the entries row by row.',
        `const tf2::Matrix3x3 P(${flat(c.P)});`,
        `const tf2::Matrix3x3 Q(${flat(c.Q)});`,
        `// R[i][j] is row i, column j; acts on column vectors; in ${c.to}.`,
        'tf2::Matrix3x3 R = P * tf2::Matrix3x3(q) * Q.transpose();',
        'R.getRotation(q);',
      ].join('\n');
    case 'tf2py':
      return [
        'from geometry_msgs.msg import Quaternion',
        'import numpy as np',
        'from scipy.spatial.transform import Rotation',
        '# geometry_msgs/Quaternion fields x, y, z, w (w last), given by name;',
        '# e.g. t.transform.rotation = q in a TransformStamped for tf2_ros.',
        `q = Quaternion(x=${n(x)}, y=${n(y)}, z=${n(z)}, w=${n(w)})  # in ${c.from}`,
        '# its matrix without tf_transformations (SciPy takes x, y, z, w, too):',
        'R = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()',
        ...comment('#'),
        `P = np.array(${nested(c.P)})`,
        `Q = np.array(${nested(c.Q)})`,
        `R = P @ R @ Q.T  # in ${c.to}`,
        'x, y, z, w = Rotation.from_matrix(R).as_quat()',
        'q = Quaternion(x=x, y=y, z=z, w=w)',
      ].join('\n');
    case 'urdf': {
      if (!Array.isArray(result.rpy) || result.rpy.length !== 3 || !Array.isArray(rpy) || rpy.length !== 3) {
        throw new TypeError(`the URDF snippet needs rpy: [roll, pitch, yaw] in radians (r.toEuler('xyz').angles) before and after the change, got ${JSON.stringify([rpy, result.rpy])}`);
      }
      return [
        `${XML_COMMENT} URDF rpy, radians: roll about the fixed x axis, then pitch about the`,
        '     fixed y, then yaw about the fixed z (extrinsic x, y, z):',
        '     R = Rz(yaw) Ry(pitch) Rx(roll).',
        ...why(c).map((line) => `     ${line}`),
        `     P = ${nested(c.P)}, Q = ${nested(c.Q)}.`,
        `     In ${c.from}: rpy="${rpy.map(n).join(' ')}"; below, in ${c.to}`,
        '     (URDF computes nothing: R\' as rotcalc computed it).',
        ...(translation ? [`     xyz is the translation as pasted, in ${c.from}'s axes: in ${c.to}'s it is P xyz.`] : []),
        '-->',
        `<origin xyz="${(translation ?? [0, 0, 0]).map(n).join(' ')}" rpy="${result.rpy.map(n).join(' ')}"/>`,
      ].join('\n');
    }
    case 'json':
      return JSON.stringify({
        ...result.json,
        changeBasis: { from: c.from, to: c.to, formula: "R' = P R Q^T", P: c.P, Q: c.Q, quaternionBefore: quaternion },
      });
    default:
      throw new RangeError(`unknown code format ${JSON.stringify(id)}`);
  }
}
