// Regressions found by the libFuzzer targets (tests/fuzz): each test is the
// plain-unit form of one committed input, tests/fuzz/corpus/<target>/crash-<what>.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reach/ik/behavior.h"
#include "reach/ik/limb.h"
#include "reach/ik/math.h"
#include "reach/ik/posture.h"
#include "reach/ik/predicates.h"
#include "reach/ik/limits.h"
#include "reach/ik/reach_motion.h"
#include "reach/ik/swing_twist.h"
#include "reach/ik/triangulation.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"

namespace reach {
namespace {

// corpus/ik_solve/crash-ellipse-overflow-margin: a swing ellipse with a
// semi-axis of 1e-300 made E of eq. 7 overflow, and the margin of a finite
// config came out infinite instead of the radial excess |s| (1 - 1/sqrt(E)),
// which is |s| there.
TEST(CheckLimits, TinySemiAxisGivesTheFiniteRadialExcess) {
  LimbLimits limits = DefaultLimits(LimbKind::kRightArm);
  limits.base_swing = {1.7, 1e-300};
  LimbConfig config = LimbConfig::Zero();
  config[0] = -3.0;
  config[1] = 5e-4;
  const LimitCheck check = CheckLimits(limits, config);
  EXPECT_EQ(check.joint, LimbJoint::kBaseSwing);
  EXPECT_TRUE(std::isfinite(check.margin));
  EXPECT_DOUBLE_EQ(check.margin, std::hypot(-3.0, 5e-4));

  limits = DefaultLimits(LimbKind::kRightArm);
  limits.end_swing = {1e-200, 0.5};
  config.setZero();
  config[3] = 1.0;
  config[5] = 0.25;
  const LimitCheck end = CheckLimits(limits, config);
  EXPECT_EQ(end.joint, LimbJoint::kEndSwing);
  EXPECT_DOUBLE_EQ(end.margin, 0.25);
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

// corpus/ik_motion/crash-fitts-overflow: D / W overflowed (D = DBL_MAX m)
// and FittsDuration said ok with an infinite duration.
TEST(FittsDuration, IsFiniteOrRefusedWhenTheRatioOverflows) {
  const FittsLaw law;  // a 0.25 s, b 0.15 s/bit, W 0.02 m
  double t = -1;
  ASSERT_EQ(FittsDuration(law, std::numeric_limits<double>::max(), &t), ReachMotionStatus::kOk);
  EXPECT_TRUE(std::isfinite(t));
  // log2(D / W) = 1024 - log2(0.02) bits, to rounding.
  EXPECT_NEAR(t, law.a + law.b * (1024.0 - std::log2(law.width)), 1e-9);

  FittsLaw tiny = law;
  tiny.width = std::numeric_limits<double>::denorm_min();  // 2^-1074
  ASSERT_EQ(FittsDuration(tiny, 1.0, &t), ReachMotionStatus::kOk);
  EXPECT_NEAR(t, law.a + law.b * 1074.0, 1e-9);

  // a + b bits itself beyond the double range: refused, *duration untouched.
  FittsLaw huge = law;
  huge.b = std::numeric_limits<double>::max();
  t = -1;
  EXPECT_EQ(FittsDuration(huge, 1.0, &t), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(t, -1);
  // Ordinary distances keep their value (the formula is unchanged there).
  ASSERT_EQ(FittsDuration(law, 0.5, &t), ReachMotionStatus::kOk);
  EXPECT_DOUBLE_EQ(t, law.a + law.b * std::log2(1.0 + 0.5 / law.width));
}

double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

// corpus/ik_swing_twist/crash-underflow-near-pi: within ~1e-150 of a swing of
// pi, qz^2 + qw^2 underflowed to 0 while atan2(qz, qw) still gave a twist;
// the swing was computed for twist 0, so swing * twist was 2.2 rad off q.
TEST(DecomposeSwingTwist, ComposesBackWhenTheSwingIsWithin1e150OfPi) {
  const Eigen::Quaterniond cases[] = {
      Eigen::Quaterniond(2.6e-300, -1.0, 1.8e-316, 5.2e-300),
      Eigen::Quaterniond(1e-160, 0.6, -0.8, -2e-160),  // squares subnormal
      Eigen::Quaterniond(-3e-155, 0.0, 1.0, 4e-155),
  };
  for (const Eigen::Quaterniond& q : cases) {
    SCOPED_TRACE(testing::Message() << "q " << q.coeffs().transpose());
    const SwingTwistResult st = DecomposeSwingTwist(q);
    EXPECT_TRUE(st.near_singularity);
    EXPECT_LE(AngleBetween(ComposeSwingTwist(st.value), q.normalized()), 1e-12);
    const SwingTwistResult ts = DecomposeTwistSwing(q);
    EXPECT_TRUE(ts.near_singularity);
    EXPECT_LE(AngleBetween(TwistQuat(ts.value.twist) * SwingQuat(ts.value.swing), q.normalized()),
              1e-12);
  }
}

// corpus/ik_behavior/crash-sliver-barycentric: keys 2^-52 rad apart make a
// sliver triangle with a far frame vertex; its area, computed relative to
// that vertex, cancelled, and Locate's weights were 1.4% off (they rebuilt
// (-0.0102, -0.0102) for the query (0, 0)).
TEST(SwingTriangulation, LocateWeightsRebuildTheQueryOnASliverTriangle) {
  SwingTriangulation t(0x1.7ab82f9d27c6ap-1, 0x1.7ab82f9d27c68p-1);
  ASSERT_EQ(t.Insert(Eigen::Vector2d(0, 0x1p-52)).status, TriangulationStatus::kOk);
  ASSERT_EQ(t.Insert(Eigen::Vector2d(0x1p-52, 0)).status, TriangulationStatus::kOk);
  const Eigen::Vector2d p(0, 0);
  const LocateResult r = t.Locate(p, nullptr);
  ASSERT_EQ(r.status, TriangulationStatus::kOk);
  Eigen::Vector2d rebuilt = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) {
    rebuilt += r.barycentric[k] * t.Position(r.vertices[static_cast<size_t>(k)]);
    if (SwingTriangulation::IsFrameVertex(r.vertices[static_cast<size_t>(k)])) {
      EXPECT_LE(r.barycentric[k], 1e-15);  // the far vertex: 2^-53 / 1.48 of the way
    }
  }
  EXPECT_LE((rebuilt - p).norm(), 1e-15);
  EXPECT_NEAR(r.barycentric.sum(), 1.0, 1e-15);
}

// corpus/ik_solve/crash-intervals-drop-range-end: the default arm, a
// position-only goal in the y-z plane where the base swing meets its limit
// tangentially at swivel 0. Over [0, 2 pi] the set held 2 pi (the same pose)
// but not 0, though Solve at 0 is within limits: a search starting there
// would have skipped a valid swivel.
TEST(ComputeSwivelIntervals, AFullTurnHoldsBothEndsWhenItHoldsOne) {
  const Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  SwivelSearch search = DefaultSearch(LimbKind::kRightArm);
  search.min = 0;
  search.max = 2 * kPi;
  search.initial = kPi;
  // The fuzzer's goal (found with clang), then goals in and near the y-z
  // plane around it, where the limits are met tangentially at swivel 0.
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
    SCOPED_TRACE(testing::Message() << "seed 11 goal " << position.transpose());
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

// open/ik_swing_twist/crash-swing-norm-overflow and -underflow: eq. 7's radial
// excess took |s| from squares. A swing of 1.1e283 got an infinite margin; a
// swing of (1e-300, 1e-300) outside semi-axes of 1e-300 (E = 2) got |s| = 0,
// a zero margin, so the base swing passed and the mid flexion was named.
TEST(CheckLimits, SwingNormNeitherOverflowsNorUnderflows) {
  LimbLimits limits = DefaultLimits(LimbKind::kRightArm);
  LimbConfig config = LimbConfig::Zero();
  config[0] = 1.1e283;
  LimitCheck check = CheckLimits(limits, config);
  EXPECT_EQ(check.joint, LimbJoint::kBaseSwing);
  EXPECT_TRUE(std::isfinite(check.margin));
  EXPECT_GT(check.margin, 1e283);

  limits.base_swing = {1e-300, 1e-300};
  limits.mid_flexion = {1, 2};  // config[3] = 0 is outside: named only if the swing passes
  config.setZero();
  config[0] = 1e-300;
  config[1] = 1e-300;
  check = CheckLimits(limits, config);
  EXPECT_EQ(check.joint, LimbJoint::kBaseSwing);
  EXPECT_GT(check.margin, 0);
  EXPECT_NEAR(check.margin, std::hypot(1e-300, 1e-300) * (1 - 1 / std::sqrt(2.0)), 1e-315);
}

// open/ik_swing_twist/crash-target-swing-longer-than-pi and -norm-underflow:
// TargetSwing took norms from squares; a target a hair off -z gave a swing
// 6.7e-10 longer than pi, and a target of components ~1e-158 a direction
// 1.5e-8 off.
TEST(TargetSwing, TinyComponentsKeepTheSwingWithinPiAndOnTheDirection) {
  const Eigen::Vector3d targets[] = {
      {1e-160, 0, -1}, {0, -3e-170, -2}, {8.85e-159, 8.85e-159, 8.85e-159},
      {-1e-300, 2e-300, 5e-301}, {1e200, -3e199, 2e200}, {4e-155, 0, -1e-150}};
  for (const Eigen::Vector3d& target : targets) {
    SCOPED_TRACE(testing::Message() << target.transpose());
    Eigen::Vector2d swing;
    double distance = 0;
    ASSERT_TRUE(TargetSwing(target, &swing, &distance));
    EXPECT_LE(std::hypot(swing.x(), swing.y()), kPi * (1 + 1e-15));
    const double big = target.cwiseAbs().maxCoeff();
    const Eigen::Vector3d dir = (target / big).normalized();
    EXPECT_NEAR(distance / (big * (target / big).norm()), 1.0, 1e-15);
    EXPECT_LT((SwingQuat(swing) * Eigen::Vector3d::UnitZ() - dir).norm(), 1e-12);
  }
}

std::shared_ptr<const PostureLayout> SpineLayout() {
  return PostureLayout::Create({{"pelvis", JointType::kRootTranslation}, {"spine", JointType::kBall}});
}

Posture SpinePosture(const std::shared_ptr<const PostureLayout>& layout, double value) {
  Posture p(layout);
  p.SetValues(0, std::vector<double>{0, value, 0});
  p.SetValues(1, std::vector<double>{0.1, 0.2, 0.3});
  return p;
}

// open/ik_behavior/crash-huge-swivel-params and crash-huge-key-values: keys
// whose swivel params (min -DBL_MAX, max DBL_MAX) or values (~1e308) were
// finite were accepted, and Evaluate's blend of them overflowed: a NaN
// search initial, a non-finite posture. Such keys are now refused.
TEST(BodyBehavior, RefusesSwivelParamsAndValuesWhoseBlendWouldOverflow) {
  const auto layout = SpineLayout();
  const SwingEllipse range = DefaultLimits(LimbKind::kRightArm).base_swing;
  BodyBehavior b(range, SpinePosture(layout, 0));
  const double big = std::numeric_limits<double>::max();
  const Eigen::Vector2d swing(0.2, 0.3);
  EXPECT_EQ(b.AddKey(swing, SpinePosture(layout, 0.1), SwivelParams{0, -big, big}).status,
            BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.AddKey(swing, SpinePosture(layout, 1e300)).status, BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.SetSwivel(0, SwivelParams{0, -2e6, 1}), BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.SetPosture(1, SpinePosture(layout, -1e151)), BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.KeyCount(), kFrameVertexCount);  // nothing was added

  // At the bounds, every blend stays finite.
  for (KeyId corner = 0; corner < kFrameVertexCount; ++corner) {
    const double sign = corner % 2 == 0 ? 1.0 : -1.0;
    ASSERT_EQ(b.SetPosture(corner, SpinePosture(layout, sign * kMaxKeyValue)), BehaviorEditStatus::kOk);
    ASSERT_EQ(b.SetSwivel(corner, SwivelParams{0, -kMaxSwivelParam, kMaxSwivelParam}),
              BehaviorEditStatus::kOk);
  }
  const AddKeyResult added =
      b.AddKey(swing, SpinePosture(layout, kMaxKeyValue), SwivelParams{kMaxSwivelParam, 0, kMaxSwivelParam});
  ASSERT_EQ(added.status, BehaviorEditStatus::kOk);
  BehaviorSample sample = b.MakeSample();
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.1, 0.25), Eigen::Vector2d(-1.5, 1.7), swing}) {
    SCOPED_TRACE(testing::Message() << q.transpose());
    ASSERT_EQ(b.Evaluate(q, nullptr, &sample), BehaviorStatus::kOk);
    EXPECT_TRUE(sample.posture.AllFinite());
    EXPECT_TRUE(std::isfinite(sample.search.initial) && std::isfinite(sample.search.min) &&
                std::isfinite(sample.search.max));
    EXPECT_LE(sample.search.min, sample.search.initial);
    EXPECT_LE(sample.search.initial, sample.search.max);
  }
}

// open/ik_motion/crash-duration-lost-in-start-time and
// crash-tiny-duration-overflow: a duration lost in its start time (3.7e40 +
// 0.5 == 3.7e40) made Evaluate(start) the end, and a duration of 1.8e-307 over
// 8.5e62 m an infinite speed; both were kOk.
TEST(ReachMotion, RefusesMotionsThatDoublesCannotHold) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d from(0.1, 0.2, 0.3), to(0.4, 0.1, 0.5);
  ReachMotion m;
  ASSERT_EQ(m.Start(1.0, from, q, to, q, 0.8), ReachMotionStatus::kOk);
  EXPECT_EQ(m.Start(3.7e40, from, q, to, q, 0.5), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, from, q, Eigen::Vector3d(0, -8.5e62, 1.2), q, 1.8e-307),
            ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, from, q, to, q, 0.5 * kMinDuration), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Retarget(1.5, to, q, 1e-200), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Retarget(3.7e40, to, q, 0.5), ReachMotionStatus::kInvalidInput);
  // The refusals left the first motion as it was.
  EXPECT_EQ(m.start_time(), 1.0);
  EXPECT_EQ(m.duration(), 0.8);

  // A short but representable motion is finite everywhere.
  EXPECT_EQ(m.Start(2.0, from, q, to, q, 1e-100), ReachMotionStatus::kInvalidInput);  // 2 + T == 2
  ASSERT_EQ(m.Start(0.0, from, q, to, q, 1e-100), ReachMotionStatus::kOk);
  for (const double t : {0.0, 2.5e-101, 5e-101, 1.0}) {
    HandState s;
    static_cast<void>(m.Evaluate(t, &s));
    EXPECT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration)) << t;
  }
}

