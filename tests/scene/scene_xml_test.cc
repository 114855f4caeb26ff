#include "reach/scene/scene_xml.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include "reach/scene/load_error.h"
#include "reach/scene/recorder.h"
#include "reach/scene/scene_limits.h"
#include "support/temp_path.h"

namespace reach {
namespace {

using testing::TempPath;

const std::string kResources = REACH_SOURCE_DIR "/resources";

std::vector<std::string> FilesIn(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".xml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SceneXml, EveryResourceSceneRoundTrips) {
  const std::vector<std::string> files = FilesIn(kResources + "/scenes");
  ASSERT_GE(files.size(), 4u);  // example, default, figure10, figure11
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const SceneDesc a = ReadSceneFile(file);
    const std::string text = WriteScene(a);
    const SceneDesc b = ReadScene(text, file);
    EXPECT_TRUE(a == b) << text;
    // And the written text is a fixed point.
    EXPECT_EQ(WriteScene(b), text);
  }
}

TEST(SceneXml, EveryResourceBehaviorRoundTrips) {
  const std::vector<std::string> files = FilesIn(kResources + "/behaviors");
  ASSERT_GE(files.size(), 3u);  // normal, tired, head_left_arm
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const BehaviorDesc a = ReadBehaviorFile(file);
    EXPECT_FALSE(a.keys.empty());
    const std::string text = WriteBehavior(a);
    const BehaviorDesc b = ReadBehavior(text, file);
    EXPECT_TRUE(a == b) << text;
    EXPECT_EQ(WriteBehavior(b), text);
  }
}

TEST(SceneXml, SaveThenLoadFromDiskGivesTheSameScene) {
  const std::string file = kResources + "/scenes/example.xml";
  const SceneDesc a = ReadSceneFile(file);
  // Saved next to nothing: the paths use variables, so they still resolve.
  const std::string out = TempPath("reach_scene_roundtrip.xml");
  XmlReadOptions options;
  options.variables["scene_dir"] = kResources + "/scenes";
  SaveScene(a, out);
  const SceneDesc b = ReadSceneFile(out, options);
  EXPECT_TRUE(a == b);
  std::filesystem::remove(out);
}

TEST(SceneXml, ExampleHasEveryElement) {
  const SceneDesc s = ReadSceneFile(kResources + "/scenes/example.xml");
  EXPECT_EQ(s.name, "example");
  ASSERT_EQ(s.variables.size(), 1u);
  ASSERT_EQ(s.characters.size(), 1u);
  const CharacterDesc& c = s.characters[0];
  EXPECT_EQ(c.asset, "${assimp_models}/X/BCN_Epileptic.X");
  EXPECT_TRUE(c.ground);
  ASSERT_EQ(c.limbs.size(), 1u);
  EXPECT_EQ(c.limbs[0].kind, LimbKind::kRightArm);
  ASSERT_TRUE(c.limbs[0].limits.base_swing.has_value());
  ASSERT_EQ(c.aliases.size(), 1u);
  EXPECT_EQ(c.body_parts.fit, PartFit::kMesh);
  EXPECT_EQ(c.body_parts.parts.size(), 2u);
  EXPECT_EQ(c.initial.limbs.size(), 2u);
  EXPECT_EQ(c.initial.joints.size(), 1u);
  ASSERT_EQ(c.behaviors.size(), 2u);
  EXPECT_FALSE(c.behaviors[0].file.empty());
  ASSERT_TRUE(c.behaviors[1].inline_behavior.has_value());
  EXPECT_EQ(c.behaviors[1].inline_behavior->keys.size(), 2u);
  EXPECT_EQ(c.behaviors[1].inline_behavior->frame_keys.size(), 1u);
  EXPECT_EQ(s.obstacles.size(), 4u);
  ASSERT_TRUE(s.physics.has_value());
  ASSERT_EQ(s.bodies.size(), 6u);
  std::set<BodyShapeKind> shapes;
  std::set<MotionType> motions;
  for (const BodyDesc& b : s.bodies) {
    shapes.insert(b.shape);
    motions.insert(b.motion);
  }
  EXPECT_EQ(shapes.size(), 5u);  // one of each
  EXPECT_EQ(motions.size(), 3u);
  EXPECT_EQ(s.tasks.size(), 3u);
  ASSERT_TRUE(s.camera.has_value());
  EXPECT_EQ(s.output.files.at("bvh"), "out/example/named/example.bvh");
  EXPECT_EQ(s.output.files.at("gltf"), "out/example/named/example.gltf");
  EXPECT_EQ(s.output.duration, 4.0);
}

