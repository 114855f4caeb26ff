// Limb IK timings: the analytical solve at a fixed swivel, the swivel search
// with joint limits (with and without the limit intervals), forward
// kinematics, and KDL's numerical solvers on the same arm and the same goals,
// so the ratio is read from one run (scripts/bench.sh).
//
// Goals: random configurations strictly inside the right arm's default
// limits (DefaultLimits, shrunk by 10%, mid flexion >= kMinFlexion so the arm
// is never straight), mapped to pose goals (end joint position and
// orientation) by forward kinematics. kGoalCount of them, pre-generated from
// kSeed and cycled through so no branch predictor learns one goal.
//
// The KDL arm (MakeKdlArm) has the same segment lengths and an equivalent
// joint set, joint by joint:
//   shoulder  RotX RotY RotZ, then the upper segment along z; any rotation,
//             like the swing-twist base q(v0,v1,0) q(0,0,v2)
//   elbow     RotY: the mid flexion v3, same axis and sign
//   forearm   RotZ, then the lower segment along z: the mid twist v4
//   wrist     RotX RotY: with the forearm twist, any rotation, like
//             q(0,0,v4) q(v5,v6,0)
// Both chains reach the same set of end poses with the same elbow circle;
// KdlJointsOf maps a swing-twist configuration onto KDL joints, and every
// KDL benchmark first checks that KDL's forward kinematics of the mapped
// goals reproduce ours (else it reports an error). KDL is seeded at every
// call from the same neutral configuration kKdlSeed (arm along z, elbow bent
// 1 rad), never from the previous answer. NR_JL gets box limits in its own
// joint coordinates: the elbow within our mid flexion range, every other
// joint within [-pi, pi] (KDL has no ellipse limits). KDL's defaults
// otherwise: LMA eps 1e-5 (weighted, L = 1,1,1,.01,.01,.01) and 500
// iterations; NR_JL eps 1e-6 and 100 iterations, pinv velocity solver.
//
// Counters: success_rate (reached, or KDL's E_NOERROR), tests_per_search
// (validity tests spent, mean), kdl_iterations (LMA, mean).
#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"
#include "support/random.h"

