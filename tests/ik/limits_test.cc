#include "reach/ik/limits.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "reach/ik/limb.h"
#include "reach/ik/math.h"

namespace reach {
namespace {

LimbLimits TestLimits() {
  LimbLimits l;
  l.base_swing = {1.5, 1.0};
  l.base_twist = {-0.5, 1.2};
  l.mid_flexion = {0.1, 2.5};
  l.mid_twist = {-1.0, 0.8};
  l.end_swing = {0.9, 0.4};
  return l;
}

// A config well inside TestLimits().
LimbConfig Inside() {
  LimbConfig c;
  c << 0.3, -0.2, 0.1, 1.0, 0.2, 0.1, 0.1;
  return c;
}

TEST(LimbJoint, HasDistinctNames) {
  std::set<std::string> names;
  for (LimbJoint j : {LimbJoint::kNone, LimbJoint::kBaseSwing, LimbJoint::kBaseTwist,
                      LimbJoint::kMidFlexion, LimbJoint::kMidTwist, LimbJoint::kEndSwing}) {
    names.insert(ToString(j));
  }
  EXPECT_EQ(names.size(), 6u);
  EXPECT_STREQ(ToString(LimbJoint::kMidFlexion), "mid_flexion");
}

TEST(EllipseValue, IsTheLeftSideOfEquation7) {
  const SwingEllipse e{2.0, 0.5};
  EXPECT_DOUBLE_EQ(EllipseValue(e, {2.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(EllipseValue(e, {0.0, -0.5}), 1.0);
  EXPECT_DOUBLE_EQ(EllipseValue(e, {1.0, 0.25}), 0.5);
  EXPECT_DOUBLE_EQ(EllipseValue(e, {0.0, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(EllipseValue(e, {4.0, 1.0}), 8.0);
}

TEST(CheckLimits, AcceptsAConfigInside) {
  const LimitCheck c = CheckLimits(TestLimits(), Inside());
  EXPECT_TRUE(c.ok());
  EXPECT_EQ(c.joint, LimbJoint::kNone);
  EXPECT_EQ(c.margin, 0.0);
}

TEST(CheckLimits, AcceptsTheBoundsThemselves) {
  const LimbLimits l = TestLimits();
  LimbConfig c = Inside();
  c[0] = l.base_swing.rx;
  c[1] = 0;
  c[2] = l.base_twist.max;
  c[3] = l.mid_flexion.min;
  c[4] = l.mid_twist.min;
  c[5] = 0;
  c[6] = -l.end_swing.ry;
  EXPECT_TRUE(CheckLimits(l, c).ok());
}

TEST(CheckLimits, NamesEachJointWithItsMargin) {
  const LimbLimits l = TestLimits();
  struct Case {
    int index;
    double value;
    LimbJoint joint;
    double margin;
  };
  const Case cases[] = {
      {2, 1.5, LimbJoint::kBaseTwist, 0.3},   {2, -0.7, LimbJoint::kBaseTwist, 0.2},
      {3, 0.0, LimbJoint::kMidFlexion, 0.1},  {3, 2.9, LimbJoint::kMidFlexion, 0.4},
      {4, -1.25, LimbJoint::kMidTwist, 0.25}, {4, 1.0, LimbJoint::kMidTwist, 0.2},
  };
  for (const Case& k : cases) {
    LimbConfig c = Inside();
    c[k.index] = k.value;
    const LimitCheck r = CheckLimits(l, c);
    SCOPED_TRACE(k.index);
    EXPECT_EQ(r.joint, k.joint);
    EXPECT_NEAR(r.margin, k.margin, 1e-15);
  }
  // Ellipses: the radial excess |s| (1 - 1/sqrt(E)). Along an axis that is
  // the distance past the semi-axis.
  LimbConfig c = Inside();
  c[0] = 0;
  c[1] = -1.3;  // ry = 1.0
  LimitCheck r = CheckLimits(l, c);
  EXPECT_EQ(r.joint, LimbJoint::kBaseSwing);
  EXPECT_NEAR(r.margin, 0.3, 1e-15);
  c = Inside();
  c[5] = 0.6;
  c[6] = 0.3;  // E = (0.6/0.9)^2 + (0.3/0.4)^2
  r = CheckLimits(l, c);
  EXPECT_EQ(r.joint, LimbJoint::kEndSwing);
  const double e = std::pow(0.6 / 0.9, 2) + std::pow(0.3 / 0.4, 2);
  EXPECT_NEAR(r.margin, std::hypot(0.6, 0.3) * (1 - 1 / std::sqrt(e)), 1e-15);
  // Scaling the swing back by the margin lands it on the ellipse.
  const Eigen::Vector2d s(0.6, 0.3);
  const Eigen::Vector2d on = s * (1 - r.margin / s.norm());
  EXPECT_NEAR(EllipseValue(l.end_swing, on), 1.0, 1e-14);
}

TEST(CheckLimits, ReportsTheFirstViolatedJointInOrder) {
  const LimbLimits l = TestLimits();
  LimbConfig c = Inside();
  c[6] = 5;     // end swing
  c[4] = 5;     // mid twist
  EXPECT_EQ(CheckLimits(l, c).joint, LimbJoint::kMidTwist);
  c[3] = 5;     // mid flexion
  EXPECT_EQ(CheckLimits(l, c).joint, LimbJoint::kMidFlexion);
  c[2] = 5;     // base twist
  EXPECT_EQ(CheckLimits(l, c).joint, LimbJoint::kBaseTwist);
  c[0] = 5;     // base swing
  const LimitCheck r = CheckLimits(l, c);
  EXPECT_EQ(r.joint, LimbJoint::kBaseSwing);
  EXPECT_GT(r.margin, 0);
}

// With a tiny semi-axis E overflows; the excess is then its limit |s|.
TEST(CheckLimits, GivesAFiniteMarginWhenEquation7Overflows) {
  LimbLimits l = TestLimits();
  l.base_swing = {1e-300, 1.0};
  LimbConfig c = Inside();
  c[0] = 2.0;
  c[1] = 0.0;
  EXPECT_TRUE(std::isinf(EllipseValue(l.base_swing, {c[0], c[1]})));
  const LimitCheck r = CheckLimits(l, c);
  EXPECT_EQ(r.joint, LimbJoint::kBaseSwing);
  EXPECT_EQ(r.margin, 2.0);
}

TEST(CheckLimits, RejectsNonFiniteValues) {
  const LimbLimits l = TestLimits();
  for (int i = 0; i < 7; ++i) {
    for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
      LimbConfig c = Inside();
      c[i] = bad;
      const LimitCheck r = CheckLimits(l, c);
      EXPECT_FALSE(r.ok()) << "v" << i;
      EXPECT_GT(r.margin, 0) << "v" << i;
    }
  }
}

// Property: the check passes exactly when every joint is inside, and
// otherwise names the first joint outside with a positive margin.
TEST(CheckLimits, AgreesWithAPerJointTest) {
  const std::uint64_t seed = 21;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const LimbLimits l = DefaultLimits(LimbKind::kRightArm);
  for (int i = 0; i < 20000; ++i) {
    LimbConfig c;
    for (int k = 0; k < 7; ++k) c[k] = u(rng);
    const bool in[5] = {
        EllipseValue(l.base_swing, {c[0], c[1]}) <= 1,
        c[2] >= l.base_twist.min && c[2] <= l.base_twist.max,
        c[3] >= l.mid_flexion.min && c[3] <= l.mid_flexion.max,
        c[4] >= l.mid_twist.min && c[4] <= l.mid_twist.max,
        EllipseValue(l.end_swing, {c[5], c[6]}) <= 1,
    };
    LimbJoint expected = LimbJoint::kNone;
    const LimbJoint order[5] = {LimbJoint::kBaseSwing, LimbJoint::kBaseTwist,
                                LimbJoint::kMidFlexion, LimbJoint::kMidTwist,
                                LimbJoint::kEndSwing};
    for (int k = 4; k >= 0; --k) {
      if (!in[k]) expected = order[k];
    }
    const LimitCheck r = CheckLimits(l, c);
    ASSERT_EQ(r.joint, expected) << "seed " << seed << " case " << i;
    EXPECT_EQ(r.margin > 0, expected != LimbJoint::kNone) << "seed " << seed << " case " << i;
  }
}

}  // namespace
}  // namespace reach
