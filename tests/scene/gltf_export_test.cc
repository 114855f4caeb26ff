#include "reach/scene/export.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "reach/engine/default_character.h"
#include "reach/scene/asset_import.h"
#include "support/temp_path.h"

namespace reach {
namespace {

using testing::TempPath;

namespace fs = std::filesystem;

// The built-in character over `frames` frames: a uniformly random rotation
// on every joint, a moving root and a moving inner joint (translations that
// are not the rest offsets).
Motion RandomMotion(uint64_t seed, int frames,
                    std::shared_ptr<const Skeleton> skeleton = MakeDefaultSkeleton()) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> u(-1, 1);
  Motion m;
  m.skeleton = std::move(skeleton);
  m.frame_time = 1.0 / 24;
  const Skeleton& s = *m.skeleton;
  for (int f = 0; f < frames; ++f) {
    std::vector<Transform> local(static_cast<size_t>(s.joint_count()));
    for (int j = 0; j < s.joint_count(); ++j) {
      Transform& t = local[static_cast<size_t>(j)];
      t.translation = s.rest_local(j).translation;
      Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
      t.rotation = q.normalized();
      if (s.parent(j) < 0) t.translation += Eigen::Vector3d(u(rng), 1 + u(rng), u(rng));
      if (j == s.joint_count() / 2) t.translation += 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
    m.frames.push_back(std::move(local));
  }
  return m;
}

// Exports, re-imports through ImportCharacter and compares the skeleton and
// every joint's local transform in every frame (glTF stores floats).
void ExpectGltfRoundTrip(const Motion& motion, const std::string& path) {
  SaveGltf(motion, path);
  const ImportedCharacter back = ImportCharacter(path);
  const Skeleton& s = *motion.skeleton;
  ASSERT_EQ(back.skeleton->joint_count(), s.joint_count());
  ASSERT_EQ(back.frames.size(), motion.frames.size());
  if (motion.frames.size() > 1) {  // one key has no step
    EXPECT_NEAR(back.frame_time, motion.frame_time, 1e-6);
  }
  for (int j = 0; j < s.joint_count(); ++j) {
    const int k = back.skeleton->Find(s.name(j));
    ASSERT_GE(k, 0) << s.name(j);
    const int parent = s.parent(j);
    EXPECT_EQ(back.skeleton->parent(k), parent < 0 ? -1 : back.skeleton->Find(s.name(parent))) << s.name(j);
    const Transform& rest = s.rest_local(j);
    EXPECT_LE((rest.translation - back.skeleton->rest_local(k).translation).norm(), 1e-5) << s.name(j);
    EXPECT_LE(rest.rotation.angularDistance(back.skeleton->rest_local(k).rotation), 1e-5) << s.name(j);
    for (size_t f = 0; f < motion.frames.size(); ++f) {
      const Transform& a = motion.frames[f][static_cast<size_t>(j)];
      const Transform& b = back.frames[f][static_cast<size_t>(k)];
      ASSERT_LE((a.translation - b.translation).norm(), 1e-5) << s.name(j) << " frame " << f;
      ASSERT_LE(a.rotation.angularDistance(b.rotation), 1e-5) << s.name(j) << " frame " << f;
    }
  }
}

TEST(SaveGltf, RandomPosesOfTheDefaultCharacterReimportAsGlb) {
  const uint64_t seed = 20261213;
  SCOPED_TRACE("seed " + std::to_string(seed));
  const std::string path = TempPath("reach_gltf_roundtrip.glb");
  ExpectGltfRoundTrip(RandomMotion(seed, 40), path);
  fs::remove(path);
}

TEST(SaveGltf, RandomPosesOfTheDefaultCharacterReimportAsGltfWithItsBuffer) {
  const uint64_t seed = 7;
  SCOPED_TRACE("seed " + std::to_string(seed));
  const std::string path = TempPath("reach_gltf_roundtrip.gltf");
  const std::string bin = TempPath("reach_gltf_roundtrip.bin");
  fs::remove(bin);
  ExpectGltfRoundTrip(RandomMotion(seed, 25), path);
  EXPECT_TRUE(fs::exists(bin));
  std::ifstream in(path);
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"version\":\"2.0\""), std::string::npos);
  EXPECT_NE(json.find("\"path\":\"rotation\""), std::string::npos);
  fs::remove(path);
  fs::remove(bin);
}

