// Davenport angles: Euler angles about three arbitrary axes n1, n2, n3
// (unit vectors, n2 orthogonal to n1 and to n3), each intrinsic or
// extrinsic. With the coordinate axes they are the Euler angles of
// euler.hpp: the same rules, ranges and gimbal-lock report.
#pragma once

#include <cstddef>

#include "core/batch.hpp"
#include "core/euler.hpp"
#include "core/types.hpp"

namespace rotcalc {

struct DavenportAxes {
  Vector3 axis[3];
  bool intrinsic = false;
};

// How far from orthogonal consecutive axes may be, |n1 . n2| and |n2 . n3|
// of the normalised axes: SciPy's bound.
constexpr double davenport_orthogonality_band = 1e-7;

// The three axes (9 doubles) normalised and checked. Status::non_finite or
// Status::zero_norm at the axis (index 0..2); Status::not_orthogonal at
// index 0 (n1, n2) or 1 (n2, n3), detail[0] the cosine between them.
BatchResult davenport_axes(const double* axes, bool intrinsic, DavenportAxes& out);

// Extrinsic (a1, a2, a3): about fixed n1 by a1, then fixed n2, then fixed n3:
// R = R3 R2 R1. Intrinsic: about n1, then the moved n2, then the moved n3:
// R = R1 R2 R3. Angles in `unit` (angle.hpp: degrees exact).
Quaternion quaternion_from_davenport(const DavenportAxes& axes, const Vector3& angles,
                                     double unit);

// Bernardes & Viollet (2022), as SciPy's _compute_davenport_from_quat: with
// lambda = atan2(n3 . (n1 x n2), n3 . n1) (the angle from n1 to n3 about n2;
// the intrinsic sequence is the extrinsic one reversed), the quaternion
// turned by lambda about n2 and read in the frame (n1, n2, n1 x n2) is a
// proper Euler problem; its middle angle is shifted back by lambda. A
// negative lambda is first made positive by reversing n2, and the middle
// angle is negated at the end. Ranges: first and third in [-pi, pi], middle
// in [-lambda, pi - lambda] (wrapped into [-pi, pi]), gimbal lock as for
// euler_from_quaternion.
EulerAngles davenport_from_quaternion(const DavenportAxes& axes, const Quaternion& q);

// Flat kernels: n angle triples (in `unit`) to canonical quaternions, and n
// quaternions to triples (3 doubles each) and, if gimbal_lock is not null,
// a flag each (1 or 0). The axes are checked first (davenport_axes); then a
// non-finite angle is Status::non_finite at its rotation's index, with
// detail[0] = 3 (naming no axis).
BatchResult from_davenport(const double* axes, bool intrinsic, const double* angles,
                           std::size_t n, double unit, double* q);
BatchResult to_davenport(const double* axes, bool intrinsic, const double* q, std::size_t n,
                         double unit, double* angles, double* gimbal_lock);

}  // namespace rotcalc
