#include "reach/scene/export.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reach/engine/default_character.h"
#include "reach/scene/asset_import.h"

namespace reach {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) { return (fs::temp_directory_path() / name).string(); }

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
  EXPECT_NE(json.find("\"version\": \"2.0\""), std::string::npos);
  EXPECT_NE(json.find("\"path\": \"rotation\""), std::string::npos);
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

TEST(SaveGltf, OneFrameIsAnAnimationOfOneKey) {
  const std::string path = TempPath("reach_gltf_one_frame.glb");
  ExpectGltfRoundTrip(RandomMotion(3, 1), path);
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

// A rest pose past a float's range: the nodes cannot hold it. assimp's
// writer failed on it with a runtime_error and an empty file
// (exporters fuzzer: corpus/exporters/crash-rest-pose-beyond-float).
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

// assimp names the .gltf's buffer by the last ".gltf" in the path,
// case-sensitively: "walk.GLTF" would get "walk.GLTF.bin".
TEST(SaveGltf, TheGltfExtensionMustBeLowerCase) {
  const Motion m = RandomMotion(1, 2);
  for (const char* name : {"reach_gltf_upper.GLTF", "reach_gltf_upper.glTF"}) {
    EXPECT_THROW(SaveGltf(m, TempPath(name)), std::invalid_argument) << name;
    EXPECT_THROW(CheckGltfPath(TempPath(name)), std::invalid_argument) << name;
    EXPECT_FALSE(fs::exists(TempPath(name))) << name;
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
