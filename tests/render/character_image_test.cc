// Image checks of the default character as the demos draw it: its pixels
// lie where its projected bounding box says, the image is not blank, and a
// small golden frame of a whole demo scene matches within a tolerance.
//
// The golden frame is tests/render/golden/character_scene.png (160x120,
// llvmpipe, 4x MSAA). After an intended change of the look, rewrite it with
//   REACH_UPDATE_GOLDEN=1 build/tests/render/reach_render_tests --gtest_filter='*Golden*'
// and look at it before committing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "reach/engine/default_character.h"
#include "reach/engine/pose.h"
#include "reach/render/image.h"
#include "reach/render/mesh.h"
#include "reach/render/renderer.h"
#include "render_test_util.h"

namespace reach {
namespace {

using test::FindRed;
using test::MakeRenderer;
using test::TempPath;

constexpr double kPi = 3.14159265358979323846;

struct PosedCharacter {
  std::shared_ptr<const reach::Character> character;
  SkinnedMeshData skin;
  Pose pose;
};

// The default character with its right arm reaching forward and up, as in
// a reach toward a shelf; `swing` (rad) moves the arm.
PosedCharacter MakeReachingCharacter(double swing) {
  PosedCharacter c;
  c.character = MakeDefaultCharacter();
  const Skeleton& skeleton = c.character->skeleton();
  c.skin = MakeBodyPartSkin(skeleton, DefaultBodyParts(skeleton));
  c.pose = MakeDefaultInitialPose(*c.character);
  // The T-pose arm points along -x; turned about y it points forward (+z),
  // lowered about z, the elbow bent about y.
  c.pose.local[skeleton.Find("upperarm_r")].rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(1.1 + swing, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()));
  c.pose.local[skeleton.Find("lowerarm_r")].rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.45, Eigen::Vector3d::UnitY()));
  UpdateModel(skeleton, &c.pose);
  return c;
}

// The skin's vertices posed on the CPU by the same blend as the shader:
//   v = sum_i w_i pose[b_i] bind[b_i]^-1 v_bind, weights normalised.
std::vector<Eigen::Vector3d> PosedVertices(const PosedCharacter& c, const Eigen::Isometry3d& world) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(c.skin.mesh.positions.size());
  for (size_t i = 0; i < c.skin.mesh.positions.size(); ++i) {
    const VertexInfluences& in = c.skin.influences[i];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double total = 0;
    for (int k = 0; k < 4; ++k) {
      if (in.bones[k] < 0 || !(in.weights[k] > 0)) continue;
      const Transform skin = c.pose.model[in.bones[k]] * c.skin.bind_model[in.bones[k]].Inverse();
      sum += in.weights[k] * (skin * c.skin.mesh.positions[i]);
      total += in.weights[k];
    }
    out.push_back(world * (sum / total));
  }
  return out;
}

// Distinct colours at 5 bits per channel.
int DistinctColours(const Image& image) {
  std::vector<bool> seen(1 << 15, false);
  int distinct = 0;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    const int key = (image.rgb[i] >> 3) << 10 | (image.rgb[i + 1] >> 3) << 5 | (image.rgb[i + 2] >> 3);
    if (!seen[key]) {
      seen[key] = true;
      ++distinct;
    }
  }
  return distinct;
}

