// The shortest rotation between two vectors and the least-squares rotation
// between two sets (Wahba / Kabsch), against their definitions.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

#include "core/align.hpp"
#include "core/angle_axis.hpp"
#include "core/batch.hpp"
#include "core/quaternion.hpp"
#include "fixtures.hpp"

namespace rotcalc::test {
namespace {

Quaternion aa(double angle, const Vector3& axis) { return quaternion_of(angle, axis); }

// ---- rotation_between_vectors ----------------------------------------------

// Eigen's normalized() underflows for |v| ~ 1e-300: scale first.
Vector3 unit(const Vector3& v) { return (v / v.cwiseAbs().maxCoeff()).normalized(); }

void expect_takes(const Vector3& from, const Vector3& to, double tol) {
  Quaternion q;
  ASSERT_EQ(rotation_between_vectors(from, to, q), Status::ok)
      << from.transpose() << " -> " << to.transpose();
  const Vector3 u = unit(from), v = unit(to);
  EXPECT_LE((rotate(q, u) - v).norm(), tol) << from.transpose() << " -> " << to.transpose();
  // Least angle: the angle between the two directions, no more.
  const double angle = 2.0 * std::atan2((u - v).norm(), (u + v).norm());
  EXPECT_NEAR(angle_axis_from_quaternion(q).angle, angle, 8 * eps) << from.transpose();
}

TEST(TwoVectors, TakesFromToToForEveryFixture) {
  const Vector3 a = Vector3(0.3, -1.2, 2.5);
  for (const Fixture& f : fixtures()) {
    // The fixture rotation applied to a vector perpendicular to its axis
    // turns it by exactly the fixture angle; a general vector by less.
    const Vector3 p = f.axis.unitOrthogonal();
    expect_takes(p, rotate(aa(f.angle, f.axis), p), 8 * eps);
    expect_takes(a, rotate(aa(f.angle, f.axis), a), 8 * eps);
  }
}

TEST(TwoVectors, ParallelAntiParallelAndNearlySo) {
  const Vector3 u = Vector3(1, 2, 3);
  expect_takes(u, 5 * u, 4 * eps);
  Quaternion q;
  ASSERT_EQ(rotation_between_vectors(u, 5 * u, q), Status::ok);
  EXPECT_EQ(q.w, 1.0);
  // Exactly anti-parallel: a half turn about an axis perpendicular to u.
  for (const Vector3& v :
       {Vector3(1, 2, 3), Vector3(1, 0, 0), Vector3(0, 0, -2), Vector3(1e-300, 0, 1e-300)}) {
    ASSERT_EQ(rotation_between_vectors(v, -v, q), Status::ok);
    EXPECT_NEAR(std::abs(q.w), 0.0, eps);
    EXPECT_LE((rotate(q, unit(v)) + unit(v)).norm(), 4 * eps);
  }
  // Nearly anti-parallel and nearly parallel, by 1e-6 ... 1e-15 rad.
  const Vector3 n = u.unitOrthogonal();
  for (double d : {1e-6, 1e-9, 1e-12, 1e-15}) {
    const Vector3 w = u.normalized();
    expect_takes(w, std::cos(d) * w + std::sin(d) * n, 4 * eps);
    expect_takes(w, -std::cos(d) * w + std::sin(d) * n, 4 * eps);
  }
  // Tiny and huge magnitudes.
  expect_takes(1e-300 * u, 1e300 * Vector3(-1, 0, 2), 8 * eps);
}

TEST(TwoVectors, Errors) {
  Quaternion q;
  int which = -1;
  EXPECT_EQ(rotation_between_vectors(Vector3::Zero(), Vector3::UnitX(), q, &which),
            Status::zero_norm);
  EXPECT_EQ(which, 0);
  EXPECT_EQ(rotation_between_vectors(Vector3::UnitX(), Vector3::Zero(), q, &which),
            Status::zero_norm);
  EXPECT_EQ(which, 1);
  EXPECT_EQ(rotation_between_vectors(Vector3(NAN, 0, 0), Vector3::UnitX(), q, &which),
            Status::non_finite);
  EXPECT_EQ(which, 0);
}

// ---- align -----------------------------------------------------------------

struct Fit {
  Alignment a;
  double rmsd, rssd;
  Status status;
};

Fit align(const std::vector<Vector3>& a, const std::vector<Vector3>& b,
          const std::vector<double>& w) {
  AlignmentSums S;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(add_pair(S, a[i], b[i], w[i]), Status::ok);
  Fit f;
  f.status = solve_alignment(S, f.a);
  double residual = 0;
  if (f.status == Status::ok)
    for (std::size_t i = 0; i < a.size(); ++i)
      add_residual(S, f.a.rotation, a[i], b[i], w[i], residual);
  f.rmsd = rmsd(S, residual);
  f.rssd = rssd(S, residual);
  return f;
}

TEST(Align, NoiseFreeRecoversTheRotationWithZeroRmsd) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n;
  for (const Fixture& f : fixtures()) {
    const Quaternion R = aa(f.angle, f.axis);
    std::vector<Vector3> a, b;
    std::vector<double> w;
    for (int i = 0; i < 6; ++i) {
      b.emplace_back(n(rng), n(rng), n(rng));
      a.push_back(rotate(R, b.back()));  // a = R b: b is mapped onto a
      w.push_back(0.5 + std::abs(n(rng)));
    }
    const Fit fit = align(a, b, w);
    ASSERT_EQ(fit.status, Status::ok);
    EXPECT_TRUE(fit.a.determined);
    EXPECT_LE(angle_between(fit.a.rotation, R), 64 * eps) << f.name;
    EXPECT_LE(fit.rmsd, 32 * eps) << f.name;
    EXPECT_TRUE(fit.a.has_sensitivity);
  }
}

TEST(Align, NeverAReflection) {
  // b mirrored through a plane: the best proper rotation, det +1, with a
  // non-zero residual.
  std::vector<Vector3> b = {Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)};
  std::vector<Vector3> a = {Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, -1)};
  const Fit fit = align(a, b, {1, 1, 1});
  ASSERT_EQ(fit.status, Status::ok);
  const Matrix3 R = matrix_from_quaternion(fit.a.rotation);
  EXPECT_NEAR(R.determinant(), 1.0, 8 * eps);
  // Loss of any proper rotation here: sum |a_i - R b_i|^2 = 6 - 2 trace(R^T B),
  // B = diag(1, 1, -1), so the optimum is trace = 1 (R = I, or a half turn
  // about z ... all tie); rmsd^2 = (6 - 2) / 3.
  EXPECT_NEAR(fit.rmsd, std::sqrt(4.0 / 3.0), 8 * eps);
}

