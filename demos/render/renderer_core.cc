// The renderer's setup and GL objects (programs, framebuffers, meshes), and
// the drawing helpers the passes share: mesh items, instanced shapes, the
// floor, the 2D overlay.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>

#include "renderer_impl.h"

namespace reach::render_detail {

RendererCore::RendererCore(const RendererOptions& o) : options(o) {
  if (options.width <= 0 || options.height <= 0) {
    throw RenderError("renderer size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) + " must be positive");
  }
  egl = std::make_unique<EglContext>(options.device);
  const std::string missing = gl::LoadApi(eglGetProcAddress, &gl);
  if (!missing.empty()) {
    throw RenderError("the OpenGL driver lacks entry points of OpenGL 3.3 core: " + missing);
  }
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  auto string = [this](GLenum name) {
    const GLubyte* s = gl.GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  info.platform = egl->platform();
  info.vendor = string(GL_VENDOR);
  info.renderer = string(GL_RENDERER);
  info.version = string(GL_VERSION);
  if (major * 10 + minor < 33) {
    throw RenderError("OpenGL " + info.version + " (" + info.renderer + ") is older than 3.3 core");
  }
  GLint max_size = 0, max_samples = 0;
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  gl.GetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texture_buffer_texels);
  if (options.width > max_size || options.height > max_size) {
    throw RenderError("renderer size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) + " exceeds the driver's " +
                      std::to_string(max_size) + " px");
  }
  info.samples = options.samples > 1 ? std::min(options.samples, static_cast<int>(max_samples)) : 0;
  if (info.samples == 1) info.samples = 0;
  GLint max_texture = 0;
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  info.shadow_map_size = std::clamp(options.shadow_map_size, 0, static_cast<int>(max_texture));

  CreateFramebuffers();

  const std::string lit_fragment = std::string(kLitFragment) + kShadowFunctions + kLitMain;
  for (int v = 0; v < kVariantCount; ++v) {
    const char* define = v == kMeshVariant ? "#define MESH\n"
                         : v == kInstancedVariant ? "#define INSTANCED\n"
                                                  : "#define MESH\n#define SKINNED\n";
    lit_programs[v] = Link(kLitVertex, lit_fragment.c_str(), define, "lit");
    depth_programs[v] = Link(kLitVertex, kDepthFragment, define, "depth");
  }
  const std::string floor_fragment = std::string(kFloorFragment) + kShadowFunctions + kFloorMain;
  floor_program = Link(kFloorVertex, floor_fragment.c_str(), "", "floor");
  background = Link(kBackgroundVertex, kBackgroundFragment, "", "background");
  composite = Link(kCompositeVertex, kCompositeFragment, "", "composite");
  overlay_program = Link(kOverlayVertex, kOverlayFragment, "", "overlay");
  gl.GenVertexArrays(1, &overlay_vao);
  gl.GenBuffers(1, &overlay_vbo);
  gl.BindVertexArray(overlay_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
  gl.EnableVertexAttribArray(kPosition);
  gl.VertexAttribPointer(kPosition, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                         reinterpret_cast<const void*>(offsetof(OverlayVertex, position)));
  gl.EnableVertexAttribArray(kColor);
  gl.VertexAttribPointer(kColor, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                         reinterpret_cast<const void*>(offsetof(OverlayVertex, color)));
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);

  shapes[kBox] = Upload(MakeBoxMesh(Eigen::Vector3d::Ones()), nullptr);
  shapes[kSphere] = Upload(MakeSphereMesh(1, 24, 12), nullptr);
  shapes[kSphereLow] = Upload(MakeSphereMesh(1, 10, 5), nullptr);
  shapes[kCylinder] = Upload(MakeCylinderMesh(1, 1, 16), nullptr);
  MeshData tube = MakeCylinderMesh(1, 1, 10);
  tube.indices.resize(10 * 6);  // the side only: the caps come after it
  shapes[kTube] = Upload(tube, nullptr);
  shapes[kCone] = Upload(MakeConeMesh(1, 1, 20), nullptr);
  gl.GenBuffers(1, &instance_vbo);
  for (GpuMesh& shape : shapes) AddInstanceAttributes(&shape);

  MeshData quad;
  quad.positions = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
  quad.normals.assign(4, Eigen::Vector3d::UnitY());
  quad.indices = {0, 2, 1, 0, 3, 2};
  quad.double_sided = true;
  floor_mesh = Upload(quad, nullptr);

  gl.GenVertexArrays(1, &empty_vao);
  gl.GenBuffers(1, &bone_buffer);
  gl.BindBuffer(GL_TEXTURE_BUFFER, bone_buffer);
  bone_capacity = 64 * 12 * sizeof(float);
  gl.BufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(bone_capacity), nullptr, GL_STREAM_DRAW);
  gl.GenTextures(1, &bone_texture);
  gl.BindTexture(GL_TEXTURE_BUFFER, bone_texture);
  gl.TexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, bone_buffer);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
  Check("renderer setup");
}

