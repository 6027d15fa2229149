// The independent reference of the accuracy report: rotations written out in
// __float128 (113-bit significand, libquadmath) straight from their textbook
// definitions. Nothing here calls rotcalc; the double routines under test are
// compared against these values, so their error is measured to about 1e-17
// of an eps.
#pragma once

#include <quadmath.h>

#include <array>
#include <cmath>

namespace accuracy {

using quad = __float128;
constexpr double eps = 2.220446049250313e-16;
// pi to 113 bits (strtoflt128 rounds correctly; the Q literal suffix needs GNU mode).
inline const quad pi_q = strtoflt128("3.14159265358979323846264338327950288419716939937510", nullptr);

inline quad qabs(quad x) { return x < 0 ? -x : x; }

// Quaternion [w, x, y, z]; the rotation it names is R(q / |q|).
struct Quat {
  quad w = 1, x = 0, y = 0, z = 0;
};
using Vec = std::array<quad, 3>;
using Mat = std::array<quad, 9>;  // row-major

inline Quat multiply(const Quat& a, const Quat& b) {  // Hamilton product
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

inline quad norm(const Vec& v) { return sqrtq(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

inline Vec unit(const Vec& v) {
  const quad n = norm(v);
  return {v[0] / n, v[1] / n, v[2] / n};
}

// [cos(theta/2), sin(theta/2) v] for a unit v. theta = pi gives w = 0
// exactly (cosq(pi_q / 2) is 4e-35, not 0), so exact half turns stay exact.
inline Quat from_angle_axis(quad theta, const Vec& v) {
  const quad c = theta == pi_q ? quad(0) : cosq(theta / 2);
  const quad s = theta == pi_q ? quad(1) : sinq(theta / 2);
  return {c, s * v[0], s * v[1], s * v[2]};
}

// R(q) for a unit q, each entry from its quadratic form.
inline Mat matrix(const Quat& q) {
  const quad w = q.w, x = q.x, y = q.y, z = q.z;
  return {w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
          2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
          2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z};
}

inline Mat multiply(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}

// Rodrigues' formula (chapter eq. 1.28) in quad: used only to cross-check
// the quaternion reference above.
inline Mat rodrigues(quad theta, const Vec& v) {
  const quad c = cosq(theta), s = sinq(theta), k = 1 - c;
  return {c + k * v[0] * v[0],        k * v[0] * v[1] - s * v[2], k * v[0] * v[2] + s * v[1],
          k * v[1] * v[0] + s * v[2], c + k * v[1] * v[1],        k * v[1] * v[2] - s * v[0],
          k * v[2] * v[0] - s * v[1], k * v[2] * v[1] + s * v[0], c + k * v[2] * v[2]};
}

// The textbook elementary rotations.
inline Mat elementary_matrix(int axis, quad a) {
  const quad c = cosq(a), s = sinq(a);
  if (axis == 0) return {1, 0, 0, 0, c, -s, 0, s, c};
  if (axis == 1) return {c, 0, s, 0, 1, 0, -s, 0, c};
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}
inline Quat elementary_quat(int axis, quad a) {
  Quat q{cosq(a / 2), 0, 0, 0};
  const quad s = sinq(a / 2);
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
  return q;
}

// sin and cos of half an angle.
struct Half {
  quad s = 0, c = 1;
};
inline Half half(double angle) {
  Half h;
  sincosq(quad(angle) / 2, &h.s, &h.c);
  return h;
}
// Half(to) from Half(from) when to - from is small (an output angle a few
// ulps from its input): the angle-addition formula with the Taylor series
// of the small half difference d, whose first omitted terms are below
// d^9 / 9! < 3e-33 for |d| < 1e-3. Otherwise sincosq directly.
inline Half half_near(const Half& base, double from, double to) {
  const quad d = (quad(to) - quad(from)) / 2;
  if (!(qabs(d) < quad(1e-3))) return half(to);
  const quad d2 = d * d;
  const quad sd = d * (1 - d2 / 6 * (1 - d2 / 20 * (1 - d2 / 42)));
  const quad cd = 1 - d2 / 2 * (1 - d2 / 12 * (1 - d2 / 30 * (1 - d2 / 56)));
  return {base.s * cd + base.c * sd, base.c * cd - base.s * sd};
}

// Euler angles (a, b, c) about axes[0..2]: intrinsic R = A B C, extrinsic
// R = C B A (the convention rotcalc documents in euler.hpp).
inline Quat from_euler(const int axes[3], bool intrinsic, const Half h[3]) {
  Quat q[3];
  for (int k = 0; k < 3; ++k) {
    q[k] = {h[k].c, 0, 0, 0};
    (axes[k] == 0 ? q[k].x : axes[k] == 1 ? q[k].y : q[k].z) = h[k].s;
  }
  return intrinsic ? multiply(multiply(q[0], q[1]), q[2]) : multiply(multiply(q[2], q[1]), q[0]);
}
inline Quat from_euler(const int axes[3], bool intrinsic, const double angles[3]) {
  const Half h[3] = {half(angles[0]), half(angles[1]), half(angles[2])};
  return from_euler(axes, intrinsic, h);
}
inline Mat euler_matrix(const int axes[3], bool intrinsic, const double angles[3]) {
  const Mat a = elementary_matrix(axes[0], angles[0]);
  const Mat b = elementary_matrix(axes[1], angles[1]);
  const Mat c = elementary_matrix(axes[2], angles[2]);
  return intrinsic ? multiply(multiply(a, b), c) : multiply(multiply(c, b), a);
}

// The angle of R(ref)^T R(q) in radians, for any non-zero q (the measure is
// scale-free: p = conj(ref) q has |p| = |ref| |q|). The products are done in
// quad, so only the final atan2 is double, which is exact to an ulp of the
// (tiny) error itself.
inline double rotation_error(const Quat& ref, const Quat& q) {
  const Quat c{ref.w, -ref.x, -ref.y, -ref.z};
  const Quat p = multiply(c, q);
  const double v = std::sqrt(static_cast<double>(p.x * p.x + p.y * p.y + p.z * p.z));
  return 2.0 * std::atan2(v, std::abs(static_cast<double>(p.w)));
}

inline Quat quat(const double* p) { return {p[0], p[1], p[2], p[3]}; }

// The orthogonal polar factor of M (the SVD Procrustes solution U V^T for
// det M > 0) by Newton's iteration X <- (X + X^-T) / 2 in quad, which
// converges quadratically from any non-singular M.
inline Mat polar(const double* m) {
  Mat x;
  for (int i = 0; i < 9; ++i) x[i] = m[i];
  for (int it = 0; it < 100; ++it) {
    // X^-T = cofactor(X) / det X.
    Mat cof = {x[4] * x[8] - x[5] * x[7], x[5] * x[6] - x[3] * x[8], x[3] * x[7] - x[4] * x[6],
               x[2] * x[7] - x[1] * x[8], x[0] * x[8] - x[2] * x[6], x[1] * x[6] - x[0] * x[7],
               x[1] * x[5] - x[2] * x[4], x[2] * x[3] - x[0] * x[5], x[0] * x[4] - x[1] * x[3]};
    const quad det = x[0] * cof[0] + x[1] * cof[1] + x[2] * cof[2];
    quad change = 0;
    for (int i = 0; i < 9; ++i) {
      const quad next = (x[i] + cof[i] / det) / 2;
      change += (next - x[i]) * (next - x[i]);
      x[i] = next;
    }
    if (change < quad(1e-64)) break;
  }
  return x;
}

}  // namespace accuracy
