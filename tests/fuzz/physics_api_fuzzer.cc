// libFuzzer target: the physics layer's API (engine/physics_world.h) driven
// by a sequence of calls the input spells: bodies added with any shape,
// motion, mass, material, pose, velocities and path (NaN, Inf, negative,
// huge and zero values included), removed (through the physics world or the
// collision world), moved, switched between kinematic and dynamic, stepped
// with any dt; a character's body posed anywhere; ids stale or made up; a
// reaching character (the default one) whose hands ride on bodies, grasp
// them and let them go, ticked with physics.
// Checks, after every call:
//   - a call returns a status, never crashes; AddBody's is CheckBodyDesc's;
//   - every live body reads back with a rigid pose and finite velocities
//     (never a NaN pose), and the collision world has its obstacle exactly
//     where the body is;
//   - removed and made-up ids are stale (kStaleId) everywhere;
//   - Step's substeps are within max_substeps, its remainder in [0, fixed_dt);
//   - the reaching character's pose stays finite; a hand holds a live,
//     kinematic body, or none; Grasp and ReleaseGrasp agree with HeldBody.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "fuzz_input.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/default_character.h"
#include "reach/engine/physics_tick.h"
#include "reach/engine/physics_world.h"

namespace {

using namespace reach;
using reach::fuzz::FuzzReader;

constexpr int kMaxOps = 96;
constexpr int kMaxLive = 12;

Eigen::Vector3d Vec(FuzzReader& in, double lo, double hi) {
  const double x = in.Any(lo, hi), y = in.Any(lo, hi), z = in.Any(lo, hi);
  return {x, y, z};
}

// A pose: usually rigid, sometimes scaled or not finite.
Eigen::Isometry3d Pose(FuzzReader& in) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec(in, -3, 3);
  const double w = in.Any(-1, 1), x = in.Any(-1, 1), y = in.Any(-1, 1), z = in.Any(-1, 1);
  Eigen::Quaterniond q(w, x, y, z);
  const uint8_t how = in.Byte() % 8;
  if (how != 0 && std::isfinite(q.norm()) && q.norm() > 1e-9) q.normalize();
  if (q.coeffs().allFinite() && std::abs(q.norm() - 1) < 1e-6) {
    t.linear() = q.toRotationMatrix();
  } else {
    t.linear() = Eigen::Matrix3d::Identity() * (how == 0 ? 1.5 : 1.0);
  }
  if (how == 1) t.linear()(0, 0) = in.Any(-2, 2);
  return t;
}

PhysicsBodyDesc Desc(FuzzReader& in) {
  PhysicsBodyDesc d;
  d.name = "b";
  d.motion = static_cast<MotionType>(in.Byte() % 3);
  d.shape.kind = static_cast<BodyShapeKind>(in.Byte() % 5);
  d.shape.half_extents = Vec(in, -0.05, 0.3);
  d.shape.radius = in.Any(-0.05, 0.3);
  d.shape.half_length = in.Any(-0.05, 0.3);
  const int points = in.Int(0, 9);
  for (int i = 0; i < points; ++i) d.shape.points.push_back(Vec(in, -0.3, 0.3));
  for (int i = 0; i + 2 < points && d.shape.kind == BodyShapeKind::kMesh; i += 3) {
    d.shape.indices.insert(d.shape.indices.end(), {i, in.Int(-1, points), i + 2});
  }
  d.mass = in.Any(-1, 5);
  d.material.friction = in.Any(-0.5, 2);
  d.material.restitution = in.Any(-0.5, 1.5);
  d.material.rolling_friction = in.Any(-0.01, 0.05);
  d.material.linear_damping = in.Any(-0.5, 1.5);
  d.material.angular_damping = in.Any(-0.5, 1.5);
  d.pose_ws = Pose(in);
  d.linear_velocity_ws = Vec(in, -5, 5);
  d.angular_velocity_ws = Vec(in, -10, 10);
  const int keys = in.Int(0, 3);
  double time = 0;
  for (int i = 0; i < keys; ++i) {
    time += in.Any(-0.5, 2);
    d.path.push_back({time, Pose(in)});
  }
  d.path_end = in.Bool() ? PathEnd::kLoop : PathEnd::kHold;
  return d;
}

struct Case {
  CollisionWorld collision;
  CharacterBodyId character;
  std::vector<Eigen::Isometry3d> bones;
  std::vector<PhysicsBodyId> live, dead;
  std::unique_ptr<World> world;  // the reaching character's, made when first used
  Entity reacher;
};

