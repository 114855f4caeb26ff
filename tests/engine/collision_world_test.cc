#include "reach/engine/collision_world.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "engine/allocation_counter.h"
#include "support/office_environment.h"
#include "support/transforms.h"
// White-box oracle for the BVH culling test below (Eigen only, no Bullet).
#include "../../engine/src/collision_geometry.h"

namespace reach {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using testing::At;
using testing::MakeOfficeEnvironment;
using testing::MakeStandingHuman;
using testing::OfficeEnvironment;
using testing::Rot;
using testing::StandingHuman;

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A one-bone body carrying one capsule along its local x axis.
struct Probe {
  CharacterBodyId id;
  std::vector<int> parents{-1};
  std::vector<Isometry3d> rest{Isometry3d::Identity()};
};

Probe AddCapsuleProbe(CollisionWorld& world, double half_length, double radius,
                      const char* name = "probe") {
  Probe p;
  BodyPartDesc part;
  part.name = name;
  part.bone = 0;
  part.a = Vector3d(-half_length, 0, 0);
  part.b = Vector3d(half_length, 0, 0);
  part.radius = radius;
  const AddBodyResult r = world.AddBody(p.parents, p.rest, std::span(&part, 1));
  EXPECT_TRUE(r.ok()) << ToString(r.status);
  p.id = r.id;
  return p;
}

Probe AddHullProbe(CollisionWorld& world, const std::vector<Vector3d>& points) {
  Probe p;
  BodyPartDesc part;
  part.name = "hull";
  part.bone = 0;
  part.shape = PartShape::kHull;
  part.hull_points = points;
  const AddBodyResult r = world.AddBody(p.parents, p.rest, std::span(&part, 1));
  EXPECT_TRUE(r.ok()) << ToString(r.status);
  p.id = r.id;
  return p;
}

std::vector<Vector3d> CubePoints(double half) {
  std::vector<Vector3d> pts;
  for (const double x : {-half, half}) {
    for (const double y : {-half, half}) {
      for (const double z : {-half, half}) pts.emplace_back(x, y, z);
    }
  }
  return pts;
}

// Queries the probe's bone placed at `pose`.
CollisionReport QueryAt(const CollisionWorld& world, const Probe& p, const Isometry3d& pose,
                        std::span<Contact> out, const QueryOptions& options = {}) {
  const BonePlacement placement{0, pose};
  return world.QueryParts(p.id, std::span(&placement, 1), out, options);
}

testing::OfficeMesh TessellatedBox(const char* name, const Vector3d& lo, const Vector3d& hi,
                                   double cell) {
  testing::OfficeMesh mesh{name, {}, {}, true};
  testing::office_detail::MeshBuilder(&mesh, cell).Box(lo, hi);
  return mesh;
}

// ---------------------------------------------------------------------------
// Primitive and mesh obstacles, analytic cases

// A capsule (radius 0.1, along x) above the top face (y = 0.5) of a 1 m cube,
// at signed gaps: separated, touching, overlapping. At -0.15 its axis is
// inside the cube: the box (a solid, EPA) reports the way out, 0.15; a mesh
// (a surface) the radius minus the axis' distance to the nearest face, 0.05.
struct GapCase {
  double gap;
  bool contact;
  double solid_depth, surface_depth;
};
constexpr GapCase kGapCases[] = {{1e-3, false, 0, 0},          {1e-6, false, 0, 0},
                                 {0.0, true, 0, 0},            {-1e-3, true, 1e-3, 1e-3},
                                 {-0.05, true, 0.05, 0.05},    {-0.15, true, 0.15, 0.05}};

void ExpectGapCases(const CollisionWorld& world, const Probe& probe, const char* obstacle,
                    bool solid, double tolerance) {
  for (const GapCase& c : kGapCases) {
    SCOPED_TRACE(::testing::Message() << obstacle << " gap " << c.gap);
    std::array<Contact, 4> out;
    const CollisionReport r = QueryAt(world, probe, At(Vector3d(0.1, 0.6 + c.gap, -0.2)), out);
    ASSERT_EQ(r.status, CollisionStatus::kOk);
    EXPECT_EQ(r.collides, c.contact);
    if (!c.contact) {
      EXPECT_EQ(r.contact_count, 0);
      continue;
    }
    ASSERT_EQ(r.contact_count, 1);
    EXPECT_EQ(out[0].other, obstacle);
    EXPECT_EQ(out[0].part, "probe");
    EXPECT_FALSE(out[0].self());
    EXPECT_NEAR(out[0].depth, solid ? c.solid_depth : c.surface_depth, tolerance);
    EXPECT_NEAR(out[0].point_ws.y(), 0.5, tolerance);
    if (c.gap > -0.1) {  // axis outside
      EXPECT_NEAR(out[0].normal_ws.y(), 1.0, 1e-6);
    }
  }
}

TEST(CollisionWorld, CapsuleAgainstBoxAtKnownDistances) {
  CollisionWorld world;
  ASSERT_TRUE(world.AddBox("box", Isometry3d::Identity(), Vector3d(0.5, 0.5, 0.5)).ok());
  const Probe probe = AddCapsuleProbe(world, 0.2, 0.1);
  ExpectGapCases(world, probe, "box", true, 1e-6);
}

TEST(CollisionWorld, CapsuleAgainstMeshAtKnownDistances) {
  CollisionWorld world;
  const testing::OfficeMesh m =
      TessellatedBox("cube", Vector3d(-0.5, -0.5, -0.5), Vector3d(0.5, 0.5, 0.5), 0.07);
  const AddObstacleResult added = world.AddMesh(m.name, Isometry3d::Identity(), m.vertices,
                                                m.indices);
  ASSERT_TRUE(added.ok());
  EXPECT_EQ(added.triangles, m.triangles());
  EXPECT_EQ(world.TriangleCount(), m.triangles());
  const Probe probe = AddCapsuleProbe(world, 0.2, 0.1);
  ExpectGapCases(world, probe, "cube", false, 1e-12);
}

TEST(CollisionWorld, RotatedBoxEdgeAndMeshPoseAgree) {
  // A cube turned 45 deg about z: its top edge (along z) at y = sqrt(0.5).
  const Isometry3d pose = At(Vector3d(0, 0, 0), Rot(kPi / 4, Vector3d::UnitZ()));
  const double edge = std::sqrt(0.5);
  CollisionWorld box_world, mesh_world;
  ASSERT_TRUE(box_world.AddBox("cube", pose, Vector3d(0.5, 0.5, 0.5)).ok());
  const testing::OfficeMesh m =
      TessellatedBox("cube", Vector3d(-0.5, -0.5, -0.5), Vector3d(0.5, 0.5, 0.5), 0.1);
  ASSERT_TRUE(mesh_world.AddMesh("cube", pose, m.vertices, m.indices).ok());
  for (CollisionWorld* world : {&box_world, &mesh_world}) {
    const Probe probe = AddCapsuleProbe(*world, 0.2, 0.1);
    // The capsule crosses the edge at right angles (its axis along x).
    for (const double gap : {2e-3, 1e-3, -1e-3, -0.02}) {
      SCOPED_TRACE(::testing::Message() << (world == &box_world ? "box" : "mesh") << " gap " << gap);
      std::array<Contact, 2> out;
      const CollisionReport r = QueryAt(*world, probe, At(Vector3d(0, edge + 0.1 + gap, 0.1)), out);
      EXPECT_EQ(r.collides, gap < 0);
      if (gap < 0) {
        ASSERT_EQ(r.contact_count, 1);
        EXPECT_NEAR(out[0].depth, -gap, 1e-6);
        EXPECT_NEAR((out[0].point_ws - Vector3d(0, edge, 0.1)).norm(), 0, 1e-6);
      }
    }
  }
}

TEST(CollisionWorld, ClearanceCountsNearMissesAsContacts) {
  CollisionWorld world;
  ASSERT_TRUE(world.AddBox("box", Isometry3d::Identity(), Vector3d(0.5, 0.5, 0.5)).ok());
  const Probe probe = AddCapsuleProbe(world, 0.2, 0.1);
  std::array<Contact, 1> out;
  QueryOptions options;
  options.clearance = 2e-3;
  CollisionReport r = QueryAt(world, probe, At(Vector3d(0, 0.601, 0)), out, options);
  EXPECT_TRUE(r.collides);
  EXPECT_EQ(out[0].depth, 0.0);
  options.clearance = 0.5e-3;
  r = QueryAt(world, probe, At(Vector3d(0, 0.601, 0)), out, options);
  EXPECT_FALSE(r.collides);
}

TEST(CollisionWorld, SphereAndCapsuleObstacles) {
  CollisionWorld world;
  ASSERT_TRUE(world.AddSphere("ball", Vector3d(0, 1, 0), 0.2).ok());
  // A capsule obstacle along world x (local z turned onto x), at y = -1.
  ASSERT_TRUE(
      world.AddCapsule("pipe", At(Vector3d(0, -1, 0), Rot(kPi / 2, Vector3d::UnitY())), 0.05, 1.0)
          .ok());
  const Probe probe = AddCapsuleProbe(world, 0.3, 0.1);  // along x
  std::array<Contact, 2> out;
  // Above the ball by 1e-3: free; 1e-3 into it: touching.
  EXPECT_FALSE(QueryAt(world, probe, At(Vector3d(0.2, 1.301, 0)), out).collides);
  CollisionReport r = QueryAt(world, probe, At(Vector3d(0.2, 1.299, 0)), out);
  ASSERT_EQ(r.contact_count, 1);
  EXPECT_EQ(out[0].other, "ball");
  EXPECT_NEAR(out[0].depth, 1e-3, 1e-12);
  EXPECT_NEAR(out[0].point_ws.y(), 1.2, 1e-12);
  // Crossing the pipe at right angles (probe turned onto z), 0.1 m above it.
  const Eigen::Matrix3d onto_z = Rot(kPi / 2, Vector3d::UnitY());
  EXPECT_FALSE(QueryAt(world, probe, At(Vector3d(0.4, -0.849, 0), onto_z), out).collides);
  r = QueryAt(world, probe, At(Vector3d(0.4, -0.87, 0), onto_z), out);
  ASSERT_EQ(r.contact_count, 1);
  EXPECT_EQ(out[0].other, "pipe");
  EXPECT_NEAR(out[0].depth, 0.02, 1e-12);
}

// A capsule whose axis runs through a sphere's centre has no closest
// direction: the normal is any perpendicular of the axis, unit for a short
// axis along x and for the longest the world takes (kMaxCollisionCoordinate)
// ending at the centre.
TEST(CollisionWorld, CapsuleThroughASphereCentreHasAUnitNormalAtAnyLength) {
  for (const double length : {1e-6, 0.6, kMaxCollisionCoordinate}) {
    CollisionWorld world;
    ASSERT_TRUE(world.AddSphere("ball", Vector3d(0, 1, 0), 0.2).ok());
    Probe probe;
    BodyPartDesc part;
    part.name = "probe";
    part.bone = 0;
    part.b = Vector3d(length, 0, 0);
    part.radius = 0.1;
    const AddBodyResult added = world.AddBody(probe.parents, probe.rest, std::span(&part, 1));
    ASSERT_TRUE(added.ok()) << ToString(added.status);
    probe.id = added.id;
    std::array<Contact, 2> out;
    for (const Eigen::Matrix3d& turn : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()),
                                        Rot(1.0, Vector3d(0.2, 1, 3))}) {
      // The capsule's middle (or, for the long one, its end a) on the centre.
      const Vector3d on_centre = length > 1 ? Vector3d::Zero() : Vector3d(length / 2, 0, 0);
      const CollisionReport r = QueryAt(world, probe, At(Vector3d(0, 1, 0) - turn * on_centre, turn), out);
      ASSERT_EQ(r.contact_count, 1) << length;
      EXPECT_NEAR(out[0].normal_ws.norm(), 1, 1e-12) << length;
      EXPECT_NEAR(out[0].normal_ws.dot(turn * Vector3d::UnitX()), 0, 1e-12) << length;
      EXPECT_NEAR(out[0].depth, 0.3, 1e-12) << length;
    }
  }
}

