// Robust planar predicates for the swing-plane triangulation (paper "Body
// Control"). The sign of each result is exact for every finite double input
// whose intermediate products neither overflow nor underflow (|coordinates|
// within about 2^-250 .. 2^250, or zero): a fast floating-point filter
// answers almost every call, and only when its error bound cannot decide
// does an exact evaluation with floating-point expansions (Shewchuk-style
// error-free sums and products) run. The magnitude is an approximation.
// Neither allocates nor throws.
#pragma once

#include <Eigen/Core>

namespace reach {

// Twice the signed area of (a, b, c): > 0 when counter-clockwise, < 0 when
// clockwise, exactly 0 when collinear.
double Orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c);

// Orient2d with its magnitude within `tolerance` (> 0) of the exact value,
// and the same exact sign: the floating-point determinant when its error
// bound is within the tolerance, else the exact one rounded. Orient2d only
// promises the sign; barycentric weights on a sliver triangle, whose area is
// far below the edge products, need the magnitude too.
double Orient2dWithin(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const Eigen::Vector2d& c, double tolerance);

// > 0 when d lies strictly inside the circle through a, b, c, < 0 when
// strictly outside, exactly 0 when the four points are co-circular (or a, b,
// c collinear and d on their line). The sign assumes a, b, c counter-clockwise
// and flips for clockwise.
double InCircle(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c, const Eigen::Vector2d& d);

}  // namespace reach
