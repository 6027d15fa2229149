// Unit quaternions: the core's working representation of a rotation.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/types.hpp"

namespace rotcalc {

// Euclidean length of (a, b[, c[, d]]) without overflow or underflow: when
// the sum of squares would leave [2^-1000, 2^1000], the components are first
// scaled by an exact power of two (needed for axes like 1e-200 * v); in range
// it is one sqrt of the sum.
inline double stable_norm(double a, double b);
inline double stable_norm(double a, double b, double c);
inline double stable_norm(double a, double b, double c, double d);

// q / |q|. Status::zero_norm for q = 0, Status::non_finite for NaN or inf.
inline Status normalize(const Quaternion& q, Quaternion& out);

// v / |v| for any finite non-zero v, from 5e-324 to DBL_MAX per component:
// v is first scaled by an exact power of two, so neither |v| (which
// overflows for (1.3e308, 1.3e308, 0)) nor its square (which underflows
// for subnormal components) is ever formed out of range.
// Status::zero_norm for v = 0, Status::non_finite for NaN or inf.
inline Status normalize(const Vector3& v, Vector3& out);

// One of +-q (they name the same rotation): w > 0, or w == 0 and the first
// non-zero of x, y, z positive. Negative zeros become +0.
inline Quaternion canonical(const Quaternion& q);

// The chapter's two special cases (eqs. 1.32, 1.41), decided with room for
// the rounding of the input: a rotation typed as "pi" or "2 pi" in radians
// reaches the core as the double nearest them, which leaves w = 6.1e-17 for
// a half turn and theta = 2.4e-16 for a full one. Within special_case_band
// (4 eps = 8.9e-16) of the exact case, the special case holds:
// a half turn when |w| <= special_case_band (theta within 1.8e-15 of pi), the
// identity when |u| <= special_case_band / 2 (theta <= 8.9e-16). q is unit.
constexpr double special_case_band = 0x1p-50;
inline bool is_half_turn(const Quaternion& q) { return std::abs(q.w) <= special_case_band; }
inline bool is_identity(const Quaternion& q);

// Hamilton product: the rotation of b followed by the rotation of a.
inline Quaternion multiply(const Quaternion& a, const Quaternion& b);
inline Quaternion conjugate(const Quaternion& q);  // the inverse of a unit q
// a^-1 b for unit a, the rotation that turns a into b in a's frame, with its
// terms paired (w_a u_b - w_b u_a, then u_a x u_b) so that equal a and b give
// exactly the identity: multiply(conjugate(a), a) leaves ~1e-17 of round-off.
inline Quaternion between(const Quaternion& a, const Quaternion& b);

// R(q) * v without forming R: v + 2w (u x v) + 2 u x (u x v), u = (x, y, z).
// The intermediate terms reach 2 |v|, so for |v| above ~DBL_MAX / 4 they can
// overflow when the result fits ([1e308, 0, 0] turned half about z): a
// non-finite result of a finite v is recomputed on v / 8 (exact) and scaled
// back, so only a result that does not fit is infinite.
inline Vector3 rotate(const Quaternion& q, const Vector3& v);

// Rotation angle of a^-1 b in [0, pi]. With the sign of b aligned to a, the
// 4D angle alpha between them is 2 atan2(|a - b|, |a + b|) and the rotation
// angle is 2 alpha; this keeps full relative precision for tiny angles,
// where acos(|a . b|) would return 0.
double angle_between(const Quaternion& a, const Quaternion& b);

// R = ((w^2 - |u|^2) I + 2 u u^T + 2 w [u]x) / |q|^2, written per entry as
// ((w^2 + x^2) - (y^2 + z^2)) / |q|^2 etc.: exact at the identity and at the
// half turns about the axes, and R(q / |q|) for a q that is unit only to
// the last ulp.
inline Matrix3 matrix_from_quaternion(const Quaternion& q);

// Shepperd's method: take the largest of (trace, R00, R11, R22) as the pivot,
// so the pivot's 4 c^2 is a number >= 1 and the other three are well
// conditioned everywhere, near theta = pi included; then normalise.
// The result is canonical. R must be finite (checked by the caller).
inline Quaternion quaternion_from_matrix(const Matrix3& R);

// The small per-element functions are defined here, inline: the flat
// kernels (core/batch.cpp) call them once per element, and as real calls
// passing structs through memory they measured 6x slower (applying a
// quaternion to a vector: 12.5 vs 2.1 ns natively).

// A sum of squares in [2^-1000, 2^1000] is formed without overflow and
// without losing anything that matters (a component too small to square is
// below 2^-74 of the sum): then one square root. Outside that range (tiny,
// huge, zero, inf, NaN) scale by the largest magnitude first.
constexpr double squares_min = 0x1p-1000, squares_max = 0x1p+1000;

namespace detail {
// A power of two that brings a magnitude m into range: scaling by it is
// exact, where dividing by m itself would round every component once more
// (the accuracy report's log near pi lost 1.5 eps to that).
inline double safe_scale(double m) { return m > 0x1p+500 ? 0x1p-600 : m < 0x1p-500 ? 0x1p+600 : 1.0; }
}  // namespace detail

inline double stable_norm(double a, double b) {
  const double s = a * a + b * b;
  if (s >= squares_min && s <= squares_max) return std::sqrt(s);
  return std::hypot(a, b);
}

inline double stable_norm(double a, double b, double c) {
  const double s = a * a + b * b + c * c;
  if (s >= squares_min && s <= squares_max) return std::sqrt(s);
  const double m = std::max({std::abs(a), std::abs(b), std::abs(c)});
  if (m == 0.0 || !std::isfinite(m)) return m;
  const double k = detail::safe_scale(m);
  a *= k;
  b *= k;
  c *= k;
  return std::sqrt(a * a + b * b + c * c) / k;
}

inline double stable_norm(double a, double b, double c, double d) {
  const double s = a * a + b * b + c * c + d * d;
  if (s >= squares_min && s <= squares_max) return std::sqrt(s);
  const double m = std::max({std::abs(a), std::abs(b), std::abs(c), std::abs(d)});
  if (m == 0.0 || !std::isfinite(m)) return m;
  const double k = detail::safe_scale(m);
  a *= k;
  b *= k;
  c *= k;
  d *= k;
  return std::sqrt(a * a + b * b + c * c + d * d) / k;
}

inline Status normalize(const Quaternion& q, Quaternion& out) {
  const double s = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (s >= squares_min && s <= squares_max) {  // finite, non-zero, no over/underflow
    // One rounding per component; the error of n only scales all four alike.
    const double n = std::sqrt(s);
    out = {q.w / n, q.x / n, q.y / n, q.z / n};
    return Status::ok;
  }
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
    return Status::non_finite;
  const double m = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  if (m == 0.0) return Status::zero_norm;
  const double k = detail::safe_scale(m);  // exact
  const Quaternion u{q.w * k, q.x * k, q.y * k, q.z * k};
  const double n = std::sqrt(u.w * u.w + u.x * u.x + u.y * u.y + u.z * u.z);
  out = {u.w / n, u.x / n, u.y / n, u.z / n};
  return Status::ok;
}

inline Status normalize(const Vector3& v, Vector3& out) {
  if (!v.allFinite()) return Status::non_finite;
  const double m = v.cwiseAbs().maxCoeff();
  if (m == 0.0) return Status::zero_norm;
  // After scaling the largest component is in [2^-500, 2^500] (the
  // smallest subnormal, 2^-1074, becomes 2^-474), so the sum of squares is
  // in [2^-1000, 3 * 2^1000]: no overflow, and a component that underflows
  // when squared is below 2^-500 of the largest, far beneath an ulp.
  const Vector3 u = v * detail::safe_scale(m);
  out = u / std::sqrt(u.squaredNorm());
  return Status::ok;
}

inline Quaternion canonical(const Quaternion& q) {
  // The sign of w decides, without a branch (random rotations have either
  // sign; a copysign, since V8 turns a select into a branch); only w == 0
  // looks further, at x, then y, then z.
  double s = std::copysign(1.0, q.w);
  if (q.w == 0.0) s = (q.x < 0.0 || (q.x == 0.0 && (q.y < 0.0 || (q.y == 0.0 && q.z < 0.0)))) ? -1.0 : 1.0;
  // Adding +0.0 turns -0.0 into +0.0 and leaves every other value unchanged.
  return {s * q.w + 0.0, s * q.x + 0.0, s * q.y + 0.0, s * q.z + 0.0};
}

inline bool is_identity(const Quaternion& q) {
  return stable_norm(q.x, q.y, q.z) <= 0.5 * special_case_band;
}

inline Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

inline Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

inline Quaternion between(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w + (a.x * b.x + a.y * b.y + a.z * b.z),
          (a.w * b.x - b.w * a.x) - (a.y * b.z - a.z * b.y),
          (a.w * b.y - b.w * a.y) - (a.z * b.x - a.x * b.z),
          (a.w * b.z - b.w * a.z) - (a.x * b.y - a.y * b.x)};
}

