// Rotations through time from keyframes: Slerp (piecewise slerp) and
// RotationSpline (the cubic rotation spline with continuous angular rate and
// acceleration), as SciPy's classes of the same names. The mathematics is in
// src/core/keyframes.{hpp,cpp}; this file validates, moves numbers in and out
// of the WASM heap and words the errors.
import { describe } from './validate.mjs';

// Handed over by index.mjs: the loaded core and the package-internal ways to
// build Rotation and RotationArray values.
let internal = null;

/** @package Called once by index.mjs. */
export function connectKeyframes(parts) {
  internal = parts;
}

const CHUNK = 4096; // query times per core call

function core(where) {
  const c = internal && internal.core();
  if (!c) throw new Error(`${where}: call and await init() before using rotcalc`);
  if (typeof c.module.workspace_address !== 'function') {
    throw new Error(`${where}: this build of rotcalc has no keyframe interpolation (the calculator page's build leaves it out)`);
  }
  return c;
}

function isList(value) {
  return Array.isArray(value) || (ArrayBuffer.isView(value) && !(value instanceof DataView));
}

/** times and rotations checked and copied: { times, q } as Float64Arrays. */
function readKeyframes(where, times, rotations) {
  if (!(rotations instanceof internal.RotationArray)) {
    throw new TypeError(`${where}: rotations must be a RotationArray (the key rotations), got ${describe(rotations)}`);
  }
  if (rotations.length < 2) {
    throw new RangeError(`${where}: at least 2 key rotations are needed, got ${rotations.length}`);
  }
  if (!isList(times)) throw new TypeError(`${where}: times must be an array of numbers, got ${describe(times)}`);
  if (times.length !== rotations.length) {
    throw new RangeError(`${where}: times has ${times.length} entries and rotations ${rotations.length}: one time per key rotation`);
  }
  const t = new Float64Array(times.length);
  for (let i = 0; i < t.length; ++i) {
    if (typeof times[i] !== 'number' && typeof times[i] !== 'bigint') {
      throw new TypeError(`${where}: times[${i}] must be a number, got ${describe(times[i])}`);
    }
    t[i] = Number(times[i]);
  }
  const c = core(where);
  const base = c.module.workspace_address(t.length);
  c.heap.set(t, base / 8);
  if (c.module.check_times(base, t.length) !== internal.Status.ok) {
    const i = c.errorIndex();
    if (!Number.isFinite(t[i])) throw new RangeError(`${where}: times[${i}] must be finite, got ${t[i]}`);
    throw new RangeError(`${where}: times must be strictly increasing: times[${i}] = ${t[i]} is not above times[${i - 1}] = ${t[i - 1]}`);
  }
  return { times: t, q: rotations.toQuaternions() };
}

/** The query times of at(): { values, single }, each finite and within the keyframes' times. */
function readQueryTimes(where, t, times) {
  const single = typeof t === 'number';
  if (!single && !isList(t)) throw new TypeError(`${where}: t must be a number or an array of numbers, got ${describe(t)}`);
  const values = single ? Float64Array.of(t) : new Float64Array(t.length);
  const first = times[0], last = times[times.length - 1];
  for (let i = 0; i < values.length; ++i) {
    const x = single ? t : t[i];
    const name = single ? 't' : `t[${i}]`;
    if (typeof x !== 'number') throw new TypeError(`${where}: ${name} must be a number, got ${describe(x)}`);
    if (!(x >= first && x <= last)) {
      throw new RangeError(`${where}: ${name} = ${x} is ${Number.isNaN(x) ? 'not a number, so not within' : 'outside'} the keyframes' times [${first}, ${last}]`);
    }
    values[i] = x;
  }
  return { values, single };
}

/**
 * The keyframes and their per-segment data written into the core's
 * workspace, followed by room for a chunk of query times and results:
 * returns the addresses (bytes).
 */
function place(c, times, q, segmentData, perSegment, outWidth) {
  const n = times.length;
  const doubles = n + 4 * n + perSegment * (n - 1) + CHUNK * (1 + outWidth);
  const base = c.module.workspace_address(doubles); // may grow the heap: read c.heap after
  const h = c.heap;
  const at = { times: base, q: base + 8 * n, data: base + 8 * 5 * n };
  at.t = at.data + 8 * perSegment * (n - 1);
  at.out = at.t + 8 * CHUNK;
  h.set(times, at.times / 8);
  h.set(q, at.q / 8);
  if (segmentData) h.set(segmentData, at.data / 8);
  return at;
}

