// BVH and CSV export, the report of a frame, frame file names.
#include "reach/scene/export.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "reach/ik/math.h"
#include "xml_util.h"

namespace reach {
namespace {

using xml::FormatNumber;

// A CSV field as RFC 4180 writes it: quoted, quotes doubled, when it holds a
// comma, a quote or a line break (a character named "a, b").
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string BvhName(std::string name) {
  for (char& c : name)
    if (c == ' ' || c == '\t' || c == '{' || c == '}') c = '_';
  return name;
}

// (z, x, y) in degrees with R = Rz(z) Rx(x) Ry(y).
Eigen::Vector3d EulerZxy(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d a = q.normalized().toRotationMatrix().eulerAngles(2, 0, 1);
  return {ToDeg(a[0]), ToDeg(a[1]), ToDeg(a[2])};
}

struct BvhLayout {
  std::vector<std::vector<int>> children;
  std::vector<bool> end_site;    // written as its parent's End Site
  std::vector<bool> tip;         // a leaf given an End Site of its own
  std::vector<bool> positions;   // has position channels
  std::vector<int> order;        // joints with channels, in file order
};

BvhLayout Plan(const Motion& m) {
  const Skeleton& s = *m.skeleton;
  const int n = s.joint_count();
  BvhLayout l;
  l.children.resize(static_cast<size_t>(n));
  l.end_site.assign(static_cast<size_t>(n), false);
  l.positions.assign(static_cast<size_t>(n), false);
  l.tip.assign(static_cast<size_t>(n), false);
  std::set<std::string> names;
  for (int j = 0; j < n; ++j) names.insert(BvhName(s.name(j)));
  int roots = 0;
  for (int j = 0; j < n; ++j) {
    if (s.parent(j) < 0) ++roots;
    else l.children[static_cast<size_t>(s.parent(j))].push_back(j);
  }
  if (roots != 1) throw std::invalid_argument("BVH export: the skeleton needs exactly one root");
  for (int j = 0; j < n; ++j) {
    const size_t u = static_cast<size_t>(j);
    // Translations within 0.5 um of the rest offset are the offset (imported
    // motions carry float noise); rotations within 1e-6 rad of identity are
    // an end site's.
    bool moves = s.parent(j) < 0, turns = false;
    for (const std::vector<Transform>& f : m.frames) {
      moves = moves || (f[u].translation - s.rest_local(j).translation).norm() > 5e-7;
      turns = turns || f[u].rotation.angularDistance(Eigen::Quaterniond::Identity()) > 1e-6;
    }
    l.positions[u] = moves;
    // Readers name an End Site "EndSite_<parent>" (assimp): a leaf of that
    // name is one, and reads back as itself; a leaf of another joint gets
    // one half a bone along, unless that name is a joint's elsewhere (it
    // would read back twice).
    const int p = s.parent(j);
    const std::string read_back = "EndSite_" + BvhName(s.name(j));
    l.end_site[u] = p >= 0 && l.children[u].empty() && !moves && !turns &&
                    BvhName(s.name(j)) == "EndSite_" + BvhName(s.name(p)) &&
                    l.children[static_cast<size_t>(p)].size() == 1;
    l.tip[u] = l.children[u].empty() && names.count(read_back) == 0;
  }
  return l;
}

void WriteJoint(const Motion& m, const BvhLayout& l, int j, int depth, double scale, std::string* out) {
  const Skeleton& s = *m.skeleton;
  const std::string indent(static_cast<size_t>(depth), '\t');
  const size_t u = static_cast<size_t>(j);
  auto offset = [&](const Eigen::Vector3d& t) {
    return "OFFSET " + FormatNumber(scale * t.x()) + " " + FormatNumber(scale * t.y()) + " " +
           FormatNumber(scale * t.z()) + "\n";
  };
  *out += indent + (s.parent(j) < 0 ? "ROOT " : "JOINT ") + BvhName(s.name(j)) + "\n" + indent + "{\n";
  // A joint with position channels gets OFFSET 0 0 0: readers that replace
  // the offset by the channels (Blender, assimp) and readers that add them
  // (three.js) then agree.
  *out += indent + "\t" + offset(l.positions[u] ? Eigen::Vector3d::Zero() : s.rest_local(j).translation);
  *out += indent + "\t" +
          (l.positions[u] ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                          : "CHANNELS 3 Zrotation Xrotation Yrotation\n");
  bool wrote_child = false;
  for (const int c : l.children[u]) {
    if (l.end_site[static_cast<size_t>(c)]) {
      *out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\t" +
              offset(s.rest_local(c).translation) + indent + "\t}\n";
    } else {
      WriteJoint(m, l, c, depth + 1, scale, out);
    }
    wrote_child = true;
  }
  if (!wrote_child && l.tip[u]) {
    // A leaf: an End Site half a bone further along its own bone.
    const Transform& rest = s.rest_local(j);
    Eigen::Vector3d along = rest.rotation.conjugate() * rest.translation;
    along = along.norm() > 1e-9 ? Eigen::Vector3d(0.5 * along) : Eigen::Vector3d(0, 0.05, 0);
    *out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\t" + offset(along) + indent + "\t}\n";
  }
  *out += indent + "}\n";
}

void Order(const BvhLayout& l, int j, std::vector<int>* order) {
  order->push_back(j);
  for (const int c : l.children[static_cast<size_t>(j)])
    if (!l.end_site[static_cast<size_t>(c)]) Order(l, c, order);
}

}  // namespace

