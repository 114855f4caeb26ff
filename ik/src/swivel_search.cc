// Automatic swivel angle determination (paper "Automatic Swivel Angle
// Determination"): the candidates in the paper's order, each solved and
// checked, skipping those the limit intervals (swivel_intervals.h) prove out
// of limits.
#include "reach/ik/swivel_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "reach/ik/math.h"

#include "swivel_intervals.h"

namespace reach {
namespace {

using ik_detail::LimitSets;

// ---------------------------------------------------------------------------
// Search parameters and the candidate lattice.

// The candidates in the order the paper tries them: initial, then
// initial + d_k and initial - d_k for k = 1, 2, ... with
// d_k = k step + growth k (k - 1) / 2 (the increment grows by `growth` after
// each pair). A side that passes its bound tries the bound itself once (unless
// it was just tried) and stops; the lattice ends when both sides stopped. A
// candidate within kBoundSnap of a bound is that bound, so that a range that
// is a whole number of steps ends on its bound whatever the rounding.
constexpr double kBoundSnap = 1e-9;  // rad

class SwivelLattice {
 public:
  explicit SwivelLattice(const SwivelSearch& s)
      : s_(s), last_up_(s.initial), last_down_(s.initial) {}

  bool Next(double* phi) {
    if (first_) {
      first_ = false;
      *phi = s_.initial;
      return true;
    }
    while (up_open_ || down_open_) {
      const double k = static_cast<double>(k_);
      const double d = k * s_.step + 0.5 * s_.growth * k * (k - 1.0);
      if (up_turn_) {
        up_turn_ = false;
        if (!up_open_) continue;
        double c = s_.initial + d;
        if (c >= s_.max - kBoundSnap) {
          up_open_ = false;
          c = s_.max;
          if (!(c > last_up_)) continue;
        }
        last_up_ = c;
        *phi = c;
        return true;
      }
      up_turn_ = true;
      ++k_;
      if (!down_open_) continue;
      double c = s_.initial - d;
      if (c <= s_.min + kBoundSnap) {
        down_open_ = false;
        c = s_.min;
        if (!(c < last_down_)) continue;
      }
      last_down_ = c;
      *phi = c;
      return true;
    }
    return false;
  }

 private:
  const SwivelSearch& s_;
  double last_up_, last_down_;
  long long k_ = 1;
  bool first_ = true, up_turn_ = true, up_open_ = true, down_open_ = true;
};

// ---------------------------------------------------------------------------
// The search's record of why candidates failed.

constexpr int kStatusCount = 7;
constexpr int kJointCount = 6;

struct Tally {
  std::array<int, kStatusCount> by_status{};
  std::array<int, kJointCount> by_joint{};
  std::array<double, kStatusCount> first_by_status{};
  std::array<double, kJointCount> first_by_joint{};
  std::array<int, kJointCount> first_index{};  // candidate index of first_by_joint

  // Candidates come in lattice order (index), except the joints added late
  // (AddJoint) for candidates whose status was added at their turn.
  void AddStatus(LimbStatus status, double phi) {
    const auto s = static_cast<size_t>(status);
    if (by_status[s]++ == 0) first_by_status[s] = phi;
  }
  void AddJoint(LimbJoint joint, double phi, int index) {
    const auto j = static_cast<size_t>(joint);
    if (by_joint[j]++ == 0 || index < first_index[j]) {
      first_by_joint[j] = phi;
      first_index[j] = index;
    }
  }
  void Add(LimbStatus status, LimbJoint joint, double phi, int index) {
    AddStatus(status, phi);
    if (status == LimbStatus::kJointLimit) AddJoint(joint, phi, index);
  }
};

// Index of the largest count; ties go to the lowest index.
template <size_t N>
size_t ArgMax(const std::array<int, N>& counts) {
  size_t best = 0;
  for (size_t i = 1; i < N; ++i) {
    if (counts[i] > counts[best]) best = i;
  }
  return best;
}

// How far `config` violates `joint` alone (LimitCheck::margin).
double JointMargin(const LimbLimits& limits, const LimbConfig& config, LimbJoint joint) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  LimbLimits only{{kInf, kInf}, {-kInf, kInf}, {-kInf, kInf}, {-kInf, kInf}, {kInf, kInf}};
  switch (joint) {
    case LimbJoint::kBaseSwing: only.base_swing = limits.base_swing; break;
    case LimbJoint::kBaseTwist: only.base_twist = limits.base_twist; break;
    case LimbJoint::kMidFlexion: only.mid_flexion = limits.mid_flexion; break;
    case LimbJoint::kMidTwist: only.mid_twist = limits.mid_twist; break;
    case LimbJoint::kEndSwing: only.end_swing = limits.end_swing; break;
    case LimbJoint::kNone: return 0;
  }
  return CheckLimits(only, config).margin;
}

}  // namespace

