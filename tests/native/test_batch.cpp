// The flat kernels: layouts, broadcasting, and where an error stops.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

#include "core/batch.hpp"
#include "fixtures.hpp"

namespace rotcalc::test {
namespace {

TEST(Batch, QuaternionOrdersAndBadElementIndex) {
  const double in[12] = {0, 0, 0, 2, 1, 0, 0, 0, 0, 0, 0, 0};  // scalar last
  double q[12] = {};
  const BatchResult r = from_quaternions(in, 3, false, q);
  EXPECT_EQ(r.status, Status::zero_norm);
  EXPECT_EQ(r.index, 2u);
  EXPECT_EQ(q[0], 1.0);  // [0,0,0,2] xyzw is the identity
  EXPECT_EQ(q[4], 0.0);  // [1,0,0,0] xyzw is a half turn about x
  EXPECT_EQ(q[5], 1.0);
}

TEST(Batch, MatrixRejectReportsOrthogonalityAndDeterminant) {
  const double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, -1};
  double q[4];
  const BatchResult r = from_matrices(m, 1, 1e-6, false, q, nullptr);
  EXPECT_EQ(r.status, Status::not_proper);
  EXPECT_NEAR(r.detail[0], 0.0, eps);
  EXPECT_NEAR(r.detail[1], -1.0, eps);
}

TEST(Batch, RowMajorMatrixLayout) {
  const double q[4] = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};  // 90 deg about z
  double m[9];
  to_matrices(q, 1, m);
  const double expected[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(m[i], expected[i], 2 * eps) << i;
}

TEST(Batch, BroadcastMultiplyAndApply) {
  const double a[4] = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  const double b[8] = {1, 0, 0, 0, std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  double q[8];
  multiply(a, 0, b, 4, 2, q);
  EXPECT_NEAR(q[0], std::sqrt(0.5), eps);
  EXPECT_NEAR(q[4], 0.0, eps);
  EXPECT_NEAR(q[7], 1.0, eps);
  const double v[6] = {1, 0, 0, 0, 1, 0};
  double out[6];
  apply(a, 0, v, 3, 2, false, out);
  EXPECT_NEAR(out[1], 1.0, 2 * eps);
  EXPECT_NEAR(out[3], -1.0, 2 * eps);
  apply(a, 0, v, 3, 2, true, out);
  EXPECT_NEAR(out[1], -1.0, 2 * eps);
}

TEST(Batch, DegreesScale) {
  const double aa[4] = {90, 0, 0, 5};
  double q[4], back[4];
  ASSERT_EQ(from_angle_axis(aa, 1, pi / 180, q).status, Status::ok);
  to_angle_axis(q, 1, pi / 180, back);
  EXPECT_NEAR(back[0], 90.0, 1e-13);
  EXPECT_EQ(back[3], 1.0);
}

}  // namespace
}  // namespace rotcalc::test
