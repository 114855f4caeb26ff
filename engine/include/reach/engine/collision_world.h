// The collision world of reach::engine: a static environment (triangle meshes
// and primitives) and the characters' body parts (capsules or convex hulls
// attached to bones), queried by the swivel search as its validity predicate
// (paper "Automatic Swivel Angle Determination") and by the body posture
// correction (paper "Body Control": lower u until no collision is reported).
//
// Everything is in world space unless a name says otherwise (_ms: model
// space, bone frame: a bone's own frame). Bones are indices into a parent
// array (-1 for a root); body parts are indices into the parts a body was
// added with. Bullet (float64 build) does the work behind a pimpl.
//
// Contacts: a pair is in contact when its distance is at most
// QueryOptions::clearance + kContactTolerance, so touching counts. Each
// contact reports the deepest penetration of its pair (>= 0, 0 when touching
// or merely within the clearance): between solids (parts, primitives) the
// depth that separates them (closed form for capsules, Bullet's EPA
// otherwise; a pair EPA cannot resolve counts as touching, so the predicate
// never misses a collision); against a mesh, a surface, the depth below its
// nearest triangle (capsule radius minus the axis' distance to it; radius
// plus the shortest way out through the triangle's plane when the axis
// crosses it).
//
// Moving obstacles: boxes, spheres, capsules and hulls move with
// SetObstacleTransform (the physics world moves its bodies' obstacles so each
// tick); meshes stay where they were added. An obstacle can be attached to a
// body, which then carries it as one of its parts (a held object).
//
// Threads: queries are const and keep their scratch on the stack. Any number
// of queries may run at once, together with SetBoneTransforms on bodies that
// no running query reads (each query reads only its own body: characters do
// not collide with each other). Adding, moving or removing obstacles or
// bodies, attaching, and changing pair filters need exclusive access.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reach {

namespace collision_detail {
struct Access;
}

enum class [[nodiscard]] CollisionStatus : uint8_t {
  kOk,
  kInvalidInput,     // NaN/Inf, past kMaxCollisionCoordinate, non-rigid transform,
                     // non-positive size, bad option
  kEmptyMesh,        // no vertices, no triangles, or only degenerate triangles
  kIndexOutOfRange,  // triangle vertex, bone or part index outside its array
  kInvalidSkeleton,  // parent index out of range or cyclic; rest pose of wrong size
  kDegenerateHull,   // hull points all (nearly) coplanar: no volume
  kTooManyParts,     // more than kMaxBodyParts parts on one body
  kUnknownId,        // obstacle or body id not (or no longer) in this world
  kNotMovable,       // a mesh obstacle: it stays where it was added
};
// "ok", "invalid_input", "empty_mesh", "index_out_of_range", "invalid_skeleton",
// "degenerate_hull", "too_many_parts", "unknown_id", "not_movable".
const char* ToString(CollisionStatus status);

// Ids are never reused within a world; a default id is invalid.
struct ObstacleId {
  uint32_t value = 0;
  bool valid() const { return value != 0; }
  friend bool operator==(ObstacleId, ObstacleId) = default;
};
struct CharacterBodyId {
  uint32_t value = 0;
  bool valid() const { return value != 0; }
  friend bool operator==(CharacterBodyId, CharacterBodyId) = default;
};

// Distances within this of the contact threshold count as contact, m.
inline constexpr double kContactTolerance = 1e-9;
// Every position, point coordinate and size given to the world (poses'
// translations, vertices, hull points, radii, half extents, clearances)
// lies within +-kMaxCollisionCoordinate m; past it is kInvalidInput. Finite
// values far past it overflow the distance arithmetic (a capsule of radius
// 1e308 meets anything at a NaN point); within it double precision keeps
// well under a micrometre.
inline constexpr double kMaxCollisionCoordinate = 1e6;
// Queries keep per-part scratch on the stack, hence a bound on parts per body.
inline constexpr int kMaxBodyParts = 64;

// ---------------------------------------------------------------------------
// Body parts

enum class PartShape : uint8_t { kCapsule, kHull };

struct BodyPartDesc {
  std::string name;  // reported in contacts; need not be unique
  int bone = -1;     // the bone it moves with
  PartShape shape = PartShape::kCapsule;
  // kCapsule: the segment a-b (bone frame, m; a == b gives a sphere) swept by
  // `radius` (m, > 0).
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0;
  // kHull: the convex hull of these points (bone frame, m); it needs volume.
  // More than 64 points are reduced to their support points in Bullet's 42
  // sample directions (btShapeHull): an inner approximation.
  std::vector<Eigen::Vector3d> hull_points;
};