namespace detail {
inline Vector3 rotate_unscaled(const Quaternion& q, const Vector3& v) {
  const Vector3 u(q.x, q.y, q.z);
  const Vector3 t = 2.0 * u.cross(v);
  return v + q.w * t + u.cross(t);
}
// Out of line: reached only for |v| near DBL_MAX (or a NaN/inf, which stays).
Vector3 rotate_scaled(const Quaternion& q, const Vector3& v);
}  // namespace detail

inline Vector3 rotate(const Quaternion& q, const Vector3& v) {
  const Vector3 r = detail::rotate_unscaled(q, v);
  // x - x is 0 for a finite x and NaN otherwise: one test for all three.
  if ((r.x() - r.x()) + (r.y() - r.y()) + (r.z() - r.z()) == 0.0) return r;
  return detail::rotate_scaled(q, v);
}

inline Matrix3 matrix_from_quaternion(const Quaternion& q) {
  const double ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  // Homogeneous in q: every entry is scaled by the same 1 / |q|^2, so the
  // matrix is R(q / |q|) whatever the last-ulp norm error of q. The form
  // 1 - 2(y^2 + z^2) assumes |q| = 1 exactly and turns a norm error of an
  // ulp into up to 2 eps on the diagonal (accuracy report: 5 eps -> 1.7 eps).
  // One division, r = 1 / |q|^2, and nine products: a division per entry
  // is nine f64x2 divisions per pair of matrices in the batch kernel, which
  // took a tenth of its time in WASM memory. r adds half an ulp to each entry (accuracy report:
  // q -> R stays within its 4 eps); 2 r is exact, so the off-diagonal
  // entries are u (2 r) as 2 u r would be. The quarter turns of equal
  // components stay exact: (sqrt(1/2), 0, 0, sqrt(1/2)) gives wz (2 r) =
  // (1/2 + 2^-53)(2 - 2^-51), rounded to 1.
  const double n2 = (ww + xx) + (yy + zz);
  const double r = 1.0 / n2, s = 2.0 * r;
  Matrix3 R;
  R << ((ww + xx) - (yy + zz)) * r, (xy - wz) * s, (xz + wy) * s,  //
      (xy + wz) * s, ((ww + yy) - (xx + zz)) * r, (yz - wx) * s,   //
      (xz - wy) * s, (yz + wx) * s, ((ww + zz) - (xx + yy)) * r;
  return R.array() + 0.0;  // -0.0 -> +0.0, so printed matrices show no "-0"
}