// Random scene data: written and read back, it is the same data, bit for bit.
// Each export format is named by its own <output> attribute, read and
// written back; the formats' names and extensions are distinct.
TEST(SceneXml, EveryExportFormatIsAnOutputAttribute) {
  std::set<std::string> names, extensions;
  for (const FileFormat* f : FileFormats()) {
    SCOPED_TRACE(f->name);
    EXPECT_TRUE(names.insert(f->name).second);
    EXPECT_TRUE(extensions.insert(f->extension).second);
    EXPECT_EQ(FindFileFormat(f->name), f);
    const std::string path = std::string("out/x") + f->extension;
    const SceneDesc s = ReadScene("<scene version=\"1\"><output " + std::string(f->name) + "=\"" + path + "\"/></scene>",
                                  "formats.xml");
    ASSERT_EQ(s.output.files.size(), 1u);
    EXPECT_EQ(s.output.files.at(f->name), path);
    EXPECT_TRUE(ReadScene(WriteScene(s), "formats.xml") == s);
  }
  EXPECT_EQ(names.size(), 3u);  // csv, bvh, gltf
  EXPECT_EQ(FindFileFormat("obj"), nullptr);
}

TEST(SceneXml, RandomScenesRoundTripExactly) {
  const uint64_t seed = 20240611;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-10, 10);
  std::uniform_real_distribution<double> pos(0.001, 5);
  // Angles within the free-angle range of both units (2 pi rad, 360 degrees).
  std::uniform_real_distribution<double> angle(-6.28, 6.28);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    SceneDesc s;
    s.name = "random";
    s.angles = trial % 2 == 0 ? AngleUnit::kDegrees : AngleUnit::kRadians;
    CharacterDesc c;
    c.name = "c";
    c.asset = kBuiltinDefaultCharacter;
    c.placement.position = {u(rng), u(rng), u(rng)};
    c.placement.rotation.kind = RotationDesc::Kind::kEuler;
    c.placement.rotation.euler = {angle(rng), angle(rng), angle(rng)};
    c.right_weight = std::uniform_real_distribution<double>(0, 1)(rng);
    LimbConfig config;
    for (int i = 0; i < 7; ++i) config[i] = angle(rng);
    c.initial.limbs.push_back({LimbKind::kLeftLeg, config, {}});
    c.initial.joints.push_back({"pelvis.translation", JointType::kRootTranslation, {u(rng), u(rng), u(rng)}, {}});
    if (trial % 4 != 3) c.initial.relax = static_cast<InitialPostureDesc::Relax>(trial % 4);
    BehaviorRefDesc r;
    r.arm = LimbKind::kRightArm;
    BehaviorDesc b;
    b.arm = LimbKind::kRightArm;
    b.angles = s.angles;
    b.layout.push_back({"spine_01", JointType::kBall, {}});
    b.layout.push_back({"lowerarm_l", JointType::kEuler2, {}});
    b.weight.kind = WeightKind::kQuadratic;
    b.weight.k = std::uniform_real_distribution<double>(0.01, 1)(rng);
    b.weight.arm_length = pos(rng);
    for (int k = 0; k < 5; ++k) {
      BehaviorKeyDesc key;
      key.swing = {angle(rng) / 2, angle(rng) / 8 + 0.4 * k};
      key.joints.push_back({"spine_01", {angle(rng), angle(rng), angle(rng)}, {}});
      key.joints.push_back({"lowerarm_l", {angle(rng), angle(rng)}, {}});
      if (k % 2 == 0) key.swivel = SwivelDesc{0.5, -1, 2, {}};
      b.keys.push_back(key);
    }
    r.inline_behavior = b;
    c.behaviors.push_back(r);
    s.characters.push_back(c);
    ObstacleDesc o;
    o.name = "box";
    o.pose.position = {u(rng), u(rng), u(rng)};
    const Eigen::Vector4d q = Eigen::Quaterniond::UnitRandom().coeffs();  // x y z w
    o.pose.rotation.kind = RotationDesc::Kind::kQuaternion;
    o.pose.rotation.quaternion = {q[3], q[0], q[1], q[2]};
    o.half_extents = {pos(rng), pos(rng), pos(rng)};
    if (trial % 10 == 0) {  // the ends of the ranges (scene_limits.h) read back too
      o.pose.position = {kMaxCoordinate, -kMaxCoordinate, 0};
      o.half_extents = {kMaxObstacleSize, std::nextafter(0.0, 1.0), 1};
    }
    s.obstacles.push_back(o);
    if (trial % 3 != 0) {
      PhysicsDesc p;
      p.gravity = {u(rng), u(rng), u(rng)};
      p.rate = std::uniform_real_distribution<double>(10, 10000)(rng);
      p.max_substeps = 1 + trial % 7;
      p.sleeping = trial % 2 == 0;
      p.friction = pos(rng);
      p.restitution = std::uniform_real_distribution<double>(0, 1)(rng);
      s.physics = p;
    }
    for (int k = 0; k < 1 + trial % 5; ++k) {
      BodyDesc body;
      body.name = "body" + std::to_string(k);
      body.shape = static_cast<BodyShapeKind>(k % 5);
      body.motion = body.shape == BodyShapeKind::kMesh ? MotionType::kStatic
                                                      : static_cast<MotionType>((trial + k) % 3);
      // Only what the shape uses is written.
      if (body.shape == BodyShapeKind::kBox) body.half_extents = {pos(rng), pos(rng), pos(rng)};
      if (body.shape == BodyShapeKind::kSphere || body.shape == BodyShapeKind::kCapsule) body.radius = pos(rng);
      if (body.shape == BodyShapeKind::kCapsule) body.half_length = pos(rng);
      body.ground = body.motion == MotionType::kStatic && trial % 2 == 1;
      if (body.shape == BodyShapeKind::kHull) {
        for (int i = 0; i < 5; ++i) body.points.emplace_back(u(rng), u(rng), u(rng));
      }
      if (body.shape == BodyShapeKind::kMesh) {
        body.file = "${resources}/meshes/environment.obj";
        body.scale = pos(rng);
        body.up = UpAxis::kZ;
      }
      if (body.motion != MotionType::kStatic && trial % 2 == 0) body.mass = pos(rng);
      body.friction = pos(rng);
      body.restitution = std::uniform_real_distribution<double>(0, 1)(rng);
      body.rolling_friction = pos(rng);
      body.linear_damping = std::uniform_real_distribution<double>(0, 1)(rng);
      body.angular_damping = std::uniform_real_distribution<double>(0, 1)(rng);
      body.pose.position = {u(rng), u(rng), u(rng)};
      body.pose.rotation.kind = RotationDesc::Kind::kEuler;
      body.pose.rotation.euler = {angle(rng), angle(rng), angle(rng)};
      if (body.motion == MotionType::kDynamic) {
        body.velocity = {u(rng), u(rng), u(rng)};
        body.angular_velocity = {u(rng), u(rng), u(rng)};
      }
      if (body.motion == MotionType::kKinematic) {
        double time = pos(rng);
        for (int i = 0; i < 3; ++i) {
          PathKeyDesc key;
          key.time = time;
          key.pose.position = {u(rng), u(rng), u(rng)};
          key.pose.rotation.kind = RotationDesc::Kind::kQuaternion;
          const Eigen::Vector4d kq = Eigen::Quaterniond::UnitRandom().coeffs();
          key.pose.rotation.quaternion = {kq[3], kq[0], kq[1], kq[2]};
          body.path.push_back(key);
          time += pos(rng);
        }
        body.path_end = trial % 2 == 0 ? PathEnd::kLoop : PathEnd::kHold;
      }
      s.bodies.push_back(body);
    }
    TaskDesc t;
    t.character = "c";
    t.position = {u(rng), u(rng), u(rng)};
    t.start = trial % 10 == 0 ? kMaxSceneTime / 4 : pos(rng);
    t.duration = pos(rng);
    t.hold = pos(rng);
    s.tasks.push_back(t);
    // Then a grasp, a place, a release or a reach on a body, as each takes.
    TaskDesc h;
    h.character = "c";
    h.start = t.start + pos(rng);
    std::string takeable;
    for (const BodyDesc& other : s.bodies)
      if (other.motion != MotionType::kStatic) takeable = other.name;
    switch (trial % 4) {
      case 0: h.kind = takeable.empty() ? TaskDesc::Kind::kRelease : TaskDesc::Kind::kGrasp; break;
      case 1: h.kind = TaskDesc::Kind::kPlace; break;
      case 2: h.kind = TaskDesc::Kind::kRelease; break;
      default: h.kind = TaskDesc::Kind::kReach; break;
    }
    if (h.kind != TaskDesc::Kind::kRelease) h.position = {u(rng), u(rng), u(rng)};
    if (h.kind == TaskDesc::Kind::kGrasp || (h.kind == TaskDesc::Kind::kReach && !takeable.empty()))
      h.body = takeable;
    if (h.kind == TaskDesc::Kind::kPlace || (h.kind == TaskDesc::Kind::kReach && h.body.empty()))
      h.duration = pos(rng);
    if (h.kind == TaskDesc::Kind::kPlace || h.kind == TaskDesc::Kind::kReach) h.hold = pos(rng);
    s.tasks.push_back(h);
    // Some of the export formats named in <output>.
    for (size_t k = 0; k < FileFormats().size(); ++k) {
      const FileFormat& f = *FileFormats()[k];
      if ((trial >> k) % 2 == 0) s.output.files[f.name] = "out/" + std::to_string(trial) + f.extension;
    }
    const std::string text = WriteScene(s);
    const SceneDesc back = ReadScene(text, "random.xml");
    EXPECT_TRUE(back == s) << text;
  }
}

