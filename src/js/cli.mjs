#!/usr/bin/env node
// rotcalc on the command line: one rotation from the arguments, or one per
// line from standard input, converted to any representation of the facade.
//
// This is a face like the page: text goes through the shared parser
// (parse.mjs, the page's paste box reads with it too), values through the
// facade (index.mjs), which validates them and calls the core. Nothing here
// computes a rotation; it only reads text, picks options and prints numbers.
//
// Exit status: 0 success, 1 bad input (text that names no rotation), 2 usage
// errors (unknown option, kind or target, missing values).
import { once } from 'node:events';
import { realpathSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';
import { init, version } from './index.mjs';
import { cleanGroup, formatNumber } from './format.mjs';
import { MAX_TEXT_LENGTH, parseRotationText } from './parse.mjs';
import { parseSequence } from './validate.mjs';

const HELP = `rotcalc ${version}: convert a 3D rotation between representations

usage:
  rotcalc KIND VALUES... [--to TARGET[,TARGET...]] [options]
  rotcalc KIND - [options]        read one rotation per line from standard input

KIND (what VALUES are):
  quat, quaternion    4 numbers [w, x, y, z] ([x, y, z, w] with --scalar-last)
  matrix              9 numbers, row-major, or nested rows: "[[0,-1,0],[1,0,0],[0,0,1]]"
  angle-axis          4 numbers: the angle, then the axis (any length but zero)
  axis-angle          4 numbers: the axis, then the angle (MATLAB's axang order)
  rotvec              3 numbers: the rotation (Euler) vector e = angle * unit axis
  euler:SEQ           3 angles; SEQ is 3 letters of x, y, z: lower case = extrinsic
                      (fixed axes), upper case = intrinsic (moving axes), e.g. euler:ZYX
  mrp                 3 numbers: modified Rodrigues parameters p = unit axis * tan(angle/4)
  rodrigues, gibbs    3 numbers: the Rodrigues (Gibbs) vector g = unit axis * tan(angle/2)
  auto                let the text say (9 numbers, a JSON object such as
                      {"quaternion": [...]}, a ROS orientation block)
VALUES may be separate numbers or one quoted text in any format the calculator's
paste box reads: plain, bracketed, NumPy array(...), PyTorch tensor(...), MATLAB
[a b; c d], JSON, ROS (a pose's orientation block); numbers may carry deg, ° or rad. Negative numbers work as arguments.

TARGET (what to print; default all):
  quat, matrix, angle-axis, axis-angle, pairs (both angle-axis pairs), rotvec,
  mrp, rodrigues (none for a half turn), euler:SEQ, all (every representation,
  both angle-axis pairs, euler:ZYX and the input's own sequence),
  davenport:AXES:ORDER
                      Davenport angles about three axes, each a letter (x, y, z,
                      -x, ...) or a bracketed vector [1,1,0], one after another or
                      separated by ;  ORDER is extrinsic (fixed axes) or intrinsic
                      (moving axes); consecutive axes orthogonal. One per run, e.g.
                      davenport:zxz:intrinsic, "davenport:[1,1,0];z;[1,-1,0]:extrinsic"

options:
  -t, --to TARGET       targets, comma-separated or repeated
  -d, --degrees         angles in degrees, in and out (default radians)
      --scalar-last     quaternions as [x, y, z, w] (ROS, SciPy, three.js), in and out
      --alternative     Euler targets give the second solution (MATLAB's eulAlt)
      --orthonormalize  accept a matrix that is not quite a rotation: use the nearest one
      --from-frame C    with --to-frame: the input is in coordinate convention C and is
      --to-frame C      printed in convention C (ros, ned, enu, opencv, opengl, unity,
                        unreal, blender, or signed axes of ros's such as -y+z+x, or RUF)
      --group G         print the rotation l r of least angle, l from the rotation
                        group G: I, O, T, Cn or Dn (main axis z; Cn:x or Dn:y for
                        another), as SciPy's reduce(left=G); e.g. --group O
      --tolerance T     largest accepted ||R^T R - I|| for a matrix (default 1e-6)
      --format F        text (default), csv or json
      --json            same as --format json (JSON Lines with -)
      --header          csv and text rows: print the column names first
      --precision N     significant digits, 1-17 (text default 10; csv and json
                        print every digit unless this is given)
      --skip-bad        with -: report a bad line on stderr and go on (default: stop)
      --progress        with -: always show the progress line on stderr
      --no-progress     with -: never show it (default: shown on a terminal after 100000 lines)
  -h, --help            this help
  -v, --version         the version

examples:
  rotcalc quat 0.7071068 0 0 0.7071068 --to euler:ZYX --degrees
  rotcalc matrix "[[0,-1,0],[1,0,0],[0,0,1]]" --to all
  rotcalc euler:xyz 10 20 30 --degrees --to quat --scalar-last --json
  printf '0 0 1.5708\\n0.1 0.2 0.3\\n' | rotcalc rotvec - --to matrix --format csv
  rotcalc angle-axis 90deg 0 0 1 --to pairs
  rotcalc quat 0 0.7071068 0 0.7071068 --scalar-last --from-frame unity --to-frame ros --to quat
  rotcalc auto '{"x": 0, "y": 0, "z": 0.3826834, "w": 0.9238795}' --to euler:ZYX -d

Text output rounds to --precision digits and prints round-off (up to 4 ulps of the
largest entry of a group, about 9e-16 of it, such as 2.2e-16 in a matrix of ones)
as 0; csv and json keep every digit. Exit status: 0 success, 1 bad input, 2 usage error.`;

class UsageError extends Error {}
class InputError extends Error {}

const OPTIONS = {
  to: { type: 'string', short: 't', multiple: true },
  degrees: { type: 'boolean', short: 'd' },
  'scalar-last': { type: 'boolean' },
  orthonormalize: { type: 'boolean' },
  tolerance: { type: 'string' },
  'from-frame': { type: 'string' },
  'to-frame': { type: 'string' },
  group: { type: 'string' },
  format: { type: 'string' },
  json: { type: 'boolean' },
  header: { type: 'boolean' },
  precision: { type: 'string' },
  alternative: { type: 'boolean' },
  'skip-bad': { type: 'boolean' },
  progress: { type: 'boolean' },
  'no-progress': { type: 'boolean' },
  help: { type: 'boolean', short: 'h' },
  version: { type: 'boolean', short: 'v' },
};

const CHUNK = 8192; // lines per batch in stdin mode
const PROGRESS_AFTER = 100000; // lines
const MAX_REPORTED = 100; // bad lines listed with --skip-bad

// parseArgs reads "-1.5" as an option; a number is never one of ours.
const NEGATIVE = /^[-\u2212](?:\d|\.\d)/;
const SHIELD = '\u0000';
const FRAME_OPTION = /^--(?:from|to)-frame$/;

function readArguments(argv) {
  // "--from-frame --to-frame ros" would read the option --to-frame as the
  // convention: a convention never starts with "--", so that is a missing value.
  argv.forEach((a, i) => {
    if (FRAME_OPTION.test(a) && argv[i + 1]?.startsWith('--')) {
      throw new UsageError(`${a} needs a convention name, got the option ${argv[i + 1]}`);
    }
  });
  let parsed;
  try {
    parsed = parseArgs({
      // A convention such as -y+z+x after --from-frame or --to-frame is its value.
      args: argv.map((a, i) => (NEGATIVE.test(a) || (FRAME_OPTION.test(argv[i - 1]) && a.startsWith('-')) ? SHIELD + a : a)),
      options: OPTIONS,
      allowPositionals: true,
      strict: true,
    });
  } catch (e) {
    const option = e.message.match(/option '([^']*)'/i)?.[1];
    if (e.code === 'ERR_PARSE_ARGS_UNKNOWN_OPTION' && option) throw new UsageError(`unknown option ${option}`);
    throw new UsageError(e.message.replace(/\u0000/g, ''));
  }
  const positionals = parsed.positionals.map((a) => (a.startsWith(SHIELD) ? a.slice(1) : a));
  for (const key of ['from-frame', 'to-frame']) {
    if (parsed.values[key]?.startsWith(SHIELD)) parsed.values[key] = parsed.values[key].slice(1);
  }
  return { flags: parsed.values, positionals };
}

