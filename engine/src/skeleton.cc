#include "reach/engine/skeleton.h"

#include <stdexcept>
#include <unordered_set>

#include "reach/ik/math.h"

namespace reach {
namespace {

std::string JointLabel(const JointDef& joint, size_t index) {
  return "joint " + std::to_string(index) + " '" + joint.name + "'";
}

}  // namespace

Skeleton::Skeleton(std::vector<JointDef> joints) {
  if (joints.empty()) throw std::invalid_argument("skeleton: no joints");
  std::unordered_set<std::string_view> seen;
  for (size_t i = 0; i < joints.size(); ++i) {
    const JointDef& joint = joints[i];
    if (joint.name.empty()) throw std::invalid_argument("skeleton: joint " + std::to_string(i) + " has no name");
    if (!seen.insert(joint.name).second)
      throw std::invalid_argument("skeleton: " + JointLabel(joint, i) + ": name used twice");
    if (joint.parent < -1 || joint.parent >= static_cast<int>(i))
      throw std::invalid_argument("skeleton: " + JointLabel(joint, i) + ": parent " +
                                  std::to_string(joint.parent) +
                                  " must be -1 or an earlier joint");
    if (!IsFinite(joint.rest.translation) || !IsUnit(joint.rest.rotation))
      throw std::invalid_argument("skeleton: " + JointLabel(joint, i) +
                                  ": rest transform must be finite with a unit rotation");
  }
  parents_.reserve(joints.size());
  names_.reserve(joints.size());
  rest_local_.reserve(joints.size());
  rest_model_.reserve(joints.size());
  for (JointDef& joint : joints) {
    parents_.push_back(joint.parent);
    names_.push_back(std::move(joint.name));
    Transform rest = joint.rest;
    rest.rotation.normalize();
    rest_local_.push_back(rest);
    rest_model_.push_back(joint.parent < 0 ? rest : rest_model_[joint.parent] * rest);
  }
}

int Skeleton::Find(std::string_view name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (names_[j] == name) return j;
  return -1;
}

bool Skeleton::IsAncestor(int ancestor, int joint) const {
  for (int j = joint; j >= 0; j = parents_[j])
    if (j == ancestor) return true;
  return false;
}

}  // namespace reach
