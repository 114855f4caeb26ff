// CollisionWorld's bookkeeping: bodies by id, the listener, and the queries
// that walk obstacles (culled by AABBs: a linear scan over obstacles,
// Bullet's quantized BVH inside meshes) and self pairs. Obstacles are
// collision_obstacles.cc's, attachments and obstacle filters
// collision_attach.cc's, the pair tests collision_narrow_phase.cc's, the self
// pairs' filter self_collision_filter.cc's.
#include "reach/engine/collision_world.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <utility>

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>

#include "collision_internal.h"
#include "collision_narrow_phase.h"
#include "reach/ik/assert.h"
#include "self_collision_filter.h"

namespace reach {

using collision_detail::Aabb;
using collision_detail::Body;
using collision_detail::Collector;
using collision_detail::Hit;
using collision_detail::IsRigid;
using collision_detail::NameOf;
using collision_detail::Obstacle;
using collision_detail::PairIndex;
using collision_detail::Part;
using collision_detail::PartPose;
using collision_detail::PoseOf;
using collision_detail::TestPartObstacle;
using collision_detail::TestPartPart;
using collision_detail::ToBt;
using collision_detail::ToEigen;

const char* ToString(CollisionStatus status) {
  switch (status) {
    case CollisionStatus::kOk: return "ok";
    case CollisionStatus::kInvalidInput: return "invalid_input";
    case CollisionStatus::kEmptyMesh: return "empty_mesh";
    case CollisionStatus::kIndexOutOfRange: return "index_out_of_range";
    case CollisionStatus::kInvalidSkeleton: return "invalid_skeleton";
    case CollisionStatus::kDegenerateHull: return "degenerate_hull";
    case CollisionStatus::kTooManyParts: return "too_many_parts";
    case CollisionStatus::kUnknownId: return "unknown_id";
    case CollisionStatus::kNotMovable: return "not_movable";
  }
  return "unknown";
}

const char* ToString(SelfPairState state) {
  switch (state) {
    case SelfPairState::kTested: return "tested";
    case SelfPairState::kSameBone: return "same_bone";
    case SelfPairState::kAdjacent: return "adjacent";
    case SelfPairState::kRestOverlap: return "rest_overlap";
    case SelfPairState::kDisabledByUser: return "disabled_by_user";
  }
  return "unknown";
}

namespace collision_detail {

// Writes contacts to the caller's span and says when the query may stop.
class Collector {
 public:
  Collector(std::span<Contact> out, bool first_only) : out_(out), first_only_(first_only) {}

  // Returns true when the query should stop.
  bool Add(const Body& body, int part, const Hit& hit, const Obstacle* ob, int other_part) {
    collides_ = true;
    if (count_ < out_.size()) {
      Contact& c = out_[count_++];
      const Part& p = body.parts[static_cast<size_t>(part)];
      c.part = NameOf(p);
      c.part_index = part;
      c.bone = p.bone;
      c.other_part = other_part;
      c.obstacle = ob != nullptr ? ob->id : ObstacleId{};
      c.other = ob != nullptr ? std::string_view(ob->name)
                              : NameOf(body.parts[static_cast<size_t>(other_part)]);
      c.depth = std::max(0.0, -hit.distance);
      c.point_ws = hit.point;
      c.normal_ws = hit.normal;
    }
    stopped_ = first_only_ || count_ == out_.size();
    return stopped_;
  }
  bool first_only() const { return first_only_ || out_.empty(); }

  CollisionReport Report() const {
    CollisionReport r;
    r.collides = collides_;
    r.contact_count = static_cast<int>(count_);
    r.truncated = stopped_;
    return r;
  }

