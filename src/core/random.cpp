#include "core/random.hpp"

#include <cmath>

#include "core/quaternion.hpp"

namespace rotcalc {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {
std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

std::uint64_t Xoshiro256::next() {
  const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
  const std::uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double Xoshiro256::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

Quaternion random_quaternion(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t state = seed + 4 * index * 0x9e3779b97f4a7c15ULL;  // skip 4 index outputs
  Xoshiro256 g;
  // splitmix64 mixes its state bijectively: four distinct states give four
  // distinct words, so the xoshiro state is never all zero.
  for (std::uint64_t& w : g.s) w = splitmix64(state);
  double x1, x2, s1, x3, x4, s2;
  do {
    x1 = 2.0 * g.uniform() - 1.0;
    x2 = 2.0 * g.uniform() - 1.0;
    s1 = x1 * x1 + x2 * x2;
  } while (s1 >= 1.0);
  do {
    x3 = 2.0 * g.uniform() - 1.0;
    x4 = 2.0 * g.uniform() - 1.0;
    s2 = x3 * x3 + x4 * x4;
  } while (s2 >= 1.0 || s2 == 0.0);
  const double k = std::sqrt((1.0 - s1) / s2);
  Quaternion unit;
  normalize({x1, x2, x3 * k, x4 * k}, unit);  // unit up to rounding; make it exact
  return canonical(unit);
}

}  // namespace rotcalc
