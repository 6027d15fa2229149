#include "core/matrix.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

#include "core/quaternion.hpp"

namespace rotcalc {

bool all_finite(const Matrix3& M) {
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(M.data()[i])) return false;
  return true;
}

MatrixCheck check_rotation(const Matrix3& M) {
  // M^T M is symmetric: its entries are the six dot products of M's columns
  // a, b, c, and det M = a . (b x c). Written out, this is a fifth of the
  // time of Eigen's general product in WASM (measured 5 vs 19 ns).
  const double ax = M(0, 0), ay = M(1, 0), az = M(2, 0);
  const double bx = M(0, 1), by = M(1, 1), bz = M(2, 1);
  const double cx = M(0, 2), cy = M(1, 2), cz = M(2, 2);
  const double aa = ax * ax + ay * ay + az * az - 1.0, bb = bx * bx + by * by + bz * bz - 1.0,
               cc = cx * cx + cy * cy + cz * cz - 1.0;
  const double ab = ax * bx + ay * by + az * bz, ac = ax * cx + ay * cy + az * cz,
               bc = bx * cx + by * cy + bz * cz;
  const double error = std::sqrt(aa * aa + bb * bb + cc * cc + 2.0 * (ab * ab + ac * ac + bc * bc));
  const double det = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
  return {error, det};
}

Status quaternion_from_rotation_matrix(const Matrix3& M, double tolerance, Quaternion& q) {
  const MatrixCheck c = check_rotation(M);
  // A NaN or an infinity in M makes the error or the determinant non-finite,
  // so the entries are looked at one by one only then (a branch per entry
  // cost more than the check itself).
  if (!std::isfinite(c.orthogonality_error + c.determinant) && !all_finite(M))
    return Status::non_finite;
  if (!(c.determinant > 0.0)) return Status::not_proper;
  if (!(c.orthogonality_error <= tolerance)) return Status::not_orthogonal;
  q = quaternion_from_matrix(M);
  return Status::ok;
}

Status nearest_rotation(const Matrix3& M, Matrix3& R, double* distance) {
  if (!all_finite(M)) return Status::non_finite;
  if (!(M.determinant() > 0.0)) return Status::not_proper;
  // Jacobi SVD: fixed size, no heap allocation, accurate to the last bits
  // for 3x3 (one-sided rotations, no bidiagonalisation).
  const Eigen::JacobiSVD<Matrix3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Matrix3& U = svd.matrixU();
  const Matrix3& V = svd.matrixV();
  Eigen::Vector3d d(1.0, 1.0, (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  R = U * d.asDiagonal() * V.transpose();
  if (distance) *distance = (R - M).norm();
  return Status::ok;
}

}  // namespace rotcalc
