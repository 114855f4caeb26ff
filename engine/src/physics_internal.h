// The physics world's data: Bullet's dynamics world, the bodies' slots, and
// the mirrors of the collision world's environment and characters. Shared
// by physics_world.cc (bodies, moves, queries), physics_step.cc (stepping,
// contacts) and physics_mirror.cc (the collision world's listener).
// Internal to engine/src.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <btBulletDynamicsCommon.h>

#include "collision_internal.h"
#include "physics_shapes.h"
#include "reach/engine/physics_world.h"

namespace reach::physics_detail {

// What a Bullet object stands for (its user index); user index 2 and 3 say
// which: a body's slot, or a character's body id and part.
enum Role : int { kRoleEnvironment = 1, kRoleCharacter = 2, kRoleBody = 3 };

// Broadphase pairs: only those with a body. The environment and the
// characters' parts are never moved by the simulation, so their pairs with
// each other are never needed.
class PairFilter final : public btOverlapFilterCallback {
 public:
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override;
};

struct BodySlot;

// What DynamicsWorld's island pass asks of its owner, around Bullet's.
class IslandHooks {
 public:
  virtual void BeforeIslands() = 0;
  virtual void AfterIslands() = 0;

 protected:
  ~IslandHooks() = default;
};

// Bullet's dynamics world with its owner's hooks around the island pass
// (solveConstraints: islands built, sleeping ones skipped, the rest solved),
// between the narrow phase and the integration of each substep.
class DynamicsWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  IslandHooks* hooks = nullptr;

 protected:
  void solveConstraints(btContactSolverInfo& info) override;
};

// No narrow phase between two static or kinematic objects (a held body and
// the table, a character and a kinematic obstacle): nothing would respond.
// Nor between a character's part and a body whose obstacle the collision
// world's filter skips for that part (CollisionWorld::SetObstaclePairEnabled:
// a hand on the object it takes does not push it).
class Dispatcher final : public btCollisionDispatcher {
 public:
  explicit Dispatcher(btCollisionConfiguration* config) : btCollisionDispatcher(config) {}
  bool needsCollision(const btCollisionObject* a, const btCollisionObject* b) override;
  const CollisionWorld* collision = nullptr;
  const std::vector<BodySlot>* slots = nullptr;
};

struct BodySlot {
  uint32_t generation = 0;  // of the body in the slot, or of the last one
  bool live = false;
  std::string name;
  MotionType motion = MotionType::kStatic;
  BodyShape shape;      // as given, points and indices dropped
  double mass = 0;      // kg, as given (0: it cannot become dynamic)
  BodyMaterial material;
  MassFrame frame;                      // the simulation's frame in the body frame
  Eigen::Isometry3d body_in_com = Eigen::Isometry3d::Identity();
  std::unique_ptr<btCollisionShape> shape_bt;  // null for meshes: the obstacle's BVH
  std::unique_ptr<btRigidBody> rigid;
  std::unique_ptr<btTriangleInfoMap> edges;  // meshes (SmoothInternalEdges)
  ObstacleId obstacle;
  Eigen::Isometry3d mesh_pose = Eigen::Isometry3d::Identity();  // meshes: their vertices are baked
  // Kinematic motion for the next Step: a target, or a path.
  bool has_target = false;
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity();  // where this Step's move starts
  std::vector<PathKey> path;
  PathEnd path_end = PathEnd::kHold;
  bool on_path = false;
  bool placed = false;  // kinematic: put somewhere (PlaceRigid) since the last Step
  bool moving = false;  // kinematic: moves in this Step (a path, a target, placed)
};

struct EnvironmentMirror {
  ObstacleId obstacle;
  std::unique_ptr<btRigidBody> rigid;  // static; the obstacle's shape
  // Meshes: the angles at their edges, so that what slides or rests across
  // two triangles of a flat face meets no edge between them.
  std::unique_ptr<btTriangleInfoMap> edges;
};

struct PartMirror {
  int part = -1;
  std::unique_ptr<btRigidBody> rigid;  // kinematic; the part's shape
  btTransform previous = btTransform::getIdentity();  // at the end of the last Step
  btTransform current = btTransform::getIdentity();   // where this Step takes it: its pose now
  bool moving = false;  // this Step takes it somewhere (or teleports it)
};

