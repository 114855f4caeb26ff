// The 7-DOF limb model and its forward kinematics (paper "Framework" and
// "Parameterization"; DESIGN.md "Frames").
//
// Every limb is solved in its own canonical base frame: z runs along the limb
// in the zero posture, x is the direction the mid joint's flexion (a positive
// rotation about y) swings the lower limb toward, y = z x x. Expressed in the
// character's body frame (x to the character's left, y up, z forward):
//
//   right arm  z = right (-x)  y = up (+y)     x = forward (+z)   (paper Fig. 1)
//   left arm   z = left  (+x)  y = down (-y)   x = forward (+z)
//   right leg  z = down  (-y)  y = left (+x)   x = backward (-z)
//   left leg   z = down  (-y)  y = left (+x)   x = backward (-z)
//
// Configuration (v0..v6): (v0, v1) base swing as a 2D axis-angle in the base
// x-y plane, v2 base twist, v3 mid flexion about y, v4 mid twist, (v5, v6) end
// swing. Joint rotations relative to the base frame:
//   base = q(v0,v1,0) q(0,0,v2)
//   mid  = base q(0,v3,0) q(0,0,v4)          (mid twist applied after flexion)
//   end  = mid q(v5,v6,0)                    (the end orientation q_e)
// Mid joint at base * (0,0,upper), end joint at mid_after_flexion * (0,0,lower),
// effector at end + end * end_offset.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/ik/limits.h"

namespace reach {

enum class LimbKind : uint8_t { kRightArm, kLeftArm, kRightLeg, kLeftLeg };
const char* ToString(LimbKind kind);  // "right-arm", "left-arm", "right-leg", "left-leg"

// Columns are the canonical base axes x, y, z expressed in the body frame.
Eigen::Matrix3d CanonicalAxes(LimbKind kind);

// Left limbs measure the swivel so that the same angle means the mirror-image
// elbow or knee on both sides (positive is outward on both): a mirrored limb
// takes u = projection of +y and v = n x u in eq. 1 instead of -y and u x n.
bool IsMirrored(LimbKind kind);

// Human ranges for each canonical limb, used as defaults and by tests.
LimbLimits DefaultLimits(LimbKind kind);

struct Limb {
  LimbKind kind = LimbKind::kRightArm;
  double upper = 0.30;  // base to mid joint, m, > 0 (d1 of eq. 2)
  double lower = 0.26;  // mid to end joint, m, > 0 (d2 of eq. 2)
  // Effector (palm centre, sole) in the end joint frame, m. A goal with
  // LimbGoal::for_effector places this point instead of the end joint.
  Eigen::Vector3d end_offset = Eigen::Vector3d::Zero();
  LimbLimits limits = DefaultLimits(LimbKind::kRightArm);
};

// A limb of `kind` with its default limits.
Limb MakeLimb(LimbKind kind, double upper, double lower);

// Everything forward kinematics gives, in the canonical base frame.
struct LimbPose {
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();       // mid joint position, m
  Eigen::Vector3d end = Eigen::Vector3d::Zero();       // end joint position, m
  Eigen::Vector3d effector = Eigen::Vector3d::Zero();  // end + end_rotation * end_offset
  Eigen::Quaterniond base_rotation = Eigen::Quaterniond::Identity();  // base joint frame
  Eigen::Quaterniond mid_rotation = Eigen::Quaterniond::Identity();   // after v3 and v4
  Eigen::Quaterniond end_rotation = Eigen::Quaterniond::Identity();   // q_e
};

// Forward kinematics of (v0..v6).
LimbPose ForwardKinematics(const Limb& limb, const LimbConfig& config);

}  // namespace reach