 private:
  std::span<Contact> out_;
  size_t count_ = 0;
  bool first_only_;
  bool collides_ = false, stopped_ = false;
};

}  // namespace collision_detail

namespace {

bool ValidOptions(const QueryOptions& o) {
  return collision_detail::InRange(o.clearance) && o.clearance >= 0;
}

CollisionReport Failed(CollisionStatus status) {
  CollisionReport r;
  r.status = status;
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------

CollisionWorld::Impl::~Impl() {
  REACH_ASSERT(listener == nullptr, "a CollisionWorld destroyed before the PhysicsWorld over it");
}

AddObstacleResult CollisionWorld::Impl::Insert(std::unique_ptr<Obstacle> ob) {
  AddObstacleResult r;
  r.status = CollisionStatus::kOk;
  r.id = ObstacleId{static_cast<uint32_t>(obstacles.size() + 1)};
  r.triangles = ob->triangles;
  ob->id = r.id;
  triangle_count += ob->triangles;
  live.push_back(ob.get());
  obstacles.push_back(std::move(ob));
  if (listener != nullptr) listener->ObstacleAdded(*obstacles.back());
  return r;
}

bool CollisionWorld::Impl::Environment(const Body& body, int i, const PartPose& pose,
                                       double threshold, Collector& out) const {
  const Part& part = body.parts[static_cast<size_t>(i)];
  const Aabb box = pose.Box().Grown(threshold);
  const bool filtered = !body.obstacle_filters.empty();
  for (const Obstacle* ob : live) {
    if (!box.Overlaps(ob->box)) continue;
    if (filtered && body.Skips(ob->id, i)) continue;
    Hit hit;
    if (TestPartObstacle(part, pose, *ob, threshold, out.first_only(), &hit) &&
        out.Add(body, i, hit, ob, -1)) {
      return true;
    }
  }
  return false;
}

bool CollisionWorld::Impl::SelfPair(const Body& body, int i, const PartPose& pi, int j,
                                    const PartPose& pj, double threshold, Collector& out) {
  if (!pi.Box().Grown(threshold).Overlaps(pj.Box())) return false;
  Hit hit;
  return TestPartPart(body.parts[static_cast<size_t>(i)], pi, body.parts[static_cast<size_t>(j)],
                      pj, threshold, &hit) &&
         out.Add(body, i, hit, nullptr, j);
}

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

// ---------------------------------------------------------------------------
// Bodies

namespace {

// Builds a part's Bullet shape and frame; reports invalid input.
CollisionStatus MakePart(const BodyPartDesc& desc, std::span<const int> parents, Part* part) {
  const int bones = static_cast<int>(parents.size());
  if (desc.bone < 0 || desc.bone >= bones) return CollisionStatus::kIndexOutOfRange;
  part->name = desc.name;
  part->bone = desc.bone;
  part->shape = desc.shape;
  if (desc.shape == PartShape::kCapsule) {
    if (!collision_detail::InRange(desc.a) || !collision_detail::InRange(desc.b) ||
        !collision_detail::InRange(desc.radius) || desc.radius <= 0) {
      return CollisionStatus::kInvalidInput;
    }
    part->a = desc.a;
    part->b = desc.b;
    part->radius = desc.radius;
    const Eigen::Vector3d axis = desc.b - desc.a;
    const double length = axis.norm();
    part->local = Eigen::Isometry3d::Identity();
    part->local.translation() = 0.5 * (desc.a + desc.b);
    if (length > 1e-12) {
      part->local.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    }
    part->owned = std::make_unique<btCapsuleShapeZ>(desc.radius, length);
    part->convex = part->owned.get();
    return CollisionStatus::kOk;
  }
  if (desc.shape != PartShape::kHull) return CollisionStatus::kInvalidInput;
  for (const Eigen::Vector3d& p : desc.hull_points) {
    if (!collision_detail::InRange(p)) return CollisionStatus::kInvalidInput;
  }
  if (!collision_detail::HasVolume(desc.hull_points)) return CollisionStatus::kDegenerateHull;
  std::unique_ptr<btConvexHullShape> hull = collision_detail::MakeHullShape(desc.hull_points);
  part->hull_point = ToEigen(hull->getUnscaledPoints()[0]);
  part->owned = std::move(hull);
  part->convex = part->owned.get();
  return CollisionStatus::kOk;
}

// The skeleton's per-bone data the filters need: depth and which bones carry parts.
void DescribeSkeleton(std::span<const int> parents, Body* body) {
  const size_t n = parents.size();
  body->depth.assign(n, 0);
  for (size_t b = 0; b < n; ++b) {
    int d = 0;
    for (int p = parents[b]; p >= 0; p = parents[static_cast<size_t>(p)]) ++d;
    body->depth[b] = d;
  }
  body->carries.assign(n, 0);
  for (const Part& part : body->parts) body->carries[static_cast<size_t>(part.bone)] = 1;
}

}  // namespace

AddBodyResult CollisionWorld::AddBody(std::span<const int> parents,
                                      std::span<const Eigen::Isometry3d> rest_ms,
                                      std::span<const BodyPartDesc> parts,
                                      const SelfCollisionFilter& filter) {
  AddBodyResult r;
  if (!collision_detail::IsValidSkeleton(parents, rest_ms.size())) {
    r.status = CollisionStatus::kInvalidSkeleton;
    return r;
  }
  for (const Eigen::Isometry3d& t : rest_ms) {
    if (!IsRigid(t)) return r;
  }
  if (filter.adjacent_hops < 0 || !collision_detail::InRange(filter.rest_clearance) ||
      filter.rest_clearance < 0) {
    return r;
  }
  if (parts.size() > static_cast<size_t>(kMaxBodyParts)) {
    r.status = CollisionStatus::kTooManyParts;
    return r;
  }
  auto body = std::make_unique<Body>();
  body->parents.assign(parents.begin(), parents.end());
  // Attachments take the slots after the body's own parts without reallocating.
  body->parts.reserve(kMaxBodyParts);
  body->poses.reserve(kMaxBodyParts);
  body->tested.reserve(kMaxBodyParts);
  body->obstacle_filters.reserve(8);
  body->parts.resize(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    const CollisionStatus s = MakePart(parts[i], parents, &body->parts[i]);
    if (s != CollisionStatus::kOk) {
      r.status = s;
      return r;
    }
  }
  body->own_parts = body->PartCount();
  body->adjacent_hops = filter.adjacent_hops;
  DescribeSkeleton(parents, body.get());
  body->bones_ws.assign(rest_ms.begin(), rest_ms.end());
  const int n = body->PartCount();
  body->poses.resize(parts.size());
  for (int i = 0; i < n; ++i) {
    const Part& part = body->parts[static_cast<size_t>(i)];
    body->poses[static_cast<size_t>(i)] = PoseOf(part, rest_ms[static_cast<size_t>(part.bone)]);
  }
  int tested_pairs = 0;
  if (!collision_detail::DecideSelfPairs(filter, body.get(), &tested_pairs)) return r;
  r.tested_pairs = tested_pairs;
  impl_->bodies.push_back(std::move(body));
  r.status = CollisionStatus::kOk;
  r.id = CharacterBodyId{static_cast<uint32_t>(impl_->bodies.size())};
  if (impl_->listener != nullptr) impl_->listener->BodyAdded(r.id, *impl_->bodies.back());
  return r;
}

CollisionStatus CollisionWorld::RemoveBody(CharacterBodyId id) {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr) return CollisionStatus::kUnknownId;
  if (impl_->listener != nullptr) impl_->listener->BodyRemoved(id, *body);
  impl_->bodies[id.value - 1].reset();
  return CollisionStatus::kOk;
}

int CollisionWorld::PartCount(CharacterBodyId id) const {
  const Body* body = impl_->FindBody(id);
  return body != nullptr ? body->PartCount() : 0;
}

std::string_view CollisionWorld::PartName(CharacterBodyId id, int part) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr || part < 0 || part >= body->PartCount()) return {};
  const Part& p = body->parts[static_cast<size_t>(part)];
  return p.active ? NameOf(p) : std::string_view();
}

