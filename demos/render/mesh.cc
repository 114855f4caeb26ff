#include "reach/render/mesh.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <utility>
#include <numbers>

#include "reach/ik/assert.h"

namespace reach {
namespace {

constexpr double kPi = std::numbers::pi;

bool Finite(const Eigen::Vector3f& v) { return v.allFinite(); }

// A unit rotation taking +z to `direction` (unit).
Eigen::Quaterniond RotationFromZ(const Eigen::Vector3d& direction) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), direction);
}

}  // namespace

std::string Validate(const MeshData& mesh) {
  const size_t n = mesh.positions.size();
  if (n == 0 || mesh.indices.size() < 3) return "mesh has no triangles";
  if (mesh.indices.size() % 3 != 0) return "index count is not a multiple of three";
  if (!mesh.normals.empty() && mesh.normals.size() != n) return "normals and positions differ in count";
  if (!mesh.colors.empty() && mesh.colors.size() != n) return "colors and positions differ in count";
  for (const Eigen::Vector3d& p : mesh.positions) {
    if (!p.allFinite()) return "non-finite position";
  }
  for (const Eigen::Vector3d& normal : mesh.normals) {
    if (!normal.allFinite()) return "non-finite normal";
  }
  for (const Eigen::Vector3f& c : mesh.colors) {
    if (!Finite(c)) return "non-finite color";
  }
  for (int index : mesh.indices) {
    if (index < 0 || static_cast<size_t>(index) >= n) {
      return "index " + std::to_string(index) + " outside the " + std::to_string(n) + " positions";
    }
  }
  return {};
}

std::string Validate(const SkinnedMeshData& skinned) {
  std::string why = Validate(skinned.mesh);
  if (!why.empty()) return why;
  if (skinned.influences.size() != skinned.mesh.positions.size()) {
    return "influences and positions differ in count";
  }
  if (skinned.bind_model.empty()) return "no bind transforms";
  for (const Transform& bind : skinned.bind_model) {
    if (!bind.translation.allFinite() || !bind.rotation.coeffs().allFinite() ||
        std::abs(bind.rotation.norm() - 1) > 1e-6) {
      return "bind transform not finite with a unit rotation";
    }
  }
  const int bones = static_cast<int>(skinned.bind_model.size());
  for (size_t v = 0; v < skinned.influences.size(); ++v) {
    const VertexInfluences& influence = skinned.influences[v];
    double sum = 0;
    for (int i = 0; i < 4; ++i) {
      const double w = influence.weights[i];
      if (!std::isfinite(w) || w < 0) return "vertex " + std::to_string(v) + ": negative or non-finite weight";
      if (influence.bones[i] < 0 || w == 0) continue;
      if (influence.bones[i] >= bones) {
        return "vertex " + std::to_string(v) + ": bone " + std::to_string(influence.bones[i]) +
               " outside the " + std::to_string(bones) + " bind transforms";
      }
      sum += w;
    }
    if (!(sum > 0)) return "vertex " + std::to_string(v) + " has no weight";
  }
  return {};
}

MeshData MakeBoxMesh(const Eigen::Vector3d& half_extents) {
  MeshData mesh;
  mesh.double_sided = false;
  // Four vertices per face so that each face has its own normal.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const Eigen::Vector3d n = sign * Eigen::Vector3d::Unit(axis);
      const Eigen::Vector3d u = Eigen::Vector3d::Unit((axis + 1) % 3);
      const Eigen::Vector3d v = n.cross(u);  // u x v = n: counter-clockwise from outside
      const int base = mesh.vertex_count();
      for (int corner = 0; corner < 4; ++corner) {
        const double cu = (corner == 1 || corner == 2) ? 1 : -1;
        const double cv = (corner >= 2) ? 1 : -1;
        const Eigen::Vector3d p = n + cu * u + cv * v;
        mesh.positions.push_back(p.cwiseProduct(half_extents));
        mesh.normals.push_back(n);
      }
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return mesh;
}

