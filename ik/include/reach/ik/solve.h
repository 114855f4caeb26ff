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
  // Not from the solver: a reaching hand (reach::engine) that could take its
  // goal but is still on its way back to it after being held back, as it
  // may move only so far a tick (DESIGN.md "Over time").
  kCatchingUp,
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
// "unreachable_near", "degenerate", "joint_limit", "collision",
// "catching_up", "invalid_input".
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

// A position-only goal with the wrist held at given joint values: the
// effector is placed exactly at goal.position with the mid twist v4 and the
// end swing (v5, v6) set to `wrist` = (v4, v5, v6), rad, so that a hand can
// relax from a bent wrist toward the neutral one joint by joint while the
// palm stays on its goal. The effector is then a point fixed in the frame
// after the mid flexion, as for a plain position-only goal (which is wrist
// zero): the triangle, the orbit and the swivel are those of the
// base-effector axis. goal.orientation is not read; goal.for_effector is
// implied. Statuses as Solve's; the limits are checked on the whole
// configuration, the wrist's values included. A non-finite wrist is
// kInvalidInput.
LimbSolution SolveWithWrist(const Limb& limb, const LimbGoal& goal, const Eigen::Vector3d& wrist,
                            double swivel, const SolveOptions& options = {});
// The limb SolveWithWrist solves in its place: the same with the end offset
// turned by the wrist, R_z(v4) q(v5, v6, 0) end_offset. A position-only
// search on it gives SolveWithWrist's arm for every swivel (its v4..v6 then
// set to the wrist's values).
Limb LimbWithWrist(const Limb& limb, const Eigen::Vector3d& wrist);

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
