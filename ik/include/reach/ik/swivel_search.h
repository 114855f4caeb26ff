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

// Search ranges end within +-kMaxSearchSwivel rad (a million radians, as
// behavior.h's kMaxSwivelParam); beyond it a search is kInvalidInput. Past
// it the swivel's ulp outgrows the intervals' rounding margins, and near
// DBL_MAX their arithmetic overflows (a swivel that far means nothing).
inline constexpr double kMaxSearchSwivel = 1e6;

struct SwivelSearch {
  // Preferred swivel angle, rad. Any value within [min, max], e.g. the
  // previous frame's swivel for continuity; outside is kInvalidInput (not
  // clamped).
  double initial = Deg(30);
  double min = Deg(-15);     // search range, rad, min <= max, within kMaxSearchSwivel
  double max = Deg(130);
  double step = Deg(2);      // first increment, rad, > 0
  double growth = 0;         // added to the step after each pair of tries, rad, >= 0
  int max_tests = 80;        // hard bound on candidates considered (and so on tests), >= 1
  // Skip swivel ranges where the joint limits cannot hold, computed from the
  // limits directly (ComputeSwivelIntervals). Gives the same answer as without.
  bool use_limit_intervals = true;
};

// The paper's arm defaults (30 deg within -15..130 deg) and our leg defaults
// (90 deg, the knee forward on both legs, within 30..150 deg).
SwivelSearch DefaultSearch(LimbKind kind);

// The parameters SolveWithSearch accepts: finite, min <= max within
// kMaxSearchSwivel, initial within [min, max], step > 0, growth >= 0,
// max_tests >= 1.
bool IsValid(const SwivelSearch& search);

// Extra validity test (collision-free, ...) for a pose that reaches the goal
// within limits. Returns true when valid. Called at most max_tests times.
using SwivelPredicate = FunctionRef<bool(const LimbSolution&)>;

// The paper's search for the valid swivel closest to search.initial:
// - Candidates: initial, then initial + d_k and initial - d_k for k = 1, 2,
//   ... with d_k = k step + growth k (k - 1) / 2, within [min, max]; a side
//   that passes its bound (or comes within 1e-9 rad of it) tries the bound
//   once and stops. The search ends when both sides stopped or after
//   max_tests candidates.
// - Valid: Solve reaches the goal within the limits and `predicate` (if any)
//   accepts it. The first valid candidate is returned (kReached).
// - `tests`: candidates solved and checked; the predicate is called at most
//   that often. With use_limit_intervals, once the initial candidate fails,
//   candidates that ComputeSwivelIntervals' sets prove out of limits are
//   skipped (not solved, tested or shown to the predicate, but counted
//   against max_tests): the answer is the plain search's.
// - No valid candidate: the status that blocked most candidates (skipped
//   ones count as kJointLimit; ties to kJointLimit over kCollision), for
//   kJointLimit the joint most often first violated (CheckLimits' joint;
//   ties to the earlier joint), with the pose, swivel and margin of the
//   first candidate that reason blocked. Skipped candidates whose joint the
//   sets cannot name for sure are solved then, to name it as the plain
//   search does.
// - A goal unreachable, degenerate or invalid at the initial swivel (such a
//   status does not depend on the swivel) returns Solve's result with
//   tests = 0; invalid search parameters (see IsValid) give kInvalidInput.
// Allocates nothing.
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
// is a closed form in phi; the interval bounds are its crossings of the
// limits, refined to about 1e-12 rad and widened by 1e-10 rad plus 4 ulps of
// the range's larger end (9e-10 rad at kMaxSearchSwivel). Conservative:
// every swivel whose plain solve is within limits is contained; a contained
// swivel is within limits except within ~1e-9 rad of a bound or where a
// twist is within 1e-12 rad of its limit or a swing within 1e-12 rad of its
// ellipse (the sets take the twist limits and the semi-axes that much wider,
// for a joint that runs along its bound), and except
// where the analysis keeps more than it proves: more than
// kMaxSwivelIntervals pieces (merged), swings past 3 rad (the swing's own
// limit and the twist next to it: v2 where the base swing, v4 where the end
// swing is past 3 rad), goals within 1e-4 rad of the base y axis and ranges
// wider than 4 pi (kept whole). Costs
// several Solves (SolveWithSearch computes it only once the initial swivel
// has failed). Returns the status of the goal itself (kReached when the
// intervals could be computed, even if empty; otherwise *out is empty and the
// status says why: unreachable, degenerate, invalid goal or search
// parameters as in SolveWithSearch).
LimbStatus ComputeSwivelIntervals(const Limb& limb, const LimbGoal& goal,
                                  const SwivelSearch& search, SwivelIntervalSet* out);

}  // namespace reach
