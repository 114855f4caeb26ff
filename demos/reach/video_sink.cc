// The run as MP4 or GIF through ffmpeg (frame_sinks.h).
#include <filesystem>

#include "frame_sinks.h"

namespace reach::cli {
namespace {

class VideoSink : public RecordingSink {
 public:
  VideoSink(const RenderSink* render, std::string path, const VideoOptions& options, std::ostream* err)
      : render_(render), path_(std::move(path)), options_(options), err_(err) {}

  void Begin(const Scene&, int) override {
    try {
      writer_ = std::make_unique<VideoWriter>(path_, render_->options().width, render_->options().height, options_);
    } catch (const std::exception& e) {
      *err_ << "reach: no video " << std::filesystem::path(path_).filename().string() << ": " << e.what() << '\n';
    }
  }

  void Frame(const RecordedFrame&) override {
    if (writer_ && !writer_->Write(render_->image())) {
      *err_ << "reach: " << path_ << ": " << writer_->error() << " (the video stops here)\n";
      writer_.reset();
    }
  }

  std::vector<std::string> Finish(const SceneRecording&) override {
    if (!writer_) return {};
    if (!writer_->Close()) {
      *err_ << "reach: " << path_ << ": ffmpeg failed: " << writer_->error() << '\n';
      return {};
    }
    return {std::filesystem::path(path_).filename().string()};
  }

 private:
  const RenderSink* render_;
  std::string path_;
  VideoOptions options_;
  std::ostream* err_;
  std::unique_ptr<VideoWriter> writer_;
};

}  // namespace

std::unique_ptr<RecordingSink> MakeVideoSink(const RenderSink* render, const std::string& path,
                                             const VideoOptions& options, std::ostream* err) {
  return std::make_unique<VideoSink>(render, path, options, err);
}

}  // namespace reach::cli
