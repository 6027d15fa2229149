#include "fixtures.hpp"

#include <random>

namespace rotcalc::test {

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
        {"theta 1e-6", 1e-6, general},
        {"90 deg about z", pi / 2, Vector3::UnitZ()},
        {"90 deg about x", pi / 2, Vector3::UnitX()},
        {"180 deg about x", pi, Vector3::UnitX()},
        {"180 deg about y", pi, Vector3::UnitY()},
        {"180 deg about z", pi, Vector3::UnitZ()},
        {"180 deg about the diagonal", pi, diagonal},
        {"180 deg about -z", pi, -Vector3::UnitZ()},
        {"pi about a general axis", pi, general},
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

}  // namespace rotcalc::test