TEST(Align, OnePairAndParallelPairsGiveTheLeastAngleRotation) {
  const Vector3 b(1, 2, 3), a(-2, 0.5, 1);
  Fit fit = align({a}, {b}, {1.0});
  ASSERT_EQ(fit.status, Status::ok);
  EXPECT_FALSE(fit.a.determined);
  EXPECT_FALSE(fit.a.has_sensitivity);
  Quaternion shortest;
  ASSERT_EQ(rotation_between_vectors(b, a, shortest), Status::ok);
  EXPECT_LE(angle_between(fit.a.rotation, shortest), 16 * eps);
  // Anti-parallel single pair: a half turn, never a reflection.
  fit = align({-b}, {b}, {1.0});
  ASSERT_EQ(fit.status, Status::ok);
  EXPECT_LE((rotate(fit.a.rotation, b) + b).norm(), 32 * eps);
  EXPECT_NEAR(fit.rmsd, 0.0, 32 * eps);
  // Several pairs, all b parallel (some reversed), all a along one direction.
  fit = align({2 * a, -a, 3 * a}, {b, -0.5 * b, 2 * b}, {1, 2, 3});
  ASSERT_EQ(fit.status, Status::ok);
  EXPECT_LE(angle_between(fit.a.rotation, shortest), 16 * eps);
}

