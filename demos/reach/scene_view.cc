#include "scene_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "reach/engine/default_character.h"
#include "reach/render/mesh.h"

namespace reach::cli {
namespace {

constexpr uint32_t kHandColor[2] = {0xe04a3a, 0x3a7ae0};   // right, left
constexpr uint32_t kPathColor[2] = {0xf0a0a0, 0xa0c0f0};
constexpr uint32_t kTrailColor = 0xe8a020;
constexpr uint32_t kOrbitColor = 0x20b0c0;
constexpr uint32_t kContactColor = 0xff1818;
constexpr uint32_t kSkinColor = 0xd8c8b4;
constexpr uint32_t kObstacleColor = 0xb4aca0;
constexpr uint32_t kSolidColor = 0x8c7a66;
constexpr uint32_t kBodyColor[3] = {0x8c7a66, 0x4f86c6, 0xd9823b};  // by MotionType

// The body-part capsules as a skin: the built-in character's look, and the
// fallback when an imported mesh cannot be drawn.
SkinnedMeshData PartSkin(const SceneCharacter& c) {
  const Skeleton& skeleton = c.setup.character->skeleton();
  std::vector<BodyPartDesc> parts = c.setup.parts;
  if (parts.empty()) {
    std::vector<Eigen::Isometry3d> rest;
    for (const Transform& t : skeleton.rest_model()) rest.push_back(t.ToIsometry());
    parts = FitCapsulesFromSkeleton(skeleton.parents(), rest, skeleton.names());
  }
  return MakeBodyPartSkin(skeleton, parts);
}

SkinnedMeshData ImportedSkin(const SkinnedMesh& m) {
  SkinnedMeshData d;
  d.mesh.positions = m.vertices;
  if (m.normals.size() == m.vertices.size()) d.mesh.normals = m.normals;
  d.mesh.indices = m.indices;
  d.mesh.double_sided = true;  // winding as the file has it
  d.influences = m.influences;
  d.bind_model = m.bind_model;
  return d;
}

Eigen::Vector3d ToWorld(const Transform& model_to_world, const Eigen::Vector3d& p_ms) {
  return model_to_world * p_ms;
}

// A body's shape as a mesh in its frame. Round shapes get a darker half
// (x < 0), so that a rolling ball is seen to turn.
MeshData BodyMesh(const SceneBody& b) {
  const BodyShape& shape = b.desc.shape;
  MeshData m;
  switch (shape.kind) {
    case BodyShapeKind::kBox: m = MakeBoxMesh(shape.half_extents); break;
    case BodyShapeKind::kSphere: m = MakeSphereMesh(shape.radius); break;
    case BodyShapeKind::kCapsule:
      m = MakeCapsuleMesh(Eigen::Vector3d(0, 0, -shape.half_length),
                          Eigen::Vector3d(0, 0, shape.half_length), shape.radius);
      break;
    case BodyShapeKind::kHull:
      // LoadScene checked the volume: HullMesh cannot fail here.
      if (!HullMesh(shape.points, &m.positions, &m.indices)) m = MakeBoxMesh(Eigen::Vector3d::Constant(0.01));
      m.double_sided = false;
      break;
    case BodyShapeKind::kMesh:
      m.positions = shape.points;
      m.indices = shape.indices;
      m.double_sided = true;  // imported: winding unknown
      break;
  }
  if (shape.kind == BodyShapeKind::kSphere || shape.kind == BodyShapeKind::kCapsule) {
    m.colors.clear();
    for (const Eigen::Vector3d& p : m.positions) {
      m.colors.push_back(p.x() < 0 ? Eigen::Vector3f::Constant(0.55f) : Eigen::Vector3f::Ones());
    }
  }
  return m;
}

const char* ShortStatus(LimbStatus status) {
  switch (status) {
    case LimbStatus::kReached: return "reached";
    case LimbStatus::kUnreachableFar: return "too far";
    case LimbStatus::kUnreachableNear: return "too near";
    case LimbStatus::kDegenerate: return "degenerate";
    case LimbStatus::kJointLimit: return "joint limit";
    case LimbStatus::kCollision: return "collision";
    case LimbStatus::kCatchingUp: return "catching up";
    case LimbStatus::kInvalidInput: return "invalid";
  }
  return "?";
}

}  // namespace

std::vector<std::vector<SkinnedMesh>> ExportedSkins(const Scene& scene) {
  std::vector<std::vector<SkinnedMesh>> out;
  for (const SceneCharacter& c : scene.characters) {
    bool drawable = !c.meshes.empty();
    for (const SkinnedMesh& m : c.meshes) drawable = drawable && Validate(ImportedSkin(m)).empty();
    if (drawable) {
      out.push_back(c.meshes);
      continue;
    }
    SkinnedMeshData parts = PartSkin(c);
    if (parts.mesh.normals.size() != parts.mesh.positions.size()) ComputeSmoothNormals(&parts.mesh);
    SkinnedMesh m;
    m.name = "body";
    m.vertices = std::move(parts.mesh.positions);
    m.normals = std::move(parts.mesh.normals);
    m.indices = std::move(parts.mesh.indices);
    m.influences = std::move(parts.influences);
    m.bind_model = std::move(parts.bind_model);
    MeshMaterial material;
    material.name = "body";
    const Eigen::Vector3f srgb = BodyPartColor("body");
    for (int k = 0; k < 3; ++k) material.base_color[k] = std::pow(static_cast<double>(srgb[k]), 2.2);
    m.material = material;
    out.push_back({std::move(m)});
  }
  return out;
}

std::vector<GltfProp> ExportedProps(const Scene& scene) {
  std::vector<GltfProp> out;
  for (const SceneObstacle& o : scene.obstacles) {
    MeshData mesh;
    const Eigen::Isometry3d pose = o.pose_ws;
    uint32_t color = kSolidColor;
    switch (o.kind) {
      case ObstacleDesc::Kind::kBox: mesh = MakeBoxMesh(o.half_extents); break;
      case ObstacleDesc::Kind::kSphere: mesh = MakeSphereMesh(o.radius); break;
      case ObstacleDesc::Kind::kCapsule:
        mesh = MakeCapsuleMesh(Eigen::Vector3d(0, 0, -o.half_length), Eigen::Vector3d(0, 0, o.half_length), o.radius);
        break;
      case ObstacleDesc::Kind::kMesh:
        if (!o.mesh) continue;
        mesh.positions = o.mesh->vertices;
        mesh.indices = o.mesh->indices;
        color = kObstacleColor;
        break;
    }
    GltfProp prop;
    prop.name = o.name;
    for (const Eigen::Vector3d& v : mesh.positions) prop.vertices.push_back(pose * v);
    for (const Eigen::Vector3d& n : mesh.normals) prop.normals.push_back(pose.linear() * n);
    prop.indices = std::move(mesh.indices);
    const Eigen::Vector3f srgb = Rgb(color);
    for (int k = 0; k < 3; ++k) prop.base_color[k] = std::pow(static_cast<double>(srgb[k]), 2.2);
    out.push_back(std::move(prop));
  }
  // The physics bodies: a static one where it is, the others moved by the
  // sink to where the run had them at every frame (GltfProp::body).
  for (size_t i = 0; i < scene.bodies.size(); ++i) {
    const SceneBody& b = scene.bodies[i];
    const MeshData mesh = BodyMesh(b);
    const bool fixed = b.desc.motion == MotionType::kStatic;
    const Eigen::Isometry3d pose = fixed ? b.desc.pose_ws : Eigen::Isometry3d::Identity();
    GltfProp prop;
    prop.name = b.name;
    for (const Eigen::Vector3d& v : mesh.positions) prop.vertices.push_back(pose * v);
    for (const Eigen::Vector3d& n : mesh.normals) prop.normals.push_back(pose.linear() * n);
    prop.indices = mesh.indices;
    const Eigen::Vector3f srgb = Rgb(kBodyColor[static_cast<int>(b.desc.motion)]);
    for (int k = 0; k < 3; ++k) prop.base_color[k] = std::pow(static_cast<double>(srgb[k]), 2.2);
    if (!fixed) prop.body = static_cast<int>(i);
    out.push_back(std::move(prop));
  }
  return out;
}

Camera SceneCamera(const Scene& scene) {
  Camera camera;
  camera.eye = scene.camera.eye;
  camera.target = scene.camera.target;
  camera.up = scene.camera.up;
  camera.fov_y = ToRadians(scene.camera.fov, scene.desc.angles);
  return camera;
}

void CharacterBounds(const SceneRun& run, int character, Eigen::Vector3d* lo_ws,
                     Eigen::Vector3d* hi_ws) {
  const CharacterComponent* cc = run.world().Get<CharacterComponent>(run.entity(character));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  if (cc == nullptr) {
    *lo_ws = *hi_ws = Eigen::Vector3d::Zero();
    return;
  }
  const SceneCharacter& sc = run.scene().characters[static_cast<size_t>(character)];
  bool any_vertex = false;
  std::vector<Eigen::Vector3d> skinned;
  for (const SkinnedMesh& m : sc.meshes) {
    // The renderer's skinning, on the CPU.
    SkinPositions(ImportedSkin(m), cc->pose.model, cc->model_to_world.ToIsometry(), &skinned);
    for (const Eigen::Vector3d& p : skinned) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      any_vertex = true;
    }
  }
  if (!any_vertex) {
    // Capsule skins: each body part's segment grown by its radius, hulls by
    // their points (MakeBodyPartSkin draws a hull as the box around them,
    // whose corners may stick out further: the box of the box is taken).
    for (const BodyPartDesc& part : sc.setup.parts) {
      if (part.bone < 0 || part.bone >= static_cast<int>(cc->pose.model.size())) continue;
      const Transform bone_ws = cc->model_to_world * cc->pose.model[static_cast<size_t>(part.bone)];
      if (part.shape == PartShape::kCapsule) {
        for (const Eigen::Vector3d& p : {part.a, part.b}) {
          lo = lo.cwiseMin(bone_ws * p - Eigen::Vector3d::Constant(part.radius));
          hi = hi.cwiseMax(bone_ws * p + Eigen::Vector3d::Constant(part.radius));
        }
      } else if (!part.hull_points.empty()) {
        Eigen::Vector3d plo = part.hull_points.front(), phi = plo;
        for (const Eigen::Vector3d& p : part.hull_points) {
          plo = plo.cwiseMin(p);
          phi = phi.cwiseMax(p);
        }
        for (int k = 0; k < 8; ++k) {
          const Eigen::Vector3d corner((k & 1) ? phi.x() : plo.x(), (k & 2) ? phi.y() : plo.y(),
                                       (k & 4) ? phi.z() : plo.z());
          lo = lo.cwiseMin(bone_ws * corner);
          hi = hi.cwiseMax(bone_ws * corner);
        }
      }
    }
    for (const Transform& t : cc->pose.model) {
      const Eigen::Vector3d p = ToWorld(cc->model_to_world, t.translation);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  *lo_ws = lo;
  *hi_ws = hi;
}

SceneView::SceneView(Renderer* renderer, const Scene& scene, const SceneViewOptions& options)
    : renderer_(renderer), options_(options) {
  const double fps = scene.output.fps > 0 ? scene.output.fps : 30;
  trail_points_ = static_cast<size_t>(std::max(2.0, std::ceil(options.trail_seconds * fps)));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const SceneCharacter& c : scene.characters) {
    CharacterDraw draw;
    bool imported = false;
    for (const SkinnedMesh& m : c.meshes) {
      const SkinnedMeshData data = ImportedSkin(m);
      const std::string problem = Validate(data);
      if (!problem.empty()) {
        std::cerr << "reach: " << c.name << ": mesh '" << m.name
                  << "' cannot be drawn (" << problem << "); showing its collision parts\n";
        imported = false;
        draw.skins.clear();
        break;
      }
      draw.skins.push_back(renderer_->AddSkinnedMesh(data));
      imported = true;
    }
    if (!imported) {
      draw.skins.push_back(renderer_->AddSkinnedMesh(PartSkin(c)));
      draw.color = Eigen::Vector3f::Ones();  // the parts carry their colours
    } else {
      draw.color = Rgb(kSkinColor);
    }
    characters_.push_back(std::move(draw));
    const Eigen::Vector3d at = c.setup.model_to_world.translation;
    lo = lo.cwiseMin(at);
    hi = hi.cwiseMax(at);
  }
  double floor_height = 0;
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    const SceneObstacle& o = scene.obstacles[i];
    if (o.kind != ObstacleDesc::Kind::kMesh || !o.mesh) continue;
    MeshData mesh;
    mesh.positions = o.mesh->vertices;
    mesh.indices = o.mesh->indices;
    mesh.double_sided = true;  // imported: winding unknown
    meshes_.push_back({renderer_->AddMesh(mesh), static_cast<int>(i)});
    double min_y = 1e300;
    for (const Eigen::Vector3d& v : o.mesh->vertices) min_y = std::min(min_y, (o.pose_ws * v).y());
    // A mesh with its own floor at y = 0: keep the checker floor below it.
    if (std::abs(min_y) < 0.01) floor_height = std::min(floor_height, min_y - 0.003);
  }
  AddBodies(scene);
  if (scene.characters.empty()) lo = hi = Eigen::Vector3d::Zero();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  Lighting lighting;
  lighting.shadow_centre = Eigen::Vector3d(centre.x(), 0.9, centre.z());
  lighting.shadow_radius = std::max(2.2, 0.5 * (hi - lo).norm() + 1.4);
  renderer_->SetLighting(lighting);
  FloorStyle floor;
  floor.height = floor_height;
  floor.centre = Eigen::Vector2d(centre.x(), centre.z());
  renderer_->SetFloor(floor);
  contacts_.resize(32);
}

