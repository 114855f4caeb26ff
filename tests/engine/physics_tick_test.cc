#include "reach/engine/physics_tick.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <cstdio>
#include <random>
#include <vector>

#include "engine/allocation_counter.h"
#include "reach/engine/default_character.h"
#include "reach/engine/thread_pool.h"
#include "support/office_environment.h"
#include "support/physics_scene.h"
#include "support/whole_body.h"

namespace reach {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kDt = 1.0 / 60.0;

Isometry3d At(const Vector3d& p) {
  Isometry3d t = Isometry3d::Identity();
  t.translation() = p;
  return t;
}

// Contacts of the character's right arm with one obstacle, where both are now.
int ArmContactsWith(const CollisionWorld& collision, CharacterBodyId body, ObstacleId obstacle) {
  std::array<Contact, 64> out;
  QueryOptions env;
  env.self = false;
  const CollisionReport r = collision.QueryBody(body, out, env);
  int n = 0;
  for (int i = 0; i < r.contact_count; ++i) {
    const Contact& c = out[static_cast<size_t>(i)];
    const bool arm = c.part == "upperarm_r" || c.part == "lowerarm_r" || c.part == "hand_r";
    n += arm && c.obstacle == obstacle;
  }
  return n;
}

// The right hand holds a goal in front of the body; a kinematic ball on a
// path sweeps front to back through where the elbow is. With the physics
// world's collision world the arm search meets the ball where it is each
// tick and the arm never touches it; without collision tests, it does.
TEST(TickWithPhysics, ArmAvoidsAKinematicObstacleWhereItIsEachTick) {
  for (const bool tested : {true, false}) {
    SCOPED_TRACE(tested ? "with collision tests" : "without");
    CollisionWorld collision;
    World world;
    const Entity e = AddCharacter(world, MakeDefaultCharacterSetup(), &collision);
    PhysicsWorld physics(collision);
    HandTarget goal;
    goal.position_ws = Vector3d(-0.25, 1.25, 0.38);
    goal.has_orientation = false;
    goal.animate = false;
    ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, goal), TargetStatus::kOk);
    TickOptions options;
    (void)TickWithPhysics(world, physics, options);
    ASSERT_EQ(GetOutcome(world, e)->arms[0].status, LimbStatus::kReached);
    const CharacterComponent* cc = world.Get<CharacterComponent>(e);
    const int elbow = cc->character->limb(LimbKind::kRightArm).mid;
    const Vector3d elbow_ws = cc->model_to_world * cc->pose.model[static_cast<size_t>(elbow)].translation;
    // The ball crosses the elbow's place front to back in 1.5 s.
    PhysicsBodyDesc ball;
    ball.name = "ball";
    ball.motion = MotionType::kKinematic;
    ball.shape.kind = BodyShapeKind::kSphere;
    ball.shape.radius = 0.05;
    const double t0 = physics.time();
    ball.path = {{t0, At(elbow_ws + Vector3d(0, 0, 0.6))}, {t0 + 1.5, At(elbow_ws + Vector3d(0, 0, -0.6))}};
    const AddPhysicsBodyResult added = physics.AddBody(ball);
    ASSERT_TRUE(added.ok());
    int touching_ticks = 0, moved_ticks = 0;
    for (int i = 0; i < 100; ++i) {
      if (!tested) {
        (void)physics.Step(kDt);
        Tick(world, TickOptions{});
        // The collision world's bones follow the pose for the check below.
        std::vector<Isometry3d> bones;
        for (const Transform& t : cc->pose.model) bones.push_back(t.ToIsometry());
        ASSERT_EQ(collision.SetBoneTransforms(GetCollisionBody(world, e), cc->model_to_world.ToIsometry(), bones),
                  CollisionStatus::kOk);
      } else {
        (void)TickWithPhysics(world, physics, options);
      }
      touching_ticks += ArmContactsWith(collision, GetCollisionBody(world, e), added.obstacle) > 0;
      const Vector3d now = cc->model_to_world * cc->pose.model[static_cast<size_t>(elbow)].translation;
      moved_ticks += (now - elbow_ws).norm() > 0.03;
    }
    if (tested) {
      EXPECT_EQ(touching_ticks, 0);
      EXPECT_GT(moved_ticks, 0);  // the elbow got out of the way
      EXPECT_EQ(GetOutcome(world, e)->arms[0].status, LimbStatus::kReached);
    } else {
      EXPECT_GT(touching_ticks, 0);  // the check can fail
    }
  }
}

