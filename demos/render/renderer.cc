#include "reach/render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>

#include "egl_context.h"
#include "gl_api.h"
#include "shaders.h"

namespace reach {

const char* ToString(RenderDevice device) {
  switch (device) {
    case RenderDevice::kAuto: return "auto";
    case RenderDevice::kSoftware: return "software";
    case RenderDevice::kGpu: return "gpu";
  }
  return "?";
}

bool ParseRenderDevice(std::string_view text, RenderDevice* device) {
  if (text == "auto") *device = RenderDevice::kAuto;
  else if (text == "software") *device = RenderDevice::kSoftware;
  else if (text == "gpu") *device = RenderDevice::kGpu;
  else return false;
  return true;
}

namespace {

using namespace render_detail;

struct Vertex {
  float position[3];
  float normal[3];  // zero: faceted (no normals given)
  float color[3];
};
struct SkinVertex {
  uint16_t bones[4];
  float weights[4];
};
struct OverlayVertex {
  float position[2];  // px
  float color[4];     // sRGB + opacity
};
// A rigid 3x4 transform by rows, the scale applied before it, colour.
struct Instance {
  float rows[3][4];
  float scale[4];  // w: 1 lit, 0 unlit
  float color[4];
};

// kTube: an open cylinder for polyline segments, whose ends are hidden by
// the next segment or a joint sphere.
enum Shape { kBox, kSphere, kSphereLow, kCylinder, kTube, kCone, kShapeCount };
enum List { kOpaqueCast, kOpaque, kTranslucent, kXRay, kListCount };

constexpr float kXRayOpacity = 0.3f;

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0, skin_vbo = 0;
  GLsizei index_count = 0;
  bool double_sided = true;
  // Of a double-sided mesh, the first indices: its closed parts, wound
  // outward, drawn with back faces culled.
  GLsizei closed_index_count = 0;
  bool alive = false;
  // Bounds for fitting the shadow map: a sphere in the mesh frame, or for
  // a skinned mesh, per joint the radius around it that its vertices keep
  // (-1: none), so that any pose's bounds follow from its joints.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
  std::vector<double> joint_radius;
  std::vector<Transform> bind_inverse;  // skinned only
  int required_joints = 0;
};

struct MeshDraw {
  bool skinned = false;
  uint32_t index = 0;
  float model[16];
  float color[4];
  bool lit = true, x_ray = false, casts_shadow = true;
  int bone_base = 0;
  Eigen::Vector3d lo, hi;  // world bounds
};

// Bounding spheres of the unit shapes (centre on z, radius).
constexpr double kShapeBoundZ[] = {0, 0, 0, 0.5, 0.5, 0.5};
constexpr double kShapeBoundRadius[] = {1.7320508075688772, 1, 1, 1.118033988749895,
                                        1.118033988749895, 1.118033988749895};

struct Program {
  GLuint id = 0;
  GLint view_proj = -1, light_view_proj = -1, shadow_normal_offset = -1, model = -1, color = -1,
        lit = -1, bones = -1, bone_base = -1, eye = -1, to_light = -1, sun = -1, sky = -1,
        ground = -1, horizon = -1, shadow_map = -1, shadows = -1, shadow_texel = -1,
        opacity_scale = -1, double_sided = -1, specular = -1, floor_a = -1,
        floor_b = -1, floor_cell = -1, floor_centre = -1, floor_fade = -1, ray = -1, zenith = -1,
        clip_plane = -1, layer = -1, samples = -1, shadow_rect = -1, viewport = -1;
};

enum Variant { kMeshVariant, kInstancedVariant, kSkinnedVariant, kVariantCount };

void ToFloat16(const Eigen::Matrix4d& m, float out[16]) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = static_cast<float>(m(r, c));  // column-major
  }
}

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

}  // namespace

struct Renderer::Impl {
  RendererOptions options;
  RenderInfo info;
  Lighting lighting;
  FloorStyle floor;
  std::unique_ptr<EglContext> egl;
  gl::Api gl;

  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;  // msaa_color: a multisample texture
  GLuint resolve_fbo = 0, resolve_color = 0, resolve_depth = 0;
  GLuint shadow_fbo = 0, shadow_texture = 0;
  GLuint instance_vbo = 0, bone_buffer = 0, bone_texture = 0, empty_vao = 0;
  size_t instance_capacity = 0, bone_capacity = 0;  // bytes
  GLint max_texture_buffer_texels = 0;

  std::array<Program, kVariantCount> lit_programs, depth_programs;
  Program floor_program, background, composite, overlay_program;
  GLuint overlay_vao = 0, overlay_vbo = 0;
  size_t overlay_capacity = 0;  // bytes

