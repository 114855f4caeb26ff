#include "reach/engine/reach.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "reach/ik/assert.h"
#include "reach/ik/math.h"
#include "reach_state.h"

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

constexpr int kContactBuffer = 64;  // body check: contacts kept per query
constexpr LimbKind kLegs[2] = {LimbKind::kRightLeg, LimbKind::kLeftLeg};

bool IsRigid(const Transform& t) { return IsFinite(t.translation) && IsUnit(t.rotation); }

bool ValidTarget(const HandTarget& t) {
  return IsFinite(t.position_ws) && (!t.has_orientation || IsUnit(t.orientation_ws)) &&
         IsFinite(t.duration);
}

bool GoalLevelFailure(LimbStatus s) {
  return s == LimbStatus::kUnreachableFar || s == LimbStatus::kUnreachableNear ||
         s == LimbStatus::kDegenerate || s == LimbStatus::kInvalidInput;
}

// The swivel search with continuity (beyond the paper, which notes it lacks
// it): a previous swivel that is still valid is kept, moved at most
// `max_drift` toward the preferred search.initial; otherwise the paper's
// search runs, starting from the previous swivel when there is one.
LimbSolution SolveContinuous(const Limb& limb, const LimbGoal& goal, const SwivelSearch& search,
                             bool has_prev, double prev, double max_drift,
                             SwivelPredicate predicate) {
  if (!has_prev || !IsFinite(prev)) return SolveWithSearch(limb, goal, search, predicate);
  const double start = std::clamp(prev, search.min, search.max);
  const double toward = start + std::clamp(search.initial - start, -max_drift, max_drift);
  // The candidates count against search.max_tests as the search's own do
  // (joint-limited ones too), so that the bound holds for the whole tick.
  int tests = 0;
  LimbSolution last;
  const double candidates[2] = {toward, start};
  for (int c = 0; c < (toward == start ? 1 : 2); ++c) {
    LimbSolution s = Solve(limb, goal, candidates[c]);
    if (GoalLevelFailure(s.status)) return s;
    ++tests;
    if (s.ok()) {
      if (!predicate || predicate(s)) {
        s.tests = tests;
        return s;
      }
      s.status = LimbStatus::kCollision;
      s.margin = 0;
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
  LimbSolution s = SolveWithSearch(limb, goal, from_prev, predicate);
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
    SwivelSearch search = DefaultSearch(leg.kind);
    search.initial = rc.leg_swivel[i];
    const bool has_prev = rc.settings.continuity && rc.leg_has_prev[i];
    const LimbSolution s =
        SolveContinuous(leg.limb, goal, search, has_prev, rc.leg_prev_swivel[i], max_drift, {});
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

void SolveCharacter(CharacterComponent& cc, ReachComponent& rc, CollisionWorld* collision,
                    double dt) {
  const Clock::time_point start = Clock::now();
  const Character& ch = *cc.character;
  const Skeleton& sk = ch.skeleton();
  Pose& pose = cc.pose;
  ReachOutcome& out = rc.outcome;
  out = ReachOutcome{};
  if (!IsRigid(cc.model_to_world)) {
    // A placement the game broke: say so and leave the pose as it was.
    out.status = LimbStatus::kInvalidInput;
    out.stage = ReachStage::kBody;
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return;
  }
  const bool use_collision = collision != nullptr && rc.body.valid();
  const double max_drift = rc.settings.swivel_rate * dt;

  // Step 2: the behaviors at the goals' shoulder swings (paper "Overall Method").
  std::array<bool, 2> reaching{};
  int behaving[2];
  int behaving_count = 0;
  for (int h = 0; h < 2; ++h) {
    ReachHand& hand = rc.hands[h];
    LimbOutcome& ao = out.arms[h];
    ao.active = hand.active;
    if (!hand.active) continue;
    if (!hand.goal_valid) {
      ao.status = LimbStatus::kInvalidInput;
      continue;
    }
    reaching[h] = true;
    hand.weight = 0;
    if (!rc.binding || !rc.behaviors[h]) continue;
    const Vector3d target_bs = rc.init_shoulder_ms[h].Inverse() * hand.goal_ms;
    Vector2d swing;
    double distance = 0;
    if (!TargetSwing(target_bs, &swing, &distance)) continue;  // at the shoulder
    if (rc.behaviors[h]->Evaluate(swing, &hand.cursor, &hand.sample) == BehaviorStatus::kInvalidInput)
      continue;
    // A weight function AddCharacter accepted fails only for a non-finite
    // distance, and then gives u = 0: the initial posture.
    static_cast<void>(EvaluateWeight(rc.weight, distance, &hand.weight));
    behaving[behaving_count++] = h;
  }
  double u = 0;
  if (behaving_count == 2) {
    // Two-arm control: joints both set are blended, the others copied.
    // right_weight is finite (settings are checked), so the merge succeeds.
    static_cast<void>(MergeArmPostures(rc.hands[1].sample.posture, rc.hands[0].sample.posture,
                                       rc.settings.right_weight, &rc.merged));
    u = std::max(rc.hands[0].weight, rc.hands[1].weight);
  } else if (behaving_count == 1) {
    rc.merged = rc.hands[behaving[0]].sample.posture;
    u = rc.hands[behaving[0]].weight;
  }
  out.weight = u;

  // Step 3: p_bh = interp(p_init, p_B, u), legs holding the feet; lower u
  // while the body collides with the environment or a leg fails.
  const int steps = std::max(1, rc.settings.correction_steps);
  LegResult legs;
  bool body_free = true;
  for (int k = 0; k <= steps; ++k) {
    const double uk = behaving_count == 0 ? 0.0 : u * (1.0 - double(k) / double(steps));
    pose.local = rc.init_pose.local;
    if (behaving_count > 0) {
      // uk is within [0, 1] and both postures are on the behaviors' layout.
      static_cast<void>(InterpBehavior(rc.init_posture, rc.merged, uk, &rc.blended));
      rc.binding->Apply(rc.blended, &pose);
    }
    UpdateModel(sk, &pose);
    legs = SolveLegs(ch, rc, max_drift, &pose, &out);  // keeps the legs' subtrees current
    body_free = true;
    out.body_part = out.body_other = {};
    if (use_collision) {
      SyncBones(cc, rc, *collision);
      body_free = BodyFree(*collision, rc, reaching, &out);
    }
    out.weight_used = uk;
    if ((legs.ok && body_free) || uk == 0.0) break;
    ++out.corrections;
  }
  out.body_collides = !body_free;
  for (int i = 0; i < 2; ++i) {
    if (out.legs[i].status != LimbStatus::kReached) continue;
    rc.leg_prev_swivel[i] = legs.swivel[i];
    rc.leg_has_prev[i] = true;
  }

  // Step 4: each reaching arm by analytical IK and the swivel search, the
  // validity predicate being joint limits plus the collision world.
  for (int h = 0; h < 2; ++h) {
    if (!reaching[h]) continue;
    ReachHand& hand = rc.hands[h];
    LimbOutcome& ao = out.arms[h];
    const LimbAdapter& arm = ch.limb(ArmOf(static_cast<Hand>(h)));
    const LimbGoal goal =
        LimbGoalInFrame(LimbBaseFrame(arm, pose), hand.goal_ms, hand.goal_orientation_ms,
                        hand.target.has_orientation, true);
    const bool sampled = behaving_count > 0 &&
                         (behaving[0] == h || (behaving_count == 2 && behaving[1] == h));
    const SwivelSearch& search = sampled ? hand.sample.search : rc.settings.arm_search[h];
    const std::span<Transform> chain_ms(rc.chain_ms.data(), arm.chain.size());
    const std::span<BonePlacement> placements(rc.placements.data(), arm.chain.size());
    const Eigen::Isometry3d to_world = cc.model_to_world.ToIsometry();
    auto collision_free = [&](const LimbSolution& candidate) {
      LimbChainModel(ch, arm, candidate.config, pose, chain_ms);
      for (size_t k = 0; k < chain_ms.size(); ++k) {
        placements[k].bone = arm.chain[k];
        placements[k].bone_ws = to_world * chain_ms[k].ToIsometry();
      }
      QueryOptions options;
      options.environment = true;
      options.self = rc.settings.self_collision;
      options.clearance = rc.settings.clearance;
      options.first_contact_only = true;
      const CollisionReport r =
          collision->QueryParts(rc.body, placements, std::span<Contact>(rc.contacts.data(), 1), options);
      ++out.collision_queries;
      if (r.status != CollisionStatus::kOk) return false;
      if (r.collides) {
        ao.part = rc.contacts[0].part;
        ao.other = rc.contacts[0].other;
        return false;
      }
      return true;
    };
    SwivelPredicate predicate;
    if (use_collision) predicate = collision_free;
    const bool has_prev = rc.settings.continuity && hand.has_prev;
    const LimbSolution s =
        SolveContinuous(arm.limb, goal, search, has_prev, hand.prev_swivel, max_drift, predicate);
    RecordSolution(s, &ao);
    if (s.status != LimbStatus::kCollision) ao.part = ao.other = {};
    if (s.ok()) {
      ApplyLimbConfig(ch, arm, s.config, &pose);
      hand.prev_config = s.config;
      hand.prev_swivel = s.swivel;
      hand.has_prev = true;
      ao.arrived = !hand.moving;
    } else if (hand.has_prev) {
      ApplyLimbConfig(ch, arm, hand.prev_config, &pose);  // hold the last reached arm
    }
    if (use_collision && h == 0 && reaching[1]) SyncBones(cc, rc, *collision);
  }
  if (use_collision) SyncBones(cc, rc, *collision);

  // Step 5: the outcome, first failure in stage order.
  out.status = LimbStatus::kReached;
  out.stage = ReachStage::kNone;
  auto fail = [&](LimbStatus status, ReachStage stage) {
    if (out.stage != ReachStage::kNone) return;
    out.status = status;
    out.stage = stage;
  };
  if (!body_free) fail(LimbStatus::kCollision, ReachStage::kBody);
  if (out.arms[0].active && !out.arms[0].ok()) fail(out.arms[0].status, ReachStage::kRightArm);
  if (out.arms[1].active && !out.arms[1].ok()) fail(out.arms[1].status, ReachStage::kLeftArm);
  if (!out.legs[0].ok()) fail(out.legs[0].status, ReachStage::kRightLeg);
  if (!out.legs[1].ok()) fail(out.legs[1].status, ReachStage::kLeftLeg);
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
}

template <typename F>
void ForEachCharacter(World& world, const TickOptions& options, F&& f) {
  World::IterationLock<CharacterComponent, ReachComponent> lock(world);
  const std::span<const Entity> entities = world.EntitiesWith<ReachComponent>();
  const std::span<ReachComponent> reach = world.Components<ReachComponent>();
  auto body = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      CharacterComponent* cc = world.Get<CharacterComponent>(entities[i]);
      if (cc != nullptr) f(*cc, reach[i]);
    }
  };
  const int n = static_cast<int>(entities.size());
  if (options.pool != nullptr) {
    options.pool->ParallelFor(n, options.grain, body);
  } else {
    body(0, n);
  }
}

void Fail(const std::string& message) { throw std::invalid_argument("AddCharacter: " + message); }

// Why settings are out of range, or null when they are within.
const char* SettingsError(const ReachSettings& st) {
  if (!IsFinite(st.right_weight)) return "right_weight must be finite";
  if (st.correction_steps < 1) return "correction_steps must be >= 1";
  if (!IsFinite(st.swivel_rate) || st.swivel_rate < 0) return "swivel_rate must be finite and >= 0";
  if (!IsFinite(st.clearance) || st.clearance < 0) return "clearance must be finite and >= 0";
  double duration = 0;
  if (FittsDuration(st.fitts, 0, &duration) != ReachMotionStatus::kOk) return "fitts law out of range";
  for (const SwivelSearch& search : st.arm_search) {
    if (!IsValid(search)) return "arm_search out of range";
  }
  return nullptr;
}

}  // namespace

