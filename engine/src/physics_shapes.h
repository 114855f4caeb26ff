// The physics layer's shapes and mass properties: Bullet shapes for dynamic
// and kinematic bodies (margins that keep boxes their size), and the frame
// and inertia of a body's mass (exact for boxes, spheres, capsules and
// hulls of uniform density). Internal to engine/src.
#pragma once

#include <memory>
#include <span>

#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/physics_world.h"

namespace reach::physics_detail {

// Where a body's mass is: the principal frame in the body frame (the
// shape's centroid, axes along the principal moments), and the moments, per
// unit mass (m^2).
struct MassFrame {
  Eigen::Isometry3d com_in_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};

// False when the shape has no volume. Meshes have none.
bool ComputeMassFrame(const BodyShape& shape, std::span<const Eigen::Vector3d> hull_points,
                      MassFrame* out);

// The simulation's shape of a non-mesh body, in its principal frame
// (hull_points: the hull as the collision world keeps it, body frame).
std::unique_ptr<btCollisionShape> MakeDynamicsShape(const BodyShape& shape,
                                                    std::span<const Eigen::Vector3d> hull_points,
                                                    const MassFrame& frame);

}  // namespace reach::physics_detail
