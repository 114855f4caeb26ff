// Whole-body reach ticks of reach::engine (DESIGN.md "One tick of one
// character"): motion, behavior posture, weight, collision correction, arm IK
// with the swivel search, leg IK, outcome.
//
//   BM_ReachTick               one default character, no collision world
//   BM_ReachTickCollision12k   the same in the office of tests/support (about
//                              15,000 triangles, no floor), environment and
//                              self-collision tested by Bullet
//   BM_ReachTick1000/threads   1,000 characters, no collision; threads = 1
//                              serial, 2 on a ThreadPool with one worker
//   BM_PhysicsStep/settled     the physics world alone: 50 dynamic bodies
//                              (boxes, spheres, capsules, wedges) dropped over
//                              the office with its floor (tests/support
//                              physics_scene.h), one 60 Hz step (4 substeps)
//                              per iteration. settled:1 measures after 10 s
//                              of simulation (the bodies lie about, most
//                              asleep: a game's usual case); settled:0 drops
//                              them again every 4 s (falling, landing,
//                              settling: the worst case)
//   BM_PhysicsStepCoarseRoom/settled
//                              the same over the office with its flat faces
//                              left whole (under 1,000 triangles, a game's
//                              collision mesh): what the fine tessellation
//                              costs each awake body
//   BM_ReachTickDynamics       BM_ReachTickCollision12k's character in that
//                              physics scene, settled, with TickWithPhysics:
//                              the step, then the reach meeting the bodies
//                              where they are, a carry in progress: its right
//                              hand has taken a 6 cm box handed to it
//                              (physics_scene.h ReachAndTake: reached on the
//                              body, then Grasp) and carries it to its goals,
//                              along motions (a new one every 45 ticks), as a
//                              game's are, the box meeting the room and the
//                              bodies with the arm
//   BM_ReachTick100Carriers/threads
//                              100 such carriers on a grid beside the office,
//                              in its physics world with its 50 bodies, each
//                              carrying its own box to its goals (staggered);
//                              threads = 1 serial, 2 on a ThreadPool with one
//                              worker, first checked against a serial crowd
//                              (poses and bodies hashed after 120 ticks)
//
// Every iteration gives each character a new right-hand goal (position and
// orientation, no motion: the hand goes there this tick) and ticks once, so
// each tick starts its swivel search away from the previous answer: the
// harder case for the search. Goals: kGoalCount random arm configurations
// inside the limits (elbow bent >= 30 deg) placed by forward kinematics from
// the initial shoulder, generated once from kSeed and cycled.
//
// Counters: p50_us / p99_us (per tick of one character, from a clock around
// each Tick; for BM_ReachTick1000 per whole tick), reached_rate, queries
// (collision queries per tick), per_character_us (BM_ReachTick1000);
// physics_p50_us / physics_p99_us and reach_p50_us / reach_p99_us (the two
// halves of a tick with physics, from TickWithPhysics's clocks), cpu_p50_us
// / cpu_p99_us (the whole tick in the thread's CPU time: a shared machine's
// preemption left out; for BM_ReachTick100Carriers the process's, both
// threads), awake (the bodies' mean awake fraction); BM_ReachTickDynamics
// also start_reach_* (the reach half on the first two ticks of a goal's
// motion, two in 45: the motion's plan, sampled on the first and searched on
// the second) and steady_reach_* (the other ticks), and
// awake_max (the most of the 50 bodies awake at once, sampled every 16 ticks).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "../support/office_environment.h"
#include "../support/physics_scene.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/physics_tick.h"
#include "reach/engine/default_character.h"
#include "reach/engine/reach.h"
#include "reach/engine/thread_pool.h"
#include "reach/engine/world.h"

