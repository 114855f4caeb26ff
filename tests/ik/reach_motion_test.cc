#include "reach/ik/reach_motion.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reach/ik/math.h"
#include "support/random.h"

namespace reach {
namespace {

using testing::AngleBetween;
using testing::RandomRotation;

Eigen::Vector3d RandomPoint(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

HandState At(const ReachMotion& m, double t) {
  HandState s;
  EXPECT_EQ(m.Evaluate(t, &s), ReachMotionStatus::kOk) << "t " << t;
  return s;
}

struct Case {
  double t0, duration;
  Eigen::Vector3d from, to;
  Eigen::Quaterniond q_from, q_to;
};

Case RandomCase(std::mt19937_64& rng) {
  Case c;
  c.t0 = std::uniform_real_distribution<double>(-5, 5)(rng);
  c.duration = std::uniform_real_distribution<double>(0.2, 2.0)(rng);
  c.from = RandomPoint(rng, 0.6);
  c.to = RandomPoint(rng, 0.6);
  c.q_from = RandomRotation(rng);
  c.q_to = RandomRotation(rng);
  return c;
}

ReachMotion Make(const Case& c) {
  ReachMotion m;
  EXPECT_EQ(m.Start(c.t0, c.from, c.q_from, c.to, c.q_to, c.duration), ReachMotionStatus::kOk);
  return m;
}

TEST(ReachMotion, StartsAndEndsAtRestOnItsEndpointsExactly) {
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE("seed 41, trial " + std::to_string(trial));
    const Case c = RandomCase(rng);
    const ReachMotion m = Make(c);
    const HandState s0 = At(m, c.t0), s1 = At(m, c.t0 + c.duration);
    EXPECT_EQ(s0.position, c.from);
    EXPECT_EQ(s1.position, c.to);
    EXPECT_EQ(s0.velocity, Eigen::Vector3d::Zero());
    EXPECT_EQ(s0.acceleration, Eigen::Vector3d::Zero());
    EXPECT_EQ(s1.velocity, Eigen::Vector3d::Zero());
    EXPECT_EQ(s1.acceleration, Eigen::Vector3d::Zero());
    EXPECT_LE(AngleBetween(s0.orientation, c.q_from), 1e-15);
    EXPECT_EQ(s1.orientation.coeffs(), c.q_to.coeffs());  // the target, exactly
    EXPECT_FALSE(s0.done);
    EXPECT_TRUE(s1.done);
    // Just before the end the state is already nearly at rest on the target.
    const HandState near_end = At(m, c.t0 + c.duration * (1 - 1e-6));
    EXPECT_FALSE(near_end.done);
    EXPECT_LE((near_end.position - c.to).norm(), 1e-12);
    EXPECT_LE(near_end.velocity.norm(), 1e-9);
  }
}

TEST(ReachMotion, FollowsTheStraightSegmentWithASymmetricBellShapedSpeed) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE("seed 42, trial " + std::to_string(trial));
    const Case c = RandomCase(rng);
    const ReachMotion m = Make(c);
    const Eigen::Vector3d seg = c.to - c.from;
    const double length = seg.norm();
    const int n = 400;  // even: T/2 is a sample
    double prev_speed = -1, prev_along = -1;
    double max_speed = 0;
    int argmax = -1;
    for (int i = 0; i <= n; ++i) {
      const double t = c.t0 + c.duration * i / n;
      const HandState s = At(m, t);
      // On the segment, moving forward.
      const Eigen::Vector3d rel = s.position - c.from;
      const double along = rel.dot(seg) / (length * length);
      EXPECT_LE((rel - along * seg).norm(), 1e-12) << "i " << i;
      EXPECT_GE(along, -1e-12);
      EXPECT_LE(along, 1 + 1e-12);
      EXPECT_GE(along, prev_along - 1e-12) << "i " << i;
      prev_along = along;
      // Velocity along the segment too.
      const double speed = s.velocity.norm();
      EXPECT_LE((s.velocity - s.velocity.dot(seg) / (length * length) * seg).norm(),
                1e-12 * (1 + speed));
      // speed(t) = speed(T - t).
      const HandState mirror = At(m, c.t0 + c.duration * (n - i) / n);
      EXPECT_NEAR(speed, mirror.velocity.norm(), 1e-12 * (1 + speed)) << "i " << i;
      // Rising strictly to T/2, then falling strictly.
      if (i > 0 && i <= n / 2) {
        EXPECT_GT(speed, prev_speed) << "i " << i;
      } else if (i > n / 2) {
        EXPECT_LT(speed, prev_speed) << "i " << i;
      }
      if (speed > max_speed) {
        max_speed = speed;
        argmax = i;
      }
      prev_speed = speed;
    }
    EXPECT_EQ(argmax, n / 2);
    // The min-jerk peak speed is 15/8 of the mean speed.
    EXPECT_NEAR(max_speed, 1.875 * length / c.duration, 1e-12 * max_speed);
  }
}

