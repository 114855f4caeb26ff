// Helpers shared by the render tests.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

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

}  // namespace reach::test
