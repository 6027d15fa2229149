// Curated edge rotations (Sophus-style): every property test runs on every
// fixture, so a new edge case is one line in fixtures.cpp.
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"

namespace rotcalc::test {

struct Fixture {
  std::string name;
  double angle;  // radians
  Vector3 axis;  // unit
};

const std::vector<Fixture>& fixtures();

constexpr double eps = 2.220446049250313e-16;
constexpr double pi = 3.14159265358979323846;

// Largest |entry| difference.
double max_abs(const Matrix3& a, const Matrix3& b);

}  // namespace rotcalc::test
