// f64x2 kernels (see batch_simd.hpp). This file is compiled with -msimd128
// in a SIMD WASM build and is empty otherwise. Each pair kernel mirrors a
// scalar function line by line; the comment above it names that function,
// whose expression order (left to right, Eigen's trace d0 + (d1 + d2)) is
// kept here, since a different association would change the last bit.
#include "core/batch_simd.hpp"

#ifdef ROTCALC_HAVE_SIMD_KERNELS

#include <wasm_simd128.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/atan2.hpp"
#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace rotcalc::simd {

namespace {
// Two doubles, one per lane; comparisons give a lane mask (all bits 1 or 0).
typedef double F2 __attribute__((vector_size(16)));
typedef long long M2 __attribute__((vector_size(16)));

inline F2 splat(double x) { return F2{x, x}; }
inline F2 load2(const double* p) { return (F2)wasm_v128_load(p); }
inline void store2(double* p, F2 v) { wasm_v128_store(p, (v128_t)v); }
inline F2 select(M2 m, F2 a, F2 b) { return (F2)wasm_v128_bitselect((v128_t)a, (v128_t)b, (v128_t)m); }
inline bool all(M2 m) { return wasm_i64x2_all_true((v128_t)m); }
inline F2 sqrt2(F2 x) { return (F2)wasm_f64x2_sqrt((v128_t)x); }
inline F2 abs2(F2 x) { return (F2)wasm_f64x2_abs((v128_t)x); }
// std::copysign(magnitude, sign) per lane.
inline F2 copysign2(F2 magnitude, F2 sign) {
  const M2 sign_bit = {(long long)0x8000000000000000ull, (long long)0x8000000000000000ull};
  return select(sign_bit, sign, magnitude);
}
// choose(c, a, b) of core/types.hpp: a * m + b * (1 - m) with m = 0 or 1.
inline F2 choose2(M2 c, F2 a, F2 b) {
  const F2 m = select(c, splat(1.0), splat(0.0));
  return a * m + b * (1.0 - m);
}
// x - x is 0 for a finite x and NaN otherwise.
inline M2 finite2(F2 x) { return (x - x) == 0.0; }
// A sum of squares in [squares_min, squares_max] (quaternion.hpp): finite,
// non-zero, neither over- nor underflowed; the scalar code takes its plain
// square root only then.
inline M2 in_range(F2 s) { return (s >= squares_min) & (s <= squares_max); }

// Quaternions i, i + 1 ([w0 x0 y0 z0 w1 x1 y1 z1]) into lanes.
struct Q2 {
  F2 w, x, y, z;
};
inline Q2 load_quaternions(const double* p) {
  const F2 a = load2(p), b = load2(p + 2), c = load2(p + 4), d = load2(p + 6);
  return {__builtin_shufflevector(a, c, 0, 2), __builtin_shufflevector(a, c, 1, 3),
          __builtin_shufflevector(b, d, 0, 2), __builtin_shufflevector(b, d, 1, 3)};
}
inline void store_quaternions(const Q2& q, double* p) {
  store2(p, __builtin_shufflevector(q.w, q.x, 0, 2));
  store2(p + 2, __builtin_shufflevector(q.y, q.z, 0, 2));
  store2(p + 4, __builtin_shufflevector(q.w, q.x, 1, 3));
  store2(p + 6, __builtin_shufflevector(q.y, q.z, 1, 3));
}
// Vectors i, i + 1 ([a0 b0 c0 a1 b1 c1]) from lanes.
inline void store_vectors(F2 a, F2 b, F2 c, double* p) {
  store2(p, __builtin_shufflevector(a, b, 0, 2));
  store2(p + 2, __builtin_shufflevector(c, a, 0, 3));
  store2(p + 4, __builtin_shufflevector(b, c, 1, 3));
}

// fast_atan2 (core/atan2.hpp) per lane. ok is cleared in a lane whose ratio
// is outside fdlibm's polynomial range (or NaN), which std::atan2 decides.
inline F2 atan2_2(F2 y, F2 x, M2& ok) {
  using namespace atan2_table;
  const F2 t = abs2(y) / abs2(x);
  ok &= (t > min_ratio) & (t < max_ratio);
  // The interval's entries: the bounds are increasing, so the last bound
  // reached picks (a table lookup in the scalar code).
  const M2 m1 = t >= bounds[0], m2 = t >= bounds[1], m3 = t >= bounds[2], m4 = t >= bounds[3];
  const auto pick = [&](const double (&v)[5]) {
    return select(m4, splat(v[4]), select(m3, splat(v[3]), select(m2, splat(v[2]), select(m1, splat(v[1]), splat(v[0])))));
  };
  const F2 u = (pick(a) * t - pick(b)) / (pick(c) + pick(d) * t);
  const F2 z2 = u * u, w = z2 * z2;
  const F2 s1 = z2 * (aT[0] + w * (aT[2] + w * (aT[4] + w * (aT[6] + w * (aT[8] + w * aT[10])))));
  const F2 s2 = w * (aT[1] + w * (aT[3] + w * (aT[5] + w * (aT[7] + w * aT[9]))));
  const F2 z = pick(hi) - ((u * (s1 + s2) - pick(lo)) - u);
  const F2 r = select(x < 0.0, pi - (z - pi_lo), z);
  return copysign2(r, y);
}

// Out of line for the Euler angles' three calls: inlined there it was 3 KB
// more of .wasm (the package has a size budget) for about 10 % of their time.
__attribute__((noinline)) F2 atan2_2_call(F2 y, F2 x, M2& ok) { return atan2_2(y, x, ok); }

// quaternion_from_rotation_matrix (matrix.hpp) with its check
// (check_rotation_unscaled) and quaternion_from_matrix (quaternion.hpp:
// Shepperd, normalize, canonical) for matrices i and i + 1 at p (row-major,
// 18 doubles). false, with nothing written, when either lane is off the
// common path.
bool quaternion_pair(const double* p, double tolerance, double* q) {
  const F2 v0 = load2(p), v1 = load2(p + 2), v2 = load2(p + 4), v3 = load2(p + 6), v4 = load2(p + 8),
           v5 = load2(p + 10), v6 = load2(p + 12), v7 = load2(p + 14), v8 = load2(p + 16);
  // Entry k of both matrices: p[k] and p[9 + k].
  const F2 m00 = __builtin_shufflevector(v0, v4, 0, 3), m01 = __builtin_shufflevector(v0, v5, 1, 2),
           m02 = __builtin_shufflevector(v1, v5, 0, 3), m10 = __builtin_shufflevector(v1, v6, 1, 2),
           m11 = __builtin_shufflevector(v2, v6, 0, 3), m12 = __builtin_shufflevector(v2, v7, 1, 2),
           m20 = __builtin_shufflevector(v3, v7, 0, 3), m21 = __builtin_shufflevector(v3, v8, 1, 2),
           m22 = __builtin_shufflevector(v4, v8, 0, 3);

  // check_rotation_unscaled: columns a, b, c.
  const F2 ax = m00, ay = m10, az = m20, bx = m01, by = m11, bz = m21, cx = m02, cy = m12, cz = m22;
  const F2 aa = ax * ax + ay * ay + az * az - 1.0, bb = bx * bx + by * by + bz * bz - 1.0,
           cc = cx * cx + cy * cy + cz * cz - 1.0;
  const F2 ab = ax * bx + ay * by + az * bz, ac = ax * cx + ay * cy + az * cz, bc = bx * cx + by * cy + bz * cz;
  const F2 error = sqrt2(aa * aa + bb * bb + cc * cc + 2.0 * (ab * ab + ac * ac + bc * bc));
  const F2 det = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
  // Accepted without the scaled check: the sums finite, det > 0, error within tolerance.
  if (!all(finite2(error + det) & (det > 0.0) & (error <= tolerance))) return false;

  // quaternion_from_matrix.
  const F2 t = m00 + (m11 + m22);  // Eigen's trace()
  const F2 d0 = m21 - m12, d1 = m02 - m20, d2 = m10 - m01;
  const F2 s0 = m01 + m10, s1 = m02 + m20, s2 = m12 + m21;
  const M2 W = (t >= m00) & (t >= m11) & (t >= m22);
  const M2 X = ~W & (m00 >= m11) & (m00 >= m22);
  const M2 Y = ~W & ~X & (m11 >= m22);
  const F2 pw = 1.0 + t, px = 1.0 + m00 - m11 - m22, py = 1.0 - m00 + m11 - m22, pz = 1.0 - m00 - m11 + m22;
  const F2 qw = choose2(W, pw, choose2(X, d0, choose2(Y, d1, d2)));
  const F2 qx = choose2(W, d0, choose2(X, px, choose2(Y, s0, s1)));
  const F2 qy = choose2(W, d1, choose2(X, s0, choose2(Y, py, s2)));
  const F2 qz = choose2(W, d2, choose2(X, s1, choose2(Y, s2, pz)));
  // normalize (the plain branch), then canonical (the sign of w; w = 0 is
  // the scalar code's).
  const F2 s = qw * qw + qx * qx + qy * qy + qz * qz;
  const F2 n = sqrt2(s);
  const F2 uw = qw / n;
  if (!all(in_range(s) & (uw != 0.0))) return false;
  const F2 sign = copysign2(splat(1.0), uw);
  store_quaternions({sign * uw + 0.0, sign * (qx / n) + 0.0, sign * (qy / n) + 0.0, sign * (qz / n) + 0.0}, q);
  return true;
}

// detail::euler_angles and detail::angles_from_permuted (euler.hpp) for
// quaternions i and i + 1, the sequence decoded once per batch; angles in
// radians. false, with nothing written, when either lane is off the common
// path (a degenerate or tiny pair (a, b) or (c, d), an atan2 for std::atan2).
struct Sequence {
  int i, j, k;
  bool symmetric, extrinsic;
  double sign;
};
Sequence decode(const EulerSequence& seq) {
  Sequence s;
  s.extrinsic = !seq.intrinsic;
  s.i = s.extrinsic ? seq.axes[0] : seq.axes[2];
  s.j = seq.axes[1];
  s.k = s.extrinsic ? seq.axes[2] : seq.axes[0];
  s.symmetric = s.i == s.k;
  if (s.symmetric) s.k = 3 - s.i - s.j;
  s.sign = (s.i - s.j) * (s.j - s.k) * (s.k - s.i) / 2;
  return s;
}

bool euler_pair(const Sequence& s, const double* p, double* o) {
  const Q2 q = load_quaternions(p);
  const F2 component[3] = {q.x, q.y, q.z};
  F2 a, b, c, d;
  if (s.symmetric) {
    a = q.w;
    b = component[s.i];
    c = component[s.j];
    d = component[s.k] * s.sign;
  } else {
    a = q.w - component[s.j];
    b = component[s.i] + component[s.k] * s.sign;
    c = component[s.j] + q.w;
    d = component[s.k] * s.sign - component[s.i];
  }
  // stable_norm's plain branch; in range, neither is 0 nor below 2^-500,
  // so the outer angles need no rescaling.
  const F2 scd = c * c + d * d, sab = a * a + b * b;
  M2 ok = in_range(scd) & in_range(sab);
  const F2 middle = 2.0 * atan2_2_call(sqrt2(scd), sqrt2(sab), ok);
  const F2 first = atan2_2_call(b * c - a * d, a * c + b * d, ok);
  F2 third = atan2_2_call(b * c + a * d, a * c - b * d, ok);
  if (!all(ok)) return false;
  F2 angle[3];
  if (!s.symmetric) third *= s.sign;
  angle[s.extrinsic ? 0 : 2] = first;
  angle[s.extrinsic ? 2 : 0] = third;
  angle[1] = s.symmetric ? middle : middle - 0.5 * detail::euler_pi;
  constexpr double pi = detail::euler_pi;
  for (F2& x : angle) x = select(x < -pi, x + 2.0 * pi, select(x > pi, x - 2.0 * pi, x)) + 0.0;  // euler_wrap
  store_vectors(angle[0], angle[1], angle[2], o);
  return true;
}

// rotation_vector_from_quaternion (rotation_vector.hpp) for quaternions i
// and i + 1. false, with nothing written, when either lane has w = 0, a zero
// or out-of-range vector part, or an atan2 for std::atan2.
bool rotation_vector_pair(const double* p, double* o) {
  const Q2 q = load_quaternions(p);
  M2 ok = q.w != 0.0;
  const F2 sign = copysign2(splat(1.0), q.w);  // canonical
  const F2 w = sign * q.w + 0.0, x = sign * q.x + 0.0, y = sign * q.y + 0.0, z = sign * q.z + 0.0;
  const F2 ss = x * x + y * y + z * z;
  ok &= in_range(ss);
  const F2 s = sqrt2(ss);
  const F2 k = 2.0 * atan2_2(s, w, ok) / s;
  if (!all(ok)) return false;
  store_vectors(k * x, k * y, k * z, o);
  return true;
}

// sincos (musl's, the C library of the scalar build: sin_cos in types.hpp)
// per lane for 0 <= x < 3 pi / 4: __sin and __cos directly below pi / 4,
// beyond it __rem_pio2's first reduction (x - pi/2 as y0 + y1, n = 1).
// ok is cleared in a lane outside that range, or near pi / 2 (high word
// 0x3ff921fb), where musl takes its medium reduction. Each musl test
// on the high word of a non-negative x is a comparison with the double of
// the next high word (written as hex floats).
inline void sin_cos_2(F2 x, F2& sin, F2& cos, M2& ok) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  constexpr double pio2_1 = 1.57079632673412561417e+00, pio2_1t = 6.07710050650619224932e-11;
  const M2 tiny = x < 0x1.6a09ep-27;  // high word < 0x3e46a09e: sin x = x, cos x = 1
  const M2 direct = x < 0x1.921fcp-1;  // high word <= 0x3fe921fb: |x| ~<= pi / 4
  ok &= (x >= 0.0) & (x < 0x1.2d97dp+1) & ~((x >= 0x1.921fbp+0) & (x < 0x1.921fcp+0));
  // __rem_pio2 for pi / 4 < x <= 3 pi / 4, n = 1.
  const F2 zr = x - pio2_1;
  const F2 r0 = zr - pio2_1t;
  const F2 r1 = (zr - r0) - pio2_1t;
  const F2 y0 = select(direct, x, r0), y1 = select(direct, splat(0.0), r1);
  // __sin(y0, y1, iy): iy = 0 when no reduction was needed.
  F2 z = y0 * y0, w = z * z;
  const F2 r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const F2 v = z * y0;
  const F2 s = select(direct, y0 + v * (S1 + z * r), y0 - ((z * (0.5 * y1 - v * r) - y1) - v * S1));
  // __cos(y0, y1).
  const F2 rc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const F2 hz = 0.5 * z;
  w = 1.0 - hz;
  const F2 c = w + (((1.0 - w) - hz) + (z * rc - y0 * y1));
  // n = 1: sin x = cos y, cos x = -sin y.
  sin = select(tiny, x, select(direct, s, c));
  cos = select(tiny, splat(1.0), select(direct, c, -s));
}

