// The weighted chordal L2 mean of rotations (Markley, Cheng, Crassidis and
// Oshman, "Averaging quaternions", JGCD 2007): the rotation R minimising
// sum_i w_i ||R - R_i||_F^2, which is the unit quaternion q maximising
// q^T M q with M = sum_i w_i q_i q_i^T, i.e. the eigenvector of the largest
// eigenvalue of the symmetric 4x4 M. q_i and -q_i give the same q_i q_i^T, so
// the quaternions' signs do not matter.
#pragma once

#include "core/types.hpp"

namespace rotcalc {

// M accumulated in pieces (chunks of a large input), with every weight
// divided by the largest weight seen so far, so sums of weights near the
// largest double do not overflow: sum_i w_i q_i q_i^T = scale * M.
struct MeanSums {
  double scale = 0.0;  // the largest weight so far; 0 until a positive weight arrives
  double m[10] = {};   // M's upper triangle, row by row: m00 m01 m02 m03 m11 m12 m13 m22 m23 m33
  // Kahan compensations of m: 10^7 terms then add up to an ulp-level error
  // instead of ~10^7 ulps (a mean of 10^5 copies of two rotations was off by
  // 1.7e-12 rad without them).
  double c[10] = {};
};

// Adds w q q^T. q must be unit; w finite and >= 0 (Status::non_finite,
// Status::bad_argument otherwise; the sums are then unchanged).
Status add_to_mean(MeanSums& sums, const Quaternion& q, double w);

// The canonical eigenvector of M's largest eigenvalue (M is positive
// semi-definite, so it is the first singular vector of Eigen's JacobiSVD;
// see mean.cpp for why not SelfAdjointEigenSolver), normalised. Status::zero_norm when no
// positive weight was added (empty input or all weights zero).
// When the largest eigenvalue is repeated (e.g. two rotations a half turn
// apart with equal weights) the mean is not unique; one of the minimisers
// is returned.
Status chordal_mean(const MeanSums& sums, Quaternion& mean);

}  // namespace rotcalc
