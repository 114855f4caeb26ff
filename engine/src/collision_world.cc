// CollisionWorld: obstacles and body parts, culled by AABBs (a linear scan
// over obstacles, Bullet's quantized BVH inside meshes), then tested in
// closed form for capsules (segments against triangles, segments, points) and
// with Bullet's GJK/EPA for everything else (hulls, boxes).
//
// Thread safety: Bullet's stackless BVH walks update a global statistic
// (btQuantizedBvh's maxIterations), a data race under concurrent queries; the
// recursive traversal writes nothing, so every mesh uses it. GJK, EPA and
// the triangle callbacks live on the query's stack.
#include "reach/engine/collision_world.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <utility>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "collision_geometry.h"

namespace reach {

using collision_detail::Aabb;
using collision_detail::ClosestPair;
using collision_detail::IsRigid;

const char* ToString(CollisionStatus status) {
  switch (status) {
    case CollisionStatus::kOk: return "ok";
    case CollisionStatus::kInvalidInput: return "invalid_input";
    case CollisionStatus::kEmptyMesh: return "empty_mesh";
    case CollisionStatus::kIndexOutOfRange: return "index_out_of_range";
    case CollisionStatus::kInvalidSkeleton: return "invalid_skeleton";
    case CollisionStatus::kDegenerateHull: return "degenerate_hull";
    case CollisionStatus::kTooManyParts: return "too_many_parts";
    case CollisionStatus::kUnknownId: return "unknown_id";
  }
  return "unknown";
}

const char* ToString(SelfPairState state) {
  switch (state) {
    case SelfPairState::kTested: return "tested";
    case SelfPairState::kSameBone: return "same_bone";
    case SelfPairState::kAdjacent: return "adjacent";
    case SelfPairState::kRestOverlap: return "rest_overlap";
    case SelfPairState::kDisabledByUser: return "disabled_by_user";
  }
  return "unknown";
}

namespace {

// Hulls keep at most this many points: GJK's support mapping is linear in it.
constexpr int kMaxHullPoints = 64;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btTransform ToBt(const Eigen::Isometry3d& t) {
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

Hit CapsuleCapsule(const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, double r1,
                   const Eigen::Vector3d& a2, const Eigen::Vector3d& b2, double r2) {
  const ClosestPair c = collision_detail::ClosestSegmentSegment(a1, b1, a2, b2);
  const double d = std::sqrt(c.distance_sq);
  Hit hit;
  if (d > 1e-12) {
    hit.normal = (c.on_first - c.on_second) / d;
  } else if ((b1 - a1).squaredNorm() > 1e-24) {
    hit.normal = collision_detail::AnyPerpendicular(b1 - a1);  // axes cross: any side
  } else if ((b2 - a2).squaredNorm() > 1e-24) {
    hit.normal = collision_detail::AnyPerpendicular(b2 - a2);
  }
  hit.distance = d - r1 - r2;
  hit.point = c.on_second + r2 * hit.normal;
  return hit;
}

// Bullet's GJK (EPA when penetrating) between two convex shapes. Returns
// false when neither could produce a result (degenerate simplices).
bool Gjk(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
         const btTransform& tb, Hit* hit) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&a, &b, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = ta;
  input.m_transformB = tb;
  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr);
  if (!out.m_hasResult || !std::isfinite(out.m_distance)) return false;
  const Eigen::Vector3d n = ToEigen(out.m_normalOnBInWorld);
  const double norm = n.norm();
  if (!(norm > 0.5)) return false;
  hit->distance = out.m_distance;
  hit->point = ToEigen(out.m_pointInWorld);
  hit->normal = n / norm;
  return true;
}

// GJK/EPA within `threshold`. A pair Bullet cannot resolve (degenerate
// simplices, which happen in penetration) counts as touching: the validity
// predicate must not miss a collision.
bool GjkContact(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
                const btTransform& tb, double threshold, Hit* hit) {
  if (!Gjk(a, ta, b, tb, hit)) {
    // Where and which way is unknown: the part's own frame (every caller
    // passes the part first), any normal.
    hit->distance = 0;
    hit->point = ToEigen(ta.getOrigin());
    hit->normal = Eigen::Vector3d::UnitY();
    return true;
  }
  return hit->distance <= threshold;
}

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

PartPose PoseOf(const Part& part, const Eigen::Isometry3d& bone_ws) {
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

// ---------------------------------------------------------------------------
// Narrow phase against meshes

Aabb TriangleAabb(const btVector3* t) {
  const Eigen::Vector3d a = ToEigen(t[0]), b = ToEigen(t[1]), c = ToEigen(t[2]);
  return {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
}

// The deepest contact of a capsule with the triangles Bullet reports.
class CapsuleTriangles final : public btTriangleCallback {
 public:
  CapsuleTriangles(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                   double threshold, const Aabb& query, bool first_only)
      : a_(a), b_(b), radius_(radius), threshold_(threshold), query_(query),
        first_only_(first_only) {}

  void processTriangle(btVector3* t, int /*part*/, int /*index*/) override {
    if (done_ || !TriangleAabb(t).Overlaps(query_)) return;
    const Eigen::Vector3d v0 = ToEigen(t[0]), v1 = ToEigen(t[1]), v2 = ToEigen(t[2]);
    const collision_detail::SegmentTriangle st =
        collision_detail::ClosestSegmentTriangle(a_, b_, v0, v1, v2);
    Hit hit;
    if (st.crosses) {
      hit.distance = -(radius_ + st.exit);
      hit.normal = st.exit_normal;
      hit.point = st.closest.on_second;
    } else {
      const double d = std::sqrt(st.closest.distance_sq);
      hit.distance = d - radius_;
      if (hit.distance > threshold_ || hit.distance >= best_.distance) return;
      if (d > 1e-12) {
        hit.normal = (st.closest.on_first - st.closest.on_second) / d;
      } else {  // touching the triangle: its normal, toward the capsule's middle
        const Eigen::Vector3d n = (v1 - v0).cross(v2 - v0).normalized();
        hit.normal = n.dot(0.5 * (a_ + b_) - v0) >= 0 ? n : Eigen::Vector3d(-n);
      }
      hit.point = st.closest.on_second;
    }
    if (hit.distance > threshold_ || hit.distance >= best_.distance) return;
    best_ = hit;
    found_ = true;
    done_ = first_only_;
  }

  bool found() const { return found_; }
  const Hit& best() const { return best_; }

 private:
  Eigen::Vector3d a_, b_;
  double radius_, threshold_;
  Aabb query_;
  bool first_only_;
  bool found_ = false, done_ = false;
  Hit best_;
};

// The deepest contact of a convex shape (hull) with the reported triangles.
class ConvexTriangles final : public btTriangleCallback {
 public:
  ConvexTriangles(const btConvexShape& shape, const btTransform& tf, double threshold,
                  const Aabb& query, bool first_only)
      : shape_(shape), tf_(tf), threshold_(threshold), query_(query), first_only_(first_only) {}

  void processTriangle(btVector3* t, int /*part*/, int /*index*/) override {
    if (done_ || !TriangleAabb(t).Overlaps(query_)) return;
    btTriangleShape triangle(t[0], t[1], t[2]);
    triangle.setMargin(0);
    Hit hit;
    if (!GjkContact(shape_, tf_, triangle, btTransform::getIdentity(), threshold_, &hit) ||
        hit.distance >= best_.distance) {
      return;
    }
    best_ = hit;
    found_ = true;
    done_ = first_only_;
  }

  bool found() const { return found_; }
  const Hit& best() const { return best_; }

 private:
  const btConvexShape& shape_;
  btTransform tf_;
  double threshold_;
  Aabb query_;
  bool first_only_;
  bool found_ = false, done_ = false;
  Hit best_;
};

// Counts crossings of a ray with the reported triangles.
class RayParity final : public btTriangleCallback {
 public:
  RayParity(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double length)
      : origin_(origin), dir_(dir), length_(length) {}
  void processTriangle(btVector3* t, int /*part*/, int /*index*/) override {
    if (ambiguous_) return;
    const int r = collision_detail::RayTriangleParity(origin_, dir_, length_, ToEigen(t[0]),
                                                      ToEigen(t[1]), ToEigen(t[2]));
    if (r < 0) {
      ambiguous_ = true;
    } else {
      crossings_ += r;
    }
  }
  bool ambiguous() const { return ambiguous_; }
  bool odd() const { return (crossings_ & 1) != 0; }

 private:
  Eigen::Vector3d origin_, dir_;
  double length_;
  int crossings_ = 0;
  bool ambiguous_ = false;
};

// Whether p lies inside a closed mesh: the parity of a ray's crossings, cast
// again in another direction when the first grazes an edge or a vertex.
bool InsideClosedMesh(const Obstacle& mesh, const Eigen::Vector3d& p) {
  if (!mesh.box.Contains(p)) return false;
  // Nearly axis-aligned (a thin query box) but off the axes that tessellated
  // boxes line their edges up with.
  static constexpr double kDirs[3][3] = {
      {1.0, 0.0123, 0.0071}, {0.0093, 1.0, 0.0137}, {0.0111, 0.0067, 1.0}};
  const double length = (mesh.box.max - mesh.box.min).norm() + 1.0;
  bool odd = false;
  for (const auto& d : kDirs) {
    const Eigen::Vector3d dir = Eigen::Vector3d(d[0], d[1], d[2]).normalized();
    const Eigen::Vector3d end = p + length * dir;
    RayParity parity(p, dir, length);
    mesh.bvh->processAllTriangles(&parity, ToBt(p.cwiseMin(end)), ToBt(p.cwiseMax(end)));
    odd = parity.odd();
    if (!parity.ambiguous()) break;
  }
  return odd;
}

// ---------------------------------------------------------------------------
// Pair tests. Each returns whether the pair is within `threshold`.

bool TestPartObstacle(const Part& part, const PartPose& pose, const Obstacle& ob,
                      double threshold, bool first_only, Hit* hit) {
  switch (ob.kind) {
    case ObstacleKind::kMesh: {
      const Aabb query = pose.Box().Grown(threshold);
      if (part.shape == PartShape::kCapsule) {
        CapsuleTriangles cb(pose.a, pose.b, part.radius, threshold, query, first_only);
        ob.bvh->processAllTriangles(&cb, ToBt(query.min), ToBt(query.max));
        if (cb.found()) {
          *hit = cb.best();
          return true;
        }
      } else {
        ConvexTriangles cb(*part.convex, pose.tf, threshold, query, first_only);
        ob.bvh->processAllTriangles(&cb, ToBt(query.min), ToBt(query.max));
        if (cb.found()) {
          *hit = cb.best();
          return true;
        }
      }
      // Touching no triangle, the part is wholly inside or wholly outside.
      if (ob.closed && InsideClosedMesh(ob, pose.a)) {
        hit->distance = part.shape == PartShape::kCapsule ? -part.radius : 0.0;
        hit->point = pose.a;
        hit->normal = Eigen::Vector3d::UnitY();
        return true;
      }
      return false;
    }
    case ObstacleKind::kSphere:
    case ObstacleKind::kCapsule:
      if (part.shape == PartShape::kCapsule) {
        *hit = CapsuleCapsule(pose.a, pose.b, part.radius, ob.a, ob.b, ob.radius);
        return hit->distance <= threshold;
      }
      break;
    case ObstacleKind::kBox:
      break;
  }
  return GjkContact(*part.convex, pose.tf, *ob.convex, ob.tf, threshold, hit);
}

bool TestPartPart(const Part& p, const PartPose& pp, const Part& q, const PartPose& qp,
                  double threshold, Hit* hit) {
  if (p.shape == PartShape::kCapsule && q.shape == PartShape::kCapsule) {
    *hit = CapsuleCapsule(pp.a, pp.b, p.radius, qp.a, qp.b, q.radius);
    return hit->distance <= threshold;
  }
  return GjkContact(*p.convex, pp.tf, *q.convex, qp.tf, threshold, hit);
}

// Writes contacts to the caller's span and says when the query may stop.
class Collector {
 public:
  Collector(std::span<Contact> out, bool first_only) : out_(out), first_only_(first_only) {}

  // Returns true when the query should stop.
  bool Add(const Body& body, int part, const Hit& hit, const Obstacle* ob, int other_part) {
    collides_ = true;
    if (count_ < out_.size()) {
      Contact& c = out_[count_++];
      c.part = body.parts[static_cast<size_t>(part)].name;
      c.part_index = part;
      c.other_part = other_part;
      c.obstacle = ob != nullptr ? ob->id : ObstacleId{};
      c.other = ob != nullptr ? std::string_view(ob->name)
                              : std::string_view(body.parts[static_cast<size_t>(other_part)].name);
      c.depth = std::max(0.0, -hit.distance);
      c.point_ws = hit.point;
      c.normal_ws = hit.normal;
    }
    stopped_ = first_only_ || count_ == out_.size();
    return stopped_;
  }
  bool first_only() const { return first_only_ || out_.empty(); }

  CollisionReport Report() const {
    CollisionReport r;
    r.collides = collides_;
    r.contact_count = static_cast<int>(count_);
    r.truncated = stopped_;
    return r;
  }

 private:
  std::span<Contact> out_;
  size_t count_ = 0;
  bool first_only_;
  bool collides_ = false, stopped_ = false;
};

bool ValidOptions(const QueryOptions& o) { return std::isfinite(o.clearance) && o.clearance >= 0; }

CollisionReport Failed(CollisionStatus status) {
  CollisionReport r;
  r.status = status;
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<Obstacle>> obstacles;  // by id - 1; null once removed
  std::vector<const Obstacle*> live;                 // present obstacles, in id order
  std::vector<std::unique_ptr<Body>> bodies;         // by id - 1; null once removed
  int triangle_count = 0;

  const Obstacle* FindObstacle(ObstacleId id) const {
    if (id.value == 0 || id.value > obstacles.size()) return nullptr;
    return obstacles[id.value - 1].get();
  }
  Body* FindBody(CharacterBodyId id) const {
    if (id.value == 0 || id.value > bodies.size()) return nullptr;
    return bodies[id.value - 1].get();
  }

  AddObstacleResult Insert(std::unique_ptr<Obstacle> ob) {
    AddObstacleResult r;
    r.status = CollisionStatus::kOk;
    r.id = ObstacleId{static_cast<uint32_t>(obstacles.size() + 1)};
    r.triangles = ob->triangles;
    ob->id = r.id;
    triangle_count += ob->triangles;
    live.push_back(ob.get());
    obstacles.push_back(std::move(ob));
    return r;
  }

  // Part `i` (at `pose`) against every obstacle. Returns true to stop.
  bool Environment(const Body& body, int i, const PartPose& pose, double threshold,
                   Collector& out) const {
    const Part& part = body.parts[static_cast<size_t>(i)];
    const Aabb box = pose.Box().Grown(threshold);
    for (const Obstacle* ob : live) {
      if (!box.Overlaps(ob->box)) continue;
      Hit hit;
      if (TestPartObstacle(part, pose, *ob, threshold, out.first_only(), &hit) &&
          out.Add(body, i, hit, ob, -1)) {
        return true;
      }
    }
    return false;
  }

  // Parts i and j at the given poses, if their pair is tested. True to stop.
  static bool SelfPair(const Body& body, int i, const PartPose& pi, int j, const PartPose& pj,
                       double threshold, Collector& out) {
    if (!pi.Box().Grown(threshold).Overlaps(pj.Box())) return false;
    Hit hit;
    return TestPartPart(body.parts[static_cast<size_t>(i)], pi, body.parts[static_cast<size_t>(j)],
                        pj, threshold, &hit) &&
           out.Add(body, i, hit, nullptr, j);
  }
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

// ---------------------------------------------------------------------------
// Obstacles

AddObstacleResult CollisionWorld::AddBox(std::string name, const Eigen::Isometry3d& pose_ws,
                                         const Eigen::Vector3d& half_extents) {
  if (!IsRigid(pose_ws) || !half_extents.allFinite() || (half_extents.array() <= 0).any()) {
    return {};
  }
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = ObstacleKind::kBox;
  ob->tf = ToBt(pose_ws);
  auto box = std::make_unique<btBoxShape>(ToBt(half_extents));
  box->setMargin(0);  // exact corners; EPA handles penetration
  ob->convex = std::move(box);
  const Eigen::Vector3d extent = pose_ws.linear().cwiseAbs() * half_extents;
  ob->box = {pose_ws.translation() - extent, pose_ws.translation() + extent};
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddSphere(std::string name, const Eigen::Vector3d& center_ws,
                                            double radius) {
  if (!center_ws.allFinite() || !std::isfinite(radius) || radius <= 0) return {};
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = ObstacleKind::kSphere;
  ob->tf = btTransform(btQuaternion::getIdentity(), ToBt(center_ws));
  ob->convex = std::make_unique<btSphereShape>(radius);
  ob->a = ob->b = center_ws;
  ob->radius = radius;
  ob->box = collision_detail::SegmentAabb(center_ws, center_ws, radius);
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddCapsule(std::string name, const Eigen::Isometry3d& pose_ws,
                                             double radius, double half_length) {
  if (!IsRigid(pose_ws) || !std::isfinite(radius) || radius <= 0 || !std::isfinite(half_length) ||
      half_length < 0) {
    return {};
  }
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = ObstacleKind::kCapsule;
  ob->tf = ToBt(pose_ws);
  ob->convex = std::make_unique<btCapsuleShapeZ>(radius, 2 * half_length);
  ob->a = pose_ws * Eigen::Vector3d(0, 0, -half_length);
  ob->b = pose_ws * Eigen::Vector3d(0, 0, half_length);
  ob->radius = radius;
  ob->box = collision_detail::SegmentAabb(ob->a, ob->b, radius);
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
    if (!v.allFinite()) return r;
  }
  const int n = static_cast<int>(vertices.size());
  for (const int i : indices) {
    if (i < 0 || i >= n) {
      r.status = CollisionStatus::kIndexOutOfRange;
      return r;
    }
  }
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = ObstacleKind::kMesh;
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

CollisionStatus CollisionWorld::RemoveObstacle(ObstacleId id) {
  const Obstacle* ob = impl_->FindObstacle(id);
  if (ob == nullptr) return CollisionStatus::kUnknownId;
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

// ---------------------------------------------------------------------------
// Bodies

namespace {

// Builds a part's Bullet shape and frame; reports invalid input.
CollisionStatus MakePart(const BodyPartDesc& desc, std::span<const int> parents, Part* part) {
  const int bones = static_cast<int>(parents.size());
  if (desc.bone < 0 || desc.bone >= bones) return CollisionStatus::kIndexOutOfRange;
  part->name = desc.name;
  part->bone = desc.bone;
  part->shape = desc.shape;
  for (int bone = desc.bone; bone >= 0; bone = parents[static_cast<size_t>(bone)]) {
    part->ancestry.push_back(bone);
  }
  if (desc.shape == PartShape::kCapsule) {
    if (!desc.a.allFinite() || !desc.b.allFinite() || !std::isfinite(desc.radius) ||
        desc.radius <= 0) {
      return CollisionStatus::kInvalidInput;
    }
    part->a = desc.a;
    part->b = desc.b;
    part->radius = desc.radius;
    const Eigen::Vector3d axis = desc.b - desc.a;
    const double length = axis.norm();
    part->local = Eigen::Isometry3d::Identity();
    part->local.translation() = 0.5 * (desc.a + desc.b);
    if (length > 1e-12) {
      part->local.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    }
    part->convex = std::make_unique<btCapsuleShapeZ>(desc.radius, length);
    return CollisionStatus::kOk;
  }
  if (desc.shape != PartShape::kHull) return CollisionStatus::kInvalidInput;
  for (const Eigen::Vector3d& p : desc.hull_points) {
    if (!p.allFinite()) return CollisionStatus::kInvalidInput;
  }
  if (!collision_detail::HasVolume(desc.hull_points)) return CollisionStatus::kDegenerateHull;
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Eigen::Vector3d& p : desc.hull_points) hull->addPoint(ToBt(p), false);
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
  part->hull_point = ToEigen(hull->getUnscaledPoints()[0]);
  part->convex = std::move(hull);
  return CollisionStatus::kOk;
}

// Number of part-carrying bones strictly between bones i and j on the
// skeleton path, or -1 when they are in different trees.
int CarriersBetween(std::span<const int> parents, const std::vector<bool>& carries, int i, int j) {
  std::vector<int> up_i;
  for (int b = i; b >= 0; b = parents[static_cast<size_t>(b)]) up_i.push_back(b);
  int count = 0;
  int lca = -1;
  for (int b = j; b >= 0; b = parents[static_cast<size_t>(b)]) {
    if (std::find(up_i.begin(), up_i.end(), b) != up_i.end()) {
      lca = b;
      break;
    }
    if (b != j && carries[static_cast<size_t>(b)]) ++count;
  }
  if (lca < 0) return -1;
  for (const int b : up_i) {
    if (b == lca) break;
    if (b != i && carries[static_cast<size_t>(b)]) ++count;
  }
  if (lca != i && lca != j && carries[static_cast<size_t>(lca)]) ++count;
  return count;
}

}  // namespace

AddBodyResult CollisionWorld::AddBody(std::span<const int> parents,
                                      std::span<const Eigen::Isometry3d> rest_ms,
                                      std::span<const BodyPartDesc> parts,
                                      const SelfCollisionFilter& filter) {
  AddBodyResult r;
  if (!collision_detail::IsValidSkeleton(parents, rest_ms.size())) {
    r.status = CollisionStatus::kInvalidSkeleton;
    return r;
  }
  for (const Eigen::Isometry3d& t : rest_ms) {
    if (!IsRigid(t)) return r;
  }
  if (filter.adjacent_hops < 0 || !std::isfinite(filter.rest_clearance) ||
      filter.rest_clearance < 0) {
    return r;
  }
  if (parts.size() > static_cast<size_t>(kMaxBodyParts)) {
    r.status = CollisionStatus::kTooManyParts;
    return r;
  }
  auto body = std::make_unique<Body>();
  body->parents.assign(parents.begin(), parents.end());
  body->parts.resize(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    const CollisionStatus s = MakePart(parts[i], parents, &body->parts[i]);
    if (s != CollisionStatus::kOk) {
      r.status = s;
      return r;
    }
  }
  body->bones_ws.assign(rest_ms.begin(), rest_ms.end());
  const int n = body->PartCount();
  body->poses.resize(parts.size());
  for (int i = 0; i < n; ++i) {
    const Part& part = body->parts[static_cast<size_t>(i)];
    body->poses[static_cast<size_t>(i)] = PoseOf(part, rest_ms[static_cast<size_t>(part.bone)]);
  }

  // Self-collision filter, decided once in the rest pose.
  std::vector<bool> carries(parents.size(), false);
  for (const Part& part : body->parts) carries[static_cast<size_t>(part.bone)] = true;
  body->filter.assign(static_cast<size_t>(n * n), SelfPairState::kTested);
  const double threshold = filter.rest_clearance + kContactTolerance;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Part& pi = body->parts[static_cast<size_t>(i)];
      const Part& pj = body->parts[static_cast<size_t>(j)];
      SelfPairState s = SelfPairState::kTested;
      if (i == j || pi.bone == pj.bone) {
        s = SelfPairState::kSameBone;
      } else if (j < i) {
        s = body->filter[static_cast<size_t>(j * n + i)];  // symmetric
      } else {
        const int between = CarriersBetween(parents, carries, pi.bone, pj.bone);
        Hit hit;
        if (between >= 0 && between + 1 <= filter.adjacent_hops) {
          s = SelfPairState::kAdjacent;
        } else if (filter.exclude_rest_overlaps &&
                   TestPartPart(pi, body->poses[static_cast<size_t>(i)], pj,
                                body->poses[static_cast<size_t>(j)], threshold, &hit)) {
          s = SelfPairState::kRestOverlap;
        }
      }
      body->filter[static_cast<size_t>(i * n + j)] = s;
    }
  }
  for (const auto& [name_a, name_b] : filter.ignored_pairs) {
    bool found_a = false, found_b = false;
    for (int i = 0; i < n; ++i) found_a |= body->parts[static_cast<size_t>(i)].name == name_a;
    for (int j = 0; j < n; ++j) found_b |= body->parts[static_cast<size_t>(j)].name == name_b;
    if (!found_a || !found_b) return r;
    for (int i = 0; i < n; ++i) {
      if (body->parts[static_cast<size_t>(i)].name != name_a) continue;
      for (int j = 0; j < n; ++j) {
        if (body->parts[static_cast<size_t>(j)].name != name_b) continue;
        const auto ij = static_cast<size_t>(i * n + j), ji = static_cast<size_t>(j * n + i);
        if (body->filter[ij] == SelfPairState::kSameBone) continue;
        body->filter[ij] = body->filter[ji] = SelfPairState::kDisabledByUser;
      }
    }
  }
  body->state = body->filter;
  body->tested.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (body->state[static_cast<size_t>(i * n + j)] == SelfPairState::kTested) {
        body->tested[static_cast<size_t>(i)] |= uint64_t{1} << j;
        if (i < j) ++r.tested_pairs;
      }
    }
  }
  impl_->bodies.push_back(std::move(body));
  r.status = CollisionStatus::kOk;
  r.id = CharacterBodyId{static_cast<uint32_t>(impl_->bodies.size())};
  return r;
}

CollisionStatus CollisionWorld::RemoveBody(CharacterBodyId id) {
  if (impl_->FindBody(id) == nullptr) return CollisionStatus::kUnknownId;
  impl_->bodies[id.value - 1].reset();
  return CollisionStatus::kOk;
}

int CollisionWorld::PartCount(CharacterBodyId id) const {
  const Body* body = impl_->FindBody(id);
  return body != nullptr ? body->PartCount() : 0;
}

std::string_view CollisionWorld::PartName(CharacterBodyId id, int part) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr || part < 0 || part >= body->PartCount()) return {};
  return body->parts[static_cast<size_t>(part)].name;
}

