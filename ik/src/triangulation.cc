// Incremental Delaunay triangulation of the swing plane (paper "Body
// Control"; Guibas-Stolfi / Lawson flips, Devillers-Pion-Teillaud walk).
//
// Triangles are stored compactly with their counter-clockwise vertices and
// the neighbor across each edge; n[i] is across the edge opposite v[i]. The
// hull is always the frame rectangle: vertices are inserted strictly inside
// it, so every edge not on the frame has a triangle on both sides.
#include "reach/ik/triangulation.h"

#include <algorithm>
#include <cmath>

#include "reach/ik/assert.h"

namespace reach {
namespace {

inline int Next(int i) { return i == 2 ? 0 : i + 1; }
inline int Prev(int i) { return i == 0 ? 2 : i - 1; }

// Barycentric determinants are taken within this fraction of the triangle's
// area: weights then err by about 1e-14.
constexpr double kWeightTolerance = 1e-14;

}  // namespace

const char* ToString(TriangulationStatus status) {
  switch (status) {
    case TriangulationStatus::kOk: return "ok";
    case TriangulationStatus::kDuplicate: return "duplicate";
    case TriangulationStatus::kOutsideFrame: return "outside-frame";
    case TriangulationStatus::kInvalidInput: return "invalid-input";
    case TriangulationStatus::kUnknownVertex: return "unknown-vertex";
    case TriangulationStatus::kFrameVertex: return "frame-vertex";
  }
  return "unknown";
}

SwingTriangulation::SwingTriangulation(double half_x, double half_y)
    : half_x_(half_x), half_y_(half_y) {
  REACH_ASSERT(std::isfinite(half_x) && std::isfinite(half_y) && half_x > 0 && half_y > 0,
               "SwingTriangulation: frame half sizes must be finite and positive");
  positions_ = {Eigen::Vector2d(-half_x, -half_y), Eigen::Vector2d(half_x, -half_y),
                Eigen::Vector2d(half_x, half_y), Eigen::Vector2d(-half_x, half_y)};
  alive_.assign(kFrameVertexCount, 1);
  live_vertices_ = kFrameVertexCount;
  // The frame's corners are co-circular: either diagonal is Delaunay.
  triangles_.push_back(Tri{{0, 1, 2}, {-1, 1, -1}});
  triangles_.push_back(Tri{{0, 2, 3}, {-1, -1, 0}});
}

bool SwingTriangulation::IsAlive(VertexId v) const {
  return v >= 0 && v < VertexIdEnd() && alive_[static_cast<size_t>(v)] != 0;
}

Eigen::Vector2d SwingTriangulation::Position(VertexId v) const {
  REACH_ASSERT(IsAlive(v), "SwingTriangulation::Position: vertex is not alive");
  return positions_[static_cast<size_t>(v)];
}

std::array<VertexId, 3> SwingTriangulation::Triangle(int t) const {
  REACH_ASSERT(t >= 0 && t < TriangleCount(), "SwingTriangulation::Triangle: bad index");
  return triangles_[static_cast<size_t>(t)].v;
}

int SwingTriangulation::Neighbor(int t, int i) const {
  REACH_ASSERT(t >= 0 && t < TriangleCount() && i >= 0 && i < 3,
               "SwingTriangulation::Neighbor: bad index");
  return triangles_[static_cast<size_t>(t)].n[static_cast<size_t>(i)];
}

bool SwingTriangulation::StrictlyInsideFrame(const Eigen::Vector2d& p) const {
  return p.x() > -half_x_ && p.x() < half_x_ && p.y() > -half_y_ && p.y() < half_y_;
}

// ---------------------------------------------------------------- location

double SwingTriangulation::EdgeOrient(const Tri& tri, int i, const Eigen::Vector2d& p) const {
  return Orient2d(positions_[static_cast<size_t>(tri.v[static_cast<size_t>(Next(i))])],
                  positions_[static_cast<size_t>(tri.v[static_cast<size_t>(Prev(i))])], p);
}

int SwingTriangulation::Walk(const Eigen::Vector2d& p, int start, int* steps,
                             std::array<double, 3>* orient) const {
  // Visibility walk: step across an edge that has p strictly on its far side,
  // never back across the edge just crossed. It terminates on a Delaunay
  // triangulation; the step bound is a guard (the caller then scans).
  const int limit = TriangleCount() + 8;
  int t = start;
  int entry = -1;  // edge of t we came in through
  for (int step = 1; step <= limit; ++step) {
    *steps = step;
    const Tri& tri = triangles_[static_cast<size_t>(t)];
    int exit = -1;
    const int first = entry < 0 ? 0 : Next(entry);
    for (int k = 0; k < 3; ++k) {
      const int i = (first + k) % 3;
      if (i == entry) continue;
      double& o = (*orient)[static_cast<size_t>(i)];
      o = EdgeOrient(tri, i, p);
      if (o < 0) {
        exit = i;
        break;
      }
    }
    if (exit < 0) {
      if (entry >= 0) (*orient)[static_cast<size_t>(entry)] = EdgeOrient(tri, entry, p);
      return t;
    }
    const int u = tri.n[static_cast<size_t>(exit)];
    if (u < 0) return -1;  // p beyond the frame: cannot happen after the frame test
    const Tri& next = triangles_[static_cast<size_t>(u)];
    entry = next.n[0] == t ? 0 : next.n[1] == t ? 1 : 2;
    t = u;
  }
  return -1;
}

int SwingTriangulation::ScanAll(const Eigen::Vector2d& p, std::array<double, 3>* orient) const {
  for (int t = 0; t < TriangleCount(); ++t) {
    const Tri& tri = triangles_[static_cast<size_t>(t)];
    for (int i = 0; i < 3; ++i) (*orient)[static_cast<size_t>(i)] = EdgeOrient(tri, i, p);
    if ((*orient)[0] >= 0 && (*orient)[1] >= 0 && (*orient)[2] >= 0) return t;
  }
  return -1;
}

LocateResult SwingTriangulation::Locate(const Eigen::Vector2d& p, int* hint) const {
  LocateResult result;
  if (!p.allFinite()) {
    result.status = TriangulationStatus::kInvalidInput;
    return result;
  }
  if (std::abs(p.x()) > half_x_ || std::abs(p.y()) > half_y_) {
    result.status = TriangulationStatus::kOutsideFrame;
    return result;
  }
  int start = hint != nullptr ? *hint : 0;
  if (start < 0 || start >= TriangleCount()) start = 0;
  int steps = 0;
  std::array<double, 3> orient{};  // EdgeOrient of p for each edge of the found triangle
  int t = Walk(p, start, &steps, &orient);
  if (t < 0) {
    t = ScanAll(p, &orient);
    steps += TriangleCount();
  }
  REACH_ASSERT(t >= 0, "SwingTriangulation::Locate: the triangles do not cover the frame");
  if (hint != nullptr) *hint = t;

  const Tri& tri = triangles_[static_cast<size_t>(t)];
  // The paper's determinants: |s sj sk; 1 1 1| = Orient2d(sj, sk, s), and
  // likewise for beta and gamma, are the walk's edge tests. Orient2d gives
  // the plain double determinant unless it is too close to 0 to trust, and
  // then a value of exact sign, so exact zeros (p on an edge) are recognized
  // and the clamping below only absorbs rounding. The denominator is their
  // sum (the same determinant, |si sj sk; 1 1 1|): each is taken relative to
  // p, so on a sliver triangle it stays accurate where Orient2d(si, sj, sk),
  // relative to a far vertex, cancels (1% off for keys 2^-52 apart). The
  // walk's values have an exact sign but not an exact magnitude: each is
  // retaken within kWeightTolerance of the area (the exact determinant when
  // the floating-point one's error bound is larger; 10% off weights on a
  // sliver otherwise), twice when the first area was far off.
  double area = orient[0] + orient[1] + orient[2];
  for (int pass = 0; pass < 2; ++pass) {
    const double tolerance = kWeightTolerance * std::abs(area);
    if (!(tolerance > 0)) break;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d& a = positions_[static_cast<size_t>(tri.v[static_cast<size_t>(Next(i))])];
      const Eigen::Vector2d& b = positions_[static_cast<size_t>(tri.v[static_cast<size_t>(Prev(i))])];
      orient[static_cast<size_t>(i)] = Orient2dWithin(a, b, p, tolerance);
    }
    const double retaken = orient[0] + orient[1] + orient[2];
    const bool settled = std::abs(retaken) >= 0.5 * std::abs(area);
    area = retaken;
    if (settled) break;
  }
  const double d_alpha = orient[0];
  const double d_beta = orient[1];
  const double d_gamma = orient[2];
  double alpha = d_alpha == 0 ? 0.0 : std::clamp(d_alpha / area, 0.0, 1.0);
  double beta = d_beta == 0 ? 0.0 : std::clamp(d_beta / area, 0.0, 1.0 - alpha);
  double gamma = 0;
  if (d_gamma != 0) {
    gamma = (1.0 - alpha) - beta;
  } else if (d_beta == 0) {
    alpha = 1;  // p at si
  } else if (d_alpha == 0) {
    beta = 1;  // p at sj
  } else {
    beta = 1.0 - alpha;  // p on the edge si-sj
  }

