// Thread safety: Bullet's stackless BVH walks update a global statistic
// (btQuantizedBvh's maxIterations), a data race under concurrent queries; the
// recursive traversal writes nothing, so every mesh uses it (AddMesh). GJK,
// EPA and the triangle callbacks live on the query's stack.
#include "collision_narrow_phase.h"

#include <cmath>

#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

namespace reach::collision_detail {
namespace {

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


}  // namespace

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
    case ObstacleKind::kHull:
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


}  // namespace reach::collision_detail
