// The swivel search (paper "Automatic Swivel Angle Determination") against an
// exhaustive reference scan, its failure reasons and bounds, and the limit
// intervals against a dense plain check.
#include "reach/ik/swivel_search.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "reach/ik/solve.h"
#include "support/random.h"

namespace reach {
namespace {

using testing::Uniform;

constexpr LimbKind kKinds[] = {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                               LimbKind::kLeftLeg};

// Limits that bind no pose of these tests.
constexpr LimbLimits kLoose{{3, 3}, {-kPi, kPi}, {0, kPi}, {-kPi, kPi}, {3, 3}};

// A random limb with its default limits, lengths in [0.2, 0.45] m.
Limb RandomLimb(std::mt19937_64& rng) {
  const LimbKind kind = kKinds[std::uniform_int_distribution<int>(0, 3)(rng)];
  Limb limb = MakeLimb(kind, Uniform(rng, 0.2, 0.45), Uniform(rng, 0.2, 0.45));
  if (Uniform(rng, 0, 1) < 0.2) limb.end_offset = Eigen::Vector3d(0.01, -0.02, 0.08);
  return limb;
}

// A configuration whose joints lie within `scale` times the limits (scale > 1
// gives configurations that break some of them).
LimbConfig RandomConfig(std::mt19937_64& rng, const LimbLimits& l, double scale) {
  auto in_range = [&](const Range& r) {
    const double mid = 0.5 * (r.min + r.max), half = 0.5 * scale * (r.max - r.min);
    return Uniform(rng, mid - half, mid + half);
  };
  auto in_ellipse = [&](const SwingEllipse& e) {
    const double r = scale * std::sqrt(Uniform(rng, 0, 1)), a = Uniform(rng, -kPi, kPi);
    return Eigen::Vector2d(e.rx * r * std::cos(a), e.ry * r * std::sin(a));
  };
  const Eigen::Vector2d base = in_ellipse(l.base_swing), end = in_ellipse(l.end_swing);
  // Some limbs fully extended: the orbit circle shrinks to a point, yet the
  // base twist (and so the whole pose) still turns with the swivel.
  const double flexion =
      Uniform(rng, 0, 1) < 0.05 ? 0.0 : std::clamp(in_range(l.mid_flexion), 0.05, kPi - 0.05);
  LimbConfig v;
  v << base.x(), base.y(), in_range(l.base_twist), flexion, in_range(l.mid_twist), end.x(),
      end.y();
  return v;
}

// A goal from the forward kinematics of a random configuration: a full pose
// (most), position only, or for the effector.
LimbGoal RandomGoal(std::mt19937_64& rng, const Limb& limb, double scale) {
  const LimbPose pose = ForwardKinematics(limb, RandomConfig(rng, limb.limits, scale));
  LimbGoal goal;
  goal.orientation = pose.end_rotation;
  goal.position = pose.end;
  const double kind = Uniform(rng, 0, 1);
  if (kind < 0.15) {
    goal.has_orientation = false;
  } else if (kind < 0.3) {
    goal.for_effector = true;
    goal.position = pose.effector;
    goal.has_orientation = Uniform(rng, 0, 1) < 0.5;
    if (!goal.has_orientation) {  // the effector point of some other pose
      goal.position = pose.end + 0.9 * (pose.effector - pose.end);
    }
  }
  return goal;
}

// Random search parameters: the default range or a wide one, initial
// anywhere inside (also on the bounds), step 1-6 deg, growth 0 or up to 1 deg.
SwivelSearch RandomSearch(std::mt19937_64& rng, LimbKind kind) {
  SwivelSearch s = DefaultSearch(kind);
  if (Uniform(rng, 0, 1) < 0.3) {
    s.min = Uniform(rng, -kPi, 0);
    s.max = Uniform(rng, 0.5, kPi);
  }
  const double where = Uniform(rng, 0, 1);
  s.initial = where < 0.05   ? s.min
              : where < 0.1  ? s.max
              : where < 0.55 ? DefaultSearch(kind).initial
                             : Uniform(rng, s.min, s.max);
  s.initial = std::clamp(s.initial, s.min, s.max);
  s.step = Deg(Uniform(rng, 1, 6));
  s.growth = Uniform(rng, 0, 1) < 0.5 ? 0.0 : Deg(Uniform(rng, 0, 1));
  s.max_tests = std::uniform_int_distribution<int>(1, 120)(rng);
  return s;
}

// The lattice of the paper's procedure, written out independently of the
// implementation: initial, then + and - offsets k step + growth k (k-1) / 2
// alternating; each side tries its bound once when it passes it (or comes
// within 1e-9 rad of it), then stops.
std::vector<double> Lattice(const SwivelSearch& s) {
  std::vector<double> up, down;
  for (long long k = 1;; ++k) {
    const double kd = static_cast<double>(k);
    const double c = s.initial + (kd * s.step + 0.5 * s.growth * kd * (kd - 1.0));
    if (c >= s.max - 1e-9) {
      if (s.max > (up.empty() ? s.initial : up.back())) up.push_back(s.max);
      break;
    }
    up.push_back(c);
  }
  for (long long k = 1;; ++k) {
    const double kd = static_cast<double>(k);
    const double c = s.initial - (kd * s.step + 0.5 * s.growth * kd * (kd - 1.0));
    if (c <= s.min + 1e-9) {
      if (s.min < (down.empty() ? s.initial : down.back())) down.push_back(s.min);
      break;
    }
    down.push_back(c);
  }
  // Interleave by k; a side that ran out simply stops.
  std::vector<double> all{s.initial};
  for (size_t i = 0; i < std::max(up.size(), down.size()); ++i) {
    if (i < up.size()) all.push_back(up[i]);
    if (i < down.size()) all.push_back(down[i]);
  }
  return all;
}

// A deterministic pseudo-collision: the mid joint must stay out of a sphere
// and (optionally) above a plane, both in the base frame.
struct Obstacle {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = -1;  // < 0: no sphere
  double floor_y = -1e9;
  bool operator()(const Limb& limb, const LimbSolution& s) const {
    const LimbPose pose = ForwardKinematics(limb, s.config);
    return (pose.mid - centre).norm() > radius && pose.mid.y() > floor_y;
  }
};

Obstacle RandomObstacle(std::mt19937_64& rng, const Limb& limb, const LimbGoal& goal) {
  Obstacle o;
  const LimbSolution at = Solve(limb, goal, Uniform(rng, -kPi, kPi), {false, false});
  if (at.status == LimbStatus::kReached) {
    o.centre = ForwardKinematics(limb, at.config).mid;
    o.radius = Uniform(rng, 0.0, 0.25);
  }
  if (Uniform(rng, 0, 1) < 0.3) o.floor_y = Uniform(rng, -0.3, 0.1);
  return o;
}

struct Reference {
  LimbStatus status = LimbStatus::kInvalidInput;
  LimbJoint joint = LimbJoint::kNone;
  double swivel = 0;
  int index = -1;  // of the valid candidate, or -1
  int tried = 0;   // candidates considered (the max_tests prefix of the lattice)
};

// Exhaustive scan: every candidate of the lattice prefix is solved and
// checked; the first valid one wins. With none valid: the most frequent
// reason (ties to the lower enum value), for joint limits the most frequent
// joint (ties to the lower), reported at its first candidate.
template <typename Pred>
Reference ExhaustiveScan(const Limb& limb, const LimbGoal& goal, const SwivelSearch& s,
                         const Pred* pred) {
  Reference ref;
  const std::vector<double> phis = Lattice(s);
  const int n = std::min(static_cast<int>(phis.size()), s.max_tests);
  std::vector<LimbStatus> why(static_cast<size_t>(n));
  std::vector<LimbJoint> joint(static_cast<size_t>(n), LimbJoint::kNone);
  for (int i = 0; i < n; ++i) {
    const LimbSolution sol = Solve(limb, goal, phis[static_cast<size_t>(i)]);
    const bool valid = sol.status == LimbStatus::kReached && (!pred || (*pred)(limb, sol));
    if (valid && ref.index < 0) ref.index = i;
    why[static_cast<size_t>(i)] =
        sol.status == LimbStatus::kReached && !valid ? LimbStatus::kCollision : sol.status;
    joint[static_cast<size_t>(i)] = sol.joint;
  }
  ref.tried = n;
  if (why[0] != LimbStatus::kJointLimit && why[0] != LimbStatus::kReached &&
      why[0] != LimbStatus::kCollision) {
    ref.status = why[0];  // the goal itself fails, at every swivel: no test
    ref.tried = 0;
    return ref;
  }
  if (ref.index >= 0) {
    ref.status = LimbStatus::kReached;
    ref.swivel = phis[static_cast<size_t>(ref.index)];
    return ref;
  }
  int by_status[7] = {}, by_joint[6] = {};
  for (int i = 0; i < n; ++i) {
    ++by_status[static_cast<int>(why[static_cast<size_t>(i)])];
    if (why[static_cast<size_t>(i)] == LimbStatus::kJointLimit) {
      ++by_joint[static_cast<int>(joint[static_cast<size_t>(i)])];
    }
  }
  int best = 0;
  for (int i = 1; i < 7; ++i) best = by_status[i] > by_status[best] ? i : best;
  ref.status = static_cast<LimbStatus>(best);
  int best_joint = 0;
  if (ref.status == LimbStatus::kJointLimit) {
    for (int j = 1; j < 6; ++j) best_joint = by_joint[j] > by_joint[best_joint] ? j : best_joint;
    ref.joint = static_cast<LimbJoint>(best_joint);
  }
  for (int i = 0; i < n; ++i) {
    if (why[static_cast<size_t>(i)] == ref.status &&
        (ref.status != LimbStatus::kJointLimit || joint[static_cast<size_t>(i)] == ref.joint)) {
      ref.swivel = phis[static_cast<size_t>(i)];
      break;
    }
  }
  return ref;
}

TEST(SwivelSearch, DefaultsFollowThePaperForArms) {
  for (const LimbKind kind : {LimbKind::kRightArm, LimbKind::kLeftArm}) {
    const SwivelSearch s = DefaultSearch(kind);
    EXPECT_DOUBLE_EQ(s.initial, Deg(30)) << ToString(kind);
    EXPECT_DOUBLE_EQ(s.min, Deg(-15)) << ToString(kind);
    EXPECT_DOUBLE_EQ(s.max, Deg(130)) << ToString(kind);
    EXPECT_GT(s.step, 0);
    EXPECT_LE(s.max_tests, 80);  // "about less than 40" with growth; 80 at a fixed 2 deg
  }
}

TEST(SwivelSearch, LegDefaultPutsTheKneeForward) {
  // A bent leg reaching below and a little forward of the hip: at the default
  // swivel the knee points forward (body +z) on both sides, and the range
  // keeps it within 60 deg of that.
  for (const LimbKind kind : {LimbKind::kRightLeg, LimbKind::kLeftLeg}) {
    SCOPED_TRACE(ToString(kind));
    const Limb limb = MakeLimb(kind, 0.45, 0.42);
    const SwivelSearch s = DefaultSearch(kind);
    LimbGoal goal;
    goal.has_orientation = false;
    const Eigen::Matrix3d axes = CanonicalAxes(kind);  // canonical -> body
    goal.position = axes.transpose() * Eigen::Vector3d(0, -0.7, 0);
    const LimbSolution sol = Solve(limb, goal, s.initial, {false, false});
    ASSERT_EQ(sol.status, LimbStatus::kReached);
    const Eigen::Vector3d knee = axes * ForwardKinematics(limb, sol.config).mid;
    const Eigen::Vector3d hip_to_ankle = (axes * goal.position).normalized();
    const Eigen::Vector3d off_axis = knee - knee.dot(hip_to_ankle) * hip_to_ankle;
    EXPECT_GT(off_axis.normalized().z(), 1 - 1e-12);  // forward
    EXPECT_NEAR(s.initial - s.min, s.max - s.initial, 1e-12);
    EXPECT_LE(s.max - s.initial, Deg(60) + 1e-12);
  }
}

TEST(SwivelSearch, TriesTheLatticeInThePapersOrder) {
  // Predicate always false: the candidates it sees are the whole lattice.
  const Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.25, -0.2, 0.2);
  goal.has_orientation = false;
  SwivelSearch s = DefaultSearch(LimbKind::kRightArm);
  s.step = Deg(10);
  s.max_tests = 1000;
  std::vector<double> seen;
  auto never = [&](const LimbSolution& sol) {
    seen.push_back(ToDeg(sol.swivel));
    return false;
  };
  // Make every candidate reach within limits so the predicate sees them all.
  Limb loose = limb;
  loose.limits = kLoose;
  for (const bool intervals : {false, true}) {
    seen.clear();
    s.use_limit_intervals = intervals;
    const LimbSolution r = SolveWithSearch(loose, goal, s, never);
    EXPECT_EQ(r.status, LimbStatus::kCollision);
    EXPECT_EQ(r.tests, 16);
    const std::vector<double> expected{30, 40, 20, 50, 10, 60, 0, 70, -10, 80, -15, 90,
                                       100, 110, 120, 130};
    ASSERT_EQ(seen.size(), expected.size());
    for (size_t i = 0; i < seen.size(); ++i) EXPECT_NEAR(seen[i], expected[i], 1e-9) << i;
    EXPECT_DOUBLE_EQ(r.swivel, s.initial);  // reported at the first blocked candidate
  }
}

TEST(SwivelSearch, MatchesExhaustiveScanOnRandomGoals) {
  constexpr uint64_t kSeed = 0x5377697665ULL;
  std::mt19937_64 rng(kSeed);
  int found = 0, failed = 0, passed_through = 0;
  long long tests_plain = 0, tests_intervals = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const Limb limb = RandomLimb(rng);
    const LimbGoal goal = RandomGoal(rng, limb, Uniform(rng, 0.8, 1.4));
    const SwivelSearch base = RandomSearch(rng, limb.kind);
    const Obstacle obstacle = RandomObstacle(rng, limb, goal);
    for (const bool with_predicate : {false, true}) {
      const Obstacle* pred = with_predicate ? &obstacle : nullptr;
      const Reference ref = ExhaustiveScan(limb, goal, base, pred);
      int plain_tests = -1;
      for (const bool intervals : {false, true}) {
        SCOPED_TRACE(::testing::Message() << "seed " << kSeed << " trial " << trial << " "
                                        << ToString(limb.kind) << " predicate " << with_predicate
                                        << " intervals " << intervals);
        SwivelSearch s = base;
        s.use_limit_intervals = intervals;
        int calls = 0;
        auto predicate = [&](const LimbSolution& sol) {
          ++calls;
          return obstacle(limb, sol);
        };
        const LimbSolution r = with_predicate ? SolveWithSearch(limb, goal, s, predicate)
                                              : SolveWithSearch(limb, goal, s);
        ASSERT_EQ(r.status, ref.status);
        if (ref.tried == 0) {  // passed through: no test, no predicate call
          EXPECT_EQ(r.tests, 0);
          EXPECT_EQ(calls, 0);
          ++passed_through;
          continue;
        }
        EXPECT_EQ(r.swivel, ref.swivel);
        EXPECT_LE(r.tests, s.max_tests);
        EXPECT_LE(calls, r.tests);
        EXPECT_TRUE(r.config.allFinite());
        if (r.status == LimbStatus::kJointLimit) {
          EXPECT_EQ(r.joint, ref.joint);
          EXPECT_GT(r.margin, 0);
        }
        if (!intervals) {
          // Plain: one test per candidate up to the answer (all on failure).
          EXPECT_EQ(r.tests, ref.index >= 0 ? ref.index + 1 : ref.tried);
          plain_tests = r.tests;
          tests_plain += r.tests;
        } else {
          EXPECT_LE(r.tests, plain_tests);
          EXPECT_GE(r.tests, 1);
          tests_intervals += r.tests;
        }
        if (r.ok()) {
          // The pose is the plain solve at the answer.
          const LimbSolution again = Solve(limb, goal, r.swivel);
          EXPECT_EQ(again.config, r.config);
        }
      }
      if (ref.status == LimbStatus::kReached) {
        ++found;
      } else {
        ++failed;
      }
    }
  }
  // Both outcomes are exercised, and the intervals save tests overall.
  EXPECT_GT(found, 5000);
  EXPECT_GT(failed, 1000);
  EXPECT_LT(tests_intervals, tests_plain);
  RecordProperty("passed_through", std::to_string(passed_through));
  RecordProperty("tests_plain", std::to_string(tests_plain));
  RecordProperty("tests_intervals", std::to_string(tests_intervals));
}

