// The rotcalc facade: JS conventions over the WASM core.
//
// Data flow: a value is validated once here (shape, type, finiteness, with a
// message naming the argument and the value), written into the core's scratch
// buffer in the WASM heap, converted by one call into src/core through
// src/bindings, and read back as plain numbers. No formula lives in JS.
import createRotcalcModule from '../../dist/rotcalc_wasm.mjs';
import { check, describe, parseSequence, readOptions } from './validate.mjs';
import { HeapArray, RotationArray, connect, convert, memory } from './rotation_array.mjs';
import { conventionPairs, isPreset, presetList } from './frames.mjs';
import { RotationSpline, Slerp, connectKeyframes } from './keyframes.mjs';
import { connectDavenport, fromDavenport, toDavenport } from './davenport.mjs';
import { connectGroups, createGroup, reduceQuaternions } from './groups.mjs';

export const version = '0.1.0';

// Status codes of src/core/types.hpp.
const Status = Object.freeze({
  ok: 0,
  non_finite: 1,
  zero_norm: 2,
  not_orthogonal: 3,
  not_proper: 4,
  bad_sequence: 5,
  half_turn: 6,
  bad_argument: 7,
  mixed_handedness: 8,
});

const DEG = Math.PI / 180;
// Shared, frozen defaults: readOptions returns them as they are when no
// options are given, so a call allocates nothing for them.
const ORDER_DEFAULT = Object.freeze({ scalarFirst: true });
const DEGREES_DEFAULT = Object.freeze({ degrees: false });
const KINDS = ['identity', 'half-turn', 'general'];
// How far a coordinate-convention basis may be from orthogonal (frames,
// changeBasis): checked as fromMatrix checks a matrix, with either determinant.
const BASIS_TOLERANCE = 1e-6;
const FROM_MATRIX_DEFAULT = Object.freeze({ orthonormalize: false, tolerance: 1e-6, digits: 0 });

// The functions of src/bindings/bindings.cpp.
const BINDINGS = [
  'from_quaternions', 'from_matrices', 'from_angle_axis', 'from_rotation_vectors', 'from_euler',
  'to_quaternions', 'to_matrices', 'to_angle_axis', 'to_angle_axis_pairs', 'to_rotation_vectors', 'to_euler',
  'check_matrices', 'multiply', 'inverse', 'apply', 'angle_between', 'magnitudes', 'apply_checked',
  'slerp', 'mean_accumulate', 'mean_finish', 'convert',
];

/**
 * The loaded module: its exported functions and the scratch buffer. The
 * functions are copied onto this object: a property lookup on Emscripten's
 * module object cost more than a third of a single-value call (measured).
 */
class Core {
  constructor(module) {
    this.module = module;
    for (const name of BINDINGS) this[name] = module[name];
    this.scratch = module.scratch_address(); // bytes
    this.capacity = module.scratch_doubles();
    this.inAddress = this.scratch;
    this.outAddress = this.scratch + (this.capacity / 2) * 8;
    this.inIndex = this.inAddress / 8;
    this.outIndex = this.outAddress / 8;
    this.half = this.capacity / 2; // doubles in each half
    this.view = module.HEAPF64;
  }
  /**
   * HEAPF64. When memory grows, the module replaces it and the old view is
   * detached (length 0): then read the new one.
   */
  get heap() {
    const h = this.view;
    return h.length !== 0 ? h : (this.view = this.module.HEAPF64);
  }
  errorIndex() {
    return this.module.error_index();
  }
  errorDetail(k) {
    return this.module.error_detail(k);
  }
}

let core = null;
let loading = null;

/**
 * Load the WASM module once; later calls return the same promise.
 * @returns {Promise<{ Rotation: typeof Rotation, RotationArray: typeof RotationArray, Slerp: typeof Slerp, RotationSpline: typeof RotationSpline, HeapArray: typeof HeapArray, memory: typeof memory, convert: typeof convert, so3: typeof so3, frames: typeof frames, version: string }>}
 */
export function init() {
  if (!loading) {
    loading = createRotcalcModule().then(
      (module) => {
        core = new Core(module);
        return Object.freeze({ Rotation, RotationArray, Slerp, RotationSpline, HeapArray, memory, convert, so3, frames, version });
      },
      (error) => {
        loading = null; // let a later call try again
        throw error;
      },
    );
  }
  return loading;
}

const token = Symbol('rotcalc.Rotation');

function fmt(x) {
  return Number.isFinite(x) ? Number(x.toPrecision(6)).toString() : String(x);
}

const ORTHONORMALIZE = 'pass { orthonormalize: true } for the nearest rotation';

/**
 * Turn a core status into the error a JS user expects. remedy: what to do
 * about a matrix beyond the tolerance, for calls without { orthonormalize }.
 */
function coreError(where, name, status, value, detail = [], remedy = ORTHONORMALIZE) {
  const v = describe(value);
  switch (status) {
    case Status.non_finite:
      return new RangeError(`${where}: ${name} must be finite, got ${v}`);
    case Status.zero_norm:
      return new RangeError(`${where}: ${name} has zero length and names no rotation: ${v}`);
    case Status.not_orthogonal:
      return new RangeError(
        `${where}: ${name} is not a rotation matrix: ||R^T R - I||_F = ${fmt(detail[0])} exceeds ` +
          `the tolerance ${fmt(detail[2])} (det R = ${fmt(detail[1])}); ${remedy}: ${v}`,
      );
    case Status.not_proper:
      return new RangeError(
        `${where}: ${name} is not a rotation matrix: det R = ${fmt(detail[1])} is not positive ` +
          `(${detail[1] < 0 ? 'a reflection' : 'singular'}; ||R^T R - I||_F = ${fmt(detail[0])}): ${v}`,
      );
    case Status.bad_sequence:
      return new RangeError(`${where}: ${name} is not an Euler sequence: ${v}`);
    default:
      return new RangeError(`${where}: ${name} was rejected by the core (status ${status}): ${v}`);
  }
}

function write(index, values) {
  const heap = core.heap;
  for (let i = 0; i < values.length; ++i) heap[index + i] = values[i];
}

function readQuaternion() {
  const h = core.heap;
  const o = core.outIndex;
  return new Rotation(token, h[o], h[o + 1], h[o + 2], h[o + 3]);
}

/** A Rotation from the canonical quaternion at heap index i. */
function rotationAt(i) {
  const h = core.heap;
  return new Rotation(token, h[i], h[i + 1], h[i + 2], h[i + 3]);
}

function vectorAt(i) {
  const h = core.heap;
  return [h[i], h[i + 1], h[i + 2]];
}

