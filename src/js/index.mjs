// The rotcalc facade: JS conventions over the WASM core.
//
// Data flow: a value is validated once here (shape, type, finiteness, with a
// message naming the argument and the value), written into the core's scratch
// buffer in the WASM heap, converted by one call into src/core through
// src/bindings, and read back as plain numbers. No formula lives in JS.
import createRotcalcModule from '../../dist/rotcalc_wasm.mjs';
import { check, describe, parseSequence, readOptions } from './validate.mjs';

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
});

const DEG = Math.PI / 180;
const KINDS = ['identity', 'half-turn', 'general'];

/** The loaded module: its exported functions and the scratch buffer. */
class Core {
  constructor(module) {
    this.module = module;
    this.scratch = module.scratch_address(); // bytes
    this.capacity = module.scratch_doubles();
    this.inAddress = this.scratch;
    this.outAddress = this.scratch + (this.capacity / 2) * 8;
    this.inIndex = this.inAddress / 8;
    this.outIndex = this.outAddress / 8;
  }
  /** HEAPF64 is replaced when memory grows; always read the current view. */
  get heap() {
    return this.module.HEAPF64;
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
 * @returns {Promise<{ Rotation: typeof Rotation, version: string }>}
 */
export function init() {
  if (!loading) {
    loading = createRotcalcModule().then(
      (module) => {
        core = new Core(module);
        return Object.freeze({ Rotation, version });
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

/** Turn a core status into the error a JS user expects. */
function coreError(where, name, status, value, detail = []) {
  const v = describe(value);
  switch (status) {
    case Status.non_finite:
      return new RangeError(`${where}: ${name} must be finite, got ${v}`);
    case Status.zero_norm:
      return new RangeError(`${where}: ${name} has zero length and names no rotation: ${v}`);
    case Status.not_orthogonal:
      return new RangeError(
        `${where}: ${name} is not a rotation matrix: ||R^T R - I||_F = ${fmt(detail[0])} exceeds ` +
          `the tolerance ${fmt(detail[2])} (det R = ${fmt(detail[1])}); pass { orthonormalize: true } ` +
          `for the nearest rotation: ${v}`,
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

  /** @private Use the static constructors. */
  constructor(key, w, x, y, z) {
    if (key !== token) {
      throw new TypeError('new Rotation(): use Rotation.identity(), Rotation.fromQuaternion() or another from*() constructor');
    }
    this.#w = w;
    this.#x = x;
    this.#y = y;
    this.#z = z;
    Object.freeze(this);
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
    const { scalarFirst } = readOptions(where, options, { scalarFirst: true });
    const values = check.vector(where, 'q', q, 4);
    write(core.inIndex, values);
    const s = core.module.from_quaternions(core.inAddress, 1, scalarFirst, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'q', s, q);
    return readQuaternion();
  }

  static fromMatrix(m, options) {
    const where = 'Rotation.fromMatrix';
    requireCore(where);
    const { orthonormalize, tolerance } = readOptions(where, options, {
      orthonormalize: false,
      tolerance: 1e-6,
    });
    check.nonNegative(where, 'options.tolerance', tolerance);
    const values = check.matrix(where, 'm', m);
    write(core.inIndex, values);
    const s = core.module.from_matrices(core.inAddress, 1, tolerance, orthonormalize, core.outAddress, 0);
    if (s !== Status.ok) {
      throw coreError(where, 'm', s, m, [core.errorDetail(0), core.errorDetail(1), tolerance]);
    }
    return readQuaternion();
  }

  static fromAngleAxis(angle, axis, options) {
    const where = 'Rotation.fromAngleAxis';
    requireCore(where);
    const { degrees } = readOptions(where, options, { degrees: false });
    check.scalar(where, 'angle', angle);
    const v = check.vector(where, 'axis', axis, 3);
    write(core.inIndex, [angle, v[0], v[1], v[2]]);
    const s = core.module.from_angle_axis(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'axis', s, axis);
    return readQuaternion();
  }

  static fromRotationVector(e, options) {
    const where = 'Rotation.fromRotationVector';
    requireCore(where);
    const { degrees } = readOptions(where, options, { degrees: false });
    write(core.inIndex, check.vector(where, 'e', e, 3));
    const s = core.module.from_rotation_vectors(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    if (s === Status.non_finite) {
      throw new RangeError(`${where}: the length of e overflows a double: ${describe(e)}`);
    }
    if (s !== Status.ok) throw coreError(where, 'e', s, e);
    return readQuaternion();
  }

  static fromEuler(seq, angles, options) {
    const where = 'Rotation.fromEuler';
    requireCore(where);
    const { degrees } = readOptions(where, options, { degrees: false });
    const { axes, intrinsic } = parseSequence(where, seq);
    write(core.inIndex, check.vector(where, 'angles', angles, 3));
    const s = core.module.from_euler(axes[0], axes[1], axes[2], intrinsic, core.inAddress, 1,
      degrees ? DEG : 1, core.outAddress);
    if (s !== Status.ok) throw coreError(where, 'angles', s, angles);
    return readQuaternion();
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

  /** [w, x, y, z] (or [x, y, z, w] with scalarFirst: false), canonical sign. */
  toQuaternion(options) {
    const { scalarFirst } = readOptions('Rotation.toQuaternion', options, { scalarFirst: true });
    return scalarFirst ? [this.#w, this.#x, this.#y, this.#z] : [this.#x, this.#y, this.#z, this.#w];
  }

  /** [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]: R v rotates column vectors v. */
  toMatrix() {
    this.#store(core.inIndex);
    core.module.to_matrices(core.inAddress, 1, core.outAddress);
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
    const { degrees } = readOptions('Rotation.toAngleAxis', options, { degrees: false });
    this.#store(core.inIndex);
    core.module.to_angle_axis(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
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
    const { degrees } = readOptions('Rotation.angleAxisPairs', options, { degrees: false });
    this.#store(core.inIndex);
    core.module.to_angle_axis_pairs(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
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
    const { degrees } = readOptions('Rotation.toRotationVector', options, { degrees: false });
    this.#store(core.inIndex);
    core.module.to_rotation_vectors(core.inAddress, 1, degrees ? DEG : 1, core.outAddress);
    const h = core.heap;
    const o = core.outIndex;
    return [h[o], h[o + 1], h[o + 2]];
  }

  /**
   * { angles: [a, b, c], gimbalLock } in SciPy's ranges: a, c in [-pi, pi];
   * b in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler).
   */
  toEuler(seq, options) {
    const where = 'Rotation.toEuler';
    const { degrees } = readOptions(where, options, { degrees: false });
    const { axes, intrinsic } = parseSequence(where, seq);
    this.#store(core.inIndex);
    const out = core.outAddress;
    core.module.to_euler(axes[0], axes[1], axes[2], intrinsic, core.inAddress, 1, degrees ? DEG : 1,
      out, out + 24);
    const h = core.heap;
    const o = core.outIndex;
    return { angles: [h[o], h[o + 1], h[o + 2]], gimbalLock: h[o + 3] === 1 };
  }

  inverse() {
    this.#store(core.inIndex);
    core.module.inverse(core.inAddress, 1, core.outAddress);
    return readQuaternion();
  }

  /** R_this * R_other: `other` is applied first, then this. */
  multiply(other) {
    check.rotation('Rotation.multiply', 'other', other, Rotation);
    this.#store(core.inIndex);
    other.#store(core.inIndex + 4);
    core.module.multiply(core.inAddress, 4, core.inAddress + 32, 4, 1, core.outAddress);
    return readQuaternion();
  }

  /** R v for one vector [x, y, z]. */
  apply(v) {
    const values = check.vector('Rotation.apply', 'v', v, 3);
    this.#store(core.inIndex);
    write(core.inIndex + 4, values);
    core.module.apply(core.inAddress, 0, core.inAddress + 32, 3, 1, false, core.outAddress);
    const h = core.heap;
    const o = core.outIndex;
    return [h[o], h[o + 1], h[o + 2]];
  }

  /** The angle of R_this^T R_other, in [0, pi] (or degrees). */
  angleTo(other, options) {
    const where = 'Rotation.angleTo';
    check.rotation(where, 'other', other, Rotation);
    const { degrees } = readOptions(where, options, { degrees: false });
    this.#store(core.inIndex);
    other.#store(core.inIndex + 4);
    core.module.angle_between(core.inAddress, 4, core.inAddress + 32, 4, 1, degrees ? DEG : 1,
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
