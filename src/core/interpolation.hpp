// Powers of a rotation and spherical linear interpolation (slerp) between two.
#pragma once

#include "core/types.hpp"

namespace rotcalc {

// q^t = exp(t log q): the rotation about the same axis by t times the angle,
// for any real t. The log is the principal one of the canonical q (chapter
// section 1.2: e = theta v, |e| in [0, pi]), so for a half turn the axis is
// the canonical one (first non-zero of x, y, z positive) and q^(1/2) is the
// quarter turn about it. Status::non_finite when t is not finite or t |e|
// overflows.
Status power(const Quaternion& q, double t, Quaternion& out);

// slerp(q0, q1, t) = q0 (q0^-1 q1)^t along the shorter great arc, written as
//   cos(t W) q0 + sin(t W) p / |p|,   p = q1' - (q0 . q1') q0,
// the great circle through q0 and q1 at constant speed, for t <= 1/2, and
// from q1' backwards (t -> 1 - t, q0 and q1' swapped) above, so that t = 0
// and t = 1 return q0 and q1' up to the rounding of one normalisation.
// q1' = +-q1 is on the side of q0 (q0 . q1' >= 0; at exactly a half turn
// apart, q0 . q1 = 0, q1 is kept as given) and the 4D angle
// W = 2 atan2(|q1' - q0|, |q1' + q0|) in [0, pi/2] keeps full relative
// precision when q0 and q1 are close (acos(q0 . q1) would return 0 there).
// One sine and one cosine: the form [sin((1 - t) W) q0 + sin(t W) q1'] / sin W
// needs three. Close inputs still interpolate, with no "return the start"
// guard. Any finite t; outside [0, 1] it extrapolates along the same great
// circle. Status::non_finite for a non-finite t, or one so large that t W
// overflows.
Status slerp(const Quaternion& q0, const Quaternion& q1, double t, Quaternion& out);

}  // namespace rotcalc
