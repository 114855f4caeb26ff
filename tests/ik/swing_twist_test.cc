#include "reach/ik/swing_twist.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "reach/ik/math.h"
#include "support/random.h"

namespace reach {
namespace {

using testing::AngleBetween;
using testing::RandomRotation;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Angle of the rotation taking a to b (q and -q are the same rotation).
Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  } while (v.norm() < 1e-3);
  return v.normalized();
}

// A 2D swing of angle in [0, max_angle], uniform direction.
Eigen::Vector2d RandomSwing(std::mt19937_64& rng, double max_angle) {
  std::uniform_real_distribution<double> angle(0.0, max_angle), dir(-kPi, kPi);
  const double a = angle(rng), d = dir(rng);
  return a * Eigen::Vector2d(std::cos(d), std::sin(d));
}

TEST(ExpMap, IsIdentityAtZeroAndExactForTinyAngles) {
  const Eigen::Quaterniond id = ExpMap(Eigen::Vector3d::Zero());
  EXPECT_EQ(id.w(), 1.0);
  EXPECT_EQ(id.vec(), Eigen::Vector3d::Zero());
  for (double a : {1e-300, 1e-200, 1e-20, 1e-9, 1e-5, 9.9e-4, 1e-3, 1.1e-3}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 3).normalized();
    const Eigen::Quaterniond q = ExpMap(a * axis);
    SCOPED_TRACE(a);
    EXPECT_NEAR(q.w(), std::cos(a / 2), 1e-17);
    // sin(a/2) relative to a: exact to double precision on both sides of the
    // series switch.
    const Eigen::Vector3d expected = std::sin(a / 2) * axis;
    EXPECT_LE((q.vec() - expected).norm(), 1e-15 * a);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  }
}

TEST(ExpMap, MatchesAngleAxis) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(0.0, 3.0 * kPi);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d axis = RandomUnit(rng);
    const double a = angle(rng);
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(a, axis));
    EXPECT_LE(AngleBetween(ExpMap(a * axis), expected), 1e-14) << "seed 11 case " << i;
  }
}

TEST(ExpMap, NonFiniteInputGivesIdentity) {
  for (double bad : {kNaN, kInf, -kInf}) {
    const Eigen::Quaterniond q = ExpMap(Eigen::Vector3d(0.1, bad, 0.2));
    EXPECT_EQ(q.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  }
  // Finite components whose norm overflows.
  const Eigen::Quaterniond q = ExpMap(Eigen::Vector3d(1e300, 1e300, 0));
  EXPECT_TRUE(q.coeffs().allFinite());
}

TEST(LogMap, InvertsExpMapOverTheWholeRange) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d a = angle(rng) * RandomUnit(rng);
    const Eigen::Vector3d back = LogMap(ExpMap(a));
    EXPECT_LE((back - a).norm(), 1e-13) << "seed 12 case " << i;
  }
}

TEST(LogMap, IsExactNearZero) {
  for (double a : {0.0, 1e-300, 1e-15, 1e-8, 1e-4}) {
    const Eigen::Vector3d v = a * Eigen::Vector3d(0.6, 0.0, -0.8);
    const Eigen::Vector3d back = LogMap(ExpMap(v));
    EXPECT_LE((back - v).norm(), 1e-15 * a) << a;
  }
}

TEST(LogMap, IsStableNearPiAndTakesTheShortWay) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -2).normalized();
  for (double eps : {1e-3, 1e-8, 1e-12, 0.0}) {
    const double a = kPi - eps;
    const Eigen::Vector3d back = LogMap(ExpMap(a * axis));
    SCOPED_TRACE(eps);
    EXPECT_NEAR(back.norm(), a, 1e-12);
    EXPECT_LE((back.normalized() - axis).norm(), 1e-12);
  }
  // Just past pi the short way is the opposite axis.
  const Eigen::Vector3d past = LogMap(ExpMap((kPi + 0.1) * axis));
  EXPECT_NEAR(past.norm(), kPi - 0.1, 1e-12);
  EXPECT_LE((past.normalized() + axis).norm(), 1e-12);
}

