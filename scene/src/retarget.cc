#include "reach/scene/retarget.h"

#include <algorithm>

#include "reach/scene/limb_guess.h"
#include "reach/scene/load_error.h"

namespace reach {
namespace {

constexpr std::string_view kTranslationSuffix = ".translation";
const char* const kSpineRoles[] = {"spine_01", "spine_02", "spine_03"};

int RoleJoint(const std::map<std::string, int>& roles, const std::string& role) {
  const auto it = roles.find(role);
  return it == roles.end() ? -1 : it->second;
}

double Distance(const Skeleton& s, int a, int b) {
  return (s.rest_model(a).translation - s.rest_model(b).translation).norm();
}

// Shares of a chain by bone length (even when the bones have no length).
std::vector<RoleShare> ByLength(const std::vector<int>& joints, const std::vector<double>& lengths) {
  double total = 0;
  for (const double l : lengths) total += l;
  std::vector<RoleShare> shares;
  for (size_t i = 0; i < joints.size(); ++i)
    shares.push_back({joints[i], total > 1e-9 ? lengths[i] / total : 1.0 / static_cast<double>(joints.size())});
  return shares;
}

// Where the chest's bone ends: the start of the chain to the head, else the
// middle of the upper arms.
Eigen::Vector3d ChestBoneEnd(const Skeleton& s, const std::map<std::string, int>& roles, int chest) {
  for (const char* r : {"neck", "head"}) {
    const int j = RoleJoint(roles, r);
    if (j >= 0) return s.rest_model(j).translation;
  }
  const int a = RoleJoint(roles, "upperarm_r"), b = RoleJoint(roles, "upperarm_l");
  if (a >= 0 && b >= 0) return 0.5 * (s.rest_model(a).translation + s.rest_model(b).translation);
  return s.rest_model(chest).translation;
}

void SpreadSpine(const Skeleton& s, const std::map<std::string, int>& roles, const std::set<std::string>& aliased,
                 RoleTargets* out) {
  const int pelvis = RoleJoint(roles, "pelvis"), chest = RoleJoint(roles, "spine_03");
  if (pelvis < 0 || chest < 0) return;
  out->spine = SpineJoints(s, pelvis, chest);
  for (size_t i = 0; i < out->spine.size(); ++i) {
    const bool last = i + 1 == out->spine.size();
    out->spine_lengths.push_back(last ? (ChestBoneEnd(s, roles, chest) - s.rest_model(chest).translation).norm()
                                      : Distance(s, out->spine[i], out->spine[i + 1]));
  }
  std::set<int> distinct;
  bool any_aliased = false;
  std::vector<int> named;
  for (const char* r : kSpineRoles) {
    const int j = RoleJoint(roles, r);
    if (j >= 0) distinct.insert(j), named.push_back(j);
    any_aliased = any_aliased || aliased.count(r) != 0;
  }
  out->spine_one_to_one = distinct.size() == 3 && named.size() == 3 && (any_aliased || named == out->spine);
  for (const char* r : kSpineRoles) {
    if (out->spine_one_to_one) {
      out->roles[r] = {{RoleJoint(roles, r), 1.0}};
    } else {
      out->roles[r] = ByLength(out->spine, out->spine_lengths);
    }
  }
}

void SpreadNeck(const Skeleton& s, const std::map<std::string, int>& roles, const std::set<std::string>& aliased,
                RoleTargets* out) {
  const int head = RoleJoint(roles, "head"), chest = RoleJoint(roles, "spine_03");
  if (head < 0) return;
  out->roles["head"] = {{head, 1.0}};
  if (aliased.count("neck") != 0) {
    out->roles["neck"] = {{RoleJoint(roles, "neck"), 1.0}};
    return;
  }
  for (int j = s.parent(head); j >= 0 && j != chest; j = s.parent(j)) out->neck.insert(out->neck.begin(), j);
  if (out->neck.empty()) {
    out->roles["neck"] = {{head, 1.0}};
    return;
  }
  std::vector<double> lengths;
  for (size_t i = 0; i < out->neck.size(); ++i)
    lengths.push_back(Distance(s, out->neck[i], i + 1 < out->neck.size() ? out->neck[i + 1] : head));
  out->roles["neck"] = ByLength(out->neck, lengths);
}

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string RoleNames(const RoleTargets& t) {
  std::string s;
  for (const auto& [role, shares] : t.roles) s += (s.empty() ? "" : ", ") + role;
  return s.empty() ? "(none)" : s;
}

// The skeleton joints (and shares) a layout name reaches; direct: it names
// a joint (or a joint's translation) itself.
std::vector<std::pair<std::string, double>> Targets(const std::string& name, const Skeleton& s,
                                                    const RoleTargets& t, bool* direct, bool* known) {
  *direct = s.Find(name) >= 0;
  *known = true;
  if (*direct) return {{name, 1.0}};
  if (EndsWith(name, kTranslationSuffix)) {
    const std::string base = name.substr(0, name.size() - kTranslationSuffix.size());
    bool base_direct = false;
    const auto base_targets = Targets(base, s, t, &base_direct, known);
    *direct = base_direct;
    if (base_targets.empty()) return {};
    // A translation moves one joint: the role's first (its own joint).
    return {{base_targets.front().first + std::string(kTranslationSuffix), 1.0}};
  }
  const auto it = t.roles.find(name);
  if (it == t.roles.end()) {
    *known = false;
    return {};
  }
  std::vector<std::pair<std::string, double>> out;
  for (const RoleShare& r : it->second)
    if (r.joint >= 0) out.emplace_back(s.name(r.joint), r.share);
  return out;
}

// One posture's joint values shared out onto the retargeted layout.
std::vector<JointValuesDesc> ShareValues(const std::vector<JointValuesDesc>& values,
                                         const std::map<std::string, std::vector<std::pair<std::string, double>>>& to,
                                         const std::vector<LayoutJointDesc>& layout) {
  std::map<std::string, JointValuesDesc> sum;
  for (const JointValuesDesc& v : values) {
    const auto it = to.find(v.joint);
    if (it == to.end()) continue;
    for (const auto& [joint, share] : it->second) {
      JointValuesDesc& out = sum[joint];
      if (out.joint.empty()) {
        out.joint = joint;
        out.values.assign(v.values.size(), 0.0);
        out.where = v.where;
      }
      for (size_t k = 0; k < v.values.size() && k < out.values.size(); ++k) out.values[k] += share * v.values[k];
    }
  }
  std::vector<JointValuesDesc> out;
  for (const LayoutJointDesc& j : layout) {
    const auto it = sum.find(j.name);
    if (it != sum.end()) out.push_back(std::move(it->second));
  }
  return out;
}

}  // namespace

RoleTargets RetargetRoles(const Skeleton& skeleton, const std::map<std::string, int>& roles,
                          const std::set<std::string>& aliased) {
  RoleTargets out;
  for (const auto& [role, joint] : roles) out.roles[role] = {{joint, 1.0}};
  SpreadSpine(skeleton, roles, aliased, &out);
  SpreadNeck(skeleton, roles, aliased, &out);
  for (const char* clavicle : {"clavicle_r", "clavicle_l"})
    if (roles.count(clavicle) == 0) out.roles[clavicle] = {};
  return out;
}

BehaviorDesc RetargetBehavior(const BehaviorDesc& behavior, const Skeleton& skeleton, const RoleTargets& targets,
                              const std::string& who) {
  BehaviorDesc out = behavior;
  out.layout.clear();
  std::map<std::string, std::vector<std::pair<std::string, double>>> to;  // layout name -> joints
  std::map<std::string, std::pair<bool, const LayoutJointDesc*>> claimed;  // joint -> (direct, by)
  for (const LayoutJointDesc& j : behavior.layout) {
    bool direct = false, known = false;
    std::vector<std::pair<std::string, double>> joints = Targets(j.name, skeleton, targets, &direct, &known);
    if (!known)
      ThrowAt(j.where, "behavior joint '" + j.name + "' is neither a joint of " + who +
                           " nor a role it has (roles: " + RoleNames(targets) + ")");
    if (j.type == JointType::kRootTranslation && !joints.empty() && !EndsWith(joints.front().first, kTranslationSuffix))
      joints.front().first += kTranslationSuffix;
    for (const auto& [joint, share] : joints) {
      const auto it = claimed.find(joint);
      if (it == claimed.end()) {
        claimed.emplace(joint, std::pair{direct, &j});
        out.layout.push_back({joint, j.type, j.where});
        continue;
      }
      const LayoutJointDesc& other = *it->second.second;
      if (direct || it->second.first)
        ThrowAt(j.where, "behavior joint '" + j.name + "' names the same skeleton joint (" + joint +
                             ") as another joint of the <layout> ('" + other.name + "')");
      if (other.type != j.type)
        ThrowAt(j.where, "behavior joint '" + j.name + "' is " + ToString(j.type) + " but shares joint " + joint +
                             " with '" + other.name + "', which is " + ToString(other.type));
    }
    to[j.name] = std::move(joints);
  }
  out.neutral = ShareValues(behavior.neutral, to, out.layout);
  for (FrameKeyDesc& k : out.frame_keys) k.joints = ShareValues(k.joints, to, out.layout);
  for (BehaviorKeyDesc& k : out.keys) k.joints = ShareValues(k.joints, to, out.layout);
  return out;
}

}  // namespace reach
