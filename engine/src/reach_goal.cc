// Each hand's goal, tick by tick: a reach motion on the hand's own clock, a
// tracked target, or the target itself (reach.h step 1).
#include <algorithm>
#include <cmath>

#include "reach/ik/math.h"
#include "reach_plan.h"
#include "reach_tick.h"

namespace reach::engine_detail {
namespace {

// A target set more than this from the hand is somewhere else: the hand
// jumps there (reach_arm.cc has the same).
constexpr double kJump = 0.05;  // m

using Eigen::Quaterniond;
using Eigen::Vector3d;

// The tracked target's state at the start of this tick, from the positions
// the game set (newest first): it lands the hand on the newest one at the
// end of the tick. A target not set again since the last tick has stopped.
HandState TrackedTarget(const ReachHand& h, double now, double dt) {
  HandState s;
  const TrackSample& newest = h.samples[0];
  s.position = newest.position;
  s.orientation = newest.orientation;
  const bool fresh = h.sample_count >= 2 && newest.time == now && dt > 0;
  if (!fresh) return s;
  const TrackSample& prev = h.samples[1];
  s.position = prev.position;
  s.orientation = prev.orientation;
  const double step = newest.time - prev.time;
  if (h.sample_count >= 3 && prev.time - h.samples[2].time > 0 && step > 0) {
    // Central differences at the previous sample.
    const TrackSample& old = h.samples[2];
    const double back = prev.time - old.time;
    const Vector3d v_new = (newest.position - prev.position) / step;
    const Vector3d v_old = (prev.position - old.position) / back;
    s.velocity = (v_new * back + v_old * step) / (step + back);
    s.acceleration = 2.0 * (v_new - v_old) / (step + back);
  } else if (step > 0) {
    s.velocity = (newest.position - prev.position) / step;
  }
  if (h.target.has_velocity) s.velocity = h.target.velocity_ws;
  if (step > 0) {
    const Quaterniond turn = newest.orientation * prev.orientation.conjugate();
    const Eigen::AngleAxisd aa(turn.w() < 0 ? Quaterniond(-turn.coeffs()) : turn);
    s.angular_velocity = aa.axis() * (aa.angle() / step);
  }
  if (!IsFinite(s.velocity) || !IsFinite(s.acceleration) || !IsFinite(s.angular_velocity)) {
    s.velocity.setZero();
    s.acceleration.setZero();
    s.angular_velocity.setZero();
  }
  return s;
}

// A target where the hand is, at rest.
HandState Held(const HandState& now) {
  HandState s;
  s.position = now.position;
  s.orientation = now.orientation;
  return s;
}

// The hand as it is now, world: as achieved by the last tick, or (a hand
// that has not reached yet) where the pose has it, at rest.
HandState CurrentHand(const CharacterComponent& cc, const ReachHand& h, Hand hand) {
  if (h.active && h.has_prev) return h.achieved_ws;
  const LimbEnd now = ReadLimbEnd(cc.character->limb(ArmOf(hand)), cc.pose);
  HandState s;
  s.position = cc.model_to_world * now.effector;
  s.orientation = (cc.model_to_world.rotation * now.orientation).normalized();
  return s;
}

// A new target: its wrist relaxes from the arm's wrist as it is; an
// oriented one starts at the hand's orientation (its whole weight).
void StartWrist(const CharacterComponent& cc, ReachHand& h, Hand hand) {
  const LimbConfig now =
      h.active && h.has_prev ? h.prev_config
                             : ReadLimbConfig(*cc.character, cc.character->limb(ArmOf(hand)), cc.pose);
  h.wrist_from = now.tail<3>();
  h.wrist_relaxed = 0;
}

}  // namespace

void AdvanceGoals(const CharacterComponent& cc, ReachComponent& rc, double dt) {
  const double before = rc.time;
  rc.time += dt;
  const Transform world_to_model = cc.model_to_world.Inverse();
  const double blend = dt / rc.settings.wrist_relax_time;
  for (ReachHand& hand : rc.hands) {
    hand.goal_valid = false;
    if (!hand.active) continue;
    HandState g;
    double relaxed = 0;  // how far the wrist has relaxed to neutral
    switch (hand.mode) {
      case HandMode::kDirect:
        g.position = hand.target.position_ws;
        g.orientation = hand.target.has_orientation ? hand.target.orientation_ws
                                                    : hand.achieved_ws.orientation;
        hand.wrist_relaxed = std::min(1.0, hand.wrist_relaxed + blend);
        relaxed = hand.wrist_relaxed;
        break;
      case HandMode::kMotion: {
        hand.motion_time += dt * hand.speed;
        HandState st;
        if (hand.motion.Evaluate(hand.motion_time, &st) != ReachMotionStatus::kOk) continue;
        g = st;
        g.velocity *= hand.speed;
        g.acceleration *= hand.speed * hand.speed;
        g.angular_velocity *= hand.speed;
        hand.moving = !st.done;
        relaxed = Bell((hand.motion_time - hand.motion.start_time()) / hand.motion.duration());
        break;
      }
      case HandMode::kTrack: {
        const HandState target = !hand.riding    ? TrackedTarget(hand, before, dt)
                                 : hand.ride_known ? hand.ride_from
                                                   : Held(hand.tracker.state());
        if (dt > 0 && hand.tracker.Step(dt, target, rc.settings.tracking) != ReachMotionStatus::kOk) {
          static_cast<void>(hand.tracker.Reset(target));  // a target the tracker refused: jump to it
        }
        g = hand.tracker.state();
        hand.wrist_relaxed = std::min(1.0, hand.wrist_relaxed + blend);
        relaxed = hand.wrist_relaxed;
        break;
      }
    }
    hand.goal_ws = g;
    hand.goal_wrist = (1.0 - relaxed) * hand.wrist_from;
    hand.goal_ms = world_to_model * g.position;
    hand.goal_orientation_ms = (world_to_model.rotation * g.orientation).normalized();
    hand.goal_valid = IsFinite(hand.goal_ms) && IsUnit(hand.goal_orientation_ms);
  }
}

bool StartTarget(const CharacterComponent& cc, ReachComponent& rc, Hand which,
                 const HandTarget& target) {
  ReachHand& h = rc.hands[which];
  const HandState from = CurrentHand(cc, h, which);
  if (target.body.valid()) {
    // The same body again keeps what the last physics step said of it.
    const bool same = h.active && h.riding && h.target.body == target.body;
    if (!same) {
      if (h.tracker.Reset(from) != ReachMotionStatus::kOk) return false;
      StartWrist(cc, h, which);
      h.ride_known = false;
    }
    h.riding = true;
    h.prev_goal_ws = from.position;  // the tracker sets off from the hand
    h.mode = HandMode::kTrack;
    h.moving = false;
  } else if (target.track) {
    if (!h.active || h.mode != HandMode::kTrack || h.riding) {
      if (h.tracker.Reset(from) != ReachMotionStatus::kOk) return false;
      h.sample_count = 0;
      StartWrist(cc, h, which);
      h.prev_goal_ws = from.position;  // the tracker sets off from the hand
    }
    // Newest first; a second call in one frame replaces that frame's sample.
    if (h.sample_count == 0 || h.samples[0].time != rc.time) {
      h.samples[2] = h.samples[1];
      h.samples[1] = h.samples[0];
      h.sample_count = std::min(3, h.sample_count + 1);
    }
    h.samples[0] = TrackSample{rc.time, target.position_ws,
                               target.has_orientation ? target.orientation_ws : from.orientation};
    h.mode = HandMode::kTrack;
    h.moving = false;
  } else if (target.animate) {
    // From the hand's state as achieved, at its orientation (weight 1), to
    // the target's orientation or (position only) the neutral wrist.
    const Quaterniond to_q = target.has_orientation ? target.orientation_ws : from.orientation;
    const ReachMotionStatus status =
        target.duration > 0
            ? h.motion.StartFrom(h.motion_time, from, target.position_ws, to_q, target.duration)
            : h.motion.StartFrom(h.motion_time, from, target.position_ws, to_q, rc.settings.fitts);
    if (status != ReachMotionStatus::kOk) return false;
    h.mode = HandMode::kMotion;
    h.moving = true;
    h.speed = 1;
    h.prev_goal_ws = from.position;  // the motion sets off from the hand
    h.lagging = false;
    StartWrist(cc, h, which);
    h.plan.needed = true;
    h.plan.sampled = false;
    h.plan.valid = false;
  } else {
    if (!h.active || h.mode != HandMode::kDirect || h.target.has_orientation != target.has_orientation)
      StartWrist(cc, h, which);
    // Set where the hand is not: it goes there at once (a direct target
    // starting next to the hand, or moved there, follows continuously).
    h.fresh = (!h.active || h.mode != HandMode::kDirect) && (target.position_ws - from.position).norm() > kJump;
    h.mode = HandMode::kDirect;
    h.moving = false;
  }
  if (!target.body.valid()) h.riding = false;
  h.target = target;
  h.active = true;
  h.releasing = false;
  return true;
}

void ReleaseTarget(ReachComponent& rc, Hand which) {
  ReachHand& h = rc.hands[which];
  if (h.active && h.has_prev && rc.settings.release_time > 0) {
    h.releasing = true;
    h.release_elapsed = 0;
    h.release_from = h.prev_config;
  }
  h.active = false;
  h.moving = false;
  h.goal_valid = false;
  h.has_prev = false;
  h.lagging = false;
  h.plan.valid = false;
  h.plan.needed = false;
  h.plan.sampled = false;
  h.mode = HandMode::kDirect;
  h.riding = false;
}

}  // namespace reach::engine_detail