/** Evaluate in chunks: call(at, count) fills count results of outWidth doubles. */
function evaluate(where, c, at, values, outWidth, call) {
  const out = new Float64Array(values.length * outWidth);
  for (let start = 0; start < values.length; start += CHUNK) {
    const count = Math.min(CHUNK, values.length - start);
    c.heap.set(values.subarray(start, start + count), at.t / 8);
    const s = call(count);
    if (s !== internal.Status.ok) throw new RangeError(`${where}: the core refused t[${start + c.errorIndex()}] (status ${s})`);
    out.set(c.heap.subarray(at.out / 8, at.out / 8 + count * outWidth), start * outWidth);
  }
  return out;
}

function rotationsOf(q, single) {
  // Both through the same normalisation: element i of an array is bit for bit the single value.
  return single ? internal.Rotation.fromQuaternion([q[0], q[1], q[2], q[3]]) : internal.RotationArray.fromQuaternions(q);
}

/**
 * Piecewise slerp through key rotations at key times: within [t_k, t_k+1]
 * the rotation q_k exp(a r_k), a = (t - t_k)/(t_k+1 - t_k), where r_k turns
 * q_k into q_k+1 (SciPy's Slerp).
 */
export class Slerp {
  #times;
  #q;
  #r;

  /**
   * @param {ArrayLike<number>} times strictly increasing, finite, one per key rotation
   * @param {RotationArray} rotations at least 2
   */
  constructor(times, rotations) {
    const where = 'new Slerp';
    const { times: t, q } = readKeyframes(where, times, rotations);
    const c = core(where);
    const at = place(c, t, q, null, 3, 0);
    c.module.segment_rotation_vectors(at.q, t.length, at.data);
    this.#times = t;
    this.#q = q;
    this.#r = c.heap.slice(at.data / 8, at.data / 8 + 3 * (t.length - 1));
  }

  /** The key times, as given (a copy). */
  get times() {
    return this.#times.slice();
  }

  /**
   * The rotation at time t: a Rotation for a number, a RotationArray for an
   * array of times. Each time must lie within [times[0], times[last]].
   */
  at(t) {
    const where = 'Slerp.at';
    const { values, single } = readQueryTimes(where, t, this.#times);
    const c = core(where);
    const at = place(c, this.#times, this.#q, this.#r, 3, 4);
    const n = this.#times.length;
    const q = evaluate(where, c, at, values, 4, (count) =>
      c.module.keyframe_slerp(at.times, at.q, at.data, n, at.t, count, at.out));
    return rotationsOf(q, single);
  }
}

/**
 * The cubic rotation spline through key rotations at key times, with
 * continuous angular rate and acceleration (SciPy's RotationSpline, the same
 * numbers): q(t) = q_k exp(p_k(t - t_k)) with p_k a cubic in the rotation
 * vector.
 */
export class RotationSpline {
  #times;
  #q;
  #coefficients;

  /**
   * @param {ArrayLike<number>} times strictly increasing, finite, one per key rotation
   * @param {RotationArray} rotations at least 2
   */
  constructor(times, rotations) {
    const where = 'new RotationSpline';
    const { times: t, q } = readKeyframes(where, times, rotations);
    const c = core(where);
    const at = place(c, t, q, null, 9, 0);
    if (c.module.spline_coefficients(at.times, at.q, t.length, at.data) !== internal.Status.ok) {
      const k = c.errorIndex();
      throw new RangeError(`${where}: times[${k}] = ${t[k]} and times[${k + 1}] = ${t[k + 1]} are too close: the spline's coefficients overflow`);
    }
    this.#times = t;
    this.#q = q;
    this.#coefficients = c.heap.slice(at.data / 8, at.data / 8 + 9 * (t.length - 1));
  }

  /** The key times, as given (a copy). */
  get times() {
    return this.#times.slice();
  }

  /**
   * At time t (a number, or an array of times within [times[0], times[last]]):
   * order 0 the rotation (a Rotation, or a RotationArray for an array of
   * times); order 1 the angular rate, order 2 the angular acceleration, in
   * the rotating (body) frame, per unit of the times (rad/s for seconds):
   * [x, y, z] for a number, a Float64Array of 3 per time for an array.
   */
  at(t, order = 0) {
    const where = 'RotationSpline.at';
    if (order !== 0 && order !== 1 && order !== 2) {
      throw new RangeError(`${where}: order must be 0 (rotations), 1 (angular rates) or 2 (angular accelerations), got ${describe(order)}`);
    }
    const { values, single } = readQueryTimes(where, t, this.#times);
    const c = core(where);
    const width = order === 0 ? 4 : 3;
    const at = place(c, this.#times, this.#q, this.#coefficients, 9, width);
    const n = this.#times.length;
    const out = evaluate(where, c, at, values, width, (count) =>
      c.module.spline_evaluate(at.times, at.q, at.data, n, at.t, count, order, at.out));
    if (order === 0) return rotationsOf(out, single);
    return single ? [out[0], out[1], out[2]] : out;
  }
}
