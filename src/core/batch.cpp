#include "core/batch.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

// Hand-written WASM SIMD for the functions marked ROTCALC_SIMD_FN (CMake
// option ROTCALC_SIMD): enabled per function, so the rest of the module compiles
// as before (with -msimd128 for the whole file the .wasm grew by 7 KB).
// These are apply and quaternion -> matrix; the other f64x2 kernels, which
// convert() and slerp_vectorized() reach, are in batch_simd.cpp.
#if defined(__EMSCRIPTEN__) && defined(ROTCALC_WASM_SIMD)
#include <wasm_simd128.h>
#define ROTCALC_SIMD_FN __attribute__((target("simd128")))
#endif

#include "core/align.hpp"
#include "core/batch_simd.hpp"
#include "core/angle.hpp"
#include "core/angle_axis.hpp"
#include "core/interpolation.hpp"
#include "core/lie.hpp"
#include "core/matrix.hpp"
#include "core/mean.hpp"
#include "core/mrp.hpp"
#include "core/quaternion.hpp"
#include "core/random.hpp"
#include "core/rotation_vector.hpp"

// The kernels that convert() composes are kept out of line: inlined into
// both their binding and convert() they were 5 KB more of WASM, for a call
// saved per chunk.
#define ROTCALC_KERNEL __attribute__((noinline))

namespace rotcalc {

namespace {
using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Quaternion load(const double* p) { return {p[0], p[1], p[2], p[3]}; }
void store(const Quaternion& q, double* p) {
  p[0] = q.w;
  p[1] = q.x;
  p[2] = q.y;
  p[3] = q.z;
}
Vector3 load3(const double* p) { return {p[0], p[1], p[2]}; }
void store3(const Vector3& v, double* p) {
  p[0] = v.x();
  p[1] = v.y();
  p[2] = v.z();
}
// Output angles are computed in radians; other units (scale = degree for
// degrees, angle.hpp) are converted afterwards, in a pass of their own, so
// radians pay for no divisions (a division per angle measured ~2 ns in WASM).
// The first `count` of every `stride` doubles are angles.
void to_units(double* out, std::size_t n, std::size_t stride, std::size_t count, double scale) {
  if (scale == radian) return;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < count; ++k) out[stride * i + k] = angle_in_unit(out[stride * i + k], scale);
}

}  // namespace

ROTCALC_KERNEL BatchResult from_quaternions(const double* in, std::size_t n, bool scalar_first, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = in + 4 * i;
    const Quaternion raw = scalar_first ? Quaternion{p[0], p[1], p[2], p[3]}
                                        : Quaternion{p[3], p[0], p[1], p[2]};
    Quaternion unit;
    const Status s = normalize(raw, unit);
    if (s != Status::ok) return fail(s, i, stable_norm(raw.w, raw.x, raw.y, raw.z));
    store(canonical(unit), q + 4 * i);
  }
  return {};
}

ROTCALC_KERNEL BatchResult from_matrices(const double* in, std::size_t n, double tolerance, bool orthonormalize,
                          double* q, double* distance) {
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix3 M = Eigen::Map<const RowMajor3>(in + 9 * i);
    Quaternion r;
    Status s;
    if (orthonormalize) {
      Matrix3 R;
      double dist = 0.0;
      s = nearest_rotation(M, R, &dist);
      if (s == Status::ok) {
        r = quaternion_from_matrix(R);
        if (distance) distance[i] = dist;
      }
    } else {
      s = quaternion_from_rotation_matrix(M, tolerance, r);
    }
    if (s != Status::ok) {
      const MatrixCheck c = all_finite(M) ? check_rotation(M) : MatrixCheck{NAN, NAN};
      return fail(s, i, c.orthogonality_error, c.determinant);
    }
    store(r, q + 4 * i);
  }
  return {};
}

ROTCALC_KERNEL BatchResult from_angle_axis(const double* in, std::size_t n, double scale, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = in + 4 * i;
    Quaternion r;
    const Status s = quaternion_from_angle_axis(p[0], scale, load3(p + 1), r);
    if (s != Status::ok) return fail(s, i, stable_norm(p[1], p[2], p[3]));
    store(r, q + 4 * i);
  }
  return {};
}

ROTCALC_KERNEL BatchResult from_rotation_vectors(const double* in, std::size_t n, double scale, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    const Status s = quaternion_from_rotation_vector(load3(in + 3 * i), scale, r);
    if (s != Status::ok) return fail(s, i);
    store(r, q + 4 * i);
  }
  return {};
}

ROTCALC_KERNEL BatchResult from_euler(const EulerSequence& seq, const double* in, std::size_t n, double scale,
                       double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    const Status s = quaternion_from_euler(seq, load3(in + 3 * i), scale, r);
    if (s != Status::ok) return fail(s, i);
    store(r, q + 4 * i);
  }
  return {};
}

