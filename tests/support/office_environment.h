// A procedural office for collision tests and benchmarks: a table with a
// drawer pedestal, a monitor, a keyboard, a mug and a lamp on or around it,
// a bookshelf with books, a chair, two walls and optionally a floor,
// tessellated to well over 12,000 triangles (the paper's benchmark size).
//
// Laid out around a character standing at the origin in the body frame: y up,
// the character faces +z, its left is +x, feet on y = 0; about 1.75 m tall
// with shoulders at 1.45 m (StandingHuman below). Everything is at least
// 0.45 m in front of it, 0.95 m to its left and 0.5 m to its right, so its
// T-pose and arms-down pose are free, and the space in front (z 0.15..0.45
// at any height, and above the table under the monitor) is free for targets.
//
// Header-only: tests, benchmarks and the engine bench include it.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/collision_world.h"

namespace reach::testing {

struct OfficeMesh {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;  // world (body frame), m
  std::vector<int> indices;               // 3 per triangle
  bool closed = true;                     // every mesh here bounds solids
  int triangles() const { return static_cast<int>(indices.size() / 3); }
};

struct OfficeBox {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

struct OfficeSphere {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
};

struct OfficeCapsule {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // segment along local z
  double radius = 0;
  double half_length = 0;
};

struct OfficeOptions {
  // Longest edge of the grid cells flat faces are split into, m: `cell` for
  // the table and what stands on it (where hands go), `coarse_cell` for the
  // shelf, books and chair, `wall_cell` for the walls and floor. The
  // defaults give about 16,000 triangles.
  double cell = 0.04;
  double coarse_cell = 0.08;
  double wall_cell = 0.3;
  int cylinder_segments = 32;
  bool floor = false;  // a floor slab under y = 0 (the feet stand on it)
};

// An axis-aligned slab, for landmarks.
struct OfficeBounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
};

struct OfficeEnvironment {
  std::vector<OfficeMesh> meshes;
  std::vector<OfficeBox> boxes;
  std::vector<OfficeSphere> spheres;
  std::vector<OfficeCapsule> capsules;
  // Landmarks for tests: the table top slab (part of mesh "table") and a
  // region in front of the character that no obstacle touches.
  OfficeBounds table_top;
  OfficeBounds free_space;

  int TriangleCount() const {
    int n = 0;
    for (const OfficeMesh& m : meshes) n += m.triangles();
    return n;
  }
};

namespace office_detail {

// Appends closed, tessellated solids to one mesh.
class MeshBuilder {
 public:
  explicit MeshBuilder(OfficeMesh* mesh, double cell) : mesh_(mesh), cell_(cell) {}

