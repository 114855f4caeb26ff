// glTF 2.0 export of a motion and the meshes skinned to it, written here
// (JSON and one binary buffer) so that the file holds exactly what it uses:
// the skeleton as nodes, one skin per set of meshes that agree on their
// bind pose, base-colour materials, and one animation whose channels share
// one time accessor. No extensions.
#include "reach/scene/export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "json_writer.h"

namespace reach {
namespace {

namespace fs = std::filesystem;

// glTF enums.
constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

enum class Container : uint8_t { kGlb, kGltf };

Container GltfContainer(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".glb") return Container::kGlb;
  if (ext == ".gltf") return Container::kGltf;
  throw std::invalid_argument("glTF export: '" + path + "' needs the extension .glb or .gltf");
}

// q's unit rotation, scaled by its largest component first: a finite q
// whose norm overflows still has one.
Eigen::Quaterniond Unit(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(q.coeffs() / q.coeffs().cwiseAbs().maxCoeff()).normalized();
}

// Finite as the float the file stores, with a rotation that normalizes.
bool Finite(const Transform& t) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return t.translation.allFinite() && t.translation.cwiseAbs().maxCoeff() <= kMax &&
         t.rotation.coeffs().allFinite() && t.rotation.norm() > 1e-9;
}

void CheckMotion(const Motion& motion) {
  if (!motion.skeleton) throw std::invalid_argument("glTF export: no skeleton");
  if (motion.frames.empty()) throw std::invalid_argument("glTF export: no frames");
  if (!(motion.frame_time >= kMinFrameTime && motion.frame_time <= kMaxFrameTime))
    throw std::invalid_argument("glTF export: the frame time must be in [1e-06, 1e+06] s");
  const Skeleton& s = *motion.skeleton;
  // The nodes hold the rest pose: finite as floats too.
  for (int j = 0; j < s.joint_count(); ++j)
    if (!Finite(s.rest_local(j)))
      throw std::invalid_argument("glTF export: joint '" + s.name(j) +
                                  "' has a rest transform that is not finite as a float");
  int roots = 0;
  for (int j = 0; j < s.joint_count(); ++j) roots += s.parent(j) < 0 ? 1 : 0;
  if (roots != 1) throw std::invalid_argument("glTF export: the skeleton needs exactly one root");
  for (const std::vector<Transform>& f : motion.frames) {
    if (static_cast<int>(f.size()) != s.joint_count())
      throw std::invalid_argument("glTF export: a frame does not have the skeleton's joint count");
    for (const Transform& t : f)
      if (!Finite(t))
        throw std::invalid_argument("glTF export: a frame has a non-finite (as a float) or zero transform");
  }
  // Key times as floats must increase strictly.
  for (size_t k = 1; k < motion.frames.size(); ++k)
    if (!(static_cast<float>(motion.frame_time * static_cast<double>(k)) >
          static_cast<float>(motion.frame_time * static_cast<double>(k - 1))))
      throw std::invalid_argument("glTF export: the frame times are not distinct as floats");
}

bool FiniteFloat(const Eigen::Vector3d& v) {
  return v.allFinite() && v.cwiseAbs().maxCoeff() <= std::numeric_limits<float>::max();
}

void CheckMesh(const SkinnedMesh& m, int joints) {
  const std::string what = "glTF export: mesh '" + m.name + "': ";
  const size_t n = m.vertices.size();
  if (n == 0 || m.indices.empty() || m.indices.size() % 3 != 0)
    throw std::invalid_argument(what + "needs vertices and whole triangles");
  if (m.normals.size() != n || m.influences.size() != n || (!m.uvs.empty() && m.uvs.size() != n))
    throw std::invalid_argument(what + "normals, influences and uvs need one per vertex");
  if (static_cast<int>(m.bind_model.size()) != joints)
    throw std::invalid_argument(what + "needs a bind transform per skeleton joint");
  for (const int i : m.indices)
    if (i < 0 || static_cast<size_t>(i) >= n) throw std::invalid_argument(what + "an index is out of range");
  for (size_t v = 0; v < n; ++v) {
    if (!FiniteFloat(m.vertices[v]) || !m.normals[v].allFinite() || (!m.uvs.empty() && !m.uvs[v].allFinite()))
      throw std::invalid_argument(what + "a vertex is not finite");
    double total = 0;
    for (int k = 0; k < 4; ++k) {
      const int bone = m.influences[v].bones[k];
      const double w = m.influences[v].weights[k];
      if (bone >= joints || !std::isfinite(w) || w < 0)
        throw std::invalid_argument(what + "an influence names no joint or has a bad weight");
      if (bone >= 0) total += w;
    }
    if (!(total > 0)) throw std::invalid_argument(what + "a vertex has no weight");
  }
  for (const Transform& t : m.bind_model)
    if (!Finite(t)) throw std::invalid_argument(what + "a bind transform is not finite");
  if (m.material && !m.material->base_color.allFinite())
    throw std::invalid_argument(what + "the base colour is not finite");
}

