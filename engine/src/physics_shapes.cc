#include "physics_shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <Eigen/Eigenvalues>
#include <LinearMath/btConvexHullComputer.h>

#include "collision_internal.h"

namespace reach::physics_detail {
namespace {

constexpr double kPi = std::numbers::pi;
// Bullet's default collision margin. Boxes keep their size (the margin is
// inside); hulls grow by theirs, so their points are first moved in by it
// (at most a fifth of the hull's inner radius), which keeps their size too.
constexpr double kMargin = 0.04;
constexpr double kMarginClamp = 0.2;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

// Volume, centroid and second moment (integral of x x^T) of a closed hull.
struct Moments {
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // integral of x
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T
};

// Sums the tetrahedra from an inner point to each face's fan of triangles.
bool HullMoments(std::span<const Eigen::Vector3d> points, Moments* m) {
  std::vector<double> coords;
  coords.reserve(points.size() * 3);
  for (const Eigen::Vector3d& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(points.size()),
               0, 0);
  if (hull.vertices.size() < 4 || hull.faces.size() < 4) return false;
  // The hull's topology is Bullet's; its vertices are taken from the input,
  // as Bullet's own output is rounded to its integer grid.
  auto vertex = [&](int i) { return points[static_cast<size_t>(hull.original_vertex_index[i])]; };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < hull.vertices.size(); ++i) sum += vertex(i);
  const Eigen::Vector3d inner = sum / hull.vertices.size();
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const Eigen::Vector3d a = vertex(first->getSourceVertex());
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    for (; e->getTargetVertex() != first->getSourceVertex(); e = e->getNextEdgeOfFace()) {
      const Eigen::Vector3d b = vertex(e->getSourceVertex()), c = vertex(e->getTargetVertex());
      const double v = (a - inner).dot((b - inner).cross(c - inner)) / 6.0;
      const Eigen::Vector3d s = inner + a + b + c;
      m->volume += v;
      m->first += v * s / 4.0;
      Eigen::Matrix3d pp = s * s.transpose();
      for (const Eigen::Vector3d* p : {&inner, &a, &b, &c}) pp += *p * p->transpose();
      m->second += v / 20.0 * pp;
    }
  }
  return m->volume > 1e-15;
}

// Principal frame and moments per unit mass from the second moment about
// the centroid (of unit density) and the volume.
MassFrame Principal(const Eigen::Vector3d& centroid, const Eigen::Matrix3d& second_c, double volume) {
  const Eigen::Matrix3d inertia =
      (second_c.trace() * Eigen::Matrix3d::Identity() - second_c) / volume;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  MassFrame f;
  f.com_in_body.linear() = axes;
  f.com_in_body.translation() = centroid;
  f.moments = eig.eigenvalues().cwiseMax(0.0);
  return f;
}

}  // namespace

bool ComputeMassFrame(const BodyShape& shape, std::span<const Eigen::Vector3d> hull_points,
                      MassFrame* out) {
  *out = MassFrame{};
  switch (shape.kind) {
    case BodyShapeKind::kBox: {
      const Eigen::Vector3d s = (2 * shape.half_extents).cwiseAbs2();
      out->moments = Eigen::Vector3d(s.y() + s.z(), s.x() + s.z(), s.x() + s.y()) / 12.0;
      return true;
    }
    case BodyShapeKind::kSphere:
      out->moments.setConstant(0.4 * shape.radius * shape.radius);
      return true;
    case BodyShapeKind::kCapsule: {
      // A cylinder of height 2h and two hemispheres, each at its centroid
      // (3r/8 from the flat face) shifted by parallel axes.
      const double r = shape.radius, h = shape.half_length, height = 2 * h;
      const double cylinder = kPi * r * r * height, hemisphere = 2.0 / 3.0 * kPi * r * r * r;
      const double total = cylinder + 2 * hemisphere;
      const double axial = cylinder * r * r / 2 + 2 * hemisphere * 0.4 * r * r;
      const double across = cylinder * (height * height / 12 + r * r / 4) +
                            2 * hemisphere * (0.4 * r * r + h * h + 0.75 * h * r);
      out->moments = Eigen::Vector3d(across, across, axial) / total;
      return true;
    }
    case BodyShapeKind::kHull: {
      Moments m;
      if (!HullMoments(hull_points, &m)) return false;
      const Eigen::Vector3d c = m.first / m.volume;
      *out = Principal(c, m.second - m.volume * c * c.transpose(), m.volume);
      return true;
    }
    case BodyShapeKind::kMesh: return false;
  }
  return false;
}

std::unique_ptr<btCollisionShape> MakeDynamicsShape(const BodyShape& shape,
                                                    std::span<const Eigen::Vector3d> hull_points,
                                                    const MassFrame& frame) {
  switch (shape.kind) {
    case BodyShapeKind::kBox: {
      auto box = std::make_unique<btBoxShape>(ToBt(shape.half_extents));
      // The margin is inside the box; small boxes get a smaller one.
      box->setMargin(std::min(kMargin, kMarginClamp * shape.half_extents.minCoeff()));
      return box;
    }
    case BodyShapeKind::kSphere: return std::make_unique<btSphereShape>(shape.radius);
    case BodyShapeKind::kCapsule:
      return std::make_unique<btCapsuleShapeZ>(shape.radius, 2 * shape.half_length);
    case BodyShapeKind::kHull: {
      const Eigen::Isometry3d to_com = frame.com_in_body.inverse(Eigen::Isometry);
      std::vector<double> coords;
      for (const Eigen::Vector3d& p : hull_points) {
        const Eigen::Vector3d q = to_com * p;
        coords.insert(coords.end(), {q.x(), q.y(), q.z()});
      }
      btConvexHullComputer shrunk;
      const double margin =
          shrunk.compute(coords.data(), 3 * static_cast<int>(sizeof(double)),
                         static_cast<int>(hull_points.size()), kMargin, kMarginClamp);
      auto hull = std::make_unique<btConvexHullShape>();
      if (margin > 0 && shrunk.vertices.size() >= 4) {
        for (int i = 0; i < shrunk.vertices.size(); ++i) hull->addPoint(shrunk.vertices[i], false);
        hull->setMargin(margin);
      } else {
        for (const Eigen::Vector3d& p : hull_points) hull->addPoint(ToBt(to_com * p), false);
        hull->setMargin(0);
      }
      hull->recalcLocalAabb();
      return hull;
    }
    case BodyShapeKind::kMesh: break;
  }
  return nullptr;
}

}  // namespace reach::physics_detail

namespace reach {

bool HullMesh(std::span<const Eigen::Vector3d> points, std::vector<Eigen::Vector3d>* vertices,
              std::vector<int>* indices) {
  vertices->clear();
  indices->clear();
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) return false;
  }
  if (!collision_detail::HasVolume(points)) return false;
  const std::unique_ptr<btConvexHullShape> kept = collision_detail::MakeHullShape(points);
  std::vector<double> coords;
  for (int i = 0; i < kept->getNumPoints(); ++i) {
    const btVector3& p = kept->getUnscaledPoints()[i];
    coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  }
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), kept->getNumPoints(), 0, 0);
  if (hull.vertices.size() < 4) return false;
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const size_t k = 3 * static_cast<size_t>(hull.original_vertex_index[i]);
    vertices->emplace_back(coords[k], coords[k + 1], coords[k + 2]);
  }
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int a = first->getSourceVertex();
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
         e->getTargetVertex() != a; e = e->getNextEdgeOfFace()) {
      indices->insert(indices->end(), {a, e->getSourceVertex(), e->getTargetVertex()});
    }
  }
  return true;
}

}  // namespace reach