void TracePose(const char* what, const Eigen::Isometry3d& t) {
  const Eigen::Matrix4d& m = t.matrix();
  FUZZ_TRACE("  %s (%.17g %.17g %.17g) rows (%.17g %.17g %.17g) (%.17g %.17g %.17g) (%.17g %.17g %.17g)\n", what,
             m(0, 3), m(1, 3), m(2, 3), m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
             m(2, 2));
}

void CheckBodies(const Case& c, const PhysicsWorld& physics) {
  for (const PhysicsBodyId id : c.live) {
    BodyState s;
    FUZZ_CHECK(physics.GetState(id, &s) == PhysicsStatus::kOk, "a live body is stale");
    FUZZ_CHECK(s.pose_ws.matrix().allFinite(), "a body's pose is not finite");
    const Eigen::Matrix3d r = s.pose_ws.linear();
    if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() >= 1e-6) TracePose("body", s.pose_ws);
    FUZZ_CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                   std::abs(r.determinant() - 1) < 1e-6,
               "a body's rotation is not a rotation");
    FUZZ_CHECK(s.linear_velocity_ws.allFinite() && s.angular_velocity_ws.allFinite(),
               "a body's velocity is not finite");
    Eigen::Isometry3d seen;
    FUZZ_CHECK(c.collision.GetObstacleTransform(physics.Obstacle(id), &seen) == CollisionStatus::kOk,
               "a live body has no obstacle");
    FUZZ_CHECK((seen.translation() - s.pose_ws.translation()).norm() <=
                   1e-9 * (1 + s.pose_ws.translation().norm()),
               "the collision world has a body elsewhere than the simulation");
  }
  for (const PhysicsBodyId id : c.dead) {
    BodyState s;
    FUZZ_CHECK(physics.GetState(id, &s) == PhysicsStatus::kStaleId, "a removed id is not stale");
    FUZZ_CHECK(!physics.Contains(id), "a removed id is contained");
  }
  FUZZ_CHECK(physics.BodyCount() == static_cast<int>(c.live.size()), "the body count is off");
}

PhysicsBodyId Pick(FuzzReader& in, const Case& c) {
  const uint8_t which = in.Byte();
  if (which % 8 == 7 || (c.live.empty() && c.dead.empty())) return PhysicsBodyId{in.U32() % 64, in.U32()};
  if (which % 8 == 6 && !c.dead.empty()) return c.dead[which % c.dead.size()];
  if (c.live.empty()) return c.dead[which % c.dead.size()];
  return c.live[which % c.live.size()];
}

void Forget(Case& c, PhysicsBodyId id) {
  std::erase(c.live, id);
  c.dead.push_back(id);
}

// A two-bone character: the physics world's kinematic parts follow it.
void AddCharacter(Case& c) {
  const std::vector<int> parents{-1, 0};
  Eigen::Isometry3d child = Eigen::Isometry3d::Identity();
  child.translation() = Eigen::Vector3d(0, 0.4, 0);
  c.bones = {Eigen::Isometry3d::Identity(), child};
  std::vector<BodyPartDesc> parts(2);
  for (int i = 0; i < 2; ++i) {
    parts[static_cast<size_t>(i)].name = i == 0 ? "torso" : "arm";
    parts[static_cast<size_t>(i)].bone = i;
    parts[static_cast<size_t>(i)].b = Eigen::Vector3d(0, 0.3, 0);
    parts[static_cast<size_t>(i)].radius = 0.08;
  }
  const AddBodyResult r = c.collision.AddBody(parents, c.bones, parts);
  FUZZ_CHECK(r.ok(), "the character's body was refused");
  c.character = r.id;
}

void Step(FuzzReader& in, PhysicsWorld& physics) {
  const double dt = in.Any(-0.05, 0.2);
  const StepResult r = physics.Step(dt);
  FUZZ_TRACE("Step(%g) -> %s, %d substeps\n", dt, ToString(r.status), r.substeps);
  const bool valid = std::isfinite(dt) && dt >= 0;
  FUZZ_CHECK((r.status == PhysicsStatus::kOk) == valid, "Step's status for dt %g", dt);
  FUZZ_CHECK(r.substeps >= 0 && r.substeps <= physics.settings().max_substeps, "%d substeps", r.substeps);
  FUZZ_CHECK(r.remainder >= 0 && r.remainder < physics.settings().fixed_dt, "remainder %g", r.remainder);
  FUZZ_CHECK(std::isfinite(r.dropped) && r.dropped >= 0, "dropped %g", r.dropped);
}