  // An axis-aligned box from lo to hi, every face a grid of cells <= cell.
  void Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    const Eigen::Vector3d size = hi - lo;
    int n[3];
    for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil(size[k] / cell_)));
    // Each face: fixed axis k at lo or hi; grid over axes u, v; outward order.
    for (int k = 0; k < 3; ++k) {
      const int u = (k + 1) % 3, v = (k + 2) % 3;
      for (int side = 0; side < 2; ++side) {
        const int base = static_cast<int>(mesh_->vertices.size());
        for (int j = 0; j <= n[v]; ++j) {
          for (int i = 0; i <= n[u]; ++i) {
            Eigen::Vector3d p;
            p[k] = side == 0 ? lo[k] : hi[k];
            p[u] = lo[u] + size[u] * i / n[u];
            p[v] = lo[v] + size[v] * j / n[v];
            mesh_->vertices.push_back(p);
          }
        }
        const int row = n[u] + 1;
        for (int j = 0; j < n[v]; ++j) {
          for (int i = 0; i < n[u]; ++i) {
            const int a = base + j * row + i, b = a + 1, c = a + row, d = c + 1;
            if (side == 1) {
              Quad(a, b, d, c);
            } else {
              Quad(a, c, d, b);
            }
          }
        }
      }
    }
  }

  // A vertical cylinder (y up) standing on `base`, its side split into rings
  // of height <= cell and its caps into concentric rings.
  void Cylinder(const Eigen::Vector3d& base, double radius, double height, int segments) {
    const int rings = std::max(1, static_cast<int>(std::ceil(height / cell_)));
    const int cap_rings = std::max(1, static_cast<int>(std::ceil(radius / cell_)));
    auto at = [&](double r, double angle, double y) {
      return Eigen::Vector3d(base.x() + r * std::cos(angle), base.y() + y,
                             base.z() + r * std::sin(angle));
    };
    const double step = 2 * std::numbers::pi / segments;
    const int side = static_cast<int>(mesh_->vertices.size());
    for (int j = 0; j <= rings; ++j) {
      for (int i = 0; i < segments; ++i) mesh_->vertices.push_back(at(radius, i * step, height * j / rings));
    }
    for (int j = 0; j < rings; ++j) {
      for (int i = 0; i < segments; ++i) {
        const int i1 = (i + 1) % segments;
        Quad(side + j * segments + i, side + (j + 1) * segments + i,
             side + (j + 1) * segments + i1, side + j * segments + i1);
      }
    }
    for (int top = 0; top < 2; ++top) {
      const double y = top ? height : 0.0;
      const int center = static_cast<int>(mesh_->vertices.size());
      mesh_->vertices.push_back(Eigen::Vector3d(base.x(), base.y() + y, base.z()));
      const int first = static_cast<int>(mesh_->vertices.size());
      for (int j = 1; j <= cap_rings; ++j) {
        for (int i = 0; i < segments; ++i) {
          mesh_->vertices.push_back(at(radius * j / cap_rings, i * step, y));
        }
      }
      // The outer ring repeats the side's edge vertices, so the cap closes it.
      for (int i = 0; i < segments; ++i) {
        const int i1 = (i + 1) % segments;
        Tri(center, first + i1, first + i, top == 1);
        for (int j = 0; j + 1 < cap_rings; ++j) {
          const int in = first + j * segments, out = in + segments;
          Tri(in + i, in + i1, out + i1, top == 1);
          Tri(in + i, out + i1, out + i, top == 1);
        }
      }
    }
  }

 private:
  void Quad(int a, int b, int c, int d) {
    mesh_->indices.insert(mesh_->indices.end(), {a, b, c, a, c, d});
  }
  void Tri(int a, int b, int c, bool flip) {
    if (flip) {
      mesh_->indices.insert(mesh_->indices.end(), {a, c, b});
    } else {
      mesh_->indices.insert(mesh_->indices.end(), {a, b, c});
    }
  }
  OfficeMesh* mesh_;
  double cell_;
};

inline Eigen::Vector3d V(double x, double y, double z) { return Eigen::Vector3d(x, y, z); }

}  // namespace office_detail

