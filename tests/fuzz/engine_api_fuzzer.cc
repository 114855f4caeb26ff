// libFuzzer target: the engine's public API (engine/reach.h) in random
// sequences: AddCharacter with random setups (placements, initial poses,
// behaviors, settings, weights, collision bodies), RemoveCharacter,
// SetReachTarget and ClearReachTarget on live, removed, huge and null
// handles with NaN, huge and non-unit targets, obstacles added under the
// characters' feet, and Tick with any dt (NaN, negative, huge) and collision
// world or none. Every operation runs on two worlds, one ticked serially and
// one on a thread pool. Checks:
//   - AddCharacter throws std::invalid_argument exactly for the setups its
//     header calls bad (settings, placement, weight out of range), nothing
//     else, and the same in both worlds;
//   - RemoveCharacter, SetReachTarget and ClearReachTarget say kStaleEntity
//     (false) for a handle that is not live, and SetReachTarget
//     kInvalidTarget for a non-finite target or a non-unit orientation;
//     both worlds answer the same;
//   - after every tick each live character's pose is finite with unit
//     rotations, GetPose / GetOutcome / GetHandWorld answer exactly for the
//     live handles, every outcome is consistent (engine_checks.h), and the
//     serial and the parallel world hold bit-identical poses (HashPoses).
// Input: one operation per leading byte (fuzz_input.h encoding).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <typeinfo>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine_checks.h"
#include "fuzz_input.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/default_character.h"
#include "reach/engine/reach.h"
#include "reach/engine/thread_pool.h"
#include "reach/engine/world.h"
#include "reach/ik/math.h"
#include "reach/ik/weight.h"

namespace reach::fuzz {
namespace {

constexpr int kMaxOps = 40;
constexpr int kMaxCharacters = 4;

struct Shared {
  std::shared_ptr<const Character> character = MakeDefaultCharacter();
  std::array<std::shared_ptr<const BodyBehavior>, 2> behaviors = MakeDefaultBehaviors();
  Pose initial = MakeDefaultInitialPose(*character);
  std::vector<BodyPartDesc> parts = DefaultBodyParts(character->skeleton());
  ThreadPool pool{2};  // the caller and one worker
};

Shared& Get() {
  static Shared* shared = new Shared;  // lives for the process, as libFuzzer's inputs do
  return *shared;
}

// One side of the comparison: a world and its collision world.
struct Side {
  World world;
  CollisionWorld collision;
};

// A placement reach.h takes: a unit rotation, the translation within the
// collision world's range.
bool Rigid(const Transform& t) {
  return IsFinite(t.translation) && IsUnit(t.rotation) &&
         t.translation.cwiseAbs().maxCoeff() <= kMaxCollisionCoordinate;
}

// A setup, and whether reach.h's AddCharacter should take it.
struct RandomSetup {
  CharacterSetup setup;
  bool valid = true;
  bool collision = false;
};

RandomSetup ReadSetup(FuzzReader& in, Shared& shared) {
  RandomSetup r;
  CharacterSetup& s = r.setup;
  s.character = shared.character;
  const uint8_t mask = in.Byte();
  if (mask & 1) s.model_to_world = Transform{in.Vector(-3, 3), in.Rotation()};
  if (mask & 2) s.initial_pose = shared.initial;
  if (mask & 4) s.behaviors[0] = shared.behaviors[0];
  if (mask & 8) s.behaviors[1] = shared.behaviors[1];
  if (mask & 16) {
    ReachSettings& st = s.settings;
    const uint8_t which = in.Byte();
    if (which & 1) st.right_weight = in.Any(0, 1);
    if (which & 2) st.correction_steps = in.Int(-2, 12);
    if (which & 4) st.swivel_rate = in.Any(0, 10);
    if (which & 8) st.clearance = in.Any(0, 0.05);
    if (which & 16) st.self_collision = in.Bool();
    if (which & 32) {
      st.fitts.a = in.Any(0, 1);
      st.fitts.b = in.Any(0, 1);
      st.fitts.width = in.Any(0, 0.1);
      st.fitts.min_duration = in.Any(0, 1);
    }
    // FittsLaw's fields as reach_motion.h states them: a, b >= 0; width,
    // min_duration > 0; all finite.
    const FittsLaw& f = st.fitts;
    const bool fitts = IsFinite(f.a) && f.a >= 0 && IsFinite(f.b) && f.b >= 0 && IsFinite(f.width) && f.width > 0 &&
                       IsFinite(f.min_duration) && f.min_duration > 0;
    r.valid = r.valid && IsFinite(st.right_weight) && st.correction_steps >= 1 && IsFinite(st.swivel_rate) &&
              st.swivel_rate >= 0 && IsFinite(st.clearance) && st.clearance >= 0 && fitts;
  }
  if (mask & 32) {
    WeightFunction w;
    w.kind = static_cast<WeightKind>(in.Byte() % 3);
    w.arm_length = in.Any(0, 2);
    w.k = in.Any(0, 1);
    w.constant = in.Any(0, 1);
    s.weight = w;
    r.valid = r.valid && IsValid(w);
  }
  if (mask & 64) {
    r.collision = true;
    if (in.Bool()) s.parts = shared.parts;  // else fitted from the skeleton
    s.filter.adjacent_hops = in.Int(0, 3);
  }
  r.valid = r.valid && Rigid(s.model_to_world);
  return r;
}

HandTarget ReadTarget(FuzzReader& in) {
  HandTarget t;
  switch (in.Byte() % 4) {
    case 0: t.position_ws = in.Vector(-1e300, 1e300); break;  // anything
    default:
      t.position_ws = in.Vector(-1, 1);
      t.position_ws.y() += 1;
      break;
  }
  t.has_orientation = in.Bool();
  t.orientation_ws = in.Rotation();
  t.animate = in.Bool();
  t.duration = in.Bool() ? in.Any(0, 2) : 0.0;
  return t;
}

class Run {
 public:
  explicit Run(Shared& shared) : shared_(shared) {}

