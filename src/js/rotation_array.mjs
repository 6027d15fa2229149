// RotationArray: many rotations at once, over flat typed arrays.
//
// The fast path next to the single-value Rotation. It holds N canonical unit
// quaternions [w, x, y, z] in one Float64Array (plain JS memory: nothing to
// free) and runs the same flat core kernels as Rotation (src/core/batch.hpp),
// on chunks copied through the core's
// static scratch buffer: one call per chunk, so a call's cost is the copies
// plus the kernel, and converting any number of rotations never grows the
// WASM heap. Nothing is computed here; this file moves numbers and words
// errors.
//
// Errors: wrong type or shape (including lengths that do not fit together)
// is a TypeError; a bad element a RangeError naming its index and values.
// Constructors return nothing on error. A method writing into a caller's
// `out` that can fail (apply, on a non-finite vector) may have written the
// elements before the bad one; those from the bad one on are untouched.
import { describe, parseSequence, readOptions } from './validate.mjs';

const DEG = Math.PI / 180;

// Handed over by index.mjs (connect below): the loaded core, status codes,
// the error wording, and the package-internal ways into Rotation. Nothing of
// this is reachable from outside the package.
let internal = null;

/** @package Called once by index.mjs. */
export function connect(parts) {
  internal = parts;
}

/**
 * @package For the benchmark and the tests (not exported by the package):
 * the WASM memory's size in bytes, to show that batches do not grow it.
 */
export function wasmHeapBytes() {
  return core('wasmHeapBytes').heap.buffer.byteLength;
}

const token = Symbol('rotcalc.RotationArray');

// Scratch layout (doubles from the start of the buffer): [0, 32) holds the
// mean's accumulator (sums and compensations) and result, then broadcast
// operands, then one region per streamed operand. A chunk of CHUNK_DOUBLES
// (256 KiB) in all stays in L2 while it is copied in, converted and copied
// out; 2^12 to 2^17 doubles measured within 10% of each other.
const RESERVED = 32;
const SUMS = 0;
const MEAN = 24; // after the mean's 21 sums (mean_sums_size in src/core/batch.hpp)
const CHUNK_DOUBLES = 1 << 15;

function core(where) {
  const c = internal && internal.core();
  if (!c) throw new Error(`${where}: call and await init() before using rotcalc`);
  return c;
}

/**
 * Run `call` over n elements, chunk by chunk through the scratch buffer.
 * operands: { data, width, output?, broadcast? }; a broadcast operand is one
 * element (width doubles) used for all n and passed with stride 0.
 * call(addresses, count) returns a status (ok = 0) or nothing.
 * Returns null, or { status, index } for the first bad element.
 */
function run(c, n, operands, call) {
  const base = c.scratch / 8;
  let used = RESERVED;
  let perElement = 0;
  const addresses = new Array(operands.length);
  const offsets = new Array(operands.length);
  for (let k = 0; k < operands.length; ++k) {
    const op = operands[k];
    if (op.broadcast) {
      offsets[k] = used;
      c.heap.set(op.data, base + used);
      addresses[k] = c.scratch + used * 8;
      used += op.width;
    } else {
      perElement += op.width;
    }
  }
  const chunk = Math.max(1, Math.floor(Math.min(CHUNK_DOUBLES, c.capacity - used) / perElement));
  let at = used;
  for (let k = 0; k < operands.length; ++k) {
    if (operands[k].broadcast) continue;
    offsets[k] = at;
    addresses[k] = c.scratch + at * 8;
    at += chunk * operands[k].width;
  }
  for (let start = 0; start < n; start += chunk) {
    const count = Math.min(chunk, n - start);
    const heap = c.heap; // re-read: a grown memory replaces the view
    for (let k = 0; k < operands.length; ++k) {
      const op = operands[k];
      if (op.broadcast || op.output) continue;
      const w = op.width;
      heap.set(op.data.subarray(start * w, (start + count) * w), base + offsets[k]);
    }
    const status = call(addresses, count);
    if (status) return { status, index: start + c.errorIndex() };
    for (let k = 0; k < operands.length; ++k) {
      const op = operands[k];
      if (!op.output) continue;
      const w = op.width;
      const from = base + offsets[k];
      op.data.set(c.heap.subarray(from, from + count * w), start * w);
    }
  }
  return null;
}

