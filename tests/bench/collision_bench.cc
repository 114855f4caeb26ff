// The swivel search's validity predicate: one limb query (upper arm, forearm
// and hand) against the office environment (>= 12k triangles) and the
// character's other parts, for collision-free and colliding arm placements;
// also the whole-body query and, for comparison, hull parts (Bullet GJK/EPA
// instead of the closed-form capsule tests).
//
// Besides Google Benchmark's mean, each case reports the per-call median and
// 99th percentile (p50_ns, p99_ns, from steady_clock around each call, which
// adds ~20-30 ns) over the placements it cycles through.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "../support/office_environment.h"
#include "reach/engine/collision_world.h"

namespace reach {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

using ArmPlacement = std::array<BonePlacement, 3>;

Isometry3d At(const Vector3d& p, const Eigen::Matrix3d& r) {
  Isometry3d t = Isometry3d::Identity();
  t.linear() = r;
  t.translation() = p;
  return t;
}

// The standing human's bone transforms with the pelvis leaning forward.
std::vector<Isometry3d> Lean(const testing::StandingHuman& h, double angle) {
  std::vector<Isometry3d> out(h.rest_ms.size());
  const Vector3d pelvis = h.rest_ms[0].translation();
  const Isometry3d turn =
      Eigen::Translation3d(pelvis) * Eigen::AngleAxisd(angle, Vector3d::UnitX()) *
      Eigen::Translation3d(-pelvis);
  for (size_t i = 0; i < out.size(); ++i) out[i] = turn * h.rest_ms[i];
  return out;
}

// Right-arm placements reaching `wrist` from `shoulder` at swivel angles
// spread over the paper's arm range (-15..130 deg): the elbow on its circle
// about the shoulder-wrist axis, measured from the projection of -y.
std::vector<ArmPlacement> SwivelSweep(const testing::StandingHuman& h, const Vector3d& shoulder,
                                      const Vector3d& wrist, int count) {
  const double upper = 0.30, lower = 0.26;
  const Vector3d axis = wrist - shoulder;
  const double d = axis.norm();
  const Vector3d n = axis / d;
  const double along = (upper * upper - lower * lower + d * d) / (2 * d);
  const Vector3d center = shoulder + along * n;
  const double radius = std::sqrt(std::max(0.0, upper * upper - along * along));
  const Vector3d down = -Vector3d::UnitY();
  const Vector3d u = (down - down.dot(n) * n).normalized();
  const Vector3d v = n.cross(u);
  const Vector3d rest_dir = -Vector3d::UnitX();  // right-arm bones run along -x at rest
  std::vector<ArmPlacement> out;
  for (int i = 0; i < count; ++i) {
    const double phi = (-15.0 + 145.0 * i / (count - 1)) * std::numbers::pi / 180.0;
    const Vector3d elbow = center + radius * (std::cos(phi) * u + std::sin(phi) * v);
    const Eigen::Matrix3d ru =
        Eigen::Quaterniond::FromTwoVectors(rest_dir, elbow - shoulder).toRotationMatrix();
    const Eigen::Matrix3d rl =
        Eigen::Quaterniond::FromTwoVectors(rest_dir, wrist - elbow).toRotationMatrix();
    out.push_back({BonePlacement{h.Find("upperarm_r"), At(shoulder, ru)},
                   BonePlacement{h.Find("lowerarm_r"), At(elbow, rl)},
                   BonePlacement{h.Find("hand_r"), At(wrist, rl)}});
  }
  return out;
}

// A capsule's surface sampled into hull points (two hemispheres of rings).
std::vector<Vector3d> CapsuleHullPoints(const BodyPartDesc& c) {
  const Vector3d axis = c.b - c.a;
  const Vector3d z = axis.norm() > 1e-9 ? Vector3d(axis.normalized()) : Vector3d::UnitZ();
  const Vector3d x = z.unitOrthogonal(), y = z.cross(x);
  std::vector<Vector3d> pts;
  for (int cap = 0; cap < 2; ++cap) {
    const Vector3d end = cap == 0 ? c.a : c.b;
    const double sign = cap == 0 ? -1.0 : 1.0;
    pts.push_back(end + sign * c.radius * z);
    for (int ring = 0; ring < 3; ++ring) {
      const double lat = std::numbers::pi / 2 * ring / 3;  // 0 at the equator
      for (int k = 0; k < 10; ++k) {
        const double lon = 2 * std::numbers::pi * k / 10;
        pts.push_back(end + c.radius * (std::cos(lat) * (std::cos(lon) * x + std::sin(lon) * y) +
                                        sign * std::sin(lat) * z));
      }
    }
  }
  return pts;
}

// The office with the standing human, its arm placements classified once.
struct Scene {
  testing::StandingHuman human = testing::MakeStandingHuman();
  CollisionWorld world;
  CharacterBodyId capsules, hulls;
  std::vector<Isometry3d> upright, leaning;
  std::vector<ArmPlacement> free, into_table, into_chest;
  bool ok = true;

