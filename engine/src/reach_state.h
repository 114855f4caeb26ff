// The state behind the reach API (reach.h): what AddCharacter derives from
// the setup, each hand's target, motion and memory of the last tick, and the
// tick's scratch. Only engine/src reads or writes it.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/reach.h"
#include "reach/ik/swivel_plan.h"
#include "reach/ik/swivel_search.h"

namespace reach {

// Where a hand's goal comes from.
enum class HandMode : uint8_t {
  kDirect,  // the target itself (HandTarget::animate false)
  kMotion,  // a reach motion toward the target
  kTrack,   // the tracker following a target set every frame
};

// One target position the game set for a tracked hand, world.
struct TrackSample {
  double time = 0;  // the character's reach clock when it was set
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// Where the arm's limits let it take one sample's goal of a plan
// (reach_plan.cc): swivel intervals, conservative.
struct PlanSampleLimits {
  bool known = false;           // the sets hold; else each cell is solved
  SwivelIntervalSet held;       // the goal as asked
  SwivelIntervalSet position;   // the position only, the wrist neutral (a soft cell)
};

// The look-ahead of a hand's current motion (reach_plan.cc), made over two
// ticks: the motion's first samples its goals ahead, the next plans the
// swivel along them from where the arm is then.
struct HandPlan {
  bool needed = false;   // a motion started: plan at the next tick
  bool sampled = false;  // needed: the samples are made, the path is next
  bool valid = false;
  int misses = 0;        // ticks in a row the planned swivel was not taken
  SwivelPlan plan;
  // Per sample: its motion time, the goal (model space; the orientation of
  // an oriented target, the wrist of a position-only one), the model
  // transform of the arm's frame parent in the predicted body posture, and
  // the swivels within the arm's limits there (over [range_min, range_max]).
  bool oriented = false;
  int count = 0;
  double range_min = 0, range_max = 0;  // rad
  std::array<double, kMaxPlanSamples> time{};
  std::array<Eigen::Vector3d, kMaxPlanSamples> goal_ms{};
  std::array<Eigen::Quaterniond, kMaxPlanSamples> orientation_ms{};
  std::array<Eigen::Vector3d, kMaxPlanSamples> wrist{};
  std::array<Transform, kMaxPlanSamples> frame_parent_ms{};
  std::array<PlanSampleLimits, kMaxPlanSamples> limits{};
};

// Per-hand state of a ReachComponent.
struct ReachHand {
  bool active = false;
  HandTarget target;
  HandMode mode = HandMode::kDirect;
  // A direct target set this frame where the hand was not going: the hand
  // goes there at once, and its elbow may jump with it.
  bool fresh = false;

  // kMotion: the motion on the hand's own clock, which runs at `speed` times
  // the reach clock (below 1 while the plan slows the hand).
  ReachMotion motion;
  bool moving = false;      // the motion has not ended
  double motion_time = 0;   // s
  double speed = 1;         // this tick's
  HandPlan plan;
  // A position-only target relaxes the wrist from its values when the
  // target was set (v4, v5, v6) to the neutral wrist: with the motion's
  // bell-shaped progress, or (direct and tracked targets) over
  // ReachSettings::wrist_relax_time.
  Eigen::Vector3d wrist_from = Eigen::Vector3d::Zero();
  double wrist_relaxed = 0;  // 0..1, direct and tracked targets

  // kTrack: the follower and the last targets set (newest first).
  HandTracker tracker;
  std::array<TrackSample, 3> samples{};
  int sample_count = 0;
  // kTrack on a body (HandTarget::body): the grasp frame where the body is
  // after this tick's physics step, world, with its velocities, and as it
  // was at the step's start (what the tracker takes); known from the first
  // tick with physics on.
  bool riding = false;
  bool ride_known = false;
  HandState ride_ws;
  HandState ride_from;
  ObstacleId ride_obstacle;  // the body in the collision world
  // The obstacle the hand's parts skip (CollisionWorld::SetObstaclePairEnabled):
  // the body it rides on or holds, until the hand is clear of it.
  ObstacleId touching;
  PhysicsBodyId touching_body;
  // Grasp: the body the hand holds (kinematic, attached to the hand's bone
  // in the collision world) and its frame in the bone's.
  PhysicsBodyId held;
  Eigen::Isometry3d held_in_bone = Eigen::Isometry3d::Identity();
  // What the held body rested on or touched when taken (a table, a
  // platform): its part skips them until it is off them.
  int held_part = -1;
  std::array<ObstacleId, 4> supports{};
  // Grasp of a body the other hand holds (a two-hand carry): the body this
  // hand holds too, and the hand's end frame in the other (lead) hand's
  // bone. Each tick the hand's goal is that frame where the lead hand's bone
  // is after its solve: the lead carries the body, this hand follows it.
  PhysicsBodyId follows;
  Eigen::Isometry3d follow_in_lead = Eigen::Isometry3d::Identity();
  // The other hand's held part this hand's parts skip (self pairs), -1 none.
  int touching_part = -1;

