// Physics scenes shared by the engine's tests and the benchmarks: dynamic
// bodies dropped over the office of office_environment.h (with its floor),
// on the free parts of its table and of its floor, from a seed.
//
// Carries: a box handed to a character (on a kinematic stand in front of
// it), reached for on the body (HandTarget::body) and taken (Grasp).
//
// Header-only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/physics_tick.h"
#include "reach/engine/physics_world.h"
#include "reach/engine/reach.h"
#include "office_environment.h"

namespace reach::testing {

// Where dropped bodies' centres start: boxes of the office's free space,
// above the table (clear of the monitor, keyboard, mug and lamp) and above
// the floor (clear of the shelf, the chair, the table's legs and the
// character at the origin).
struct DropRegion {
  Eigen::Vector3d lo, hi;
};
inline std::vector<DropRegion> OfficeTableRegions() {
  return {
      {{0.34, 0.85, 0.76}, {0.72, 1.15, 1.08}},    // left of the monitor
      {{-0.46, 0.85, 0.50}, {-0.34, 1.15, 0.84}},  // right of the keyboard
      {{-0.16, 0.85, 0.72}, {0.16, 0.95, 0.84}},   // between keyboard and monitor
  };
}
inline std::vector<DropRegion> OfficeFloorRegions() {
  return {
      {{0.20, 0.20, -1.30}, {0.85, 0.90, -0.60}},    // behind on the left
      {{-1.55, 0.20, 0.20}, {-1.05, 0.90, 1.25}},    // right of the table
      {{0.20, 0.20, 0.60}, {0.62, 0.60, 1.02}},      // under the table's left side
      {{-1.55, 0.20, -1.30}, {-1.05, 0.90, -0.60}},  // behind on the right
  };
}

inline OfficeEnvironment OfficeWithFloor() {
  OfficeOptions options;
  options.floor = true;
  return MakeOfficeEnvironment(options);
}

// The same surfaces with every flat face left whole (cells of 10 m): under
// a thousand triangles, a game's collision mesh rather than the paper's
// 12k-triangle benchmark room.
inline OfficeEnvironment CoarseOfficeWithFloor() {
  OfficeOptions options;
  options.floor = true;
  options.cell = options.coarse_cell = options.wall_cell = 10;
  return MakeOfficeEnvironment(options);
}

// A box, sphere, capsule or hull 2.5 to 5 cm across its half sizes, 0.2 to
// 1 kg, turned at random, its centre in `region`.
inline PhysicsBodyDesc RandomBody(std::mt19937_64& rng, const DropRegion& region) {
  std::uniform_real_distribution<double> u(0, 1);
  auto size = [&] { return 0.025 + 0.025 * u(rng); };
  PhysicsBodyDesc d;
  d.motion = MotionType::kDynamic;
  const int kind = static_cast<int>(u(rng) * 4) % 4;
  switch (kind) {
    case 0:
      d.shape.kind = BodyShapeKind::kBox;
      d.shape.half_extents = Eigen::Vector3d(size(), size(), size());
      break;
    case 1:
      d.shape.kind = BodyShapeKind::kSphere;
      d.shape.radius = size();
      break;
    case 2:
      d.shape.kind = BodyShapeKind::kCapsule;
      d.shape.radius = 0.6 * size();
      d.shape.half_length = size();
      break;
    default: {
      d.shape.kind = BodyShapeKind::kHull;
      // A wedge: a box with one top edge cut off.
      const double x = size(), y = size(), z = size();
      d.shape.points = {{-x, -y, -z}, {x, -y, -z}, {-x, -y, z}, {x, -y, z},
                        {-x, y, -z},  {x, y, -z},  {-x, 0.2 * y, z}, {x, 0.2 * y, z}};
      break;
    }
  }
  d.name = ToString(d.shape.kind);
  d.mass = 0.2 + 0.8 * u(rng);
  d.material.friction = 0.6;
  d.material.rolling_friction = kind == 1 || kind == 2 ? 0.01 : 0.0;  // no rolling off the floor
  d.material.angular_damping = 0.05;
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  d.pose_ws = Eigen::Isometry3d::Identity();
  d.pose_ws.linear() =
      Eigen::AngleAxisd(3.0 * u(rng), axis.norm() > 1e-6 ? axis.normalized() : Eigen::Vector3d::UnitX())
          .toRotationMatrix();
  d.pose_ws.translation() = region.lo + (region.hi - region.lo).cwiseProduct(
                                            Eigen::Vector3d(u(rng), u(rng), u(rng)));
  return d;
}

// `count` bodies over the office's regions in turn (table, floor, table,
// ...), from `seed`.
inline std::vector<PhysicsBodyDesc> RandomBodies(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::vector<DropRegion> table = OfficeTableRegions(), floor = OfficeFloorRegions();
  std::vector<PhysicsBodyDesc> out;
  for (int i = 0; i < count; ++i) {
    const std::vector<DropRegion>& regions = i % 2 == 0 ? table : floor;
    out.push_back(RandomBody(rng, regions[static_cast<size_t>(i / 2) % regions.size()]));
  }
  return out;
}

// A 3 cm box (half size), 0.4 kg, kinematic where it is handed over: in
// front of and below the character's right shoulder, 30 cm forward and 25 cm
// down in its model space (the office's free space for a character at the
// origin), level with the model's axes. With a mass, so that it can be let go.
inline constexpr double kHandedHalfSize = 0.03;
inline PhysicsBodyDesc HandedBox(const World& world, Entity e) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const Transform shoulder_ws = GetReachAnchors(world, e)->shoulder_ws[Hand::kRight];
  PhysicsBodyDesc d;
  d.name = "handed_box";
  d.motion = MotionType::kKinematic;
  d.shape.kind = BodyShapeKind::kBox;
  d.shape.half_extents = Eigen::Vector3d::Constant(kHandedHalfSize);
  d.mass = 0.4;
  d.material.friction = 0.6;
  d.pose_ws = Eigen::Isometry3d::Identity();
  d.pose_ws.linear() = cc->model_to_world.rotation.toRotationMatrix();
  d.pose_ws.translation() =
      shoulder_ws.translation + cc->model_to_world.rotation * Eigen::Vector3d(0, -0.25, 0.30);
  return d;
}

// The right hands of `characters` go to the tops of their `bodies` (the
// palm on the box's top face, HandTarget::body) and take them once there.
// Ticks (TickWithPhysics with `options`) until every hand holds its body, at
// most max_ticks; false when one did not.
inline bool ReachAndTake(World& world, PhysicsWorld& physics, std::span<const Entity> characters,
                         std::span<const PhysicsBodyId> bodies, const TickOptions& options,
                         int max_ticks = 240) {
  if (characters.size() != bodies.size()) return false;
  for (size_t i = 0; i < characters.size(); ++i) {
    HandTarget t;
    t.body = bodies[i];
    t.position_ws = Eigen::Vector3d(0, kHandedHalfSize, 0);
    t.has_orientation = false;
    if (SetReachTarget(world, characters[i], Hand::kRight, t) != TargetStatus::kOk) return false;
  }
  size_t held = 0;
  for (int tick = 0; tick < max_ticks && held < characters.size(); ++tick) {
    (void)TickWithPhysics(world, physics, options);
    for (size_t i = 0; i < characters.size(); ++i) {
      if (HeldBody(world, characters[i], Hand::kRight).valid()) continue;
      held += Grasp(world, characters[i], Hand::kRight, physics, bodies[i]) == GraspStatus::kOk;
    }
  }
  return held == characters.size();
}

}  // namespace reach::testing
