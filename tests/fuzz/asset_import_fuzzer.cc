// libFuzzer target: asset import from memory (scene/asset_import.h
// ImportCharacterFromMemory, ImportStaticMeshFromMemory) of arbitrary bytes in
// the formats the module documents (glTF/GLB, FBX, Collada, .X, BVH, OBJ,
// STL, PLY), with random import options. Checks:
//   - the import returns or throws LoadError naming the input (never another
//     exception, never a crash);
//   - a character it returns is usable as is: a valid skeleton, skinned
//     meshes with finite vertices, unit normals, indices and influences in
//     range and weights summing to 1, rigid bind transforms, and animation
//     frames of the skeleton's size, finite with unit rotations;
//   - a static mesh it returns has finite vertices and whole triangles of
//     vertices it has.
// Time and memory are capped by the run (scripts/fuzz.sh: -timeout,
// -rss_limit_mb); inputs over kMaxInput bytes are skipped, as the seeds
// are small and assimp's time grows with the size.
// Input: byte 0 the format, byte 1 what to import and its options, then the
// file's bytes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <iterator>
#include <span>
#include <string>
#include <typeinfo>

#include "fuzz_input.h"
#include "reach/ik/math.h"
#include "reach/scene/asset_import.h"
#include "reach/scene/load_error.h"

namespace reach::fuzz {
namespace {

constexpr size_t kMaxInput = 256 * 1024;
const char* const kFormats[] = {"x", "bvh", "fbx", "glb", "gltf", "dae", "obj", "stl", "ply"};

bool Rigid(const Transform& t) { return IsFinite(t.translation) && IsUnit(t.rotation); }

void CheckCharacter(const ImportedCharacter& c) {
  FUZZ_CHECK(c.skeleton != nullptr && c.skeleton->joint_count() > 0, "no skeleton");
  const Skeleton& s = *c.skeleton;
  const int joints = s.joint_count();
  for (const SkinnedMesh& m : c.meshes) {
    FUZZ_CHECK(m.normals.size() == m.vertices.size() && m.influences.size() == m.vertices.size(),
               "mesh '%s': %zu vertices, %zu normals, %zu influences", m.name.c_str(), m.vertices.size(),
               m.normals.size(), m.influences.size());
    FUZZ_CHECK(m.indices.size() % 3 == 0, "mesh '%s': %zu indices", m.name.c_str(), m.indices.size());
    FUZZ_CHECK(static_cast<int>(m.bind_model.size()) == joints, "mesh '%s': %zu bind transforms for %d joints",
               m.name.c_str(), m.bind_model.size(), joints);
    for (size_t v = 0; v < m.vertices.size(); ++v) {
      FUZZ_CHECK(IsFinite(m.vertices[v]), "mesh '%s': vertex %zu not finite", m.name.c_str(), v);
      FUZZ_CHECK(std::abs(m.normals[v].norm() - 1) < 1e-6, "mesh '%s': normal %zu not unit", m.name.c_str(), v);
      const VertexInfluences& inf = m.influences[v];
      double total = 0;
      for (int k = 0; k < 4; ++k) {
        if (inf.bones[k] < 0) continue;
        FUZZ_CHECK(inf.bones[k] < joints && std::isfinite(inf.weights[k]) && inf.weights[k] >= 0,
                   "mesh '%s': vertex %zu influence %d: bone %d weight %g", m.name.c_str(), v, k, inf.bones[k],
                   inf.weights[k]);
        total += inf.weights[k];
      }
      FUZZ_CHECK(std::abs(total - 1) < 1e-6, "mesh '%s': vertex %zu's weights sum to %.17g", m.name.c_str(), v, total);
    }
    for (const int i : m.indices)
      FUZZ_CHECK(i >= 0 && static_cast<size_t>(i) < m.vertices.size(), "mesh '%s': index %d of %zu vertices",
                 m.name.c_str(), i, m.vertices.size());
    for (const Transform& t : m.bind_model) FUZZ_CHECK(Rigid(t), "mesh '%s': a bind transform is not rigid", m.name.c_str());
  }
  for (size_t f = 0; f < c.frames.size(); ++f) {
    FUZZ_CHECK(static_cast<int>(c.frames[f].size()) == joints, "frame %zu has %zu joints of %d", f,
               c.frames[f].size(), joints);
    for (const Transform& t : c.frames[f]) FUZZ_CHECK(Rigid(t), "frame %zu: a joint transform is not rigid", f);
  }
  FUZZ_CHECK(std::isfinite(c.frame_time) && c.frame_time >= 0, "frame time %g", c.frame_time);
}

void CheckMesh(const StaticMesh& m) {
  FUZZ_CHECK(!m.indices.empty() && m.indices.size() % 3 == 0, "%zu indices", m.indices.size());
  for (size_t v = 0; v < m.vertices.size(); ++v) FUZZ_CHECK(IsFinite(m.vertices[v]), "vertex %zu not finite", v);
  for (const int i : m.indices)
    FUZZ_CHECK(i >= 0 && static_cast<size_t>(i) < m.vertices.size(), "index %d of %zu vertices", i, m.vertices.size());
}

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach;
  using namespace reach::fuzz;
  if (size < 2 || size > kMaxInput) return 0;
  const std::string format = kFormats[data[0] % std::size(kFormats)];
  const uint8_t how = data[1];
  const std::span<const uint8_t> bytes(data + 2, size - 2);
  ImportOptions options;
  const double scales[] = {1, 0.01, 0.056444, 100};
  options.scale = scales[(how >> 1) & 3];
  options.up = (how & 8) != 0 ? UpAxis::kZ : UpAxis::kY;
  options.ground = (how & 16) != 0;
  options.ground_frame = (how & 32) != 0 ? 1 : -1;
  const bool character = (how & 1) == 0;
  try {
    if (character) {
      CheckCharacter(ImportCharacterFromMemory(bytes, format, "fuzz." + format, options));
    } else {
      CheckMesh(ImportStaticMeshFromMemory(bytes, format, "fuzz." + format, options));
    }
  } catch (const LoadError& e) {
    FUZZ_CHECK(e.file() == "fuzz." + format && !e.message().empty(), "LoadError of %s: %s", e.file().c_str(),
               e.what());
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "the import threw %s (not a LoadError): %s", typeid(e).name(), e.what());
  }
  return 0;
}
