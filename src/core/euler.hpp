// Euler angles in all 12 sequences, each intrinsic or extrinsic (24 conventions).
#pragma once

#include "core/types.hpp"

namespace rotcalc {

// axes[k] in {0, 1, 2} = {x, y, z}, consecutive axes different.
// Extrinsic "xyz" (a, b, c): rotate about fixed x by a, then fixed y by b,
// then fixed z by c, so R = Rz(c) Ry(b) Rx(a). Intrinsic "XYZ" (a, b, c):
// about x, then the new y, then the newer z: R = Rx(a) Ry(b) Rz(c).
// The text form (lower case extrinsic, upper case intrinsic) is SciPy's rule.
struct EulerSequence {
  int axes[3] = {2, 1, 0};
  bool intrinsic = true;
};

bool valid(const EulerSequence& seq);
// Tait-Bryan (three different axes, e.g. xyz) or proper Euler (first == third).
inline bool proper_euler(const EulerSequence& seq) { return seq.axes[0] == seq.axes[2]; }

Status quaternion_from_euler(const EulerSequence& seq, const Vector3& angles, Quaternion& q);

struct EulerAngles {
  Vector3 angles = Vector3::Zero();
  // The middle angle is within gimbal_lock_band of its singular value
  // (0 or pi for proper Euler, +-pi/2 for Tait-Bryan): the first and third
  // axes (nearly) coincide and only their sum or difference is well defined.
  bool gimbal_lock = false;
};

constexpr double gimbal_lock_band = 1e-7;

// Bernardes & Viollet (2022), "Quaternion to Euler angles conversion: a
// direct, general and computationally efficient method": permute q into
// (a, b, c, d) so the middle angle is 2 atan2(|(c, d)|, |(a, b)|) and the
// outer ones are the half sum and half difference atan2(b, a) +- atan2(d, c),
// each evaluated as a single atan2 of (a + ib)(c -+ id).
// Every angle comes from atan2, none from acos/asin, so the triple
// reproduces the rotation to a few ulps at and near gimbal lock.
// Ranges (SciPy's): first and third in [-pi, pi]; middle in [-pi/2, pi/2]
// (Tait-Bryan) or [0, pi] (proper Euler).
// No angle is snapped inside the band; only where the decomposition is
// exactly degenerate ((c, d) = 0 or (a, b) = 0) is the third angle of the
// sequence set to 0 and the whole rotation about the common axis given to
// the first.
EulerAngles euler_from_quaternion(const EulerSequence& seq, const Quaternion& q);

// The second solution (MATLAB's eulAlt) of the primary triple (a, b, c):
//   Tait-Bryan:  (a + pi, pi - b, c + pi), since Ri(pi) Rj(pi - b) Rk(pi) = Rj(b)
//                for distinct axes i, j, k (two half turns about orthogonal axes
//                make the half turn about the third, which reverses j);
//   proper Euler: (a + pi, -b, c + pi), since Ri(pi) Rj(-b) Ri(pi) = Rj(b).
// Each angle is wrapped into [-pi, pi], so the middle angle lies in
// [-pi, -pi/2] or [pi/2, pi] (Tait-Bryan) or [-pi, 0] (proper Euler), the
// complement of the primary range. gimbal_lock is the primary's (the middle
// angle is as far from its singular value).
// At gimbal lock proper -- the middle angle exactly at its singular value --
// the solutions form a one-parameter family, not two; normalised as the
// primary is (third angle 0), the family is one triple, and the primary is
// returned unchanged. Inside the rest of the 1e-7 band the second solution
// exists and is returned (gimbal_lock stays true).
EulerAngles alternative_euler(const EulerSequence& seq, const EulerAngles& primary);

}  // namespace rotcalc