TEST(CollisionWorld, HullPartsAgainstBoxesAndMeshes) {
  CollisionWorld world;
  ASSERT_TRUE(world.AddBox("box", At(Vector3d(-2, 0, 0)), Vector3d(0.5, 0.5, 0.5)).ok());
  const testing::OfficeMesh m =
      TessellatedBox("cube", Vector3d(1.5, -0.5, -0.5), Vector3d(2.5, 0.5, 0.5), 0.1);
  ASSERT_TRUE(world.AddMesh("cube", Isometry3d::Identity(), m.vertices, m.indices).ok());
  const Probe probe = AddHullProbe(world, CubePoints(0.1));
  for (const double x : {-2.0, 2.0}) {
    for (const double gap : {1e-3, -1e-2}) {
      SCOPED_TRACE(::testing::Message() << "x " << x << " gap " << gap);
      std::array<Contact, 2> out;
      const CollisionReport r = QueryAt(world, probe, At(Vector3d(x, 0.6 + gap, 0.05)), out);
      EXPECT_EQ(r.collides, gap < 0);
      if (gap < 0) {
        ASSERT_EQ(r.contact_count, 1);
        EXPECT_EQ(out[0].other, x < 0 ? "box" : "cube");
        EXPECT_EQ(out[0].part, "hull");
        EXPECT_NEAR(out[0].depth, -gap, 1e-6);
        EXPECT_NEAR(out[0].normal_ws.y(), 1.0, 1e-6);
      }
    }
  }
}

TEST(CollisionWorld, ClosedMeshReportsPartsSwallowedWhole) {
  const testing::OfficeMesh m =
      TessellatedBox("crate", Vector3d(-0.5, -0.5, -0.5), Vector3d(0.5, 0.5, 0.5), 0.1);
  for (const bool closed : {false, true}) {
    SCOPED_TRACE(closed ? "closed" : "open");
    CollisionWorld world;
    MeshOptions options;
    options.closed = closed;
    ASSERT_TRUE(world.AddMesh("crate", Isometry3d::Identity(), m.vertices, m.indices, options).ok());
    const Probe capsule = AddCapsuleProbe(world, 0.1, 0.05);
    const Probe hull = AddHullProbe(world, CubePoints(0.05));
    // Deep inside, touching no triangle; on a vertex line of the grid too.
    for (const Vector3d& p : {Vector3d(0.013, 0.021, -0.017), Vector3d(0.1, 0.1, 0.1)}) {
      std::array<Contact, 1> out;
      CollisionReport r = QueryAt(world, capsule, At(p), out);
      EXPECT_EQ(r.collides, closed);
      if (closed) {
        EXPECT_EQ(out[0].other, "crate");
        EXPECT_NEAR(out[0].depth, 0.05, 1e-12);  // the documented lower bound
      }
      r = QueryAt(world, hull, At(p), out);
      EXPECT_EQ(r.collides, closed);
    }
    // Outside, within its bounding box's reach: never.
    std::array<Contact, 1> out;
    EXPECT_FALSE(QueryAt(world, capsule, At(Vector3d(0.7, 0.7, 0.7)), out).collides);
  }
}

TEST(CollisionWorld, DegenerateTrianglesAreDroppedAndCounted) {
  CollisionWorld world;
  const std::vector<Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {2, 0, 0}};
  // One good triangle, one with a repeated index, one collinear.
  const std::vector<int> idx = {0, 1, 2, 0, 0, 1, 0, 1, 3};
  const AddObstacleResult r = world.AddMesh("sheet", Isometry3d::Identity(), v, idx);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.triangles, 1);
  EXPECT_EQ(r.degenerate_triangles, 2);
  const Probe probe = AddCapsuleProbe(world, 0.1, 0.05);
  std::array<Contact, 1> out;
  EXPECT_TRUE(QueryAt(world, probe, At(Vector3d(0.2, 0.04, 0.2)), out).collides);
  EXPECT_FALSE(QueryAt(world, probe, At(Vector3d(1.5, 0.04, 0.2)), out).collides);
}

TEST(CollisionWorld, RemovedObstaclesAreNotReported) {
  CollisionWorld world;
  const AddObstacleResult a = world.AddBox("a", Isometry3d::Identity(), Vector3d(1, 1, 1));
  const AddObstacleResult b = world.AddSphere("b", Vector3d(0, 0, 0), 0.5);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a.id, b.id);
  const Probe probe = AddCapsuleProbe(world, 0.1, 0.05);
  std::array<Contact, 4> out;
  EXPECT_EQ(QueryAt(world, probe, Isometry3d::Identity(), out).contact_count, 2);
  EXPECT_EQ(world.RemoveObstacle(a.id), CollisionStatus::kOk);
  EXPECT_EQ(world.RemoveObstacle(a.id), CollisionStatus::kUnknownId);
  EXPECT_EQ(world.ObstacleCount(), 1);
  EXPECT_EQ(world.ObstacleName(a.id), "");
  const CollisionReport r = QueryAt(world, probe, Isometry3d::Identity(), out);
  ASSERT_EQ(r.contact_count, 1);
  EXPECT_EQ(out[0].other, "b");
  EXPECT_EQ(out[0].obstacle, b.id);
  const AddObstacleResult c = world.AddSphere("c", Vector3d(5, 0, 0), 0.5);
  EXPECT_NE(c.id, a.id);  // ids are not reused
}

TEST(CollisionWorld, StopsWhenTheContactBufferIsFull) {
  CollisionWorld world;
  ASSERT_TRUE(world.AddSphere("s1", Vector3d(-0.2, 0, 0), 0.1).ok());
  ASSERT_TRUE(world.AddSphere("s2", Vector3d(0.2, 0, 0), 0.1).ok());
  const Probe probe = AddCapsuleProbe(world, 0.3, 0.05);
  std::array<Contact, 2> out;
  CollisionReport r = QueryAt(world, probe, Isometry3d::Identity(), std::span(out.data(), 0));
  EXPECT_TRUE(r.collides);
  EXPECT_EQ(r.contact_count, 0);
  EXPECT_TRUE(r.truncated);
  r = QueryAt(world, probe, Isometry3d::Identity(), std::span(out.data(), 1));
  EXPECT_EQ(r.contact_count, 1);
  EXPECT_TRUE(r.truncated);
  QueryOptions first;
  first.first_contact_only = true;
  r = QueryAt(world, probe, Isometry3d::Identity(), out, first);
  EXPECT_EQ(r.contact_count, 1);
  r = QueryAt(world, probe, Isometry3d::Identity(), out);
  EXPECT_EQ(r.contact_count, 2);
  QueryOptions no_env;
  no_env.environment = false;
  EXPECT_TRUE(QueryAt(world, probe, Isometry3d::Identity(), out, no_env).free());
}

// ---------------------------------------------------------------------------
// Self-collision

// A chain of four 0.3 m bones along +x (b0 > b1 > b2 > b3) and b4, a child of
// b0 running parallel to b1 0.05 m away (it overlaps b1 and b2 at rest).
struct Chain {
  std::vector<int> parents{-1, 0, 1, 2, 0};
  std::vector<std::string> names{"b0", "b1", "b2", "b3", "b4"};
  std::vector<Isometry3d> rest;
  Chain() {
    for (int i = 0; i < 4; ++i) rest.push_back(At(Vector3d(0.3 * i, 0, 0)));
    rest.push_back(At(Vector3d(0.3, 0.05, 0)));
  }
  // Bone transforms with the rotation about z of each chain joint (FK).
  std::vector<Isometry3d> Bend(const std::array<double, 4>& angles) const {
    std::vector<Isometry3d> out(rest.size());
    for (int i = 0; i < 4; ++i) {
      const Isometry3d local = At(i == 0 ? Vector3d::Zero() : Vector3d(0.3, 0, 0),
                                  Rot(angles[static_cast<size_t>(i)], Vector3d::UnitZ()));
      out[static_cast<size_t>(i)] = i == 0 ? local : out[static_cast<size_t>(i - 1)] * local;
    }
    out[4] = out[0] * At(Vector3d(0.3, 0.05, 0));
    return out;
  }
};

std::vector<BodyPartDesc> ChainParts(const Chain& c, int without_bone = -1) {
  std::vector<BodyPartDesc> parts;
  for (int i = 0; i < 5; ++i) {
    if (i == without_bone) continue;
    BodyPartDesc p;
    p.name = c.names[static_cast<size_t>(i)];
    p.bone = i;
    p.a = Vector3d(0.05, 0, 0);
    p.b = Vector3d(0.25, 0, 0);
    p.radius = 0.04;
    parts.push_back(p);
  }
  return parts;
}

TEST(CollisionWorld, SelfFilterExcludesAdjacentAndRestOverlappingPairs) {
  CollisionWorld world;
  const Chain c;
  const std::vector<BodyPartDesc> parts = ChainParts(c);
  const AddBodyResult r = world.AddBody(c.parents, c.rest, parts);
  ASSERT_TRUE(r.ok());
  const CharacterBodyId id = r.id;
  auto state = [&](const char* a, const char* b) {
    return world.SelfPair(id, world.FindPart(id, a), world.FindPart(id, b));
  };
  EXPECT_EQ(state("b0", "b0"), SelfPairState::kSameBone);
  EXPECT_EQ(state("b0", "b1"), SelfPairState::kAdjacent);
  EXPECT_EQ(state("b2", "b1"), SelfPairState::kAdjacent);
  EXPECT_EQ(state("b4", "b0"), SelfPairState::kAdjacent);
  EXPECT_EQ(state("b4", "b1"), SelfPairState::kRestOverlap);  // parallel, 0.05 apart
  EXPECT_EQ(state("b0", "b2"), SelfPairState::kTested);
  EXPECT_EQ(state("b0", "b3"), SelfPairState::kTested);
  EXPECT_EQ(state("b1", "b3"), SelfPairState::kTested);
  EXPECT_EQ(state("b4", "b3"), SelfPairState::kTested);
  EXPECT_EQ(state("b4", "b2"), SelfPairState::kTested);  // ends 0.1 apart at rest
  EXPECT_EQ(r.tested_pairs, 5);
  // At rest nothing that is tested touches.
  std::array<Contact, 8> out;
  EXPECT_TRUE(world.QueryBody(id, out).free());

  // Grandparents too with adjacent_hops = 2; no rest rule.
  SelfCollisionFilter wide;
  wide.adjacent_hops = 2;
  wide.exclude_rest_overlaps = false;
  const CharacterBodyId id2 = world.AddBody(c.parents, c.rest, parts, wide).id;
  EXPECT_EQ(world.SelfPair(id2, 0, 2), SelfPairState::kAdjacent);
  EXPECT_EQ(world.SelfPair(id2, 4, 1), SelfPairState::kAdjacent);  // siblings under b0
  EXPECT_EQ(world.SelfPair(id2, 0, 3), SelfPairState::kTested);
}

