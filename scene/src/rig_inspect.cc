// reach inspect's report (rig_inspect.h), one section per function.
#include "reach/scene/rig_inspect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "reach/engine/character.h"
#include "reach/engine/pose.h"
#include "reach/engine/stance.h"
#include "reach/ik/math.h"
#include "reach/scene/asset_import.h"
#include "reach/scene/limb_guess.h"
#include "reach/scene/retarget.h"

namespace reach {
namespace {

using Eigen::Vector3d;

std::string Fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  std::string s = text;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0.00"
  return s;
}

std::string Degrees(double rad) { return Fixed(ToDeg(rad), 0) + " deg"; }

struct Rig {
  ImportedCharacter imported;
  std::array<LimbJoints, 4> limbs{};
  std::map<std::string, int> roles;
  RoleTargets targets;
  std::shared_ptr<const Character> character;  // when the limbs make one
  std::string character_error;
};

const LimbKind kKinds[] = {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg, LimbKind::kLeftLeg};

void Summary(const std::string& path, const Rig& rig, std::ostream& out) {
  const ImportedCharacter& c = rig.imported;
  size_t triangles = 0;
  for (const SkinnedMesh& m : c.meshes) triangles += m.indices.size() / 3;
  out << std::filesystem::path(path).filename().string() << ": " << c.skeleton->joint_count() << " joints, "
      << c.meshes.size() << (c.meshes.size() == 1 ? " skinned mesh" : " skinned meshes") << " (" << triangles
      << " triangles), ";
  if (c.frames.empty()) {
    out << "no animation\n";
  } else {
    out << "an animation of " << c.frames.size() << " frames"
        << (c.frame_time > 0 ? " at " + Fixed(1 / c.frame_time, 1) + " fps" : "") << '\n';
  }
}

// The rest pose's extent along each model axis: skinned vertices, else joints.
Vector3d Extent(const ImportedCharacter& c) {
  Vector3d lo = Vector3d::Constant(1e300), hi = -lo;
  for (const SkinnedMesh& m : c.meshes)
    for (const Vector3d& v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  if (c.meshes.empty())
    for (const Transform& t : c.skeleton->rest_model()) lo = lo.cwiseMin(t.translation), hi = hi.cwiseMax(t.translation);
  return (hi - lo).cwiseMax(0.0);
}

// The axis from the feet to the chest (0 x, 1 y, 2 z) and its sign, when
// the limbs are found; else the axis the figure is tallest along.
std::pair<int, double> UpGuess(const Rig& rig, const Vector3d& extent, std::string* why) {
  const Skeleton& s = *rig.imported.skeleton;
  const auto chest = rig.roles.find("spine_03");
  if (rig.limbs[2].found() && rig.limbs[3].found() && chest != rig.roles.end()) {
    const Vector3d v = s.rest_model(chest->second).translation -
                       0.5 * (s.rest_model(rig.limbs[2].end).translation + s.rest_model(rig.limbs[3].end).translation);
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(v[k]) > std::abs(v[axis])) axis = k;
    *why = "the chest is above the ankles along " + std::string(v[axis] < 0 ? "-" : "+") + "xyz"[axis];
    return {axis, v[axis] < 0 ? -1.0 : 1.0};
  }
  int tall = 0;
  for (int k = 1; k < 3; ++k)
    if (extent[k] > extent[tall]) tall = k;
  *why = std::string("the figure is tallest along ") + "xyz"[tall] + ", with no legs and chest to go by";
  return {tall, 1.0};
}

// The up axis, and the unit that makes the figure a standing human (about
// 1.7 m to the top of a skin, 1.5 m from the ankles to the head joint).
void SizeAndUp(const Rig& rig, const RigInspectOptions& o, std::ostream& out) {
  const Vector3d extent = Extent(rig.imported);
  out << "size: " << Fixed(extent.x(), 3) << " x " << Fixed(extent.y(), 3) << " x " << Fixed(extent.z(), 3)
      << " along x, y, z, in m at scale " << o.scale << " (up " << ToString(o.up) << ", "
      << (rig.imported.meshes.empty() ? "joints" : "skinned vertices") << " of the rest pose)\n";
  std::string why;
  const auto [axis, sign] = UpGuess(rig, extent, &why);
  if (axis == 1 && sign > 0) {
    out << "up: " << ToString(o.up) << " as given (" << why << ")\n";
  } else if (axis == 2 && sign > 0) {
    out << "up: set up=\"" << (o.up == UpAxis::kY ? "z" : "y") << "\" (" << why << ")\n";
  } else {
    out << "up: " << why << ": turn the figure upright in the authoring tool (ReachIK takes +y or +z up)\n";
  }
  struct Unit {
    const char* name;
    double metres;
  };
  const Unit units[] = {{"metres", 1},          {"centimetres", 0.01},           {"millimetres", 0.001},
                        {"inches", 0.0254},     {"CMU units (1/0.45 inch)", 0.0254 / 0.45}, {"feet", 0.3048},
                        {"decimetres", 0.1}};
  const double file_units = extent[axis] / o.scale;
  const double human = rig.imported.meshes.empty() ? 1.5 : 1.7;
  auto off = [&](const Unit& u) { return std::abs(std::log(file_units * u.metres / human)); };
  const Unit* best = &units[0];
  for (const Unit& u : units)
    if (off(u) < off(*best)) best = &u;
  out << "scale: " << Fixed(file_units, 3) << " file units tall (along " << "xyz"[axis] << "); as " << best->name
      << " that is " << Fixed(file_units * best->metres, 2) << " m: scale=\"" << best->metres << "\""
      << (std::abs(best->metres - o.scale) < 1e-12 * best->metres ? " (as given)" : "") << '\n';
}

std::string Tags(const Rig& rig, int joint) {
  std::string tags;
  for (const LimbKind kind : kKinds) {
    const LimbJoints& l = rig.limbs[static_cast<size_t>(kind)];
    const char* role = joint == l.base ? "base" : joint == l.mid ? "mid" : joint == l.end ? "end" : nullptr;
    if (role != nullptr) tags += std::string(tags.empty() ? "" : ", ") + ToString(kind) + " " + role;
  }
  for (const auto& [role, j] : rig.roles)
    if (j == joint) tags += (tags.empty() ? "" : ", ") + role;
  return tags;
}

void Tree(const Rig& rig, std::ostream& out) {
  const Skeleton& s = *rig.imported.skeleton;
  out << "\nskeleton (joint, its offset from its parent in m at the scale given, limbs and roles guessed):\n";
  for (int j = 0; j < s.joint_count(); ++j) {
    int depth = 0;
    for (int p = s.parent(j); p >= 0; p = s.parent(p)) ++depth;
    std::string line = std::string(static_cast<size_t>(2 + 2 * depth), ' ') + s.name(j);
    if (s.parent(j) >= 0) line += "  " + Fixed(s.rest_local(j).translation.norm(), 3) + " m";
    const std::string tags = Tags(rig, j);
    if (!tags.empty()) line += "  [" + tags + "]";
    out << line << '\n';
  }
}

void Limbs(const Rig& rig, std::ostream& out) {
  const Skeleton& s = *rig.imported.skeleton;
  out << "\nlimbs (from joint names: a side word, then the part, best-ranked words first):\n";
  for (const LimbKind kind : kKinds) {
    std::string name = ToString(kind);
    name.resize(10, ' ');
    out << "  " << name << ExplainLimbGuess(s, kind) << '\n';
  }
}

std::string Shares(const Skeleton& s, const std::vector<RoleShare>& shares) {
  std::string text;
  for (const RoleShare& r : shares)
    text += (text.empty() ? "" : ", ") + s.name(r.joint) + (shares.size() > 1 ? " " + Fixed(100 * r.share, 0) + "%" : "");
  return text.empty() ? "nothing (dropped)" : text;
}

void Roles(const Rig& rig, std::ostream& out) {
  const Skeleton& s = *rig.imported.skeleton;
  out << "\nroles (the names behaviors use):\n";
  const std::pair<const char*, const char*> why[] = {
      {"pelvis", "the lowest common ancestor of the thighs and the chest"},
      {"spine_03", "the chest: the lowest common ancestor of the upper arms"},
      {"spine_01", "the first spine joint above the pelvis"},
      {"spine_02", "the middle spine joint"},
      {"clavicle_r", "the right upper arm's parent"},
      {"clavicle_l", "the left upper arm's parent"},
      {"neck", "the chest's child toward the head"},
      {"head", "the first joint named head on the way up, or its chain's end"}};
  for (const auto& [role, reason] : why) {
    const auto it = rig.roles.find(role);
    std::string name = role;
    name.resize(11, ' ');
    out << "  " << name << (it == rig.roles.end() ? "(none)" : s.name(it->second) + ": " + reason) << '\n';
  }
  if (rig.targets.spine.empty()) return;
  out << "behaviors' values on this rig (retargeting):\n";
  std::string spine;
  for (size_t i = 0; i < rig.targets.spine.size(); ++i)
    spine += (i == 0 ? "" : ", ") + s.name(rig.targets.spine[i]) + " " + Fixed(rig.targets.spine_lengths[i], 3) + " m";
  out << "  spine of " << rig.targets.spine.size() << (rig.targets.spine.size() == 1 ? " joint (" : " joints (") << spine
      << "): spine_01..03 " << (rig.targets.spine_one_to_one ? "one to one" : "spread by bone length") << '\n';
  for (const char* role : {"spine_01", "spine_02", "spine_03", "neck", "head", "clavicle_r", "clavicle_l"}) {
    const auto it = rig.targets.roles.find(role);
    if (it == rig.targets.roles.end()) continue;
    std::string name = role;
    name.resize(11, ' ');
    out << "  " << name << "-> " << Shares(s, it->second) << '\n';
  }
}

std::string StanceLine(const Stance& st) {
  return std::string("arms ") + ToString(st.arms) + " (" + Degrees(st.arm_raise[0]) + ", " + Degrees(st.arm_raise[1]) +
         " from hanging down), legs " + (st.legs_apart ? "apart" : "under the hips") + " (" +
         Degrees(st.leg_spread[0]) + ", " + Degrees(st.leg_spread[1]) + " out)";
}

void Stances(const Rig& rig, std::ostream& out) {
  out << "\nstance:\n";
  if (!rig.character) {
    out << "  (no character: " << rig.character_error << ")\n";
    return;
  }
  const Character& ch = *rig.character;
  Pose rest = MakeRestPose(ch.skeleton());
  UpdateModel(ch.skeleton(), &rest);
  const Stance at_rest = MeasureStance(ch, rest);
  out << "  rest pose: " << StanceLine(at_rest) << '\n';
  if (!rig.imported.frames.empty()) {
    Pose first = rest;
    first.local = rig.imported.frames.front();
    UpdateModel(ch.skeleton(), &first);
    out << "  frame 0:   " << StanceLine(MeasureStance(ch, first)) << '\n';
  }
  const bool legs = LimbsToRelax(at_rest)[LimbKind::kRightLeg];
  out << "  the default initial posture (relax=\"auto\") is the rest pose with the arms relaxed"
      << (legs ? " and the legs under the hips" : "") << "; relax=\"always\" relaxes "
      << (legs ? "the same" : "the legs too") << ", relax=\"never\" keeps the pose\n";
}

void Xml(const std::string& path, const Rig& rig, const RigInspectOptions& o, std::ostream& out) {
  const Skeleton& s = *rig.imported.skeleton;
  out << "\nto fix a wrong guess, in the scene (each line overrides one guess):\n";
  out << "  <character name=\"" << std::filesystem::path(path).stem().string() << "\" asset=\"" << path << "\"";
  if (o.scale != 1) out << " scale=\"" << o.scale << "\"";
  if (o.up != UpAxis::kY) out << " up=\"" << ToString(o.up) << "\"";
  if (o.forward != Vector3d::UnitZ())
    out << " forward=\"" << o.forward.x() << " " << o.forward.y() << " " << o.forward.z() << "\"";
  out << ">\n";
  for (const LimbKind kind : kKinds) {
    const LimbJoints& l = rig.limbs[static_cast<size_t>(kind)];
    if (l.found()) {
      out << "    <limb kind=\"" << ToString(kind) << "\" base=\"" << s.name(l.base) << "\" mid=\"" << s.name(l.mid)
          << "\" end=\"" << s.name(l.end) << "\"/>\n";
    } else {
      out << "    <!-- <limb kind=\"" << ToString(kind) << "\" base=\"?\" mid=\"?\" end=\"?\"/>: three joints in a chain -->\n";
    }
  }
  for (const auto& [role, joint] : rig.roles) {
    bool limb = false;
    for (const LimbKind kind : kKinds)
      for (const char* name : LimbRoleNames(kind)) limb = limb || role == name;
    if (!limb) out << "    <alias role=\"" << role << "\" joint=\"" << s.name(joint) << "\"/>\n";
  }
  out << "  </character>\n";
}

}  // namespace