inline OfficeEnvironment MakeOfficeEnvironment(const OfficeOptions& options = {}) {
  using office_detail::MeshBuilder;
  using office_detail::V;
  OfficeEnvironment env;
  auto mesh = [&env](const char* name, double cell) -> MeshBuilder {
    env.meshes.push_back(OfficeMesh{name, {}, {}, true});
    return MeshBuilder(&env.meshes.back(), cell);
  };
  const double fine = options.cell, coarse = options.coarse_cell, wall = options.wall_cell;

  // Table: top 1.6 x 0.7 m at 0.72..0.75 m, its front edge 0.45 m ahead;
  // four legs, a modesty panel at the back.
  env.table_top = {V(-0.80, 0.72, 0.45), V(0.80, 0.75, 1.15)};
  {
    MeshBuilder b = mesh("table", fine);
    b.Box(env.table_top.min, env.table_top.max);
    for (const double x : {-0.74, 0.69}) {
      for (const double z : {0.50, 1.05}) b.Box(V(x, 0.0, z), V(x + 0.05, 0.72, z + 0.05));
    }
    b.Box(V(-0.69, 0.30, 1.08), V(0.69, 0.72, 1.10));
  }
  // Drawer pedestal under the table's right side.
  mesh("drawer_pedestal", fine).Box(V(-0.68, 0.0, 0.56), V(-0.30, 0.65, 1.04));
  // Monitor: base plate, neck and screen.
  {
    MeshBuilder b = mesh("monitor", fine);
    b.Box(V(-0.11, 0.75, 0.88), V(0.11, 0.765, 1.02));
    b.Box(V(-0.025, 0.765, 0.97), V(0.025, 0.95, 1.00));
    b.Box(V(-0.30, 0.95, 0.95), V(0.30, 1.30, 0.985));
  }
  env.boxes.push_back({"keyboard", Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.765, 0.62)),
                       V(0.22, 0.015, 0.07)});
  mesh("mug", fine).Cylinder(V(0.45, 0.75, 0.66), 0.04, 0.10, options.cylinder_segments);
  {
    MeshBuilder b = mesh("lamp_base", fine);
    b.Cylinder(V(-0.58, 0.75, 0.95), 0.08, 0.02, options.cylinder_segments);
  }
  {
    Eigen::Isometry3d arm = Eigen::Isometry3d::Identity();
    arm.translation() = V(-0.56, 0.99, 0.93);
    arm.linear() = Eigen::AngleAxisd(std::numbers::pi / 2 - 0.2, Eigen::Vector3d::UnitX())
                       .toRotationMatrix();  // local z tilted from +y toward +z
    env.capsules.push_back({"lamp_arm", arm, 0.012, 0.22});
    env.spheres.push_back({"lamp_head", V(-0.52, 1.22, 0.83), 0.07});
  }

  // Bookshelf on the left: sides, bottom, top, four boards, back panel.
  {
    MeshBuilder b = mesh("shelf", coarse);
    const double x0 = 0.95, x1 = 1.30, z0 = -0.40, z1 = 0.50, t = 0.02;
    b.Box(V(x0, 0.0, z0), V(x1, 1.90, z0 + t));                 // right side
    b.Box(V(x0, 0.0, z1 - t), V(x1, 1.90, z1));                 // left side
    b.Box(V(x1 - t, 0.0, z0 + t), V(x1, 1.90, z1 - t));         // back
    b.Box(V(x0, 1.88, z0 + t), V(x1 - t, 1.90, z1 - t));        // top
    for (const double y : {0.0, 0.45, 0.85, 1.25, 1.65}) {
      b.Box(V(x0, y, z0 + t), V(x1 - t, y + t, z1 - t));
    }
  }
  {
    MeshBuilder b = mesh("books", coarse);
    double z = -0.37;
    for (int i = 0; i < 8; ++i) {
      const double width = 0.03 + 0.01 * (i % 3), height = 0.22 + 0.03 * (i % 4);
      b.Box(V(1.02, 0.87, z), V(1.26, 0.87 + height, z + width));
      z += width + 0.004;
    }
  }
  // Office chair to the right, slightly behind.
  {
    MeshBuilder b = mesh("chair", coarse);
    b.Box(V(-0.98, 0.44, -0.48), V(-0.52, 0.50, -0.02));   // seat
    b.Box(V(-0.98, 0.55, -0.54), V(-0.52, 1.05, -0.50));   // back
    b.Box(V(-0.77, 0.50, -0.50), V(-0.73, 0.55, -0.46));   // back support
    b.Cylinder(V(-0.75, 0.08, -0.25), 0.03, 0.36, options.cylinder_segments);
    for (int leg = 0; leg < 5; ++leg) {  // star base, as five short spokes
      const double a = 2 * std::numbers::pi * leg / 5;
      const double cx = -0.75 + 0.16 * std::cos(a), cz = -0.25 + 0.16 * std::sin(a);
      b.Box(V(cx - 0.025, 0.03, cz - 0.025), V(cx + 0.025, 0.08, cz + 0.025));
    }
  }
  mesh("wall_back", wall).Box(V(-1.80, 0.0, 1.40), V(1.60, 2.60, 1.50));
  mesh("wall_right", wall).Box(V(-1.80, 0.0, -1.50), V(-1.70, 2.60, 1.40));
  if (options.floor) mesh("floor", wall).Box(V(-1.70, -0.05, -1.50), V(1.60, 0.0, 1.40));

  env.free_space = {V(-0.60, 0.05, 0.15), V(0.60, 2.20, 0.44)};
  return env;
}

