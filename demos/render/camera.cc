#include "reach/render/camera.h"

#include <algorithm>
#include <cmath>

namespace reach {

bool IsValid(const Camera& camera) {
  if (!camera.eye.allFinite() || !camera.target.allFinite() || !camera.up.allFinite()) return false;
  if (!std::isfinite(camera.fov_y) || !std::isfinite(camera.near) || !std::isfinite(camera.far)) {
    return false;
  }
  const Eigen::Vector3d forward = camera.target - camera.eye;
  const double length = forward.norm();
  const double up_length = camera.up.norm();
  if (!(length > 1e-12) || !(up_length > 1e-12)) return false;
  if (forward.cross(camera.up).norm() <= 1e-9 * length * up_length) return false;
  return camera.fov_y > 0 && camera.fov_y < 3.14159 && camera.near > 0 && camera.far > camera.near;
}

Eigen::Matrix4d ViewMatrix(const Camera& camera) {
  const Eigen::Vector3d f = (camera.target - camera.eye).normalized();
  const Eigen::Vector3d s = f.cross(camera.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(camera.eye);
  view(1, 3) = -u.dot(camera.eye);
  view(2, 3) = f.dot(camera.eye);
  return view;
}

Eigen::Matrix4d ProjectionMatrix(const Camera& camera, double aspect) {
  const double t = 1.0 / std::tan(camera.fov_y / 2);
  const double n = camera.near, f = camera.far;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = t / aspect;
  projection(1, 1) = t;
  projection(2, 2) = -(f + n) / (f - n);
  projection(2, 3) = -2 * f * n / (f - n);
  projection(3, 2) = -1;
  return projection;
}

std::optional<Eigen::Vector3d> ProjectToPixel(const Camera& camera, int width, int height,
                                              const Eigen::Vector3d& point_ws) {
  if (!IsValid(camera) || width <= 0 || height <= 0 || !point_ws.allFinite()) return std::nullopt;
  const Eigen::Vector4d view = ViewMatrix(camera) * point_ws.homogeneous();
  const double depth = -view.z();
  if (depth < camera.near) return std::nullopt;
  const Eigen::Vector4d clip =
      ProjectionMatrix(camera, static_cast<double>(width) / height) * view;
  const double x_ndc = clip.x() / clip.w(), y_ndc = clip.y() / clip.w();
  return Eigen::Vector3d((x_ndc * 0.5 + 0.5) * width, (0.5 - y_ndc * 0.5) * height, depth);
}

Camera FrameBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                const Eigen::Vector3d& view_direction, double aspect, double fov_y, double margin) {
  Camera camera;
  camera.fov_y = fov_y;
  camera.target = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * (hi - lo).norm(), 1e-3) * std::max(margin, 1.0);
  const double fov_x = 2 * std::atan(std::tan(fov_y / 2) * aspect);
  const double half_fov = 0.5 * std::min(fov_y, fov_x);
  const double distance = radius / std::sin(half_fov);
  Eigen::Vector3d direction = view_direction.normalized();
  if (!direction.allFinite()) direction = Eigen::Vector3d(0, 0, -1);
  camera.eye = camera.target - distance * direction;
  // Straight down (or up) views need another up vector.
  camera.up = std::abs(direction.y()) > 0.99 ? Eigen::Vector3d(0, 0, -1) : Eigen::Vector3d::UnitY();
  camera.near = std::max(1e-3, 0.05 * (distance - radius));
  camera.far = distance + 4 * radius + 10;
  return camera;
}

}  // namespace reach