// Ends beyond kMaxSearchSwivel are refused: past it the ulp of phi outgrows
// the intervals' pad, and near DBL_MAX a midpoint overflows.
bool IsValid(const SwivelSearch& s) {
  return IsFinite(s.initial) && IsFinite(s.min) && IsFinite(s.max) && IsFinite(s.step) &&
         IsFinite(s.growth) && s.min <= s.max && s.step > 0 && s.growth >= 0 &&
         s.max_tests >= 1 && s.initial >= s.min && s.initial <= s.max &&
         std::abs(s.min) <= kMaxSearchSwivel && std::abs(s.max) <= kMaxSearchSwivel;
}

SwivelSearch DefaultSearch(LimbKind kind) {
  SwivelSearch s;  // the paper's arm values: 30 deg within -15..130 deg
  if (kind == LimbKind::kRightLeg || kind == LimbKind::kLeftLeg) {
    // Legs: phi = 90 deg puts the knee forward on both sides (the leg frames'
    // v = -x = forward; the left leg is mirrored so the same phi is its
    // mirror image). The hip's +-40 deg of rotation plus abduction let the
    // knee turn about 60 deg out or in, as when squatting with knees apart.
    s.initial = Deg(90);
    s.min = Deg(30);
    s.max = Deg(150);
  }
  return s;
}

LimbSolution SolveWithSearch(const Limb& limb, const LimbGoal& goal, const SwivelSearch& search,
                             SwivelPredicate predicate) {
  LimbSolution result;
  if (!IsValid(search)) {
    result.status = LimbStatus::kInvalidInput;
    result.tests = 0;
    return result;
  }
  SwivelLattice lattice(search);
  Tally tally;
  LimitSets sets;
  bool have_sets = false;
  int candidates = 0;  // lattice points considered, tested or skipped
  int tests = 0;       // of which solved and checked
  int unnamed = 0;  // skipped candidates whose joint is named only if needed
  double phi = 0;
  while (candidates < search.max_tests && lattice.Next(&phi)) {
    const int index = candidates++;
    if (have_sets) {
      const LimbJoint joint = sets.Classify(phi);
      if (joint == LimbJoint::kBaseSwing) {  // proved out of limits: no test needed
        tally.Add(LimbStatus::kJointLimit, joint, phi, index);
        continue;
      }
      if (joint != LimbJoint::kNone) {
        tally.AddStatus(LimbStatus::kJointLimit, phi);
        ++unnamed;
        continue;
      }
    }
    LimbSolution sol = Solve(limb, goal, phi);
    if (candidates == 1 && sol.status != LimbStatus::kReached &&
        sol.status != LimbStatus::kJointLimit) {
      sol.tests = 0;  // unreachable, degenerate or invalid: no pose to test
      return sol;
    }
    ++tests;
    if (sol.status == LimbStatus::kReached) {
      if (!predicate || predicate(sol)) {
        sol.tests = tests;
        return sol;
      }
      tally.Add(LimbStatus::kCollision, LimbJoint::kNone, phi, index);
    } else {
      tally.Add(sol.status, sol.joint, phi, index);
    }
    if (candidates == 1 && search.use_limit_intervals && search.min < search.max) {
      // Lazily: a goal valid at `initial` never pays for the intervals.
      ik_detail::ComputeLimitSets(limb, goal, sol, search.min, search.max, &sets);
      have_sets = true;
    }
  }

  // Nothing valid: the reason that blocked most candidates, reported with the
  // pose of the first (closest to initial) candidate it blocked.
  const auto status = static_cast<LimbStatus>(ArgMax(tally.by_status));
  if (status == LimbStatus::kJointLimit && unnamed > 0) {
    // The sets prove a skipped candidate out of limits, but the joint they
    // name is the one CheckLimits names first only where every earlier joint
    // is surely within its limit: one whose value runs along its bound is in
    // its set (taken a hair wider) while Solve's rounding may put it a hair
    // outside, and then that joint is named (corpus/ik_solve/crash-twist-at-
    // pi-*). The closed forms tell which; the others are solved now, as the
    // plain search would have (not tested).
    SwivelLattice again(search);
    for (int index = 0; index < candidates && again.Next(&phi); ++index) {
      const LimbJoint joint = index > 0 ? sets.Classify(phi) : LimbJoint::kNone;
      if (joint == LimbJoint::kNone || joint == LimbJoint::kBaseSwing) continue;
      if (sets.EarlierSurelyWithin(joint, phi)) {
        tally.AddJoint(joint, phi, index);
        continue;
      }
      const LimbSolution sol = Solve(limb, goal, phi);
      tally.AddJoint(sol.status == LimbStatus::kJointLimit ? sol.joint : joint, phi, index);
    }
  }
  LimbJoint joint = LimbJoint::kNone;
  double report_phi = tally.first_by_status[static_cast<size_t>(status)];
  if (status == LimbStatus::kJointLimit) {
    joint = static_cast<LimbJoint>(ArgMax(tally.by_joint));
    report_phi = tally.first_by_joint[static_cast<size_t>(joint)];
  }
  result = Solve(limb, goal, report_phi);
  result.status = status;
  result.joint = joint;
  result.margin = status == LimbStatus::kJointLimit
                      ? JointMargin(limb.limits, result.config, joint)
                      : (status == LimbStatus::kCollision ? 0.0 : result.margin);
  result.tests = tests;
  return result;
}

}  // namespace reach
