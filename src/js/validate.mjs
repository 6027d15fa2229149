// Argument checks for the facade: the one place a value from a user is
// judged before it crosses into WASM. Wrong shape or type -> TypeError;
// a value outside the domain -> RangeError; the message names the function,
// the argument and the value.

const DESCRIBE_LIMIT = 120;
const DESCRIBE_DEPTH = 3;

/**
 * A short, safe rendering of any value for an error message: at most 120
 * characters, built from at most the first few elements of an array (its
 * length is read once and stated), so that rejecting a sparse array of
 * length 2^32 - 1 or a Float64Array of 10^7 costs microseconds, not its size.
 */
export function describe(value) {
  let text;
  try {
    text = render(value, 0);
  } catch {
    try {
      text = Object.prototype.toString.call(value);
    } catch {
      text = 'a value that cannot be shown';
    }
  }
  return text.length > DESCRIBE_LIMIT ? `${text.slice(0, DESCRIBE_LIMIT - 3)}...` : text;
}

function render(value, depth) {
  switch (typeof value) {
    case 'string':
      return JSON.stringify(value.length > DESCRIBE_LIMIT ? value.slice(0, DESCRIBE_LIMIT) : value);
    case 'number':
    case 'boolean':
      return String(value);
    case 'bigint':
      return `${value}n`;
    case 'function':
      return 'a function';
    case 'symbol':
      return value.toString();
    case 'undefined':
      return 'undefined';
    default:
      break;
  }
  if (value === null) return 'null';
  // A DataView has no length and no elements: shown as [] it would read as empty.
  if (value instanceof DataView) return `a DataView of ${value.byteLength} bytes`;
  if (ArrayBuffer.isView(value) || Array.isArray(value)) {
    if (depth >= DESCRIBE_DEPTH) return '[...]';
    const n = value.length; // read once: a getter may change it
    let text = '[';
    let i = 0;
    // Only as many elements as fit in the message are ever read, leaving
    // room for the count.
    for (; i < n; ++i) {
      const item = render(value[i], depth + 1);
      if (text.length + item.length > DESCRIBE_LIMIT - 30) break;
      text += (i > 0 ? ', ' : '') + item;
    }
    if (i < n) text += `${i > 0 ? ', ' : ''}... (${n} in all)`;
    return `${text}]`;
  }
  if (depth >= DESCRIBE_DEPTH) return '{...}';
  // A plain object: its first few own keys. (V8 collects an object's keys
  // before a for...in starts, so this costs the object's key count, not the
  // message's length; arrays and typed arrays above cost only what is shown.)
  let text = '{';
  let count = 0;
  for (const key in value) {
    if (!Object.prototype.hasOwnProperty.call(value, key)) continue;
    if (text.length > DESCRIBE_LIMIT) {
      text += ', ...';
      break;
    }
    text += `${count++ > 0 ? ', ' : ''}${JSON.stringify(key.length > 40 ? key.slice(0, 40) : key)}: ${render(value[key], depth + 1)}`;
  }
  if (count === 0) {
    const tag = Object.prototype.toString.call(value);
    return tag === '[object Object]' ? '{}' : tag;
  }
  return `${text}}`;
}

function isArrayLike(value) {
  return Array.isArray(value) || (ArrayBuffer.isView(value) && !(value instanceof DataView));
}

function finiteAt(where, name, values) {
  for (let i = 0; i < values.length; ++i) {
    if (!Number.isFinite(values[i])) {
      throw new RangeError(`${where}: ${name}[${i}] must be a finite number, got ${values[i]} in ${describe(values)}`);
    }
  }
  return values;
}