void SceneView::AddBodies(const Scene& scene) {
  for (const SceneBody& b : scene.bodies) {
    BodyDraw draw;
    draw.mesh = renderer_->AddMesh(BodyMesh(b));
    draw.color = Rgb(kBodyColor[static_cast<int>(b.desc.motion)]);
    bodies_.push_back(draw);
  }
}

void SceneView::DrawBodies(const SceneRun& run) {
  const PhysicsWorld* physics = run.physics();
  if (physics == nullptr) return;
  for (size_t i = 0; i < bodies_.size(); ++i) {
    BodyState state;
    if (physics->GetState(run.body(static_cast<int>(i)), &state) != PhysicsStatus::kOk) continue;
    // Its colour by its motion now: a held (kinematic) body turns blue.
    const Eigen::Vector3f color =
        state.motion == run.scene().bodies[i].desc.motion ? bodies_[i].color
                                                           : Rgb(kBodyColor[static_cast<int>(state.motion)]);
    renderer_->DrawMesh(bodies_[i].mesh, state.pose_ws, color);
  }
}

void SceneView::Observe(const SceneRun& run) {
  for (size_t c = 0; c < characters_.size(); ++c) {
    for (int h = 0; h < 2; ++h) {
      std::vector<Eigen::Vector3d>& trail = characters_[c].trail[static_cast<size_t>(h)];
      const std::optional<LimbEnd> end =
          GetHandWorld(run.world(), run.entity(static_cast<int>(c)), static_cast<Hand>(h));
      if (!end) continue;
      if (trail.size() >= trail_points_) trail.erase(trail.begin());
      trail.push_back(end->effector);
    }
  }
}