ROTCALC_PER_ELEMENT Quaternion quaternion_from_matrix(const Matrix3& R) {
  // Shepperd's four candidates, each scaled by 4 c (c its pivot component,
  // so that the pivot entry is 4 c^2 = 1 + the pivot's combination of the
  // diagonal, and the others are sums and differences of off-diagonal
  // pairs): the normalisation below removes the common factor, so no square
  // root and no division is needed before it, and two fewer roundings.
  const double t = R.trace();
  const double d0 = R(2, 1) - R(1, 2), d1 = R(0, 2) - R(2, 0), d2 = R(1, 0) - R(0, 1);
  const double s0 = R(0, 1) + R(1, 0), s1 = R(0, 2) + R(2, 0), s2 = R(1, 2) + R(2, 1);
  // The pivot is the largest of (trace, R00, R11, R22), as in Shepperd;
  // chosen without branches (see choose in core/types.hpp): for random
  // rotations each is taken about a quarter of the time.
  const int W = int(t >= R(0, 0)) & int(t >= R(1, 1)) & int(t >= R(2, 2));
  const int X = (1 - W) & int(R(0, 0) >= R(1, 1)) & int(R(0, 0) >= R(2, 2));
  const int Y = (1 - W) & (1 - X) & int(R(1, 1) >= R(2, 2));
  const double pw = 1.0 + t, px = 1.0 + R(0, 0) - R(1, 1) - R(2, 2),
               py = 1.0 - R(0, 0) + R(1, 1) - R(2, 2), pz = 1.0 - R(0, 0) - R(1, 1) + R(2, 2);
  const Quaternion q{choose(W, pw, choose(X, d0, choose(Y, d1, d2))),
                     choose(W, d0, choose(X, px, choose(Y, s0, s1))),
                     choose(W, d1, choose(X, s0, choose(Y, py, s2))),
                     choose(W, d2, choose(X, s1, choose(Y, s2, pz)))};
  Quaternion unit;
  normalize(q, unit);  // the pivot entry is >= 1 for any finite R near SO(3), so q != 0
  return canonical(unit);
}

}  // namespace rotcalc