  result.status = TriangulationStatus::kOk;
  result.triangle = t;
  result.vertices = tri.v;
  result.barycentric = Eigen::Vector3d(alpha, beta, gamma);
  result.steps = steps;
  return result;
}

// ----------------------------------------------------------------- editing

namespace {

// A vertex coordinate the exact predicates can take: finite, and 0 or at
// least kMinCoordinate in magnitude.
bool VertexCoordinates(const Eigen::Vector2d& p) {
  auto ok = [](double c) { return c == 0 || std::abs(c) >= kMinCoordinate; };
  return p.allFinite() && ok(p.x()) && ok(p.y());
}

}  // namespace

InsertResult SwingTriangulation::Insert(const Eigen::Vector2d& p) {
  InsertResult result;
  if (!VertexCoordinates(p)) {
    result.status = TriangulationStatus::kInvalidInput;
    return result;
  }
  if (!StrictlyInsideFrame(p)) {
    result.status = TriangulationStatus::kOutsideFrame;
    return result;
  }
  const LocateResult where = Locate(p, &edit_hint_);
  for (VertexId w : where.vertices) {
    if (positions_[static_cast<size_t>(w)] == p) {
      result.status = TriangulationStatus::kDuplicate;
      result.vertex = w;
      return result;
    }
  }
  const VertexId id = VertexIdEnd();
  positions_.push_back(p);
  alive_.push_back(1);
  ++live_vertices_;
  InsertAt(where, id);
  result.status = TriangulationStatus::kOk;
  result.vertex = id;
  return result;
}