int CollisionWorld::PartBone(CharacterBodyId id, int part) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr || part < 0 || part >= body->PartCount()) return -1;
  const Part& p = body->parts[static_cast<size_t>(part)];
  return p.active ? p.bone : -1;
}

int CollisionWorld::FindPart(CharacterBodyId id, std::string_view name) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr) return -1;
  for (int i = 0; i < body->PartCount(); ++i) {
    const Part& p = body->parts[static_cast<size_t>(i)];
    if (p.active && NameOf(p) == name) return i;
  }
  return -1;
}

SelfPairState CollisionWorld::SelfPair(CharacterBodyId id, int part_a, int part_b) const {
  const Body* body = impl_->FindBody(id);
  const int n = body != nullptr ? body->PartCount() : 0;
  if (part_a < 0 || part_b < 0 || part_a >= n || part_b >= n) return SelfPairState::kDisabledByUser;
  return body->state[PairIndex(part_a, part_b)];
}

CollisionStatus CollisionWorld::SetSelfPairEnabled(CharacterBodyId id, int part_a, int part_b,
                                                   bool enabled) {
  Body* body = impl_->FindBody(id);
  if (body == nullptr) return CollisionStatus::kUnknownId;
  const int n = body->PartCount();
  if (part_a < 0 || part_b < 0 || part_a >= n || part_b >= n) {
    return CollisionStatus::kIndexOutOfRange;
  }
  const size_t ab = PairIndex(part_a, part_b), ba = PairIndex(part_b, part_a);
  if (body->filter[ab] == SelfPairState::kSameBone) return CollisionStatus::kInvalidInput;
  if (!body->parts[static_cast<size_t>(part_a)].active ||
      !body->parts[static_cast<size_t>(part_b)].active) {
    return CollisionStatus::kInvalidInput;  // an empty attachment slot
  }
  const SelfPairState s = enabled ? SelfPairState::kTested : SelfPairState::kDisabledByUser;
  body->state[ab] = body->state[ba] = s;
  const uint64_t bit_b = uint64_t{1} << part_b, bit_a = uint64_t{1} << part_a;
  uint64_t& row_a = body->tested[static_cast<size_t>(part_a)];
  uint64_t& row_b = body->tested[static_cast<size_t>(part_b)];
  row_a = enabled ? (row_a | bit_b) : (row_a & ~bit_b);
  row_b = enabled ? (row_b | bit_a) : (row_b & ~bit_a);
  return CollisionStatus::kOk;
}