ROTCALC_KERNEL void to_quaternions(const double* q, std::size_t n, bool scalar_first, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = q + 4 * i;
    double* o = out + 4 * i;
    if (scalar_first) {
      o[0] = p[0], o[1] = p[1], o[2] = p[2], o[3] = p[3];
    } else {
      o[0] = p[1], o[1] = p[2], o[2] = p[3], o[3] = p[0];
    }
  }
}

#ifdef ROTCALC_SIMD_FN
namespace {
// matrix_from_quaternion for quaternions i and i + 1 in the lanes of f64x2
// values, operation for operation as the scalar code (WASM has no fused
// multiply-add, and division is correctly rounded in both), so each lane's
// bits equal the scalar result's.
// ((a + b) - (c + d)) r and u s (r = 1 / n2, s = 2 r), each + 0.0, as the scalar code.
ROTCALC_SIMD_FN inline v128_t diagonal(v128_t a, v128_t b, v128_t c, v128_t d, v128_t r) {
  return wasm_f64x2_add(wasm_f64x2_mul(wasm_f64x2_sub(wasm_f64x2_add(a, b), wasm_f64x2_add(c, d)), r),
                        wasm_f64x2_splat(0.0));
}
ROTCALC_SIMD_FN inline v128_t off_diagonal(v128_t u, v128_t s) {
  return wasm_f64x2_add(wasm_f64x2_mul(u, s), wasm_f64x2_splat(0.0));
}
ROTCALC_SIMD_FN void matrix_lanes(v128_t w, v128_t x, v128_t y, v128_t z, double* o) {
  const v128_t ww = wasm_f64x2_mul(w, w), xx = wasm_f64x2_mul(x, x), yy = wasm_f64x2_mul(y, y),
               zz = wasm_f64x2_mul(z, z);
  const v128_t xy = wasm_f64x2_mul(x, y), xz = wasm_f64x2_mul(x, z), yz = wasm_f64x2_mul(y, z);
  const v128_t wx = wasm_f64x2_mul(w, x), wy = wasm_f64x2_mul(w, y), wz = wasm_f64x2_mul(w, z);
  const v128_t n2 = wasm_f64x2_add(wasm_f64x2_add(ww, xx), wasm_f64x2_add(yy, zz));
  const v128_t r = wasm_f64x2_div(wasm_f64x2_splat(1.0), n2), s = wasm_f64x2_mul(wasm_f64x2_splat(2.0), r);
  const v128_t e0 = diagonal(ww, xx, yy, zz, r), e1 = off_diagonal(wasm_f64x2_sub(xy, wz), s),
               e2 = off_diagonal(wasm_f64x2_add(xz, wy), s), e3 = off_diagonal(wasm_f64x2_add(xy, wz), s),
               e4 = diagonal(ww, yy, xx, zz, r), e5 = off_diagonal(wasm_f64x2_sub(yz, wx), s),
               e6 = off_diagonal(wasm_f64x2_sub(xz, wy), s), e7 = off_diagonal(wasm_f64x2_add(yz, wx), s),
               e8 = diagonal(ww, zz, xx, yy, r);
  // Lane 0 is matrix i (o[0..8]), lane 1 matrix i + 1 (o[9..17]).
  wasm_v128_store(o, wasm_i64x2_shuffle(e0, e1, 0, 2));
  wasm_v128_store(o + 2, wasm_i64x2_shuffle(e2, e3, 0, 2));
  wasm_v128_store(o + 4, wasm_i64x2_shuffle(e4, e5, 0, 2));
  wasm_v128_store(o + 6, wasm_i64x2_shuffle(e6, e7, 0, 2));
  wasm_v128_store(o + 8, wasm_i64x2_shuffle(e8, e0, 0, 3));
  wasm_v128_store(o + 10, wasm_i64x2_shuffle(e1, e2, 1, 3));
  wasm_v128_store(o + 12, wasm_i64x2_shuffle(e3, e4, 1, 3));
  wasm_v128_store(o + 14, wasm_i64x2_shuffle(e5, e6, 1, 3));
  wasm_v128_store(o + 16, wasm_i64x2_shuffle(e7, e8, 1, 3));
}
ROTCALC_SIMD_FN void matrix_pair(const double* p, double* o) {
  const v128_t a = wasm_v128_load(p), b = wasm_v128_load(p + 2), c = wasm_v128_load(p + 4),
               d = wasm_v128_load(p + 6);  // [w0 x0] [y0 z0] [w1 x1] [y1 z1]
  matrix_lanes(wasm_i64x2_shuffle(a, c, 0, 2), wasm_i64x2_shuffle(a, c, 1, 3), wasm_i64x2_shuffle(b, d, 0, 2),
               wasm_i64x2_shuffle(b, d, 1, 3), o);
}
}  // namespace
ROTCALC_SIMD_FN
#endif
ROTCALC_KERNEL void to_matrices(const double* q, std::size_t n, double* out) {
#ifdef ROTCALC_SIMD_FN
  // Two per step; an odd last one is paired with itself through a local
  // copy, so that the kernel has one call site (the .wasm is embedded in
  // the npm package, whose size has a budget).
  alignas(16) double last[8], result[18];
  for (std::size_t i = 0; i < n; i += 2) {
    const bool odd = i + 1 == n;
    if (odd)
      for (int k = 0; k < 8; ++k) last[k] = q[4 * i + (k & 3)];
    matrix_pair(odd ? last : q + 4 * i, odd ? result : out + 9 * i);
    if (odd)
      for (int k = 0; k < 9; ++k) out[9 * i + k] = result[k];
  }
#else
  for (std::size_t i = 0; i < n; ++i)
    Eigen::Map<RowMajor3>(out + 9 * i) = matrix_from_quaternion(load(q + 4 * i));
#endif
}

