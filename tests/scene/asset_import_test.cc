#include "reach/scene/asset_import.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <span>
#include <utility>
#include <vector>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "reach/engine/character.h"
#include "reach/engine/pose.h"
#include "reach/scene/limb_guess.h"
#include "reach/scene/load_error.h"
#include "support/temp_path.h"

namespace reach {
namespace {

const std::string kModels = REACH_ASSIMP_MODELS_DIR;
const std::string kBcn = kModels + "/X/BCN_Epileptic.X";
const std::string kCmu = kModels + "/BVH/01_01.bvh";

// CMU's length unit, (1 / 0.45) inch, in metres.
constexpr double kCmuScale = 0.0254 / 0.45;

std::string LimbNames(const Skeleton& s, const LimbJoints& l) {
  if (!l.found()) return "(none)";
  return s.name(l.base) + " " + s.name(l.mid) + " " + s.name(l.end);
}

TEST(ImportCharacter, ReadsBcnEpilepticSkeletonAndSkinnedMeshes) {
  const ImportedCharacter c = ImportCharacter(kBcn);
  const Skeleton& s = *c.skeleton;
  EXPECT_EQ(s.name(0), "B_Root_Pelvis_L");
  EXPECT_EQ(s.joint_count(), 54);  // the package's description: 54 bones
  ASSERT_EQ(c.meshes.size(), 3u);
  size_t triangles = 0;
  for (const SkinnedMesh& m : c.meshes) {
    triangles += m.indices.size() / 3;
    ASSERT_EQ(m.vertices.size(), m.influences.size());
    ASSERT_EQ(m.vertices.size(), m.normals.size());
    ASSERT_EQ(m.bind_model.size(), static_cast<size_t>(s.joint_count()));
    for (const VertexInfluences& inf : m.influences) {
      double total = 0;
      for (int k = 0; k < 4; ++k) {
        if (inf.bones[k] < 0) continue;
        ASSERT_LT(inf.bones[k], s.joint_count());
        total += inf.weights[k];
      }
      EXPECT_NEAR(total, 1.0, 1e-9);
    }
    for (const int i : m.indices) ASSERT_LT(static_cast<size_t>(i), m.vertices.size());
  }
  EXPECT_EQ(triangles, 1966u + 2036u + 1124u);
  // Skinning in the bind pose gives the bind vertices back: the bind pose is
  // the rest pose for this file.
  for (const SkinnedMesh& m : c.meshes)
    for (int j = 0; j < s.joint_count(); ++j) {
      SCOPED_TRACE(m.name + " " + s.name(j));
      EXPECT_LT((m.bind_model[j].translation - s.rest_model(j).translation).norm(), 1e-5);
      EXPECT_LT(m.bind_model[j].rotation.angularDistance(s.rest_model(j).rotation), 1e-5);
    }
  EXPECT_FALSE(c.frames.empty());  // the "Epileptisch" animation
}

TEST(ImportCharacter, GroundPutsTheLowestVertexOnTheFloor) {
  ImportOptions options;
  options.ground = true;
  const ImportedCharacter c = ImportCharacter(kBcn, options);
  double lowest = 1e9, highest = -1e9;
  for (const SkinnedMesh& m : c.meshes)
    for (const Eigen::Vector3d& v : m.vertices) {
      lowest = std::min(lowest, v.y());
      highest = std::max(highest, v.y());
    }
  EXPECT_NEAR(lowest, 0.0, 1e-12);
  EXPECT_GT(highest, 1.6);  // a standing adult
  EXPECT_LT(highest, 2.0);
}

TEST(ImportCharacter, ReadsCmuBvhSkeletonAndEveryFrame) {
  ImportOptions options;
  options.scale = kCmuScale;
  const ImportedCharacter c = ImportCharacter(kCmu, options);
  const Skeleton& s = *c.skeleton;
  EXPECT_EQ(s.name(0), "Hips");
  EXPECT_TRUE(c.meshes.empty());  // no stick-figure mesh
  EXPECT_EQ(c.frames.size(), 2752u);
  EXPECT_NEAR(c.frame_time, 0.0083333, 1e-6);
  for (const std::vector<Transform>& f : c.frames) ASSERT_EQ(f.size(), static_cast<size_t>(s.joint_count()));
  // Frame 0's root position is the file's first three numbers, scaled.
  EXPECT_NEAR(c.frames[0][0].translation.x(), 9.3722 * kCmuScale, 1e-6);
  EXPECT_NEAR(c.frames[0][0].translation.y(), 17.8693 * kCmuScale, 1e-6);
  EXPECT_NEAR(c.frames[0][0].translation.z(), -17.3198 * kCmuScale, 1e-6);
  // Leg length about 0.85 m once scaled.
  const int hip = s.Find("LeftUpLeg"), foot = s.Find("LeftFoot");
  ASSERT_GE(hip, 0);
  ASSERT_GE(foot, 0);
  const double leg = (s.rest_model(hip).translation - s.rest_model(foot).translation).norm();
  EXPECT_GT(leg, 0.75);
  EXPECT_LT(leg, 0.95);
}

TEST(ImportCharacter, ZUpTurnsTheModelUpright) {
  ImportOptions y_up, z_up;
  z_up.up = UpAxis::kZ;
  const ImportedCharacter a = ImportCharacter(kCmu, y_up);
  const ImportedCharacter b = ImportCharacter(kCmu, z_up);
  const Eigen::Matrix3d r = UpAxisRotation(UpAxis::kZ);
  for (int j = 0; j < a.skeleton->joint_count(); ++j)
    EXPECT_LT((r * a.skeleton->rest_model(j).translation - b.skeleton->rest_model(j).translation).norm(),
              1e-9);
  EXPECT_LT((r * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(ImportCharacter, MissingOrUnreadableFileIsALoadError) {
  try {
    ImportCharacter("/nonexistent/file.fbx");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/file.fbx");
    EXPECT_NE(e.message().find("assimp cannot read the file"), std::string::npos) << e.what();
  }
}

std::string ImportError(const std::string& file) {
  try {
    (void)ImportCharacter(file);
  } catch (const LoadError& e) {
    return e.message();
  }
  return "(no error)";
}

// A file without a skeleton says what assimp found and why there may be no
// joints: a format of meshes only, an importer that drops the file's
// joints (IQM: its header declares them), or a static model.
TEST(ImportCharacter, AFileWithoutASkeletonSaysWhy) {
  const std::string obj = ImportError(kModels + "/OBJ/box.obj");
  EXPECT_NE(obj.find("no skeleton: assimp found 1 mesh without bones and no animated node"), std::string::npos) << obj;
  EXPECT_NE(obj.find("a .obj file holds meshes only"), std::string::npos) << obj;
  const std::string iqm = ImportError(kModels + "/IQM/mrfixit.iqm");
  EXPECT_NE(iqm.find("its IQM header declares 75 joints and 1 animation: assimp's IQM importer reads the meshes only"),
            std::string::npos) << iqm;
  const std::string human = ImportError(kModels + "/Collada/human.zae");
  EXPECT_NE(human.find("2 meshes without bones"), std::string::npos) << human;
  EXPECT_NE(human.find("a static model; or, if the file has joints, assimp's .zae importer does not read them"),
            std::string::npos) << human;
}

std::vector<uint8_t> Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// From memory, the same as from the file: every joint, vertex and frame.
TEST(ImportCharacter, FromMemoryIsTheSameAsFromTheFile) {
  for (const auto& [file, format] : {std::pair{kBcn, "x"}, std::pair{kCmu, "bvh"},
                                     std::pair{kModels + "/FBX/huesitos.fbx", "fbx"}}) {
    SCOPED_TRACE(file);
    const ImportedCharacter a = ImportCharacter(file);
    const ImportedCharacter b = ImportCharacterFromMemory(Bytes(file), format, "in memory");
    ASSERT_EQ(a.skeleton->joint_count(), b.skeleton->joint_count());
    for (int j = 0; j < a.skeleton->joint_count(); ++j) {
      EXPECT_EQ(a.skeleton->name(j), b.skeleton->name(j));
      EXPECT_TRUE(a.skeleton->rest_local(j).translation == b.skeleton->rest_local(j).translation);
    }
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (size_t m = 0; m < a.meshes.size(); ++m) EXPECT_TRUE(a.meshes[m].vertices == b.meshes[m].vertices);
    ASSERT_EQ(a.frames.size(), b.frames.size());
    EXPECT_EQ(a.frame_time, b.frame_time);
  }
  try {
    ImportCharacterFromMemory({}, "x", "nothing");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "nothing");
    EXPECT_NE(e.message().find("no bytes to read"), std::string::npos) << e.what();
  }
  const std::string text = "not a model at all";
  try {
    ImportCharacterFromMemory(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "fbx", "junk");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "junk");
    EXPECT_NE(e.message().find("assimp cannot read the file"), std::string::npos) << e.what();
  }
}

// A GLB of `json` and the binary chunk `bin`.
std::vector<uint8_t> Glb(std::string json, const std::string& bin) {
  json.resize((json.size() + 3) / 4 * 4, ' ');
  std::vector<uint8_t> glb;
  auto u32 = [&glb](size_t v) {
    for (int i = 0; i < 4; ++i) glb.push_back(static_cast<uint8_t>(v >> (8 * i)));
  };
  glb.insert(glb.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(12 + 8 + json.size() + 8 + bin.size());
  u32(json.size());
  glb.insert(glb.end(), {'J', 'S', 'O', 'N'});
  glb.insert(glb.end(), json.begin(), json.end());
  u32(bin.size());
  glb.insert(glb.end(), {'B', 'I', 'N', 0});
  glb.insert(glb.end(), bin.begin(), bin.end());
  return glb;
}

template <typename T>
void Put(std::string* bin, std::initializer_list<T> values) {
  for (const T v : values) bin->append(reinterpret_cast<const char*>(&v), sizeof v);
}

// A binary glTF of a hip and a knee whose rotation is animated with keys at
// `times` (s), turning about x by 0, 0.1, 0.2... rad.
std::vector<uint8_t> AnimatedGlb(const std::vector<float>& times) {
  std::string blob;
  for (const float t : times) Put(&blob, {t});
  for (size_t k = 0; k < times.size(); ++k) {
    const float half = 0.05f * static_cast<float>(k);
    Put(&blob, {std::sin(half), 0.0f, 0.0f, std::cos(half)});
  }
  const size_t n = times.size(), bytes = blob.size();
  const std::string json =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
      R"("nodes":[{"name":"hip","children":[1]},{"name":"knee","translation":[0,-0.4,0]}],)"
      R"("animations":[{"samplers":[{"input":0,"output":1,"interpolation":"LINEAR"}],)"
      R"("channels":[{"sampler":0,"target":{"node":1,"path":"rotation"}}]}],)"
      R"("buffers":[{"byteLength":)" + std::to_string(bytes) + R"(}],"bufferViews":[)"
      R"({"buffer":0,"byteOffset":0,"byteLength":)" + std::to_string(4 * n) + R"(},)"
      R"({"buffer":0,"byteOffset":)" + std::to_string(4 * n) + R"(,"byteLength":)" + std::to_string(16 * n) + R"(}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(n) +
      R"(,"type":"SCALAR","min":[0],"max":[1]},{"bufferView":1,"componentType":5126,"count":)" +
      std::to_string(n) + R"(,"type":"VEC4"}]})";
  return Glb(json, blob);
}

// A triangle skinned to a hip and a knee 0.25 m above it. `skin` is the
// skin's members after its joints (",\"inverseBindMatrices\":4" names the
// file's matrices: the hip's identity, the knee's translation by -0.25 m
// in y); `matrices` is accessor 4; `buffer` the buffer's members after its
// byteLength (a uri for a .gltf).
struct SkinnedLeg {
  std::string skin = R"(,"inverseBindMatrices":4)";
  std::string matrices = R"({"bufferView":4,"componentType":5126,"count":2,"type":"MAT4"})";
  std::string buffer;
  std::string lists;  // more top-level members, after "asset"

  std::string Json() const {
    return R"({"asset":{"version":"2.0"})" + lists +
           R"(,"scene":0,"scenes":[{"nodes":[0,1]}],"nodes":[{"name":"leg","mesh":0,"skin":0},)"
           R"({"name":"hip","children":[2]},{"name":"knee","translation":[0,0.25,0]}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2},"indices":3}]}],)"
           R"("skins":[{"name":"legs","joints":[1,2])" + skin + R"(}],)"
           R"("buffers":[{"byteLength":232)" + buffer + R"(}],"bufferViews":[)"
           R"({"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":12},)"
           R"({"buffer":0,"byteOffset":48,"byteLength":48},{"buffer":0,"byteOffset":96,"byteLength":6},)"
           R"({"buffer":0,"byteOffset":104,"byteLength":128}],"accessors":[)"
           R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[0.1,0.5,0]},)"
           R"({"bufferView":1,"componentType":5121,"count":3,"type":"VEC4"},)"
           R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC4"},)"
           R"({"bufferView":3,"componentType":5123,"count":3,"type":"SCALAR"},)" +
           matrices + "]}";
  }
  // The buffer; `y0` is the first vertex's y.
  static std::string Bin(float y0 = 0) {
    std::string bin;
    Put(&bin, {0.0f, y0, 0.0f, 0.1f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f});
    Put<uint8_t>(&bin, {0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0});
    Put(&bin, {1.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f});
    Put<uint16_t>(&bin, {0, 1, 2, 0});
    for (const float y : {0.0f, -0.25f})
      Put(&bin, {1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, y, 0.0f, 1.0f});
    return bin;
  }
  std::vector<uint8_t> AsGlb(float y0 = 0) const { return Glb(Json(), Bin(y0)); }
};

bool IsIdentity(const Transform& t) {
  return t.translation.norm() < 1e-9 && t.rotation.angularDistance(Eigen::Quaterniond::Identity()) < 1e-9;
}

// glTF 2.0: a skin without inverseBindMatrices has identity matrices.
// assimp's glTF 2 reader dereferences a null pointer on one (the
// asset_import fuzzer's corpus/asset_import/crash-gltf-skin-without-inverse-
// bind-matrices-segv; this test crashes without the completion).
TEST(ImportCharacter, ASkinWithoutInverseBindMatricesIsBoundAtIdentity) {
  std::ifstream in(
      REACH_SOURCE_DIR "/tests/fuzz/corpus/asset_import/crash-gltf-skin-without-inverse-bind-matrices-segv",
      std::ios::binary);
  const std::vector<uint8_t> finding((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(finding.size(), 2u);
  // After the fuzzer's 2 option bytes; its animation keys, mutated, go back.
  try {
    ImportCharacterFromMemory(std::span(finding).subspan(2), "glb", "finding.glb");
    ADD_FAILURE() << "no error";
  } catch (const LoadError& e) {
    EXPECT_NE(e.message().find("key times must not decrease"), std::string::npos) << e.what();
  }

  const ImportedCharacter bound = ImportCharacterFromMemory(SkinnedLeg{}.AsGlb(), "glb", "leg.glb");
  ASSERT_EQ(bound.meshes.size(), 1u);
  ASSERT_EQ(bound.skeleton->joint_count(), 2);
  EXPECT_LT((bound.meshes[0].bind_model[1].translation - Eigen::Vector3d(0, 0.25, 0)).norm(), 1e-6);
  // Missing, misspelled, or not an accessor index (assimp then reads none):
  // the same mesh and weights, bound at identity.
  for (const std::string skin : {"", R"(,"inverseBindMatrhces":4)", R"(,"inverseBindMatrices":"4")",
                                 R"(,"inverseBindMatrices":-1)", R"(,"inverseBindMatrices":4.5)",
                                 R"(,"inverseBindMatrices":null,"inverseBindMatrices":4)"}) {
    SCOPED_TRACE(skin);
    SkinnedLeg leg;
    leg.skin = skin;
    const ImportedCharacter c = ImportCharacterFromMemory(leg.AsGlb(), "glb", "leg.glb");
    ASSERT_EQ(c.meshes.size(), 1u);
    const SkinnedMesh& m = c.meshes[0];
    EXPECT_EQ(m.vertices, bound.meshes[0].vertices);
    EXPECT_EQ(m.indices, bound.meshes[0].indices);
    ASSERT_EQ(m.influences.size(), bound.meshes[0].influences.size());
    for (size_t v = 0; v < m.influences.size(); ++v)
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(m.influences[v].bones[k], bound.meshes[0].influences[v].bones[k]);
        EXPECT_EQ(m.influences[v].weights[k], bound.meshes[0].influences[v].weights[k]);
      }
    ASSERT_EQ(m.bind_model.size(), 2u);
    for (const Transform& t : m.bind_model) EXPECT_TRUE(IsIdentity(t));
    // The same bytes as a .gltf beside their buffer, read from the disk.
    const std::string bin = testing::TempPath("leg.bin"), gltf = testing::TempPath("leg.gltf");
    std::ofstream(bin, std::ios::binary) << SkinnedLeg::Bin();
    leg.buffer = R"(,"uri":")" + std::filesystem::path(bin).filename().string() + "\"";
    std::ofstream(gltf, std::ios::binary) << leg.Json();
    const ImportedCharacter from_disk = ImportCharacter(gltf);
    std::filesystem::remove(bin);
    std::filesystem::remove(gltf);
    ASSERT_EQ(from_disk.meshes.size(), 1u);
    EXPECT_EQ(from_disk.meshes[0].vertices, m.vertices);
    for (const Transform& t : from_disk.meshes[0].bind_model) EXPECT_TRUE(IsIdentity(t));
  }
}

// assimp reads a skin's matrices past the end of an accessor holding fewer
// than its joints, and misreads one that is not a MAT4 of floats; a skin
// without matrices cannot be completed when the file's lists are not lists.
TEST(ImportCharacter, SkinMatricesAssimpWouldMisreadAreErrorsNamingTheSkin) {
  auto error = [](const SkinnedLeg& leg) -> std::string {
    try {
      ImportCharacterFromMemory(leg.AsGlb(), "glb", "leg.glb");
      return "";
    } catch (const LoadError& e) {
      return e.what();
    }
  };
  SkinnedLeg few;
  few.matrices = R"({"bufferView":4,"componentType":5126,"count":1,"type":"MAT4"})";
  EXPECT_EQ(error(few), "leg.glb: glTF skin 0 ('legs'): its inverseBindMatrices, accessor 4, holds 1 matrices for "
                        "the skin's 2 joints");
  SkinnedLeg scalar;
  scalar.matrices = R"({"bufferView":4,"componentType":5126,"count":32,"type":"SCALAR"})";
  EXPECT_EQ(error(scalar), "leg.glb: glTF skin 0 ('legs'): its inverseBindMatrices, accessor 4, is not a MAT4 of "
                           "floats (type 'SCALAR', componentType 5126)");
  SkinnedLeg object;  // rapidjson, as assimp, takes the first "accessors"
  object.skin = "";
  object.lists = R"(,"accessors":{})";
  EXPECT_EQ(error(object), "leg.glb: glTF skin 0 ('legs') has no inverseBindMatrices, and its identity matrices "
                           "cannot be added: the file's \"accessors\" is not a list");
}

// A vertex the file gives as NaN or infinity, or one a huge import scale
// takes past a double, is an error, never a mesh that is not finite (the
// asset_import fuzzer's corpus/asset_import/crash-gltf-vertex-nan).
TEST(ImportCharacter, AVertexThatIsNotFiniteIsAnError) {
  const std::string message =
      "vertex 0 is not finite (NaN or infinity), in the file or after its node transforms and the import scale";
  for (const float y0 : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    SCOPED_TRACE(y0);
    const std::vector<uint8_t> glb = SkinnedLeg{}.AsGlb(y0);
    try {
      ImportCharacterFromMemory(glb, "glb", "leg.glb");
      ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
      EXPECT_EQ(std::string(e.what()), "leg.glb: mesh 'meshes[0]': " + message);
    }
    try {
      ImportStaticMeshFromMemory(glb, "glb", "leg.glb");
      ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
      EXPECT_EQ(std::string(e.what()), "leg.glb: " + message);
    }
  }
  EXPECT_NO_THROW(ImportStaticMeshFromMemory(SkinnedLeg{}.AsGlb(3e38f), "glb", "leg.glb"));
  ImportOptions huge;
  huge.scale = 1e6;
  EXPECT_NO_THROW(ImportStaticMeshFromMemory(SkinnedLeg{}.AsGlb(3e38f), "glb", "leg.glb", huge));
}

// assimp's GLB reader allocates what the header's chunks declare before it
// reads them: a flipped bit in the JSON chunk's length asked for 2 GiB (the
// asset_import fuzzer's corpus/asset_import/oom-glb-json-chunk-length). The
// lengths are held against the file's size first.
TEST(ImportCharacter, GlbChunksLongerThanTheFileAreErrors) {
  const std::vector<uint8_t> glb = SkinnedLeg{}.AsGlb();
  auto error = [](std::vector<uint8_t> bytes, size_t at, uint32_t value) -> std::string {
    for (size_t k = 0; k < 4; ++k) bytes[at + k] = static_cast<uint8_t>(value >> (8 * k));
    try {
      ImportCharacterFromMemory(bytes, "glb", "leg.glb");
      return "";
    } catch (const LoadError& e) {
      return e.what();
    }
  };
  EXPECT_EQ(error(glb, 0, 0x46546c67), "");  // "glTF", as it is
  const uint32_t json = glb[12] | glb[13] << 8 | glb[14] << 16 | static_cast<uint32_t>(glb[15]) << 24;
  EXPECT_EQ(error(glb, 12, json | 0x80000000u),
            "leg.glb: GLB: its JSON chunk declares " + std::to_string(json | 0x80000000u) + " bytes, more than the " +
                std::to_string(glb.size() - 20) + " bytes the file has for it");
  EXPECT_EQ(error(glb, 20 + json, 0xfffffff0u),
            "leg.glb: GLB: its BIN chunk declares 4294967280 bytes, more than the 232 bytes the file has for it");
  std::vector<uint8_t> v1 = glb;  // a GLB 1 header: version, length, scene length, scene format
  for (const auto& [at, value] : {std::pair<size_t, uint32_t>{4, 1}, {8, 0xfffffff0u}, {16, 0}})
    for (size_t k = 0; k < 4; ++k) v1[at + k] = static_cast<uint8_t>(value >> (8 * k));
  EXPECT_EQ(error(v1, 8, 0xfffffff0u),
            "leg.glb: GLB 1: its header's length 4294967280 is not between the end of its scene (" +
                std::to_string(20 + (json + 3) / 4 * 4) + ") and the file's " + std::to_string(glb.size()) +
                " bytes");
}

// Two of assimp's readers claim .glb and .gltf; when neither takes the
// bytes, assimp tries all its readers, and its OpenGEX parser read past the
// fuzzer's 30 bytes (corpus/asset_import/crash-glb-read-as-opengex). Such
// a file is refused as the extension's readers refuse it.
TEST(ImportCharacter, AGltfThatNoGltfReaderTakesIsAnError) {
  const std::string opengex = "gl{\"md&versionvindexarrayevNs2";
  for (const char* format : {"glb", "gltf"}) {
    SCOPED_TRACE(format);
    try {
      ImportCharacterFromMemory(std::span(reinterpret_cast<const uint8_t*>(opengex.data()), opengex.size()), format,
                                "x");
      ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.message(), std::string("assimp cannot read the file: its readers of .") + format +
                                 " files (glTF Importer, glTF2 Importer) do not take it");
    }
  }
  // A GLB and a .gltf from the disk the readers take; a glTF whose buffer
  // is not in memory is taken, and refused by the glTF 2 reader.
  EXPECT_NO_THROW(ImportCharacterFromMemory(SkinnedLeg{}.AsGlb(), "glb", "leg.glb"));
  EXPECT_NO_THROW(ImportCharacter(kModels + "/glTF2/simple_skin/simple_skin.gltf"));
  const std::string json = SkinnedLeg{}.Json();
  try {
    ImportStaticMeshFromMemory(std::span(reinterpret_cast<const uint8_t*>(json.data()), json.size()), "gltf",
                               "leg.gltf");
    ADD_FAILURE() << "no error";
  } catch (const LoadError& e) {
    EXPECT_NE(e.message().find("GLTF: buffer with non-zero length missing the \"uri\" attribute"),
              std::string::npos)
        << e.what();
  }
}

TEST(ImportCharacter, AnimationKeysMustNotGoBackInTime) {
  const ImportedCharacter ok = ImportCharacterFromMemory(AnimatedGlb({0, 0.5f, 1}), "glb", "ok.glb");
  ASSERT_EQ(ok.frames.size(), 3u);
  EXPECT_NEAR(ok.frame_time, 0.5, 1e-6);
  // Keys going back by a second, and by a subnormal float (-6.3e-44 s).
  for (const float back : {-1.0f, -6.3e-44f}) {
    try {
      const ImportedCharacter c = ImportCharacterFromMemory(AnimatedGlb({0, back}), "glb", "back.glb");
      ADD_FAILURE() << "no error for " << back << " s; frame time " << c.frame_time << " s";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.file(), "back.glb");
      EXPECT_NE(e.message().find("animation channel 'knee': rotation key 1 at"), std::string::npos) << e.what();
      EXPECT_NE(e.message().find("comes before key 0 at 0 s: key times must not decrease"), std::string::npos)
          << e.what();
    }
  }
}

