// The Euler vector e = theta v (chapter eq. 1.42), the exponential map and its
// inverse, the log.
#pragma once

#include "core/types.hpp"

namespace rotcalc {

// exp: R = exp([e]x) (eqs. 1.47, 1.54) as the quaternion
// [cos(theta/2), (sin(theta/2)/theta) e], theta = |e|. sin(theta/2)/theta is
// evaluated directly for theta >= 1e-4 and by its Taylor series
// 1/2 - theta^2/48 + theta^4/3840 below, whose next term is < 1e-26: both
// are exact to an ulp, and theta = 0 needs no special case.
Status quaternion_from_rotation_vector(const Vector3& e, Quaternion& q);

// The chapter's exp of eq. 1.54 as a matrix:
// R = I + (sin theta / theta) [e]x + ((1 - cos theta) / theta^2) [e]x^2.
// Kept for the identity tests and the explain view.
Matrix3 matrix_exp(const Vector3& e);

// log: e = theta v with |e| = theta in [0, pi], from q with w >= 0:
// theta = 2 atan2(|u|, w), e = (theta / |u|) u. For tiny |u| the quotient
// 2 atan2(|u|, w)/|u| stays exact (atan2 keeps relative precision), so
// theta = 1e-12 comes back as 1e-12. At theta = pi either sign of e is valid.
Vector3 rotation_vector_from_quaternion(const Quaternion& q);

// [e]x, eq. 1.7: the matrix with [e]x w = e x w.
Matrix3 hat(const Vector3& e);

}  // namespace rotcalc
