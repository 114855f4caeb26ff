// SceneDesc -> Scene: assets imported, names checked against skeletons,
// behaviors and postures built, obstacles and tasks resolved.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <tuple>

#include "reach/engine/default_character.h"
#include "reach/engine/stance.h"
#include "reach/ik/math.h"
#include "reach/ik/swivel_search.h"
#include "reach/scene/limb_guess.h"
#include "reach/scene/retarget.h"
#include "reach/scene/scene.h"
#include "reach/scene/scene_limits.h"
#include "xml_util.h"

namespace reach {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr std::string_view kTranslationSuffix = ".translation";

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

Quaterniond ToQuaternion(const RotationDesc& r, AngleUnit unit) {
  switch (r.kind) {
    case RotationDesc::Kind::kIdentity: return Quaterniond::Identity();
    case RotationDesc::Kind::kEuler: {
      const Vector3d e(ToRadians(r.euler.x(), unit), ToRadians(r.euler.y(), unit),
                       ToRadians(r.euler.z(), unit));
      return (Eigen::AngleAxisd(e.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(e.y(), Vector3d::UnitY()) *
              Eigen::AngleAxisd(e.x(), Vector3d::UnitX()))
          .normalized();
    }
    case RotationDesc::Kind::kQuaternion:
      return Quaterniond(r.quaternion[0], r.quaternion[1], r.quaternion[2], r.quaternion[3]).normalized();
  }
  return Quaterniond::Identity();
}

Transform ToTransform(const TransformDesc& t, AngleUnit unit) {
  return {t.position, ToQuaternion(t.rotation, unit)};
}

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

// A number for a message: ten significant digits, so that 119.99999999999999 reads 120.
std::string Rounded(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

std::string JointList(const Skeleton& sk) {
  std::string s = "its " + std::to_string(sk.joint_count()) + " joints: ";
  for (int j = 0; j < sk.joint_count(); ++j) s += (j == 0 ? "" : ", ") + sk.name(j);
  return s;
}

std::string RoleList(const std::map<std::string, int>& roles) {
  std::string s;
  for (const auto& [role, joint] : roles) s += (s.empty() ? "" : ", ") + role;
  return s.empty() ? "(none)" : s;
}

// Values of one posture joint converted to the posture's units (rad, m).
std::vector<double> ToPostureValues(JointType type, const std::vector<double>& values, AngleUnit unit) {
  std::vector<double> out = values;
  if (type != JointType::kRootTranslation)
    for (double& v : out) v = ToRadians(v, unit);
  return out;
}

// Makes frame `frame` the rest of the skeleton's roots, standing at the
// model origin (the frame's horizontal root offset taken out of every
// frame): root translations of postures and behaviors are then relative to
// that frame, not to the file's rest pose (a BVH's T-pose at the origin).
void RerootAtFrame(ImportedCharacter* c, int frame) {
  const Skeleton& s = *c->skeleton;
  std::vector<JointDef> defs(static_cast<size_t>(s.joint_count()));
  for (int j = 0; j < s.joint_count(); ++j) {
    JointDef& d = defs[static_cast<size_t>(j)];
    d.name = s.name(j);
    d.parent = s.parent(j);
    d.rest = s.rest_local(j);
    if (d.parent >= 0) continue;
    d.rest = c->frames[static_cast<size_t>(frame)][static_cast<size_t>(j)];
    const Vector3d horizontal(d.rest.translation.x(), 0, d.rest.translation.z());
    d.rest.translation -= horizontal;
    for (std::vector<Transform>& f : c->frames) f[static_cast<size_t>(j)].translation -= horizontal;
  }
  c->skeleton = std::make_shared<const Skeleton>(std::move(defs));
}

class Builder {
 public:
  Builder(const SceneDesc& desc, const std::string& file, const XmlReadOptions& options)
      : desc_(desc), file_(file), options_(options), start_(std::chrono::steady_clock::now()) {
    variables_ = DefaultVariables(file);
    for (const auto& [k, v] : options.variables) variables_[k] = v;
    // As the reader defines them (xml_read.cc), for descriptions made in code.
    std::map<std::string, int> depths;
    for (const VariableDesc& v : desc.variables) {
      int depth = 0;
      variables_[v.name] = xml::ExpandVariables(v.value, variables_, depths, v.where, &depth);
      if (depth > kMaxVariableDepth)
        ThrowAt(v.where, "<variable> '" + v.name + "' is defined through " + std::to_string(depth) +
                             " levels of variables; at most " + std::to_string(kMaxVariableDepth));
      depths[v.name] = depth;
    }
  }

  Scene Build() {
    Scene scene;
    scene.file = file_;
    scene.desc = desc_;
    if (static_cast<int>(desc_.characters.size()) > kMaxCharacters)
      ThrowAt(desc_.characters[static_cast<size_t>(kMaxCharacters)].where,
              "a scene has at most " + std::to_string(kMaxCharacters) + " characters; this is one more");
    for (const CharacterDesc& c : desc_.characters) scene.characters.push_back(BuildCharacter(c));
    int64_t triangles = 0;
    for (const ObstacleDesc& o : desc_.obstacles) {
      scene.obstacles.push_back(BuildObstacle(o));
      if (!scene.obstacles.back().mesh) continue;
      triangles += scene.obstacles.back().mesh->triangle_count();
      if (triangles > kMaxSceneTriangles)
        ThrowAt(o.where, "<mesh>: the scene's meshes have " + std::to_string(triangles) +
                             " triangles with this one; at most " + std::to_string(kMaxSceneTriangles));
    }
    scene.triangle_count = static_cast<int>(triangles);
    for (const BodyDesc& b : desc_.bodies) scene.bodies.push_back(BuildBody(b));
    if (desc_.physics || !desc_.bodies.empty()) scene.physics = BuildPhysics(desc_.physics.value_or(PhysicsDesc{}));
    scene.camera = desc_.camera.value_or(CameraDesc{});
    if (!desc_.camera && desc_.angles == AngleUnit::kRadians) scene.camera.fov = Deg(scene.camera.fov);
    scene.output = desc_.output;
    BuildTasks(&scene);
    scene.warnings = std::move(warnings_);
    return scene;
  }

 private:
  std::string Path(const std::string& raw, const SourceLocation& where, const char* what) {
    const std::string resolved = Resolve(raw, where);
    const std::string problem = xml::FileProblem(resolved);
    if (!problem.empty()) ThrowAt(where, std::string(what) + ": " + problem);
    return resolved;
  }
  std::string Resolve(const std::string& raw, const SourceLocation& where) const {
    return ResolvePath(ExpandVariables(raw, variables_, where), file_);
  }

  // Runs f; a LoadError of another file (a behavior file the scene names)
  // gets the scene line that includes it.
  template <typename F>
  auto Included(const SourceLocation& ref, F&& f) {
    try {
      return f();
    } catch (const LoadError& e) {
      if (e.file() == file_ || e.message().find("(included from ") != std::string::npos) throw;
      throw LoadError(e.file(), e.line(),
                      e.message() + " (included from " + ref.file + ":" + std::to_string(ref.line) + ")");
    }
  }

  // --- Characters ---

  // A LoadError at `where` once the build has taken max_load_seconds.
  void CheckTime(const SourceLocation& where, const char* what) {
    if (!(options_.max_load_seconds > 0)) return;
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (spent <= options_.max_load_seconds) return;
    ThrowAt(where, std::string(what) + ": the scene has taken " + Rounded(spent) + " s to load by here (" +
                       std::to_string(imports_) + " assets read); the load stops at " +
                       Rounded(options_.max_load_seconds) + " s");
  }

  SceneCharacter BuildCharacter(const CharacterDesc& c) {
    CheckTime(c.where, "<character>");
    SceneCharacter out;
    out.name = c.name;
    const AngleUnit unit = desc_.angles;
    asset_ = c.asset;
    std::shared_ptr<const Skeleton> skeleton;
    CharacterDef def;
    bool builtin = c.asset == kBuiltinDefaultCharacter;
    if (!builtin && !c.fallback.empty()) {
      const std::string path = Resolve(c.asset, c.where);
      const std::string problem = xml::FileProblem(path);
      builtin = !problem.empty();
      if (builtin)
        warnings_.push_back(c.where.file + ":" + std::to_string(c.where.line) + ": character " + Quoted(c.name) +
                            ": <character> 'asset': " + problem + "; the built-in character (fallback=\"" +
                            c.fallback + "\") runs instead");
    }
    if (builtin) {
      out.asset = kBuiltinDefaultCharacter;
      asset_ = out.asset;
      skeleton = MakeDefaultSkeleton();
      def = DefaultCharacterDef();
    } else {
      out.asset = Path(c.asset, c.where, "<character> 'asset'");
      asset_ = out.asset;
      ImportOptions io;
      io.scale = c.scale;
      io.up = c.up;
      io.ground = c.ground;
      const bool from_frame = c.initial.from == InitialPostureDesc::From::kFrame;
      if (from_frame) io.ground_frame = c.initial.frame;
      try {
        ImportedCharacter imported = Import(out.asset, io);
        if (from_frame && c.initial.frame < static_cast<int>(imported.frames.size()))
          RerootAtFrame(&imported, c.initial.frame);
        skeleton = imported.skeleton;
        out.meshes = std::move(imported.meshes);
        out.frames = std::move(imported.frames);
        out.frame_time = imported.frame_time;
      } catch (const LoadError& e) {
        ThrowAt(c.where, "<character> 'asset': " + std::string(e.what()));
      }
      def.up = Vector3d::UnitY();
      def.forward = c.forward.normalized();
      BuildLimbs(c, out.asset, *skeleton, &def);
    }
    const Skeleton& sk = *skeleton;
    std::shared_ptr<const Character> character;
    try {
      character = std::make_shared<const Character>(skeleton, def);
    } catch (const std::invalid_argument& e) {
      ThrowAt(c.where, "character '" + c.name + "': " + e.what() + (builtin ? "" : "; " + JointList(*skeleton)));
    }

    // Roles from the final limbs, then the aliases.
    std::array<LimbJoints, 4> limbs{};
    for (int k = 0; k < 4; ++k) {
      const LimbAdapter& l = character->limb(static_cast<LimbKind>(k));
      limbs[static_cast<size_t>(k)] = {l.base, l.mid, l.end};
    }
    out.roles = GuessRoles(sk, limbs);
    std::set<std::string> aliased;
    for (const JointAliasDesc& a : c.aliases) {
      const int j = sk.Find(a.joint);
      if (j < 0) ThrowAt(a.where, NotAJoint(a.joint, c, "<alias> 'joint'"));
      out.roles[a.role] = j;
      aliased.insert(a.role);
    }
    out.role_targets = RetargetRoles(sk, out.roles, aliased);

    CharacterSetup& setup = out.setup;
    setup.character = character;
    setup.model_to_world = ToTransform(c.placement, unit);
    setup.settings.right_weight = c.right_weight;
    BuildParts(c, *character, out.roles, builtin, out.meshes, &setup);
    setup.initial_pose = BuildInitialPose(c, *character, out, builtin);
    BuildBehaviors(c, *character, &out);
    return out;
  }

  std::string NotAJoint(const std::string& name, const CharacterDesc& c, const char* what) const {
    return std::string(what) + ": joint " + Quoted(name) + " is not in the skeleton of character " +
           Quoted(c.name) + " (" + asset_ + ")";
  }

  // An asset imported once per file and options: a scene of many characters
  // on one rig reads it once.
  ImportedCharacter Import(const std::string& path, const ImportOptions& io) {
    const auto key = std::tuple{path, io.scale, static_cast<int>(io.up), io.ground, io.ground_frame};
    auto it = characters_.find(key);
    if (it == characters_.end()) {
      ++imports_;
      it = characters_.emplace(key, ImportCharacter(path, io)).first;
    }
    return it->second;
  }

  void BuildLimbs(const CharacterDesc& c, const std::string& asset, const Skeleton& sk, CharacterDef* def) {
    std::array<bool, 4> given{};
    for (const LimbMapDesc& l : c.limbs) {
      LimbDef& d = def->limbs[static_cast<size_t>(l.kind)];
      for (const auto& [attr, name] : {std::pair{"base", &l.base}, std::pair{"mid", &l.mid},
                                       std::pair{"end", &l.end}}) {
        if (sk.Find(*name) < 0)
          ThrowAt(l.where, NotAJoint(*name, c, (std::string("<limb> '") + attr + "'").c_str()));
      }
      d.base = l.base;
      d.mid = l.mid;
      d.end = l.end;
      d.end_offset = l.end_offset.value_or(Vector3d::Zero());
      LimbLimits lim = DefaultLimits(l.kind);
      const AngleUnit u = desc_.angles;
      auto rad2 = [&](const Eigen::Vector2d& v) {
        return Vector2d(ToRadians(v.x(), u), ToRadians(v.y(), u));
      };
      if (l.limits.base_swing) lim.base_swing = {rad2(*l.limits.base_swing).x(), rad2(*l.limits.base_swing).y()};
      if (l.limits.base_twist) lim.base_twist = {rad2(*l.limits.base_twist).x(), rad2(*l.limits.base_twist).y()};
      if (l.limits.mid_flexion) lim.mid_flexion = {rad2(*l.limits.mid_flexion).x(), rad2(*l.limits.mid_flexion).y()};
      if (l.limits.mid_twist) lim.mid_twist = {rad2(*l.limits.mid_twist).x(), rad2(*l.limits.mid_twist).y()};
      if (l.limits.end_swing) lim.end_swing = {rad2(*l.limits.end_swing).x(), rad2(*l.limits.end_swing).y()};
      d.limits = lim;
      given[static_cast<size_t>(l.kind)] = true;
    }
    const std::array<LimbJoints, 4> guess = GuessLimbs(sk);
    for (int k = 0; k < 4; ++k) {
      if (given[static_cast<size_t>(k)]) continue;
      const LimbKind kind = static_cast<LimbKind>(k);
      const LimbJoints& g = guess[static_cast<size_t>(k)];
      if (!c.guess_limbs)
        ThrowAt(c.where, std::string("character ") + Quoted(c.name) + " needs <limb kind=\"" +
                             ToString(kind) + "\" base=... mid=... end=...> (guess-limbs is false)");
      if (!g.found())
        ThrowAt(c.where, std::string("cannot guess the ") + ToString(kind) + " of character " + Quoted(c.name) +
                             " from its joint names: " + ExplainLimbGuess(sk, kind) + ". Give it with <limb kind=\"" +
                             ToString(kind) + "\" base=... mid=... end=...>, three joints in a chain; " +
                             JointList(sk) + " (reach inspect " + asset + " prints its tree and guesses)");
      LimbDef& d = def->limbs[static_cast<size_t>(k)];
      d.base = sk.name(g.base);
      d.mid = sk.name(g.mid);
      d.end = sk.name(g.end);
    }
    // Hands reach with the palm centre unless the file says otherwise.
    for (const LimbKind arm : {LimbKind::kRightArm, LimbKind::kLeftArm}) {
      bool offset_given = false;
      for (const LimbMapDesc& l : c.limbs) offset_given = offset_given || (l.kind == arm && l.end_offset);
      LimbDef& d = def->limbs[static_cast<size_t>(arm)];
      if (!offset_given) d.end_offset = GuessPalmOffset(sk, sk.Find(d.end));
    }
  }

  int ResolveBone(const std::string& name, const Skeleton& sk, const std::map<std::string, int>& roles) {
    const int j = sk.Find(name);
    if (j >= 0) return j;
    const auto it = roles.find(name);
    return it == roles.end() ? -1 : it->second;
  }

  void BuildParts(const CharacterDesc& c, const Character& ch, const std::map<std::string, int>& roles,
                  bool builtin, const std::vector<SkinnedMesh>& meshes, CharacterSetup* setup) {
    const Skeleton& sk = ch.skeleton();
    const BodyPartsDesc& b = c.body_parts;
    std::vector<Eigen::Isometry3d> rest(static_cast<size_t>(sk.joint_count()));
    std::vector<std::string> names;
    for (int j = 0; j < sk.joint_count(); ++j) {
      rest[static_cast<size_t>(j)] = sk.rest_model(j).ToIsometry();
      names.push_back(sk.name(j));
    }
    std::vector<BodyPartDesc> parts;
    PartFit fit = b.fit;
    if (fit == PartFit::kDefault) fit = builtin ? PartFit::kDefault : PartFit::kSkeleton;
    // A fallback to the built-in character has no mesh: its own capsules.
    if (fit == PartFit::kMesh && builtin) fit = PartFit::kDefault;
    switch (fit) {
      case PartFit::kDefault: parts = DefaultBodyParts(sk); break;
      case PartFit::kSkeleton: parts = FitCapsulesFromSkeleton(sk.parents(), rest, names); break;
      case PartFit::kMesh: {
        if (meshes.empty())
          ThrowAt(b.where, "<body-parts fit=\"mesh\">: character " + Quoted(c.name) +
                               " has no skinned mesh; use fit=\"skeleton\"");
        // Vertices skinned into the rest pose (the bind pose may differ).
        std::vector<Vector3d> vertices;
        std::vector<VertexInfluences> influences;
        for (const SkinnedMesh& m : meshes)
          for (size_t v = 0; v < m.vertices.size(); ++v) {
            Vector3d p = Vector3d::Zero();
            const VertexInfluences& inf = m.influences[v];
            for (int k = 0; k < 4; ++k) {
              if (inf.bones[k] < 0 || inf.weights[k] <= 0) continue;
              const size_t bone = static_cast<size_t>(inf.bones[k]);
              p += inf.weights[k] * (sk.rest_model(inf.bones[k]) * (m.bind_model[bone].Inverse() * m.vertices[v]));
            }
            vertices.push_back(p);
            influences.push_back(inf);
          }
        MeshPartFit mf;
        mf.hulls = b.hulls;
        parts = FitPartsFromMesh(sk.parents(), rest, names, vertices, influences, mf);
        if (parts.empty()) ThrowAt(b.where, "<body-parts fit=\"mesh\">: no part could be fitted");
        break;
      }
      case PartFit::kNone: break;
    }
    const size_t fitted = parts.size();
    for (const PartDesc& p : b.parts) {
      for (size_t i = 0; i < fitted; ++i)
        if (parts[i].name == p.name)
          ThrowAt(p.where, "body part " + Quoted(p.name) + ": character " + Quoted(c.name) +
                               " already has a part of that name, fitted to its bone (fit=\"" +
                               ToString(fit) + "\" names parts after their bones); give it another name");
      BodyPartDesc d;
      d.name = p.name;
      d.bone = ResolveBone(p.bone, sk, roles);
      if (d.bone < 0) ThrowAt(p.where, NotAJoint(p.bone, c, "body part 'bone'"));
      d.shape = p.shape == PartDesc::Shape::kCapsule ? PartShape::kCapsule : PartShape::kHull;
      d.a = p.a;
      d.b = p.b;
      d.radius = p.radius;
      d.hull_points = p.points;
      parts.push_back(std::move(d));
    }
    if (parts.empty())
      ThrowAt(b.where, "<body-parts fit=\"none\"> needs at least one <capsule> or <hull>");
    if (static_cast<int>(parts.size()) > kMaxBodyParts)
      ThrowAt(b.where.line > 0 ? b.where : c.where,
              "character " + Quoted(c.name) + " has " + std::to_string(parts.size()) +
                  " body parts; at most " + std::to_string(kMaxBodyParts) +
                  " are allowed (fit fewer, or use fit=\"none\" and list them)");
    // A fallback to the built-in character drops the pairs naming the
    // asset's parts, as it drops the asset's mesh.
    const bool fell_back = builtin && c.asset != kBuiltinDefaultCharacter;
    for (const IgnoredPairDesc& pair : b.ignored) {
      bool known = true;
      for (const std::string* name : {&pair.a, &pair.b}) {
        if (std::any_of(parts.begin(), parts.end(),
                        [&](const BodyPartDesc& d) { return d.name == *name; }))
          continue;
        known = false;
        if (!fell_back)
          ThrowAt(pair.where, "<ignore>: character " + Quoted(c.name) + " has no body part " +
                                  Quoted(*name) + " (parts are named after their bones, or" +
                                  " as a <capsule> or <hull> names them)");
      }
      if (known) setup->filter.ignored_pairs.emplace_back(pair.a, pair.b);
    }
    setup->parts = std::move(parts);
    setup->filter.adjacent_hops = b.adjacent_hops;
    setup->filter.rest_clearance = b.rest_clearance;
  }

  Pose BuildInitialPose(const CharacterDesc& c, const Character& ch, const SceneCharacter& sc, bool builtin) {
    const InitialPostureDesc& ip = c.initial;
    const Skeleton& sk = ch.skeleton();
    const AngleUnit unit = desc_.angles;
    Pose pose;
    switch (ip.from) {
      case InitialPostureDesc::From::kDefault:
        pose = builtin ? MakeDefaultInitialPose(ch) : MakeRestPose(sk);
        break;
      case InitialPostureDesc::From::kRest: pose = MakeRestPose(sk); break;
      case InitialPostureDesc::From::kFrame:
        if (sc.frames.empty())
          ThrowAt(ip.where, "<initial-posture from=\"frame\">: " + sc.asset + " has no animation");
        if (ip.frame >= static_cast<int>(sc.frames.size()))
          ThrowAt(ip.where, "<initial-posture> 'frame' " + std::to_string(ip.frame) +
                                " is past the last frame (" + std::to_string(sc.frames.size() - 1) +
                                ") of " + sc.asset);
        pose = MakeRestPose(sk);
        pose.local = sc.frames[static_cast<size_t>(ip.frame)];
        break;
    }
    UpdateModel(sk, &pose);
    // The relaxed standing pose from it (stance.h), then the limbs and joints given.
    const InitialPostureDesc::Relax relax = ip.relax.value_or(
        ip.from == InitialPostureDesc::From::kDefault ? InitialPostureDesc::Relax::kAuto
                                                      : InitialPostureDesc::Relax::kNever);
    if (relax != InitialPostureDesc::Relax::kNever) {
      RelaxLimbs which =
          relax == InitialPostureDesc::Relax::kAlways ? RelaxLimbs{} : LimbsToRelax(MeasureStance(ch, pose));
      for (const LimbConfigDesc& l : ip.limbs) which[l.kind] = false;  // given: as given
      pose = RelaxedPose(ch, pose, which);
    }
    for (const LimbConfigDesc& l : ip.limbs) {
      LimbConfig v;
      for (int i = 0; i < 7; ++i) v[i] = ToRadians(l.values[i], unit);
      ApplyLimbConfig(ch, ch.limb(l.kind), v, &pose);
      UpdateModel(sk, &pose);
    }
    if (!ip.joints.empty()) {
      std::vector<JointSpec> specs;
      std::set<std::string> seen;
      for (const PostureJointDesc& j : ip.joints) {
        const std::string resolved = ResolveJointName(j.joint, sk, sc.roles);
        if (resolved.empty())
          ThrowAt(j.where, NotAJoint(j.joint, c, "<initial-posture> <joint> 'name'") +
                               " nor a role it has (roles: " + RoleList(sc.roles) + ")");
        if (!seen.insert(resolved).second)
          ThrowAt(j.where, "<initial-posture>: joint " + Quoted(j.joint) + " is set twice");
        if (j.type == JointType::kRootTranslation && !EndsWith(resolved, kTranslationSuffix))
          specs.push_back({resolved + std::string(kTranslationSuffix), j.type});
        else
          specs.push_back({resolved, j.type});
      }
      std::string error;
      std::shared_ptr<const PostureLayout> layout = PostureLayout::Create(specs, &error);
      if (!layout) ThrowAt(ip.where, "<initial-posture>: " + error);
      const PostureBinding binding(sc.setup.character, layout);
      Posture posture(layout);
      for (size_t i = 0; i < ip.joints.size(); ++i) {
        const std::vector<double> v = ToPostureValues(ip.joints[i].type, ip.joints[i].values, unit);
        posture.SetValues(static_cast<int>(i), v);
      }
      binding.Apply(posture, &pose);
      UpdateModel(sk, &pose);
    }
    return pose;
  }

  void BuildBehaviors(const CharacterDesc& c, const Character& ch, SceneCharacter* sc) {
    if (c.behaviors.empty()) return;
    const Skeleton& sk = ch.skeleton();
    // The union of the behaviors' joints, resolved: one layout for both hands.
    std::vector<JointSpec> specs;
    std::map<std::string, std::pair<JointType, SourceLocation>> types;
    ByHand<std::optional<BehaviorDesc>> descs;
    std::array<SourceLocation, 2> ref_where;
    // Right first, so that the layout does not depend on the order in the file.
    std::vector<const BehaviorRefDesc*> refs;
    for (const BehaviorRefDesc& r : c.behaviors)
      if (r.arm == LimbKind::kRightArm) refs.push_back(&r);
    for (const BehaviorRefDesc& r : c.behaviors)
      if (r.arm == LimbKind::kLeftArm) refs.push_back(&r);
    for (const BehaviorRefDesc* r : refs) {
      BehaviorDesc b;
      std::string source;
      if (r->inline_behavior) {
        b = *r->inline_behavior;
        source = "inline";
      } else {
        source = Path(r->file, r->where, "<behavior> 'file'");
        const XmlReadOptions o = options_;
        b = Included(r->where, [&] { return ReadBehaviorFile(source, o); });
      }
      if (r->mirror) b = MirrorBehavior(b);
      if (b.arm != r->arm)
        ThrowAt(r->where, std::string("behavior ") + Quoted(b.name) + " (" + source + ") is for the " +
                              ToString(b.arm) + "; to drive the " + ToString(r->arm) +
                              " with its mirror image, set mirror=\"" + (r->mirror ? "false" : "true") + "\"");
      std::set<std::string> own;
      Included(r->where, [&] {
      // Onto this rig's joints: roles become joints, spine and neck values
      // spread over the rig's chains (retarget.h).
      b = RetargetBehavior(b, sk, sc->role_targets, "character " + Quoted(c.name) + " (" + asset_ + ")");
      for (const LayoutJointDesc& j : b.layout) {
        const std::string& resolved = j.name;
        if (!own.insert(resolved).second)
          ThrowAt(j.where, "behavior joint " + Quoted(j.name) + " names the same skeleton joint (" +
                               resolved + ") as another joint of the <layout>");
        const auto it = types.find(resolved);
        if (it == types.end()) {
          types.emplace(resolved, std::pair{j.type, j.where});
          specs.push_back({resolved, j.type});
        } else if (it->second.first != j.type) {
          ThrowAt(j.where, "behavior joint " + Quoted(j.name) + " is " + ToString(j.type) +
                               " here but " + ToString(it->second.first) + " in the other arm's behavior (" +
                               it->second.second.file + ":" + std::to_string(it->second.second.line) + ")");
        }
      }
      });
      const Hand hand = r->arm == LimbKind::kRightArm ? Hand::kRight : Hand::kLeft;
      descs[hand] = std::move(b);
      ref_where[static_cast<size_t>(hand)] = r->where;
    }
    std::string error;
    std::shared_ptr<const PostureLayout> layout = PostureLayout::Create(specs, &error);
    if (!layout) ThrowAt(c.where, "behaviors of character " + Quoted(c.name) + ": " + error);
    try {
      PostureBinding check(sc->setup.character, layout);
    } catch (const std::invalid_argument& e) {
      ThrowAt(c.where, "behaviors of character " + Quoted(c.name) + ": " + e.what());
    }
    std::optional<WeightFunction> weight;
    for (int hand = 0; hand < 2; ++hand) {
      const std::optional<BehaviorDesc>& b = descs[static_cast<size_t>(hand)];
      if (!b) continue;
      sc->setup.behaviors[hand] =
          Included(ref_where[static_cast<size_t>(hand)], [&] { return BuildBehavior(*b, ch, sc->roles, layout); });
      // One f_weight per character; a defaults to the right arm's extension
      // (as the engine's), so mirrored behaviors agree on it.
      const WeightFunction w = BuildWeight(b->weight, ch, LimbKind::kRightArm);
      if (!IsValid(w)) ThrowAt(b->weight.where.line > 0 ? b->weight.where : b->where, "<weight>: invalid parameters");
      if (!weight) {
        weight = w;
      } else if (weight->kind != w.kind || weight->arm_length != w.arm_length || weight->k != w.k ||
                 weight->constant != w.constant) {
        ThrowAt(ref_where[static_cast<size_t>(hand)],
                "the two behaviors of character " + Quoted(c.name) +
                    " give different <weight> functions; a character has one f_weight");
      }
    }
    sc->setup.weight = weight;
    sc->behavior_descs = std::move(descs);
  }

  // --- Obstacles ---

  SceneObstacle BuildObstacle(const ObstacleDesc& o) {
    SceneObstacle s;
    s.kind = o.kind;
    s.name = o.name;
    s.pose_ws = ToTransform(o.pose, desc_.angles).ToIsometry();
    s.half_extents = o.half_extents;
    s.radius = o.radius;
    s.half_length = o.half_length;
    s.closed = o.closed;
    if (o.kind == ObstacleDesc::Kind::kMesh) s.mesh = LoadMesh(o.file, o.scale, o.up, o.where);
    return s;
  }

  // A <mesh> file's triangles, imported once per file, scale and up axis;
  // every vertex within range and at least one triangle of non-zero area
  // (CheckMesh).
  std::shared_ptr<const StaticMesh> LoadMesh(const std::string& file, double scale, UpAxis up,
                                             const SourceLocation& where) {
    const std::string path = Path(file, where, "<mesh> 'file'");
    ImportOptions io;
    io.scale = scale;
    io.up = up;
    const auto key = std::tuple{path, io.scale, static_cast<int>(io.up)};
    if (const auto cached = meshes_.find(key); cached != meshes_.end()) return cached->second;
    CheckTime(where, "<mesh>");
    ++imports_;
    std::shared_ptr<StaticMesh> mesh;
    try {
      mesh = std::make_shared<StaticMesh>(ImportStaticMesh(path, io));
    } catch (const LoadError& e) {
      ThrowAt(where, "<mesh> 'file': " + std::string(e.what()));
    }
    CheckMesh(*mesh, path, where);
    meshes_.emplace(key, mesh);
    return mesh;
  }

  // --- Bodies of the physics world ---

  static PhysicsSettings BuildPhysics(const PhysicsDesc& p) {
    PhysicsSettings s;
    s.gravity_ws = p.gravity;
    s.fixed_dt = 1.0 / p.rate;
    s.max_substeps = p.max_substeps;
    s.solver_iterations = p.solver_iterations;
    s.sleeping = p.sleeping;
    s.environment.friction = s.characters.friction = p.friction;
    s.environment.restitution = s.characters.restitution = p.restitution;
    return s;
  }

  SceneBody BuildBody(const BodyDesc& b) {
    const AngleUnit unit = desc_.angles;
    SceneBody s;
    s.name = b.name;
    s.line = b.where.line;
    s.ground = b.ground;
    PhysicsBodyDesc& d = s.desc;
    d.name = b.name;
    d.motion = b.motion;
    d.mass = b.mass.value_or(b.motion == MotionType::kDynamic ? 1.0 : 0.0);
    d.material = {b.friction, b.restitution, b.rolling_friction, b.linear_damping, b.angular_damping};
    d.pose_ws = ToTransform(b.pose, unit).ToIsometry();
    d.linear_velocity_ws = b.velocity;
    for (int i = 0; i < 3; ++i) d.angular_velocity_ws[i] = ToRadians(b.angular_velocity[i], unit);
    d.shape.kind = b.shape;
    d.shape.half_extents = b.half_extents;
    d.shape.radius = b.radius;
    d.shape.half_length = b.half_length;
    d.shape.points = b.points;
    if (b.shape == BodyShapeKind::kMesh) {
      s.mesh = LoadMesh(b.file, b.scale, b.up, b.shape_where);
      d.shape.points = s.mesh->vertices;
      d.shape.indices = s.mesh->indices;
    }
    for (const PathKeyDesc& k : b.path) d.path.push_back({k.time, ToTransform(k.pose, unit).ToIsometry()});
    d.path_end = b.path_end;
    const PhysicsStatus status = CheckBodyDesc(d);
    if (status == PhysicsStatus::kDegenerateShape && b.shape == BodyShapeKind::kHull)
      ThrowAt(b.shape_where, "<hull> 'points' of body '" + b.name +
                                 "' have no volume (all in one plane, or under 1 mm across along an axis)");
    if (status != PhysicsStatus::kOk)
      ThrowAt(b.where, "body '" + b.name + "': the physics world refuses it: " + ToString(status));
    return s;
  }

  // What the collision world takes: finite vertices within the world's
  // range, and some triangle of non-zero area (it drops the others).
  static void CheckMesh(const StaticMesh& mesh, const std::string& path, const SourceLocation& where) {
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
      const Vector3d& p = mesh.vertices[v];
      if (!p.allFinite() || !(p.cwiseAbs().maxCoeff() <= kMaxCoordinate))
        ThrowAt(where, "<mesh> 'file' " + path + ": vertex " + std::to_string(v) + " (" +
                           xml::FormatVector<3>(p) + ", after the scale) is not within +-" +
                           xml::FormatReadable(kMaxCoordinate) + " m");
    }
    int kept = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const Vector3d& a = mesh.vertices[static_cast<size_t>(mesh.indices[t])];
      const Vector3d& b = mesh.vertices[static_cast<size_t>(mesh.indices[t + 1])];
      const Vector3d& c = mesh.vertices[static_cast<size_t>(mesh.indices[t + 2])];
      kept += (b - a).cross(c - a).norm() > 0 ? 1 : 0;
    }
    if (kept == 0) ThrowAt(where, "<mesh> 'file' " + path + ": every triangle has zero area");
  }

  // --- Tasks ---

  void BuildTasks(Scene* scene) {
    double end = 0;
    SourceLocation last;  // the task that ends last
    std::string last_tag;
    std::map<std::pair<int, int>, Vector3d> last_target;
    for (const TaskDesc& t : desc_.tasks) {
      SceneTask s;
      s.line = t.where.line;
      s.character = 0;
      for (size_t i = 0; i < desc_.characters.size(); ++i)
        if (desc_.characters[i].name == t.character) s.character = static_cast<int>(i);
      const SceneCharacter& ch = scene->characters[static_cast<size_t>(s.character)];
      s.hand = t.hand == LimbKind::kLeftArm ? Hand::kLeft : Hand::kRight;
      s.kind = t.kind;
      for (size_t i = 0; i < desc_.bodies.size(); ++i)
        if (!t.body.empty() && desc_.bodies[i].name == t.body) s.body = static_cast<int>(i);
      const Transform& place = ch.setup.model_to_world;
      // A body's target stays in the body's frame (HandTarget::body).
      const bool local = t.space == TaskDesc::Space::kCharacter;
      s.target.position_ws = local ? Vector3d(place * t.position) : t.position;
      s.target.has_orientation = t.orientation.has_value();
      if (t.orientation) {
        const Quaterniond q = ToQuaternion(*t.orientation, desc_.angles);
        s.target.orientation_ws = local ? (place.rotation * q).normalized() : q;
      }
      s.target.animate = true;
      s.target.duration = t.duration.value_or(0);
      s.start = t.start;
      s.hold = t.hold;
      // The end of the run: a Fitts duration over the distance from the
      // hand's previous target (1 m for a first reach) when none is given;
      // a body's target where the body starts; a release has no motion.
      const Vector3d goal_ws =
          s.body >= 0 ? Vector3d(scene->bodies[static_cast<size_t>(s.body)].desc.pose_ws * t.position)
                      : s.target.position_ws;
      double duration = t.duration.value_or(0);
      if (!t.duration && t.kind != TaskDesc::Kind::kRelease) {
        const auto key = std::pair{s.character, static_cast<int>(s.hand)};
        const auto it = last_target.find(key);
        const double distance = it == last_target.end() ? 1.0 : (it->second - goal_ws).norm();
        // The character's law is checked above; a failure leaves 0 (no motion).
        static_cast<void>(FittsDuration(ch.setup.settings.fitts, distance, &duration));
      }
      if (t.kind != TaskDesc::Kind::kRelease) last_target[{s.character, static_cast<int>(s.hand)}] = goal_ws;
      const double task_end = t.start + duration + t.hold.value_or(0.5);
      if (task_end > end) {
        last = t.where;
        last_tag = t.kind == TaskDesc::Kind::kGrasp     ? "<grasp>"
                   : t.kind == TaskDesc::Kind::kPlace   ? "<place>"
                   : t.kind == TaskDesc::Kind::kRelease ? "<release>"
                                                        : "<reach>";
      }
      end = std::max(end, task_end);
      scene->tasks.push_back(s);
    }
    scene->end_time = desc_.output.duration.value_or(end);
    const RunSteps steps = CountRunSteps(*scene, scene->end_time);
    if (!steps.ok()) {
      if (desc_.output.duration) ThrowAt(desc_.output.where, "<output> 'duration': " + steps.error);
      ThrowAt(last, "the scene ends with this " + last_tag + " (start + duration + hold): " + steps.error);
    }
  }

  const SceneDesc& desc_;
  const std::string& file_;
  const XmlReadOptions& options_;
  std::map<std::string, std::string> variables_;
  std::vector<std::string> warnings_;
  std::string asset_;  // the character being built's asset, resolved, for messages
  std::map<std::tuple<std::string, double, int, bool, int>, ImportedCharacter> characters_;
  std::map<std::tuple<std::string, double, int>, std::shared_ptr<const StaticMesh>> meshes_;
  std::chrono::steady_clock::time_point start_;
  int imports_ = 0;  // asset files read (not from the caches)
};

}  // namespace

