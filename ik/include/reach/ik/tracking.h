// Following a target that moves every frame: a hand that tracks a moving
// object, or one that catches up with its reach motion after it was held
// back (DESIGN.md "Over time"). A second-order follower with the target's
// velocity and acceleration fed forward, so that a target on a line or a
// smooth curve is followed without steady lag; the acceleration is bounded,
// and the approach to a distant target is braked so that it arrives without
// overshooting.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/ik/reach_motion.h"

namespace reach {

struct TrackingParams {
  // rad/s: near the target the error decays like (1 + 2 w t) exp(-2 w t)
  // (critically damped); > 0.
  double frequency = 10;
  // m/s^2, the hand's acceleration on top of the target's own (the
  // correction toward it); > 0.
  double max_acceleration = 10;
  // m/s, the closing speed toward the target on top of the target's own
  // velocity; > 0.
  double max_approach_speed = 0.6;
  double angular_frequency = 10;          // rad/s, as `frequency`, for the orientation; > 0
  double max_angular_acceleration = 80;   // rad/s^2; > 0
  double max_angular_approach_speed = 6;  // rad/s; > 0
};
bool IsValid(const TrackingParams& params);

// The tracked hand: its position, velocity and acceleration, orientation and
// angular velocity, in whatever frame the caller uses (as ReachMotion).
class HandTracker {
 public:
  // At rest at the origin, identity orientation.
  HandTracker() = default;

  // Starts from `state` (all finite, the orientation unit). kInvalidInput
  // leaves the tracker as it was.
  ReachMotionStatus Reset(const HandState& state);
  const HandState& state() const { return state_; }

  // Advances the hand by dt (s, > 0) toward a target whose state at the
  // start of the step is `target` (position, velocity and acceleration fed
  // forward; orientation and angular velocity): a target moving with
  // constant acceleration is followed exactly once the hand is on it. Bad
  // input (non-finite, a non-unit orientation, dt <= 0, invalid params) is
  // kInvalidInput and leaves the state unchanged. Allocates nothing.
  ReachMotionStatus Step(double dt, const HandState& target, const TrackingParams& params);

 private:
  HandState state_;
};

}  // namespace reach
