#include "measure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reach/engine/character.h"
#include "reach/ik/math.h"
#include "reach/ik/swivel_search.h"

namespace reach::continuity {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

double AngleBetween(const Quaterniond& a, const Quaterniond& b) {
  const Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

// A target set somewhere else (not moved there): the motion restarts.
constexpr double kRetarget = 0.05;  // m
// A flip: the elbow turns this far about the shoulder-wrist axis in one tick
// while the goal moves less than kStill.
constexpr double kFlip = Deg(20);
constexpr double kStill = 0.01;  // m

}  // namespace

bool PositionAloneWasValid(const World& world, Entity e, Hand h) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const std::optional<HandGoal> goal = GetHandGoal(world, e, h);
  if (cc == nullptr || !goal || !goal->valid) return false;
  const LimbAdapter& arm = cc->character->limb(ArmOf(h));
  const Vector3d p_ms = cc->model_to_world.Inverse() * goal->position_ws;
  const LimbGoal g = LimbGoalInFrame(LimbBaseFrame(arm, cc->pose), p_ms, Quaterniond::Identity(),
                                     false, true);
  return SolveWithSearch(arm.limb, g, DefaultSearch(arm.kind)).ok();
}

void Observer::Observe(const World& world, Entity e) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const Skeleton& sk = cc->character->skeleton();
  ++r_->ticks;
  for (const Transform& t : cc->pose.local) {
    if (!IsFinite(t.rotation) || !IsFinite(t.translation)) {
      ++r_->non_finite;
      break;
    }
  }
  if (prev_.empty()) {
    // The first tick against p_init: nothing should move but what reaches.
    const Pose* init = GetInitialPose(world, e);
    for (const LimbKind leg : {LimbKind::kRightLeg, LimbKind::kLeftLeg}) {
      const int knee = cc->character->limb(leg).mid;
      r_->knee_tick1 = std::max(r_->knee_tick1, AngleBetween(init->local[static_cast<size_t>(knee)].rotation,
                                                             cc->pose.local[static_cast<size_t>(knee)].rotation));
    }
    for (size_t j = 0; j < cc->pose.local.size(); ++j)
      r_->joint_tick1 = std::max(r_->joint_tick1, AngleBetween(init->local[j].rotation, cc->pose.local[j].rotation));
  } else {
    for (size_t j = 0; j < prev_.size(); ++j)
      r_->joint.Offer(AngleBetween(prev_[j], cc->pose.local[j].rotation), tick_, sk.name(static_cast<int>(j)));
  }
  prev_.resize(cc->pose.local.size());
  for (size_t j = 0; j < prev_.size(); ++j) prev_[j] = cc->pose.local[j].rotation;
  for (const Hand h : kHands) ObserveHand(world, e, h, tick_);
  ++tick_;
}

