#include "core/quaternion.hpp"

#include <algorithm>
#include <cmath>

#include "core/atan2.hpp"

namespace rotcalc {

double angle_between(const Quaternion& a, const Quaternion& b) {
  const double dot = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  const double s = dot < 0.0 ? -1.0 : 1.0;
  const double dw = a.w - s * b.w, dx = a.x - s * b.x, dy = a.y - s * b.y, dz = a.z - s * b.z;
  const double pw = a.w + s * b.w, px = a.x + s * b.x, py = a.y + s * b.y, pz = a.z + s * b.z;
  return 4.0 * fast_atan2(stable_norm(dw, dx, dy, dz), stable_norm(pw, px, py, pz));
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