int CollisionWorld::FindPart(CharacterBodyId id, std::string_view name) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr) return -1;
  for (int i = 0; i < body->PartCount(); ++i) {
    if (body->parts[static_cast<size_t>(i)].name == name) return i;
  }
  return -1;
}

SelfPairState CollisionWorld::SelfPair(CharacterBodyId id, int part_a, int part_b) const {
  const Body* body = impl_->FindBody(id);
  const int n = body != nullptr ? body->PartCount() : 0;
  if (part_a < 0 || part_b < 0 || part_a >= n || part_b >= n) return SelfPairState::kDisabledByUser;
  return body->state[static_cast<size_t>(part_a * n + part_b)];
}

CollisionStatus CollisionWorld::SetSelfPairEnabled(CharacterBodyId id, int part_a, int part_b,
                                                   bool enabled) {
  Body* body = impl_->FindBody(id);
  if (body == nullptr) return CollisionStatus::kUnknownId;
  const int n = body->PartCount();
  if (part_a < 0 || part_b < 0 || part_a >= n || part_b >= n) {
    return CollisionStatus::kIndexOutOfRange;
  }
  const auto ab = static_cast<size_t>(part_a * n + part_b);
  const auto ba = static_cast<size_t>(part_b * n + part_a);
  if (body->filter[ab] == SelfPairState::kSameBone) return CollisionStatus::kInvalidInput;
  const SelfPairState s = enabled ? SelfPairState::kTested : SelfPairState::kDisabledByUser;
  body->state[ab] = body->state[ba] = s;
  const uint64_t bit_b = uint64_t{1} << part_b, bit_a = uint64_t{1} << part_a;
  uint64_t& row_a = body->tested[static_cast<size_t>(part_a)];
  uint64_t& row_b = body->tested[static_cast<size_t>(part_b)];
  row_a = enabled ? (row_a | bit_b) : (row_a & ~bit_b);
  row_b = enabled ? (row_b | bit_a) : (row_b & ~bit_a);
  return CollisionStatus::kOk;
}

