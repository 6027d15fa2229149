// Many rotations at once: HeapArray and memory (doubles in WASM memory),
// RotationArray (N canonical quaternions in a HeapArray) and convert(), over
// the core's flat kernels (src/core/batch.hpp). HeapArrays are read and
// written in place; plain typed arrays go in chunks through the core's static
// scratch buffer (one call per chunk; the heap never grows for them). Nothing
// is computed here; this file moves numbers and words errors.
//
// Errors: wrong type or shape is a TypeError; a bad element a RangeError
// naming its index and values. Constructors return nothing on error; a call
// writing into `out` may have written the elements before the bad one.
import { describe, parseSequence, readOptions } from './validate.mjs';

const DEG = Math.PI / 180;

// From index.mjs (connect): the core, status codes, error wording, and the
// package-internal ways into Rotation.
let internal = null;

/** @package Called once by index.mjs. */
export function connect(parts) {
  internal = parts;
}

const token = Symbol('rotcalc.RotationArray');

// Scratch (doubles): [0, 32) the mean's sums and result, then broadcast
// operands, then one region per streamed operand. A chunk of CHUNK_DOUBLES
// (256 KiB) stays in L2; 2^12 to 2^17 measured within 10% of each other.
const RESERVED = 32;
const SUMS = 0;
const MEAN = 24; // after the mean's 21 sums (mean_sums_size in src/core/batch.hpp)
const CHUNK_DOUBLES = 1 << 15;

function core(where) {
  const c = internal && internal.core();
  if (!c) throw new Error(`${where}: call and await init() before using rotcalc`);
  return c;
}

// ---------------------------------------------------------------- HeapArray

// WASM memory grows to 2 GiB at most (Emscripten's default): 2^28 doubles.
const MAX_DOUBLES = 2 ** 28;

// Frees forgotten HeapArrays (and so RotationArrays); held value: the address.
const registry = new FinalizationRegistry((address) => {
  const c = internal && internal.core();
  if (c) c.module.heap_free(address);
});

const heapToken = Symbol('rotcalc.HeapArray');
let heapParts; // (h) => { address, length } or null: set in HeapArray's static block

/**
 * `length` doubles in WASM memory (memory.alloc). `array` is a live view,
 * re-derived after memory growth (which detaches old views). Batch calls
 * read and write a HeapArray in place. A forgotten one is freed when collected.
 */
export class HeapArray {
  #address;
  #length;
  #view = null;
  #freed = false;

