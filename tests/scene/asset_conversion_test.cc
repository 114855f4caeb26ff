// One rig in three more formats: BCN_Epileptic.X written as glTF by SaveGltf,
// then converted by assimp's exporters to FBX and Collada, imports as the
// same character (joints, limbs and roles, rest pose, skin) and reaches with
// the shipped behavior as the .X does.
//
// assimp 5.2's binary FBX exporter writes files that neither its importer
// nor Blender reads ("FBX-Tokenize ... block offset is out of range"), and
// its Collada exporter's animation does not read back ("Unable to resolve
// library reference"): the FBX here is ASCII, the Collada without the
// animation (a character needs none).
#include <array>
#include <filesystem>
#include <map>
#include <string>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "reach/engine/pose.h"
#include "reach/scene/asset_import.h"
#include "reach/scene/export.h"
#include "reach/scene/limb_guess.h"
#include "reach/scene/scene.h"
#include "reach/scene/scene_xml.h"
#include "support/temp_path.h"

namespace reach {
namespace {

namespace fs = std::filesystem;

const std::string kBcn = std::string(REACH_ASSIMP_MODELS_DIR) + "/X/BCN_Epileptic.X";

struct Converted {
  std::string glb, fbx, dae;
};

// The three files, written once per process into a directory of its own
// (ctest runs each test as a process, two at a time: a shared directory had
// one process read a file another was writing), removed at exit.
const Converted& Files() {
  static const fs::path dir = testing::TempPath("converted");
  static const struct Cleanup {
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup;
  static const Converted files = [] {
    fs::create_directories(dir);
    Converted c{(dir / "bcn.glb").string(), (dir / "bcn.fbx").string(), (dir / "bcn.dae").string()};
    const ImportedCharacter bcn = ImportCharacter(kBcn);
    Motion rest;
    rest.skeleton = bcn.skeleton;
    rest.frames.emplace_back(bcn.skeleton->rest_local().begin(), bcn.skeleton->rest_local().end());
    SaveGltf(rest, c.glb, bcn.meshes);
    Assimp::Importer importer;
    const aiScene* read = importer.ReadFile(c.glb, 0);
    EXPECT_NE(read, nullptr) << importer.GetErrorString();
    aiScene* scene = nullptr;
    aiCopyScene(read, &scene);
    Assimp::Exporter exporter;
    EXPECT_EQ(exporter.Export(scene, "fbxa", c.fbx), aiReturn_SUCCESS) << exporter.GetErrorString();
    for (unsigned i = 0; i < scene->mNumAnimations; ++i) delete scene->mAnimations[i];
    delete[] scene->mAnimations;
    scene->mAnimations = nullptr;
    scene->mNumAnimations = 0;
    EXPECT_EQ(exporter.Export(scene, "collada", c.dae), aiReturn_SUCCESS) << exporter.GetErrorString();
    aiFreeScene(scene);
    return c;
  }();
  return files;
}

// The same joints (by name) at the same rest places, the same limbs and
// roles guessed, and the skin at rest where the .X has it (floats: 1e-5 m).
void ExpectSameCharacter(const std::string& file) {
  SCOPED_TRACE(file);
  const ImportedCharacter a = ImportCharacter(kBcn);
  const ImportedCharacter b = ImportCharacter(file);
  const Skeleton& sa = *a.skeleton;
  const Skeleton& sb = *b.skeleton;
  int matched = 0;
  for (int j = 0; j < sa.joint_count(); ++j) {
    const int k = sb.Find(sa.name(j));
    if (k < 0) continue;  // a leaf a format keeps as no node
    ++matched;
    EXPECT_LT((sa.rest_model(j).translation - sb.rest_model(k).translation).norm(), 1e-5) << sa.name(j);
  }
  EXPECT_GE(matched, sa.joint_count() - 2);
  const std::array<LimbJoints, 4> la = GuessLimbs(sa), lb = GuessLimbs(sb);
  for (size_t l = 0; l < 4; ++l) {
    ASSERT_TRUE(lb[l].found()) << l;
    EXPECT_EQ(sa.name(la[l].base), sb.name(lb[l].base));
    EXPECT_EQ(sa.name(la[l].mid), sb.name(lb[l].mid));
    EXPECT_EQ(sa.name(la[l].end), sb.name(lb[l].end));
  }
  std::map<std::string, std::string> ra, rb;
  for (const auto& [role, j] : GuessRoles(sa, la)) ra[role] = sa.name(j);
  for (const auto& [role, j] : GuessRoles(sb, lb)) rb[role] = sb.name(j);
  EXPECT_EQ(ra, rb);
  // Every vertex of the skin, skinned at rest, at a vertex of the .X's.
  ASSERT_EQ(b.meshes.size(), a.meshes.size());
  size_t vertices_a = 0, vertices_b = 0;
  Eigen::Vector3d lo_a = Eigen::Vector3d::Constant(1e9), hi_a = -lo_a, lo_b = lo_a, hi_b = hi_a;
  for (const SkinnedMesh& m : a.meshes)
    for (const Eigen::Vector3d& v : m.vertices) lo_a = lo_a.cwiseMin(v), hi_a = hi_a.cwiseMax(v), ++vertices_a;
  for (const SkinnedMesh& m : b.meshes)
    for (size_t v = 0; v < m.vertices.size(); ++v) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int k = 0; k < 4; ++k) {
        const int bone = m.influences[v].bones[k];
        if (bone >= 0) p += m.influences[v].weights[k] * (sb.rest_model(bone) * (m.bind_model[static_cast<size_t>(bone)].Inverse() * m.vertices[v]));
      }
      lo_b = lo_b.cwiseMin(p), hi_b = hi_b.cwiseMax(p), ++vertices_b;
    }
  EXPECT_EQ(vertices_b, vertices_a);
  EXPECT_LT((lo_a - lo_b).norm(), 1e-5);
  EXPECT_LT((hi_a - hi_b).norm(), 1e-5);
}

TEST(AssetConversion, BcnAsGltfIsTheSameCharacter) { ExpectSameCharacter(Files().glb); }
TEST(AssetConversion, BcnAsAsciiFbxIsTheSameCharacter) { ExpectSameCharacter(Files().fbx); }
TEST(AssetConversion, BcnAsColladaIsTheSameCharacter) { ExpectSameCharacter(Files().dae); }

// Hand arrivals on a reached goal over the default scene's run with
// `asset` as its character.
int Arrivals(const std::string& asset) {
  const std::string scene_file = std::string(REACH_SOURCE_DIR) + "/resources/scenes/default.xml";
  SceneDesc desc = ReadSceneFile(scene_file);
  desc.characters[0].asset = asset;
  auto scene = std::make_shared<const Scene>(BuildScene(desc, scene_file));
  SceneRun run(scene);
  int arrivals = 0;
  std::array<bool, 2> was{};
  while (!run.done()) {
    run.Step(1.0 / 30);
    const ReachOutcome* o = GetOutcome(run.world(), run.entity(0));
    for (size_t h = 0; h < 2; ++h) {
      const bool arrived = o->arms[h].active && o->arms[h].arrived && o->arms[h].status == LimbStatus::kReached;
      arrivals += arrived && !was[h] ? 1 : 0;
      was[h] = arrived;
    }
  }
  return arrivals;
}

// Each converted file as the default scene's character reaches as the .X
// does: its three right-hand and one left-hand targets, and back.
TEST(AssetConversion, EveryConvertedFileReachesTheDefaultScenesTargetsAsTheXDoes) {
  const int x = Arrivals(kBcn);
  EXPECT_GE(x, 4);
  for (const std::string& file : {Files().glb, Files().fbx, Files().dae}) EXPECT_EQ(Arrivals(file), x) << file;
}

}  // namespace
}  // namespace reach