TriangulationStatus SwingTriangulation::Remove(VertexId v) {
  if (!IsAlive(v)) return TriangulationStatus::kUnknownVertex;
  if (IsFrameVertex(v)) return TriangulationStatus::kFrameVertex;
  RemoveVertex(v);
  alive_[static_cast<size_t>(v)] = 0;
  --live_vertices_;
  return TriangulationStatus::kOk;
}

TriangulationStatus SwingTriangulation::Move(VertexId v, const Eigen::Vector2d& p) {
  if (!IsAlive(v)) return TriangulationStatus::kUnknownVertex;
  if (IsFrameVertex(v)) return TriangulationStatus::kFrameVertex;
  if (!VertexCoordinates(p)) return TriangulationStatus::kInvalidInput;
  if (!StrictlyInsideFrame(p)) return TriangulationStatus::kOutsideFrame;
  if (positions_[static_cast<size_t>(v)] == p) return TriangulationStatus::kOk;
  {
    const LocateResult where = Locate(p, &edit_hint_);
    for (VertexId w : where.vertices) {
      if (positions_[static_cast<size_t>(w)] == p) return TriangulationStatus::kDuplicate;
    }
  }
  // Remove and reinsert under the same id; nothing can fail past this point.
  RemoveVertex(v);
  positions_[static_cast<size_t>(v)] = p;
  const LocateResult where = Locate(p, &edit_hint_);
  InsertAt(where, v);
  return TriangulationStatus::kOk;
}

int SwingTriangulation::NewTriangle() {
  triangles_.push_back(Tri{{kNoVertex, kNoVertex, kNoVertex}, {-1, -1, -1}});
  return TriangleCount() - 1;
}

void SwingTriangulation::ReplaceNeighbor(int t, int old_neighbor, int new_neighbor) {
  if (t < 0) return;
  Tri& tri = triangles_[static_cast<size_t>(t)];
  for (int& n : tri.n) {
    if (n == old_neighbor) {
      n = new_neighbor;
      return;
    }
  }
  REACH_ASSERT(false, "SwingTriangulation: neighbor links are not mutual");
}