TEST(SceneXml, VariablesExpandAndUnknownOnesAreErrors) {
  std::map<std::string, std::string> v = {{"a", "x"}, {"b", "y/z"}};
  EXPECT_EQ(ExpandVariables("${a}/${b}.obj", v, {"f.xml", 3}), "x/y/z.obj");
  try {
    ExpandVariables("${nope}/m.obj", v, {"f.xml", 3});
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.message().find("unknown variable ${nope}"), std::string::npos) << e.what();
  }
}

TEST(SceneXml, DoubledDollarIsALiteralDollar) {
  const std::map<std::string, std::string> v = {{"a", "x"}};
  EXPECT_EQ(ExpandVariables("${a}/$$1/$$${a}$$", v, {"f.xml", 3}), "x/$1/$x$");
  // A literal '$' in a variable's value is not expanded again when used.
  const SceneDesc s = ReadScene(
      "<scene version=\"1\">\n"
      "  <variable name=\"price\" value=\"$${a}\"/>\n"
      "  <obstacles><mesh name=\"m\" file=\"${price}.obj\"/></obstacles>\n"
      "</scene>\n",
      "/tmp/s.xml", XmlReadOptions{{}, false});
  EXPECT_EQ(s.obstacles[0].file, "${price}.obj");
  EXPECT_EQ(s.variables[0].value, "$${a}");
  // Written back as read: "$$" survives the round trip.
  EXPECT_TRUE(ReadScene(WriteScene(s), "/tmp/s.xml", XmlReadOptions{{}, false}) == s);
}

