// The shadow map: the light's depth of the casters, drawn only in the
// rectangle of the map they cover (receivers outside it are lit without a
// lookup; no casters, no map).
#include <algorithm>
#include <cmath>
#include <limits>

#include "render_pass.h"

namespace reach::render_detail {
namespace {

struct ShadowRect {
  Eigen::Vector2d lo, hi;  // the lookup rectangle, texels
  int scissor[4] = {0, 0, 0, 0};  // the drawn one, with room for the filter's footprint
};

// The rectangle of the map (NDC of the light) the casters cover.
void CastersCover(const RendererCore& m, const Frame& f, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  Eigen::Vector2d cast_lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d cast_hi = -cast_lo;
  const double light_scale = f.light_valid ? 1 / m.lighting.shadow_radius : 0;
  auto cover = [&](const Eigen::Vector3d& centre, double radius) {
    const Eigen::Vector2d c = (f.light_view_proj * centre.homogeneous()).head<2>();
    cast_lo = cast_lo.cwiseMin(c - Eigen::Vector2d::Constant(radius * light_scale));
    cast_hi = cast_hi.cwiseMax(c + Eigen::Vector2d::Constant(radius * light_scale));
  };
  for (const MeshDraw& draw : m.draws) {
    if (draw.casts_shadow && draw.lo.allFinite() && draw.hi.allFinite()) {
      cover(0.5 * (draw.lo + draw.hi), 0.5 * (draw.hi - draw.lo).norm());
    }
  }
  for (int s = 0; s < kShapeCount; ++s) {
    for (const Instance& i : m.instances[s][kOpaqueCast]) {
      const Eigen::Vector3d centre(i.rows[0][2] * i.scale[2] * kShapeBoundZ[s] + i.rows[0][3],
                                   i.rows[1][2] * i.scale[2] * kShapeBoundZ[s] + i.rows[1][3],
                                   i.rows[2][2] * i.scale[2] * kShapeBoundZ[s] + i.rows[2][3]);
      cover(centre, kShapeBoundRadius[s] * std::max({i.scale[0], i.scale[1], i.scale[2]}));
    }
  }
  *lo = cast_lo;
  *hi = cast_hi;
}

// Decides whether the frame has shadows, and where in the map.
ShadowRect PlaceShadows(RendererCore& m, Frame& f) {
  Eigen::Vector2d cast_lo, cast_hi;
  CastersCover(m, f, &cast_lo, &cast_hi);
  const int map_size = m.info.shadow_map_size;
  ShadowRect r;
  r.lo = ((cast_lo.array() + 1) * 0.5 * map_size).max(0.0).matrix();
  r.hi = ((cast_hi.array() + 1) * 0.5 * map_size).min(static_cast<double>(map_size)).matrix();
  f.shadows = map_size > 0 && m.lighting.shadows && f.light_valid && (r.hi - r.lo).minCoeff() > 0;
  if (f.shadows) {
    const int x0 = std::max(0, static_cast<int>(std::floor(r.lo.x())) - 3);
    const int y0 = std::max(0, static_cast<int>(std::floor(r.lo.y())) - 3);
    const int x1 = std::min(map_size, static_cast<int>(std::ceil(r.hi.x())) + 3);
    const int y1 = std::min(map_size, static_cast<int>(std::ceil(r.hi.y())) + 3);
    r.scissor[0] = x0;
    r.scissor[1] = y0;
    r.scissor[2] = x1 - x0;
    r.scissor[3] = y1 - y0;
  }
  m.shadow_rect = {static_cast<float>(r.lo.x() / std::max(map_size, 1)),
                   static_cast<float>(r.lo.y() / std::max(map_size, 1)),
                   static_cast<float>(r.hi.x() / std::max(map_size, 1)),
                   static_cast<float>(r.hi.y() / std::max(map_size, 1))};
  return r;
}

}  // namespace

void ShadowPass(RendererCore& m, Frame& frame) {
  const ShadowRect rect = PlaceShadows(m, frame);
  if (!frame.shadows) return;
  gl::Api& gl = m.gl;
  const float* lvp = frame.light_view_proj_f;
  gl.BindFramebuffer(GL_FRAMEBUFFER, m.shadow_fbo);
  gl.Viewport(0, 0, m.info.shadow_map_size, m.info.shadow_map_size);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.ClearDepth(1.0);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(rect.scissor[0], rect.scissor[1], rect.scissor[2], rect.scissor[3]);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_CLAMP);  // casters nearer the sun than the map's range still cast
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(1.5f, 4.0f);
  gl.FrontFace(GL_CCW);
  gl.CullFace(GL_BACK);
  for (int v = 0; v < kVariantCount; ++v) {
    gl.UseProgram(m.depth_programs[v].id);
    gl.UniformMatrix4fv(m.depth_programs[v].view_proj, 1, GL_FALSE, lvp);
    gl.UniformMatrix4fv(m.depth_programs[v].light_view_proj, 1, GL_FALSE, lvp);
    gl.Uniform1f(m.depth_programs[v].shadow_normal_offset, 0.0f);
  }
  for (const MeshDraw& draw : m.draws) {
    if (draw.casts_shadow) m.DrawMeshItem(draw, true, nullptr);
  }
  for (int s = 0; s < kShapeCount; ++s) {
    m.DrawInstances(static_cast<Shape>(s), kOpaqueCast, m.depth_programs[kInstancedVariant], nullptr);
  }
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.Disable(GL_DEPTH_CLAMP);
  gl.Disable(GL_SCISSOR_TEST);
}

}  // namespace reach::render_detail