void SwingTriangulation::FreeTriangle(int t) {
  const int last = TriangleCount() - 1;
  if (t != last) {
    triangles_[static_cast<size_t>(t)] = triangles_[static_cast<size_t>(last)];
    for (int n : triangles_[static_cast<size_t>(t)].n) ReplaceNeighbor(n, last, t);
  }
  triangles_.pop_back();
}

void SwingTriangulation::InsertAt(const LocateResult& where, VertexId id) {
  REACH_ASSERT(where.status == TriangulationStatus::kOk, "InsertAt: location failed");
  const Eigen::Vector2d& p = positions_[static_cast<size_t>(id)];
  const int t = where.triangle;
  const Tri old = triangles_[static_cast<size_t>(t)];
  int on_edge = -1;  // p lies on the edge opposite old.v[on_edge]
  for (int i = 0; i < 3; ++i) {
    if (EdgeOrient(old, i, p) == 0) {
      REACH_ASSERT(on_edge < 0, "InsertAt: the point is a vertex");
      on_edge = i;
    }
  }
  edges_to_check_.clear();

  if (on_edge < 0) {
    // Link p to the three corners of its triangle (a, b, c).
    const VertexId a = old.v[0], b = old.v[1], c = old.v[2];
    const int na = old.n[0], nb = old.n[1], nc = old.n[2];
    const int ta = t;
    const int tb = NewTriangle();
    const int tc = NewTriangle();
    triangles_[static_cast<size_t>(ta)] = Tri{{id, b, c}, {na, tb, tc}};
    triangles_[static_cast<size_t>(tb)] = Tri{{id, c, a}, {nb, tc, ta}};
    triangles_[static_cast<size_t>(tc)] = Tri{{id, a, b}, {nc, ta, tb}};
    ReplaceNeighbor(nb, t, tb);
    ReplaceNeighbor(nc, t, tc);
    edges_to_check_.push_back({ta, 0});
    edges_to_check_.push_back({tb, 0});
    edges_to_check_.push_back({tc, 0});
  } else {
    // p on the edge b-c shared by t = (a, b, c) and u = (d, c, b): four
    // triangles around p, in counter-clockwise order a, b, d, c.
    const int i = on_edge;
    const int u = old.n[static_cast<size_t>(i)];
    REACH_ASSERT(u >= 0, "InsertAt: a point strictly inside the frame is on the frame");
    const Tri old_u = triangles_[static_cast<size_t>(u)];
    const int j = old_u.n[0] == t ? 0 : old_u.n[1] == t ? 1 : 2;
    const VertexId a = old.v[static_cast<size_t>(i)];
    const VertexId b = old.v[static_cast<size_t>(Next(i))];
    const VertexId c = old.v[static_cast<size_t>(Prev(i))];
    const VertexId d = old_u.v[static_cast<size_t>(j)];
    const int n_ca = old.n[static_cast<size_t>(Next(i))];
    const int n_ab = old.n[static_cast<size_t>(Prev(i))];
    const int n_bd = old_u.n[static_cast<size_t>(Next(j))];
    const int n_dc = old_u.n[static_cast<size_t>(Prev(j))];
    const int t1 = t;
    const int t2 = NewTriangle();
    const int t3 = u;
    const int t4 = NewTriangle();
    triangles_[static_cast<size_t>(t1)] = Tri{{id, c, a}, {n_ca, t2, t4}};
    triangles_[static_cast<size_t>(t2)] = Tri{{id, a, b}, {n_ab, t3, t1}};
    triangles_[static_cast<size_t>(t3)] = Tri{{id, b, d}, {n_bd, t4, t2}};
    triangles_[static_cast<size_t>(t4)] = Tri{{id, d, c}, {n_dc, t1, t3}};
    ReplaceNeighbor(n_ab, t, t2);
    ReplaceNeighbor(n_dc, u, t4);
    edges_to_check_.push_back({t1, 0});
    edges_to_check_.push_back({t2, 0});
    edges_to_check_.push_back({t3, 0});
    edges_to_check_.push_back({t4, 0});
  }
  Legalize();
  edit_hint_ = t;
}

