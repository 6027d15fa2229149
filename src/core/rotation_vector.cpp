#include "core/rotation_vector.hpp"

#include <cmath>

#include "core/atan2.hpp"
#include "core/quaternion.hpp"

namespace rotcalc {

Matrix3 hat(const Vector3& e) {
  Matrix3 m;
  m << 0.0, -e.z(), e.y(), e.z(), 0.0, -e.x(), -e.y(), e.x(), 0.0;
  return m;
}

Matrix3 matrix_exp(const Vector3& e) {
  const double theta = stable_norm(e.x(), e.y(), e.z());
  const Matrix3 E = hat(e);
  // sin(theta)/theta = 2 cos(theta/2) * half_sinc; (1 - cos)/theta^2 = 2 half_sinc^2.
  const double k = detail::half_sinc(theta);
  return Matrix3::Identity() + (2.0 * std::cos(0.5 * theta) * k) * E + (2.0 * k * k) * (E * E);
}

}  // namespace rotcalc
