// Davenport angles: Euler angles about three arbitrary axes, as SciPy's
// from_davenport and as_davenport. The mathematics is in
// src/core/davenport.{hpp,cpp}; this file validates, moves numbers through
// the WASM heap and words the errors.
import { check, describe, readOptions } from './validate.mjs';

// Handed over by index.mjs: the loaded core and the ways into Rotation.
let internal = null;

/**
 * @package Called once by index.mjs. It hands RotationArray (which shares
 * `parts`) the checks its batch forms need, as parts.davenport; the page's
 * stand-in for this file leaves it unset.
 */
export function connectDavenport(parts) {
  internal = parts;
  parts.davenport = { core, readAxes, readOrder, checkAxes };
}

/** The axes checked by the core (a call for no rotations), else the error naming them. */
function checkAxes(where, c, flat, intrinsic, axes) {
  c.heap.set(flat, c.inIndex);
  const s = c.module.from_davenport(c.inAddress, intrinsic, c.inAddress, 0, 1, c.outAddress);
  if (s !== internal.Status.ok) throw axesError(where, c, s, axes);
}

const DEG = Math.PI / 180;
const DEGREES_DEFAULT = Object.freeze({ degrees: false });

function core(where) {
  const c = internal && internal.core();
  if (!c) throw new Error(`${where}: call and await init() before using rotcalc`);
  if (typeof c.module.from_davenport !== 'function') {
    throw new Error(`${where}: this build of rotcalc has no Davenport angles (the calculator page's build leaves them out)`);
  }
  return c;
}

/** The three axes as 9 numbers, each axis finite (the core checks length and orthogonality). */
function readAxes(where, axes) {
  if (!Array.isArray(axes) || axes.length !== 3) {
    throw new TypeError(`${where}: axes must be an array of 3 axis vectors [n1, n2, n3], got ${describe(axes)}`);
  }
  const flat = new Array(9);
  for (let k = 0; k < 3; ++k) {
    const v = check.vector(where, `axes[${k}]`, axes[k], 3);
    flat[3 * k] = v[0], flat[3 * k + 1] = v[1], flat[3 * k + 2] = v[2];
  }
  return flat;
}

/** true for 'intrinsic', false for 'extrinsic'. */
function readOrder(where, order) {
  if (order === 'extrinsic' || order === 'intrinsic') return order === 'intrinsic';
  const message = `${where}: order must be 'extrinsic' (fixed axes) or 'intrinsic' (moving axes), got ${describe(order)}`;
  throw typeof order === 'string' ? new RangeError(message) : new TypeError(message);
}

function axesError(where, c, status, axes) {
  const { Status } = internal;
  const i = c.errorIndex();
  if (status === Status.zero_norm) {
    return new RangeError(`${where}: axes[${i}] has zero length and names no axis: ${describe(axes[i])}`);
  }
  if (status === Status.not_orthogonal) {
    return new RangeError(`${where}: consecutive axes must be orthogonal, but axes[${i}] and axes[${i + 1}] ` +
      `have cosine ${c.errorDetail(0)} (at most 1e-7 in size is accepted): ${describe(axes)}`);
  }
  return new RangeError(`${where}: axes were rejected by the core (status ${status}): ${describe(axes)}`);
}

/**
 * The rotation of Davenport angles: about n1 by angles[0], then n2, then
 * n3, each fixed ('extrinsic') or moved by the turns before ('intrinsic').
 */
export function fromDavenport(axes, order, angles, options) {
  const where = 'Rotation.fromDavenport';
  const c = core(where);
  const { degrees } = readOptions(where, options, DEGREES_DEFAULT);
  const n = readAxes(where, axes);
  const intrinsic = readOrder(where, order);
  const a = check.vector(where, 'angles', angles, 3);
  const h = c.heap;
  h.set(n, c.inIndex);
  h.set(a, c.inIndex + 9);
  const s = c.module.from_davenport(c.inAddress, intrinsic, c.inAddress + 72, 1, degrees ? DEG : 1, c.outAddress);
  if (s !== internal.Status.ok) throw axesError(where, c, s, axes);
  const o = c.outIndex;
  const hh = c.heap;
  return internal.fromCanonical(hh[o], hh[o + 1], hh[o + 2], hh[o + 3]);
}

/** { angles, gimbalLock } of rotation r about the axes (see Rotation.toDavenport). */
export function toDavenport(r, axes, order, options) {
  const where = 'Rotation.toDavenport';
  const c = core(where);
  const { degrees } = readOptions(where, options, DEGREES_DEFAULT);
  const n = readAxes(where, axes);
  const intrinsic = readOrder(where, order);
  const h = c.heap;
  h.set(n, c.inIndex);
  const q = new Array(4);
  internal.quaternionOf(r, q, 0);
  h.set(q, c.inIndex + 9);
  const out = c.outAddress;
  const s = c.module.to_davenport(c.inAddress, intrinsic, c.inAddress + 72, 1, degrees ? DEG : 1, out, out + 24);
  if (s !== internal.Status.ok) throw axesError(where, c, s, axes);
  const hh = c.heap;
  const o = c.outIndex;
  return { angles: [hh[o], hh[o + 1], hh[o + 2]], gimbalLock: hh[o + 3] === 1 };
}
