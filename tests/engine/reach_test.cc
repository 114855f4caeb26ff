#include "reach/engine/reach.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "reach/engine/default_character.h"
#include "reach/ik/math.h"
#include "support/office_environment.h"
#include "support/whole_body.h"
#include "allocation_counter.h"
#include "test_rig.h"

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;
using testing::AngleBetween;
using testing::ExpectNoContacts;
using testing::ExpectWholeBodyReach;
using testing::Goal;
using testing::RandomGoal;
using testing::Target;

struct RigSetup {
  const char* name;
  CharacterSetup setup;
};

RigSetup DefaultRig() {
  RigSetup r{"default", {}};
  r.setup.character = MakeDefaultCharacter();
  r.setup.initial_pose = MakeDefaultInitialPose(*r.setup.character);
  r.setup.behaviors = MakeDefaultBehaviors();
  r.setup.parts = DefaultBodyParts(r.setup.character->skeleton());
  return r;
}

RigSetup TestRigSetup() {
  const test::TestRig rig = test::MakeTestRig();
  RigSetup r{"test-rig", {}};
  r.setup.character = rig.character;
  r.setup.behaviors = MakeDefaultBehaviors(rig.behavior_names);
  r.setup.parts = rig.parts;
  // Stand it up in the y-up world: its up (+z) to +y, its forward (+y) to +z.
  Eigen::Matrix3d m;
  m << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  r.setup.model_to_world.rotation = Quaterniond(m);
  return r;
}

CollisionWorld MakeOffice() {
  CollisionWorld collision;
  testing::OfficeOptions options;
  options.floor = true;
  testing::AddOfficeEnvironment(collision, testing::MakeOfficeEnvironment(options));
  return collision;
}

TEST(ReachTick, ReachesRandomTargetsWithFeetPlantedOnBothRigs) {
  for (const RigSetup& rig : {DefaultRig(), TestRigSetup()}) {
    World world;
    const Entity e = AddCharacter(world, rig.setup);
    const CharacterComponent* cc = world.Get<CharacterComponent>(e);
    const int pelvis = cc->character->limb(LimbKind::kRightLeg).frame_parent;
    const Vector3d pelvis_init = cc->pose.model[pelvis].translation;
    double max_pelvis_move = 0, max_weight = 0;
    for (Hand hand : {Hand::kRight, Hand::kLeft}) {
      const uint64_t seed = hand == Hand::kRight ? 1 : 2;
      std::mt19937_64 rng(seed);
      for (int i = 0; i < 150; ++i) {
        SCOPED_TRACE(std::string(rig.name) + " " + ToString(hand) + " seed " + std::to_string(seed) +
                     " target " + std::to_string(i));
        const Goal goal = RandomGoal(world, e, hand, rng);
        ASSERT_EQ(SetReachTarget(world, e, hand, Target(goal)), TargetStatus::kOk);
        Tick(world, TickOptions{});
        const ReachOutcome* o = GetOutcome(world, e);
        ASSERT_EQ(o->status, LimbStatus::kReached)
            << ToString(o->stage) << " " << ToString(o->arms[hand].joint);
        EXPECT_TRUE(o->arms[hand].arrived);
        EXPECT_EQ(o->collision_queries, 0);
        ExpectWholeBodyReach(world, e, hand, goal);
        max_pelvis_move = std::max(max_pelvis_move, (cc->pose.model[pelvis].translation - pelvis_init).norm());
        max_weight = std::max(max_weight, o->weight_used);
      }
      EXPECT_EQ(ClearReachTarget(world, e, hand), TargetStatus::kOk);
    }
    // The behavior moved the body (so the leg IK had work to do).
    EXPECT_GT(max_pelvis_move, 0.03) << rig.name;
    EXPECT_GT(max_weight, 0.5) << rig.name;
  }
}

TEST(ReachTickCollision, ReachesOfficeTargetsFreeOfContactsOnBothRigs) {
  CollisionWorld collision = MakeOffice();
  for (const RigSetup& rig : {DefaultRig(), TestRigSetup()}) {
    World world;
    const Entity e = AddCharacter(world, rig.setup, &collision);
    ExpectNoContacts(collision, world, e);  // p_init is free
    std::mt19937_64 rng(3);
    TickOptions options;
    options.collision = &collision;
    for (int i = 0; i < 150; ++i) {
      SCOPED_TRACE(std::string(rig.name) + " seed 3 target " + std::to_string(i));
      const Hand hand = i % 3 == 2 ? Hand::kLeft : Hand::kRight;
      const Goal goal = RandomGoal(world, e, hand, rng);
      ASSERT_EQ(SetReachTarget(world, e, hand, Target(goal)), TargetStatus::kOk);
      Tick(world, options);
      const ReachOutcome* o = GetOutcome(world, e);
      ASSERT_EQ(o->status, LimbStatus::kReached) << ToString(o->stage);
      EXPECT_GT(o->collision_queries, 0);
      ExpectWholeBodyReach(world, e, hand, goal);
      ExpectNoContacts(collision, world, e);
      EXPECT_EQ(ClearReachTarget(world, e, hand), TargetStatus::kOk);
    }
    RemoveCharacter(world, e, &collision);
  }
}