void CheckProp(const GltfProp& p, size_t frames) {
  const std::string what = "glTF export: prop '" + p.name + "': ";
  if (!p.poses.empty() && p.poses.size() != frames)
    throw std::invalid_argument(what + "has " + std::to_string(p.poses.size()) + " poses for " +
                                std::to_string(frames) + " frames");
  for (const Eigen::Isometry3d& pose : p.poses)
    if (!FiniteFloat(Eigen::Vector3d(pose.translation())) || !pose.linear().allFinite())
      throw std::invalid_argument(what + "a pose is not finite");
  if (p.vertices.empty() || p.indices.empty() || p.indices.size() % 3 != 0)
    throw std::invalid_argument(what + "needs vertices and whole triangles");
  if (!p.normals.empty() && p.normals.size() != p.vertices.size())
    throw std::invalid_argument(what + "needs one normal per vertex, or none");
  for (const int i : p.indices)
    if (i < 0 || static_cast<size_t>(i) >= p.vertices.size()) throw std::invalid_argument(what + "an index is out of range");
  for (const Eigen::Vector3d& v : p.vertices)
    if (!FiniteFloat(v)) throw std::invalid_argument(what + "a vertex is not finite");
  for (const Eigen::Vector3d& n : p.normals)
    if (!n.allFinite()) throw std::invalid_argument(what + "a normal is not finite");
  if (!p.base_color.allFinite()) throw std::invalid_argument(what + "the base colour is not finite");
}

// The joints a mesh's vertices use.
std::vector<bool> UsedJoints(const SkinnedMesh& m, int joints) {
  std::vector<bool> used(static_cast<size_t>(joints), false);
  for (const VertexInfluences& in : m.influences)
    for (int k = 0; k < 4; ++k)
      if (in.bones[k] >= 0 && in.weights[k] > 0) used[static_cast<size_t>(in.bones[k])] = true;
  return used;
}

bool SameTransform(const Transform& a, const Transform& b) {
  return (a.translation - b.translation).norm() <= 1e-9 && a.rotation.angularDistance(b.rotation) <= 1e-9;
}

// Meshes grouped into skins: a skin's meshes agree on the bind transform of
// every joint two of them use. Joints no mesh of a skin uses are bound at
// the rest pose.
struct Skin {
  std::vector<Transform> bind;  // per joint, model space
  std::vector<bool> used;
  std::vector<size_t> meshes;
};

std::vector<Skin> GroupSkins(const Skeleton& s, std::span<const SkinnedMesh> meshes) {
  const int n = s.joint_count();
  std::vector<Skin> skins;
  for (size_t m = 0; m < meshes.size(); ++m) {
    const std::vector<bool> used = UsedJoints(meshes[m], n);
    Skin* home = nullptr;
    for (Skin& skin : skins) {
      bool agree = true;
      for (int j = 0; j < n && agree; ++j) {
        const size_t u = static_cast<size_t>(j);
        agree = !(used[u] && skin.used[u]) || SameTransform(skin.bind[u], meshes[m].bind_model[u]);
      }
      if (agree) {
        home = &skin;
        break;
      }
    }
    if (home == nullptr) {
      skins.push_back({std::vector<Transform>(s.rest_model().begin(), s.rest_model().end()),
                       std::vector<bool>(static_cast<size_t>(n), false), {}});
      home = &skins.back();
    }
    for (int j = 0; j < n; ++j) {
      const size_t u = static_cast<size_t>(j);
      if (used[u] && !home->used[u]) {
        home->used[u] = true;
        home->bind[u] = meshes[m].bind_model[u];
      }
    }
    home->meshes.push_back(m);
  }
  // No mesh: one skin all the same, so that importers build an armature.
  if (skins.empty())
    skins.push_back({std::vector<Transform>(s.rest_model().begin(), s.rest_model().end()),
                     std::vector<bool>(static_cast<size_t>(n), false), {}});
  return skins;
}