TEST(CollisionWorld, BonesWithoutPartsAreTransparentToAdjacency) {
  CollisionWorld world;
  const Chain c;
  // No part on b1: b0 and b2 are joined through a bare bone.
  const CharacterBodyId id = world.AddBody(c.parents, c.rest, ChainParts(c, 1)).id;
  ASSERT_TRUE(id.valid());
  auto state = [&](const char* a, const char* b) {
    return world.SelfPair(id, world.FindPart(id, a), world.FindPart(id, b));
  };
  EXPECT_EQ(state("b0", "b2"), SelfPairState::kAdjacent);
  EXPECT_EQ(state("b4", "b2"), SelfPairState::kTested);  // b0 lies between them
  EXPECT_EQ(state("b0", "b3"), SelfPairState::kTested);
}

TEST(CollisionWorld, CrossingOfNonAdjacentPartsIsReportedWithNamesAndDepth) {
  CollisionWorld world;
  const Chain c;
  const CharacterBodyId id = world.AddBody(c.parents, c.rest, ChainParts(c)).id;
  // Joint angles (0, 90, 90, 110) deg: b1 runs up, b2 back along -x, and b3
  // down again, leaning toward +x so that its part's end comes within 0.065
  // of b0's part (radii 0.04 + 0.04).
  const std::vector<Isometry3d> folded = c.Bend({0, kPi / 2, kPi / 2, kPi / 2 + 0.35});
  ASSERT_EQ(world.SetBoneTransforms(id, folded), CollisionStatus::kOk);
  std::array<Contact, 8> out;
  const CollisionReport r = world.QueryBody(id, out);
  ASSERT_EQ(r.status, CollisionStatus::kOk);
  ASSERT_EQ(r.contact_count, 1);
  const Contact& k = out[0];
  EXPECT_TRUE(k.self());
  EXPECT_EQ(k.part, "b0");
  EXPECT_EQ(k.other, "b3");
  // Analytic depth: b3's segment against b0's segment (both in the z = 0
  // plane, so they intersect or their ends are closest).
  const Vector3d a0 = folded[0] * Vector3d(0.05, 0, 0), b0 = folded[0] * Vector3d(0.25, 0, 0);
  const Vector3d a3 = folded[3] * Vector3d(0.05, 0, 0), b3 = folded[3] * Vector3d(0.25, 0, 0);
  const double d = std::sqrt(collision_detail::ClosestSegmentSegment(a0, b0, a3, b3).distance_sq);
  EXPECT_GT(0.08 - d, 0.01);
  EXPECT_NEAR(k.depth, 0.08 - d, 1e-12);
  EXPECT_NEAR(k.normal_ws.norm(), 1.0, 1e-12);

  // The same crossing as a limb query: only b3 placed, names from its side.
  ASSERT_EQ(world.SetBoneTransforms(id, c.rest), CollisionStatus::kOk);
  const BonePlacement placed{3, folded[3]};
  const CollisionReport q = world.QueryParts(id, std::span(&placed, 1), out);
  ASSERT_EQ(q.contact_count, 1);
  EXPECT_EQ(out[0].part, "b3");
  EXPECT_EQ(out[0].other, "b0");
  EXPECT_NEAR(out[0].depth, 0.08 - d, 1e-12);
  QueryOptions no_self;
  no_self.self = false;
  EXPECT_TRUE(world.QueryParts(id, std::span(&placed, 1), out, no_self).free());
}

TEST(CollisionWorld, UserCanDisableAndEnableSelfPairs) {
  CollisionWorld world;
  const Chain c;
  const CharacterBodyId id = world.AddBody(c.parents, c.rest, ChainParts(c)).id;
  const BonePlacement placed{3, c.Bend({0, kPi / 2, kPi / 2, kPi / 2 + 0.35})[3]};
  std::array<Contact, 4> out;
  ASSERT_TRUE(world.QueryParts(id, std::span(&placed, 1), out).collides);
  ASSERT_EQ(world.SetSelfPairEnabled(id, 3, 0, false), CollisionStatus::kOk);
  EXPECT_EQ(world.SelfPair(id, 0, 3), SelfPairState::kDisabledByUser);
  EXPECT_TRUE(world.QueryParts(id, std::span(&placed, 1), out).free());
  ASSERT_EQ(world.SetSelfPairEnabled(id, 0, 3, true), CollisionStatus::kOk);
  EXPECT_TRUE(world.QueryParts(id, std::span(&placed, 1), out).collides);
  // Enabling an adjacent pair makes it tested; same-bone pairs never are.
  EXPECT_EQ(world.SetSelfPairEnabled(id, 0, 1, true), CollisionStatus::kOk);
  EXPECT_EQ(world.SelfPair(id, 1, 0), SelfPairState::kTested);
  EXPECT_EQ(world.SetSelfPairEnabled(id, 2, 2, true), CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.SetSelfPairEnabled(id, 0, 9, true), CollisionStatus::kIndexOutOfRange);
  EXPECT_EQ(world.SetSelfPairEnabled(CharacterBodyId{}, 0, 1, true), CollisionStatus::kUnknownId);
}

// The filter's ignored pairs, by part name, are disabled from the start; an
// unknown name fails the body rather than silently testing the pair.
TEST(CollisionWorld, FilterIgnoresNamedPairs) {
  const Chain c;
  const std::vector<BodyPartDesc> parts = ChainParts(c);
  const BonePlacement placed{3, c.Bend({0, kPi / 2, kPi / 2, kPi / 2 + 0.35})[3]};
  std::array<Contact, 4> out;
  CollisionWorld world;
  SelfCollisionFilter filter;
  filter.ignored_pairs = {{parts[3].name, parts[0].name}};
  const AddBodyResult ignored = world.AddBody(c.parents, c.rest, parts, filter);
  ASSERT_TRUE(ignored.ok());
  EXPECT_EQ(world.SelfPair(ignored.id, 0, 3), SelfPairState::kDisabledByUser);
  EXPECT_EQ(world.SelfPair(ignored.id, 3, 0), SelfPairState::kDisabledByUser);
  EXPECT_TRUE(world.QueryParts(ignored.id, std::span(&placed, 1), out).free());
  // The same bend collides without it, and the user can still enable it.
  const AddBodyResult tested = world.AddBody(c.parents, c.rest, parts);
  ASSERT_TRUE(tested.ok());
  EXPECT_EQ(tested.tested_pairs, ignored.tested_pairs + 1);
  EXPECT_TRUE(world.QueryParts(tested.id, std::span(&placed, 1), out).collides);
  ASSERT_EQ(world.SetSelfPairEnabled(ignored.id, 0, 3, true), CollisionStatus::kOk);
  EXPECT_TRUE(world.QueryParts(ignored.id, std::span(&placed, 1), out).collides);
  filter.ignored_pairs = {{parts[3].name, "no such part"}};
  EXPECT_EQ(world.AddBody(c.parents, c.rest, parts, filter).status, CollisionStatus::kInvalidInput);
}

TEST(CollisionWorld, PlacedBonesCarryTheirDescendants) {
  const Chain c;
  // Turning b1 by 45 deg swings b2 and b3 with it; a small ball sits on b3's
  // axis there.
  const std::vector<Isometry3d> bent = c.Bend({0, kPi / 4, 0, 0});
  CollisionWorld world;
  ASSERT_TRUE(world.AddSphere("ball", bent[3] * Vector3d(0.15, 0, 0), 0.02).ok());
  const CharacterBodyId id = world.AddBody(c.parents, c.rest, ChainParts(c)).id;
  std::array<Contact, 4> out;
  const BonePlacement b1{1, bent[1]};
  const CollisionReport r = world.QueryParts(id, std::span(&b1, 1), out);
  ASSERT_EQ(r.contact_count, 1);
  EXPECT_EQ(out[0].part, "b3");
  EXPECT_EQ(out[0].other, "ball");
  EXPECT_NEAR(out[0].depth, 0.06, 1e-12);
  // A bone's own placement wins over its ancestor's: b3 kept at rest.
  const BonePlacement both[2] = {{1, bent[1]}, {3, c.rest[3]}};
  EXPECT_TRUE(world.QueryParts(id, both, out).free());
  // Nothing was stored: the body is still at rest.
  EXPECT_TRUE(world.QueryBody(id, out).free());
}

// ---------------------------------------------------------------------------
// Moving, filtered and attached obstacles

TEST(CollisionWorld, HullObstaclesCollideLikeTheirSolid) {
  CollisionWorld world;
  ASSERT_TRUE(world.AddHull("hull", Isometry3d::Identity(), CubePoints(0.5)).ok());
  ExpectGapCases(world, AddCapsuleProbe(world, 0.2, 0.1), "hull", true, 1e-6);
  // Flat or non-finite point sets are refused with a reason.
  std::vector<Vector3d> flat = CubePoints(0.5);
  for (Vector3d& q : flat) q.y() = 0;
  EXPECT_EQ(world.AddHull("flat", Isometry3d::Identity(), flat).status,
            CollisionStatus::kDegenerateHull);
  std::vector<Vector3d> nan = CubePoints(0.5);
  nan[3].x() = kNaN;
  EXPECT_EQ(world.AddHull("nan", Isometry3d::Identity(), nan).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.ObstacleCount(), 1);
}

// A moved obstacle is met exactly where an obstacle added there would be.
TEST(CollisionWorld, MovedObstaclesAreMetWhereTheyAre) {
  const uint64_t seed = 0x6d6f766564ull;
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random_pose = [&] {
    const Vector3d axis(u(rng), u(rng), u(rng));
    return At(Vector3d(0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)),
              Rot(kPi * u(rng), axis.norm() > 1e-3 ? axis : Vector3d::UnitX()));
  };
  auto add = [](CollisionWorld& w, int kind, const Isometry3d& pose) {
    switch (kind) {
      case 0: return w.AddBox("o", pose, Vector3d(0.1, 0.2, 0.05));
      case 1: return w.AddSphere("o", pose.translation(), 0.12);
      case 2: return w.AddCapsule("o", pose, 0.05, 0.15);
      default: return w.AddHull("o", pose, CubePoints(0.08));
    }
  };
  for (int kind = 0; kind < 4; ++kind) {
    CollisionWorld moved;
    const ObstacleId id = add(moved, kind, Isometry3d::Identity()).id;
    const Probe probe = AddCapsuleProbe(moved, 0.1, 0.04);
    for (int i = 0; i < 50; ++i) {
      SCOPED_TRACE(::testing::Message() << "kind " << kind << " case " << i);
      const Isometry3d pose = random_pose();
      const long before = test::AllocationCount();
      ASSERT_EQ(moved.SetObstacleTransform(id, pose), CollisionStatus::kOk);
      EXPECT_EQ(test::AllocationCount() - before, 0);
      Isometry3d read;
      ASSERT_EQ(moved.GetObstacleTransform(id, &read), CollisionStatus::kOk);
      EXPECT_TRUE(read.isApprox(pose, 0));
      CollisionWorld fresh;
      ASSERT_TRUE(add(fresh, kind, pose).ok());
      const Probe fresh_probe = AddCapsuleProbe(fresh, 0.1, 0.04);
      const Isometry3d at = At(Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)));
      std::array<Contact, 2> a, b;
      const CollisionReport ra = QueryAt(moved, probe, at, a);
      const CollisionReport rb = QueryAt(fresh, fresh_probe, at, b);
      ASSERT_EQ(ra.collides, rb.collides);
      ASSERT_EQ(ra.contact_count, rb.contact_count);
      if (ra.contact_count > 0) {
        EXPECT_EQ(a[0].depth, b[0].depth);
        EXPECT_EQ(a[0].point_ws, b[0].point_ws);
      }
    }
  }
}

