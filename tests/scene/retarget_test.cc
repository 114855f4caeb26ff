// Behaviors onto rigs with other spines and necks (retarget.h): where each
// role's values go, that the spine's rotation is kept whole and spread by
// bone length, and the layouts the shipped behaviors get.
#include "reach/scene/retarget.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "reach/scene/limb_guess.h"
#include "reach/scene/load_error.h"
#include "reach/scene/scene.h"
#include "reach/scene/scene_xml.h"
#include "support/temp_path.h"
#include "support/test_rigs.h"

namespace reach {
namespace {

using testing::TempPath;

struct Rig {
  std::shared_ptr<const Skeleton> skeleton;
  std::map<std::string, int> roles;
  RoleTargets targets;
};

Rig MakeRig(const testing::RigShape& shape, const std::map<std::string, std::string>& aliases = {}) {
  Rig r;
  r.skeleton = std::make_shared<const Skeleton>(testing::MakeHumanRig(shape));
  r.roles = GuessRoles(*r.skeleton, GuessLimbs(*r.skeleton));
  std::set<std::string> aliased;
  for (const auto& [role, joint] : aliases) {
    r.roles[role] = r.skeleton->Find(joint);
    aliased.insert(role);
  }
  r.targets = RetargetRoles(*r.skeleton, r.roles, aliased);
  return r;
}

std::vector<std::string> Names(const Skeleton& s, const std::vector<RoleShare>& shares) {
  std::vector<std::string> out;
  for (const RoleShare& r : shares) out.push_back(s.name(r.joint));
  return out;
}

TEST(RetargetRoles, ThreeSpineJointsMapOneToOne) {
  const Rig r = MakeRig({});
  EXPECT_TRUE(r.targets.spine_one_to_one);
  EXPECT_EQ(Names(*r.skeleton, r.targets.roles.at("spine_01")), std::vector<std::string>{"Spine"});
  EXPECT_EQ(Names(*r.skeleton, r.targets.roles.at("spine_02")), std::vector<std::string>{"Spine1"});
  EXPECT_EQ(Names(*r.skeleton, r.targets.roles.at("spine_03")), std::vector<std::string>{"Spine2"});
  EXPECT_EQ(Names(*r.skeleton, r.targets.roles.at("neck")), std::vector<std::string>{"Neck"});
  EXPECT_EQ(Names(*r.skeleton, r.targets.roles.at("clavicle_r")), std::vector<std::string>{"RightShoulder"});
}

// One, two and four spine joints: every spine role spreads over the whole
// spine, each joint's share its bone's length over the spine's.
TEST(RetargetRoles, OtherSpinesShareByBoneLength) {
  for (const int n : {1, 2, 4}) {
    SCOPED_TRACE(std::to_string(n) + " spine joints");
    testing::RigShape shape;
    shape.spine = n;
    const Rig r = MakeRig(shape);
    EXPECT_FALSE(r.targets.spine_one_to_one);
    ASSERT_EQ(r.targets.spine.size(), static_cast<size_t>(n));
    for (const char* role : {"spine_01", "spine_02", "spine_03"}) {
      const std::vector<RoleShare>& shares = r.targets.roles.at(role);
      ASSERT_EQ(shares.size(), static_cast<size_t>(n)) << role;
      double total = 0, length = 0;
      for (const double l : r.targets.spine_lengths) length += l;
      for (size_t i = 0; i < shares.size(); ++i) {
        EXPECT_EQ(shares[i].joint, r.targets.spine[i]);
        EXPECT_NEAR(shares[i].share, r.targets.spine_lengths[i] / length, 1e-12);
        total += shares[i].share;
      }
      EXPECT_NEAR(total, 1.0, 1e-12);
    }
    // The chest's bone runs to the neck: 0.19 m.
    EXPECT_NEAR(r.targets.spine_lengths.back(), 0.19, 1e-9);
  }
}

TEST(RetargetRoles, NoNeckPutsTheNeckOnTheHeadAndNoClavicleDropsItsValues) {
  testing::RigShape shape;
  shape.neck = false;
  shape.clavicles = false;
  const Rig r = MakeRig(shape);
  EXPECT_EQ(Names(*r.skeleton, r.targets.roles.at("neck")), std::vector<std::string>{"Head"});
  EXPECT_EQ(Names(*r.skeleton, r.targets.roles.at("head")), std::vector<std::string>{"Head"});
  EXPECT_TRUE(r.targets.roles.at("clavicle_r").empty());
  EXPECT_TRUE(r.targets.roles.at("clavicle_l").empty());
  // Without a neck joint the chest's bone runs to the head.
  EXPECT_NEAR(r.targets.spine_lengths.back(), 0.29, 1e-3);
}

// An <alias> that names a spine role keeps the roles one to one, even on a
// spine of another length; two roles on one joint add up there.
TEST(RetargetRoles, AliasesKeepTheRolesTheyName) {
  testing::RigShape shape;
  shape.spine = 4;
  const Rig r = MakeRig(shape, {{"spine_02", "Spine2"}});
  EXPECT_TRUE(r.targets.spine_one_to_one);
  EXPECT_EQ(Names(*r.skeleton, r.targets.roles.at("spine_02")), std::vector<std::string>{"Spine2"});
  shape.spine = 2;
  const Rig two = MakeRig(shape, {{"spine_02", "Spine"}});  // onto its neighbour
  EXPECT_FALSE(two.targets.spine_one_to_one);
}

BehaviorDesc Normal() { return ReadBehaviorFile(std::string(REACH_SOURCE_DIR) + "/resources/behaviors/normal.xml"); }

// The sum of a posture's values over `joints` (ball joints: sx, sy, twist).
Eigen::Vector3d Sum(const std::vector<JointValuesDesc>& values, const std::set<std::string>& joints) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const JointValuesDesc& v : values)
    if (joints.count(v.joint) != 0)
      for (int k = 0; k < 3; ++k) s[k] += v.values[static_cast<size_t>(k)];
  return s;
}