namespace reach {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

constexpr int kGoalCount = 1024;  // power of two: indices wrap with a mask
constexpr uint64_t kSeed = 0x7265616368746b31ULL;
constexpr size_t kSamples = 1 << 16;  // per-tick clock samples kept (a ring)

CharacterSetup DefaultSetup() {
  CharacterSetup s;
  s.character = MakeDefaultCharacter();
  s.initial_pose = MakeDefaultInitialPose(*s.character);
  s.behaviors = MakeDefaultBehaviors();
  s.parts = DefaultBodyParts(s.character->skeleton());
  return s;
}

LimbConfig RandomConfig(const LimbLimits& l, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto swing = [&](const SwingEllipse& e, double scale) {
    Vector2d s;
    do s = Vector2d(u(rng), u(rng));
    while (s.squaredNorm() > 1);
    return Vector2d(scale * e.rx * s.x(), scale * e.ry * s.y());
  };
  auto range = [&](const Range& r, double scale) {
    return 0.5 * (r.min + r.max) + 0.5 * scale * (r.max - r.min) * u(rng);
  };
  const Vector2d bs = swing(l.base_swing, 0.7), es = swing(l.end_swing, 0.5);
  LimbConfig c;
  c << bs.x(), bs.y(), range(l.base_twist, 0.5),
      std::uniform_real_distribution<double>(Deg(30), Deg(110))(rng), range(l.mid_twist, 0.5),
      es.x(), es.y();
  return c;
}

// Right-hand goals relative to a character's initial shoulder, in its model space.
std::vector<HandTarget> MakeGoals(const World& world, Entity e) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const Transform shoulder = cc->model_to_world.Inverse() * GetReachAnchors(world, e)->shoulder_ws[Hand::kRight];
  const LimbAdapter& arm = cc->character->limb(LimbKind::kRightArm);
  std::mt19937_64 rng(kSeed);
  std::vector<HandTarget> goals(kGoalCount);
  for (HandTarget& t : goals) {
    const LimbPose fk = ForwardKinematics(arm.limb, RandomConfig(arm.limb.limits, rng));
    t.position_ws = shoulder * fk.effector;
    t.orientation_ws = (shoulder.rotation * fk.end_rotation).normalized();
    t.animate = false;
  }
  return goals;
}

HandTarget Placed(const HandTarget& model_goal, const Transform& model_to_world) {
  HandTarget t = model_goal;
  t.position_ws = model_to_world * model_goal.position_ws;
  t.orientation_ws = (model_to_world.rotation * model_goal.orientation_ws).normalized();
  return t;
}

__attribute__((noinline)) void TickOnce(World& world, const TickOptions& options) {
  Tick(world, options);
}

struct Percentiles {
  std::vector<double> samples = std::vector<double>(kSamples);
  size_t count = 0;
  void Add(double seconds) { samples[count++ % kSamples] = seconds; }
  double last() const { return count ? samples[(count - 1) % kSamples] : 0; }
  void Report(benchmark::State& state, const char* p50, const char* p99) {
    const size_t n = std::min(count, kSamples);
    if (n == 0) return;
    std::vector<double> sorted(samples.begin(), samples.begin() + static_cast<long>(n));
    std::sort(sorted.begin(), sorted.end());
    auto at = [&](double q) { return sorted[std::min(n - 1, static_cast<size_t>(q * double(n)))] * 1e6; };
    state.counters[p50] = at(0.5);
    state.counters[p99] = at(0.99);
  }
};

// One character; `collision` may be null.
void RunOneCharacter(benchmark::State& state, CollisionWorld* collision) {
  World world;
  const Entity e = AddCharacter(world, DefaultSetup(), collision);
  const std::vector<HandTarget> goals = MakeGoals(world, e);
  if (collision != nullptr) {
    std::vector<Contact> contacts(4);
    if (!collision->QueryBody(GetCollisionBody(world, e), contacts).free()) {
      state.SkipWithError("the initial pose collides");
      return;
    }
  }
  TickOptions options;
  options.collision = collision;
  Percentiles clock;
  size_t i = 0, reached = 0, ticks = 0, queries = 0, corrections = 0, arm_tests = 0;
  const ReachOutcome* outcome = GetOutcome(world, e);
  for (auto _ : state) {
    if (SetReachTarget(world, e, Hand::kRight, goals[i++ & (kGoalCount - 1)]) != TargetStatus::kOk) {
      state.SkipWithError("a goal was refused");
      return;
    }
    const Clock::time_point start = Clock::now();
    TickOnce(world, options);
    clock.Add(std::chrono::duration<double>(Clock::now() - start).count());
    benchmark::DoNotOptimize(outcome->status);
    reached += outcome->status == LimbStatus::kReached;
    queries += static_cast<size_t>(outcome->collision_queries);
    corrections += static_cast<size_t>(outcome->corrections);
    arm_tests += static_cast<size_t>(outcome->arms[Hand::kRight].tests);
    ++ticks;
  }
  // Without obstacles every goal is reachable by construction.
  if (collision == nullptr && reached != ticks) state.SkipWithError("a free-space goal was not reached");
  clock.Report(state, "p50_us", "p99_us");
  state.counters["reached_rate"] = ticks ? double(reached) / double(ticks) : 0;
  state.counters["queries"] = ticks ? double(queries) / double(ticks) : 0;
  state.counters["corrections"] = ticks ? double(corrections) / double(ticks) : 0;
  state.counters["arm_tests"] = ticks ? double(arm_tests) / double(ticks) : 0;
}

