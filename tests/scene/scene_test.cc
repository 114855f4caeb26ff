#include "reach/scene/scene.h"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "reach/engine/default_character.h"
#include "reach/ik/math.h"
#include "reach/scene/scene_limits.h"

namespace reach {
namespace {

const std::string kScenes = REACH_SOURCE_DIR "/resources/scenes";

TEST(LoadScene, EveryResourceSceneLoads) {
  for (const char* name : {"example", "default", "figure10", "figure11"}) {
    SCOPED_TRACE(name);
    const Scene s = LoadScene(kScenes + "/" + name + ".xml");
    EXPECT_FALSE(s.characters.empty());
    EXPECT_FALSE(s.tasks.empty());
    EXPECT_GT(s.end_time, 0);
    for (const SceneCharacter& c : s.characters) {
      ASSERT_TRUE(c.setup.character != nullptr);
      ASSERT_TRUE(c.setup.initial_pose.has_value());
      EXPECT_FALSE(c.setup.parts.empty());
      EXPECT_LE(static_cast<int>(c.setup.parts.size()), kMaxBodyParts);
      ASSERT_TRUE(c.setup.behaviors[0] != nullptr) << c.name;
    }
  }
}

TEST(LoadScene, DefaultSceneUsesBcnEpilepticInTheTwelveThousandTriangleRoom) {
  const Scene s = LoadScene(kScenes + "/default.xml");
  ASSERT_EQ(s.characters.size(), 1u);
  const SceneCharacter& c = s.characters[0];
  EXPECT_EQ(c.asset, REACH_ASSIMP_MODELS_DIR "/X/BCN_Epileptic.X");
  EXPECT_EQ(c.meshes.size(), 3u);
  const Character& ch = *c.setup.character;
  EXPECT_EQ(ch.skeleton().name(ch.limb(LimbKind::kRightArm).end), "B_Hand_Right");
  EXPECT_EQ(ch.skeleton().name(ch.limb(LimbKind::kLeftLeg).base), "B_Hip_Left");
  // The palm: half way to the finger root, along the hand.
  EXPECT_NEAR(ch.limb(LimbKind::kRightArm).limb.end_offset.norm(), 0.0445, 1e-3);
  // Both behaviors on one layout: the left is the mirrored normal behavior.
  ASSERT_TRUE(c.setup.behaviors[1] != nullptr);
  EXPECT_EQ(c.setup.behaviors[0]->layout(), c.setup.behaviors[1]->layout());
  EXPECT_GE(s.triangle_count, 12000);
  // Standing on the floor: the lowest skinned vertex at y = 0.
  double lowest = 1e9;
  for (const SkinnedMesh& m : c.meshes)
    for (const Eigen::Vector3d& v : m.vertices) lowest = std::min(lowest, v.y());
  EXPECT_NEAR(lowest, 0.0, 1e-9);
}

TEST(LoadScene, FallbackReplacesAMissingAssetWithTheBuiltInCharacter) {
  SceneDesc d = ReadSceneFile(kScenes + "/default.xml");
  d.characters[0].asset = "${scene_dir}/not_installed.X";
  const Scene s = BuildScene(d, kScenes + "/default.xml");
  EXPECT_EQ(s.characters[0].asset, kBuiltinDefaultCharacter);
  EXPECT_EQ(s.characters[0].setup.character->skeleton().joint_count(),
            MakeDefaultSkeleton()->joint_count());
  // Not silently: a warning names the file and what runs instead.
  ASSERT_EQ(s.warnings.size(), 1u);
  const std::string& w = s.warnings[0];
  EXPECT_EQ(w.rfind(kScenes + "/default.xml:", 0), 0u) << w;
  EXPECT_NE(w.find("character 'bcn': <character> 'asset': file not found: " + kScenes + "/not_installed.X"),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("the built-in character (fallback=\"builtin:default\") runs instead"), std::string::npos) << w;
}

TEST(LoadScene, AnAssetThatLoadsGivesNoWarning) {
  EXPECT_TRUE(LoadScene(kScenes + "/default.xml").warnings.empty());
}

Scene BuiltinScene(double fps, double duration, int characters) {
  SceneDesc d;
  for (int i = 0; i < characters; ++i) {
    CharacterDesc c;
    c.name = "c" + std::to_string(i);
    c.asset = kBuiltinDefaultCharacter;
    d.characters.push_back(c);
  }
  d.output.fps = fps;
  d.output.duration = duration;
  return BuildScene(d, "run.xml");
}

// ceil(end * fps) steps, as the recording loops take them, for many seeded
// ends and rates within the limits.
TEST(CountRunSteps, IsTheCeilingOfTheRunsFramesWithinTheLimits) {
  Scene s = BuiltinScene(30, 1, 1);
  const uint64_t seed = 7117;
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 1000; ++trial) {
    s.output.fps = std::uniform_real_distribution<double>(1, 240)(rng);
    const double end = std::uniform_real_distribution<double>(0, 600)(rng);
    SCOPED_TRACE("seed " + std::to_string(seed) + " fps " + std::to_string(s.output.fps) + " end " +
                 std::to_string(end));
    const RunSteps r = CountRunSteps(s, end);
    ASSERT_TRUE(r.ok()) << r.error;
    const double dt = 1.0 / s.output.fps;
    EXPECT_GE(r.steps * dt, end - 1e-9 * dt);
    EXPECT_LT((r.steps - 1) * dt, end);
  }
  s.output.fps = 30;
  EXPECT_EQ(CountRunSteps(s, 0).steps, 0);
  EXPECT_EQ(CountRunSteps(s, 1).steps, 30);
}

TEST(CountRunSteps, EachLimitIsAnErrorNamingIt) {
  Scene s = BuiltinScene(30, 1, 1);
  for (const double end : {1e9, -1.0, std::nan(""), HUGE_VAL, kMaxSceneTime * 1.0000001}) {
    const RunSteps r = CountRunSteps(s, end);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.steps, 0);
    EXPECT_NE(r.error.find("a run lasts at most 86400 s"), std::string::npos) << r.error;
  }
  s.output.fps = 1000;
  RunSteps r = CountRunSteps(s, kMaxSceneTime);
  EXPECT_NE(r.error.find("86400000 steps; at most 1000000"), std::string::npos) << r.error;
  s.output.fps = std::nan("");
  r = CountRunSteps(s, 1);
  EXPECT_NE(r.error.find("<output> 'fps' nan is not in (0, 1000]"), std::string::npos) << r.error;
  // The recording budget counts every character's joints.
  const Scene many = BuiltinScene(30, 1, 10);
  const int64_t joints = 10 * many.characters[0].setup.character->skeleton().joint_count();
  const double fits = static_cast<double>(kMaxRecordedTransforms / joints - 1) / 30;
  EXPECT_TRUE(CountRunSteps(many, std::floor(fits)).ok());
  r = CountRunSteps(many, std::ceil(fits) + 1);
  EXPECT_NE(r.error.find("over 10 characters would record"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("at most 16777216 (about 1 GiB)"), std::string::npos) << r.error;
}

// A run as long as the loader allows is counted, not overflowed: the step
// count of kMaxSceneTime at a high rate is an error, not a negative size.
TEST(CountRunSteps, TheEndOfTheLongestSceneDoesNotOverflow) {
  const Scene s = BuiltinScene(kMaxFps, 1, 1);
  const RunSteps r = CountRunSteps(s, kMaxSceneTime);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.steps, 0);
}