const char* ToString(Hand hand) { return hand == Hand::kRight ? "right" : "left"; }

const char* ToString(ReachStage stage) {
  switch (stage) {
    case ReachStage::kNone: return "none";
    case ReachStage::kBody: return "body";
    case ReachStage::kRightArm: return "right-arm";
    case ReachStage::kLeftArm: return "left-arm";
    case ReachStage::kRightLeg: return "right-leg";
    case ReachStage::kLeftLeg: return "left-leg";
  }
  return "unknown";
}

const char* ToString(TargetStatus status) {
  switch (status) {
    case TargetStatus::kOk: return "ok";
    case TargetStatus::kStaleEntity: return "stale_entity";
    case TargetStatus::kInvalidTarget: return "invalid_target";
    case TargetStatus::kInvalidSettings: return "invalid_settings";
  }
  return "unknown";
}

Entity AddCharacter(World& world, const CharacterSetup& setup, CollisionWorld* collision) {
  if (!setup.character) Fail("no character");
  const Character& ch = *setup.character;
  const Skeleton& sk = ch.skeleton();
  const int n = sk.joint_count();
  if (!IsRigid(setup.model_to_world)) Fail("model_to_world must be finite with a unit rotation");
  const ReachSettings& st = setup.settings;
  if (const char* why = SettingsError(st)) Fail(std::string("settings: ") + why);

  std::shared_ptr<const PostureLayout> layout;
  for (const auto& b : setup.behaviors) {
    if (!b) continue;
    if (!layout) layout = b->layout();
    if (b->layout() != layout) Fail("the two behaviors must share one posture layout");
  }

  CharacterComponent cc;
  cc.character = setup.character;
  cc.model_to_world = setup.model_to_world;
  cc.pose = setup.initial_pose ? *setup.initial_pose : MakeRestPose(sk);
  if (static_cast<int>(cc.pose.local.size()) != n) Fail("initial pose has the wrong joint count");
  cc.pose.model.resize(n);
  for (const Transform& t : cc.pose.local)
    if (!IsRigid(t)) Fail("initial pose has a non-rigid joint transform");
  UpdateModel(sk, &cc.pose);

  ReachComponent rc;
  rc.behaviors = setup.behaviors;
  rc.settings = st;
  const LimbAdapter& right = ch.limb(LimbKind::kRightArm);
  if (setup.weight) {
    rc.weight = *setup.weight;
  } else {
    rc.weight.kind = WeightKind::kQuadratic;
    rc.weight.arm_length = right.limb.upper + right.limb.lower + right.limb.end_offset.norm();
    rc.weight.k = 0.8;
  }
  if (!IsValid(rc.weight)) Fail("weight function out of range");
  rc.init_pose = cc.pose;
  if (layout) {
    rc.binding = std::make_shared<const PostureBinding>(setup.character, layout);
    rc.init_posture = Posture(layout);
    rc.binding->Read(cc.pose, &rc.init_posture);
    rc.merged = Posture(layout);
    rc.blended = Posture(layout);
  }
  size_t max_chain = 0;
  for (int h = 0; h < 2; ++h) {
    const LimbAdapter& arm = ch.limb(ArmOf(static_cast<Hand>(h)));
    rc.init_shoulder_ms[h] = LimbBaseFrame(arm, cc.pose);
    if (rc.behaviors[h]) rc.hands[h].sample = rc.behaviors[h]->MakeSample();
    rc.arm_joints[h].assign(n, 0);
    for (int j = 0; j < n; ++j) rc.arm_joints[h][j] = sk.IsAncestor(arm.base, j) ? 1 : 0;
    max_chain = std::max(max_chain, arm.chain.size());
  }
  for (int i = 0; i < 2; ++i) {
    const LimbAdapter& leg = ch.limb(kLegs[i]);
    rc.feet_ms[i] = ReadLimbEnd(leg, cc.pose);
    // The preferred knee swivel: p_init's, unless its leg is straight (no swivel).
    const SwivelSearch search = DefaultSearch(leg.kind);
    rc.leg_swivel[i] = search.initial;
    const Transform frame_inv = LimbBaseFrame(leg, cc.pose).Inverse();
    double phi = 0;
    if (SwivelFromMid(leg.limb, frame_inv * rc.feet_ms[i].end, frame_inv * rc.feet_ms[i].mid, &phi) &&
        phi >= search.min && phi <= search.max) {
      const Vector3d thigh = frame_inv * rc.feet_ms[i].mid;
      const Vector3d shin = frame_inv * rc.feet_ms[i].end - thigh;
      // A bend of less than a degree says nothing about where the knee points.
      if (thigh.normalized().dot(shin.normalized()) < std::cos(Deg(1))) rc.leg_swivel[i] = phi;
    }
  }
  rc.chain_ms.resize(max_chain);
  rc.placements.resize(max_chain);

  if (collision != nullptr) {
    std::vector<Eigen::Isometry3d> rest_ms(n);
    for (int j = 0; j < n; ++j) rest_ms[j] = sk.rest_model(j).ToIsometry();
    const std::vector<BodyPartDesc> parts =
        setup.parts.empty() ? FitCapsulesFromSkeleton(sk.parents(), rest_ms, sk.names()) : setup.parts;
    const AddBodyResult added = collision->AddBody(sk.parents(), rest_ms, parts, setup.filter);
    if (!added.ok()) Fail(std::string("collision body: ") + ToString(added.status));
    rc.body = added.id;
    rc.bones_ms.resize(n);
    rc.contacts.resize(kContactBuffer);
    SyncBones(cc, rc, *collision);
  }

  const Entity e = world.Create();
  world.Add<CharacterComponent>(e, std::move(cc));
  world.Add<ReachComponent>(e, std::move(rc));
  return e;
}

