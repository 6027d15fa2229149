// Keyframe slerp and the rotation spline (core/keyframes.hpp), against cases
// known by hand and properties that define them: keyframes are passed
// through, a constant rate is kept exactly, rate and acceleration are
// continuous at inner keyframes, the rate is the body rate vee(R^T dR/dt),
// and two keyframes give the slerp. SciPy's own numbers are compared in
// tests/node/keyframes.test.mjs, which runs SciPy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/keyframes.hpp"
#include "core/quaternion.hpp"
#include "core/rotation_vector.hpp"

namespace rotcalc::test {
namespace {

constexpr double pi = 3.14159265358979323846;

std::vector<double> about(const Vector3& axis, const std::vector<double>& angles) {
  std::vector<double> q;
  for (double a : angles) {
    Quaternion r;
    quaternion_from_rotation_vector(a * axis.normalized(), r);
    q.insert(q.end(), {r.w, r.x, r.y, r.z});
  }
  return q;
}

std::vector<double> random_keyframes(std::size_t n, unsigned seed) {
  std::vector<double> q;
  unsigned s = seed;
  auto next = [&] { s = s * 1103515245u + 12345u; return ((s >> 8) & 0xffff) / 65536.0 - 0.5; };
  for (std::size_t k = 0; k < n; ++k) {
    Quaternion r{next(), next(), next(), next()}, u;
    normalize(r, u);
    q.insert(q.end(), {u.w, u.x, u.y, u.z});
  }
  return q;
}

struct Spline {
  std::vector<double> times, q, c;
  Spline(std::vector<double> t, std::vector<double> rotations) : times(std::move(t)), q(std::move(rotations)) {
    c.resize(9 * (times.size() - 1));
    EXPECT_EQ(spline_coefficients(times.data(), q.data(), times.size(), c.data()).status, Status::ok);
  }
  std::vector<double> at(double t, int order) const {
    std::vector<double> out(order == 0 ? 4 : 3);
    EXPECT_EQ(spline_evaluate(times.data(), q.data(), c.data(), times.size(), &t, 1, order, out.data()).status, Status::ok);
    return out;
  }
};

double angle_between_q(const double* a, const double* b) {
  return angle_between(Quaternion{a[0], a[1], a[2], a[3]}, Quaternion{b[0], b[1], b[2], b[3]});
}

TEST(Keyframes, TimesMustBeAtLeastTwoFiniteAndStrictlyIncreasing) {
  const double one[] = {0.0};
  EXPECT_EQ(check_times(one, 1).status, Status::bad_argument);
  const double ok[] = {0.0, 1.0, 2.5};
  EXPECT_EQ(check_times(ok, 3).status, Status::ok);
  const double equal[] = {0.0, 1.0, 1.0};
  const BatchResult e = check_times(equal, 3);
  EXPECT_EQ(e.status, Status::bad_argument);
  EXPECT_EQ(e.index, 2u);
  const double nan[] = {0.0, NAN, 2.0};
  EXPECT_EQ(check_times(nan, 3).status, Status::non_finite);
  EXPECT_EQ(check_times(nan, 3).index, 1u);
}

TEST(Keyframes, SegmentOfTakesTheRightEndToTheNextSegmentButTheLast) {
  const double t[] = {0.0, 1.0, 2.0, 4.0};
  EXPECT_EQ(segment_of(t, 4, 0.0), 0u);
  EXPECT_EQ(segment_of(t, 4, 0.999), 0u);
  EXPECT_EQ(segment_of(t, 4, 1.0), 1u);
  EXPECT_EQ(segment_of(t, 4, 3.0), 2u);
  EXPECT_EQ(segment_of(t, 4, 4.0), 2u);
}

TEST(Keyframes, SlerpBetweenQuarterTurnsAboutZIsTheAngleInProportion) {
  // 0, 90 and 270 degrees about z at t = 0, 1, 3: at t = 2 the second segment
  // (a half turn over 2 s) is half way: 180 degrees.
  const std::vector<double> times{0.0, 1.0, 3.0};
  const std::vector<double> q = about(Vector3::UnitZ(), {0.0, pi / 2, 3 * pi / 2});
  std::vector<double> r(9);
  segment_rotation_vectors(q.data(), 3, r.data());
  EXPECT_NEAR(r[2], pi / 2, 1e-15);
  EXPECT_NEAR(r[5], pi, 1e-15);
  const double t[] = {0.5, 2.0, 3.0};
  std::vector<double> out(12);
  ASSERT_EQ(keyframe_slerp(times.data(), q.data(), r.data(), 3, t, 3, out.data()).status, Status::ok);
  EXPECT_NEAR(out[0], std::cos(pi / 8), 1e-15);  // 45 degrees
  EXPECT_NEAR(out[3], std::sin(pi / 8), 1e-15);
  EXPECT_NEAR(out[4], 0.0, 1e-15);  // 180 degrees: w = 0, z = 1
  EXPECT_NEAR(std::abs(out[7]), 1.0, 1e-15);
  EXPECT_NEAR(angle_between_q(out.data() + 8, q.data() + 8), 0.0, 1e-15);
}

TEST(Keyframes, TheSplinePassesThroughEveryKeyframe) {
  const std::vector<double> times{0.0, 0.7, 1.1, 2.0, 3.5, 3.6};
  const Spline s(times, random_keyframes(6, 7));
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_LT(angle_between_q(s.at(times[k], 0).data(), s.q.data() + 4 * k), 1e-14) << k;
  }
}

TEST(Keyframes, AConstantRateAboutOneAxisIsKeptExactly) {
  // 0.4 rad/s about (1, 2, 2)/3, keyframes at uneven times: the spline's rate
  // is that rate everywhere and its acceleration 0.
  const Vector3 axis(1.0 / 3, 2.0 / 3, 2.0 / 3);
  const std::vector<double> times{0.0, 0.5, 2.0, 2.25, 4.0};
  std::vector<double> angles;
  for (double t : times) angles.push_back(0.4 * t);
  const Spline s(times, about(axis, angles));
  for (double t : {0.1, 0.5, 1.3, 2.2, 3.9, 4.0}) {
    const std::vector<double> w = s.at(t, 1), a = s.at(t, 2);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(w[i], 0.4 * axis[i], 1e-14) << t;
      EXPECT_NEAR(a[i], 0.0, 1e-13) << t;
    }
  }
}

