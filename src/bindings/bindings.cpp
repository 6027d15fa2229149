// The one embind file: it only translates. Every function takes addresses of
// double arrays in the WASM heap (written and read by the JS facade through
// HEAPF64) and a count, and calls the core's flat kernels; no per-call
// allocation, no value_array temporaries (each costs ~100 ns per call).
// Errors cross as a Status code; the facade reads where and why from
// error_*() and words the message.
#include <emscripten/bind.h>

#include <cstdint>
#include <vector>
#include <cstdlib>

#include "core/batch.hpp"
#include "core/davenport.hpp"
#include "core/explain.hpp"
#include "core/frames.hpp"
#include "core/groups.hpp"
#include "core/keyframes.hpp"

// 1 in the calculator page's build (CMakeLists.txt): it uses neither keyframe
// interpolation, convert(), Davenport angles, rotation groups nor vector
// alignment, and without their bindings the linker drops their code.
#ifndef ROTCALC_PAGE
#define ROTCALC_PAGE 0
#endif

// The package's module calls the kernels that have f64x2 versions through
// their *_vectorized entry points (batch.hpp: the same results, bit for
// bit); the page's calls the scalar kernels alone, whose code is smaller.
#if ROTCALC_PAGE
#define ROTCALC_VECTORIZED(name) rotcalc::name
#else
#define ROTCALC_VECTORIZED(name) rotcalc::name##_vectorized
#endif

