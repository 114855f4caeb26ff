#include "reach/engine/physics_world.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "engine/allocation_counter.h"
#include "support/office_environment.h"
#include "support/physics_scene.h"
// White-box: the mass frames against closed forms and sampling.
#include "../../engine/src/physics_shapes.h"
#include "support/transforms.h"

namespace reach {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using testing::At;
using testing::Rot;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDt = 1.0 / 60.0;

PhysicsBodyDesc Box(const Vector3d& at, const Vector3d& half, double mass = 1) {
  PhysicsBodyDesc d;
  d.name = "box";
  d.shape.kind = BodyShapeKind::kBox;
  d.shape.half_extents = half;
  d.mass = mass;
  d.pose_ws = At(at);
  return d;
}

PhysicsBodyDesc Sphere(const Vector3d& at, double radius, double mass = 1) {
  PhysicsBodyDesc d;
  d.name = "ball";
  d.shape.kind = BodyShapeKind::kSphere;
  d.shape.radius = radius;
  d.mass = mass;
  d.pose_ws = At(at);
  return d;
}

// A floor: a static box whose top is y = 0.
PhysicsBodyDesc Floor() {
  PhysicsBodyDesc d = Box(Vector3d(0, -0.5, 0), Vector3d(5, 0.5, 5));
  d.name = "floor";
  d.motion = MotionType::kStatic;
  return d;
}

BodyState StateOf(const PhysicsWorld& physics, PhysicsBodyId id) {
  BodyState s;
  EXPECT_EQ(physics.GetState(id, &s), PhysicsStatus::kOk);
  return s;
}

void Simulate(PhysicsWorld& physics, double seconds) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i) {
    ASSERT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
  }
}

// The office: its 12k triangles are static colliders of the simulation.
struct OfficePhysics {
  testing::OfficeEnvironment env = testing::OfficeWithFloor();
  CollisionWorld collision;
  std::unique_ptr<PhysicsWorld> physics;
  explicit OfficePhysics(const PhysicsSettings& settings = {}) {
    testing::AddOfficeEnvironment(collision, env);
    physics = std::make_unique<PhysicsWorld>(collision, settings);
  }
};

// ---------------------------------------------------------------------------
// Bodies at rest

TEST(PhysicsWorld, BoxDroppedOnTheTableComesToRestOnItAndStays) {
  OfficePhysics o;
  const double top = o.env.table_top.max.y();
  const Vector3d half(0.05, 0.04, 0.06);
  const AddPhysicsBodyResult box = o.physics->AddBody(Box(Vector3d(0.55, top + 0.3, 0.9), half, 0.5));
  ASSERT_TRUE(box.ok()) << ToString(box.status);
  Simulate(*o.physics, 2.0);
  const BodyState rest = StateOf(*o.physics, box.id);
  EXPECT_NEAR(rest.pose_ws.translation().y() - half.y(), top, 1e-3);  // on it, not in it
  EXPECT_NEAR(rest.pose_ws.translation().x(), 0.55, 1e-3);
  EXPECT_NEAR(rest.pose_ws.translation().z(), 0.9, 1e-3);
  EXPECT_LT(rest.linear_velocity_ws.norm(), 1e-3);
  double drift = 0;
  for (int i = 0; i < 600; ++i) {
    ASSERT_EQ(o.physics->Step(kDt).status, PhysicsStatus::kOk);
    drift = std::max(drift, (StateOf(*o.physics, box.id).pose_ws.translation() -
                             rest.pose_ws.translation()).norm());
  }
  EXPECT_LT(drift, 1e-3);
  EXPECT_TRUE(StateOf(*o.physics, box.id).sleeping);
  // The collision world has it where the simulation does.
  Isometry3d seen;
  ASSERT_EQ(o.collision.GetObstacleTransform(box.obstacle, &seen), CollisionStatus::kOk);
  EXPECT_TRUE(seen.isApprox(StateOf(*o.physics, box.id).pose_ws, 1e-12));
}

// Boxes, wedges (hulls) and spheres dropped at random: each comes to rest on
// the table top, its lowest point on the surface.
TEST(PhysicsWorld, RandomBodiesDroppedOnTheTableRestOnIt) {
  const uint64_t seed = 0x7461626c65ull;
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937_64 rng(seed);
  OfficePhysics o;
  const double top = o.env.table_top.max.y();
  const std::vector<testing::DropRegion> regions = testing::OfficeTableRegions();
  std::vector<PhysicsBodyId> ids;
  std::vector<PhysicsBodyDesc> descs;
  for (int i = 0; i < 12; ++i) {
    PhysicsBodyDesc d = testing::RandomBody(rng, regions[static_cast<size_t>(i % 3)]);
    if (d.shape.kind == BodyShapeKind::kCapsule) d.shape.kind = BodyShapeKind::kSphere;  // no rolling off
    if (d.shape.kind == BodyShapeKind::kSphere) d.pose_ws.linear().setIdentity();
    // Far enough apart not to land on each other.
    d.pose_ws.translation().y() = top + 0.1 + 0.15 * i;
    const AddPhysicsBodyResult r = o.physics->AddBody(d);
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    ids.push_back(r.id);
    descs.push_back(d);
  }
  Simulate(*o.physics, 4.0);
  for (size_t i = 0; i < ids.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "body " << i << " " << ToString(descs[i].shape.kind));
    const BodyState s = StateOf(*o.physics, ids[i]);
    EXPECT_LT(s.linear_velocity_ws.norm(), 5e-3);
    // The lowest point of the body now (spheres: centre - radius; others:
    // the lowest corner of their points or box).
    double lowest = s.pose_ws.translation().y() - descs[i].shape.radius;
    if (descs[i].shape.kind == BodyShapeKind::kBox) {
      lowest = 1e300;
      const Vector3d& h = descs[i].shape.half_extents;
      for (int c = 0; c < 8; ++c) {
        const Vector3d corner((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(), (c & 4) ? h.z() : -h.z());
        lowest = std::min(lowest, (s.pose_ws * corner).y());
      }
    } else if (descs[i].shape.kind == BodyShapeKind::kHull) {
      lowest = 1e300;
      for (const Vector3d& p : descs[i].shape.points) lowest = std::min(lowest, (s.pose_ws * p).y());
    }
    EXPECT_NEAR(lowest, top, 2e-3);
  }
}

// ---------------------------------------------------------------------------
// Ids and bad input

