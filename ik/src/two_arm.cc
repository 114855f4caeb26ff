#include "reach/ik/two_arm.h"

#include <algorithm>
#include <cmath>

#include "reach/ik/assert.h"

namespace reach {
namespace {

int Severity(BehaviorStatus s) {
  switch (s) {
    case BehaviorStatus::kOk: return 0;
    case BehaviorStatus::kClamped: return 1;
    case BehaviorStatus::kInvalidInput: return 2;
  }
  return 2;
}

}  // namespace

PostureStatus MergeArmPostures(const Posture& left, const Posture& right, double right_weight,
                               Posture* out) {
  if (!std::isfinite(right_weight)) {
    // Still a posture the caller can use; what it learns is the bad weight.
    static_cast<void>(Lerp(left, right, kAmbidextrous, out));
    return PostureStatus::kInvalidInput;
  }
  return Lerp(left, right, right_weight, out);
}

TwoArmSample MakeTwoArmSample(const BodyBehavior& left, const BodyBehavior& right) {
  REACH_ASSERT(left.layout() == right.layout(), "both behaviors need one posture layout");
  TwoArmSample sample;
  sample.left = left.MakeSample();
  sample.right = right.MakeSample();
  sample.posture = Posture(left.layout());
  return sample;
}

BehaviorStatus EvaluateTwoArms(const BodyBehavior& left, const Eigen::Vector2d& left_swing,
                               const BodyBehavior& right, const Eigen::Vector2d& right_swing,
                               double right_weight, TwoArmCursor* cursor, TwoArmSample* out) {
  REACH_ASSERT(out != nullptr, "EvaluateTwoArms needs an output");
  const BehaviorStatus l =
      left.Evaluate(left_swing, cursor ? &cursor->left : nullptr, &out->left);
  const BehaviorStatus r =
      right.Evaluate(right_swing, cursor ? &cursor->right : nullptr, &out->right);
  BehaviorStatus status = Severity(l) >= Severity(r) ? l : r;
  if (MergeArmPostures(out->left.posture, out->right.posture, right_weight, &out->posture) !=
      PostureStatus::kOk) {
    status = BehaviorStatus::kInvalidInput;
  }
  return status;
}

}  // namespace reach
