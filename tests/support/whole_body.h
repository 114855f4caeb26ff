// Checks of a whole-body reach shared by the engine's and the scene's tests:
// random goals an arm can reach from the initial shoulder, and the
// properties a reach must have (the hand on its goal, both feet planted,
// every limb within its limits, no contact).
//
// Header-only, GoogleTest assertions.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reach/engine/collision_world.h"
#include "reach/engine/reach.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "support/random.h"

namespace reach::testing {

// A configuration well inside the limits with the elbow bent, for goals.
inline LimbConfig RandomGoalConfig(const LimbLimits& l, std::mt19937_64& rng,
                                   double min_flexion) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto swing = [&](const SwingEllipse& e, double scale) {
    Eigen::Vector2d s;
    do s = Eigen::Vector2d(u(rng), u(rng));
    while (s.squaredNorm() > 1);
    return Eigen::Vector2d(scale * e.rx * s.x(), scale * e.ry * s.y());
  };
  auto range = [&](const Range& r, double scale) {
    return 0.5 * (r.min + r.max) + 0.5 * scale * (r.max - r.min) * u(rng);
  };
  const Eigen::Vector2d bs = swing(l.base_swing, 0.7), es = swing(l.end_swing, 0.5);
  LimbConfig c;
  const double flexion = std::uniform_real_distribution<double>(min_flexion, Deg(110))(rng);
  c << bs.x(), bs.y(), range(l.base_twist, 0.5), flexion, range(l.mid_twist, 0.5), es.x(), es.y();
  return c;
}

struct Goal {
  Eigen::Vector3d position_ws;
  Eigen::Quaterniond orientation_ws;
};

// The goal a random arm configuration gives from the initial shoulder.
inline Goal RandomGoal(const World& world, Entity e, Hand hand, std::mt19937_64& rng,
                       double min_flexion = Deg(30)) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const LimbAdapter& arm = cc->character->limb(ArmOf(hand));
  const LimbPose fk =
      ForwardKinematics(arm.limb, RandomGoalConfig(arm.limb.limits, rng, min_flexion));
  const Transform shoulder_ws = GetReachAnchors(world, e)->shoulder_ws[hand];
  return {shoulder_ws * fk.effector, (shoulder_ws.rotation * fk.end_rotation).normalized()};
}

inline HandTarget Target(const Goal& g, bool animate = false) {
  HandTarget t;
  t.position_ws = g.position_ws;
  t.orientation_ws = g.orientation_ws;
  t.animate = animate;
  return t;
}

// Every property of a whole-body reach that holds: the hand on its goal,
// both feet where p_init had them, every limb within its limits.
inline void ExpectWholeBodyReach(const World& world, Entity e, Hand hand, const Goal& goal) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const std::optional<ReachAnchors> anchors = GetReachAnchors(world, e);
  ASSERT_NE(cc, nullptr);
  ASSERT_TRUE(anchors.has_value());
  const std::optional<LimbEnd> h = GetHandWorld(world, e, hand);
  ASSERT_TRUE(h.has_value());
  EXPECT_LE((h->effector - goal.position_ws).norm(), 1e-6) << ToString(hand);
  EXPECT_LE(AngleBetween(h->orientation, goal.orientation_ws), 1e-6) << ToString(hand);
  const Character& ch = *cc->character;
  for (int i = 0; i < 2; ++i) {
    const LimbAdapter& leg = ch.limb(i == 0 ? LimbKind::kRightLeg : LimbKind::kLeftLeg);
    const LimbEnd foot = ReadLimbEnd(leg, cc->pose);
    const LimbEnd& anchor = anchors->feet_ws[i];
    const Transform& m2w = cc->model_to_world;
    EXPECT_LE((m2w * foot.end - anchor.end).norm(), 1e-6) << ToString(leg.kind);
    EXPECT_LE((m2w * foot.effector - anchor.effector).norm(), 1e-6) << ToString(leg.kind);
    EXPECT_LE(AngleBetween(m2w.rotation * foot.orientation, anchor.orientation), 1e-6) << ToString(leg.kind);
  }
  for (LimbKind kind :
       {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg, LimbKind::kLeftLeg}) {
    const LimbAdapter& limb = ch.limb(kind);
    const LimitCheck check = CheckLimits(limb.limb.limits, ReadLimbConfig(ch, limb, cc->pose));
    // Reading the pose back may land a hair outside a bound the search hit exactly.
    EXPECT_TRUE(check.ok() || check.margin <= 1e-9)
        << ToString(kind) << " " << ToString(check.joint) << " by " << check.margin;
  }
}

// No contact between body parts (the filter's allowed pairs aside) and none
// with the environment, by the collision world's own full-body query.
inline void ExpectNoContacts(const CollisionWorld& collision, const World& world, Entity e) {
  std::vector<Contact> contacts(8);
  const CollisionReport r = collision.QueryBody(GetCollisionBody(world, e), contacts);
  ASSERT_EQ(r.status, CollisionStatus::kOk);
  EXPECT_FALSE(r.collides) << (r.contact_count > 0 ? std::string(contacts[0].part) + " - " +
                                                          std::string(contacts[0].other)
                                                    : std::string());
}

}  // namespace reach::testing