void CheckReacher(const Case& c, const PhysicsWorld& physics) {
  const CharacterComponent* cc = c.world->Get<CharacterComponent>(c.reacher);
  FUZZ_CHECK(cc != nullptr, "the reaching character is gone");
  for (const Transform& t : cc->pose.model) {
    FUZZ_CHECK(t.translation.allFinite() && t.rotation.coeffs().allFinite(), "a NaN pose");
  }
  for (const Hand h : {Hand::kRight, Hand::kLeft}) {
    const PhysicsBodyId held = HeldBody(*c.world, c.reacher, h);
    if (!held.valid()) continue;
    BodyState s;
    FUZZ_CHECK(physics.GetState(held, &s) == PhysicsStatus::kOk, "a hand holds a removed body");
    FUZZ_CHECK(s.motion == MotionType::kKinematic, "a held body is %s", ToString(s.motion));
  }
}

// The reaching character: a hand's target on a body (any grasp frame, NaN
// included), a tick with physics, a grasp, a release.
void Reach(FuzzReader& in, Case& c, PhysicsWorld& physics) {
  if (c.world == nullptr) {
    c.world = std::make_unique<World>();
    c.reacher = AddCharacter(*c.world, MakeDefaultCharacterSetup(), &c.collision);
  }
  World& world = *c.world;
  const Hand hand = in.Bool() ? Hand::kRight : Hand::kLeft;
  switch (in.Byte() % 5) {
    case 0: {
      HandTarget t;
      t.body = Pick(in, c);
      t.position_ws = Vec(in, -0.3, 0.3);
      t.has_orientation = in.Bool();
      const Eigen::Quaterniond q(in.Any(-1, 1), in.Any(-1, 1), in.Any(-1, 1), in.Any(-1, 1));
      t.orientation_ws = q.norm() > 1e-3 && in.Bool() ? q.normalized() : q;
      (void)SetReachTarget(world, c.reacher, hand, t);
      break;
    }
    case 1:
    case 2: {
      TickOptions options;
      options.dt = in.Any(0, 0.05);
      if (!std::isfinite(options.dt) || options.dt < 0) options.dt = 1.0 / 60.0;
      (void)TickWithPhysics(world, physics, options);
      break;
    }
    case 3: {
      const PhysicsBodyId id = Pick(in, c);
      const PhysicsBodyId before = HeldBody(world, c.reacher, hand);
      const GraspStatus s = Grasp(world, c.reacher, hand, physics, id);
      FUZZ_CHECK((s == GraspStatus::kOk) == (HeldBody(world, c.reacher, hand) == id && before != id),
                 "Grasp said %s", ToString(s));
      if (s != GraspStatus::kOk) {
        FUZZ_CHECK(HeldBody(world, c.reacher, hand) == before, "a refused grasp changed the hand");
      }
      break;
    }
    default: {
      const bool held = HeldBody(world, c.reacher, hand).valid();
      const GraspStatus s = ReleaseGrasp(world, c.reacher, hand, physics);
      FUZZ_CHECK((s == GraspStatus::kNotHeld) == !held, "ReleaseGrasp said %s", ToString(s));
      FUZZ_CHECK(!HeldBody(world, c.reacher, hand).valid(), "a released hand still holds");
      break;
    }
  }
  CheckReacher(c, physics);
}

