// A Scene in a live engine world, with its task timeline.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reach/engine/physics_tick.h"
#include "reach/scene/scene.h"
#include "reach/scene/scene_limits.h"
#include "xml_util.h"

namespace reach {

RunSteps CountRunSteps(const Scene& scene, double end_time) {
  using xml::FormatNumber;
  RunSteps r;
  const double fps = scene.output.fps;
  if (!(fps > 0 && fps <= kMaxFps)) {
    r.error = "<output> 'fps' " + FormatNumber(fps) + " is not in (0, " + FormatNumber(kMaxFps) + "]";
    return r;
  }
  if (!(end_time >= 0 && end_time <= kMaxSceneTime)) {
    r.error = "the run would end at " + FormatNumber(end_time) + " s; a run lasts at most " +
              FormatNumber(kMaxSceneTime) + " s (a day)";
    return r;
  }
  // As the recording loops step: n steps of dt = 1 / fps until n dt >= end.
  const double dt = 1.0 / fps;
  const double steps = std::max(0.0, std::ceil(end_time / dt - 1e-9));
  const std::string run = FormatNumber(end_time) + " s at " + FormatNumber(fps) + " fps";
  if (steps > kMaxRunSteps) {
    r.error = "the run is " + run + ": " + FormatNumber(steps) + " steps; at most " +
              std::to_string(kMaxRunSteps) + " (shorten it or lower <output fps>)";
    return r;
  }
  int64_t joints = 0;
  for (const SceneCharacter& c : scene.characters)
    joints += c.setup.character ? c.setup.character->skeleton().joint_count() : 0;
  const int64_t transforms = (static_cast<int64_t>(steps) + 1) * joints;
  if (transforms > kMaxRecordedTransforms) {
    r.error = "the run is " + run + ": " + FormatNumber(steps + 1) + " frames of " + std::to_string(joints) +
              " joints over " + std::to_string(scene.characters.size()) + " character" +
              (scene.characters.size() == 1 ? "" : "s") + " would record " + std::to_string(transforms) +
              " joint transforms; at most " + std::to_string(kMaxRecordedTransforms) +
              " (about 1 GiB) are kept for the export (shorten the run or lower <output fps>)";
    return r;
  }
  r.steps = static_cast<int>(steps);
  return r;
}

SceneRun::SceneRun(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {
  for (const SceneObstacle& o : scene_->obstacles) {
    AddObstacleResult r;
    switch (o.kind) {
      case ObstacleDesc::Kind::kBox: r = collision_.AddBox(o.name, o.pose_ws, o.half_extents); break;
      case ObstacleDesc::Kind::kSphere:
        r = collision_.AddSphere(o.name, o.pose_ws.translation(), o.radius);
        break;
      case ObstacleDesc::Kind::kCapsule:
        r = collision_.AddCapsule(o.name, o.pose_ws, o.radius, o.half_length);
        break;
      case ObstacleDesc::Kind::kMesh: {
        MeshOptions mo;
        mo.closed = o.closed;
        r = collision_.AddMesh(o.name, o.pose_ws, o.mesh->vertices, o.mesh->indices, mo);
        break;
      }
    }
    // LoadScene checked sizes and meshes: a failure here is a bug, not input.
    if (!r.ok())
      throw std::runtime_error(scene_->file + ": obstacle '" + o.name + "': " + ToString(r.status));
  }
  for (const SceneCharacter& c : scene_->characters)
    entities_.push_back(AddCharacter(world_, c.setup, &collision_));
  if (scene_->physics) {
    physics_ = std::make_unique<PhysicsWorld>(collision_, *scene_->physics);
    for (const SceneBody& b : scene_->bodies) {
      // LoadScene checked every body (CheckBodyDesc): a failure here is a bug.
      const AddPhysicsBodyResult r = physics_->AddBody(b.desc);
      if (!r.ok())
        throw std::runtime_error(scene_->file + ": body '" + b.name + "': " + ToString(r.status));
      bodies_.push_back(r.id);
      if (b.ground) StandOn(r.obstacle);
    }
  }
  holds_.resize(entities_.size() * 2, Held{0, Hand::kRight, -1, false});
  // Tasks in start order (stable: the file's order among equal starts).
  for (size_t i = 0; i < scene_->tasks.size(); ++i) order_.push_back(i);
  std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) {
    return scene_->tasks[a].start < scene_->tasks[b].start;
  });
  for (size_t i = 0; i < entities_.size(); ++i) {
    holds_[2 * i] = {static_cast<int>(i), Hand::kRight, -1, false};
    holds_[2 * i + 1] = {static_cast<int>(i), Hand::kLeft, -1, false};
  }
  size_t hand_tasks = 0;
  for (const SceneTask& t : scene_->tasks) hand_tasks += t.kind == TaskDesc::Kind::kReach ? 0 : 1;
  events_.reserve(hand_tasks);
}

