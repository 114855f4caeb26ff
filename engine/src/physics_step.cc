// PhysicsWorld::Step: fixed substeps with the remainder carried, kinematic
// bodies and characters' parts moved along each substep, the characters'
// contacts gathered, and the bodies' obstacles set in the collision world.
#include <algorithm>
#include <cmath>

#include "fnv1a.h"
#include "physics_internal.h"

namespace reach {

using physics_detail::BodySlot;
using physics_detail::CharacterMirror;
using physics_detail::PartMirror;
using physics_detail::ToBt;
using physics_detail::ToEigen;

namespace {

// Whole substeps in `total` s: a remainder within a billionth of a step
// counts as a whole one, since k steps of dt rarely add up to k dt exactly.
double WholeSteps(double total, double h) { return std::floor(total / h + 1e-9); }

}  // namespace

// Bullet updates the boxes of awake objects only, and its broadphase moves
// a box left alone for two substeps to its tree of fixed boxes, and back
// when it moves: allocations, each time a body falls asleep or wakes. A
// sleeping body's box is set again as it is, which keeps it where it was.
void PhysicsWorld::Impl::KeepBox(btCollisionObject& object) {
  btBroadphaseProxy* proxy = object.getBroadphaseHandle();
  if (proxy == nullptr) return;
  const btVector3 lo = proxy->m_aabbMin, hi = proxy->m_aabbMax;
  broadphase.setAabb(proxy, lo, hi, &dispatcher);
}

void PhysicsWorld::Impl::MoveKinematic(int substep, int count) {
  const double s = double(substep + 1) / double(count);
  const double t = double(substeps + 1) * settings.fixed_dt;
  for (const PhysicsBodyId id : live) {
    BodySlot& b = slots[id.index];
    if (b.motion == MotionType::kStatic) continue;
    if (!b.rigid->isActive()) {
      KeepBox(*b.rigid);
      continue;
    }
    if (b.motion != MotionType::kKinematic || !(b.on_path || b.has_target)) continue;
    const btTransform to = b.on_path
                               ? ToBt(EvaluatePath(b.path, b.path_end, t) * b.frame.com_in_body)
                               : physics_detail::Interpolate(ToBt(b.from * b.frame.com_in_body),
                                                             ToBt(b.target * b.frame.com_in_body), s);
    b.rigid->setWorldTransform(to);
  }
  for (CharacterMirror& c : characters) {
    for (PartMirror& p : c.parts) {
      if (p.moving) {
        p.rigid->setWorldTransform(physics_detail::Interpolate(p.previous, p.current, s));
      } else {
        KeepBox(*p.rigid);
      }
    }
  }
}

void physics_detail::DynamicsWorld::solveConstraints(btContactSolverInfo& info) {
  if (hooks != nullptr) hooks->BeforeIslands();
  btDiscreteDynamicsWorld::solveConstraints(info);
  if (hooks != nullptr) hooks->AfterIslands();
}

// f(rigid, moving) for every kinematic object: the characters' parts, then
// the kinematic bodies.
template <typename F>
void PhysicsWorld::Impl::ForEachKinematic(F&& f) {
  for (CharacterMirror& c : characters) {
    for (PartMirror& p : c.parts) f(*p.rigid, p.moving);
  }
  for (const PhysicsBodyId id : live) {
    BodySlot& b = slots[id.index];
    if (b.motion == MotionType::kKinematic) f(*b.rigid, b.moving);
  }
}

void PhysicsWorld::Impl::SetKinematicSleep() {
  const btVector3 zero(0, 0, 0);
  auto set = [&](btRigidBody& r, bool moving) {
    if (moving) {
      r.forceActivationState(DISABLE_DEACTIVATION);
      return;
    }
    // Where it was, at rest: Bullet neither wakes its neighbours nor
    // updates its box or its velocity while it sleeps.
    r.forceActivationState(ISLAND_SLEEPING);
    r.setLinearVelocity(zero);
    r.setAngularVelocity(zero);
    r.setInterpolationLinearVelocity(zero);
    r.setInterpolationAngularVelocity(zero);
  };
  ForEachKinematic(set);
}

// Bullet's island pass wakes every body that shares a manifold with an
// awake kinematic object, and a manifold lasts while their boxes overlap
// (centimetres apart). Here a moving kinematic object wakes only the bodies
// it touches (a contact point from this substep's narrow phase), then
// sleeps through the pass; moved or not, it pushes the awake bodies it
// touches, as a static one would with its velocity.
void PhysicsWorld::Impl::BeforeIslands() {
  auto moving = [](const btCollisionObject* o) {
    return o->isKinematicObject() && o->getActivationState() != ISLAND_SLEEPING;
  };
  const int manifolds = dispatcher.getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(i);
    if (pm->getNumContacts() == 0) continue;
    // Bullet's manifolds hold their objects as const; waking is what the island pass does to them.
    auto* a = const_cast<btCollisionObject*>(pm->getBody0());
    auto* b = const_cast<btCollisionObject*>(pm->getBody1());
    if (moving(a) && !b->isStaticOrKinematicObject()) b->activate();
    if (moving(b) && !a->isStaticOrKinematicObject()) a->activate();
  }
  ForEachKinematic([](btRigidBody& r, bool moves) {
    if (moves) r.forceActivationState(ISLAND_SLEEPING);
  });
}

void PhysicsWorld::Impl::AfterIslands() {
  ForEachKinematic([](btRigidBody& r, bool moves) {
    if (moves) r.forceActivationState(DISABLE_DEACTIVATION);
  });
}

