// The renderer's state and its GL objects, shared by renderer.cc (setup,
// uploads and the items a frame records) and the passes that draw a frame
// (render_pass.h). Private to reach::render.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "egl_context.h"
#include "gl_api.h"
#include "reach/render/renderer.h"
#include "shaders.h"

namespace reach::render_detail {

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

inline void ToFloat16(const Eigen::Matrix4d& m, float out[16]) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = static_cast<float>(m(r, c));  // column-major
  }
}

// Renderer::Impl: everything a Renderer owns.
struct RendererCore {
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

  explicit RendererCore(const RendererOptions& o);
  ~RendererCore();
  RendererCore(const RendererCore&) = delete;
  RendererCore& operator=(const RendererCore&) = delete;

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

}  // namespace reach::render_detail