  Scene() {
    const testing::OfficeEnvironment env = testing::MakeOfficeEnvironment();
    for (const ObstacleId id : testing::AddOfficeEnvironment(world, env)) ok = ok && id.valid();
    ok = ok && world.TriangleCount() >= 12000;
    SkeletonCapsuleFit fit;
    fit.radii = human.radii;
    std::vector<BodyPartDesc> parts =
        FitCapsulesFromSkeleton(human.parents, human.rest_ms, human.names, fit);
    capsules = world.AddBody(human.parents, human.rest_ms, parts).id;
    for (BodyPartDesc& p : parts) {
      p.hull_points = CapsuleHullPoints(p);
      p.shape = PartShape::kHull;
    }
    hulls = world.AddBody(human.parents, human.rest_ms, parts).id;
    ok = ok && capsules.valid() && hulls.valid();
    upright = human.rest_ms;
    leaning = Lean(human, std::numbers::pi / 4);

    // Free: a target in front at chest height. Table: leaning over it, the
    // hand going down through the top. Chest: the wrist inside the chest.
    const int shoulder = human.Find("upperarm_r");
    const Vector3d s_up = upright[static_cast<size_t>(shoulder)].translation();
    const Vector3d s_lean = leaning[static_cast<size_t>(shoulder)].translation();
    Classify(upright, SwivelSweep(human, s_up, Vector3d(-0.30, 1.25, 0.40), 64), true, &free);
    Classify(leaning, SwivelSweep(human, s_lean, Vector3d(-0.22, 0.84, 0.60), 64), false,
             &into_table);
    Classify(upright, SwivelSweep(human, s_up, Vector3d(0.0, 1.33, 0.13), 64), false, &into_chest);
    ok = ok && free.size() >= 16 && into_table.size() >= 16 && into_chest.size() >= 16;
  }

