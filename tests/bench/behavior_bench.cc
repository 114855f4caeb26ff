// Body behavior evaluation (paper "Body Control"): locate the swing in the
// triangulation by walking from the cursor's last triangle, then blend the
// three key postures and their swivel params.
//
// n key postures (9, 100, 1000) at random swings inside the right shoulder's
// swing ellipse (DefaultLimits), plus the four frame keys; postures of a
// 20-joint body (root translation, 16 ball joints, 2 elbows, a knee: 52
// values), all joints set. Queries, pre-generated from kSeed and cycled:
//   Coherent  a slowly moving swing: kQueryCount points along a closed
//             Lissajous path inside the ellipse, about 0.006 rad apart (a
//             hand at ~0.4 rad/s sampled at 60 Hz), the cursor kept.
//   Random    uniform in the ellipse, the cursor kept (so each walk starts
//             at the previous, unrelated, triangle).
// Counter steps: triangles the walk visited, mean per query; it should stay
// flat with n for coherent queries and grow like sqrt(n) for random ones.
// BM_PostureBlend3 is the blend alone, for the share of the walk.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "reach/ik/behavior.h"
#include "reach/ik/limb.h"
#include "reach/ik/math.h"
#include "reach/ik/posture.h"
#include "support/postures.h"

namespace reach {
namespace {

using testing::BodyLayout;

constexpr uint64_t kSeed = 20080101;
constexpr int kQueryCount = 4096;

Posture RandomPosture(const std::shared_ptr<const PostureLayout>& layout, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> value(-0.5, 0.5);
  Posture p(layout);
  for (int j = 0; j < layout->joint_count(); ++j) {
    double v[3];
    for (int i = 0; i < layout->size(j); ++i) v[i] = value(rng);
    p.SetValues(j, {v, static_cast<size_t>(layout->size(j))});
  }
  return p;
}

Eigen::Vector2d RandomSwingInEllipse(std::mt19937_64& rng, const SwingEllipse& e) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const Eigen::Vector2d p(u(rng), u(rng));
    if (p.squaredNorm() <= 1.0) return Eigen::Vector2d(p.x() * e.rx, p.y() * e.ry);
  }
}

struct Setup {
  BodyBehavior behavior;
  std::vector<Eigen::Vector2d> coherent, random;
};

Setup MakeSetup(int n) {
  std::mt19937_64 rng(kSeed + static_cast<uint64_t>(n));
  const SwingEllipse ellipse = DefaultLimits(LimbKind::kRightArm).base_swing;
  const auto layout = BodyLayout();
  Setup s{BodyBehavior(ellipse, RandomPosture(layout, rng)), {}, {}};
  while (s.behavior.KeyCount() < kFrameVertexCount + n) {
    // A random swing may land on a key already there (kDuplicate): fewer keys.
    static_cast<void>(s.behavior.AddKey(RandomSwingInEllipse(rng, ellipse), RandomPosture(layout, rng)));
  }
  for (int i = 0; i < kQueryCount; ++i) {
    const double t = 2.0 * kPi * i / kQueryCount;
    s.coherent.emplace_back(0.9 * ellipse.rx * std::sin(3 * t), 0.9 * ellipse.ry * std::cos(2 * t));
    s.random.push_back(RandomSwingInEllipse(rng, ellipse));
  }
  return s;
}

[[gnu::noinline]] BehaviorStatus Evaluate(const BodyBehavior& b, const Eigen::Vector2d& s,
                                          BehaviorCursor* cursor, BehaviorSample* out) {
  return b.Evaluate(s, cursor, out);
}

void Run(benchmark::State& state, bool coherent) {
  const int n = static_cast<int>(state.range(0));
  const Setup setup = MakeSetup(n);
  const std::vector<Eigen::Vector2d>& queries = coherent ? setup.coherent : setup.random;
  BehaviorSample sample = setup.behavior.MakeSample();
  BehaviorCursor cursor;
  // Self-check: every query locates inside the frame and blends to weights
  // that reproduce the query.
  for (const Eigen::Vector2d& q : queries) {
    if (setup.behavior.Evaluate(q, &cursor, &sample) != BehaviorStatus::kOk) {
      state.SkipWithError("a query inside the ellipse did not evaluate");
      return;
    }
    Eigen::Vector2d back = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) back += sample.weights[k] * setup.behavior.Swing(sample.keys[k]);
    if ((back - q).norm() > 1e-12) {
      state.SkipWithError("barycentric weights do not reproduce the query");
      return;
    }
  }
  size_t i = 0;
  int64_t steps = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Evaluate(setup.behavior, queries[i], &cursor, &sample));
    benchmark::DoNotOptimize(sample.posture.values().data());
    benchmark::ClobberMemory();
    steps += sample.steps;
    if (++i == queries.size()) i = 0;
  }
  state.counters["steps"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  state.counters["keys"] = static_cast<double>(setup.behavior.KeyCount());
}

void BM_BehaviorEvaluateCoherent(benchmark::State& state) { Run(state, true); }
void BM_BehaviorEvaluateRandom(benchmark::State& state) { Run(state, false); }
BENCHMARK(BM_BehaviorEvaluateCoherent)->Arg(9)->Arg(100)->Arg(1000);
BENCHMARK(BM_BehaviorEvaluateRandom)->Arg(9)->Arg(100)->Arg(1000);

[[gnu::noinline]] PostureStatus Blend(const Posture& a, const Posture& b, const Posture& c,
                                      const Eigen::Vector3d& w, Posture* out) {
  return Blend3(a, b, c, w, out);
}

void BM_PostureBlend3(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const auto layout = BodyLayout();
  const Posture a = RandomPosture(layout, rng), b = RandomPosture(layout, rng),
                c = RandomPosture(layout, rng);
  Posture out(layout);
  const Eigen::Vector3d w(0.2, 0.3, 0.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(Blend(a, b, c, w, &out));
    benchmark::DoNotOptimize(out.values().data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PostureBlend3);

}  // namespace
}  // namespace reach