void BM_ReachTick(benchmark::State& state) { RunOneCharacter(state, nullptr); }
BENCHMARK(BM_ReachTick);

void BM_ReachTickCollision12k(benchmark::State& state) {
  static const testing::OfficeEnvironment env = testing::MakeOfficeEnvironment();
  CollisionWorld collision;
  testing::AddOfficeEnvironment(collision, env);
  if (collision.TriangleCount() < 12000) {
    state.SkipWithError("the office has fewer than 12k triangles");
    return;
  }
  state.counters["triangles"] = collision.TriangleCount();
  RunOneCharacter(state, &collision);
}
BENCHMARK(BM_ReachTickCollision12k);

void BM_ReachTick1000(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  World world;
  const CharacterSetup base = DefaultSetup();
  std::vector<Entity> characters;
  std::vector<Transform> placements;
  for (int k = 0; k < 1000; ++k) {
    CharacterSetup s = base;
    s.model_to_world.translation = Vector3d(1.5 * (k % 40), 0, 1.5 * (k / 40));
    characters.push_back(AddCharacter(world, s));
    placements.push_back(s.model_to_world);
  }
  const std::vector<HandTarget> goals = MakeGoals(world, characters[0]);
  ThreadPool pool(threads);
  TickOptions options;
  options.pool = threads > 1 ? &pool : nullptr;
  options.grain = 16;
  Percentiles clock;
  size_t i = 0, reached = 0, total = 0;
  for (auto _ : state) {
    for (size_t k = 0; k < characters.size(); ++k) {
      if (SetReachTarget(world, characters[k], Hand::kRight,
                         Placed(goals[(i + 7 * k) & (kGoalCount - 1)], placements[k])) !=
          TargetStatus::kOk) {
        state.SkipWithError("a goal was refused");
        return;
      }
    }
    ++i;
    const Clock::time_point start = Clock::now();
    TickOnce(world, options);
    clock.Add(std::chrono::duration<double>(Clock::now() - start).count());
    for (Entity e : characters) reached += GetOutcome(world, e)->status == LimbStatus::kReached;
    total += characters.size();
  }
  if (reached != total) state.SkipWithError("a free-space goal was not reached");
  clock.Report(state, "p50_us", "p99_us");
  state.counters["per_character_us"] = state.counters["p50_us"] / double(characters.size());
  state.counters["reached_rate"] = total ? double(reached) / double(total) : 0;
}
BENCHMARK(BM_ReachTick1000)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// ---------------------------------------------------------------------------
// Physics

constexpr int kBodies = 50;
constexpr uint64_t kBodySeed = 0x626f646965730001ULL;
constexpr int kRedrop = 240;  // ticks between drops (4 s at 60 Hz)
constexpr int kSettle = 600;  // ticks simulated before a settled measure (10 s)

struct PhysicsScene {
  testing::OfficeEnvironment env;
  CollisionWorld collision;
  std::vector<PhysicsBodyDesc> descs = testing::RandomBodies(kBodies, kBodySeed);
  std::vector<PhysicsBodyId> ids;
  std::unique_ptr<PhysicsWorld> physics;

  explicit PhysicsScene(const PhysicsSettings& settings,
                        testing::OfficeEnvironment room = testing::OfficeWithFloor())
      : env(std::move(room)) {
    for (const ObstacleId id : testing::AddOfficeEnvironment(collision, env)) {
      if (!id.valid()) return;
    }
    physics = std::make_unique<PhysicsWorld>(collision, settings);
    for (const PhysicsBodyDesc& d : descs) ids.push_back(physics->AddBody(d).id);
  }
  bool ok() const {
    return physics && ids.size() == static_cast<size_t>(kBodies) &&
           std::all_of(ids.begin(), ids.end(), [&](PhysicsBodyId id) { return physics->Contains(id); });
  }
  // Every body back where it started, at rest.
  void Redrop() {
    for (size_t i = 0; i < ids.size(); ++i) {
      if (physics->SetTransform(ids[i], descs[i].pose_ws) != PhysicsStatus::kOk) return;
    }
  }
  double AwakeFraction() const {
    int awake = 0;
    BodyState s;
    for (const PhysicsBodyId id : ids) awake += physics->GetState(id, &s) == PhysicsStatus::kOk && !s.sleeping;
    return double(awake) / double(ids.size());
  }
};

double ThreadCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

__attribute__((noinline)) StepResult StepOnce(PhysicsWorld& physics, double dt) { return physics.Step(dt); }

// The bodies left to fall and settle for kSettle ticks.
bool Settle(PhysicsScene& scene) {
  for (int i = 0; i < kSettle; ++i) {
    if (scene.physics->Step(1.0 / 60.0).status != PhysicsStatus::kOk) return false;
  }
  return true;
}

void RunPhysicsStep(benchmark::State& state, testing::OfficeEnvironment room) {
  const bool settled = state.range(0) != 0;
  PhysicsScene scene{PhysicsSettings{}, std::move(room)};
  if (!scene.ok() || (settled && !Settle(scene))) {
    state.SkipWithError("the physics scene could not be built");
    return;
  }
  Percentiles clock, cpu;
  double awake = 0;
  size_t ticks = 0, substeps = 0;
  for (auto _ : state) {
    if (!settled && ticks % kRedrop == 0) scene.Redrop();
    const Clock::time_point start = Clock::now();
    const double cpu0 = ThreadCpuSeconds();
    const StepResult r = StepOnce(*scene.physics, 1.0 / 60.0);
    cpu.Add(ThreadCpuSeconds() - cpu0);
    clock.Add(std::chrono::duration<double>(Clock::now() - start).count());
    benchmark::DoNotOptimize(r.substeps);
    substeps += static_cast<size_t>(r.substeps);
    if (ticks % 16 == 0) awake += scene.AwakeFraction();
    ++ticks;
  }
  clock.Report(state, "p50_us", "p99_us");
  cpu.Report(state, "cpu_p50_us", "cpu_p99_us");
  state.counters["bodies"] = kBodies;
  state.counters["triangles"] = scene.collision.TriangleCount();
  state.counters["substeps"] = ticks ? double(substeps) / double(ticks) : 0;
  state.counters["awake"] = ticks ? awake / double((ticks + 15) / 16) : 0;
}
void BM_PhysicsStep(benchmark::State& state) { RunPhysicsStep(state, testing::OfficeWithFloor()); }
BENCHMARK(BM_PhysicsStep)->Arg(1)->Arg(0)->ArgName("settled");
void BM_PhysicsStepCoarseRoom(benchmark::State& state) {
  RunPhysicsStep(state, testing::CoarseOfficeWithFloor());
}
BENCHMARK(BM_PhysicsStepCoarseRoom)->Arg(1)->Arg(0)->ArgName("settled");

__attribute__((noinline)) PhysicsTickResult TickPhysicsOnce(World& world, PhysicsWorld& physics,
                                                            const TickOptions& options) {
  return TickWithPhysics(world, physics, options);
}

// Wall, thread-CPU, physics and reach clocks of ticks with physics.
struct TickClocks {
  Percentiles whole, cpu, physics, reach;
  void Report(benchmark::State& state) {
    whole.Report(state, "p50_us", "p99_us");
    cpu.Report(state, "cpu_p50_us", "cpu_p99_us");
    physics.Report(state, "physics_p50_us", "physics_p99_us");
    reach.Report(state, "reach_p50_us", "reach_p99_us");
  }
};

double ProcessCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// One TickWithPhysics, timed. `cpu` is the thread's CPU time (one thread) or
// the process's (a pool: the workers' time too).
bool TimedPhysicsTick(World& world, PhysicsWorld& physics, const TickOptions& options, bool process_cpu,
                      TickClocks& clocks) {
  const Clock::time_point start = Clock::now();
  const double cpu0 = process_cpu ? ProcessCpuSeconds() : ThreadCpuSeconds();
  const PhysicsTickResult r = TickPhysicsOnce(world, physics, options);
  clocks.cpu.Add((process_cpu ? ProcessCpuSeconds() : ThreadCpuSeconds()) - cpu0);
  clocks.whole.Add(std::chrono::duration<double>(Clock::now() - start).count());
  clocks.physics.Add(r.physics_seconds);
  clocks.reach.Add(r.reach_seconds);
  return r.physics.status == PhysicsStatus::kOk && r.dropped == 0 && r.released == 0;
}

