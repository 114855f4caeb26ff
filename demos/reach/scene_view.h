// Draws a running scene (reach::scene's SceneRun) with reach::render: the
// characters' skins in their current poses, the obstacles, the physics
// world's bodies where the simulation has them, and the floor, each
// hand's target and path (the planned straight path and the trail the hand
// left), the elbow's orbit circle with the chosen swivel, and collision
// contacts highlighted. Used by `reach run` and the figure demos.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reach/render/camera.h"
#include "reach/render/image.h"
#include "reach/render/renderer.h"
#include "reach/scene/export.h"
#include "reach/scene/scene.h"

namespace reach::cli {

struct SceneViewOptions {
  bool characters = true;     // the skins (off: only the world and overlays, for tests)
  bool targets = true;        // target crosses and the planned hand paths
  bool trails = true;         // where the hands went
  double trail_seconds = 2;   // s of trail kept
  bool orbits = true;         // the elbow's orbit circle and swivel of reaching arms
  bool contacts = true;       // body contacts (environment and self), highlighted
  bool hud = true;            // time and each character's status in the corner
};

// The scene's camera (CameraDesc, fov in the scene's angle unit).
Camera SceneCamera(const Scene& scene);

// The world box around a character's skin (or, without a skin, its joints)
// in its current pose.
void CharacterBounds(const SceneRun& run, int character, Eigen::Vector3d* lo_ws,
                     Eigen::Vector3d* hi_ws);

// What the view draws of each character, as meshes skinned to its
// skeleton (for the glTF export): the imported meshes, or the body parts as
// capsules and boxes when it has none (the built-in character).
std::vector<std::vector<SkinnedMesh>> ExportedSkins(const Scene& scene);
// The scene's obstacles and physics bodies as the view draws them, for the
// glTF export beside each character: obstacles and static bodies in world
// space, the other bodies moving as the run moves them (GltfProp::body).
std::vector<GltfProp> ExportedProps(const Scene& scene);

class SceneView {
 public:
  // Uploads the characters' skins (imported meshes, or capsules from the
  // body parts for the built-in character) and the obstacles' meshes, and
  // sets lighting and floor for the scene's extent. Throws RenderError.
  SceneView(Renderer* renderer, const Scene& scene, const SceneViewOptions& options = {});

  // Records the hands' positions for the trails; call once per frame after
  // the step (the trail then has one point per frame).
  void Observe(const SceneRun& run);

  // Draws the run's current state from `camera` into `image` (resized).
  // Updates the collision world's bone transforms to the current poses
  // for the contact query (the engine syncs them itself before its queries).
  FrameStats Render(SceneRun& run, const Camera& camera, Image* image);

  // Contacts found by the last Render, and the wall time its contact
  // queries took (s; part of Render's time, not of the GPU's).
  int last_contacts() const { return last_contacts_; }
  double last_query_seconds() const { return last_query_seconds_; }

 private:
  struct CharacterDraw {
    std::vector<SkinnedMeshId> skins;
    Eigen::Vector3f color = Eigen::Vector3f::Ones();
    std::array<std::vector<Eigen::Vector3d>, 2> trail;  // by Hand, oldest first
  };
  void DrawHands(SceneRun& run, int character);
  void DrawContacts(SceneRun& run, int character);
  void DrawHud(const SceneRun& run, Image* image) const;

  Renderer* renderer_;
  SceneViewOptions options_;
  std::vector<CharacterDraw> characters_;
  struct ObstacleDraw {
    MeshId mesh;  // mesh obstacles
    int index = 0;
  };
  std::vector<ObstacleDraw> meshes_;
  struct BodyDraw {
    MeshId mesh;  // in the body's frame; spheres and capsules two-toned, so that they are seen to roll
    Eigen::Vector3f color = Eigen::Vector3f::Ones();
  };
  std::vector<BodyDraw> bodies_;  // by Scene::bodies
  void AddBodies(const Scene& scene);
  void DrawBodies(const SceneRun& run);
  size_t trail_points_ = 60;
  std::vector<Eigen::Vector3d> path_;  // scratch
  std::vector<Contact> contacts_;      // scratch
  std::vector<Eigen::Isometry3d> bones_;  // scratch
  int last_contacts_ = 0;
  double last_query_seconds_ = 0;
};

}  // namespace reach::cli