TEST(ImportStaticMesh, FromMemoryIsTheSameAsFromTheFile) {
  const std::string room = REACH_SOURCE_DIR "/resources/meshes/environment.obj";
  for (const auto& [file, format] : {std::pair{room, "obj"}, std::pair{kModels + "/STL/Spider_binary.stl", "stl"},
                                     std::pair{kModels + "/PLY/cube.ply", "ply"}}) {
    SCOPED_TRACE(file);
    ImportOptions o;
    o.scale = 0.5;
    o.up = UpAxis::kZ;
    const StaticMesh a = ImportStaticMesh(file, o);
    const StaticMesh b = ImportStaticMeshFromMemory(Bytes(file), format, "in memory", o);
    EXPECT_TRUE(a.vertices == b.vertices);
    EXPECT_TRUE(a.indices == b.indices);
  }
  // An OBJ's errors name the memory's name and the line.
  const std::string obj = "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
  try {
    ImportStaticMeshFromMemory(std::span(reinterpret_cast<const uint8_t*>(obj.data()), obj.size()), "obj", "mem.obj");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "mem.obj");
    EXPECT_EQ(e.line(), 3);
  }
}

// Why a joint transform is refused is told: NaN in a file's offsets, and
// an import scale out of range, are not "a singular or mirroring
// transform".
TEST(ImportCharacter, NonFiniteOffsetsAndBadScalesSaySo) {
  const std::string bvh =
      "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
      "Yrotation\n\tJOINT Spine\n\t{\n\t\tOFFSET nan 10 0\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
      "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 4 0\n\t\t}\n\t}\n}\nMOTION\nFrames: 1\nFrame Time: 0.0333333\n"
      "0 30 0 0 0 0 0 0 0\n";
  const std::span bytes(reinterpret_cast<const uint8_t*>(bvh.data()), bvh.size());
  try {
    ImportCharacterFromMemory(bytes, "bvh", "nan.bvh");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_NE(e.message().find("joint 'Spine' has a transform with a value that is not finite (NaN or infinity)"),
              std::string::npos)
        << e.what();
  }
  ImportOptions tiny;
  tiny.scale = 1e-300;
  try {
    ImportCharacter(kBcn, tiny);
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_NE(e.message().find("the import scale 1e-300 is not in [1e-06, 1000000]"), std::string::npos) << e.what();
  }
}

