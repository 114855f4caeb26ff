// Shared by the scene and behavior fuzzers: where their inputs pretend to
// live, what a LoadError must look like, which scenes can be built without
// importing assets, and a short run of a built scene with the checks of
// engine_checks.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeinfo>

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

// The options the fuzzers read with: the tree's variables for `file`, no
// check that the files a scene names exist.
inline XmlReadOptions FuzzReadOptions(const std::string& file) {
  XmlReadOptions options;
  options.variables = DefaultVariables(file);
  options.check_files = false;
  return options;
}

inline void CheckLoadError(const LoadError& e) {
  FUZZ_CHECK(e.line() >= 0, "LoadError at line %d", e.line());
  FUZZ_CHECK(!e.message().empty() && !e.file().empty(), "LoadError without a message or file");
}

// What `read` (ReadScene or ReadBehavior, named `what` in messages) makes of
// `xml`: empty after a LoadError, which is checked; never another
// exception. What it reads is written by `write` to text that reads back to
// the same data: read(write(x)) == x.
template <typename Desc, typename Read, typename Write>
std::optional<Desc> ReadAndWriteBack(const char* what, std::string_view xml, const std::string& file,
                                     const XmlReadOptions& options, Read read, Write write) {
  Desc desc;
  try {
    desc = read(xml, file, options);
  } catch (const LoadError& e) {
    CheckLoadError(e);
    return std::nullopt;
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "%s threw %s (not a LoadError): %s", what, typeid(e).name(), e.what());
  }
  const std::string written = write(desc);
  Desc again;
  try {
    again = read(written, file, options);
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "%s: what was written does not read back: %s\n%s", what, e.what(), written.c_str());
  }
  FUZZ_CHECK(again == desc, "%s: read(write(x)) differs from x:\n%s", what, written.c_str());
  return desc;
}

inline std::optional<SceneDesc> ReadSceneAndWriteBack(std::string_view xml, const std::string& file,
                                                      const XmlReadOptions& options) {
  return ReadAndWriteBack<SceneDesc>(
      "ReadScene", xml, file, options,
      [](std::string_view x, const std::string& f, const XmlReadOptions& o) { return ReadScene(x, f, o); },
      [](const SceneDesc& d) { return WriteScene(d); });
}

inline std::optional<BehaviorDesc> ReadBehaviorAndWriteBack(std::string_view xml, const std::string& file,
                                                            const XmlReadOptions& options) {
  return ReadAndWriteBack<BehaviorDesc>(
      "ReadBehavior", xml, file, options,
      [](std::string_view x, const std::string& f, const XmlReadOptions& o) { return ReadBehavior(x, f, o); },
      [](const BehaviorDesc& d) { return WriteBehavior(d); });
}

// BuildScene's scene, or null after a LoadError, which is checked; never
// another exception.
inline std::shared_ptr<const Scene> BuildChecked(const SceneDesc& desc, const std::string& file,
                                                 const XmlReadOptions& options) {
  try {
    return std::make_shared<const Scene>(BuildScene(desc, file, options));
  } catch (const LoadError& e) {
    CheckLoadError(e);
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "BuildScene threw %s (not a LoadError): %s", typeid(e).name(), e.what());
  }
  return nullptr;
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
