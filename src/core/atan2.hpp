// atan2 without data-dependent branches, for the flat kernels.
//
// Every angle of the core comes from atan2 (never acos/asin). In WASM, for
// random rotations, the C library's atan2 (musl's, i.e. fdlibm's) spent much
// of its time in mispredicted branches: the interval of its argument
// reduction and the quadrant. This is the same algorithm with the same
// arithmetic, operation for operation: fdlibm's atan reduces t = |y/x| on
// one of five intervals (split at 7/16, 11/16, 19/16, 39/16); here the
// interval's constants are looked up instead of branched to, and the
// quadrant is a select and a copysign. Measured in WASM on random
// rotations: Euler angles 66 -> 44 ns, rotation vectors 25.5 -> 17.7 ns.
// It returns fdlibm's values (compared bit for bit with fdlibm's code on
// 3e6 random arguments when written) with fdlibm's accuracy, within 1.5
// ulps (checked against long double in tests/native/test_atan2.cpp).
// Zeros, infinities, NaN and ratios beyond 2^+-60 go to std::atan2.
#pragma once

#include <cmath>

namespace rotcalc {

// fdlibm's intervals, numbered 0..4 (its id + 1), and per interval the
// reduction u = (a t - b) / (c + d t): t, (2t - 1)/(2 + t), (t - 1)/(1 + t),
// (t - 1.5)/(1 + 1.5t), -1/t, each exactly as fdlibm computes it. At
// namespace scope, shared with the f64x2 atan2 of core/batch_simd.cpp.
namespace atan2_table {
inline constexpr double a[5] = {1.0, 2.0, 1.0, 1.0, 0.0};
inline constexpr double b[5] = {0.0, 1.0, 1.0, 1.5, 1.0};
inline constexpr double c[5] = {1.0, 2.0, 1.0, 1.0, 0.0};
inline constexpr double d[5] = {0.0, 1.0, 1.0, 1.5, 1.0};
// The interval boundaries: id = the number of them <= t.
inline constexpr double bounds[4] = {0.4375, 0.6875, 1.1875, 2.4375};
// atan of the interval's base point (0, 0.5, 1, 1.5, inf) as hi + lo.
inline constexpr double hi[5] = {0.0, 4.63647609000806093515e-01, 7.85398163397448278999e-01,
                                 9.82793723247329054082e-01, 1.57079632679489655800e+00};
inline constexpr double lo[5] = {0.0, 2.26987774529616870924e-17, 3.06161699786838301793e-17,
                                 1.39033110312309984516e-17, 6.12323399573676603587e-17};
inline constexpr double aT[11] = {
    3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
    -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
    6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
    -3.65315727442169155270e-02, 1.62858201153657823623e-02};
inline constexpr double pi = 3.1415926535897931160e+00, pi_lo = 1.2246467991473531772e-16;
// Outside (min_ratio, max_ratio), and for NaN, std::atan2 decides.
inline constexpr double min_ratio = 0x1p-60, max_ratio = 0x1p60;
}  // namespace atan2_table

inline double fast_atan2(double y, double x) {
  using namespace atan2_table;
  const double t = std::abs(y) / std::abs(x);
  if (!(t > min_ratio && t < max_ratio)) return std::atan2(y, x);  // rare: predictable

  const int id = (t >= bounds[0]) + (t >= bounds[1]) + (t >= bounds[2]) + (t >= bounds[3]);
  const double u = (a[id] * t - b[id]) / (c[id] + d[id] * t);
  const double z2 = u * u, w = z2 * z2;
  // fdlibm's odd and even halves of sum aT[i] u^(2i + 2).
  const double s1 = z2 * (aT[0] + w * (aT[2] + w * (aT[4] + w * (aT[6] + w * (aT[8] + w * aT[10])))));
  const double s2 = w * (aT[1] + w * (aT[3] + w * (aT[5] + w * (aT[7] + w * aT[9]))));
  // atan(t) = hi + atan(u); for interval 0 this is u - u (s1 + s2), as in fdlibm.
  const double z = hi[id] - ((u * (s1 + s2) - lo[id]) - u);
  const double r = x < 0.0 ? pi - (z - pi_lo) : z;
  return std::copysign(r, y);
}

}  // namespace rotcalc