/** The sequence letters of "euler:SEQ", checked by the facade's own validator. */
function sequenceOf(word, where) {
  const seq = word.slice(word.indexOf(':') + 1);
  if (!word.includes(':') || seq === '') {
    throw new UsageError(`${where} ${JSON.stringify(word)} needs its sequence, as euler:ZYX (upper case: intrinsic) or euler:xyz (lower case: extrinsic)`);
  }
  try {
    parseSequence('rotcalc', seq);
  } catch {
    throw new UsageError(`${where} ${JSON.stringify(word)}: ${JSON.stringify(seq)} is not an Euler sequence: use 3 letters of x, y, z, all lower case (extrinsic) or all upper case (intrinsic), no letter twice in a row`);
  }
  return seq;
}

const AXIS_LETTERS = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const DAVENPORT_FORM = 'davenport:AXES:ORDER, e.g. davenport:zxz:intrinsic or davenport:[1,1,0];z;[1,-1,0]:extrinsic';

/**
 * "davenport:AXES:ORDER" -> { axes, order, text }: three axes, each a
 * signed letter or a bracketed vector, optionally separated by ';'. Their
 * orthogonality is checked by the facade once it is loaded (checkTargets).
 */
function davenportOf(word) {
  const rest = word.slice(word.indexOf(':') + 1);
  const cut = rest.lastIndexOf(':');
  const text = cut < 0 ? rest : rest.slice(0, cut);
  const order = cut < 0 ? '' : rest.slice(cut + 1).toLowerCase();
  if (order !== 'extrinsic' && order !== 'intrinsic') {
    throw new UsageError(`target ${JSON.stringify(word)} needs its order after the axes, :extrinsic (fixed axes) or :intrinsic (moving axes): ${DAVENPORT_FORM}`);
  }
  const axes = [];
  const token = /\s*;?\s*(?:([+-]?)([xyz])|\[([^\]]*)\])/iy;
  let at = 0;
  while (at < text.length && axes.length < 4) {
    token.lastIndex = at;
    const m = token.exec(text);
    if (!m) break;
    at = token.lastIndex;
    if (m[2]) {
      const sign = m[1] === '-' ? -1 : 1;
      axes.push(AXIS_LETTERS[m[2].toLowerCase()].map((x) => sign * x + 0));
    } else {
      const v = m[3].split(',').map((x) => (x.trim() === '' ? NaN : Number(x)));
      if (v.length !== 3 || !v.every(Number.isFinite)) {
        throw new UsageError(`target ${JSON.stringify(word)}: the axis [${m[3]}] must be 3 finite numbers separated by commas`);
      }
      axes.push(v);
    }
  }
  if (axes.length !== 3 || text.slice(at).trim() !== '') {
    throw new UsageError(`target ${JSON.stringify(word)} needs three axes, each a letter x, y, z (signed: -x) or a vector [a,b,c]: ${DAVENPORT_FORM}`);
  }
  return { axes, order, text: text.trim() };
}

