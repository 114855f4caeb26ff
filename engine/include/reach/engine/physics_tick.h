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
  // Held bodies no longer in the physics world: the hands let them go.
  int dropped = 0;
  // Wall time, s; not deterministic.
  double physics_seconds = 0;
  double reach_seconds = 0;
};

// physics.Step(options.dt); the targets on bodies moved to where their
// bodies are now; then Tick(world, options) with the physics world's
// collision world (options.collision is replaced by it); then the held
// bodies placed on their hands. Serial and
// parallel (options.pool) reach ticks give identical poses and bodies.
// Allocates nothing.
PhysicsTickResult TickWithPhysics(World& world, PhysicsWorld& physics, const TickOptions& options);

// Grasp and release. A held body is kinematic and follows the hand's bone
// exactly: after each TickWithPhysics it is where the bone carries it
// (SetTransform: at zero velocity, so a body it meets is pushed out of it,
// not struck). For the reach it is a
// part of the arm (CollisionWorld::AttachObstacle): the arm and the object
// together avoid obstacles and the body, the hand-object pair excluded.
// Kinematic rather than held by a constraint: the object is exactly where
// the hand is, and the solver never fights the arm.
enum class [[nodiscard]] GraspStatus : uint8_t {
  kOk,
  kStaleEntity,  // not a live character with a ReachComponent in the physics world's collision world
  kStaleBody,    // the body is not in the physics world
  kNotThere,     // the hand's target is not on this body, or the hand is farther than
                 // ReachSettings::grasp_reach from its grasp point
  kTooHeavy,     // the body's mass is above ReachSettings::max_grasp_mass
  kWrongMotion,  // a static body
  kBusy,         // the hand holds a body already, or the body is held
  kNotHeld,      // ReleaseGrasp: the hand holds nothing
};
// "ok", "stale_entity", "stale_body", "not_there", "too_heavy",
// "wrong_motion", "busy", "not_held".
const char* ToString(GraspStatus status);

// The hand, on its way to `body` (HandTarget::body) and arrived, takes it
// where it is: the body becomes kinematic, and the hand's target becomes its
// place now (set targets to carry it). Allocates nothing.
// Two hands: the other hand of the character holding the body may take it
// too, the same way. The first hand carries it; the second keeps its own
// grasp frame on it, its goal each tick that frame where the first hand's
// solve put the body (exactly, while it can reach it; its outcome says why
// not), whatever target it is given.
GraspStatus Grasp(World& world, Entity entity, Hand hand, PhysicsWorld& physics, PhysicsBodyId body);
// The hand lets its body go: dynamic again (a body without mass stays
// kinematic), at the hand's velocity. Allocates nothing. The second hand
// of a two-hand carry lets go alone (the first still carries the body); the
// first lets go with the second.
GraspStatus ReleaseGrasp(World& world, Entity entity, Hand hand, PhysicsWorld& physics);
// The body the hand holds (carries, or holds with the other hand); invalid
// when none (or a stale entity).
PhysicsBodyId HeldBody(const World& world, Entity entity, Hand hand);

}  // namespace reach
