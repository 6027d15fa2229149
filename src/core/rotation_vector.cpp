#include "core/rotation_vector.hpp"

#include <cmath>

#include "core/atan2.hpp"
#include "core/quaternion.hpp"

namespace rotcalc {

namespace {
// sin(theta/2)/theta, exact to an ulp for every theta >= 0 (see the header).
double half_sinc(double theta) {
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    return 0.5 - t2 / 48.0 + t2 * t2 / 3840.0;
  }
  return std::sin(0.5 * theta) / theta;
}
}  // namespace

Status quaternion_from_rotation_vector(const Vector3& e, Quaternion& q) {
  if (!e.allFinite()) return Status::non_finite;
  const double theta = stable_norm(e.x(), e.y(), e.z());
  if (!std::isfinite(theta)) return Status::non_finite;  // |e| overflows
  const double k = half_sinc(theta);
  q = canonical({std::cos(0.5 * theta), k * e.x(), k * e.y(), k * e.z()});
  return Status::ok;
}

Matrix3 hat(const Vector3& e) {
  Matrix3 m;
  m << 0.0, -e.z(), e.y(), e.z(), 0.0, -e.x(), -e.y(), e.x(), 0.0;
  return m;
}

Matrix3 matrix_exp(const Vector3& e) {
  const double theta = stable_norm(e.x(), e.y(), e.z());
  const Matrix3 E = hat(e);
  // sin(theta)/theta = 2 cos(theta/2) * half_sinc; (1 - cos)/theta^2 = 2 half_sinc^2.
  const double k = half_sinc(theta);
  return Matrix3::Identity() + (2.0 * std::cos(0.5 * theta) * k) * E + (2.0 * k * k) * (E * E);
}

Vector3 rotation_vector_from_quaternion(const Quaternion& q) {
  const Quaternion c = canonical(q);
  const double s = stable_norm(c.x, c.y, c.z);
  if (s == 0.0) return Vector3::Zero();
  const double k = 2.0 * fast_atan2(s, c.w) / s;
  return Vector3(k * c.x, k * c.y, k * c.z);
}

}  // namespace rotcalc