// The binary buffer and the JSON records that index it.
struct Document {
  struct View {
    size_t offset = 0, length = 0;
    int target = 0;  // 0: none
  };
  struct Accessor {
    int view = 0, component = kFloat;
    size_t count = 0;
    const char* type = "SCALAR";
    std::vector<double> min, max;  // empty: not written
  };
  std::string bin;
  std::vector<View> views;
  std::vector<Accessor> accessors;

  int AddView(const void* data, size_t bytes, int target) {
    while (bin.size() % 4 != 0) bin += '\0';
    views.push_back({bin.size(), bytes, target});
    bin.append(static_cast<const char*>(data), bytes);
    while (bin.size() % 4 != 0) bin += '\0';
    return static_cast<int>(views.size()) - 1;
  }

  // Floats `components` per element; with bounds: min and max per component.
  int AddFloats(const std::vector<float>& values, int components, const char* type, int target,
                bool bounds) {
    Accessor a;
    a.view = AddView(values.data(), values.size() * sizeof(float), target);
    a.count = values.size() / static_cast<size_t>(components);
    a.type = type;
    if (bounds) {
      a.min.assign(static_cast<size_t>(components), std::numeric_limits<double>::infinity());
      a.max.assign(static_cast<size_t>(components), -std::numeric_limits<double>::infinity());
      for (size_t i = 0; i < values.size(); ++i) {
        const size_t c = i % static_cast<size_t>(components);
        a.min[c] = std::min(a.min[c], static_cast<double>(values[i]));
        a.max[c] = std::max(a.max[c], static_cast<double>(values[i]));
      }
    }
    accessors.push_back(std::move(a));
    return static_cast<int>(accessors.size()) - 1;
  }

  int AddInts(const void* data, size_t bytes, int component, size_t count, const char* type, int target) {
    Accessor a;
    a.view = AddView(data, bytes, target);
    a.component = component;
    a.count = count;
    a.type = type;
    accessors.push_back(std::move(a));
    return static_cast<int>(accessors.size()) - 1;
  }
};

void PushVector(const Eigen::Vector3d& v, std::vector<float>* out) {
  for (int k = 0; k < 3; ++k) out->push_back(static_cast<float>(v[k]));
}

// q normalized as floats, on the side of `previous` (linear keys then turn
// the short way).
Eigen::Vector4f FloatQuaternion(const Eigen::Quaterniond& q, const Eigen::Vector4f* previous) {
  Eigen::Vector4f x = Unit(q).coeffs().cast<float>();  // x y z w, glTF's order
  x /= x.norm();
  if (previous != nullptr && x.dot(*previous) < 0) x = -x;
  return x;
}

// A material's base colour as the file stores it; meshes without one get a
// neutral skin tone (what `reach run` draws them with).
struct MaterialRecord {
  std::string name;
  Eigen::Vector4d color;
  int texture = -1;  // index into Document's textures
};

