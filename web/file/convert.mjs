// Convert a whole file of rotations: the reading, column choice, chunked
// conversion and writing behind the page's "Convert a file" area. Pure: it
// takes the facade (what init() gives) and bytes, and returns bytes, so the
// same code runs in the page's worker and in Node's tests.
//
// Nothing here computes a rotation. Rows are read into flat Float64Arrays,
// converted chunk by chunk through RotationArray (one core call per chunk),
// and the numbers are written with the formatter the CLI uses
// (src/js/format.mjs): the CLI with the same options prints the same digits.
//
// Reads: delimited text (comma, tab, semicolon or whitespace; a header or
// none), NumPy .npy (float64 or float32, C order, shape (N, K) or (N, 3, 3)),
// and JSON (an array of rows: arrays of numbers, 3x3 nested arrays, or
// objects). Writes CSV, .npy (float64, shape (N, K)) or JSON. Columns that are
// not part of the rotation pass through unchanged, in place: the output
// columns stand where the first rotation column stood.
import { formatNumber } from '../../src/js/format.mjs';
import { NUMBER_BYTES, readNumber, writeNumber } from './digits.mjs';

/** A problem with the file or the options: its message is for people. */
export class FileError extends Error {
  constructor(message, where = {}) {
    super(message);
    this.name = 'FileError';
    Object.assign(this, where); // line, text
  }
}

export const CHUNK_ROWS = 2048; // rows per RotationArray call (8192 left 16 MB more heap in Node for no speed)
export const MAX_REPORTED = 100; // bad rows listed in skip-bad mode; all are counted
const MAX_LINE = 1 << 20; // characters: a line or JSON element longer than this is no row
const MAX_SHOWN = 200; // characters of a bad row's text kept for its report
const PREVIEW_ROWS = 5;

/** Input kinds: the numbers per rotation and the output names of each kind. */
export const INPUT_KINDS = {
  quaternion: { width: 4, label: 'quaternion' },
  matrix: { width: 9, label: 'rotation matrix (row-major)' },
  euler: { width: 3, label: 'Euler angles' },
  rotvec: { width: 3, label: 'rotation vector' },
  angleAxis: { width: 4, label: 'angle-axis (the angle, then the axis)' },
  mrp: { width: 3, label: 'modified Rodrigues parameters' },
  rodrigues: { width: 3, label: 'Rodrigues (Gibbs) vector' },
};
export const OUTPUT_KINDS = ['quat', 'matrix', 'rotvec', 'euler'];

const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

/** A field's text as a finite number, or undefined (no hex, no empty text, no NaN). */
function numberOf(text) {
  let t = text.length > 0 && text.charCodeAt(0) === 0x2212 ? `-${text.slice(1)}` : text;
  if (!NUMBER.test(t)) {
    t = t.trim();
    if (t.charCodeAt(0) === 34 && t.length > 1 && t.endsWith('"')) t = t.slice(1, -1).trim(); // a quoted CSV number
    if (t.charCodeAt(0) === 0x2212) t = `-${t.slice(1)}`;
    if (!NUMBER.test(t)) return undefined;
  }
  const x = Number(t);
  return Number.isFinite(x) ? x : undefined;
}

const shownText = (text) => (text.length > MAX_SHOWN ? `${text.slice(0, MAX_SHOWN - 1)}…` : text);
const quoted = (text) => JSON.stringify(shownText(text));

// ------------------------------------------------------------ column names

const norm = (name) => String(name).toLowerCase().replace(/[^a-z0-9]+/g, '_').replace(/^_+|_+$/g, '');
const QUAT_PREFIX = /(?:^|_)(?:q|quat|quaternion|orientation|rot|rotation|att|attitude)$/;
const MATRIX_PREFIX = /(?:^|_)(?:r|m|rot|rotation|matrix|dcm|c)$/;
const ROTVEC_PREFIX = /(?:^|_)(?:rotvec|rv|rotation_vector|rot_vec)$/;

/**
 * The rotation columns named by a header: { kind, columns (in the kind's
 * order), seq?, scalarFirst?, degrees? }, or null when the names say nothing.
 * `kind` limits the search to one kind.
 */
export function guessColumns(names, kind = 'auto', seq = 'ZYX') {
  const n = names.map(norm);
  const found = [];
  // Quaternion: a group of w, x, y, z with one prefix (q, quat, orientation...), or plain w, x, y, z.
  if (kind === 'auto' || kind === 'quaternion') {
    const groups = new Map();
    n.forEach((name, i) => {
      const m = /^(.*?)_?([wxyz])$/.exec(name);
      if (!m) return;
      const g = groups.get(m[1]) ?? {};
      if (!(m[2] in g)) g[m[2]] = i;
      groups.set(m[1], g);
    });
    let best = null;
    for (const [prefix, g] of groups) {
      if (!['w', 'x', 'y', 'z'].every((c) => c in g)) continue;
      const rank = QUAT_PREFIX.test(prefix) ? 2 : prefix === '' ? 1 : 0;
      if (rank > 0 && (!best || rank > best.rank)) best = { rank, g };
    }
    if (best) found.push({ kind: 'quaternion', columns: ['w', 'x', 'y', 'z'].map((c) => best.g[c]), scalarFirst: true });
  }
  // Matrix: r11..r33 (or r00..r22, m11.., R_1_1), one prefix.
  if (kind === 'auto' || kind === 'matrix') {
    const groups = new Map();
    n.forEach((name, i) => {
      const m = /^(.*?)_?([0-3])_?([0-3])$/.exec(name);
      if (!m || !MATRIX_PREFIX.test(m[1])) return;
      const g = groups.get(m[1]) ?? {};
      g[m[2] + m[3]] ??= i;
      groups.set(m[1], g);
    });
    for (const g of groups.values()) {
      for (const base of [1, 0]) {
        const keys = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => `${r + base}${c + base}`));
        if (keys.every((k) => k in g)) {
          found.push({ kind: 'matrix', columns: keys.map((k) => g[k]) });
          break;
        }
      }
      if (found.some((f) => f.kind === 'matrix')) break;
    }
  }
  // Euler: roll, pitch, yaw (about x, y, z): for the sequence's axes.
  if (kind === 'auto' || kind === 'euler') {
    const at = {};
    n.forEach((name, i) => {
      const m = /(?:^|_)(roll|pitch|yaw)(?:_|$)/.exec(name);
      if (m && !(m[1] in at)) at[m[1]] = i;
    });
    if ('roll' in at && 'pitch' in at && 'yaw' in at) {
      const s = kind === 'euler' ? seq : 'ZYX';
      const axis = { x: 'roll', y: 'pitch', z: 'yaw' };
      const letters = s.toLowerCase().split('');
      if (new Set(letters).size === 3) {
        const columns = letters.map((a) => at[axis[a]]);
        const words = columns.map((i) => n[i]).join(' ');
        const degrees = /deg/.test(words) ? true : /rad/.test(words) ? false : undefined;
        found.push({ kind: 'euler', columns, seq: s, degrees });
      }
    }
  }
  if (kind === 'auto' || kind === 'rotvec') {
    const groups = new Map();
    n.forEach((name, i) => {
      const m = /^(.*?)_?([xyz])$/.exec(name);
      if (!m || !ROTVEC_PREFIX.test(m[1])) return;
      const g = groups.get(m[1]) ?? {};
      g[m[2]] ??= i;
      groups.set(m[1], g);
    });
    for (const g of groups.values()) {
      if (['x', 'y', 'z'].every((c) => c in g)) {
        found.push({ kind: 'rotvec', columns: ['x', 'y', 'z'].map((c) => g[c]) });
        break;
      }
    }
  }
  return found[0] ?? null;
}