bool RemoveCharacter(World& world, Entity entity, CollisionWorld* collision) {
  if (!world.Alive(entity)) return false;
  if (const ReachComponent* rc = world.Get<ReachComponent>(entity);
      rc != nullptr && collision != nullptr && rc->body.valid()) {
    // kUnknownId: the game removed the body already; the character goes all the same.
    static_cast<void>(collision->RemoveBody(rc->body));
  }
  return world.Destroy(entity);
}

TargetStatus SetReachTarget(World& world, Entity entity, Hand hand, const HandTarget& target) {
  ReachComponent* rc = world.Get<ReachComponent>(entity);
  const CharacterComponent* cc = world.Get<CharacterComponent>(entity);
  if (rc == nullptr || cc == nullptr) return TargetStatus::kStaleEntity;
  if (!ValidTarget(target)) return TargetStatus::kInvalidTarget;
  ReachHand& h = rc->hands[hand];
  if (target.animate) {
    const LimbEnd now = ReadLimbEnd(cc->character->limb(ArmOf(hand)), cc->pose);
    const Vector3d from_ws = cc->model_to_world * now.effector;
    const Quaterniond from_q = (cc->model_to_world.rotation * now.orientation).normalized();
    const Quaterniond to_q = target.has_orientation ? target.orientation_ws : from_q;
    ReachMotionStatus status;
    const bool replan = h.active && h.moving;
    if (target.duration > 0) {
      status = replan ? h.motion.Retarget(rc->time, target.position_ws, to_q, target.duration)
                      : h.motion.Start(rc->time, from_ws, from_q, target.position_ws, to_q,
                                       target.duration);
    } else {
      status = replan ? h.motion.Retarget(rc->time, target.position_ws, to_q, rc->settings.fitts)
                      : h.motion.Start(rc->time, from_ws, from_q, target.position_ws, to_q,
                                       rc->settings.fitts);
    }
    if (status != ReachMotionStatus::kOk) return TargetStatus::kInvalidTarget;
    h.moving = true;
  } else {
    h.moving = false;
  }
  h.target = target;
  h.active = true;
  return TargetStatus::kOk;
}

