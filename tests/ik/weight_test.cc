#include "reach/ik/weight.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace reach {
namespace {

double U(const WeightFunction& f, double d) {
  double u = -1;
  EXPECT_EQ(EvaluateWeight(f, d, &u), WeightStatus::kOk) << "d " << d;
  return u;
}

WeightFunction Quadratic(double a, double k) {
  WeightFunction f;
  f.kind = WeightKind::kQuadratic;
  f.arm_length = a;
  f.k = k;
  return f;
}

TEST(WeightFunction, PaperQuadraticHasItsStatedProperties) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> arm(0.3, 1.0), kk(0.5, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double a = arm(rng), k = kk(rng);
    SCOPED_TRACE("seed 31, trial " + std::to_string(trial) + ": a " + std::to_string(a) +
                 " k " + std::to_string(k));
    const WeightFunction f = Quadratic(a, k);
    EXPECT_EQ(U(f, 0.0), 0.0);
    EXPECT_NEAR(U(f, a), k, 1e-15);  // f(a) = k
    // f'(0) = 0: the one-sided difference quotient vanishes with h (it is
    // k h / a^2), where a slope s at 0 would leave it near s.
    for (double h : {1e-2, 1e-4, 1e-6, 1e-8}) {
      EXPECT_LE(std::abs(U(f, h) - U(f, 0.0)) / h, 1.01 * k * h / (a * a)) << "h " << h;
    }
    // The slope at a is 2k/a (the quadratic's derivative): checks the d^2 form.
    const double dh = 1e-6;
    EXPECT_NEAR((U(f, a + dh) - U(f, a - dh)) / (2 * dh), 2 * k / a, 1e-6);
    // Saturates at 1 at and beyond a / sqrt(k), continuously.
    const double d_sat = a / std::sqrt(k);
    EXPECT_NEAR(U(f, d_sat), 1.0, 1e-15);
    EXPECT_NEAR(U(f, d_sat * (1 - 1e-9)), 1.0, 1e-8);
    EXPECT_EQ(U(f, d_sat * 1.0001), 1.0);
    EXPECT_EQ(U(f, 10 * a), 1.0);
    EXPECT_EQ(U(f, -0.1), 0.0);  // 0 for d < 0
    // Monotone on a fine grid from below 0 to beyond saturation.
    double prev = -1;
    for (int i = 0; i <= 2000; ++i) {
      const double d = -0.1 * a + 1.5 * a * i / 2000.0;
      const double u = U(f, d);
      EXPECT_GE(u, prev) << "d " << d;
      EXPECT_GE(u, 0.0);
      EXPECT_LE(u, 1.0);
      prev = u;
    }
  }
}

TEST(WeightFunction, QuadraticWeightMatchesTheFormula) {
  EXPECT_DOUBLE_EQ(QuadraticWeight(0.3, 0.6, 0.8), 0.8 * 0.09 / 0.36);
  EXPECT_EQ(QuadraticWeight(-1.0, 0.6, 0.8), 0.0);
  EXPECT_EQ(QuadraticWeight(1.0, 0.6, 0.8), 1.0);
}

