// The physics layer of reach::engine: rigid bodies simulated by Bullet's
// btDiscreteDynamicsWorld (float64 build) over a CollisionWorld, so that the
// reach's queries meet every body where the simulation has it.
//
//   - Each body is also an obstacle of the collision world, moved there after
//     every Step: the arm's swivel search and the body's correction avoid it
//     where it is in that tick.
//   - The collision world's own obstacles (the environment) are static
//     colliders of the simulation; its characters' body parts are kinematic
//     bodies driven by the pose each Step (dynamic bodies are pushed by the
//     torso and the arms), and the contacts they make are listed after it.
//   - Fixed steps: Step(dt) runs whole substeps of settings.fixed_dt and
//     carries the remainder to the next call; beyond max_substeps the time
//     is dropped, not owed (no spiral).
//
// Bodies are static (never move), kinematic (moved by the game with
// SetTransform / SetKinematicTarget, or along a scripted path; they push
// dynamic bodies with the velocity Bullet derives from their motion) or
// dynamic (moved by the simulation). A body can switch between kinematic and
// dynamic (a held object, then released with the hand's velocity).
//
// Frames: world space, y up, metres, seconds, kilograms. A body's frame is
// that of its shape: a box's centre and axes, a capsule's centre with its
// segment on z, a hull's or mesh's own points' frame. Dynamic hulls turn
// about their volume's centroid on their principal axes (computed from the
// points); the body frame still is the points' frame.
//
// Ids carry a generation: a removed body's id is stale (kStaleId) even when
// its slot is reused. Everything after AddBody allocates nothing: moves,
// switches, steps, queries. The world is not thread-safe; Step runs on the
// caller's thread and is deterministic: the same calls give bit-identical
// states run after run.
//
// Lifetime: the collision world must outlive the physics world and stay
// where it is (not moved) meanwhile; one physics world per collision world.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/collision_world.h"
#include "reach/engine/physics_id.h"

