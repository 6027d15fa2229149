// power, slerp, the chordal mean, the second Euler solution and the nearest
// rotation, against their defining properties.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

#include "core/angle_axis.hpp"
#include "core/batch.hpp"
#include "core/euler.hpp"
#include "core/interpolation.hpp"
#include "core/matrix.hpp"
#include "core/mean.hpp"
#include "core/quaternion.hpp"
#include "fixtures.hpp"

namespace rotcalc::test {
namespace {

Quaternion aa(double angle, const Vector3& axis) { return quaternion_of(angle, axis); }

const Vector3 general = Vector3(1.0, -2.0, 3.0).normalized();
const Vector3 other = Vector3(-0.3, 0.1, 0.9).normalized();

// ---- power -----------------------------------------------------------------

// Every fixture inside one test (one ctest process, not one per fixture).
TEST(Power, PowerScalesTheAngleAboutTheSameAxis) {
  for (const Fixture& f : fixtures()) {
    SCOPED_TRACE(f.name);
    const Quaternion q = aa(f.angle, f.axis);
    for (double t : {0.0, 0.5, -1.0, 2.0, 1.0 / 3.0, -2.5}) {
      Quaternion r;
      ASSERT_EQ(power(q, t, r), Status::ok);
      // At theta = pi the canonical axis may be -axis; (t pi, -v) = (-t pi, v).
      EXPECT_LE(std::min(angle_between(r, aa(t * f.angle, f.axis)),
                         angle_between(r, aa(-t * f.angle, f.axis))),
                8 * eps * std::max(1.0, std::abs(t)))
          << "t = " << t;
    }
    Quaternion sq, half;
    ASSERT_EQ(power(q, 2.0, sq), Status::ok);
    EXPECT_LE(angle_between(sq, multiply(q, q)), 16 * eps);
    ASSERT_EQ(power(q, 0.5, half), Status::ok);
    EXPECT_LE(angle_between(multiply(half, half), q), 16 * eps);
    ASSERT_EQ(power(q, -1.0, sq), Status::ok);
    EXPECT_LE(angle_between(sq, conjugate(q)), 8 * eps);
  }
}

TEST(Power, RejectsNonFiniteAndOverflow) {
  Quaternion r;
  EXPECT_EQ(power(aa(1.0, general), NAN, r), Status::non_finite);
  EXPECT_EQ(power(aa(1.0, general), 1e308 * 10, r), Status::non_finite);
  EXPECT_EQ(power(aa(3.0, general), 1e308, r), Status::non_finite);  // t |e| overflows
}

// ---- slerp -----------------------------------------------------------------

TEST(Slerp, EndsMidpointAndConstantSpeed) {
  // Pairs from far apart to nearly a half turn apart, and nearly equal.
  const double separations[] = {2.5, 1.0, 1e-3, 1e-8, 1e-12, pi - 1e-6, pi - 1e-9};
  const Quaternion q0 = aa(0.7, other);
  for (double sep : separations) {
    const Quaternion q1 = multiply(q0, aa(sep, general));
    const double total = angle_between(q0, q1);
    Quaternion r;
    ASSERT_EQ(slerp(q0, q1, 0.0, r), Status::ok);
    EXPECT_LE(angle_between(r, q0), 4 * eps) << sep;
    ASSERT_EQ(slerp(q0, q1, 1.0, r), Status::ok);
    EXPECT_LE(angle_between(r, q1), 4 * eps) << sep;
    for (double t : {0.5, 0.25, 0.9}) {
      ASSERT_EQ(slerp(q0, q1, t, r), Status::ok);
      // Angles are measured on the stored doubles: ~1e-16 absolute each.
      EXPECT_NEAR(angle_between(q0, r), t * total, 8 * eps + 1e-12 * total) << sep << " t " << t;
      EXPECT_NEAR(angle_between(r, q1), (1 - t) * total, 8 * eps + 1e-12 * total)
          << sep << " t " << t;
      EXPECT_GT(angle_between(q0, r), 0.0) << "slerp returned the start for separation " << sep;
    }
  }
}

TEST(Slerp, ShorterArcWhateverTheSigns) {
  const Quaternion q0 = aa(0.3, general);
  const Quaternion q1 = aa(0.9, general);
  const Quaternion minus{-q1.w, -q1.x, -q1.y, -q1.z};
  Quaternion r;
  ASSERT_EQ(slerp(q0, minus, 0.5, r), Status::ok);
  EXPECT_LE(angle_between(r, aa(0.6, general)), 4 * eps);
}

TEST(Slerp, Extrapolates) {
  const Quaternion q0 = Quaternion{};
  const Quaternion q1 = aa(0.4, general);
  Quaternion r;
  ASSERT_EQ(slerp(q0, q1, 2.5, r), Status::ok);
  EXPECT_LE(angle_between(r, aa(1.0, general)), 8 * eps);
  ASSERT_EQ(slerp(q0, q1, -1.0, r), Status::ok);
  EXPECT_LE(angle_between(r, aa(-0.4, general)), 8 * eps);
}

TEST(Slerp, RejectsATSoLargeThatTheAngleOverflows) {
  // Nearly a half turn apart, the 4D angle W is about pi/2: t W overflows
  // for t above about 1.1e308. No rotation is made up (the identity was).
  const Quaternion q0 = Quaternion{};
  const Quaternion q1 = aa(pi - 1e-9, general);
  Quaternion r;
  EXPECT_EQ(slerp(q0, q1, 1.2e308, r), Status::non_finite);
  EXPECT_EQ(slerp(q0, q1, -1.2e308, r), Status::non_finite);
  // Large but finite t W is a valid, if arbitrary-looking, extrapolation.
  ASSERT_EQ(slerp(q0, q1, 1e300, r), Status::ok);
  EXPECT_NEAR(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z, 1.0, 4 * eps);
}

TEST(Slerp, ContinuousAcrossTheMidpoint) {
  // Evaluated from q0 up to t = 1/2 and from q1 above: the two halves meet.
  const Quaternion q0 = aa(0.3, other);
  const Quaternion q1 = multiply(q0, aa(2.0, general));
  Quaternion below, above;
  ASSERT_EQ(slerp(q0, q1, 0.5, below), Status::ok);
  ASSERT_EQ(slerp(q0, q1, std::nextafter(0.5, 1.0), above), Status::ok);
  EXPECT_LE(angle_between(below, above), 8 * eps);
}

// ---- chordal mean ----------------------------------------------------------

Quaternion mean_of(const std::vector<Quaternion>& qs, const std::vector<double>& w) {
  MeanSums s;
  for (std::size_t i = 0; i < qs.size(); ++i) EXPECT_EQ(add_to_mean(s, qs[i], w[i]), Status::ok);
  Quaternion m;
  EXPECT_EQ(chordal_mean(s, m), Status::ok);
  return m;
}

TEST(Mean, OfOneAndOfTwoEqualRotationsIsThatRotation) {
  for (const Fixture& f : fixtures()) {
    const Quaternion q = aa(f.angle, f.axis);
    EXPECT_LE(angle_between(mean_of({q}, {1.0}), q), 8 * eps) << f.name;
    const Quaternion minus{-q.w, -q.x, -q.y, -q.z};  // the sign of q does not matter
    EXPECT_LE(angle_between(mean_of({q, minus}, {0.3, 2.0}), q), 8 * eps) << f.name;
  }
}

TEST(Mean, SymmetricPairsAboutOneAxis) {
  // Rotations by a - d and a + d about one axis, equal weights: by symmetry
  // the mean is the rotation by a.
  for (double d : {1e-9, 0.2, 1.0, 1.5}) {
    const Quaternion m = mean_of({aa(0.8 - d, general), aa(0.8 + d, general)}, {1.0, 1.0});
    EXPECT_LE(angle_between(m, aa(0.8, general)), 8 * eps) << d;
  }
  // Four rotations by +-d about x and about y: the mean is the identity.
  const Quaternion m = mean_of({aa(0.5, Vector3::UnitX()), aa(-0.5, Vector3::UnitX()),
                                aa(0.5, Vector3::UnitY()), aa(-0.5, Vector3::UnitY())},
                               {1, 1, 1, 1});
  EXPECT_LE(angle_between(m, Quaternion{}), 8 * eps);
}

TEST(Mean, WeightScaleAndChunkingDoNotMatter) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  std::vector<double> q(4 * 50), w(50), big(50);
  for (std::size_t i = 0; i < 50; ++i) {
    const Quaternion r = aa(0.4 * n(rng), Vector3(n(rng), n(rng), n(rng)));
    q[4 * i] = r.w, q[4 * i + 1] = r.x, q[4 * i + 2] = r.y, q[4 * i + 3] = r.z;
    w[i] = std::abs(n(rng)) + 0.1;
    big[i] = w[i] * 1e306;
  }
  double one[mean_sums_size] = {}, chunked[mean_sums_size] = {}, scaled[mean_sums_size] = {};
  ASSERT_EQ(mean_accumulate(q.data(), w.data(), 50, one).status, Status::ok);
  ASSERT_EQ(mean_accumulate(q.data(), w.data(), 17, chunked).status, Status::ok);
  ASSERT_EQ(mean_accumulate(q.data() + 4 * 17, w.data() + 17, 33, chunked).status, Status::ok);
  ASSERT_EQ(mean_accumulate(q.data(), big.data(), 50, scaled).status,
            Status::ok);  // sum overflows unscaled
  double a[4], b[4], c[4];
  ASSERT_EQ(mean_finish(one, a).status, Status::ok);
  ASSERT_EQ(mean_finish(chunked, b).status, Status::ok);
  ASSERT_EQ(mean_finish(scaled, c).status, Status::ok);
  const Quaternion qa{a[0], a[1], a[2], a[3]};
  EXPECT_LE(angle_between(qa, {b[0], b[1], b[2], b[3]}), 8 * eps);
  EXPECT_LE(angle_between(qa, {c[0], c[1], c[2], c[3]}), 8 * eps);
}

TEST(Mean, MinimisesTheChordalCost) {
  // No rotation nearby has a smaller sum_i w_i ||R - R_i||_F^2.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n;
  std::vector<Quaternion> qs;
  std::vector<double> w;
  for (int i = 0; i < 7; ++i) {
    qs.push_back(aa(n(rng), Vector3(n(rng), n(rng), n(rng))));
    w.push_back(std::abs(n(rng)));
  }
  const Quaternion m = mean_of(qs, w);
  auto cost = [&](const Quaternion& q) {
    double c = 0;
    for (std::size_t i = 0; i < qs.size(); ++i)
      c += w[i] * (matrix_from_quaternion(q) - matrix_from_quaternion(qs[i])).squaredNorm();
    return c;
  };
  const double best = cost(m);
  for (int k = 0; k < 200; ++k) {
    const Quaternion nudged = multiply(aa(1e-4, Vector3(n(rng), n(rng), n(rng))), m);
    EXPECT_GE(cost(nudged), best);
  }
}

TEST(Mean, Errors) {
  MeanSums s;
  Quaternion m;
  EXPECT_EQ(chordal_mean(s, m), Status::zero_norm);  // nothing added
  EXPECT_EQ(add_to_mean(s, Quaternion{}, 0.0), Status::ok);
  EXPECT_EQ(chordal_mean(s, m), Status::zero_norm);  // only zero weights
  EXPECT_EQ(add_to_mean(s, Quaternion{}, -1.0), Status::bad_argument);
  EXPECT_EQ(add_to_mean(s, Quaternion{}, NAN), Status::non_finite);
  const double q[8] = {1, 0, 0, 0, 1, 0, 0, 0}, w[2] = {1.0, INFINITY};
  double sums[mean_sums_size] = {};
  const BatchResult r = mean_accumulate(q, w, 2, sums);
  EXPECT_EQ(r.status, Status::non_finite);
  EXPECT_EQ(r.index, 1u);
}

// ---- the second Euler solution ---------------------------------------------

Matrix3 euler_matrix(const EulerSequence& s, const Vector3& a) {
  const Matrix3 A = elementary(s.axes[0], a[0]), B = elementary(s.axes[1], a[1]),
                C = elementary(s.axes[2], a[2]);
  return s.intrinsic ? Matrix3(A * B * C) : Matrix3(C * B * A);
}

std::vector<EulerSequence> all_sequences() { return all_euler_sequences(); }

TEST(EulerAlternative, ReproducesTheRotationInTheComplementaryRange) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (const EulerSequence& s : all_sequences()) {
    for (int n = 0; n < 100; ++n) {
      Quaternion q;
      ASSERT_EQ(quaternion_from_euler(s, Vector3(u(rng), u(rng), u(rng)), q), Status::ok);
      const Matrix3 R = matrix_from_quaternion(q);
      const EulerAngles first = euler_from_quaternion(s, q);
      const EulerAngles second = alternative_euler(s, first);
      EXPECT_LE(max_abs(euler_matrix(s, second.angles), R), 8 * eps);
      EXPECT_GT((second.angles - first.angles).cwiseAbs().maxCoeff(), 1.0);  // a different triple
      EXPECT_EQ(second.gimbal_lock, first.gimbal_lock);
      for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(second.angles[k]), pi);
      if (proper_euler(s)) {
        EXPECT_LE(second.angles[1], 0.0);
      } else {
        EXPECT_GE(std::abs(second.angles[1]), pi / 2);
      }
    }
  }
}