  void AddCharacter(FuzzReader& in) {
    if (static_cast<int>(handles_.size()) >= 2 * kMaxCharacters) return;
    const RandomSetup r = ReadSetup(in, shared_);
    int thrown = 0;
    Entity added[2];
    for (int i = 0; i < 2; ++i) {
      try {
        added[i] = reach::AddCharacter(sides_[i].world, r.setup, r.collision ? &sides_[i].collision : nullptr);
      } catch (const std::invalid_argument& e) {
        FUZZ_TRACE("AddCharacter threw: %s\n", e.what());
        FUZZ_CHECK(!r.valid, "AddCharacter refused a valid setup: %s", e.what());
        ++thrown;
      } catch (const std::exception& e) {
        FUZZ_CHECK(false, "AddCharacter threw %s (not std::invalid_argument): %s", typeid(e).name(), e.what());
      }
    }
    FUZZ_CHECK(thrown == 0 || thrown == 2, "AddCharacter threw in one world only");
    if (thrown == 2) return;
    FUZZ_CHECK(r.valid, "AddCharacter took a setup its header calls bad");
    FUZZ_CHECK(added[0] == added[1], "the two worlds gave different handles");
    handles_.push_back(added[0]);
    live_.push_back(true);
    FUZZ_TRACE("AddCharacter -> %u:%u\n", added[0].index, added[0].generation);
  }

  // A live or removed handle, or one that never was.
  std::pair<Entity, bool> Pick(FuzzReader& in) {
    const uint8_t b = in.Byte();
    if (b % 8 == 7 || handles_.empty()) {
      const Entity never[] = {Entity{}, Entity{0xFFFFFFFFu, 1}, Entity{7, 0xFFFFFFFFu}, Entity{0, 2}};
      const Entity e = never[in.Byte() % 4];
      return {e, sides_[0].world.Alive(e)};
    }
    const size_t i = b % handles_.size();
    return {handles_[i], live_[i]};
  }

  void RemoveCharacter(FuzzReader& in) {
    const auto [e, live] = Pick(in);
    const bool a = reach::RemoveCharacter(sides_[0].world, e, &sides_[0].collision);
    const bool b = reach::RemoveCharacter(sides_[1].world, e, &sides_[1].collision);
    FUZZ_CHECK(a == b && a == live, "RemoveCharacter(%u:%u) says %d / %d for a %s handle", e.index,
               e.generation, a, b, live ? "live" : "stale");
    for (size_t i = 0; i < handles_.size(); ++i)
      if (handles_[i] == e) live_[i] = false;
  }

  void SetTarget(FuzzReader& in) {
    const auto [e, live] = Pick(in);
    const Hand hand = in.Bool() ? Hand::kLeft : Hand::kRight;
    const HandTarget t = ReadTarget(in);
    const TargetStatus a = SetReachTarget(sides_[0].world, e, hand, t);
    const TargetStatus b = SetReachTarget(sides_[1].world, e, hand, t);
    FUZZ_TRACE("SetReachTarget(%u:%u, %s, (%g %g %g)) -> %s\n", e.index, e.generation, ToString(hand),
               t.position_ws.x(), t.position_ws.y(), t.position_ws.z(), ToString(a));
    FUZZ_CHECK(a == b, "SetReachTarget says %s / %s", ToString(a), ToString(b));
    if (!live) {
      FUZZ_CHECK(a == TargetStatus::kStaleEntity, "SetReachTarget on a stale handle says %s", ToString(a));
      return;
    }
    const bool valid = IsFinite(t.position_ws) && (!t.has_orientation || IsUnit(t.orientation_ws)) &&
                       IsFinite(t.duration);
    if (!valid)
      FUZZ_CHECK(a == TargetStatus::kInvalidTarget, "SetReachTarget took a bad target: %s", ToString(a));
    else
      FUZZ_CHECK(a != TargetStatus::kStaleEntity, "a live handle called stale");
  }

