#include "core/align.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/quaternion.hpp"

namespace rotcalc {

namespace {
constexpr double eps = 2.220446049250313e-16;

double max_abs(const Vector3& v) { return v.cwiseAbs().maxCoeff(); }

// v / |v| in two steps (scale by the largest |component| first), so that
// vectors like 1e-300 * (1, 2, 3) or 1e300 * (1, 2, 3) normalise exactly.
Vector3 unit(const Vector3& v) {
  const Vector3 s = v / max_abs(v);
  return s / s.norm();
}
}  // namespace

Status rotation_between_vectors(const Vector3& from, const Vector3& to, Quaternion& q, int* which) {
  const Vector3* in[2] = {&from, &to};
  for (int k = 0; k < 2; ++k) {
    const Status s = !in[k]->allFinite()      ? Status::non_finite
                     : max_abs(*in[k]) == 0.0 ? Status::zero_norm
                                              : Status::ok;
    if (s != Status::ok) {
      if (which) *which = k;
      return s;
    }
  }
  const Vector3 u = unit(from), v = unit(to);
  const double d = u.dot(v);
  Vector3 axis = d >= 0.0 ? u.cross(v - u) : u.cross(v + u);  // both equal u x v
  double half = std::atan2((u - v).norm(), (u + v).norm());   // theta / 2 in [0, pi/2]
  if (max_abs(axis) == 0.0) {
    if (d > 0.0) {  // parallel
      q = Quaternion{};
      return Status::ok;
    }
    int k = 0;  // anti-parallel: any axis perpendicular to u will do
    const Vector3 a = u.cwiseAbs();
    if (a.y() < a(k)) k = 1;
    if (a.z() < a(k)) k = 2;
    axis = u.cross(Vector3::Unit(k));
    half = 0.5 * 3.14159265358979323846;
  }
  const Vector3 n = unit(axis);
  const double s = std::sin(half);
  Quaternion unit_q;
  normalize({std::cos(half), s * n.x(), s * n.y(), s * n.z()}, unit_q);
  q = canonical(unit_q);
  return Status::ok;
}

Status add_pair(AlignmentSums& S, const Vector3& a, const Vector3& b, double w) {
  if (std::isnan(w) || !a.allFinite() || !b.allFinite()) return Status::non_finite;
  if (w < 0.0) return Status::bad_argument;
  const double ma = max_abs(a), mb = max_abs(b);
  if (std::isinf(w)) {  // the primary pair: only its directions count
    if (S.has_primary) return Status::bad_argument;
    if (ma == 0.0 || mb == 0.0) return Status::zero_norm;
    S.has_primary = true;
    S.primary_a = unit(a), S.primary_b = unit(b);
    S.count += 1.0;
    return Status::ok;
  }
  if (S.count == 0.0) S.first_a = a, S.first_b = b;
  S.count += 1.0;
  if (w == 0.0) return Status::ok;
  // Raise a scale only when a larger value arrives, rescaling what is there.
  double f = 1.0;
  if (w > S.weight_scale) {
    f *= S.weight_scale / w;
    S.weight_sum *= S.weight_scale / w;
    S.weight_scale = w;
  }
  if (ma > S.a_scale) f *= S.a_scale / ma, S.a_scale = ma;
  if (mb > S.b_scale) f *= S.b_scale / mb, S.b_scale = mb;
  if (f != 1.0) S.Bs *= f;
  const double k = w / S.weight_scale;
  S.weight_sum += k;
  if (ma > 0.0 && mb > 0.0) S.Bs += (k * (a / S.a_scale)) * (b / S.b_scale).transpose();
  return Status::ok;
}

namespace {
// The primary-pair solve (align.hpp): R_p, then the turn phi about a_p that
// the secondary pairs, summed in Bs, choose. Rounding leaves |(sin, cos)|
// near 16 eps |M| when every secondary c_i lies along a_p: phi is then
// noise, and the least-angle R_p is kept.
void solve_with_primary(const Vector3& ap, const Vector3& bp, const Matrix3* Bs, Alignment& out) {
  Quaternion qp;
  rotation_between_vectors(bp, ap, qp);  // unit, non-zero: cannot fail
  out.rotation = qp;
  if (!Bs) return;
  const Matrix3 M = *Bs * matrix_from_quaternion(qp).transpose();  // sum w a c^T
  const double sin_sum = ap.dot(Vector3(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)));
  const double cos_sum = M.trace() - ap.dot(M * ap);
  const double size = M.norm();
  if (!(std::hypot(sin_sum, cos_sum) > 16.0 * eps * size)) return;
  double s, c;
  sin_cos(0.5 * std::atan2(sin_sum, cos_sum), s, c);
  Quaternion q;
  normalize(multiply({c, s * ap.x(), s * ap.y(), s * ap.z()}, qp), q);
  out.rotation = canonical(q);
  out.determined = true;
}
}  // namespace

