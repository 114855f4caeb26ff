// Body parts fitted from a skeleton or a skinned mesh (load time).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "collision_geometry.h"
#include "reach/engine/collision_world.h"

namespace reach {
namespace {

std::string BoneName(std::span<const std::string> names, int bone) {
  if (static_cast<size_t>(bone) < names.size()) return names[static_cast<size_t>(bone)];
  return "bone" + std::to_string(bone);
}

std::vector<std::vector<int>> Children(std::span<const int> parents) {
  std::vector<std::vector<int>> children(parents.size());
  for (size_t i = 0; i < parents.size(); ++i) {
    if (parents[i] >= 0) children[static_cast<size_t>(parents[i])].push_back(static_cast<int>(i));
  }
  return children;
}

bool ValidSkeleton(std::span<const int> parents, std::span<const Eigen::Isometry3d> rest_ms) {
  if (!collision_detail::IsValidSkeleton(parents, rest_ms.size())) return false;
  return std::all_of(rest_ms.begin(), rest_ms.end(),
                     [](const Eigen::Isometry3d& t) { return collision_detail::IsRigid(t); });
}

// A capsule segment from p to q (model space) swept by r, inset by r at both
// ends, collapsing to a sphere at the middle when shorter than 2r.
void InsetSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& q, double r,
                  Eigen::Vector3d* a, Eigen::Vector3d* b) {
  const double length = (q - p).norm();
  if (length <= 2 * r) {
    *a = *b = 0.5 * (p + q);
    return;
  }
  const Eigen::Vector3d u = (q - p) / length;
  *a = p + r * u;
  *b = q - r * u;
}

// Quantile q in [0, 1] of `values` (linear between order statistics).
double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double x = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(x));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (x - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

}  // namespace

std::vector<BodyPartDesc> FitCapsulesFromSkeleton(std::span<const int> parents,
                                                  std::span<const Eigen::Isometry3d> rest_ms,
                                                  std::span<const std::string> bone_names,
                                                  const SkeletonCapsuleFit& fit) {
  std::vector<BodyPartDesc> parts;
  const bool options_ok = std::isfinite(fit.radius_fraction) && fit.radius_fraction > 0 &&
                          std::isfinite(fit.min_radius) && fit.min_radius > 0 &&
                          std::isfinite(fit.max_radius) && fit.max_radius >= fit.min_radius &&
                          std::isfinite(fit.min_length) && fit.min_length >= 0 &&
                          std::isfinite(fit.leaf_length_fraction) &&
                          fit.leaf_length_fraction >= 0 &&
                          (fit.radii.empty() || fit.radii.size() == parents.size());
  if (!options_ok || !ValidSkeleton(parents, rest_ms)) return parts;
  for (const double r : fit.radii) {
    if (!std::isfinite(r)) return parts;
  }
  const std::vector<std::vector<int>> children = Children(parents);
  for (size_t i = 0; i < parents.size(); ++i) {
    const Eigen::Vector3d origin = rest_ms[i].translation();
    Eigen::Vector3d tip;
    if (!children[i].empty()) {
      tip = Eigen::Vector3d::Zero();
      for (const int c : children[i]) tip += rest_ms[static_cast<size_t>(c)].translation();
      tip /= static_cast<double>(children[i].size());
    } else {
      // A leaf continues its parent's direction.
      if (parents[i] < 0 || fit.leaf_length_fraction <= 0) continue;
      const Eigen::Vector3d dir = origin - rest_ms[static_cast<size_t>(parents[i])].translation();
      if (dir.norm() < fit.min_length) continue;
      tip = origin + fit.leaf_length_fraction * dir;
    }
    const double length = (tip - origin).norm();
    if (length < fit.min_length || length <= 0) continue;
    double radius = std::clamp(fit.radius_fraction * length, fit.min_radius, fit.max_radius);
    if (!fit.radii.empty() && fit.radii[i] > 0) radius = fit.radii[i];
    BodyPartDesc part;
    part.name = BoneName(bone_names, static_cast<int>(i));
    part.bone = static_cast<int>(i);
    part.radius = radius;
    Eigen::Vector3d a_ms, b_ms;
    InsetSegment(origin, tip, radius, &a_ms, &b_ms);
    const Eigen::Isometry3d to_bone = rest_ms[i].inverse(Eigen::Isometry);
    part.a = to_bone * a_ms;
    part.b = to_bone * b_ms;
    parts.push_back(std::move(part));
  }
  return parts;
}

