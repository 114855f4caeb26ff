#include "run_command.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "command.h"
#include "options.h"
#include "reach/render/progress.h"
#include "reach/render/renderer.h"
#include "reach/render/video.h"
#include "reach/scene/export.h"
#include "reach/scene/load_error.h"
#include "reach/scene/scene.h"
#include "body_report.h"
#include "scene_view.h"

#ifndef REACH_SOURCE_DIR
#define REACH_SOURCE_DIR "."
#endif

namespace reach::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::string_view kUsage = R"(usage: reach {command} [scene.xml] [options]

{what}
Plays the scene (default: {scene}), renders it headless through EGL (no
display or GPU needed) and writes into the output directory:
  <name>.mp4, <name>.gif   the video, when ffmpeg is installed
  <name>.csv               one row per frame and character (status, goals,
                           errors, swivel, weights, IK time)
  <name>.bvh, <name>.glb   the motion as BVH and as glTF 2.0 (one file each
                           per character)
  frames/<name>_NNNN.png   PNG frames (see --frames)
  <name>_sheet.png         a contact sheet of the run
  summary.txt              the summary table printed on stdout
The files the scene's <output bvh csv gltf frames> names are written too,
relative to the working directory (several characters: <stem>_<name> for bvh
and gltf; frames, a printf pattern taking the frame number, gets the frames
--frames picks).
The summary gives the targets reached per hand, the failures by reason, the
IK time per tick (median and p99) and the render frame rate.

