#include "run_command.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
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
#include "frame_sinks.h"
#include "reach/scene/export.h"
#include "reach/scene/load_error.h"
#include "reach/scene/recorder.h"
#include "reach/scene/resources.h"
#include "reach/scene/scene.h"
#include "body_report.h"
#include "scene_view.h"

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
  <name>.bvh               the motion as BVH (one file per character)
  <name>.glb               the character as glTF 2.0: its skinned mesh (the
                           body-part capsules when it has none), skeleton
                           and motion (one file per character)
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
  --load-seconds S   stop loading a scene whose files take longer than S
                     seconds to read (default 40, 0: no limit)
  --load-memory M    the memory, MiB, loading may add (default 3072, 0: no
                     limit): an asset whose header asks for more fails to load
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

// A release has no target: it is listed with the grasps and places only. A
// grasp's target is reached when the hand took its body.
std::vector<TaskResult> TaskResults(const Scene& scene, const std::vector<FrameReport>& report,
                                    const std::vector<HandEvent>& events, double run_end) {
  std::vector<TaskResult> results;
  for (size_t t = 0; t < scene.tasks.size(); ++t) {
    const SceneTask& task = scene.tasks[t];
    if (task.kind == TaskDesc::Kind::kRelease) continue;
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
    if (task.kind == TaskDesc::Kind::kGrasp) {
      r.reached = false;
      for (const HandEvent& ev : events)
        if (ev.task == static_cast<int>(t) && ev.status == GraspStatus::kOk) r.reached = true;
    }
    results.push_back(r);
  }
  return results;
}

std::string Summary(const Scene& scene, const std::vector<FrameReport>& report,
                    const std::vector<HandEvent>& events, int ticks, double run_end) {
  std::ostringstream s;
  const std::vector<TaskResult> tasks = TaskResults(scene, report, events, run_end);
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

// Caps the process's address space (RLIMIT_AS) at its size now plus
// `extra` bytes for its lifetime, then restores it: an asset whose header
// asks for terabytes (assimp's own test model invalid/OutOfMemory.off)
// fails to allocate, a LoadError at once, instead of paging for minutes.
// Not under AddressSanitizer, whose shadow memory is terabytes of address
// space; 0: no cap.
class AddressSpaceCap {
 public:
  explicit AddressSpaceCap(uint64_t extra) {
#if defined(__SANITIZE_ADDRESS__)
    extra = 0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    extra = 0;
#endif
#endif
    if (extra == 0 || getrlimit(RLIMIT_AS, &saved_) != 0) return;
    std::ifstream statm("/proc/self/statm");
    uint64_t pages = 0;
    if (!(statm >> pages)) return;
    rlimit cap = saved_;
    cap.rlim_cur = pages * static_cast<uint64_t>(sysconf(_SC_PAGESIZE)) + extra;
    if (saved_.rlim_cur != RLIM_INFINITY && saved_.rlim_cur < cap.rlim_cur) return;
    active_ = setrlimit(RLIMIT_AS, &cap) == 0;
  }
  ~AddressSpaceCap() {
    if (active_) setrlimit(RLIMIT_AS, &saved_);
  }
  AddressSpaceCap(const AddressSpaceCap&) = delete;
  AddressSpaceCap& operator=(const AddressSpaceCap&) = delete;

 private:
  rlimit saved_{};
  bool active_ = false;
};

// The scene, loaded within --load-seconds and --load-memory; its warnings
// (fallbacks taken) printed.
std::shared_ptr<const Scene> LoadRunScene(const RunConfig& config, std::ostream& err) {
  std::shared_ptr<const Scene> scene;
  try {
    XmlReadOptions load;
    load.max_load_seconds = config.load_seconds;
    const AddressSpaceCap cap(static_cast<uint64_t>(config.load_memory_mib) << 20);
    scene = std::make_shared<const Scene>(LoadScene(config.scene, load));
  } catch (const LoadError& e) {
    err << "reach: cannot load the scene: " << e.what() << '\n';
    return nullptr;
  } catch (const std::exception& e) {
    err << "reach: cannot load the scene " << config.scene << ": " << e.what() << '\n';
    return nullptr;
  }
  for (const std::string& warning : scene->warnings) err << "reach: warning: " << warning << '\n';
  return scene;
}

// Where a run writes: out/<name>/ unless --out says.
struct RunPaths {
  std::string name;  // the scene's, safe as a file name
  fs::path dir;
};

bool MakeOutputDirectory(const RunConfig& config, const Scene& scene, RunPaths* paths, std::ostream& err) {
  paths->name = SafeName(scene.desc.name.empty() ? fs::path(config.scene).stem().string() : scene.desc.name);
  paths->dir = config.out_dir.empty() ? fs::path("out") / paths->name : fs::path(config.out_dir);
  for (const fs::path& dir : {paths->dir, paths->dir / "frames"}) {
    if (dir != paths->dir && config.frame_every <= 0) continue;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
      err << "reach: cannot create the output directory " << dir.string() << ": " << ec.message() << '\n';
      return false;
    }
  }
  return true;
}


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