TEST(PhysicsWorld, StaleAndRemovedIdsGiveAStatus) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  const AddPhysicsBodyResult a = physics.AddBody(Box(Vector3d(0, 1, 0), Vector3d(0.1, 0.1, 0.1)));
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(physics.Contains(a.id));
  EXPECT_EQ(physics.BodyCount(), 1);
  EXPECT_EQ(collision.ObstacleCount(), 1);
  EXPECT_EQ(physics.FindBody(a.obstacle), a.id);
  ASSERT_EQ(physics.RemoveBody(a.id), PhysicsStatus::kOk);
  EXPECT_EQ(collision.ObstacleCount(), 0);  // its obstacle went with it
  BodyState s;
  const Isometry3d pose = At(Vector3d(0, 2, 0));
  for (const PhysicsBodyId id : {a.id, PhysicsBodyId{}, PhysicsBodyId{7, 1}}) {
    EXPECT_EQ(physics.RemoveBody(id), PhysicsStatus::kStaleId);
    EXPECT_EQ(physics.GetState(id, &s), PhysicsStatus::kStaleId);
    EXPECT_EQ(physics.SetTransform(id, pose), PhysicsStatus::kStaleId);
    EXPECT_EQ(physics.SetKinematicTarget(id, pose), PhysicsStatus::kStaleId);
    EXPECT_EQ(physics.SetVelocity(id, Vector3d::Zero(), Vector3d::Zero()), PhysicsStatus::kStaleId);
    EXPECT_EQ(physics.SetMotionType(id, MotionType::kKinematic), PhysicsStatus::kStaleId);
    EXPECT_FALSE(physics.Contains(id));
    EXPECT_FALSE(physics.Obstacle(id).valid());
    EXPECT_EQ(physics.Name(id), "");
    EXPECT_EQ(physics.mass(id), 0);
  }
  // The slot is reused with a new generation: the old id stays stale.
  const AddPhysicsBodyResult b = physics.AddBody(Sphere(Vector3d(0, 1, 0), 0.1));
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b.id.index, a.id.index);
  EXPECT_NE(b.id.generation, a.id.generation);
  EXPECT_EQ(physics.GetState(a.id, &s), PhysicsStatus::kStaleId);
  EXPECT_EQ(physics.GetState(b.id, &s), PhysicsStatus::kOk);
  // A body whose obstacle the game removes from the collision world goes too.
  ASSERT_EQ(collision.RemoveObstacle(b.obstacle), CollisionStatus::kOk);
  EXPECT_FALSE(physics.Contains(b.id));
  EXPECT_EQ(physics.BodyCount(), 0);
  EXPECT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
}

TEST(PhysicsWorld, BadBodiesAreRefusedWithAReasonAndAddNothing) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  const PhysicsBodyDesc good = Box(Vector3d(0, 1, 0), Vector3d(0.1, 0.1, 0.1));
  struct Case {
    const char* what;
    PhysicsBodyDesc desc;
    PhysicsStatus expected;
  };
  std::vector<Case> cases;
  auto with = [&](const char* what, PhysicsStatus expected, auto&& change) {
    PhysicsBodyDesc d = good;
    change(d);
    cases.push_back({what, d, expected});
  };
  using S = PhysicsStatus;
  with("NaN mass", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.mass = kNaN; });
  with("negative mass", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.mass = -1; });
  with("zero mass, dynamic", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.mass = 0; });
  with("negative mass, static", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.motion = MotionType::kStatic;
    d.mass = -1;
  });
  with("zero-size box", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.shape.half_extents.y() = 0; });
  with("NaN box", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.shape.half_extents.x() = kNaN; });
  with("zero-radius sphere", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kSphere;
    d.shape.radius = 0;
  });
  // Below kMinPhysicsSize a shape has next to no inertia: a capsule of radius
  // 1e-237 stepped to a NaN pose.
  with("capsule thinner than a millimetre", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kCapsule;
    d.shape.radius = 4.6250650404031828e-237;
    d.shape.half_length = 1.7940519563547487e-226;
  });
  with("box thinner than a millimetre", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.shape.half_extents.z() = 0.5 * kMinPhysicsSize;
  });
  with("sphere smaller than a millimetre", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kSphere;
    d.shape.radius = 1e-300;
  });
  with("hull flatter than a millimetre", S::kDegenerateShape, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kHull;
    d.shape.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1e-4}};
  });
  with("hull of a micrometre", S::kDegenerateShape, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kHull;
    d.shape.points = {{0, 0, 0}, {1e-6, 0, 0}, {0, 1e-6, 0}, {0, 0, 1e-6}};
  });
  with("negative capsule length", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kCapsule;
    d.shape.radius = 0.1;
    d.shape.half_length = -0.1;
  });
  with("flat hull", S::kDegenerateShape, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kHull;
    d.shape.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  });
  with("hull of three points", S::kDegenerateShape, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kHull;
    d.shape.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  });
  with("NaN hull point", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kHull;
    d.shape.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, kNaN}};
  });
  with("dynamic mesh", S::kWrongMotion, [](PhysicsBodyDesc& d) {
    d.shape.kind = BodyShapeKind::kMesh;
    d.shape.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    d.shape.indices = {0, 1, 2};
  });
  with("static mesh without triangles", S::kDegenerateShape, [](PhysicsBodyDesc& d) {
    d.motion = MotionType::kStatic;
    d.shape.kind = BodyShapeKind::kMesh;
    d.shape.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    d.shape.indices = {0, 1, 2};
  });
  with("NaN position", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.pose_ws.translation().z() = kNaN; });
  with("scaled rotation", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.pose_ws.linear() *= 1.1; });
  with("NaN velocity", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.linear_velocity_ws.x() = kNaN; });
  with("infinite spin", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.angular_velocity_ws.y() = std::numeric_limits<double>::infinity();
  });
  with("negative friction", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.material.friction = -0.1; });
  with("restitution above 1", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.material.restitution = 1.5; });
  with("damping above 1", S::kInvalidInput, [](PhysicsBodyDesc& d) { d.material.linear_damping = 2; });
  with("path on a dynamic body", S::kWrongMotion, [](PhysicsBodyDesc& d) {
    d.path = {{0, Isometry3d::Identity()}, {1, Isometry3d::Identity()}};
  });
  with("path of one key", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.motion = MotionType::kKinematic;
    d.path = {{0, Isometry3d::Identity()}};
  });
  with("path going back in time", S::kInvalidInput, [](PhysicsBodyDesc& d) {
    d.motion = MotionType::kKinematic;
    d.path = {{1, Isometry3d::Identity()}, {0.5, Isometry3d::Identity()}};
  });
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const AddPhysicsBodyResult r = physics.AddBody(c.desc);
    EXPECT_EQ(r.status, c.expected) << ToString(r.status);
    EXPECT_FALSE(r.id.valid());
  }
  EXPECT_EQ(physics.BodyCount(), 0);
  EXPECT_EQ(collision.ObstacleCount(), 0);
  EXPECT_TRUE(physics.AddBody(good).ok());
}

