// Two-arm control (paper "Two-Arms Control"): the behaviors of the left and
// right arms, B^L and B^R, are evaluated on their own swings and their
// postures merged: joints set by both are blended with a handedness weight,
// joints set by one are copied from it.
#pragma once

#include "reach/ik/behavior.h"
#include "reach/ik/posture.h"

namespace reach {

// How much the right arm's posture counts where both set a joint: 0.5 is the
// plain average, 1 takes the right's value (right-handed), 0 the left's.
inline constexpr double kAmbidextrous = 0.5;

// Merges p^L and p^R: Lerp(left, right, right_weight), whose mask rules are
// exactly the paper's (both set -> blended, one set -> copied). right_weight
// is clamped to [0, 1]; NaN/Inf gives the average and kInvalidInput. out
// must share the layout and may alias an input.
PostureStatus MergeArmPostures(const Posture& left, const Posture& right, double right_weight,
                               Posture* out);

struct TwoArmSample {
  BehaviorSample left;   // B^L at the left shoulder's swing
  BehaviorSample right;  // B^R at the right shoulder's swing
  Posture posture;       // the merged posture
};

// Setup time: samples sized for the two behaviors, which must share a layout.
TwoArmSample MakeTwoArmSample(const BodyBehavior& left, const BodyBehavior& right);

struct TwoArmCursor {
  BehaviorCursor left, right;
};

// Evaluates both behaviors and merges their postures. The status is the
// worse of the two evaluations (invalid_input > clamped > ok), or
// kInvalidInput for a NaN/Inf right_weight. Allocates nothing.
BehaviorStatus EvaluateTwoArms(const BodyBehavior& left, const Eigen::Vector2d& left_swing,
                               const BodyBehavior& right, const Eigen::Vector2d& right_swing,
                               double right_weight, TwoArmCursor* cursor, TwoArmSample* out);

}  // namespace reach