// A box on a kinematic path circling in front of the right shoulder at
// 1 m/s (0.15 m radius, 6.7 m/s^2 toward the centre): a target on it.
struct CirclingBox {
  PhysicsBodyId id;
  ObstacleId obstacle;
};
CirclingBox AddCirclingBox(PhysicsWorld& physics) {
  constexpr double kRadius = 0.15, kSpeed = 1.0;
  constexpr int kKeys = 48;
  const Vector3d centre(-0.22, 1.15, 0.42);
  PhysicsBodyDesc box;
  box.name = "box";
  box.motion = MotionType::kKinematic;
  box.shape.half_extents = Vector3d(0.03, 0.03, 0.03);
  const double period = 2 * kPi * kRadius / kSpeed;
  for (int k = 0; k <= kKeys; ++k) {
    const double a = 2 * kPi * k / kKeys;
    box.path.push_back({period * k / kKeys,
                        At(centre + kRadius * Vector3d(std::cos(a), std::sin(a), 0))});
  }
  box.path_end = PathEnd::kLoop;
  const AddPhysicsBodyResult added = physics.AddBody(box);
  EXPECT_TRUE(added.ok());
  return {added.id, added.obstacle};
}

// The hand's grasp point on a box, in the box's frame: by default its near
// face (the character faces +z).
HandTarget OnTheBox(PhysicsBodyId box, const Vector3d& grasp = Vector3d(0, 0, -0.03)) {
  HandTarget t;
  t.body = box;
  t.position_ws = grasp;
  t.has_orientation = false;
  return t;
}

// The hand intercepts the box, then stays on its grasp point within 5 mm
// every tick at 60 Hz, the box's velocity fed forward, with collision tests
// on (the hand may touch the box it reaches for, nothing else).
TEST(TickWithPhysics, TargetOnABodyMovingAt1MpsIsInterceptedThenTrackedWithin5mm) {
  CollisionWorld collision;
  World world;
  const Entity e = AddCharacter(world, MakeDefaultCharacterSetup(), &collision);
  PhysicsWorld physics(collision);
  const CirclingBox box = AddCirclingBox(physics);
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, OnTheBox(box.id)), TargetStatus::kOk);
  int intercepted = -1;
  double worst = 0;
  for (int k = 0; k < 180; ++k) {
    ASSERT_EQ(TickWithPhysics(world, physics, TickOptions{}).released, 0);
    const LimbOutcome& arm = GetOutcome(world, e)->arms[0];
    ASSERT_TRUE(std::isfinite(arm.remaining)) << k;
    if (intercepted < 0 && arm.ok() && arm.remaining < 5e-3) intercepted = k;
    if (intercepted >= 0) {
      EXPECT_EQ(arm.status, LimbStatus::kReached) << "tick " << k;
      worst = std::max(worst, arm.remaining);
    }
  }
  ASSERT_GE(intercepted, 0);
  EXPECT_LT(intercepted, 60);  // within a second
  EXPECT_LT(worst, 5e-3);
  // The box's place, as the hand saw it: the grasp point.
  BodyState s;
  ASSERT_EQ(physics.GetState(box.id, &s), PhysicsStatus::kOk);
  EXPECT_LT((GetHandWorld(world, e, Hand::kRight)->effector - s.pose_ws * Vector3d(0, 0, -0.03)).norm(),
            5e-3);
}

// A removed body releases the hand riding on it (counted in the result),
// and a hand on a body holds still through ticks without physics.
TEST(TickWithPhysics, RemovedTargetBodyReleasesTheHand) {
  CollisionWorld collision;
  World world;
  const Entity e = AddCharacter(world, MakeDefaultCharacterSetup(), &collision);
  PhysicsWorld physics(collision);
  const CirclingBox box = AddCirclingBox(physics);
  const Vector3d start = GetHandWorld(world, e, Hand::kRight)->effector;
  ASSERT_EQ(SetReachTarget(world, e, Hand::kRight, OnTheBox(box.id)), TargetStatus::kOk);
  for (int k = 0; k < 10; ++k) Tick(world, TickOptions{});  // no physics: nothing to follow
  EXPECT_LT((GetHandWorld(world, e, Hand::kRight)->effector - start).norm(), 1e-9);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(TickWithPhysics(world, physics, TickOptions{}).released, 0);
  ASSERT_EQ(physics.RemoveBody(box.id), PhysicsStatus::kOk);
  EXPECT_EQ(TickWithPhysics(world, physics, TickOptions{}).released, 1);
  EXPECT_FALSE(GetHandGoal(world, e, Hand::kRight)->active);
  for (int k = 0; k < 30; ++k) ASSERT_EQ(TickWithPhysics(world, physics, TickOptions{}).released, 0);
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  for (const Transform& t : cc->pose.model) ASSERT_TRUE(t.translation.allFinite());
}