TEST(SwivelSearch, AllBlockedByOneJointReportsThatJoint) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  limb.limits = kLoose;
  limb.limits.mid_flexion = {0, 0.5};
  LimbConfig config = LimbConfig::Zero();
  config[3] = 1.0;  // needs 1 rad of flexion at every swivel
  LimbGoal goal;
  goal.position = ForwardKinematics(limb, config).end;
  goal.has_orientation = false;
  for (const bool intervals : {false, true}) {
    SwivelSearch s = DefaultSearch(limb.kind);
    s.use_limit_intervals = intervals;
    int calls = 0;
    const LimbSolution r = SolveWithSearch(limb, goal, s, [&](const LimbSolution&) {
      ++calls;
      return true;
    });
    EXPECT_EQ(r.status, LimbStatus::kJointLimit);
    EXPECT_EQ(r.joint, LimbJoint::kMidFlexion);
    EXPECT_NEAR(r.margin, 0.5, 1e-9);
    EXPECT_EQ(r.swivel, s.initial);
    EXPECT_EQ(calls, 0);
    // Plain: every candidate of the range (-14..130 at 2 deg and -15);
    // intervals: the initial one only, the rest are proved out of limits.
    EXPECT_EQ(Lattice(s).size(), 74u);
    EXPECT_EQ(r.tests, intervals ? 1 : 74);
  }

  // Position only: v4 = 0 at every swivel, outside a mid twist range [0.1, 0.2].
  Limb twisty = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  twisty.limits = kLoose;
  twisty.limits.mid_twist = {0.1, 0.2};
  config[3] = 0.5;
  goal.position = ForwardKinematics(twisty, config).end;
  for (const bool intervals : {false, true}) {
    SwivelSearch s = DefaultSearch(twisty.kind);
    s.use_limit_intervals = intervals;
    const LimbSolution r = SolveWithSearch(twisty, goal, s);
    EXPECT_EQ(r.status, LimbStatus::kJointLimit);
    EXPECT_EQ(r.joint, LimbJoint::kMidTwist);
    EXPECT_NEAR(r.margin, 0.1, 1e-12);
  }
}

