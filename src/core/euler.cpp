#include "core/euler.hpp"

#include <cmath>

#include "core/angle.hpp"
#include "core/atan2.hpp"
#include "core/quaternion.hpp"

namespace rotcalc {

namespace {
constexpr double pi = detail::euler_pi;
using detail::euler_wrap;

Quaternion elementary(int axis, double angle, double unit) {
  double s, c;
  half_angle_sin_cos(angle, unit, s, c);
  Quaternion q{c, 0.0, 0.0, 0.0};
  if (axis == 0) q.x = s;
  if (axis == 1) q.y = s;
  if (axis == 2) q.z = s;
  return q;
}
}  // namespace

bool valid(const EulerSequence& s) {
  for (int a : s.axes)
    if (a < 0 || a > 2) return false;
  return s.axes[0] != s.axes[1] && s.axes[1] != s.axes[2];
}

Status quaternion_from_euler(const EulerSequence& seq, const Vector3& angles, Quaternion& q) {
  return quaternion_from_euler(seq, angles, radian, q);
}

Status quaternion_from_euler(const EulerSequence& seq, const Vector3& angles, double unit,
                             Quaternion& q) {
  if (!valid(seq)) return Status::bad_sequence;
  if (!angles.allFinite()) return Status::non_finite;
  const Quaternion a = elementary(seq.axes[0], angles[0], unit);
  const Quaternion b = elementary(seq.axes[1], angles[1], unit);
  const Quaternion c = elementary(seq.axes[2], angles[2], unit);
  q = compose_turns(a, b, c, seq.intrinsic);
  return Status::ok;
}

EulerAngles euler_from_quaternion(const EulerSequence& seq, const Quaternion& q) {
  return detail::euler_angles(seq, q);
}

EulerAngles alternative_euler(const EulerSequence& seq, const EulerAngles& primary) {
  const double b = primary.angles[1];
  const bool degenerate =
      proper_euler(seq) ? (b == 0.0 || b == pi) : (b == 0.5 * pi || b == -0.5 * pi);
  if (degenerate) return primary;
  EulerAngles out = primary;
  Vector3& angle = out.angles;
  angle[0] = euler_wrap(angle[0] + pi) + 0.0;
  angle[1] = (proper_euler(seq) ? -b : euler_wrap(pi - b)) + 0.0;
  angle[2] = euler_wrap(angle[2] + pi) + 0.0;
  return out;
}

}  // namespace rotcalc