// ---------------------------------------------------------------- inputs

const INPUT_NAMES = {
  quat: 'quaternion', quaternion: 'quaternion',
  matrix: 'matrix',
  'angle-axis': 'angleAxis',
  'axis-angle': 'axisAngle',
  rotvec: 'rotationVector', 'rotation-vector': 'rotationVector',
  mrp: 'mrp',
  rodrigues: 'rodrigues', gibbs: 'rodrigues',
  auto: 'auto',
};

/**
 * What an input kind reads: the parser's kind, whether its numbers carry an
 * angle unit, and the facade call that makes a Rotation of them.
 */
function inputKind(word, flags) {
  const lower = word.toLowerCase();
  if (lower.startsWith('euler')) {
    const seq = sequenceOf(word, 'input kind');
    return {
      name: `euler:${seq}`, parse: 'euler', seq, angles: true, width: 3,
      build: (R, v, o) => R.fromEuler(seq, v, o), batch: (RA, flat, o) => RA.fromEuler(seq, flat, o),
    };
  }
  const kind = INPUT_NAMES[lower];
  if (!kind) {
    throw new UsageError(`unknown input kind ${JSON.stringify(word)}: use quat, matrix, angle-axis, axis-angle, rotvec, euler:SEQ, mrp, rodrigues or auto`);
  }
  const matrixOptions = { orthonormalize: Boolean(flags.orthonormalize), tolerance: flags.toleranceValue };
  switch (kind) {
    case 'quaternion':
      return {
        name: 'quaternion', parse: 'quaternion', angles: false, width: 4,
        build: (R, v, o) => R.fromQuaternion(v, { scalarFirst: o.scalarFirst }),
        batch: (RA, flat, o) => RA.fromQuaternions(flat, { scalarFirst: o.scalarFirst }),
      };
    case 'matrix':
      return {
        name: 'matrix', parse: 'matrix', angles: false, width: 9,
        build: (R, v) => R.fromMatrix(v, matrixOptions), batch: (RA, flat) => RA.fromMatrices(flat, matrixOptions),
      };
    case 'angleAxis':
      return { name: 'angle-axis', parse: 'angleAxis', angles: true, build: (R, v, o) => R.fromAngleAxis(v[0], [v[1], v[2], v[3]], o) };
    case 'axisAngle':
      return { name: 'axis-angle', parse: 'angleAxis', angles: true, build: (R, v, o) => R.fromAngleAxis(v[3], [v[0], v[1], v[2]], o) };
    case 'rotationVector':
      return {
        name: 'rotvec', parse: 'rotationVector', angles: true, width: 3,
        build: (R, v, o) => R.fromRotationVector(v, o), batch: (RA, flat, o) => RA.fromRotationVectors(flat, o),
      };
    case 'mrp':
      return { name: 'mrp', parse: 'mrp', angles: false, width: 3, build: (R, v) => R.fromMRP(v) };
    case 'rodrigues':
      return { name: 'rodrigues', parse: 'rodrigues', angles: false, width: 3, build: (R, v) => R.fromRodrigues(v) };
    default:
      return { name: 'auto', parse: null, angles: null, matrixOptions };
  }
}

const PARSER_KIND_NAMES = {
  quaternion: 'a quaternion', matrix: 'a matrix', angleAxis: 'an angle-axis', rotationVector: 'a rotation vector', euler: 'an Euler angle triple',
  mrp: 'an MRP vector', rodrigues: 'a Rodrigues vector',
};

/**
 * Text -> { build(Rotation) }: the parser reads the numbers, the units and
 * the quaternion order; the flags fill in what the text does not say.
 */
function readRotation(text, input, flags) {
  const scalarFirst = !flags['scalar-last'];
  let parsed;
  try {
    parsed = parseRotationText(text, input.parse
      ? { kind: input.parse, scalarFirst, seq: input.seq }
      : (flags['scalar-last'] ? { scalarFirst: false } : {}));
  } catch (e) {
    // The parser names its kinds as the facade does (rotationVector); say them as the CLI does.
    throw new InputError(e.message.replace(/\b(?:an? )(quaternion|matrix|angleAxis|rotationVector|euler|mrp|rodrigues)\b/g, (_, k) => PARSER_KIND_NAMES[k]));
  }
  let kind = input;
  if (!input.parse) {
    if (!parsed.kind) {
      throw new InputError(`${parsed.values.length} numbers fit several representations (${parsed.choices.map((c) => c.label).join('; ')}): name the kind instead of auto`);
    }
    if (parsed.kind === 'euler') throw new InputError('the text holds Euler angles: give the kind as euler:SEQ, e.g. euler:ZYX');
    const auto = { quaternion: 'quaternion', matrix: 'matrix', angleAxis: 'angle-axis', rotationVector: 'rotvec', mrp: 'mrp', rodrigues: 'rodrigues' }[parsed.kind];
    if (!auto) throw new InputError(`the text holds a ${parsed.kind}, which this version of rotcalc cannot read`);
    kind = inputKind(auto, flags);
  }
  if (!kind.angles && parsed.degrees !== null) {
    throw new InputError(`a ${kind.name} has no angles, but the text gives its numbers in ${parsed.degrees ? 'degrees' : 'radians'}`);
  }
  const options = kind.angles
    ? { degrees: parsed.degrees ?? Boolean(flags.degrees) }
    : { scalarFirst: parsed.scalarFirst ?? scalarFirst };
  return { kind, values: parsed.values, options };
}