// A table in front of the character and an 8 cm box on it, dynamic; the
// right hand goes to the box's top and takes it.
struct TableScene {
  CollisionWorld collision;
  World world;
  Entity e;
  std::unique_ptr<PhysicsWorld> physics;
  PhysicsBodyId box;
};
constexpr double kTableTop = 0.95;
void MakeTableScene(TableScene* t, double box_mass = 0.5) {
  (void)t->collision.AddBox("table", At(Vector3d(-0.15, kTableTop - 0.02, 0.59)), Vector3d(0.35, 0.02, 0.2));
  t->e = AddCharacter(t->world, MakeDefaultCharacterSetup(), &t->collision);
  t->physics = std::make_unique<PhysicsWorld>(t->collision);
  PhysicsBodyDesc box;
  box.name = "box";
  box.motion = MotionType::kDynamic;
  box.mass = box_mass;
  box.shape.half_extents = Vector3d(0.04, 0.04, 0.04);
  box.pose_ws = At(Vector3d(-0.2, kTableTop + 0.04, 0.45));
  const AddPhysicsBodyResult added = t->physics->AddBody(box);
  ASSERT_TRUE(added.ok());
  t->box = added.id;
}

// Brings the hand above the box (a straight path from the hanging hand
// would cut the table's edge), then rides on the box's top until within
// grasp reach of it.
bool ReachTheBox(TableScene& t) {
  BodyState s;
  if (t.physics->GetState(t.box, &s) != PhysicsStatus::kOk) return false;
  HandTarget above;
  above.position_ws = s.pose_ws.translation() + Vector3d(0, 0.15, 0);
  above.has_orientation = false;
  if (SetReachTarget(t.world, t.e, Hand::kRight, above) != TargetStatus::kOk) return false;
  for (int k = 0; k < 60; ++k) (void)TickWithPhysics(t.world, *t.physics, TickOptions{});
  if (SetReachTarget(t.world, t.e, Hand::kRight, OnTheBox(t.box, Vector3d(0, 0.04, 0))) !=
      TargetStatus::kOk) {
    return false;
  }
  for (int k = 0; k < 120; ++k) {
    (void)TickWithPhysics(t.world, *t.physics, TickOptions{});
    const LimbOutcome& arm = GetOutcome(t.world, t.e)->arms[0];
    if (arm.ok() && arm.remaining < 1e-3) return true;
  }
  return false;
}

Isometry3d RightHandBone(const World& world, Entity e) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const int bone = cc->character->limb(LimbKind::kRightArm).end;
  return cc->model_to_world.ToIsometry() * cc->pose.model[static_cast<size_t>(bone)].ToIsometry();
}