MeshData MakeSphereMesh(double radius, int segments, int rings) {
  segments = std::max(segments, 3);
  rings = std::max(rings, 2);
  MeshData mesh;
  mesh.double_sided = false;
  for (int r = 0; r <= rings; ++r) {
    const double theta = kPi * r / rings;  // from the north pole (+z)
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      mesh.positions.push_back(radius * n);
      mesh.normals.push_back(n);
    }
  }
  const int row = segments + 1;
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int a = r * row + s, b = a + row;
      if (r != 0) mesh.indices.insert(mesh.indices.end(), {a, b, a + 1});
      if (r != rings - 1) mesh.indices.insert(mesh.indices.end(), {a + 1, b, b + 1});
    }
  }
  return mesh;
}

MeshData MakeCylinderMesh(double radius, double length, int segments) {
  segments = std::max(segments, 3);
  MeshData mesh;
  mesh.double_sided = false;
  for (int s = 0; s <= segments; ++s) {
    const double phi = 2 * kPi * s / segments;
    const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0);
    mesh.positions.push_back(radius * n);
    mesh.normals.push_back(n);
    mesh.positions.push_back(radius * n + Eigen::Vector3d(0, 0, length));
    mesh.normals.push_back(n);
  }
  for (int s = 0; s < segments; ++s) {
    const int a = 2 * s;
    mesh.indices.insert(mesh.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  for (int cap = 0; cap < 2; ++cap) {
    const Eigen::Vector3d n(0, 0, cap == 0 ? -1 : 1);
    const double z = cap == 0 ? 0 : length;
    const int centre = mesh.vertex_count();
    mesh.positions.emplace_back(0, 0, z);
    mesh.normals.push_back(n);
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      mesh.positions.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
      mesh.normals.push_back(n);
    }
    for (int s = 0; s < segments; ++s) {
      const int a = centre + 1 + s, b = centre + 1 + (s + 1) % segments;
      if (cap == 0) {
        mesh.indices.insert(mesh.indices.end(), {centre, b, a});
      } else {
        mesh.indices.insert(mesh.indices.end(), {centre, a, b});
      }
    }
  }
  return mesh;
}

MeshData MakeConeMesh(double radius, double length, int segments) {
  segments = std::max(segments, 3);
  MeshData mesh;
  mesh.double_sided = false;
  const double slant = std::hypot(radius, length);
  for (int s = 0; s <= segments; ++s) {
    const double phi = 2 * kPi * s / segments;
    const double phi_mid = 2 * kPi * (s + 0.5) / segments;
    const Eigen::Vector3d n(length * std::cos(phi) / slant, length * std::sin(phi) / slant, radius / slant);
    mesh.positions.emplace_back(radius * std::cos(phi), radius * std::sin(phi), 0);
    mesh.normals.push_back(n);
    mesh.positions.emplace_back(0, 0, length);
    mesh.normals.emplace_back(length * std::cos(phi_mid) / slant, length * std::sin(phi_mid) / slant,
                              radius / slant);
  }
  for (int s = 0; s < segments; ++s) {
    const int a = 2 * s;
    mesh.indices.insert(mesh.indices.end(), {a, a + 2, a + 1});
  }
  const int centre = mesh.vertex_count();
  mesh.positions.emplace_back(0, 0, 0);
  mesh.normals.emplace_back(0, 0, -1);
  for (int s = 0; s < segments; ++s) {
    const double phi = 2 * kPi * s / segments;
    mesh.positions.emplace_back(radius * std::cos(phi), radius * std::sin(phi), 0);
    mesh.normals.emplace_back(0, 0, -1);
  }
  for (int s = 0; s < segments; ++s) {
    mesh.indices.insert(mesh.indices.end(),
                        {centre, centre + 1 + (s + 1) % segments, centre + 1 + s});
  }
  return mesh;
}

