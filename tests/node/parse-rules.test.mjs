// The shared parser's rules one by one, each pinned where it changes its
// answer: the nesting and length limits on both sides, the number scanner's
// edge cases, the significant-digit count, expressions and their messages,
// units, the shapes that tell formats apart, and the copy-as-code snippets
// of other tools read back (each with the spacing variations people type).
// Expected values are written by hand from the rules in parse.mjs's comments
// and docs/API.md.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  MAX_TEXT_LENGTH, parseExpression, parseNumber, parseNumbers, parseRotationText as read, significantDigits,
} from '../../src/js/parse.mjs';

const fails = (f, type, message) => assert.throws(f, (e) => {
  assert.equal(e.name, type);
  if (typeof message === 'string') assert.equal(e.message, message);
  else assert.match(e.message, message);
  return true;
});

test('bracket nesting: 64 levels of [ { ( are read, the 65th is refused where it opens; closers lower the depth', () => {
  for (const [open, close] of [['[', ']'], ['{', '}'], ['(', ')']]) {
    assert.deepEqual(parseNumbers(`${open.repeat(64)}1${close.repeat(64)}`).values, [1], open);
    fails(() => parseNumbers(`${open.repeat(65)}1${close.repeat(65)}`), 'SyntaxError',
      'the text nests brackets more than 64 levels deep (at character 65); a rotation needs at most 4');
    // A closed bracket no longer counts: 100 lists side by side are 1 deep.
    assert.equal(parseNumbers(`${open}1${close}`.repeat(100)).values.length, 100, open);
  }
  fails(() => read(`x${'[{('.repeat(22)}1`), 'SyntaxError', /more than 64 levels deep \(at character 66\)/);
  // Closers before any opener are not credit for later openers.
  fails(() => parseNumbers(`${']'.repeat(10)}${'['.repeat(65)}1`), 'SyntaxError', /at character 75\)/);
  assert.deepEqual(parseNumbers(`${']'.repeat(10)}${'['.repeat(64)}1`).values, [1]);
});

test('text length: 10^6 characters are read, one more is refused, naming what was too long', () => {
  assert.equal(MAX_TEXT_LENGTH, 1_000_000);
  // At the limit the text is read (parseNumber: the check, then a trim; the
  // list readers run the same check first, and a long scan here would only
  // slow the mutation runs down).
  const longest = `1${' '.repeat(MAX_TEXT_LENGTH - 1)}`;
  assert.equal(parseNumber(longest), 1);
  const over = `${longest} `;
  fails(() => parseNumbers(over), 'RangeError', 'the text is 1000001 characters long; the longest accepted is 1000000');
  fails(() => read(over), 'RangeError', 'the text is 1000001 characters long; the longest accepted is 1000000');
  fails(() => parseNumber(over, 'angle'), 'RangeError', 'angle is 1000001 characters long; the longest accepted is 1000000');
  fails(() => parseExpression(over), 'RangeError', 'the expression is 1000001 characters long; the longest accepted is 1000000');
});

test('decimal numbers: what the scanner takes as one number, and what it does not', () => {
  const numbers = {
    '1': 1, '-1': -1, '+1': 1, '1.': 1, '.5': 0.5, '-.5': -0.5, '+.5': 0.5, '1.5': 1.5, '1e3': 1000, '1E3': 1000,
    '1e+3': 1000, '1e-3': 0.001, '1.e3': 1000, '-2.5E-1': -0.25, '007': 7,
  };
  for (const [text, value] of Object.entries(numbers)) assert.equal(parseNumber(text), value, text);
  for (const text of ['.', '-', '+', '-.', '+.', '1e', '1e+', '1E-', 'e5', '1.5.5', '--1', '1e5e5', '1x', '0x10', '1e3.5']) {
    fails(() => parseNumber(text), 'SyntaxError', `value is not a number: ${JSON.stringify(text)}`);
  }
  // In an expression the number ends where its digits do.
  assert.equal(parseExpression('1e3*2'), 2000);
  assert.equal(parseExpression('2e1-1'), 19);
  assert.equal(parseExpression('.5*2'), 1);
});

