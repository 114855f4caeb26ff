// libFuzzer target: the collision world's public API (engine/collision_world.h)
// in random sequences: obstacles of every kind added with any values (NaN,
// huge, non-rigid poses, meshes with indices out of range) and removed, ids
// live, removed or never given, bodies of random skeletons (cycles, parents
// out of range, NaN rest poses) and parts (capsules, hulls, coplanar points,
// too many), filters naming unknown parts, bone transforms of any size and
// value, self-pair switches, and queries with any placements, options and
// output sizes. Checks:
//   - primitives are accepted exactly when within kMaxCollisionCoordinate,
//     sized > 0 (half length >= 0) and rigidly posed; statuses are the documented ones, ids are
//     never reused, counts and triangle totals follow what was added and
//     removed;
//   - a query of an unknown body says kUnknownId; a query reports at most
//     `out.size()` contacts, each with a finite depth >= 0, finite point,
//     unit normal, part and other in range; first_contact_only finds a
//     collision exactly when the full query does, and QueryBody's answer is
//     its environment and self answers together;
//   - SelfPair is symmetric, and SetSelfPairEnabled's effect shows in it.
// Input: one operation per leading byte (fuzz_input.h encoding).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fuzz_input.h"
#include "reach/engine/collision_world.h"

namespace reach::fuzz {
namespace {

constexpr int kMaxOps = 48;

bool Known(CollisionStatus s) { return static_cast<int>(s) <= static_cast<int>(CollisionStatus::kUnknownId); }

// Within collision_world.h's kMaxCollisionCoordinate (NaN is not).
bool InRange(double v) { return std::abs(v) <= kMaxCollisionCoordinate; }
bool InRange(const Eigen::Vector3d& v) { return InRange(v.x()) && InRange(v.y()) && InRange(v.z()); }

// A pose, and whether collision_world.h calls it rigid (finite, a proper
// rotation). Non-rigid ones are clearly so: scaled, sheared or not finite.
struct RandomPose {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool rigid = true;
};

RandomPose ReadPose(FuzzReader& in, double extent) {
  RandomPose r;
  r.pose.translation() = in.Vector(-extent, extent);
  r.rigid = InRange(r.pose.translation());
  const uint8_t kind = in.Byte() % 4;
  if (kind == 1 || kind == 2) {
    double c[4];
    for (double& x : c) x = in.Finite(-1, 1);
    Eigen::Quaterniond q(c[0], c[1], c[2], c[3]);
    q = q.norm() > 1e-3 ? q.normalized() : Eigen::Quaterniond::Identity();
    r.pose.linear() = q.toRotationMatrix();
  } else if (kind == 3) {
    // Scaled (by 0.5 to 2, or 0) or not finite: never rigid.
    const double scale = in.Byte() % 2 == 0 ? 0.5 + in.Finite(0, 1) * 1.5 : 0.0;
    r.pose.linear() *= scale == 1.0 ? 1.5 : scale;
    if (in.Bool()) r.pose.linear()(0, 1) = in.Any(-1, 1) + 0.25;  // sheared, or NaN
    r.rigid = false;
  }
  return r;
}

std::string Str(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.17g %.17g %.17g)", v.x(), v.y(), v.z());
  return buf;
}

// A pose as its translation and its 3x3 part, row by row.
std::string Str(const Eigen::Isometry3d& p) {
  std::string s = Str(Eigen::Vector3d(p.translation()));
  for (int r = 0; r < 3; ++r) s += " " + Str(Eigen::Vector3d(p.linear().row(r).transpose()));
  return s;
}

bool PositiveSize(double v) { return InRange(v) && v > 0; }

class Run {
 public:
  void AddPrimitive(FuzzReader& in) {
    const uint8_t kind = in.Byte() % 3;
    const std::string name = Name(in);
    const RandomPose p = ReadPose(in, 5);
    AddObstacleResult r;
    bool valid = p.rigid;
    if (kind == 0) {
      const Eigen::Vector3d half = in.Vector(0, 2);
      valid = valid && PositiveSize(half.x()) && PositiveSize(half.y()) && PositiveSize(half.z());
      r = world_.AddBox(name, p.pose, half);
    } else if (kind == 1) {
      const double radius = in.Any(0, 2);
      valid = InRange(p.pose.translation()) && PositiveSize(radius);
      r = world_.AddSphere(name, p.pose.translation(), radius);
    } else {
      const double radius = in.Any(0, 1), half_length = in.Any(0, 2);
      valid = valid && PositiveSize(radius) && InRange(half_length) && half_length >= 0;
      r = world_.AddCapsule(name, p.pose, radius, half_length);
    }
    FUZZ_TRACE("AddPrimitive(kind %d, at %s) -> %s %u\n", kind, Str(p.pose).c_str(), ToString(r.status), r.id.value);
    FUZZ_CHECK(r.ok() == valid, "primitive %d (rigid %d): %s", kind, p.rigid, ToString(r.status));
    Added(r);
  }