void SwingTriangulation::Flip(int t, int i) {
  // t = (a, b, c) and u = (d, c, b) across b-c become (a, b, d) and (a, d, c).
  const Tri old_t = triangles_[static_cast<size_t>(t)];
  const int u = old_t.n[static_cast<size_t>(i)];
  const Tri old_u = triangles_[static_cast<size_t>(u)];
  const int j = old_u.n[0] == t ? 0 : old_u.n[1] == t ? 1 : 2;
  const VertexId a = old_t.v[static_cast<size_t>(i)];
  const VertexId b = old_t.v[static_cast<size_t>(Next(i))];
  const VertexId c = old_t.v[static_cast<size_t>(Prev(i))];
  const VertexId d = old_u.v[static_cast<size_t>(j)];
  const int n_ca = old_t.n[static_cast<size_t>(Next(i))];
  const int n_ab = old_t.n[static_cast<size_t>(Prev(i))];
  const int n_bd = old_u.n[static_cast<size_t>(Next(j))];
  const int n_dc = old_u.n[static_cast<size_t>(Prev(j))];
  triangles_[static_cast<size_t>(t)] = Tri{{a, b, d}, {n_bd, u, n_ab}};
  triangles_[static_cast<size_t>(u)] = Tri{{a, d, c}, {n_dc, n_ca, t}};
  ReplaceNeighbor(n_bd, u, t);
  ReplaceNeighbor(n_ca, t, u);
}

void SwingTriangulation::Legalize() {
  // Lawson's flip algorithm: an edge whose opposite vertex lies strictly
  // inside the circumcircle is flipped, and the four edges around the new
  // diagonal are checked again. Strictness makes it terminate on co-circular
  // points. A stale entry (its triangle was rewritten by a later flip) only
  // checks some other edge; every edge a flip touched was pushed afresh.
  while (!edges_to_check_.empty()) {
    const Edge e = edges_to_check_.back();
    edges_to_check_.pop_back();
    const Tri& tri = triangles_[static_cast<size_t>(e.t)];
    const int u = tri.n[static_cast<size_t>(e.i)];
    if (u < 0) continue;
    const Tri& other = triangles_[static_cast<size_t>(u)];
    const int j = other.n[0] == e.t ? 0 : other.n[1] == e.t ? 1 : 2;
    const Eigen::Vector2d& a = positions_[static_cast<size_t>(tri.v[static_cast<size_t>(e.i)])];
    const Eigen::Vector2d& b = positions_[static_cast<size_t>(tri.v[static_cast<size_t>(Next(e.i))])];
    const Eigen::Vector2d& c = positions_[static_cast<size_t>(tri.v[static_cast<size_t>(Prev(e.i))])];
    const Eigen::Vector2d& d = positions_[static_cast<size_t>(other.v[static_cast<size_t>(j)])];
    if (InCircle(a, b, c, d) <= 0) continue;
    Flip(e.t, e.i);
    // After the flip e.t = (a, b, d), u = (a, d, c).
    edges_to_check_.push_back({e.t, 0});  // b-d
    edges_to_check_.push_back({e.t, 2});  // a-b
    edges_to_check_.push_back({u, 0});    // d-c
    edges_to_check_.push_back({u, 1});    // c-a
  }
}