std::string ResolveJointName(const std::string& name, const Skeleton& skeleton,
                             const std::map<std::string, int>& roles) {
  if (skeleton.Find(name) >= 0) return name;
  const auto it = roles.find(name);
  if (it != roles.end()) return skeleton.name(it->second);
  if (EndsWith(name, kTranslationSuffix)) {
    const std::string base = name.substr(0, name.size() - kTranslationSuffix.size());
    const std::string resolved = ResolveJointName(base, skeleton, roles);
    if (!resolved.empty()) return resolved + std::string(kTranslationSuffix);
  }
  return {};
}

WeightFunction BuildWeight(const WeightDesc& desc, const Character& character, LimbKind arm) {
  WeightFunction w;
  w.kind = desc.kind;
  const Limb& limb = character.limb(arm).limb;
  w.arm_length = desc.arm_length.value_or(limb.upper + limb.lower + limb.end_offset.norm());
  w.k = desc.k;
  w.constant = desc.constant;
  return w;
}

std::shared_ptr<const BodyBehavior> BuildBehavior(const BehaviorDesc& desc, const Character& character,
                                                  const std::map<std::string, int>& roles,
                                                  std::shared_ptr<const PostureLayout> layout) {
  const Skeleton& sk = character.skeleton();
  const AngleUnit unit = desc.angles;
  // Layout index of each name the description uses.
  std::map<std::string, int> index;
  for (const LayoutJointDesc& j : desc.layout) {
    std::string resolved = ResolveJointName(j.name, sk, roles);
    if (j.type == JointType::kRootTranslation && !EndsWith(resolved, kTranslationSuffix))
      resolved += kTranslationSuffix;
    const int i = resolved.empty() ? -1 : layout->Find(resolved);
    if (i < 0 || layout->type(i) != j.type)
      ThrowAt(j.where, "behavior joint " + Quoted(j.name) + " is not in the character's behavior layout");
    index[j.name] = i;
  }
  auto set = [&](Posture* p, const JointValuesDesc& v) {
    const int i = index.at(v.joint);
    p->SetValues(i, ToPostureValues(layout->type(i), v.values, unit));
  };
  Posture neutral(layout);
  for (const LayoutJointDesc& j : desc.layout) {
    const int i = index.at(j.name);
    const std::vector<double> zeros(static_cast<size_t>(layout->size(i)), 0.0);
    neutral.SetValues(i, zeros);
  }
  for (const JointValuesDesc& v : desc.neutral) set(&neutral, v);

  const LimbKind arm = desc.arm;
  SwingEllipse range = character.limb(arm).limb.limits.base_swing;
  if (desc.range) range = {ToRadians(desc.range->x(), unit), ToRadians(desc.range->y(), unit)};
  SwivelSearch search = DefaultSearch(arm);
  const SearchDesc& s = desc.search;
  if (s.initial) search.initial = ToRadians(*s.initial, unit);
  if (s.min) search.min = ToRadians(*s.min, unit);
  if (s.max) search.max = ToRadians(*s.max, unit);
  if (s.step) search.step = ToRadians(*s.step, unit);
  if (s.growth) search.growth = ToRadians(*s.growth, unit);
  if (s.max_tests) search.max_tests = *s.max_tests;
  if (s.use_limit_intervals) search.use_limit_intervals = *s.use_limit_intervals;
  if (!(search.min <= search.initial && search.initial <= search.max))
    ThrowAt(s.where.line > 0 ? s.where : desc.where,
            "<search> needs min <= initial <= max once the arm's defaults fill what is not given "
            "(min " + Rounded(ToDeg(search.min)) + ", initial " + Rounded(ToDeg(search.initial)) +
                ", max " + Rounded(ToDeg(search.max)) + " degrees)");
  for (const double v : {search.min, search.initial, search.max}) {
    if (!(std::abs(v) <= kMaxSwivelParam))
      ThrowAt(s.where.line > 0 ? s.where : desc.where,
              "<search> swivels must lie within +-" + Rounded(kMaxSwivelParam) + " rad");
  }
  const double margin = desc.frame_margin ? ToRadians(*desc.frame_margin, unit) : Deg(20);
  auto behavior = std::make_shared<BodyBehavior>(range, neutral, search, margin);

  auto swivel_of = [&](const SwivelDesc& d) {
    return SwivelParams{ToRadians(d.initial, unit), ToRadians(d.min, unit), ToRadians(d.max, unit)};
  };
  for (const FrameKeyDesc& k : desc.frame_keys) {
    Posture p = neutral;
    for (const JointValuesDesc& v : k.joints) set(&p, v);
    const KeyId id = static_cast<KeyId>(k.corner);
    if (behavior->SetPosture(id, p) != BehaviorEditStatus::kOk)
      ThrowAt(k.where, "<frame-key>: the posture is not valid");
    if (k.swivel && behavior->SetSwivel(id, swivel_of(*k.swivel)) != BehaviorEditStatus::kOk)
      ThrowAt(k.swivel->where, "<swivel> values must lie within +-" + Rounded(kMaxSwivelParam) +
                                   " rad, min <= initial <= max");
  }
  const double hx = behavior->triangulation().half_x(), hy = behavior->triangulation().half_y();
  for (const BehaviorKeyDesc& k : desc.keys) {
    Posture p(layout);
    for (const JointValuesDesc& v : k.joints) set(&p, v);
    const Vector2d swing(ToRadians(k.swing.x(), unit), ToRadians(k.swing.y(), unit));
    const AddKeyResult r = k.swivel ? behavior->AddKey(swing, p, swivel_of(*k.swivel))
                                    : behavior->AddKey(swing, p);
    switch (r.status) {
      case BehaviorEditStatus::kOk: break;
      case BehaviorEditStatus::kOutsideFrame:
        ThrowAt(k.where, "<key> 'swing' (" + xml::FormatNumber(k.swing.x()) + ", " +
                             xml::FormatNumber(k.swing.y()) + ") lies outside the behavior's frame (|x| < " +
                             Rounded(unit == AngleUnit::kDegrees ? ToDeg(hx) : hx) + ", |y| < " +
                             Rounded(unit == AngleUnit::kDegrees ? ToDeg(hy) : hy) + " " + ToString(unit) +
                             ": the swing range plus the frame margin, the corners kept " +
                             Rounded(ToDeg(kPi - BodyBehavior::kMaxFrameCorner)) + " degrees from a swing of pi)");
      case BehaviorEditStatus::kDuplicate:
        ThrowAt(k.where, "<key> 'swing' repeats another key's swing");
      case BehaviorEditStatus::kInvalidInput:
        ThrowAt(k.where, std::string("<key>: ") + ToString(r.status) + " (joint values must lie within +-" +
                             Rounded(kMaxKeyValue) + ", <swivel> values within +-" +
                             Rounded(kMaxSwivelParam) + " rad)");
      default:
        ThrowAt(k.where, std::string("<key>: ") + ToString(r.status));
    }
  }
  return behavior;
}

