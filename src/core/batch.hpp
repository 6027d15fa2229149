// Flat kernels over contiguous doubles: the one path every face uses, for one
// rotation (n = 1) or many. No allocation, no virtual calls.
//
// Layouts: quaternion w,x,y,z (4); matrix row-major (9); angle-axis
// angle,x,y,z (4); rotation vector (3); Euler angles (3). Quaternions written
// are unit and canonical (see canonical()). `scale` multiplies input angles
// (from_*) or divides output angles (to_*): pi/180 for degrees, 1 for radians.
#pragma once

#include <cstddef>

#include "core/euler.hpp"
#include "core/types.hpp"

namespace rotcalc {

// What went wrong, where: the first bad element and the numbers a message
// needs (detail: the norm for a quaternion; ||M^T M - I||_F and det for a
// matrix). Outputs before `index` are written, the rest untouched.
struct BatchResult {
  Status status = Status::ok;
  std::size_t index = 0;
  double detail[2] = {0.0, 0.0};
};

BatchResult from_quaternions(const double* in, std::size_t n, bool scalar_first, double* q);
// With orthonormalize, `distance` (may be null) receives ||R - M||_F per element.
BatchResult from_matrices(const double* in, std::size_t n, double tolerance, bool orthonormalize,
                          double* q, double* distance);
BatchResult from_angle_axis(const double* in, std::size_t n, double scale, double* q);
BatchResult from_rotation_vectors(const double* in, std::size_t n, double scale, double* q);
BatchResult from_euler(const EulerSequence& seq, const double* in, std::size_t n, double scale,
                       double* q);

void to_quaternions(const double* q, std::size_t n, bool scalar_first, double* out);
void to_matrices(const double* q, std::size_t n, double* out);
void to_angle_axis(const double* q, std::size_t n, double scale, double* out);
void to_rotation_vectors(const double* q, std::size_t n, double scale, double* out);
// gimbal_lock (may be null): 1.0 where the middle angle is in the band, else 0.0.
void to_euler(const EulerSequence& seq, const double* q, std::size_t n, double scale, double* out,
              double* gimbal_lock);
// Per element [kind, count, angle0, axis0 (3), angle1, axis1 (3)]: 10 doubles.
void to_angle_axis_pairs(const double* q, std::size_t n, double scale, double* out);
// [||M^T M - I||_F, det M] per matrix.
void check_matrices(const double* m, std::size_t n, double* out);

// Strides are 0 (one operand broadcast to all) or the layout's size.
void multiply(const double* a, std::size_t a_stride, const double* b, std::size_t b_stride,
              std::size_t n, double* q);
void inverse(const double* q, std::size_t n, double* out);
void apply(const double* q, std::size_t q_stride, const double* v, std::size_t v_stride,
           std::size_t n, bool inverse, double* out);
void angle_between(const double* a, std::size_t a_stride, const double* b, std::size_t b_stride,
                   std::size_t n, double scale, double* out);

// The rotation angle of each, in [0, pi] divided by `scale`: the angle of
// to_angle_axis, to the bit.
void magnitudes(const double* q, std::size_t n, double scale, double* out);

// apply() for vectors straight from a user: each vector is checked as it is
// read (a separate pass over them cost as much as the rotation itself). A NaN
// or an infinity stops with Status::non_finite at the vector's index and
// detail[0] = the position (0, 1, 2) within it; outputs before the index are
// written, the rest untouched.
BatchResult apply_checked(const double* q, std::size_t q_stride, const double* v,
                          std::size_t v_stride, std::size_t n, double* out);

}  // namespace rotcalc
