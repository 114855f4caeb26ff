// Regressions found by the libFuzzer targets outside the solver (weight,
// reach motion, limits, behavior): each test is the plain-unit form of one
// committed input, tests/fuzz/corpus/<target>/crash-<what>.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reach/ik/behavior.h"
#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "reach/ik/posture.h"
#include "reach/ik/reach_motion.h"
#include "reach/ik/weight.h"

namespace reach {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();

// corpus/ik_behavior/crash-weight-tiny-arm-length: with an arm length whose
// square underflows, k d^2 / a^2 was 0 / 0 and the weight NaN. k (d / a)^2
// is the same f_weight for every valid arm length.
TEST(EvaluateWeight, QuadraticIsExactForArmLengthsWhoseSquareUnderflows) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (double a : {1e-150, 1e-170, 1e-200, 1e-300, std::numeric_limits<double>::min(), 4 * tiny}) {
    SCOPED_TRACE(a);
    WeightFunction f;
    f.kind = WeightKind::kQuadratic;
    f.arm_length = a;
    f.k = 0.8;
    ASSERT_TRUE(IsValid(f));
    double u = -1;
    ASSERT_EQ(EvaluateWeight(f, 0.5 * a, &u), WeightStatus::kOk);
    EXPECT_DOUBLE_EQ(u, 0.8 * 0.25);
    ASSERT_EQ(EvaluateWeight(f, a, &u), WeightStatus::kOk);
    EXPECT_DOUBLE_EQ(u, 0.8);  // f(a) = k
    ASSERT_EQ(EvaluateWeight(f, 0.0, &u), WeightStatus::kOk);
    EXPECT_EQ(u, 0.0);
    ASSERT_EQ(EvaluateWeight(f, 1.0, &u), WeightStatus::kOk);
    EXPECT_EQ(u, 1.0);
    EXPECT_TRUE(std::isfinite(QuadraticWeight(0.25 * a, a, 0.8)));
  }
  // The fuzzer's input: a, k and d all the smallest subnormal, f = k (d / a)^2 = k.
  WeightFunction f;
  f.arm_length = f.k = tiny;
  double u = -1;
  ASSERT_EQ(EvaluateWeight(f, tiny, &u), WeightStatus::kOk);
  EXPECT_EQ(u, tiny);
}

// corpus/ik_motion/crash-huge-turn-over-huge-duration: a retarget over
// 3.6e88 s carrying a ~1e119 rad/s turn was accepted (kMotionCarry |omega| T
// was finite); the rotation vector reached ~1e207 rad, whose norm from
// squares overflows, and Evaluate gave a NaN orientation. Such a turn (beyond
// kMaxTurn) is now refused.
TEST(ReachMotion, RefusesARetargetCarryingAHugeTurn) {
  const Eigen::Vector3d p(-0x1.921fb54442d18p+0, -0x1.921fb54442d18p+0, -0x1.921fb54442d18p+0);
  const Eigen::Quaterniond from(0x1.c6ce696a8d418p-2, 0x1.c6ce696a8d418p-2,
                                -0x1.8e65744d8e27bp-1, 0x0.00000000000c7p-1022);
  ReachMotion m;
  ASSERT_EQ(m.Start(0x1.727272727p-397, p, from, p, Eigen::Quaterniond::Identity(),
                    0x1.7272727272727p-397),
            ReachMotionStatus::kOk);
  const double t = 0x1.cf21a76049f94p-397;
  HandState mid;
  ASSERT_EQ(m.Evaluate(t, &mid), ReachMotionStatus::kOk);
  const double omega = mid.angular_velocity.cwiseAbs().maxCoeff();
  ASSERT_GT(omega, 1e118);
  const ReachMotion before = m;
  const Eigen::Vector3d to(-0x1.6d6d6d6d6d6d6p-1, -0x1.6d6d6d6d6d6d6p-1, -0x1.6d6d6d6d6d6d6p-1);
  const double huge = 0x1.25252d4p+294;  // 3.6e88 s
  ASSERT_TRUE(std::isfinite(kMotionCarry * omega * huge));  // what the old bound allowed
  EXPECT_FALSE(IsRepresentableMotion(t, huge, mid, to - mid.position));
  EXPECT_EQ(m.Retarget(t, to, Eigen::Quaterniond::Identity(), huge),
            ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.duration(), before.duration());
  EXPECT_EQ(m.start_time(), before.start_time());
  HandState s;
  for (double f : {0.0, 0.5, 0.99}) {
    ASSERT_EQ(m.Evaluate(m.start_time() + f * m.duration(), &s), ReachMotionStatus::kOk);
    EXPECT_TRUE(IsFinite(s.orientation) && IsFinite(s.angular_velocity)) << f;
  }

  // A turn within kMaxTurn is accepted and evaluates finite and unit.
  const double within = 0.5 * kMaxTurn / omega;
  EXPECT_TRUE(IsRepresentableMotion(t, within, mid, to - mid.position));
  ASSERT_EQ(m.Retarget(t, to, Eigen::Quaterniond::Identity(), within), ReachMotionStatus::kOk);
  for (double f : {0.0, 1e-9, 0.1, 0.5, 0.9, 1.0}) {
    SCOPED_TRACE(f);
    ASSERT_EQ(m.Evaluate(t + f * within, &s), ReachMotionStatus::kOk);
    EXPECT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration) &&
                IsFinite(s.angular_velocity));
    EXPECT_NEAR(s.orientation.norm(), 1.0, kUnitTolerance);
  }
}

