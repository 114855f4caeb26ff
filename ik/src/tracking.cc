#include "reach/ik/tracking.h"

#include <algorithm>
#include <cmath>

#include "reach/ik/math.h"
#include "rotation_vector.h"

namespace reach {
namespace {

bool Positive(double x) { return std::isfinite(x) && x > 0; }

bool FiniteState(const HandState& s) {
  return IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration) &&
         IsUnit(s.orientation) && IsFinite(s.angular_velocity);
}

Eigen::Vector3d ClampNorm(const Eigen::Vector3d& v, double max) {
  const double n = v.norm();
  return n > max ? Eigen::Vector3d(v * (max / n)) : v;
}

// The acceleration that drives the error e (and its rate de) to zero: the
// desired closing velocity is -w e near the target, braked to
// sqrt(2 a_brake |e|) farther off (so that it can stop within the distance
// left) and capped at max_speed; an inner loop of gain 4 w follows it. For
// small errors that is e'' + 4 w e' + 4 w^2 e = 0: critically damped.
Eigen::Vector3d Correction(const Eigen::Vector3d& e, const Eigen::Vector3d& de, double w,
                           double a_brake, double max_speed) {
  const double d = e.norm();
  Eigen::Vector3d de_wanted = Eigen::Vector3d::Zero();
  if (d > 0) {
    const double speed = std::min({w * d, std::sqrt(2.0 * a_brake * d), max_speed});
    de_wanted = -(speed / d) * e;
  }
  return 4.0 * w * (de_wanted - de);
}

}  // namespace

bool IsValid(const TrackingParams& p) {
  return Positive(p.frequency) && Positive(p.max_acceleration) && Positive(p.max_approach_speed) &&
         Positive(p.angular_frequency) && Positive(p.max_angular_acceleration) &&
         Positive(p.max_angular_approach_speed);
}

ReachMotionStatus HandTracker::Reset(const HandState& state) {
  if (!FiniteState(state)) return ReachMotionStatus::kInvalidInput;
  state_ = state;
  state_.orientation.normalize();
  state_.done = false;
  return ReachMotionStatus::kOk;
}

ReachMotionStatus HandTracker::Step(double dt, const HandState& target,
                                    const TrackingParams& params) {
  if (!Positive(dt) || !FiniteState(target) || !IsValid(params)) {
    return ReachMotionStatus::kInvalidInput;
  }
  HandState next = state_;
  // Position: the target's acceleration plus the correction, the correction
  // bounded (half of it is kept for braking, so that a braked approach does
  // not need more than there is). A target on a curve is followed with the
  // curve's own acceleration, whatever the bound.
  const Eigen::Vector3d e = state_.position - target.position;
  const Eigen::Vector3d de = state_.velocity - target.velocity;
  const Eigen::Vector3d a =
      target.acceleration + ClampNorm(Correction(e, de, params.frequency,
                                                 0.5 * params.max_acceleration,
                                                 params.max_approach_speed),
                                      params.max_acceleration);
  next.position = state_.position + state_.velocity * dt + (0.5 * dt * dt) * a;
  next.velocity = state_.velocity + dt * a;
  next.acceleration = a;
  // Orientation: the same on the rotation vector of the error (world frame).
  const Eigen::Vector3d er =
      ik_detail::Log(state_.orientation * target.orientation.normalized().conjugate());
  const Eigen::Vector3d der = state_.angular_velocity - target.angular_velocity;
  const Eigen::Vector3d aw = ClampNorm(
      Correction(er, der, params.angular_frequency, 0.5 * params.max_angular_acceleration,
                 params.max_angular_approach_speed),
      params.max_angular_acceleration);
  const Eigen::Vector3d turn = (state_.angular_velocity + (0.5 * dt) * aw) * dt;
  next.orientation = (ik_detail::Exp(turn) * state_.orientation).normalized();
  next.angular_velocity = state_.angular_velocity + dt * aw;
  next.done = false;
  if (!FiniteState(next)) return ReachMotionStatus::kInvalidInput;  // overflow of huge inputs
  state_ = next;
  return ReachMotionStatus::kOk;
}

}  // namespace reach
