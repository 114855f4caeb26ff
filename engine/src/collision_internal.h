// The collision world's data, shared by its bookkeeping (collision_world.cc),
// its narrow phase (collision_narrow_phase.cc) and its self-collision filter
// (self_collision_filter.cc). Internal to engine/src: Bullet types are fine here.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

#include "collision_geometry.h"
#include "reach/engine/collision_world.h"

namespace reach::collision_detail {

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btTransform ToBt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return btTransform(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                 r(2, 1), r(2, 2)),
                     ToBt(t.translation()));
}

// The result of one pair: signed distance (< 0: penetrating, m), the point
// on the other's surface and the unit normal from the other toward the part.
struct Hit {
  double distance = INFINITY;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
};


enum class ObstacleKind : uint8_t { kBox, kSphere, kCapsule, kMesh };

struct Obstacle {
  std::string name;
  ObstacleId id;
  ObstacleKind kind = ObstacleKind::kBox;
  Aabb box;  // world
  // Primitives: Bullet shape at tf; spheres and capsules also as segment a-b
  // swept by radius (a == b for spheres), world.
  btTransform tf = btTransform::getIdentity();
  std::unique_ptr<btConvexShape> convex;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0;
  // Meshes: world-space vertices (the pose is baked in) and their BVH.
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> bvh;
  bool closed = false;
  int triangles = 0;
};

struct Part {
  std::string name;
  int bone = -1;
  PartShape shape = PartShape::kCapsule;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // bone frame
  double radius = 0;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // shape frame in the bone frame
  std::unique_ptr<btConvexShape> convex;  // capsule along local z, or hull in the bone frame
  Eigen::Vector3d hull_point = Eigen::Vector3d::Zero();  // a hull vertex, bone frame
  std::vector<int> ancestry;  // its bone, that bone's parent, ..., the root
};

// A part placed in the world. Left uninitialised by default: queries keep
// an array of kMaxBodyParts of them on the stack and fill only what moves.
struct PartPose {
  Eigen::Vector3d a, b;  // capsule segment (hulls: a hull vertex in both)
  btTransform tf;        // the shape's frame
  Eigen::Vector3d box_min, box_max;
  Aabb Box() const { return {box_min, box_max}; }
};

inline PartPose PoseOf(const Part& part, const Eigen::Isometry3d& bone_ws) {
  PartPose pose;
  pose.tf = ToBt(bone_ws * part.local);
  if (part.shape == PartShape::kCapsule) {
    pose.a = bone_ws * part.a;
    pose.b = bone_ws * part.b;
    const Aabb box = collision_detail::SegmentAabb(pose.a, pose.b, part.radius);
    pose.box_min = box.min;
    pose.box_max = box.max;
  } else {
    pose.a = pose.b = bone_ws * part.hull_point;
    btVector3 lo, hi;
    part.convex->getAabb(pose.tf, lo, hi);
    pose.box_min = ToEigen(lo);
    pose.box_max = ToEigen(hi);
  }
  return pose;
}

struct Body {
  std::vector<int> parents;
  std::vector<Part> parts;
  std::vector<Eigen::Isometry3d> bones_ws;
  std::vector<PartPose> poses;         // parts at bones_ws
  std::vector<uint64_t> tested;        // row i, bit j: pair (i, j) is tested
  std::vector<SelfPairState> filter;   // n x n, what the filter decided
  std::vector<SelfPairState> state;    // n x n, after user overrides
  int PartCount() const { return static_cast<int>(parts.size()); }
};

}  // namespace reach::collision_detail