// From random viewpoints around the character, in random world placements
// and arm swings, its red silhouette fills the box of its projected skin
// vertices: inside it up to the pixel an edge rounds to, touching each side.
TEST(CharacterImage, PixelsFillItsProjectedBoundingBox) {
  RendererOptions options = test::SmallOptions(320, 240);
  std::unique_ptr<Renderer> renderer = MakeRenderer(options);
  ASSERT_NE(renderer, nullptr);
  FloorStyle floor;
  floor.visible = false;
  renderer->SetFloor(floor);
  const uint64_t seed = 61;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  Image image;
  for (int trial = 0; trial < 6; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    PosedCharacter c = MakeReachingCharacter(0.8 * (unit(rng) - 0.5));
    const SkinnedMeshId id = renderer->AddSkinnedMesh(c.skin);
    Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
    world.translate(Eigen::Vector3d(2 * unit(rng) - 1, 0, 2 * unit(rng) - 1));
    world.rotate(Eigen::AngleAxisd(2 * kPi * unit(rng), Eigen::Vector3d::UnitY()));
    const double azimuth = 2 * kPi * unit(rng), elevation = (-10 + 50 * unit(rng)) * kPi / 180;
    Camera camera;
    camera.target = world * Eigen::Vector3d(0, 0.9, 0);
    camera.eye = camera.target + (3.2 + unit(rng)) * Eigen::Vector3d(std::cos(elevation) * std::sin(azimuth),
                                                                      std::sin(elevation),
                                                                      std::cos(elevation) * std::cos(azimuth));
    ASSERT_TRUE(renderer->BeginFrame(camera));
    renderer->DrawSkinnedMesh(id, world, c.pose.model, Style(Rgb(0xff2020)).Lit(false));
    const FrameStats stats = renderer->EndFrame(&image);
    EXPECT_EQ(stats.dropped, 0);
    renderer->RemoveSkinnedMesh(id);

    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
    for (const Eigen::Vector3d& v : PosedVertices(c, world)) {
      const std::optional<Eigen::Vector3d> p = ProjectToPixel(camera, image.width, image.height, v);
      ASSERT_TRUE(p.has_value());
      lo = lo.cwiseMin(p->head<2>());
      hi = hi.cwiseMax(p->head<2>());
    }
    ASSERT_GT(lo.minCoeff(), 0) << "the character must be in view: " << lo.transpose();
    ASSERT_LT(hi.x(), image.width);
    ASSERT_LT(hi.y(), image.height);
    const test::RedPixels red = FindRed(image);
    ASSERT_GT(red.count, 500);
    // The capsules are tessellated inside their true surface, and the skin
    // vertices are that tessellation: the box is exact up to edge pixels.
    EXPECT_GE(red.lo.x(), lo.x() - 1.0);
    EXPECT_GE(red.lo.y(), lo.y() - 1.0);
    EXPECT_LE(red.hi.x(), hi.x() + 1.0);
    EXPECT_LE(red.hi.y(), hi.y() + 1.0);
    EXPECT_LE(red.lo.x(), lo.x() + 2.0);
    EXPECT_LE(red.lo.y(), lo.y() + 2.0);
    EXPECT_GE(red.hi.x(), hi.x() - 2.0);
    EXPECT_GE(red.hi.y(), hi.y() - 2.0);
  }
}

// A demo frame: the lit character on the floor beside a table, the target
// on the table, the hand's path to it, the elbow's orbit circle and chosen
// swivel, and a contact marker where the forearm meets the table's edge.
void DrawDemoScene(Renderer* renderer, const PosedCharacter& c, SkinnedMeshId skin) {
  Camera camera;
  camera.eye = Eigen::Vector3d(-1.9, 1.7, 2.6);
  camera.target = Eigen::Vector3d(0.05, 0.9, 0.3);
  Lighting lighting;
  lighting.shadow_centre = Eigen::Vector3d(0, 0.8, 0.3);
  lighting.shadow_radius = 1.6;
  renderer->SetLighting(lighting);
  renderer->BeginFrame(camera);
  renderer->DrawSkinnedMesh(skin, Eigen::Isometry3d::Identity(), c.pose.model);
  renderer->DrawBox(Eigen::Isometry3d(Eigen::Translation3d(-0.1, 0.36, 0.75)),
                    Eigen::Vector3d(0.45, 0.36, 0.3), Rgb(0x8a6f55));
  const Skeleton& skeleton = c.character->skeleton();
  const Eigen::Vector3d shoulder = c.pose.model[skeleton.Find("upperarm_r")].translation;
  const Eigen::Vector3d elbow = c.pose.model[skeleton.Find("lowerarm_r")].translation;
  const Eigen::Vector3d wrist = c.pose.model[skeleton.Find("hand_r")].translation;
  const Eigen::Vector3d target(-0.25, 0.8, 0.65);
  renderer->DrawCross(target, 0.12, 0.015, Style(Rgb(0xe03030)).Lit(false).XRay());
  std::vector<Eigen::Vector3d> path;
  for (int i = 0; i <= 16; ++i) {
    const double u = i / 16.0;
    path.push_back(wrist + u * (target - wrist) + Eigen::Vector3d(0, 0.1 * std::sin(kPi * u), 0));
  }
  renderer->DrawPolyline(path, 0.008, Style(Rgb(0xe0a020)).XRay());
  // The orbit circle: the elbow's possible places around the shoulder-wrist axis.
  const Eigen::Vector3d axis = (wrist - shoulder).normalized();
  const Eigen::Vector3d centre = shoulder + (elbow - shoulder).dot(axis) * axis;
  const double radius = (elbow - centre).norm();
  renderer->DrawCircle(centre, axis, radius, 0.006, Style(Rgb(0x3090f0)).XRay());
  renderer->DrawSphere(elbow, 0.025, Style(Rgb(0x3090f0)).XRay());
  renderer->DrawSphere(Eigen::Vector3d(0.1, 0.72, 0.45), 0.03, Style(Rgb(0xff2020)).Lit(false).XRay());
}

