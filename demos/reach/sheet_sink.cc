// A contact sheet of the run, and the progress bar (frame_sinks.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "frame_sinks.h"
#include "reach/render/progress.h"

namespace reach::cli {
namespace {

class SheetSink : public RecordingSink {
 public:
  SheetSink(const RenderSink* render, std::string path, int thumbnails)
      : render_(render), path_(std::move(path)), thumbnails_(thumbnails) {}

  void Begin(const Scene&, int frames) override {
    const std::vector<int> picks = ContactSheetFrames(frames, thumbnails_);
    slot_.assign(static_cast<size_t>(frames), -1);
    for (size_t i = 0; i < picks.size(); ++i) slot_[static_cast<size_t>(picks[i])] = static_cast<int>(i);
    const int width = render_->options().width, height = render_->options().height;
    ContactSheetOptions options;
    options.columns = std::min<int>(4, static_cast<int>(picks.size()));
    options.thumb_width = std::min(320, width);
    sheet_.emplace(static_cast<int>(picks.size()), width, height, options);
  }

  void Frame(const RecordedFrame& frame) override {
    const int slot = slot_[static_cast<size_t>(frame.index)];
    if (slot < 0) return;
    char label[32];
    std::snprintf(label, sizeof label, "%.2f s", frame.time);
    sheet_->Set(slot, render_->image(), label);
  }

  std::vector<std::string> Finish(const SceneRecording&) override {
    WritePng(sheet_->image(), path_);
    return {std::filesystem::path(path_).filename().string()};
  }

 private:
  const RenderSink* render_;
  std::string path_;
  int thumbnails_;
  std::vector<int> slot_;  // per frame: its thumbnail, or -1
  std::optional<ContactSheet> sheet_;
};

class ProgressSink : public RecordingSink {
 public:
  void Begin(const Scene&, int frames) override { bar_.emplace(frames, stderr, ProgressOptions{}); }
  void Frame(const RecordedFrame& frame) override { bar_->Update(frame.index + 1); }
  std::vector<std::string> Finish(const SceneRecording&) override {
    bar_->Finish();
    return {};
  }

 private:
  std::optional<ProgressBar> bar_;
};

}  // namespace

std::unique_ptr<RecordingSink> MakeSheetSink(const RenderSink* render, const std::string& path, int thumbnails) {
  return std::make_unique<SheetSink>(render, path, thumbnails);
}

std::unique_ptr<RecordingSink> MakeProgressSink() { return std::make_unique<ProgressSink>(); }

}  // namespace reach::cli