TEST(Align, ScaleAndChunkingDoNotChangeTheRotation) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> n;
  const Quaternion R = aa(2.2, Vector3(1, 1, -1));
  const std::size_t N = 40;
  std::vector<double> a(3 * N), b(3 * N), w(N), a_big(3 * N), b_big(3 * N), w_big(N);
  std::vector<double> a_small(3 * N), b_small(3 * N);
  for (std::size_t i = 0; i < N; ++i) {
    const Vector3 bi(n(rng), n(rng), n(rng));
    const Vector3 ai = rotate(R, bi) + 0.01 * Vector3(n(rng), n(rng), n(rng));  // noisy
    for (int k = 0; k < 3; ++k) {
      a[3 * i + k] = ai[k], b[3 * i + k] = bi[k];
      a_big[3 * i + k] = 1e200 * ai[k], b_big[3 * i + k] = 1e200 * bi[k];
      a_small[3 * i + k] = 1e-150 * ai[k], b_small[3 * i + k] = 1e-150 * bi[k];
    }
    w[i] = 1.0 + std::abs(n(rng));
    w_big[i] = 1e300 * w[i];
  }
  double one[align_sums_size] = {}, chunked[align_sums_size] = {}, big[align_sums_size] = {},
         small[align_sums_size] = {};
  ASSERT_EQ(align_accumulate(a.data(), b.data(), w.data(), N, one).status, Status::ok);
  ASSERT_EQ(align_accumulate(a.data(), b.data(), w.data(), 13, chunked).status, Status::ok);
  ASSERT_EQ(align_accumulate(a.data() + 39, b.data() + 39, w.data() + 13, N - 13, chunked).status,
            Status::ok);
  ASSERT_EQ(align_accumulate(a_big.data(), b_big.data(), w_big.data(), N, big).status, Status::ok);
  ASSERT_EQ(align_accumulate(a_small.data(), b_small.data(), w.data(), N, small).status,
            Status::ok);
  double o1[15], o2[15], o3[15], o4[15];
  ASSERT_EQ(align_solve(one, o1).status, Status::ok);
  ASSERT_EQ(align_solve(chunked, o2).status, Status::ok);
  ASSERT_EQ(align_solve(big, o3).status, Status::ok);
  ASSERT_EQ(align_solve(small, o4).status, Status::ok);
  const Quaternion q1{o1[0], o1[1], o1[2], o1[3]};
  EXPECT_LE(angle_between(q1, {o2[0], o2[1], o2[2], o2[3]}), 16 * eps);
  EXPECT_LE(angle_between(q1, {o3[0], o3[1], o3[2], o3[3]}), 16 * eps);
  EXPECT_LE(angle_between(q1, R), 0.01);  // the noise is 1 %
  align_residuals(a.data(), b.data(), w.data(), N, o1, one);
  align_residuals(a_big.data(), b_big.data(), w_big.data(), N, o3, big);
  const double r1 = align_rmsd(one), r3 = align_rmsd(big);
  EXPECT_NEAR(r3 / 1e200, r1, 1e-12 * r1);
  // rmsd by its definition, computed directly.
  double num = 0, den = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const Vector3 ai(a[3 * i], a[3 * i + 1], a[3 * i + 2]),
        bi(b[3 * i], b[3 * i + 1], b[3 * i + 2]);
    num += w[i] * (ai - rotate(q1, bi)).squaredNorm();
    den += w[i];
  }
  EXPECT_NEAR(r1, std::sqrt(num / den), 1e-13);
  // The sensitivity scales as 1/|v|^2 and not with the weights' scale: with
  // vectors 1e-150 as large (whose unscaled zeta, ~1e-900, would underflow)
  // it is 1e300 times larger.
  ASSERT_EQ(o1[5], 1.0);
  ASSERT_EQ(o4[5], 1.0);
  for (int k = 0; k < 9; ++k)
    EXPECT_NEAR(o4[6 + k] * 1e-300, o1[6 + k], 1e-12 * std::abs(o1[6 + k]));
  EXPECT_LE(angle_between(q1, {o4[0], o4[1], o4[2], o4[3]}), 16 * eps);
}