TEST(ReachMotion, VelocityAndAccelerationAreTheDerivativesOfPosition) {
  std::mt19937_64 rng(43);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE("seed 43, trial " + std::to_string(trial));
    const Case c = RandomCase(rng);
    const ReachMotion m = Make(c);
    const double h = 1e-5 * c.duration;
    for (double f : {0.1, 0.3, 0.5, 0.77, 0.9}) {
      const double t = c.t0 + f * c.duration;
      const HandState s = At(m, t), a = At(m, t - h), b = At(m, t + h);
      const Eigen::Vector3d v_fd = (b.position - a.position) / (2 * h);
      const Eigen::Vector3d a_fd = (b.velocity - a.velocity) / (2 * h);
      EXPECT_LE((s.velocity - v_fd).norm(), 1e-6 * (1 + s.velocity.norm())) << "f " << f;
      EXPECT_LE((s.acceleration - a_fd).norm(), 1e-5 * (1 + s.acceleration.norm())) << "f " << f;
      // Angular velocity: q(t+h) ~ Exp(omega 2h) q(t-h) in the caller's frame.
      const Eigen::AngleAxisd d(b.orientation * a.orientation.conjugate());
      Eigen::Vector3d w_fd = d.axis() * d.angle() / (2 * h);
      EXPECT_LE((s.angular_velocity - w_fd).norm(), 1e-6 * (1 + s.angular_velocity.norm()))
          << "f " << f;
    }
  }
}

TEST(ReachMotion, SlerpsTheOrientationWithTheMinimumJerkTiming) {
  std::mt19937_64 rng(44);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE("seed 44, trial " + std::to_string(trial));
    const Case c = RandomCase(rng);
    const ReachMotion m = Make(c);
    for (int i = 0; i <= 20; ++i) {
      const double tau = i / 20.0;
      const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
      const HandState st = At(m, c.t0 + tau * c.duration);
      EXPECT_LE(AngleBetween(st.orientation, c.q_from.slerp(s, c.q_to)), 1e-12) << "tau " << tau;
      EXPECT_NEAR(st.orientation.norm(), 1.0, 1e-15);
    }
  }
}

TEST(ReachMotion, ClampsBeforeTheStartAndHoldsTheTargetAfterTheEnd) {
  std::mt19937_64 rng(45);
  const Case c = RandomCase(rng);
  const ReachMotion m = Make(c);
  const HandState before = At(m, c.t0 - 10), after = At(m, c.t0 + c.duration + 10);
  EXPECT_EQ(before.position, c.from);
  EXPECT_FALSE(before.done);
  EXPECT_EQ(after.position, c.to);
  EXPECT_EQ(after.velocity, Eigen::Vector3d::Zero());
  EXPECT_TRUE(after.done);
  EXPECT_DOUBLE_EQ(m.end_time(), c.t0 + c.duration);
}

