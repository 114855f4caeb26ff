#include "reach/scene/limb_guess.h"

#include <algorithm>
#include <cctype>
#include <limits>

namespace reach {
namespace {

struct Word {
  size_t begin = 0, end = 0;  // span in the name
  std::string lower;
};

bool IsSeparator(char c) { return c == ' ' || c == '_' || c == '.' || c == ':' || c == '-'; }
bool IsUpper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool IsLower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Splits on separators, digit runs and camelCase ("LHipJoint" -> L Hip Joint,
// "ForeArm" -> Fore Arm).
std::vector<Word> SplitWords(std::string_view name) {
  std::vector<Word> words;
  size_t i = 0;
  while (i < name.size()) {
    if (IsSeparator(name[i])) {
      ++i;
      continue;
    }
    size_t j = i + 1;
    if (IsDigit(name[i])) {
      while (j < name.size() && IsDigit(name[j])) ++j;
    } else {
      while (j < name.size() && !IsSeparator(name[j]) && !IsDigit(name[j])) {
        const char prev = name[j - 1], c = name[j];
        if (IsLower(prev) && IsUpper(c)) break;  // fooBar
        if (IsUpper(prev) && IsUpper(c) && j + 1 < name.size() && IsLower(name[j + 1]))
          break;  // LHip: the last capital starts the next word
        ++j;
      }
    }
    Word w{i, j, {}};
    for (size_t k = i; k < j; ++k)
      w.lower += static_cast<char>(std::tolower(static_cast<unsigned char>(name[k])));
    words.push_back(std::move(w));
    i = j;
  }
  return words;
}

JointSide SideOf(const std::string& lower) {
  if (lower == "left" || lower == "l") return JointSide::kLeft;
  if (lower == "right" || lower == "r") return JointSide::kRight;
  return JointSide::kNone;
}

bool IsNoise(const std::string& lower) {
  static const char* const kNoise[] = {"b", "bip", "mixamorig", "bone", "jnt", "bn", "def"};
  if (!lower.empty() && IsDigit(lower[0])) return true;
  for (const char* n : kNoise)
    if (lower == n) return true;
  return false;
}

// Candidate part names per limb joint, best first.
struct LimbWords {
  std::vector<std::string> base, mid, end;
};
const LimbWords kArmWords = {{"upperarm", "uparm", "arm", "humerus", "shoulder"},
                             {"forearm", "lowerarm", "loarm", "elbow"},
                             {"hand", "wrist"}};
const LimbWords kLegWords = {{"upleg", "upperleg", "thigh", "hip", "femur"},
                             {"leg", "lowerleg", "loleg", "calf", "knee", "shin"},
                             {"foot", "ankle"}};

int Rank(const std::vector<std::string>& words, const std::string& part) {
  for (size_t i = 0; i < words.size(); ++i)
    if (words[i] == part) return static_cast<int>(i);
  return -1;
}

// Number of parent steps from `ancestor` down to `joint`, or -1.
int Depth(const Skeleton& s, int ancestor, int joint) {
  int steps = 0;
  for (int j = joint; j >= 0; j = s.parent(j), ++steps)
    if (j == ancestor) return steps;
  return -1;
}

int CommonAncestor(const Skeleton& s, int a, int b) {
  for (int x = a; x >= 0; x = s.parent(x))
    if (s.IsAncestor(x, b)) return x;
  return -1;
}

double BoneLength(const Skeleton& s, int parent, int child) {
  return (s.rest_model(child).translation - s.rest_model(parent).translation).norm();
}

}  // namespace

JointNameParts SplitJointName(std::string_view name) {
  JointNameParts out;
  std::string_view rest = name;
  // A namespace ("mixamorig:", "Armature|") carries no part.
  const size_t colon = rest.rfind(':');
  if (colon != std::string_view::npos) rest = rest.substr(colon + 1);
  for (const Word& w : SplitWords(rest)) {
    const JointSide side = SideOf(w.lower);
    if (side != JointSide::kNone && out.side == JointSide::kNone) {
      out.side = side;
      continue;
    }
    if (IsNoise(w.lower)) continue;
    out.part += w.lower;
  }
  return out;
}

std::string MirrorJointName(std::string_view name) {
  for (const Word& w : SplitWords(name)) {
    const JointSide side = SideOf(w.lower);
    if (side == JointSide::kNone) continue;
    const std::string_view original = name.substr(w.begin, w.end - w.begin);
    std::string swapped = side == JointSide::kLeft ? "right" : "left";
    if (swapped.size() > 1 && original.size() == 1) swapped.resize(1);
    // Same style: all caps, capitalized or lower case.
    const bool all_upper = std::all_of(original.begin(), original.end(), IsUpper);
    for (size_t k = 0; k < swapped.size(); ++k) {
      if (all_upper || (k == 0 && IsUpper(original[0])))
        swapped[k] = static_cast<char>(std::toupper(static_cast<unsigned char>(swapped[k])));
    }
    return std::string(name.substr(0, w.begin)) + swapped + std::string(name.substr(w.end));
  }
  return std::string(name);
}

namespace {

// The joints of the limb's side named like its base, mid and end: (rank,
// joint) each, best word first.
using Candidates = std::array<std::vector<std::pair<int, int>>, 3>;

Candidates LimbCandidates(const Skeleton& skeleton, LimbKind kind) {
  const bool arm = kind == LimbKind::kRightArm || kind == LimbKind::kLeftArm;
  const JointSide side = kind == LimbKind::kRightArm || kind == LimbKind::kRightLeg ? JointSide::kRight : JointSide::kLeft;
  const LimbWords& words = arm ? kArmWords : kLegWords;
  Candidates out;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const JointNameParts parts = SplitJointName(skeleton.name(j));
    if (parts.side != side) continue;
    const std::vector<std::string>* lists[3] = {&words.base, &words.mid, &words.end};
    for (size_t role = 0; role < 3; ++role) {
      const int r = Rank(*lists[role], parts.part);
      if (r >= 0) out[role].emplace_back(r, j);
    }
  }
  return out;
}

// Best total rank, then the shortest chain; ties keep the first joint.
LimbJoints BestChain(const Skeleton& skeleton, const Candidates& c) {
  LimbJoints out;
  long best = std::numeric_limits<long>::max();
  for (const auto& [rb, b] : c[0])
    for (const auto& [rm, m] : c[1]) {
      const int dm = Depth(skeleton, b, m);
      if (dm <= 0) continue;
      for (const auto& [re, e] : c[2]) {
        const int de = Depth(skeleton, m, e);
        if (de <= 0) continue;
        const long score = (static_cast<long>(rb + rm + re) << 16) + dm + de;
        if (score < best) {
          best = score;
          out = {b, m, e};
        }
      }
    }
  return out;
}

std::string WordList(const std::vector<std::string>& words) {
  std::string s;
  for (size_t i = 0; i < words.size(); ++i)
    s += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return s;
}

}  // namespace

std::array<LimbJoints, 4> GuessLimbs(const Skeleton& skeleton) {
  std::array<LimbJoints, 4> out{};
  for (int kind = 0; kind < 4; ++kind)
    out[static_cast<size_t>(kind)] = BestChain(skeleton, LimbCandidates(skeleton, static_cast<LimbKind>(kind)));
  return out;
}

std::string ExplainLimbGuess(const Skeleton& skeleton, LimbKind kind) {
  const bool arm = kind == LimbKind::kRightArm || kind == LimbKind::kLeftArm;
  const bool right = kind == LimbKind::kRightArm || kind == LimbKind::kRightLeg;
  const std::string side = right ? "right" : "left";
  const LimbWords& words = arm ? kArmWords : kLegWords;
  const std::vector<std::string>* lists[3] = {&words.base, &words.mid, &words.end};
  const char* roles[3] = {"base", "mid", "end"};
  const char* anatomy[2][3] = {{"shoulder", "elbow", "wrist"}, {"hip", "knee", "ankle"}};
  const Candidates c = LimbCandidates(skeleton, kind);
  const LimbJoints found = BestChain(skeleton, c);
  if (found.found()) {
    std::string s;
    const int joints[3] = {found.base, found.mid, found.end};
    for (size_t r = 0; r < 3; ++r)
      s += (r == 0 ? "'" : ", '") + skeleton.name(joints[r]) + "' (" + SplitJointName(skeleton.name(joints[r])).part + ")";
    return s + ": " + side + "-side names, the best-ranked chain";
  }
  for (size_t r = 0; r < 3; ++r)
    if (c[r].empty())
      return "no joint of the " + side + " side (a word " + side + " or " + side.substr(0, 1) +
             ") is named like its " + roles[r] + " (the " + anatomy[arm ? 0 : 1][r] + "): " + WordList(*lists[r]);
  auto names = [&](size_t r) {
    std::string s;
    for (const auto& [rank, j] : c[r]) s += (s.empty() ? "'" : ", '") + skeleton.name(j) + "'";
    return s;
  };
  return "the " + side + " side's joints named like its base (" + names(0) + "), mid (" + names(1) + ") and end (" +
         names(2) + ") do not form a chain (the mid below the base, the end below the mid)";
}

Eigen::Vector3d GuessPalmOffset(const Skeleton& skeleton, int hand) {
  const int n = skeleton.joint_count();
  auto subtree = [&](int j) {
    int size = 0;
    for (int k = j; k < n; ++k) size += skeleton.IsAncestor(j, k) ? 1 : 0;
    return size;
  };
  int child = -1, best = 0;
  for (int k = hand + 1; k < n; ++k)
    if (skeleton.parent(k) == hand && subtree(k) > best) {
      child = k;
      best = subtree(k);
    }
  const Eigen::Vector3d at = skeleton.rest_model(hand).translation;
  // Down the chain past zero-length joints (CMU's FingerBase).
  while (child >= 0 && (skeleton.rest_model(child).translation - at).norm() < 1e-3) {
    int next = -1;
    for (int k = child + 1; k < n && next < 0; ++k)
      if (skeleton.parent(k) == child) next = k;
    child = next;
  }
  if (child < 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d offset_ms = 0.5 * (skeleton.rest_model(child).translation - at);
  return skeleton.rest_model(hand).rotation.conjugate() * offset_ms;
}

std::span<const char* const> RoleNames() {
  static constexpr const char* kRoles[] = {
      "pelvis",     "spine_01",   "spine_02",   "spine_03", "neck",   "head",
      "clavicle_r", "upperarm_r", "lowerarm_r", "hand_r",   "thigh_r", "calf_r", "foot_r",
      "clavicle_l", "upperarm_l", "lowerarm_l", "hand_l",   "thigh_l", "calf_l", "foot_l"};
  return kRoles;
}

bool IsRoleName(std::string_view name) {
  for (const char* role : RoleNames())
    if (name == role) return true;
  return false;
}

std::array<const char*, 3> LimbRoleNames(LimbKind kind) {
  switch (kind) {
    case LimbKind::kRightArm: return {"upperarm_r", "lowerarm_r", "hand_r"};
    case LimbKind::kLeftArm: return {"upperarm_l", "lowerarm_l", "hand_l"};
    case LimbKind::kRightLeg: return {"thigh_r", "calf_r", "foot_r"};
    case LimbKind::kLeftLeg: return {"thigh_l", "calf_l", "foot_l"};
  }
  return {"", "", ""};
}

std::map<std::string, int> GuessRoles(const Skeleton& skeleton,
                                      const std::array<LimbJoints, 4>& limbs) {
  std::map<std::string, int> roles;
  for (int kind = 0; kind < 4; ++kind) {
    const LimbJoints& l = limbs[static_cast<size_t>(kind)];
    if (!l.found()) continue;
    const std::array<const char*, 3> names = LimbRoleNames(static_cast<LimbKind>(kind));
    roles[names[0]] = l.base;
    roles[names[1]] = l.mid;
    roles[names[2]] = l.end;
  }
  const LimbJoints& ra = limbs[0];
  const LimbJoints& la = limbs[1];
  if (!ra.found() || !la.found()) return roles;
  const int chest = CommonAncestor(skeleton, ra.base, la.base);
  if (chest < 0) return roles;
  roles["spine_03"] = chest;
  for (const auto& [role, base] : {std::pair{"clavicle_r", ra.base}, std::pair{"clavicle_l", la.base}}) {
    const int p = skeleton.parent(base);
    if (p >= 0 && p != chest) roles[role] = p;
  }

  // Neck and head: the chest's child that leads to neither arm (the largest
  // such subtree), then down its single-child chain to a joint named head or
  // the first branching joint.
  {
    int neck = -1, neck_size = 0;
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      if (skeleton.parent(j) != chest) continue;
      if (skeleton.IsAncestor(j, ra.base) || skeleton.IsAncestor(j, la.base)) continue;
      int size = 0;
      for (int k = j; k < skeleton.joint_count(); ++k) size += skeleton.IsAncestor(j, k) ? 1 : 0;
      if (size > neck_size) {
        neck = j;
        neck_size = size;
      }
    }
    if (neck >= 0) {
      int head = neck;
      while (true) {
        if (SplitJointName(skeleton.name(head)).part.find("head") != std::string::npos) break;
        int only_child = -1, children = 0;
        for (int k = head + 1; k < skeleton.joint_count(); ++k)
          if (skeleton.parent(k) == head) {
            ++children;
            only_child = k;
          }
        if (children != 1) break;
        head = only_child;
      }
      // A head found below a leaf-less chain; a lone joint is the head.
      roles["head"] = head;
      if (head != neck) roles["neck"] = neck;
    }
  }

  // The pelvis, when the legs are known; the spine joints between it and the chest.
  const LimbJoints& rl = limbs[2];
  const LimbJoints& ll = limbs[3];
  if (!rl.found() || !ll.found()) return roles;
  const int hips = CommonAncestor(skeleton, rl.base, ll.base);
  if (hips < 0) return roles;
  const int pelvis = CommonAncestor(skeleton, hips, chest);
  if (pelvis < 0 || pelvis == chest) return roles;
  roles["pelvis"] = pelvis;
  std::vector<int> spine = SpineJoints(skeleton, pelvis, chest);
  spine.pop_back();  // the chest
  if (!spine.empty()) roles["spine_01"] = spine.front();
  if (spine.size() >= 2) roles["spine_02"] = spine[spine.size() / 2];
  return roles;
}

std::vector<int> SpineJoints(const Skeleton& skeleton, int pelvis, int chest) {
  std::vector<int> chain;  // pelvis (exclusive) to chest (exclusive), parents first
  for (int j = skeleton.parent(chest); j >= 0 && j != pelvis; j = skeleton.parent(j))
    chain.insert(chain.begin(), j);
  // Joints with almost no bone (a zero offset to the next) bend nothing visible.
  double total = 0;
  std::vector<double> lengths;
  for (size_t i = 0; i < chain.size(); ++i) {
    const int next = i + 1 < chain.size() ? chain[i + 1] : chest;
    lengths.push_back(BoneLength(skeleton, chain[i], next));
    total += lengths.back();
  }
  std::vector<int> spine;
  for (size_t i = 0; i < chain.size(); ++i)
    if (lengths[i] >= 0.25 * total / static_cast<double>(chain.size())) spine.push_back(chain[i]);
  spine.push_back(chest);
  return spine;
}

}  // namespace reach
