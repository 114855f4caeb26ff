// The physics world as the collision world's listener: its obstacles become
// static colliders (sharing their Bullet shapes), its characters' parts
// kinematic bodies (sharing the parts' shapes), and a body's obstacle that
// the game moves or removes in the collision world moves or goes with it.
#include <algorithm>

#include "physics_internal.h"

namespace reach {

using collision_detail::Body;
using collision_detail::ObstacleKind;
using physics_detail::CharacterMirror;
using physics_detail::EnvironmentMirror;
using physics_detail::PartMirror;

namespace physics_detail {

bool PairFilter::needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const {
  const auto* oa = static_cast<const btCollisionObject*>(a->m_clientObject);
  const auto* ob = static_cast<const btCollisionObject*>(b->m_clientObject);
  return oa->getUserIndex() == kRoleBody || ob->getUserIndex() == kRoleBody;
}

bool Dispatcher::needsCollision(const btCollisionObject* a, const btCollisionObject* b) {
  if (a->isStaticOrKinematicObject() && b->isStaticOrKinematicObject()) return false;
  if (collision != nullptr && slots != nullptr) {
    const bool a_part = a->getUserIndex() == kRoleCharacter;
    const btCollisionObject* part = a_part ? a : b;
    const btCollisionObject* body = a_part ? b : a;
    if (part->getUserIndex() == kRoleCharacter && body->getUserIndex() == kRoleBody) {
      const auto slot = static_cast<size_t>(body->getUserIndex2());
      const CharacterBodyId character{static_cast<uint32_t>(part->getUserIndex2())};
      if (slot < slots->size() &&
          !collision->ObstaclePairEnabled(character, part->getUserIndex3(), (*slots)[slot].obstacle)) {
        return false;
      }
    }
  }
  return btCollisionDispatcher::needsCollision(a, b);
}

btTransform ToBt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return btTransform(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                 r(2, 1), r(2, 2)),
                     ToBt(Eigen::Vector3d(t.translation())));
}

Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& r = t.getBasis();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = r[i][j];
  }
  out.translation() = ToEigen(t.getOrigin());
  return out;
}

btTransform Interpolate(const btTransform& a, const btTransform& b, double s) {
  if (s >= 1) return b;
  const btQuaternion q = a.getRotation().slerp(b.getRotation(), s);
  return btTransform(q.normalized(), a.getOrigin().lerp(b.getOrigin(), s));
}

void SetMaterial(const BodyMaterial& m, btCollisionObject* object) {
  object->setFriction(m.friction);
  object->setRestitution(m.restitution);
  object->setRollingFriction(m.rolling_friction);
  object->setSpinningFriction(m.rolling_friction);  // a ball spinning on its spot slows too
}

namespace {

// Bullet's contact-added callback (a global of Bullet's, for objects with
// CF_CUSTOM_MATERIAL_CALLBACK: our meshes): normals at internal edges of a
// mesh turned to the faces' (the call returns at once when its first
// object is not a mesh's triangle).
bool AdjustInternalEdges(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int part_a,
                         int index_a, const btCollisionObjectWrapper* b, int part_b, int index_b) {
  btAdjustInternalEdgeContacts(cp, b, a, part_b, index_b);
  btAdjustInternalEdgeContacts(cp, a, b, part_a, index_a);
  return true;
}

}  // namespace

void InstallEdgeCallback() {
  // Left alone when the game has a callback of its own.
  if (gContactAddedCallback == nullptr) gContactAddedCallback = AdjustInternalEdges;
}

std::unique_ptr<btTriangleInfoMap> SmoothInternalEdges(btBvhTriangleMeshShape* mesh,
                                                       btCollisionObject* object) {
  auto map = std::make_unique<btTriangleInfoMap>();
  btGenerateInternalEdgeInfo(mesh, map.get());
  object->setCollisionFlags(object->getCollisionFlags() |
                            btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  return map;
}

namespace {

std::unique_ptr<btRigidBody> MakeStatic(btCollisionShape* shape, const btTransform& tf) {
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape);
  info.m_startWorldTransform = tf;
  return std::make_unique<btRigidBody>(info);
}

}  // namespace
}  // namespace physics_detail

namespace {

bool InsideExtent(const collision_detail::Aabb& box) {
  return box.min.cwiseAbs().maxCoeff() <= kMaxPhysicsExtent &&
         box.max.cwiseAbs().maxCoeff() <= kMaxPhysicsExtent;
}

}  // namespace