function buildRotation(Rotation, reading) {
  try {
    return reading.kind.build(Rotation, reading.values, reading.options);
  } catch (e) {
    if (e instanceof RangeError || e instanceof TypeError) {
      throw new InputError(e.message.replace('pass { orthonormalize: true }', 'pass --orthonormalize'));
    }
    throw e;
  }
}

// ---------------------------------------------------------------- targets

const TARGET_NAMES = {
  quat: 'quat', quaternion: 'quat',
  matrix: 'matrix',
  'angle-axis': 'angle-axis',
  'axis-angle': 'axis-angle',
  pairs: 'pairs', 'angle-axis-pairs': 'pairs',
  rotvec: 'rotvec', 'rotation-vector': 'rotvec',
  mrp: 'mrp',
  rodrigues: 'rodrigues', gibbs: 'rodrigues',
};

const PAIR_NOTES = {
  general: 'general rotation: [θ, v] and [−θ, −v]',
  'half-turn': 'half turn: [π, v] and [π, −v]',
  identity: 'identity: θ = 0 about any axis',
};

/**
 * One printable representation. row(r) gives its numbers for csv and text
 * rows (null = an empty cell), json(r) its JSON value, block(r) the rows and
 * note of the text layout.
 */
function target(id, ctx) {
  const { degrees, scalarFirst, alternative } = ctx;
  const unit = degrees ? 'deg' : 'rad';
  const d = { degrees };
  switch (id) {
    case 'quat': {
      const order = scalarFirst ? ['w', 'x', 'y', 'z'] : ['x', 'y', 'z', 'w'];
      const row = (r) => r.toQuaternion({ scalarFirst });
      return {
        key: scalarFirst ? 'quaternion' : 'xyzw', label: `quaternion [${order.join(', ')}]`, angles: false,
        columns: order.map((c) => `q${c}`), row, json: row, block: (r) => ({ rows: [row(r)] }),
        batch: (rs) => rs.toQuaternions({ scalarFirst }),
      };
    }
    case 'matrix':
      return {
        key: 'matrix', label: 'matrix R (rows; v\' = R v)', angles: false,
        columns: ['r00', 'r01', 'r02', 'r10', 'r11', 'r12', 'r20', 'r21', 'r22'],
        row: (r) => r.toMatrix().flat(), json: (r) => r.toMatrix(), block: (r) => ({ rows: r.toMatrix() }),
        batch: (rs) => rs.toMatrices(),
      };
    case 'angle-axis':
    case 'axis-angle': {
      const axisFirst = id === 'axis-angle';
      const row = (r) => {
        const { angle, axis } = r.toAngleAxis(d);
        return axisFirst ? [...axis, angle] : [angle, ...axis];
      };
      return {
        key: 'angle_axis', label: axisFirst ? `axis-angle [axis, θ] (${unit})` : `angle-axis [θ, axis] (${unit})`, angles: true,
        columns: axisFirst ? ['ax', 'ay', 'az', 'angle'] : ['angle', 'ax', 'ay', 'az'],
        row, json: (r) => r.toAngleAxis(d), block: (r) => ({ rows: [row(r)] }),
      };
    }
    case 'pairs': {
      const pairRows = (r) => r.angleAxisPairs(d).pairs.map((p) => [p.angle, ...p.axis]);
      return {
        key: 'angle_axis_pairs', label: `angle-axis pairs [θ, axis] (${unit})`, angles: true,
        columns: ['angle1', 'ax1', 'ay1', 'az1', 'angle2', 'ax2', 'ay2', 'az2'],
        // The identity has one pair (any axis): its second pair's cells are empty.
        row: (r) => { const rows = pairRows(r); return [...rows[0], ...(rows[1] ?? [null, null, null, null])]; },
        json: (r) => r.angleAxisPairs(d),
        block: (r) => { const p = r.angleAxisPairs(d); return { rows: p.pairs.map((q) => [q.angle, ...q.axis]), note: PAIR_NOTES[p.kind] }; },
      };
    }
    case 'rotvec': {
      const row = (r) => r.toRotationVector(d);
      return {
        key: 'rotation_vector', label: `rotation vector θ·v (${unit})`, angles: true,
        columns: ['ex', 'ey', 'ez'], row, json: row, block: (r) => ({ rows: [row(r)] }),
        batch: (rs) => rs.toRotationVectors(d),
      };
    }
    case 'mrp': {
      const row = (r) => r.toMRP();
      return {
        key: 'mrp', label: 'MRP p = v·tan(θ/4)', angles: false,
        columns: ['px', 'py', 'pz'], row, json: row, block: (r) => ({ rows: [row(r)] }),
      };
    }
    case 'rodrigues': {
      // A half turn has no Rodrigues vector (tan(θ/2) is infinite): text says
      // so, csv leaves the cells empty, json gives null; never a NaN.
      const value = (r) => {
        try {
          return r.toRodrigues();
        } catch (e) {
          if (e instanceof RangeError) return null;
          throw e;
        }
      };
      return {
        key: 'rodrigues', label: 'Rodrigues g = v·tan(θ/2)', angles: false,
        columns: ['gx', 'gy', 'gz'],
        row: (r) => value(r) ?? [null, null, null],
        json: value,
        block: (r) => { const g = value(r); return g ? { rows: [g] } : { rows: [[]], note: 'none: a half turn has no Rodrigues vector' }; },
      };
    }
    case 'davenport': {
      const { axes, order, text } = ctx.davenport;
      const name = `davenport_${order}_${text}`;
      const angles = (r) => r.toDavenport(axes, order, d);
      return {
        key: name,
        label: `davenport ${text} (${order}, ${unit})`, angles: true,
        columns: [1, 2, 3].map((k) => `${name}_${k}`),
        row: (r) => angles(r).angles,
        batch: (rs) => rs.toDavenport(axes, order, d),
        json: angles,
        block: (r) => { const e = angles(r); return { rows: [e.angles], note: e.gimbalLock ? 'gimbal lock: the middle angle is at its singular value' : undefined }; },
        // The axes' orthogonality, checked by the facade once it is loaded.
        check: (lib) => {
          try {
            lib.Rotation.identity().toDavenport(axes, order);
          } catch (e) {
            if (!(e instanceof RangeError || e instanceof TypeError)) throw e;
            throw new UsageError(`target davenport:${text}:${order}: ${e.message.replace(/^Rotation\.toDavenport: /, '')}`);
          }
        },
      };
    }
    default: { // euler:SEQ
      const seq = id.slice(6);
      const intrinsic = seq === seq.toUpperCase();
      const options = alternative ? { degrees, alternative } : d;
      const name = alternative ? `${seq}_alternative` : seq;
      return {
        key: `euler_${name}`,
        label: `euler ${seq} (${intrinsic ? 'intrinsic' : 'extrinsic'}${alternative ? ', second solution' : ''}, ${unit})`, angles: true,
        columns: [1, 2, 3].map((k) => `${alternative ? `${seq}_alt` : seq}_${k}`),
        row: (r) => r.toEuler(seq, options).angles,
        // RotationArray.toEuler gives the first solution only.
        batch: alternative ? undefined : (rs) => rs.toEuler(seq, d),
        json: (r) => r.toEuler(seq, options),
        block: (r) => { const e = r.toEuler(seq, options); return { rows: [e.angles], note: e.gimbalLock ? 'gimbal lock: the middle angle is at its singular value' : undefined }; },
      };
    }
  }
}

