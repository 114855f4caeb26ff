#include "reach/ik/swivel_plan.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "reach/ik/math.h"

namespace reach {
namespace {

// Samples every 50 ms over a 1.2 s motion.
std::vector<double> Times(int count = 25, double step = 0.05) {
  std::vector<double> t(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) t[static_cast<size_t>(k)] = k * step;
  return t;
}

SwivelPlanParams ArmParams() {
  SwivelPlanParams p;
  p.min = Deg(-15);
  p.max = Deg(130);
  p.preferred = Deg(30);
  p.rate = Deg(180);
  return p;
}

// Every planned cell is one the oracles allow, and every segment turns at
// most the rate over the time its speed gives it.
void ExpectFollowsTheRules(const SwivelPlan& plan, const SwivelPlanParams& p, CellOracle limits,
                           CellCheck check) {
  ASSERT_GE(plan.count, 1);
  for (int k = 1; k < plan.count; ++k) {
    const size_t i = static_cast<size_t>(k);
    EXPECT_NE(limits(k, plan.swivel[i]), CellState::kInvalid) << k;
    if (check) {
      EXPECT_TRUE(check(k, plan.swivel[i])) << k;
    }
    const double dt = plan.time[i] - plan.time[i - 1];
    EXPECT_GT(plan.speed[i - 1], 0) << k;
    EXPECT_LE(plan.speed[i - 1], 1) << k;
    EXPECT_LE(std::abs(plan.swivel[i] - plan.swivel[i - 1]), p.rate * dt / plan.speed[i - 1] + 1e-9) << k;
  }
}

TEST(PlanSwivels, TurnsTowardThePreferredSwivelAtTheRate) {
  const std::vector<double> t = Times();
  const SwivelPlanParams p = ArmParams();
  SwivelPlanScratch scratch;
  SwivelPlan plan;
  auto all = [](int, double) { return CellState::kValid; };
  ASSERT_EQ(PlanSwivels(t, Deg(100), p, all, {}, &scratch, &plan), PlanStatus::kComplete);
  ExpectFollowsTheRules(plan, p, all, {});
  EXPECT_EQ(plan.count, 25);
  for (int k = 0; k + 1 < plan.count; ++k) EXPECT_EQ(plan.speed[static_cast<size_t>(k)], 1.0);
  // 70 deg at 180 deg/s: there within 0.4 s and staying.
  EXPECT_NEAR(plan.swivel[24], Deg(30), Deg(4));
  EXPECT_NEAR(plan.SwivelAt(0.6), Deg(30), Deg(4));
  EXPECT_EQ(plan.SwivelAt(-1), Deg(100));
}

// Low swivels are valid until 0.8 s and then close (a joint limit closing
// against the range's lower end); high ones stay valid. The plan climbs in
// time, where the paper's search would follow the low side into the dead end.
TEST(PlanSwivels, LeavesADeadEndBeforeItCloses) {
  const std::vector<double> t = Times();
  const SwivelPlanParams p = ArmParams();
  auto limits = [&](int k, double phi) {
    const double time = t[static_cast<size_t>(k)];
    if (phi < Deg(35)) return time < 0.8 ? CellState::kValid : CellState::kInvalid;
    if (phi < Deg(80)) return CellState::kInvalid;
    return CellState::kValid;
  };
  SwivelPlanScratch scratch;
  SwivelPlan plan;
  ASSERT_EQ(PlanSwivels(t, Deg(30), p, limits, {}, &scratch, &plan), PlanStatus::kComplete);
  ExpectFollowsTheRules(plan, p, limits, {});
  EXPECT_GE(plan.swivel[24], Deg(80));
}

// The only way on crosses a band that is valid nowhere at full speed: the
// plan slows the hand, and the swivel turns within the rate all the same.
TEST(PlanSwivels, SlowsTheHandWhereTheElbowNeedsMoreTime) {
  const std::vector<double> t = Times();
  const SwivelPlanParams p = ArmParams();
  auto limits = [&](int k, double phi) {
    const bool early = t[static_cast<size_t>(k)] < 0.5;
    return (early ? phi < Deg(10) : phi > Deg(110)) ? CellState::kValid : CellState::kInvalid;
  };
  SwivelPlanScratch scratch;
  SwivelPlan plan;
  ASSERT_EQ(PlanSwivels(t, Deg(0), p, limits, {}, &scratch, &plan), PlanStatus::kComplete);
  ExpectFollowsTheRules(plan, p, limits, {});
  double slowest = 1;
  for (int k = 0; k + 1 < plan.count; ++k) slowest = std::min(slowest, plan.speed[static_cast<size_t>(k)]);
  EXPECT_LT(slowest, 0.5);
  // Braking ahead of the slowest segment: at its start the speed allowed is its own.
  int slow = 0;
  for (int k = 0; k + 1 < plan.count; ++k)
    if (plan.speed[static_cast<size_t>(k)] < plan.speed[static_cast<size_t>(slow)]) slow = k;
  EXPECT_NEAR(plan.SpeedAllowed(plan.time[static_cast<size_t>(slow)], 5.0), slowest, 1e-12);
  EXPECT_LT(plan.SpeedAllowed(plan.time[static_cast<size_t>(slow)] - 0.02, 5.0), 1.0);
  EXPECT_EQ(plan.SpeedAllowed(2.0, 5.0), 1.0);  // past the end
}

TEST(PlanSwivels, StopsBeforeASampleWithNothingValid) {
  const std::vector<double> t = Times();
  const SwivelPlanParams p = ArmParams();
  auto limits = [](int k, double) { return k >= 12 ? CellState::kInvalid : CellState::kValid; };
  SwivelPlanScratch scratch;
  SwivelPlan plan;
  ASSERT_EQ(PlanSwivels(t, Deg(30), p, limits, {}, &scratch, &plan), PlanStatus::kPartial);
  EXPECT_EQ(plan.count, 12);
}

// Collisions are checked only along candidate paths, which go around what
// the checks find; soft cells are taken only when nothing else is there.
TEST(PlanSwivels, ChecksOnlyTheCandidatePathsAndAvoidsWhatIsBlocked) {
  const std::vector<double> t = Times();
  const SwivelPlanParams p = ArmParams();
  auto limits = [](int, double phi) { return phi > Deg(100) ? CellState::kSoft : CellState::kValid; };
  int calls = 0;
  auto check = [&](int k, double phi) {
    ++calls;
    return !(k >= 5 && k <= 15 && phi > Deg(0) && phi < Deg(60));  // an obstacle around the preferred swivel
  };
  SwivelPlanScratch scratch;
  SwivelPlan plan;
  ASSERT_EQ(PlanSwivels(t, Deg(30), p, limits, check, &scratch, &plan), PlanStatus::kComplete);
  EXPECT_LE(calls, 25 * p.bins / 4);
  ExpectFollowsTheRules(plan, p, limits, check);
  for (int k = 0; k < plan.count; ++k) EXPECT_EQ(plan.state[static_cast<size_t>(k)], CellState::kValid);
}

// Whenever every sample has a usable cell, a complete plan exists (the hand
// may always wait) and is found; each planned cell is allowed.
TEST(PlanSwivels, FindsAPlanWheneverEverySampleHasAValidCell) {
  std::mt19937_64 rng(91);
  const std::vector<double> t = Times(20);
  SwivelPlanParams p = ArmParams();
  p.max_checks = 1000;
  SwivelPlanScratch scratch;
  for (int trial = 0; trial < 300; ++trial) {
    // Random blobs of invalid cells (limits) and of blocked ones (checks).
    std::uniform_real_distribution<double> u(0, 1);
    const double c1 = u(rng), c2 = u(rng), w1 = 0.05 + 0.4 * u(rng), w2 = 0.05 + 0.4 * u(rng);
    const double drift = u(rng) - 0.5;
    auto invalid = [&](int k, double phi, double c, double w) {
      const double x = (phi - p.min) / (p.max - p.min);
      return std::abs(x - (c + drift * k / 20.0)) < w;
    };
    auto limits = [&](int k, double phi) { return invalid(k, phi, c1, w1) ? CellState::kInvalid : CellState::kValid; };
    auto check = [&](int k, double phi) { return !invalid(k, phi, c2, w2); };
    const double grid = (p.max - p.min) / (p.bins - 1);
    bool every_sample = true;
    for (int k = 1; k < 20; ++k) {
      bool any = false;
      for (int j = 0; j < p.bins; ++j) {
        const double phi = p.min + grid * j;
        any = any || (limits(k, phi) != CellState::kInvalid && check(k, phi));
      }
      every_sample = every_sample && any;
    }
    SwivelPlan plan;
    const double start = p.min + (p.max - p.min) * u(rng);
    const PlanStatus status = PlanSwivels(t, start, p, limits, check, &scratch, &plan);
    EXPECT_EQ(status == PlanStatus::kComplete, every_sample) << "seed 91 trial " << trial;
    ExpectFollowsTheRules(plan, p, limits, check);
  }
}

TEST(PlanSwivels, RefusesBadInput) {
  const SwivelPlanParams good = ArmParams();
  SwivelPlanScratch scratch;
  SwivelPlan plan;
  auto all = [](int, double) { return CellState::kValid; };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(PlanSwivels(Times(1), 0, good, all, {}, &scratch, &plan), PlanStatus::kInvalidInput);
  EXPECT_EQ(PlanSwivels(Times(kMaxPlanSamples + 1), 0, good, all, {}, &scratch, &plan),
            PlanStatus::kInvalidInput);
  std::vector<double> back = Times();
  back[3] = back[2];
  EXPECT_EQ(PlanSwivels(back, 0, good, all, {}, &scratch, &plan), PlanStatus::kInvalidInput);
  back[3] = nan;
  EXPECT_EQ(PlanSwivels(back, 0, good, all, {}, &scratch, &plan), PlanStatus::kInvalidInput);
  EXPECT_EQ(PlanSwivels(Times(), nan, good, all, {}, &scratch, &plan), PlanStatus::kInvalidInput);
  for (int which = 0; which < 5; ++which) {
    SwivelPlanParams p = good;
    if (which == 0) p.rate = 0;
    if (which == 1) p.min = p.max;
    if (which == 2) p.preferred = Deg(200);
    if (which == 3) p.bins = kMaxPlanBins + 1;
    if (which == 4) p.wait_cost = -1;
    EXPECT_EQ(PlanSwivels(Times(), 0, p, all, {}, &scratch, &plan), PlanStatus::kInvalidInput) << which;
    EXPECT_TRUE(plan.empty());
  }
  EXPECT_EQ(PlanSwivels(Times(), 0, good, {}, {}, &scratch, &plan), PlanStatus::kInvalidInput);
}

}  // namespace
}  // namespace reach
