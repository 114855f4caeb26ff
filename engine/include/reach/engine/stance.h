// How a character stands in a pose, in the body frame and canonical limb
// terms so that every rig reads alike, and a relaxed standing pose made from
// any pose: arms down at the sides, legs under the hips with soft knees and
// the feet level, the body moved up or down so that the feet keep their
// height. Rest poses of assets are often T-poses, A-poses or stand with the
// legs apart; a reach starting from one looks stiff, and a leg turned out
// keeps its knee out.
#pragma once

#include <array>

#include "reach/engine/character.h"
#include "reach/engine/pose.h"
#include "reach/ik/limb.h"

namespace reach {

enum class ArmStance : uint8_t {
  kDown,   // the upper arm within 35 deg of hanging straight down
  kAPose,  // 35 to 70 deg out
  kTPose,  // 70 deg or more: about horizontal
};
const char* ToString(ArmStance stance);  // "down", "A-pose", "T-pose"

struct Stance {
  // Per arm (right, left): the upper arm's angle from hanging straight
  // down, rad (0 down, pi/2 horizontal).
  std::array<double, 2> arm_raise{};
  // Per leg (right, left): the hip-to-ankle line's angle out from straight
  // down in the body's frontal plane, rad (> 0: the foot out to its side).
  std::array<double, 2> leg_spread{};
  ArmStance arms = ArmStance::kDown;  // of the more raised arm
  bool legs_apart = false;            // a leg spread more than 5 deg
};

// The stance of `pose` (pose.model current).
Stance MeasureStance(const Character& character, const Pose& pose);

// The relaxed arm (kRightArm or kLeftArm): 70 deg down from the T-pose, 10
// deg forward, the elbow bent 15 deg (the left one mirrored).
LimbConfig RelaxedArmConfig(LimbKind arm);

// Which limbs to relax, by LimbKind (right arm, left arm, right leg, left leg).
struct RelaxLimbs {
  std::array<bool, 4> limbs{true, true, true, true};
  bool operator[](LimbKind kind) const { return limbs[static_cast<size_t>(kind)]; }
  bool& operator[](LimbKind kind) { return limbs[static_cast<size_t>(kind)]; }
};

// Which limbs a stance needs relaxed: the arms always (behaviors key their
// body at rest to the relaxed arm's swing, and arms that hang against the
// body touch it), the legs when they stand apart.
RelaxLimbs LimbsToRelax(const Stance& stance);

// `base` (pose.model current) with the limbs `which` says relaxed: an arm
// RelaxedArmConfig; a leg straight under its hip, the thigh 5 deg forward
// and the knee bent 10, the foot turned back to the base pose's orientation
// as far as the ankle's swing goes; then, when a leg was relaxed, the whole
// body moved along the body's up so that the lower foot is at the base
// pose's height.
// Returns the pose with pose.model current.
Pose RelaxedPose(const Character& character, const Pose& base, const RelaxLimbs& which = {});

}  // namespace reach
