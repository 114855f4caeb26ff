#include "cases.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>

#include "reach/engine/character.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/default_character.h"
#include "reach/ik/math.h"
#ifdef REACH_CONTINUITY_SCENES  // set by CMake when reach::scene is built
#include "reach/scene/load_error.h"
#include "reach/scene/resources.h"
#include "reach/scene/scene.h"
#endif

namespace reach::continuity {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

bool More(const Options& o, int tick) { return o.max_ticks <= 0 || tick < o.max_ticks; }

void Configure(World& world, Entity e, const Options& opt) {
  ReachSettings settings = *GetReachSettings(world, e);
  settings.continuity = !opt.paper;
  if (SetReachSettings(world, e, settings) != TargetStatus::kOk) std::abort();
}

// A target the tool made and the engine refused is a bug in the tool.
void SetTarget(World& world, Entity e, Hand hand, const HandTarget& target) {
  if (SetReachTarget(world, e, hand, target) != TargetStatus::kOk) {
    std::fprintf(stderr, "reach_continuity: a target was refused\n");
    std::exit(1);
  }
}

// The built-in character at a table (in front, top at 0.75 m) and a shelf
// (on its right), as in the paper's figures.
struct Stage {
  World world;
  CollisionWorld collision;
  Entity entity;
};
std::unique_ptr<Stage> MakeStage() {
  auto s = std::make_unique<Stage>();
  const bool added =
      s->collision.AddBox("table", Eigen::Isometry3d(Eigen::Translation3d(0, 0.72, 0.55)),
                          Vector3d(0.5, 0.03, 0.25)).ok() &&
      s->collision.AddBox("shelf-board", Eigen::Isometry3d(Eigen::Translation3d(-0.65, 1.25, 0.25)),
                          Vector3d(0.2, 0.015, 0.2)).ok() &&
      s->collision.AddBox("shelf-side", Eigen::Isometry3d(Eigen::Translation3d(-0.85, 1.2, 0.25)),
                          Vector3d(0.015, 0.5, 0.2)).ok();
  if (!added) std::abort();
  s->entity = AddCharacter(s->world, MakeDefaultCharacterSetup(), &s->collision);
  return s;
}

// Animated reaches one after the other, each held half a second.
void BuiltinReaches(const Options& opt, Result* r) {
  std::unique_ptr<Stage> s = MakeStage();
  Configure(s->world, s->entity, opt);
  const std::pair<Hand, Vector3d> tasks[] = {
      {Hand::kRight, {-0.20, 1.10, 0.50}},  {Hand::kRight, {-0.62, 1.33, 0.25}},
      {Hand::kRight, {-0.60, 1.15, 0.25}},  {Hand::kLeft, {0.26, 1.12, 0.49}},
      {Hand::kRight, {-0.14, 1.78, 0.50}},  {Hand::kRight, {0.25, 1.05, 0.35}},
      {Hand::kRight, {-0.30, 0.80, 0.40}},  {Hand::kRight, {-0.28, 1.00, -0.20}},
      {Hand::kRight, {-0.08, 1.05, 0.30}},
  };
  TickOptions to;
  to.dt = opt.dt;
  to.collision = &s->collision;
  Observer observer(r, opt.dt);
  observer.Trace(opt.trace_from, opt.trace_to);
  int tick = 0;
  for (const auto& [hand, p] : tasks) {
    HandTarget target;
    target.position_ws = p;
    target.has_orientation = false;
    SetTarget(s->world, s->entity, hand, target);
    ++r->tasks;
    bool reached = false;
    int hold = -1;
    for (int k = 0; k < 600 && hold < static_cast<int>(0.5 / opt.dt) && More(opt, tick); ++k, ++tick) {
      Tick(s->world, to);
      observer.Observe(s->world, s->entity);
      const LimbOutcome& a = GetOutcome(s->world, s->entity)->arms[hand];
      reached = reached || (a.ok() && a.arrived);
      if (!GetHandGoal(s->world, s->entity, hand)->moving) ++hold;
    }
    r->tasks_reached += reached ? 1 : 0;
  }
}

// Still 0.35 m out for 1 s (the hand intercepts it), then across the front
// at 1 m/s, set off at 10 m/s^2 as an object would be, within the arm's
// reach; the case ends with it.
Vector3d Line(const Vector3d& c, double t) {
  constexpr double kSpeed = 1, kAcc = 10, kRamp = kSpeed / kAcc;
  const double s = std::clamp(t - 1.0, 0.0, 0.7);
  const double x = s < kRamp ? 0.5 * kAcc * s * s : 0.5 * kAcc * kRamp * kRamp + kSpeed * (s - kRamp);
  return c + Vector3d(0.35 - x, 0, 0);
}
Vector3d Circle(const Vector3d& c, double t) {  // 0.5 m across, once a second
  const double a = 2 * kPi * t;
  return c + 0.25 * Vector3d(std::cos(a), std::sin(a), 0);
}

// A target moving on a path from t = 0, tracked (HandTarget::track) by the
// built-in character's right hand in front of its shoulder.
void Track(const Options& opt, Result* r, Vector3d (*path)(const Vector3d& center, double t)) {
  World world;
  const Entity e = AddCharacter(world, MakeDefaultCharacterSetup());
  Configure(world, e, opt);
  const Transform shoulder = GetReachAnchors(world, e)->shoulder_ws[Hand::kRight];
  const Vector3d center = shoulder * Vector3d(0.35, -0.1, 0.15);  // forward, down, right
  Observer observer(r, opt.dt, path == Line ? 1.4 : 1.0);
  observer.Trace(opt.trace_from, opt.trace_to);
  observer.CountLag(true);
  TickOptions to;
  to.dt = opt.dt;
  const double seconds = path == Line ? 1.7 : 4.0;
  for (int tick = 0; tick < static_cast<int>(seconds / opt.dt) && More(opt, tick); ++tick) {
    HandTarget target;
    target.position_ws = path(center, (tick + 1) * opt.dt);  // where it is when this tick ends
    target.has_orientation = false;
    target.track = true;
    SetTarget(world, e, Hand::kRight, target);
    Tick(world, to);
    observer.Observe(world, e);
  }
}

// --- The random sweep -------------------------------------------------------

// A random point a random arm configuration reaches, and its hand
// orientation: a goal the arm can take, seen from p_init's shoulder.
struct Waypoint {
  Vector3d p;
  Quaterniond q;
};
Waypoint RandomWaypoint(const World& world, Entity e, Hand hand, std::mt19937_64& rng) {
  const CharacterComponent* cc = world.Get<CharacterComponent>(e);
  const LimbAdapter& arm = cc->character->limb(ArmOf(hand));
  const LimbLimits& l = arm.limb.limits;
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Vector2d bs, es;
  do bs = Eigen::Vector2d(u(rng), u(rng)); while (bs.squaredNorm() > 1);
  do es = Eigen::Vector2d(u(rng), u(rng)); while (es.squaredNorm() > 1);
  auto mid = [&](const Range& r, double s) { return 0.5 * (r.min + r.max) + 0.5 * s * (r.max - r.min) * u(rng); };
  LimbConfig c;
  c << 0.8 * bs.x() * l.base_swing.rx, 0.8 * bs.y() * l.base_swing.ry, mid(l.base_twist, 0.6),
      std::uniform_real_distribution<double>(Deg(25), Deg(110))(rng), mid(l.mid_twist, 0.5),
      0.5 * es.x() * l.end_swing.rx, 0.5 * es.y() * l.end_swing.ry;
  const LimbPose fk = ForwardKinematics(arm.limb, c);
  const Transform shoulder = GetReachAnchors(world, e)->shoulder_ws[hand];
  return {shoulder * fk.effector, (shoulder.rotation * fk.end_rotation).normalized()};
}

// Boxes in the way: a few random ones in front of each shoulder.
void AddSweepObstacles(const World& world, Entity e, std::mt19937_64& rng, CollisionWorld* cw) {
  std::uniform_real_distribution<double> u(0, 1);
  const ReachAnchors anchors = *GetReachAnchors(world, e);
  for (const Hand h : kHands) {
    for (int k = 0; k < 2; ++k) {
      const Vector3d c = anchors.shoulder_ws[h] *
                         Vector3d(0.3 + 0.3 * u(rng), -0.4 + 0.6 * u(rng), -0.2 + 0.5 * u(rng));
      const Vector3d half(0.04 + 0.08 * u(rng), 0.04 + 0.08 * u(rng), 0.04 + 0.08 * u(rng));
      if (!cw->AddBox("sweep-box", Eigen::Isometry3d(Eigen::Translation3d(c)), half).ok()) std::abort();
    }
  }
}

// Legs between waypoints, each driven one of three ways: a direct target
// moved a little every tick along the path, an animated reach to its end,
// or a tracked target on the path.
void Sweep(World& world, Entity e, const std::function<void(double)>& tick_fn, const Options& opt,
           uint64_t seed, int ticks, Result* r) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Observer observer(r, opt.dt);
  observer.Trace(opt.trace_from, opt.trace_to);
  Hand hand = Hand::kRight;
  Waypoint from = RandomWaypoint(world, e, hand, rng);
  int tick = 0;
  while (tick < ticks && More(opt, tick)) {
    if (u(rng) < 0.3) {
      if (ClearReachTarget(world, e, hand) != TargetStatus::kOk) std::abort();
      hand = hand == Hand::kRight ? Hand::kLeft : Hand::kRight;
      from = RandomWaypoint(world, e, hand, rng);
      from.p = GetHandWorld(world, e, hand)->effector;
    }
    const Waypoint to = RandomWaypoint(world, e, hand, rng);
    const double kind = u(rng);
    // A path set target by target starts at the hand: a direct target set
    // away from it is a jump by definition (HandTarget::animate).
    if (kind >= 0.25) from.p = GetHandWorld(world, e, hand)->effector;
    const double speed = 0.2 + 0.5 * u(rng);  // m/s
    const double duration = std::max(0.3, (to.p - from.p).norm() / speed);
    const bool oriented = u(rng) < 0.5;
    const int leg_ticks = static_cast<int>(duration / opt.dt);
    HandTarget target;
    target.has_orientation = oriented;
    if (kind < 0.25) {  // an animated reach
      target.position_ws = to.p;
      target.orientation_ws = to.q;
      target.duration = duration;
      SetTarget(world, e, hand, target);
    }
    for (int k = 1; k <= leg_ticks + 20 && tick < ticks && More(opt, tick); ++k, ++tick) {
      if (kind >= 0.25) {
        const double s = std::min(1.0, static_cast<double>(k) / leg_ticks);
        const double b = s * s * (3 - 2 * s);  // eased along the leg
        target.position_ws = from.p + b * (to.p - from.p);
        target.orientation_ws = from.q.slerp(b, to.q);
        target.animate = false;
        target.track = kind >= 0.8;
        SetTarget(world, e, hand, target);
      }
      tick_fn(opt.dt);
      observer.Observe(world, e);
    }
    from = to;
  }
}

