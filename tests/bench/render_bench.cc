// reach::render frames per second of the default scene at 640x480 (the
// target: 30 fps or more on llvmpipe):
// resources/scenes/default.xml loaded by reach::scene's LoadScene (its
// character's skinned mesh, or the built-in character's capsule skin, and
// its room of mesh obstacles), played once by SceneRun beforehand to record
// a pose per frame, then drawn as a demo draws it: skins posed by their
// bone matrices only, obstacles uploaded once, the floor, each active
// hand's target and trail, each arm's elbow orbit circle and swivel marker.
//
//   BM_RenderDefaultScene/samples/shadow_map   one frame: record, render, read back
//   BM_WritePng                                one 640x480 frame to a PNG file
//
// Counters: fps (frames per wall-clock second: the software rasteriser
// works on threads of its own, so CPU time of the calling thread says
// little), process_cpu_ms (all threads' CPU time per frame), triangles.
// The median over repetitions:
//   build/tests/bench/reach_bench --benchmark_filter=RenderDefaultScene
//     --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Built when reach_bench links reach::render and reach::scene.
#if __has_include("reach/render/renderer.h") && __has_include("reach/scene/scene.h")

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "reach/engine/default_character.h"
#include "reach/engine/reach.h"
#include "reach/render/renderer.h"
#include "reach/scene/scene.h"