std::string WriteBvh(const Motion& motion, double scale) {
  if (!motion.skeleton) throw std::invalid_argument("BVH export: no skeleton");
  if (motion.frames.empty()) throw std::invalid_argument("BVH export: no frames");
  if (!(motion.frame_time >= kMinFrameTime && motion.frame_time <= kMaxFrameTime))
    throw std::invalid_argument("BVH export: the frame time " + FormatNumber(motion.frame_time) + " s is not in [" +
                                FormatNumber(kMinFrameTime) + ", " + FormatNumber(kMaxFrameTime) + "]");
  if (!(scale > 0) || !std::isfinite(scale)) throw std::invalid_argument("BVH export: the scale must be finite and > 0");
  const Skeleton& s = *motion.skeleton;
  for (size_t f = 0; f < motion.frames.size(); ++f) {
    const std::vector<Transform>& frame = motion.frames[f];
    if (static_cast<int>(frame.size()) != s.joint_count())
      throw std::invalid_argument("BVH export: a frame does not have the skeleton's joint count");
    // Text others can read: no "nan" or "inf", rotations that are rotations.
    for (int j = 0; j < s.joint_count(); ++j) {
      const Transform& t = frame[static_cast<size_t>(j)];
      // (allFinite first: Eigen's maxCoeff may pass over a NaN.)
      if (!t.translation.allFinite() || !std::isfinite(scale * t.translation.cwiseAbs().maxCoeff()) ||
          !IsUnit(t.rotation))
        throw std::invalid_argument("BVH export: frame " + std::to_string(f) + ", joint '" + s.name(j) +
                                    "': a translation that is not finite (once scaled) or a rotation that is "
                                    "not a unit quaternion");
    }
  }
  const BvhLayout l = Plan(motion);
  int root = 0;
  while (s.parent(root) >= 0) ++root;
  std::string out = "HIERARCHY\n";
  WriteJoint(motion, l, root, 0, scale, &out);
  std::vector<int> order;
  Order(l, root, &order);
  out += "MOTION\nFrames: " + std::to_string(motion.frames.size()) + "\nFrame Time: " +
         FormatNumber(motion.frame_time) + "\n";
  for (const std::vector<Transform>& f : motion.frames) {
    std::string line;
    for (const int j : order) {
      const Transform& t = f[static_cast<size_t>(j)];
      if (l.positions[static_cast<size_t>(j)])
        for (int k = 0; k < 3; ++k) line += FormatNumber(scale * t.translation[k]) + " ";
      const Eigen::Vector3d e = EulerZxy(t.rotation);
      for (int k = 0; k < 3; ++k) line += FormatNumber(e[k]) + " ";
    }
    line.back() = '\n';
    out += line;
  }
  return out;
}

void SaveBvh(const Motion& motion, const std::string& path, double scale) {
  xml::WriteTextFile(path, WriteBvh(motion, scale));
}

FrameReport ReportFrame(const World& world, Entity entity, int character, double time) {
  FrameReport r;
  r.time = time;
  r.character = character;
  const CharacterComponent* cc = world.Get<CharacterComponent>(entity);
  const ReachOutcome* outcome = GetOutcome(world, entity);
  const std::optional<ReachAnchors> anchors = GetReachAnchors(world, entity);
  if (cc == nullptr || outcome == nullptr || !anchors) return r;
  const ReachOutcome& o = *outcome;
  for (const Hand h : kHands) {
    HandReport& hr = r.hands[h];
    const HandGoal goal = GetHandGoal(world, entity, h).value_or(HandGoal{});
    const LimbOutcome& arm = o.arms[h];
    hr.active = goal.active;
    hr.goal_ws = goal.position_ws;
    const std::optional<LimbEnd> end = GetHandWorld(world, entity, h);
    if (end) hr.achieved_ws = end->effector;
    hr.error = goal.valid ? (hr.goal_ws - hr.achieved_ws).norm() : 0.0;
    hr.status = arm.status;
    hr.swivel = arm.swivel;
    hr.tests = arm.tests;
    hr.arrived = arm.arrived;
  }
  for (int leg = 0; leg < 2; ++leg) {
    const LimbKind kind = leg == 0 ? LimbKind::kRightLeg : LimbKind::kLeftLeg;
    const LimbEnd now = ReadLimbEnd(cc->character->limb(kind), cc->pose);
    const Eigen::Vector3d now_ws = cc->model_to_world * now.effector;
    r.feet_error = std::max(r.feet_error, (now_ws - anchors->feet_ws[static_cast<size_t>(leg)].effector).norm());
  }
  r.status = o.status;
  r.stage = o.stage;
  r.weight = o.weight;
  r.weight_used = o.weight_used;
  r.corrections = o.corrections;
  r.body_collides = o.body_collides;
  r.seconds = o.seconds;
  return r;
}