TEST(CollisionWorld, MovingAnObstacleGivesAStatusForBadInput) {
  CollisionWorld world;
  const ObstacleId box = world.AddBox("box", Isometry3d::Identity(), Vector3d(1, 1, 1)).id;
  const testing::OfficeMesh cube = TessellatedBox("cube", Vector3d(2, 0, 0), Vector3d(3, 1, 1), 0.5);
  const ObstacleId mesh = world.AddMesh("cube", At(Vector3d(0, 1, 0)), cube.vertices, cube.indices).id;
  Isometry3d nan_pose = Isometry3d::Identity();
  nan_pose.translation().x() = kNaN;
  Isometry3d scaled = Isometry3d::Identity();
  scaled.linear() *= 2;
  EXPECT_EQ(world.SetObstacleTransform(box, nan_pose), CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.SetObstacleTransform(box, scaled), CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.SetObstacleTransform(mesh, Isometry3d::Identity()), CollisionStatus::kNotMovable);
  EXPECT_EQ(world.SetObstacleTransform(ObstacleId{99}, Isometry3d::Identity()),
            CollisionStatus::kUnknownId);
  Isometry3d read;
  ASSERT_EQ(world.GetObstacleTransform(box, &read), CollisionStatus::kOk);
  EXPECT_TRUE(read.isApprox(Isometry3d::Identity(), 0));  // unchanged
  ASSERT_EQ(world.GetObstacleTransform(mesh, &read), CollisionStatus::kOk);
  EXPECT_TRUE(read.isApprox(At(Vector3d(0, 1, 0)), 0));
  ASSERT_EQ(world.RemoveObstacle(box), CollisionStatus::kOk);
  EXPECT_EQ(world.GetObstacleTransform(box, &read), CollisionStatus::kUnknownId);
  EXPECT_EQ(world.SetObstacleTransform(box, Isometry3d::Identity()), CollisionStatus::kUnknownId);
}

TEST(CollisionWorld, ObstaclePairFiltersSkipOnlyTheirParts) {
  const Chain c;
  CollisionWorld world;
  // A ball through b2 and b3 at rest, another one through b0.
  const ObstacleId ball = world.AddSphere("ball", Vector3d(0.9, 0, 0), 0.08).id;
  const ObstacleId other = world.AddSphere("other", Vector3d(0.15, 0, 0), 0.02).id;
  const CharacterBodyId id = world.AddBody(c.parents, c.rest, ChainParts(c)).id;
  const int b2 = world.FindPart(id, "b2"), b3 = world.FindPart(id, "b3");
  std::array<Contact, 8> out;
  auto contacts_with = [&](ObstacleId ob) {
    const CollisionReport r = world.QueryBody(id, out);
    int n = 0;
    for (int i = 0; i < r.contact_count; ++i) n += out[static_cast<size_t>(i)].obstacle == ob;
    return n;
  };
  EXPECT_EQ(contacts_with(ball), 2);
  EXPECT_EQ(world.SetObstaclePairEnabled(id, b3, ball, false), CollisionStatus::kOk);
  EXPECT_FALSE(world.ObstaclePairEnabled(id, b3, ball));
  EXPECT_TRUE(world.ObstaclePairEnabled(id, b2, ball));
  EXPECT_FALSE(world.ObstaclePairEnabled(id, -1, ball));
  EXPECT_EQ(contacts_with(ball), 1);
  const CollisionReport left = world.QueryBody(id, out);
  for (int i = 0; i < left.contact_count; ++i) {
    const Contact& k = out[static_cast<size_t>(i)];
    if (k.obstacle == ball) {
      EXPECT_EQ(k.part, "b2");
    }
  }
  EXPECT_EQ(contacts_with(other), 1);  // other obstacles are untouched
  // The arm search's query skips it too.
  const BonePlacement b3_rest{3, c.rest[3]};
  EXPECT_TRUE(world.QueryParts(id, std::span(&b3_rest, 1), out).free());
  EXPECT_EQ(world.SetObstaclePairEnabled(id, -1, ball, false), CollisionStatus::kOk);
  EXPECT_EQ(contacts_with(ball), 0);
  EXPECT_EQ(world.SetObstaclePairEnabled(id, -1, ball, true), CollisionStatus::kOk);
  EXPECT_EQ(contacts_with(ball), 2);
  EXPECT_TRUE(world.ObstaclePairEnabled(id, -1, ball));
  // Bad input.
  EXPECT_EQ(world.SetObstaclePairEnabled(id, 5, ball, false), CollisionStatus::kIndexOutOfRange);
  EXPECT_EQ(world.SetObstaclePairEnabled(id, -2, ball, false), CollisionStatus::kIndexOutOfRange);
  EXPECT_EQ(world.SetObstaclePairEnabled(id, 0, ObstacleId{77}, false), CollisionStatus::kUnknownId);
  EXPECT_EQ(world.SetObstaclePairEnabled(CharacterBodyId{9}, 0, ball, false),
            CollisionStatus::kUnknownId);
  // A removed obstacle takes its filters with it; a later one is tested.
  ASSERT_EQ(world.SetObstaclePairEnabled(id, b2, ball, false), CollisionStatus::kOk);
  ASSERT_EQ(world.RemoveObstacle(ball), CollisionStatus::kOk);
  EXPECT_FALSE(world.ObstaclePairEnabled(id, b2, ball));
  const ObstacleId again = world.AddSphere("again", Vector3d(0.9, 0, 0), 0.08).id;
  EXPECT_EQ(contacts_with(again), 2);
}

// A box held at the end of the chain: it swings with b3, hits what b3's
// neighbourhood does not, and the body no longer meets it as an obstacle.
TEST(CollisionWorld, AttachedObstaclesMoveWithTheirBone) {
  const Chain c;
  CollisionWorld world;
  const CharacterBodyId id = world.AddBody(c.parents, c.rest, ChainParts(c)).id;
  const int own = world.PartCount(id);
  const Isometry3d in_bone = At(Vector3d(0.35, 0, 0));  // just past b3's end
  const ObstacleId box =
      world.AddBox("box", c.rest[3] * in_bone, Vector3d(0.05, 0.05, 0.05)).id;
  std::array<Contact, 8> out;
  // Before: the body's b3 is clear of the box (0.35 - 0.05 - 0.29 > 0).
  EXPECT_TRUE(world.QueryBody(id, out).free());
  const long before = test::AllocationCount();
  const AttachResult attached = world.AttachObstacle(id, box, 3, in_bone);
  EXPECT_EQ(test::AllocationCount() - before, 0);
  ASSERT_TRUE(attached.ok()) << ToString(attached.status);
  EXPECT_EQ(attached.part, own);
  EXPECT_EQ(world.PartCount(id), own + 1);
  EXPECT_EQ(world.PartName(id, attached.part), "box");
  EXPECT_EQ(world.SelfPair(id, attached.part, world.FindPart(id, "b3")), SelfPairState::kSameBone);
  EXPECT_EQ(world.SelfPair(id, attached.part, world.FindPart(id, "b2")), SelfPairState::kAdjacent);
  EXPECT_EQ(world.SelfPair(id, attached.part, world.FindPart(id, "b0")), SelfPairState::kTested);
  EXPECT_FALSE(world.ObstaclePairEnabled(id, -1, box));

  // A wall where the box goes when b1 turns 90 degrees.
  const std::vector<Isometry3d> bent = c.Bend({0, kPi / 2, 0, 0});
  const Vector3d box_there = bent[3] * in_bone.translation();
  const ObstacleId wall = world.AddSphere("wall", box_there + Vector3d(0, 0.06, 0), 0.02).id;
  const BonePlacement b1{1, bent[1]};
  CollisionReport r = world.QueryParts(id, std::span(&b1, 1), out);
  ASSERT_EQ(r.contact_count, 1);
  EXPECT_EQ(out[0].part, "box");
  EXPECT_EQ(out[0].part_index, attached.part);
  EXPECT_EQ(out[0].bone, 3);
  EXPECT_EQ(out[0].obstacle, wall);
  // b3 folded back along b2, the box meets b1 (and b4 beside it).
  ASSERT_EQ(world.RemoveObstacle(wall), CollisionStatus::kOk);
  const std::vector<Isometry3d> folded = c.Bend({0, 0, 0, kPi});
  ASSERT_EQ(world.SetBoneTransforms(id, folded), CollisionStatus::kOk);
  r = world.QueryBody(id, out);
  bool box_meets_a_part = false;
  for (int i = 0; i < r.contact_count; ++i) {
    const Contact& k = out[static_cast<size_t>(i)];
    box_meets_a_part |= k.self() && (k.part == "box" || k.other == "box");
    EXPECT_NE(k.obstacle, box);  // never the body against its own held box
  }
  EXPECT_TRUE(box_meets_a_part);
  ASSERT_EQ(world.SetBoneTransforms(id, c.rest), CollisionStatus::kOk);

  // Another body still meets the box where the world has it.
  const Probe probe = AddCapsuleProbe(world, 0.02, 0.02);
  EXPECT_TRUE(QueryAt(world, probe, c.rest[3] * in_bone, out).collides);

  // Detached, the slot goes and the box is an obstacle again.
  EXPECT_EQ(world.AttachObstacle(id, box, 3, in_bone).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.DetachObstacle(id, box), CollisionStatus::kOk);
  EXPECT_EQ(world.DetachObstacle(id, box), CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.PartCount(id), own);
  EXPECT_TRUE(world.ObstaclePairEnabled(id, -1, box));
  // Removing an attached obstacle detaches it.
  ASSERT_TRUE(world.AttachObstacle(id, box, 3, in_bone).ok());
  ASSERT_EQ(world.RemoveObstacle(box), CollisionStatus::kOk);
  EXPECT_EQ(world.PartCount(id), own);
  EXPECT_TRUE(world.QueryBody(id, out).free());
}

