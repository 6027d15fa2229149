// Davenport angles (core/davenport.hpp): with the coordinate axes they are
// the Euler angles of all 24 conventions; arbitrary orthogonal-consecutive
// axes round-trip; gimbal lock worked by hand; bad axes rejected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/davenport.hpp"
#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace rotcalc::test {
namespace {

constexpr double pi = 3.14159265358979323846;

// |a - b| or |a + b|, the smaller: the chord between the rotations, about
// half their angle (acos of the dot product would lose half the digits).
double turn_between(const Quaternion& a, const Quaternion& b) {
  const double minus = std::hypot(std::hypot(a.w - b.w, a.x - b.x), std::hypot(a.y - b.y, a.z - b.z));
  const double plus = std::hypot(std::hypot(a.w + b.w, a.x + b.x), std::hypot(a.y + b.y, a.z + b.z));
  return std::min(minus, plus);
}

DavenportAxes coordinate_axes(const EulerSequence& seq) {
  double axes[9] = {0};
  for (int k = 0; k < 3; ++k) axes[3 * k + seq.axes[k]] = 1.0;
  DavenportAxes out;
  EXPECT_EQ(davenport_axes(axes, seq.intrinsic, out).status, Status::ok);
  return out;
}

TEST(Davenport, CoordinateAxesAreEulerAnglesInAll24Conventions) {
  const Vector3 angles(0.3, -1.1, 2.5);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (bool intrinsic : {false, true}) {
          EulerSequence seq;
          seq.axes[0] = i, seq.axes[1] = j, seq.axes[2] = k, seq.intrinsic = intrinsic;
          if (!valid(seq)) continue;
          const DavenportAxes axes = coordinate_axes(seq);
          Quaternion euler;
          ASSERT_EQ(quaternion_from_euler(seq, angles, euler), Status::ok);
          const Quaternion dav = quaternion_from_davenport(axes, angles, 1.0);
          EXPECT_LT(turn_between(euler, dav), 1e-15);
          const EulerAngles e = euler_from_quaternion(seq, euler);
          const EulerAngles d = davenport_from_quaternion(axes, euler);
          for (int n = 0; n < 3; ++n) EXPECT_NEAR(d.angles[n], e.angles[n], 1e-14) << i << j << k;
          EXPECT_EQ(d.gimbal_lock, e.gimbal_lock);
        }
}

TEST(Davenport, TiltedAxesRoundTrip) {
  // n1 and n3 at 40 degrees from each other, both orthogonal to n2 = y.
  const double t = 40.0 * pi / 180.0;
  const double axes[9] = {1, 0, 0, 0, 1, 0, std::cos(t), 0, std::sin(t)};
  for (bool intrinsic : {false, true}) {
    DavenportAxes a;
    ASSERT_EQ(davenport_axes(axes, intrinsic, a).status, Status::ok);
    const Vector3 angles(0.7, 0.2, -2.0);  // middle within [-lambda, pi - lambda]
    const Quaternion q = quaternion_from_davenport(a, angles, 1.0);
    const EulerAngles back = davenport_from_quaternion(a, q);
    EXPECT_FALSE(back.gimbal_lock);
    EXPECT_LT(turn_between(quaternion_from_davenport(a, back.angles, 1.0), q), 1e-15);
    for (int n = 0; n < 3; ++n) EXPECT_NEAR(back.angles[n], angles[n], 1e-14);
  }
}

TEST(Davenport, GimbalLockByHand) {
  // zxz-like axes (z, x, z): middle angle 0 makes the first and third
  // rotations about the same axis, so only their sum is defined and the
  // whole turn goes to the first angle.
  const double axes[9] = {0, 0, 1, 1, 0, 0, 0, 0, 1};
  DavenportAxes a;
  ASSERT_EQ(davenport_axes(axes, false, a).status, Status::ok);
  const Quaternion q = quaternion_from_davenport(a, Vector3(0.5, 0.0, 0.25), 1.0);
  const EulerAngles e = davenport_from_quaternion(a, q);
  EXPECT_TRUE(e.gimbal_lock);
  EXPECT_NEAR(e.angles[0], 0.75, 1e-15);
  EXPECT_EQ(e.angles[1], 0.0);
  EXPECT_EQ(e.angles[2], 0.0);
}

TEST(Davenport, BadAxesAreRejected) {
  DavenportAxes a;
  const double tilted[9] = {1, 0, 0, 0.1, 1, 0, 0, 0, 1};
  BatchResult r = davenport_axes(tilted, false, a);
  EXPECT_EQ(r.status, Status::not_orthogonal);
  EXPECT_EQ(r.index, 0u);
  EXPECT_NEAR(r.detail[0], 0.1 / std::sqrt(1.01), 1e-15);
  const double second[9] = {1, 0, 0, 0, 1, 0, 0, 1, 1};
  EXPECT_EQ(davenport_axes(second, false, a).index, 1u);
  const double zero[9] = {1, 0, 0, 0, 0, 0, 0, 0, 1};
  r = davenport_axes(zero, false, a);
  EXPECT_EQ(r.status, Status::zero_norm);
  EXPECT_EQ(r.index, 1u);
  const double nan[9] = {1, 0, 0, 0, 1, 0, 0, 0, NAN};
  EXPECT_EQ(davenport_axes(nan, false, a).status, Status::non_finite);
  const double ok[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double angles[3] = {0, INFINITY, 0};
  double q[4];
  EXPECT_EQ(from_davenport(ok, false, angles, 1, 1.0, q).status, Status::non_finite);
}

TEST(Davenport, ManyAtOnceAreEachAloneBitForBit) {
  // RotationArray.fromDavenport and toDavenport hand the kernels n elements
  // at once: each equals the call for that element alone, and an empty call
  // still checks the axes (so a batch of none rejects bad axes too).
  const double C = std::sqrt(0.5);
  const double axes[9] = {C, C, 0, 0, 0, 1, 1, 2, 0};
  const std::size_t n = 25;
  std::vector<double> angles(3 * n), q(4 * n), back(3 * n), lock(n);
  for (std::size_t i = 0; i < 3 * n; ++i) angles[i] = 3.0 * std::sin(1.0 + 0.77 * static_cast<double>(i));
  for (bool intrinsic : {false, true}) {
    for (double unit : {1.0, pi / 180}) {
      ASSERT_EQ(from_davenport(axes, intrinsic, angles.data(), n, unit, q.data()).status, Status::ok);
      ASSERT_EQ(to_davenport(axes, intrinsic, q.data(), n, unit, back.data(), lock.data()).status, Status::ok);
      for (std::size_t i = 0; i < n; ++i) {
        double one[4], a[3], g;
        ASSERT_EQ(from_davenport(axes, intrinsic, angles.data() + 3 * i, 1, unit, one).status, Status::ok);
        for (int k = 0; k < 4; ++k) EXPECT_EQ(q[4 * i + k], one[k]) << i;
        ASSERT_EQ(to_davenport(axes, intrinsic, q.data() + 4 * i, 1, unit, a, &g).status, Status::ok);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(back[3 * i + k], a[k]) << i;
        EXPECT_EQ(lock[i], g);
      }
      // Without gimbal-lock flags (null) the angles are the same.
      std::vector<double> plain(3 * n);
      ASSERT_EQ(to_davenport(axes, intrinsic, q.data(), n, unit, plain.data(), nullptr).status, Status::ok);
      EXPECT_EQ(plain, back);
    }
  }
  const double skew[9] = {1, 0, 0, 1, 1, 0, 0, 0, 1};
  double none[1];
  EXPECT_EQ(from_davenport(skew, false, none, 0, 1.0, none).status, Status::not_orthogonal);
}

}  // namespace
}  // namespace rotcalc::test
