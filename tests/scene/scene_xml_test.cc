#include "reach/scene/scene_xml.h"

#include <filesystem>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "reach/scene/load_error.h"

namespace reach {
namespace {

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
  const std::string out = (std::filesystem::temp_directory_path() / "reach_scene_roundtrip.xml").string();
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
  EXPECT_EQ(s.output.bvh, "out/example/named/example.bvh");
  EXPECT_EQ(s.output.gltf, "out/example/named/example.gltf");
  EXPECT_EQ(s.output.duration, 4.0);
}

// Random scene data: written and read back, it is the same data, bit for bit.
TEST(SceneXml, RandomScenesRoundTripExactly) {
  const uint64_t seed = 20240611;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-10, 10);
  std::uniform_real_distribution<double> pos(0.001, 5);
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
    c.placement.rotation.euler = {u(rng), u(rng), u(rng)};
    c.right_weight = std::uniform_real_distribution<double>(0, 1)(rng);
    LimbConfig config;
    for (int i = 0; i < 7; ++i) config[i] = u(rng);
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
      key.swing = {u(rng), u(rng) + 20 * k};
      key.joints.push_back({"spine_01", {u(rng), u(rng), u(rng)}, {}});
      key.joints.push_back({"lowerarm_l", {u(rng), u(rng)}, {}});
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
      body.pose.rotation.euler = {u(rng), u(rng), u(rng)};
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
    t.start = pos(rng);
    t.duration = pos(rng);
    t.hold = pos(rng);
    s.tasks.push_back(t);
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
