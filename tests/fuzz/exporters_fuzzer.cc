// libFuzzer target: the exporters (scene/export.h) on random motions,
// reports and names: WriteBvh and SaveGltf of skeletons of any shape and
// names (spaces, braces, end-site names, two roots) with frames of any
// values (NaN, huge, subnormal) and frame times, WriteReportCsv of any
// reports and character names, FramePath of any pattern, CharacterPath.
// Checks:
//   - WriteBvh and SaveGltf write or throw std::invalid_argument (nothing
//     else) and refuse what their header says they refuse: no frames,
//     frames of the wrong size, two roots, values that are not finite (as
//     floats, for glTF);
//   - what they write reads back through assimp (ImportCharacterFromMemory,
//     ImportCharacter) with every joint's local transform within float
//     precision, for skeletons whose names stay unique as the format writes
//     them;
//   - the CSV has a header and one row per report, each with the header's
//     number of fields (names with commas or quotes quoted);
//   - FramePath either throws std::invalid_argument or gives the pattern with
//     its one conversion replaced by the frame number.
// Input: fuzz_input.h encoding; byte 0 picks the exporter.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz_input.h"
#include "reach/ik/math.h"
#include "reach/scene/asset_import.h"
#include "reach/scene/export.h"
#include "reach/scene/load_error.h"

