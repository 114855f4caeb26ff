// Orient2d and InCircle give the exact sign. The reference is exact integer
// arithmetic (__int128) on integer coordinates; the doubles under test are
// those integers scaled by a power of two, which scales the determinants by a
// power of two and keeps their signs.
#include "reach/ik/predicates.h"

#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

namespace reach {
namespace {

__extension__ typedef __int128 Int;  // GCC/Clang extension, for the exact reference

struct IntPoint {
  int64_t x = 0;
  int64_t y = 0;
};

int Sign(Int v) { return v > 0 ? 1 : v < 0 ? -1 : 0; }
int Sign(double v) { return v > 0 ? 1 : v < 0 ? -1 : 0; }

// Exact for |coordinates| < 2^56.
int ReferenceOrient(IntPoint a, IntPoint b, IntPoint c) {
  const Int acx = Int(a.x) - c.x, acy = Int(a.y) - c.y;
  const Int bcx = Int(b.x) - c.x, bcy = Int(b.y) - c.y;
  return Sign(acx * bcy - acy * bcx);
}

// Exact for |coordinates| < 2^29.
int ReferenceInCircle(IntPoint a, IntPoint b, IntPoint c, IntPoint d) {
  const Int adx = Int(a.x) - d.x, ady = Int(a.y) - d.y;
  const Int bdx = Int(b.x) - d.x, bdy = Int(b.y) - d.y;
  const Int cdx = Int(c.x) - d.x, cdy = Int(c.y) - d.y;
  const Int alift = adx * adx + ady * ady;
  const Int blift = bdx * bdx + bdy * bdy;
  const Int clift = cdx * cdx + cdy * cdy;
  return Sign(alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
              clift * (adx * bdy - bdx * ady));
}

Eigen::Vector2d Scaled(IntPoint p, int exponent) {
  return Eigen::Vector2d(std::ldexp(static_cast<double>(p.x), exponent),
                         std::ldexp(static_cast<double>(p.y), exponent));
}

// The textbook formulas in plain doubles, to show the cases are hard.
double NaiveOrient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (a.x() - c.x()) * (b.y() - c.y()) - (a.y() - c.y()) * (b.x() - c.x());
}
double NaiveInCircle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                     const Eigen::Vector2d& d) {
  const Eigen::Vector2d ad = a - d, bd = b - d, cd = c - d;
  return ad.squaredNorm() * (bd.x() * cd.y() - cd.x() * bd.y()) +
         bd.squaredNorm() * (cd.x() * ad.y() - ad.x() * cd.y()) +
         cd.squaredNorm() * (ad.x() * bd.y() - bd.x() * ad.y());
}

TEST(Orient2d, GivesTheSignOfSimpleTriangles) {
  const Eigen::Vector2d a(0, 0), b(1, 0), c(0, 1);
  EXPECT_GT(Orient2d(a, b, c), 0);
  EXPECT_LT(Orient2d(a, c, b), 0);
  EXPECT_EQ(Orient2d(a, b, Eigen::Vector2d(2, 0)), 0.0);
  EXPECT_EQ(Orient2d(a, a, c), 0.0);
  EXPECT_DOUBLE_EQ(Orient2d(a, b, c), 1.0);  // twice the area
}

// Shewchuk's classic: a = (0.5 + x u, 0.5 + y u) with u = 2^-53 against the
// line through (12, 12) and (24, 24). Exactly, Orient2d = 12 u (y - x).
TEST(Orient2d, ExactNearTheLineWhereDoublesFail) {
  const Eigen::Vector2d b(12, 12), c(24, 24);
  const double u = std::ldexp(1.0, -53);
  int naive_wrong = 0;
  for (int x = 0; x < 256; ++x) {
    for (int y = 0; y < 256; ++y) {
      const Eigen::Vector2d a(0.5 + x * u, 0.5 + y * u);
      const int expected = (y > x) - (y < x);
      ASSERT_EQ(Sign(Orient2d(a, b, c)), expected) << "x=" << x << " y=" << y;
      ASSERT_EQ(Sign(Orient2d(b, c, a)), expected) << "x=" << x << " y=" << y;
      ASSERT_EQ(Sign(Orient2d(c, a, b)), expected) << "x=" << x << " y=" << y;
      naive_wrong += Sign(NaiveOrient(a, b, c)) != expected;
    }
  }
  EXPECT_GT(naive_wrong, 1000) << "the cases no longer exercise the exact path";
}