// The scene's <output> names, besides the output directory's files: their
// directories now, so that a bad name fails before the run.
bool PrepareNamedOutputs(const RunConfig& config, const Scene& scene, std::ostream& err) {
  const OutputDesc& named = scene.output;
  for (const auto& [format, path] : named.files) {
    const FileFormat* f = FindFileFormat(format);  // the loader took only known ones
    if (f != nullptr && f->check != nullptr) {
      try {
        f->check(path);
      } catch (const std::invalid_argument& e) {
        err << "reach: <output " << format << "=\"" << path << "\">: " << e.what() << '\n';
        return false;
      }
    }
    if (!MakeParentDirectory(path, format.c_str(), err)) return false;
  }
  if (config.frame_every <= 0 || named.frames.empty()) return true;
  try {
    // The pattern was checked when the scene loaded (FramePath throws otherwise).
    return MakeParentDirectory(FramePath(named.frames, 0), "frames", err, named.frames);
  } catch (const std::exception& e) {
    err << "reach: <output frames>: " << e.what() << '\n';
    return false;
  }
}

RendererOptions RenderOptionsFor(const RunConfig& config, const Scene& scene) {
  RendererOptions ro;
  ro.width = config.width > 0 ? config.width : scene.output.width;
  ro.height = config.height > 0 ? config.height : scene.output.height;
  ro.samples = config.samples;
  ro.shadow_map_size = config.shadow_map;
  ParseRenderDevice(config.device, &ro.device);
  return ro;
}

void AddVideoSinks(const Scene& scene, const RunPaths& paths, const RenderSink* render, SceneRecorder* recorder,
                   std::ostream& err) {
  if (FindExecutable("ffmpeg").empty()) {
    err << "reach: ffmpeg is not installed (apt-get install ffmpeg): no video, frames and contact sheet only\n";
    return;
  }
  VideoOptions mp4;
  mp4.fps = scene.output.fps;
  recorder->Add(MakeVideoSink(render, (paths.dir / (paths.name + ".mp4")).string(), mp4, &err));
  VideoOptions gif;
  gif.fps = scene.output.fps;
  gif.format = VideoFormat::kGif;
  gif.gif_width = std::min(render->options().width, 480);
  gif.gif_fps = std::min(scene.output.fps, 15.0);
  recorder->Add(MakeVideoSink(render, (paths.dir / (paths.name + ".gif")).string(), gif, &err));
}

// The sinks of a run, in the order they see each frame and are finished.
// Returns how many write into the output directory (the rest write the
// scene's <output> names). A new output is one line here.
// Where the physics bodies went (BodyReport), watched after every step; its
// summary is made on the last frame.
class BodySink : public RecordingSink {
 public:
  void Begin(const Scene&, int frames) override { frames_ = frames; }
  void Frame(const RecordedFrame& frame) override {
    if (frame.index == 0) {
      report_.emplace(*frame.run);
    } else {
      report_->Observe(*frame.run);
    }
    if (frame.index == frames_ - 1) summary_ = report_->Summary(*frame.run);
  }
  std::vector<std::string> Finish(const SceneRecording&) override { return {}; }
  const std::string& summary() const { return summary_; }

 private:
  int frames_ = 0;
  std::optional<BodyReport> report_;
  std::string summary_;
};

