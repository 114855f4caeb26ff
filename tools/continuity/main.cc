// reach_continuity: how smooth the motion is. The metric is the largest
// change of any joint angle from one tick to the next (the rotation angle of
// q_prev^-1 q_now of every joint's local rotation, degrees), measured
//   - during the default reach motions: a sequence of animated reaches of the
//     built-in character at a table and a shelf, and the resources/ scenes
//     (figure10, figure11, default) when reach::scene is built;
//   - during sweeps of targets through the workspace, moved a little every
//     tick (the hand follows each tick's target directly).
// Every swivel (elbow or knee) jump above --threshold degrees is explained:
// the engine's goal is solved again at the previous swivel, which says why
// that swivel could not be kept: a joint limit (which joint, by how much), a
// collision (which part against what), or neither (the search moved on).
//
// Each case runs three times:
//   off   the paper's method: the search starts from the behavior's preferred
//         swivel every tick (the hands' and legs' previous swivels are
//         cleared before each tick);
//   keep  the engine's continuity without its rate limit: a previous swivel
//         that is still valid is kept, but the preferred one is taken at
//         once whenever it is valid (ReachSettings::swivel_rate = 1e9 rad/s);
//         when the previous one fails the search starts from it;
//   on    the engine's default: as keep, drifting toward the preferred swivel
//         at ReachSettings::swivel_rate (180 deg/s).
// Exit status 1 when a pose is not finite, 2 for bad options.
//
//   reach_continuity [--threshold DEG] [--dt S] [--list N] [--only NAME]
//                    [--max-ticks N]
//
// Defaults: --threshold 5, --dt 1/60, --list 8 jumps per case, every case
// to its end (--max-ticks cuts each case short: a smoke test).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/character.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/default_character.h"
#include "reach/engine/reach.h"
#include "reach/engine/world.h"
#include "reach/ik/math.h"
#include "reach/ik/solve.h"
#ifdef REACH_CONTINUITY_SCENES  // set by CMake when reach::scene is built
#include "reach/scene/load_error.h"
#include "reach/scene/resources.h"
#include "reach/scene/scene.h"
#endif

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

struct Options {
  double threshold_deg = 5;
  double dt = 1.0 / 60.0;
  int list = 8;
  std::string only;
  int max_ticks = 0;  // > 0: each case stops after this many ticks
};

enum class Mode { kOff, kKeep, kOn };
const char* ToString(Mode m) { return m == Mode::kOff ? "off" : m == Mode::kKeep ? "keep" : "on"; }

// A case's tick loop goes on while this holds.
bool More(const Options& o, int tick) { return o.max_ticks <= 0 || tick < o.max_ticks; }

