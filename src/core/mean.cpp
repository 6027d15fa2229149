#include "core/mean.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "core/quaternion.hpp"

namespace rotcalc {

Status add_to_mean(MeanSums& sums, const Quaternion& q, double w) {
  if (!std::isfinite(w) || !std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
      !std::isfinite(q.z))
    return Status::non_finite;
  if (w < 0.0) return Status::bad_argument;
  if (w == 0.0) return Status::ok;
  if (w > sums.scale) {  // rescale what is there to the new largest weight
    const double f = sums.scale / w;
    for (double& v : sums.m) v *= f;
    for (double& v : sums.c) v *= f;
    sums.scale = w;
  }
  const double k = w / sums.scale;  // in (0, 1]
  const double c[4] = {q.w, q.x, q.y, q.z};
  int n = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j, ++n) {  // Kahan: c holds what m lost
      const double y = k * c[i] * c[j] - sums.c[n];
      const double t = sums.m[n] + y;
      sums.c[n] = (t - sums.m[n]) - y;
      sums.m[n] = t;
    }
  return Status::ok;
}

Status chordal_mean(const MeanSums& sums, Quaternion& mean) {
  if (!(sums.scale > 0.0)) return Status::zero_norm;
  Eigen::Matrix4d M;
  int n = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j, ++n) M(i, j) = M(j, i) = sums.m[n] - sums.c[n];
  // M is symmetric positive semi-definite (a non-negative sum of q q^T), so
  // its singular value decomposition is its eigendecomposition, and the
  // first right singular vector (singular values sorted, largest first) is
  // the top eigenvector. Two-sided Jacobi on a square matrix: no QR
  // preconditioner, no heap, accurate to the last bits, and a fraction of
  // the WASM code of SelfAdjointEigenSolver (Householder tridiagonalisation
  // plus a general matrix product kernel, about 24 KB).
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(M, Eigen::ComputeFullV);
  const Eigen::Vector4d v = svd.matrixV().col(0);
  Quaternion unit;
  if (normalize({v(0), v(1), v(2), v(3)}, unit) != Status::ok) return Status::zero_norm;
  mean = canonical(unit);
  return Status::ok;
}

}  // namespace rotcalc