int SceneRun::BodyIndex(PhysicsBodyId id) const {
  for (size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i] == id) return static_cast<int>(i);
  return -1;
}

void SceneRun::Record(size_t task, GraspStatus status, PhysicsBodyId body) {
  // Reserved for one event per grasp, place and release task: no allocation.
  if (events_.size() == events_.capacity()) return;
  HandEvent ev{static_cast<int>(task), time_, status, BodyIndex(body)};
  BodyState state;
  if (physics_ && physics_->GetState(body, &state) == PhysicsStatus::kOk) ev.position_ws = state.pose_ws.translation();
  events_.push_back(ev);
}

void SceneRun::StandOn(ObstacleId ground) {
  for (size_t c = 0; c < entities_.size(); ++c) {
    const CharacterBodyId body = GetCollisionBody(world_, entities_[c]);
    const Character& ch = *scene_->characters[c].setup.character;
    for (int part = 0; part < collision_.PartCount(body); ++part) {
      const int bone = collision_.PartBone(body, part);
      bool foot = false;
      for (const LimbKind leg : {LimbKind::kRightLeg, LimbKind::kLeftLeg}) {
        foot = foot || ch.skeleton().IsAncestor(ch.limb(leg).end, bone);
      }
      // The run made both: the filter cannot fail.
      if (foot) static_cast<void>(collision_.SetObstaclePairEnabled(body, part, ground, false));
    }
  }
}

void SceneRun::IssueTasks() {
  while (next_task_ < order_.size() && scene_->tasks[order_[next_task_]].start <= time_)
    IssueTask(order_[next_task_++]);
}

void SceneRun::IssueTask(size_t task) {
  const SceneTask& t = scene_->tasks[task];
  const Entity e = entities_[static_cast<size_t>(t.character)];
  Held& held = holds_[static_cast<size_t>(2 * t.character + (t.hand == Hand::kLeft ? 1 : 0))];
  held.release = -1;
  held.returning = false;
  held.hold_there = -1;
  // A grasp or a place still waiting ends here: the hand did not get there.
  if (held.waiting >= 0) {
    const SceneTask& w = scene_->tasks[static_cast<size_t>(held.waiting)];
    Record(static_cast<size_t>(held.waiting), GraspStatus::kNotThere,
           w.kind == TaskDesc::Kind::kGrasp ? body(w.body) : HeldBody(world_, e, t.hand));
    held.waiting = -1;
  }
  if (t.kind == TaskDesc::Kind::kRelease) {
    // A release lets go where the hand is; the hand stays there.
    const PhysicsBodyId was = HeldBody(world_, e, t.hand);
    const GraspStatus r = physics_ ? ReleaseGrasp(world_, e, t.hand, *physics_) : GraspStatus::kNotHeld;
    Record(task, r, was);
    return;
  }
  if (t.kind == TaskDesc::Kind::kPlace) {
    if (HeldBody(world_, e, t.hand).valid())
      held.waiting = static_cast<int>(task);
    else
      Record(task, GraspStatus::kNotHeld, {});  // the reach goes on, carrying nothing
  }
  HandTarget target = t.target;
  if (t.body >= 0) {
    target.body = body(t.body);
    if (t.kind == TaskDesc::Kind::kGrasp) held.waiting = static_cast<int>(task);
    if (t.hold) held.hold_there = *t.hold;
  } else if (t.hold) {
    double duration = t.target.duration;
    if (duration <= 0) {
      const std::optional<LimbEnd> hand = GetHandWorld(world_, e, t.hand);
      const double distance = hand ? (hand->effector - t.target.position_ws).norm() : 0.0;
      const CharacterSetup& setup = scene_->characters[static_cast<size_t>(t.character)].setup;
      // The law was checked at load; on failure the hold starts at once.
      if (FittsDuration(setup.settings.fitts, distance, &duration) != ReachMotionStatus::kOk) duration = 0;
    }
    held.release = t.start + duration + *t.hold;
  }
  // The loader checked the target; a stale entity cannot be (the run owns them).
  if (SetReachTarget(world_, e, t.hand, target) != TargetStatus::kOk) held.release = -1;
}

