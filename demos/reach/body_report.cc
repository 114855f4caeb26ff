#include "body_report.h"

#include <algorithm>
#include <cstdio>

namespace reach::cli {

BodyReport::BodyReport(const SceneRun& run) : tracks_(run.scene().bodies.size()) {}

void BodyReport::Observe(const SceneRun& run) {
  const PhysicsWorld* physics = run.physics();
  if (physics == nullptr) return;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    BodyState s;
    if (physics->GetState(run.body(static_cast<int>(i)), &s) != PhysicsStatus::kOk) continue;
    const double speed = s.linear_velocity_ws.norm();
    Track& t = tracks_[i];
    t.max_speed = std::max(t.max_speed, speed);
    if (t.rest_since >= 0) {
      const double moved = (s.pose_ws.translation() - t.rest_pose.translation()).norm();
      const double turned =
          Eigen::AngleAxisd(Eigen::Matrix3d(t.rest_pose.linear().transpose() * s.pose_ws.linear())).angle();
      if (moved > kRestDistance || turned > kRestAngle) t.rest_since = -1;
    }
    const bool slow =
        s.sleeping || (speed < kRestSpeed && s.angular_velocity_ws.norm() < kRestAngularSpeed);
    if (t.rest_since < 0 && slow) {
      t.rest_since = run.time();
      t.rest_pose = s.pose_ws;
    }
  }
}

namespace {

std::string HandEventSummary(const SceneRun& run) {
  const Scene& scene = run.scene();
  if (run.events().empty()) return "";
  std::string out = "grasps, places and releases:\n";
  char line[320];
  for (const HandEvent& ev : run.events()) {
    const SceneTask& t = scene.tasks[static_cast<size_t>(ev.task)];
    const char* what = t.kind == TaskDesc::Kind::kGrasp   ? "grasp"
                       : t.kind == TaskDesc::Kind::kPlace ? "place"
                                                          : "release";
    const std::string body = ev.body >= 0 ? scene.bodies[static_cast<size_t>(ev.body)].name : "-";
    int n = std::snprintf(line, sizeof line, "  %6.2f s  %-12s %-5s  %-7s %-16s %s", ev.time,
                          scene.characters[static_cast<size_t>(t.character)].name.c_str(), ToString(t.hand), what,
                          body.c_str(), ToString(ev.status));
    if (ev.body >= 0)
      n += std::snprintf(line + n, sizeof line - static_cast<size_t>(n), ", the body at (%.3f, %.3f, %.3f)",
                         ev.position_ws.x(), ev.position_ws.y(), ev.position_ws.z());
    std::snprintf(line + n, sizeof line - static_cast<size_t>(n), " (line %d)", t.line);
    out += line;
    out += '\n';
  }
  return out;
}

}  // namespace

std::string BodyReport::Summary(const SceneRun& run) const {
  const PhysicsWorld* physics = run.physics();
  if (physics == nullptr || tracks_.empty()) return "";
  std::string out = HandEventSummary(run) + "bodies:\n";
  char line[256];
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const SceneBody& b = run.scene().bodies[i];
    BodyState s;
    if (physics->GetState(run.body(static_cast<int>(i)), &s) != PhysicsStatus::kOk) continue;
    const Eigen::Vector3d p = s.pose_ws.translation();
    const Track& t = tracks_[i];
    int n = std::snprintf(line, sizeof line, "  %-16s %-9s at (%.3f, %.3f, %.3f)", b.name.c_str(),
                          ToString(s.motion), p.x(), p.y(), p.z());
    if (s.motion == MotionType::kDynamic) {
      if (t.rest_since >= 0) {
        n += std::snprintf(line + n, sizeof line - static_cast<size_t>(n),
                           ", at rest since %.2f s (fastest %.2f m/s)", t.rest_since, t.max_speed);
      } else {
        n += std::snprintf(line + n, sizeof line - static_cast<size_t>(n),
                           ", still moving at %.3f m/s, turning at %.2f rad/s",
                           s.linear_velocity_ws.norm(), s.angular_velocity_ws.norm());
      }
    }
    out += line;
    out += '\n';
  }
  return out;
}

}  // namespace reach::cli