TEST(LogMap, IgnoresSignAndScaleOfTheQuaternion) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Quaterniond q = RandomRotation(rng);
    const Eigen::Vector3d a = LogMap(q);
    Eigen::Quaterniond neg(-q.w(), -q.x(), -q.y(), -q.z());
    Eigen::Quaterniond scaled(3 * q.w(), 3 * q.x(), 3 * q.y(), 3 * q.z());
    EXPECT_LE((LogMap(neg) - a).norm(), 1e-13) << "seed 13 case " << i;
    EXPECT_LE((LogMap(scaled) - a).norm(), 1e-13) << "seed 13 case " << i;
    EXPECT_LE(a.norm(), kPi);
  }
}

TEST(LogMap, DegenerateQuaternionsGiveFiniteZero) {
  for (const Eigen::Quaterniond& q :
       {Eigen::Quaterniond(0, 0, 0, 0), Eigen::Quaterniond(kNaN, 0, 0, 0),
        Eigen::Quaterniond(1, kInf, 0, 0), Eigen::Quaterniond(1e300, 1e300, 1e300, 1e300)}) {
    const Eigen::Vector3d a = LogMap(q);
    EXPECT_TRUE(a.allFinite()) << q.coeffs().transpose();
  }
  EXPECT_EQ(LogMap(Eigen::Quaterniond(0, 0, 0, 0)), Eigen::Vector3d::Zero());
}

TEST(SwingQuat, RotatesAboutAnAxisInTheXYPlane) {
  std::mt19937_64 rng(14);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector2d s = RandomSwing(rng, 3.0);
    const Eigen::Quaterniond q = SwingQuat(s);
    EXPECT_EQ(q.z(), 0.0);
    const Eigen::Quaterniond expected(
        Eigen::AngleAxisd(s.norm(), Eigen::Vector3d(s.x(), s.y(), 0).normalized()));
    EXPECT_LE(AngleBetween(q, expected), 1e-14) << "seed 14 case " << i;
  }
}

TEST(TwistQuat, RotatesAboutZ) {
  for (double t : {-3.0, -1.0, 0.0, 0.5, 3.1}) {
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()));
    EXPECT_LE(AngleBetween(TwistQuat(t), expected), 1e-15);
  }
}

TEST(DecomposeSwingTwist, RoundTripsSwingAndTwist) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> twist(-kPi + 1e-9, kPi);
  for (int i = 0; i < 20000; ++i) {
    SwingTwist st;
    st.swing = RandomSwing(rng, kPi - 1e-3);
    st.twist = twist(rng);
    const SwingTwistResult r = DecomposeSwingTwist(ComposeSwingTwist(st));
    ASSERT_FALSE(r.near_singularity) << "seed 15 case " << i;
    EXPECT_LE((r.value.swing - st.swing).norm(), 1e-11) << "seed 15 case " << i;
    EXPECT_LE(std::abs(WrapAngle(r.value.twist - st.twist)), 1e-11) << "seed 15 case " << i;
    EXPECT_GT(r.value.twist, -kPi);
    EXPECT_LE(r.value.twist, kPi);
  }
}

TEST(DecomposeSwingTwist, RecomposesEveryRotation) {
  std::mt19937_64 rng(16);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Quaterniond q = RandomRotation(rng);
    const SwingTwistResult r = DecomposeSwingTwist(q);
    EXPECT_LE(AngleBetween(ComposeSwingTwist(r.value), q), 1e-13) << "seed 16 case " << i;
    EXPECT_LE(r.value.swing.norm(), kPi + 1e-15);
    // The swing takes z to where q takes it: the twist does not move z.
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    EXPECT_LE((SwingQuat(r.value.swing) * z - q * z).norm(), 1e-13) << "seed 16 case " << i;
  }
}

