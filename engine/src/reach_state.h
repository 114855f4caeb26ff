// The state behind the reach API (reach.h): what AddCharacter derives from
// the setup, each hand's target and motion, the memory of the last tick and
// the tick's scratch. Only engine/src reads or writes it.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/reach.h"

namespace reach {

// Per-hand state of a ReachComponent.
struct ReachHand {
  bool active = false;
  HandTarget target;
  ReachMotion motion;
  bool moving = false;  // following `motion` (otherwise the goal is the target)
  // Goal of this tick (model space), from the motion or the target.
  Eigen::Vector3d goal_ms = Eigen::Vector3d::Zero();
  Eigen::Quaterniond goal_orientation_ms = Eigen::Quaterniond::Identity();
  bool goal_valid = false;
  BehaviorCursor cursor;
  BehaviorSample sample;  // sized at setup
  double weight = 0;      // f_weight(d) this tick
  bool has_prev = false;  // the arm reached last time: prev_config/prev_swivel hold
  LimbConfig prev_config = LimbConfig::Zero();
  double prev_swivel = 0;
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
  std::array<double, 2> leg_swivel{};  // preferred knee swivels
  std::array<double, 2> leg_prev_swivel{};
  std::array<bool, 2> leg_has_prev{};
  ByHand<std::vector<uint8_t>> arm_joints;  // joint is in the arm (base and below)

  // Runtime.
  double time = 0;  // s, advanced by the motion system
  ByHand<ReachHand> hands;
  ReachOutcome outcome;

  // Scratch, sized at setup.
  Posture merged;   // p_B
  Posture blended;  // p_bh
  std::vector<Eigen::Isometry3d> bones_ms;
  std::vector<Contact> contacts;
  std::vector<Transform> chain_ms;
  std::vector<BonePlacement> placements;
};

}  // namespace reach
