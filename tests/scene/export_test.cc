#include "reach/scene/export.h"
#include "reach/scene/recorder.h"

#include <filesystem>
#include <fstream>
#include <cmath>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "reach/ik/math.h"
#include "reach/scene/asset_import.h"
#include "reach/scene/load_error.h"
#include "reach/scene/scene_xml.h"
#include "support/temp_path.h"

namespace reach {
namespace {

using testing::TempPath;

const std::string kModels = REACH_ASSIMP_MODELS_DIR;
const std::string kScenes = REACH_SOURCE_DIR "/resources/scenes";

// Writes the motion as BVH, reads it back through assimp and checks every
// joint's local transform in every frame: the same joint values, <= 1e-6.
void ExpectBvhRoundTrip(const Motion& motion, const std::string& name) {
  const std::string path = TempPath(name);
  SaveBvh(motion, path);
  const ImportedCharacter back = ImportCharacter(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.frames.size(), motion.frames.size());
  EXPECT_NEAR(back.frame_time, motion.frame_time, 1e-7);  // assimp keeps times as float
  const Skeleton& s = *motion.skeleton;
  int compared = 0;
  for (int j = 0; j < s.joint_count(); ++j) {
    std::string bvh_name = s.name(j);
    for (char& c : bvh_name)
      if (c == ' ') c = '_';
    const int k = back.skeleton->Find(bvh_name);
    if (k < 0) {
      // Only end sites are not joints of the file.
      EXPECT_EQ(s.name(j).rfind("EndSite_", 0), 0u) << s.name(j);
      continue;
    }
    ++compared;
    for (size_t f = 0; f < motion.frames.size(); ++f) {
      const Transform& a = motion.frames[f][static_cast<size_t>(j)];
      const Transform& b = back.frames[f][static_cast<size_t>(k)];
      ASSERT_LE((a.translation - b.translation).norm(), 1e-6) << s.name(j) << " frame " << f;
      ASSERT_LE(a.rotation.angularDistance(b.rotation), 1e-6) << s.name(j) << " frame " << f;
    }
  }
  EXPECT_GT(compared, 10);
}

TEST(WriteBvh, CmuMotionReimportsWithTheSameJointValues) {
  ImportOptions o;
  o.scale = 0.0254 / 0.45;
  const ImportedCharacter cmu = ImportCharacter(kModels + "/BVH/01_01.bvh", o);
  Motion m;
  m.skeleton = cmu.skeleton;
  m.frame_time = cmu.frame_time;
  m.frames.assign(cmu.frames.begin(), cmu.frames.begin() + 240);
  ExpectBvhRoundTrip(m, "reach_cmu_roundtrip.bvh");
}

// BCN's joints have non-identity rest rotations; random rotations on every
// joint, a moving root and a moving inner joint (position channels).
TEST(WriteBvh, RandomPosesOfBcnEpilepticReimportWithTheSameJointValues) {
  const ImportedCharacter bcn = ImportCharacter(kModels + "/X/BCN_Epileptic.X");
  const Skeleton& s = *bcn.skeleton;
  const uint64_t seed = 99;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Motion m;
  m.skeleton = bcn.skeleton;
  m.frame_time = 1.0 / 30;
  const int spine = s.Find("B_Spine2");
  for (int f = 0; f < 50; ++f) {
    std::vector<Transform> frame(s.rest_local().begin(), s.rest_local().end());
    for (Transform& t : frame) t.rotation = Eigen::Quaterniond::UnitRandom();
    // Quaternion::UnitRandom uses std::rand; mix in the seeded generator too.
    frame[0].rotation = (frame[0].rotation * Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitY())))
                            .normalized();
    frame[0].translation += Eigen::Vector3d(u(rng), u(rng), u(rng));
    frame[static_cast<size_t>(spine)].translation += 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    m.frames.push_back(frame);
  }
  SCOPED_TRACE("seed 99");
  ExpectBvhRoundTrip(m, "reach_bcn_roundtrip.bvh");
}