test('significant digits: first non-zero digit to last digit, the exponent aside; null for what is no number', () => {
  const table = {
    '0.7071': 4, '0.70710': 5, '1.0e-3': 2, '100': 3, '0': 0, '0.000': 0, '-0.5': 1, ' 12.50 ': 4, '12': 2,
    '1E5': 1, '1.5e10': 2, '1.25E-10': 3, '007': 1, '10.01': 4, '+.050': 2, '\u22120.25': 2, '9': 1, '90': 2,
  };
  for (const [text, digits] of Object.entries(table)) assert.equal(significantDigits(text), digits, text);
  assert.equal(significantDigits(12), 2);
  for (const text of ['pi', '', '1e', 'x', '0.5°', '1/2']) assert.equal(significantDigits(text), null, text);
});

test('expressions: arithmetic, pi, roots, implicit products, white space', () => {
  const values = {
    '1+2': 3, '5-2': 3, '1-2+4': 3, '2*3': 6, '6/4': 1.5, '2×3': 6, '2·3': 6, '6÷4': 1.5, '-2': -2, '--2': 2, '+-2': -2,
    '(1+2)*3': 9, '2(1+1)': 4, '(2)': 2, 'PI': Math.PI, 'Pi/2': Math.PI / 2, 'π/4': Math.PI / 4, '3pi/4': (3 * Math.PI) / 4,
    'sqrt(4)': 2, 'SQRT(9)': 3, '√16': 4, '√√16': 2, '√(9)': 3, '2√2': 2 * Math.SQRT2, '√0': 0, 'sqrt(2)/2': Math.SQRT1_2,
    '1\t+ 2': 3, '1\n+2': 3, '1\r+2': 3, ' 2 ': 2, '\u22121': -1, '1\u22122': -1,
  };
  for (const [text, value] of Object.entries(values)) assert.equal(parseExpression(text), value, JSON.stringify(text));
  // Parentheses and roots that close free their level: 70 in a row, never more than 2 deep.
  assert.equal(parseExpression(Array(70).fill('(1)').join('*')), 1);
  assert.equal(parseExpression(Array(70).fill('sqrt(1)').join('*')), 1);
  assert.equal(parseExpression(Array(70).fill('√1').join('*')), 1);
  assert.equal(parseExpression('1', null), 1); // no options: radians
});

test('expressions: nesting and token limits, on both sides', () => {
  assert.equal(parseExpression(`${'('.repeat(64)}1${')'.repeat(64)}`), 1);
  fails(() => parseExpression(`${'('.repeat(65)}1${')'.repeat(65)}`), 'RangeError',
    `${JSON.stringify(`${'('.repeat(39)}…`)} nests deeper than 64 levels of parentheses or roots`);
  assert.equal(parseExpression(`${'√'.repeat(64)}1`), 1);
  fails(() => parseExpression(`${'√'.repeat(65)}1`), 'RangeError', /nests deeper than 64 levels of parentheses or roots$/);
  // 4096 tokens: "-" then 2048 ones joined by 2047 "+".
  const most = `-${Array(2048).fill('1').join('+')}`;
  assert.equal(parseExpression(most), 2046);
  fails(() => parseExpression(`-${most}`), 'RangeError',
    `${JSON.stringify(`--${'1+'.repeat(18)}1…`)} has more than 4096 numbers, names and operators; one expression needs a handful`);
});

