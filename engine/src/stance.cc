#include "reach/engine/stance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reach/ik/math.h"
#include "reach/ik/swing_twist.h"

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr LimbKind kArms[] = {LimbKind::kRightArm, LimbKind::kLeftArm};
constexpr LimbKind kLegs[] = {LimbKind::kRightLeg, LimbKind::kLeftLeg};

double AngleBetween(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The lowest point of the legs (hips, knees, ankles, toes) along `up`.
double LowestFoot(const Character& character, const Pose& pose, const Vector3d& up) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const LimbKind leg : kLegs)
    for (const int j : character.limb(leg).subtree)
      lowest = std::min(lowest, pose.model[static_cast<size_t>(j)].translation.dot(up));
  return lowest;
}

// The end swing (v5, v6) that turns the limb's end joint nearest to the
// model rotation `wanted`, the rest of the limb as `pose` has it: the
// canonical rotation the end joint would need, less its twist (the 7-DOF
// limb has no end twist).
Eigen::Vector2d EndSwingToward(const Character& character, const LimbAdapter& limb, const Pose& pose,
                               const Quaterniond& wanted) {
  const Skeleton& s = character.skeleton();
  const Quaterniond parent = pose.model[static_cast<size_t>(s.parent(limb.end))].rotation;
  const JointFrame& f = character.frame(limb.end);
  const Quaterniond q = (f.pre.conjugate() * parent.conjugate() * wanted * f.post.conjugate()).normalized();
  const SwingTwistResult st = DecomposeSwingTwist(q);
  return st.value.swing;
}

}  // namespace

const char* ToString(ArmStance stance) {
  switch (stance) {
    case ArmStance::kDown: return "down";
    case ArmStance::kAPose: return "A-pose";
    case ArmStance::kTPose: return "T-pose";
  }
  return "?";
}

Stance MeasureStance(const Character& character, const Pose& pose) {
  const Vector3d left = character.body_axes().col(0), up = character.body_axes().col(1);
  Stance out;
  double raised = 0;
  for (size_t i = 0; i < 2; ++i) {
    const LimbAdapter& arm = character.limb(kArms[i]);
    const Vector3d upper = pose.model[static_cast<size_t>(arm.mid)].translation -
                           pose.model[static_cast<size_t>(arm.base)].translation;
    out.arm_raise[i] = AngleBetween(upper, -up);
    raised = std::max(raised, out.arm_raise[i]);
    const LimbAdapter& leg = character.limb(kLegs[i]);
    const Vector3d d = pose.model[static_cast<size_t>(leg.end)].translation -
                       pose.model[static_cast<size_t>(leg.base)].translation;
    const Vector3d outward = i == 0 ? Vector3d(-left) : left;
    out.leg_spread[i] = std::atan2(d.dot(outward), -d.dot(up));
  }
  out.arms = raised >= Deg(70) ? ArmStance::kTPose : raised >= Deg(35) ? ArmStance::kAPose : ArmStance::kDown;
  out.legs_apart = std::max(out.leg_spread[0], out.leg_spread[1]) > Deg(5);
  return out;
}

LimbConfig RelaxedArmConfig(LimbKind arm) {
  LimbConfig c;
  c << Deg(70), Deg(10), 0, Deg(15), 0, 0, 0;
  if (arm == LimbKind::kLeftArm) c[0] = -c[0];  // the mirror image: (v0..v6) -> (-v0, v1, -v2, v3, -v4, -v5, v6)
  return c;
}

RelaxLimbs LimbsToRelax(const Stance& stance) {
  return {{true, true, stance.legs_apart, stance.legs_apart}};
}

Pose RelaxedPose(const Character& character, const Pose& base, const RelaxLimbs& which) {
  const Skeleton& s = character.skeleton();
  Pose pose = base;
  for (const LimbKind arm : kArms)
    if (which[arm]) ApplyLimbConfig(character, character.limb(arm), RelaxedArmConfig(arm), &pose);
  if (which[LimbKind::kRightLeg] || which[LimbKind::kLeftLeg]) {
    const Vector3d up = character.body_axes().col(1);
    const double height = LowestFoot(character, base, up);
    for (const LimbKind kind : kLegs) {
      if (!which[kind]) continue;
      const LimbAdapter& leg = character.limb(kind);
      // Thigh 5 deg forward, knee 10 deg: soft knees (a straight leg cannot
      // follow the pelvis), the ankle about under the hip. The same for
      // both legs (the mirror changes only v0, v2, v4, v5).
      LimbConfig c;
      c << 0, Deg(-5), 0, Deg(10), 0, 0, 0;
      ApplyLimbConfig(character, leg, c, &pose);
      c.tail<2>() = EndSwingToward(character, leg, pose, base.model[static_cast<size_t>(leg.end)].rotation);
      ApplyLimbConfig(character, leg, c, &pose);
    }
    UpdateModel(s, &pose);
    const double lift = height - LowestFoot(character, pose, up);
    for (int j = 0; j < s.joint_count(); ++j)
      if (s.parent(j) < 0) pose.local[static_cast<size_t>(j)].translation += lift * up;
  }
  UpdateModel(s, &pose);
  return pose;
}

}  // namespace reach
