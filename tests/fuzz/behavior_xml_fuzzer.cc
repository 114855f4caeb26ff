// libFuzzer target: the behavior loader (ReadBehavior, then BuildBehavior
// through BuildScene) on arbitrary text. Checks:
//   - ReadBehavior returns a behavior or throws LoadError, nothing else;
//   - what it reads is written (WriteBehavior) to text that reads back to
//     the same data;
//   - the behavior, put inline on the built-in character, builds or throws
//     LoadError (a file never trips an assertion or a sanitizer); the built
//     BodyBehavior evaluates over the whole swing plane to finite postures,
//     weights in [0, 1] summing to 1 and ordered swivel params; and a few
//     reaches driven by it give finite poses and consistent outcomes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeinfo>

#include "fuzz_input.h"
#include "reach/ik/behavior.h"
#include "reach/scene/load_error.h"
#include "reach/scene/scene.h"
#include "reach/scene/scene_xml.h"
#include "scene_checks.h"

namespace reach::fuzz {
namespace {

void CheckBehavior(const BodyBehavior& b) {
  BehaviorSample sample = b.MakeSample();
  BehaviorCursor cursor;
  const double hx = b.triangulation().half_x(), hy = b.triangulation().half_y();
  for (int i = -1; i <= 11; ++i) {
    for (int j = -1; j <= 11; ++j) {
      const Eigen::Vector2d s(hx * (i / 5.0 - 1.0), hy * (j / 5.0 - 1.0));
      const BehaviorStatus st = b.Evaluate(s, &cursor, &sample);
      FUZZ_CHECK(st != BehaviorStatus::kInvalidInput, "finite swing gave invalid_input");
      FUZZ_CHECK(sample.posture.AllFinite(), "posture not finite at (%g, %g)", s.x(), s.y());
      FUZZ_CHECK(std::abs(sample.weights.sum() - 1) <= 1e-12 && sample.weights.minCoeff() >= 0,
                 "weights (%g, %g, %g)", sample.weights[0], sample.weights[1], sample.weights[2]);
      FUZZ_CHECK(sample.search.min <= sample.search.initial &&
                     sample.search.initial <= sample.search.max,
                 "swivel params out of order");
    }
  }
}

// Where the reaches go, in the character's frame: ahead, to the side, high,
// low, across, behind (x is the character's left).
constexpr double kTargets[][3] = {{-0.2, 1.2, 0.5},  {-0.7, 1.3, 0.0}, {-0.2, 1.9, 0.3},
                                  {-0.3, 0.4, 0.4},  {0.3, 1.1, 0.4},  {-0.3, 1.0, -0.4}};

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach;
  using namespace reach::fuzz;
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  const std::string file = SceneFuzzFile();
  const XmlReadOptions options = FuzzReadOptions(file);

  const std::optional<BehaviorDesc> read = ReadBehaviorAndWriteBack(xml, file, options);
  if (!read) return 0;
  const BehaviorDesc& desc = *read;

  // The behavior inline on the built-in character, with a reach per target.
  SceneDesc scene_desc;
  scene_desc.name = "fuzz";
  CharacterDesc c;
  c.name = "hero";
  c.asset = kBuiltinDefaultCharacter;
  BehaviorRefDesc ref;
  ref.arm = desc.arm;
  ref.inline_behavior = desc;
  c.behaviors.push_back(ref);
  scene_desc.characters.push_back(c);
  const double side = desc.arm == LimbKind::kRightArm ? 1.0 : -1.0;
  double start = 0.1;
  for (const auto& t : kTargets) {
    TaskDesc task;
    task.character = "hero";
    task.hand = desc.arm;
    task.space = TaskDesc::Space::kCharacter;
    task.position = Eigen::Vector3d(side * t[0], t[1], t[2]);
    task.start = start;
    task.duration = 0.3;
    start += 0.4;
    scene_desc.tasks.push_back(task);
  }
  const std::shared_ptr<const Scene> scene = BuildChecked(scene_desc, file, options);
  if (scene == nullptr) return 0;
  const Hand hand = desc.arm == LimbKind::kRightArm ? Hand::kRight : Hand::kLeft;
  const auto& behavior = scene->characters[0].setup.behaviors[hand];
  FUZZ_CHECK(behavior != nullptr, "the built scene lost the behavior");
  CheckBehavior(*behavior);
  RunScene(scene, 12);
  return 0;
}
