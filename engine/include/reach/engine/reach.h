// Whole-body reaching in the world (paper "Overall Method"; DESIGN.md "One
// tick of one character"). A character entity has a CharacterComponent (which
// Character, where, its current pose) and a ReachComponent (behaviors,
// targets, state, outcome). Each tick, for each character:
//   1. the reach motion gives each hand's goal (straight path, bell-shaped
//      speed; a retarget replans smoothly from the current hand);
//   2. the goal's shoulder swing s and distance d, in the shoulder frame of
//      the initial posture, select the behavior posture p_B (two hands:
//      both behaviors, merged with the handedness weight) and u = f_weight(d)
//      (two hands: the larger u);
//   3. p_bh = interp(p_init, p_B, u) is applied and both legs are solved so
//      the feet stay where p_init had them (position and orientation); while
//      the body (all but the reaching arms) collides with the environment or
//      a leg cannot hold its foot, u is lowered toward 0;
//   4. each reaching arm is solved by the analytical IK with the swivel
//      search, joint limits and the collision world as validity predicate.
//      When the previous frame's swivel is still valid the arm keeps it and
//      drifts back toward the behavior's preferred swivel at a bounded rate
//      (the continuity the paper notes it lacks); otherwise the search
//      starts there. A failed arm keeps its previous configuration;
//   5. the outcome is recorded: status, which stage, joint or collision
//      pair, and the wall time.
// With no collision world (TickOptions::collision null) step 3 only checks
// the legs and step 4 only the joint limits.
//
// The tick allocates nothing and throws nothing; bad targets are a status.
// Ticks are deterministic, and a parallel tick (TickOptions::pool) gives
// bit-identical poses to a serial one: characters share only immutable data.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/character.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/physics_id.h"
#include "reach/engine/pose.h"
#include "reach/engine/thread_pool.h"
#include "reach/engine/transform.h"
#include "reach/engine/world.h"
#include "reach/ik/behavior.h"
#include "reach/ik/posture.h"
#include "reach/ik/reach_motion.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"
#include "reach/ik/tracking.h"
#include "reach/ik/two_arm.h"
#include "reach/ik/weight.h"

