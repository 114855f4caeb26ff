#include "reach/engine/default_character.h"

#include <string>
#include <utility>

#include "reach/engine/stance.h"
#include "reach/ik/assert.h"
#include "reach/ik/math.h"
#include "reach/ik/swivel_search.h"

namespace reach {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

struct JointSpecRow {
  const char* name;
  const char* parent;
  Vector3d offset;  // rest translation in the parent, m (x left, y up, z forward)
};

// Right side joints are mirrored to the left (x -> -x).
const JointSpecRow kCentre[] = {
    {"root", nullptr, {0, 0, 0}},
    {"pelvis", "root", {0, 0.95, 0}},
    {"spine_01", "pelvis", {0, 0.08, -0.01}},
    {"spine_02", "spine_01", {0, 0.12, -0.01}},
    {"spine_03", "spine_02", {0, 0.13, 0.0}},
    {"neck", "spine_03", {0, 0.19, 0.0}},
    {"head", "neck", {0, 0.10, 0.02}},
};
const JointSpecRow kRightSide[] = {
    {"clavicle_r", "spine_03", {-0.03, 0.12, 0.03}},
    {"upperarm_r", "clavicle_r", {-0.15, 0.03, -0.03}},
    {"lowerarm_r", "upperarm_r", {-0.29, 0, 0}},
    {"hand_r", "lowerarm_r", {-0.26, 0, 0}},
    {"thigh_r", "pelvis", {-0.09, -0.03, 0}},
    {"calf_r", "thigh_r", {0, -0.43, 0}},
    {"foot_r", "calf_r", {0, -0.42, 0}},
    {"ball_r", "foot_r", {0, -0.05, 0.13}},
};

std::string Mirror(const char* name) {
  std::string s(name);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, "_r") == 0) s.back() = 'l';
  return s;
}

int Index(const std::vector<JointDef>& joints, const std::string& name) {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  REACH_ASSERT(false, "default skeleton: unknown parent");
  return -1;
}

void AddJoint(std::vector<JointDef>* joints, std::string name, const char* parent,
              const Vector3d& offset, bool mirror) {
  JointDef j;
  j.name = std::move(name);
  j.parent = parent == nullptr ? -1 : Index(*joints, mirror ? Mirror(parent) : std::string(parent));
  j.rest.translation = mirror ? Vector3d(-offset.x(), offset.y(), offset.z()) : offset;
  joints->push_back(std::move(j));
}

}  // namespace

std::shared_ptr<const Skeleton> MakeDefaultSkeleton() {
  std::vector<JointDef> joints;
  for (const JointSpecRow& row : kCentre) AddJoint(&joints, row.name, row.parent, row.offset, false);
  for (const JointSpecRow& row : kRightSide) AddJoint(&joints, row.name, row.parent, row.offset, false);
  for (const JointSpecRow& row : kRightSide)
    AddJoint(&joints, Mirror(row.name), row.parent, row.offset, true);
  return std::make_shared<const Skeleton>(std::move(joints));
}

CharacterDef DefaultCharacterDef() {
  CharacterDef def;
  auto limb = [&](LimbKind kind, const char* base, const char* mid, const char* end,
                  const Vector3d& offset) {
    LimbDef& l = def.limbs[static_cast<int>(kind)];
    l.base = base;
    l.mid = mid;
    l.end = end;
    l.end_offset = offset;
  };
  // Palm centre 8.5 cm past the wrist; the sole point under the ankle, on the floor.
  limb(LimbKind::kRightArm, "upperarm_r", "lowerarm_r", "hand_r", {-0.085, 0, 0});
  limb(LimbKind::kLeftArm, "upperarm_l", "lowerarm_l", "hand_l", {0.085, 0, 0});
  limb(LimbKind::kRightLeg, "thigh_r", "calf_r", "foot_r", {0, -0.07, 0.03});
  limb(LimbKind::kLeftLeg, "thigh_l", "calf_l", "foot_l", {0, -0.07, 0.03});
  return def;
}

std::shared_ptr<const Character> MakeDefaultCharacter() {
  return std::make_shared<const Character>(MakeDefaultSkeleton(), DefaultCharacterDef());
}

