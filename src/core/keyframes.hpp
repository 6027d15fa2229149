// Rotations through time from keyframes: the piecewise slerp and the cubic
// rotation spline of SciPy's Slerp and RotationSpline, with the same numbers.
//
// Keyframes: n >= 2 strictly increasing finite times t_k and n unit
// quaternions q_k (w, x, y, z). Segment k runs from t_k to t_{k+1}, with
// dt_k = t_{k+1} - t_k and the rotation vector r_k = log(q_k^-1 q_{k+1})
// (chapter section 1.2, |r_k| <= pi) that turns one keyframe into the next,
// in the moving frame. A time t lies in segment k when t_k <= t < t_{k+1}
// (the last segment also holds t_{n-1}).
//
// Slerp: q(t) = q_k exp(a r_k), a = (t - t_k)/dt_k: constant angular rate
// within a segment, a jump in rate at each keyframe.
//
// Spline: q(t) = q_k exp(p_k(t - t_k)) with p_k a cubic in the rotation
// vector, p_k(0) = 0, p_k(dt_k) = r_k, whose angular rate w and angular
// acceleration are continuous at every keyframe. The rate w relates to the
// derivative of the rotation vector p through the right Jacobian of exp
// (lie.hpp): w = J_r(p) p', p' = J_r(p)^-1 w. Continuity of the acceleration
// at the n - 2 inner keyframes is one block-tridiagonal linear system in
// their rates (3x3 blocks), solved again with the non-linear term of the
// acceleration updated until the rates move by less than 1e-9 (relative to
// 1 + |w|) or 10 times, as SciPy does; the first and last rates stay at
// r_0/dt_0 and r_{n-2}/dt_{n-2}. With two keyframes the spline is the slerp.
#pragma once

#include <cstddef>

#include "core/batch.hpp"
#include "core/types.hpp"

namespace rotcalc {

// Status::bad_argument at the first time that is not finite or not above
// the one before (index: that time's); Status::bad_argument at index 0 for
// fewer than 2 keyframes.
BatchResult check_times(const double* times, std::size_t n);

// The segment holding t, for t in [t_0, t_{n-1}] (clamped outside).
std::size_t segment_of(const double* times, std::size_t n, double t);

// r_k for k < n - 1: 3 doubles each.
void segment_rotation_vectors(const double* q, std::size_t n, double* r);

// q(t) of the slerp at m times (each in [t_0, t_{n-1}]), canonical: 4 doubles
// each. r from segment_rotation_vectors. Status::non_finite at the first
// t that is not finite.
BatchResult keyframe_slerp(const double* times, const double* q, const double* r, std::size_t n,
                           const double* t, std::size_t m, double* out);

// The spline's coefficients: per segment the cubic p_k(s) = c0 s^3 + c1 s^2
// + c2 s, 9 doubles (c0, c1, c2, each a 3-vector). The times must have
// passed check_times. Status::non_finite if a coefficient overflows (times
// so close that 1/dt^3 does).
BatchResult spline_coefficients(const double* times, const double* q, std::size_t n,
                                double* coefficients);

// The spline at m times: order 0 the rotations (4 doubles each, canonical),
// 1 the angular rates w (3 each, per unit of time, in the frame that
// q(t) rotates: the body frame), 2 the angular accelerations w' (3 each).
BatchResult spline_evaluate(const double* times, const double* q, const double* coefficients,
                            std::size_t n, const double* t, std::size_t m, int order,
                            double* out);

}  // namespace rotcalc
