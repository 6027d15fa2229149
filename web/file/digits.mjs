// Numbers written straight into bytes for the file converter: the same text
// as formatNumber (src/js/format.mjs), byte for byte, without making a
// string per number. A million rows of nine numbers spent most of their time
// in String(x) and the strings it makes.
//
// How it stays exact: x * 10^k is formed exactly as a pair hi + lo (Dekker's
// product; 10^k is an exact double for k <= 22), so the integer nearest to it
// and its distance to it are known exactly or to 2^-46. Anything outside the
// cases shown here (very small or large magnitudes, exact ties, a decision
// within 1e-9 of its boundary, a power of two, 16 or 17 significant digits
// asked for) is handed to formatNumber.
//
//   full digits: the shortest text that reads back to x, the nearest of
//   those (what String(x) gives). With y = x * 10^k between 10^16 and 10^17,
//   the reals that read back to x are y - u .. y + u (u: half an ulp, times
//   10^k; 0.55 < u < 11.2). The integer nearest y is always inside. Two
//   multiples of 100 are further apart than the interval is wide, so the
//   nearest multiple of 100 is the 15-digit answer when it is inside, and no
//   shorter decimal is inside otherwise; then the nearest multiple of 10
//   (16 digits); else the nearest integer (17 digits).
//   d digits (1 to 15): x correctly rounded to d significant digits, ties
//   away from zero (toPrecision), trailing zeros dropped: for d <= 15 that
//   reads back and prints as itself (String(Number(x.toPrecision(d)))).
import { formatNumber } from '../../src/js/format.mjs';

const POW10 = Array.from({ length: 23 }, (_, k) => Number(`1e${k}`));
// Veltkamp's halves of 10^k (27 and 26 bits), for Dekker's exact product.
const SPLIT = 134217729; // 2^27 + 1
const P_HI = new Float64Array(23);
const P_LO = new Float64Array(23);
for (let k = 0; k < 23; ++k) {
  const c = SPLIT * POW10[k];
  P_HI[k] = c - (c - POW10[k]);
  P_LO[k] = POW10[k] - P_HI[k];
}

// The decimal exponent of a double from its binary one (exp field 0..2047):
// floor(log10 2^(exp - 1023)), one more from the power of ten above it on.
// Only a guess near a power of ten; exponentFor checks it exactly.
const DECIMAL = new Int16Array(2048);
const NEXT_POWER = new Float64Array(2048);
for (let exp = 1; exp < 2047; ++exp) {
  const d = Math.floor((exp - 1023) * Math.LOG10_2);
  DECIMAL[exp] = d;
  NEXT_POWER[exp] = Number(`1e${d + 1}`);
}

const bits = new Float64Array(1);
const words = new Uint32Array(bits.buffer); // [1]: sign, exponent and the mantissa's top 20 bits (little-endian)

// Results of the helpers below (module state: no object per number).
let pHi = 0; // x * 10^k = pHi + pLo exactly
let pLo = 0;
let nQ = 0; // the rounded integer n = nQ * 1e9 + nR
let nR = 0;

