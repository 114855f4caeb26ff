// CollisionWorld's obstacles: added, moved and removed. Convex obstacles keep
// their Bullet shape and a world pose; meshes bake their pose into the
// vertices of a quantized BVH and stay where they were added.
#include <algorithm>
#include <cmath>
#include <utility>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "collision_internal.h"

namespace reach {

using collision_detail::Aabb;
using collision_detail::InRange;
using collision_detail::IsRigid;
using collision_detail::Obstacle;
using collision_detail::ObstacleKind;
using collision_detail::ToBt;
using collision_detail::ToEigen;

namespace collision_detail {

// Hulls keep at most this many points: GJK's support mapping is linear in it.
constexpr int kMaxHullPoints = 64;

std::unique_ptr<btConvexHullShape> MakeHullShape(std::span<const Eigen::Vector3d> points) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Eigen::Vector3d& p : points) hull->addPoint(ToBt(p), false);
  hull->setMargin(0);
  hull->recalcLocalAabb();
  if (hull->getNumPoints() > kMaxHullPoints) {
    // Keep the support points in Bullet's 42 sample directions.
    btShapeHull reduced(hull.get());
    reduced.buildHull(0);
    auto small = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < reduced.numVertices(); ++i) {
      small->addPoint(reduced.getVertexPointer()[i], false);
    }
    small->setMargin(0);
    small->recalcLocalAabb();
    hull = std::move(small);
  }
  return hull;
}

void PlaceObstacle(Obstacle* ob, const Eigen::Isometry3d& pose_ws) {
  ob->pose_ws = pose_ws;
  switch (ob->kind) {
    case ObstacleKind::kBox: {
      ob->tf = ToBt(pose_ws);
      const Eigen::Vector3d extent = pose_ws.linear().cwiseAbs() * ob->half_extents;
      ob->box = {pose_ws.translation() - extent, pose_ws.translation() + extent};
      break;
    }
    case ObstacleKind::kSphere:
      ob->tf = btTransform(btQuaternion::getIdentity(), ToBt(pose_ws.translation()));
      ob->a = ob->b = pose_ws.translation();
      ob->box = SegmentAabb(ob->a, ob->b, ob->radius);
      break;
    case ObstacleKind::kCapsule:
      ob->tf = ToBt(pose_ws);
      ob->a = pose_ws * Eigen::Vector3d(0, 0, -ob->half_length);
      ob->b = pose_ws * Eigen::Vector3d(0, 0, ob->half_length);
      ob->box = SegmentAabb(ob->a, ob->b, ob->radius);
      break;
    case ObstacleKind::kHull: {
      ob->tf = ToBt(pose_ws);
      btVector3 lo, hi;
      ob->convex->getAabb(ob->tf, lo, hi);
      ob->box = {ToEigen(lo), ToEigen(hi)};
      break;
    }
    case ObstacleKind::kMesh: break;  // baked into the vertices
  }
}

}  // namespace collision_detail

namespace {

std::unique_ptr<Obstacle> NewObstacle(std::string name, ObstacleKind kind) {
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = kind;
  return ob;
}

}  // namespace

