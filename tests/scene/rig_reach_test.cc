// Both third-party rigs (BCN_Epileptic.X and CMU 01_01.bvh) load and drive
// whole-body reaching: at the end of each reach the hand is on its goal, the
// feet have stayed put, and the body behavior moved the torso.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "reach/scene/export.h"
#include "reach/scene/scene.h"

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
  const PostureLayout& layout = *c.setup.behaviors[0]->layout();
  const int chest = ch.skeleton().Find(layout.name(4));  // spine_03, the chest
  ASSERT_GE(chest, 0);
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

TEST(RigReach, CmuBvhSkeletonReachesItsGoalsWithTheWholeBody) {
  ExpectRigReaches(kScenes + "/cmu_reach.xml");
}

}  // namespace
}  // namespace reach
