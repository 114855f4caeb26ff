#include "reach/render/mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <utility>

#include "reach/engine/default_character.h"

namespace reach {
namespace {

// Every edge is used once in each direction: closed and consistently wound.
void ExpectClosed(const MeshData& mesh) {
  using Key = std::array<long, 3>;
  std::map<std::pair<Key, Key>, int> edges;
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      const Eigen::Vector3d pa = mesh.positions[a], pb = mesh.positions[b];
      // Weld coincident vertices (seams, poles, face corners) by position.
      auto key = [](const Eigen::Vector3d& p) {
        return Key{std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6)};
      };
      if (key(pa) == key(pb)) continue;  // degenerate edge at a pole
      ++edges[{key(pa), key(pb)}];
    }
  }
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << "edge used " << count << " times";
    const auto reverse = edges.find({edge.second, edge.first});
    EXPECT_TRUE(reverse != edges.end() && reverse->second == 1) << "open edge";
  }
}

// Triangles face away from `inside`, and normals point outward.
void ExpectOutward(const MeshData& mesh, const Eigen::Vector3d& inside) {
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3d& a = mesh.positions[mesh.indices[t]];
    const Eigen::Vector3d& b = mesh.positions[mesh.indices[t + 1]];
    const Eigen::Vector3d& c = mesh.positions[mesh.indices[t + 2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    EXPECT_GT(n.dot((a + b + c) / 3 - inside), 0) << "triangle " << t / 3;
  }
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_NEAR(mesh.normals[i].norm(), 1, 1e-9);
    EXPECT_GE(mesh.normals[i].dot(mesh.positions[i] - inside), -1e-9) << "vertex " << i;
  }
}

TEST(MeshGenerators, MakeClosedOutwardMeshes) {
  const MeshData box = MakeBoxMesh(Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(Validate(box), "");
  EXPECT_EQ(box.triangle_count(), 12);
  ExpectClosed(box);
  ExpectOutward(box, Eigen::Vector3d::Zero());
  const MeshData sphere = MakeSphereMesh(0.5, 16, 8);
  EXPECT_EQ(Validate(sphere), "");
  ExpectClosed(sphere);
  ExpectOutward(sphere, Eigen::Vector3d::Zero());
  for (const MeshData& mesh : {MakeCylinderMesh(0.2, 1.0, 12), MakeConeMesh(0.3, 1.0, 12)}) {
    EXPECT_EQ(Validate(mesh), "");
    ExpectClosed(mesh);
    ExpectOutward(mesh, Eigen::Vector3d(0, 0, 0.3));
  }
  const Eigen::Vector3d a(0.1, 0.2, 0.3), b(0.5, -0.2, 0.4);
  const MeshData capsule = MakeCapsuleMesh(a, b, 0.1, 12, 4);
  EXPECT_EQ(Validate(capsule), "");
  ExpectClosed(capsule);
  ExpectOutward(capsule, (a + b) / 2);
  for (const Eigen::Vector3d& p : capsule.positions) {
    // On the capsule's surface: at `radius` from the segment.
    const Eigen::Vector3d d = b - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    EXPECT_NEAR((p - (a + t * d)).norm(), 0.1, 1e-9);
  }
}

TEST(MeshValidate, SaysWhatIsWrong) {
  MeshData mesh = MakeBoxMesh(Eigen::Vector3d::Ones());
  mesh.indices.push_back(0);
  EXPECT_EQ(Validate(mesh), "index count is not a multiple of three");
  mesh = MakeBoxMesh(Eigen::Vector3d::Ones());
  mesh.positions[3].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Validate(mesh), "non-finite position");
  mesh = MakeBoxMesh(Eigen::Vector3d::Ones());
  mesh.colors.resize(2);
  EXPECT_EQ(Validate(mesh), "colors and positions differ in count");
  EXPECT_EQ(Validate(MeshData{}), "mesh has no triangles");

  SkinnedMeshData skin;
  skin.mesh = MakeBoxMesh(Eigen::Vector3d::Ones());
  skin.bind_model.resize(2);
  skin.influences.resize(skin.mesh.positions.size());
  EXPECT_EQ(Validate(skin), "vertex 0 has no weight");
  for (VertexInfluences& v : skin.influences) {
    v.bones[0] = 1;
    v.weights[0] = 1;
  }
  EXPECT_EQ(Validate(skin), "");
  skin.influences[5].bones[1] = 7;
  skin.influences[5].weights[1] = 0.5;
  EXPECT_EQ(Validate(skin), "vertex 5: bone 7 outside the 2 bind transforms");
}

