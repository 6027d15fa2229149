// The finite rotation groups and reduce, as SciPy's Rotation.create_group
// and Rotation.reduce. The mathematics is in src/core/groups.{hpp,cpp};
// this file validates, moves numbers through the WASM heap and words the
// errors.
import { describe } from './validate.mjs';

// Handed over by index.mjs: the loaded core and the ways into Rotation and
// RotationArray.
let internal = null;

/** @package Called once by index.mjs. */
export function connectGroups(parts) {
  internal = parts;
}

// The largest n of 'Cn' and 'Dn': D_n has 2n elements, 64 MB of quaternions here.
export const MAX_GROUP_ORDER = 1_000_000;
// reduce tries every pair (l, r): a bound keeps one call from running for hours.
export const MAX_REDUCE_PAIRS = 1 << 24;
const AXES = { x: 0, y: 1, z: 2 };

function core(where) {
  const c = internal && internal.core();
  if (!c) throw new Error(`${where}: call and await init() before using rotcalc`);
  if (typeof c.module.group_elements !== 'function') {
    throw new Error(`${where}: this build of rotcalc has no rotation groups (the calculator page's build leaves them out)`);
  }
  return c;
}

/** The rotation group named by `group` ('I', 'O', 'T', 'Cn', 'Dn'), main axis `axis`. */
export function createGroup(group, axis = 'Z') {
  const where = 'Rotation.createGroup';
  const c = core(where);
  if (typeof group !== 'string') {
    throw new TypeError(`${where}: group must be a string: 'I', 'O', 'T', 'Cn' or 'Dn' (n >= 1), got ${describe(group)}`);
  }
  const match = /^(?:([IOT])|([CD])([0-9]+))$/.exec(group);
  if (!match) {
    throw new RangeError(`${where}: group must be 'I' (icosahedral), 'O' (octahedral), 'T' (tetrahedral), 'Cn' (cyclic) or 'Dn' (dihedral) with a whole n >= 1, got ${describe(group)}`);
  }
  const kind = match[1] ?? match[2];
  const order = match[1] ? 1 : Number(match[3]);
  if (order < 1 || order > MAX_GROUP_ORDER) {
    throw new RangeError(`${where}: the order n of ${describe(group)} must be from 1 to ${MAX_GROUP_ORDER}, got ${match[3]}`);
  }
  if (typeof axis !== 'string' || !Object.hasOwn(AXES, axis.toLowerCase()) || axis.length !== 1) {
    throw new RangeError(`${where}: axis must be one of 'X', 'Y', 'Z' (or lower case), got ${describe(axis)}`);
  }
  const code = kind.charCodeAt(0);
  const size = c.module.group_size(code, order);
  const q = new Float64Array(4 * size);
  const chunk = Math.floor(c.half / 4);
  for (let first = 0; first < size; first += chunk) {
    const count = Math.min(chunk, size - first);
    const s = c.module.group_elements(code, order, AXES[axis.toLowerCase()], first, count, c.outAddress);
    if (s !== internal.Status.ok) throw new RangeError(`${where}: the core refused ${describe(group)} (status ${s})`);
    q.set(c.heap.subarray(c.outIndex, c.outIndex + 4 * count), 4 * first);
  }
  return internal.RotationArray.fromQuaternions(q);
}

/** The quaternions of options.left or options.right: a RotationArray or a Rotation. */
function side(where, options, name) {
  const value = options?.[name];
  if (value === undefined) return null;
  if (value instanceof internal.Rotation) return Float64Array.from(value.toQuaternion());
  if (!(value instanceof internal.RotationArray)) {
    throw new TypeError(`${where}: options.${name} must be a RotationArray (a group, e.g. Rotation.createGroup('O')) or a Rotation, got ${describe(value)}`);
  }
  if (value.length === 0) throw new RangeError(`${where}: options.${name} is an empty RotationArray: it has no rotation to choose`);
  return value.toQuaternions();
}

/**
 * For n quaternions p (4 each): { q, left, right } of the l p r of least
 * angle, l from options.left and r from options.right (identity when left
 * out; the index is then null).
 */
export function reduceQuaternions(where, p, options) {
  const c = core(where);
  if (options !== undefined && (options === null || typeof options !== 'object' || Array.isArray(options))) {
    throw new TypeError(`${where}: options must be an object { left, right }, got ${describe(options)}`);
  }
  for (const key of Object.keys(options ?? {})) {
    if (key !== 'left' && key !== 'right') throw new TypeError(`${where}: unknown option ${JSON.stringify(key)} (known: left, right)`);
  }
  const identity = Float64Array.of(1, 0, 0, 0);
  const l = side(where, options, 'left');
  const r = side(where, options, 'right');
  const left = l ?? identity, right = r ?? identity;
  const pairs = (left.length / 4) * (right.length / 4);
  if (pairs > MAX_REDUCE_PAIRS) {
    throw new RangeError(`${where}: ${left.length / 4} left times ${right.length / 4} right rotations are ${pairs} pairs to try for each rotation; at most ${MAX_REDUCE_PAIRS} are tried`);
  }
  const n = p.length / 4;
  // Workspace: left, right, then a chunk of p; results in the scratch buffer.
  const groups = left.length + right.length;
  const chunk = Math.max(1, Math.min(Math.floor(c.half / 6), 1 << 14));
  const base = c.module.workspace_address(groups + 4 * chunk);
  c.heap.set(left, base / 8);
  c.heap.set(right, base / 8 + left.length);
  const pAddress = base + 8 * groups;
  const q = new Float64Array(4 * n);
  const li = l ? new Uint32Array(n) : null, ri = r ? new Uint32Array(n) : null;
  const o = c.outIndex;
  for (let start = 0; start < n; start += chunk) {
    const count = Math.min(chunk, n - start);
    c.heap.set(p.subarray(4 * start, 4 * (start + count)), pAddress / 8);
    c.module.reduce(pAddress, count, base, left.length / 4, base + 8 * left.length, right.length / 4,
      c.outAddress, c.outAddress + 32 * count, c.outAddress + 40 * count);
    const h = c.heap;
    q.set(h.subarray(o, o + 4 * count), 4 * start);
    for (let i = 0; i < count; ++i) {
      if (li) li[start + i] = h[o + 4 * count + i];
      if (ri) ri[start + i] = h[o + 5 * count + i];
    }
  }
  return { q, left: li, right: ri };
}