std::string MimeType(const std::string& bytes) {
  if (bytes.size() > 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return "image/png";
  if (bytes.size() > 3 && std::memcmp(bytes.data(), "\xff\xd8\xff", 3) == 0) return "image/jpeg";
  return {};
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct ImageRecord {
  int view = 0;
  std::string mime;
};

// Everything the JSON lists besides the buffer's views and accessors.
struct Content {
  std::vector<Skin> skins;
  std::vector<int> skin_ibm;  // accessor per skin
  // One mesh of one primitive, and its node. -1: no such accessor.
  struct Primitive {
    std::string name;
    int skin = -1;  // -1: a prop
    const std::vector<Eigen::Isometry3d>* poses = nullptr;  // a moving prop's, by frame
    int position = 0, normal = -1, uv = -1, joints = -1, weights = -1, indices = 0, material = 0;
  };
  std::vector<Primitive> primitives;
  std::vector<MaterialRecord> materials;
  std::vector<ImageRecord> images;
  struct Channel {
    int node = 0;  // a joint's, or a moving prop's
    bool rotation = false;
    int output = 0;
  };
  int times = 0;
  std::vector<Channel> channels;
};

int AddMaterial(MaterialRecord r, Content* content) {
  for (size_t i = 0; i < content->materials.size(); ++i) {
    const MaterialRecord& o = content->materials[i];
    if (o.name == r.name && o.color == r.color && o.texture < 0 && r.texture < 0) return static_cast<int>(i);
  }
  content->materials.push_back(r);
  return static_cast<int>(content->materials.size()) - 1;
}

int AddMaterial(const SkinnedMesh& m, Document* doc, Content* content) {
  MaterialRecord r;
  r.name = m.material ? m.material->name : "skin";
  // The linear value of the sRGB skin colour reach run draws imported meshes with (d8c8b4).
  r.color = m.material ? m.material->base_color : Eigen::Vector4d(0.69, 0.58, 0.46, 1.0);
  if (m.material && !m.material->texture.empty() && !m.uvs.empty()) {
    const std::string bytes = ReadBytes(m.material->texture);
    const std::string mime = MimeType(bytes);
    if (!mime.empty()) {
      content->images.push_back({doc->AddView(bytes.data(), bytes.size(), 0), mime});
      r.texture = static_cast<int>(content->images.size()) - 1;
    }
  }
  return AddMaterial(std::move(r), content);
}

void AddProp(const GltfProp& prop, Document* doc, Content* content) {
  Content::Primitive p;
  p.name = prop.name;
  std::vector<float> positions, normals;
  for (const Eigen::Vector3d& v : prop.vertices) PushVector(v, &positions);
  for (const Eigen::Vector3d& n : prop.normals) {
    Eigen::Vector3f nf = (n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitY()).cast<float>();
    nf /= nf.norm();
    normals.insert(normals.end(), {nf.x(), nf.y(), nf.z()});
  }
  p.position = doc->AddFloats(positions, 3, "VEC3", kArrayBuffer, true);
  if (!normals.empty()) p.normal = doc->AddFloats(normals, 3, "VEC3", kArrayBuffer, false);
  std::vector<uint32_t> indices(prop.indices.begin(), prop.indices.end());
  p.indices = doc->AddInts(indices.data(), indices.size() * sizeof(uint32_t), kUnsignedInt, indices.size(), "SCALAR",
                           kElementArrayBuffer);
  p.material = AddMaterial({prop.name, prop.base_color, -1}, content);
  if (!prop.poses.empty()) p.poses = &prop.poses;
  content->primitives.push_back(std::move(p));
}

// The node of a mesh: after the joints', one per primitive.
int MeshNode(const Skeleton& s, size_t primitive) { return s.joint_count() + static_cast<int>(primitive); }

// A translation and a rotation channel for each moving prop's node.
void AddPropAnimation(const Motion& motion, Document* doc, Content* content) {
  for (size_t i = 0; i < content->primitives.size(); ++i) {
    const std::vector<Eigen::Isometry3d>* poses = content->primitives[i].poses;
    if (poses == nullptr) continue;
    std::vector<float> moves, turns;
    Eigen::Vector4f previous;
    for (size_t k = 0; k < poses->size(); ++k) {
      PushVector((*poses)[k].translation(), &moves);
      previous = FloatQuaternion(Eigen::Quaterniond((*poses)[k].linear()), k == 0 ? nullptr : &previous);
      turns.insert(turns.end(), previous.data(), previous.data() + 4);
    }
    const int node = MeshNode(*motion.skeleton, i);
    content->channels.push_back({node, false, doc->AddFloats(moves, 3, "VEC3", 0, false)});
    content->channels.push_back({node, true, doc->AddFloats(turns, 4, "VEC4", 0, false)});
  }
}

void AddMesh(const SkinnedMesh& m, int skin, Document* doc, Content* content) {
  Content::Primitive p;
  p.name = m.name.empty() ? "mesh_" + std::to_string(content->primitives.size()) : m.name;
  p.skin = skin;
  std::vector<float> positions, normals, uvs, weights;
  std::vector<uint16_t> joints;
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    PushVector(m.vertices[v], &positions);
    const Eigen::Vector3d n = m.normals[v].norm() > 0 ? m.normals[v].normalized() : Eigen::Vector3d::UnitY();
    Eigen::Vector3f nf = n.cast<float>();
    nf /= nf.norm();
    normals.insert(normals.end(), {nf.x(), nf.y(), nf.z()});
    if (!m.uvs.empty()) {
      // glTF's v runs down from the image's top-left corner.
      uvs.push_back(static_cast<float>(m.uvs[v].x()));
      uvs.push_back(static_cast<float>(1.0 - m.uvs[v].y()));
    }
    // Used slots first; unused ones are joint 0 with weight 0. The float
    // weights are made to sum to 1 as floats.
    const VertexInfluences& in = m.influences[v];
    double total = 0;
    for (int k = 0; k < 4; ++k)
      if (in.bones[k] >= 0 && in.weights[k] > 0) total += in.weights[k];
    float w[4] = {0, 0, 0, 0};
    uint16_t j[4] = {0, 0, 0, 0};
    int used = 0, largest = 0;
    for (int k = 0; k < 4; ++k) {
      if (in.bones[k] < 0 || !(in.weights[k] > 0)) continue;
      j[used] = static_cast<uint16_t>(in.bones[k]);
      w[used] = static_cast<float>(in.weights[k] / total);
      if (w[used] > w[largest]) largest = used;
      ++used;
    }
    const double sum = static_cast<double>(w[0]) + w[1] + w[2] + w[3];
    w[largest] = static_cast<float>(w[largest] + (1.0 - sum));
    weights.insert(weights.end(), std::begin(w), std::end(w));
    joints.insert(joints.end(), std::begin(j), std::end(j));
  }
  const size_t n = m.vertices.size();
  p.position = doc->AddFloats(positions, 3, "VEC3", kArrayBuffer, true);
  p.normal = doc->AddFloats(normals, 3, "VEC3", kArrayBuffer, false);
  if (!uvs.empty()) p.uv = doc->AddFloats(uvs, 2, "VEC2", kArrayBuffer, false);
  p.joints = doc->AddInts(joints.data(), joints.size() * sizeof(uint16_t), kUnsignedShort, n, "VEC4", kArrayBuffer);
  p.weights = doc->AddFloats(weights, 4, "VEC4", kArrayBuffer, false);
  std::vector<uint32_t> indices(m.indices.begin(), m.indices.end());
  p.indices = doc->AddInts(indices.data(), indices.size() * sizeof(uint32_t), kUnsignedInt, indices.size(), "SCALAR",
                           kElementArrayBuffer);
  p.material = AddMaterial(m, doc, content);
  content->primitives.push_back(p);
}

int AddInverseBinds(const Skin& skin, Document* doc) {
  std::vector<float> values;
  for (const Transform& bind : skin.bind) {
    const Eigen::Matrix4d m = bind.Inverse().ToIsometry().matrix();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) values.push_back(r == 3 ? (c == 3 ? 1.0f : 0.0f) : static_cast<float>(m(r, c)));
  }
  return doc->AddFloats(values, 16, "MAT4", 0, false);
}

