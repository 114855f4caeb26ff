#include "reach/ik/limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace reach {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Margin by which v lies outside r, or 0 inside. A NaN value counts as
// infinitely far outside so that a broken config never passes.
double RangeExcess(const Range& r, double v) {
  if (v >= r.min && v <= r.max) return 0;
  if (!(v < r.min) && !(v > r.max)) return kInf;  // NaN
  const double bound = v < r.min ? r.min : r.max;
  const double x = v < r.min ? bound - v : v - bound;
  // A finite value and a finite limit can be more than DBL_MAX apart: the
  // margin is then the largest double, not infinite.
  if (std::isinf(x) && std::isfinite(v) && std::isfinite(bound)) {
    return std::numeric_limits<double>::max();
  }
  return x;
}

// Radial excess |s| (1 - 1/sqrt(E)) of eq. 7, or 0 inside. Only a NaN E (a
// NaN swing) is infinitely far outside: an E that overflows (a semi-axis
// tiny against s) has 1/sqrt(E) = 0 and the excess is |s|, still finite.
double EllipseExcess(const SwingEllipse& e, const Eigen::Vector2d& s) {
  const double value = EllipseValue(e, s);
  if (value <= 1.0) return 0;
  if (std::isnan(value)) return kInf;
  // |s| by hypot: its squares overflow for a huge swing (an infinite margin)
  // and underflow for a tiny one (a zero margin, so an outside swing passed).
  // Outside is outside: the margin is never below the smallest double.
  double excess = std::hypot(s.x(), s.y()) * (1.0 - 1.0 / std::sqrt(value));
  if (std::isinf(excess) && s.allFinite()) {
    // |s| itself beyond DBL_MAX (a finite swing of (DBL_MAX, DBL_MAX)): the
    // same excess from s / 2 (E(s / 2) = E / 4), doubled, and saturated at
    // the largest double like RangeExcess: a finite config never has an
    // infinite margin.
    const Eigen::Vector2d h = 0.5 * s;
    const double half = std::hypot(h.x(), h.y()) * (1.0 - 0.5 / std::sqrt(EllipseValue(e, h)));
    excess = std::min(2.0 * half, std::numeric_limits<double>::max());
  }
  return std::max(excess, std::numeric_limits<double>::denorm_min());
}

}  // namespace

const char* ToString(LimbJoint joint) {
  switch (joint) {
    case LimbJoint::kNone: return "none";
    case LimbJoint::kBaseSwing: return "base_swing";
    case LimbJoint::kBaseTwist: return "base_twist";
    case LimbJoint::kMidFlexion: return "mid_flexion";
    case LimbJoint::kMidTwist: return "mid_twist";
    case LimbJoint::kEndSwing: return "end_swing";
  }
  return "unknown";
}

double EllipseValue(const SwingEllipse& e, const Eigen::Vector2d& swing) {
  const double x = swing.x() / e.rx;
  const double y = swing.y() / e.ry;
  return x * x + y * y;  // eq. 7: valid when <= 1
}

LimitCheck CheckLimits(const LimbLimits& limits, const LimbConfig& config) {
  // A value that is not a number fails every test below (its excess is inf).
  double x = EllipseExcess(limits.base_swing, Eigen::Vector2d(config[0], config[1]));
  if (x > 0) return LimitCheck{LimbJoint::kBaseSwing, x};
  if ((x = RangeExcess(limits.base_twist, config[2])) > 0) return {LimbJoint::kBaseTwist, x};
  if ((x = RangeExcess(limits.mid_flexion, config[3])) > 0) return {LimbJoint::kMidFlexion, x};
  if ((x = RangeExcess(limits.mid_twist, config[4])) > 0) return {LimbJoint::kMidTwist, x};
  x = EllipseExcess(limits.end_swing, Eigen::Vector2d(config[5], config[6]));
  if (x > 0) return LimitCheck{LimbJoint::kEndSwing, x};
  return LimitCheck{};
}

}  // namespace reach
