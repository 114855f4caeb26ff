// Private to reach::ik: the position-only effector's link and eq. 4's f,
// shared by Solve (solve.cc) and the swivel intervals (swivel_search.cc).
// Both must see the same f bit for bit: at full reach with the effector on
// the lower bone's axis f_x is a sign decided by rounding, and an interval
// set turned by pi from Solve's twist drops every swivel Solve reaches.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace reach::ik_detail {

// A position-only effector goal: the effector is the point w fixed in the mid
// frame after flexion, so the base-effector distance is
// |(0,0,d1) + R_y(v3) w|^2 = |w|^2 + d1^2 + 2 d1 (wz cos v3 - wx sin v3)
//                          = |w|^2 + d1^2 + 2 d1 rho cos(v3 + gamma)
// with rho = |(wx, wz)|, gamma = atan2(wx, wz). Lengths in units of
// upper + lower, as Solve works (the intervals take the same units so that
// their f is Solve's).
struct EffectorLink {
  Eigen::Vector3d w;
  double length;  // |w|, the mid-to-effector side of the triangle
  double rho, gamma;
  double reach_max, reach_min;  // |e| at cos(v3 + gamma) = 1 and -1
};

// d1, d2: the upper and lower bones; offset: the limb's end offset, all in
// units of upper + lower.
inline EffectorLink MakeEffectorLink(double d1, double d2, const Eigen::Vector3d& offset) {
  EffectorLink l;
  l.w = Eigen::Vector3d(0, 0, d2) + offset;
  l.length = l.w.norm();
  l.rho = std::sqrt(l.w.x() * l.w.x() + l.w.z() * l.w.z());
  l.gamma = std::atan2(l.w.x(), l.w.z());
  const double wy2 = l.w.y() * l.w.y();
  l.reach_max = std::sqrt((d1 + l.rho) * (d1 + l.rho) + wy2);
  l.reach_min = std::sqrt((d1 - l.rho) * (d1 - l.rho) + wy2);
  return l;
}

// Eq. 4's f = the (x, y) of R_y(v3) w: its direction (x, y), scaled so that
// the larger part is 1, and its length `norm`.
// f_x = wx cos(v3) + wz sin(v3) is rho sin(v3 + gamma), taken in that form:
// with w on the lower bone's axis up to a tiny wx and the limb straight
// (v3 = -gamma), the sum cancels to rounding noise of either sign, which
// turned eq. 4's direction by pi, while v3 + gamma (rounded monotonically
// from a theta >= 0) is >= 0 and its sine has the sign of the bent limb.
// Where f vanishes (wy = 0 and the limb straight or folded flat) eq. 4's
// direction is undefined, and v2 came out 0 at every swivel
// (corpus/ik_solve/crash-intervals-effector-on-the-bone-axis-at-full-reach);
// it takes the plain limb's (1, 0) there, the limit of the bent limb, so that
// the effector's solution goes to the plain limb's as the offset goes to 0.
// Scaled by the larger part first: f far below 1 (a tiny wy at full reach)
// would underflow in eq. 4's squares.
struct EffectorF {
  double x = 1, y = 0;
  double norm = 0;  // |f|, the effector's distance from the upper bone's axis
};
inline EffectorF EffectorFOf(const EffectorLink& l, double v3) {
  EffectorF f;
  const double fx = l.rho * std::sin(v3 + l.gamma);
  const double fy = l.w.y();
  const double fmax = std::max(std::abs(fx), std::abs(fy));
  if (fmax > 0) {
    f.x = fx / fmax;
    f.y = fy / fmax;
    f.norm = fmax * std::sqrt(f.x * f.x + f.y * f.y);
  }
  return f;
}

}  // namespace reach::ik_detail
