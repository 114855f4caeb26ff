// game_loop: how a game embeds reach::engine. Create a world (and, for
// collision avoidance, a collision world), add a character from a skeleton,
// give its hands targets, tick every frame, then read poses and outcomes.
//
//   game_loop [frames]            (default 150 frames at 60 Hz; --help)
//   game_loop --physics [frames]  (default 480): with a physics world
//
// Prints one line per event and per half second: each hand's status, where
// it is, how far from its target, and the tick's time. Exits 0 when the
// last frame has every target reached. With --physics, a box rides on a
// kinematic platform moving past the character: the right hand goes to it,
// takes it, carries it to the table and lets it go there; exits 0 when the
// box rests on the table where it was put.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/collision_world.h"
#include "reach/engine/default_character.h"
#include "reach/engine/physics_tick.h"
#include "reach/engine/physics_world.h"
#include "reach/engine/reach.h"
#include "reach/engine/thread_pool.h"
#include "reach/engine/world.h"

namespace {

using reach::Entity;
using reach::Hand;
using reach::HandTarget;
using reach::LimbStatus;
using reach::ReachOutcome;

void PrintFrame(const reach::World& world, Entity hero, int frame, const HandTarget targets[2]) {
  const ReachOutcome* o = reach::GetOutcome(world, hero);
  std::printf("frame %3d  %-15s", frame, reach::ToString(o->status));
  for (Hand hand : reach::kHands) {
    const reach::LimbOutcome& arm = o->arms[hand];
    if (!arm.active) continue;
    const Eigen::Vector3d p = reach::GetHandWorld(world, hero, hand)->effector;
    const double to_go = (targets[static_cast<int>(hand)].position_ws - p).norm();
    std::printf("  %s hand (%+.3f %+.3f %+.3f) %s, %.3f m to go%s", reach::ToString(hand), p.x(),
                p.y(), p.z(), reach::ToString(arm.status), to_go, arm.arrived ? ", arrived" : "");
    if (arm.status == LimbStatus::kCollision)
      std::printf(" [%.*s hits %.*s]", static_cast<int>(arm.part.size()), arm.part.data(),
                  static_cast<int>(arm.other.size()), arm.other.data());
  }
  std::printf("  u %.2f  %.1f us\n", o->weight_used, o->seconds * 1e6);
}

// A target the engine refused (NaN, a non-unit orientation, a stale entity)
// leaves the hand as it was; a game would log it.
void SetTarget(reach::World& world, Entity hero, Hand hand, const HandTarget& target) {
  const reach::TargetStatus status = reach::SetReachTarget(world, hero, hand, target);
  if (status != reach::TargetStatus::kOk)
    std::printf("%s hand target refused: %s\n", reach::ToString(hand), reach::ToString(status));
}

Eigen::Isometry3d At(const Eigen::Vector3d& p) { return Eigen::Isometry3d(Eigen::Translation3d(p)); }

// The physics part: a world the game owns (PhysicsWorld over the collision
// world), a platform moving past the character with a box on it, the right
// hand riding on the box, taking it, carrying it to the table, letting go.
int RunPhysics(int frames) {
  reach::World world;
  reach::CollisionWorld collision;
  constexpr double kTableTop = 0.72;
  if (!collision.AddBox("table", At({0, kTableTop / 2, 0.75}), {0.6, kTableTop / 2, 0.3}).ok() ||
      !collision.AddBox("floor", At({0, -0.05, 0}), {3, 0.05, 3}).ok()) {
    std::fprintf(stderr, "game_loop: the environment was refused\n");
    return 1;
  }
  const Entity hero = reach::AddCharacter(world, reach::MakeDefaultCharacterSetup(), &collision);
  reach::PhysicsWorld physics(collision);

  // A platform sliding right to left in front of the character at 0.15 m/s
  // (a kinematic body on a path), and a box on it (dynamic: friction carries it).
  reach::PhysicsBodyDesc platform;
  platform.name = "platform";
  platform.motion = reach::MotionType::kKinematic;
  platform.shape.half_extents = {0.12, 0.01, 0.08};
  platform.path = {{0, At({0.25, 0.99, 0.32})}, {4, At({-0.35, 0.99, 0.32})}};
  reach::PhysicsBodyDesc box;
  box.name = "box";
  box.mass = 0.3;
  box.shape.half_extents = {0.04, 0.04, 0.04};
  box.pose_ws = At({0.25, 1.04, 0.32});
  const reach::AddPhysicsBodyResult p = physics.AddBody(platform), b = physics.AddBody(box);
  if (!p.ok() || !b.ok()) {
    std::fprintf(stderr, "game_loop: the platform or the box was refused\n");
    return 1;
  }

  // The hand comes over the box first (its grasp point 12 cm above the top),
  // then down onto the top; it takes the box once there, lifts it off the
  // platform, carries it over the table and lets it go.
  HandTarget over;
  over.body = b.id;
  over.position_ws = {0, 0.16, 0};  // in the box's frame
  over.has_orientation = false;
  HandTarget top = over;
  top.position_ws = {0, 0.04, 0};
  const Eigen::Vector3d place(-0.15, kTableTop + 0.08, 0.55);  // the box 4 cm above the table
  enum class Phase { kOver, kDown, kLift, kCarry, kLetGo, kDone } phase = Phase::kOver;
  Eigen::Vector3d let_go = Eigen::Vector3d::Zero();  // where the box was when the hand let it go
  int held_back = 0;  // lift frames the arm did not reach its goal
  SetTarget(world, hero, Hand::kRight, over);
  std::printf("right hand -> over the box on the platform\n");
  reach::TickOptions options;
  options.dt = 1.0 / 60.0;
  for (int frame = 1; frame <= frames; ++frame) {
    const reach::PhysicsTickResult r = reach::TickWithPhysics(world, physics, options);
    const reach::LimbOutcome& arm = reach::GetOutcome(world, hero)->arms[0];
    const bool there = arm.ok() && arm.remaining < 0.005;
    if (phase == Phase::kOver && there) {
      SetTarget(world, hero, Hand::kRight, top);
      std::printf("frame %3d  over the box: down onto it\n", frame);
      phase = Phase::kDown;
    } else if (phase == Phase::kDown && there) {
      const reach::GraspStatus g = reach::Grasp(world, hero, Hand::kRight, physics, b.id);
      std::printf("frame %3d  grasp: %s\n", frame, reach::ToString(g));
      if (g == reach::GraspStatus::kOk) {
        // Up off the platform first: straight to the table would take the
        // box through the platform's edge (the arm would hold it back).
        HandTarget lift;
        lift.position_ws = reach::GetHandWorld(world, hero, Hand::kRight)->effector + Eigen::Vector3d(0, 0.12, 0);
        lift.has_orientation = false;
        lift.duration = 0.5;
        SetTarget(world, hero, Hand::kRight, lift);
        phase = Phase::kLift;
      }
    } else if (phase == Phase::kLift && !arm.ok()) {
      ++held_back;
    } else if (phase == Phase::kLift && arm.arrived) {
      HandTarget carry;
      carry.position_ws = place + Eigen::Vector3d(0, 0.04, 0);  // the hand on the box's top
      carry.has_orientation = false;
      carry.duration = 1.0;
      SetTarget(world, hero, Hand::kRight, carry);
      std::printf("frame %3d  lifted off the platform (held back %d frames): to the table\n", frame, held_back);
      phase = Phase::kCarry;
    } else if (phase == Phase::kCarry && arm.ok() && arm.arrived) {
      reach::BodyState held;
      if (physics.GetState(b.id, &held) == reach::PhysicsStatus::kOk) let_go = held.pose_ws.translation();
      std::printf("frame %3d  at the table: let go: %s\n", frame,
                  reach::ToString(reach::ReleaseGrasp(world, hero, Hand::kRight, physics)));
      (void)reach::ClearReachTarget(world, hero, Hand::kRight);
      phase = Phase::kLetGo;
    }
    reach::BodyState s;
    if (physics.GetState(b.id, &s) != reach::PhysicsStatus::kOk) return 1;
    if (frame % 30 == 0 || frame == frames) {
      const Eigen::Vector3d at = s.pose_ws.translation();
      std::printf("frame %3d  right hand %s, %.3f m from its target; box at (%+.3f %+.3f %+.3f)%s  %.1f us\n",
                  frame, arm.active ? reach::ToString(arm.status) : "idle", arm.remaining, at.x(), at.y(), at.z(),
                  s.sleeping ? " asleep" : "", (r.physics_seconds + r.reach_seconds) * 1e6);
    }
    if (phase == Phase::kLetGo && s.linear_velocity_ws.norm() < 1e-3) phase = Phase::kDone;
  }
  reach::BodyState s;
  if (physics.GetState(b.id, &s) != reach::PhysicsStatus::kOk) return 1;
  const Eigen::Vector3d rest = s.pose_ws.translation();
  // Dropped 4 cm, it lands under where it was let go and stays.
  const double off = Eigen::Vector2d(rest.x() - let_go.x(), rest.z() - let_go.z()).norm();
  const bool placed = phase == Phase::kDone && std::abs(rest.y() - (kTableTop + 0.04)) < 0.005 && off < 0.03;
  std::printf("%s (%.3f m across from where it was let go)\n",
              placed ? "the box rests on the table where it was put" : "the box was not placed", off);
  return placed ? 0 : 1;
}

}  // namespace

