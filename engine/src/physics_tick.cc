#include "reach/engine/physics_tick.h"

#include <chrono>

#include "reach/ik/math.h"
#include "reach_state.h"
#include "reach_tick.h"

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// Each hand riding on a body gets its grasp frame where the body is after
// this step, with the grasp point's velocity (the body origin's plus the
// turn's) and its acceleration from the last tick's velocity. Returns how
// many hands lost their body and were released.
int FollowBodies(World& world, const PhysicsWorld& physics, double dt) {
  int released = 0;
  World::IterationLock<ReachComponent> lock(world);
  for (ReachComponent& rc : world.Components<ReachComponent>()) {
    for (int h = 0; h < 2; ++h) {
      ReachHand& hand = rc.hands[h];
      if (!hand.active || !hand.riding) continue;
      BodyState s;
      if (physics.GetState(hand.target.body, &s) != PhysicsStatus::kOk) {
        engine_detail::ReleaseTarget(rc, static_cast<Hand>(h));
        ++released;
        continue;
      }
      hand.ride_obstacle = physics.Obstacle(hand.target.body);
      HandState& g = hand.ride_ws;
      const bool known = hand.ride_known;
      hand.ride_from = g;
      g.position = s.pose_ws * hand.target.position_ws;
      g.velocity = s.linear_velocity_ws +
                   s.angular_velocity_ws.cross(g.position - s.pose_ws.translation());
      g.acceleration = known && dt > 0 ? Vector3d((g.velocity - hand.ride_from.velocity) / dt)
                                       : Vector3d::Zero();
      if (hand.target.has_orientation) {
        g.orientation = (Quaterniond(s.pose_ws.linear()) * hand.target.orientation_ws).normalized();
        g.angular_velocity = s.angular_velocity_ws;
      } else {
        g.orientation = hand.tracker.state().orientation;
        g.angular_velocity.setZero();
      }
      hand.ride_known = IsFinite(g.position) && IsFinite(g.velocity) && IsFinite(g.acceleration) &&
                        IsFinite(g.angular_velocity);
      // The step's start: last tick's state, with the acceleration over the
      // step (the first tick has none: now's).
      if (!known || !hand.ride_known) hand.ride_from = g;
      hand.ride_from.acceleration = g.acceleration;
    }
  }
  return released;
}

}  // namespace

PhysicsTickResult TickWithPhysics(World& world, PhysicsWorld& physics, const TickOptions& options) {
  using Clock = std::chrono::steady_clock;
  PhysicsTickResult r;
  const Clock::time_point start = Clock::now();
  r.physics = physics.Step(options.dt);
  const Clock::time_point stepped = Clock::now();
  r.released = FollowBodies(world, physics, options.dt);
  TickOptions reach_options = options;
  reach_options.collision = &physics.collision();
  Tick(world, reach_options);
  r.physics_seconds = std::chrono::duration<double>(stepped - start).count();
  r.reach_seconds = std::chrono::duration<double>(Clock::now() - stepped).count();
  return r;
}

}  // namespace reach