// quaternion_from_rotation_vector (rotation_vector.hpp) for vectors i and
// i + 1 at p (6 doubles), angles in radians. false, with nothing written,
// when either lane is not finite, 0 or out of stable_norm's plain range, has
// theta / 2 outside sin_cos_2's range, or gives w = 0.
bool exp_pair(const double* p, double* q) {
  const F2 a = load2(p), b = load2(p + 2), c = load2(p + 4);
  const F2 x = __builtin_shufflevector(a, b, 0, 3), y = __builtin_shufflevector(a, c, 1, 2),
           z = __builtin_shufflevector(b, c, 0, 3);
  const F2 ss = x * x + y * y + z * z;
  M2 ok = finite2(x) & finite2(y) & finite2(z) & in_range(ss);
  const F2 theta = sqrt2(ss);
  F2 sh, ch;
  sin_cos_2(0.5 * theta, sh, ch, ok);
  // detail::half_sinc(theta, sh).
  const F2 t2 = theta * theta;
  const F2 k = select(theta < 1e-4, 0.5 - t2 / 48.0 + t2 * t2 / 3840.0, sh / theta);
  ok &= ch != 0.0;
  if (!all(ok)) return false;
  const F2 sign = copysign2(splat(1.0), ch);  // canonical
  store_quaternions({sign * ch + 0.0, sign * (k * x) + 0.0, sign * (k * y) + 0.0, sign * (k * z) + 0.0}, q);
  return true;
}