const TARGET_LIST = 'quat, matrix, angle-axis, axis-angle, pairs, rotvec, mrp, rodrigues, euler:SEQ, davenport:AXES:ORDER or all';

/** Targets are separated by commas outside brackets (an axis [1,1,0] keeps its own). */
function splitTargets(text) {
  const words = [];
  let depth = 0, start = 0;
  for (let i = 0; i < text.length; ++i) {
    const ch = text[i];
    if (ch === '[') depth += 1;
    else if (ch === ']') depth = Math.max(0, depth - 1);
    else if (ch === ',' && depth === 0) {
      words.push(text.slice(start, i));
      start = i + 1;
    }
  }
  words.push(text.slice(start));
  return words;
}

/** Target ids; a Davenport target is 'davenport' with its axes in ctx.davenport (one per run). */
function targetIds(flags, input, ctx) {
  const words = (flags.to ?? ['all']).flatMap(splitTargets).map((t) => t.trim()).filter((t) => t !== '');
  if (words.length === 0) throw new UsageError(`--to needs a target: ${TARGET_LIST}`);
  const ids = [];
  const add = (id) => { if (!ids.includes(id)) ids.push(id); };
  for (const word of words) {
    const lower = word.toLowerCase();
    if (lower === 'all') {
      ['quat', 'matrix', 'pairs', 'rotvec', 'mrp', 'rodrigues', 'euler:ZYX'].forEach(add);
      if (input.seq) add(`euler:${input.seq}`);
    } else if (lower.startsWith('euler')) {
      add(`euler:${sequenceOf(word, 'target')}`);
    } else if (lower.startsWith('davenport')) {
      const wanted = davenportOf(word);
      if (ctx.davenport && JSON.stringify(ctx.davenport) !== JSON.stringify(wanted)) {
        throw new UsageError(`one Davenport target per run: got davenport:${ctx.davenport.text}:${ctx.davenport.order} and ${word}`);
      }
      ctx.davenport = wanted;
      add('davenport');
    } else if (TARGET_NAMES[lower]) {
      add(TARGET_NAMES[lower]);
    } else {
      throw new UsageError(`unknown target ${JSON.stringify(word)}: use ${TARGET_LIST}`);
    }
  }
  return ids;
}

// ---------------------------------------------------------------- printing

/** Significant digits, or every digit (the shortest text that reads back exactly). */
function numberFormat(precision) {
  return (x) => formatNumber(x, precision || 'full');
}

/** Text layout: round-off shown as 0 (format.mjs), columns right-aligned within a group. */
function textBlockLines(rows, fmt) {
  const clean = cleanGroup(rows.flat());
  let k = 0;
  const cells = rows.map((row) => row.map(() => fmt(clean[k++])));
  const widths = cells[0].map((_, j) => Math.max(...cells.map((row) => (row[j] ?? '').length)));
  return cells.map((row) => row.map((c, j) => c.padStart(widths[j])).join('  '));
}