// The load budget stops at the element where it ran out, saying how far
// the load got; no budget, no stop.
TEST(LoadScene, MaxLoadSecondsStopsTheLoadAtAnElement) {
  const std::string file = REACH_SOURCE_DIR "/tests/demos/data/three_rooms.xml";
  XmlReadOptions options;
  options.max_load_seconds = 1e-9;
  try {
    LoadScene(file, options);
    FAIL() << "loaded";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 5) << e.what();  // the first element it checks: the character
    EXPECT_NE(e.message().find("the load stops at 1e-09 s"), std::string::npos) << e.what();
  }
  options.max_load_seconds = 0;
  EXPECT_EQ(LoadScene(file, options).obstacles.size(), 3u);
  options.max_load_seconds = 60;
  EXPECT_EQ(LoadScene(file, options).obstacles.size(), 3u);
}

TEST(LoadScene, ErrorsOfABehaviorFileNameTheSceneLineThatIncludesIt) {
  const std::string dir = REACH_SOURCE_DIR "/tests/scene/malformed";
  try {
    LoadScene(dir + "/included_key_outside_frame.xml");
    FAIL() << "loaded without an error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), dir + "/behaviors/outside_frame.xml");
    EXPECT_EQ(e.line(), 5);
    const std::string tail = "(included from " + dir + "/included_key_outside_frame.xml:4)";
    EXPECT_EQ(e.message().substr(e.message().size() - tail.size()), tail) << e.what();
  }
}