// Which self pairs are tested. Two parts on the same bone are never tested.
struct SelfCollisionFilter {
  // Parts are "adjacent", and not tested, when the skeleton path between
  // their bones passes fewer than `adjacent_hops` bones that carry parts.
  // 1 (default) excludes parent-child pairs, counting bones without parts as
  // transparent (forearm - twist bone - upper arm, thighs under a bare hip
  // bone), but tests grandparent pairs: a hand can hit its own shoulder, and
  // chains of short bones whose grandparents overlap (spine) are caught by
  // the rest-pose rule below. 0 disables the rule, 2 also excludes
  // grandparents and siblings.
  int adjacent_hops = 1;
  // Pairs within `rest_clearance` (m) of each other in the rest pose are not
  // tested: they touch by construction, not by posture.
  bool exclude_rest_overlaps = true;
  double rest_clearance = 0.0;
  // Pairs of part names never tested (kDisabledByUser): parts that may
  // touch by design, such as a rigid pony tail against the upper back, or a
  // prop the rig carries. Every part of a name counts; a name that matches
  // no part makes AddBody fail with kInvalidInput.
  std::vector<std::pair<std::string, std::string>> ignored_pairs;
};

// Why a self pair is or is not tested (CollisionWorld::SelfPair).
enum class SelfPairState : uint8_t {
  kTested,
  kSameBone,
  kAdjacent,
  kRestOverlap,
  kDisabledByUser,
};
// "tested", "same_bone", "adjacent", "rest_overlap", "disabled_by_user".
const char* ToString(SelfPairState state);

// Capsules fitted from the skeleton alone. Each bone with a non-zero length
// gets a capsule from its joint toward its child joint (toward the centroid
// of its children when it has several), of radius `radius_fraction` times
// that length (or radii[bone] when given and > 0), clamped to
// [min_radius, max_radius]; the segment is inset by the radius at both ends
// so that the capsule spans joint to child joint exactly (a segment shorter
// than two radii collapses to a sphere at its middle). A leaf bone continues
// its parent's direction for `leaf_length_fraction` times the parent's
// length (0 gives leaves no part).
struct SkeletonCapsuleFit {
  double radius_fraction = 0.15;
  double min_radius = 0.01;  // m
  double max_radius = 0.25;  // m
  double min_length = 1e-3;  // m: shorter bones get no part
  double leaf_length_fraction = 0.6;
  std::span<const double> radii = {};  // optional, one per bone, m
};

// One part per fitted bone, named after it ("bone<i>" when names are empty).
// Empty when the skeleton is invalid (see CollisionWorld::AddBody).
std::vector<BodyPartDesc> FitCapsulesFromSkeleton(std::span<const int> parents,
                                                  std::span<const Eigen::Isometry3d> rest_ms,
                                                  std::span<const std::string> bone_names,
                                                  const SkeletonCapsuleFit& fit = {});

// Skin influences of one vertex (glTF JOINTS_0/WEIGHTS_0 style); unused
// slots have bone -1 or weight 0.
struct VertexInfluences {
  int bones[4] = {-1, -1, -1, -1};
  double weights[4] = {0, 0, 0, 0};
};

// Parts fitted from a skinned mesh in its rest (bind) pose. Each vertex
// belongs to the bone with its largest weight (weights within 1e-6 of each
// other: the higher bone index, farther from the root). For a bone with at least
// `min_vertices` vertices: the axis runs along the bone (toward its only
// child; for leaves and bones with several children along the vertices'
// principal direction) through the vertices' centroid; the radius is the
// `radius_percentile` quantile of the vertices' distances to that axis; the
// segment covers the [extent_percentile, 1 - extent_percentile] quantiles of
// their positions along it, inset by the radius. With `hulls`, each part is
// instead the convex hull of those vertices.
struct MeshPartFit {
  double radius_percentile = 0.9;
  double extent_percentile = 0.02;
  int min_vertices = 8;
  bool hulls = false;
};

// Empty when the input is invalid (skeleton, sizes, NaN, bone out of range).
std::vector<BodyPartDesc> FitPartsFromMesh(std::span<const int> parents,
                                           std::span<const Eigen::Isometry3d> rest_ms,
                                           std::span<const std::string> bone_names,
                                           std::span<const Eigen::Vector3d> vertices_ms,
                                           std::span<const VertexInfluences> influences,
                                           const MeshPartFit& fit = {});