function textRow(values, fmt) {
  return cleanGroup(values).map((x) => (x === null ? '-' : fmt(x)));
}

/** JSON; pretty keeps each array of numbers (or of rows of numbers) on one line. */
function jsonText(value, precision, pretty) {
  const replacer = precision ? (k, v) => (typeof v === 'number' ? Number(v.toPrecision(precision)) : v) : undefined;
  if (!pretty) return JSON.stringify(value, replacer);
  const flat = (v) => Array.isArray(v) && v.every((x) => typeof x === 'number' || (Array.isArray(x) && x.every((y) => typeof y === 'number')));
  const layout = (v, indent) => {
    if (v === null || typeof v !== 'object' || flat(v)) return JSON.stringify(v, replacer).replace(/\],\[/g, '], [').replace(/,(?=[-\d])/g, ', ');
    const inner = `${indent}  `;
    const small = !Array.isArray(v) && Object.values(v).every((x) => x === null || typeof x !== 'object' || flat(x));
    if (small) {
      const line = `{${Object.entries(v).map(([k, x]) => `${JSON.stringify(k)}: ${layout(x, inner)}`).join(', ')}}`;
      if (line.length <= 100) return line;
    }
    if (Array.isArray(v)) return `[\n${v.map((x) => inner + layout(x, inner)).join(',\n')}\n${indent}]`;
    return `{\n${Object.entries(v).map(([k, x]) => `${inner}${JSON.stringify(k)}: ${layout(x, inner)}`).join(',\n')}\n${indent}}`;
  };
  return layout(value, '');
}

function jsonObject(fields, r, degrees) {
  const object = {};
  for (const f of fields) object[f.key] = f.json(r);
  if (fields.some((f) => f.angles)) object.degrees = degrees;
  return object;
}

/**
 * The rows of many rotations (a RotationArray, or an array of Rotation):
 * each field's numbers by its batch exporter when there is one (one call
 * for the whole chunk), else rotation by rotation.
 */
function* rowsOf(fields, rotations) {
  const many = !Array.isArray(rotations);
  const columns = fields.map((f) => (many && f.batch ? f.batch(rotations) : null));
  for (let i = 0; i < rotations.length; ++i) {
    const r = columns.every((c) => c) ? null : rotations.at(i);
    yield fields.map((f, k) => {
      const column = columns[k];
      if (!column) return f.row(r);
      const width = f.columns.length;
      const group = new Array(width);
      for (let j = 0; j < width; ++j) group[j] = column[i * width + j];
      return group;
    });
  }
}

/**
 * A printer for one output format: header(), line(r) (one rotation's
 * output) and lines(rotations) (one line per rotation, for stdin mode).
 */
function printer(fields, flags, single) {
  const format = flags.formatValue;
  if (format === 'json') {
    const line = (r) => `${jsonText(jsonObject(fields, r, Boolean(flags.degrees)), flags.precisionValue, single)}\n`;
    return {
      header: () => '',
      line,
      lines: (rotations) => { let out = ''; for (let i = 0; i < rotations.length; ++i) out += line(rotations.at(i)); return out; },
    };
  }
  const header = () => (flags.header ? `${fields.flatMap((f) => f.columns).join(format === 'csv' ? ',' : ' ')}\n` : '');
  const rowPrinter = (formatRow) => ({
    header,
    line: (r) => formatRow(fields.map((f) => f.row(r))),
    lines: (rotations) => { let out = ''; for (const groups of rowsOf(fields, rotations)) out += formatRow(groups); return out; },
  });
  if (format === 'csv') {
    const fmt = numberFormat(flags.precisionValue);
    return rowPrinter((groups) => {
      let line = '';
      let first = true;
      for (const group of groups) {
        for (const x of group) {
          line += `${first ? '' : ','}${x === null ? '' : fmt(x)}`;
          first = false;
        }
      }
      return `${line}\n`;
    });
  }
  const fmt = numberFormat(flags.precisionValue ?? 10);
  if (!single || flags.header) {
    return rowPrinter((groups) => `${groups.flatMap((g) => textRow(g, fmt)).join(' ')}\n`);
  }
  // One rotation as text: a labelled block per representation.
  const width = Math.max(...fields.map((f) => f.label.length)) + 2;
  return {
    header,
    line: (r) => {
      let out = '';
      for (const f of fields) {
        const { rows, note } = f.block(r);
        textBlockLines(rows, fmt).forEach((text, i) => {
          out += `${(i === 0 ? f.label : '').padEnd(width)}${text}${i === 0 && note ? `    (${note})` : ''}\n`;
        });
      }
      return out;
    },
  };
}

// ---------------------------------------------------------------- stdin mode

