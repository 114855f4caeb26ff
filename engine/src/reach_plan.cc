#include "reach_plan.h"

#include <algorithm>
#include <cmath>

#include "reach/ik/math.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"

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

// A soft cell: the position can be taken with the neutral wrist (the
// orientation will give way there).
ArmGoal PositionOnly(ArmGoal g) {
  g.oriented = false;
  g.wrist.setZero();
  return g;
}

// Where the arm's limits let it take goal g over `range`: an oriented goal's
// swivel intervals (ComputeSwivelIntervals: a few solves instead of one a
// cell), and with `soft` those of its position alone. A position-only goal
// (its wrist held) is solved cell by cell (l->known false).
void SampleLimits(const Limb& limb, const ArmGoal& g, bool soft, const SwivelSearch& range,
                  PlanSampleLimits* l) {
  l->known = g.oriented;
  l->held.count = l->position.count = 0;
  if (!l->known) return;
  LimbGoal goal;
  goal.position = g.p;
  goal.orientation = g.q;
  goal.has_orientation = true;
  goal.for_effector = true;
  // A goal out of reach or degenerate leaves its set empty: so is every cell's solve.
  static_cast<void>(ComputeSwivelIntervals(limb, goal, range, &l->held));
  if (!soft) return;
  goal.has_orientation = false;
  static_cast<void>(ComputeSwivelIntervals(limb, goal, range, &l->position));
}

// Sample i's goal in its arm's base frame.
ArmGoal GoalAt(const HandPlan& plan, const LimbAdapter& arm, size_t i) {
  const Transform inv = (plan.frame_parent_ms[i] * arm.parent_from_frame).Inverse();
  ArmGoal g;
  g.p = inv * plan.goal_ms[i];
  g.oriented = plan.oriented;
  g.q = (inv.rotation * plan.orientation_ms[i]).normalized();
  g.wrist = plan.wrist[i];
  return g;
}

// Sample i of hand h's motion at motion time t: the goal, the wrist, and the
// body the behaviors will give there (`now`: this tick's body). False when
// the motion cannot be evaluated.
bool SampleAt(const CharacterComponent& cc, ReachComponent& rc, int h, double t, bool now, size_t i) {
  ReachHand& hand = rc.hands[h];
  HandPlan& plan = hand.plan;
  const LimbAdapter& arm = cc.character->limb(ArmOf(static_cast<Hand>(h)));
  const Transform world_to_model = cc.model_to_world.Inverse();
  HandState st;
  if (hand.motion.Evaluate(t, &st) != ReachMotionStatus::kOk) return false;
  plan.time[i] = t;
  plan.goal_ms[i] = world_to_model * st.position;
  plan.orientation_ms[i] = (world_to_model.rotation * st.orientation).normalized();
  const double x = (t - hand.motion.start_time()) / hand.motion.duration();
  plan.wrist[i] = (1.0 - Bell(x)) * hand.wrist_from;
  if (now) {
    plan.frame_parent_ms[i] = cc.pose.model[arm.frame_parent];
  } else {
    PredictBody(cc, rc, h, plan.goal_ms[i]);
    plan.frame_parent_ms[i] = rc.plan_pose.model[arm.frame_parent];
  }
  return true;
}

