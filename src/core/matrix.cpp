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
  return {(M.transpose() * M - Matrix3::Identity()).norm(), M.determinant()};
}

Status quaternion_from_rotation_matrix(const Matrix3& M, double tolerance, Quaternion& q) {
  if (!all_finite(M)) return Status::non_finite;
  const MatrixCheck c = check_rotation(M);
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

Status nearest_rotation(const Matrix3& M, NearestRotation& out) {
  const Status s = nearest_rotation(M, out.rotation, &out.distance);
  if (s != Status::ok) return s;
  const Eigen::Vector3d sigma = Eigen::JacobiSVD<Matrix3>(M).singularValues();  // decreasing
  // sqrt of each factor: the product of two large singular values may overflow.
  out.angle = std::atan2(sigma(0) - sigma(2), 2.0 * std::sqrt(sigma(0)) * std::sqrt(sigma(2)));
  return Status::ok;
}

}  // namespace rotcalc