ROTCALC_KERNEL void to_angle_axis(const double* q, std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const AngleAxis a = angle_axis_from_quaternion(load(q + 4 * i));
    out[4 * i] = a.angle;
    store3(a.axis, out + 4 * i + 1);
  }
  to_units(out, n, 4, 1, scale);
}

ROTCALC_KERNEL void to_rotation_vectors(const double* q, std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; ++i) store3(rotation_vector_from_quaternion(load(q + 4 * i)), out + 3 * i);
  to_units(out, n, 3, 3, scale);
}

ROTCALC_KERNEL void to_euler(const EulerSequence& seq, const double* q, std::size_t n, double scale, double* out,
              double* gimbal_lock) {
  for (std::size_t i = 0; i < n; ++i) {
    const EulerAngles e = detail::euler_angles(seq, load(q + 4 * i));  // inline
    store3(e.angles, out + 3 * i);
    if (gimbal_lock) gimbal_lock[i] = e.gimbal_lock ? 1.0 : 0.0;
  }
  to_units(out, n, 3, 3, scale);
}

void to_angle_axis_pairs(const double* q, std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const AngleAxisPairs p = angle_axis_pairs(load(q + 4 * i));
    double* o = out + 10 * i;
    o[0] = static_cast<double>(p.kind);
    o[1] = p.count;
    for (int k = 0; k < 2; ++k) {
      o[2 + 4 * k] = angle_in_unit(p.pairs[k].angle, scale);
      store3(p.pairs[k].axis, o + 3 + 4 * k);
    }
  }
}

double rounding_tolerance(const double* m, int digits) {
  return rounding_tolerance(Matrix3(Eigen::Map<const RowMajor3>(m)), digits);
}

void check_matrices(const double* m, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix3 M = Eigen::Map<const RowMajor3>(m + 9 * i);
    const MatrixCheck c = check_rotation(M);
    out[2 * i] = c.orthogonality_error;
    out[2 * i + 1] = c.determinant;
  }
}

void multiply(const double* a, std::size_t a_stride, const double* b, std::size_t b_stride,
              std::size_t n, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion unit;
    // Renormalise: products of unit quaternions drift by an ulp each time.
    normalize(multiply(load(a + a_stride * i), load(b + b_stride * i)), unit);
    store(canonical(unit), q + 4 * i);
  }
}

void inverse(const double* q, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) store(canonical(conjugate(load(q + 4 * i))), out + 4 * i);
}

void apply(const double* q, std::size_t q_stride, const double* v, std::size_t v_stride,
           std::size_t n, bool inverse, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r = load(q + q_stride * i);
    if (inverse) r = conjugate(r);
    store3(rotate(r, load3(v + v_stride * i)), out + 3 * i);
  }
}

void angle_between(const double* a, std::size_t a_stride, const double* b, std::size_t b_stride,
                   std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; ++i)
    out[i] = angle_in_unit(angle_between(load(a + a_stride * i), load(b + b_stride * i)), scale);
}

// ---- MRP and Gibbs vectors, and the operations ------------------------------

ROTCALC_KERNEL BatchResult from_mrp(const double* in, std::size_t n, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    const Status s = quaternion_from_mrp(load3(in + 3 * i), r);
    if (s != Status::ok) return fail(s, i);
    store(r, q + 4 * i);
  }
  return {};
}

ROTCALC_KERNEL void to_mrp(const double* q, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) store3(mrp_from_quaternion(load(q + 4 * i)), out + 3 * i);
}