CollisionStatus CollisionWorld::SetBoneTransforms(CharacterBodyId id,
                                                  std::span<const Eigen::Isometry3d> bones_ws) {
  return SetBoneTransforms(id, Eigen::Isometry3d::Identity(), bones_ws);
}

CollisionStatus CollisionWorld::SetBoneTransforms(CharacterBodyId id,
                                                  const Eigen::Isometry3d& model_to_world,
                                                  std::span<const Eigen::Isometry3d> bones_ms) {
  Body* body = impl_->FindBody(id);
  if (body == nullptr) return CollisionStatus::kUnknownId;
  if (bones_ms.size() != body->bones_ws.size()) return CollisionStatus::kIndexOutOfRange;
  if (!IsRigid(model_to_world)) return CollisionStatus::kInvalidInput;
  for (const Eigen::Isometry3d& t : bones_ms) {
    if (!IsRigid(t)) return CollisionStatus::kInvalidInput;
  }
  for (size_t i = 0; i < bones_ms.size(); ++i) body->bones_ws[i] = model_to_world * bones_ms[i];
  for (size_t i = 0; i < body->parts.size(); ++i) {
    const Part& part = body->parts[i];
    body->poses[i] = PoseOf(part, body->bones_ws[static_cast<size_t>(part.bone)]);
  }
  return CollisionStatus::kOk;
}