AddObstacleResult CollisionWorld::AddBox(std::string name, const Eigen::Isometry3d& pose_ws,
                                         const Eigen::Vector3d& half_extents) {
  if (!IsRigid(pose_ws) || !InRange(half_extents) || (half_extents.array() <= 0).any()) {
    return {};
  }
  auto ob = NewObstacle(std::move(name), ObstacleKind::kBox);
  auto box = std::make_unique<btBoxShape>(ToBt(half_extents));
  box->setMargin(0);  // exact corners; EPA handles penetration
  ob->convex = std::move(box);
  ob->half_extents = half_extents;
  ob->hull_point = half_extents;
  collision_detail::PlaceObstacle(ob.get(), pose_ws);
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddSphere(std::string name, const Eigen::Vector3d& center_ws,
                                            double radius) {
  if (!InRange(center_ws) || !InRange(radius) || radius <= 0) return {};
  auto ob = NewObstacle(std::move(name), ObstacleKind::kSphere);
  ob->convex = std::make_unique<btSphereShape>(radius);
  ob->radius = radius;
  collision_detail::PlaceObstacle(ob.get(), Eigen::Isometry3d(Eigen::Translation3d(center_ws)));
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddCapsule(std::string name, const Eigen::Isometry3d& pose_ws,
                                             double radius, double half_length) {
  if (!IsRigid(pose_ws) || !InRange(radius) || radius <= 0 || !InRange(half_length) ||
      half_length < 0) {
    return {};
  }
  auto ob = NewObstacle(std::move(name), ObstacleKind::kCapsule);
  ob->convex = std::make_unique<btCapsuleShapeZ>(radius, 2 * half_length);
  ob->radius = radius;
  ob->half_length = half_length;
  collision_detail::PlaceObstacle(ob.get(), pose_ws);
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddHull(std::string name, const Eigen::Isometry3d& pose_ws,
                                          std::span<const Eigen::Vector3d> points) {
  AddObstacleResult r;
  if (!IsRigid(pose_ws)) return r;
  for (const Eigen::Vector3d& p : points) {
    if (!InRange(p)) return r;
  }
  if (!collision_detail::HasVolume(points)) {
    r.status = CollisionStatus::kDegenerateHull;
    return r;
  }
  auto ob = NewObstacle(std::move(name), ObstacleKind::kHull);
  std::unique_ptr<btConvexHullShape> hull = collision_detail::MakeHullShape(points);
  ob->hull_point = ToEigen(hull->getUnscaledPoints()[0]);
  ob->convex = std::move(hull);
  collision_detail::PlaceObstacle(ob.get(), pose_ws);
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddMesh(std::string name, const Eigen::Isometry3d& pose_ws,
                                          std::span<const Eigen::Vector3d> vertices,
                                          std::span<const int> indices,
                                          const MeshOptions& options) {
  AddObstacleResult r;
  if (!IsRigid(pose_ws) || indices.size() % 3 != 0) return r;
  if (vertices.empty() || indices.empty()) {
    r.status = CollisionStatus::kEmptyMesh;
    return r;
  }
  for (const Eigen::Vector3d& v : vertices) {
    if (!InRange(v)) return r;
  }
  const int n = static_cast<int>(vertices.size());
  for (const int i : indices) {
    if (i < 0 || i >= n) {
      r.status = CollisionStatus::kIndexOutOfRange;
      return r;
    }
  }
  auto ob = NewObstacle(std::move(name), ObstacleKind::kMesh);
  ob->pose_ws = pose_ws;
  ob->closed = options.closed;
  ob->vertices.reserve(vertices.size() * 3);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3d& v : vertices) {
    const Eigen::Vector3d w = pose_ws * v;
    ob->vertices.insert(ob->vertices.end(), {w.x(), w.y(), w.z()});
  }
  ob->indices.reserve(indices.size());
  for (size_t t = 0; t < indices.size(); t += 3) {
    const Eigen::Vector3d& a = vertices[static_cast<size_t>(indices[t])];
    const Eigen::Vector3d& b = vertices[static_cast<size_t>(indices[t + 1])];
    const Eigen::Vector3d& c = vertices[static_cast<size_t>(indices[t + 2])];
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(),
                                     (a - c).squaredNorm()});
    // Zero area, or a sliver whose normal is noise.
    if (!((b - a).cross(c - a).norm() > 1e-12 * longest) || longest <= 1e-24) {
      ++r.degenerate_triangles;
      continue;
    }
    ob->indices.insert(ob->indices.end(), {indices[t], indices[t + 1], indices[t + 2]});
    for (const Eigen::Vector3d* v : {&a, &b, &c}) {
      const Eigen::Vector3d w = pose_ws * *v;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
  }
  ob->triangles = static_cast<int>(ob->indices.size() / 3);
  if (ob->triangles == 0) {
    r.status = CollisionStatus::kEmptyMesh;
    return r;
  }
  ob->box = {lo, hi};
  btIndexedMesh part;
  part.m_numTriangles = ob->triangles;
  part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(ob->indices.data());
  part.m_triangleIndexStride = 3 * static_cast<int>(sizeof(int));
  part.m_numVertices = n;
  part.m_vertexBase = reinterpret_cast<const unsigned char*>(ob->vertices.data());
  part.m_vertexStride = 3 * static_cast<int>(sizeof(btScalar));
  part.m_indexType = PHY_INTEGER;
  part.m_vertexType = PHY_DOUBLE;
  ob->mesh = std::make_unique<btTriangleIndexVertexArray>();
  ob->mesh->addIndexedMesh(part, PHY_INTEGER);
  ob->bvh = std::make_unique<btBvhTriangleMeshShape>(ob->mesh.get(), true, true);
  // The stackless walks write a global statistic; the recursive one does not.
  ob->bvh->getOptimizedBvh()->setTraversalMode(btQuantizedBvh::TRAVERSAL_RECURSIVE);
  const int degenerate = r.degenerate_triangles;
  r = impl_->Insert(std::move(ob));
  r.degenerate_triangles = degenerate;
  return r;
}

CollisionStatus CollisionWorld::SetObstacleTransform(ObstacleId id,
                                                     const Eigen::Isometry3d& pose_ws) {
  Obstacle* ob = impl_->FindObstacle(id);
  if (ob == nullptr) return CollisionStatus::kUnknownId;
  if (ob->kind == ObstacleKind::kMesh) return CollisionStatus::kNotMovable;
  if (!IsRigid(pose_ws)) return CollisionStatus::kInvalidInput;
  collision_detail::PlaceObstacle(ob, pose_ws);
  if (impl_->listener != nullptr) impl_->listener->ObstacleMoved(*ob);
  return CollisionStatus::kOk;
}

CollisionStatus CollisionWorld::GetObstacleTransform(ObstacleId id,
                                                     Eigen::Isometry3d* pose_ws) const {
  const Obstacle* ob = impl_->FindObstacle(id);
  if (ob == nullptr) return CollisionStatus::kUnknownId;
  *pose_ws = ob->pose_ws;
  return CollisionStatus::kOk;
}

CollisionStatus CollisionWorld::RemoveObstacle(ObstacleId id) {
  const Obstacle* ob = impl_->FindObstacle(id);
  if (ob == nullptr) return CollisionStatus::kUnknownId;
  if (impl_->listener != nullptr) impl_->listener->ObstacleRemoved(*ob);
  for (std::unique_ptr<collision_detail::Body>& body : impl_->bodies) {
    if (body) collision_detail::ForgetObstacle(body.get(), id);
  }
  impl_->triangle_count -= ob->triangles;
  std::erase(impl_->live, ob);
  impl_->obstacles[id.value - 1].reset();
  return CollisionStatus::kOk;
}

int CollisionWorld::ObstacleCount() const { return static_cast<int>(impl_->live.size()); }
int CollisionWorld::TriangleCount() const { return impl_->triangle_count; }

std::string_view CollisionWorld::ObstacleName(ObstacleId id) const {
  const Obstacle* ob = impl_->FindObstacle(id);
  return ob != nullptr ? std::string_view(ob->name) : std::string_view();
}

}  // namespace reach