TEST(SwivelSearch, AllBlockedByThePredicateReportsCollision) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  limb.limits = kLoose;
  LimbConfig config;
  config << 0.3, 0.2, 0.1, 1.2, 0.2, 0.1, 0.05;
  LimbGoal goal;
  const LimbPose pose = ForwardKinematics(limb, config);
  goal.position = pose.end;
  goal.orientation = pose.end_rotation;
  for (const bool intervals : {false, true}) {
    SwivelSearch s = DefaultSearch(limb.kind);
    s.use_limit_intervals = intervals;
    int calls = 0;
    const LimbSolution r = SolveWithSearch(limb, goal, s, [&](const LimbSolution& sol) {
      ++calls;
      EXPECT_EQ(sol.status, LimbStatus::kReached);
      return false;
    });
    EXPECT_EQ(r.status, LimbStatus::kCollision);
    EXPECT_EQ(r.joint, LimbJoint::kNone);
    EXPECT_EQ(calls, 74);  // every candidate, each once
    EXPECT_EQ(r.tests, 74);
    // The pose is the first collided candidate's, a valid solve.
    const LimbSolution at = Solve(limb, goal, r.swivel);
    EXPECT_EQ(at.status, LimbStatus::kReached);
    EXPECT_EQ(at.config, r.config);
  }
}

TEST(SwivelSearch, RespectsMaxTests) {
  Limb limb = MakeLimb(LimbKind::kLeftArm, 0.3, 0.26);
  limb.limits = kLoose;
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.3, 0.1, 0.25);
  goal.has_orientation = false;
  for (const int max_tests : {1, 2, 5, 39}) {
    SwivelSearch s = DefaultSearch(limb.kind);
    s.step = Deg(0.01);  // a lattice far longer than max_tests
    s.max_tests = max_tests;
    int calls = 0;
    const LimbSolution r = SolveWithSearch(limb, goal, s, [&](const LimbSolution&) {
      ++calls;
      return false;
    });
    EXPECT_EQ(r.status, LimbStatus::kCollision);
    EXPECT_EQ(r.tests, max_tests);
    EXPECT_EQ(calls, max_tests);
  }
}

TEST(SwivelSearch, GoalFailuresPassThroughAtOnce) {
  const Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  struct Case {
    Eigen::Vector3d position;
    Eigen::Quaterniond orientation;
    LimbStatus expected;
  };
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {{0.7, 0, 0}, id, LimbStatus::kUnreachableFar},
      {{0.01, 0, 0.02}, id, LimbStatus::kUnreachableNear},
      {{0, 0, 0}, id, LimbStatus::kDegenerate},
      {{0, 0.4, 0}, id, LimbStatus::kDegenerate},
      {{nan, 0.1, 0.2}, id, LimbStatus::kInvalidInput},
      {{0.2, 0.1, 0.2}, Eigen::Quaterniond(2, 0, 0, 0), LimbStatus::kInvalidInput},
  };
  for (const Case& c : cases) {
    for (const bool intervals : {false, true}) {
      SCOPED_TRACE(::testing::Message() << ToString(c.expected) << " intervals " << intervals);
      LimbGoal goal;
      goal.position = c.position;
      goal.orientation = c.orientation;
      SwivelSearch s = DefaultSearch(limb.kind);
      s.use_limit_intervals = intervals;
      int calls = 0;
      const LimbSolution r = SolveWithSearch(limb, goal, s, [&](const LimbSolution&) {
        ++calls;
        return true;
      });
      EXPECT_EQ(r.status, c.expected);
      EXPECT_EQ(r.tests, 0);
      EXPECT_EQ(calls, 0);
      EXPECT_TRUE(r.config.allFinite());
      SwivelIntervalSet set;
      set.count = 3;
      EXPECT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), c.expected);
      EXPECT_EQ(set.count, 0);
    }
  }
}

TEST(SwivelSearch, InvalidSearchParametersAreInvalidInput) {
  const Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.2, -0.2, 0.2);
  goal.has_orientation = false;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<SwivelSearch> bad;
  auto with = [&](auto edit) {
    SwivelSearch s = DefaultSearch(limb.kind);
    edit(s);
    bad.push_back(s);
  };
  with([&](SwivelSearch& s) { s.initial = nan; });
  with([&](SwivelSearch& s) { s.min = -inf; });
  with([&](SwivelSearch& s) { s.max = nan; });
  with([&](SwivelSearch& s) { s.step = 0; });
  with([&](SwivelSearch& s) { s.step = -Deg(2); });
  with([&](SwivelSearch& s) { s.step = inf; });
  with([&](SwivelSearch& s) { s.growth = -0.1; });
  with([&](SwivelSearch& s) { s.growth = nan; });
  with([&](SwivelSearch& s) { s.max_tests = 0; });
  with([&](SwivelSearch& s) { std::swap(s.min, s.max); });
  with([&](SwivelSearch& s) { s.initial = s.max + 1e-9; });  // outside: not clamped
  with([&](SwivelSearch& s) { s.initial = s.min - 1; });
  with([&](SwivelSearch& s) { s.min = -2 * kMaxSearchSwivel; });  // ends beyond the bound
  with([&](SwivelSearch& s) { s.initial = s.max = 2 * kMaxSearchSwivel; });
  for (size_t i = 0; i < bad.size(); ++i) {
    for (const bool intervals : {false, true}) {
      bad[i].use_limit_intervals = intervals;
      const LimbSolution r = SolveWithSearch(limb, goal, bad[i]);
      EXPECT_EQ(r.status, LimbStatus::kInvalidInput) << "case " << i;
      EXPECT_EQ(r.tests, 0) << "case " << i;
      SwivelIntervalSet set;
      EXPECT_EQ(ComputeSwivelIntervals(limb, goal, bad[i], &set), LimbStatus::kInvalidInput)
          << "case " << i;
    }
  }
  // A one-point range is valid: one candidate.
  SwivelSearch point = DefaultSearch(limb.kind);
  point.min = point.max = point.initial;
  const LimbSolution r = SolveWithSearch(limb, goal, point, [](const LimbSolution&) {
    return false;
  });
  EXPECT_EQ(r.status, LimbStatus::kCollision);
  EXPECT_EQ(r.tests, 1);
}

TEST(SwivelIntervalSet, ContainsClosedIntervals) {
  SwivelIntervalSet set;
  EXPECT_FALSE(set.Contains(0));
  set.items[0] = {-1, -0.5};
  set.items[1] = {0.25, 0.25};
  set.items[2] = {1, 2};
  set.count = 3;
  EXPECT_TRUE(set.Contains(-1));
  EXPECT_TRUE(set.Contains(-0.75));
  EXPECT_TRUE(set.Contains(-0.5));
  EXPECT_FALSE(set.Contains(-0.4999));
  EXPECT_TRUE(set.Contains(0.25));
  EXPECT_FALSE(set.Contains(0.2500001));
  EXPECT_TRUE(set.Contains(2));
  EXPECT_FALSE(set.Contains(2.0000001));
  EXPECT_FALSE(set.Contains(-1.0000001));
  EXPECT_FALSE(set.Contains(std::numeric_limits<double>::quiet_NaN()));
}

// Plain validity of the solve at phi: reached within limits.
bool PlainValid(const Limb& limb, const LimbGoal& goal, double phi) {
  return Solve(limb, goal, phi).status == LimbStatus::kReached;
}

double DistanceToBound(const SwivelIntervalSet& set, double phi) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < set.count; ++i) {
    d = std::min({d, std::abs(phi - set.items[static_cast<size_t>(i)].lo),
                  std::abs(phi - set.items[static_cast<size_t>(i)].hi)});
  }
  return d;
}

TEST(SwivelIntervals, AreConservativeAndTightOnRandomGoals) {
  constexpr uint64_t kSeed = 0x496e74657276ULL;
  constexpr double kTight = 1e-9;  // rad: disagreement allowed this close to a bound
  std::mt19937_64 rng(kSeed);
  int goals = 0, nonempty = 0, partial = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Limb limb = RandomLimb(rng);
    const LimbGoal goal = RandomGoal(rng, limb, Uniform(rng, 0.8, 1.3));
    SwivelSearch s = DefaultSearch(limb.kind);
    if (trial % 2 == 1) {  // the whole circle and more
      s.min = -kPi - 0.5;
      s.max = kPi + 0.5;
      s.initial = 0;
    }
    SwivelIntervalSet set;
    const LimbStatus status = ComputeSwivelIntervals(limb, goal, s, &set);
    if (status != LimbStatus::kReached) continue;
    ++goals;
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << " trial " << trial << " "
                                    << ToString(limb.kind));
    // Sorted, disjoint, within the range.
    for (int i = 0; i < set.count; ++i) {
      const SwivelInterval& it = set.items[static_cast<size_t>(i)];
      ASSERT_LE(it.lo, it.hi);
      ASSERT_GE(it.lo, s.min);
      ASSERT_LE(it.hi, s.max);
      if (i > 0) {
        ASSERT_GT(it.lo, set.items[static_cast<size_t>(i - 1)].hi);
      }
    }
    if (set.count > 0) ++nonempty;
    // Dense scan, plus points just inside and outside every bound.
    std::vector<double> phis;
    constexpr int kScan = 1200;
    for (int k = 0; k <= kScan; ++k) phis.push_back(s.min + (s.max - s.min) * k / kScan);
    for (int i = 0; i < set.count; ++i) {
      for (const double b : {set.items[static_cast<size_t>(i)].lo,
                             set.items[static_cast<size_t>(i)].hi}) {
        for (const double d : {-1e-6, -1e-8, -3e-9, 3e-9, 1e-8, 1e-6}) {
          if (b + d >= s.min && b + d <= s.max) phis.push_back(b + d);
        }
      }
    }
    int valid = 0, invalid = 0;
    for (const double phi : phis) {
      const bool plain = PlainValid(limb, goal, phi);
      const bool in = set.Contains(phi);
      (plain ? valid : invalid)++;
      // Conservative: never excludes a valid swivel.
      if (plain) {
        ASSERT_TRUE(in) << "phi " << phi << " excluded but valid";
      }
      // Tight: includes an invalid one only at a bound.
      if (in && !plain) {
        ASSERT_LT(DistanceToBound(set, phi), kTight) << "phi " << phi << " included but invalid";
      }
    }
    if (valid > 0 && invalid > 0) ++partial;
  }
  // The goals exercise sets that are empty, whole and in between.
  RecordProperty("goals", std::to_string(goals));
  RecordProperty("partial", std::to_string(partial));
  RecordProperty("empty", std::to_string(goals - nonempty));
  EXPECT_GT(goals, 700);
  EXPECT_GT(partial, 200);
  EXPECT_GT(goals - nonempty, 30);
}

