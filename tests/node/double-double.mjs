// An independent higher-precision reference for the property tests:
// double-double numbers [hi, lo] (about 106 bits, Dekker 1971; no FMA needed)
// and the rotation formulas written from their definitions. Nothing here
// calls rotcalc, so an error measured against it is rotcalc's own to about
// 1e-16 of an eps.

const SPLIT = 134217729; // 2^27 + 1

function twoSum(a, b) {
  const s = a + b;
  const bb = s - a;
  return [s, a - (s - bb) + (b - bb)];
}
function quickTwoSum(a, b) {
  const s = a + b;
  return [s, b - (s - a)];
}
function twoProd(a, b) {
  const p = a * b;
  const c = SPLIT * a, ah = c - (c - a), al = a - ah;
  const d = SPLIT * b, bh = d - (d - b), bl = b - bh;
  return [p, ah * bh - p + ah * bl + al * bh + al * bl];
}

export const dd = (x) => [x, 0];
export const num = (x) => x[0] + x[1];
export const neg = (x) => [-x[0], -x[1]];
export function add(x, y) {
  let [s1, s2] = twoSum(x[0], y[0]);
  const [t1, t2] = twoSum(x[1], y[1]);
  s2 += t1;
  [s1, s2] = quickTwoSum(s1, s2);
  s2 += t2;
  return quickTwoSum(s1, s2);
}
export const sub = (x, y) => add(x, neg(y));
export function mul(x, y) {
  const [p, e] = twoProd(x[0], y[0]);
  return quickTwoSum(p, e + (x[0] * y[1] + x[1] * y[0]));
}
export function div(x, y) {
  const q1 = x[0] / y[0];
  let r = sub(x, mul([q1, 0], y));
  const q2 = r[0] / y[0];
  r = sub(r, mul([q2, 0], y));
  const q3 = r[0] / y[0];
  return add(quickTwoSum(q1, q2), [q3, 0]);
}
export function sqrt(x) {
  if (x[0] <= 0) return [0, 0];
  const s = Math.sqrt(x[0]);
  const r = sub(x, twoProd(s, s));
  return quickTwoSum(s, r[0] / (2 * s));
}
export const abs = (x) => (x[0] < 0 ? neg(x) : x);
const sum = (...xs) => xs.reduce(add, [0, 0]);

export const PI = [3.141592653589793, 1.2246467991473532e-16];

// sin and cos by their Taylor series, for |x| <= 2 (every half angle here).
function series(x, odd) {
  const x2 = mul(x, x);
  let term = odd ? x : [1, 0];
  let total = term;
  for (let k = 1; k < 40; ++k) {
    const n = odd ? 2 * k * (2 * k + 1) : (2 * k - 1) * (2 * k);
    term = neg(div(mul(term, x2), [n, 0]));
    total = add(total, term);
    if (Math.abs(term[0]) < 1e-36) break;
  }
  return total;
}
export function sin(x) {
  if (!(Math.abs(x[0]) <= 2)) throw new RangeError(`dd sin: |x| <= 2 only, got ${x[0]}`);
  return series(x, true);
}
export function cos(x) {
  if (!(Math.abs(x[0]) <= 2)) throw new RangeError(`dd cos: |x| <= 2 only, got ${x[0]}`);
  return series(x, false);
}

// ---- quaternions [w, x, y, z] of dd numbers

export function qmul(a, b) {
  return [
    sum(mul(a[0], b[0]), neg(mul(a[1], b[1])), neg(mul(a[2], b[2])), neg(mul(a[3], b[3]))),
    sum(mul(a[0], b[1]), mul(a[1], b[0]), mul(a[2], b[3]), neg(mul(a[3], b[2]))),
    sum(mul(a[0], b[2]), neg(mul(a[1], b[3])), mul(a[2], b[0]), mul(a[3], b[1])),
    sum(mul(a[0], b[3]), mul(a[1], b[2]), neg(mul(a[2], b[1])), mul(a[3], b[0])),
  ];
}

export function unit(v) {
  const n = sqrt(sum(...v.map((x) => mul(dd(x), dd(x)))));
  return v.map((x) => div(dd(x), n));
}