// ---------------------------------------------------------------------------
// Queries

struct QueryOptions {
  bool environment = true;  // test parts against obstacles
  bool self = true;         // test the body's tested self pairs
  double clearance = 0.0;   // m, >= 0: closer than this counts as contact
  // Return at the first contact found (the validity predicate needs no
  // more); its depth is then that of the first feature found, not the
  // deepest. A query also stops when `out` is full.
  bool first_contact_only = false;
};

struct Contact {
  std::string_view part;   // the body part (a moved one, for QueryParts)
  std::string_view other;  // the obstacle's name, or the other part's name
  int part_index = -1;
  int bone = -1;           // the bone that carries the part
  int other_part = -1;     // self contacts: the other part's index; else -1
  ObstacleId obstacle;     // environment contacts: the obstacle; else invalid
  double depth = 0;        // penetration, m, >= 0
  // On the other's surface, and the unit normal from the other toward the
  // part. A part swallowed whole by a closed mesh has no nearest surface
  // here: point is a point of the part, normal +y.
  Eigen::Vector3d point_ws = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_ws = Eigen::Vector3d::UnitY();
  bool self() const { return other_part >= 0; }
};
// The names stay valid while the obstacle or body they name exists.

struct [[nodiscard]] CollisionReport {
  CollisionStatus status = CollisionStatus::kOk;
  bool collides = false;   // some pair is in contact (only with status kOk)
  int contact_count = 0;   // contacts written to `out`
  // Stopped at a contact before testing every pair (`out` full, or
  // first_contact_only): more contacts may exist.
  bool truncated = false;
  bool free() const { return status == CollisionStatus::kOk && !collides; }
};

// A candidate world transform for one bone (e.g. upper arm, forearm, hand for
// one swivel angle).
struct BonePlacement {
  int bone = -1;
  Eigen::Isometry3d bone_ws = Eigen::Isometry3d::Identity();
};

struct [[nodiscard]] AddObstacleResult {
  CollisionStatus status = CollisionStatus::kInvalidInput;
  ObstacleId id;
  int triangles = 0;             // triangles kept (meshes)
  int degenerate_triangles = 0;  // zero-area triangles dropped (meshes)
  bool ok() const { return status == CollisionStatus::kOk; }
};

struct [[nodiscard]] AddBodyResult {
  CollisionStatus status = CollisionStatus::kInvalidInput;
  CharacterBodyId id;
  int tested_pairs = 0;  // self pairs the filter leaves to test
  bool ok() const { return status == CollisionStatus::kOk; }
};

struct [[nodiscard]] AttachResult {
  CollisionStatus status = CollisionStatus::kInvalidInput;
  int part = -1;  // the body's part slot that carries the obstacle
  bool ok() const { return status == CollisionStatus::kOk; }
};

struct MeshOptions {
  // The mesh bounds solids (every edge shared by two triangles, possibly
  // duplicated vertices): a part entirely inside it, touching no triangle,
  // is in contact too (its depth is then its radius or, for hulls, 0, a
  // lower bound). Open meshes are surfaces.
  bool closed = false;
};