CollisionStatus CollisionWorld::SetBoneTransforms(CharacterBodyId id,
                                                  std::span<const Eigen::Isometry3d> bones_ws) {
  return SetBoneTransforms(id, Eigen::Isometry3d::Identity(), bones_ws);
}

CollisionStatus CollisionWorld::SetBoneTransforms(CharacterBodyId id,
                                                  const Eigen::Isometry3d& model_to_world,
                                                  std::span<const Eigen::Isometry3d> bones_ms) {
  Body* body = impl_->FindBody(id);
  if (body == nullptr) return CollisionStatus::kUnknownId;
  if (bones_ms.size() != body->bones_ws.size()) return CollisionStatus::kIndexOutOfRange;
  if (!IsRigid(model_to_world)) return CollisionStatus::kInvalidInput;
  for (const Eigen::Isometry3d& t : bones_ms) {
    if (!IsRigid(t)) return CollisionStatus::kInvalidInput;
  }
  for (size_t i = 0; i < bones_ms.size(); ++i) body->bones_ws[i] = model_to_world * bones_ms[i];
  for (size_t i = 0; i < body->parts.size(); ++i) {
    const Part& part = body->parts[i];
    if (part.active) body->poses[i] = PoseOf(part, body->bones_ws[static_cast<size_t>(part.bone)]);
  }
  return CollisionStatus::kOk;
}

// ---------------------------------------------------------------------------
// Queries

namespace {

// The moved parts: placed directly, or carried by their nearest placed
// ancestor (new ancestor * old ancestor^-1 * old bone). Returns their mask.
uint64_t MoveParts(const Body& body, std::span<const BonePlacement> placements,
                   std::span<PartPose> moved_poses) {
  uint64_t moved = 0;
  const int n = body.PartCount();
  for (int i = 0; i < n; ++i) {
    const Part& part = body.parts[static_cast<size_t>(i)];
    if (!part.active) continue;
    for (int bone = part.bone; bone >= 0; bone = body.parents[static_cast<size_t>(bone)]) {
      const BonePlacement* placed = nullptr;
      for (const BonePlacement& p : placements) {
        if (p.bone == bone) placed = &p;
      }
      if (placed == nullptr) continue;
      const Eigen::Isometry3d& old_bone = body.bones_ws[static_cast<size_t>(part.bone)];
      const Eigen::Isometry3d bone_ws =
          bone == part.bone ? placed->bone_ws
                            : placed->bone_ws *
                                  body.bones_ws[static_cast<size_t>(bone)].inverse(Eigen::Isometry) *
                                  old_bone;
      moved_poses[static_cast<size_t>(i)] = PoseOf(part, bone_ws);
      moved |= uint64_t{1} << i;
      break;
    }
  }
  return moved;
}

}  // namespace

