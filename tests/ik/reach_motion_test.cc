#include "reach/ik/reach_motion.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace reach {
namespace {

Eigen::Vector3d RandomPoint(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

HandState At(const ReachMotion& m, double t) {
  HandState s;
  EXPECT_EQ(m.Evaluate(t, &s), ReachMotionStatus::kOk) << "t " << t;
  return s;
}

double Angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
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
    EXPECT_LE(Angle(s0.orientation, c.q_from), 1e-15);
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
      EXPECT_LE(Angle(st.orientation, c.q_from.slerp(s, c.q_to)), 1e-12) << "tau " << tau;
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
      EXPECT_LE(Angle(new_at.orientation, old_at.orientation), 1e-14);
      EXPECT_LE((new_at.angular_velocity - old_at.angular_velocity).norm(),
                1e-12 * (1 + old_at.angular_velocity.norm()));
      // No jump across the retarget: the step over 2e-7 s is about v * 2e-7.
      const double step = (new_after.position - old_before.position).norm();
      EXPECT_LE(step, 2e-7 * (old_at.velocity.norm() + 1e-6) * 1.01 + 1e-12);
      // And the new motion ends at rest exactly on its target.
      const HandState end = At(m, tr + duration);
      EXPECT_EQ(end.position, target);
      EXPECT_EQ(end.velocity, Eigen::Vector3d::Zero());
      EXPECT_LE(Angle(end.orientation, q_target), 1e-15);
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
    EXPECT_LE(Angle(a.orientation, b.orientation), 1e-15) << "i " << i;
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
  EXPECT_NEAR(Angle(mid.orientation, q0), 1.0, 1e-12);
  EXPECT_NEAR(mid.angular_velocity.y(), 2.0 * 1.875, 1e-12);
}

}  // namespace
}  // namespace reach
