// The swivel search (paper "Automatic Swivel Angle Determination") against an
// exhaustive reference scan, its failure reasons and bounds, and the limit
// intervals against a dense plain check.
#include "reach/ik/swivel_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "reach/ik/solve.h"

namespace reach {
namespace {

constexpr LimbKind kKinds[] = {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                               LimbKind::kLeftLeg};

// Limits that bind no pose of these tests.
constexpr LimbLimits kLoose{{3, 3}, {-kPi, kPi}, {0, kPi}, {-kPi, kPi}, {3, 3}};

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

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
        SCOPED_TRACE(testing::Message() << "seed " << kSeed << " trial " << trial << " "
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
      SCOPED_TRACE(testing::Message() << ToString(c.expected) << " intervals " << intervals);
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
    SCOPED_TRACE(testing::Message() << "seed " << kSeed << " trial " << trial << " "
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

}  // namespace
}  // namespace reach
