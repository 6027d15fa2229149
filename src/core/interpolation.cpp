#include "core/interpolation.hpp"

#include <cmath>

#include "core/quaternion.hpp"
#include "core/rotation_vector.hpp"

namespace rotcalc {

namespace {
// sin(x)/x: the Taylor series 1 - x^2/6 + x^4/120 below |x| = 1e-4, whose
// next term x^6/5040 is < 2e-28, i.e. far below an ulp of 1; sin(x)/x above.
double sinc(double x) {
  if (std::abs(x) < 1e-4) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
  }
  return std::sin(x) / x;
}
}  // namespace

Status power(const Quaternion& q, double t, Quaternion& out) {
  if (!std::isfinite(t)) return Status::non_finite;
  const Vector3 e = rotation_vector_from_quaternion(q);
  return quaternion_from_rotation_vector(t * e, out);  // non_finite if t |e| overflows
}

Status slerp(const Quaternion& q0, const Quaternion& q1, double t, Quaternion& out) {
  if (!std::isfinite(t)) return Status::non_finite;
  const double dot = q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z;
  const double s = dot < 0.0 ? -1.0 : 1.0;
  const Quaternion b{s * q1.w, s * q1.x, s * q1.y, s * q1.z};
  const double omega =
      2.0 * std::atan2(stable_norm(b.w - q0.w, b.x - q0.x, b.y - q0.y, b.z - q0.z),
                       stable_norm(b.w + q0.w, b.x + q0.x, b.y + q0.y, b.z + q0.z));
  // sin(k W) / sin(W) = k sinc(k W) / sinc(W); sinc(W) >= 2/pi for W <= pi/2.
  const double d = sinc(omega);
  const double k0 = (1.0 - t) * sinc((1.0 - t) * omega) / d;
  const double k1 = t * sinc(t * omega) / d;
  Quaternion unit;
  const Status st = normalize(
      {k0 * q0.w + k1 * b.w, k0 * q0.x + k1 * b.x, k0 * q0.y + k1 * b.y, k0 * q0.z + k1 * b.z},
      unit);
  if (st != Status::ok) return st;  // only for |t| so large the weights overflow
  out = canonical(unit);
  return Status::ok;
}

}  // namespace rotcalc