namespace reach {
namespace {

using testing::Uniform;

constexpr int kGoalCount = 1024;  // power of two: the index wraps with a mask
constexpr uint64_t kSeed = 0x6b616c6c6d616e6eULL;
constexpr double kLimitShrink = 0.9;  // sample inside 90% of every limit
constexpr double kMinFlexion = 0.2;   // rad; keeps the arm off full extension
constexpr double kKdlFkTolerance = 1e-9;  // m and rad, for the chain check

// One goal and the configuration it was made from.
struct PoseCase {
  LimbConfig config;
  LimbGoal goal;
  double swivel = 0;  // of config, rad
};

struct ArmCases {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.30, 0.26);
  SwivelSearch search = DefaultSearch(LimbKind::kRightArm);
  std::vector<PoseCase> all;        // any swivel
  std::vector<PoseCase> in_search;  // swivel within [search.min, search.max]
  std::vector<PoseCase> blocked;    // no swivel of the search within limits
};

Eigen::Vector2d InEllipse(std::mt19937_64& rng, const SwingEllipse& e) {
  const double r = kLimitShrink * std::sqrt(Uniform(rng, 0, 1));  // uniform over the area
  const double a = Uniform(rng, -kPi, kPi);
  return {e.rx * r * std::cos(a), e.ry * r * std::sin(a)};
}

double InRange(std::mt19937_64& rng, const Range& range, double lo_floor = -1e300) {
  const double mid = 0.5 * (range.min + range.max);
  const double half = 0.5 * kLimitShrink * (range.max - range.min);
  return Uniform(rng, std::max(mid - half, lo_floor), mid + half);
}

LimbConfig RandomConfigWithinLimits(std::mt19937_64& rng, const LimbLimits& limits) {
  LimbConfig v;
  const Eigen::Vector2d base = InEllipse(rng, limits.base_swing);
  const Eigen::Vector2d end = InEllipse(rng, limits.end_swing);
  v << base.x(), base.y(), InRange(rng, limits.base_twist),
      InRange(rng, limits.mid_flexion, kMinFlexion), InRange(rng, limits.mid_twist), end.x(),
      end.y();
  return v;
}

ArmCases MakeArmCases() {
  ArmCases cases;
  std::mt19937_64 rng(kSeed);
  while (static_cast<int>(cases.all.size()) < kGoalCount ||
         static_cast<int>(cases.in_search.size()) < kGoalCount ||
         static_cast<int>(cases.blocked.size()) < kGoalCount) {
    PoseCase c;
    c.config = RandomConfigWithinLimits(rng, cases.limb.limits);
    const LimbPose pose = ForwardKinematics(cases.limb, c.config);
    c.goal.position = pose.end;
    c.goal.orientation = pose.end_rotation;
    if (!SwivelOf(cases.limb, c.config, &c.swivel)) continue;  // degenerate frame
    if (static_cast<int>(cases.all.size()) < kGoalCount) cases.all.push_back(c);
    if (c.swivel >= cases.search.min && c.swivel <= cases.search.max &&
        static_cast<int>(cases.in_search.size()) < kGoalCount) {
      cases.in_search.push_back(c);
    }
    if (static_cast<int>(cases.blocked.size()) < kGoalCount &&
        SolveWithSearch(cases.limb, c.goal, cases.search).status == LimbStatus::kJointLimit) {
      cases.blocked.push_back(c);
    }
  }
  return cases;
}

const ArmCases& Cases() {
  static const ArmCases cases = MakeArmCases();
  return cases;
}

// The wrappers keep each call a real call, whatever the optimizer sees.
[[gnu::noinline]] LimbSolution SolveOnce(const Limb& limb, const LimbGoal& goal, double swivel) {
  return Solve(limb, goal, swivel);
}

[[gnu::noinline]] LimbSolution SearchOnce(const Limb& limb, const LimbGoal& goal,
                                          const SwivelSearch& search) {
  return SolveWithSearch(limb, goal, search);
}

[[gnu::noinline]] LimbPose FkOnce(const Limb& limb, const LimbConfig& config) {
  return ForwardKinematics(limb, config);
}

void BM_LimbSolve(benchmark::State& state) {
  const ArmCases& cases = Cases();
  int64_t reached = 0;
  size_t i = 0;
  for (auto _ : state) {
    const PoseCase& c = cases.all[i++ & (kGoalCount - 1)];
    LimbSolution s = SolveOnce(cases.limb, c.goal, c.swivel);
    benchmark::DoNotOptimize(s);
    reached += s.ok();
  }
  state.counters["success_rate"] =
      benchmark::Counter(static_cast<double>(reached), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_LimbSolve);

// Searches the goals in turn; state.range(0) = 1 uses the limit intervals, 0
// steps through the swivel range only. `rate` counts the answers of status
// `counted`.
void SearchGoals(benchmark::State& state, const std::vector<PoseCase>& goals, const char* rate,
                 LimbStatus counted) {
  const ArmCases& cases = Cases();
  SwivelSearch search = cases.search;
  search.use_limit_intervals = state.range(0) != 0;
  int64_t hits = 0, tests = 0;
  size_t i = 0;
  for (auto _ : state) {
    const PoseCase& c = goals[i++ & (kGoalCount - 1)];
    LimbSolution s = SearchOnce(cases.limb, c.goal, search);
    benchmark::DoNotOptimize(s);
    hits += s.status == counted;
    tests += s.tests;
  }
  state.counters[rate] =
      benchmark::Counter(static_cast<double>(hits), benchmark::Counter::kAvgIterations);
  state.counters["tests_per_search"] =
      benchmark::Counter(static_cast<double>(tests), benchmark::Counter::kAvgIterations);
}

// Goals with a valid swivel within the search range.
void BM_LimbSearchLimits(benchmark::State& state) {
  SearchGoals(state, Cases().in_search, "success_rate", LimbStatus::kReached);
}
BENCHMARK(BM_LimbSearchLimits)->ArgName("intervals")->Arg(0)->Arg(1);

// Goals whose every swivel of the search breaks a limit: the search tries all
// its candidates and names the joint that blocked most.
void BM_LimbSearchBlocked(benchmark::State& state) {
  SearchGoals(state, Cases().blocked, "blocked_rate", LimbStatus::kJointLimit);
}
BENCHMARK(BM_LimbSearchBlocked)->ArgName("intervals")->Arg(0)->Arg(1);

void BM_ForwardKinematics(benchmark::State& state) {
  const ArmCases& cases = Cases();
  size_t i = 0;
  for (auto _ : state) {
    LimbPose pose = FkOnce(cases.limb, cases.all[i++ & (kGoalCount - 1)].config);
    benchmark::DoNotOptimize(pose);
  }
}
BENCHMARK(BM_ForwardKinematics);

// ---- KDL, the numerical peer -------------------------------------------------

KDL::Chain MakeKdlArm(const Limb& limb) {
  using KDL::Frame;
  using KDL::Joint;
  using KDL::Segment;
  using KDL::Vector;
  KDL::Chain chain;
  chain.addSegment(Segment(Joint(Joint::RotX)));
  chain.addSegment(Segment(Joint(Joint::RotY)));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame(Vector(0, 0, limb.upper))));
  chain.addSegment(Segment(Joint(Joint::RotY)));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame(Vector(0, 0, limb.lower))));
  chain.addSegment(Segment(Joint(Joint::RotX)));
  chain.addSegment(Segment(Joint(Joint::RotY)));
  return chain;
}

