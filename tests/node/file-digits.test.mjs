// The file converter's number writer (web/file/digits.mjs) against the
// engine's own formatting, an independent oracle: String(x) for full digits
// and String(Number(x.toPrecision(d))) for d digits (formatNumber in
// src/js/format.mjs is exactly these). Byte for byte, over edge values,
// hand-picked ties and boundaries, and random doubles of every kind.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { numberText, readNumber, writeNumber } from '../../web/file/digits.mjs';
import { random } from './helpers.mjs';

/** The oracle, written out here (not imported): the engine's shortest text, or toPrecision read back. */
function expected(x, digits) {
  if (x === 0) return '0';
  if (digits === 'full') return String(x);
  return String(Number(x.toPrecision(digits)));
}

const DIGITS = ['full', ...Array.from({ length: 17 }, (_, i) => i + 1)];

function agree(values, digitsList = DIGITS) {
  const wrong = [];
  for (const x of values) {
    for (const d of digitsList) {
      for (const v of [x, -x]) {
        const got = numberText(v, d);
        if (got !== expected(v, d) && wrong.length < 10) wrong.push(`${expected(v, d)} at ${d} digits written as ${got}`);
      }
    }
  }
  assert.deepEqual(wrong, []);
}

test('edge values: zeros, ones, subnormals, the largest double, 0.1 + 0.2, the ends of the fast ranges', () => {
  agree([
    0, -0, 1, 2, 10, 0.1, 0.2, 0.1 + 0.2, 0.3, 1 / 3, 2 / 3, Math.PI, Math.E, Math.SQRT1_2, Math.SQRT2,
    1e-300, 5e-324, 2.2250738585072014e-308, 2.225073858507201e-308, 1.7976931348623157e308,
    1e21, 1e21 - 65536, 999999999999999900000, 1e15, 1e15 - 0.125, 999999999999999.9, 123456789012345.6,
    1e-6, 1e-6 * (1 + Number.EPSILON), 9.999999999999999e-7, 1e-7, 1e-5, 0.000001, 0.0000015,
    9007199254740992, 9007199254740993, 9.007199254740993e15, 4503599627370496.5,
    90, 180, 45, 57.29577951308232, 0.7071067811865476, 0.7071067811865475, 0.9999999999999999, 0.49999999999999994,
    Infinity, NaN,
  ]);
});

test('ties: halves and quarters rounded at each precision as toPrecision rounds them (away from zero)', () => {
  const ties = [0.5, 0.25, 0.125, 0.375, 2.5, 1.5, 0.0625, 1.25, 1.005, 2.675, 1.45, 8.5, 9.5, 99.5, 0.95, 0.995, 999.5, 1234.5];
  for (let k = 1; k < 40; ++k) ties.push((2 * k + 1) / 2 ** (k % 12 + 1), (2 * k + 1) * 2 ** -20);
  agree(ties);
});

test('numbers just below and above powers of ten, at every exponent from 1e-30 to 1e30', () => {
  const values = [];
  for (let e = -30; e <= 30; ++e) {
    const p = Number(`1e${e}`);
    let below = p;
    let above = p;
    for (let i = 0; i < 3; ++i) {
      below -= below * Number.EPSILON / 2;
      above += above * Number.EPSILON;
      values.push(below, above);
    }
    values.push(p, 9.5 * p, 9.95 * p, 9.9999999999999995 * p, 5 * p, 1.5 * p);
  }
  agree(values);
});

test('powers of two (whose interval is narrower below) from 2^-60 to 2^60', () => {
  agree(Array.from({ length: 121 }, (_, i) => 2 ** (i - 60)));
});

