// Private to reach::ik: rotations as rotation vectors (axis times angle),
// shared by the reach motions (reach_motion.cc) and the tracker (tracking.cc).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reach::ik_detail {

// Rotation of angle |r| about r / |r|, exact for small |r| (series).
inline Eigen::Quaterniond Exp(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  const double half = 0.5 * angle;
  const double k = angle < 1e-6 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
  return Eigen::Quaterniond(std::cos(half), k * r.x(), k * r.y(), k * r.z());
}

// Inverse of Exp along the shortest arc: angle in [0, pi].
inline Eigen::Vector3d Log(const Eigen::Quaterniond& q) {
  const double sign = q.w() < 0 ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Eigen::Vector3d v = sign * q.vec();
  const double s = v.norm();
  const double angle = 2.0 * std::atan2(s, w);
  const double k = s < 1e-9 ? 2.0 / w : angle / s;
  return k * v;
}

}  // namespace reach::ik_detail
