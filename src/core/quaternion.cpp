#include "core/quaternion.hpp"

#include <algorithm>
#include <cmath>

#include "core/atan2.hpp"

namespace rotcalc {

double angle_between(const Quaternion& a, const Quaternion& b) {
  const double dot = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  const double s = choose(dot < 0.0, -1.0, 1.0);
  const double dw = a.w - s * b.w, dx = a.x - s * b.x, dy = a.y - s * b.y, dz = a.z - s * b.z;
  const double pw = a.w + s * b.w, px = a.x + s * b.x, py = a.y + s * b.y, pz = a.z + s * b.z;
  return 4.0 * fast_atan2(stable_norm(dw, dx, dy, dz), stable_norm(pw, px, py, pz));
}

}  // namespace rotcalc
