// libFuzzer target: the XML scene loader (scene/scene_xml.h, scene.h) on
// arbitrary text. Checks:
//   - ReadScene either returns a scene or throws LoadError (never another
//     exception, never a crash), with a message and a line >= 0;
//   - a scene it reads is written (WriteScene) to text that reads back to the
//     same data: read(write(x)) == x;
//   - a scene that needs no asset file (built-in characters, no mesh
//     obstacles, behaviors inline or from resources/behaviors) builds
//     (BuildScene) or throws LoadError, and then runs: a few SceneRun steps
//     give finite poses and outcome statuses that agree with their arms.
// Paths resolve against resources/scenes/ of this source tree, as if the
// input were a file there; nothing is written.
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
#include "reach/engine/reach.h"
#include "reach/scene/load_error.h"
#include "reach/scene/scene.h"
#include "reach/scene/scene_xml.h"
#include "scene_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach;
  using namespace reach::fuzz;
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  const std::string file = SceneFuzzFile();
  const XmlReadOptions options = FuzzReadOptions(file);

  const std::optional<SceneDesc> desc = ReadSceneAndWriteBack(xml, file, options);
  if (!desc || !NeedsNoAssets(*desc, file, options)) return 0;
  const std::shared_ptr<const Scene> scene = BuildChecked(*desc, file, options);
  if (scene == nullptr) return 0;
  RunScene(scene, 8);
  return 0;
}
