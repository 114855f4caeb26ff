// Sorted sets of disjoint swivel intervals (SwivelIntervalSet, at most
// kMaxSwivelIntervals pieces) and the operations the limit intervals build
// them with. A full set bridges its last gap rather than drop a piece: every
// operation keeps every swivel it should hold.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "reach/ik/swivel_search.h"

namespace reach::ik_detail {

// Valid sets are widened by this much on each side so that rounding in our
// closed forms versus the solver's own stages never excludes a swivel the
// plain check accepts (roots are refined to ~1e-12).
inline constexpr double kPad = 1e-10;

// The pad of a range: kPad plus a few ulps of its ends, for roots placed by
// turns of kTwoPi (off 2 pi by 2.4e-16, so by ~0.2 eps |phi| after |phi| / 2 pi
// turns) and rounded to doubles of |phi| (0.5 eps |phi|): 0.7 eps |phi|,
// rounded up to 4 (9e-10 rad at kMaxSearchSwivel).
inline double PadOf(double lo, double hi) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  return kPad + 4.0 * kEps * std::max(std::abs(lo), std::abs(hi));
}

// Appends [lo, hi] at the end of `set` (lo no less than the last piece's lo),
// merging it into the last piece where they meet.
void Append(SwivelIntervalSet* set, double lo, double hi);
// `set` = [lo, hi].
void Whole(double lo, double hi, SwivelIntervalSet* set);
// Widens every interval by PadOf(lo, hi) within [lo, hi], merging those that
// meet; those (computed over the range widened by the pad) that stay outside
// it are dropped.
void Pad(double lo, double hi, SwivelIntervalSet* set);
// A swivel and its turn by 2 pi are the same pose: over a range of a full
// turn or more, whatever the set holds it also holds one turn over, within
// [lo, hi].
void WrapTurns(double lo, double hi, SwivelIntervalSet* set);
// out = a intersected with b (out may be a or b).
void Intersect(const SwivelIntervalSet& a, const SwivelIntervalSet& b, SwivelIntervalSet* out);
// out = a united with b (out may be a or b).
void Unite(const SwivelIntervalSet& a, const SwivelIntervalSet& b, SwivelIntervalSet* out);

}  // namespace reach::ik_detail
