// The look-ahead of a reach motion (SwivelPlan): its goals sampled ahead,
// the body posture the behavior will give at each, and the arm's valid
// swivels there. Private to engine/src.
#pragma once

#include "reach/engine/collision_world.h"
#include "reach/engine/reach.h"
#include "reach_state.h"

namespace reach::engine_detail {

// Plans hand h's swivel along the rest of its motion (hand.plan) over two
// ticks: the first samples the motion ahead and holds the elbow where it is,
// the second plans the path from the elbow the arm has then (hand.plan.needed
// stays set in between); `search` gives the range and the preferred swivel.
void PlanArm(const CharacterComponent& cc, ReachComponent& rc, const CollisionWorld* collision,
             int h, const SwivelSearch& search, ReachOutcome* out);

// A hand's goal in its arm's base frame.
struct ArmGoal {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // the effector
  bool oriented = false;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // oriented: the orientation asked
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();        // position only: (v4, v5, v6)
};

// The arm on goal g at swivel phi: oriented goals by the paper's oriented
// solve (swivel about the base-wrist axis), position-only ones by
// SolveWithWrist (about the base-effector axis).
LimbSolution SolveGoal(const Limb& limb, const ArmGoal& g, double phi,
                       const SolveOptions& options = {});

// The swivel, about the axis SolveGoal(g) uses, whose elbow is nearest `mid`
// (base frame).
double SwivelNear(const Limb& limb, const ArmGoal& g, const Eigen::Vector3d& mid, double fallback);

// The motions' bell-shaped progress (minimum jerk) over x in [0, 1].
double Bell(double x);

}  // namespace reach::engine_detail