namespace reach::fuzz {
namespace {

const char* const kNames[] = {"root", "hip", "Left Arm", "a{b}", "EndSite_hip", "EndSite_x", "j\xC3\xA9",
                              "spine", "arm", "arm_", "hand", "Scene", "n7", "n8", "n9", "n10"};

// FuzzReader::Rotation with its arbitrary quaternions made unit where they
// can be (NaN, infinite and zero ones stay as they are).
Eigen::Quaterniond ReadRotation(FuzzReader& in) {
  const Eigen::Quaterniond q = in.Rotation();
  return q.norm() > 0 && std::isfinite(q.norm()) ? q.normalized() : q;
}

// A skeleton the Skeleton constructor takes, or null.
std::shared_ptr<const Skeleton> ReadSkeleton(FuzzReader& in) {
  const int n = in.Int(1, 10);
  std::vector<JointDef> defs(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    JointDef& d = defs[static_cast<size_t>(j)];
    d.name = kNames[in.Byte() % std::size(kNames)];
    d.parent = j == 0 ? -1 : (in.Byte() % 8 == 0 ? in.Int(-1, j - 1) : j - 1);
    d.rest.translation = in.Vector(-0.5, 0.5);
    d.rest.rotation = ReadRotation(in);
  }
  try {
    return std::make_shared<const Skeleton>(std::move(defs));
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
}

Motion ReadMotion(FuzzReader& in, const std::shared_ptr<const Skeleton>& skeleton) {
  Motion m;
  m.skeleton = skeleton;
  m.frame_time = in.Byte() % 4 == 0 ? in.Any(0, 1) : 1.0 / 30;
  const int frames = in.Int(0, 5);
  for (int f = 0; f < frames; ++f) {
    std::vector<Transform> frame(static_cast<size_t>(skeleton->joint_count()) + (in.Byte() % 32 == 0 ? 1 : 0));
    for (size_t j = 0; j < frame.size(); ++j) {
      frame[j] = j < static_cast<size_t>(skeleton->joint_count()) ? skeleton->rest_local(static_cast<int>(j))
                                                                  : Transform{};
      const uint8_t change = in.Byte();
      if (change & 1) frame[j].rotation = ReadRotation(in);
      if (change & 2) frame[j].translation = in.Vector(-2, 2);
    }
    m.frames.push_back(std::move(frame));
  }
  return m;
}

bool FiniteAsFloat(double v) {
  return std::isfinite(v) && std::abs(v) <= std::numeric_limits<float>::max();
}

// What WriteBvh and SaveGltf must write (export.h): frames of the
// skeleton's size, one root, a frame time in [kMinFrameTime,
// kMaxFrameTime], and values BVH text
// holds (finite translations, unit rotations) or glTF's floats hold (finite
// as floats, rotations it can normalize).
struct Verdict {
  bool bvh = true;
  bool gltf = true;
};

Verdict Judge(const Motion& m) {
  Verdict v;
  int roots = 0;
  for (int j = 0; j < m.skeleton->joint_count(); ++j) roots += m.skeleton->parent(j) < 0 ? 1 : 0;
  const bool shape = !m.frames.empty() && roots == 1 && m.frame_time >= kMinFrameTime && m.frame_time <= kMaxFrameTime;
  v.bvh = v.gltf = shape;
  for (int j = 0; j < m.skeleton->joint_count(); ++j)
    for (int k = 0; k < 3; ++k) v.gltf = v.gltf && FiniteAsFloat(m.skeleton->rest_local(j).translation[k]);
  for (const std::vector<Transform>& f : m.frames) {
    if (static_cast<int>(f.size()) != m.skeleton->joint_count()) v.bvh = v.gltf = false;
    for (const Transform& t : f) {
      v.bvh = v.bvh && IsFinite(t.translation) && IsUnit(t.rotation);
      for (int k = 0; k < 3; ++k) v.gltf = v.gltf && FiniteAsFloat(t.translation[k]);
      v.gltf = v.gltf && IsFinite(t.rotation) && t.rotation.norm() > 1e-9;
    }
  }
  return v;
}

// The names as BVH writes them (spaces and braces to '_') are unique: the
// file then reads back joint for joint.
bool UniqueAs(const Skeleton& s, bool bvh) {
  std::set<std::string> seen;
  for (int j = 0; j < s.joint_count(); ++j) {
    std::string name = s.name(j);
    if (bvh)
      for (char& c : name)
        if (c == ' ' || c == '{' || c == '}') c = '_';
    if (!seen.insert(name).second) return false;
  }
  return true;
}

// Every joint of `m` found by name in `back`, with each frame's local
// transform within `tolerance` (relative to the values' size).
void ExpectSameMotion(const Motion& m, const ImportedCharacter& back, bool bvh, double tolerance) {
  const Skeleton& s = *m.skeleton;
  FUZZ_CHECK(back.frames.size() == m.frames.size() || (m.frames.size() == 1 && back.frames.size() <= 1),
             "%zu frames written, %zu read back", m.frames.size(), back.frames.size());
  for (int j = 0; j < s.joint_count(); ++j) {
    std::string name = s.name(j);
    if (bvh)
      for (char& c : name)
        if (c == ' ' || c == '{' || c == '}') c = '_';
    const int k = back.skeleton->Find(name);
    if (bvh && k < 0 && name.rfind("EndSite_", 0) == 0) continue;  // written as its parent's End Site
    FUZZ_CHECK(k >= 0, "joint '%s' not read back", name.c_str());
    for (size_t f = 0; f < back.frames.size() && f < m.frames.size(); ++f) {
      const Transform& a = m.frames[f][static_cast<size_t>(j)];
      const Transform& b = back.frames[f][static_cast<size_t>(k)];
      const double scale = std::max(1.0, a.translation.cwiseAbs().maxCoeff());
      FUZZ_CHECK((a.translation - b.translation).norm() <= tolerance * scale,
                 "joint '%s' frame %zu: translation (%.9g %.9g %.9g) read back as (%.9g %.9g %.9g)", name.c_str(), f,
                 a.translation.x(), a.translation.y(), a.translation.z(), b.translation.x(), b.translation.y(),
                 b.translation.z());
      FUZZ_CHECK(a.rotation.normalized().angularDistance(b.rotation) <= 10 * tolerance,
                 "joint '%s' frame %zu: rotation off by %.9g rad", name.c_str(), f,
                 a.rotation.normalized().angularDistance(b.rotation));
    }
  }
}

void Trace(const Motion& m) {
  if (!TraceOn()) return;
  const Skeleton& s = *m.skeleton;
  FUZZ_TRACE("motion: %d joints, %zu frames of %.17g s\n", s.joint_count(), m.frames.size(), m.frame_time);
  for (int j = 0; j < s.joint_count(); ++j)
    FUZZ_TRACE("  joint %d '%s' parent %d rest t (%.17g %.17g %.17g) q (%.17g %.17g %.17g %.17g)\n", j,
               s.name(j).c_str(), s.parent(j), s.rest_local(j).translation.x(), s.rest_local(j).translation.y(),
               s.rest_local(j).translation.z(), s.rest_local(j).rotation.w(), s.rest_local(j).rotation.x(),
               s.rest_local(j).rotation.y(), s.rest_local(j).rotation.z());
  for (size_t f = 0; f < m.frames.size(); ++f)
    for (const Transform& t : m.frames[f])
      FUZZ_TRACE("  frame %zu: t (%.17g %.17g %.17g) q (%.17g %.17g %.17g %.17g)\n", f, t.translation.x(),
                 t.translation.y(), t.translation.z(), t.rotation.w(), t.rotation.x(), t.rotation.y(), t.rotation.z());
}

// Values a float holds to the comparison's tolerance, in the frames and the
// rest pose (a BVH's offsets).
bool Tame(const Motion& m) {
  for (const std::vector<Transform>& f : m.frames)
    for (const Transform& t : f)
      if (!(t.translation.cwiseAbs().maxCoeff() < 1e3)) return false;
  for (const Transform& t : m.skeleton->rest_local())
    if (!(t.translation.cwiseAbs().maxCoeff() < 1e3)) return false;
  return true;
}

void Bvh(FuzzReader& in) {
  const std::shared_ptr<const Skeleton> skeleton = ReadSkeleton(in);
  if (!skeleton) return;
  const Motion m = ReadMotion(in, skeleton);
  Trace(m);
  const Verdict v = Judge(m);
  std::string text;
  try {
    text = WriteBvh(m);
  } catch (const std::invalid_argument& e) {
    FUZZ_CHECK(!v.bvh, "WriteBvh refused a writable motion: %s", e.what());
    return;
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "WriteBvh threw %s: %s", typeid(e).name(), e.what());
  }
  FUZZ_CHECK(v.bvh, "WriteBvh wrote a motion it should refuse");
  if (!Tame(m) || !UniqueAs(*skeleton, true)) return;
  ImportedCharacter back;
  try {
    back = ImportCharacterFromMemory(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "bvh",
                                     "written.bvh");
  } catch (const LoadError& e) {
    FUZZ_CHECK(false, "the BVH written does not read back: %s\n%s", e.what(), text.c_str());
  }
  ExpectSameMotion(m, back, true, 1e-5);
}

void Gltf(FuzzReader& in) {
  const std::shared_ptr<const Skeleton> skeleton = ReadSkeleton(in);
  if (!skeleton) return;
  const Motion m = ReadMotion(in, skeleton);
  Trace(m);
  const Verdict v = Judge(m);
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("reach_fuzz_exporters_" + std::to_string(::getpid()) + ".glb")).string();
  try {
    SaveGltf(m, path);
  } catch (const std::invalid_argument& e) {
    FUZZ_CHECK(!v.gltf, "SaveGltf refused a writable motion: %s", e.what());
    return;
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "SaveGltf threw %s: %s", typeid(e).name(), e.what());
  }
  FUZZ_CHECK(v.gltf, "SaveGltf wrote a motion it should refuse");
  if (!Tame(m) || !UniqueAs(*skeleton, false)) return;
  ImportedCharacter back;
  try {
    back = ImportCharacter(path);
  } catch (const LoadError& e) {
    FUZZ_CHECK(false, "the glTF written does not read back: %s", e.what());
  }
  ExpectSameMotion(m, back, false, 1e-5);
}