// One time accessor; a translation channel for each joint whose translation
// leaves its rest value, a rotation channel for each whose rotation does
// (the root always has both).
void AddAnimation(const Motion& motion, Document* doc, Content* content) {
  const Skeleton& s = *motion.skeleton;
  std::vector<float> times;
  for (size_t k = 0; k < motion.frames.size(); ++k)
    times.push_back(static_cast<float>(motion.frame_time * static_cast<double>(k)));
  content->times = doc->AddFloats(times, 1, "SCALAR", 0, true);
  for (int j = 0; j < s.joint_count(); ++j) {
    const size_t u = static_cast<size_t>(j);
    const Transform& rest = s.rest_local(j);
    bool moves = s.parent(j) < 0, turns = s.parent(j) < 0;
    for (const std::vector<Transform>& f : motion.frames) {
      moves = moves || (f[u].translation - rest.translation).norm() > 1e-12;
      turns = turns || f[u].rotation.angularDistance(rest.rotation) > 1e-12;
    }
    if (moves) {
      std::vector<float> values;
      for (const std::vector<Transform>& f : motion.frames) PushVector(f[u].translation, &values);
      content->channels.push_back({j, false, doc->AddFloats(values, 3, "VEC3", 0, false)});
    }
    if (turns) {
      std::vector<float> values;
      Eigen::Vector4f previous;
      for (size_t k = 0; k < motion.frames.size(); ++k) {
        previous = FloatQuaternion(motion.frames[k][u].rotation, k == 0 ? nullptr : &previous);
        values.insert(values.end(), previous.data(), previous.data() + 4);
      }
      content->channels.push_back({j, true, doc->AddFloats(values, 4, "VEC4", 0, false)});
    }
  }
}