// A goal out of reach: the arm stretches toward it (the closest pose) and
// the outcome says how far it is.
TEST(ReachOutcome, UnreachableTargetSaysHowFarAndStretchesTowardIt) {
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup);
  std::mt19937_64 rng(4);
  const Goal near = RandomGoal(world, e, Hand::kRight, rng);
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, Target(near)), TargetStatus::kOk);
  Tick(world, TickOptions{});
  ASSERT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached);
  const Vector3d far_goal(-2.5, 1.4, 0.5);
  const double before = (GetHandWorld(world, e, Hand::kRight)->effector - far_goal).norm();

  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, Target({far_goal, Quaterniond::Identity()})),
            TargetStatus::kOk);
  Tick(world, TickOptions{});
  const ReachOutcome* o = GetOutcome(world, e);
  EXPECT_EQ(o->status, LimbStatus::kUnreachableFar);
  EXPECT_EQ(o->stage, ReachStage::kRightArm);
  EXPECT_GT(o->arms[0].margin, 1.0);  // m out of reach
  const double after = (GetHandWorld(world, e, Hand::kRight)->effector - far_goal).norm();
  EXPECT_NEAR(o->arms[0].distance, after, 1e-9);
  EXPECT_LT(after, before - 0.1);  // the hand went toward it
  // The feet hold whatever the arm does.
  EXPECT_EQ(o->legs[0].status, LimbStatus::kReached);
  EXPECT_EQ(o->legs[1].status, LimbStatus::kReached);
}

// Without the closest pose, a failed arm keeps its configuration (the paper's rule).
TEST(ReachOutcome, WithoutTheClosestPoseAFailedArmKeepsItsConfiguration) {
  RigSetup rig = DefaultRig();
  rig.setup.settings.closest_pose = false;
  World world;
  const Entity e = AddCharacter(world, rig.setup);
  std::mt19937_64 rng(4);
  const Goal near = RandomGoal(world, e, Hand::kRight, rng);
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, Target(near)), TargetStatus::kOk);
  Tick(world, TickOptions{});
  ASSERT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached);
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const LimbAdapter& arm = cc->character->limb(LimbKind::kRightArm);
  const LimbConfig before = ReadLimbConfig(*cc->character, arm, cc->pose);
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, Target({Vector3d(-2.5, 1.4, 0.5), Quaterniond::Identity()})),
            TargetStatus::kOk);
  Tick(world, TickOptions{});
  EXPECT_EQ(GetOutcome(world, e)->status, LimbStatus::kUnreachableFar);
  EXPECT_LT((ReadLimbConfig(*cc->character, arm, cc->pose) - before).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ReachOutcome, TargetInsideAnObstacleIsBlockedAndNamesThePair) {
  CollisionWorld collision;
  ASSERT_TRUE(collision.AddBox("crate", Eigen::Isometry3d(Eigen::Translation3d(-0.30, 1.20, 0.40)),
                               Vector3d(0.12, 0.12, 0.08)).ok());
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup, &collision);
  HandTarget t;
  t.position_ws = Vector3d(-0.30, 1.20, 0.40);  // the crate's centre, within reach
  t.has_orientation = false;
  t.animate = false;
  EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  TickOptions options;
  options.collision = &collision;
  Tick(world, options);
  const ReachOutcome* o = GetOutcome(world, e);
  EXPECT_EQ(o->status, LimbStatus::kCollision);
  EXPECT_EQ(o->stage, ReachStage::kRightArm);
  EXPECT_EQ(o->arms[0].other, "crate");
  const std::string part(o->arms[0].part);
  EXPECT_TRUE(part == "hand_r" || part == "lowerarm_r" || part == "upperarm_r") << part;
  EXPECT_GT(o->arms[0].tests, 1);  // the search tried other swivels first
  EXPECT_GT(o->arms[0].distance, 0.05);  // held back, outside the crate
  ExpectNoContacts(collision, world, e);
  // Without the collision world the hand catches up with its goal: no jump,
  // at most the follower's closing speed a tick.
  Vector3d last = GetHandWorld(world, e, Hand::kRight)->effector;
  int ticks = 0;
  for (; ticks < 120 && GetOutcome(world, e)->status != LimbStatus::kReached; ++ticks) {
    Tick(world, TickOptions{});
    const Vector3d now = GetHandWorld(world, e, Hand::kRight)->effector;
    EXPECT_LE((now - last).norm(), 0.01) << ticks;
    last = now;
  }
  EXPECT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached);
  EXPECT_GT(ticks, 1);
}

// Every search of a tick counts against the search's bound: an arm spends
// at most max_tests validity tests a tick to move, and as many again to get
// out of a pose something moved into.
TEST(ReachOutcome, TheWholeTickKeepsWithinTheSearchBound) {
  CollisionWorld collision;
  RigSetup rig = DefaultRig();
  rig.setup.behaviors = {};  // the hand's own search: arm_search
  World world;
  const Entity e = AddCharacter(world, rig.setup, &collision);
  std::mt19937_64 rng(6);
  const Goal goal = RandomGoal(world, e, Hand::kRight, rng);
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, Target(goal)), TargetStatus::kOk);
  TickOptions options;
  options.collision = &collision;
  Tick(world, options);
  ASSERT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached);
  // A ball where the elbow is: the arm is in contact where it was.
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const LimbEnd arm = ReadLimbEnd(cc->character->limb(LimbKind::kRightArm), cc->pose);
  ASSERT_TRUE(collision.AddSphere("ball", cc->model_to_world * arm.mid, 0.03).ok());
  ReachSettings settings = *GetReachSettings(world, e);
  SwivelSearch& search = settings.arm_search[Hand::kRight];
  search.max_tests = 3;
  search.use_limit_intervals = false;  // every candidate is tested
  ASSERT_EQ(SetReachSettings(world, e, settings), TargetStatus::kOk);
  Tick(world, options);
  const ReachOutcome* o = GetOutcome(world, e);
  EXPECT_NE(o->status, LimbStatus::kReached);
  EXPECT_GE(o->arms[0].tests, 1);
  EXPECT_LE(o->arms[0].tests, 6) << "swivel " << o->arms[0].swivel;
}

