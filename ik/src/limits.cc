#include "reach/ik/limits.h"

#include <cmath>
#include <limits>

namespace reach {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Margin by which v lies outside r, or 0 inside. A NaN value counts as
// infinitely far outside so that a broken config never passes.
double RangeExcess(const Range& r, double v) {
  if (v >= r.min && v <= r.max) return 0;
  if (v < r.min) return r.min - v;
  if (v > r.max) return v - r.max;
  return kInf;
}

// Radial excess |s| (1 - 1/sqrt(E)) of eq. 7, or 0 inside.
double EllipseExcess(const SwingEllipse& e, const Eigen::Vector2d& s) {
  const double value = EllipseValue(e, s);
  if (value <= 1.0) return 0;
  if (!std::isfinite(value)) return kInf;
  return s.norm() * (1.0 - 1.0 / std::sqrt(value));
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
  const double excess[5] = {
      EllipseExcess(limits.base_swing, Eigen::Vector2d(config[0], config[1])),
      RangeExcess(limits.base_twist, config[2]),
      RangeExcess(limits.mid_flexion, config[3]),
      RangeExcess(limits.mid_twist, config[4]),
      EllipseExcess(limits.end_swing, Eigen::Vector2d(config[5], config[6])),
  };
  constexpr LimbJoint kOrder[5] = {LimbJoint::kBaseSwing, LimbJoint::kBaseTwist,
                                   LimbJoint::kMidFlexion, LimbJoint::kMidTwist,
                                   LimbJoint::kEndSwing};
  for (int i = 0; i < 5; ++i) {
    if (excess[i] > 0) return LimitCheck{kOrder[i], excess[i]};
  }
  return LimitCheck{};
}

}  // namespace reach