/** a * 10^k exactly, as pHi + pLo (a > 0 normal, no overflow). */
function times10(a, k) {
  const p = a * POW10[k];
  const c = SPLIT * a;
  const ah = c - (c - a);
  const al = a - ah;
  const bh = P_HI[k];
  const bl = P_LO[k];
  pHi = p;
  pLo = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

/** The integer nearest to pHi + pLo (pHi < 2^53) into nQ, nR; halfway rounds up, as toPrecision does. */
function nearest() {
  const hi = pHi;
  const lo = pLo;
  const f = Math.floor(hi);
  const t = hi - f; // exact, in [0, 1)
  const s = t + lo; // two-sum: s + e = t + lo exactly
  const b = s - t;
  const e = (t - (s - b)) + (lo - b);
  let r = Math.round(s); // |s| < 2
  if (s - r === -0.5 && e < 0) r -= 1; // s is halfway: e decides
  nQ = Math.floor((f + r) / 1e9); // f + r < 10^15: exact
  nR = f + r - nQ * 1e9;
}

/** The decimal exponent e with 10^e <= a < 10^(e+1), checked on a * 10^(L-1-e) (pHi, pLo left for it); NaN out of range. */
function exponentFor(a, L, guess, kMax) {
  let e = guess;
  for (let tries = 0; tries < 3; ++tries) {
    const k = L - 1 - e;
    if (k < 0 || k > kMax) return NaN;
    times10(a, k);
    const lowest = POW10[L - 1];
    const above = POW10[L];
    if (pHi < lowest || (pHi === lowest && pLo < 0)) e -= 1;
    else if (pHi > above || (pHi === above && pLo >= 0)) e += 1;
    else return e;
  }
  return NaN;
}

/**
 * Writes the sign and the L digits of n = q * 1e9 + low (10^(L-1) <= n <
 * 10^L), trailing zeros dropped, with decimal exponent e, laid out as
 * Number::toString lays them out; returns the position after them.
 */
function emit(negative, q, low, L, e, buf, pos) {
  q |= 0; // both below 2^31: integer arithmetic from here (% on doubles is slow)
  low |= 0;
  let lowCount = L > 9 ? 9 : L; // digits held by low, with its leading zeros
  let qCount = L - lowCount;
  if (qCount > 0 && low === 0) {
    low = q;
    lowCount = qCount;
    q = 0;
    qCount = 0;
  }
  while (lowCount > 1 && low % 10 === 0) {
    low = (low / 10) | 0;
    lowCount -= 1;
  }
  const nd = qCount + lowCount;
  if (negative) buf[pos++] = 45; // -
  const np = e + 1; // digits before the decimal point
  const plain = np >= nd && np <= 21;
  const exponential = !(np > -6 && np <= 21);
  let start = pos; // digit j goes to start + j, and one further from dotAt on
  let dotAt = 32;
  let end;
  if (plain) {
    end = pos + nd;
  } else if (np > 0 && !exponential) {
    dotAt = np;
    buf[pos + np] = 46; // .
    end = pos + nd + 1;
  } else if (!exponential) {
    buf[pos++] = 48;
    buf[pos++] = 46;
    for (let z = np; z < 0; ++z) buf[pos++] = 48;
    start = pos;
    end = pos + nd;
  } else {
    if (nd > 1) {
      dotAt = 1;
      buf[pos + 1] = 46;
    }
    end = pos + nd + (nd > 1 ? 1 : 0);
  }
  let j = nd - 1;
  for (let c = 0; c < lowCount; ++c, --j) {
    const next = (low / 10) | 0;
    buf[start + j + (j >= dotAt ? 1 : 0)] = 48 + low - next * 10;
    low = next;
  }
  for (; j >= 0; --j) {
    const next = (q / 10) | 0;
    buf[start + j + (j >= dotAt ? 1 : 0)] = 48 + q - next * 10;
    q = next;
  }
  pos = end;
  if (plain) {
    for (let z = nd; z < np; ++z) buf[pos++] = 48;
  } else if (exponential) {
    buf[pos++] = 101; // e
    buf[pos++] = e < 0 ? 45 : 43;
    const m = e < 0 ? -e : e;
    if (m >= 100) buf[pos++] = 48 + ((m / 100) | 0);
    if (m >= 10) buf[pos++] = 48 + (((m / 10) | 0) % 10);
    buf[pos++] = 48 + (m % 10);
  }
  return pos;
}

/** Rounds n up to the next L-digit value when it reached 10^L; returns the exponent. */
function carry(L, e) {
  if (L >= 9 ? nQ === POW10[L - 9] && nR === 0 : nR === POW10[L]) {
    nQ = L > 9 ? POW10[L - 10] : 0;
    nR = L > 9 ? 0 : POW10[L - 1];
    return e + 1;
  }
  return e;
}

function fallback(x, digits, buf, pos) {
  const t = formatNumber(x, digits);
  for (let j = 0; j < t.length; ++j) buf[pos++] = t.charCodeAt(j);
  return pos;
}

// A decision closer than this to its boundary is left to formatNumber: the
// sums it compares (below 100) are exact to 2^-46.
const MARGIN = 1e-9;

/** x's shortest round-trip text (String(x); "0" for -0) into buf at pos; returns the new pos. */
function writeShortest(x, buf, pos) {
  const negative = x < 0;
  const a = negative ? -x : x;
  if (!(a >= 1e-6 && a < 1e15)) return fallback(x, 'full', buf, pos);
  bits[0] = a;
  const top = words[1];
  // A power of two has a narrower interval below it: left to formatNumber.
  if ((top & 0xfffff) === 0 && words[0] === 0) return fallback(x, 'full', buf, pos);
  const exp = top >>> 20;
  bits[0] = 0;
  words[1] = (exp - 53) << 20; // half an ulp of a: 2^(exp - 1023 - 53)
  const halfUlp = bits[0];
  const e = exponentFor(a, 17, a >= NEXT_POWER[exp] ? DECIMAL[exp] + 1 : DECIMAL[exp], 22);
  if (e !== e) return fallback(x, 'full', buf, pos);
  // y = a * 10^k = pHi + pLo, 10^16 <= y < 10^17: pHi is an integer (above 2^53), |pLo| <= 8.
  const u = halfUlp * POW10[16 - e]; // exact
  const r = Math.round(pLo);
  const frac = pLo - r; // exact: y = n + frac, n = pHi + r the integer nearest y
  if (frac === 0.5 || frac === -0.5) return fallback(x, 'full', buf, pos);
  let q = Math.floor(pHi / 1e9);
  let low = pHi - q * 1e9; // exact: q * 1e9 = q * 5^9 * 2^9 with q * 5^9 < 2^53
  if (low < 0) { q -= 1; low += 1e9; } else if (low >= 1e9) { q += 1; low -= 1e9; }
  low += r;
  if (low < 0) { q -= 1; low += 1e9; } else if (low >= 1e9) { q += 1; low -= 1e9; }
  low |= 0; // below 2^31: integer arithmetic from here
  // The nearest multiple of 100, then of 10: n rounded down (c, at y - c) or up (c + step).
  for (let step = 100; step >= 10; step = (step / 10) | 0) {
    const tail = low % step;
    const below = tail + frac; // y - c; negative only when c = n is above y
    const toDown = below < 0 ? -below : below;
    const toUp = step - below;
    const near = toDown < toUp ? toDown : toUp;
    if (Math.abs(toDown - toUp) < MARGIN || Math.abs(near - u) < MARGIN) return fallback(x, 'full', buf, pos);
    if (near < u) {
      low += toDown < toUp ? -tail : step - tail;
      if (low >= 1e9) { q += 1; low -= 1e9; }
      if (q === 1e8) return emit(negative, 1e7, 0, 17, e + 1, buf, pos); // rounded up to 10^17
      return emit(negative, q, low, 17, e, buf, pos);
    }
  }
  return emit(negative, q, low, 17, e, buf, pos);
}

/** x at `digits` (1 to 15) significant digits, trailing zeros dropped, into buf at pos. */
function writeRounded(x, digits, buf, pos) {
  const negative = x < 0;
  const a = negative ? -x : x;
  if (!(a >= 1e-250 && a < 1e15)) return fallback(x, digits, buf, pos);
  let e = exponentFor(a, digits, Math.floor(Math.log10(a)), 22);
  if (e !== e) return fallback(x, digits, buf, pos);
  nearest();
  e = carry(digits, e);
  return emit(negative, nQ, nR, digits, e, buf, pos);
}

/** The longest text of a double (such as -2.2250738585072014e-308). */
export const NUMBER_BYTES = 25;

/**
 * formatNumber(x, digits) as ASCII bytes into buf at pos (room for
 * NUMBER_BYTES needed); returns the position after it.
 * @param {number} x
 * @param {number | 'full'} digits
 * @param {Uint8Array} buf
 * @param {number} pos
 */
export function writeNumber(x, digits, buf, pos) {
  if (x === 0) {
    buf[pos] = 48;
    return pos + 1;
  }
  if (digits === 'full' || !digits) return writeShortest(x, buf, pos);
  if (digits <= 15) return writeRounded(x, digits, buf, pos);
  return fallback(x, digits, buf, pos);
}

const scratch = new Uint8Array(32);
/** writeNumber's text as a string (for tests and previews). */
export function numberText(x, digits = 'full') {
  const end = writeNumber(x, digits, scratch, 0);
  return String.fromCharCode(...scratch.subarray(0, end));
}

/** The next double after a > 0, up or down (a normal, not the largest). */
function neighbour(a, up) {
  bits[0] = a;
  if (up) {
    if (words[0] === 0xffffffff) { words[0] = 0; words[1] += 1; } else words[0] += 1;
  } else if (words[0] === 0) { words[0] = 0xffffffff; words[1] -= 1; } else words[0] -= 1;
  return bits[0];
}

/**
 * The number written in text[start, end) when it is a plain decimal (the
 * converter's grammar: [+-]digits[.digits][e[+-]digits], or .digits), read
 * as Number() reads it; NaN when the text is anything else or a case left to
 * the general reader (more than 17 significant digits, far exponents).
 *
 * Exact: up to 15 significant digits and 10^22 the decimal is m * 10^p or m /
 * 10^p with both exact, one correctly rounded operation. With 16 or 17, the
 * nearest double x is found by checking m against x * 10^k (formed exactly)
 * and x's interval of half an ulp either side, stepping to a neighbour when
 * m is outside.
 */
export function readNumber(text, start, end) {
  let i = start;
  let c = text.charCodeAt(i);
  let negative = false;
  if (c === 45 || c === 43) {
    negative = c === 45;
    c = text.charCodeAt(++i);
  }
  let mHi = 0; // the first 9 significant digits
  let mLo = 0; // the next ones (up to 8)
  let count = 0; // significant digits read
  let scale = 0; // the power of ten of the last digit read
  let digits = 0; // digits read at all (leading zeros too)
  while (c >= 48 && c <= 57) {
    if (count > 0 || c !== 48) {
      if (count < 9) mHi = mHi * 10 + (c - 48);
      else if (count < 17) mLo = mLo * 10 + (c - 48);
      else return NaN;
      count += 1;
    }
    digits += 1;
    c = text.charCodeAt(++i);
  }
  if (c === 46) { // .
    c = text.charCodeAt(++i);
    while (c >= 48 && c <= 57) {
      if (count > 0 || c !== 48) {
        if (count < 9) mHi = mHi * 10 + (c - 48);
        else if (count < 17) mLo = mLo * 10 + (c - 48);
        else return NaN;
        count += 1;
      }
      scale -= 1;
      digits += 1;
      c = text.charCodeAt(++i);
    }
  }
  if (digits === 0) return NaN;
  if (c === 101 || c === 69) { // e, E
    c = text.charCodeAt(++i);
    let sign = 1;
    if (c === 45 || c === 43) {
      if (c === 45) sign = -1;
      c = text.charCodeAt(++i);
    }
    let power = 0;
    let powerDigits = 0;
    while (c >= 48 && c <= 57) {
      if (power < 1000) power = power * 10 + (c - 48);
      powerDigits += 1;
      c = text.charCodeAt(++i);
    }
    if (powerDigits === 0) return NaN;
    scale += sign * power;
  }
  if (i !== end) return NaN;
  if (count === 0) return negative ? -0 : 0;
  if (count <= 15) {
    const m = count <= 9 ? mHi : mHi * POW10[count - 9] + mLo; // exact: below 10^15
    let x;
    if (scale >= 0 && scale <= 22) x = m * POW10[scale];
    else if (scale < 0 && scale >= -22) x = m / POW10[-scale];
    else return NaN;
    if (!(x < Infinity)) return NaN;
    return negative ? -x : x;
  }
  // 16 or 17 digits: m = mh + mLo exactly, x * 10^k compared with it.
  const k = -scale;
  if (k < 0 || k > 22) return NaN;
  const mh = mHi * POW10[count - 9]; // exact: mHi * 5^8 * 2^8 at most, mHi * 5^8 < 2^53
  let x = (mh + mLo) / POW10[k]; // within a few ulps
  for (let tries = 0; tries < 4; ++tries) {
    bits[0] = x;
    if ((words[1] & 0xfffff) === 0 && words[0] === 0) return NaN; // a power of two: its interval is uneven
    const exp = words[1] >>> 20;
    if (exp <= 53) return NaN;
    bits[0] = 0;
    words[1] = (exp - 53) << 20;
    const u = bits[0] * POW10[k]; // half an ulp of x, times 10^k: exact
    times10(x, k);
    // m - x * 10^k = (mh - pHi) + mLo - pLo: the first two exact (integers and eighths below 2^31), then one rounding.
    const d = (mh - pHi) + mLo - pLo;
    const size = d < 0 ? -d : d;
    if (Math.abs(size - u) < MARGIN) return NaN;
    if (size < u) return negative ? -x : x;
    x = neighbour(x, d > 0);
  }
  return NaN;
}
