// Text to numbers, shared by the page and the command line (one parser, no
// copies). Strict: a field that is not a plain decimal number is an error
// naming the text, never a silent 0 or NaN.

const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

/**
 * Parse one decimal number ("1", "-0.5", "1e-12", "+.5"). Unicode minus
 * signs are accepted (copied from documents); hex, "", "NaN" and "Infinity"
 * are not.
 * @param {string} text
 * @param {string} [name] what the number is, for the message
 * @returns {number}
 */
export function parseNumber(text, name = 'value') {
  const t = String(text).trim().replace(/^[\u2212\u2013]/, '-');
  if (t === '') throw new SyntaxError(`${name} is empty: enter a number`);
  if (!NUMBER.test(t)) throw new SyntaxError(`${name} is not a number: ${JSON.stringify(String(text).slice(0, 40))}`);
  const x = Number(t);
  if (!Number.isFinite(x)) throw new RangeError(`${name} is too large: ${JSON.stringify(t)}`);
  return x;
}