TEST(DecomposeTwistSwing, RoundTripsTwistAndSwing) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> twist(-kPi + 1e-9, kPi);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d s = RandomSwing(rng, kPi - 1e-3);
    const double t = twist(rng);
    const SwingTwistResult r = DecomposeTwistSwing(TwistQuat(t) * SwingQuat(s));
    ASSERT_FALSE(r.near_singularity) << "seed 17 case " << i;
    EXPECT_LE((r.value.swing - s).norm(), 1e-11) << "seed 17 case " << i;
    EXPECT_LE(std::abs(WrapAngle(r.value.twist - t)), 1e-11) << "seed 17 case " << i;
  }
}

// Paper eqs. 5 and 6 written out literally.
TEST(DecomposeTwistSwing, MatchesPaperEquations5And6) {
  std::mt19937_64 rng(18);
  for (int i = 0; i < 5000; ++i) {
    Eigen::Quaterniond q = RandomRotation(rng);
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // eq. 5 then gives v4 in (-pi, pi)
    const double v4 = 2 * std::atan2(q.z(), q.w());                             // eq. 5
    const double beta = std::atan2(std::sqrt(q.x() * q.x() + q.y() * q.y()),
                                   std::sqrt(q.z() * q.z() + q.w() * q.w()));
    const double k = 2 * beta / std::sin(beta);
    const double v5 = k * (std::cos(v4 / 2) * q.x() + std::sin(v4 / 2) * q.y());  // eq. 6
    const double v6 = k * (-std::sin(v4 / 2) * q.x() + std::cos(v4 / 2) * q.y());
    const SwingTwistResult r = DecomposeTwistSwing(q);
    EXPECT_NEAR(r.value.twist, v4, 1e-12) << "seed 18 case " << i;
    EXPECT_NEAR(r.value.swing.x(), v5, 1e-12) << "seed 18 case " << i;
    EXPECT_NEAR(r.value.swing.y(), v6, 1e-12) << "seed 18 case " << i;
  }
}

TEST(DecomposeTwistSwing, RecomposesEveryRotationWhateverItsSign) {
  std::mt19937_64 rng(19);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Quaterniond q = RandomRotation(rng);
    const SwingTwistResult r = DecomposeTwistSwing(q);
    const Eigen::Quaterniond back = TwistQuat(r.value.twist) * SwingQuat(r.value.swing);
    EXPECT_LE(AngleBetween(back, q), 1e-13) << "seed 19 case " << i;
  }
}

// At the swing singularity q takes z to -z (qz = qw = 0 for twist-swing).
TEST(DecomposeTwistSwing, ReportsTheSingularityAndStaysFinite) {
  for (double eps : {0.0, 1e-300, 1e-12, 1e-8, 0.9e-6}) {
    const Eigen::Vector2d s = (kPi - eps) * Eigen::Vector2d(0.6, 0.8);
    const Eigen::Quaterniond q = TwistQuat(0.7) * SwingQuat(s);
    const SwingTwistResult r = DecomposeTwistSwing(q);
    SCOPED_TRACE(eps);
    EXPECT_TRUE(r.near_singularity);
    EXPECT_TRUE(r.value.swing.allFinite());
    EXPECT_TRUE(std::isfinite(r.value.twist));
    EXPECT_LE(AngleBetween(TwistQuat(r.value.twist) * SwingQuat(r.value.swing), q), 1e-9);
  }
  const SwingTwistResult exact = DecomposeTwistSwing(Eigen::Quaterniond(0, 0.6, 0.8, 0));
  EXPECT_TRUE(exact.near_singularity);
  EXPECT_EQ(exact.value.twist, 0.0);
  EXPECT_NEAR(exact.value.swing.norm(), kPi, 1e-15);
  // Well away from it: not reported.
  const SwingTwistResult away = DecomposeTwistSwing(TwistQuat(0.7) * SwingQuat({kPi - 1e-5, 0}));
  EXPECT_FALSE(away.near_singularity);
}