void SceneRun::AfterTick() {
  for (Held& h : holds_) {
    const Entity e = entities_[static_cast<size_t>(h.character)];
    const ReachOutcome* o = GetOutcome(world_, e);
    if (o == nullptr) continue;
    const LimbOutcome& arm = o->arms[h.hand];
    const ReachSettings& settings = scene_->characters[static_cast<size_t>(h.character)].setup.settings;
    if (h.hold_there >= 0 && arm.active && arm.ok() && arm.remaining <= settings.grasp_reach) {
      h.release = time_ + h.hold_there;
      h.hold_there = -1;
    }
    if (h.waiting < 0 || physics_ == nullptr) continue;
    const size_t task = static_cast<size_t>(h.waiting);
    const SceneTask& t = scene_->tasks[task];
    if (t.kind == TaskDesc::Kind::kGrasp) {
      const GraspStatus g = Grasp(world_, e, h.hand, *physics_, body(t.body));
      if (g == GraspStatus::kNotThere) continue;  // on its way
      Record(task, g, body(t.body));
      h.waiting = -1;
    } else if (arm.arrived) {
      const PhysicsBodyId was = HeldBody(world_, e, h.hand);
      Record(task, ReleaseGrasp(world_, e, h.hand, *physics_), was);
      h.waiting = -1;
    }
  }
}

void SceneRun::Step(double dt, ThreadPool* pool) {
  IssueTasks();
  for (Held& h : holds_) {
    const Entity e = entities_[static_cast<size_t>(h.character)];
    if (h.returning) {
      // Back at p_init's hand: the arm's posture is p_init's, let it go.
      const ReachOutcome* o = GetOutcome(world_, e);
      if (o != nullptr && o->arms[h.hand].arrived) {
        static_cast<void>(ClearReachTarget(world_, e, h.hand));  // the run owns e: never stale
        h.returning = false;
      }
      continue;
    }
    if (h.release < 0 || time_ < h.release) continue;
    h.release = -1;
    if (h.waiting >= 0) {
      // A place whose hand did not arrive before its hold ran out keeps the body.
      Record(static_cast<size_t>(h.waiting), GraspStatus::kNotThere, HeldBody(world_, e, h.hand));
      h.waiting = -1;
    }
    // Reach back to where p_init has the hand (Fitts' law time) rather than
    // clear at once: clearing snaps the body from the reach posture to p_init
    // in one tick.
    const CharacterComponent* cc = world_.Get<CharacterComponent>(e);
    const Pose* init = GetInitialPose(world_, e);
    HandTarget back;
    if (cc != nullptr && init != nullptr) {
      const LimbEnd rest = ReadLimbEnd(cc->character->limb(ArmOf(h.hand)), *init);
      back.position_ws = cc->model_to_world * rest.effector;
      back.orientation_ws = (cc->model_to_world.rotation * rest.orientation).normalized();
      back.duration = 0;
    }
    if (cc != nullptr && init != nullptr && SetReachTarget(world_, e, h.hand, back) == TargetStatus::kOk)
      h.returning = true;
    else
      static_cast<void>(ClearReachTarget(world_, e, h.hand));
  }
  TickOptions options;
  options.dt = dt;
  options.collision = &collision_;
  options.pool = pool;
  if (physics_) {
    // The step's status is kOk for the run's own finite dt; the times are the bench's.
    static_cast<void>(TickWithPhysics(world_, *physics_, options));
  } else {
    Tick(world_, options);
  }
  time_ += dt;
  AfterTick();
}

}  // namespace reach
