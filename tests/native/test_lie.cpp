// hat, vee, exp, log and the SO(3) Jacobians, against their defining
// identities and a finite-difference check of d exp.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

#include "core/batch.hpp"
#include "core/lie.hpp"
#include "core/rotation_vector.hpp"
#include "fixtures.hpp"

namespace rotcalc::test {
namespace {

Matrix3 J(JacobianKind k, const Vector3& e) {
  Matrix3 out;
  EXPECT_EQ(jacobian(k, e, out), Status::ok) << e.transpose();
  return out;
}

Matrix3 expm(const Vector3& e) {
  Matrix3 R;
  EXPECT_EQ(exp_map(e, R), Status::ok);
  return R;
}

// Rotation vectors on both sides of the t = 0.1 branch and across scales.
std::vector<Vector3> samples() {
  std::vector<Vector3> out;
  const Vector3 v = Vector3(1.0, -2.0, 3.0).normalized();
  for (double t : {0.0, 1e-300, 1e-12, 1e-6, 1e-3, 0.05, 0.0999999, 0.1, 0.1000001, 0.5, 1.0, 2.0,
                   3.0, 3.14159, 4.0, 6.0})
    out.push_back(t * v);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n;
  for (int i = 0; i < 30; ++i) out.push_back(Vector3(n(rng), n(rng), n(rng)));
  return out;
}

TEST(Lie, HatAndVee) {
  const Vector3 e(0.3, -1.2, 2.5), w(-0.7, 0.4, 1.9);
  EXPECT_LE((hat(e) * w - e.cross(w)).norm(), 2 * eps);  // [e]x w = e x w, eq. 1.7
  EXPECT_EQ(vee(hat(e)), e);
  Matrix3 M = hat(e);
  M += Matrix3::Identity() * 5 +
       Vector3(1, 2, 3) * Vector3(1, 2, 3).transpose();  // a symmetric part
  EXPECT_LE((vee(M) - e).norm(), 2 * eps);
}

TEST(Lie, ExpAndLogInvertEachOther) {
  for (const Vector3& e : samples()) {
    if (e.norm() >= pi) continue;
    Vector3 back;
    ASSERT_EQ(log_map(expm(e), 1e-6, back), Status::ok);
    EXPECT_LE((back - e).norm(), 16 * eps * std::max(1.0, e.norm())) << e.transpose();
    EXPECT_LE((expm(e) - matrix_exp(e)).cwiseAbs().maxCoeff(), 8 * eps);  // the chapter's eq. 1.54
  }
  Matrix3 reflection = -Matrix3::Identity();
  Vector3 e;
  EXPECT_EQ(log_map(reflection, 1e-6, e), Status::not_proper);
}

TEST(Lie, JacobianIdentities) {
  for (const Vector3& e : samples()) {
    const Matrix3 Jl = J(JacobianKind::left, e), Jr = J(JacobianKind::right, e);
    const Matrix3 Jli = J(JacobianKind::left_inverse, e), Jri = J(JacobianKind::right_inverse, e);
    const double s = std::max(1.0, e.squaredNorm());
    EXPECT_LE(max_abs(Jl, expm(e) * Jr), 16 * eps * s) << e.transpose();  // J_l = R J_r
    EXPECT_LE(max_abs(J(JacobianKind::left, -e), Jr), 4 * eps * s)
        << e.transpose();  // J_l(-e) = J_r(e)
    EXPECT_LE(max_abs(Jl.transpose(), Jr), 4 * eps * s);
    EXPECT_LE(max_abs(Jl * Jli, Matrix3::Identity()), 64 * eps * s) << e.transpose();
    EXPECT_LE(max_abs(Jr * Jri, Matrix3::Identity()), 64 * eps * s) << e.transpose();
    EXPECT_LE((Jl * e - e).norm(), 8 * eps * std::max(1.0, e.norm()));  // J e = e: [e]x e = 0
  }
}

TEST(Lie, SmallAngleLimits) {
  // At e = 0 every Jacobian is I; to first order J_l = I + [e]x/2.
  for (JacobianKind k : {JacobianKind::left, JacobianKind::right, JacobianKind::left_inverse,
                         JacobianKind::right_inverse})
    EXPECT_EQ(J(k, Vector3::Zero()), Matrix3::Identity());
  const Vector3 e(1e-9, -2e-9, 3e-9);
  // The next terms are B [e]x^2 and C [e]x^2, of size |e|^2/6 and |e|^2/12.
  EXPECT_LE(max_abs(J(JacobianKind::left, e), Matrix3::Identity() + 0.5 * hat(e)),
            e.squaredNorm() / 6);
  EXPECT_LE(max_abs(J(JacobianKind::left_inverse, e), Matrix3::Identity() - 0.5 * hat(e)),
            e.squaredNorm() / 12);
}

TEST(Lie, LeftJacobianIsTheDerivativeOfExp) {
  // exp([e + h d_k]x) exp([e]x)^T = exp([h J_l d_k]x) + O(h^2): central
  // differences of exp give hat(J_l column k); the right Jacobian likewise
  // from exp([e]x)^T exp([e + h d_k]x).
  const double h = 1e-5;
  for (const Vector3& e : samples()) {
    const Matrix3 R = expm(e);
    const Matrix3 Jl = J(JacobianKind::left, e), Jr = J(JacobianKind::right, e);
    for (int k = 0; k < 3; ++k) {
      const Vector3 d = Vector3::Unit(k);
      const Matrix3 dR = (expm(e + h * d) - expm(e - h * d)) / (2 * h);
      const Vector3 left = vee(dR * R.transpose()), right = vee(R.transpose() * dR);
      EXPECT_LE((left - Jl.col(k)).norm(), 1e-9) << e.transpose() << " k " << k;
      EXPECT_LE((right - Jr.col(k)).norm(), 1e-9) << e.transpose() << " k " << k;
    }
  }
}

TEST(Lie, BranchesAgreeAtTheThreshold) {
  const Vector3 v = Vector3(1.0, 2.0, -2.0) / 3.0;
  for (JacobianKind k : {JacobianKind::left, JacobianKind::left_inverse}) {
    const Matrix3 below = J(k, std::nextafter(0.1, 0.0) * v), above = J(k, 0.1 * v);
    EXPECT_LE(max_abs(below, above), 4 * eps);
  }
}

TEST(Lie, LargeAndSingular) {
  Matrix3 out;
  EXPECT_EQ(jacobian(JacobianKind::left, Vector3(1e300, 1e300, 0), out), Status::ok);
  EXPECT_TRUE(out.allFinite());
  EXPECT_EQ(jacobian(JacobianKind::left, Vector3(1.5e308, 1.5e308, 0), out), Status::non_finite);
  EXPECT_EQ(jacobian(JacobianKind::left_inverse, Vector3(NAN, 0, 0), out), Status::non_finite);
  // Near 2 pi the inverse grows like 1/sin(t/2) but stays finite.
  ASSERT_EQ(jacobian(JacobianKind::left_inverse, Vector3(0, 0, 2 * pi), out), Status::ok);
  EXPECT_GT(out.cwiseAbs().maxCoeff(), 1e14);
}

TEST(Lie, BatchLayoutsAreRowMajor) {
  const double e[3] = {0.1, 0.2, 0.3};
  double m[9], back[3];
  hat(e, 1, m);
  const double expected[9] = {0, -0.3, 0.2, 0.3, 0, -0.1, -0.2, 0.1, 0};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(m[i], expected[i]);
  vee(m, 1, back);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(back[i], e[i]);
}

}  // namespace
}  // namespace rotcalc::test