  static {
    heapParts = (h) => (h !== null && typeof h === 'object' && #address in h ? h : null);
  }

  /** @private Use memory.alloc(length). */
  constructor(key, address, length) {
    if (key !== heapToken) throw new TypeError('new HeapArray(): use memory.alloc(length) from init()');
    this.#address = address;
    this.#length = length;
    registry.register(this, address, this);
    Object.preventExtensions(this);
  }

  /** @package { address, length }; a freed one is a TypeError. */
  static locate(where, name, h) {
    if (h.#freed) throw new TypeError(`${where}: ${name} is a HeapArray that was freed; alloc a new one`);
    return { address: h.#address, length: h.#length };
  }

  /** The number of doubles. */
  get length() {
    return this.#length;
  }

  /** Whether free() was called. */
  get freed() {
    return this.#freed;
  }

  get array() {
    if (this.#freed) throw new TypeError('HeapArray.array: this HeapArray was freed; alloc a new one');
    const buffer = core('HeapArray.array').heap.buffer;
    if (this.#view === null || this.#view.buffer !== buffer) {
      this.#view = new Float64Array(buffer, this.#address, this.#length);
    }
    return this.#view;
  }

  free() {
    if (!heapParts(this)) throw foreign('HeapArray.free', 'this', this);
    if (this.#freed) throw new TypeError('HeapArray.free: this HeapArray was already freed');
    this.#freed = true;
    this.#view = null;
    registry.unregister(this);
    core('HeapArray.free').module.heap_free(this.#address);
  }

  toString() {
    return `HeapArray(length=${this.#length}${this.#freed ? ', freed' : ''})`;
  }
}

function foreign(where, name, value) {
  return new TypeError(`${where}: ${name} is not a HeapArray of this rotcalc module, got ${describe(value)}`);
}

function allocate(where, length) {
  const c = core(where);
  const address = c.module.heap_alloc(length);
  if (address === 0) {
    throw new RangeError(`${where}: cannot allocate ${length} doubles: WASM memory is full (2 GiB at most)`);
  }
  return new HeapArray(heapToken, address, length);
}

export const memory = Object.freeze({
  alloc(length) {
    const where = 'memory.alloc';
    if (!Number.isInteger(length) || length < 0 || length > MAX_DOUBLES) {
      throw new RangeError(`${where}: length must be a whole number of doubles from 0 to 2^28, got ${describe(length)}`);
    }
    return allocate(where, length);
  },
  get byteLength() {
    return core('memory.byteLength').heap.buffer.byteLength;
  },
});

// ---------------------------------------------------------------- moving numbers

/**
 * Run `call(addresses, count)` (a status, 0 = ok, or nothing) over n
 * elements, chunk by chunk. operands: { data, width, output?, broadcast? }
 * (copied through the scratch buffer) or { address, width, broadcast? } (in
 * place); a broadcast operand is one element, passed with stride 0.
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
    if (op.address !== undefined) continue;
    if (op.broadcast) {
      offsets[k] = used;
      c.heap.set(op.data.subarray(0, op.width), base + used);
      addresses[k] = c.scratch + used * 8;
      used += op.width;
    } else {
      perElement += op.width;
    }
  }
  const chunk = perElement === 0 ? Math.max(1, n)
    : Math.max(1, Math.floor(Math.min(CHUNK_DOUBLES, c.capacity - used) / perElement));
  let at = used;
  for (let k = 0; k < operands.length; ++k) {
    const op = operands[k];
    if (op.broadcast || op.address !== undefined) continue;
    offsets[k] = at;
    addresses[k] = c.scratch + at * 8;
    at += chunk * op.width;
  }
  for (let start = 0; start < n; start += chunk) {
    const count = Math.min(chunk, n - start);
    const heap = c.heap; // re-read: a grown memory replaces the view
    for (let k = 0; k < operands.length; ++k) {
      const op = operands[k];
      if (op.address !== undefined) {
        addresses[k] = op.address + (op.broadcast ? 0 : start * op.width * 8);
        continue;
      }
      if (op.broadcast || op.output) continue;
      const w = op.width;
      heap.set(op.data.subarray(start * w, (start + count) * w), base + offsets[k]);
    }
    const status = call(addresses, count);
    if (status) return { status, index: start + c.errorIndex() };
    for (let k = 0; k < operands.length; ++k) {
      const op = operands[k];
      if (!op.output || op.address !== undefined) continue;
      const w = op.width;
      const from = base + offsets[k];
      op.data.set(c.heap.subarray(from, from + count * w), start * w);
    }
  }
  return null;
}

/**
 * An input: { address, length, view() } for a HeapArray or a view on WASM
 * memory (in place), else { data, length, view() } (converted by flat).
 */
function source(where, name, value, width, what) {
  const place = heapPlace(where, name, value);
  if (place) {
    if (place.length % width !== 0) {
      throw new TypeError(`${where}: ${name} must hold ${width} numbers per ${what}; its length ${place.length} is not a multiple of ${width}`);
    }
    return place;
  }
  const data = flat(where, name, value, width, what);
  return { data, length: data.length, view: () => data };
}

/** { address, length, view } when value lives in WASM memory, else null. */
function heapPlace(where, name, value) {
  if (value instanceof Float64Array) {
    const c = internal && internal.core();
    if (c && value.buffer === c.heap.buffer) {
      const address = value.byteOffset, length = value.length;
      return { address, length, view: () => new Float64Array(c.heap.buffer, address, length) };
    }
    return null;
  }
  if (value === null || typeof value !== 'object' || ArrayBuffer.isView(value) || Array.isArray(value)) return null;
  const h = heapParts(value);
  if (!h) {
    if ('array' in value && typeof value.free === 'function') throw foreign(where, name, value);
    return null;
  }
  const { address, length } = HeapArray.locate(where, name, h);
  return { address, length, view: () => h.array };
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
    throw new TypeError(`${where}: ${name} must be a Float64Array, a HeapArray (or an array of numbers) of ${per}, got ${describe(value)}`);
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

/** Where results go: { result (returned), data | address }; `out` or a new Float64Array. */
function output(where, out, length, what) {
  if (out === undefined) {
    const data = new Float64Array(length);
    return { result: data, data, length };
  }
  const place = heapPlace(where, 'out', out);
  const size = place ? place.length : out instanceof Float64Array ? out.length : -1;
  if (size !== length) {
    throw new TypeError(`${where}: out must be a Float64Array or a HeapArray of length ${length} (${what}), got ${size >= 0 ? `length ${size}` : describe(out)}`);
  }
  if (place) return { result: out, address: place.address, length };
  return { result: out, data: out, length };
}

/** In place, an output may be its input only exactly (same start, same width). */
function noOverlap(where, input, inputWidth, target, outputWidth) {
  if (input.address === undefined || target.address === undefined) return;
  const a0 = input.address, a1 = a0 + input.length * 8;
  const b0 = target.address, b1 = b0 + target.length * 8;
  if (a1 <= b0 || b1 <= a0 || (a0 === b0 && a1 === b1 && inputWidth === outputWidth)) return;
  throw new TypeError(`${where}: out overlaps the input in WASM memory (in place, out may only be the input itself)`);
}

/** (options?, out?) or (out): a typed array or HeapArray where the options go is `out`. */
function optionsAndOut(where, options, out, defaults) {
  if (ArrayBuffer.isView(options) || heapParts(options)) {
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

/** An operand (a source() or an output) with n elements (stride: width) or one broadcast to all (stride 0). */
function operand(place, width, length) {
  return place.address !== undefined
    ? { address: place.address, width, broadcast: length === 1 }
    : { data: place.data, width, broadcast: length === 1 };
}

/** t of slerp and power: one finite number for all, or one per element. */
function exponents(where, t) {
  if (typeof t === 'number') {
    if (!Number.isFinite(t)) throw new RangeError(`${where}: t must be a finite number, got ${t}`);
    const data = Float64Array.of(t);
    return { data, length: 1, view: () => data };
  }
  if (Array.isArray(t) || ArrayBuffer.isView(t) || heapParts(t)) return source(where, 't', t, 1, 'element');
  throw new TypeError(`${where}: t must be a number, or one number per element (a Float64Array, a HeapArray or an array), got ${describe(t)}`);
}

/**
 * Many rotations, immutable, held as N canonical unit quaternions
 * [w, x, y, z] (w > 0, or w == 0 and the first non-zero of x, y, z
 * positive) in WASM memory: free() gives it back at once, else it is freed
 * when the array is collected. Element i agrees exactly with the
 * single-value Rotation built from the same input: both run the same core
 * kernels. What it holds was validated once, when it was made.
 */
export class RotationArray {
  #h; // HeapArray of 4 N doubles
  #n;

  /** @private Use the static constructors. */
  constructor(key, h) {
    if (key !== token) {
      throw new TypeError('new RotationArray(): use RotationArray.fromQuaternions() or another from*() constructor');
    }
    this.#h = h;
    this.#n = h.length / 4;
    // Frozen: it has no own properties.
    Object.preventExtensions(this);
  }

  #address(where) {
    if (this.#h.freed) throw new TypeError(`${where}: this RotationArray was freed`);
    return HeapArray.locate(where, 'this', this.#h).address;
  }

  /** A Rotation or RotationArray operand as { place, length }. */
  static #rotations(where, name, value) {
    if (value instanceof RotationArray) {
      if (value.#h.freed) throw new TypeError(`${where}: ${name} is a RotationArray that was freed`);
      return { place: { address: value.#address(where) }, length: value.#n };
    }
    if (value instanceof internal.Rotation) {
      const data = new Float64Array(4);
      internal.quaternionOf(value, data, 0);
      return { place: { data }, length: 1 };
    }
    throw new TypeError(`${where}: ${name} must be a RotationArray or a Rotation, got ${describe(value)}`);
  }

  /** A new array of n rotations, written by fill(address). */
  static #make(where, n, fill) {
    const h = allocate(where, 4 * n);
    let done = false;
    try {
      fill(HeapArray.locate(where, 'the result', h).address);
      done = true;
    } finally {
      if (!done) h.free();
    }
    return new RotationArray(token, h);
  }

  /** Build from a core kernel writing canonical quaternions: in -> q. */
  static #build(where, name, what, value, width, call, detail = () => []) {
    const c = core(where);
    const input = source(where, name, value, width, what);
    const n = input.length / width;
    return RotationArray.#make(where, n, (q) => {
      const bad = run(c, n, [operand(input, width, 0), { address: q, width: 4 }], (a, count) => call(c, a[0], count, a[1]));
      if (bad) throw elementError(where, name, what, input.view(), width, bad.index, bad.status, detail(c));
    });
  }

  /** q: 4 numbers per rotation, [w, x, y, z] (or [x, y, z, w] with scalarFirst: false); each normalised. */
  static fromQuaternions(q, options) {
    const where = 'RotationArray.fromQuaternions';
    const { scalarFirst } = readOptions(where, options, { scalarFirst: true });
    return RotationArray.#build(where, 'q', 'quaternion', q, 4,
      (c, i, n, o) => c.from_quaternions(i, n, scalarFirst, o));
  }

  /** m: 9 numbers per rotation, row-major; accepted and rejected as Rotation.fromMatrix does. */
  static fromMatrices(m, options) {
    const where = 'RotationArray.fromMatrices';
    const { orthonormalize, tolerance } = readOptions(where, options, { orthonormalize: false, tolerance: 1e-6 });
    checkTolerance(where, tolerance);
    return RotationArray.#build(where, 'm', 'matrix', m, 9,
      (c, i, n, o) => c.from_matrices(i, n, tolerance, orthonormalize, o, 0),
      (c) => [c.errorDetail(0), c.errorDetail(1), tolerance]);
  }

  /** e: 3 numbers per rotation, the Euler vector theta * v (chapter section 1.2). */
  static fromRotationVectors(e, options) {
    const where = 'RotationArray.fromRotationVectors';
    const { degrees } = readOptions(where, options, { degrees: false });
    const scale = degrees ? DEG : 1;
    return RotationArray.#build(where, 'e', 'rotation vector', e, 3,
      (c, i, n, o) => c.from_rotation_vectors(i, n, scale, o));
  }

  /** angles: one number per axis of seq (1 to 3) per rotation, in its order (see Rotation.fromEuler). */
  static fromEuler(seq, angles, options) {
    const where = 'RotationArray.fromEuler';
    const { degrees } = readOptions(where, options, { degrees: false });
    const { axes, intrinsic, count } = parseSequence(where, seq, true);
    const scale = degrees ? DEG : 1;
    let input = angles, what = 'angle triple';
    if (count < 3) { // completed to triples: the added axes turn by 0 (parseSequence)
      what = count === 1 ? 'angle' : 'angle pair';
      const data = flat(where, 'angles', angles, count, what);
      const n = data.length / count;
      // Named here, in the caller's layout: the core sees the completed
      // triples, whose indices and added zeros are not the caller's.
      const j = data.findIndex((x) => !Number.isFinite(x));
      if (j >= 0) throw elementError(where, 'angles', what, data, count, Math.floor(j / count), internal.Status.non_finite);
      input = new Float64Array(3 * n);
      for (let i = 0; i < n; ++i) for (let k = 0; k < count; ++k) input[3 * i + k] = data[count * i + k];
    }
    return RotationArray.#build(where, 'angles', what, input, 3,
      (c, i, n, o) => c.from_euler(axes[0], axes[1], axes[2], intrinsic, i, n, scale, o));
  }

  /** angle, x, y, z per rotation (chapter eq. 1.29): the axis of any length but 0, as Rotation.fromAngleAxis. */
  static fromAngleAxis(angleAxis, options) {
    const where = 'RotationArray.fromAngleAxis';
    const { degrees } = readOptions(where, options, { degrees: false });
    const scale = degrees ? DEG : 1;
    return RotationArray.#build(where, 'angleAxis', 'angle-axis', angleAxis, 4,
      (c, i, n, o) => c.from_angle_axis(i, n, scale, o));
  }

  /** 3 modified Rodrigues parameters per rotation, as Rotation.fromMRP. */
  static fromMRP(p) {
    return RotationArray.#build('RotationArray.fromMRP', 'p', 'MRP vector', p, 3,
      (c, i, n, o) => c.module.from_mrp(i, n, o));
  }

  /** 3 Rodrigues (Gibbs) parameters per rotation, as Rotation.fromRodrigues. */
  static fromRodrigues(g) {
    return RotationArray.#build('RotationArray.fromRodrigues', 'g', 'Rodrigues vector', g, 3,
      (c, i, n, o) => c.module.from_rodrigues(i, n, o));
  }

  /** n identity rotations. */
  static identity(n) {
    const where = 'RotationArray.identity';
    core(where);
    if (!Number.isInteger(n) || n < 0) throw new RangeError(`${where}: n must be a whole number >= 0, got ${describe(n)}`);
    const h = allocate(where, 4 * n);
    const q = h.array;
    for (let i = 0; i < n; ++i) q[4 * i] = 1;
    return new RotationArray(token, h);
  }

  /**
   * Rotation values and RotationArrays, in order, as one array (SciPy's
   * Rotation.concatenate).
   */
  static concat(list) {
    const where = 'RotationArray.concat';
    core(where);
    if (!Array.isArray(list)) throw new TypeError(`${where}: list must be an array of Rotation and RotationArray values, got ${describe(list)}`);
    const parts = list.map((v, i) => RotationArray.#rotations(where, `list[${i}]`, v));
    const n = parts.reduce((sum, p) => sum + p.length, 0);
    const h = allocate(where, 4 * n);
    let at = 0;
    for (const p of parts) {
      const { data, address } = p.place;
      h.array.set(data ?? core(where).heap.subarray(address / 8, address / 8 + 4 * p.length), at);
      at += 4 * p.length;
    }
    return new RotationArray(token, h);
  }

  /** The rotations of an array of Rotation values, in order. */
  static fromRotations(list) {
    const where = 'RotationArray.fromRotations';
    core(where);
    if (!Array.isArray(list)) throw new TypeError(`${where}: rotations must be an array of Rotation values, got ${describe(list)}`);
    const n = list.length;
    for (let i = 0; i < n; ++i) {
      if (!(list[i] instanceof internal.Rotation)) {
        throw new TypeError(`${where}: rotations[${i}] must be a Rotation, got ${describe(list[i])}`);
      }
    }
    const h = allocate(where, 4 * n);
    const q = h.array;
    for (let i = 0; i < n; ++i) internal.quaternionOf(list[i], q, 4 * i);
    return new RotationArray(token, h);
  }

  /** The number of rotations. */
  get length() {
    return this.#n;
  }

  /** Whether free() was called. */
  get freed() {
    return this.#h.freed;
  }

  /** Give the WASM memory of the quaternions back now; any later use is a TypeError. */
  free() {
    if (this.#h.freed) throw new TypeError('RotationArray.free: this RotationArray was already freed');
    this.#h.free();
  }

  /**
   * Rotation i as a single value; a negative i counts from the end. Unlike
   * Array.prototype.at, an index outside the array is a RangeError, not undefined.
   */
  at(i) {
    const where = 'RotationArray.at';
    this.#address(where);
    if (!Number.isInteger(i)) throw new TypeError(`${where}: index must be an integer, got ${describe(i)}`);
    const n = this.#n;
    const k = i < 0 ? i + n : i;
    if (k < 0 || k >= n) {
      throw new RangeError(`${where}: index ${i} is outside ${n ? `[${-n}, ${n - 1}]` : 'the array'} (length ${n})`);
    }
    const q = this.#h.array;
    return internal.fromCanonical(q[4 * k], q[4 * k + 1], q[4 * k + 2], q[4 * k + 3]);
  }

  /** Run a kernel q (4 per element) -> `width` per element into out. */
  #export(where, width, out, what, call) {
    const c = core(where);
    const q = this.#address(where);
    const n = this.#n;
    const target = output(where, out, width * n, what);
    noOverlap(where, { address: q, length: 4 * n }, 4, target, width);
    run(c, n, [{ address: q, width: 4 }, { ...operand(target, width, 0), output: true }], (a, count) => call(c, a[0], count, a[1]));
    return target.result;
  }

  /**
   * 4 numbers per rotation, canonical: [w, x, y, z], or [x, y, z, w] with
   * { scalarFirst: false }. Called as (out), (options) or (options, out).
   */
  toQuaternions(options, out) {
    const where = 'RotationArray.toQuaternions';
    const [{ scalarFirst }, target] = optionsAndOut(where, options, out, { scalarFirst: true });
    return this.#export(where, 4, target, '4 per rotation',
      (c, q, n, o) => c.to_quaternions(q, n, scalarFirst, o));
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

  /** 3 angles per rotation in the order of seq, ranges as Rotation.toEuler (no gimbal-lock flags). */
  toEuler(seq, options, out) {
    const where = 'RotationArray.toEuler';
    const [{ degrees }, target] = optionsAndOut(where, options, out, { degrees: false });
    const { axes, intrinsic } = parseSequence(where, seq);
    const scale = degrees ? DEG : 1;
    return this.#export(where, 3, target, '3 per rotation',
      (c, q, n, o) => c.to_euler(axes[0], axes[1], axes[2], intrinsic, q, n, scale, o, 0));
  }

  /** angle, x, y, z per rotation, angle in [0, pi] (or degrees), as Rotation.toAngleAxis. Called as (out), (options) or (options, out). */
  toAngleAxis(options, out) {
    const where = 'RotationArray.toAngleAxis';
    const [{ degrees }, target] = optionsAndOut(where, options, out, { degrees: false });
    const scale = degrees ? DEG : 1;
    return this.#export(where, 4, target, '4 per rotation', (c, q, n, o) => c.to_angle_axis(q, n, scale, o));
  }

  /** 3 modified Rodrigues parameters per rotation, |p| <= 1. */
  toMRP(out) {
    return this.#export('RotationArray.toMRP', 3, out, '3 per rotation', (c, q, n, o) => c.module.to_mrp(q, n, o));
  }

  /** 3 Rodrigues (Gibbs) parameters per rotation; a half turn among them is a RangeError naming it. */
  toRodrigues(out) {
    const where = 'RotationArray.toRodrigues';
    const c = core(where);
    const q = this.#address(where);
    const n = this.#n;
    const target = output(where, out, 3 * n, '3 per rotation');
    noOverlap(where, { address: q, length: 4 * n }, 4, target, 3);
    const bad = run(c, n, [{ address: q, width: 4 }, { ...operand(target, 3, 0), output: true }],
      (a, count) => c.module.to_rodrigues(a[0], count, a[1]));
    if (bad) {
      throw new RangeError(`${where}: rotation ${bad.index} is a half turn (angle pi, |w| <= 2^-50), which has no Rodrigues (Gibbs) vector: tan(angle/2) is infinite; ${this.at(bad.index)}`);
    }
    return target.result;
  }

  /** The angle between this[i] and other[i] in [0, pi] (or degrees); other broadcasts from length 1. */
  angleTo(other, options) {
    const where = 'RotationArray.angleTo';
    const c = core(where);
    const q = this.#address(where);
    const { degrees } = readOptions(where, options, { degrees: false });
    const b = RotationArray.#rotations(where, 'other', other);
    const n = commonLength(where, [this.#n, b.length], ['this', 'other']);
    const A = operand({ address: q }, 4, this.#n);
    const B = operand(b.place, 4, b.length);
    if (n === 1) A.broadcast = B.broadcast = false;
    const target = output(where, undefined, n, '1 per rotation');
    run(c, n, [A, B, { ...operand(target, 1, 0), output: true }],
      (a, count) => c.angle_between(a[0], A.broadcast ? 0 : 4, a[1], B.broadcast ? 0 : 4, count, degrees ? DEG : 1, a[2]));
    return target.result;
  }

  /** this[i].equals(other[i], tolerance) for each i, as a Uint8Array of 0 and 1. */
  equals(other, tolerance = 1e-12) {
    const where = 'RotationArray.equals';
    if (typeof tolerance !== 'number' || !(tolerance >= 0)) throw new RangeError(`${where}: tolerance must be a number >= 0, got ${describe(tolerance)}`);
    const angles = this.angleTo(other);
    return Uint8Array.from(angles, (a) => (a <= tolerance ? 1 : 0));
  }

  /** Rotations start..end-1 (negative indices count from the end, as Array.prototype.slice). */
  slice(start = 0, end = this.#n) {
    const where = 'RotationArray.slice';
    const n = this.#n;
    const clamp = (i, name) => {
      if (!Number.isInteger(i)) throw new TypeError(`${where}: ${name} must be an integer, got ${describe(i)}`);
      return Math.min(n, Math.max(0, i < 0 ? i + n : i));
    };
    const a = clamp(start, 'start');
    const b = Math.max(a, clamp(end, 'end'));
    return this.take(Array.from({ length: b - a }, (_, k) => a + k));
  }

  /** The rotations at the given indices, in that order (repeats allowed; negative count from the end). */
  take(indices) {
    const where = 'RotationArray.take';
    this.#address(where);
    if (!Array.isArray(indices) && !ArrayBuffer.isView(indices)) throw new TypeError(`${where}: indices must be an array of integers, got ${describe(indices)}`);
    const n = this.#n;
    const h = allocate(where, 4 * indices.length);
    const src = this.#h.array, dst = h.array;
    for (let j = 0; j < indices.length; ++j) {
      const i = Number(indices[j]);
      const k = i < 0 ? i + n : i;
      if (!Number.isInteger(i) || k < 0 || k >= n) {
        h.free();
        throw new RangeError(`${where}: indices[${j}] = ${describe(indices[j])} is not an index of this array (length ${n})`);
      }
      dst.set(src.subarray(4 * k, 4 * k + 4), 4 * j);
    }
    return new RotationArray(token, h);
  }

  /** A new array with rotation i replaced by `rotation` (this one is unchanged: RotationArray is immutable). */
  set(i, rotation) {
    const where = 'RotationArray.set';
    if (!(rotation instanceof internal.Rotation)) throw new TypeError(`${where}: rotation must be a Rotation, got ${describe(rotation)}`);
    this.at(i); // checks the index
    const copy = this.slice();
    internal.quaternionOf(rotation, copy.#h.array, 4 * (i < 0 ? i + this.#n : i));
    return copy;
  }

  /** this[i]^t[i] (as Rotation.power): t one number for all or one per element. */
  power(t) {
    const where = 'RotationArray.power';
    const c = core(where);
    const q = this.#address(where);
    const times = exponents(where, t);
    const n = commonLength(where, [this.#n, times.length], ['this', 't']);
    const A = operand({ address: q }, 4, this.#n);
    const T = operand(times, 1, times.length);
    if (n === 1) A.broadcast = T.broadcast = false;
    return RotationArray.#make(where, n, (o) => {
      const bad = run(c, n, [A, T, { address: o, width: 4 }],
        (a, count) => c.module.power(a[0], A.broadcast ? 0 : 4, a[1], T.broadcast ? 0 : 1, count, a[2]));
      if (bad) {
        const tb = times.view()[T.broadcast ? 0 : bad.index];
        throw new RangeError(Number.isFinite(tb)
          ? `${where}: t times the angle overflows a double: t = ${tb} (element ${bad.index})`
          : `${where}: t[${bad.index}] must be a finite number, got ${tb}`);
      }
    });
  }

  /** Vectors rotated by the inverses: as apply, with this[i]^-1 (Rotation.applyInverse). */
  applyInverse(vectors, out) {
    const inverse = this.inverse();
    try {
      return inverse.apply(vectors, out);
    } finally {
      inverse.free();
    }
  }

  /** for (const r of rs): each rotation as a Rotation. */
  *[Symbol.iterator]() {
    for (let i = 0; i < this.#n; ++i) yield this.at(i);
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
    const q = this.#address(where);
    return RotationArray.#make(where, this.#n, (o) => c.inverse(q, this.#n, o));
  }

  /** R' = P R Q^T for each, with Rotation.changeBasis's arguments, in one core pass. */
  changeBasis(from, to) {
    const where = 'RotationArray.changeBasis';
    const c = core(where);
    const { P, Q } = internal.frameChange(where, from, to, arguments.length);
    const q = this.#address(where);
    return RotationArray.#make(where, this.#n, (o) => {
      const bad = run(c, this.#n, [
        { address: q, width: 4 }, { data: P, width: 9, broadcast: true }, { data: Q, width: 9, broadcast: true },
        { address: o, width: 4 },
      ], (a, n) => c.module.change_basis(a[0], n, a[1], a[2], internal.basisTolerance, a[3]));
      if (bad) throw internal.coreError(where, 'the change', bad.status, [from, to]);
    });
  }

  /** R_this[i] R_other[i] (other first); either may have length 1 (or be a Rotation). */
  multiply(other) {
    const where = 'RotationArray.multiply';
    const c = core(where);
    const q = this.#address(where);
    const b = RotationArray.#rotations(where, 'other', other);
    const n = commonLength(where, [this.#n, b.length], ['this', 'other']);
    const A = operand({ address: q }, 4, this.#n);
    const B = operand(b.place, 4, b.length);
    if (n === 1) A.broadcast = B.broadcast = false;
    return RotationArray.#make(where, n, (o) => run(c, n, [A, B, { address: o, width: 4 }],
      (a, count) => c.multiply(a[0], A.broadcast ? 0 : 4, a[1], B.broadcast ? 0 : 4, count, a[2])));
  }

  /**
   * Rotated vectors (3 numbers each), broadcast as in NumPy: rotation i to
   * vector i, every rotation to one vector, or one rotation to every vector.
   * out may be `vectors` itself. A non-finite entry is a RangeError.
   */
  apply(vectors, out) {
    const where = 'RotationArray.apply';
    const c = core(where);
    const q = this.#address(where);
    const v = source(where, 'vectors', vectors, 3, 'vector');
    const m = v.length / 3;
    const n = commonLength(where, [this.#n, m], ['this', 'vectors']);
    const target = output(where, out, 3 * n, '3 per result vector');
    noOverlap(where, v, 3, target, 3);
    const Q = operand({ address: q }, 4, this.#n);
    const V = operand(v, 3, m);
    if (n === 1) Q.broadcast = V.broadcast = false;
    if (V.broadcast) {
      const v0 = v.view();
      const k = element(v0, 0, 3).findIndex((x) => !Number.isFinite(x));
      if (k >= 0) throw new RangeError(`${where}: vectors[${k}] must be a finite number, got ${v0[k]} in ${describe(element(v0, 0, 3))}`);
    }
    const bad = run(c, n, [Q, V, { ...operand(target, 3, 0), output: true }],
      (a, count) => c.apply_checked(a[0], Q.broadcast ? 0 : 4, a[1], V.broadcast ? 0 : 3, count, a[2]));
    if (bad) {
      const k = bad.index * 3 + c.errorDetail(0);
      const values = v.view();
      throw new RangeError(`${where}: vector ${bad.index} (vectors[${3 * bad.index}..${3 * bad.index + 2}]): ` +
        `vectors[${k}] must be a finite number, got ${values[k]} in ${describe(element(values, bad.index, 3))}`);
    }
    return target.result;
  }

  /**
   * this[i] (this[i]^-1 other[i])^t along the shorter arc; this, other and t
   * (a number or one per element) broadcast from length 1; any finite t.
   */
  slerp(other, t) {
    const where = 'RotationArray.slerp';
    const c = core(where);
    const q = this.#address(where);
    const b = RotationArray.#rotations(where, 'other', other);
    const times = exponents(where, t);
    const n = commonLength(where, [this.#n, b.length, times.length], ['this', 'other', 't']);
    const A = operand({ address: q }, 4, this.#n);
    const B = operand(b.place, 4, b.length);
    const T = operand(times, 1, times.length);
    if (n === 1) A.broadcast = B.broadcast = T.broadcast = false;
    return RotationArray.#make(where, n, (o) => {
      const bad = run(c, n, [A, B, T, { address: o, width: 4 }],
        (a, count) => c.slerp(a[0], A.broadcast ? 0 : 4, a[1], B.broadcast ? 0 : 4,
          a[2], T.broadcast ? 0 : 1, count, a[3]));
      if (bad) {
        const tb = times.view()[T.broadcast ? 0 : bad.index];
        throw new RangeError(Number.isFinite(tb)
          ? `${where}: t = ${tb} is too large to extrapolate (element ${bad.index})`
          : `${where}: t[${bad.index}] must be a finite number, got ${tb}`);
      }
    });
  }

  /**
   * The chordal L2 mean as a Rotation: the top eigenvector of
   * sum_i w_i q_i q_i^T; weights finite, >= 0, not all 0 (default all 1).
   */
  mean(weights) {
    const where = 'RotationArray.mean';
    const c = core(where);
    const q = this.#address(where);
    const n = this.#n;
    if (n === 0) throw new RangeError(`${where}: the mean of an empty RotationArray is undefined`);
    let w = null;
    if (weights !== undefined) {
      w = source(where, 'weights', weights, 1, 'rotation');
      if (w.length !== n) {
        throw new TypeError(`${where}: weights must hold one number per rotation (${n}), got ${w.length}`);
      }
    }
    const base = c.scratch / 8;
    c.heap.fill(0, base + SUMS, base + MEAN);
    const sums = c.scratch + SUMS * 8;
    const operands = [{ address: q, width: 4 }];
    if (w) operands.push(operand(w, 1, 0));
    const bad = run(c, n, operands, (a, count) => c.mean_accumulate(a[0], w ? a[1] : 0, count, sums));
    if (bad) {
      const rule = bad.status === internal.Status.non_finite ? 'must be finite' : 'must be >= 0';
      throw new RangeError(`${where}: weights[${bad.index}] ${rule}, got ${w.view()[bad.index]}`);
    }
    const s = c.mean_finish(sums, c.scratch + MEAN * 8);
    if (s === internal.Status.zero_norm) throw new RangeError(`${where}: every weight is 0; the mean is undefined`);
    if (s !== internal.Status.ok) throw internal.coreError(where, 'the weighted sum', s, weights ?? []);
    const h = c.heap;
    const o = base + MEAN;
    return internal.fromCanonical(h[o], h[o + 1], h[o + 2], h[o + 3]);
  }

  toString() {
    return `RotationArray(length=${this.#n}${this.#h.freed ? ', freed' : ''})`;
  }
}

function checkTolerance(where, tolerance) {
  if (typeof tolerance !== 'number' || !(tolerance >= 0) || tolerance === Infinity) {
    throw new RangeError(`${where}: options.tolerance must be a finite number >= 0, got ${tolerance}`);
  }
}

// ---------------------------------------------------------------- convert

// convert()'s kinds (Kind in src/core/batch.hpp): [code, width, name of one].
const KINDS = {
  quaternion: [0, 4, 'quaternion'],
  matrix: [1, 9, 'matrix'],
  angleAxis: [2, 4, 'angle-axis'],
  rotationVector: [3, 3, 'rotation vector'],
  mrp: [4, 3, 'MRP vector'],
  rodrigues: [5, 3, 'Rodrigues vector'],
};
const EULER = 6;
const CONVERT_DEFAULT = Object.freeze({ degrees: false, scalarFirst: true, tolerance: 1e-6, orthonormalize: false });

/** { code: kind | axes << 4 | intrinsic << 10, width, what }. */
function kindOf(where, name, kind) {
  if (typeof kind === 'string' && Object.hasOwn(KINDS, kind)) {
    const [code, width, what] = KINDS[kind];
    return { code, width, what };
  }
  if (typeof kind === 'string' && kind.startsWith('euler:')) {
    const { axes, intrinsic } = parseSequence(where, kind.slice(6));
    return { code: EULER | (axes[0] << 4) | (axes[1] << 6) | (axes[2] << 8) | (intrinsic ? 1 << 10 : 0), width: 3, what: 'angle triple' };
  }
  throw new TypeError(`${where}: ${name} must be one of ${Object.keys(KINDS).map((k) => `'${k}'`).join(', ')} or 'euler:SEQ' (such as 'euler:ZYX'), got ${describe(kind)}`);
}

/**
 * Many rotations from one kind to another, one core pass per chunk (see
 * docs/API.md). Plain arrays go through the scratch buffer, HeapArrays in
 * place. (from, input, to, out?, options?) or (from, input, to, options).
 */
export function convert(from, input, to, out, options) {
  const where = 'convert';
  const c = core(where);
  if (typeof c.convert !== 'function') throw new Error(`${where}: this build of rotcalc has no convert() (the calculator page's build leaves it out)`);
  if (options === undefined && out !== undefined && out !== null && !ArrayBuffer.isView(out) && !heapParts(out) &&
    !(typeof out === 'object' && 'array' in out)) {
    options = out;
    out = undefined;
  }
  const a = kindOf(where, 'from', from);
  const b = kindOf(where, 'to', to);
  const { degrees, scalarFirst, tolerance, orthonormalize } = readOptions(where, options, CONVERT_DEFAULT);
  checkTolerance(where, tolerance);
  const scale = degrees ? DEG : 1;
  const src = source(where, 'input', input, a.width, a.what);
  const n = src.length / a.width;
  const target = output(where, out, b.width * n, `${b.width} per rotation`);
  noOverlap(where, src, a.width, target, b.width);
  const bad = run(c, n, [operand(src, a.width, 0), { ...operand(target, b.width, 0), output: true }],
    (p, count) => c.convert(a.code, p[0], count, b.code, scalarFirst, scale, tolerance, orthonormalize, p[1]));
  if (bad) {
    if (bad.status === internal.Status.half_turn) {
      throw new RangeError(`${where}: rotation ${bad.index} (input[${bad.index * a.width}..${bad.index * a.width + a.width - 1}]) is a half turn, which has no Rodrigues vector: ${describe(element(src.view(), bad.index, a.width))}`);
    }
    throw elementError(where, 'input', a.what, src.view(), a.width, bad.index, bad.status,
      [c.errorDetail(0), c.errorDetail(1), tolerance]);
  }
  return target.result;
}
