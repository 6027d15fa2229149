#include "core/euler.hpp"

#include <cmath>

#include "core/atan2.hpp"
#include "core/quaternion.hpp"

namespace rotcalc {

namespace {
constexpr double pi = 3.14159265358979323846;

Quaternion elementary(int axis, double angle) {
  Quaternion q{std::cos(0.5 * angle), 0.0, 0.0, 0.0};
  const double s = std::sin(0.5 * angle);
  if (axis == 0) q.x = s;
  if (axis == 1) q.y = s;
  if (axis == 2) q.z = s;
  return q;
}

double component(const Quaternion& q, int axis) { return axis == 0 ? q.x : axis == 1 ? q.y : q.z; }

double wrap(double a) {  // into [-pi, pi]; a is within [-2 pi, 2 pi] here
  if (a < -pi) return a + 2.0 * pi;
  if (a > pi) return a - 2.0 * pi;
  return a;
}
}  // namespace

bool valid(const EulerSequence& s) {
  for (int a : s.axes)
    if (a < 0 || a > 2) return false;
  return s.axes[0] != s.axes[1] && s.axes[1] != s.axes[2];
}

Status quaternion_from_euler(const EulerSequence& seq, const Vector3& angles, Quaternion& q) {
  if (!valid(seq)) return Status::bad_sequence;
  if (!angles.allFinite()) return Status::non_finite;
  const Quaternion a = elementary(seq.axes[0], angles[0]);
  const Quaternion b = elementary(seq.axes[1], angles[1]);
  const Quaternion c = elementary(seq.axes[2], angles[2]);
  // Intrinsic: later rotations act in the moving frame, so they multiply on
  // the right; extrinsic: in the fixed frame, so on the left.
  const Quaternion r = seq.intrinsic ? multiply(multiply(a, b), c) : multiply(c, multiply(b, a));
  Quaternion unit;
  normalize(r, unit);
  q = canonical(unit);
  return Status::ok;
}

EulerAngles euler_from_quaternion(const EulerSequence& seq, const Quaternion& q) {
  // The method is stated for extrinsic sequences; an intrinsic sequence is
  // the extrinsic one with axes and angles reversed.
  const bool extrinsic = !seq.intrinsic;
  int i = extrinsic ? seq.axes[0] : seq.axes[2];
  int j = seq.axes[1];
  int k = extrinsic ? seq.axes[2] : seq.axes[0];
  const bool symmetric = i == k;
  if (symmetric) k = 3 - i - j;  // the axis the sequence does not use
  const int sign = (i - j) * (j - k) * (k - i) / 2;  // +1 even permutation, -1 odd

  double a, b, c, d;
  if (symmetric) {
    a = q.w;
    b = component(q, i);
    c = component(q, j);
    d = component(q, k) * sign;
  } else {
    // Tait-Bryan: rotate the quaternion by pi/2 about axis j, which maps the
    // sequence to a proper one; the middle angle is shifted back by pi/2 below.
    a = q.w - component(q, j);
    b = component(q, i) + component(q, k) * sign;
    c = component(q, j) + q.w;
    d = component(q, k) * sign - component(q, i);
  }

  const int first = extrinsic ? 0 : 2, third = extrinsic ? 2 : 0;
  EulerAngles out;
  Vector3& angle = out.angles;
  const double cd = stable_norm(c, d), ab = stable_norm(a, b);
  angle[1] = 2.0 * fast_atan2(cd, ab);  // in [0, pi]
  out.gimbal_lock = std::abs(angle[1]) <= gimbal_lock_band || std::abs(angle[1] - pi) <= gimbal_lock_band;

  if (cd == 0.0) {  // middle angle exactly 0: only first + third is defined
    angle[2] = 0.0;
    angle[0] = 2.0 * fast_atan2(b, a);
  } else if (ab == 0.0) {  // middle angle exactly pi: only first - third is defined
    angle[2] = 0.0;
    angle[0] = 2.0 * fast_atan2(d, c) * (extrinsic ? -1.0 : 1.0);
  } else {
    // The outer angles are atan2(b, a) -+ atan2(d, c); each is taken as one
    // atan2 of the product (a + ib)(c -+ id), already in [-pi, pi]: adding
    // two atan2 results and wrapping by 2 pi rounds values up to 2 pi three
    // times (up to 7 eps of rotation error in the accuracy report).
    // Each pair may be scaled freely; a tiny one (middle angle within 1e-150
    // of singular, subnormal components) is brought up by an exact power of
    // two so that the products do not underflow to zero.
    if (cd < 0x1p-500) {
      c *= 0x1p+600;
      d *= 0x1p+600;
    }
    if (ab < 0x1p-500) {
      a *= 0x1p+600;
      b *= 0x1p+600;
    }
    angle[first] = fast_atan2(b * c - a * d, a * c + b * d);
    angle[third] = fast_atan2(b * c + a * d, a * c - b * d);
  }
  if (!symmetric) {
    angle[third] *= sign;
    angle[1] -= 0.5 * pi;
  }
  for (int n = 0; n < 3; ++n) angle[n] = wrap(angle[n]) + 0.0;
  return out;
}

EulerAngles alternative_euler(const EulerSequence& seq, const EulerAngles& primary) {
  const double b = primary.angles[1];
  const bool degenerate =
      proper_euler(seq) ? (b == 0.0 || b == pi) : (b == 0.5 * pi || b == -0.5 * pi);
  if (degenerate) return primary;
  EulerAngles out = primary;
  Vector3& angle = out.angles;
  angle[0] = wrap(angle[0] + pi) + 0.0;
  angle[1] = (proper_euler(seq) ? -b : wrap(pi - b)) + 0.0;
  angle[2] = wrap(angle[2] + pi) + 0.0;
  return out;
}

}  // namespace rotcalc
