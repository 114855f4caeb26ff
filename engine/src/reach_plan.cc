#include "reach_plan.h"

#include <algorithm>
#include <cmath>

#include "reach/ik/math.h"
#include "reach/ik/solve.h"

namespace reach::engine_detail {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;

// Samples every 50 ms (3 ticks at 60 Hz); swivels every 4 degrees.
constexpr double kSampleStep = 0.05;
constexpr int kBins = 37;

// The body posture the behaviors give for hand h's goal `goal_ms` (the other
// hand's behavior as this tick left it), written into rc.plan_pose.
void PredictBody(const CharacterComponent& cc, ReachComponent& rc, int h, const Vector3d& goal_ms) {
  rc.plan_pose.local = rc.init_pose.local;
  const int other = 1 - h;
  const ReachHand& o = rc.hands[other];
  const bool other_behaves = o.active && o.goal_valid && rc.binding && rc.behaviors[other];
  double u = other_behaves ? o.weight : 0.0;
  bool any = false;
  if (rc.binding && rc.behaviors[h]) {
    Vector2d swing;
    double distance = 0;
    BehaviorCursor cursor = rc.hands[h].cursor;
    if (TargetSwing(rc.init_shoulder_ms[h].Inverse() * goal_ms, &swing, &distance) &&
        rc.behaviors[h]->Evaluate(swing, &cursor, &rc.plan_sample) != BehaviorStatus::kInvalidInput) {
      double uh = 0;
      static_cast<void>(EvaluateWeight(rc.weight, distance, &uh));
      u = std::max(u, uh);
      if (other_behaves) {
        const Posture& right = h == 0 ? rc.plan_sample.posture : o.sample.posture;
        const Posture& left = h == 0 ? o.sample.posture : rc.plan_sample.posture;
        static_cast<void>(MergeArmPostures(left, right, rc.settings.right_weight, &rc.plan_merged));
      } else {
        rc.plan_merged = rc.plan_sample.posture;
      }
      any = true;
    }
  }
  if (!any && other_behaves) {
    rc.plan_merged = o.sample.posture;
    any = true;
  }
  if (any) {
    static_cast<void>(InterpBehavior(rc.init_posture, rc.plan_merged, u, &rc.plan_blended));
    rc.binding->Apply(rc.plan_blended, &rc.plan_pose);
  }
  UpdateModel(cc.character->skeleton(), &rc.plan_pose);
}

}  // namespace

double Bell(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (10 - 15 * x + 6 * x * x);
}

LimbSolution SolveGoal(const Limb& limb, const ArmGoal& g, double phi, const SolveOptions& options) {
  LimbGoal goal;
  goal.position = g.p;
  goal.orientation = g.q;
  goal.has_orientation = g.oriented;
  goal.for_effector = true;
  if (!g.oriented) return SolveWithWrist(limb, goal, g.wrist, phi, options);
  return Solve(limb, goal, phi, options);
}

double SwivelNear(const Limb& limb, const ArmGoal& g, const Vector3d& mid, double fallback) {
  const Vector3d axis = g.oriented ? Vector3d(g.p - g.q.normalized() * limb.end_offset) : g.p;
  double phi = fallback;
  return SwivelFromMid(limb, axis, mid, &phi) ? phi : fallback;
}