RendererCore::~RendererCore() {
  if (!egl) return;
  try {
    egl->MakeCurrent();
  } catch (const RenderError&) {
    return;  // the context goes with its objects
  }
  auto free_mesh = [this](GpuMesh& m) {
    if (m.vao) gl.DeleteVertexArrays(1, &m.vao);
    GLuint buffers[3] = {m.vbo, m.ibo, m.skin_vbo};
    gl.DeleteBuffers(3, buffers);
    m = GpuMesh();
  };
  for (GpuMesh& m : shapes) free_mesh(m);
  for (GpuMesh& m : meshes) free_mesh(m);
  for (GpuMesh& m : skinned) free_mesh(m);
  free_mesh(floor_mesh);
  for (int v = 0; v < kVariantCount; ++v) {
    gl.DeleteProgram(lit_programs[v].id);
    gl.DeleteProgram(depth_programs[v].id);
  }
  gl.DeleteProgram(floor_program.id);
  gl.DeleteProgram(background.id);
  gl.DeleteProgram(composite.id);
  gl.DeleteProgram(overlay_program.id);
  gl.DeleteVertexArrays(1, &overlay_vao);
  gl.DeleteBuffers(1, &overlay_vbo);
  GLuint framebuffers[3] = {msaa_fbo, resolve_fbo, shadow_fbo};
  gl.DeleteFramebuffers(3, framebuffers);
  GLuint renderbuffers[3] = {msaa_depth, resolve_color, resolve_depth};
  gl.DeleteRenderbuffers(3, renderbuffers);
  GLuint textures[3] = {shadow_texture, bone_texture, msaa_color};
  gl.DeleteTextures(3, textures);
  GLuint buffers[2] = {instance_vbo, bone_buffer};
  gl.DeleteBuffers(2, buffers);
  gl.DeleteVertexArrays(1, &empty_vao);
}

void RendererCore::Check(const char* where) {
  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR) {
    // Drain the rest so that the next check reports fresh errors only.
    while (gl.GetError() != GL_NO_ERROR) {
    }
    throw RenderError(std::string("OpenGL error ") + gl::ErrorName(error) + " in " + where + " (" +
                      info.renderer + ")");
  }
}

GLuint RendererCore::Compile(GLenum type, const std::string& source, const char* name) {
  const GLuint shader = gl.CreateShader(type);
  const char* text = source.c_str();
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl.GetShaderInfoLog(shader, sizeof(log), nullptr, log);
    gl.DeleteShader(shader);
    throw RenderError(std::string("the ") + name + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                      " shader does not compile on " + info.renderer + ": " + log);
  }
  return shader;
}