// The LoadError of the one-triangle Collada file `text` read as
// "tri.dae", or "" when it reads (to its triangle).
std::string TriangleDaeError(const std::string& text) {
  const std::span bytes(reinterpret_cast<const uint8_t*>(text.data()), text.size());
  try {
    const StaticMesh mesh = ImportStaticMeshFromMemory(bytes, "dae", "tri.dae");
    EXPECT_EQ(mesh.indices.size(), 3u);
    return "";
  } catch (const LoadError& e) {
    return e.what();
  }
}

// assimp's Collada reader dereferences a null pointer when an accessor
// reads an array that declares no values (the asset_import fuzzer's
// corpus/asset_import/crash-collada-accessor-of-an-empty-array; this test
// crashes without the check): arrays and accessors are checked first.
TEST(ImportStaticMesh, ColladaArraysAndAccessorsOutOfStepAreErrorsAtTheirLines) {
  auto dae = [](const std::string& array_count, const std::string& accessor_count) {
    return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
           "version=\"1.4.1\">\n<library_geometries><geometry id=\"tri\"><mesh>\n<source id=\"p\">\n"
           "<float_array id=\"pa\" count=\"" +
           array_count +
           "\">0 0 0 1 0 0 0 1 0</float_array>\n<technique_common><accessor source=\"#pa\" count=\"" +
           accessor_count +
           "\" stride=\"3\">\n<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
           "<param name=\"Z\" type=\"float\"/>\n</accessor></technique_common></source>\n"
           "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n"
           "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 1 2</p>"
           "</triangles>\n</mesh></geometry></library_geometries>\n<library_visual_scenes><visual_scene id=\"s\">"
           "<node id=\"n\"><instance_geometry url=\"#tri\"/></node></visual_scene></library_visual_scenes>\n"
           "<scene><instance_visual_scene url=\"#s\"/></scene>\n</COLLADA>\n";
  };
  const auto error = TriangleDaeError;
  EXPECT_EQ(error(dae("9", "3")), "");
  EXPECT_EQ(error(dae("0", "3")), "tri.dae:5: Collada <float_array> declares count=\"0\" but holds 9 values");
  EXPECT_EQ(error(dae("12", "3")), "tri.dae:5: Collada <float_array> declares count=\"12\" but holds 9 values");
  EXPECT_EQ(error(dae("9", "4")),
            "tri.dae:6: Collada <accessor source=\"#pa\"> reads 4 items of stride 3 from offset 0, past the 9 "
            "values of its array");
  EXPECT_EQ(error(dae("9", "-1")).find("tri.dae:6: Collada <accessor"), 0u);
  // Counts as assimp's XML parser reads them: an attribute it does not find
  // (the fuzzer's corpus/asset_import/crash-collada-array-without-count) is
  // 0, a hex one is hex.
  std::string nameless = dae("9", "3");
  nameless.replace(nameless.find("count=\"9\""), 5, "co\xff\xffunt");
  EXPECT_EQ(error(nameless),
            "tri.dae:5: Collada <float_array> declares no count (assimp reads 0) but holds 9 values");
  EXPECT_EQ(error(dae("0x9", "3")), "");
  EXPECT_EQ(error(dae("9junk", "3")), "");
}

