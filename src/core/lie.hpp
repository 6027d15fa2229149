// SO(3) as a Lie group: the chapter's exponential map (section 1.2, eqs.
// 1.42-1.54) with its inverse, the hat/vee isomorphism between R^3 and the
// skew-symmetric matrices (eq. 1.7), and the Jacobians of exp.
//
// Jacobians (Sola, Deray and Atchuthan, "A micro Lie theory for state
// estimation in robotics", 2018, appendix on SO(3); Barfoot, "State
// Estimation for Robotics", 2017, section 7.1): for a small d,
//   exp([e + d]x) = exp([J_l(e) d]x) exp([e]x) = exp([e]x) exp([J_r(e) d]x)
// to first order in d. With t = |e| and E = [e]x:
//   J_l(e)    = I + A E + B E^2,        A = (1 - cos t)/t^2, B = (t - sin t)/t^3
//   J_r(e)    = I - A E + B E^2 = J_l(-e) = J_l(e)^T
//   J_l(e)^-1 = I - E/2 + C E^2,        C = (1 - (t/2) cot(t/2))/t^2
//   J_r(e)^-1 = I + E/2 + C E^2 = J_l(-e)^-1
// and J_l(e) = exp([e]x) J_r(e).
#pragma once

#include "core/types.hpp"

namespace rotcalc {

// vee of M's skew-symmetric part: (1/2)(M21 - M12, M02 - M20, M10 - M01).
// For a skew-symmetric M (M = [e]x) this is e exactly, so vee(hat(e)) = e.
Vector3 vee(const Matrix3& M);

// exp([e]x) as a matrix, through the unit quaternion of
// quaternion_from_rotation_vector (exact to an ulp at every angle).
// Status::non_finite when |e| overflows.
Status exp_map(const Vector3& e, Matrix3& R);

// log of a rotation matrix: the rotation vector e with |e| in [0, pi]
// (either sign at pi), through the quaternion; R is accepted as
// quaternion_from_rotation_matrix accepts it (finite, det > 0,
// ||R^T R - I||_F <= tolerance) and its status is returned otherwise.
Status log_map(const Matrix3& R, double tolerance, Vector3& e);

enum class JacobianKind : int { left = 0, right = 1, left_inverse = 2, right_inverse = 3 };

// One of the four matrices above, for any finite e.
// Small-angle branch, t < 0.1: A, B and C as their Taylor series in t^2,
//   A = 1/2 - t^2/24 + t^4/720 - t^6/40320 + t^8/3628800,
//   B = 1/6 - t^2/120 + t^4/5040 - t^6/362880 + t^8/39916800,
//   C = 1/12 + t^2/720 + t^4/30240 + t^6/1209600 + t^8/47900160,
// whose first omitted terms are below 1e-19 relative at t = 0.1: exact to an
// ulp, and t = 0 (or 1e-300, where t^3 underflows) needs no special case.
// The closed forms cancel there: t - sin t loses all digits below t ~ 1e-5
// and 0/0 at t = 0.
// Otherwise the closed forms, with the unit axis v = e/t and K = [v]x so
// that nothing is squared that could overflow:
//   A E = (2 sin^2(t/2)/t) K, B E^2 = (1 - sin t/t) K^2,
//   C E^2 = (1 - (t/2) cos(t/2)/sin(t/2)) K^2, E/2 = (t/2) K;
// at t >= 0.1 their cancellation costs at most ~1e-13 relative in the
// coefficient, a few ulps absolute in J.
// The inverses are singular at t = 2 pi k (k >= 1), where sin(t/2) = 0; near
// those points their entries grow like 1/sin(t/2). Status::non_finite when
// |e| overflows or an entry does not fit in a double.
Status jacobian(JacobianKind kind, const Vector3& e, Matrix3& J);

}  // namespace rotcalc
