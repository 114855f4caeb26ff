#include "reach/ik/limits.h"

#include <algorithm>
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

TEST(TwistInRange, IsTheAliasWithinTheRange) {
  const Range across{Deg(170), Deg(190)};  // crosses pi
  EXPECT_NEAR(TwistInRange(across, Deg(-175)), Deg(185), 1e-14);
  EXPECT_EQ(TwistInRange(across, Deg(175)), Deg(175));  // within: itself, bit for bit
  EXPECT_EQ(TwistInRange(across, Deg(100)), Deg(100));  // no alias within: itself
  // atan2's pi at the cut is the -pi of a range that ends there, exactly.
  EXPECT_EQ(TwistInRange(Range{-kPi, 0.5}, kPi), -kPi);
  EXPECT_EQ(TwistInRange(Range{-0.5, kPi}, -kPi), kPi);
  // Several turns away, and the nearest alias of a range wider than 2 pi.
  EXPECT_NEAR(TwistInRange(Range{-0.5, 0.5}, 0.25 + 6 * kPi), 0.25, 1e-14);
  EXPECT_NEAR(TwistInRange(Range{-4, 4}, 5), 5 - 2 * kPi, 1e-15);
  EXPECT_NEAR(TwistInRange(Range{-4, 4}, -5), -5 + 2 * kPi, 1e-15);
  // Beyond kMaxTwistAngle, and for an invalid range or value: as it is.
  EXPECT_EQ(TwistInRange(Range{200, 201}, 200.5 - 2 * kPi), 200.5 - 2 * kPi);
  EXPECT_EQ(TwistInRange(Range{0, 1}, 1e300), 1e300);
  EXPECT_EQ(TwistInRange(Range{1, 0}, 0.5 + 2 * kPi), 0.5 + 2 * kPi);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(TwistInRange(Range{nan, 1}, 0.5 + 2 * kPi), 0.5 + 2 * kPi);
  EXPECT_TRUE(std::isnan(TwistInRange(Range{0, 1}, nan)));
}

TEST(CheckLimits, TakesTwistRangesAsArcs) {
  for (const int i : {2, 4}) {
    SCOPED_TRACE(::testing::Message() << "v" << i);
    const LimbJoint joint = i == 2 ? LimbJoint::kBaseTwist : LimbJoint::kMidTwist;
    LimbLimits l = TestLimits();
    Range& r = i == 2 ? l.base_twist : l.mid_twist;
    auto check = [&](double v) {
      LimbConfig c = Inside();
      c[i] = v;
      return CheckLimits(l, c);
    };
    r = {Deg(170), Deg(190)};
    EXPECT_TRUE(check(Deg(-175)).ok());
    EXPECT_TRUE(check(Deg(185)).ok());
    EXPECT_TRUE(check(-kPi).ok());
    // Outside, by the turn to the nearer end, either way round.
    EXPECT_EQ(check(Deg(160)).joint, joint);
    EXPECT_NEAR(check(Deg(160)).margin, Deg(10), 1e-14);
    EXPECT_NEAR(check(Deg(-160)).margin, Deg(10), 1e-14);
    EXPECT_NEAR(check(Deg(-160) - 4 * kPi).margin, Deg(10), 1e-13);
    EXPECT_NEAR(check(Deg(5)).margin, Deg(165), 1e-14);
    // A range ending at -pi holds atan2's pi.
    r = {-kPi, 0.5};
    EXPECT_TRUE(check(kPi).ok());
    EXPECT_NEAR(check(2.0).margin, kPi - 2.0, 1e-15);
    // A range 2 pi wide holds every angle.
    r = {-4, 4};
    for (const double v : {3.9, -3.9, 4.5, -4.5, 100.0}) EXPECT_TRUE(check(v).ok()) << v;
    // Also with bounds far beyond kMaxTwistAngle; an infinite twist is no angle.
    r = {-1e300, 0.5};
    EXPECT_TRUE(check(kPi).ok());
    EXPECT_EQ(TwistInRange(r, kPi), -kPi);
    r = {1e300, 2e300};
    EXPECT_TRUE(check(0.0).ok());
    EXPECT_EQ(check(std::numeric_limits<double>::infinity()).joint, joint);
    // A narrower range beyond kMaxTwistAngle is compared as it is.
    r = {200, 201};
    EXPECT_TRUE(check(200.5).ok());
    EXPECT_EQ(check(200.5 - 64 * kPi).joint, joint);
    EXPECT_NEAR(TwistExcess(r, 200.5 - 64 * kPi), 64 * kPi - 0.5, 1e-12);
  }
}

