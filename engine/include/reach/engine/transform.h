// A rigid transform as translation + unit quaternion: what a joint's local and
// model-space placement is (no scale: the IK is metric).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reach {

struct Transform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // m
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // unit

  static Transform Identity() { return {}; }

  // this * other: apply `other` first, then this.
  Transform operator*(const Transform& other) const {
    return {translation + rotation * other.translation, rotation * other.rotation};
  }
  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const {
    return rotation * point + translation;
  }
  Transform Inverse() const {
    const Eigen::Quaterniond inv = rotation.conjugate();
    return {-(inv * translation), inv};
  }
  // The rotation is normalized first: a quaternion IsUnit accepts (| |q| - 1 |
  // up to 1e-6) gives a matrix up to ~8e-6 off orthonormal, which the
  // collision world's rigidity check (1e-6) refuses.
  Eigen::Isometry3d ToIsometry() const {
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.linear() = rotation.normalized().toRotationMatrix();
    iso.translation() = translation;
    return iso;
  }
};

}  // namespace reach
