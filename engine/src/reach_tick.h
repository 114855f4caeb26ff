// The reach systems' per-character work (reach.h's file comment): the goals
// of the hands (reach_goal.cc) and the solve of steps 2-5 (reach_tick.cc).
// Private to engine/src.
#pragma once

#include "reach/engine/collision_world.h"
#include "reach/engine/reach.h"
#include "reach_state.h"

namespace reach::engine_detail {

// Step 1: advances the character's clock by dt and evaluates each hand's
// goal for this tick (motion, tracker or the target itself).
void AdvanceGoals(const CharacterComponent& cc, ReachComponent& rc, double dt);

// Steps 2-5 for one character.
void SolveCharacter(CharacterComponent& cc, ReachComponent& rc, CollisionWorld* collision,
                    double dt);

// A new target for a hand (SetReachTarget after its checks): starts the
// motion or the tracking from the hand's state as achieved.
bool StartTarget(const CharacterComponent& cc, ReachComponent& rc, Hand hand,
                 const HandTarget& target);
// ClearReachTarget: the hand stops; its arm blends back to the body posture.
void ReleaseTarget(ReachComponent& rc, Hand hand);

// A character's placement the tick takes: a unit rotation and a translation
// within the collision world's range (kMaxCollisionCoordinate), with or
// without a collision world, so that every character can be given one.
bool ValidPlacement(const Transform& model_to_world);

// The knee's swivel search: the default leg range, widened to hold p_init's
// own knee swivel `preferred`, which it prefers.
SwivelSearch LegSearch(LimbKind kind, double preferred);

}  // namespace reach::engine_detail
