#include "reach/ik/posture.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/postures.h"

namespace reach {
namespace {

using testing::RandomPosture;

std::shared_ptr<const PostureLayout> SmallLayout() {
  return PostureLayout::Create({{"root", JointType::kRootTranslation},
                                {"spine", JointType::kBall},
                                {"l_elbow", JointType::kEuler2},
                                {"l_knee", JointType::kHinge}});
}

TEST(PostureLayout, GivesOffsetsInOrderAndFindsNames) {
  const auto layout = SmallLayout();
  ASSERT_NE(layout, nullptr);
  EXPECT_EQ(layout->joint_count(), 4);
  EXPECT_EQ(layout->value_count(), 3 + 3 + 2 + 1);
  EXPECT_EQ(layout->offset(0), 0);
  EXPECT_EQ(layout->offset(1), 3);
  EXPECT_EQ(layout->offset(2), 6);
  EXPECT_EQ(layout->offset(3), 8);
  EXPECT_EQ(layout->offsets().size(), 5u);
  EXPECT_EQ(layout->offsets()[4], 9);
  EXPECT_EQ(layout->Find("l_elbow"), 2);
  EXPECT_EQ(layout->Find("head"), -1);
  EXPECT_EQ(layout->name(1), "spine");
  EXPECT_EQ(layout->type(3), JointType::kHinge);
}

TEST(PostureLayout, RejectsRepeatedAndEmptyNames) {
  std::string error;
  EXPECT_EQ(PostureLayout::Create({{"a", JointType::kHinge}, {"a", JointType::kBall}}, &error),
            nullptr);
  EXPECT_NE(error.find("'a'"), std::string::npos) << error;
  error.clear();
  EXPECT_EQ(PostureLayout::Create({{"", JointType::kHinge}}, &error), nullptr);
  EXPECT_FALSE(error.empty());
}

TEST(Posture, SetsAndReadsEachJointTypeAndTracksTheMask) {
  const auto layout = SmallLayout();
  Posture p(layout);
  EXPECT_EQ(p.set_count(), 0);
  EXPECT_FALSE(p.is_set(0));
  p.SetTranslation(0, Eigen::Vector3d(1, 2, 3));
  p.SetBall(1, Eigen::Vector2d(0.1, -0.2), 0.3);
  p.SetEuler2(2, 1.2, -0.4);
  p.SetHinge(3, 0.7);
  EXPECT_TRUE(p.all_set());
  EXPECT_EQ(p.translation(0), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.swing(1), Eigen::Vector2d(0.1, -0.2));
  EXPECT_EQ(p.twist(1), 0.3);
  EXPECT_EQ(p.flexion(2), 1.2);
  EXPECT_EQ(p.twist(2), -0.4);
  EXPECT_EQ(p.hinge(3), 0.7);
  EXPECT_EQ(p.values(1).size(), 3u);
  EXPECT_EQ(p.values()[8], 0.7);

  p.SetHinge(3, 0.9);  // setting twice counts once
  EXPECT_EQ(p.set_count(), 4);
  p.Unset(1);
  EXPECT_FALSE(p.is_set(1));
  EXPECT_EQ(p.set_count(), 3);
  EXPECT_EQ(p.swing(1), Eigen::Vector2d::Zero());  // unset values are zero
  p.UnsetAll();
  EXPECT_EQ(p.set_count(), 0);
  EXPECT_TRUE(p.values().isZero(0));
}

TEST(Posture, AllFiniteLooksOnlyAtSetJoints) {
  Posture p(SmallLayout());
  p.SetHinge(3, 1.0);
  EXPECT_TRUE(p.AllFinite());
  p.SetBall(1, Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0), 0);
  EXPECT_FALSE(p.AllFinite());
  p.Unset(1);
  EXPECT_TRUE(p.AllFinite());
}

TEST(PostureLerp, IsExactAtTheEndsAndLinearBetween) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed 11, trial " + std::to_string(trial));
    const Posture a = RandomPosture(layout, rng, 1.0), b = RandomPosture(layout, rng, 1.0);
    Posture out(layout);
    ASSERT_EQ(Lerp(a, b, 0.0, &out), PostureStatus::kOk);
    EXPECT_EQ(out.values(), a.values());
    ASSERT_EQ(Lerp(a, b, 1.0, &out), PostureStatus::kOk);
    EXPECT_EQ(out.values(), b.values());
    const double t = std::uniform_real_distribution<double>(0, 1)(rng);
    ASSERT_EQ(Lerp(a, b, t, &out), PostureStatus::kOk);
    const Eigen::VectorXd expected = a.values() + t * (b.values() - a.values());
    EXPECT_LE((out.values() - expected).lpNorm<Eigen::Infinity>(), 1e-15);
    EXPECT_TRUE(out.all_set());
  }
}