namespace {
using Address = std::uintptr_t;
using rotcalc::BatchResult;

// One reusable buffer for all transfers: single values and chunks of a batch.
// Static, so converting any number of rotations never grows the heap.
constexpr std::size_t scratch_doubles = 1 << 17;  // 1 MiB
alignas(16) double scratch[scratch_doubles];

BatchResult last_error;

const double* in(Address a) { return reinterpret_cast<const double*>(a); }
double* out(Address a) { return reinterpret_cast<double*>(a); }

int report(const BatchResult& r) {
  last_error = r;
  return static_cast<int>(r.status);
}

rotcalc::EulerSequence sequence(int a0, int a1, int a2, bool intrinsic) {
  rotcalc::EulerSequence s;
  s.axes[0] = a0, s.axes[1] = a1, s.axes[2] = a2;
  s.intrinsic = intrinsic;
  return s;
}

int from_quaternions(Address i, std::size_t n, bool scalar_first, Address q) {
  return report(rotcalc::from_quaternions(in(i), n, scalar_first, out(q)));
}
int from_matrices(Address i, std::size_t n, double tolerance, bool orthonormalize, Address q,
                  Address distance) {
  return report(ROTCALC_VECTORIZED(from_matrices)(in(i), n, tolerance, orthonormalize, out(q),
                                                  distance ? out(distance) : nullptr));
}
int from_angle_axis(Address i, std::size_t n, double scale, Address q) {
  return report(rotcalc::from_angle_axis(in(i), n, scale, out(q)));
}
int from_rotation_vectors(Address i, std::size_t n, double scale, Address q) {
  return report(ROTCALC_VECTORIZED(from_rotation_vectors)(in(i), n, scale, out(q)));
}
int from_euler(int a0, int a1, int a2, bool intrinsic, Address i, std::size_t n, double scale,
               Address q) {
  return report(rotcalc::from_euler(sequence(a0, a1, a2, intrinsic), in(i), n, scale, out(q)));
}

void to_quaternions(Address q, std::size_t n, bool scalar_first, Address o) {
  rotcalc::to_quaternions(in(q), n, scalar_first, out(o));
}
void to_matrices(Address q, std::size_t n, Address o) { rotcalc::to_matrices(in(q), n, out(o)); }
void to_angle_axis(Address q, std::size_t n, double scale, Address o) {
  rotcalc::to_angle_axis(in(q), n, scale, out(o));
}
void to_angle_axis_pairs(Address q, std::size_t n, double scale, Address o) {
  rotcalc::to_angle_axis_pairs(in(q), n, scale, out(o));
}
void to_rotation_vectors(Address q, std::size_t n, double scale, Address o) {
  ROTCALC_VECTORIZED(to_rotation_vectors)(in(q), n, scale, out(o));
}
void to_euler(int a0, int a1, int a2, bool intrinsic, Address q, std::size_t n, double scale,
              Address o, Address gimbal_lock) {
  ROTCALC_VECTORIZED(to_euler)(sequence(a0, a1, a2, intrinsic), in(q), n, scale, out(o),
                               gimbal_lock ? out(gimbal_lock) : nullptr);
}
void check_matrices(Address m, std::size_t n, Address o) {
  rotcalc::check_matrices(in(m), n, out(o));
}
void multiply(Address a, std::size_t as, Address b, std::size_t bs, std::size_t n, Address q) {
  rotcalc::multiply(in(a), as, in(b), bs, n, out(q));
}
void inverse(Address q, std::size_t n, Address o) { rotcalc::inverse(in(q), n, out(o)); }
void apply(Address q, std::size_t qs, Address v, std::size_t vs, std::size_t n, bool inv,
           Address o) {
  rotcalc::apply(in(q), qs, in(v), vs, n, inv, out(o));
}
void angle_between(Address a, std::size_t as, Address b, std::size_t bs, std::size_t n,
                   double scale, Address o) {
  rotcalc::angle_between(in(a), as, in(b), bs, n, scale, out(o));
}

// ---- The remaining representations and the operations ----------
// An address of 0 for optional arrays (weights, outputs) means "none".
const double* maybe_in(Address a) { return a ? in(a) : nullptr; }
double* maybe_out(Address a) { return a ? out(a) : nullptr; }

int from_mrp(Address i, std::size_t n, Address q) {
  return report(rotcalc::from_mrp(in(i), n, out(q)));
}
void to_mrp(Address q, std::size_t n, Address o) { rotcalc::to_mrp(in(q), n, out(o)); }
int from_rodrigues(Address i, std::size_t n, Address q) {
  return report(rotcalc::from_rodrigues(in(i), n, out(q)));
}
int to_rodrigues(Address q, std::size_t n, Address o) {
  return report(rotcalc::to_rodrigues(in(q), n, out(o)));
}
void to_euler_alternative(int a0, int a1, int a2, bool intrinsic, Address q, std::size_t n,
                          double scale, Address o, Address gimbal_lock) {
  rotcalc::to_euler_alternative(sequence(a0, a1, a2, intrinsic), in(q), n, scale, out(o),
                                maybe_out(gimbal_lock));
}
void magnitudes(Address q, std::size_t n, double scale, Address o) {
  rotcalc::magnitudes(in(q), n, scale, out(o));
}
int power(Address q, std::size_t qs, Address t, std::size_t ts, std::size_t n, Address o) {
  return report(rotcalc::power(in(q), qs, in(t), ts, n, out(o)));
}
int slerp(Address a, std::size_t as, Address b, std::size_t bs, Address t, std::size_t ts,
          std::size_t n, Address o) {
  return report(ROTCALC_VECTORIZED(slerp)(in(a), as, in(b), bs, in(t), ts, n, out(o)));
}
int mean_accumulate(Address q, Address w, std::size_t n, Address sums) {
  return report(rotcalc::mean_accumulate(in(q), maybe_in(w), n, out(sums)));
}
int mean_finish(Address sums, Address q) { return report(rotcalc::mean_finish(in(sums), out(q))); }
#if !ROTCALC_PAGE  // the page aligns no vectors
int align_accumulate(Address a, Address b, Address w, std::size_t n, Address sums) {
  return report(rotcalc::align_accumulate(in(a), in(b), maybe_in(w), n, out(sums)));
}
int align_solve(Address sums, Address o) { return report(rotcalc::align_solve(in(sums), out(o))); }
void align_residuals(Address a, Address b, Address w, std::size_t n, Address q, Address sums) {
  rotcalc::align_residuals(in(a), in(b), maybe_in(w), n, in(q), out(sums));
}
double align_rmsd(Address sums) { return rotcalc::align_rmsd(in(sums)); }
double align_rssd(Address sums) { return rotcalc::align_rssd(in(sums)); }
#endif
int from_two_vectors(Address f, std::size_t fs, Address t, std::size_t ts, std::size_t n,
                     Address q) {
  return report(rotcalc::from_two_vectors(in(f), fs, in(t), ts, n, out(q)));
}
// seed and first arrive as doubles holding integers below 2^53 (exact).
void random_quaternions(double seed, double first, std::size_t n, Address q) {
  rotcalc::random_quaternions(static_cast<std::uint64_t>(seed), static_cast<std::uint64_t>(first),
                              n, out(q));
}
int nearest_rotations(Address m, std::size_t n, double scale, Address q, Address distance,
                      Address angle) {
  return report(rotcalc::nearest_rotations(in(m), n, scale, out(q), maybe_out(distance),
                                           maybe_out(angle)));
}
void hat(Address e, std::size_t n, Address o) { rotcalc::hat(in(e), n, out(o)); }
void vee(Address m, std::size_t n, Address o) { rotcalc::vee(in(m), n, out(o)); }
int exp_map(Address e, std::size_t n, Address o) {
  return report(rotcalc::exp_map(in(e), n, out(o)));
}
int log_map(Address m, std::size_t n, double tolerance, Address o) {
  return report(rotcalc::log_map(in(m), n, tolerance, out(o)));
}
int jacobians(int kind, Address e, std::size_t n, Address o) {
  return report(rotcalc::jacobians(static_cast<rotcalc::JacobianKind>(kind & 3), in(e), n, out(o)));
}
int apply_checked(Address q, std::size_t qs, Address v, std::size_t vs, std::size_t n, Address o) {
  return report(rotcalc::apply_checked(in(q), qs, in(v), vs, n, out(o)));
}

// Coordinate conventions (core/frames.hpp).
int basis_between(Address from, Address to, double tolerance, Address P, Address determinant) {
  return report(
      rotcalc::basis_between(in(from), in(to), tolerance, out(P), maybe_out(determinant)));
}
int change_basis(Address q, std::size_t n, Address P, Address Q, double tolerance, Address o) {
  return report(rotcalc::change_basis(in(q), n, in(P), in(Q), tolerance, out(o)));
}

#if !ROTCALC_PAGE
// Keyframes hold all their times and rotations at once (a spline couples
// them all): a second buffer that grows to the largest set asked for and is
// reused, so only the first use of a larger set grows the heap.
std::vector<double> workspace;
Address workspace_address(std::size_t doubles) {
  if (workspace.size() < doubles) workspace.resize(doubles);
  return reinterpret_cast<Address>(workspace.data());
}
#endif
// A representation in one int: kind | axis0 << 4 | axis1 << 6 | axis2 << 8 |
// intrinsic << 10 (the axes and order matter for Euler angles only).
rotcalc::Representation representation(int code) {
  rotcalc::Representation r;
  r.kind = static_cast<rotcalc::Kind>(code & 15);
  r.seq = sequence((code >> 4) & 3, (code >> 6) & 3, (code >> 8) & 3, (code >> 10) & 1);
  return r;
}
int convert(int from, Address i, std::size_t n, int to, bool scalar_first, double scale,
            double tolerance, bool orthonormalize, Address o) {
  rotcalc::ConvertOptions options;
  options.scalar_first = scalar_first;
  options.scale = scale;
  options.tolerance = tolerance;
  options.orthonormalize = orthonormalize;
  return report(
      rotcalc::convert(representation(from), in(i), n, representation(to), options, out(o)));
}

// Arrays the caller keeps in WASM memory (the facade's HeapArray and
// RotationArray's quaternions), 8-byte aligned (WASM SIMD loads need no
// more); 0 when memory cannot grow that far.
Address heap_alloc(std::size_t doubles) {
  return reinterpret_cast<Address>(std::malloc((doubles ? doubles : 1) * 8));
}
void heap_free(Address a) { std::free(reinterpret_cast<void*>(a)); }
}  // namespace

