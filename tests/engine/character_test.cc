#include "reach/engine/character.h"

#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "reach/engine/default_character.h"
#include "reach/engine/pose.h"
#include "reach/ik/swing_twist.h"
#include "support/random.h"
#include "test_rig.h"

namespace reach {
namespace {

using testing::AngleBetween;

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr LimbKind kLimbs[] = {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                               LimbKind::kLeftLeg};

struct Rig {
  const char* name;
  std::shared_ptr<const Character> character;
  BehaviorJointNames names;
};

std::vector<Rig> Rigs() {
  const test::TestRig t = test::MakeTestRig();
  return {{"default", MakeDefaultCharacter(), BehaviorJointNames{}},
          {"test-rig", t.character, t.behavior_names}};
}

// A configuration well inside the limits (70% of each range, swings inside
// 70% of their ellipse), away from the swing singularity.
LimbConfig RandomConfig(const LimbLimits& l, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto swing = [&](const SwingEllipse& e) {
    Vector2d s;
    do s = Vector2d(u(rng), u(rng));
    while (s.squaredNorm() > 1);
    return Vector2d(0.7 * e.rx * s.x(), 0.7 * e.ry * s.y());
  };
  auto range = [&](const Range& r) {
    const double mid = 0.5 * (r.min + r.max), half = 0.35 * (r.max - r.min);
    return mid + half * u(rng);
  };
  const Vector2d bs = swing(l.base_swing), es = swing(l.end_swing);
  LimbConfig c;
  c << bs.x(), bs.y(), range(l.base_twist), range(l.mid_flexion), range(l.mid_twist), es.x(), es.y();
  return c;
}

TEST(LimbAdapter, BaseFrameHasTheCanonicalBodyAxes) {
  for (const Rig& rig : Rigs()) {
    SCOPED_TRACE(rig.name);
    const Character& ch = *rig.character;
    const Pose rest = MakeRestPose(ch.skeleton());
    for (LimbKind kind : kLimbs) {
      SCOPED_TRACE(ToString(kind));
      const LimbAdapter& limb = ch.limb(kind);
      const Transform frame = LimbBaseFrame(limb, rest);
      const Matrix3d expected = ch.body_axes() * CanonicalAxes(kind);
      EXPECT_TRUE(frame.rotation.toRotationMatrix().isApprox(expected, 1e-12));
      EXPECT_TRUE(frame.translation.isApprox(rest.model[limb.base].translation, 1e-12));
    }
  }
}

// Calls check(ch, limb, pose, fk) for 200 seeded random poses of each limb
// of each rig, with the limb posed in `pose` and fk its canonical FK.
template <class Check>
void ForEachRandomPosedLimb(uint64_t seed, Check check) {
  for (const Rig& rig : Rigs()) {
    SCOPED_TRACE(rig.name);
    const Character& ch = *rig.character;
    std::mt19937_64 rng(seed);
    for (int trial = 0; trial < 200; ++trial) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
      Pose pose = MakeRestPose(ch.skeleton());
      for (LimbKind kind : kLimbs) {
        SCOPED_TRACE(ToString(kind));
        const LimbAdapter& limb = ch.limb(kind);
        const LimbConfig config = RandomConfig(limb.limb.limits, rng);
        ApplyLimbConfig(ch, limb, config, &pose);
        check(ch, limb, pose, ForwardKinematics(limb.limb, config));
      }
    }
  }
}

TEST(LimbAdapter, PlacesTheRigExactlyWhereCanonicalForwardKinematicsSays) {
  ForEachRandomPosedLimb(7, [](const Character& ch, const LimbAdapter& limb, const Pose& pose,
                               const LimbPose& fk) {
    const Transform frame_inv = LimbBaseFrame(limb, pose).Inverse();
    const LimbEnd end = ReadLimbEnd(limb, pose);
    EXPECT_LT((frame_inv * end.mid - fk.mid).norm(), 1e-12);
    EXPECT_LT((frame_inv * end.end - fk.end).norm(), 1e-12);
    EXPECT_LT((frame_inv * end.effector - fk.effector).norm(), 1e-12);
    EXPECT_LT(AngleBetween(frame_inv.rotation * end.orientation, fk.end_rotation), 1e-12);
    // The rig's own bones keep their lengths: the model matches a full update.
    Pose full = pose;
    UpdateModel(ch.skeleton(), &full);
    EXPECT_LT((full.model[limb.end].translation - end.end).norm(), 1e-12);
  });
}

// The goal an engine hands the solver: the model-space effector and end
// orientation of a posed limb, brought into its base frame, are canonical FK's.
TEST(LimbGoalInFrame, GivesTheCanonicalEffectorAndEndOrientationOfAPosedLimb) {
  ForEachRandomPosedLimb(11, [](const Character&, const LimbAdapter& limb, const Pose& pose,
                                const LimbPose& fk) {
    const LimbEnd end = ReadLimbEnd(limb, pose);
    const LimbGoal goal =
        LimbGoalInFrame(LimbBaseFrame(limb, pose), end.effector, end.orientation, true, true);
    EXPECT_LT((goal.position - fk.effector).norm(), 1e-12);
    EXPECT_LT(AngleBetween(goal.orientation, fk.end_rotation), 1e-12);
    EXPECT_NEAR(goal.orientation.norm(), 1.0, 1e-15);
    EXPECT_TRUE(goal.has_orientation);
    EXPECT_TRUE(goal.for_effector);
    const LimbGoal joint = LimbGoalInFrame(LimbBaseFrame(limb, pose), end.end,
                                           end.orientation, false, false);
    EXPECT_LT((joint.position - fk.end).norm(), 1e-12);
    EXPECT_FALSE(joint.has_orientation);
    EXPECT_FALSE(joint.for_effector);
  });
}

TEST(LimbAdapter, ReadLimbConfigInvertsApplyLimbConfig) {
  for (const Rig& rig : Rigs()) {
    SCOPED_TRACE(rig.name);
    const Character& ch = *rig.character;
    std::mt19937_64 rng(11);
    Pose pose = MakeRestPose(ch.skeleton());
    for (int trial = 0; trial < 200; ++trial) {
      SCOPED_TRACE("seed 11 trial " + std::to_string(trial));
      for (LimbKind kind : kLimbs) {
        const LimbAdapter& limb = ch.limb(kind);
        const LimbConfig config = RandomConfig(limb.limb.limits, rng);
        ApplyLimbConfig(ch, limb, config, &pose);
        const LimbConfig back = ReadLimbConfig(ch, limb, pose);
        EXPECT_LT((back - config).cwiseAbs().maxCoeff(), 1e-9) << ToString(kind) << "\n"
                                                               << config.transpose() << "\n"
                                                               << back.transpose();
      }
    }
  }
}

TEST(LimbAdapter, RestPoseIsItsOwnCanonicalConfiguration) {
  for (const Rig& rig : Rigs()) {
    SCOPED_TRACE(rig.name);
    const Character& ch = *rig.character;
    const Skeleton& sk = ch.skeleton();
    const Pose rest = MakeRestPose(sk);
    for (LimbKind kind : kLimbs) {
      SCOPED_TRACE(ToString(kind));
      const LimbAdapter& limb = ch.limb(kind);
      const LimbConfig config = ReadLimbConfig(ch, limb, rest);
      EXPECT_NEAR(config[2], 0, 1e-12);  // the rest maps to base twist 0
      Pose pose = rest;
      ApplyLimbConfig(ch, limb, config, &pose);
      for (int j : limb.chain) {
        EXPECT_LT((pose.model[j].translation - rest.model[j].translation).norm(), 1e-12) << sk.name(j);
        EXPECT_LT(AngleBetween(pose.model[j].rotation, rest.model[j].rotation), 1e-12) << sk.name(j);
      }
    }
  }
}

TEST(LimbAdapter, FindsTheTestRigsBendsAndLengths) {
  const test::TestRig rig = test::MakeTestRig();
  const Character& ch = *rig.character;
  const Pose rest = MakeRestPose(ch.skeleton());
  for (LimbKind arm : {LimbKind::kRightArm, LimbKind::kLeftArm}) {
    const LimbAdapter& limb = ch.limb(arm);
    EXPECT_NEAR(limb.limb.upper, 0.27, 1e-12);
    EXPECT_NEAR(limb.limb.lower, 0.24, 1e-12);
    EXPECT_NEAR(limb.limb.end_offset.norm(), 0.075, 1e-12);
    const LimbConfig c = ReadLimbConfig(ch, limb, rest);
    EXPECT_NEAR(c[3], Deg(10), 1e-9);  // the elbow bent 10 deg forward
    // A-pose: the base swing lowers the arm 40 deg (sx > 0 lowers both arms
    // in their own frames; the left's frame has y down, so its sx flips).
    EXPECT_NEAR(std::abs(c[0]), Deg(40), 1e-9);
    EXPECT_NEAR(c[1], 0, 1e-9);
  }
  // The right arm's chain holds its twist bone.
  EXPECT_EQ(ch.limb(LimbKind::kRightArm).chain.size(), 4u);
  EXPECT_EQ(ch.limb(LimbKind::kLeftArm).chain.size(), 3u);
  for (LimbKind leg : {LimbKind::kRightLeg, LimbKind::kLeftLeg}) {
    const LimbConfig c = ReadLimbConfig(ch, ch.limb(leg), rest);
    EXPECT_GT(c[3], Deg(3));  // knee bent, the shin swinging back (+x)
    EXPECT_LT(c[3], Deg(5));
  }
}

TEST(Character, RejectsUnknownJointsNamingThem) {
  CharacterDef def = DefaultCharacterDef();
  def.limbs[static_cast<int>(LimbKind::kLeftLeg)].mid = "knee_of_nobody";
  try {
    Character c(MakeDefaultSkeleton(), def);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("knee_of_nobody"), std::string::npos) << what;
    EXPECT_NE(what.find("left-leg"), std::string::npos) << what;
  }
}