constexpr int kGoalTicks = 45;  // ticks between a carrier's goals (0.75 s at 60 Hz)

// A carrier's next goal, on a motion: the box goes with the hand.
HandTarget CarryGoal(const std::vector<HandTarget>& goals, size_t index, const Transform& model_to_world) {
  HandTarget goal = Placed(goals[index & (kGoalCount - 1)], model_to_world);
  goal.animate = true;
  return goal;
}

void BM_ReachTickDynamics(benchmark::State& state) {
  PhysicsScene scene{PhysicsSettings{}};
  if (!scene.ok() || scene.collision.TriangleCount() < 12000 || !Settle(scene)) {
    state.SkipWithError("the physics scene could not be built");
    return;
  }
  World world;
  const Entity e = AddCharacter(world, DefaultSetup(), &scene.collision);
  const std::vector<HandTarget> goals = MakeGoals(world, e);
  const PhysicsBodyId box = scene.physics->AddBody(testing::HandedBox(world, e)).id;
  TickOptions options;
  if (!testing::ReachAndTake(world, *scene.physics, std::span(&e, 1), std::span(&box, 1), options)) {
    state.SkipWithError("the handed box was not taken");
    return;
  }
  const Transform placement = world.Get<CharacterComponent>(e)->model_to_world;
  TickClocks clocks;
  Percentiles start_reach, steady_reach;  // the reach on a goal motion's first two ticks, and on the others
  size_t i = 0, reached = 0, ticks = 0, queries = 0;
  const ReachOutcome* outcome = GetOutcome(world, e);
  double awake = 0, awake_max = 0;
  for (auto _ : state) {
    if (ticks % 16 == 0) {
      const double a = scene.AwakeFraction();
      awake += a;
      awake_max = std::max(awake_max, a);
    }
    const bool start = ticks % kGoalTicks == 0;
    const bool planning = ticks % kGoalTicks < 2;  // the plan's two ticks
    if (start && SetReachTarget(world, e, Hand::kRight, CarryGoal(goals, i++, placement)) != TargetStatus::kOk) {
      state.SkipWithError("a goal was refused");
      return;
    }
    if (!TimedPhysicsTick(world, *scene.physics, options, false, clocks)) {
      state.SkipWithError("the tick failed or the box was dropped");
      return;
    }
    (planning ? start_reach : steady_reach).Add(clocks.reach.last());
    benchmark::DoNotOptimize(outcome->status);
    reached += outcome->status == LimbStatus::kReached;
    queries += static_cast<size_t>(outcome->collision_queries);
    ++ticks;
  }
  if (HeldBody(world, e, Hand::kRight) != box) state.SkipWithError("the box is no longer held");
  clocks.Report(state);
  start_reach.Report(state, "start_reach_p50_us", "start_reach_p99_us");
  steady_reach.Report(state, "steady_reach_p50_us", "steady_reach_p99_us");
  state.counters["awake_max"] = awake_max * kBodies;
  state.counters["bodies"] = kBodies + 1;
  state.counters["triangles"] = scene.collision.TriangleCount();
  state.counters["reached_rate"] = ticks ? double(reached) / double(ticks) : 0;
  state.counters["queries"] = ticks ? double(queries) / double(ticks) : 0;
  state.counters["awake"] = ticks ? awake / double((ticks + 15) / 16) : 0;
}
BENCHMARK(BM_ReachTickDynamics);

// ---------------------------------------------------------------------------
// 100 carriers

constexpr int kCarriers = 100;
constexpr int kCarryCheckTicks = 120;  // serial against parallel, after the takes

// kCarriers characters beside the office of PhysicsScene (a 10 x 10 grid,
// 1.2 m apart, clear of its walls), each carrying its handed box, in the
// scene's physics world with its 50 settled bodies.
struct CarrierCrowd {
  PhysicsScene scene{PhysicsSettings{}};
  World world;
  std::vector<Entity> characters;
  std::vector<Transform> placements;
  std::vector<PhysicsBodyId> boxes;
  std::vector<HandTarget> goals;
  size_t tick = 0;

