// Rotation groups and reduce (core/groups.hpp): sizes, distinct elements,
// closure under multiplication, exact quarter turns, and reduce never
// increasing the angle. SciPy's own elements are compared in
// tests/node/groups.test.mjs, which runs SciPy.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/groups.hpp"
#include "core/quaternion.hpp"

namespace rotcalc::test {
namespace {

std::vector<Quaternion> elements(char kind, std::size_t order, int axis = 2) {
  const std::size_t n = group_size(kind, order);
  std::vector<double> q(4 * n);
  EXPECT_EQ(group_elements(kind, order, axis, 0, n, q.data()).status, Status::ok);
  std::vector<Quaternion> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back({q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]});
  return out;
}

bool same(const Quaternion& a, const Quaternion& b) {
  return std::abs(std::abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) - 1.0) < 1e-12;
}

TEST(Groups, DistinctAndClosed) {
  const struct { char kind; std::size_t order, size; } cases[] = {
      {'I', 1, 60}, {'O', 1, 24}, {'T', 1, 12}, {'C', 1, 1}, {'C', 5, 5}, {'D', 1, 2}, {'D', 6, 12}};
  for (const auto& c : cases) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto g = elements(c.kind, c.order, axis);
      ASSERT_EQ(g.size(), c.size);
      for (std::size_t i = 0; i < g.size(); ++i) {
        EXPECT_NEAR(std::sqrt(g[i].w * g[i].w + g[i].x * g[i].x + g[i].y * g[i].y + g[i].z * g[i].z), 1.0, 1e-15);
        for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(same(g[i], g[j])) << c.kind << c.order;
        for (const Quaternion& h : g) {
          const Quaternion p = multiply(g[i], h);
          bool found = false;
          for (const Quaternion& k : g) found = found || same(p, k);
          EXPECT_TRUE(found) << c.kind << c.order;
        }
      }
    }
  }
}

TEST(Groups, QuarterTurnsAreExact) {
  const auto c4 = elements('C', 4, 1);
  EXPECT_EQ(c4[1].w, 0.7071067811865476);
  EXPECT_EQ(c4[1].y, 0.7071067811865476);
  EXPECT_EQ(c4[2].w, 0.0);
  EXPECT_EQ(c4[2].y, 1.0);
  const auto d2 = elements('D', 2, 2);  // identity, half turn about z, about x, about y
  EXPECT_EQ(d2[2].x, 1.0);
  EXPECT_EQ(d2[3].y, 1.0);
}

TEST(Groups, BadArguments) {
  EXPECT_EQ(group_size('Q', 1), 0u);
  EXPECT_EQ(group_size('C', 0), 0u);
  double q[4];
  EXPECT_EQ(group_elements('O', 1, 2, 24, 1, q).status, Status::bad_argument);
  EXPECT_EQ(group_elements('O', 1, 3, 0, 1, q).status, Status::bad_argument);
}

TEST(Groups, ReduceNeverIncreasesTheAngle) {
  const auto o = elements('O', 1);
  std::vector<double> g;
  for (const Quaternion& q : o) g.insert(g.end(), {q.w, q.x, q.y, q.z});
  const double identity[4] = {1, 0, 0, 0};
  for (int k = 0; k < 50; ++k) {
    Quaternion p{std::cos(0.1 * k), std::sin(0.3 * k), std::cos(0.7 * k + 1), std::sin(1.3 * k)};
    Quaternion u;
    normalize(p, u);
    const double pq[4] = {u.w, u.x, u.y, u.z};
    double out[4], li, ri;
    reduce(pq, 1, g.data(), o.size(), identity, 1, out, &li, &ri);
    EXPECT_GE(std::abs(out[0]), std::abs(u.w));
    EXPECT_EQ(ri, 0.0);
    // No element of O does better.
    for (const Quaternion& l : o) EXPECT_LE(std::abs(multiply(l, u).w), std::abs(out[0]) + 1e-15);
    // The result is l p with the returned index.
    const Quaternion lp = canonical(multiply(o[static_cast<std::size_t>(li)], u));
    EXPECT_TRUE(same(lp, Quaternion{out[0], out[1], out[2], out[3]}));
  }
}

TEST(Groups, ReduceOfManyIsEachAloneBitForBit) {
  // RotationArray.reduce hands the kernel m rotations at once: each result
  // and index pair equals the call for that rotation alone.
  std::vector<double> l, r;
  for (const Quaternion& q : elements('O', 1)) l.insert(l.end(), {q.w, q.x, q.y, q.z});
  for (const Quaternion& q : elements('D', 3, 0)) r.insert(r.end(), {q.w, q.x, q.y, q.z});
  const std::size_t m = 30;
  std::vector<double> p(4 * m), out(4 * m), li(m), ri(m);
  for (std::size_t k = 0; k < m; ++k) {
    Quaternion u;
    normalize({std::cos(0.2 * k), std::sin(0.5 * k), std::cos(0.9 * k + 2), std::sin(1.7 * k)}, u);
    u = canonical(u);
    p[4 * k] = u.w, p[4 * k + 1] = u.x, p[4 * k + 2] = u.y, p[4 * k + 3] = u.z;
  }
  reduce(p.data(), m, l.data(), l.size() / 4, r.data(), r.size() / 4, out.data(), li.data(), ri.data());
  for (std::size_t k = 0; k < m; ++k) {
    double one[4], a, b;
    reduce(p.data() + 4 * k, 1, l.data(), l.size() / 4, r.data(), r.size() / 4, one, &a, &b);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(out[4 * k + j], one[j]) << k;
    EXPECT_EQ(li[k], a);
    EXPECT_EQ(ri[k], b);
  }
}

}  // namespace
}  // namespace rotcalc::test