TEST(SwivelIntervals, EmptyWhenTheFlexionIsOutOfLimits) {
  Limb limb = MakeLimb(LimbKind::kRightLeg, 0.45, 0.42);
  limb.limits.mid_flexion = {0, 0.3};
  LimbConfig config = LimbConfig::Zero();
  config[3] = 1.0;
  LimbGoal goal;
  goal.position = ForwardKinematics(limb, config).end;
  goal.has_orientation = false;
  SwivelIntervalSet set;
  EXPECT_EQ(ComputeSwivelIntervals(limb, goal, DefaultSearch(limb.kind), &set),
            LimbStatus::kReached);
  EXPECT_EQ(set.count, 0);
}

TEST(SwivelIntervals, WholeRangeWithoutLimitsThatBind) {
  Limb limb = MakeLimb(LimbKind::kLeftArm, 0.3, 0.26);
  limb.limits = {{2.5, 2.9}, {-kPi, kPi}, {0, kPi}, {-kPi, kPi}, {2.9, 2.5}};
  LimbConfig config;
  config << 0.2, 0.3, 0.1, 1.0, 0.1, 0.2, 0.1;
  const LimbPose pose = ForwardKinematics(limb, config);
  LimbGoal goal;
  goal.position = pose.end;
  goal.orientation = pose.end_rotation;
  const SwivelSearch s = DefaultSearch(limb.kind);
  SwivelIntervalSet set;
  ASSERT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kReached);
  ASSERT_EQ(set.count, 1);
  EXPECT_EQ(set.items[0].lo, s.min);
  EXPECT_EQ(set.items[0].hi, s.max);
}

// The same input through the search: its joint_limit answer carries that margin.
TEST(SolveWithSearch, JointLimitMarginIsFiniteForATinySemiAxis) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  limb.limits.base_swing = {1.7453292519943295, 1e-300};
  limb.limits.base_twist = {-1.5707963267948966, 3.1415926535897931};
  limb.limits.mid_flexion = {0, 0};
  limb.limits.end_swing = {1.3089969389957472, 1.1772407365705294e-104};
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0, 4.0901082867476709e-05, -0.55999999850634041);
  goal.orientation = Eigen::Quaterniond(3.6518824013169694e-05, -0.99999999933318773, 0, 0);
  ASSERT_TRUE(IsUnit(goal.orientation));
  for (bool intervals : {true, false}) {
    SCOPED_TRACE(intervals ? "with intervals" : "without intervals");
    SwivelSearch search = DefaultSearch(LimbKind::kRightArm);
    search.use_limit_intervals = intervals;
    const LimbSolution sol = SolveWithSearch(limb, goal, search);
    EXPECT_EQ(sol.status, LimbStatus::kJointLimit);
    EXPECT_EQ(sol.joint, LimbJoint::kBaseSwing);
    EXPECT_TRUE(std::isfinite(sol.margin)) << sol.margin;
    EXPECT_GT(sol.margin, 0);
  }
}

// The default arm, a position-only goal in the y-z plane where the base
// swing meets its limit tangentially at swivel 0. Over [0, 2 pi] a set that
// holds 2 pi (the same pose) holds 0 too, where Solve is within limits, so a
// search starting there skips no valid swivel
// (corpus/ik_solve/crash-intervals-drop-range-end).
TEST(ComputeSwivelIntervals, AFullTurnHoldsBothEndsWhenItHoldsOne) {
  const Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  SwivelSearch search = DefaultSearch(LimbKind::kRightArm);
  search.min = 0;
  search.max = 2 * kPi;
  search.initial = kPi;
  // The fuzz input's goal, then goals in and near the y-z plane around it,
  // where the limits are met tangentially at swivel 0.
  std::vector<Eigen::Vector3d> goals = {
      {2.3713714109262034e-315, -0.55875968839932855, -0.037250645893288553}};
  const uint64_t seed = 11;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> y(-0.56, -0.2), z(-0.3, 0.3);
  for (int i = 0; i < 2000; ++i) {
    const double x = i % 3 == 0 ? 0.0 : (i % 3 == 1 ? 1e-300 : -4e-320);
    goals.emplace_back(x, y(rng), z(rng));
  }
  int both = 0;
  for (const Eigen::Vector3d& position : goals) {
    SCOPED_TRACE(::testing::Message() << "seed 11 goal " << position.transpose());
    LimbGoal goal;
    goal.position = position;
    goal.for_effector = true;
    SwivelIntervalSet set;
    if (ComputeSwivelIntervals(limb, goal, search, &set) != LimbStatus::kReached) continue;
    for (const double phi : {0.0, 2 * kPi}) {
      if (Solve(limb, goal, phi).status == LimbStatus::kReached) {
        EXPECT_TRUE(set.Contains(phi)) << "swivel " << phi << " is within limits";
      }
    }
    EXPECT_EQ(set.Contains(0.0), set.Contains(2 * kPi));
    both += set.Contains(0.0) ? 1 : 0;
  }
  EXPECT_GT(both, 100);  // the ends are valid often enough for the check to mean something
}

// With a semi-axis of 1e-300 the interval scan's curvature bound overflows
// and no cell settles: halving each down to 1e-10 rad would take billions of
// evaluations. The scan keeps what its budget cannot settle, so it ends and
// stays conservative (corpus/ik_solve/timeout-tiny-semi-axis-scan).
TEST(ComputeSwivelIntervals, TinySemiAxesEndAndKeepEveryValidSwivel) {
  for (const double r : {1e-300, 1e-150, 1e-9}) {
    SCOPED_TRACE(r);
    Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
    limb.limits.base_swing = {1.2, r};
    LimbGoal goal;
    goal.position = Eigen::Vector3d(0.25, -0.3, 0.2);
    SwivelSearch search = DefaultSearch(LimbKind::kRightArm);
    search.min = -kPi;
    search.max = kPi;
    search.initial = 0;
    SwivelIntervalSet set;
    ASSERT_EQ(ComputeSwivelIntervals(limb, goal, search, &set), LimbStatus::kReached);
    for (int i = 0; i <= 720; ++i) {
      const double phi = -kPi + i * (2 * kPi / 720);
      if (Solve(limb, goal, phi).status == LimbStatus::kReached) {
        EXPECT_TRUE(set.Contains(phi)) << phi;
      }
    }
  }
}

// A limb of two equal bones folded onto a goal 4e-8 from the base with the
// identity orientation. Near phi = pi/2 the end swing is within 1e-8 of pi,
// where the closed form of the mid twist, (M10 - M01, M00 + M11) ~
// cos^2(swing / 2), is all rounding, while the solver's quaternion resolves
// v4 = 0 at pi/2 (valid only within ~1e-8 rad of it). The search with the
// intervals must keep that lattice point and reach the goal, as the one
// without them does (corpus/ik_solve/crash-intervals-exclude-a-valid-swivel).
TEST(SolveWithSearch, IntervalsKeepAValidSwivelWhereTheEndSwingNearsPi) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 2, 2);
  limb.end_offset = Eigen::Vector3d(-0.19843750009276848, 8.9123823220541437e-313, -0.2);
  limb.limits = {{1.7453292519943295, 1},
                 {-1.5707963267948966, 4},
                 {0, 4},
                 {-1.5707963267948966, 1.5707963267948966},
                 {1.3089969389957472, 4}};
  LimbGoal goal;
  goal.position = Eigen::Vector3d(4.0000000000000001e-08, 4.0000000000000001e-300,
                                  3.853712037561723e-321);
  goal.orientation = Eigen::Quaterniond::Identity();
  goal.has_orientation = true;
  SwivelSearch search = DefaultSearch(limb.kind);
  search.initial = 0.52359877559829882;
  search.min = -0.26179938779914941;
  search.max = 2.2689280275926285;
  search.step = 0.034906585039886591;

  const double valid = kPi / 2;  // a lattice point: initial + 30 steps
  ASSERT_EQ(Solve(limb, goal, valid).status, LimbStatus::kReached);
  SwivelIntervalSet set;
  ASSERT_EQ(ComputeSwivelIntervals(limb, goal, search, &set), LimbStatus::kReached);
  EXPECT_TRUE(set.Contains(valid));

  const LimbSolution with = SolveWithSearch(limb, goal, search);
  search.use_limit_intervals = false;
  const LimbSolution without = SolveWithSearch(limb, goal, search);
  ASSERT_EQ(without.status, LimbStatus::kReached);
  EXPECT_EQ(with.status, LimbStatus::kReached);
  EXPECT_EQ(with.swivel, without.swivel);
  EXPECT_EQ(with.config, without.config);
}

