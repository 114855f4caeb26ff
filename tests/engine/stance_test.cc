// Stances (T-pose, A-pose, legs apart) and the relaxed standing pose
// (stance.h), on the default character and on rigs of other conventions.
#include "reach/engine/stance.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "reach/engine/default_character.h"
#include "reach/ik/math.h"
#include "test_rig.h"

namespace reach {
namespace {

constexpr LimbKind kLegs[] = {LimbKind::kRightLeg, LimbKind::kLeftLeg};

Pose Rest(const Character& c) {
  Pose p = MakeRestPose(c.skeleton());
  UpdateModel(c.skeleton(), &p);
  return p;
}

double Lowest(const Character& c, const Pose& p) {
  double lowest = 1e300;
  for (const LimbKind leg : kLegs)
    for (const int j : c.limb(leg).subtree)
      lowest = std::min(lowest, p.model[static_cast<size_t>(j)].translation.dot(c.body_axes().col(1)));
  return lowest;
}

// The relaxed pose's properties on any character: arms as RelaxedArmConfig,
// legs under the hips with soft knees bending forward, the feet as level
// as the base pose's (their up axis kept within 1 deg) and as high.
void ExpectRelaxed(const Character& c, const Pose& base, const Pose& relaxed) {
  for (const LimbKind arm : {LimbKind::kRightArm, LimbKind::kLeftArm}) {
    const LimbConfig got = ReadLimbConfig(c, c.limb(arm), relaxed);
    EXPECT_LT((got - RelaxedArmConfig(arm)).norm(), 1e-9) << ToString(arm);
  }
  const Stance s = MeasureStance(c, relaxed);
  EXPECT_EQ(s.arms, ArmStance::kDown);
  EXPECT_FALSE(s.legs_apart);
  const Eigen::Vector3d up = c.body_axes().col(1), forward = c.body_axes().col(2);
  for (size_t i = 0; i < 2; ++i) {
    const LimbAdapter& leg = c.limb(kLegs[i]);
    EXPECT_LT(std::abs(s.leg_spread[i]), Deg(1)) << ToString(kLegs[i]);
    const LimbConfig got = ReadLimbConfig(c, leg, relaxed);
    EXPECT_NEAR(got[3], Deg(10), 1e-9);
    // The knee in front of the hip-ankle line.
    const Eigen::Vector3d hip = relaxed.model[static_cast<size_t>(leg.base)].translation;
    const Eigen::Vector3d knee = relaxed.model[static_cast<size_t>(leg.mid)].translation;
    const Eigen::Vector3d ankle = relaxed.model[static_cast<size_t>(leg.end)].translation;
    EXPECT_GT((knee - 0.5 * (hip + ankle)).dot(forward), 0.005) << ToString(kLegs[i]);
    const Eigen::Quaterniond was = base.model[static_cast<size_t>(leg.end)].rotation;
    const Eigen::Quaterniond now = relaxed.model[static_cast<size_t>(leg.end)].rotation;
    // The foot's own axes as the base pose has them, seen in the body's up.
    const Eigen::Vector3d foot_up_was = was.conjugate() * up, foot_up_now = now.conjugate() * up;
    EXPECT_LT(std::acos(std::clamp(foot_up_was.dot(foot_up_now), -1.0, 1.0)), Deg(1)) << ToString(kLegs[i]);
  }
  EXPECT_NEAR(Lowest(c, relaxed), Lowest(c, base), 1e-9);
}

TEST(Stance, TheDefaultCharacterRestsInATPoseAndItsInitialPoseHasTheArmsDown) {
  const std::shared_ptr<const Character> c = MakeDefaultCharacter();
  const Stance rest = MeasureStance(*c, Rest(*c));
  EXPECT_EQ(rest.arms, ArmStance::kTPose);
  EXPECT_NEAR(rest.arm_raise[0], Deg(90), Deg(8));
  EXPECT_NEAR(rest.arm_raise[1], Deg(90), Deg(8));
  EXPECT_FALSE(rest.legs_apart);
  EXPECT_TRUE(LimbsToRelax(rest)[LimbKind::kRightArm]);  // always
  EXPECT_TRUE(LimbsToRelax(rest)[LimbKind::kLeftArm]);
  EXPECT_FALSE(LimbsToRelax(rest)[LimbKind::kRightLeg]);
  EXPECT_FALSE(LimbsToRelax(rest)[LimbKind::kLeftLeg]);
  const Stance init = MeasureStance(*c, MakeDefaultInitialPose(*c));
  EXPECT_EQ(init.arms, ArmStance::kDown);
}

TEST(Stance, RelaxingTheDefaultCharactersRestPose) {
  const std::shared_ptr<const Character> c = MakeDefaultCharacter();
  const Pose rest = Rest(*c);
  ExpectRelaxed(*c, rest, RelaxedPose(*c, rest));
}

// The engine tests' second rig: z up facing +y, bones along local +y with a
// roll, an A-pose with bent elbows and knees.
TEST(Stance, RelaxingARigOfOtherConventionsInAnAPose) {
  const test::TestRig rig = test::MakeTestRig();
  const Pose rest = Rest(*rig.character);
  const Stance s = MeasureStance(*rig.character, rest);
  EXPECT_EQ(s.arms, ArmStance::kAPose) << ToDeg(s.arm_raise[0]);
  ExpectRelaxed(*rig.character, rest, RelaxedPose(*rig.character, rest));
}

// Legs turned out 12 deg each at rest: measured apart, relaxed under the
// hips, the body lowered so that the feet stay on their floor.
TEST(Stance, LegsApartComeUnderTheHips) {
  std::vector<JointDef> joints;
  const std::shared_ptr<const Skeleton> skeleton = MakeDefaultSkeleton();
  const Skeleton& d = *skeleton;
  for (int j = 0; j < d.joint_count(); ++j) {
    JointDef def{d.name(j), d.parent(j), d.rest_local(j)};
    const double side = def.name.back() == 'r' ? -1 : 1;  // out: the right foot to -x, the left to +x
    if (def.name == "thigh_r" || def.name == "thigh_l")
      def.rest.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(side * Deg(12), Eigen::Vector3d::UnitZ()));
    joints.push_back(def);
  }
  const auto c = std::make_shared<const Character>(std::make_shared<const Skeleton>(joints), DefaultCharacterDef());
  const Pose rest = Rest(*c);
  const Stance s = MeasureStance(*c, rest);
  EXPECT_TRUE(s.legs_apart);
  EXPECT_NEAR(s.leg_spread[0], Deg(12), Deg(0.5));
  EXPECT_NEAR(s.leg_spread[1], Deg(12), Deg(0.5));
  EXPECT_TRUE(LimbsToRelax(s)[LimbKind::kRightLeg]);
  EXPECT_TRUE(LimbsToRelax(s)[LimbKind::kLeftLeg]);
  const Pose relaxed = RelaxedPose(*c, rest);
  ExpectRelaxed(*c, rest, relaxed);
  // A straightened leg reaches lower than one turned out: the body comes up
  // by about (1 - cos 12 deg) of the leg, less what the soft knee takes.
  const size_t pelvis = static_cast<size_t>(c->skeleton().Find("pelvis"));
  const double lift = relaxed.model[pelvis].translation.y() - rest.model[pelvis].translation.y();
  EXPECT_GT(lift, 0.005);
  EXPECT_LT(lift, 0.85 * (1 - std::cos(Deg(12))));
}

TEST(Stance, OnlyTheLimbsAskedForAreRelaxed) {
  const std::shared_ptr<const Character> c = MakeDefaultCharacter();
  const Pose rest = Rest(*c);
  const Pose arms = RelaxedPose(*c, rest, {{true, true, false, false}});
  for (const LimbKind leg : kLegs)
    for (const int j : c->limb(leg).chain)
      EXPECT_TRUE(arms.local[static_cast<size_t>(j)].rotation.isApprox(rest.local[static_cast<size_t>(j)].rotation));
  const Pose legs = RelaxedPose(*c, rest, {{false, false, true, true}});
  EXPECT_EQ(MeasureStance(*c, legs).arms, ArmStance::kTPose);
}

}  // namespace
}  // namespace reach