TEST(CollisionWorld, AttachingGivesAStatusForBadInput) {
  const Chain c;
  CollisionWorld world;
  const CharacterBodyId id = world.AddBody(c.parents, c.rest, ChainParts(c)).id;
  const ObstacleId ball = world.AddSphere("ball", Vector3d(5, 0, 0), 0.1).id;
  const testing::OfficeMesh cube = TessellatedBox("cube", Vector3d(2, 0, 0), Vector3d(3, 1, 1), 0.5);
  const ObstacleId mesh = world.AddMesh("cube", Isometry3d::Identity(), cube.vertices, cube.indices).id;
  Isometry3d nan_pose = Isometry3d::Identity();
  nan_pose.translation().y() = kNaN;
  EXPECT_EQ(world.AttachObstacle(id, mesh, 3, Isometry3d::Identity()).status,
            CollisionStatus::kNotMovable);
  EXPECT_EQ(world.AttachObstacle(id, ball, 5, Isometry3d::Identity()).status,
            CollisionStatus::kIndexOutOfRange);
  EXPECT_EQ(world.AttachObstacle(id, ball, 3, nan_pose).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AttachObstacle(id, ObstacleId{42}, 3, Isometry3d::Identity()).status,
            CollisionStatus::kUnknownId);
  EXPECT_EQ(world.AttachObstacle(CharacterBodyId{42}, ball, 3, Isometry3d::Identity()).status,
            CollisionStatus::kUnknownId);
  EXPECT_EQ(world.DetachObstacle(id, ObstacleId{42}), CollisionStatus::kUnknownId);
  // The slots run out at kMaxBodyParts.
  const int own = world.PartCount(id);
  std::vector<ObstacleId> balls;
  for (int i = world.PartCount(id); i < kMaxBodyParts; ++i) {
    balls.push_back(world.AddSphere("b", Vector3d(5, 1 + i, 0), 0.1).id);
    ASSERT_TRUE(world.AttachObstacle(id, balls.back(), 0, Isometry3d::Identity()).ok());
  }
  const ObstacleId last = world.AddSphere("last", Vector3d(5, 0, 5), 0.1).id;
  EXPECT_EQ(world.AttachObstacle(id, last, 0, Isometry3d::Identity()).status,
            CollisionStatus::kTooManyParts);
  // A freed slot in the middle is reused.
  const int freed = own + 2;
  ASSERT_EQ(world.DetachObstacle(id, balls[2]), CollisionStatus::kOk);
  EXPECT_EQ(world.PartName(id, freed), "");
  const AttachResult reused = world.AttachObstacle(id, last, 0, Isometry3d::Identity());
  ASSERT_TRUE(reused.ok());
  EXPECT_EQ(reused.part, freed);
  EXPECT_EQ(world.PartName(id, freed), "last");
}

// ---------------------------------------------------------------------------
// The office

std::vector<Isometry3d> HumanPose(const StandingHuman& h,
                                  const std::vector<std::pair<const char*, Eigen::Matrix3d>>& rot) {
  std::vector<Isometry3d> out(h.rest_ms.size());
  for (size_t i = 0; i < h.rest_ms.size(); ++i) {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (const auto& [name, m] : rot) {
      if (h.names[i] == name) r = m;
    }
    const int p = h.parents[i];
    if (p < 0) {
      out[i] = At(h.rest_ms[i].translation(), r);
    } else {
      const Vector3d local = h.rest_ms[i].translation() - h.rest_ms[static_cast<size_t>(p)].translation();
      out[i] = out[static_cast<size_t>(p)] * At(local, r);
    }
  }
  return out;
}

struct Office {
  OfficeEnvironment env = MakeOfficeEnvironment();
  StandingHuman human = MakeStandingHuman();
  CollisionWorld world;
  CharacterBodyId body;
  Office() {
    for (const ObstacleId id : testing::AddOfficeEnvironment(world, env)) EXPECT_TRUE(id.valid());
    SkeletonCapsuleFit fit;
    fit.radii = human.radii;
    const std::vector<BodyPartDesc> parts =
        FitCapsulesFromSkeleton(human.parents, human.rest_ms, human.names, fit);
    const AddBodyResult r = world.AddBody(human.parents, human.rest_ms, parts);
    EXPECT_TRUE(r.ok());
    body = r.id;
  }
};

TEST(OfficeEnvironment, HasAtLeast12kTrianglesAndNamedObstacles) {
  const OfficeEnvironment env = MakeOfficeEnvironment();
  EXPECT_GE(env.TriangleCount(), 12000);
  CollisionWorld world;
  for (const ObstacleId id : testing::AddOfficeEnvironment(world, env)) EXPECT_TRUE(id.valid());
  EXPECT_EQ(world.TriangleCount(), env.TriangleCount());
  EXPECT_GE(world.ObstacleCount(), 12);
}

TEST(OfficeEnvironment, CapsuleInsideTheTableReportsTheTable) {
  Office o;
  const Probe probe = AddCapsuleProbe(o.world, 0.1, 0.04, "forearm");
  std::array<Contact, 8> out;
  // Lying on the table top, sunk 1 cm into it, clear of the props on it.
  const Vector3d on_top(0.5, o.env.table_top.max.y() + 0.04 - 0.01, 0.85);
  CollisionReport r = QueryAt(o.world, probe, At(on_top), out);
  ASSERT_EQ(r.contact_count, 1);
  EXPECT_EQ(out[0].other, "table");
  EXPECT_NEAR(out[0].depth, 0.01, 1e-9);
  // Through the table top.
  r = QueryAt(o.world, probe, At(o.env.table_top.center(), Rot(kPi / 2, Vector3d::UnitZ())), out);
  ASSERT_GE(r.contact_count, 1);
  EXPECT_EQ(out[0].other, "table");
  EXPECT_GT(out[0].depth, 0.04);
  // A thin capsule wholly inside the 3 cm slab, touching none of its faces.
  const Probe thin = AddCapsuleProbe(o.world, 0.1, 0.01, "pin");
  r = QueryAt(o.world, thin, At(o.env.table_top.center() + Vector3d(0.013, 0, 0.021)), out);
  ASSERT_EQ(r.contact_count, 1);
  EXPECT_EQ(out[0].other, "table");
  // Free space in front of the character: nothing.
  EXPECT_TRUE(QueryAt(o.world, probe, At(o.env.free_space.center()), out).free());
}

TEST(OfficeEnvironment, RandomCapsulesInTheFreeSpaceTouchNothing) {
  Office o;
  const Probe probe = AddCapsuleProbe(o.world, 0.06, 0.03);
  const uint64_t seed = 20240611;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  // Keep the whole capsule (reach 0.09 m) inside the free region.
  const Vector3d lo = o.env.free_space.min + Vector3d::Constant(0.09);
  const Vector3d hi = o.env.free_space.max - Vector3d::Constant(0.09);
  std::array<Contact, 1> out;
  for (int i = 0; i < 300; ++i) {
    const Vector3d p = lo + (hi - lo).cwiseProduct(Vector3d(unit(rng), unit(rng), unit(rng)));
    const Eigen::Matrix3d rot =
        Eigen::Quaterniond(Eigen::Vector4d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5,
                                           unit(rng) - 0.5)
                               .normalized())
            .toRotationMatrix();
    EXPECT_TRUE(QueryAt(o.world, probe, At(p, rot), out).free())
        << "seed " << seed << " case " << i << " at " << p.transpose();
  }
}

TEST(OfficeEnvironment, StandingCharacterIsFreeInTPoseAndArmsDown) {
  Office o;
  std::array<Contact, 16> out;
  CollisionReport r = o.world.QueryBody(o.body, out);
  EXPECT_TRUE(r.free()) << (r.contact_count > 0 ? std::string(out[0].part) + " / " +
                                                      std::string(out[0].other)
                                                : std::string());
  const std::vector<Isometry3d> down = HumanPose(
      o.human, {{"upperarm_l", Rot(-kPi / 2 + 0.12, Vector3d::UnitZ())},
                {"upperarm_r", Rot(kPi / 2 - 0.12, Vector3d::UnitZ())}});
  ASSERT_EQ(o.world.SetBoneTransforms(o.body, down), CollisionStatus::kOk);
  r = o.world.QueryBody(o.body, out);
  EXPECT_TRUE(r.free()) << (r.contact_count > 0 ? std::string(out[0].part) + " / " +
                                                      std::string(out[0].other)
                                                : std::string());
}

// Placements of the right upper arm, forearm and hand from the shoulder
// along two directions (world), as a limb solver would give them.
std::vector<BonePlacement> RightArm(const StandingHuman& h, const Vector3d& shoulder,
                                    const Vector3d& upper_dir, const Vector3d& lower_dir) {
  const Vector3d rest_dir = -Vector3d::UnitX();  // the right arm's bones run along -x
  const Eigen::Matrix3d ru = Eigen::Quaterniond::FromTwoVectors(rest_dir, upper_dir).toRotationMatrix();
  const Eigen::Matrix3d rl = Eigen::Quaterniond::FromTwoVectors(rest_dir, lower_dir).toRotationMatrix();
  const Vector3d elbow = shoulder + 0.30 * upper_dir.normalized();
  const Vector3d wrist = elbow + 0.26 * lower_dir.normalized();
  return {{h.Find("upperarm_r"), At(shoulder, ru)},
          {h.Find("lowerarm_r"), At(elbow, rl)},
          {h.Find("hand_r"), At(wrist, rl)}};
}

TEST(OfficeEnvironment, ArmIntoTheTableAndAcrossTheChestAreReported) {
  Office o;
  const StandingHuman& h = o.human;
  std::array<Contact, 16> out;
  // Leaning 45 deg forward (the whole body turns about the pelvis), the
  // right arm hangs down over the table and its hand goes through the top.
  const std::vector<Isometry3d> lean = HumanPose(h, {{"pelvis", Rot(kPi / 4, Vector3d::UnitX())}});
  ASSERT_EQ(o.world.SetBoneTransforms(o.body, lean), CollisionStatus::kOk);
  ASSERT_TRUE(o.world.QueryBody(o.body, out).free());
  const Vector3d shoulder = lean[static_cast<size_t>(h.Find("upperarm_r"))].translation();
  const Vector3d down(0, -1, 0.35);
  CollisionReport r = o.world.QueryParts(o.body, RightArm(h, shoulder, down, down), out);
  ASSERT_TRUE(r.collides);
  bool table = false;
  for (int i = 0; i < r.contact_count; ++i) {
    const Contact& k = out[static_cast<size_t>(i)];
    table = table || (k.other == "table" && k.part == "hand_r");
  }
  EXPECT_TRUE(table);
  // Upright, the forearm folded across the chest: self-collision.
  ASSERT_EQ(o.world.SetBoneTransforms(o.body, h.rest_ms), CollisionStatus::kOk);
  const Vector3d rest_shoulder = h.rest_ms[static_cast<size_t>(h.Find("upperarm_r"))].translation();
  r = o.world.QueryParts(o.body, RightArm(h, rest_shoulder, Vector3d(0, -0.3, 1), Vector3d(1, 0, -0.8)),
                         out);
  ASSERT_TRUE(r.collides);
  bool chest = false;
  for (int i = 0; i < r.contact_count; ++i) {
    const Contact& k = out[static_cast<size_t>(i)];
    EXPECT_TRUE(k.self()) << k.part << " / " << k.other;
    chest = chest || k.other == "spine_03";
  }
  EXPECT_TRUE(chest);
}

