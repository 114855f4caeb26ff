// A Character says which joints of a skeleton form each limb, and maps the
// rig's joint axes onto the paper's canonical frames (ik/limb.h) once, from the
// rest pose. With it the IK works on rigs with any bone axis convention, any
// bone lengths and a hand or foot end offset; the solver never sees rig axes.
//
// Every joint j gets a canonical joint frame, and its local rotation is
//   local_j.rotation = pre_j * Q_j * post_j
// where Q_j is the joint's rotation in canonical terms:
// - limb joints (base, mid, end of each limb): the limb configuration's
//   rotations (ik/limb.h). Base: Q = q(v0,v1,0) q(0,0,v2) relative to the
//   limb's canonical base frame, which is fixed to the base's parent joint
//   (clavicle, pelvis) with the axes of CanonicalAxes(kind) in the rest pose;
//   mid: Q = q(0,v3,0) q(0,0,v4) relative to the base joint's canonical frame;
//   end: Q = q(v5,v6,0) relative to the mid's. Q = identity everywhere is the
//   zero posture (T-pose arm, straight leg), not the rest pose.
// - every other joint: the rotation relative to its rest rotation, expressed
//   in a rest frame K_j with z along the bone (toward the child that best
//   continues the parent's bone; a leaf continues its parent's bone; the root
//   points up), x the body forward made orthogonal to z (body down when z is
//   within 25 deg of forward or back), y = z x x. Q = identity is the rest.
//   So a spine bone swings about forward (x) and left (y) and twists about
//   its bone, the same on every rig.
//
// The rest pose of a limb maps to the canonical configuration with base twist
// v2 = 0 (the swing that turns +z onto the upper bone), the mid frame turned
// minimally onto the lower bone and a neutral end swing (v5 = v6 = 0).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/pose.h"
#include "reach/engine/skeleton.h"
#include "reach/engine/transform.h"
#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/posture.h"
#include "reach/ik/solve.h"

namespace reach {

struct LimbDef {
  std::string base, mid, end;  // joint names: shoulder/hip, elbow/knee, wrist/ankle
  // Effector (palm centre, sole) in the end joint's rig frame, m.
  Eigen::Vector3d end_offset = Eigen::Vector3d::Zero();
  std::optional<LimbLimits> limits;  // DefaultLimits(kind) when not given
};

struct CharacterDef {
  std::array<LimbDef, 4> limbs;  // indexed by LimbKind (right arm, left arm, right leg, left leg)
  // The character's up and forward in model space (unit, orthogonal). The
  // body frame is x = left = up x forward, y = up, z = forward.
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();
};

// The canonical <-> rig mapping of one joint: local = pre * Q * post.
struct JointFrame {
  Eigen::Quaterniond pre = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond post = Eigen::Quaterniond::Identity();
};

struct LimbAdapter {
  LimbKind kind = LimbKind::kRightArm;
  int base = -1, mid = -1, end = -1;  // joint indices
  int frame_parent = -1;              // parent(base): carries the canonical base frame
  Transform parent_from_frame;        // the canonical base frame in frame_parent's space
  // The joints from base to end, parents first. Joints strictly between base
  // and mid or mid and end are held at their rest local transforms.
  std::vector<int> chain;
  // The base and every joint below it (chain, fingers, toes), parents first.
  std::vector<int> subtree;
  // Canonical joint frame -> rig joint frame: R_rig = R_canonical * x_to_rig
  // (model-space rotations).
  Eigen::Quaterniond base_to_rig = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond mid_to_rig = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond end_to_rig = Eigen::Quaterniond::Identity();
  // upper, lower and end_offset (in the canonical end frame) from the rest
  // pose; the limits from the definition.
  Limb limb;
};

class Character {
 public:
  // Throws std::invalid_argument naming the joint or limb when a joint name
  // is unknown, a limb's joints are not a chain (end below mid below base), a
  // bone has zero length, the limb is folded back on itself at rest, up and
  // forward are not orthogonal unit vectors, or limits are malformed.
  Character(std::shared_ptr<const Skeleton> skeleton, const CharacterDef& def);

  const Skeleton& skeleton() const { return *skeleton_; }
  const std::shared_ptr<const Skeleton>& shared_skeleton() const { return skeleton_; }
  const LimbAdapter& limb(LimbKind kind) const { return limbs_[static_cast<int>(kind)]; }
  // Columns: the body frame's left, up, forward in model space.
  const Eigen::Matrix3d& body_axes() const { return body_axes_; }
  const JointFrame& frame(int joint) const { return frames_[joint]; }
  // The limb a joint is the base, mid or end of; the returned pointer is
  // null for other joints. *role (when given) is 0, 1, 2 for base, mid, end.
  const LimbAdapter* LimbOf(int joint, int* role = nullptr) const;

