// Where a run's physics bodies went, for `reach run`'s summary: each body's
// last pose and since when it has been at rest (or how fast it still moves).
#pragma once

#include <string>
#include <vector>

#include "reach/scene/scene.h"

namespace reach::cli {

class BodyReport {
 public:
  // A body comes to rest when it sleeps or moves slower than these, and
  // rests while it stays that close to where it came to rest (a contact's
  // jitter does not count as moving).
  static constexpr double kRestSpeed = 0.01;         // m/s
  static constexpr double kRestAngularSpeed = 0.05;  // rad/s
  static constexpr double kRestDistance = 1e-3;      // m
  static constexpr double kRestAngle = 0.0087;       // rad, half a degree

  explicit BodyReport(const SceneRun& run);
  // After each step. Allocates nothing.
  void Observe(const SceneRun& run);
  // The grasps, places and releases (SceneRun::events), then one line per
  // body; "" without physics.
  std::string Summary(const SceneRun& run) const;

 private:
  struct Track {
    double rest_since = -1;  // s; < 0: moving
    Eigen::Isometry3d rest_pose = Eigen::Isometry3d::Identity();  // where it came to rest
    double max_speed = 0;    // m/s over the run
  };
  std::vector<Track> tracks_;  // by Scene::bodies
};

}  // namespace reach::cli