void SweepBuiltin(const Options& opt, Result* r) {
  std::unique_ptr<Stage> s = MakeStage();
  Configure(s->world, s->entity, opt);
  std::mt19937_64 rng(opt.seed * 7919);
  AddSweepObstacles(s->world, s->entity, rng, &s->collision);
  TickOptions to;
  to.dt = opt.dt;
  to.collision = &s->collision;
  Sweep(s->world, s->entity, [&](double) { Tick(s->world, to); }, opt, opt.seed, opt.sweep_ticks / 2, r);
}

#ifdef REACH_CONTINUITY_SCENES
std::shared_ptr<const Scene> Load(const std::string& file, Result* r) {
  try {
    return std::make_shared<const Scene>(LoadScene(file));
  } catch (const LoadError& e) {
    std::fprintf(stderr, "reach_continuity: %s\n", e.what());
    r->failed = true;
    return nullptr;
  }
}

// A shipped scene with its own tasks, one observer per character (their
// worst values are the case's). A task counts as reached when its hand
// arrived on its target before the hand's next task or the scene's end; a
// grasp when it took its body; a release is no target.
void SceneCase(const std::string& file, int character, const Options& opt, Result* r) {
  const std::shared_ptr<const Scene> scene = Load(file, r);
  if (!scene) return;
  SceneRun run(scene);
  const Entity e = run.entity(character);
  Configure(run.world(), e, opt);
  Observer observer(r, opt.dt);
  observer.Trace(opt.trace_from, opt.trace_to);
  struct Task {
    Hand hand;
    Vector3d target;
    double start;
    int index;  // in Scene::tasks
    bool grasp;
    bool reached = false;
  };
  std::vector<Task> tasks;
  for (size_t i = 0; i < scene->tasks.size(); ++i) {
    const SceneTask& t = scene->tasks[i];
    if (t.character != character || t.kind == TaskDesc::Kind::kRelease) continue;
    tasks.push_back({t.hand, t.target.position_ws, t.start, static_cast<int>(i), t.kind == TaskDesc::Kind::kGrasp});
  }
  for (int tick = 0; !run.done() && tick < 100000 && More(opt, tick); ++tick) {
    run.Step(opt.dt);
    observer.Observe(run.world(), e);
    const ReachOutcome& o = *GetOutcome(run.world(), e);
    for (const Hand h : kHands) {
      const HandGoal g = *GetHandGoal(run.world(), e, h);
      const LimbOutcome& a = o.arms[h];
      if (!a.ok() || !a.arrived) continue;
      for (Task& t : tasks) {
        if (!t.grasp && t.hand == h && (g.target.position_ws - t.target).norm() < 1e-9) t.reached = true;
      }
    }
  }
  for (Task& t : tasks) {
    for (const HandEvent& ev : run.events())
      if (t.grasp && ev.task == t.index && ev.status == GraspStatus::kOk) t.reached = true;
  }
  r->tasks += static_cast<int>(tasks.size());
  for (const Task& t : tasks) r->tasks_reached += t.reached ? 1 : 0;
}

