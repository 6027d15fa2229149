// The chapter's identities, checked on every fixture.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

#include "core/angle_axis.hpp"
#include "core/quaternion.hpp"
#include "core/rotation_vector.hpp"
#include "fixtures.hpp"

namespace rotcalc::test {
namespace {

class Chapter : public ::testing::TestWithParam<Fixture> {};

TEST_P(Chapter, ProjectionIdentities_1_8_to_1_11) {
  const Vector3 v = GetParam().axis;
  const Matrix3 par = v * v.transpose();             // [v]_par = v v^T
  const Matrix3 perp = Matrix3::Identity() - par;    // [v]_perp = I - v v^T
  const Matrix3 cross = hat(v);                       // [v]_x
  const double t = 8 * eps;
  EXPECT_LE(max_abs(par * par, par), t);
  EXPECT_LE(max_abs(perp * perp, perp), t);
  EXPECT_LE((par * perp).cwiseAbs().maxCoeff(), t);
  EXPECT_LE((cross * par).cwiseAbs().maxCoeff(), t);
  EXPECT_LE(max_abs(cross * perp, cross), t);
  EXPECT_LE(max_abs(cross * cross, -perp), t);        // eq. 1.11: [v]x^2 = v v^T - I
  EXPECT_LE(max_abs(cross.transpose(), -cross), 0.0);
}

TEST_P(Chapter, RodriguesFormulasAgree_1_18_to_1_28) {
  const Fixture& f = GetParam();
  Quaternion q;
  ASSERT_EQ(quaternion_from_angle_axis(f.angle, f.axis, q), Status::ok);
  const Matrix3 R = matrix_from_quaternion(q);
  const Vector3& v = f.axis;
  const Matrix3 par = v * v.transpose(), perp = Matrix3::Identity() - par, cross = hat(v);
  const double c = std::cos(f.angle), s = std::sin(f.angle);
  EXPECT_LE(max_abs(R, par + c * perp + s * cross), 8 * eps);                           // 1.18
  EXPECT_LE(max_abs(R, Matrix3::Identity() + (1 - c) * cross * cross + s * cross), 8 * eps);  // 1.25
  EXPECT_LE(max_abs(R, matrix_from_angle_axis(f.angle, v)), 8 * eps);                   // 1.28
}

TEST_P(Chapter, ExponentialMapIsRodrigues_1_47_1_54) {
  const Fixture& f = GetParam();
  const Vector3 e = f.angle * f.axis;
  Quaternion q;
  ASSERT_EQ(quaternion_from_rotation_vector(e, q), Status::ok);
  EXPECT_LE(max_abs(matrix_exp(e), matrix_from_quaternion(q)), 8 * eps);
  // The power series of eq. 1.46, summed directly (converges fast for |e| <= pi).
  Matrix3 term = Matrix3::Identity(), sum = Matrix3::Identity();
  for (int n = 1; n < 40; ++n) {
    term = term * hat(e) / n;
    sum += term;
  }
  EXPECT_LE(max_abs(sum, matrix_exp(e)), 16 * eps);
}

TEST_P(Chapter, AngleAxisPairsName_1_32_1_41) {
  const Fixture& f = GetParam();
  Quaternion q;
  ASSERT_EQ(quaternion_from_angle_axis(f.angle, f.axis, q), Status::ok);
  const AngleAxisPairs p = angle_axis_pairs(q);
  if (f.angle <= special_case_band) {  // theta = 0 and 1e-300: within the identity's band
    EXPECT_EQ(p.kind, AngleAxisKind::identity);
    EXPECT_EQ(p.count, 1);
    EXPECT_EQ(p.pairs[0].angle, 0.0);
    return;
  }
  ASSERT_EQ(p.count, 2);
  if (f.angle == pi) {
    // fl(pi)/2 makes cos(theta/2) = 6.1e-17, within the half turn's band.
    EXPECT_EQ(p.kind, AngleAxisKind::half_turn);
    EXPECT_EQ(p.pairs[0].angle, pi);
    EXPECT_EQ(p.pairs[1].angle, pi);
    EXPECT_EQ(p.pairs[1].axis, -p.pairs[0].axis);
  } else {
    EXPECT_EQ(p.kind, AngleAxisKind::general);
    EXPECT_EQ(p.pairs[1].angle, -p.pairs[0].angle);
    EXPECT_EQ(p.pairs[1].axis, -p.pairs[0].axis);
  }
  for (int k = 0; k < 2; ++k) {
    Quaternion back;
    ASSERT_EQ(quaternion_from_angle_axis(p.pairs[k].angle, p.pairs[k].axis, back), Status::ok);
    EXPECT_LE(angle_between(q, back), 4 * eps) << "pair " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Chapter, ::testing::ValuesIn(fixtures()), [](const auto& info) {
  std::string s = info.param.name;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
});

TEST(Chapter, ExactHalfTurnFromMatrixHasTwoAxisPairs) {
  // R = 2 v v^T - I (eq. 1.30) for v = (2, 3, 6)/7: exact in binary? no, but
  // the diagonal pivot branch gives w = 0 exactly since R is symmetric.
  const Vector3 v = Vector3(2, 3, 6) / 7.0;
  const Matrix3 R = 2.0 * v * v.transpose() - Matrix3::Identity();
  const Quaternion q = quaternion_from_matrix(R);
  const AngleAxisPairs p = angle_axis_pairs(q);
  EXPECT_EQ(p.kind, AngleAxisKind::half_turn);
  EXPECT_EQ(p.pairs[0].angle, p.pairs[1].angle);
  EXPECT_EQ(p.pairs[0].axis, -p.pairs[1].axis);
  EXPECT_NEAR(std::abs(p.pairs[0].axis.dot(v)), 1.0, 4 * eps);
  // Either axis sign reproduces R (a half turn's axis once came back with the wrong sign).
  for (int k = 0; k < 2; ++k)
    EXPECT_LE(max_abs(matrix_from_angle_axis(pi, p.pairs[k].axis), R), 8 * eps);
}

}  // namespace
}  // namespace rotcalc::test
