// libFuzzer target: the limb solver fed arbitrary doubles. Solve, SolveWithSearch,
// ComputeSwivelIntervals and SwivelOf must never crash, never return a
// non-finite value, and their statuses must agree with what the inputs are:
//   - invalid input (NaN, Inf, non-unit quaternion, bad lengths or limits) is
//     kInvalidInput, and valid input of moderate size never is;
//   - kReached / kJointLimit poses put the end joint (or effector) on the goal
//     and the end frame on the goal orientation (FK), and agree with
//     CheckLimits; SwivelOf gives back the swivel asked for;
//   - unreachable margins are the distance out of reach; degenerate goals
//     are at the base or on the y axis, and goals inside the reach are not;
//   - the search returns a pose the predicate accepts, within its range,
//     that Solve reproduces bit for bit, spends at most max_tests tests, and
//     gives the same answer with and without the limit intervals;
//   - the intervals are sorted, disjoint, in range, and contain every swivel
//     whose plain solve is within the limits.
// Input layout: see ReadLimb, ReadGoal, ReadSearch (fuzz_input.h encoding).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fuzz_input.h"
#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"

namespace reach::fuzz {
namespace {

bool ValidRange(const Range& r) { return IsFinite(r.min) && IsFinite(r.max) && r.min <= r.max; }
bool ValidEllipse(const SwingEllipse& e) {
  return IsFinite(e.rx) && IsFinite(e.ry) && e.rx > 0 && e.ry > 0;
}
bool ValidLimits(const LimbLimits& l) {
  return ValidEllipse(l.base_swing) && ValidRange(l.base_twist) && ValidRange(l.mid_flexion) &&
         ValidRange(l.mid_twist) && ValidEllipse(l.end_swing);
}
bool ValidLength(double d) { return d > 0 && std::isfinite(d); }
bool ValidSearch(const SwivelSearch& s) {
  return IsFinite(s.initial) && IsFinite(s.min) && IsFinite(s.max) && IsFinite(s.step) &&
         IsFinite(s.growth) && s.min <= s.max && s.step > 0 && s.growth >= 0 &&
         s.max_tests >= 1 && s.initial >= s.min && s.initial <= s.max &&
         std::abs(s.min) <= kMaxSearchSwivel && std::abs(s.max) <= kMaxSearchSwivel;
}

// The rotation angle between two unit quaternions.
double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

Limb ReadLimb(FuzzReader& in) {
  Limb limb = MakeLimb(static_cast<LimbKind>(in.Int(0, 3)), 0.30, 0.26);
  if (in.Bool()) {
    limb.upper = in.Any(0.0, 2.0);
    limb.lower = in.Any(0.0, 2.0);
  }
  if (in.Bool()) {
    limb.end_offset = Eigen::Vector3d(in.Any(-0.2, 0.2), in.Any(-0.2, 0.2), in.Any(-0.2, 0.2));
  }
  if (in.Bool()) {  // arbitrary limits: any of the eight numbers replaced
    LimbLimits& l = limb.limits;
    double* fields[] = {&l.base_swing.rx, &l.base_swing.ry, &l.base_twist.min,
                        &l.base_twist.max, &l.mid_flexion.min, &l.mid_flexion.max,
                        &l.mid_twist.min,  &l.mid_twist.max,   &l.end_swing.rx,
                        &l.end_swing.ry};
    const uint8_t mask = in.Byte();
    for (int i = 0; i < 10; ++i) {
      if ((mask >> (i % 8)) & 1) *fields[i] = in.Any(-4.0, 4.0);
    }
  }
  return limb;
}

// A finite, non-degenerate unit direction from the input.
Eigen::Vector3d ReadDirection(FuzzReader& in) {
  Eigen::Vector3d d(in.Finite(-1, 1), in.Finite(-1, 1), in.Finite(-1, 1));
  const double n = d.norm();
  return n > 1e-3 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::UnitZ();
}

LimbGoal ReadGoal(FuzzReader& in, const Limb& limb) {
  const double sum = limb.upper + limb.lower;
  const double unit = std::isfinite(sum) && sum > 0 ? sum : 1.0;
  LimbGoal goal;
  bool orientation_set = false;
  switch (in.Byte() % 6) {
    case 0:  // anywhere, in units of the limb (or raw)
      goal.position = Eigen::Vector3d(in.Any(-1.2, 1.2), in.Any(-1.2, 1.2), in.Any(-1.2, 1.2)) *
                      unit;
      break;
    case 1: {  // forward kinematics of a configuration: reachable by construction
      LimbConfig c;
      for (int i = 0; i < 7; ++i) c[i] = in.Finite(-kPi, kPi);
      const LimbPose pose = ForwardKinematics(limb, c);
      const bool effector = in.Bool();
      goal.position = effector ? pose.effector : pose.end;
      goal.for_effector = effector;
      goal.orientation = pose.end_rotation.normalized();
      orientation_set = true;
      break;
    }
    case 2:  // on or near the base y axis (no swivel frame)
      goal.position = Eigen::Vector3d(in.Any(-1e-8, 1e-8), in.Any(-1.0, 1.0),
                                      in.Any(-1e-8, 1e-8)) *
                      unit;
      break;
    case 3:  // at full extension, give or take a few ulps
      goal.position = ReadDirection(in) * unit * (1.0 + in.Any(-1e-11, 1e-11));
      break;
    case 4:  // at the fold
      goal.position = ReadDirection(in) * std::abs(limb.upper - limb.lower) *
                      (1.0 + in.Any(-1e-11, 1e-11));
      break;
    default:  // at the base
      goal.position = Eigen::Vector3d(in.Any(-1e-9, 1e-9), in.Any(-1e-9, 1e-9),
                                      in.Any(-1e-9, 1e-9)) *
                      unit;
      break;
  }
  if (!orientation_set) {
    switch (in.Byte() % 3) {
      case 0: goal.orientation = Eigen::Quaterniond::Identity(); break;
      case 1: {  // unit
        Eigen::Quaterniond q(in.Finite(-1, 1), in.Finite(-1, 1), in.Finite(-1, 1),
                             in.Finite(-1, 1));
        goal.orientation = q.norm() > 1e-3 ? q.normalized() : Eigen::Quaterniond::Identity();
        break;
      }
      default:  // anything, mostly not unit
        goal.orientation = Eigen::Quaterniond(in.Any(-1, 1), in.Any(-1, 1), in.Any(-1, 1),
                                              in.Any(-1, 1));
        break;
    }
  }
  const uint8_t flags = in.Byte();
  goal.has_orientation = (flags & 1) == 0;
  if (!orientation_set) goal.for_effector = (flags & 2) != 0;
  return goal;
}

SwivelSearch ReadSearch(FuzzReader& in, LimbKind kind) {
  SwivelSearch s = DefaultSearch(kind);
  const uint8_t mask = in.Byte();
  if (mask & 1) s.initial = in.Any(-kPi, kPi);
  if (mask & 2) s.min = in.Any(-2 * kPi, 0);
  if (mask & 4) s.max = in.Any(0, 2 * kPi);
  if (mask & 8) s.step = in.Any(0, 0.5);
  if (mask & 16) s.growth = in.Any(0, 0.1);
  // Bounded: the search costs max_tests solves, and a huge bound is the
  // caller's choice, not a hang.
  if (mask & 32) s.max_tests = in.Int(-2, 400);
  if (mask & 64) s.use_limit_intervals = false;
  return s;
}

// Everything the goal implies that the solver does not decide.
struct GoalFacts {
  bool valid = false;     // no invalid input
  bool moderate = false;  // far from the double range's ends
  bool plain = false;     // the triangle reaches the end joint (no effector point)
  Eigen::Vector3d e = Eigen::Vector3d::Zero();  // the end joint goal (plain)
};

// solve.h: limbs whose lengths are out of proportion (a bone below
// kMinLengthRatio of the other, an end offset beyond upper + lower over it)
// are invalid input.
bool Proportioned(const Limb& limb) {
  const double u = limb.upper, l = limb.lower;
  return u >= kMinLengthRatio * l && l >= kMinLengthRatio * u &&
         limb.end_offset.stableNorm() * kMinLengthRatio <= u + l;
}

GoalFacts Facts(const Limb& limb, const LimbGoal& goal, double swivel, bool check_limits) {
  GoalFacts f;
  f.valid = IsFinite(goal.position) && IsFinite(swivel) && ValidLength(limb.upper) &&
            ValidLength(limb.lower) && IsFinite(limb.end_offset) &&
            (!goal.has_orientation || IsUnit(goal.orientation)) &&
            (!check_limits || ValidLimits(limb.limits)) && Proportioned(limb);
  if (!f.valid) return f;
  const double unit = limb.upper + limb.lower;
  f.moderate = unit > 1e-100 && unit < 1e100 && limb.upper > 1e-60 * unit &&
               limb.lower > 1e-60 * unit && goal.position.norm() < 1e60 * unit &&
               limb.end_offset.norm() < 1e60 * unit && std::abs(swivel) < 1e15;
  f.plain = !(goal.for_effector && !goal.has_orientation && !limb.end_offset.isZero(0.0));
  f.e = goal.position;
  // As Solve places it: with the orientation normalized (it is unit only to
  // kUnitTolerance, and a palm of 6e8 m turns even its rounding into 3e-7 m).
  if (goal.for_effector && goal.has_orientation) {
    f.e -= goal.orientation.normalized() * limb.end_offset;
  }
  return f;
}

void CheckSolution(const Limb& limb, const LimbGoal& goal, double swivel,
                   const SolveOptions& options, const LimbSolution& sol) {
  const int status = static_cast<int>(sol.status);
  FUZZ_CHECK(status >= 0 && status <= static_cast<int>(LimbStatus::kInvalidInput), "status %d",
             status);
  FUZZ_CHECK(IsFinite(sol.config) && std::isfinite(sol.swivel) && std::isfinite(sol.margin),
             "non-finite output, status %s", ToString(sol.status));
  FUZZ_CHECK(sol.status != LimbStatus::kCollision, "plain Solve never reports a collision");

  const GoalFacts f = Facts(limb, goal, swivel, options.check_limits);
  if (!f.valid) {
    FUZZ_CHECK(sol.status == LimbStatus::kInvalidInput, "invalid input gave %s",
               ToString(sol.status));
    return;
  }
  if (f.moderate) {
    FUZZ_CHECK(sol.status != LimbStatus::kInvalidInput,
               "valid input of moderate size gave invalid_input (upper %.17g lower %.17g)",
               limb.upper, limb.lower);
  }
  const bool has_pose = sol.status == LimbStatus::kReached ||
                        sol.status == LimbStatus::kJointLimit;
  const bool unreachable = sol.status == LimbStatus::kUnreachableFar ||
                           sol.status == LimbStatus::kUnreachableNear;
  if (!has_pose && !(unreachable && options.closest_if_unreachable)) {
    FUZZ_CHECK(sol.config.isZero(0.0), "status %s with a non-zero config",
               ToString(sol.status));
  }

  const double unit = limb.upper + limb.lower;
  const double scale = unit + limb.end_offset.norm();
  if (has_pose && f.moderate) {
    const LimbPose pose = ForwardKinematics(limb, sol.config);
    const Eigen::Vector3d point = goal.for_effector ? pose.effector : pose.end;
    const double err = (point - goal.position).norm();
    FUZZ_CHECK(err <= 1e-9 * scale, "FK misses the goal by %.3g (scale %.3g), status %s", err,
               scale, ToString(sol.status));
    if (goal.has_orientation) {
      const double angle = AngleBetween(pose.end_rotation.normalized(), goal.orientation);
      FUZZ_CHECK(angle <= 1e-7, "FK end orientation off by %.3g rad", angle);
    }
    if (options.check_limits) {
      const LimitCheck check = CheckLimits(limb.limits, sol.config);
      if (sol.status == LimbStatus::kReached) {
        FUZZ_CHECK(check.ok(), "reached but %s is violated by %.3g", ToString(check.joint),
                   check.margin);
      } else {
        FUZZ_CHECK(!check.ok() && check.joint == sol.joint && check.margin == sol.margin &&
                       sol.margin > 0,
                   "joint_limit %s %.17g but CheckLimits says %s %.17g", ToString(sol.joint),
                   sol.margin, ToString(check.joint), check.margin);
      }
    }
    // SwivelOf inverts eq. 1 when the mid joint is off the base-end axis.
    if (f.plain) {
      const Eigen::Vector3d n = pose.end.normalized();
      const double r = (pose.mid - pose.mid.dot(n) * n).norm();
      double phi = 0;
      if (r > 1e-6 * unit && SwivelOf(limb, sol.config, &phi)) {
        // phi - swivel rounds to the ulp of a large swivel (0.06 rad at 5.7e14).
        // Near full extension or the fold eq. 2's acos is ill-conditioned: the
        // mid joint is off by ~sqrt(eps) (upper + lower), so by that over r in
        // angle (1.7e-6 rad at r = 2.7e-6 (upper + lower)).
        // Near the y axis the swivel frame's u (eq. 1) turns by |de| / axis
        // for a move de of the end off the goal, axis being the end's distance
        // from y: FK's end rounds by ~eps (upper + lower), 2.2e-6 rad at
        // axis 1.4e-10 for upper + lower 2.5 (corpus crash-swivelof-near-y-axis).
        const double d = std::abs(WrapAngle(phi - swivel));
        const double eps = std::numeric_limits<double>::epsilon();
        const double axis = std::hypot(pose.end.x(), pose.end.z());
        const double tolerance = 1e-6 + 4 * eps * std::abs(swivel) +
                                 4 * std::sqrt(eps) * unit / r + 8 * eps * unit / axis;
        FUZZ_CHECK(d <= tolerance, "SwivelOf gives %.17g for swivel %.17g (r %.3g, tolerance %.3g)",
                   phi, swivel, r, tolerance);
      }
    }
  }

  if (unreachable) FUZZ_CHECK(sol.margin > 0, "unreachable with margin %.17g", sol.margin);
  if (!f.plain || !f.moderate) return;
  const double len = f.e.norm();
  const double far = len - unit;
  const double near = std::abs(limb.upper - limb.lower) - len;
  if (sol.status == LimbStatus::kUnreachableFar) {
    FUZZ_CHECK(std::abs(sol.margin - far) <= 1e-9 * (len + unit), "far margin %.17g vs %.17g",
               sol.margin, far);
  }
  if (sol.status == LimbStatus::kUnreachableNear) {
    FUZZ_CHECK(std::abs(sol.margin - near) <= 1e-9 * unit, "near margin %.17g vs %.17g",
               sol.margin, near);
  }
  if (unreachable && options.closest_if_unreachable) {
    // The closest pose points the end joint along the goal's direction.
    const LimbPose pose = ForwardKinematics(limb, sol.config);
    const double cos_angle = pose.end.normalized().dot(f.e / len);
    FUZZ_CHECK(cos_angle >= 1.0 - 1e-9, "closest pose points away (cos %.17g)", cos_angle);
    if (sol.status == LimbStatus::kUnreachableFar) {
      FUZZ_CHECK(std::abs(pose.end.norm() - unit) <= 1e-9 * unit,
                 "closest far pose not extended: %.17g of %.17g", pose.end.norm(), unit);
    }
  }
  const double axis = std::hypot(f.e.x(), f.e.z());
  if (sol.status == LimbStatus::kDegenerate) {
    FUZZ_CHECK(len <= 2e-9 * unit || axis <= 2e-9 * len,
               "degenerate goal (%.17g, %.17g, %.17g) is neither at the base nor on y", f.e.x(),
               f.e.y(), f.e.z());
  } else if (len > 1e-8 * unit && axis > 1e-8 * len) {
    if (len < unit * (1 - 1e-9) && -near > 1e-9 * unit) {
      FUZZ_CHECK(has_pose, "goal inside the reach gave %s", ToString(sol.status));
    }
  }
}

void CheckSearch(const Limb& limb, const LimbGoal& goal, const SwivelSearch& search,
                 FuzzReader& in) {
  // The predicate refuses a band of swivels.
  const double band_lo = in.Any(-kPi, kPi);
  const double band_hi = band_lo + in.Any(0, 1);
  const bool use_predicate = in.Bool();
  int calls = 0;
  auto refuse_band = [&](const LimbSolution& s) {
    ++calls;
    return !(s.swivel >= band_lo && s.swivel <= band_hi);
  };
  const LimbSolution sol = use_predicate ? SolveWithSearch(limb, goal, search, refuse_band)
                                         : SolveWithSearch(limb, goal, search);
  FUZZ_CHECK(IsFinite(sol.config) && std::isfinite(sol.swivel) && std::isfinite(sol.margin),
             "search output not finite, status %s", ToString(sol.status));
  if (!ValidSearch(search)) {
    FUZZ_CHECK(sol.status == LimbStatus::kInvalidInput && sol.tests == 0,
               "invalid search gave %s with %d tests", ToString(sol.status), sol.tests);
    return;
  }
  FUZZ_CHECK(sol.tests >= 0 && sol.tests <= search.max_tests, "tests %d of %d", sol.tests,
             search.max_tests);
  FUZZ_CHECK(calls <= sol.tests, "predicate called %d times for %d tests",
             calls, sol.tests);
  if (!use_predicate) {
    FUZZ_CHECK(sol.status != LimbStatus::kCollision, "collision without a predicate");
  }
  if (sol.status == LimbStatus::kReached) {
    FUZZ_CHECK(sol.tests >= 1, "reached with %d tests", sol.tests);
    FUZZ_CHECK(sol.swivel >= search.min && sol.swivel <= search.max,
               "swivel %.17g outside [%.17g, %.17g]", sol.swivel, search.min, search.max);
    if (use_predicate) {
      FUZZ_CHECK(!(sol.swivel >= band_lo && sol.swivel <= band_hi),
                 "the predicate refused swivel %.17g", sol.swivel);
    }
    const LimbSolution again = Solve(limb, goal, sol.swivel);
    FUZZ_CHECK(again.status == LimbStatus::kReached && again.config == sol.config,
               "Solve at the search's swivel %.17g gives %s", sol.swivel,
               ToString(again.status));
    CheckSolution(limb, goal, sol.swivel, SolveOptions{}, again);
  }
  if (sol.status == LimbStatus::kJointLimit) {
    FUZZ_CHECK(sol.joint != LimbJoint::kNone && sol.margin >= 0,
               "search joint_limit on %s margin %.17g", ToString(sol.joint), sol.margin);
  }

  // The limit intervals only skip candidates that would fail: same answer.
  SwivelSearch other = search;
  other.use_limit_intervals = !search.use_limit_intervals;
  const LimbSolution alt = use_predicate ? SolveWithSearch(limb, goal, other, refuse_band)
                                         : SolveWithSearch(limb, goal, other);
  FUZZ_CHECK(alt.status == sol.status, "intervals %d: %s, without: %s",
             search.use_limit_intervals, ToString(sol.status), ToString(alt.status));
  // Also when nothing was valid: the same swivel, pose and joint reported.
  FUZZ_CHECK(alt.swivel == sol.swivel && alt.config == sol.config && alt.joint == sol.joint,
             "intervals change the answer (%s): swivel %.17g vs %.17g, joint %s vs %s",
             ToString(sol.status), sol.swivel, alt.swivel, ToString(sol.joint),
             ToString(alt.joint));
}

void CheckIntervals(const Limb& limb, const LimbGoal& goal, const SwivelSearch& search,
                    FuzzReader& in) {
  SwivelIntervalSet set;
  const LimbStatus status = ComputeSwivelIntervals(limb, goal, search, &set);
  FUZZ_CHECK(set.count >= 0 && set.count <= kMaxSwivelIntervals, "count %d", set.count);
  if (status != LimbStatus::kReached) {
    FUZZ_CHECK(set.count == 0, "status %s with %d intervals", ToString(status), set.count);
    return;
  }
  FUZZ_CHECK(ValidSearch(search), "intervals computed for an invalid search");
  for (int i = 0; i < set.count; ++i) {
    const SwivelInterval& it = set.items[static_cast<size_t>(i)];
    FUZZ_CHECK(std::isfinite(it.lo) && std::isfinite(it.hi) && it.lo <= it.hi,
               "interval %d [%.17g, %.17g]", i, it.lo, it.hi);
    FUZZ_CHECK(it.lo >= search.min - 1e-9 && it.hi <= search.max + 1e-9,
               "interval %d [%.17g, %.17g] outside [%.17g, %.17g]", i, it.lo, it.hi, search.min,
               search.max);
    if (i > 0) {
      FUZZ_CHECK(set.items[static_cast<size_t>(i - 1)].hi < it.lo, "intervals %d, %d overlap",
                 i - 1, i);
    }
  }
  // Conservative: every swivel within limits is in the set. Probe the ends,
  // a few points from the input and a regular sweep.
  const int probes = 24;
  for (int k = 0; k <= probes + 4; ++k) {
    double phi = 0;
    if (k < 2) {
      phi = k == 0 ? search.min : search.max;
    } else if (k < 6) {
      phi = search.min + (search.max - search.min) * in.Finite(0, 1);
    } else {
      phi = search.min + (search.max - search.min) * (k - 6) / (probes - 2);
    }
    if (!(phi >= search.min && phi <= search.max)) continue;
    const LimbSolution sol = Solve(limb, goal, phi);
    if (sol.status == LimbStatus::kReached) {
      FUZZ_CHECK(set.Contains(phi),
                 "swivel %.17g is within limits but not in the %d intervals", phi, set.count);
    }
  }
}

// The case being checked, printed when a check fails.
struct Case {
  Limb limb;
  LimbGoal goal;
  double swivel = 0;
  SolveOptions options;
  SwivelSearch search;
} g_case;

void PrintCase() {
  const Case& c = g_case;
  const LimbLimits& l = c.limb.limits;
  std::fprintf(stderr,
               "case: limb %s upper %.17g lower %.17g end_offset (%.17g, %.17g, %.17g)\n"
               "  limits base_swing (%.17g, %.17g) base_twist [%.17g, %.17g] mid_flexion "
               "[%.17g, %.17g] mid_twist [%.17g, %.17g] end_swing (%.17g, %.17g)\n"
               "  goal position (%.17g, %.17g, %.17g) orientation wxyz (%.17g, %.17g, %.17g, "
               "%.17g) has_orientation %d for_effector %d\n"
               "  swivel %.17g check_limits %d closest %d\n"
               "  search initial %.17g min %.17g max %.17g step %.17g growth %.17g max_tests %d "
               "intervals %d\n",
               ToString(c.limb.kind), c.limb.upper, c.limb.lower, c.limb.end_offset.x(),
               c.limb.end_offset.y(), c.limb.end_offset.z(), l.base_swing.rx, l.base_swing.ry,
               l.base_twist.min, l.base_twist.max, l.mid_flexion.min, l.mid_flexion.max,
               l.mid_twist.min, l.mid_twist.max, l.end_swing.rx, l.end_swing.ry,
               c.goal.position.x(), c.goal.position.y(), c.goal.position.z(),
               c.goal.orientation.w(), c.goal.orientation.x(), c.goal.orientation.y(),
               c.goal.orientation.z(), c.goal.has_orientation, c.goal.for_effector, c.swivel,
               c.options.check_limits, c.options.closest_if_unreachable, c.search.initial,
               c.search.min, c.search.max, c.search.step, c.search.growth, c.search.max_tests,
               c.search.use_limit_intervals);
}

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach;
  using namespace reach::fuzz;
  FuzzReader in(data, size);
  g_print_case = PrintCase;
  g_case = Case{};
  const Limb limb = g_case.limb = ReadLimb(in);
  const LimbGoal goal = g_case.goal = ReadGoal(in, limb);
  const double swivel = g_case.swivel = in.Any(-kPi, kPi);
  SolveOptions options;
  const uint8_t flags = in.Byte();
  options.check_limits = (flags & 1) == 0;
  options.closest_if_unreachable = (flags & 2) != 0;
  g_case.options = options;
  g_case.search = ReadSearch(in, limb.kind);
  const SwivelSearch search = g_case.search;
  if (TraceOn()) PrintCase();
  CheckSolution(limb, goal, swivel, options, Solve(limb, goal, swivel, options));

  CheckSearch(limb, goal, search, in);
  CheckIntervals(limb, goal, search, in);

  // SwivelOf of any configuration: false or a finite angle.
  LimbConfig config;
  for (int i = 0; i < 7; ++i) config[i] = in.Any(-kPi, kPi);
  double phi = 12345;
  if (SwivelOf(limb, config, &phi)) {
    FUZZ_CHECK(std::isfinite(phi) && std::abs(phi) <= kPi + 1e-12, "SwivelOf gave %.17g", phi);
  } else {
    FUZZ_CHECK(phi == 12345, "SwivelOf failed but wrote %.17g", phi);
  }
  return 0;
}