test('random doubles: entries of rotations in [-1, 1], any magnitude, any bit pattern, short decimals', () => {
  const next = random(20261218);
  const bits = new Float64Array(1);
  const words = new Uint32Array(bits.buffer);
  const values = [];
  for (let i = 0; i < 12000; ++i) {
    values.push((2 * next() - 1) * (2 * next() - 1));
    values.push(next() * 10 ** Math.floor(40 * next() - 20));
    words[0] = Math.floor(next() * 2 ** 32);
    words[1] = Math.floor(next() * 2 ** 32);
    if (Number.isFinite(bits[0])) values.push(bits[0]);
    values.push(Math.round(next() * 1e6) / 10 ** (i % 10));
    values.push(Math.round(next() * 2 ** 20) / 2 ** (i % 40));
  }
  agree(values, ['full', 2, 3, 6, 10, 15, 16, 17]);
});

test('writeNumber writes ASCII at the position it is given and returns the end', () => {
  const buf = new Uint8Array(40).fill(120);
  const end = writeNumber(-0.1 - 0.2, 'full', buf, 3);
  assert.equal(end, 3 + '-0.30000000000000004'.length);
  assert.equal(String.fromCharCode(...buf.subarray(0, end + 1)), 'xxx-0.30000000000000004x');
  assert.equal(writeNumber(-0, 6, buf, 0), 1);
  assert.equal(buf[0], 48);
});

// readNumber: the converter's grammar, here as the oracle's regular expression, and Number() for the value.
const PLAIN = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

function reads(texts) {
  const wrong = [];
  for (const t of texts) {
    const got = readNumber(`[${t}]`, 1, t.length + 1); // within a longer text, as in a line
    const want = PLAIN.test(t) ? Number(t) : NaN;
    // NaN from readNumber means "read it the general way": allowed for any text, never a different number.
    if (got === got && !Object.is(got, want) && wrong.length < 10) wrong.push(`${JSON.stringify(t)} read as ${got}, Number() gives ${want}`);
  }
  assert.deepEqual(wrong, []);
}

test('readNumber: plain decimals read as Number() reads them; anything else is left to the general reader', () => {
  reads(['0', '-0', '+0', '0.', '.0', '00012', '1.5E3', '.5e-3', '1.e3', '0.1', '0.30000000000000004', '0.7071067811865476',
    '-0.9999550441279798', '9007199254740993', '9007199254740992.5', '1e22', '1e23', '1.7976931348623157e308', '5e-324',
    '1e400', '-1e400', '123456789012345678', '1234567890123456.7', '0.000000000000000000001234567890123456']);
  for (const t of ['', '.', '-', '+', 'e5', '1e', '1e+', '1,5', ' 1', '1 ', '0x10', '--1', '1..2', '1e5.5', 'Infinity', 'NaN', '1_0', '\u22121']) {
    assert.ok(Number.isNaN(readNumber(t, 0, t.length)), `${JSON.stringify(t)} is not read`);
  }
  // Exact answers for texts the fast reader takes (the values a quaternion file holds):
  assert.equal(readNumber('0.7071067811865476', 0, 18), Math.SQRT1_2);
  assert.ok(Object.is(readNumber('-0', 0, 2), -0));
  assert.equal(readNumber('x-0.5e1y', 1, 7), -5);
});

test('readNumber: random decimals of 1 to 18 digits, and the 17-digit midpoints between doubles', () => {
  const next = random(4711);
  const texts = [];
  for (let i = 0; i < 20000; ++i) {
    const x = (2 * next() - 1) * (2 * next() - 1) * 10 ** Math.floor(12 * next() - 6);
    texts.push(String(x), x.toPrecision(1 + (i % 17)), x.toFixed(i % 20), x.toExponential(i % 17));
    let t = '';
    const n = 1 + Math.floor(18 * next());
    for (let j = 0; j < n; ++j) t += Math.floor(10 * next());
    const dot = Math.floor((n + 1) * next());
    t = `${t.slice(0, dot)}.${t.slice(dot)}`;
    if (next() < 0.3) t += `e${Math.floor(40 * next()) - 20}`;
    texts.push(next() < 0.5 ? `-${t}` : t);
    const y = next();
    texts.push((y + y * 2 ** -53).toPrecision(17)); // near a midpoint
  }
  reads(texts);
});