TEST(Align, SensitivityMatchesMarkleysFormulaByHand) {
  // Three orthogonal unit pairs, a = b, unit weights: B = I, s = (1, 1, 1),
  // zeta = 8, kappa = 3, mean(w) = 1: sensitivity = (3 I + I) / 8 = I / 2.
  const Fit fit = align({Vector3::UnitX(), Vector3::UnitY(), Vector3::UnitZ()},
                        {Vector3::UnitX(), Vector3::UnitY(), Vector3::UnitZ()}, {1, 1, 1});
  ASSERT_TRUE(fit.a.has_sensitivity);
  EXPECT_LE(max_abs(fit.a.sensitivity, 0.5 * Matrix3::Identity()), 8 * eps);
}

TEST(Align, Errors) {
  AlignmentSums S;
  Alignment out;
  EXPECT_EQ(solve_alignment(S, out), Status::zero_norm);  // nothing added
  EXPECT_EQ(add_pair(S, Vector3::Zero(), Vector3::UnitX(), 1.0), Status::ok);
  EXPECT_EQ(solve_alignment(S, out), Status::zero_norm);  // only a zero vector
  EXPECT_EQ(add_pair(S, Vector3::UnitX(), Vector3::UnitX(), 0.0), Status::ok);
  EXPECT_EQ(solve_alignment(S, out), Status::zero_norm);  // only a zero weight
  EXPECT_EQ(add_pair(S, Vector3::UnitX(), Vector3::UnitX(), -1.0), Status::bad_argument);
  EXPECT_EQ(add_pair(S, Vector3::UnitX(), Vector3::UnitX(), NAN), Status::non_finite);
  EXPECT_EQ(add_pair(S, Vector3(0, INFINITY, 0), Vector3::UnitX(), 1.0), Status::non_finite);
  EXPECT_EQ(add_pair(S, Vector3::UnitX(), Vector3::UnitY(), 1.0), Status::ok);
  EXPECT_EQ(solve_alignment(S, out), Status::ok);  // now there is one pair of directions
}

// ---- a primary pair (weight +infinity), as SciPy 1.15 -----------------------

const double inf = INFINITY;

Matrix3 rows(std::initializer_list<double> m) {
  Matrix3 R;
  auto it = m.begin();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = *it++;
  return R;
}

TEST(AlignPrimary, SciPysConstrainedCases) {
  // SciPy 1.15's test_align_vectors_align_constrain, numbers as data: the
  // primary +x of b onto +y of a, then the turn about it that takes the
  // secondary's residual +y onto +z.
  const Matrix3 expected = rows({0, 0, 1, 1, 0, 0, 0, 1, 0});
  Fit fit = align({{0, 1, 0}, {0, 1, 1}}, {{1, 0, 0}, {1, 1, 0}}, {inf, 1});
  ASSERT_EQ(fit.status, Status::ok);
  EXPECT_TRUE(fit.a.determined);
  EXPECT_FALSE(fit.a.has_sensitivity);
  EXPECT_LE(max_abs(matrix_from_quaternion(fit.a.rotation), expected), 1e-15);
  EXPECT_LE(fit.rssd, 1e-15);
  // An inexact secondary: R b_1 = (0, 1, 2), a_1 = (0, 1, 1): rssd 1.
  fit = align({{0, 1, 0}, {0, 1, 1}}, {{1, 0, 0}, {1, 2, 0}}, {inf, 1});
  EXPECT_LE(max_abs(matrix_from_quaternion(fit.a.rotation), expected), 1e-15);
  EXPECT_NEAR(fit.rssd, 1.0, 4 * eps);
  EXPECT_NEAR(fit.rmsd, 1.0, 4 * eps);  // one finite weight of 1
  // Random-looking vectors: SciPy's rssd 1.3101595297515016; worked to 50
  // digits (the best turn's closed form, below) it is 1.31015952975150262777,
  // which both round within 5 ulp.
  const Vector3 a0(-1, 3, 2), b0(1, 2, 3);
  fit = align({a0, {1, -1, 2}}, {b0, {-2, 3, -1}}, {inf, 1});
  EXPECT_NEAR(fit.rssd, 1.3101595297515016, 4e-15);
  EXPECT_NEAR(fit.rssd, 1.31015952975150262777, 2e-15);
  EXPECT_LE((rotate(fit.a.rotation, b0) - a0).norm(), 4 * eps * a0.norm());
}

