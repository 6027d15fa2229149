// f64x2 (WASM SIMD) versions of batch kernels that convert() composes, and
// of slerp (reached through slerp_vectorized), two elements per step. Each is written operation for operation like the
// scalar code it stands for (WASM has no fused multiply-add; +, -, *, / and
// sqrt are correctly rounded in both), so every lane's bits equal the
// scalar result's. A pair with a lane off the common path (a matrix that
// fails its check or needs the scaled check, an atan2 argument outside
// fdlibm's polynomial range, w = 0 in canonical(), a sum of squares out of
// range) is handed to the scalar kernel whole, which also finds and reports
// the bad element. tests/simd/compare.mjs checks the two builds bit for bit.
//
// Only in a WASM build with ROTCALC_WASM_SIMD (CMake option ROTCALC_SIMD);
// elsewhere (the native build and its tests, the scalar WASM build)
// convert() calls the scalar kernels of batch.hpp.
#pragma once

#if defined(__EMSCRIPTEN__) && defined(ROTCALC_WASM_SIMD)
#define ROTCALC_HAVE_SIMD_KERNELS 1

#include <cstddef>

#include "core/batch.hpp"

namespace rotcalc::simd {

// from_matrices(in, n, tolerance, false, q, nullptr).
BatchResult from_matrices(const double* in, std::size_t n, double tolerance, double* q);
// from_rotation_vectors(in, n, radian, q): the exp map, sincos as musl's.
BatchResult from_rotation_vectors(const double* in, std::size_t n, double* q);
// slerp(a, a_stride, b, b_stride, t, t_stride, n, out) (strides 0 or 4, 0 or 1).
BatchResult slerp(const double* a, std::size_t a_stride, const double* b, std::size_t b_stride,
                  const double* t, std::size_t t_stride, std::size_t n, double* out);
// to_euler(seq, q, n, scale, out, nullptr).
void to_euler(const EulerSequence& seq, const double* q, std::size_t n, double scale, double* out);
// to_rotation_vectors(q, n, scale, out).
void to_rotation_vectors(const double* q, std::size_t n, double scale, double* out);

}  // namespace rotcalc::simd

#endif