  void AddMesh(FuzzReader& in) {
    const RandomPose p = ReadPose(in, 5);
    std::vector<Eigen::Vector3d> vertices(static_cast<size_t>(in.Int(0, 12)));
    for (Eigen::Vector3d& v : vertices) v = in.Byte() % 8 == 0 ? in.Vector(-1e300, 1e300) : in.Vector(-2, 2);
    std::vector<int> indices(static_cast<size_t>(in.Int(0, 30)));
    for (int& i : indices) i = in.Byte() % 16 == 0 ? in.Int(-5, 40) : in.Int(0, static_cast<int>(vertices.size()));
    MeshOptions o;
    o.closed = in.Bool();
    const AddObstacleResult r = world_.AddMesh(Name(in), p.pose, vertices, indices, o);
    FUZZ_TRACE("AddMesh(%zu vertices, %zu indices, closed %d, at %s) -> %s %u, %d triangles\n", vertices.size(),
               indices.size(), o.closed, Str(p.pose).c_str(), ToString(r.status), r.id.value, r.triangles);
    for (const Eigen::Vector3d& v : vertices) FUZZ_TRACE("  vertex %s\n", Str(v).c_str());
    FUZZ_CHECK(Known(r.status), "AddMesh status %d", static_cast<int>(r.status));
    if (!p.rigid) FUZZ_CHECK(!r.ok(), "AddMesh took a non-rigid pose");
    if (indices.size() % 3 != 0 || indices.empty()) FUZZ_CHECK(!r.ok(), "AddMesh took %zu indices", indices.size());
    if (r.ok()) {
      FUZZ_CHECK(r.triangles > 0 && r.triangles + r.degenerate_triangles == static_cast<int>(indices.size() / 3),
                 "AddMesh kept %d + dropped %d of %zu triangles", r.triangles, r.degenerate_triangles,
                 indices.size() / 3);
    }
    Added(r);
  }

  void RemoveObstacle(FuzzReader& in) {
    const ObstacleId id{PickId(in, next_obstacle_)};
    const auto it = obstacles_.find(id.value);
    const CollisionStatus s = world_.RemoveObstacle(id);
    FUZZ_TRACE("RemoveObstacle(%u) -> %s\n", id.value, ToString(s));
    if (it == obstacles_.end()) {
      FUZZ_CHECK(s == CollisionStatus::kUnknownId, "RemoveObstacle(%u) of no obstacle: %s", id.value, ToString(s));
      return;
    }
    FUZZ_CHECK(s == CollisionStatus::kOk, "RemoveObstacle(%u): %s", id.value, ToString(s));
    triangles_ -= it->second;
    obstacles_.erase(it);
    FUZZ_CHECK(world_.ObstacleName(id).empty(), "a removed obstacle keeps its name");
  }

