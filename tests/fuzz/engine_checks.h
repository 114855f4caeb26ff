// Shared by the fuzzers that tick characters (engine_api, scene_xml,
// behavior_xml): a pose is finite with unit rotations, and a reach outcome's
// status and stage agree with its limbs.
#pragma once

#include <cmath>

#include "fuzz_input.h"
#include "reach/engine/pose.h"
#include "reach/engine/reach.h"
#include "reach/ik/math.h"

namespace reach::fuzz {

inline bool FinitePose(const Pose& pose) {
  for (const auto* list : {&pose.local, &pose.model}) {
    for (const Transform& t : *list) {
      if (!IsFinite(t.translation) || !IsFinite(t.rotation) ||
          std::abs(t.rotation.norm() - 1) > 1e-6) {
        return false;
      }
    }
  }
  return true;
}

inline bool KnownStatus(LimbStatus s) {
  return static_cast<int>(s) <= static_cast<int>(LimbStatus::kInvalidInput);
}

// The outcome's overall status and stage agree with its limbs.
inline void CheckOutcome(const ReachOutcome& o) {
  FUZZ_CHECK(KnownStatus(o.status), "outcome status %d", static_cast<int>(o.status));
  FUZZ_CHECK(std::isfinite(o.weight) && std::isfinite(o.weight_used) && o.weight_used >= 0 &&
                 o.weight_used <= 1 + 1e-12,
             "weights u %.17g used %.17g", o.weight, o.weight_used);
  for (const LimbOutcome* l : {&o.arms[0], &o.arms[1], &o.legs[0], &o.legs[1]}) {
    FUZZ_CHECK(KnownStatus(l->status) && std::isfinite(l->swivel) && std::isfinite(l->margin),
               "limb outcome status %d swivel %.17g margin %.17g", static_cast<int>(l->status),
               l->swivel, l->margin);
    if (l->arrived) FUZZ_CHECK(l->ok(), "arrived without reaching");
  }
  if (o.status == LimbStatus::kReached) {
    for (const LimbOutcome& a : o.arms) {
      if (a.active) FUZZ_CHECK(a.ok(), "reached overall, an active arm says %s", ToString(a.status));
    }
    for (const LimbOutcome& l : o.legs) {
      FUZZ_CHECK(l.ok(), "reached overall, a leg says %s", ToString(l.status));
    }
  } else {
    const LimbOutcome* at = nullptr;
    switch (o.stage) {
      case ReachStage::kRightArm: at = &o.arms[0]; break;
      case ReachStage::kLeftArm: at = &o.arms[1]; break;
      case ReachStage::kRightLeg: at = &o.legs[0]; break;
      case ReachStage::kLeftLeg: at = &o.legs[1]; break;
      default: break;
    }
    if (at != nullptr) {
      FUZZ_CHECK(at->status == o.status, "outcome %s at %s, whose limb says %s",
                 ToString(o.status), ToString(o.stage), ToString(at->status));
    }
  }
}

}  // namespace reach::fuzz