/**
 * Explicit columns: "5-8", "2,3,4,1", "qw qx qy qz" (1-based numbers,
 * ranges or header names), in the order of the kind's numbers.
 */
export function parseColumnList(text, names, count) {
  const words = String(text).trim().split(/[\s,;]+/).filter((w) => w !== '');
  const columns = [];
  const lower = names ? names.map((x) => String(x).toLowerCase()) : null;
  for (const w of words) {
    const range = /^(\d+)\s*[-–]\s*(\d+)$/.exec(w);
    if (range) {
      const a = Number(range[1]), b = Number(range[2]);
      if (a < 1 || b < a || b - a > 16) throw new FileError(`columns: ${quoted(w)} is not a range of column numbers from 1 (such as 5-8)`);
      for (let k = a; k <= b; ++k) columns.push(k - 1);
    } else if (/^\d+$/.test(w)) {
      if (Number(w) < 1) throw new FileError('columns: column numbers start at 1');
      columns.push(Number(w) - 1);
    } else {
      const k = lower ? lower.indexOf(w.toLowerCase()) : -1;
      if (k < 0) throw new FileError(`columns: ${quoted(w)} is ${names ? 'no column name of the header' : 'not a column number, and the file has no header to name columns'}`);
      columns.push(k);
    }
  }
  if (count !== undefined && columns.length !== count) {
    throw new FileError(`columns: ${columns.length} given (${quoted(String(text))}), the rotation needs ${count}`);
  }
  if (new Set(columns).size !== columns.length) throw new FileError(`columns: a column is given twice in ${quoted(String(text))}`);
  return columns;
}

// ------------------------------------------------------------ the plan

function checkOptions(o) {
  const input = { kind: 'auto', scalarFirst: true, seq: 'ZYX', degrees: false, columns: '', header: 'auto', ...o.input };
  const output = { kinds: ['matrix'], scalarFirst: true, seq: 'ZYX', degrees: false, format: 'csv', precision: 0, ...o.output };
  if (!['auto', ...Object.keys(INPUT_KINDS)].includes(input.kind)) throw new FileError(`input kind ${quoted(String(input.kind))}: use auto, ${Object.keys(INPUT_KINDS).join(', ')}`);
  if (!Array.isArray(output.kinds) || output.kinds.length === 0) throw new FileError('choose at least one output kind');
  for (const k of output.kinds) if (!OUTPUT_KINDS.includes(k)) throw new FileError(`output kind ${quoted(String(k))}: use ${OUTPUT_KINDS.join(', ')}`);
  if (!['csv', 'npy', 'json'].includes(output.format)) throw new FileError(`output format ${quoted(String(output.format))}: use csv, npy or json`);
  const p = output.precision ?? 0;
  if (!(p === 0 || p === 'full' || p === null || (Number.isInteger(p) && p >= 1 && p <= 17))) throw new FileError(`precision must be 1 to 17 significant digits or full, got ${quoted(String(p))}`);
  output.precision = p || 'full';
  return { input, output, frames: o.frames ?? null, skipBad: Boolean(o.skipBad), continued: Boolean(o.continued), first: Boolean(o.first) };
}

/** The output's column groups, each { kind, names, key (JSON), nested? }. */
function outputGroups(output) {
  return output.kinds.map((k) => {
    switch (k) {
      case 'quat': {
        const order = output.scalarFirst ? ['w', 'x', 'y', 'z'] : ['x', 'y', 'z', 'w'];
        return { kind: k, width: 4, names: order.map((c) => `q${c}`), key: output.scalarFirst ? 'quaternion' : 'xyzw' };
      }
      case 'matrix':
        return { kind: k, width: 9, names: ['r00', 'r01', 'r02', 'r10', 'r11', 'r12', 'r20', 'r21', 'r22'], key: 'matrix', nested: true };
      case 'rotvec':
        return { kind: k, width: 3, names: ['ex', 'ey', 'ez'], key: 'rotation_vector' };
      default:
        return { kind: k, width: 3, names: [1, 2, 3].map((i) => `${output.seq}_${i}`), key: `euler_${output.seq}` };
    }
  });
}

/** The numbers of one output group for a chunk of rotations (flat). */
function exportGroup(g, rs, output, out) {
  switch (g.kind) {
    case 'quat': return rs.toQuaternions({ scalarFirst: output.scalarFirst }, out);
    case 'matrix': return rs.toMatrices(out);
    case 'rotvec': return rs.toRotationVectors({ degrees: output.degrees }, out);
    default: return rs.toEuler(output.seq, { degrees: output.degrees }, out);
  }
}