// slerp (interpolation.cpp) for elements i and i + 1: q0 = a, q1 = b, t.
// false, with nothing written, when either lane has a non-finite t, q0 = +-q1
// (a zero difference or sum), a zero p, an angle f W outside sin_cos_2's
// range (t < 0: extrapolation), an atan2 for std::atan2, or w = 0 at the end.
bool slerp_pair(const Q2& q0, const Q2& q1, F2 t, double* out) {
  M2 ok = finite2(t);
  const F2 dot = q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z;
  // choose(dot < 0, -1, 1) is exactly -1 or 1, as the select is.
  const F2 s = select(dot < 0.0, splat(-1.0), splat(1.0));
  const Q2 b{s * q1.w, s * q1.x, s * q1.y, s * q1.z};
  const F2 dw = b.w - q0.w, dx = b.x - q0.x, dy = b.y - q0.y, dz = b.z - q0.z;
  const F2 sw = b.w + q0.w, sx = b.x + q0.x, sy = b.y + q0.y, sz = b.z + q0.z;
  const F2 difference = dw * dw + dx * dx + dy * dy + dz * dz, sum = sw * sw + sx * sx + sy * sy + sz * sz;
  ok &= in_range(difference) & in_range(sum);  // stable_norm's plain branch
  const F2 omega = 2.0 * atan2_2(sqrt2(difference), sqrt2(sum), ok);
  const M2 back = t > 0.5;
  const Q2 u{select(back, b.w, q0.w), select(back, b.x, q0.x), select(back, b.y, q0.y), select(back, b.z, q0.z)};
  const Q2 v{select(back, q0.w, b.w), select(back, q0.x, b.x), select(back, q0.y, b.y), select(back, q0.z, b.z)};
  const F2 f = select(back, 1.0 - t, t);
  const F2 c = s * dot;
  const Q2 p{v.w - c * u.w, v.x - c * u.x, v.y - c * u.y, v.z - c * u.z};
  const F2 pp = p.w * p.w + p.x * p.x + p.y * p.y + p.z * p.z;
  ok &= in_range(pp);  // np > 0
  const F2 np = sqrt2(pp);
  const F2 angle = f * omega;
  F2 sf, cf;
  sin_cos_2(angle, sf, cf, ok);
  const F2 k = sf / np;
  // normalize (the plain branch), then canonical.
  const Q2 r{cf * u.w + k * p.w, cf * u.x + k * p.x, cf * u.y + k * p.y, cf * u.z + k * p.z};
  const F2 rr = r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z;
  const F2 n = sqrt2(rr);
  const F2 uw = r.w / n;
  ok &= in_range(rr) & (uw != 0.0);
  if (!all(ok)) return false;
  const F2 sign = copysign2(splat(1.0), uw);
  store_quaternions({sign * uw + 0.0, sign * (r.x / n) + 0.0, sign * (r.y / n) + 0.0, sign * (r.z / n) + 0.0}, out);
  return true;
}