  void AddBody(FuzzReader& in) {
    const int bones = in.Int(0, 8);
    std::vector<int> parents(static_cast<size_t>(bones));
    for (int b = 0; b < bones; ++b) parents[static_cast<size_t>(b)] = in.Byte() % 8 == 0 ? in.Int(-2, bones + 1) : b - 1;
    std::vector<Eigen::Isometry3d> rest(static_cast<size_t>(bones + (in.Byte() % 8 == 0 ? 1 : 0)));
    for (size_t b = 0; b < rest.size(); ++b) {
      rest[b] = Eigen::Isometry3d::Identity();
      rest[b].translation() = Eigen::Vector3d(0, 0.3 * static_cast<double>(b), 0);
      if (in.Byte() % 8 == 0) rest[b] = ReadPose(in, 1).pose;
    }
    std::vector<BodyPartDesc> parts(static_cast<size_t>(in.Byte() % 8 == 0 ? in.Int(0, 70) : in.Int(0, 6)));
    for (BodyPartDesc& p : parts) {
      p.name = Name(in);
      p.bone = in.Byte() % 8 == 0 ? in.Int(-2, bones + 2) : in.Int(0, std::max(0, bones - 1));
      if (in.Byte() % 4 == 0) {
        p.shape = PartShape::kHull;
        p.hull_points.resize(static_cast<size_t>(in.Int(0, 8)));
        for (Eigen::Vector3d& v : p.hull_points) v = in.Byte() % 4 == 0 ? Eigen::Vector3d(in.Any(-0.1, 0.1), 0, 0) : in.Vector(-0.1, 0.1);
      } else {
        p.a = in.Vector(-0.2, 0.2);
        p.b = in.Vector(-0.2, 0.2);
        p.radius = in.Any(0, 0.1);
      }
    }
    SelfCollisionFilter f;
    f.adjacent_hops = in.Int(-1, 3);
    f.exclude_rest_overlaps = in.Bool();
    f.rest_clearance = in.Any(0, 0.05);
    for (int k = in.Int(0, 2); k > 0; --k) f.ignored_pairs.emplace_back(Name(in), Name(in));
    const AddBodyResult r = world_.AddBody(parents, rest, parts, f);
    FUZZ_TRACE("AddBody(%d bones, %zu parts) -> %s %u\n", bones, parts.size(), ToString(r.status), r.id.value);
    for (const BodyPartDesc& p : parts) {
      FUZZ_TRACE("  part bone %d %s a %s b %s radius %.17g, %zu hull points\n", p.bone,
                 p.shape == PartShape::kHull ? "hull" : "capsule", Str(p.a).c_str(), Str(p.b).c_str(), p.radius,
                 p.hull_points.size());
      for (const Eigen::Vector3d& v : p.hull_points) FUZZ_TRACE("    hull point %s\n", Str(v).c_str());
    }
    FUZZ_CHECK(Known(r.status), "AddBody status %d", static_cast<int>(r.status));
    if (static_cast<int>(parts.size()) > kMaxBodyParts) FUZZ_CHECK(!r.ok(), "AddBody took %zu parts", parts.size());
    if (!r.ok()) {
      FUZZ_CHECK(!r.id.valid(), "a failed AddBody gave an id");
      return;
    }
    FUZZ_CHECK(r.id.value > last_body_, "body id %u reused (last %u)", r.id.value, last_body_);
    last_body_ = next_body_ = r.id.value;
    FUZZ_CHECK(world_.PartCount(r.id) == static_cast<int>(parts.size()), "PartCount %d of %zu parts",
               world_.PartCount(r.id), parts.size());
    for (size_t i = 0; i < parts.size(); ++i) {
      FUZZ_CHECK(world_.PartName(r.id, static_cast<int>(i)) == parts[i].name, "part %zu's name", i);
      const int found = world_.FindPart(r.id, parts[i].name);
      FUZZ_CHECK(found >= 0 && found <= static_cast<int>(i), "FindPart of part %zu: %d", i, found);
    }
    bodies_[r.id.value] = Body{bones, static_cast<int>(parts.size())};
  }

  void RemoveBody(FuzzReader& in) {
    const CharacterBodyId id{PickId(in, next_body_)};
    const CollisionStatus s = world_.RemoveBody(id);
    const bool known = bodies_.erase(id.value) != 0;
    FUZZ_CHECK(s == (known ? CollisionStatus::kOk : CollisionStatus::kUnknownId), "RemoveBody(%u): %s", id.value,
               ToString(s));
    FUZZ_CHECK(world_.PartCount(id) == 0, "a removed body has parts");
  }

  void SetBones(FuzzReader& in) {
    const CharacterBodyId id{PickId(in, next_body_)};
    const auto it = bodies_.find(id.value);
    const int bones = it == bodies_.end() ? in.Int(0, 4) : it->second.bones + (in.Byte() % 8 == 0 ? 1 : 0);
    std::vector<Eigen::Isometry3d> t(static_cast<size_t>(bones));
    for (Eigen::Isometry3d& b : t) b = ReadPose(in, 1.5).pose;
    const CollisionStatus s = in.Bool() ? world_.SetBoneTransforms(id, t)
                                        : world_.SetBoneTransforms(id, ReadPose(in, 2).pose, t);
    FUZZ_TRACE("SetBoneTransforms(%u, %zu bones) -> %s\n", id.value, t.size(), ToString(s));
    for (const Eigen::Isometry3d& b : t) FUZZ_TRACE("  bone at %s\n", Str(b).c_str());
    FUZZ_CHECK(Known(s), "SetBoneTransforms status %d", static_cast<int>(s));
    if (it == bodies_.end()) FUZZ_CHECK(s == CollisionStatus::kUnknownId, "SetBoneTransforms of no body: %s", ToString(s));
  }