// Taken, the box is carried up off the table and across, exactly with the
// hand's bone every tick; let go above the table, it falls, settles within
// 2 s and then stays within 1 mm.
TEST(Grasp, AHeldBodyFollowsItsHandThenSettlesWhereItIsLetGo) {
  TableScene t;
  MakeTableScene(&t);
  ASSERT_TRUE(ReachTheBox(t));
  ASSERT_EQ(Grasp(t.world, t.e, Hand::kRight, *t.physics, t.box), GraspStatus::kOk);
  EXPECT_EQ(HeldBody(t.world, t.e, Hand::kRight), t.box);
  BodyState s;
  ASSERT_EQ(t.physics->GetState(t.box, &s), PhysicsStatus::kOk);
  EXPECT_EQ(s.motion, MotionType::kKinematic);
  const Isometry3d in_bone = RightHandBone(t.world, t.e).inverse() * s.pose_ws;
  HandTarget carry;
  carry.position_ws = GetHandWorld(t.world, t.e, Hand::kRight)->effector + Vector3d(0.15, 0.12, 0);
  carry.has_orientation = false;
  carry.duration = 0.8;
  ASSERT_EQ(SetReachTarget(t.world, t.e, Hand::kRight, carry), TargetStatus::kOk);
  double worst = 0, moved = 0;
  const Vector3d start = s.pose_ws.translation();
  for (int k = 0; k < 60; ++k) {
    ASSERT_EQ(TickWithPhysics(t.world, *t.physics, TickOptions{}).dropped, 0);
    EXPECT_EQ(GetOutcome(t.world, t.e)->arms[0].status, LimbStatus::kReached) << "tick " << k;
    ASSERT_EQ(t.physics->GetState(t.box, &s), PhysicsStatus::kOk);
    const Isometry3d now = RightHandBone(t.world, t.e).inverse() * s.pose_ws;
    worst = std::max(worst, (now.translation() - in_bone.translation()).norm());
    moved = std::max(moved, (s.pose_ws.translation() - start).norm());
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(moved, 0.1);
  ASSERT_EQ(GetOutcome(t.world, t.e)->arms[0].status, LimbStatus::kReached);
  ASSERT_EQ(ReleaseGrasp(t.world, t.e, Hand::kRight, *t.physics), GraspStatus::kOk);
  EXPECT_FALSE(HeldBody(t.world, t.e, Hand::kRight).valid());
  ASSERT_EQ(ClearReachTarget(t.world, t.e, Hand::kRight), TargetStatus::kOk);
  for (int k = 0; k < 120; ++k) (void)TickWithPhysics(t.world, *t.physics, TickOptions{});
  ASSERT_EQ(t.physics->GetState(t.box, &s), PhysicsStatus::kOk);
  EXPECT_EQ(s.motion, MotionType::kDynamic);
  const Vector3d settled = s.pose_ws.translation();
  EXPECT_NEAR(settled.y(), kTableTop + 0.04, 2e-3);  // on the table
  for (int k = 0; k < 60; ++k) {
    (void)TickWithPhysics(t.world, *t.physics, TickOptions{});
    ASSERT_EQ(t.physics->GetState(t.box, &s), PhysicsStatus::kOk);
    EXPECT_LT((s.pose_ws.translation() - settled).norm(), 1e-3) << k;
  }
}

// A tray taken by both hands: the right hand carries it, the left one
// follows its own grasp frame on it. Both hands stay on their grasp frames
// every tick of the carry (to 1e-9 m and rad); the left lets go and the
// right still carries it; the right lets go, the left with it, and the tray
// falls back to the table.
TEST(Grasp, TwoHandsCarryOneBodyEachOnItsGraspFrame) {
  TableScene t;
  MakeTableScene(&t);
  PhysicsWorld& physics = *t.physics;
  PhysicsBodyDesc tray;
  tray.name = "tray";
  tray.mass = 1.0;
  tray.shape.half_extents = Vector3d(0.16, 0.03, 0.08);
  tray.pose_ws = At(Vector3d(0, kTableTop + 0.03, 0.48));
  const PhysicsBodyId body = physics.AddBody(tray).id;
  ASSERT_TRUE(body.valid());
  ASSERT_EQ(physics.RemoveBody(t.box), PhysicsStatus::kOk);
  const Vector3d side[2] = {Vector3d(-0.18, 0.03, 0), Vector3d(0.18, 0.03, 0)};  // right, left
  for (const Hand h : kHands) {
    HandTarget above;
    above.position_ws = tray.pose_ws * (side[static_cast<int>(h)] + Vector3d(0, 0.15, 0));
    above.has_orientation = false;
    ASSERT_EQ(SetReachTarget(t.world, t.e, h, above), TargetStatus::kOk);
  }
  for (int k = 0; k < 60; ++k) (void)TickWithPhysics(t.world, physics, TickOptions{});
  for (const Hand h : kHands)
    ASSERT_EQ(SetReachTarget(t.world, t.e, h, OnTheBox(body, side[static_cast<int>(h)])), TargetStatus::kOk);
  bool there = false;
  for (int k = 0; k < 180 && !there; ++k) {
    (void)TickWithPhysics(t.world, physics, TickOptions{});
    const ReachOutcome& o = *GetOutcome(t.world, t.e);
    there = o.arms[0].ok() && o.arms[1].ok() && o.arms[0].remaining < 1e-3 && o.arms[1].remaining < 1e-3;
  }
  ASSERT_TRUE(there);
  ASSERT_EQ(Grasp(t.world, t.e, Hand::kRight, physics, body), GraspStatus::kOk);
  ASSERT_EQ(Grasp(t.world, t.e, Hand::kLeft, physics, body), GraspStatus::kOk);
  EXPECT_EQ(Grasp(t.world, t.e, Hand::kLeft, physics, body), GraspStatus::kBusy);
  EXPECT_EQ(HeldBody(t.world, t.e, Hand::kLeft), body);
  // Each hand's end frame in the tray's frame, as taken.
  BodyState s;
  ASSERT_EQ(physics.GetState(body, &s), PhysicsStatus::kOk);
  auto hand_in_body = [&](Hand h) {
    const std::optional<LimbEnd> end = GetHandWorld(t.world, t.e, h);
    return Isometry3d(s.pose_ws.inverse() * (Eigen::Translation3d(end->effector) * end->orientation));
  };
  const Isometry3d grip[2] = {hand_in_body(Hand::kRight), hand_in_body(Hand::kLeft)};
  HandTarget lift;
  lift.position_ws = GetHandWorld(t.world, t.e, Hand::kRight)->effector + Vector3d(0, 0.15, -0.06);
  lift.has_orientation = false;
  lift.duration = 0.8;
  ASSERT_EQ(SetReachTarget(t.world, t.e, Hand::kRight, lift), TargetStatus::kOk);
  double worst = 0, turned = 0;
  const Vector3d start = s.pose_ws.translation();
  for (int k = 0; k < 60; ++k) {
    ASSERT_EQ(TickWithPhysics(t.world, physics, TickOptions{}).dropped, 0);
    ASSERT_EQ(physics.GetState(body, &s), PhysicsStatus::kOk);
    for (const Hand h : kHands) {
      const Isometry3d now = hand_in_body(h);
      worst = std::max(worst, (now.translation() - grip[static_cast<int>(h)].translation()).norm());
      turned = std::max(turned, Eigen::AngleAxisd(Eigen::Matrix3d(now.linear().transpose() *
                                                                   grip[static_cast<int>(h)].linear())).angle());
      EXPECT_EQ(GetOutcome(t.world, t.e)->arms[h].status, LimbStatus::kReached) << "tick " << k << " hand " << int(h);
    }
  }
  // Exactly: the second hand's goal is its frame where the lead's solve put the tray.
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(turned, 1e-9);
  EXPECT_GT((s.pose_ws.translation() - start).norm(), 0.1);  // it was carried
  // Carried back down, the tick allocates nothing.
  lift.position_ws.y() -= 0.1;
  ASSERT_EQ(SetReachTarget(t.world, t.e, Hand::kRight, lift), TargetStatus::kOk);
  const long before = test::AllocationCount();
  for (int k = 0; k < 60; ++k) (void)TickWithPhysics(t.world, physics, TickOptions{});
  EXPECT_EQ(test::AllocationCount() - before, 0);
  ASSERT_EQ(physics.GetState(body, &s), PhysicsStatus::kOk);
  for (const Hand h : kHands)
    EXPECT_LT((hand_in_body(h).translation() - grip[static_cast<int>(h)].translation()).norm(), 1e-9);
  // The left lets go: the right still carries it.
  ASSERT_EQ(ReleaseGrasp(t.world, t.e, Hand::kLeft, physics), GraspStatus::kOk);
  EXPECT_FALSE(HeldBody(t.world, t.e, Hand::kLeft).valid());
  EXPECT_EQ(HeldBody(t.world, t.e, Hand::kRight), body);
  ASSERT_EQ(physics.GetState(body, &s), PhysicsStatus::kOk);
  EXPECT_EQ(s.motion, MotionType::kKinematic);
  // Taken again by the left, then the right lets go: both let go, and the
  // tray falls back to the table.
  ASSERT_EQ(SetReachTarget(t.world, t.e, Hand::kLeft, OnTheBox(body, grip[1].translation())), TargetStatus::kOk);
  GraspStatus again = GraspStatus::kNotThere;
  for (int k = 0; k < 120 && again == GraspStatus::kNotThere; ++k) {
    (void)TickWithPhysics(t.world, physics, TickOptions{});
    again = Grasp(t.world, t.e, Hand::kLeft, physics, body);
  }
  ASSERT_EQ(again, GraspStatus::kOk);
  ASSERT_EQ(ReleaseGrasp(t.world, t.e, Hand::kRight, physics), GraspStatus::kOk);
  EXPECT_FALSE(HeldBody(t.world, t.e, Hand::kLeft).valid());
  EXPECT_EQ(ReleaseGrasp(t.world, t.e, Hand::kLeft, physics), GraspStatus::kNotHeld);
  for (int k = 0; k < 180; ++k) (void)TickWithPhysics(t.world, physics, TickOptions{});
  ASSERT_EQ(physics.GetState(body, &s), PhysicsStatus::kOk);
  EXPECT_EQ(s.motion, MotionType::kDynamic);
  EXPECT_NEAR(s.pose_ws.translation().y(), kTableTop + 0.03, 2e-3);
}

// Every refusal has its status, and none changes the body or the hand.
TEST(Grasp, RefusalsSayWhy) {
  TableScene t;
  MakeTableScene(&t);
  PhysicsWorld& physics = *t.physics;
  EXPECT_EQ(Grasp(t.world, t.e, Hand::kRight, physics, t.box), GraspStatus::kNotThere);  // not on its way
  EXPECT_EQ(Grasp(t.world, t.e, Hand::kRight, physics, PhysicsBodyId{}), GraspStatus::kStaleBody);
  EXPECT_EQ(Grasp(t.world, Entity{}, Hand::kRight, physics, t.box), GraspStatus::kStaleEntity);
  EXPECT_EQ(ReleaseGrasp(t.world, t.e, Hand::kRight, physics), GraspStatus::kNotHeld);
  PhysicsBodyDesc wall;
  wall.name = "wall";
  wall.motion = MotionType::kStatic;
  wall.shape.half_extents = Vector3d(0.1, 0.1, 0.1);
  wall.pose_ws = At(Vector3d(1.5, 1, 1.5));
  const PhysicsBodyId fixed = physics.AddBody(wall).id;
  EXPECT_EQ(Grasp(t.world, t.e, Hand::kRight, physics, fixed), GraspStatus::kWrongMotion);
  ReachSettings light = *GetReachSettings(t.world, t.e);
  light.max_grasp_mass = 0.25;
  ASSERT_EQ(SetReachSettings(t.world, t.e, light), TargetStatus::kOk);
  ASSERT_TRUE(ReachTheBox(t));
  EXPECT_EQ(Grasp(t.world, t.e, Hand::kRight, physics, t.box), GraspStatus::kTooHeavy);
  light.max_grasp_mass = 25;
  ASSERT_EQ(SetReachSettings(t.world, t.e, light), TargetStatus::kOk);
  BodyState s;
  ASSERT_EQ(physics.GetState(t.box, &s), PhysicsStatus::kOk);
  EXPECT_EQ(s.motion, MotionType::kDynamic);  // the refusals left it alone
  ASSERT_EQ(Grasp(t.world, t.e, Hand::kRight, physics, t.box), GraspStatus::kOk);
  EXPECT_EQ(Grasp(t.world, t.e, Hand::kRight, physics, t.box), GraspStatus::kBusy);
  // The other hand may take it too (a two-hand carry), once it is there.
  EXPECT_EQ(Grasp(t.world, t.e, Hand::kLeft, physics, t.box), GraspStatus::kNotThere);
  light.max_grasp_mass = std::nan("");
  EXPECT_EQ(SetReachSettings(t.world, t.e, light), TargetStatus::kInvalidSettings);
  // A held body removed: the hand lets it go, counted once.
  ASSERT_EQ(physics.RemoveBody(t.box), PhysicsStatus::kOk);
  EXPECT_EQ(TickWithPhysics(t.world, physics, TickOptions{}).dropped, 1);
  EXPECT_FALSE(HeldBody(t.world, t.e, Hand::kRight).valid());
  for (int k = 0; k < 30; ++k) ASSERT_EQ(TickWithPhysics(t.world, physics, TickOptions{}).dropped, 0);
  const CharacterComponent* cc = t.world.Get<CharacterComponent>(t.e);
  for (const Transform& x : cc->pose.model) ASSERT_TRUE(x.translation.allFinite());
}

// A ball rolled at the character's shins bounces off its legs (kinematic
// parts) instead of passing through; the contact names the part.
TEST(TickWithPhysics, BallRolledAtTheLegsBouncesOffAndIsReported) {
  CollisionWorld collision;
  const ObstacleId floor = collision.AddBox("floor", At(Vector3d(0, -0.05, 0)), Vector3d(3, 0.05, 3)).id;
  ASSERT_TRUE(floor.valid());
  World world;
  const Entity e = AddCharacter(world, MakeDefaultCharacterSetup(), &collision);
  PhysicsWorld physics(collision);
  PhysicsBodyDesc ball;
  ball.name = "ball";
  ball.shape.kind = BodyShapeKind::kSphere;
  ball.shape.radius = 0.06;
  ball.mass = 0.4;
  ball.pose_ws = At(Vector3d(-0.1, 0.06, 1.2));
  ball.linear_velocity_ws = Vector3d(0, 0, -2.0);  // toward the character, which faces +z
  const PhysicsBodyId id = physics.AddBody(ball).id;
  ASSERT_TRUE(physics.Contains(id));
  TickOptions options;
  bool reported = false;
  std::string part;
  for (int i = 0; i < 90; ++i) {
    (void)TickWithPhysics(world, physics, options);
    for (const CharacterContact& c : physics.CharacterContacts()) {
      if (c.body != id || !(c.impulse > 0)) continue;
      EXPECT_EQ(c.character, GetCollisionBody(world, e));
      reported = true;
      part = std::string(collision.PartName(c.character, c.part));
    }
  }
  BodyState s;
  ASSERT_EQ(physics.GetState(id, &s), PhysicsStatus::kOk);
  EXPECT_TRUE(reported);
  EXPECT_TRUE(part.find("calf") != std::string::npos || part.find("foot") != std::string::npos ||
              part.find("thigh") != std::string::npos)
      << part;
  EXPECT_GT(s.pose_ws.translation().z(), 0.0);  // still in front of the character
  EXPECT_GT(s.linear_velocity_ws.z(), -0.5);    // stopped or bounced back
}

// With a physics world that has no bodies, the tick is the reach's tick.
TEST(TickWithPhysics, WithoutBodiesItGivesTheReachTicksPoses) {
  const testing::OfficeEnvironment env = testing::OfficeWithFloor();
  uint64_t hashes[2];
  for (int with_physics = 0; with_physics < 2; ++with_physics) {
    CollisionWorld collision;
    testing::AddOfficeEnvironment(collision, env);
    World world;
    const Entity e = AddCharacter(world, MakeDefaultCharacterSetup(), &collision);
    std::unique_ptr<PhysicsWorld> physics;
    if (with_physics) physics = std::make_unique<PhysicsWorld>(collision);
    std::mt19937_64 rng(3);
    TickOptions options;
    options.collision = &collision;
    for (int i = 0; i < 300; ++i) {
      if (i % 30 == 0) {
        HandTarget t = testing::Target(testing::RandomGoal(world, e, Hand::kRight, rng), true);
        (void)SetReachTarget(world, e, Hand::kRight, t);
      }
      if (physics) {
        (void)TickWithPhysics(world, *physics, options);
      } else {
        Tick(world, options);
      }
    }
    hashes[with_physics] = HashPoses(world);
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

// Four characters reaching over the office's table while 30 bodies fall on
// it and around them: after 1,000 ticks the poses and the bodies hash the
// same serial and parallel, and run after run.
struct Hashes {
  uint64_t poses = 0, bodies = 0;
  friend bool operator==(const Hashes&, const Hashes&) = default;
};

Hashes RunDynamicsScene(int workers, uint64_t seed) {
  CollisionWorld collision;
  testing::AddOfficeEnvironment(collision, testing::OfficeWithFloor());
  World world;
  std::vector<Entity> characters;
  for (int i = 0; i < 4; ++i) {
    CharacterSetup s = MakeDefaultCharacterSetup();
    s.model_to_world.translation += Vector3d(0.05 * i - 0.08, 0, 0.03 * (i % 2));
    characters.push_back(AddCharacter(world, s, &collision));
  }
  PhysicsWorld physics(collision);
  for (const PhysicsBodyDesc& d : testing::RandomBodies(30, seed)) EXPECT_TRUE(physics.AddBody(d).ok());
  PhysicsBodyDesc sweeper;
  sweeper.name = "sweeper";
  sweeper.motion = MotionType::kKinematic;
  sweeper.shape.kind = BodyShapeKind::kCapsule;
  sweeper.shape.radius = 0.04;
  sweeper.shape.half_length = 0.15;
  sweeper.path = {{0, At(Vector3d(-0.6, 1.2, 0.3))}, {2, At(Vector3d(0.6, 1.2, 0.3))},
                  {4, At(Vector3d(-0.6, 1.2, 0.3))}};
  sweeper.path_end = PathEnd::kLoop;
  EXPECT_TRUE(physics.AddBody(sweeper).ok());
  ThreadPool pool(workers + 1);
  TickOptions options;
  options.pool = workers > 0 ? &pool : nullptr;
  options.grain = 1;
  std::mt19937_64 rng(seed);
  for (int tick = 0; tick < 1000; ++tick) {
    if (tick % 45 == 0) {
      for (size_t i = 0; i < characters.size(); ++i) {
        const Hand hand = (tick / 45 + i) % 3 == 2 ? Hand::kLeft : Hand::kRight;
        HandTarget t = testing::Target(testing::RandomGoal(world, characters[i], hand, rng), true);
        t.duration = 0.4 + 0.03 * double(i);
        (void)SetReachTarget(world, characters[i], hand, t);
      }
    }
    (void)TickWithPhysics(world, physics, options);
  }
  return {HashPoses(world), physics.HashBodies()};
}

// HashPoses and HashBodies of RunDynamicsScene(_, 21) after its 1,000 ticks.
// Any change to what a tick or a physics step computes changes them: when a
// change means to, run this test, check the scene (reach run), and paste the
// hashes it prints here in the same commit.
constexpr Hashes kDynamicsSceneHashes = {0x9bd209c42ff8ddde, 0x153ee203aa6a5ab0};

TEST(TickWithPhysics, SerialAndParallelTicksHashAlikeRunAfterRun) {
  const Hashes serial = RunDynamicsScene(0, 21);
  const Hashes again = RunDynamicsScene(0, 21);
  const Hashes parallel = RunDynamicsScene(1, 21);
  EXPECT_EQ(serial, again);
  EXPECT_EQ(serial, parallel);
  const Hashes other = RunDynamicsScene(0, 22);
  EXPECT_NE(serial.poses, other.poses);
  EXPECT_NE(serial.bodies, other.bodies);
  std::printf("after 1000 ticks: pose hash %016llx, body hash %016llx\n",
              static_cast<unsigned long long>(serial.poses),
              static_cast<unsigned long long>(serial.bodies));
  EXPECT_EQ(serial, kDynamicsSceneHashes)
      << "the reference scene moved: if on purpose, pin the hashes printed above";
}

TEST(TickWithPhysics, AllocatesNothing) {
  CollisionWorld collision;
  testing::AddOfficeEnvironment(collision, testing::OfficeWithFloor());
  World world;
  std::vector<Entity> characters;
  for (int i = 0; i < 2; ++i) {
    CharacterSetup s = MakeDefaultCharacterSetup();
    s.model_to_world.translation.x() += 0.05 * i;
    characters.push_back(AddCharacter(world, s, &collision));
  }
  PhysicsWorld physics(collision);
  std::vector<PhysicsBodyId> ids;
  for (const PhysicsBodyDesc& d : testing::RandomBodies(20, 4)) ids.push_back(physics.AddBody(d).id);
  PhysicsBodyDesc pusher;
  pusher.name = "pusher";
  pusher.motion = MotionType::kKinematic;
  pusher.shape.kind = BodyShapeKind::kBox;
  pusher.shape.half_extents = Vector3d(0.05, 0.05, 0.05);
  pusher.pose_ws = At(Vector3d(-0.3, 1.1, 0.35));
  const PhysicsBodyId k = physics.AddBody(pusher).id;
  // The left hands ride on the pusher (the hand may touch it).
  for (Entity e : characters) ASSERT_EQ(SetReachTarget(world, e, Hand::kLeft, OnTheBox(k)), TargetStatus::kOk);
  ThreadPool pool(2);
  TickOptions options;
  std::mt19937_64 rng(8);
  std::vector<testing::Goal> goals;
  for (int i = 0; i < 32; ++i) goals.push_back(testing::RandomGoal(world, characters[i % 2], Hand::kRight, rng));
  // The warm-up runs the same goals and moves as the counted ticks, so that
  // Bullet's arrays have met the scene's high-water marks.
  auto tick = [&](int i) {
    if (i % 20 == 0) {
      for (Entity e : characters) {
        (void)SetReachTarget(world, e, Hand::kRight, testing::Target(goals[(i / 20) % goals.size()], true));
      }
    }
    (void)physics.SetKinematicTarget(k, At(Vector3d(-0.3 + 0.2 * std::sin(2 * 3.14159265358979 * i / 160), 1.1, 0.35)));
    options.pool = i % 2 == 0 ? &pool : nullptr;
    (void)TickWithPhysics(world, physics, options);
    (void)physics.CharacterContacts();
  };
  for (int i = 0; i < 640; ++i) tick(i);
  const long before = test::AllocationCount();
  for (int i = 640; i < 960; ++i) tick(i);
  EXPECT_EQ(test::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace reach
