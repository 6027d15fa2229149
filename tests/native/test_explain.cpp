// The explain view's numbers, the raw quaternion norm and the gimbal-lock
// family: hand-derived values and properties that do not use the code's
// own output as the expectation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "core/angle_axis.hpp"
#include "core/explain.hpp"
#include "core/quaternion.hpp"
#include "fixtures.hpp"

namespace rotcalc::test {
namespace {

Matrix3 rows(double a, double b, double c, double d, double e, double f, double g, double h,
             double i) {
  Matrix3 m;
  m << a, b, c, d, e, f, g, h, i;
  return m;
}

TEST(Explain, NinetyDegreesAboutZByHand) {
  const double h = std::sqrt(0.5);
  const RotationExplanation x = explain_rotation({h, 0, 0, h});
  const double t = 4 * eps;
  EXPECT_LE(max_abs(x.R, rows(0, -1, 0, 1, 0, 0, 0, 0, 1)), t);
  EXPECT_NEAR(x.trace, 1.0, t);
  EXPECT_NEAR(x.cos_from_trace, 0.0, t);
  EXPECT_LE(max_abs(x.antisymmetric, rows(0, -2, 0, 2, 0, 0, 0, 0, 0)), t);
  EXPECT_LE((x.sin_axis - Vector3(0, 0, 1)).cwiseAbs().maxCoeff(), t);
  EXPECT_NEAR(x.sin_norm, 1.0, t);
  EXPECT_EQ(x.kind, AngleAxisKind::general);
  EXPECT_NEAR(x.angle, pi / 2, t);
  EXPECT_LE((x.axis - Vector3(0, 0, 1)).cwiseAbs().maxCoeff(), t);
  EXPECT_NEAR(x.cos_angle, 0.0, t);
  EXPECT_NEAR(x.sin_angle, 1.0, t);
  EXPECT_LE(max_abs(x.parallel, rows(0, 0, 0, 0, 0, 0, 0, 0, 1)), t);
  EXPECT_LE(max_abs(x.perpendicular, rows(1, 0, 0, 0, 1, 0, 0, 0, 0)), t);
  EXPECT_LE(max_abs(x.cross, rows(0, -1, 0, 1, 0, 0, 0, 0, 0)), t);
  EXPECT_LE(max_abs(x.rodrigues, rows(0, -1, 0, 1, 0, 0, 0, 0, 1)), t);
  EXPECT_LE((x.rotation_vector - Vector3(0, 0, pi / 2)).cwiseAbs().maxCoeff(), t);
  EXPECT_LE(max_abs(x.rotation_vector_hat, rows(0, -pi / 2, 0, pi / 2, 0, 0, 0, 0, 0)), t);
  EXPECT_LE(max_abs(x.exponential, rows(0, -1, 0, 1, 0, 0, 0, 0, 1)), t);
}

TEST(Explain, HalfTurnAboutXUsesTheSymmetricPart) {
  const RotationExplanation x = explain_rotation({0, 1, 0, 0});
  EXPECT_EQ(x.kind, AngleAxisKind::half_turn);
  EXPECT_EQ(x.trace, -1.0);
  EXPECT_EQ(x.cos_from_trace, -1.0);
  EXPECT_EQ(x.sin_norm, 0.0);  // the antisymmetric part vanishes: no axis from it
  EXPECT_EQ(x.antisymmetric.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LE(max_abs(x.symmetric_half, rows(1, 0, 0, 0, 0, 0, 0, 0, 0)), eps);  // v v^T, eq. 1.30
  EXPECT_EQ(x.angle, pi);
}

TEST(Explain, IdentityBranch) {
  const RotationExplanation x = explain_rotation({1, 0, 0, 0});
  EXPECT_EQ(x.kind, AngleAxisKind::identity);
  EXPECT_EQ(x.trace, 3.0);
  EXPECT_EQ(x.cos_from_trace, 1.0);
  EXPECT_EQ(x.angle, 0.0);
  EXPECT_EQ(x.rotation_vector.norm(), 0.0);
}

TEST(Explain, ChapterFormulasRebuildRForEveryFixture) {
  for (const Fixture& f : fixtures()) {
    Quaternion q;
    ASSERT_EQ(quaternion_from_angle_axis(f.angle, f.axis, q), Status::ok);
    const RotationExplanation x = explain_rotation(q);
    EXPECT_LE(max_abs(x.rodrigues, x.R), 8 * eps) << f.name;    // eq. 1.18
    EXPECT_LE(max_abs(x.exponential, x.R), 8 * eps) << f.name;  // eq. 1.54
    EXPECT_LE(max_abs(x.parallel + x.perpendicular, Matrix3::Identity()), 2 * eps) << f.name;
    EXPECT_LE(max_abs(x.antisymmetric, 2.0 * x.sin_angle * x.cross), 8 * eps) << f.name;  // 1.35
    EXPECT_NEAR(x.trace, 1.0 + 2.0 * std::cos(f.angle), 16 * eps) << f.name;
  }
}

TEST(Explain, FlatLayout) {
  const double h = std::sqrt(0.5);
  const double q[4] = {h, 0, 0, h};
  double out[explanation_doubles + 1];
  out[explanation_doubles] = 12345;  // must stay untouched
  explain_rotations(q, 1, pi / 180, out);
  EXPECT_NEAR(out[9], 1.0, 4 * eps);       // trace
  EXPECT_EQ(out[33], 2.0);                 // kind general
  EXPECT_NEAR(out[34], 90.0, 1e-13);       // angle, degrees
  EXPECT_NEAR(out[37], 1.0, 4 * eps);      // axis z
  EXPECT_NEAR(out[78], 90.0, 1e-13);       // e_z, degrees
  EXPECT_NEAR(out[88 + 8], 1.0, 4 * eps);  // exponential(2, 2)
  EXPECT_EQ(out[explanation_doubles], 12345);
}

TEST(QuaternionNorm, BeforeNormalisation) {
  const double q[8] = {3, 4, 0, 0, 1e300, 0, 0, 1e300};
  double n[2];
  quaternion_norms(q, 2, n);
  EXPECT_EQ(n[0], 5.0);
  EXPECT_NEAR(n[1] / 1e300, std::sqrt(2.0), 4 * eps);  // no overflow
}

EulerSequence sequence(const char* s) {
  EulerSequence seq;
  const bool upper = s[0] >= 'X' && s[0] <= 'Z';
  for (int k = 0; k < 3; ++k) seq.axes[k] = s[k] - (upper ? 'X' : 'x');
  seq.intrinsic = upper;
  return seq;
}

Quaternion from_euler(const EulerSequence& s, double a, double b, double c) {
  Quaternion q;
  EXPECT_EQ(quaternion_from_euler(s, Vector3(a, b, c), q), Status::ok);
  return q;
}

TEST(EulerFamily, HandDerivedCases) {
  // Rz(a) Ry(pi/2) Rx(c) = Rz(a - c) Ry(pi/2): the difference is fixed.
  EulerFamily f = euler_family(sequence("ZYX"), from_euler(sequence("ZYX"), 0.5, pi / 2, 0.2));
  EXPECT_TRUE(f.gimbal_lock);
  EXPECT_EQ(f.coefficient, -1);
  EXPECT_NEAR(f.value, 0.3, 1e-12);
  EXPECT_NEAR(f.middle, pi / 2, 0);
  // Rz(a) Ry(-pi/2) Rx(c) = Rz(a + c) Ry(-pi/2).
  f = euler_family(sequence("ZYX"), from_euler(sequence("ZYX"), 0.5, -pi / 2, 0.2));
  EXPECT_EQ(f.coefficient, 1);
  EXPECT_NEAR(f.value, 0.7, 1e-12);
  // Rx(a) Ry(pi/2) Rz(c) = Rx(a + c) Ry(pi/2): the sum, because XYZ is odd.
  f = euler_family(sequence("XYZ"), from_euler(sequence("XYZ"), 0.5, pi / 2, 0.2));
  EXPECT_EQ(f.coefficient, 1);
  EXPECT_NEAR(f.value, 0.7, 1e-12);
  // Rz(a) Rx(0) Rz(c) = Rz(a + c); Rz(a) Rx(pi) Rz(c) = Rz(a - c) Rx(pi).
  f = euler_family(sequence("ZXZ"), from_euler(sequence("ZXZ"), 0.5, 0, 0.2));
  EXPECT_EQ(f.coefficient, 1);
  EXPECT_NEAR(f.value, 0.7, 1e-12);
  EXPECT_EQ(f.middle, 0.0);
  f = euler_family(sequence("ZXZ"), from_euler(sequence("ZXZ"), 0.5, pi, 0.2));
  EXPECT_EQ(f.coefficient, -1);
  EXPECT_NEAR(f.value, 0.3, 1e-12);
  EXPECT_EQ(f.middle, pi);
  // Not locked: flagged so.
  EXPECT_FALSE(
      euler_family(sequence("ZYX"), from_euler(sequence("ZYX"), 0.5, 0.4, 0.2)).gimbal_lock);
}

TEST(EulerFamily, ManyAtOnceAreEachAloneBitForBit) {
  // RotationArray.eulerFamily hands the kernel n rotations at once: each
  // block of 4 equals the call for that rotation alone, and the single value.
  const EulerSequence s = sequence("ZYX");
  const std::size_t n = 12;
  std::vector<double> q(4 * n), out(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double b = i % 3 == 0 ? pi / 2 : 0.3 * static_cast<double>(i) - 1.5;  // some locked
    const Quaternion r = from_euler(s, 0.1 * static_cast<double>(i), b, -0.4);
    q[4 * i] = r.w, q[4 * i + 1] = r.x, q[4 * i + 2] = r.y, q[4 * i + 3] = r.z;
  }
  euler_families(s, q.data(), n, 1.0, out.data());
  for (std::size_t i = 0; i < n; ++i) {
    double one[4];
    euler_families(s, q.data() + 4 * i, 1, 1.0, one);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(out[4 * i + k], one[k]) << i;
    const EulerFamily f = euler_family(s, {q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]});
    EXPECT_EQ(out[4 * i], f.gimbal_lock ? 1.0 : 0.0);
    EXPECT_EQ(out[4 * i + 2], f.value);
    EXPECT_EQ(i % 3 == 0, f.gimbal_lock) << i;
  }
}

TEST(EulerFamily, MovingAlongTheFamilyKeepsTheRotationInAll24Conventions) {
  const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx",
                         "yxy", "yzy", "zxz", "zyz", "XYZ", "XZY", "YXZ", "YZX",
                         "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  for (const char* n : names) {
    const EulerSequence s = sequence(n);
    const bool proper = s.axes[0] == s.axes[2];
    const double singular[2] = {proper ? 0.0 : -pi / 2, proper ? pi : pi / 2};
    for (double b : singular) {
      const double a = 0.4, c = -1.1;
      const Quaternion q = from_euler(s, a, b, c);
      const EulerFamily f = euler_family(s, q);
      EXPECT_TRUE(f.gimbal_lock) << n << " " << b;
      EXPECT_EQ(f.middle, b) << n;
      // The fixed combination of the angles we built from, modulo 2 pi.
      const double expected = a + f.coefficient * c;
      EXPECT_NEAR(std::remainder(f.value - expected, 2 * pi), 0.0, 1e-12) << n << " " << b;
      EXPECT_GT(f.value, -pi);
      EXPECT_LE(f.value, pi);
      // Any member of the family names the same rotation; the other
      // combination would not.
      for (double t : {0.3, -2.0}) {
        const Quaternion same = from_euler(s, a + t, b, c - f.coefficient * t);
        EXPECT_LE(angle_between(q, same), 1e-12) << n << " " << b;
        const Quaternion other = from_euler(s, a + t, b, c + f.coefficient * t);
        EXPECT_GT(angle_between(q, other), 0.1) << n << " " << b;
      }
    }
  }
}

}  // namespace
}  // namespace rotcalc::test
