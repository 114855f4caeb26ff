// One character's tick (reach.h's file comment, steps 2-5), step by step.
#include "reach_tick.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "reach/ik/assert.h"
#include "reach/ik/math.h"
#include "collision_geometry.h"
#include "reach_arm.h"
#include "reach_plan.h"

namespace reach::engine_detail {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

constexpr LimbKind kLegs[2] = {LimbKind::kRightLeg, LimbKind::kLeftLeg};
// How fast a corrected body posture comes back toward its behavior, u per second.
constexpr double kWeightRecovery = 2.0;
// s: how long a second hand's posture takes to join the two-arm blend, and
// a leaving hand's to leave the body's posture (slower: the body may come
// back from a deep bend).
constexpr double kShareTime = 0.25;
constexpr double kLeaveTime = 0.5;
// A goal that moves more than this in one tick has jumped, m (reach_arm.cc).
constexpr double kJump = 0.05;
// How fast a slowed motion gets its speed back (and slows down), per second.
constexpr double kSpeedChange = 5.0;

bool GoalLevelFailure(LimbStatus s) {
  return s == LimbStatus::kUnreachableFar || s == LimbStatus::kUnreachableNear ||
         s == LimbStatus::kDegenerate || s == LimbStatus::kInvalidInput;
}

// The legs' swivel search with continuity: a previous swivel that is still
// valid is kept, moved at most `max_drift` toward the preferred one;
// otherwise the paper's search runs, starting from the previous swivel.
LimbSolution SolveContinuous(const Limb& limb, const LimbGoal& goal, const SwivelSearch& search,
                             bool has_prev, double prev, double max_drift) {
  if (!has_prev || !IsFinite(prev)) return SolveWithSearch(limb, goal, search);
  const double start = std::clamp(prev, search.min, search.max);
  const double toward = start + std::clamp(search.initial - start, -max_drift, max_drift);
  // The candidates count against search.max_tests as the search's own do.
  int tests = 0;
  LimbSolution last;
  const double candidates[2] = {toward, start};
  for (int c = 0; c < (toward == start ? 1 : 2); ++c) {
    LimbSolution s = Solve(limb, goal, candidates[c]);
    if (GoalLevelFailure(s.status)) return s;
    ++tests;
    if (s.ok()) {
      s.tests = tests;
      return s;
    }
    last = s;
  }
  if (tests >= search.max_tests) {
    last.tests = tests;
    return last;
  }
  SwivelSearch from_prev = search;
  from_prev.initial = start;
  from_prev.max_tests = search.max_tests - tests;
  LimbSolution s = SolveWithSearch(limb, goal, from_prev);
  s.tests += tests;
  return s;
}

void RecordSolution(const LimbSolution& s, LimbOutcome* out) {
  out->status = s.status;
  out->joint = s.joint;
  out->margin = s.margin;
  out->swivel = s.swivel;
  out->tests = s.tests;
}

void SyncBones(const CharacterComponent& cc, ReachComponent& rc, CollisionWorld& collision) {
  for (size_t j = 0; j < rc.bones_ms.size(); ++j) rc.bones_ms[j] = cc.pose.model[j].ToIsometry();
  // The placement is rigid (checked by the tick) and the pose finite (the
  // tick never writes a non-finite one), so only a removed body can fail.
  const CollisionStatus status =
      collision.SetBoneTransforms(rc.body, cc.model_to_world.ToIsometry(), rc.bones_ms);
  REACH_ASSERT(status == CollisionStatus::kOk, "the character's collision body was removed");
}

struct LegResult {
  bool ok = true;
  std::array<double, 2> swivel{};
};

// Leg IK: both end joints back where p_init had them, position and orientation.
LegResult SolveLegs(const Character& ch, ReachComponent& rc, double max_drift, Pose* pose,
                    ReachOutcome* out) {
  LegResult result;
  for (int i = 0; i < 2; ++i) {
    const LimbAdapter& leg = ch.limb(kLegs[i]);
    const LimbGoal goal = LimbGoalInFrame(LimbBaseFrame(leg, *pose), rc.feet_ms[i].end,
                                          rc.feet_ms[i].orientation, true, false);
    const SwivelSearch search = LegSearch(leg.kind, rc.leg_swivel[i]);
    const bool has_prev = rc.settings.continuity && rc.leg_has_prev[i];
    const LimbSolution s =
        SolveContinuous(leg.limb, goal, search, has_prev, rc.leg_prev_swivel[i], max_drift);
    LimbOutcome& lo = out->legs[i];
    lo.active = true;
    RecordSolution(s, &lo);
    if (s.ok()) {
      ApplyLimbConfig(ch, leg, s.config, pose);
      result.swivel[i] = s.swivel;
    } else {
      result.ok = false;
    }
  }
  return result;
}

// The body, except the reaching arms, against the environment and, with
// self-collision on, against itself: a behavior posture that bends the
// spine into a pony tail or a hanging arm is corrected like one that bends
// it into a table. The reaching arms' contacts are the arm search's.
bool BodyFree(const CollisionWorld& collision, ReachComponent& rc,
              const std::array<bool, 2>& reaching, ReachOutcome* out) {
  QueryOptions options;
  options.environment = true;
  options.self = rc.settings.self_collision;
  options.clearance = rc.settings.clearance;
  const CollisionReport r = collision.QueryBody(rc.body, rc.contacts, options);
  ++out->collision_queries;
  if (r.status != CollisionStatus::kOk) return false;
  auto in_reaching_arm = [&](int part) {
    const int bone = collision.PartBone(rc.body, part);  // an attached obstacle's too
    return bone >= 0 &&
           ((reaching[0] && rc.arm_joints[0][bone]) || (reaching[1] && rc.arm_joints[1][bone]));
  };
  for (int i = 0; i < r.contact_count; ++i) {
    const Contact& c = rc.contacts[i];
    if (in_reaching_arm(c.part_index) || (c.self() && in_reaching_arm(c.other_part))) continue;
    out->body_part = c.part;
    out->body_other = c.other;
    return false;
  }
  // A full buffer may hide contacts of the body behind the arms': count it as one.
  return !r.truncated;
}

// A goal that jumped takes the body with it: no recovery to wait for. A
// reach motion and a tracker set off from the hand, seeded or not; a
// tracker's goal never jumps (as for the arm, reach_arm.cc).
bool GoalJumped(const ReachHand& hand) {
  if (hand.mode == HandMode::kTrack) return false;
  const bool unseeded = !hand.has_prev && hand.mode != HandMode::kMotion;
  return hand.fresh || unseeded || (hand.goal_ws.position - hand.prev_goal_ws).norm() > kJump;
}

// Step 2: the behaviors at the goals' shoulder swings (paper "Overall Method").
struct Behaving {
  std::array<bool, 2> reaching{};  // by hand: an arm to solve
  std::array<bool, 2> sampled{};   // by hand: its behavior gave a posture this tick
  int count = 0;                   // hands whose posture is in the body's (share > 0)
  double u = 0;                    // f_weight(d): the larger of the hands' shares of it
};

// Moves each hand's share toward 1 while its behavior gives a posture, and
// toward 0 when not, over kShareTime and kLeaveTime. A lone hand joins at
// once, its rise left to u's own limit; a leaving one fades, so the last
// hand let go takes the body back to p_init gradually. A jumped goal takes
// the body at once, and every share with it. `broken`: no usable posture
// (it goes at once).
void UpdateShares(ReachComponent& rc, const Behaving& b, const std::array<bool, 2>& broken,
                  double dt) {
  const double prev[2] = {rc.hands[0].share, rc.hands[1].share};
  const bool jumped =
      (b.sampled[0] && GoalJumped(rc.hands[0])) || (b.sampled[1] && GoalJumped(rc.hands[1]));
  for (int h = 0; h < 2; ++h) {
    ReachHand& hand = rc.hands[h];
    const bool joining = b.sampled[h];
    const bool at_once =
        !rc.settings.continuity || broken[h] || jumped || (joining && prev[1 - h] == 0);
    hand.share = at_once   ? (joining ? 1.0 : 0.0)
                 : joining ? std::min(1.0, hand.share + dt / kShareTime)
                           : std::max(0.0, hand.share - dt / kLeaveTime);
  }
}

Behaving EvaluateBehaviors(ReachComponent& rc, double dt, ReachOutcome* out) {
  Behaving b;
  std::array<bool, 2> broken{};
  for (int h = 0; h < 2; ++h) {
    ReachHand& hand = rc.hands[h];
    LimbOutcome& ao = out->arms[h];
    ao.active = hand.active;
    if (!hand.active) continue;
    if (!hand.goal_valid) {
      ao.status = LimbStatus::kInvalidInput;
      broken[h] = true;
      continue;
    }
    b.reaching[h] = true;
    hand.weight = 0;
    if (!rc.binding || !rc.behaviors[h]) continue;
    const Vector3d target_bs = rc.init_shoulder_ms[h].Inverse() * hand.goal_ms;
    Vector2d swing;
    double distance = 0;
    if (!TargetSwing(target_bs, &swing, &distance)) continue;  // at the shoulder
    if (rc.behaviors[h]->Evaluate(swing, &hand.cursor, &hand.sample) == BehaviorStatus::kInvalidInput) {
      broken[h] = true;
      continue;
    }
    // A weight function AddCharacter accepted fails only for a non-finite
    // distance, and then gives u = 0: the initial posture.
    static_cast<void>(EvaluateWeight(rc.weight, distance, &hand.weight));
    b.sampled[h] = true;
  }
  UpdateShares(rc, b, broken, dt);
  // Eased, so the body sets off and settles without a kick.
  const auto ease = [](double s) { return s * s * (3.0 - 2.0 * s); };
  const double s0 = ease(rc.hands[0].share), s1 = ease(rc.hands[1].share);
  b.count = int(s0 > 0) + int(s1 > 0);
  b.u = std::max(s0 * rc.hands[0].weight, s1 * rc.hands[1].weight);
  if (b.count == 2) {
    // Two-arm control: joints both set are blended, the others copied; a
    // hand joining or leaving weighs by its share. right_weight is finite
    // (settings are checked) and the shares positive, so the merge succeeds.
    const double w = rc.settings.right_weight;
    const double right = w * s0, left = (1.0 - w) * s1;
    const double right_weight = right + left > 0 ? right / (right + left) : w;
    static_cast<void>(MergeArmPostures(rc.hands[1].sample.posture, rc.hands[0].sample.posture,
                                       right_weight, &rc.merged));
  } else if (b.count == 1) {
    rc.merged = rc.hands[s0 > 0 ? 0 : 1].sample.posture;
  }
  out->weight = b.u;
  return b;
}

// Step 3: p_bh = interp(p_init, p_B, u), legs holding the feet; u is lowered
// while the body collides with the environment or a leg fails. A corrected
// posture comes back toward its behavior at kWeightRecovery, not at once.
bool PlaceBody(CharacterComponent& cc, ReachComponent& rc, CollisionWorld* collision,
               const Behaving& b, double dt, ReachOutcome* out) {
  const Skeleton& sk = cc.character->skeleton();
  const bool use_collision = collision != nullptr && rc.body.valid();
  const double max_drift = rc.settings.swivel_rate * dt;
  const int steps = std::max(1, rc.settings.correction_steps);
  bool jumped = false;
  for (int h = 0; h < 2; ++h) jumped = jumped || (b.reaching[h] && GoalJumped(rc.hands[h]));
  const double u_top = rc.settings.continuity && rc.last_u < b.u && !jumped
                           ? std::min(b.u, rc.last_u + kWeightRecovery * dt)
                           : b.u;
  LegResult legs;
  bool body_free = true;
  for (int k = 0; k <= steps; ++k) {
    const double uk = b.count == 0 ? 0.0 : u_top * (1.0 - double(k) / double(steps));
    cc.pose.local = rc.init_pose.local;
    if (b.count > 0) {
      // uk is within [0, 1] and both postures are on the behaviors' layout.
      static_cast<void>(InterpBehavior(rc.init_posture, rc.merged, uk, &rc.blended));
      rc.binding->Apply(rc.blended, &cc.pose);
    }
    UpdateModel(sk, &cc.pose);
    legs = SolveLegs(*cc.character, rc, max_drift, &cc.pose, out);  // keeps the legs' subtrees current
    body_free = true;
    out->body_part = out->body_other = {};
    if (use_collision) {
      SyncBones(cc, rc, *collision);
      body_free = BodyFree(*collision, rc, b.reaching, out);
    }
    out->weight_used = uk;
    if ((legs.ok && body_free) || uk == 0.0) break;
    ++out->corrections;
  }
  rc.last_u = out->weight_used;
  rc.last_corrected = out->weight_used < b.u;
  out->body_collides = !body_free;
  for (int i = 0; i < 2; ++i) {
    if (out->legs[i].status != LimbStatus::kReached) continue;
    rc.leg_prev_swivel[i] = legs.swivel[i];
    rc.leg_has_prev[i] = true;
  }
  return body_free;
}

// The validity predicate of an arm: its chain against the environment and,
// with self-collision, the body; a contact is recorded in the outcome.
struct ArmCollision {
  const Character* ch;
  const LimbAdapter* arm;
  const Pose* pose;
  ReachComponent* rc;
  const CollisionWorld* collision;
  Eigen::Isometry3d to_world;
  ReachOutcome* out;
  LimbOutcome* ao;
  bool operator()(const LimbSolution& candidate) const {
    const std::span<Transform> chain_ms(rc->chain_ms.data(), arm->chain.size());
    const std::span<BonePlacement> placements(rc->placements.data(), arm->chain.size());
    LimbChainModel(*ch, *arm, candidate.config, *pose, chain_ms);
    for (size_t k = 0; k < chain_ms.size(); ++k) {
      placements[k].bone = arm->chain[k];
      placements[k].bone_ws = to_world * chain_ms[k].ToIsometry();
    }
    QueryOptions options;
    options.environment = true;
    options.self = rc->settings.self_collision;
    options.clearance = rc->settings.clearance;
    options.first_contact_only = true;
    const CollisionReport r = collision->QueryParts(
        rc->body, placements, std::span<Contact>(rc->contacts.data(), 1), options);
    ++out->collision_queries;
    if (r.status != CollisionStatus::kOk) return false;
    if (r.collides) {
      ao->part = rc->contacts[0].part;
      ao->other = rc->contacts[0].other;
      return false;
    }
    return true;
  }
};

// A released arm blends from where it was back to the body posture's arm,
// through free poses: one that would touch the world or the body is not
// taken (the body posture's own arm is then, at once).
void ReleaseArm(const CharacterComponent& cc, ReachComponent& rc, int h, double dt,
                SwivelPredicate free, Pose* pose) {
  ReachHand& hand = rc.hands[h];
  const LimbAdapter& arm = cc.character->limb(ArmOf(static_cast<Hand>(h)));
  hand.release_elapsed += dt;
  const double T = rc.settings.release_time;
  if (T <= 0 || hand.release_elapsed >= T) {
    hand.releasing = false;
    return;  // the body posture's arm, as the pose has it
  }
  const LimbConfig to = ReadLimbConfig(*cc.character, arm, *pose);
  LimbSolution blended;
  blended.status = LimbStatus::kReached;
  blended.config = hand.release_from + Bell(hand.release_elapsed / T) * (to - hand.release_from);
  for (int j : {2, 4}) {
    blended.config[j] =
        hand.release_from[j] + Bell(hand.release_elapsed / T) * WrapAngle(to[j] - hand.release_from[j]);
  }
  if (free && !free(blended)) {
    hand.releasing = false;
    return;
  }
  ApplyLimbConfig(*cc.character, arm, blended.config, pose);
}

// Where the hand is going in the end, world: the motion's or the direct
// target, the tracked target as last set, the body's grasp point.
Vector3d TargetPoint(const ReachHand& hand) {
  if (hand.mode != HandMode::kTrack) return hand.target.position_ws;
  if (hand.riding) return hand.ride_known ? hand.ride_ws.position : hand.goal_ws.position;
  return hand.sample_count > 0 ? hand.samples[0].position : hand.goal_ws.position;
}

void MeasureRemaining(const ReachComponent& rc, ReachOutcome* out) {
  for (int h = 0; h < 2; ++h) {
    const ReachHand& hand = rc.hands[h];
    LimbOutcome& ao = out->arms[h];
    ao.remaining = hand.active && hand.has_prev
                       ? (hand.achieved_ws.position - TargetPoint(hand)).norm()
                       : 0.0;
  }
}

// A hand that holds the body the other hand carries: its goal is its end
// frame on the lead hand's bone where the lead's solve put it this tick.
void FollowLead(const CharacterComponent& cc, ReachComponent& rc, Hand h, double dt) {
  ReachHand& hand = rc.hands[h];
  const int bone = cc.character->limb(ArmOf(h == Hand::kRight ? Hand::kLeft : Hand::kRight)).end;
  const Eigen::Isometry3d g = cc.model_to_world.ToIsometry() * cc.pose.model[static_cast<size_t>(bone)].ToIsometry() *
                              hand.follow_in_lead;
  const Vector3d p = g.translation();
  if (dt > 0) hand.goal_ws.velocity = (p - hand.goal_ws.position) / dt;
  hand.goal_ws.position = p;
  hand.goal_ws.orientation = Quaterniond(g.linear()).normalized();
  const Transform world_to_model = cc.model_to_world.Inverse();
  hand.goal_ms = world_to_model * p;
  hand.goal_orientation_ms = (world_to_model.rotation * hand.goal_ws.orientation).normalized();
  hand.goal_valid = IsFinite(hand.goal_ms) && IsUnit(hand.goal_orientation_ms);
}

// Step 4: each reaching arm by analytical IK with continuity (reach_arm.cc),
// the validity predicate being joint limits plus the collision world.
void SolveArms(CharacterComponent& cc, ReachComponent& rc, CollisionWorld* collision,
               const Behaving& b, double dt, ReachOutcome* out) {
  const Character& ch = *cc.character;
  const bool use_collision = collision != nullptr && rc.body.valid();
  // The second hand of a two-hand carry after the lead.
  const bool left_first = rc.hands[0].follows.valid();
  for (int i = 0; i < 2; ++i) {
    const int h = left_first ? 1 - i : i;
    ReachHand& hand = rc.hands[h];
    LimbOutcome& ao = out->arms[h];
    const LimbAdapter& arm = ch.limb(ArmOf(static_cast<Hand>(h)));
    const ArmCollision predicate{&ch, &arm, &cc.pose, &rc, collision,
                                 cc.model_to_world.ToIsometry(), out, &ao};
    if (!b.reaching[h]) {
      if (hand.releasing) {
        SwivelPredicate free;
        if (use_collision) free = predicate;
        ReleaseArm(cc, rc, h, dt, free, &cc.pose);
        ao.part = ao.other = {};
        if (use_collision && i == 0) SyncBones(cc, rc, *collision);
      }
      continue;
    }
    if (hand.follows.valid()) FollowLead(cc, rc, static_cast<Hand>(h), dt);
    ArmTick t;
    t.character = &ch;
    t.arm = &arm;
    t.pose = &cc.pose;
    t.model_to_world = cc.model_to_world;
    t.search = b.sampled[h] ? &hand.sample.search : &rc.settings.arm_search[h];
    t.settings = &rc.settings;
    t.dt = dt;
    if (use_collision) t.collision_free = predicate;
    if (!rc.settings.continuity) hand.has_prev = false;
    if (rc.settings.plan_ahead && hand.plan.needed) {
      PlanArm(cc, rc, collision, h, *t.search, out);
    }
    LimbConfig config;
    if (SolveArm(t, &hand, &ao, &config)) ApplyLimbConfig(ch, arm, config, &cc.pose);
    if (ao.status != LimbStatus::kCollision) ao.part = ao.other = {};
    ao.arrived = ao.ok() && hand.mode != HandMode::kTrack && !hand.moving;
    ao.speed = hand.speed;
    // The motion's speed for the next tick: what the plan allows, changing
    // smoothly (it may brake harder only when a new plan asks for it).
    if (hand.mode == HandMode::kMotion && hand.moving) {
      double next = std::min(1.0, hand.speed + kSpeedChange * dt);
      if (hand.plan.valid) {
        next = std::min({next, hand.plan.plan.SpeedAllowed(hand.motion_time, kSpeedChange),
                         hand.plan.plan.SpeedAt(hand.motion_time)});
      }
      hand.speed = std::max(0.02, next);
    } else {
      hand.speed = 1;
    }
    if (use_collision && i == 0 && b.reaching[1 - h]) SyncBones(cc, rc, *collision);
  }
  if (use_collision) SyncBones(cc, rc, *collision);
}

// Step 5: the outcome, first failure in stage order.
void Summarize(bool body_free, ReachOutcome* out) {
  out->status = LimbStatus::kReached;
  out->stage = ReachStage::kNone;
  auto fail = [&](LimbStatus status, ReachStage stage) {
    if (out->stage != ReachStage::kNone) return;
    out->status = status;
    out->stage = stage;
  };
  if (!body_free) fail(LimbStatus::kCollision, ReachStage::kBody);
  if (out->arms[0].active && !out->arms[0].ok()) fail(out->arms[0].status, ReachStage::kRightArm);
  if (out->arms[1].active && !out->arms[1].ok()) fail(out->arms[1].status, ReachStage::kLeftArm);
  if (!out->legs[0].ok()) fail(out->legs[0].status, ReachStage::kRightLeg);
  if (!out->legs[1].ok()) fail(out->legs[1].status, ReachStage::kLeftLeg);
}

}  // namespace

SwivelSearch LegSearch(LimbKind kind, double preferred) {
  SwivelSearch search = DefaultSearch(kind);
  search.initial = preferred;
  // p_init's own knee is always within reach of the search.
  search.min = std::min(search.min, preferred);
  search.max = std::max(search.max, preferred);
  return search;
}

bool ValidPlacement(const Transform& t) {
  return IsUnit(t.rotation) && collision_detail::InRange(t.translation);
}

void SolveCharacter(CharacterComponent& cc, ReachComponent& rc, CollisionWorld* collision,
                    double dt) {
  const Clock::time_point start = Clock::now();
  ReachOutcome& out = rc.outcome;
  out = ReachOutcome{};
  if (!ValidPlacement(cc.model_to_world)) {
    // A placement the game broke: say so and leave the pose as it was.
    out.status = LimbStatus::kInvalidInput;
    out.stage = ReachStage::kBody;
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return;
  }
  const Behaving b = EvaluateBehaviors(rc, dt, &out);
  const bool body_free = PlaceBody(cc, rc, collision, b, dt, &out);
  SolveArms(cc, rc, collision, b, dt, &out);
  MeasureRemaining(rc, &out);
  Summarize(body_free, &out);
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace reach::engine_detail