  void Query(FuzzReader& in) {
    const CharacterBodyId id{PickId(in, next_body_)};
    const bool known = bodies_.count(id.value) != 0;
    const int bones = known ? bodies_[id.value].bones : 1;
    QueryOptions o;
    o.environment = in.Bool();
    o.self = in.Bool();
    o.clearance = in.Byte() % 8 == 0 ? in.Any(-1, 1) : in.Finite(0, 0.05);
    std::vector<BonePlacement> placements(static_cast<size_t>(in.Int(0, 3)));
    for (BonePlacement& p : placements) {
      p.bone = in.Byte() % 8 == 0 ? in.Int(-2, bones + 2) : in.Int(0, std::max(0, bones - 1));
      p.bone_ws = ReadPose(in, 1.5).pose;
    }
    const size_t out_size = static_cast<size_t>(in.Int(0, 8));
    const bool body = placements.empty() && in.Bool();
    auto query = [&](const QueryOptions& q, size_t size) {
      std::vector<Contact> out(size);
      const CollisionReport r =
          body ? world_.QueryBody(id, out, q) : world_.QueryParts(id, placements, out, q);
      Check(r, out, id);
      return r;
    };
    FUZZ_TRACE("Query(%u, %s, environment %d, self %d, clearance %.17g, %zu placements)\n", id.value,
               body ? "body" : "parts", o.environment, o.self, o.clearance, placements.size());
    for (const BonePlacement& p : placements) FUZZ_TRACE("  bone %d at %s\n", p.bone, Str(p.bone_ws).c_str());
    const CollisionReport r = query(o, out_size);
    if (!known) FUZZ_CHECK(r.status == CollisionStatus::kUnknownId, "a query of no body: %s", ToString(r.status));
    if (r.status != CollisionStatus::kOk) return;
    QueryOptions first = o;
    first.first_contact_only = true;
    const CollisionReport f = query(first, 64);
    const CollisionReport full = query(o, 64);
    FUZZ_CHECK(f.status == full.status && f.collides == full.collides && r.collides == full.collides,
               "collides: first-contact %d, full %d, %zu-contact %d", f.collides, full.collides, out_size, r.collides);
    if (body && o.environment && o.self) {
      QueryOptions env = o, self = o;
      env.self = false;
      self.environment = false;
      const bool either = query(env, 64).collides || query(self, 64).collides;
      FUZZ_CHECK(either == full.collides, "QueryBody: environment or self %d, both %d", either, full.collides);
    }
  }

  void SelfPairs(FuzzReader& in) {
    const CharacterBodyId id{PickId(in, next_body_)};
    const int parts = bodies_.count(id.value) != 0 ? bodies_[id.value].parts : 2;
    const int a = in.Int(-1, parts), b = in.Int(-1, parts);
    const SelfPairState ab = world_.SelfPair(id, a, b), ba = world_.SelfPair(id, b, a);
    FUZZ_CHECK(ab == ba, "SelfPair(%d, %d) %s, (%d, %d) %s", a, b, ToString(ab), b, a, ToString(ba));
    const bool enabled = in.Bool();
    const CollisionStatus s = world_.SetSelfPairEnabled(id, a, b, enabled);
    FUZZ_CHECK(Known(s), "SetSelfPairEnabled status %d", static_cast<int>(s));
    if (s != CollisionStatus::kOk) return;
    const SelfPairState now = world_.SelfPair(id, a, b);
    if (ab != SelfPairState::kSameBone)
      FUZZ_CHECK((now == SelfPairState::kTested) == enabled, "SetSelfPairEnabled(%d) gave %s", enabled, ToString(now));
  }

