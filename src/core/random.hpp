// Uniformly distributed (Haar) random rotations, reproducible from a seed and
// identical in every build: only integer arithmetic, +, *, / and sqrt (all
// correctly rounded by IEEE 754), no libm function whose last bit may differ
// between glibc and the WASM libc.
#pragma once

#include <cstdint>

#include "core/types.hpp"

namespace rotcalc {

// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014; Vigna's public-domain splitmix64.c): advances the
// state by the golden gamma 0x9e3779b97f4a7c15 and returns a mix of it.
std::uint64_t splitmix64(std::uint64_t& state);

// xoshiro256** 1.0 (Blackman and Vigna, "Scrambled linear pseudorandom number
// generators", ACM TOMS 2021; public-domain xoshiro256starstar.c).
struct Xoshiro256 {
  std::uint64_t s[4];
  std::uint64_t next();
  // (next() >> 11) * 2^-53: the 2^53 evenly spaced doubles of [0, 1).
  double uniform();
};

// Rotation number `index` of the stream named by `seed`: a xoshiro256**
// generator whose state is splitmix64 outputs 4 index + 1 ... 4 index + 4
// from `seed`, so element k is the same however a batch is split into calls.
// Marsaglia's method ("Choosing a point from the surface of a sphere", Ann.
// Math. Stat. 1972): (x1, x2) and (x3, x4) uniform in the unit disc by
// rejection, s1 = x1^2 + x2^2 < 1, 0 < s2 = x3^2 + x4^2 < 1; then
// (x1, x2, x3 sqrt((1 - s1)/s2), x4 sqrt((1 - s1)/s2)) is uniform on S^3,
// and a uniform unit quaternion is a Haar-uniform rotation. Canonical sign.
Quaternion random_quaternion(std::uint64_t seed, std::uint64_t index);

}  // namespace rotcalc
