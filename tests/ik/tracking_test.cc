#include "reach/ik/tracking.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "reach/ik/math.h"

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kDt = 1.0 / 60.0;

// A target on a path: its state at time t.
using Path = HandState (*)(double t);

HandState Line(double t) {  // 1 m/s along x, starting 0.4 m from the hand
  HandState s;
  s.position = Vector3d(0.4 + t, 1.0, 0.3);
  s.velocity = Vector3d(1, 0, 0);
  return s;
}

HandState Circle(double t) {  // 0.5 m across (r = 0.25 m), once a second
  const double w = 2 * kPi, r = 0.25;
  HandState s;
  s.position = Vector3d(r * std::cos(w * t), 1.2 + r * std::sin(w * t), 0.4);
  s.velocity = Vector3d(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0);
  s.acceleration = Vector3d(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), 0);
  s.orientation = Quaterniond(Eigen::AngleAxisd(0.5 * t, Vector3d::UnitY()));
  s.angular_velocity = Vector3d(0, 0.5, 0);
  return s;
}

struct FollowResult {
  double steady_lag = 0;  // m, largest |hand - target| after 1.5 s
  double max_acceleration = 0;  // m/s^2, the hand's beyond the target's own
};

FollowResult Follow(Path path, const HandState& start, const TrackingParams& params,
                    double seconds = 3) {
  HandTracker tracker;
  EXPECT_EQ(tracker.Reset(start), ReachMotionStatus::kOk);
  FollowResult r;
  const int ticks = static_cast<int>(seconds / kDt);
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kDt;
    EXPECT_EQ(tracker.Step(kDt, path(t), params), ReachMotionStatus::kOk);
    r.max_acceleration = std::max(
        r.max_acceleration, (tracker.state().acceleration - path(t).acceleration).norm());
    if (t + kDt >= 1.5) {
      r.steady_lag = std::max(r.steady_lag, (tracker.state().position - path(t + kDt).position).norm());
    }
  }
  return r;
}

TEST(HandTracker, FollowsALineWithoutLag) {
  HandState start;
  start.position = Vector3d(0, 1.0, 0.3);
  const FollowResult r = Follow(Line, start, TrackingParams{});
  EXPECT_LE(r.steady_lag, 1e-4);
  EXPECT_LE(r.max_acceleration, TrackingParams{}.max_acceleration + 1e-9);
}

TEST(HandTracker, FollowsACircleWithinACentimetre) {
  HandState start = Circle(0);
  start.velocity.setZero();  // at rest on the circle when the target sets off
  start.acceleration.setZero();
  // The circle's own acceleration is 9.9 m/s^2; the hand catches up on top of it.
  TrackingParams params;
  params.max_approach_speed = 2;
  const FollowResult r = Follow(Circle, start, params);
  EXPECT_LE(r.steady_lag, 0.01);
  EXPECT_LE(r.max_acceleration, params.max_acceleration + 1e-9);
}

// A target 0.6 m away at rest: the hand sets off, brakes and stops on it,
// never passing it by more than a centimetre.
TEST(HandTracker, InterceptsARestingTargetWithoutOvershoot) {
  for (const double distance : {0.05, 0.2, 0.6, 1.5}) {
    HandTracker tracker;
    HandState start;
    ASSERT_EQ(tracker.Reset(start), ReachMotionStatus::kOk);
    HandState target;
    target.position = Vector3d(distance, 0, 0);
    double beyond = 0, max_a = 0;
    for (int k = 0; k < 600; ++k) {
      ASSERT_EQ(tracker.Step(kDt, target, TrackingParams{}), ReachMotionStatus::kOk);
      beyond = std::max(beyond, tracker.state().position.x() - distance);
      max_a = std::max(max_a, tracker.state().acceleration.norm());
    }
    EXPECT_LE(beyond, 0.01) << distance;
    EXPECT_LE((tracker.state().position - target.position).norm(), 1e-6) << distance;
    EXPECT_LE(max_a, TrackingParams{}.max_acceleration + 1e-9) << distance;
  }
}

TEST(HandTracker, TurnsTheHandToTheTargetOrientation) {
  HandTracker tracker;
  ASSERT_EQ(tracker.Reset(HandState{}), ReachMotionStatus::kOk);
  HandState target;
  target.orientation = Quaterniond(Eigen::AngleAxisd(2.0, Vector3d(1, 1, 0).normalized()));
  for (int k = 0; k < 300; ++k) ASSERT_EQ(tracker.Step(kDt, target, TrackingParams{}), ReachMotionStatus::kOk);
  EXPECT_LE(tracker.state().orientation.angularDistance(target.orientation), 1e-6);
}

TEST(HandTracker, BadInputLeavesTheStateAsItWas) {
  HandTracker tracker;
  HandState start;
  start.position = Vector3d(0.1, 0.2, 0.3);
  ASSERT_EQ(tracker.Reset(start), ReachMotionStatus::kOk);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  HandState bad;
  bad.position.x() = nan;
  EXPECT_EQ(tracker.Step(kDt, bad, TrackingParams{}), ReachMotionStatus::kInvalidInput);
  bad = HandState{};
  bad.orientation = Quaterniond(2, 0, 0, 0);
  EXPECT_EQ(tracker.Step(kDt, bad, TrackingParams{}), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(tracker.Step(0, HandState{}, TrackingParams{}), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(tracker.Step(nan, HandState{}, TrackingParams{}), ReachMotionStatus::kInvalidInput);
  TrackingParams p;
  p.max_acceleration = 0;
  EXPECT_EQ(tracker.Step(kDt, HandState{}, p), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(tracker.Reset(bad), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(tracker.state().position, start.position);
  // A target so far off that the step overflows: refused, not a non-finite hand.
  HandState huge;
  huge.position = Vector3d(1e308, -1e308, 0);
  huge.velocity = Vector3d(-1e308, 1e308, 0);
  EXPECT_EQ(tracker.Step(kDt, huge, TrackingParams{}), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(tracker.state().position, start.position);
}

}  // namespace
}  // namespace reach