// ---------------------------------------------------------------------------
// Queries

CollisionReport CollisionWorld::QueryParts(CharacterBodyId id,
                                           std::span<const BonePlacement> placements,
                                           std::span<Contact> out,
                                           const QueryOptions& options) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr) return Failed(CollisionStatus::kUnknownId);
  if (!ValidOptions(options)) return Failed(CollisionStatus::kInvalidInput);
  const int bones = static_cast<int>(body->bones_ws.size());
  for (size_t k = 0; k < placements.size(); ++k) {
    const BonePlacement& p = placements[k];
    if (p.bone < 0 || p.bone >= bones) return Failed(CollisionStatus::kIndexOutOfRange);
    if (!IsRigid(p.bone_ws)) return Failed(CollisionStatus::kInvalidInput);
    for (size_t m = 0; m < k; ++m) {
      if (placements[m].bone == p.bone) return Failed(CollisionStatus::kInvalidInput);
    }
  }

  // The moved parts: placed directly, or carried by their nearest placed
  // ancestor (new ancestor * old ancestor^-1 * old bone).
  std::array<PartPose, kMaxBodyParts> moved_poses;
  uint64_t moved = 0;
  const int n = body->PartCount();
  for (int i = 0; i < n; ++i) {
    const Part& part = body->parts[static_cast<size_t>(i)];
    for (const int bone : part.ancestry) {
      const BonePlacement* placed = nullptr;
      for (const BonePlacement& p : placements) {
        if (p.bone == bone) placed = &p;
      }
      if (placed == nullptr) continue;
      const Eigen::Isometry3d& old_bone = body->bones_ws[static_cast<size_t>(part.bone)];
      const Eigen::Isometry3d bone_ws =
          bone == part.bone ? placed->bone_ws
                            : placed->bone_ws *
                                  body->bones_ws[static_cast<size_t>(bone)].inverse(Eigen::Isometry) *
                                  old_bone;
      moved_poses[static_cast<size_t>(i)] = PoseOf(part, bone_ws);
      moved |= uint64_t{1} << i;
      break;
    }
  }

  Collector collector(out, options.first_contact_only);
  const double threshold = options.clearance + kContactTolerance;
  auto pose_of = [&](int j) -> const PartPose& {
    return ((moved >> j) & 1) != 0 ? moved_poses[static_cast<size_t>(j)]
                                    : body->poses[static_cast<size_t>(j)];
  };
  bool stop = false;
  if (options.environment) {
    for (uint64_t m = moved; m != 0 && !stop; m &= m - 1) {
      const int i = std::countr_zero(m);
      stop = impl_->Environment(*body, i, moved_poses[static_cast<size_t>(i)], threshold,
                                collector);
    }
  }
  if (options.self) {
    for (uint64_t m = moved; m != 0 && !stop; m &= m - 1) {
      const int i = std::countr_zero(m);
      // Pairs of two moved parts are tested once, from the lower index.
      const uint64_t lower_moved = moved & ((uint64_t{1} << i) - 1);
      for (uint64_t o = body->tested[static_cast<size_t>(i)] & ~lower_moved; o != 0 && !stop;
           o &= o - 1) {
        const int j = std::countr_zero(o);
        stop = Impl::SelfPair(*body, i, moved_poses[static_cast<size_t>(i)], j, pose_of(j),
                              threshold, collector);
      }
    }
  }
  return collector.Report();
}