// The tick path: bone updates and both queries, free and colliding, capsule
// and hull parts, allocate nothing.
TEST(OfficeEnvironment, QueriesAndBoneUpdatesAllocateNothing) {
  Office o;
  const StandingHuman& h = o.human;
  std::vector<BodyPartDesc> hulls =
      FitCapsulesFromSkeleton(h.parents, h.rest_ms, h.names, SkeletonCapsuleFit{});
  for (BodyPartDesc& p : hulls) {
    p.shape = PartShape::kHull;
    p.hull_points = CubePoints(0.03);
    for (Vector3d& q : p.hull_points) q += 0.5 * (p.a + p.b);
  }
  const CharacterBodyId hull_body = o.world.AddBody(h.parents, h.rest_ms, hulls).id;
  ASSERT_TRUE(hull_body.valid());
  const std::vector<Isometry3d> lean = HumanPose(h, {{"pelvis", Rot(kPi / 4, Vector3d::UnitX())}});
  const Vector3d shoulder = lean[static_cast<size_t>(h.Find("upperarm_r"))].translation();
  const Vector3d down(0, -1, 0.35);
  const std::vector<BonePlacement> into_table = RightArm(h, shoulder, down, down);
  const std::vector<BonePlacement> free_arm =
      RightArm(h, shoulder, Vector3d(0, 0, 1), Vector3d(0, 0.2, 1));
  std::array<Contact, 8> out;
  QueryOptions first;
  first.first_contact_only = true;
  int collisions = 0;
  const long before = test::AllocationCount();
  for (const CharacterBodyId body : {o.body, hull_body}) {
    EXPECT_EQ(o.world.SetBoneTransforms(body, lean), CollisionStatus::kOk);
    EXPECT_EQ(o.world.SetBoneTransforms(body, Isometry3d::Identity(), lean), CollisionStatus::kOk);
    for (const QueryOptions& options : {QueryOptions{}, first}) {
      collisions += o.world.QueryParts(body, into_table, out, options).collides ? 1 : 0;
      collisions += o.world.QueryParts(body, free_arm, out, options).collides ? 1 : 0;
      collisions += o.world.QueryBody(body, out, options).collides ? 1 : 0;
    }
  }
  const long after = test::AllocationCount();
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(collisions, 4);  // into the table, twice for each body
}

// Whatever the BVH culls, a brute force over every triangle agrees with.
TEST(OfficeEnvironment, MeshQueriesMatchABruteForceOverAllTriangles) {
  const OfficeEnvironment env = MakeOfficeEnvironment();
  CollisionWorld world;
  std::vector<const testing::OfficeMesh*> meshes;
  for (const testing::OfficeMesh& m : env.meshes) {
    MeshOptions open;  // surfaces only: the brute force knows no containment
    ASSERT_TRUE(world.AddMesh(m.name, Isometry3d::Identity(), m.vertices, m.indices, open).ok());
    meshes.push_back(&m);
  }
  const double radius = 0.03;
  const Probe probe = AddCapsuleProbe(world, 0.1, radius);
  const uint64_t seed = 7;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-1.2, 1.4), y(0.0, 2.0), z(-0.6, 1.5);
  int hits = 0;
  for (int i = 0; i < 100; ++i) {
    const Vector3d p(x(rng), y(rng), z(rng));
    const Eigen::Matrix3d rot = Rot(x(rng) * 3, Vector3d(y(rng) - 1, z(rng), 0.5));
    const Vector3d a = At(p, rot) * Vector3d(-0.1, 0, 0), b = At(p, rot) * Vector3d(0.1, 0, 0);
    double brute = INFINITY;
    std::string_view nearest;
    for (const testing::OfficeMesh* m : meshes) {
      for (size_t t = 0; t < m->indices.size(); t += 3) {
        const auto& v = m->vertices;
        const collision_detail::SegmentTriangle st = collision_detail::ClosestSegmentTriangle(
            a, b, v[static_cast<size_t>(m->indices[t])], v[static_cast<size_t>(m->indices[t + 1])],
            v[static_cast<size_t>(m->indices[t + 2])]);
        const double d = std::sqrt(st.closest.distance_sq);
        if (d < brute) {
          brute = d;
          nearest = m->name;
        }
      }
    }
    std::array<Contact, 16> out;
    const CollisionReport r = QueryAt(world, probe, At(p, rot), out);
    SCOPED_TRACE(::testing::Message() << "seed " << seed << " case " << i);
    EXPECT_EQ(r.collides, brute <= radius + kContactTolerance) << brute;
    if (r.collides) {
      ++hits;
      bool named = false;
      for (int k = 0; k < r.contact_count; ++k) named = named || out[static_cast<size_t>(k)].other == nearest;
      EXPECT_TRUE(named) << nearest;
    }
  }
  EXPECT_GT(hits, 5);  // the sample does exercise contacts
}

TEST(OfficeEnvironment, ConcurrentQueriesMatchSequentialOnes) {
  Office o;
  const StandingHuman& h = o.human;
  const int arm[3] = {h.Find("upperarm_r"), h.Find("lowerarm_r"), h.Find("hand_r")};
  // Arm placements sweeping down through the table and across the body.
  std::vector<std::array<BonePlacement, 3>> cases;
  for (int i = 0; i < 40; ++i) {
    const std::vector<Isometry3d> pose = HumanPose(
        h, {{"upperarm_r", Rot(0.08 * i, Vector3d::UnitY()) * Rot(0.03 * i, Vector3d::UnitZ())},
            {"lowerarm_r", Rot(-0.05 * i, Vector3d::UnitY())}});
    std::array<BonePlacement, 3> c;
    for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] = {arm[k], pose[static_cast<size_t>(arm[k])]};
    cases.push_back(c);
  }
  struct Result {
    bool collides = false;
    int count = 0;
    double depth = 0;
    std::string other;
  };
  auto run = [&](size_t i) {
    std::array<Contact, 8> out;
    const CollisionReport r = o.world.QueryParts(o.body, cases[i], out);
    Result res{r.collides, r.contact_count, r.contact_count > 0 ? out[0].depth : 0.0,
               r.contact_count > 0 ? std::string(out[0].other) : std::string()};
    return res;
  };
  std::vector<Result> sequential;
  int colliding = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    sequential.push_back(run(i));
    colliding += sequential.back().collides ? 1 : 0;
  }
  EXPECT_GT(colliding, 0);
  EXPECT_LT(colliding, static_cast<int>(cases.size()));
  std::vector<std::vector<Result>> parallel(4, std::vector<Result>(cases.size()));
  std::vector<std::thread> threads;
  for (size_t t = 0; t < parallel.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < 5; ++rep) {
        for (size_t i = 0; i < cases.size(); ++i) parallel[t][(i + t) % cases.size()] = run((i + t) % cases.size());
      }
    });
  }
  for (std::thread& th : threads) th.join();
  for (size_t t = 0; t < parallel.size(); ++t) {
    for (size_t i = 0; i < cases.size(); ++i) {
      SCOPED_TRACE(::testing::Message() << "thread " << t << " case " << i);
      EXPECT_EQ(parallel[t][i].collides, sequential[i].collides);
      EXPECT_EQ(parallel[t][i].count, sequential[i].count);
      EXPECT_EQ(parallel[t][i].depth, sequential[i].depth);  // bit-identical
      EXPECT_EQ(parallel[t][i].other, sequential[i].other);
    }
  }
}

// ---------------------------------------------------------------------------
// Fitting

TEST(FitCapsulesFromSkeleton, SpansJointToChildJointWithTheGivenOrFractionRadius) {
  const StandingHuman h = MakeStandingHuman();
  const std::vector<BodyPartDesc> fraction =
      FitCapsulesFromSkeleton(h.parents, h.rest_ms, h.names);
  SkeletonCapsuleFit given;
  given.radii = h.radii;
  const std::vector<BodyPartDesc> radii = FitCapsulesFromSkeleton(h.parents, h.rest_ms, h.names, given);
  ASSERT_EQ(fraction.size(), h.names.size());  // every bone has a length
  ASSERT_EQ(radii.size(), h.names.size());
  auto find = [](const std::vector<BodyPartDesc>& parts, const char* name) -> const BodyPartDesc& {
    for (const BodyPartDesc& p : parts) {
      if (p.name == name) return p;
    }
    ADD_FAILURE() << name;
    return parts.front();
  };
  const int ua = h.Find("upperarm_l");
  const Vector3d shoulder = h.rest_ms[static_cast<size_t>(ua)].translation();
  const Vector3d elbow = h.rest_ms[static_cast<size_t>(h.Find("lowerarm_l"))].translation();
  const BodyPartDesc& u = find(fraction, "upperarm_l");
  EXPECT_EQ(u.bone, ua);
  EXPECT_NEAR(u.radius, 0.15 * 0.30, 1e-12);
  // Capsule ends (segment ends pushed out by the radius) at the two joints.
  const Isometry3d& bone = h.rest_ms[static_cast<size_t>(ua)];
  const Vector3d dir = (elbow - shoulder).normalized();
  EXPECT_NEAR((bone * u.a - u.radius * dir - shoulder).norm(), 0, 1e-12);
  EXPECT_NEAR((bone * u.b + u.radius * dir - elbow).norm(), 0, 1e-12);
  EXPECT_NEAR(find(radii, "upperarm_l").radius, 0.045, 1e-12);
  // A leaf (the hand) continues its parent for 0.6 of its length.
  const BodyPartDesc& hand = find(fraction, "hand_l");
  const Isometry3d& hb = h.rest_ms[static_cast<size_t>(h.Find("hand_l"))];
  EXPECT_NEAR((hb * hand.b + hand.radius * dir - hb.translation()).norm(), 0.6 * 0.26, 1e-12);
  // Several children: toward their centroid; short segments become spheres.
  const BodyPartDesc& chest = find(radii, "spine_03");
  EXPECT_EQ(chest.a, chest.b);
  SkeletonCapsuleFit no_leaves;
  no_leaves.leaf_length_fraction = 0;
  EXPECT_EQ(FitCapsulesFromSkeleton(h.parents, h.rest_ms, h.names, no_leaves).size(),
            h.names.size() - 5);  // head, hands, balls
}

TEST(FitCapsulesFromSkeleton, InvalidInputGivesNoParts) {
  const StandingHuman h = MakeStandingHuman();
  std::vector<int> cyclic = h.parents;
  cyclic[0] = 3;
  EXPECT_TRUE(FitCapsulesFromSkeleton(cyclic, h.rest_ms, h.names).empty());
  std::vector<Isometry3d> nan_rest = h.rest_ms;
  nan_rest[2].translation().x() = kNaN;
  EXPECT_TRUE(FitCapsulesFromSkeleton(h.parents, nan_rest, h.names).empty());
  EXPECT_TRUE(FitCapsulesFromSkeleton(h.parents, std::span(h.rest_ms).first(3), h.names).empty());
  SkeletonCapsuleFit bad;
  bad.radii = std::span(h.radii).first(2);
  EXPECT_TRUE(FitCapsulesFromSkeleton(h.parents, h.rest_ms, h.names, bad).empty());
}

// A skinned mesh: a cylinder of radius `r` around each limb bone of the
// standing human, each vertex weighted 0.8 to its bone and 0.2 to the parent.
struct SkinnedArm {
  std::vector<Vector3d> vertices;
  std::vector<VertexInfluences> influences;
};

SkinnedArm MakeSkinnedArm(const StandingHuman& h, const char* bone_name, double r,
                          int rings = 20) {
  SkinnedArm s;
  const int bone = h.Find(bone_name);
  int child = -1;
  for (size_t i = 0; i < h.parents.size(); ++i) {
    if (h.parents[i] == bone) child = static_cast<int>(i);
  }
  const Vector3d p = h.rest_ms[static_cast<size_t>(bone)].translation();
  const Vector3d q = h.rest_ms[static_cast<size_t>(child)].translation();
  const Vector3d axis = (q - p).normalized();
  const Vector3d u = collision_detail::AnyPerpendicular(axis), v = axis.cross(u);
  for (int ring = 0; ring <= rings; ++ring) {
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * kPi * k / 24;
      s.vertices.push_back(p + (q - p) * ring / static_cast<double>(rings) +
                           r * (std::cos(a) * u + std::sin(a) * v));
      VertexInfluences w;
      w.bones[0] = h.parents[static_cast<size_t>(bone)];
      w.weights[0] = 0.2;
      w.bones[1] = bone;
      w.weights[1] = 0.8;
      s.influences.push_back(w);
    }
  }
  return s;
}