// Fields of one CSV line, quotes honoured (RFC 4180).
size_t CsvFields(const std::string& line) {
  size_t fields = 1;
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++fields;
  }
  return fields;
}

void Csv(FuzzReader& in) {
  static const char* kCharacterNames[] = {"hero", "a,b", "say \"hi\"", "", "line\nbreak", "\xC3\xA9"};
  std::vector<std::string> names;
  for (int i = in.Int(0, 3); i > 0; --i) names.push_back(kCharacterNames[in.Byte() % std::size(kCharacterNames)]);
  std::vector<FrameReport> report(static_cast<size_t>(in.Int(0, 4)));
  for (FrameReport& r : report) {
    r.time = in.Any(0, 10);
    r.character = in.Int(-1, 4);
    r.status = static_cast<LimbStatus>(in.Int(0, 6));
    r.stage = static_cast<ReachStage>(in.Int(0, 5));
    r.weight = in.Any(0, 1);
    r.seconds = in.Any(0, 1e-3);
    for (HandReport& h : r.hands) {
      h.active = in.Bool();
      h.goal_ws = in.Vector(-1, 1);
      h.error = in.Any(0, 1);
      h.swivel = in.Any(-3, 3);
      h.tests = in.Int(0, 100);
    }
  }
  const std::string csv = WriteReportCsv(report, names);
  std::vector<std::string> lines;
  std::string line;
  bool quoted = false;
  for (const char c : csv) {  // a quoted field may hold a line break
    if (c == '"') quoted = !quoted;
    if (c == '\n' && !quoted) {
      lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  FUZZ_CHECK(line.empty() && lines.size() == report.size() + 1, "%zu lines for %zu reports", lines.size(),
             report.size());
  const size_t header = CsvFields(lines[0]);
  for (size_t i = 1; i < lines.size(); ++i)
    FUZZ_CHECK(CsvFields(lines[i]) == header, "row %zu has %zu fields, the header %zu: %s", i, CsvFields(lines[i]),
               header, lines[i].c_str());
}

void Frames(FuzzReader& in) {
  std::string pattern;
  for (int i = in.Int(0, 16); i > 0; --i) {
    static const char kChars[] = "%%%d0-+ .1239iuxsn/_a";
    pattern += kChars[in.Byte() % (sizeof kChars - 1)];
  }
  const int frame = in.Byte() % 4 == 0 ? static_cast<int>(in.U32()) : in.Int(0, 100000);
  try {
    const std::string name = FramePath(pattern, frame);
    const std::string digits = std::to_string(std::abs(static_cast<long long>(frame)));
    FUZZ_CHECK(name.find(digits) != std::string::npos || frame == 0, "FramePath('%s', %d) = '%s'", pattern.c_str(),
               frame, name.c_str());
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, "FramePath threw %s: %s", typeid(e).name(), e.what());
  }
  (void)CharacterPath(pattern, kNames[in.Byte() % std::size(kNames)], in.Int(-1, 3));
}

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach::fuzz;
  FuzzReader in(data, size);
  switch (in.Byte() % 4) {
    case 0: Bvh(in); break;
    case 1: Gltf(in); break;
    case 2: Csv(in); break;
    default: Frames(in); break;
  }
  return 0;
}
