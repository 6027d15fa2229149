// Independent reference maths for the tests (textbook formulas written
// directly, not the code under test) and tolerance asserts.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';

export const EPS = 2.220446049250313e-16;
export const SQRT_HALF = Math.SQRT1_2;

export function matmul(a, b) {
  return a.map((row, i) => b[0].map((_, j) => row.reduce((s, _, k) => s + a[i][k] * b[k][j], 0)));
}
export const transpose = (a) => a[0].map((_, j) => a.map((row) => row[j]));
export const identity3 = () => [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/** The textbook elementary rotations about x, y, z. */
export function elementary(axis, t) {
  const c = Math.cos(t), s = Math.sin(t);
  if (axis === 'x') return [[1, 0, 0], [0, c, -s], [0, s, c]];
  if (axis === 'y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}

/** [v]x of chapter eq. 1.7. */
export const hat = ([x, y, z]) => [[0, -z, y], [z, 0, -x], [-y, x, 0]];
export const outer = (a, b) => a.map((ai) => b.map((bj) => ai * bj));
export const add = (a, b) => a.map((row, i) => row.map((v, j) => v + b[i][j]));
export const scale = (a, s) => a.map((row) => row.map((v) => v * s));
export const norm = (v) => Math.hypot(...v);
export const unit = (v) => v.map((x) => x / norm(v));

export function maxAbsDiff(a, b) {
  const fa = a.flat(), fb = b.flat();
  assert.equal(fa.length, fb.length);
  return Math.max(...fa.map((v, i) => Math.abs(v - fb[i])));
}

/** A double's 64 bits, to compare results bit for bit (0 and -0 differ). */
export const bits = (x) => new BigUint64Array(Float64Array.of(x).buffer)[0];

export function sameBits(actual, expected, label) {
  assert.equal(actual.length, expected.length, `${label}: length`);
  for (let k = 0; k < expected.length; ++k) {
    if (bits(actual[k]) !== bits(expected[k])) assert.fail(`${label}: [${k}] is ${actual[k]}, expected ${expected[k]}`);
  }
}

export function assertClose(actual, expected, tol, message = '') {
  const d = Array.isArray(actual) ? maxAbsDiff(actual, expected) : Math.abs(actual - expected);
  assert.ok(d <= tol, `${message} |difference| = ${d} > ${tol}\n  actual:   ${JSON.stringify(actual)}\n  expected: ${JSON.stringify(expected)}`);
}

export const SEQUENCES = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
export const ALL_CONVENTIONS = [...SEQUENCES, ...SEQUENCES.map((s) => s.toUpperCase())];

/** The matrix a convention names, composed by hand from elementary rotations. */
export function eulerMatrix(seq, angles) {
  const ms = [...seq.toLowerCase()].map((axis, i) => elementary(axis, angles[i]));
  return seq === seq.toUpperCase() ? matmul(matmul(ms[0], ms[1]), ms[2]) : matmul(matmul(ms[2], ms[1]), ms[0]);
}

/** A small deterministic generator (mulberry32) for reproducible samples. */
export function random(seed = 1) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * Runs Python code with SciPy (Debian's /usr/bin/python3, where python3-scipy
 * lives; the python3 on PATH may be another one), `input` as JSON on stdin;
 * returns what it prints, parsed as JSON. A missing SciPy fails the test.
 */
export function scipy(code, input) {
  const r = spawnSync(PYTHON, ['-c', code], { input: JSON.stringify(input), encoding: 'utf8', maxBuffer: 1 << 26 });
  if (r.error?.code === 'ENOENT') assert.fail(`${PYTHON} is not installed (./scripts/setup installs python3-scipy)`);
  assert.equal(r.status, 0, `SciPy failed (./scripts/setup installs python3-scipy):\n${r.stderr}`);
  return JSON.parse(r.stdout);
}
export const PYTHON = '/usr/bin/python3';