/**
 * A flat array of numbers with `width` per element, as a Float64Array
 * (plain arrays and other numeric typed arrays are converted).
 */
function flat(where, name, value, width, what) {
  const per = width === 1 ? `one number per ${what}` : `${width} numbers per ${what}`;
  let data;
  // isView first: a Proxy of a Float64Array passes instanceof but is no typed array.
  const view = ArrayBuffer.isView(value);
  if (view && value instanceof Float64Array) data = value;
  else if (view && !(value instanceof DataView) && !(value instanceof BigInt64Array) &&
    !(value instanceof BigUint64Array)) {
    data = Float64Array.from(value);
  } else if (Array.isArray(value)) {
    // Each element read once into the copy, then used from it (a getter or
    // a Proxy cannot pass the check with one value and give another).
    const length = value.length;
    const first = length > 0 ? value[0] : 0;
    if (typeof first !== 'number') throw notNumber(where, name, 0, first, per);
    data = new Float64Array(length);
    data[0] = first;
    for (let i = 1; i < length; ++i) {
      const x = value[i];
      if (typeof x !== 'number') throw notNumber(where, name, i, x, per);
      data[i] = x;
    }
  } else {
    throw new TypeError(`${where}: ${name} must be a Float64Array (or an array of numbers) of ${per}, got ${describe(value)}`);
  }
  if (data.length % width !== 0) {
    throw new TypeError(`${where}: ${name} must hold ${width} numbers per ${what}; its length ${data.length} is not a multiple of ${width}`);
  }
  return data;
}

function notNumber(where, name, i, x, per) {
  return new TypeError(`${where}: ${name}[${i}] must be a number, got ${describe(x)}` +
    (Array.isArray(x) ? ` (${name} is flat: ${per}, one after another)` : ''));
}

/** `out` when given (a Float64Array of exactly `length`), else a new one. */
function output(where, out, length, what) {
  if (out === undefined) return new Float64Array(length);
  if (!(out instanceof Float64Array) || out.length !== length) {
    throw new TypeError(`${where}: out must be a Float64Array of length ${length} (${what}), got ${out instanceof Float64Array ? `length ${out.length}` : describe(out)}`);
  }
  return out;
}

/** (options?, out?) or (out): a typed array where the options go is `out`. */
function optionsAndOut(where, options, out, defaults) {
  if (ArrayBuffer.isView(options)) {
    if (out !== undefined) throw new TypeError(`${where}: pass (out), (options) or (options, out); got two arrays`);
    return [defaults, options];
  }
  return [readOptions(where, options, defaults), out];
}

/** One element of `data` as a plain array, for messages. */
function element(data, i, width) {
  return Array.from(data.subarray(i * width, (i + 1) * width));
}

/** The error for element i of input `name`: its index, its entries, why. */
function elementError(where, name, what, data, width, i, status, detail) {
  const values = element(data, i, width);
  const label = `${what} ${i} (${name}[${i * width}..${i * width + width - 1}])`;
  if (status === internal.Status.non_finite) {
    const k = values.findIndex((x) => !Number.isFinite(x));
    if (k < 0) return new RangeError(`${where}: ${label}: its length overflows a double: ${describe(values)}`);
    return new RangeError(`${where}: ${label}: ${name}[${i * width + k}] must be a finite number, got ${values[k]} in ${describe(values)}`);
  }
  return internal.coreError(where, label, status, values, detail);
}

/**
 * Lengths of operands that broadcast: each is 1 or the common length.
 * Returns the common length or throws a TypeError naming them.
 */
function commonLength(where, lengths, names) {
  let n = 1;
  for (const l of lengths) if (l !== 1) n = l;
  for (let k = 0; k < lengths.length; ++k) {
    if (lengths[k] !== 1 && lengths[k] !== n) {
      const shown = lengths.map((l, j) => `${names[j]} has ${l}`).join(', ');
      throw new TypeError(`${where}: lengths do not match (${shown}); they must be equal, or 1 for one used with every element`);
    }
  }
  return n;
}

/** An operand with n elements (stride: width) or one broadcast to all (stride 0). */
function operand(data, width, length) {
  return { data, width, broadcast: length === 1 };
}

