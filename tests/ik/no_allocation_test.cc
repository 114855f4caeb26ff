// The tick path allocates nothing (DESIGN.md, "Rules that hold everywhere"):
// Solve, the swivel search with its limit intervals, behavior evaluation, the
// posture blends and reach motions run here with a counting operator new
// armed; any allocation inside the armed region fails the test.
//
// This file replaces the global operator new/delete for the whole ik test
// executable. The counter only counts while armed, on the arming thread.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include "reach/ik/behavior.h"
#include "reach/ik/limb.h"
#include "reach/ik/posture.h"
#include "reach/ik/reach_motion.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"
#include "reach/ik/two_arm.h"
#include "reach/ik/weight.h"

namespace {
thread_local bool g_armed = false;
thread_local long g_allocations = 0;

void* Allocate(std::size_t size) {
  if (g_armed) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return Allocate(size); }
void* operator new[](std::size_t size) { return Allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace reach {
namespace {

// Counts the allocations of its lifetime on this thread.
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_armed = true;
  }
  ~AllocationCounter() { g_armed = false; }
  long count() const { return g_allocations; }
};

TEST(NoAllocation, CounterSeesAllocations) {
  // The instrument itself: an allocation inside the armed region is counted.
  long seen = 0;
  {
    AllocationCounter counter;
    int* p = new int(3);
    seen = counter.count();
    delete p;
  }
  EXPECT_EQ(seen, 1);
}

TEST(NoAllocation, SolveAndSearchAllocateNothing) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (LimbKind kind : {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                        LimbKind::kLeftLeg}) {
    const Limb limb = MakeLimb(kind, 0.31, 0.27);
    const SwivelSearch search = DefaultSearch(kind);
    SwivelSearch plain = search;
    plain.use_limit_intervals = false;
    auto predicate = [](const LimbSolution& s) { return s.config[3] < 2.0; };
    for (int i = 0; i < 200; ++i) {
      LimbConfig config;
      for (int j = 0; j < 7; ++j) config[j] = 0.6 * unit(rng);
      config[3] = 0.3 + std::abs(config[3]);
      const LimbPose pose = ForwardKinematics(limb, config);
      LimbGoal goal;
      goal.position = pose.end;
      goal.orientation = pose.end_rotation;
      SwivelIntervalSet intervals;
      AllocationCounter counter;
      double swivel = 0;
      SwivelOf(limb, config, &swivel);
      LimbSolution a = Solve(limb, goal, swivel);
      LimbSolution b = SolveWithSearch(limb, goal, search, predicate);
      LimbSolution c = SolveWithSearch(limb, goal, plain);
      static_cast<void>(ComputeSwivelIntervals(limb, goal, search, &intervals));
      goal.has_orientation = false;
      LimbSolution d = SolveWithSearch(limb, goal, search);
      goal.position *= 5.0;  // unreachable, closest pose
      SolveOptions closest;
      closest.closest_if_unreachable = true;
      LimbSolution e = Solve(limb, goal, 0.3, closest);
      ASSERT_EQ(counter.count(), 0) << ToString(kind) << " case " << i;
      EXPECT_TRUE(a.config.allFinite() && b.config.allFinite() && c.config.allFinite() &&
                  d.config.allFinite() && e.config.allFinite());
    }
  }
}

TEST(NoAllocation, BehaviorEvaluateAndBlendsAllocateNothing) {
  std::shared_ptr<const PostureLayout> layout = PostureLayout::Create(
      {{"root", JointType::kRootTranslation}, {"spine", JointType::kBall},
       {"neck", JointType::kBall}, {"knee", JointType::kHinge}});
  ASSERT_NE(layout, nullptr);
  Posture neutral(layout);
  neutral.SetTranslation(0, Eigen::Vector3d::Zero());
  neutral.SetBall(1, Eigen::Vector2d::Zero(), 0);
  neutral.SetBall(2, Eigen::Vector2d::Zero(), 0);
  neutral.SetHinge(3, 0);
  const LimbLimits limits = DefaultLimits(LimbKind::kRightArm);
  BodyBehavior behavior(limits.base_swing, neutral);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 40; ++i) {
    Posture key = neutral;
    key.SetBall(1, Eigen::Vector2d(0.3 * unit(rng), 0.3 * unit(rng)), 0.2 * unit(rng));
    key.SetHinge(3, 0.5 * unit(rng));
    const Eigen::Vector2d s(limits.base_swing.rx * 0.9 * unit(rng),
                            limits.base_swing.ry * 0.9 * unit(rng));
    static_cast<void>(behavior.AddKey(s, key, SwivelParams{Deg(30), Deg(-10), Deg(120)}));
  }
  BehaviorSample sample = behavior.MakeSample();
  BehaviorSample left = behavior.MakeSample();
  Posture blended(layout);
  Posture merged(layout);
  WeightFunction weight;  // the paper's quadratic
  BehaviorCursor cursor;
  ReachMotion motion;
  ASSERT_EQ(motion.Start(0.0, Eigen::Vector3d(0.1, -0.4, 0.2), Eigen::Quaterniond::Identity(),
                         Eigen::Vector3d(0.4, 0.1, 0.3),
                         Eigen::Quaterniond(0.9, 0.1, 0.3, 0.2).normalized(), 0.8),
            ReachMotionStatus::kOk);

  AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d s(std::sin(0.01 * i), 0.7 * std::cos(0.013 * i));
    static_cast<void>(behavior.Evaluate(s, &cursor, &sample));
    static_cast<void>(behavior.Evaluate(-s, nullptr, &left));
    double u = 0;
    static_cast<void>(EvaluateWeight(weight, 0.001 * i, &u));
    static_cast<void>(InterpBehavior(neutral, sample.posture, u, &blended));
    static_cast<void>(MergeArmPostures(left.posture, sample.posture, 0.6, &merged));
    HandState hand;
    static_cast<void>(motion.Evaluate(0.001 * i, &hand));
    if (i == 500) {
      static_cast<void>(
          motion.Retarget(0.5, Eigen::Vector3d(0.2, 0.2, 0.4), Eigen::Quaterniond::Identity(), 0.6));
    }
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace reach