void SceneView::DrawHands(SceneRun& run, int character) {
  const Entity e = run.entity(character);
  const CharacterComponent* cc = run.world().Get<CharacterComponent>(e);
  if (cc == nullptr) return;
  Renderer& r = *renderer_;
  for (int h = 0; h < 2; ++h) {
    const std::optional<HandGoal> hand = GetHandGoal(run.world(), e, static_cast<Hand>(h));
    const std::vector<Eigen::Vector3d>& trail = characters_[static_cast<size_t>(character)].trail[static_cast<size_t>(h)];
    if (options_.trails && trail.size() >= 2) {
      r.DrawPolyline(trail, 0.006, Style(Rgb(kTrailColor)).Shadow(false));
    }
    if (!hand || !hand->active) continue;
    if (options_.targets) {
      const Eigen::Vector3d target = hand->target.position_ws;
      r.DrawCross(target, 0.09, 0.009, Style(Rgb(kHandColor[h])).Lit(false).XRay().Shadow(false));
      r.DrawSphere(target, 0.018, Style(Rgb(kHandColor[h])).XRay().Shadow(false));
      // The planned straight path of the current motion (world space, as
      // the engine plans it).
      path_.clear();
      HandState state;
      if (const ReachMotion* motion = GetReachMotion(run.world(), e, static_cast<Hand>(h))) {
        const double t0 = motion->start_time(), t1 = motion->end_time();
        for (int i = 0; i <= 24; ++i) {
          if (motion->Evaluate(t0 + (t1 - t0) * i / 24.0, &state) != ReachMotionStatus::kOk) break;
          path_.push_back(state.position);
        }
      }
      if (path_.size() >= 2) r.DrawPolyline(path_, 0.003, Style(Rgb(kPathColor[h])).XRay().Shadow(false));
      if (hand->valid) {
        r.DrawSphere(hand->position_ws, 0.012, Style(Rgb(kHandColor[h])).Lit(false).Shadow(false));
      }
    }
    if (options_.orbits) {
      // The elbow's orbit circle (paper Fig. 3): centre on the shoulder-wrist
      // axis, radius from the triangle of the two segments; the elbow marks
      // the swivel chosen.
      const LimbAdapter& arm = cc->character->limb(ArmOf(static_cast<Hand>(h)));
      const Eigen::Vector3d s = ToWorld(cc->model_to_world, cc->pose.model[static_cast<size_t>(arm.base)].translation);
      const Eigen::Vector3d m = ToWorld(cc->model_to_world, cc->pose.model[static_cast<size_t>(arm.mid)].translation);
      const Eigen::Vector3d w = ToWorld(cc->model_to_world, cc->pose.model[static_cast<size_t>(arm.end)].translation);
      const double d = (w - s).norm(), u = (m - s).norm(), l = (w - m).norm();
      if (d > 1e-6) {
        const Eigen::Vector3d n = (w - s) / d;
        const double a = (u * u - l * l + d * d) / (2 * d);
        const double radius2 = u * u - a * a;
        if (radius2 > 1e-8) {
          const Eigen::Vector3d centre = s + a * n;
          const Style orbit = Style(Rgb(kOrbitColor)).XRay().Shadow(false).Lit(false);
          r.DrawCircle(centre, n, std::sqrt(radius2), 0.0035, orbit);
          r.DrawCylinder(centre, m, 0.003, orbit);
          r.DrawSphere(m, 0.016, orbit);
        }
      }
    }
  }
}