test('expressions: each error names the place, what was found and what was expected', () => {
  const errors = [
    ['2$', 'SyntaxError', 'cannot read "$" at character 2 of "2$"'],
    ['(1 2)', 'SyntaxError', 'cannot read "2)" at character 4 of "(1 2)": expected a closing )'],
    ['(1', 'SyntaxError', 'cannot read the end of "(1": expected a closing )'],
    ['1 2', 'SyntaxError', 'cannot read "2" at character 3 of "1 2": expected an operator (+ - * /) or the end'],
    ['2*', 'SyntaxError', 'cannot read the end of "2*": expected a number, pi or ('],
    ['z', 'SyntaxError', 'cannot read "z" at character 1 of "z": expected a number, pi or ('],
    ['A', 'SyntaxError', 'cannot read "A" at character 1 of "A": expected a number, pi or ('],
    ['Z', 'SyntaxError', 'cannot read "Z" at character 1 of "Z": expected a number, pi or ('],
    ['_', 'SyntaxError', 'cannot read "_" at character 1 of "_": expected a number, pi or ('],
    ['foo', 'SyntaxError', 'cannot read "foo" at character 1 of "foo": expected a number, pi or ('],
    ['.', 'SyntaxError', 'cannot read "." at character 1 of ".": expected a number'],
    ['1 + abcdefghijklmnopq', 'SyntaxError', 'cannot read "abcdefghijkl" at character 5 of "1 + abcdefghijklmnopq": expected a number, pi or ('],
    ['deg', 'SyntaxError', 'cannot read "deg" at character 1 of "deg": expected a number before the unit'],
    ['sqrt 2', 'SyntaxError', 'cannot read "2" at character 6 of "sqrt 2": expected ( after sqrt'],
    ['sqrt', 'SyntaxError', 'cannot read the end of "sqrt": expected ( after sqrt'],
    ['90 deg + 1', 'SyntaxError', 'cannot read "deg + 1" at character 4 of "90 deg + 1": expected the unit only at the end'],
    ['', 'SyntaxError', 'the expression is empty: enter a number'],
    [' \t', 'SyntaxError', 'the expression is empty: enter a number'],
    ['0/0', 'RangeError', '"0/0" is not a number (0/0)'],
    ['1/0', 'RangeError', '"1/0" is too large or divides by zero'],
    ['1e308*10', 'RangeError', '"1e308*10" is too large or divides by zero'],
    ['√-4', 'RangeError', 'the square root of a negative number (-4) in "√-4"'],
    ['sqrt(-1)', 'RangeError', 'the square root of a negative number (-1) in "sqrt(-1)"'],
  ];
  for (const [text, type, message] of errors) fails(() => parseExpression(text), type, message);
  fails(() => parseExpression(5), 'TypeError', 'parseExpression: text must be a string, got number');
});

test('expressions: a unit converts to the field\'s unit; pi without one is radians, exact at multiples of pi', () => {
  const deg = { degrees: true };
  assert.equal(parseExpression('2'), 2); // no unit: the field's own
  assert.equal(parseExpression('2', deg), 2);
  assert.equal(parseExpression('90°', deg), 90);
  assert.equal(parseExpression('180 deg'), Math.PI);
  assert.equal(parseExpression('1 rad'), 1);
  assert.equal(parseExpression('pi', { degrees: false }), Math.PI);
  // pi in a degrees field: k * 180 where the text is k * pi, even where
  // (k * fl(pi) / fl(pi)) * 180 rounds away from it (11: 1979.9999999999998).
  const exact = { '11pi': 1980, '13pi': 2340, '1000pi': 180000, 'pi/7': 180 / 7, '-pi/13': -180 / 13, '100000002pi': 18000000360 };
  for (const [text, value] of Object.entries(exact)) assert.equal(parseExpression(text, deg), value, text);
  // Not a plain multiple of pi: the converted value.
  assert.equal(parseExpression('pi + 1', deg), ((Math.PI + 1) / Math.PI) * 180);
  assert.equal(parseExpression('1.2 rad', deg), (1.2 / Math.PI) * 180);
  fails(() => parseExpression('1e307 rad', deg), 'RangeError', '"1e307 rad" is too large');
  assert.equal(parseExpression('1e307 rad'), 1e307);
});

