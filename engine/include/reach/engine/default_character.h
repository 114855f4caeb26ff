// The project's default character, built in code: a 1.75 m humanoid in the
// T-pose, model space y up, z forward, x to its left, feet on y = 0, every
// rest local rotation the identity (bones run along their parent-to-child
// translations). Joints:
//   root (on the floor) > pelvis > spine_01 > spine_02 > spine_03 > neck > head
//   spine_03 > clavicle_{r,l} > upperarm > lowerarm > hand
//   pelvis > thigh_{r,l} > calf > foot > ball
// Hands have an end offset to the palm centre, feet to the sole under the
// ankle. reach::scene loads other characters from assets.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "reach/engine/character.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/pose.h"
#include "reach/engine/reach.h"
#include "reach/engine/skeleton.h"
#include "reach/ik/behavior.h"
#include "reach/ik/posture.h"

namespace reach {

std::shared_ptr<const Skeleton> MakeDefaultSkeleton();
// Limbs: upperarm/lowerarm/hand and thigh/calf/foot of each side.
CharacterDef DefaultCharacterDef();
std::shared_ptr<const Character> MakeDefaultCharacter();

// A relaxed standing pose for p_init: arms down at the sides, slightly away
// from the body, elbows a little bent; legs and spine at rest.
Pose MakeDefaultInitialPose(const Character& character);

// Hand-fitted collision capsules for the default skeleton (bone frames):
// pelvis, spine, chest, neck, head, upper arms, forearms, hands, thighs,
// shins, feet. Parts are named after their bones.
std::vector<BodyPartDesc> DefaultBodyParts(const Skeleton& skeleton);

// The joints the default behaviors control, by name: the default skeleton's
// unless other names are given (the same behavior drives any rig, since
// posture values are in canonical joint frames, see character.h).
struct BehaviorJointNames {
  std::string pelvis = "pelvis";  // translated ("<pelvis>.translation") and rotated
  std::string spine[3] = {"spine_01", "spine_02", "spine_03"};
  std::string neck = "neck", head = "head";
  std::string clavicle_r = "clavicle_r", clavicle_l = "clavicle_l";
};

// The posture layout the default behaviors control: the pelvis translation
// and rotation, the three spine joints, neck, head and both clavicles (all
// kBall but the translation).
std::shared_ptr<const PostureLayout> DefaultBehaviorLayout(const BehaviorJointNames& names = {});

// A body behavior for reaching with `arm` (kRightArm or kLeftArm) on a
// DefaultBehaviorLayout(names) layout: the torso leans and turns toward far
// targets, the pelvis drops and moves back (knees bend) for low ones, the
// clavicle rises for high ones; at the swing of the relaxed hanging arm
// (MakeDefaultInitialPose) the body stays at rest. The left arm's is the mirror image of the
// right arm's. REACH_ASSERT: `arm` is an arm and the layout has those joints.
std::shared_ptr<const BodyBehavior> MakeDefaultBehavior(
    LimbKind arm, const std::shared_ptr<const PostureLayout>& layout,
    const BehaviorJointNames& names = {});

// Both, by Hand (right, left), on one shared layout (two-arm control merges
// postures of one layout).
ByHand<std::shared_ptr<const BodyBehavior>> MakeDefaultBehaviors(
    const BehaviorJointNames& names = {});

// Everything AddCharacter needs for the default character: the character,
// MakeDefaultInitialPose as p_init, MakeDefaultBehaviors and DefaultBodyParts,
// standing at the origin.
CharacterSetup MakeDefaultCharacterSetup();

}  // namespace reach
