// Text to numbers, shared by the page's paste box and the command line (one
// parser, no copies). It reads what people paste from other tools: plain
// numbers, bracketed lists, NumPy's array repr, MATLAB matrices, JSON and ROS
// orientation blocks, with optional deg/°/rad suffixes, and small arithmetic
// such as pi/2 or √2/2 (parseExpression). It never guesses silently: text it
// cannot read is an error naming the text, and a count of numbers that fits
// several representations comes back with the choices.
//
// Every reader here takes time linear in the length of the text: numbers are
// read by a hand-written scanner (a regular expression with a nested
// quantifier took 5 s on 10^5 digits followed by an "e"), and the patterns
// left have no two quantifiers that can split the same run of characters.

const MINUS = /[\u2212\u2012\u2013\u2014\uFE63\uFF0D]/g; // typographic minus signs from documents

/** Longest text any reader accepts (characters): 1 MB of digits is far beyond any rotation. */
export const MAX_TEXT_LENGTH = 1_000_000;
/** Deepest nesting of parentheses in an expression. */
export const MAX_EXPRESSION_DEPTH = 64;
/** Most tokens in one expression: a field's value needs a handful; past this it stops at once. */
export const MAX_EXPRESSION_TOKENS = 4096;
/** Deepest nesting of brackets ([ { ( ) in a pasted text; a rotation needs 3 or 4. */
export const MAX_NESTING = 64;

/**
 * Reject text nested deeper than MAX_NESTING, in one pass, before anything
 * recursive sees it (JSON of 50 000 nested arrays overflowed the stack).
 */
function checkNesting(text) {
  let depth = 0;
  for (let i = 0; i < text.length; ++i) {
    const c = text.charCodeAt(i);
    if (c === 91 || c === 123 || c === 40) { // [ { (
      if (++depth > MAX_NESTING) {
        throw new SyntaxError(`the text nests brackets more than ${MAX_NESTING} levels deep (at character ${i + 1}); a rotation needs at most 4`);
      }
    } else if ((c === 93 || c === 125 || c === 41) && depth > 0) --depth; // ] } )
  }
}

function checkLength(text, what) {
  if (text.length > MAX_TEXT_LENGTH) {
    throw new RangeError(`${what} is ${text.length} characters long; the longest accepted is ${MAX_TEXT_LENGTH}`);
  }
}

const isDigit = (c) => c >= 48 && c <= 57; // char codes '0'..'9'

/**
 * The end of the decimal number starting at `i` in `s` ([+-] digits [. digits]
 * [e [+-] digits], or .digits), or -1 when none starts there. One pass, no
 * backtracking: each character is looked at once.
 */
function scanNumber(s, i) {
  let j = i;
  const n = s.length;
  if (j < n && (s.charCodeAt(j) === 43 || s.charCodeAt(j) === 45)) ++j; // + -
  const start = j;
  while (j < n && isDigit(s.charCodeAt(j))) ++j;
  let digits = j - start;
  if (j < n && s.charCodeAt(j) === 46) { // '.'
    const k = j + 1;
    let m = k;
    while (m < n && isDigit(s.charCodeAt(m))) ++m;
    digits += m - k;
    if (digits > 0) j = m;
  }
  if (digits === 0) return -1;
  if (j < n && (s.charCodeAt(j) === 101 || s.charCodeAt(j) === 69)) { // e E
    let k = j + 1;
    if (k < n && (s.charCodeAt(k) === 43 || s.charCodeAt(k) === 45)) ++k;
    const e = k;
    while (k < n && isDigit(s.charCodeAt(k))) ++k;
    if (k > e) j = k; // "1e" is the number 1 followed by an "e"
  }
  return j;
}

/** True when the whole of `t` is one decimal number. */
function isNumber(t) {
  return t.length > 0 && scanNumber(t, 0) === t.length;
}

/**
 * How many significant digits a typed number has: from its first non-zero
 * digit to its last digit, trailing zeros included ("0.7071" -> 4,
 * "0.70710" -> 5, "1.0e-3" -> 2, "100" -> 3); 0 for a zero ("0", "0.000").
 * null when `token` is not a plain decimal number (an expression such as
 * pi/2 is exact as far as typing goes).
 * @param {string} token
 * @returns {number | null}
 */
export function significantDigits(token) {
  const t = String(token).trim().replace(MINUS, '-');
  if (!isNumber(t)) return null;
  let first = -1;
  let last = -1;
  let count = 0;
  for (let i = 0; i < t.length; ++i) {
    const c = t.charCodeAt(i);
    if (c === 101 || c === 69) break; // the exponent does not count
    if (!isDigit(c)) continue;
    if (first < 0 && c !== 48) first = count;
    last = count;
    ++count;
  }
  return first < 0 ? 0 : last - first + 1;
}