// Every key of normal.xml keeps the spine's whole rotation (the three
// roles' values summed) and the neck's and head's together, on every rig.
TEST(RetargetBehavior, TheShippedBehaviorKeepsTheSpinesAndTheNecksWholeRotation) {
  const BehaviorDesc normal = Normal();
  for (const int n : {1, 2, 3, 4}) {
    for (const bool neck : {true, false}) {
      SCOPED_TRACE(std::to_string(n) + " spine joints, neck " + (neck ? "yes" : "no"));
      testing::RigShape shape;
      shape.spine = n;
      shape.neck = neck;
      const Rig r = MakeRig(shape);
      const BehaviorDesc b = RetargetBehavior(normal, *r.skeleton, r.targets, "the test rig");
      std::set<std::string> spine, neck_head;
      for (const int j : r.targets.spine) spine.insert(r.skeleton->name(j));
      neck_head = {"Head"};
      if (neck) neck_head.insert("Neck");
      for (const LayoutJointDesc& j : b.layout)
        EXPECT_GE(r.skeleton->Find(j.name.substr(0, j.name.find(".translation"))), 0) << j.name;
      ASSERT_EQ(b.keys.size(), normal.keys.size());
      for (size_t k = 0; k < b.keys.size(); ++k) {
        EXPECT_LT((Sum(b.keys[k].joints, spine) -
                   Sum(normal.keys[k].joints, {"spine_01", "spine_02", "spine_03"})).norm(), 1e-12);
        EXPECT_LT((Sum(b.keys[k].joints, neck_head) - Sum(normal.keys[k].joints, {"neck", "head"})).norm(), 1e-12);
      }
    }
  }
}

// Retargeting is linear: a blend of two keys retargeted is the blend of the
// two retargeted keys (random weights, seed 29).
TEST(RetargetBehavior, IsLinearInTheValues) {
  const BehaviorDesc normal = Normal();
  testing::RigShape shape;
  shape.spine = 2;
  const Rig r = MakeRig(shape);
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE("seed 29 trial " + std::to_string(trial));
    const size_t a = static_cast<size_t>(trial) % normal.keys.size(), b = (a + 3) % normal.keys.size();
    const double t = u(rng);
    BehaviorDesc mixed = normal;
    mixed.keys.resize(1);
    mixed.keys[0].joints = normal.keys[a].joints;
    for (JointValuesDesc& v : mixed.keys[0].joints) {
      for (const JointValuesDesc& w : normal.keys[b].joints)
        if (w.joint == v.joint)
          for (size_t k = 0; k < v.values.size(); ++k) v.values[k] = (1 - t) * v.values[k] + t * w.values[k];
    }
    const BehaviorDesc ra = RetargetBehavior(normal, *r.skeleton, r.targets, "rig");
    const BehaviorDesc rm = RetargetBehavior(mixed, *r.skeleton, r.targets, "rig");
    for (const JointValuesDesc& v : rm.keys[0].joints) {
      for (const JointValuesDesc& x : ra.keys[a].joints) {
        if (x.joint != v.joint) continue;
        for (const JointValuesDesc& y : ra.keys[b].joints) {
          if (y.joint != v.joint) continue;
          for (size_t k = 0; k < v.values.size(); ++k)
            EXPECT_NEAR(v.values[k], (1 - t) * x.values[k] + t * y.values[k], 1e-12) << v.joint;
        }
      }
    }
  }
}