TEST(FitPartsFromMesh, CapsuleFollowsTheBoneWithTheSkinRadius) {
  const StandingHuman h = MakeStandingHuman();
  const SkinnedArm s = MakeSkinnedArm(h, "lowerarm_r", 0.035);
  MeshPartFit fit;
  fit.extent_percentile = 0;
  const std::vector<BodyPartDesc> parts =
      FitPartsFromMesh(h.parents, h.rest_ms, h.names, s.vertices, s.influences, fit);
  ASSERT_EQ(parts.size(), 1u);
  const BodyPartDesc& p = parts[0];
  EXPECT_EQ(p.name, "lowerarm_r");
  EXPECT_EQ(p.shape, PartShape::kCapsule);
  EXPECT_NEAR(p.radius, 0.035, 1e-9);
  const Isometry3d& bone = h.rest_ms[static_cast<size_t>(h.Find("lowerarm_r"))];
  const Vector3d elbow = bone.translation();
  const Vector3d wrist = h.rest_ms[static_cast<size_t>(h.Find("hand_r"))].translation();
  const Vector3d dir = (wrist - elbow).normalized();
  EXPECT_NEAR((bone * p.a - (elbow + 0.035 * dir)).norm(), 0, 1e-9);
  EXPECT_NEAR((bone * p.b - (wrist - 0.035 * dir)).norm(), 0, 1e-9);
}

TEST(FitPartsFromMesh, HullsCollideLikeTheSkin) {
  const StandingHuman h = MakeStandingHuman();
  MeshPartFit fit;
  fit.hulls = true;
  // Two rings of 24 (48 points, kept as they are) and 21 rings (504 points,
  // reduced to their support points in Bullet's 42 directions).
  for (const int rings : {1, 20}) {
    SCOPED_TRACE(::testing::Message() << "rings " << rings);
    const SkinnedArm s = MakeSkinnedArm(h, "upperarm_l", 0.05, rings);
    const std::vector<BodyPartDesc> parts =
        FitPartsFromMesh(h.parents, h.rest_ms, h.names, s.vertices, s.influences, fit);
    ASSERT_EQ(parts.size(), 1u);
    ASSERT_EQ(parts[0].shape, PartShape::kHull);
    CollisionWorld world;
    const AddBodyResult body = world.AddBody(h.parents, h.rest_ms, parts);
    ASSERT_TRUE(body.ok()) << ToString(body.status);
    // The skin's top line is at y = 1.45 + 0.05; a shelf 0.04 above it.
    ASSERT_TRUE(world.AddBox("shelf", At(Vector3d(0.35, 1.6, 0)), Vector3d(0.2, 0.06, 0.2)).ok());
    std::array<Contact, 2> out;
    EXPECT_TRUE(world.QueryBody(body.id, out).free());
    // Raised by 0.05, the arm sinks 0.01 into the shelf.
    const BonePlacement up{h.Find("upperarm_l"), At(Vector3d(0.20, 1.50, 0))};
    const CollisionReport r = world.QueryParts(body.id, std::span(&up, 1), out);
    ASSERT_EQ(r.contact_count, 1);
    EXPECT_EQ(out[0].part, "upperarm_l");
    EXPECT_EQ(out[0].other, "shelf");
    // Exact with every point; the reduced hull may lose the top vertices
    // (the next ones down are 0.05 (1 - cos 15 deg) = 1.7 mm lower).
    EXPECT_NEAR(out[0].depth, 0.01, rings == 1 ? 1e-6 : 2e-3);
  }
}

// A vertex shared half and half goes to the same bone (the child) whatever
// the order of its influences and whatever float rounding its weights took:
// a rig read from a glTF (float weights) fits the parts its .X fits.
TEST(FitPartsFromMesh, HalfAndHalfVerticesGoToTheChildInAnyOrderAndRounding) {
  const StandingHuman h = MakeStandingHuman();
  SkinnedArm s = MakeSkinnedArm(h, "lowerarm_r", 0.035);
  for (VertexInfluences& w : s.influences) w.weights[0] = w.weights[1] = 0.5;
  const std::vector<BodyPartDesc> reference = FitPartsFromMesh(h.parents, h.rest_ms, h.names, s.vertices, s.influences);
  ASSERT_EQ(reference.size(), 1u);
  EXPECT_EQ(reference[0].name, "lowerarm_r");
  SkinnedArm other = s;
  for (size_t v = 0; v < other.influences.size(); ++v) {
    VertexInfluences& w = other.influences[v];
    std::swap(w.bones[0], w.bones[1]);
    // The float of 0.5 on one side, a float's rounding off on the other.
    w.weights[v % 2] = static_cast<double>(static_cast<float>(0.5 / 0.99999997)) * 0.99999997;
  }
  const std::vector<BodyPartDesc> parts = FitPartsFromMesh(h.parents, h.rest_ms, h.names, other.vertices, other.influences);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, reference[0].name);
  EXPECT_LT((parts[0].a - reference[0].a).norm(), 1e-12);
  EXPECT_LT((parts[0].b - reference[0].b).norm(), 1e-12);
  EXPECT_NEAR(parts[0].radius, reference[0].radius, 1e-12);
}

TEST(FitPartsFromMesh, InvalidInputGivesNoParts) {
  const StandingHuman h = MakeStandingHuman();
  SkinnedArm s = MakeSkinnedArm(h, "upperarm_l", 0.05);
  EXPECT_TRUE(FitPartsFromMesh(h.parents, h.rest_ms, h.names, s.vertices,
                               std::span(s.influences).first(3))
                  .empty());
  SkinnedArm nan = s;
  nan.vertices[5].y() = kNaN;
  EXPECT_TRUE(FitPartsFromMesh(h.parents, h.rest_ms, h.names, nan.vertices, nan.influences).empty());
  SkinnedArm far = s;
  far.influences[5].bones[2] = 99;
  far.influences[5].weights[2] = 0.1;
  EXPECT_TRUE(FitPartsFromMesh(h.parents, h.rest_ms, h.names, far.vertices, far.influences).empty());
  SkinnedArm negative = s;
  negative.influences[5].weights[0] = -1;
  EXPECT_TRUE(
      FitPartsFromMesh(h.parents, h.rest_ms, h.names, negative.vertices, negative.influences).empty());
}

// ---------------------------------------------------------------------------
// Bad input

TEST(CollisionWorld, BadObstaclesAreRefusedWithAReason) {
  CollisionWorld world;
  Isometry3d nan_pose = Isometry3d::Identity();
  nan_pose.translation().x() = kNaN;
  Isometry3d scaled = Isometry3d::Identity();
  scaled.linear() *= 2.0;
  EXPECT_EQ(world.AddBox("b", nan_pose, Vector3d(1, 1, 1)).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddBox("b", scaled, Vector3d(1, 1, 1)).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddBox("b", Isometry3d::Identity(), Vector3d(1, 0, 1)).status,
            CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddSphere("s", Vector3d(kNaN, 0, 0), 1).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddSphere("s", Vector3d::Zero(), -1).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddCapsule("c", Isometry3d::Identity(), 0.1, -1).status,
            CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddCapsule("c", Isometry3d::Identity(), INFINITY, 1).status,
            CollisionStatus::kInvalidInput);

  const std::vector<Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(world.AddMesh("m", Isometry3d::Identity(), {}, {}).status, CollisionStatus::kEmptyMesh);
  EXPECT_EQ(world.AddMesh("m", Isometry3d::Identity(), v, {}).status, CollisionStatus::kEmptyMesh);
  const std::vector<int> flat = {0, 1, 1};
  EXPECT_EQ(world.AddMesh("m", Isometry3d::Identity(), v, flat).status, CollisionStatus::kEmptyMesh);
  const std::vector<int> out_of_range = {0, 1, 3};
  EXPECT_EQ(world.AddMesh("m", Isometry3d::Identity(), v, out_of_range).status,
            CollisionStatus::kIndexOutOfRange);
  const std::vector<int> negative = {0, -1, 2};
  EXPECT_EQ(world.AddMesh("m", Isometry3d::Identity(), v, negative).status,
            CollisionStatus::kIndexOutOfRange);
  const std::vector<int> ragged = {0, 1, 2, 0};
  EXPECT_EQ(world.AddMesh("m", Isometry3d::Identity(), v, ragged).status,
            CollisionStatus::kInvalidInput);
  std::vector<Vector3d> nan_vertex = v;
  nan_vertex[1].z() = kNaN;
  const std::vector<int> tri = {0, 1, 2};
  EXPECT_EQ(world.AddMesh("m", Isometry3d::Identity(), nan_vertex, tri).status,
            CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddMesh("m", nan_pose, v, tri).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.ObstacleCount(), 0);
  EXPECT_EQ(world.RemoveObstacle(ObstacleId{}), CollisionStatus::kUnknownId);
  EXPECT_EQ(world.RemoveObstacle(ObstacleId{42}), CollisionStatus::kUnknownId);
  EXPECT_STREQ(ToString(CollisionStatus::kIndexOutOfRange), "index_out_of_range");
}

TEST(CollisionWorld, BadBodiesAreRefusedWithAReason) {
  CollisionWorld world;
  const Chain c;
  const std::vector<BodyPartDesc> parts = ChainParts(c);
  std::vector<int> cyclic = c.parents;
  cyclic[1] = 3;
  EXPECT_EQ(world.AddBody(cyclic, c.rest, parts).status, CollisionStatus::kInvalidSkeleton);
  std::vector<int> far = c.parents;
  far[2] = 7;
  EXPECT_EQ(world.AddBody(far, c.rest, parts).status, CollisionStatus::kInvalidSkeleton);
  EXPECT_EQ(world.AddBody(c.parents, std::span(c.rest).first(2), parts).status,
            CollisionStatus::kInvalidSkeleton);
  // A bone whose parent comes after it, that parent's out of range: a walk
  // up from the first bone would read far past the array.
  std::vector<int> later = c.parents;
  later[0] = 2;
  later[2] = 1 << 28;
  EXPECT_EQ(world.AddBody(later, c.rest, parts).status, CollisionStatus::kInvalidSkeleton);
  std::vector<Isometry3d> nan_rest = c.rest;
  nan_rest[1](0, 0) = kNaN;
  EXPECT_EQ(world.AddBody(c.parents, nan_rest, parts).status, CollisionStatus::kInvalidInput);
  std::vector<BodyPartDesc> bad = parts;
  bad[2].bone = 5;
  EXPECT_EQ(world.AddBody(c.parents, c.rest, bad).status, CollisionStatus::kIndexOutOfRange);
  bad = parts;
  bad[1].radius = 0;
  EXPECT_EQ(world.AddBody(c.parents, c.rest, bad).status, CollisionStatus::kInvalidInput);
  bad = parts;
  bad[1].a.y() = INFINITY;
  EXPECT_EQ(world.AddBody(c.parents, c.rest, bad).status, CollisionStatus::kInvalidInput);
  bad = parts;
  bad[0].shape = PartShape::kHull;
  bad[0].hull_points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};  // flat
  EXPECT_EQ(world.AddBody(c.parents, c.rest, bad).status, CollisionStatus::kDegenerateHull);
  const std::vector<BodyPartDesc> many(kMaxBodyParts + 1, parts[0]);
  EXPECT_EQ(world.AddBody(c.parents, c.rest, many).status, CollisionStatus::kTooManyParts);
  SelfCollisionFilter filter;
  filter.rest_clearance = -1;
  EXPECT_EQ(world.AddBody(c.parents, c.rest, parts, filter).status, CollisionStatus::kInvalidInput);
  // A body with no parts is valid and never collides.
  const AddBodyResult empty = world.AddBody(c.parents, c.rest, {});
  ASSERT_TRUE(empty.ok());
  std::array<Contact, 1> out;
  EXPECT_TRUE(world.QueryBody(empty.id, out).free());
}

