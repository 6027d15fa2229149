// Rotation matrices: is a 3x3 matrix one, and which rotation is nearest.
#pragma once

#include "core/types.hpp"

namespace rotcalc {

// How far M is from SO(3): R^T R = I (six constraints) and det R = 1
// (chapter, introduction). Both are reported so a face can explain a reject.
struct MatrixCheck {
  double orthogonality_error = 0.0;  // ||M^T M - I||_F
  double determinant = 1.0;
};

bool all_finite(const Matrix3& M);
MatrixCheck check_rotation(const Matrix3& M);

// Accept M as a rotation when it is finite, det M > 0 and
// ||M^T M - I||_F <= tolerance; on success q is the canonical unit quaternion.
Status quaternion_from_rotation_matrix(const Matrix3& M, double tolerance, Quaternion& q);

// The rotation R maximising trace(R^T M), i.e. minimising ||R - M||_F
// (orthogonal Procrustes): M = U S V^T, R = U diag(1, 1, det(U V^T)) V^T,
// which for det M > 0 is the polar factor U V^T. Computed by Newton's polar
// iteration (to ~2 eps), with a Jacobi SVD fallback for numerically
// singular M. Accepts any finite M with det M > 0; reflections are
// rejected, never fixed.
// distance, when given, receives ||R - M||_F.
Status nearest_rotation(const Matrix3& M, Matrix3& R, double* distance = nullptr);

// The nearest rotation with how far M was from it.
// M = R P (polar decomposition, P = V S V^T symmetric positive definite), so
// M x and R x differ by the turn P gives x. The largest such turn over all
// directions x is angle = atan2(s_max - s_min, 2 sqrt(s_max s_min)), s the
// singular values of M (the angle whose cosine is P's first antieigenvalue
// 2 sqrt(s_max s_min) / (s_max + s_min), Gustafson): 0 for a rotation or a
// positive multiple of one, and below pi/2 for every det M > 0.
// distance = ||R - M||_F as above.
struct NearestRotation {
  Matrix3 rotation = Matrix3::Identity();
  double distance = 0.0;
  double angle = 0.0;
};
Status nearest_rotation(const Matrix3& M, NearestRotation& out);

}  // namespace rotcalc