CollisionReport CollisionWorld::QueryParts(CharacterBodyId id,
                                           std::span<const BonePlacement> placements,
                                           std::span<Contact> out,
                                           const QueryOptions& options) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr) return Failed(CollisionStatus::kUnknownId);
  if (!ValidOptions(options)) return Failed(CollisionStatus::kInvalidInput);
  const int bones = static_cast<int>(body->bones_ws.size());
  for (size_t k = 0; k < placements.size(); ++k) {
    const BonePlacement& p = placements[k];
    if (p.bone < 0 || p.bone >= bones) return Failed(CollisionStatus::kIndexOutOfRange);
    if (!IsRigid(p.bone_ws)) return Failed(CollisionStatus::kInvalidInput);
    for (size_t m = 0; m < k; ++m) {
      if (placements[m].bone == p.bone) return Failed(CollisionStatus::kInvalidInput);
    }
  }

  std::array<PartPose, kMaxBodyParts> moved_poses;
  const uint64_t moved = MoveParts(*body, placements, moved_poses);
  Collector collector(out, options.first_contact_only);
  const double threshold = options.clearance + kContactTolerance;
  auto pose_of = [&](int j) -> const PartPose& {
    return ((moved >> j) & 1) != 0 ? moved_poses[static_cast<size_t>(j)]
                                    : body->poses[static_cast<size_t>(j)];
  };
  bool stop = false;
  if (options.environment) {
    for (uint64_t m = moved; m != 0 && !stop; m &= m - 1) {
      const int i = std::countr_zero(m);
      stop = impl_->Environment(*body, i, moved_poses[static_cast<size_t>(i)], threshold,
                                collector);
    }
  }
  if (options.self) {
    for (uint64_t m = moved; m != 0 && !stop; m &= m - 1) {
      const int i = std::countr_zero(m);
      // Pairs of two moved parts are tested once, from the lower index.
      const uint64_t lower_moved = moved & ((uint64_t{1} << i) - 1);
      for (uint64_t o = body->tested[static_cast<size_t>(i)] & ~lower_moved; o != 0 && !stop;
           o &= o - 1) {
        const int j = std::countr_zero(o);
        stop = Impl::SelfPair(*body, i, moved_poses[static_cast<size_t>(i)], j, pose_of(j),
                              threshold, collector);
      }
    }
  }
  return collector.Report();
}

CollisionReport CollisionWorld::QueryBody(CharacterBodyId id, std::span<Contact> out,
                                          const QueryOptions& options) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr) return Failed(CollisionStatus::kUnknownId);
  if (!ValidOptions(options)) return Failed(CollisionStatus::kInvalidInput);
  Collector collector(out, options.first_contact_only);
  const double threshold = options.clearance + kContactTolerance;
  const int n = body->PartCount();
  bool stop = false;
  if (options.environment) {
    for (int i = 0; i < n && !stop; ++i) {
      if (!body->parts[static_cast<size_t>(i)].active) continue;
      stop = impl_->Environment(*body, i, body->poses[static_cast<size_t>(i)], threshold,
                                collector);
    }
  }
  if (options.self) {
    for (int i = 0; i < n && !stop; ++i) {
      // Each pair once: only partners above i.
      const uint64_t above = i + 1 < 64 ? ~((uint64_t{1} << (i + 1)) - 1) : 0;
      for (uint64_t o = body->tested[static_cast<size_t>(i)] & above; o != 0 && !stop;
           o &= o - 1) {
        const int j = std::countr_zero(o);
        stop = Impl::SelfPair(*body, i, body->poses[static_cast<size_t>(i)], j,
                              body->poses[static_cast<size_t>(j)], threshold, collector);
      }
    }
  }
  return collector.Report();
}

}  // namespace reach
