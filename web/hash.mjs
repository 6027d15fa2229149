// The page state in the URL hash, so a link reproduces the view. The hash of
// a link is someone else's text: it is read as data only. Every key is
// checked against a fixed list, enumerations against their allowed values,
// numbers through the shared parser, free texts are length-limited and only
// ever become an input's value. Nothing from it is parsed as HTML or used as
// a URL, a selector or an event handler; what cannot be read is reported
// (as text) and ignored.
import { parseNumbers } from '../src/js/parse.mjs';

const SEQUENCES = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
export const KINDS = ['quaternion', 'matrix', 'angleAxis', 'rotationVector', 'euler', 'mrp', 'rodrigues'];
export const COUNTS = { quaternion: 4, matrix: 9, angleAxis: 4, rotationVector: 3, euler: 3, mrp: 3, rodrigues: 3 };
export const OPERAND_KINDS = ['auto', ...KINDS];
const DIGITS = ['3', '4', '5', '6', '7', '8', '9', '10', '11', '12', '13', '14', '15', '16', '17', 'full'];

const ENUMS = {
  units: ['rad', 'deg'],
  order: ['wxyz', 'xyzw'],
  digits: DIGITS,
  theme: ['auto', 'light', 'dark'],
  src: KINDS,
  seq: [...SEQUENCES.map((s) => s.toUpperCase()), ...SEQUENCES],
  ak: OPERAND_KINDS,
  bk: OPERAND_KINDS,
  view: ['main', 'slerp'],
  tol: ['typed', '1e-9', '1e-6', '1e-4', '1e-3', '1e-2'],
  explain: ['0', '1'],
  file: ['0', '1'], // the "Convert a file" area open
  ff: ['ros', 'ned', 'enu', 'opencv', 'opengl', 'unity', 'unreal', 'blender'],
  ft: ['ros', 'ned', 'enu', 'opencv', 'opengl', 'unity', 'unreal', 'blender'],
  kf: ['0', '1'], // the Keyframes area open
  kfm: ['slerp', 'spline'],
  dv: ['0', '1'], // the Davenport area open
  dvo: ['intrinsic', 'extrinsic'],
};
// The Convert a file area's options: input kind, quaternion orders, Euler
// sequences, degrees, format, digits, coordinate conventions ('' is none), skip bad rows.
Object.assign(ENUMS, {
  fk: ['auto', 'quaternion', 'matrix', 'euler', 'rotvec', 'angleAxis', 'mrp', 'rodrigues'],
  fio: ENUMS.order,
  foo: ENUMS.order,
  fis: ENUMS.seq,
  fos: ENUMS.seq,
  fid: ENUMS.file,
  fod: ENUMS.file,
  fsk: ENUMS.file,
  fof: ['csv', 'npy', 'json'],
  fd: DIGITS,
  fcf: ['', ...ENUMS.ff],
  fct: ['', ...ENUMS.ff],
});
const FILE_OUTPUTS = ['quat', 'matrix', 'rotvec', 'euler'];
// Free texts: the operands, the keyframes (kfx), Davenport axes and angles, the file's columns (fc).
const TEXTS = ['a', 'b', 'v', 'from', 'to', 'kfx', 'dva1', 'dva2', 'dva3', 'dvin', 'fc'];
/** The keys of the Keyframes and Davenport areas (written only while the area is open). */
export const EXTRAS_KEYS = { kf: ['kf', 'kfx', 'kfm', 'kft'], dv: ['dv', 'dva1', 'dva2', 'dva3', 'dvo', 'dvin'] };
/** The Convert a file area's options (written only while it is open; the file itself is never in a link). */
export const FILE_KEYS = ['fk', 'fc', 'fio', 'fis', 'fid', 'fo', 'foo', 'fos', 'fod', 'fof', 'fd', 'fcf', 'fct', 'fsk'];
const MAX_TEXT = 400;
const MAX_HASH = 4000;

const shown = (text) => JSON.stringify(text.length > 30 ? `${text.slice(0, 29)}…` : text);

/**
 * Read a location.hash. Returns the recognised settings and, for anything
 * else, a list of plain-text problems (for textContent only).
 * @returns {{ settings: Record<string, any>, problems: string[] }}
 */