/**
 * Many rotations, immutable, held as N canonical unit quaternions
 * [w, x, y, z] (w > 0, or w == 0 and the first non-zero of x, y, z
 * positive). Nothing to free. Element i agrees exactly with the single-value
 * Rotation built from the same input: both run the same core kernels.
 */
export class RotationArray {
  #q;

  /** @private Use the static constructors. */
  constructor(key, q) {
    if (key !== token) {
      throw new TypeError('new RotationArray(): use RotationArray.fromQuaternions() or another from*() constructor');
    }
    this.#q = q;
    // Frozen (no own properties, so this is all freezing does): one per
    // array, unlike Rotation, where it cost a third of a single conversion.
    Object.preventExtensions(this);
  }

  /** A Rotation or RotationArray operand as { data, length }. */
  static #rotations(where, name, value) {
    if (value instanceof RotationArray) return { data: value.#q, length: value.length };
    if (value instanceof internal.Rotation) {
      const data = new Float64Array(4);
      internal.quaternionOf(value, data, 0);
      return { data, length: 1 };
    }
    throw new TypeError(`${where}: ${name} must be a RotationArray or a Rotation, got ${describe(value)}`);
  }

  /** Build from a core kernel writing canonical quaternions: in -> q. */
  static #build(where, name, what, data, width, call, detail = () => []) {
    const c = core(where);
    const n = data.length / width;
    const q = new Float64Array(4 * n);
    const bad = run(c, n, [{ data, width }, { data: q, width: 4, output: true }], (a, count) => call(c, a[0], count, a[1]));
    if (bad) throw elementError(where, name, what, data, width, bad.index, bad.status, detail(c));
    return new RotationArray(token, q);
  }

  /** q: 4 numbers per rotation, [w, x, y, z] (or [x, y, z, w] with scalarFirst: false); each normalised. */
  static fromQuaternions(q, options) {
    const where = 'RotationArray.fromQuaternions';
    const { scalarFirst } = readOptions(where, options, { scalarFirst: true });
    const data = flat(where, 'q', q, 4, 'quaternion');
    return RotationArray.#build(where, 'q', 'quaternion', data, 4,
      (c, i, n, o) => c.from_quaternions(i, n, scalarFirst, o));
  }

  /** m: 9 numbers per rotation, row-major; accepted and rejected as Rotation.fromMatrix does. */
  static fromMatrices(m, options) {
    const where = 'RotationArray.fromMatrices';
    const { orthonormalize, tolerance } = readOptions(where, options, { orthonormalize: false, tolerance: 1e-6 });
    if (typeof tolerance !== 'number' || !(tolerance >= 0) || tolerance === Infinity) {
      throw new RangeError(`${where}: options.tolerance must be a finite number >= 0, got ${tolerance}`);
    }
    const data = flat(where, 'm', m, 9, 'matrix');
    return RotationArray.#build(where, 'm', 'matrix', data, 9,
      (c, i, n, o) => c.from_matrices(i, n, tolerance, orthonormalize, o, 0),
      (c) => [c.errorDetail(0), c.errorDetail(1), tolerance]);
  }

  /** e: 3 numbers per rotation, the Euler vector theta * v (chapter section 1.2). */
  static fromRotationVectors(e, options) {
    const where = 'RotationArray.fromRotationVectors';
    const { degrees } = readOptions(where, options, { degrees: false });
    const data = flat(where, 'e', e, 3, 'rotation vector');
    const scale = degrees ? DEG : 1;
    return RotationArray.#build(where, 'e', 'rotation vector', data, 3,
      (c, i, n, o) => c.from_rotation_vectors(i, n, scale, o));
  }

  /** angles: one number per axis of seq (1 to 3) per rotation, in its order (see Rotation.fromEuler). */
  static fromEuler(seq, angles, options) {
    const where = 'RotationArray.fromEuler';
    const { degrees } = readOptions(where, options, { degrees: false });
    const { axes, intrinsic, count } = parseSequence(where, seq, true);
    const what = ['angle', 'angle pair', 'angle triple'][count - 1];
    let data = flat(where, 'angles', angles, count, what);
    if (count < 3) { // completed to triples: the added axes turn by 0 (parseSequence)
      const n = data.length / count;
      const triples = new Float64Array(3 * n);
      for (let i = 0; i < n; ++i) for (let k = 0; k < count; ++k) triples[3 * i + k] = data[count * i + k];
      data = triples;
    }
    const scale = degrees ? DEG : 1;
    return RotationArray.#build(where, 'angles', what, data, 3,
      (c, i, n, o) => c.from_euler(axes[0], axes[1], axes[2], intrinsic, i, n, scale, o));
  }

  /** The rotations of an array of Rotation values, in order. */
  static fromRotations(list) {
    const where = 'RotationArray.fromRotations';
    core(where);
    if (!Array.isArray(list)) throw new TypeError(`${where}: rotations must be an array of Rotation values, got ${describe(list)}`);
    const q = new Float64Array(4 * list.length);
    for (let i = 0; i < list.length; ++i) {
      if (!(list[i] instanceof internal.Rotation)) {
        throw new TypeError(`${where}: rotations[${i}] must be a Rotation, got ${describe(list[i])}`);
      }
      internal.quaternionOf(list[i], q, 4 * i);
    }
    return new RotationArray(token, q);
  }

  /** The number of rotations. */
  get length() {
    return this.#q.length / 4;
  }

  /**
   * Rotation i as a single value; a negative i counts from the end. Unlike
   * Array.prototype.at, an index outside the array is a RangeError, not undefined.
   */
  at(i) {
    const where = 'RotationArray.at';
    if (!Number.isInteger(i)) throw new TypeError(`${where}: index must be an integer, got ${describe(i)}`);
    const n = this.length;
    const k = i < 0 ? i + n : i;
    if (k < 0 || k >= n) {
      throw new RangeError(`${where}: index ${i} is outside ${n ? `[${-n}, ${n - 1}]` : 'the array'} (length ${n})`);
    }
    const q = this.#q;
    return internal.fromCanonical(q[4 * k], q[4 * k + 1], q[4 * k + 2], q[4 * k + 3]);
  }

  /** Run a kernel q (4 per element) -> `width` per element into out. */
  #export(where, width, out, what, call) {
    const c = core(where);
    const n = this.length;
    const result = output(where, out, width * n, what);
    run(c, n, [{ data: this.#q, width: 4 }, { data: result, width, output: true }], (a, count) => call(c, a[0], count, a[1]));
    return result;
  }

  /**
   * 4 numbers per rotation, canonical: [w, x, y, z], or [x, y, z, w] with
   * { scalarFirst: false }. Called as (out), (options) or (options, out).
   */
  toQuaternions(options, out) {
    const where = 'RotationArray.toQuaternions';
    const [{ scalarFirst }, target] = optionsAndOut(where, options, out, { scalarFirst: true });
    const q = this.#q;
    const result = output(where, target, q.length, '4 per rotation');
    if (scalarFirst) {
      result.set(q);
    } else {
      // The stored numbers in another order, as Rotation.toQuaternion does.
      for (let i = 0; i < q.length; i += 4) {
        result[i] = q[i + 1];
        result[i + 1] = q[i + 2];
        result[i + 2] = q[i + 3];
        result[i + 3] = q[i];
      }
    }
    return result;
  }

  /** 9 numbers per rotation, row-major. */
  toMatrices(out) {
    return this.#export('RotationArray.toMatrices', 9, out, '9 per rotation',
      (c, q, n, o) => c.to_matrices(q, n, o));
  }

  /** 3 numbers per rotation, norm in [0, pi] (or degrees). Called as (out), (options) or (options, out). */
  toRotationVectors(options, out) {
    const where = 'RotationArray.toRotationVectors';
    const [{ degrees }, target] = optionsAndOut(where, options, out, { degrees: false });
    const scale = degrees ? DEG : 1;
    return this.#export(where, 3, target, '3 per rotation',
      (c, q, n, o) => c.to_rotation_vectors(q, n, scale, o));
  }

  /**
   * 3 angles per rotation in the order of seq, in SciPy's ranges (see
   * Rotation.toEuler). The gimbal-lock flags are not returned; use at(i).toEuler
   * for one. Called as (seq, out), (seq, options) or (seq, options, out).
   */
  toEuler(seq, options, out) {
    const where = 'RotationArray.toEuler';
    const [{ degrees }, target] = optionsAndOut(where, options, out, { degrees: false });
    const { axes, intrinsic } = parseSequence(where, seq);
    const scale = degrees ? DEG : 1;
    return this.#export(where, 3, target, '3 per rotation',
      (c, q, n, o) => c.to_euler(axes[0], axes[1], axes[2], intrinsic, q, n, scale, o, 0));
  }

  /** The rotation angle of each, in [0, pi]: toAngleAxis().angle of each element. */
  magnitudes(out) {
    return this.#export('RotationArray.magnitudes', 1, out, '1 per rotation',
      (c, q, n, o) => c.magnitudes(q, n, 1, o));
  }

  /** R_i^-1 of each. */
  inverse() {
    const where = 'RotationArray.inverse';
    const c = core(where);
    const q = new Float64Array(this.#q.length);
    run(c, this.length, [{ data: this.#q, width: 4 }, { data: q, width: 4, output: true }],
      (a, n) => c.inverse(a[0], n, a[1]));
    return new RotationArray(token, q);
  }

  /**
   * Each orientation in other coordinate conventions, R' = P R Q^T, in one
   * core pass: the arguments of Rotation.changeBasis, (from, to) or
   * ({ world: [from, to], body: [from, to] }). Element i agrees exactly with
   * at(i).changeBasis(...).
   */
  changeBasis(from, to) {
    const where = 'RotationArray.changeBasis';
    const c = core(where);
    const { P, Q } = internal.frameChange(where, from, to, arguments.length);
    const q = new Float64Array(this.#q.length);
    const bad = run(c, this.length, [
      { data: this.#q, width: 4 }, { data: P, width: 9, broadcast: true }, { data: Q, width: 9, broadcast: true },
      { data: q, width: 4, output: true },
    ], (a, n) => c.module.change_basis(a[0], n, a[1], a[2], internal.basisTolerance, a[3]));
    if (bad) throw internal.coreError(where, 'the change', bad.status, [from, to]);
    return new RotationArray(token, q);
  }

  /**
   * R_this[i] * R_other[i]: other is applied first, as in Rotation.multiply.
   * other: a RotationArray of the same length, or a Rotation (or a
   * RotationArray of length 1) used for every element; an array of length 1
   * here is likewise used for every element of other.
   */
  multiply(other) {
    const where = 'RotationArray.multiply';
    const c = core(where);
    const b = RotationArray.#rotations(where, 'other', other);
    const n = commonLength(where, [this.length, b.length], ['this', 'other']);
    const q = new Float64Array(4 * n);
    const A = operand(this.#q, 4, this.length);
    const B = operand(b.data, 4, b.length);
    if (n === 1) A.broadcast = B.broadcast = false;
    run(c, n, [A, B, { data: q, width: 4, output: true }],
      (a, count) => c.multiply(a[0], A.broadcast ? 0 : 4, a[1], B.broadcast ? 0 : 4, count, a[2]));
    return new RotationArray(token, q);
  }

  /**
   * Rotate vectors (3 numbers each). Broadcasting, as NumPy's and SciPy's:
   *   3N numbers for N rotations: rotation i applied to vector i;
   *   3 numbers (one vector): every rotation applied to it, 3N out;
   *   an array of length 1: its rotation applied to every vector, 3M out.
   * out (optional) may be `vectors` itself (in place). A non-finite entry is
   * a RangeError naming it; elements of out before it may have been written.
   */
  apply(vectors, out) {
    const where = 'RotationArray.apply';
    const c = core(where);
    const v = flat(where, 'vectors', vectors, 3, 'vector');
    const m = v.length / 3;
    const n = commonLength(where, [this.length, m], ['this', 'vectors']);
    const result = output(where, out, 3 * n, '3 per result vector');
    const Q = operand(this.#q, 4, this.length);
    const V = operand(v, 3, m);
    if (n === 1) Q.broadcast = V.broadcast = false;
    if (V.broadcast) {
      const k = element(v, 0, 3).findIndex((x) => !Number.isFinite(x));
      if (k >= 0) throw new RangeError(`${where}: vectors[${k}] must be a finite number, got ${v[k]} in ${describe(v)}`);
    }
    const bad = run(c, n, [Q, V, { data: result, width: 3, output: true }],
      (a, count) => c.apply_checked(a[0], Q.broadcast ? 0 : 4, a[1], V.broadcast ? 0 : 3, count, a[2]));
    if (bad) {
      const k = bad.index * 3 + c.errorDetail(0);
      throw new RangeError(`${where}: vector ${bad.index} (vectors[${3 * bad.index}..${3 * bad.index + 2}]): ` +
        `vectors[${k}] must be a finite number, got ${v[k]} in ${describe(element(v, bad.index, 3))}`);
    }
    return result;
  }

  /**
   * Spherical linear interpolation from this (t = 0) to other (t = 1) along
   * the shorter arc, element by element: this[i] (this[i]^-1 other[i])^t.
   * other: a RotationArray or a Rotation; t: a number, or one number per
   * element. Each of this, other and t may have length 1 and is then used
   * for every element (e.g. one pair at many t). Any finite t is allowed;
   * outside [0, 1] the arc is extended.
   */
  slerp(other, t) {
    const where = 'RotationArray.slerp';
    const c = core(where);
    const b = RotationArray.#rotations(where, 'other', other);
    let times;
    if (typeof t === 'number') {
      if (!Number.isFinite(t)) throw new RangeError(`${where}: t must be a finite number, got ${t}`);
      times = Float64Array.of(t);
    } else if (Array.isArray(t) || ArrayBuffer.isView(t)) {
      times = flat(where, 't', t, 1, 'element');
    } else {
      throw new TypeError(`${where}: t must be a number, or one number per element (a Float64Array or an array), got ${describe(t)}`);
    }
    const n = commonLength(where, [this.length, b.length, times.length], ['this', 'other', 't']);
    const q = new Float64Array(4 * n);
    const A = operand(this.#q, 4, this.length);
    const B = operand(b.data, 4, b.length);
    const T = operand(times, 1, times.length);
    if (n === 1) A.broadcast = B.broadcast = T.broadcast = false;
    const bad = run(c, n, [A, B, T, { data: q, width: 4, output: true }],
      (a, count) => c.slerp(a[0], A.broadcast ? 0 : 4, a[1], B.broadcast ? 0 : 4,
        a[2], T.broadcast ? 0 : 1, count, a[3]));
    if (bad) {
      const tb = times[T.broadcast ? 0 : bad.index];
      throw new RangeError(Number.isFinite(tb)
        ? `${where}: t = ${tb} is too large to extrapolate (element ${bad.index})`
        : `${where}: t[${bad.index}] must be a finite number, got ${tb}`);
    }
    return new RotationArray(token, q);
  }

  /**
   * The chordal L2 mean, as a Rotation: the R minimising
   * sum_i w_i ||R_i - R||_F^2 (the top eigenvector of sum_i w_i q_i q_i^T).
   * weights: one finite number >= 0 per rotation (default all 1), not all 0.
   * When the minimiser is not unique (e.g. two rotations a half turn apart,
   * equal weights) one of them is returned.
   */
  mean(weights) {
    const where = 'RotationArray.mean';
    const c = core(where);
    const n = this.length;
    if (n === 0) throw new RangeError(`${where}: the mean of an empty RotationArray is undefined`);
    let w = null;
    if (weights !== undefined) {
      w = flat(where, 'weights', weights, 1, 'rotation');
      if (w.length !== n) {
        throw new TypeError(`${where}: weights must hold one number per rotation (${n}), got ${w.length}`);
      }
    }
    const base = c.scratch / 8;
    c.heap.fill(0, base + SUMS, base + MEAN);
    const sums = c.scratch + SUMS * 8;
    const operands = [{ data: this.#q, width: 4 }];
    if (w) operands.push({ data: w, width: 1 });
    const bad = run(c, n, operands, (a, count) => c.mean_accumulate(a[0], w ? a[1] : 0, count, sums));
    if (bad) {
      const rule = bad.status === internal.Status.non_finite ? 'must be finite' : 'must be >= 0';
      throw new RangeError(`${where}: weights[${bad.index}] ${rule}, got ${w[bad.index]}`);
    }
    const s = c.mean_finish(sums, c.scratch + MEAN * 8);
    if (s === internal.Status.zero_norm) throw new RangeError(`${where}: every weight is 0; the mean is undefined`);
    if (s !== internal.Status.ok) throw internal.coreError(where, 'the weighted sum', s, weights ?? []);
    const h = c.heap;
    const o = base + MEAN;
    return internal.fromCanonical(h[o], h[o + 1], h[o + 2], h[o + 3]);
  }

  toString() {
    return `RotationArray(length=${this.length})`;
  }
}