void PhysicsWorld::Impl::GatherContacts() {
  const int manifolds = dispatcher.getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(i);
    if (pm->getNumContacts() == 0) continue;
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    const bool a_part = a->getUserIndex() == physics_detail::kRoleCharacter;
    const btCollisionObject* part = a_part ? a : b;
    const btCollisionObject* body = a_part ? b : a;
    if (part->getUserIndex() != physics_detail::kRoleCharacter ||
        body->getUserIndex() != physics_detail::kRoleBody) {
      continue;
    }
    double impulse = 0, nearest = INFINITY;
    Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitY();
    // A sleeping body was not solved: its points' impulses are old ones.
    const bool solved = body->getActivationState() != ISLAND_SLEEPING;
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& p = pm->getContactPoint(k);
      if (solved) impulse += p.getAppliedImpulse();
      if (p.getDistance() >= nearest) continue;
      nearest = p.getDistance();
      // Bullet's normal points from body 1 toward body 0.
      point = ToEigen(a_part ? p.getPositionWorldOnB() : p.getPositionWorldOnA());
      normal = ToEigen(a_part ? -p.m_normalWorldOnB : p.m_normalWorldOnB);
    }
    if (!(impulse > 0) && !(nearest <= 0)) continue;
    const CharacterBodyId character{static_cast<uint32_t>(part->getUserIndex2())};
    const auto index = static_cast<uint32_t>(body->getUserIndex2());
    const PhysicsBodyId id{index, slots[index].generation};
    const int part_index = part->getUserIndex3();
    auto same = [&](const CharacterContact& c) {
      return c.character == character && c.part == part_index && c.body == id;
    };
    auto it = std::find_if(contacts.begin(), contacts.end(), same);
    if (it == contacts.end()) {
      if (contacts.size() >= static_cast<size_t>(settings.max_character_contacts)) {
        ++dropped_contacts;
        continue;
      }
      contacts.push_back(CharacterContact{character, part_index, id, 0, point, normal});
      it = contacts.end() - 1;
    }
    it->impulse += impulse;
    it->point_ws = point;
    it->normal_ws = normal;
  }
}

StepResult PhysicsWorld::Step(double dt) {
  Impl& m = *impl_;
  StepResult r;
  if (!std::isfinite(dt) || dt < 0) {
    r.status = PhysicsStatus::kInvalidInput;
    r.remainder = m.accumulator;
    return r;
  }
  const double h = m.settings.fixed_dt;
  const double total = m.accumulator + dt;
  const double whole = WholeSteps(total, h);
  r.substeps = static_cast<int>(std::min(whole, double(m.settings.max_substeps)));
  r.remainder = std::clamp(total - whole * h, 0.0, h);
  if (r.remainder >= h) r.remainder = 0;
  r.dropped = std::max(0.0, total - r.substeps * h - r.remainder);
  m.accumulator = r.remainder;
  m.contacts.clear();
  m.dropped_contacts = 0;

  // Where this Step's moves go: characters to their current pose, kinematic
  // bodies from where they are to their targets.
  for (CharacterMirror& c : m.characters) {
    const collision_detail::Body* body = m.collision_impl->FindBody(c.id);
    for (PartMirror& p : c.parts) {
      const collision_detail::PartPose& pose = body->poses[static_cast<size_t>(p.part)];
      // Beyond the simulation's extent a part stays where it was.
      const bool inside = pose.box_min.cwiseAbs().maxCoeff() <= kMaxPhysicsExtent &&
                          pose.box_max.cwiseAbs().maxCoeff() <= kMaxPhysicsExtent;
      p.current = inside ? pose.tf : p.previous;
      p.moving = c.teleport || !(p.current == p.previous);
      if (!c.teleport) continue;
      p.previous = p.current;
      p.rigid->setWorldTransform(p.current);
      p.rigid->setInterpolationWorldTransform(p.current);
    }
  }
  for (const PhysicsBodyId id : m.live) {
    BodySlot& b = m.slots[id.index];
    if (b.has_target) b.from = m.PoseOf(b);
    b.moving = b.on_path || b.has_target || b.placed;
  }
  m.SetKinematicSleep();
  for (int k = 0; k < r.substeps; ++k) {
    m.MoveKinematic(k, r.substeps);
    m.dynamics.stepSimulation(h, 0, h);
    ++m.substeps;
    m.GatherContacts();
  }
  if (r.substeps == 0) return r;
  for (CharacterMirror& c : m.characters) {
    for (PartMirror& p : c.parts) p.previous = p.current;
    c.teleport = false;
  }
  for (const PhysicsBodyId id : m.live) {
    BodySlot& b = m.slots[id.index];
    b.has_target = false;
    b.placed = false;
    if (b.motion != MotionType::kStatic) m.SyncObstacle(b);
  }
  return r;
}

double PhysicsWorld::time() const { return double(impl_->substeps) * impl_->settings.fixed_dt; }

std::span<const CharacterContact> PhysicsWorld::CharacterContacts() const { return impl_->contacts; }
int PhysicsWorld::dropped_character_contacts() const { return impl_->dropped_contacts; }

uint64_t PhysicsWorld::HashBodies() const {
  // FNV-1a over the bits of every body's state, in slot order.
  engine_detail::Fnv1a h;
  auto mix = [&](const void* data, size_t size) { h.Mix(data, size); };
  for (const PhysicsBodyId id : impl_->live) {
    BodyState s;
    (void)GetState(id, &s);
    mix(&id, sizeof id);
    mix(&s.motion, sizeof s.motion);
    mix(s.pose_ws.matrix().data(), 16 * sizeof(double));
    mix(s.linear_velocity_ws.data(), 3 * sizeof(double));
    mix(s.angular_velocity_ws.data(), 3 * sizeof(double));
  }
  return h.value();
}

}  // namespace reach
