#include "core/batch.hpp"

#include <Eigen/Core>
#include <cmath>

#include "core/angle_axis.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "core/rotation_vector.hpp"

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
// Output angles are computed in radians; other units (scale = pi/180 for
// degrees) divide afterwards, in a pass of their own, so radians pay for no
// divisions (x / 1 == x; a division per angle measured ~2 ns in WASM).
// The first `count` of every `stride` doubles are angles.
void to_units(double* out, std::size_t n, std::size_t stride, std::size_t count, double scale) {
  if (scale == 1.0) return;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < count; ++k) out[stride * i + k] /= scale;
}

BatchResult fail(Status s, std::size_t i, double d0 = 0.0, double d1 = 0.0) {
  BatchResult r;
  r.status = s;
  r.index = i;
  r.detail[0] = d0;
  r.detail[1] = d1;
  return r;
}
}  // namespace

BatchResult from_quaternions(const double* in, std::size_t n, bool scalar_first, double* q) {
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

BatchResult from_matrices(const double* in, std::size_t n, double tolerance, bool orthonormalize,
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

BatchResult from_angle_axis(const double* in, std::size_t n, double scale, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = in + 4 * i;
    Quaternion r;
    const Status s = quaternion_from_angle_axis(p[0] * scale, load3(p + 1), r);
    if (s != Status::ok) return fail(s, i, stable_norm(p[1], p[2], p[3]));
    store(r, q + 4 * i);
  }
  return {};
}

BatchResult from_rotation_vectors(const double* in, std::size_t n, double scale, double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    const Status s = quaternion_from_rotation_vector(load3(in + 3 * i) * scale, r);
    if (s != Status::ok) return fail(s, i);
    store(r, q + 4 * i);
  }
  return {};
}

BatchResult from_euler(const EulerSequence& seq, const double* in, std::size_t n, double scale,
                       double* q) {
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion r;
    const Status s = quaternion_from_euler(seq, load3(in + 3 * i) * scale, r);
    if (s != Status::ok) return fail(s, i);
    store(r, q + 4 * i);
  }
  return {};
}

void to_quaternions(const double* q, std::size_t n, bool scalar_first, double* out) {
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

void to_matrices(const double* q, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i)
    Eigen::Map<RowMajor3>(out + 9 * i) = matrix_from_quaternion(load(q + 4 * i));
}

void to_angle_axis(const double* q, std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const AngleAxis a = angle_axis_from_quaternion(load(q + 4 * i));
    out[4 * i] = a.angle;
    store3(a.axis, out + 4 * i + 1);
  }
  to_units(out, n, 4, 1, scale);
}

void to_rotation_vectors(const double* q, std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; ++i) store3(rotation_vector_from_quaternion(load(q + 4 * i)), out + 3 * i);
  to_units(out, n, 3, 3, scale);
}

void to_euler(const EulerSequence& seq, const double* q, std::size_t n, double scale, double* out,
              double* gimbal_lock) {
  for (std::size_t i = 0; i < n; ++i) {
    const EulerAngles e = euler_from_quaternion(seq, load(q + 4 * i));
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
      o[2 + 4 * k] = p.pairs[k].angle / scale;
      store3(p.pairs[k].axis, o + 3 + 4 * k);
    }
  }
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
    out[i] = angle_between(load(a + a_stride * i), load(b + b_stride * i)) / scale;
}

void magnitudes(const double* q, std::size_t n, double scale, double* out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = angle_axis_from_quaternion(load(q + 4 * i)).angle;
  to_units(out, n, 1, 1, scale);
}

BatchResult apply_checked(const double* q, std::size_t q_stride, const double* v,
                          std::size_t v_stride, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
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
