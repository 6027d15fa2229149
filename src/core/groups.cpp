#include "core/groups.hpp"

#include "core/angle.hpp"
#include "core/quaternion.hpp"

namespace rotcalc {

namespace {
// SciPy's tables (scipy/spatial/transform/_rotation_groups.py), x, y, z, w
// per element, one letter a component: 0, 1, h = 1/2, s = sqrt(2)/2, and for
// the icosahedral group a = 1/2, b = 1/(2 phi), c = phi/2 (phi the golden
// ratio); upper case negates. T: the identity, three half turns about the
// axes, eight thirds of a turn about the cube's diagonals. O and I add
// theirs to T.
constexpr const char* tetrahedral =
    "1000" "0100" "0010" "0001" "hHHh" "hHhh" "hhHh" "hhhh" "hHHH" "hHhH" "hhHH" "hhhH";
constexpr const char* octahedral =  // quarter turns about the axes, half turns about the edges' axes
    "s00s" "0s0s" "00ss" "00Ss" "0S0s" "S00s" "0ss0" "0Ss0" "s0s0" "S0s0" "ss00" "Ss00";
constexpr const char* icosahedral =  // even permutations of (+-a, +-b, +-c, 0)
    "abc0abC0ac0bac0BaBc0aBC0aC0baC0Ba0bca0bCa0Bca0BCba0cba0Cbca0bcA0bA0cbA0CbCa0bCA0b0ca"
    "b0cAb0Cab0CAcab0caB0cb0acb0AcAb0cAB0cB0acB0Ac0abc0aBc0Abc0AB0acb0acB0aCb0aCB0bac0baC"
    "0bAc0bAC0cba0cbA0cBa0cBA";

constexpr double golden = 1.618033988749895;  // (1 + sqrt 5) / 2, SciPy's constant

double component(char letter) {
  double v = 0.0;
  switch (letter | 0x20) {  // lower case
    case '1': v = 1.0; break;
    case 'h': case 'a': v = 0.5; break;
    case 's': v = 0.7071067811865476; break;
    case 'b': v = 0.5 / golden; break;
    case 'c': v = golden / 2; break;
    default: break;
  }
  return (letter >= 'A' && letter <= 'Z') ? -v : v;
}

Quaternion tabled(const char* row) {
  Quaternion q{component(row[3]), component(row[0]), component(row[1]), component(row[2])};
  Quaternion unit;
  normalize(q, unit);  // a, b, c are rounded: |q| is 1 within an ulp
  return canonical(unit);
}

[[gnu::noinline]] Quaternion group_element(char kind, std::size_t order, int axis, std::size_t k) {
  if (kind == 'T' || kind == 'O' || kind == 'I') {
    if (k < 12) return tabled(tetrahedral + 4 * k);
    return tabled((kind == 'O' ? octahedral : icosahedral) + 4 * (k - 12));
  }
  // C_n: the turn by 360 k / n degrees about the main axis; D_n's second
  // half: the half turn about (cos t, sin t) in the plane of the next two
  // axes, t = 180 k / n degrees. half_angle_sin_cos of 360 k / n gives
  // sin and cos of 180 k / n, exact at multiples of 30 and 45 degrees.
  const bool half_turn = k >= order;
  const std::size_t j = half_turn ? k - order : k;
  double s, c;
  half_angle_sin_cos(360.0 * static_cast<double>(j) / static_cast<double>(order), degree, s, c);
  double v[3] = {0.0, 0.0, 0.0};
  Quaternion q;
  if (half_turn) {
    v[(axis + 1) % 3] = c;
    v[(axis + 2) % 3] = s;
    q = Quaternion{0.0, v[0], v[1], v[2]};
  } else {
    v[axis] = s;
    q = Quaternion{c, v[0], v[1], v[2]};
  }
  return canonical(q);
}
}  // namespace

std::size_t group_size(char kind, std::size_t order) {
  switch (kind) {
    case 'I': return 60;
    case 'O': return 24;
    case 'T': return 12;
    case 'C': return order;
    case 'D': return 2 * order;
    default: return 0;
  }
}

BatchResult group_elements(char kind, std::size_t order, int axis, std::size_t first,
                           std::size_t count, double* q) {
  const std::size_t size = group_size(kind, order);
  if (size == 0 || axis < 0 || axis > 2 || first > size || count > size - first) {
    return fail(Status::bad_argument, first);
  }
  for (std::size_t i = 0; i < count; ++i) {
    const Quaternion e = group_element(kind, order, axis, first + i);
    q[4 * i] = e.w, q[4 * i + 1] = e.x, q[4 * i + 2] = e.y, q[4 * i + 3] = e.z;
  }
  return BatchResult{};
}

void reduce(const double* p, std::size_t m, const double* left, std::size_t nl,
            const double* right, std::size_t nr, double* reduced, double* left_index,
            double* right_index) {
  const auto load = [](const double* a) { return Quaternion{a[0], a[1], a[2], a[3]}; };
  for (std::size_t i = 0; i < m; ++i) {
    const Quaternion pi = load(p + 4 * i);
    double best = -1.0;
    std::size_t bl = 0, br = 0;
    for (std::size_t l = 0; l < nl; ++l) {
      const Quaternion lp = multiply(load(left + 4 * l), pi);
      for (std::size_t r = 0; r < nr; ++r) {
        const double* q = right + 4 * r;
        // w of (l p) r: the cosine of half the angle of l p r.
        const double w = std::abs(lp.w * q[0] - lp.x * q[1] - lp.y * q[2] - lp.z * q[3]);
        if (w > best) best = w, bl = l, br = r;
      }
    }
    Quaternion unit;
    normalize(multiply(multiply(load(left + 4 * bl), pi), load(right + 4 * br)), unit);
    const Quaternion out = canonical(unit);
    reduced[4 * i] = out.w, reduced[4 * i + 1] = out.x, reduced[4 * i + 2] = out.y,
    reduced[4 * i + 3] = out.z;
    left_index[i] = static_cast<double>(bl);
    right_index[i] = static_cast<double>(br);
  }
}

}  // namespace rotcalc
