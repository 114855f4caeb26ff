#include "reach_arm.h"

#include <algorithm>
#include <cmath>

#include "reach/ik/math.h"
#include "reach/ik/solve.h"
#include "reach_plan.h"

namespace reach::engine_detail {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// A goal that moves more than this in one tick has jumped, m: the hand jumps
// with it, and so may the elbow.
constexpr double kJump = 0.05;
// The follower counts as on its goal this near it, m: the last step onto it
// is invisible, where the follower's own approach would take many ticks.
constexpr double kCaughtUp = 1e-4;
// Halvings of the orientation weight (soft orientation) and of the way
// toward a goal the arm cannot take (closest pose).
constexpr int kWeightHalvings = 4;
constexpr int kPathHalvings = 6;

// The goal-level failures: they do not depend on the swivel.
bool GoalLevel(LimbStatus s) {
  return s == LimbStatus::kUnreachableFar || s == LimbStatus::kUnreachableNear ||
         s == LimbStatus::kDegenerate || s == LimbStatus::kInvalidInput;
}

// The swivels a tick may take: within `half` of the elbow's own swivel and
// within the search range, or, for an elbow outside the range, toward it.
struct Window {
  double lo = 0, hi = 0;
  bool Contains(double phi) const { return phi >= lo && phi <= hi; }
  double Clamp(double phi) const { return std::clamp(phi, lo, hi); }
};
Window MakeWindow(double center, double half, const SwivelSearch& range) {
  const Window w{center - half, center + half};
  if (w.hi < range.min || w.lo > range.max) return w;
  return {std::max(w.lo, range.min), std::min(w.hi, range.max)};
}

struct Found {
  bool ok = false;
  LimbSolution sol;  // the valid candidate, or why the candidates failed
  int tests = 0;
};

// A plain goal (oriented at weight 1, or position only with its wrist) in
// the window: the paper's search from `start` with its analytic limit
// intervals. A position-only goal is searched on LimbWithWrist, the
// predicate seeing the arm with its wrist.
Found SearchPlain(const ArmTick& t, const ArmGoal& g, double start, const Window& win,
                  int budget) {
  SwivelSearch s = *t.search;
  s.max_tests = budget;
  s.initial = start;
  s.min = win.lo;
  s.max = win.hi;
  s.step = std::max(Deg(0.5), std::min(s.step, 0.25 * (win.hi - win.lo)));
  LimbGoal goal;
  goal.position = g.p;
  goal.orientation = g.q;
  goal.has_orientation = g.oriented;
  goal.for_effector = true;
  Found f;
  if (g.oriented) {
    f.sol = SolveWithSearch(t.arm->limb, goal, s, t.collision_free);
  } else {
    const Limb turned = LimbWithWrist(t.arm->limb, g.wrist);
    auto with_wrist = [&](const LimbSolution& candidate) {
      LimbSolution full = candidate;
      full.config.tail<3>() = g.wrist;
      return !t.collision_free || t.collision_free(full);
    };
    f.sol = SolveWithSearch(turned, goal, s, with_wrist);
    f.sol.config.tail<3>() = g.wrist;
    const LimitCheck whole = CheckLimits(t.arm->limb.limits, f.sol.config);
    if (f.sol.ok() && !whole.ok()) {
      f.sol.status = LimbStatus::kJointLimit;  // the wrist itself is out of its limits
      f.sol.joint = whole.joint;
      f.sol.margin = whole.margin;
    }
  }
  f.tests = f.sol.tests;
  f.ok = f.sol.ok();
  return f;
}

// The closest pose of a goal out of reach in the window, by hand:
// candidates from `start` outward, solved by SolveGoal.
Found SearchStepped(const ArmTick& t, const ArmGoal& g, double start, const Window& win,
                    const SolveOptions& options, int budget) {
  const Limb& limb = t.arm->limb;
  const double step = std::max(Deg(0.5), (win.hi - win.lo) / 8.0);
  Found f;
  bool first = true;
  for (int k = 0; k < 19 && f.tests < budget; ++k) {
    const int side = (k + 1) / 2;
    const double phi = start + (k % 2 == 1 ? side : -side) * step;
    if (k > 0 && !win.Contains(phi)) {
      if (start + side * step > win.hi && start - side * step < win.lo) break;
      continue;
    }
    LimbSolution s = SolveGoal(limb, g, phi, options);
    ++f.tests;
    const bool shaped = s.ok() || (options.closest_if_unreachable &&
                                   (s.status == LimbStatus::kUnreachableFar ||
                                    s.status == LimbStatus::kUnreachableNear));
    if (shaped && CheckLimits(limb.limits, s.config).ok() &&
        (!t.collision_free || t.collision_free(s))) {
      f.ok = true;
      f.sol = s;
      return f;
    }
    if (shaped && s.ok()) s.status = LimbStatus::kCollision;
    if (first) f.sol = s;
    first = false;
    if (!options.closest_if_unreachable && GoalLevel(s.status)) return f;
  }
  return f;
}

// The valid swivel of the window nearest `desired`, on goal g, with at most
// `budget` (>= 1) validity tests.
Found SearchWindow(const ArmTick& t, const ArmGoal& g, double desired, const Window& win,
                   const SolveOptions& options, int budget) {
  const double start = win.Clamp(desired);
  if (!options.closest_if_unreachable) return SearchPlain(t, g, start, win, budget);
  return SearchStepped(t, g, start, win, options, budget);
}

// Where the hand wants to be this tick (model space): its goal, or, while
// it is behind, the catch-up follower's point on the way there.
Vector3d DesiredPoint(const ArmTick& t, ReachHand* hand) {
  if (!hand->lagging) return hand->goal_ms;
  if (t.dt > 0 &&
      hand->catch_up.Step(t.dt, hand->goal_ws, t.settings->catch_up) == ReachMotionStatus::kOk) {
    const Vector3d p = t.model_to_world.Inverse() * hand->catch_up.state().position;
    if ((p - hand->goal_ms).norm() > kCaughtUp) return p;
  }
  hand->lagging = false;
  return hand->goal_ms;
}

// The swivel this tick would like: the plan's, or the preferred one drifted
// toward at the rate.
double DesiredSwivel(const ArmTick& t, const ReachHand& hand, double center, bool* planned) {
  *planned = hand.plan.valid && hand.mode == HandMode::kMotion && hand.moving;
  if (*planned) return hand.plan.plan.SwivelAt(hand.motion_time);
  const double drift = t.settings->swivel_rate * t.dt;
  return center + std::clamp(t.search->initial - center, -drift, drift);
}

// The paper's one-shot search (ReachSettings::continuity off): from the
// preferred swivel, the whole range, the target's orientation as it is.
bool SolveOneShot(const ArmTick& t, ReachHand* hand, LimbOutcome* out, LimbConfig* config) {
  const LimbGoal goal =
      LimbGoalInFrame(LimbBaseFrame(*t.arm, *t.pose), hand->goal_ms, hand->goal_orientation_ms,
                      hand->target.has_orientation, true);
  const LimbSolution s = SolveWithSearch(t.arm->limb, goal, *t.search, t.collision_free);
  out->status = s.status;
  out->joint = s.joint;
  out->margin = s.margin;
  out->swivel = s.swivel;
  out->tests = s.tests;
  if (!s.ok()) return false;  // the body posture's arm
  *config = s.config;
  return true;
}

// One tick's search, widening step by step: the goal in the window; for a
// goal that jumped, the whole range; the orientation given way; the closest
// pose; and, when even where the arm was is no longer free (something moved
// into it), the whole range again. All of it within the search's max_tests.
struct ArmChoice {
  Found found;
  LimbSolution at_goal;  // why the goal itself failed, when it did
  double weight = 1;     // how far the hand turned toward its goal's orientation
  bool closest = false;  // the hand held back or stretched short of its goal
  bool escaped = false;  // the arm left a pose something moved into
  int tests = 0;
};

class Chooser {
 public:
  // `from_q`: the hand's orientation as the last tick left it (base frame),
  // which an oriented goal's orientation turns from, by weight w.
  // `wide`: a goal that jumped, which the elbow may jump with: every window
  // is the whole range.
  Chooser(const ArmTick& t, ReachHand* hand, const Vector3d& mid_bs, const Quaterniond& from_q,
          bool wide, bool* planned)
      : t_(t), hand_(hand), mid_bs_(mid_bs), from_q_(from_q), wide_(wide), planned_(planned),
        left_(t.search->max_tests) {}

