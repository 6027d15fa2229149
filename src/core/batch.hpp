// Flat kernels over contiguous doubles: the one path every face uses, for one
// rotation (n = 1) or many. No allocation, no virtual calls.
//
// Layouts: quaternion w,x,y,z (4); matrix row-major (9); angle-axis
// angle,x,y,z (4); rotation vector (3); Euler angles (3). Quaternions written
// are unit and canonical (see canonical()). `scale` is the unit of the angles
// in and out (core/angle.hpp): radian (1) or degree (pi/180). Input angles in
// degrees are reduced in degrees (half_angle_sin_cos), output angles are
// converted by angle_in_unit.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/euler.hpp"
#include "core/lie.hpp"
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

// The result that stops a kernel at element i, for every kernel file.
inline BatchResult fail(Status s, std::size_t i, double d0 = 0.0, double d1 = 0.0) {
  BatchResult r;
  r.status = s;
  r.index = i;
  r.detail[0] = d0;
  r.detail[1] = d1;
  return r;
}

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
// rounding_tolerance (matrix.hpp) of one row-major matrix written with
// `digits` significant digits.
double rounding_tolerance(const double* m, int digits);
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

// ---- MRP and Gibbs vectors, and the operations ------------------------------
// Modified Rodrigues parameters and Rodrigues (Gibbs) vectors: 3 doubles each
// (see mrp.hpp). to_rodrigues stops with Status::half_turn at the first
// half turn.
BatchResult from_mrp(const double* in, std::size_t n, double* q);
void to_mrp(const double* q, std::size_t n, double* out);
BatchResult from_rodrigues(const double* in, std::size_t n, double* q);
BatchResult to_rodrigues(const double* q, std::size_t n, double* out);

// The second Euler solution (alternative_euler in euler.hpp); layout as to_euler.
void to_euler_alternative(const EulerSequence& seq, const double* q, std::size_t n, double scale,
                          double* out, double* gimbal_lock);

// The rotation angle in [0, pi], in the unit `scale`.
void magnitudes(const double* q, std::size_t n, double scale, double* out);

// q^t and slerp(a, b, t) (interpolation.hpp), t one double per element;
// strides as for multiply (0 broadcasts one value; 4 for quaternions, 1 for t).
BatchResult power(const double* q, std::size_t q_stride, const double* t, std::size_t t_stride,
                  std::size_t n, double* out);
BatchResult slerp(const double* a, std::size_t a_stride, const double* b, std::size_t b_stride,
                  const double* t, std::size_t t_stride, std::size_t n, double* out);
// slerp() through f64x2 kernels where the build has them (batch_simd.hpp:
// the same results bit for bit), else slerp() itself. A second name so that
// a build that wants the smaller code (the calculator page) links only
// slerp().
BatchResult slerp_vectorized(const double* a, std::size_t a_stride, const double* b,
                             std::size_t b_stride, const double* t, std::size_t t_stride,
                             std::size_t n, double* out);
// The same for the kernels RotationArray and convert() share: each calls
// the f64x2 kernel of batch_simd.hpp where the build has one and its
// arguments are on its path (no orthonormalisation, no distances; radians
// in for the exp map; no gimbal-lock flags), else the scalar kernel above.
// Results are the scalar kernel's, bit for bit.
BatchResult from_matrices_vectorized(const double* in, std::size_t n, double tolerance,
                                     bool orthonormalize, double* q, double* distance);
BatchResult from_rotation_vectors_vectorized(const double* in, std::size_t n, double scale, double* q);
void to_rotation_vectors_vectorized(const double* q, std::size_t n, double scale, double* out);
void to_euler_vectorized(const EulerSequence& seq, const double* q, std::size_t n, double scale,
                         double* out, double* gimbal_lock);

// The chordal mean (mean.hpp) over any number of calls: `sums` holds
// mean_sums_size doubles [scale, M's upper triangle (10), its Kahan
// compensations (10)], all 0 to start.
// weights may be null (all 1). Status::non_finite / ::bad_argument (w < 0)
// at the first bad weight; mean_finish: Status::zero_norm without any
// positive weight.
constexpr std::size_t mean_sums_size = 21;
BatchResult mean_accumulate(const double* q, const double* weights, std::size_t n, double* sums);
BatchResult mean_finish(const double* sums, double* q);