void WriteNodes(const Motion& motion, const Content& content, json::Writer* w) {
  const Skeleton& s = *motion.skeleton;
  w->Key("nodes");
  w->BeginArray();
  for (int j = 0; j < s.joint_count(); ++j) {
    w->BeginObject();
    w->Field("name", s.name(j));
    const Transform& rest = s.rest_local(j);
    w->Key("translation");
    w->BeginArray();
    for (int k = 0; k < 3; ++k) w->Number(rest.translation[k]);
    w->EndArray();
    const Eigen::Quaterniond q = Unit(rest.rotation);
    w->Key("rotation");
    w->BeginArray();
    for (const double c : {q.x(), q.y(), q.z(), q.w()}) w->Number(c);
    w->EndArray();
    std::vector<int> children;
    for (int c = j + 1; c < s.joint_count(); ++c)
      if (s.parent(c) == j) children.push_back(c);
    if (!children.empty()) {
      w->Key("children");
      w->BeginArray();
      for (const int c : children) w->Int(c);
      w->EndArray();
    }
    w->EndObject();
  }
  // One node per mesh at the scene's root, without a transform (a skinned
  // mesh follows its joints only; a static prop is in world space; a moving
  // prop's node has its first pose, and the animation moves it).
  for (size_t i = 0; i < content.primitives.size(); ++i) {
    w->BeginObject();
    w->Field("name", content.primitives[i].name);
    w->Field("mesh", static_cast<int>(i));
    if (content.primitives[i].poses != nullptr) {
      // A moving prop: its first frame's pose (the animation moves it).
      const Eigen::Isometry3d& pose = content.primitives[i].poses->front();
      w->Key("translation");
      w->BeginArray();
      for (int k = 0; k < 3; ++k) w->Number(pose.translation()[k]);
      w->EndArray();
      const Eigen::Quaterniond q = Unit(Eigen::Quaterniond(pose.linear()));
      w->Key("rotation");
      w->BeginArray();
      for (const double c : {q.x(), q.y(), q.z(), q.w()}) w->Number(c);
      w->EndArray();
    }
    if (content.primitives[i].skin >= 0) w->Field("skin", content.primitives[i].skin);
    w->EndObject();
  }
  w->EndArray();
}

void WriteMeshesAndMaterials(const Content& content, json::Writer* w) {
  if (!content.primitives.empty()) {
    w->Key("meshes");
    w->BeginArray();
    for (const Content::Primitive& p : content.primitives) {
      w->BeginObject();
      w->Field("name", p.name);
      w->Key("primitives");
      w->BeginArray();
      w->BeginObject();
      w->Key("attributes");
      w->BeginObject();
      w->Field("POSITION", p.position);
      if (p.normal >= 0) w->Field("NORMAL", p.normal);
      if (p.uv >= 0) w->Field("TEXCOORD_0", p.uv);
      if (p.joints >= 0) w->Field("JOINTS_0", p.joints);
      if (p.weights >= 0) w->Field("WEIGHTS_0", p.weights);
      w->EndObject();
      w->Field("indices", p.indices);
      w->Field("material", p.material);
      w->EndObject();
      w->EndArray();
      w->EndObject();
    }
    w->EndArray();
  }
  if (!content.materials.empty()) {
    w->Key("materials");
    w->BeginArray();
    for (const MaterialRecord& m : content.materials) {
      w->BeginObject();
      if (!m.name.empty()) w->Field("name", m.name);
      w->Key("pbrMetallicRoughness");
      w->BeginObject();
      w->Key("baseColorFactor");
      w->BeginArray();
      for (int k = 0; k < 4; ++k) w->Number(m.color[k]);
      w->EndArray();
      if (m.texture >= 0) {
        w->Key("baseColorTexture");
        w->BeginObject();
        w->Field("index", m.texture);
        w->EndObject();
      }
      w->Field("metallicFactor", 0.0);
      w->Field("roughnessFactor", 0.9);
      w->EndObject();
      // Imported meshes' winding is as the file has it (the renderer draws
      // them from both sides too).
      w->Field("doubleSided", true);
      if (m.color[3] < 1) w->Field("alphaMode", "BLEND");
      w->EndObject();
    }
    w->EndArray();
  }
  if (!content.images.empty()) {
    // One texture per image, the default sampler.
    w->Key("textures");
    w->BeginArray();
    for (size_t i = 0; i < content.images.size(); ++i) {
      w->BeginObject();
      w->Field("source", static_cast<int>(i));
      w->EndObject();
    }
    w->EndArray();
    w->Key("images");
    w->BeginArray();
    for (const ImageRecord& image : content.images) {
      w->BeginObject();
      w->Field("bufferView", image.view);
      w->Field("mimeType", image.mime);
      w->EndObject();
    }
    w->EndArray();
  }
}

