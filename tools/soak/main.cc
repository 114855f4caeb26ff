// reach_soak: characters tick for a long time with random retargeting
// (reachable, unreachable, blocked by obstacles, invalid targets), checking
// after every tick that every pose is finite and every outcome consistent,
// and measuring the resident set size (/proc/self/statm) at the start, during
// and at the end, to show that memory stays flat. A tool, not a unit test.
//
//   reach_soak [--characters N] [--ticks T] [--seed S] [--retarget-ticks K]
//              [--dt SECONDS] [--threads N] [--no-collision] [--report-ticks R]
//
// Defaults: 10 characters, 1,000,000 ticks of 1/60 s, each character getting a
// new target every 90 ticks on average, serial, with the collision world
// (a table, a wall and a ball in front of each character). Exit status 1 when
// a check failed (the first few failures are printed), 2 for bad options.
//
// Consistency checks, each tick, each character:
//   - every joint transform of the pose is finite with a unit rotation;
//   - the outcome's status and stage agree with its arms and legs;
//   - an arm that reached has its palm on the tick's goal (1e-6 m) and, with
//     an orientation, its hand frame on the goal orientation (1e-6 rad);
//   - an arm unreachable-far has the goal out of reach of its shoulder;
//   - an invalid target is refused by SetReachTarget and changes nothing.
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/character.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/default_character.h"
#include "reach/engine/reach.h"
#include "reach/engine/thread_pool.h"
#include "reach/engine/world.h"
#include "reach/ik/math.h"

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

struct Options {
  int characters = 10;
  long long ticks = 1000000;
  uint64_t seed = 1;
  int retarget_ticks = 90;
  double dt = 1.0 / 60.0;
  int threads = 1;
  bool collision = true;
  long long report_ticks = 100000;
};

bool ParseOptions(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "reach_soak: %s needs a value\n", name);
        return nullptr;
      }
      return argv[++i];
    };
    const char* v = nullptr;
    if (a == "--no-collision") {
      o->collision = false;
    } else if (a == "--characters" && (v = value("--characters"))) {
      o->characters = std::atoi(v);
    } else if (a == "--ticks" && (v = value("--ticks"))) {
      o->ticks = std::atoll(v);
    } else if (a == "--seed" && (v = value("--seed"))) {
      o->seed = std::strtoull(v, nullptr, 10);
    } else if (a == "--retarget-ticks" && (v = value("--retarget-ticks"))) {
      o->retarget_ticks = std::atoi(v);
    } else if (a == "--dt" && (v = value("--dt"))) {
      o->dt = std::atof(v);
    } else if (a == "--threads" && (v = value("--threads"))) {
      o->threads = std::atoi(v);
    } else if (a == "--report-ticks" && (v = value("--report-ticks"))) {
      o->report_ticks = std::atoll(v);
    } else {
      std::fprintf(stderr,
                   "usage: reach_soak [--characters N] [--ticks T] [--seed S] "
                   "[--retarget-ticks K] [--dt S] [--threads N] [--no-collision] "
                   "[--report-ticks R]\n");
      return false;
    }
  }
  return o->characters >= 1 && o->ticks >= 1 && o->retarget_ticks >= 1 && o->dt > 0 &&
         o->threads >= 1 && o->report_ticks >= 1;
}