  // Keeps the placements whose capsule and hull queries agree on `want_free`.
  void Classify(const std::vector<Isometry3d>& body, const std::vector<ArmPlacement>& all,
                bool want_free, std::vector<ArmPlacement>* keep) {
    ok = ok && world.SetBoneTransforms(capsules, body) == CollisionStatus::kOk &&
         world.SetBoneTransforms(hulls, body) == CollisionStatus::kOk;
    std::array<Contact, 1> out;
    for (const ArmPlacement& a : all) {
      const bool c = world.QueryParts(capsules, a, out).free();
      const bool h = world.QueryParts(hulls, a, out).free();
      if (c == want_free && h == want_free) keep->push_back(a);
    }
  }
};

Scene& GetScene() {
  static Scene scene;  // built once: the office BVHs take a while
  return scene;
}

[[gnu::noinline]] CollisionReport LimbQuery(const CollisionWorld& world, CharacterBodyId body,
                                            const ArmPlacement& arm, std::span<Contact> out,
                                            const QueryOptions& options) {
  return world.QueryParts(body, arm, out, options);
}

void ReportPercentiles(benchmark::State& state, std::vector<double>& ns) {
  if (ns.empty()) return;
  std::sort(ns.begin(), ns.end());
  auto at = [&](double q) { return ns[static_cast<size_t>(q * static_cast<double>(ns.size() - 1))]; };
  state.counters["p50_ns"] = at(0.5);
  state.counters["p99_ns"] = at(0.99);
}

enum Placements { kFree, kIntoTable, kIntoChest };
enum Mode { kPredicate, kDetailed };  // first contact only, or the deepest of every pair

void BM_LimbQuery(benchmark::State& state, Placements which, bool hull) {
  Scene& s = GetScene();
  if (!s.ok) {
    state.SkipWithError("scene setup failed (office, body or placement classes)");
    return;
  }
  const std::vector<ArmPlacement>& arms =
      which == kFree ? s.free : which == kIntoTable ? s.into_table : s.into_chest;
  const CharacterBodyId body = hull ? s.hulls : s.capsules;
  if (s.world.SetBoneTransforms(body, which == kIntoTable ? s.leaning : s.upright) !=
      CollisionStatus::kOk) {
    state.SkipWithError("the body's bones were refused");
    return;
  }
  const Mode mode = static_cast<Mode>(state.range(0));
  QueryOptions options;
  options.first_contact_only = mode == kPredicate;
  std::array<Contact, 16> out;
  std::vector<double> ns;
  ns.reserve(1 << 20);
  size_t i = 0;
  int wrong = 0;
  for (auto _ : state) {
    const ArmPlacement& arm = arms[i];
    i = i + 1 == arms.size() ? 0 : i + 1;
    const auto t0 = std::chrono::steady_clock::now();
    const CollisionReport r = LimbQuery(s.world, body, arm, out, options);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r);
    wrong += r.free() != (which == kFree) ? 1 : 0;
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  if (wrong > 0) state.SkipWithError("a query disagreed with the placement's class");
  state.counters["placements"] = static_cast<double>(arms.size());
  ReportPercentiles(state, ns);
}

void BM_BodyQuery(benchmark::State& state, bool hull) {
  Scene& s = GetScene();
  if (!s.ok) {
    state.SkipWithError("scene setup failed");
    return;
  }
  const CharacterBodyId body = hull ? s.hulls : s.capsules;
  if (s.world.SetBoneTransforms(body, s.upright) != CollisionStatus::kOk) {
    state.SkipWithError("the body's bones were refused");
    return;
  }
  std::array<Contact, 16> out;
  std::vector<double> ns;
  ns.reserve(1 << 20);
  int wrong = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const CollisionReport r = s.world.QueryBody(body, out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r);
    wrong += r.free() ? 0 : 1;
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  if (wrong > 0) state.SkipWithError("the standing body should be collision-free");
  state.counters["parts"] = s.world.PartCount(body);
  ReportPercentiles(state, ns);
}

void BM_BuildOffice(benchmark::State& state) {
  const testing::OfficeEnvironment env = testing::MakeOfficeEnvironment();
  for (auto _ : state) {
    CollisionWorld world;
    benchmark::DoNotOptimize(testing::AddOfficeEnvironment(world, env));
  }
  state.counters["triangles"] = env.TriangleCount();
}

BENCHMARK_CAPTURE(BM_LimbQuery, capsules_free, kFree, false)->Arg(kPredicate)->Arg(kDetailed);
BENCHMARK_CAPTURE(BM_LimbQuery, capsules_into_table, kIntoTable, false)
    ->Arg(kPredicate)->Arg(kDetailed);
BENCHMARK_CAPTURE(BM_LimbQuery, capsules_into_chest, kIntoChest, false)
    ->Arg(kPredicate)->Arg(kDetailed);
BENCHMARK_CAPTURE(BM_LimbQuery, hulls_free, kFree, true)->Arg(kPredicate)->Arg(kDetailed);
BENCHMARK_CAPTURE(BM_LimbQuery, hulls_into_table, kIntoTable, true)
    ->Arg(kPredicate)->Arg(kDetailed);
BENCHMARK_CAPTURE(BM_LimbQuery, hulls_into_chest, kIntoChest, true)
    ->Arg(kPredicate)->Arg(kDetailed);
BENCHMARK_CAPTURE(BM_BodyQuery, capsules, false);
BENCHMARK_CAPTURE(BM_BodyQuery, hulls, true);
BENCHMARK(BM_BuildOffice)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace reach
