// Numbers as text for people, shared by the page and the command line (one
// formatter, no copies). Round-off is shown as 0: a result within 4 ulps of
// the largest magnitude of its group (the entries of one matrix, one
// quaternion, one vector) is what rounding left of an exact 0, and 2.2e-16
// beside 0.866 is noise, not data. "Full precision" shows every stored
// double as it is. A zero never shows a sign.

/** Round-off relative to a group's largest magnitude: 4 ulps of it. */
export const ROUND_OFF = 4 * Number.EPSILON;

/**
 * x with `digits` significant digits ('full' or 0: the shortest text that
 * reads back to the same double), without trailing zeros and never "-0".
 * @param {number} x
 * @param {number | 'full'} digits
 */
export function formatNumber(x, digits = 'full') {
  if (typeof x !== 'number' || !Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  if (digits === 'full' || !digits) return String(x);
  // Never "-0": x is not 0, and rounding to significant digits keeps it off 0.
  return String(Number(x.toPrecision(digits)));
}

/**
 * The numbers of one group with round-off replaced by 0 (and -0 by 0).
 * @param {ArrayLike<number | null>} values (null: no value, kept)
 * @param {{ scale?: number }} [options] scale: the magnitude round-off is
 *   relative to; default the group's largest |value| (an angle group passes
 *   at least a half turn, so that 2.4e-16 rad of a rounded 2 pi shows as 0)
 * @returns {Array<number | null>}
 */
export function cleanGroup(values, { scale } = {}) {
  let largest = scale ?? 0;
  for (let i = 0; i < values.length; ++i) {
    const x = values[i];
    if (typeof x === 'number' && Math.abs(x) > largest) largest = Math.abs(x);
  }
  const limit = ROUND_OFF * largest;
  return Array.from(values, (x) => (typeof x === 'number' && Math.abs(x) <= limit ? 0 : x));
}

/**
 * A group of numbers as text: round-off shown as 0 (cleanGroup) unless
 * digits is 'full', then each at `digits` significant digits.
 * @param {ArrayLike<number>} values
 * @param {number | 'full'} digits
 * @param {{ scale?: number }} [options]
 * @returns {string[]}
 */
export function formatGroup(values, digits, options) {
  const shown = digits === 'full' || !digits ? Array.from(values) : cleanGroup(values, options);
  return shown.map((x) => formatNumber(x, digits));
}