/** The row-major 3x3 matrix at heap index i, as rows. */
function matrixAt(i) {
  const h = core.heap;
  return [
    [h[i], h[i + 1], h[i + 2]],
    [h[i + 3], h[i + 4], h[i + 5]],
    [h[i + 6], h[i + 7], h[i + 8]],
  ];
}

/** Write n [x, y, z] vectors from list[start ...] at heap index i. */
function writeVectors(i, list, start, n) {
  const h = core.heap;
  for (let k = 0; k < n; ++k) {
    const v = list[start + k];
    h[i + 3 * k] = v[0];
    h[i + 3 * k + 1] = v[1];
    h[i + 3 * k + 2] = v[2];
  }
}

/** A seed for Rotation.random when none is given: 53 random bits. */
function freshSeed() {
  const c = globalThis.crypto;
  if (c && typeof c.getRandomValues === 'function') {
    const w = c.getRandomValues(new Uint32Array(2));
    return (w[0] & 0x1fffff) * 2 ** 32 + w[1];
  }
  return Math.floor(Math.random() * 2 ** 53);
}

function requireCore(where) {
  if (!core) throw new Error(`${where}: call and await init() before using rotcalc`);
}

/**
 * One rotation of 3D space, held as its canonical unit quaternion
 * [w, x, y, z] (w > 0, or w == 0 and the first non-zero of x, y, z positive).
 * Immutable; nothing to free.
 */
export class Rotation {
  #w;
  #x;
  #y;
  #z;

  // The package-internal ways in, for RotationArray (src/js/rotation_array.mjs):
  // a Rotation from a canonical unit quaternion, and a Rotation's quaternion
  // copied into an array. Not reachable from outside the package.
  static {
    const parts = {
      core: () => core,
      Status,
      coreError,
      Rotation,
      frameChange,
      basisTolerance: BASIS_TOLERANCE,
      fromCanonical: (w, x, y, z) => new Rotation(token, w, x, y, z),
      quaternionOf: (r, array, offset) => {
        array[offset] = r.#w;
        array[offset + 1] = r.#x;
        array[offset + 2] = r.#y;
        array[offset + 3] = r.#z;
      },
    };
    connect(parts);
    connectDavenport(parts);
    connectGroups({ ...parts, RotationArray });
  }

  /** @private Use the static constructors. */
  constructor(key, w, x, y, z) {
    if (key !== token) {
      throw new TypeError('new Rotation(): use Rotation.identity(), Rotation.fromQuaternion() or another from*() constructor');
    }
    this.#w = w;
    this.#x = x;
    this.#y = y;
    this.#z = z;
    // Immutable without freezing: the state is in private fields, with no
    // setter, so no assignment can change the rotation (an own property can
    // still shadow a method on one object). Object.preventExtensions (all
    // freezing does to an object with no own properties) measured 27 ns per
    // Rotation (32 vs 5 ns to construct; Object.freeze 33 ns), a third of
    // Rotation.fromQuaternion(q).toMatrix(), and took that call from 2.6x
    // to 3.6x three.js's (the target is at most 3x).
  }

