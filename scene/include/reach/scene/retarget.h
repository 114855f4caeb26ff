// Behaviors onto rigs: a behavior names roles (limb_guess.h), three spine
// joints, a neck and a head, two clavicles; a rig may have one to four
// spine joints, no neck, no clavicles. Each role's values go to the joints
// RoleTargets gives it, each joint taking a share of them (values of roles
// that land on one joint add up), so that the rotation a behavior puts on
// the spine is spread over the rig's spine whatever its joints:
// - spine_01, spine_02, spine_03 one to one when they are three different
//   joints and either the rig's spine is exactly those three or an <alias>
//   gave one of them; otherwise each is spread over the rig's spine, a
//   joint's share its bone's length over the spine's length;
// - neck spread the same way over the joints from the chest to the head
//   (both excluded), onto the head when there are none; head its joint;
// - a clavicle the rig lacks takes nothing (its values are dropped);
// - every other role its joint.
// Shares are linear in the values, so blending key postures and then
// retargeting gives what retargeting the keys and then blending does.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "reach/engine/skeleton.h"
#include "reach/scene/behavior_desc.h"

namespace reach {

struct RoleShare {
  int joint = -1;
  double share = 1;  // of the role's values, in (0, 1]
};

struct RoleTargets {
  std::map<std::string, std::vector<RoleShare>> roles;  // role -> joints; empty: dropped
  // The rig's spine: the joints from the pelvis (excluded) up to the chest
  // (last) that have a bone of their own, and those bones' lengths, m.
  std::vector<int> spine;
  std::vector<double> spine_lengths;
  bool spine_one_to_one = false;  // spine_01..03 map one to one
  std::vector<int> neck;          // the joints between the chest and the head
};

// `roles` as GuessRoles gives them with the aliases applied; `aliased` the
// roles an <alias> named.
RoleTargets RetargetRoles(const Skeleton& skeleton, const std::map<std::string, int>& roles,
                          const std::set<std::string>& aliased = {});

// The behavior with its layout on skeleton joints (a name that is a joint
// stays; a role becomes its joints; "<name>.translation" its joint's) and
// every posture's values shared out. Throws LoadError at the layout joint
// that names neither a joint nor a role (`who` says whose skeleton: the
// character and its asset), that reaches a joint another layout joint names
// directly, or whose type differs from another's on the same joint.
BehaviorDesc RetargetBehavior(const BehaviorDesc& behavior, const Skeleton& skeleton, const RoleTargets& targets,
                              const std::string& who);

}  // namespace reach