// open/ik_solve/crash-tiny-bone-wrong-side and crash-huge-end-offset: a bone
// 1e-47 of the other (lost in upper + lower) gave a pose pointing away from
// the goal, and an end offset of 2e37 on a 0.56 m leg kReached 2.5e37 off it.
TEST(Solve, RefusesBonesAndOffsetsLostInTheOtherLengths) {
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0, 0, 6.28);
  Limb leg = MakeLimb(LimbKind::kRightLeg, 8.3e-48, 6.28);
  EXPECT_EQ(Solve(leg, goal, 0).status, LimbStatus::kInvalidInput);
  leg = MakeLimb(LimbKind::kRightLeg, 1.4e131, 2.2e-308);
  goal.position = Eigen::Vector3d(0, 0, 1e131);
  EXPECT_EQ(Solve(leg, goal, 0).status, LimbStatus::kInvalidInput);

  leg = MakeLimb(LimbKind::kRightLeg, 0.30, 0.26);
  leg.end_offset = Eigen::Vector3d(0, 0, 2e37);
  goal.position = Eigen::Vector3d(0.1, -0.3, 0.2);
  goal.for_effector = true;
  EXPECT_EQ(Solve(leg, goal, 0).status, LimbStatus::kInvalidInput);
  EXPECT_EQ(SolveWithSearch(leg, goal, DefaultSearch(LimbKind::kRightLeg)).status,
            LimbStatus::kInvalidInput);
  // Within the bound a lopsided limb still solves exactly.
  leg = MakeLimb(LimbKind::kRightLeg, 1.0, 1e-11);
  goal = LimbGoal{};
  goal.position = Eigen::Vector3d(0.3, -0.9, 0.1).normalized() * (1.0 + 0.5e-11);
  const LimbSolution sol = Solve(leg, goal, 0, SolveOptions{.check_limits = false});
  ASSERT_EQ(sol.status, LimbStatus::kReached);
  EXPECT_LT((ForwardKinematics(leg, sol.config).end - goal.position).norm(), 1e-12);
}