Status solve_alignment(const AlignmentSums& S, Alignment& out) {
  out = Alignment{};
  if (S.has_primary) {
    const bool secondary = S.weight_sum > 0.0 && S.Bs.cwiseAbs().maxCoeff() > 0.0;
    solve_with_primary(S.primary_a, S.primary_b, secondary ? &S.Bs : nullptr, out);
    return Status::ok;
  }
  if (S.count == 1.0) {  // the only pair: as a primary one (SciPy 1.15)
    if (max_abs(S.first_a) == 0.0 || max_abs(S.first_b) == 0.0) return Status::zero_norm;
    solve_with_primary(unit(S.first_a), unit(S.first_b), nullptr, out);
    return Status::ok;
  }
  if (!(S.weight_sum > 0.0) || S.Bs.cwiseAbs().maxCoeff() == 0.0) return Status::zero_norm;
  const Eigen::JacobiSVD<Matrix3> svd(S.Bs, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Matrix3& U = svd.matrixU();
  const Matrix3& V = svd.matrixV();
  const Vector3 sigma = svd.singularValues();  // sorted, decreasing, >= 0
  if (sigma(1) <= 16.0 * eps * sigma(0)) {
    // Rank 1: B = sigma_0 u v^T, and trace(R^T B) = sigma_0 u . (R v) is
    // largest for any R with R v = u; take the one of least angle.
    return rotation_between_vectors(V.col(0), U.col(0), out.rotation);
  }
  const double d = (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Matrix3 R = U * Vector3(1.0, 1.0, d).asDiagonal() * V.transpose();
  out.rotation = quaternion_from_matrix(R);
  out.determined = true;

  const double s0 = sigma(0), s1 = sigma(1), s2 = d * sigma(2);
  const double zeta = (s0 + s1) * (s1 + s2) * (s2 + s0);
  const double kappa = s0 * s1 + s1 * s2 + s2 * s0;
  if (zeta > 0.0) {
    // With B = c Bs, c = weight_scale a_scale b_scale, and mean(w) =
    // weight_scale weight_sum / count, the c's cancel to 1 / (a_scale b_scale).
    const double k = (S.weight_sum / S.count) / (zeta * S.a_scale * S.b_scale);
    const Matrix3 P = k * (kappa * Matrix3::Identity() + S.Bs * S.Bs.transpose());
    if (P.allFinite()) {
      out.sensitivity = P;
      out.has_sensitivity = true;
    }
  }
  return Status::ok;
}

void add_residual(const AlignmentSums& S, const Quaternion& rotation, const Vector3& a,
                  const Vector3& b, double w, double& residual) {
  const double s = std::max(S.a_scale, S.b_scale);
  if (!(w > 0.0) || std::isinf(w) || !(s > 0.0)) return;  // infinite: aligned
  residual += (w / S.weight_scale) * (a / s - rotate(rotation, b / s)).squaredNorm();
}

double rmsd(const AlignmentSums& S, double residual) {
  if (!(S.weight_sum > 0.0)) return 0.0;
  return std::max(S.a_scale, S.b_scale) * std::sqrt(residual / S.weight_sum);
}

double rssd(const AlignmentSums& S, double residual) {
  if (!(S.weight_sum > 0.0)) return 0.0;
  return std::max(S.a_scale, S.b_scale) * std::sqrt(S.weight_scale) * std::sqrt(residual);
}

}  // namespace rotcalc
