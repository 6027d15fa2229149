// Numbers written straight into bytes for the file converter: the same text
// as formatNumber (src/js/format.mjs), byte for byte, without making a
// string per number. A million rows of nine numbers spent most of their time
// in String(x) and the strings it makes.
//
// How it stays exact: x * 10^k is formed exactly as a pair hi + lo (Dekker's
// product; 10^k is an exact double for k <= 22), so rounding it to an
// integer and comparing it with the interval of reals that read back to x
// are exact too. Anything outside the cases proved here (very small or large
// magnitudes, exact ties, a boundary hit exactly, a power of two, 16 or 17
// significant digits asked for) is handed to formatNumber.
//
//   full digits: the shortest text that reads back to x, the nearest of those
//   (what String(x) gives). Two decimals of 15 significant digits are further
//   apart than x's interval is wide, so the nearest 15-digit decimal is the
//   answer when it is inside, and no 15-digit decimal is inside otherwise;
//   then the nearest 16-digit one, and the nearest 17-digit one, which is
//   always inside.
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

const bits = new Float64Array(1);
const words = new Uint32Array(bits.buffer); // [1]: sign, exponent and the mantissa's top 20 bits (little-endian)
const dig = new Uint8Array(17);

// Results of the helpers below (module state: no object per number).
let pHi = 0; // x * 10^k = pHi + pLo exactly
let pLo = 0;
let nQ = 0; // the rounded integer n = nQ * 1e9 + nR
let nR = 0;
let nearHi = 0; // n - x * 10^k = nearHi + nearLo exactly
let nearLo = 0;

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

/**
 * The integer nearest to pHi + pLo into nQ, nR, and the exact difference n -
 * (pHi + pLo) into nearHi + nearLo. Returns false on an exact tie (halfway),
 * true otherwise; on a tie n is the upper integer.
 */
function nearest() {
  const hi = pHi;
  const lo = pLo;
  const f = Math.floor(hi); // hi itself from 2^52 on
  const t = hi - f; // exact, in [0, 1)
  const s = t + lo; // two-sum: s + e = t + lo exactly
  const b = s - t;
  const e = (t - (s - b)) + (lo - b);
  let r = Math.round(s); // |s| < 9
  let tie = false;
  if (s - r === -0.5) { // s is halfway: e decides
    if (e < 0) r -= 1;
    else if (e === 0) tie = true;
  }
  const d = r - s; // exact: r is within 0.5 of s
  const a = d - e; // two-sum: n - y = a + z exactly
  const bb = a - d;
  nearHi = a;
  nearLo = (d - (a - bb)) + (-e - bb);
  // n = f + r, split at 10^9 (f may be above 2^53: it is then an exact even integer).
  let q = Math.floor(f / 1e9);
  let low = f - q * 1e9; // exact: q * 1e9 = q * 5^9 * 2^9 with q * 5^9 < 2^53
  if (low < 0) { q -= 1; low += 1e9; } else if (low >= 1e9) { q += 1; low -= 1e9; }
  low += r;
  if (low < 0) { q -= 1; low += 1e9; } else if (low >= 1e9) { q += 1; low -= 1e9; }
  nQ = q;
  nR = low;
  return !tie;
}

