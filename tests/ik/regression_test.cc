// Regressions found by the libFuzzer targets (tests/fuzz): each test is the
// plain-unit form of one committed input, tests/fuzz/corpus/<target>/crash-<what>.
#include <cmath>

#include <gtest/gtest.h>

#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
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

}  // namespace
}  // namespace reach
