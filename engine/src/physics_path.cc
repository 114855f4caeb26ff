// Kinematic paths: timed keys, positions linear and rotations slerped
// between them.
#include <algorithm>
#include <cmath>

#include "collision_geometry.h"
#include "reach/engine/physics_world.h"

namespace reach {

const char* CheckPath(std::span<const PathKey> path) {
  if (path.size() < 2) return "a path needs at least two keys";
  for (size_t i = 0; i < path.size(); ++i) {
    const PathKey& k = path[i];
    if (!std::isfinite(k.time) || k.time < 0) return "a key's time must be finite and >= 0";
    if (i > 0 && !(k.time > path[i - 1].time)) return "key times must increase";
    if (!collision_detail::IsRigid(k.pose_ws) ||
        !(k.pose_ws.translation().cwiseAbs().maxCoeff() <= kMaxPhysicsExtent)) {
      return "a key's pose must be rigid, within kMaxPhysicsExtent";
    }
  }
  return nullptr;
}

Eigen::Isometry3d EvaluatePath(std::span<const PathKey> path, PathEnd end, double t) {
  if (path.empty()) return Eigen::Isometry3d::Identity();
  const PathKey& first = path.front();
  const PathKey& last = path.back();
  if (!(t > first.time) || path.size() == 1) return collision_detail::ExactRigid(first.pose_ws);
  if (t >= last.time) {
    if (end == PathEnd::kHold) return collision_detail::ExactRigid(last.pose_ws);
    t = first.time + std::fmod(t - first.time, last.time - first.time);
  }
  size_t i = 1;
  while (i + 1 < path.size() && path[i].time <= t) ++i;
  const PathKey& a = path[i - 1];
  const PathKey& b = path[i];
  const double s = std::clamp((t - a.time) / (b.time - a.time), 0.0, 1.0);
  const Eigen::Quaterniond qa(a.pose_ws.linear()), qb(b.pose_ws.linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = qa.slerp(s, qb).normalized().toRotationMatrix();
  out.translation() = (1 - s) * a.pose_ws.translation() + s * b.pose_ws.translation();
  return out;
}

}  // namespace reach
