// Batch interpolation and averaging over flat quaternion arrays (w, x, y, z),
// the layout of core/batch.hpp. Kept apart from the single-value
// interpolation and mean so each can be read on its own; the single-value
// functions may call these with n = 1.
#pragma once

#include <cstddef>

#include "core/batch.hpp"

namespace rotcalc {

// Spherical linear interpolation q(t) = a (a^-1 b)^t along the shorter arc:
// with b's sign aligned to a (both name the same rotation), and
//   Omega = 2 atan2(|b - a|, |b + a|)   (the 4D angle between a and b),
//   q(t) = [sin((1 - t) Omega) a + sin(t Omega) b] / sin(Omega),
// then normalised and made canonical. atan2 of the two chord lengths keeps
// full relative precision near Omega = 0, where acos(a . b) returns 0, and
// sin(Omega) = 2 |b - a| |b + a| / (|b - a|^2 + |b + a|^2) needs no further
// trigonometry. t = 0 gives a and t = 1 gives b exactly; other t, including
// extrapolation outside [0, 1], follow the same great circle.
// Strides are 0 (broadcast) or 4 for a and b, 0 or 1 for t. A non-finite t
// stops with Status::non_finite at its index (detail[0] = t); outputs before
// the index are written, the rest untouched.
BatchResult slerp_quaternions(const double* a, std::size_t a_stride, const double* b,
                              std::size_t b_stride, const double* t, std::size_t t_stride,
                              std::size_t n, double* q);

// The chordal L2 mean: the rotation minimising sum_i w_i ||R_i - R||_F^2 is
// the unit eigenvector of the largest eigenvalue of M = sum_i w_i q_i q_i^T
// (Markley, Cheng, Crassidis, Oshman 2007). M is invariant under q_i -> -q_i,
// so the quaternions' signs do not matter. The sum is accumulated chunk by
// chunk into `sums`, 20 doubles, zero at the start: the 10 entries of M's
// upper triangle in row order (00, 01, 02, 03, 11, 12, 13, 22, 23, 33), then
// their Kahan compensations, so 10^7 terms add up to an ulp-level error
// rather than 10^7 ulps. `w` may be null (all weights 1).
// A non-finite weight stops with Status::non_finite, a negative one with
// Status::bad_argument, at its index (detail[0] = the weight); then `sums`
// holds the elements before it.
BatchResult accumulate_outer_products(const double* q, const double* w, std::size_t n,
                                      double* sums);

// The top eigenvector of M (Eigen's SelfAdjointEigenSolver), canonical.
// Status::zero_norm when M = 0 (no rotation has a positive weight);
// Status::non_finite when the sums overflowed. When the largest eigenvalue
// is repeated (e.g. two rotations a half turn apart, equal weights) the
// mean is not unique and one minimiser is returned.
Status mean_from_outer_products(const double* sums, double* q);

}  // namespace rotcalc