void SceneView::DrawContacts(SceneRun& run, int character) {
  const Entity e = run.entity(character);
  const CharacterComponent* cc = run.world().Get<CharacterComponent>(e);
  const ReachSettings* settings = GetReachSettings(run.world(), e);
  const CharacterBodyId body = GetCollisionBody(run.world(), e);
  if (cc == nullptr || settings == nullptr || !body.valid()) return;
  bones_.resize(cc->pose.model.size());
  for (size_t j = 0; j < bones_.size(); ++j) bones_[j] = cc->pose.model[j].ToIsometry();
  CollisionWorld& collision = run.collision();
  if (collision.SetBoneTransforms(body, cc->model_to_world.ToIsometry(), bones_) !=
      CollisionStatus::kOk) {
    return;
  }
  QueryOptions query;
  query.clearance = settings->clearance;
  const auto start = std::chrono::steady_clock::now();
  const CollisionReport report = collision.QueryBody(body, contacts_, query);
  last_query_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (report.status != CollisionStatus::kOk) return;
  for (int i = 0; i < report.contact_count; ++i) {
    const Contact& c = contacts_[static_cast<size_t>(i)];
    const Style style = Style(Rgb(kContactColor)).Lit(false).XRay().Shadow(false);
    renderer_->DrawSphere(c.point_ws, 0.022, style);
    renderer_->DrawArrow(c.point_ws, c.point_ws + 0.08 * c.normal_ws, 0.005, style);
  }
  last_contacts_ += report.contact_count;
}