export const check = {
  scalar(where, name, value) {
    if (typeof value !== 'number') {
      throw new TypeError(`${where}: ${name} must be a number, got ${describe(value)}`);
    }
    if (!Number.isFinite(value)) throw new RangeError(`${where}: ${name} must be finite, got ${value}`);
    return value;
  },

  nonNegative(where, name, value) {
    if (typeof value !== 'number') {
      throw new TypeError(`${where}: ${name} must be a number, got ${describe(value)}`);
    }
    if (!(value >= 0) || value === Infinity) {
      throw new RangeError(`${where}: ${name} must be a finite number >= 0, got ${value}`);
    }
    return value;
  },

  /**
   * An array or typed array of exactly n numbers, all finite. Returns a
   * plain copy, read once: an array-like that changes between reads (a
   * getter, a Proxy) cannot pass the check with one value and be used with
   * another.
   */
  vector(where, name, value, n) {
    const length = isArrayLike(value) ? value.length : -1;
    if (length !== n) {
      throw new TypeError(`${where}: ${name} must be an array of ${n} numbers, got ${describe(value)}`);
    }
    const copy = new Array(n);
    for (let i = 0; i < n; ++i) {
      const x = value[i];
      if (typeof x !== 'number') {
        throw new TypeError(`${where}: ${name}[${i}] must be a number, got ${describe(x)}`);
      }
      copy[i] = x;
    }
    return finiteAt(where, name, copy);
  },

  /** 3x3 nested rows or 9 numbers row-major; returns the 9 numbers. */
  matrix(where, name, value) {
    const length = isArrayLike(value) ? value.length : -1;
    if (length === 9) return check.vector(where, name, value, 9);
    const rows = length === 3 && Array.isArray(value) ? [value[0], value[1], value[2]] : null;
    if (rows && rows.every(isArrayLike)) {
      const flat = [];
      for (let r = 0; r < 3; ++r) {
        const row = rows[r];
        const rowLength = row.length;
        if (rowLength !== 3) {
          throw new TypeError(`${where}: ${name}[${r}] must be a row of 3 numbers, got ${describe(row)}`);
        }
        for (let c = 0; c < 3; ++c) {
          const x = row[c];
          if (typeof x !== 'number') {
            throw new TypeError(`${where}: ${name}[${r}][${c}] must be a number, got ${describe(x)}`);
          }
          flat.push(x);
        }
      }
      for (let k = 0; k < 9; ++k) {
        if (!Number.isFinite(flat[k])) {
          throw new RangeError(`${where}: ${name}[${Math.floor(k / 3)}][${k % 3}] must be a finite number, got ${flat[k]} in ${describe(flat)}`);
        }
      }
      return flat;
    }
    throw new TypeError(`${where}: ${name} must be a 3x3 array of rows or 9 numbers in row-major order, got ${describe(value)}`);
  },

  rotation(where, name, value, Rotation) {
    if (!(value instanceof Rotation)) {
      throw new TypeError(`${where}: ${name} must be a Rotation, got ${describe(value)}`);
    }
    return value;
  },

  /** A non-empty array of [x, y, z] vectors, each finite; returns plain copies, read once. */
  vectors(where, name, value) {
    if (!Array.isArray(value)) {
      throw new TypeError(`${where}: ${name} must be an array of [x, y, z] vectors, got ${describe(value)}`);
    }
    const n = value.length;
    if (n === 0) throw new RangeError(`${where}: ${name} is empty; at least one vector is needed`);
    const copies = [];
    for (let i = 0; i < n; ++i) copies.push(check.vector(where, `${name}[${i}]`, value[i], 3));
    return copies;
  },

  /**
   * n weights, one per item: numbers, finite, >= 0, not all zero.
   * `of` names what they weigh, for the length message. With `onePrimary`,
   * one weight (no more) may be Infinity.
   */
  weights(where, name, value, n, of, onePrimary = false) {
    const length = isArrayLike(value) ? value.length : -1;
    if (length !== n) {
      throw new TypeError(`${where}: ${name} must be an array of ${n} numbers, one per ${of}, got ${describe(value)}` +
        (length >= 0 ? ` (${length} numbers)` : ''));
    }
    const copy = new Float64Array(n); // read once (see vector)
    let positive = false, primary = -1;
    for (let i = 0; i < n; ++i) {
      const w = value[i];
      if (typeof w !== 'number') throw new TypeError(`${where}: ${name}[${i}] must be a number, got ${describe(w)}`);
      if (onePrimary && w === Infinity) {
        if (primary >= 0) {
          throw new RangeError(`${where}: ${name}[${primary}] and ${name}[${i}] are both Infinity; ` +
            `at most one pair can be primary (aligned exactly): ${describe(value)}`);
        }
        primary = i;
      } else if (!Number.isFinite(w)) throw new RangeError(`${where}: ${name}[${i}] must be a finite number${onePrimary ? ' or Infinity' : ''}, got ${w} in ${describe(value)}`);
      if (w < 0) throw new RangeError(`${where}: ${name}[${i}] must be >= 0, got ${w} in ${describe(value)}`);
      if (w > 0) positive = true;
      copy[i] = w;
    }
    if (!positive) throw new RangeError(`${where}: ${name} are all zero, so nothing is weighed: ${describe(value)}`);
    return copy;
  },

  /** An integer in [min, max]. */
  integer(where, name, value, min, max) {
    if (typeof value !== 'number') {
      throw new TypeError(`${where}: ${name} must be an integer, got ${describe(value)}`);
    }
    if (!Number.isInteger(value) || value < min || value > max) {
      throw new RangeError(`${where}: ${name} must be an integer from ${min} to ${max}, got ${value}`);
    }
    return value;
  },
};