// Something moved into the arm: it leaves that pose at once for a free one
// (the only jump continuity allows), and says so.
TEST(ReachOutcome, AnObstacleMovedIntoTheArmIsLeftAtOnce) {
  CollisionWorld collision;
  RigSetup rig = DefaultRig();
  rig.setup.behaviors = {};
  World world;
  const Entity e = AddCharacter(world, rig.setup, &collision);
  std::mt19937_64 rng(6);
  const Goal goal = RandomGoal(world, e, Hand::kRight, rng);
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, Target(goal)), TargetStatus::kOk);
  TickOptions options;
  options.collision = &collision;
  Tick(world, options);
  ASSERT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached);
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const LimbEnd arm = ReadLimbEnd(cc->character->limb(LimbKind::kRightArm), cc->pose);
  ASSERT_TRUE(collision.AddSphere("ball", cc->model_to_world * arm.mid, 0.03).ok());
  Tick(world, options);
  const ReachOutcome* o = GetOutcome(world, e);
  EXPECT_EQ(o->status, LimbStatus::kReached)
      << ToString(o->status) << " " << o->arms[0].part << " - " << o->arms[0].other << " after "
      << o->arms[0].tests << " tests";
  EXPECT_TRUE(o->arms[0].escaped);
  EXPECT_LE(o->arms[0].tests, 80);
  ExpectWholeBodyReach(world, e, Hand::kRight, goal);
  ExpectNoContacts(collision, world, e);
  Tick(world, options);  // free now: no more jumps
  EXPECT_FALSE(o->arms[0].escaped);
}

// In front of the shoulder (its frame: x forward, z right), the hand
// pointing back at the shoulder: no wrist bends that far.
HandTarget WristBentBack(const World& world, Entity e) {
  const Transform shoulder = GetReachAnchors(world, e)->shoulder_ws[Hand::kRight];
  HandTarget t;
  t.position_ws = shoulder * Vector3d(0.4, 0, 0.2);
  t.orientation_ws = shoulder.rotation * Quaterniond(Eigen::AngleAxisd(kPi, Vector3d::UnitY()));
  t.animate = false;
  return t;
}

// The paper's rule (soft orientation off): the arm fails with the limit.
TEST(ReachOutcome, WristBentBackIsAJointLimitOfTheEndSwing) {
  RigSetup rig = DefaultRig();
  rig.setup.settings.soft_orientation = false;
  World world;
  const Entity e = AddCharacter(world, rig.setup);
  EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, WristBentBack(world, e)), TargetStatus::kOk);
  Tick(world, TickOptions{});
  const ReachOutcome* o = GetOutcome(world, e);
  EXPECT_EQ(o->status, LimbStatus::kJointLimit);
  EXPECT_EQ(o->stage, ReachStage::kRightArm);
  EXPECT_EQ(o->arms[0].joint, LimbJoint::kEndSwing);
  EXPECT_GT(o->arms[0].margin, 0.5);
}

// The engine's default: the position is reached, the orientation gives way
// to what the wrist allows, and the outcome says by how much.
TEST(ReachOutcome, AWristThatCannotBendThatFarReachesThePositionAndSaysHowFarOff) {
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup);
  const HandTarget t = WristBentBack(world, e);
  EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  Tick(world, TickOptions{});
  const ReachOutcome* o = GetOutcome(world, e);
  ASSERT_EQ(o->status, LimbStatus::kReached) << ToString(o->status);
  const LimbEnd hand = *GetHandWorld(world, e, Hand::kRight);
  EXPECT_LE((hand.effector - t.position_ws).norm(), 1e-9);
  EXPECT_GT(o->arms[0].orientation_error, 0.5);
  EXPECT_NEAR(AngleBetween(hand.orientation, t.orientation_ws), o->arms[0].orientation_error, 1e-9);
  // Every joint within its limits.
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const LimbAdapter& arm = cc->character->limb(LimbKind::kRightArm);
  EXPECT_TRUE(CheckLimits(arm.limb.limits, ReadLimbConfig(*cc->character, arm, cc->pose)).ok());
}

TEST(ReachOutcome, InvalidTargetsAreRejectedAndTheOldTargetStays) {
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup);
  std::mt19937_64 rng(5);
  const Goal goal = RandomGoal(world, e, Hand::kLeft, rng);
  ASSERT_EQ(SetReachTarget(world, e, Hand::kLeft, Target(goal)), TargetStatus::kOk);
  HandTarget bad = Target(goal);
  bad.position_ws.x() = std::nan("");
  EXPECT_EQ(SetReachTarget(world, e, Hand::kLeft, bad), TargetStatus::kInvalidTarget);
  bad = Target(goal);
  bad.orientation_ws = Quaterniond(1, 1, 0, 0);  // not unit
  EXPECT_EQ(SetReachTarget(world, e, Hand::kLeft, bad), TargetStatus::kInvalidTarget);
  bad = Target(goal, true);
  bad.duration = std::numeric_limits<double>::infinity();
  EXPECT_EQ(SetReachTarget(world, e, Hand::kLeft, bad), TargetStatus::kInvalidTarget);
  bad.has_orientation = false;  // an unused orientation is not checked
  bad.orientation_ws = Quaterniond(0, 0, 0, 0);
  bad.duration = 0.4;
  EXPECT_EQ(SetReachTarget(world, e, Hand::kLeft, bad), TargetStatus::kOk);
  ASSERT_EQ(SetReachTarget(world, e, Hand::kLeft, Target(goal)), TargetStatus::kOk);
  Tick(world, TickOptions{});
  EXPECT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached);
  ExpectWholeBodyReach(world, e, Hand::kLeft, goal);
  // A broken placement is a status, and the pose stays as it was.
  const Pose kept = *GetPose(world, e);
  world.Get<CharacterComponent>(e)->model_to_world.rotation = Quaterniond(0, 0, 0, 0);
  Tick(world, TickOptions{});
  EXPECT_EQ(GetOutcome(world, e)->status, LimbStatus::kInvalidInput);
  for (size_t j = 0; j < kept.model.size(); ++j)
    EXPECT_TRUE(GetPose(world, e)->model[j].translation == kept.model[j].translation);
  world.Get<CharacterComponent>(e)->model_to_world = Transform();
  // NaN dt is no time at all, not a NaN pose.
  TickOptions nan_dt;
  nan_dt.dt = std::nan("");
  Tick(world, nan_dt);
  for (const Transform& t : GetPose(world, e)->model) {
    EXPECT_TRUE(t.translation.allFinite());
    EXPECT_TRUE(t.rotation.coeffs().allFinite());
  }
}