void Observer::ObserveHand(const World& world, Entity e, Hand h, int tick) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const LimbAdapter& arm = cc->character->limb(ArmOf(h));
  HandTrack& k = hands_[static_cast<size_t>(h)];
  const Transform& m2w = cc->model_to_world;
  const Vector3d shoulder = m2w * cc->pose.model[static_cast<size_t>(arm.base)].translation;
  const Vector3d elbow = m2w * cc->pose.model[static_cast<size_t>(arm.mid)].translation;
  const Vector3d wrist = m2w * cc->pose.model[static_cast<size_t>(arm.end)].translation;
  const std::string side = h == Hand::kRight ? "right " : "left ";
  // The elbow's step beyond the wrist's: an arm following its hand moves
  // its elbow with it; an elbow that swings while the hand barely moves is
  // the pop.
  const double elbow_step = tick > 0 ? (elbow - k.elbow).norm() : 0.0;
  const double wrist_step = tick > 0 ? (wrist - k.wrist).norm() : 0.0;
  const double elbow_beyond = std::max(0.0, elbow_step - wrist_step);
  if (tick > 0) {
    r_->elbow.Offer(elbow_beyond, tick, side + "elbow");
    r_->wrist.Offer(wrist_step, tick, side + "wrist");
  }

  const HandGoal goal = GetHandGoal(world, e, h).value_or(HandGoal{});
  const ReachOutcome& o = *GetOutcome(world, e);
  const LimbOutcome& a = o.arms[h];
  const Vector3d hand = GetHandWorld(world, e, h)->effector;
  if (tick >= trace_from_ && tick <= trace_to_) {
    std::printf("  tick %4d %-5s %-7s %-15s %-10s swivel %7.2f tests %3d dist %.4f orient %.3f speed %.2f%s%s"
                " elbow %.2f cm off target %.2f cm body u %.2f/%.2f %s\n",
                tick, ToString(h), goal.active ? (goal.moving ? "moving" : "active") : "off",
                ToString(a.status), ToString(a.joint), ToDeg(a.swivel), a.tests, a.distance,
                a.orientation_error, a.speed, a.planned ? " planned" : "", a.escaped ? " ESCAPED" : "",
                100 * elbow_step, 100 * (hand - goal.target.position_ws).norm(), o.weight_used, o.weight,
                ToString(o.stage));
  }
  k.elbow = elbow;
  k.wrist = wrist;
  if (!goal.active || !goal.valid) {
    k.active = false;
    k.has_swivel = false;
    return;
  }
  ++r_->arm_ticks;
  ++r_->arm_status[static_cast<size_t>(a.status)];
  if (a.ok()) ++r_->reached_ticks;
  if (a.status == LimbStatus::kJointLimit && PositionAloneWasValid(world, e, h)) ++r_->limit_with_position_valid;
  const bool retarget = !k.active || (goal.target.position_ws - k.target).norm() > kRetarget;
  k.steady = retarget ? 0 : k.steady + 1;
  const Limits limits;
  auto event = [&](const char* what, double value) {
    char text[200];
    std::snprintf(text, sizeof text, "tick %d %s%s %.3g (%s%s%s, swivel %.1f, %d tests)", tick,
                  side.c_str(), what, value, ToString(a.status), a.escaped ? ", escaped" : "",
                  goal.moving ? ", moving" : "", ToDeg(a.swivel), a.tests);
    r_->events.push_back(text);
  };
  if (elbow_beyond > limits.elbow_cm / 100) event("elbow cm", 100 * elbow_beyond);
  if (k.steady >= 1) {
    const double beyond = (hand - k.hand[0]).norm() - (goal.position_ws - k.goal).norm();
    r_->beyond.Offer(beyond, tick, side + "hand");
    if (beyond > limits.beyond_cm / 100) event("beyond cm", 100 * beyond);
  }
  if (k.steady >= 2) {
    // Beyond the target's own: a hand on a target that moves on a curve
    // accelerates with it.
    const Vector3d target = goal.target.position_ws;
    const double acc =
        ((hand - 2.0 * k.hand[0] + k.hand[1]) - (target - 2.0 * k.target + k.target_before)).norm() /
        (dt_ * dt_);
    r_->acceleration.Offer(acc, tick, side + "hand");
    if (acc > limits.acceleration) event("acceleration", acc);
  }
  if (count_lag_ && k.steady * dt_ >= intercept_) {
    r_->lag.Offer((hand - goal.target.position_ws).norm(), tick, side + "hand");
  }
  // The elbow's direction about the shoulder-wrist axis, from the joints
  // (whatever convention a solve used).
  const Vector3d n = (wrist - shoulder).normalized();
  Vector3d v = elbow - shoulder;
  v -= v.dot(n) * n;
  if (v.norm() > 0.01) {
    const Vector3d dir = v.normalized();
    const double turn = std::acos(std::clamp(dir.dot(k.swivel_dir), -1.0, 1.0));
    if (k.has_swivel && !retarget && (goal.position_ws - k.goal).norm() < kStill && turn > kFlip) {
      ++r_->flips;
      char text[160];
      std::snprintf(text, sizeof text, "tick %d %selbow turned %.1f deg with the goal still (%s)", tick,
                    side.c_str(), ToDeg(turn), ToString(a.status));
      r_->flip_events.push_back(text);
    }
    k.swivel_dir = dir;
    k.has_swivel = true;
  } else {
    k.has_swivel = false;
  }
  k.active = true;
  k.target_before = k.target;
  k.target = goal.target.position_ws;
  k.goal = goal.position_ws;
  k.hand[1] = k.hand[0];
  k.hand[0] = hand;
}

}  // namespace reach::continuity