void SwingTriangulation::RemoveVertex(VertexId v) {
  const Eigen::Vector2d p = positions_[static_cast<size_t>(v)];
  const LocateResult where = Locate(p, &edit_hint_);
  REACH_ASSERT(where.status == TriangulationStatus::kOk, "RemoveVertex: vertex not found");
  int t = where.triangle;
  int k = 0;
  while (k < 3 && triangles_[static_cast<size_t>(t)].v[static_cast<size_t>(k)] != v) ++k;
  REACH_ASSERT(k < 3, "RemoveVertex: the triangle at a vertex does not contain it");

  // The link of v, counter-clockwise: ring_[r] -> ring_[r+1] is an edge of
  // the hole with ring_outer_[r] on its far side.
  ring_.clear();
  ring_outer_.clear();
  ring_triangles_.clear();
  const int first = t;
  do {
    const Tri& tri = triangles_[static_cast<size_t>(t)];
    ring_.push_back(tri.v[static_cast<size_t>(Next(k))]);
    ring_outer_.push_back(tri.n[static_cast<size_t>(k)]);
    ring_triangles_.push_back(t);
    t = tri.n[static_cast<size_t>(Next(k))];  // across v-ring_.back()'s successor
    REACH_ASSERT(t >= 0, "RemoveVertex: vertex on the frame boundary");
    const Tri& next = triangles_[static_cast<size_t>(t)];
    k = next.v[0] == v ? 0 : next.v[1] == v ? 1 : 2;
  } while (t != first);
  const int m = static_cast<int>(ring_.size());
  REACH_ASSERT(m >= 3, "RemoveVertex: vertex of degree < 3");

  // Reuse the lowest m - 2 slots for the new triangles, so that freeing the
  // two highest never moves a new triangle.
  std::sort(ring_triangles_.begin(), ring_triangles_.end());
  auto link = [this](int tri, int edge, int across) {
    // Makes tri's edge and the same edge of `across` point at each other.
    Tri& self = triangles_[static_cast<size_t>(tri)];
    self.n[static_cast<size_t>(edge)] = across;
    if (across < 0) return;
    const VertexId q = self.v[static_cast<size_t>(Next(edge))];
    const VertexId r = self.v[static_cast<size_t>(Prev(edge))];
    Tri& other = triangles_[static_cast<size_t>(across)];
    for (int i = 0; i < 3; ++i) {
      const VertexId w = other.v[static_cast<size_t>(i)];
      if (w != q && w != r) {
        other.n[static_cast<size_t>(i)] = tri;
        return;
      }
    }
    REACH_ASSERT(false, "RemoveVertex: linked triangles share no edge");
  };

  // Ear clipping of the hole. An ear is a strictly convex corner whose
  // triangle holds no other hole vertex (closed test); every simple polygon
  // with more than three corners has one. ring_outer_ follows the clipped
  // polygon: after clipping, the new diagonal's far side is the ear.
  edges_to_check_.clear();
  int size = m;
  int slot = 0;
  int corner = 0;
  while (size > 3) {
    bool clipped = false;
    for (int tries = 0; tries < size && !clipped; ++tries, corner = (corner + 1) % size) {
      const int prev = (corner + size - 1) % size;
      const int next = (corner + 1) % size;
      const Eigen::Vector2d& qp = positions_[static_cast<size_t>(ring_[static_cast<size_t>(prev)])];
      const Eigen::Vector2d& qc = positions_[static_cast<size_t>(ring_[static_cast<size_t>(corner)])];
      const Eigen::Vector2d& qn = positions_[static_cast<size_t>(ring_[static_cast<size_t>(next)])];
      if (Orient2d(qp, qc, qn) <= 0) continue;
      bool empty = true;
      for (int r = 0; r < size && empty; ++r) {
        if (r == prev || r == corner || r == next) continue;
        const Eigen::Vector2d& q = positions_[static_cast<size_t>(ring_[static_cast<size_t>(r)])];
        empty = !(Orient2d(qp, qc, q) >= 0 && Orient2d(qc, qn, q) >= 0 && Orient2d(qn, qp, q) >= 0);
      }
      if (!empty) continue;
      const int tri = ring_triangles_[static_cast<size_t>(slot++)];
      triangles_[static_cast<size_t>(tri)].v = {ring_[static_cast<size_t>(prev)],
                                                ring_[static_cast<size_t>(corner)],
                                                ring_[static_cast<size_t>(next)]};
      link(tri, 0, ring_outer_[static_cast<size_t>(corner)]);  // corner-next
      link(tri, 2, ring_outer_[static_cast<size_t>(prev)]);    // prev-corner
      triangles_[static_cast<size_t>(tri)].n[1] = -1;          // next-prev: linked later
      edges_to_check_.push_back({tri, 0});
      edges_to_check_.push_back({tri, 2});
      ring_outer_[static_cast<size_t>(prev)] = tri;
      ring_.erase(ring_.begin() + corner);
      ring_outer_.erase(ring_outer_.begin() + corner);
      --size;
      if (corner == size) corner = 0;
      clipped = true;
    }
    REACH_ASSERT(clipped, "RemoveVertex: no ear in the hole");
  }
  const int last = ring_triangles_[static_cast<size_t>(slot++)];
  triangles_[static_cast<size_t>(last)].v = {ring_[0], ring_[1], ring_[2]};
  for (int e = 0; e < 3; ++e) {
    // Edge opposite ring_[e] runs ring_[e+1] -> ring_[e+2].
    link(last, e, ring_outer_[static_cast<size_t>(Next(e))]);
    edges_to_check_.push_back({last, e});
  }
  FreeTriangle(ring_triangles_[static_cast<size_t>(m - 1)]);
  FreeTriangle(ring_triangles_[static_cast<size_t>(m - 2)]);
  Legalize();
  edit_hint_ = last;
}

}  // namespace reach
