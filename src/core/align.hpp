// Rotations determined by vectors: the shortest rotation taking one direction
// to another, and the least-squares rotation between two sets of vectors
// (Wahba's problem, solved as Kabsch does, by the SVD with the determinant
// fix).
#pragma once

#include "core/types.hpp"

namespace rotcalc {

// The rotation of least angle with R from/|from| = to/|to|: angle
// theta = 2 atan2(|u - v|, |u + v|) between the unit vectors u, v (full
// relative precision at both ends, unlike acos(u . v)), axis u x v written as
// u x (v - u) when u . v >= 0 and u x (v + u) otherwise: the difference or
// sum is then the small vector, computed almost exactly, so the axis is
// perpendicular to u to the last bits even for nearly parallel or nearly
// anti-parallel inputs. Exactly anti-parallel: the half turn about
// normalize(u x e_k), e_k the coordinate axis of u's smallest |component|
// (the first such). Status::zero_norm for a zero vector, ::non_finite for
// NaN or inf; `which` (may be null) is then 0 for `from`, 1 for `to`.
Status rotation_between_vectors(const Vector3& from, const Vector3& to, Quaternion& q,
                                int* which = nullptr);

// Wahba's problem: the rotation R minimising sum_i w_i ||a_i - R b_i||^2,
// i.e. maximising trace(R^T B) with B = sum_i w_i a_i b_i^T (it maps the b_i
// onto the a_i, as SciPy's align_vectors(a, b) does).
// B is accumulated in pieces, each factor divided by the largest seen so far
// (weights by the largest weight, a and b by their largest |component|), so
// neither huge nor tiny vectors overflow or underflow the products:
// B = weight_scale * a_scale * b_scale * Bs. R does not depend on B's scale.
struct AlignmentSums {
  double weight_scale = 0.0, a_scale = 0.0, b_scale = 0.0;
  double weight_sum = 0.0;  // sum_i w_i / weight_scale
  double count = 0.0;       // pairs added, zero weights included
  Matrix3 Bs = Matrix3::Zero();
};

// Adds the pair (a, b) with weight w. Status::non_finite for NaN or inf,
// Status::bad_argument for w < 0; the sums are then unchanged.
Status add_pair(AlignmentSums& sums, const Vector3& a, const Vector3& b, double w);

struct Alignment {
  Quaternion rotation;
  // False when the pairs fix the rotation only up to a turn about one
  // direction (one pair, or all b_i parallel: B of rank 1, sigma_2 <= 16 eps
  // sigma_1). R is then the least-angle rotation taking B's right singular
  // vector to its left one, which for one pair is rotation_between_vectors(b, a).
  bool determined = false;
  // SciPy's sensitivity matrix (Markley's covariance of the rotation-vector
  // error, align_vectors(..., return_sensitivity=True)):
  //   mean(w) / zeta (kappa I + B B^T), s the determinant-fixed singular
  //   values, zeta = (s0 + s1)(s1 + s2)(s2 + s0), kappa = s0 s1 + s1 s2 + s2 s0.
  // Valid only when has_sensitivity (determined, zeta > 0, finite).
  bool has_sensitivity = false;
  Matrix3 sensitivity = Matrix3::Zero();
};

// Status::zero_norm when B = 0: no positive weight, only zero vectors, or
// contributions that cancel; every rotation is then equally good.
// Otherwise B = U S V^T and R = U diag(1, 1, det(U V^T)) V^T: the nearest
// proper rotation, never a reflection.
Status solve_alignment(const AlignmentSums& sums, Alignment& out);

// The residual pass, after the solve: adds w/weight_scale ||a - R b||^2 / s^2
// (s = max(a_scale, b_scale), the same scale for both so the difference is
// exact) to `residual`; rmsd() turns the total into
//   sqrt(sum_i w_i ||a_i - R b_i||^2 / sum_i w_i),
// a weighted root mean square (SciPy's rssd is this times sqrt(sum_i w_i)).
// Computed from the residuals themselves, not from sum w (|a|^2 + |b|^2) -
// 2 sum s, which cancels to noise when the fit is good.
void add_residual(const AlignmentSums& sums, const Quaternion& rotation, const Vector3& a,
                  const Vector3& b, double w, double& residual);
double rmsd(const AlignmentSums& sums, double residual);

}  // namespace rotcalc