// Search ends beyond kMaxSearchSwivel are refused: for a search of the one
// swivel -DBL_MAX the scan's midpoint (lo + hi) / 2 overflows to -Inf, whose
// cos is NaN (corpus/ik_solve/crash-intervals-huge-search-range).
TEST(ComputeSwivelIntervals, RefusesSearchEndsBeyondTheBound) {
  const Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.43938676366194274, 0.1467698981489263, 0.21435040554456289);
  goal.has_orientation = false;
  goal.for_effector = true;
  SwivelSearch search = DefaultSearch(limb.kind);
  search.initial = search.min = search.max = -DBL_MAX;
  search.step = 1;
  search.max_tests = 123;
  ASSERT_EQ(Solve(limb, goal, -DBL_MAX).status, LimbStatus::kReached);
  SwivelIntervalSet set;
  EXPECT_EQ(ComputeSwivelIntervals(limb, goal, search, &set), LimbStatus::kInvalidInput);
  EXPECT_EQ(set.count, 0);
  const LimbSolution sol = SolveWithSearch(limb, goal, search);
  EXPECT_EQ(sol.status, LimbStatus::kInvalidInput);
  EXPECT_EQ(sol.tests, 0);

  // Either end just past the bound is refused; the bound itself is a search.
  const double past = std::nextafter(kMaxSearchSwivel, DBL_MAX);
  for (const double end : {past, -past}) {
    SwivelSearch s = DefaultSearch(limb.kind);
    s.initial = s.min = s.max = end;
    EXPECT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kInvalidInput) << end;
    s.min = std::min(end, 0.0);
    s.max = std::max(end, 0.0);
    s.initial = 0;
    EXPECT_EQ(SolveWithSearch(limb, goal, s).status, LimbStatus::kInvalidInput) << end;
  }
  for (const double end : {kMaxSearchSwivel, -kMaxSearchSwivel}) {
    SwivelSearch s = DefaultSearch(limb.kind);
    s.initial = s.min = s.max = end;
    ASSERT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kReached) << end;
    EXPECT_EQ(set.Contains(end), Solve(limb, goal, end).ok()) << end;
  }
}

// At the bound the intervals stay conservative: their roots are placed by
// ~1.6e5 turns of 2 pi and rounded to doubles of 1e6 (ulp 1.2e-10), which
// the range's pad covers.
TEST(ComputeSwivelIntervals, ConservativeNearTheBound) {
  Limb limb = MakeLimb(LimbKind::kLeftArm, 0.3, 0.26);
  LimbConfig config;
  config << 0.4, -0.3, 0.2, 1.2, 0.3, 0.2, -0.1;
  const LimbPose pose = ForwardKinematics(limb, config);
  LimbGoal goal;
  goal.position = pose.end;
  goal.orientation = pose.end_rotation;
  SwivelSearch s;
  s.max = kMaxSearchSwivel;
  s.min = s.max - 2 * kPi;
  s.initial = s.min;
  SwivelIntervalSet set;
  ASSERT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kReached);
  ASSERT_GT(set.count, 0);
  int valid = 0, invalid = 0;
  for (int k = 0; k <= 4000; ++k) {
    const double phi = s.min + (s.max - s.min) * k / 4000;
    const bool ok = Solve(limb, goal, phi).ok();
    (ok ? valid : invalid)++;
    if (ok) {
      EXPECT_TRUE(set.Contains(phi)) << "phi " << phi;
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_GT(invalid, 0);  // the limits bind: the set has bounds to get right
}

// A goal at full reach whose base twist is -pi/2 - phi, on its bound -pi/2
// at phi = 0, and a search from min = 1e-300. Solve at 1e-300 rounds v2 to
// -pi/2 exactly (within limits), but the bound's root is computed a hair
// below 0, outside the range: the sets are computed over the range widened
// by the pad, so the valid set [root - pad, root] is formed
// (corpus/ik_solve/crash-intervals-bound-at-range-end).
TEST(ComputeSwivelIntervals, KeepAValidSetThatEndsJustOutsideTheRange) {
  const Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  LimbGoal goal;
  goal.position =
      Eigen::Vector3d(2.3713714109262034e-315, -0.55875968839932855, -0.037250645893288553);
  goal.has_orientation = false;
  SwivelSearch s = DefaultSearch(limb.kind);
  s.min = 1e-300;
  ASSERT_EQ(Solve(limb, goal, s.min).status, LimbStatus::kReached);
  ASSERT_EQ(Solve(limb, goal, 1e-9).status, LimbStatus::kJointLimit);  // only the very end
  SwivelIntervalSet set;
  ASSERT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kReached);
  EXPECT_TRUE(set.Contains(s.min));
  ASSERT_EQ(set.count, 1);  // and no more than the end itself
  EXPECT_LT(set.items[0].hi, 1e-9);
}

// A right leg's goal in its x-z plane (y = -2.4e-106) with v3 = pi/2 has
// v2 = 0 at every swivel, on the base twist's lower bound. Solve's v2 and
// the closed form's are both rounding (|v2| < 4e-16) of unrelated signs, so
// the bound's roots fall wherever the closed form's noise crosses 0: the
// twist sets take each bound kTwistSlack wider in value, and keep 1.9516,
// where Solve is within limits (corpus/ik_solve/crash-intervals-exclude-a-swivel-at-1.95).
TEST(ComputeSwivelIntervals, KeepATwistThatRunsAlongItsBound) {
  Limb limb = MakeLimb(LimbKind::kRightLeg, 0.3, 0.26);
  limb.limits = {{1.0471975511965976, 1.9198621771937625},
                 {0, 0.78539816339744828},
                 {0, 3.9373904727253572},
                 {-0.52359877559829882, 0.52359877559829882},
                 {0.52359877559829882, 0.78539816339744828}};
  LimbGoal goal;
  goal.position =
      Eigen::Vector3d(0.26000000000000006, -2.3603700531400247e-106, -0.30000000000000004);
  goal.has_orientation = false;
  goal.for_effector = true;
  SwivelSearch s = DefaultSearch(limb.kind);
  s.initial = 1.5707963267948966;
  s.min = 0.52359877559829882;
  s.max = 2.6179938779914944;
  s.step = 0.034906585039886591;

  const double valid = 1.951595436320932;
  ASSERT_EQ(Solve(limb, goal, valid).status, LimbStatus::kReached);
  SwivelIntervalSet set;
  ASSERT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kReached);
  EXPECT_TRUE(set.Contains(valid));
  // Every swivel whose plain solve is within limits, across the range.
  for (int k = 0; k <= 600; ++k) {
    const double phi = s.min + (s.max - s.min) * k / 600;
    const LimbSolution sol = Solve(limb, goal, phi);
    EXPECT_LT(std::abs(sol.config[2]), 1e-15) << "phi " << phi;  // v2 on its bound
    if (sol.ok()) {
      EXPECT_TRUE(set.Contains(phi)) << "phi " << phi;
    }
  }
  const LimbSolution with = SolveWithSearch(limb, goal, s);
  s.use_limit_intervals = false;
  const LimbSolution without = SolveWithSearch(limb, goal, s);
  EXPECT_EQ(with.status, without.status);
  EXPECT_EQ(with.swivel, without.swivel);
  EXPECT_EQ(with.config, without.config);
}

// The goal of the test above turned to x < 0, which puts v2 at pi at every
// swivel, on a base twist range of [-pi, pi/4]. Which side of the cut atan2
// gives is rounding: Solve's -pi is within limits for swivels in [-2.0,
// -1.13], and the intervals must agree, so a twist range is an arc
// (TwistInRange) and the search answers -1.15 with and without them
// (corpus/ik_solve/crash-twist-at-pi-intervals-change-the-answer).
TEST(ComputeSwivelIntervals, KeepATwistOnItsBoundAtPi) {
  // And with the range's min at -1e300 (crash-twist-at-pi-whole-range-*),
  // beyond kMaxTwistAngle: a range 2 pi wide or wider holds every angle.
  for (const double min : {-kPi, -1e300}) {
    SCOPED_TRACE(::testing::Message() << "base twist min " << min);
    Limb limb = MakeLimb(LimbKind::kRightLeg, 0.3, 0.26);
    limb.limits = {{1.0471975511965976, 1.9198621771937625},
                   {min, 0.78539816339744828},
                   {0, 3.9373904727253572},
                   {-0.52359877559829882, 0.52359877559829882},
                   {0.52359877559829882, 0.78539816339744828}};
    LimbGoal goal;
    goal.position =
        Eigen::Vector3d(-0.25999999999999995, -3.1840816777831187e-17, -0.30000000000000004);
    goal.has_orientation = false;
    goal.for_effector = true;
    SwivelSearch s = DefaultSearch(limb.kind);
    s.initial = 1.5707963267948966;
    s.min = -3.8684709538321371;
    s.max = 2.6179938779914944;
    s.step = 0.034906585039886591;
    s.max_tests = 226;

    SwivelIntervalSet set;
    ASSERT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kReached);
    int reached = 0;
    for (int k = 0; k <= 600; ++k) {
      const double phi = s.min + (s.max - s.min) * k / 600;
      const LimbSolution sol = Solve(limb, goal, phi);
      if (sol.ok()) {
        ++reached;
        // On the cut, as the alias within the range.
        EXPECT_GE(sol.config[2], -kPi) << "phi " << phi;
        EXPECT_NEAR(sol.config[2], -kPi, 1e-14) << "phi " << phi;
        EXPECT_TRUE(set.Contains(phi)) << "phi " << phi;
      }
    }
    EXPECT_GT(reached, 50);
    const LimbSolution with = SolveWithSearch(limb, goal, s);
    s.use_limit_intervals = false;
    const LimbSolution without = SolveWithSearch(limb, goal, s);
    EXPECT_EQ(with.status, LimbStatus::kReached);
    EXPECT_EQ(with.status, without.status);
    EXPECT_EQ(with.swivel, without.swivel);
    EXPECT_EQ(with.config, without.config);
  }
}