TEST(ReachMotion, RetargetsWithContinuousPositionVelocityAndAcceleration) {
  std::mt19937_64 rng(46);
  std::uniform_real_distribution<double> frac(0.05, 0.95);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed 46, trial " + std::to_string(trial));
    const Case c = RandomCase(rng);
    ReachMotion m = Make(c);
    // Possibly several retargets in a row, each mid-motion.
    for (int k = 0; k < 3; ++k) {
      const double tr = m.start_time() + frac(rng) * m.duration();
      const HandState old_at = At(m, tr);
      const HandState old_before = At(m, tr - 1e-7);
      const Eigen::Vector3d target = RandomPoint(rng, 0.6);
      const Eigen::Quaterniond q_target = RandomRotation(rng);
      const double duration = std::uniform_real_distribution<double>(0.3, 1.5)(rng);
      ASSERT_EQ(m.Retarget(tr, target, q_target, duration), ReachMotionStatus::kOk);
      const HandState new_at = At(m, tr);
      const HandState new_after = At(m, tr + 1e-7);
      const double scale = 1 + old_at.velocity.norm() + old_at.acceleration.norm();
      EXPECT_EQ(new_at.position, old_at.position);
      EXPECT_LE((new_at.velocity - old_at.velocity).norm(), 1e-12 * scale);
      EXPECT_LE((new_at.acceleration - old_at.acceleration).norm(), 1e-10 * scale);
      EXPECT_LE(AngleBetween(new_at.orientation, old_at.orientation), 1e-14);
      EXPECT_LE((new_at.angular_velocity - old_at.angular_velocity).norm(),
                1e-12 * (1 + old_at.angular_velocity.norm()));
      // No jump across the retarget: the step over 2e-7 s is about v * 2e-7.
      const double step = (new_after.position - old_before.position).norm();
      EXPECT_LE(step, 2e-7 * (old_at.velocity.norm() + 1e-6) * 1.01 + 1e-12);
      // And the new motion ends at rest exactly on its target.
      const HandState end = At(m, tr + duration);
      EXPECT_EQ(end.position, target);
      EXPECT_EQ(end.velocity, Eigen::Vector3d::Zero());
      EXPECT_LE(AngleBetween(end.orientation, q_target), 1e-15);
      EXPECT_TRUE(end.done);
    }
  }
}

TEST(ReachMotion, RetargetFromRestIsTheStraightMinimumJerkMotion) {
  std::mt19937_64 rng(47);
  const Case c = RandomCase(rng);
  ReachMotion m = Make(c);
  const Eigen::Vector3d target = RandomPoint(rng, 0.6);
  const Eigen::Quaterniond q_target = RandomRotation(rng);
  const double t1 = c.t0 + c.duration + 1;  // after the end: at rest on c.to
  ASSERT_EQ(m.Retarget(t1, target, q_target, 0.8), ReachMotionStatus::kOk);
  ReachMotion fresh;
  ASSERT_EQ(fresh.Start(t1, c.to, c.q_to, target, q_target, 0.8), ReachMotionStatus::kOk);
  for (int i = 0; i <= 10; ++i) {
    const double t = t1 + 0.08 * i;
    const HandState a = At(m, t), b = At(fresh, t);
    EXPECT_LE((a.position - b.position).norm(), 1e-15) << "i " << i;
    EXPECT_LE(AngleBetween(a.orientation, b.orientation), 1e-15) << "i " << i;
  }
}

TEST(ReachMotion, TakesItsDurationFromAFittsLaw) {
  FittsLaw law;
  law.a = 0.2;
  law.b = 0.1;
  law.width = 0.05;
  law.min_duration = 0.1;
  double T = 0;
  ASSERT_EQ(FittsDuration(law, 0.35, &T), ReachMotionStatus::kOk);
  EXPECT_DOUBLE_EQ(T, 0.2 + 0.1 * std::log2(1 + 0.35 / 0.05));  // = 0.5
  ASSERT_EQ(FittsDuration(law, 0.0, &T), ReachMotionStatus::kOk);
  EXPECT_DOUBLE_EQ(T, 0.2);
  law.a = 0;
  ASSERT_EQ(FittsDuration(law, 0.0, &T), ReachMotionStatus::kOk);
  EXPECT_DOUBLE_EQ(T, 0.1);  // never below min_duration
  law.a = 0.2;
  double prev = 0;
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(FittsDuration(law, 0.01 * i, &T), ReachMotionStatus::kOk);
    EXPECT_GT(T, prev - 1e-15);
    prev = T;
  }
  ReachMotion m;
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  ASSERT_EQ(m.Start(1.0, Eigen::Vector3d::Zero(), q, Eigen::Vector3d(0.35, 0, 0), q, law),
            ReachMotionStatus::kOk);
  EXPECT_DOUBLE_EQ(m.duration(), 0.5);
  // A retarget measures from where the hand is at that time.
  ASSERT_EQ(m.Retarget(1.5, Eigen::Vector3d(0.35, 0.35, 0), q, law), ReachMotionStatus::kOk);
  EXPECT_DOUBLE_EQ(m.duration(), 0.5);
  EXPECT_DOUBLE_EQ(m.start_time(), 1.5);
}

