// The floor, the sky and the opaque items. With multisampling the floor and
// sky (most of the image, but no edges that need it) go at one sample per
// pixel straight into the read-back target and the items into the
// multisampled layer, which the read-back pass resolves over them: a
// software rasteriser pays for every sample it writes. The layer is clipped
// at the floor, which would hide what lies below it. Without multisampling
// everything goes into the target, items first so that the depth test
// spares the floor and sky the pixels they cover.
#include "render_pass.h"

namespace reach::render_detail {
namespace {

// The sky on the far plane, where nothing nearer is.
void DrawBackground(RendererCore& m, const Frame& f) {
  gl::Api& gl = m.gl;
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.DepthMask(GL_FALSE);
  gl.Disable(GL_CULL_FACE);
  gl.UseProgram(m.background.id);
  gl.UniformMatrix3fv(m.background.ray, 1, GL_FALSE, f.ray);
  gl.Uniform3f(m.background.zenith, m.lighting.zenith.x(), m.lighting.zenith.y(),
               m.lighting.zenith.z());
  gl.Uniform3f(m.background.horizon, m.lighting.horizon.x(), m.lighting.horizon.y(),
               m.lighting.horizon.z());
  gl.BindVertexArray(m.empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.DepthMask(GL_TRUE);
  gl.DepthFunc(GL_LESS);
}

// The target cleared for the frame, the programs given its matrices.
void BeginTarget(RendererCore& m, const Frame& f) {
  gl::Api& gl = m.gl;
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, m.shadow_texture);
  for (int v = 0; v < kVariantCount; ++v) {
    m.SetFrameUniforms(m.lit_programs[v], f.view_proj, f.light_view_proj_f, f.shadows);
  }
  m.SetFrameUniforms(m.floor_program, f.view_proj, f.light_view_proj_f, f.shadows);
  gl.Disable(GL_BLEND);
  gl.FrontFace(GL_CW);
  gl.CullFace(GL_BACK);
  gl.BindFramebuffer(GL_FRAMEBUFFER, m.resolve_fbo);
  gl.Viewport(0, 0, f.width, f.height);
  gl.DepthMask(GL_TRUE);
  gl.ClearDepth(1.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);  // the sky covers every pixel left
}

void DrawOpaqueItems(RendererCore& m, Frame& f) {
  gl::Api& gl = m.gl;
  if (f.layered) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, m.msaa_fbo);
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (f.floor_in_target) {
      const float height = static_cast<float>(m.floor.height);
      for (const Program& p : m.lit_programs) {
        gl.UseProgram(p.id);
        gl.Uniform4f(p.clip_plane, 0, 1, 0, -height);
      }
      gl.Enable(GL_CLIP_DISTANCE0);
    }
  }
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  for (const MeshDraw& draw : m.draws) {
    if (draw.color[3] >= 1) m.DrawMeshItem(draw, false, &f.triangles);
  }
  for (int s = 0; s < kShapeCount; ++s) {
    m.DrawInstances(static_cast<Shape>(s), kOpaqueCast, m.lit_programs[kInstancedVariant], &f.triangles);
    m.DrawInstances(static_cast<Shape>(s), kOpaque, m.lit_programs[kInstancedVariant], &f.triangles);
  }
}

}  // namespace

void OpaquePass(RendererCore& m, Frame& frame) {
  BeginTarget(m, frame);
  if (frame.layered) {
    if (frame.floor_in_target) m.DrawFloor(&frame.triangles);
    DrawBackground(m, frame);
  }
  if (frame.any_items) DrawOpaqueItems(m, frame);
  if (!frame.layered) {
    if (frame.floor_in_target) m.DrawFloor(&frame.triangles);
    DrawBackground(m, frame);
  } else if (frame.floor_visible && !frame.floor_in_target && frame.any_items) {
    m.DrawFloor(&frame.triangles);  // seen from below: it hides items, so it goes into their layer
  }
}

}  // namespace reach::render_detail