// A left leg's oriented goal at exactly full reach whose direction is a
// swing of 0.04 rad about x, and base_swing.rx = 0.04. The mid
// direction is the same at every swivel and sits on the ellipse: Solve's v0
// is 0.04 = rx (eq. 7's left side 1), within limits for swivels in
// [pi/3, 2pi/3], while SwingSet's closed form of G, constant over phi, is a
// rounding above 0: the swing sets take each semi-axis kSwingSlack wider so
// that the intervals keep those swivels
// (corpus/ik_solve/crash-intervals-base-swing-along-its-bound).
TEST(ComputeSwivelIntervals, KeepABaseSwingThatRunsAlongItsBound) {
  Limb limb = MakeLimb(LimbKind::kLeftLeg, 0.47659301722342917, 0.040000000000000001);
  limb.limits = {{0.040000000000000001, 1.9198621771937625},
                 {-0.78539816339744828, 0.69813170079773179},
                 {0, 2.530727415391778},
                 {-0.52359877559829882, 0.52359877559829882},
                 {0.040000000000000001, 0.78539816339744828}};
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0, -0.020658210804229367, 0.51617979790996682);
  goal.orientation = Eigen::Quaterniond(0.99980000666657776, 0.01999866669333308, 0, 0);
  goal.has_orientation = true;
  SwivelSearch s = DefaultSearch(limb.kind);
  s.initial = 1.5707963267948966;
  s.min = 0.52359877559829882;
  s.max = 2.6179938779914944;
  s.step = 0.034906585039886591;

  const double valid = 1.0947974398873521;
  ASSERT_EQ(Solve(limb, goal, valid).status, LimbStatus::kReached);
  SwivelIntervalSet set;
  ASSERT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kReached);
  EXPECT_TRUE(set.Contains(valid));
  int reached = 0;
  for (int k = 0; k <= 600; ++k) {
    const double phi = s.min + (s.max - s.min) * k / 600;
    const LimbSolution sol = Solve(limb, goal, phi);
    const Eigen::Vector2d swing(sol.config[0], sol.config[1]);
    EXPECT_NEAR(EllipseValue(limb.limits.base_swing, swing), 1.0, 1e-14) << "phi " << phi;
    if (sol.ok()) {
      ++reached;
      EXPECT_TRUE(set.Contains(phi)) << "phi " << phi;
    }
  }
  EXPECT_GT(reached, 100);
  // Still tight: the valid swivels are [pi/3, 2pi/3] (the base twist).
  ASSERT_EQ(set.count, 1);
  EXPECT_NEAR(set.items[0].lo, kPi / 3, 1e-9);
  EXPECT_NEAR(set.items[0].hi, 2 * kPi / 3, 1e-9);
}

// The same on the end swing, with no unusual numbers: a right leg with its
// default limits, the goal (0.396, 0, 0.396) at full reach with the identity
// orientation: v6 = -0.785 = -end_swing.ry at every swivel. Solve is within
// limits for swivels in [pi/3, 2pi/3]: the search with the intervals must
// reach the goal as the one without them does
// (corpus/ik_solve/crash-intervals-end-swing-along-its-bound).
TEST(SolveWithSearch, IntervalsKeepAnEndSwingThatRunsAlongItsBound) {
  const Limb limb = MakeLimb(LimbKind::kRightLeg, 0.3, 0.26);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.39597979746446665, 0, 0.39597979746446665);
  goal.orientation = Eigen::Quaterniond::Identity();
  goal.has_orientation = true;
  SwivelSearch s = DefaultSearch(limb.kind);

  SwivelIntervalSet set;
  ASSERT_EQ(ComputeSwivelIntervals(limb, goal, s, &set), LimbStatus::kReached);
  int reached = 0;
  for (int k = 0; k <= 600; ++k) {
    const double phi = s.min + (s.max - s.min) * k / 600;
    const LimbSolution sol = Solve(limb, goal, phi);
    EXPECT_NEAR(sol.config[6], -limb.limits.end_swing.ry, 1e-15) << "phi " << phi;
    if (sol.ok()) {
      ++reached;
      EXPECT_TRUE(set.Contains(phi)) << "phi " << phi;
    }
  }
  EXPECT_GT(reached, 50);  // of ~200 in [pi/3, 2pi/3]: CheckLimits refuses some by rounding
  ASSERT_EQ(set.count, 1);
  EXPECT_NEAR(set.items[0].lo, kPi / 3, 1e-9);
  EXPECT_NEAR(set.items[0].hi, 2 * kPi / 3, 1e-9);

  const LimbSolution with = SolveWithSearch(limb, goal, s);
  s.use_limit_intervals = false;
  const LimbSolution without = SolveWithSearch(limb, goal, s);
  ASSERT_EQ(without.status, LimbStatus::kReached);
  EXPECT_EQ(with.status, without.status);
  EXPECT_EQ(with.swivel, without.swivel);
  EXPECT_EQ(with.config, without.config);
}

// ---------------------------------------------------------------------------
// Conservativeness over random limbs, limits and goals.

// Any limits the solver accepts: semi-axes from tiny to past pi, twist and
// flexion ranges narrow or wide, anywhere in [-4, 4].
LimbLimits RandomLimits(std::mt19937_64& rng) {
  auto axis = [&] {
    return Uniform(rng, 0, 1) < 0.1 ? Uniform(rng, 1e-3, 0.05) : Uniform(rng, 0.05, 4);
  };
  auto range = [&](double lo, double hi) {
    double a = Uniform(rng, lo, hi), b = Uniform(rng, lo, hi);
    if (a > b) std::swap(a, b);
    return Range{a, b};
  };
  LimbLimits l;
  l.base_swing = {axis(), axis()};
  l.base_twist = range(-4, 4);
  l.mid_flexion = Uniform(rng, 0, 1) < 0.5 ? Range{0, 4} : range(0, kPi);
  l.mid_twist = range(-4, 4);
  l.end_swing = {axis(), axis()};
  return l;
}

// A swing of angle near pi (within 10^-k, k in [1, 9]) or anywhere.
Eigen::Vector2d RandomSwing(std::mt19937_64& rng) {
  const double a = Uniform(rng, -kPi, kPi);
  const double r = Uniform(rng, 0, 1) < 0.25 ? kPi - std::pow(10.0, -Uniform(rng, 1, 9))
                                             : Uniform(rng, 0, 3);
  return Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
}

// Folded, extended or bent; a few flexions a hair off a bound.
double RandomFlexion(std::mt19937_64& rng) {
  const double u = Uniform(rng, 0, 1);
  if (u < 0.15) return kPi - std::pow(10.0, -Uniform(rng, 1, 7));
  if (u < 0.25) return std::pow(10.0, -Uniform(rng, 1, 7));
  return Uniform(rng, 0.05, kPi - 0.05);
}

struct RandomCase {
  Limb limb;
  LimbConfig config;  // the goal's pose
  LimbGoal goal;
};

// A random limb (two equal bones half the time, which fold onto the base),
// random limits, and the goal of a random configuration whose swings come
// near pi a quarter of the time. Most limits are then widened to hold that
// configuration, so that the goal has valid swivels for the limits to bound.
RandomCase MakeRandomCase(std::mt19937_64& rng) {
  RandomCase c;
  const LimbKind kind = kKinds[std::uniform_int_distribution<int>(0, 3)(rng)];
  c.limb = MakeLimb(kind, Uniform(rng, 0.1, 2), Uniform(rng, 0.1, 2));
  if (Uniform(rng, 0, 1) < 0.5) c.limb.lower = c.limb.upper;
  if (Uniform(rng, 0, 1) < 0.3) {
    c.limb.end_offset = Eigen::Vector3d(Uniform(rng, -0.2, 0.2), Uniform(rng, -0.2, 0.2),
                                        Uniform(rng, -0.2, 0.2));
  }
  LimbLimits& l = c.limb.limits;
  l = RandomLimits(rng);
  const Eigen::Vector2d base = RandomSwing(rng), end = RandomSwing(rng);
  c.config << base.x(), base.y(), Uniform(rng, -kPi, kPi), RandomFlexion(rng),
      Uniform(rng, -kPi, kPi), end.x(), end.y();
  if (Uniform(rng, 0, 1) < 0.7) {
    auto hold = [&](Range* r, double v) {
      r->min = std::min(r->min, v - Uniform(rng, 0, 0.2));
      r->max = std::max(r->max, v + Uniform(rng, 0, 0.2));
    };
    auto hold_swing = [&](SwingEllipse* e, const Eigen::Vector2d& sw) {
      const double k = std::hypot(sw.x() / e->rx, sw.y() / e->ry) * (1 + Uniform(rng, 0, 0.1));
      if (k > 1) {
        e->rx *= k;
        e->ry *= k;
      }
    };
    hold_swing(&l.base_swing, base);
    hold(&l.base_twist, c.config[2]);
    hold(&l.mid_flexion, c.config[3]);
    hold(&l.mid_twist, c.config[4]);
    hold_swing(&l.end_swing, end);
  }
  const LimbPose pose = ForwardKinematics(c.limb, c.config);
  c.goal.position = pose.end;
  c.goal.orientation = pose.end_rotation.normalized();
  const double what = Uniform(rng, 0, 1);
  if (what < 0.15) {
    c.goal.has_orientation = false;
  } else if (what < 0.3) {
    c.goal.for_effector = true;
    c.goal.position = pose.effector;
    c.goal.has_orientation = Uniform(rng, 0, 1) < 0.5;
  }
  return c;
}

// The case in full, for a failure message.
std::string Describe(const Limb& limb, const LimbGoal& goal, const SwivelSearch& s) {
  const LimbLimits& l = limb.limits;
  char text[1024];
  std::snprintf(text, sizeof(text),
                "%s upper %.17g lower %.17g offset (%.17g, %.17g, %.17g) limits {{%.17g, %.17g}, "
                "{%.17g, %.17g}, {%.17g, %.17g}, {%.17g, %.17g}, {%.17g, %.17g}} goal (%.17g, "
                "%.17g, %.17g) wxyz (%.17g, %.17g, %.17g, %.17g) orientation %d effector %d "
                "search [%.17g, %.17g] from %.17g",
                ToString(limb.kind), limb.upper, limb.lower, limb.end_offset.x(),
                limb.end_offset.y(), limb.end_offset.z(), l.base_swing.rx, l.base_swing.ry,
                l.base_twist.min, l.base_twist.max, l.mid_flexion.min, l.mid_flexion.max,
                l.mid_twist.min, l.mid_twist.max, l.end_swing.rx, l.end_swing.ry,
                goal.position.x(), goal.position.y(), goal.position.z(), goal.orientation.w(),
                goal.orientation.x(), goal.orientation.y(), goal.orientation.z(),
                goal.has_orientation, goal.for_effector, s.min, s.max, s.initial);
  return text;
}