constexpr const char* kUsage =
    "usage: game_loop [frames]\n"
    "       game_loop --physics [frames]\n"
    "\n"
    "How a game embeds reach::engine: a world and a collision world (a table and\n"
    "the floor), the default character, a reach of the right hand, a retarget in\n"
    "mid motion, then the left hand too, ticked at 60 Hz on a two-thread pool.\n"
    "Prints each hand's status, position, distance to go and the tick's time.\n"
    "\n"
    "  frames      how many frames to tick (default 150, at most 1000000)\n"
    "  --physics   a physics world too: a box carried past on a moving platform,\n"
    "              taken by the right hand and put on the table (default 480\n"
    "              frames; exit 0 when it rests where it was put)\n"
    "  -h, --help  show this help\n"
    "\n"
    "Exit status: 0 when the last frame has every target reached, 1 when not,\n"
    "2 for a bad argument.\n";

int main(int argc, char** argv) {
  int frames = 150;
  bool with_physics = false;
  if (argc >= 2 && std::string(argv[1]) == "--physics") {
    with_physics = true;
    frames = 480;
    --argc;
    ++argv;
  }
  if (argc > 2) {
    std::fprintf(stderr, "game_loop: one argument at most\n%s", kUsage);
    return 2;
  }
  if (argc == 2) {
    const std::string arg = argv[1];
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    char* end = nullptr;
    const long n = std::strtol(arg.c_str(), &end, 10);
    if (arg.empty() || *end != '\0' || n <= 0 || n > 1000000) {
      std::fprintf(stderr, "game_loop: frames must be a whole number in [1, 1000000], got '%s'\n%s",
                   arg.c_str(), kUsage);
      return 2;
    }
    frames = static_cast<int>(n);
  }
  if (with_physics) return RunPhysics(frames);

  // 1. The worlds: entities and components, and the static environment.
  reach::World world;
  reach::CollisionWorld collision;
  if (!collision.AddBox("table", Eigen::Isometry3d(Eigen::Translation3d(0, 0.36, 0.75)),
                        Eigen::Vector3d(0.6, 0.36, 0.3)).ok() ||
      !collision.AddBox("floor", Eigen::Isometry3d(Eigen::Translation3d(0, -0.05, 0)),
                        Eigen::Vector3d(3, 0.05, 3)).ok()) {
    std::fprintf(stderr, "game_loop: the environment was refused\n");
    return 1;
  }

  // 2. A character: which joints form the limbs, its relaxed pose (p_init),
  //    behaviors and body parts; the default character's in one call
  //    (AddCharacter throws std::invalid_argument for a setup it refuses).
  const reach::CharacterSetup setup = reach::MakeDefaultCharacterSetup();
  const Entity hero = reach::AddCharacter(world, setup, &collision);

  // 3. Targets: the right hand to a point above the table, palm down.
  HandTarget targets[2];
  targets[0].position_ws = Eigen::Vector3d(-0.25, 0.95, 0.38);
  targets[0].orientation_ws = Eigen::Quaterniond(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()));
  targets[0].duration = 0.8;
  SetTarget(world, hero, Hand::kRight, targets[0]);
  std::printf("right hand -> (%.2f %.2f %.2f)\n", targets[0].position_ws.x(),
              targets[0].position_ws.y(), targets[0].position_ws.z());

  reach::ThreadPool pool(2);  // characters tick on two threads, results as serial
  reach::TickOptions options;
  options.dt = 1.0 / 60.0;
  options.collision = &collision;
  options.pool = &pool;

  for (int frame = 1; frame <= frames; ++frame) {
    if (frame == 30) {
      // Mid-motion the target moves: the hand replans from where it is.
      targets[0].position_ws = Eigen::Vector3d(-0.35, 1.10, 0.30);
      targets[0].has_orientation = false;
      SetTarget(world, hero, Hand::kRight, targets[0]);
      std::printf("right hand retargeted -> (%.2f %.2f %.2f)\n", targets[0].position_ws.x(),
                  targets[0].position_ws.y(), targets[0].position_ws.z());
    }
    if (frame == 60) {
      // Both hands: two-arm control merges the two behaviors' postures.
      targets[1].position_ws = Eigen::Vector3d(0.30, 0.95, 0.35);
      targets[1].has_orientation = false;
      targets[1].duration = 0.7;
      SetTarget(world, hero, Hand::kLeft, targets[1]);
      std::printf("left hand -> (%.2f %.2f %.2f)\n", targets[1].position_ws.x(),
                  targets[1].position_ws.y(), targets[1].position_ws.z());
    }

    // 4. One game frame.
    reach::Tick(world, options);

    // 5. Read the results: the pose (model space) and the outcome.
    const reach::Pose* pose = reach::GetPose(world, hero);
    (void)pose;  // a renderer would skin with pose->model here
    if (frame % 30 == 0 || frame == 1 || frame == frames) PrintFrame(world, hero, frame, targets);
  }

  const ReachOutcome* last = reach::GetOutcome(world, hero);
  bool arrived = last->status == LimbStatus::kReached;
  for (const reach::LimbOutcome& arm : last->arms)
    if (arm.active) arrived = arrived && arm.arrived;
  std::printf("%s\n", arrived ? "all targets reached" : "not every target reached");
  return arrived ? 0 : 1;
}