// BCN's joints, its root included, have rest rotations: every node the
// animation targets is still written as translation and rotation, never as
// a matrix (glTF 2.0: an animated node must not have one).
TEST(SaveGltf, RandomPosesOfBcnEpilepticReimportAndNoAnimatedNodeHasAMatrix) {
  const ImportedCharacter bcn = ImportCharacter(std::string(REACH_ASSIMP_MODELS_DIR) + "/X/BCN_Epileptic.X");
  ASSERT_GT(bcn.skeleton->rest_local(0).rotation.angularDistance(Eigen::Quaterniond::Identity()), 0.1);
  const uint64_t seed = 11;
  SCOPED_TRACE("seed " + std::to_string(seed));
  const std::string path = TempPath("reach_gltf_bcn.gltf");
  ExpectGltfRoundTrip(RandomMotion(seed, 10, bcn.skeleton), path);
  std::ifstream in(path);
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(json.find("\"matrix\""), std::string::npos);
  fs::remove(path);
  fs::remove(TempPath("reach_gltf_bcn.bin"));
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The JSON chunk of a .glb.
std::string GlbJson(const std::string& path) {
  const std::string bytes = ReadText(path);
  EXPECT_GE(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  uint32_t length = 0;
  for (int k = 0; k < 4; ++k) length |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[12 + k])) << (8 * k);
  EXPECT_EQ(bytes.substr(16, 4), "JSON");
  return bytes.substr(20, length);
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// BCN's three skinned meshes go out and come back through assimp with the
// same vertices, normals, uvs, triangles, influences and bind transforms.
TEST(SaveGltf, BcnEpilepticsSkinnedMeshesReimportTheSame) {
  const ImportedCharacter bcn = ImportCharacter(std::string(REACH_ASSIMP_MODELS_DIR) + "/X/BCN_Epileptic.X");
  ASSERT_EQ(bcn.meshes.size(), 3u);
  const std::string path = TempPath("reach_gltf_bcn_skin.glb");
  const uint64_t seed = 12;
  SCOPED_TRACE("seed " + std::to_string(seed));
  SaveGltf(RandomMotion(seed, 4, bcn.skeleton), path, bcn.meshes);
  const ImportedCharacter back = ImportCharacter(path);
  const std::string json = GlbJson(path);
  fs::remove(path);
  EXPECT_EQ(json.find("extensions"), std::string::npos);
  EXPECT_EQ(Count(json, "\"inverseBindMatrices\""), 1u);  // the three agree on their binds
  ASSERT_EQ(back.skeleton->joint_count(), bcn.skeleton->joint_count());
  ASSERT_EQ(back.meshes.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const SkinnedMesh& a = bcn.meshes[i];
    const SkinnedMesh* b = nullptr;
    for (const SkinnedMesh& m : back.meshes)
      if (m.name == a.name) b = &m;
    ASSERT_NE(b, nullptr) << a.name;
    SCOPED_TRACE(a.name);
    ASSERT_EQ(b->vertices.size(), a.vertices.size());
    ASSERT_EQ(b->indices, a.indices);
    ASSERT_EQ(b->uvs.size(), a.uvs.size());
    for (size_t v = 0; v < a.vertices.size(); ++v) {
      ASSERT_LT((a.vertices[v] - b->vertices[v]).norm(), 1e-6) << v;
      ASSERT_LT((a.normals[v] - b->normals[v]).norm(), 1e-6) << v;
      ASSERT_LT((a.uvs[v] - b->uvs[v]).norm(), 1e-6) << v;
      // The same weight per joint (assimp may list them in another order).
      std::map<std::string, double> wa, wb;
      for (int k = 0; k < 4; ++k) {
        if (a.influences[v].bones[k] >= 0 && a.influences[v].weights[k] > 0)
          wa[bcn.skeleton->name(a.influences[v].bones[k])] += a.influences[v].weights[k];
        if (b->influences[v].bones[k] >= 0 && b->influences[v].weights[k] > 0)
          wb[back.skeleton->name(b->influences[v].bones[k])] += b->influences[v].weights[k];
      }
      ASSERT_EQ(wa.size(), wb.size()) << v;
      for (const auto& [joint, w] : wa) ASSERT_NEAR(wb[joint], w, 1e-6) << v << " " << joint;
    }
    // The binds come back through float inverse bind matrices, inverted by
    // the reader.
    for (int j = 0; j < bcn.skeleton->joint_count(); ++j) {
      const int k = back.skeleton->Find(bcn.skeleton->name(j));
      ASSERT_GE(k, 0);
      EXPECT_LT((a.bind_model[static_cast<size_t>(j)].translation - b->bind_model[static_cast<size_t>(k)].translation).norm(), 1e-5);
      EXPECT_LT(a.bind_model[static_cast<size_t>(j)].rotation.angularDistance(b->bind_model[static_cast<size_t>(k)].rotation), 1e-5);
    }
    EXPECT_FALSE(b->material.has_value() && b->material->base_color.head<3>().isOnes()) << "a base colour";
  }
}

// A mesh that binds a joint it uses differently from the others gets a skin
// of its own; its material's colour and PNG texture go with it.
TEST(SaveGltf, MeshesThatDisagreeOnABindGetSkinsOfTheirOwnAndTexturesAreEmbedded) {
  ImportedCharacter bcn = ImportCharacter(std::string(REACH_ASSIMP_MODELS_DIR) + "/X/BCN_Epileptic.X");
  // A copy of the head, on the same joints as the head.
  bcn.meshes.push_back(bcn.meshes[0]);
  SkinnedMesh& moved = bcn.meshes.back();
  moved.name = "moved";
  // Bound 10 cm up everywhere: the same mesh, another bind pose.
  for (Eigen::Vector3d& v : moved.vertices) v.y() += 0.1;
  for (Transform& t : moved.bind_model) t.translation.y() += 0.1;
  MeshMaterial material;
  material.name = "painted";
  material.base_color = Eigen::Vector4d(0.2, 0.4, 0.6, 1);
  material.texture = std::string(REACH_ASSIMP_MODELS_DIR) + "/X/test.png";
  ASSERT_TRUE(fs::exists(material.texture));
  moved.material = material;
  const std::string path = TempPath("reach_gltf_two_skins.glb");
  SaveGltf(RandomMotion(3, 2, bcn.skeleton), path, bcn.meshes);
  const std::string json = GlbJson(path);
  const std::string bytes = ReadText(path);
  const ImportedCharacter back = ImportCharacter(path);
  fs::remove(path);
  EXPECT_EQ(Count(json, "\"inverseBindMatrices\""), 2u);
  EXPECT_NE(json.find("\"mimeType\":\"image/png\""), std::string::npos);
  EXPECT_NE(json.find("\"baseColorTexture\""), std::string::npos);
  ASSERT_EQ(back.meshes.size(), 4u);
  bool found = false;
  for (const SkinnedMesh& m : back.meshes) {
    if (m.name != moved.name) continue;
    found = true;
    ASSERT_TRUE(m.material.has_value());
    EXPECT_EQ(m.material->name, "painted");
    EXPECT_LT((m.material->base_color - material.base_color).norm(), 1e-6);
    for (size_t v = 0; v < m.vertices.size(); ++v) ASSERT_LT((m.vertices[v] - moved.vertices[v]).norm(), 1e-6);
  }
  EXPECT_TRUE(found);
  // The PNG's bytes are in the file as they are.
  EXPECT_NE(bytes.find(ReadText(material.texture)), std::string::npos);
}

// A skeleton without meshes still gets a skin (importers build the armature
// from skins) and no mesh, material or extension.
TEST(SaveGltf, ASkeletonWithoutMeshesHasASkinAndNothingElse) {
  const std::string path = TempPath("reach_gltf_bare.glb");
  SaveGltf(RandomMotion(4, 3), path);
  const std::string json = GlbJson(path);
  fs::remove(path);
  EXPECT_EQ(Count(json, "\"skins\""), 1u);
  EXPECT_EQ(json.find("\"meshes\""), std::string::npos);
  EXPECT_EQ(json.find("\"materials\""), std::string::npos);
  EXPECT_EQ(json.find("extension"), std::string::npos);
  // One time accessor for every channel.
  EXPECT_EQ(Count(json, "\"input\":" + std::to_string(1)), Count(json, "\"input\""));
}

TEST(SaveGltf, RejectsMeshesThatDoNotFitTheSkeleton) {
  const ImportedCharacter bcn = ImportCharacter(std::string(REACH_ASSIMP_MODELS_DIR) + "/X/BCN_Epileptic.X");
  const Motion motion = RandomMotion(5, 2, bcn.skeleton);
  const std::string path = TempPath("reach_gltf_bad_mesh.glb");
  auto expect_rejected = [&](const char* why, auto&& spoil) {
    std::vector<SkinnedMesh> meshes = bcn.meshes;
    spoil(meshes[0]);
    EXPECT_THROW(SaveGltf(motion, path, meshes), std::invalid_argument) << why;
    EXPECT_FALSE(fs::exists(path)) << why;
  };
  expect_rejected("index out of range", [](SkinnedMesh& m) { m.indices[4] = static_cast<int>(m.vertices.size()); });
  expect_rejected("negative index", [](SkinnedMesh& m) { m.indices[0] = -1; });
  expect_rejected("partial triangle", [](SkinnedMesh& m) { m.indices.pop_back(); });
  expect_rejected("normals missing", [](SkinnedMesh& m) { m.normals.pop_back(); });
  expect_rejected("uvs missing", [](SkinnedMesh& m) { m.uvs.resize(3); });
  expect_rejected("a bone past the skeleton", [](SkinnedMesh& m) { m.influences[2].bones[0] = 999; });
  expect_rejected("no weight", [](SkinnedMesh& m) { for (double& w : m.influences[2].weights) w = 0; });
  expect_rejected("NaN weight", [](SkinnedMesh& m) { m.influences[2].weights[0] = std::nan(""); });
  expect_rejected("NaN vertex", [](SkinnedMesh& m) { m.vertices[1].x() = std::nan(""); });
  expect_rejected("binds short", [](SkinnedMesh& m) { m.bind_model.pop_back(); });
  expect_rejected("no triangles", [](SkinnedMesh& m) { m.indices.clear(); });
}

GltfProp Box(const std::string& name) {
  GltfProp p;
  p.name = name;
  for (int k = 0; k < 8; ++k) p.vertices.emplace_back(k & 1 ? 1 : -1, k & 2 ? 1.5 : 0.5, k & 4 ? 1 : -1);
  p.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5};
  p.base_color = Eigen::Vector4d(0.2, 0.3, 0.4, 1);
  return p;
}