// Property: a twist passes exactly when one of its aliases v + 2 pi k lies in
// the range, and its margin is the shortest turn to the range.
TEST(CheckLimits, TwistAgreesWithItsAliases) {
  const std::uint64_t seed = 34;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-9.0, 9.0);
  LimbLimits l = TestLimits();
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    double a = u(rng), b = u(rng);
    if (a > b) std::swap(a, b);
    if (i % 2 == 0) b = a + (b - a) / 4;  // narrower ranges half the time
    l.base_twist = {a, b};
    LimbConfig c = Inside();
    c[2] = 2.0 * u(rng);
    // Far from the bounds (in every alias) only, where rounding cannot decide.
    bool in = false, near_bound = false;
    double turn = std::numeric_limits<double>::infinity();
    for (int k = -6; k <= 6; ++k) {
      const double alias = c[2] + 2 * kPi * k;
      in = in || (alias >= a && alias <= b);
      near_bound = near_bound || std::abs(alias - a) < 1e-9 || std::abs(alias - b) < 1e-9;
      turn = std::min({turn, std::abs(alias - a), std::abs(alias - b)});
    }
    if (near_bound) continue;
    const LimitCheck r = CheckLimits(l, c);
    ASSERT_EQ(r.ok(), in) << "seed " << seed << " case " << i << " v " << c[2] << " in ["
                          << a << ", " << b << "]";
    if (in) {
      ++inside;
    } else {
      EXPECT_EQ(r.joint, LimbJoint::kBaseTwist) << "seed " << seed << " case " << i;
      EXPECT_NEAR(r.margin, turn, 1e-12) << "seed " << seed << " case " << i;
    }
  }
  EXPECT_GT(inside, 2000);
}

// A swing ellipse with a semi-axis of 1e-300 makes E of eq. 7 overflow; the
// margin of a finite config is still the radial excess |s| (1 - 1/sqrt(E)),
// which is |s| there, not infinity (corpus/ik_solve/crash-ellipse-overflow-margin).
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

// Eq. 7's radial excess takes |s| by scaling, not from squares: a swing of
// 1.1e283 has a finite margin, and a swing of (1e-300, 1e-300) outside
// semi-axes of 1e-300 (E = 2) a positive one, so the base swing is the joint
// named (corpus/ik_swing_twist/crash-swing-norm-overflow, -underflow).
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

// A finite flexion (or twist) limit and a finite config value more than
// DBL_MAX apart: RangeExcess's difference would overflow, so the margin
// saturates at the largest double; NaN stays infinitely outside
// (corpus/ik_swing_twist/crash-range-excess-overflow).
TEST(CheckLimits, RangeExcessOfFiniteValuesIsFinite) {
  const double big = std::numeric_limits<double>::max();
  LimbLimits limits = DefaultLimits(LimbKind::kRightArm);
  for (const double v : {-big, big}) {
    SCOPED_TRACE(::testing::Message() << "flexion " << v);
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

constexpr double kMax = std::numeric_limits<double>::max();

// A base swing of (DBL_MAX, DBL_MAX) has |s| beyond DBL_MAX, where hypot is
// Inf: the margin is the excess computed from s / 2, saturated at DBL_MAX
// like a range's (corpus/ik_swing_twist/crash-swing-hypot-overflow).
TEST(CheckLimits, HugeFiniteSwingHasAFiniteMargin) {
  const LimbLimits limits = DefaultLimits(LimbKind::kRightArm);
  LimbConfig config = LimbConfig::Zero();
  config[0] = kMax;
  config[1] = kMax;
  LimitCheck check = CheckLimits(limits, config);
  EXPECT_EQ(check.joint, LimbJoint::kBaseSwing);
  EXPECT_EQ(check.margin, kMax);  // the true excess, ~1.41 DBL_MAX, saturates
  // The fuzz input's limits: semi-axes 1.047 and DBL_MAX.
  LimbLimits fuzzed = limits;
  fuzzed.base_swing = {0x1.0c152382d7365p+0, kMax};
  check = CheckLimits(fuzzed, config);
  EXPECT_EQ(check.joint, LimbJoint::kBaseSwing);
  EXPECT_EQ(check.margin, kMax);

  config.setZero();
  config[5] = -kMax;
  config[6] = kMax;
  check = CheckLimits(limits, config);
  EXPECT_EQ(check.joint, LimbJoint::kEndSwing);
  EXPECT_EQ(check.margin, kMax);

  // |s| beyond DBL_MAX but the excess within: a 1e308 circle. The excess in
  // long double (wider range) is |s| (1 - 1/sqrt(E)).
  LimbLimits wide = limits;
  wide.base_swing = {1e308, 1e308};
  config.setZero();
  config[0] = kMax;
  config[1] = kMax;
  check = CheckLimits(wide, config);
  EXPECT_EQ(check.joint, LimbJoint::kBaseSwing);
  const long double s = kMax, r = 1e308L;
  const long double norm = std::sqrt(2.0L) * s;
  const long double want = norm * (1.0L - r / norm);
  EXPECT_NEAR(check.margin / static_cast<double>(want), 1.0, 1e-12) << check.margin;
  // A non-finite swing is still infinitely far outside.
  config[0] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isinf(CheckLimits(wide, config).margin));
}

}  // namespace
}  // namespace reach
