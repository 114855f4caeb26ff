// What reach_continuity measures of a run, tick by tick (main.cc says how).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/reach.h"
#include "reach/engine/world.h"

namespace reach::continuity {

// The thresholds a run must keep (--check), at 60 Hz.
struct Limits {
  double joint_deg = 12;       // largest change of a joint's rotation in one tick
  double elbow_cm = 3;         // elbow displacement in one tick beyond the wrist's
  double beyond_cm = 1;        // hand displacement beyond its goal's own in one tick
  double acceleration = 10;    // m/s^2, peak hand acceleration beyond its target's own, outside a retarget's first ticks
  int flips = 0;               // elbow swivel jumps over 20 deg with the goal still
  double knee_tick1_deg = 0.5;  // knees on the first tick, against p_init
};

// One value's worst, with where it happened.
struct Worst {
  double value = 0;
  int tick = -1;
  std::string where;  // joint, or limb
  void Offer(double v, int t, const std::string& w) {
    if (v > value) {
      value = v;
      tick = t;
      where = w;
    }
  }
};

struct Result {
  int ticks = 0;
  Worst joint;         // rad
  Worst elbow, wrist;  // m per tick (elbow: beyond the wrist's step)
  Worst beyond;        // m per tick: |hand step| - |goal step|
  Worst acceleration;  // m/s^2
  int flips = 0;
  std::vector<std::string> flip_events;
  // Every tick over a threshold (Limits), with what the arm did.
  std::vector<std::string> events;
  Worst lag;           // m: tracked targets, after they were intercepted
  double knee_tick1 = 0, joint_tick1 = 0;  // rad
  int tasks = 0, tasks_reached = 0;        // scenes: tasks whose hand arrived
  int arm_ticks = 0, reached_ticks = 0;
  // Arm ticks with a joint-limit status although the position alone could
  // be taken within the limits (what soft orientation is for).
  int limit_with_position_valid = 0;
  std::array<int, static_cast<size_t>(LimbStatus::kInvalidInput) + 1> arm_status{};
  int non_finite = 0;
  bool failed = false;  // the case could not run (a scene did not load)
};

// Follows one character of a run, tick by tick: call Observe after every
// tick (and Begin before the first, with the pose p_init gives).
class Observer {
 public:
  // `intercept`: tracked targets' lag counts from this long after they were set, s.
  Observer(Result* r, double dt, double intercept = 1.0) : r_(r), dt_(dt), intercept_(intercept) {}
  void Observe(const World& world, Entity e);
  // Tracked targets: the lag counts from now on.
  void CountLag(bool on) { count_lag_ = on; }
  // Prints each arm's outcome for ticks in [from, to] (--trace).
  void Trace(int from, int to) {
    trace_from_ = from;
    trace_to_ = to;
  }

 private:
  struct HandTrack {
    bool active = false;
    Eigen::Vector3d target = Eigen::Vector3d::Zero(), target_before = Eigen::Vector3d::Zero();
    Eigen::Vector3d goal = Eigen::Vector3d::Zero();
    Eigen::Vector3d hand[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // last, before it
    int steady = 0;  // ticks since the target was set or the hand became active
    Eigen::Vector3d elbow = Eigen::Vector3d::Zero(), wrist = Eigen::Vector3d::Zero();
    Eigen::Vector3d swivel_dir = Eigen::Vector3d::Zero();
    bool has_swivel = false;
  };
  void ObserveHand(const World& world, Entity e, Hand h, int tick);

  Result* r_;
  double dt_;
  double intercept_;
  int tick_ = 0;
  bool count_lag_ = false;
  int trace_from_ = 1, trace_to_ = 0;
  std::vector<Eigen::Quaterniond> prev_;
  std::array<HandTrack, 2> hands_{};
};

// Arm ticks with status kJointLimit whose position alone could be taken
// within the limits: one more check of the observer's (solves again).
bool PositionAloneWasValid(const World& world, Entity e, Hand h);

}  // namespace reach::continuity
