// X-ray ghosts only where something nearer hides the item; then the
// translucent items in the order drawn. Colour blends, alpha accumulates
// coverage (premultiplied, for the read-back pass's composite). Blending
// stays on for the overlay and the composite.
#include "render_pass.h"

namespace reach::render_detail {

void TranslucentPass(RendererCore& m, Frame& frame) {
  if (!frame.any_items) return;
  gl::Api& gl = m.gl;
  long* triangles = &frame.triangles;
  gl.FrontFace(GL_CW);
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.DepthMask(GL_FALSE);
  gl.DepthFunc(GL_GREATER);
  for (const Program& p : m.lit_programs) {
    gl.UseProgram(p.id);
    gl.Uniform1f(p.opacity_scale, kXRayOpacity);
  }
  for (const MeshDraw& draw : m.draws) {
    if (draw.x_ray) m.DrawMeshItem(draw, false, triangles);
  }
  for (int s = 0; s < kShapeCount; ++s) {
    m.DrawInstances(static_cast<Shape>(s), kXRay, m.lit_programs[kInstancedVariant], triangles);
  }
  for (const Program& p : m.lit_programs) {
    gl.UseProgram(p.id);
    gl.Uniform1f(p.opacity_scale, 1.0f);
  }
  gl.DepthFunc(GL_LESS);
  for (const MeshDraw& draw : m.draws) {
    if (draw.color[3] < 1) m.DrawMeshItem(draw, false, triangles);
  }
  for (int s = 0; s < kShapeCount; ++s) {
    m.DrawInstances(static_cast<Shape>(s), kTranslucent, m.lit_programs[kInstancedVariant], triangles);
  }
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_CLIP_DISTANCE0);
  for (const Program& p : m.lit_programs) {
    gl.UseProgram(p.id);
    gl.Uniform4f(p.clip_plane, 0, 0, 0, 1);
  }
}

}  // namespace reach::render_detail