TEST(Keyframes, RateAndAccelerationAreContinuousAtInnerKeyframes) {
  const std::vector<double> times{0.0, 1.0, 1.5, 3.0, 4.0};
  const Spline s(times, random_keyframes(5, 11));
  for (std::size_t k = 1; k + 1 < times.size(); ++k) {
    const double before = std::nextafter(times[k], 0.0);
    for (int order : {1, 2}) {
      const std::vector<double> left = s.at(before, order), right = s.at(times[k], order);
      // The rate is continuous by construction; the acceleration as far as
      // the iteration goes (it stops, as SciPy's, when the rates move by
      // under 1e-9, or after 10 passes): SciPy's own spline on such
      // keyframes jumps by up to 1e-6 relative (measured with SciPy 1.10).
      const double tolerance = order == 1 ? 1e-12 : 1e-4;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(left[i], right[i], tolerance * (1 + std::abs(right[i]))) << k << " order " << order;
    }
  }
}

TEST(Keyframes, TheRateIsTheBodyRateOfTheRotation) {
  // w = vee(R^T dR/dt): from q(t) by a central difference, q^-1 dq/dt = w/2 (as a quaternion).
  const std::vector<double> times{0.0, 1.0, 2.0, 3.0};
  const Spline s(times, random_keyframes(4, 3));
  const double h = 1e-6;
  for (double t : {0.3, 1.4, 2.8}) {
    std::vector<double> a = s.at(t - h, 0), b = s.at(t + h, 0), m = s.at(t, 0);
    const Quaternion qa{a[0], a[1], a[2], a[3]}, qm{m[0], m[1], m[2], m[3]};
    Quaternion qb{b[0], b[1], b[2], b[3]};
    if (qa.w * qb.w + qa.x * qb.x + qa.y * qb.y + qa.z * qb.z < 0) qb = {-qb.w, -qb.x, -qb.y, -qb.z};
    Quaternion qmm = qm;
    if (qa.w * qm.w + qa.x * qm.x + qa.y * qm.y + qa.z * qm.z < 0) qmm = {-qm.w, -qm.x, -qm.y, -qm.z};
    const Quaternion d{(qb.w - qa.w) / (2 * h), (qb.x - qa.x) / (2 * h), (qb.y - qa.y) / (2 * h), (qb.z - qa.z) / (2 * h)};
    const Quaternion body = multiply(conjugate(qmm), d);
    const std::vector<double> w = s.at(t, 1);
    EXPECT_NEAR(2 * body.x, w[0], 1e-7);
    EXPECT_NEAR(2 * body.y, w[1], 1e-7);
    EXPECT_NEAR(2 * body.z, w[2], 1e-7);
  }
}