  // False when the scene could not be built or a box was not taken.
  bool Build(const TickOptions& options) {
    if (!scene.ok() || !Settle(scene)) return false;
    const CharacterSetup base = DefaultSetup();
    for (int k = 0; k < kCarriers; ++k) {
      CharacterSetup s = base;
      s.model_to_world.translation = Vector3d(2.4 + 1.2 * (k % 10), 0, -5.4 + 1.2 * (k / 10));
      characters.push_back(AddCharacter(world, s, &scene.collision));
      placements.push_back(s.model_to_world);
    }
    for (const Entity e : characters) boxes.push_back(scene.physics->AddBody(testing::HandedBox(world, e)).id);
    goals = MakeGoals(world, characters[0]);
    return testing::ReachAndTake(world, *scene.physics, characters, boxes, options);
  }
  // Each carrier's new goal every kGoalTicks ticks, the carriers staggered.
  bool SetGoals() {
    for (size_t k = 0; k < characters.size(); ++k) {
      if ((tick + k) % kGoalTicks != 0) continue;
      const size_t index = (tick + k) / kGoalTicks + 7 * k;
      if (SetReachTarget(world, characters[k], Hand::kRight, CarryGoal(goals, index, placements[k])) !=
          TargetStatus::kOk) {
        return false;
      }
    }
    ++tick;
    return true;
  }
  bool AllHeld() const {
    for (size_t k = 0; k < characters.size(); ++k) {
      if (HeldBody(world, characters[k], Hand::kRight) != boxes[k]) return false;
    }
    return true;
  }
  uint64_t Hash() const { return HashPoses(world) ^ (scene.physics->HashBodies() * 0x9e3779b97f4a7c15ULL); }
};

// A serial and a parallel crowd, the same calls: false when their poses or
// bodies differ after the takes and kCarryCheckTicks ticks of carrying.
bool CrowdIsDeterministic(ThreadPool& pool) {
  TickOptions serial, parallel;
  parallel.pool = &pool;
  CarrierCrowd a, b;
  if (!a.Build(serial) || !b.Build(parallel)) return false;
  for (int t = 0; t < kCarryCheckTicks; ++t) {
    if (!a.SetGoals() || !b.SetGoals()) return false;
    (void)TickWithPhysics(a.world, *a.scene.physics, serial);
    (void)TickWithPhysics(b.world, *b.scene.physics, parallel);
  }
  return a.Hash() == b.Hash() && a.AllHeld() && b.AllHeld();
}

// Counters as BM_ReachTickDynamics's, per tick of the whole crowd; cpu_* is
// the process's CPU time (both threads); deterministic: 1 when a serial and a
// 2-thread crowd hashed alike (checked once, before the first measure).
void BM_ReachTick100Carriers(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  ThreadPool pool(threads);
  TickOptions options;
  options.pool = threads > 1 ? &pool : nullptr;
  options.grain = 4;
  if (threads > 1) {
    // Once a process: the check builds two crowds of its own.
    static const bool deterministic = CrowdIsDeterministic(pool);
    if (!deterministic) {
      state.SkipWithError("serial and parallel crowds differ");
      return;
    }
  }
  CarrierCrowd crowd;
  if (!crowd.Build(options)) {
    state.SkipWithError("the crowd could not be built or a box was not taken");
    return;
  }
  TickClocks clocks;
  size_t reached = 0, total = 0;
  for (auto _ : state) {
    if (!crowd.SetGoals()) {
      state.SkipWithError("a goal was refused");
      return;
    }
    if (!TimedPhysicsTick(crowd.world, *crowd.scene.physics, options, true, clocks)) {
      state.SkipWithError("the tick failed or a box was dropped");
      return;
    }
    for (const Entity e : crowd.characters) reached += GetOutcome(crowd.world, e)->status == LimbStatus::kReached;
    total += crowd.characters.size();
  }
  if (!crowd.AllHeld()) state.SkipWithError("a box is no longer held");
  clocks.Report(state);
  state.counters["carriers"] = kCarriers;
  state.counters["bodies"] = crowd.scene.physics->BodyCount();
  state.counters["reached_rate"] = total ? double(reached) / double(total) : 0;
  if (threads > 1) state.counters["deterministic"] = 1;
}
BENCHMARK(BM_ReachTick100Carriers)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace reach