test('number lists: units after a space or a tab, on pi, a second unit refused; digits kept for a lone number with a unit', () => {
  const tab = parseNumbers('90\tdeg, 0 °, -45 °');
  assert.deepEqual([tab.values, tab.degrees], [[90, 0, -45], true]);
  const pi = parseNumbers('pi/2 rad, 0, 0');
  assert.deepEqual([pi.values, pi.degrees], [[Math.PI / 2, 0, 0], false]);
  const bare = parseNumbers('pi/2, 0, 0');
  assert.deepEqual([bare.values, bare.degrees], [[Math.PI / 2, 0, 0], false]);
  assert.equal(parseNumbers('2*3 1 1').degrees, null);
  assert.deepEqual(parseNumbers('3pi rad, 0, 0').values, [3 * Math.PI, 0, 0]);
  assert.deepEqual(parseNumbers('sqrt(2)/2, 0, 0, sqrt(2)/2').values, [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
  assert.deepEqual(parseNumbers('(sqrt(2)/2, 0)').values, [Math.SQRT1_2, 0]);
  fails(() => parseNumbers('90° deg, 0, 0'), 'SyntaxError', '"90°" is followed by a second unit');
  assert.deepEqual(parseNumbers('0.50° -0.250° 2*0.5° -2*3° √4°').digits, [2, 3, null, null, null]);
  assert.deepEqual(parseNumbers('[1, 2.0, 0.25]').digits, [1, 2, 2]);
  assert.deepEqual(parseNumbers('1 2.0 0.25').digits, [1, 2, 2]);
});

test('formats told apart by their shape', () => {
  assert.equal(read('30deg 20° 10 deg').format, 'plain');
  assert.equal(read('sqrt(2)/2 0 0 sqrt(2)/2').format, 'plain');
  assert.equal(read('(1, 2, 3)').format, 'brackets');
  assert.deepEqual(read('  q = [1, 0, 0, 0]').values, [1, 0, 0, 0]); // leading space, then a label
  fails(() => parseNumbers('q = abc'), 'SyntaxError', 'cannot read "q" in the text');
  fails(() => parseNumbers('[1, 2] q = [3]'), 'SyntaxError', 'cannot read "q" in the text'); // a label only at the start
  assert.deepEqual([read('[1, 2, 3] radians').degrees, read('[1, 2, 3] radian').degrees], [false, false]);
  // NumPy's dtype and torch's keyword arguments, however they are spaced.
  for (const text of ['array([1, 2, 3],dtype=float32)', 'array([1, 2, 3], dtype = float32)', 'array([1, 2, 3], dtype= np.float32)',
    'array([1, 2, 3], dtype=float32 )']) {
    assert.deepEqual([read(text).format, read(text).values], ['numpy', [1, 2, 3]], text);
  }
  for (const text of ["tensor([1., 2., 3.],dtype=torch.float64)", "tensor([1., 2., 3.], dtype = torch.float64)",
    "tensor([1., 2., 3.], device= 'cpu')", "tensor([1., 2., 3.], dtype=torch.float64 , device='cpu')"]) {
    assert.deepEqual([read(text).format, read(text).values], ['torch', [1, 2, 3]], text);
  }
  // NaN and infinity get a hint only when the whole token is one of them.
  for (const word of ['xnan', 'info', 'nanx']) fails(() => read(`[1, 2, ${word}]`), 'SyntaxError', `cannot read "${word}" in the text`);
  fails(() => parseNumbers(5), 'TypeError', 'parseNumbers: text must be a string, got number');
  fails(() => read(5), 'TypeError', 'parseRotationText: text must be a string, got number');
});

test('rows: lines, semicolons and innermost lists that hold numbers', () => {
  assert.equal(parseNumbers('[1 0 0; 0 1 0; 0 0 1;]').rows, 3);
  assert.equal(parseNumbers('[1;2;3]').rows, 3);
  assert.equal(parseNumbers('[1, 2,\n\n 3]').rows, 2);
  assert.equal(parseNumbers('[1,\n2\n,3]').rows, 3);
  assert.equal(parseNumbers('1 2 3\n   \n4 5 6').rows, 2);
  assert.equal(parseNumbers('1 2 3').rows, 1);
});

test('keyed components: the format named, the block cut where it ends, digits by name', () => {
  const formats = [
    ['my quaternion:\nx = 0.5, y = 0.5, z = 0.5, w = 0.5', 'keyed'],
    ['q: x = 0.5, y = 0.5, z = 0.5, w = 0.5', 'keyed'],
    ['Quaternion {_x: 0.5, _y: 0.5, _z: 0.5, _w: 0.5}', 'keyed'],
    ['  quaternion:\n    x = 0.5, y = 0.5, z = 0.5, w = 0.5', 'ros'],
    ['quaternion  :\n    x = 0.5, y = 0.5, z = 0.5, w = 0.5', 'ros'],
    ['quaternion:  \n    x = 0.5, y = 0.5, z = 0.5, w = 0.5', 'ros'],
    ['  x: 0.5\n  y: 0.5\n  z: 0.5\n  w: 0.5', 'ros'],
    ['x : 0.5\ny : 0.5\nz : 0.5\nw : 0.5', 'ros'],
    ['orientation: {"x": 0.5, "y": 0.5, "z": 0.5, "w": 0.5}', 'ros'],
    ['{"orientation": {"x": 0.5, "y": 0.5, "z": 0.5, "w": 0.5}}', 'json'],
    ['  {  "orientation": {"x": 0.5, "y": 0.5, "z": 0.5, "w": 0.5}}', 'json'],
    ['  {"x": 0.5, "y": 0.5, "z": 0.5, "w": 0.5}', 'json'],
  ];
  for (const [text, format] of formats) {
    const r = read(text);
    assert.deepEqual([r.format, r.kind, r.values], [format, 'quaternion', [0.5, 0.5, 0.5, 0.5]], text);
    assert.deepEqual(r.choices, [{ kind: 'quaternion', scalarFirst: true, label: 'quaternion [w, x, y, z]' }], text);
  }
  // The braces of the orientation end it: the position after it is not read.
  assert.deepEqual(read('orientation: {x: 0, y: 0, z: 1, w: 0}, position: {x: 9, y: 8, z: 7}').values, [0, 0, 0, 1]);
  // A YAML block is the lines indented deeper than "orientation:" (blank ones aside, spaces or not).
  assert.deepEqual(read('pose:\n  orientation:\n    x: 0\n  \n    y: 0\n    z: 1\n    w: 0\n  position:\n    x: 9').values, [0, 0, 0, 1]);
  fails(() => read('orientation: w: 1\n  x: 0\n  y: 0\n  z: 0'), 'SyntaxError', 'the orientation block names no w: a quaternion needs x, y, z and w');
  fails(() => read('x: 1\ny: 2\nw: 4'), 'SyntaxError', 'the text names x, y, w but not z');
  fails(() => read("x = '1', y = 0, z = 0"), 'SyntaxError', 'cannot read x = "\'1" as a number');
  fails(() => read("x = '1'', y = 0, z = 0"), 'SyntaxError', 'cannot read x = "\'1" as a number');
  assert.deepEqual(read('w = 0.50, x = 0, y = 0, z = 0.866').digits, [2, 0, 0, 3]);
});

const I9 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

test('JSON that names its rotation: a hint of another kind is refused by name; leading space is fine', () => {
  const kinds = {
    quaternion: 'quaternion', quat: 'quaternion', wxyz: 'quaternion', xyzw: 'quaternion', matrix: 'matrix', R: 'matrix',
    rotation_matrix: 'matrix', dcm: 'matrix', rotvec: 'rotationVector', rotation_vector: 'rotationVector',
    rotationVector: 'rotationVector', euler: 'euler', mrp: 'mrp', rodrigues: 'rodrigues', gibbs: 'rodrigues',
  };
  const count = { quaternion: [1, 0, 0, 0], matrix: I9, rotationVector: [0, 0, 0], euler: [0, 0, 0], mrp: [0, 0, 0], rodrigues: [0, 0, 0] };
  for (const [key, kind] of Object.entries(kinds)) {
    const text = JSON.stringify({ [key]: count[kind] });
    assert.equal(read(text, { kind }).kind, kind, key);
    const other = kind === 'mrp' ? 'euler' : 'mrp';
    fails(() => read(text, { kind: other }), 'SyntaxError', `the text holds a ${kind}, not a ${other}`);
  }
  assert.equal(read('  {"quaternion": [1, 0, 0, 0]}').kind, 'quaternion');
});

test('the choices and their labels for each count; a hint of order alone applies to four numbers only', () => {
  assert.deepEqual(read('1 2 3').choices.map((c) => c.label),
    ['rotation vector θ·v', 'Euler angles', 'modified Rodrigues parameters', 'Rodrigues (Gibbs) vector']);
  assert.deepEqual(read('1 0 0 0 1 0 0 0 1').choices, [{ kind: 'matrix', label: 'rotation matrix (row-major)' }]);
  assert.equal(read('1 0 0 0 1 0 0 0 1').kind, 'matrix');
  const three = read('1 2 3', { scalarFirst: true });
  assert.deepEqual([three.kind, three.scalarFirst, three.choices.length], [null, null, 4]);
  assert.equal(read('1 2 3', { kind: 'euler', scalarFirst: true }).scalarFirst, null);
  fails(() => read('1 rad 0 0 0 0 0 0 0 0'), 'SyntaxError', 'the text gives units (radians), but 9 numbers with a unit name no rotation');
});

test('a 4x4 transform: each entry of the last row is checked; the choice is the matrix', () => {
  for (const last of ['1 0 0 1', '0 1 0 1', '0 0 1 1', '0 0 0 2', '0 0 0 0']) {
    fails(() => read(`1 0 0 5 0 1 0 6 0 0 1 7 ${last}`), 'SyntaxError', `a 4×4 transform's last row must be 0 0 0 1, got ${last}`);
  }
  assert.deepEqual(read('1 0 0 5 0 1 0 6 0 0 1 7 0 0 0 1').choices, [{ kind: 'matrix', label: 'rotation matrix (row-major)' }]);
});

// ---- copy-as-code snippets of other tools, read back by the call they name

const Q = [0.5, -0.5, 0.5, 0.5]; // as written in each call
const snippet = (text, expected) => {
  const r = read(text);
  assert.deepEqual({ ...r }, { choices: [], degrees: null, seq: null, scalarFirst: null, ...expected }, text);
};

test('SciPy, three.js, gl-matrix: x, y, z, w, whatever the spacing', () => {
  for (const call of ['Rotation.from_quat([0.5, -0.5, 0.5, 0.5])', 'Rotation.from_quat( [0.5, -0.5, 0.5, 0.5])']) {
    snippet(`from scipy.spatial.transform import Rotation\n# x, y, z, w\nr = ${call}`,
      { values: Q, format: 'scipy', kind: 'quaternion', scalarFirst: false });
  }
  snippet('// THREE.Quaternion(x, y, z, w): w last.\nconst q = new THREE.Quaternion(0.5, -0.5, 0.5, 0.5);\nobject.quaternion.copy(q);',
    { values: Q, format: 'three', kind: 'quaternion', scalarFirst: false });
  snippet('// gl-matrix quat is [x, y, z, w]\nconst q = quat.fromValues(0.5, -0.5, 0.5, 0.5);',
    { values: Q, format: 'glmatrix', kind: 'quaternion', scalarFirst: false });
});

test('tf2 (x, y, z, w) and Eigen (w, x, y, z) constructors, any variable name and spacing', () => {
  for (const decl of ['tf2::Quaternion q(0.5, -0.5, 0.5, 0.5);', 'tf2::Quaternion  rot (0.5, -0.5, 0.5, 0.5);']) {
    snippet(`#include <tf2/LinearMath/Quaternion.h>\n${decl}\ntf2::Matrix3x3 R(q);`,
      { values: Q, format: 'tf2', kind: 'quaternion', scalarFirst: false });
  }
  for (const decl of ['Eigen::Quaterniond q(0.5, -0.5, 0.5, 0.5);', 'Eigen::Quaternionf  rot (0.5, -0.5, 0.5, 0.5);']) {
    snippet(`#include <Eigen/Geometry>\n${decl}\nEigen::Matrix3d R = q.toRotationMatrix();`,
      { values: Q, format: 'eigen', kind: 'quaternion', scalarFirst: true });
  }
});

test('NumPy and MATLAB matrices in code', () => {
  const RZ = [0, -1, 0, 1, 0, 0, 0, 0, 1];
  for (const call of ['np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])', 'numpy.array( [[0, -1, 0], [1, 0, 0], [0, 0, 1]] )']) {
    snippet(`import numpy as np\n# rotation matrix, row-major\nR = ${call}`, { values: RZ, format: 'numpy', kind: 'matrix' });
  }
  for (const line of ['R = [0 -1 0; 1 0 0; 0 0 1];', 'Rz=[0 -1 0; 1 0 0; 0 0 1];', '  R = [0 -1 0; 1 0 0; 0 0 1] ;']) {
    snippet(`% rotation matrix, rows as written\n${line}\n% quaternion object, w first\nq = quaternion(0.5, 0.5, 0.5, 0.5);`,
      { values: RZ, format: 'matlab', kind: 'matrix' });
  }
  // An assignment only at the start of a line is code.
  assert.throws(() => read('disp(1); R = [0 -1 0; 1 0 0; 0 0 1];'), SyntaxError);
});

test('URDF rpy: extrinsic x, y, z in radians; a hint of another kind or sequence is refused', () => {
  for (const attr of ['rpy="0.1 0.2 0.3"', 'rpy = "0.1 0.2 0.3"', 'rpy= "0.1 0.2 0.3"']) {
    snippet(`<!-- URDF rpy, radians -->\n<origin xyz="1 2 3" ${attr}/>`,
      { values: [0.1, 0.2, 0.3], format: 'urdf', kind: 'euler', seq: 'xyz', degrees: false });
  }
  const urdf = '<origin xyz="0 0 0" rpy="0.1 0.2 0.3"/>';
  assert.equal(read(urdf, { kind: 'euler', seq: 'xyz' }).seq, 'xyz');
  assert.equal(read(urdf, { kind: 'euler' }).kind, 'euler');
  fails(() => read(urdf, { kind: 'quaternion' }), 'SyntaxError', 'the text holds a euler, not a quaternion');
  fails(() => read(urdf, { kind: 'euler', seq: 'zyx' }), 'SyntaxError', 'the text holds URDF rpy angles (extrinsic xyz, radians), not zyx angles');
});

test('snippets are read from texts of up to 20000 characters, and from the first 16 places that name the call', () => {
  const code = 'r = Rotation.from_quat([0.5, -0.5, 0.5, 0.5])';
  assert.equal(read(code.padEnd(20000)).format, 'scipy');
  assert.throws(() => read(code.padEnd(20001)), /cannot read/);
  const named = (n) => `${'# Rotation.from_quat([x, y, z, w])\n'.repeat(n)}${code}`;
  assert.deepEqual(read(named(15)).values, Q);
  assert.throws(() => read(named(16)), SyntaxError);
});