Program RendererCore::Link(const char* vertex, const char* fragment, const std::string& defines,
                             const char* name) {
  const std::string header = "#version 330 core\n" + defines;
  const GLuint vs = Compile(GL_VERTEX_SHADER, header + vertex, name);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, header + fragment, name);
  Program p;
  p.id = gl.CreateProgram();
  gl.AttachShader(p.id, vs);
  gl.AttachShader(p.id, fs);
  gl.LinkProgram(p.id);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(p.id, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl.GetProgramInfoLog(p.id, sizeof(log), nullptr, log);
    gl.DeleteProgram(p.id);
    throw RenderError(std::string("the ") + name + " shaders do not link on " + info.renderer + ": " + log);
  }
  auto at = [&](const char* uniform) { return gl.GetUniformLocation(p.id, uniform); };
  p.view_proj = at("u_view_proj");
  p.light_view_proj = at("u_light_view_proj");
  p.shadow_normal_offset = at("u_shadow_normal_offset");
  p.model = at("u_model");
  p.color = at("u_color");
  p.lit = at("u_lit");
  p.bones = at("u_bones");
  p.bone_base = at("u_bone_base");
  p.eye = at("u_eye");
  p.to_light = at("u_to_light");
  p.sun = at("u_sun");
  p.sky = at("u_sky");
  p.ground = at("u_ground");
  p.horizon = at("u_horizon");
  p.shadow_map = at("u_shadow_map");
  p.shadows = at("u_shadows");
  p.shadow_texel = at("u_shadow_texel");
  p.opacity_scale = at("u_opacity_scale");
  p.double_sided = at("u_double_sided");
  p.specular = at("u_specular");
  p.floor_a = at("u_floor_a");
  p.floor_b = at("u_floor_b");
  p.floor_cell = at("u_floor_cell");
  p.floor_centre = at("u_floor_centre");
  p.floor_fade = at("u_floor_fade");
  p.ray = at("u_ray");
  p.clip_plane = at("u_clip_plane");
  p.shadow_rect = at("u_shadow_rect");
  p.layer = at("u_layer");
  p.samples = at("u_samples");
  p.zenith = at("u_zenith");
  p.viewport = at("u_viewport");
  gl.UseProgram(p.id);
  if (p.shadow_map >= 0) gl.Uniform1i(p.shadow_map, 0);
  if (p.bones >= 0) gl.Uniform1i(p.bones, 1);
  if (p.layer >= 0) gl.Uniform1i(p.layer, 2);
  if (p.clip_plane >= 0) gl.Uniform4f(p.clip_plane, 0, 0, 0, 1);
  gl.UseProgram(0);
  return p;
}

void RendererCore::CreateFramebuffers() {
  const GLsizei w = options.width, h = options.height;
  auto complete = [this](const char* which) {
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      char code[16];
      std::snprintf(code, sizeof(code), "0x%x", status);
      throw RenderError(std::string("the ") + which + " framebuffer is incomplete (status " + code +
                        ") on " + info.renderer);
    }
  };
  // The single-sample target, read back: the floor and sky are drawn into
  // it, and the multisampled item layer is resolved over them.
  gl.GenFramebuffers(1, &resolve_fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  gl.GenRenderbuffers(1, &resolve_color);
  gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_color);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color);
  gl.GenRenderbuffers(1, &resolve_depth);
  gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_depth);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, resolve_depth);
  complete("resolve");
  if (info.samples > 0) {
    gl.GenFramebuffers(1, &msaa_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    gl.GenTextures(1, &msaa_color);
    gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, msaa_color);
    gl.TexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, info.samples, GL_RGBA8, w, h, GL_TRUE);
    gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                            msaa_color, 0);
    gl.GenRenderbuffers(1, &msaa_depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, info.samples, GL_DEPTH_COMPONENT24, w, h);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
    complete("multisample");
  }
  // The shadow map (1x1 when shadows are off, so that the sampler always has a depth texture).
  const GLsizei s = std::max(info.shadow_map_size, 1);
  gl.GenTextures(1, &shadow_texture);
  gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, s, s, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT,
                nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1, 1, 1, 1};
  gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl.GenFramebuffers(1, &shadow_fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
  gl.DrawBuffer(GL_NONE);
  gl.ReadBuffer(GL_NONE);
  complete("shadow");
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  Check("framebuffer setup");
}