/**
 * Parse one decimal number ("1", "-0.5", "1e-12", "+.5"). Hex, "", "NaN"
 * and "Infinity" are errors.
 * @param {string} text
 * @param {string} [name] what the number is, for the message
 * @returns {number}
 */
export function parseNumber(text, name = 'value') {
  const s = String(text);
  checkLength(s, name);
  const t = s.trim().replace(MINUS, '-');
  if (t === '') throw new SyntaxError(`${name} is empty: enter a number`);
  if (!isNumber(t)) throw new SyntaxError(`${name} is not a number: ${quote(text)}`);
  const x = Number(t);
  if (!Number.isFinite(x)) throw new RangeError(`${name} is too large: ${quote(t)}`);
  return x;
}

function quote(text, max = 40) {
  const s = String(text);
  return JSON.stringify(s.length > max ? `${s.slice(0, max - 1)}…` : s);
}

// ---- Expressions: 90°, 1.2 rad, pi/2, -3π/4, 2*pi/3, 3pi/4, sqrt(2)/2, √2/2

const UNIT_WORDS = { deg: true, degree: true, degrees: true, '°': true, rad: false, radian: false, radians: false };

function isLetter(c) {
  return (c >= 97 && c <= 122) || (c >= 65 && c <= 90) || c === 95; // a-z A-Z _
}

/** The words and symbols of an expression, each with its position. */
function expressionTokens(t) {
  const tokens = [];
  const n = t.length;
  let i = 0;
  while (i < n) {
    const c = t.charCodeAt(i);
    if (c === 32 || c === 9 || c === 10 || c === 13) { ++i; continue; }
    if (isDigit(c) || c === 46) {
      const end = scanNumber(t, i);
      if (end < 0) throw expressionError(t, i, 'a number');
      tokens.push({ kind: 'number', text: t.slice(i, end), at: i });
      i = end;
    } else if (isLetter(c)) {
      let j = i + 1;
      while (j < n && isLetter(t.charCodeAt(j))) ++j;
      tokens.push({ kind: 'word', text: t.slice(i, j).toLowerCase(), at: i });
      i = j;
    } else if ('+-*/()×·÷√π°'.includes(t[i])) {
      tokens.push({ kind: 'symbol', text: t[i], at: i });
      ++i;
    } else {
      throw expressionError(t, i);
    }
    if (tokens.length > MAX_EXPRESSION_TOKENS) {
      throw new RangeError(`${quote(t)} has more than ${MAX_EXPRESSION_TOKENS} numbers, names and operators; one expression needs a handful`);
    }
  }
  return tokens;
}

function expressionError(t, at, expected) {
  const bad = at < t.length ? `${quote(t.slice(at, at + 12), 14)}` : 'the end';
  const where = at < t.length ? ` at character ${at + 1}` : '';
  const want = expected ? `: expected ${expected}` : '';
  return new SyntaxError(`cannot read ${bad}${where} of ${quote(t)}${want}`);
}

/**
 * Evaluate a small arithmetic expression: decimal numbers, pi or π, sqrt(x)
 * or √x, parentheses, + - * / (also × · ÷), unary minus, and a product
 * written without * ("3pi/4", "2√2", "2(1+1)"), with an optional unit at the
 * end: °, deg, degrees, rad, radians. No eval, no Function: a
 * recursive-descent reader over the tokens, linear in the length of the text,
 * parentheses at most MAX_EXPRESSION_DEPTH deep.
 *
 * The result is in the unit of the field it is typed into (`degrees`): a
 * unit given is converted to it ("1.2 rad" in a degrees field is 68.75...,
 * "90°" in a radians field is pi/2); without a unit, an expression with pi
 * is taken as radians (pi/2 in a degrees field is 90) and any other as the
 * field's own unit.
 * @param {string} text
 * @param {{ degrees?: boolean }} [options] the field's unit (default radians)
 * @returns {number}
 */