// open/ik_solve/timeout-tiny-semi-axis-scan: with a semi-axis of 1e-300 the
// interval scan's curvature bound overflowed, no cell ever settled and every
// one was halved down to 1e-10 rad (billions of evaluations). The scan now
// keeps what its budget cannot settle, and stays conservative.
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

// open/ik_behavior/crash-subnormal-swings-insert and -not-delaunay: key
// swings with a coordinate below 2^-250 are beyond the exact range of
// Orient2d/InCircle; one tripped InsertAt's assertion (an abort), another
// left a vertex inside a circumcircle. Insert and Move now refuse them.
TEST(SwingTriangulation, RefusesCoordinatesBeyondThePredicatesExactRange) {
  SwingTriangulation t(1.5, 1.5);
  EXPECT_EQ(t.Insert(Eigen::Vector2d(1e-80, 0.2)).status, TriangulationStatus::kInvalidInput);
  EXPECT_EQ(t.Insert(Eigen::Vector2d(0.3, -4.9e-324)).status, TriangulationStatus::kInvalidInput);
  const InsertResult a = t.Insert(Eigen::Vector2d(0, 0.2));
  ASSERT_EQ(a.status, TriangulationStatus::kOk);
  EXPECT_EQ(t.Move(a.vertex, Eigen::Vector2d(0.1, -1e-300)), TriangulationStatus::kInvalidInput);
  EXPECT_EQ(t.Position(a.vertex), Eigen::Vector2d(0, 0.2));
  // From kMinCoordinate up, points are taken, and the triangulation stays Delaunay.
  ASSERT_EQ(t.Insert(Eigen::Vector2d(kMinCoordinate, kMinCoordinate)).status, TriangulationStatus::kOk);
  ASSERT_EQ(t.Insert(Eigen::Vector2d(-kMinCoordinate, 2 * kMinCoordinate)).status, TriangulationStatus::kOk);
  ASSERT_EQ(t.Insert(Eigen::Vector2d(3 * kMinCoordinate, -kMinCoordinate)).status, TriangulationStatus::kOk);
  ASSERT_EQ(t.Move(a.vertex, Eigen::Vector2d(kMinCoordinate, 0)), TriangulationStatus::kOk);
  for (int i = 0; i < t.TriangleCount(); ++i) {
    const std::array<VertexId, 3> v = t.Triangle(i);
    for (VertexId w = 0; w < t.VertexIdEnd(); ++w) {
      if (!t.IsAlive(w) || w == v[0] || w == v[1] || w == v[2]) continue;
      EXPECT_LE(InCircle(t.Position(v[0]), t.Position(v[1]), t.Position(v[2]), t.Position(w)), 0)
          << "vertex " << w << " inside triangle " << i << "'s circumcircle";
    }
  }
}