TEST(WeightFunction, SmoothstepStartsFlatAndReachesOneAtTheArmLength) {
  WeightFunction f;
  f.kind = WeightKind::kSmoothstep;
  f.arm_length = 0.6;
  EXPECT_EQ(U(f, 0.0), 0.0);
  EXPECT_NEAR((U(f, 1e-6) - U(f, 0.0)) / 1e-6, 0.0, 1e-4);
  EXPECT_EQ(U(f, 0.6), 1.0);
  EXPECT_EQ(U(f, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(U(f, 0.3), 0.5);
}

TEST(WeightFunction, ConstantIgnoresTheDistance) {
  WeightFunction f;
  f.kind = WeightKind::kConstant;
  f.constant = 0.25;
  EXPECT_EQ(U(f, 0.0), 0.25);
  EXPECT_EQ(U(f, 3.0), 0.25);
}

TEST(WeightFunction, PlugsInAUserFunctionAndClampsIt) {
  WeightFunction f;
  f.kind = WeightKind::kCustom;
  f.custom = [](double d) { return 2.0 * d - 0.5; };
  EXPECT_DOUBLE_EQ(U(f, 0.5), 0.5);
  EXPECT_EQ(U(f, 0.1), 0.0);
  EXPECT_EQ(U(f, 2.0), 1.0);

  f.custom = [](double) { return std::numeric_limits<double>::quiet_NaN(); };
  double u = -1;
  EXPECT_EQ(EvaluateWeight(f, 0.5, &u), WeightStatus::kInvalidOutput);
  EXPECT_EQ(u, 0.0);
}

TEST(WeightFunction, BadDistanceOrParametersGiveAStatusAndZero) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  double u = -1;
  EXPECT_EQ(EvaluateWeight(Quadratic(0.6, 0.8), nan, &u), WeightStatus::kInvalidInput);
  EXPECT_EQ(u, 0.0);
  EXPECT_EQ(EvaluateWeight(Quadratic(0.6, 0.8), inf, &u), WeightStatus::kInvalidInput);
  EXPECT_EQ(EvaluateWeight(Quadratic(0.0, 0.8), 0.3, &u), WeightStatus::kInvalidInput);
  EXPECT_EQ(EvaluateWeight(Quadratic(0.6, -1.0), 0.3, &u), WeightStatus::kInvalidInput);
  EXPECT_EQ(EvaluateWeight(Quadratic(nan, 0.8), 0.3, &u), WeightStatus::kInvalidInput);
  WeightFunction empty;
  empty.kind = WeightKind::kCustom;
  EXPECT_FALSE(IsValid(empty));
  EXPECT_EQ(EvaluateWeight(empty, 0.3, &u), WeightStatus::kInvalidInput);
  WeightFunction constant;
  constant.kind = WeightKind::kConstant;
  constant.constant = 1.5;
  EXPECT_EQ(EvaluateWeight(constant, 0.3, &u), WeightStatus::kInvalidInput);
  EXPECT_EQ(u, 0.0);
}

TEST(InterpBehavior, BlendsTheBehaviorIntoTheInitialPostureByTheWeight) {
  const auto layout = PostureLayout::Create(
      {{"root", JointType::kRootTranslation}, {"spine", JointType::kBall},
       {"head", JointType::kBall}});
  Posture init(layout), behavior(layout), out(layout);
  init.SetTranslation(0, Eigen::Vector3d(0, 1, 0));
  init.SetBall(1, Eigen::Vector2d(0, 0), 0);
  init.SetBall(2, Eigen::Vector2d(0.1, 0.2), 0.3);
  behavior.SetTranslation(0, Eigen::Vector3d(0, 0.8, 0.2));
  behavior.SetBall(1, Eigen::Vector2d(0.4, 0), 0.2);  // the head is left to attention control

  const WeightFunction f = Quadratic(0.6, 0.8);
  double u = 0;
  ASSERT_EQ(EvaluateWeight(f, 0.3, &u), WeightStatus::kOk);
  ASSERT_EQ(InterpBehavior(init, behavior, u, &out), PostureStatus::kOk);
  EXPECT_TRUE(out.all_set());
  EXPECT_NEAR(out.translation(0).y(), 1 - u * 0.2, 1e-15);
  EXPECT_NEAR(out.swing(1).x(), u * 0.4, 1e-15);
  EXPECT_EQ(out.swing(2), Eigen::Vector2d(0.1, 0.2));  // untouched by B
  EXPECT_EQ(out.twist(2), 0.3);

  // Near the shoulder u = 0: the initial posture itself.
  ASSERT_EQ(EvaluateWeight(f, 0.0, &u), WeightStatus::kOk);
  ASSERT_EQ(InterpBehavior(init, behavior, u, &out), PostureStatus::kOk);
  EXPECT_EQ(out.values(), init.values());
}

// With an arm length whose square underflows, k d^2 / a^2 is 0 / 0: the
// weight is k (d / a)^2, the same f_weight, for every valid arm length
// (corpus/ik_behavior/crash-weight-tiny-arm-length).
TEST(EvaluateWeight, QuadraticIsExactForArmLengthsWhoseSquareUnderflows) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (double a : {1e-150, 1e-170, 1e-200, 1e-300, std::numeric_limits<double>::min(), 4 * tiny}) {
    SCOPED_TRACE(a);
    WeightFunction f;
    f.kind = WeightKind::kQuadratic;
    f.arm_length = a;
    f.k = 0.8;
    ASSERT_TRUE(IsValid(f));
    double u = -1;
    ASSERT_EQ(EvaluateWeight(f, 0.5 * a, &u), WeightStatus::kOk);
    EXPECT_DOUBLE_EQ(u, 0.8 * 0.25);
    ASSERT_EQ(EvaluateWeight(f, a, &u), WeightStatus::kOk);
    EXPECT_DOUBLE_EQ(u, 0.8);  // f(a) = k
    ASSERT_EQ(EvaluateWeight(f, 0.0, &u), WeightStatus::kOk);
    EXPECT_EQ(u, 0.0);
    ASSERT_EQ(EvaluateWeight(f, 1.0, &u), WeightStatus::kOk);
    EXPECT_EQ(u, 1.0);
    EXPECT_TRUE(std::isfinite(QuadraticWeight(0.25 * a, a, 0.8)));
  }
  // The fuzz input: a, k and d all the smallest subnormal, f = k (d / a)^2 = k.
  WeightFunction f;
  f.arm_length = f.k = tiny;
  double u = -1;
  ASSERT_EQ(EvaluateWeight(f, tiny, &u), WeightStatus::kOk);
  EXPECT_EQ(u, tiny);
}

}  // namespace
}  // namespace reach
