// A pinhole camera in the world frame (y up, metres) and the matrices the
// renderer draws with. Pixel coordinates: x right, y down, (0, 0) at the
// image's top-left corner, pixel (i, j) covers [i, i+1) x [j, j+1).
#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reach {

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(0, 1.5, 3.5);    // world, m
  Eigen::Vector3d target = Eigen::Vector3d(0, 1.0, 0);   // world point looked at, m
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();         // world, need not be unit
  double fov_y = 0.785398163397448;                      // vertical field of view, rad (45 deg)
  double near = 0.05;                                    // m, > 0
  double far = 100;                                      // m, > near
};

// Finite, eye != target, up not parallel to the view direction,
// fov_y in (0, pi), 0 < near < far.
bool IsValid(const Camera& camera);

// World to camera (OpenGL convention: the camera looks down -z, y up).
Eigen::Matrix4d ViewMatrix(const Camera& camera);
// Camera to clip space (OpenGL convention: depth in [-1, 1]); aspect = width / height.
Eigen::Matrix4d ProjectionMatrix(const Camera& camera, double aspect);

// Where a world point lands in a width x height image: (x, y) in pixels as
// in the file comment, and z the depth along the view direction (m). None
// when the point is not in front of the near plane or the camera is invalid.
std::optional<Eigen::Vector3d> ProjectToPixel(const Camera& camera, int width, int height,
                                              const Eigen::Vector3d& point_ws);

// A camera looking along `view_direction` (world; from the eye toward the
// scene) at the centre of the box [lo, hi], backed off so that the box's
// bounding sphere fits the smaller of the two fields of view, with
// `margin` (>= 1) times the sphere's radius.
Camera FrameBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                const Eigen::Vector3d& view_direction, double aspect,
                double fov_y = 0.785398163397448, double margin = 1.1);

}  // namespace reach
