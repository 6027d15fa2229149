#include "core/keyframes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/LU>  // the 3x3 closed-form inverse

#include "core/lie.hpp"
#include "core/quaternion.hpp"
#include "core/rotation_vector.hpp"

namespace rotcalc {
namespace {

Quaternion load(const double* p) { return {p[0], p[1], p[2], p[3]}; }
void store(const Quaternion& q, double* p) {
  p[0] = q.w, p[1] = q.x, p[2] = q.y, p[3] = q.z;
}
Vector3 load3(const double* p) { return {p[0], p[1], p[2]}; }
void store3(const Vector3& v, double* p) { p[0] = v.x(), p[1] = v.y(), p[2] = v.z(); }

// a b = p + e and a + b = s + e exactly: Dekker's product (no fused
// multiply-add: CMakeLists.txt compiles this file with -ffp-contract=off)
// and Knuth's two-sum.
void two_product(double a, double b, double& p, double& e) {
  constexpr double split = 134217729.0;  // 2^27 + 1
  p = a * b;
  const double ca = split * a, ah = ca - (ca - a), al = a - ah;
  const double cb = split * b, bh = cb - (cb - b), bl = b - bh;
  e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}
void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double z = s - a;
  e = (a - (s - z)) + (b - z);
}

// p(s) = ((c0 s + c1) s + c2) s by compensated Horner (Graillat, Langlois
// and Louvet, 2005): as accurate as Horner in twice the precision, then
// rounded. The terms of a segment's cubic can be many times |p| (large
// rates at the keyframes cancelling), and plain Horner's error grows with
// them: the accuracy report measured 14.9 eps of rotation at worst, against
// 3.9 for the slerp. Plain Horner where the splitting would overflow.
double cubic(double c0, double c1, double c2, double s) {
  double r, p, pe, se;
  two_product(c0, s, p, pe);
  two_sum(p, c1, r, se);
  double err = pe + se;
  two_product(r, s, p, pe);
  two_sum(p, c2, r, se);
  err = err * s + (pe + se);
  two_product(r, s, p, pe);
  err = err * s + pe;
  const double out = p + err;
  return std::isfinite(out) ? out : ((c0 * s + c1) * s + c2) * s;
}

// q_k exp(p), canonical.
__attribute__((noinline)) Quaternion from_segment(const Quaternion& qk, const Vector3& p) {
  Quaternion e;
  quaternion_from_rotation_vector(p, e);  // finite p: always ok
  Quaternion out;
  normalize(multiply(qk, e), out);
  return canonical(out);
}

// The part of the angular acceleration that is not J_r(p) p'':
//   w' = J_r(p) p'' + (p . p') (k1 (p x p') + k2 (p x (p x p'))) + k3 (p' x (p x p'))
// with t = |p| and
//   k1 = (2 (1 - cos t) - t sin t)/t^4, k2 = (3 sin t - t cos t - 2t)/t^5,
//   k3 = (t - sin t)/t^3.
// Below t = 0.1 their Taylor series (first omitted terms under 1e-18
// relative there; the closed forms cancel: 0/0 at t = 0), above it the closed
// forms, with 1 - cos t as 2 sin^2(t/2).
// Not inlined (nor jacobian_of): called from a few places, not in a hot loop,
// and each inlined copy was kilobytes of unrolled 3x3 arithmetic in the .wasm.
__attribute__((noinline)) Vector3 acceleration_nonlinear_term(const Vector3& p, const Vector3& dp) {
  const double t = p.norm();
  double k1, k2, k3;
  if (t < 0.1) {
    const double t2 = t * t;
    k1 = 1.0 / 12 - t2 * (1.0 / 180 - t2 * (1.0 / 6720 - t2 * (1.0 / 453600 - t2 / 47900160)));
    k2 = -1.0 / 60 + t2 * (1.0 / 1260 - t2 * (1.0 / 60480 - t2 * (1.0 / 4989600 - t2 / 622702080)));
    k3 = 1.0 / 6 - t2 * (1.0 / 120 - t2 * (1.0 / 5040 - t2 * (1.0 / 362880 - t2 / 39916800)));
  } else {
    const double s = std::sin(t), c = std::cos(t), h = std::sin(0.5 * t);
    const double t2 = t * t;
    k1 = (4.0 * h * h - t * s) / (t2 * t2);
    k2 = (3.0 * s - t * c - 2.0 * t) / (t2 * t2 * t);
    k3 = (t - s) / (t2 * t);
  }
  const Vector3 cp = p.cross(dp);
  return p.dot(dp) * (k1 * cp + k2 * p.cross(cp)) + k3 * dp.cross(cp);
}

__attribute__((noinline)) Matrix3 jacobian_of(JacobianKind kind, const Vector3& p) {
  Matrix3 J;
  jacobian(kind, p, J);  // |p| <= pi here: finite
  return J;
}

}  // namespace

