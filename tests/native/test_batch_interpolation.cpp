// Batch slerp and chordal mean, checked against hand-derived rotations about
// one axis (where slerp is linear in the angle and the mean is the bisector),
// plus magnitudes and apply_checked.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/batch.hpp"
#include "core/batch_interpolation.hpp"
#include "fixtures.hpp"

namespace rotcalc::test {
namespace {

// Canonical q of a rotation by `angle` (in [0, pi)) about z.
void about_z(double angle, double* q) {
  q[0] = std::cos(0.5 * angle), q[1] = 0.0, q[2] = 0.0, q[3] = std::sin(0.5 * angle);
}

double z_angle(const double* q) { return 2.0 * std::atan2(q[3], q[0]); }

TEST(BatchSlerp, LinearInTheAngleAboutOneAxis) {
  double a[4], b[4], q[4];
  about_z(0.2, a);
  about_z(1.4, b);
  for (double t : {0.25, 0.3, 0.5, 0.9, -0.5, 1.5}) {
    ASSERT_EQ(slerp_quaternions(a, 0, b, 0, &t, 0, 1, q).status, Status::ok);
    EXPECT_NEAR(z_angle(q), 0.2 + t * 1.2, 4 * eps) << t;
    EXPECT_EQ(q[1], 0.0);
    EXPECT_EQ(q[2], 0.0);
  }
}

TEST(BatchSlerp, EndpointsExact) {
  double a[4] = {0.5, 0.5, 0.5, 0.5}, b[4] = {std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0}, q[8];
  const double t[2] = {0.0, 1.0};
  ASSERT_EQ(slerp_quaternions(a, 0, b, 0, t, 1, 2, q).status, Status::ok);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(q[k], a[k]);
    EXPECT_EQ(q[4 + k], b[k]);
  }
}

TEST(BatchSlerp, ShorterArcWhateverTheSign) {
  // b and -b name the same rotation: the path from 0.2 to 1.4 rad, not the long way.
  double a[4], b[4], q[4];
  about_z(0.2, a);
  about_z(1.4, b);
  for (double& c : b) c = -c;
  const double t = 0.5;
  ASSERT_EQ(slerp_quaternions(a, 0, b, 0, &t, 0, 1, q).status, Status::ok);
  EXPECT_NEAR(z_angle(q), 0.8, 4 * eps);
}

TEST(BatchSlerp, FullRelativePrecisionNearZeroAndNearAHalfTurn) {
  double a[4], b[4], q[4];
  about_z(0.0, a);
  const double t = 0.5;
  about_z(2e-12, b);
  ASSERT_EQ(slerp_quaternions(a, 0, b, 0, &t, 0, 1, q).status, Status::ok);
  EXPECT_NEAR(z_angle(q), 1e-12, 1e-12 * 4 * eps);
  // b a rotation by pi - 1e-9: the midpoint is (pi - 1e-9) / 2 about z.
  about_z(pi - 1e-9, b);
  ASSERT_EQ(slerp_quaternions(a, 0, b, 0, &t, 0, 1, q).status, Status::ok);
  EXPECT_NEAR(z_angle(q), 0.5 * (pi - 1e-9), 4 * eps);
}

TEST(BatchSlerp, NonFiniteTReportsItsIndex) {
  double a[4] = {1, 0, 0, 0}, q[12] = {};
  const double t[3] = {0.5, std::numeric_limits<double>::quiet_NaN(), 0.5};
  const BatchResult r = slerp_quaternions(a, 0, a, 0, t, 1, 3, q);
  EXPECT_EQ(r.status, Status::non_finite);
  EXPECT_EQ(r.index, 1u);
  EXPECT_EQ(q[0], 1.0);  // element 0 written
  EXPECT_EQ(q[4], 0.0);  // element 1 untouched
}

TEST(BatchMean, BisectorOfTwoAndSignInvariance) {
  double q[8];
  about_z(0.3, q);
  about_z(1.1, q + 4);
  for (int k = 4; k < 8; ++k) q[k] = -q[k];  // the sign must not matter
  double sums[20] = {}, m[4];
  ASSERT_EQ(accumulate_outer_products(q, nullptr, 2, sums).status, Status::ok);
  ASSERT_EQ(mean_from_outer_products(sums, m), Status::ok);
  EXPECT_NEAR(z_angle(m), 0.7, 8 * eps);
  EXPECT_GT(m[0], 0.0);
}

TEST(BatchMean, WeightsAndChunkedAccumulation) {
  // Weights 3 and 1 on rotations by +-a about z: the chordal mean maximises
  // 3 cos^2((a - x)/2) + cos^2((a + x)/2), i.e. tan(x) = (3 - 1) sin(a) / ((3 + 1) cos(a)).
  const double a = 0.6;
  double q[8], w[2] = {3.0, 1.0}, sums[20] = {}, m[4];
  about_z(a, q);
  about_z(-a, q + 4);
  ASSERT_EQ(accumulate_outer_products(q, w, 1, sums).status, Status::ok);  // two chunks
  ASSERT_EQ(accumulate_outer_products(q + 4, w + 1, 1, sums).status, Status::ok);
  ASSERT_EQ(mean_from_outer_products(sums, m), Status::ok);
  EXPECT_NEAR(z_angle(m), std::atan2(2.0 * std::sin(a), 4.0 * std::cos(a)), 8 * eps);
}

TEST(BatchMean, BadWeightsAndNoWeight) {
  double q[8] = {1, 0, 0, 0, 0, 1, 0, 0}, sums[20] = {}, m[4];
  double w[2] = {1.0, -2.0};
  BatchResult r = accumulate_outer_products(q, w, 2, sums);
  EXPECT_EQ(r.status, Status::bad_argument);
  EXPECT_EQ(r.index, 1u);
  EXPECT_EQ(r.detail[0], -2.0);
  w[1] = std::numeric_limits<double>::infinity();
  r = accumulate_outer_products(q, w, 2, sums);
  EXPECT_EQ(r.status, Status::non_finite);
  EXPECT_EQ(r.index, 1u);
  double zero[20] = {}, zw[2] = {0.0, 0.0};
  ASSERT_EQ(accumulate_outer_products(q, zw, 2, zero).status, Status::ok);
  EXPECT_EQ(mean_from_outer_products(zero, m), Status::zero_norm);
}

TEST(BatchMagnitudes, AnglesOfHandPickedRotations) {
  double q[12];
  about_z(0.0, q);
  about_z(1e-12, q + 4);
  const double half_turn[4] = {0.0, 0.0, 1.0, 0.0};
  for (int k = 0; k < 4; ++k) q[8 + k] = half_turn[k];
  double out[3];
  magnitudes(q, 3, 1.0, out);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_NEAR(out[1], 1e-12, 1e-12 * 2 * eps);
  EXPECT_EQ(out[2], pi);
  magnitudes(q + 8, 1, pi / 180, out);
  EXPECT_NEAR(out[0], 180.0, 1e-13);
}

TEST(BatchApplyChecked, RotatesLikeApplyAndStopsAtTheFirstNonFiniteVector) {
  double q[4];
  about_z(0.5 * pi, q);  // x -> y
  double v[9] = {1, 0, 0, 1e308, 1e308, 1e308, 0, 0, 0};
  double out[9] = {}, expected[9];
  ASSERT_EQ(apply_checked(q, 0, v, 3, 3, out).status, Status::ok);  // huge but finite is fine
  apply(q, 0, v, 3, 3, false, expected);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(out[k], expected[k]) << k;
  EXPECT_NEAR(out[1], 1.0, eps);
  v[7] = -std::numeric_limits<double>::infinity();
  v[8] = std::numeric_limits<double>::quiet_NaN();
  double partial[9] = {7, 7, 7, 7, 7, 7, 7, 7, 7};
  const BatchResult r = apply_checked(q, 0, v, 3, 3, partial);
  EXPECT_EQ(r.status, Status::non_finite);
  EXPECT_EQ(r.index, 2u);
  EXPECT_EQ(r.detail[0], 1.0);
  EXPECT_EQ(partial[3], expected[3]);  // vector 1 written
  EXPECT_EQ(partial[6], 7.0);          // vector 2 untouched
}

}  // namespace
}  // namespace rotcalc::test