TEST(ReachMotion, RejectsBadInputAndKeepsItsMotion) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond not_unit(2, 0, 0, 0);
  const Eigen::Vector3d a(0.1, 0.2, 0.3), b(0.3, 0.1, 0.2);
  ReachMotion m;
  ASSERT_EQ(m.Start(0, a, q, b, q, 1.0), ReachMotionStatus::kOk);
  EXPECT_EQ(m.Start(0, a, q, b, q, 0.0), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, a, q, b, q, -1.0), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, a, q, b, q, nan), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(nan, a, q, b, q, 1.0), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, Eigen::Vector3d(nan, 0, 0), q, b, q, 1.0), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, a, not_unit, b, q, 1.0), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, a, q, b, Eigen::Quaterniond(nan, 0, 0, 0), 1.0),
            ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Retarget(0.5, b, not_unit, 1.0), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Retarget(0.5, b, q, 0.0), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Retarget(nan, b, q, 1.0), ReachMotionStatus::kInvalidInput);
  FittsLaw bad;
  bad.width = 0;
  EXPECT_EQ(m.Start(0, a, q, b, q, bad), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Retarget(0.5, b, q, bad), ReachMotionStatus::kInvalidInput);
  double T = -1;
  EXPECT_EQ(FittsDuration(FittsLaw{}, -1.0, &T), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(FittsDuration(FittsLaw{}, nan, &T), ReachMotionStatus::kInvalidInput);
  // The first motion is still there.
  EXPECT_EQ(m.start_time(), 0);
  EXPECT_EQ(m.duration(), 1.0);
  EXPECT_EQ(At(m, 1.0).position, b);
  // A NaN time gives the (finite) start state and a status.
  HandState s;
  EXPECT_EQ(m.Evaluate(nan, &s), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(s.position, a);
  EXPECT_TRUE(s.velocity.allFinite());
  EXPECT_TRUE(s.orientation.coeffs().allFinite());
}

TEST(ReachMotion, DefaultRestsAtTheOrigin) {
  const ReachMotion m;
  const HandState s = At(m, 3.0);
  EXPECT_EQ(s.position, Eigen::Vector3d::Zero());
  EXPECT_TRUE(s.done);
}

TEST(ReachMotion, ZeroDistanceStillTurnsTheHand) {
  const Eigen::Vector3d p(0.2, 0.1, 0.4);
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitY()));
  ReachMotion m;
  ASSERT_EQ(m.Start(0, p, q0, p, q1, 1.0), ReachMotionStatus::kOk);
  const HandState mid = At(m, 0.5);
  EXPECT_EQ(mid.position, p);
  EXPECT_NEAR(AngleBetween(mid.orientation, q0), 1.0, 1e-12);
  EXPECT_NEAR(mid.angular_velocity.y(), 2.0 * 1.875, 1e-12);
}

