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
//
// A weight of +infinity makes its pair the primary one, aligned exactly, as
// SciPy 1.15's align_vectors does: the primary pair's directions are kept
// (not in B, weight_sum or the residual) and the other, secondary, pairs
// only choose the turn about the primary direction. So does the only pair
// when just one was added, whatever its (finite) weight; that pair stays in
// B and the residual as well.
struct AlignmentSums {
  double weight_scale = 0.0, a_scale = 0.0, b_scale = 0.0;
  double weight_sum = 0.0;  // sum_i w_i / weight_scale, finite weights only
  double count = 0.0;       // pairs added, zero weights included
  Matrix3 Bs = Matrix3::Zero();
  bool has_primary = false;
  Vector3 primary_a = Vector3::Zero(), primary_b = Vector3::Zero();  // unit
  Vector3 first_a = Vector3::Zero(), first_b = Vector3::Zero();      // as given
};

// Adds the pair (a, b) with weight w. Status::non_finite for NaN (in w, a or
// b) or an infinite component; Status::bad_argument for w < 0 or a second
// w = +infinity; Status::zero_norm for a zero vector in the pair of weight
// +infinity. The sums are then unchanged.
Status add_pair(AlignmentSums& sums, const Vector3& a, const Vector3& b, double w);

struct Alignment {
  Quaternion rotation;
  // False when the pairs fix the rotation only up to a turn about one
  // direction (one pair, or all b_i parallel: B of rank 1, sigma_2 <= 16 eps
  // sigma_1). R is then the least-angle rotation taking B's right singular
  // vector to its left one, which for one pair is rotation_between_vectors(b, a).
  // With a primary pair: false when the secondary pairs leave the turn about
  // the primary direction free (none, or all along it); R is then the
  // least-angle rotation taking the primary b onto the primary a.
  bool determined = false;
  // SciPy's sensitivity matrix (Markley's covariance of the rotation-vector
  // error, align_vectors(..., return_sensitivity=True)):
  //   mean(w) / zeta (kappa I + B B^T), s the determinant-fixed singular
  //   values, zeta = (s0 + s1)(s1 + s2)(s2 + s0), kappa = s0 s1 + s1 s2 + s2 s0.
  // Valid only when has_sensitivity (determined, no primary pair, zeta > 0,
  // finite). With a primary pair it does not exist: its weight is infinite,
  // so is mean(w), and the error is confined to the turn about one axis.
  bool has_sensitivity = false;
  Matrix3 sensitivity = Matrix3::Zero();
};

// Without a primary pair and with more than one pair: Status::zero_norm when
// B = 0 (no positive weight, only zero vectors, or contributions that
// cancel; every rotation is then equally good). Otherwise B = U S V^T and
// R = U diag(1, 1, det(U V^T)) V^T: the nearest proper rotation, never a
// reflection.
// With a primary pair (a_p, b_p unit; or the only pair): R = R_phi R_p,
// R_p = rotation_between_vectors(b_p, a_p) and R_phi the turn by phi about
// a_p that maximises sum_i w_i a_i . (R_phi c_i), c_i = R_p b_i:
//   phi = atan2(sum w a_p . (c x a), sum w (a . c - (a_p . a)(a_p . c))),
// both sums read off M = B R_p^T = sum_i w_i a_i c_i^T. R b_p = a_p
// to rounding. Status::zero_norm when the only pair has a zero vector.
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
// Pairs of weight +infinity add nothing: they count as aligned (SciPy's
// rssd zeroes their weight too), and rmsd and rssd are over the others.
double rmsd(const AlignmentSums& sums, double residual);
// SciPy's rssd: sqrt(sum_i w_i ||a_i - R b_i||^2), without forming the
// weighted sum itself (sqrt(weight_scale) apart: no overflow for w ~ 1e300).
double rssd(const AlignmentSums& sums, double residual);

}  // namespace rotcalc
