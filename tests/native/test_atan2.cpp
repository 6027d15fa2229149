// fast_atan2 against a higher-precision reference (long double atan2l):
// within 1.5 ulps everywhere, fdlibm's accuracy (atan of the rounded
// quotient y/x, itself within an ulp: measured up to 1.2 ulps), and equal to
// std::atan2 on the special values it hands over (zeros, infinities, NaN,
// extreme ratios).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/atan2.hpp"

namespace rotcalc::test {
namespace {

// |r - reference| in units of the last place of the double nearest the reference.
double ulps(double r, long double reference) {
  const double nearest = static_cast<double>(reference);
  const double ulp = std::nextafter(std::abs(nearest), INFINITY) - std::abs(nearest);
  return static_cast<double>(std::abs(static_cast<long double>(r) - reference) / ulp);
}

void expect_within_fdlibm_accuracy(double y, double x) {
  const long double reference = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
  EXPECT_LT(ulps(fast_atan2(y, x), reference), 1.5) << "y = " << y << ", x = " << x;
}

TEST(FastAtan2, RandomPointsInEveryQuadrantAndScale) {
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-40.0, 40.0);
  for (int k = 0; k < 200000; ++k) {
    const double y = unit(rng), x = unit(rng);
    expect_within_fdlibm_accuracy(y, x);
    expect_within_fdlibm_accuracy(y * std::exp2(exponent(rng)), x);  // ratios from 2^-41 to 2^41
  }
}

TEST(FastAtan2, AtAndAroundTheIntervalBoundaries) {
  // fdlibm switches its reduction at |y/x| = 7/16, 11/16, 19/16, 39/16.
  for (double t : {0.4375, 0.6875, 1.0, 1.1875, 2.4375}) {
    for (double s : {t, std::nextafter(t, 0.0), std::nextafter(t, 4.0)}) {
      for (double sy : {1.0, -1.0}) {
        for (double sx : {1.0, -1.0}) {
          expect_within_fdlibm_accuracy(sy * s, sx * 1.0);
          expect_within_fdlibm_accuracy(sy * 1.0, sx * s);
        }
      }
    }
  }
}

TEST(FastAtan2, SpecialValuesAreStdAtan2s) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-300, -1e300, inf, -inf, 5e-324};
  for (double y : values) {
    for (double x : values) {
      const double r = fast_atan2(y, x), s = std::atan2(y, x);
      EXPECT_EQ(r, s) << "y = " << y << ", x = " << x;
      EXPECT_EQ(std::signbit(r), std::signbit(s)) << "y = " << y << ", x = " << x;
    }
  }
  EXPECT_TRUE(std::isnan(fast_atan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(fast_atan2(1.0, nan)));
}

}  // namespace
}  // namespace rotcalc::test