ROTCALC_KERNEL BatchResult from_rodrigues(const double* in, std::size_t n, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    const Status s = quaternion_from_rodrigues(load3(in + 3 * i), r);
    if (s != Status::ok) return fail(s, i);
    store(r, q + 4 * i);
  }
  return {};
}

ROTCALC_KERNEL BatchResult to_rodrigues(const double* q, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    Vector3 g;
    const Status s = rodrigues_from_quaternion(load(q + 4 * i), g);
    if (s != Status::ok) return fail(s, i);
    store3(g, out + 3 * i);
  }
  return {};
}

void to_euler_alternative(const EulerSequence& seq, const double* q, std::size_t n, double scale,
                          double* out, double* gimbal_lock) {
  for (std::size_t i = 0; i < n; ++i) {
    const EulerAngles e = alternative_euler(seq, euler_from_quaternion(seq, load(q + 4 * i)));
    store3(e.angles, out + 3 * i);
    if (gimbal_lock) gimbal_lock[i] = e.gimbal_lock ? 1.0 : 0.0;
  }
  to_units(out, n, 3, 3, scale);
}

void magnitudes(const double* q, std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; ++i)
    out[i] = angle_in_unit(angle_axis_from_quaternion(load(q + 4 * i)).angle, scale);
}

BatchResult power(const double* q, std::size_t q_stride, const double* t, std::size_t t_stride,
                  std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    const Status s = power(load(q + q_stride * i), t[t_stride * i], r);
    if (s != Status::ok) return fail(s, i);
    store(r, out + 4 * i);
  }
  return {};
}

ROTCALC_KERNEL BatchResult slerp(const double* a, std::size_t a_stride, const double* b, std::size_t b_stride,
                  const double* t, std::size_t t_stride, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    const Status s = slerp(load(a + a_stride * i), load(b + b_stride * i), t[t_stride * i], r);
    if (s != Status::ok) return fail(s, i);
    store(r, out + 4 * i);
  }
  return {};
}

BatchResult slerp_vectorized(const double* a, std::size_t a_stride, const double* b,
                             std::size_t b_stride, const double* t, std::size_t t_stride,
                             std::size_t n, double* out) {
#ifdef ROTCALC_HAVE_SIMD_KERNELS
  return simd::slerp(a, a_stride, b, b_stride, t, t_stride, n, out);
#else
  return slerp(a, a_stride, b, b_stride, t, t_stride, n, out);
#endif
}

BatchResult from_matrices_vectorized(const double* in, std::size_t n, double tolerance,
                                     bool orthonormalize, double* q, double* distance) {
#ifdef ROTCALC_HAVE_SIMD_KERNELS
  if (!orthonormalize) return simd::from_matrices(in, n, tolerance, q);
#endif
  return from_matrices(in, n, tolerance, orthonormalize, q, distance);
}

BatchResult from_rotation_vectors_vectorized(const double* in, std::size_t n, double scale, double* q) {
#ifdef ROTCALC_HAVE_SIMD_KERNELS
  if (scale == radian) return simd::from_rotation_vectors(in, n, q);
#endif
  return from_rotation_vectors(in, n, scale, q);
}

void to_rotation_vectors_vectorized(const double* q, std::size_t n, double scale, double* out) {
#ifdef ROTCALC_HAVE_SIMD_KERNELS
  simd::to_rotation_vectors(q, n, scale, out);
#else
  to_rotation_vectors(q, n, scale, out);
#endif
}

void to_euler_vectorized(const EulerSequence& seq, const double* q, std::size_t n, double scale,
                         double* out, double* gimbal_lock) {
#ifdef ROTCALC_HAVE_SIMD_KERNELS
  if (!gimbal_lock) return simd::to_euler(seq, q, n, scale, out);
#endif
  to_euler(seq, q, n, scale, out, gimbal_lock);
}

namespace {
MeanSums load_mean(const double* p) {
  MeanSums m;
  m.scale = p[0];
  for (int k = 0; k < 10; ++k) m.m[k] = p[1 + k];
  for (int k = 0; k < 10; ++k) m.c[k] = p[11 + k];
  return m;
}

AlignmentSums load_align(const double* p) {
  AlignmentSums S;
  S.weight_scale = p[0], S.a_scale = p[1], S.b_scale = p[2], S.weight_sum = p[3], S.count = p[4];
  S.Bs = Eigen::Map<const RowMajor3>(p + 5);
  S.has_primary = p[15] != 0.0;
  S.primary_a = load3(p + 16), S.primary_b = load3(p + 19);
  S.first_a = load3(p + 22), S.first_b = load3(p + 25);
  return S;
}

void store_align(const AlignmentSums& S, double* p) {
  p[0] = S.weight_scale, p[1] = S.a_scale, p[2] = S.b_scale, p[3] = S.weight_sum, p[4] = S.count;
  Eigen::Map<RowMajor3>(p + 5) = S.Bs;
  p[15] = S.has_primary ? 1.0 : 0.0;
  const Vector3* v[4] = {&S.primary_a, &S.primary_b, &S.first_a, &S.first_b};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 3; ++j) p[16 + 3 * k + j] = (*v[k])(j);
}
}  // namespace