// Retargets in mid-motion carrying turns |omega| T from 1 rad to 1e200 rad
// (log-uniform): Retarget accepts exactly what IsRepresentableMotion does
// (turns up to kMaxTurn), and every state of an accepted motion is finite,
// its orientation unit (beyond ~1e154 rad the rotation vector's norm
// overflowed).
TEST(ReachMotion, RetargetsAcceptExactlyTheRepresentableTurns) {
  const uint64_t seed = 20261213;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int accepted = 0, refused = 0;
  for (int i = 0; i < 300; ++i) {
    SCOPED_TRACE(testing::Message() << "seed " << seed << " case " << i);
    ReachMotion m;
    const double fast = std::pow(10.0, -150 + 140 * unit(rng));  // s
    ASSERT_EQ(m.Start(0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                      Eigen::Vector3d::Zero(),
                      Eigen::Quaterniond(Eigen::AngleAxisd(
                          3.1 * unit(rng), Eigen::Vector3d(unit(rng), unit(rng), 1).normalized())),
                      fast),
              ReachMotionStatus::kOk);
    const double t = fast * (0.1 + 0.8 * unit(rng));
    HandState now;
    ASSERT_EQ(m.Evaluate(t, &now), ReachMotionStatus::kOk);
    const double omega = now.angular_velocity.cwiseAbs().maxCoeff();
    ASSERT_GT(omega, 0);
    const double turn = std::pow(10.0, 200 * unit(rng));
    const double duration = std::clamp(turn / omega, kMinDuration, kMaxDuration);
    const Eigen::Vector3d to(unit(rng), unit(rng), unit(rng));
    const bool representable = IsRepresentableMotion(t, duration, now, to - now.position);
    EXPECT_EQ(representable, omega * duration <= kMaxTurn) << omega * duration;
    const ReachMotionStatus st = m.Retarget(t, to, Eigen::Quaterniond::Identity(), duration);
    ASSERT_EQ(st == ReachMotionStatus::kOk, representable) << "turn " << omega * duration;
    if (st != ReachMotionStatus::kOk) {
      ++refused;
      continue;
    }
    ++accepted;
    for (double f : {0.0, 0.1, 0.3, 0.5, 0.7, 0.99}) {
      HandState s;
      ASSERT_EQ(m.Evaluate(m.start_time() + f * m.duration(), &s), ReachMotionStatus::kOk);
      ASSERT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration) &&
                  IsFinite(s.angular_velocity) && IsFinite(s.orientation))
          << "at " << f << " of a turn of " << omega * duration << " rad";
      ASSERT_NEAR(s.orientation.norm(), 1.0, kUnitTolerance);
    }
  }
  EXPECT_GT(accepted, 50);
  EXPECT_GT(refused, 50);
}

