// The generators against their published reference outputs, and the
// rotations' distribution against Haar measure.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

#include "core/angle_axis.hpp"
#include "core/batch.hpp"
#include "core/quaternion.hpp"
#include "core/random.hpp"
#include "fixtures.hpp"

namespace rotcalc::test {
namespace {

TEST(Random, SplitMix64ReferenceOutputs) {
  // Vigna's splitmix64.c seeded with 1234567 (the widely published vector).
  std::uint64_t state = 1234567;
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL,
                                    9817491932198370423ULL, 4593380528125082431ULL,
                                    16408922859458223821ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(splitmix64(state), e);
}

TEST(Random, Xoshiro256StarStarReferenceOutputs) {
  // xoshiro256starstar.c from the state {1, 2, 3, 4} (as in rand_xoshiro's tests).
  Xoshiro256 g{{1, 2, 3, 4}};
  const std::uint64_t expected[] = {11520ULL,
                                    0ULL,
                                    1509978240ULL,
                                    1215971899390074240ULL,
                                    1216172134540287360ULL,
                                    607988272756665600ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(g.next(), e);
}

TEST(Random, ReproducibleAndIndependentOfHowABatchIsSplit) {
  double all[4 * 10], first[4 * 4], rest[4 * 6], other[4 * 10];
  random_quaternions(42, 0, 10, all);
  random_quaternions(42, 0, 4, first);
  random_quaternions(42, 4, 6, rest);
  random_quaternions(43, 0, 10, other);
  for (int k = 0; k < 16; ++k) EXPECT_EQ(first[k], all[k]);
  for (int k = 0; k < 24; ++k) EXPECT_EQ(rest[k], all[16 + k]);
  int same = 0;
  for (int k = 0; k < 40; ++k) same += other[k] == all[k];
  EXPECT_EQ(same, 0);
}

TEST(Random, CrossBuildFixture) {
  // The node suite asserts the same bits from the WASM build
  // (tests/node/random.test.mjs): identical results native and WASM. The
  // bits follow normalize(); when its rounding changes, update both lists.
  double q[8];
  random_quaternions(2024, 0, 2, q);
  const double expected[8] = {0x1.1837cec985983p-1,  -0x1.05403de70cc2dp-1, -0x1.0ee57d19a8a01p-2,
                              -0x1.377c71b25ff4dp-1, 0x1.b42cd9190f0dp-2,   0x1.88fb9c5902796p-1,
                              -0x1.2be6916bb02f1p-3, -0x1.d303047a0545ap-2};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(q[k], expected[k]) << k;
}

TEST(Random, UnitCanonicalAndHaarDistributed) {
  const std::size_t N = 200000;
  std::vector<double> q(4 * N);
  random_quaternions(7, 0, N, q.data());
  Matrix3 sum = Matrix3::Zero();
  // Rotation angles have density (1 - cos t)/pi on [0, pi] under Haar measure:
  // P(t < x) = (x - sin x)/pi. Chi-square over 20 equal-width bins.
  const int bins = 20;
  std::vector<double> count(bins, 0.0);
  for (std::size_t i = 0; i < N; ++i) {
    const Quaternion r{q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]};
    ASSERT_NEAR(std::sqrt(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z), 1.0, 2 * eps);
    ASSERT_GE(r.w, 0.0);
    sum += matrix_from_quaternion(r);
    const double t = angle_axis_from_quaternion(r).angle;
    count[std::min(bins - 1, static_cast<int>(t / pi * bins))] += 1;
  }
  // E[R] = 0; each entry has variance 1/3, so the mean's sd is sqrt(1/(3N)) ~ 0.0013.
  EXPECT_LE((sum / N).cwiseAbs().maxCoeff(), 6 * std::sqrt(1.0 / (3.0 * N)));
  double chi2 = 0;
  for (int k = 0; k < bins; ++k) {
    const double lo = pi * k / bins, hi = pi * (k + 1) / bins;
    const double expected = N * ((hi - std::sin(hi)) - (lo - std::sin(lo))) / pi;
    chi2 += (count[k] - expected) * (count[k] - expected) / expected;
  }
  EXPECT_LE(chi2, 45.3);  // chi-square, 19 degrees of freedom: P(> 45.3) = 0.0006
}

}  // namespace
}  // namespace rotcalc::test
