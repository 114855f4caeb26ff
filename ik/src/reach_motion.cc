#include "reach/ik/reach_motion.h"

#include <algorithm>
#include <cmath>

#include "reach/ik/math.h"
#include "rotation_vector.h"

namespace reach {
namespace {

using ik_detail::Exp;
using ik_detail::Log;

// Right Jacobian of Exp: d/dt Exp(r) = Exp(r) [J_r(r) r']^ (body angular velocity).
Eigen::Vector3d RightJacobianTimes(const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
  const double t = r.norm();
  if (t < 1e-4) {
    const double a = 0.5 - t * t / 24.0;
    const double b = 1.0 / 6.0 - t * t / 120.0;
    const Eigen::Vector3d rv = r.cross(v);
    return v - a * rv + b * r.cross(rv);
  }
  // v - a r x v + b r x (r x v) with a = (1 - cos t) / t^2, b = (t - sin t) /
  // t^3, about the unit axis: r x (r x v) overflows for a large turn (r up to
  // ~1e152 rad, v up to ~1e302 rad/s) while each term here is at most ~|v|.
  const Eigen::Vector3d u = r / t;
  const Eigen::Vector3d uv = u.cross(v);
  return v - ((1.0 - std::cos(t)) / t) * uv + ((t - std::sin(t)) / t) * u.cross(uv);
}

// Quintic from (0, v0, a0) at tau = 0 to (delta, 0, 0) at tau = 1; derivatives in tau.
void Quintic(const Eigen::Vector3d& delta, const Eigen::Vector3d& v0, const Eigen::Vector3d& a0,
             Eigen::Vector3d c[6]) {
  c[0].setZero();
  c[1] = v0;
  c[2] = 0.5 * a0;
  c[3] = 10.0 * delta - 6.0 * v0 - 1.5 * a0;
  c[4] = -15.0 * delta + 8.0 * v0 + 1.5 * a0;
  c[5] = 6.0 * delta - 3.0 * v0 - 0.5 * a0;
}

bool ValidLaw(const FittsLaw& law) {
  return std::isfinite(law.a) && law.a >= 0 && std::isfinite(law.b) && law.b >= 0 &&
         std::isfinite(law.width) && law.width > 0 && std::isfinite(law.min_duration) &&
         law.min_duration > 0;
}

bool ValidTarget(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  return IsFinite(position) && IsUnit(orientation);
}

}  // namespace

bool IsRepresentableMotion(double start_time, double duration, const HandState& from,
                           const Eigen::Vector3d& delta) {
  if (!(duration >= kMinDuration && duration <= kMaxDuration) ||
      !(start_time + duration > start_time)) {
    return false;
  }
  const double t = duration, t2 = t * t;
  const double extent = delta.cwiseAbs().maxCoeff() + from.velocity.cwiseAbs().maxCoeff() * t +
                        from.acceleration.cwiseAbs().maxCoeff() * t2;
  const double turn = from.angular_velocity.cwiseAbs().maxCoeff() * t;
  // With the turn at most kMaxTurn the rotation quintic's terms stay below
  // ~1e152 rad (66 |omega| T, components) and its derivative over T below
  // ~1e302 rad/s: Exp's norm and RightJacobianTimes stay finite.
  return std::isfinite(kMotionCarry * extent) && std::isfinite(kMotionCarry * extent / t2) &&
         turn <= kMaxTurn;
}

const char* ToString(ReachMotionStatus status) {
  switch (status) {
    case ReachMotionStatus::kOk: return "ok";
    case ReachMotionStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

ReachMotionStatus FittsDuration(const FittsLaw& law, double distance, double* duration) {
  if (!ValidLaw(law) || !std::isfinite(distance) || distance < 0) {
    return ReachMotionStatus::kInvalidInput;
  }
  // log2(1 + D / W), also when D / W overflows (a width near the double range's end).
  const double ratio = distance / law.width;
  const double bits = std::isfinite(ratio) ? std::log2(1.0 + ratio)
                                           : std::log2(distance) - std::log2(law.width);
  const double t = std::max(law.min_duration, law.a + law.b * bits);
  if (!std::isfinite(t)) return ReachMotionStatus::kInvalidInput;  // a + b bits overflows
  *duration = t;
  return ReachMotionStatus::kOk;
}

void ReachMotion::Set(double start_time, const HandState& from,
                      const Eigen::Vector3d& to_position,
                      const Eigen::Quaterniond& to_orientation, double duration) {
  const double T = duration;
  Quintic(to_position - from.position, from.velocity * T, from.acceleration * (T * T), c_);
  c_[0] = from.position;
  start_orientation_ = from.orientation.normalized();
  // Kept as given (unit within kUnitTolerance) so that the motion ends on it exactly.
  target_orientation_ = to_orientation;
  target_position_ = to_position;
  // The angular velocity in the start frame; Exp's Jacobian is I at r = 0, so
  // r'(0) = omega_body T continues the current rotation. Angular acceleration
  // is not carried over (the orientation is C1 across a retarget).
  const Eigen::Vector3d omega_body = start_orientation_.conjugate() * from.angular_velocity;
  Quintic(Log(start_orientation_.conjugate() * to_orientation.normalized()), omega_body * T,
          Eigen::Vector3d::Zero(), r_);
  start_time_ = start_time;
  duration_ = T;
}

ReachMotionStatus ReachMotion::Start(double start_time, const Eigen::Vector3d& from_position,
                                     const Eigen::Quaterniond& from_orientation,
                                     const Eigen::Vector3d& to_position,
                                     const Eigen::Quaterniond& to_orientation,
                                     double duration) {
  if (!std::isfinite(start_time) || !std::isfinite(duration) || duration <= 0 ||
      !ValidTarget(from_position, from_orientation) || !ValidTarget(to_position, to_orientation) ||
      !IsRepresentableMotion(start_time, duration, HandState{}, to_position - from_position)) {
    return ReachMotionStatus::kInvalidInput;
  }
  HandState from;
  from.position = from_position;
  from.orientation = from_orientation;
  Set(start_time, from, to_position, to_orientation, duration);
  return ReachMotionStatus::kOk;
}

ReachMotionStatus ReachMotion::Start(double start_time, const Eigen::Vector3d& from_position,
                                     const Eigen::Quaterniond& from_orientation,
                                     const Eigen::Vector3d& to_position,
                                     const Eigen::Quaterniond& to_orientation,
                                     const FittsLaw& law) {
  if (!IsFinite(from_position) || !IsFinite(to_position)) return ReachMotionStatus::kInvalidInput;
  double duration = 0;
  if (FittsDuration(law, (to_position - from_position).norm(), &duration) !=
      ReachMotionStatus::kOk) {
    return ReachMotionStatus::kInvalidInput;
  }
  return Start(start_time, from_position, from_orientation, to_position, to_orientation,
               duration);
}

ReachMotionStatus ReachMotion::StartFrom(double start_time, const HandState& from,
                                         const Eigen::Vector3d& to_position,
                                         const Eigen::Quaterniond& to_orientation,
                                         double duration) {
  if (!std::isfinite(start_time) || !std::isfinite(duration) || duration <= 0 ||
      !ValidTarget(from.position, from.orientation) || !IsFinite(from.velocity) ||
      !IsFinite(from.acceleration) || !IsFinite(from.angular_velocity) ||
      !ValidTarget(to_position, to_orientation) ||
      !IsRepresentableMotion(start_time, duration, from, to_position - from.position)) {
    return ReachMotionStatus::kInvalidInput;
  }
  Set(start_time, from, to_position, to_orientation, duration);
  return ReachMotionStatus::kOk;
}

ReachMotionStatus ReachMotion::StartFrom(double start_time, const HandState& from,
                                         const Eigen::Vector3d& to_position,
                                         const Eigen::Quaterniond& to_orientation,
                                         const FittsLaw& law) {
  if (!IsFinite(from.position) || !IsFinite(to_position)) return ReachMotionStatus::kInvalidInput;
  double duration = 0;
  if (FittsDuration(law, (to_position - from.position).norm(), &duration) !=
      ReachMotionStatus::kOk) {
    return ReachMotionStatus::kInvalidInput;
  }
  return StartFrom(start_time, from, to_position, to_orientation, duration);
}

ReachMotionStatus ReachMotion::Retarget(double time, const Eigen::Vector3d& to_position,
                                        const Eigen::Quaterniond& to_orientation,
                                        double duration) {
  if (!std::isfinite(time) || !std::isfinite(duration) || duration <= 0 ||
      !ValidTarget(to_position, to_orientation)) {
    return ReachMotionStatus::kInvalidInput;
  }
  HandState from;
  if (Evaluate(time, &from) != ReachMotionStatus::kOk) return ReachMotionStatus::kInvalidInput;
  if (!IsRepresentableMotion(time, duration, from, to_position - from.position)) {
    return ReachMotionStatus::kInvalidInput;
  }
  Set(time, from, to_position, to_orientation, duration);
  return ReachMotionStatus::kOk;
}

ReachMotionStatus ReachMotion::Retarget(double time, const Eigen::Vector3d& to_position,
                                        const Eigen::Quaterniond& to_orientation,
                                        const FittsLaw& law) {
  if (!std::isfinite(time) || !IsFinite(to_position)) return ReachMotionStatus::kInvalidInput;
  HandState from;
  if (Evaluate(time, &from) != ReachMotionStatus::kOk) return ReachMotionStatus::kInvalidInput;
  double duration = 0;
  if (FittsDuration(law, (to_position - from.position).norm(), &duration) !=
      ReachMotionStatus::kOk) {
    return ReachMotionStatus::kInvalidInput;
  }
  return Retarget(time, to_position, to_orientation, duration);
}

ReachMotionStatus ReachMotion::Evaluate(double t, HandState* out) const {
  const bool valid = std::isfinite(t);
  if (duration_ <= 0 || (valid && t >= start_time_ + duration_)) {
    out->position = target_position_;
    out->velocity.setZero();
    out->acceleration.setZero();
    out->orientation = target_orientation_;
    out->angular_velocity.setZero();
    out->done = true;
    return valid ? ReachMotionStatus::kOk : ReachMotionStatus::kInvalidInput;
  }
  const double T = duration_;
  const double tau = valid ? std::clamp((t - start_time_) / T, 0.0, 1.0) : 0.0;
  // Horner for the value and its first two derivatives in tau.
  Eigen::Vector3d p = c_[5], dp = 5.0 * c_[5], ddp = 20.0 * c_[5];
  Eigen::Vector3d r = r_[5], dr = 5.0 * r_[5];
  for (int i = 4; i >= 0; --i) {
    p = p * tau + c_[i];
    r = r * tau + r_[i];
    if (i >= 1) {
      dp = dp * tau + static_cast<double>(i) * c_[i];
      dr = dr * tau + static_cast<double>(i) * r_[i];
    }
    if (i >= 2) ddp = ddp * tau + static_cast<double>(i * (i - 1)) * c_[i];
  }
  out->position = p;
  out->velocity = dp / T;
  out->acceleration = ddp / (T * T);
  out->orientation = (start_orientation_ * Exp(r)).normalized();
  out->angular_velocity = out->orientation * RightJacobianTimes(r, dr / T);
  out->done = false;
  return valid ? ReachMotionStatus::kOk : ReachMotionStatus::kInvalidInput;
}

}  // namespace reach
