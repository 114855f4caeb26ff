// A frame is drawn by passes that Renderer::EndFrame runs in order: each a
// function in its own file under passes/, registered by one line in
// render_passes.def. The upload pass fills the Frame the others read.
#pragma once

#include <span>

#include <Eigen/Core>

#include "reach/render/image.h"
#include "renderer_impl.h"

namespace reach::render_detail {

// What the passes of one frame share.
struct Frame {
  Image* image = nullptr;  // the read-back target
  int width = 0, height = 0;  // px
  float view_proj[16] = {};   // camera, column-major, y flipped (rows read back top first)
  bool light_valid = false;   // the lighting gives a shadow projection
  Eigen::Matrix4d light_view_proj = Eigen::Matrix4d::Identity();
  float light_view_proj_f[16] = {};
  float ray[9] = {};  // NDC (x, y, 1) to the world view ray, column-major: the sky's
  bool shadows = false;  // the shadow map holds this frame's casters
  // With multisampling the items go into a multisampled layer resolved over
  // the floor and sky, which are drawn at one sample straight into the target.
  bool layered = false;
  bool floor_visible = false;
  bool floor_in_target = false;  // drawn in the target (else, seen from below, in the layer)
  bool any_items = false;        // meshes, instances or overlay recorded
  long triangles = 0;            // drawn so far
};

using RenderPassFunction = void (*)(RendererCore& core, Frame& frame);
struct RenderPass {
  const char* name;
  RenderPassFunction run;
};

#define REACH_RENDER_PASS(name, function) void function(RendererCore& core, Frame& frame);
#include "render_passes.def"
#undef REACH_RENDER_PASS

// Every pass, in the order they run.
std::span<const RenderPass> RenderPasses();

}  // namespace reach::render_detail