export function parseExpression(text, options = {}) {
  if (typeof text !== 'string') throw new TypeError(`parseExpression: text must be a string, got ${typeof text}`);
  const degrees = options?.degrees === true;
  const r = evaluateExpression(text, 'the expression');
  let x = r.value;
  const unit = r.unit ?? (r.usesPi ? false : null); // null: the field's own unit
  // Between units as the core converts (angle_in_unit): (x / pi) * 180 and
  // (x / 180) * pi, exact where x is a multiple of pi/4 or of 45. An
  // expression in pi that is a plain multiple of it is read again with
  // pi = 180 instead: 11pi in a degrees field is then exactly 1980 and pi/7
  // is 180/7, where (fl(11 pi) / fl(pi)) * 180 would be 1979.9999999999998.
  if (unit === true && !degrees) x = (x / 180) * Math.PI;
  else if (unit === false && degrees) {
    const converted = (x / Math.PI) * 180;
    const inDegrees = r.usesPi ? evaluateExpression(text, 'the expression', 180).value : NaN; // "11pi rad" too
    x = Math.abs(inDegrees - converted) <= 1e-9 * Math.max(1, Math.abs(converted)) ? inDegrees : converted;
  }
  if (!Number.isFinite(x)) throw new RangeError(`${quote(text)} is too large`);
  return x;
}

/**
 * { value, unit: true (degrees) | false (radians) | null, usesPi, digits } of
 * an expression; digits as significantDigits for a lone number with a unit.
 */
function evaluateExpression(text, name, piValue = Math.PI) {
  checkLength(text, name);
  const t = text.replace(MINUS, '-');
  if (t.trim() === '') throw new SyntaxError(`${name} is empty: enter a number`);
  const tokens = expressionTokens(t);
  let unit = null;
  // A unit at the end applies to the whole expression.
  const lastToken = tokens[tokens.length - 1];
  if (lastToken && lastToken.text in UNIT_WORDS) {
    unit = UNIT_WORDS[lastToken.text];
    tokens.pop();
    if (tokens.length === 0) throw expressionError(t, lastToken.at, 'a number before the unit');
  }
  let pos = 0;
  let depth = 0;
  let usesPi = false;
  const peek = () => tokens[pos];
  const at = () => (pos < tokens.length ? tokens[pos].at : t.length);
  const isSym = (tok, chars) => tok && tok.kind === 'symbol' && chars.includes(tok.text);

  // sum := product (('+' | '-') product)*
  function sum() {
    let x = product();
    while (isSym(peek(), '+-')) {
      const op = tokens[pos++].text;
      const y = product();
      x = op === '+' ? x + y : x - y;
    }
    return x;
  }
  // product := signed (('*' | '/') signed | a factor written next to it)*
  function product() {
    let x = signed();
    for (;;) {
      const tok = peek();
      if (isSym(tok, '*×·')) { ++pos; x *= signed(); }
      else if (isSym(tok, '/÷')) { ++pos; x /= signed(); }
      else if (tok && (tok.kind === 'word' || isSym(tok, '(√π'))) x *= factor(); // 3pi, 2√2, 2(1+1)
      else return x;
    }
  }
  // signed := ('+' | '-')* factor, read in a loop (a long run of signs needs no stack)
  function signed() {
    let sign = 1;
    while (isSym(peek(), '+-')) if (tokens[pos++].text === '-') sign = -sign;
    return sign * factor();
  }
  function enter() {
    if (++depth > MAX_EXPRESSION_DEPTH) {
      throw new RangeError(`${quote(t)} nests deeper than ${MAX_EXPRESSION_DEPTH} levels of parentheses or roots`);
    }
  }
  // factor := number | pi | π | '(' sum ')' | sqrt '(' sum ')' | √ factor
  function factor() {
    const tok = peek();
    if (!tok) throw expressionError(t, t.length, 'a number, pi or (');
    if (tok.kind === 'number') {
      ++pos;
      return Number(tok.text);
    }
    if ((tok.kind === 'word' && tok.text === 'pi') || isSym(tok, 'π')) {
      ++pos;
      usesPi = true;
      return piValue;
    }
    if (isSym(tok, '(')) {
      ++pos;
      enter();
      const x = sum();
      if (!isSym(peek(), ')')) throw expressionError(t, at(), 'a closing )');
      ++pos;
      --depth;
      return x;
    }
    if ((tok.kind === 'word' && tok.text === 'sqrt') || isSym(tok, '√')) {
      ++pos;
      enter();
      const x = tok.text === 'sqrt' ? (isSym(peek(), '(') ? factor() : (() => { throw expressionError(t, at(), '( after sqrt'); })()) : signedRoot();
      --depth;
      if (x < 0) throw new RangeError(`the square root of a negative number (${x}) in ${quote(t)}`);
      return Math.sqrt(x);
    }
    if (tok.kind === 'word' && tok.text in UNIT_WORDS) {
      throw expressionError(t, tok.at, 'the unit only at the end');
    }
    throw expressionError(t, tok.at, 'a number, pi or (');
  }
  function signedRoot() {
    return signed(); // √-2 is read, to say that its root is not real
  }

  const value = sum();
  if (pos < tokens.length) throw expressionError(t, at(), 'an operator (+ - * /) or the end');
  if (Number.isNaN(value)) throw new RangeError(`${quote(t)} is not a number (0/0)`);
  if (!Number.isFinite(value)) throw new RangeError(`${quote(t)} is too large or divides by zero`);
  // A plain number with a unit ("-0.5°") keeps its typed digits.
  const only = tokens.length === 1 ? tokens[0] : tokens.length === 2 && isSym(tokens[0], '+-') ? tokens[1] : null;
  const digits = only && only.kind === 'number' ? significantDigits(only.text) : null;
  return { value, unit, usesPi, digits };
}

