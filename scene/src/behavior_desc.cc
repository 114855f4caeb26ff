#include "reach/scene/behavior_desc.h"

#include <map>

#include "reach/ik/math.h"
#include "reach/scene/limb_guess.h"
#include "reach/scene/scene_desc.h"

namespace reach {

const char* ToString(AngleUnit unit) {
  return unit == AngleUnit::kDegrees ? "degrees" : "radians";
}

const char* ToString(UpAxis axis) { return axis == UpAxis::kY ? "y" : "z"; }

const char* ToString(PartFit fit) {
  switch (fit) {
    case PartFit::kDefault: return "default";
    case PartFit::kSkeleton: return "skeleton";
    case PartFit::kMesh: return "mesh";
    case PartFit::kNone: return "none";
  }
  return "?";
}

double ToRadians(double angle, AngleUnit unit) {
  return unit == AngleUnit::kDegrees ? Deg(angle) : angle;
}

namespace {

void MirrorValues(const std::map<std::string, JointType>& types, JointValuesDesc* v) {
  const auto it = types.find(v->joint);
  v->joint = MirrorJointName(v->joint);
  if (it == types.end()) return;  // not in the layout: left for the checks to report
  std::vector<double>& x = v->values;
  switch (it->second) {
    case JointType::kRootTranslation:
      if (!x.empty()) x[0] = -x[0];
      break;
    case JointType::kBall:
      if (x.size() == 3) {
        x[0] = -x[0];
        x[2] = -x[2];
      }
      break;
    case JointType::kEuler2:
      if (x.size() == 2) x[1] = -x[1];
      break;
    case JointType::kHinge:
      break;
  }
}

}  // namespace

BehaviorDesc MirrorBehavior(const BehaviorDesc& behavior) {
  BehaviorDesc m = behavior;
  std::map<std::string, JointType> types;
  for (const LayoutJointDesc& j : behavior.layout) types[j.name] = j.type;
  switch (behavior.arm) {
    case LimbKind::kRightArm: m.arm = LimbKind::kLeftArm; break;
    case LimbKind::kLeftArm: m.arm = LimbKind::kRightArm; break;
    default: break;
  }
  for (LayoutJointDesc& j : m.layout) j.name = MirrorJointName(j.name);
  for (JointValuesDesc& v : m.neutral) MirrorValues(types, &v);
  for (FrameKeyDesc& k : m.frame_keys) {
    // Frame corners (-,-) (+,-) (+,+) (-,+): x -> -x swaps 0 and 1, 2 and 3.
    static const int kMirrorCorner[4] = {1, 0, 3, 2};
    k.corner = kMirrorCorner[k.corner & 3];
    for (JointValuesDesc& v : k.joints) MirrorValues(types, &v);
  }
  for (BehaviorKeyDesc& k : m.keys) {
    k.swing.x() = -k.swing.x();
    for (JointValuesDesc& v : k.joints) MirrorValues(types, &v);
  }
  return m;
}

}  // namespace reach
