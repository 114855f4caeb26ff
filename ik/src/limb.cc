#include "reach/ik/limb.h"

#include "reach/ik/math.h"
#include "reach/ik/swing_twist.h"

namespace reach {

const char* ToString(LimbKind kind) {
  switch (kind) {
    case LimbKind::kRightArm: return "right-arm";
    case LimbKind::kLeftArm: return "left-arm";
    case LimbKind::kRightLeg: return "right-leg";
    case LimbKind::kLeftLeg: return "left-leg";
  }
  return "unknown";
}

Eigen::Matrix3d CanonicalAxes(LimbKind kind) {
  // Body frame: x = character's left, y = up, z = forward (limb.h table).
  const Eigen::Vector3d left = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d axes;
  switch (kind) {
    case LimbKind::kRightArm: axes << forward, up, -left; break;
    case LimbKind::kLeftArm: axes << forward, -up, left; break;
    case LimbKind::kRightLeg:
    case LimbKind::kLeftLeg: axes << -forward, left, -up; break;
  }
  return axes;
}

bool IsMirrored(LimbKind kind) {
  return kind == LimbKind::kLeftArm || kind == LimbKind::kLeftLeg;
}

namespace {

// Canonical limits of the right limbs. The zero posture is the T-pose arm
// (palm down) and the straight leg (foot forward); swing components are
// rotations about the canonical x and y axes, so:
//   arm  base swing  sx > 0 lowers the arm, sy > 0 brings it forward
//        base twist  v2 > 0 is external (lateral) humeral rotation
//        mid twist   forearm pronation/supination
//        end swing   sx = wrist flexion/extension, sy = radial/ulnar deviation
//   leg  base swing  sx = abduction/adduction, sy < 0 hip flexion (x is backward)
//        base twist  v2 > 0 is external hip rotation
//        mid flexion knee flexion (the shin swings toward +x = backward)
//        end swing   sy = plantar/dorsiflexion, sx = inversion/eversion
// Eq. 7's ellipses are centred, so each semi-axis covers the larger of the two
// opposite ranges (e.g. hip flexion, not extension). Every swing stays far from
// the swing singularity at pi (the largest semi-axis is 110 deg).
LimbLimits RightLimits(bool arm) {
  LimbLimits l;
  if (arm) {
    l.base_swing = {Deg(100), Deg(110)};  // arm down to the side / forward across
    l.base_twist = {Deg(-90), Deg(110)};  // internal / external rotation
    l.mid_flexion = {0.0, Deg(150)};      // elbow
    l.mid_twist = {Deg(-90), Deg(90)};    // pronation / supination
    l.end_swing = {Deg(75), Deg(30)};     // wrist flexion-extension / deviation
  } else {
    l.base_swing = {Deg(60), Deg(110)};   // abduction / flexion
    l.base_twist = {Deg(-40), Deg(45)};   // internal / external rotation
    l.mid_flexion = {0.0, Deg(145)};      // knee
    l.mid_twist = {Deg(-30), Deg(30)};    // tibial rotation
    l.end_swing = {Deg(30), Deg(45)};     // inversion-eversion / plantar-dorsiflexion
  }
  return l;
}

}  // namespace

LimbLimits DefaultLimits(LimbKind kind) {
  const bool arm = kind == LimbKind::kRightArm || kind == LimbKind::kLeftArm;
  LimbLimits l = RightLimits(arm);
  if (IsMirrored(kind)) {
    // A left limb's canonical frame is the right one reflected in y, which
    // maps (v0..v6) to (-v0, v1, -v2, v3, -v4, -v5, v6): the centred ellipses
    // are unchanged and the twist ranges flip.
    l.base_twist = {-l.base_twist.max, -l.base_twist.min};
    l.mid_twist = {-l.mid_twist.max, -l.mid_twist.min};
  }
  return l;
}

Limb MakeLimb(LimbKind kind, double upper, double lower) {
  Limb limb;
  limb.kind = kind;
  limb.upper = upper;
  limb.lower = lower;
  limb.limits = DefaultLimits(kind);
  return limb;
}

LimbPose ForwardKinematics(const Limb& limb, const LimbConfig& config) {
  LimbPose pose;
  pose.base_rotation =
      SwingQuat(Eigen::Vector2d(config[0], config[1])) * TwistQuat(config[2]);
  const Eigen::Quaterniond flexed = pose.base_rotation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                                             config[3], Eigen::Vector3d::UnitY()));
  pose.mid_rotation = flexed * TwistQuat(config[4]);
  pose.end_rotation = pose.mid_rotation * SwingQuat(Eigen::Vector2d(config[5], config[6]));
  pose.mid = pose.base_rotation * Eigen::Vector3d(0, 0, limb.upper);
  pose.end = pose.mid + flexed * Eigen::Vector3d(0, 0, limb.lower);
  pose.effector = pose.end + pose.end_rotation * limb.end_offset;
  return pose;
}

}  // namespace reach
