#include "reach/engine/reach.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "fnv1a.h"
#include "reach/ik/assert.h"
#include "reach/ik/math.h"
#include "reach_state.h"
#include "reach_tick.h"

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr int kContactBuffer = 64;  // body check: contacts kept per query
constexpr LimbKind kLegs[2] = {LimbKind::kRightLeg, LimbKind::kLeftLeg};

void SyncBones(const CharacterComponent& cc, ReachComponent& rc, CollisionWorld& collision) {
  for (size_t j = 0; j < rc.bones_ms.size(); ++j) rc.bones_ms[j] = cc.pose.model[j].ToIsometry();
  const CollisionStatus status =
      collision.SetBoneTransforms(rc.body, cc.model_to_world.ToIsometry(), rc.bones_ms);
  REACH_ASSERT(status == CollisionStatus::kOk, "the character's collision body was removed");
}

bool IsRigid(const Transform& t) { return IsFinite(t.translation) && IsUnit(t.rotation); }

bool ValidTarget(const HandTarget& t) {
  return IsFinite(t.position_ws) && (!t.has_orientation || IsUnit(t.orientation_ws)) &&
         IsFinite(t.duration) && (!t.has_velocity || IsFinite(t.velocity_ws));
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
  if (!IsFinite(st.orientation_rate) || st.orientation_rate <= 0)
    return "orientation_rate must be finite and > 0";
  if (!IsFinite(st.wrist_relax_time) || st.wrist_relax_time <= 0)
    return "wrist_relax_time must be finite and > 0";
  if (!IsValid(st.catch_up)) return "catch_up out of range";
  if (!IsValid(st.tracking)) return "tracking out of range";
  if (!IsFinite(st.release_time) || st.release_time < 0) return "release_time must be finite and >= 0";
  if (!IsFinite(st.max_grasp_mass) || st.max_grasp_mass <= 0) return "max_grasp_mass must be finite and > 0";
  if (!IsFinite(st.grasp_reach) || st.grasp_reach < 0) return "grasp_reach must be finite and >= 0";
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
  if (!engine_detail::ValidPlacement(setup.model_to_world)) {
    Fail("model_to_world must have a unit rotation and a finite translation within +-1e6 m "
         "(kMaxCollisionCoordinate)");
  }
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
  // p_init's limbs as the 7-DOF model holds them: a rig's rest or first
  // frame may bend a knee or an elbow about an axis the model has not (its
  // mid joint has flexion and twist only), which the first solve of that
  // limb would otherwise take away in one tick.
  for (const LimbKind kind : {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                              LimbKind::kLeftLeg}) {
    const LimbAdapter& limb = ch.limb(kind);
    ApplyLimbConfig(ch, limb, ReadLimbConfig(ch, limb, cc.pose), &cc.pose);
  }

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
    // The knee swivel p_init has (its limb plane's, which a straight leg
    // still has): preferred, and the first tick's start, so that the first
    // tick keeps p_init's knees where the feet hold.
    double phi = DefaultSearch(leg.kind).initial;
    if (!SwivelOf(leg.limb, ReadLimbConfig(ch, leg, cc.pose), &phi) || !IsFinite(phi)) {
      phi = DefaultSearch(leg.kind).initial;
    }
    rc.leg_swivel[i] = phi;
    rc.leg_prev_swivel[i] = phi;
    rc.leg_has_prev[i] = true;
  }
  rc.chain_ms.resize(max_chain);
  rc.placements.resize(max_chain);
  rc.plan_pose = cc.pose;
  rc.plan_scratch = std::make_unique<SwivelPlanScratch>();
  if (layout) {
    rc.plan_sample = setup.behaviors[rc.behaviors[0] ? 0 : 1]->MakeSample();
    rc.plan_merged = Posture(layout);
    rc.plan_blended = Posture(layout);
  }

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
  if (!engine_detail::StartTarget(*cc, *rc, hand, target)) return TargetStatus::kInvalidTarget;
  return TargetStatus::kOk;
}

TargetStatus ClearReachTarget(World& world, Entity entity, Hand hand) {
  ReachComponent* rc = world.Get<ReachComponent>(entity);
  if (rc == nullptr || world.Get<CharacterComponent>(entity) == nullptr)
    return TargetStatus::kStaleEntity;
  engine_detail::ReleaseTarget(*rc, hand);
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
    engine_detail::AdvanceGoals(cc, rc, dt);
  });
}

void ReachSolveSystem(World& world, const TickOptions& options) {
  const double dt = IsFinite(options.dt) && options.dt > 0 ? options.dt : 0.0;
  ForEachCharacter(world, options, [&](CharacterComponent& cc, ReachComponent& rc) {
    engine_detail::SolveCharacter(cc, rc, options.collision, dt);
  });
}

void Tick(World& world, const TickOptions& options) {
  ReachMotionSystem(world, options);
  ReachSolveSystem(world, options);
}

uint64_t HashPoses(const World& world) {
  // FNV-1a over the bits of every model transform, in dense order.
  engine_detail::Fnv1a h;
  auto mix = [&](const void* data, size_t size) { h.Mix(data, size); };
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
  return h.value();
}

}  // namespace reach
