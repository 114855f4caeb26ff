#include "reach/ik/limb.h"

#include <cmath>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "reach/ik/math.h"
#include "reach/ik/swing_twist.h"

namespace reach {
namespace {

constexpr LimbKind kKinds[] = {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                               LimbKind::kLeftLeg};

bool IsArm(LimbKind k) { return k == LimbKind::kRightArm || k == LimbKind::kLeftArm; }

// Body frame: x = character's left, y = up, z = forward.
const Eigen::Vector3d kLeft = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kUp = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kForward = Eigen::Vector3d::UnitZ();

TEST(LimbKind, HasTheCliNames) {
  EXPECT_STREQ(ToString(LimbKind::kRightArm), "right-arm");
  EXPECT_STREQ(ToString(LimbKind::kLeftArm), "left-arm");
  EXPECT_STREQ(ToString(LimbKind::kRightLeg), "right-leg");
  EXPECT_STREQ(ToString(LimbKind::kLeftLeg), "left-leg");
}

TEST(CanonicalAxes, AreRightHandedAndFollowTheTable) {
  for (LimbKind k : kKinds) {
    const Eigen::Matrix3d a = CanonicalAxes(k);
    SCOPED_TRACE(ToString(k));
    EXPECT_LE((a.transpose() * a - Eigen::Matrix3d::Identity()).norm(), 1e-15);
    EXPECT_NEAR(a.determinant(), 1.0, 1e-15);
    // y = z x x (equivalently x = y x z, paper "Framework").
    EXPECT_LE((a.col(1) - a.col(2).cross(a.col(0))).norm(), 1e-15);
  }
  const Eigen::Matrix3d ra = CanonicalAxes(LimbKind::kRightArm);
  EXPECT_EQ(ra.col(0), kForward);
  EXPECT_EQ(ra.col(1), kUp);
  EXPECT_EQ(ra.col(2), -kLeft);
  const Eigen::Matrix3d la = CanonicalAxes(LimbKind::kLeftArm);
  EXPECT_EQ(la.col(0), kForward);
  EXPECT_EQ(la.col(1), -kUp);
  EXPECT_EQ(la.col(2), kLeft);
  for (LimbKind k : {LimbKind::kRightLeg, LimbKind::kLeftLeg}) {
    const Eigen::Matrix3d l = CanonicalAxes(k);
    EXPECT_EQ(l.col(0), -kForward);
    EXPECT_EQ(l.col(1), kLeft);
    EXPECT_EQ(l.col(2), -kUp);
  }
}

// The mirror x -> -x of the body maps each right limb's canonical frame onto
// the left one's up to the reflection y -> -y; that is what lets the left
// limbs reuse the right limbs' limits with the twists flipped.
TEST(CanonicalAxes, LeftIsTheMirrorOfRightReflectedInY) {
  const Eigen::Matrix3d mirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const Eigen::Matrix3d reflect_y = Eigen::Vector3d(1, -1, 1).asDiagonal();
  const std::pair<LimbKind, LimbKind> pairs[] = {{LimbKind::kRightArm, LimbKind::kLeftArm},
                                                 {LimbKind::kRightLeg, LimbKind::kLeftLeg}};
  for (const auto& [right, left] : pairs) {
    const Eigen::Matrix3d m =
        CanonicalAxes(left).transpose() * mirror * CanonicalAxes(right);
    EXPECT_LE((m - reflect_y).norm(), 1e-15) << ToString(right);
  }
}

TEST(IsMirrored, IsTrueForLeftLimbs) {
  EXPECT_FALSE(IsMirrored(LimbKind::kRightArm));
  EXPECT_TRUE(IsMirrored(LimbKind::kLeftArm));
  EXPECT_FALSE(IsMirrored(LimbKind::kRightLeg));
  EXPECT_TRUE(IsMirrored(LimbKind::kLeftLeg));
}

TEST(DefaultLimits, AreValidHumanRanges) {
  for (LimbKind k : kKinds) {
    const LimbLimits l = DefaultLimits(k);
    SCOPED_TRACE(ToString(k));
    // Swings positive and far from the singularity at pi.
    for (const SwingEllipse& e : {l.base_swing, l.end_swing}) {
      EXPECT_GT(e.rx, Deg(10));
      EXPECT_GT(e.ry, Deg(10));
      EXPECT_LE(e.rx, Deg(120));
      EXPECT_LE(e.ry, Deg(120));
    }
    // The zero posture is inside every range; eq. 2 gives v3 in [0, pi].
    for (const Range& r : {l.base_twist, l.mid_flexion, l.mid_twist}) {
      EXPECT_LE(r.min, 0.0);
      EXPECT_GE(r.max, 0.0);
      EXPECT_LT(r.max - r.min, 2 * kPi);
    }
    EXPECT_EQ(l.mid_flexion.min, 0.0);
    EXPECT_GT(l.mid_flexion.max, Deg(120));  // elbows and knees fold past 120 deg
    EXPECT_LT(l.mid_flexion.max, kPi);
    EXPECT_TRUE(CheckLimits(l, LimbConfig::Zero()).ok());
  }
  // The shoulder moves more than the hip sideways; the wrist less than both.
  EXPECT_GT(DefaultLimits(LimbKind::kRightArm).base_swing.rx,
            DefaultLimits(LimbKind::kRightLeg).base_swing.rx);
  EXPECT_LT(DefaultLimits(LimbKind::kRightArm).end_swing.rx,
            DefaultLimits(LimbKind::kRightArm).base_swing.rx);
}

TEST(DefaultLimits, LeftLimbsMirrorTheRightOnes) {
  const std::pair<LimbKind, LimbKind> pairs[] = {{LimbKind::kRightArm, LimbKind::kLeftArm},
                                                 {LimbKind::kRightLeg, LimbKind::kLeftLeg}};
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (const auto& [right, left] : pairs) {
    const LimbLimits r = DefaultLimits(right);
    const LimbLimits l = DefaultLimits(left);
    EXPECT_EQ(l.base_twist.min, -r.base_twist.max);
    EXPECT_EQ(l.base_twist.max, -r.base_twist.min);
    EXPECT_EQ(l.mid_twist.min, -r.mid_twist.max);
    EXPECT_EQ(l.mid_twist.max, -r.mid_twist.min);
    // A config is valid on the right exactly when its mirror is on the left.
    for (int i = 0; i < 2000; ++i) {
      LimbConfig c;
      for (int k = 0; k < 7; ++k) c[k] = u(rng);
      LimbConfig m = c;
      m[0] = -c[0];
      m[2] = -c[2];
      m[4] = -c[4];
      m[5] = -c[5];
      EXPECT_EQ(CheckLimits(r, c).joint, CheckLimits(l, m).joint) << "seed 31 case " << i;
    }
  }
}

TEST(MakeLimb, SetsLengthsAndDefaultLimits) {
  const Limb limb = MakeLimb(LimbKind::kLeftLeg, 0.44, 0.42);
  EXPECT_EQ(limb.kind, LimbKind::kLeftLeg);
  EXPECT_EQ(limb.upper, 0.44);
  EXPECT_EQ(limb.lower, 0.42);
  EXPECT_EQ(limb.end_offset, Eigen::Vector3d::Zero());
  EXPECT_EQ(limb.limits.base_twist.min, DefaultLimits(LimbKind::kLeftLeg).base_twist.min);
  EXPECT_EQ(limb.limits.mid_flexion.max, DefaultLimits(LimbKind::kLeftLeg).mid_flexion.max);
}

TEST(ForwardKinematics, ZeroPostureLiesAlongZ) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.25);
  limb.end_offset = Eigen::Vector3d(0.01, 0.02, 0.08);
  const LimbPose p = ForwardKinematics(limb, LimbConfig::Zero());
  EXPECT_LE((p.mid - Eigen::Vector3d(0, 0, 0.3)).norm(), 1e-15);
  EXPECT_LE((p.end - Eigen::Vector3d(0, 0, 0.55)).norm(), 1e-15);
  EXPECT_LE((p.effector - Eigen::Vector3d(0.01, 0.02, 0.63)).norm(), 1e-15);
  EXPECT_LE(p.end_rotation.angularDistance(Eigen::Quaterniond::Identity()), 1e-15);
}