// open/ik_behavior/crash-locate-weights-off (-2, -3): near-duplicate keys
// (2^-52 apart) make sliver triangles reaching to far vertices; a query on
// or near the line to one of those gets determinants whose floating-point
// error is far beyond their sum, the area, and the weights rebuilt a point
// 10% off the query. Random slivers and queries along their long sides.
TEST(SwingTriangulation, LocateWeightsRebuildQueriesAlongSliverTriangles) {
  const uint64_t seed = 5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), along(0.01, 0.99);
  std::uniform_int_distribution<int> ulps(1, 8);
  double worst = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE(testing::Message() << "seed 5 trial " << trial);
    const double half = 1.8;
    SwingTriangulation t(half, half);
    const Eigen::Vector2d base(trial % 2 == 0 ? 0.0 : 0.5 * u(rng), trial % 3 == 0 ? 0.0 : 0.5 * u(rng));
    ASSERT_EQ(t.Insert(base).status, TriangulationStatus::kOk);
    const double step = ulps(rng) * std::numeric_limits<double>::epsilon();
    const Eigen::Vector2d twin = base + Eigen::Vector2d(step, trial % 4 == 0 ? step : 0.0);
    ASSERT_EQ(t.Insert(twin).status, TriangulationStatus::kOk);
    for (int k = 0; k < 3; ++k) static_cast<void>(t.Insert(Eigen::Vector2d(1.5 * u(rng), 1.5 * u(rng))));
    for (VertexId far = 0; far < t.VertexIdEnd(); ++far) {
      if (!t.IsAlive(far)) continue;
      for (const Eigen::Vector2d& from : {base, twin}) {
        const Eigen::Vector2d q = from + along(rng) * (t.Position(far) - from);
        const LocateResult r = t.Locate(q, nullptr);
        ASSERT_EQ(r.status, TriangulationStatus::kOk);
        Eigen::Vector2d rebuilt = Eigen::Vector2d::Zero();
        for (int k = 0; k < 3; ++k) rebuilt += r.barycentric[k] * t.Position(r.vertices[static_cast<size_t>(k)]);
        worst = std::max(worst, (rebuilt - q).norm());
        EXPECT_LE((rebuilt - q).norm(), 1e-12) << "query " << q.transpose();
      }
    }
  }
  RecordProperty("worst_rebuild_error", std::to_string(worst));
}