  int tests() const { return spent_; }
  bool spent() const { return left_ <= 0; }
  // Getting out of a pose something moved into has a budget of its own.
  void Refill() { left_ = t_.search->max_tests; }

  // Goal g with its orientation turned from the last tick's by w (0: kept, 1: the goal's).
  ArmGoal At(ArmGoal g, double w) const {
    if (g.oriented && w < 1) g.q = from_q_.slerp(std::max(0.0, w), g.q).normalized();
    return g;
  }
  // The goal within the rate window about the elbow's swivel (that of `mid`).
  Found InWindow(const ArmGoal& g, const SolveOptions& options = {}, const Vector3d* mid = nullptr) {
    const double center = Center(g, mid);
    // A goal that jumped starts where the paper's search does: the
    // preferred swivel (the elbow jumps with the hand anyway).
    const double wanted = wide_ ? t_.search->initial : DesiredSwivel(t_, *hand_, center, planned_);
    const double half = t_.settings->swivel_rate * t_.dt + 1e-9;
    const Window win =
        wide_ ? Window{t_.search->min, t_.search->max} : MakeWindow(center, half, *t_.search);
    return Spend(SearchWindow(t_, g, wanted, win, options, std::max(1, left_)));
  }
  // The goal anywhere in the range, from the elbow's swivel.
  Found Anywhere(const ArmGoal& g) {
    return Spend(SearchWindow(t_, g, Center(g, nullptr), Window{t_.search->min, t_.search->max}, {},
                              std::max(1, left_)));
  }