GpuMesh RendererCore::Upload(const MeshData& mesh, const SkinnedMeshData* skin) {
  std::vector<Vertex> vertices(mesh.positions.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    Vertex& v = vertices[i];
    for (int c = 0; c < 3; ++c) {
      v.position[c] = static_cast<float>(mesh.positions[i][c]);
      v.normal[c] = mesh.normals.empty() ? 0.0f : static_cast<float>(mesh.normals[i][c]);
      v.color[c] = mesh.colors.empty() ? 1.0f : mesh.colors[i][c];
    }
  }
  GpuMesh gpu;
  std::vector<int> ordered;
  if (mesh.double_sided) {
    ordered = mesh.indices;
    gpu.closed_index_count = 3 * OrientClosedParts(mesh.positions, &ordered);
  }
  const std::vector<int>& source = mesh.double_sided ? ordered : mesh.indices;
  std::vector<uint32_t> indices(source.begin(), source.end());
  Eigen::Vector3d lo = mesh.positions.front(), hi = lo;
  for (const Eigen::Vector3d& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  gpu.centre = 0.5 * (lo + hi);
  for (const Eigen::Vector3d& p : mesh.positions) gpu.radius = std::max(gpu.radius, (p - gpu.centre).norm());
  gpu.double_sided = mesh.double_sided;
  gpu.index_count = static_cast<GLsizei>(indices.size());
  gl.GenVertexArrays(1, &gpu.vao);
  gl.BindVertexArray(gpu.vao);
  gl.GenBuffers(1, &gpu.vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                vertices.data(), GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(kPosition);
  gl.VertexAttribPointer(kPosition, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         reinterpret_cast<const void*>(offsetof(Vertex, position)));
  gl.EnableVertexAttribArray(kNormal);
  gl.VertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  gl.EnableVertexAttribArray(kColor);
  gl.VertexAttribPointer(kColor, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         reinterpret_cast<const void*>(offsetof(Vertex, color)));
  if (skin != nullptr) {
    std::vector<SkinVertex> skin_vertices(skin->influences.size());
    int required = 0;
    for (size_t i = 0; i < skin_vertices.size(); ++i) {
      const VertexInfluences& in = skin->influences[i];
      double sum = 0;
      for (int k = 0; k < 4; ++k) {
        if (in.bones[k] >= 0 && in.weights[k] > 0) sum += in.weights[k];
      }
      for (int k = 0; k < 4; ++k) {
        const bool used = in.bones[k] >= 0 && in.weights[k] > 0;
        skin_vertices[i].bones[k] = used ? static_cast<uint16_t>(in.bones[k]) : 0;
        skin_vertices[i].weights[k] = used ? static_cast<float>(in.weights[k] / sum) : 0.0f;
        if (used) required = std::max(required, in.bones[k] + 1);
      }
    }
    gpu.required_joints = required;
    gpu.joint_radius.assign(static_cast<size_t>(required), -1.0);
    for (size_t i = 0; i < skin_vertices.size(); ++i) {
      for (int k = 0; k < 4; ++k) {
        if (skin_vertices[i].weights[k] <= 0) continue;
        const int j = skin_vertices[i].bones[k];
        const double d = (mesh.positions[i] - skin->bind_model[j].translation).norm();
        gpu.joint_radius[j] = std::max(gpu.joint_radius[j], d);
      }
    }
    gpu.bind_inverse.reserve(skin->bind_model.size());
    for (const Transform& bind : skin->bind_model) gpu.bind_inverse.push_back(bind.Inverse());
    gl.GenBuffers(1, &gpu.skin_vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, gpu.skin_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(skin_vertices.size() * sizeof(SkinVertex)),
                  skin_vertices.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(kBones);
    gl.VertexAttribIPointer(kBones, 4, GL_UNSIGNED_SHORT, sizeof(SkinVertex),
                            reinterpret_cast<const void*>(offsetof(SkinVertex, bones)));
    gl.EnableVertexAttribArray(kWeights);
    gl.VertexAttribPointer(kWeights, 4, GL_FLOAT, GL_FALSE, sizeof(SkinVertex),
                           reinterpret_cast<const void*>(offsetof(SkinVertex, weights)));
  }
  gl.GenBuffers(1, &gpu.ibo);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ibo);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)),
                indices.data(), GL_STATIC_DRAW);
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  gpu.alive = true;
  Check("mesh upload");
  return gpu;
}

