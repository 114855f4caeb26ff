// Regressions found by the libFuzzer targets (tests/fuzz): each test is the
// plain-unit form of one committed input, tests/fuzz/corpus/<target>/crash-<what>.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "reach/ik/limb.h"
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

}  // namespace
}  // namespace reach
