// Rendered frames as PNG files (frame_sinks.h).
#include <cstdio>
#include <filesystem>

#include "frame_sinks.h"

namespace reach::cli {
namespace {

namespace fs = std::filesystem;

void MakeDirectory(const fs::path& dir, const std::string& label) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(label + "cannot create the directory " + dir.string() + ": " + ec.message());
}

// Every `every`-th frame written to the file `name_of(frame)` names.
class PngSink : public RecordingSink {
 public:
  PngSink(const RenderSink* render, int every, std::string label, std::string shown)
      : render_(render), every_(every), label_(std::move(label)), shown_(std::move(shown)) {}

  void Frame(const RecordedFrame& frame) override {
    if (every_ <= 0 || frame.index % every_ != 0) return;
    const std::string path = PathOf(frame.index);
    MakeDirectory(fs::path(path).parent_path(), label_);
    try {
      WritePng(render_->image(), path);
    } catch (const std::exception& e) {
      throw std::runtime_error(label_ + e.what());
    }
    ++written_;
  }

  std::vector<std::string> Finish(const SceneRecording&) override {
    if (written_ == 0) return {};
    return {shown_ + " (" + std::to_string(written_) + " PNG)"};
  }

 protected:
  virtual std::string PathOf(int frame) const = 0;

 private:
  const RenderSink* render_;
  int every_;
  std::string label_, shown_;
  int written_ = 0;
};

class DirectorySink : public PngSink {
 public:
  DirectorySink(const RenderSink* render, std::string dir, std::string name, int every)
      : PngSink(render, every, "", "frames/"), dir_(std::move(dir)), name_(std::move(name)) {}

 private:
  std::string PathOf(int frame) const override {
    char file[32];
    std::snprintf(file, sizeof file, "_%04d.png", frame);
    return (fs::path(dir_) / (name_ + file)).string();
  }
  std::string dir_, name_;
};

class PatternSink : public PngSink {
 public:
  PatternSink(const RenderSink* render, std::string pattern, int every)
      : PngSink(render, every, "<output frames=\"" + pattern + "\">: ", pattern), pattern_(std::move(pattern)) {}

  // The first frame's directory before the run, so that a bad name fails early.
  void Begin(const Scene&, int) override { MakeDirectory(fs::path(PathOf(0)).parent_path(), Label()); }

 private:
  std::string Label() const { return "<output frames=\"" + pattern_ + "\">: "; }
  std::string PathOf(int frame) const override { return FramePath(pattern_, frame); }
  std::string pattern_;
};

}  // namespace

std::unique_ptr<RecordingSink> MakePngSink(const RenderSink* render, const std::string& dir,
                                           const std::string& name, int every) {
  return std::make_unique<DirectorySink>(render, dir, name, every);
}

std::unique_ptr<RecordingSink> MakeNamedFramesSink(const RenderSink* render, const std::string& pattern,
                                                   int every) {
  return std::make_unique<PatternSink>(render, pattern, every);
}

}  // namespace reach::cli