// D / W overflows for D = DBL_MAX m: FittsDuration still gives a + b
// log2(D / W), finite, and refuses a + b bits beyond the double range
// (corpus/ik_motion/crash-fitts-overflow).
TEST(FittsDuration, IsFiniteOrRefusedWhenTheRatioOverflows) {
  const FittsLaw law;  // a 0.25 s, b 0.15 s/bit, W 0.02 m
  double t = -1;
  ASSERT_EQ(FittsDuration(law, std::numeric_limits<double>::max(), &t), ReachMotionStatus::kOk);
  EXPECT_TRUE(std::isfinite(t));
  // log2(D / W) = 1024 - log2(0.02) bits, to rounding.
  EXPECT_NEAR(t, law.a + law.b * (1024.0 - std::log2(law.width)), 1e-9);

  FittsLaw tiny = law;
  tiny.width = std::numeric_limits<double>::denorm_min();  // 2^-1074
  ASSERT_EQ(FittsDuration(tiny, 1.0, &t), ReachMotionStatus::kOk);
  EXPECT_NEAR(t, law.a + law.b * 1074.0, 1e-9);

  // a + b bits itself beyond the double range: refused, *duration untouched.
  FittsLaw huge = law;
  huge.b = std::numeric_limits<double>::max();
  t = -1;
  EXPECT_EQ(FittsDuration(huge, 1.0, &t), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(t, -1);
  // Ordinary distances keep their value (the formula is unchanged there).
  ASSERT_EQ(FittsDuration(law, 0.5, &t), ReachMotionStatus::kOk);
  EXPECT_DOUBLE_EQ(t, law.a + law.b * std::log2(1.0 + 0.5 / law.width));
}

// Refused, the motion kept: a duration lost in its start time (3.7e40 + 0.5
// == 3.7e40, so that Evaluate(start) would be the end) and a duration of
// 1.8e-307 over 8.5e62 m (an infinite speed) (corpus/ik_motion/
// crash-duration-lost-in-start-time, crash-tiny-duration-overflow).
TEST(ReachMotion, RefusesMotionsThatDoublesCannotHold) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d from(0.1, 0.2, 0.3), to(0.4, 0.1, 0.5);
  ReachMotion m;
  ASSERT_EQ(m.Start(1.0, from, q, to, q, 0.8), ReachMotionStatus::kOk);
  EXPECT_EQ(m.Start(3.7e40, from, q, to, q, 0.5), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, from, q, Eigen::Vector3d(0, -8.5e62, 1.2), q, 1.8e-307),
            ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, from, q, to, q, 0.5 * kMinDuration), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Retarget(1.5, to, q, 1e-200), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Retarget(3.7e40, to, q, 0.5), ReachMotionStatus::kInvalidInput);
  // The refusals leave the first motion as it is.
  EXPECT_EQ(m.start_time(), 1.0);
  EXPECT_EQ(m.duration(), 0.8);

  // A short but representable motion is finite everywhere.
  EXPECT_EQ(m.Start(2.0, from, q, to, q, 1e-100), ReachMotionStatus::kInvalidInput);  // 2 + T == 2
  ASSERT_EQ(m.Start(0.0, from, q, to, q, 1e-100), ReachMotionStatus::kOk);
  for (const double t : {0.0, 2.5e-101, 5e-101, 1.0}) {
    HandState s;
    static_cast<void>(m.Evaluate(t, &s));
    EXPECT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration)) << t;
  }
}

// Durations beyond kMaxDuration are refused by Start and Retarget, given or
// from a Fitts law: a duration whose square overflows (min_duration 4.5e279)
// makes Set's a0 T^2 0 * Inf and every state NaN
// (corpus/ik_motion/crash-start-time-and-near-unit-target).
TEST(ReachMotion, RefusesDurationsWhoseSquareOverflows) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d from(1.4, 0, 0.4), to(-1.2, 1, 1);
  FittsLaw law;
  law.min_duration = 4.5e279;
  ReachMotion m;
  EXPECT_EQ(m.Start(0, from, q, to, q, law), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.Start(0, from, q, to, q, 2 * kMaxDuration), ReachMotionStatus::kInvalidInput);
  ASSERT_EQ(m.Start(0, from, q, to, q, kMaxDuration), ReachMotionStatus::kOk);
  for (const double t : {0.0, 0.5 * kMaxDuration}) {
    HandState s;
    static_cast<void>(m.Evaluate(t, &s));
    EXPECT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration)) << t;
  }
  EXPECT_EQ(m.Retarget(1.0, from, q, 1e200), ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.duration(), kMaxDuration);
}