  std::array<GpuMesh, kShapeCount> shapes;
  GpuMesh floor_mesh;
  std::vector<GpuMesh> meshes, skinned;

  // The frame being recorded.
  Camera camera;
  bool camera_valid = true;
  std::array<std::array<std::vector<Instance>, kListCount>, kShapeCount> instances;
  std::array<std::array<size_t, kListCount>, kShapeCount> instance_offset{};
  std::vector<Instance> staging;
  std::vector<MeshDraw> draws;
  std::vector<float> bone_rows;  // 12 floats (3 rows) per bone
  std::array<float, 4> shadow_rect{};  // uv the casters cover this frame
  int items = 0, dropped = 0;
  std::vector<OverlayVertex> overlay;  // triangles, in the order recorded
  std::vector<Eigen::Vector2d> overlay_points;  // scratch for outlines
  int overlay_items = 0;

  explicit Impl(const RendererOptions& o);
  ~Impl();

  void Check(const char* where);
  GLuint Compile(GLenum type, const std::string& source, const char* name);
  Program Link(const char* vertex, const char* fragment, const std::string& defines, const char* name);
  void CreateFramebuffers();
  GpuMesh Upload(const MeshData& mesh, const SkinnedMeshData* skin);
  // Frees the GL objects of pool[id - 1]; unknown or removed ids are ignored.
  void Release(std::vector<GpuMesh>& pool, uint32_t id);
  void AddInstanceAttributes(GpuMesh* mesh);
  void ClearFrame();
  void ClearItems();

  bool OverlayStyle(const Style& style, float color[4]);
  void OverlayTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const float color[4]);
  void OverlaySegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width,
                      const float color[4]);
  void OverlayDisc(const Eigen::Vector2d& centre, double radius, const float color[4]);
  void OverlayPolyline(std::span<const Eigen::Vector2d> points, double width, const float color[4],
                       bool closed);
  void DrawOverlay();

  void AddInstance(Shape shape, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                   const Eigen::Vector3d& scale, const Style& style);
  bool AddCylinder(Shape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                   const Style& style);

  void SetFrameUniforms(const Program& p, const float view_proj[16], const float light[16],
                        bool shadows);
  void DrawMeshItem(const MeshDraw& draw, bool depth_only, long* triangles);
  void DrawInstances(Shape shape, List list, const Program& program, long* triangles);
  bool FloorDrawable() const;
  void DrawFloor(long* triangles);
};