TEST(PhysicsWorld, MovesAndSwitchesGiveAStatusForBadInput) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  const PhysicsBodyId floor = physics.AddBody(Floor()).id;
  const PhysicsBodyId box = physics.AddBody(Box(Vector3d(0, 1, 0), Vector3d(0.1, 0.1, 0.1))).id;
  PhysicsBodyDesc massless = Box(Vector3d(1, 1, 0), Vector3d(0.1, 0.1, 0.1), 0);
  massless.motion = MotionType::kKinematic;
  const PhysicsBodyId kinematic = physics.AddBody(massless).id;
  ASSERT_TRUE(physics.Contains(floor) && physics.Contains(box) && physics.Contains(kinematic));
  Isometry3d nan_pose = At(Vector3d(0, kNaN, 0));
  const Vector3d nan_v(kNaN, 0, 0);
  EXPECT_EQ(physics.SetTransform(floor, At(Vector3d::Zero())), PhysicsStatus::kWrongMotion);
  EXPECT_EQ(physics.SetTransform(box, nan_pose), PhysicsStatus::kInvalidInput);
  EXPECT_EQ(physics.SetKinematicTarget(box, At(Vector3d::Zero())), PhysicsStatus::kWrongMotion);
  EXPECT_EQ(physics.SetKinematicTarget(kinematic, nan_pose), PhysicsStatus::kInvalidInput);
  EXPECT_EQ(physics.SetVelocity(kinematic, Vector3d::Zero(), Vector3d::Zero()), PhysicsStatus::kWrongMotion);
  EXPECT_EQ(physics.SetVelocity(box, nan_v, Vector3d::Zero()), PhysicsStatus::kInvalidInput);
  EXPECT_EQ(physics.SetMotionType(floor, MotionType::kDynamic), PhysicsStatus::kWrongMotion);
  EXPECT_EQ(physics.SetMotionType(box, MotionType::kStatic), PhysicsStatus::kWrongMotion);
  EXPECT_EQ(physics.SetMotionType(box, MotionType::kKinematic, nan_v), PhysicsStatus::kInvalidInput);
  EXPECT_EQ(physics.SetMotionType(kinematic, MotionType::kDynamic), PhysicsStatus::kInvalidInput);
  EXPECT_EQ(physics.TeleportCharacter(CharacterBodyId{3}), PhysicsStatus::kStaleId);
  const double remainder = physics.Step(0.001).remainder;
  const StepResult bad = physics.Step(kNaN);
  EXPECT_EQ(bad.status, PhysicsStatus::kInvalidInput);
  EXPECT_EQ(bad.substeps, 0);
  EXPECT_EQ(bad.remainder, remainder);
  EXPECT_EQ(physics.Step(-1).status, PhysicsStatus::kInvalidInput);
  // Nothing moved.
  EXPECT_TRUE(StateOf(physics, box).pose_ws.isApprox(At(Vector3d(0, 1, 0)), 0));
  EXPECT_TRUE(StateOf(physics, kinematic).pose_ws.isApprox(At(Vector3d(1, 1, 0)), 0));
}

// A rotation within the rigid tolerance (1e-6) but off by more than rounding
// is taken and made exact: every body reads back a rotation. Seen: a
// capsule added with diag(1, 1 - 3.6e-7, 1 - 3.6e-7) read back so.
TEST(PhysicsWorld, RotationsWithinTheToleranceReadBackExact) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> noise(-2e-7, 2e-7);  // within the tolerance
  auto off = [&](const Eigen::Matrix3d& r) {
    Isometry3d t = Isometry3d::Identity();
    t.translation() = Vector3d(0, 1, 0);
    t.linear() = r;
    for (int i = 0; i < 9; ++i) t.linear().data()[i] += noise(rng);
    return t;
  };
  auto exact = [](const Isometry3d& t) {
    const Eigen::Matrix3d r = t.linear();
    return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12 &&
           std::abs(r.determinant() - 1) < 1e-12;
  };
  Isometry3d seen = Isometry3d::Identity();
  seen.translation() = Vector3d(0, -2.6, 0);
  seen.linear() = Eigen::Vector3d(1, -0.99999964423479226, -0.99999964423479226).asDiagonal();
  PhysicsBodyDesc capsule = Box(Vector3d::Zero(), Vector3d(0.1, 0.1, 0.1));
  capsule.shape.kind = BodyShapeKind::kCapsule;
  capsule.shape.radius = 0.1;
  capsule.shape.half_length = 0.2;
  capsule.pose_ws = seen;
  const PhysicsBodyId seen_id = physics.AddBody(capsule).id;
  ASSERT_TRUE(seen_id.valid());
  EXPECT_TRUE(exact(StateOf(physics, seen_id).pose_ws));
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix3d r = Rot(3.0 * k / 20, Vector3d(1, k, 2));
    PhysicsBodyDesc d = Box(Vector3d::Zero(), Vector3d(0.1, 0.1, 0.1));
    d.pose_ws = off(r);
    const PhysicsBodyId dynamic = physics.AddBody(d).id;
    ASSERT_TRUE(dynamic.valid()) << k;
    EXPECT_TRUE(exact(StateOf(physics, dynamic).pose_ws)) << k;
    EXPECT_TRUE(StateOf(physics, dynamic).pose_ws.isApprox(d.pose_ws, 1e-5)) << k;
    ASSERT_EQ(physics.SetTransform(dynamic, off(r)), PhysicsStatus::kOk);
    EXPECT_TRUE(exact(StateOf(physics, dynamic).pose_ws)) << k;
    d.motion = MotionType::kKinematic;
    d.path = {{0, off(r)}, {1, off(r.transpose())}};
    const PhysicsBodyId on_path = physics.AddBody(d).id;
    d.path.clear();
    const PhysicsBodyId targeted = physics.AddBody(d).id;
    ASSERT_EQ(physics.SetKinematicTarget(targeted, off(r)), PhysicsStatus::kOk);
    EXPECT_TRUE(exact(StateOf(physics, on_path).pose_ws)) << k;
    Simulate(physics, 2);
    EXPECT_TRUE(exact(StateOf(physics, on_path).pose_ws)) << k;
    EXPECT_TRUE(exact(StateOf(physics, targeted).pose_ws)) << k;
    for (const PhysicsBodyId id : {dynamic, on_path, targeted}) {
      ASSERT_EQ(physics.RemoveBody(id), PhysicsStatus::kOk);
    }
  }
}