TEST(WriteBvh, HierarchyHasChannelsForEveryJointAndEndSites) {
  ImportOptions o;
  o.scale = 0.0254 / 0.45;
  const ImportedCharacter cmu = ImportCharacter(kModels + "/BVH/01_01.bvh", o);
  Motion m;
  m.skeleton = cmu.skeleton;
  m.frame_time = cmu.frame_time;
  m.frames.assign(cmu.frames.begin(), cmu.frames.begin() + 2);
  const std::string text = WriteBvh(m);
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT Hips\n", 0), 0u);
  EXPECT_NE(text.find("End Site"), std::string::npos);
  EXPECT_EQ(text.find("EndSite_"), std::string::npos);  // end sites are not joints
  EXPECT_NE(text.find("Frames: 2\n"), std::string::npos);
  EXPECT_THROW(WriteBvh(Motion{}), std::invalid_argument);
}

// Every joint reads back by its name where it was: a leaf is an End Site
// only when its name is the one readers give it, "EndSite_<parent>", and
// a leaf's own End Site is left out when a joint elsewhere has that name.
TEST(WriteBvh, EndSitesReadBackUnderTheirOwnNames) {
  const std::vector<std::pair<const char*, int>> tree = {
      {"root", -1}, {"arm", 0}, {"EndSite_hip", 1}, {"hip", 0}, {"Left Hand", 0}, {"EndSite_Left Hand", 4}};
  std::vector<JointDef> joints(tree.size());
  for (size_t j = 0; j < tree.size(); ++j) {
    joints[j].name = tree[j].first;
    joints[j].parent = tree[j].second;
    joints[j].rest.translation = {0.1 * static_cast<double>(j), 0.3, -0.05};
  }
  Motion m;
  m.skeleton = std::make_shared<const Skeleton>(joints);
  m.frame_time = 1.0 / 30;
  const std::span<const Transform> rest = m.skeleton->rest_local();
  m.frames.assign(2, std::vector<Transform>(rest.begin(), rest.end()));
  m.frames[1][1].rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  const std::string text = WriteBvh(m);
  EXPECT_NE(text.find("JOINT EndSite_hip\n"), std::string::npos) << text;  // not arm's End Site
  EXPECT_EQ(text.find("JOINT EndSite_Left_Hand"), std::string::npos) << text;  // Left Hand's End Site
  const ImportedCharacter back = ImportCharacterFromMemory(
      std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "bvh", "end_sites.bvh");
  for (size_t j = 0; j < tree.size(); ++j) {
    std::string name = tree[j].first;
    for (char& c : name)
      if (c == ' ') c = '_';
    const int k = back.skeleton->Find(name);
    ASSERT_GE(k, 0) << name << "\n" << text;
    for (size_t f = 0; f < m.frames.size(); ++f) {
      const Transform& a = m.frames[f][j];
      const Transform& b = back.frames[f][static_cast<size_t>(k)];
      EXPECT_LE((a.translation - b.translation).norm(), 1e-6) << name << " frame " << f << "\n" << text;
      EXPECT_LE(a.rotation.angularDistance(b.rotation), 1e-6) << name << " frame " << f;
    }
  }
}

// What a BVH reader could not read back is refused, not written as "nan":
// a NaN among finite translations (which a maxCoeff test lets through,
// corpus/exporters/crash-bvh-nan-translation-passed-maxcoeff) and a frame
// time of 2.5e-308 s (read back as 0).
TEST(WriteBvh, RefusesValuesItsReadersCannotHold) {
  std::vector<JointDef> joints(2);
  joints[0].name = "root";
  joints[1].name = "hip";
  joints[1].parent = 0;
  joints[1].rest.translation = {0, 0.1, 0};
  Motion good;
  good.skeleton = std::make_shared<const Skeleton>(joints);
  good.frames.assign(3, std::vector<Transform>(2));
  EXPECT_NO_THROW(WriteBvh(good));
  Motion m = good;
  m.frames[2][0].translation = {-2, std::nan(""), 2};
  EXPECT_THROW(WriteBvh(m), std::invalid_argument);
  m = good;
  m.frames[1][1].rotation = Eigen::Quaterniond(0, 0, 0, 0);
  EXPECT_THROW(WriteBvh(m), std::invalid_argument);
  m = good;
  m.frames[1][1].translation.x() = 1e300;
  EXPECT_NO_THROW(WriteBvh(m));
  EXPECT_THROW(WriteBvh(m, 1e10), std::invalid_argument);  // infinite once scaled
  EXPECT_THROW(WriteBvh(good, std::nan("")), std::invalid_argument);
  for (const double t : {2.5e-308, 0.0, -1.0, HUGE_VAL, kMaxFrameTime * 2}) {
    m = good;
    m.frame_time = t;
    EXPECT_THROW(WriteBvh(m), std::invalid_argument) << t;
  }
}