namespace reach {

enum class Hand : uint8_t { kRight, kLeft };
const char* ToString(Hand hand);  // "right", "left"
inline LimbKind ArmOf(Hand hand) {
  return hand == Hand::kRight ? LimbKind::kRightArm : LimbKind::kLeftArm;
}
inline constexpr Hand kHands[2] = {Hand::kRight, Hand::kLeft};

// Two values, one per hand, indexed by Hand (or 0 = right, 1 = left).
template <typename T>
struct ByHand : std::array<T, 2> {
  using std::array<T, 2>::operator[];
  T& operator[](Hand hand) { return (*this)[static_cast<size_t>(hand)]; }
  const T& operator[](Hand hand) const { return (*this)[static_cast<size_t>(hand)]; }
};

struct HandTarget {
  Eigen::Vector3d position_ws = Eigen::Vector3d::Zero();  // effector (palm centre) goal, world, m
  // The hand's canonical end frame in the world (LimbEnd::orientation: in the
  // zero posture z runs along the hand, y up for the right hand and down for
  // the left, x forward). Must be unit.
  Eigen::Quaterniond orientation_ws = Eigen::Quaterniond::Identity();
  bool has_orientation = true;  // false: position only (neutral wrist)
  bool animate = true;          // reach there along a motion; false: go there this tick
  double duration = 0;          // the motion's time, s; <= 0: from ReachSettings::fitts
  // The target moves: set it again every frame (an object the hand follows).
  // The hand intercepts it and follows it (HandTracker, ReachSettings::
  // tracking) instead of starting a motion per call; `animate` and
  // `duration` are not used.
  bool track = false;
  // The tracked target's velocity, world, m/s, fed forward so that it is
  // intercepted rather than chased; without it the velocity is estimated
  // from the positions set frame by frame.
  bool has_velocity = false;
  Eigen::Vector3d velocity_ws = Eigen::Vector3d::Zero();
  // The target rides on this body of the PhysicsWorld given to
  // TickWithPhysics (physics_tick.h): position_ws and orientation_ws are then
  // the grasp frame in the body's frame, and each tick the hand follows the
  // body as a tracked target with the body's own velocity fed forward, so a
  // moving object is intercepted rather than chased (`track`, `animate`,
  // `duration` and `velocity_ws` are not used). The hand holds still until
  // the first tick with physics; a removed body releases the hand
  // (PhysicsTickResult::released). Invalid: a world-space target.
  PhysicsBodyId body;
};

struct ReachSettings {
  double right_weight = kAmbidextrous;  // two-arm merge: how much the right arm's posture counts
  FittsLaw fitts;                       // motion durations from the distance
  // u is lowered from f_weight(d) to 0 in this many equal steps while the
  // body collides or a leg fails (paper "Overall Method"), >= 1.
  int correction_steps = 4;
  // How fast a valid elbow (or knee) drifts back toward the preferred swivel, rad/s.
  double swivel_rate = Deg(180);
  double clearance = 0;  // m: nearer than this counts as contact
  // The arm search, and the body's correction, also test the body's own parts.
  bool self_collision = true;
  // Each tick starts from the last one: a valid swivel is kept (drifting at
  // swivel_rate), a search starts from it. false: the paper's one-shot
  // search from the preferred swivel every tick, with no memory.
  bool continuity = true;
  // The swivel search of an arm whose hand has no behavior (with one, the
  // behavior's sample gives it: the extended behaviors).
  ByHand<SwivelSearch> arm_search;
  // When a reach starts, look ahead along its motion for a swivel path that
  // stays valid at swivel_rate, slowing the hand where none exists at its
  // own speed (SwivelPlan). false: each tick only looks at itself.
  bool plan_ahead = true;
  // An oriented goal the wrist cannot meet is reached in position with the
  // hand turned from its orientation of the last tick toward the one asked
  // as far as the wrist allows (LimbOutcome::orientation_error). false: the
  // arm fails with kJointLimit (the paper's rule).
  bool soft_orientation = true;
  // How fast the hand's orientation may turn toward its goal's beyond the
  // goal's own turn (an orientation that gave way coming back, a direct or
  // tracked target's new orientation), rad/s, > 0.
  double orientation_rate = 4;
  // A direct or tracked position-only target relaxes the wrist to neutral
  // over this long, s, > 0 (a motion's does over the motion).
  double wrist_relax_time = 0.3;
  // A goal the arm cannot take (out of reach, blocked) is followed to the
  // closest pose it can take (arm stretched toward far goals, hand held back
  // along its path before an obstacle) and the hand catches up with its goal
  // afterwards (catch_up). false: the arm keeps its last configuration.
  bool closest_pose = true;
  TrackingParams catch_up{.frequency = 10, .max_acceleration = 8, .max_approach_speed = 0.5};
  // Tracked targets (HandTarget::track).
  TrackingParams tracking{.frequency = 12, .max_acceleration = 8, .max_approach_speed = 2};
  // ClearReachTarget: the arm blends back to the body posture over this
  // long, s, >= 0 (0: at once).
  double release_time = 0.4;
  // Grasp (physics_tick.h): the heaviest body a hand takes, kg, > 0, and how
  // near its grasp point the hand must be, m, >= 0.
  double max_grasp_mass = 25;
  double grasp_reach = 0.01;
};

// Which part of the tick an outcome is about.
enum class ReachStage : uint8_t { kNone, kBody, kRightArm, kLeftArm, kRightLeg, kLeftLeg };
const char* ToString(ReachStage stage);  // "none", "body", "right-arm", ...

struct LimbOutcome {
  bool active = false;  // arms: the hand has a target; legs: always
  LimbStatus status = LimbStatus::kInvalidInput;
  LimbJoint joint = LimbJoint::kNone;  // kJointLimit: the joint
  double margin = 0;                   // LimbSolution::margin
  double swivel = 0;                   // rad, the swivel used (kReached)
  int tests = 0;                       // validity tests spent
  // kCollision: the last pair found in contact (a part of this limb, and an
  // obstacle or another part). Views of names the collision world owns.
  std::string_view part, other;
  bool arrived = false;  // arms: reached, with the motion at its end
  // Arms: how far the effector is from this tick's goal, m (0 when reached),
  // and the hand's orientation from the one asked, rad (soft orientation).
  double distance = 0;
  double orientation_error = 0;
  // Arms: how far the effector is from the target itself, m: the motion's
  // end, the tracked target as last set, the body's grasp point. What is
  // left of the reach (`distance` is from this tick's goal on the way).
  double remaining = 0;
  // Arms: the reach motion's speed this tick as a fraction of its own (< 1:
  // slowed for the elbow to get across, SwivelPlan), and whether the swivel
  // follows a look-ahead plan.
  double speed = 1;
  bool planned = false;
  // Arms: the arm was no longer free where it was (an obstacle or the body
  // moved into it) and left that pose at once for a free one: the one jump
  // continuity allows, as nothing outranks not passing through the world.
  bool escaped = false;
  bool ok() const { return status == LimbStatus::kReached; }
};

struct ReachOutcome {
  // kReached when every active arm reached its goal and both feet held;
  // otherwise the first failure in stage order (body, right arm, left arm,
  // right leg, left leg).
  LimbStatus status = LimbStatus::kInvalidInput;
  ReachStage stage = ReachStage::kNone;  // where that failure is
  ByHand<LimbOutcome> arms;