// Quaternions i and i + 1 of an operand with stride 4, or the one of stride 0 twice.
inline Q2 load_operand(const double* p, std::size_t stride, std::size_t i) {
  if (stride == 0) return {splat(p[0]), splat(p[1]), splat(p[2]), splat(p[3])};
  return load_quaternions(p + 4 * i);
}

// Angles computed in radians into `scale`, as batch.cpp's to_units.
void to_units(double* out, std::size_t count, double scale) {
  if (scale == radian) return;
  for (std::size_t i = 0; i < count; ++i) out[i] = angle_in_unit(out[i], scale);
}
}  // namespace

BatchResult from_matrices(const double* in, std::size_t n, double tolerance, double* q) {
  std::size_t i = 0;
  for (; i < n; i += 2) {
    if (i + 2 <= n && quaternion_pair(in + 9 * i, tolerance, q + 4 * i)) continue;
    const std::size_t count = i + 2 <= n ? 2 : 1;
    BatchResult r = rotcalc::from_matrices(in + 9 * i, count, tolerance, false, q + 4 * i, nullptr);
    if (r.status != Status::ok) {
      r.index += i;
      return r;
    }
  }
  return {};
}

BatchResult from_rotation_vectors(const double* in, std::size_t n, double* q) {
  for (std::size_t i = 0; i < n; i += 2) {
    if (i + 2 <= n && exp_pair(in + 3 * i, q + 4 * i)) continue;
    BatchResult r = rotcalc::from_rotation_vectors(in + 3 * i, i + 2 <= n ? 2 : 1, radian, q + 4 * i);
    if (r.status != Status::ok) {
      r.index += i;
      return r;
    }
  }
  return {};
}