// A character name with a comma, quote or line break is one CSV field, so
// that every row has the header's fields.
TEST(WriteReportCsv, QuotesNamesThatWouldSplitAField) {
  std::vector<FrameReport> report(3);
  for (int i = 0; i < 3; ++i) report[static_cast<size_t>(i)].character = i;
  const std::string csv = WriteReportCsv(report, {"a,b", "say \"hi\"", "two\nlines"});
  EXPECT_NE(csv.find("\n0,\"a,b\","), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0,\"say \"\"hi\"\"\","), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0,\"two\nlines\","), std::string::npos) << csv;
}

// A BVH file read the two ways readers differ on: position channels as the
// joint's whole translation (Blender, assimp), or added to its OFFSET
// (three.js). Joint world positions per frame, by joint in file order.
struct BvhPositions {
  std::vector<std::string> names;                    // file order
  std::vector<std::vector<Eigen::Vector3d>> frames;  // [frame][joint]
};

struct BvhJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<std::string> channels;
};

BvhPositions ReadBvhPositions(const std::string& text, bool add_offset) {
  std::istringstream in(text);
  std::vector<BvhJoint> joints;
  std::vector<int> open;  // joint of each open brace; -1: an End Site
  std::string word;
  while (in >> word && word != "MOTION") {
    if (word == "ROOT" || word == "JOINT") {
      BvhJoint j;
      in >> j.name;
      j.parent = open.empty() ? -1 : open.back();
      joints.push_back(j);
      in >> word;  // {
      open.push_back(static_cast<int>(joints.size()) - 1);
    } else if (word == "End") {
      in >> word >> word;  // Site {
      open.push_back(-1);
    } else if (word == "OFFSET") {
      Eigen::Vector3d o;
      in >> o.x() >> o.y() >> o.z();
      if (open.back() >= 0) joints[static_cast<size_t>(open.back())].offset = o;
    } else if (word == "CHANNELS") {
      int n = 0;
      in >> n;
      for (int k = 0; k < n; ++k) {
        in >> word;
        joints[static_cast<size_t>(open.back())].channels.push_back(word);
      }
    } else if (word == "}") {
      open.pop_back();
    }
  }
  int frames = 0;
  double frame_time = 0;
  in >> word >> frames >> word >> word >> frame_time;  // Frames: N Frame Time: T
  BvhPositions out;
  for (const BvhJoint& j : joints) out.names.push_back(j.name);
  for (int f = 0; f < frames; ++f) {
    std::vector<Eigen::Isometry3d> world(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) {
      const BvhJoint& b = joints[j];
      Eigen::Vector3d position = b.offset, channel = Eigen::Vector3d::Zero();
      bool has_position = false;
      Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
      for (const std::string& c : b.channels) {
        double v = 0;
        in >> v;
        const int axis = c[0] - 'X';
        if (c.find("position") != std::string::npos) {
          channel[axis] = v;
          has_position = true;
        } else {
          rotation = rotation * Eigen::AngleAxisd(Deg(v), Eigen::Vector3d::Unit(axis));
        }
      }
      if (has_position) position = add_offset ? Eigen::Vector3d(b.offset + channel) : channel;
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      local.translate(position).rotate(rotation);
      world[j] = b.parent < 0 ? local : world[static_cast<size_t>(b.parent)] * local;
    }
    std::vector<Eigen::Vector3d> positions;
    for (const Eigen::Isometry3d& w : world) positions.push_back(w.translation());
    out.frames.push_back(std::move(positions));
  }
  return out;
}