void RendererCore::AddInstanceAttributes(GpuMesh* mesh) {
  gl.BindVertexArray(mesh->vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  for (GLuint a = kInstanceRow0; a <= kInstanceColor; ++a) {
    gl.EnableVertexAttribArray(a);
    gl.VertexAttribDivisor(a, 1);
  }
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
}

void RendererCore::Release(std::vector<GpuMesh>& pool, uint32_t id) {
  if (id == 0 || id > pool.size()) return;
  GpuMesh& m = pool[id - 1];
  if (!m.alive) return;
  egl->MakeCurrent();
  gl.DeleteVertexArrays(1, &m.vao);
  GLuint buffers[3] = {m.vbo, m.ibo, m.skin_vbo};
  gl.DeleteBuffers(3, buffers);
  m = GpuMesh();
}

void RendererCore::ClearFrame() {
  ClearItems();
  overlay.clear();
  overlay_items = 0;
}

void RendererCore::ClearItems() {
  for (auto& per_shape : instances) {
    for (auto& list : per_shape) list.clear();
  }
  draws.clear();
  bone_rows.clear();
  items = 0;
  dropped = 0;
}

void RendererCore::AddInstance(Shape shape, const Eigen::Matrix3d& rotation,
                                 const Eigen::Vector3d& translation, const Eigen::Vector3d& scale,
                                 const Style& style) {
  if (!rotation.allFinite() || !translation.allFinite() || !scale.allFinite() ||
      !(scale.minCoeff() > 0) || !style.color.allFinite() || !std::isfinite(style.opacity)) {
    ++dropped;
    return;
  }
  if (style.opacity <= 0) return;
  Instance instance;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) instance.rows[r][c] = static_cast<float>(rotation(r, c));
    instance.rows[r][3] = static_cast<float>(translation[r]);
    instance.scale[r] = static_cast<float>(scale[r]);
    instance.color[r] = std::clamp(style.color[r], 0.0f, 1.0f);
  }
  instance.scale[3] = style.lit ? 1.0f : 0.0f;
  instance.color[3] = std::min(style.opacity, 1.0f);
  const List list = style.opacity < 1 ? kTranslucent : style.casts_shadow ? kOpaqueCast : kOpaque;
  instances[shape][list].push_back(instance);
  if (style.x_ray) instances[shape][kXRay].push_back(instance);
  ++items;
}

bool RendererCore::AddCylinder(Shape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 double radius, const Style& style) {
  if (!a.allFinite() || !b.allFinite() || !std::isfinite(radius) || !(radius > 0)) {
    ++dropped;
    return false;
  }
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  if (!(length > 1e-12)) return false;
  const Eigen::Matrix3d rotation =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
  AddInstance(shape, rotation, a, Eigen::Vector3d(radius, radius, length), style);
  return true;
}

void RendererCore::SetFrameUniforms(const Program& p, const float view_proj[16],
                                      const float light[16], bool shadows) {
  gl.UseProgram(p.id);
  gl.UniformMatrix4fv(p.view_proj, 1, GL_FALSE, view_proj);
  gl.UniformMatrix4fv(p.light_view_proj, 1, GL_FALSE, light);
  const double radius = lighting.shadow_radius;
  const double texel = 2 * radius / std::max(info.shadow_map_size, 1);
  gl.Uniform1f(p.shadow_normal_offset, static_cast<float>(1.5 * texel));
  const Eigen::Vector3f eye = camera.eye.cast<float>();
  gl.Uniform3f(p.eye, eye.x(), eye.y(), eye.z());
  Eigen::Vector3d to_light = lighting.to_light;
  to_light = to_light.allFinite() && to_light.norm() > 1e-9 ? to_light.normalized()
                                                             : Eigen::Vector3d::UnitY();
  gl.Uniform3f(p.to_light, static_cast<float>(to_light.x()), static_cast<float>(to_light.y()),
               static_cast<float>(to_light.z()));
  gl.Uniform3f(p.sun, lighting.sun.x(), lighting.sun.y(), lighting.sun.z());
  gl.Uniform3f(p.sky, lighting.sky.x(), lighting.sky.y(), lighting.sky.z());
  gl.Uniform3f(p.ground, lighting.ground.x(), lighting.ground.y(), lighting.ground.z());
  gl.Uniform3f(p.horizon, lighting.horizon.x(), lighting.horizon.y(), lighting.horizon.z());
  gl.Uniform1i(p.shadows, shadows ? 1 : 0);
  gl.Uniform1f(p.shadow_texel, 1.0f / static_cast<float>(std::max(info.shadow_map_size, 1)));
  gl.Uniform4f(p.shadow_rect, shadow_rect[0], shadow_rect[1], shadow_rect[2], shadow_rect[3]);
  gl.Uniform1f(p.opacity_scale, 1.0f);
  gl.Uniform1i(p.double_sided, 0);
  gl.Uniform1f(p.specular, 0.25f);
}

