// Export of what a scene produces: the motion as BVH (Blender, MotionBuilder
// and assimp read it) or glTF 2.0, and a per-frame report as CSV.
// recorder.h plays a scene and hands what it records to these.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reach/engine/reach.h"
#include "reach/engine/skeleton.h"
#include "reach/engine/transform.h"
#include "reach/scene/asset_import.h"
#include "reach/scene/scene.h"

namespace reach {

// The frame times the exporters write, s: what readers storing floats
// (assimp, Blender) keep apart from 0 and from infinity.
inline constexpr double kMinFrameTime = 1e-6;
inline constexpr double kMaxFrameTime = 1e6;

// A motion: every joint's local transform (as Pose::local) per frame.
struct Motion {
  std::shared_ptr<const Skeleton> skeleton;
  double frame_time = 1.0 / 30;  // s, in [kMinFrameTime, kMaxFrameTime]
  std::vector<std::vector<Transform>> frames;
};

// BVH text of the motion. Each joint is a JOINT with OFFSET = its rest
// translation and channels "Zrotation Xrotation Yrotation" (degrees,
// R = Rz Rx Ry) holding its whole local rotation; the root, and any joint
// whose translation moves during the motion, also gets "Xposition Yposition
// Zposition" first, holding its whole local translation, and OFFSET 0 0 0:
// readers that add the OFFSET to the position channels (three.js) and
// readers that replace it by them (Blender, assimp) then agree on every
// frame. (The rest skeleton the OFFSETs draw has such a joint at its
// parent's origin.) Lengths are multiplied by `scale` (1: metres). A leaf
// joint named "EndSite_<parent>" (assimp's name for a BVH end site) is
// written as its parent's End Site; other leaves get an End Site along their
// bone. Spaces in joint names become '_' (BVH names are single words).
// Throws std::invalid_argument for a motion without frames, with frames of
// the wrong size, a frame time outside [kMinFrameTime, kMaxFrameTime], a
// scale that is not finite and > 0, a translation not finite once scaled,
// or a rotation that is not a unit quaternion.
std::string WriteBvh(const Motion& motion, double scale = 1.0);
void SaveBvh(const Motion& motion, const std::string& path, double scale = 1.0);  // + std::runtime_error

// A static mesh beside the character in a glTF file: an obstacle of the
// scene, already in world space.
struct GltfProp {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;  // world, m
  std::vector<Eigen::Vector3d> normals;   // one per vertex, or none (faceted)
  std::vector<int> indices;               // three per triangle
  Eigen::Vector4d base_color = Eigen::Vector4d(0.6, 0.6, 0.6, 1);  // linear RGBA
  // A prop that moves: its pose in the world at each frame of the motion
  // (vertices and normals are then in its own frame), animated on its node.
  // Empty: static, vertices in the world.
  std::vector<Eigen::Isometry3d> poses;
  // For the glTF sink (MakeGltfSink): the scene's body (Scene::bodies) whose
  // pose it records into `poses` at every frame of the run; -1: none.
  int body = -1;
};

// glTF 2.0 of the motion and the meshes skinned to it (a character's
// SkinnedMesh list, bound to motion.skeleton), with no extensions:
// - the skeleton as nodes, node j for joint j, its translation and rotation
//   the joint's rest local transform; the root joint is a root node of the
//   scene, and so is each mesh's node (no transform: a skinned mesh follows
//   its joints only);
// - a skin over every joint, with inverse bind matrices (meshes that differ
//   on the bind transform of a joint both use get skins of their own);
//   without meshes the skin is there alone, so that importers still build
//   an armature;
// - per mesh one primitive: POSITION, NORMAL, TEXCOORD_0 (when the mesh has
//   uvs), JOINTS_0 and WEIGHTS_0 (the used influences, weights summing to 1
//   as floats), indices, and a metallic-roughness material with the mesh's
//   base colour (a neutral skin tone when it has none) and its texture when
//   it is a PNG or JPEG file (embedded in the buffer);
// - one animation "motion": one time accessor (key k at k * frame_time s)
//   shared by every channel, linear keys; a translation channel per joint
//   whose translation leaves its rest value, a rotation channel per joint
//   whose rotation does, the root always with both. Values as Pose::local
//   (the recorded roots carry the placement);
// - each prop as a mesh of its own on a root node, with a material of its
//   base colour (double-sided: obstacles' winding is unknown); a moving
//   prop's node has a translation and a rotation channel in "motion".
// Values are stored as floats. The extension picks the container (any
// case): ".glb" one binary file, ".gltf" the JSON with its buffer in
// "<stem>.bin" beside it. A file is written whole or not at all.
// Throws std::invalid_argument for another extension, a motion without
// frames, a frame time outside [kMinFrameTime, kMaxFrameTime], frames of the
// wrong size, values (of the frames or of the skeleton's rest pose) that are
// not finite as floats, key times that are not distinct as floats, a
// skeleton with more than one root, or a mesh or prop whose arrays
// disagree, whose indices or influences point nowhere or whose vertex has no
// weight, or a moving prop without one finite pose per frame; std::runtime_error when the file
// cannot be written (the directory must exist).
void SaveGltf(const Motion& motion, const std::string& path, std::span<const SkinnedMesh> meshes = {},
              std::span<const GltfProp> props = {});
// Throws SaveGltf's std::invalid_argument for a path whose extension it does
// not take, before there is a motion to write.
void CheckGltfPath(const std::string& path);

// One hand in one frame of a run.
struct HandReport {
  bool active = false;  // the hand had a target
  Eigen::Vector3d goal_ws = Eigen::Vector3d::Zero();      // this tick's goal (on the motion)
  Eigen::Vector3d achieved_ws = Eigen::Vector3d::Zero();  // the effector reached
  double error = 0;  // |goal - achieved|, m
  LimbStatus status = LimbStatus::kInvalidInput;
  double swivel = 0;  // rad
  int tests = 0;      // validity tests spent
  bool arrived = false;
};

// One character in one frame of a run.
struct FrameReport {
  double time = 0;  // s, after the tick
  int character = 0;
  ByHand<HandReport> hands;
  double feet_error = 0;  // m: the larger distance of a foot from where p_init had it
  LimbStatus status = LimbStatus::kInvalidInput;
  ReachStage stage = ReachStage::kNone;
  double weight = 0, weight_used = 0;  // u = f_weight(d), and after the collision correction
  int corrections = 0;
  bool body_collides = false;
  double seconds = 0;  // the character's tick, wall time (not deterministic)
};

// The report of the character's last tick.
FrameReport ReportFrame(const World& world, Entity entity, int character, double time);

// CSV, one row per frame and character; header:
//   time,character,status,stage,
//   right_active,right_goal_x,right_goal_y,right_goal_z,right_achieved_x,..,
//   right_error,right_status,right_swivel_deg,right_tests,right_arrived,
//   left_... (the same),
//   feet_error,weight,weight_used,corrections,body_collides,solve_us
// `names` gives the character column (index when empty; a name with a
// comma, quote or line break is quoted as RFC 4180 says).
std::string WriteReportCsv(const std::vector<FrameReport>& report,
                           const std::vector<std::string>& names = {});
void SaveReportCsv(const std::vector<FrameReport>& report, const std::string& path,
                   const std::vector<std::string>& names = {});

// Whether a file can be written at `path` before there is anything to
// write: it is opened for writing (an existing file is left as it is; a new
// one is removed again). Empty when it can, else "cannot write <path>:
// <the system's reason>" (a name too long for the file system, a missing
// directory, no permission, ...).
[[nodiscard]] std::string CheckWritable(const std::string& path);

// `path` for character `name` of a scene with `count` characters: the path
// itself for one, "<stem>_<name><ext>" for several.
std::string CharacterPath(const std::string& path, const std::string& name, int count);

// The file name of frame `frame` for a printf pattern with exactly one
// integer conversion: '%', flags from "-+ 0", a width and a precision of at
// most two digits each, then 'd', 'i' or 'u' (e.g. "shots/f_%04d.png");
// "%%" is a '%'. Throws std::invalid_argument, saying why, for any other
// pattern (the scene loader checks <output frames> with it).
std::string FramePath(const std::string& pattern, int frame);

}  // namespace reach