MeshData MakeCapsuleMesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                         int segments, int rings) {
  segments = std::max(segments, 3);
  rings = std::max(rings, 1);
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  const Eigen::Quaterniond rotation =
      length > 1e-12 ? RotationFromZ(axis / length) : Eigen::Quaterniond::Identity();
  MeshData mesh;
  mesh.double_sided = false;
  // Latitude rows from the pole beyond b (+z) down to the pole beyond a;
  // the two equator rows sit at the segment's ends.
  const int rows = 2 * rings + 2;
  for (int r = 0; r < rows; ++r) {
    const bool top = r <= rings;
    const double theta = top ? (kPi / 2) * r / rings : (kPi / 2) * (1 + static_cast<double>(r - rings - 1) / rings);
    const double z_centre = top ? length : 0;
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      const Eigen::Vector3d p = radius * n + Eigen::Vector3d(0, 0, z_centre);
      mesh.positions.push_back(a + rotation * p);
      mesh.normals.push_back(rotation * n);
    }
  }
  const int row = segments + 1;
  for (int r = 0; r + 1 < rows; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int i0 = r * row + s, i1 = i0 + row;
      if (r != 0) mesh.indices.insert(mesh.indices.end(), {i0, i1, i0 + 1});
      if (r != rows - 2) mesh.indices.insert(mesh.indices.end(), {i0 + 1, i1, i1 + 1});
    }
  }
  return mesh;
}

void AppendMesh(const MeshData& part, const Eigen::Isometry3d& transform, MeshData* into,
                const Eigen::Vector3f& color) {
  const int base = into->vertex_count();
  // Keep attribute arrays parallel: fill in what one side lacks.
  if (!part.colors.empty() || !into->colors.empty() || color != Eigen::Vector3f::Ones()) {
    into->colors.resize(static_cast<size_t>(base), Eigen::Vector3f::Ones());
    if (part.colors.empty()) {
      into->colors.insert(into->colors.end(), part.positions.size(), color);
    } else {
      into->colors.insert(into->colors.end(), part.colors.begin(), part.colors.end());
    }
  }
  const bool normals = !part.normals.empty() && (into->normals.size() == static_cast<size_t>(base));
  if (!normals && !into->normals.empty()) into->normals.clear();  // mixed: fall back to faceted
  const Eigen::Matrix3d rotation = transform.linear();
  for (size_t i = 0; i < part.positions.size(); ++i) {
    into->positions.push_back(transform * part.positions[i]);
    if (normals) into->normals.push_back((rotation * part.normals[i]).normalized());
  }
  for (int index : part.indices) into->indices.push_back(base + index);
}

void ComputeSmoothNormals(MeshData* mesh) {
  mesh->normals.assign(mesh->positions.size(), Eigen::Vector3d::Zero());
  for (size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
    const int i0 = mesh->indices[t], i1 = mesh->indices[t + 1], i2 = mesh->indices[t + 2];
    const Eigen::Vector3d n = (mesh->positions[i1] - mesh->positions[i0])
                                  .cross(mesh->positions[i2] - mesh->positions[i0]);
    mesh->normals[i0] += n;
    mesh->normals[i1] += n;
    mesh->normals[i2] += n;
  }
  for (Eigen::Vector3d& n : mesh->normals) {
    const double length = n.norm();
    n = length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::UnitY();
  }
}

namespace {

// Appends `part` in bone frame `bone` to the skin, bound to that bone.
void AppendBound(const MeshData& part, int bone, const Skeleton& skeleton,
                 const Eigen::Vector3f& color, SkinnedMeshData* skin) {
  AppendMesh(part, skeleton.rest_model(bone).ToIsometry(), &skin->mesh, color);
  VertexInfluences influence;
  influence.bones[0] = bone;
  influence.weights[0] = 1;
  skin->influences.insert(skin->influences.end(), part.positions.size(), influence);
}

SkinnedMeshData EmptySkin(const Skeleton& skeleton) {
  SkinnedMeshData skin;
  skin.mesh.double_sided = false;
  skin.bind_model.assign(skeleton.rest_model().begin(), skeleton.rest_model().end());
  return skin;
}

}  // namespace

SkinnedMeshData MakeCapsuleSkin(const Skeleton& skeleton, std::span<const SkinCapsule> capsules,
                                int segments, int rings) {
  SkinnedMeshData skin = EmptySkin(skeleton);
  for (const SkinCapsule& capsule : capsules) {
    if (capsule.bone < 0 || capsule.bone >= skeleton.joint_count() || !(capsule.radius > 0) ||
        !capsule.a.allFinite() || !capsule.b.allFinite()) {
      continue;
    }
    AppendBound(MakeCapsuleMesh(capsule.a, capsule.b, capsule.radius, segments, rings), capsule.bone,
                skeleton, capsule.color, &skin);
  }
  return skin;
}

