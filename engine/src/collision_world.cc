// CollisionWorld's bookkeeping: obstacles and bodies by id, culled by AABBs
// (a linear scan over obstacles, Bullet's quantized BVH inside meshes), and
// the queries that walk them. The pair tests are collision_narrow_phase.cc's,
// the self pairs self_collision_filter.cc's.
#include "reach/engine/collision_world.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <utility>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

#include "collision_internal.h"
#include "collision_narrow_phase.h"
#include "self_collision_filter.h"

namespace reach {

using collision_detail::Aabb;
using collision_detail::Body;
using collision_detail::Hit;
using collision_detail::IsRigid;
using collision_detail::Obstacle;
using collision_detail::ObstacleKind;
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

namespace {

// Hulls keep at most this many points: GJK's support mapping is linear in it.
constexpr int kMaxHullPoints = 64;

// Writes contacts to the caller's span and says when the query may stop.
class Collector {
 public:
  Collector(std::span<Contact> out, bool first_only) : out_(out), first_only_(first_only) {}

  // Returns true when the query should stop.
  bool Add(const Body& body, int part, const Hit& hit, const Obstacle* ob, int other_part) {
    collides_ = true;
    if (count_ < out_.size()) {
      Contact& c = out_[count_++];
      c.part = body.parts[static_cast<size_t>(part)].name;
      c.part_index = part;
      c.other_part = other_part;
      c.obstacle = ob != nullptr ? ob->id : ObstacleId{};
      c.other = ob != nullptr ? std::string_view(ob->name)
                              : std::string_view(body.parts[static_cast<size_t>(other_part)].name);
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

bool ValidOptions(const QueryOptions& o) { return std::isfinite(o.clearance) && o.clearance >= 0; }

CollisionReport Failed(CollisionStatus status) {
  CollisionReport r;
  r.status = status;
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<Obstacle>> obstacles;  // by id - 1; null once removed
  std::vector<const Obstacle*> live;                 // present obstacles, in id order
  std::vector<std::unique_ptr<Body>> bodies;         // by id - 1; null once removed
  int triangle_count = 0;

  const Obstacle* FindObstacle(ObstacleId id) const {
    if (id.value == 0 || id.value > obstacles.size()) return nullptr;
    return obstacles[id.value - 1].get();
  }
  Body* FindBody(CharacterBodyId id) const {
    if (id.value == 0 || id.value > bodies.size()) return nullptr;
    return bodies[id.value - 1].get();
  }

  AddObstacleResult Insert(std::unique_ptr<Obstacle> ob) {
    AddObstacleResult r;
    r.status = CollisionStatus::kOk;
    r.id = ObstacleId{static_cast<uint32_t>(obstacles.size() + 1)};
    r.triangles = ob->triangles;
    ob->id = r.id;
    triangle_count += ob->triangles;
    live.push_back(ob.get());
    obstacles.push_back(std::move(ob));
    return r;
  }

  // Part `i` (at `pose`) against every obstacle. Returns true to stop.
  bool Environment(const Body& body, int i, const PartPose& pose, double threshold,
                   Collector& out) const {
    const Part& part = body.parts[static_cast<size_t>(i)];
    const Aabb box = pose.Box().Grown(threshold);
    for (const Obstacle* ob : live) {
      if (!box.Overlaps(ob->box)) continue;
      Hit hit;
      if (TestPartObstacle(part, pose, *ob, threshold, out.first_only(), &hit) &&
          out.Add(body, i, hit, ob, -1)) {
        return true;
      }
    }
    return false;
  }

  // Parts i and j at the given poses, if their pair is tested. True to stop.
  static bool SelfPair(const Body& body, int i, const PartPose& pi, int j, const PartPose& pj,
                       double threshold, Collector& out) {
    if (!pi.Box().Grown(threshold).Overlaps(pj.Box())) return false;
    Hit hit;
    return TestPartPart(body.parts[static_cast<size_t>(i)], pi, body.parts[static_cast<size_t>(j)],
                        pj, threshold, &hit) &&
           out.Add(body, i, hit, nullptr, j);
  }
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

// ---------------------------------------------------------------------------
// Obstacles

AddObstacleResult CollisionWorld::AddBox(std::string name, const Eigen::Isometry3d& pose_ws,
                                         const Eigen::Vector3d& half_extents) {
  if (!IsRigid(pose_ws) || !half_extents.allFinite() || (half_extents.array() <= 0).any()) {
    return {};
  }
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = ObstacleKind::kBox;
  ob->tf = ToBt(pose_ws);
  auto box = std::make_unique<btBoxShape>(ToBt(half_extents));
  box->setMargin(0);  // exact corners; EPA handles penetration
  ob->convex = std::move(box);
  const Eigen::Vector3d extent = pose_ws.linear().cwiseAbs() * half_extents;
  ob->box = {pose_ws.translation() - extent, pose_ws.translation() + extent};
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddSphere(std::string name, const Eigen::Vector3d& center_ws,
                                            double radius) {
  if (!center_ws.allFinite() || !std::isfinite(radius) || radius <= 0) return {};
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = ObstacleKind::kSphere;
  ob->tf = btTransform(btQuaternion::getIdentity(), ToBt(center_ws));
  ob->convex = std::make_unique<btSphereShape>(radius);
  ob->a = ob->b = center_ws;
  ob->radius = radius;
  ob->box = collision_detail::SegmentAabb(center_ws, center_ws, radius);
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddCapsule(std::string name, const Eigen::Isometry3d& pose_ws,
                                             double radius, double half_length) {
  if (!IsRigid(pose_ws) || !std::isfinite(radius) || radius <= 0 || !std::isfinite(half_length) ||
      half_length < 0) {
    return {};
  }
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = ObstacleKind::kCapsule;
  ob->tf = ToBt(pose_ws);
  ob->convex = std::make_unique<btCapsuleShapeZ>(radius, 2 * half_length);
  ob->a = pose_ws * Eigen::Vector3d(0, 0, -half_length);
  ob->b = pose_ws * Eigen::Vector3d(0, 0, half_length);
  ob->radius = radius;
  ob->box = collision_detail::SegmentAabb(ob->a, ob->b, radius);
  return impl_->Insert(std::move(ob));
}

AddObstacleResult CollisionWorld::AddMesh(std::string name, const Eigen::Isometry3d& pose_ws,
                                          std::span<const Eigen::Vector3d> vertices,
                                          std::span<const int> indices,
                                          const MeshOptions& options) {
  AddObstacleResult r;
  if (!IsRigid(pose_ws) || indices.size() % 3 != 0) return r;
  if (vertices.empty() || indices.empty()) {
    r.status = CollisionStatus::kEmptyMesh;
    return r;
  }
  for (const Eigen::Vector3d& v : vertices) {
    if (!v.allFinite()) return r;
  }
  const int n = static_cast<int>(vertices.size());
  for (const int i : indices) {
    if (i < 0 || i >= n) {
      r.status = CollisionStatus::kIndexOutOfRange;
      return r;
    }
  }
  auto ob = std::make_unique<Obstacle>();
  ob->name = std::move(name);
  ob->kind = ObstacleKind::kMesh;
  ob->closed = options.closed;
  ob->vertices.reserve(vertices.size() * 3);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3d& v : vertices) {
    const Eigen::Vector3d w = pose_ws * v;
    ob->vertices.insert(ob->vertices.end(), {w.x(), w.y(), w.z()});
  }
  ob->indices.reserve(indices.size());
  for (size_t t = 0; t < indices.size(); t += 3) {
    const Eigen::Vector3d& a = vertices[static_cast<size_t>(indices[t])];
    const Eigen::Vector3d& b = vertices[static_cast<size_t>(indices[t + 1])];
    const Eigen::Vector3d& c = vertices[static_cast<size_t>(indices[t + 2])];
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(),
                                     (a - c).squaredNorm()});
    // Zero area, or a sliver whose normal is noise.
    if (!((b - a).cross(c - a).norm() > 1e-12 * longest) || longest <= 1e-24) {
      ++r.degenerate_triangles;
      continue;
    }
    ob->indices.insert(ob->indices.end(), {indices[t], indices[t + 1], indices[t + 2]});
    for (const Eigen::Vector3d* v : {&a, &b, &c}) {
      const Eigen::Vector3d w = pose_ws * *v;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
  }
  ob->triangles = static_cast<int>(ob->indices.size() / 3);
  if (ob->triangles == 0) {
    r.status = CollisionStatus::kEmptyMesh;
    return r;
  }
  ob->box = {lo, hi};
  btIndexedMesh part;
  part.m_numTriangles = ob->triangles;
  part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(ob->indices.data());
  part.m_triangleIndexStride = 3 * static_cast<int>(sizeof(int));
  part.m_numVertices = n;
  part.m_vertexBase = reinterpret_cast<const unsigned char*>(ob->vertices.data());
  part.m_vertexStride = 3 * static_cast<int>(sizeof(btScalar));
  part.m_indexType = PHY_INTEGER;
  part.m_vertexType = PHY_DOUBLE;
  ob->mesh = std::make_unique<btTriangleIndexVertexArray>();
  ob->mesh->addIndexedMesh(part, PHY_INTEGER);
  ob->bvh = std::make_unique<btBvhTriangleMeshShape>(ob->mesh.get(), true, true);
  // The stackless walks write a global statistic; the recursive one does not.
  ob->bvh->getOptimizedBvh()->setTraversalMode(btQuantizedBvh::TRAVERSAL_RECURSIVE);
  const int degenerate = r.degenerate_triangles;
  r = impl_->Insert(std::move(ob));
  r.degenerate_triangles = degenerate;
  return r;
}

CollisionStatus CollisionWorld::RemoveObstacle(ObstacleId id) {
  const Obstacle* ob = impl_->FindObstacle(id);
  if (ob == nullptr) return CollisionStatus::kUnknownId;
  impl_->triangle_count -= ob->triangles;
  std::erase(impl_->live, ob);
  impl_->obstacles[id.value - 1].reset();
  return CollisionStatus::kOk;
}

int CollisionWorld::ObstacleCount() const { return static_cast<int>(impl_->live.size()); }
int CollisionWorld::TriangleCount() const { return impl_->triangle_count; }

std::string_view CollisionWorld::ObstacleName(ObstacleId id) const {
  const Obstacle* ob = impl_->FindObstacle(id);
  return ob != nullptr ? std::string_view(ob->name) : std::string_view();
}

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
  for (int bone = desc.bone; bone >= 0; bone = parents[static_cast<size_t>(bone)]) {
    part->ancestry.push_back(bone);
  }
  if (desc.shape == PartShape::kCapsule) {
    if (!desc.a.allFinite() || !desc.b.allFinite() || !std::isfinite(desc.radius) ||
        desc.radius <= 0) {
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
    part->convex = std::make_unique<btCapsuleShapeZ>(desc.radius, length);
    return CollisionStatus::kOk;
  }
  if (desc.shape != PartShape::kHull) return CollisionStatus::kInvalidInput;
  for (const Eigen::Vector3d& p : desc.hull_points) {
    if (!p.allFinite()) return CollisionStatus::kInvalidInput;
  }
  if (!collision_detail::HasVolume(desc.hull_points)) return CollisionStatus::kDegenerateHull;
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Eigen::Vector3d& p : desc.hull_points) hull->addPoint(ToBt(p), false);
  hull->setMargin(0);
  hull->recalcLocalAabb();
  if (hull->getNumPoints() > kMaxHullPoints) {
    // Keep the support points in Bullet's 42 sample directions.
    btShapeHull reduced(hull.get());
    reduced.buildHull(0);
    auto small = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < reduced.numVertices(); ++i) {
      small->addPoint(reduced.getVertexPointer()[i], false);
    }
    small->setMargin(0);
    small->recalcLocalAabb();
    hull = std::move(small);
  }
  part->hull_point = ToEigen(hull->getUnscaledPoints()[0]);
  part->convex = std::move(hull);
  return CollisionStatus::kOk;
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
  if (filter.adjacent_hops < 0 || !std::isfinite(filter.rest_clearance) ||
      filter.rest_clearance < 0) {
    return r;
  }
  if (parts.size() > static_cast<size_t>(kMaxBodyParts)) {
    r.status = CollisionStatus::kTooManyParts;
    return r;
  }
  auto body = std::make_unique<Body>();
  body->parents.assign(parents.begin(), parents.end());
  body->parts.resize(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    const CollisionStatus s = MakePart(parts[i], parents, &body->parts[i]);
    if (s != CollisionStatus::kOk) {
      r.status = s;
      return r;
    }
  }
  body->bones_ws.assign(rest_ms.begin(), rest_ms.end());
  const int n = body->PartCount();
  body->poses.resize(parts.size());
  for (int i = 0; i < n; ++i) {
    const Part& part = body->parts[static_cast<size_t>(i)];
    body->poses[static_cast<size_t>(i)] = PoseOf(part, rest_ms[static_cast<size_t>(part.bone)]);
  }

  int tested_pairs = 0;
  if (!collision_detail::DecideSelfPairs(parents, filter, body.get(), &tested_pairs)) return r;
  r.tested_pairs = tested_pairs;
  impl_->bodies.push_back(std::move(body));
  r.status = CollisionStatus::kOk;
  r.id = CharacterBodyId{static_cast<uint32_t>(impl_->bodies.size())};
  return r;
}

CollisionStatus CollisionWorld::RemoveBody(CharacterBodyId id) {
  if (impl_->FindBody(id) == nullptr) return CollisionStatus::kUnknownId;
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
  return body->parts[static_cast<size_t>(part)].name;
}

int CollisionWorld::FindPart(CharacterBodyId id, std::string_view name) const {
  const Body* body = impl_->FindBody(id);
  if (body == nullptr) return -1;
  for (int i = 0; i < body->PartCount(); ++i) {
    if (body->parts[static_cast<size_t>(i)].name == name) return i;
  }
  return -1;
}

SelfPairState CollisionWorld::SelfPair(CharacterBodyId id, int part_a, int part_b) const {
  const Body* body = impl_->FindBody(id);
  const int n = body != nullptr ? body->PartCount() : 0;
  if (part_a < 0 || part_b < 0 || part_a >= n || part_b >= n) return SelfPairState::kDisabledByUser;
  return body->state[static_cast<size_t>(part_a * n + part_b)];
}

CollisionStatus CollisionWorld::SetSelfPairEnabled(CharacterBodyId id, int part_a, int part_b,
                                                   bool enabled) {
  Body* body = impl_->FindBody(id);
  if (body == nullptr) return CollisionStatus::kUnknownId;
  const int n = body->PartCount();
  if (part_a < 0 || part_b < 0 || part_a >= n || part_b >= n) {
    return CollisionStatus::kIndexOutOfRange;
  }
  const auto ab = static_cast<size_t>(part_a * n + part_b);
  const auto ba = static_cast<size_t>(part_b * n + part_a);
  if (body->filter[ab] == SelfPairState::kSameBone) return CollisionStatus::kInvalidInput;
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
    body->poses[i] = PoseOf(part, body->bones_ws[static_cast<size_t>(part.bone)]);
  }
  return CollisionStatus::kOk;
}

// ---------------------------------------------------------------------------
// Queries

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

  // The moved parts: placed directly, or carried by their nearest placed
  // ancestor (new ancestor * old ancestor^-1 * old bone).
  std::array<PartPose, kMaxBodyParts> moved_poses;
  uint64_t moved = 0;
  const int n = body->PartCount();
  for (int i = 0; i < n; ++i) {
    const Part& part = body->parts[static_cast<size_t>(i)];
    for (const int bone : part.ancestry) {
      const BonePlacement* placed = nullptr;
      for (const BonePlacement& p : placements) {
        if (p.bone == bone) placed = &p;
      }
      if (placed == nullptr) continue;
      const Eigen::Isometry3d& old_bone = body->bones_ws[static_cast<size_t>(part.bone)];
      const Eigen::Isometry3d bone_ws =
          bone == part.bone ? placed->bone_ws
                            : placed->bone_ws *
                                  body->bones_ws[static_cast<size_t>(bone)].inverse(Eigen::Isometry) *
                                  old_bone;
      moved_poses[static_cast<size_t>(i)] = PoseOf(part, bone_ws);
      moved |= uint64_t{1} << i;
      break;
    }
  }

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