TEST(Orient2d, MatchesExactIntegerReferenceOnNearlyCollinearPoints) {
  const uint64_t seed = 20240611;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int64_t> coord(-(int64_t{1} << 50), int64_t{1} << 50);
  std::uniform_int_distribution<int64_t> nudge(-3, 3);
  std::uniform_int_distribution<int> exponent(-300, 300);
  int naive_wrong = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const IntPoint a{coord(rng), coord(rng)};
    const IntPoint b{coord(rng), coord(rng)};
    // c near the line a-b (exactly on it for nudge 0), beyond or between.
    const int64_t k = trial % 3 - 1;
    IntPoint c{b.x + k * (b.x - a.x) / 4 + nudge(rng), b.y + k * (b.y - a.y) / 4 + nudge(rng)};
    if (trial % 5 == 0) c = IntPoint{(a.x + b.x) / 2, (a.y + b.y) / 2};  // midpoint, near-exact
    if (trial % 7 == 0) c = IntPoint{2 * b.x - a.x, 2 * b.y - a.y};
    if (std::abs(c.x) >= (int64_t{1} << 53) || std::abs(c.y) >= (int64_t{1} << 53)) continue;
    const int e = exponent(rng);
    const Eigen::Vector2d da = Scaled(a, e), db = Scaled(b, e), dc = Scaled(c, e);
    const int expected = ReferenceOrient(a, b, c);
    ASSERT_EQ(Sign(Orient2d(da, db, dc)), expected)
        << "seed=" << seed << " trial=" << trial << " exponent=" << e;
    ASSERT_EQ(Sign(Orient2d(db, da, dc)), -expected) << "seed=" << seed << " trial=" << trial;
    naive_wrong += Sign(NaiveOrient(da, db, dc)) != expected;
  }
  EXPECT_GT(naive_wrong, 100);
}

TEST(InCircle, GivesTheSignOfSimpleCircles) {
  const Eigen::Vector2d a(1, 0), b(0, 1), c(-1, 0);
  EXPECT_GT(InCircle(a, b, c, Eigen::Vector2d(0, 0)), 0);
  EXPECT_LT(InCircle(a, b, c, Eigen::Vector2d(2, 0)), 0);
  EXPECT_EQ(InCircle(a, b, c, Eigen::Vector2d(0, -1)), 0.0);
  EXPECT_LT(InCircle(a, c, b, Eigen::Vector2d(0, 0)), 0);  // clockwise flips the sign
}

// The 12 lattice points of x^2 + y^2 = 25 are exactly co-circular, whatever
// the power-of-two scale and however far they are translated (while exact).
TEST(InCircle, ZeroOnExactlyCocircularLatticePoints) {
  const IntPoint circle[12] = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3},
                               {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  for (int e : {-200, -60, -2, 0, 7, 200}) {
    for (int64_t offset : {int64_t{0}, int64_t{1} << 20, -(int64_t{1} << 27)}) {
      for (int i = 0; i < 12; ++i) {
        for (int j = i + 1; j < 12; ++j) {
          for (int k = j + 1; k < 12; ++k) {
            for (int l = 0; l < 12; ++l) {
              auto at = [&](int n) {
                return Scaled(IntPoint{circle[n].x + offset, circle[n].y + offset}, e);
              };
              ASSERT_EQ(InCircle(at(i), at(j), at(k), at(l)), 0.0)
                  << i << j << k << l << " e=" << e << " offset=" << offset;
            }
          }
        }
      }
    }
  }
}