// The KDL joints of a swing-twist configuration: the shoulder rotation as
// X-Y-Z angles, the flexion as it is, the forearm and wrist rotation
// q(0,0,v4) q(v5,v6,0) as Z-X-Y angles.
KDL::JntArray KdlJointsOf(const Limb& limb, const LimbConfig& config) {
  const LimbPose pose = ForwardKinematics(limb, config);
  const Eigen::Matrix3d shoulder = pose.base_rotation.toRotationMatrix();
  const Eigen::Matrix3d after_flexion =
      (pose.base_rotation * Eigen::AngleAxisd(config[3], Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  const Eigen::Matrix3d forearm_wrist =
      after_flexion.transpose() * pose.end_rotation.toRotationMatrix();
  const Eigen::Vector3d s = shoulder.eulerAngles(0, 1, 2);
  const Eigen::Vector3d w = forearm_wrist.eulerAngles(2, 0, 1);
  KDL::JntArray q(7);
  q(0) = s[0];
  q(1) = s[1];
  q(2) = s[2];
  q(3) = config[3];
  q(4) = w[0];
  q(5) = w[1];
  q(6) = w[2];
  return q;
}

KDL::Frame KdlFrameOf(const LimbGoal& goal) {
  const Eigen::Quaterniond& q = goal.orientation;
  return KDL::Frame(KDL::Rotation::Quaternion(q.x(), q.y(), q.z(), q.w()),
                    KDL::Vector(goal.position.x(), goal.position.y(), goal.position.z()));
}

KDL::JntArray KdlSeed() {
  KDL::JntArray q(7);  // zeros: arm along z
  q(3) = 1.0;          // elbow bent, away from the straight-arm singularity
  return q;
}

struct KdlGoals {
  KDL::Chain chain;
  std::vector<KDL::Frame> frames;  // Cases().all as KDL frames
  std::string error;               // non-empty: the chain does not match ours
};

// The goals as KDL frames, after checking that the KDL chain is our arm.
KdlGoals MakeKdlGoals() {
  const ArmCases& cases = Cases();
  KdlGoals kdl;
  kdl.chain = MakeKdlArm(cases.limb);
  KDL::ChainFkSolverPos_recursive fk(kdl.chain);
  for (const PoseCase& c : cases.all) {
    kdl.frames.push_back(KdlFrameOf(c.goal));
    KDL::Frame f;
    if (fk.JntToCart(KdlJointsOf(cases.limb, c.config), f) < 0) {
      kdl.error = "KDL forward kinematics failed";
      break;
    }
    const KDL::Twist diff = KDL::diff(f, kdl.frames.back());
    if (diff.vel.Norm() > kKdlFkTolerance || diff.rot.Norm() > kKdlFkTolerance) {
      kdl.error = "the KDL chain does not reproduce reach's forward kinematics";
      break;
    }
  }
  return kdl;
}

const KdlGoals& Kdl() {
  static const KdlGoals kdl = MakeKdlGoals();
  return kdl;
}

[[gnu::noinline]] int KdlSolveOnce(KDL::ChainIkSolverPos& solver, const KDL::JntArray& seed,
                                   const KDL::Frame& goal, KDL::JntArray* out) {
  return solver.CartToJnt(seed, goal, *out);
}

void BM_KdlLma(benchmark::State& state) {
  const KdlGoals& kdl = Kdl();
  if (!kdl.error.empty()) {
    state.SkipWithError(kdl.error.c_str());
    return;
  }
  KDL::ChainIkSolverPos_LMA solver(kdl.chain);
  const KDL::JntArray seed = KdlSeed();
  KDL::JntArray q(7);
  int64_t converged = 0, iterations = 0;
  size_t i = 0;
  for (auto _ : state) {
    const int rc = KdlSolveOnce(solver, seed, kdl.frames[i++ & (kGoalCount - 1)], &q);
    benchmark::DoNotOptimize(q.data.data());
    benchmark::ClobberMemory();
    converged += rc >= 0;
    iterations += solver.lastNrOfIter;
  }
  state.counters["success_rate"] =
      benchmark::Counter(static_cast<double>(converged), benchmark::Counter::kAvgIterations);
  state.counters["kdl_iterations"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_KdlLma)->Unit(benchmark::kMicrosecond);

void BM_KdlNrJl(benchmark::State& state) {
  const KdlGoals& kdl = Kdl();
  if (!kdl.error.empty()) {
    state.SkipWithError(kdl.error.c_str());
    return;
  }
  const LimbLimits& limits = Cases().limb.limits;
  KDL::JntArray q_min(7), q_max(7);
  for (unsigned j = 0; j < 7; ++j) {
    q_min(j) = -kPi;
    q_max(j) = kPi;
  }
  q_min(3) = limits.mid_flexion.min;
  q_max(3) = limits.mid_flexion.max;
  KDL::ChainFkSolverPos_recursive fk(kdl.chain);
  KDL::ChainIkSolverVel_pinv vel(kdl.chain);
  KDL::ChainIkSolverPos_NR_JL solver(kdl.chain, q_min, q_max, fk, vel);
  const KDL::JntArray seed = KdlSeed();
  KDL::JntArray q(7);
  int64_t converged = 0;
  size_t i = 0;
  for (auto _ : state) {
    const int rc = KdlSolveOnce(solver, seed, kdl.frames[i++ & (kGoalCount - 1)], &q);
    benchmark::DoNotOptimize(q.data.data());
    benchmark::ClobberMemory();
    converged += rc >= 0;
  }
  state.counters["success_rate"] =
      benchmark::Counter(static_cast<double>(converged), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_KdlNrJl)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace reach