Options:
  --out DIR          output directory (default: out/<scene name>)
  --size WxH         frame size in pixels (default: the scene's <output>)
  --frames N         write every Nth frame as PNG (default 10); 'all' is 1,
                     'none' or 0 writes none
  --no-video         no MP4 or GIF
  --end-time T       stop after T seconds of scene time (default: the scene's end)
  --max-frames N     render at most N frames (frame 0 is the initial posture)
  --sheet N          thumbnails in the contact sheet (default 12, 0: none)
  --samples N        MSAA samples (default 4, 0: none)
  --shadow-map N     shadow map size in pixels (default 1024, 0: no shadows)
  --device D         auto (default), software or gpu
  --quiet            no progress bar
  -h, --help         show this help

Exit status: 0 when the run was written; 1 when the scene cannot be loaded
(the message names the file, line and what to fix), the renderer cannot
start, or an output cannot be written; 2 for a bad option.
)";

void Replace(std::string* text, std::string_view key, std::string_view value) {
  for (size_t at = text->find(key); at != std::string::npos; at = text->find(key, at + value.size())) {
    text->replace(at, key.size(), value);
  }
}

// A name safe as a directory or file name.
std::string SafeName(std::string name) {
  for (char& c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    if (!ok) c = '_';
  }
  return name.empty() || name == "." || name == ".." ? std::string("scene") : name;
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t i = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size()))) ;
  return values[std::min(values.size() - 1, i == 0 ? 0 : i - 1)];
}

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string Pad(std::string text, size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

// What the summary needs from a run.
struct TaskResult {
  const SceneTask* task = nullptr;
  bool started = false;  // its start lies within the run
  bool reached = false;
  LimbStatus last = LimbStatus::kInvalidInput;  // status of its last frame
};

std::vector<TaskResult> TaskResults(const Scene& scene, const std::vector<FrameReport>& report,
                                    double run_end) {
  std::vector<TaskResult> results;
  for (size_t t = 0; t < scene.tasks.size(); ++t) {
    const SceneTask& task = scene.tasks[t];
    // The task's window: until the same hand's next task starts.
    double until = run_end + 1;
    for (const SceneTask& other : scene.tasks) {
      if (other.character == task.character && other.hand == task.hand && other.start > task.start) {
        until = std::min(until, other.start);
      }
    }
    TaskResult r;
    r.task = &task;
    r.started = task.start < run_end;
    const size_t h = static_cast<size_t>(task.hand);
    for (const FrameReport& f : report) {
      if (f.character != task.character || f.time <= task.start || f.time > until + 1e-9) continue;
      const HandReport& hand = f.hands[h];
      r.last = hand.status;
      if (hand.active && hand.arrived && hand.status == LimbStatus::kReached) r.reached = true;
    }
    results.push_back(r);
  }
  return results;
}

std::string Summary(const Scene& scene, const std::vector<FrameReport>& report, int ticks,
                    double run_end) {
  std::ostringstream s;
  const std::vector<TaskResult> tasks = TaskResults(scene, report, run_end);
  s << "character    hand   targets  reached  not reached (status of the task's last frame)\n";
  for (size_t c = 0; c < scene.characters.size(); ++c) {
    for (Hand hand : {Hand::kRight, Hand::kLeft}) {
      int count = 0, reached = 0;
      std::map<std::string, int> failed;
      int started = 0;
      for (const TaskResult& t : tasks) {
        if (t.task->character != static_cast<int>(c) || t.task->hand != hand) continue;
        ++count;
        if (!t.started) continue;
        ++started;
        if (t.reached) {
          ++reached;
        } else {
          ++failed[ToString(t.last)];
        }
      }
      if (count == 0) continue;
      std::string why;
      for (const auto& [status, n] : failed) why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + status;
      if (started < count) why += (why.empty() ? "" : ", ") + std::to_string(count - started) + " not started";
      s << Pad(scene.characters[c].name, 12) << ' ' << Pad(ToString(hand), 6) << ' '
        << Pad(std::to_string(count), 8) << ' ' << Pad(std::to_string(reached), 8) << ' '
        << (why.empty() ? "-" : why) << '\n';
    }
  }
  // Failures by reason, over the frames where a hand had a target.
  std::map<std::string, int> frames_by_status;
  int active_frames = 0, body_collides = 0;
  for (const FrameReport& f : report) {
    if (f.body_collides) ++body_collides;
    for (const HandReport& h : f.hands) {
      if (!h.active) continue;
      ++active_frames;
      if (h.status != LimbStatus::kReached) ++frames_by_status[ToString(h.status)];
    }
  }
  s << "failures by reason: ";
  if (frames_by_status.empty() && body_collides == 0) s << "none";
  bool first = true;
  for (const auto& [status, n] : frames_by_status) {
    s << (first ? "" : ", ") << status << ' ' << n;
    first = false;
  }
  if (body_collides > 0) s << (first ? "" : ", ") << "body_collides " << body_collides;
  s << " (of " << active_frames << " hand-frames with a target)\n";
  // IK time per tick: the whole tick's characters together.
  std::vector<double> per_tick(static_cast<size_t>(ticks), 0.0);
  const size_t characters = std::max<size_t>(1, scene.characters.size());
  for (size_t i = 0; i < report.size(); ++i) {
    const size_t tick = i / characters;
    if (tick < per_tick.size()) per_tick[tick] += report[i].seconds;
  }
  s << "IK time per tick: median " << Fixed(1e6 * Quantile(per_tick, 0.5), 1) << " us, p99 "
    << Fixed(1e6 * Quantile(per_tick, 0.99), 1) << " us over " << ticks << " ticks ("
    << scene.characters.size() << (scene.characters.size() == 1 ? " character" : " characters")
    << ")\n";
  return s.str();
}

bool IsFileDefault(const RunConfig& config) { return config.scene.empty(); }

// Creates the directory of a file the scene's <output> names (relative to the
// working directory); says which name could not be made.
// `value`: the attribute's own value, for the message (the frames pattern
// rather than one frame's file).
bool MakeParentDirectory(const std::string& path, std::string_view what, std::ostream& err,
                         std::string_view value = {}) {
  const fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) return true;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) {
    err << "reach: <output " << what << "=\"" << (value.empty() ? path : value)
        << "\">: cannot create the directory " << parent.string() << ": " << ec.message() << '\n';
    return false;
  }
  return true;
}

// CPU time of every thread of the process (llvmpipe rasterises on threads
// of its own), s.
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace

std::string SourcePath(std::string_view relative) {
  return (fs::path(REACH_SOURCE_DIR) / fs::path(relative)).lexically_normal().string();
}

bool ParseRunArgs(std::span<const std::string_view> args, RunConfig* config, std::string* error) {
  OptionReader r(args);
  bool have_scene = false;
  while (r.Next()) {
    const std::string_view name = r.name();
    std::string_view v;
    const std::string option(name);
    if (r.positional()) {
      if (have_scene) {
        *error = "unexpected argument '" + option + "' (one scene file at most)";
        return false;
      }
      config->scene = option;
      have_scene = true;
    } else if (name == "-h" || name == "--help") {
      if (!r.Flag()) break;
      config->help = true;
    } else if (name == "--no-video") {
      if (!r.Flag()) break;
      config->video = false;
    } else if (name == "--quiet") {
      if (!r.Flag()) break;
      config->progress = false;
    } else if (name == "--out") {
      if (!r.Value(&v)) break;
      if (v.empty()) {
        r.Fail("option --out: the directory is empty");
        break;
      }
      config->out_dir = v;
    } else if (name == "--size") {
      if (!r.Value(&v)) break;
      if (!ParseSize(v, &config->width, &config->height)) {
        r.Fail("option --size: '" + std::string(v) + "' is not WIDTHxHEIGHT with both in 1..8192 (e.g. 640x480)");
        break;
      }
    } else if (name == "--frames") {
      if (!r.Value(&v)) break;
      if (v == "all") {
        config->frame_every = 1;
      } else if (v == "none") {
        config->frame_every = 0;
      } else if (!ParseIntIn(v, 0, 1000000, &config->frame_every)) {
        r.Fail("option --frames: '" + std::string(v) + "' is not 'all', 'none' or an integer N >= 0 (every Nth frame)");
        break;
      }
    } else if (name == "--end-time") {
      if (!r.Value(&v)) break;
      if (!ParseFinite(v, &config->end_time) || config->end_time < 0) {
        r.Fail("option --end-time: '" + std::string(v) + "' is not a time >= 0 in seconds");
        break;
      }
    } else if (name == "--max-frames") {
      if (!r.Value(&v)) break;
      if (!ParseIntIn(v, 1, 100000000, &config->max_frames)) {
        r.Fail("option --max-frames: '" + std::string(v) + "' is not an integer >= 1");
        break;
      }
    } else if (name == "--sheet") {
      if (!r.Value(&v)) break;
      if (!ParseIntIn(v, 0, 400, &config->sheet)) {
        r.Fail("option --sheet: '" + std::string(v) + "' is not an integer in 0..400");
        break;
      }
    } else if (name == "--samples") {
      if (!r.Value(&v)) break;
      if (!ParseIntIn(v, 0, 64, &config->samples)) {
        r.Fail("option --samples: '" + std::string(v) + "' is not an integer in 0..64");
        break;
      }
    } else if (name == "--shadow-map") {
      if (!r.Value(&v)) break;
      if (!ParseIntIn(v, 0, 16384, &config->shadow_map)) {
        r.Fail("option --shadow-map: '" + std::string(v) + "' is not an integer in 0..16384");
        break;
      }
    } else if (name == "--device") {
      if (!r.Value(&v)) break;
      RenderDevice device = RenderDevice::kAuto;
      if (!ParseRenderDevice(v, &device)) {
        r.Fail("option --device: '" + std::string(v) + "' is not one of auto, software, gpu");
        break;
      }
      config->device = v;
    } else {
      r.Fail("unknown option " + option);
      break;
    }
  }
  if (!r.error().empty()) {
    *error = r.error();
    return false;
  }
  return true;
}

std::string RunUsage(std::string_view command, std::string_view default_scene, std::string_view what) {
  std::string text(kUsage);
  Replace(&text, "{command}", command);
  Replace(&text, "{scene}", default_scene);
  Replace(&text, "{what}", what);
  return text;
}

