// CollisionWorld's pair filters between bodies and obstacles, and obstacles
// attached to bodies as parts (held objects). Allocation-free after the
// first filter of an obstacle for a body.
#include <algorithm>
#include <cmath>

#include "collision_internal.h"
#include "self_collision_filter.h"

namespace reach {

using collision_detail::Body;
using collision_detail::IsRigid;
using collision_detail::Obstacle;
using collision_detail::ObstacleFilter;
using collision_detail::ObstacleKind;
using collision_detail::PairIndex;
using collision_detail::Part;

namespace {

ObstacleFilter* FindFilter(Body* body, ObstacleId id) {
  for (ObstacleFilter& f : body->obstacle_filters) {
    if (f.obstacle == id) return &f;
  }
  return nullptr;
}

ObstacleFilter& FilterFor(Body* body, ObstacleId id) {
  if (ObstacleFilter* f = FindFilter(body, id)) return *f;
  body->obstacle_filters.push_back(ObstacleFilter{id, 0, false});
  return body->obstacle_filters.back();
}

void DropIfEmpty(Body* body, ObstacleId id) {
  std::erase_if(body->obstacle_filters, [&](const ObstacleFilter& f) {
    return f.obstacle == id && f.disabled == 0 && !f.attached;
  });
}

// The attachment's part: the obstacle's shape at obstacle_in_bone on `bone`.
void MakeAttachedPart(const Obstacle& ob, int bone, const Eigen::Isometry3d& local, Part* part) {
  *part = Part{};
  part->bone = bone;
  part->attached = &ob;
  part->convex = ob.convex.get();
  part->local = local;
  if (ob.kind == ObstacleKind::kSphere || ob.kind == ObstacleKind::kCapsule) {
    part->shape = PartShape::kCapsule;
    part->a = local * Eigen::Vector3d(0, 0, -ob.half_length);
    part->b = local * Eigen::Vector3d(0, 0, ob.half_length);
    part->radius = ob.radius;
  } else {
    part->shape = PartShape::kHull;
    part->hull_point = local * ob.hull_point;
  }
}

// Pair states of slot k with every other active part, by the skeleton's rules.
void DecideAttachedPairs(Body* body, int k) {
  const Part& pk = body->parts[static_cast<size_t>(k)];
  const uint64_t bit_k = uint64_t{1} << k;
  body->tested[static_cast<size_t>(k)] = 0;
  for (int j = 0; j < body->PartCount(); ++j) {
    const Part& pj = body->parts[static_cast<size_t>(j)];
    SelfPairState s = SelfPairState::kSameBone;
    if (j != k && pj.active) s = collision_detail::SkeletonPairState(*body, pk, pj);
    if (j != k && !pj.active) s = SelfPairState::kDisabledByUser;
    body->filter[PairIndex(k, j)] = body->filter[PairIndex(j, k)] = s;
    body->state[PairIndex(k, j)] = body->state[PairIndex(j, k)] = s;
    uint64_t& row_j = body->tested[static_cast<size_t>(j)];
    if (s == SelfPairState::kTested) {
      body->tested[static_cast<size_t>(k)] |= uint64_t{1} << j;
      row_j |= bit_k;
    } else if (j != k) {
      row_j &= ~bit_k;
    }
  }
}

// Empties slot k and drops the empty slots at the end.
void EmptySlot(Body* body, int k) {
  Part& part = body->parts[static_cast<size_t>(k)];
  part = Part{};
  part.active = false;
  const uint64_t bit_k = uint64_t{1} << k;
  for (uint64_t& row : body->tested) row &= ~bit_k;
  body->tested[static_cast<size_t>(k)] = 0;
  for (int j = 0; j < kMaxBodyParts; ++j) {
    body->filter[PairIndex(k, j)] = body->filter[PairIndex(j, k)] = SelfPairState::kDisabledByUser;
    body->state[PairIndex(k, j)] = body->state[PairIndex(j, k)] = SelfPairState::kDisabledByUser;
  }
  while (body->PartCount() > body->own_parts && !body->parts.back().active) {
    body->parts.pop_back();
    body->poses.pop_back();
    body->tested.pop_back();
  }
}

int AttachedSlot(const Body& body, ObstacleId id) {
  for (int k = body.own_parts; k < body.PartCount(); ++k) {
    const Part& p = body.parts[static_cast<size_t>(k)];
    if (p.active && p.attached != nullptr && p.attached->id == id) return k;
  }
  return -1;
}

}  // namespace

namespace collision_detail {

void ForgetObstacle(Body* body, ObstacleId id) {
  const int k = AttachedSlot(*body, id);
  if (k >= 0) EmptySlot(body, k);
  std::erase_if(body->obstacle_filters, [&](const ObstacleFilter& f) { return f.obstacle == id; });
}

}  // namespace collision_detail

CollisionStatus CollisionWorld::SetObstaclePairEnabled(CharacterBodyId id, int part,
                                                       ObstacleId obstacle, bool enabled) {
  Body* body = impl_->FindBody(id);
  if (body == nullptr || impl_->FindObstacle(obstacle) == nullptr) return CollisionStatus::kUnknownId;
  if (part < -1 || part >= body->PartCount()) return CollisionStatus::kIndexOutOfRange;
  const uint64_t bits = part < 0 ? ~uint64_t{0} : uint64_t{1} << part;
  if (enabled) {
    if (ObstacleFilter* f = FindFilter(body, obstacle)) f->disabled &= ~bits;
    DropIfEmpty(body, obstacle);
  } else {
    FilterFor(body, obstacle).disabled |= bits;
  }
  return CollisionStatus::kOk;
}

bool CollisionWorld::ObstaclePairEnabled(CharacterBodyId id, int part, ObstacleId obstacle) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr || impl_->FindObstacle(obstacle) == nullptr) return false;
  if (part < -1 || part >= body->PartCount()) return false;
  if (part >= 0) return !body->Skips(obstacle, part);
  for (int i = 0; i < body->PartCount(); ++i) {
    if (body->Skips(obstacle, i)) return false;
  }
  return true;
}