BehaviorDesc DescribeBehavior(const BodyBehavior& behavior, LimbKind arm, AngleUnit unit,
                              const std::map<std::string, std::string>& roles,
                              const std::optional<WeightFunction>& weight) {
  auto angle = [&](double rad) { return unit == AngleUnit::kDegrees ? ToDeg(rad) : rad; };
  const PostureLayout& layout = *behavior.layout();
  std::vector<std::string> names;
  for (int j = 0; j < layout.joint_count(); ++j) {
    std::string name = layout.name(j);
    const bool translation = EndsWith(name, kTranslationSuffix);
    const std::string base = translation ? name.substr(0, name.size() - kTranslationSuffix.size()) : name;
    const auto it = roles.find(base);
    if (it != roles.end()) name = it->second + (translation ? std::string(kTranslationSuffix) : "");
    names.push_back(name);
  }
  auto values = [&](const Posture& p, int j) {
    JointValuesDesc v;
    v.joint = names[static_cast<size_t>(j)];
    for (const double x : p.values(j))
      v.values.push_back(layout.type(j) == JointType::kRootTranslation ? x : angle(x));
    return v;
  };
  auto swivel = [&](KeyId key) -> std::optional<SwivelDesc> {
    if (!behavior.HasSwivel(key)) return std::nullopt;
    const SwivelParams p = behavior.Swivel(key);
    return SwivelDesc{angle(p.initial), angle(p.min), angle(p.max), {}};
  };
  BehaviorDesc d;
  d.arm = arm;
  d.angles = unit;
  const SwingEllipse& r = behavior.valid_range();
  d.range = Vector2d(angle(r.rx), angle(r.ry));
  const double margin = behavior.frame_margin();
  if (std::abs(margin - Deg(20)) > 1e-12) d.frame_margin = angle(margin);
  if (weight) {
    d.weight.kind = weight->kind;
    if (weight->kind != WeightKind::kConstant) d.weight.arm_length = weight->arm_length;
    d.weight.k = weight->k;
    d.weight.constant = weight->constant;
  }
  const SwivelSearch& s = behavior.default_search();
  d.search.initial = angle(s.initial);
  d.search.min = angle(s.min);
  d.search.max = angle(s.max);
  d.search.step = angle(s.step);
  d.search.growth = angle(s.growth);
  d.search.max_tests = s.max_tests;
  d.search.use_limit_intervals = s.use_limit_intervals;
  for (int j = 0; j < layout.joint_count(); ++j)
    d.layout.push_back({names[static_cast<size_t>(j)], layout.type(j), {}});
  const Posture& neutral = behavior.neutral();
  for (int j = 0; j < layout.joint_count(); ++j)
    if (neutral.is_set(j)) d.neutral.push_back(values(neutral, j));
  for (const KeyId key : behavior.Keys()) {
    const Posture& p = behavior.KeyPosture(key);
    if (BodyBehavior::IsFrameKey(key)) {
      FrameKeyDesc f;
      f.corner = static_cast<int>(key);
      for (int j = 0; j < layout.joint_count(); ++j) {
        if (!p.is_set(j)) continue;
        bool same = neutral.is_set(j);
        for (int k = 0; same && k < layout.size(j); ++k) same = p.values(j)[k] == neutral.values(j)[k];
        if (!same) f.joints.push_back(values(p, j));
      }
      f.swivel = swivel(key);
      if (!f.joints.empty() || f.swivel) d.frame_keys.push_back(std::move(f));
      continue;
    }
    BehaviorKeyDesc k;
    const Vector2d sw = behavior.Swing(key);
    k.swing = Vector2d(angle(sw.x()), angle(sw.y()));
    for (int j = 0; j < layout.joint_count(); ++j)
      if (p.is_set(j)) k.joints.push_back(values(p, j));
    k.swivel = swivel(key);
    d.keys.push_back(std::move(k));
  }
  return d;
}

Scene BuildScene(const SceneDesc& desc, const std::string& file, const XmlReadOptions& options) {
  Builder builder(desc, file, options);
  return builder.Build();
}

Scene LoadScene(const std::string& path, const XmlReadOptions& options) {
  const SceneDesc desc = ReadSceneFile(path, options);
  return BuildScene(desc, path, options);
}

}  // namespace reach