// Both readings of the file, and the motion itself, put every joint at the
// same place in every frame (the root's OFFSET is 0 0 0).
void ExpectBvhReadersAgree(const Motion& motion) {
  const std::string text = WriteBvh(motion);
  EXPECT_NE(text.find("ROOT"), std::string::npos);
  const BvhPositions absolute = ReadBvhPositions(text, false);
  const BvhPositions added = ReadBvhPositions(text, true);
  ASSERT_EQ(absolute.frames.size(), motion.frames.size());
  ASSERT_EQ(added.frames.size(), motion.frames.size());
  const Skeleton& s = *motion.skeleton;
  std::vector<int> joint_of;  // skeleton joint of each file joint
  for (const std::string& name : absolute.names) {
    int j = s.Find(name);
    for (int k = 0; j < 0 && k < s.joint_count(); ++k) {
      std::string bvh = s.name(k);
      for (char& c : bvh)
        if (c == ' ') c = '_';
      if (bvh == name) j = k;
    }
    ASSERT_GE(j, 0) << name;
    joint_of.push_back(j);
  }
  EXPECT_GT(joint_of.size(), 10u);
  for (size_t f = 0; f < motion.frames.size(); ++f) {
    std::vector<Transform> model(motion.frames[f].size());
    for (int j = 0; j < s.joint_count(); ++j) {
      const Transform& local = motion.frames[f][static_cast<size_t>(j)];
      model[static_cast<size_t>(j)] = s.parent(j) < 0 ? local : model[static_cast<size_t>(s.parent(j))] * local;
    }
    for (size_t i = 0; i < joint_of.size(); ++i) {
      const Eigen::Vector3d& a = absolute.frames[f][i];
      ASSERT_LE((a - added.frames[f][i]).norm(), 1e-6) << absolute.names[i] << " frame " << f;
      ASSERT_LE((a - model[static_cast<size_t>(joint_of[i])].translation).norm(), 1e-6)
          << absolute.names[i] << " frame " << f;
    }
  }
}

TEST(WriteBvh, ReadersThatAddTheRootOffsetAndReadersThatReplaceItAgree) {
  ImportOptions o;
  o.scale = 0.0254 / 0.45;
  const ImportedCharacter cmu = ImportCharacter(kModels + "/BVH/01_01.bvh", o);
  // The root's rest offset made the frame-0 stance, as a file that does not
  // stand its rest skeleton at the origin has it.
  std::vector<JointDef> joints;
  for (int j = 0; j < cmu.skeleton->joint_count(); ++j)
    joints.push_back({cmu.skeleton->name(j), cmu.skeleton->parent(j), cmu.skeleton->rest_local(j)});
  joints[0].rest.translation = cmu.frames[0][0].translation;
  Motion m;
  m.skeleton = std::make_shared<const Skeleton>(std::move(joints));
  m.frame_time = cmu.frame_time;
  m.frames.assign(cmu.frames.begin(), cmu.frames.begin() + 120);
  ASSERT_GT(m.skeleton->rest_local(0).translation.norm(), 0.5);
  ExpectBvhReadersAgree(m);
  EXPECT_NE(WriteBvh(m).find("ROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 "), std::string::npos);
}

// A run of the built-in character: its pelvis, an inner joint 0.95 m above
// the root at rest, moves with the body behaviors (position channels).
TEST(WriteBvh, ARunOfTheBuiltInCharacterReadsTheSameBothWays) {
  auto scene = std::make_shared<const Scene>(LoadScene(kScenes + "/figure10.xml"));
  const SceneRecording rec = RunScene(scene);
  ASSERT_EQ(rec.motions.size(), 3u);
  for (const Motion& m : rec.motions) {
    const int pelvis = m.skeleton->Find("pelvis");
    ASSERT_GT(m.skeleton->parent(pelvis), -1);
    ASSERT_GT(m.skeleton->rest_local(pelvis).translation.norm(), 0.5);
    ExpectBvhReadersAgree(m);
    EXPECT_NE(WriteBvh(m).find("JOINT pelvis\n\t{\n\t\tOFFSET 0 0 0\n\t\tCHANNELS 6 "), std::string::npos);
  }
}