TEST(PostureLerp, FollowsTheMaskRulesJointByJoint) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 500; ++trial) {
    SCOPED_TRACE("seed 12, trial " + std::to_string(trial));
    const Posture a = RandomPosture(layout, rng, 0.5), b = RandomPosture(layout, rng, 0.5);
    const double t = std::uniform_real_distribution<double>(0, 1)(rng);
    Posture out(layout);
    ASSERT_EQ(Lerp(a, b, t, &out), PostureStatus::kOk);
    int set = 0;
    for (int j = 0; j < layout->joint_count(); ++j) {
      const bool in_a = a.is_set(j), in_b = b.is_set(j);
      EXPECT_EQ(out.is_set(j), in_a || in_b) << "joint " << j;
      set += out.is_set(j) ? 1 : 0;
      for (size_t i = 0; i < out.values(j).size(); ++i) {
        const double va = a.values(j)[i], vb = b.values(j)[i], v = out.values(j)[i];
        if (in_a && in_b) {
          EXPECT_NEAR(v, va + t * (vb - va), 1e-15) << "joint " << j;
        } else if (in_a) {
          EXPECT_EQ(v, va) << "joint " << j;
        } else if (in_b) {
          EXPECT_EQ(v, vb) << "joint " << j;
        } else {
          EXPECT_EQ(v, 0.0) << "joint " << j;
        }
      }
    }
    EXPECT_EQ(out.set_count(), set);
  }
}

TEST(PostureLerp, LeavesJointsTheBehaviorDoesNotSetAtTheInitialPosture) {
  // interp(p_init, p_B, u): p_init sets every joint, p_B only the spine.
  const auto layout = SmallLayout();
  std::mt19937_64 rng(13);
  const Posture init = RandomPosture(layout, rng, 1.0);
  Posture behavior(layout);
  behavior.SetBall(1, Eigen::Vector2d(0.5, 0.25), -0.5);
  Posture out(layout);
  for (double u : {0.0, 0.3, 1.0}) {
    ASSERT_EQ(Lerp(init, behavior, u, &out), PostureStatus::kOk);
    EXPECT_TRUE(out.all_set());
    for (int j : {0, 2, 3}) {
      for (size_t i = 0; i < out.values(j).size(); ++i) {
        EXPECT_EQ(out.values(j)[i], init.values(j)[i]) << "u " << u << " joint " << j;
      }
    }
    EXPECT_NEAR(out.twist(1), (1 - u) * init.twist(1) + u * -0.5, 1e-15);
  }
}

TEST(PostureLerp, ClampsTAndRejectsNaN) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(14);
  const Posture a = RandomPosture(layout, rng, 1.0), b = RandomPosture(layout, rng, 1.0);
  Posture out(layout);
  ASSERT_EQ(Lerp(a, b, 7.0, &out), PostureStatus::kOk);
  EXPECT_EQ(out.values(), b.values());
  ASSERT_EQ(Lerp(a, b, -3.0, &out), PostureStatus::kOk);
  EXPECT_EQ(out.values(), a.values());
  EXPECT_EQ(Lerp(a, b, std::numeric_limits<double>::quiet_NaN(), &out),
            PostureStatus::kInvalidInput);
  EXPECT_EQ(out.values(), a.values());
  EXPECT_TRUE(out.values().allFinite());
}

TEST(PostureLerp, WritesIntoAnAliasedInput) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(15);
  for (double p_set : {1.0, 0.5}) {
    const Posture a = RandomPosture(layout, rng, p_set), b = RandomPosture(layout, rng, p_set);
    Posture expected(layout), inout = a;
    ASSERT_EQ(Lerp(a, b, 0.25, &expected), PostureStatus::kOk);
    ASSERT_EQ(Lerp(inout, b, 0.25, &inout), PostureStatus::kOk);
    EXPECT_EQ(inout.values(), expected.values());
    EXPECT_EQ(inout.mask(), expected.mask());
  }
}

TEST(PostureBlend3, ReproducesEachKeyExactlyAtItsVertexMaskIncluded) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed 21, trial " + std::to_string(trial));
    const double p_set = trial % 2 == 0 ? 1.0 : 0.6;
    const Posture keys[3] = {RandomPosture(layout, rng, p_set), RandomPosture(layout, rng, p_set),
                             RandomPosture(layout, rng, p_set)};
    Posture out(layout);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d w = Eigen::Vector3d::Zero();
      w[k] = 1;
      ASSERT_EQ(Blend3(keys[0], keys[1], keys[2], w, &out), PostureStatus::kOk);
      EXPECT_EQ(out.values(), keys[k].values()) << "key " << k;
      EXPECT_EQ(out.mask(), keys[k].mask()) << "key " << k;
    }
  }
}

