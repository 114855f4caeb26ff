// Each character's motion as BVH.
#include "file_sink.h"

namespace reach {
namespace {

class BvhSink : public sink::FileSink {
 public:
  using FileSink::FileSink;
  std::vector<std::string> Finish(const SceneRecording& rec) override {
    std::vector<std::string> written;
    const int count = static_cast<int>(rec.motions.size());
    for (int c = 0; c < count; ++c) {
      const std::string path = PathOf(rec.names[static_cast<size_t>(c)], count);
      Labelled([&] { SaveBvh(rec.motions[static_cast<size_t>(c)], path); });
      written.push_back(Shown(path));
    }
    return written;
  }
};

}  // namespace

std::unique_ptr<RecordingSink> MakeBvhSink(const SinkTarget& target) { return std::make_unique<BvhSink>(target); }

extern const FileFormat kBvhFormat = {
    "bvh", ".bvh", true, [](const SinkTarget& target, const SinkInputs&) { return MakeBvhSink(target); }, nullptr,
    nullptr};

}  // namespace reach