// Each variable doubles the one before: the first past kMaxExpandedLength
// fails at its own line, long before memory is in danger.
TEST(SceneXml, VariableBombStopsAtTheFirstVariablePastTheLengthLimit) {
  std::string xml = "<scene version=\"1\">\n  <variable name=\"v0\" value=\"x\"/>\n";
  for (int i = 1; i <= 60; ++i)
    xml += "  <variable name=\"v" + std::to_string(i) + "\" value=\"${v" + std::to_string(i - 1) + "}${v" +
           std::to_string(i - 1) + "}\"/>\n";
  xml += "</scene>\n";
  try {
    ReadScene(xml, "bomb.xml");
    FAIL() << "read without an error";
  } catch (const LoadError& e) {
    // v12 is 4096 characters, v13 the first longer: the 14th variable, line 15.
    EXPECT_EQ(e.line(), 15) << e.what();
    EXPECT_NE(e.message().find("<variable> 'v13'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("more than 4096 characters"), std::string::npos) << e.what();
  }
}

TEST(SceneXml, VariableChainsDeeperThanTheLimitFailAtTheirLine) {
  std::string xml = "<scene version=\"1\">\n  <variable name=\"d0\" value=\"x\"/>\n";
  for (int i = 1; i <= kMaxVariableDepth + 1; ++i)
    xml += "  <variable name=\"d" + std::to_string(i) + "\" value=\"${d" + std::to_string(i - 1) + "}/y\"/>\n";
  xml += "</scene>\n";
  try {
    ReadScene(xml, "deep.xml");
    FAIL() << "read without an error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), kMaxVariableDepth + 3) << e.what();  // d17, the 18th variable
    EXPECT_NE(e.message().find("levels of variables; at most " + std::to_string(kMaxVariableDepth)),
              std::string::npos)
        << e.what();
  }
  // One level less reads.
  xml = "<scene version=\"1\">\n  <variable name=\"d0\" value=\"x\"/>\n";
  for (int i = 1; i <= kMaxVariableDepth; ++i)
    xml += "  <variable name=\"d" + std::to_string(i) + "\" value=\"${d" + std::to_string(i - 1) + "}/y\"/>\n";
  EXPECT_NO_THROW(ReadScene(xml + "</scene>\n", "deep.xml"));
}

// The same scene in every encoding and line end the reader takes reads as
// the same data, and its errors are at the same lines.
std::string Utf16(const std::string& utf8, bool big_endian, bool bom) {
  std::string out = bom ? (big_endian ? "\xFE\xFF" : "\xFF\xFE") : "";
  for (size_t i = 0; i < utf8.size();) {
    const auto b = static_cast<unsigned char>(utf8[i]);
    uint32_t c = b;
    int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : 0;
    if (extra > 0) c = b & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) c = (c << 6) | (static_cast<unsigned char>(utf8[i + static_cast<size_t>(k)]) & 0x3F);
    i += static_cast<size_t>(extra) + 1;
    auto unit = [&](uint32_t u) {
      const char hi = static_cast<char>(u >> 8), lo = static_cast<char>(u & 0xFF);
      out += big_endian ? std::string{hi, lo} : std::string{lo, hi};
    };
    if (c >= 0x10000) {
      unit(0xD800 + ((c - 0x10000) >> 10));
      unit(0xDC00 + ((c - 0x10000) & 0x3FF));
    } else {
      unit(c);
    }
  }
  return out;
}

std::string WithLineEnds(const std::string& text, const std::string& end) {
  std::string out;
  for (char c : text) out += c == '\n' ? end : std::string(1, c);
  return out;
}

TEST(SceneXml, EncodingsAndLineEndsReadAsTheSameScene) {
  const std::string file = kResources + "/scenes/example.xml";
  std::ifstream in(file, std::ios::binary);
  const std::string utf8((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const SceneDesc reference = ReadScene(utf8, file);
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"UTF-8 BOM", "\xEF\xBB\xBF" + utf8},
      {"UTF-16LE BOM", Utf16(utf8, false, true)},
      {"UTF-16BE BOM", Utf16(utf8, true, true)},
      {"UTF-16LE", Utf16(utf8, false, false)},
      {"UTF-16BE", Utf16(utf8, true, false)},
      {"CRLF", WithLineEnds(utf8, "\r\n")},
      {"CR", WithLineEnds(utf8, "\r")},
      {"UTF-16LE CRLF", Utf16(WithLineEnds(utf8, "\r\n"), false, true)}};
  for (const auto& [name, text] : variants) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(ReadScene(text, file) == reference);
  }
  // A name outside the BMP survives UTF-16's surrogate pairs.
  const std::string emoji = "<scene version=\"1\" name=\"\xF0\x9F\x99\x82 r\xC3\xA9sum\xC3\xA9\"/>";
  EXPECT_EQ(ReadScene(Utf16(emoji, false, true), "e.xml").name, "\xF0\x9F\x99\x82 r\xC3\xA9sum\xC3\xA9");
}

