// Hand trajectories for reaching (paper "Animating Reaching Motions"): a
// straight path with a symmetric bell-shaped speed (the minimum-jerk
// profile), the orientation slerped with the same time scaling, and a
// duration from the distance by a Fitts-like law or given. Retargeting in
// mid-motion starts a new motion from the current state without a jump.
//
// Positions and orientations are in whatever frame the caller uses (world or
// shoulder); velocities are in that same frame.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reach {

enum class [[nodiscard]] ReachMotionStatus : uint8_t {
  kOk,
  // NaN/Inf, non-unit quaternion, non-positive duration, bad law, or a motion
  // doubles cannot hold (IsRepresentableMotion): a duration outside
  // [kMinDuration, kMaxDuration], one lost in the start time (start + T ==
  // start), a distance (with, for a retarget, the velocity and acceleration
  // it carries) whose speed or acceleration overflows, or a retarget carrying
  // a turn |omega| T beyond kMaxTurn.
  kInvalidInput,
};
// The shortest duration a motion accepts, s: its square is a normal double.
inline constexpr double kMinDuration = 1e-150;
// The longest, s: its square is finite (the quintic scales by T^2).
inline constexpr double kMaxDuration = 1e150;
const char* ToString(ReachMotionStatus status);  // "ok", "invalid_input"

// Movement time T = a + b log2(1 + D / W) (Fitts' law, Shannon form),
// never below min_duration.
struct FittsLaw {
  double a = 0.25;             // s, >= 0
  double b = 0.15;             // s per bit, >= 0
  double width = 0.02;         // W: target size, m, > 0
  double min_duration = 0.15;  // s, > 0
};

// T for a distance D >= 0 (m), written into *duration.
ReachMotionStatus FittsDuration(const FittsLaw& law, double distance, double* duration);

struct HandState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s
  bool done = false;  // t at or after the end: the hand rests on the target
};

// One reach. Position: a quintic p(tau), tau = (t - start) / T, with the start
// state as initial conditions (position, velocity, acceleration) and rest on
// the target at tau = 1; from rest it is the straight minimum-jerk path
// p0 + (p1 - p0)(10 tau^3 - 15 tau^4 + 6 tau^5), so position, velocity and
// acceleration are continuous across a retarget. Orientation:
// q0 Exp(r(tau)), r a quintic in the tangent space at q0 from 0 to
// Log(q0^-1 q1) (shortest arc) starting with the current angular velocity;
// from rest that is slerp(q0, q1, 10 tau^3 - 15 tau^4 + 6 tau^5), and across a
// retarget orientation and angular velocity are continuous.
// What a motion from state `from` at `start_time`, lasting `duration`, over
// the displacement `delta` (target minus start position) must satisfy to be
// accepted by Start (from rest) and Retarget (from the current state):
//   - duration in [kMinDuration, kMaxDuration] and not lost in the start
//     time (start_time + duration > start_time);
//   - kMotionCarry times the extent |delta| + |v0| T + |a0| T^2 (largest
//     components) finite, and over T^2 (the acceleration it gives) too: the
//     quintic's coefficients and Evaluate's Horner terms for the second
//     derivative reach 180 delta (20 c5 = 120 delta), and kMotionCarry bounds them;
//   - the carried turn |omega| T (largest component, rad) at most kMaxTurn.
// Inputs are not checked for NaN here (a NaN extent or turn is refused).
inline constexpr double kMotionCarry = 256;
// The largest turn |omega| T (rad) a retarget may carry over its duration.
// A turn beyond it means nothing (its sine and cosine are rounding noise),
// and bounding it keeps the rotation vector (below ~1e152 rad) and its norm
// from squares finite.
inline constexpr double kMaxTurn = 1e150;
bool IsRepresentableMotion(double start_time, double duration, const HandState& from,
                           const Eigen::Vector3d& delta);

class ReachMotion {
 public:
  // At rest at the origin, identity orientation, done.
  ReachMotion() = default;

  // A motion from rest at `from` to `to`, starting at `start_time` (s) and
  // lasting `duration` (s, in [kMinDuration, kMaxDuration]). On bad input the motion is left
  // unchanged.
  ReachMotionStatus Start(double start_time, const Eigen::Vector3d& from_position,
                          const Eigen::Quaterniond& from_orientation,
                          const Eigen::Vector3d& to_position,
                          const Eigen::Quaterniond& to_orientation, double duration);
  // Same, with the duration from the distance by `law`.
  ReachMotionStatus Start(double start_time, const Eigen::Vector3d& from_position,
                          const Eigen::Quaterniond& from_orientation,
                          const Eigen::Vector3d& to_position,
                          const Eigen::Quaterniond& to_orientation, const FittsLaw& law);

  // A motion from the full state `from` (position, velocity, acceleration,
  // orientation, angular velocity: a hand already moving, slowed or
  // tracking) at `start_time` to rest on the target, continuous in position,
  // velocity and acceleration (orientation and angular velocity). On bad
  // input the motion is left unchanged.
  ReachMotionStatus StartFrom(double start_time, const HandState& from,
                              const Eigen::Vector3d& to_position,
                              const Eigen::Quaterniond& to_orientation, double duration);
  // Same, with the duration from the distance by `law`.
  ReachMotionStatus StartFrom(double start_time, const HandState& from,
                              const Eigen::Vector3d& to_position,
                              const Eigen::Quaterniond& to_orientation, const FittsLaw& law);

  // A new motion starting at `time` from this motion's state at `time`
  // (clamped as Evaluate does) to a new target. On bad input the motion is
  // left unchanged.
  ReachMotionStatus Retarget(double time, const Eigen::Vector3d& to_position,
                             const Eigen::Quaterniond& to_orientation, double duration);
  ReachMotionStatus Retarget(double time, const Eigen::Vector3d& to_position,
                             const Eigen::Quaterniond& to_orientation, const FittsLaw& law);

  // The state at time t. Before the start: the start state; at or after the
  // end: the target exactly, at rest, done. Non-finite t: the start state and
  // kInvalidInput. Allocates nothing.
  ReachMotionStatus Evaluate(double t, HandState* out) const;

  double start_time() const { return start_time_; }
  double duration() const { return duration_; }
  double end_time() const { return start_time_ + duration_; }
  const Eigen::Vector3d& target_position() const { return target_position_; }
  const Eigen::Quaterniond& target_orientation() const { return target_orientation_; }

 private:
  void Set(double start_time, const HandState& from, const Eigen::Vector3d& to_position,
           const Eigen::Quaterniond& to_orientation, double duration);

  double start_time_ = 0;
  double duration_ = 0;  // 0: holding the target
  // p(tau) = sum c_i tau^i, c_0 = start position.
  Eigen::Vector3d c_[6] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // r(tau) = sum r_i tau^i (r_0 = 0), in the tangent space at start_orientation_.
  Eigen::Vector3d r_[6] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Quaterniond start_orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d target_position_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond target_orientation_ = Eigen::Quaterniond::Identity();
};

}  // namespace reach
