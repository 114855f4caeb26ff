#include "reach/scene/asset_import.h"

#include <algorithm>
#include <vector>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string_view>
#include <system_error>
#include <map>
#include <memory>
#include <set>
#include <span>

#include <assimp/DefaultIOSystem.h>
#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>


#include "reach/scene/load_error.h"
#include "gltf_check.h"
#include "ply_check.h"
#include "reach/scene/scene_limits.h"
#include "xml_util.h"

namespace reach {
namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;

Matrix4d ToEigen(const aiMatrix4x4& m) {
  Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

Vector3d ToEigen(const aiVector3D& v) { return {v.x, v.y, v.z}; }

// The rigid part of an affine matrix: its translation and the rotation
// nearest its linear part (scale and shear go). Empty on success, else why
// not: non-finite values, a singular or a mirroring matrix.
std::string RigidPart(const Matrix4d& m, Transform* out) {
  if (!m.allFinite()) return "a transform with a value that is not finite (NaN or infinity)";
  const Matrix3d a = m.topLeftCorner<3, 3>();
  // Gram-Schmidt: exact for rotation times (uniform or per-axis) scale, the
  // transforms files hold; shear is dropped.
  const double scale = a.colwise().norm().maxCoeff();
  const double det = a.determinant();
  if (!(scale > 0) || std::abs(det) <= 1e-12 * scale * scale * scale)
    return "a singular transform (a scale of zero along some axis, largest axis scale " +
           std::to_string(scale) + ")";
  if (det < 0) return "a mirroring transform (a negative scale); mirrored joints are not supported";
  const Vector3d x = a.col(0).normalized();
  const Vector3d y = (a.col(1) - x * x.dot(a.col(1))).normalized();
  Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  out->rotation = Eigen::Quaterniond(r).normalized();
  out->translation = m.topRightCorner<3, 1>();
  return {};
}

Matrix4d Conversion(const ImportOptions& o) {
  Matrix4d c = Matrix4d::Identity();
  c.topLeftCorner<3, 3>() = o.scale * UpAxisRotation(o.up);
  return c;
}

// Moves everything up by dy: the roots' rest and animated translations, the
// skinned vertices and the bind transforms (all in model space).
void Lift(ImportedCharacter* c, double dy) {
  const Skeleton& s = *c->skeleton;
  std::vector<JointDef> defs(static_cast<size_t>(s.joint_count()));
  for (int j = 0; j < s.joint_count(); ++j) {
    JointDef& d = defs[static_cast<size_t>(j)];
    d.name = s.name(j);
    d.parent = s.parent(j);
    d.rest = s.rest_local(j);
    if (d.parent < 0) d.rest.translation.y() += dy;
  }
  for (std::vector<Transform>& f : c->frames)
    for (int j = 0; j < s.joint_count(); ++j)
      if (s.parent(j) < 0) f[static_cast<size_t>(j)].translation.y() += dy;
  for (SkinnedMesh& m : c->meshes) {
    for (Vector3d& v : m.vertices) v.y() += dy;
    for (Transform& t : m.bind_model) t.translation.y() += dy;
  }
  c->skeleton = std::make_shared<const Skeleton>(std::move(defs));
}

// The lowest point of the model: the joints of frame `frame` when there is
// such a frame, else the skinned vertices, else the rest pose's joints.
double Lowest(const ImportedCharacter& c, int frame) {
  const Skeleton& s = *c.skeleton;
  double lowest = std::numeric_limits<double>::infinity();
  if (frame >= 0 && frame < static_cast<int>(c.frames.size())) {
    std::vector<Transform> model(static_cast<size_t>(s.joint_count()));
    for (int j = 0; j < s.joint_count(); ++j) {
      const Transform& local = c.frames[static_cast<size_t>(frame)][static_cast<size_t>(j)];
      model[static_cast<size_t>(j)] = s.parent(j) < 0 ? local : model[static_cast<size_t>(s.parent(j))] * local;
      lowest = std::min(lowest, model[static_cast<size_t>(j)].translation.y());
    }
    return lowest;
  }
  for (const SkinnedMesh& m : c.meshes)
    for (const Vector3d& v : m.vertices) lowest = std::min(lowest, v.y());
  if (std::isfinite(lowest)) return lowest;
  for (int j = 0; j < s.joint_count(); ++j) lowest = std::min(lowest, s.rest_model(j).translation.y());
  return lowest;
}

[[noreturn]] void Fail(const std::string& path, const std::string& message) {
  throw LoadError(path, 0, message);
}

// The end of a message about a vertex that is not finite.
std::string NotFinite() {
  return " is not finite (NaN or infinity), in the file or after its node transforms and the import scale";
}

void CheckScale(const std::string& path, double scale) {
  if (!(scale >= kMinScale && scale <= kMaxScale))
    Fail(path, "the import scale " + xml::FormatNumber(scale) + " is not in [" + xml::FormatReadable(kMinScale) +
                   ", " + xml::FormatReadable(kMaxScale) + "]");
}

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext.empty() ? ext : ext.substr(1);
}

// Where an asset's bytes are: the file `name`, or `bytes` in memory in the
// format of the file extension `format`.
struct Source {
  std::string name;
  bool memory = false;
  std::span<const uint8_t> bytes;
  std::string format;
};

// The start of the asset's bytes, up to `size`.
std::string Head(const Source& source, size_t size) {
  if (source.memory)
    return std::string(reinterpret_cast<const char*>(source.bytes.data()), std::min(size, source.bytes.size()));
  std::ifstream in(source.name, std::ios::binary);
  std::string head(size, '\0');
  in.read(head.data(), static_cast<std::streamsize>(size));
  head.resize(static_cast<size_t>(std::max<std::streamsize>(0, in.gcount())));
  return head;
}

// Every byte of the asset.
std::string AllBytes(const Source& source) {
  if (source.memory) return std::string(reinterpret_cast<const char*>(source.bytes.data()), source.bytes.size());
  std::ifstream in(source.name, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The words of an element's text. `space` separates them: any white space,
// or only the characters assimp's index lists skip (" \t\r\n").
std::vector<std::string_view> Words(const tinyxml2::XMLElement& e, bool (*space)(char)) {
  std::vector<std::string_view> words;
  for (const tinyxml2::XMLNode* n = e.FirstChild(); n != nullptr; n = n->NextSibling()) {
    if (n->ToText() == nullptr) continue;
    const std::string_view body = n->Value();
    for (size_t i = 0; i < body.size();) {
      while (i < body.size() && space(body[i])) ++i;
      const size_t start = i;
      while (i < body.size() && !space(body[i])) ++i;
      if (i > start) words.push_back(body.substr(start, i - start));
    }
  }
  return words;
}

bool AnySpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool IndexSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

uint64_t SaturatedProduct(uint64_t a, uint64_t b) {
  constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
  return a != 0 && b > kMax / a ? kMax : a * b;
}

// An unsigned attribute as assimp's XML parser (pugixml) reads it: leading
// white space, a sign (negative is 0), decimal or 0x hex, saturated at
// 2^32 - 1; absent is 0.
uint64_t CountAttribute(const tinyxml2::XMLElement& e, const char* name) {
  const char* s = e.Attribute(name);
  if (s == nullptr) return 0;
  while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') ++s;
  const bool negative = *s == '-';
  if (*s == '-' || *s == '+') ++s;
  const bool hex = s[0] == '0' && (s[1] | ' ') == 'x';
  if (hex) s += 2;
  constexpr uint64_t kMax = 0xffffffffu;
  uint64_t v = 0;
  for (;; ++s) {
    int digit = -1;
    if (*s >= '0' && *s <= '9') digit = *s - '0';
    else if (hex && (*s | ' ') >= 'a' && (*s | ' ') <= 'f') digit = (*s | ' ') - 'a' + 10;
    if (digit < 0) break;
    v = std::min(kMax + 1, v * (hex ? 16 : 10) + static_cast<uint64_t>(digit));
  }
  return negative ? 0 : std::min(v, kMax);
}

// A whole index, as an optional sign and decimal digits.
bool IsIndex(std::string_view w) {
  if (!w.empty() && (w[0] == '-' || w[0] == '+')) w.remove_prefix(1);
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The sum of an index list's values, saturated at `cap` + 1.
uint64_t SumOfIndices(const std::vector<std::string_view>& words, uint64_t cap) {
  uint64_t sum = 0;
  for (const std::string_view w : words) {
    uint64_t v = 0;
    for (const char c : w)
      if (c >= '0' && c <= '9') v = std::min(cap + 1, v * 10 + static_cast<uint64_t>(c - '0'));
    if (w[0] != '-') sum = std::min(cap + 1, sum + v);
  }
  return sum;
}

// The index lists of one primitive element (<triangles>, <polylist>, ...)
// or <vertex_weights>: assimp's Collada reader loops for ever, growing a
// vector until memory runs out, on a <p> word that is not a number, and
// reserves memory for the counts the element declares before it reads what
// the element holds. Every word of its <p>, <vcount> and <v> is a whole
// number, and what its counts ask for fits in the file's `bytes` (an index
// takes two of them, a digit and a space), checked first, a LoadError at the
// element's line.
void CheckColladaIndices(const tinyxml2::XMLElement& e, size_t bytes, const std::string& path) {
  const std::string_view name = e.Name();
  uint64_t offsets = 1, values = 0, vcount_sum = 0;
  bool vcount = false;
  std::vector<const tinyxml2::XMLElement*> stack = {&e};  // assimp reads them at any depth
  while (!stack.empty()) {
    const tinyxml2::XMLElement* c = stack.back();
    stack.pop_back();
    for (const tinyxml2::XMLElement* d = c->FirstChildElement(); d != nullptr; d = d->NextSiblingElement())
      stack.push_back(d);
    const std::string_view child = c->Name();
    if (child == "input") offsets = std::max(offsets, CountAttribute(*c, "offset") + 1);
    if (c == &e || (child != "p" && child != "vcount" && child != "v")) continue;
    const std::vector<std::string_view> words = Words(*c, IndexSpace);
    for (const std::string_view w : words)
      if (!IsIndex(w))
        throw LoadError(path, c->GetLineNum(),
                        "Collada <" + std::string(child) + "> of <" + std::string(name) + "> holds '" +
                            std::string(w.substr(0, 40)) + "', not a whole number");
    if (child == "vcount") {
      vcount = true;
      vcount_sum = std::min<uint64_t>(bytes, vcount_sum + SumOfIndices(words, bytes));
    } else {
      values += words.size();
    }
  }
  const uint64_t count = CountAttribute(e, "count");
  uint64_t asks = count;  // values assimp reserves or fills before reading <p> and <v>
  if (name == "triangles") asks = SaturatedProduct(3 * count, offsets);
  if (name == "lines") asks = SaturatedProduct(2 * count, offsets);
  if (name == "polylist") asks = std::max(count, SaturatedProduct(vcount_sum, offsets));
  if (name == "vertex_weights") asks = std::max(count, vcount_sum);
  if (asks > (bytes + 1) / 2)
    throw LoadError(path, e.GetLineNum(),
                    "Collada <" + std::string(name) + " count=\"" + std::to_string(count) + "\">" +
                        (vcount ? " and its <vcount>" : "") + ", with " + std::to_string(offsets) +
                        (offsets == 1 ? " input offset" : " input offsets") + ", ask for " +
                        std::to_string(asks) + " values, more than the file's " + std::to_string(bytes) +
                        " bytes can hold (its index lists hold " + std::to_string(values) + ")");
}

// assimp's Collada reader dereferences a null pointer (a crash) when an
// <accessor> reads an array that declares no values: every <..._array>
// holds the count it declares and every <accessor> reads within the array
// it names, checked first, a LoadError at the element's line; and the index
// lists are checked (CheckColladaIndices). A file that is not well-formed
// XML is left to assimp, which refuses it.
void CheckCollada(const std::string& text, const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) return;
  static const std::set<std::string_view> kIndexed = {"triangles", "polylist", "polygons", "lines",
                                                      "linestrips", "trifans", "tristrips", "vertex_weights"};
  std::map<std::string, int64_t> declared;  // array id -> count
  std::vector<const tinyxml2::XMLElement*> accessors;
  std::vector<const tinyxml2::XMLElement*> stack = {doc.RootElement()};
  while (!stack.empty()) {
    const tinyxml2::XMLElement* e = stack.back();
    stack.pop_back();
    if (e == nullptr) continue;
    const std::string_view name = e->Name();
    if (name.ends_with("_array")) {
      // As assimp reads it: no count is 0.
      const auto count = static_cast<int64_t>(CountAttribute(*e, "count"));
      const auto values = static_cast<int64_t>(Words(*e, AnySpace).size());
      if (count != values)
        throw LoadError(path, e->GetLineNum(),
                        "Collada <" + std::string(name) + "> declares " +
                            (e->Attribute("count") != nullptr ? "count=\"" + std::to_string(count) + "\""
                                                              : std::string("no count (assimp reads 0)")) +
                            " but holds " + std::to_string(values) + " values");
      if (const char* id = e->Attribute("id")) declared[id] = count;
    }
    if (name == "accessor") accessors.push_back(e);
    if (kIndexed.count(name) != 0) CheckColladaIndices(*e, text.size(), path);
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
      stack.push_back(c);
  }
  for (const tinyxml2::XMLElement* a : accessors) {
    const char* source = a->Attribute("source");
    if (source == nullptr || source[0] != '#') continue;
    const auto array = declared.find(source + 1);
    if (array == declared.end()) continue;
    const int64_t count = a->Int64Attribute("count", 0);
    const int64_t stride = a->Int64Attribute("stride", 1);
    const int64_t offset = a->Int64Attribute("offset", 0);
    constexpr int64_t kMax = int64_t{1} << 40;  // no product below overflows
    const bool within = count >= 0 && count < kMax && stride >= 1 && stride < kMax / 2 && offset >= 0 &&
                        offset < kMax && (count == 0 || offset + count * stride <= array->second);
    if (!within)
      throw LoadError(path, a->GetLineNum(),
                      "Collada <accessor source=\"" + std::string(source) + "\"> reads " + std::to_string(count) +
                          " items of stride " + std::to_string(stride) + " from offset " + std::to_string(offset) +
                          ", past the " + std::to_string(array->second) + " values of its array");
  }
}

// The file system with one file's bytes replaced by `bytes`: a glTF whose
// skins were completed (gltf_check.h) is read from memory, the buffers and
// images it names from beside it.
class ReplacedFileSystem : public Assimp::DefaultIOSystem {
 public:
  ReplacedFileSystem(const std::string& path, std::string bytes)
      : path_(Normal(path.c_str())), bytes_(std::move(bytes)) {}
  bool Exists(const char* file) const override { return Normal(file) == path_ || DefaultIOSystem::Exists(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (Normal(file) != path_) return DefaultIOSystem::Open(file, mode);
    return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(bytes_.data()), bytes_.size());
  }

 private:
  static std::filesystem::path Normal(const char* file) {
    std::error_code ec;
    return std::filesystem::absolute(file, ec).lexically_normal();
  }
  std::filesystem::path path_;
  std::string bytes_;
};

// A glTF or GLB with its skins completed (gltf_check.h), or empty when it
// needs nothing or is not one. assimp takes a .glb (any case) as a GLB, any
// other file as JSON.
std::optional<std::string> CompletedGltf(const Source& source, const std::string& head) {
  std::string ext = source.memory ? source.format : LowerExtension(source.name);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool binary = ext == "glb";
  const size_t first = head.find_first_not_of(" \t\r\n", head.starts_with("\xEF\xBB\xBF") ? 3 : 0);
  if (binary ? !head.starts_with("glTF") : (first == std::string::npos || head[first] != '{')) return std::nullopt;
  return gltf::CompleteSkins(AllBytes(source), binary, source.name);
}

// When several of assimp's readers claim the file's extension (.gltf and
// .glb: glTF 1 and 2), assimp asks each whether it takes the bytes, and
// when none does, tries every reader it has on them: a .glb of other bytes
// was read as OpenGEX, whose parser reads past its buffer. Such a file is
// refused instead, as assimp's readers of the extension refuse it. `bytes`,
// when not null, are what assimp will read (a completed glTF).
void CheckAReaderTakes(const Assimp::Importer& importer, const Source& source, const std::string* bytes) {
  std::string ext = source.memory ? source.format : LowerExtension(source.name);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::vector<Assimp::BaseImporter*> readers;
  std::string names;
  for (size_t i = 0; i < importer.GetImporterCount(); ++i) {
    Assimp::BaseImporter* reader = importer.GetImporter(i);
    std::set<std::string> extensions;
    reader->GetExtensionList(extensions);
    if (extensions.count(ext) == 0) continue;
    readers.push_back(reader);
    names += std::string(names.empty() ? "" : ", ") + reader->GetInfo()->mName;
  }
  if (readers.size() < 2) return;
  std::string name = source.name;
  std::unique_ptr<Assimp::IOSystem> io;
  if (source.memory) {
    name = std::string(AI_MEMORYIO_MAGIC_FILENAME) + "." + ext;
    const auto* data = bytes != nullptr ? reinterpret_cast<const uint8_t*>(bytes->data()) : source.bytes.data();
    io = std::make_unique<Assimp::MemoryIOSystem>(data, bytes != nullptr ? bytes->size() : source.bytes.size(),
                                                  nullptr);
  } else if (bytes != nullptr) {
    io = std::make_unique<ReplacedFileSystem>(source.name, *bytes);
  } else {
    io = std::make_unique<Assimp::DefaultIOSystem>();
  }
  for (const Assimp::BaseImporter* reader : readers)
    if (reader->CanRead(name, io.get(), true)) return;
  Fail(source.name,
       "assimp cannot read the file: its readers of ." + ext + " files (" + names + ") do not take it");
}

const aiScene* Read(Assimp::Importer* importer, const Source& source, unsigned flags) {
  const std::string& path = source.name;
  constexpr size_t kHead = 64 * 1024;
  const std::string head = Head(source, kHead);
  if (ply::LooksLikePly(head)) ply::CheckPly(AllBytes(source), path);
  if (head.find("<COLLADA") != std::string::npos) CheckCollada(AllBytes(source), path);
  // No stick-figure mesh for bare skeletons (BVH), no FBX pivot helper nodes.
  importer->SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  importer->SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  importer->SetPropertyInteger(AI_CONFIG_PP_LBW_MAX_WEIGHTS, 4);
  if (source.memory && source.bytes.empty()) Fail(path, "no bytes to read");
  const std::optional<std::string> gltf = CompletedGltf(source, head);
  CheckAReaderTakes(*importer, source, gltf ? &*gltf : nullptr);
  const aiScene* scene = nullptr;
  if (gltf && source.memory) {
    scene = importer->ReadFileFromMemory(gltf->data(), gltf->size(), flags, source.format.c_str());
  } else if (source.memory) {
    scene = importer->ReadFileFromMemory(source.bytes.data(), source.bytes.size(), flags, source.format.c_str());
  } else {
    if (gltf) importer->SetIOHandler(new ReplacedFileSystem(path, *gltf));  // the importer owns it
    scene = importer->ReadFile(path, flags);
  }
  if (scene == nullptr) Fail(path, std::string("assimp cannot read the file: ") + importer->GetErrorString());
  if (scene->mRootNode == nullptr) Fail(path, "the file has no node hierarchy");
  return scene;
}

// The material's base colour and texture; none for assimp's default
// material (the file gave the mesh none).
std::optional<MeshMaterial> ReadMaterial(const aiMaterial& m, const std::string& path) {
  aiString name;
  m.Get(AI_MATKEY_NAME, name);
  if (std::string_view(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME) return std::nullopt;
  MeshMaterial out;
  out.name = name.C_Str();
  aiColor4D color(1, 1, 1, 1);
  if (m.Get(AI_MATKEY_BASE_COLOR, color) != aiReturn_SUCCESS) m.Get(AI_MATKEY_COLOR_DIFFUSE, color);
  float opacity = 1;
  if (m.Get(AI_MATKEY_OPACITY, opacity) == aiReturn_SUCCESS) color.a = std::min(color.a, opacity);
  out.base_color = Eigen::Vector4d(color.r, color.g, color.b, color.a).cwiseMax(0.0).cwiseMin(1.0);
  if (!out.base_color.allFinite()) out.base_color = Eigen::Vector4d::Ones();
  aiString texture;
  if (m.GetTexture(aiTextureType_BASE_COLOR, 0, &texture) != aiReturn_SUCCESS &&
      m.GetTexture(aiTextureType_DIFFUSE, 0, &texture) != aiReturn_SUCCESS)
    return out;
  const std::string file = texture.C_Str();
  if (file.empty() || file[0] == '*') return out;  // embedded
  std::filesystem::path p(file);
  if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
  std::error_code ec;
  if (std::filesystem::is_regular_file(p, ec)) out.texture = std::filesystem::absolute(p).lexically_normal().string();
  return out;
}

// The joint and animation counts an IQM file's header declares (uint32 at
// bytes 68 and 84), or -1 when it is not one.
std::pair<long, long> IqmDeclares(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[88] = {};
  if (!in.read(reinterpret_cast<char*>(h), sizeof h) || std::memcmp(h, "INTERQUAKEMODEL", 16) != 0) return {-1, -1};
  auto u32 = [&](int at) {
    return static_cast<long>(h[at] | (h[at + 1] << 8) | (h[at + 2] << 16) | (static_cast<uint32_t>(h[at + 3]) << 24));
  };
  return {u32(68), u32(84)};
}

// "no skeleton", with what assimp found in the file and why it may have
// found no joints there.
std::string NoSkeletonMessage(const std::string& path, const aiScene& scene) {
  const std::string ext = LowerExtension(path);
  std::string m = "no skeleton: assimp found " + std::to_string(scene.mNumMeshes) +
                  (scene.mNumMeshes == 1 ? " mesh" : " meshes") + " without bones and no animated node in it";
  if (ext == "obj" || ext == "stl" || ext == "ply" || ext == "off")
    return m + " (a ." + ext + " file holds meshes only: load the rig from glTF, FBX, Collada, .X or BVH, and use " +
           "this file as a <mesh> obstacle)";
  if (ext == "iqm") {
    const auto [joints, anims] = IqmDeclares(path);
    if (joints > 0)
      return m + ", though its IQM header declares " + std::to_string(joints) + " joints and " +
             std::to_string(anims) + (anims == 1 ? " animation" : " animations") +
             ": assimp's IQM importer reads the meshes only; export the rig to glTF, FBX or BVH with a tool that "
             "reads IQM skeletons";
  }
  return m + " (a static model; or, if the file has joints, assimp's ." + ext +
         " importer does not read them: assimp reads skeletons from glTF, FBX, Collada, .X and BVH)";
}

void CollectNodes(const aiNode* node, std::vector<const aiNode*>* out) {
  out->push_back(node);
  for (unsigned i = 0; i < node->mNumChildren; ++i) CollectNodes(node->mChildren[i], out);
}

bool IsAncestorNode(const aiNode* ancestor, const aiNode* node) {
  for (const aiNode* n = node; n != nullptr; n = n->mParent)
    if (n == ancestor) return true;
  return false;
}

// One animation channel's value at time t (ticks): keys interpolated, held
// before the first and after the last.
template <typename Key, typename Value, typename Mix>
Value Sample(const Key* keys, unsigned count, double t, const Value& fallback, Mix mix) {
  if (count == 0) return fallback;
  if (count == 1 || t <= keys[0].mTime) return keys[0].mValue;
  if (t >= keys[count - 1].mTime) return keys[count - 1].mValue;
  unsigned hi = 1;
  while (hi < count && keys[hi].mTime < t) ++hi;
  const Key& a = keys[hi - 1];
  const Key& b = keys[hi];
  if (t == b.mTime || b.mTime <= a.mTime) return b.mValue;
  return mix(a.mValue, b.mValue, static_cast<float>((t - a.mTime) / (b.mTime - a.mTime)));
}

}  // namespace

Matrix3d UpAxisRotation(UpAxis up) {
  if (up == UpAxis::kY) return Matrix3d::Identity();
  Matrix3d r;
  r << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // -90 deg about x: z -> y, y -> -z
  return r;
}

namespace {

// ImportCharacter's steps over one assimp scene: the node table, the joints,
// the skeleton, the skinned meshes, the animation.
class CharacterImporter {
 public:
  CharacterImporter(const std::string& path, const ImportOptions& options, const aiScene* scene)
      : path_(path), scene_(scene), conversion_(Conversion(options)) {
    out_.file = path;
  }

  ImportedCharacter Run() {
    ReadNodes();
    FindJoints();
    BuildSkeleton();
    for (const aiNode* n : nodes_)
      for (unsigned i = 0; i < n->mNumMeshes; ++i) ReadMesh(n, scene_->mMeshes[n->mMeshes[i]]);
    ReadAnimation();
    return std::move(out_);
  }

 private:
  // Every node, parents first, with its parent's position and its matrix.
  void ReadNodes() {
    CollectNodes(scene_->mRootNode, &nodes_);
    for (size_t i = 0; i < nodes_.size(); ++i) node_index_[nodes_[i]] = static_cast<int>(i);
    node_parent_.assign(nodes_.size(), -1);
    node_local_.resize(nodes_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) {
      if (nodes_[i]->mParent != nullptr) node_parent_[i] = node_index_.at(nodes_[i]->mParent);
      node_local_[i] = ToEigen(nodes_[i]->mTransformation);
    }
    node_global_ = Globals(node_local_);
    for (const aiNode* n : nodes_) by_name_.emplace(n->mName.C_Str(), n);
  }

  // Global node matrices (file units, file axes) for a set of local ones.
  std::vector<Matrix4d> Globals(const std::vector<Matrix4d>& local) const {
    std::vector<Matrix4d> g(local.size());
    for (size_t i = 0; i < local.size(); ++i)
      g[i] = node_parent_[i] < 0 ? local[i] : g[static_cast<size_t>(node_parent_[i])] * local[i];
    return g;
  }
  const Matrix4d& Global(const aiNode* n) const { return node_global_[static_cast<size_t>(node_index_.at(n))]; }

  // Bones: referenced by skinned meshes, or else the animated nodes. Joints
  // are the bones' lowest common ancestor's subtree, minus mesh-carrying
  // nodes with no bone at or below them (the meshes' own nodes); pre-order
  // keeps parents first.
  void FindJoints() {
    std::set<const aiNode*> bones;
    for (unsigned m = 0; m < scene_->mNumMeshes; ++m)
      for (unsigned b = 0; b < scene_->mMeshes[m]->mNumBones; ++b) {
        const auto it = by_name_.find(scene_->mMeshes[m]->mBones[b]->mName.C_Str());
        if (it != by_name_.end()) bones.insert(it->second);
      }
    anim_ = scene_->mNumAnimations > 0 ? scene_->mAnimations[0] : nullptr;
    if (bones.empty() && anim_ != nullptr)
      for (unsigned c = 0; c < anim_->mNumChannels; ++c) {
        const auto it = by_name_.find(anim_->mChannels[c]->mNodeName.C_Str());
        if (it != by_name_.end()) bones.insert(it->second);
      }
    if (bones.empty()) Fail(path_, NoSkeletonMessage(path_, *scene_));
    const aiNode* root = *bones.begin();
    for (const aiNode* b : bones)
      while (!IsAncestorNode(root, b)) root = root->mParent;
    std::vector<const aiNode*> subtree;
    CollectNodes(root, &subtree);
    std::set<const aiNode*> keep;
    for (const aiNode* n : subtree) {
      bool has_bone = false;
      for (const aiNode* b : bones) has_bone = has_bone || IsAncestorNode(n, b);
      bool under_bone = false;
      for (const aiNode* p = n; p != nullptr && !under_bone; p = p->mParent) {
        under_bone = bones.count(p) != 0;
        if (p == root) break;
      }
      const bool parent_kept = n == root || keep.count(n->mParent) != 0;
      if (parent_kept && (has_bone || (under_bone && n->mNumMeshes == 0))) keep.insert(n);
    }
    for (const aiNode* n : subtree)
      if (keep.count(n) != 0) {
        index_[n] = static_cast<int>(joints_.size());
        joints_.push_back(n);
      }
  }

  // The joints' model transforms for the current node_global_.
  void ModelTransforms(std::vector<Transform>* model) const {
    model->resize(joints_.size());
    for (size_t j = 0; j < joints_.size(); ++j) {
      const std::string why = RigidPart(conversion_ * Global(joints_[j]), &(*model)[j]);
      if (!why.empty()) Fail(path_, "joint '" + names_[j] + "' has " + why);
    }
  }

  std::vector<Transform> LocalsFromModel(const std::vector<Transform>& model) const {
    std::vector<Transform> local(joints_.size());
    for (size_t j = 0; j < joints_.size(); ++j) {
      const int p = j == 0 ? -1 : index_.at(joints_[j]->mParent);
      local[j] = p < 0 ? model[j] : model[static_cast<size_t>(p)].Inverse() * model[j];
      local[j].rotation.normalize();
    }
    return local;
  }

  // Unique, non-empty names, then the rest pose.
  void BuildSkeleton() {
    std::map<std::string, int> count;
    for (size_t j = 0; j < joints_.size(); ++j) {
      std::string name = joints_[j]->mName.C_Str();
      if (name.empty()) name = "joint_" + std::to_string(j);
      const int k = ++count[name];
      if (k > 1) name += "#" + std::to_string(k);
      names_.push_back(name);
    }
    ModelTransforms(&rest_model_);
    const std::vector<Transform> rest_local = LocalsFromModel(rest_model_);
    std::vector<JointDef> defs(joints_.size());
    for (size_t j = 0; j < joints_.size(); ++j) {
      defs[j].name = names_[j];
      defs[j].parent = j == 0 ? -1 : index_.at(joints_[j]->mParent);
      defs[j].rest = rest_local[j];
    }
    try {
      out_.skeleton = std::make_shared<const Skeleton>(std::move(defs));
    } catch (const std::invalid_argument& e) {
      Fail(path_, std::string("not a valid skeleton: ") + e.what());
    }
  }

  // Offset matrices map mesh space to bone space at bind time, and mesh
  // space is the mesh node's (glTF, FBX, Collada) or, for some loaders
  // (.X), the scene's. Take the reading whose bind pose is nearer the rest
  // pose; a rigid mesh goes through its node. Returns mesh -> model space.
  Matrix4d MeshSpace(const aiMesh* mesh, const aiNode* n) const {
    const Matrix4d node = conversion_ * Global(n);
    if (mesh->mNumBones == 0) return node;
    double node_error = 0, scene_error = 0;
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const auto it = by_name_.find(mesh->mBones[b]->mName.C_Str());
      if (it == by_name_.end()) continue;
      const Matrix4d bone = conversion_ * Global(it->second);
      const Matrix4d inverse_offset = ToEigen(mesh->mBones[b]->mOffsetMatrix).inverse();
      node_error += (node * inverse_offset - bone).norm();
      scene_error += (conversion_ * inverse_offset - bone).norm();
    }
    return scene_error < node_error ? conversion_ : node;
  }

  // One triangle mesh: vertices, normals, uvs and material in model space,
  // bones bound at conversion * offset^-1, up to four influences a vertex.
  void ReadMesh(const aiNode* n, const aiMesh* mesh) {
    if ((mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) return;
    // A mesh without bones follows its node's nearest joint (or the root).
    int rigid = 0;
    for (const aiNode* p = n; p != nullptr; p = p->mParent)
      if (index_.count(p) != 0) {
        rigid = index_.at(p);
        break;
      }
    const Matrix4d g = MeshSpace(mesh, n);
    const Matrix3d normal_matrix = g.topLeftCorner<3, 3>().inverse().transpose();
    SkinnedMesh sm;
    sm.name = mesh->mName.C_Str();
    sm.bind_model.assign(rest_model_.begin(), rest_model_.end());
    sm.vertices.reserve(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      sm.vertices.push_back((g * ToEigen(mesh->mVertices[v]).homogeneous()).head<3>());
      if (!sm.vertices.back().allFinite())
        Fail(path_, "mesh '" + sm.name + "': vertex " + std::to_string(v) + NotFinite());
      Vector3d normal = Vector3d::UnitY();
      if (mesh->mNormals != nullptr) normal = normal_matrix * ToEigen(mesh->mNormals[v]);
      const double length = normal.norm();
      sm.normals.push_back(length > 0 && std::isfinite(length) ? Vector3d(normal / length) : Vector3d::UnitY());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) sm.indices.push_back(static_cast<int>(face.mIndices[k]));
    }
    if (mesh->HasTextureCoords(0)) {
      sm.uvs.reserve(mesh->mNumVertices);
      for (unsigned v = 0; v < mesh->mNumVertices; ++v)
        sm.uvs.emplace_back(mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y);
    }
    if (mesh->mMaterialIndex < scene_->mNumMaterials)
      sm.material = ReadMaterial(*scene_->mMaterials[mesh->mMaterialIndex], path_);
    ReadInfluences(mesh, g, rigid, &sm);
    out_.meshes.push_back(std::move(sm));
  }

  void ReadInfluences(const aiMesh* mesh, const Matrix4d& g, int rigid, SkinnedMesh* sm) const {
    std::vector<std::vector<std::pair<double, int>>> weights(mesh->mNumVertices);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      const auto node_it = by_name_.find(bone->mName.C_Str());
      if (node_it == by_name_.end() || index_.count(node_it->second) == 0)
        Fail(path_, "mesh '" + sm->name + "' has a bone '" + bone->mName.C_Str() +
                        "' that is not a joint of the skeleton");
      const int joint = index_.at(node_it->second);
      Transform bind;
      const std::string why = RigidPart(g * ToEigen(bone->mOffsetMatrix).inverse(), &bind);
      if (!why.empty())
        Fail(path_, "bone '" + names_[static_cast<size_t>(joint)] + "' has an offset matrix giving " + why);
      sm->bind_model[static_cast<size_t>(joint)] = bind;
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        const aiVertexWeight& vw = bone->mWeights[w];
        if (vw.mVertexId < mesh->mNumVertices && vw.mWeight > 0) weights[vw.mVertexId].emplace_back(vw.mWeight, joint);
      }
    }
    sm->influences.resize(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      std::vector<std::pair<double, int>>& w = weights[v];
      std::sort(w.begin(), w.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      if (w.size() > 4) w.resize(4);
      double total = 0;
      for (const auto& x : w) total += x.first;
      VertexInfluences& inf = sm->influences[v];
      if (w.empty() || !(total > 0)) {
        inf.bones[0] = rigid;
        inf.weights[0] = 1;
        continue;
      }
      for (size_t k = 0; k < w.size(); ++k) {
        inf.bones[k] = w[k].second;
        inf.weights[k] = w[k].first / total;
      }
    }
  }

  // Key times finite and never decreasing: the frames are sampled at one
  // channel's keys and interpolated between the others', and the frame time
  // is their mean step. Assimp only warns about keys out of order.
  template <typename Key>
  void CheckKeyTimes(const aiNodeAnim& ch, const char* what, const Key* keys, unsigned count, double tps) const {
    for (unsigned k = 0; k < count; ++k) {
      const double t = keys[k].mTime;
      const std::string where = "animation channel '" + std::string(ch.mNodeName.C_Str()) + "': " + what + " key " +
                                std::to_string(k) + " at " + xml::FormatNumber(t / tps) + " s";
      if (!std::isfinite(t)) Fail(path_, where + ": its time is not finite");
      if (k > 0 && t < keys[k - 1].mTime)
        Fail(path_, where + " comes before key " + std::to_string(k - 1) + " at " +
                        xml::FormatNumber(keys[k - 1].mTime / tps) + " s: key times must not decrease");
    }
  }

  // Animation 0, sampled at the key times of its busiest channel.
  void ReadAnimation() {
    if (anim_ == nullptr || anim_->mNumChannels == 0) return;
    const double tps = anim_->mTicksPerSecond > 0 ? anim_->mTicksPerSecond : 25.0;
    for (unsigned c = 0; c < anim_->mNumChannels; ++c) {
      const aiNodeAnim& ch = *anim_->mChannels[c];
      CheckKeyTimes(ch, "position", ch.mPositionKeys, ch.mNumPositionKeys, tps);
      CheckKeyTimes(ch, "rotation", ch.mRotationKeys, ch.mNumRotationKeys, tps);
      CheckKeyTimes(ch, "scaling", ch.mScalingKeys, ch.mNumScalingKeys, tps);
    }
    const aiNodeAnim* busiest = anim_->mChannels[0];
    for (unsigned c = 1; c < anim_->mNumChannels; ++c)
      if (anim_->mChannels[c]->mNumRotationKeys > busiest->mNumRotationKeys) busiest = anim_->mChannels[c];
    std::vector<double> times;
    for (unsigned k = 0; k < busiest->mNumRotationKeys; ++k) times.push_back(busiest->mRotationKeys[k].mTime);
    if (times.empty())
      for (unsigned k = 0; k < busiest->mNumPositionKeys; ++k) times.push_back(busiest->mPositionKeys[k].mTime);
    out_.frame_time =
        times.size() > 1 ? (times.back() - times.front()) / static_cast<double>(times.size() - 1) / tps : 0;
    if (!std::isfinite(out_.frame_time))
      Fail(path_, "animation keys from " + xml::FormatNumber(times.front() / tps) + " s to " +
                      xml::FormatNumber(times.back() / tps) + " s: the time between frames is not finite");
    std::vector<std::pair<const aiNode*, const aiNodeAnim*>> channels;
    for (unsigned c = 0; c < anim_->mNumChannels; ++c) {
      const auto it = by_name_.find(anim_->mChannels[c]->mNodeName.C_Str());
      if (it != by_name_.end()) channels.emplace_back(it->second, anim_->mChannels[c]);
    }
    std::vector<Transform> model;
    std::vector<Matrix4d> local;
    for (const double t : times) {
      local = node_local_;
      for (const auto& [node, ch] : channels) local[static_cast<size_t>(node_index_.at(node))] = SampleNode(*node, *ch, t);
      node_global_ = Globals(local);
      ModelTransforms(&model);
      out_.frames.push_back(LocalsFromModel(model));
    }
  }

  static Matrix4d SampleNode(const aiNode& node, const aiNodeAnim& ch, double t) {
    aiVector3D rest_scale, rest_pos;
    aiQuaternion rest_rot;
    node.mTransformation.Decompose(rest_scale, rest_rot, rest_pos);
    auto lerp = [](const aiVector3D& a, const aiVector3D& b, float u) { return a + (b - a) * u; };
    const aiVector3D pos = Sample(ch.mPositionKeys, ch.mNumPositionKeys, t, rest_pos, lerp);
    const aiQuaternion rot = Sample(ch.mRotationKeys, ch.mNumRotationKeys, t, rest_rot,
                                    [](const aiQuaternion& a, const aiQuaternion& b, float u) {
                                      aiQuaternion q;
                                      aiQuaternion::Interpolate(q, a, b, u);
                                      return q;
                                    });
    const aiVector3D scl = Sample(ch.mScalingKeys, ch.mNumScalingKeys, t, rest_scale, lerp);
    return ToEigen(aiMatrix4x4(scl, rot, pos));
  }

  const std::string& path_;
  const aiScene* scene_;
  const Matrix4d conversion_;
  std::vector<const aiNode*> nodes_;
  std::map<const aiNode*, int> node_index_;
  std::vector<int> node_parent_;
  std::vector<Matrix4d> node_local_, node_global_;
  std::map<std::string, const aiNode*> by_name_;
  const aiAnimation* anim_ = nullptr;
  std::vector<const aiNode*> joints_;
  std::map<const aiNode*, int> index_;
  std::vector<std::string> names_;
  std::vector<Transform> rest_model_;
  ImportedCharacter out_;
};

ImportedCharacter ImportCharacterFrom(const Source& source, const ImportOptions& options) {
  const std::string& path = source.name;
  CheckScale(path, options.scale);
  Assimp::Importer importer;
  const aiScene* scene =
      Read(&importer, source,
           aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_LimitBoneWeights |
               aiProcess_GenSmoothNormals | aiProcess_SortByPType);
  ImportedCharacter out = CharacterImporter(path, options, scene).Run();
  if (options.ground) Lift(&out, -Lowest(out, options.ground_frame));
  return out;
}

}  // namespace

ImportedCharacter ImportCharacter(const std::string& path, const ImportOptions& options) {
  return ImportCharacterFrom(Source{path, false, {}, {}}, options);
}

ImportedCharacter ImportCharacterFromMemory(std::span<const uint8_t> data, const std::string& format,
                                            const std::string& name, const ImportOptions& options) {
  return ImportCharacterFrom(Source{name, true, data, format}, options);
}

namespace {

bool HasExtension(const std::string& path, const char* ext) {
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ext;
}

// Wavefront OBJ, the part a collision mesh needs: "v x y z" and "f" with any
// of i, i/t, i//n, i/t/n (1-based, negative counts from the end), polygons
// fanned into triangles. Everything else (normals, texture coordinates,
// groups, materials) is skipped. Our own reader, not assimp's: assimp's
// fills a 16 MB line cache on each read, which the first load of a scene
// pays in page faults (most of its time on a VM).
StaticMesh ParseObj(std::string_view text, const std::string& path) {
  StaticMesh out;
  std::vector<int> face;
  int line = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    ++line;
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view l(text.data() + pos, end - pos);
    pos = end + 1;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    auto next_word = [&l]() {
      size_t i = 0;
      while (i < l.size() && (l[i] == ' ' || l[i] == '\t')) ++i;
      size_t j = i;
      while (j < l.size() && l[j] != ' ' && l[j] != '\t') ++j;
      const std::string_view w = l.substr(i, j - i);
      l.remove_prefix(j);
      return w;
    };
    const std::string_view key = next_word();
    if (key == "v") {
      Vector3d v;
      for (int k = 0; k < 3; ++k) {
        const std::string_view w = next_word();
        double x = 0;
        const auto r = std::from_chars(w.data(), w.data() + w.size(), x);
        if (w.empty() || r.ec != std::errc() || r.ptr != w.data() + w.size() || !std::isfinite(x))
          throw LoadError(path, line, "'v' needs three numbers, got '" + std::string(w) + "'");
        v[k] = x;
      }
      out.vertices.push_back(v);
    } else if (key == "f") {
      face.clear();
      for (std::string_view w = next_word(); !w.empty(); w = next_word()) {
        const std::string_view index = w.substr(0, w.find('/'));
        long i = 0;
        const auto r = std::from_chars(index.data(), index.data() + index.size(), i);
        const long n = static_cast<long>(out.vertices.size());
        if (index.empty() || r.ec != std::errc() || r.ptr != index.data() + index.size() || i == 0 ||
            i > n || i < -n)
          throw LoadError(path, line, "'f' vertex '" + std::string(w) + "' is not one of the " +
                                          std::to_string(n) + " vertices so far");
        face.push_back(static_cast<int>(i > 0 ? i - 1 : n + i));
      }
      if (face.size() < 3) throw LoadError(path, line, "'f' needs at least three vertices");
      for (size_t k = 1; k + 1 < face.size(); ++k) out.indices.insert(out.indices.end(), {face[0], face[k], face[k + 1]});
    }
  }
  if (out.indices.empty()) Fail(path, "the file has no triangles");
  return out;
}

StaticMesh ReadObj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseObj(text, path);
}