EMSCRIPTEN_BINDINGS(rotcalc) {
  using emscripten::function;
  function("scratch_address", +[]() { return reinterpret_cast<Address>(scratch); });
  function("scratch_doubles", +[]() { return scratch_doubles; });
  function("error_index", +[]() { return last_error.index; });
  function("error_detail", +[](int k) { return last_error.detail[k & 1]; });

  function("from_quaternions", &from_quaternions);
  function("from_matrices", &from_matrices);
  function("from_angle_axis", &from_angle_axis);
  function("from_rotation_vectors", &from_rotation_vectors);
  function("from_euler", &from_euler);
  function("to_quaternions", &to_quaternions);
  function("to_matrices", &to_matrices);
  function("to_angle_axis", &to_angle_axis);
  function("to_angle_axis_pairs", &to_angle_axis_pairs);
  function("to_rotation_vectors", &to_rotation_vectors);
  function("to_euler", &to_euler);
  function("check_matrices", &check_matrices);
  function("multiply", &multiply);
  function("inverse", &inverse);
  function("apply", &apply);
  function("angle_between", &angle_between);

  function("from_mrp", &from_mrp);
  function("to_mrp", &to_mrp);
  function("from_rodrigues", &from_rodrigues);
  function("to_rodrigues", &to_rodrigues);
  function("to_euler_alternative", &to_euler_alternative);
  function("magnitudes", &magnitudes);
  function("power", &power);
  function("slerp", &slerp);
  function("mean_sums_size", +[]() { return rotcalc::mean_sums_size; });
  function("mean_accumulate", &mean_accumulate);
  function("mean_finish", &mean_finish);
#if !ROTCALC_PAGE
  function("align_sums_size", +[]() { return rotcalc::align_sums_size; });
  function("align_accumulate", &align_accumulate);
  function("align_solve", &align_solve);
  function("align_residuals", &align_residuals);
  function("align_rmsd", &align_rmsd);
  function("align_rssd", &align_rssd);
#endif
  function("from_two_vectors", &from_two_vectors);
  function("random_quaternions", &random_quaternions);
  function("nearest_rotations", &nearest_rotations);
  function("hat", &hat);
  function("vee", &vee);
  function("exp_map", &exp_map);
  function("log_map", &log_map);
  function("jacobians", &jacobians);
  function("apply_checked", &apply_checked);
  function("basis_between", &basis_between);
  function("change_basis", &change_basis);
#if !ROTCALC_PAGE
  function("convert", &convert);
#endif
  function("heap_alloc", &heap_alloc);
  function("heap_free", &heap_free);

#if !ROTCALC_PAGE
  function("workspace_address", &workspace_address);
#endif
#if !ROTCALC_PAGE
  // axes: 9 doubles (n1, n2, n3). Errors: error_index() names the axis (or
  // the pair), error_detail(0) the cosine of a non-orthogonal pair.
  function("from_davenport", +[](Address axes, bool intrinsic, Address angles, std::size_t n,
                                 double scale, Address q) {
    return report(rotcalc::from_davenport(in(axes), intrinsic, in(angles), n, scale, out(q)));
  });
  function("to_davenport", +[](Address axes, bool intrinsic, Address q, std::size_t n,
                               double scale, Address o, Address gimbal_lock) {
    return report(rotcalc::to_davenport(in(axes), intrinsic, in(q), n, scale, out(o),
                                        maybe_out(gimbal_lock)));
  });
#endif
#if !ROTCALC_PAGE
  // kind: the group's letter as its character code.
  function("group_size", +[](int kind, std::size_t order) {
    return rotcalc::group_size(static_cast<char>(kind), order);
  });
  function("group_elements", +[](int kind, std::size_t order, int axis, std::size_t first,
                                 std::size_t count, Address q) {
    return report(rotcalc::group_elements(static_cast<char>(kind), order, axis, first, count, out(q)));
  });
  function("reduce", +[](Address p, std::size_t m, Address left, std::size_t nl, Address right,
                         std::size_t nr, Address reduced, Address li, Address ri) {
    rotcalc::reduce(in(p), m, in(left), nl, in(right), nr, out(reduced), out(li), out(ri));
  });
#endif
#if !ROTCALC_PAGE
  function("check_times", +[](Address t, std::size_t n) { return report(rotcalc::check_times(in(t), n)); });
  function("segment_rotation_vectors", +[](Address q, std::size_t n, Address r) {
    rotcalc::segment_rotation_vectors(in(q), n, out(r));
  });
  function("keyframe_slerp", +[](Address times, Address q, Address r, std::size_t n, Address t,
                                 std::size_t m, Address o) {
    return report(rotcalc::keyframe_slerp(in(times), in(q), in(r), n, in(t), m, out(o)));
  });
  function("spline_coefficients", +[](Address times, Address q, std::size_t n, Address c) {
    return report(rotcalc::spline_coefficients(in(times), in(q), n, out(c)));
  });
  function("spline_evaluate", +[](Address times, Address q, Address c, std::size_t n, Address t,
                                  std::size_t m, int order, Address o) {
    return report(rotcalc::spline_evaluate(in(times), in(q), in(c), n, in(t), m, order, out(o)));
  });
#endif

  // The page's explain view, raw quaternion norms, gimbal-lock families
  // (core/explain.hpp).
  function("explain_rotations", +[](Address q, std::size_t n, double scale, Address o) {
    rotcalc::explain_rotations(in(q), n, scale, out(o));
  });
  function("explanation_doubles", +[]() { return rotcalc::explanation_doubles; });
  function("from_frame_axes", +[](Address axes, int first, int second, double scale, Address o) {
    return report(rotcalc::from_frame_axes(in(axes), first, second, scale, out(o)));
  });
  function("rounding_tolerance", +[](Address m, int digits) {
    return rotcalc::rounding_tolerance(in(m), digits);
  });
  function("quaternion_norms", +[](Address q, std::size_t n, Address o) {
    rotcalc::quaternion_norms(in(q), n, out(o));
  });
  function("euler_families", +[](int a0, int a1, int a2, bool intrinsic, Address q, std::size_t n,
                                 double scale, Address o) {
    rotcalc::euler_families(sequence(a0, a1, a2, intrinsic), in(q), n, scale, out(o));
  });
}