// Random errors placed at random lines of random files, in random line ends:
// the error is always reported at the line it is on.
TEST(SceneXml, ErrorLinesAreRightForEveryLineEnd) {
  const uint64_t seed = 20240917;
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    const int before = static_cast<int>(rng() % 30), blank = static_cast<int>(rng() % 3);
    std::string xml = "<scene version=\"1\">\n";
    for (int i = 0; i < before; ++i)
      xml += i % 3 == 0 ? "  <!-- a comment\n  over two lines -->\n" : "  <variable name=\"v" + std::to_string(i) + "\" value=\"x\"/>\n";
    for (int i = 0; i < blank; ++i) xml += "\n";
    const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.end(), '\n'));
    xml += "  <kettle/>\n</scene>\n";
    const char* ends[] = {"\n", "\r\n", "\r"};
    const std::string text = WithLineEnds(xml, ends[rng() % 3]);
    const std::string encoded = rng() % 2 == 0 ? text : Utf16(text, rng() % 2 == 0, rng() % 2 == 0);
    try {
      ReadScene(encoded, "lines.xml");
      ADD_FAILURE() << "read without an error";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

LoadError ReadFileError(const std::string& path) {
  try {
    ReadSceneFile(path);
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << path << " read without an error";
  return LoadError(path, -1, "");
}

TEST(SceneXmlFile, ADirectorySaysSo) {
  const LoadError e = ReadFileError(kResources + "/scenes");
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(e.message().find("is a directory, not a file"), std::string::npos) << e.what();
}

TEST(SceneXmlFile, AMissingFileSaysSo) {
  const LoadError e = ReadFileError(kResources + "/scenes/nowhere.xml");
  EXPECT_NE(e.message().find("file not found: "), std::string::npos) << e.what();
}

TEST(SceneXmlFile, AnEmptyFileSaysSo) {
  const std::string path = TempPath("reach_empty_scene.xml");
  std::ofstream(path).close();
  const LoadError e = ReadFileError(path);
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(e.message().find("the file is empty; expected a <scene> element"), std::string::npos) << e.what();
  std::filesystem::remove(path);
}

// A FIFO would block a reader for ever: it is refused without being opened.
TEST(SceneXmlFile, AFifoIsRefusedWithoutWaiting) {
  const std::string path = TempPath("reach_scene_fifo.xml");
  std::filesystem::remove(path);
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const LoadError e = ReadFileError(path);
  EXPECT_NE(e.message().find("is not a regular file (a device, FIFO or socket)"), std::string::npos) << e.what();
  std::filesystem::remove(path);
}

TEST(SceneXmlFile, AnUnreadableFileSaysWhy) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  const std::string path = TempPath("reach_unreadable_scene.xml");
  std::ofstream(path) << "<scene version=\"1\"/>";
  std::filesystem::permissions(path, std::filesystem::perms::none);
  const LoadError e = ReadFileError(path);
  EXPECT_NE(e.message().find("cannot be read: Permission denied"), std::string::npos) << e.what();
  std::filesystem::remove(path);
}

TEST(SceneXmlFile, AFileLargerThanTheLimitIsNotRead) {
  const std::string path = TempPath("reach_huge_scene.xml");
  std::ofstream(path).close();
  std::filesystem::resize_file(path, kMaxSceneFileBytes + 1);  // sparse: no disk used
  const LoadError e = ReadFileError(path);
  EXPECT_NE(e.message().find("bytes; at most " + std::to_string(kMaxSceneFileBytes) + " are read"),
            std::string::npos)
      << e.what();
  std::filesystem::remove(path);
}

TEST(SceneXml, MirroredBehaviorIsForTheOtherArmAndMirrorsBack) {
  const BehaviorDesc b = ReadBehaviorFile(kResources + "/behaviors/head_left_arm.xml");
  const BehaviorDesc m = MirrorBehavior(b);
  EXPECT_EQ(m.arm, LimbKind::kLeftArm);
  EXPECT_EQ(m.layout.back().name, "lowerarm_r");
  ASSERT_EQ(m.keys.size(), b.keys.size());
  EXPECT_EQ(m.keys[1].swing.x(), -b.keys[1].swing.x());
  EXPECT_TRUE(MirrorBehavior(m) == b);
}

}  // namespace
}  // namespace reach