// open/ik_swing_twist/crash-range-excess-overflow: a finite flexion (or
// twist) limit and a finite config value more than DBL_MAX apart made
// RangeExcess's difference overflow: an infinite margin for a finite config.
// The margin saturates at the largest double; NaN stays infinitely outside.
TEST(CheckLimits, RangeExcessOfFiniteValuesIsFinite) {
  const double big = std::numeric_limits<double>::max();
  LimbLimits limits = DefaultLimits(LimbKind::kRightArm);
  for (const double v : {-big, big}) {
    SCOPED_TRACE(testing::Message() << "flexion " << v);
    // The limit on the far side: |v - limit| is 1.5 DBL_MAX.
    limits.mid_flexion = v < 0 ? Range{0.5 * big, 0.75 * big} : Range{-0.75 * big, -0.5 * big};
    LimbConfig config = LimbConfig::Zero();
    config[3] = v;
    const LimitCheck check = CheckLimits(limits, config);
    EXPECT_EQ(check.joint, LimbJoint::kMidFlexion);
    EXPECT_TRUE(std::isfinite(check.margin) && check.margin > 0) << check.margin;
  }
  // A twist range this far out and narrower than 2 pi is compared as it is
  // (a wider one would hold every twist: limits.h TwistInRange).
  limits.base_twist = Range{-big, -big};
  LimbConfig config = LimbConfig::Zero();
  config[2] = big;
  const LimitCheck twist = CheckLimits(limits, config);
  EXPECT_EQ(twist.joint, LimbJoint::kBaseTwist);
  EXPECT_EQ(twist.margin, big);
  // Normal values keep their plain difference.
  limits = DefaultLimits(LimbKind::kRightArm);
  config = LimbConfig::Zero();
  config[3] = limits.mid_flexion.max + 0.25;
  EXPECT_EQ(CheckLimits(limits, config).margin, config[3] - limits.mid_flexion.max);
  config[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CheckLimits(limits, config).margin, std::numeric_limits<double>::infinity());
}

