// What a calculator page shows besides the conversions: the chapter's steps
// with the numbers of one rotation (the "explain" view), the norm a typed
// quaternion had before normalisation, and the one-parameter family of Euler
// angles at gimbal lock. Every number a face displays comes from here, so no
// face repeats a formula.
#pragma once

#include <cstddef>

#include "core/angle_axis.hpp"
#include "core/euler.hpp"
#include "core/types.hpp"

namespace rotcalc {

// Section 1.1.2 (axis and angle from R) and 1.2 (the exponential map), step
// by step. The robust values (angle, axis) come from the quaternion as in
// angle_axis_from_quaternion; the chapter's own intermediate quantities are
// computed from R as the chapter writes them, to be shown, not to be used.
struct RotationExplanation {
  Matrix3 R = Matrix3::Identity();
  double trace = 3.0;                             // trace R = 1 + 2 cos(theta)
  double cos_from_trace = 1.0;                    // (trace R - 1) / 2, eq. 1.40
  Matrix3 antisymmetric = Matrix3::Zero();        // R - R^T = 2 sin(theta) [v]x, eqs. 1.35-1.36
  Vector3 sin_axis = Vector3::Zero();             // sin(theta) v = vee(R - R^T) / 2, eq. 1.38
  double sin_norm = 0.0;                          // |sin(theta)| = |sin(theta) v|, eq. 1.38
  Matrix3 symmetric_half = Matrix3::Identity();   // (R + I) / 2: = v v^T when theta = pi, eq. 1.30
  AngleAxisKind kind = AngleAxisKind::identity;   // which branch of section 1.1.2 applies
  double angle = 0.0;                             // theta in [0, pi]
  Vector3 axis = Vector3::UnitX();                // v (any unit vector for the identity)
  double cos_angle = 1.0, sin_angle = 0.0;        // cos(theta), sin(theta)
  Matrix3 parallel = Matrix3::Zero();             // [v]|| = v v^T, eq. 1.7
  Matrix3 perpendicular = Matrix3::Zero();        // [v]_|_ = I - v v^T, eq. 1.7
  Matrix3 cross = Matrix3::Zero();                // [v]x, eq. 1.7
  Matrix3 rodrigues = Matrix3::Identity();        // [v]|| + cos [v]_|_ + sin [v]x, eq. 1.18
  Vector3 rotation_vector = Vector3::Zero();      // e = theta v, eq. 1.42
  Matrix3 rotation_vector_hat = Matrix3::Zero();  // [e]x
  Matrix3 exponential = Matrix3::Identity();      // exp([e]x) in closed form, eq. 1.54
};

RotationExplanation explain_rotation(const Quaternion& q);

// At gimbal lock the first and third axes of the sequence coincide and the
// rotation depends on first + coefficient * third only (coefficient = +1 or
// -1, by the sequence's parity and which singular value the middle angle
// has: see the derivation in explain.cpp). Outside the lock band the same
// combination is reported for the nearer singular value.
struct EulerFamily {
  bool gimbal_lock = false;
  int coefficient = 1;  // +1: first + third is fixed; -1: first - third is fixed
  double value = 0.0;   // that combination, in (-pi, pi]
  double middle = 0.0;  // the singular value the middle angle is at or nearest: 0, pi or +-pi/2
};

EulerFamily euler_family(const EulerSequence& seq, const Quaternion& q);

// Flat kernels (layouts as in batch.hpp; `scale` divides output angles).
// explain_rotations: explanation_doubles per element, in this order:
//   R (9, row-major), trace, cos_from_trace, antisymmetric (9), sin_axis (3),
//   sin_norm, symmetric_half (9), kind, angle, axis (3), cos_angle,
//   sin_angle, parallel (9), perpendicular (9), cross (9), rodrigues (9),
//   rotation_vector (3), rotation_vector_hat (9), exponential (9).
// angle and rotation_vector are divided by scale; [e]x stays in radians.
constexpr std::size_t explanation_doubles = 97;
void explain_rotations(const double* q, std::size_t n, double scale, double* out);

// |q| of each raw quaternion (4 doubles, either order), without overflow.
void quaternion_norms(const double* q, std::size_t n, double* out);

// Per element [gimbal_lock (0/1), coefficient, value / scale, middle / scale].
void euler_families(const EulerSequence& seq, const double* q, std::size_t n, double scale,
                    double* out);

}  // namespace rotcalc
