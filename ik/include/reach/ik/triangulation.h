// The swing-plane Delaunay triangulation of a body behavior's key swings
// (paper "Body Control", refs 28-30). It starts with four frame vertices at
// (+-half_x, +-half_y), outside the valid swing ellipse and away from +-pi, so
// that every swing inside the ellipse lies in some triangle. Key swings are
// inserted incrementally (link to the containing triangle, or to the two
// triangles sharing the edge, then Lawson edge flips), removed (ear clipping
// of the hole, then flips) and moved, and the triangulation stays Delaunay:
// no vertex lies strictly inside any triangle's circumcircle. Co-circular
// points leave a choice; any one is kept. Point location is an oriented walk
// from a caller-owned hint triangle (Devillers, Pion, Teillaud).
//
// Editing (Insert, Remove, Move) may allocate; Locate allocates nothing,
// throws nothing and is safe to call from several threads at once on a
// triangulation nobody edits.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "reach/ik/predicates.h"

namespace reach {

// A stable vertex handle: a vertex keeps its id from insertion until removal,
// through any number of Moves. Ids are issued in increasing order and never
// reissued, so an id seen once names at most one vertex ever. The frame
// vertices are 0..3: (-hx,-hy), (+hx,-hy), (+hx,+hy), (-hx,+hy).
using VertexId = int32_t;
inline constexpr VertexId kNoVertex = -1;
inline constexpr int kFrameVertexCount = 4;

// The smallest non-zero vertex coordinate (rad) Insert and Move accept:
// products of smaller ones underflow, beyond the predicates' exact range
// (predicates.h), and a swing of 1e-70 rad means nothing.
inline constexpr double kMinCoordinate = 1e-70;

enum class [[nodiscard]] TriangulationStatus : uint8_t {
  kOk,
  kDuplicate,      // the point coincides exactly with an existing vertex
  kOutsideFrame,   // Insert/Move: not strictly inside the frame; Locate: outside the closed frame
  kInvalidInput,   // NaN or infinite coordinate; Insert/Move: also one below kMinCoordinate
  kUnknownVertex,  // no live vertex has this id
  kFrameVertex,    // frame vertices cannot be removed or moved
};
const char* ToString(TriangulationStatus status);

struct [[nodiscard]] InsertResult {
  TriangulationStatus status = TriangulationStatus::kInvalidInput;
  // kOk: the new vertex. kDuplicate: the existing vertex at that point.
  // Otherwise kNoVertex.
  VertexId vertex = kNoVertex;
};

struct [[nodiscard]] LocateResult {
  TriangulationStatus status = TriangulationStatus::kInvalidInput;  // kOk, kOutsideFrame, kInvalidInput
  // The rest is meaningful only for kOk.
  int triangle = -1;  // index of a triangle containing p (closed: edges and vertices count)
  std::array<VertexId, 3> vertices = {kNoVertex, kNoVertex, kNoVertex};  // its vertices, counter-clockwise
  // (alpha, beta, gamma) of p for vertices[0..2], from the paper's
  // determinants: alpha = |s sj sk; 1 1 1| / |si sj sk; 1 1 1|, beta likewise,
  // gamma = 1 - alpha - beta. Each lies in [0, 1]; they sum to 1 up to
  // rounding. A coordinate is exactly 0 when p lies exactly on the opposite
  // edge, and p at a vertex gets exactly (1, 0, 0) up to order.
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
  int steps = 0;  // triangles visited by the walk (1 when the hint already contains p)
};

class SwingTriangulation {
 public:
  // The frame rectangle, rad. Both half sizes must be finite and > 0
  // (REACH_ASSERT); callers choose them outside the valid swing ellipse and
  // below pi, e.g. the ellipse's semi-axes plus a margin.
  SwingTriangulation(double half_x, double half_y);

  // Inserts a vertex at p, which must lie strictly inside the frame.
  InsertResult Insert(const Eigen::Vector2d& p);

