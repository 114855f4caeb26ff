// PhysicsWorld: setup, bodies added and removed, moved and switched, read.
// Stepping is physics_step.cc's; the collision world's mirrors
// physics_mirror.cc's.
#include <algorithm>
#include <cmath>

#include "physics_internal.h"
#include "reach/ik/assert.h"

namespace reach {

using physics_detail::BodySlot;
using physics_detail::ToBt;
using physics_detail::ToEigen;

const char* ToString(PhysicsStatus status) {
  switch (status) {
    case PhysicsStatus::kOk: return "ok";
    case PhysicsStatus::kInvalidInput: return "invalid_input";
    case PhysicsStatus::kStaleId: return "stale_id";
    case PhysicsStatus::kWrongMotion: return "wrong_motion";
    case PhysicsStatus::kDegenerateShape: return "degenerate_shape";
  }
  return "unknown";
}

const char* ToString(MotionType motion) {
  switch (motion) {
    case MotionType::kStatic: return "static";
    case MotionType::kKinematic: return "kinematic";
    case MotionType::kDynamic: return "dynamic";
  }
  return "unknown";
}

const char* ToString(BodyShapeKind kind) {
  switch (kind) {
    case BodyShapeKind::kBox: return "box";
    case BodyShapeKind::kSphere: return "sphere";
    case BodyShapeKind::kCapsule: return "capsule";
    case BodyShapeKind::kHull: return "hull";
    case BodyShapeKind::kMesh: return "mesh";
  }
  return "unknown";
}

const char* ToString(PathEnd end) { return end == PathEnd::kLoop ? "loop" : "hold"; }

namespace {

bool Finite(double v) { return std::isfinite(v); }
bool InUnit(double v) { return Finite(v) && v >= 0 && v <= 1; }
bool Within(double v, double limit) { return Finite(v) && std::abs(v) <= limit; }
bool Within(const Eigen::Vector3d& v, double limit) {
  return Within(v.x(), limit) && Within(v.y(), limit) && Within(v.z(), limit);
}
// A rigid pose within the simulation's extent.
bool ValidPose(const Eigen::Isometry3d& t) {
  return collision_detail::IsRigid(t) && Within(Eigen::Vector3d(t.translation()), kMaxPhysicsExtent);
}
bool ValidSpeeds(const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  return Within(v, kMaxPhysicsSpeed) && Within(w, kMaxPhysicsSpeed);
}

bool ValidMaterial(const BodyMaterial& m) {
  return Finite(m.friction) && m.friction >= 0 && InUnit(m.restitution) &&
         Finite(m.rolling_friction) && m.rolling_friction >= 0 && InUnit(m.linear_damping) &&
         InUnit(m.angular_damping);
}

// Sizes and numbers of the shape (volume and triangles are the collision world's to check).
bool ValidShape(const BodyShape& s) {
  const double e = kMaxPhysicsExtent, small = kMinPhysicsSize;
  switch (s.kind) {
    case BodyShapeKind::kBox:
      return Within(s.half_extents, e) && (s.half_extents.array() >= small).all();
    case BodyShapeKind::kSphere: return Within(s.radius, e) && s.radius >= small;
    case BodyShapeKind::kCapsule:
      return Within(s.radius, e) && s.radius >= small && Within(s.half_length, e) &&
             s.half_length >= 0;
    case BodyShapeKind::kHull:
    case BodyShapeKind::kMesh:
      return std::all_of(s.points.begin(), s.points.end(),
                         [&](const Eigen::Vector3d& p) { return Within(p, e); });
  }
  return false;
}

// A hull at least kMinPhysicsSize across along each axis (thinner is no volume).
bool ThickHull(const BodyShape& s) {
  if (s.kind != BodyShapeKind::kHull || s.points.empty()) return true;
  Eigen::Vector3d lo = s.points[0], hi = s.points[0];
  for (const Eigen::Vector3d& p : s.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return ((hi - lo).array() >= kMinPhysicsSize).all();
}

bool ValidMass(double m, bool required) {
  return Finite(m) && (m == 0 ? !required : m >= kMinPhysicsMass && m <= kMaxPhysicsMass);
}

PhysicsStatus CheckDesc(const PhysicsBodyDesc& d) {
  if (!ValidShape(d.shape) || !ValidMaterial(d.material) || !ValidPose(d.pose_ws) ||
      !ValidSpeeds(d.linear_velocity_ws, d.angular_velocity_ws) ||
      !ValidMass(d.mass, d.motion == MotionType::kDynamic)) {
    return PhysicsStatus::kInvalidInput;
  }
  if (d.shape.kind == BodyShapeKind::kMesh && d.motion != MotionType::kStatic) {
    return PhysicsStatus::kWrongMotion;
  }
  if (!ThickHull(d.shape)) return PhysicsStatus::kDegenerateShape;
  if (!d.path.empty()) {
    if (d.motion != MotionType::kKinematic) return PhysicsStatus::kWrongMotion;
    if (CheckPath(d.path) != nullptr) return PhysicsStatus::kInvalidInput;
  }
  return PhysicsStatus::kOk;
}

PhysicsStatus FromCollision(CollisionStatus s) {
  switch (s) {
    case CollisionStatus::kOk: return PhysicsStatus::kOk;
    case CollisionStatus::kDegenerateHull:
    case CollisionStatus::kEmptyMesh: return PhysicsStatus::kDegenerateShape;
    default: return PhysicsStatus::kInvalidInput;
  }
}

AddObstacleResult AddObstacleFor(CollisionWorld& collision, const PhysicsBodyDesc& d,
                                 const Eigen::Isometry3d& pose) {
  const BodyShape& s = d.shape;
  switch (s.kind) {
    case BodyShapeKind::kBox: return collision.AddBox(d.name, pose, s.half_extents);
    case BodyShapeKind::kSphere: {
      AddObstacleResult r = collision.AddSphere(d.name, pose.translation(), s.radius);
      if (r.ok()) (void)collision.SetObstacleTransform(r.id, pose);  // keeps the rotation
      return r;
    }
    case BodyShapeKind::kCapsule: return collision.AddCapsule(d.name, pose, s.radius, s.half_length);
    case BodyShapeKind::kHull: return collision.AddHull(d.name, pose, s.points);
    case BodyShapeKind::kMesh: return collision.AddMesh(d.name, pose, s.points, s.indices);
  }
  return {};
}

// The hull's points as the collision world keeps them (reduced), body frame.
std::vector<Eigen::Vector3d> KeptHullPoints(const collision_detail::Obstacle& ob) {
  std::vector<Eigen::Vector3d> points;
  const auto* hull = static_cast<const btConvexHullShape*>(ob.convex.get());
  for (int i = 0; i < hull->getNumPoints(); ++i) points.push_back(ToEigen(hull->getUnscaledPoints()[i]));
  return points;
}

}  // namespace

// ---------------------------------------------------------------------------

PhysicsWorld::Impl::Impl(CollisionWorld& world, const PhysicsSettings& s)
    : collision(&world), collision_impl(&collision_detail::Access::Of(world)), settings(s) {
  dynamics.setGravity(ToBt(settings.gravity_ws));
  dynamics.getSolverInfo().m_numIterations = settings.solver_iterations;
  dynamics.getPairCache()->setOverlapFilterCallback(&pair_filter);
  dynamics.hooks = this;
  dispatcher.collision = collision;
  dispatcher.slots = &slots;
  physics_detail::InstallEdgeCallback();
  // Bullet's swept tests skip hits whose motion along the normal is less
  // than this (0.04 m by default: more than a small body's whole size).
  dynamics.getDispatchInfo().m_allowedCcdPenetration = 1e-4;
  // Static boxes are updated when they move (ObstacleMoved), sleeping bodies
  // do not move: only the active ones need their boxes each substep.
  dynamics.setForceUpdateAllAabbs(false);
  contacts.reserve(static_cast<size_t>(settings.max_character_contacts));
}

PhysicsWorld::Impl::~Impl() {
  // Bullet's world must not outlive what it holds, nor hold what is gone.
  for (physics_detail::BodySlot& s : slots) {
    if (s.live) dynamics.removeRigidBody(s.rigid.get());
  }
  for (physics_detail::EnvironmentMirror& m : environment) {
    dynamics.removeRigidBody(m.rigid.get());
    if (m.edges) collision_impl->FindObstacle(m.obstacle)->bvh->setTriangleInfoMap(nullptr);
  }
  for (physics_detail::CharacterMirror& c : characters) {
    for (physics_detail::PartMirror& p : c.parts) dynamics.removeRigidBody(p.rigid.get());
  }
}

BodySlot* PhysicsWorld::Impl::Find(PhysicsBodyId id) {
  if (id.index >= slots.size()) return nullptr;
  BodySlot& s = slots[id.index];
  return s.live && s.generation == id.generation && id.generation != 0 ? &s : nullptr;
}

const BodySlot* PhysicsWorld::Impl::Find(PhysicsBodyId id) const {
  return const_cast<Impl*>(this)->Find(id);
}

Eigen::Isometry3d PhysicsWorld::Impl::PoseOf(const BodySlot& slot) const {
  if (slot.shape.kind == BodyShapeKind::kMesh) return slot.mesh_pose;
  return ToEigen(slot.rigid->getWorldTransform()) * slot.body_in_com;
}

void PhysicsWorld::Impl::PlaceRigid(BodySlot& slot, const Eigen::Isometry3d& pose_ws) {
  btRigidBody& rigid = *slot.rigid;
  const btTransform tf = ToBt(pose_ws * slot.frame.com_in_body);
  rigid.setWorldTransform(tf);
  rigid.setInterpolationWorldTransform(tf);
  rigid.setLinearVelocity(btVector3(0, 0, 0));
  rigid.setAngularVelocity(btVector3(0, 0, 0));
  rigid.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  rigid.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  rigid.clearForces();
  dynamics.updateSingleAabb(&rigid);
  if (slot.motion == MotionType::kDynamic) rigid.activate(true);
  slot.placed = true;
  slot.has_target = false;
  slot.on_path = false;
}

void PhysicsWorld::Impl::SyncObstacle(const BodySlot& slot) {
  own_change = true;
  (void)collision->SetObstacleTransform(slot.obstacle, PoseOf(slot));
  own_change = false;
}

void PhysicsWorld::Impl::DropBody(uint32_t index) {
  BodySlot& s = slots[index];
  dynamics.removeRigidBody(s.rigid.get());
  if (s.edges) collision_impl->FindObstacle(s.obstacle)->bvh->setTriangleInfoMap(nullptr);
  s.edges.reset();
  s.rigid.reset();
  s.shape_bt.reset();
  s.path.clear();
  s.live = false;
  slot_of_obstacle[s.obstacle.value] = -1;
  free_slots.push_back(index);
  std::erase_if(live, [&](PhysicsBodyId id) { return id.index == index; });
}

// ---------------------------------------------------------------------------

PhysicsWorld::PhysicsWorld(CollisionWorld& collision, const PhysicsSettings& settings) {
  REACH_ASSERT(ValidSettings(settings), "PhysicsWorld: settings out of range (ValidSettings)");
  collision_detail::Access::Impl& cw = collision_detail::Access::Of(collision);
  REACH_ASSERT(cw.listener == nullptr, "PhysicsWorld: the collision world has one already");
  impl_ = std::make_unique<Impl>(collision, settings);
  cw.listener = impl_.get();
  for (const collision_detail::Obstacle* ob : cw.live) impl_->ObstacleAdded(*ob);
  for (size_t i = 0; i < cw.bodies.size(); ++i) {
    if (cw.bodies[i]) impl_->BodyAdded(CharacterBodyId{static_cast<uint32_t>(i + 1)}, *cw.bodies[i]);
  }
}

PhysicsWorld::~PhysicsWorld() {
  // The bodies' obstacles stay in the collision world only as long as their bodies.
  std::vector<PhysicsBodyId> ids = impl_->live;
  for (const PhysicsBodyId id : ids) (void)RemoveBody(id);
  impl_->collision_impl->listener = nullptr;
}

PhysicsStatus CheckBodyDesc(const PhysicsBodyDesc& desc) {
  const PhysicsStatus s = CheckDesc(desc);
  if (s != PhysicsStatus::kOk) return s;
  if (desc.shape.kind != BodyShapeKind::kHull && desc.shape.kind != BodyShapeKind::kMesh) return s;
  // Volume and triangles: as a world of its own finds them.
  CollisionWorld collision;
  PhysicsWorld physics(collision);
  return physics.AddBody(desc).status;
}

bool PhysicsWorld::ValidSettings(const PhysicsSettings& s) {
  return s.gravity_ws.allFinite() && Finite(s.fixed_dt) && s.fixed_dt > 0 && s.fixed_dt <= 0.1 &&
         s.max_substeps >= 1 && s.solver_iterations >= 1 && ValidMaterial(s.environment) &&
         ValidMaterial(s.characters) && s.max_character_contacts >= 0;
}

// AddBody's steps: the slot's shape and mass, its Bullet body, its place.

bool PhysicsWorld::Impl::MakeShape(const PhysicsBodyDesc& desc, const collision_detail::Obstacle& ob,
                                   BodySlot* slot) {
  const std::vector<Eigen::Vector3d> hull =
      desc.shape.kind == BodyShapeKind::kHull ? KeptHullPoints(ob) : std::vector<Eigen::Vector3d>();
  if (desc.shape.kind == BodyShapeKind::kMesh) return true;  // the obstacle's BVH
  if (!physics_detail::ComputeMassFrame(desc.shape, hull, &slot->frame)) return false;
  slot->body_in_com = slot->frame.com_in_body.inverse(Eigen::Isometry);
  slot->shape_bt = physics_detail::MakeDynamicsShape(desc.shape, hull, slot->frame);
  return true;
}

void PhysicsWorld::Impl::MakeRigid(const PhysicsBodyDesc& desc, const collision_detail::Obstacle& ob,
                                   const Eigen::Isometry3d& pose, BodySlot* slot) {
  const bool mesh = desc.shape.kind == BodyShapeKind::kMesh;
  const bool dynamic = desc.motion == MotionType::kDynamic;
  btCollisionShape* shape = mesh ? static_cast<btCollisionShape*>(ob.bvh.get()) : slot->shape_bt.get();
  const Eigen::Vector3d inertia = dynamic ? Eigen::Vector3d(desc.mass * slot->frame.moments)
                                          : Eigen::Vector3d::Zero();
  btRigidBody::btRigidBodyConstructionInfo info(dynamic ? desc.mass : 0.0, nullptr, shape, ToBt(inertia));
  info.m_startWorldTransform = mesh ? btTransform::getIdentity() : ToBt(pose * slot->frame.com_in_body);
  info.m_linearDamping = desc.material.linear_damping;
  info.m_angularDamping = desc.material.angular_damping;
  slot->rigid = std::make_unique<btRigidBody>(info);
  btRigidBody& rigid = *slot->rigid;
  physics_detail::SetMaterial(desc.material, &rigid);
  if (mesh) {
    slot->mesh_pose = pose;
    slot->edges = physics_detail::SmoothInternalEdges(ob.bvh.get(), &rigid);
  }
  if (desc.motion == MotionType::kKinematic) {
    rigid.setCollisionFlags(rigid.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    rigid.setActivationState(DISABLE_DEACTIVATION);
    slot->path = desc.path;
    slot->path_end = desc.path_end;
    slot->on_path = !desc.path.empty();
  } else if (dynamic) {
    if (!settings.sleeping) rigid.setActivationState(DISABLE_DEACTIVATION);
    // Swept tests for what would cross half its smallest size in a substep.
    btVector3 lo, hi;
    shape->getAabb(btTransform::getIdentity(), lo, hi);
    const btVector3 extent = hi - lo;
    const double size = std::min({extent.x(), extent.y(), extent.z()});
    rigid.setCcdMotionThreshold(0.5 * size);
    rigid.setCcdSweptSphereRadius(0.4 * size);
  }
}

PhysicsBodyId PhysicsWorld::Impl::Insert(BodySlot slot) {
  uint32_t index = 0;
  if (!free_slots.empty()) {
    index = free_slots.back();
    free_slots.pop_back();
    slot.generation = slots[index].generation + 1;
    if (slot.generation == 0) slot.generation = 1;
  } else {
    index = static_cast<uint32_t>(slots.size());
    slots.emplace_back();
    slot.generation = 1;
  }
  slot.rigid->setUserIndex(physics_detail::kRoleBody);
  slot.rigid->setUserIndex2(static_cast<int>(index));
  slot.live = true;
  const ObstacleId obstacle = slot.obstacle;
  slots[index] = std::move(slot);
  dynamics.addRigidBody(slots[index].rigid.get());
  if (slot_of_obstacle.size() <= obstacle.value) slot_of_obstacle.resize(obstacle.value + 1, -1);
  slot_of_obstacle[obstacle.value] = static_cast<int32_t>(index);
  const PhysicsBodyId id{index, slots[index].generation};
  live.insert(std::upper_bound(live.begin(), live.end(), id,
                               [](PhysicsBodyId a, PhysicsBodyId b) { return a.index < b.index; }),
              id);
  return id;
}

AddPhysicsBodyResult PhysicsWorld::AddBody(const PhysicsBodyDesc& desc) {
  AddPhysicsBodyResult r;
  r.status = CheckDesc(desc);
  if (r.status != PhysicsStatus::kOk) return r;
  Impl& m = *impl_;
  const Eigen::Isometry3d pose =
      desc.path.empty() ? collision_detail::ExactRigid(desc.pose_ws)
                        : EvaluatePath(desc.path, desc.path_end, time());
  m.own_change = true;
  const AddObstacleResult added = AddObstacleFor(*m.collision, desc, pose);
  m.own_change = false;
  if (!added.ok()) {
    r.status = FromCollision(added.status);
    return r;
  }
  const collision_detail::Obstacle& ob = *m.collision_impl->FindObstacle(added.id);
  BodySlot slot;
  slot.name = desc.name;
  slot.motion = desc.motion;
  slot.shape.kind = desc.shape.kind;
  slot.shape.half_extents = desc.shape.half_extents;
  slot.shape.radius = desc.shape.radius;
  slot.shape.half_length = desc.shape.half_length;
  slot.mass = desc.mass;
  slot.material = desc.material;
  slot.obstacle = added.id;
  if (!m.MakeShape(desc, ob, &slot)) {
    m.own_change = true;
    (void)m.collision->RemoveObstacle(added.id);
    m.own_change = false;
    r.status = PhysicsStatus::kDegenerateShape;
    return r;
  }
  m.MakeRigid(desc, ob, pose, &slot);
  r.id = m.Insert(std::move(slot));
  if (desc.motion == MotionType::kDynamic) {
    (void)SetVelocity(r.id, desc.linear_velocity_ws, desc.angular_velocity_ws);
  }
  r.obstacle = added.id;
  r.status = PhysicsStatus::kOk;
  return r;
}

PhysicsStatus PhysicsWorld::RemoveBody(PhysicsBodyId id) {
  BodySlot* s = impl_->Find(id);
  if (s == nullptr) return PhysicsStatus::kStaleId;
  const ObstacleId obstacle = s->obstacle;
  impl_->DropBody(id.index);
  impl_->own_change = true;
  (void)impl_->collision->RemoveObstacle(obstacle);
  impl_->own_change = false;
  return PhysicsStatus::kOk;
}

bool PhysicsWorld::Contains(PhysicsBodyId id) const { return impl_->Find(id) != nullptr; }
int PhysicsWorld::BodyCount() const { return static_cast<int>(impl_->live.size()); }
std::span<const PhysicsBodyId> PhysicsWorld::Bodies() const { return impl_->live; }

PhysicsStatus PhysicsWorld::SetTransform(PhysicsBodyId id, const Eigen::Isometry3d& pose_ws) {
  BodySlot* s = impl_->Find(id);
  if (s == nullptr) return PhysicsStatus::kStaleId;
  if (s->motion == MotionType::kStatic) return PhysicsStatus::kWrongMotion;
  if (!ValidPose(pose_ws)) return PhysicsStatus::kInvalidInput;
  impl_->PlaceRigid(*s, collision_detail::ExactRigid(pose_ws));
  impl_->SyncObstacle(*s);
  return PhysicsStatus::kOk;
}

PhysicsStatus PhysicsWorld::SetKinematicTarget(PhysicsBodyId id, const Eigen::Isometry3d& pose_ws) {
  BodySlot* s = impl_->Find(id);
  if (s == nullptr) return PhysicsStatus::kStaleId;
  if (s->motion != MotionType::kKinematic) return PhysicsStatus::kWrongMotion;
  if (!ValidPose(pose_ws)) return PhysicsStatus::kInvalidInput;
  s->has_target = true;
  s->target = collision_detail::ExactRigid(pose_ws);
  s->on_path = false;
  return PhysicsStatus::kOk;
}

PhysicsStatus PhysicsWorld::SetVelocity(PhysicsBodyId id, const Eigen::Vector3d& linear_ws,
                                        const Eigen::Vector3d& angular_ws) {
  BodySlot* s = impl_->Find(id);
  if (s == nullptr) return PhysicsStatus::kStaleId;
  if (s->motion != MotionType::kDynamic) return PhysicsStatus::kWrongMotion;
  if (!ValidSpeeds(linear_ws, angular_ws)) return PhysicsStatus::kInvalidInput;
  // The body frame's origin moves at linear_ws: the centre of mass at that
  // plus the turn's velocity at its offset.
  const btTransform& tf = s->rigid->getWorldTransform();
  const Eigen::Vector3d com_offset = ToEigen(tf.getOrigin()) - impl_->PoseOf(*s).translation();
  s->rigid->setLinearVelocity(ToBt(Eigen::Vector3d(linear_ws + angular_ws.cross(com_offset))));
  s->rigid->setAngularVelocity(ToBt(angular_ws));
  s->rigid->activate(true);
  return PhysicsStatus::kOk;
}

PhysicsStatus PhysicsWorld::SetMotionType(PhysicsBodyId id, MotionType motion,
                                          const Eigen::Vector3d& linear_ws,
                                          const Eigen::Vector3d& angular_ws) {
  BodySlot* s = impl_->Find(id);
  if (s == nullptr) return PhysicsStatus::kStaleId;
  if (s->motion == MotionType::kStatic || motion == MotionType::kStatic) {
    return PhysicsStatus::kWrongMotion;
  }
  if (!ValidSpeeds(linear_ws, angular_ws)) return PhysicsStatus::kInvalidInput;
  if (motion == MotionType::kDynamic && !(s->mass > 0)) return PhysicsStatus::kInvalidInput;
  btRigidBody& rigid = *s->rigid;
  rigid.setInterpolationWorldTransform(rigid.getWorldTransform());
  s->has_target = false;
  s->on_path = false;
  if (motion == MotionType::kKinematic) {
    rigid.setCollisionFlags(rigid.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    rigid.setMassProps(0, btVector3(0, 0, 0));
    rigid.updateInertiaTensor();
    rigid.setLinearVelocity(btVector3(0, 0, 0));
    rigid.setAngularVelocity(btVector3(0, 0, 0));
    rigid.forceActivationState(DISABLE_DEACTIVATION);
    s->motion = MotionType::kKinematic;
    s->placed = true;
    return PhysicsStatus::kOk;
  }
  rigid.setCollisionFlags(rigid.getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
  rigid.setMassProps(s->mass, ToBt(Eigen::Vector3d(s->mass * s->frame.moments)));
  rigid.updateInertiaTensor();
  rigid.setGravity(ToBt(impl_->settings.gravity_ws));
  rigid.clearForces();
  rigid.forceActivationState(impl_->settings.sleeping ? ACTIVE_TAG : DISABLE_DEACTIVATION);
  rigid.setDeactivationTime(0);
  s->motion = MotionType::kDynamic;
  return SetVelocity(id, linear_ws, angular_ws);
}

PhysicsStatus PhysicsWorld::TeleportCharacter(CharacterBodyId character) {
  physics_detail::CharacterMirror* c = impl_->FindCharacter(character);
  if (c == nullptr) return PhysicsStatus::kStaleId;
  c->teleport = true;
  return PhysicsStatus::kOk;
}

PhysicsStatus PhysicsWorld::GetState(PhysicsBodyId id, BodyState* out) const {
  const BodySlot* s = impl_->Find(id);
  if (s == nullptr) return PhysicsStatus::kStaleId;
  out->motion = s->motion;
  out->pose_ws = impl_->PoseOf(*s);
  const btRigidBody& rigid = *s->rigid;
  const Eigen::Vector3d w = ToEigen(rigid.getAngularVelocity());
  const Eigen::Vector3d com_offset = ToEigen(rigid.getWorldTransform().getOrigin()) -
                                     out->pose_ws.translation();
  out->linear_velocity_ws = ToEigen(rigid.getLinearVelocity()) - w.cross(com_offset);
  out->angular_velocity_ws = w;
  // A kinematic body asleep (it stays where it is this Step) is still moved by the game.
  out->sleeping = s->motion == MotionType::kDynamic && rigid.getActivationState() == ISLAND_SLEEPING;
  if (s->motion == MotionType::kStatic) {
    out->linear_velocity_ws.setZero();
    out->angular_velocity_ws.setZero();
  }
  return PhysicsStatus::kOk;
}

ObstacleId PhysicsWorld::Obstacle(PhysicsBodyId id) const {
  const BodySlot* s = impl_->Find(id);
  return s != nullptr ? s->obstacle : ObstacleId{};
}

std::string_view PhysicsWorld::Name(PhysicsBodyId id) const {
  const BodySlot* s = impl_->Find(id);
  return s != nullptr ? std::string_view(s->name) : std::string_view();
}

PhysicsBodyId PhysicsWorld::FindBody(ObstacleId obstacle) const {
  const Impl& m = *impl_;
  if (obstacle.value >= m.slot_of_obstacle.size() || m.slot_of_obstacle[obstacle.value] < 0) return {};
  const auto index = static_cast<uint32_t>(m.slot_of_obstacle[obstacle.value]);
  return PhysicsBodyId{index, m.slots[index].generation};
}

double PhysicsWorld::mass(PhysicsBodyId id) const {
  const BodySlot* s = impl_->Find(id);
  return s != nullptr && s->motion != MotionType::kStatic ? s->mass : 0.0;
}

const PhysicsSettings& PhysicsWorld::settings() const { return impl_->settings; }
CollisionWorld& PhysicsWorld::collision() { return *impl_->collision; }
const CollisionWorld& PhysicsWorld::collision() const { return *impl_->collision; }

}  // namespace reach