std::string WriteReportCsv(const std::vector<FrameReport>& report, const std::vector<std::string>& names) {
  std::string out = "time,character,status,stage";
  for (const char* side : {"right", "left"})
    for (const char* field : {"active", "goal_x", "goal_y", "goal_z", "achieved_x", "achieved_y", "achieved_z",
                              "error", "status", "swivel_deg", "tests", "arrived"})
      out += std::string(",") + side + "_" + field;
  out += ",feet_error,weight,weight_used,corrections,body_collides,solve_us\n";
  for (const FrameReport& r : report) {
    const std::string name = r.character >= 0 && r.character < static_cast<int>(names.size())
                                 ? CsvField(names[static_cast<size_t>(r.character)])
                                 : std::to_string(r.character);
    out += FormatNumber(r.time) + "," + name + "," + ToString(r.status) + "," + ToString(r.stage);
    for (const HandReport& h : r.hands) {
      out += std::string(",") + (h.active ? "1" : "0");
      for (int k = 0; k < 3; ++k) out += "," + FormatNumber(h.goal_ws[k]);
      for (int k = 0; k < 3; ++k) out += "," + FormatNumber(h.achieved_ws[k]);
      out += "," + FormatNumber(h.error) + "," + ToString(h.status) + "," + FormatNumber(ToDeg(h.swivel)) + "," +
             std::to_string(h.tests) + "," + (h.arrived ? "1" : "0");
    }
    out += "," + FormatNumber(r.feet_error) + "," + FormatNumber(r.weight) + "," + FormatNumber(r.weight_used) +
           "," + std::to_string(r.corrections) + "," + (r.body_collides ? "1" : "0") + "," +
           FormatNumber(std::round(r.seconds * 1e7) / 10) + "\n";
  }
  return out;
}

void SaveReportCsv(const std::vector<FrameReport>& report, const std::string& path,
                   const std::vector<std::string>& names) {
  xml::WriteTextFile(path, WriteReportCsv(report, names));
}

std::string CheckWritable(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd >= 0) {
    ::close(fd);
    ::unlink(path.c_str());
    return {};
  }
  if (errno == EEXIST) {
    const int existing = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (existing >= 0) {
      ::close(existing);
      return {};
    }
  }
  return "cannot write " + path + ": " + std::generic_category().message(errno);
}

std::string CharacterPath(const std::string& path, const std::string& name, int count) {
  if (count <= 1) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "_" + name + p.extension().string())).string();
}

std::string FramePath(const std::string& pattern, int frame) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("frame pattern '" + pattern + "': " + why +
                                " (expected one integer conversion such as %04d; %% for a '%')");
  };
  std::string out;
  bool converted = false;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    // %[flags][width][.precision](d|i|u), formatted alone as %...d.
    std::string spec = "%";
    size_t k = i + 1;
    while (k < pattern.size() && std::string_view("-+ 0").find(pattern[k]) != std::string_view::npos)
      spec += pattern[k++];
    auto digits = [&](const char* what) {
      const size_t from = k;
      while (k < pattern.size() && pattern[k] >= '0' && pattern[k] <= '9') spec += pattern[k++];
      if (k - from > 2) fail(std::string("the ") + what + " has more than two digits");
    };
    digits("width");
    if (k < pattern.size() && pattern[k] == '.') {
      spec += pattern[k++];
      digits("precision");
    }
    if (k >= pattern.size() || std::string_view("diu").find(pattern[k]) == std::string_view::npos)
      fail("the conversion at " + std::to_string(i) + " is not d, i or u");
    if (converted) fail("more than one conversion");
    converted = true;
    spec += 'd';
    char text[256];
    std::snprintf(text, sizeof text, spec.c_str(), frame);
    out += text;
    i = k;
  }
  if (!converted) fail("no conversion for the frame number");
  return out;
}

}  // namespace reach
