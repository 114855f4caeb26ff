// `reach run [scene.xml]`: plays a scene, renders it headless (reach::render)
// and writes out/<scene>/: the video (MP4 and GIF through ffmpeg when it is
// installed), the per-frame report CSV, the motion as BVH, PNG frames and a
// contact sheet; prints a summary table (targets reached, failures by
// reason, IK time per tick, render frame rate). The figure demos
// (`reach figure10`, `reach figure11`, `reach two-arms`) are the same
// command on their own scenes.
//
// Exit codes: 0 done; 1 the scene cannot be loaded or run, or an output
// cannot be written (the message says which and why); 2 a bad option.
#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace reach::cli {

struct RunConfig {
  std::string scene;          // path; empty: the command's default scene
  std::string out_dir;        // empty: out/<scene name>
  int width = 0, height = 0;  // 0: the scene's <output> size
  int frame_every = 10;       // PNG of every Nth frame; 0: none
  bool video = true;
  double end_time = -1;       // s; < 0: the scene's end
  int max_frames = 0;         // 0: no limit
  int sheet = 12;             // contact sheet thumbnails; 0: none
  int samples = 4;            // MSAA
  int shadow_map = 1024;      // shadow map size, px; 0: no shadows (2048: ~8 ms/frame more)
  std::string device = "auto";
  // While the scene loads: its wall time, s (XmlReadOptions::max_load_seconds),
  // and the address space the load may add, MiB; 0: no limit.
  double load_seconds = 40;
  int load_memory_mib = 3072;
  bool progress = true;
  bool help = false;
};

// Parses the arguments after the command name. False with *error naming
// the option and what was wrong.
bool ParseRunArgs(std::span<const std::string_view> args, RunConfig* config, std::string* error);

// The help text of `command` ("run", "figure10", ...) whose default scene
// is `default_scene`.
std::string RunUsage(std::string_view command, std::string_view default_scene,
                     std::string_view what);

// Runs a parsed configuration (scene already chosen).
int RunScene(const RunConfig& config, std::ostream& out, std::ostream& err);

// The commands.
int RunRun(std::span<const std::string_view> args, std::istream& in, std::ostream& out,
           std::ostream& err);
int RunFigure10(std::span<const std::string_view> args, std::istream& in, std::ostream& out,
                std::ostream& err);
int RunFigure11(std::span<const std::string_view> args, std::istream& in, std::ostream& out,
                std::ostream& err);
int RunTwoArms(std::span<const std::string_view> args, std::istream& in, std::ostream& out,
               std::ostream& err);

// A file of the shipped resources (ResourcesDir(), reach/scene/resources.h).
std::string ResourcePath(std::string_view relative);

}  // namespace reach::cli
