// Closed-form closest points between segments, points and triangles: the
// narrow phase of capsules (a capsule is a segment swept by a radius), exact
// in double precision. After Ericson, "Real-Time Collision Detection", 5.1.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "reach/engine/collision_world.h"

namespace reach::collision_detail {

struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool Overlaps(const Aabb& o) const {
    return (min.array() <= o.max.array()).all() && (o.min.array() <= max.array()).all();
  }
  bool Contains(const Eigen::Vector3d& p) const {
    return (min.array() <= p.array()).all() && (p.array() <= max.array()).all();
  }
  Aabb Grown(double d) const {
    return {min - Eigen::Vector3d::Constant(d), max + Eigen::Vector3d::Constant(d)};
  }
};

inline Aabb SegmentAabb(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
  return {a.cwiseMin(b) - r, a.cwiseMax(b) + r};
}

struct ClosestPair {
  Eigen::Vector3d on_first = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_second = Eigen::Vector3d::Zero();
  double distance_sq = 0;
};

inline double Clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Closest points of segments p1-q1 and p2-q2 (either may be a point).
inline ClosestPair ClosestSegmentSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                         const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  constexpr double kTiny = 1e-24;  // m^2: a segment this short is a point
  const Eigen::Vector3d d1 = q1 - p1;
  const Eigen::Vector3d d2 = q2 - p2;
  const Eigen::Vector3d r = p1 - p2;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0;
  double t = 0;
  if (a <= kTiny && e <= kTiny) {
    // both points
  } else if (a <= kTiny) {
    t = Clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = Clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      // Parallel segments: any s works; t then follows and s is re-clamped.
      s = denom > 1e-14 * a * e ? Clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = Clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = Clamp01((b - c) / a);
      }
    }
  }
  ClosestPair out;
  out.on_first = p1 + s * d1;
  out.on_second = p2 + t * d2;
  out.distance_sq = (out.on_first - out.on_second).squaredNorm();
  return out;
}

// Closest point of triangle abc to p (Ericson 5.1.5, by Voronoi regions).
inline Eigen::Vector3d ClosestPointTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct SegmentTriangle {
  ClosestPair closest;  // on_first: on the segment; on_second: on the triangle
  // The segment passes through the triangle (distance 0). Then `exit` is the
  // shortest translation along the triangle's normal that takes the whole
  // segment to one side of its plane, and `exit_normal` its direction.
  bool crosses = false;
  double exit = 0;
  Eigen::Vector3d exit_normal = Eigen::Vector3d::UnitY();
};

// Segment p-q against triangle abc (non-degenerate: |(b-a)x(c-a)| > 0).
inline SegmentTriangle ClosestSegmentTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                                              const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                              const Eigen::Vector3d& c) {
  SegmentTriangle out;
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const double dp = n.dot(p - a);
  const double dq = n.dot(q - a);
  if (((dp <= 0 && dq >= 0) || (dp >= 0 && dq <= 0)) && dp != dq) {
    const Eigen::Vector3d x = p + (dp / (dp - dq)) * (q - p);
    // Inside when x is on the inner side of all three edges; points on the
    // boundary that fail by rounding are found below at distance ~0 anyway.
    if ((b - a).cross(x - a).dot(n) >= 0 && (c - b).cross(x - b).dot(n) >= 0 &&
        (a - c).cross(x - c).dot(n) >= 0) {
      out.crosses = true;
      out.closest.on_first = x;
      out.closest.on_second = x;
      out.closest.distance_sq = 0;
      const double up = -std::min(dp, dq);   // move along +n until the lower end clears
      const double down = std::max(dp, dq);  // or along -n until the upper end does
      out.exit = std::min(up, down);
      out.exit_normal = up <= down ? n : Eigen::Vector3d(-n);
      return out;
    }
  }
  // Otherwise the closest pair has a segment end, or a triangle edge, in it.
  auto end_pair = [&](const Eigen::Vector3d& e) {
    ClosestPair pair{e, ClosestPointTriangle(e, a, b, c), 0};
    pair.distance_sq = (pair.on_first - pair.on_second).squaredNorm();
    return pair;
  };
  auto consider = [&out](const ClosestPair& candidate) {
    if (candidate.distance_sq < out.closest.distance_sq) out.closest = candidate;
  };
  out.closest = end_pair(p);
  consider(end_pair(q));
  consider(ClosestSegmentSegment(p, q, a, b));
  consider(ClosestSegmentSegment(p, q, b, c));
  consider(ClosestSegmentSegment(p, q, c, a));
  return out;
}