Eigen::Vector3f BodyPartColor(const std::string& name) {
  auto ends_with = [&name](const char* suffix) {
    const std::string s(suffix);
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  const bool right = ends_with("_r") || ends_with("_R") || ends_with(".R") ||
                     name.find("Right") != std::string::npos;
  const bool left = ends_with("_l") || ends_with("_L") || ends_with(".L") ||
                    name.find("Left") != std::string::npos;
  if (right) return Eigen::Vector3f(0.86f, 0.72f, 0.60f);
  if (left) return Eigen::Vector3f(0.66f, 0.72f, 0.82f);
  return Eigen::Vector3f(0.80f, 0.78f, 0.74f);
}

SkinnedMeshData MakeBodyPartSkin(const Skeleton& skeleton, std::span<const BodyPartDesc> parts,
                                 int segments, int rings) {
  SkinnedMeshData skin = EmptySkin(skeleton);
  for (const BodyPartDesc& part : parts) {
    if (part.bone < 0 || part.bone >= skeleton.joint_count()) continue;
    const Eigen::Vector3f color = BodyPartColor(part.name);
    if (part.shape == PartShape::kCapsule) {
      if (!(part.radius > 0) || !part.a.allFinite() || !part.b.allFinite()) continue;
      AppendBound(MakeCapsuleMesh(part.a, part.b, part.radius, segments, rings), part.bone, skeleton,
                  color, &skin);
    } else {
      if (part.hull_points.empty()) continue;
      Eigen::Vector3d lo = part.hull_points.front(), hi = lo;
      for (const Eigen::Vector3d& p : part.hull_points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      if (!lo.allFinite() || !hi.allFinite()) continue;
      const Eigen::Vector3d half = (0.5 * (hi - lo)).cwiseMax(Eigen::Vector3d::Constant(1e-3));
      MeshData box = MakeBoxMesh(half);
      const Eigen::Isometry3d at(Eigen::Translation3d(0.5 * (lo + hi)));
      MeshData placed;
      AppendMesh(box, at, &placed);
      AppendBound(placed, part.bone, skeleton, color, &skin);
    }
  }
  return skin;
}

}  // namespace reach

namespace reach {

namespace {

// Vertices welded by position to a grid of 1e-9 of the mesh's size:
// imported meshes repeat vertices per face, generated ones at their seams.
struct Weld {
  std::vector<uint32_t> id;  // per vertex, its welded vertex
  Eigen::Vector3d lo, hi;    // the positions' bounds, mesh units
  double size = 0;           // |hi - lo|, mesh units
};

Weld WeldByPosition(const std::vector<Eigen::Vector3d>& positions) {
  Weld weld;
  weld.lo = positions.front();
  weld.hi = weld.lo;
  for (const Eigen::Vector3d& p : positions) {
    weld.lo = weld.lo.cwiseMin(p);
    weld.hi = weld.hi.cwiseMax(p);
  }
  weld.size = (weld.hi - weld.lo).norm();
  const double grid = weld.size > 0 ? 1e-9 * weld.size : 1.0;
  using Cell = std::array<long long, 3>;
  std::vector<Cell> cells(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      cells[i][static_cast<size_t>(c)] = std::llround((positions[i][c] - weld.lo[c]) / grid);
    }
  }
  std::vector<int> order(positions.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto less = [&](int a, int b) { return cells[static_cast<size_t>(a)] < cells[static_cast<size_t>(b)]; };
  std::sort(order.begin(), order.end(), less);
  weld.id.resize(positions.size());
  uint32_t next = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && less(order[i - 1], order[i])) ++next;
    weld.id[static_cast<size_t>(order[i])] = next;
  }
  return weld;
}

// One triangle's walk along one edge.
struct EdgeUse {
  uint64_t key;   // (min << 32) | max of the edge's welded ends
  uint32_t tri;
  bool forward;   // walked min -> max
};

// Every edge of every triangle, sorted by its undirected key, so that the
// triangles sharing an edge are next to each other. A triangle with welded
// corners draws nothing: it is marked degenerate and has no edges.
std::vector<EdgeUse> SortedEdgeUses(const std::vector<int>& idx, size_t triangles, const Weld& weld,
                                    std::vector<char>* degenerate) {
  auto corner = [&](size_t t, int k) { return weld.id[static_cast<size_t>(idx[3 * t + static_cast<size_t>(k)])]; };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * triangles);
  degenerate->assign(triangles, 0);
  for (size_t t = 0; t < triangles; ++t) {
    if (corner(t, 0) == corner(t, 1) || corner(t, 1) == corner(t, 2) || corner(t, 2) == corner(t, 0)) {
      (*degenerate)[t] = 1;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = corner(t, k), b = corner(t, (k + 1) % 3);
      const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      uses.push_back({key, static_cast<uint32_t>(t), a < b});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key; });
  return uses;
}