StaticMesh ReadWithAssimp(const Source& source) {
  const std::string& path = source.name;
  Assimp::Importer importer;
  // No vertex welding: the collision world takes duplicated vertices
  // (closed meshes included), and welding is most of the load time.
  const aiScene* scene = Read(&importer, source,
                              aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  StaticMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if ((mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) out.vertices.push_back(ToEigen(mesh->mVertices[v]));
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) out.indices.push_back(base + static_cast<int>(face.mIndices[k]));
    }
  }
  if (out.indices.empty()) Fail(path, "the file has no triangles");
  return out;
}

}  // namespace

namespace {

// The import's scale, up axis and grounding applied to a mesh as read.
StaticMesh Converted(StaticMesh out, const ImportOptions& options, const std::string& path) {
  const Matrix3d c = options.scale * UpAxisRotation(options.up);
  for (size_t k = 0; k < out.vertices.size(); ++k) {
    Vector3d& v = out.vertices[k];
    v = c * v;
    if (!v.allFinite()) Fail(path, "vertex " + std::to_string(k) + NotFinite());
  }
  if (options.ground) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vector3d& v : out.vertices) lowest = std::min(lowest, v.y());
    for (Vector3d& v : out.vertices) v.y() -= lowest;
  }
  return out;
}

}  // namespace

StaticMesh ImportStaticMesh(const std::string& path, const ImportOptions& options) {
  CheckScale(path, options.scale);
  return Converted(HasExtension(path, "obj") ? ReadObj(path) : ReadWithAssimp(Source{path, false, {}, {}}), options,
                   path);
}

StaticMesh ImportStaticMeshFromMemory(std::span<const uint8_t> data, const std::string& format,
                                      const std::string& name, const ImportOptions& options) {
  CheckScale(name, options.scale);
  if (HasExtension("." + format, "obj"))
    return Converted(ParseObj(std::string_view(reinterpret_cast<const char*>(data.data()), data.size()), name),
                     options, name);
  return Converted(ReadWithAssimp(Source{name, true, data, format}), options, name);
}

}  // namespace reach