TEST(DecomposeSwingTwist, ReportsTheSingularityWithZeroTwist) {
  // pi about (0.6, 0.8, 0): z goes to -z.
  const SwingTwistResult r = DecomposeSwingTwist(Eigen::Quaterniond(0, 0.6, 0.8, 0));
  EXPECT_TRUE(r.near_singularity);
  EXPECT_EQ(r.value.twist, 0.0);
  EXPECT_LE((r.value.swing - kPi * Eigen::Vector2d(0.6, 0.8)).norm(), 1e-15);
  const SwingTwistResult near = DecomposeSwingTwist(ComposeSwingTwist({{0, kPi - 1e-9}, -2.0}));
  EXPECT_TRUE(near.near_singularity);
  EXPECT_TRUE(near.value.swing.allFinite());
  EXPECT_LE(AngleBetween(ComposeSwingTwist(near.value),
                             ComposeSwingTwist({{0, kPi - 1e-9}, -2.0})),
            1e-9);
}

// Within ~1e-150 of the singularity |(qz, qw)| underflows when squared while
// atan2(qz, qw) still gives a twist: the two must stay consistent.
TEST(DecomposeSwingTwist, RecomposesRotationsWhoseSquaresUnderflow) {
  for (double tiny : {1e-160, 1e-200, 1e-300, 4e-320}) {
    const Eigen::Quaterniond q(tiny, 0.6, 0.8, tiny);
    SCOPED_TRACE(tiny);
    const SwingTwistResult st = DecomposeSwingTwist(q);
    EXPECT_TRUE(st.near_singularity);
    EXPECT_LE(AngleBetween(ComposeSwingTwist(st.value), q), 1e-15);
    const SwingTwistResult ts = DecomposeTwistSwing(q);
    EXPECT_TRUE(ts.near_singularity);
    EXPECT_LE(AngleBetween(TwistQuat(ts.value.twist) * SwingQuat(ts.value.swing), q), 1e-15);
  }
}

TEST(DecomposeSwingTwist, NeverReturnsNaN) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> wild(-1e3, 1e3);
  const double specials[] = {0.0, -0.0, 1e-310, kNaN, kInf, -kInf, 1e300};
  for (int i = 0; i < 5000; ++i) {
    Eigen::Quaterniond q(wild(rng), wild(rng), wild(rng), wild(rng));
    if (i % 3 == 0) q.coeffs()[i % 4] = specials[(i / 3) % 7];
    if (i % 5 == 0) q.coeffs()[(i + 1) % 4] = 0;
    for (const SwingTwistResult& r : {DecomposeSwingTwist(q), DecomposeTwistSwing(q)}) {
      EXPECT_TRUE(r.value.swing.allFinite()) << "seed 20 case " << i;
      EXPECT_TRUE(std::isfinite(r.value.twist)) << "seed 20 case " << i;
    }
  }
}

// Within ~1e-150 of a swing of pi, qz^2 + qw^2 underflows to 0 while
// atan2(qz, qw) still gives a twist: the swing must be computed for that
// twist, so that swing * twist composes back to q
// (corpus/ik_swing_twist/crash-underflow-near-pi).
TEST(DecomposeSwingTwist, ComposesBackWhenTheSwingIsWithin1e150OfPi) {
  const Eigen::Quaterniond cases[] = {
      Eigen::Quaterniond(2.6e-300, -1.0, 1.8e-316, 5.2e-300),
      Eigen::Quaterniond(1e-160, 0.6, -0.8, -2e-160),  // squares subnormal
      Eigen::Quaterniond(-3e-155, 0.0, 1.0, 4e-155),
  };
  for (const Eigen::Quaterniond& q : cases) {
    SCOPED_TRACE(::testing::Message() << "q " << q.coeffs().transpose());
    const SwingTwistResult st = DecomposeSwingTwist(q);
    EXPECT_TRUE(st.near_singularity);
    EXPECT_LE(AngleBetween(ComposeSwingTwist(st.value), q.normalized()), 1e-12);
    const SwingTwistResult ts = DecomposeTwistSwing(q);
    EXPECT_TRUE(ts.near_singularity);
    EXPECT_LE(AngleBetween(TwistQuat(ts.value.twist) * SwingQuat(ts.value.swing), q.normalized()),
              1e-12);
  }
}

}  // namespace
}  // namespace reach