// assimp's Collada reader loops for ever on a <p> word that is not a
// number, growing a vector until memory runs out (the asset_import fuzzer's
// corpus/asset_import/oom-collada-index-list-not-numbers; this test runs out
// of memory or time without the check), and reserves what the counts declare
// before reading the lists: both are checked first, errors at their lines.
TEST(ImportStaticMesh, ColladaIndexListsThatAreNotNumbersOrTooLongAreErrorsAtTheirLines) {
  auto dae = [](const std::string& primitive) {
    return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
           "version=\"1.4.1\">\n<library_geometries><geometry id=\"tri\"><mesh>\n<source id=\"p\">\n"
           "<float_array id=\"pa\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array>\n"
           "<technique_common><accessor source=\"#pa\" count=\"3\" stride=\"3\">\n"
           "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>\n"
           "</accessor></technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" "
           "source=\"#p\"/></vertices>\n" +
           primitive +
           "\n</mesh></geometry></library_geometries>\n<library_visual_scenes><visual_scene id=\"s\">"
           "<node id=\"n\"><instance_geometry url=\"#tri\"/></node></visual_scene></library_visual_scenes>\n"
           "<scene><instance_visual_scene url=\"#s\"/></scene>\n</COLLADA>\n";
  };
  const auto error = TriangleDaeError;
  const std::string vertex = "<input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>";
  auto triangles = [&](const std::string& count, const std::string& p) {
    return "<triangles count=\"" + count + "\">" + vertex + "\n<p>" + p + "</p></triangles>";
  };
  EXPECT_EQ(error(dae(triangles("1", "0 1 2"))), "");
  EXPECT_EQ(error(dae(triangles("1", " 0\t+1\r\n2 "))), "");
  EXPECT_EQ(error(dae("<polylist count=\"1\">" + vertex + "<vcount>3</vcount><p>0 1 2</p></polylist>")), "");
  // The fuzzer's bytes after the last index, a letter, a vertical tab and a
  // lone sign, none of which assimp's reader steps over.
  for (const std::string& word : {std::string("2\xff\xff"), std::string("x"), std::string("2\v"),
                                  std::string("-")}) {
    SCOPED_TRACE(word);
    EXPECT_EQ(error(dae(triangles("1", "0 1 " + word))),
              "tri.dae:10: Collada <p> of <triangles> holds '" + word + "', not a whole number");
  }
  EXPECT_EQ(error(dae("<polylist count=\"1\">" + vertex + "<vcount>three</vcount><p>0 1 2</p></polylist>")),
            "tri.dae:9: Collada <vcount> of <polylist> holds 'three', not a whole number");
  const std::string bytes = std::to_string(dae(triangles("1000000000", "0 1 2")).size());
  EXPECT_EQ(error(dae(triangles("1000000000", "0 1 2"))),
            "tri.dae:9: Collada <triangles count=\"1000000000\">, with 1 input offset, ask for 3000000000 values, "
            "more than the file's " + bytes + " bytes can hold (its index lists hold 3)");
  // Counts as assimp's XML parser reads them: hex, saturated at 2^32 - 1.
  EXPECT_NE(error(dae(triangles("0x10000000", "0 1 2"))).find("<triangles count=\"268435456\">"), std::string::npos);
  EXPECT_NE(error(dae(triangles("99999999999", "0 1 2"))).find("<triangles count=\"4294967295\">"),
            std::string::npos);
  EXPECT_NE(error(dae("<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"4000000000\"/>"
                      "<p>0 1 2</p></triangles>"))
                .find("with 4000000001 input offsets, ask for 12000000003 values"),
            std::string::npos);
  EXPECT_NE(error(dae("<polylist count=\"1\">" + vertex + "<vcount>4000000000</vcount><p>0 1 2</p></polylist>"))
                .find("tri.dae:9: Collada <polylist count=\"1\"> and its <vcount>, with 1 input offset, ask for"),
            std::string::npos);
  EXPECT_NE(error(dae(triangles("1", "0 1 2") + "<extra><vertex_weights count=\"2000000000\"><vcount>1</vcount>"
                                                 "<v>0 0</v></vertex_weights></extra>"))
                .find("Collada <vertex_weights count=\"2000000000\"> and its <vcount>, with 1 input offset"),
            std::string::npos);
}

