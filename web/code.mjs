// "Copy as code": the current rotation written for other tools, at full
// precision (String(x) is the shortest text that reads back to the same
// double in every one of these languages). Every order is stated in the
// snippet itself. Only text here; the numbers come from the facade.

const n = (x) => (x === 0 ? '0' : String(x)); // no "-0"
const join = (values) => values.map(n).join(', ');

export const FORMATS = [
  { id: 'scipy', short: 'SciPy', label: 'SciPy (Python)' },
  { id: 'eigen', short: 'Eigen', label: 'Eigen (C++)' },
  { id: 'three', short: 'three.js', label: 'three.js' },
  { id: 'glmatrix', short: 'gl-matrix', label: 'gl-matrix' },
  { id: 'matlab', short: 'MATLAB', label: 'MATLAB' },
  { id: 'ros', short: 'ROS (x, y, z, w)', label: 'ROS (geometry_msgs/Quaternion, x, y, z, w)' },
  { id: 'json', short: 'JSON', label: 'JSON (rotcalc)' },
];

/**
 * @param {string} id one of FORMATS
 * @param {{ quaternion: number[], matrix: number[][], json: object }} r
 *   quaternion [w, x, y, z] (canonical sign), matrix rows, the facade's toJSON()
 */
export function codeFor(id, { quaternion, matrix, json }) {
  const [w, x, y, z] = quaternion;
  switch (id) {
    case 'scipy':
      return [
        'from scipy.spatial.transform import Rotation',
        '# w, x, y, z with scalar_first=True (SciPy 1.14 or later); older SciPy',
        `# takes x, y, z, w: Rotation.from_quat([${join([x, y, z, w])}])`,
        `r = Rotation.from_quat([${join([w, x, y, z])}], scalar_first=True)`,
      ].join('\n');
    case 'eigen':
      return [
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
        '// gl-matrix quat is [x, y, z, w]: w last.',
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
    case 'json':
      return JSON.stringify(json);
    default:
      throw new RangeError(`unknown code format ${JSON.stringify(id)}`);
  }
}