/** One rotation per line, in chunks; blank lines and # comments are skipped. */
async function convertStream(lib, input, fields, flags, io) {
  const { Rotation, RotationArray } = lib;
  const out = printer(fields, flags, false);
  const progress = {
    on: flags.progress || (!flags['no-progress'] && Boolean(io.stderr.isTTY)),
    shown: false,
  };
  const skipBad = Boolean(flags['skip-bad']);
  let lineNumber = 0;
  let converted = 0;
  let skipped = 0;

  const write = async (text) => {
    if (text && !io.stdout.write(text)) await once(io.stdout, 'drain');
  };

  // The error that stops the run, or null when --skip-bad reports and goes on.
  const bad = (number, message) => {
    if (!skipBad) return new InputError(`line ${number}: ${message}`);
    skipped += 1;
    if (skipped <= MAX_REPORTED) io.stderr.write(`rotcalc: line ${number} skipped: ${message}\n`);
    else if (skipped === MAX_REPORTED + 1) io.stderr.write('rotcalc: further bad lines are skipped without a message\n');
    return null;
  };

  // The options of a line whose text names no unit and no quaternion order.
  const plainOptions = JSON.stringify(input.angles ? { degrees: Boolean(flags.degrees) } : { scalarFirst: !flags['scalar-last'] });

  // Read, build and print one chunk of lines.
  const flush = async (lines) => {
    const readings = [];
    let stop = null;
    for (const { number, text } of lines) {
      try {
        readings.push({ number, reading: readRotation(text, input, flags) });
      } catch (e) {
        if (!(e instanceof InputError)) throw e;
        stop = bad(number, e.message);
        if (stop) break;
      }
    }
    // The fast path: the chunk's numbers in one typed array, one RotationArray
    // call. It needs every line in the same units and order; on any error
    // the slow path below finds the line to name.
    let rotations = null;
    if (RotationArray && input.batch && readings.length > 0
        && readings.every(({ reading }) => JSON.stringify(reading.options) === plainOptions)) {
      const flat = new Float64Array(input.width * readings.length);
      readings.forEach(({ reading }, i) => flat.set(reading.values, i * input.width));
      try {
        rotations = input.batch(RotationArray, flat, readings[0].reading.options);
      } catch (e) {
        if (!(e instanceof RangeError || e instanceof TypeError)) throw e;
      }
    }
    if (!rotations) {
      // One Rotation per line: lines that disagree in units, kinds without a
      // batch constructor (angle-axis, auto), and finding a bad line.
      const list = [];
      for (const { number, reading } of readings) {
        try {
          list.push(buildRotation(Rotation, reading));
        } catch (e) {
          if (!(e instanceof InputError)) throw e;
          const error = bad(number, e.message);
          if (error) {
            stop = error; // an earlier line than a parse error after it
            break;
          }
        }
      }
      rotations = RotationArray ? RotationArray.fromRotations(list) : list;
    }
    const read = rotations;
    rotations = flags.reframe(rotations);
    converted += rotations.length;
    await write(out.lines(rotations)); // the lines before a bad one are printed before it stops
    // A RotationArray lives in WASM memory: give it back now, not when collected.
    for (const made of new Set([read, rotations])) if (RotationArray && made instanceof RotationArray) made.free();
    if (stop) throw stop;
    if (progress.on && lineNumber > PROGRESS_AFTER) {
      io.stderr.write(`\rrotcalc: ${lineNumber} lines read, ${converted} converted`);
      progress.shown = true;
    }
  };

  await write(out.header());
  let pending = [];
  let rest = '';
  io.stdin.setEncoding('utf8');
  const take = async (line) => {
    lineNumber += 1;
    const text = line.trim();
    if (text === '' || text.startsWith('#')) return;
    pending.push({ number: lineNumber, text });
    if (pending.length >= CHUNK) {
      const lines = pending;
      pending = [];
      await flush(lines);
    }
  };
  for await (const chunk of io.stdin) {
    const parts = (rest + chunk).split('\n');
    rest = parts.pop();
    for (const line of parts) await take(line);
    // A line without end would be joined again with every chunk (time
    // quadratic in its length): stop at the parser's limit.
    if (rest.length > MAX_TEXT_LENGTH) {
      await flush(pending.splice(0));
      throw new InputError(`line ${lineNumber + 1}: longer than ${MAX_TEXT_LENGTH} characters, the longest line rotcalc reads`);
    }
    // Whatever has arrived is converted now: lines typed or piped in slowly
    // come back as they come, not only when a chunk is full.
    if (pending.length > 0) {
      const lines = pending;
      pending = [];
      await flush(lines);
    }
  }
  if (rest !== '') await take(rest);
  await flush(pending);
  if (progress.shown) io.stderr.write('\n');
  if (skipped > 0) io.stderr.write(`rotcalc: skipped ${skipped} bad line${skipped === 1 ? '' : 's'}, converted ${converted}\n`);
}

// ---------------------------------------------------------------- main

function checkFlags(flags) {
  const format = flags.json ? 'json' : (flags.format ?? 'text').toLowerCase();
  if (flags.json && flags.format && flags.format.toLowerCase() !== 'json') {
    throw new UsageError(`--json and --format ${flags.format} disagree: give one`);
  }
  if (!['text', 'csv', 'json'].includes(format)) {
    throw new UsageError(`--format must be text, csv or json, got ${JSON.stringify(flags.format)}`);
  }
  flags.formatValue = format;
  if (flags.precision !== undefined) {
    const p = Number(flags.precision);
    if (!/^\d+$/.test(flags.precision.trim()) || p < 1 || p > 17) {
      throw new UsageError(`--precision must be a whole number of significant digits from 1 to 17, got ${JSON.stringify(flags.precision)}`);
    }
    flags.precisionValue = p;
  }
  flags.toleranceValue = 1e-6;
  if (flags.tolerance !== undefined) {
    const t = Number(flags.tolerance);
    if (flags.tolerance.trim() === '' || !Number.isFinite(t) || t < 0) {
      throw new UsageError(`--tolerance must be a finite number >= 0, got ${JSON.stringify(flags.tolerance)}`);
    }
    flags.toleranceValue = t;
  }
  if (flags.progress && flags['no-progress']) throw new UsageError('--progress and --no-progress disagree: give one');
  if ((flags['from-frame'] === undefined) !== (flags['to-frame'] === undefined)) {
    throw new UsageError(`${flags['from-frame'] === undefined ? '--to-frame' : '--from-frame'} needs ${flags['from-frame'] === undefined ? '--from-frame' : '--to-frame'}: give the input's coordinate convention and the output's`);
  }
}

