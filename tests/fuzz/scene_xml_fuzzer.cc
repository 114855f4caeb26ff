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
  XmlReadOptions options;
  options.variables = DefaultVariables(file);
  options.check_files = false;

  SceneDesc desc;
  try {
    desc = ReadScene(xml, file, options);
  } catch (const LoadError& e) {
    CheckLoadError(e);
    return 0;
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "ReadScene threw %s (not a LoadError): %s", typeid(e).name(), e.what());
  }

  // Written and read again: the same data.
  const std::string written = WriteScene(desc);
  SceneDesc again;
  try {
    again = ReadScene(written, file, options);
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "the written scene does not read back: %s\n%s", e.what(), written.c_str());
  }
  FUZZ_CHECK(again == desc, "read(write(scene)) differs from the scene:\n%s", written.c_str());

  if (!NeedsNoAssets(desc, file, options)) return 0;
  std::shared_ptr<const Scene> scene;
  try {
    scene = std::make_shared<const Scene>(BuildScene(desc, file, options));
  } catch (const LoadError& e) {
    CheckLoadError(e);
    return 0;
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "BuildScene threw %s (not a LoadError): %s", typeid(e).name(), e.what());
  }
  RunScene(scene, 8);
  return 0;
}