TEST(ReachWorld, StaleCharacterIdsAreRejected) {
  CollisionWorld collision = MakeOffice();
  World world;
  const RigSetup rig = DefaultRig();
  const Entity first = AddCharacter(world, rig.setup, &collision);
  const CharacterBodyId body = GetCollisionBody(world, first);
  ASSERT_TRUE(RemoveCharacter(world, first, &collision));
  EXPECT_EQ(collision.PartCount(body), 0);  // its collision body went with it
  EXPECT_FALSE(RemoveCharacter(world, first, &collision));
  const Entity second = AddCharacter(world, rig.setup, &collision);
  EXPECT_EQ(second.index, first.index);
  HandTarget t;
  t.position_ws = Vector3d(-0.3, 1.2, 0.3);
  t.has_orientation = false;
  EXPECT_EQ(SetReachTarget(world, first, Hand::kRight, t), TargetStatus::kStaleEntity);
  EXPECT_EQ(ClearReachTarget(world, first, Hand::kRight), TargetStatus::kStaleEntity);
  EXPECT_EQ(GetPose(world, first), nullptr);
  EXPECT_EQ(GetOutcome(world, first), nullptr);
  EXPECT_FALSE(GetHandWorld(world, first, Hand::kRight).has_value());
  EXPECT_EQ(SetReachTarget(world, second, Hand::kRight, t), TargetStatus::kOk);
  EXPECT_NE(GetPose(world, second), nullptr);
}

// A placement past the collision world's range is refused where it comes in:
// AddCharacter throws, and a tick whose placement the game moved there says
// kInvalidInput and keeps the pose (the collision body could not be placed:
// the tick asserted).
TEST(ReachWorld, APlacementBeyondTheCollisionRangeIsRefused) {
  CollisionWorld collision = MakeOffice();
  World world;
  RigSetup rig = DefaultRig();
  RigSetup far = rig;
  far.setup.model_to_world.translation.x() = 2 * kMaxCollisionCoordinate;
  EXPECT_THROW(AddCharacter(world, far.setup, &collision), std::invalid_argument);
  EXPECT_THROW(AddCharacter(world, far.setup), std::invalid_argument);
  const Entity e = AddCharacter(world, rig.setup, &collision);
  HandTarget t;
  t.position_ws = Vector3d(-0.3, 1.2, 0.3);
  t.has_orientation = false;
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  TickOptions options;
  options.collision = &collision;
  Tick(world, options);
  const Pose before = *GetPose(world, e);
  world.Get<CharacterComponent>(e)->model_to_world.translation.y() = 1e300;
  Tick(world, options);
  EXPECT_EQ(GetOutcome(world, e)->status, LimbStatus::kInvalidInput);
  for (size_t j = 0; j < before.local.size(); ++j) {
    EXPECT_TRUE(GetPose(world, e)->local[j].translation == before.local[j].translation) << j;
  }
}

// The API takes a quaternion within kUnitTolerance of unit; the collision
// body then gets its bones and placement as orthonormal matrices, at
// AddCharacter and at every tick.
TEST(ReachWorld, PlacementsWithinTheUnitToleranceTakeACollisionBody) {
  const uint64_t seed = 17;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> off(-kUnitTolerance, kUnitTolerance);
  auto near_unit = [&](double scale) {
    Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    q.coeffs() *= scale / q.norm();
    return q;
  };
  CollisionWorld collision;
  World world;
  RigSetup rig = DefaultRig();
  for (int i = 0; i < 20; ++i) {
    // Both ends of the tolerance, then values within it.
    const double ends = 0.999 * kUnitTolerance;
    const double scale = i == 0 ? 1 - ends : i == 1 ? 1 + ends : 1 + off(rng);
    rig.setup.model_to_world = Transform{Vector3d(i, 0, 0), near_unit(scale)};
    ASSERT_TRUE(IsUnit(rig.setup.model_to_world.rotation));
    const Entity e = AddCharacter(world, rig.setup, &collision);
    world.Get<CharacterComponent>(e)->model_to_world.rotation = near_unit(1 + off(rng));
  }
  TickOptions options;
  options.collision = &collision;
  Tick(world, options);
  for (const Entity e : world.EntitiesWith<ReachComponent>())
    EXPECT_NE(GetOutcome(world, e)->status, LimbStatus::kInvalidInput);
}

