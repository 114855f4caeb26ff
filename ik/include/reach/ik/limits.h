// Joint limits of a 7-DOF limb (paper "Joint Limits"): spherical ellipses for
// the base and end swings (eq. 7), min/max ranges for v2, v3 and v4.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace reach {

using LimbConfig = Eigen::Matrix<double, 7, 1>;  // (v0..v6), rad; see limb.h

// Which joint value a limit or a status is about.
enum class LimbJoint : uint8_t {
  kNone,
  kBaseSwing,   // (v0, v1)
  kBaseTwist,   // v2
  kMidFlexion,  // v3
  kMidTwist,    // v4
  kEndSwing,    // (v5, v6)
};
const char* ToString(LimbJoint joint);

// A swing s is valid when (sx/rx)^2 + (sy/ry)^2 <= 1 (paper eq. 7).
struct SwingEllipse {
  double rx = 0;  // semi-axis along x, rad, > 0
  double ry = 0;  // semi-axis along y, rad, > 0
};

struct Range {
  double min = 0;  // rad
  double max = 0;  // rad
};

struct LimbLimits {
  SwingEllipse base_swing;  // (v0, v1)
  Range base_twist;         // v2, an arc of angles (TwistInRange)
  Range mid_flexion;        // v3, within [0, pi] (eq. 2 takes the minus sign)
  Range mid_twist;          // v4, an arc of angles (TwistInRange)
  SwingEllipse end_swing;   // (v5, v6)
};

// A twist (v2, v4) is an angle, so its range is an arc: v is within it when
// some v + 2 pi k (k an integer) lies in [min, max]. A range may so cross pi
// ([170, 190] deg holds -175 deg), a twist of pi is also one of -pi (which
// side atan2 gives there is rounding), and a range 2 pi wide or wider holds
// every finite twist (also [-1e300, 0]). A narrower range with a bound
// beyond kMaxTwistAngle (16 turns), and a value beyond it, are compared as
// they are, so that an alias is never off by more than a few 1e-15 rad.
inline constexpr double kMaxTwistAngle = 100;  // rad

// The twist v as the value within r it is an alias of: v itself when v lies
// in [min, max] (or when no alias does, or r is invalid), else the alias
// v + 2 pi k within r nearest to v. Solve returns its twists so.
double TwistInRange(const Range& r, double v);

// How far the twist v lies outside r around the circle, rad: 0 within it,
// else the shorter turn to the arc (at most pi); as a plain range where the
// range is compared as it is; infinite for a NaN or infinite v. CheckLimits'
// margin for v2 and v4.
double TwistExcess(const Range& r, double v);

struct LimitCheck {
  LimbJoint joint = LimbJoint::kNone;  // first violated joint, in v0..v6 order
  // How far outside, rad, > 0 when violated. For a range: the distance to the
  // nearest bound, for a twist around the circle (at most pi). For an
  // ellipse: the radial excess |s| (1 - 1/sqrt(E)), where E is the left side
  // of eq. 7. Finite for a finite config (at most the largest double, where
  // the true distance is beyond it); infinite only for a NaN/Inf value.
  double margin = 0;
  bool ok() const { return joint == LimbJoint::kNone; }
};

// Left side of eq. 7.
double EllipseValue(const SwingEllipse& e, const Eigen::Vector2d& swing);

// Checks v0..v6 in order and returns the first violated joint.
LimitCheck CheckLimits(const LimbLimits& limits, const LimbConfig& config);

}  // namespace reach
