// Scene loading (the target: the default scene loads in under 200 ms): the whole
// LoadScene of resources/scenes/default.xml (XML, BCN_Epileptic.X through
// assimp, limbs, roles, mesh-fitted parts, behaviors, the 13,584-triangle
// room), and its parts alone: the XML, the character import, the room's OBJ.
// first_ms is the process's first load (cold caches, assimp's first use),
// the mean is over warm repeats. BM_LoadObstacles: scenes of many
// obstacles, to show loading stays linear in their count.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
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

// A scene of n primitive obstacles (boxes, spheres, capsules in turn, each
// named, placed and turned) and one character, written once to a file.
std::string ObstacleScene(int n) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("reach_bench_obstacles_" + std::to_string(n) + ".xml")).string();
  std::ofstream out(path);
  out << "<scene version=\"1\">\n  <character name=\"a\" asset=\"builtin:default\"/>\n  <obstacles>\n";
  for (int i = 0; i < n; ++i) {
    const std::string place = "name=\"obstacle_" + std::to_string(i) + "\" position=\"" + std::to_string(3 + (i % 100) * 0.5) +
                              " " + std::to_string((i / 100) % 100 * 0.1) + " " + std::to_string(5 + i / 10000) + "\"";
    if (i % 3 == 0)
      out << "    <box " << place << " euler=\"0 " << i % 90 << " 0\" half-extents=\"0.1 0.05 0.1\"/>\n";
    else if (i % 3 == 1)
      out << "    <sphere " << place << " radius=\"0.05\"/>\n";
    else
      out << "    <capsule " << place << " euler=\"" << i % 90 << " 0 0\" radius=\"0.03\" half-length=\"0.1\"/>\n";
  }
  out << "  </obstacles>\n</scene>\n";
  return path;
}

// LoadScene of n obstacles, and (world:1) their SceneRun too, which puts them
// into a collision world: both linear in n (us_per_obstacle stays flat). The
// limit asked of it: 60,000 obstacles in <= 2 s.
void BM_LoadObstacles(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool world = state.range(1) != 0;
  const std::string path = ObstacleScene(n);
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto scene = std::make_shared<const Scene>(LoadScene(path));
    if (static_cast<int>(scene->obstacles.size()) != n) {
      state.SkipWithError("obstacles missing");
      break;
    }
    if (world) {
      SceneRun run(scene);
      benchmark::DoNotOptimize(run.collision().ObstacleCount());
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["obstacles"] = n;
  state.counters["us_per_obstacle"] = 1e6 * seconds / (static_cast<double>(state.iterations()) * n);
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadObstacles)
    ->ArgNames({"n", "world"})
    ->ArgsProduct({{15000, 30000, 60000, 120000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace reach
