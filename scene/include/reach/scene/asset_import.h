// Asset import through assimp: skeletons with skinned meshes and animation
// (glTF/GLB, FBX, Collada, .X, BVH, ...) and static triangle meshes for
// obstacles (OBJ, STL, PLY, glTF, ...). Everything comes out in metres in a
// y-up model space; joints are rigid (translation + rotation): the scale of a
// file's nodes goes into the positions, not into the joint frames.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reach/engine/collision_world.h"
#include "reach/engine/skeleton.h"
#include "reach/engine/transform.h"
#include "reach/scene/scene_desc.h"

namespace reach {

struct ImportOptions {
  double scale = 1;        // file units to m, in [kMinScale, kMaxScale] (scene_limits.h)
  UpAxis up = UpAxis::kY;  // kZ: the file's z becomes y (a -90 deg turn about x)
  // Move the model up or down so that its lowest point (skinned vertex, or
  // joint when there is no mesh) is at y = 0.
  bool ground = false;
  // With ground: measure the lowest joint in this frame of the animation
  // instead (a BVH's rest pose stands at the origin, its motion on the
  // capture floor); -1 or no such frame: the rest pose.
  int ground_frame = -1;
};

// A mesh's surface as the file describes it (glTF's metallic-roughness
// base colour).
struct MeshMaterial {
  std::string name;
  // Linear RGBA in [0, 1]: the file's base or diffuse colour and opacity.
  Eigen::Vector4d base_color = Eigen::Vector4d::Ones();
  // The diffuse/base-colour texture as an absolute path to an existing file;
  // empty when the file names none, names one that does not exist, or
  // embeds it.
  std::string texture;
};

// One skinned mesh in the bind pose. Skinning (linear blend):
//   v = sum_i weight_i * pose.model[bone_i] * bind_model[bone_i]^-1 * vertex
struct SkinnedMesh {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;  // model space, bind pose, m
  std::vector<Eigen::Vector3d> normals;   // model space, unit; one per vertex
  std::vector<int> indices;               // three per triangle
  // The first texture coordinate set, one per vertex (u right, v up from
  // the image's bottom-left corner, as OpenGL); empty when the file has none.
  std::vector<Eigen::Vector2d> uvs;
  // None when the file gives the mesh no material (assimp's default one).
  std::optional<MeshMaterial> material;
  // Up to four skeleton joints per vertex, weights summing to 1 (a vertex
  // the file leaves unweighted follows its mesh's joint with weight 1).
  std::vector<VertexInfluences> influences;
  // Per skeleton joint, its model-space transform when the mesh was bound
  // (the inverse of the file's offset matrix); the rest pose for joints that
  // do not influence this mesh.
  std::vector<Transform> bind_model;
};

struct ImportedCharacter {
  std::string file;
  std::shared_ptr<const Skeleton> skeleton;
  std::vector<SkinnedMesh> meshes;
  // The first animation of the file sampled at its key times: frames[k][j] is
  // joint j's local transform at frame k (as Pose::local). Empty when the file
  // has no animation (a BVH always has one).
  std::vector<std::vector<Transform>> frames;
  double frame_time = 0;  // s between frames
};

// Joints are the nodes between the bones (or, with no skinned mesh, the
// animated nodes) and their lowest common ancestor, with their non-mesh
// descendants; names are made unique (a repeat gets "#2", "#3", ...).
// Throws LoadError(path, 0, ...) when assimp cannot read the file, or it has
// no skeleton, or a transform is degenerate.
ImportedCharacter ImportCharacter(const std::string& path, const ImportOptions& options = {});

struct StaticMesh {
  std::vector<Eigen::Vector3d> vertices;  // m, after scale and up conversion (the file's frame)
  std::vector<int> indices;               // three per triangle
  int triangle_count() const { return static_cast<int>(indices.size() / 3); }
};

// All triangles of the file, node transforms applied (points and lines are
// dropped). Throws LoadError(path, 0, ...) when assimp cannot read it or it
// has no triangles.
StaticMesh ImportStaticMesh(const std::string& path, const ImportOptions& options = {});

// The same from bytes in memory (an archive's entry, a download): `format`
// is the file extension of their format ("glb", "fbx", "dae", "x", "bvh",
// "stl", "obj", ...; assimp also looks at the bytes), `name` names them in
// messages (LoadError(name, 0, ...)). A format whose files refer to others
// (a .gltf's .bin) needs them embedded.
ImportedCharacter ImportCharacterFromMemory(std::span<const uint8_t> data, const std::string& format,
                                            const std::string& name, const ImportOptions& options = {});
StaticMesh ImportStaticMeshFromMemory(std::span<const uint8_t> data, const std::string& format,
                                      const std::string& name, const ImportOptions& options = {});

// The rotation that takes the file's frame to the y-up world.
Eigen::Matrix3d UpAxisRotation(UpAxis up);

}  // namespace reach