// open/ik_motion/crash-start-time-and-near-unit-target: a Fitts law with
// min_duration 4.5e279 gave a duration whose square overflows; Set's a0 T^2
// was 0 * Inf and every state of the accepted motion NaN. Durations beyond
// kMaxDuration are refused, by Start and Retarget, law or not.
TEST(ReachMotion, RefusesDurationsWhoseSquareOverflows) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d from(1.4, 0, 0.4), to(-1.2, 1, 1);
  FittsLaw law;
  law.min_duration = 4.5e279;
  ReachMotion m;
  EXPECT_EQ(m.Start(0, from, q, to, q, law), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, from, q, to, q, 2 * kMaxDuration), ReachMotionStatus::kInvalidInput);
  ASSERT_EQ(m.Start(0, from, q, to, q, kMaxDuration), ReachMotionStatus::kOk);
  for (const double t : {0.0, 0.5 * kMaxDuration}) {
    HandState s;
    static_cast<void>(m.Evaluate(t, &s));
    EXPECT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration)) << t;
  }
  EXPECT_EQ(m.Retarget(1.0, from, q, 1e200), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.duration(), kMaxDuration);
}

// open/ik_motion/crash-retarget-carries-huge-angular-velocity: a 2.6 rad turn
// in 5.6e-120 s (the hand does not move, so it was representable), then a
// 0.64 s retarget inside it: the carried angular velocity, ~1e119 rad/s,
// made r ~ 1e119 rad, and RightJacobianTimes' r x (r x v) overflowed while
// (t - sin t) / t^3 underflowed: a NaN angular velocity. A retarget also
// refuses a carried velocity or acceleration its duration cannot hold.
TEST(ReachMotion, RetargetCarryingAHugeTurnStaysFinite) {
  const Eigen::Vector3d p(-1.5707963267948966, -1.5707963267948966, -1.5707963267948966);
  const Eigen::Quaterniond from =
      Eigen::Quaterniond(0.44415, 0.44415, -0.77812, 0).normalized();
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  const double t0 = 5.6047473384692256e-120, duration = 5.6047473384692256e-120;
  ReachMotion m;
  ASSERT_EQ(m.Start(t0, p, from, p, id, duration), ReachMotionStatus::kOk);
  const double t = t0 + 0.5 * duration;
  HandState old;
  static_cast<void>(m.Evaluate(t, &old));
  ASSERT_TRUE(IsFinite(old.angular_velocity));
  ASSERT_GT(old.angular_velocity.norm(), 1e100);
  const Eigen::Quaterniond half = Eigen::Quaterniond(-0.5, -0.5, -0.5, -0.5);
  ASSERT_EQ(m.Retarget(t, Eigen::Vector3d(-0.7, -0.7, -0.7), half, 0.64), ReachMotionStatus::kOk);
  for (const double u : {0.0, 0.1, 0.25, 0.5, 0.9}) {
    HandState s;
    static_cast<void>(m.Evaluate(t + u * 0.64, &s));
    EXPECT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration) &&
                IsFinite(s.orientation.coeffs()) && IsFinite(s.angular_velocity))
        << "tau " << u;
  }
  // A hand accelerating at ~3e238 m/s^2 (a 0.5 m reach in 1e-119 s, at a
  // fifth of it) cannot be retargeted over 1e40 s: a0 T^2 overflows (the
  // path alone over T^2 is finite, so this was kOk and the motion NaN).
  ASSERT_EQ(m.Start(0, Eigen::Vector3d::Zero(), id, Eigen::Vector3d(0.5, 0, 0), id, 1e-119),
            ReachMotionStatus::kOk);
  static_cast<void>(m.Evaluate(0.2e-119, &old));
  ASSERT_GT(old.acceleration.norm(), 1e238);
  EXPECT_EQ(m.Retarget(0.2e-119, Eigen::Vector3d(0.5, 0, 0), id, 1e40),
            ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.duration(), 1e-119);
  EXPECT_EQ(m.Retarget(0.2e-119, Eigen::Vector3d(0.5, 0, 0), id, 1e-119),
            ReachMotionStatus::kOk);
}