// Adds every obstacle; returns their ids (all valid when the environment is).
inline std::vector<ObstacleId> AddOfficeEnvironment(CollisionWorld& world,
                                                    const OfficeEnvironment& env) {
  std::vector<ObstacleId> ids;
  for (const OfficeMesh& m : env.meshes) {
    MeshOptions opts;
    opts.closed = m.closed;
    ids.push_back(
        world.AddMesh(m.name, Eigen::Isometry3d::Identity(), m.vertices, m.indices, opts).id);
  }
  for (const OfficeBox& b : env.boxes) ids.push_back(world.AddBox(b.name, b.pose, b.half_extents).id);
  for (const OfficeSphere& s : env.spheres) {
    ids.push_back(world.AddSphere(s.name, s.center, s.radius).id);
  }
  for (const OfficeCapsule& c : env.capsules) {
    ids.push_back(world.AddCapsule(c.name, c.pose, c.radius, c.half_length).id);
  }
  return ids;
}

// The body the office is laid out around, for tests that need a skeleton
// without the engine's Character: a T-pose in model space = body frame,
// every bone's rotation the identity, joint names as the engine's default
// character's. `radii` gives capsule radii per bone for
// FitCapsulesFromSkeleton (torso spheres whose grandparent pairs overlap at
// rest, arms clear of the torso when hanging down).
struct StandingHuman {
  std::vector<int> parents;
  std::vector<std::string> names;
  std::vector<Eigen::Isometry3d> rest_ms;
  std::vector<double> radii;
  int Find(std::string_view name) const {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
};

inline StandingHuman MakeStandingHuman() {
  StandingHuman h;
  auto add = [&h](const char* name, const char* parent, double x, double y, double z, double r) {
    h.names.emplace_back(name);
    h.parents.push_back(parent != nullptr ? h.Find(parent) : -1);
    h.rest_ms.emplace_back(Eigen::Translation3d(x, y, z));
    h.radii.push_back(r);
  };
  add("pelvis", nullptr, 0, 0.95, 0, 0.14);
  add("spine_01", "pelvis", 0, 1.05, 0, 0.13);
  add("spine_02", "spine_01", 0, 1.17, 0, 0.14);
  add("spine_03", "spine_02", 0, 1.30, 0, 0.14);
  add("neck", "spine_03", 0, 1.50, 0, 0.05);
  add("head", "neck", 0, 1.58, 0, 0.10);
  for (const double s : {1.0, -1.0}) {
    const bool left = s > 0;
    add(left ? "clavicle_l" : "clavicle_r", "spine_03", s * 0.03, 1.44, 0, 0.03);
    add(left ? "upperarm_l" : "upperarm_r", left ? "clavicle_l" : "clavicle_r", s * 0.20, 1.45, 0,
        0.045);
    add(left ? "lowerarm_l" : "lowerarm_r", left ? "upperarm_l" : "upperarm_r", s * 0.50, 1.45, 0,
        0.038);
    add(left ? "hand_l" : "hand_r", left ? "lowerarm_l" : "lowerarm_r", s * 0.76, 1.45, 0, 0.04);
  }
  for (const double s : {1.0, -1.0}) {
    const bool left = s > 0;
    add(left ? "thigh_l" : "thigh_r", "pelvis", s * 0.09, 0.92, 0, 0.07);
    add(left ? "calf_l" : "calf_r", left ? "thigh_l" : "thigh_r", s * 0.09, 0.50, 0, 0.055);
    add(left ? "foot_l" : "foot_r", left ? "calf_l" : "calf_r", s * 0.09, 0.08, 0, 0.04);
    add(left ? "ball_l" : "ball_r", left ? "foot_l" : "foot_r", s * 0.09, 0.02, 0.14, 0.03);
  }
  return h;
}

}  // namespace reach::testing
