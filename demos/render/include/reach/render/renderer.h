// reach::render: a headless OpenGL 3.3 core renderer through EGL (no window
// system, no GPU needed: Mesa's llvmpipe does), drawing into a 4x MSAA
// framebuffer that is resolved and read back as an Image.
//
// A frame is BeginFrame(camera), any number of Draw* calls, EndFrame(image).
// Draw calls only record what to draw (copying what they need); EndFrame
// renders the shadow map, the background and floor, the opaque items, the
// x-ray ghosts and the translucent items, then reads the pixels. Meshes are
// uploaded once (AddMesh, AddSkinnedMesh); per frame only instance data and
// bone matrices go to the GPU, and nothing is allocated once the frame's
// buffers have grown to their working size.
//
// Colours are sRGB in [0, 1]; lighting is computed in linear space
// (directional sun with a shadow map, hemispheric sky/ground ambient).
// World frame: y up, metres.
//
// Threads: a Renderer owns its EGL context; use it from one thread at a
// time (each call makes its context current on the calling thread). Several
// renderers may live in one process.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/transform.h"
#include "reach/render/camera.h"
#include "reach/render/image.h"
#include "reach/render/mesh.h"

namespace reach {

// Setup failures (no EGL, no GL 3.3 core, shader or framebuffer problems)
// and bad meshes at upload. Its message says what was tried and what to
// install or fix.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class RenderDevice : uint8_t {
  kAuto,      // a GPU (EGL device platform) when there is one, else Mesa surfaceless, else any device
  kSoftware,  // a software rasteriser (llvmpipe): the same pixels on every machine of a kind
  kGpu,       // a GPU or RenderError
};
const char* ToString(RenderDevice device);  // "auto", "software", "gpu"
// "auto", "software" or "gpu"; false (device untouched) for anything else.
bool ParseRenderDevice(std::string_view text, RenderDevice* device);

struct RendererOptions {
  int width = 640, height = 480;  // px, > 0 and within the driver's framebuffer size
  int samples = 4;                // MSAA samples, clamped to the driver's maximum; <= 1: none
  RenderDevice device = RenderDevice::kAuto;
  int shadow_map_size = 2048;     // px; 0: no shadow map at all
};

struct RenderInfo {
  std::string platform;  // EGL platform: "surfaceless", "device (/dev/dri/renderD128)", ...
  std::string vendor, renderer, version;  // GL_VENDOR, GL_RENDERER, GL_VERSION
  int samples = 0;                         // MSAA samples in use (0: none)
  int shadow_map_size = 0;                 // px, 0: no shadows
};

struct Lighting {
  Eigen::Vector3d to_light = Eigen::Vector3d(0.5, 1.0, 0.7);  // world, toward the sun; normalised on use
  Eigen::Vector3f sun = Eigen::Vector3f(1.0f, 0.95f, 0.88f);  // linear radiance
  Eigen::Vector3f sky = Eigen::Vector3f(0.34f, 0.38f, 0.46f);  // linear ambient from above
  Eigen::Vector3f ground = Eigen::Vector3f(0.16f, 0.15f, 0.14f);  // linear ambient from below
  Eigen::Vector3f zenith = Eigen::Vector3f(0.36f, 0.50f, 0.70f);   // sRGB background, straight up
  Eigen::Vector3f horizon = Eigen::Vector3f(0.85f, 0.87f, 0.89f);  // sRGB background at the horizon
  bool shadows = true;
  // The world region the shadow map covers (a sphere, m): what lies inside
  // casts and receives shadows.
  Eigen::Vector3d shadow_centre = Eigen::Vector3d(0, 0.9, 0);
  double shadow_radius = 2.5;
};