std::vector<BodyPartDesc> FitPartsFromMesh(std::span<const int> parents,
                                           std::span<const Eigen::Isometry3d> rest_ms,
                                           std::span<const std::string> bone_names,
                                           std::span<const Eigen::Vector3d> vertices_ms,
                                           std::span<const VertexInfluences> influences,
                                           const MeshPartFit& fit) {
  std::vector<BodyPartDesc> parts;
  const bool options_ok = fit.radius_percentile >= 0 && fit.radius_percentile <= 1 &&
                          fit.extent_percentile >= 0 && fit.extent_percentile < 0.5 &&
                          fit.min_vertices >= 1;
  if (!options_ok || !ValidSkeleton(parents, rest_ms) || vertices_ms.empty() ||
      vertices_ms.size() != influences.size()) {
    return parts;
  }
  const int bones = static_cast<int>(parents.size());
  // Each vertex goes to its heaviest bone; of bones within a float's
  // rounding of each other (a vertex shared half and half at a joint), to
  // the one farther from the root, so that the owner depends neither on the
  // order of the influences nor on a file storing the weights as floats.
  constexpr double kTie = 1e-6;
  std::vector<std::vector<Eigen::Vector3d>> owned(parents.size());
  for (size_t v = 0; v < vertices_ms.size(); ++v) {
    if (!vertices_ms[v].allFinite()) return {};
    int best = -1;
    double best_weight = 0;
    for (int k = 0; k < 4; ++k) {
      const int bone = influences[v].bones[k];
      const double w = influences[v].weights[k];
      if (!std::isfinite(w) || w < 0 || bone < -1 || bone >= bones) return {};
      if (bone < 0 || !(w > 0)) continue;
      const bool heavier = w > best_weight * (1 + kTie);
      const bool tied = !heavier && w >= best_weight * (1 - kTie);
      if (best < 0 || heavier || (tied && bone > best)) {
        best = bone;
        best_weight = std::max(w, best_weight);
      }
    }
    if (best >= 0) owned[static_cast<size_t>(best)].push_back(vertices_ms[v]);
  }
  const std::vector<std::vector<int>> children = Children(parents);
  for (size_t i = 0; i < parents.size(); ++i) {
    const std::vector<Eigen::Vector3d>& pts = owned[i];
    if (pts.size() < static_cast<size_t>(fit.min_vertices)) continue;
    const Eigen::Isometry3d to_bone = rest_ms[i].inverse(Eigen::Isometry);
    BodyPartDesc part;
    part.name = BoneName(bone_names, static_cast<int>(i));
    part.bone = static_cast<int>(i);
    if (fit.hulls) {
      if (!collision_detail::HasVolume(pts)) continue;
      part.shape = PartShape::kHull;
      for (const Eigen::Vector3d& p : pts) part.hull_points.push_back(to_bone * p);
      parts.push_back(std::move(part));
      continue;
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : pts) centroid += p;
    centroid /= static_cast<double>(pts.size());
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();
    if (children[i].size() == 1) {
      dir = rest_ms[static_cast<size_t>(children[i][0])].translation() - rest_ms[i].translation();
    }
    if (dir.norm() < 1e-9) {
      // Leaves and branching bones: the vertices' principal direction.
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const Eigen::Vector3d& p : pts) cov += (p - centroid) * (p - centroid).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
      if (eig.info() != Eigen::Success) continue;
      dir = eig.eigenvectors().col(2);
    }
    dir.normalize();
    std::vector<double> along, radial;
    along.reserve(pts.size());
    radial.reserve(pts.size());
    for (const Eigen::Vector3d& p : pts) {
      const double t = (p - centroid).dot(dir);
      along.push_back(t);
      radial.push_back((p - centroid - t * dir).norm());
    }
    const double radius = Quantile(radial, fit.radius_percentile);
    if (!(radius > 1e-6)) continue;  // vertices on a line: nothing to sweep
    const double lo = Quantile(along, fit.extent_percentile);
    const double hi = Quantile(along, 1 - fit.extent_percentile);
    Eigen::Vector3d a_ms, b_ms;
    InsetSegment(centroid + lo * dir, centroid + hi * dir, radius, &a_ms, &b_ms);
    part.radius = radius;
    part.a = to_bone * a_ms;
    part.b = to_bone * b_ms;
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace reach
