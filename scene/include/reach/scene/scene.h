// A scene loaded for the engine: its characters imported, their limbs, roles,
// body parts, initial postures and behaviors built and checked against their
// skeletons, its obstacles' geometry read, its tasks resolved to world-space
// hand targets. Every error is a LoadError naming the file (scene or
// behavior) and line; nothing is half-loaded: LoadScene returns a complete
// Scene or throws.
//
// A Scene is immutable data. SceneRun puts it into a live engine World and
// CollisionWorld and plays its task timeline.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/character.h"
#include "reach/engine/collision_world.h"
#include "reach/engine/physics_tick.h"
#include "reach/engine/physics_world.h"
#include "reach/engine/pose.h"
#include "reach/engine/reach.h"
#include "reach/engine/world.h"
#include "reach/ik/behavior.h"
#include "reach/ik/weight.h"
#include "reach/scene/asset_import.h"
#include "reach/scene/behavior_desc.h"
#include "reach/scene/retarget.h"
#include "reach/scene/scene_desc.h"
#include "reach/scene/scene_xml.h"

namespace reach {

struct SceneCharacter {
  std::string name;
  std::string asset;  // the resolved file, or kBuiltinDefaultCharacter
  // What AddCharacter takes: character, placement, p_init, behaviors (on
  // one shared layout), settings, weight, body parts and filter.
  CharacterSetup setup;
  std::map<std::string, int> roles;  // role -> joint (limb_guess.h), aliases applied
  RoleTargets role_targets;          // where behaviors' role values go (retarget.h)
  std::vector<SkinnedMesh> meshes;   // for renderers; empty for the built-in character
  // The asset's animation (BVH motion), frames of local transforms.
  std::vector<std::vector<Transform>> frames;
  double frame_time = 0;
  ByHand<std::optional<BehaviorDesc>> behavior_descs;  // as used (mirrored)
};

struct SceneObstacle {
  ObstacleDesc::Kind kind = ObstacleDesc::Kind::kBox;
  std::string name;
  Eigen::Isometry3d pose_ws = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box
  double radius = 0, half_length = 0;                      // sphere, capsule
  std::shared_ptr<const StaticMesh> mesh;                  // mesh, in pose_ws's frame
  bool closed = false;
};

// A body of the physics world, checked (CheckBodyDesc): world space, radians.
struct SceneBody {
  std::string name;
  PhysicsBodyDesc desc;                    // mesh bodies: the mesh's triangles
  std::shared_ptr<const StaticMesh> mesh;  // mesh bodies, for renderers
  bool ground = false;                     // BodyDesc::ground
  int line = 0;                            // in the scene file
};

// A task of the timeline (TaskDesc): a reach, a grasp, a place or a release.
struct SceneTask {
  TaskDesc::Kind kind = TaskDesc::Kind::kReach;
  int character = 0;  // index into Scene::characters
  Hand hand = Hand::kRight;
  // Index into Scene::bodies: the target is on that body (its position and
  // orientation in the body's frame; SceneRun sets HandTarget::body). -1: a
  // world target.
  int body = -1;
  HandTarget target;           // world space or the body's frame; duration 0: Fitts' law
  double start = 0;            // s
  std::optional<double> hold;  // s after arriving; none: until the next task
  int line = 0;                // in the scene file
};

// What a grasp, place or release task did (SceneRun::events), in the order
// it happened.
struct HandEvent {
  int task = -1;    // index into Scene::tasks
  double time = 0;  // s since the start
  // Grasp's or ReleaseGrasp's status (physics_tick.h); kNotThere: the hand
  // did not get there before its next task.
  GraspStatus status = GraspStatus::kOk;
  int body = -1;  // index into Scene::bodies: the body taken or let go; -1 none
  Eigen::Vector3d position_ws = Eigen::Vector3d::Zero();  // the body's origin then, m
};

struct Scene {
  std::string file;
  SceneDesc desc;
  std::vector<SceneCharacter> characters;
  std::vector<SceneObstacle> obstacles;
  // The physics world's settings, when the scene has <physics> or <bodies>;
  // none: no physics world (obstacles only, as without the physics layer).
  std::optional<PhysicsSettings> physics;
  std::vector<SceneBody> bodies;  // in file order
  std::vector<SceneTask> tasks;  // in file order; per hand in time order
  CameraDesc camera;
  OutputDesc output;
  // When a run of the scene ends, s: output.duration, or the last task's
  // start + duration (Fitts' law over 1 m when not given) + hold (0.5 s
  // when not given).
  double end_time = 0;
  int triangle_count = 0;  // over the mesh obstacles
  // What runs otherwise than the file says, as "file:line: message": a
  // character's missing asset replaced by its fallback.
  std::vector<std::string> warnings;
};

// Reads the file (scene_xml.h), then builds the scene.
Scene LoadScene(const std::string& path, const XmlReadOptions& options = {});
// Builds a scene from data read from `file` (paths are relative to it).
Scene BuildScene(const SceneDesc& desc, const std::string& file, const XmlReadOptions& options = {});

// A behavior for one arm of one character from its description: layout names
// resolved through the skeleton and `roles`, angles to radians, the swing
// range from the shoulder's limits when the file gives none. `layout` must
// hold every joint the description names (resolved). LoadError at the
// behavior's file and line.
std::shared_ptr<const BodyBehavior> BuildBehavior(const BehaviorDesc& desc, const Character& character,
                                                  const std::map<std::string, int>& roles,
                                                  std::shared_ptr<const PostureLayout> layout);

// The weight function a behavior describes, for `character` (arm length:
// the driven arm in full extension to the palm when not given).
WeightFunction BuildWeight(const WeightDesc& desc, const Character& character, LimbKind arm);

// A live behavior as data, to save it (scene_xml.h): its layout, neutral,
// frame keys (the joints that differ from the neutral), keys with their
// swivel params, swing range, frame margin and default search, angles in
// `unit`. Layout names are the layout's, or the role `roles` gives them
// (layout name -> role; "<joint>.translation" is looked up by its joint).
BehaviorDesc DescribeBehavior(const BodyBehavior& behavior, LimbKind arm, AngleUnit unit,
                              const std::map<std::string, std::string>& roles = {},
                              const std::optional<WeightFunction>& weight = std::nullopt);

// The skeleton joint a behavior or posture name means: the joint of that
// name, else the role's; ".translation" is kept as a suffix. Empty when it
// names neither.
std::string ResolveJointName(const std::string& name, const Skeleton& skeleton,
                             const std::map<std::string, int>& roles);

// The steps of 1 / fps (output.fps) that take a run of `scene` from 0 to
// `end_time` s: ceil(end_time * fps), the last step may pass it. `error`
// says which limit a run that long would pass (scene_limits.h:
// kMaxSceneTime, kMaxRunSteps, and kMaxRecordedTransforms over the
// characters' joints), by how much, and what to shorten; steps is 0 then.
// Every loop that runs a scene takes its step count from here.
struct RunSteps {
  int steps = 0;
  std::string error;  // empty: within the limits
  bool ok() const { return error.empty(); }
};
[[nodiscard]] RunSteps CountRunSteps(const Scene& scene, double end_time);

// A scene running in a world of its own: its obstacles in a collision world,
// its characters added, its bodies in a physics world over it (when the
// scene has physics), and its tasks issued as their times come.
class SceneRun {
 public:
  explicit SceneRun(std::shared_ptr<const Scene> scene);