std::string InspectRig(const std::string& path, const RigInspectOptions& options) {
  Rig rig;
  ImportOptions io;
  io.scale = options.scale;
  io.up = options.up;
  rig.imported = ImportCharacter(path, io);
  const Skeleton& s = *rig.imported.skeleton;
  rig.limbs = GuessLimbs(s);
  rig.roles = GuessRoles(s, rig.limbs);
  rig.targets = RetargetRoles(s, rig.roles);
  bool all = true;
  for (const LimbJoints& l : rig.limbs) all = all && l.found();
  if (all) {
    CharacterDef def;
    for (const LimbKind kind : kKinds) {
      const LimbJoints& l = rig.limbs[static_cast<size_t>(kind)];
      LimbDef& d = def.limbs[static_cast<size_t>(kind)];
      d.base = s.name(l.base);
      d.mid = s.name(l.mid);
      d.end = s.name(l.end);
    }
    def.forward = options.forward.normalized();
    try {
      rig.character = std::make_shared<const Character>(rig.imported.skeleton, def);
    } catch (const std::invalid_argument& e) {
      rig.character_error = e.what();
    }
  } else {
    rig.character_error = "a limb was not found";
  }
  std::ostringstream out;
  Summary(path, rig, out);
  SizeAndUp(rig, options, out);
  if (all) {
    // forward = left x up, left from the right hip to the left one.
    const Vector3d left = s.rest_model(rig.limbs[3].base).translation - s.rest_model(rig.limbs[2].base).translation;
    Vector3d forward = left.cross(Vector3d::UnitY());
    forward.y() = 0;
    if (forward.norm() > 1e-9) {
      forward.normalize();
      const bool as_given = forward.dot(options.forward.normalized()) > std::cos(Deg(30));
      out << "forward: " << Fixed(forward.x(), 2) << " " << Fixed(forward.y(), 2) << " " << Fixed(forward.z(), 2)
          << " (the left hip's side x up)" << (as_given ? ", as given" : ": set forward=\"...\" to it") << '\n';
    }
  }
  Tree(rig, out);
  Limbs(rig, out);
  Roles(rig, out);
  Stances(rig, out);
  Xml(path, rig, options, out);
  return out.str();
}

}  // namespace reach