  void CheckCounts() const {
    FUZZ_CHECK(world_.ObstacleCount() == static_cast<int>(obstacles_.size()), "ObstacleCount %d of %zu",
               world_.ObstacleCount(), obstacles_.size());
    FUZZ_CHECK(world_.TriangleCount() == triangles_, "TriangleCount %d, expected %d", world_.TriangleCount(),
               triangles_);
  }

 private:
  struct Body {
    int bones = 0, parts = 0;
  };

  std::string Name(FuzzReader& in) {
    static const char* kNames[] = {"", "a", "table", "hand_r", "a b", "\xC3\xA9", "hand_r"};
    return kNames[in.Byte() % 7];
  }

  // An id that is live, removed, 0, or never given.
  uint32_t PickId(FuzzReader& in, uint32_t next) {
    const uint8_t b = in.Byte();
    if (b % 8 == 0) return 0;
    if (b % 8 == 1) return 0xFFFFFFFFu;
    return next == 0 ? 1 : 1 + static_cast<uint32_t>(in.Byte()) % (next + 1);
  }

  void Added(const AddObstacleResult& r) {
    FUZZ_CHECK(Known(r.status), "status %d", static_cast<int>(r.status));
    if (!r.ok()) {
      FUZZ_CHECK(!r.id.valid(), "a failed add gave an id");
      return;
    }
    FUZZ_CHECK(r.id.value > next_obstacle_, "obstacle id %u reused (last %u)", r.id.value, next_obstacle_);
    next_obstacle_ = r.id.value;
    obstacles_[r.id.value] = r.triangles;
    triangles_ += r.triangles;
  }

  void Check(const CollisionReport& r, const std::vector<Contact>& out, CharacterBodyId id) const {
    FUZZ_CHECK(Known(r.status), "query status %d", static_cast<int>(r.status));
    if (r.status != CollisionStatus::kOk) {
      FUZZ_CHECK(!r.collides && r.contact_count == 0, "a failed query reports contacts");
      return;
    }
    FUZZ_CHECK(r.contact_count >= 0 && r.contact_count <= static_cast<int>(out.size()), "%d contacts in %zu",
               r.contact_count, out.size());
    if (r.contact_count > 0) FUZZ_CHECK(r.collides, "contacts without a collision");
    const int parts = world_.PartCount(id);
    for (int i = 0; i < r.contact_count; ++i) {
      const Contact& c = out[static_cast<size_t>(i)];
      FUZZ_CHECK(std::isfinite(c.depth) && c.depth >= 0, "contact depth %.17g", c.depth);
      FUZZ_CHECK(c.point_ws.allFinite() && c.normal_ws.allFinite() && std::abs(c.normal_ws.norm() - 1) < 1e-6,
                 "contact point (%g %g %g) normal (%g %g %g)", c.point_ws.x(), c.point_ws.y(), c.point_ws.z(),
                 c.normal_ws.x(), c.normal_ws.y(), c.normal_ws.z());
      FUZZ_CHECK(c.part_index >= 0 && c.part_index < parts, "contact part %d of %d", c.part_index, parts);
      if (c.self()) {
        FUZZ_CHECK(c.other_part < parts && c.other_part != c.part_index && !c.obstacle.valid(),
                   "self contact of parts %d, %d", c.part_index, c.other_part);
      } else {
        FUZZ_CHECK(obstacles_.count(c.obstacle.value) != 0, "a contact with obstacle %u, not in the world",
                   c.obstacle.value);
      }
    }
  }

  CollisionWorld world_;
  std::map<uint32_t, int> obstacles_;  // id -> triangles
  std::map<uint32_t, Body> bodies_;
  uint32_t next_obstacle_ = 0, next_body_ = 0, last_body_ = 0;
  int triangles_ = 0;
};

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach::fuzz;
  FuzzReader in(data, size);
  Run run;
  for (int op = 0; op < kMaxOps && !in.empty(); ++op) {
    switch (in.Byte() % 10) {
      case 0:
      case 1: run.AddPrimitive(in); break;
      case 2: run.AddMesh(in); break;
      case 3: run.RemoveObstacle(in); break;
      case 4: run.AddBody(in); break;
      case 5: run.RemoveBody(in); break;
      case 6: run.SetBones(in); break;
      case 7:
      case 8: run.Query(in); break;
      default: run.SelfPairs(in); break;
    }
    run.CheckCounts();
  }
  return 0;
}
