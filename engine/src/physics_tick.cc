#include "reach/engine/physics_tick.h"

#include <algorithm>
#include <chrono>

#include "reach/ik/math.h"
#include "reach_state.h"
#include "reach_tick.h"

namespace reach {
namespace {

using Eigen::Isometry3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// The obstacles the held part touches now (the body's contacts buffer).
template <typename F>
void ForEachTouched(const CollisionWorld& collision, ReachComponent& rc, int part, F&& f) {
  QueryOptions options;
  options.self = false;
  const CollisionReport r = collision.QueryBody(rc.body, rc.contacts, options);
  for (int i = 0; i < r.contact_count; ++i) {
    const Contact& c = rc.contacts[static_cast<size_t>(i)];
    if (c.part_index == part && c.obstacle.valid()) f(c.obstacle);
  }
}

// A held body's supports (what it touched when taken) are skipped by its
// part until it is off them: each tick each is tried again, and stays
// skipped while still touched.
void UpdateSupports(CollisionWorld& collision, ReachComponent& rc, ReachHand& hand) {
  for (ObstacleId& s : hand.supports) {
    if (!s.valid()) continue;
    if (!hand.held.valid() || hand.held_part < 0 ||
        collision.SetObstaclePairEnabled(rc.body, hand.held_part, s, true) != CollisionStatus::kOk) {
      s = {};
      continue;
    }
    bool touched = false;
    ForEachTouched(collision, rc, hand.held_part, [&](ObstacleId o) { touched = touched || o == s; });
    if (touched) {
      static_cast<void>(collision.SetObstaclePairEnabled(rc.body, hand.held_part, s, false));
    } else {
      s = {};
    }
  }
}

// The hand's grasp frame on its body where the body is after this step,
// with the grasp point's velocity (the body origin's plus the turn's) and its
// acceleration from the last tick's velocity. False: the body is gone.
bool FollowBody(const PhysicsWorld& physics, double dt, ReachHand& hand) {
  BodyState s;
  if (physics.GetState(hand.target.body, &s) != PhysicsStatus::kOk) return false;
  hand.ride_obstacle = physics.Obstacle(hand.target.body);
  HandState& g = hand.ride_ws;
  const bool known = hand.ride_known;
  hand.ride_from = g;
  g.position = s.pose_ws * hand.target.position_ws;
  g.velocity = s.linear_velocity_ws + s.angular_velocity_ws.cross(g.position - s.pose_ws.translation());
  g.acceleration = known && dt > 0 ? Vector3d((g.velocity - hand.ride_from.velocity) / dt)
                                   : Vector3d::Zero();
  if (hand.target.has_orientation) {
    g.orientation = (Quaterniond(s.pose_ws.linear()) * hand.target.orientation_ws).normalized();
    g.angular_velocity = s.angular_velocity_ws;
  } else {
    g.orientation = hand.tracker.state().orientation;
    g.angular_velocity.setZero();
  }
  hand.ride_known = IsFinite(g.position) && IsFinite(g.velocity) && IsFinite(g.acceleration) &&
                    IsFinite(g.angular_velocity);
  // The step's start: last tick's state, with the acceleration over the
  // step (the first tick has none: now's).
  if (!known || !hand.ride_known) hand.ride_from = g;
  hand.ride_from.acceleration = g.acceleration;
  return true;
}

// f(part) for each part of the hand: its bone's and those below.
template <typename F>
void ForEachHandPart(const CollisionWorld& collision, const CharacterComponent& cc, const ReachComponent& rc,
                     Hand hand, F&& f) {
  const Skeleton& sk = cc.character->skeleton();
  const int end = cc.character->limb(ArmOf(hand)).end;
  const int parts = collision.PartCount(rc.body);
  for (int p = 0; p < parts; ++p) {
    int bone = collision.PartBone(rc.body, p);
    while (bone >= 0 && bone != end) bone = sk.parent(bone);
    if (bone == end) f(p);
  }
}

// Whether the parts of the hand meet `obstacle`.
void SetHandMeets(CollisionWorld& collision, const CharacterComponent& cc, const ReachComponent& rc,
                  Hand hand, ObstacleId obstacle, bool meets) {
  ForEachHandPart(collision, cc, rc, hand, [&](int p) {
    static_cast<void>(collision.SetObstaclePairEnabled(rc.body, p, obstacle, meets));
  });
}

// Whether the parts of the hand meet `part` of the same body (self pairs).
// Only pairs the filter tests are turned off, and only those turned off
// come back.
void SetHandMeetsPart(CollisionWorld& collision, const CharacterComponent& cc, const ReachComponent& rc,
                      Hand hand, int part, bool meets) {
  ForEachHandPart(collision, cc, rc, hand, [&](int p) {
    if (p == part) return;
    const SelfPairState was = collision.SelfPair(rc.body, p, part);
    if (meets ? was == SelfPairState::kDisabledByUser : was == SelfPairState::kTested)
      static_cast<void>(collision.SetSelfPairEnabled(rc.body, p, part, meets));
  });
}

Hand OtherHand(Hand h) { return h == Hand::kRight ? Hand::kLeft : Hand::kRight; }

// The hand touches the body it rides on or holds without a contact, in the
// reach's queries and in the simulation (it does not push it away). Let go,
// it meets the body again once kClear away from it. A body the other hand
// holds is a part of the arm: the hand skips that part instead.
constexpr double kClear = 0.15;  // m, from the hand to the body's origin
void UpdateTouching(PhysicsWorld& physics, const CharacterComponent& cc, ReachComponent& rc, Hand which) {
  ReachHand& hand = rc.hands[which];
  if (!rc.body.valid()) return;
  CollisionWorld& collision = physics.collision();
  const PhysicsBodyId want = hand.held.valid()          ? hand.held
                             : hand.follows.valid()     ? hand.follows
                             : hand.active && hand.riding ? hand.target.body
                                                          : PhysicsBodyId{};
  const ReachHand& other = rc.hands[OtherHand(which)];
  const int part = want.valid() && other.held == want ? other.held_part : -1;
  if (hand.touching_part != part) {
    if (hand.touching_part >= 0) SetHandMeetsPart(collision, cc, rc, which, hand.touching_part, true);
    if (part >= 0) SetHandMeetsPart(collision, cc, rc, which, part, false);
    hand.touching_part = part;
  }
  if (hand.touching_body == want) return;
  if (hand.touching_body.valid()) {
    BodyState s;
    const bool gone = physics.GetState(hand.touching_body, &s) != PhysicsStatus::kOk;
    const bool clear = gone || (hand.achieved_ws.position - s.pose_ws.translation()).norm() > kClear;
    if (!clear && !want.valid()) return;  // still in it: not yet
    if (!gone) SetHandMeets(collision, cc, rc, which, hand.touching, true);
    hand.touching_body = {};
    hand.touching = {};
  }
  if (!want.valid()) return;
  hand.touching_body = want;
  hand.touching = physics.Obstacle(want);
  SetHandMeets(collision, cc, rc, which, hand.touching, false);
}

// f(cc, rc, hand) for both hands of every character with a ReachComponent;
// cc is null for one without a CharacterComponent.
template <typename F>
void ForEachHand(World& world, F&& f) {
  World::IterationLock<CharacterComponent, ReachComponent> lock(world);
  const std::span<const Entity> entities = world.EntitiesWith<ReachComponent>();
  const std::span<ReachComponent> reach = world.Components<ReachComponent>();
  for (size_t i = 0; i < entities.size(); ++i) {
    const CharacterComponent* cc = world.Get<CharacterComponent>(entities[i]);
    for (const Hand h : kHands) f(cc, reach[i], h);
  }
}

// The hand's bone, world.
Isometry3d BoneWorld(const CharacterComponent& cc, Hand hand) {
  const int bone = cc.character->limb(ArmOf(hand)).end;
  return cc.model_to_world.ToIsometry() * cc.pose.model[static_cast<size_t>(bone)].ToIsometry();
}

// The hands' targets on bodies where the bodies are now, and what the hands
// may touch. Returns how many hands lost their target body and were
// released.
int FollowBodies(World& world, PhysicsWorld& physics, double dt) {
  int released = 0;
  ForEachHand(world, [&](const CharacterComponent* cc, ReachComponent& rc, Hand h) {
    if (cc == nullptr) return;
    ReachHand& hand = rc.hands[h];
    if (hand.active && hand.riding && !FollowBody(physics, dt, hand)) {
      engine_detail::ReleaseTarget(rc, h);
      ++released;
    }
    if (hand.follows.valid() && !physics.Contains(hand.follows)) hand.follows = {};
    if (hand.follows.valid()) {
      // Where the lead hand left the grasp frame; the tick moves it exactly
      // with the lead's solve (SolveArms).
      const Isometry3d g = BoneWorld(*cc, OtherHand(h)) * hand.follow_in_lead;
      hand.target.position_ws = g.translation();
      hand.target.orientation_ws = Quaterniond(g.linear()).normalized();
    }
    UpdateTouching(physics, *cc, rc, h);
    UpdateSupports(physics.collision(), rc, hand);
  });
  return released;
}

bool HeldByAnyone(World& world, PhysicsBodyId body) {
  for (const ReachComponent& rc : world.Components<ReachComponent>()) {
    if (rc.hands[0].held == body || rc.hands[1].held == body) return true;
  }
  return false;
}

// Each held body where its hand's bone carries it now. Returns how many held
// bodies were gone (removed from the physics world, which detached them).
int PlaceHeld(World& world, PhysicsWorld& physics) {
  int dropped = 0;
  ForEachHand(world, [&](const CharacterComponent* cc, ReachComponent& rc, Hand h) {
    ReachHand& hand = rc.hands[h];
    if (!hand.held.valid()) return;
    if (cc == nullptr || !physics.Contains(hand.held)) {
      hand.held = {};
      ++dropped;
      return;
    }
    // A pose the physics world refuses (not finite) leaves the body where it was.
    static_cast<void>(physics.SetTransform(hand.held, BoneWorld(*cc, h) * hand.held_in_bone));
  });
  return dropped;
}

}  // namespace

const char* ToString(GraspStatus status) {
  switch (status) {
    case GraspStatus::kOk: return "ok";
    case GraspStatus::kStaleEntity: return "stale_entity";
    case GraspStatus::kStaleBody: return "stale_body";
    case GraspStatus::kNotThere: return "not_there";
    case GraspStatus::kTooHeavy: return "too_heavy";
    case GraspStatus::kWrongMotion: return "wrong_motion";
    case GraspStatus::kBusy: return "busy";
    case GraspStatus::kNotHeld: return "not_held";
  }
  return "unknown";
}

GraspStatus Grasp(World& world, Entity entity, Hand which, PhysicsWorld& physics, PhysicsBodyId body) {
  ReachComponent* rc = world.Get<ReachComponent>(entity);
  const CharacterComponent* cc = world.Get<CharacterComponent>(entity);
  if (rc == nullptr || cc == nullptr || !rc->body.valid()) return GraspStatus::kStaleEntity;
  BodyState s;
  if (physics.GetState(body, &s) != PhysicsStatus::kOk) return GraspStatus::kStaleBody;
  if (s.motion == MotionType::kStatic) return GraspStatus::kWrongMotion;
  ReachHand& h = rc->hands[which];
  const ReachHand& other = rc->hands[OtherHand(which)];
  const bool second = other.held == body;  // the other hand holds it: a two-hand carry
  if (h.held.valid() || h.follows.valid() || (!second && HeldByAnyone(world, body)) || other.follows == body)
    return GraspStatus::kBusy;
  if (physics.mass(body) > rc->settings.max_grasp_mass) return GraspStatus::kTooHeavy;
  if (!h.active || !h.riding || h.target.body != body || !h.ride_known || !h.has_prev ||
      (h.achieved_ws.position - h.ride_ws.position).norm() > rc->settings.grasp_reach) {
    return GraspStatus::kNotThere;
  }
  if (second) {
    // This hand's end frame rides on the other hand's bone from now on.
    const Isometry3d hand_ws = Eigen::Translation3d(h.achieved_ws.position) * h.achieved_ws.orientation;
    h.follows = body;
    h.follow_in_lead = BoneWorld(*cc, OtherHand(which)).inverse() * hand_ws;
    HandTarget here;
    here.position_ws = h.achieved_ws.position;
    here.orientation_ws = h.achieved_ws.orientation;
    here.animate = false;
    static_cast<void>(engine_detail::StartTarget(*cc, *rc, which, here));  // finite: the hand's own
    return GraspStatus::kOk;
  }
  const int bone = cc->character->limb(ArmOf(which)).end;
  const Isometry3d in_bone = BoneWorld(*cc, which).inverse() * s.pose_ws;
  CollisionWorld& collision = physics.collision();
  const ObstacleId obstacle = physics.Obstacle(body);
  const AttachResult attached = collision.AttachObstacle(rc->body, obstacle, bone, in_bone);
  if (!attached.ok()) return GraspStatus::kStaleEntity;
  // Kinematic (a path or a kinematic target stops), where it is.
  if (physics.SetMotionType(body, MotionType::kKinematic) != PhysicsStatus::kOk) {
    static_cast<void>(collision.DetachObstacle(rc->body, obstacle));
    return GraspStatus::kWrongMotion;
  }
  h.held = body;
  h.held_in_bone = in_bone;
  h.held_part = attached.part;
  // What it rests on is no contact of the arm's until the arm lifts it off.
  h.supports.fill(ObstacleId{});
  size_t n = 0;
  ForEachTouched(collision, *rc, attached.part, [&](ObstacleId o) {
    if (n == h.supports.size() || std::find(h.supports.begin(), h.supports.end(), o) != h.supports.end()) return;
    h.supports[n++] = o;
    static_cast<void>(collision.SetObstaclePairEnabled(rc->body, attached.part, o, false));
  });
  // The hand stays where it took the body until the game moves it.
  HandTarget here;
  here.position_ws = h.achieved_ws.position;
  here.orientation_ws = h.achieved_ws.orientation;
  here.has_orientation = h.target.has_orientation;
  here.animate = false;
  static_cast<void>(engine_detail::StartTarget(*cc, *rc, which, here));  // finite: the hand's own
  return GraspStatus::kOk;
}

GraspStatus ReleaseGrasp(World& world, Entity entity, Hand which, PhysicsWorld& physics) {
  ReachComponent* rc = world.Get<ReachComponent>(entity);
  if (rc == nullptr || world.Get<CharacterComponent>(entity) == nullptr) return GraspStatus::kStaleEntity;
  ReachHand& h = rc->hands[which];
  if (h.follows.valid()) {
    // The second hand of a carry lets go; the lead hand still carries it.
    h.follows = {};
    return GraspStatus::kOk;
  }
  if (!h.held.valid()) return GraspStatus::kNotHeld;
  const PhysicsBodyId body = h.held;
  h.held = {};
  // The lead hand lets go: the second hand with it.
  ReachHand& other = rc->hands[OtherHand(which)];
  if (other.follows == body) other.follows = {};
  for (ObstacleId& o : h.supports) {
    if (o.valid()) static_cast<void>(physics.collision().SetObstaclePairEnabled(rc->body, h.held_part, o, true));
    o = {};
  }
  h.held_part = -1;
  BodyState s;
  if (physics.GetState(body, &s) != PhysicsStatus::kOk) return GraspStatus::kStaleBody;
  static_cast<void>(physics.collision().DetachObstacle(rc->body, physics.Obstacle(body)));
  if (!(physics.mass(body) > 0)) return GraspStatus::kOk;  // stays kinematic
  // The body frame's origin moves with the hand (its velocity plus the turn's).
  const Vector3d w = h.achieved_ws.angular_velocity;
  const Vector3d v = h.achieved_ws.velocity + w.cross(s.pose_ws.translation() - h.achieved_ws.position);
  if (physics.SetMotionType(body, MotionType::kDynamic, v, w) != PhysicsStatus::kOk) {
    static_cast<void>(physics.SetMotionType(body, MotionType::kDynamic));  // speeds beyond the limits: at rest
  }
  return GraspStatus::kOk;
}

PhysicsBodyId HeldBody(const World& world, Entity entity, Hand hand) {
  const ReachComponent* rc = world.Get<ReachComponent>(entity);
  if (rc == nullptr) return {};
  const ReachHand& h = rc->hands[hand];
  return h.held.valid() ? h.held : h.follows;
}

PhysicsTickResult TickWithPhysics(World& world, PhysicsWorld& physics, const TickOptions& options) {
  using Clock = std::chrono::steady_clock;
  PhysicsTickResult r;
  const Clock::time_point start = Clock::now();
  r.physics = physics.Step(options.dt);
  const Clock::time_point stepped = Clock::now();
  r.released = FollowBodies(world, physics, options.dt);
  TickOptions reach_options = options;
  reach_options.collision = &physics.collision();
  Tick(world, reach_options);
  r.dropped = PlaceHeld(world, physics);
  r.physics_seconds = std::chrono::duration<double>(stepped - start).count();
  r.reach_seconds = std::chrono::duration<double>(Clock::now() - stepped).count();
  return r;
}

}  // namespace reach
