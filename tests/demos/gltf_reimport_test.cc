// The .glb that `reach run` writes for each shipped scene, read back by
// assimp as a third-party reader would (its nodes, animation keys, meshes
// and bones, no post-processing): every joint's world position on every
// frame within 1e-6 m of the run's pose, and the skinned vertices on
// sampled frames within 1e-5 m of where the renderer's skinning puts them.
#ifdef REACH_WITH_RENDER

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include "reach/render/mesh.h"
#include "reach/scene/recorder.h"
#include "reach/scene/scene.h"
#include "scene_view.h"

namespace reach::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kSkinEvery = 10;  // frames between skinned-vertex checks

// What the run did, frame by frame: joints in world space, and on every
// kSkinEvery-th frame the renderer's skinning of what the view draws.
class Probe : public RecordingSink {
 public:
  explicit Probe(std::vector<std::vector<SkinnedMesh>> skins) : skins_(std::move(skins)) {}

  void Frame(const RecordedFrame& frame) override {
    const Scene& scene = frame.run->scene();
    joints.emplace_back();
    skinned.emplace_back();
    for (size_t c = 0; c < scene.characters.size(); ++c) {
      const CharacterComponent* cc = frame.run->world().Get<CharacterComponent>(frame.run->entity(static_cast<int>(c)));
      std::vector<Eigen::Vector3d> world;
      for (const Transform& t : cc->pose.model) world.push_back(cc->model_to_world * t.translation);
      joints.back().push_back(std::move(world));
      skinned.back().emplace_back();
      if (frame.index % kSkinEvery != 0) continue;
      for (const SkinnedMesh& m : skins_[c]) {
        SkinnedMeshData data;
        data.mesh.positions = m.vertices;
        data.influences = m.influences;
        data.bind_model = m.bind_model;
        std::vector<Eigen::Vector3d> v;
        SkinPositions(data, cc->pose.model, cc->model_to_world.ToIsometry(), &v);
        skinned.back().back().push_back(std::move(v));
      }
    }
  }
  std::vector<std::string> Finish(const SceneRecording&) override { return {}; }

  std::vector<std::vector<std::vector<Eigen::Vector3d>>> joints;                // [frame][character][joint]
  std::vector<std::vector<std::vector<std::vector<Eigen::Vector3d>>>> skinned;  // [frame][character][mesh][vertex]

 private:
  std::vector<std::vector<SkinnedMesh>> skins_;
};

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

Eigen::Vector3d ToEigen(const aiVector3D& v) { return {v.x, v.y, v.z}; }

// The file's node transforms at key k of its first animation, in world space.
class Reader {
 public:
  explicit Reader(const std::string& path) {
    scene_ = importer_.ReadFile(path, 0);
    if (scene_ == nullptr) return;
    Collect(scene_->mRootNode);
    if (scene_->mNumAnimations > 0) {
      const aiAnimation* a = scene_->mAnimations[0];
      for (unsigned c = 0; c < a->mNumChannels; ++c) channels_[a->mChannels[c]->mNodeName.C_Str()] = a->mChannels[c];
    }
  }
  const aiScene* scene() const { return scene_; }
  const aiNode* node(const std::string& name) const {
    const auto it = nodes_.find(name);
    return it == nodes_.end() ? nullptr : it->second;
  }
  int keys() const {
    int n = 0;
    for (const auto& [name, ch] : channels_) n = std::max(n, static_cast<int>(ch->mNumRotationKeys));
    return n;
  }

  Eigen::Matrix4d World(const aiNode* n, int key) const {
    Eigen::Matrix4d m = Local(n, key);
    for (const aiNode* p = n->mParent; p != nullptr; p = p->mParent) m = Local(p, key) * m;
    return m;
  }

 private:
  void Collect(const aiNode* n) {
    nodes_[n->mName.C_Str()] = n;
    for (unsigned i = 0; i < n->mNumChildren; ++i) Collect(n->mChildren[i]);
  }

  Eigen::Matrix4d Local(const aiNode* n, int key) const {
    const auto it = channels_.find(n->mName.C_Str());
    if (it == channels_.end()) return ToEigen(n->mTransformation);
    aiVector3D scale, position;
    aiQuaternion rotation;
    n->mTransformation.Decompose(scale, rotation, position);
    const aiNodeAnim* ch = it->second;
    if (ch->mNumPositionKeys > 0) position = ch->mPositionKeys[std::min<unsigned>(key, ch->mNumPositionKeys - 1)].mValue;
    if (ch->mNumRotationKeys > 0) rotation = ch->mRotationKeys[std::min<unsigned>(key, ch->mNumRotationKeys - 1)].mValue;
    return ToEigen(aiMatrix4x4(scale, rotation, position));
  }

  Assimp::Importer importer_;
  const aiScene* scene_ = nullptr;
  std::map<std::string, const aiNode*> nodes_;
  std::map<std::string, const aiNodeAnim*> channels_;
};

struct Worst {
  double joint = 0, vertex = 0;
  int vertices = 0;
};