TEST(EulerAlternative, NearAndAtGimbalLock) {
  for (const EulerSequence& s : all_sequences()) {
    const double singular = proper_euler(s) ? 0.0 : pi / 2;
    for (double d : {1e-9, 1e-12}) {  // inside the band: a second solution still exists
      const Vector3 angles(0.4, singular + (proper_euler(s) ? d : -d), -1.3);
      Quaternion q;
      ASSERT_EQ(quaternion_from_euler(s, angles, q), Status::ok);
      const EulerAngles second = alternative_euler(s, euler_from_quaternion(s, q));
      EXPECT_TRUE(second.gimbal_lock);
      EXPECT_LE(max_abs(euler_matrix(s, second.angles), matrix_from_quaternion(q)), 8 * eps);
    }
    // Exactly degenerate: one rotation about the first axis, the family is
    // one triple once the third angle is 0; the primary comes back.
    if (proper_euler(s)) {
      Quaternion q{std::cos(0.35), 0, 0, 0};
      (s.axes[0] == 0 ? q.x : s.axes[0] == 1 ? q.y : q.z) = std::sin(0.35);
      const EulerAngles first = euler_from_quaternion(s, q);
      const EulerAngles second = alternative_euler(s, first);
      EXPECT_EQ(second.angles, first.angles);
    }
  }
}