  // This tick's goal, world (position, velocity, acceleration, orientation,
  // angular velocity), the wrist of a position-only goal, and the goal in
  // model space.
  HandState goal_ws;
  Eigen::Vector3d goal_wrist = Eigen::Vector3d::Zero();
  bool goal_valid = false;
  Eigen::Vector3d goal_ms = Eigen::Vector3d::Zero();
  Eigen::Quaterniond goal_orientation_ms = Eigen::Quaterniond::Identity();

  BehaviorCursor cursor;
  BehaviorSample sample;  // sized at setup
  double weight = 0;      // f_weight(d) this tick
  // 0..1: how much of `sample.posture` is in the body's posture. A hand
  // joining the other hand's blend, or leaving, moves it gradually; a
  // lone hand joins at once (u's own limit smooths its rise).
  double share = 0;

  // The arm as the last tick left it (model space): has_prev once the arm
  // has been solved or seeded from the pose.
  bool has_prev = false;
  LimbConfig prev_config = LimbConfig::Zero();
  double prev_swivel = 0;
  Eigen::Vector3d prev_mid_ms = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_goal_ws = Eigen::Vector3d::Zero();  // the last tick's goal
  // The hand's state as achieved, world: what a new motion starts from.
  HandState achieved_ws;
  // The hand is behind its goal (held back, out of reach, blocked) and
  // catches up with it through `catch_up`.
  bool lagging = false;
  HandTracker catch_up;

  // ClearReachTarget: the arm blends back to the body posture.
  bool releasing = false;
  double release_elapsed = 0;  // s
  LimbConfig release_from = LimbConfig::Zero();
};

struct ReachComponent {
  // Setup (AddCharacter).
  std::shared_ptr<const PostureBinding> binding;  // null: no body behavior
  ByHand<std::shared_ptr<const BodyBehavior>> behaviors;  // may be null
  ReachSettings settings;
  WeightFunction weight;
  CharacterBodyId body;  // in the collision world (invalid: none)
  Pose init_pose;        // p_init as a pose
  Posture init_posture;  // p_init on the behaviors' layout
  ByHand<Transform> init_shoulder_ms;  // arms' base frames in p_init (swing, distance)
  std::array<LimbEnd, 2> feet_ms;      // legs' ends in p_init: what the leg IK holds
  std::array<double, 2> leg_swivel{};  // preferred knee swivels: p_init's own
  std::array<double, 2> leg_prev_swivel{};
  std::array<bool, 2> leg_has_prev{};
  ByHand<std::vector<uint8_t>> arm_joints;  // joint is in the arm (base and below)

  // Runtime.
  double time = 0;  // s, advanced by the motion system
  ByHand<ReachHand> hands;
  ReachOutcome outcome;
  double last_u = 0;            // u of the last tick, after the correction
  bool last_corrected = false;  // and it was below f_weight(d)

  // Scratch, sized at setup.
  Posture merged;   // p_B
  Posture blended;  // p_bh
  std::vector<Eigen::Isometry3d> bones_ms;
  std::vector<Contact> contacts;
  std::vector<Transform> chain_ms;
  std::vector<BonePlacement> placements;
  // The plan's: a predicted body posture, the behavior at a future goal.
  Pose plan_pose;
  BehaviorSample plan_sample;
  Posture plan_merged, plan_blended;
  std::unique_ptr<SwivelPlanScratch> plan_scratch;
};

}  // namespace reach