TEST(AlignPrimary, SciPysParallelAndAntiParallelCases) {
  // test_align_vectors_parallel: the secondary b along the primary b leaves
  // the turn free; the least-angle rotation, as a single pair.
  Fit fit = align({{1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 1, 0}}, {inf, 1});
  EXPECT_FALSE(fit.a.determined);
  EXPECT_LE(max_abs(matrix_from_quaternion(fit.a.rotation), rows({0, 1, 0, -1, 0, 0, 0, 0, 1})), 1e-15);
  fit = align({{1, 0, 0}}, {{0, 1, 0}}, {1});
  EXPECT_LE(max_abs(matrix_from_quaternion(fit.a.rotation), rows({0, 1, 0, -1, 0, 0, 0, 0, 1})), 1e-15);
  fit = align({{1, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 0, 0}}, {inf, 1});
  EXPECT_LE(max_abs(matrix_from_quaternion(fit.a.rotation), Matrix3::Identity()), 1e-15);
  // test_align_vectors_antiparallel: exact half turns, primary aligned.
  const Vector3 cases[3][2] = {{{1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {0, 1, 0}}};
  for (const auto& c : cases) {
    fit = align({c[0], c[1]}, {-c[0], c[1]}, {inf, 1});
    EXPECT_NEAR(angle_axis_from_quaternion(fit.a.rotation).angle, pi, 4 * eps);
    EXPECT_LE((rotate(fit.a.rotation, -c[0]) - c[0]).norm(), 4 * eps);
    EXPECT_LE((rotate(fit.a.rotation, c[1]) - c[1]).norm(), 4 * eps);  // the secondary too
  }
}

TEST(AlignPrimary, TheSecondaryTurnByHand) {
  // Primary z -> z; secondaries x -> Rz(alpha_i) x with weights w_i (and
  // components along z, which the turn about z cannot change): the best turn
  // is Rz(phi), phi = atan2(sum w sin alpha, sum w cos alpha).
  const double a1 = 0.3, a2 = 1.1, w1 = 2, w2 = 5;
  Fit fit = align({{0, 0, 2}, {std::cos(a1), std::sin(a1), 7}, {3 * std::cos(a2), 3 * std::sin(a2), -1}},
                  {{0, 0, 0.5}, {1, 0, 4}, {3, 0, 2}}, {inf, w1, w2 / 9});  // w2 / 9: the projections have length 3
  const double phi = std::atan2(w1 * std::sin(a1) + w2 * std::sin(a2), w1 * std::cos(a1) + w2 * std::cos(a2));
  EXPECT_LE(angle_between(fit.a.rotation, aa(phi, Vector3::UnitZ())), 4 * eps);
  // One secondary whose projection turns by exactly alpha: R = Rz(alpha).
  fit = align({{0, 0, 1}, {std::cos(a2), std::sin(a2), 0}}, {{0, 0, 1}, {1, 0, 0}}, {inf, 1});
  EXPECT_LE(angle_between(fit.a.rotation, aa(a2, Vector3::UnitZ())), 4 * eps);
  EXPECT_LE(fit.rssd, 4 * eps);
}

TEST(AlignPrimary, PrimaryExactSecondaryOptimalInThePlane) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vector3> a, b;
    std::vector<double> w;
    for (int i = 0; i < 4; ++i) {
      a.emplace_back(n(rng), n(rng), n(rng));
      b.emplace_back(n(rng), n(rng), n(rng));
      w.push_back(i == 0 ? inf : 0.5 + std::abs(n(rng)));
    }
    const Fit fit = align(a, b, w);
    ASSERT_EQ(fit.status, Status::ok);
    EXPECT_TRUE(fit.a.determined);
    // The primary directions aligned to 1e-15.
    EXPECT_LE((rotate(fit.a.rotation, unit(b[0])) - unit(a[0])).norm(), 1e-15) << trial;
    // Among the rotations that keep the primary aligned, R_t = Rot(t, a_0) R,
    // the loss is least at t = 0: its derivative is 0 and it grows both ways.
    auto loss = [&](double t) {
      const Quaternion q = multiply(aa(t, unit(a[0])), fit.a.rotation);
      double sum = 0;
      for (int i = 1; i < 4; ++i) sum += w[i] * (a[i] - rotate(q, b[i])).squaredNorm();
      return sum;
    };
    const double h = 1e-4, l0 = loss(0);
    EXPECT_GT(loss(h), l0);
    EXPECT_GT(loss(-h), l0);
    EXPECT_LE(std::abs(loss(h) - loss(-h)), 1e-9 * l0) << trial;  // f'(0) = 0
    EXPECT_NEAR(fit.rssd, std::sqrt(l0), 1e-13 * std::sqrt(l0));
    // A huge finite weight on the same pair gives nearly the same rotation
    // (SciPy's test_align_vectors_near_inf, 1e10 against inf to 1e-4).
    w[0] = 1e10;
    EXPECT_LE(angle_between(align(a, b, w).a.rotation, fit.a.rotation), 1e-4);
  }
}

