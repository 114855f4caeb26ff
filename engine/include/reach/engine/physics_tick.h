// One game tick with physics: the simulation steps, then the reach, in that
// order, so that the reach's queries meet every body where it is after this
// tick's step, and the characters' parts push bodies from the pose the last
// tick left (one tick behind the pose, by construction of the order).
#pragma once

#include "reach/engine/physics_world.h"
#include "reach/engine/reach.h"
#include "reach/engine/world.h"

namespace reach {

struct [[nodiscard]] PhysicsTickResult {
  StepResult physics;
  // Hands whose target body (HandTarget::body) is no longer in the physics
  // world: released, as by ClearReachTarget.
  int released = 0;
  // Wall time, s; not deterministic.
  double physics_seconds = 0;
  double reach_seconds = 0;
};

// physics.Step(options.dt); the targets on bodies moved to where their
// bodies are now; then Tick(world, options) with the physics world's
// collision world (options.collision is replaced by it). Serial and
// parallel (options.pool) reach ticks give identical poses and bodies.
// Allocates nothing.
PhysicsTickResult TickWithPhysics(World& world, PhysicsWorld& physics, const TickOptions& options);

}  // namespace reach