/**
 * The coordinate change of --from-frame and --to-frame, checked by the
 * facade before any input is read, as reframe(rotations): a Rotation, a
 * RotationArray or an array of Rotation in the output's convention.
 */
function frameChange(frames, flags) {
  const from = flags['from-frame'], to = flags['to-frame'];
  if (from === undefined) return (r) => r;
  try {
    frames.change(from, to);
  } catch (e) {
    if (e instanceof RangeError || e instanceof TypeError) {
      throw new UsageError(e.message.replace(/^frames\.change: (from|to)/, (_, k) => `--${k}-frame`));
    }
    throw e;
  }
  return (r) => (Array.isArray(r) ? r.map((x) => x.changeBasis(from, to)) : r.changeBasis(from, to));
}

/**
 * --group G: after the coordinate change, each rotation r becomes the l r of
 * least angle, l from the group (Rotation.reduce({ left })). The group is
 * made, and checked, before any input is read.
 */
function reduction(lib, flags, reframe) {
  const word = flags.group;
  if (word === undefined) return reframe;
  const [name, axis = 'Z', extra] = word.split(':');
  let left;
  try {
    if (extra !== undefined) throw new RangeError(`give the group as G or G:AXIS, got ${JSON.stringify(word)}`);
    left = lib.Rotation.createGroup(name.trim(), axis.trim());
  } catch (e) {
    if (!(e instanceof RangeError || e instanceof TypeError)) throw e;
    throw new UsageError(`--group: ${e.message.replace(/^Rotation\.createGroup: /, '')}`);
  }
  return (r) => {
    const framed = reframe(r);
    if (Array.isArray(framed)) return framed.map((x) => x.reduce({ left }).rotation);
    const reduced = framed.reduce({ left }).rotation;
    // A RotationArray lives in WASM memory: give back the intermediate one.
    if (framed !== r && framed instanceof lib.RotationArray) framed.free();
    return reduced;
  };
}

/**
 * Run the command line. Returns the exit status; writes only to io.stdout
 * and io.stderr.
 */
export async function main(argv, io) {
  try {
    const { flags, positionals } = readArguments(argv);
    if (flags.help) {
      io.stdout.write(`${HELP}\n`);
      return 0;
    }
    if (flags.version) {
      io.stdout.write(`rotcalc ${version}\n`);
      return 0;
    }
    checkFlags(flags);
    if (positionals.length === 0) throw new UsageError('give an input kind and its values, e.g. rotcalc quat 1 0 0 0');
    const [kindWord, ...values] = positionals;
    const input = inputKind(kindWord, flags);
    if (values.length === 0) throw new UsageError(`give the values of the ${input.name} after it, or - to read lines from standard input`);
    const streaming = values.length === 1 && values[0] === '-';
    if (!streaming && values.includes('-')) throw new UsageError('- (standard input) must be the only value');
    if (!streaming && (flags['skip-bad'] || flags.progress || flags['no-progress'])) {
      throw new UsageError('--skip-bad, --progress and --no-progress apply to - (standard input) only');
    }
    const ctx = { degrees: Boolean(flags.degrees), scalarFirst: !flags['scalar-last'], alternative: Boolean(flags.alternative) };
    const fields = targetIds(flags, input, ctx).map((id) => target(id, ctx));

    const lib = await init();
    for (const f of fields) f.check?.(lib);
    flags.reframe = reduction(lib, flags, frameChange(lib.frames, flags));
    if (streaming) {
      await convertStream(lib, input, fields, flags, io);
      return 0;
    }
    const rotation = flags.reframe(buildRotation(lib.Rotation, readRotation(values.join(' '), input, flags)));
    const out = printer(fields, flags, true);
    io.stdout.write(out.header() + out.line(rotation));
    return 0;
  } catch (e) {
    if (e instanceof UsageError) {
      io.stderr.write(`rotcalc: ${e.message}\n(rotcalc --help shows the usage)\n`);
      return 2;
    }
    if (e instanceof InputError) {
      io.stderr.write(`rotcalc: ${e.message}\n`);
      return 1;
    }
    io.stderr.write(`rotcalc: internal error: ${e?.stack ?? e}\n`);
    return 1;
  }
}

// Run when this file is the program (node cli.mjs, the npm bin link, npx),
// not when a test imports main().
const entry = process.argv[1] ? pathToFileURL(realpathSync(process.argv[1])).href : '';
if (entry === import.meta.url) {
  // Quietly stop when the reader goes away (rotcalc ... | head).
  process.stdout.on('error', (e) => {
    if (e.code === 'EPIPE') process.exit(process.exitCode ?? 0);
    throw e;
  });
  process.exitCode = await main(process.argv.slice(2), process);
}
