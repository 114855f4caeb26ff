// A second rig for the engine tests, built in code with conventions unlike
// the default character's: z-up model space facing +y (so the character's
// left is -x), Mixamo-like names with the hips as the root, every bone along
// its joint's local +y (legs: local -x) with an arbitrary roll, an A-pose
// with bent elbows and knees, other proportions (about 1.62 m), a twist bone
// inside the right arm's chain, and hand and foot end offsets in those local
// axes.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/character.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/default_character.h"
#include "reach/engine/skeleton.h"
#include "reach/ik/math.h"

namespace reach::test {

struct TestRig {
  std::shared_ptr<const Skeleton> skeleton;
  CharacterDef def;
  std::shared_ptr<const Character> character;
  BehaviorJointNames behavior_names;
  std::vector<BodyPartDesc> parts;  // capsules fitted from the skeleton, radii by bone
};

inline TestRig MakeTestRig() {
  using Eigen::AngleAxisd;
  using Eigen::Quaterniond;
  using Eigen::Vector3d;
  // Model axes: up = +z, forward = +y, left = up x forward = -x.
  const Vector3d up = Vector3d::UnitZ(), forward = Vector3d::UnitY(), left = -Vector3d::UnitX();
  struct Row {
    std::string name;
    std::string parent;
    Vector3d position;  // model space, rest
    double roll;        // about the bone, rad
    bool leg;           // bone along local -x instead of +y
  };
  auto body = [&](double l, double u, double f) { return Vector3d(l * left + u * up + f * forward); };
  // Right side is -left. A-pose: arms 40 deg below horizontal, elbows bent
  // 10 deg forward; knees bent 4 deg.
  const double a = Deg(40);
  const Vector3d shoulder_r = body(-0.16, 1.33, -0.01);
  const Vector3d arm_dir_r = body(-std::cos(a), -std::sin(a), 0).normalized();
  const Vector3d fore_dir_r =
      (AngleAxisd(Deg(10), Vector3d(arm_dir_r.cross(forward)).normalized()) * arm_dir_r).normalized();
  const Vector3d elbow_r = shoulder_r + 0.27 * arm_dir_r;
  const Vector3d wrist_r = elbow_r + 0.24 * fore_dir_r;
  const Vector3d hip_r = body(-0.085, 0.84, 0.0);
  const Vector3d knee_r = hip_r + body(0, -0.40, 0.014);
  const Vector3d ankle_r = knee_r + body(0, -0.375, -0.012);
  auto mirror = [&](const Vector3d& p) { return Vector3d(p - 2 * p.dot(left) * left); };
  std::vector<Row> rows = {
      {"Hips", "", body(0, 0.88, 0), 0.3, false},
      {"Spine", "Hips", body(0, 0.97, -0.01), -0.7, false},
      {"Spine1", "Spine", body(0, 1.08, -0.015), 1.1, false},
      {"Spine2", "Spine1", body(0, 1.19, -0.01), 0.2, false},
      {"Neck", "Spine2", body(0, 1.36, 0.0), -0.4, false},
      {"Head", "Neck", body(0, 1.45, 0.02), 2.0, false},
  };
  for (int side = 0; side < 2; ++side) {
    const bool r = side == 0;
    const std::string s = r ? "Right" : "Left";
    auto p = [&](const Vector3d& v) { return r ? v : mirror(v); };
    rows.push_back({s + "Shoulder", "Spine2", p(body(-0.03, 1.30, 0.02)), r ? 0.5 : -2.5, false});
    rows.push_back({s + "Arm", s + "Shoulder", p(shoulder_r), r ? -1.2 : 0.9, false});
    if (r) {
      // A twist bone inside the chain, a third of the way down the upper arm.
      rows.push_back({s + "ArmTwist", s + "Arm", p(shoulder_r + 0.09 * arm_dir_r), 2.2, false});
      rows.push_back({s + "ForeArm", s + "ArmTwist", p(elbow_r), 0.4, false});
    } else {
      rows.push_back({s + "ForeArm", s + "Arm", p(elbow_r), -0.8, false});
    }
    rows.push_back({s + "Hand", s + "ForeArm", p(wrist_r), r ? 1.7 : -0.3, false});
    rows.push_back({s + "HandIndex1", s + "Hand", p(wrist_r + 0.09 * fore_dir_r), 0.1, false});
    rows.push_back({s + "UpLeg", "Hips", p(hip_r), r ? 0.6 : -1.9, true});
    rows.push_back({s + "Leg", s + "UpLeg", p(knee_r), r ? -2.8 : 1.3, true});
    rows.push_back({s + "Foot", s + "Leg", p(ankle_r), r ? 0.9 : 2.4, true});
    rows.push_back({s + "ToeBase", s + "Foot", p(ankle_r + body(0, -0.025, 0.13)), 0.0, true});
  }

  // Rest model rotations: the local bone axis onto the direction to the
  // first child (leaves continue the parent's bone), then the roll.
  const int n = static_cast<int>(rows.size());
  std::vector<Quaterniond> model_rot(n);
  auto index = [&](const std::string& name) {
    for (int i = 0; i < n; ++i)
      if (rows[i].name == name) return i;
    return -1;
  };
  for (int i = 0; i < n; ++i) {
    Vector3d dir = up;
    int child = -1;
    for (int c = 0; c < n && child < 0; ++c)
      if (rows[c].parent == rows[i].name) child = c;
    // The spine's first child is the next spine joint, the chest's the neck.
    if (rows[i].name == "Hips") child = index("Spine");
    if (rows[i].name == "Spine2") child = index("Neck");
    if (child >= 0) {
      dir = (rows[child].position - rows[i].position).normalized();
    } else if (!rows[i].parent.empty()) {
      dir = (rows[i].position - rows[index(rows[i].parent)].position).normalized();
    }
    const Vector3d axis = rows[i].leg ? Vector3d(-Vector3d::UnitX()) : Vector3d(Vector3d::UnitY());
    model_rot[i] = Quaterniond::FromTwoVectors(axis, dir) * Quaterniond(AngleAxisd(rows[i].roll, axis));
  }
  std::vector<JointDef> joints;
  for (int i = 0; i < n; ++i) {
    JointDef j;
    j.name = rows[i].name;
    j.parent = rows[i].parent.empty() ? -1 : index(rows[i].parent);
    if (j.parent < 0) {
      j.rest.translation = rows[i].position;
      j.rest.rotation = model_rot[i];
    } else {
      const Quaterniond inv = model_rot[j.parent].conjugate();
      j.rest.translation = inv * (rows[i].position - rows[j.parent].position);
      j.rest.rotation = (inv * model_rot[i]).normalized();
    }
    joints.push_back(std::move(j));
  }

  TestRig rig;
  rig.skeleton = std::make_shared<const Skeleton>(std::move(joints));
  rig.def.up = up;
  rig.def.forward = forward;
  auto limb = [&](LimbKind kind, const std::string& s, bool arm) {
    LimbDef& l = rig.def.limbs[static_cast<int>(kind)];
    if (arm) {
      l.base = s + "Arm";
      l.mid = s + "ForeArm";
      l.end = s + "Hand";
      l.end_offset = Eigen::Vector3d(0, 0.075, 0);  // palm centre along the bone (+y)
    } else {
      l.base = s + "UpLeg";
      l.mid = s + "Leg";
      l.end = s + "Foot";
      // The sole, under the ankle: the leg bone is local -x, so "down the
      // shin" is -x; rest foot rotation maps model down approximately there.
      const Eigen::Quaterniond foot = model_rot[index(l.end)];
      l.end_offset = foot.conjugate() * Vector3d(body(0, -0.065, 0.025));
    }
  };
  limb(LimbKind::kRightArm, "Right", true);
  limb(LimbKind::kLeftArm, "Left", true);
  limb(LimbKind::kRightLeg, "Right", false);
  limb(LimbKind::kLeftLeg, "Left", false);
  rig.character = std::make_shared<const Character>(rig.skeleton, rig.def);
  rig.behavior_names.pelvis = "Hips";
  rig.behavior_names.spine[0] = "Spine";
  rig.behavior_names.spine[1] = "Spine1";
  rig.behavior_names.spine[2] = "Spine2";
  rig.behavior_names.neck = "Neck";
  rig.behavior_names.head = "Head";
  rig.behavior_names.clavicle_r = "RightShoulder";
  rig.behavior_names.clavicle_l = "LeftShoulder";

  // Collision capsules: fitted bone to child, radii chosen per bone.
  const Skeleton& sk = *rig.skeleton;
  std::vector<double> radii(sk.joint_count(), 0.0);
  auto radius = [&](const std::string& suffix, double r) {
    for (int j = 0; j < sk.joint_count(); ++j)
      if (sk.name(j).size() >= suffix.size() &&
          sk.name(j).compare(sk.name(j).size() - suffix.size(), suffix.size(), suffix) == 0)
        radii[j] = r;
  };
  radius("Hips", 0.11);
  radius("Spine", 0.10);
  radius("Spine1", 0.11);
  radius("Spine2", 0.11);
  radius("Neck", 0.045);
  radius("Head", 0.09);
  radius("Shoulder", 0.03);
  radius("Arm", 0.04);
  radius("ArmTwist", 0.04);
  radius("ForeArm", 0.034);
  radius("Hand", 0.028);
  radius("HandIndex1", 0.012);
  radius("UpLeg", 0.065);
  radius("Leg", 0.048);
  radius("Foot", 0.03);
  radius("ToeBase", 0.02);
  std::vector<Eigen::Isometry3d> rest_ms(sk.joint_count());
  for (int j = 0; j < sk.joint_count(); ++j) rest_ms[j] = sk.rest_model(j).ToIsometry();
  SkeletonCapsuleFit fit;
  fit.radii = radii;
  fit.max_radius = 0.2;
  rig.parts = FitCapsulesFromSkeleton(sk.parents(), rest_ms, sk.names(), fit);
  return rig;
}

}  // namespace reach::test
