// Where a run's physics bodies went, for `reach run`'s summary: each body's
// last pose and since when it has been at rest (or how fast it still moves).
#pragma once

#include <string>
#include <vector>

#include "reach/scene/scene.h"

namespace reach::cli {

class BodyReport {
 public:
  // A body rests when it sleeps, or moves slower than these.
  static constexpr double kRestSpeed = 0.01;         // m/s
  static constexpr double kRestAngularSpeed = 0.05;  // rad/s

  explicit BodyReport(const SceneRun& run);
  // After each step. Allocates nothing.
  void Observe(const SceneRun& run);
  // One line per body, "" without physics.
  std::string Summary(const SceneRun& run) const;

 private:
  struct Track {
    double rest_since = -1;  // s; < 0: moving
    double max_speed = 0;    // m/s over the run
  };
  std::vector<Track> tracks_;  // by Scene::bodies
};

}  // namespace reach::cli
