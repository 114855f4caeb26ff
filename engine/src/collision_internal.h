// The collision world's data, shared by its bookkeeping (collision_world.cc),
// its narrow phase (collision_narrow_phase.cc) and its self-collision filter
// (self_collision_filter.cc). Internal to engine/src: Bullet types are fine here.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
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


enum class ObstacleKind : uint8_t { kBox, kSphere, kCapsule, kHull, kMesh };

struct Obstacle {
  std::string name;
  ObstacleId id;
  ObstacleKind kind = ObstacleKind::kBox;
  Aabb box;  // world
  Eigen::Isometry3d pose_ws = Eigen::Isometry3d::Identity();  // as added or last moved
  // Convex kinds: Bullet shape at tf (the pose); spheres and capsules also as
  // segment a-b swept by radius (a == b for spheres), world.
  btTransform tf = btTransform::getIdentity();
  std::unique_ptr<btConvexShape> convex;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0;
  double half_length = 0;                                     // capsules, along local z
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();     // boxes
  Eigen::Vector3d hull_point = Eigen::Vector3d::Zero();       // boxes, hulls: a vertex, local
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
  std::unique_ptr<btConvexShape> owned;  // the body's own parts' shape
  // Capsule along local z, or hull in its local frame: `owned`, or an
  // attached obstacle's shape.
  const btConvexShape* convex = nullptr;
  Eigen::Vector3d hull_point = Eigen::Vector3d::Zero();  // a hull vertex, bone frame
  const Obstacle* attached = nullptr;  // an attached obstacle's slot
  bool active = true;                  // false: a detached slot, in no query
};

inline std::string_view NameOf(const Part& part) {
  return part.attached != nullptr ? std::string_view(part.attached->name) : std::string_view(part.name);
}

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

// An obstacle some of a body's parts do not test.
struct ObstacleFilter {
  ObstacleId obstacle;
  uint64_t disabled = 0;  // bit i: part i skips it (SetObstaclePairEnabled)
  bool attached = false;  // the body carries it: every part skips it
};

// Pair matrices have rows of kMaxBodyParts so that attachments need no resize.
inline size_t PairIndex(int i, int j) { return static_cast<size_t>(i * kMaxBodyParts + j); }

struct Body {
  std::vector<int> parents;
  std::vector<int> depth;          // per bone: 0 for roots
  std::vector<uint8_t> carries;    // per bone: one of the body's own parts is on it
  int adjacent_hops = 1;           // SelfCollisionFilter::adjacent_hops
  int own_parts = 0;               // the parts AddBody got; attachments follow them
  std::vector<Part> parts;         // capacity kMaxBodyParts
  std::vector<Eigen::Isometry3d> bones_ws;
  std::vector<PartPose> poses;         // parts at bones_ws
  std::vector<uint64_t> tested;        // row i, bit j: pair (i, j) is tested
  std::vector<SelfPairState> filter;   // kMaxBodyParts^2 (PairIndex), what the filter decided
  std::vector<SelfPairState> state;    // the same after user overrides
  std::vector<ObstacleFilter> obstacle_filters;
  int PartCount() const { return static_cast<int>(parts.size()); }
  // Whether part i skips obstacle `id` (a filter, or the obstacle is attached).
  bool Skips(ObstacleId id, int i) const {
    for (const ObstacleFilter& f : obstacle_filters) {
      if (f.obstacle == id) return f.attached || ((f.disabled >> i) & 1) != 0;
    }
    return false;
  }
};

// Told of obstacles and bodies as they come and go (the physics world keeps
// its dynamics world in step with them). Called with the item still alive.
class CollisionListener {
 public:
  virtual void ObstacleAdded(const Obstacle& obstacle) = 0;
  virtual void ObstacleMoved(const Obstacle& obstacle) = 0;
  virtual void ObstacleRemoved(const Obstacle& obstacle) = 0;
  virtual void BodyAdded(CharacterBodyId id, const Body& body) = 0;
  virtual void BodyRemoved(CharacterBodyId id, const Body& body) = 0;

 protected:
  ~CollisionListener() = default;
};

class Collector;

// A hull shape of the points (margin 0), reduced to the support points in
// Bullet's 42 sample directions when there are more than 64. The points
// must have volume (HasVolume).
std::unique_ptr<btConvexHullShape> MakeHullShape(std::span<const Eigen::Vector3d> points);
// Sets a convex obstacle's pose, Bullet transform, segment and box.
void PlaceObstacle(Obstacle* ob, const Eigen::Isometry3d& pose_ws);
// Drops the body's filter of the obstacle and detaches it (it is going).
void ForgetObstacle(Body* body, ObstacleId id);

}  // namespace reach::collision_detail

namespace reach {

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<collision_detail::Obstacle>> obstacles;  // by id - 1; null once removed
  std::vector<const collision_detail::Obstacle*> live;  // present obstacles, in id order
  std::vector<std::unique_ptr<collision_detail::Body>> bodies;  // by id - 1; null once removed
  int triangle_count = 0;
  collision_detail::CollisionListener* listener = nullptr;

  ~Impl();
  collision_detail::Obstacle* FindObstacle(ObstacleId id) const {
    if (id.value == 0 || id.value > obstacles.size()) return nullptr;
    return obstacles[id.value - 1].get();
  }
  collision_detail::Body* FindBody(CharacterBodyId id) const {
    if (id.value == 0 || id.value > bodies.size()) return nullptr;
    return bodies[id.value - 1].get();
  }
  AddObstacleResult Insert(std::unique_ptr<collision_detail::Obstacle> ob);
  // Part `i` (at `pose`) against every obstacle. Returns true to stop.
  bool Environment(const collision_detail::Body& body, int i, const collision_detail::PartPose& pose,
                   double threshold, collision_detail::Collector& out) const;
  // Parts i and j at the given poses, if their pair is tested. True to stop.
  static bool SelfPair(const collision_detail::Body& body, int i, const collision_detail::PartPose& pi,
                       int j, const collision_detail::PartPose& pj, double threshold,
                       collision_detail::Collector& out);
};

namespace collision_detail {

// The other engine units' door to a world's data (CollisionWorld befriends it).
struct Access {
  using Impl = CollisionWorld::Impl;
  static Impl& Of(CollisionWorld& world) { return *world.impl_; }
  static const Impl& Of(const CollisionWorld& world) { return *world.impl_; }
};

}  // namespace collision_detail
}  // namespace reach