namespace reach {

enum class [[nodiscard]] PhysicsStatus : uint8_t {
  kOk,
  kInvalidInput,     // NaN/Inf, non-rigid pose, bad size, mass, material or time; beyond the limits
  kStaleId,          // the body was removed (or the id was never this world's)
  kWrongMotion,      // the call is not for this body's motion (moving a static body, ...)
  kDegenerateShape,  // a hull without volume (or under kMinPhysicsSize across), a mesh
                     // without triangles
};
// "ok", "invalid_input", "stale_id", "wrong_motion", "degenerate_shape".
const char* ToString(PhysicsStatus status);

// What the simulation takes, so that its sums stay finite: coordinates and
// sizes (m) within +-kMaxPhysicsExtent, speeds (m/s, rad/s) within
// kMaxPhysicsSpeed, masses (kg) within [kMinPhysicsMass, kMaxPhysicsMass].
// A box's half extents and a sphere's and a capsule's radius are at least
// kMinPhysicsSize (kInvalidInput), a hull's bounding box as much along each
// axis (kDegenerateShape): a capsule of radius 1e-237 had no inertia to
// invert and stepped to NaN.
// Obstacles and characters' parts beyond the extent are not simulated.
inline constexpr double kMaxPhysicsExtent = 1e5;
inline constexpr double kMinPhysicsSize = 1e-3;
inline constexpr double kMaxPhysicsSpeed = 1e4;
inline constexpr double kMinPhysicsMass = 1e-6;
inline constexpr double kMaxPhysicsMass = 1e9;

enum class MotionType : uint8_t { kStatic, kKinematic, kDynamic };
const char* ToString(MotionType motion);  // "static", "kinematic", "dynamic"

enum class BodyShapeKind : uint8_t { kBox, kSphere, kCapsule, kHull, kMesh };
const char* ToString(BodyShapeKind kind);  // "box", "sphere", "capsule", "hull", "mesh"

struct BodyShape {
  BodyShapeKind kind = BodyShapeKind::kBox;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // kBox, m, each > 0
  double radius = 0;       // kSphere, kCapsule, m, > 0
  double half_length = 0;  // kCapsule: half its segment, on the body's z, m, >= 0
  // kHull: points in the body frame, m, with volume (at most 64 are kept,
  // as CollisionWorld::AddHull). kMesh: vertices in the body frame, m.
  std::vector<Eigen::Vector3d> points;
  std::vector<int> indices;  // kMesh: three vertex indices per triangle
};

// Bullet combines two bodies' coefficients by their product.
struct BodyMaterial {
  double friction = 0.5;          // Coulomb, >= 0
  double restitution = 0;         // bounce, in [0, 1]
  double rolling_friction = 0;    // resistance to rolling and to spinning on the spot, m, >= 0
  double linear_damping = 0;      // fraction of velocity lost per second, in [0, 1]
  double angular_damping = 0;     // in [0, 1]
};

// A key of a kinematic body's path: where it is at `time`.
struct PathKey {
  double time = 0;  // s since the physics world's start, >= 0, increasing
  Eigen::Isometry3d pose_ws = Eigen::Isometry3d::Identity();
};

enum class PathEnd : uint8_t {
  kHold,  // stays at the last key
  kLoop,  // starts over from the first key (the last key should match it)
};
const char* ToString(PathEnd end);  // "hold", "loop"

struct PhysicsBodyDesc {
  std::string name;  // the obstacle's name in the collision world; need not be unique
  MotionType motion = MotionType::kDynamic;
  BodyShape shape;  // kMesh only for static bodies
  // kg, > 0 for dynamic bodies; a kinematic body needs one to become
  // dynamic (0: it cannot). Ignored for static bodies.
  double mass = 1;
  BodyMaterial material;
  Eigen::Isometry3d pose_ws = Eigen::Isometry3d::Identity();
  // Initial velocities of dynamic bodies, world, m/s and rad/s.
  Eigen::Vector3d linear_velocity_ws = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_ws = Eigen::Vector3d::Zero();
  // Kinematic bodies: a path the body follows on its own (positions
  // linear between keys, rotations slerped); pose_ws is ignored then.
  // Empty: the game moves it. At least two keys.
  std::vector<PathKey> path;
  PathEnd path_end = PathEnd::kHold;
};


struct [[nodiscard]] AddPhysicsBodyResult {
  PhysicsStatus status = PhysicsStatus::kInvalidInput;
  PhysicsBodyId id;
  ObstacleId obstacle;  // the body in the collision world
  bool ok() const { return status == PhysicsStatus::kOk; }
};

struct PhysicsSettings {
  Eigen::Vector3d gravity_ws = Eigen::Vector3d(0, -9.81, 0);  // m/s^2
  double fixed_dt = 1.0 / 240.0;  // s, in (0, 0.1]: the simulation's step
  int max_substeps = 16;          // per Step, >= 1: more is dropped
  int solver_iterations = 10;     // sequential impulse iterations, >= 1
  // Bodies at rest for a while sleep (Bullet's deactivation) until touched.
  bool sleeping = true;
  // The collision world's obstacles (and the characters' parts) as colliders.
  BodyMaterial environment;
  BodyMaterial characters;
  int max_character_contacts = 256;  // capacity of CharacterContacts(), >= 0
};

// What one Step did.
struct [[nodiscard]] StepResult {
  PhysicsStatus status = PhysicsStatus::kOk;  // kInvalidInput: dt not finite or < 0
  int substeps = 0;      // fixed steps run
  double dropped = 0;    // s of dt not simulated (beyond max_substeps)
  double remainder = 0;  // s carried to the next Step, in [0, fixed_dt)
};

// A contact of a character's part with a body during the last Step, summed
// over its substeps: one entry per (character, part, body).
struct CharacterContact {
  CharacterBodyId character;
  int part = -1;     // the character's part (CollisionWorld::PartName)
  PhysicsBodyId body;
  double impulse = 0;  // normal impulse the part gave the body, N s, >= 0
  // Where they touched last (on the body) and the normal from the part toward the body.
  Eigen::Vector3d point_ws = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_ws = Eigen::Vector3d::UnitY();
};

struct BodyState {
  MotionType motion = MotionType::kStatic;
  Eigen::Isometry3d pose_ws = Eigen::Isometry3d::Identity();
  Eigen::Vector3d linear_velocity_ws = Eigen::Vector3d::Zero();   // of the body frame's origin, m/s
  Eigen::Vector3d angular_velocity_ws = Eigen::Vector3d::Zero();  // rad/s
  bool sleeping = false;  // at rest, not simulated until something wakes it
};

class PhysicsWorld {
 public:
  // Takes in the collision world's obstacles and character bodies, and the
  // ones added later. REACH_ASSERT: valid settings (ValidSettings), no other
  // physics world over `collision`.
  explicit PhysicsWorld(CollisionWorld& collision, const PhysicsSettings& settings = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  static bool ValidSettings(const PhysicsSettings& settings);

  // Bodies (allocate).
  AddPhysicsBodyResult AddBody(const PhysicsBodyDesc& desc);
  PhysicsStatus RemoveBody(PhysicsBodyId id);
  bool Contains(PhysicsBodyId id) const;
  int BodyCount() const;
  // The live bodies, in slot order. Invalidated by AddBody and RemoveBody.
  std::span<const PhysicsBodyId> Bodies() const;

  // Moving (allocate nothing). SetTransform puts a kinematic or dynamic body
  // there at once, with zero velocity (a teleport: it pushes nothing).
  // SetKinematicTarget moves a kinematic body there over the next Step that
  // runs a substep, at constant velocity (it pushes what it meets); it also
  // stops the body's path. SetVelocity sets a dynamic body's velocities.
  PhysicsStatus SetTransform(PhysicsBodyId id, const Eigen::Isometry3d& pose_ws);
  PhysicsStatus SetKinematicTarget(PhysicsBodyId id, const Eigen::Isometry3d& pose_ws);
  PhysicsStatus SetVelocity(PhysicsBodyId id, const Eigen::Vector3d& linear_ws,
                            const Eigen::Vector3d& angular_ws);
  // Kinematic <-> dynamic (a body grasped, then released): the body keeps
  // its pose; a dynamic body starts with the given velocities, a kinematic
  // one stays until moved. Static bodies stay static, meshes too
  // (kWrongMotion); a body without mass cannot be dynamic (kInvalidInput).
  PhysicsStatus SetMotionType(PhysicsBodyId id, MotionType motion,
                              const Eigen::Vector3d& linear_ws = Eigen::Vector3d::Zero(),
                              const Eigen::Vector3d& angular_ws = Eigen::Vector3d::Zero());
  // The character's parts jump to their current pose at the next Step
  // instead of moving there (after placing a character elsewhere).
  PhysicsStatus TeleportCharacter(CharacterBodyId character);

  // Reading (allocate nothing).
  PhysicsStatus GetState(PhysicsBodyId id, BodyState* out) const;
  ObstacleId Obstacle(PhysicsBodyId id) const;       // invalid when stale
  std::string_view Name(PhysicsBodyId id) const;     // empty when stale
  PhysicsBodyId FindBody(ObstacleId obstacle) const;  // invalid when not a body's
  double mass(PhysicsBodyId id) const;               // kg; 0 when stale or static

  // Advances the simulation by dt (s, >= 0): whole substeps of fixed_dt, the
  // remainder carried. Kinematic bodies move to their targets or along their
  // paths, characters' parts from where they were to their current pose;
  // then every moved body's obstacle is set in the collision world.
  StepResult Step(double dt);
  // The simulated time, s: substeps run so far times fixed_dt.
  double time() const;
  // Contacts of characters' parts with bodies during the last Step, in a
  // deterministic order; at most settings.max_character_contacts (the rest
  // are counted in dropped_character_contacts()).
  std::span<const CharacterContact> CharacterContacts() const;
  int dropped_character_contacts() const;

  // A hash of every body's motion type, pose and velocities (bit for bit),
  // in slot order: equal hashes mean identical states.
  uint64_t HashBodies() const;

  const PhysicsSettings& settings() const;
  CollisionWorld& collision();
  const CollisionWorld& collision() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Why AddBody would refuse `desc`, without a world of one's own (a loader's
// check): kOk, or the status AddBody gives.
PhysicsStatus CheckBodyDesc(const PhysicsBodyDesc& desc);

// The convex hull a hull body (or a CollisionWorld hull) collides with, as
// triangles wound outward (for drawing): its vertices among `points` (at
// most 64 kept, as AddHull keeps them) and three indices per triangle.
// False when the points have no volume.
bool HullMesh(std::span<const Eigen::Vector3d> points, std::vector<Eigen::Vector3d>* vertices,
              std::vector<int>* indices);

// Where a path puts its body at time t (s): before the first key at the
// first, then linear in position and slerped in rotation between keys, then
// per `end`. Identity for an empty path.
Eigen::Isometry3d EvaluatePath(std::span<const PathKey> path, PathEnd end, double t);
// Why a path cannot be followed, or nullptr: fewer than two keys, times not
// finite, negative or not increasing, non-rigid poses.
const char* CheckPath(std::span<const PathKey> path);

}  // namespace reach
