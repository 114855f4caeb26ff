// The sinks of `reach run` that need reach::render (recorder.h): one renders
// each frame, the others take its image: the videos, the PNG frames, the
// contact sheet, the progress bar. The renderer's sink goes first.
#pragma once

#include <chrono>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "reach/render/image.h"
#include "reach/render/renderer.h"
#include "reach/render/video.h"
#include "reach/scene/recorder.h"
#include "scene_view.h"

namespace reach::cli {

// Renders every frame of the run with a SceneView, and keeps the times.
class RenderSink : public RecordingSink {
 public:
  explicit RenderSink(const RendererOptions& options) : options_(options) {}

  // Starts the renderer and uploads the scene; throws std::runtime_error
  // "cannot start the renderer: ...".
  void Begin(const Scene& scene, int frames) override;
  // Throws std::runtime_error "rendering frame N failed: ...".
  void Frame(const RecordedFrame& frame) override;
  std::vector<std::string> Finish(const SceneRecording&) override { return {}; }

  const Image& image() const { return image_; }
  const RendererOptions& options() const { return options_; }
  const RenderInfo& info() const { return renderer_->info(); }
  const FrameStats& last_stats() const { return stats_; }
  int frames() const { return frames_; }
  double seconds() const { return seconds_; }          // wall time in Render
  double cpu_seconds() const { return cpu_seconds_; }  // CPU time of every thread in Render
  double query_seconds() const { return query_seconds_; }  // the contact overlay's part of it

 private:
  RendererOptions options_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<SceneView> view_;
  Camera camera_;
  Image image_;
  FrameStats stats_;
  int frames_ = 0;
  double seconds_ = 0, cpu_seconds_ = 0, query_seconds_ = 0;
};

// The MP4 or GIF of the rendered frames at `path`. A video that cannot be
// started, or whose ffmpeg stops, says so on `err` and is left out; the run
// goes on.
std::unique_ptr<RecordingSink> MakeVideoSink(const RenderSink* render, const std::string& path,
                                             const VideoOptions& options, std::ostream* err);

// Every `every`-th frame as PNG: "<dir>/<name>_NNNN.png" (frame number in
// four digits). Finish reports "frames/ (N PNG)".
std::unique_ptr<RecordingSink> MakePngSink(const RenderSink* render, const std::string& dir,
                                           const std::string& name, int every);

// The same frames under the scene's <output frames> printf pattern
// (FramePath), directories made as needed. Finish reports "<pattern> (N PNG)".
std::unique_ptr<RecordingSink> MakeNamedFramesSink(const RenderSink* render, const std::string& pattern,
                                                   int every);

// A contact sheet of `thumbnails` frames spread over the run, written to `path`.
std::unique_ptr<RecordingSink> MakeSheetSink(const RenderSink* render, const std::string& path, int thumbnails);

// The progress bar on stderr.
std::unique_ptr<RecordingSink> MakeProgressSink();

}  // namespace reach::cli