TEST(AlignPrimary, OnlyThePrimaryAndErrors) {
  // The primary pair alone (others of weight 0): the least-angle rotation,
  // nothing to measure the residual by.
  Fit fit = align({{1, 2, 3}, {1, 0, 0}}, {{-3, 1, 2}, {0, 1, 0}}, {inf, 0});
  ASSERT_EQ(fit.status, Status::ok);
  EXPECT_FALSE(fit.a.determined);
  Quaternion shortest;
  ASSERT_EQ(rotation_between_vectors(Vector3(-3, 1, 2), Vector3(1, 2, 3), shortest), Status::ok);
  EXPECT_LE(angle_between(fit.a.rotation, shortest), 2 * eps);
  EXPECT_EQ(fit.rmsd, 0.0);
  EXPECT_EQ(fit.rssd, 0.0);
  // One finite pair: the same rotation; rssd keeps its weight, as SciPy.
  fit = align({{2, 0, 0}}, {{0, 1, 0}}, {4});
  EXPECT_NEAR(fit.rmsd, 1.0, 2 * eps);
  EXPECT_NEAR(fit.rssd, 2.0, 4 * eps);
  EXPECT_FALSE(fit.a.has_sensitivity);

  AlignmentSums S;
  EXPECT_EQ(add_pair(S, Vector3::Zero(), Vector3::UnitX(), inf), Status::zero_norm);
  EXPECT_EQ(add_pair(S, Vector3::UnitX(), Vector3::Zero(), inf), Status::zero_norm);
  EXPECT_EQ(add_pair(S, Vector3::UnitX(), Vector3::UnitY(), -inf), Status::bad_argument);
  EXPECT_EQ(S.count, 0.0);  // unchanged
  EXPECT_EQ(add_pair(S, Vector3::UnitX(), Vector3::UnitY(), inf), Status::ok);
  EXPECT_EQ(add_pair(S, Vector3::UnitY(), Vector3::UnitZ(), inf), Status::bad_argument);  // a second
  EXPECT_EQ(S.count, 1.0);
}

}  // namespace
}  // namespace rotcalc::test
