// The flat kernels: layouts, broadcasting, and where an error stops.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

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

namespace rotcalc::test {
namespace {

Representation euler_zyx() {
  Representation r;
  r.kind = Kind::euler;
  r.seq.axes[0] = 2, r.seq.axes[1] = 1, r.seq.axes[2] = 0;
  r.seq.intrinsic = true;
  return r;
}
Representation of(Kind k) {
  Representation r;
  r.kind = k;
  return r;
}

// convert() is the from_* kernel followed by the to_* kernel, bit for bit,
// across block boundaries (200 elements: 3 full blocks and a partial one).
TEST(Convert, EqualsTheTwoKernelsBitForBit) {
  const std::size_t n = 200;
  std::vector<double> m(9 * n), q(4 * n), direct(3 * n), twostep(3 * n);
  std::vector<double> raw(4 * n);
  for (std::size_t i = 0; i < 4 * n; ++i) raw[i] = std::sin(1.0 + 7.3 * i);  // any non-zero quaternions
  ASSERT_EQ(from_quaternions(raw.data(), n, true, q.data()).status, Status::ok);
  to_matrices(q.data(), n, m.data());
  ConvertOptions o;
  ASSERT_EQ(convert(of(Kind::matrix), m.data(), n, euler_zyx(), o, direct.data()).status, Status::ok);
  std::vector<double> q2(4 * n);
  ASSERT_EQ(from_matrices(m.data(), n, 1e-6, false, q2.data(), nullptr).status, Status::ok);
  to_euler(euler_zyx().seq, q2.data(), n, 1.0, twostep.data(), nullptr);
  for (std::size_t i = 0; i < 3 * n; ++i) EXPECT_EQ(direct[i], twostep[i]) << i;
}

// A bad element in the third block: the elements before it are written,
// it and those after are untouched, and the index counts from the start.
TEST(Convert, StopsAtTheBadElementWithItsIndex) {
  const std::size_t n = 150, bad = 137;
  std::vector<double> e(3 * n, 0.25), out(4 * n, -7.0);
  e[3 * bad + 1] = NAN;
  const BatchResult r = convert(of(Kind::rotation_vector), e.data(), n, of(Kind::quaternion),
                                ConvertOptions{}, out.data());
  EXPECT_EQ(r.status, Status::non_finite);
  EXPECT_EQ(r.index, bad);
  EXPECT_NE(out[4 * (bad - 1)], -7.0);
  for (std::size_t i = 4 * bad; i < 4 * n; ++i) EXPECT_EQ(out[i], -7.0) << i;
}

// Quaternion -> matrix uses q as given: R(q) over |q|^2, so (1, 0, 0, 1)
// (90 degrees about z, not unit) gives the exact matrix, and 2^k q the same
// bits as q, also where the squares of 2^k q would overflow or underflow.
TEST(Convert, QuaternionToMatrixIsHomogeneousAndExact) {
  const double q[12] = {1, 0, 0, 1, 0x1p+600, 0, 0, 0x1p+600, 0x1p-600, 0, 0, 0x1p-600};
  double m[27];
  ASSERT_EQ(convert(of(Kind::quaternion), q, 3, of(Kind::matrix), ConvertOptions{}, m).status,
            Status::ok);
  const double expected[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (int k = 0; k < 27; ++k) EXPECT_EQ(m[k], expected[k % 9]) << k;
  const double zero[4] = {0, 0, 0, 0};
  const BatchResult r = convert(of(Kind::quaternion), zero, 1, of(Kind::matrix), ConvertOptions{}, m);
  EXPECT_EQ(r.status, Status::zero_norm);
  const double inf[4] = {1, INFINITY, 0, 0};
  EXPECT_EQ(convert(of(Kind::quaternion), inf, 1, of(Kind::matrix), ConvertOptions{}, m).status,
            Status::non_finite);
}

// A half turn has no Gibbs vector: the to-side's error stops the batch too.
TEST(Convert, GibbsHalfTurnStops) {
  const double q[8] = {1, 0, 0, 0, 0, 1, 0, 0};
  double g[6] = {5, 5, 5, 5, 5, 5};
  const BatchResult r =
      convert(of(Kind::quaternion), q, 2, of(Kind::rodrigues), ConvertOptions{}, g);
  EXPECT_EQ(r.status, Status::half_turn);
  EXPECT_EQ(r.index, 1u);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[3], 5.0);
}

}  // namespace
}  // namespace rotcalc::test
