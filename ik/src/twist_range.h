// Private to reach::ik: how a twist range is read (limits.h TwistInRange),
// shared by CheckLimits (limits.cc) and the swivel intervals
// (swivel_search.cc), which must agree on it for every range.
#pragma once

#include <cmath>

#include "reach/ik/limits.h"
#include "reach/ik/math.h"

namespace reach::ik_detail {

enum class TwistRangeKind {
  kWhole,   // 2 pi wide or wider: every angle (also with bounds of 1e300)
  kArc,     // narrower, both bounds within kMaxTwistAngle: an arc
  kLinear,  // narrower, a bound beyond it (or a NaN bound): [min, max] as it is
};

inline TwistRangeKind KindOf(const Range& r) {
  if (r.max - r.min >= 2.0 * kPi) return TwistRangeKind::kWhole;  // an infinite width too
  if (std::abs(r.min) <= kMaxTwistAngle && std::abs(r.max) <= kMaxTwistAngle) {
    return TwistRangeKind::kArc;
  }
  return TwistRangeKind::kLinear;
}

}  // namespace reach::ik_detail