TEST(InCircle, MatchesExactIntegerReferenceOnNearlyCocircularPoints) {
  const uint64_t seed = 77;
  std::mt19937_64 rng(seed);
  // Pythagorean directions: (m^2 - n^2, 2mn) / (m^2 + n^2) is on the unit
  // circle, so r * (those) with r a multiple of m^2 + n^2 is on a lattice circle.
  const IntPoint dirs[6] = {{3, 4}, {5, 12}, {8, 15}, {7, 24}, {20, 21}, {12, 35}};
  const int64_t hyp[6] = {5, 13, 17, 25, 29, 37};
  std::uniform_int_distribution<int> pick(0, 5);
  std::uniform_int_distribution<int> sign(0, 7);
  std::uniform_int_distribution<int64_t> nudge(-2, 2);
  std::uniform_int_distribution<int64_t> center(-(int64_t{1} << 25), int64_t{1} << 25);
  std::uniform_int_distribution<int> exponent(-150, 150);
  const int64_t radius = 5 * 13 * 17 * 25 * 29 * 37 * 2;  // ~ 2^25.3
  int naive_wrong = 0;
  int zero = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    const IntPoint o{center(rng), center(rng)};
    IntPoint q[4];
    for (IntPoint& p : q) {
      const int d = pick(rng);
      const int s = sign(rng);
      int64_t x = dirs[d].x * (radius / hyp[d]), y = dirs[d].y * (radius / hyp[d]);
      if (s & 1) x = -x;
      if (s & 2) y = -y;
      if (s & 4) std::swap(x, y);
      p = IntPoint{o.x + x, o.y + y};
    }
    q[3].x += nudge(rng);
    q[3].y += nudge(rng);
    const int e = exponent(rng);
    const Eigen::Vector2d a = Scaled(q[0], e), b = Scaled(q[1], e), c = Scaled(q[2], e),
                          d = Scaled(q[3], e);
    const int expected = ReferenceInCircle(q[0], q[1], q[2], q[3]);
    ASSERT_EQ(Sign(InCircle(a, b, c, d)), expected)
        << "seed=" << seed << " trial=" << trial << " exponent=" << e;
    ASSERT_EQ(Sign(InCircle(b, a, c, d)), -expected) << "seed=" << seed << " trial=" << trial;
    naive_wrong += Sign(NaiveInCircle(a, b, c, d)) != expected;
    zero += expected == 0;
  }
  EXPECT_GT(naive_wrong, 100) << "the cases no longer exercise the exact path";
  EXPECT_GT(zero, 1000);
}

TEST(InCircle, MatchesExactIntegerReferenceOnRandomPoints) {
  const uint64_t seed = 5;
  std::mt19937_64 rng(seed);
  for (int bits : {3, 12, 28}) {
    std::uniform_int_distribution<int64_t> coord(-(int64_t{1} << bits), int64_t{1} << bits);
    for (int trial = 0; trial < 30000; ++trial) {
      const IntPoint q[4] = {{coord(rng), coord(rng)}, {coord(rng), coord(rng)},
                             {coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
      const int e = trial % 61 - 30;
      ASSERT_EQ(Sign(InCircle(Scaled(q[0], e), Scaled(q[1], e), Scaled(q[2], e), Scaled(q[3], e))),
                ReferenceInCircle(q[0], q[1], q[2], q[3]))
          << "seed=" << seed << " bits=" << bits << " trial=" << trial;
      ASSERT_EQ(Sign(Orient2d(Scaled(q[0], e), Scaled(q[1], e), Scaled(q[2], e))),
                ReferenceOrient(q[0], q[1], q[2]))
          << "seed=" << seed << " bits=" << bits << " trial=" << trial;
    }
  }
}

// Full 53-bit mantissas: points on a unit circle rotated by tiny angles are
// not exactly co-circular; the sign must at least be consistent under the
// symmetries of the determinant (even permutations keep it, odd flip it).
TEST(InCircle, ConsistentUnderPermutationsOfFullPrecisionPoints) {
  const uint64_t seed = 99;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  for (int trial = 0; trial < 20000; ++trial) {
    Eigen::Vector2d p[4];
    for (Eigen::Vector2d& q : p) {
      const double t = angle(rng);
      q = Eigen::Vector2d(0.3 + std::cos(t), -0.7 + std::sin(t));
    }
    const int s = Sign(InCircle(p[0], p[1], p[2], p[3]));
    ASSERT_EQ(Sign(InCircle(p[1], p[2], p[0], p[3])), s) << "trial=" << trial;
    ASSERT_EQ(Sign(InCircle(p[1], p[0], p[2], p[3])), -s) << "trial=" << trial;
    // Swapping d with a is odd too: det(a,b,c,d) = -det(d,b,c,a).
    ASSERT_EQ(Sign(InCircle(p[3], p[1], p[2], p[0])), -s) << "trial=" << trial;
    ASSERT_EQ(Sign(InCircle(p[0], p[3], p[2], p[1])), -s) << "trial=" << trial;
  }
}

}  // namespace
}  // namespace reach