// assimp's PLY reader loops for ever on a malformed property line (the
// asset_import fuzzer's corpus/asset_import/timeout-ply-bad-property; this
// test hangs without the check, and ctest's timeout fails it): the header
// is checked first, an error at its line, whatever the extension.
TEST(ImportStaticMesh, AMalformedPlyHeaderIsAnErrorAtItsLine) {
  // The fuzzer's input, as assimp hangs on it.
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\npropertad\n\t\t{\n\t\t\tOFFSET 0 8 0\n\t\t\tCHANNELS 3 Zrotation Xrotat0 0\n0 1 0\n0 0 1\n"
      "3 0 1 2\n3 0 2 3\n";
  for (const char* name : {"bad_header.ply", "bad_header.stl"}) {
    SCOPED_TRACE(name);
    const std::string path = testing::TempPath(name);
    std::ofstream(path) << text;
    try {
      ImportStaticMesh(path);
      FAIL() << "no error";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.line(), 8) << e.what();
      EXPECT_NE(e.message().find("PLY header: expected comment, obj_info, format, element, property or end_header"),
                std::string::npos)
          << e.what();
    }
    std::filesystem::remove(path);
  }
  try {
    ImportCharacterFromMemory(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "ply", "mem");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 8) << e.what();
  }
}

// Skinning at the rest pose: each vertex by its joints' rest transforms.
double RestSkinningError(const ImportedCharacter& c) {
  double worst = 0;
  for (const SkinnedMesh& m : c.meshes)
    for (size_t v = 0; v < m.vertices.size(); ++v) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int k = 0; k < 4; ++k) {
        const int b = m.influences[v].bones[k];
        if (b < 0) continue;
        p += m.influences[v].weights[k] *
             (c.skeleton->rest_model(b) * (m.bind_model[static_cast<size_t>(b)].Inverse() * m.vertices[v]));
      }
      worst = std::max(worst, (p - m.vertices[v]).norm());
    }
  return worst;
}

