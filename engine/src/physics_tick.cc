#include "reach/engine/physics_tick.h"

#include <chrono>

namespace reach {

PhysicsTickResult TickWithPhysics(World& world, PhysicsWorld& physics, const TickOptions& options) {
  using Clock = std::chrono::steady_clock;
  PhysicsTickResult r;
  const Clock::time_point start = Clock::now();
  r.physics = physics.Step(options.dt);
  const Clock::time_point stepped = Clock::now();
  TickOptions reach_options = options;
  reach_options.collision = &physics.collision();
  Tick(world, reach_options);
  r.physics_seconds = std::chrono::duration<double>(stepped - start).count();
  r.reach_seconds = std::chrono::duration<double>(Clock::now() - stepped).count();
  return r;
}

}  // namespace reach
