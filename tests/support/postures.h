// Posture layouts and random postures shared by the behavior and posture
// tests and the behavior benchmark.
//
// Header-only.
#pragma once

#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "reach/ik/posture.h"

namespace reach::testing {

// A realistic body: 20 joints, 52 values.
inline std::shared_ptr<const PostureLayout> BodyLayout() {
  std::vector<JointSpec> joints = {{"root", JointType::kRootTranslation}};
  for (const char* ball : {"pelvis", "spine1", "spine2", "spine3", "neck", "head", "l_clavicle",
                           "l_shoulder", "l_wrist", "r_clavicle", "r_shoulder", "r_wrist",
                           "l_hip", "l_ankle", "r_hip", "r_ankle"}) {
    joints.push_back({ball, JointType::kBall});
  }
  joints.push_back({"l_elbow", JointType::kEuler2});
  joints.push_back({"r_elbow", JointType::kEuler2});
  joints.push_back({"l_knee", JointType::kHinge});
  return PostureLayout::Create(std::move(joints));
}

// A posture with every value uniform in [-1, 1) and each joint set with
// probability `p_set` (the others left unset).
inline Posture RandomPosture(const std::shared_ptr<const PostureLayout>& layout,
                             std::mt19937_64& rng, double p_set = 1.0) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::bernoulli_distribution set(p_set);
  Posture p(layout);
  for (int j = 0; j < layout->joint_count(); ++j) {
    if (!set(rng)) continue;
    std::vector<double> v(static_cast<size_t>(layout->size(j)));
    for (double& x : v) x = value(rng);
    p.SetValues(j, v);
  }
  return p;
}

}  // namespace reach::testing
