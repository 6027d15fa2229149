#include "fixtures.hpp"

#include <gtest/gtest.h>

#include "core/angle_axis.hpp"

#include <cmath>
#include <random>

namespace rotcalc::test {

Quaternion quaternion_of(double angle, const Vector3& axis) {
  Quaternion q;
  EXPECT_EQ(quaternion_from_angle_axis(angle, axis, q), Status::ok);
  return q;
}

Matrix3 elementary(int axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 R;
  if (axis == 0) R << 1, 0, 0, 0, c, -s, 0, s, c;
  if (axis == 1) R << c, 0, s, 0, 1, 0, -s, 0, c;
  if (axis == 2) R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

std::vector<EulerSequence> all_euler_sequences() {
  std::vector<EulerSequence> out;
  for (int intrinsic = 0; intrinsic < 2; ++intrinsic)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c) {
          EulerSequence s;
          s.axes[0] = a, s.axes[1] = b, s.axes[2] = c;
          s.intrinsic = intrinsic;
          if (valid(s)) out.push_back(s);
        }
  return out;
}

double max_abs(const Matrix3& a, const Matrix3& b) { return (a - b).cwiseAbs().maxCoeff(); }

const std::vector<Fixture>& fixtures() {
  static const std::vector<Fixture> list = [] {
    const Vector3 general = Vector3(1.0, -2.0, 3.0).normalized();
    const Vector3 diagonal = Vector3(1.0, 1.0, 1.0).normalized();
    std::vector<Fixture> f = {
        {"identity", 0.0, Vector3::UnitX()},
        {"theta 1e-300", 1e-300, general},
        {"theta 1e-12", 1e-12, general},
        {"theta 1e-9", 1e-9, general},
        {"theta 1e-9 about the diagonal", 1e-9, diagonal},
        {"theta 1e-6", 1e-6, general},
        {"theta 1e-6 about (-0.3, 0.1, 0.9)", 1e-6, Vector3(-0.3, 0.1, 0.9).normalized()},
        {"90 deg about z", pi / 2, Vector3::UnitZ()},
        {"90 deg about x", pi / 2, Vector3::UnitX()},
        {"180 deg about x", pi, Vector3::UnitX()},
        {"180 deg about y", pi, Vector3::UnitY()},
        {"180 deg about z", pi, Vector3::UnitZ()},
        {"180 deg about the diagonal", pi, diagonal},
        {"180 deg about -z", pi, -Vector3::UnitZ()},
        {"pi about a general axis", pi, general},
        {"pi about (2, 3, 6) / 7", pi, Vector3(2, 3, 6) / 7.0},
        {"pi about (-0.3, 0.1, 0.9)", pi, Vector3(-0.3, 0.1, 0.9).normalized()},
        {"pi about (1e-9, 1, 0)", pi, Vector3(1e-9, 1, 0).normalized()},
        {"pi - 1e-12", pi - 1e-12, general},
        {"pi - 1e-6", pi - 1e-6, general},
        {"120 deg about the diagonal", 2 * pi / 3, diagonal},
        {"generic 1", 1.234, general},
        {"generic 2", 2.9, Vector3(-0.3, 0.1, 0.9).normalized()},
    };
    std::mt19937_64 rng(20261212);
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> u(0.0, pi);
    for (int i = 0; i < 40; ++i)
      f.push_back({"random " + std::to_string(i), u(rng), Vector3(n(rng), n(rng), n(rng)).normalized()});
    return f;
  }();
  return list;
}

const std::vector<MatrixFixture>& matrix_fixtures() {
  static const std::vector<MatrixFixture> list = [] {
    auto half_turn = [](const Vector3& axis) {  // eq. 1.30: R = 2 v v^T - I
      const Vector3 v = axis.normalized();
      return Matrix3(2.0 * v * v.transpose() - Matrix3::Identity());
    };
    auto diag = [](double a, double b, double c) { return Matrix3(Vector3(a, b, c).asDiagonal()); };
    Matrix3 beyond = diag(-1, -1, 1);  // a half turn about z, one entry past -1
    beyond(0, 0) = -1.0000001;
    Matrix3 beyond_identity = Matrix3::Identity();
    beyond_identity(0, 0) = -1.0000001;  // det < 0: no rotation is meant
    Matrix3 singular = Matrix3::Identity();
    singular.row(2).setZero();
    Matrix3 rank_one = Matrix3::Zero();
    rank_one(0, 0) = 1;
    std::vector<MatrixFixture> f = {
        {"identity", Matrix3::Identity(), false},
        {"half turn about x", diag(1, -1, -1), true},
        {"half turn about z", diag(-1, -1, 1), true},
        {"half turn about (2, 3, 6) / 7", half_turn(Vector3(2, 3, 6)), true},
        {"half turn about (1, -2, 3)", half_turn(Vector3(1, -2, 3)), true},
        {"half turn about (-0.3, 0.1, 0.9)", half_turn(Vector3(-0.3, 0.1, 0.9)), true},
        {"half turn about (1, 1, 1)", half_turn(Vector3(1, 1, 1)), true},
        {"half turn about (1, 1, 0)", half_turn(Vector3(1, 1, 0)), true},
        {"half turn about (1e-9, 1, 0)", half_turn(Vector3(1e-9, 1, 0)), true},
        {"entry -1.0000001 in a half turn", beyond, false},
        {"entry -1.0000001 in the identity (det < 0)", beyond_identity, false},
        {"reflection diag(1, 1, -1)", diag(1, 1, -1), false},
        {"minus identity (det -1)", -Matrix3::Identity(), false},
        {"minus a half turn (det -1)", -half_turn(Vector3(2, 3, 6)), false},
        {"singular: a zero row (det 0)", singular, false},
        {"rank one (det 0)", rank_one, false},
        {"zero matrix", Matrix3::Zero(), false},
        {"diag(1, 1, 1e-300) (det > 0, far from SO(3))", diag(1, 1, 1e-300), false},
        {"diag(1e300, 1e300, 1e300)", diag(1e300, 1e300, 1e300), false},
    };
    return f;
  }();
  return list;
}

std::vector<MatrixFixture> half_turn_fixtures() {
  std::vector<MatrixFixture> out;
  for (const MatrixFixture& f : matrix_fixtures())
    if (f.half_turn) out.push_back(f);
  return out;
}

}  // namespace rotcalc::test