void PlanArm(const CharacterComponent& cc, ReachComponent& rc, const CollisionWorld* collision,
             int h, const SwivelSearch& search, ReachOutcome* out) {
  ReachHand& hand = rc.hands[h];
  HandPlan& plan = hand.plan;
  plan.needed = false;
  plan.valid = false;
  plan.misses = 0;
  const double t0 = hand.motion_time, t1 = hand.motion.end_time();
  if (!(t1 - t0 > 1e-6) || !(search.max > search.min)) return;
  // Clamped as a double: a motion of 1e59 s has more steps than an int holds.
  const int count = static_cast<int>(
      std::clamp(std::ceil((t1 - t0) / kSampleStep) + 1, 2.0, static_cast<double>(kMaxPlanSamples)));
  std::array<double, kMaxPlanSamples> times{};
  plan.oriented = hand.target.has_orientation;
  const Character& ch = *cc.character;
  const LimbAdapter& arm = ch.limb(ArmOf(static_cast<Hand>(h)));
  const Transform world_to_model = cc.model_to_world.Inverse();
  for (int k = 0; k < count; ++k) {
    const size_t i = static_cast<size_t>(k);
    times[i] = k + 1 == count ? t1 : t0 + (t1 - t0) * k / (count - 1);
    HandState st;
    if (hand.motion.Evaluate(times[i], &st) != ReachMotionStatus::kOk) return;
    plan.goal_ms[i] = world_to_model * st.position;
    plan.orientation_ms[i] = (world_to_model.rotation * st.orientation).normalized();
    const double x = (times[i] - hand.motion.start_time()) / hand.motion.duration();
    plan.wrist[i] = (1.0 - Bell(x)) * hand.wrist_from;
    if (k == 0) {
      plan.frame_parent_ms[i] = cc.pose.model[arm.frame_parent];  // this tick's body
    } else {
      PredictBody(cc, rc, h, plan.goal_ms[i]);
      plan.frame_parent_ms[i] = rc.plan_pose.model[arm.frame_parent];
    }
  }

  // The goal of sample k in its arm base frame.
  auto goal_at = [&](int k) {
    const size_t i = static_cast<size_t>(k);
    const Transform inv = (plan.frame_parent_ms[i] * arm.parent_from_frame).Inverse();
    ArmGoal g;
    g.p = inv * plan.goal_ms[i];
    g.oriented = plan.oriented;
    g.q = (inv.rotation * plan.orientation_ms[i]).normalized();
    g.wrist = plan.wrist[i];
    return g;
  };
  const bool soft = rc.settings.soft_orientation && plan.oriented;
  // A soft cell: the position can be taken with the neutral wrist (the
  // orientation will give way there).
  auto position_only = [](ArmGoal g) {
    g.oriented = false;
    g.wrist.setZero();
    return g;
  };
  auto limits = [&](int k, double phi) {
    const ArmGoal g = goal_at(k);
    if (SolveGoal(arm.limb, g, phi).ok()) return CellState::kValid;
    if (soft && SolveGoal(arm.limb, position_only(g), phi).ok()) return CellState::kSoft;
    return CellState::kInvalid;
  };
  const std::span<Transform> chain_ms(rc.chain_ms.data(), arm.chain.size());
  const std::span<BonePlacement> placements(rc.placements.data(), arm.chain.size());
  const Eigen::Isometry3d to_world = cc.model_to_world.ToIsometry();
  auto check = [&](int k, double phi) {
    const ArmGoal g = goal_at(k);
    const size_t i = static_cast<size_t>(k);
    LimbSolution s = SolveGoal(arm.limb, g, phi);
    if (!s.ok() && soft) s = SolveGoal(arm.limb, position_only(g), phi);  // a soft cell
    if (!s.ok()) return false;
    LimbChainModel(ch, arm, s.config, plan.frame_parent_ms[i], chain_ms);
    for (size_t j = 0; j < chain_ms.size(); ++j) {
      placements[j].bone = arm.chain[j];
      placements[j].bone_ws = to_world * chain_ms[j].ToIsometry();
    }
    QueryOptions options;
    options.self = rc.settings.self_collision;
    options.clearance = rc.settings.clearance;
    options.first_contact_only = true;
    const CollisionReport r =
        collision->QueryParts(rc.body, placements, std::span<Contact>(rc.contacts.data(), 1), options);
    ++out->collision_queries;
    return r.status == CollisionStatus::kOk && !r.collides;
  };

  // The start: the elbow the arm has now, about sample 0's axis.
  const Transform inv0 = (plan.frame_parent_ms[0] * arm.parent_from_frame).Inverse();
  const Vector3d mid_ms = hand.has_prev ? hand.prev_mid_ms : ReadLimbEnd(arm, cc.pose).mid;
  const double start = SwivelNear(arm.limb, goal_at(0), inv0 * mid_ms, search.initial);

  SwivelPlanParams params;
  params.min = search.min;
  params.max = search.max;
  params.preferred = std::clamp(search.initial, search.min, search.max);
  params.rate = std::max(rc.settings.swivel_rate, 1e-6);
  params.bins = kBins;
  CellCheck checker;
  if (collision != nullptr && rc.body.valid()) checker = check;
  const PlanStatus status =
      PlanSwivels(std::span<const double>(times.data(), static_cast<size_t>(count)), start, params,
                  limits, checker, rc.plan_scratch.get(), &plan.plan);
  plan.valid = status != PlanStatus::kInvalidInput && plan.plan.count >= 2;
}

}  // namespace reach::engine_detail