TargetStatus ClearReachTarget(World& world, Entity entity, Hand hand) {
  ReachComponent* rc = world.Get<ReachComponent>(entity);
  if (rc == nullptr || world.Get<CharacterComponent>(entity) == nullptr)
    return TargetStatus::kStaleEntity;
  ReachHand& h = rc->hands[hand];
  h.active = false;
  h.moving = false;
  h.goal_valid = false;
  h.has_prev = false;
  return TargetStatus::kOk;
}

TargetStatus SetReachSettings(World& world, Entity entity, const ReachSettings& settings) {
  ReachComponent* rc = world.Get<ReachComponent>(entity);
  if (rc == nullptr || world.Get<CharacterComponent>(entity) == nullptr)
    return TargetStatus::kStaleEntity;
  if (SettingsError(settings) != nullptr) return TargetStatus::kInvalidSettings;
  rc->settings = settings;
  return TargetStatus::kOk;
}

const ReachSettings* GetReachSettings(const World& world, Entity entity) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  return rc == nullptr ? nullptr : &rc->settings;
}

std::optional<HandGoal> GetHandGoal(const World& world, Entity entity, Hand hand) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  const CharacterComponent* cc = world.Get<CharacterComponent>(entity);
  if (rc == nullptr || cc == nullptr) return std::nullopt;
  const ReachHand& h = rc->hands[hand];
  HandGoal g;
  g.active = h.active;
  g.target = h.target;
  g.moving = h.moving;
  g.valid = h.active && h.goal_valid;
  g.position_ws = cc->model_to_world * h.goal_ms;
  g.orientation_ws = (cc->model_to_world.rotation * h.goal_orientation_ms).normalized();
  return g;
}