  std::array<LimbOutcome, 2> legs;       // right, left
  double weight = 0;       // u = f_weight(d) of the goals
  double weight_used = 0;  // u after the collision correction
  int corrections = 0;     // times u was lowered
  // The body collides with the environment (or, with self_collision, with
  // itself) even at u = 0: the pair.
  bool body_collides = false;
  std::string_view body_part, body_other;
  int collision_queries = 0;
  double seconds = 0;  // wall time of this character's tick; not deterministic
};

// --- Components ---

struct CharacterComponent {
  std::shared_ptr<const Character> character;
  // Where the character stands: a unit rotation and a translation within
  // +-kMaxCollisionCoordinate; a tick with any other gives kInvalidInput and
  // leaves the pose.
  Transform model_to_world;
  Pose pose;                 // the current pose (model space), written by the tick
};

// The reach state of a character: setup derived from its CharacterSetup,
// each hand's target, motion and memory of the last tick, scratch. Opaque:
// games set and read it through the functions below.
struct ReachComponent;

// --- Setup (allocates; throws std::invalid_argument on bad setup) ---

struct CharacterSetup {
  std::shared_ptr<const Character> character;  // required
  Transform model_to_world;  // as CharacterComponent's
  // p_init (its model transforms need not be current); the rest pose when absent.
  std::optional<Pose> initial_pose;
  // Behaviors, sharing one posture layout; null: that hand moves only its arm.
  ByHand<std::shared_ptr<const BodyBehavior>> behaviors;
  ReachSettings settings;
  // f_weight; when absent, the paper's quadratic (k = 0.8) with a = the
  // right arm's full extension to the palm (upper + lower + |end offset|).
  std::optional<WeightFunction> weight;
  // The collision body (used when AddCharacter gets a collision world):
  // parts in bone frames; fitted from the skeleton when empty.
  std::vector<BodyPartDesc> parts;
  SelfCollisionFilter filter;
};

// Creates the entity with its CharacterComponent (pose = p_init) and
// ReachComponent, and its body in `collision` when given.
Entity AddCharacter(World& world, const CharacterSetup& setup, CollisionWorld* collision = nullptr);
// Destroys the entity and removes its body from `collision`. False for a stale id.
bool RemoveCharacter(World& world, Entity entity, CollisionWorld* collision = nullptr);

// --- Targets (allocate nothing) ---

enum class [[nodiscard]] TargetStatus : uint8_t {
  kOk,
  kStaleEntity,      // not a live character with a ReachComponent
  kInvalidTarget,    // NaN/Inf, non-unit orientation; the previous target stays
  kInvalidSettings,  // a setting out of its range; the previous settings stay
};
// "ok", "stale_entity", "invalid_target", "invalid_settings".
const char* ToString(TargetStatus status);

// Sets (or replaces) a hand's target. With `animate`, a hand at rest starts a
// motion from where it is now; a moving hand replans from its current state
// (position, velocity and acceleration stay continuous).
TargetStatus SetReachTarget(World& world, Entity entity, Hand hand, const HandTarget& target);
// The hand stops reaching: its arm goes back to the body posture.
TargetStatus ClearReachTarget(World& world, Entity entity, Hand hand);
// Replaces the settings (the ranges are AddCharacter's); they apply from the
// next tick.
TargetStatus SetReachSettings(World& world, Entity entity, const ReachSettings& settings);

// --- Reading results ---

const Pose* GetPose(const World& world, Entity entity);             // null when stale
const ReachOutcome* GetOutcome(const World& world, Entity entity);  // null when stale
// The hand's effector and canonical orientation in the world, current pose.
std::optional<LimbEnd> GetHandWorld(const World& world, Entity entity, Hand hand);
const ReachSettings* GetReachSettings(const World& world, Entity entity);  // null when stale

// A hand's target and the goal the reach solves for this tick.
struct HandGoal {
  bool active = false;  // the hand has a target
  HandTarget target;    // the target last set
  bool moving = false;  // the goal follows the reach motion toward the target
  // This tick's goal (on the motion, or the target itself), world; valid once
  // a tick has evaluated it and when finite.
  bool valid = false;
  Eigen::Vector3d position_ws = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_ws = Eigen::Quaterniond::Identity();
};
std::optional<HandGoal> GetHandGoal(const World& world, Entity entity, Hand hand);
// The reach motion the hand follows (world space, on the character's clock
// GetReachTime), to draw or inspect its planned path; null when the hand is
// not moving or the entity is stale.
const ReachMotion* GetReachMotion(const World& world, Entity entity, Hand hand);
// What the hand's behavior gave in the last tick: the goal's swing, the
// triangle's keys, their barycentric weights and the blended posture (paper
// "Body Control"); null when the hand has no behavior or the entity is stale.
const BehaviorSample* GetBehaviorSample(const World& world, Entity entity, Hand hand);
// The character's reach clock, s: advanced by dt every tick.
double GetReachTime(const World& world, Entity entity);

// What the reach holds fixed, taken from p_init at setup, in the world at
// the character's current placement.
struct ReachAnchors {
  // The arms' base (shoulder) frames in p_init: the frame of the swing and
  // distance that select the behavior posture (paper "Overall Method").
  ByHand<Transform> shoulder_ws;
  std::array<LimbEnd, 2> feet_ws;  // the legs' ends (right, left): what the leg IK holds
};
std::optional<ReachAnchors> GetReachAnchors(const World& world, Entity entity);
const Pose* GetInitialPose(const World& world, Entity entity);  // p_init; null when stale
// The character's body in the collision world; invalid when it has none or is stale.
CharacterBodyId GetCollisionBody(const World& world, Entity entity);

// --- Systems, run by Tick in this order ---

struct TickOptions {
  double dt = 1.0 / 60.0;              // s, >= 0
  CollisionWorld* collision = nullptr;  // null: no collision tests
  ThreadPool* pool = nullptr;           // null: serial
  int grain = 4;                        // characters per parallel chunk
};

// Advances each character's clock by dt and evaluates its hands' goals.
void ReachMotionSystem(World& world, const TickOptions& options);
// Steps 2-5 of the file comment for every character.
void ReachSolveSystem(World& world, const TickOptions& options);
// ReachMotionSystem, then ReachSolveSystem.
void Tick(World& world, const TickOptions& options);

// A hash of every character's pose (model transforms, bit for bit) in the
// world's dense order: equal hashes mean identical poses. Timing is not in it.
uint64_t HashPoses(const World& world);

}  // namespace reach