// A unit vector perpendicular to v (finite, != 0; otherwise unit y). v is
// scaled to a largest component of 1 first: the axis is then chosen by v's
// direction, not its length (a short x-ish v against x gave 0), and the
// cross product's squared norm stays in [0.36, 2] (a v of 1e300 overflowed
// to inf and normalized to 0).
inline Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& v) {
  const double largest = v.cwiseAbs().maxCoeff();
  if (!(largest > 0) || !std::isfinite(largest)) return Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = v / largest;
  const Eigen::Vector3d axis = std::abs(u.x()) < 0.6 ? Eigen::Vector3d::UnitX()
                                                     : Eigen::Vector3d::UnitY();
  return u.cross(axis).normalized();
}

// Ray o + t d (t in (0, length]) against triangle abc (Moller-Trumbore).
// Returns 1 for a clean hit, 0 for a clean miss, -1 when the ray grazes an
// edge, a vertex or the triangle's plane (parity would be unreliable).
inline int RayTriangleParity(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double length,
                             const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  constexpr double kEdge = 1e-9;
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  const double scale = e1.norm() * e2.norm();
  if (std::abs(det) <= 1e-12 * scale) {
    // Parallel: harmless unless the ray runs in the triangle's plane.
    const Eigen::Vector3d n = e1.cross(e2).normalized();
    return std::abs(n.dot(o - a)) <= kEdge ? -1 : 0;
  }
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(h) * inv;
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = d.dot(qv) * inv;
  const double t = e2.dot(qv) * inv;
  const double w = 1.0 - u - v;
  if (u < -kEdge || v < -kEdge || w < -kEdge || t < -kEdge || t > length) return 0;
  if (u <= kEdge || v <= kEdge || w <= kEdge || t <= kEdge) return -1;
  return 1;
}

// Finite and within kMaxCollisionCoordinate (collision_world.h); NaN is not.
inline bool InRange(double v) { return std::abs(v) <= kMaxCollisionCoordinate; }
inline bool InRange(const Eigen::Vector3d& v) {
  return (v.array().abs() <= kMaxCollisionCoordinate).all();
}

// Finite, orthonormal, right-handed rotation and a translation in range.
inline bool IsRigid(const Eigen::Isometry3d& t) {
  if (!t.matrix().topRows<3>().allFinite()) return false;
  if (!InRange(Eigen::Vector3d(t.translation()))) return false;
  const Eigen::Matrix3d r = t.linear();
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-6 &&
         r.determinant() > 0;
}

// A pose IsRigid takes, with its rotation made exact: within IsRigid's 1e-6
// a rotation may be off by more than rounding, and a simulated body must
// read back a rotation. An exact one (to 1e-12) is returned as it is.
inline Eigen::Isometry3d ExactRigid(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d r = t.linear();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-12) return t;
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(r).normalized().toRotationMatrix();
  out.translation() = t.translation();
  return out;
}

// Parents in range and acyclic, one rest transform per bone.
inline bool IsValidSkeleton(std::span<const int> parents, size_t rest_count) {
  const int n = static_cast<int>(parents.size());
  if (rest_count != parents.size()) return false;
  // Every parent in range before any walk: a walk up from bone i reaches
  // bones after i.
  for (int i = 0; i < n; ++i)
    if (parents[i] < -1 || parents[i] >= n) return false;
  for (int i = 0; i < n; ++i) {
    int bone = i;
    for (int steps = 0; bone >= 0; ++steps) {
      if (steps > n) return false;  // walked more bones than exist: a cycle
      bone = parents[bone];
    }
  }
  return true;
}

// The points span a volume: their thinnest spread exceeds 1e-5 m.
inline bool HasVolume(std::span<const Eigen::Vector3d> points) {
  if (points.size() < 4) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) cov += (p - mean) * (p - mean).transpose();
  cov /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
  return eig.info() == Eigen::Success && eig.eigenvalues()(0) > 1e-10;
}

}  // namespace reach::collision_detail