// ---------------------------------------------------------------------------
// Stepping

TEST(PhysicsWorld, StepsInWholeSubstepsAndCarriesTheRemainder) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  const double h = physics.settings().fixed_dt;
  // 60 Hz on a 240 Hz simulation: four substeps a tick, nothing left over.
  for (int i = 0; i < 1000; ++i) {
    const StepResult r = physics.Step(kDt);
    ASSERT_EQ(r.substeps, 4) << "tick " << i;
    ASSERT_LT(r.remainder, 1e-12);
  }
  EXPECT_NEAR(physics.time(), 1000 * kDt, 1e-9);
  // 100 Hz: 2.4 substeps a tick, the remainder carried, no time lost.
  double given = physics.time();
  int total = 0;
  for (int i = 0; i < 500; ++i) {
    const StepResult r = physics.Step(0.01);
    ASSERT_TRUE(r.substeps == 2 || r.substeps == 3) << r.substeps;
    ASSERT_GE(r.remainder, 0);
    ASSERT_LT(r.remainder, h);
    EXPECT_EQ(r.dropped, 0);
    total += r.substeps;
    given += 0.01;
    ASSERT_NEAR(physics.time() + r.remainder, given, 1e-9);
  }
  EXPECT_EQ(total, 1200);
  // A long hitch runs max_substeps and drops the rest: no spiral.
  const StepResult hitch = physics.Step(1.0);
  EXPECT_EQ(hitch.substeps, physics.settings().max_substeps);
  EXPECT_LT(hitch.remainder, h);
  EXPECT_NEAR(hitch.dropped + hitch.substeps * h + hitch.remainder, 1.0 + 0.0, 0.01);
  EXPECT_EQ(physics.Step(0).substeps, 0);
}

TEST(PhysicsWorld, DynamicBodyFallsAsGravityHasIt) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  PhysicsBodyDesc d = Sphere(Vector3d(0, 10, 0), 0.1);
  d.linear_velocity_ws = Vector3d(1, 0, 0);
  const PhysicsBodyId ball = physics.AddBody(d).id;
  Simulate(physics, 1.0);
  const BodyState s = StateOf(physics, ball);
  // Semi-implicit Euler: y = y0 - g t^2 / 2 - g h t / 2, within a step's worth.
  EXPECT_NEAR(s.pose_ws.translation().x(), 1.0, 1e-9);
  EXPECT_NEAR(s.pose_ws.translation().y(), 10 - 0.5 * 9.81, 9.81 * physics.settings().fixed_dt);
  EXPECT_NEAR(s.linear_velocity_ws.y(), -9.81, 1e-9);
}

// ---------------------------------------------------------------------------
// Kinematic bodies

TEST(PhysicsWorld, KinematicTargetMovesAtTheDerivedVelocityAndPushes) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  (void)physics.AddBody(Floor());
  PhysicsBodyDesc pusher = Box(Vector3d(-0.5, 0.1, 0), Vector3d(0.1, 0.1, 0.3));
  pusher.motion = MotionType::kKinematic;
  const PhysicsBodyId k = physics.AddBody(pusher).id;
  const PhysicsBodyId crate = physics.AddBody(Box(Vector3d(0, 0.05, 0), Vector3d(0.05, 0.05, 0.05), 0.5)).id;
  Simulate(physics, 0.5);  // the crate settles
  const double crate_x = StateOf(physics, crate).pose_ws.translation().x();
  // 1 m/s along x for a second.
  for (int i = 1; i <= 60; ++i) {
    ASSERT_EQ(physics.SetKinematicTarget(k, At(Vector3d(-0.5 + i * kDt, 0.1, 0))), PhysicsStatus::kOk);
    ASSERT_EQ(physics.Step(kDt).substeps, 4);
    const BodyState s = StateOf(physics, k);
    ASSERT_NEAR(s.pose_ws.translation().x(), -0.5 + i * kDt, 1e-12);
    EXPECT_NEAR(s.linear_velocity_ws.x(), 1.0, 1e-9);
    EXPECT_NEAR(s.linear_velocity_ws.tail<2>().norm(), 0, 1e-9);
  }
  // The crate was in the way: pushed ahead of the pusher's face.
  const BodyState c = StateOf(physics, crate);
  EXPECT_GT(c.pose_ws.translation().x(), crate_x + 0.3);
  EXPECT_GT(c.pose_ws.translation().x(), StateOf(physics, k).pose_ws.translation().x() + 0.1);
  // Unmoved, it stands still; a teleport pushes nothing and has no velocity.
  ASSERT_EQ(physics.Step(kDt).substeps, 4);
  EXPECT_NEAR(StateOf(physics, k).linear_velocity_ws.norm(), 0, 1e-12);
  ASSERT_EQ(physics.SetTransform(k, At(Vector3d(3, 0.1, 3))), PhysicsStatus::kOk);
  Isometry3d seen;
  ASSERT_EQ(collision.GetObstacleTransform(physics.Obstacle(k), &seen), CollisionStatus::kOk);
  EXPECT_TRUE(seen.isApprox(At(Vector3d(3, 0.1, 3)), 0));  // at once, for the queries
  ASSERT_EQ(physics.Step(kDt).substeps, 4);
  EXPECT_NEAR(StateOf(physics, k).linear_velocity_ws.norm(), 0, 1e-12);
}

