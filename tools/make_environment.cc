// Writes resources/meshes/environment.obj: a room with a table, a chair and
// shelves, every box's faces cut into small cells so that the whole scene has
// about the paper's 12,000 triangles (its collision benchmark: "12K
// triangles"). Deterministic: the same output on every run.
//
//   make_environment [out.obj]     (stdout when no file is given)
//
// World frame of the scenes: y up, metres; the character stands at the
// origin facing +z, its right hand on the -x side.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

struct V3 {
  double x, y, z;
};

struct Mesh {
  std::vector<V3> vertices;
  std::vector<int> indices;  // 0-based, three per triangle
  std::vector<std::pair<std::string, int>> groups;  // name, first triangle
};

int Cells(double length, double cell) {
  return std::max(1, static_cast<int>(std::lround(length / cell)));
}

// One face of a box: origin o, edges u and v, cut into nu x nv cells, wound
// so that (u x v) points out.
void Face(Mesh* m, V3 o, V3 u, V3 v, int nu, int nv) {
  const int base = static_cast<int>(m->vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double a = static_cast<double>(i) / nu, b = static_cast<double>(j) / nv;
      m->vertices.push_back({o.x + a * u.x + b * v.x, o.y + a * u.y + b * v.y, o.z + a * u.z + b * v.z});
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int p = base + j * (nu + 1) + i;
      const int q = p + 1, r = p + nu + 1, s = r + 1;
      m->indices.insert(m->indices.end(), {p, q, s, p, s, r});
    }
}

// An axis-aligned box from lo to hi, every face cut into cells of about
// `cell` metres (shared edges get the same cuts, so the box stays closed).
void Box(Mesh* m, const std::string& name, V3 lo, V3 hi, double cell) {
  m->groups.emplace_back(name, static_cast<int>(m->indices.size() / 3));
  const double dx = hi.x - lo.x, dy = hi.y - lo.y, dz = hi.z - lo.z;
  const int nx = Cells(dx, cell), ny = Cells(dy, cell), nz = Cells(dz, cell);
  Face(m, {lo.x, lo.y, lo.z}, {0, dy, 0}, {dx, 0, 0}, ny, nx);  // z = lo (normal -z)
  Face(m, {lo.x, lo.y, hi.z}, {dx, 0, 0}, {0, dy, 0}, nx, ny);  // z = hi (+z)
  Face(m, {lo.x, lo.y, lo.z}, {0, 0, dz}, {0, dy, 0}, nz, ny);  // x = lo (-x)
  Face(m, {hi.x, lo.y, lo.z}, {0, dy, 0}, {0, 0, dz}, ny, nz);  // x = hi (+x)
  Face(m, {lo.x, lo.y, lo.z}, {dx, 0, 0}, {0, 0, dz}, nx, nz);  // y = lo (-y)
  Face(m, {lo.x, hi.y, lo.z}, {0, 0, dz}, {dx, 0, 0}, nz, nx);  // y = hi (+y)
}

Mesh MakeEnvironment() {
  Mesh m;
  const double wall = 0.25, furniture = 0.055;
  // The room: 5 m x 5.5 m, 2.6 m high, walls 10 cm thick (no floor: the feet
  // stand on y = 0 and a floor would always touch them).
  Box(&m, "wall_back", {-2.5, 0, -2.1}, {2.5, 2.6, -2.0}, wall);
  Box(&m, "wall_front", {-2.5, 0, 3.4}, {2.5, 2.6, 3.5}, wall);
  Box(&m, "wall_right", {-2.6, 0, -2.1}, {-2.5, 2.6, 3.5}, wall);
  Box(&m, "wall_left", {2.5, 0, -2.1}, {2.6, 2.6, 3.5}, wall);
  // The table in front: top 1.2 x 0.7 m at 0.75 m, front edge 0.35 m ahead.
  Box(&m, "table_top", {-0.6, 0.72, 0.35}, {0.6, 0.75, 1.05}, furniture);
  for (const double x : {-0.55, 0.51})
    for (const double z : {0.40, 0.96}) Box(&m, "table_leg", {x, 0, z}, {x + 0.04, 0.72, z + 0.04}, furniture);
  // Shelves on the right: 0.3 m deep, 1.0 m wide, 1.9 m high, five boards;
  // their front at x = -0.62, reachable with the right hand.
  const double sx0 = -0.92, sx1 = -0.62, sz0 = -0.45, sz1 = 0.55;
  Box(&m, "shelf_side", {sx0, 0, sz0}, {sx1, 1.9, sz0 + 0.02}, furniture);
  Box(&m, "shelf_side", {sx0, 0, sz1 - 0.02}, {sx1, 1.9, sz1}, furniture);
  Box(&m, "shelf_back", {sx0, 0, sz0 + 0.02}, {sx0 + 0.01, 1.9, sz1 - 0.02}, furniture);
  for (const double y : {0.05, 0.45, 0.85, 1.25, 1.65, 1.88})
    Box(&m, "shelf_board", {sx0 + 0.01, y, sz0 + 0.02}, {sx1, y + 0.02, sz1 - 0.02}, furniture);
  // A chair pushed under the far side of the table, and a box on the table.
  Box(&m, "chair_seat", {0.05, 0.44, 1.10}, {0.50, 0.47, 1.55}, furniture);
  Box(&m, "chair_back", {0.05, 0.47, 1.52}, {0.50, 0.95, 1.55}, furniture);
  for (const double x : {0.05, 0.47})
    for (const double z : {1.10, 1.52}) Box(&m, "chair_leg", {x, 0, z}, {x + 0.03, 0.44, z + 0.03}, furniture);
  Box(&m, "box_on_table", {0.10, 0.75, 0.55}, {0.35, 0.90, 0.75}, furniture);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  const Mesh m = MakeEnvironment();
  FILE* out = argc > 1 ? std::fopen(argv[1], "w") : stdout;
  if (out == nullptr) {
    std::fprintf(stderr, "make_environment: cannot write %s\n", argv[1]);
    return 1;
  }
  std::fprintf(out, "# ReachIK environment: room, table, chair, shelves (tools/make_environment.cc)\n");
  std::fprintf(out, "# %zu vertices, %zu triangles; metres, y up; boxes are closed\n", m.vertices.size(),
               m.indices.size() / 3);
  for (const V3& v : m.vertices) std::fprintf(out, "v %.4f %.4f %.4f\n", v.x, v.y, v.z);
  size_t group = 0;
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    if (group < m.groups.size() && m.groups[group].second == static_cast<int>(t))
      std::fprintf(out, "g %s\n", m.groups[group++].first.c_str());
    std::fprintf(out, "f %d %d %d\n", m.indices[3 * t] + 1, m.indices[3 * t + 1] + 1, m.indices[3 * t + 2] + 1);
  }
  if (out != stdout && std::fclose(out) != 0) return 1;
  return 0;
}
