// Shared by the scene and behavior fuzzers: where their inputs pretend to
// live, what a LoadError must look like, which scenes can be built without
// importing assets, and a short run of a built scene with its checks.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "fuzz_input.h"
#include "reach/engine/pose.h"
#include "reach/engine/reach.h"
#include "reach/ik/math.h"
#include "reach/scene/load_error.h"
#include "reach/scene/scene.h"
#include "reach/scene/scene_xml.h"

namespace reach::fuzz {

// The input is read as if it were resources/scenes/fuzz.xml (the file need
// not exist): ${resources} and relative paths then point into the tree.
inline std::string SceneFuzzFile() { return std::string(REACH_SOURCE_DIR) + "/resources/scenes/fuzz.xml"; }

inline void CheckLoadError(const LoadError& e) {
  FUZZ_CHECK(e.line() >= 0, "LoadError at line %d", e.line());
  FUZZ_CHECK(!e.message().empty() && !e.file().empty(), "LoadError without a message or file");
}

// True when BuildScene would read no file but this tree's behaviors: built-in
// characters, no mesh obstacles, behaviors inline or in resources/behaviors.
// Also bounds the size of the run (characters, tasks).
inline bool NeedsNoAssets(const SceneDesc& desc, const std::string& file,
                          const XmlReadOptions& options) {
  if (desc.characters.size() > 3 || desc.tasks.size() > 24) return false;
  const std::string behaviors = std::string(REACH_SOURCE_DIR) + "/resources/behaviors/";
  for (const ObstacleDesc& o : desc.obstacles) {
    if (o.kind == ObstacleDesc::Kind::kMesh) return false;
  }
  if (desc.bodies.size() > 32) return false;
  for (const BodyDesc& b : desc.bodies) {
    if (b.shape == BodyShapeKind::kMesh) return false;
  }
  for (const CharacterDesc& c : desc.characters) {
    if (c.asset != kBuiltinDefaultCharacter) return false;
    for (const BehaviorRefDesc& b : c.behaviors) {
      if (b.inline_behavior) continue;
      try {
        const std::string path = ResolvePath(ExpandVariables(b.file, options.variables, b.where), file);
        std::error_code ec;
        if (path.rfind(behaviors, 0) != 0 || path.find("/..") != std::string::npos ||
            !std::filesystem::is_regular_file(path, ec)) {
          return false;
        }
      } catch (const LoadError&) {
        return false;
      }
    }
  }
  return true;
}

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

// A few steps spread over the scene's duration, checked after each.
inline void RunScene(const std::shared_ptr<const Scene>& scene, int steps) {
  SceneRun run(scene);
  const double dt = std::clamp(scene->end_time / steps, 1.0 / 60.0, 0.5);
  for (int s = 0; s < steps; ++s) {
    run.Step(dt);
    for (size_t c = 0; c < scene->characters.size(); ++c) {
      const Entity e = run.entity(static_cast<int>(c));
      const Pose* pose = GetPose(run.world(), e);
      FUZZ_CHECK(pose != nullptr && FinitePose(*pose), "character %zu: pose not finite at step %d",
                 c, s);
      const ReachOutcome* outcome = GetOutcome(run.world(), e);
      FUZZ_CHECK(outcome != nullptr, "character %zu has no outcome", c);
      CheckOutcome(*outcome);
    }
  }
}

}  // namespace reach::fuzz