TEST(ReachMotion, HandFollowsAStraightPathAndArrives) {
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup);
  const Vector3d start = GetHandWorld(world, e, Hand::kRight)->effector;
  HandTarget t;
  t.position_ws = Vector3d(-0.35, 1.25, 0.35);
  t.has_orientation = false;
  t.duration = 0.5;
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  const Vector3d dir = (t.position_ws - start).normalized();
  bool arrived = false;
  int ticks = 0;
  for (; ticks < 60 && !arrived; ++ticks) {
    Tick(world, TickOptions{});
    const ReachOutcome* o = GetOutcome(world, e);
    ASSERT_EQ(o->status, LimbStatus::kReached) << "tick " << ticks;
    const Vector3d p = GetHandWorld(world, e, Hand::kRight)->effector - start;
    EXPECT_LT((p - p.dot(dir) * dir).norm(), 1e-6) << "tick " << ticks;  // on the line
    arrived = o->arms[0].arrived;
  }
  EXPECT_TRUE(arrived);
  EXPECT_NEAR(ticks, 30, 1);  // 0.5 s at 60 Hz (the clock sums dt)
  EXPECT_LT((GetHandWorld(world, e, Hand::kRight)->effector - t.position_ws).norm(), 1e-6);
}

TEST(ReachMotion, BodyFollowsTheHandWithoutAJolt) {
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup);
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const int pelvis = cc->character->skeleton().Find("pelvis");
  const int head = cc->character->skeleton().Find("head");
  HandTarget t;
  t.position_ws = Vector3d(-0.30, 0.75, 0.45);  // low in front: the body bends a lot
  t.has_orientation = false;
  t.duration = 0.8;
  EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  Vector3d prev_pelvis = cc->pose.model[pelvis].translation, prev_head = cc->pose.model[head].translation;
  const Vector3d start_head = prev_head;
  for (int k = 0; k < 60; ++k) {
    Tick(world, TickOptions{});
    ASSERT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached) << k;
    // From the relaxed arm on, the body moves a little each frame: no jolt.
    EXPECT_LT((cc->pose.model[pelvis].translation - prev_pelvis).norm(), 0.01) << k;
    EXPECT_LT((cc->pose.model[head].translation - prev_head).norm(), 0.02) << k;
    prev_pelvis = cc->pose.model[pelvis].translation;
    prev_head = cc->pose.model[head].translation;
  }
  EXPECT_GT((prev_head - start_head).norm(), 0.1);  // and it did bend
}

TEST(ReachMotion, RetargetMidMotionReplansWithoutAJump) {
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup);
  HandTarget t;
  t.position_ws = Vector3d(-0.35, 1.25, 0.35);
  t.has_orientation = false;
  t.duration = 0.6;
  EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  std::vector<Vector3d> path = {GetHandWorld(world, e, Hand::kRight)->effector};
  for (int k = 0; k < 60; ++k) {
    if (k == 15) {
      t.position_ws = Vector3d(-0.15, 0.95, 0.40);  // somewhere else, mid-motion
      ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
    }
    Tick(world, TickOptions{});
    ASSERT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached) << k;
    path.push_back(GetHandWorld(world, e, Hand::kRight)->effector);
  }
  // Velocity is continuous: consecutive per-tick steps differ by little
  // compared with the steps themselves (a restart from rest would drop the
  // step to zero, a jump would make it large).
  double max_step = 0, max_change = 0;
  for (size_t k = 2; k < path.size(); ++k) {
    const Vector3d a = path[k - 1] - path[k - 2], b = path[k] - path[k - 1];
    max_step = std::max(max_step, b.norm());
    max_change = std::max(max_change, (b - a).norm());
  }
  EXPECT_GT(max_step, 0.01);
  EXPECT_LT(max_change, 0.25 * max_step);
  EXPECT_LT((path.back() - t.position_ws).norm(), 1e-6);
}

// A motion's plan is made over its first two ticks (reach_plan.cc): the
// first samples the goals ahead and holds the elbow on a plan of its own,
// the second plans the path from there. Over seeded random motions the
// swivel follows a plan from the first tick on, and the goals are reached.
TEST(ReachMotion, SwivelFollowsAPlanFromAMotionsFirstTick) {
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup);
  constexpr uint64_t kSeed = 41;
  std::printf("seed %llu\n", static_cast<unsigned long long>(kSeed));
  std::mt19937_64 rng(kSeed);
  constexpr int kMotions = 40;
  int planned = 0, reached = 0;
  for (int m = 0; m < kMotions; ++m) {
    HandTarget t = Target(RandomGoal(world, e, Hand::kRight, rng), true);
    t.duration = 0.5;
    ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
    for (int k = 0; k < 45; ++k) {
      Tick(world, TickOptions{});
      if (k < 2) planned += GetOutcome(world, e)->arms[Hand::kRight].planned;
    }
    reached += GetOutcome(world, e)->status == LimbStatus::kReached;
  }
  EXPECT_EQ(planned, 2 * kMotions);
  EXPECT_GE(reached, kMotions * 9 / 10) << reached << " of " << kMotions;
}

// Two behaviors move the body for two goals at once; goals away from full
// extension stay within reach of the merged posture's shoulders.
constexpr double kTwoArmFlexion = Deg(45);

TEST(ReachTwoArms, BothHandsReachTheirGoals) {
  for (const RigSetup& rig : {DefaultRig(), TestRigSetup()}) {
    World world;
    const Entity e = AddCharacter(world, rig.setup);
    std::mt19937_64 rng(6);
    for (int i = 0; i < 100; ++i) {
      SCOPED_TRACE(std::string(rig.name) + " seed 6 pair " + std::to_string(i));
      const Goal right = RandomGoal(world, e, Hand::kRight, rng, kTwoArmFlexion);
      const Goal left = RandomGoal(world, e, Hand::kLeft, rng, kTwoArmFlexion);
      EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, Target(right)), TargetStatus::kOk);
      EXPECT_EQ(SetReachTarget(world, e, Hand::kLeft, Target(left)), TargetStatus::kOk);
      Tick(world, TickOptions{});
      const ReachOutcome* o = GetOutcome(world, e);
      ASSERT_EQ(o->status, LimbStatus::kReached) << ToString(o->stage);
      EXPECT_TRUE(o->arms[0].active && o->arms[1].active);
      ExpectWholeBodyReach(world, e, Hand::kRight, right);
      ExpectWholeBodyReach(world, e, Hand::kLeft, left);
    }
  }
}