// Vector alignment (align.hpp) over any number of calls. a and b: 3 doubles
// per pair; weights may be null (all 1), one may be +infinity (the primary
// pair). `sums` holds align_sums_size doubles, all 0 to start:
// [weight_scale, a_scale, b_scale, weight_sum, count, Bs (9, row-major),
// residual, has_primary, primary a, primary b, first a, first b (3 each)].
// 1. align_accumulate over all pairs (Status::non_finite / ::bad_argument /
//    ::zero_norm at the first bad pair or weight, as add_pair);
// 2. align_solve: out = [q (4), determined, has_sensitivity, sensitivity (9,
//    row-major)], 15 doubles; Status::zero_norm when B = 0;
// 3. align_residuals over all pairs again with that q, then align_rmsd and
//    align_rssd.
constexpr std::size_t align_sums_size = 28;
BatchResult align_accumulate(const double* a, const double* b, const double* weights,
                             std::size_t n, double* sums);
BatchResult align_solve(const double* sums, double* out);
void align_residuals(const double* a, const double* b, const double* weights, std::size_t n,
                     const double* q, double* sums);
double align_rmsd(const double* sums);
double align_rssd(const double* sums);

// The least-angle rotation taking each `from` to its `to` (3 doubles each;
// strides 0 or 3). On error detail[0] is 0 when `from` is bad, 1 for `to`.
BatchResult from_two_vectors(const double* from, std::size_t from_stride, const double* to,
                             std::size_t to_stride, std::size_t n, double* q);

// Elements first ... first + n - 1 of the Haar-uniform stream of `seed`
// (random.hpp): the same numbers however the range is split into calls.
void random_quaternions(std::uint64_t seed, std::uint64_t first, std::size_t n, double* q);

// The nearest rotation (matrix.hpp), with distance ||R - M||_F and the angle
// (in the unit `scale`) per element; errors as from_matrices.
BatchResult nearest_rotations(const double* m, std::size_t n, double scale, double* q,
                              double* distance, double* angle);

// rotation_from_frame_axes (matrix.hpp) for one frame: axes = [a (3), b (3)];
// out = [q (4), distance, angle / scale].
BatchResult from_frame_axes(const double* axes, int first, int second, double scale, double* out);

// Lie tools (lie.hpp). Matrices row-major (9), vectors 3.
void hat(const double* e, std::size_t n, double* out);
void vee(const double* m, std::size_t n, double* out);
BatchResult exp_map(const double* e, std::size_t n, double* out);
// Errors as from_matrices (detail: ||M^T M - I||_F and det M).
BatchResult log_map(const double* m, std::size_t n, double tolerance, double* out);
BatchResult jacobians(JacobianKind kind, const double* e, std::size_t n, double* out);

// apply() for vectors straight from a user: each vector is checked as it is
// read (a separate pass over them cost as much as the rotation itself). A NaN
// or an infinity stops with Status::non_finite at the vector's index and
// detail[0] = the position (0, 1, 2) within it; outputs before the index are
// written, the rest untouched.
BatchResult apply_checked(const double* q, std::size_t q_stride, const double* v,
                          std::size_t v_stride, std::size_t n, double* out);

// ---- One-pass conversion between representations ---------------------------
// The representations a batch converts between, with their layouts above
// (mrp and rodrigues: 3 doubles each).
enum class Kind : int { quaternion = 0, matrix, angle_axis, rotation_vector, mrp, rodrigues, euler };
constexpr std::size_t convert_block = 64;  // quaternions held between the two halves (2 KiB)
std::size_t width(Kind kind);

struct Representation {
  Kind kind = Kind::quaternion;
  EulerSequence seq;  // for Kind::euler
};
// The options of the single-value constructors and exports: quaternion order
// (both sides), angle unit (both sides), and the matrix input's tolerance
// and orthonormalize.
struct ConvertOptions {
  bool scalar_first = true;
  double scale = 1.0;
  double tolerance = 1e-6;
  bool orthonormalize = false;
};

// n elements of `from` at in -> n of `to` at out in one pass: each block of
// convert_block elements goes through the from_* kernel into a quaternion
// buffer on the stack and straight on through the to_* kernel, so the result
// of element i is what the two kernels give it one after the other. One
// exception: quaternion -> matrix skips the normalisation, since
// matrix_from_quaternion is homogeneous (it scales each entry by 1 / |q|^2);
// the input is validated all the same (finite, non-zero). Errors as the
// kernels' (index into the whole batch): elements before it are written,
// the bad one and those after are untouched.
BatchResult convert(const Representation& from, const double* in, std::size_t n,
                    const Representation& to, const ConvertOptions& options, double* out);

}  // namespace rotcalc
