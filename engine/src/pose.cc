#include "reach/engine/pose.h"

#include "reach/ik/assert.h"

namespace reach {

Pose MakeRestPose(const Skeleton& skeleton) {
  Pose pose;
  pose.local.assign(skeleton.rest_local().begin(), skeleton.rest_local().end());
  pose.model.assign(skeleton.rest_model().begin(), skeleton.rest_model().end());
  return pose;
}

void UpdateModelFrom(const Skeleton& skeleton, int first, Pose* pose) {
  const int n = skeleton.joint_count();
  REACH_ASSERT(static_cast<int>(pose->local.size()) == n &&
                   static_cast<int>(pose->model.size()) == n,
               "pose does not match the skeleton's joint count");
  const std::span<const int> parents = skeleton.parents();
  for (int j = first < 0 ? 0 : first; j < n; ++j) {
    const int p = parents[j];
    pose->model[j] = p < 0 ? pose->local[j] : pose->model[p] * pose->local[j];
  }
}

void UpdateModel(const Skeleton& skeleton, Pose* pose) { UpdateModelFrom(skeleton, 0, pose); }

}  // namespace reach