// A PLY body that is not what its header says is a LoadError before assimp
// reads it: a face of no vertices made assimp's triangulation abort the
// process, in ASCII and in binary.
TEST(ImportStaticMesh, AMalformedPlyBodyIsAnErrorAtItsLine) {
  auto header = [](const char* format) {
    return std::string("ply\nformat ") + format +
           " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  };
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  auto import = [](const std::string& bytes) {
    return ImportStaticMeshFromMemory(std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), "ply",
                                      "body.ply");
  };
  EXPECT_EQ(import(header("ascii") + vertices + "3 0 1 2\n\n3 0 2 3\r\n").indices.size(), 6u);
  struct Case {
    std::string body;
    int line;
    const char* words;
  };
  const std::vector<Case> cases = {
      {vertices + "3 0 1 2\n0\n", 15, "PLY face 1: a face of no vertices, got '0'"},
      // The fuzzer's input: a face line of stray bytes.
      {vertices + "3\x06\x01v 0 0 v 0 1 2\n\n0 \n", 14, "face 0: '3\x06\x01v' is not a number"},
      {vertices + "3 0 1 2 7\n3 0 2 3\n", 14, "face 0: more values than its properties"},
      {vertices + "3 0 1\n3 0 2 3\n", 14, "face 0: fewer values than its properties"},
      {vertices + "-3 0 1 2\n3 0 2 3\n", 14, "face 0: a list count must be a whole number >= 0"},
      {vertices + "3 0 1 2\n", 14, "the file ends after 1 of its 2 face elements"},
      {"0 0 0\n1 0 0\n0 1 0\n", 12, "the file ends after 3 of its 4 vertex elements"},
      {"0 0 0\n1 0 zero\n", 11, "vertex 1: 'zero' is not a number"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.body);
    try {
      import(header("ascii") + c.body);
      ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.message().find(c.words), std::string::npos) << e.what();
    }
  }
  // Binary, both byte orders: four vertices, then faces of 3 and of 0.
  for (const bool big : {false, true}) {
    std::string body;
    auto put = [&body, big](const void* p, size_t n) {
      std::string bytes(static_cast<const char*>(p), n);
      if (big) std::reverse(bytes.begin(), bytes.end());
      body += bytes;
    };
    for (const float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) put(&v, 4);
    const std::string good_face = [&] {
      std::string saved = body;
      const uint8_t n = 3;
      put(&n, 1);
      for (const int32_t i : {0, 1, 2}) put(&i, 4);
      std::string face = body.substr(saved.size());
      body = saved;
      return face;
    }();
    const std::string format = big ? "binary_big_endian" : "binary_little_endian";
    EXPECT_EQ(import(header(format.c_str()) + body + good_face + good_face).indices.size(), 6u);
    const size_t start = header(format.c_str()).size();
    const size_t face1 = start + body.size() + good_face.size();
    const std::vector<std::tuple<std::string, std::string, const char*>> bad = {
        {body + good_face + std::string(1, '\0'), "PLY face 1 at byte " + std::to_string(face1), "a face of no vertices"},
        {body + good_face + good_face.substr(0, 9), "PLY face 1 at byte " + std::to_string(face1 + 1),
         "the file ends within its list of 3"},
        {body.substr(0, 4), "PLY vertex 0 at byte " + std::to_string(start + 4), "the file ends within it"}};
    for (const auto& [tail, where, words] : bad) {
      try {
        import(header(format.c_str()) + tail);
        ADD_FAILURE() << "no error: " << words;
      } catch (const LoadError& e) {
        EXPECT_EQ(e.line(), 0) << e.what();
        EXPECT_NE(e.message().find(where + ": " + words), std::string::npos) << e.what();
      }
    }
  }
}