TEST(PhysicsWorld, KinematicPathIsFollowedKeyToKey) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  PhysicsBodyDesc d = Box(Vector3d::Zero(), Vector3d(0.1, 0.1, 0.1));
  d.motion = MotionType::kKinematic;
  d.path = {{0, At(Vector3d(0, 1, 0))},
            {1, At(Vector3d(1, 1, 0), Rot(1.0, Vector3d::UnitY()))},
            {2, At(Vector3d(1, 1, 1))}};
  d.path_end = PathEnd::kLoop;
  const PhysicsBodyId id = physics.AddBody(d).id;
  ASSERT_TRUE(physics.Contains(id));
  EXPECT_TRUE(StateOf(physics, id).pose_ws.isApprox(d.path[0].pose_ws, 1e-15));
  for (int i = 0; i < 300; ++i) {
    ASSERT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
    const Isometry3d expected = EvaluatePath(d.path, d.path_end, physics.time());
    ASSERT_TRUE(StateOf(physics, id).pose_ws.isApprox(expected, 1e-12)) << "tick " << i;
  }
  // Half way along the first leg it moves at 1 m/s along x.
  const Isometry3d mid = EvaluatePath(d.path, PathEnd::kHold, 0.5);
  EXPECT_TRUE(mid.translation().isApprox(Vector3d(0.5, 1, 0), 1e-15));
  EXPECT_NEAR(Eigen::AngleAxisd(mid.linear()).angle(), 0.5, 1e-12);
  // Before the first key at the first; after the last, held or looped.
  EXPECT_TRUE(EvaluatePath(d.path, PathEnd::kHold, -1).isApprox(d.path[0].pose_ws, 0));
  EXPECT_TRUE(EvaluatePath(d.path, PathEnd::kHold, 7).isApprox(d.path[2].pose_ws, 0));
  EXPECT_TRUE(EvaluatePath(d.path, PathEnd::kLoop, 2.5).isApprox(
      EvaluatePath(d.path, PathEnd::kLoop, 0.5), 1e-12));
  // A target takes the body off its path.
  ASSERT_EQ(physics.SetKinematicTarget(id, At(Vector3d(5, 5, 5))), PhysicsStatus::kOk);
  Simulate(physics, 0.5);
  EXPECT_TRUE(StateOf(physics, id).pose_ws.isApprox(At(Vector3d(5, 5, 5)), 1e-12));
  EXPECT_EQ(CheckPath(d.path), nullptr);
  EXPECT_NE(CheckPath(std::span<const PathKey>(d.path.data(), 1)), nullptr);
}

// ---------------------------------------------------------------------------
// Switching: grasped (kinematic), released (dynamic)

TEST(PhysicsWorld, SwitchesBetweenDynamicAndKinematicWithAVelocity) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  (void)physics.AddBody(Floor());
  const PhysicsBodyId box = physics.AddBody(Box(Vector3d(0, 1, 0), Vector3d(0.05, 0.05, 0.05))).id;
  Simulate(physics, 0.2);
  ASSERT_LT(StateOf(physics, box).linear_velocity_ws.y(), -1.0);  // falling
  ASSERT_EQ(physics.SetMotionType(box, MotionType::kKinematic), PhysicsStatus::kOk);
  const Isometry3d held = StateOf(physics, box).pose_ws;
  Simulate(physics, 0.5);
  BodyState s = StateOf(physics, box);
  EXPECT_EQ(s.motion, MotionType::kKinematic);
  EXPECT_TRUE(s.pose_ws.isApprox(held, 0));  // no gravity while held
  EXPECT_NEAR(s.linear_velocity_ws.norm(), 0, 1e-12);
  // Carried along x at 0.5 m/s, then released with that velocity.
  for (int i = 1; i <= 30; ++i) {
    Isometry3d to = held;
    to.translation().x() += 0.5 * i * kDt;
    ASSERT_EQ(physics.SetKinematicTarget(box, to), PhysicsStatus::kOk);
    ASSERT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
  }
  EXPECT_NEAR(StateOf(physics, box).linear_velocity_ws.x(), 0.5, 1e-9);
  const Vector3d release(0.5, 0, 0);
  ASSERT_EQ(physics.SetMotionType(box, MotionType::kDynamic, release, Vector3d::Zero()),
            PhysicsStatus::kOk);
  s = StateOf(physics, box);
  EXPECT_EQ(s.motion, MotionType::kDynamic);
  EXPECT_TRUE(s.linear_velocity_ws.isApprox(release, 1e-12));
  const double x0 = s.pose_ws.translation().x();
  Simulate(physics, 2.0);
  s = StateOf(physics, box);
  EXPECT_NEAR(s.pose_ws.translation().y(), 0.05, 2e-3);  // fell to the floor
  EXPECT_GT(s.pose_ws.translation().x(), x0 + 0.1);      // carried on by its velocity
}

// ---------------------------------------------------------------------------
// The collision world

TEST(PhysicsWorld, CollisionWorldMeetsEveryBodyWhereItIs) {
  CollisionWorld collision;
  // A probe body of the collision world (a character's part).
  const std::vector<int> parents{-1};
  const std::vector<Isometry3d> rest{At(Vector3d(0, 0.3, 0))};
  BodyPartDesc part;
  part.name = "probe";
  part.bone = 0;
  part.radius = 0.05;
  const CharacterBodyId probe = collision.AddBody(parents, rest, std::span(&part, 1)).id;
  PhysicsWorld physics(collision);
  (void)physics.AddBody(Floor());
  const AddPhysicsBodyResult ball = physics.AddBody(Sphere(Vector3d(0, 2, 0), 0.1));
  std::array<Contact, 4> out;
  bool met = false;
  for (int i = 0; i < 90; ++i) {
    ASSERT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
    const BodyState s = StateOf(physics, ball.id);
    Isometry3d seen;
    ASSERT_EQ(collision.GetObstacleTransform(ball.obstacle, &seen), CollisionStatus::kOk);
    ASSERT_TRUE(seen.translation() == s.pose_ws.translation()) << "tick " << i;
    QueryOptions only_env;
    only_env.self = false;
    const CollisionReport r = collision.QueryBody(probe, out, only_env);
    bool ball_contact = false;
    for (int k = 0; k < r.contact_count; ++k) ball_contact |= out[static_cast<size_t>(k)].obstacle == ball.obstacle;
    // The probe (radius 0.05 at y 0.3) and the ball (radius 0.1) touch when
    // the ball's centre is within 0.15 of the probe's.
    ASSERT_EQ(ball_contact, (s.pose_ws.translation() - rest[0].translation()).norm() <= 0.15 + 1e-9);
    met |= ball_contact;
  }
  EXPECT_TRUE(met);  // it fell through the probe (characters' parts push; this probe came first)
}