// The body's posture is the merge of both hands' behaviors: a second hand
// that starts or stops reaching brings its posture in, or takes it out,
// over a few frames, and the last hand's leaving takes the body back to its
// initial posture as gradually. The head and the chest move a little each
// frame.
TEST(ReachTwoArms, ASecondHandJoiningOrLeavingMovesTheBodyWithoutAJolt) {
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup);
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const Skeleton& sk = cc->character->skeleton();
  const int watched[] = {sk.Find("head"), sk.Find("spine_03"), sk.Find("pelvis")};
  HandTarget right;
  right.position_ws = Vector3d(-0.30, 0.80, 0.45);  // low in front: the body bends
  right.has_orientation = false;
  HandTarget left;
  left.position_ws = Vector3d(0.45, 1.45, 0.30);  // high out to the side: it turns
  left.has_orientation = false;
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, right), TargetStatus::kOk);
  for (int k = 0; k < 90; ++k) Tick(world, TickOptions{});
  ASSERT_EQ(GetOutcome(world, e)->status, LimbStatus::kReached);
  std::vector<Vector3d> prev;
  for (int j : watched) prev.push_back(cc->pose.model[j].translation);
  const Vector3d head_start = prev[0];
  double max_step = 0, moved = 0;
  for (int k = 0; k < 270; ++k) {
    if (k == 0) {
      ASSERT_EQ(SetReachTarget(world, e, Hand::kLeft, left), TargetStatus::kOk);
    }
    if (k == 90) {
      ASSERT_EQ(ClearReachTarget(world, e, Hand::kLeft), TargetStatus::kOk);
    }
    if (k == 180) {
      ASSERT_EQ(GetOutcome(world, e)->arms[0].status, LimbStatus::kReached);
      ASSERT_EQ(ClearReachTarget(world, e, Hand::kRight), TargetStatus::kOk);  // and the last one
    }
    Tick(world, TickOptions{});
    for (size_t i = 0; i < prev.size(); ++i) {
      const Vector3d p = cc->pose.model[watched[i]].translation;
      max_step = std::max(max_step, (p - prev[i]).norm());
      prev[i] = p;
    }
    moved = std::max(moved, (prev[0] - head_start).norm());
  }
  EXPECT_GT(moved, 0.03);      // the second hand did move the body
  // m per frame at 60 Hz: switching postures in one frame moves the head
  // 12 cm (the second hand) to 25 cm (the last hand let go); the hand's own
  // motion moves it about 1 cm.
  EXPECT_LT(max_step, 0.02);
}

TEST(ReachTick, ElbowMovesContinuouslyAlongASmoothPath) {
  World world;
  RigSetup rig = DefaultRig();
  const Entity e = AddCharacter(world, rig.setup);
  const double max_drift = rig.setup.settings.swivel_rate / 60.0;
  double prev = 0;
  for (int k = 0; k <= 240; ++k) {
    // A slow circle in front of the right shoulder.
    const double a = 2 * kPi * k / 240.0;
    HandTarget t;
    t.position_ws = Vector3d(-0.25 + 0.12 * std::cos(a), 1.25 + 0.12 * std::sin(a), 0.38);
    t.has_orientation = false;
    t.animate = false;
    EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
    Tick(world, TickOptions{});
    const ReachOutcome* o = GetOutcome(world, e);
    ASSERT_EQ(o->status, LimbStatus::kReached) << k;
    if (k > 0) {
      EXPECT_LE(std::abs(o->arms[0].swivel - prev), max_drift + 1e-12) << k;
    }
    prev = o->arms[0].swivel;
  }
}

// A tracked target (or a reach motion) set before the first tick sets off
// from the hand: no jump, so the body eases in at its weight recovery rate
// instead of taking its whole posture on tick 1 (the knees turned 4 degrees
// there, re-solved under a body that jumped).
TEST(ReachTick, ATrackedTargetSetBeforeTheFirstTickEasesTheBodyIn) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    World world;
    RigSetup rig = DefaultRig();
    const Entity e = AddCharacter(world, rig.setup);
    const Hand hand = trial % 2 == 0 ? Hand::kRight : Hand::kLeft;
    HandTarget t = Target(RandomGoal(world, e, hand, rng), true);
    t.track = trial % 4 < 2;
    ASSERT_EQ(SetReachTarget(world, e, hand, t), TargetStatus::kOk);
    Tick(world, TickOptions{});
    const CharacterComponent* cc = world.Get<CharacterComponent>(e);
    const Pose* init = GetInitialPose(world, e);
    for (const LimbKind leg : {LimbKind::kRightLeg, LimbKind::kLeftLeg}) {
      const size_t knee = static_cast<size_t>(cc->character->limb(leg).mid);
      EXPECT_LE(AngleBetween(init->local[knee].rotation, cc->pose.local[knee].rotation), Deg(1.0))
          << "trial " << trial << (t.track ? " tracked" : " reach motion");
    }
  }
}