Renderer::Impl::Impl(const RendererOptions& o) : options(o) {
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

Renderer::Impl::~Impl() {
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

void Renderer::Impl::Check(const char* where) {
  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR) {
    // Drain the rest so that the next check reports fresh errors only.
    while (gl.GetError() != GL_NO_ERROR) {
    }
    throw RenderError(std::string("OpenGL error ") + gl::ErrorName(error) + " in " + where + " (" +
                      info.renderer + ")");
  }
}

GLuint Renderer::Impl::Compile(GLenum type, const std::string& source, const char* name) {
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

Program Renderer::Impl::Link(const char* vertex, const char* fragment, const std::string& defines,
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

void Renderer::Impl::CreateFramebuffers() {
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

GpuMesh Renderer::Impl::Upload(const MeshData& mesh, const SkinnedMeshData* skin) {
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

void Renderer::Impl::AddInstanceAttributes(GpuMesh* mesh) {
  gl.BindVertexArray(mesh->vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  for (GLuint a = kInstanceRow0; a <= kInstanceColor; ++a) {
    gl.EnableVertexAttribArray(a);
    gl.VertexAttribDivisor(a, 1);
  }
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
}

void Renderer::Impl::Release(std::vector<GpuMesh>& pool, uint32_t id) {
  if (id == 0 || id > pool.size()) return;
  GpuMesh& m = pool[id - 1];
  if (!m.alive) return;
  egl->MakeCurrent();
  gl.DeleteVertexArrays(1, &m.vao);
  GLuint buffers[3] = {m.vbo, m.ibo, m.skin_vbo};
  gl.DeleteBuffers(3, buffers);
  m = GpuMesh();
}

void Renderer::Impl::ClearFrame() {
  ClearItems();
  overlay.clear();
  overlay_items = 0;
}

void Renderer::Impl::ClearItems() {
  for (auto& per_shape : instances) {
    for (auto& list : per_shape) list.clear();
  }
  draws.clear();
  bone_rows.clear();
  items = 0;
  dropped = 0;
}

void Renderer::Impl::AddInstance(Shape shape, const Eigen::Matrix3d& rotation,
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

bool Renderer::Impl::AddCylinder(Shape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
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

void Renderer::Impl::SetFrameUniforms(const Program& p, const float view_proj[16],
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

void Renderer::Impl::DrawMeshItem(const MeshDraw& draw, bool depth_only, long* triangles) {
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

void Renderer::Impl::DrawInstances(Shape shape, List list, const Program& program, long* triangles) {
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

bool Renderer::Impl::FloorDrawable() const {
  return floor.visible && std::isfinite(floor.height) && floor.centre.allFinite() &&
         std::isfinite(floor.extent) && floor.extent > 0 && std::isfinite(floor.cell) &&
         floor.cell > 0 && floor.color_a.allFinite() && floor.color_b.allFinite() &&
         std::isfinite(floor.fade_start) && std::isfinite(floor.fade_end);
}

void Renderer::Impl::DrawFloor(long* triangles) {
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

// ---------------------------------------------------------------------------

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const RenderInfo& Renderer::info() const { return impl_->info; }
int Renderer::width() const { return impl_->options.width; }
int Renderer::height() const { return impl_->options.height; }
void Renderer::SetLighting(const Lighting& lighting) { impl_->lighting = lighting; }
const Lighting& Renderer::lighting() const { return impl_->lighting; }
void Renderer::SetFloor(const FloorStyle& floor) { impl_->floor = floor; }
const FloorStyle& Renderer::floor() const { return impl_->floor; }

MeshId Renderer::AddMesh(const MeshData& mesh) {
  const std::string why = Validate(mesh);
  if (!why.empty()) throw RenderError("AddMesh: " + why);
  impl_->egl->MakeCurrent();
  impl_->meshes.push_back(impl_->Upload(mesh, nullptr));
  return MeshId{static_cast<uint32_t>(impl_->meshes.size())};
}

SkinnedMeshId Renderer::AddSkinnedMesh(const SkinnedMeshData& mesh) {
  const std::string why = Validate(mesh);
  if (!why.empty()) throw RenderError("AddSkinnedMesh: " + why);
  if (mesh.bind_model.size() > 65535) throw RenderError("AddSkinnedMesh: more than 65535 joints");
  impl_->egl->MakeCurrent();
  impl_->skinned.push_back(impl_->Upload(mesh.mesh, &mesh));
  return SkinnedMeshId{static_cast<uint32_t>(impl_->skinned.size())};
}

void Renderer::RemoveMesh(MeshId id) {
  if (id.valid()) impl_->Release(impl_->meshes, id.value);
}

void Renderer::RemoveSkinnedMesh(SkinnedMeshId id) {
  if (id.valid()) impl_->Release(impl_->skinned, id.value);
}

int Renderer::RequiredJoints(SkinnedMeshId id) const {
  if (!id.valid() || id.value > impl_->skinned.size()) return 0;
  const GpuMesh& m = impl_->skinned[id.value - 1];
  return m.alive ? m.required_joints : 0;
}

bool Renderer::BeginFrame(const Camera& camera) {
  impl_->ClearFrame();
  impl_->camera_valid = IsValid(camera);
  impl_->camera = impl_->camera_valid ? camera : Camera();
  return impl_->camera_valid;
}

namespace {

bool FillDraw(const Eigen::Isometry3d& placement, const Style& style, MeshDraw* draw) {
  if (!placement.matrix().allFinite() || !style.color.allFinite() || !std::isfinite(style.opacity)) {
    return false;
  }
  ToFloat16(placement.matrix(), draw->model);
  for (int c = 0; c < 3; ++c) draw->color[c] = std::clamp(style.color[c], 0.0f, 1.0f);
  draw->color[3] = std::min(style.opacity, 1.0f);
  draw->lit = style.lit;
  draw->x_ray = style.x_ray;
  draw->casts_shadow = style.casts_shadow && style.opacity >= 1;
  return true;
}

}  // namespace

void Renderer::DrawMesh(MeshId id, const Eigen::Isometry3d& world_from_mesh, const Style& style) {
  Impl& m = *impl_;
  if (!id.valid() || id.value > m.meshes.size() || !m.meshes[id.value - 1].alive) {
    ++m.dropped;
    return;
  }
  MeshDraw draw;
  draw.index = id.value - 1;
  if (!FillDraw(world_from_mesh, style, &draw)) {
    ++m.dropped;
    return;
  }
  if (style.opacity <= 0) return;
  const GpuMesh& mesh = m.meshes[draw.index];
  // The placement may scale: grow the sphere by its largest axis scale.
  const double scale = world_from_mesh.linear().colwise().norm().maxCoeff();
  const Eigen::Vector3d centre = world_from_mesh * mesh.centre;
  draw.lo = centre - Eigen::Vector3d::Constant(mesh.radius * scale);
  draw.hi = centre + Eigen::Vector3d::Constant(mesh.radius * scale);
  m.draws.push_back(draw);
  ++m.items;
}

void Renderer::DrawSkinnedMesh(SkinnedMeshId id, const Eigen::Isometry3d& world_from_model,
                               std::span<const Transform> pose_model, const Style& style) {
  Impl& m = *impl_;
  if (!id.valid() || id.value > m.skinned.size() || !m.skinned[id.value - 1].alive) {
    ++m.dropped;
    return;
  }
  const GpuMesh& mesh = m.skinned[id.value - 1];
  const size_t joints = static_cast<size_t>(mesh.required_joints);
  const size_t texels = (m.bone_rows.size() / 4) + joints * 3;
  MeshDraw draw;
  draw.skinned = true;
  draw.index = id.value - 1;
  if (pose_model.size() < joints || texels > static_cast<size_t>(m.max_texture_buffer_texels) ||
      !FillDraw(world_from_model, style, &draw)) {
    ++m.dropped;
    return;
  }
  if (style.opacity <= 0) return;
  const size_t start = m.bone_rows.size();
  draw.bone_base = static_cast<int>(start / 12);
  draw.lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  draw.hi = -draw.lo;
  for (size_t j = 0; j < joints; ++j) {
    const Transform& pose = pose_model[j];
    if (!pose.translation.allFinite() || !pose.rotation.coeffs().allFinite() ||
        std::abs(pose.rotation.squaredNorm() - 1) > 1e-6) {
      m.bone_rows.resize(start);
      ++m.dropped;
      return;
    }
    if (mesh.joint_radius[j] >= 0) {
      const Eigen::Vector3d at = world_from_model * pose.translation;
      draw.lo = draw.lo.cwiseMin(at - Eigen::Vector3d::Constant(mesh.joint_radius[j]));
      draw.hi = draw.hi.cwiseMax(at + Eigen::Vector3d::Constant(mesh.joint_radius[j]));
    }
    const Transform skin = pose * mesh.bind_inverse[j];
    const Eigen::Matrix3d r = skin.rotation.toRotationMatrix();
    for (int row = 0; row < 3; ++row) {
      for (int c = 0; c < 3; ++c) m.bone_rows.push_back(static_cast<float>(r(row, c)));
      m.bone_rows.push_back(static_cast<float>(skin.translation[row]));
    }
  }
  m.draws.push_back(draw);
  ++m.items;
}

void Renderer::DrawBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_extents,
                       const Style& style) {
  impl_->AddInstance(kBox, pose.linear(), pose.translation(), half_extents, style);
}

void Renderer::DrawSphere(const Eigen::Vector3d& centre, double radius, const Style& style) {
  impl_->AddInstance(kSphere, Eigen::Matrix3d::Identity(), centre, Eigen::Vector3d::Constant(radius),
                     style);
}

void Renderer::DrawCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                           const Style& style) {
  if (!a.allFinite() || !b.allFinite() || !std::isfinite(radius) || !(radius > 0)) {
    ++impl_->dropped;
    return;
  }
  impl_->AddCylinder(kCylinder, a, b, radius, style);
  DrawSphere(a, radius, style);
  if ((b - a).norm() > 1e-12) DrawSphere(b, radius, style);
}

void Renderer::DrawCylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                            const Style& style) {
  impl_->AddCylinder(kCylinder, a, b, radius, style);
}

void Renderer::DrawCone(const Eigen::Vector3d& base, const Eigen::Vector3d& apex, double radius,
                        const Style& style) {
  impl_->AddCylinder(kCone, base, apex, radius, style);
}

void Renderer::DrawArrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                         const Style& style) {
  if (!from.allFinite() || !to.allFinite() || !std::isfinite(radius) || !(radius > 0)) {
    ++impl_->dropped;
    return;
  }
  const Eigen::Vector3d axis = to - from;
  const double length = axis.norm();
  if (!(length > 1e-12)) return;
  const double head = std::min(0.4 * length, 7 * radius);
  const Eigen::Vector3d neck = to - axis * (head / length);
  impl_->AddCylinder(kCylinder, from, neck, radius, style);
  impl_->AddCylinder(kCone, neck, to, 2.5 * radius, style);
}

void Renderer::DrawPolyline(std::span<const Eigen::Vector3d> points, double radius,
                            const Style& style, bool closed) {
  if (!std::isfinite(radius) || !(radius > 0)) {
    ++impl_->dropped;
    return;
  }
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) {
      ++impl_->dropped;
      return;
    }
  }
  const size_t n = points.size();
  if (n < 2) {
    if (n == 1) impl_->AddInstance(kSphereLow, Eigen::Matrix3d::Identity(), points[0],
                                   Eigen::Vector3d::Constant(radius), style);
    return;
  }
  const size_t segments = closed ? n : n - 1;
  for (size_t i = 0; i < segments; ++i) {
    impl_->AddCylinder(kTube, points[i], points[(i + 1) % n], radius, style);
  }
  // Round joints where the tube bends enough to show a gap, and round ends.
  for (size_t i = 0; i < n; ++i) {
    bool joint = !closed && (i == 0 || i == n - 1);
    if (!joint && (closed || (i > 0 && i + 1 < n))) {
      const Eigen::Vector3d in = points[i] - points[(i + n - 1) % n];
      const Eigen::Vector3d out = points[(i + 1) % n] - points[i];
      const double denominator = in.norm() * out.norm();
      joint = denominator > 0 && in.dot(out) < std::cos(0.15) * denominator;
    }
    if (joint) {
      impl_->AddInstance(kSphereLow, Eigen::Matrix3d::Identity(), points[i],
                         Eigen::Vector3d::Constant(radius), style);
    }
  }
}

void Renderer::DrawCircle(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius,
                          double tube_radius, const Style& style, int segments) {
  if (!centre.allFinite() || !normal.allFinite() || !(normal.norm() > 1e-12) ||
      !std::isfinite(radius) || !(radius > 0) || !std::isfinite(tube_radius) || !(tube_radius > 0)) {
    ++impl_->dropped;
    return;
  }
  segments = std::clamp(segments, 3, 1024);
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d u = n.unitOrthogonal();
  const Eigen::Vector3d v = n.cross(u);
  Eigen::Vector3d previous = centre + radius * u;
  for (int i = 1; i <= segments; ++i) {
    const double angle = 2 * 3.14159265358979323846 * i / segments;
    const Eigen::Vector3d next = centre + radius * (std::cos(angle) * u + std::sin(angle) * v);
    impl_->AddCylinder(kTube, previous, next, tube_radius, style);
    previous = next;
  }
}

void Renderer::DrawCross(const Eigen::Vector3d& centre, double size, double thickness,
                         const Style& style) {
  if (!std::isfinite(size) || !std::isfinite(thickness) || !(size > 0) || !(thickness > 0)) {
    ++impl_->dropped;
    return;
  }
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d half = Eigen::Vector3d::Constant(thickness / 2);
    half[axis] = size / 2;
    impl_->AddInstance(kBox, Eigen::Matrix3d::Identity(), centre, half, style);
  }
}

void Renderer::DrawAxes(const Eigen::Isometry3d& frame, double length, double radius) {
  const Eigen::Vector3d origin = frame.translation();
  const uint32_t colors[3] = {0xd03030, 0x30b040, 0x3060e0};
  for (int axis = 0; axis < 3; ++axis) {
    DrawArrow(origin, origin + length * frame.linear().col(axis), radius, Rgb(colors[axis]));
  }
}

// --- 2D overlay --------------------------------------------------------------

PlotFrame::PlotFrame(const Eigen::Vector2d& figure_lo, const Eigen::Vector2d& figure_hi,
                     const Eigen::Vector2d& pixel_lo, const Eigen::Vector2d& pixel_hi) {
  const Eigen::Vector2d figure = figure_hi - figure_lo, pixels = pixel_hi - pixel_lo;
  if (!figure.allFinite() || !pixels.allFinite() || !(figure.minCoeff() > 0) ||
      !(pixels.minCoeff() > 0) || !figure_lo.allFinite() || !pixel_lo.allFinite()) {
    return;
  }
  scale_ = std::min(pixels.x() / figure.x(), pixels.y() / figure.y());
  figure_centre_ = 0.5 * (figure_lo + figure_hi);
  pixel_centre_ = 0.5 * (pixel_lo + pixel_hi);
  flip_ = true;
}

Eigen::Vector2d PlotFrame::ToPixel(const Eigen::Vector2d& figure) const {
  if (!flip_) return figure;
  const Eigen::Vector2d d = scale_ * (figure - figure_centre_);
  return pixel_centre_ + Eigen::Vector2d(d.x(), -d.y());  // figure y up, pixel y down
}

bool Renderer::Impl::OverlayStyle(const Style& style, float color[4]) {
  if (!style.color.allFinite() || !std::isfinite(style.opacity)) return false;
  for (int c = 0; c < 3; ++c) color[c] = std::clamp(style.color[c], 0.0f, 1.0f);
  color[3] = std::clamp(style.opacity, 0.0f, 1.0f);
  return true;
}

void Renderer::Impl::OverlayTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                     const Eigen::Vector2d& c, const float color[4]) {
  for (const Eigen::Vector2d* p : {&a, &b, &c}) {
    OverlayVertex v;
    v.position[0] = static_cast<float>(p->x());
    v.position[1] = static_cast<float>(p->y());
    std::memcpy(v.color, color, sizeof(v.color));
    overlay.push_back(v);
  }
}

void Renderer::Impl::OverlaySegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width,
                                    const float color[4]) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (!(length > 1e-9)) return;
  const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) * (0.5 * width / length);
  OverlayTriangle(a - n, b - n, b + n, color);
  OverlayTriangle(a - n, b + n, a + n, color);
}

void Renderer::Impl::OverlayDisc(const Eigen::Vector2d& centre, double radius, const float color[4]) {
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

void Renderer::Impl::OverlayPolyline(std::span<const Eigen::Vector2d> points, double width,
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

void Renderer::Impl::DrawOverlay() {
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

namespace {

bool Finite2(std::initializer_list<const Eigen::Vector2d*> points) {
  for (const Eigen::Vector2d* p : points) {
    if (!p->allFinite()) return false;
  }
  return true;
}

bool PositiveSize(double size) { return std::isfinite(size) && size > 0; }

}  // namespace

void Renderer::DrawLine2D(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width,
                          const Style& style) {
  Impl& m = *impl_;
  float color[4];
  if (!Finite2({&a, &b}) || !PositiveSize(width) || !m.OverlayStyle(style, color)) {
    ++m.dropped;
    return;
  }
  if (color[3] <= 0) return;
  m.OverlaySegment(a, b, width, color);
  ++m.overlay_items;
}

void Renderer::DrawPolyline2D(std::span<const Eigen::Vector2d> points, double width,
                              const Style& style, bool closed) {
  Impl& m = *impl_;
  float color[4];
  bool finite = true;
  for (const Eigen::Vector2d& p : points) finite = finite && p.allFinite();
  if (!finite || !PositiveSize(width) || !m.OverlayStyle(style, color)) {
    ++m.dropped;
    return;
  }
  if (color[3] <= 0 || points.size() < 2) return;
  m.OverlayPolyline(points, width, color, closed);
  ++m.overlay_items;
}

void Renderer::DrawPoint2D(const Eigen::Vector2d& centre, double radius, const Style& style) {
  Impl& m = *impl_;
  float color[4];
  if (!centre.allFinite() || !PositiveSize(radius) || radius > 1e5 || !m.OverlayStyle(style, color)) {
    ++m.dropped;
    return;
  }
  if (color[3] <= 0) return;
  m.OverlayDisc(centre, radius, color);
  ++m.overlay_items;
}

void Renderer::DrawEllipse2D(const Eigen::Vector2d& centre, const Eigen::Vector2d& semi_axes,
                             double angle, double width, const Style& style, int segments) {
  Impl& m = *impl_;
  float color[4];
  if (!Finite2({&centre, &semi_axes}) || !(semi_axes.minCoeff() > 0) || !std::isfinite(angle) ||
      !PositiveSize(width) || !m.OverlayStyle(style, color)) {
    ++m.dropped;
    return;
  }
  if (color[3] <= 0) return;
  segments = std::clamp(segments, 8, 1024);
  const Eigen::Vector2d u(std::cos(angle), std::sin(angle)), v(-u.y(), u.x());
  m.overlay_points.clear();
  for (int i = 0; i < segments; ++i) {
    const double t = 2 * 3.14159265358979323846 * i / segments;
    m.overlay_points.push_back(centre + semi_axes.x() * std::cos(t) * u + semi_axes.y() * std::sin(t) * v);
  }
  m.OverlayPolyline(m.overlay_points, width, color, true);
  ++m.overlay_items;
}

void Renderer::FillTriangle2D(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const Eigen::Vector2d& c, const Style& style) {
  Impl& m = *impl_;
  float color[4];
  if (!Finite2({&a, &b, &c}) || !m.OverlayStyle(style, color)) {
    ++m.dropped;
    return;
  }
  if (color[3] <= 0) return;
  m.OverlayTriangle(a, b, c, color);
  ++m.overlay_items;
}

void Renderer::FillRect2D(const Eigen::Vector2d& corner, const Eigen::Vector2d& opposite,
                          const Style& style) {
  Impl& m = *impl_;
  float color[4];
  if (!Finite2({&corner, &opposite}) || !m.OverlayStyle(style, color)) {
    ++m.dropped;
    return;
  }
  if (color[3] <= 0) return;
  const Eigen::Vector2d b(opposite.x(), corner.y()), d(corner.x(), opposite.y());
  m.OverlayTriangle(corner, b, opposite, color);
  m.OverlayTriangle(corner, opposite, d, color);
  ++m.overlay_items;
}

void Renderer::FillConvexPolygon2D(std::span<const Eigen::Vector2d> points, const Style& style) {
  Impl& m = *impl_;
  float color[4];
  bool finite = true;
  for (const Eigen::Vector2d& p : points) finite = finite && p.allFinite();
  if (!finite || !m.OverlayStyle(style, color)) {
    ++m.dropped;
    return;
  }
  if (color[3] <= 0 || points.size() < 3) return;
  for (size_t i = 1; i + 1 < points.size(); ++i) m.OverlayTriangle(points[0], points[i], points[i + 1], color);
  ++m.overlay_items;
}

FrameStats Renderer::EndFrame(Image* image) {
  Impl& m = *impl_;
  m.egl->MakeCurrent();
  gl::Api& gl = m.gl;
  FrameStats stats;
  stats.items = m.camera_valid ? m.items : 0;
  stats.dropped = m.dropped;
  stats.camera_valid = m.camera_valid;
  stats.overlay_items = m.overlay_items;
  if (!m.camera_valid) m.ClearItems();  // the overlay needs no camera

  // Instances of every shape and list in one buffer.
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

  const int w = m.options.width, h = m.options.height;
  // Flip y so that rows read back top first (no copy to flip them);
  // this turns the winding, hence the clockwise front faces below.
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1;
  const Eigen::Matrix4d view_proj =
      flip * ProjectionMatrix(m.camera, static_cast<double>(w) / h) * ViewMatrix(m.camera);
  bool light_valid = false;
  const Eigen::Matrix4d light_view_proj = OrthoLight(m.lighting, &light_valid);
  // The rectangle of the shadow map the casters cover (NDC of the light):
  // only it is cleared and drawn, and receivers outside it are lit without
  // a lookup. No casters, no map.
  Eigen::Vector2d cast_lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d cast_hi = -cast_lo;
  const double light_scale = light_valid ? 1 / m.lighting.shadow_radius : 0;
  auto cover = [&](const Eigen::Vector3d& centre, double radius) {
    const Eigen::Vector2d c = (light_view_proj * centre.homogeneous()).head<2>();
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
  const int map_size = m.info.shadow_map_size;
  // In texels: the lookup rectangle, and the drawn one around it with room
  // for the filter's footprint.
  const Eigen::Vector2d lookup_lo = ((cast_lo.array() + 1) * 0.5 * map_size).max(0.0).matrix();
  const Eigen::Vector2d lookup_hi = ((cast_hi.array() + 1) * 0.5 * map_size).min(static_cast<double>(map_size)).matrix();
  const bool shadows = map_size > 0 && m.lighting.shadows && light_valid &&
                       (lookup_hi - lookup_lo).minCoeff() > 0;
  int scissor[4] = {0, 0, 0, 0};
  if (shadows) {
    const int x0 = std::max(0, static_cast<int>(std::floor(lookup_lo.x())) - 3);
    const int y0 = std::max(0, static_cast<int>(std::floor(lookup_lo.y())) - 3);
    const int x1 = std::min(map_size, static_cast<int>(std::ceil(lookup_hi.x())) + 3);
    const int y1 = std::min(map_size, static_cast<int>(std::ceil(lookup_hi.y())) + 3);
    scissor[0] = x0;
    scissor[1] = y0;
    scissor[2] = x1 - x0;
    scissor[3] = y1 - y0;
  }
  m.shadow_rect = {static_cast<float>(lookup_lo.x() / std::max(map_size, 1)),
                   static_cast<float>(lookup_lo.y() / std::max(map_size, 1)),
                   static_cast<float>(lookup_hi.x() / std::max(map_size, 1)),
                   static_cast<float>(lookup_hi.y() / std::max(map_size, 1))};
  float vp[16], lvp[16];
  ToFloat16(view_proj, vp);
  ToFloat16(light_view_proj, lvp);

  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_BUFFER, m.bone_texture);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, 0);

  if (shadows) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, m.shadow_fbo);
    gl.Viewport(0, 0, m.info.shadow_map_size, m.info.shadow_map_size);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.ClearDepth(1.0);
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(scissor[0], scissor[1], scissor[2], scissor[3]);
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

  // With multisampling, the floor and sky (most of the image, but no edges
  // that need it) go at one sample per pixel straight into the read-back
  // target, and the items into the multisampled layer, which is resolved
  // over them: a software rasteriser pays for every sample it writes. The
  // layer is clipped at the floor, which would hide what lies below it.
  // Without multisampling everything goes into the target, items first so
  // that the depth test spares the floor and sky the pixels they cover.
  const bool layered = m.info.samples > 0;
  const bool floor_visible = m.camera_valid && m.FloorDrawable();
  const bool floor_in_target = floor_visible && (!layered || m.camera.eye.y() > m.floor.height);
  bool any_items = !m.draws.empty() || !m.overlay.empty();
  for (const auto& per_shape : m.instances) {
    for (const auto& list : per_shape) any_items = any_items || !list.empty();
  }

  // NDC (x, y, 1) to the world view ray: y negated for the flip, z = -1
  // ahead of the camera.
  const double ty = std::tan(m.camera.fov_y / 2), tx = ty * w / h;
  const Eigen::Matrix3d ray = ViewMatrix(m.camera).topLeftCorner<3, 3>().transpose() *
                              Eigen::Vector3d(tx, -ty, -1).asDiagonal();
  float ray_f[9];
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) ray_f[c * 3 + r] = static_cast<float>(ray(r, c));
  }
  // The sky on the far plane, where nothing nearer is.
  auto draw_background = [&] {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_FALSE);
    gl.Disable(GL_CULL_FACE);
    gl.UseProgram(m.background.id);
    gl.UniformMatrix3fv(m.background.ray, 1, GL_FALSE, ray_f);
    gl.Uniform3f(m.background.zenith, m.lighting.zenith.x(), m.lighting.zenith.y(),
                 m.lighting.zenith.z());
    gl.Uniform3f(m.background.horizon, m.lighting.horizon.x(), m.lighting.horizon.y(),
                 m.lighting.horizon.z());
    gl.BindVertexArray(m.empty_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
  };

  long triangles = 0;
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, m.shadow_texture);
  for (int v = 0; v < kVariantCount; ++v) m.SetFrameUniforms(m.lit_programs[v], vp, lvp, shadows);
  m.SetFrameUniforms(m.floor_program, vp, lvp, shadows);
  gl.Disable(GL_BLEND);
  gl.FrontFace(GL_CW);
  gl.CullFace(GL_BACK);
  gl.BindFramebuffer(GL_FRAMEBUFFER, m.resolve_fbo);
  gl.Viewport(0, 0, w, h);
  gl.DepthMask(GL_TRUE);
  gl.ClearDepth(1.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);  // the sky covers every pixel left
  if (layered) {
    if (floor_in_target) m.DrawFloor(&triangles);
    draw_background();
  }
  if (any_items) {
    if (layered) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, m.msaa_fbo);
      gl.ClearColor(0, 0, 0, 0);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (floor_in_target) {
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
      if (draw.color[3] >= 1) m.DrawMeshItem(draw, false, &triangles);
    }
    for (int s = 0; s < kShapeCount; ++s) {
      m.DrawInstances(static_cast<Shape>(s), kOpaqueCast, m.lit_programs[kInstancedVariant], &triangles);
      m.DrawInstances(static_cast<Shape>(s), kOpaque, m.lit_programs[kInstancedVariant], &triangles);
    }
  }
  if (!layered) {
    if (floor_in_target) m.DrawFloor(&triangles);
    draw_background();
  } else if (floor_visible && !floor_in_target && any_items) {
    m.DrawFloor(&triangles);  // seen from below: it hides items, so it goes into their layer
  }
  if (any_items) {
    // X-ray ghosts only where something nearer hides the item; then the
    // translucent items in the order drawn. Colour blends, alpha
    // accumulates coverage (premultiplied, for the composite).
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
      if (draw.x_ray) m.DrawMeshItem(draw, false, &triangles);
    }
    for (int s = 0; s < kShapeCount; ++s) {
      m.DrawInstances(static_cast<Shape>(s), kXRay, m.lit_programs[kInstancedVariant], &triangles);
    }
    for (const Program& p : m.lit_programs) {
      gl.UseProgram(p.id);
      gl.Uniform1f(p.opacity_scale, 1.0f);
    }
    gl.DepthFunc(GL_LESS);
    for (const MeshDraw& draw : m.draws) {
      if (draw.color[3] < 1) m.DrawMeshItem(draw, false, &triangles);
    }
    for (int s = 0; s < kShapeCount; ++s) {
      m.DrawInstances(static_cast<Shape>(s), kTranslucent, m.lit_programs[kInstancedVariant], &triangles);
    }
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_CLIP_DISTANCE0);
    for (const Program& p : m.lit_programs) {
      gl.UseProgram(p.id);
      gl.Uniform4f(p.clip_plane, 0, 0, 0, 1);
    }
    m.DrawOverlay();
    if (layered) {
      // Resolve the layer over the floor and sky: premultiplied "over".
      gl.BindFramebuffer(GL_FRAMEBUFFER, m.resolve_fbo);
      gl.Disable(GL_DEPTH_TEST);
      gl.Disable(GL_CULL_FACE);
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
    gl.Disable(GL_BLEND);
  }
  gl.BindVertexArray(0);
  stats.triangles = triangles;

  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m.resolve_fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  image->Resize(w, h);
  gl.ReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, image->rgb.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  m.ClearFrame();
  m.Check("EndFrame");
  return stats;
}

}  // namespace reach
