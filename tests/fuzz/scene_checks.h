// Shared by the scene and behavior fuzzers: where their inputs pretend to
// live, what a LoadError must look like, which scenes can be built without
// importing assets, and a short run of a built scene with the checks of
// engine_checks.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "engine_checks.h"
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