int RunScene(const RunConfig& config, std::ostream& out, std::ostream& err) {
  // Load.
  std::shared_ptr<const Scene> scene;
  try {
    scene = std::make_shared<const Scene>(LoadScene(config.scene));
  } catch (const LoadError& e) {
    err << "reach: cannot load the scene: " << e.what() << '\n';
    return kExitFailure;
  } catch (const std::exception& e) {
    err << "reach: cannot load the scene " << config.scene << ": " << e.what() << '\n';
    return kExitFailure;
  }
  const std::string name =
      SafeName(scene->desc.name.empty() ? fs::path(config.scene).stem().string() : scene->desc.name);
  const fs::path out_dir = config.out_dir.empty() ? fs::path("out") / name : fs::path(config.out_dir);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    err << "reach: cannot create the output directory " << out_dir.string() << ": " << ec.message() << '\n';
    return kExitFailure;
  }
  if (config.frame_every > 0) {
    fs::create_directories(out_dir / "frames", ec);
    if (ec) {
      err << "reach: cannot create " << (out_dir / "frames").string() << ": " << ec.message() << '\n';
      return kExitFailure;
    }
  }

  // The scene's <output> names, besides the output directory's files: their
  // directories now, so that a bad name fails before the run.
  const OutputDesc& named = scene->output;
  if (!named.gltf.empty()) {
    try {
      CheckGltfPath(named.gltf);
    } catch (const std::invalid_argument& e) {
      err << "reach: <output gltf=\"" << named.gltf << "\">: " << e.what() << '\n';
      return kExitFailure;
    }
  }
  if (!MakeParentDirectory(named.bvh, "bvh", err) || !MakeParentDirectory(named.csv, "csv", err) ||
      !MakeParentDirectory(named.gltf, "gltf", err)) {
    return kExitFailure;
  }
  // The pattern was checked when the scene loaded (FramePath throws otherwise).
  auto named_frame = [&](int frame) {
    return named.frames.empty() ? std::string() : FramePath(named.frames, frame);
  };
  try {
    if (config.frame_every > 0 && !MakeParentDirectory(named_frame(0), "frames", err, named.frames)) return kExitFailure;
  } catch (const std::exception& e) {
    err << "reach: <output frames>: " << e.what() << '\n';
    return kExitFailure;
  }

  // Renderer.
  RendererOptions ro;
  ro.width = config.width > 0 ? config.width : scene->output.width;
  ro.height = config.height > 0 ? config.height : scene->output.height;
  ro.samples = config.samples;
  ro.shadow_map_size = config.shadow_map;
  ParseRenderDevice(config.device, &ro.device);
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<SceneView> view;
  try {
    renderer = std::make_unique<Renderer>(ro);
    view = std::make_unique<SceneView>(renderer.get(), *scene);
  } catch (const std::exception& e) {
    err << "reach: cannot start the renderer: " << e.what() << '\n';
    return kExitFailure;
  }
  const Camera camera = SceneCamera(*scene);

  // Frames: 0 is p_init, then one per step of 1 / fps.
  const double dt = 1.0 / scene->output.fps;
  const double end = config.end_time >= 0 ? std::min(config.end_time, scene->end_time) : scene->end_time;
  int steps = static_cast<int>(std::ceil(end / dt - 1e-9));
  if (config.max_frames > 0) steps = std::min(steps, config.max_frames - 1);
  const int frames = steps + 1;

  // Video.
  std::vector<std::unique_ptr<VideoWriter>> videos;
  if (config.video) {
    if (FindExecutable("ffmpeg").empty()) {
      err << "reach: ffmpeg is not installed (apt-get install ffmpeg): no video, frames and contact sheet only\n";
    } else {
      try {
        VideoOptions mp4;
        mp4.fps = scene->output.fps;
        videos.push_back(std::make_unique<VideoWriter>((out_dir / (name + ".mp4")).string(),
                                                       ro.width, ro.height, mp4));
        VideoOptions gif;
        gif.fps = scene->output.fps;
        gif.format = VideoFormat::kGif;
        gif.gif_width = std::min(ro.width, 480);
        gif.gif_fps = std::min(scene->output.fps, 15.0);
        videos.push_back(std::make_unique<VideoWriter>((out_dir / (name + ".gif")).string(),
                                                       ro.width, ro.height, gif));
      } catch (const std::exception& e) {
        err << "reach: no video: " << e.what() << '\n';
        videos.clear();
      }
    }
  }

  // Contact sheet.
  std::unique_ptr<ContactSheet> sheet;
  std::vector<int> sheet_slot(static_cast<size_t>(frames), -1);
  if (config.sheet > 0) {
    const std::vector<int> picks = ContactSheetFrames(frames, config.sheet);
    for (size_t i = 0; i < picks.size(); ++i) sheet_slot[static_cast<size_t>(picks[i])] = static_cast<int>(i);
    ContactSheetOptions so;
    so.columns = std::min<int>(4, static_cast<int>(picks.size()));
    so.thumb_width = std::min(320, ro.width);
    sheet = std::make_unique<ContactSheet>(static_cast<int>(picks.size()), ro.width, ro.height, so);
  }

  // The run, recorded as RunScene does (scene/export.h).
  SceneRun run(scene);
  BodyReport bodies(run);
  const size_t count = scene->characters.size();
  std::vector<Motion> motions(count);
  std::vector<std::string> names;
  for (size_t c = 0; c < count; ++c) {
    motions[c].skeleton = scene->characters[c].setup.character->shared_skeleton();
    motions[c].frame_time = dt;
    motions[c].frames.reserve(static_cast<size_t>(frames));
    names.push_back(scene->characters[c].name);
  }
  std::vector<FrameReport> report;
  report.reserve(static_cast<size_t>(steps) * count);
  auto record = [&]() {
    for (size_t c = 0; c < count; ++c) {
      const Entity e = run.entity(static_cast<int>(c));
      const CharacterComponent* cc = run.world().Get<CharacterComponent>(e);
      std::vector<Transform> local = cc->pose.local;
      const Skeleton& s = cc->character->skeleton();
      for (int j = 0; j < s.joint_count(); ++j) {
        if (s.parent(j) < 0) local[static_cast<size_t>(j)] = cc->model_to_world * local[static_cast<size_t>(j)];
      }
      motions[c].frames.push_back(std::move(local));
    }
  };

  ProgressOptions po;
  po.mode = config.progress ? ProgressOptions::Mode::kAuto : ProgressOptions::Mode::kPlain;
  std::optional<ProgressBar> progress;
  if (config.progress) progress.emplace(frames, stderr, po);
  Image image;
  double render_seconds = 0, png_seconds = 0, query_seconds = 0, render_cpu = 0;
  FrameStats stats;
  int pngs = 0, named_pngs = 0;
  const Clock::time_point start = Clock::now();
  record();
  for (int i = 0; i < frames; ++i) {
    if (i > 0) {
      run.Step(dt);
      bodies.Observe(run);
      record();
      for (size_t c = 0; c < count; ++c) {
        report.push_back(ReportFrame(run.world(), run.entity(static_cast<int>(c)), static_cast<int>(c), run.time()));
      }
    }
    view->Observe(run);
    const Clock::time_point r0 = Clock::now();
    const double cpu0 = ProcessCpuSeconds();
    try {
      stats = view->Render(run, camera, &image);
    } catch (const RenderError& e) {
      err << "reach: rendering frame " << i << " failed: " << e.what() << '\n';
      return kExitFailure;
    }
    render_seconds += std::chrono::duration<double>(Clock::now() - r0).count();
    render_cpu += ProcessCpuSeconds() - cpu0;
    query_seconds += view->last_query_seconds();
    for (std::unique_ptr<VideoWriter>& v : videos) {
      if (v && !v->Write(image)) {
        err << "reach: " << v->path() << ": " << v->error() << " (the video stops here)\n";
        v.reset();
      }
    }
    if (config.frame_every > 0 && i % config.frame_every == 0) {
      char file[64];
      std::snprintf(file, sizeof file, "_%04d.png", i);
      const Clock::time_point p0 = Clock::now();
      const std::string png = (out_dir / "frames" / (name + file)).string();
      try {
        WritePng(image, png);
        if (!named.frames.empty()) {
          // The same PNG again under the scene's name for it.
          const std::string copy = named_frame(i);
          if (!MakeParentDirectory(copy, "frames", err, named.frames)) return kExitFailure;
          // (Unless the name is the output directory's own file.)
          std::error_code same, copy_error;
          if (!fs::equivalent(png, copy, same)) {
            fs::copy_file(png, copy, fs::copy_options::overwrite_existing, copy_error);
          }
          if (copy_error) {
            err << "reach: <output frames=\"" << named.frames << "\">: cannot write " << copy << ": "
                << copy_error.message() << '\n';
            return kExitFailure;
          }
          ++named_pngs;
        }
      } catch (const std::exception& e) {
        err << "reach: " << e.what() << '\n';
        return kExitFailure;
      }
      png_seconds += std::chrono::duration<double>(Clock::now() - p0).count();
      ++pngs;
    }
    if (sheet && sheet_slot[static_cast<size_t>(i)] >= 0) {
      sheet->Set(sheet_slot[static_cast<size_t>(i)], image, Fixed(run.time(), 2) + " s");
    }
    if (progress) progress->Update(i + 1);
  }
  if (progress) progress->Finish();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  // Outputs.
  std::vector<std::string> written;
  for (std::unique_ptr<VideoWriter>& v : videos) {
    if (!v) continue;
    if (v->Close()) {
      written.push_back(fs::path(v->path()).filename().string());
    } else {
      err << "reach: " << v->path() << ": ffmpeg failed: " << v->error() << '\n';
    }
  }
  const std::string csv = (out_dir / (name + ".csv")).string();
  const std::string bvh = (out_dir / (name + ".bvh")).string();
  const std::string glb = (out_dir / (name + ".glb")).string();
  std::vector<std::string> named_written;
  try {
    SaveReportCsv(report, csv, names);
    written.push_back(fs::path(csv).filename().string());
    for (size_t c = 0; c < count; ++c) {
      const int n = static_cast<int>(count);
      const std::string bvh_path = CharacterPath(bvh, names[c], n);
      SaveBvh(motions[c], bvh_path);
      written.push_back(fs::path(bvh_path).filename().string());
      const std::string glb_path = CharacterPath(glb, names[c], n);
      SaveGltf(motions[c], glb_path, scene->characters[c].meshes);
      written.push_back(fs::path(glb_path).filename().string());
    }
    if (sheet) {
      const std::string path = (out_dir / (name + "_sheet.png")).string();
      WritePng(sheet->image(), path);
      written.push_back(fs::path(path).filename().string());
    }
  } catch (const std::exception& e) {
    err << "reach: " << e.what() << '\n';
    return kExitFailure;
  }
  const char* writing = "";  // the <output> attribute being written
  try {
    if (!named.csv.empty()) {
      writing = "csv";
      SaveReportCsv(report, named.csv, names);
      named_written.push_back(named.csv);
    }
    for (size_t c = 0; c < count; ++c) {
      if (!named.bvh.empty()) {
        writing = "bvh";
        const std::string path = CharacterPath(named.bvh, names[c], static_cast<int>(count));
        SaveBvh(motions[c], path);
        named_written.push_back(path);
      }
      if (!named.gltf.empty()) {
        writing = "gltf";
        const std::string path = CharacterPath(named.gltf, names[c], static_cast<int>(count));
        SaveGltf(motions[c], path, scene->characters[c].meshes);
        named_written.push_back(path);
      }
    }
  } catch (const std::exception& e) {
    err << "reach: <output " << writing << ">: " << e.what() << '\n';
    return kExitFailure;
  }
  if (pngs > 0) written.push_back("frames/ (" + std::to_string(pngs) + " PNG)");

  std::ostringstream s;
  s << "scene " << name << " (" << scene->file << "): " << count
    << (count == 1 ? " character, " : " characters, ") << scene->tasks.size() << " tasks, "
    << Fixed(steps * dt, 2) << " s\n";
  s << Summary(*scene, report, steps, steps * dt);
  s << bodies.Summary(run);
  const RenderInfo& info = renderer->info();
  s << "render: " << frames << " frames at " << ro.width << 'x' << ro.height << " in "
    << Fixed(render_seconds, 2) << " s: " << Fixed(frames / std::max(render_seconds, 1e-9), 1)
    << " fps (" << info.renderer << ", " << info.samples << "x MSAA, shadow map "
    << info.shadow_map_size << ", " << stats.triangles << " triangles; the contact overlay's queries took "
    << Fixed(query_seconds, 2) << " s of it)\n";
  s << "render CPU: " << Fixed(1e3 * render_cpu / frames, 1)
    << " ms per frame over all threads (wall time depends on the machine's load)\n";
  s << "whole run: " << Fixed(wall, 2) << " s, " << Fixed(frames / std::max(wall, 1e-9), 1)
    << " fps with IK, video encoding and " << pngs << " PNG (" << Fixed(png_seconds, 2) << " s)\n";
  s << "wrote " << out_dir.string() << "/:";
  for (const std::string& w : written) s << ' ' << w;
  s << '\n';
  if (named_pngs > 0) named_written.push_back(named.frames + " (" + std::to_string(named_pngs) + " PNG)");
  if (!named_written.empty()) {
    s << "wrote the scene's <output> names:";
    for (const std::string& w : named_written) s << ' ' << w;
    s << '\n';
  }
  out << s.str();
  std::ofstream summary(out_dir / "summary.txt");
  summary << s.str();
  if (!summary || !out.flush()) {
    err << "reach: cannot write the summary\n";
    return kExitFailure;
  }
  return kExitOk;
}

