// Helpers shared by the render tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "reach/render/image.h"
#include "reach/render/renderer.h"
#include "support/temp_path.h"

namespace reach::test {

// A renderer, or nullptr after recording a failure that carries the
// reason: on this machine kind EGL must work, so no EGL fails the test
// instead of skipping it.
inline std::unique_ptr<Renderer> MakeRenderer(const RendererOptions& options) {
  try {
    return std::make_unique<Renderer>(options);
  } catch (const RenderError& e) {
    ADD_FAILURE() << "headless EGL rendering could not start: " << e.what();
    return nullptr;
  }
}

inline RendererOptions SmallOptions(int width = 320, int height = 240) {
  RendererOptions options;
  options.width = width;
  options.height = height;
  options.shadow_map_size = 1024;
  return options;
}

using reach::testing::TempPath;

// Saturated red: well apart from the grey/blue background and floor.
inline bool IsRed(const uint8_t* p) { return p[0] > 90 && p[0] - std::max(p[1], p[2]) > 50; }

// The red pixels of an image: how many, their centroid and bounding box
// (pixel centres, px from the top left).
struct RedPixels {
  long count = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
};

inline RedPixels FindRed(const Image& image) {
  RedPixels red;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!IsRed(image.pixel(x, y))) continue;
      const Eigen::Vector2d centre(x + 0.5, y + 0.5);
      ++red.count;
      red.centroid += centre;
      red.lo = red.lo.cwiseMin(centre);
      red.hi = red.hi.cwiseMax(centre);
    }
  }
  if (red.count > 0) red.centroid /= static_cast<double>(red.count);
  return red;
}

}  // namespace reach::test