 private:
  std::shared_ptr<const Skeleton> skeleton_;
  std::array<LimbAdapter, 4> limbs_;
  Eigen::Matrix3d body_axes_ = Eigen::Matrix3d::Identity();
  std::vector<JointFrame> frames_;
};

// --- Tick-path functions: no allocation, no throw. ---

// The limb's canonical base frame in model space. pose.model of frame_parent
// must be current.
Transform LimbBaseFrame(const LimbAdapter& limb, const Pose& pose);

// The limb goal of an effector position `p_ms` and a canonical end-frame
// orientation `q_ms` (both model space) in the limb base frame `base_ms`
// (LimbBaseFrame). The orientation is renormalized against rounding.
LimbGoal LimbGoalInFrame(const Transform& base_ms, const Eigen::Vector3d& p_ms,
                         const Eigen::Quaterniond& q_ms, bool has_orientation,
                         bool for_effector);

// Writes `config` into the local rotations of the limb's base, mid and end
// (the joints between them back to rest), then refreshes pose.model of the
// base's whole subtree (chain, fingers, toes). pose.model of frame_parent
// must be current.
void ApplyLimbConfig(const Character& character, const LimbAdapter& limb,
                     const LimbConfig& config, Pose* pose);

// The model-space transforms `config` gives the limb's chain joints (one per
// entry of limb.chain, same order), without touching the pose: for testing a
// candidate configuration. pose.model of frame_parent must be current.
// REACH_ASSERT: out has limb.chain.size() entries.
void LimbChainModel(const Character& character, const LimbAdapter& limb, const LimbConfig& config,
                    const Pose& pose, std::span<Transform> out);
// The same from the frame parent's model transform alone (a predicted pose).
void LimbChainModel(const Character& character, const LimbAdapter& limb, const LimbConfig& config,
                    const Transform& frame_parent_ms, std::span<Transform> out);

// The limb's configuration in `pose` (the inverse of ApplyLimbConfig, up to
// the canonical model: a mid rotation that is not a pure flexion and twist is
// projected onto one).
LimbConfig ReadLimbConfig(const Character& character, const LimbAdapter& limb, const Pose& pose);

// Where the limb's end is in `pose`, in model space (pose.model current).
struct LimbEnd {
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();       // mid joint position
  Eigen::Vector3d end = Eigen::Vector3d::Zero();       // end joint position
  Eigen::Vector3d effector = Eigen::Vector3d::Zero();  // end + orientation * limb.end_offset
  // The canonical end frame (z along the hand or foot in the zero posture),
  // not the rig's end joint frame: what reach targets' orientations mean.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};
LimbEnd ReadLimbEnd(const LimbAdapter& limb, const Pose& pose);

// Maps postures of one layout to and from poses of one character, for the
// joints the layout names (paper "Body Control": the joints a behavior
// controls). Value meanings, per joint type:
//   kRootTranslation  displacement from the rest translation, in the body
//                     frame (x left, y up, z forward), m
//   kBall             Q = q(sx, sy, 0) q(0, 0, twist) in the joint's canonical frame
//   kEuler2           Q = q(0, flexion, 0) q(0, 0, twist)  (a limb's mid joint: v3, v4)
//   kHinge            Q = q(0, angle, 0)
// where Q is the canonical rotation of the file comment (for a limb base,
// (sx, sy, twist) = (v0, v1, v2); for a limb end, (v5, v6) and a twist the
// 7-DOF model keeps at 0).
class PostureBinding {
 public:
  // Layout joints name skeleton joints; a kRootTranslation joint may also be
  // called "<joint>.translation", so that one skeleton joint can carry both a
  // translation and a rotation (a rig whose pelvis is its root). Throws
  // std::invalid_argument naming the layout joint when the skeleton has no
  // such joint.
  PostureBinding(std::shared_ptr<const Character> character,
                 std::shared_ptr<const PostureLayout> layout);

  const std::shared_ptr<const PostureLayout>& layout() const { return layout_; }
  // Skeleton joint of layout joint i.
  int joint(int i) const { return joints_[i]; }

  // Writes the joints `posture` sets into pose.local (others untouched); the
  // caller runs UpdateModel. REACH_ASSERT: the posture has this layout.
  void Apply(const Posture& posture, Pose* pose) const;
  // Reads every layout joint from pose.local into *posture (all set).
  void Read(const Pose& pose, Posture* posture) const;

 private:
  std::shared_ptr<const Character> character_;
  std::shared_ptr<const PostureLayout> layout_;
  std::vector<int> joints_;
  std::vector<Eigen::Matrix3d> translation_axes_;  // body frame -> parent space, per layout joint
};

}  // namespace reach