// A live behavior (the engine's default) described, written, read and built
// again evaluates as the original, in either angle unit.
TEST(DescribeBehavior, EngineDefaultBehaviorSurvivesTheXmlRoundTrip) {
  const std::shared_ptr<const Character> character = MakeDefaultCharacter();
  const ByHand<std::shared_ptr<const BodyBehavior>> engine = MakeDefaultBehaviors();
  for (const AngleUnit unit : {AngleUnit::kDegrees, AngleUnit::kRadians}) {
    for (int hand = 0; hand < 2; ++hand) {
      SCOPED_TRACE(std::string(ToString(unit)) + " hand " + std::to_string(hand));
      const BodyBehavior& reference = *engine[hand];
      const LimbKind arm = hand == 0 ? LimbKind::kRightArm : LimbKind::kLeftArm;
      const BehaviorDesc desc = DescribeBehavior(reference, arm, unit);
      const std::string text = WriteBehavior(desc);
      const BehaviorDesc back = ReadBehavior(text, "described.xml");
      EXPECT_TRUE(back == desc) << text;
      const std::shared_ptr<const BodyBehavior> rebuilt =
          BuildBehavior(back, *character, {}, reference.layout());
      ASSERT_EQ(rebuilt->KeyCount(), reference.KeyCount());
      // The frame, whose x half is less than semi-axis + margin (FrameHalves).
      EXPECT_NEAR(rebuilt->triangulation().half_x(), reference.triangulation().half_x(), 1e-12);
      EXPECT_NEAR(rebuilt->triangulation().half_y(), reference.triangulation().half_y(), 1e-12);
      BehaviorSample sa = rebuilt->MakeSample(), sb = reference.MakeSample();
      const uint64_t seed = 7;
      std::mt19937_64 rng(seed);
      std::uniform_real_distribution<double> sx(-Deg(100), Deg(100)), sy(-Deg(110), Deg(110));
      for (int trial = 0; trial < 300; ++trial) {
        SCOPED_TRACE("seed 7 trial " + std::to_string(trial));
        const Eigen::Vector2d swing(sx(rng), sy(rng));
        static_cast<void>(rebuilt->Evaluate(swing, nullptr, &sa));
        static_cast<void>(reference.Evaluate(swing, nullptr, &sb));
        ASSERT_EQ(sa.posture.mask(), sb.posture.mask());
        EXPECT_LT((sa.posture.values() - sb.posture.values()).lpNorm<Eigen::Infinity>(), 1e-12);
        EXPECT_NEAR(sa.search.initial, sb.search.initial, 1e-12);
      }
    }
  }
}

// resources/behaviors/normal.xml is the engine's default behavior as a
// file: its keys sit at the same swings.
TEST(BuildBehavior, NormalBehaviorFileHasTheEngineDefaultKeySwings) {
  const Scene s = LoadScene(kScenes + "/figure11.xml");
  const BodyBehavior& fromfile = *s.characters[0].setup.behaviors[0];
  const ByHand<std::shared_ptr<const BodyBehavior>> engine = MakeDefaultBehaviors();
  const BodyBehavior& reference = *engine[0];
  ASSERT_EQ(fromfile.KeyCount(), reference.KeyCount());
  const std::vector<KeyId> a = fromfile.Keys(), b = reference.Keys();
  for (size_t i = 0; i < a.size(); ++i) EXPECT_LT((fromfile.Swing(a[i]) - reference.Swing(b[i])).norm(), 1e-12);
}

