// Scene loading (issue 5: the default scene loads in under 200 ms): the whole
// LoadScene of resources/scenes/default.xml (XML, BCN_Epileptic.X through
// assimp, limbs, roles, mesh-fitted parts, behaviors, the 13,584-triangle
// room), and its parts alone: the XML, the character import, the room's OBJ.
// first_ms is the process's first load (cold caches, assimp's first use),
// the mean is over warm repeats.
#include <benchmark/benchmark.h>

#include <chrono>
#include <stdexcept>
#include <string>

#include "reach/scene/asset_import.h"
#include "reach/scene/scene.h"
#include "reach/scene/scene_xml.h"

namespace reach {
namespace {

const std::string kDefaultScene = REACH_SOURCE_DIR "/resources/scenes/default.xml";

template <typename F>
double Milliseconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void BM_LoadDefaultScene(benchmark::State& state) {
  static double first = -1;
  // The first load, checked: a scene that did not load is an error, not a fast load.
  if (first < 0) {
    try {
      first = Milliseconds([] {
        const Scene s = LoadScene(kDefaultScene);
        if (s.characters.empty() || s.triangle_count < 12000) throw std::runtime_error("incomplete");
      });
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  for (auto _ : state) {
    const Scene s = LoadScene(kDefaultScene);
    benchmark::DoNotOptimize(s.triangle_count);
  }
  state.counters["first_ms"] = first;
}
BENCHMARK(BM_LoadDefaultScene)->Unit(benchmark::kMillisecond);

void BM_ReadDefaultSceneXml(benchmark::State& state) {
  static double first = -1;
  auto read = [] { benchmark::DoNotOptimize(ReadSceneFile(kDefaultScene).characters.size()); };
  if (first < 0) first = Milliseconds(read);
  for (auto _ : state) read();
  state.counters["first_ms"] = first;
}
BENCHMARK(BM_ReadDefaultSceneXml)->Unit(benchmark::kMillisecond);

void BM_ImportBcnEpileptic(benchmark::State& state) {
  static double first = -1;
  ImportOptions o;
  o.ground = true;
  auto load = [&] {
    benchmark::DoNotOptimize(ImportCharacter(REACH_ASSIMP_MODELS_DIR "/X/BCN_Epileptic.X", o).meshes.size());
  };
  if (first < 0) first = Milliseconds(load);
  for (auto _ : state) load();
  state.counters["first_ms"] = first;
}
BENCHMARK(BM_ImportBcnEpileptic)->Unit(benchmark::kMillisecond);

void BM_ImportEnvironmentObj(benchmark::State& state) {
  static double first = -1;
  auto load = [] {
    benchmark::DoNotOptimize(
        ImportStaticMesh(REACH_SOURCE_DIR "/resources/meshes/environment.obj").triangle_count());
  };
  if (first < 0) first = Milliseconds(load);
  for (auto _ : state) load();
  state.counters["first_ms"] = first;
}
BENCHMARK(BM_ImportEnvironmentObj)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace reach