void RendererCore::DrawMeshItem(const MeshDraw& draw, bool depth_only, long* triangles) {
  const GpuMesh& mesh = draw.skinned ? skinned[draw.index] : meshes[draw.index];
  const Program& p = (depth_only ? depth_programs : lit_programs)[draw.skinned ? kSkinnedVariant
                                                                               : kMeshVariant];
  gl.UseProgram(p.id);
  gl.UniformMatrix4fv(p.model, 1, GL_FALSE, draw.model);
  gl.Uniform4f(p.color, draw.color[0], draw.color[1], draw.color[2], draw.color[3]);
  gl.Uniform1f(p.lit, draw.lit ? 1.0f : 0.0f);
  gl.Uniform1i(p.double_sided, mesh.double_sided ? 1 : 0);
  if (draw.skinned) gl.Uniform1i(p.bone_base, draw.bone_base);
  gl.BindVertexArray(mesh.vao);
  // Hidden back faces cost a software rasteriser as much as visible ones:
  // cull them wherever the winding is known.
  const GLsizei culled = mesh.double_sided ? mesh.closed_index_count : mesh.index_count;
  if (culled > 0) {
    gl.Enable(GL_CULL_FACE);
    gl.DrawElements(GL_TRIANGLES, culled, GL_UNSIGNED_INT, nullptr);
  }
  if (culled < mesh.index_count) {
    gl.Disable(GL_CULL_FACE);
    gl.DrawElements(GL_TRIANGLES, mesh.index_count - culled, GL_UNSIGNED_INT,
                    reinterpret_cast<const void*>(static_cast<size_t>(culled) * sizeof(uint32_t)));
  }
  if (triangles != nullptr) *triangles += mesh.index_count / 3;
}

void RendererCore::DrawInstances(Shape shape, List list, const Program& program, long* triangles) {
  const std::vector<Instance>& batch = instances[shape][list];
  if (batch.empty()) return;
  const GpuMesh& mesh = shapes[shape];
  gl.UseProgram(program.id);
  gl.Enable(GL_CULL_FACE);
  gl.BindVertexArray(mesh.vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  // GL 3.3 has no base instance: point the instance attributes at this batch.
  const size_t base = instance_offset[shape][list] * sizeof(Instance);
  for (GLuint r = 0; r < 3; ++r) {
    gl.VertexAttribPointer(kInstanceRow0 + r, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                           reinterpret_cast<const void*>(base + offsetof(Instance, rows) + r * 4 * sizeof(float)));
  }
  gl.VertexAttribPointer(kInstanceScale, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                         reinterpret_cast<const void*>(base + offsetof(Instance, scale)));
  gl.VertexAttribPointer(kInstanceColor, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                         reinterpret_cast<const void*>(base + offsetof(Instance, color)));
  gl.DrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr,
                           static_cast<GLsizei>(batch.size()));
  if (triangles != nullptr) *triangles += static_cast<long>(mesh.index_count / 3) * static_cast<long>(batch.size());
}

bool RendererCore::FloorDrawable() const {
  return floor.visible && std::isfinite(floor.height) && floor.centre.allFinite() &&
         std::isfinite(floor.extent) && floor.extent > 0 && std::isfinite(floor.cell) &&
         floor.cell > 0 && floor.color_a.allFinite() && floor.color_b.allFinite() &&
         std::isfinite(floor.fade_start) && std::isfinite(floor.fade_end);
}