BatchResult mean_accumulate(const double* q, const double* weights, std::size_t n, double* sums) {
  MeanSums m = load_mean(sums);
  BatchResult r;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights ? weights[i] : 1.0;
    const Status s = add_to_mean(m, load(q + 4 * i), w);
    if (s != Status::ok) {
      r = fail(s, i, w);
      break;
    }
  }
  sums[0] = m.scale;
  for (int k = 0; k < 10; ++k) sums[1 + k] = m.m[k];
  for (int k = 0; k < 10; ++k) sums[11 + k] = m.c[k];
  return r;
}

BatchResult mean_finish(const double* sums, double* q) {
  Quaternion r;
  const Status s = chordal_mean(load_mean(sums), r);
  if (s != Status::ok) return fail(s, 0);
  store(r, q);
  return {};
}

BatchResult align_accumulate(const double* a, const double* b, const double* weights,
                             std::size_t n, double* sums) {
  AlignmentSums S = load_align(sums);
  BatchResult r;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights ? weights[i] : 1.0;
    const Status s = add_pair(S, load3(a + 3 * i), load3(b + 3 * i), w);
    if (s != Status::ok) {
      r = fail(s, i, w);
      break;
    }
  }
  store_align(S, sums);
  return r;
}

BatchResult align_solve(const double* sums, double* out) {
  Alignment A;
  const Status s = solve_alignment(load_align(sums), A);
  if (s != Status::ok) return fail(s, 0);
  store(A.rotation, out);
  out[4] = A.determined ? 1.0 : 0.0;
  out[5] = A.has_sensitivity ? 1.0 : 0.0;
  Eigen::Map<RowMajor3>(out + 6) = A.sensitivity;
  return {};
}

void align_residuals(const double* a, const double* b, const double* weights, std::size_t n,
                     const double* q, double* sums) {
  const AlignmentSums S = load_align(sums);
  const Quaternion r = load(q);
  double residual = sums[14];
  for (std::size_t i = 0; i < n; ++i)
    add_residual(S, r, load3(a + 3 * i), load3(b + 3 * i), weights ? weights[i] : 1.0, residual);
  sums[14] = residual;
}

double align_rmsd(const double* sums) { return rmsd(load_align(sums), sums[14]); }
double align_rssd(const double* sums) { return rssd(load_align(sums), sums[14]); }

BatchResult from_two_vectors(const double* from, std::size_t from_stride, const double* to,
                             std::size_t to_stride, std::size_t n, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    int which = 0;
    const Status s = rotation_between_vectors(load3(from + from_stride * i),
                                              load3(to + to_stride * i), r, &which);
    if (s != Status::ok) return fail(s, i, which);
    store(r, q + 4 * i);
  }
  return {};
}

void random_quaternions(std::uint64_t seed, std::uint64_t first, std::size_t n, double* q) {
  for (std::size_t i = 0; i < n; ++i) store(random_quaternion(seed, first + i), q + 4 * i);
}

BatchResult from_frame_axes(const double* axes, int first, int second, double scale, double* out) {
  NearestRotation r;
  const Status s = rotation_from_frame_axes(load3(axes), first, load3(axes + 3), second, r);
  if (s != Status::ok) return fail(s, 0);
  store(quaternion_from_matrix(r.rotation), out);
  out[4] = r.distance;
  out[5] = angle_in_unit(r.angle, scale);
  return {};
}

BatchResult nearest_rotations(const double* m, std::size_t n, double scale, double* q,
                              double* distance, double* angle) {
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix3 M = Eigen::Map<const RowMajor3>(m + 9 * i);
    NearestRotation r;
    const Status s = nearest_rotation(M, r);
    if (s != Status::ok) {
      const MatrixCheck c = all_finite(M) ? check_rotation(M) : MatrixCheck{NAN, NAN};
      return fail(s, i, c.orthogonality_error, c.determinant);
    }
    store(quaternion_from_matrix(r.rotation), q + 4 * i);
    if (distance) distance[i] = r.distance;
    if (angle) angle[i] = angle_in_unit(r.angle, scale);
  }
  return {};
}

void hat(const double* e, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) Eigen::Map<RowMajor3>(out + 9 * i) = hat(load3(e + 3 * i));
}

void vee(const double* m, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i)
    store3(vee(Matrix3(Eigen::Map<const RowMajor3>(m + 9 * i))), out + 3 * i);
}