// Calls visit(i, j) for each run uses[i, j) of one edge.
template <typename Visit>
void ForEachEdge(const std::vector<EdgeUse>& uses, Visit visit) {
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    visit(i, j);
    i = j;
  }
}

// Per triangle, the triangles joined to it across edges that exactly two
// share, and whether the neighbour walks the edge the same way (then one of
// them must flip).
using Neighbours = std::vector<std::vector<std::pair<uint32_t, bool>>>;

Neighbours NeighboursAcrossEdges(const std::vector<EdgeUse>& uses, size_t triangles) {
  Neighbours neighbours(triangles);
  ForEachEdge(uses, [&](size_t i, size_t j) {
    if (j - i != 2) return;
    const bool same = uses[i].forward == uses[i + 1].forward;
    neighbours[uses[i].tri].push_back({uses[i + 1].tri, same});
    neighbours[uses[i + 1].tri].push_back({uses[i].tri, same});
  });
  return neighbours;
}

struct Parts {
  std::vector<int> part;   // per triangle, its part
  std::vector<char> flip;  // per triangle, 1 when wound against the part's first
  std::vector<char> open;  // per part, 1 when it cannot be closed
};

// Parts by breadth-first search, each triangle's flip relative to the
// part's first; a flip conflict (a Moebius strip) or a degenerate triangle
// leaves the part open.
Parts FindParts(const Neighbours& neighbours, const std::vector<char>& degenerate) {
  const size_t triangles = neighbours.size();
  Parts parts;
  parts.part.assign(triangles, -1);
  parts.flip.assign(triangles, 0);
  std::vector<uint32_t> queue;
  for (size_t seed = 0; seed < triangles; ++seed) {
    if (parts.part[seed] >= 0) continue;
    const int id = static_cast<int>(parts.open.size());
    parts.open.push_back(0);
    parts.part[seed] = id;
    queue.assign(1, static_cast<uint32_t>(seed));
    for (size_t q = 0; q < queue.size(); ++q) {
      const uint32_t t = queue[q];
      if (degenerate[t]) parts.open[static_cast<size_t>(id)] = 1;
      for (const auto& [n, same] : neighbours[t]) {
        const char want = static_cast<char>(parts.flip[t] ^ (same ? 1 : 0));
        if (parts.part[n] < 0) {
          parts.part[n] = id;
          parts.flip[n] = want;
          queue.push_back(n);
        } else if (parts.flip[n] != want) {
          parts.open[static_cast<size_t>(id)] = 1;
        }
      }
    }
  }
  return parts;
}

// Closed: within the part, each edge is walked as often one way as the
// other (an edge of four triangles, where two closed parts touch, too).
void OpenUnbalancedParts(const std::vector<EdgeUse>& uses, Parts* parts) {
  const std::vector<int>& part = parts->part;
  ForEachEdge(uses, [&](size_t i, size_t j) {
    if (j - i == 2 && part[uses[i].tri] == part[uses[i + 1].tri]) return;
    for (size_t a = i; a < j; ++a) {
      const int p = part[uses[a].tri];
      int balance = 0;
      for (size_t b = i; b < j; ++b) {
        if (part[uses[b].tri] != p) continue;
        balance += (uses[b].forward != (parts->flip[uses[b].tri] != 0)) ? 1 : -1;
      }
      if (balance != 0) parts->open[static_cast<size_t>(p)] = 1;
    }
  });
}

