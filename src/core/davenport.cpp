#include "core/davenport.hpp"

#include <cmath>

#include "core/angle.hpp"
#include "core/atan2.hpp"
#include "core/quaternion.hpp"

namespace rotcalc {

namespace {
// Not inlined (here and below): these run once per call or per rotation of
// rarely used kernels, where each inlined copy only grows the .wasm.
[[gnu::noinline]] Quaternion about(const Vector3& n, double angle, double unit) {
  double s, c;
  half_angle_sin_cos(angle, unit, s, c);
  return Quaternion{c, s * n[0], s * n[1], s * n[2]};
}

double dot(const Vector3& a, const Vector3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

BatchResult davenport_axes(const double* axes, bool intrinsic, DavenportAxes& out) {
  out.intrinsic = intrinsic;
  for (int k = 0; k < 3; ++k) {
    const Vector3 v(axes[3 * k], axes[3 * k + 1], axes[3 * k + 2]);
    if (!v.allFinite()) return fail(Status::non_finite, k);
    if (normalize(v, out.axis[k]) != Status::ok) return fail(Status::zero_norm, k);
  }
  for (int k = 0; k < 2; ++k) {
    const double cosine = dot(out.axis[k], out.axis[k + 1]);
    if (!(std::abs(cosine) < davenport_orthogonality_band)) {
      return fail(Status::not_orthogonal, k, cosine);
    }
  }
  return BatchResult{};
}

[[gnu::noinline]] Quaternion quaternion_from_davenport(const DavenportAxes& axes,
                                                      const Vector3& angles, double unit) {
  const Quaternion a = about(axes.axis[0], angles[0], unit);
  const Quaternion b = about(axes.axis[1], angles[1], unit);
  const Quaternion c = about(axes.axis[2], angles[2], unit);
  return compose_turns(a, b, c, axes.intrinsic);
}

[[gnu::noinline]] EulerAngles davenport_from_quaternion(const DavenportAxes& axes,
                                                       const Quaternion& q) {
  const bool extrinsic = !axes.intrinsic;
  const Vector3& n1 = axes.axis[extrinsic ? 0 : 2];
  Vector3 n2 = axes.axis[1];
  const Vector3& n3 = axes.axis[extrinsic ? 2 : 0];
  Vector3 cross = n1.cross(n2);
  double lambda = fast_atan2(dot(n3, cross), dot(n3, n1));
  const bool reversed = lambda < 0.0;
  if (reversed) {  // the same axes with n2 reversed: lambda in [0, pi]
    n2 = -n2;
    cross = -cross;
    lambda = -lambda;
  }
  // q turned by lambda about n2 (the turn on the left, as the Tait-Bryan
  // case of euler_angles), then its vector read in (n1, n2, n1 x n2).
  double s, c;
  sin_cos(0.5 * lambda, s, c);
  const Quaternion t = multiply(Quaternion{c, s * n2[0], s * n2[1], s * n2[2]}, q);
  const Vector3 v(t.x, t.y, t.z);
  EulerAngles out = detail::angles_from_permuted(t.w, dot(v, n1), dot(v, n2), dot(v, cross),
                                                 extrinsic);
  Vector3& angle = out.angles;
  angle[1] -= lambda;
  for (int k = 0; k < 3; ++k) angle[k] = detail::euler_wrap(angle[k]) + 0.0;
  if (reversed) angle[1] = -angle[1] + 0.0;
  return out;
}

BatchResult from_davenport(const double* axes, bool intrinsic, const double* angles,
                           std::size_t n, double unit, double* q) {
  DavenportAxes a;
  const BatchResult checked = davenport_axes(axes, intrinsic, a);
  if (checked.status != Status::ok) return checked;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3 v(angles[3 * i], angles[3 * i + 1], angles[3 * i + 2]);
    if (!v.allFinite()) return fail(Status::non_finite, i, 3.0);
    const Quaternion r = quaternion_from_davenport(a, v, unit);
    q[4 * i] = r.w, q[4 * i + 1] = r.x, q[4 * i + 2] = r.y, q[4 * i + 3] = r.z;
  }
  return BatchResult{};
}

BatchResult to_davenport(const double* axes, bool intrinsic, const double* q, std::size_t n,
                         double unit, double* angles, double* gimbal_lock) {
  DavenportAxes a;
  const BatchResult checked = davenport_axes(axes, intrinsic, a);
  if (checked.status != Status::ok) return checked;
  for (std::size_t i = 0; i < n; ++i) {
    const EulerAngles e =
        davenport_from_quaternion(a, Quaternion{q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]});
    for (int k = 0; k < 3; ++k) angles[3 * i + k] = angle_in_unit(e.angles[k], unit);
    if (gimbal_lock) gimbal_lock[i] = e.gimbal_lock ? 1.0 : 0.0;
  }
  return BatchResult{};
}

}  // namespace rotcalc
