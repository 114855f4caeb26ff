#include "reach/engine/skeleton.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "reach/engine/default_character.h"
#include "reach/engine/pose.h"
#include "reach/ik/math.h"
#include "support/random.h"
#include "test_rig.h"

namespace reach {
namespace {

using testing::RandomRotation;

using Eigen::Quaterniond;
using Eigen::Vector3d;

std::vector<JointDef> Chain() {
  std::vector<JointDef> j(3);
  j[0] = {"a", -1, {Vector3d(1, 0, 0), Quaterniond(Eigen::AngleAxisd(kPi / 2, Vector3d::UnitZ()))}};
  j[1] = {"b", 0, {Vector3d(0, 2, 0), Quaterniond::Identity()}};
  j[2] = {"c", 1, {Vector3d(0, 0, 3), Quaterniond::Identity()}};
  return j;
}

// ToIsometry gives an orthonormal rotation, within the collision world's
// 1e-6, for every quaternion IsUnit takes.
TEST(Transform, ToIsometryIsOrthonormalForEveryQuaternionIsUnitTakes) {
  const uint64_t seed = 11;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> off(-1, 1);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const double scale = 1 + 0.999 * kUnitTolerance * (i == 0 ? -1.0 : i == 1 ? 1.0 : off(rng));
    Transform t;
    t.rotation = RandomRotation(rng);
    t.rotation.coeffs() *= scale;
    ASSERT_TRUE(IsUnit(t.rotation));
    const Eigen::Matrix3d r = t.ToIsometry().linear();
    worst = std::max(worst, (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff());
    EXPECT_GT(r.determinant(), 0);
    EXPECT_TRUE(r.isApprox(t.rotation.normalized().toRotationMatrix(), 1e-15));
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(Skeleton, ComposesRestModelTransformsParentsFirst) {
  const Skeleton sk(Chain());
  ASSERT_EQ(sk.joint_count(), 3);
  // a rotated 90 deg about z: b's local +y lands on model -x.
  EXPECT_TRUE(sk.rest_model(1).translation.isApprox(Vector3d(-1, 0, 0), 1e-12));
  EXPECT_TRUE(sk.rest_model(2).translation.isApprox(Vector3d(-1, 0, 3), 1e-12));
  EXPECT_EQ(sk.Find("c"), 2);
  EXPECT_EQ(sk.Find("zzz"), -1);
  EXPECT_EQ(sk.name(1), "b");
  EXPECT_TRUE(sk.IsAncestor(0, 2));
  EXPECT_TRUE(sk.IsAncestor(2, 2));
  EXPECT_FALSE(sk.IsAncestor(2, 0));
}

TEST(Skeleton, RejectsAParentAfterItsChild) {
  std::vector<JointDef> j = Chain();
  j[1].parent = 2;
  try {
    Skeleton sk(std::move(j));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'b'"), std::string::npos) << e.what();
  }
}

TEST(Skeleton, RejectsRepeatedOrEmptyNames) {
  std::vector<JointDef> j = Chain();
  j[2].name = "a";
  EXPECT_THROW(Skeleton{j}, std::invalid_argument);
  j[2].name = "";
  EXPECT_THROW(Skeleton{j}, std::invalid_argument);
  EXPECT_THROW(Skeleton{std::vector<JointDef>{}}, std::invalid_argument);
}

TEST(Skeleton, RejectsNonFiniteOrNonUnitRestTransforms) {
  std::vector<JointDef> j = Chain();
  j[1].rest.rotation = Quaterniond(2, 0, 0, 0);
  EXPECT_THROW(Skeleton{j}, std::invalid_argument);
  j = Chain();
  j[2].rest.translation.x() = std::nan("");
  EXPECT_THROW(Skeleton{j}, std::invalid_argument);
}

// Independent reference: walk up the ancestors with Isometry3d.
Eigen::Isometry3d ModelByWalking(const Skeleton& sk, const Pose& pose, int joint) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  for (int j = joint; j >= 0; j = sk.parent(j)) m = pose.local[j].ToIsometry() * m;
  return m;
}

TEST(Pose, UpdateModelMatchesComposingEachJointsAncestors) {
  const test::TestRig rig = test::MakeTestRig();
  const Skeleton& sk = *rig.skeleton;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    Pose pose = MakeRestPose(sk);
    for (Transform& t : pose.local) {
      t.rotation = RandomRotation(rng);
      t.translation += Vector3d::Random() * 0.1;
    }
    UpdateModel(sk, &pose);
    for (int j = 0; j < sk.joint_count(); ++j) {
      const Eigen::Isometry3d ref = ModelByWalking(sk, pose, j);
      EXPECT_TRUE(pose.model[j].ToIsometry().isApprox(ref, 1e-12)) << sk.name(j);
    }
    // Editing one joint and refreshing from it equals a full update.
    const int edited = std::uniform_int_distribution<int>(1, sk.joint_count() - 1)(rng);
    pose.local[edited].rotation = RandomRotation(rng);
    Pose full = pose;
    UpdateModel(sk, &full);
    UpdateModelFrom(sk, edited, &pose);
    for (int j = 0; j < sk.joint_count(); ++j)
      EXPECT_TRUE(pose.model[j].ToIsometry().isApprox(full.model[j].ToIsometry(), 1e-14)) << j;
  }
}

TEST(Pose, RestPoseIsTheSkeletonsRest) {
  const std::shared_ptr<const Skeleton> sk = MakeDefaultSkeleton();
  Pose pose = MakeRestPose(*sk);
  UpdateModel(*sk, &pose);
  for (int j = 0; j < sk->joint_count(); ++j)
    EXPECT_TRUE(pose.model[j].ToIsometry().isApprox(sk->rest_model(j).ToIsometry(), 1e-14));
}

TEST(DefaultSkeleton, IsAStandingHumanoidOfAbout175Metres) {
  const std::shared_ptr<const Skeleton> sk = MakeDefaultSkeleton();
  const auto pos = [&](const char* name) {
    const int j = sk->Find(name);
    EXPECT_GE(j, 0) << name;
    return j < 0 ? Vector3d::Zero().eval() : sk->rest_model(j).translation;
  };
  // Head joint plus the head's radius and offset: the top of the head.
  EXPECT_NEAR(pos("head").y() + 0.09 + 0.095, 1.75, 0.01);
  EXPECT_NEAR(pos("pelvis").y(), 0.95, 1e-12);
  // Ankles 7 cm above the floor, on both sides, mirror images.
  EXPECT_NEAR(pos("foot_r").y(), 0.07, 1e-12);
  EXPECT_TRUE(pos("foot_l").isApprox(Vector3d(-pos("foot_r").x(), pos("foot_r").y(), pos("foot_r").z())));
  // T-pose: arms out to the sides (right is -x), hands level with the shoulders.
  EXPECT_LT(pos("hand_r").x(), -0.7);
  EXPECT_NEAR(pos("hand_r").y(), pos("upperarm_r").y(), 1e-12);
  // Arm span, wrist to wrist, close to the height.
  EXPECT_NEAR(pos("hand_l").x() - pos("hand_r").x(), 1.46, 0.02);
}

}  // namespace
}  // namespace reach
