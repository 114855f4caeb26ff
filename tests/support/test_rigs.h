// Human rigs built for the retargeting tests, with the built-in character's
// proportions and Mixamo/CMU-style names (so that limbs and roles are
// guessed, not named): one to four spine joints between the hips and the
// chest, with or without clavicles and a neck, standing in a T-pose, an
// A-pose or with the legs apart. Written as BVH (a skeleton without a mesh)
// for scenes to load.
//
// Header-only.
#pragma once

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/skeleton.h"
#include "reach/scene/export.h"

namespace reach::testing {

struct RigShape {
  int spine = 3;           // joints from the hips (excluded) to the chest (included), 1..4
  bool clavicles = true;   // shoulders hang from clavicles, else from the chest
  bool neck = true;        // the head hangs from a neck, else from the chest
  double arms_down = 0;    // rad below the horizontal at rest: 0 T-pose, ~0.8 A-pose
  double legs_apart = 0;   // rad each thigh turns out at rest
  bool elbows = true;      // false: the hand hangs from the upper arm (no forearm joint)
};

// Joints parents first; x left, y up, z forward, m.
inline std::vector<JointDef> MakeHumanRig(const RigShape& shape) {
  std::vector<JointDef> j;
  auto add = [&](const std::string& name, const std::string& parent, const Eigen::Vector3d& offset) {
    int p = -1;
    for (size_t i = 0; i < j.size(); ++i)
      if (j[i].name == parent) p = static_cast<int>(i);
    j.push_back({name, p, Transform{offset, Eigen::Quaterniond::Identity()}});
  };
  add("Hips", "", Eigen::Vector3d(0, 0.95, 0));
  // The built-in character's 0.33 m from the pelvis to the chest, cut in `spine` bones.
  const double lengths[4][4] = {{0.33}, {0.12, 0.21}, {0.08, 0.12, 0.13}, {0.08, 0.08, 0.08, 0.09}};
  std::string parent = "Hips";
  for (int i = 0; i < shape.spine; ++i) {
    const std::string name = i == 0 ? "Spine" : "Spine" + std::to_string(i);
    add(name, parent, Eigen::Vector3d(0, lengths[shape.spine - 1][i], 0));
    parent = name;
  }
  const std::string chest = parent;
  if (shape.neck) {
    add("Neck", chest, Eigen::Vector3d(0, 0.19, 0));
    add("Head", "Neck", Eigen::Vector3d(0, 0.10, 0.02));
  } else {
    add("Head", chest, Eigen::Vector3d(0, 0.29, 0.02));
  }
  add("HeadTop_End", "Head", Eigen::Vector3d(0, 0.18, 0));
  for (const double side : {-1.0, 1.0}) {
    const std::string s = side < 0 ? "Right" : "Left";
    const Eigen::Vector3d down(0, -std::sin(shape.arms_down), 0);
    const Eigen::Vector3d out(side * std::cos(shape.arms_down), 0, 0);
    std::string shoulder_parent = chest;
    Eigen::Vector3d at(side * 0.03, 0.12, 0.03);
    if (shape.clavicles) {
      add(s + "Shoulder", chest, at);
      shoulder_parent = s + "Shoulder";
      at = Eigen::Vector3d(side * 0.15, 0.03, -0.03);
    } else {
      at += Eigen::Vector3d(side * 0.15, 0.03, -0.03);
    }
    add(s + "Arm", shoulder_parent, at);
    if (shape.elbows) {
      add(s + "ForeArm", s + "Arm", 0.29 * (out + down));
      add(s + "Hand", s + "ForeArm", 0.26 * (out + down));
    } else {
      add(s + "Hand", s + "Arm", 0.55 * (out + down));
    }
    add(s + "HandMiddle1", s + "Hand", 0.09 * (out + down));
    const Eigen::Vector3d leg = Eigen::AngleAxisd(side * shape.legs_apart, Eigen::Vector3d::UnitZ()) *
                                Eigen::Vector3d(0, -1, 0);
    add(s + "UpLeg", "Hips", Eigen::Vector3d(side * 0.09, -0.03, 0));
    add(s + "Leg", s + "UpLeg", 0.43 * leg);
    add(s + "Foot", s + "Leg", 0.42 * leg);
    add(s + "ToeBase", s + "Foot", Eigen::Vector3d(0, -0.05, 0.13));
  }
  return j;
}

// The rig's rest pose as a one-frame BVH at `path`.
inline void SaveRigBvh(const std::vector<JointDef>& joints, const std::string& path) {
  Motion m;
  m.skeleton = std::make_shared<const Skeleton>(joints);
  m.frames.emplace_back(m.skeleton->rest_local().begin(), m.skeleton->rest_local().end());
  SaveBvh(m, path);
}

}  // namespace reach::testing