  // Removes a vertex and re-triangulates its hole (Delaunay again). kOk,
  // kUnknownVertex, kFrameVertex.
  TriangulationStatus Remove(VertexId v);

  // Moves a vertex to p, keeping its id. kOk (also when p is its current
  // position), kUnknownVertex, kFrameVertex, kInvalidInput, kOutsideFrame,
  // kDuplicate (another vertex is at p). On failure nothing changes.
  TriangulationStatus Move(VertexId v, const Eigen::Vector2d& p);

  // Finds a triangle containing p by an oriented walk starting at *hint, and
  // stores the found triangle back into *hint. A null hint, or one that is
  // not a current triangle index, starts at triangle 0. Points on the frame
  // boundary are inside. Never allocates; const, so concurrent calls with
  // separate hints are safe.
  LocateResult Locate(const Eigen::Vector2d& p, int* hint) const;

  // --- Introspection (tests, renderer, behavior editing) ---
  double half_x() const { return half_x_; }
  double half_y() const { return half_y_; }
  static bool IsFrameVertex(VertexId v) { return v >= 0 && v < kFrameVertexCount; }

  // Live vertices, frame included (so >= 4).
  int VertexCount() const { return live_vertices_; }
  // One past the largest id ever issued: live ids lie in [0, VertexIdEnd()).
  VertexId VertexIdEnd() const { return static_cast<VertexId>(positions_.size()); }
  bool IsAlive(VertexId v) const;
  // Position of a live vertex (REACH_ASSERT that it is alive).
  Eigen::Vector2d Position(VertexId v) const;

  // Triangles are indexed 0..TriangleCount()-1; an edit renumbers them (a
  // stale hint is still a valid start). TriangleCount() = 2 (VertexCount() - 3)
  // since the hull is the frame's 4 vertices.
  int TriangleCount() const { return static_cast<int>(triangles_.size()); }
  // Vertices of triangle t, counter-clockwise.
  std::array<VertexId, 3> Triangle(int t) const;
  // The triangle across the edge opposite Triangle(t)[i] (that edge runs from
  // Triangle(t)[i+1] to Triangle(t)[i+2], indices mod 3), or -1 on the frame
  // boundary.
  int Neighbor(int t, int i) const;

 private:
  struct Tri {
    std::array<VertexId, 3> v;  // counter-clockwise
    std::array<int, 3> n;       // n[i]: across the edge opposite v[i], -1 on the boundary
  };
  struct Edge {
    int t;  // triangle
    int i;  // the edge opposite triangles_[t].v[i]
  };

  bool StrictlyInsideFrame(const Eigen::Vector2d& p) const;
  void InsertAt(const LocateResult& where, VertexId id);
  void RemoveVertex(VertexId v);
  void Legalize();  // Lawson flips on edges_to_check_ until all are locally Delaunay
  void Flip(int t, int i);
  void ReplaceNeighbor(int t, int old_neighbor, int new_neighbor);
  int NewTriangle();
  void FreeTriangle(int t);  // moves the last triangle into slot t
  // Orient2d(edge i's endpoints, p): >= 0 when p is on the triangle's side.
  double EdgeOrient(const Tri& tri, int i, const Eigen::Vector2d& p) const;
  // Both return the triangle containing p (or -1) and its three EdgeOrients.
  int Walk(const Eigen::Vector2d& p, int start, int* steps, std::array<double, 3>* orient) const;
  int ScanAll(const Eigen::Vector2d& p, std::array<double, 3>* orient) const;

  double half_x_;
  double half_y_;
  std::vector<Eigen::Vector2d> positions_;  // by VertexId
  std::vector<uint8_t> alive_;              // by VertexId
  int live_vertices_ = 0;
  std::vector<Tri> triangles_;
  int edit_hint_ = 0;  // where the walks of Insert, Remove and Move start

  // Edit-time scratch, kept to reuse its capacity.
  std::vector<Edge> edges_to_check_;
  std::vector<VertexId> ring_;
  std::vector<int> ring_outer_;
  std::vector<int> ring_triangles_;
};

}  // namespace reach
