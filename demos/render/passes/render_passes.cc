#include "render_pass.h"

namespace reach::render_detail {

std::span<const RenderPass> RenderPasses() {
  static constexpr RenderPass kPasses[] = {
#define REACH_RENDER_PASS(name, function) {name, function},
#include "render_passes.def"
#undef REACH_RENDER_PASS
  };
  return kPasses;
}

}  // namespace reach::render_detail