// Resident set size in MiB (statm's second field is resident pages).
double RssMiB() {
  std::ifstream statm("/proc/self/statm");
  long long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

// What a retarget asks for, and so which statuses are expected of it.
enum class TargetKind : uint8_t { kReachable, kFar, kBlocked, kInvalid, kClear, kCount };
const char* ToString(TargetKind k) {
  switch (k) {
    case TargetKind::kReachable: return "reachable";
    case TargetKind::kFar: return "far";
    case TargetKind::kBlocked: return "blocked";
    case TargetKind::kInvalid: return "invalid";
    case TargetKind::kClear: return "clear";
    case TargetKind::kCount: break;
  }
  return "?";
}

struct Soaked {
  Entity entity;
  Transform placement;
  std::array<Vector3d, 2> shoulder_ws;  // p_init's shoulders, world
  std::array<TargetKind, 2> kind{TargetKind::kClear, TargetKind::kClear};
};

constexpr int kStatusCount = static_cast<int>(LimbStatus::kInvalidInput) + 1;

struct Tally {
  // Arm statuses of active arms, by what their target was.
  std::array<std::array<long long, kStatusCount>, static_cast<size_t>(TargetKind::kCount)> arm{};
  std::array<long long, kStatusCount> overall{};
  std::array<long long, kStatusCount> legs{};
  std::map<std::string, long long> stages;
  std::array<long long, static_cast<size_t>(TargetKind::kCount)> retargets{};
  long long failures = 0;
  long long body_collides = 0, corrections = 0, collision_queries = 0;
};

void Fail(Tally* t, long long tick, int c, const char* what, double value = 0) {
  if (t->failures++ < 20) {
    std::fprintf(stderr, "reach_soak: tick %lld character %d: %s (%g)\n", tick, c, what, value);
  }
}

bool FinitePose(const Pose& pose) {
  for (const std::vector<Transform>* list : {&pose.local, &pose.model}) {
    for (const Transform& t : *list) {
      if (!IsFinite(t.translation) || !IsFinite(t.rotation) ||
          std::abs(t.rotation.norm() - 1) > 1e-6) {
        return false;
      }
    }
  }
  return true;
}

double AngleBetween(const Quaterniond& a, const Quaterniond& b) {
  const Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

Vector3d RandomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Vector3d d(n(rng), n(rng), n(rng));
  return d.norm() > 1e-9 ? Vector3d(d.normalized()) : Vector3d::UnitZ();
}

Quaterniond RandomOrientation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.norm() > 1e-9 ? q.normalized() : Quaterniond::Identity();
}

// The obstacles in front of a character at `p`: a table, a wall on its right, a ball.
void AddObstacles(CollisionWorld* cw, const Transform& p, int c) {
  const std::string tag = std::to_string(c);
  Eigen::Isometry3d table = p.ToIsometry() * Eigen::Translation3d(0, 0.72, 0.55);
  Eigen::Isometry3d wall = p.ToIsometry() * Eigen::Translation3d(-0.8, 1.2, 0.2);
  if (!cw->AddBox("table" + tag, table, Vector3d(0.5, 0.03, 0.25)).ok() ||
      !cw->AddBox("wall" + tag, wall, Vector3d(0.05, 1.2, 0.8)).ok() ||
      !cw->AddSphere("ball" + tag, p * Vector3d(0.35, 1.3, 0.45), 0.1).ok()) {
    std::fprintf(stderr, "reach_soak: an obstacle was refused\n");
    std::exit(1);
  }
}