// Props (the scene's obstacles) go beside the character: a mesh each on a
// root node without a skin, with their base colour; read back by assimp at
// their world positions.
TEST(SaveGltf, PropsAreStaticMeshesBesideTheSkeleton) {
  const std::string path = TempPath("reach_gltf_props.glb");
  const std::vector<GltfProp> props = {Box("table"), Box("shelf")};
  SaveGltf(RandomMotion(8, 2), path, {}, props);
  const std::string json = GlbJson(path);
  EXPECT_EQ(Count(json, "\"skin\":"), 0u);  // no mesh of the bare skeleton is skinned
  EXPECT_NE(json.find("\"name\":\"table\""), std::string::npos);
  EXPECT_NE(json.find("\"baseColorFactor\":[0.2,0.3,0.4,1]"), std::string::npos);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  fs::remove(path);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 2u);
  for (unsigned m = 0; m < 2; ++m) {
    ASSERT_EQ(scene->mMeshes[m]->mNumVertices, 8u);
    for (unsigned v = 0; v < 8; ++v) {
      const aiVector3D& a = scene->mMeshes[m]->mVertices[v];
      EXPECT_LT((Eigen::Vector3d(a.x, a.y, a.z) - props[m].vertices[v]).norm(), 1e-6);
    }
  }
}