BatchResult slerp(const double* a, std::size_t a_stride, const double* b, std::size_t b_stride,
                  const double* t, std::size_t t_stride, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; i += 2) {
    if (i + 2 <= n &&
        slerp_pair(load_operand(a, a_stride, i), load_operand(b, b_stride, i),
                   t_stride == 0 ? splat(t[0]) : F2{t[i], t[i + 1]}, out + 4 * i))
      continue;
    BatchResult r = rotcalc::slerp(a + a_stride * i, a_stride, b + b_stride * i, b_stride, t + t_stride * i,
                                   t_stride, i + 2 <= n ? 2 : 1, out + 4 * i);
    if (r.status != Status::ok) {
      r.index += i;
      return r;
    }
  }
  return {};
}

void to_euler(const EulerSequence& seq, const double* q, std::size_t n, double scale, double* out) {
  const Sequence s = decode(seq);
  for (std::size_t i = 0; i < n; i += 2) {
    if (i + 2 <= n && euler_pair(s, q + 4 * i, out + 3 * i)) continue;
    rotcalc::to_euler(seq, q + 4 * i, i + 2 <= n ? 2 : 1, radian, out + 3 * i, nullptr);
  }
  to_units(out, 3 * n, scale);
}

void to_rotation_vectors(const double* q, std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; i += 2) {
    if (i + 2 <= n && rotation_vector_pair(q + 4 * i, out + 3 * i)) continue;
    rotcalc::to_rotation_vectors(q + 4 * i, i + 2 <= n ? 2 : 1, radian, out + 3 * i);
  }
  to_units(out, 3 * n, scale);
}

}  // namespace rotcalc::simd

#endif