// A new target of a random kind for one hand of character `c`.
void Retarget(World& world, Soaked& s, Hand hand, double arm_length, std::mt19937_64& rng,
              Tally* t, long long tick, int c) {
  std::uniform_real_distribution<double> u(0, 1);
  const double r = u(rng);
  const TargetKind kind = r < 0.55   ? TargetKind::kReachable
                          : r < 0.70 ? TargetKind::kFar
                          : r < 0.85 ? TargetKind::kBlocked
                          : r < 0.92 ? TargetKind::kInvalid
                                     : TargetKind::kClear;
  ++t->retargets[static_cast<size_t>(kind)];
  const int h = static_cast<int>(hand);
  if (kind == TargetKind::kClear) {
    if (ClearReachTarget(world, s.entity, hand) != TargetStatus::kOk) Fail(t, tick, c, "clear refused");
    s.kind[static_cast<size_t>(h)] = kind;
    return;
  }
  HandTarget target;
  target.has_orientation = u(rng) < 0.5;
  target.orientation_ws = RandomOrientation(rng);
  target.animate = u(rng) < 0.85;
  target.duration = u(rng) < 0.5 ? 0.0 : 0.2 + 1.3 * u(rng);
  const Vector3d shoulder = s.shoulder_ws[static_cast<size_t>(h)];
  const Vector3d forward = s.placement.rotation * Vector3d::UnitZ();
  switch (kind) {
    case TargetKind::kReachable: {
      // In front of the shoulder, within 30..95% of the arm's reach.
      Vector3d d = RandomDirection(rng);
      if (d.dot(forward) < 0) d -= 1.5 * d.dot(forward) * forward;
      target.position_ws = shoulder + d.normalized() * arm_length * (0.3 + 0.65 * u(rng));
      break;
    }
    case TargetKind::kFar:
      target.position_ws = shoulder + RandomDirection(rng) * (arm_length + 0.6 + u(rng));
      break;
    case TargetKind::kBlocked:
      // Inside the table top, inside the wall, or in the ball.
      switch (static_cast<int>(3 * u(rng))) {
        case 0: target.position_ws = s.placement * Vector3d(0.4 * (u(rng) - 0.5), 0.72, 0.4 + 0.2 * u(rng)); break;
        case 1: target.position_ws = s.placement * Vector3d(-0.8, 1.0 + 0.4 * u(rng), 0.3 * u(rng)); break;
        default: target.position_ws = s.placement * Vector3d(0.35, 1.3, 0.45); break;
      }
      break;
    default: {  // invalid: NaN, Inf or a non-unit quaternion
      const int which = static_cast<int>(3 * u(rng));
      target.position_ws = shoulder;
      if (which == 0) target.position_ws.x() = std::numeric_limits<double>::quiet_NaN();
      if (which == 1) target.duration = std::numeric_limits<double>::infinity();
      if (which == 2) {
        target.has_orientation = true;
        target.orientation_ws = Quaterniond(2, 0, 0, 0);
      }
      const HandGoal before = *GetHandGoal(world, s.entity, hand);
      if (SetReachTarget(world, s.entity, hand, target) != TargetStatus::kInvalidTarget) {
        Fail(t, tick, c, "invalid target accepted", which);
      }
      const HandGoal after = *GetHandGoal(world, s.entity, hand);
      if (after.active != before.active || after.target.position_ws != before.target.position_ws) {
        Fail(t, tick, c, "a refused target changed the hand");
      }
      return;  // the previous target stays, and so does its kind
    }
  }
  if (SetReachTarget(world, s.entity, hand, target) != TargetStatus::kOk) {
    Fail(t, tick, c, "valid target refused");
  }
  s.kind[static_cast<size_t>(h)] = kind;
}