TEST(ReachTickCollision, BodyCollisionLowersTheBehaviorWeight) {
  CollisionWorld collision;
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup, &collision);
  // Reaching low in front leans the whole body in (pelvis back and down).
  HandTarget t;
  t.position_ws = Vector3d(-0.25, 0.70, 0.40);
  t.has_orientation = false;
  t.animate = false;
  EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  TickOptions options;
  options.collision = &collision;
  Tick(world, options);
  const ReachOutcome* o = GetOutcome(world, e);
  ASSERT_EQ(o->status, LimbStatus::kReached);
  ASSERT_EQ(o->weight_used, o->weight);
  ASSERT_GT(o->weight, 0.9);
  // A small block where that lean puts the head, far from the upright head.
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const int head = cc->character->skeleton().Find("head");
  const Vector3d leaned = cc->pose.model[head] * Vector3d(0, 0.08, 0.01);
  const Vector3d upright = GetInitialPose(world, e)->model[head] * Vector3d(0, 0.08, 0.01);
  ASSERT_GT((leaned - upright).norm(), 0.2);
  ASSERT_TRUE(collision.AddBox("block", Eigen::Isometry3d(Eigen::Translation3d(leaned)), Vector3d(0.03, 0.03, 0.03)).ok());
  Tick(world, options);
  EXPECT_GT(o->corrections, 0);
  EXPECT_LT(o->weight_used, o->weight);
  EXPECT_FALSE(o->body_collides);
  // Leaning less, the hand no longer gets that low: the arm says so.
  EXPECT_EQ(o->status, LimbStatus::kUnreachableFar);
  EXPECT_EQ(o->stage, ReachStage::kRightArm);
  // A little higher the reduced lean is enough, and nothing touches.
  t.position_ws.y() = 0.95;
  EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  Tick(world, options);
  EXPECT_GT(o->corrections, 0);
  EXPECT_LT(o->weight_used, o->weight);
  EXPECT_EQ(o->status, LimbStatus::kReached) << ToString(o->stage);
  ExpectNoContacts(collision, world, e);
}

TEST(ReachTickCollision, BodyBlockedEvenUprightNamesThePair) {
  CollisionWorld collision;
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup, &collision);
  // A post through the chest: no u is free of it.
  ASSERT_TRUE(collision.AddCapsule("post", Eigen::Isometry3d(Eigen::AngleAxisd(kPi / 2, Vector3d::UnitX())), 0.05, 2.0).ok());
  HandTarget t;
  t.position_ws = Vector3d(-0.35, 1.2, 0.35);
  t.has_orientation = false;
  t.animate = false;
  EXPECT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  TickOptions options;
  options.collision = &collision;
  Tick(world, options);
  const ReachOutcome* o = GetOutcome(world, e);
  EXPECT_EQ(o->status, LimbStatus::kCollision);
  EXPECT_EQ(o->stage, ReachStage::kBody);
  EXPECT_TRUE(o->body_collides);
  EXPECT_EQ(o->weight_used, 0.0);
  EXPECT_EQ(o->body_other, "post");
  EXPECT_FALSE(o->body_part.empty());
}

TEST(ReachTick, AllocatesNothing) {
  CollisionWorld collision = MakeOffice();
  World world;
  std::vector<Entity> characters;
  for (const RigSetup& rig : {DefaultRig(), TestRigSetup()}) characters.push_back(AddCharacter(world, rig.setup, &collision));
  ThreadPool pool(2);
  TickOptions options;
  options.collision = &collision;
  std::mt19937_64 rng(8);
  // Goals made before counting (the test's own vectors allocate).
  std::vector<Goal> goals;
  for (int i = 0; i < 64; ++i) goals.push_back(RandomGoal(world, characters[i % 2], i % 4 == 3 ? Hand::kLeft : Hand::kRight, rng));
  Tick(world, options);  // warm up
  const long before = test::AllocationCount();
  for (int k = 0; k < 200; ++k) {
    if (k % 10 == 0) {
      const Goal& g = goals[(k / 10) % goals.size()];
      for (Entity e : characters) {
        const Hand hand = (k / 10) % 4 == 3 ? Hand::kLeft : Hand::kRight;
        EXPECT_EQ(SetReachTarget(world, e, hand, Target(g, true)), TargetStatus::kOk);
        if (k % 30 == 0) {
          const Goal& left = goals[(k / 10 + 1) % goals.size()];
          EXPECT_EQ(SetReachTarget(world, e, Hand::kLeft, Target(left, true)), TargetStatus::kOk);
        }
        if (k % 70 == 0) {
          EXPECT_EQ(ClearReachTarget(world, e, Hand::kLeft), TargetStatus::kOk);
        }
      }
    }
    options.pool = k % 2 == 0 ? &pool : nullptr;
    Tick(world, options);
  }
  EXPECT_EQ(test::AllocationCount() - before, 0);
}