// ---------------------------------------------------------------------------
// Mass frames

TEST(PhysicsMassFrame, BoxesHullsAndCapsulesHaveTheirClosedFormMoments) {
  using physics_detail::ComputeMassFrame;
  using physics_detail::MassFrame;
  BodyShape box;
  box.kind = BodyShapeKind::kBox;
  box.half_extents = Vector3d(0.1, 0.2, 0.3);
  MassFrame f;
  ASSERT_TRUE(ComputeMassFrame(box, {}, &f));
  const Vector3d expected = Vector3d(0.4 * 0.4 + 0.6 * 0.6, 0.2 * 0.2 + 0.6 * 0.6, 0.2 * 0.2 + 0.4 * 0.4) / 12;
  EXPECT_TRUE(f.moments.isApprox(expected, 1e-12));
  // The same box as a hull, off the origin and turned: its centroid, the
  // same moments on its axes.
  const uint64_t seed = 0x68756c6cull;
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Isometry3d placed = At(Vector3d(u(rng), u(rng), u(rng)), Rot(3 * u(rng), Vector3d(u(rng), u(rng), 1)));
    BodyShape hull;
    hull.kind = BodyShapeKind::kHull;
    for (int c = 0; c < 8; ++c) {
      hull.points.push_back(placed * Vector3d((c & 1) ? 0.1 : -0.1, (c & 2) ? 0.2 : -0.2, (c & 4) ? 0.3 : -0.3));
    }
    ASSERT_TRUE(ComputeMassFrame(hull, hull.points, &f));
    EXPECT_TRUE(f.com_in_body.translation().isApprox(placed.translation(), 1e-12));
    Vector3d sorted = f.moments;
    std::sort(sorted.data(), sorted.data() + 3);
    Vector3d want = expected;
    std::sort(want.data(), want.data() + 3);
    EXPECT_TRUE(sorted.isApprox(want, 1e-9)) << sorted.transpose();
    EXPECT_NEAR(f.com_in_body.linear().determinant(), 1, 1e-12);
  }
  // A capsule against sampling its volume (r 0.1, half length 0.2).
  BodyShape capsule;
  capsule.kind = BodyShapeKind::kCapsule;
  capsule.radius = 0.1;
  capsule.half_length = 0.2;
  ASSERT_TRUE(ComputeMassFrame(capsule, {}, &f));
  double ixx = 0, izz = 0;
  int inside = 0;
  for (int i = 0; i < 400000; ++i) {
    const Vector3d p(0.1 * u(rng), 0.1 * u(rng), 0.3 * u(rng));
    const double z = std::clamp(p.z(), -0.2, 0.2);
    if ((p - Vector3d(0, 0, z)).norm() > 0.1) continue;
    ++inside;
    ixx += p.y() * p.y() + p.z() * p.z();
    izz += p.x() * p.x() + p.y() * p.y();
  }
  EXPECT_NEAR(f.moments.x(), ixx / inside, 0.01 * f.moments.x());
  EXPECT_NEAR(f.moments.z(), izz / inside, 0.01 * f.moments.z());
  BodyShape flat;
  flat.kind = BodyShapeKind::kHull;
  flat.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_FALSE(ComputeMassFrame(flat, flat.points, &f));
}

// The triangles a hull is drawn with: wound outward, enclosing the hull's
// volume, on the points the collision world keeps.
TEST(PhysicsMassFrame, HullMeshIsTheHullWoundOutward) {
  std::vector<Vector3d> box;
  for (int c = 0; c < 8; ++c) box.emplace_back((c & 1) ? 0.1 : -0.1, (c & 2) ? 0.2 : -0.2, (c & 4) ? 0.3 : -0.3);
  box.emplace_back(0, 0, 0);  // inside: not a vertex
  std::vector<Vector3d> vertices;
  std::vector<int> indices;
  ASSERT_TRUE(HullMesh(box, &vertices, &indices));
  EXPECT_EQ(vertices.size(), 8u);
  ASSERT_EQ(indices.size() % 3, 0u);
  double volume = 0;
  for (size_t t = 0; t < indices.size(); t += 3) {
    const Vector3d& a = vertices[static_cast<size_t>(indices[t])];
    const Vector3d& b = vertices[static_cast<size_t>(indices[t + 1])];
    const Vector3d& c = vertices[static_cast<size_t>(indices[t + 2])];
    const Vector3d n = (b - a).cross(c - a);
    EXPECT_GT(n.dot((a + b + c) / 3), 0);  // outward from the centre
    volume += a.dot(b.cross(c)) / 6;
  }
  EXPECT_NEAR(volume, 0.2 * 0.4 * 0.6, 1e-12);
  const std::vector<Vector3d> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_FALSE(HullMesh(flat, &vertices, &indices));
  EXPECT_TRUE(indices.empty());
}

// A wedge dropped flat on its wide face stays on it: it turns about its
// centroid, not its points' origin.
TEST(PhysicsWorld, HullsRestOnTheirFaces) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  (void)physics.AddBody(Floor());
  PhysicsBodyDesc wedge;
  wedge.name = "wedge";
  wedge.shape.kind = BodyShapeKind::kHull;
  // The points' origin far from the wedge.
  for (const Vector3d& p : std::vector<Vector3d>{{0, 0, 0}, {0.4, 0, 0}, {0, 0, 0.2}, {0.4, 0, 0.2},
                                                 {0, 0.1, 0}, {0, 0.1, 0.2}}) {
    wedge.shape.points.push_back(p + Vector3d(1, 0, 1));
  }
  wedge.pose_ws = At(Vector3d(-1, 0.05, -1));
  const PhysicsBodyId id = physics.AddBody(wedge).id;
  ASSERT_TRUE(physics.Contains(id));
  Simulate(physics, 2.0);
  const BodyState s = StateOf(physics, id);
  EXPECT_GT(s.pose_ws.linear().col(1).y(), std::cos(0.02));  // still on its base
  EXPECT_NEAR(s.pose_ws.translation().y(), 0.0, 2e-3);
  EXPECT_LT(s.linear_velocity_ws.norm(), 1e-3);
}

// ---------------------------------------------------------------------------
// Characters