// Owns its Bullet shapes and BVHs. Movable; a moved-from world may only be
// destroyed or assigned to.
class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // Obstacles. Sizes in m, > 0. The box is centred on pose_ws with the given
  // half extents along its axes; the capsule's segment runs along pose_ws's
  // z axis from -half_length to +half_length (half_length >= 0).
  AddObstacleResult AddBox(std::string name, const Eigen::Isometry3d& pose_ws,
                           const Eigen::Vector3d& half_extents);
  AddObstacleResult AddSphere(std::string name, const Eigen::Vector3d& center_ws, double radius);
  AddObstacleResult AddCapsule(std::string name, const Eigen::Isometry3d& pose_ws, double radius,
                               double half_length);
  // The convex hull of `points` (pose_ws frame, m); it needs volume. More
  // than 64 points are reduced as a body part's hull is.
  AddObstacleResult AddHull(std::string name, const Eigen::Isometry3d& pose_ws,
                            std::span<const Eigen::Vector3d> points);
  // A static triangle mesh: vertices in the pose_ws frame, three vertex
  // indices per triangle. Zero-area triangles are dropped and counted.
  AddObstacleResult AddMesh(std::string name, const Eigen::Isometry3d& pose_ws,
                            std::span<const Eigen::Vector3d> vertices,
                            std::span<const int> indices, const MeshOptions& options = {});
  CollisionStatus RemoveObstacle(ObstacleId id);

  // Moves a box, sphere, capsule or hull obstacle (a sphere keeps the
  // rotation for GetObstacleTransform); meshes give kNotMovable. Allocates
  // nothing.
  CollisionStatus SetObstacleTransform(ObstacleId id, const Eigen::Isometry3d& pose_ws);
  // The pose an obstacle was added or last moved with.
  CollisionStatus GetObstacleTransform(ObstacleId id, Eigen::Isometry3d* pose_ws) const;

  int ObstacleCount() const;  // obstacles present
  int TriangleCount() const;  // triangles over all mesh obstacles
  std::string_view ObstacleName(ObstacleId id) const;  // empty when unknown

  // A character's body. `rest_ms` is the rest pose (one bone transform per
  // entry of `parents`), used by the self-collision filter and as the
  // initial bone transforms (model space = world space until set).
  AddBodyResult AddBody(std::span<const int> parents, std::span<const Eigen::Isometry3d> rest_ms,
                        std::span<const BodyPartDesc> parts, const SelfCollisionFilter& filter = {});
  CollisionStatus RemoveBody(CharacterBodyId id);

  int PartCount(CharacterBodyId id) const;  // part slots, attachments' too; 0 when unknown
  std::string_view PartName(CharacterBodyId id, int part) const;
  int PartBone(CharacterBodyId id, int part) const;  // the bone that carries it, or -1
  int FindPart(CharacterBodyId id, std::string_view name) const;  // first match, or -1
  // kDisabledByUser also for an unknown body or part.
  SelfPairState SelfPair(CharacterBodyId id, int part_a, int part_b) const;
  // Tests (enabled) or stops testing a self pair, overriding the filter
  // (same-bone pairs are never tested).
  CollisionStatus SetSelfPairEnabled(CharacterBodyId id, int part_a, int part_b, bool enabled);

  // Whether `part` of the body (-1: every part) is tested against the
  // obstacle; all are by default. Off, for example, for the hand that
  // reaches into an object it is about to grasp. The first filter of an
  // obstacle for a body allocates; later changes do not.
  CollisionStatus SetObstaclePairEnabled(CharacterBodyId id, int part, ObstacleId obstacle,
                                         bool enabled);
  bool ObstaclePairEnabled(CharacterBodyId id, int part, ObstacleId obstacle) const;

  // The obstacle (not a mesh) becomes a part of the body carried by `bone`,
  // the obstacle's frame at `obstacle_in_bone` in the bone's: a held object.
  // Queries move it with the bone, test it against the other obstacles and
  // against the body's parts except those on its bone and those the body's
  // filter counts as adjacent (SetSelfPairEnabled overrides), and no longer
  // test the body against the obstacle itself. Other bodies still meet the
  // obstacle where SetObstacleTransform puts it. The part takes a slot after
  // the body's own parts (a detached slot is empty, with no name and no
  // contacts, until an attachment reuses it); its contacts name the
  // obstacle. Removing the obstacle detaches it. Allocates nothing.
  AttachResult AttachObstacle(CharacterBodyId id, ObstacleId obstacle, int bone,
                              const Eigen::Isometry3d& obstacle_in_bone);
  CollisionStatus DetachObstacle(CharacterBodyId id, ObstacleId obstacle);

  // The body's current bone transforms, one per bone: world space, or model
  // space with the model's world transform. On bad input nothing is changed.
  // Allocates nothing.
  CollisionStatus SetBoneTransforms(CharacterBodyId id, std::span<const Eigen::Isometry3d> bones_ws);
  CollisionStatus SetBoneTransforms(CharacterBodyId id, const Eigen::Isometry3d& model_to_world,
                                    std::span<const Eigen::Isometry3d> bones_ms);

  // The parts of the placed bones, and of their descendants (carried rigidly
  // with their nearest placed ancestor), at their new transforms, against
  // the environment and against the body's other parts at their current
  // transforms (and each other), as far as the filter allows. Nothing is
  // stored. Allocates nothing.
  CollisionReport QueryParts(CharacterBodyId id, std::span<const BonePlacement> placements,
                             std::span<Contact> out, const QueryOptions& options = {}) const;
  // All parts at their current transforms against the environment, and all
  // tested self pairs. Allocates nothing.
  CollisionReport QueryBody(CharacterBodyId id, std::span<Contact> out,
                            const QueryOptions& options = {}) const;

 private:
  friend struct collision_detail::Access;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reach