struct CharacterMirror {
  CharacterBodyId id;
  std::vector<PartMirror> parts;
  bool teleport = true;  // the next Step starts at the current pose
};

btTransform ToBt(const Eigen::Isometry3d& t);
Eigen::Isometry3d ToEigen(const btTransform& t);
inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
// Between two transforms: origins linear, rotations slerped, s in [0, 1].
btTransform Interpolate(const btTransform& a, const btTransform& b, double s);
void SetMaterial(const BodyMaterial& m, btCollisionObject* object);
// Gives a mesh collider its internal edges (the callback that corrects
// contact normals there is installed by the physics world). Returns the map
// the mesh shape points to; reset the shape's pointer before freeing it.
void InstallEdgeCallback();
std::unique_ptr<btTriangleInfoMap> SmoothInternalEdges(btBvhTriangleMeshShape* mesh,
                                                       btCollisionObject* object);

}  // namespace reach::physics_detail

namespace reach {

struct PhysicsWorld::Impl final : collision_detail::CollisionListener, physics_detail::IslandHooks {
  Impl(CollisionWorld& collision, const PhysicsSettings& settings);
  ~Impl();

  CollisionWorld* collision = nullptr;
  collision_detail::Access::Impl* collision_impl = nullptr;
  PhysicsSettings settings;

  btDefaultCollisionConfiguration config;
  physics_detail::Dispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  physics_detail::DynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &config};
  physics_detail::PairFilter pair_filter;

  std::vector<physics_detail::BodySlot> slots;
  std::vector<uint32_t> free_slots;
  std::vector<PhysicsBodyId> live;         // in slot order
  std::vector<int32_t> slot_of_obstacle;   // by obstacle id; -1: not a body's
  std::vector<physics_detail::EnvironmentMirror> environment;
  std::vector<physics_detail::CharacterMirror> characters;

  double accumulator = 0;  // s not yet simulated
  int64_t substeps = 0;
  std::vector<CharacterContact> contacts;  // capacity max_character_contacts
  int dropped_contacts = 0;
  // Set while the physics world itself adds, moves or removes obstacles: the
  // listener calls that follow are its own.
  bool own_change = false;

  // Bodies.
  bool MakeShape(const PhysicsBodyDesc& desc, const collision_detail::Obstacle& ob,
                 physics_detail::BodySlot* slot);
  void MakeRigid(const PhysicsBodyDesc& desc, const collision_detail::Obstacle& ob,
                 const Eigen::Isometry3d& pose, physics_detail::BodySlot* slot);
  PhysicsBodyId Insert(physics_detail::BodySlot slot);
  physics_detail::BodySlot* Find(PhysicsBodyId id);
  const physics_detail::BodySlot* Find(PhysicsBodyId id) const;
  Eigen::Isometry3d PoseOf(const physics_detail::BodySlot& slot) const;
  void PlaceRigid(physics_detail::BodySlot& slot, const Eigen::Isometry3d& pose_ws);
  void SyncObstacle(const physics_detail::BodySlot& slot);
  void DropBody(uint32_t index);  // removes the rigid body; the obstacle is the caller's

  // Stepping (physics_step.cc).
  void MoveKinematic(int substep, int count);  // and the sleeping bodies' boxes kept (KeepBox)
  void KeepBox(btCollisionObject& object);
  void GatherContacts();
  // Kinematic objects that stay where they are this Step sleep (Bullet
  // wakes what an awake kinematic object's box overlaps, every substep).
  void SetKinematicSleep();
  template <typename F>
  void ForEachKinematic(F&& f);
  void BeforeIslands() override;
  void AfterIslands() override;

  // The collision world's listener (physics_mirror.cc).
  void ObstacleAdded(const collision_detail::Obstacle& obstacle) override;
  void ObstacleMoved(const collision_detail::Obstacle& obstacle) override;
  void ObstacleRemoved(const collision_detail::Obstacle& obstacle) override;
  void BodyAdded(CharacterBodyId id, const collision_detail::Body& body) override;
  void BodyRemoved(CharacterBodyId id, const collision_detail::Body& body) override;
  physics_detail::CharacterMirror* FindCharacter(CharacterBodyId id);
  void WakeBodies();  // every dynamic body: the environment changed
};

}  // namespace reach