void SweepBcn(const Options& opt, Result* r) {
  const std::shared_ptr<const Scene> loaded =
      Load(ResourcesDir() + "/scenes/default.xml", r);
  if (!loaded) return;
  auto scene = std::make_shared<Scene>(*loaded);
  // The rig in the room: the scene's own tasks and bodies left out.
  scene->tasks.clear();
  scene->bodies.clear();
  scene->physics.reset();
  scene->end_time = 1e9;
  SceneRun run(scene);
  const Entity e = run.entity(0);
  Configure(run.world(), e, opt);
  std::mt19937_64 rng(opt.seed * 104729);
  AddSweepObstacles(run.world(), e, rng, &run.collision());
  Sweep(run.world(), e, [&](double dt) { run.Step(dt); }, opt, opt.seed + 1,
        opt.sweep_ticks - opt.sweep_ticks / 2, r);
}
#endif

}  // namespace

std::vector<Case> AllCases() {
  std::vector<Case> cases;
#ifdef REACH_CONTINUITY_SCENES
  const std::string res = ResourcesDir();
  const struct {
    const char* name;
    std::string file;
    int characters;
  } scenes[] = {
      {"default", res + "/scenes/default.xml", 1},
      {"figure10", res + "/scenes/figure10.xml", 3},
      {"figure11", res + "/scenes/figure11.xml", 1},
      {"two-arms", res + "/scenes/two_arms.xml", 1},
  };
  for (const auto& s : scenes) {
    for (int c = 0; c < s.characters; ++c) {
      const std::string file = s.file;
      std::string name = std::string("scene-") + s.name;
      if (s.characters > 1) name += "-" + std::to_string(c);
      cases.push_back({name, true, false, [file, c](const Options& o, Result* r) { SceneCase(file, c, o, r); }});
    }
  }
#endif
  cases.push_back({"builtin-reaches", false, false, BuiltinReaches});
  cases.push_back({"sweep-builtin", false, false, SweepBuiltin});
#ifdef REACH_CONTINUITY_SCENES
  cases.push_back({"sweep-bcn", false, false, SweepBcn});
#endif
  cases.push_back({"track-line", false, true, [](const Options& o, Result* r) { Track(o, r, Line); }});
  cases.push_back({"track-circle", false, true, [](const Options& o, Result* r) { Track(o, r, Circle); }});
  return cases;
}

}  // namespace reach::continuity