const PLAIN_LINE = /^[\s\d.,;eE+-]*$/;
// "x: 1", "x = 1", "\"x\": 1", three.js's "_x: 1", Python's "x=1)"; the
// value ends at a separator, a closing bracket or the end of the line.
// The value's class excludes white space, so the \s* after it cannot split
// the same run, and excludes : and =, so the value of one key never runs on
// into the next ("x:x:x:...": each try scans only up to the next colon).
const KEYED = /["']?\b_?([wxyz])["']?\s*[:=]\s*([^\s,})\]:=]+)\s*(?=[,})\]\n\r]|$)/g;
// ROS Pose / PoseStamped / TransformStamped: the quaternion is the block
// after "orientation:" or "rotation:" (a position or translation also has x, y, z).
const ROS_BLOCK = /["']?\b(orientation|rotation)["']?[ \t]*:[ \t]*/;
// A unit after a closing bracket applies to every number: "[30, 20, 10] deg".
const TRAILING_UNIT = /([)\]])\s*(deg(?:rees?)?|°|rad(?:ians?)?)\s*$/;

/**
 * The numbers in a pasted text, in reading order. Each may be written as an
 * expression (pi/2, √2/2, 90°: see parseExpression) when it contains no
 * space or comma; a unit may follow it after a space ("90 deg").
 * @param {string} text
 * @returns {{ values: number[], digits: Array<number | null>, rows: number, format: string,
 *             degrees: boolean | null, keys: null | Record<'w'|'x'|'y'|'z', number> }}
 *   digits: the significant digits each number was typed with
 *     (significantDigits), null for an expression;
 *   rows: how many rows the text laid them out in (3 for a 3x3 matrix);
 *   degrees: true if any number carried deg/°, false if any carried rad (or,
 *     with no unit, used pi), null if none;
 *   keys: for keyed input (ROS, JSON objects, "x = 1"), the values by name.
 */
