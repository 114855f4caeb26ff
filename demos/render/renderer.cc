#include "reach/render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>

#include "render_pass.h"
#include "renderer_impl.h"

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

using namespace render_detail;

struct Renderer::Impl : RendererCore {
  using RendererCore::RendererCore;
};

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
  FrameStats stats;
  stats.items = m.camera_valid ? m.items : 0;
  stats.dropped = m.dropped;
  stats.camera_valid = m.camera_valid;
  stats.overlay_items = m.overlay_items;
  if (!m.camera_valid) m.ClearItems();  // the overlay needs no camera
  Frame frame;
  frame.image = image;
  for (const RenderPass& pass : RenderPasses()) pass.run(m, frame);
  stats.triangles = frame.triangles;
  m.ClearFrame();
  m.Check("EndFrame");
  return stats;
}

}  // namespace reach