/**
 * Read an options object against its defaults: unknown keys and wrongly
 * typed values are errors (a misspelt `degree: true` must not be ignored).
 */
export function readOptions(where, options, defaults, given = null) {
  if (options === undefined || options === null) return defaults;
  if (typeof options !== 'object' || Array.isArray(options)) {
    throw new TypeError(`${where}: options must be an object, got ${describe(options)}`);
  }
  const out = { ...defaults };
  for (const key of Object.keys(options)) {
    if (!Object.hasOwn(defaults, key)) { // not `in`: toString is no option
      const known = Object.keys(defaults).join(', ');
      throw new TypeError(`${where}: unknown option ${JSON.stringify(key)} (known: ${known})`);
    }
    const value = options[key];
    if (value === undefined) continue;
    if (typeof value !== typeof defaults[key]) {
      throw new TypeError(`${where}: options.${key} must be a ${typeof defaults[key]}, got ${describe(value)}`);
    }
    out[key] = value;
    given?.add(key); // the caller may need to know what was given, without reading it again
  }
  return out;
}

const AXIS = { x: 0, y: 1, z: 2 };

/**
 * SciPy's rule: three letters of x, y, z; lower case = extrinsic (fixed
 * axes), upper case = intrinsic (moving axes); no axis twice in a row.
 * short: also 1 or 2 letters (fromEuler, as SciPy's from_euler). The
 * sequence is then completed to three axes, rotated by 0 (an exact identity
 * factor), and `count` is the number of letters given.
 */
export function parseSequence(where, seq, short = false) {
  const letters = short ? '1 to 3 axis letters' : '3 axis letters';
  if (typeof seq !== 'string') {
    throw new TypeError(`${where}: seq must be a string of ${letters} such as 'ZYX' or 'xyz', got ${describe(seq)}`);
  }
  const lower = seq.toLowerCase();
  if (!(short ? /^[xyz]{1,3}$/ : /^[xyz]{3}$/).test(lower)) {
    throw new RangeError(`${where}: seq must be ${short ? '1 to 3' : '3'} letters of x, y, z, got ${describe(seq)}`);
  }
  const intrinsic = seq === seq.toUpperCase();
  if (!intrinsic && seq !== lower) {
    throw new RangeError(`${where}: seq ${describe(seq)} mixes cases; use lower case for extrinsic (fixed axes) or upper case for intrinsic (moving axes)`);
  }
  const axes = Array.from(lower, (a) => AXIS[a]);
  for (let k = 1; k < axes.length; ++k) {
    if (axes[k] === axes[k - 1]) {
      throw new RangeError(`${where}: seq ${describe(seq)} repeats an axis in consecutive positions`);
    }
  }
  const count = axes.length;
  if (count === 1) axes.push((axes[0] + 1) % 3);
  if (count < 3) axes.push(axes[0]); // differs from axes[1]
  return { axes, intrinsic, count };
}