// A 2.6 rad turn in 5.6e-120 s (representable: the hand does not move), then
// a 0.64 s retarget inside it: the carried ~1e119 rad/s makes r ~ 1e119 rad,
// where RightJacobianTimes' r x (r x v) overflows and (t - sin t) / t^3
// underflows; every state stays finite. A retarget refuses a carried
// velocity or acceleration its duration cannot hold
// (corpus/ik_motion/crash-retarget-carries-huge-angular-velocity).
TEST(ReachMotion, RetargetCarryingAHugeTurnStaysFinite) {
  const Eigen::Vector3d p(-1.5707963267948966, -1.5707963267948966, -1.5707963267948966);
  const Eigen::Quaterniond from =
      Eigen::Quaterniond(0.44415, 0.44415, -0.77812, 0).normalized();
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  const double t0 = 5.6047473384692256e-120, duration = 5.6047473384692256e-120;
  ReachMotion m;
  ASSERT_EQ(m.Start(t0, p, from, p, id, duration), ReachMotionStatus::kOk);
  const double t = t0 + 0.5 * duration;
  HandState old;
  static_cast<void>(m.Evaluate(t, &old));
  ASSERT_TRUE(IsFinite(old.angular_velocity));
  ASSERT_GT(old.angular_velocity.norm(), 1e100);
  const Eigen::Quaterniond half = Eigen::Quaterniond(-0.5, -0.5, -0.5, -0.5);
  ASSERT_EQ(m.Retarget(t, Eigen::Vector3d(-0.7, -0.7, -0.7), half, 0.64), ReachMotionStatus::kOk);
  for (const double u : {0.0, 0.1, 0.25, 0.5, 0.9}) {
    HandState s;
    static_cast<void>(m.Evaluate(t + u * 0.64, &s));
    EXPECT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration) &&
                IsFinite(s.orientation.coeffs()) && IsFinite(s.angular_velocity))
        << "tau " << u;
  }
  // A hand accelerating at ~3e238 m/s^2 (a 0.5 m reach in 1e-119 s, at a
  // fifth of it) cannot be retargeted over 1e40 s: a0 T^2 overflows, though
  // the path alone over T^2 is finite.
  ASSERT_EQ(m.Start(0, Eigen::Vector3d::Zero(), id, Eigen::Vector3d(0.5, 0, 0), id, 1e-119),
            ReachMotionStatus::kOk);
  static_cast<void>(m.Evaluate(0.2e-119, &old));
  ASSERT_GT(old.acceleration.norm(), 1e238);
  EXPECT_EQ(m.Retarget(0.2e-119, Eigen::Vector3d(0.5, 0, 0), id, 1e40),
            ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.duration(), 1e-119);
  EXPECT_EQ(m.Retarget(0.2e-119, Eigen::Vector3d(0.5, 0, 0), id, 1e-119),
            ReachMotionStatus::kOk);
}

// A retarget over 3.6e88 s carrying a ~1e119 rad/s turn is refused, though
// kMotionCarry |omega| T is finite: its rotation vector would reach ~1e207
// rad, beyond kMaxTurn, whose norm from squares overflows into a NaN
// orientation (corpus/ik_motion/crash-huge-turn-over-huge-duration).
TEST(ReachMotion, RefusesARetargetCarryingAHugeTurn) {
  const Eigen::Vector3d p(-0x1.921fb54442d18p+0, -0x1.921fb54442d18p+0, -0x1.921fb54442d18p+0);
  const Eigen::Quaterniond from(0x1.c6ce696a8d418p-2, 0x1.c6ce696a8d418p-2,
                                -0x1.8e65744d8e27bp-1, 0x0.00000000000c7p-1022);
  ReachMotion m;
  ASSERT_EQ(m.Start(0x1.727272727p-397, p, from, p, Eigen::Quaterniond::Identity(),
                    0x1.7272727272727p-397),
            ReachMotionStatus::kOk);
  const double t = 0x1.cf21a76049f94p-397;
  HandState mid;
  ASSERT_EQ(m.Evaluate(t, &mid), ReachMotionStatus::kOk);
  const double omega = mid.angular_velocity.cwiseAbs().maxCoeff();
  ASSERT_GT(omega, 1e118);
  const ReachMotion before = m;
  const Eigen::Vector3d to(-0x1.6d6d6d6d6d6d6p-1, -0x1.6d6d6d6d6d6d6p-1, -0x1.6d6d6d6d6d6d6p-1);
  const double huge = 0x1.25252d4p+294;  // 3.6e88 s
  ASSERT_TRUE(std::isfinite(kMotionCarry * omega * huge));  // within a bound on the carry alone
  EXPECT_FALSE(IsRepresentableMotion(t, huge, mid, to - mid.position));
  EXPECT_EQ(m.Retarget(t, to, Eigen::Quaterniond::Identity(), huge),
            ReachMotionStatus::kInvalidInput);
  EXPECT_EQ(m.duration(), before.duration());
  EXPECT_EQ(m.start_time(), before.start_time());
  HandState s;
  for (double f : {0.0, 0.5, 0.99}) {
    ASSERT_EQ(m.Evaluate(m.start_time() + f * m.duration(), &s), ReachMotionStatus::kOk);
    EXPECT_TRUE(IsFinite(s.orientation) && IsFinite(s.angular_velocity)) << f;
  }

  // A turn within kMaxTurn is accepted and evaluates finite and unit.
  const double within = 0.5 * kMaxTurn / omega;
  EXPECT_TRUE(IsRepresentableMotion(t, within, mid, to - mid.position));
  ASSERT_EQ(m.Retarget(t, to, Eigen::Quaterniond::Identity(), within), ReachMotionStatus::kOk);
  for (double f : {0.0, 1e-9, 0.1, 0.5, 0.9, 1.0}) {
    SCOPED_TRACE(f);
    ASSERT_EQ(m.Evaluate(t + f * within, &s), ReachMotionStatus::kOk);
    EXPECT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration) &&
                IsFinite(s.angular_velocity));
    EXPECT_NEAR(s.orientation.norm(), 1.0, kUnitTolerance);
  }
}