namespace {

int RunWithDefault(std::string_view command, const std::string& default_scene, std::string_view what,
                   std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  RunConfig config;
  std::string error;
  if (!ParseRunArgs(args, &config, &error)) {
    err << "reach " << command << ": " << error << "\n(see reach " << command << " --help)\n";
    return kExitUsage;
  }
  if (config.help) {
    out << RunUsage(command, default_scene, what);
    return out.flush() ? kExitOk : kExitFailure;
  }
  if (IsFileDefault(config)) config.scene = default_scene;
  return RunScene(config, out, err);
}

}  // namespace

int RunRun(std::span<const std::string_view> args, std::istream&, std::ostream& out, std::ostream& err) {
  return RunWithDefault("run", SourcePath("resources/scenes/default.xml"),
                        "The main job: a scene played and rendered.", args, out, err);
}

int RunFigure10(std::span<const std::string_view> args, std::istream&, std::ostream& out,
                std::ostream& err) {
  return RunWithDefault("figure10", SourcePath("resources/scenes/figure10.xml"),
                        "The paper's Figure 10: three body behaviors (normal, tired, head and left\n"
                        "arm) side by side reaching the same targets.",
                        args, out, err);
}

int RunFigure11(std::span<const std::string_view> args, std::istream&, std::ostream& out,
                std::ostream& err) {
  return RunWithDefault("figure11", SourcePath("resources/scenes/figure11.xml"),
                        "The paper's Figure 11: the right hand from behind the back to the front,\n"
                        "close to the body; the swivel search avoids self-collision.",
                        args, out, err);
}

int RunTwoArms(std::span<const std::string_view> args, std::istream&, std::ostream& out,
               std::ostream& err) {
  return RunWithDefault("two-arms", SourcePath("demos/scenes/two_arms.xml"),
                        "Two-arm reaching: both hands at once, their behaviors merged by the\n"
                        "handedness weight, around a table.",
                        args, out, err);
}

}  // namespace reach::cli