  void ClearTarget(FuzzReader& in) {
    const auto [e, live] = Pick(in);
    const Hand hand = in.Bool() ? Hand::kLeft : Hand::kRight;
    const TargetStatus a = ClearReachTarget(sides_[0].world, e, hand);
    const TargetStatus b = ClearReachTarget(sides_[1].world, e, hand);
    FUZZ_CHECK(a == b, "ClearReachTarget says %s / %s", ToString(a), ToString(b));
    FUZZ_CHECK(a == (live ? TargetStatus::kOk : TargetStatus::kStaleEntity), "ClearReachTarget on a %s handle says %s",
               live ? "live" : "stale", ToString(a));
  }

  void AddObstacle(FuzzReader& in) {
    const Eigen::Vector3d at = in.Vector(-1.5, 1.5);
    const double size = in.Any(0, 0.5);
    const bool sphere = in.Bool();
    // Within the collision world's range (collision_world.h), NaN not.
    const bool valid = (at.array().abs() <= kMaxCollisionCoordinate).all() && size <= kMaxCollisionCoordinate &&
                       size > 0;
    for (Side& side : sides_) {
      const AddObstacleResult r =
          sphere ? side.collision.AddSphere("ball", at, size)
                 : side.collision.AddBox("box", Eigen::Isometry3d(Eigen::Translation3d(at)), Eigen::Vector3d::Constant(size));
      FUZZ_CHECK(r.ok() == valid, "an obstacle at (%g %g %g) of size %g: %s", at.x(), at.y(), at.z(), size,
                 ToString(r.status));
    }
  }

  void Tick(FuzzReader& in) {
    TickOptions o;
    o.dt = in.Any(0, 0.1);
    const bool collide = in.Bool();
    o.grain = in.Int(1, 4);
    FUZZ_TRACE("Tick(dt %g, collision %d)\n", o.dt, collide);
    for (int i = 0; i < 2; ++i) {
      o.collision = collide ? &sides_[i].collision : nullptr;
      o.pool = i == 1 ? &shared_.pool : nullptr;
      reach::Tick(sides_[i].world, o);
    }
    FUZZ_CHECK(HashPoses(sides_[0].world) == HashPoses(sides_[1].world),
               "the parallel tick differs from the serial one");
    for (size_t i = 0; i < handles_.size(); ++i) {
      for (Side& side : sides_) {
        const Pose* pose = GetPose(side.world, handles_[i]);
        const ReachOutcome* outcome = GetOutcome(side.world, handles_[i]);
        FUZZ_CHECK((pose != nullptr) == live_[i] && (outcome != nullptr) == live_[i],
                   "GetPose / GetOutcome of a %s handle", live_[i] ? "live" : "stale");
        if (!live_[i]) {
          FUZZ_CHECK(!GetHandWorld(side.world, handles_[i], Hand::kRight), "a hand of a stale handle");
          continue;
        }
        FUZZ_CHECK(FinitePose(*pose), "character %zu: pose not finite after dt %g", i, o.dt);
        CheckOutcome(*outcome);
        for (const Hand h : {Hand::kRight, Hand::kLeft}) {
          const std::optional<LimbEnd> end = GetHandWorld(side.world, handles_[i], h);
          FUZZ_CHECK(end && IsFinite(end->effector) && IsUnit(end->orientation), "hand not finite");
        }
      }
    }
  }

 private:
  Shared& shared_;
  Side sides_[2];
  std::vector<Entity> handles_;
  std::vector<bool> live_;
};

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach::fuzz;
  FuzzReader in(data, size);
  Run run(Get());
  for (int op = 0; op < kMaxOps && !in.empty(); ++op) {
    switch (in.Byte() % 8) {
      case 0: run.AddCharacter(in); break;
      case 1: run.RemoveCharacter(in); break;
      case 2:
      case 3: run.SetTarget(in); break;
      case 4: run.ClearTarget(in); break;
      case 5: run.AddObstacle(in); break;
      default: run.Tick(in); break;
    }
  }
  return 0;
}