void ExpectRefused(const BehaviorDesc& b, const Rig& r, int line, const std::string& says) {
  try {
    (void)RetargetBehavior(b, *r.skeleton, r.targets, "the test rig");
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(e.message().find(says), std::string::npos) << e.message();
  }
}

TEST(RetargetBehavior, RefusesUnknownNamesJointsNamedTwiceAndMixedTypes) {
  const Rig r = MakeRig({});
  BehaviorDesc b = Normal();
  b.layout.push_back({"tail", JointType::kBall, {"normal.xml", 90}});
  ExpectRefused(b, r, 90, "behavior joint 'tail' is neither a joint of the test rig nor a role it has");
  b = Normal();
  b.layout.push_back({"Spine1", JointType::kBall, {"normal.xml", 91}});  // spine_02's joint, by name
  ExpectRefused(b, r, 91, "names the same skeleton joint (Spine1)");
  testing::RigShape two;
  two.spine = 2;
  const Rig spread = MakeRig(two);
  b = Normal();
  for (LayoutJointDesc& j : b.layout)
    if (j.name == "spine_02") {
      j.type = JointType::kHinge;
      j.where.line = 92;
    }
  ExpectRefused(b, spread, 92, "is hinge but shares joint");
}

// A rig without elbows is refused, saying what is missing and listing its
// joints; a <limb> of repeated joints says a limb needs three.
TEST(RigRefusal, ARigWithoutElbowsSaysWhatIsMissingAndListsItsJoints) {
  testing::RigShape shape;
  shape.elbows = false;
  const Skeleton s(testing::MakeHumanRig(shape));
  EXPECT_EQ(ExplainLimbGuess(s, LimbKind::kRightArm),
            "no joint of the right side (a word right or r) is named like its mid (the elbow): forearm, lowerarm, "
            "loarm or elbow");
  EXPECT_EQ(ExplainLimbGuess(s, LimbKind::kLeftLeg), "'LeftUpLeg' (upleg), 'LeftLeg' (leg), 'LeftFoot' (foot): "
                                                      "left-side names, the best-ranked chain");
  const std::string bvh = TempPath("reach_no_elbows.bvh");
  testing::SaveRigBvh(testing::MakeHumanRig(shape), bvh);
  const std::string xml = "<scene version=\"1\">\n  <character name=\"stiff\" asset=\"" + bvh + "\"/>\n</scene>\n";
  try {
    (void)BuildScene(ReadScene(xml, "no_elbows.xml"), "no_elbows.xml");
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 2);
    for (const char* says : {"cannot guess the right-arm of character 'stiff' from its joint names: no joint of the "
                             "right side", "Give it with <limb kind=\"right-arm\" base=... mid=... end=...>, three "
                             "joints in a chain; its ", " joints: Hips, Spine, Spine1, Spine2, Neck, Head",
                             "RightArm, RightHand"})
      EXPECT_NE(e.message().find(says), std::string::npos) << says << "\n" << e.message();
  }
  const std::string limb = "<scene version=\"1\">\n  <character name=\"stiff\" asset=\"" + bvh +
                           "\">\n    <limb kind=\"right-arm\" base=\"RightArm\" mid=\"RightArm\" end=\"RightHand\"/>\n"
                           "  </character>\n</scene>\n";
  try {
    (void)ReadScene(limb, "limb.xml");
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.message().find("a rig without them cannot reach with that limb (reach inspect lists its joints)"),
              std::string::npos) << e.message();
  }
  std::filesystem::remove(bvh);
}

}  // namespace
}  // namespace reach