void Check(const World& world, const Soaked& s, double arm_length, Tally* t, long long tick, int c) {
  const Pose* pose = GetPose(world, s.entity);
  const ReachOutcome* o = GetOutcome(world, s.entity);
  if (pose == nullptr || o == nullptr) {
    Fail(t, tick, c, "stale entity");
    return;
  }
  if (!FinitePose(*pose)) Fail(t, tick, c, "pose not finite or rotation not unit");
  ++t->overall[static_cast<size_t>(o->status)];
  ++t->stages[ToString(o->stage)];
  t->body_collides += o->body_collides;
  t->corrections += o->corrections;
  t->collision_queries += o->collision_queries;
  if (!std::isfinite(o->weight) || !(o->weight_used >= 0 && o->weight_used <= 1)) {
    Fail(t, tick, c, "weight not finite or out of [0, 1]", o->weight_used);
  }
  for (int l = 0; l < 2; ++l) ++t->legs[static_cast<size_t>(o->legs[static_cast<size_t>(l)].status)];

  bool all_ok = o->legs[0].ok() && o->legs[1].ok();
  for (int h = 0; h < 2; ++h) {
    const LimbOutcome& a = o->arms[static_cast<size_t>(h)];
    const HandGoal hand = *GetHandGoal(world, s.entity, static_cast<Hand>(h));
    if (a.active != hand.active) Fail(t, tick, c, "outcome and hand disagree on active");
    if (!a.active) continue;
    all_ok = all_ok && a.ok();
    ++t->arm[static_cast<size_t>(s.kind[static_cast<size_t>(h)])][static_cast<size_t>(a.status)];
    if (!std::isfinite(a.swivel) || !std::isfinite(a.margin)) Fail(t, tick, c, "arm swivel or margin not finite");
    const std::optional<LimbEnd> end = GetHandWorld(world, s.entity, static_cast<Hand>(h));
    if (!end) {
      Fail(t, tick, c, "no hand");
      continue;
    }
    const Vector3d goal_ws = hand.position_ws;
    if (a.ok()) {
      const double err = (end->effector - goal_ws).norm();
      if (!(err <= 1e-6)) Fail(t, tick, c, "reached but the palm is off the goal by (m)", err);
      if (hand.target.has_orientation) {
        // The orientation may give way (soft orientation): by what the outcome says.
        const double angle = AngleBetween(end->orientation, hand.orientation_ws);
        if (!(std::abs(angle - a.orientation_error) <= 1e-6))
          Fail(t, tick, c, "reached, the hand turned off the goal by other than its orientation error (rad)",
               angle - a.orientation_error);
      }
    }
    if (a.status == LimbStatus::kUnreachableFar) {
      // The shoulder moves with the behavior, but never by the arm's length.
      const double d = (goal_ws - s.shoulder_ws[static_cast<size_t>(h)]).norm();
      if (!(d > 0.5 * arm_length)) Fail(t, tick, c, "unreachable_far for a goal this close (m)", d);
    }
  }
  // Reached overall exactly when the body is free and every active limb reached.
  const bool expected = all_ok && !o->body_collides;
  if ((o->status == LimbStatus::kReached) != expected ||
      (o->status == LimbStatus::kReached) != (o->stage == ReachStage::kNone)) {
    Fail(t, tick, c, "overall status disagrees with the limbs", static_cast<double>(o->stage));
  }
}

void PrintTable(const char* title, const std::array<long long, kStatusCount>& counts) {
  std::printf("%s", title);
  for (int s = 0; s < kStatusCount; ++s) {
    if (counts[static_cast<size_t>(s)] == 0) continue;
    std::printf(" %s %lld", ToString(static_cast<LimbStatus>(s)), counts[static_cast<size_t>(s)]);
  }
  std::printf("\n");
}