double AngleBetween(const Quaterniond& a, const Quaterniond& b) {
  const Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

// One swivel jump and its explanation.
struct Jump {
  int tick = 0;
  std::string limb;
  double from = 0, to = 0;  // rad
  std::string why;
};

struct Result {
  double max_joint = 0;  // rad, the metric
  std::string max_joint_name;
  int max_joint_tick = -1;
  double max_swivel = 0;  // rad
  int jumps = 0;          // swivel changes above the threshold
  int by_limit = 0, by_collision = 0, by_other = 0;
  std::vector<Jump> listed;
  int ticks = 0, reached_ticks = 0, active_ticks = 0;
  std::array<int, static_cast<size_t>(LimbStatus::kInvalidInput) + 1> arm_status{};  // active arms
  int non_finite = 0;  // ticks with a non-finite joint rotation
  bool failed = false;  // the case could not run (a scene did not load)
};

// Why `limb` could not keep swivel `prev` for `goal` (base frame): solve
// there, and test collisions like the engine's predicate does.
std::string WhyNotKept(const Character& ch, const LimbAdapter& limb, const LimbGoal& goal,
                       double prev, const Pose& pose, const Transform& model_to_world,
                       const CollisionWorld* collision, CharacterBodyId body, bool self,
                       int* kind) {
  const LimbSolution s = Solve(limb.limb, goal, prev);
  char text[256];
  if (s.status == LimbStatus::kJointLimit) {
    std::snprintf(text, sizeof text, "joint limit: %s by %.1f deg at the old swivel",
                  ToString(s.joint), ToDeg(s.margin));
    *kind = 0;
    return text;
  }
  if (s.status != LimbStatus::kReached) {
    std::snprintf(text, sizeof text, "%s at the old swivel", ToString(s.status));
    *kind = 2;
    return text;
  }
  if (collision != nullptr && body.valid()) {
    std::vector<Transform> chain(limb.chain.size());
    LimbChainModel(ch, limb, s.config, pose, chain);
    std::vector<BonePlacement> placements(chain.size());
    const Eigen::Isometry3d to_world = model_to_world.ToIsometry();
    for (size_t k = 0; k < chain.size(); ++k) {
      placements[k].bone = limb.chain[k];
      placements[k].bone_ws = to_world * chain[k].ToIsometry();
    }
    std::array<Contact, 1> contact;
    QueryOptions q;
    q.self = self;
    q.first_contact_only = true;
    const CollisionReport r = collision->QueryParts(body, placements, contact, q);
    if (r.status == CollisionStatus::kOk && r.collides) {
      std::snprintf(text, sizeof text, "collision: %.*s against %.*s at the old swivel",
                    static_cast<int>(contact[0].part.size()), contact[0].part.data(),
                    static_cast<int>(contact[0].other.size()), contact[0].other.data());
      *kind = 1;
      return text;
    }
  }
  *kind = 2;
  return "the old swivel was still valid (the search started elsewhere, or the drift)";
}

// Follows one character through a run, tick by tick.
class Tracker {
 public:
  Tracker(const Options& o, Result* r) : opt_(o), r_(r) {}

  void Observe(const World& world, Entity e, const CollisionWorld* collision, int tick) {
    const CharacterComponent* cc = world.Get<CharacterComponent>(e);
    const ReachOutcome& o = *GetOutcome(world, e);
    const ReachSettings& settings = *GetReachSettings(world, e);
    const ReachAnchors anchors = *GetReachAnchors(world, e);
    const CharacterBodyId body = GetCollisionBody(world, e);
    const Transform world_to_model = cc->model_to_world.Inverse();
    const Character& ch = *cc->character;
    ++r_->ticks;
    for (const Transform& t : cc->pose.local) {
      if (!IsFinite(t.rotation) || !IsFinite(t.translation)) {
        ++r_->non_finite;
        break;
      }
    }
    if (!prev_.empty()) {
      for (size_t j = 0; j < prev_.size(); ++j) {
        const double a = AngleBetween(prev_[j], cc->pose.local[j].rotation);
        if (a > r_->max_joint) {
          r_->max_joint = a;
          r_->max_joint_name = ch.skeleton().name(static_cast<int>(j));
          r_->max_joint_tick = tick;
        }
      }
    }
    prev_.resize(cc->pose.local.size());
    for (size_t j = 0; j < prev_.size(); ++j) prev_[j] = cc->pose.local[j].rotation;

    for (int h = 0; h < 2; ++h) {
      const LimbOutcome& a = o.arms[static_cast<size_t>(h)];
      if (!a.active) {
        has_arm_[h] = false;
        continue;
      }
      ++r_->active_ticks;
      ++r_->arm_status[static_cast<size_t>(a.status)];
      if (!a.ok()) continue;  // the arm holds its last pose
      ++r_->reached_ticks;
      if (has_arm_[h]) {
        const HandGoal hand = *GetHandGoal(world, e, static_cast<Hand>(h));
        const LimbAdapter& arm = ch.limb(ArmOf(static_cast<Hand>(h)));
        const LimbGoal goal = LimbGoalInFrame(
            LimbBaseFrame(arm, cc->pose), world_to_model * hand.position_ws,
            (world_to_model.rotation * hand.orientation_ws).normalized(),
            hand.target.has_orientation, true);
        Consider(h == 0 ? "right elbow" : "left elbow", arm_swivel_[h], a.swivel, tick, [&](int* kind) {
          return WhyNotKept(ch, arm, goal, arm_swivel_[h], cc->pose, cc->model_to_world, collision,
                            body, settings.self_collision, kind);
        });
      }
      arm_swivel_[h] = a.swivel;
      has_arm_[h] = true;
    }
    for (int l = 0; l < 2; ++l) {
      const LimbOutcome& leg = o.legs[static_cast<size_t>(l)];
      if (!leg.ok()) continue;
      if (has_leg_[l]) {
        const LimbAdapter& limb = ch.limb(l == 0 ? LimbKind::kRightLeg : LimbKind::kLeftLeg);
        const LimbEnd& foot = anchors.feet_ws[static_cast<size_t>(l)];
        const LimbGoal goal = LimbGoalInFrame(
            LimbBaseFrame(limb, cc->pose), world_to_model * foot.end,
            (world_to_model.rotation * foot.orientation).normalized(), true, false);
        Consider(l == 0 ? "right knee" : "left knee", leg_swivel_[l], leg.swivel, tick, [&](int* kind) {
          return WhyNotKept(ch, limb, goal, leg_swivel_[l], cc->pose, cc->model_to_world, nullptr,
                            body, false, kind);
        });
      }
      leg_swivel_[l] = leg.swivel;
      has_leg_[l] = true;
    }
  }

 private:
  void Consider(const char* limb, double from, double to, int tick,
                const std::function<std::string(int*)>& why) {
    const double d = std::abs(WrapAngle(to - from));
    r_->max_swivel = std::max(r_->max_swivel, d);
    if (d <= Deg(opt_.threshold_deg)) return;
    ++r_->jumps;
    int kind = 2;
    std::string reason = why(&kind);
    (kind == 0 ? r_->by_limit : kind == 1 ? r_->by_collision : r_->by_other)++;
    if (static_cast<int>(r_->listed.size()) < opt_.list) {
      r_->listed.push_back(Jump{tick, limb, from, to, reason});
    }
  }

  const Options& opt_;
  Result* r_;
  std::vector<Quaterniond> prev_;
  std::array<double, 2> arm_swivel_{}, leg_swivel_{};
  std::array<bool, 2> has_arm_{}, has_leg_{};
};

// Off: the paper's search from the preferred swivel every tick; keep: no
// rate limit on the return to the preferred swivel.
void Configure(World& world, Entity e, Mode mode) {
  ReachSettings settings = *GetReachSettings(world, e);
  if (mode == Mode::kOff) settings.continuity = false;
  if (mode == Mode::kKeep) settings.swivel_rate = 1e9;
  if (SetReachSettings(world, e, settings) != TargetStatus::kOk) std::abort();
}

// A target the tool made and the engine refused is a bug in the tool.
void SetTarget(World& world, Entity e, Hand hand, const HandTarget& target) {
  if (SetReachTarget(world, e, hand, target) != TargetStatus::kOk) {
    std::fprintf(stderr, "reach_continuity: a target was refused\n");
    std::exit(1);
  }
}

// --- The cases -------------------------------------------------------------

struct Stage {
  World world;
  CollisionWorld collision;
  Entity entity;
  Vector3d shoulder_ws[2];
  double arm_length = 0;
};

// The built-in character at a table (in front, top at 0.75 m) and a shelf
// (on its right), as in the paper's figures.
std::unique_ptr<Stage> MakeStage() {
  auto s = std::make_unique<Stage>();
  std::shared_ptr<const Character> ch = MakeDefaultCharacter();
  CharacterSetup setup;
  setup.character = ch;
  setup.initial_pose = MakeDefaultInitialPose(*ch);
  setup.behaviors = MakeDefaultBehaviors();
  setup.parts = DefaultBodyParts(ch->skeleton());
  const bool added =
      s->collision.AddBox("table", Eigen::Isometry3d(Eigen::Translation3d(0, 0.72, 0.55)),
                          Vector3d(0.5, 0.03, 0.25)).ok() &&
      s->collision.AddBox("shelf-board", Eigen::Isometry3d(Eigen::Translation3d(-0.65, 1.25, 0.25)),
                          Vector3d(0.2, 0.015, 0.2)).ok() &&
      s->collision.AddBox("shelf-side", Eigen::Isometry3d(Eigen::Translation3d(-0.85, 1.2, 0.25)),
                          Vector3d(0.015, 0.5, 0.2)).ok();
  if (!added) std::abort();
  s->entity = AddCharacter(s->world, setup, &s->collision);
  const ReachAnchors anchors = *GetReachAnchors(s->world, s->entity);
  for (const Hand h : kHands) s->shoulder_ws[static_cast<size_t>(h)] = anchors.shoulder_ws[h].translation;
  const Limb& arm = ch->limb(LimbKind::kRightArm).limb;
  s->arm_length = arm.upper + arm.lower + arm.end_offset.norm();
  return s;
}

using Case = std::function<void(Mode, const Options&, Result*)>;

// Animated reaches one after the other, each held half a second.
void DefaultReaches(Mode mode, const Options& opt, Result* r) {
  std::unique_ptr<Stage> s = MakeStage();
  Configure(s->world, s->entity, mode);
  struct Task {
    Hand hand;
    Vector3d p;
  };
  const Task tasks[] = {
      {Hand::kRight, {-0.20, 1.10, 0.50}},  // over the table
      {Hand::kRight, {-0.62, 1.33, 0.25}},  // into the shelf, over its board
      {Hand::kRight, {-0.60, 1.15, 0.25}},  // under the board
      {Hand::kLeft, {0.26, 1.12, 0.49}},    // left hand to the table
      {Hand::kRight, {-0.14, 1.78, 0.50}},  // up and forward
      {Hand::kRight, {0.25, 1.05, 0.35}},   // across the body
      {Hand::kRight, {-0.30, 0.80, 0.40}},  // low, near the table's edge
      {Hand::kRight, {-0.28, 1.00, -0.20}},  // behind the back
      {Hand::kRight, {-0.08, 1.05, 0.30}},  // in front of the belly
  };
  TickOptions to;
  to.dt = opt.dt;
  to.collision = &s->collision;
  Tracker tracker(opt, r);
  int tick = 0;
  for (const Task& t : tasks) {
    if (!More(opt, tick)) break;
    HandTarget target;
    target.position_ws = t.p;
    target.has_orientation = false;
    SetTarget(s->world, s->entity, t.hand, target);
    int hold = -1;
    for (int k = 0; k < 600 && hold < static_cast<int>(0.5 / opt.dt) && More(opt, tick);
         ++k, ++tick) {
      Tick(s->world, to);
      tracker.Observe(s->world, s->entity, &s->collision, tick);
      if (!GetHandGoal(s->world, s->entity, t.hand)->moving) ++hold;
    }
  }
}

// A target moved along `path(u)`, u in [0, 1], over `ticks` ticks, set every
// tick without animation (the hand goes straight to it). The paths return
// Vector3d explicitly: an auto lambda would return an Eigen expression of a
// temporary that is gone by the time it is read.
void Sweep(Mode mode, const Options& opt, Result* r, Hand hand, int ticks,
           const std::function<Vector3d(const Stage&, double)>& path,
           std::optional<Quaterniond> orientation = std::nullopt) {
  std::unique_ptr<Stage> s = MakeStage();
  Configure(s->world, s->entity, mode);
  TickOptions to;
  to.dt = opt.dt;
  to.collision = &s->collision;
  Tracker tracker(opt, r);
  for (int tick = 0; tick <= ticks && More(opt, tick); ++tick) {
    HandTarget target;
    target.position_ws = path(*s, static_cast<double>(tick) / ticks);
    target.has_orientation = orientation.has_value();
    if (orientation) target.orientation_ws = *orientation;
    target.animate = false;
    SetTarget(s->world, s->entity, hand, target);
    Tick(s->world, to);
    tracker.Observe(s->world, s->entity, &s->collision, tick);
  }
}

// Around the right shoulder at chest height, from behind-right across the front.
void SweepCircle(Mode c, const Options& o, Result* r) {
  Sweep(c, o, r, Hand::kRight, 900, [](const Stage& s, double u) -> Vector3d {
    const double a = Deg(-70) + u * Deg(230);  // 0: to the right, 90 deg: forward
    return s.shoulder_ws[0] + Vector3d(-std::cos(a), -0.15, std::sin(a)) * 0.45;
  });
}

// In front of the right shoulder, from below the hip to overhead.
void SweepVertical(Mode c, const Options& o, Result* r) {
  Sweep(c, o, r, Hand::kRight, 900, [](const Stage& s, double u) -> Vector3d {
    const double a = Deg(-80) + u * Deg(170);
    return s.shoulder_ws[0] + Vector3d(-0.1, std::sin(a) * 0.5, std::cos(a) * 0.5);
  });
}

// Across the front of the body close to the torso, right to left, at the
// height of the belly: self-collision decides the elbow.
void SweepAcross(Mode c, const Options& o, Result* r) {
  Sweep(c, o, r, Hand::kRight, 900, [](const Stage& s, double u) -> Vector3d {
    return Vector3d(-0.55 + 0.85 * u, s.shoulder_ws[0].y() - 0.40, 0.28);
  });
}

// From above the table down through it to below: the obstacle decides.
void SweepThroughTable(Mode c, const Options& o, Result* r) {
  Sweep(c, o, r, Hand::kRight, 600, [](const Stage& s, double u) -> Vector3d {
    (void)s;
    return Vector3d(-0.15, 1.05 - 0.45 * u, 0.45);
  });
}

// A raster over the workspace in front (rows 8 cm apart, back and forth),
// with the palm facing down.
void SweepRaster(Mode c, const Options& o, Result* r) {
  static constexpr int kRows = 9;
  Sweep(
      c, o, r, Hand::kRight, 2700,
      [](const Stage& s, double u) -> Vector3d {
        const double row_u = u * kRows;
        const int row = std::min(static_cast<int>(row_u), kRows - 1);
        double f = row_u - row;
        if (row % 2 == 1) f = 1 - f;
        const Vector3d sh = s.shoulder_ws[0];
        return Vector3d(sh.x() - 0.45 + 0.7 * f, sh.y() + 0.35 - 0.08 * row, sh.z() + 0.42);
      },
      Quaterniond(Eigen::AngleAxisd(Deg(90), Vector3d::UnitX())));
}

#ifdef REACH_CONTINUITY_SCENES
// A resources/ scene, played with its own tasks.
Case SceneCase(const std::string& file) {
  return [file](Mode mode, const Options& opt, Result* r) {
    std::shared_ptr<const Scene> scene;
    try {
      scene = std::make_shared<const Scene>(LoadScene(file));
    } catch (const LoadError& e) {
      std::fprintf(stderr, "reach_continuity: %s\n", e.what());
      r->failed = true;
      return;
    }
    SceneRun run(scene);
    Configure(run.world(), run.entity(0), mode);
    Tracker tracker(opt, r);
    for (int tick = 0; !run.done() && tick < 100000 && More(opt, tick); ++tick) {
      run.Step(opt.dt);
      tracker.Observe(run.world(), run.entity(0), &run.collision(), tick);
    }
  };
}
#endif

void Print(const char* name, Mode mode, const Result& r) {
  std::printf("%-18s %-4s %8.2f  %-16s %5d  %7.2f  %5d  %5d %5d %5d   %d/%d", name,
              ToString(mode), ToDeg(r.max_joint), r.max_joint_name.c_str(),
              r.max_joint_tick, ToDeg(r.max_swivel), r.jumps, r.by_limit, r.by_collision,
              r.by_other, r.reached_ticks, r.active_ticks);
  // The arm failures, by status.
  for (size_t i = 0; i < r.arm_status.size(); ++i) {
    const LimbStatus st = static_cast<LimbStatus>(i);
    if (st != LimbStatus::kReached && r.arm_status[i] > 0) std::printf(" %s %d", ToString(st), r.arm_status[i]);
  }
  std::printf("\n");
}

bool ParseOptions(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (i + 1 >= argc) return false;
    if (a == "--threshold") o->threshold_deg = std::atof(argv[++i]);
    else if (a == "--dt") o->dt = std::atof(argv[++i]);
    else if (a == "--list") o->list = std::atoi(argv[++i]);
    else if (a == "--only") o->only = argv[++i];
    else if (a == "--max-ticks") o->max_ticks = std::atoi(argv[++i]);
    else return false;
  }
  return o->threshold_deg > 0 && o->dt > 0 && o->list >= 0 && o->max_ticks >= 0;
}