TEST(RunScene, RecordsMotionAndReportThatExport) {
  auto scene = std::make_shared<const Scene>(LoadScene(kScenes + "/figure11.xml"));
  const SceneRecording rec = RunScene(scene);
  ASSERT_EQ(rec.motions.size(), 1u);
  const int steps = static_cast<int>(std::ceil(scene->end_time * scene->output.fps - 1e-9));
  EXPECT_EQ(rec.motions[0].frames.size(), static_cast<size_t>(steps + 1));
  EXPECT_EQ(rec.report.size(), static_cast<size_t>(steps));
  ExpectBvhRoundTrip(rec.motions[0], "reach_figure11.bvh");

  const std::string csv = WriteReportCsv(rec.report, rec.names);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::string expected = "time,character,status,stage";
  for (const char* side : {"right", "left"})
    for (const char* field : {"active", "goal_x", "goal_y", "goal_z", "achieved_x", "achieved_y", "achieved_z", "error",
                              "status", "swivel_deg", "tests", "arrived"})
      expected += std::string(",") + side + "_" + field;
  expected += ",feet_error,weight,weight_used,corrections,body_collides,solve_us";
  EXPECT_EQ(line, expected);
  const auto split = [](const std::string& row) {
    std::vector<std::string> fields;
    std::istringstream cells(row);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    return fields;
  };
  const size_t columns = split(expected).size();
  ASSERT_EQ(columns, 34u);
  // Numbers are written shortest round-trip: they read back exactly.
  const auto number = [](const std::string& cell) { return std::stod(cell); };
  size_t rows = 0;
  int reached = 0;
  for (; std::getline(in, line); ++rows) {
    ASSERT_LT(rows, rec.report.size());
    const FrameReport& r = rec.report[rows];
    const std::vector<std::string> f = split(line);
    ASSERT_EQ(f.size(), columns) << line;
    EXPECT_EQ(number(f[0]), r.time) << line;
    EXPECT_EQ(f[1], "hero");
    EXPECT_EQ(f[2], ToString(r.status));
    EXPECT_EQ(f[3], ToString(r.stage));
    for (size_t h = 0; h < 2; ++h) {
      const HandReport& hr = r.hands[h];
      const size_t b = 4 + 12 * h;
      EXPECT_EQ(f[b], hr.active ? "1" : "0");
      const Eigen::Vector3d goal(number(f[b + 1]), number(f[b + 2]), number(f[b + 3]));
      const Eigen::Vector3d achieved(number(f[b + 4]), number(f[b + 5]), number(f[b + 6]));
      EXPECT_EQ(goal, hr.goal_ws) << line;
      EXPECT_EQ(achieved, hr.achieved_ws) << line;
      EXPECT_EQ(number(f[b + 7]), hr.error);
      if (hr.active) {
        EXPECT_NEAR(hr.error, (goal - achieved).norm(), 1e-12) << line;
      }
      EXPECT_EQ(f[b + 8], ToString(hr.status));
      EXPECT_NEAR(number(f[b + 9]), ToDeg(hr.swivel), 1e-9);
      EXPECT_EQ(f[b + 10], std::to_string(hr.tests));
      EXPECT_EQ(f[b + 11], hr.arrived ? "1" : "0");
      if (h == 0 && hr.active && hr.status == LimbStatus::kReached && hr.error < 1e-9) ++reached;
    }
    EXPECT_EQ(number(f[28]), r.feet_error);
    EXPECT_LT(r.feet_error, 1e-6);
    EXPECT_EQ(number(f[29]), r.weight);
    EXPECT_EQ(number(f[30]), r.weight_used);
    EXPECT_EQ(f[31], std::to_string(r.corrections));
    EXPECT_EQ(f[32], r.body_collides ? "1" : "0");
    EXPECT_NEAR(number(f[33]), r.seconds * 1e6, 0.051);
    EXPECT_GE(number(f[33]), 0);
  }
  EXPECT_EQ(rows, static_cast<size_t>(steps));
  EXPECT_GT(reached, steps / 2);  // the right hand is on its goal most of the run
}