BatchResult check_times(const double* times, std::size_t n) {
  if (n < 2) return fail(Status::bad_argument, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(times[k])) return fail(Status::non_finite, k, times[k]);
    if (k > 0 && !(times[k] > times[k - 1])) return fail(Status::bad_argument, k, times[k]);
  }
  return {};
}

std::size_t segment_of(const double* times, std::size_t n, double t) {
  // The first time above t, minus one (SciPy's searchsorted(..., 'right') - 1).
  const std::size_t above = static_cast<std::size_t>(std::upper_bound(times, times + n, t) - times);
  return above == 0 ? 0 : std::min(above - 1, n - 2);
}

void segment_rotation_vectors(const double* q, std::size_t n, double* r) {
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Quaternion rel = between(load(q + 4 * k), load(q + 4 * (k + 1)));  // exact for equal keyframes
    Quaternion unit;
    normalize(rel, unit);
    store3(rotation_vector_from_quaternion(unit), r + 3 * k);
  }
}

BatchResult keyframe_slerp(const double* times, const double* q, const double* r, std::size_t n,
                           const double* t, std::size_t m, double* out) {
  for (std::size_t i = 0; i < m; ++i) {
    if (!std::isfinite(t[i])) return fail(Status::non_finite, i, t[i]);
    const std::size_t k = segment_of(times, n, t[i]);
    const double a = (t[i] - times[k]) / (times[k + 1] - times[k]);
    store(from_segment(load(q + 4 * k), a * load3(r + 3 * k)), out + 4 * i);
  }
  return {};
}