int Main(int argc, char** argv) {
  Options opt;
  if (!ParseOptions(argc, argv, &opt)) {
    std::fprintf(stderr, "usage: reach_continuity [--threshold DEG] [--dt S] [--list N] [--only NAME] "
                         "[--max-ticks N]\n");
    return 2;
  }
  std::vector<std::pair<std::string, Case>> cases = {
      {"reaches", DefaultReaches},     {"sweep-circle", SweepCircle},
      {"sweep-vertical", SweepVertical}, {"sweep-across", SweepAcross},
      {"sweep-table", SweepThroughTable}, {"sweep-raster", SweepRaster},
  };
#ifdef REACH_CONTINUITY_SCENES
  for (const char* f : {"figure10.xml", "figure11.xml", "default.xml"}) {
    cases.emplace_back(std::string("scene-") + f, SceneCase(ResourcesDir() + "/scenes/" + f));
  }
#endif
  std::printf("continuity: the largest joint-angle change per tick (deg), dt %.4g s; swivel jumps "
              "above %.3g deg\n\n", opt.dt, opt.threshold_deg);
  std::printf("%-18s %-4s %8s  %-16s %5s  %7s  %5s  %5s %5s %5s   %s\n", "case", "mode", "max",
              "joint", "tick", "swivel", "jumps", "limit", "coll", "other",
              "reached/active arm ticks, failures");
  std::vector<std::string> details;
  int non_finite = 0, failed_cases = 0;
  for (const auto& [name, run] : cases) {
    if (!opt.only.empty() && name.find(opt.only) == std::string::npos) continue;
    for (Mode mode : {Mode::kOff, Mode::kKeep, Mode::kOn}) {
      Result r;
      run(mode, opt, &r);
      Print(name.c_str(), mode, r);
      non_finite += r.non_finite;
      failed_cases += r.failed ? 1 : 0;
      for (const Jump& j : r.listed) {
        char line[512];
        std::snprintf(line, sizeof line, "  %-16s %-4s tick %5d %-11s %7.1f -> %7.1f deg: %s",
                      name.c_str(), ToString(mode), j.tick, j.limb.c_str(),
                      ToDeg(j.from), ToDeg(j.to), j.why.c_str());
        details.push_back(line);
      }
    }
  }
  std::printf("\nswivel jumps (first %d per case) and why the old swivel could not be kept:\n", opt.list);
  for (const std::string& d : details) std::printf("%s\n", d.c_str());
  if (non_finite > 0 || failed_cases > 0) {
    std::printf("\nFAILED: %d ticks with a non-finite joint transform, %d cases did not run\n",
                non_finite, failed_cases);
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace reach

int main(int argc, char** argv) { return reach::Main(argc, argv); }
