// Each character's motion and skin as glTF 2.0.
#include <cctype>
#include <filesystem>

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
    for (GltfProp& p : props_) {
      if (p.body < 0) continue;
      if (static_cast<size_t>(p.body) >= scene.bodies.size())
        throw std::invalid_argument("glTF export: prop '" + p.name + "' names body " + std::to_string(p.body) +
                                    " of " + std::to_string(scene.bodies.size()));
      p.poses.clear();
      p.poses.reserve(static_cast<size_t>(frames));
    }
  }

  // A body prop's pose now (where the scene starts it without physics).
  void Frame(const RecordedFrame& frame) override {
    for (GltfProp& p : props_) {
      if (p.body < 0) continue;
      BodyState state;
      const PhysicsWorld* physics = frame.run->physics();
      const bool known = physics != nullptr && physics->GetState(frame.run->body(p.body), &state) == PhysicsStatus::kOk;
      p.poses.push_back(known ? state.pose_ws : scene_->bodies[static_cast<size_t>(p.body)].desc.pose_ws);
    }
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

extern const FileFormat kGltfFormat = {
    "gltf", ".glb", true,
    [](const SinkTarget& target, const SinkInputs& inputs) {
      return MakeGltfSink(target, inputs.meshes, inputs.props);
    },
    CheckGltfPath,
    [](const std::string& path) {
      // A .gltf's buffer goes beside it, named by its stem.
      std::vector<std::string> files;
      std::filesystem::path p(path);
      std::string ext = p.extension().string();
      for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (ext == ".gltf") files.push_back(p.replace_extension(".bin").string());
      return files;
    }};

}  // namespace reach