void WriteSkinsAndAnimation(const Motion& motion, const Content& content, json::Writer* w) {
  const Skeleton& s = *motion.skeleton;
  int root = 0;
  while (s.parent(root) >= 0) ++root;
  w->Key("skins");
  w->BeginArray();
  for (size_t k = 0; k < content.skins.size(); ++k) {
    w->BeginObject();
    w->Field("name", content.skins.size() == 1 ? std::string("skeleton") : "skeleton_" + std::to_string(k));
    w->Field("inverseBindMatrices", content.skin_ibm[k]);
    w->Field("skeleton", root);
    w->Key("joints");
    w->BeginArray();
    for (int j = 0; j < s.joint_count(); ++j) w->Int(j);
    w->EndArray();
    w->EndObject();
  }
  w->EndArray();
  w->Key("animations");
  w->BeginArray();
  w->BeginObject();
  w->Field("name", "motion");
  w->Key("samplers");
  w->BeginArray();
  for (const Content::Channel& c : content.channels) {
    w->BeginObject();
    w->Field("input", content.times);
    w->Field("output", c.output);
    w->Field("interpolation", "LINEAR");
    w->EndObject();
  }
  w->EndArray();
  w->Key("channels");
  w->BeginArray();
  for (size_t i = 0; i < content.channels.size(); ++i) {
    w->BeginObject();
    w->Field("sampler", static_cast<int>(i));
    w->Key("target");
    w->BeginObject();
    w->Field("node", content.channels[i].node);
    w->Field("path", content.channels[i].rotation ? "rotation" : "translation");
    w->EndObject();
    w->EndObject();
  }
  w->EndArray();
  w->EndObject();
  w->EndArray();
}

void WriteBuffer(const Document& doc, const std::string& uri, json::Writer* w) {
  w->Key("buffers");
  w->BeginArray();
  w->BeginObject();
  w->Field("byteLength", doc.bin.size());
  if (!uri.empty()) w->Field("uri", uri);
  w->EndObject();
  w->EndArray();
  w->Key("bufferViews");
  w->BeginArray();
  for (const Document::View& v : doc.views) {
    w->BeginObject();
    w->Field("buffer", 0);
    w->Field("byteOffset", v.offset);
    w->Field("byteLength", v.length);
    if (v.target != 0) w->Field("target", v.target);
    w->EndObject();
  }
  w->EndArray();
  w->Key("accessors");
  w->BeginArray();
  for (const Document::Accessor& a : doc.accessors) {
    w->BeginObject();
    w->Field("bufferView", a.view);
    w->Field("componentType", a.component);
    w->Field("count", a.count);
    w->Field("type", a.type);
    for (const auto& [key, values] : {std::pair{"min", &a.min}, std::pair{"max", &a.max}}) {
      if (values->empty()) continue;
      w->Key(key);
      w->BeginArray();
      for (const double x : *values) w->Number(x);
      w->EndArray();
    }
    w->EndObject();
  }
  w->EndArray();
}