// BCN has four spine joints and two neck joints: the behavior's three spine
// roles spread over the four, its neck over the two (retarget.h).
TEST(BuildBehavior, RolesMapTheDefaultBehaviorOntoBcnEpileptic) {
  const Scene s = LoadScene(kScenes + "/default.xml");
  const SceneCharacter& c = s.characters[0];
  const PostureLayout& layout = *c.setup.behaviors[0]->layout();
  std::vector<std::string> names;
  for (int j = 0; j < layout.joint_count(); ++j) names.push_back(layout.name(j));
  const std::vector<std::string> expected = {
      "B_Root_Pelvis_L.translation", "B_Root_Pelvis_L", "B_Spine1", "B_Spine2", "B_Spine3", "B_Spine4",
      "B_Root_Neck_T", "B_Root_Neck_H", "B_Neck", "B_Clavicle_Right", "B_Clavicle_Left"};
  EXPECT_EQ(names, expected);
  EXPECT_FALSE(c.role_targets.spine_one_to_one);
  ASSERT_EQ(c.role_targets.spine.size(), 4u);
  double shares = 0;
  for (const RoleShare& r : c.role_targets.roles.at("spine_02")) shares += r.share;
  EXPECT_NEAR(shares, 1.0, 1e-12);
}

TEST(LoadScene, TasksResolveToWorldTargets) {
  const Scene s = LoadScene(kScenes + "/figure10.xml");
  ASSERT_EQ(s.tasks.size(), 9u);
  // "space=character": the third character stands at x = 1.2.
  const SceneTask& t = s.tasks[6];
  EXPECT_EQ(t.character, 2);
  EXPECT_TRUE(t.target.position_ws.isApprox(Eigen::Vector3d(1.2 - 0.28, 0.88, 0.35)));
  EXPECT_FALSE(t.target.has_orientation);
  EXPECT_TRUE(s.tasks[1].target.has_orientation);
  EXPECT_DOUBLE_EQ(s.end_time, 7.0);
}

TEST(LoadScene, LegsApartInitialPostureKeepsTheFeetOnTheFloor) {
  const Scene s = LoadScene(kScenes + "/figure10.xml");
  const SceneCharacter& c = s.characters[2];
  const Character& ch = *c.setup.character;
  const Pose& pose = *c.setup.initial_pose;
  const LimbEnd right = ReadLimbEnd(ch.limb(LimbKind::kRightLeg), pose);
  const LimbEnd left = ReadLimbEnd(ch.limb(LimbKind::kLeftLeg), pose);
  EXPECT_NEAR(right.effector.y(), 0.0, 2e-3);
  EXPECT_NEAR(left.effector.y(), 0.0, 2e-3);
  EXPECT_GT(left.effector.x() - right.effector.x(), 0.40);  // about 0.42 m apart
}

}  // namespace
}  // namespace reach