// ---- nearest rotation ------------------------------------------------------

TEST(Nearest, AngleIsTheLargestTurnBetweenMxAndRx) {
  const Matrix3 R = matrix_from_quaternion(aa(1.1, general));
  Matrix3 Q = matrix_from_quaternion(aa(0.6, other));
  const Vector3 s(2.0, 1.0, 0.5);
  const Matrix3 M = R * Q * s.asDiagonal() * Q.transpose();  // R times an SPD P
  NearestRotation n;
  ASSERT_EQ(nearest_rotation(M, n), Status::ok);
  EXPECT_LE(max_abs(n.rotation, R), 8 * eps);
  EXPECT_NEAR(n.angle, std::atan2(1.5, 2.0), 8 * eps);  // (2 - 0.5) / (2 sqrt(2 * 0.5))
  EXPECT_NEAR(n.distance, (M - R).norm(), 8 * eps);
  // By brute force: the largest angle between M x and R x over many x.
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  double largest = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vector3 x(g(rng), g(rng), g(rng));
    const Vector3 a = M * x, b = R * x;
    largest = std::max(largest, std::atan2(a.cross(b).norm(), a.dot(b)));
  }
  EXPECT_LE(largest, n.angle + 1e-12);
  EXPECT_GE(largest, n.angle - 5e-3);  // the maximisers are isolated directions
}

TEST(Nearest, ScaledRotationIsZeroAngleAndReflectionsAreRejected) {
  const Matrix3 R = matrix_from_quaternion(aa(2.0, other));
  NearestRotation n;
  ASSERT_EQ(nearest_rotation(3.0 * R, n), Status::ok);
  EXPECT_NEAR(n.angle, 0.0, 8 * eps);
  EXPECT_NEAR(n.distance, 2.0 * std::sqrt(3.0), 16 * eps);
  EXPECT_EQ(nearest_rotation(Matrix3(-R), n), Status::not_proper);
  Matrix3 nan = R;
  nan(1, 1) = NAN;
  EXPECT_EQ(nearest_rotation(nan, n), Status::non_finite);
}

}  // namespace
}  // namespace rotcalc::test