// Character c's file against the probe.
Worst CompareFile(const std::string& path, const Skeleton& skeleton, const std::vector<SkinnedMesh>& skins,
                  const Probe& probe, size_t c) {
  Worst worst;
  const Reader file(path);
  EXPECT_NE(file.scene(), nullptr) << path;
  if (file.scene() == nullptr) return worst;
  const int frames = static_cast<int>(probe.joints.size());
  EXPECT_EQ(file.keys(), frames) << path;
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const aiNode* n = file.node(skeleton.name(j));
      EXPECT_NE(n, nullptr) << skeleton.name(j);
      if (n == nullptr) return worst;
      const Eigen::Vector3d at = file.World(n, f).topRightCorner<3, 1>();
      worst.joint = std::max(worst.joint, (at - probe.joints[static_cast<size_t>(f)][c][static_cast<size_t>(j)]).norm());
    }
    if (f % kSkinEvery != 0) continue;
    const aiScene* s = file.scene();
    unsigned skinned = 0;
    for (unsigned m = 0; m < s->mNumMeshes; ++m) {
      const aiMesh* mesh = s->mMeshes[m];
      if (mesh->mNumBones == 0) continue;  // a prop: the scene's obstacles
      ++skinned;
      size_t k = 0;  // the exported mesh of that name
      while (k < skins.size() && skins[k].name != mesh->mName.C_Str()) ++k;
      EXPECT_LT(k, skins.size()) << mesh->mName.C_Str();
      if (k == skins.size()) continue;
      const std::vector<Eigen::Vector3d>& expected = probe.skinned[static_cast<size_t>(f)][c][k];
      EXPECT_EQ(mesh->mNumVertices, expected.size());
      std::vector<Eigen::Vector3d> v(mesh->mNumVertices, Eigen::Vector3d::Zero());
      for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        const aiBone* bone = mesh->mBones[b];
        const Eigen::Matrix4d skin = file.World(file.node(bone->mName.C_Str()), f) * ToEigen(bone->mOffsetMatrix);
        for (unsigned w = 0; w < bone->mNumWeights; ++w) {
          const aiVertexWeight& vw = bone->mWeights[w];
          v[vw.mVertexId] += vw.mWeight * (skin * ToEigen(mesh->mVertices[vw.mVertexId]).homogeneous()).head<3>();
        }
      }
      for (size_t i = 0; i < v.size() && i < expected.size(); ++i)
        worst.vertex = std::max(worst.vertex, (v[i] - expected[i]).norm());
      worst.vertices += static_cast<int>(v.size());
    }
    EXPECT_EQ(skinned, skins.size());
  }
  return worst;
}

void ExpectGlbMatchesTheRun(const std::string& scene_file) {
  SCOPED_TRACE(scene_file);
  auto scene = std::make_shared<const Scene>(LoadScene(scene_file));
  const fs::path dir = fs::temp_directory_path() / ("reach_glb_" + fs::path(scene_file).stem().string());
  fs::create_directories(dir);
  const std::vector<std::vector<SkinnedMesh>> skins = ExportedSkins(*scene);
  SceneRecorder recorder(scene);
  auto probe = std::make_unique<Probe>(skins);
  const Probe* seen = probe.get();
  recorder.Add(std::move(probe));
  const std::string path = (dir / "run.glb").string();
  recorder.Add(MakeGltfSink({path, ""}, skins, ExportedProps(*scene)));
  const SceneRecording rec = recorder.Run();
  for (size_t c = 0; c < scene->characters.size(); ++c) {
    const std::string file = CharacterPath(path, rec.names[c], static_cast<int>(rec.names.size()));
    const Worst w = CompareFile(file, scene->characters[c].setup.character->skeleton(), skins[c], *seen, c);
    std::printf("%s %s: %zu frames, joints within %.3g m, %d skinned vertices within %.3g m\n",
                fs::path(scene_file).filename().c_str(), rec.names[c].c_str(), seen->joints.size(), w.joint,
                w.vertices, w.vertex);
    EXPECT_LE(w.joint, 1e-6) << rec.names[c];
    EXPECT_GT(w.vertices, 0) << rec.names[c];
    EXPECT_LE(w.vertex, 1e-5) << rec.names[c];
  }
  fs::remove_all(dir);
}

const std::string kSource = REACH_SOURCE_DIR;

TEST(GlbReimport, DefaultSceneMatchesTheRunInAssimp) { ExpectGlbMatchesTheRun(kSource + "/resources/scenes/default.xml"); }
TEST(GlbReimport, Figure10MatchesTheRunInAssimp) { ExpectGlbMatchesTheRun(kSource + "/resources/scenes/figure10.xml"); }
TEST(GlbReimport, Figure11MatchesTheRunInAssimp) { ExpectGlbMatchesTheRun(kSource + "/resources/scenes/figure11.xml"); }
TEST(GlbReimport, TwoArmsMatchesTheRunInAssimp) { ExpectGlbMatchesTheRun(kSource + "/resources/scenes/two_arms.xml"); }

}  // namespace
}  // namespace reach::cli

#endif  // REACH_WITH_RENDER
