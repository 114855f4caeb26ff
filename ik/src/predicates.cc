// Robust Orient2d and InCircle: a floating-point filter with Shewchuk's
// first-stage error bounds ("Adaptive Precision Floating-Point Arithmetic and
// Fast Robust Geometric Predicates", 1997), and when it cannot decide, an
// exact evaluation of the same polynomial with nonoverlapping expansions.
// The exact path trades Shewchuk's intermediate adaptive stages for brevity:
// it is only reached by (nearly) degenerate inputs, which are rare outside
// tests.
//
// This file must not be compiled with -ffast-math (the error-free
// transformations rely on IEEE round-to-nearest, no reassociation).
#include "reach/ik/predicates.h"

#include <array>
#include <cmath>

#include "reach/ik/assert.h"

namespace reach {
namespace {

constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1: the unit roundoff
constexpr double kOrientErrorBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kInCircleErrorBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;

// x + y == a + b exactly, x = fl(a + b) (Knuth's branch-free two-sum).
inline void TwoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  y = (a - a_virtual) + (b - b_virtual);
}

// x + y == a * b exactly, x = fl(a * b). fma rounds once, so y is exact.
inline void TwoProduct(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

// A nonoverlapping expansion: the exact value is the sum of c[0..n), the
// components nonzero (except a lone 0) and increasing in magnitude.
template <int kCapacity>
struct Expansion {
  std::array<double, kCapacity> c{};
  int n = 0;

  // Adds one double exactly (Shewchuk's Grow-Expansion, zeros dropped). The
  // output index never passes the input index, so it runs in place.
  void Grow(double b) {
    double q = b;
    int out = 0;
    for (int i = 0; i < n; ++i) {
      double sum = 0;
      double tail = 0;
      TwoSum(q, c[static_cast<size_t>(i)], sum, tail);
      if (tail != 0) c[static_cast<size_t>(out++)] = tail;
      q = sum;
    }
    if (q != 0 || out == 0) {
      REACH_ASSERT(out < kCapacity, "expansion capacity exceeded");
      c[static_cast<size_t>(out++)] = q;
    }
    n = out;
  }

  template <int kOther>
  void Add(const Expansion<kOther>& e) {
    for (int i = 0; i < e.n; ++i) Grow(e.c[static_cast<size_t>(i)]);
  }

  // The sum, rounded: the components added from the smallest up (within a
  // few ulps for a nonoverlapping expansion). The largest component alone
  // has the right sign but can be off by up to half its value (a power of
  // two with the rest just below its low bit): barycentric weights from it
  // were 0.3% off. The largest component has the sign of the whole sum, and
  // so has the result.
  double Estimate() const {
    if (n == 0) return 0.0;
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += c[static_cast<size_t>(i)];
    const double largest = c[static_cast<size_t>(n - 1)];
    return (sum > 0) == (largest > 0) && sum != 0 ? sum : largest;
  }
};

// The exact difference a - b as an expansion of at most two components.
inline Expansion<2> Difference(double a, double b) {
  Expansion<2> e;
  double x = 0;
  double y = 0;
  TwoSum(a, -b, x, y);
  if (y != 0) e.c[static_cast<size_t>(e.n++)] = y;
  if (x != 0 || e.n == 0) e.c[static_cast<size_t>(e.n++)] = x;
  return e;
}

// The exact product of two expansions: each pair of components gives an
// error-free two-product, both halves of which are accumulated exactly.
// sign = -1 negates the result.
template <int kOut, int kA, int kB>
void AddProduct(const Expansion<kA>& a, const Expansion<kB>& b, double sign,
                Expansion<kOut>& out) {
  for (int i = 0; i < a.n; ++i) {
    for (int j = 0; j < b.n; ++j) {
      double x = 0;
      double y = 0;
      TwoProduct(a.c[static_cast<size_t>(i)], b.c[static_cast<size_t>(j)], x, y);
      if (y != 0) out.Grow(sign * y);
      if (x != 0) out.Grow(sign * x);
    }
  }
}

// a * d - b * c exactly, for two-component inputs.
Expansion<16> Cross(const Expansion<2>& a, const Expansion<2>& d,
                    const Expansion<2>& b, const Expansion<2>& c) {
  Expansion<16> out;
  AddProduct(a, d, 1.0, out);
  AddProduct(b, c, -1.0, out);
  return out;
}

// x^2 + y^2 exactly.
Expansion<16> Lift(const Expansion<2>& x, const Expansion<2>& y) {
  Expansion<16> out;
  AddProduct(x, x, 1.0, out);
  AddProduct(y, y, 1.0, out);
  return out;
}

double Orient2dExact(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::Vector2d& c) {
  const Expansion<2> acx = Difference(a.x(), c.x());
  const Expansion<2> acy = Difference(a.y(), c.y());
  const Expansion<2> bcx = Difference(b.x(), c.x());
  const Expansion<2> bcy = Difference(b.y(), c.y());
  return Cross(acx, bcy, acy, bcx).Estimate();
}

double InCircleExact(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const Expansion<2> adx = Difference(a.x(), d.x());
  const Expansion<2> ady = Difference(a.y(), d.y());
  const Expansion<2> bdx = Difference(b.x(), d.x());
  const Expansion<2> bdy = Difference(b.y(), d.y());
  const Expansion<2> cdx = Difference(c.x(), d.x());
  const Expansion<2> cdy = Difference(c.y(), d.y());
  // det = alift (bdx cdy - cdx bdy) + blift (cdx ady - adx cdy)
  //     + clift (adx bdy - bdx ady), the 3x3 lifted determinant.
  Expansion<3 * 2 * 16 * 16> det;
  AddProduct(Lift(adx, ady), Cross(bdx, cdy, cdx, bdy), 1.0, det);
  AddProduct(Lift(bdx, bdy), Cross(cdx, ady, adx, cdy), 1.0, det);
  AddProduct(Lift(cdx, cdy), Cross(adx, bdy, bdx, ady), 1.0, det);
  return det.Estimate();
}

}  // namespace

double Orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
  const double det_left = (a.x() - c.x()) * (b.y() - c.y());
  const double det_right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = det_left - det_right;
  // Terms of opposite sign (or a zero term) cannot cancel: the sign is exact.
  double det_sum = 0;
  if (det_left > 0) {
    if (det_right <= 0) return det;
    det_sum = det_left + det_right;
  } else if (det_left < 0) {
    if (det_right >= 0) return det;
    det_sum = -det_left - det_right;
  } else {
    return det;
  }
  const double bound = kOrientErrorBound * det_sum;
  if (det >= bound || -det >= bound) return det;
  return Orient2dExact(a, b, c);
}