TEST(PostureBlend3, LeavesValuesTheKeysAgreeOnExactlyUnchanged) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed 26, trial " + std::to_string(trial));
    const Posture a = RandomPosture(layout, rng, trial % 2 == 0 ? 1.0 : 0.5);
    Posture b = a, c = a;
    if (trial % 4 == 1) b.Unset(0);  // fewer setters: the rest still agree
    Eigen::Vector3d w(unit(rng), unit(rng), unit(rng));
    Posture out(layout);
    ASSERT_EQ(Blend3(a, b, c, w, &out), PostureStatus::kOk);
    EXPECT_EQ(out.values(), a.values());
    EXPECT_EQ(out.mask(), a.mask());
  }
}

TEST(PostureBlend3, IsTheBarycentricSumForFullPostures) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed 22, trial " + std::to_string(trial));
    const Posture a = RandomPosture(layout, rng, 1), b = RandomPosture(layout, rng, 1),
                  c = RandomPosture(layout, rng, 1);
    Eigen::Vector3d w(unit(rng), unit(rng), unit(rng));
    w /= w.sum();
    Posture out(layout);
    ASSERT_EQ(Blend3(a, b, c, w, &out), PostureStatus::kOk);
    const Eigen::VectorXd expected = w[0] * a.values() + w[1] * b.values() + w[2] * c.values();
    EXPECT_LE((out.values() - expected).lpNorm<Eigen::Infinity>(), 1e-15);
  }
}

TEST(PostureBlend3, RenormalizesOverTheKeysThatSetEachJoint) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 500; ++trial) {
    SCOPED_TRACE("seed 23, trial " + std::to_string(trial));
    const Posture keys[3] = {RandomPosture(layout, rng, 0.5), RandomPosture(layout, rng, 0.5),
                             RandomPosture(layout, rng, 0.5)};
    Eigen::Vector3d w(unit(rng), unit(rng), unit(rng));
    if (trial % 5 == 0) w[trial % 3] = 0;  // a key with no weight
    w /= w.sum();
    Posture out(layout);
    ASSERT_EQ(Blend3(keys[0], keys[1], keys[2], w, &out), PostureStatus::kOk);
    for (int j = 0; j < layout->joint_count(); ++j) {
      double total = 0;
      for (int k = 0; k < 3; ++k) total += keys[k].is_set(j) && w[k] > 0 ? w[k] : 0;
      EXPECT_EQ(out.is_set(j), total > 0) << "joint " << j;
      for (size_t i = 0; i < out.values(j).size(); ++i) {
        double expected = 0;
        for (int k = 0; k < 3; ++k) {
          if (keys[k].is_set(j) && w[k] > 0) expected += w[k] / total * keys[k].values(j)[i];
        }
        EXPECT_NEAR(out.values(j)[i], expected, 1e-14) << "joint " << j;
      }
    }
  }
}

TEST(PostureBlend3, CountsRoundingNegativesAsZeroAndRejectsBadWeights) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(24);
  const Posture a = RandomPosture(layout, rng, 1), b = RandomPosture(layout, rng, 1),
                c = RandomPosture(layout, rng, 1);
  Posture out(layout), expected(layout);
  ASSERT_EQ(Blend3(a, b, c, Eigen::Vector3d(0.5, 0.5, -1e-17), &out), PostureStatus::kOk);
  ASSERT_EQ(Blend3(a, b, c, Eigen::Vector3d(0.5, 0.5, 0), &expected), PostureStatus::kOk);
  EXPECT_EQ(out.values(), expected.values());

  EXPECT_EQ(Blend3(a, b, c, Eigen::Vector3d(0, 0, 0), &out), PostureStatus::kInvalidInput);
  EXPECT_EQ(out.values(), a.values());
  EXPECT_EQ(Blend3(a, b, c, Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0), &out),
            PostureStatus::kInvalidInput);
  EXPECT_EQ(out.values(), a.values());
  EXPECT_EQ(Blend3(a, b, c, Eigen::Vector3d(-1, -2, 0), &out), PostureStatus::kInvalidInput);
}

TEST(PostureBlend3, WritesIntoAnAliasedInput) {
  const auto layout = SmallLayout();
  std::mt19937_64 rng(25);
  for (double p_set : {1.0, 0.5}) {
    const Posture a = RandomPosture(layout, rng, p_set), b = RandomPosture(layout, rng, p_set),
                  c = RandomPosture(layout, rng, p_set);
    const Eigen::Vector3d w(0.2, 0.3, 0.5);
    Posture expected(layout), inout = b;
    ASSERT_EQ(Blend3(a, b, c, w, &expected), PostureStatus::kOk);
    ASSERT_EQ(Blend3(a, inout, c, w, &inout), PostureStatus::kOk);
    EXPECT_EQ(inout.values(), expected.values());
    EXPECT_EQ(inout.mask(), expected.mask());
  }
}

}  // namespace
}  // namespace reach