void RendererCore::DrawFloor(long* triangles) {
  const Program& p = floor_program;
  gl.UseProgram(p.id);
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  model(0, 0) = floor.extent;
  model(2, 2) = floor.extent;
  model(0, 3) = floor.centre.x();
  model(1, 3) = floor.height;
  model(2, 3) = floor.centre.y();
  float m[16];
  ToFloat16(model, m);
  gl.UniformMatrix4fv(p.model, 1, GL_FALSE, m);
  const Eigen::Vector3f a = floor.color_a.cwiseProduct(floor.color_a);  // linear (gamma 2)
  const Eigen::Vector3f b = floor.color_b.cwiseProduct(floor.color_b);
  gl.Uniform3f(p.floor_a, a.x(), a.y(), a.z());
  gl.Uniform3f(p.floor_b, b.x(), b.y(), b.z());
  gl.Uniform1f(p.floor_cell, static_cast<float>(floor.cell));
  gl.Uniform2f(p.floor_centre, static_cast<float>(floor.centre.x()), static_cast<float>(floor.centre.y()));
  gl.Uniform2f(p.floor_fade, static_cast<float>(floor.fade_start),
               static_cast<float>(std::max(floor.fade_end, floor.fade_start + 1e-3)));
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.BindVertexArray(floor_mesh.vao);
  gl.DrawElements(GL_TRIANGLES, floor_mesh.index_count, GL_UNSIGNED_INT, nullptr);
  *triangles += 2;
}

bool RendererCore::OverlayStyle(const Style& style, float color[4]) {
  if (!style.color.allFinite() || !std::isfinite(style.opacity)) return false;
  for (int c = 0; c < 3; ++c) color[c] = std::clamp(style.color[c], 0.0f, 1.0f);
  color[3] = std::clamp(style.opacity, 0.0f, 1.0f);
  return true;
}

void RendererCore::OverlayTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                     const Eigen::Vector2d& c, const float color[4]) {
  for (const Eigen::Vector2d* p : {&a, &b, &c}) {
    OverlayVertex v;
    v.position[0] = static_cast<float>(p->x());
    v.position[1] = static_cast<float>(p->y());
    std::memcpy(v.color, color, sizeof(v.color));
    overlay.push_back(v);
  }
}

void RendererCore::OverlaySegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width,
                                    const float color[4]) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (!(length > 1e-9)) return;
  const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) * (0.5 * width / length);
  OverlayTriangle(a - n, b - n, b + n, color);
  OverlayTriangle(a - n, b + n, a + n, color);
}

void RendererCore::OverlayDisc(const Eigen::Vector2d& centre, double radius, const float color[4]) {
  // About 3 px per edge: round at any size, few triangles when small.
  const int segments = std::clamp(static_cast<int>(std::ceil(2 * 3.14159265358979323846 * radius / 3)), 8, 96);
  Eigen::Vector2d previous = centre + Eigen::Vector2d(radius, 0);
  for (int i = 1; i <= segments; ++i) {
    const double angle = 2 * 3.14159265358979323846 * i / segments;
    const Eigen::Vector2d next = centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    OverlayTriangle(centre, previous, next, color);
    previous = next;
  }
}

void RendererCore::OverlayPolyline(std::span<const Eigen::Vector2d> points, double width,
                                     const float color[4], bool closed) {
  const size_t n = points.size();
  if (n < 2) return;
  const size_t segments = closed ? n : n - 1;
  for (size_t i = 0; i < segments; ++i) OverlaySegment(points[i], points[(i + 1) % n], width, color);
  // Round joints where the line bends enough to show a notch (thin lines
  // need none: the notch is under a pixel).
  if (width < 2.5) return;
  for (size_t i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
    const Eigen::Vector2d in = points[i] - points[(i + n - 1) % n];
    const Eigen::Vector2d out = points[(i + 1) % n] - points[i];
    const double denominator = in.norm() * out.norm();
    if (denominator > 0 && in.dot(out) < std::cos(0.15) * denominator) {
      OverlayDisc(points[i], 0.5 * width, color);
    }
  }
}

void RendererCore::DrawOverlay() {
  if (overlay.empty()) return;
  const size_t bytes = overlay.size() * sizeof(OverlayVertex);
  gl.BindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
  if (bytes > overlay_capacity) {
    overlay_capacity = std::max<size_t>(bytes * 2, 4096);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(overlay_capacity), nullptr, GL_STREAM_DRAW);
  }
  gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), overlay.data());
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.UseProgram(overlay_program.id);
  gl.Uniform2f(overlay_program.viewport, static_cast<float>(options.width),
               static_cast<float>(options.height));
  gl.BindVertexArray(overlay_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(overlay.size()));
  gl.BindVertexArray(0);
  gl.Enable(GL_DEPTH_TEST);
}

}  // namespace reach::render_detail
