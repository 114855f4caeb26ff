// One reaching arm, one tick, with continuity (DESIGN.md "Over time"): the
// swivel stays within swivel_rate of the elbow the last tick left (on the
// plan when there is one), the orientation gives way before the position,
// and a goal the arm cannot take is followed to the closest pose it can take
// instead of freezing the arm. Private to engine/src.
#pragma once

#include "reach/engine/character.h"
#include "reach/engine/reach.h"
#include "reach/ik/swivel_search.h"
#include "reach_state.h"

namespace reach::engine_detail {

// What one arm's solve needs from the tick.
struct ArmTick {
  const Character* character = nullptr;
  const LimbAdapter* arm = nullptr;
  const Pose* pose = nullptr;        // the body posture of this tick, model current
  Transform model_to_world;
  const SwivelSearch* search = nullptr;  // the swivel range and the preferred swivel
  const ReachSettings* settings = nullptr;
  double dt = 0;                     // s, >= 0
  SwivelPredicate collision_free;    // empty: joint limits only
};

// Takes the arm as the pose has it as the hand's last state (a reach that
// starts from the body posture starts from its elbow and wrist).
void SeedArm(const ArmTick& tick, ReachHand* hand);

// Solves the hand's arm for this tick's goal (hand->goal_ms, ...), updates
// the hand's memory and fills *out (status, swivel, distance, orientation
// error, ...). Returns the configuration to apply; false when the arm is to
// keep the pose's own (nothing solved yet).
bool SolveArm(const ArmTick& tick, ReachHand* hand, LimbOutcome* out, LimbConfig* config);

}  // namespace reach::engine_detail
