#include "reach/render/camera.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace reach {
namespace {

TEST(ProjectToPixel, PutsTheTargetInTheCentre) {
  Camera camera;
  const std::optional<Eigen::Vector3d> p = ProjectToPixel(camera, 640, 480, camera.target);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 320, 1e-9);
  EXPECT_NEAR(p->y(), 240, 1e-9);
  EXPECT_NEAR(p->z(), (camera.target - camera.eye).norm(), 1e-9);
}

TEST(ProjectToPixel, UpIsUpAndRightIsRight) {
  Camera camera;
  camera.eye = Eigen::Vector3d(0, 1, 3);
  camera.target = Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d above = *ProjectToPixel(camera, 640, 480, Eigen::Vector3d(0, 1.5, 0));
  const Eigen::Vector3d right = *ProjectToPixel(camera, 640, 480, Eigen::Vector3d(0.5, 1, 0));
  EXPECT_LT(above.y(), 240);
  EXPECT_NEAR(above.x(), 320, 1e-9);
  EXPECT_GT(right.x(), 320);
  EXPECT_NEAR(right.y(), 240, 1e-9);
  // The vertical field of view spans the image height at the target's distance.
  const double half_height = 3 * std::tan(camera.fov_y / 2);
  const Eigen::Vector3d top = *ProjectToPixel(camera, 640, 480, Eigen::Vector3d(0, 1 + half_height, 0));
  EXPECT_NEAR(top.y(), 0, 1e-9);
}

TEST(ProjectToPixel, NothingBehindTheCamera) {
  Camera camera;
  EXPECT_FALSE(ProjectToPixel(camera, 640, 480, camera.eye + (camera.eye - camera.target)));
  EXPECT_FALSE(ProjectToPixel(camera, 0, 480, camera.target));
  EXPECT_FALSE(ProjectToPixel(camera, 640, 480, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Camera, ValidityChecks) {
  EXPECT_TRUE(IsValid(Camera{}));
  Camera c;
  c.up = c.target - c.eye;
  EXPECT_FALSE(IsValid(c));
  c = Camera{};
  c.near = 0;
  EXPECT_FALSE(IsValid(c));
  c = Camera{};
  c.far = c.near;
  EXPECT_FALSE(IsValid(c));
  c = Camera{};
  c.fov_y = 0;
  EXPECT_FALSE(IsValid(c));
  c = Camera{};
  c.eye.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(IsValid(c));
}

TEST(FrameBox, KeepsEveryCornerInTheImage) {
  const uint64_t seed = 99;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    const Eigen::Vector3d lo(unit(rng), unit(rng), unit(rng));
    const Eigen::Vector3d hi = lo + Eigen::Vector3d(1 + unit(rng), 1 + unit(rng), 1 + unit(rng));
    const Eigen::Vector3d direction(unit(rng), unit(rng), unit(rng));
    const double aspect = 1.0 + 0.8 * unit(rng);
    const Camera camera = FrameBox(lo, hi, direction, aspect);
    ASSERT_TRUE(IsValid(camera));
    const int w = static_cast<int>(480 * aspect), h = 480;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
      const std::optional<Eigen::Vector3d> p = ProjectToPixel(camera, w, h, corner);
      ASSERT_TRUE(p);
      EXPECT_GE(p->x(), 0);
      EXPECT_LE(p->x(), w);
      EXPECT_GE(p->y(), 0);
      EXPECT_LE(p->y(), h);
    }
  }
}

}  // namespace
}  // namespace reach