size_t AddSinks(const RunConfig& config, const Scene& scene, const RunPaths& paths, const RenderSink* render,
                SceneRecorder* recorder, std::ostream& err) {
  const std::string base = (paths.dir / paths.name).string();
  if (config.video) AddVideoSinks(scene, paths, render, recorder, err);
  if (config.sheet > 0) recorder->Add(MakeSheetSink(render, base + "_sheet.png", config.sheet));
  if (config.progress) recorder->Add(MakeProgressSink());
  const SinkInputs inputs{ExportedSkins(scene), ExportedProps(scene)};
  for (const FileFormat* f : FileFormats()) recorder->Add(f->make({base + f->extension, ""}, inputs));
  recorder->Add(MakePngSink(render, (paths.dir / "frames").string(), paths.name, config.frame_every));
  const size_t own = recorder->sink_count();
  const OutputDesc& named = scene.output;
  for (const FileFormat* f : FileFormats()) {
    const auto it = named.files.find(f->name);
    if (it != named.files.end()) recorder->Add(f->make({it->second, f->name}, inputs));
  }
  if (!named.frames.empty()) recorder->Add(MakeNamedFramesSink(render, named.frames, config.frame_every));
  return own;
}

std::string RunSummary(const Scene& scene, const RunPaths& paths, const SceneRecorder& recorder,
                       const SceneRecording& rec, const RenderSink& render, const BodySink& bodies, size_t own,
                       double wall) {
  const int steps = recorder.frame_count() - 1;
  const double dt = recorder.frame_time();
  const int frames = recorder.frame_count();
  const size_t count = scene.characters.size();
  std::ostringstream s;
  s << "scene " << paths.name << " (" << scene.file << "): " << count
    << (count == 1 ? " character, " : " characters, ") << scene.tasks.size() << " tasks, "
    << Fixed(steps * dt, 2) << " s\n";
  s << Summary(scene, rec.report, rec.events, steps, steps * dt);
  s << bodies.summary();
  const RenderInfo& info = render.info();
  const RendererOptions& ro = render.options();
  s << "render: " << frames << " frames at " << ro.width << 'x' << ro.height << " in "
    << Fixed(render.seconds(), 2) << " s: " << Fixed(frames / std::max(render.seconds(), 1e-9), 1)
    << " fps (" << info.renderer << ", " << info.samples << "x MSAA, shadow map "
    << info.shadow_map_size << ", " << render.last_stats().triangles
    << " triangles; the contact overlay's queries took " << Fixed(render.query_seconds(), 2) << " s of it)\n";
  s << "render CPU: " << Fixed(1e3 * render.cpu_seconds() / frames, 1)
    << " ms per frame over all threads (wall time depends on the machine's load)\n";
  s << "whole run: " << Fixed(wall, 2) << " s, " << Fixed(frames / std::max(wall, 1e-9), 1)
    << " fps with IK, video encoding and PNG frames\n";
  s << "wrote " << paths.dir.string() << "/:";
  for (size_t i = 0; i < own; ++i)
    for (const std::string& w : recorder.written(i)) s << ' ' << w;
  s << '\n';
  if (recorder.sink_count() > own) {
    s << "wrote the scene's <output> names:";
    for (size_t i = own; i < recorder.sink_count(); ++i)
      for (const std::string& w : recorder.written(i)) s << ' ' << w;
    s << '\n';
  }
  return s.str();
}

// Every file the run will write can be written (CheckWritable), so that a
// bad name (too long for the file system, a read-only place) fails before
// the scene plays. Directories exist by now.
bool CheckOutputs(const RunConfig& config, const Scene& scene, const fs::path& out_dir,
                  const std::string& name, int frames, std::ostream& err) {
  const int count = static_cast<int>(scene.characters.size());
  std::vector<std::pair<std::string, std::string>> files;  // what, path
  auto own = [&](const std::string& file) { files.emplace_back("", (out_dir / file).string()); };
  if (config.video && !FindExecutable("ffmpeg").empty()) {
    own(name + ".mp4");
    own(name + ".gif");
  }
  own("summary.txt");
  if (config.sheet > 0) own(name + "_sheet.png");
  if (config.frame_every > 0) {
    char file[64];
    std::snprintf(file, sizeof file, "_%04d.png", frames - 1);  // the longest frame number
    files.emplace_back("", (out_dir / "frames" / (name + file)).string());
  }
  const OutputDesc& named = scene.output;
  if (!named.frames.empty() && config.frame_every > 0) files.emplace_back("frames", FramePath(named.frames, frames - 1));
  // Each format's file in the output directory and at its <output> name,
  // one per character where it writes one each, with what it puts beside.
  for (const FileFormat* f : FileFormats()) {
    const auto it = named.files.find(f->name);
    const size_t per = f->per_character ? scene.characters.size() : 1;
    for (size_t c = 0; c < per; ++c) {
      auto path = [&](const std::string& p) {
        return f->per_character ? CharacterPath(p, scene.characters[c].name, count) : p;
      };
      own(path(name + f->extension));
      if (it == named.files.end()) continue;
      const std::string mine = path(it->second);
      files.emplace_back(f->name, mine);
      if (f->beside != nullptr)
        for (const std::string& b : f->beside(mine)) files.emplace_back(f->name, b);
    }
  }
  for (const auto& [what, path] : files) {
    const std::string problem = CheckWritable(path);
    if (problem.empty()) continue;
    err << "reach: " << (what.empty() ? std::string() : "<output " + what + ">: ") << problem
        << " (checked before the run)\n";
    return false;
  }
  return true;
}

}  // namespace