AttachResult CollisionWorld::AttachObstacle(CharacterBodyId id, ObstacleId obstacle, int bone,
                                            const Eigen::Isometry3d& obstacle_in_bone) {
  AttachResult r;
  Body* body = impl_->FindBody(id);
  const Obstacle* ob = impl_->FindObstacle(obstacle);
  if (body == nullptr || ob == nullptr) {
    r.status = CollisionStatus::kUnknownId;
    return r;
  }
  if (ob->kind == ObstacleKind::kMesh) {
    r.status = CollisionStatus::kNotMovable;
    return r;
  }
  if (bone < 0 || bone >= static_cast<int>(body->bones_ws.size())) {
    r.status = CollisionStatus::kIndexOutOfRange;
    return r;
  }
  if (!IsRigid(obstacle_in_bone) || AttachedSlot(*body, obstacle) >= 0) return r;
  int k = body->own_parts;
  while (k < body->PartCount() && body->parts[static_cast<size_t>(k)].active) ++k;
  if (k >= kMaxBodyParts) {
    r.status = CollisionStatus::kTooManyParts;
    return r;
  }
  if (k == body->PartCount()) {
    body->parts.emplace_back();
    body->poses.emplace_back();
    body->tested.push_back(0);
  }
  Part& part = body->parts[static_cast<size_t>(k)];
  MakeAttachedPart(*ob, bone, obstacle_in_bone, &part);
  body->poses[static_cast<size_t>(k)] =
      collision_detail::PoseOf(part, body->bones_ws[static_cast<size_t>(bone)]);
  DecideAttachedPairs(body, k);
  FilterFor(body, obstacle).attached = true;
  r.status = CollisionStatus::kOk;
  r.part = k;
  return r;
}

CollisionStatus CollisionWorld::DetachObstacle(CharacterBodyId id, ObstacleId obstacle) {
  Body* body = impl_->FindBody(id);
  if (body == nullptr || impl_->FindObstacle(obstacle) == nullptr) return CollisionStatus::kUnknownId;
  const int k = AttachedSlot(*body, obstacle);
  if (k < 0) return CollisionStatus::kInvalidInput;
  EmptySlot(body, k);
  if (ObstacleFilter* f = FindFilter(body, obstacle)) f->attached = false;
  DropIfEmpty(body, obstacle);
  return CollisionStatus::kOk;
}

}  // namespace reach