BatchResult exp_map(const double* e, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    Matrix3 R;
    const Status s = exp_map(load3(e + 3 * i), R);
    if (s != Status::ok) return fail(s, i);
    Eigen::Map<RowMajor3>(out + 9 * i) = R;
  }
  return {};
}

BatchResult log_map(const double* m, std::size_t n, double tolerance, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix3 M = Eigen::Map<const RowMajor3>(m + 9 * i);
    Vector3 e;
    const Status s = log_map(M, tolerance, e);
    if (s != Status::ok) {
      const MatrixCheck c = all_finite(M) ? check_rotation(M) : MatrixCheck{NAN, NAN};
      return fail(s, i, c.orthogonality_error, c.determinant);
    }
    store3(e, out + 3 * i);
  }
  return {};
}

BatchResult jacobians(JacobianKind kind, const double* e, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    Matrix3 J;
    const Status s = jacobian(kind, load3(e + 3 * i), J);
    if (s != Status::ok) return fail(s, i);
    Eigen::Map<RowMajor3>(out + 9 * i) = J;
  }
  return {};
}

std::size_t width(Kind kind) {
  switch (kind) {
    case Kind::quaternion:
    case Kind::angle_axis:
      return 4;
    case Kind::matrix:
      return 9;
    default:
      return 3;
  }
}

namespace {
BatchResult from_any(const Representation& from, const double* in, std::size_t n,
                     const ConvertOptions& o, double* q) {
  switch (from.kind) {
    case Kind::quaternion:
      return from_quaternions(in, n, o.scalar_first, q);
    case Kind::matrix:
      return from_matrices_vectorized(in, n, o.tolerance, o.orthonormalize, q, nullptr);
    case Kind::angle_axis:
      return from_angle_axis(in, n, o.scale, q);
    case Kind::rotation_vector:
      return from_rotation_vectors_vectorized(in, n, o.scale, q);
    case Kind::mrp:
      return from_mrp(in, n, q);
    case Kind::rodrigues:
      return from_rodrigues(in, n, q);
    case Kind::euler:
      return from_euler(from.seq, in, n, o.scale, q);
  }
  return fail(Status::bad_argument, 0);
}

BatchResult to_any(const Representation& to, const double* q, std::size_t n,
                   const ConvertOptions& o, double* out) {
  switch (to.kind) {
    case Kind::quaternion:
      to_quaternions(q, n, o.scalar_first, out);
      return {};
    case Kind::matrix:
      to_matrices(q, n, out);
      return {};
    case Kind::angle_axis:
      to_angle_axis(q, n, o.scale, out);
      return {};
    case Kind::rotation_vector:
      to_rotation_vectors_vectorized(q, n, o.scale, out);
      return {};
    case Kind::mrp:
      to_mrp(q, n, out);
      return {};
    case Kind::rodrigues:
      return to_rodrigues(q, n, out);
    case Kind::euler:
      to_euler_vectorized(to.seq, q, n, o.scale, out, nullptr);
      return {};
  }
  return fail(Status::bad_argument, 0);
}

// Quaternion -> matrix without normalising q first: the block's quaternions
// are copied as given (in w, x, y, z order) for to_matrices, whose
// matrix_from_quaternion scales each entry by 1 / |q|^2 and so gives
// R(q / |q|) from the input's own digits, not from their rounded quotients
// by |q|. A q whose squares would over- or underflow is scaled by a power of
// two first (exact; R is homogeneous of degree 0, so the bits are those of
// q itself). Non-finite and zero q fail as in from_quaternions.
BatchResult raw_quaternions(const double* in, std::size_t n, bool scalar_first, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = in + 4 * i;
    Quaternion r = scalar_first ? Quaternion{p[0], p[1], p[2], p[3]} : Quaternion{p[3], p[0], p[1], p[2]};
    const double s = r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z;
    if (!(s >= squares_min && s <= squares_max)) {
      if (!std::isfinite(r.w) || !std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z))
        return fail(Status::non_finite, i, stable_norm(r.w, r.x, r.y, r.z));
      const double m = std::max({std::abs(r.w), std::abs(r.x), std::abs(r.y), std::abs(r.z)});
      if (m == 0.0) return fail(Status::zero_norm, i, 0.0);
      const double k = detail::safe_scale(m);
      r = {r.w * k, r.x * k, r.y * k, r.z * k};
    }
    store(r, q + 4 * i);
  }
  return {};
}