// corpus/ik_swing_twist/crash-swing-hypot-overflow: a base swing of
// (DBL_MAX, DBL_MAX) has |s| beyond DBL_MAX; hypot gave Inf and the margin of
// a finite config was infinite. It is now the excess computed from s / 2,
// saturated at DBL_MAX like a range's.
TEST(CheckLimits, HugeFiniteSwingHasAFiniteMargin) {
  const LimbLimits limits = DefaultLimits(LimbKind::kRightArm);
  LimbConfig config = LimbConfig::Zero();
  config[0] = kMax;
  config[1] = kMax;
  LimitCheck check = CheckLimits(limits, config);
  EXPECT_EQ(check.joint, LimbJoint::kBaseSwing);
  EXPECT_EQ(check.margin, kMax);  // the true excess, ~1.41 DBL_MAX, saturates
  // The fuzzer's limits: semi-axes 1.047 and DBL_MAX.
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

// corpus/ik_behavior/crash-cursor-jump-huge-key-values: the fuzzer's
// cursor-continuity oracle was wrong, not the behavior. The swing s = 0 lies
// on the edge between a key at y = 5e-62 (value 0) and one at y = -3e-31
// (value 3.5e72), 1.5e-31 of the way: the triangle on one side weights the
// far key 1.5e-31 (the exact barycentric weight), the other 0 (Locate's
// orientations are exact only to a tolerance of the triangle's area). Both
// are the blend of their weights, and they differ by 5e41: a 1.5e-31
// fraction of the keys' values, though the output (~0) is small. Continuity
// across cursors holds relative to the located keys' values, which is what
// the fuzzer now checks; this pins that property of the library (with the
// fuzzer's frame and edit history, the cursors reach both triangles: the
// outputs here are 0 and 5.3e41). No library change, so it passes before
// and after the oracle's fix.
TEST(BodyBehavior, CursorsAgreeRelativeToTheLocatedKeysValues) {
  const std::shared_ptr<const PostureLayout> layout =
      PostureLayout::Create({{"pelvis.translation", JointType::kRootTranslation}});
  Posture neutral(layout);
  const double zero[3] = {0, 0, 0};
  neutral.SetValues(0, zero);
  BodyBehavior b(SwingEllipse{0x1.b333333333333p+0, 0x1.e666666666666p+0}, neutral,
                 DefaultSearch(LimbKind::kRightArm), 0x1.12ae6d3f94fp-6);
  Posture near_key(layout), far_key(layout), side_key(layout);
  const double big[3] = {3.5e72, -2e70, 1};
  const double side[3] = {0.5, 0.25, -1};
  near_key.SetValues(0, zero);
  far_key.SetValues(0, big);
  side_key.SetValues(0, side);
  const Eigen::Vector2d near_swing(0, 0x1.333333333p-204), far_swing(0, -0x1.9p-102);
  // The fuzzer's edit history: a key at s itself, added first and removed.
  const AddKeyResult at_s = b.AddKey(Eigen::Vector2d::Zero(), near_key);
  ASSERT_EQ(at_s.status, BehaviorEditStatus::kOk);
  ASSERT_EQ(b.AddKey(near_swing, near_key).status, BehaviorEditStatus::kOk);
  ASSERT_EQ(b.AddKey(far_swing, far_key).status, BehaviorEditStatus::kOk);
  ASSERT_EQ(b.RemoveKey(at_s.key), BehaviorEditStatus::kOk);
  ASSERT_EQ(b.AddKey(Eigen::Vector2d(-0x1.535b4d03b4f6ep+0, 0x1.921fb54442d18p+0), side_key).status,
            BehaviorEditStatus::kOk);
  const Eigen::Vector2d s(0, 0);
  BehaviorSample sample = b.MakeSample();
  std::vector<Posture> results;
  std::vector<double> far_weights;
  for (int start = -1; start < b.triangulation().TriangleCount(); ++start) {
    BehaviorCursor cursor;
    cursor.triangle = start;
    ASSERT_EQ(b.Evaluate(s, &cursor, &sample), BehaviorStatus::kOk);
    double far_weight = 0;
    double scale = 0;
    for (int k = 0; k < 3; ++k) {
      const Posture& key = b.KeyPosture(sample.keys[static_cast<size_t>(k)]);
      for (double v : key.values(0)) scale = std::max(scale, std::abs(v));
      if (b.Swing(sample.keys[static_cast<size_t>(k)]) == far_swing) {
        far_weight = sample.weights[k];
      }
    }
    // The blend of its own weights, to 1e-9 of the located keys' values.
    EXPECT_NEAR(sample.posture.values(0)[0], far_weight * big[0], 1e-9 * scale) << start;
    results.push_back(sample.posture);
    far_weights.push_back(far_weight);
  }
  const double keys_scale = 3.5e72;
  for (size_t i = 1; i < results.size(); ++i) {
    for (size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(results[i].values(0)[c], results[0].values(0)[c], 1e-9 * keys_scale)
          << "cursor " << i << ", far weights " << far_weights[i] << " and " << far_weights[0];
    }
  }
}

}  // namespace
}  // namespace reach
