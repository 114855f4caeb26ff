// The multisampled layer resolved over the floor and sky (premultiplied
// "over"), then the image read back, rows top first.
#include "render_pass.h"

namespace reach::render_detail {
namespace {

void ResolveLayer(RendererCore& m) {
  gl::Api& gl = m.gl;
  gl.BindFramebuffer(GL_FRAMEBUFFER, m.resolve_fbo);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.UseProgram(m.composite.id);
  gl.Uniform1i(m.composite.samples, m.info.samples);
  gl.ActiveTexture(GL_TEXTURE2);
  gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, m.msaa_color);
  gl.BindVertexArray(m.empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  gl.ActiveTexture(GL_TEXTURE0);
}

}  // namespace

void ReadBackPass(RendererCore& m, Frame& frame) {
  gl::Api& gl = m.gl;
  if (frame.any_items) {
    if (frame.layered) ResolveLayer(m);
    gl.Disable(GL_BLEND);
  }
  gl.BindVertexArray(0);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m.resolve_fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  frame.image->Resize(frame.width, frame.height);
  gl.ReadPixels(0, 0, frame.width, frame.height, GL_RGB, GL_UNSIGNED_BYTE, frame.image->rgb.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace reach::render_detail