std::string GoldenPath() {
  return std::string(REACH_SOURCE_DIR) + "/tests/render/golden/character_scene.png";
}

TEST(CharacterImage, DemoSceneMatchesTheGoldenFrame) {
  RendererOptions options = test::SmallOptions(160, 120);
  options.shadow_map_size = 512;
  options.device = RenderDevice::kSoftware;  // the golden frame is llvmpipe's
  std::unique_ptr<Renderer> renderer = MakeRenderer(options);
  ASSERT_NE(renderer, nullptr);
  ASSERT_EQ(renderer->info().samples, 4);
  const PosedCharacter c = MakeReachingCharacter(0);
  const SkinnedMeshId skin = renderer->AddSkinnedMesh(c.skin);
  DrawDemoScene(renderer.get(), c, skin);
  Image image;
  const FrameStats stats = renderer->EndFrame(&image);
  EXPECT_EQ(stats.dropped, 0);
  EXPECT_GT(DistinctColours(image), 200) << "blank or flat frame";

  const char* update = std::getenv("REACH_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    WritePng(image, GoldenPath());
    GTEST_SKIP() << "wrote " << GoldenPath();
  }
  Image golden;
  try {
    golden = ReadPng(GoldenPath());
  } catch (const std::runtime_error& e) {
    FAIL() << e.what() << "; create it with REACH_UPDATE_GOLDEN=1 (see the file comment)";
  }
  ASSERT_EQ(golden.width, image.width);
  ASSERT_EQ(golden.height, image.height);
  // llvmpipe is deterministic for one build of Mesa; other versions move
  // edge and shadow pixels a little. Tolerance: a pixel differs when one
  // channel is more than 24 off, and at most 1% of them may.
  const ImageDifference diff = CompareImages(image, golden, 24);
  const std::string rendered = TempPath("rendered.png");
  if (diff.fraction_over > 0.01 || diff.mean_abs > 2.0) WritePng(image, rendered);
  EXPECT_LE(diff.fraction_over, 0.01) << "rendered frame in " << rendered;
  RecordProperty("fraction_over", std::to_string(diff.fraction_over));
  EXPECT_LE(diff.mean_abs, 2.0) << "rendered frame in " << rendered;
}

// The golden check can fail: the same scene with the arm moved is well
// outside the tolerance.
TEST(CharacterImage, GoldenToleranceSeesAMovedArm) {
  RendererOptions options = test::SmallOptions(160, 120);
  options.shadow_map_size = 512;
  options.device = RenderDevice::kSoftware;
  std::unique_ptr<Renderer> renderer = MakeRenderer(options);
  ASSERT_NE(renderer, nullptr);
  Image golden;
  ASSERT_NO_THROW(golden = ReadPng(GoldenPath()));
  const PosedCharacter moved = MakeReachingCharacter(0.4);
  const SkinnedMeshId skin = renderer->AddSkinnedMesh(moved.skin);
  DrawDemoScene(renderer.get(), moved, skin);
  Image image;
  renderer->EndFrame(&image);
  const ImageDifference diff = CompareImages(image, golden, 24);
  EXPECT_GT(diff.fraction_over, 0.01) << diff.mean_abs;
  RecordProperty("fraction_over", std::to_string(diff.fraction_over));
}

}  // namespace
}  // namespace reach
