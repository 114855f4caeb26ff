// The frame's data to the GPU (every instance in one buffer, the bone rows
// in their buffer texture) and what the other passes share: the camera's
// and the light's projections, the sky's view rays, which targets the floor
// and the items go into.
#include <algorithm>
#include <cmath>

#include "render_pass.h"

namespace reach::render_detail {
namespace {

Eigen::Matrix4d OrthoLight(const Lighting& lighting, bool* valid) {
  Eigen::Vector3d to_light = lighting.to_light;
  const double radius = lighting.shadow_radius;
  *valid = to_light.allFinite() && to_light.norm() > 1e-9 && lighting.shadow_centre.allFinite() &&
           std::isfinite(radius) && radius > 0;
  if (!*valid) return Eigen::Matrix4d::Identity();
  to_light.normalize();
  Camera light;
  light.target = lighting.shadow_centre;
  light.eye = lighting.shadow_centre + 2 * radius * to_light;
  light.up = std::abs(to_light.y()) < 0.99 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  // Box [-r, r]^2 across, depth from r to 3r in front of the light's eye.
  ortho(0, 0) = 1 / radius;
  ortho(1, 1) = 1 / radius;
  ortho(2, 2) = -1 / radius;
  ortho(2, 3) = -2;
  return ortho * ViewMatrix(light);
}

void UploadBuffers(RendererCore& m) {
  gl::Api& gl = m.gl;
  m.staging.clear();
  for (int s = 0; s < kShapeCount; ++s) {
    for (int l = 0; l < kListCount; ++l) {
      m.instance_offset[s][l] = m.staging.size();
      m.staging.insert(m.staging.end(), m.instances[s][l].begin(), m.instances[s][l].end());
    }
  }
  gl.BindBuffer(GL_ARRAY_BUFFER, m.instance_vbo);
  const size_t instance_bytes = m.staging.size() * sizeof(Instance);
  if (instance_bytes > m.instance_capacity) {
    m.instance_capacity = std::max<size_t>(instance_bytes * 2, 4096);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.instance_capacity), nullptr, GL_STREAM_DRAW);
  }
  if (instance_bytes > 0) {
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(instance_bytes), m.staging.data());
  }
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  const size_t bone_bytes = m.bone_rows.size() * sizeof(float);
  if (bone_bytes > 0) {
    gl.BindBuffer(GL_TEXTURE_BUFFER, m.bone_buffer);
    if (bone_bytes > m.bone_capacity) {
      m.bone_capacity = bone_bytes * 2;
      gl.BufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(m.bone_capacity), nullptr, GL_STREAM_DRAW);
    }
    gl.BufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(bone_bytes), m.bone_rows.data());
    gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
  }
}

void SetUpFrame(const RendererCore& m, Frame& f) {
  const int w = m.options.width, h = m.options.height;
  f.width = w;
  f.height = h;
  // Flip y so that rows read back top first (no copy to flip them);
  // this turns the winding, hence the clockwise front faces of the passes.
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1;
  const Eigen::Matrix4d view_proj =
      flip * ProjectionMatrix(m.camera, static_cast<double>(w) / h) * ViewMatrix(m.camera);
  f.light_view_proj = OrthoLight(m.lighting, &f.light_valid);
  ToFloat16(view_proj, f.view_proj);
  ToFloat16(f.light_view_proj, f.light_view_proj_f);

  f.layered = m.info.samples > 0;
  f.floor_visible = m.camera_valid && m.FloorDrawable();
  f.floor_in_target = f.floor_visible && (!f.layered || m.camera.eye.y() > m.floor.height);
  f.any_items = !m.draws.empty() || !m.overlay.empty();
  for (const auto& per_shape : m.instances) {
    for (const auto& list : per_shape) f.any_items = f.any_items || !list.empty();
  }

  // NDC (x, y, 1) to the world view ray: y negated for the flip, z = -1
  // ahead of the camera.
  const double ty = std::tan(m.camera.fov_y / 2), tx = ty * w / h;
  const Eigen::Matrix3d ray = ViewMatrix(m.camera).topLeftCorner<3, 3>().transpose() *
                              Eigen::Vector3d(tx, -ty, -1).asDiagonal();
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) f.ray[c * 3 + r] = static_cast<float>(ray(r, c));
  }
}

}  // namespace

void UploadPass(RendererCore& m, Frame& frame) {
  UploadBuffers(m);
  SetUpFrame(m, frame);
  gl::Api& gl = m.gl;
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_BUFFER, m.bone_texture);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace reach::render_detail
