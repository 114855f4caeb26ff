// Both third-party rigs (BCN_Epileptic.X and CMU 01_01.bvh) load and drive
// whole-body reaching: at the end of each reach the hand is on its goal, the
// feet have stayed put, and the body behavior moved the torso. BCN also takes
// the engine's whole-body checks on seeded random goals in the office.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "reach/scene/export.h"
#include "reach/scene/load_error.h"
#include "reach/scene/recorder.h"
#include "reach/scene/scene.h"
#include "reach/engine/stance.h"
#include "reach/ik/math.h"
#include "support/office_environment.h"
#include "support/temp_path.h"
#include "support/test_rigs.h"
#include "support/whole_body.h"

namespace reach {
namespace {

const std::string kScenes = REACH_SOURCE_DIR "/tests/scene/scenes";

struct Reach {
  Hand hand;
  Eigen::Vector3d direction;  // body frame: x left, y up, z forward
  double fraction;            // of the arm's full extension, from the shoulder
};

void ExpectRigReaches(const std::string& file) {
  SceneDesc desc = ReadSceneFile(file);
  const Scene probe = BuildScene(desc, file);
  const SceneCharacter& c = probe.characters[0];
  const Character& ch = *c.setup.character;
  const Pose& init = *c.setup.initial_pose;
  // Targets around each shoulder of p_init, in world space (placement: identity).
  const Reach reaches[] = {
      {Hand::kRight, {-0.3, -0.5, 1.0}, 0.85},  // forward and down
      {Hand::kRight, {-0.2, 0.6, 1.0}, 0.80},   // forward and up
      {Hand::kLeft, {0.5, -0.2, 1.0}, 0.85},    // the left hand, forward-left
      {Hand::kRight, {-1.0, -0.3, 0.3}, 0.90},  // out to the right
  };
  double start = 0.2;
  for (const Reach& r : reaches) {
    const LimbAdapter& arm = ch.limb(ArmOf(r.hand));
    const Eigen::Vector3d shoulder = init.model[static_cast<size_t>(arm.base)].translation;
    const double reach = arm.limb.upper + arm.limb.lower + arm.limb.end_offset.norm();
    TaskDesc t;
    t.character = c.name;
    t.hand = ArmOf(r.hand);
    t.position = shoulder + ch.body_axes() * r.direction.normalized() * (r.fraction * reach);
    t.start = start;
    t.duration = 1.0;
    t.hold = 0.8;
    desc.tasks.push_back(t);
    start += 2.2;
  }
  desc.output.fps = 30;
  auto scene = std::make_shared<const Scene>(BuildScene(desc, file));
  const SceneRecording rec = RunScene(scene);
  const int chest = c.roles.at("spine_03");
  for (size_t i = 0; i < scene->tasks.size(); ++i) {
    const SceneTask& t = scene->tasks[i];
    const double arrived = t.start + t.target.duration + 0.3;  // well into the hold
    const FrameReport* at = nullptr;
    for (const FrameReport& f : rec.report)
      if (at == nullptr && f.time >= arrived) at = &f;
    ASSERT_NE(at, nullptr);
    SCOPED_TRACE(file + " task " + std::to_string(i) + " at t = " + std::to_string(at->time));
    const HandReport& h = at->hands[t.hand == Hand::kRight ? 0 : 1];
    EXPECT_TRUE(h.active);
    EXPECT_EQ(h.status, LimbStatus::kReached) << ToString(h.status);
    EXPECT_LT(h.error, 1e-6);
    EXPECT_LT((h.achieved_ws - t.target.position_ws).norm(), 1e-6);
    EXPECT_LT(at->feet_error, 1e-6);
    if (!c.setup.behaviors[t.hand]) continue;  // the arm alone: no body behavior for that hand
    EXPECT_GT(at->weight_used, 0.2);  // the body behavior is applied
    // Whole body: the chest turned or leaned from p_init.
    const size_t frame = static_cast<size_t>(std::lround(at->time * 30));
    const Transform& now = rec.motions[0].frames[frame][static_cast<size_t>(chest)];
    EXPECT_GT(now.rotation.angularDistance(init.local[static_cast<size_t>(chest)].rotation), 0.005);
  }
}

TEST(RigReach, BcnEpilepticReachesItsGoalsWithTheWholeBody) {
  ExpectRigReaches(kScenes + "/bcn_reach.xml");
}

// The engine's whole-body reach (tests/engine/reach_test.cc) on the imported
// rig, with its mesh-fitted body parts: random goals with an orientation,
// each reached within 1e-6 m and rad, both feet planted, every limb within
// its limits, and no contact inside the body or with the 12k-triangle office.
TEST(RigReach, BcnEpilepticReachesRandomGoalsFreeOfContactsInTheOffice) {
  const std::string file = kScenes + "/bcn_reach.xml";
  const Scene scene = BuildScene(ReadSceneFile(file), file);
  CharacterSetup setup = scene.characters[0].setup;
  // Stand it in the office's frame: its left, up and forward on x, y, z, the
  // root over the origin.
  const Character& ch = *setup.character;
  const Eigen::Quaterniond to_office(Eigen::Matrix3d(ch.body_axes().transpose()));
  Pose init = *setup.initial_pose;
  UpdateModel(ch.skeleton(), &init);
  Eigen::Vector3d root = to_office * (setup.model_to_world * init.model[0].translation);
  root.y() = 0;
  setup.model_to_world = Transform{-root, to_office} * setup.model_to_world;

  // No floor slab: the scene grounds the lowest mesh vertex, and the capsules
  // fitted around the feet reach a little below the soles.
  CollisionWorld collision;
  testing::AddOfficeEnvironment(collision, testing::MakeOfficeEnvironment());
  World world;
  const Entity e = AddCharacter(world, setup, &collision);
  testing::ExpectNoContacts(collision, world, e);  // p_init is free
  TickOptions options;
  options.collision = &collision;
  int reached = 0, tries = 0;
  std::mt19937_64 rng(5);
  for (int i = 0; i < 120; ++i) {
    SCOPED_TRACE("seed 5 target " + std::to_string(i));
    const Hand hand = i % 2 == 0 ? Hand::kRight : Hand::kLeft;
    const testing::Goal goal = testing::RandomGoal(world, e, hand, rng);
    ASSERT_EQ(SetReachTarget(world, e, hand, testing::Target(goal)), TargetStatus::kOk);
    Tick(world, options);
    const ReachOutcome* o = GetOutcome(world, e);
    ++tries;
    // A random arm pose may put the hand into the furniture or the body:
    // then the status says so, and the pose stays free.
    if (o->status == LimbStatus::kReached) {
      ++reached;
      testing::ExpectWholeBodyReach(world, e, hand, goal);
    } else {
      EXPECT_TRUE(o->status == LimbStatus::kCollision || o->status == LimbStatus::kJointLimit)
          << ToString(o->status) << " at " << ToString(o->stage);
    }
    testing::ExpectNoContacts(collision, world, e);
    EXPECT_EQ(ClearReachTarget(world, e, hand), TargetStatus::kOk);
  }
  std::printf("BCN in the office: %d of %d random goals reached\n", reached, tries);
  EXPECT_GE(reached, tries * 3 / 4);
  RemoveCharacter(world, e, &collision);
}

TEST(RigReach, CmuBvhSkeletonReachesItsGoalsWithTheWholeBody) {
  ExpectRigReaches(kScenes + "/cmu_reach.xml");
}

// Boxing_Toes.bvh: centimetres, two spine joints, collar bones.
TEST(RigReach, BoxingToesBvhReachesWithTheShippedBehaviorOnItsTwoSpineJoints) {
  ExpectRigReaches(kScenes + "/boxing_reach.xml");
}

// CMU 01_03.bvh from its rest pose (a T-pose, thighs 20 deg out), relaxed.
TEST(RigReach, CmuBvhFromItsSplayedTPoseStandsRelaxedAndReaches) {
  const std::string file = kScenes + "/cmu_relaxed_reach.xml";
  const Scene scene = LoadScene(file);
  const SceneCharacter& c = scene.characters[0];
  const Stance initial = MeasureStance(*c.setup.character, *c.setup.initial_pose);
  EXPECT_EQ(initial.arms, ArmStance::kDown);
  EXPECT_FALSE(initial.legs_apart) << ToDeg(initial.leg_spread[0]) << " " << ToDeg(initial.leg_spread[1]);
  ExpectRigReaches(file);
}

// Rigs that are not humans, refused with why: a four-legged toon (.X) and a
// chain of bones (FBX).
TEST(RigReach, RigsWithoutHumanLimbsAreRefusedWithWhy) {
  for (const auto& [asset, says] :
       {std::pair{"X/Testwuson.X", "no joint of the right side (a word right or r) is named like its base"},
        std::pair{"FBX/huesitos.fbx", "no joint of the right side (a word right or r) is named like its base"}}) {
    const std::string xml = std::string("<scene version=\"1\">\n  <character name=\"x\" asset=\"${assimp_models}/") +
                            asset + "\"/>\n</scene>\n";
    try {
      (void)BuildScene(ReadScene(xml, "refused.xml"), "refused.xml");
      ADD_FAILURE() << asset << ": no LoadError";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.line(), 2) << asset;
      EXPECT_NE(e.message().find(says), std::string::npos) << e.message();
      EXPECT_NE(e.message().find(" joints: "), std::string::npos) << e.message();
    }
  }
}

// A scene of one rig (test_rigs.h) written as BVH, driven by a shipped
// behavior on the right arm and its mirror image on the left (unless the
// behavior moves the left arm itself).
std::string RigScene(const testing::RigShape& shape, const std::string& name, const std::string& behavior) {
  // Per process (TempPath): parallel tests may write the same rig.
  const std::filesystem::path dir = testing::TempPath("rig_reach");
  std::filesystem::create_directories(dir);
  const std::string bvh = (dir / (name + ".bvh")).string();
  testing::SaveRigBvh(testing::MakeHumanRig(shape), bvh);
  std::string xml = "<scene version=\"1\" name=\"" + name + "\">\n  <character name=\"rig\" asset=\"" + bvh +
                    "\" ground=\"true\">\n    <behavior arm=\"right\" file=\"${resources}/behaviors/" + behavior +
                    ".xml\"/>\n";
  if (behavior != "head_left_arm")
    xml += "    <behavior arm=\"left\" file=\"${resources}/behaviors/" + behavior + ".xml\" mirror=\"true\"/>\n";
  xml += "  </character>\n</scene>\n";
  const std::string file = (dir / (name + "_" + behavior + ".xml")).string();
  std::ofstream(file) << xml;
  return file;
}

// The shipped behaviors, unchanged, on rigs with one to four spine joints,
// without clavicles, without a neck: every reach arrives with the feet
// planted and the chest moved.
TEST(RigReach, TheShippedBehaviorsDriveRigsWithOneToFourSpineJoints) {
  for (const int spine : {1, 2, 3, 4}) {
    testing::RigShape shape;
    shape.spine = spine;
    for (const char* behavior : {"normal", "tired", "head_left_arm"}) {
      SCOPED_TRACE(std::to_string(spine) + " spine joints, " + behavior);
      ExpectRigReaches(RigScene(shape, "spine" + std::to_string(spine), behavior));
    }
  }
}

TEST(RigReach, TheShippedBehaviorsDriveRigsWithoutClaviclesOrNeck) {
  testing::RigShape shape;
  shape.clavicles = false;
  shape.neck = false;
  for (const char* behavior : {"normal", "tired", "head_left_arm"}) {
    SCOPED_TRACE(behavior);
    ExpectRigReaches(RigScene(shape, "bare", behavior));
  }
}

// A rig resting in an A-pose with its legs 12 deg apart stands relaxed by
// default (arms down, legs under the hips) and reaches from there.
TEST(RigReach, ARigInAnAPoseWithLegsApartStandsRelaxedAndReaches) {
  testing::RigShape shape;
  shape.arms_down = 0.7;
  shape.legs_apart = Deg(12);
  const std::string file = RigScene(shape, "apose", "normal");
  const Scene scene = LoadScene(file);
  const SceneCharacter& c = scene.characters[0];
  Pose rest = MakeRestPose(c.setup.character->skeleton());
  UpdateModel(c.setup.character->skeleton(), &rest);
  const Stance at_rest = MeasureStance(*c.setup.character, rest);
  EXPECT_EQ(at_rest.arms, ArmStance::kAPose);
  EXPECT_TRUE(at_rest.legs_apart);
  const Stance initial = MeasureStance(*c.setup.character, *c.setup.initial_pose);
  EXPECT_EQ(initial.arms, ArmStance::kDown);
  EXPECT_FALSE(initial.legs_apart);
  ExpectRigReaches(file);
}

}  // namespace
}  // namespace reach