export function decodeHash(hash) {
  const settings = {};
  const problems = [];
  let text = typeof hash === 'string' ? hash.replace(/^#/, '') : '';
  if (text === '') return { settings, problems };
  if (text.length > MAX_HASH) {
    problems.push(`the link's state is too long (${text.length} characters); ignored`);
    return { settings, problems };
  }
  let params;
  try {
    params = new URLSearchParams(text);
  } catch {
    problems.push('the link\'s state could not be read; ignored');
    return { settings, problems };
  }
  const seen = new Set();
  for (const [key, value] of params) {
    if (seen.has(key)) {
      problems.push(`${shown(key)} appears twice in the link; the first is used`);
      continue;
    }
    seen.add(key);
    if (Object.hasOwn(ENUMS, key)) {
      if (ENUMS[key].includes(value)) settings[key] = value;
      else problems.push(`${shown(key)} = ${shown(value)} is not one of ${ENUMS[key].slice(0, 6).join(', ')}${ENUMS[key].length > 6 ? ', …' : ''}`);
    } else if (TEXTS.includes(key)) {
      if (value.length <= MAX_TEXT) settings[key] = value;
      else problems.push(`${shown(key)} is longer than ${MAX_TEXT} characters; ignored`);
    } else if (key === 'in') {
      try {
        const { values } = parseNumbers(value);
        settings.in = values;
      } catch (e) {
        problems.push(`the rotation in the link could not be read: ${e.message}`);
      }
    } else if (key === 't') {
      const t = /^[0-9.]+$/.test(value) ? Number(value) : NaN;
      if (t >= 0 && t <= 1) settings.t = t;
      else problems.push(`t = ${shown(value)} is not a number from 0 to 1`);
    } else if (key === 'kft') {
      // A keyframe time: any finite decimal number (the keyframes set its range).
      const t = /^-?[0-9]*\.?[0-9]+(e[+-]?[0-9]+)?$/i.test(value) ? Number(value) : NaN;
      if (Number.isFinite(t)) settings.kft = t;
      else problems.push(`kft = ${shown(value)} is not a time`);
    } else if (key === 'fo') {
      // The file's output kinds: one or more, each once.
      const kinds = value === '' ? [] : value.split(','); // none: the converter asks for one
      if (kinds.every((k) => FILE_OUTPUTS.includes(k)) && new Set(kinds).size === kinds.length) settings.fo = kinds;
      else problems.push(`fo = ${shown(value)} is not a list of ${FILE_OUTPUTS.join(', ')}`);
    } else if (key === 'cam') {
      try {
        const { values } = parseNumbers(value);
        if (values.length === 2) settings.cam = values;
        else throw new Error('two numbers expected');
      } catch {
        problems.push(`cam = ${shown(value)} is not two angles`);
      }
    } else {
      problems.push(`unknown part ${shown(key)} in the link; ignored`);
    }
  }
  if (settings.in && !settings.src) {
    problems.push('the link gives numbers but not which representation (src); ignored');
    delete settings.in;
  } else if (settings.in && settings.in.length !== COUNTS[settings.src]) {
    problems.push(`a ${settings.src} takes ${COUNTS[settings.src]} numbers, the link gives ${settings.in.length}; ignored`);
    delete settings.in;
  }
  return { settings, problems };
}

/** The hash for a state (keys in a fixed order; numbers at full precision). */
export function encodeHash(s) {
  const p = new URLSearchParams();
  p.set('src', s.src);
  p.set('in', s.in.map((x) => (x === 0 ? '0' : String(x))).join(','));
  for (const key of ['units', 'order', 'digits', 'seq', 'theme', 'tol', 'view', 'explain']) p.set(key, String(s[key]));
  if (s.file === '1') p.set('file', '1'); // only when open: older links stay as they were
  for (const key of ['ff', 'ft']) if (s[key] !== undefined) p.set(key, s[key]); // the coordinate conventions
  for (const key of ['a', 'ak', 'b', 'bk', 'v', 'from', 'to']) if (s[key] !== undefined && s[key] !== '') p.set(key, s[key]);
  p.set('t', String(s.t));
  if (s.cam) p.set('cam', s.cam.map(String).join(','));
  for (const [area, keys] of Object.entries(EXTRAS_KEYS)) {
    if (s[area] === '1') for (const key of keys) if (s[key] !== undefined) p.set(key, String(s[key]));
  }
  if (s.file === '1') for (const key of FILE_KEYS) if (s[key] !== undefined) p.set(key, String(s[key])); // fo: an array, joined by commas
  return `#${p.toString()}`;
}