 private:
  double Center(const ArmGoal& g, const Vector3d* mid) const {
    return SwivelNear(t_.arm->limb, g, mid ? *mid : mid_bs_, hand_->prev_swivel);
  }
  Found Spend(const Found& f) {
    left_ -= std::max(1, f.tests);
    spent_ += f.tests;
    return f;
  }

  const ArmTick& t_;
  ReachHand* hand_;
  Vector3d mid_bs_;
  Quaterniond from_q_;
  bool wide_;
  bool* planned_;
  int left_;
  int spent_ = 0;
};

// The orientation gives way: the goal with its orientation turned from the
// last tick's as far toward the one asked (weight in [0, w_max]) as the wrist
// allows. Where even the last tick's orientation cannot be held at the goal,
// the wrist keeps its joints (`wrist`) and the hand turns with the forearm.
bool GiveWayOrientation(Chooser& ch, const ArmGoal& goal, double w_max, const Vector3d& wrist,
                        ArmChoice* c) {
  const Found kept = ch.InWindow(ch.At(goal, 0.0));
  if (!kept.ok) {
    ArmGoal free = goal;
    free.oriented = false;
    free.wrist = wrist;
    const Found f = ch.InWindow(free);
    if (!f.ok) return false;
    c->found = f;
    c->weight = 0;
    return true;
  }
  double lo = 0, hi = w_max;
  c->found = kept;
  for (int i = 0; i < kWeightHalvings && !ch.spent(); ++i) {
    const double mid = 0.5 * (lo + hi);
    const Found f = ch.InWindow(ch.At(goal, mid));
    if (f.ok) {
      lo = mid;
      c->found = f;
    } else {
      hi = mid;
    }
  }
  c->weight = lo;
  return true;
}

// Held back: from where the hand was in the world, or (when the body moved
// so that the arm can no longer be there) from where its configuration puts
// it now, as far toward the goal as it can go, keeping the hand's
// orientation (or wrist) as it was: the hand slides toward its goal.
bool HoldBack(Chooser& ch, const ArmTick& t, const ReachHand& hand, const ArmGoal& goal,
              const Vector3d& before_bs, const Quaterniond& before_q_bs, const Vector3d& mid_bs,
              ArmChoice* c) {
  const LimbPose held = ForwardKinematics(t.arm->limb, hand.prev_config);
  const Vector3d starts[2] = {before_bs, held.effector};
  const Quaterniond turns[2] = {before_q_bs, held.end_rotation};
  const Vector3d* mids[2] = {&mid_bs, &held.mid};
  for (int k = 0; k < 2 && !ch.spent(); ++k) {
    double lo = 0, hi = 1;
    bool any = false;
    for (int i = 0; i < kPathHalvings && !ch.spent(); ++i) {
      const double s = i == 0 ? 0.0 : 0.5 * (lo + hi);
      ArmGoal g = goal;
      g.p = starts[k] + s * (goal.p - starts[k]);
      g.q = turns[k];
      g.wrist = hand.prev_config.tail<3>();
      const Found f = ch.InWindow(g, {}, mids[k]);
      if (f.ok) {
        lo = s;
        c->found = f;
        c->weight = 0;
        any = true;
      } else if (i == 0) {
        break;  // not even where it starts
      } else {
        hi = s;
      }
    }
    if (any) return true;
  }
  return false;
}

ArmChoice Choose(const ArmTick& t, ReachHand* hand, const ArmGoal& goal, const Vector3d& before_bs,
                 const Quaterniond& before_q_bs, const Vector3d& mid_bs, bool jumped,
                 bool* planned) {
  // An oriented goal: the hand turns toward it at most its goal's own turn
  // plus orientation_rate (a goal that jumped asks its orientation at once).
  double w_max = 1;
  if (goal.oriented && !jumped) {
    const double apart = before_q_bs.angularDistance(goal.q);
    const double allowed =
        (hand->goal_ws.angular_velocity.norm() + t.settings->orientation_rate) * t.dt;
    if (apart > allowed) w_max = allowed / apart;
  }
  const bool soft = goal.oriented && t.settings->soft_orientation;
  Chooser ch(t, hand, mid_bs, before_q_bs, jumped, planned);
  ArmChoice c;
  c.weight = w_max;
  c.found = ch.InWindow(ch.At(goal, w_max));
  c.at_goal = c.found.sol;
  auto done = [&]() {
    c.tests = ch.tests();
    return c;
  };
  if (c.found.ok) return done();
  if (soft && !GoalLevel(c.at_goal.status) && !ch.spent() && GiveWayOrientation(ch, goal, w_max, hand->prev_config.tail<3>(), &c))
    return done();
  if (!t.settings->closest_pose) return done();

  // The closest pose: stretched toward a goal out of reach, or held back.
  c.closest = true;
  c.weight = 0;
  if (c.at_goal.status == LimbStatus::kUnreachableFar ||
      c.at_goal.status == LimbStatus::kUnreachableNear) {
    // Stretched, the hand turns toward its goal's orientation as far as it
    // may this tick, or keeps its own where the wrist cannot.
    SolveOptions stretch;
    stretch.closest_if_unreachable = true;
    for (const double w : {w_max, 0.0}) {
      const Found f = ch.InWindow(ch.At(goal, w), stretch);
      if (f.ok) {
        c.found = f;
        c.weight = w;
        return done();
      }
      if (!soft || ch.spent()) break;
    }
  }
  if (HoldBack(ch, t, *hand, goal, before_bs, before_q_bs, mid_bs, &c)) return done();
  // Nowhere to go: the arm keeps its configuration, unless something moved
  // into it there. Then out, at once.
  LimbSolution held;
  held.status = LimbStatus::kReached;
  held.config = hand->prev_config;
  if (!t.collision_free || t.collision_free(held)) return done();
  ch.Refill();
  for (const double w : {w_max, 0.0}) {
    if (GoalLevel(c.at_goal.status) || ch.spent()) break;
    const Found any = ch.Anywhere(ch.At(goal, w));
    if (any.ok) {
      c.found = any;
      c.weight = w;
      c.closest = false;
      c.escaped = true;
      break;
    }
    if (!soft) break;
  }
  return done();
}

// What the tick achieved: the hand's state for the next tick, and the next
// motion's start. Velocities by finite differences of the achieved hand.
HandState Achieved(const ArmTick& t, const Transform& frame, const LimbPose& fk,
                   const HandState& before) {
  HandState now;
  now.position = t.model_to_world * (frame * fk.effector);
  now.orientation = (t.model_to_world.rotation * frame.rotation * fk.end_rotation).normalized();
  if (t.dt > 0) {
    now.velocity = (now.position - before.position) / t.dt;
    now.acceleration = (now.velocity - before.velocity) / t.dt;
    const Quaterniond turn = now.orientation * before.orientation.conjugate();
    const Eigen::AngleAxisd aa(turn.w() < 0 ? Quaterniond(-turn.coeffs()) : turn);
    now.angular_velocity = aa.axis() * (aa.angle() / t.dt);
  }
  if (!IsFinite(now.velocity) || !IsFinite(now.acceleration) || !IsFinite(now.angular_velocity)) {
    now.velocity.setZero();
    now.acceleration.setZero();
    now.angular_velocity.setZero();
  }
  return now;
}

}  // namespace

