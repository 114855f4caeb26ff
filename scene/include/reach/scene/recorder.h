// The one loop that plays a scene and records it. Frame 0 is p_init, then
// one frame per step of 1 / output.fps; each frame is recorded (every
// character's local pose, its roots carrying the placement, and the report
// of each tick) and handed to the sinks in the order they were added; when
// the run ends each sink gets the whole recording. A new output format is a
// sink: one file, and one line where the caller adds it.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reach/engine/thread_pool.h"
#include "reach/scene/asset_import.h"
#include "reach/scene/export.h"
#include "reach/scene/scene.h"

namespace reach {

struct SceneRecording {
  std::vector<Motion> motions;      // by character: frame 0 is p_init, then one per tick
  std::vector<FrameReport> report;  // by tick, then character
  std::vector<std::string> names;   // the characters'
  std::vector<HandEvent> events;    // the grasps, places and releases (SceneRun::events)
};

// One frame of the run, as a sink sees it.
struct RecordedFrame {
  int index = 0;     // 0: p_init
  double time = 0;   // s
  SceneRun* run = nullptr;                     // the live run (drawing syncs its collision world)
  const SceneRecording* recording = nullptr;  // so far, this frame included
};

class RecordingSink {
 public:
  virtual ~RecordingSink() = default;
  // Before frame 0, with the number of frames the run will have: check
  // names, make directories, open files. Throws std::runtime_error (or
  // std::invalid_argument) saying why, naming the output; then nothing runs.
  virtual void Begin(const Scene& scene, int frames);
  virtual void Frame(const RecordedFrame& frame);
  // After the last frame: write, and say what was written (file names for
  // the summary). Throws std::runtime_error naming the output.
  virtual std::vector<std::string> Finish(const SceneRecording& recording) = 0;
};

struct RecorderOptions {
  double end_time = -1;  // s; < 0: the scene's end_time; else the smaller of the two
  int max_frames = 0;    // > 0: at most this many frames, frame 0 included
  ThreadPool* pool = nullptr;
};

class SceneRecorder {
 public:
  explicit SceneRecorder(std::shared_ptr<const Scene> scene, const RecorderOptions& options = {});

  void Add(std::unique_ptr<RecordingSink> sink);
  size_t sink_count() const { return sinks_.size(); }

  int frame_count() const { return steps_ + 1; }
  double frame_time() const { return dt_; }
  const Scene& scene() const { return *scene_; }

  // Begins every sink, plays and records the run, finishes every sink and
  // returns the recording. What a sink throws stops the run and is thrown on.
  SceneRecording Run();
  // What sink i's Finish said (sinks in the order they were added).
  const std::vector<std::string>& written(size_t sink) const { return written_[sink]; }

 private:
  void Record(SceneRun& run, int index, SceneRecording* rec);

  std::shared_ptr<const Scene> scene_;
  RecorderOptions options_;
  double dt_ = 0;
  int steps_ = 0;
  std::vector<std::unique_ptr<RecordingSink>> sinks_;
  std::vector<std::vector<std::string>> written_;
};

// Where a file sink writes. `path` names one file; with several characters
// the BVH and glTF sinks write CharacterPath(path, name, count) each.
struct SinkTarget {
  std::string path;
  // The scene's <output> attribute the path came from ("csv", "bvh",
  // "gltf"), for messages ("<output bvh="...">: ..."); its directory is then
  // made by Begin, and Finish reports the path as given. Empty: a file of
  // the caller's output directory, which exists; Finish reports file names.
  std::string attribute;
};

// What an export format's sink is made from besides its target: the meshes
// and props of the glTF format (the others take none).
struct SinkInputs {
  std::vector<std::vector<SkinnedMesh>> meshes;  // MakeGltfSink's
  std::vector<GltfProp> props;
};

// An export format of a run: the scene's <output> attribute that names its
// file, the extension of the file it writes into an output directory, and
// its sink. A new format is one file (its sink, defining its FileFormat)
// and one line in scene/src/file_formats.def.
struct FileFormat {
  const char* name;       // the <output> attribute: "csv", "bvh", "gltf"
  const char* extension;  // of the output directory's file: ".csv", ".bvh", ".glb"
  bool per_character;     // several characters: a file each (CharacterPath)
  std::unique_ptr<RecordingSink> (*make)(const SinkTarget& target, const SinkInputs& inputs);
  // Throws std::invalid_argument for a path the format does not write (its
  // extension), before the run; null: any path.
  void (*check)(const std::string& path);
  // The files that writing `path` puts beside it (a .gltf's .bin); null: none.
  std::vector<std::string> (*beside)(const std::string& path);
};
// Every format, in the order a run records them.
std::span<const FileFormat* const> FileFormats();
const FileFormat* FindFileFormat(std::string_view name);  // null: none

// The report as CSV (WriteReportCsv).
std::unique_ptr<RecordingSink> MakeCsvSink(const SinkTarget& target);
// Each character's motion as BVH (WriteBvh).
std::unique_ptr<RecordingSink> MakeBvhSink(const SinkTarget& target);
// Each character's motion as glTF 2.0 (SaveGltf) with `meshes[c]` skinned to
// character c (characters past the end of `meshes` get the scene's meshes,
// SceneCharacter::meshes) and `props` beside it in every file. The
// extension is checked by Begin.
std::unique_ptr<RecordingSink> MakeGltfSink(const SinkTarget& target,
                                            std::vector<std::vector<SkinnedMesh>> meshes = {},
                                            std::vector<GltfProp> props = {});

// Runs the scene from 0 to end_time and records it (SceneRecorder without
// sinks). Throws std::invalid_argument with CountRunSteps's error for a run
// past the limits (a scene LoadScene built is within them); so does the
// SceneRecorder's constructor.
SceneRecording RunScene(std::shared_ptr<const Scene> scene, ThreadPool* pool = nullptr);

}  // namespace reach