namespace {

// The relaxed right arm of MakeDefaultInitialPose: 70 deg down from the
// T-pose, 10 deg forward, the elbow bent 15 deg.
LimbConfig RelaxedRightArm() { return RelaxedArmConfig(LimbKind::kRightArm); }

// Where the relaxed hand (palm centre) is in the right shoulder's swing
// plane, for the default character's arm.
Vector2d RelaxedHandSwing() {
  Limb arm = MakeLimb(LimbKind::kRightArm, 0.29, 0.26);
  arm.end_offset = Vector3d(0, 0, 0.085);
  Vector2d swing = Vector2d::Zero();
  double distance = 0;
  const bool ok = TargetSwing(ForwardKinematics(arm, RelaxedRightArm()).effector, &swing, &distance);
  REACH_ASSERT(ok, "relaxed hand swing");
  return swing;
}

}  // namespace

Pose MakeDefaultInitialPose(const Character& character) {
  Pose pose = MakeRestPose(character.skeleton());
  // The left arm is the mirror image ((v0..v6) -> (-v0, v1, -v2, v3, -v4, -v5, v6)).
  const LimbConfig right = RelaxedRightArm();
  LimbConfig left = right;
  left[0] = -left[0];
  ApplyLimbConfig(character, character.limb(LimbKind::kRightArm), right, &pose);
  ApplyLimbConfig(character, character.limb(LimbKind::kLeftArm), left, &pose);
  UpdateModel(character.skeleton(), &pose);
  return pose;
}

std::vector<BodyPartDesc> DefaultBodyParts(const Skeleton& skeleton) {
  std::vector<BodyPartDesc> parts;
  auto capsule = [&](const char* bone, const Vector3d& a, const Vector3d& b, double radius) {
    BodyPartDesc p;
    p.name = bone;
    p.bone = skeleton.Find(bone);
    REACH_ASSERT(p.bone >= 0, "default body parts: not the default skeleton");
    p.shape = PartShape::kCapsule;
    p.a = a;
    p.b = b;
    p.radius = radius;
    parts.push_back(std::move(p));
  };
  // Bone frames are model-aligned (identity rest rotations): x left, y up, z forward.
  capsule("pelvis", {-0.07, 0.0, 0}, {0.07, 0.0, 0}, 0.11);
  capsule("spine_01", {-0.06, 0.06, 0}, {0.06, 0.06, 0}, 0.10);
  capsule("spine_02", {-0.07, 0.07, 0}, {0.07, 0.07, 0}, 0.11);
  capsule("spine_03", {-0.08, 0.09, 0}, {0.08, 0.09, 0}, 0.11);
  capsule("neck", {0, 0.02, 0}, {0, 0.08, 0}, 0.05);
  capsule("head", {0, 0.07, 0.01}, {0, 0.09, 0.01}, 0.095);
  for (const double side : {-1.0, 1.0}) {  // right (x < 0), left
    const bool right = side < 0;
    auto name = [&](const char* base) { return std::string(base) + (right ? "_r" : "_l"); };
    capsule(name("upperarm").c_str(), {side * 0.03, 0, 0}, {side * 0.25, 0, 0}, 0.045);
    capsule(name("lowerarm").c_str(), {side * 0.03, 0, 0}, {side * 0.23, 0, 0}, 0.038);
    capsule(name("hand").c_str(), {side * 0.03, 0, 0}, {side * 0.12, 0, 0}, 0.03);
    capsule(name("thigh").c_str(), {0, -0.05, 0}, {0, -0.38, 0}, 0.07);
    capsule(name("calf").c_str(), {0, -0.04, 0}, {0, -0.36, 0}, 0.05);
    // 5 mm above the floor: standing is not a contact with the ground.
    capsule(name("foot").c_str(), {0, -0.03, 0.0}, {0, -0.03, 0.12}, 0.035);
  }
  return parts;
}