// The plan's first tick: the motion sampled ahead from now, each sample's
// body predicted and its swivels within the limits found. False: no plan.
bool SamplePlan(const CharacterComponent& cc, ReachComponent& rc, int h, const SwivelSearch& search) {
  ReachHand& hand = rc.hands[h];
  HandPlan& plan = hand.plan;
  const double t0 = hand.motion_time, t1 = hand.motion.end_time();
  if (!(t1 - t0 > 1e-6) || !(search.max > search.min)) return false;
  // Clamped as a double: a motion of 1e59 s has more steps than an int holds.
  plan.count = static_cast<int>(
      std::clamp(std::ceil((t1 - t0) / kSampleStep) + 1, 2.0, static_cast<double>(kMaxPlanSamples)));
  plan.oriented = hand.target.has_orientation;
  plan.range_min = search.min;
  plan.range_max = search.max;
  const LimbAdapter& arm = cc.character->limb(ArmOf(static_cast<Hand>(h)));
  const bool soft = rc.settings.soft_orientation && plan.oriented;
  SwivelSearch range;
  range.min = search.min;
  range.max = search.max;
  range.initial = search.min;
  for (int k = 0; k < plan.count; ++k) {
    const size_t i = static_cast<size_t>(k);
    const double t = k + 1 == plan.count ? t1 : t0 + (t1 - t0) * k / (plan.count - 1);
    if (!SampleAt(cc, rc, h, t, k == 0, i)) return false;
    if (k > 0) SampleLimits(arm.limb, GoalAt(plan, arm, i), soft, range, &plan.limits[i]);
  }
  // Until the path is planned, the elbow holds where it is (the motion is
  // setting off: the hand has hardly moved).
  const Transform inv0 = (plan.frame_parent_ms[0] * arm.parent_from_frame).Inverse();
  const Vector3d mid_ms = hand.has_prev ? hand.prev_mid_ms : ReadLimbEnd(arm, cc.pose).mid;
  const double start = SwivelNear(arm.limb, GoalAt(plan, arm, 0), inv0 * mid_ms, search.initial);
  SwivelPlan& hold = plan.plan;
  hold = SwivelPlan{};
  hold.count = 2;
  hold.time[0] = plan.time[0];
  hold.time[1] = plan.time[1];
  hold.swivel[0] = hold.swivel[1] = start;
  hold.speed[0] = hold.speed[1] = 1;
  hold.state[0] = hold.state[1] = CellState::kValid;
  return true;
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

namespace {

// The plan's second tick: the swivel path over the samples still ahead,
// from the elbow the arm has now.
void PlanPath(const CharacterComponent& cc, ReachComponent& rc, const CollisionWorld* collision, int h,
              const SwivelSearch& search, ReachOutcome* out) {
  ReachHand& hand = rc.hands[h];
  HandPlan& plan = hand.plan;
  const double now = hand.motion_time;
  // The samples still ahead (normally all but the first), after now's.
  int first = 1;
  while (first < plan.count && !(plan.time[static_cast<size_t>(first)] > now + 1e-9)) ++first;
  const int count = 1 + plan.count - first;  // now, then those
  if (count < 2 || !(search.max > search.min)) return;
  // Sample 0 is now, on this tick's body, in the last sample's slot before
  // the first ahead (that one is past).
  const size_t slot0 = static_cast<size_t>(first - 1);
  if (!SampleAt(cc, rc, h, now, true, slot0)) return;
  auto slot = [&](int k) { return k == 0 ? slot0 : static_cast<size_t>(first + k - 1); };
  std::array<double, kMaxPlanSamples> times{};
  std::array<ArmGoal, kMaxPlanSamples> goals;
  const Character& ch = *cc.character;
  const LimbAdapter& arm = ch.limb(ArmOf(static_cast<Hand>(h)));
  for (int k = 0; k < count; ++k) {
    times[static_cast<size_t>(k)] = plan.time[slot(k)];
    goals[static_cast<size_t>(k)] = GoalAt(plan, arm, slot(k));
  }
  const bool soft = rc.settings.soft_orientation && plan.oriented;
  // The sets hold for the range they were found over.
  const bool sets = plan.range_min == search.min && plan.range_max == search.max;
  bool any_sets = false;
  for (int k = 1; k < count; ++k) any_sets = any_sets || (sets && plan.limits[slot(k)].known);
  auto limits = [&](int k, double phi) {
    const PlanSampleLimits& l = plan.limits[slot(k)];
    const ArmGoal& g = goals[static_cast<size_t>(k)];
    if (sets && l.known) {
      // The sets are conservative: a cell outside is out of the limits, one
      // inside is taken as it says, and the path's cells are solved (below).
      if (l.held.Contains(phi)) return CellState::kValid;
      return soft && l.position.Contains(phi) ? CellState::kSoft : CellState::kInvalid;
    }
    if (SolveGoal(arm.limb, g, phi).ok()) return CellState::kValid;
    if (soft && SolveGoal(arm.limb, PositionOnly(g), phi).ok()) return CellState::kSoft;
    return CellState::kInvalid;
  };
  // The cell's solve: the goal, else (soft) its position.
  auto solve = [&](int k, double phi) {
    const ArmGoal& g = goals[static_cast<size_t>(k)];
    LimbSolution s = SolveGoal(arm.limb, g, phi);
    if (!s.ok() && soft) s = SolveGoal(arm.limb, PositionOnly(g), phi);
    return s;
  };
  auto solves = [&](int k, double phi) { return solve(k, phi).ok(); };
  const std::span<Transform> chain_ms(rc.chain_ms.data(), arm.chain.size());
  const std::span<BonePlacement> placements(rc.placements.data(), arm.chain.size());
  const Eigen::Isometry3d to_world = cc.model_to_world.ToIsometry();
  auto check = [&](int k, double phi) {
    const LimbSolution s = solve(k, phi);
    if (!s.ok()) return false;
    LimbChainModel(ch, arm, s.config, plan.frame_parent_ms[slot(k)], chain_ms);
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
  const Transform inv0 = (plan.frame_parent_ms[slot0] * arm.parent_from_frame).Inverse();
  const Vector3d mid_ms = hand.has_prev ? hand.prev_mid_ms : ReadLimbEnd(arm, cc.pose).mid;
  const double start = SwivelNear(arm.limb, goals[0], inv0 * mid_ms, search.initial);

  SwivelPlanParams params;
  params.min = search.min;
  params.max = search.max;
  params.preferred = std::clamp(search.initial, search.min, search.max);
  params.rate = std::max(rc.settings.swivel_rate, 1e-6);
  params.bins = kBins;
  CellCheck checker;
  if (any_sets) checker = solves;
  if (collision != nullptr && rc.body.valid()) checker = check;
  const PlanStatus status =
      PlanSwivels(std::span<const double>(times.data(), static_cast<size_t>(count)), start, params,
                  limits, checker, rc.plan_scratch.get(), &plan.plan);
  plan.valid = status != PlanStatus::kInvalidInput && plan.plan.count >= 2;
}

}  // namespace

void PlanArm(const CharacterComponent& cc, ReachComponent& rc, const CollisionWorld* collision,
             int h, const SwivelSearch& search, ReachOutcome* out) {
  HandPlan& plan = rc.hands[h].plan;
  plan.valid = false;
  plan.misses = 0;
  if (!plan.sampled) {
    plan.sampled = SamplePlan(cc, rc, h, search);
    plan.needed = plan.valid = plan.sampled;
    return;
  }
  plan.sampled = false;
  plan.needed = false;
  PlanPath(cc, rc, collision, h, search, out);
}

}  // namespace reach::engine_detail