BatchResult spline_coefficients(const double* times, const double* q, std::size_t n,
                                double* coefficients) {
  const std::size_t segments = n - 1;
  std::vector<Vector3> r(segments), rate(segments), dp_end(segments);
  std::vector<double> dt(segments);
  segment_rotation_vectors(q, n, reinterpret_cast<double*>(r.data()));
  for (std::size_t k = 0; k < segments; ++k) dt[k] = times[k + 1] - times[k];
  // rate[k]: the angular rate w_k at keyframe k; dp_end[k] = p_k'(dt_k), the
  // derivative of segment k's rotation vector at its end, J_r(r_k)^-1 w_{k+1}.
  // The first and last rates are the slerp's, r_0/dt_0 and r_{n-2}/dt_{n-2}.
  for (std::size_t k = 0; k < segments; ++k) rate[k] = r[k] / dt[k];
  if (segments == 1) {
    dp_end[0] = rate[0];  // the slerp
  } else {
    // Continuity of the acceleration at inner keyframe j = 1 .. n-2, unknown w_j:
    //   (2/dt_{j-1}) J_r(r_{j-1}) w_{j-1} + 4 (1/dt_{j-1} + 1/dt_j) w_j + (2/dt_j) J_r(r_j)^-1 w_{j+1}
    //     = 6 (r_{j-1}/dt_{j-1}^2 + r_j/dt_j^2) - N(r_{j-1}, J_r(r_{j-1})^-1 w_j)
    // (N: acceleration_nonlinear_term), w_0 and w_{n-1} known. x[i] holds
    // w_{i+1} (x[n-2] = w_{n-1}, fixed) and starts, as SciPy's does, at
    // r_i/dt_i, so that the iteration stops where SciPy's stops. Block
    // Thomas elimination, factorised once: the matrix does not change.
    const std::size_t inner = segments - 1;
    std::vector<Matrix3> Jr(segments), Jr_inv(segments);
    for (std::size_t k = 0; k < segments; ++k) {
      Jr[k] = jacobian_of(JacobianKind::right, r[k]);
      Jr_inv[k] = jacobian_of(JacobianKind::right_inverse, r[k]);
    }
    std::vector<Vector3> x(rate), b0(inner), y(inner);
    const Vector3 first = rate[0];
    for (std::size_t i = 0; i < inner; ++i) {
      b0[i] = 6.0 * (r[i] / (dt[i] * dt[i]) + r[i + 1] / (dt[i + 1] * dt[i + 1]));
    }
    b0[0] -= (2.0 / dt[0]) * (Jr[0] * first);
    b0[inner - 1] -= (2.0 / dt[inner]) * (Jr_inv[inner] * x[inner]);
    // Row i: L_i y_{i-1} + d_i y_i + U_i y_{i+1} = b_i.
    // M_i = d_i I - L_i M_{i-1}^-1 U_{i-1} stays diagonally dominant
    // (d_i = 4/dt_{i-1} + 4/dt_i against |L_i|, |U_i| <= 2/dt |J|, with
    // |J_r| <= 1 and |J_r^-1| <= pi/2 for |r| <= pi): its closed-form 3x3
    // inverse is as accurate as a pivoted LU here, and a fifth of its code.
    std::vector<Matrix3> inverse(inner), upper(inner);  // M_i^-1, M_i^-1 U_i
    for (std::size_t i = 0; i < inner; ++i) {
      Matrix3 M = 4.0 * (1.0 / dt[i] + 1.0 / dt[i + 1]) * Matrix3::Identity();
      if (i > 0) M -= (2.0 / dt[i]) * Jr[i] * upper[i - 1];
      inverse[i] = M.inverse();
      if (i + 1 < inner) upper[i] = inverse[i] * ((2.0 / dt[i + 1]) * Jr_inv[i + 1]);
    }
    for (int iteration = 0; iteration < 10; ++iteration) {
      for (std::size_t i = 0; i < inner; ++i) {
        Vector3 b = b0[i] - acceleration_nonlinear_term(r[i], Jr_inv[i] * x[i]);
        if (i > 0) b -= (2.0 / dt[i]) * (Jr[i] * y[i - 1]);
        y[i] = inverse[i] * b;
      }
      for (std::size_t i = inner - 1; i-- > 0;) y[i] -= upper[i] * y[i + 1];
      bool settled = true;
      for (std::size_t i = 0; i < inner; ++i) {
        settled = settled && ((y[i] - x[i]).cwiseAbs().array() < 1e-9 * (1.0 + y[i].array().abs())).all();
        x[i] = y[i];
      }
      if (settled) break;
    }
    for (std::size_t k = 0; k < segments; ++k) {
      dp_end[k] = Jr_inv[k] * x[k];
      if (k > 0) rate[k] = x[k - 1];
    }
  }
  for (std::size_t k = 0; k < segments; ++k) {
    // The cubic with p(0) = 0, p'(0) = w_k, p(dt) = r_k, p'(dt) = dp_end[k].
    const double h = dt[k];
    const Vector3 c0 = (-2.0 * r[k] + h * rate[k] + h * dp_end[k]) / (h * h * h);
    const Vector3 c1 = (3.0 * r[k] - 2.0 * h * rate[k] - h * dp_end[k]) / (h * h);
    if (!c0.allFinite() || !c1.allFinite() || !rate[k].allFinite()) {
      // The coupled solve spreads one interval's overflow to its neighbours:
      // unless this one's own 1/dt^3 overflows, name the first that does.
      const auto overflows = [&](std::size_t j) { return !std::isfinite(1.0 / (dt[j] * dt[j] * dt[j])); };
      if (!overflows(k)) {
        for (std::size_t j = 0; j < segments; ++j) {
          if (overflows(j)) return fail(Status::non_finite, j);
        }
      }
      return fail(Status::non_finite, k);
    }
    store3(c0, coefficients + 9 * k);
    store3(c1, coefficients + 9 * k + 3);
    store3(rate[k], coefficients + 9 * k + 6);
  }
  return {};
}

BatchResult spline_evaluate(const double* times, const double* q, const double* coefficients,
                            std::size_t n, const double* t, std::size_t m, int order,
                            double* out) {
  if (order < 0 || order > 2) return fail(Status::bad_argument, 0, order);
  for (std::size_t i = 0; i < m; ++i) {
    if (!std::isfinite(t[i])) return fail(Status::non_finite, i, t[i]);
    const std::size_t k = segment_of(times, n, t[i]);
    const double s = t[i] - times[k];
    const Vector3 c0 = load3(coefficients + 9 * k), c1 = load3(coefficients + 9 * k + 3),
                  c2 = load3(coefficients + 9 * k + 6);
    const Vector3 p(cubic(c0.x(), c1.x(), c2.x(), s), cubic(c0.y(), c1.y(), c2.y(), s),
                    cubic(c0.z(), c1.z(), c2.z(), s));
    if (order == 0) {
      store(from_segment(load(q + 4 * k), p), out + 4 * i);
      continue;
    }
    const Vector3 dp = (3.0 * c0 * s + 2.0 * c1) * s + c2;
    const Matrix3 Jr = jacobian_of(JacobianKind::right, p);
    if (order == 1) {
      store3(Jr * dp, out + 3 * i);
    } else {
      const Vector3 ddp = 6.0 * c0 * s + 2.0 * c1;
      store3(Jr * ddp + acceleration_nonlinear_term(p, dp), out + 3 * i);
    }
  }
  return {};
}

}  // namespace rotcalc