TEST(ImportCharacter, ReadsSkinnedGltfFbxAndCollada) {
  for (const char* file : {"/glTF2/simple_skin/simple_skin.gltf", "/FBX/animation_with_skeleton.fbx",
                           "/FBX/huesitos.fbx", "/Collada/box_nested_animation.dae"}) {
    SCOPED_TRACE(file);
    const ImportedCharacter c = ImportCharacter(kModels + file);
    ASSERT_FALSE(c.meshes.empty());
    EXPECT_GE(c.skeleton->joint_count(), 1);
    EXPECT_FALSE(c.frames.empty());
    for (const SkinnedMesh& m : c.meshes) {
      EXPECT_FALSE(m.indices.empty());
      for (const VertexInfluences& inf : m.influences) ASSERT_GE(inf.bones[0], 0);
    }
  }
}

// Where a file binds its mesh in the rest pose, skinning with the rest pose
// gives the mesh back: the bind transforms and the vertices are in the same
// space, whichever convention the loader follows (.X: scene space; FBX: the
// mesh node's, here with a 100x scale and a turn).
TEST(ImportCharacter, RestPoseSkinningReproducesTheBindMesh) {
  EXPECT_LT(RestSkinningError(ImportCharacter(kBcn)), 1e-5);
  const ImportedCharacter h = ImportCharacter(kModels + "/FBX/huesitos.fbx");
  EXPECT_LT(RestSkinningError(h), 1e-3);  // float data, coordinates of a few hundred units
}