void SeedArm(const ArmTick& t, ReachHand* hand) {
  const LimbEnd end = ReadLimbEnd(*t.arm, *t.pose);
  hand->prev_config = ReadLimbConfig(*t.character, *t.arm, *t.pose);
  hand->prev_mid_ms = end.mid;
  const Transform inv = LimbBaseFrame(*t.arm, *t.pose).Inverse();
  double phi = t.search->initial;
  if (!SwivelFromMid(t.arm->limb, inv * end.effector, inv * end.mid, &phi)) phi = t.search->initial;
  hand->prev_swivel = phi;
  hand->achieved_ws = HandState{};
  hand->achieved_ws.position = t.model_to_world * end.effector;
  hand->achieved_ws.orientation = (t.model_to_world.rotation * end.orientation).normalized();
  hand->prev_goal_ws = hand->achieved_ws.position;
  hand->lagging = false;
  hand->has_prev = true;
}

bool SolveArm(const ArmTick& t, ReachHand* hand, LimbOutcome* out, LimbConfig* config) {
  const Limb& limb = t.arm->limb;
  if (!t.settings->continuity) return SolveOneShot(t, hand, out, config);
  if (!hand->has_prev) SeedArm(t, hand);
  const Transform frame = LimbBaseFrame(*t.arm, *t.pose);
  const Transform inv = frame.Inverse();
  const Transform world_to_model = t.model_to_world.Inverse();

  ArmGoal goal;
  goal.oriented = hand->target.has_orientation;
  goal.q = (inv.rotation * hand->goal_orientation_ms).normalized();
  goal.wrist = hand->goal_wrist;
  goal.p = inv * hand->goal_ms;
  const Vector3d goal_bs = goal.p;
  // A goal that jumped (set somewhere else, or moved faster than kJump a
  // tick) takes the hand with it: no catching up, and the elbow may jump
  // too. A tracker's goal never jumps: it follows its target continuously
  // (counted as a jump, a hand catching up 5 cm behind it searched from the
  // preferred swivel, and the elbow turned 125 degrees with the goal still).
  const bool jumped = hand->fresh || (hand->mode != HandMode::kTrack &&
                                      (hand->goal_ws.position - hand->prev_goal_ws).norm() > kJump);
  if (jumped) hand->lagging = false;
  const bool was_lagging = hand->lagging;
  goal.p = inv * DesiredPoint(t, hand);
  const Vector3d mid_bs = inv * hand->prev_mid_ms;
  const Vector3d before_bs = inv * (world_to_model * hand->achieved_ws.position);

  bool planned = false;
  const Quaterniond before_q_bs =
      (inv.rotation * world_to_model.rotation * hand->achieved_ws.orientation).normalized();
  const ArmChoice c = Choose(t, hand, goal, before_bs, before_q_bs, mid_bs, jumped, &planned);
  out->escaped = c.escaped;
  out->planned = planned;
  out->tests = c.tests;
  // The status is the goal's: its own failure when the tick tried it, or,
  // while the hand follows its way back to it, that it is catching up.
  const bool tried_goal = (goal.p - goal_bs).norm() <= 1e-9;
  if (!c.found.ok) {
    // Nothing to take: the arm keeps its configuration (it moves with the body).
    out->status = tried_goal ? c.at_goal.status : LimbStatus::kCatchingUp;
    out->joint = tried_goal ? c.at_goal.joint : LimbJoint::kNone;
    out->margin = tried_goal ? c.at_goal.margin : 0;
    out->swivel = hand->prev_swivel;
    *config = hand->prev_config;
    hand->lagging = true;
  } else {
    *config = c.found.sol.config;
    out->swivel = c.found.sol.swivel;
    hand->prev_swivel = c.found.sol.swivel;
    if (!c.closest && tried_goal) {
      out->status = LimbStatus::kReached;
      out->joint = LimbJoint::kNone;
      out->margin = 0;
    } else {
      // Behind the goal: why it could not be taken, or that the hand is on
      // its way back to it.
      const bool failed = c.closest && tried_goal;
      out->status = failed ? c.at_goal.status : LimbStatus::kCatchingUp;
      out->joint = failed ? c.at_goal.joint : LimbJoint::kNone;
      out->margin = failed ? c.at_goal.margin : 0;
      hand->lagging = true;
    }
  }
  hand->prev_config = *config;
  hand->prev_goal_ws = hand->goal_ws.position;
  hand->fresh = false;

  const LimbPose fk = ForwardKinematics(limb, *config);
  hand->prev_mid_ms = frame * fk.mid;
  // The hand's velocity: its goal's when on it, the follower's when on the
  // follower's point; held back or stretched short it starts again from
  // rest (a finite difference there would carry the body's motion into the
  // follower).
  HandState now = Achieved(t, frame, fk, hand->achieved_ws);
  const bool on_desired = (fk.effector - goal.p).norm() <= 1e-6;
  if (out->status == LimbStatus::kReached) {
    now.velocity = hand->goal_ws.velocity;
    now.acceleration = hand->goal_ws.acceleration;
  } else if (was_lagging && on_desired) {
    now.velocity = hand->catch_up.state().velocity;
    now.acceleration = hand->catch_up.state().acceleration;
  } else {
    now.velocity.setZero();
    now.acceleration.setZero();
  }
  hand->achieved_ws = now;
  if (hand->lagging && (!was_lagging || !on_desired) &&
      hand->catch_up.Reset(now) != ReachMotionStatus::kOk) {
    hand->lagging = false;
  }
  out->distance = out->status == LimbStatus::kReached
                      ? 0.0
                      : (hand->achieved_ws.position - t.model_to_world * hand->goal_ms).norm();
  out->orientation_error = goal.oriented ? fk.end_rotation.angularDistance(goal.q) : 0.0;
  if (out->orientation_error <= 1e-9) out->orientation_error = 0;
  return true;
}

}  // namespace reach::engine_detail
