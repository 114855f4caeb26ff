// Scratch space for one skeleton: local and model-space transforms of every
// joint. Sized once (MakeRestPose); updating it never allocates.
#pragma once

#include <vector>

#include "reach/engine/skeleton.h"
#include "reach/engine/transform.h"

namespace reach {

struct Pose {
  std::vector<Transform> local;  // relative to the parent (model space for a root)
  std::vector<Transform> model;  // the character's model space
};

// The skeleton's rest pose, local and model.
Pose MakeRestPose(const Skeleton& skeleton);

// model[j] = model[parent(j)] * local[j] for every joint (one forward pass,
// parents come first). REACH_ASSERT: the pose has the skeleton's joint count.
void UpdateModel(const Skeleton& skeleton, Pose* pose);

// The same for the joints from `first` on (joints before `first` are taken as
// up to date): cheap refresh after editing joint `first` and later ones.
void UpdateModelFrom(const Skeleton& skeleton, int first, Pose* pose);

}  // namespace reach
