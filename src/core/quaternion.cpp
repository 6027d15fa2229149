#include "core/quaternion.hpp"

#include <algorithm>
#include <cmath>

namespace rotcalc {

namespace {
// A power of two that brings m into [2^-100, 2^424]: scaling by it is exact.
// Only magnitudes whose squares could overflow or underflow are scaled;
// dividing by m itself would round every component (the accuracy report's
// log near pi lost 1.5 eps to that).
double safe_scale(double m) { return m > 0x1p+500 ? 0x1p-600 : m < 0x1p-500 ? 0x1p+600 : 1.0; }
}  // namespace

double stable_norm(double a, double b, double c) {
  const double m = std::max({std::abs(a), std::abs(b), std::abs(c)});
  if (m == 0.0 || !std::isfinite(m)) return m;
  const double k = safe_scale(m);
  a *= k;
  b *= k;
  c *= k;
  return std::sqrt(a * a + b * b + c * c) / k;
}

double stable_norm(double a, double b, double c, double d) {
  const double m = std::max({std::abs(a), std::abs(b), std::abs(c), std::abs(d)});
  if (m == 0.0 || !std::isfinite(m)) return m;
  const double k = safe_scale(m);
  a *= k;
  b *= k;
  c *= k;
  d *= k;
  return std::sqrt(a * a + b * b + c * c + d * d) / k;
}

Status normalize(const Quaternion& q, Quaternion& out) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
    return Status::non_finite;
  const double m = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  if (m == 0.0) return Status::zero_norm;
  // Exact scaling, only where needed: dividing by m itself rounds every
  // component once more, up to an ulp of rotation error (accuracy report).
  const double k = safe_scale(m);
  const Quaternion s{q.w * k, q.x * k, q.y * k, q.z * k};
  // One rounding per component; the error of n only scales all four alike.
  const double n = std::sqrt(s.w * s.w + s.x * s.x + s.y * s.y + s.z * s.z);
  out = {s.w / n, s.x / n, s.y / n, s.z / n};
  return Status::ok;
}

Quaternion canonical(const Quaternion& q) {
  const bool flip =
      q.w < 0.0 ||
      (q.w == 0.0 && (q.x < 0.0 || (q.x == 0.0 && (q.y < 0.0 || (q.y == 0.0 && q.z < 0.0)))));
  const double s = flip ? -1.0 : 1.0;
  // Adding +0.0 turns -0.0 into +0.0 and leaves every other value unchanged.
  return {s * q.w + 0.0, s * q.x + 0.0, s * q.y + 0.0, s * q.z + 0.0};
}

Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

Vector3 rotate(const Quaternion& q, const Vector3& v) {
  const Vector3 u(q.x, q.y, q.z);
  const Vector3 t = 2.0 * u.cross(v);
  return v + q.w * t + u.cross(t);
}

double angle_between(const Quaternion& a, const Quaternion& b) {
  const double dot = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  const double s = dot < 0.0 ? -1.0 : 1.0;
  const double dw = a.w - s * b.w, dx = a.x - s * b.x, dy = a.y - s * b.y, dz = a.z - s * b.z;
  const double pw = a.w + s * b.w, px = a.x + s * b.x, py = a.y + s * b.y, pz = a.z + s * b.z;
  return 4.0 * std::atan2(stable_norm(dw, dx, dy, dz), stable_norm(pw, px, py, pz));
}

Matrix3 matrix_from_quaternion(const Quaternion& q) {
  const double ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  // Homogeneous in q: every entry is divided by the same |q|^2, so the
  // matrix is R(q / |q|) whatever the last-ulp norm error of q, and
  // quaternion_from_matrix recovers q's rotation from it. The form
  // 1 - 2(y^2 + z^2) assumes |q| = 1 exactly and turns a norm error of an
  // ulp into up to 2 eps on the diagonal (accuracy report: 5 eps -> 1.7 eps).
  // One reciprocal: its rounding, too, scales all entries alike.
  const double inv = 1.0 / ((ww + xx) + (yy + zz)), two = 2.0 * inv;
  Matrix3 R;
  R << ((ww + xx) - (yy + zz)) * inv, (xy - wz) * two, (xz + wy) * two,  //
      (xy + wz) * two, ((ww + yy) - (xx + zz)) * inv, (yz - wx) * two,   //
      (xz - wy) * two, (yz + wx) * two, ((ww + zz) - (xx + yy)) * inv;
  return R.array() + 0.0;  // -0.0 -> +0.0, so printed matrices show no "-0"
}

Quaternion quaternion_from_matrix(const Matrix3& R) {
  const double t = R.trace();
  Quaternion q;
  // Each branch: 4 c^2 = 1 + (the pivot's combination of diagonal entries),
  // then the other three from the sums and differences of off-diagonal pairs.
  if (t >= R(0, 0) && t >= R(1, 1) && t >= R(2, 2)) {
    const double s = std::sqrt(1.0 + t), f = 0.5 / s;
    q = {0.5 * s, (R(2, 1) - R(1, 2)) * f, (R(0, 2) - R(2, 0)) * f, (R(1, 0) - R(0, 1)) * f};
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const double s = std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2)), f = 0.5 / s;
    q = {(R(2, 1) - R(1, 2)) * f, 0.5 * s, (R(0, 1) + R(1, 0)) * f, (R(0, 2) + R(2, 0)) * f};
  } else if (R(1, 1) >= R(2, 2)) {
    const double s = std::sqrt(1.0 - R(0, 0) + R(1, 1) - R(2, 2)), f = 0.5 / s;
    q = {(R(0, 2) - R(2, 0)) * f, (R(0, 1) + R(1, 0)) * f, 0.5 * s, (R(1, 2) + R(2, 1)) * f};
  } else {
    const double s = std::sqrt(1.0 - R(0, 0) - R(1, 1) + R(2, 2)), f = 0.5 / s;
    q = {(R(1, 0) - R(0, 1)) * f, (R(0, 2) + R(2, 0)) * f, (R(1, 2) + R(2, 1)) * f, 0.5 * s};
  }
  Quaternion unit;
  normalize(q, unit);  // s >= 1/2 for any finite R near SO(3), so q != 0
  return canonical(unit);
}

}  // namespace rotcalc