// Per part, its signed volume (divergence theorem) as its first triangle
// winds it: positive when that is counter-clockwise from outside.
std::vector<double> SignedVolumes(const std::vector<Eigen::Vector3d>& positions, const std::vector<int>& idx,
                                  const Parts& parts, const Eigen::Vector3d& centre) {
  std::vector<double> volume(parts.open.size(), 0.0);
  for (size_t t = 0; t < parts.part.size(); ++t) {
    const Eigen::Vector3d a = positions[static_cast<size_t>(idx[3 * t])] - centre;
    const Eigen::Vector3d b = positions[static_cast<size_t>(idx[3 * t + 1])] - centre;
    const Eigen::Vector3d c = positions[static_cast<size_t>(idx[3 * t + 2])] - centre;
    const double v = a.dot(b.cross(c)) / 6;
    volume[static_cast<size_t>(parts.part[t])] += parts.flip[t] ? -v : v;
  }
  return volume;
}

// The closed parts' triangles first, wound outward, then the rest and any
// trailing indices as they were; returns the closed triangles' count.
int ClosedPartsFirst(const Parts& parts, const std::vector<double>& volume, double tiny, std::vector<int>* indices) {
  std::vector<int>& idx = *indices;
  const size_t triangles = parts.part.size();
  std::vector<int> closed, rest;
  closed.reserve(idx.size());
  rest.reserve(idx.size());
  for (size_t t = 0; t < triangles; ++t) {
    const size_t p = static_cast<size_t>(parts.part[t]);
    const int* tri = &idx[3 * t];
    if (parts.open[p] || !(std::abs(volume[p]) > tiny)) {
      rest.insert(rest.end(), tri, tri + 3);
      continue;
    }
    const bool reverse = (parts.flip[t] != 0) != (volume[p] < 0);
    if (reverse) {
      closed.insert(closed.end(), {tri[0], tri[2], tri[1]});
    } else {
      closed.insert(closed.end(), tri, tri + 3);
    }
  }
  const int count = static_cast<int>(closed.size() / 3);
  closed.insert(closed.end(), rest.begin(), rest.end());
  closed.insert(closed.end(), idx.begin() + static_cast<std::ptrdiff_t>(3 * triangles), idx.end());
  idx.swap(closed);
  return count;
}

}  // namespace

int OrientClosedParts(const std::vector<Eigen::Vector3d>& positions, std::vector<int>* indices) {
  const size_t triangles = indices->size() / 3;
  if (triangles == 0) return 0;
  const Weld weld = WeldByPosition(positions);
  std::vector<char> degenerate;
  const std::vector<EdgeUse> uses = SortedEdgeUses(*indices, triangles, weld, &degenerate);
  Parts parts = FindParts(NeighboursAcrossEdges(uses, triangles), degenerate);
  OpenUnbalancedParts(uses, &parts);
  const Eigen::Vector3d centre = 0.5 * (weld.lo + weld.hi);  // fewer cancelling digits
  const std::vector<double> volume = SignedVolumes(positions, *indices, parts, centre);
  const double tiny = 1e-12 * weld.size * weld.size * weld.size;
  return ClosedPartsFirst(parts, volume, tiny, indices);
}

void SkinPositions(const SkinnedMeshData& skin, std::span<const Transform> pose_model,
                   const Eigen::Isometry3d& world_from_model, std::vector<Eigen::Vector3d>* out) {
  out->resize(skin.mesh.positions.size());
  for (size_t v = 0; v < skin.mesh.positions.size(); ++v) {
    const VertexInfluences& in = skin.influences[v];
    double total = 0;
    for (int k = 0; k < 4; ++k)
      if (in.bones[k] >= 0 && in.weights[k] > 0) total += in.weights[k];
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      if (in.bones[k] < 0 || !(in.weights[k] > 0)) continue;
      const size_t bone = static_cast<size_t>(in.bones[k]);
      REACH_ASSERT(bone < pose_model.size() && bone < skin.bind_model.size(), "SkinPositions: a bone past the pose");
      p += (in.weights[k] / total) * (pose_model[bone] * (skin.bind_model[bone].Inverse() * skin.mesh.positions[v]));
    }
    (*out)[v] = world_from_model * p;
  }
}

}  // namespace reach
