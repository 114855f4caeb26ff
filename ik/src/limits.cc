#include "reach/ik/limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reach/ik/math.h"

#include "twist_range.h"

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

constexpr double kTwoPi = 2.0 * kPi;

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

double TwistInRange(const Range& r, double v) {
  if ((v >= r.min && v <= r.max) || !(std::abs(v) <= kMaxTwistAngle)) return v;
  const ik_detail::TwistRangeKind kind = ik_detail::KindOf(r);
  if (kind == ik_detail::TwistRangeKind::kLinear) return v;
  // The nearest alias on v's side of the range: the first at or above min
  // for v below it, the last at or below max for v above it; k from the
  // quotient, then corrected by one for its rounding. A whole range's bound
  // on that side may be too far for the alias to be exact: v then stays.
  double a = v;
  if (v < r.min) {
    if (!(r.min <= kMaxTwistAngle)) return v;
    a = v + std::ceil((r.min - v) / kTwoPi) * kTwoPi;
    if (a < r.min) a += kTwoPi;
    if (a - kTwoPi >= r.min) a -= kTwoPi;
  } else {
    if (!(r.max >= -kMaxTwistAngle)) return v;
    a = v - std::ceil((v - r.max) / kTwoPi) * kTwoPi;
    if (a > r.max) a -= kTwoPi;
    if (a + kTwoPi <= r.max) a += kTwoPi;
  }
  return a >= r.min && a <= r.max ? a : v;
}

double TwistExcess(const Range& r, double v) {
  const double a = TwistInRange(r, v);
  if (a >= r.min && a <= r.max) return 0;
  if (!std::isfinite(v)) return RangeExcess(r, v);  // NaN or Inf is no angle
  switch (ik_detail::KindOf(r)) {
    case ik_detail::TwistRangeKind::kWhole: return 0;
    case ik_detail::TwistRangeKind::kLinear: return RangeExcess(r, v);
    case ik_detail::TwistRangeKind::kArc: break;
  }
  if (!(std::abs(v) <= kMaxTwistAngle)) return RangeExcess(r, v);
  // The turns past max and before min, both in [0, 2 pi) and neither 0 (v
  // would be within r); the shorter is the margin.
  double past_max = std::fmod(v - r.max, kTwoPi);
  if (past_max < 0) past_max += kTwoPi;
  double before_min = std::fmod(r.min - v, kTwoPi);
  if (before_min < 0) before_min += kTwoPi;
  return std::max(std::min(past_max, before_min), std::numeric_limits<double>::denorm_min());
}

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
  if ((x = TwistExcess(limits.base_twist, config[2])) > 0) return {LimbJoint::kBaseTwist, x};
  if ((x = RangeExcess(limits.mid_flexion, config[3])) > 0) return {LimbJoint::kMidFlexion, x};
  if ((x = TwistExcess(limits.mid_twist, config[4])) > 0) return {LimbJoint::kMidTwist, x};
  x = EllipseExcess(limits.end_swing, Eigen::Vector2d(config[5], config[6]));
  if (x > 0) return LimitCheck{LimbJoint::kEndSwing, x};
  return LimitCheck{};
}

}  // namespace reach