TEST(Character, RejectsLimbsThatAreNotChains) {
  CharacterDef def = DefaultCharacterDef();
  def.limbs[0].mid = "calf_r";  // not below upperarm_r
  EXPECT_THROW(Character(MakeDefaultSkeleton(), def), std::invalid_argument);
  def = DefaultCharacterDef();
  def.limbs[1] = def.limbs[0];  // two limbs sharing joints
  EXPECT_THROW(Character(MakeDefaultSkeleton(), def), std::invalid_argument);
}

TEST(Character, RejectsBodyAxesThatAreNotOrthonormal) {
  CharacterDef def = DefaultCharacterDef();
  def.forward = Vector3d(0, 0.1, 1).normalized();
  EXPECT_THROW(Character(MakeDefaultSkeleton(), def), std::invalid_argument);
  def.forward = Vector3d(0, 0, 2);
  EXPECT_THROW(Character(MakeDefaultSkeleton(), def), std::invalid_argument);
}

TEST(PostureBinding, ApplyThenReadGivesTheSameValues) {
  for (const Rig& rig : Rigs()) {
    SCOPED_TRACE(rig.name);
    const auto layout = DefaultBehaviorLayout(rig.names);
    const PostureBinding binding(rig.character, layout);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 100; ++trial) {
      SCOPED_TRACE("seed 3 trial " + std::to_string(trial));
      Posture in(layout);
      for (int j = 0; j < layout->joint_count(); ++j) {
        if (layout->type(j) == JointType::kRootTranslation)
          in.SetTranslation(j, Vector3d(u(rng), u(rng), u(rng)) * 0.2);
        else
          in.SetBall(j, Vector2d(u(rng), u(rng)) * 1.5, 2.5 * u(rng));
      }
      Pose pose = MakeRestPose(rig.character->skeleton());
      binding.Apply(in, &pose);
      Posture out(layout);
      binding.Read(pose, &out);
      ASSERT_TRUE(out.all_set());
      EXPECT_LT((out.values() - in.values()).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(PostureBinding, UnsetJointsAreLeftAlone) {
  const auto character = MakeDefaultCharacter();
  const auto layout = DefaultBehaviorLayout();
  const PostureBinding binding(character, layout);
  Posture p(layout);
  p.SetBall(layout->Find("spine_02"), Vector2d(0.1, 0.2), 0.3);
  Pose pose = MakeRestPose(character->skeleton());
  const Pose before = pose;
  binding.Apply(p, &pose);
  for (int j = 0; j < character->skeleton().joint_count(); ++j) {
    const bool edited = j == character->skeleton().Find("spine_02");
    EXPECT_EQ(pose.local[j].rotation.isApprox(before.local[j].rotation, 1e-15), !edited)
        << character->skeleton().name(j);
  }
}

// Posture values mean the same motion on both rigs, whatever their bone axes.
TEST(PostureBinding, ValuesMeanTheSameMotionOnEveryRig) {
  for (const Rig& rig : Rigs()) {
    SCOPED_TRACE(rig.name);
    const Character& ch = *rig.character;
    const Skeleton& sk = ch.skeleton();
    const auto layout = DefaultBehaviorLayout(rig.names);
    const PostureBinding binding(rig.character, layout);
    const Matrix3d body = ch.body_axes();  // model <- body
    const int head = sk.Find(rig.names.head);
    auto head_in_body = [&](const Posture& p) {
      Pose pose = MakeRestPose(sk);
      binding.Apply(p, &pose);
      UpdateModel(sk, &pose);
      return Vector3d(body.transpose() * pose.model[head].translation);
    };
    Posture rest(layout);
    const Vector3d h0 = head_in_body(rest);
    auto spine = [&](const Vector2d& s, double t) {
      Posture p(layout);
      for (const std::string& name : rig.names.spine) p.SetBall(layout->Find(name), s, t);
      return p;
    };
    // sy > 0 leans forward (+z body), sx > 0 bends to the right (-x body).
    const Vector3d lean = head_in_body(spine(Vector2d(0, 0.2), 0)) - h0;
    EXPECT_GT(lean.z(), 0.05);
    EXPECT_LT(std::abs(lean.x()), 1e-9);
    const Vector3d bend = head_in_body(spine(Vector2d(0.2, 0), 0)) - h0;
    EXPECT_LT(bend.x(), -0.05);
    EXPECT_LT(std::abs(bend.z()), 0.02);
    // twist > 0 turns the chest to the left: the right shoulder comes forward.
    Pose turned = MakeRestPose(sk);
    binding.Apply(spine(Vector2d::Zero(), 0.3), &turned);
    UpdateModel(sk, &turned);
    const int shoulder_r = ch.limb(LimbKind::kRightArm).base;
    const Vector3d moved = body.transpose() * (turned.model[shoulder_r].translation -
                                              sk.rest_model(shoulder_r).translation);
    EXPECT_GT(moved.z(), 0.02);
    // The pelvis translation is in the body frame: +x is to the character's left.
    Posture shift(layout);
    shift.SetTranslation(layout->Find(rig.names.pelvis + ".translation"), Vector3d(0.1, -0.05, 0.02));
    const Vector3d shifted = head_in_body(shift) - h0;
    EXPECT_TRUE(shifted.isApprox(Vector3d(0.1, -0.05, 0.02), 1e-12)) << shifted.transpose();
  }
}

TEST(PostureBinding, LimbJointsCarryTheLimbConfiguration) {
  for (const Rig& rig : Rigs()) {
    SCOPED_TRACE(rig.name);
    const Character& ch = *rig.character;
    const Skeleton& sk = ch.skeleton();
    const LimbAdapter& arm = ch.limb(LimbKind::kLeftArm);
    const auto layout = PostureLayout::Create({{sk.name(arm.base), JointType::kBall},
                                               {sk.name(arm.mid), JointType::kEuler2},
                                               {sk.name(arm.end), JointType::kBall}});
    ASSERT_NE(layout, nullptr);
    const PostureBinding binding(rig.character, layout);
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 50; ++trial) {
      const LimbConfig c = RandomConfig(arm.limb.limits, rng);
      Posture p(layout);
      p.SetBall(0, Vector2d(c[0], c[1]), c[2]);
      p.SetEuler2(1, c[3], c[4]);
      p.SetBall(2, Vector2d(c[5], c[6]), 0);
      Pose pose = MakeRestPose(sk);
      binding.Apply(p, &pose);
      EXPECT_LT((ReadLimbConfig(ch, arm, pose) - c).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    }
  }
}

TEST(PostureBinding, RejectsLayoutJointsTheSkeletonLacks) {
  const auto layout = PostureLayout::Create({{"tail", JointType::kHinge}});
  ASSERT_NE(layout, nullptr);
  EXPECT_THROW(PostureBinding(MakeDefaultCharacter(), layout), std::invalid_argument);
}

}  // namespace
}  // namespace reach