void SceneView::DrawHud(const SceneRun& run, Image* image) const {
  const int scale = std::max(1, image->width / 480);
  char line[160];
  std::snprintf(line, sizeof line, "%s  t %.2f s", run.scene().desc.name.c_str(), run.time());
  DrawText(image, 4 * scale, 4 * scale, line, 0xffffff, scale);
  int y = 4 * scale + 10 * scale;
  for (size_t c = 0; c < characters_.size(); ++c) {
    const ReachOutcome* o = GetOutcome(run.world(), run.entity(static_cast<int>(c)));
    if (o == nullptr) continue;
    std::string text = run.scene().characters[c].name + ":";
    for (int h = 0; h < 2; ++h) {
      const LimbOutcome& arm = o->arms[static_cast<size_t>(h)];
      if (!arm.active) continue;
      text += h == 0 ? " right " : " left ";
      text += ShortStatus(arm.status);
    }
    if (o->body_collides) text += " body collides";
    const uint32_t color = o->status == LimbStatus::kReached ? 0xc8f0c8 : 0xffb0a0;
    DrawText(image, 4 * scale, y, text, color, scale);
    y += 10 * scale;
  }
}

FrameStats SceneView::Render(SceneRun& run, const Camera& camera, Image* image) {
  Renderer& r = *renderer_;
  last_contacts_ = 0;
  last_query_seconds_ = 0;
  r.BeginFrame(camera);
  const Scene& scene = run.scene();
  for (size_t c = 0; c < characters_.size() && options_.characters; ++c) {
    const CharacterComponent* cc = run.world().Get<CharacterComponent>(run.entity(static_cast<int>(c)));
    if (cc == nullptr) continue;
    for (SkinnedMeshId skin : characters_[c].skins) {
      r.DrawSkinnedMesh(skin, cc->model_to_world.ToIsometry(), cc->pose.model, characters_[c].color);
    }
  }
  for (const ObstacleDraw& m : meshes_) {
    r.DrawMesh(m.mesh, scene.obstacles[static_cast<size_t>(m.index)].pose_ws, Rgb(kObstacleColor));
  }
  for (const SceneObstacle& o : scene.obstacles) {
    switch (o.kind) {
      case ObstacleDesc::Kind::kBox: r.DrawBox(o.pose_ws, o.half_extents, Rgb(kSolidColor)); break;
      case ObstacleDesc::Kind::kSphere: r.DrawSphere(o.pose_ws.translation(), o.radius, Rgb(kSolidColor)); break;
      case ObstacleDesc::Kind::kCapsule: {
        const Eigen::Vector3d axis = o.pose_ws.linear().col(2) * o.half_length;
        r.DrawCapsule(o.pose_ws.translation() - axis, o.pose_ws.translation() + axis, o.radius,
                      Rgb(kSolidColor));
        break;
      }
      case ObstacleDesc::Kind::kMesh: break;  // uploaded: drawn above
    }
  }
  DrawBodies(run);
  for (size_t c = 0; c < characters_.size(); ++c) {
    DrawHands(run, static_cast<int>(c));
    if (options_.contacts) DrawContacts(run, static_cast<int>(c));
  }
  const FrameStats stats = r.EndFrame(image);
  if (options_.hud) DrawHud(run, image);
  return stats;
}

}  // namespace reach::cli