int Run(const Options& opt) {
  World world;
  CollisionWorld collision;
  std::unique_ptr<ThreadPool> pool;
  if (opt.threads > 1) pool = std::make_unique<ThreadPool>(opt.threads);

  std::shared_ptr<const Character> character = MakeDefaultCharacter();
  CharacterSetup setup;
  setup.character = character;
  setup.initial_pose = MakeDefaultInitialPose(*character);
  setup.behaviors = MakeDefaultBehaviors();
  setup.parts = DefaultBodyParts(character->skeleton());
  const Limb& arm = character->limb(LimbKind::kRightArm).limb;
  const double arm_length = arm.upper + arm.lower + arm.end_offset.norm();

  std::vector<Soaked> soaked;
  for (int c = 0; c < opt.characters; ++c) {
    Soaked s;
    s.placement.translation = Vector3d(3.0 * (c % 5), 0, 3.0 * (c / 5));
    s.placement.rotation = Quaterniond(Eigen::AngleAxisd(0.3 * c, Vector3d::UnitY()));
    setup.model_to_world = s.placement;
    if (opt.collision) AddObstacles(&collision, s.placement, c);
    s.entity = AddCharacter(world, setup, opt.collision ? &collision : nullptr);
    const ReachAnchors anchors = *GetReachAnchors(world, s.entity);
    for (const Hand h : kHands) s.shoulder_ws[static_cast<size_t>(h)] = anchors.shoulder_ws[h].translation;
    soaked.push_back(s);
  }

  TickOptions tick_options;
  tick_options.dt = opt.dt;
  tick_options.collision = opt.collision ? &collision : nullptr;
  tick_options.pool = pool.get();
  std::mt19937_64 rng(opt.seed);
  std::uniform_int_distribution<int> every(0, opt.retarget_ticks - 1);
  std::uniform_real_distribution<double> u(0, 1);
  Tally tally;

  const double rss_start = RssMiB();
  double rss_warm = rss_start, rss_max = rss_start;
  const long long warm_tick = std::min<long long>(opt.ticks / 10, 10000);
  std::printf("reach_soak: %d characters, %lld ticks of %.4g s, seed %llu, retarget every %d ticks "
              "on average, %s, %d thread(s)\n",
              opt.characters, opt.ticks, opt.dt, static_cast<unsigned long long>(opt.seed),
              opt.retarget_ticks, opt.collision ? "collision world" : "no collision", opt.threads);
  std::printf("rss start %.2f MiB (after setup)\n", rss_start);
  const auto t0 = std::chrono::steady_clock::now();
  for (long long tick = 0; tick < opt.ticks; ++tick) {
    for (int c = 0; c < opt.characters; ++c) {
      if (every(rng) != 0) continue;
      const Hand hand = u(rng) < 0.6 ? Hand::kRight : Hand::kLeft;
      Retarget(world, soaked[static_cast<size_t>(c)], hand, arm_length, rng, &tally, tick, c);
      if (u(rng) < 0.3) {
        const Hand other = hand == Hand::kRight ? Hand::kLeft : Hand::kRight;
        Retarget(world, soaked[static_cast<size_t>(c)], other, arm_length, rng, &tally, tick, c);
      }
    }
    Tick(world, tick_options);
    for (int c = 0; c < opt.characters; ++c) {
      Check(world, soaked[static_cast<size_t>(c)], arm_length, &tally, tick, c);
    }
    if (tick + 1 == warm_tick) rss_warm = RssMiB();
    if ((tick + 1) % opt.report_ticks == 0 || tick + 1 == opt.ticks) {
      const double rss = RssMiB();
      rss_max = std::max(rss_max, rss);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("tick %lld: rss %.2f MiB, %.1f s, %.3g ticks/s, %lld failures\n", tick + 1, rss, s,
                  static_cast<double>(tick + 1) / s, tally.failures);
      std::fflush(stdout);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rss_end = RssMiB();

  std::printf("\nrss: start %.2f MiB, after %lld ticks %.2f MiB, end %.2f MiB, max %.2f MiB; "
              "growth after warm-up %.3f MiB\n",
              rss_start, warm_tick, rss_warm, rss_end, std::max(rss_max, rss_end), rss_end - rss_warm);
  std::printf("time: %.1f s, %.0f ticks/s, %.1f us per character tick\n", seconds,
              static_cast<double>(opt.ticks) / seconds,
              1e6 * seconds / (static_cast<double>(opt.ticks) * opt.characters));
  std::printf("retargets:");
  for (size_t k = 0; k < tally.retargets.size(); ++k) {
    std::printf(" %s %lld", ToString(static_cast<TargetKind>(k)), tally.retargets[k]);
  }
  std::printf("\n");
  PrintTable("overall (character ticks):", tally.overall);
  std::printf("stages:");
  for (const auto& [stage, n] : tally.stages) std::printf(" %s %lld", stage.c_str(), n);
  std::printf("\n");
  PrintTable("legs (leg ticks):", tally.legs);
  for (size_t k = 0; k < tally.arm.size(); ++k) {
    if (k == static_cast<size_t>(TargetKind::kInvalid) || k == static_cast<size_t>(TargetKind::kClear)) continue;
    const std::string title = std::string("arms, ") + ToString(static_cast<TargetKind>(k)) + " targets (arm ticks):";
    PrintTable(title.c_str(), tally.arm[k]);
  }
  std::printf("body collides at u = 0: %lld ticks; u corrections %lld; collision queries %lld\n",
              tally.body_collides, tally.corrections, tally.collision_queries);
  std::printf("check failures: %lld (NaN poses, inconsistent statuses, palms off reached goals)\n",
              tally.failures);
  return tally.failures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace reach

int main(int argc, char** argv) {
  reach::Options options;
  if (!reach::ParseOptions(argc, argv, &options)) return 2;
  return reach::Run(options);
}
