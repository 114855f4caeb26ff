// An immutable joint hierarchy: parents, rest local transforms and names.
// Joints are stored parents-first, so a single forward pass computes model
// space (see pose.h).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reach/engine/transform.h"

namespace reach {

struct JointDef {
  std::string name;  // unique, non-empty
  int parent = -1;   // index of an earlier joint, or -1 for a root
  Transform rest;    // rest transform relative to the parent (model space for a root)
};

class Skeleton {
 public:
  // Validates and freezes the hierarchy. Throws std::invalid_argument naming
  // the offending joint when a parent does not come before its child, a name
  // is empty or repeated, or a rest transform is not finite with a unit
  // rotation. Load time only; nothing on the tick path throws.
  explicit Skeleton(std::vector<JointDef> joints);

  int joint_count() const { return static_cast<int>(parents_.size()); }
  int parent(int joint) const { return parents_[joint]; }
  std::span<const int> parents() const { return parents_; }
  const std::string& name(int joint) const { return names_[joint]; }
  std::span<const std::string> names() const { return names_; }
  const Transform& rest_local(int joint) const { return rest_local_[joint]; }
  const Transform& rest_model(int joint) const { return rest_model_[joint]; }
  std::span<const Transform> rest_local() const { return rest_local_; }
  std::span<const Transform> rest_model() const { return rest_model_; }

  // Index of the joint called `name`, or -1.
  int Find(std::string_view name) const;
  // True when `ancestor` is `joint` or one of its ancestors.
  bool IsAncestor(int ancestor, int joint) const;

 private:
  std::vector<int> parents_;
  std::vector<std::string> names_;
  std::vector<Transform> rest_local_;
  std::vector<Transform> rest_model_;
};

}  // namespace reach