TEST(Keyframes, TwoKeyframesGiveTheSlerp) {
  const std::vector<double> times{1.0, 3.0};
  const std::vector<double> q = random_keyframes(2, 5);
  const Spline s(times, q);
  std::vector<double> r(3), out(4);
  segment_rotation_vectors(q.data(), 2, r.data());
  for (double t : {1.0, 1.3, 2.0, 2.9, 3.0}) {
    ASSERT_EQ(keyframe_slerp(times.data(), q.data(), r.data(), 2, &t, 1, out.data()).status, Status::ok);
    EXPECT_LT(angle_between_q(s.at(t, 0).data(), out.data()), 1e-15) << t;
    const std::vector<double> w = s.at(t, 1);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(w[i], r[i] / 2.0, 1e-15);
  }
}

TEST(Keyframes, TheSplineEvaluatesItsCubicAsIfInTwiceThePrecision) {
  // Close keyframes far apart in rotation give large rates, whose cubic
  // terms cancel to a much smaller p (here |terms| ~ 400, |p| up to 10):
  // plain Horner in double is off by up to 13 eps |p| there. The spline's
  // rotation must be q_k exp(p) with p the cubic evaluated in long double
  // (64-bit significand) and rounded, to an ulp or two of |p|.
  double worst = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Spline sp({0.0, 0.05, 0.9, 0.95, 2.0, 2.02}, random_keyframes(6, seed));
    for (int j = 0; j <= 200; ++j) {
      const double t = 2.02 * j / 200.0;
      const std::size_t k = segment_of(sp.times.data(), sp.times.size(), t);
      const long double s = static_cast<long double>(t - sp.times[k]);
      const double* c = sp.c.data() + 9 * k;
      Vector3 p;
      for (int d = 0; d < 3; ++d) {
        const long double v = ((static_cast<long double>(c[d]) * s + c[3 + d]) * s + c[6 + d]) * s;
        p[d] = static_cast<double>(v);
      }
      Quaternion e, r;
      quaternion_from_rotation_vector(p, e);
      const double* qk = sp.q.data() + 4 * k;
      normalize(multiply(Quaternion{qk[0], qk[1], qk[2], qk[3]}, e), r);
      r = canonical(r);
      const std::vector<double> got = sp.at(t, 0);
      const double ref[4] = {r.w, r.x, r.y, r.z};
      worst = std::max(worst, angle_between_q(got.data(), ref) / (2.220446049250313e-16 * std::max(1.0, p.norm())));
    }
  }
  EXPECT_LE(worst, 2.0);
}

TEST(Keyframes, NonFiniteTimesAndBadOrdersAreRefused) {
  const Spline s({0.0, 1.0, 2.0}, random_keyframes(3, 1));
  const double t = NAN;
  std::vector<double> out(4);
  EXPECT_EQ(spline_evaluate(s.times.data(), s.q.data(), s.c.data(), 3, &t, 1, 0, out.data()).status, Status::non_finite);
  const double ok = 0.5;
  EXPECT_EQ(spline_evaluate(s.times.data(), s.q.data(), s.c.data(), 3, &ok, 1, 3, out.data()).status, Status::bad_argument);
}

}  // namespace
}  // namespace rotcalc::test
