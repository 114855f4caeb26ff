// A scene as plain data: the XML file's content, typed and checked, with
// paths and angles as written (variables unexpanded, angles in the scene's
// unit) so that a scene loaded and saved again is the same data.
// LoadScene (scene.h) imports the assets, checks joint names against the
// skeletons and builds the engine objects. docs/scene_format.md describes
// the format; resources/scenes/example.xml is a commented example.
//
// World frame: y up, metres. Character model space: whatever the asset has
// after the import's scale and up-axis conversion (y up then).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reach/engine/physics_world.h"
#include "reach/ik/limb.h"
#include "reach/scene/behavior_desc.h"
#include "reach/scene/load_error.h"

namespace reach {

// The up axis of an asset file; kZ assets are turned (-90 deg about x) so
// that their z becomes the world's y and their -y the world's z.
enum class UpAxis : uint8_t { kY, kZ };
const char* ToString(UpAxis axis);  // "y", "z"

struct RotationDesc {
  enum class Kind : uint8_t {
    kIdentity,
    kEuler,       // (rx, ry, rz) in the scene's unit: R = Rz * Ry * Rx (x applied first)
    kQuaternion,  // (w, x, y, z), unit
  };
  Kind kind = Kind::kIdentity;
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();
  Eigen::Vector4d quaternion = Eigen::Vector4d(1, 0, 0, 0);  // w x y z
  friend bool operator==(const RotationDesc&, const RotationDesc&) = default;
};

struct TransformDesc {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  RotationDesc rotation;
  friend bool operator==(const TransformDesc&, const TransformDesc&) = default;
};

// Limits of a limb in the scene's unit; each one given replaces the
// DefaultLimits(kind) entry.
struct LimbLimitsDesc {
  std::optional<Eigen::Vector2d> base_swing;   // ellipse rx, ry
  std::optional<Eigen::Vector2d> base_twist;   // min, max
  std::optional<Eigen::Vector2d> mid_flexion;  // min, max
  std::optional<Eigen::Vector2d> mid_twist;    // min, max
  std::optional<Eigen::Vector2d> end_swing;    // ellipse rx, ry
  friend bool operator==(const LimbLimitsDesc&, const LimbLimitsDesc&) = default;
};

struct LimbMapDesc {
  LimbKind kind = LimbKind::kRightArm;
  std::string base, mid, end;                 // joint names
  std::optional<Eigen::Vector3d> end_offset;  // end joint frame, m; none: 0
  LimbLimitsDesc limits;
  SourceLocation where;
  friend bool operator==(const LimbMapDesc&, const LimbMapDesc&) = default;
};

// Gives a role (limb_guess.h) a skeleton joint, overriding the guess.
struct JointAliasDesc {
  std::string role;
  std::string joint;
  SourceLocation where;
  friend bool operator==(const JointAliasDesc&, const JointAliasDesc&) = default;
};

enum class PartFit : uint8_t {
  kDefault,   // the built-in character's hand-fitted capsules; kSkeleton for assets
  kSkeleton,  // FitCapsulesFromSkeleton
  kMesh,      // FitPartsFromMesh (skinned assets)
  kNone,      // only the parts listed
};
const char* ToString(PartFit fit);  // "default", "skeleton", "mesh", "none"

struct PartDesc {
  enum class Shape : uint8_t { kCapsule, kHull };
  Shape shape = Shape::kCapsule;
  std::string name;
  std::string bone;  // joint name
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // bone frame, m
  double radius = 0;                                                          // m, > 0
  std::vector<Eigen::Vector3d> points;  // hull, bone frame, m
  SourceLocation where;
  friend bool operator==(const PartDesc&, const PartDesc&) = default;
};

// <ignore a b/>: a self pair never tested, by part names
// (SelfCollisionFilter::ignored_pairs).
struct IgnoredPairDesc {
  std::string a, b;
  SourceLocation where;
  friend bool operator==(const IgnoredPairDesc&, const IgnoredPairDesc&) = default;
};

struct BodyPartsDesc {
  PartFit fit = PartFit::kDefault;
  bool hulls = false;     // kMesh: convex hulls instead of capsules
  int adjacent_hops = 1;  // SelfCollisionFilter
  double rest_clearance = 0;
  std::vector<PartDesc> parts;  // added to the fitted ones
  std::vector<IgnoredPairDesc> ignored;
  SourceLocation where;
  friend bool operator==(const BodyPartsDesc&, const BodyPartsDesc&) = default;
};

// One limb's configuration v0..v6 (limb.h), scene's unit.
struct LimbConfigDesc {
  LimbKind kind = LimbKind::kRightArm;
  Eigen::Matrix<double, 7, 1> values = Eigen::Matrix<double, 7, 1>::Zero();
  SourceLocation where;
  friend bool operator==(const LimbConfigDesc&, const LimbConfigDesc&) = default;
};

// A joint of the initial posture with a type (posture.h), as in behaviors:
// the values of PostureBinding.
struct PostureJointDesc {
  std::string joint;  // skeleton joint or role, ".translation" for root_translation
  JointType type = JointType::kBall;
  std::vector<double> values;
  SourceLocation where;
  friend bool operator==(const PostureJointDesc&, const PostureJointDesc&) = default;
};

struct InitialPostureDesc {
  enum class From : uint8_t {
    kDefault,  // the engine's default initial pose (built-in), the rest pose (assets)
    kRest,     // the asset's rest (bind) pose
    kFrame,    // a frame of the asset's animation (BVH motion)
  };
  // The relaxed standing pose (engine/stance.h: arms down, legs under the
  // hips with soft knees, feet level and at their height) made from it:
  enum class Relax : uint8_t {
    kAuto,    // the arms, and the legs when they stand apart (stance.h LimbsToRelax)
    kAlways,  // all four limbs
    kNever,   // none
  };
  From from = From::kDefault;
  int frame = 0;  // kFrame: 0-based
  std::optional<Relax> relax;  // none: kAuto for kDefault, kNever for kRest and kFrame
  std::vector<LimbConfigDesc> limbs;      // applied next, in order
  std::vector<PostureJointDesc> joints;   // applied last, in order
  SourceLocation where;
  friend bool operator==(const InitialPostureDesc&, const InitialPostureDesc&) = default;
};

struct BehaviorRefDesc {
  LimbKind arm = LimbKind::kRightArm;  // the arm it drives
  std::string file;                    // as written (variables unexpanded); empty when inline
  std::optional<BehaviorDesc> inline_behavior;
  bool mirror = false;  // use the mirror image (behavior_desc.h) of the behavior
  SourceLocation where;
  friend bool operator==(const BehaviorRefDesc&, const BehaviorRefDesc&) = default;
};

inline constexpr const char* kBuiltinDefaultCharacter = "builtin:default";

struct CharacterDesc {
  std::string name;   // unique in the scene
  std::string asset;  // file as written, or kBuiltinDefaultCharacter
  // kBuiltinDefaultCharacter: used instead when the asset file does not
  // exist (a machine without the assimp test models); empty: none.
  std::string fallback;
  double scale = 1;   // asset units to m, > 0
  UpAxis up = UpAxis::kY;
  Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();  // model space after the up conversion
  bool ground = false;  // move the model so that its lowest point is at y = 0
  TransformDesc placement;  // model -> world
  bool guess_limbs = true;  // limbs not listed are guessed from joint names
  std::vector<LimbMapDesc> limbs;
  std::vector<JointAliasDesc> aliases;
  BodyPartsDesc body_parts;
  InitialPostureDesc initial;
  std::vector<BehaviorRefDesc> behaviors;  // at most one per arm
  double right_weight = 0.5;  // two-arm merge handedness (two_arm.h), [0, 1]
  SourceLocation where;
  friend bool operator==(const CharacterDesc&, const CharacterDesc&) = default;
};

struct ObstacleDesc {
  enum class Kind : uint8_t { kBox, kSphere, kCapsule, kMesh };
  Kind kind = Kind::kBox;
  std::string name;
  TransformDesc pose;  // world
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box, m
  double radius = 0;                                       // sphere, capsule, m
  double half_length = 0;                                  // capsule, along its z, m
  std::string file;                                        // mesh, as written
  double scale = 1;                                        // mesh units to m
  UpAxis up = UpAxis::kY;                                  // mesh file's up axis
  bool closed = false;                                     // mesh bounds solids
  SourceLocation where;
  friend bool operator==(const ObstacleDesc&, const ObstacleDesc&) = default;
};

// A key of a kinematic body's path: where it is at `time`.
struct PathKeyDesc {
  double time = 0;  // s since the scene's start, >= 0, increasing
  TransformDesc pose;  // world
  SourceLocation where;
  friend bool operator==(const PathKeyDesc&, const PathKeyDesc&) = default;
};

// A body of the physics world (engine/physics_world.h): one shape, its
// motion, mass, material, pose, velocities and, for a kinematic body, a
// path. Angles (the rotation, the angular velocity) in the scene's unit.
struct BodyDesc {
  std::string name;  // unique among the bodies
  MotionType motion = MotionType::kDynamic;
  BodyShapeKind shape = BodyShapeKind::kBox;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box, m
  double radius = 0;                                       // sphere, capsule, m
  double half_length = 0;                                  // capsule, along its z, m
  std::vector<Eigen::Vector3d> points;                     // hull, body frame, m
  std::string file;                                        // mesh, as written
  double scale = 1;                                        // mesh units to m
  UpAxis up = UpAxis::kY;                                  // mesh file's up axis
  std::optional<double> mass;  // kg; none: 1 for dynamic bodies, 0 for kinematic ones
  double friction = 0.5;       // BodyMaterial's, as its defaults
  double restitution = 0;
  double rolling_friction = 0;
  double linear_damping = 0;
  double angular_damping = 0;
  TransformDesc pose;                                       // world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // scene's unit per s
  std::vector<PathKeyDesc> path;  // kinematic bodies
  PathEnd path_end = PathEnd::kHold;
  // Static bodies: the characters stand on it (a floor): their feet, which
  // the leg IK plants, are not tested against it.
  bool ground = false;
  SourceLocation where, shape_where, path_where;
  friend bool operator==(const BodyDesc&, const BodyDesc&) = default;
};

// The physics world's settings (PhysicsSettings); present when the scene
// gives <physics>.
struct PhysicsDesc {
  Eigen::Vector3d gravity = Eigen::Vector3d(0, -9.81, 0);  // m/s^2
  double rate = 240;         // fixed steps per second
  int max_substeps = 16;     // per frame
  int solver_iterations = 10;
  bool sleeping = true;
  double friction = 0.5;     // of the obstacles (and the characters)
  double restitution = 0;
  SourceLocation where;
  friend bool operator==(const PhysicsDesc&, const PhysicsDesc&) = default;
};

// One task of one hand. A reach: from wherever the hand is at `start`, to
// the target along the bell-shaped straight path (ik/reach_motion.h) in
// `duration` seconds (none: Fitts' law), then held for `hold` seconds (none:
// until the hand's next task; then it stays). A reach with a `body` goes to
// a grasp frame on that body (position and orientation in the body's frame)
// and follows the body (HandTarget::body): no duration, and the hold counts
// from when the hand first gets there. A grasp is such a reach that takes the
// body once the hand is there (physics_tick.h Grasp); a place is a reach that
// carries the held body and lets it go once there; a release lets go where
// the hand is (no target: position, orientation, duration and hold unused).
struct TaskDesc {
  enum class Kind : uint8_t { kReach, kGrasp, kPlace, kRelease };
  Kind kind = Kind::kReach;
  std::string character;
  LimbKind hand = LimbKind::kRightArm;  // kRightArm or kLeftArm
  std::string body;  // kReach (optional), kGrasp: the body the target is on
  enum class Space : uint8_t { kWorld, kCharacter };  // kCharacter: the placement's frame
  Space space = Space::kWorld;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  std::optional<RotationDesc> orientation;             // hand orientation; none: position only
  double start = 0;                                    // s, >= 0
  std::optional<double> duration;                      // s, > 0
  std::optional<double> hold;                          // s, >= 0
  SourceLocation where;
  friend bool operator==(const TaskDesc&, const TaskDesc&) = default;
};

struct CameraDesc {
  Eigen::Vector3d eye = Eigen::Vector3d(0, 1.5, 3.5);
  Eigen::Vector3d target = Eigen::Vector3d(0, 1.0, 0);
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  double fov = 45;  // vertical, scene's unit
  SourceLocation where;
  friend bool operator==(const CameraDesc&, const CameraDesc&) = default;
};

// What the demos write; paths as written, relative to the working directory.
struct OutputDesc {
  int width = 960, height = 540;  // pixels, > 0
  double fps = 30;                // frames per second, > 0
  std::optional<double> duration;  // s; none: until the last task ends
  // The files the run writes besides the output directory's, by export
  // format (FileFormat::name in reach/scene/recorder.h: "bvh", "csv",
  // "gltf"), paths as written.
  std::map<std::string, std::string> files;
  std::string frames;  // PNG frames, a printf pattern; empty: none
  SourceLocation where;
  friend bool operator==(const OutputDesc&, const OutputDesc&) = default;
};

struct VariableDesc {
  std::string name, value;  // value may use earlier variables
  SourceLocation where;
  friend bool operator==(const VariableDesc&, const VariableDesc&) = default;
};

struct SceneDesc {
  int version = 1;
  std::string name;
  AngleUnit angles = AngleUnit::kDegrees;
  std::vector<VariableDesc> variables;
  std::vector<CharacterDesc> characters;
  std::vector<ObstacleDesc> obstacles;
  std::optional<PhysicsDesc> physics;
  std::vector<BodyDesc> bodies;
  std::vector<TaskDesc> tasks;
  std::optional<CameraDesc> camera;
  OutputDesc output;
  SourceLocation where;
  friend bool operator==(const SceneDesc&, const SceneDesc&) = default;
};

}  // namespace reach
