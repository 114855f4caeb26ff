// Each character's motion and skin as glTF 2.0.
#include "file_sink.h"

namespace reach {
namespace {

class GltfSink : public sink::FileSink {
 public:
  GltfSink(const SinkTarget& target, std::vector<std::vector<SkinnedMesh>> meshes, std::vector<GltfProp> props)
      : FileSink(target), meshes_(std::move(meshes)), props_(std::move(props)) {}

  void Begin(const Scene& scene, int frames) override {
    Labelled([&] { CheckGltfPath(target_.path); });
    FileSink::Begin(scene, frames);
    scene_ = &scene;
  }

  std::vector<std::string> Finish(const SceneRecording& rec) override {
    std::vector<std::string> written;
    const int count = static_cast<int>(rec.motions.size());
    for (int c = 0; c < count; ++c) {
      const size_t u = static_cast<size_t>(c);
      const std::string path = PathOf(rec.names[u], count);
      const std::vector<SkinnedMesh>& meshes = u < meshes_.size() ? meshes_[u] : scene_->characters[u].meshes;
      Labelled([&] { SaveGltf(rec.motions[u], path, meshes, props_); });
      written.push_back(Shown(path));
    }
    return written;
  }

 private:
  std::vector<std::vector<SkinnedMesh>> meshes_;
  std::vector<GltfProp> props_;
  const Scene* scene_ = nullptr;
};

}  // namespace

std::unique_ptr<RecordingSink> MakeGltfSink(const SinkTarget& target, std::vector<std::vector<SkinnedMesh>> meshes,
                                            std::vector<GltfProp> props) {
  return std::make_unique<GltfSink>(target, std::move(meshes), std::move(props));
}

}  // namespace reach