TEST(ForwardKinematics, FlexionSwingsTheLowerLimbTowardX) {
  const Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.25);
  LimbConfig c = LimbConfig::Zero();
  c[3] = kPi / 2;
  const LimbPose p = ForwardKinematics(limb, c);
  EXPECT_LE((p.end - Eigen::Vector3d(0.25, 0, 0.3)).norm(), 1e-15);
  // The mid twist turns the mid frame about the lower limb, not the end point.
  c[4] = 0.7;
  const LimbPose t = ForwardKinematics(limb, c);
  EXPECT_LE((t.end - p.end).norm(), 1e-15);
  EXPECT_LE((t.mid_rotation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
}

// In the body frame an elbow bends the forearm forward and a knee bends the
// shin backward (limb.h: knees flex toward +x = backward).
TEST(ForwardKinematics, ElbowsBendForwardAndKneesBackwardInTheBody) {
  for (LimbKind k : kKinds) {
    const Limb limb = MakeLimb(k, 0.4, 0.4);
    LimbConfig c = LimbConfig::Zero();
    c[3] = Deg(60);
    const LimbPose p = ForwardKinematics(limb, c);
    const Eigen::Vector3d lower_body = CanonicalAxes(k) * (p.end - p.mid);
    SCOPED_TRACE(ToString(k));
    if (IsArm(k)) {
      EXPECT_GT(lower_body.dot(kForward), 0.3);
    } else {
      EXPECT_LT(lower_body.dot(kForward), -0.3);
    }
  }
}

TEST(ForwardKinematics, ComposesTheJointRotationsInTheDocumentedOrder) {
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Limb limb = MakeLimb(LimbKind::kLeftLeg, 0.44, 0.42);
  limb.end_offset = Eigen::Vector3d(-0.1, 0.0, 0.05);
  for (int i = 0; i < 1000; ++i) {
    LimbConfig c;
    for (int k = 0; k < 7; ++k) c[k] = u(rng);
    const LimbPose p = ForwardKinematics(limb, c);
    const Eigen::Quaterniond base = ComposeSwingTwist({{c[0], c[1]}, c[2]});
    const Eigen::Quaterniond flex(Eigen::AngleAxisd(c[3], Eigen::Vector3d::UnitY()));
    const Eigen::Quaterniond end = base * flex * TwistQuat(c[4]) * SwingQuat({c[5], c[6]});
    EXPECT_LE(p.base_rotation.angularDistance(base), 1e-14) << "seed 32 case " << i;
    EXPECT_LE(p.end_rotation.angularDistance(end), 1e-14) << "seed 32 case " << i;
    EXPECT_NEAR((p.mid).norm(), 0.44, 1e-15);
    EXPECT_NEAR((p.end - p.mid).norm(), 0.42, 1e-15);
    EXPECT_LE((p.effector - p.end - end * limb.end_offset).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace reach