const JSON_NUMBER = /^-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?$/;
/** A text cell in JSON: a number as written when JSON can hold it so, else a string (CSV quotes removed). */
function jsonCell(cell) {
  const t = cell.trim();
  if (JSON_NUMBER.test(t)) return t;
  return JSON.stringify(/^".*"$/s.test(t) ? t.slice(1, -1).replace(/""/g, '"') : t);
}
const csvCell = (text) => (/[",\n\r]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text);

/**
 * A streaming converter. write(bytes) takes the file's bytes in any pieces
 * and returns output pieces (Uint8Array, valid until the next write() or
 * end(): their memory is reused, so copy them or hand them on at once); end() returns the last pieces and
 * `head` (bytes that go before all the others: the .npy header, known only
 * at the end). Throws FileError on a bad file, a bad option or (without
 * skipBad) the first bad row. With { continued: true } the bytes are the
 * rest of a file whose first part is converted elsewhere, after a copy of
 * its header line: the header sets the layout and is not written again, a
 * JSON row starts with its separator from the row before, and there is no
 * .npy header. With { first: true } they are that first part: JSON's array
 * is left open, and the .npy header is head(rows) once the total is known.
 */
export function createConverter(lib, options = {}) {
  const { Rotation, RotationArray } = lib;
  const opt = checkOptions(options);
  const { input, output } = opt;
  const groups = outputGroups(output);
  const outWidth = groups.reduce((s, g) => s + g.width, 0);
  const encoder = new TextEncoder();
  const stats = { rows: 0, skipped: 0, bad: [], format: null, delimiter: null, header: null, kind: null, columns: null, seq: null, degrees: null, scalarFirst: null, outputColumns: null };
  const preview = { before: { columns: null, rows: [] }, after: { columns: null, rows: [] } };

  if (opt.frames) {
    try {
      lib.frames.change(opt.frames.from, opt.frames.to); // checked before any row is read
    } catch (e) {
      if (!(e instanceof RangeError || e instanceof TypeError)) throw e;
      throw new FileError(`coordinate conventions: ${e.message}`);
    }
  }

  // The layout, fixed by the first row (and the header): which cells hold the rotation.
  let plan = null;
  let reader = null; // by format: takes bytes, calls row()
  let total = 0; // bytes seen
  let firstBytes = new Uint8Array(0);
  let pending = []; // rows of the current chunk, readable ones and ones with a problem, in file order
  let parts = []; // output pieces of the current write()
  let wroteAny = opt.continued; // JSON: a row was written before (the separator)

  // ---- rows

  /** The plan from the header names (or null) and the first row's cell count. */
  function makePlan(names, count, packed) {
    let guess = null;
    if (input.columns && String(input.columns).trim() !== '') {
      const kind = input.kind === 'auto' ? null : input.kind;
      if (!kind) throw new FileError('with explicit columns, choose the input kind (quaternion, matrix, Euler angles or rotation vector)');
      const width = INPUT_KINDS[kind].width;
      const cols = parseColumnList(input.columns, names, packed ? undefined : width);
      if (packed && cols.length !== 1 && cols.length !== width) throw new FileError(`columns: give ${width} columns, or the one that holds the ${INPUT_KINDS[kind].label}`);
      guess = { kind, columns: cols };
    } else if (names) {
      guess = packed ? packedGuess(names, packed) : guessColumns(names, input.kind, input.seq);
      if (!guess) {
        throw new FileError(`the header (${names.slice(0, 12).map((x) => quoted(String(x))).join(', ')}${names.length > 12 ? ', …' : ''}) names no rotation columns I know ` +
          '(qw, qx, qy, qz; roll, pitch, yaw; r11..r33; rotvec_x..): choose the columns');
      }
    } else {
      const kind = input.kind !== 'auto' ? input.kind : { 4: 'quaternion', 9: 'matrix' }[count];
      if (!kind) {
        throw new FileError(count === 3
          ? 'rows of 3 numbers may be Euler angles or a rotation vector: choose the input kind'
          : `rows of ${count} values: choose the input kind and the columns that hold the rotation (such as 2-5)`);
      }
      const width = INPUT_KINDS[kind].width;
      if (count !== width) throw new FileError(`rows of ${count} values and no header: say which ${width} columns hold the ${INPUT_KINDS[kind].label} (such as ${count - width + 1}-${count})`);
      guess = { kind, columns: Array.from({ length: width }, (_, i) => i) };
    }
    const kind = guess.kind;
    const p = {
      kind,
      width: INPUT_KINDS[kind].width,
      columns: guess.columns,
      packed: guess.columns.length === 1 && INPUT_KINDS[kind].width !== 1,
      seq: guess.seq ?? input.seq,
      degrees: guess.degrees ?? input.degrees,
      // Columns picked by name are in w, x, y, z order already.
      scalarFirst: guess.scalarFirst ?? input.scalarFirst,
      names,
      count,
    };
    const max = Math.max(...p.columns);
    if (max >= count) throw new FileError(`column ${max + 1} was chosen for the rotation, but the first row has ${count}`);
    p.first = Math.min(...p.columns);
    p.isRotation = new Set(p.columns);
    Object.assign(stats, { kind, columns: p.columns.map((c) => (names ? String(names[c]) : c + 1)), seq: kind === 'euler' ? p.seq : null, degrees: kind === 'euler' || kind === 'rotvec' || kind === 'angleAxis' ? p.degrees : null, scalarFirst: kind === 'quaternion' ? p.scalarFirst : null });
    // The output's columns: the passed-through ones in place, the rotation's replaced at the first one's place.
    const outNames = [];
    for (let c = 0; c < count; ++c) {
      if (c === p.first) for (const g of groups) outNames.push(...g.names);
      if (!p.isRotation.has(c)) outNames.push(names ? String(names[c]) : `column ${c + 1}`);
    }
    stats.outputColumns = outNames;
    preview.before.columns = names ? names.map(String) : Array.from({ length: count }, (_, c) => `column ${c + 1}`);
    preview.after.columns = outNames;
    if (output.format === 'csv' && names && !opt.continued) parts.push(encoder.encode(`${outNames.map(csvCell).join(',')}\n`));
    return p;
  }

  function packedGuess(names, packed) {
    const n = names.map(norm);
    for (let i = 0; i < n.length; ++i) {
      const len = packed[i];
      if (!len) continue;
      if (len === 4 && /^(q|quat|quaternion|orientation|rotation|wxyz)$/.test(n[i]) && (input.kind === 'auto' || input.kind === 'quaternion')) return { kind: 'quaternion', columns: [i], scalarFirst: n[i] === 'wxyz' ? true : undefined };
      if (len === 4 && n[i] === 'xyzw' && (input.kind === 'auto' || input.kind === 'quaternion')) return { kind: 'quaternion', columns: [i], scalarFirst: false };
      if (len === 9 && /^(r|m|matrix|rotation|rotation_matrix|dcm)$/.test(n[i]) && (input.kind === 'auto' || input.kind === 'matrix')) return { kind: 'matrix', columns: [i] };
      if (len === 3 && /^(rotvec|rotation_vector|rv)$/.test(n[i]) && (input.kind === 'auto' || input.kind === 'rotvec')) return { kind: 'rotvec', columns: [i] };
      if (len === 3 && /^euler/.test(n[i]) && input.kind === 'euler') return { kind: 'euler', columns: [i] };
    }
    return guessColumns(names, input.kind, input.seq);
  }

  /**
   * One row: cells (texts for passing through), nums (a cell's number, or
   * undefined; an array for a packed JSON cell), where (its line or element)
   * and its text (for reports).
   */
  // The rotation numbers of the chunk's readable rows, one after another.
  let flatRows = 0;
  let flatValues = null;
  let whereOf = (at) => `line ${at}`; // a row's place for people (each reader sets its own)

  /**
   * One row: cells (texts, passed through), nums (each cell's number or
   * undefined, an array for a packed JSON cell; null: read the rotation's
   * cells as numbers here), at (its line or index, see whereOf), its text
   * (for reports) and raw (JSON texts of the cells, for JSON input).
   */
  function row(cells, nums, at, text, raw) {
    if (!plan) throw new FileError('internal: a row before the layout');
    const w = plan.width;
    if (!flatValues) flatValues = new Float64Array(w * CHUNK_ROWS);
    const base = flatRows * w;
    let problem = null;
    if (cells.length !== plan.count) {
      problem = `${cells.length} ${cells.length === 1 ? 'value' : 'values'}, the first row has ${plan.count}`;
    } else if (plan.packed) {
      const v = nums[plan.columns[0]];
      if (!Array.isArray(v) || v.length !== w) problem = `${plan.names ? quoted(String(plan.names[plan.columns[0]])) : `value ${plan.columns[0] + 1}`} must be ${w} numbers`;
      else for (let k = 0; k < w; ++k) flatValues[base + k] = v[k];
    } else {
      const columns = plan.columns;
      for (let k = 0; k < w; ++k) {
        const c = columns[k];
        const x = nums ? nums[c] : numberOf(cells[c]);
        if (typeof x !== 'number') {
          problem = `${plan.names ? `column ${quoted(String(plan.names[c]))}` : `column ${c + 1}`} is not a finite number: ${quoted(cells[c])}`;
          break;
        }
        flatValues[base + k] = x;
      }
    }
    if (!problem && output.format === 'npy') {
      for (let c = 0; c < cells.length; ++c) {
        if (!plan.isRotation.has(c) && typeof (nums ? nums[c] : numberOf(cells[c])) !== 'number') {
          throw new FileError(`${whereOf(at)}: a .npy file holds numbers only, and ${plan.names ? `column ${quoted(String(plan.names[c]))}` : `column ${c + 1}`} holds ${quoted(cells[c])}: choose CSV or JSON output`, { text: shownText(text) });
        }
      }
    }
    if (problem) {
      problemRow(at, text, problem);
      return;
    }
    if (preview.before.rows.length < PREVIEW_ROWS) preview.before.rows.push(cells.map(String));
    pending.push({ cells, nums, slot: flatRows, at, text, raw });
    flatRows += 1;
    if (pending.length >= CHUNK_ROWS) flush();
  }

  /** A row that cannot be read: reported in order with the rows before it, whose rotations the core has not checked yet. */
  function problemRow(at, text, problem) {
    pending.push({ at, text, problem });
    if (!opt.skipBad || pending.length >= CHUNK_ROWS) flush();
  }

  function bad(at, text, message) {
    const where = whereOf(at);
    if (!opt.skipBad) throw new FileError(`${where}: ${message}: ${quoted(text)}`, { where, text: shownText(text) });
    stats.skipped += 1;
    if (stats.bad.length < MAX_REPORTED) stats.bad.push({ where, text: shownText(text), message });
  }

  // ---- the conversion of a chunk

  function build(flat) {
    const o = { scalarFirst: plan.scalarFirst, degrees: plan.degrees };
    switch (plan.kind) {
      case 'quaternion': return RotationArray.fromQuaternions(flat, { scalarFirst: plan.scalarFirst });
      case 'matrix': return RotationArray.fromMatrices(flat);
      case 'rotvec': return RotationArray.fromRotationVectors(flat, { degrees: o.degrees });
      case 'angleAxis': return RotationArray.fromAngleAxis(flat, { degrees: o.degrees });
      case 'mrp': return RotationArray.fromMRP(flat);
      case 'rodrigues': return RotationArray.fromRodrigues(flat);
      default: return RotationArray.fromEuler(plan.seq, flat, { degrees: o.degrees });
    }
  }

  function buildOne(v) {
    switch (plan.kind) {
      case 'quaternion': return Rotation.fromQuaternion(v, { scalarFirst: plan.scalarFirst });
      case 'matrix': return Rotation.fromMatrix(v);
      case 'rotvec': return Rotation.fromRotationVector(v, { degrees: plan.degrees });
      case 'angleAxis': return Rotation.fromAngleAxis(v[0], v.slice(1), { degrees: plan.degrees });
      case 'mrp': return Rotation.fromMRP(v);
      case 'rodrigues': return Rotation.fromRodrigues(v);
      default: return Rotation.fromEuler(plan.seq, v, { degrees: plan.degrees });
    }
  }

  function flush() {
    if (pending.length === 0) return;
    const list = pending;
    pending = [];
    const w = plan.width;
    const values = flatValues;
    const count = flatRows;
    flatRows = 0;
    const fill = (rows) => {
      if (rows.length === count) return values.subarray(0, w * count);
      const flat = new Float64Array(w * rows.length);
      for (let i = 0; i < rows.length; ++i) flat.set(values.subarray(rows[i].slot * w, rows[i].slot * w + w), i * w);
      return flat;
    };
    let rowsNow = count === list.length ? list : list.filter((r) => !r.problem);
    let rs = null;
    if (rowsNow.length > 0) {
      try {
        rs = build(fill(rowsNow));
      } catch (e) {
        if (!(e instanceof RangeError || e instanceof TypeError)) throw e;
      }
    }
    if (!rs || rowsNow.length !== list.length) {
      // The bad rows in file order: those that could not be read, and (when
      // the chunk's call failed) those the core rejects, found one by one
      // with the single-value API's message; then the good rows in one call.
      const good = [];
      for (const r of list) {
        if (r.problem) {
          bad(r.at, r.text, r.problem);
          continue;
        }
        if (!rs) {
          try {
            buildOne(Array.from(values.subarray(r.slot * w, r.slot * w + w)));
          } catch (err) {
            if (!(err instanceof RangeError || err instanceof TypeError)) throw err;
            bad(r.at, r.text, err.message.replace(/^Rotation\.\w+: /, ''));
            continue;
          }
        }
        good.push(r);
      }
      rowsNow = good;
      if (rowsNow.length === 0) return;
      if (!rs) rs = build(fill(rowsNow));
    }
    if (opt.frames) {
      const changed = rs.changeBasis(opt.frames.from, opt.frames.to);
      rs.free();
      rs = changed;
    }
    // Into arrays kept from chunk to chunk, and the WASM memory given back at
    // once: a million rows leave no garbage of this size behind.
    const n = rowsNow.length;
    if (!exported) exported = groups.map((g) => new Float64Array(g.width * CHUNK_ROWS));
    const columns = groups.map((g, k) => exportGroup(g, rs, output, exported[k].subarray(0, g.width * n)));
    rs.free();
    stats.rows += n;
    emitRows(rowsNow, columns);
  }
  let exported = null;

  // ---- writing

  const fmt = (x) => formatNumber(x, output.precision);

  function emitRows(rowsNow, columns) {
    const n = rowsNow.length;
    const count = plan.count;
    if (output.format === 'npy') {
      const K = count - plan.columns.length + outWidth;
      const data = new Float64Array(n * K);
      for (let i = 0; i < n; ++i) {
        const { nums } = rowsNow[i];
        let at = i * K;
        for (let c = 0; c < count; ++c) {
          if (c === plan.first) {
            for (let g = 0; g < groups.length; ++g) {
              const gw = groups[g].width;
              const col = columns[g];
              for (let k = 0; k < gw; ++k) data[at++] = col[i * gw + k];
            }
          }
          if (!plan.isRotation.has(c)) data[at++] = nums ? nums[c] : numberOf(rowsNow[i].cells[c]);
        }
        if (preview.after.rows.length < PREVIEW_ROWS) preview.after.rows.push(Array.from(data.subarray(i * K, (i + 1) * K), (x) => formatNumber(x)));
      }
      parts.push(new Uint8Array(data.buffer));
      return;
    }
    const json = output.format === 'json';
    const objects = json && plan.names;
    let text = '';
    const cellsOf = (i) => {
      // The row's output cells as text (CSV) or JSON values.
      const { cells, raw } = rowsNow[i];
      const out = [];
      for (let c = 0; c < count; ++c) {
        if (c === plan.first) {
          for (let g = 0; g < groups.length; ++g) {
            const gw = groups[g].width;
            const col = columns[g];
            if (objects) {
              const v = [];
              for (let k = 0; k < gw; ++k) v.push(fmt(col[i * gw + k]));
              out.push(groups[g].nested ? `[[${v.slice(0, 3).join(',')}],[${v.slice(3, 6).join(',')}],[${v.slice(6).join(',')}]]` : `[${v.join(',')}]`);
            } else {
              for (let k = 0; k < gw; ++k) out.push(fmt(col[i * gw + k]));
            }
          }
        }
        if (!plan.isRotation.has(c)) {
          if (json) out.push(raw ? raw[c] : jsonCell(cells[c]));
          else out.push(stats.delimiter === ',' ? cells[c] : csvCell(cells[c]));
        }
      }
      return out;
    };
    if (!json) {
      // CSV: straight into bytes (numbers are ASCII): no strings joined per
      // line and no text to encode, which were half the time of a large file.
      const passCells = stats.delimiter === ',';
      // One buffer kept from chunk to chunk: the pieces are valid until the next write().
      const start = csvUsed;
      if (!csvBuffer || csvBuffer.length < start + n * (outWidth * 20 + 2 * count) + 64) {
        const grown = new Uint8Array(Math.max(2 * (csvBuffer?.length ?? 0), start + n * (outWidth * 24 + 2 * count) + 64));
        if (csvBuffer) grown.set(csvBuffer.subarray(0, start));
        csvBuffer = grown;
      }
      let buf = csvBuffer;
      let pos = start;
      const ensure = (extra) => {
        if (pos + extra <= buf.length) return;
        const grown = new Uint8Array(Math.max(2 * buf.length, pos + extra));
        grown.set(buf.subarray(0, pos));
        buf = grown;
        csvBuffer = grown;
      };
      const write = (text) => { // UTF-8; the ASCII part byte by byte
        ensure(3 * text.length + 1);
        for (let j = 0; j < text.length; ++j) {
          const ch = text.charCodeAt(j);
          if (ch > 127) {
            pos += encoder.encodeInto(text.slice(j), buf.subarray(pos)).written;
            return;
          }
          buf[pos++] = ch;
        }
      };
      const isRotation = plan.isRotation;
      const precision = output.precision;
      for (let i = 0; i < n; ++i) {
        if (preview.after.rows.length < PREVIEW_ROWS) {
          const out = cellsOf(i);
          preview.after.rows.push(out);
          write(`${out.join(',')}\n`);
          continue;
        }
        const { cells } = rowsNow[i];
        let sep = false;
        for (let c = 0; c < count; ++c) {
          if (c === plan.first) {
            for (let g = 0; g < groups.length; ++g) {
              const col = columns[g];
              for (let k = i * groups[g].width, end = k + groups[g].width; k < end; ++k) {
                ensure(NUMBER_BYTES + 1);
                if (sep) buf[pos++] = 44;
                pos = writeNumber(col[k], precision, buf, pos);
                sep = true;
              }
            }
          }
          if (!isRotation.has(c)) {
            if (sep) {
              ensure(1);
              buf[pos++] = 44;
            }
            write(passCells ? cells[c] : csvCell(cells[c]));
            sep = true;
          }
        }
        ensure(1);
        buf[pos++] = 10;
      }
      parts.push(buf.subarray(start, pos));
      csvUsed = pos;
      return;
    }
    // JSON (CSV returned above).
    for (let i = 0; i < n; ++i) {
      const out = cellsOf(i);
      if (preview.after.rows.length < PREVIEW_ROWS) preview.after.rows.push(out);
      let line;
      if (objects) {
        const keys = outputKeys();
        line = `{${out.map((v, k) => `${JSON.stringify(keys[k])}:${v}`).join(',')}}`;
      } else {
        line = `[${out.join(',')}]`;
      }
      text += `${wroteAny ? ',\n' : '[\n'}${line}`;
      wroteAny = true;
    }
    parts.push(encoder.encode(text));
  }

  let keysCache = null;
  function outputKeys() {
    if (keysCache) return keysCache;
    keysCache = [];
    for (let c = 0; c < plan.count; ++c) {
      if (c === plan.first) for (const g of groups) keysCache.push(g.key);
      if (!plan.isRotation.has(c)) keysCache.push(String(plan.names[c]));
    }
    return keysCache;
  }

  // ---- readers

  /** Delimited text, line by line. */
  function textReader() {
    const decoder = new TextDecoder('utf-8', { fatal: true });
    let rest = '';
    let line = 0;
    let delimiter = null;
    let names = null;
    stats.format = 'text';
    const split = (t) => {
      if (delimiter === null) return t.trim().split(/\s+/);
      if (delimiter !== ',' || !t.includes('"')) return delimiter === ',' ? t.split(',') : t.split(delimiter).map((x) => x.trim());
      // CSV with quotes: a quoted field keeps its quotes (it passes through as written).
      const out = [];
      let cur = '';
      let inQuote = false;
      for (let i = 0; i < t.length; ++i) {
        const ch = t[i];
        if (ch === '"') inQuote = !inQuote;
        if (ch === ',' && !inQuote) { out.push(cur); cur = ''; } else cur += ch;
      }
      out.push(cur);
      return out;
    };
    const unquote = (x) => { const t = x.trim(); return /^".*"$/s.test(t) ? t.slice(1, -1).replace(/""/g, '"') : t; };
    // A plain CSV line (no quotes) read without splitting it: the rotation's
    // numbers straight into the chunk (readNumber), the other cells cut out
    // as they are. Anything else (a cell that is not a plain decimal, a count
    // that differs) returns false, and the line is read the general way,
    // which words its problem.
    let slotOf = null; // column -> place in the rotation, or -1
    const quickRow = (t) => {
      if (t.indexOf('"') >= 0) return false;
      const count = plan.count;
      const w = plan.width;
      if (!slotOf) {
        slotOf = new Int32Array(count).fill(-1);
        plan.columns.forEach((c, k) => { slotOf[c] = k; });
      }
      if (!flatValues) flatValues = new Float64Array(w * CHUNK_ROWS);
      const base = flatRows * w;
      const cells = new Array(count);
      let from = 0;
      for (let c = 0; c < count; ++c) {
        let to = t.indexOf(',', from);
        if (to < 0) {
          if (c !== count - 1) return false;
          to = t.length;
        } else if (c === count - 1) return false;
        const slot = slotOf[c];
        if (slot >= 0) {
          const x = readNumber(t, from, to);
          if (x !== x) return false;
          flatValues[base + slot] = x;
        } else {
          cells[c] = t.slice(from, to);
        }
        from = to + 1;
      }
      pending.push({ cells, nums: null, slot: flatRows, at: line, text: t, raw: undefined });
      flatRows += 1;
      if (pending.length >= CHUNK_ROWS) flush();
      return true;
    };
    const take = (raw) => {
      line += 1;
      const t = raw.endsWith('\r') ? raw.slice(0, -1) : raw;
      const first = t.charCodeAt(0), last = t.charCodeAt(t.length - 1);
      const trimmed = first > 32 && last > 32 ? t : t.trim(); // most lines have no space to trim
      if (trimmed === '' || trimmed.startsWith('#') || trimmed.startsWith('%')) return;
      if (!plan) {
        delimiter = t.includes('\t') ? '\t' : t.includes(',') ? ',' : t.includes(';') ? ';' : null;
        stats.delimiter = delimiter ?? 'whitespace';
        const cells = split(t);
        const isHeader = input.header === true || (input.header === 'auto' && cells.some((c) => numberOf(unquote(c)) === undefined));
        if (isHeader) {
          names = cells.map(unquote);
          stats.header = names;
          plan = makePlan(names, names.length);
          return;
        }
        plan = makePlan(null, cells.length);
      }
      if (delimiter === ',' && t === trimmed && output.format !== 'npy' && preview.before.rows.length >= PREVIEW_ROWS && quickRow(t)) return;
      const cells = split(t);
      const nums = new Array(cells.length);
      for (let c = 0; c < cells.length; ++c) {
        if (plan.isRotation.has(c) || output.format === 'npy') nums[c] = numberOf(cells[c]);
      }
      row(cells, nums, line, trimmed);
    };
    return {
      /** Lines read so far. */
      get lines() {
        return line;
      },
      write(bytes, last) {
        let chunk;
        try {
          chunk = decoder.decode(bytes, { stream: !last });
        } catch {
          throw new FileError(`the file is not UTF-8 text after line ${line} (byte ${total - bytes.length} onwards): a text file, NumPy .npy or JSON is needed`);
        }
        let start = 0;
        const text = rest + chunk;
        for (let nl = text.indexOf('\n', start); nl >= 0; nl = text.indexOf('\n', start)) {
          take(text.slice(start, nl));
          start = nl + 1;
        }
        rest = text.slice(start);
        if (rest.length > MAX_LINE) throw new FileError(`line ${line + 1} is longer than ${MAX_LINE} characters: no row of rotations`);
        if (last && rest !== '') {
          take(rest);
          rest = '';
        }
      },
    };
  }

  /** JSON: one top-level array; each element is parsed on its own (bounded memory). */
  function jsonReader() {
    const decoder = new TextDecoder('utf-8', { fatal: true });
    let state = 'start'; // start, element, between, done
    let depth = 0;
    let inString = false;
    let escape = false;
    let element = '';
    let index = 0;
    let line = 1;
    let elementLine = 1;
    let keys = null;
    stats.format = 'json';
    whereOf = (at) => at; // "element k (line l)", made by the reader
    const finishElement = () => {
      index += 1;
      const text = element.trim();
      element = '';
      const where = `element ${index} (line ${elementLine})`;
      let value;
      try {
        value = JSON.parse(text);
      } catch (e) {
        problemRow(where, text, `not JSON (${e.message})`);
        return;
      }
      const flatNumbers = (v) => (Array.isArray(v) && v.every((x) => typeof x === 'number') ? v
        : Array.isArray(v) && v.length > 0 && v.every((r) => Array.isArray(r) && r.every((x) => typeof x === 'number')) ? v.flat() : null);
      let cells, nums, raw;
      if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
        if (!keys) {
          keys = Object.keys(value);
          stats.header = keys;
          const packed = keys.map((k) => flatNumbers(value[k])?.length);
          plan = makePlan(keys, keys.length, packed);
        }
        cells = [];
        nums = [];
        raw = [];
        let missing = null;
        for (const k of keys) {
          if (!Object.hasOwn(value, k)) { missing = k; break; }
          const v = value[k];
          raw.push(JSON.stringify(v));
          cells.push(typeof v === 'string' ? v : JSON.stringify(v));
          nums.push(typeof v === 'number' ? v : plan.packed ? flatNumbers(v) ?? undefined : undefined);
        }
        if (missing !== null) { problemRow(where, text, `it has no ${quoted(missing)}`); return; }
        if (Object.keys(value).length !== keys.length) { problemRow(where, text, `its keys differ from the first element's (${keys.map((k) => quoted(k)).join(', ')})`); return; }
      } else if (Array.isArray(value)) {
        const numbers = flatNumbers(value);
        const items = numbers ?? value;
        if (!plan) plan = makePlan(null, items.length);
        if (keys) { problemRow(where, text, 'an array among objects'); return; }
        cells = items.map((v) => (typeof v === 'string' ? v : JSON.stringify(v)));
        raw = items.map((v) => JSON.stringify(v));
        nums = items.map((v) => (typeof v === 'number' ? v : undefined));
      } else {
        if (!plan) throw new FileError(`${where}: each element of the array must be a row (an array of numbers, or an object), got ${quoted(text)}`);
        problemRow(where, text, 'not a row (an array or an object)');
        return;
      }
      row(cells, nums, where, text, raw);
    };
    return {
      write(bytes, last) {
        let chunk;
        try {
          chunk = decoder.decode(bytes, { stream: !last });
        } catch {
          throw new FileError(`the file is not UTF-8 text near line ${line}: a text file, NumPy .npy or JSON is needed`);
        }
        let from = 0;
        for (let i = 0; i < chunk.length; ++i) {
          const ch = chunk.charCodeAt(i);
          if (ch === 10) line += 1;
          if (state === 'element') {
            if (inString) {
              if (escape) escape = false;
              else if (ch === 92) escape = true;
              else if (ch === 34) inString = false;
              continue;
            }
            if (ch === 34) inString = true;
            else if (ch === 91 || ch === 123) depth += 1;
            else if (ch === 93 || ch === 125) {
              if (depth === 0) { // the end of the top-level array
                element += chunk.slice(from, i);
                if (element.trim() !== '') finishElement();
                state = 'done';
                from = i + 1;
                continue;
              }
              depth -= 1;
            } else if (ch === 44 && depth === 0) {
              element += chunk.slice(from, i);
              finishElement();
              from = i + 1;
              elementLine = line;
            }
            continue;
          }
          if (ch === 32 || ch === 9 || ch === 10 || ch === 13 || (state === 'start' && ch === 0xfeff)) continue;
          if (state === 'start') {
            if (ch !== 91) throw new FileError(`a JSON file must hold one array of rows ([...]); it starts with ${quoted(chunk.slice(i, i + 20))}`);
            state = 'element';
            from = i + 1;
            elementLine = line;
          } else if (state === 'done') {
            throw new FileError(`line ${line}: text after the end of the JSON array: ${quoted(chunk.slice(i, i + 20))}`);
          }
        }
        if (state === 'element') {
          element += chunk.slice(from);
          if (element.length > MAX_LINE) throw new FileError(`element ${index + 1} (line ${elementLine}) is longer than ${MAX_LINE} characters: no row of rotations`);
        }
        if (last && state !== 'done') throw new FileError(state === 'start' ? 'the JSON file holds no array' : `the JSON array is not closed: the file ends inside element ${index + 1} (line ${elementLine})`);
      },
    };
  }

  /** NumPy .npy: the header, then rows of K numbers. */
  function npyReader() {
    let header = null;
    let buffer = new Uint8Array(0);
    let rowIndex = 0;
    stats.format = 'npy';
    whereOf = (at) => `row ${at}`;
    let width = 0, bytesPer = 8, little = true, rowBytes = 0, expected = 0;
    const readHeader = () => {
      if (buffer.length < 10) return false;
      const major = buffer[6];
      const lenBytes = major === 1 ? 2 : 4;
      if (![1, 2, 3].includes(major)) throw new FileError(`a .npy file of format version ${major}.${buffer[7]}, which I cannot read (1.0 to 3.0)`);
      if (buffer.length < 8 + lenBytes) return false;
      const dv = new DataView(buffer.buffer, buffer.byteOffset, buffer.length);
      const len = lenBytes === 2 ? dv.getUint16(8, true) : dv.getUint32(8, true);
      const start = 8 + lenBytes;
      if (len > 65536) throw new FileError(`the .npy header says it is ${len} bytes long: no .npy file`);
      if (buffer.length < start + len) return false;
      const text = new TextDecoder('latin1').decode(buffer.subarray(start, start + len));
      const descr = /'descr'\s*:\s*'([^']*)'/.exec(text)?.[1];
      const fortran = /'fortran_order'\s*:\s*(True|False)/.exec(text)?.[1];
      const shapeText = /'shape'\s*:\s*\(([^)]*)\)/.exec(text)?.[1];
      if (descr === undefined || fortran === undefined || shapeText === undefined) throw new FileError(`the .npy header cannot be read: ${quoted(text.trim())}`);
      const m = /^([<>|=])f([48])$/.exec(descr);
      if (!m) throw new FileError(`the .npy array holds ${quoted(descr)}; I read float64 (<f8) and float32 (<f4) arrays`);
      little = m[1] !== '>';
      bytesPer = Number(m[2]);
      const shape = shapeText.split(',').map((s) => s.trim()).filter((s) => s !== '').map(Number);
      if (fortran === 'True' && shape.length > 1) throw new FileError('the .npy array is in Fortran (column-major) order: save it with np.ascontiguousarray(a) first');
      if (shape.length === 3 && shape[1] === 3 && shape[2] === 3) width = 9;
      else if (shape.length === 2) width = shape[1];
      else throw new FileError(`the .npy array has shape (${shape.join(', ')}${shape.length === 1 ? ',' : ''}); I read (N, K) rows and (N, 3, 3) matrices`);
      if (!(width >= 1)) throw new FileError(`the .npy array has shape (${shape.join(', ')}): rows without numbers`);
      expected = shape[0];
      rowBytes = width * bytesPer;
      header = { shape };
      stats.header = null;
      plan = makePlan(null, width);
      buffer = buffer.slice(start + len);
      return true;
    };
    const rows = () => {
      const n = Math.floor(buffer.length / rowBytes);
      if (n === 0) return;
      const dv = new DataView(buffer.buffer, buffer.byteOffset, n * rowBytes);
      for (let i = 0; i < n; ++i) {
        rowIndex += 1;
        const nums = new Array(width);
        const cells = new Array(width);
        let finite = true;
        for (let k = 0; k < width; ++k) {
          const at = i * rowBytes + k * bytesPer;
          const x = bytesPer === 8 ? dv.getFloat64(at, little) : dv.getFloat32(at, little);
          cells[k] = formatNumber(x);
          if (Number.isFinite(x)) nums[k] = x;
          else finite = false;
        }
        if (rowIndex > expected) throw new FileError(`the .npy file holds more rows than its header's ${expected}`);
        const where = rowIndex;
        if (!finite) problemRow(where, cells.join(' '), `${cells.filter((c, k) => nums[k] === undefined).join(', ')} is not a finite number`);
        else row(cells, nums, where, cells.join(' '));
      }
      buffer = buffer.slice(n * rowBytes);
    };
    return {
      write(bytes, last) {
        if (bytes.length) {
          const joined = new Uint8Array(buffer.length + bytes.length);
          joined.set(buffer);
          joined.set(bytes, buffer.length);
          buffer = joined;
        }
        if (!header && !readHeader()) {
          if (last) throw new FileError('the .npy file ends inside its header');
          return;
        }
        rows();
        if (last) {
          if (buffer.length) throw new FileError(`the .npy file ends inside row ${rowIndex + 1} (${buffer.length} of its ${rowBytes} bytes)`);
          if (rowIndex !== expected) throw new FileError(`the .npy header says ${expected} rows, the file holds ${rowIndex}`);
        }
      },
    };
  }

  /** The reader for the first bytes (after at least a few of them). */
  function choose(head, last) {
    if (head.length === 0) throw new FileError('the file is empty (0 bytes): nothing to convert');
    if (head.length < 6 && !last) return null;
    if (head[0] === 0x93 && String.fromCharCode(...head.subarray(1, 6)) === 'NUMPY') return npyReader();
    if (head.length < 512 && !last) return null;
    const sample = head.subarray(0, 4096);
    for (let i = 0; i < sample.length; ++i) {
      const b = sample[i];
      if (b === 0 || (b < 8) || (b > 13 && b < 32 && b !== 27)) {
        throw new FileError(`this is a binary file (byte 0x${b.toString(16).padStart(2, '0')} at offset ${i}), not text (CSV, TSV, whitespace), NumPy .npy or JSON`);
      }
    }
    // JSON starts with '[' (after a byte-order mark and white space).
    let i = 0;
    if (head[0] === 0xef && head[1] === 0xbb && head[2] === 0xbf) i = 3;
    while (i < head.length && (head[i] === 32 || head[i] === 9 || head[i] === 10 || head[i] === 13)) ++i;
    if (head[i] === 0x5b) return jsonReader();
    if (head[i] === 0x7b) throw new FileError('the JSON file holds an object; I read an array of rows ([{...}, {...}] or [[...], [...]])');
    return textReader();
  }

  let csvBuffer = null; // the CSV output's bytes, reused by each write()
  let csvUsed = 0;
  function take(bytes, last) {
    parts = [];
    csvUsed = 0;
    total += bytes.length;
    if (!reader) {
      const head = new Uint8Array(firstBytes.length + bytes.length);
      head.set(firstBytes);
      head.set(bytes, firstBytes.length);
      reader = choose(head, last);
      if (!reader) {
        firstBytes = head;
        return parts;
      }
      firstBytes = null;
      bytes = head;
    }
    reader.write(bytes, last);
    if (last) {
      flush();
      if (!plan) throw new FileError('the file holds no rows (only blank lines or comments)');
      if (output.format === 'json' && !opt.first) parts.push(encoder.encode(wroteAny ? '\n]\n' : '[]\n'));
    } else if (pending.length >= CHUNK_ROWS) {
      flush();
    }
    return parts;
  }

  function npyHead(rows = stats.rows) {
    const K = plan.count - plan.columns.length + outWidth;
    let dict = `{'descr': '<f8', 'fortran_order': False, 'shape': (${rows}, ${K}), }`;
    const total = 10 + dict.length + 1;
    dict += ' '.repeat((64 - (total % 64)) % 64) + '\n';
    const head = new Uint8Array(10 + dict.length);
    head.set([0x93, 78, 85, 77, 80, 89, 1, 0, dict.length & 255, dict.length >> 8]);
    for (let i = 0; i < dict.length; ++i) head[10 + i] = dict.charCodeAt(i);
    return head;
  }

  return {
    stats,
    preview,
    /** Lines of text read so far (text files; 0 for others). */
    get lines() {
      return reader?.lines ?? 0;
    },
    /** Bytes of the file, in order; returns output pieces. */
    write: (bytes) => take(bytes, false),
    /**
     * The end of the file: the last pieces, and `head` to put before all
     * (the .npy header) or an empty array.
     */
    end() {
      const last = take(new Uint8Array(0), true);
      return { parts: last, head: output.format === 'npy' && !opt.continued ? npyHead() : new Uint8Array(0) };
    },
    /** The .npy header for a file of `rows` rows in all (the first part's, see above), or an empty array. */
    head: (rows) => (output.format === 'npy' ? npyHead(rows) : new Uint8Array(0)),
    /** The MIME type and file name ending of the output. */
    get type() {
      return { csv: ['text/csv', '.csv'], npy: ['application/octet-stream', '.npy'], json: ['application/json', '.json'] }[output.format];
    },
  };
}

/**
 * Convert a whole file held in memory (tests, small files): pieces of
 * `chunkBytes` bytes go through the streaming converter.
 * @returns {{ bytes: Uint8Array, stats, preview }}
 */
export function convertBytes(lib, bytes, options, chunkBytes = 65536) {
  const conv = createConverter(lib, options);
  const pieces = [];
  for (let at = 0; at < bytes.length; at += chunkBytes) {
    for (const p of conv.write(bytes.subarray(at, Math.min(bytes.length, at + chunkBytes)))) pieces.push(p.slice()); // valid until the next write()
  }
  const { parts, head } = conv.end();
  pieces.push(...parts);
  const length = head.length + pieces.reduce((s, p) => s + p.length, 0);
  const out = new Uint8Array(length);
  out.set(head);
  let at = head.length;
  for (const p of pieces) {
    out.set(p, at);
    at += p.length;
  }
  return { bytes: out, stats: conv.stats, preview: conv.preview };
}