#ifdef ROTCALC_SIMD_FN
// raw_quaternions and to_matrices in one step per pair, straight from the
// input (no block buffer): the range test is raw_quaternions' own sum, and
// a pair that fails it goes the scalar way (scaled, or reported).
ROTCALC_SIMD_FN BatchResult raw_matrices(const double* in, std::size_t n, bool scalar_first, double* out) {
  for (std::size_t i = 0; i < n; i += 2) {
    if (i + 2 <= n) {
      const double* p = in + 4 * i;
      const v128_t a = wasm_v128_load(p), b = wasm_v128_load(p + 2), c = wasm_v128_load(p + 4),
                   d = wasm_v128_load(p + 6);
      const v128_t l0 = wasm_i64x2_shuffle(a, c, 0, 2), l1 = wasm_i64x2_shuffle(a, c, 1, 3),
                   l2 = wasm_i64x2_shuffle(b, d, 0, 2), l3 = wasm_i64x2_shuffle(b, d, 1, 3);
      // Lanes l0..l3 hold components 0..3 of both: w, x, y, z or x, y, z, w.
      const v128_t w = scalar_first ? l0 : l3, x = scalar_first ? l1 : l0, y = scalar_first ? l2 : l1,
                   z = scalar_first ? l3 : l2;
      const v128_t s = wasm_f64x2_add(
          wasm_f64x2_add(wasm_f64x2_add(wasm_f64x2_mul(w, w), wasm_f64x2_mul(x, x)), wasm_f64x2_mul(y, y)),
          wasm_f64x2_mul(z, z));
      const v128_t ok = wasm_v128_and(wasm_f64x2_ge(s, wasm_f64x2_splat(squares_min)),
                                      wasm_f64x2_le(s, wasm_f64x2_splat(squares_max)));
      if (wasm_i64x2_all_true(ok)) {
        matrix_lanes(w, x, y, z, out + 9 * i);
        continue;
      }
    }
    alignas(16) double q[8];
    const std::size_t count = i + 2 <= n ? 2 : 1;
    BatchResult r = raw_quaternions(in + 4 * i, count, scalar_first, q);
    to_matrices(q, r.status == Status::ok ? count : r.index, out + 9 * i);
    if (r.status != Status::ok) {
      r.index += i;
      return r;
    }
  }
  return {};
}
#endif
}  // namespace

BatchResult convert(const Representation& from, const double* in, std::size_t n,
                    const Representation& to, const ConvertOptions& options, double* out) {
  const std::size_t wi = width(from.kind), wo = width(to.kind);
  const bool raw = from.kind == Kind::quaternion && to.kind == Kind::matrix;
#ifdef ROTCALC_SIMD_FN
  if (raw) return raw_matrices(in, n, options.scalar_first, out);
#endif
  alignas(16) double q[4 * convert_block];
  for (std::size_t start = 0; start < n; start += convert_block) {
    const std::size_t count = n - start < convert_block ? n - start : convert_block;
    BatchResult r = raw ? raw_quaternions(in + wi * start, count, options.scalar_first, q)
                        : from_any(from, in + wi * start, count, options, q);
    // The elements before a bad one are converted and written, as by the
    // kernels themselves.
    const std::size_t good = r.status == Status::ok ? count : r.index;
    BatchResult t = to_any(to, q, good, options, out + wo * start);
    if (t.status != Status::ok) r = t;  // a Gibbs vector's half turn comes first
    if (r.status != Status::ok) {
      r.index += start;
      return r;
    }
  }
  return {};
}