// Searches with and without the intervals and expects the same answer
// (status, swivel, joint); returns the answer with them.
LimbSolution ExpectSameAnswer(const Limb& limb, const LimbGoal& goal, SwivelSearch s) {
  s.use_limit_intervals = true;
  const LimbSolution with = SolveWithSearch(limb, goal, s);
  s.use_limit_intervals = false;
  const LimbSolution without = SolveWithSearch(limb, goal, s);
  SCOPED_TRACE(Describe(limb, goal, s));
  EXPECT_EQ(with.status, without.status);
  EXPECT_EQ(with.swivel, without.swivel);
  EXPECT_EQ(with.joint, without.joint);
  EXPECT_LE(with.tests, without.tests);
  return with;
}

TEST(SwivelIntervals, ContainEverySwivelWithinRandomLimits) {
  constexpr uint64_t kSeed = 0x436f6e73657276ULL;
  constexpr int kScan = 400;
  std::mt19937_64 rng(kSeed);
  int goals = 0, partial = 0, singular = 0;
  for (int trial = 0; trial < 2500; ++trial) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << " trial " << trial);
    const RandomCase c = MakeRandomCase(rng);
    const Limb& limb = c.limb;
    const LimbGoal& goal = c.goal;
    const LimbConfig& config = c.config;
    const bool near_pi =
        std::hypot(config[0], config[1]) > 3 || std::hypot(config[5], config[6]) > 3;
    SwivelSearch s = DefaultSearch(limb.kind);
    const double range = Uniform(rng, 0, 1);
    if (range < 0.3) {  // more than a full turn: WrapTurns
      s.min = Uniform(rng, -2 * kPi, -kPi);
      s.max = Uniform(rng, kPi, 2 * kPi);
    } else if (range < 0.6) {
      s.min = Uniform(rng, -kPi, 0);
      s.max = Uniform(rng, 0, kPi);
    }
    if (Uniform(rng, 0, 1) < 0.2) {  // anywhere up to the bound, where ulps are 1e-10
      const double shift = Uniform(rng, -kMaxSearchSwivel - s.min, kMaxSearchSwivel - s.max);
      s.min += shift;
      s.max += shift;
    }
    s.initial = Uniform(rng, s.min, s.max);
    SwivelIntervalSet set;
    if (ComputeSwivelIntervals(limb, goal, s, &set) != LimbStatus::kReached) continue;
    ++goals;
    for (int i = 0; i < set.count; ++i) {
      const SwivelInterval& it = set.items[static_cast<size_t>(i)];
      ASSERT_LE(it.lo, it.hi);
      ASSERT_GE(it.lo, s.min);
      ASSERT_LE(it.hi, s.max);
      if (i > 0) {
        ASSERT_GT(it.lo, set.items[static_cast<size_t>(i - 1)].hi);
      }
    }
    // A fine scan, points just outside the bounds, and the generating pose's
    // own swivel (near-pi swings are valid only within ~1e-8 rad of it) and
    // points around it.
    std::vector<double> phis;
    for (int k = 0; k <= kScan; ++k) {
      phis.push_back(std::min(s.max, s.min + (s.max - s.min) * k / kScan));  // no ulp past max
    }
    // Just outside each bound (by an ulp up to 1e-9 rad): invalid unless the
    // bound is off by more than its pad.
    for (int i = 0; i < set.count; ++i) {
      const SwivelInterval& it = set.items[static_cast<size_t>(i)];
      for (const double d : {0.0, 1e-11, 1e-10, 3e-10, 1e-9}) {
        const double below = std::nextafter(it.lo - d, -DBL_MAX);
        const double above = std::nextafter(it.hi + d, DBL_MAX);
        if (below >= s.min) phis.push_back(below);
        if (above <= s.max) phis.push_back(above);
      }
    }
    double own = 0;
    if (SwivelOf(limb, config, &own)) {
      for (const double turn : {-2 * kPi, 0.0, 2 * kPi}) {
        for (const double d : {0.0, -1e-9, 1e-9, -1e-7, 1e-7, -1e-5, 1e-5}) {
          if (own + turn + d >= s.min && own + turn + d <= s.max) phis.push_back(own + turn + d);
        }
      }
    }
    int valid = 0, invalid = 0;
    for (const double phi : phis) {
      const LimbSolution sol = Solve(limb, goal, phi);
      if (sol.ok()) {
        ++valid;
        ASSERT_TRUE(set.Contains(phi))
            << "phi " << phi << " is within limits but excluded; config "
            << sol.config.transpose() << "\n" << Describe(limb, goal, s);
      } else {
        ++invalid;
      }
    }
    if (valid > 0 && invalid > 0) ++partial;
    if (near_pi && valid > 0) ++singular;
  }
  RecordProperty("goals", std::to_string(goals));
  RecordProperty("partial", std::to_string(partial));
  RecordProperty("singular", std::to_string(singular));
  // Most goals are analysed, many with limits that bind on part of the range,
  // and swings past kBetaCap are well represented.
  EXPECT_GT(goals, 2000);
  EXPECT_GT(partial, 400);
  EXPECT_GT(singular, 500);
}

// A swing (v0, v1 or v5, v6) that a goal at full reach needs at every swivel,
// and an ellipse through it: about x or y alone with that semi-axis equal
// to the swing, a circle of its radius, or any ellipse scaled onto it. Swing
// angles from 1e-6 to 2.9 rad.
Eigen::Vector2d SwingOnItsBound(std::mt19937_64& rng, SwingEllipse* e) {
  const double r = std::pow(10.0, Uniform(rng, -6, std::log10(2.9)));
  const double a = Uniform(rng, -kPi, kPi);
  const double sign = Uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
  const double u = Uniform(rng, 0, 1);
  if (u < 0.25) {
    *e = {r, Uniform(rng, 0.05, 3)};
    return Eigen::Vector2d(sign * r, 0);
  }
  if (u < 0.5) {
    *e = {Uniform(rng, 0.05, 3), r};
    return Eigen::Vector2d(0, sign * r);
  }
  const Eigen::Vector2d sw(r * std::cos(a), r * std::sin(a));
  if (u < 0.65) {
    *e = {r, r};
    return sw;
  }
  *e = {Uniform(rng, 0.05, 3), Uniform(rng, 0.05, 3)};
  const double k = std::sqrt(EllipseValue(*e, sw));
  e->rx *= k;
  e->ry *= k;
  return sw;
}

// The class of crash-intervals-{base,end}-swing-along-its-bound: at full
// reach (v3 = 0) the mid direction and the end's swing are the same at every
// swivel, and here one or both sit on their ellipse, so CheckLimits accepts
// or refuses each swivel by rounding alone. The other limits hold every
// swivel. Conservative: every swivel Solve accepts is in the intervals.
// Tight: with the ellipse 1e-10 rad narrower (more for tiny ones) no swivel
// is kept.
TEST(SwivelIntervals, KeepASwingThatRunsAlongItsBoundAtFullReach) {
  constexpr uint64_t kSeed = 0x5377696e67ULL;
  std::mt19937_64 rng(kSeed);
  int goals = 0, accepted = 0, refused = 0;
  for (int trial = 0; trial < 600; ++trial) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << " trial " << trial);
    const LimbKind kind = kKinds[std::uniform_int_distribution<int>(0, 3)(rng)];
    Limb limb = MakeLimb(kind, Uniform(rng, 0.1, 2), Uniform(rng, 0.1, 2));
    LimbLimits& l = limb.limits;
    l = {{3.5, 3.5}, {-4, 4}, {0, 4}, {-4, 4}, {3.5, 3.5}};
    const int which = std::uniform_int_distribution<int>(0, 2)(rng);  // base, end, both
    Eigen::Vector2d base(Uniform(rng, -1, 1), Uniform(rng, -1, 1));
    Eigen::Vector2d end(Uniform(rng, -1, 1), Uniform(rng, -1, 1));
    if (which != 1) base = SwingOnItsBound(rng, &l.base_swing);
    if (which != 0) end = SwingOnItsBound(rng, &l.end_swing);
    LimbConfig config;
    config << base.x(), base.y(), Uniform(rng, -kPi, kPi), 0, Uniform(rng, -kPi, kPi), end.x(),
        end.y();
    const LimbPose pose = ForwardKinematics(limb, config);
    // FK's end lands on |e| = upper + lower only to rounding, and one ulp
    // short of it already bends the limb by ~1e-8: past it by less than
    // Solve's kReachSlack, the goal is solved at v3 = 0 exactly.
    LimbGoal goal;
    goal.position = pose.end * (1 + 4e-13);
    goal.orientation = pose.end_rotation.normalized();
    goal.has_orientation = true;
    SwivelSearch s = DefaultSearch(limb.kind);
    if (trial % 2 == 1) {
      s.min = -kPi - 0.5;
      s.max = kPi + 0.5;
      s.initial = Uniform(rng, s.min, s.max);
    }
    SwivelIntervalSet set;
    if (ComputeSwivelIntervals(limb, goal, s, &set) != LimbStatus::kReached) continue;
    ++goals;
    SCOPED_TRACE(Describe(limb, goal, s));
    for (int k = 0; k <= 200; ++k) {
      const double phi = s.min + (s.max - s.min) * k / 200;
      const LimbSolution sol = Solve(limb, goal, phi);
      if (sol.ok()) {
        ++accepted;
        ASSERT_TRUE(set.Contains(phi)) << "phi " << phi << " is within limits but excluded";
      } else {
        ++refused;
        ASSERT_EQ(sol.status, LimbStatus::kJointLimit) << "phi " << phi;
        ASSERT_EQ(sol.config[3], 0.0);
      }
    }
    // Narrower by 1e-10 rad, and by pz's resolution in angle below 1e-5 rad
    // (an ulp of cos b near 1 is ~1e-16 / b in b, and the sets read b <= rmin
    // from pz >= cos(rmin)).
    Limb narrower = limb;
    SwingEllipse& e = which != 1 ? narrower.limits.base_swing : narrower.limits.end_swing;
    const double d = 1e-10 + 1e-15 / std::min(e.rx, e.ry);
    e.rx -= d;
    e.ry -= d;
    ASSERT_EQ(ComputeSwivelIntervals(narrower, goal, s, &set), LimbStatus::kReached);
    EXPECT_EQ(set.count, 0) << "[" << set.items[0].lo << ", " << set.items[0].hi << "]";
  }
  RecordProperty("goals", std::to_string(goals));
  RecordProperty("accepted", std::to_string(accepted));
  RecordProperty("refused", std::to_string(refused));
  // Most goals are solved at full reach, and CheckLimits goes both ways.
  EXPECT_GT(goals, 500);
  EXPECT_GT(accepted, 10000);
  EXPECT_GT(refused, 10000);
}