/** Whether |nearHi + nearLo| < u: 1 inside, 0 outside, -1 exactly on the boundary. */
function inside(u) {
  let a = nearHi;
  let b = nearLo;
  if (a < 0) { a = -a; b = -b; }
  // a + b is a non-overlapping pair: a decides unless a equals u.
  if (a !== u) return a < u ? 1 : 0;
  return b < 0 ? 1 : b > 0 ? 0 : -1;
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

/** Writes the L digits of n (nQ, nR; 10^(L-1) <= n < 10^L) into dig; returns the count without trailing zeros. */
function digitsOf(L) {
  let low = nR | 0; // both below 2^31
  let q = nQ | 0;
  const lowCount = L < 9 ? L : 9;
  for (let j = L - 1; j >= L - lowCount; --j) {
    const next = (low / 10) | 0;
    dig[j] = low - next * 10;
    low = next;
  }
  for (let j = L - 10; j >= 0; --j) {
    const next = (q / 10) | 0;
    dig[j] = q - next * 10;
    q = next;
  }
  let nd = L;
  while (nd > 1 && dig[nd - 1] === 0) --nd;
  return nd;
}

/** Writes sign, digits dig[0..nd) and decimal exponent e as Number::toString lays them out. */
function lay(negative, nd, e, buf, pos) {
  if (negative) buf[pos++] = 45; // -
  const np = e + 1; // digits before the decimal point
  if (np >= nd && np <= 21) {
    for (let j = 0; j < nd; ++j) buf[pos++] = 48 + dig[j];
    for (let j = nd; j < np; ++j) buf[pos++] = 48;
  } else if (np > 0 && np <= 21) {
    for (let j = 0; j < np; ++j) buf[pos++] = 48 + dig[j];
    buf[pos++] = 46; // .
    for (let j = np; j < nd; ++j) buf[pos++] = 48 + dig[j];
  } else if (np > -6 && np <= 0) {
    buf[pos++] = 48;
    buf[pos++] = 46;
    for (let j = np; j < 0; ++j) buf[pos++] = 48;
    for (let j = 0; j < nd; ++j) buf[pos++] = 48 + dig[j];
  } else {
    buf[pos++] = 48 + dig[0];
    if (nd > 1) {
      buf[pos++] = 46;
      for (let j = 1; j < nd; ++j) buf[pos++] = 48 + dig[j];
    }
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

/** x's shortest round-trip text (String(x); "0" for -0) into buf at pos; returns the new pos. */
function writeShortest(x, buf, pos) {
  const negative = x < 0;
  const a = negative ? -x : x;
  if (!(a >= 1e-6 && a < 1e15)) return fallback(x, 'full', buf, pos);
  bits[0] = a;
  const top = words[1];
  const exp = top >>> 20;
  bits[0] = 0;
  words[1] = (exp - 53) << 20; // half an ulp of a: 2^(exp - 1023 - 53)
  const halfUlp = bits[0];
  let e = exponentFor(a, 15, Math.floor(Math.log10(a)), 20);
  if (e !== e) return fallback(x, 'full', buf, pos);
  // 15 digits: pHi + pLo = a * 10^(14 - e).
  let k = 14 - e;
  if (!nearest()) return fallback(x, 'full', buf, pos);
  let where = inside(halfUlp * POW10[k]);
  if (where === 1) return lay(negative, digitsOf(15), carry(15, e), buf, pos);
  if (where < 0) return fallback(x, 'full', buf, pos);
  // A power of two has a narrower interval below it: the nearest decimal may be outside while one above is in.
  bits[0] = a;
  if ((top & 0xfffff) === 0 && words[0] === 0) return fallback(x, 'full', buf, pos);
  for (let L = 16; L <= 17; ++L) {
    k += 1;
    times10(a, k);
    if (!nearest()) return fallback(x, 'full', buf, pos);
    where = L === 17 ? 1 : inside(halfUlp * POW10[k]);
    if (where === 1) {
      e = carry(L, e);
      return lay(negative, digitsOf(L), e, buf, pos);
    }
    if (where < 0) return fallback(x, 'full', buf, pos);
  }
  return fallback(x, 'full', buf, pos); // not reached: the nearest 17-digit decimal is always inside
}

/** x at `digits` (1 to 15) significant digits, trailing zeros dropped, into buf at pos. */
function writeRounded(x, digits, buf, pos) {
  const negative = x < 0;
  const a = negative ? -x : x;
  if (!(a >= 1e-250 && a < 1e15)) return fallback(x, digits, buf, pos);
  let e = exponentFor(a, digits, Math.floor(Math.log10(a)), 22);
  if (e !== e) return fallback(x, digits, buf, pos);
  nearest(); // a tie rounds up (away from zero), as toPrecision does
  e = carry(digits, e);
  return lay(negative, digitsOf(digits), e, buf, pos);
}

/**
 * formatNumber(x, digits) as ASCII bytes into buf at pos (room for 25 bytes
 * needed); returns the position after it.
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
