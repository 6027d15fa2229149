// Unit quaternions: the core's working representation of a rotation.
#pragma once

#include "core/types.hpp"

namespace rotcalc {

// Euclidean length of (a, b, c[, d]) without overflow or underflow: out of
// [2^-500, 2^500] the components are scaled by an exact power of two first
// (needed for axes like 1e-200 * v); in range it is one sqrt of the sum.
double stable_norm(double a, double b, double c);
double stable_norm(double a, double b, double c, double d);

// q / |q|. Status::zero_norm for q = 0, Status::non_finite for NaN or inf.
Status normalize(const Quaternion& q, Quaternion& out);

// One of +-q (they name the same rotation): w > 0, or w == 0 and the first
// non-zero of x, y, z positive. Negative zeros become +0.
Quaternion canonical(const Quaternion& q);

// Hamilton product: the rotation of b followed by the rotation of a.
Quaternion multiply(const Quaternion& a, const Quaternion& b);
Quaternion conjugate(const Quaternion& q);  // the inverse of a unit q

// R(q) * v without forming R: v + 2w (u x v) + 2 u x (u x v), u = (x, y, z).
Vector3 rotate(const Quaternion& q, const Vector3& v);

// Rotation angle of a^-1 b in [0, pi]. With the sign of b aligned to a, the
// 4D angle alpha between them is 2 atan2(|a - b|, |a + b|) and the rotation
// angle is 2 alpha; this keeps full relative precision for tiny angles,
// where acos(|a . b|) would return 0.
double angle_between(const Quaternion& a, const Quaternion& b);

// R = ((w^2 - |u|^2) I + 2 u u^T + 2 w [u]x) / |q|^2, written per entry as
// ((w^2 + x^2) - (y^2 + z^2)) / |q|^2 etc.: exact at the identity and at the
// half turns about the axes, and R(q / |q|) for a q that is unit only to
// the last ulp.
Matrix3 matrix_from_quaternion(const Quaternion& q);

// Shepperd's method: take the largest of (trace, R00, R11, R22) as the pivot,
// so the square root is of a number >= 1 and the divisions are well
// conditioned everywhere, near theta = pi included; then normalise.
// The result is canonical. R must be finite (checked by the caller).
Quaternion quaternion_from_matrix(const Matrix3& R);

}  // namespace rotcalc
