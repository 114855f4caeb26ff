// Rigid transforms written the short way in the engine's tests.
//
// Header-only.
#pragma once

#include <Eigen/Geometry>

namespace reach::testing {

// The transform placing a frame at `p`, turned by `r`.
inline Eigen::Isometry3d At(const Eigen::Vector3d& p,
                            const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = p;
  return t;
}

// A rotation of `angle` rad about `axis` (any length but zero).
inline Eigen::Matrix3d Rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

}  // namespace reach::testing