// A one-bone character whose capsule sweeps through a box: the box is
// pushed, and the contact names the part, the body and an impulse.
TEST(PhysicsWorld, CharacterPartsPushBodiesAndReportTheirContacts) {
  CollisionWorld collision;
  const std::vector<int> parents{-1};
  const std::vector<Isometry3d> rest{At(Vector3d(-0.6, 0.1, 0))};
  BodyPartDesc arm;
  arm.name = "arm";
  arm.bone = 0;
  arm.a = Vector3d(0, 0, -0.2);
  arm.b = Vector3d(0, 0, 0.2);
  arm.radius = 0.05;
  const CharacterBodyId character = collision.AddBody(parents, rest, std::span(&arm, 1)).id;
  PhysicsSettings settings;
  settings.max_character_contacts = 4;
  PhysicsWorld physics(collision, settings);
  (void)physics.AddBody(Floor());
  const PhysicsBodyId crate = physics.AddBody(Box(Vector3d(0, 0.05, 0), Vector3d(0.05, 0.05, 0.05), 0.5)).id;
  Simulate(physics, 0.5);
  const double x0 = StateOf(physics, crate).pose_ws.translation().x();
  double impulse = 0;
  for (int i = 1; i <= 60; ++i) {
    const std::array<Isometry3d, 1> bone{At(Vector3d(-0.6 + i * kDt, 0.1, 0))};
    ASSERT_EQ(collision.SetBoneTransforms(character, bone), CollisionStatus::kOk);
    ASSERT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
    for (const CharacterContact& c : physics.CharacterContacts()) {
      EXPECT_EQ(c.character, character);
      EXPECT_EQ(c.part, 0);
      EXPECT_EQ(c.body, crate);
      EXPECT_GE(c.impulse, 0);
      EXPECT_GT(c.normal_ws.x(), 0.5);  // from the arm toward the crate
      impulse += c.impulse;
    }
  }
  EXPECT_GT(StateOf(physics, crate).pose_ws.translation().x(), x0 + 0.3);
  EXPECT_GT(impulse, 0.2);  // about the crate's momentum, 0.5 kg at 1 m/s, and friction's
  EXPECT_EQ(physics.dropped_character_contacts(), 0);
  // A teleported character pushes nothing on the way.
  ASSERT_EQ(physics.TeleportCharacter(character), PhysicsStatus::kOk);
  const std::array<Isometry3d, 1> away{At(Vector3d(3, 0.1, 3))};
  ASSERT_EQ(collision.SetBoneTransforms(character, away), CollisionStatus::kOk);
  ASSERT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
  EXPECT_TRUE(physics.CharacterContacts().empty());
  // A character removed from the collision world leaves the simulation.
  ASSERT_EQ(collision.RemoveBody(character), CollisionStatus::kOk);
  EXPECT_EQ(physics.TeleportCharacter(character), PhysicsStatus::kStaleId);
  EXPECT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
}

// A kinematic object (a character's part, a kinematic body) wakes a
// sleeping body by touching it while it moves: not by standing beside it or
// passing it a centimetre away (Bullet's island pass wakes whatever shares
// a manifold with an awake kinematic object), nor by touching it standing
// still.
TEST(PhysicsWorld, KinematicObjectsWakeOnlyTheBodiesTheyTouchMoving) {
  for (const bool part : {true, false}) {
    SCOPED_TRACE(part ? "a character's part" : "a kinematic body");
    CollisionWorld collision;
    // A 10 cm cube of a part or a body, its face 1 cm from the crate's.
    const double h = 0.05;
    auto at = [](double x, double z) { return At(Vector3d(x, 0.06, z)); };
    BodyPartDesc cube;
    cube.name = "cube";
    cube.bone = 0;
    cube.shape = PartShape::kHull;
    for (int c = 0; c < 8; ++c) cube.hull_points.emplace_back(c & 1 ? h : -h, c & 2 ? h : -h, c & 4 ? h : -h);
    const std::vector<int> parents{-1};
    const std::vector<Isometry3d> rest{at(-0.11, 0)};
    const CharacterBodyId character =
        part ? collision.AddBody(parents, rest, std::span(&cube, 1)).id : CharacterBodyId{};
    PhysicsWorld physics(collision);
    (void)physics.AddBody(Floor());
    PhysicsBodyDesc pusher = Box(Vector3d(-0.11, 0.06, 0), Vector3d::Constant(h));
    pusher.motion = MotionType::kKinematic;
    const PhysicsBodyId k = part ? PhysicsBodyId{} : physics.AddBody(pusher).id;
    auto move = [&](const Isometry3d& to) {
      if (part) {
        const std::array<Isometry3d, 1> bone{to};
        ASSERT_EQ(collision.SetBoneTransforms(character, bone), CollisionStatus::kOk);
      } else {
        ASSERT_EQ(physics.SetKinematicTarget(k, to), PhysicsStatus::kOk);
      }
      ASSERT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
    };
    const PhysicsBodyId crate = physics.AddBody(Box(Vector3d(0, 0.05, 0), Vector3d::Constant(h), 0.5)).id;
    Simulate(physics, 4.0);
    ASSERT_TRUE(StateOf(physics, crate).sleeping) << "beside a kinematic object that stands still";
    // Along the crate's side, 1 cm from it, and back: it sleeps on.
    for (int i = 1; i <= 60; ++i) {
      move(at(-0.11, 0.2 * std::sin(0.1 * i)));
      ASSERT_TRUE(StateOf(physics, crate).sleeping) << "tick " << i;
    }
    // Into it at 1 m/s for 0.3 s: woken and pushed.
    const double x0 = StateOf(physics, crate).pose_ws.translation().x();
    move(at(-0.11, 0));
    for (int i = 1; i <= 18; ++i) move(at(-0.11 + i * kDt, 0));
    EXPECT_FALSE(StateOf(physics, crate).sleeping);
    EXPECT_GT(StateOf(physics, crate).pose_ws.translation().x(), x0 + 0.15);
    // The pusher stops against it: the crate comes to rest and sleeps again.
    Simulate(physics, 4.0);
    EXPECT_TRUE(StateOf(physics, crate).sleeping);
  }
}

