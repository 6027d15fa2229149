#include "core/batch_interpolation.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/quaternion.hpp"

namespace rotcalc {

BatchResult slerp_quaternions(const double* a, std::size_t a_stride, const double* b,
                              std::size_t b_stride, const double* t, std::size_t t_stride,
                              std::size_t n, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = t[t_stride * i];
    if (!std::isfinite(ti)) {
      BatchResult r;
      r.status = Status::non_finite;
      r.index = i;
      r.detail[0] = ti;
      return r;
    }
    const double* pa = a + a_stride * i;
    const double* pb = b + b_stride * i;
    double* o = q + 4 * i;
    const double aw = pa[0], ax = pa[1], ay = pa[2], az = pa[3];
    const double dot = aw * pb[0] + ax * pb[1] + ay * pb[2] + az * pb[3];
    const double s = dot < 0.0 ? -1.0 : 1.0;  // +-b name one rotation: take the shorter arc
    const double bw = s * pb[0], bx = s * pb[1], by = s * pb[2], bz = s * pb[3];
    if (ti == 0.0 || ti == 1.0) {  // the endpoints, exactly (both are canonical unit inputs)
      const double* e = ti == 0.0 ? pa : pb;
      o[0] = e[0], o[1] = e[1], o[2] = e[2], o[3] = e[3];
      continue;
    }
    const double dw = bw - aw, dx = bx - ax, dy = by - ay, dz = bz - az;
    const double pw = bw + aw, px = bx + ax, py = by + ay, pz = bz + az;
    const double d2 = dw * dw + dx * dx + dy * dy + dz * dz;
    const double p2 = pw * pw + px * px + py * py + pz * pz;
    const double d = std::sqrt(d2), p = std::sqrt(p2);
    double ka, kb;
    if (d == 0.0) {  // a = b (to the last bit after squaring): every t gives a
      ka = 1.0, kb = 0.0;
    } else {
      // std::atan2 rather than fast_atan2 (core/atan2.hpp): here, between the
      // sines, it measured faster (64 vs 71 ns per slerp in WASM).
      const double omega = 2.0 * std::atan2(d, p);
      const double inv_sin = (d2 + p2) / (2.0 * d * p);  // 1 / sin(Omega)
      ka = std::sin((1.0 - ti) * omega) * inv_sin;
      kb = std::sin(ti * omega) * inv_sin;
    }
    Quaternion unit;
    // Renormalise: the combination is unit only to a few ulps.
    normalize({ka * aw + kb * bw, ka * ax + kb * bx, ka * ay + kb * by, ka * az + kb * bz}, unit);
    const Quaternion c = canonical(unit);
    o[0] = c.w, o[1] = c.x, o[2] = c.y, o[3] = c.z;
  }
  return {};
}

BatchResult accumulate_outer_products(const double* q, const double* w, std::size_t n,
                                      double* sums) {
  double* c = sums + 10;  // Kahan compensations: the error stays O(eps), not O(n eps)
  BatchResult result;
  for (std::size_t i = 0; i < n; ++i) {
    const double wi = w ? w[i] : 1.0;
    if (!(wi >= 0.0) || !std::isfinite(wi)) {
      result.status = std::isfinite(wi) ? Status::bad_argument : Status::non_finite;
      result.index = i;
      result.detail[0] = wi;
      break;
    }
    const double* p = q + 4 * i;
    const double a = p[0], b = p[1], cc = p[2], d = p[3];
    const double wa = wi * a, wb = wi * b, wc = wi * cc;
    const double terms[10] = {wa * a, wa * b, wa * cc, wa * d, wb * b,
                              wb * cc, wb * d, wc * cc, wc * d, wi * d * d};
    for (int k = 0; k < 10; ++k) {
      const double y = terms[k] - c[k];
      const double t = sums[k] + y;
      c[k] = (t - sums[k]) - y;
      sums[k] = t;
    }
  }
  return result;
}

Status mean_from_outer_products(const double* sums, double* q) {
  Eigen::Matrix4d M;
  M << sums[0], sums[1], sums[2], sums[3],  //
      sums[1], sums[4], sums[5], sums[6],   //
      sums[2], sums[5], sums[7], sums[8],   //
      sums[3], sums[6], sums[8], sums[9];
  if (!M.allFinite()) return Status::non_finite;
  // trace = sum_i w_i |q_i|^2 = sum_i w_i: zero exactly when every weight is.
  if (!(M.trace() > 0.0)) return Status::zero_norm;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(M);
  if (solver.info() != Eigen::Success) return Status::bad_argument;
  const Eigen::Vector4d v = solver.eigenvectors().col(3);  // eigenvalues ascend
  Quaternion unit;
  const Status s = normalize({v[0], v[1], v[2], v[3]}, unit);
  if (s != Status::ok) return s;
  const Quaternion c = canonical(unit);
  q[0] = c.w, q[1] = c.x, q[2] = c.y, q[3] = c.z;
  return Status::ok;
}

}  // namespace rotcalc