export function parseNumbers(text) {
  if (typeof text !== 'string') throw new TypeError(`parseNumbers: text must be a string, got ${typeof text}`);
  checkLength(text, 'the text');
  checkNesting(text);
  const raw = text.replace(MINUS, '-');
  if (PLAIN_LINE.test(raw)) return plain(raw);

  const keyed = readKeyed(raw);
  if (keyed) return keyed;

  let format = 'brackets';
  let body = raw.trim();
  let degrees = null;
  const unitAfter = TRAILING_UNIT.exec(body);
  if (unitAfter) {
    degrees = !unitAfter[2].startsWith('rad');
    body = body.slice(0, unitAfter.index + 1);
  }
  // A leading label such as "q =", "R:", "rotvec =" (but not a unit or a number).
  body = body.replace(/^[A-Za-z_][\w.]*\s*[:=]\s*(?=[[({\d+.-])/, '');
  if (/^(?:np\.|numpy\.)?array\s*\(/.test(body)) {
    format = 'numpy';
    body = body.replace(/^(?:np\.|numpy\.)?array\s*\(/, '(').replace(/,\s*dtype\s*=\s*[\w.]+\s*(?=\)\s*$)/, '');
  } else if (/^(?:torch\.)?tensor\s*\(/.test(body)) {
    format = 'torch';
    body = body.replace(/^(?:torch\.)?tensor\s*\(/, '(').replace(/,\s*(?:dtype|device)\s*=\s*[\w.'":]+\s*(?=[,)]\s*)/g, '');
  } else if (/^\[[^\]]*;/.test(body) || (/^\[/.test(body) && !body.includes(',') && /\d\s+[+-]?\.?\d/.test(body))) {
    format = 'matlab';
  } else if (/^[[{]/.test(body)) {
    try {
      JSON.parse(body);
      format = 'json';
    } catch { /* bracketed list, not strict JSON */ }
  } else if (!/^[[(]/.test(body)) {
    format = 'plain';
  }

  const values = [];
  const digits = [];
  for (const token of listTokens(body)) {
    const t = token.text;
    let unit = token.unit;
    if (isNumber(t)) {
      const x = Number(t);
      if (!Number.isFinite(x)) throw new RangeError(`the number ${quote(t)} is too large`);
      values.push(x);
      digits.push(significantDigits(t));
    } else {
      if (!/[\d.π√]|pi/i.test(t)) {
        const hint = /^(nan|inf|infinity)$/i.test(t) ? ' (a NaN or infinity names no rotation)' : '';
        throw new SyntaxError(`cannot read ${quote(t)} in the text${hint}`);
      }
      const r = evaluateExpression(t, 'a number');
      if (r.unit !== null) {
        if (unit !== null) throw new SyntaxError(`${quote(t)} is followed by a second unit`);
        unit = r.unit;
      } else if (unit === null && r.usesPi) {
        unit = false; // pi without a unit: radians
      }
      values.push(r.value);
      digits.push(r.digits);
    }
    if (unit !== null) {
      if (degrees !== null && degrees !== unit) {
        throw new SyntaxError('the numbers mix degrees and radians: use one unit for all of them');
      }
      degrees = unit;
    }
  }
  if (values.length === 0) throw new SyntaxError('no numbers found in the text');
  return { values, digits, rows: countRows(body, format), format, degrees, keys: null };
}

// Separators between the numbers of a list (char codes): white space , ; [ ] { }.
const LIST_SEPARATORS = new Set([32, 9, 10, 13, 11, 12, 44, 59, 91, 93, 123, 125]);

/**
 * The tokens of a list in one pass: runs of characters between separators;
 * a ( or ) outside a token is a separator too (tuples, NumPy's repr), one
 * inside a token is part of it when balanced ("sqrt(2)/2"). A unit word
 * after white space belongs to the token before it ("90 deg").
 */
function* listTokens(body) {
  const n = body.length;
  let i = 0;
  while (i < n) {
    const c = body.charCodeAt(i);
    if (LIST_SEPARATORS.has(c) || c === 40 || c === 41) { ++i; continue; }
    let j = i;
    let depth = 0;
    for (; j < n; ++j) {
      const d = body.charCodeAt(j);
      if (LIST_SEPARATORS.has(d)) break;
      if (d === 40) ++depth;
      else if (d === 41) {
        if (depth === 0) break;
        --depth;
      }
    }
    const text = body.slice(i, j);
    // A unit word after white space: "90 deg", "1.2 rad".
    let k = j;
    while (k < n && (body.charCodeAt(k) === 32 || body.charCodeAt(k) === 9)) ++k;
    let unit = null;
    if (k > j && k < n) {
      let e = k;
      if (body[k] === '°') e = k + 1;
      else while (e < n && isLetter(body.charCodeAt(e))) ++e;
      const word = body.slice(k, e).toLowerCase();
      if (word in UNIT_WORDS && text.length > 0 && !(isLetter(text.charCodeAt(text.length - 1)) && text.toLowerCase() in UNIT_WORDS)) {
        unit = UNIT_WORDS[word];
        j = e;
      }
    }
    yield { text, unit };
    i = j;
  }
}

function plain(raw) {
  const values = [];
  const digits = [];
  const lines = raw.split(/[\n;]/).filter((l) => l.trim() !== '');
  for (const line of lines) {
    for (const t of line.split(/[\s,]+/)) {
      if (t === '') continue;
      if (!isNumber(t)) throw new SyntaxError(`cannot read ${quote(t)} as a number`);
      values.push(Number(t)); // 1e999 -> Infinity: the facade names it
      digits.push(significantDigits(t));
    }
  }
  if (values.length === 0) throw new SyntaxError('no numbers found in the text');
  return { values, digits, rows: Math.max(lines.length, 1), format: 'plain', degrees: null, keys: null };
}

/** ROS `orientation: {x: .., y: .., z: .., w: ..}` blocks, JSON objects, "w = 1, x = 0, ...". */
function readKeyed(raw) {
  const found = {};
  const digits = {};
  let count = 0;
  const block = rosBlock(raw);
  for (const m of (block ?? raw).matchAll(KEYED)) {
    const key = m[1];
    const value = m[2].replace(/["',}]+$/, '');
    if (key in found) throw new SyntaxError(`${key} appears twice in the text`);
    if (!isNumber(value)) throw new SyntaxError(`cannot read ${key} = ${quote(value)} as a number`);
    found[key] = Number(value);
    digits[key] = significantDigits(value);
    count += 1;
  }
  if (count < 3) return null;
  const format = /orientation|^\s*\w+\s*:\s*$|^\s*[wxyz]\s*:/m.test(raw) && !/^\s*\{\s*"/.test(raw) ? 'ros' : /^\s*\{/.test(raw) ? 'json' : 'keyed';
  if (block !== null && !('w' in found)) throw new SyntaxError('the orientation block names no w: a quaternion needs x, y, z and w');
  const order = 'w' in found ? ['w', 'x', 'y', 'z'] : ['x', 'y', 'z'];
  for (const k of order) {
    if (!(k in found)) throw new SyntaxError(`the text names ${Object.keys(found).join(', ')} but not ${k}`);
  }
  return { values: order.map((k) => found[k]), digits: order.map((k) => digits[k]), rows: 1, format, degrees: null, keys: found };
}

/**
 * The text of the quaternion block in a ROS message (YAML or JSON), or null
 * when there is none: "orientation: {x: .., ..}" up to its closing brace, or
 * the lines after "orientation:" indented deeper than it.
 */
function rosBlock(raw) {
  const m = ROS_BLOCK.exec(raw);
  if (!m) return null;
  const after = raw.slice(m.index + m[0].length);
  if (after.startsWith('{')) {
    const end = after.indexOf('}');
    return end < 0 ? after : after.slice(0, end + 1);
  }
  const lineStart = raw.lastIndexOf('\n', m.index) + 1;
  const indent = raw.slice(lineStart, m.index).match(/^[ \t-]*/)[0].length;
  const lines = [];
  for (const line of after.split('\n').slice(1)) {
    if (line.trim() === '') continue;
    if (line.match(/^[ \t]*/)[0].length <= indent) break;
    lines.push(line);
  }
  return lines.join('\n');
}

function countRows(body, format) {
  if (format === 'matlab') return body.split(';').filter((r) => /\d/.test(r)).length;
  const inner = body.match(/\[[^[\]]*\]/g); // innermost bracketed lists
  if (inner && inner.length > 1) return inner.length;
  return body.split('\n').filter((l) => /\d/.test(l)).length || 1;
}

// JSON objects that say what they hold, such as rotcalc's own
// {"quaternion": [w, x, y, z]} (Rotation.toJSON).
const JSON_KEYS = {
  quaternion: { kind: 'quaternion', scalarFirst: true }, quat: { kind: 'quaternion', scalarFirst: true },
  wxyz: { kind: 'quaternion', scalarFirst: true }, xyzw: { kind: 'quaternion', scalarFirst: false },
  matrix: { kind: 'matrix' }, R: { kind: 'matrix' }, rotation_matrix: { kind: 'matrix' }, dcm: { kind: 'matrix' },
  rotvec: { kind: 'rotationVector' }, rotation_vector: { kind: 'rotationVector' }, rotationVector: { kind: 'rotationVector' },
  euler: { kind: 'euler' }, mrp: { kind: 'mrp' }, rodrigues: { kind: 'rodrigues' }, gibbs: { kind: 'rodrigues' },
};

function namedJson(text) {
  if (typeof text !== 'string' || !/^\s*\{/.test(text)) return null;
  let object;
  try {
    object = JSON.parse(text.replace(MINUS, '-')); // minus signs from documents, as everywhere else
  } catch {
    return null;
  }
  if (!object || typeof object !== 'object' || Array.isArray(object)) return null;
  const keys = Object.keys(object).filter((k) => k in JSON_KEYS && Array.isArray(object[k]));
  if (keys.length === 0) return null;
  if (keys.length > 1) throw new SyntaxError(`the JSON holds several rotations (${keys.join(', ')}): paste one`);
  return { ...JSON_KEYS[keys[0]], value: object[keys[0]] };
}

// Code for other tools, as rotcalc's "copy as code" writes it and as people
// copy it from their programs: the call names the representation and the
// order of its numbers, so these are read without asking. The rest of the
// snippet (imports, comments, a translation) is context, not numbers.
// Each capture is bounded (a rotation's numbers fit in a few hundred
// characters), so a failed attempt costs at most that much: linear in the text.
const CODE_CALLS = [
  { call: /\bRotation\.from_quat\(\s*(\[[^\]]{0,2000}\])/, kind: 'quaternion', scalarFirst: false, format: 'scipy' },
  { call: /\bTHREE\.Quaternion\(([^)]{0,2000})\)/, kind: 'quaternion', scalarFirst: false, format: 'three' },
  { call: /\bquat\.fromValues\(([^)]{0,2000})\)/, kind: 'quaternion', scalarFirst: false, format: 'glmatrix' },
  { call: /\btf2::Quaternion\s+\w+\s*\(([^)]{0,2000})\)/, kind: 'quaternion', scalarFirst: false, format: 'tf2' },
  { call: /\bEigen::Quaternion[df]\s+\w+\s*\(([^)]{0,2000})\)/, kind: 'quaternion', scalarFirst: true, format: 'eigen' },
  { call: /\b(?:np|numpy)\.array\(\s*(\[[^()]{0,4000}\])\s*\)/, kind: 'matrix', format: 'numpy' },
  { call: /^[ \t]*\w+\s*=\s*(\[[^\]]{0,2000}\])\s*;/m, kind: 'matrix', format: 'matlab' },
  // URDF: rpy = roll, pitch, yaw in radians about the fixed x, y, z (extrinsic xyz).
  { call: /\brpy\s*=\s*"([^"]{0,2000})"/, kind: 'euler', seq: 'xyz', degrees: false, format: 'urdf' },
];

// A snippet is a few hundred characters; the rules are tried on texts up to
// this long only, so that each bounded capture's rescans stay a small cost.
const MAX_SNIPPET_LENGTH = 20000;

function codeSnippet(text) {
  if (typeof text !== 'string' || text.length > MAX_SNIPPET_LENGTH) return null;
  for (const rule of CODE_CALLS) {
    // Every occurrence: a comment may name the call with letters, "Quaternion(x, y, z, w)".
    let tries = 0;
    for (const m of text.matchAll(new RegExp(rule.call.source, `${rule.call.flags}g`))) {
      if (++tries > 16) break; // a snippet names its call a few times at most
      let parsed;
      try {
        parsed = parseNumbers(m[1]);
      } catch {
        continue;
      }
      if (parsed.values.length !== COUNT[rule.kind]) continue;
      return {
        values: parsed.values, format: rule.format, degrees: rule.degrees ?? parsed.degrees,
        kind: rule.kind, scalarFirst: rule.scalarFirst ?? null, seq: rule.seq ?? null, choices: [],
      };
    }
  }
  return null;
}

/** Representations by the count of numbers they take. */
const BY_COUNT = {
  9: [{ kind: 'matrix', label: 'rotation matrix (row-major)' }],
  4: [
    { kind: 'quaternion', scalarFirst: true, label: 'quaternion [w, x, y, z]' },
    { kind: 'quaternion', scalarFirst: false, label: 'quaternion [x, y, z, w]' },
    { kind: 'angleAxis', label: 'angle-axis [θ, vx, vy, vz]' },
  ],
  3: [
    { kind: 'rotationVector', label: 'rotation vector θ·v' },
    { kind: 'euler', label: 'Euler angles' },
    { kind: 'mrp', label: 'modified Rodrigues parameters' },
    { kind: 'rodrigues', label: 'Rodrigues (Gibbs) vector' },
  ],
};
const ANGLED = new Set(['angleAxis', 'rotationVector', 'euler']);

/**
 * A homogeneous transform [R t; 0 0 0 1] (16 numbers, row by row) or
 * [R t] (12): its rotation block as 9 numbers and its translation t. The
 * last row of a 4x4 must be 0 0 0 1: anything else is no rigid transform.
 */
function transformParts(values) {
  const at = (r, c) => values[4 * r + c];
  if (values.length === 16 && !(at(3, 0) === 0 && at(3, 1) === 0 && at(3, 2) === 0 && at(3, 3) === 1)) {
    throw new SyntaxError(`a 4×4 transform's last row must be 0 0 0 1, got ${values.slice(12).join(' ')}`);
  }
  const rotation = [0, 1, 2].flatMap((r) => [at(r, 0), at(r, 1), at(r, 2)]);
  return { values: rotation, translation: [at(0, 3), at(1, 3), at(2, 3)] };
}
const COUNT = { matrix: 9, quaternion: 4, angleAxis: 4, rotationVector: 3, euler: 3, mrp: 3, rodrigues: 3 };

/**
 * Read a pasted rotation.
 * @param {string} text
 * @param {{ kind?: string, scalarFirst?: boolean }} [hint] what the caller
 *   already knows (the CLI's input kind, a quaternion order the user chose)
 * @returns {{ values: number[], digits: Array<number | null>, format: string, degrees: boolean | null,
 *             kind: string | null, scalarFirst: boolean | null,
 *             choices: Array<{ kind: string, scalarFirst?: boolean, label: string }> }}
 *   kind is null when the text fits several representations: `choices` lists
 *   them and the caller asks. For quaternions, values are as written and
 *   scalarFirst says their order. A 4x4 (16 numbers) or 3x4 (12) rigid
 *   transform comes back as kind 'matrix' with its rotation block in
 *   `values`, `translation: [tx, ty, tz]` and `transform: '4x4' | '3x4'`.
 *   seq: the Euler sequence when the text names it (URDF rpy: 'xyz'), else
 *   null or absent.
 */
export function parseRotationText(text, hint = {}) {
  if (typeof text !== 'string') throw new TypeError(`parseRotationText: text must be a string, got ${typeof text}`);
  checkLength(text, 'the text');
  checkNesting(text);
  const code = codeSnippet(text);
  if (code) {
    if (hint.kind && hint.kind !== code.kind) throw new SyntaxError(`the text holds a ${code.kind}, not a ${hint.kind}`);
    if (code.seq && hint.seq && hint.seq !== code.seq) {
      throw new SyntaxError(`the text holds URDF rpy angles (extrinsic ${code.seq}, radians), not ${hint.seq} angles`);
    }
    return code;
  }
  const named = namedJson(text);
  if (named) {
    if (hint.kind && hint.kind !== named.kind) {
      throw new SyntaxError(`the text holds a ${named.kind}, not a ${hint.kind}`);
    }
    // A key that names the order ("xyzw") is explicit in the text and wins over a hint.
    return parseRotationText(JSON.stringify(named.value), { ...hint, scalarFirst: named.scalarFirst ?? hint.scalarFirst, kind: named.kind });
  }
  const parsed = parseNumbers(text);
  const n = parsed.values.length;
  const result = { values: parsed.values, digits: parsed.digits, format: parsed.format, degrees: parsed.degrees, kind: null, scalarFirst: null, choices: [] };
  if ((n === 16 || n === 12) && !parsed.keys && parsed.degrees === null && (!hint.kind || hint.kind === 'matrix')) {
    // A rigid transform: its rotation block is the rotation, its translation is kept.
    return { ...result, ...transformParts(parsed.values), kind: 'matrix', transform: n === 16 ? '4x4' : '3x4', choices: [BY_COUNT[9][0]] };
  }

  if (parsed.keys) {
    if (n === 4) {
      // Named components fix the order; values are returned as [w, x, y, z].
      return { ...result, kind: 'quaternion', scalarFirst: true, choices: [BY_COUNT[4][0]] };
    }
    result.choices = BY_COUNT[3];
  } else {
    result.choices = BY_COUNT[n] ?? [];
  }
  if (parsed.degrees !== null) {
    // A unit says the numbers include angles: that rules out the unitless
    // readings (a quaternion, a matrix, MRP, the Gibbs vector).
    result.choices = result.choices.filter((c) => ANGLED.has(c.kind));
  }

  if (hint.kind) {
    const want = COUNT[hint.kind];
    if (!want) throw new TypeError(`parseRotationText: unknown kind ${quote(hint.kind)}`);
    if (want !== n) {
      throw new SyntaxError(`a ${hint.kind} takes ${want} numbers, but the text has ${n}`);
    }
    const scalarFirst = hint.kind === 'quaternion' ? (hint.scalarFirst ?? null) : null;
    return { ...result, kind: hint.kind, scalarFirst, choices: result.choices.filter((c) => c.kind === hint.kind) };
  }
  if (result.choices.length === 0 && parsed.degrees !== null && (n === 9 || n === 4 || n === 3)) {
    throw new SyntaxError(`the text gives units (${parsed.degrees ? 'degrees' : 'radians'}), but ${n} numbers with a unit name no rotation`);
  }
  if (result.choices.length === 0) {
    throw new SyntaxError(`found ${n} number${n === 1 ? '' : 's'}; a rotation takes 9 (matrix), 4 (quaternion or angle-axis) or 3 (rotation vector or Euler angles)`);
  }
  if (n === 9) return { ...result, kind: 'matrix' };
  if (result.choices.length === 1) return { ...result, kind: result.choices[0].kind };
  if (n === 4 && hint.scalarFirst !== undefined) {
    return { ...result, kind: 'quaternion', scalarFirst: hint.scalarFirst, choices: result.choices.filter((c) => c.kind === 'quaternion' && c.scalarFirst === hint.scalarFirst) };
  }
  return result; // ambiguous: the caller asks which of result.choices
}