const ReachMotion* GetReachMotion(const World& world, Entity entity, Hand hand) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  if (rc == nullptr || !rc->hands[hand].active || !rc->hands[hand].moving) return nullptr;
  return &rc->hands[hand].motion;
}

const BehaviorSample* GetBehaviorSample(const World& world, Entity entity, Hand hand) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  if (rc == nullptr || !rc->behaviors[hand]) return nullptr;
  return &rc->hands[hand].sample;
}

double GetReachTime(const World& world, Entity entity) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  return rc == nullptr ? 0.0 : rc->time;
}

std::optional<ReachAnchors> GetReachAnchors(const World& world, Entity entity) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  const CharacterComponent* cc = world.Get<CharacterComponent>(entity);
  if (rc == nullptr || cc == nullptr) return std::nullopt;
  ReachAnchors a;
  for (const Hand h : kHands) a.shoulder_ws[h] = cc->model_to_world * rc->init_shoulder_ms[h];
  for (int i = 0; i < 2; ++i) {
    const LimbEnd& f = rc->feet_ms[i];
    LimbEnd& out = a.feet_ws[i];
    out.mid = cc->model_to_world * f.mid;
    out.end = cc->model_to_world * f.end;
    out.effector = cc->model_to_world * f.effector;
    out.orientation = (cc->model_to_world.rotation * f.orientation).normalized();
  }
  return a;
}