  /** Write this quaternion into the heap at `index` (doubles). */
  #store(index) {
    const h = core.heap;
    h[index] = this.#w;
    h[index + 1] = this.#x;
    h[index + 2] = this.#y;
    h[index + 3] = this.#z;
  }

  static identity() {
    requireCore('Rotation.identity');
    return new Rotation(token, 1, 0, 0, 0);
  }

  static fromQuaternion(q, options) {
    const where = 'Rotation.fromQuaternion';
    requireCore(where);
    const { scalarFirst } = readOptions(where, options, ORDER_DEFAULT);
    const values = check.vector(where, 'q', q, 4);
    write(core.inIndex, values);
    const s = core.from_quaternions(core.inAddress, 1, scalarFirst, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'q', s, q);
    return readQuaternion();
  }

  static fromMatrix(m, options) {
    const where = 'Rotation.fromMatrix';
    requireCore(where);
    const present = new Set();
    const { orthonormalize, tolerance: given, digits } = readOptions(where, options, FROM_MATRIX_DEFAULT, present);
    check.nonNegative(where, 'options.tolerance', given);
    const explicit = present.has('tolerance');
    const values = check.matrix(where, 'm', m);
    write(core.inIndex, values);
    // { digits: k }: m was written with k significant digits. Accepted when
    // rounding to k digits explains ||m^T m - I||_F (an explicit tolerance
    // still wins), and read as its nearest rotation.
    let tolerance = given;
    if (digits !== 0) {
      if (!Number.isInteger(digits) || digits < 1 || digits > 17) {
        throw new RangeError(`${where}: options.digits must be a whole number of significant digits from 1 to 17, got ${describe(digits)}`);
      }
      if (!explicit) tolerance = core.module.rounding_tolerance(core.inAddress, digits);
    }
    let s = core.from_matrices(core.inAddress, 1, tolerance, orthonormalize, core.outAddress, 0);
    if (s === Status.ok && digits !== 0 && !orthonormalize) {
      // Accepted: now the nearest rotation, as for { orthonormalize }.
      s = core.from_matrices(core.inAddress, 1, tolerance, true, core.outAddress, 0);
    }
    if (s !== Status.ok) {
      throw coreError(where, 'm', s, m, [core.errorDetail(0), core.errorDetail(1), tolerance]);
    }
    return readQuaternion();
  }

  static fromAngleAxis(angle, axis, options) {
    const where = 'Rotation.fromAngleAxis';
    requireCore(where);
    const { degrees } = readOptions(where, options, DEGREES_DEFAULT);
    check.scalar(where, 'angle', angle);
    const v = check.vector(where, 'axis', axis, 3);
    write(core.inIndex, [angle, v[0], v[1], v[2]]);
    const s = core.from_angle_axis(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'axis', s, axis);
    return readQuaternion();
  }

  static fromRotationVector(e, options) {
    const where = 'Rotation.fromRotationVector';
    requireCore(where);
    const { degrees } = readOptions(where, options, DEGREES_DEFAULT);
    write(core.inIndex, check.vector(where, 'e', e, 3));
    const s = core.from_rotation_vectors(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    if (s === Status.non_finite) {
      throw new RangeError(`${where}: the length of e overflows a double: ${describe(e)}`);
    }
    if (s !== Status.ok) throw coreError(where, 'e', s, e);
    return readQuaternion();
  }

  static fromEuler(seq, angles, options) {
    const where = 'Rotation.fromEuler';
    requireCore(where);
    const { degrees } = readOptions(where, options, DEGREES_DEFAULT);
    const { axes, intrinsic, count } = parseSequence(where, seq, true);
    // One axis: a plain number is its angle too, as SciPy's from_euler('z', a).
    const list = count === 1 && typeof angles === 'number' ? [angles] : angles;
    if (count < 3 && Array.isArray(list) && list.length !== count) {
      throw new TypeError(`${where}: angles must be an array of ${count} numbers, one per axis of seq ${describe(seq)}, got ${describe(angles)}`);
    }
    const given = check.vector(where, 'angles', list, count);
    write(core.inIndex, [given[0], count > 1 ? given[1] : 0, count > 2 ? given[2] : 0]);
    const s = core.from_euler(axes[0], axes[1], axes[2], intrinsic, core.inAddress, 1,
      degrees ? DEG : 1, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'angles', s, angles);
    return readQuaternion();
  }

  /**
   * Davenport angles (SciPy's from_davenport): about axes[0] by angles[0],
   * then axes[1], then axes[2]; order 'extrinsic' (fixed axes) or
   * 'intrinsic' (moving axes). axes: three non-zero vectors (normalised),
   * each consecutive pair orthogonal (|cos| < 1e-7).
   */
  static fromDavenport(axes, order, angles, options) {
    return fromDavenport(axes, order, angles, options);
  }

  /**
   * The rotation group `group` as a RotationArray, in SciPy's order:
   * 'I' (icosahedral, 60), 'O' (octahedral, 24), 'T' (tetrahedral, 12),
   * 'Cn' (cyclic, n), 'Dn' (dihedral, 2n); axis: the main axis of Cn and Dn.
   */
  static createGroup(group, axis = 'Z') {
    return createGroup(group, axis);
  }

  /**
   * How far a 3x3 matrix (nested rows or 9 numbers row-major) is from a
   * rotation: { orthogonalityError: ||M^T M - I||_F, determinant: det M },
   * the two numbers fromMatrix judges by. Any finite matrix is inspected;
   * nothing is rejected for not being a rotation.
   */
  static inspectMatrix(m) {
    const where = 'Rotation.inspectMatrix';
    requireCore(where);
    write(core.inIndex, check.matrix(where, 'm', m));
    core.module.check_matrices(core.inAddress, 1, core.outAddress);
    const h = core.heap;
    return { orthogonalityError: h[core.outIndex], determinant: h[core.outIndex + 1] };
  }

  /**
   * { norm: |q| } of four finite numbers as given (either order), before
   * fromQuaternion normalises them; 0 for the zero quaternion.
   */
  static inspectQuaternion(q) {
    const where = 'Rotation.inspectQuaternion';
    requireCore(where);
    write(core.inIndex, check.vector(where, 'q', q, 4));
    core.module.quaternion_norms(core.inAddress, 1, core.outAddress);
    return { norm: core.heap[core.outIndex] };
  }

  /**
   * From modified Rodrigues parameters p = axis * tan(angle/4). Any finite p:
   * |p| > 1 (the "shadow" -p/|p|^2 of the same rotation) is accepted too.
   */
  static fromMRP(p) {
    const where = 'Rotation.fromMRP';
    requireCore(where);
    write(core.inIndex, check.vector(where, 'p', p, 3));
    const s = core.module.from_mrp(core.inAddress, 1, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'p', s, p);
    return readQuaternion();
  }

  /** From the Rodrigues (Gibbs) vector g = axis * tan(angle/2): any finite g (|g| -> infinity is the half turn). */
  static fromRodrigues(g) {
    const where = 'Rotation.fromRodrigues';
    requireCore(where);
    write(core.inIndex, check.vector(where, 'g', g, 3));
    const s = core.module.from_rodrigues(core.inAddress, 1, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'g', s, g);
    return readQuaternion();
  }

  /**
   * The rotation of least angle taking the direction of `from` to the
   * direction of `to` (lengths do not matter). Anti-parallel: a half turn
   * about an axis perpendicular to `from` (the cross product of `from` with
   * the coordinate axis of its smallest |component|). A zero vector has no
   * direction: RangeError.
   */
  static fromTwoVectors(from, to) {
    const where = 'Rotation.fromTwoVectors';
    requireCore(where);
    write(core.inIndex, check.vector(where, 'from', from, 3));
    write(core.inIndex + 3, check.vector(where, 'to', to, 3));
    const s = core.module.from_two_vectors(core.inAddress, 3, core.inAddress + 24, 3, 1, core.outAddress);
    if (s !== Status.ok) {
      const which = core.errorDetail(0) === 0 ? 'from' : 'to';
      if (s === Status.zero_norm) {
        throw new RangeError(`${where}: ${which} has zero length and so no direction: ${describe(which === 'from' ? from : to)}`);
      }
      throw coreError(where, which, s, which === 'from' ? from : to);
    }
    return readQuaternion();
  }

  /**
   * The nearest rotation to any finite 3x3 matrix with det > 0, as
   * fromMatrix(m, { orthonormalize: true }), and how far m was from it:
   * `angle`, the largest angle between m x and R x over all directions x
   * (0 for a rotation or a positive multiple of one; always < pi/2), and
   * `distance` = ||R - m||_F.
   */
  static nearest(m, options) {
    const where = 'Rotation.nearest';
    requireCore(where);
    const { degrees } = readOptions(where, options, { degrees: false });
    write(core.inIndex, check.matrix(where, 'm', m));
    const o = core.outAddress;
    const s = core.module.nearest_rotations(core.inAddress, 1, degrees ? DEG : 1, o, o + 32, o + 40);
    if (s !== Status.ok) throw coreError(where, 'm', s, m, [core.errorDetail(0), core.errorDetail(1), 0]);
    const h = core.heap;
    return { rotation: readQuaternion(), angle: h[core.outIndex + 5], distance: h[core.outIndex + 4] };
  }

  /**
   * A rotation from two axes of the rotated frame, given as { x, y } (or
   * { y, z }, { x, z }): where the reference x, y, z axes go, i.e. two
   * columns of R. Each is normalised and the third follows by the right-hand
   * rule; when the two are not exactly orthogonal the result is the nearest
   * rotation, with how far it is (`angle`, `distance` as in nearest()).
   * @returns {{ rotation: Rotation, angle: number, distance: number }}
   */
  static fromFrameAxes(axes, options) {
    const where = 'Rotation.fromFrameAxes';
    requireCore(where);
    const { degrees } = readOptions(where, options, DEGREES_DEFAULT);
    if (typeof axes !== 'object' || axes === null || Array.isArray(axes)) {
      throw new TypeError(`${where}: axes must be an object with two of x, y, z (the rotated frame's axes), got ${describe(axes)}`);
    }
    const unknown = Object.keys(axes).filter((k) => !['x', 'y', 'z'].includes(k));
    if (unknown.length > 0) throw new TypeError(`${where}: unknown axis ${JSON.stringify(unknown[0])} (give two of x, y, z)`);
    const read = { x: axes.x, y: axes.y, z: axes.z }; // each read once
    const given = ['x', 'y', 'z'].filter((k) => read[k] !== undefined);
    if (given.length !== 2) {
      throw new TypeError(`${where}: give exactly two of the axes x, y, z, got ${given.length === 0 ? 'none' : given.join(', ')}`);
    }
    const [p, r] = given;
    const a = check.vector(where, `axes.${p}`, read[p], 3);
    const b = check.vector(where, `axes.${r}`, read[r], 3);
    write(core.inIndex, a);
    write(core.inIndex + 3, b);
    const first = 'xyz'.indexOf(p);
    const second = 'xyz'.indexOf(r);
    const s = core.module.from_frame_axes(core.inAddress, first, second, degrees ? DEG : 1, core.outAddress);
    if (s === Status.zero_norm) {
      const [which, v] = a.every((x) => x === 0) ? [p, a] : [r, b];
      throw new RangeError(`${where}: axes.${which} has zero length and so no direction: ${describe(v)}`);
    }
    if (s === Status.not_proper) {
      throw new RangeError(`${where}: axes.${p} and axes.${r} are parallel, so they fix no frame: ${describe(a)}, ${describe(b)}`);
    }
    if (s !== Status.ok) throw coreError(where, `axes.${p}`, s, a);
    const h = core.heap;
    return { rotation: readQuaternion(), distance: h[core.outIndex + 4], angle: h[core.outIndex + 5] };
  }

  /**
   * The weighted chordal L2 mean: the rotation R minimising
   * sum_i w_i ||R - R_i||_F^2, i.e. the top eigenvector of sum_i w_i q_i q_i^T.
   * weights (default all 1): finite, >= 0, not all zero. Where the minimiser
   * is not unique (e.g. two rotations a half turn apart, equal weights) one
   * of them is returned.
   */
  static mean(list, weights) {
    const where = 'Rotation.mean';
    requireCore(where);
    if (!Array.isArray(list)) {
      throw new TypeError(`${where}: rotations must be an array of Rotation objects, got ${describe(list)}`);
    }
    const n = list.length;
    if (n === 0) throw new RangeError(`${where}: rotations is empty; the mean of no rotations is undefined`);
    const rotations = []; // each read once (see check.vector)
    for (let i = 0; i < n; ++i) rotations.push(check.rotation(where, `rotations[${i}]`, list[i], Rotation));
    if (weights === null) weights = undefined; // null or omitted: all 1
    if (weights !== undefined) weights = check.weights(where, 'weights', weights, n, 'rotation');
    const chunk = Math.floor(core.half / 5);
    const wIndex = core.inIndex + 4 * chunk;
    const sums = core.outIndex;
    core.heap.fill(0, sums, sums + core.module.mean_sums_size());
    for (let start = 0; start < n; start += chunk) {
      const m = Math.min(chunk, n - start);
      for (let k = 0; k < m; ++k) rotations[start + k].#store(core.inIndex + 4 * k);
      if (weights !== undefined) write(wIndex, Array.prototype.slice.call(weights, start, start + m));
      const s = core.module.mean_accumulate(core.inAddress, weights === undefined ? 0 : wIndex * 8, m, sums * 8);
      if (s !== Status.ok) throw coreError(where, `weights[${start + core.errorIndex()}]`, s, weights);
    }
    const result = sums + 24; // after the mean_sums_size (21) sums
    const s = core.module.mean_finish(sums * 8, result * 8);
    if (s !== Status.ok) throw new RangeError(`${where}: weights are all zero, so nothing is weighed`);
    return rotationAt(result);
  }

  /**
   * The rotation R that best maps the vectors b onto the vectors a: it
   * minimises sum_i w_i ||a_i - R b_i||^2 (Wahba's problem, as SciPy 1.15's
   * align_vectors(a, b)), by the SVD with the determinant fix, so never a
   * reflection. One weight may be Infinity: that pair is primary, its
   * directions aligned exactly, and the others choose the turn about it.
   * One pair alone is aligned so too (fromTwoVectors(b[0], a[0])).
   * Returns { rotation, rmsd, rssd, sensitivity, determined }:
   * rmsd = sqrt(sum_i w_i ||a_i - R b_i||^2 / sum_i w_i), a weighted root
   * mean square; rssd = sqrt(sum_i w_i ||a_i - R b_i||^2), SciPy's (both
   * leave out the primary pair); sensitivity, SciPy's sensitivity matrix
   * (return_sensitivity=True), or null where it does not exist: one pair, a
   * primary pair, or b all parallel; determined: false when the vectors
   * leave a turn about one direction free (the least-angle R is taken).
   */
  static alignVectors(vectorsA, vectorsB, weights) {
    const where = 'Rotation.alignVectors';
    requireCore(where);
    const a = check.vectors(where, 'a', vectorsA); // plain copies, each read once
    const b = check.vectors(where, 'b', vectorsB);
    const n = a.length;
    if (b.length !== n) {
      throw new TypeError(`${where}: a and b must hold the same number of vectors, got ${n} and ${b.length}`);
    }
    if (weights === null) weights = undefined; // null or omitted: all 1
    if (weights !== undefined) {
      weights = check.weights(where, 'weights', weights, n, 'vector pair', true);
      const p = weights.indexOf(Infinity);
      const zero = (v) => v[0] === 0 && v[1] === 0 && v[2] === 0;
      if (p >= 0 && (zero(a[p]) || zero(b[p]))) {
        throw new RangeError(`${where}: a[${p}] and b[${p}] are the primary pair (weights[${p}] = Infinity), ` +
          `aligned exactly, so neither may be zero, got ${describe(a[p])} and ${describe(b[p])}`);
      }
    }
    if (typeof core.module.align_solve !== 'function') {
      throw new Error(`${where}: this build of rotcalc has no vector alignment (the calculator page's build leaves it out)`);
    }
    const chunk = Math.floor(core.half / 7);
    const aIndex = core.inIndex, bIndex = aIndex + 3 * chunk, wIndex = bIndex + 3 * chunk;
    const sums = core.outIndex, solved = sums + core.module.align_sums_size();
    const weighted = weights !== undefined;
    const load = (start, m) => {
      writeVectors(aIndex, a, start, m);
      writeVectors(bIndex, b, start, m);
      if (weighted) write(wIndex, Array.prototype.slice.call(weights, start, start + m));
    };
    core.heap.fill(0, sums, sums + core.module.align_sums_size());
    for (let start = 0; start < n; start += chunk) {
      const m = Math.min(chunk, n - start);
      load(start, m);
      const s = core.module.align_accumulate(aIndex * 8, bIndex * 8, weighted ? wIndex * 8 : 0, m, sums * 8);
      if (s !== Status.ok) throw coreError(where, `pair ${start + core.errorIndex()}`, s, [a[start + core.errorIndex()], b[start + core.errorIndex()]]);
    }
    const s = core.module.align_solve(sums * 8, solved * 8);
    if (s !== Status.ok) {
      throw new RangeError(`${where}: the vectors determine no rotation: sum_i w_i a_i b_i^T = 0 ` +
        '(zero vectors, or weight only on zero vectors)');
    }
    for (let start = 0; start < n; start += chunk) {
      const m = Math.min(chunk, n - start);
      if (n > chunk) load(start, m); // one chunk: still in place from the first pass
      core.module.align_residuals(aIndex * 8, bIndex * 8, weighted ? wIndex * 8 : 0, m, solved * 8, sums * 8);
    }
    return {
      rotation: rotationAt(solved),
      rmsd: core.module.align_rmsd(sums * 8),
      rssd: core.module.align_rssd(sums * 8),
      sensitivity: core.heap[solved + 5] === 1 ? matrixAt(solved + 6) : null,
      determined: core.heap[solved + 4] === 1,
    };
  }

  /**
   * Haar-uniform random rotations. count omitted: one Rotation; count given
   * (an integer >= 0): an array of count Rotations. seed (an integer from 0
   * to 2^53 - 1) makes the result reproducible, identical in every build;
   * random(n, s) is the first n of random(n + k, s). Without a seed a fresh
   * one is drawn.
   */
  static random(count, seed) {
    const where = 'Rotation.random';
    requireCore(where);
    const single = count === undefined || count === null;
    const n = single ? 1 : check.integer(where, 'count', count, 0, 2 ** 32 - 1);
    const s = seed === undefined || seed === null ? freshSeed() : check.integer(where, 'seed', seed, 0, Number.MAX_SAFE_INTEGER);
    const chunk = Math.floor(core.half / 4);
    const out = [];
    for (let start = 0; start < n; start += chunk) {
      const m = Math.min(chunk, n - start);
      core.module.random_quaternions(s, start, m, core.outAddress);
      for (let k = 0; k < m; ++k) out.push(rotationAt(core.outIndex + 4 * k));
    }
    return single ? out[0] : out;
  }

  /** [w, x, y, z] (or [x, y, z, w] with scalarFirst: false), canonical sign. */
  toQuaternion(options) {
    const { scalarFirst } = readOptions('Rotation.toQuaternion', options, ORDER_DEFAULT);
    return scalarFirst ? [this.#w, this.#x, this.#y, this.#z] : [this.#x, this.#y, this.#z, this.#w];
  }

  /** [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]: R v rotates column vectors v. */
  toMatrix() {
    this.#store(core.inIndex);
    core.to_matrices(core.inAddress, 1, core.outAddress);
    const h = core.heap;
    const o = core.outIndex;
    return [
      [h[o], h[o + 1], h[o + 2]],
      [h[o + 3], h[o + 4], h[o + 5]],
      [h[o + 6], h[o + 7], h[o + 8]],
    ];
  }

  /** { angle, axis } with angle in [0, pi] (or [0, 180]); the identity gives axis [1, 0, 0]. */
  toAngleAxis(options) {
    const { degrees } = readOptions('Rotation.toAngleAxis', options, DEGREES_DEFAULT);
    this.#store(core.inIndex);
    core.to_angle_axis(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    const h = core.heap;
    const o = core.outIndex;
    return { angle: h[o], axis: [h[o + 1], h[o + 2], h[o + 3]] };
  }

  /**
   * Every [angle, axis] naming this rotation, with angle in (-pi, pi]
   * (chapter eqs. 1.32 and 1.41): 'general' [t, v] and [-t, -v];
   * 'half-turn' [pi, v] and [pi, -v]; 'identity' [0, any axis] (one shown).
   */
  angleAxisPairs(options) {
    const { degrees } = readOptions('Rotation.angleAxisPairs', options, DEGREES_DEFAULT);
    this.#store(core.inIndex);
    core.to_angle_axis_pairs(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    const h = core.heap;
    const o = core.outIndex;
    const pairs = [];
    for (let k = 0; k < h[o + 1]; ++k) {
      const p = o + 2 + 4 * k;
      pairs.push({ angle: h[p], axis: [h[p + 1], h[p + 2], h[p + 3]] });
    }
    return { kind: KINDS[h[o]], pairs };
  }

  /** The Euler vector theta * v, norm in [0, pi]. */
  toRotationVector(options) {
    const { degrees } = readOptions('Rotation.toRotationVector', options, DEGREES_DEFAULT);
    this.#store(core.inIndex);
    core.to_rotation_vectors(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    const h = core.heap;
    const o = core.outIndex;
    return [h[o], h[o + 1], h[o + 2]];
  }

  /** Modified Rodrigues parameters p = axis * tan(angle/4), the shorter of the two: |p| <= 1. */
  toMRP() {
    this.#store(core.inIndex);
    core.module.to_mrp(core.inAddress, 1, core.outAddress);
    return vectorAt(core.outIndex);
  }

  /** The Rodrigues (Gibbs) vector g = axis * tan(angle/2); a half turn has none: RangeError. */
  toRodrigues() {
    this.#store(core.inIndex);
    const s = core.module.to_rodrigues(core.inAddress, 1, core.outAddress);
    if (s === Status.half_turn) {
      throw new RangeError(this.#w === 0
        ? `Rotation.toRodrigues: a half turn (angle pi) has no Rodrigues (Gibbs) vector: tan(angle/2) is infinite; ${this}`
        : `Rotation.toRodrigues: a half turn (|w| = ${Math.abs(this.#w)} <= 2^-50, within rounding of angle pi) has no Rodrigues (Gibbs) vector: tan(angle/2) is infinite; ${this}`);
    }
    return vectorAt(core.outIndex);
  }

  /**
   * { angles: [a, b, c], gimbalLock } in SciPy's ranges: a, c in [-pi, pi];
   * b in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler).
   * { alternative: true }: the second solution (MATLAB's eulAlt),
   * (a + pi, pi - b, c + pi) for Tait-Bryan and (a + pi, -b, c + pi) for
   * proper Euler, wrapped into [-pi, pi]: its middle angle lies in the
   * complement of the range above. At gimbal lock proper (the middle angle
   * exactly at its singular value) the solutions are a one-parameter family,
   * not two, and the primary triple is returned; elsewhere in the gimbal-lock
   * band the second solution is returned, with gimbalLock: true.
   */
  toEuler(seq, options) {
    const where = 'Rotation.toEuler';
    const { degrees, alternative } = readOptions(where, options, { degrees: false, alternative: false });
    const { axes, intrinsic } = parseSequence(where, seq);
    this.#store(core.inIndex);
    const out = core.outAddress;
    const kernel = alternative ? core.module.to_euler_alternative : core.module.to_euler;
    kernel(axes[0], axes[1], axes[2], intrinsic, core.inAddress, 1, degrees ? DEG : 1, out, out + 24);
    const h = core.heap;
    const o = core.outIndex;
    return { angles: [h[o], h[o + 1], h[o + 2]], gimbalLock: h[o + 3] === 1 };
  }

  /**
   * { angles, gimbalLock }: the Davenport angles about `axes` (see
   * fromDavenport), SciPy's as_davenport. Ranges as toEuler's: first and
   * third in [-pi, pi]; the middle in [-lambda, pi - lambda], lambda the
   * angle from axes[0] to axes[2] about axes[1] (pi/2 for three orthogonal
   * axes: [-pi/2, pi/2]; 0 when axes[2] = axes[0]: [0, pi]).
   */
  toDavenport(axes, order, options) {
    return toDavenport(this, axes, order, options);
  }

  /**
   * { rotation, left, right }: of all l * this * r with l from options.left
   * and r from options.right (RotationArrays, e.g. createGroup's; a side
   * left out is the identity, its index null), the one of least angle and
   * the indices of its l and r (the first such pair), as SciPy's reduce.
   */
  reduce(options) {
    const { q, left, right } = reduceQuaternions('Rotation.reduce', Float64Array.of(this.#w, this.#x, this.#y, this.#z), options);
    return { rotation: new Rotation(token, q[0], q[1], q[2], q[3]), left: left ? left[0] : null, right: right ? right[0] : null };
  }

  inverse() {
    this.#store(core.inIndex);
    core.inverse(core.inAddress, 1, core.outAddress);
    return readQuaternion();
  }

  /** R_this * R_other: `other` is applied first, then this. */
  multiply(other) {
    check.rotation('Rotation.multiply', 'other', other, Rotation);
    this.#store(core.inIndex);
    other.#store(core.inIndex + 4);
    core.multiply(core.inAddress, 4, core.inAddress + 32, 4, 1, core.outAddress);
    return readQuaternion();
  }

  /**
   * The same orientation in other coordinate conventions: R' = P R Q^T,
   * P the world's change of coordinates and Q the body's (core/frames.hpp).
   * (from, to): two conventions, world and body both change (a name of
   * frames.list(), signed axes such as '-y+z+x' or 'RUF', or a 3x3 matrix
   * whose columns are the axes in ros's); ({ world: [from, to], body:
   * [from, to] }): each on its own, a side left out does not change.
   */
  changeBasis(from, to) {
    const where = 'Rotation.changeBasis';
    const { P, Q } = frameChange(where, from, to, arguments.length);
    const h = core.heap;
    this.#store(core.inIndex);
    h.set(P, core.inIndex + 4);
    h.set(Q, core.inIndex + 13);
    const s = core.module.change_basis(core.inAddress, 1, core.inAddress + 32, core.inAddress + 104,
      BASIS_TOLERANCE, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'the change', s, [from, to]);
    return readQuaternion();
  }

  /** R v for one vector [x, y, z], or for each of many [[x, y, z], ...]. */
  apply(v) {
    return this.#apply('Rotation.apply', v, false);
  }

  /** R^T v (the inverse rotation) for one vector or many, as apply. */
  applyInverse(v) {
    return this.#apply('Rotation.applyInverse', v, true);
  }

  #apply(where, v, inverse) {
    // One vector or a list of them, told apart by the first element, which
    // is read once and reused (an argument is read once: see check.vector).
    const isArray = Array.isArray(v);
    const length = isArray ? v.length : 0;
    const first = length > 0 ? v[0] : undefined;
    if (!isArray || (length > 0 && (typeof first !== 'object' || first === null))) {
      if (isArray && length !== 3) throw new TypeError(`${where}: v must be an array of 3 numbers, got ${describe(v)}`);
      const values = check.vector(where, 'v', isArray ? [first, v[1], v[2]] : v, 3);
      this.#store(core.inIndex);
      write(core.inIndex + 4, values);
      core.module.apply(core.inAddress, 0, core.inAddress + 32, 3, 1, inverse, core.outAddress);
      return vectorAt(core.outIndex);
    }
    const n = length;
    const list = new Array(n); // plain copies, each read once (see check.vector)
    for (let i = 0; i < n; ++i) list[i] = check.vector(where, `v[${i}]`, i === 0 ? first : v[i], 3);
    v = list;
    const chunk = Math.floor((core.half - 4) / 3);
    const out = new Array(v.length);
    for (let start = 0; start < v.length; start += chunk) {
      const m = Math.min(chunk, v.length - start);
      this.#store(core.inIndex);
      writeVectors(core.inIndex + 4, v, start, m);
      core.module.apply(core.inAddress, 0, core.inAddress + 32, 3, m, inverse, core.outAddress);
      for (let k = 0; k < m; ++k) out[start + k] = vectorAt(core.outIndex + 3 * k);
    }
    return out;
  }

  /** The rotation angle in [0, pi] (or [0, 180] degrees): the norm of the rotation vector. */
  magnitude(options) {
    const { degrees } = readOptions('Rotation.magnitude', options, { degrees: false });
    this.#store(core.inIndex);
    core.module.magnitudes(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    return core.heap[core.outIndex];
  }

  /**
   * This rotation to the power t, for any real t: exp(t log R), the turn about
   * the same axis by t times the angle in [0, pi]. For a half turn the axis
   * is the canonical one of toQuaternion(). power(-1) is the inverse.
   */
  power(t) {
    const where = 'Rotation.power';
    check.scalar(where, 't', t);
    this.#store(core.inIndex);
    core.heap[core.inIndex + 4] = t;
    const s = core.module.power(core.inAddress, 4, core.inAddress + 32, 1, 1, core.outAddress);
    if (s !== Status.ok) throw new RangeError(`${where}: t times the angle overflows a double: t = ${t}`);
    return readQuaternion();
  }

  /**
   * Spherical linear interpolation along the shorter arc: this at t = 0,
   * other at t = 1, constant angular speed in between; t outside [0, 1]
   * extrapolates. Robust for nearly equal rotations (never returns the start)
   * and near a half turn apart; exactly a half turn apart both arcs are
   * shortest, and the one towards other's canonical quaternion is taken.
   */
  slerp(other, t) {
    const where = 'Rotation.slerp';
    check.rotation(where, 'other', other, Rotation);
    check.scalar(where, 't', t);
    this.#store(core.inIndex);
    other.#store(core.inIndex + 4);
    core.heap[core.inIndex + 8] = t;
    const s = core.module.slerp(core.inAddress, 4, core.inAddress + 32, 4, core.inAddress + 64, 1, 1,
      core.outAddress);
    if (s !== Status.ok) throw new RangeError(`${where}: t is too large to extrapolate: t = ${t}`);
    return readQuaternion();
  }

  /** The angle of R_this^T R_other, in [0, pi] (or degrees). */
  angleTo(other, options) {
    const where = 'Rotation.angleTo';
    check.rotation(where, 'other', other, Rotation);
    const { degrees } = readOptions(where, options, DEGREES_DEFAULT);
    this.#store(core.inIndex);
    other.#store(core.inIndex + 4);
    core.angle_between(core.inAddress, 4, core.inAddress + 32, 4, 1, degrees ? DEG : 1,
      core.outAddress);
    return core.heap[core.outIndex];
  }

  /** True when angleTo(other) <= tolerance (radians). */
  equals(other, tolerance = 1e-12) {
    check.rotation('Rotation.equals', 'other', other, Rotation);
    check.nonNegative('Rotation.equals', 'tolerance', tolerance);
    return this.angleTo(other) <= tolerance;
  }

  /**
   * The chapter's steps for this rotation, with its numbers (the page's
   * explain view; core/explain.hpp). Angles (angle, rotationVector) follow
   * `degrees`; everything else is unitless or radians ([e]x, exp).
   */
  explain(options) {
    const { degrees } = readOptions('Rotation.explain', options, { degrees: false });
    this.#store(core.inIndex);
    core.module.explain_rotations(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    const h = core.heap;
    let o = core.outIndex;
    const scalar = () => h[o++];
    const vector = () => [scalar(), scalar(), scalar()];
    const matrix = () => [vector(), vector(), vector()];
    return {
      matrix: matrix(), // R
      trace: scalar(), // trace R = 1 + 2 cos(theta)
      cosFromTrace: scalar(), // (trace R - 1) / 2, eq. 1.40
      antisymmetric: matrix(), // R - R^T = 2 sin(theta) [v]x, eq. 1.35
      sinAxis: vector(), // sin(theta) v = vee(R - R^T) / 2, eq. 1.38
      sinNorm: scalar(), // |sin(theta)|
      symmetricHalf: matrix(), // (R + I) / 2 = v v^T at theta = pi, eq. 1.30
      kind: KINDS[scalar()], // the branch: 'identity' | 'half-turn' | 'general'
      angle: scalar(), // theta in [0, pi] (robust route)
      axis: vector(), // v
      cosAngle: scalar(),
      sinAngle: scalar(),
      parallel: matrix(), // [v]|| = v v^T
      perpendicular: matrix(), // [v]_|_ = I - v v^T
      cross: matrix(), // [v]x
      rodrigues: matrix(), // [v]|| + cos(theta) [v]_|_ + sin(theta) [v]x, eq. 1.18
      rotationVector: vector(), // e = theta v, eq. 1.42
      rotationVectorHat: matrix(), // [e]x (radians)
      exponential: matrix(), // exp([e]x), eq. 1.54
    };
  }

  /**
   * The one-parameter family of Euler triples at gimbal lock: the rotation
   * depends on angles[0] + coefficient * angles[2] only, which equals `value`
   * (in (-pi, pi]); `middle` is the singular middle angle. Outside the lock
   * (gimbalLock false) the numbers describe the nearer singular value.
   */
  eulerFamily(seq, options) {
    const where = 'Rotation.eulerFamily';
    const { degrees } = readOptions(where, options, { degrees: false });
    const { axes, intrinsic } = parseSequence(where, seq);
    this.#store(core.inIndex);
    core.module.euler_families(axes[0], axes[1], axes[2], intrinsic, core.inAddress, 1,
      degrees ? DEG : 1, core.outAddress);
    const h = core.heap;
    const o = core.outIndex;
    const coefficient = h[o + 1];
    return {
      gimbalLock: h[o] === 1,
      fixed: coefficient > 0 ? 'sum' : 'difference',
      coefficient,
      value: h[o + 2],
      middle: h[o + 3],
    };
  }

  toJSON() {
    return { quaternion: this.toQuaternion() };
  }

  toString() {
    return `Rotation(w=${this.#w}, x=${this.#x}, y=${this.#y}, z=${this.#z})`;
  }
}

const JACOBIAN = Object.freeze({ left: 0, right: 1, leftInverse: 2, rightInverse: 3 });

function jacobian(where, kind, e) {
  requireCore(where);
  write(core.inIndex, check.vector(where, 'e', e, 3));
  const s = core.module.jacobians(kind, core.inAddress, 1, core.outAddress);
  if (s !== Status.ok) throw new RangeError(`${where}: the length of e overflows a double, or the result does: ${describe(e)}`);
  return matrixAt(core.outIndex);
}

/**
 * SO(3) tools of the chapter's exponential map (section 1.2), on plain
 * arrays: rotation vectors e = angle * axis and 3x3 matrices (rows).
 * Jacobians: exp([e + d]x) = exp([J_l(e) d]x) exp([e]x) = exp([e]x) exp([J_r(e) d]x)
 * to first order in d; J_l(e) = exp([e]x) J_r(e), J_l(-e) = J_r(e).
 */
export const so3 = Object.freeze({
  /** [e]x: the skew-symmetric matrix with [e]x w = e x w (chapter eq. 1.7). */
  hat(e) {
    const where = 'so3.hat';
    requireCore(where);
    write(core.inIndex, check.vector(where, 'e', e, 3));
    core.module.hat(core.inAddress, 1, core.outAddress);
    return matrixAt(core.outIndex);
  },

  /** The inverse of hat, of M's skew-symmetric part: (M21 - M12, M02 - M20, M10 - M01) / 2. */
  vee(M) {
    const where = 'so3.vee';
    requireCore(where);
    write(core.inIndex, check.matrix(where, 'M', M));
    core.module.vee(core.inAddress, 1, core.outAddress);
    return vectorAt(core.outIndex);
  },

  /** exp([e]x), the rotation matrix of the rotation vector e (chapter eqs. 1.47, 1.54). */
  expMap(e) {
    const where = 'so3.expMap';
    requireCore(where);
    write(core.inIndex, check.vector(where, 'e', e, 3));
    const s = core.module.exp_map(core.inAddress, 1, core.outAddress);
    if (s !== Status.ok) throw new RangeError(`${where}: the length of e overflows a double: ${describe(e)}`);
    return matrixAt(core.outIndex);
  },

  /**
   * The rotation vector e with exp([e]x) = R, |e| in [0, pi] (either sign at
   * pi). R: a Rotation, or a rotation matrix checked as fromMatrix checks it.
   */
  logMap(R, options) {
    const where = 'so3.logMap';
    requireCore(where);
    const { tolerance } = readOptions(where, options, { tolerance: 1e-6 });
    if (R instanceof Rotation) return R.toRotationVector();
    check.nonNegative(where, 'options.tolerance', tolerance);
    write(core.inIndex, check.matrix(where, 'R', R));
    const s = core.module.log_map(core.inAddress, 1, tolerance, core.outAddress);
    if (s !== Status.ok) {
      throw coreError(where, 'R', s, R, [core.errorDetail(0), core.errorDetail(1), tolerance],
        'pass a larger options.tolerance, or so3.logMap(Rotation.nearest(R).rotation) for the nearest rotation');
    }
    return vectorAt(core.outIndex);
  },

  /** J_l(e) = I + (1 - cos t)/t^2 [e]x + (t - sin t)/t^3 [e]x^2, t = |e|. */
  leftJacobian(e) {
    return jacobian('so3.leftJacobian', JACOBIAN.left, e);
  },
  /** J_r(e) = J_l(-e) = J_l(e)^T. */
  rightJacobian(e) {
    return jacobian('so3.rightJacobian', JACOBIAN.right, e);
  },
  /** J_l(e)^-1 = I - [e]x/2 + (1 - (t/2) cot(t/2))/t^2 [e]x^2; singular at |e| = 2 pi k, k >= 1. */
  leftJacobianInverse(e) {
    return jacobian('so3.leftJacobianInverse', JACOBIAN.leftInverse, e);
  },
  /** J_r(e)^-1 = J_l(-e)^-1. */
  rightJacobianInverse(e) {
    return jacobian('so3.rightJacobianInverse', JACOBIAN.rightInverse, e);
  },
});

// ---- Coordinate conventions (src/js/frames.mjs, src/core/frames.hpp) ----

// The changes between presets, computed once each (at most 8 x 8 x 2 sides).
const presetChanges = new Map();

/**
 * { P, Q, determinantP, determinantQ, world, body } for (from, to) or
 * ({ world, body }): P and Q as 9 numbers row-major, computed and checked by
 * the core; a world and body of opposite handedness is a RangeError.
 */
function frameChange(where, from, to, count) {
  requireCore(where);
  const cached = count === 2 && isPreset(from) && isPreset(to) ? presetChanges.get(`${from} ${to}`) : undefined;
  if (cached) return cached;
  const pairs = conventionPairs(where, from, to, count);
  const side = (name, pair) => {
    const h = core.heap;
    h.set(pair.from, core.inIndex);
    h.set(pair.to, core.inIndex + 9);
    const o = core.outAddress;
    const s = core.module.basis_between(core.inAddress, core.inAddress + 72, BASIS_TOLERANCE, o, o + 72);
    if (s !== Status.ok) {
      const which = core.errorIndex() === 0 ? 'from' : 'to';
      const basis = Array.from(which === 'from' ? pair.from : pair.to);
      throw new RangeError(`${where}: the ${name} convention ${which === 'from' ? pair.label.split(' -> ')[0] : pair.label.split(' -> ')[1]} is not an orthogonal basis: ` +
        `||M^T M - I||_F = ${fmt(core.errorDetail(0))} exceeds the tolerance ${BASIS_TOLERANCE.toExponential()} (det M = ${fmt(core.errorDetail(1))}): ${describe(basis)}`);
    }
    const out = core.heap.slice(core.outIndex, core.outIndex + 10);
    return { matrix: out.subarray(0, 9), determinant: out[9] };
  };
  const world = side('world', pairs.world);
  const body = side('body', pairs.body);
  if ((world.determinant > 0) !== (body.determinant > 0)) {
    const turn = (d) => (d > 0 ? 'keeps its handedness' : 'changes handedness');
    throw new RangeError(`${where}: the world ${turn(world.determinant)} (det P = ${world.determinant}: ${pairs.world.label}) ` +
      `but the body ${turn(body.determinant)} (det Q = ${body.determinant}: ${pairs.body.label}), so R' = P R Q^T would be a reflection, ` +
      'not a rotation: give world and body conventions that change handedness together');
  }
  const change = Object.freeze({
    P: world.matrix, Q: body.matrix, determinantP: world.determinant, determinantQ: body.determinant,
    world: pairs.world.label, body: pairs.body.label,
  });
  if (count === 2 && isPreset(from) && isPreset(to)) presetChanges.set(`${from} ${to}`, change);
  return change;
}

const rows = (m) => [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];

/**
 * Coordinate conventions: which physical direction each axis points to, for
 * the world and the body. Rotation.changeBasis and RotationArray.changeBasis
 * apply a change; these describe it.
 */
export const frames = Object.freeze({
  /**
   * P (rows): the change of coordinates from convention `from` to `to`,
   * v_to = P v_from, for the world's axes (or the body's with { of: 'body' };
   * they differ for ned only). det P = -1 when the handedness changes.
   */
  basis(from, to, options) {
    const where = 'frames.basis';
    const { of } = readOptions(where, options, { of: 'world' });
    if (of !== 'world' && of !== 'body') throw new RangeError(`${where}: options.of must be 'world' or 'body', got ${describe(of)}`);
    const c = frameChange(where, from, to, 2);
    return rows(of === 'world' ? c.P : c.Q);
  },

  /**
   * The whole change R' = P R Q^T as (from, to) or ({ world, body }) names
   * it: { P, Q (rows), determinantP, determinantQ, conjugation (P = Q, so
   * R' = P R P^T), world, body (the conventions, as text) }.
   */
  change(from, to) {
    const c = frameChange('frames.change', from, to, arguments.length);
    let same = true;
    for (let k = 0; k < 9; ++k) same &&= c.P[k] === c.Q[k];
    return {
      P: rows(c.P), Q: rows(c.Q), determinantP: c.determinantP, determinantQ: c.determinantQ,
      conjugation: same, world: c.world, body: c.body,
    };
  },

  /**
   * The named conventions: [{ name, handedness: 'right' | 'left', world,
   * body: { axes: signed axes of ros's such as '+x+y+z', directions:
   * ['east', 'north', 'up'] }, description, source }].
   */
  list() {
    return presetList();
  },
});

export { HeapArray, RotationArray, Slerp, RotationSpline, convert, memory };

connectKeyframes({ core: () => core, Status, Rotation, RotationArray });