TEST(GuessLimbs, FindsBcnEpilepticLimbs) {
  const ImportedCharacter c = ImportCharacter(kBcn);
  const Skeleton& s = *c.skeleton;
  const std::array<LimbJoints, 4> limbs = GuessLimbs(s);
  EXPECT_EQ(LimbNames(s, limbs[0]), "B_UpperArm_Right B_ForeArm_Right B_Hand_Right");
  EXPECT_EQ(LimbNames(s, limbs[1]), "B_UpperArm_Left B_ForeArm_Left B_Hand_Left");
  EXPECT_EQ(LimbNames(s, limbs[2]), "B_Hip_Right B_Knee_Right B_Ankle_Right");
  EXPECT_EQ(LimbNames(s, limbs[3]), "B_Hip_Left B_Knee_Left B_Ankle_Left");
  const std::map<std::string, int> roles = GuessRoles(s, limbs);
  auto role = [&](const char* r) {
    const auto it = roles.find(r);
    return it == roles.end() ? std::string("(none)") : s.name(it->second);
  };
  EXPECT_EQ(role("pelvis"), "B_Root_Pelvis_L");
  EXPECT_EQ(role("spine_01"), "B_Spine1");
  EXPECT_EQ(role("spine_02"), "B_Spine2");
  EXPECT_EQ(role("spine_03"), "B_Spine4");
  EXPECT_EQ(role("clavicle_r"), "B_Clavicle_Right");
  EXPECT_EQ(role("clavicle_l"), "B_Clavicle_Left");
  EXPECT_EQ(role("neck"), "B_Root_Neck_T");
  EXPECT_EQ(role("head"), "B_Neck");
}

TEST(GuessLimbs, FindsCmuBvhLimbs) {
  const ImportedCharacter c = ImportCharacter(kCmu);
  const Skeleton& s = *c.skeleton;
  const std::array<LimbJoints, 4> limbs = GuessLimbs(s);
  EXPECT_EQ(LimbNames(s, limbs[0]), "RightArm RightForeArm RightHand");
  EXPECT_EQ(LimbNames(s, limbs[1]), "LeftArm LeftForeArm LeftHand");
  EXPECT_EQ(LimbNames(s, limbs[2]), "RightUpLeg RightLeg RightFoot");
  EXPECT_EQ(LimbNames(s, limbs[3]), "LeftUpLeg LeftLeg LeftFoot");
  const std::map<std::string, int> roles = GuessRoles(s, limbs);
  auto role = [&](const char* r) {
    const auto it = roles.find(r);
    return it == roles.end() ? std::string("(none)") : s.name(it->second);
  };
  EXPECT_EQ(role("pelvis"), "Hips");
  EXPECT_EQ(role("spine_01"), "LowerBack");
  EXPECT_EQ(role("spine_02"), "Spine");
  EXPECT_EQ(role("spine_03"), "Spine1");
  EXPECT_EQ(role("clavicle_r"), "RightShoulder");
  EXPECT_EQ(role("neck"), "Neck");
  EXPECT_EQ(role("head"), "Head");
}

TEST(ImportCharacter, ImportedRigsMakeEngineCharacters) {
  for (const std::string& file : {kBcn, kCmu}) {
    SCOPED_TRACE(file);
    const ImportedCharacter c = ImportCharacter(file);
    const std::array<LimbJoints, 4> limbs = GuessLimbs(*c.skeleton);
    CharacterDef def;
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(limbs[k].found());
      def.limbs[k].base = c.skeleton->name(limbs[k].base);
      def.limbs[k].mid = c.skeleton->name(limbs[k].mid);
      def.limbs[k].end = c.skeleton->name(limbs[k].end);
    }
    EXPECT_NO_THROW(Character(c.skeleton, def));
  }
}

TEST(ImportStaticMesh, ReadsObjStlPlyAndGltf) {
  for (const char* file : {"/OBJ/box.obj", "/OBJ/WusonOBJ.obj", "/STL/Spider_binary.stl", "/PLY/cube.ply",
                           "/glTF2/BoxTextured-glTF/BoxTextured.gltf"}) {
    SCOPED_TRACE(file);
    const StaticMesh m = ImportStaticMesh(kModels + file);
    EXPECT_GT(m.triangle_count(), 0);
    for (const int i : m.indices) ASSERT_LT(static_cast<size_t>(i), m.vertices.size());
  }
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempPath(name);
  std::ofstream(path) << text;
  return path;
}

TEST(ImportStaticMesh, ReadsObjFacesOfAnyFormAndPolygons) {
  const std::string path = WriteTemp("forms.obj",
                                     "# a square and a triangle\n"
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                     "vt 0 0\nvn 0 0 1\ng quad\nusemtl x\n"
                                     "f 1/1/1 2/1/1 3//1 4\n"
                                     "v 0 0 2\n"
                                     "f -1 -4 -3\r\n");
  const StaticMesh m = ImportStaticMesh(path);
  std::filesystem::remove(path);
  ASSERT_EQ(m.vertices.size(), 5u);
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3, 4, 1, 2}));
}

TEST(ImportStaticMesh, MalformedObjIsALoadErrorAtItsLine) {
  const struct {
    const char* text;
    int line;
    const char* message;
  } cases[] = {
      {"v 0 0 0\nv 1 x 0\n", 2, "'v' needs three numbers, got 'x'"},
      {"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n", 4, "'f' vertex '4' is not one of the 3 vertices so far"},
      {"v 0 0 0\nv 1 0 0\n\nf 1 2\n", 4, "'f' needs at least three vertices"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string path = WriteTemp("bad.obj", c.text);
    try {
      ImportStaticMesh(path);
      ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
  }
}

TEST(ImportStaticMesh, EnvironmentHasTheGeneratorsTriangles) {
  const StaticMesh m = ImportStaticMesh(REACH_SOURCE_DIR "/resources/meshes/environment.obj");
  EXPECT_EQ(m.vertices.size(), 9278u);
  EXPECT_EQ(m.triangle_count(), 13584);
}

TEST(ImportStaticMesh, ScaleAndUpAxisApply) {
  const std::string file = kModels + "/OBJ/box.obj";
  ImportOptions o;
  const StaticMesh a = ImportStaticMesh(file, o);
  o.scale = 2.5;
  o.up = UpAxis::kZ;
  const StaticMesh b = ImportStaticMesh(file, o);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  const Eigen::Matrix3d r = UpAxisRotation(UpAxis::kZ);
  for (size_t i = 0; i < a.vertices.size(); ++i)
    EXPECT_LT((2.5 * (r * a.vertices[i]) - b.vertices[i]).norm(), 1e-12);
}

}  // namespace
}  // namespace reach