// The search gives the same answer (status, swivel, first violated joint)
// with and without the intervals, on the same random cases.
TEST(SolveWithSearch, IntervalsChangeNoAnswerWithinRandomLimits) {
  constexpr uint64_t kSeed = 0x53616d65ULL;
  std::mt19937_64 rng(kSeed);
  int reached = 0, limited = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << " trial " << trial);
    const RandomCase c = MakeRandomCase(rng);
    const Limb& limb = c.limb;
    const LimbGoal& goal = c.goal;
    SwivelSearch s = DefaultSearch(limb.kind);
    s.min = Uniform(rng, -kPi, 0);
    s.max = Uniform(rng, 0, kPi);
    s.initial = Uniform(rng, s.min, s.max);
    s.step = Deg(Uniform(rng, 0.5, 4));
    s.max_tests = 200;
    // Half the time the generating swivel is a lattice point past the
    // initial one (near-pi swings are valid only within ~1e-8 rad of it).
    double own = 0;
    if (Uniform(rng, 0, 1) < 0.5 && SwivelOf(limb, c.config, &own) && own >= s.min &&
        own <= s.max) {
      const double before = own - std::uniform_int_distribution<int>(1, 6)(rng) * s.step;
      if (before >= s.min) s.initial = before;
    }
    const LimbSolution with = ExpectSameAnswer(limb, goal, s);
    if (with.ok()) ++reached;
    if (with.status == LimbStatus::kJointLimit) ++limited;
  }
  RecordProperty("reached", std::to_string(reached));
  RecordProperty("limited", std::to_string(limited));
  EXPECT_GT(reached, 100);
  EXPECT_GT(limited, 1000);
}

// Twists on the cut at pi, where which side atan2 gives is rounding: goals
// whose v2 is 0 or pi at every swivel (the family of the test above) and goals
// of random configurations, with twist ranges that end at -pi or pi, or cross
// it. The search gives the same answer with the intervals as without, and
// the intervals hold every swivel the plain solve reaches within limits.
TEST(SolveWithSearch, IntervalsChangeNoAnswerForTwistsAtPi) {
  constexpr uint64_t kSeed = 0x63757421ULL;
  constexpr int kScan = 200;
  std::mt19937_64 rng(kSeed);
  auto at_pi = [&](double half) {  // a range that ends at -pi or pi, or crosses it
    switch (std::uniform_int_distribution<int>(0, 4)(rng)) {
      case 4: return Range{Uniform(rng, 0, 1) < 0.5 ? -1e300 : -kPi, Uniform(rng, -3, 3)};
      case 0: return Range{-kPi, -kPi + Uniform(rng, 0.1, 2 * half)};
      case 1: return Range{kPi - Uniform(rng, 0.1, 2 * half), kPi};
      case 2: return Range{kPi - Uniform(rng, 0, half), kPi + Uniform(rng, 0.1, half)};
      default: return Range{-kPi - Uniform(rng, 0.1, half), -kPi + Uniform(rng, 0, half)};
    }
  };
  int reached = 0, scanned_valid = 0, scanned_family = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << " trial " << trial);
    RandomCase c = MakeRandomCase(rng);
    Limb& limb = c.limb;
    LimbGoal& goal = c.goal;
    limb.limits.base_twist = at_pi(1.5);
    if (Uniform(rng, 0, 1) < 0.5) limb.limits.mid_twist = at_pi(1.5);
    if (trial % 2 == 0) {
      // A position-only goal whose orbit circle passes through -z (the mid
      // joint at -upper z is one of its solutions), in the base x-z plane or
      // a rounding off it: v2 is then 0 at every swivel, or pi where the goal
      // has x < 0, as in KeepATwistOnItsBoundAtPi.
      if (Uniform(rng, 0, 1) < 0.5) {
        limb.limits = DefaultLimits(limb.kind);
        limb.limits.base_twist = at_pi(1.5);
      }
      limb.limits.mid_flexion = {0, kPi};
      const double b = Uniform(rng, -kPi, kPi);
      const double y = Uniform(rng, 0, 1) < 0.3 ? 0.0 : Uniform(rng, -2e-16, 2e-16);
      goal = LimbGoal{};
      goal.position = Eigen::Vector3d(0, 0, -limb.upper) +
                      limb.lower * Eigen::Vector3d(std::sin(b), y, std::cos(b));
      goal.has_orientation = false;
      goal.for_effector = Uniform(rng, 0, 1) < 0.5;
      if (goal.for_effector) limb.end_offset.setZero();
    }
    SwivelSearch s = DefaultSearch(limb.kind);
    s.min = Uniform(rng, -kPi, 0);
    s.max = Uniform(rng, 0, kPi);
    s.initial = Uniform(rng, s.min, s.max);
    s.step = Deg(Uniform(rng, 0.5, 4));
    s.max_tests = 200;
    SCOPED_TRACE(Describe(limb, goal, s));
    SwivelIntervalSet set;
    if (ComputeSwivelIntervals(limb, goal, s, &set) == LimbStatus::kReached) {
      for (int k = 0; k <= kScan; ++k) {
        const double phi = std::min(s.min + (s.max - s.min) * k / kScan, s.max);
        const LimbSolution sol = Solve(limb, goal, phi);
        if (!sol.ok()) continue;
        ++scanned_valid;
        if (trial % 2 == 0) ++scanned_family;
        ASSERT_TRUE(set.Contains(phi)) << "phi " << phi;
        ASSERT_GE(sol.config[2], limb.limits.base_twist.min);
        ASSERT_LE(sol.config[2], limb.limits.base_twist.max);
      }
    }
    if (ExpectSameAnswer(limb, goal, s).ok()) ++reached;
  }
  RecordProperty("reached", std::to_string(reached));
  RecordProperty("scanned_valid", std::to_string(scanned_valid));
  RecordProperty("scanned_family", std::to_string(scanned_family));
  EXPECT_GT(reached, 100);
  EXPECT_GT(scanned_valid, 5000);
}

// A right arm of bones 8.8e-159 m at full reach along z, with semi-axes of
// 8.9e-159 rad. In metres the squares of the goal are subnormal and an
// orbit axis n formed there is 1e-10 short of unit, enough to put the mid
// direction past the tiny ellipse: ComputeLimitSets forms n in units of
// upper + lower, as Solve does, so the base swing set holds Solve's swing
// of 0 and the search names the joint the plain one names
// (corpus/ik_solve/crash-intervals-tiny-limb-base-swing-not-unit). Its
// class: random cases scaled down and up, the same answer with and without
// the intervals.
TEST(SolveWithSearch, IntervalsChangeNoAnswerAtTinyAndHugeScales) {
  constexpr uint64_t kSeed = 0x7363616cULL;
  std::mt19937_64 rng(kSeed);
  int limited = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << " trial " << trial);
    RandomCase c = MakeRandomCase(rng);
    const double scale = trial % 2 == 0 ? 1e-155 : 1e150;
    c.limb.upper *= scale;
    c.limb.lower *= scale;
    c.limb.end_offset *= scale;
    c.goal.position *= scale;
    if (trial % 4 == 0) {
      // At full reach along z, where the swing is 0 at every swivel, within a
      // base swing ellipse of semi-axes 1e-9 to 1e-6 rad.
      c.goal.position = Eigen::Vector3d(0, 0, c.limb.upper + c.limb.lower);
      c.goal.for_effector = false;
      c.limb.limits.base_swing = {std::pow(10.0, Uniform(rng, -9, -6)),
                                  std::pow(10.0, Uniform(rng, -9, -6))};
    }
    SwivelSearch s = DefaultSearch(c.limb.kind);
    s.min = Uniform(rng, -kPi, 0);
    s.max = Uniform(rng, 0, kPi);
    s.initial = Uniform(rng, s.min, s.max);
    if (ExpectSameAnswer(c.limb, c.goal, s).status == LimbStatus::kJointLimit) ++limited;
  }
  RecordProperty("limited", std::to_string(limited));
  EXPECT_GT(limited, 300);
}

}  // namespace
}  // namespace reach
