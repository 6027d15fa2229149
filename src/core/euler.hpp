// Euler angles in all 12 sequences, each intrinsic or extrinsic (24 conventions).
#pragma once

#include <cmath>

#include "core/atan2.hpp"
#include "core/quaternion.hpp"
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
// The same with the angles in `unit` (angle.hpp): each half angle is reduced
// there, so ZYX (90, 0, 0) degrees is an exact quarter turn.
Status quaternion_from_euler(const EulerSequence& seq, const Vector3& angles, double unit,
                             Quaternion& q);

// Three turns a, b, c (first to last) as one unit canonical quaternion, for
// Euler and Davenport angles alike. Intrinsic: later rotations act in the
// moving frame, so they multiply on the right; extrinsic: in the fixed
// frame, so on the left.
inline Quaternion compose_turns(const Quaternion& a, const Quaternion& b, const Quaternion& c,
                                bool intrinsic) {
  const Quaternion r = intrinsic ? multiply(multiply(a, b), c) : multiply(c, multiply(b, a));
  Quaternion normalized;
  normalize(r, normalized);
  return canonical(normalized);
}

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

namespace detail {
// euler_from_quaternion's body, inline here for the flat kernel to_euler
// (see ROTCALC_PER_ELEMENT in core/types.hpp): inlined, the sequence is
// decoded once per batch instead of once per element (Euler angles in WASM:
// 56 -> 47 ns per rotation). Other callers use the out-of-line
// euler_from_quaternion, so the .wasm holds two copies, not one per caller.
constexpr double euler_pi = 3.14159265358979323846;
inline double euler_component(const Quaternion& q, int axis) {
  return axis == 0 ? q.x : axis == 1 ? q.y : q.z;
}
inline double euler_wrap(double a) {  // into [-pi, pi]; a is within [-2 pi, 2 pi] here
  if (a < -euler_pi) return a + 2.0 * euler_pi;
  if (a > euler_pi) return a - 2.0 * euler_pi;
  return a;
}

// The step shared by Euler and Davenport angles: from the permuted
// quaternion (a, b, c, d) (Bernardes & Viollet), the middle angle
// 2 atan2(|(c, d)|, |(a, b)|) in [0, pi], the gimbal-lock flag, and the
// outer angles, first and third in the order of an extrinsic sequence
// (swapped for an intrinsic one). Not yet shifted or wrapped.
ROTCALC_PER_ELEMENT EulerAngles angles_from_permuted(double a, double b, double c, double d,
                                                    bool extrinsic) {
  const int first = extrinsic ? 0 : 2, third = extrinsic ? 2 : 0;
  EulerAngles out;
  Vector3& angle = out.angles;
  const double cd = stable_norm(c, d), ab = stable_norm(a, b);
  angle[1] = 2.0 * fast_atan2(cd, ab);  // in [0, pi]
  out.gimbal_lock =
      std::abs(angle[1]) <= gimbal_lock_band || std::abs(angle[1] - euler_pi) <= gimbal_lock_band;

  if (cd == 0.0) {  // middle angle exactly 0: only first + third is defined
    angle[2] = 0.0;
    angle[0] = 2.0 * fast_atan2(b, a);
  } else if (ab == 0.0) {  // middle angle exactly pi: only first - third is defined
    angle[2] = 0.0;
    angle[0] = 2.0 * fast_atan2(d, c) * (extrinsic ? -1.0 : 1.0);
  } else {
    // The outer angles are atan2(b, a) -+ atan2(d, c); each is taken as one
    // atan2 of the product (a + ib)(c -+ id), already in [-pi, pi]: adding
    // two atan2 results and wrapping by 2 pi rounds values up to 2 pi three
    // times (up to 7 eps of rotation error in the accuracy report).
    // Each pair may be scaled freely; a tiny one (middle angle within 1e-150
    // of singular, subnormal components) is brought up by an exact power of
    // two so that the products do not underflow to zero.
    if (cd < 0x1p-500) {
      c *= 0x1p+600;
      d *= 0x1p+600;
    }
    if (ab < 0x1p-500) {
      a *= 0x1p+600;
      b *= 0x1p+600;
    }
    angle[first] = fast_atan2(b * c - a * d, a * c + b * d);
    angle[third] = fast_atan2(b * c + a * d, a * c - b * d);
  }
  return out;
}

ROTCALC_PER_ELEMENT EulerAngles euler_angles(const EulerSequence& seq, const Quaternion& q) {
  // The method is stated for extrinsic sequences; an intrinsic sequence is
  // the extrinsic one with axes and angles reversed.
  const bool extrinsic = !seq.intrinsic;
  int i = extrinsic ? seq.axes[0] : seq.axes[2];
  int j = seq.axes[1];
  int k = extrinsic ? seq.axes[2] : seq.axes[0];
  const bool symmetric = i == k;
  if (symmetric) k = 3 - i - j;  // the axis the sequence does not use
  const int sign = (i - j) * (j - k) * (k - i) / 2;  // +1 even permutation, -1 odd

  double a, b, c, d;
  if (symmetric) {
    a = q.w;
    b = euler_component(q, i);
    c = euler_component(q, j);
    d = euler_component(q, k) * sign;
  } else {
    // Tait-Bryan: rotate the quaternion by pi/2 about axis j, which maps the
    // sequence to a proper one; the middle angle is shifted back by pi/2 below.
    a = q.w - euler_component(q, j);
    b = euler_component(q, i) + euler_component(q, k) * sign;
    c = euler_component(q, j) + q.w;
    d = euler_component(q, k) * sign - euler_component(q, i);
  }

  const int third = extrinsic ? 2 : 0;
  EulerAngles out = angles_from_permuted(a, b, c, d, extrinsic);
  Vector3& angle = out.angles;
  if (!symmetric) {
    angle[third] *= sign;
    angle[1] -= 0.5 * euler_pi;
  }
  for (int n = 0; n < 3; ++n) angle[n] = euler_wrap(angle[n]) + 0.0;
  return out;
}
}  // namespace detail

}  // namespace rotcalc