struct FloorStyle {
  bool visible = true;
  double height = 0;                                 // world y of the floor, m
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // world (x, z) of the checker origin and fade centre
  double cell = 0.5;                                 // checker square, m, > 0
  double extent = 40;                                // half size of the square drawn, m
  double fade_start = 6, fade_end = 20;              // m from the centre: fades into the horizon colour
  Eigen::Vector3f color_a = Eigen::Vector3f(0.74f, 0.72f, 0.68f);  // sRGB
  Eigen::Vector3f color_b = Eigen::Vector3f(0.62f, 0.60f, 0.57f);  // sRGB
};

// How an item is drawn. Converts from a colour: DrawSphere(p, r, Rgb(0xd03030)).
struct Style {
  Eigen::Vector3f color = Eigen::Vector3f::Ones();  // sRGB, multiplies a mesh's vertex colours
  float opacity = 1;          // < 1: blended after the opaque items, casts no shadow
  bool x_ray = false;         // also shown faintly where other geometry hides it
  bool casts_shadow = true;
  bool lit = true;            // false: flat colour (markers that must read at any angle)

  Style() = default;
  Style(const Eigen::Vector3f& c) : color(c) {}  // NOLINT: implicit on purpose
  Style& Opacity(float value) { opacity = value; return *this; }
  Style& XRay(bool value = true) { x_ray = value; return *this; }
  Style& Shadow(bool value) { casts_shadow = value; return *this; }
  Style& Lit(bool value) { lit = value; return *this; }
};

struct MeshId {
  uint32_t value = 0;
  bool valid() const { return value != 0; }
  friend bool operator==(MeshId, MeshId) = default;
};
struct SkinnedMeshId {
  uint32_t value = 0;
  bool valid() const { return value != 0; }
  friend bool operator==(SkinnedMeshId, SkinnedMeshId) = default;
};

struct FrameStats {
  int items = 0;          // meshes and shape instances drawn (a capsule is three: tube and two caps)
  long triangles = 0;     // triangles in the main pass
  int overlay_items = 0;  // 2D overlay shapes drawn
  int dropped = 0;        // items left out: non-finite input, non-positive size, unknown id, too few bones
  bool camera_valid = true;  // false: the frame shows only the background
};

// Maps a figure's coordinates (x right, y up, any unit) into a pixel
// rectangle of the overlay, the same scale on both axes: the figure box is
// centred in the rectangle and as large as fits.
class PlotFrame {
 public:
  // `figure_lo` < `figure_hi` and `pixel_lo` < `pixel_hi` componentwise
  // (pixel_lo the rectangle's top-left corner); else the map is the identity.
  PlotFrame(const Eigen::Vector2d& figure_lo, const Eigen::Vector2d& figure_hi,
            const Eigen::Vector2d& pixel_lo, const Eigen::Vector2d& pixel_hi);

  Eigen::Vector2d ToPixel(const Eigen::Vector2d& figure) const;
  // Pixels per figure unit.
  double scale() const { return scale_; }

 private:
  Eigen::Vector2d figure_centre_ = Eigen::Vector2d::Zero(), pixel_centre_ = Eigen::Vector2d::Zero();
  double scale_ = 1;
  bool flip_ = false;  // identity map: y stays as given
};

class Renderer {
 public:
  // Creates the EGL context, framebuffers, shadow map and shaders. Throws
  // RenderError saying what failed and what to install.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const RenderInfo& info() const;
  int width() const;
  int height() const;

  void SetLighting(const Lighting& lighting);
  const Lighting& lighting() const;
  void SetFloor(const FloorStyle& floor);
  const FloorStyle& floor() const;

  // Uploads a mesh once. Throws RenderError with Validate()'s reason.
  MeshId AddMesh(const MeshData& mesh);
  // Weights are normalised per vertex on upload. Throws RenderError with
  // Validate()'s reason.
  SkinnedMeshId AddSkinnedMesh(const SkinnedMeshData& mesh);
  // Frees the GPU buffers; the id stays invalid (ids are never reused).
  // Unknown ids are ignored.
  void RemoveMesh(MeshId id);
  void RemoveSkinnedMesh(SkinnedMeshId id);
  // Joints a pose must have to draw the mesh (its highest influencing bone + 1),
  // 0 for an unknown id.
  int RequiredJoints(SkinnedMeshId id) const;