/** [cos(t/2), sin(t/2) v] for a double angle t and the direction of a double axis. */
export function quaternionFromAngleAxis(t, axis) {
  const v = unit(axis);
  const h = [t / 2, 0];
  const s = sin(h);
  return [cos(h), ...v.map((x) => mul(s, x))];
}

/** exp of the double rotation vector e: [cos(|e|/2), (sin(|e|/2)/|e|) e]. */
export function quaternionFromRotationVector(e) {
  const t = sqrt(sum(...e.map((x) => mul(dd(x), dd(x)))));
  if (t[0] === 0) return [dd(1), dd(0), dd(0), dd(0)];
  const h = [t[0] / 2, t[1] / 2];
  const k = div(sin(h), t);
  return [cos(h), ...e.map((x) => mul(k, dd(x)))];
}

/** The convention's rotation (SciPy's rule: upper case intrinsic R = A B C, lower case extrinsic R = C B A). */
export function quaternionFromEuler(seq, angles) {
  const qs = [...seq.toLowerCase()].map((axis, i) => {
    const h = [angles[i] / 2, 0];
    const q = [cos(h), dd(0), dd(0), dd(0)];
    q[1 + 'xyz'.indexOf(axis)] = sin(h);
    return q;
  });
  return seq === seq.toUpperCase() ? qmul(qmul(qs[0], qs[1]), qs[2]) : qmul(qmul(qs[2], qs[1]), qs[0]);
}

/** R(q / |q|), row-major, 9 dd entries. */
export function matrixFromQuaternion(q) {
  const [w, x, y, z] = q;
  const n = sum(mul(w, w), mul(x, x), mul(y, y), mul(z, z));
  const two = div(dd(2), n);
  const sq = (a, b, c, d) => div(sub(add(mul(a, a), mul(b, b)), add(mul(c, c), mul(d, d))), n);
  const off = (a, b, s, c, d) => mul(two, s > 0 ? add(mul(a, b), mul(c, d)) : sub(mul(a, b), mul(c, d)));
  return [
    sq(w, x, y, z), off(x, y, -1, w, z), off(x, z, 1, w, y),
    off(x, y, 1, w, z), sq(w, y, x, z), off(y, z, -1, w, x),
    off(x, z, -1, w, y), off(y, z, 1, w, x), sq(w, z, x, y),
  ];
}

/** The angle (radians) of R(ref)^T R(q) for a dd ref and a quaternion of numbers or dd. */
export function rotationError(ref, q) {
  const b = q.map((c) => (Array.isArray(c) ? c : dd(c)));
  const p = qmul([ref[0], neg(ref[1]), neg(ref[2]), neg(ref[3])], b);
  const v = num(sum(mul(p[1], p[1]), mul(p[2], p[2]), mul(p[3], p[3])));
  return 2 * Math.atan2(Math.sqrt(v), Math.abs(num(p[0])));
}

/** | |q| - 1 | for a quaternion of numbers. */
export function normError(q) {
  return Math.abs(num(sub(sqrt(sum(...q.map((c) => mul(dd(c), dd(c))))), dd(1))));
}

/**
 * The orthogonal polar factor U V^T of a double 3x3 M (9 numbers, row-major,
 * det > 0): the Procrustes solution, by Newton's iteration X <- (X + X^-T)/2
 * in double-double.
 */
export function polar(m) {
  let X = m.map(dd);
  for (let it = 0; it < 60; ++it) {
    const e = (i, j) => X[3 * i + j];
    const cof = (i, j) => {
      const r = [0, 1, 2].filter((k) => k !== i), c = [0, 1, 2].filter((k) => k !== j);
      const minor = sub(mul(e(r[0], c[0]), e(r[1], c[1])), mul(e(r[0], c[1]), e(r[1], c[0])));
      return (i + j) % 2 ? neg(minor) : minor;
    };
    const C = [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => cof(i, j)));
    const det = sum(mul(X[0], C[0]), mul(X[1], C[1]), mul(X[2], C[2]));
    const next = X.map((x, k) => mul(add(x, div(C[k], det)), dd(0.5)));
    const step = Math.max(...next.map((x, k) => Math.abs(num(sub(x, X[k])))));
    X = next;
    if (step < 1e-30) break;
  }
  return X;
}