std::shared_ptr<const PostureLayout> DefaultBehaviorLayout(const BehaviorJointNames& names) {
  std::vector<JointSpec> joints = {
      {names.pelvis + ".translation", JointType::kRootTranslation},
      {names.pelvis, JointType::kBall},
      {names.spine[0], JointType::kBall},
      {names.spine[1], JointType::kBall},
      {names.spine[2], JointType::kBall},
      {names.neck, JointType::kBall},
      {names.head, JointType::kBall},
      {names.clavicle_r, JointType::kBall},
      {names.clavicle_l, JointType::kBall},
  };
  std::string error;
  std::shared_ptr<const PostureLayout> layout = PostureLayout::Create(std::move(joints), &error);
  REACH_ASSERT(layout != nullptr, "default behavior layout");
  return layout;
}

namespace {

// One key of the right arm's behavior, in the right shoulder's swing plane
// (x: sx > 0 lowers the arm; y: sy > 0 brings it forward). Spine values are
// per spine joint; canonical joint frames (character.h): x forward, y left,
// z up for the spine, so sy > 0 leans forward, sx > 0 bends to the right,
// twist > 0 turns the chest to the left (right shoulder forward). The right
// clavicle: sx < 0 raises it, sy > 0 draws it forward.
constexpr int kRelaxedKey = -2;

struct RightKey {
  Vector2d swing;
  Vector3d pelvis_translation;  // body frame (x left, y up, z forward), m
  Vector3d pelvis;              // (sx, sy, twist)
  Vector3d spine;               // each of the three spine joints
  Vector3d head;                // neck and head each
  Vector3d clavicle;            // right clavicle
  // kRelaxedKey: a key at the relaxed hand's swing. >= 0: not a new key but
  // the posture of this frame key (SwingTriangulation
  // order: 0 (-x,-y) high behind, 1 (+x,-y) low behind, 2 (+x,+y) low in
  // front, 3 (-x,+y) high in front), so that swings beyond the keys keep
  // bending the same way instead of blending back to neutral.
  int frame = -1;
};

const RightKey kRightKeys[] = {
    // Side, horizontal: the arm alone.
    {{0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
    // Forward: lean in a little, turn the right shoulder forward.
    {{0, Deg(90)}, {0, -0.02, -0.03}, {0, 0.05, 0.04}, {0, 0.07, 0.07}, {0, -0.04, 0.0}, {0, 0.15, 0}},
    // Across the body (forward-left).
    {{0, Deg(125)}, {0, -0.02, -0.03}, {0, 0.05, 0.08}, {0, 0.07, 0.14}, {0, -0.04, 0.05}, {0, 0.22, 0}},
    // Behind: turn the right shoulder back.
    {{0, Deg(-75)}, {0, 0, 0}, {0, 0, -0.06}, {0, 0, -0.12}, {0, 0, -0.05}, {0, -0.10, 0}},
    // The relaxed hand of MakeDefaultInitialPose (swing set below): the body
    // at rest, so a reach that starts from the relaxed arm starts from p_init.
    {{0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, kRelaxedKey},
    // Low at the side, beyond the hanging arm: bend to the right, drop the
    // pelvis (the knees bend).
    {{Deg(98), 0}, {-0.04, -0.12, -0.03}, {0.05, 0.04, 0}, {0.10, 0.05, 0}, {-0.05, 0, 0}, {0.05, 0, 0}},
    // Low in front: hips back and down, lean forward.
    {{Deg(55), Deg(60)}, {0, -0.14, -0.08}, {0, 0.14, 0.04}, {0.02, 0.16, 0.05}, {0, -0.10, 0}, {0, 0.15, 0}},
    // High at the side: raise the clavicle, bend a little to the left.
    {{Deg(-75), 0}, {0, 0, 0}, {0, 0, 0}, {-0.03, 0, 0}, {0, 0, 0}, {-0.30, 0, 0}},
    // High in front: raise and draw the clavicle forward, lean back a little.
    {{Deg(-55), Deg(60)}, {0, 0, 0.01}, {0, 0, 0.02}, {0, -0.02, 0.05}, {0, 0.03, 0}, {-0.25, 0.12, 0}},
    // The frame keys.
    {{0, 0}, {0, 0, 0}, {0, 0, -0.06}, {-0.03, 0, -0.12}, {0, 0, -0.05}, {-0.25, -0.10, 0}, 0},
    {{0, 0}, {-0.04, -0.14, -0.02}, {0.05, 0.04, -0.04}, {0.10, 0.05, -0.08}, {-0.05, 0, 0}, {0.05, -0.05, 0}, 1},
    {{0, 0}, {0, -0.16, -0.09}, {0, 0.16, 0.06}, {0.03, 0.18, 0.08}, {0, -0.10, 0}, {0, 0.18, 0}, 2},
    {{0, 0}, {0, 0, 0.01}, {0, 0, 0.04}, {-0.02, -0.02, 0.08}, {0, 0.03, 0}, {-0.25, 0.18, 0}, 3},
};

}  // namespace

std::shared_ptr<const BodyBehavior> MakeDefaultBehavior(
    LimbKind arm, const std::shared_ptr<const PostureLayout>& layout,
    const BehaviorJointNames& names) {
  REACH_ASSERT(arm == LimbKind::kRightArm || arm == LimbKind::kLeftArm, "behavior of an arm");
  REACH_ASSERT(layout != nullptr, "behavior layout");
  const bool left = arm == LimbKind::kLeftArm;
  Posture neutral(layout);
  for (int j = 0; j < layout->joint_count(); ++j) {
    if (layout->type(j) == JointType::kRootTranslation)
      neutral.SetTranslation(j, Vector3d::Zero());
    else
      neutral.SetBall(j, Vector2d::Zero(), 0);
  }
  auto behavior = std::make_shared<BodyBehavior>(DefaultLimits(arm).base_swing, neutral,
                                                 DefaultSearch(arm));
  // The mirror image in the sagittal plane: (sx, sy, twist) -> (-sx, sy, -twist)
  // for every ball joint in its canonical frame, x -> -x for translations,
  // and the two clavicles swap.
  const double m = left ? -1 : 1;
  auto ball = [&](Posture* p, const std::string& name, const Vector3d& v) {
    p->SetBall(layout->Find(name), Vector2d(m * v.x(), v.y()), m * v.z());
  };
  for (const RightKey& key : kRightKeys) {
    Posture p(layout);
    p.SetTranslation(layout->Find(names.pelvis + ".translation"),
                     Vector3d(m * key.pelvis_translation.x(), key.pelvis_translation.y(),
                              key.pelvis_translation.z()));
    ball(&p, names.pelvis, key.pelvis);
    for (const std::string& spine : names.spine) ball(&p, spine, key.spine);
    ball(&p, names.neck, key.head);
    ball(&p, names.head, key.head);
    ball(&p, left ? names.clavicle_l : names.clavicle_r, key.clavicle);
    ball(&p, left ? names.clavicle_r : names.clavicle_l, Vector3d::Zero());
    if (key.frame >= 0) {
      // The mirror swaps the frame's left and right columns.
      constexpr KeyId kMirroredFrame[4] = {1, 0, 3, 2};
      const KeyId frame = left ? kMirroredFrame[key.frame] : key.frame;
      const BehaviorEditStatus set = behavior->SetPosture(frame, p);
      REACH_ASSERT(set == BehaviorEditStatus::kOk, "default behavior frame key");
      continue;
    }
    const Vector2d swing = key.frame == kRelaxedKey ? RelaxedHandSwing() : key.swing;
    const AddKeyResult added = behavior->AddKey(Vector2d(m * swing.x(), swing.y()), p);
    REACH_ASSERT(added.status == BehaviorEditStatus::kOk, "default behavior key");
  }
  return behavior;
}

ByHand<std::shared_ptr<const BodyBehavior>> MakeDefaultBehaviors(
    const BehaviorJointNames& names) {
  const std::shared_ptr<const PostureLayout> layout = DefaultBehaviorLayout(names);
  ByHand<std::shared_ptr<const BodyBehavior>> behaviors;
  behaviors[Hand::kRight] = MakeDefaultBehavior(LimbKind::kRightArm, layout, names);
  behaviors[Hand::kLeft] = MakeDefaultBehavior(LimbKind::kLeftArm, layout, names);
  return behaviors;
}

CharacterSetup MakeDefaultCharacterSetup() {
  CharacterSetup setup;
  setup.character = MakeDefaultCharacter();
  setup.initial_pose = MakeDefaultInitialPose(*setup.character);
  setup.behaviors = MakeDefaultBehaviors();
  setup.parts = DefaultBodyParts(setup.character->skeleton());
  return setup;
}

}  // namespace reach