// Found by a 60 s ik_swing_twist run once its TargetSwing skip was gone: a
// target whose x or y is a subnormal fraction of the rest, a hair off -z,
// made angle / sin(angle) = pi / 1e-320 overflow: a swing of (-inf, NaN).
TEST(TargetSwing, SubnormalOffsetFromMinusZGivesASwingOfPi) {
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0, 1e-320, -1), Eigen::Vector3d(-4e-321, 0, -1.7e308),
        Eigen::Vector3d(1e-320, 1e-320, -2)}) {
    SCOPED_TRACE(testing::Message() << "target " << target.transpose());
    Eigen::Vector2d swing;
    double distance = 0;
    ASSERT_TRUE(TargetSwing(target, &swing, &distance));
    EXPECT_TRUE(swing.allFinite()) << swing.transpose();
    EXPECT_NEAR(swing.norm(), kPi, 1e-12);
    EXPECT_LE(swing.norm(), kPi);
  }
  // Ordinary targets keep their swing.
  Eigen::Vector2d swing;
  double distance = 0;
  ASSERT_TRUE(TargetSwing(Eigen::Vector3d(0, 1, 0), &swing, &distance));
  EXPECT_EQ(swing, Eigen::Vector2d(-0.5 * kPi, 0));
}

}  // namespace
}  // namespace reach