// A body falling asleep and woken again, in the broadphase's trees, with
// the warm-up's cycle again: no allocation.
TEST(PhysicsWorld, BodiesSleepingAndWakingAllocateNothing) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  (void)physics.AddBody(Floor());
  PhysicsBodyDesc pusher = Box(Vector3d(-0.3, 0.06, 0), Vector3d::Constant(0.05));
  pusher.motion = MotionType::kKinematic;
  const PhysicsBodyId k = physics.AddBody(pusher).id;
  const PhysicsBodyId crate = physics.AddBody(Box(Vector3d(0, 0.05, 0), Vector3d::Constant(0.05), 0.5)).id;
  // A cycle of 4 s: a push of 0.1 m at 0.5 m/s there and back, then 3.6 s at rest.
  int slept = 0, woke = 0;
  auto cycle = [&] {
    const double x = StateOf(physics, crate).pose_ws.translation().x() - 0.16;
    for (int i = 0; i < 240; ++i) {
      const double s = i < 12 ? i / 12.0 : i < 24 ? (24 - i) / 12.0 : 0;
      ASSERT_EQ(physics.SetKinematicTarget(k, At(Vector3d(x + 0.1 * s, 0.06, 0))), PhysicsStatus::kOk);
      ASSERT_EQ(physics.Step(kDt).status, PhysicsStatus::kOk);
      if (i == 24) woke += !StateOf(physics, crate).sleeping;
    }
    slept += StateOf(physics, crate).sleeping;
  };
  for (int c = 0; c < 2; ++c) cycle();
  const long before = test::AllocationCount();
  for (int c = 0; c < 2; ++c) cycle();
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_EQ(woke, 4);  // each push woke it,
  EXPECT_EQ(slept, 4);  // and it fell asleep again
}

TEST(PhysicsWorld, EnvironmentChangesReachTheSimulation) {
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  // Added after the physics world: still a collider.
  const ObstacleId shelf = collision.AddBox("shelf", At(Vector3d(0, 0.5, 0)), Vector3d(0.5, 0.02, 0.5)).id;
  const PhysicsBodyId box = physics.AddBody(Box(Vector3d(0, 0.8, 0), Vector3d(0.05, 0.05, 0.05))).id;
  Simulate(physics, 4.0);
  ASSERT_TRUE(StateOf(physics, box).sleeping);  // the moves below wake it
  EXPECT_NEAR(StateOf(physics, box).pose_ws.translation().y(), 0.57, 2e-3);
  // Moved in the collision world: moved in the simulation.
  ASSERT_EQ(collision.SetObstacleTransform(shelf, At(Vector3d(0, 0.3, 0))), CollisionStatus::kOk);
  Simulate(physics, 1.0);
  EXPECT_NEAR(StateOf(physics, box).pose_ws.translation().y(), 0.37, 2e-3);
  // Removed: the box falls.
  ASSERT_EQ(collision.RemoveObstacle(shelf), CollisionStatus::kOk);
  Simulate(physics, 0.5);
  EXPECT_LT(StateOf(physics, box).pose_ws.translation().y(), 0.0);
  // A body's obstacle moved by the game in the collision world moves the body.
  ASSERT_EQ(collision.SetObstacleTransform(physics.Obstacle(box), At(Vector3d(2, 2, 2))), CollisionStatus::kOk);
  EXPECT_TRUE(StateOf(physics, box).pose_ws.isApprox(At(Vector3d(2, 2, 2)), 1e-12));
}

TEST(PhysicsWorld, DestroyedPhysicsWorldLeavesTheCollisionWorldAsItWas) {
  CollisionWorld collision;
  (void)collision.AddBox("table", At(Vector3d(0, 0.5, 0)), Vector3d(0.5, 0.02, 0.5));
  {
    PhysicsWorld physics(collision);
    (void)physics.AddBody(Box(Vector3d(0, 0.8, 0), Vector3d(0.05, 0.05, 0.05)));
    EXPECT_EQ(collision.ObstacleCount(), 2);
  }
  EXPECT_EQ(collision.ObstacleCount(), 1);
  PhysicsWorld again(collision);  // a new one can take its place
  EXPECT_EQ(again.BodyCount(), 0);
}

// ---------------------------------------------------------------------------
// Determinism and allocation

uint64_t RunDroppedBodies(uint64_t seed, int ticks) {
  OfficePhysics o;
  for (const PhysicsBodyDesc& d : testing::RandomBodies(30, seed)) EXPECT_TRUE(o.physics->AddBody(d).ok());
  for (int i = 0; i < ticks; ++i) (void)o.physics->Step(kDt);
  return o.physics->HashBodies();
}

TEST(PhysicsWorld, SameBodiesGiveTheSameStatesRunAfterRun) {
  // 2 s: the bodies are landing, bouncing, tumbling.
  const uint64_t a = RunDroppedBodies(5, 120), b = RunDroppedBodies(5, 120);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, RunDroppedBodies(6, 120));  // the hash sees the states
  EXPECT_NE(a, RunDroppedBodies(5, 119));
  std::printf("body hash after 120 ticks: %016llx\n", static_cast<unsigned long long>(a));
}

// Bullet's arrays (pairs, manifolds, islands, solver pools) grow to the
// scene's high-water marks; the warm-up runs the same moves as the counted
// ticks, so that they meet no new maximum.
TEST(PhysicsWorld, StepsMovesAndSwitchesAllocateNothing) {
  OfficePhysics o;
  std::vector<PhysicsBodyId> ids;
  for (const PhysicsBodyDesc& d : testing::RandomBodies(20, 11)) ids.push_back(o.physics->AddBody(d).id);
  PhysicsBodyDesc pusher = Box(Vector3d(0.5, 0.3, -0.9), Vector3d(0.05, 0.2, 0.2));
  pusher.motion = MotionType::kKinematic;
  const PhysicsBodyId k = o.physics->AddBody(pusher).id;
  BodyState s;
  auto tick = [&](int i) {
    (void)o.physics->SetKinematicTarget(k, At(Vector3d(0.5 + 0.3 * std::sin(0.0419 * i), 0.3, -0.9)));
    if (i % 50 == 10) (void)o.physics->SetMotionType(ids[3], MotionType::kKinematic);
    if (i % 50 == 30) (void)o.physics->SetMotionType(ids[3], MotionType::kDynamic, Vector3d(0, 1, 0));
    if (i % 75 == 0) (void)o.physics->SetTransform(ids[7], At(Vector3d(0.5, 1.0, 0.9)));
    (void)o.physics->Step(kDt);
    for (const PhysicsBodyId id : ids) (void)o.physics->GetState(id, &s);
    (void)o.physics->HashBodies();
  };
  for (int i = 0; i < 600; ++i) tick(i);
  const long before = test::AllocationCount();
  for (int i = 600; i < 900; ++i) tick(i);
  EXPECT_EQ(test::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace reach