std::string ResourcePath(std::string_view relative) {
  return (fs::path(ResourcesDir()) / fs::path(relative)).lexically_normal().string();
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
    } else if (name == "--load-seconds") {
      if (!r.Value(&v)) break;
      if (!ParseFinite(v, &config->load_seconds) || config->load_seconds < 0) {
        r.Fail("option --load-seconds: '" + std::string(v) + "' is not a time >= 0 in seconds");
        break;
      }
    } else if (name == "--load-memory") {
      if (!r.Value(&v)) break;
      if (!ParseIntIn(v, 0, 1 << 30, &config->load_memory_mib)) {
        r.Fail("option --load-memory: '" + std::string(v) + "' is not a size >= 0 in MiB");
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
  const std::shared_ptr<const Scene> scene = LoadRunScene(config, err);
  if (!scene) return kExitFailure;
  RunPaths paths;
  if (!MakeOutputDirectory(config, *scene, &paths, err)) return kExitFailure;
  if (!PrepareNamedOutputs(config, *scene, err)) return kExitFailure;
  RecorderOptions options;
  options.end_time = config.end_time;
  options.max_frames = config.max_frames;
  std::unique_ptr<SceneRecorder> made;
  try {
    made = std::make_unique<SceneRecorder>(scene, options);  // the run's length checked (CountRunSteps)
  } catch (const std::invalid_argument& e) {
    err << "reach: " << e.what() << '\n';
    return kExitFailure;
  }
  SceneRecorder& recorder = *made;
  if (!CheckOutputs(config, *scene, paths.dir, paths.name, recorder.frame_count(), err)) return kExitFailure;
  auto render_sink = std::make_unique<RenderSink>(RenderOptionsFor(config, *scene));
  const RenderSink* render = render_sink.get();
  recorder.Add(std::move(render_sink));
  auto body_sink = std::make_unique<BodySink>();
  const BodySink* bodies = body_sink.get();
  recorder.Add(std::move(body_sink));
  const size_t own = AddSinks(config, *scene, paths, render, &recorder, err);
  const Clock::time_point start = Clock::now();
  SceneRecording rec;
  try {
    rec = recorder.Run();
  } catch (const std::exception& e) {
    err << "reach: " << e.what() << '\n';
    return kExitFailure;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const std::string summary = RunSummary(*scene, paths, recorder, rec, *render, *bodies, own, wall);
  out << summary;
  std::ofstream file(paths.dir / "summary.txt");
  file << summary;
  if (!file || !out.flush()) {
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
  return RunWithDefault("run", ResourcePath("scenes/default.xml"),
                        "The main job: a scene played and rendered.", args, out, err);
}

int RunFigure10(std::span<const std::string_view> args, std::istream&, std::ostream& out,
                std::ostream& err) {
  return RunWithDefault("figure10", ResourcePath("scenes/figure10.xml"),
                        "The paper's Figure 10: three body behaviors (normal, tired, head and left\n"
                        "arm) side by side reaching the same targets.",
                        args, out, err);
}

int RunFigure11(std::span<const std::string_view> args, std::istream&, std::ostream& out,
                std::ostream& err) {
  return RunWithDefault("figure11", ResourcePath("scenes/figure11.xml"),
                        "The paper's Figure 11: the right hand from behind the back to the front,\n"
                        "close to the body; the swivel search avoids self-collision.",
                        args, out, err);
}

int RunTwoArms(std::span<const std::string_view> args, std::istream&, std::ostream& out,
               std::ostream& err) {
  return RunWithDefault("two-arms", ResourcePath("scenes/two_arms.xml"),
                        "Two-arm reaching: both hands at once, their behaviors merged by the\n"
                        "handedness weight, around a table.",
                        args, out, err);
}

}  // namespace reach::cli