#ifdef ROTCALC_SIMD_FN
namespace {
// One rotation applied to vectors i and i + 1 in the lanes of f64x2 values:
// exactly the scalar rotate()'s operations in its order,
// t = 2 (u x v), v' = (v + w t) + u x t, so each lane's bits equal
// rotate()'s. The three vectors are transposed in and out with shuffles.
// rotate_pair writes nothing and return false when a result
// is not finite: an overflow inside, or a vector that is not finite (x, y,
// z enter their results' sums as terms, so a NaN or an infinity among them
// leaves a NaN or an infinity there: one check on the results finds both).
// The rotated pair as three lanes (rx, ry, rz), and whether all are finite.
struct RotatedPair {
  v128_t x, y, z;
  bool finite;
};
ROTCALC_SIMD_FN inline RotatedPair rotate_lanes(const v128_t (&r)[4], const double* p) {
  const v128_t a = wasm_v128_load(p), b = wasm_v128_load(p + 2), c = wasm_v128_load(p + 4);
  const v128_t x = wasm_i64x2_shuffle(a, b, 0, 3), y = wasm_i64x2_shuffle(a, c, 1, 2),
               z = wasm_i64x2_shuffle(b, c, 0, 3);
  const v128_t two = wasm_f64x2_splat(2.0);
  const v128_t &w = r[0], &ux = r[1], &uy = r[2], &uz = r[3];
  const v128_t tx = wasm_f64x2_mul(two, wasm_f64x2_sub(wasm_f64x2_mul(uy, z), wasm_f64x2_mul(uz, y)));
  const v128_t ty = wasm_f64x2_mul(two, wasm_f64x2_sub(wasm_f64x2_mul(uz, x), wasm_f64x2_mul(ux, z)));
  const v128_t tz = wasm_f64x2_mul(two, wasm_f64x2_sub(wasm_f64x2_mul(ux, y), wasm_f64x2_mul(uy, x)));
  const v128_t cx = wasm_f64x2_sub(wasm_f64x2_mul(uy, tz), wasm_f64x2_mul(uz, ty));
  const v128_t cy = wasm_f64x2_sub(wasm_f64x2_mul(uz, tx), wasm_f64x2_mul(ux, tz));
  const v128_t cz = wasm_f64x2_sub(wasm_f64x2_mul(ux, ty), wasm_f64x2_mul(uy, tx));
  const v128_t rx = wasm_f64x2_add(wasm_f64x2_add(x, wasm_f64x2_mul(w, tx)), cx);
  const v128_t ry = wasm_f64x2_add(wasm_f64x2_add(y, wasm_f64x2_mul(w, ty)), cy);
  const v128_t rz = wasm_f64x2_add(wasm_f64x2_add(z, wasm_f64x2_mul(w, tz)), cz);
  // An overflow inside (|v| near DBL_MAX): leave the pair to the scalar
  // rotate(), which rescales (see core/quaternion.hpp); a bad vector: to the
  // scalar loop, which reports it. x - x is 0 for a finite x, else NaN.
  const v128_t rzero = wasm_f64x2_add(
      wasm_f64x2_add(wasm_f64x2_sub(rx, rx), wasm_f64x2_sub(ry, ry)), wasm_f64x2_sub(rz, rz));
  return {rx, ry, rz, wasm_i64x2_all_true(wasm_f64x2_eq(rzero, wasm_f64x2_splat(0.0)))};
}
ROTCALC_SIMD_FN inline void store_rotated(const RotatedPair& v, double* o) {
  wasm_v128_store(o, wasm_i64x2_shuffle(v.x, v.y, 0, 2));
  wasm_v128_store(o + 2, wasm_i64x2_shuffle(v.z, v.x, 0, 3));
  wasm_v128_store(o + 4, wasm_i64x2_shuffle(v.y, v.z, 1, 3));
}
ROTCALC_SIMD_FN bool rotate_pair(const v128_t (&r)[4], const double* p, double* o) {
  const RotatedPair v = rotate_lanes(r, p);
  if (!v.finite) return false;
  store_rotated(v, o);
  return true;
}
}  // namespace
#endif

#ifdef ROTCALC_SIMD_FN
ROTCALC_SIMD_FN
#endif
BatchResult apply_checked(const double* q, std::size_t q_stride, const double* v,
                          std::size_t v_stride, std::size_t n, double* out) {
  std::size_t start = 0;
#ifdef ROTCALC_SIMD_FN
  // Two vectors per step, with one rotation for all or one rotation each;
  // the scalar loop below does the rest, and finds the bad element of a
  // pair that fails.
  if (q_stride == 0 && v_stride == 3) {
    const v128_t r[4] = {wasm_f64x2_splat(q[0]), wasm_f64x2_splat(q[1]), wasm_f64x2_splat(q[2]),
                         wasm_f64x2_splat(q[3])};
    while (start + 2 <= n && rotate_pair(r, v + 3 * start, out + 3 * start)) start += 2;
  } else if (q_stride == 4 && v_stride == 3) {
    for (; start + 2 <= n; start += 2) {
      const double* p = q + 4 * start;  // [w0 x0 y0 z0 w1 x1 y1 z1]
      const v128_t a = wasm_v128_load(p), b = wasm_v128_load(p + 2), c = wasm_v128_load(p + 4),
                   d = wasm_v128_load(p + 6);
      const v128_t r[4] = {wasm_i64x2_shuffle(a, c, 0, 2), wasm_i64x2_shuffle(a, c, 1, 3),
                           wasm_i64x2_shuffle(b, d, 0, 2), wasm_i64x2_shuffle(b, d, 1, 3)};
      if (!rotate_pair(r, v + 3 * start, out + 3 * start)) break;
    }
  }
#endif
  for (std::size_t i = start; i < n; ++i) {
    const double* p = v + v_stride * i;
    // x - x is 0 for a finite x and NaN otherwise (no overflow, unlike x + y + z).
    if (!((p[0] - p[0]) + (p[1] - p[1]) + (p[2] - p[2]) == 0.0)) {
      const int k = !std::isfinite(p[0]) ? 0 : !std::isfinite(p[1]) ? 1 : 2;
      return fail(Status::non_finite, i, k);
    }
    store3(rotate(load(q + q_stride * i), load3(p)), out + 3 * i);
  }
  return {};
}

}  // namespace rotcalc