CollisionReport CollisionWorld::QueryBody(CharacterBodyId id, std::span<Contact> out,
                                          const QueryOptions& options) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr) return Failed(CollisionStatus::kUnknownId);
  if (!ValidOptions(options)) return Failed(CollisionStatus::kInvalidInput);
  Collector collector(out, options.first_contact_only);
  const double threshold = options.clearance + kContactTolerance;
  const int n = body->PartCount();
  bool stop = false;
  if (options.environment) {
    for (int i = 0; i < n && !stop; ++i) {
      stop = impl_->Environment(*body, i, body->poses[static_cast<size_t>(i)], threshold,
                                collector);
    }
  }
  if (options.self) {
    for (int i = 0; i < n && !stop; ++i) {
      // Each pair once: only partners above i.
      const uint64_t above = i + 1 < 64 ? ~((uint64_t{1} << (i + 1)) - 1) : 0;
      for (uint64_t o = body->tested[static_cast<size_t>(i)] & above; o != 0 && !stop;
           o &= o - 1) {
        const int j = std::countr_zero(o);
        stop = Impl::SelfPair(*body, i, body->poses[static_cast<size_t>(i)], j,
                              body->poses[static_cast<size_t>(j)], threshold, collector);
      }
    }
  }
  return collector.Report();
}

}  // namespace reach
