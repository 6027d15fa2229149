#include "core/interpolation.hpp"

#include <cmath>

#include "core/atan2.hpp"
#include "core/quaternion.hpp"
#include "core/rotation_vector.hpp"

namespace rotcalc {

Status power(const Quaternion& q, double t, Quaternion& out) {
  if (!std::isfinite(t)) return Status::non_finite;
  const Vector3 e = rotation_vector_from_quaternion(q);
  return quaternion_from_rotation_vector(t * e, out);  // non_finite if t |e| overflows
}

Status slerp(const Quaternion& q0, const Quaternion& q1, double t, Quaternion& out) {
  if (!std::isfinite(t)) return Status::non_finite;
  const double dot = q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z;
  const double s = choose(dot < 0.0, -1.0, 1.0);
  const Quaternion b{s * q1.w, s * q1.x, s * q1.y, s * q1.z};
  const double omega =
      2.0 * fast_atan2(stable_norm(b.w - q0.w, b.x - q0.x, b.y - q0.y, b.z - q0.z),
                       stable_norm(b.w + q0.w, b.x + q0.x, b.y + q0.y, b.z + q0.z));
  // From the nearer end: u = q0 at the fraction f = t, or u = b at
  // f = 1 - t (then v is the other end), so that t = 0 gives q0 and t = 1
  // gives b up to the rounding of the normalisation. p: the part of v
  // orthogonal to u, |p| = sin W; its error is absolute (~eps) and it is
  // multiplied by sin(f W) / |p| ~ f, so close inputs still interpolate, to
  // ~eps, with no "return the start" guard.
  const bool back = t > 0.5;
  const Quaternion u = back ? b : q0, v = back ? q0 : b;
  const double f = back ? 1.0 - t : t;
  const double c = s * dot;  // u . v >= 0
  const Quaternion p{v.w - c * u.w, v.x - c * u.x, v.y - c * u.y, v.z - c * u.z};
  const double np = stable_norm(p.w, p.x, p.y, p.z);
  const double angle = f * omega;
  if (!std::isfinite(angle)) return Status::non_finite;  // |t| so large that t W overflows
  double sf, cf;
  sin_cos(angle, sf, cf);
  const double k = np > 0.0 ? sf / np : 0.0;  // np = 0: q1 = +-q0, every t gives q0
  Quaternion unit;
  const Status st = normalize(
      {cf * u.w + k * p.w, cf * u.x + k * p.x, cf * u.y + k * p.y, cf * u.z + k * p.z}, unit);
  if (st != Status::ok) return st;  // not reached: |.| = 1 up to rounding
  out = canonical(unit);
  return Status::ok;
}

}  // namespace rotcalc