// A moving prop (a physics body) is a mesh in its own frame on a node that
// the animation moves: assimp reads its node's channel with the pose of
// every frame.
TEST(SaveGltf, AMovingPropIsAnimatedOnItsNode) {
  const std::string path = TempPath("reach_gltf_moving_prop.glb");
  const Motion motion = RandomMotion(9, 5);
  GltfProp crate = Box("crate");
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (size_t k = 0; k < motion.frames.size(); ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    crate.poses.push_back(pose);
  }
  SaveGltf(motion, path, {}, std::vector<GltfProp>{Box("table"), crate});
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  fs::remove(path);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumAnimations, 1u);
  const aiAnimation& a = *scene->mAnimations[0];
  const aiNodeAnim* channel = nullptr;
  for (unsigned c = 0; c < a.mNumChannels; ++c) {
    EXPECT_STRNE(a.mChannels[c]->mNodeName.C_Str(), "table");  // a static prop does not move
    if (std::string(a.mChannels[c]->mNodeName.C_Str()) == "crate") channel = a.mChannels[c];
  }
  ASSERT_NE(channel, nullptr);
  ASSERT_EQ(channel->mNumPositionKeys, crate.poses.size());
  ASSERT_EQ(channel->mNumRotationKeys, crate.poses.size());
  for (size_t k = 0; k < crate.poses.size(); ++k) {
    const aiVector3D& t = channel->mPositionKeys[k].mValue;
    EXPECT_LT((Eigen::Vector3d(t.x, t.y, t.z) - crate.poses[k].translation()).norm(), 1e-6) << k;
    const aiQuaternion& q = channel->mRotationKeys[k].mValue;
    const Eigen::Quaterniond back(q.w, q.x, q.y, q.z), want(crate.poses[k].linear());
    EXPECT_LT(back.angularDistance(want), 1e-6) << k;
  }
}