double Orient2dWithin(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const Eigen::Vector2d& c, double tolerance) {
  const double det_left = (a.x() - c.x()) * (b.y() - c.y());
  const double det_right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = det_left - det_right;
  const double bound = kOrientErrorBound * (std::abs(det_left) + std::abs(det_right));
  const bool sign_exact = det >= bound || -det >= bound || det_left == 0 || det_right == 0 ||
                          (det_left > 0) != (det_right > 0);
  if (sign_exact && bound <= tolerance) return det;
  return Orient2dExact(a, b, c);
}

double InCircle(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double adx = a.x() - d.x();
  const double ady = a.y() - d.y();
  const double bdx = b.x() - d.x();
  const double bdy = b.y() - d.y();
  const double cdx = c.x() - d.x();
  const double cdy = c.y() - d.y();

  const double bdxcdy = bdx * cdy;
  const double cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;
  const double cdxady = cdx * ady;
  const double adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;
  const double adxbdy = adx * bdy;
  const double bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;

  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) +
                     clift * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * alift +
                           (std::abs(cdxady) + std::abs(adxcdy)) * blift +
                           (std::abs(adxbdy) + std::abs(bdxady)) * clift;
  const double bound = kInCircleErrorBound * permanent;
  if (det > bound || -det > bound) return det;
  return InCircleExact(a, b, c, d);
}

}  // namespace reach
