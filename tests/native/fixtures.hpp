// Curated edge rotations (Sophus-style): every property test runs on every
// fixture, so a new edge case is one line in fixtures.cpp.
#pragma once

#include <ostream>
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

// Matrices as a user types them (regression fixtures of issue 4): exact half
// turns about general axes, entries just beyond -1, reflections, singular
// matrices. Every matrix property runs on every one.
struct MatrixFixture {
  std::string name;
  Matrix3 M;
  bool half_turn;  // M = 2 v v^T - I exactly as written: either axis sign must reproduce it
};

const std::vector<MatrixFixture>& matrix_fixtures();
std::vector<MatrixFixture> half_turn_fixtures();  // the half_turn subset

// GoogleTest prints a parameter with these (instead of its bytes).
inline void PrintTo(const Fixture& f, std::ostream* os) { *os << f.name; }
inline void PrintTo(const MatrixFixture& f, std::ostream* os) { *os << f.name; }

constexpr double eps = 2.220446049250313e-16;
constexpr double pi = 3.14159265358979323846;

// Largest |entry| difference.
double max_abs(const Matrix3& a, const Matrix3& b);

}  // namespace rotcalc::test
