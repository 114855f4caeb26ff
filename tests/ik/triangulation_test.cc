// SwingTriangulation: valid connectivity, the Delaunay property and point
// location, each checked against brute force with the exact predicates, on
// random edit sequences and on degenerate point sets.
#include "reach/ik/triangulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reach/ik/predicates.h"

namespace reach {
namespace {

using Vec = Eigen::Vector2d;

constexpr double kHalfX = 2.5;
constexpr double kHalfY = 2.0;

bool Contains(const SwingTriangulation& tri, int t, const Vec& p) {
  const std::array<VertexId, 3> v = tri.Triangle(t);
  const Vec a = tri.Position(v[0]), b = tri.Position(v[1]), c = tri.Position(v[2]);
  return Orient2d(b, c, p) >= 0 && Orient2d(c, a, p) >= 0 && Orient2d(a, b, p) >= 0;
}

// Connectivity: live vertices, CCW triangles, mutual neighbors, the frame as
// the only boundary, Euler's formula, areas tiling the frame, every live
// vertex used.
::testing::AssertionResult IsValid(const SwingTriangulation& tri) {
  const int n_tri = tri.TriangleCount();
  if (n_tri != 2 * (tri.VertexCount() - 3)) {
    return ::testing::AssertionFailure()
           << n_tri << " triangles for " << tri.VertexCount() << " vertices";
  }
  int live = 0;
  for (VertexId v = 0; v < tri.VertexIdEnd(); ++v) live += tri.IsAlive(v);
  if (live != tri.VertexCount()) return ::testing::AssertionFailure() << "vertex count";
  std::vector<int> used(static_cast<size_t>(tri.VertexIdEnd()), 0);
  int boundary_edges = 0;
  double area = 0;
  for (int t = 0; t < n_tri; ++t) {
    const std::array<VertexId, 3> v = tri.Triangle(t);
    for (VertexId w : v) {
      if (!tri.IsAlive(w)) return ::testing::AssertionFailure() << "triangle " << t << " dead vertex";
      used[static_cast<size_t>(w)] = 1;
    }
    const double twice = Orient2d(tri.Position(v[0]), tri.Position(v[1]), tri.Position(v[2]));
    if (!(twice > 0)) return ::testing::AssertionFailure() << "triangle " << t << " not CCW";
    area += 0.5 * twice;
    for (int i = 0; i < 3; ++i) {
      const VertexId q = v[static_cast<size_t>((i + 1) % 3)], r = v[static_cast<size_t>((i + 2) % 3)];
      const int u = tri.Neighbor(t, i);
      if (u < 0) {
        ++boundary_edges;
        if (!SwingTriangulation::IsFrameVertex(q) || !SwingTriangulation::IsFrameVertex(r) ||
            (q + 1) % 4 != r) {
          return ::testing::AssertionFailure() << "triangle " << t << " edge " << i
                                               << " has no neighbor but is not a frame side";
        }
        continue;
      }
      if (u >= n_tri || u == t) return ::testing::AssertionFailure() << "bad neighbor index";
      const std::array<VertexId, 3> w = tri.Triangle(u);
      bool mutual = false;
      for (int j = 0; j < 3; ++j) {
        if (w[static_cast<size_t>((j + 1) % 3)] == r && w[static_cast<size_t>((j + 2) % 3)] == q) {
          mutual = tri.Neighbor(u, j) == t;
        }
      }
      if (!mutual) {
        return ::testing::AssertionFailure() << "triangles " << t << " and " << u << " not mutual";
      }
    }
  }
  if (boundary_edges != 4) return ::testing::AssertionFailure() << boundary_edges << " boundary edges";
  // Euler for a triangulated disk: V - E + F = 1 with E = (3F + boundary) / 2.
  const int edges = (3 * n_tri + boundary_edges) / 2;
  if (tri.VertexCount() - edges + n_tri != 1) return ::testing::AssertionFailure() << "Euler";
  const double frame_area = 4 * tri.half_x() * tri.half_y();
  if (std::abs(area - frame_area) > 1e-12 * frame_area) {
    return ::testing::AssertionFailure() << "area " << area << " != frame " << frame_area;
  }
  for (VertexId v = 0; v < tri.VertexIdEnd(); ++v) {
    if (tri.IsAlive(v) && !used[static_cast<size_t>(v)]) {
      return ::testing::AssertionFailure() << "vertex " << v << " in no triangle";
    }
  }
  return ::testing::AssertionSuccess();
}

// No live vertex strictly inside any triangle's circumcircle (exact InCircle).
::testing::AssertionResult IsDelaunay(const SwingTriangulation& tri) {
  for (int t = 0; t < tri.TriangleCount(); ++t) {
    const std::array<VertexId, 3> v = tri.Triangle(t);
    const Vec a = tri.Position(v[0]), b = tri.Position(v[1]), c = tri.Position(v[2]);
    for (VertexId w = 0; w < tri.VertexIdEnd(); ++w) {
      if (!tri.IsAlive(w) || w == v[0] || w == v[1] || w == v[2]) continue;
      if (InCircle(a, b, c, tri.Position(w)) > 0) {
        return ::testing::AssertionFailure() << "vertex " << w << " inside the circumcircle of "
                                             << v[0] << "," << v[1] << "," << v[2];
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Located p: status, containment (exact), barycentric range, sum and
// reconstruction, and the brute-force agreement that p is covered at all.
::testing::AssertionResult LocatesCorrectly(const SwingTriangulation& tri, const Vec& p, int* hint) {
  const LocateResult r = tri.Locate(p, hint);
  if (r.status != TriangulationStatus::kOk) {
    return ::testing::AssertionFailure() << "status " << ToString(r.status);
  }
  bool covered = false;
  for (int t = 0; t < tri.TriangleCount() && !covered; ++t) covered = Contains(tri, t, p);
  if (!covered) return ::testing::AssertionFailure() << "brute force finds no triangle";
  if (r.triangle < 0 || r.triangle >= tri.TriangleCount() || *hint != r.triangle) {
    return ::testing::AssertionFailure() << "bad triangle or hint";
  }
  if (r.vertices != tri.Triangle(r.triangle)) return ::testing::AssertionFailure() << "vertices";
  if (!Contains(tri, r.triangle, p)) return ::testing::AssertionFailure() << "found triangle misses p";
  const Eigen::Vector3d w = r.barycentric;
  if ((w.array() < 0).any() || (w.array() > 1).any() || std::abs(w.sum() - 1) > 1e-14) {
    return ::testing::AssertionFailure() << "barycentric " << w.transpose();
  }
  const Vec back = w[0] * tri.Position(r.vertices[0]) + w[1] * tri.Position(r.vertices[1]) +
                   w[2] * tri.Position(r.vertices[2]);
  if ((back - p).norm() > 1e-12) return ::testing::AssertionFailure() << "barycentric misses p";
  for (int i = 0; i < 3; ++i) {
    if (tri.Position(r.vertices[static_cast<size_t>(i)]) == p && w[i] != 1.0) {
      return ::testing::AssertionFailure() << "p at a vertex but barycentric " << w.transpose();
    }
  }
  return ::testing::AssertionSuccess();
}

// Grid points k/4 strictly inside the frame: collinear and co-circular sets.
Vec GridPoint(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> gx(-9, 9), gy(-7, 7);
  return Vec(gx(rng) / 4.0, gy(rng) / 4.0);
}
Vec RandomPoint(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-kHalfX * 0.999, kHalfX * 0.999);
  std::uniform_real_distribution<double> y(-kHalfY * 0.999, kHalfY * 0.999);
  return Vec(x(rng), y(rng));
}

TEST(SwingTriangulation, StartsWithTheFourFrameVertices) {
  const SwingTriangulation tri(kHalfX, kHalfY);
  EXPECT_EQ(tri.VertexCount(), 4);
  EXPECT_EQ(tri.TriangleCount(), 2);
  EXPECT_EQ(tri.Position(0), Vec(-kHalfX, -kHalfY));
  EXPECT_EQ(tri.Position(1), Vec(kHalfX, -kHalfY));
  EXPECT_EQ(tri.Position(2), Vec(kHalfX, kHalfY));
  EXPECT_EQ(tri.Position(3), Vec(-kHalfX, kHalfY));
  EXPECT_TRUE(IsValid(tri));
  EXPECT_TRUE(IsDelaunay(tri));
}

TEST(SwingTriangulation, RefusesBadInsertions) {
  SwingTriangulation tri(kHalfX, kHalfY);
  const double nan = std::nan("");
  EXPECT_EQ(tri.Insert(Vec(nan, 0)).status, TriangulationStatus::kInvalidInput);
  EXPECT_EQ(tri.Insert(Vec(0, INFINITY)).status, TriangulationStatus::kInvalidInput);
  EXPECT_EQ(tri.Insert(Vec(3, 0)).status, TriangulationStatus::kOutsideFrame);
  EXPECT_EQ(tri.Insert(Vec(kHalfX, 0)).status, TriangulationStatus::kOutsideFrame);  // on the frame
  EXPECT_EQ(tri.Insert(Vec(-kHalfX, -kHalfY)).status, TriangulationStatus::kOutsideFrame);
  EXPECT_EQ(tri.Insert(Vec(0.1, 0.2)).status, TriangulationStatus::kOk);
  EXPECT_EQ(tri.VertexCount(), 5);
  EXPECT_TRUE(IsValid(tri));
}

TEST(SwingTriangulation, RefusesDuplicatesWithTheExistingVertex) {
  SwingTriangulation tri(kHalfX, kHalfY);
  const InsertResult first = tri.Insert(Vec(0.5, -0.25));
  ASSERT_EQ(first.status, TriangulationStatus::kOk);
  EXPECT_EQ(first.vertex, 4);
  const InsertResult again = tri.Insert(Vec(0.5, -0.25));
  EXPECT_EQ(again.status, TriangulationStatus::kDuplicate);
  EXPECT_EQ(again.vertex, first.vertex);
  EXPECT_EQ(tri.VertexCount(), 5);
  // One ulp away is a different point.
  const InsertResult near = tri.Insert(Vec(std::nextafter(0.5, 1.0), -0.25));
  EXPECT_EQ(near.status, TriangulationStatus::kOk);
  EXPECT_TRUE(IsValid(tri));
  EXPECT_TRUE(IsDelaunay(tri));
}

TEST(SwingTriangulation, InsertsOnAnEdge) {
  SwingTriangulation tri(kHalfX, kHalfY);
  // The origin lies exactly on the initial diagonal (-hx,-hy)-(hx,hy).
  ASSERT_EQ(Orient2d(tri.Position(0), tri.Position(2), Vec(0, 0)), 0.0);
  ASSERT_EQ(tri.Insert(Vec(0, 0)).status, TriangulationStatus::kOk);
  EXPECT_EQ(tri.TriangleCount(), 4);
  EXPECT_TRUE(IsValid(tri));
  EXPECT_TRUE(IsDelaunay(tri));
  // Then points on the new edges from the origin to the corners.
  for (double s : {0.5, 0.25, -0.5, -0.75}) {
    ASSERT_EQ(tri.Insert(Vec(s * kHalfX, s * kHalfY)).status, TriangulationStatus::kOk);
    ASSERT_EQ(tri.Insert(Vec(s * kHalfX, -s * kHalfY)).status, TriangulationStatus::kOk);
    ASSERT_TRUE(IsValid(tri)) << "s=" << s;
    ASSERT_TRUE(IsDelaunay(tri)) << "s=" << s;
  }
}

TEST(SwingTriangulation, RemoveAndMoveStatuses) {
  SwingTriangulation tri(kHalfX, kHalfY);
  const VertexId a = tri.Insert(Vec(0.1, 0.1)).vertex;
  const VertexId b = tri.Insert(Vec(-0.7, 0.3)).vertex;
  EXPECT_EQ(tri.Remove(0), TriangulationStatus::kFrameVertex);
  EXPECT_EQ(tri.Remove(99), TriangulationStatus::kUnknownVertex);
  EXPECT_EQ(tri.Remove(-1), TriangulationStatus::kUnknownVertex);
  EXPECT_EQ(tri.Move(3, Vec(0, 0)), TriangulationStatus::kFrameVertex);
  EXPECT_EQ(tri.Move(99, Vec(0, 0)), TriangulationStatus::kUnknownVertex);
  EXPECT_EQ(tri.Move(a, Vec(NAN, 0)), TriangulationStatus::kInvalidInput);
  EXPECT_EQ(tri.Move(a, Vec(0, -kHalfY)), TriangulationStatus::kOutsideFrame);
  EXPECT_EQ(tri.Move(a, Vec(-0.7, 0.3)), TriangulationStatus::kDuplicate);
  EXPECT_EQ(tri.Position(a), Vec(0.1, 0.1));  // failures change nothing
  EXPECT_EQ(tri.Move(a, Vec(0.1, 0.1)), TriangulationStatus::kOk);
  EXPECT_EQ(tri.Move(a, Vec(1.2, -1.1)), TriangulationStatus::kOk);
  EXPECT_EQ(tri.Position(a), Vec(1.2, -1.1));  // same id, new place
  EXPECT_TRUE(IsValid(tri));
  EXPECT_TRUE(IsDelaunay(tri));
  EXPECT_EQ(tri.Remove(b), TriangulationStatus::kOk);
  EXPECT_EQ(tri.Remove(b), TriangulationStatus::kUnknownVertex);
  EXPECT_FALSE(tri.IsAlive(b));
  EXPECT_EQ(tri.Move(b, Vec(0, 0)), TriangulationStatus::kUnknownVertex);
  // Ids are never reissued.
  const InsertResult c = tri.Insert(Vec(-0.7, 0.3));
  EXPECT_EQ(c.status, TriangulationStatus::kOk);
  EXPECT_GT(c.vertex, b);
  EXPECT_EQ(tri.VertexCount(), 6);
  EXPECT_TRUE(IsValid(tri));
  EXPECT_TRUE(IsDelaunay(tri));
}

// Property test: 10,000 short random sequences of insert, remove
// and move, half of the points on a coarse grid (collinear, co-circular and
// on-edge cases) and some exact duplicates, checked against a model of which
// ids live where and against brute force.
TEST(SwingTriangulation, StaysDelaunayUnderRandomEditSequences) {
  const uint64_t seed = 424242;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> op_count(5, 30);
  std::uniform_int_distribution<int> op_kind(0, 9);
  for (int sequence = 0; sequence < 10000; ++sequence) {
    SCOPED_TRACE(::testing::Message() << "seed=" << seed << " sequence=" << sequence);
    SwingTriangulation tri(kHalfX, kHalfY);
    std::map<VertexId, Vec> model;
    VertexId last_id = 3;
    const int ops = op_count(rng);
    std::ostringstream log;
    auto pick_live = [&]() {
      auto it = model.begin();
      std::advance(it, std::uniform_int_distribution<size_t>(0, model.size() - 1)(rng));
      return it->first;
    };
    auto pick_point = [&]() {
      const int kind = op_kind(rng);
      if (kind < 2 && !model.empty()) return model.at(pick_live());  // a duplicate
      return kind < 6 ? GridPoint(rng) : RandomPoint(rng);
    };
    auto owner = [&](const Vec& p) {
      for (const auto& [id, q] : model) {
        if (q == p) return id;
      }
      return kNoVertex;
    };
    for (int op = 0; op < ops; ++op) {
      const int kind = op_kind(rng);
      if (kind < 5 || model.empty()) {
        const Vec p = pick_point();
        log << "insert(" << p.x() << "," << p.y() << ") ";
        const VertexId existing = owner(p);
        const InsertResult r = tri.Insert(p);
        if (existing != kNoVertex) {
          ASSERT_EQ(r.status, TriangulationStatus::kDuplicate) << log.str();
          ASSERT_EQ(r.vertex, existing) << log.str();
        } else {
          ASSERT_EQ(r.status, TriangulationStatus::kOk) << log.str();
          ASSERT_GT(r.vertex, last_id) << log.str();
          last_id = r.vertex;
          model[r.vertex] = p;
        }
      } else if (kind < 7) {
        const VertexId v = pick_live();
        log << "remove(" << v << ") ";
        ASSERT_EQ(tri.Remove(v), TriangulationStatus::kOk) << log.str();
        model.erase(v);
      } else {
        const VertexId v = pick_live();
        const Vec p = pick_point();
        log << "move(" << v << "," << p.x() << "," << p.y() << ") ";
        const VertexId existing = owner(p);
        const TriangulationStatus s = tri.Move(v, p);
        if (existing != kNoVertex && existing != v) {
          ASSERT_EQ(s, TriangulationStatus::kDuplicate) << log.str();
        } else {
          ASSERT_EQ(s, TriangulationStatus::kOk) << log.str();
          model[v] = p;
        }
      }
      if (sequence < 300) {  // the first few sequences are checked after every op
        ASSERT_TRUE(IsValid(tri)) << log.str();
        ASSERT_TRUE(IsDelaunay(tri)) << log.str();
      }
    }
    ASSERT_TRUE(IsValid(tri)) << log.str();
    ASSERT_TRUE(IsDelaunay(tri)) << log.str();
    ASSERT_EQ(tri.VertexCount(), static_cast<int>(model.size()) + 4) << log.str();
    for (const auto& [id, p] : model) {
      ASSERT_TRUE(tri.IsAlive(id)) << log.str();
      ASSERT_EQ(tri.Position(id), p) << log.str();
    }
  }
}

TEST(SwingTriangulation, HandlesAFullGridThenRemovesItInRandomOrder) {
  const uint64_t seed = 17;
  std::mt19937_64 rng(seed);
  SwingTriangulation tri(kHalfX, kHalfY);
  std::vector<VertexId> ids;
  for (int i = -9; i <= 9; ++i) {
    for (int j = -7; j <= 7; ++j) {
      const InsertResult r = tri.Insert(Vec(i / 4.0, j / 4.0));
      ASSERT_EQ(r.status, TriangulationStatus::kOk) << i << "," << j;
      ids.push_back(r.vertex);
    }
  }
  ASSERT_TRUE(IsValid(tri));
  ASSERT_TRUE(IsDelaunay(tri));
  std::shuffle(ids.begin(), ids.end(), rng);
  for (size_t k = 0; k < ids.size(); ++k) {
    ASSERT_EQ(tri.Remove(ids[k]), TriangulationStatus::kOk) << "seed=" << seed << " k=" << k;
    if (k % 7 == 0 || k + 10 > ids.size()) {
      ASSERT_TRUE(IsValid(tri)) << "seed=" << seed << " k=" << k;
      ASSERT_TRUE(IsDelaunay(tri)) << "seed=" << seed << " k=" << k;
    }
  }
  EXPECT_EQ(tri.VertexCount(), 4);
  EXPECT_EQ(tri.TriangleCount(), 2);
}

TEST(SwingTriangulation, HandlesCocircularPoints) {
  // The 12 lattice points of x^2 + y^2 = 25, scaled by 1/4 (exactly
  // co-circular), 16 points of a circle in doubles (co-circular up to
  // rounding), and their centers, inserted and removed.
  const int lattice[12][2] = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3},
                              {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  for (int order = 0; order < 4; ++order) {
    SCOPED_TRACE(::testing::Message() << "order=" << order);
    SwingTriangulation tri(kHalfX, kHalfY);
    std::vector<VertexId> ids;
    const VertexId center = order % 2 == 0 ? tri.Insert(Vec(0, 0)).vertex : kNoVertex;
    for (int k = 0; k < 12; ++k) {
      const int i = order < 2 ? k : (k * 5) % 12;
      const InsertResult r = tri.Insert(Vec(lattice[i][0] / 4.0, lattice[i][1] / 4.0));
      ASSERT_EQ(r.status, TriangulationStatus::kOk);
      ids.push_back(r.vertex);
      ASSERT_TRUE(IsValid(tri));
      ASSERT_TRUE(IsDelaunay(tri));
    }
    if (center != kNoVertex) {
      // The hole of the center is an exactly co-circular 12-gon.
      ASSERT_EQ(tri.Remove(center), TriangulationStatus::kOk);
      ASSERT_TRUE(IsValid(tri));
      ASSERT_TRUE(IsDelaunay(tri));
    }
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * M_PI * k / 16;
      ASSERT_EQ(tri.Insert(Vec(0.3 + 0.9 * std::cos(a), -0.2 + 0.9 * std::sin(a))).status,
                TriangulationStatus::kOk);
    }
    const VertexId c2 = tri.Insert(Vec(0.3, -0.2)).vertex;
    ASSERT_TRUE(IsValid(tri));
    ASSERT_TRUE(IsDelaunay(tri));
    ASSERT_EQ(tri.Remove(c2), TriangulationStatus::kOk);
    ASSERT_TRUE(IsValid(tri));
    ASSERT_TRUE(IsDelaunay(tri));
    for (VertexId v : ids) {
      ASSERT_EQ(tri.Remove(v), TriangulationStatus::kOk);
      ASSERT_TRUE(IsValid(tri));
      ASSERT_TRUE(IsDelaunay(tri));
    }
  }
}

TEST(SwingTriangulation, HandlesCollinearPoints) {
  SwingTriangulation tri(kHalfX, kHalfY);
  std::vector<VertexId> ids;
  // A horizontal line, a diagonal through frame corners and a vertical line,
  // inserted from the middle out so that most points land on edges.
  for (int k : {0, 8, -8, 4, -4, 2, -2, 6, -6, 1, -1, 3, -3, 5, -5, 7, -7}) {
    for (const Vec& p : {Vec(k / 4.0, 0.0), Vec(k * kHalfX / 9.0, k * kHalfY / 9.0),
                         Vec(0.5, k / 5.0)}) {
      const InsertResult r = tri.Insert(p);
      ASSERT_TRUE(r.status == TriangulationStatus::kOk || r.status == TriangulationStatus::kDuplicate)
          << ToString(r.status);
      if (r.status == TriangulationStatus::kOk) ids.push_back(r.vertex);
      ASSERT_TRUE(IsValid(tri)) << p.transpose();
      ASSERT_TRUE(IsDelaunay(tri)) << p.transpose();
    }
  }
  for (size_t k = 0; k < ids.size(); k += 2) {
    ASSERT_EQ(tri.Remove(ids[k]), TriangulationStatus::kOk);
    ASSERT_TRUE(IsValid(tri));
    ASSERT_TRUE(IsDelaunay(tri));
  }
}

TEST(SwingTriangulation, ManyRandomPointsInsertedAndRemoved) {
  const uint64_t seed = 3;
  std::mt19937_64 rng(seed);
  SwingTriangulation tri(kHalfX, kHalfY);
  std::vector<VertexId> ids;
  for (int k = 0; k < 1500; ++k) ids.push_back(tri.Insert(RandomPoint(rng)).vertex);
  ASSERT_TRUE(IsValid(tri));
  ASSERT_TRUE(IsDelaunay(tri));
  std::shuffle(ids.begin(), ids.end(), rng);
  for (size_t k = 0; k < ids.size(); ++k) {
    ASSERT_EQ(tri.Remove(ids[k]), TriangulationStatus::kOk) << "seed=" << seed << " k=" << k;
    if (k == 750) {
      ASSERT_TRUE(IsValid(tri));
      ASSERT_TRUE(IsDelaunay(tri));
    }
  }
  EXPECT_TRUE(IsValid(tri));
  EXPECT_EQ(tri.TriangleCount(), 2);
}

TEST(SwingTriangulationLocate, RefusesPointsOutsideTheFrame) {
  const SwingTriangulation tri(kHalfX, kHalfY);
  int hint = 0;
  EXPECT_EQ(tri.Locate(Vec(NAN, 0), &hint).status, TriangulationStatus::kInvalidInput);
  EXPECT_EQ(tri.Locate(Vec(0, -INFINITY), &hint).status, TriangulationStatus::kInvalidInput);
  EXPECT_EQ(tri.Locate(Vec(2.6, 0), &hint).status, TriangulationStatus::kOutsideFrame);
  EXPECT_EQ(tri.Locate(Vec(0, std::nextafter(kHalfY, 3.0)), &hint).status,
            TriangulationStatus::kOutsideFrame);
  // The frame's boundary and corners are inside.
  EXPECT_TRUE(LocatesCorrectly(tri, Vec(kHalfX, 0.3), &hint));
  EXPECT_TRUE(LocatesCorrectly(tri, Vec(-kHalfX, kHalfY), &hint));
}

TEST(SwingTriangulationLocate, AcceptsMissingAndStaleHints) {
  SwingTriangulation tri(kHalfX, kHalfY);
  for (int k = 0; k < 20; ++k) static_cast<void>(tri.Insert(Vec(-2 + 0.2 * k, std::sin(k))));
  int hint = -7;
  EXPECT_TRUE(LocatesCorrectly(tri, Vec(0.3, 0.4), &hint));
  hint = 1 << 20;
  EXPECT_TRUE(LocatesCorrectly(tri, Vec(-0.3, 0.4), &hint));
  EXPECT_EQ(tri.Locate(Vec(0.1, 0.1), nullptr).status, TriangulationStatus::kOk);
  hint = tri.TriangleCount() - 1;
  for (int k = 0; k < 15; ++k) ASSERT_EQ(tri.Remove(4 + k), TriangulationStatus::kOk);
  EXPECT_TRUE(LocatesCorrectly(tri, Vec(1.1, -1.4), &hint));  // hint index now out of range
}

// Location test: 100,000 queries against brute force, a third of
// them exactly on vertices or on edges (midpoints of grid edges are exact).
TEST(SwingTriangulationLocate, FindsTheContainingTriangleForRandomQueries) {
  const uint64_t seed = 8;
  std::mt19937_64 rng(seed);
  SwingTriangulation tri(kHalfX, kHalfY);
  for (int k = 0; k < 40; ++k) static_cast<void>(tri.Insert(GridPoint(rng)));
  for (int k = 0; k < 40; ++k) static_cast<void>(tri.Insert(RandomPoint(rng)));
  ASSERT_TRUE(IsValid(tri));
  std::uniform_int_distribution<int> kind(0, 5);
  std::uniform_int_distribution<int> which(0, 2);
  int hint = 0;
  int on_edge = 0;
  for (int q = 0; q < 100000; ++q) {
    Vec p = RandomPoint(rng);
    const int k = kind(rng);
    if (k < 2) {
      const int t = std::uniform_int_distribution<int>(0, tri.TriangleCount() - 1)(rng);
      const std::array<VertexId, 3> v = tri.Triangle(t);
      const Vec a = tri.Position(v[static_cast<size_t>(which(rng))]);
      const Vec b = tri.Position(v[static_cast<size_t>(which(rng))]);
      p = k == 0 ? a : 0.5 * (a + b);  // a vertex, or the midpoint of an edge (or a vertex)
      on_edge += k == 1 && Orient2d(a, b, p) == 0 && a != b;
    } else if (k == 2) {
      p = Vec(std::uniform_real_distribution<double>(-kHalfX, kHalfX)(rng), kHalfY);  // frame side
    }
    if (q % 3 == 0) hint = std::uniform_int_distribution<int>(0, tri.TriangleCount() - 1)(rng);
    ASSERT_TRUE(LocatesCorrectly(tri, p, &hint)) << "seed=" << seed << " query=" << q << " p="
                                                 << p.transpose();
  }
  EXPECT_GT(on_edge, 1000);
}

TEST(SwingTriangulationLocate, TerminatesOnDegenerateGrids) {
  const uint64_t seed = 12;
  std::mt19937_64 rng(seed);
  SwingTriangulation tri(kHalfX, kHalfY);
  for (int i = -9; i <= 9; ++i) {
    for (int j = -7; j <= 7; ++j)
      ASSERT_EQ(tri.Insert(Vec(i / 4.0, j / 4.0)).status, TriangulationStatus::kOk);
  }
  int hint = 0;
  int max_steps = 0;
  for (int q = 0; q < 20000; ++q) {
    const Vec p = q % 2 == 0 ? RandomPoint(rng) : 0.5 * (GridPoint(rng) + GridPoint(rng));
    if (q % 2 == 0) hint = 0;
    ASSERT_TRUE(LocatesCorrectly(tri, p, &hint)) << "seed=" << seed << " query=" << q;
    max_steps = std::max(max_steps, tri.Locate(p, &hint).steps);
  }
  // Across a 19 x 15 grid a straight walk visits a few dozen triangles; the
  // guarded fallback (a scan of all ~570 triangles) would show up here.
  EXPECT_LT(max_steps, tri.TriangleCount());
}

// Average steps of a walk to a uniformly random point from the previous
// query's triangle, for n random keys.
double AverageRandomWalkSteps(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  SwingTriangulation tri(kHalfX, kHalfY);
  for (int k = 0; k < n; ++k) static_cast<void>(tri.Insert(RandomPoint(rng)));
  int hint = 0;
  long total = 0;
  const int queries = 4000;
  for (int q = 0; q < queries; ++q) total += tri.Locate(RandomPoint(rng), &hint).steps;
  return static_cast<double>(total) / queries;
}

TEST(SwingTriangulationLocate, WalkStepsGrowSublinearly) {
  const double small = AverageRandomWalkSteps(100, 1);
  const double large = AverageRandomWalkSteps(1600, 2);
  // An oriented walk crosses O(sqrt(n)) triangles: 16 x the keys should give
  // about 4 x the steps, far from the 16 x of a linear scan.
  EXPECT_LT(large / small, 6.0) << "steps " << small << " -> " << large;
  EXPECT_GT(large / small, 2.0) << "steps " << small << " -> " << large;
}

TEST(SwingTriangulationLocate, CoherentQueriesTakeFewSteps) {
  const uint64_t seed = 31;
  std::mt19937_64 rng(seed);
  SwingTriangulation tri(kHalfX, kHalfY);
  for (int k = 0; k < 100; ++k) static_cast<void>(tri.Insert(RandomPoint(rng)));
  // A swing moving smoothly, as a reaching hand's target does frame to frame.
  int hint = 0;
  long total = 0;
  const int queries = 10000;
  for (int q = 0; q < queries; ++q) {
    const double t = q * 0.001;
    const Vec p(2.0 * std::sin(1.3 * t), 1.5 * std::cos(0.7 * t));
    const LocateResult r = tri.Locate(p, &hint);
    ASSERT_EQ(r.status, TriangulationStatus::kOk);
    total += r.steps;
  }
  EXPECT_LT(static_cast<double>(total) / queries, 1.5);
}

// Keys 2^-52 rad apart make a sliver triangle with a far frame vertex, whose
// area computed relative to that vertex cancels: Locate's weights must still
// rebuild the query, (0, 0), not a point 1.4% off
// (corpus/ik_behavior/crash-sliver-barycentric).
TEST(SwingTriangulation, LocateWeightsRebuildTheQueryOnASliverTriangle) {
  SwingTriangulation t(0x1.7ab82f9d27c6ap-1, 0x1.7ab82f9d27c68p-1);
  ASSERT_EQ(t.Insert(Eigen::Vector2d(0, 0x1p-52)).status, TriangulationStatus::kOk);
  ASSERT_EQ(t.Insert(Eigen::Vector2d(0x1p-52, 0)).status, TriangulationStatus::kOk);
  const Eigen::Vector2d p(0, 0);
  const LocateResult r = t.Locate(p, nullptr);
  ASSERT_EQ(r.status, TriangulationStatus::kOk);
  Eigen::Vector2d rebuilt = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) {
    rebuilt += r.barycentric[k] * t.Position(r.vertices[static_cast<size_t>(k)]);
    if (SwingTriangulation::IsFrameVertex(r.vertices[static_cast<size_t>(k)])) {
      EXPECT_LE(r.barycentric[k], 1e-15);  // the far vertex: 2^-53 / 1.48 of the way
    }
  }
  EXPECT_LE((rebuilt - p).norm(), 1e-15);
  EXPECT_NEAR(r.barycentric.sum(), 1.0, 1e-15);
}

// Key swings with a coordinate below 2^-250 are beyond the exact range of
// Orient2d/InCircle (an insert there can trip InsertAt's assertion or leave
// a vertex inside a circumcircle): Insert and Move refuse them
// (corpus/ik_behavior/crash-subnormal-swings-insert, -not-delaunay).
TEST(SwingTriangulation, RefusesCoordinatesBeyondThePredicatesExactRange) {
  SwingTriangulation t(1.5, 1.5);
  EXPECT_EQ(t.Insert(Eigen::Vector2d(1e-80, 0.2)).status, TriangulationStatus::kInvalidInput);
  EXPECT_EQ(t.Insert(Eigen::Vector2d(0.3, -4.9e-324)).status, TriangulationStatus::kInvalidInput);
  const InsertResult a = t.Insert(Eigen::Vector2d(0, 0.2));
  ASSERT_EQ(a.status, TriangulationStatus::kOk);
  EXPECT_EQ(t.Move(a.vertex, Eigen::Vector2d(0.1, -1e-300)), TriangulationStatus::kInvalidInput);
  EXPECT_EQ(t.Position(a.vertex), Eigen::Vector2d(0, 0.2));
  // From kMinCoordinate up, points are taken, and the triangulation stays Delaunay.
  ASSERT_EQ(t.Insert(Eigen::Vector2d(kMinCoordinate, kMinCoordinate)).status, TriangulationStatus::kOk);
  ASSERT_EQ(t.Insert(Eigen::Vector2d(-kMinCoordinate, 2 * kMinCoordinate)).status, TriangulationStatus::kOk);
  ASSERT_EQ(t.Insert(Eigen::Vector2d(3 * kMinCoordinate, -kMinCoordinate)).status, TriangulationStatus::kOk);
  ASSERT_EQ(t.Move(a.vertex, Eigen::Vector2d(kMinCoordinate, 0)), TriangulationStatus::kOk);
  for (int i = 0; i < t.TriangleCount(); ++i) {
    const std::array<VertexId, 3> v = t.Triangle(i);
    for (VertexId w = 0; w < t.VertexIdEnd(); ++w) {
      if (!t.IsAlive(w) || w == v[0] || w == v[1] || w == v[2]) continue;
      EXPECT_LE(InCircle(t.Position(v[0]), t.Position(v[1]), t.Position(v[2]), t.Position(w)), 0)
          << "vertex " << w << " inside triangle " << i << "'s circumcircle";
    }
  }
}

// Near-duplicate keys (2^-52 apart) make sliver triangles reaching to far
// vertices; a query on or near the line to one of those gets determinants
// whose floating-point error is far beyond their sum, the area. Random
// slivers and queries along their long sides: the weights rebuild the query
// (corpus/ik_behavior/crash-locate-weights-off, -2, -3).
TEST(SwingTriangulation, LocateWeightsRebuildQueriesAlongSliverTriangles) {
  const uint64_t seed = 5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), along(0.01, 0.99);
  std::uniform_int_distribution<int> ulps(1, 8);
  double worst = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE(::testing::Message() << "seed 5 trial " << trial);
    const double half = 1.8;
    SwingTriangulation t(half, half);
    const Eigen::Vector2d base(trial % 2 == 0 ? 0.0 : 0.5 * u(rng), trial % 3 == 0 ? 0.0 : 0.5 * u(rng));
    ASSERT_EQ(t.Insert(base).status, TriangulationStatus::kOk);
    const double step = ulps(rng) * std::numeric_limits<double>::epsilon();
    const Eigen::Vector2d twin = base + Eigen::Vector2d(step, trial % 4 == 0 ? step : 0.0);
    ASSERT_EQ(t.Insert(twin).status, TriangulationStatus::kOk);
    for (int k = 0; k < 3; ++k) static_cast<void>(t.Insert(Eigen::Vector2d(1.5 * u(rng), 1.5 * u(rng))));
    for (VertexId far = 0; far < t.VertexIdEnd(); ++far) {
      if (!t.IsAlive(far)) continue;
      for (const Eigen::Vector2d& from : {base, twin}) {
        const Eigen::Vector2d q = from + along(rng) * (t.Position(far) - from);
        const LocateResult r = t.Locate(q, nullptr);
        ASSERT_EQ(r.status, TriangulationStatus::kOk);
        Eigen::Vector2d rebuilt = Eigen::Vector2d::Zero();
        for (int k = 0; k < 3; ++k) rebuilt += r.barycentric[k] * t.Position(r.vertices[static_cast<size_t>(k)]);
        worst = std::max(worst, (rebuilt - q).norm());
        EXPECT_LE((rebuilt - q).norm(), 1e-12) << "query " << q.transpose();
      }
    }
  }
  RecordProperty("worst_rebuild_error", std::to_string(worst));
}

}  // namespace
}  // namespace reach