// Retargets in mid-motion carrying turns |omega| T from 1 rad to 1e200 rad
// (log-uniform): Retarget accepts exactly what IsRepresentableMotion does
// (turns up to kMaxTurn), and every state of an accepted motion is finite,
// its orientation unit (beyond ~1e154 rad the rotation vector's norm
// overflowed).
TEST(ReachMotion, RetargetsAcceptExactlyTheRepresentableTurns) {
  const uint64_t seed = 20261213;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int accepted = 0, refused = 0;
  for (int i = 0; i < 300; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed << " case " << i);
    ReachMotion m;
    const double fast = std::pow(10.0, -150 + 140 * unit(rng));  // s
    ASSERT_EQ(m.Start(0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                      Eigen::Vector3d::Zero(),
                      Eigen::Quaterniond(Eigen::AngleAxisd(
                          3.1 * unit(rng), Eigen::Vector3d(unit(rng), unit(rng), 1).normalized())),
                      fast),
              ReachMotionStatus::kOk);
    const double t = fast * (0.1 + 0.8 * unit(rng));
    HandState now;
    ASSERT_EQ(m.Evaluate(t, &now), ReachMotionStatus::kOk);
    const double omega = now.angular_velocity.cwiseAbs().maxCoeff();
    ASSERT_GT(omega, 0);
    const double turn = std::pow(10.0, 200 * unit(rng));
    const double duration = std::clamp(turn / omega, kMinDuration, kMaxDuration);
    const Eigen::Vector3d to(unit(rng), unit(rng), unit(rng));
    const bool representable = IsRepresentableMotion(t, duration, now, to - now.position);
    EXPECT_EQ(representable, omega * duration <= kMaxTurn) << omega * duration;
    const ReachMotionStatus st = m.Retarget(t, to, Eigen::Quaterniond::Identity(), duration);
    ASSERT_EQ(st == ReachMotionStatus::kOk, representable) << "turn " << omega * duration;
    if (st != ReachMotionStatus::kOk) {
      ++refused;
      continue;
    }
    ++accepted;
    for (double f : {0.0, 0.1, 0.3, 0.5, 0.7, 0.99}) {
      HandState s;
      ASSERT_EQ(m.Evaluate(m.start_time() + f * m.duration(), &s), ReachMotionStatus::kOk);
      ASSERT_TRUE(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration) &&
                  IsFinite(s.angular_velocity) && IsFinite(s.orientation))
          << "at " << f << " of a turn of " << omega * duration << " rad";
      ASSERT_NEAR(s.orientation.norm(), 1.0, kUnitTolerance);
    }
  }
  EXPECT_GT(accepted, 50);
  EXPECT_GT(refused, 50);
}

}  // namespace
}  // namespace reach
