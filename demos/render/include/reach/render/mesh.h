// Triangle meshes as plain data, for Renderer::AddMesh / AddSkinnedMesh:
// primitive generators, and a skinned body built from capsules (the default
// character has no mesh; its collision capsules are its look).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reach/engine/collision_world.h"
#include "reach/engine/skeleton.h"
#include "reach/engine/transform.h"

namespace reach {

struct MeshData {
  std::vector<Eigen::Vector3d> positions;  // m, the mesh's own frame
  // Unit, one per position. Empty: faceted shading, each triangle lit by
  // its own plane.
  std::vector<Eigen::Vector3d> normals;
  std::vector<int> indices;  // three per triangle, counter-clockwise seen from outside
  // sRGB in [0, 1], one per position, multiplied by the draw colour.
  // Empty: white.
  std::vector<Eigen::Vector3f> colors;
  // No back-face culling; each side is lit as seen from the camera. Meshes
  // of unknown winding (imported obstacles) need it; closed meshes with
  // outward winding (the generators') do not, and draw faster without.
  bool double_sided = true;

  int vertex_count() const { return static_cast<int>(positions.size()); }
  int triangle_count() const { return static_cast<int>(indices.size() / 3); }
};

// Empty when the mesh can be drawn, else what is wrong with it: attribute
// arrays of another length than positions, indices not a multiple of three
// or out of range, non-finite values, no triangles.
std::string Validate(const MeshData& mesh);

// A mesh deformed by linear blend skinning:
//   v = sum_i weight_i * pose_model[bone_i] * bind_model[bone_i]^-1 * v_bind
struct SkinnedMeshData {
  MeshData mesh;                             // bind pose, model space
  std::vector<VertexInfluences> influences;  // one per position; bone -1 or weight 0: unused slot
  std::vector<Transform> bind_model;         // per skeleton joint, model space at bind time
};

// The world positions the renderer's skinning (its vertex shader) gives the
// mesh's vertices, on the CPU in double precision: per vertex the used
// influences (bone >= 0, weight > 0) with their weights normalised,
//   v = world_from_model * sum_i w_i * pose_model[bone_i] * bind_model[bone_i]^-1 * v_bind.
// *out gets one position per vertex. REACH_ASSERT: pose_model covers every
// used bone.
void SkinPositions(const SkinnedMeshData& skin, std::span<const Transform> pose_model,
                   const Eigen::Isometry3d& world_from_model, std::vector<Eigen::Vector3d>* out);

// Validate(mesh) plus: one influence per vertex, bones within bind_model,
// each vertex's weights non-negative with a positive sum (they are
// normalised on upload), unit bind rotations.
std::string Validate(const SkinnedMeshData& skinned);

// Generators: closed, outward normals, counter-clockwise, double_sided false.
MeshData MakeBoxMesh(const Eigen::Vector3d& half_extents);  // centred on the origin
MeshData MakeSphereMesh(double radius, int segments = 24, int rings = 12);
// Along +z from z = 0 to z = length, both ends capped.
MeshData MakeCylinderMesh(double radius, double length, int segments = 24);
// Along +z from z = 0 (base, radius) to the apex at z = length.
MeshData MakeConeMesh(double radius, double length, int segments = 24);
// The segment a-b swept by `radius` (a == b gives a sphere); `rings` per
// hemisphere.
MeshData MakeCapsuleMesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                         int segments = 24, int rings = 6);

// Appends `part` moved by `transform` (normals rotated; colours kept, or
// `color` for every vertex when `part` has none and `into` has or will have
// colours). double_sided of `into` is kept.
void AppendMesh(const MeshData& part, const Eigen::Isometry3d& transform, MeshData* into,
                const Eigen::Vector3f& color = Eigen::Vector3f::Ones());

// Area-weighted vertex normals from the triangles.
void ComputeSmoothNormals(MeshData* mesh);

// Moves the triangles of the closed parts of a mesh of unknown winding to
// the front of `indices`, each part wound counter-clockwise seen from
// outside, and returns how many triangles that is: those can be back-face
// culled, which spares a software rasteriser shading hidden back faces.
// A part is a set of triangles joined across edges that two of them share
// (vertices welded within 1e-9 of the mesh's size); it is closed when, wound
// consistently, each of its edges is walked once each way, and its signed
// volume is not zero. The rest keep their order and winding.
int OrientClosedParts(const std::vector<Eigen::Vector3d>& positions, std::vector<int>* indices);

// One capsule of a body, rigidly bound to its bone.
struct SkinCapsule {
  int bone = -1;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // bone frame, m
  double radius = 0;                                                          // m, > 0
  Eigen::Vector3f color = Eigen::Vector3f(0.8f, 0.78f, 0.74f);               // sRGB
};

// The capsules placed on the skeleton's rest pose, each vertex bound with
// weight 1 to its capsule's bone; bind_model = the rest pose. Capsules with
// a bone outside the skeleton or a non-positive radius are left out.
SkinnedMeshData MakeCapsuleSkin(const Skeleton& skeleton, std::span<const SkinCapsule> capsules,
                                int segments = 16, int rings = 4);

// The colour MakeBodyPartSkin gives a part: a neutral body colour, warmer on
// the right side (names ending "_r"/"_R"/"Right..."), cooler on the left.
Eigen::Vector3f BodyPartColor(const std::string& part_name);

// A skin from collision body parts (e.g. DefaultBodyParts): capsules as
// they are, hulls as the box around their points in the bone frame.
SkinnedMeshData MakeBodyPartSkin(const Skeleton& skeleton, std::span<const BodyPartDesc> parts,
                                 int segments = 16, int rings = 4);

}  // namespace reach
