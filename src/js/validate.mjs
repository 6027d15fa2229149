// Argument checks for the facade: the one place a value from a user is
// judged before it crosses into WASM. Wrong shape or type -> TypeError;
// a value outside the domain -> RangeError; the message names the function,
// the argument and the value.

/** A short, safe rendering of any value for an error message. */
export function describe(value) {
  let text;
  try {
    if (typeof value === 'string') text = JSON.stringify(value);
    else if (typeof value === 'bigint') text = `${value}n`;
    else if (typeof value === 'function') text = 'a function';
    else if (typeof value === 'symbol') text = value.toString();
    else if (value === undefined) text = 'undefined';
    else if (ArrayBuffer.isView(value) || Array.isArray(value)) {
      text = `[${Array.from(value, (v) => (Array.isArray(v) ? describe(v) : typeof v === 'number' ? String(v) : describe(v))).join(', ')}]`;
    } else if (typeof value === 'number') text = String(value);
    else text = JSON.stringify(value) ?? String(value);
  } catch {
    text = Object.prototype.toString.call(value);
  }
  return text.length > 120 ? `${text.slice(0, 117)}...` : text;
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

  /** An array or typed array of exactly n numbers, all finite. */
  vector(where, name, value, n) {
    if (!isArrayLike(value) || value.length !== n) {
      throw new TypeError(`${where}: ${name} must be an array of ${n} numbers, got ${describe(value)}`);
    }
    for (let i = 0; i < n; ++i) {
      if (typeof value[i] !== 'number') {
        throw new TypeError(`${where}: ${name}[${i}] must be a number, got ${describe(value[i])}`);
      }
    }
    return finiteAt(where, name, value);
  },

  /** 3x3 nested rows or 9 numbers row-major; returns the 9 numbers. */
  matrix(where, name, value) {
    if (isArrayLike(value) && value.length === 9) return check.vector(where, name, value, 9);
    if (Array.isArray(value) && value.length === 3 && value.every(isArrayLike)) {
      const flat = [];
      for (let r = 0; r < 3; ++r) {
        const row = value[r];
        if (row.length !== 3) {
          throw new TypeError(`${where}: ${name}[${r}] must be a row of 3 numbers, got ${describe(row)}`);
        }
        for (let c = 0; c < 3; ++c) {
          if (typeof row[c] !== 'number') {
            throw new TypeError(`${where}: ${name}[${r}][${c}] must be a number, got ${describe(row[c])}`);
          }
          if (!Number.isFinite(row[c])) {
            throw new RangeError(`${where}: ${name}[${r}][${c}] must be a finite number, got ${row[c]} in ${describe(value)}`);
          }
          flat.push(row[c]);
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

  /** A non-empty array of [x, y, z] vectors, each finite. */
  vectors(where, name, value) {
    if (!Array.isArray(value)) {
      throw new TypeError(`${where}: ${name} must be an array of [x, y, z] vectors, got ${describe(value)}`);
    }
    if (value.length === 0) throw new RangeError(`${where}: ${name} is empty; at least one vector is needed`);
    for (let i = 0; i < value.length; ++i) check.vector(where, `${name}[${i}]`, value[i], 3);
    return value;
  },

  /**
   * n weights, one per item: numbers, finite, >= 0, not all zero.
   * `of` names what they weigh, for the length message.
   */
  weights(where, name, value, n, of) {
    if (!isArrayLike(value) || value.length !== n) {
      throw new TypeError(`${where}: ${name} must be an array of ${n} numbers, one per ${of}, got ${describe(value)}` +
        (isArrayLike(value) ? ` (${value.length} numbers)` : ''));
    }
    let positive = false;
    for (let i = 0; i < n; ++i) {
      const w = value[i];
      if (typeof w !== 'number') throw new TypeError(`${where}: ${name}[${i}] must be a number, got ${describe(w)}`);
      if (!Number.isFinite(w)) throw new RangeError(`${where}: ${name}[${i}] must be a finite number, got ${w} in ${describe(value)}`);
      if (w < 0) throw new RangeError(`${where}: ${name}[${i}] must be >= 0, got ${w} in ${describe(value)}`);
      if (w > 0) positive = true;
    }
    if (!positive) throw new RangeError(`${where}: ${name} are all zero, so nothing is weighed: ${describe(value)}`);
    return value;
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
export function readOptions(where, options, defaults) {
  if (options === undefined || options === null) return defaults;
  if (typeof options !== 'object' || Array.isArray(options)) {
    throw new TypeError(`${where}: options must be an object, got ${describe(options)}`);
  }
  const out = { ...defaults };
  for (const key of Object.keys(options)) {
    if (!(key in defaults)) {
      const known = Object.keys(defaults).join(', ');
      throw new TypeError(`${where}: unknown option ${JSON.stringify(key)} (known: ${known})`);
    }
    const value = options[key];
    if (value === undefined) continue;
    if (typeof value !== typeof defaults[key]) {
      throw new TypeError(`${where}: options.${key} must be a ${typeof defaults[key]}, got ${describe(value)}`);
    }
    out[key] = value;
  }
  return out;
}

const AXIS = { x: 0, y: 1, z: 2 };

/**
 * SciPy's rule: three letters of x, y, z; lower case = extrinsic (fixed
 * axes), upper case = intrinsic (moving axes); no axis twice in a row.
 */
export function parseSequence(where, seq) {
  if (typeof seq !== 'string') {
    throw new TypeError(`${where}: seq must be a string of 3 axis letters such as 'ZYX' or 'xyz', got ${describe(seq)}`);
  }
  const lower = seq.toLowerCase();
  if (seq.length !== 3 || !/^[xyz]{3}$/.test(lower)) {
    throw new RangeError(`${where}: seq must be 3 letters of x, y, z, got ${describe(seq)}`);
  }
  const intrinsic = seq === seq.toUpperCase();
  if (!intrinsic && seq !== lower) {
    throw new RangeError(`${where}: seq ${describe(seq)} mixes cases; use lower case for extrinsic (fixed axes) or upper case for intrinsic (moving axes)`);
  }
  const axes = [AXIS[lower[0]], AXIS[lower[1]], AXIS[lower[2]]];
  if (axes[0] === axes[1] || axes[1] === axes[2]) {
    throw new RangeError(`${where}: seq ${describe(seq)} repeats an axis in consecutive positions`);
  }
  return { axes, intrinsic };
}