void PhysicsWorld::Impl::ObstacleAdded(const collision_detail::Obstacle& ob) {
  if (own_change || !InsideExtent(ob.box)) return;  // beyond the extent: not simulated
  btCollisionShape* shape = ob.kind == ObstacleKind::kMesh
                                ? static_cast<btCollisionShape*>(ob.bvh.get())
                                : static_cast<btCollisionShape*>(ob.convex.get());
  const btTransform tf = ob.kind == ObstacleKind::kMesh ? btTransform::getIdentity() : ob.tf;
  EnvironmentMirror m;
  m.obstacle = ob.id;
  m.rigid = physics_detail::MakeStatic(shape, tf);
  m.rigid->setUserIndex(physics_detail::kRoleEnvironment);
  physics_detail::SetMaterial(settings.environment, m.rigid.get());
  if (ob.kind == ObstacleKind::kMesh) m.edges = physics_detail::SmoothInternalEdges(ob.bvh.get(), m.rigid.get());
  dynamics.addRigidBody(m.rigid.get());
  environment.push_back(std::move(m));
}

void PhysicsWorld::Impl::ObstacleMoved(const collision_detail::Obstacle& ob) {
  if (own_change || !InsideExtent(ob.box)) return;  // beyond the extent: where it was
  if (ob.id.value < slot_of_obstacle.size() && slot_of_obstacle[ob.id.value] >= 0) {
    // A body's obstacle moved in the collision world: the body goes there.
    physics_detail::BodySlot& slot = slots[static_cast<size_t>(slot_of_obstacle[ob.id.value])];
    PlaceRigid(slot, ob.pose_ws);
    return;
  }
  for (EnvironmentMirror& m : environment) {
    if (m.obstacle != ob.id) continue;
    m.rigid->setWorldTransform(ob.tf);
    m.rigid->setInterpolationWorldTransform(ob.tf);
    dynamics.updateSingleAabb(m.rigid.get());
    WakeBodies();  // what slept on it or next to it
  }
}

void PhysicsWorld::Impl::WakeBodies() {
  for (const PhysicsBodyId id : live) {
    physics_detail::BodySlot& b = slots[id.index];
    if (b.motion == MotionType::kDynamic) b.rigid->activate(true);
  }
}

void PhysicsWorld::Impl::ObstacleRemoved(const collision_detail::Obstacle& ob) {
  if (own_change) return;
  if (ob.id.value < slot_of_obstacle.size() && slot_of_obstacle[ob.id.value] >= 0) {
    DropBody(static_cast<uint32_t>(slot_of_obstacle[ob.id.value]));
    return;
  }
  auto it = std::find_if(environment.begin(), environment.end(),
                         [&](const EnvironmentMirror& m) { return m.obstacle == ob.id; });
  if (it == environment.end()) return;
  dynamics.removeRigidBody(it->rigid.get());
  if (it->edges) ob.bvh->setTriangleInfoMap(nullptr);
  environment.erase(it);
  WakeBodies();  // what rested on it falls
}

void PhysicsWorld::Impl::BodyAdded(CharacterBodyId id, const Body& body) {
  CharacterMirror c;
  c.id = id;
  for (int k = 0; k < body.own_parts; ++k) {
    const collision_detail::Part& part = body.parts[static_cast<size_t>(k)];
    PartMirror m;
    m.part = k;
    // Bullet reads shapes through non-const pointers but does not change
    // convex ones.
    btRigidBody::btRigidBodyConstructionInfo info(
        0, nullptr, const_cast<btConvexShape*>(part.convex));
    info.m_startWorldTransform = body.poses[static_cast<size_t>(k)].tf;
    m.rigid = std::make_unique<btRigidBody>(info);
    m.rigid->setCollisionFlags(m.rigid->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    m.rigid->setActivationState(DISABLE_DEACTIVATION);
    m.rigid->setUserIndex(physics_detail::kRoleCharacter);
    m.rigid->setUserIndex2(static_cast<int>(id.value));
    m.rigid->setUserIndex3(k);
    physics_detail::SetMaterial(settings.characters, m.rigid.get());
    m.previous = info.m_startWorldTransform;
    dynamics.addRigidBody(m.rigid.get());
    c.parts.push_back(std::move(m));
  }
  characters.push_back(std::move(c));
}

void PhysicsWorld::Impl::BodyRemoved(CharacterBodyId id, const Body& /*body*/) {
  auto it = std::find_if(characters.begin(), characters.end(),
                         [&](const CharacterMirror& c) { return c.id == id; });
  if (it == characters.end()) return;
  for (PartMirror& m : it->parts) dynamics.removeRigidBody(m.rigid.get());
  characters.erase(it);
}

physics_detail::CharacterMirror* PhysicsWorld::Impl::FindCharacter(CharacterBodyId id) {
  for (CharacterMirror& c : characters) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

}  // namespace reach