void Operate(FuzzReader& in, Case& c, PhysicsWorld& physics) {
  const int op = in.Byte() % 12;
  FUZZ_TRACE("op %d\n", op);
  switch (op) {
    case 0:
    case 1: {
      if (c.live.size() >= static_cast<size_t>(kMaxLive)) break;
      const PhysicsBodyDesc d = Desc(in);
      const AddPhysicsBodyResult r = physics.AddBody(d);
      FUZZ_TRACE("AddBody(%s, shape %d, mass %g, %zu path keys) -> %s %u:%u\n", ToString(d.motion),
                 static_cast<int>(d.shape.kind), d.mass, d.path.size(), ToString(r.status), r.id.index,
                 r.id.generation);
      TracePose("at", d.pose_ws);
      FUZZ_TRACE("  half extents (%.17g %.17g %.17g) radius %.17g half length %.17g, %zu points\n",
                 d.shape.half_extents.x(), d.shape.half_extents.y(), d.shape.half_extents.z(), d.shape.radius,
                 d.shape.half_length, d.shape.points.size());
      FUZZ_TRACE("  velocity (%.17g %.17g %.17g) angular (%.17g %.17g %.17g)\n", d.linear_velocity_ws.x(),
                 d.linear_velocity_ws.y(), d.linear_velocity_ws.z(), d.angular_velocity_ws.x(),
                 d.angular_velocity_ws.y(), d.angular_velocity_ws.z());
      for (const PathKey& k : d.path) TracePose("path key", k.pose_ws);
      FUZZ_CHECK(r.status == CheckBodyDesc(d), "AddBody said %s, CheckBodyDesc %s", ToString(r.status),
                 ToString(CheckBodyDesc(d)));
      FUZZ_CHECK(r.ok() == r.id.valid(), "an id without a body, or a body without an id");
      if (r.ok()) c.live.push_back(r.id);
      break;
    }
    case 2: {
      const PhysicsBodyId id = Pick(in, c);
      const bool was = physics.Contains(id);
      FUZZ_CHECK((physics.RemoveBody(id) == PhysicsStatus::kOk) == was, "RemoveBody's status");
      if (was) Forget(c, id);
      break;
    }
    case 3:
    case 4: {
      const PhysicsBodyId id = Pick(in, c);
      const Eigen::Isometry3d pose = Pose(in);
      const bool target = op == 4;
      const PhysicsStatus s = target ? physics.SetKinematicTarget(id, pose) : physics.SetTransform(id, pose);
      FUZZ_TRACE("%s(%u:%u) -> %s\n", target ? "SetKinematicTarget" : "SetTransform", id.index, id.generation,
                 ToString(s));
      TracePose("to", pose);
      break;
    }
    case 5: {
      const PhysicsBodyId id = Pick(in, c);
      (void)physics.SetVelocity(id, Vec(in, -5, 5), Vec(in, -10, 10));
      break;
    }
    case 6: {
      const PhysicsBodyId id = Pick(in, c);
      const MotionType m = static_cast<MotionType>(in.Byte() % 3);
      (void)physics.SetMotionType(id, m, Vec(in, -5, 5), Vec(in, -10, 10));
      break;
    }
    case 7:
    case 8: Step(in, physics); break;
    case 9: {  // the character posed anywhere, then stepped into whatever is there
      c.bones[0] = Pose(in);
      (void)c.collision.SetBoneTransforms(c.character, c.bones);
      if (in.Bool()) (void)physics.TeleportCharacter(c.character);
      Step(in, physics);
      break;
    }
    case 10: {  // a body's obstacle removed by the game: the body goes with it
      if (c.live.empty()) break;
      const PhysicsBodyId id = c.live[in.Byte() % c.live.size()];
      FUZZ_CHECK(c.collision.RemoveObstacle(physics.Obstacle(id)) == CollisionStatus::kOk,
                 "a live body's obstacle is unknown");
      FUZZ_CHECK(!physics.Contains(id), "the body outlived its obstacle");
      Forget(c, id);
      break;
    }
    default: {
      if (in.Bool()) {
        Reach(in, c, physics);
        break;
      }
      // The character holds, or lets go of, a body's obstacle.
      if (c.live.empty()) break;
      const ObstacleId ob = physics.Obstacle(c.live[in.Byte() % c.live.size()]);
      if (in.Bool()) {
        (void)c.collision.AttachObstacle(c.character, ob, 1, Pose(in));
      } else {
        (void)c.collision.DetachObstacle(c.character, ob);
      }
      break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzReader in(data, size);
  Case c;
  // The floor and a ramp of two triangles: the environment.
  Eigen::Isometry3d floor = Eigen::Isometry3d::Identity();
  floor.translation().y() = -0.5;
  FUZZ_CHECK(c.collision.AddBox("floor", floor, Eigen::Vector3d(5, 0.5, 5)).ok(), "the floor");
  const std::vector<Eigen::Vector3d> ramp{{1, 0, 0}, {2, 0, 0}, {1, 0.5, 1}, {2, 0.5, 1}};
  const std::vector<int> triangles{0, 1, 2, 1, 3, 2};
  FUZZ_CHECK(c.collision.AddMesh("ramp", Eigen::Isometry3d::Identity(), ramp, triangles).ok(), "the ramp");
  AddCharacter(c);
  PhysicsSettings settings;
  settings.fixed_dt = 1.0 / in.Int(30, 480);
  settings.max_substeps = in.Int(1, 8);
  settings.sleeping = in.Bool();
  settings.max_character_contacts = in.Int(0, 4);
  PhysicsWorld physics(c.collision, settings);
  for (int op = 0; op < kMaxOps && !in.empty(); ++op) {
    Operate(in, c, physics);
    CheckBodies(c, physics);
  }
  return 0;
}
