// Analytical swing-and-twist IK of a 7-DOF limb (paper eqs. 1-6).
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/ik/limb.h"
#include "reach/ik/limits.h"

namespace reach {

enum class [[nodiscard]] LimbStatus : uint8_t {
  kReached,          // config places the limb exactly on the goal, within limits
  kUnreachableFar,   // |e| > upper + lower; margin = |e| - (upper + lower), m
  kUnreachableNear,  // |e| < |upper - lower|; margin = |upper - lower| - |e|, m
  kDegenerate,       // goal at the base, or on the base y axis (no swivel frame)
  kJointLimit,       // config reaches the goal but violates `joint` by `margin`
  kCollision,        // config reaches the goal but the validity predicate refused it
  kInvalidInput,     // NaN/Inf, non-unit quaternion, non-positive length, bad range
                     // (or upper + lower outside [1e-300, 1e300] m, which overflows,
                     // or a bone or end offset 1e12 times longer than a bone)
};
// The limb proportions Solve accepts: each bone at least kMinLengthRatio
// times the other, and |end offset| * kMinLengthRatio at most upper + lower.
// A length smaller than that is lost in their sum (the triangle no longer
// closes in floating point).
inline constexpr double kMinLengthRatio = 1e-12;
// Lower-case names as used by `reach ik`: "reached", "unreachable_far",
// "unreachable_near", "degenerate", "joint_limit", "collision", "invalid_input".
const char* ToString(LimbStatus status);

struct LimbGoal {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // base frame, m
  // Orientation of the end joint frame in the base frame (q_e). Must be unit
  // to kUnitTolerance; it is normalized before use.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  // Without orientation the goal is position-only: the end swing stays neutral
  // (v5 = v6 = 0) and the mid twist v4 = 0.
  bool has_orientation = true;
  // Position is that of the effector (Limb::end_offset) rather than the end joint.
  // With an orientation the end joint goal is position - orientation * end_offset.
  // Position-only, the effector is a point fixed in the mid frame after flexion
  // (v4 = v5 = v6 = 0): the triangle, the orbit circle and the swivel are then
  // those of the base-effector axis, and unreachable margins are measured
  // against the effector's own reach (|(0,0,upper) + R_y(v3) w| over v3, with
  // w = (0,0,lower) + end_offset) instead of upper + lower.
  bool for_effector = false;
};

struct SolveOptions {
  bool check_limits = true;  // report kJointLimit when the config breaks the limits
  // For unreachable goals, still return the closest pose: the limb fully
  // extended (far) or folded to its limit (near) and pointing at the goal,
  // at the requested swivel; the status stays kUnreachableFar/Near.
  bool closest_if_unreachable = false;
};

struct [[nodiscard]] LimbSolution {
  LimbStatus status = LimbStatus::kInvalidInput;
  // Always finite. Meaningful for kReached, kJointLimit and kCollision (the
  // pose that was tested), and for unreachable goals in closest-pose mode;
  // zero otherwise.
  LimbConfig config = LimbConfig::Zero();
  double swivel = 0;                   // phi used, rad (the limb's own convention)
  LimbJoint joint = LimbJoint::kNone;  // kJointLimit: the first violated joint
  // kJointLimit: how far outside, rad (LimitCheck::margin).
  // kUnreachableFar/Near: the distance out of reach, m.
  double margin = 0;
  int tests = 0;  // validity tests spent (search only; 1 for a plain solve)
  bool ok() const { return status == LimbStatus::kReached; }
};

// Solves for the goal at swivel angle `swivel` (rad). Checks in this order:
// invalid input (goal.orientation only when has_orientation; limb.limits only
// when check_limits), degenerate, unreachable, joint limits. Goals within
// 1e-12 (upper + lower) of a reach bound are solved at the bound.
LimbSolution Solve(const Limb& limb, const LimbGoal& goal, double swivel,
                   const SolveOptions& options = {});

// The swivel angle of the mid joint position `mid` for the end joint
// position `end` (both in the base frame): the inverse of eq. 1. Returns false
// (and leaves *swivel untouched) when the frame is degenerate (end at the base
// or on the y axis, or mid on the base-end axis).
bool SwivelFromMid(const Limb& limb, const Eigen::Vector3d& end, const Eigen::Vector3d& mid,
                   double* swivel);

// The swivel angle of a configuration: SwivelFromMid of its forward
// kinematics, with the mid joint's part normal to the base-end axis taken in
// the limb plane the configuration's rotations give (its normal is the base
// frame's y), so that a goal near the base keeps its swivel where FK's end
// cancels.
bool SwivelOf(const Limb& limb, const LimbConfig& config, double* swivel);

}  // namespace reach
