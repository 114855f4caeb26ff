// Guessing which joints of an imported rig form the limbs, and which play the
// body roles that behaviors name, from joint names and the hierarchy.
//
// Names are split into words (separators " _.:-", digits, camelCase), a word
// left/l or right/r gives the side, and the rest (namespace and tool words
// such as "mixamorig", "Bip", "B" dropped) names the part:
//   Mixamo  mixamorig:LeftArm / LeftForeArm / LeftHand, LeftUpLeg / LeftLeg / LeftFoot
//   CMU BVH LeftArm / LeftForeArm / LeftHand, LeftUpLeg / LeftLeg / LeftFoot
//   Biped   Bip01 L UpperArm / L Forearm / L Hand, L Thigh / L Calf / L Foot
//   others  upperarm_l, upper_arm.L, B_UpperArm_Left, Hip/Knee/Ankle, ...
// A limb is the best-ranked (base, mid, end) of its side whose joints form a
// chain (mid below base, end below mid).
//
// Roles are the default character's joint names (engine/default_character.h),
// so that a behavior written for it names joints portably:
//   upperarm_r lowerarm_r hand_r thigh_r calf_r foot_r (and _l): the limbs
//   clavicle_r, clavicle_l  the parent of each upper arm (when it is not the chest)
//   spine_03                the chest: the lowest common ancestor of the upper arms
//   pelvis                  the lowest common ancestor of the thighs and the chest
//   spine_01, spine_02      spread over the joints from the pelvis to the chest
//   neck, head              the chest's chain toward the head
#pragma once

#include <array>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "reach/engine/skeleton.h"
#include "reach/ik/limb.h"

namespace reach {

enum class JointSide : uint8_t { kNone, kRight, kLeft };

struct JointNameParts {
  JointSide side = JointSide::kNone;
  std::string part;  // lower case, words joined: "upperarm", "forearm", "upleg"
};
JointNameParts SplitJointName(std::string_view name);

// The name with its side word swapped in the same spelling style (Left <->
// Right, L <-> R, l <-> r, ...); names without a side come back unchanged.
std::string MirrorJointName(std::string_view name);

struct LimbJoints {
  int base = -1, mid = -1, end = -1;  // joint indices
  bool found() const { return base >= 0 && mid >= 0 && end >= 0; }
};

// The limbs guessed from the joint names, indexed by LimbKind; a limb that
// could not be found has base = mid = end = -1.
std::array<LimbJoints, 4> GuessLimbs(const Skeleton& skeleton);

// Why GuessLimbs found the limb or not, in a line: its three joints and the
// part words that matched them, or what is missing (no joint of that side
// is named like one of its joints, with the words looked for; or those
// joints do not form a chain).
std::string ExplainLimbGuess(const Skeleton& skeleton, LimbKind kind);

// The role names (see the file comment) of the joints found, given the limbs.
// Limbs that are not found give no roles, nor do roles that depend on them.
std::map<std::string, int> GuessRoles(const Skeleton& skeleton,
                                      const std::array<LimbJoints, 4>& limbs);

// The rig's spine: the joints strictly between `pelvis` and `chest` that
// have a bone of their own (at least a quarter of the chain's mean bone; a
// joint at its child's place bends nothing visible), then the chest.
std::vector<int> SpineJoints(const Skeleton& skeleton, int pelvis, int chest);

// A palm centre for a hand joint, in its rest frame (LimbDef::end_offset):
// half way to the first joint, at least 1 mm away, of its largest child
// subtree (the fingers); zero when the hand has no children.
Eigen::Vector3d GuessPalmOffset(const Skeleton& skeleton, int hand);

// The role names of the limb joints of `kind`: {"upperarm_r", "lowerarm_r", "hand_r"}, ...
std::array<const char*, 3> LimbRoleNames(LimbKind kind);

// Every role GuessRoles can give (the file comment's list), and whether
// `name` is one of them.
std::span<const char* const> RoleNames();
bool IsRoleName(std::string_view name);

}  // namespace reach