const Pose* GetInitialPose(const World& world, Entity entity) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  return rc == nullptr ? nullptr : &rc->init_pose;
}

CharacterBodyId GetCollisionBody(const World& world, Entity entity) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  return rc == nullptr ? CharacterBodyId{} : rc->body;
}

const Pose* GetPose(const World& world, Entity entity) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(entity);
  return cc == nullptr ? nullptr : &cc->pose;
}

const ReachOutcome* GetOutcome(const World& world, Entity entity) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  return rc == nullptr ? nullptr : &rc->outcome;
}

std::optional<LimbEnd> GetHandWorld(const World& world, Entity entity, Hand hand) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(entity);
  if (cc == nullptr) return std::nullopt;
  LimbEnd e = ReadLimbEnd(cc->character->limb(ArmOf(hand)), cc->pose);
  e.mid = cc->model_to_world * e.mid;
  e.end = cc->model_to_world * e.end;
  e.effector = cc->model_to_world * e.effector;
  e.orientation = cc->model_to_world.rotation * e.orientation;
  return e;
}

void ReachMotionSystem(World& world, const TickOptions& options) {
  const double dt = IsFinite(options.dt) && options.dt > 0 ? options.dt : 0.0;
  ForEachCharacter(world, options, [&](CharacterComponent& cc, ReachComponent& rc) {
    rc.time += dt;
    const Transform world_to_model = cc.model_to_world.Inverse();
    for (ReachHand& hand : rc.hands) {
      hand.goal_valid = false;
      if (!hand.active) continue;
      Vector3d p_ws = hand.target.position_ws;
      Quaterniond q_ws = hand.target.orientation_ws;
      if (hand.moving) {
        reach::HandState state;
        if (hand.motion.Evaluate(rc.time, &state) != ReachMotionStatus::kOk) continue;
        p_ws = state.position;
        q_ws = state.orientation;
        if (state.done) hand.moving = false;
      }
      hand.goal_ms = world_to_model * p_ws;
      hand.goal_orientation_ms = (world_to_model.rotation * q_ws).normalized();
      hand.goal_valid = IsFinite(hand.goal_ms) && IsUnit(hand.goal_orientation_ms);
    }
  });
}

void ReachSolveSystem(World& world, const TickOptions& options) {
  const double dt = IsFinite(options.dt) && options.dt > 0 ? options.dt : 0.0;
  ForEachCharacter(world, options, [&](CharacterComponent& cc, ReachComponent& rc) {
    SolveCharacter(cc, rc, options.collision, dt);
  });
}

void Tick(World& world, const TickOptions& options) {
  ReachMotionSystem(world, options);
  ReachSolveSystem(world, options);
}

uint64_t HashPoses(const World& world) {
  // FNV-1a over the bits of every model transform, in dense order.
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, size_t size) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  };
  const std::span<const Entity> entities = world.EntitiesWith<CharacterComponent>();
  for (const Entity e : entities) {
    mix(&e.index, sizeof e.index);
    const CharacterComponent* cc = world.Get<CharacterComponent>(e);
    for (const Transform& t : cc->pose.model) {
      const double v[7] = {t.translation.x(), t.translation.y(), t.translation.z(),
                           t.rotation.w(),    t.rotation.x(),    t.rotation.y(),
                           t.rotation.z()};
      mix(v, sizeof v);
    }
  }
  return h;
}

}  // namespace reach