// Finite values past kMaxCollisionCoordinate are refused everywhere a
// position or a size comes in: a capsule part of radius 1e308 at 1e308 was taken, and its
// contact with a sphere had a NaN point.
TEST(CollisionWorld, ValuesBeyondTheCoordinateRangeAreRefused) {
  constexpr double kMax = kMaxCollisionCoordinate, kBeyond = 1.5 * kMax, kHuge = 1.7976931348623157e308;
  CollisionWorld world;
  Isometry3d far = Isometry3d::Identity();
  far.translation().y() = kBeyond;
  Isometry3d edge = Isometry3d::Identity();
  edge.translation().y() = -kMax;
  EXPECT_TRUE(world.AddBox("edge", edge, Vector3d(1, 1, kMax)).ok());
  EXPECT_EQ(world.AddBox("b", far, Vector3d(1, 1, 1)).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddBox("b", Isometry3d::Identity(), Vector3d(1, kBeyond, 1)).status,
            CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddSphere("s", Vector3d(0, 0, kHuge), 1).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddSphere("s", Vector3d::Zero(), kHuge).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddCapsule("c", Isometry3d::Identity(), kBeyond, 1).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.AddCapsule("c", Isometry3d::Identity(), 0.1, kBeyond).status, CollisionStatus::kInvalidInput);
  const std::vector<Vector3d> far_point = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, kBeyond}};
  EXPECT_EQ(world.AddHull("h", Isometry3d::Identity(), far_point).status, CollisionStatus::kInvalidInput);
  const std::vector<int> tri = {0, 1, 3};
  EXPECT_EQ(world.AddMesh("m", Isometry3d::Identity(), far_point, tri).status, CollisionStatus::kInvalidInput);
  const AddObstacleResult sphere = world.AddSphere("s", Vector3d(1.5, 1.5, 1.5), 1);
  ASSERT_TRUE(sphere.ok());
  EXPECT_EQ(world.SetObstacleTransform(sphere.id, far), CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.ObstacleCount(), 2);

  const Chain c;
  std::vector<BodyPartDesc> parts = ChainParts(c);
  std::vector<BodyPartDesc> bad = parts;
  bad[2].a = bad[2].b = Vector3d::Constant(kHuge);
  bad[2].radius = kHuge;
  EXPECT_EQ(world.AddBody(c.parents, c.rest, bad).status, CollisionStatus::kInvalidInput);
  bad = parts;
  bad[1].radius = kBeyond;
  EXPECT_EQ(world.AddBody(c.parents, c.rest, bad).status, CollisionStatus::kInvalidInput);
  bad = parts;
  bad[0].shape = PartShape::kHull;
  bad[0].hull_points = far_point;
  EXPECT_EQ(world.AddBody(c.parents, c.rest, bad).status, CollisionStatus::kInvalidInput);
  std::vector<Isometry3d> far_rest = c.rest;
  far_rest[1] = far;
  EXPECT_EQ(world.AddBody(c.parents, far_rest, parts).status, CollisionStatus::kInvalidInput);
  SelfCollisionFilter filter;
  filter.rest_clearance = kHuge;
  EXPECT_EQ(world.AddBody(c.parents, c.rest, parts, filter).status, CollisionStatus::kInvalidInput);

  const CharacterBodyId id = world.AddBody(c.parents, c.rest, parts).id;
  ASSERT_TRUE(id.valid());
  std::vector<Isometry3d> bones = c.rest;
  bones[2] = far;
  EXPECT_EQ(world.SetBoneTransforms(id, bones), CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.SetBoneTransforms(id, far, c.rest), CollisionStatus::kInvalidInput);
  const BonePlacement placement{2, far};
  std::array<Contact, 8> out;
  EXPECT_EQ(world.QueryParts(id, std::span(&placement, 1), out).status, CollisionStatus::kInvalidInput);
  QueryOptions wide;
  wide.clearance = kHuge;
  EXPECT_EQ(world.QueryBody(id, out, wide).status, CollisionStatus::kInvalidInput);
  // What was taken still answers with finite contacts.
  const CollisionReport r = world.QueryBody(id, out);
  ASSERT_EQ(r.status, CollisionStatus::kOk);
  for (int i = 0; i < r.contact_count; ++i) {
    EXPECT_TRUE(out[size_t(i)].point_ws.allFinite());
    EXPECT_TRUE(out[size_t(i)].normal_ws.allFinite());
  }
}

TEST(CollisionWorld, BadQueriesAndTransformsGiveAStatus) {
  CollisionWorld world;
  ASSERT_TRUE(world.AddBox("box", Isometry3d::Identity(), Vector3d(1, 1, 1)).ok());
  const Chain c;
  const CharacterBodyId id = world.AddBody(c.parents, c.rest, ChainParts(c)).id;
  std::array<Contact, 4> out;
  Isometry3d nan_pose = Isometry3d::Identity();
  nan_pose.linear()(1, 2) = kNaN;
  Isometry3d sheared = Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.3;
  Isometry3d mirrored = Isometry3d::Identity();
  mirrored.linear()(0, 0) = -1;
  for (const Isometry3d& bad : {nan_pose, sheared, mirrored}) {
    const BonePlacement p{2, bad};
    const CollisionReport r = world.QueryParts(id, std::span(&p, 1), out);
    EXPECT_EQ(r.status, CollisionStatus::kInvalidInput);
    EXPECT_FALSE(r.free());
    EXPECT_FALSE(r.collides);
    std::vector<Isometry3d> bones = c.rest;
    bones[3] = bad;
    EXPECT_EQ(world.SetBoneTransforms(id, bones), CollisionStatus::kInvalidInput);
    EXPECT_EQ(world.SetBoneTransforms(id, bad, c.rest), CollisionStatus::kInvalidInput);
  }
  // Nothing was half-applied: the body is still at rest, inside the box.
  EXPECT_TRUE(world.QueryBody(id, out).collides);
  const BonePlacement out_of_range{5, Isometry3d::Identity()};
  EXPECT_EQ(world.QueryParts(id, std::span(&out_of_range, 1), out).status,
            CollisionStatus::kIndexOutOfRange);
  const BonePlacement twice[2] = {{1, Isometry3d::Identity()}, {1, Isometry3d::Identity()}};
  EXPECT_EQ(world.QueryParts(id, twice, out).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.SetBoneTransforms(id, std::span(c.rest).first(3)),
            CollisionStatus::kIndexOutOfRange);
  QueryOptions negative;
  negative.clearance = -1e-3;
  EXPECT_EQ(world.QueryBody(id, out, negative).status, CollisionStatus::kInvalidInput);
  negative.clearance = kNaN;
  EXPECT_EQ(world.QueryBody(id, out, negative).status, CollisionStatus::kInvalidInput);
  EXPECT_EQ(world.QueryBody(CharacterBodyId{}, out).status, CollisionStatus::kUnknownId);
  EXPECT_EQ(world.QueryBody(CharacterBodyId{9}, out).status, CollisionStatus::kUnknownId);
  ASSERT_EQ(world.RemoveBody(id), CollisionStatus::kOk);
  EXPECT_EQ(world.QueryBody(id, out).status, CollisionStatus::kUnknownId);
  EXPECT_EQ(world.SetBoneTransforms(id, c.rest), CollisionStatus::kUnknownId);
  EXPECT_EQ(world.PartCount(id), 0);
  EXPECT_EQ(world.PartName(id, 0), "");
  EXPECT_EQ(world.FindPart(id, "b0"), -1);
}

// ---------------------------------------------------------------------------
// The closed-form geometry against sampling

TEST(CollisionGeometry, SegmentTriangleDistanceMatchesDenseSampling) {
  const uint64_t seed = 99;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto point = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 200; ++i) {
    const Vector3d p = point(), q = point(), a = point(), b = point(), c = point();
    if ((b - a).cross(c - a).norm() < 1e-3) continue;
    const collision_detail::SegmentTriangle st = collision_detail::ClosestSegmentTriangle(p, q, a, b, c);
    const double d = std::sqrt(st.closest.distance_sq);
    // The closest points are feasible: on the segment and in the triangle.
    EXPECT_NEAR(std::sqrt(collision_detail::ClosestSegmentSegment(p, q, st.closest.on_first,
                                                                  st.closest.on_first)
                              .distance_sq),
                0, 1e-9);
    const Vector3d on_tri = collision_detail::ClosestPointTriangle(st.closest.on_second, a, b, c);
    EXPECT_NEAR((on_tri - st.closest.on_second).norm(), 0, 1e-9) << "seed " << seed << " case " << i;
    // No sampled pair is closer (sampling step 1/40 of each parameter).
    double sampled = INFINITY;
    for (int s = 0; s <= 40; ++s) {
      const Vector3d x = p + (q - p) * s / 40.0;
      sampled = std::min(sampled, (x - collision_detail::ClosestPointTriangle(x, a, b, c)).norm());
    }
    EXPECT_LE(d, sampled + 1e-12) << "seed " << seed << " case " << i;
    EXPECT_GE(d, sampled - (q - p).norm() / 40.0) << "seed " << seed << " case " << i;
    if (st.crosses) {
      EXPECT_EQ(d, 0.0);
    }
  }
}

TEST(CollisionGeometry, AnyPerpendicularIsUnitAndPerpendicularAtEveryScale) {
  const uint64_t seed = 23;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<Vector3d> cases = {Vector3d(1e-6, 0, 0), Vector3d(4.7e-62, -0.12, -1e300), Vector3d(0, 0, 1e-300),
                                 Vector3d(1, 1, 1), Vector3d(-1e308, 1e308, 0)};
  for (int i = 0; i < 2000; ++i) cases.push_back(Vector3d(n(rng), n(rng), n(rng)) * std::pow(10.0, exponent(rng)));
  for (const Vector3d& v : cases) {
    const Vector3d p = collision_detail::AnyPerpendicular(v);
    EXPECT_NEAR(p.norm(), 1, 1e-15) << v.transpose();
    EXPECT_NEAR(p.dot(v / v.cwiseAbs().maxCoeff()), 0, 1e-15) << v.transpose();
  }
  EXPECT_EQ(collision_detail::AnyPerpendicular(Vector3d::Zero()), Vector3d::UnitY());
  EXPECT_EQ(collision_detail::AnyPerpendicular(Vector3d(kNaN, 0, 0)), Vector3d::UnitY());
}

}  // namespace
}  // namespace reach