// A scene made in code past the loader's limits: RunScene says so instead
// of sizing a vector from an overflowed step count (std::length_error).
TEST(RunScene, ARunPastTheLimitsIsAnErrorBeforeItStarts) {
  Scene s = LoadScene(kScenes + "/figure11.xml");
  s.end_time = 1e9;
  auto scene = std::make_shared<const Scene>(std::move(s));
  try {
    (void)RunScene(scene);
    FAIL() << "ran";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a run lasts at most 86400 s"), std::string::npos) << e.what();
  }
}

TEST(CheckWritable, SaysWhyAFileCannotBeWrittenAndLeavesNoTrace) {
  const std::string dir = TempPath("reach_check_writable");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string fresh = dir + "/new.csv";
  EXPECT_EQ(CheckWritable(fresh), "");
  EXPECT_FALSE(std::filesystem::exists(fresh));  // removed again
  const std::string existing = dir + "/old.csv";
  { std::ofstream(existing) << "keep"; }
  EXPECT_EQ(CheckWritable(existing), "");
  std::ifstream in(existing);
  std::string kept;
  in >> kept;
  EXPECT_EQ(kept, "keep");  // not truncated
  EXPECT_EQ(CheckWritable(dir + "/" + std::string(300, 'n') + ".csv"),
            "cannot write " + dir + "/" + std::string(300, 'n') + ".csv: File name too long");
  EXPECT_EQ(CheckWritable(dir), "cannot write " + dir + ": Is a directory");
  EXPECT_EQ(CheckWritable(dir + "/missing/x.csv"), "cannot write " + dir + "/missing/x.csv: No such file or directory");
  std::filesystem::remove_all(dir);
}

TEST(CharacterPath, SuffixesTheNameOnlyForSeveralCharacters) {
  EXPECT_EQ(CharacterPath("out/run.bvh", "a", 1), "out/run.bvh");
  EXPECT_EQ(CharacterPath("out/run.bvh", "tired", 3), "out/run_tired.bvh");
}

TEST(FramePath, FormatsTheFrameNumberWithItsFlagsAndWidth) {
  EXPECT_EQ(FramePath("shots/f_%04d.png", 7), "shots/f_0007.png");
  EXPECT_EQ(FramePath("f%d.png", 1234), "f1234.png");
  EXPECT_EQ(FramePath("f%u.png", 12), "f12.png");
  EXPECT_EQ(FramePath("%-3i|", 5), "5  |");
  EXPECT_EQ(FramePath("%.3d", 5), "005");
  EXPECT_EQ(FramePath("100%%_%02d%%.png", 3), "100%_03%.png");
  EXPECT_EQ(FramePath("d_%03d/img.png", 42), "d_042/img.png");
}

TEST(FramePath, RejectsPatternsWithoutExactlyOneIntegerConversion) {
  for (const char* bad : {"f.png", "f_%%.png", "%d_%d.png", "f_%s.png", "f_%ld.png", "f_%f.png", "f_%",
                          "f_%04", "f_%123d.png", "f_%.100d.png", "f_%n.png", "f_%#x.png", "f_%*d.png"}) {
    EXPECT_THROW(FramePath(bad, 0), std::invalid_argument) << bad;
  }
}

TEST(FramePath, TheSceneLoaderRejectsABadFramesPattern) {
  const std::string xml = "<scene version=\"1\">\n  <output frames=\"shots/f_%s.png\"/>\n</scene>\n";
  try {
    ReadScene(xml, "bad_frames.xml");
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.message().find("<output> 'frames': frame pattern 'shots/f_%s.png'"), std::string::npos)
        << e.message();
  }
  const SceneDesc good =
      ReadScene("<scene version=\"1\"><output frames=\"shots/f_%04d.png\"/></scene>", "good.xml");
  EXPECT_EQ(good.output.frames, "shots/f_%04d.png");
}

}  // namespace
}  // namespace reach