  // Starts a frame (recording; drops what an unfinished frame recorded).
  // False for an invalid camera (IsValid): the frame then shows only the
  // background.
  bool BeginFrame(const Camera& camera);

  // Draws record and never throw; an item with bad input is dropped and
  // counted in FrameStats::dropped.
  void DrawMesh(MeshId id, const Eigen::Isometry3d& world_from_mesh, const Style& style = {});
  // Linear blend skinning on the GPU with pose_model[j] (the joints' model
  // space transforms, as Pose::model) and the mesh's bind transforms, then
  // placed by world_from_model.
  void DrawSkinnedMesh(SkinnedMeshId id, const Eigen::Isometry3d& world_from_model,
                       std::span<const Transform> pose_model, const Style& style = {});
  void DrawBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_extents,
               const Style& style);
  void DrawSphere(const Eigen::Vector3d& centre, double radius, const Style& style);
  void DrawCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                   const Style& style);
  // Capped cylinder from a to b.
  void DrawCylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                    const Style& style);
  // Cone with its base disc at `base` and its tip at `apex`.
  void DrawCone(const Eigen::Vector3d& base, const Eigen::Vector3d& apex, double radius,
                const Style& style);
  // Shaft of `radius` and a head of 2.5 radii ending at `to`.
  void DrawArrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                 const Style& style);
  // A tube of `radius` through the points (closed: back to the first),
  // with round joints where it bends.
  void DrawPolyline(std::span<const Eigen::Vector3d> points, double radius, const Style& style,
                    bool closed = false);
  // A circle of `radius` around `centre` in the plane of `normal`, as a tube.
  void DrawCircle(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius,
                  double tube_radius, const Style& style, int segments = 64);
  // Three bars of full length `size` and width `thickness` along the world axes.
  void DrawCross(const Eigen::Vector3d& centre, double size, double thickness, const Style& style);
  // The frame's axes: x red, y green, z blue.
  void DrawAxes(const Eigen::Isometry3d& frame, double length, double radius);

  // 2D overlay: figures over the 3D frame (or alone), in pixel coordinates
  // as in camera.h (x right, y down, (0, 0) the top-left corner), sizes in
  // pixels. Drawn after every 3D item, in the order recorded, multisampled,
  // neither lit nor depth-tested; only Style::color and opacity are used
  // (translucent shapes that overlap blend twice where they do). Drawn even
  // when the camera is invalid. PlotFrame maps figure coordinates to pixels.
  void DrawLine2D(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width,
                  const Style& style);
  // Segments of `width` with round joints (closed: back to the first point).
  void DrawPolyline2D(std::span<const Eigen::Vector2d> points, double width, const Style& style,
                      bool closed = false);
  // A filled disc.
  void DrawPoint2D(const Eigen::Vector2d& centre, double radius, const Style& style);
  // The outline of the ellipse with semi-axes (a, b) along the directions
  // at `angle` (rad, from +x toward +y) and 90 degrees on.
  void DrawEllipse2D(const Eigen::Vector2d& centre, const Eigen::Vector2d& semi_axes, double angle,
                     double width, const Style& style, int segments = 96);
  void FillTriangle2D(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                      const Style& style);
  // The axis-aligned rectangle between two corners.
  void FillRect2D(const Eigen::Vector2d& corner, const Eigen::Vector2d& opposite,
                  const Style& style);
  // A convex polygon (a fan from the first point).
  void FillConvexPolygon2D(std::span<const Eigen::Vector2d> points, const Style& style);

  // Renders what was recorded and reads it into `image` (resized to
  // width x height; its buffer is reused). Throws RenderError only when the
  // GL itself fails (out of memory, lost context).
  FrameStats EndFrame(Image* image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reach
