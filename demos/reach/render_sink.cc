// Renders each recorded frame (frame_sinks.h).
#include <sys/resource.h>

#include "frame_sinks.h"

namespace reach::cli {
namespace {

using Clock = std::chrono::steady_clock;

// CPU time of every thread of the process (llvmpipe rasterises on threads
// of its own), s.
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace

void RenderSink::Begin(const Scene& scene, int) {
  try {
    renderer_ = std::make_unique<Renderer>(options_);
    view_ = std::make_unique<SceneView>(renderer_.get(), scene);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("cannot start the renderer: ") + e.what());
  }
  camera_ = SceneCamera(scene);
}

void RenderSink::Frame(const RecordedFrame& frame) {
  view_->Observe(*frame.run);
  const Clock::time_point start = Clock::now();
  const double cpu = ProcessCpuSeconds();
  try {
    stats_ = view_->Render(*frame.run, camera_, &image_);
  } catch (const RenderError& e) {
    throw std::runtime_error("rendering frame " + std::to_string(frame.index) + " failed: " + e.what());
  }
  seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
  cpu_seconds_ += ProcessCpuSeconds() - cpu;
  query_seconds_ += view_->last_query_seconds();
  ++frames_;
}

}  // namespace reach::cli