// An obstacle attached to the right hand (a held object) is part of the
// reaching arm: the body's correction leaves its contacts to the arm search,
// which turns the arm until the object is clear.
TEST(ReachTickCollision, HeldObstacleIsPartOfTheReachingArm) {
  CollisionWorld collision;
  World world;
  const Entity e = AddCharacter(world, DefaultRig().setup, &collision);
  HandTarget t;
  t.position_ws = Vector3d(-0.25, 1.2, 0.40);
  t.has_orientation = false;
  t.animate = false;
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, t), TargetStatus::kOk);
  TickOptions options;
  options.collision = &collision;
  Tick(world, options);
  const ReachOutcome* o = GetOutcome(world, e);
  ASSERT_EQ(o->status, LimbStatus::kReached);
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const int hand = cc->character->limb(LimbKind::kRightArm).end;
  const Eigen::Isometry3d hand_ws = (cc->model_to_world * cc->pose.model[hand]).ToIsometry();
  // A cup held 12 cm under the palm; a board just under the cup, far from the hand.
  const Vector3d cup_at = t.position_ws - Vector3d(0, 0.12, 0);
  const Eigen::Isometry3d cup_ws{Eigen::Translation3d(cup_at)};
  const ObstacleId cup = collision.AddSphere("cup", cup_at, 0.05).id;
  const CharacterBodyId body = GetCollisionBody(world, e);
  ASSERT_TRUE(collision.AttachObstacle(body, cup, hand, hand_ws.inverse(Eigen::Isometry) * cup_ws).ok());
  ASSERT_TRUE(collision.AddBox("board", Eigen::Isometry3d(Eigen::Translation3d(cup_at - Vector3d(0, 0.055, 0))),
                               Vector3d(0.1, 0.01, 0.1)).ok());
  const double swivel = o->arms[Hand::kRight].swivel;
  std::array<Contact, 8> out;
  const CollisionReport before = collision.QueryBody(body, out);
  ASSERT_EQ(before.contact_count, 1);  // the cup in the board, where it was held
  EXPECT_EQ(out[0].part, "cup");
  EXPECT_EQ(out[0].other, "board");
  Tick(world, options);
  EXPECT_FALSE(o->body_collides);
  EXPECT_EQ(o->arms[Hand::kRight].status, LimbStatus::kReached);
  EXPECT_NE(o->arms[Hand::kRight].swivel, swivel);
  EXPECT_TRUE(collision.QueryBody(body, out).free());
}

// A 10-character scene: the same poses after 1,000 ticks every time, and
// the same with a parallel tick.
uint64_t RunTenCharacterScene(int workers, uint64_t seed) {
  CollisionWorld collision = MakeOffice();
  World world;
  const RigSetup def = DefaultRig(), other = TestRigSetup();
  std::vector<Entity> characters;
  for (int i = 0; i < 10; ++i) {
    CharacterSetup s = i % 3 == 2 ? other.setup : def.setup;
    s.model_to_world.translation += Vector3d(0.04 * (i % 5) - 0.08, 0, 0.03 * (i / 5));
    characters.push_back(AddCharacter(world, s, &collision));
  }
  ThreadPool pool(workers + 1);
  TickOptions options;
  options.collision = &collision;
  options.pool = workers > 0 ? &pool : nullptr;
  options.grain = 1;
  std::mt19937_64 rng(seed);
  for (int tick = 0; tick < 1000; ++tick) {
    if (tick % 40 == 0) {
      for (size_t i = 0; i < characters.size(); ++i) {
        const Hand hand = (tick / 40 + i) % 4 == 3 ? Hand::kLeft : Hand::kRight;
        HandTarget t = Target(RandomGoal(world, characters[i], hand, rng), true);
        t.duration = 0.3 + 0.02 * double(i);
        EXPECT_EQ(SetReachTarget(world, characters[i], hand, t), TargetStatus::kOk);
        if ((tick / 40 + i) % 5 == 0) {
          const Hand second = hand == Hand::kLeft ? Hand::kRight : Hand::kLeft;
          EXPECT_EQ(ClearReachTarget(world, characters[i], second), TargetStatus::kOk);
        }
      }
    }
    Tick(world, options);
  }
  return HashPoses(world);
}

// HashPoses of RunTenCharacterScene(_, 9) after its 1,000 ticks. Any change
// to what a tick computes changes it: when a change means to move the poses,
// run this test, check the motion (reach run, reach_continuity), and paste
// the hash it prints here in the same commit.
constexpr uint64_t kTenCharacterScenePoseHash = 0x1dacd76158e49fab;

TEST(ReachDeterminism, TenCharacterSceneHashesAlikeSerialAndParallel) {
  const uint64_t serial = RunTenCharacterScene(0, 9);
  const uint64_t again = RunTenCharacterScene(0, 9);
  const uint64_t parallel = RunTenCharacterScene(1, 9);
  EXPECT_EQ(serial, again);
  EXPECT_EQ(serial, parallel);
  // The hash does see the poses: another scene gives another hash.
  EXPECT_NE(serial, RunTenCharacterScene(0, 10));
  std::printf("pose hash after 1000 ticks: %016llx\n", static_cast<unsigned long long>(serial));
  EXPECT_EQ(serial, kTenCharacterScenePoseHash)
      << "the reference scene moved: if on purpose, pin the hash printed above";
}

// And in another process: nothing in a tick depends on addresses, thread
// timing or uninitialised memory. The test runs itself as a child, which
// prints its hash.
TEST(ReachDeterminism, TenCharacterSceneHashesAlikeInAnotherProcess) {
  const uint64_t mine = RunTenCharacterScene(1, 9);
  if (std::getenv("REACH_DETERMINISM_CHILD") != nullptr) {
    std::printf("child pose hash: %016llx\n", static_cast<unsigned long long>(mine));
    return;
  }
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  ASSERT_FALSE(ec) << ec.message();
  const std::string command =
      "REACH_DETERMINISM_CHILD=1 '" + self.string() +
      "' --gtest_filter=ReachDeterminism.TenCharacterSceneHashesAlikeInAnotherProcess 2>&1";
  FILE* child = popen(command.c_str(), "r");
  ASSERT_NE(child, nullptr);
  char line[512];
  unsigned long long theirs = 0;
  bool found = false;
  while (std::fgets(line, sizeof line, child) != nullptr) {
    found |= std::sscanf(line, "child pose hash: %llx", &theirs) == 1;
  }
  EXPECT_EQ(pclose(child), 0);
  ASSERT_TRUE(found) << "the child printed no hash";
  EXPECT_EQ(theirs, static_cast<unsigned long long>(mine));
}

}  // namespace
}  // namespace reach