namespace reach {
namespace {

// A scene of bodies: a box dropped on a table, a ball on a kinematic path,
// a floor the character stands on.
const char* const kBodiesScene = R"(<scene version="1">
  <character name="a" asset="builtin:default"/>
  <obstacles>
    <box name="table" position="0.8 0.36 0.8" half-extents="0.3 0.36 0.3"/>
  </obstacles>
  <bodies>
    <body name="floor" motion="static" ground="true" position="0 -0.05 0">
      <box half-extents="3 0.05 3"/>
    </body>
    <body name="box" mass="0.5" position="0.8 1.2 0.8" euler="10 20 0" angular-velocity="0 90 0">
      <box half-extents="0.05 0.04 0.06"/>
    </body>
    <body name="ball" motion="kinematic">
      <sphere radius="0.05"/>
      <path end="loop">
        <key time="0" position="-1 1.5 -1"/>
        <key time="1" position="1 1.5 -1" euler="0 90 0"/>
        <key time="2" position="-1 1.5 -1"/>
      </path>
    </body>
  </bodies>
  <tasks><reach hand="right" position="-0.25 1.2 0.35"/></tasks>
</scene>)";

TEST(SceneRun, BodiesFallAndRestWhereTheSimulationPutsThem) {
  const SceneDesc desc = ReadScene(kBodiesScene, "bodies.xml");
  auto scene = std::make_shared<const Scene>(BuildScene(desc, "bodies.xml"));
  ASSERT_TRUE(scene->physics.has_value());
  ASSERT_EQ(scene->bodies.size(), 3u);
  // Angles in the scene's unit, turned to radians.
  EXPECT_NEAR(scene->bodies[1].desc.angular_velocity_ws.y(), kPi / 2, 1e-12);
  SceneRun run(scene);
  ASSERT_NE(run.physics(), nullptr);
  EXPECT_EQ(run.physics()->BodyCount(), 3);
  for (int i = 0; i < 90; ++i) run.Step(1.0 / 30);
  BodyState box;
  ASSERT_EQ(run.physics()->GetState(run.body(1), &box), PhysicsStatus::kOk);
  EXPECT_NEAR(box.pose_ws.translation().y(), 0.72 + 0.04, 1e-3);  // flat on the table
  EXPECT_NEAR(box.pose_ws.linear().col(1).y(), 1.0, 1e-3);
  EXPECT_LT(box.linear_velocity_ws.norm(), 1e-3);
  // The kinematic ball is on its path at the run's time.
  BodyState ball;
  ASSERT_EQ(run.physics()->GetState(run.body(2), &ball), PhysicsStatus::kOk);
  const Eigen::Isometry3d expected =
      EvaluatePath(scene->bodies[2].desc.path, PathEnd::kLoop, run.physics()->time());
  EXPECT_TRUE(ball.pose_ws.isApprox(expected, 1e-12));
  EXPECT_NEAR(run.physics()->time(), run.time(), 1e-9);
  // The reach met the bodies as obstacles: its query sees the box where it is.
  Eigen::Isometry3d seen;
  ASSERT_EQ(run.collision().GetObstacleTransform(run.physics()->Obstacle(run.body(1)), &seen),
            CollisionStatus::kOk);
  EXPECT_TRUE(seen.isApprox(box.pose_ws, 1e-12));
  // The character stands on the ground body and reached its goal.
  const ReachOutcome* o = GetOutcome(run.world(), run.entity(0));
  ASSERT_NE(o, nullptr);
  EXPECT_FALSE(o->body_collides);
  EXPECT_EQ(o->arms[Hand::kRight].status, LimbStatus::kReached);
}

TEST(SceneRun, WithoutBodiesThereIsNoPhysicsWorld) {
  SceneDesc desc = ReadScene(kBodiesScene, "bodies.xml");
  desc.bodies.clear();
  SceneRun without(std::make_shared<const Scene>(BuildScene(desc, "bodies.xml")));
  EXPECT_EQ(without.physics(), nullptr);
  desc.physics = PhysicsDesc{};  // <physics> alone makes one, empty
  SceneRun with(std::make_shared<const Scene>(BuildScene(desc, "bodies.xml")));
  ASSERT_NE(with.physics(), nullptr);
  EXPECT_EQ(with.physics()->BodyCount(), 0);
}

}  // namespace
}  // namespace reach

