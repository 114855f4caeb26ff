// glTF 2.0 export of a motion through assimp's glTF exporters.
#include "reach/scene/export.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

namespace reach {
namespace {

aiVector3D ToAssimp(const Eigen::Vector3d& v) {
  return aiVector3D(static_cast<float>(v.x()), static_cast<float>(v.y()),
                    static_cast<float>(v.z()));
}

aiQuaternion ToAssimp(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond n = q.normalized();
  return aiQuaternion(static_cast<float>(n.w()), static_cast<float>(n.x()),
                      static_cast<float>(n.y()), static_cast<float>(n.z()));
}

// Finite as the float the file stores (a translation past FLT_MAX would be
// written as inf), and a rotation that normalizes.
bool Finite(const Transform& t) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return t.translation.allFinite() && t.translation.cwiseAbs().maxCoeff() <= kMax &&
         t.rotation.coeffs().allFinite() && t.rotation.norm() > 1e-9;
}

// assimp's format for the path's extension: "glb2" for .glb in any case,
// "gltf2" for .gltf in lower case only (the exporter names the buffer file
// by the last ".gltf" in the path, case-sensitively: "walk.GLTF" would get
// "walk.GLTF.bin", and "a.gltf_x/walk.GLTF" a buffer "a.bin" outside its
// directory).
const char* GltfFormat(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::string lower = ext;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".glb") return "glb2";
  if (ext == ".gltf") return "gltf2";
  if (lower == ".gltf") {
    throw std::invalid_argument("glTF export: '" + path +
                                "': the JSON form needs the extension .gltf in lower case");
  }
  throw std::invalid_argument("glTF export: '" + path + "' needs the extension .glb or .gltf");
}

// The node of joint j and, below it, its children's; `children` by joint.
aiNode* MakeNode(const Skeleton& s, const std::vector<std::vector<int>>& children, int j) {
  auto node = std::make_unique<aiNode>(s.name(j));
  const Transform& rest = s.rest_local(j);
  node->mTransformation =
      aiMatrix4x4(aiVector3D(1, 1, 1), ToAssimp(rest.rotation), ToAssimp(rest.translation));
  const std::vector<int>& c = children[static_cast<size_t>(j)];
  if (!c.empty()) {
    node->mNumChildren = static_cast<unsigned>(c.size());
    node->mChildren = new aiNode*[c.size()]();
    for (size_t k = 0; k < c.size(); ++k) {
      node->mChildren[k] = MakeNode(s, children, c[k]);
      node->mChildren[k]->mParent = node.get();
    }
  }
  return node.release();
}

}  // namespace

void CheckGltfPath(const std::string& path) { GltfFormat(path); }

void SaveGltf(const Motion& motion, const std::string& path) {
  const char* format = GltfFormat(path);
  if (!motion.skeleton) throw std::invalid_argument("glTF export: no skeleton");
  if (motion.frames.empty()) throw std::invalid_argument("glTF export: no frames");
  if (!(motion.frame_time >= kMinFrameTime && motion.frame_time <= kMaxFrameTime)) {
    throw std::invalid_argument("glTF export: the frame time must be in [1e-06, 1e+06] s");
  }
  const Skeleton& s = *motion.skeleton;
  const int n = s.joint_count();
  for (const std::vector<Transform>& f : motion.frames) {
    if (static_cast<int>(f.size()) != n) {
      throw std::invalid_argument(
          "glTF export: a frame does not have the skeleton's joint count");
    }
    for (const Transform& t : f) {
      if (!Finite(t)) {
        throw std::invalid_argument(
            "glTF export: a frame has a non-finite (as a float) or zero transform");
      }
    }
  }
  // The nodes hold the rest pose: finite as floats too.
  for (int j = 0; j < n; ++j) {
    if (!Finite(s.rest_local(j))) {
      throw std::invalid_argument("glTF export: joint '" + s.name(j) +
                                  "' has a rest transform that is not finite as a float");
    }
  }
  std::vector<std::vector<int>> children(static_cast<size_t>(n));
  int root = -1;
  for (int j = 0; j < n; ++j) {
    if (s.parent(j) >= 0) {
      children[static_cast<size_t>(s.parent(j))].push_back(j);
    } else if (root < 0) {
      root = j;
    } else {
      throw std::invalid_argument("glTF export: the skeleton needs exactly one root");
    }
  }
  if (root < 0) throw std::invalid_argument("glTF export: the skeleton needs exactly one root");

  // The scene owns everything below it (aiScene's destructor frees it).
  auto scene = std::make_unique<aiScene>();
  scene->mFlags = AI_SCENE_FLAGS_INCOMPLETE;  // no meshes: a skeleton and its animation
  // The skeleton goes under an identity node: assimp writes the scene's root
  // node as a matrix, which glTF forbids on an animated node. Its name is no
  // joint's (channels find their nodes by name).
  std::string top = "Scene";
  while (s.Find(top) >= 0) top += "_";
  scene->mRootNode = new aiNode(top);
  scene->mRootNode->mNumChildren = 1;
  scene->mRootNode->mChildren = new aiNode*[1]{MakeNode(s, children, root)};
  scene->mRootNode->mChildren[0]->mParent = scene->mRootNode;
  auto anim = std::make_unique<aiAnimation>();
  anim->mName = "motion";
  // Ticks are seconds: the exporter writes key time / ticks per second.
  anim->mTicksPerSecond = 1;
  anim->mDuration = motion.frame_time * static_cast<double>(motion.frames.size() - 1);
  anim->mNumChannels = static_cast<unsigned>(n);
  anim->mChannels = new aiNodeAnim*[static_cast<size_t>(n)]();
  const unsigned keys = static_cast<unsigned>(motion.frames.size());
  for (int j = 0; j < n; ++j) {
    aiNodeAnim* ch = new aiNodeAnim();
    anim->mChannels[j] = ch;
    ch->mNodeName = s.name(j);
    ch->mNumPositionKeys = keys;
    ch->mPositionKeys = new aiVectorKey[keys];
    ch->mNumRotationKeys = keys;
    ch->mRotationKeys = new aiQuatKey[keys];
    for (unsigned k = 0; k < keys; ++k) {
      const Transform& t = motion.frames[k][static_cast<size_t>(j)];
      const double time = motion.frame_time * k;
      ch->mPositionKeys[k] = aiVectorKey(time, ToAssimp(t.translation));
      ch->mRotationKeys[k] = aiQuatKey(time, ToAssimp(t.rotation));
    }
  }
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation*[1]{anim.release()};

  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format, path) != aiReturn_SUCCESS) {
    throw std::runtime_error("glTF export: cannot write " + path + ": " +
                             exporter.GetErrorString());
  }
}

}  // namespace reach
