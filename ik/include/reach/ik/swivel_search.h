// Automatic swivel angle determination (paper "Automatic Swivel Angle
// Determination"), with joint limits and a user validity predicate (collisions)
// tested in a unified way.
#pragma once

#include <cstdint>
#include <array>

#include "reach/ik/function_ref.h"
#include "reach/ik/limb.h"
#include "reach/ik/math.h"
#include "reach/ik/solve.h"

namespace reach {

struct SwivelSearch {
  double initial = Deg(30);  // preferred swivel angle, rad
  double min = Deg(-15);     // search range, rad
  double max = Deg(130);
  double step = Deg(2);      // first increment, rad, > 0
  double growth = 0;         // added to the step after each pair of tries, rad, >= 0
  int max_tests = 80;        // hard bound on validity tests, >= 1
  // Skip swivel ranges where the joint limits cannot hold, computed from the
  // limits directly (see SwivelIntervals). Gives the same answer as without.
  bool use_limit_intervals = true;
};

// The paper's arm defaults (30 deg within -15..130 deg) and our leg defaults.
SwivelSearch DefaultSearch(LimbKind kind);

// Extra validity test (collision-free, ...) for a pose that reaches the goal
// within limits. Returns true when valid. Called at most max_tests times.
using SwivelPredicate = FunctionRef<bool(const LimbSolution&)>;

// Solves at search.initial, then at initial +/- step, +/- 2 step, ... (the
// step growing by `growth` after each pair), within [min, max], until a pose
// that reaches the goal within limits passes `predicate`. Returns that pose
// (kReached) with the number of validity tests spent; it is the valid swivel
// closest to `initial` among those tried. When none is valid, the status is
// the reason that blocked most tries (kJointLimit with the joint and margin of
// the most frequent limit, or kCollision); goals that are unreachable,
// degenerate or invalid return that status at once.
LimbSolution SolveWithSearch(const Limb& limb, const LimbGoal& goal, const SwivelSearch& search,
                             SwivelPredicate predicate = {});

struct SwivelInterval {
  double lo = 0, hi = 0;  // rad, lo <= hi
};

// At most this many disjoint valid intervals are kept (the tick path does not
// allocate); more than that is merged conservatively (never drops a valid phi).
inline constexpr int kMaxSwivelIntervals = 16;

struct SwivelIntervalSet {
  std::array<SwivelInterval, kMaxSwivelIntervals> items{};
  int count = 0;
  bool Contains(double phi) const;
};

// The sub-intervals of [search.min, search.max] where the solution of `goal`
// at that swivel satisfies limb.limits, sorted and disjoint. Each joint value
// is a closed-form function of phi; the interval bounds are its crossings of
// the limits, refined to about 1e-12 rad. Returns the status of the goal
// itself (kReached when the intervals could be computed; otherwise *out is
// empty and the status says why: unreachable, degenerate, invalid).
LimbStatus ComputeSwivelIntervals(const Limb& limb, const LimbGoal& goal,
                                  const SwivelSearch& search, SwivelIntervalSet* out);

}  // namespace reach