TEST(AppendMesh, MovesPartsAndKeepsAttributesParallel) {
  MeshData into;
  AppendMesh(MakeBoxMesh(Eigen::Vector3d::Ones()), Eigen::Isometry3d(Eigen::Translation3d(5, 0, 0)), &into);
  EXPECT_TRUE(into.colors.empty());
  AppendMesh(MakeSphereMesh(1, 8, 4), Eigen::Isometry3d::Identity(), &into, Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(Validate(into), "");
  EXPECT_EQ(into.colors.size(), into.positions.size());
  EXPECT_EQ(into.colors.front(), Eigen::Vector3f::Ones());
  EXPECT_EQ(into.colors.back(), Eigen::Vector3f(1, 0, 0));
  EXPECT_NEAR(into.positions.front().x(), 5 + MakeBoxMesh(Eigen::Vector3d::Ones()).positions.front().x(), 1e-12);
}

TEST(MakeBodyPartSkin, DressesTheDefaultCharacter) {
  const std::shared_ptr<const Skeleton> skeleton = MakeDefaultSkeleton();
  const std::vector<BodyPartDesc> parts = DefaultBodyParts(*skeleton);
  const SkinnedMeshData skin = MakeBodyPartSkin(*skeleton, parts);
  EXPECT_EQ(Validate(skin), "");
  EXPECT_EQ(skin.bind_model.size(), static_cast<size_t>(skeleton->joint_count()));
  EXPECT_GT(skin.mesh.triangle_count(), 2000);
  // Every vertex is rigidly bound to its part's bone, near that bone.
  for (size_t v = 0; v < skin.influences.size(); ++v) {
    const int bone = skin.influences[v].bones[0];
    ASSERT_GE(bone, 0);
    EXPECT_EQ(skin.influences[v].weights[0], 1);
    EXPECT_LT((skin.mesh.positions[v] - skeleton->rest_model(bone).translation).norm(), 0.8) << v;
  }
  // Left and right sides are told apart by colour.
  EXPECT_NE(BodyPartColor("upperarm_r"), BodyPartColor("upperarm_l"));
  EXPECT_EQ(BodyPartColor("spine_01"), BodyPartColor("head"));
}


// Closed parts of an unwelded, randomly wound and shuffled soup (a box, a
// sphere, two boxes touching along an edge) come first, wound outward; an
// open quad and a box with a hole stay behind as they were.
TEST(OrientClosedParts, WindsClosedPartsOutwardAndKeepsOpenOnesAsTheyWere) {
  const uint64_t seed = 20261213;
  std::mt19937_64 rng(seed);
  struct Tri {
    std::array<Eigen::Vector3d, 3> p;
    Eigen::Vector3d centre;  // of its part
    bool closed;
  };
  std::vector<Tri> soup;
  auto add = [&](const MeshData& m, const Eigen::Vector3d& offset, bool closed, size_t skip) {
    for (size_t t = 0; t < m.indices.size() / 3; ++t) {
      if (t == skip) continue;
      Tri tri;
      for (int k = 0; k < 3; ++k) tri.p[k] = m.positions[m.indices[3 * t + k]] + offset;
      if (tri.p[0] == tri.p[1] || tri.p[1] == tri.p[2] || tri.p[2] == tri.p[0]) continue;  // a pole's
      tri.centre = offset;
      tri.closed = closed;
      soup.push_back(tri);
    }
  };
  const size_t none = std::numeric_limits<size_t>::max();
  add(MakeBoxMesh(Eigen::Vector3d(0.5, 0.5, 0.5)), Eigen::Vector3d(0.5, 0.5, 0.5), true, none);
  add(MakeBoxMesh(Eigen::Vector3d(0.5, 0.5, 0.5)), Eigen::Vector3d(1.5, 1.5, 0.5), true, none);
  add(MakeSphereMesh(0.7, 12, 6), Eigen::Vector3d(-3, 0, 1), true, none);
  add(MakeBoxMesh(Eigen::Vector3d(0.3, 0.2, 0.1)), Eigen::Vector3d(4, 0, 0), false, 5);
  MeshData quad;
  quad.positions = {{0, 0, 5}, {1, 0, 5}, {1, 1, 5}, {0, 1, 5}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  add(quad, Eigen::Vector3d::Zero(), false, none);
  std::shuffle(soup.begin(), soup.end(), rng);
  std::bernoulli_distribution coin(0.5);
  for (Tri& t : soup) {
    if (coin(rng)) std::swap(t.p[1], t.p[2]);
  }
  std::vector<Eigen::Vector3d> positions;
  std::vector<int> indices;
  for (const Tri& t : soup) {
    for (int k = 0; k < 3; ++k) {
      indices.push_back(static_cast<int>(positions.size()));
      positions.push_back(t.p[k]);
    }
  }
  std::vector<int> oriented = indices;
  const int closed = OrientClosedParts(positions, &oriented);
  int expected = 0;
  for (const Tri& t : soup) expected += t.closed ? 1 : 0;
  EXPECT_EQ(closed, expected) << "seed " << seed;
  ASSERT_EQ(oriented.size(), indices.size());
  std::set<std::array<int, 3>> seen;
  for (size_t t = 0; t < oriented.size() / 3; ++t) {
    SCOPED_TRACE(testing::Message() << "seed " << seed << ", triangle " << t);
    const int* o = &oriented[3 * t];
    std::array<int, 3> key = {o[0], o[1], o[2]};
    std::sort(key.begin(), key.end());
    EXPECT_TRUE(seen.insert(key).second);
    // Each triangle's vertices are its own: 3i, 3i + 1, 3i + 2 of soup[i].
    ASSERT_EQ(key[0] % 3, 0);
    ASSERT_EQ(key[1], key[0] + 1);
    ASSERT_EQ(key[2], key[0] + 2);
    const Tri& source = soup[static_cast<size_t>(key[0] / 3)];
    EXPECT_EQ(source.closed, static_cast<int>(t) < closed);
    const Eigen::Vector3d &a = positions[o[0]], &b = positions[o[1]], &c = positions[o[2]];
    if (source.closed) {
      EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3 - source.centre), 0);
    } else {
      // Unchanged winding: a rotation of the input's order.
      const int* in = &indices[static_cast<size_t>(key[0])];
      const bool rotated = (o[0] == in[0] && o[1] == in[1]) || (o[0] == in[1] && o[1] == in[2]) ||
                           (o[0] == in[2] && o[1] == in[0]);
      EXPECT_TRUE(rotated);
    }
  }
}

}  // namespace
}  // namespace reach