TEST(SaveGltf, RejectsPropsThatDoNotHold) {
  const Motion m = RandomMotion(8, 2);
  const std::string path = TempPath("reach_gltf_bad_prop.glb");
  GltfProp bad = Box("b");
  bad.indices.push_back(99);
  bad.indices.push_back(0);
  bad.indices.push_back(1);
  EXPECT_THROW(SaveGltf(m, path, {}, std::vector<GltfProp>{bad}), std::invalid_argument);
  bad = Box("b");
  bad.normals.resize(3, Eigen::Vector3d::UnitY());
  EXPECT_THROW(SaveGltf(m, path, {}, std::vector<GltfProp>{bad}), std::invalid_argument);
  bad = Box("b");
  bad.vertices[2].y() = std::nan("");
  EXPECT_THROW(SaveGltf(m, path, {}, std::vector<GltfProp>{bad}), std::invalid_argument);
  // A moving prop has one finite pose per frame.
  bad = Box("b");
  bad.poses.resize(m.frames.size() + 1, Eigen::Isometry3d::Identity());
  EXPECT_THROW(SaveGltf(m, path, {}, std::vector<GltfProp>{bad}), std::invalid_argument);
  bad.poses.resize(m.frames.size());
  bad.poses[1].translation().x() = std::nan("");
  EXPECT_THROW(SaveGltf(m, path, {}, std::vector<GltfProp>{bad}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

TEST(SaveGltf, OneFrameIsAnAnimationOfOneKey) {
  const std::string path = TempPath("reach_gltf_one_frame.glb");
  ExpectGltfRoundTrip(RandomMotion(3, 1), path);
  fs::remove(path);
}

// A rotation is its direction: one whose norm overflows (finite components,
// one of -3.2e163) is written as its unit rotation, not a zero quaternion.
TEST(SaveGltf, ARotationWhoseNormOverflowsIsWrittenAsItsUnitRotation) {
  const std::string path = TempPath("reach_gltf_huge_rotation.glb");
  Motion m = RandomMotion(5, 2);
  const Eigen::Quaterniond unit = Eigen::Quaterniond(-1, 0.25, 0, 0.5).normalized();
  m.frames[1][3].rotation = Eigen::Quaterniond(unit.coeffs() * 3.2e163);
  ASSERT_FALSE(std::isfinite(m.frames[1][3].rotation.norm()));
  SaveGltf(m, path);
  const ImportedCharacter back = ImportCharacter(path);
  const int k = back.skeleton->Find(m.skeleton->name(3));
  ASSERT_GE(k, 0);
  EXPECT_LE(unit.angularDistance(back.frames[1][static_cast<size_t>(k)].rotation), 1e-5);
  fs::remove(path);
}

TEST(SaveGltf, RejectsAMotionWithoutFrames) {
  Motion m = RandomMotion(1, 2);
  m.frames.clear();
  EXPECT_THROW(SaveGltf(m, TempPath("reach_gltf_bad.glb")), std::invalid_argument);
  EXPECT_THROW(SaveGltf(Motion{}, TempPath("reach_gltf_bad.glb")), std::invalid_argument);
  EXPECT_FALSE(fs::exists(TempPath("reach_gltf_bad.glb")));
}

TEST(SaveGltf, RejectsFramesOfTheWrongSize) {
  Motion m = RandomMotion(1, 3);
  m.frames[1].pop_back();
  EXPECT_THROW(SaveGltf(m, TempPath("reach_gltf_bad.glb")), std::invalid_argument);
  m = RandomMotion(1, 3);
  m.frames[2].push_back(Transform{});
  EXPECT_THROW(SaveGltf(m, TempPath("reach_gltf_bad.glb")), std::invalid_argument);
  EXPECT_FALSE(fs::exists(TempPath("reach_gltf_bad.glb")));
}

TEST(SaveGltf, RejectsNonFiniteValuesAndABadFrameTime) {
  Motion m = RandomMotion(1, 3);
  m.frames[1][4].translation.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SaveGltf(m, TempPath("reach_gltf_bad.glb")), std::invalid_argument);
  m = RandomMotion(1, 3);
  m.frames[0][2].rotation = Eigen::Quaterniond(0, 0, 0, 0);
  EXPECT_THROW(SaveGltf(m, TempPath("reach_gltf_bad.glb")), std::invalid_argument);
  m = RandomMotion(1, 3);
  m.frame_time = 0;
  EXPECT_THROW(SaveGltf(m, TempPath("reach_gltf_bad.glb")), std::invalid_argument);
}

// A rest pose past a float's range: the nodes cannot hold it, and assimp's
// writer would fail on it with a runtime_error and an empty file: it is
// refused first (corpus/exporters/crash-rest-pose-beyond-float).
TEST(SaveGltf, RejectsARestPoseThatIsNotFiniteAsAFloat) {
  const std::string path = TempPath("reach_gltf_bad_rest.glb");
  fs::remove(path);
  std::vector<JointDef> joints(2);
  joints[0].name = "root";
  joints[0].rest.translation = {1.36e248, 0, 0};
  joints[1].name = "hip";
  joints[1].parent = 0;
  Motion m;
  m.skeleton = std::make_shared<const Skeleton>(joints);
  m.frames.assign(2, std::vector<Transform>(2));
  try {
    SaveGltf(m, path);
    FAIL() << "written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'root' has a rest transform that is not finite as a float"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(SaveGltf, RejectsAnExtensionOtherThanGltfOrGlb) {
  const Motion m = RandomMotion(1, 2);
  for (const char* name :
       {"reach_gltf_bad.fbx", "reach_gltf_bad.bvh", "reach_gltf_bad", "reach_gltf_bad.glb.txt"}) {
    EXPECT_THROW(SaveGltf(m, TempPath(name)), std::invalid_argument) << name;
    EXPECT_FALSE(fs::exists(TempPath(name))) << name;
  }
}

TEST(SaveGltf, UnwritablePathIsARuntimeError) {
  const Motion m = RandomMotion(1, 2);
  // A directory that does not exist, and a name that is a directory.
  const std::string missing = TempPath("reach_gltf_no_such_dir/motion.glb");
  fs::remove_all(TempPath("reach_gltf_no_such_dir"));
  EXPECT_THROW(SaveGltf(m, missing), std::runtime_error);
  const std::string dir = TempPath("reach_gltf_dir.gltf");
  fs::create_directories(dir);
  EXPECT_THROW(SaveGltf(m, dir), std::runtime_error);
  fs::remove_all(dir);
  fs::remove(TempPath("reach_gltf_dir.bin"));
}

TEST(SaveGltf, TheGlbExtensionIsCaseInsensitive) {
  const std::string path = TempPath("reach_gltf_upper.GLB");
  ExpectGltfRoundTrip(RandomMotion(5, 3), path);
  fs::remove(path);
}

// The JSON form's buffer is "<stem>.bin" whatever the extension's case.
TEST(SaveGltf, TheGltfExtensionIsCaseInsensitiveAndNamesItsBufferByTheStem) {
  for (const char* name : {"reach_gltf_upper.GLTF", "reach_gltf_mixed.glTF"}) {
    const std::string path = TempPath(name);
    const std::string bin = (fs::path(path).replace_extension(".bin")).string();
    fs::remove(bin);
    ExpectGltfRoundTrip(RandomMotion(2, 3), path);
    EXPECT_TRUE(fs::exists(bin)) << bin;
    fs::remove(path);
    fs::remove(bin);
  }
  EXPECT_NO_THROW(CheckGltfPath("a.gltf_x/walk.gltf"));
  EXPECT_NO_THROW(CheckGltfPath("walk.GLB"));
}

// A translation past FLT_MAX would be stored as inf.
TEST(SaveGltf, RejectsValuesBeyondTheFloatRange) {
  Motion m = RandomMotion(1, 3);
  m.frames[2][0].translation.y() = 1e39;
  EXPECT_THROW(SaveGltf(m, TempPath("reach_gltf_bad.glb")), std::invalid_argument);
  EXPECT_FALSE(fs::exists(TempPath("reach_gltf_bad.glb")));
}

}  // namespace
}  // namespace reach