namespace reach {
namespace {

// A pick and place: the box on a stand is taken, lifted over the board's
// edge, let go above the board, and settles on it. The left hand lets go of
// nothing, and grasps a box it never gets to before its next task.
const char* const kPickAndPlace = R"(<scene version="1">
  <character name="a" asset="builtin:default"/>
  <bodies>
    <body name="stand" motion="static" position="-0.28 0.90 0.44"><box half-extents="0.07 0.05 0.07"/></body>
    <body name="box" mass="0.4" friction="0.7" position="-0.28 0.99 0.44"><box half-extents="0.04 0.04 0.04"/></body>
    <body name="board" motion="static" position="-0.55 1.15 0.35"><box half-extents="0.1 0.01 0.1"/></body>
    <body name="floor" motion="static" ground="true" position="0 -0.05 0"><box half-extents="3 0.05 3"/></body>
    <body name="far" mass="0.4" position="1.5 0.04 1.5"><box half-extents="0.04 0.04 0.04"/></body>
  </bodies>
  <tasks>
    <reach hand="right" position="-0.20 1.25 0.50" start="0.1" duration="0.8"/>
    <grasp hand="right" body="box" position="0 0.075 0" start="1.0"/>
    <reach hand="right" position="-0.40 1.35 0.35" start="2.4" duration="0.8"/>
    <place hand="right" position="-0.55 1.295 0.35" start="3.3" duration="0.7"/>
    <release hand="left" start="0.1"/>
    <grasp hand="left" body="far" position="0 0.075 0" start="0.5"/>
    <reach hand="left" position="0.25 1.1 0.35" start="1.0"/>
  </tasks>
  <output duration="6"/>
</scene>)";

TEST(SceneRun, GraspPlaceAndReleaseTasksTakeCarryAndLetGo) {
  auto scene = std::make_shared<const Scene>(BuildScene(ReadScene(kPickAndPlace, "pp.xml"), "pp.xml"));
  ASSERT_EQ(scene->tasks.size(), 7u);
  EXPECT_EQ(scene->tasks[1].kind, TaskDesc::Kind::kGrasp);
  EXPECT_EQ(scene->tasks[1].body, 1);
  EXPECT_EQ(scene->tasks[4].kind, TaskDesc::Kind::kRelease);
  SceneRun run(scene);
  const double dt = 1.0 / 60;
  double settled_at = -1;
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  double drift = 0;
  while (!run.done()) {
    run.Step(dt);
    BodyState box;
    ASSERT_EQ(run.physics()->GetState(run.body(1), &box), PhysicsStatus::kOk);
    ASSERT_TRUE(box.pose_ws.matrix().allFinite());
    const bool placed = !run.events().empty() && run.events().back().task == 3;
    if (placed && settled_at < 0 && box.linear_velocity_ws.norm() < 1e-3 && box.angular_velocity_ws.norm() < 1e-2) {
      settled_at = run.time();
      rest = box.pose_ws.translation();
    }
    if (settled_at >= 0) drift = std::max(drift, (box.pose_ws.translation() - rest).norm());
  }
  // In time order: the empty release, the grasp that never got there (its
  // next task came first), the grasp, the place.
  const std::vector<HandEvent>& ev = run.events();
  ASSERT_EQ(ev.size(), 4u);
  EXPECT_EQ(ev[0].task, 4);
  EXPECT_EQ(ev[0].status, GraspStatus::kNotHeld);
  EXPECT_EQ(ev[0].body, -1);
  EXPECT_EQ(ev[1].task, 5);
  EXPECT_EQ(ev[1].status, GraspStatus::kNotThere);
  EXPECT_NEAR(ev[1].time, 1.0, 2 * dt);
  EXPECT_EQ(ev[2].task, 1);
  EXPECT_EQ(ev[2].status, GraspStatus::kOk);
  EXPECT_EQ(ev[2].body, 1);
  EXPECT_TRUE(ev[2].position_ws.isApprox(Eigen::Vector3d(-0.28, 0.99, 0.44), 1e-3));
  EXPECT_EQ(ev[3].task, 3);
  EXPECT_EQ(ev[3].status, GraspStatus::kOk);
  EXPECT_EQ(ev[3].body, 1);
  // Let go above the board, it settles on it within 2 s and stays.
  ASSERT_GE(settled_at, 0);
  EXPECT_LT(settled_at - ev[3].time, 2.0);
  EXPECT_NEAR(rest.y(), 1.16 + 0.04, 2e-3);
  EXPECT_NEAR(rest.x(), -0.55, 0.1);
  EXPECT_LT(drift, 1e-3);
  BodyState box;
  ASSERT_EQ(run.physics()->GetState(run.body(1), &box), PhysicsStatus::kOk);
  EXPECT_EQ(box.motion, MotionType::kDynamic);
  EXPECT_FALSE(HeldBody(run.world(), run.entity(0), Hand::kRight).valid());
}

}  // namespace
}  // namespace reach