namespace reach {
namespace {

double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

Eigen::Isometry3d ToIsometry(const Transform& t) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = t.rotation.toRotationMatrix();
  m.translation() = t.translation;
  return m;
}

// One recorded frame of one character.
struct CharacterFrame {
  std::vector<Transform> model;            // pose, model space
  std::array<bool, 2> active{};            // by Hand
  std::array<Eigen::Vector3d, 2> target{};  // world
};

struct Recording {
  std::shared_ptr<const Scene> scene;
  std::vector<std::vector<CharacterFrame>> frames;  // [frame][character]
  std::string error;
};

// The default scene played at 30 frames per second to its end. Loaded once
// per process: LoadScene imports the assets, and the run solves the IK.
const Recording& DefaultRecording() {
  static const Recording recording = [] {
    Recording r;
    try {
      r.scene = std::make_shared<const Scene>(
          LoadScene(std::string(REACH_SOURCE_DIR) + "/resources/scenes/default.xml"));
    } catch (const std::exception& e) {
      r.error = e.what();
      return r;
    }
    SceneRun run(r.scene);
    const double dt = 1.0 / 30;
    while (!run.done()) {
      run.Step(dt);
      std::vector<CharacterFrame> frame(r.scene->characters.size());
      for (size_t c = 0; c < frame.size(); ++c) {
        const Entity e = run.entity(static_cast<int>(c));
        const CharacterComponent* character = run.world().Get<CharacterComponent>(e);
        if (character != nullptr) frame[c].model = character->pose.model;
        for (const Hand h : kHands) {
          const std::optional<HandGoal> goal = GetHandGoal(run.world(), e, h);
          if (!goal) continue;
          frame[c].active[static_cast<size_t>(h)] = goal->active;
          frame[c].target[static_cast<size_t>(h)] = goal->target.position_ws;
        }
      }
      r.frames.push_back(std::move(frame));
    }
    return r;
  }();
  return recording;
}

struct CharacterDraw {
  std::vector<SkinnedMeshId> skins;
  Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
  std::shared_ptr<const Character> character;
};

struct BenchScene {
  std::unique_ptr<Renderer> renderer;
  const Recording* recording = nullptr;
  std::vector<CharacterDraw> characters;
  std::vector<std::pair<MeshId, Eigen::Isometry3d>> meshes;
  Camera camera;
  long skin_triangles = 0, environment_triangles = 0;
  std::vector<Eigen::Vector3d> trail;  // scratch
};

// Nullptr with the reason in `error` when the scene or EGL cannot load.
std::unique_ptr<BenchScene> MakeScene(int samples, int shadow_map, std::string* error) {
  const Recording& recording = DefaultRecording();
  if (!recording.error.empty() || recording.frames.empty()) {
    *error = "the default scene does not load: " + recording.error;
    return nullptr;
  }
  const Scene& scene = *recording.scene;
  auto s = std::make_unique<BenchScene>();
  s->recording = &recording;
  RendererOptions options;
  options.width = 640;
  options.height = 480;
  options.samples = samples;
  options.shadow_map_size = shadow_map;
  try {
    s->renderer = std::make_unique<Renderer>(options);
  } catch (const RenderError& e) {
    *error = std::string("no headless EGL: ") + e.what();
    return nullptr;
  }
  for (const SceneCharacter& c : scene.characters) {
    CharacterDraw draw;
    draw.character = c.setup.character;
    draw.world = ToIsometry(c.setup.model_to_world);
    const Skeleton& skeleton = draw.character->skeleton();
    if (c.meshes.empty()) {
      const std::vector<BodyPartDesc> parts =
          c.setup.parts.empty() ? DefaultBodyParts(skeleton) : c.setup.parts;
      const SkinnedMeshData skin = MakeBodyPartSkin(skeleton, parts);
      s->skin_triangles += skin.mesh.triangle_count();
      draw.skins.push_back(s->renderer->AddSkinnedMesh(skin));
    }
    for (const SkinnedMesh& m : c.meshes) {
      SkinnedMeshData skin;
      skin.mesh.positions = m.vertices;
      skin.mesh.normals = m.normals;
      skin.mesh.indices = m.indices;
      skin.influences = m.influences;
      skin.bind_model = m.bind_model;
      s->skin_triangles += skin.mesh.triangle_count();
      draw.skins.push_back(s->renderer->AddSkinnedMesh(skin));
    }
    s->characters.push_back(std::move(draw));
  }
  for (const SceneObstacle& o : scene.obstacles) {
    if (o.kind != ObstacleDesc::Kind::kMesh || o.mesh == nullptr) continue;
    MeshData mesh;
    mesh.positions = o.mesh->vertices;
    // No normals: faceted, as the flat solids are. Double-sided: the
    // environment's winding is not known; the renderer finds its closed
    // parts on upload, winds them outward and culls their back faces.
    mesh.indices = o.mesh->indices;
    s->environment_triangles += mesh.triangle_count();
    s->meshes.emplace_back(s->renderer->AddMesh(mesh), o.pose_ws);
  }
  s->camera.eye = scene.camera.eye;
  s->camera.target = scene.camera.target;
  s->camera.up = scene.camera.up;
  s->camera.fov_y = ToRadians(scene.camera.fov, scene.desc.angles);
  Lighting lighting;
  lighting.shadow_centre = Eigen::Vector3d(0, 0.9, 0.2);
  lighting.shadow_radius = 2.2;
  s->renderer->SetLighting(lighting);
  return s;
}

// Frame `f` of the recording as a demo draws it.
FrameStats DrawFrame(BenchScene& s, size_t f, Image* image) {
  const Scene& scene = *s.recording->scene;
  const std::vector<std::vector<CharacterFrame>>& frames = s.recording->frames;
  f %= frames.size();
  Renderer& r = *s.renderer;
  r.BeginFrame(s.camera);
  for (const auto& [mesh, pose] : s.meshes) r.DrawMesh(mesh, pose, Rgb(0xb0a898));
  for (const SceneObstacle& o : scene.obstacles) {
    switch (o.kind) {
      case ObstacleDesc::Kind::kBox: r.DrawBox(o.pose_ws, o.half_extents, Rgb(0x8a6f55)); break;
      case ObstacleDesc::Kind::kSphere: r.DrawSphere(o.pose_ws.translation(), o.radius, Rgb(0xe0d070)); break;
      case ObstacleDesc::Kind::kCapsule: {
        const Eigen::Vector3d axis = o.pose_ws.linear().col(2) * o.half_length;
        r.DrawCapsule(o.pose_ws.translation() - axis, o.pose_ws.translation() + axis, o.radius,
                      Rgb(0x404040));
        break;
      }
      case ObstacleDesc::Kind::kMesh: break;
    }
  }
  for (size_t c = 0; c < s.characters.size(); ++c) {
    const CharacterDraw& draw = s.characters[c];
    const CharacterFrame& now = frames[f][c];
    for (SkinnedMeshId skin : draw.skins) r.DrawSkinnedMesh(skin, draw.world, now.model);
    for (int h = 0; h < 2; ++h) {
      const LimbAdapter& arm = draw.character->limb(h == 0 ? LimbKind::kRightArm : LimbKind::kLeftArm);
      if (arm.base < 0 || !now.active[h]) continue;
      const Eigen::Vector3d shoulder = draw.world * now.model[arm.base].translation;
      const Eigen::Vector3d elbow = draw.world * now.model[arm.mid].translation;
      const Eigen::Vector3d wrist = draw.world * now.model[arm.end].translation;
      r.DrawCross(now.target[h], 0.08, 0.008, Style(Rgb(0xe03030)).Lit(false).XRay());
      // The trail: the wrist over the last second.
      s.trail.clear();
      for (size_t k = f >= 30 ? f - 30 : 0; k <= f; ++k) {
        s.trail.push_back(draw.world * frames[k][c].model[arm.end].translation);
      }
      r.DrawPolyline(s.trail, 0.005, Style(Rgb(0xe0a020)).XRay());
      const Eigen::Vector3d axis = (wrist - shoulder).normalized();
      const Eigen::Vector3d centre = shoulder + (elbow - shoulder).dot(axis) * axis;
      const double radius = (elbow - centre).norm();
      if (radius > 1e-3) r.DrawCircle(centre, axis, radius, 0.003, Style(Rgb(0x3090f0)).XRay());
      r.DrawSphere(elbow, 0.015, Style(Rgb(0x3090f0)).XRay());
    }
  }
  return r.EndFrame(image);
}

void BM_RenderDefaultScene(benchmark::State& state) {
  std::string error;
  std::unique_ptr<BenchScene> scene =
      MakeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), &error);
  if (!scene) {
    state.SkipWithError(error.c_str());
    return;
  }
  Image image;
  DrawFrame(*scene, 0, &image);  // warm up: shaders, buffers
  // REACH_RENDER_BENCH_FRAME=path.png: the middle frame, to look at.
  if (const char* path = std::getenv("REACH_RENDER_BENCH_FRAME"); path != nullptr && *path != 0) {
    DrawFrame(*scene, scene->recording->frames.size() / 2, &image);
    WritePng(image, path);
  }
  // REACH_RENDER_BENCH_SHEET=path.png: a contact sheet of eight frames.
  if (const char* path = std::getenv("REACH_RENDER_BENCH_SHEET"); path != nullptr && *path != 0) {
    const int total = static_cast<int>(scene->recording->frames.size());
    const std::vector<int> picks = ContactSheetFrames(total, 8);
    ContactSheet sheet(static_cast<int>(picks.size()), image.width, image.height);
    for (size_t i = 0; i < picks.size(); ++i) {
      DrawFrame(*scene, static_cast<size_t>(picks[i]), &image);
      sheet.Set(static_cast<int>(i), image, "frame " + std::to_string(picks[i]));
    }
    WritePng(sheet.image(), path);
  }
  size_t frame = 0;
  long triangles = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    const FrameStats stats = DrawFrame(*scene, frame++, &image);
    triangles = stats.triangles;
    benchmark::DoNotOptimize(image.rgb.data());
  }
  const double cpu = ProcessCpuSeconds() - cpu_start;
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  state.counters["process_cpu_ms"] = 1e3 * cpu / static_cast<double>(state.iterations());
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["skin_triangles"] = static_cast<double>(scene->skin_triangles);
  state.counters["environment_triangles"] = static_cast<double>(scene->environment_triangles);
  state.SetLabel(scene->renderer->info().renderer);
}
BENCHMARK(BM_RenderDefaultScene)
    ->ArgNames({"samples", "shadow_map"})
    ->Args({4, 2048})
    ->Args({4, 1024})
    ->Args({4, 0})
    ->Args({0, 0})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_WritePng(benchmark::State& state) {
  std::string error;
  std::unique_ptr<BenchScene> scene = MakeScene(4, 2048, &error);
  if (!scene) {
    state.SkipWithError(error.c_str());
    return;
  }
  Image image;
  DrawFrame(*scene, 0, &image);
  const std::string path = "/tmp/reach_render_bench_frame.png";
  for (auto _ : state) WritePng(image, path);
  std::remove(path.c_str());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WritePng)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace reach

#endif  // reach::render and reach::scene headers