std::string WriteJson(const Motion& motion, const Content& content, const Document& doc,
                      const std::string& buffer_uri) {
  const Skeleton& s = *motion.skeleton;
  int root = 0;
  while (s.parent(root) >= 0) ++root;
  json::Writer w;
  w.BeginObject();
  w.Key("asset");
  w.BeginObject();
  w.Field("version", "2.0");
  w.Field("generator", "ReachIK");
  w.EndObject();
  w.Field("scene", 0);
  w.Key("scenes");
  w.BeginArray();
  w.BeginObject();
  w.Key("nodes");
  w.BeginArray();
  w.Int(root);
  for (size_t i = 0; i < content.primitives.size(); ++i) w.Int(s.joint_count() + static_cast<int>(i));
  w.EndArray();
  w.EndObject();
  w.EndArray();
  WriteNodes(motion, content, &w);
  WriteMeshesAndMaterials(content, &w);
  WriteSkinsAndAnimation(motion, content, &w);
  WriteBuffer(doc, buffer_uri, &w);
  w.EndObject();
  return w.text();
}

void Append32(uint32_t v, std::string* out) {
  for (int k = 0; k < 4; ++k) *out += static_cast<char>((v >> (8 * k)) & 0xff);
}

// The GLB container: a JSON chunk padded with spaces, a BIN chunk with zeros.
std::string Glb(std::string json, const std::string& bin) {
  while (json.size() % 4 != 0) json += ' ';
  const size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  if (total > std::numeric_limits<uint32_t>::max()) throw std::invalid_argument("glTF export: over 4 GiB");
  std::string out;
  out += "glTF";
  Append32(2, &out);
  Append32(static_cast<uint32_t>(total), &out);
  Append32(static_cast<uint32_t>(json.size()), &out);
  out += "JSON";
  out += json;
  if (!bin.empty()) {
    Append32(static_cast<uint32_t>(bin.size()), &out);
    out += std::string("BIN\0", 4);
    out += bin;
  }
  return out;
}

// Writes beside `path` and renames, so that a failed write leaves whatever
// was there.
void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  const std::string part = path + ".part";
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(part, ec);
      throw std::runtime_error("glTF export: cannot write " + path);
    }
  }
  std::error_code ec;
  fs::rename(part, path, ec);
  if (ec) {
    fs::remove(part, ec);
    throw std::runtime_error("glTF export: cannot write " + path + ": " + ec.message());
  }
}

}  // namespace

void CheckGltfPath(const std::string& path) { GltfContainer(path); }

void SaveGltf(const Motion& motion, const std::string& path, std::span<const SkinnedMesh> meshes,
              std::span<const GltfProp> props) {
  const Container container = GltfContainer(path);
  CheckMotion(motion);
  const Skeleton& s = *motion.skeleton;
  for (const SkinnedMesh& m : meshes) CheckMesh(m, s.joint_count());
  for (const GltfProp& p : props) CheckProp(p, motion.frames.size());
  if (s.joint_count() > 65535) throw std::invalid_argument("glTF export: more than 65535 joints");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw std::runtime_error("glTF export: cannot write " + path + ": a directory");

  Document doc;
  Content content;
  content.skins = GroupSkins(s, meshes);
  for (const Skin& skin : content.skins) content.skin_ibm.push_back(AddInverseBinds(skin, &doc));
  for (size_t k = 0; k < content.skins.size(); ++k)
    for (const size_t m : content.skins[k].meshes) AddMesh(meshes[m], static_cast<int>(k), &doc, &content);
  for (const GltfProp& p : props) AddProp(p, &doc, &content);
  AddAnimation(motion, &doc, &content);
  AddPropAnimation(motion, &doc, &content);

  if (container == Container::kGlb) {
    WriteFileAtomically(path, Glb(WriteJson(motion, content, doc, ""), doc.bin));
    return;
  }
  // .gltf: the buffer in "<stem>.bin" beside it.
  const fs::path bin_path = fs::path(path).replace_extension(".bin");
  const std::string json = WriteJson(motion, content, doc, json::EncodeUri(bin_path.filename().string()));
  WriteFileAtomically(bin_path.string(), doc.bin);
  WriteFileAtomically(path, json);
}

}  // namespace reach