  // Issues the tasks due by the current time; a hold that ended reaches the
  // hand back to where p_init has it (Fitts' law time) and is released
  // (ClearReachTarget) once there. Then ticks the world by dt with the
  // collision world (with physics: steps the simulation first, then the
  // reach, TickWithPhysics) and advances the time. Allocates nothing.
  void Step(double dt, ThreadPool* pool = nullptr);

  double time() const { return time_; }
  bool done() const { return time_ >= scene_->end_time; }
  const Scene& scene() const { return *scene_; }
  World& world() { return world_; }
  const World& world() const { return world_; }
  CollisionWorld& collision() { return collision_; }
  const CollisionWorld& collision() const { return collision_; }
  Entity entity(int character) const { return entities_[static_cast<size_t>(character)]; }
  // Null when the scene has no physics.
  PhysicsWorld* physics() { return physics_.get(); }
  const PhysicsWorld* physics() const { return physics_.get(); }
  // The scene's body `i` (Scene::bodies) in the physics world.
  PhysicsBodyId body(int i) const { return bodies_[static_cast<size_t>(i)]; }
  // The grasps, places and releases so far, in time order.
  const std::vector<HandEvent>& events() const { return events_; }

 private:
  struct Held;
  void IssueTasks();
  void IssueTask(size_t task);
  // After the tick: a waiting grasp takes its body, a waiting place lets it
  // go, a hold on a body's target starts.
  void AfterTick();
  void Record(size_t task, GraspStatus status, PhysicsBodyId body);
  int BodyIndex(PhysicsBodyId id) const;  // -1: none
  // The characters' feet are not tested against `ground`.
  void StandOn(ObstacleId ground);

  std::shared_ptr<const Scene> scene_;
  World world_;
  CollisionWorld collision_;
  std::unique_ptr<PhysicsWorld> physics_;  // after collision_: destroyed before it
  std::vector<PhysicsBodyId> bodies_;
  std::vector<Entity> entities_;
  std::vector<size_t> order_;  // task indices by start time
  size_t next_task_ = 0;
  struct Held {
    int character;
    Hand hand;
    double release = 0;  // s; <0: not held
    bool returning = false;  // reaching back to p_init's hand, then released
    // A grasp waiting for the hand to get to its body, or a place waiting
    // for the hand to arrive: its task index; -1 none.
    int waiting = -1;
    // A reach on a body with a hold: the hold, s, to start once the hand
    // gets there; < 0 none.
    double hold_there = -1;
  };
  std::vector<Held> holds_;
  std::vector<HandEvent> events_;  // reserved: one per grasp, place and release task
  double time_ = 0;
};

}  // namespace reach
