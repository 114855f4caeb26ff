// SceneView (demos/reach/scene_view.h), the drawing of a running scene that
// `reach run` and the figure demos share, checked on rendered pixels: the
// character's pixels lie where its projected bounding box says, a frame is
// not blank, the overlays appear at the target, and a frame matches its
// golden image. Needs headless EGL (Mesa llvmpipe); no EGL is a failure
// with the reason, as in reach_render_tests.
#ifdef REACH_WITH_RENDER

#include "scene_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include "reach/render/camera.h"
#include "reach/render/renderer.h"
#include "reach/scene/scene.h"

namespace reach::cli {
namespace {

constexpr int kWidth = 160, kHeight = 120;

std::shared_ptr<const Scene> LoadFigure11() {
  return std::make_shared<const Scene>(LoadScene(std::string(REACH_SOURCE_DIR) + "/resources/scenes/figure11.xml"));
}

std::unique_ptr<Renderer> MakeRenderer(int samples) {
  RendererOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.samples = samples;
  options.device = RenderDevice::kSoftware;
  options.shadow_map_size = 1024;
  return std::make_unique<Renderer>(options);
}

// Pixels whose largest channel difference exceeds `threshold`.
std::vector<bool> DiffMask(const Image& a, const Image& b, int threshold) {
  std::vector<bool> mask(static_cast<size_t>(a.width) * static_cast<size_t>(a.height), false);
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a.pixel(x, y)[k] - b.pixel(x, y)[k]));
      mask[static_cast<size_t>(y) * static_cast<size_t>(a.width) + static_cast<size_t>(x)] = d > threshold;
    }
  }
  return mask;
}

SceneViewOptions NoOverlays() {
  SceneViewOptions o;
  o.targets = o.trails = o.orbits = o.contacts = o.hud = false;
  return o;
}

TEST(SceneView, CharacterPixelsLieInItsProjectedBounds) {
  const std::shared_ptr<const Scene> scene = LoadFigure11();
  std::unique_ptr<Renderer> renderer = MakeRenderer(0);
  SceneViewOptions without = NoOverlays();
  without.characters = false;
  SceneView with_character(renderer.get(), *scene, NoOverlays());
  SceneView background(renderer.get(), *scene, without);
  Lighting lighting = renderer->lighting();
  lighting.shadows = false;  // a shadow lies outside the body's box
  renderer->SetLighting(lighting);
  SceneRun run(scene);
  const Camera camera = SceneCamera(*scene);
  Image a, b;
  for (int step = 0; step <= 40; step += 20) {
    SCOPED_TRACE("after " + std::to_string(step) + " steps");
    for (int i = 0; i < 20 && step > 0; ++i) run.Step(1.0 / 30);
    with_character.Render(run, camera, &a);
    background.Render(run, camera, &b);
    Eigen::Vector3d lo, hi;
    CharacterBounds(run, 0, &lo, &hi);
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                              (corner & 4) ? hi.z() : lo.z());
      const std::optional<Eigen::Vector3d> px = ProjectToPixel(camera, kWidth, kHeight, p);
      ASSERT_TRUE(px.has_value());
      x0 = std::min(x0, px->x());
      x1 = std::max(x1, px->x());
      y0 = std::min(y0, px->y());
      y1 = std::max(y1, px->y());
    }
    const std::vector<bool> mask = DiffMask(a, b, 12);
    int inside = 0, outside = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        if (!mask[static_cast<size_t>(y * kWidth + x)]) continue;
        const bool in = x + 1 >= x0 - 1 && x <= x1 + 1 && y + 1 >= y0 - 1 && y <= y1 + 1;
        (in ? inside : outside) += 1;
        if (!in) ADD_FAILURE() << "pixel (" << x << ", " << y << ") differs outside the box";
      }
    }
    const double box_area = std::max(1.0, (x1 - x0) * (y1 - y0));
    EXPECT_EQ(outside, 0) << "character pixels outside its projected box [" << x0 << ", " << x1 << "] x ["
                          << y0 << ", " << y1 << "]";
    // A standing body fills a good part of its box (a capsule figure: about a third).
    EXPECT_GT(inside, 0.15 * box_area) << inside << " pixels in a box of " << box_area;
  }
}

TEST(SceneView, FrameIsNotBlankAndMatchesItsGolden) {
  const std::shared_ptr<const Scene> scene = LoadFigure11();
  std::unique_ptr<Renderer> renderer = MakeRenderer(4);
  SceneView view(renderer.get(), *scene);
  SceneRun run(scene);
  for (int i = 0; i < 30; ++i) {
    run.Step(1.0 / 30);
    view.Observe(run);
  }
  Image image;
  view.Render(run, SceneCamera(*scene), &image);
  // Not blank: many distinct colours and a wide spread of brightness.
  int darkest = 255, brightest = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.pixel(x, y);
      const int v = (p[0] + p[1] + p[2]) / 3;
      darkest = std::min(darkest, v);
      brightest = std::max(brightest, v);
    }
  }
  EXPECT_GT(brightest - darkest, 100);
  const std::string golden = std::string(REACH_SOURCE_DIR) + "/tests/demos/data/figure11_frame30_160x120.png";
  if (std::getenv("REACH_UPDATE_GOLDEN") != nullptr) {
    WritePng(image, golden);
    GTEST_SKIP() << "wrote " << golden;
  }
  const ImageDifference d = CompareImages(image, ReadPng(golden), 32);
  // llvmpipe is deterministic on one machine; the tolerance absorbs another
  // LLVM's rounding, not a changed picture.
  EXPECT_LT(d.mean_abs, 3.0) << "regenerate with REACH_UPDATE_GOLDEN=1 if the change is intended";
  EXPECT_LT(d.fraction_over, 0.02);
}

TEST(SceneView, TargetOverlayIsDrawnAtTheTarget) {
  const std::shared_ptr<const Scene> scene = LoadFigure11();
  std::unique_ptr<Renderer> renderer = MakeRenderer(0);
  SceneViewOptions targets_only = NoOverlays();
  targets_only.targets = true;
  SceneView with_target(renderer.get(), *scene, targets_only);
  SceneView plain(renderer.get(), *scene, NoOverlays());
  SceneRun run(scene);
  for (int i = 0; i < 12; ++i) run.Step(1.0 / 30);  // the first task started at 0.2 s
  const std::optional<HandGoal> goal = GetHandGoal(run.world(), run.entity(0), Hand::kRight);
  ASSERT_TRUE(goal && goal->active);
  const Camera camera = SceneCamera(*scene);
  Image a, b;
  with_target.Render(run, camera, &a);
  plain.Render(run, camera, &b);
  const std::optional<Eigen::Vector3d> px =
      ProjectToPixel(camera, kWidth, kHeight, goal->target.position_ws);
  ASSERT_TRUE(px.has_value());
  const std::vector<bool> mask = DiffMask(a, b, 24);
  int near = 0;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = static_cast<int>(px->x()) + dx, y = static_cast<int>(px->y()) + dy;
      if (x >= 0 && y >= 0 && x < kWidth && y < kHeight && mask[static_cast<size_t>(y * kWidth + x)]) ++near;
    }
  }
  EXPECT_GT(near, 5) << "no target marker around pixel (" << px->x() << ", " << px->y() << ")";
}

}  // namespace
}  // namespace reach::cli

#endif  // REACH_WITH_RENDER
