#include "reach/ik/behavior.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "reach/ik/posture.h"
#include "reach/ik/swing_twist.h"
#include "reach/ik/two_arm.h"
#include "reach/ik/weight.h"
#include "support/postures.h"

namespace reach {
namespace {

using testing::BodyLayout;
using testing::RandomPosture;

const SwingEllipse kShoulder = DefaultLimits(LimbKind::kRightArm).base_swing;

Eigen::Vector2d RandomSwingInEllipse(std::mt19937_64& rng, const SwingEllipse& e,
                                     double scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const Eigen::Vector2d p(u(rng), u(rng));
    if (p.squaredNorm() <= 1.0) return Eigen::Vector2d(p.x() * e.rx, p.y() * e.ry) * scale;
  }
}

// A behavior with n random keys inside the shoulder ellipse.
BodyBehavior RandomBehavior(std::mt19937_64& rng, int n, double p_set = 1.0) {
  const auto layout = BodyLayout();
  BodyBehavior b(kShoulder, RandomPosture(layout, rng));
  while (b.KeyCount() < kFrameVertexCount + n) {
    const AddKeyResult r = b.AddKey(RandomSwingInEllipse(rng, kShoulder), RandomPosture(layout, rng, p_set));
    EXPECT_EQ(r.status, BehaviorEditStatus::kOk);
  }
  return b;
}

double MaxAbsDiff(const Posture& a, const Posture& b) {
  return (a.values() - b.values()).lpNorm<Eigen::Infinity>();
}

// The linear function v(s) = A s + c of every value of a posture.
struct LinearField {
  Eigen::MatrixXd A;  // values x 2
  Eigen::VectorXd c;
  Posture At(const std::shared_ptr<const PostureLayout>& layout, const Eigen::Vector2d& s) const {
    Posture p(layout);
    const Eigen::VectorXd v = A * s + c;
    for (int j = 0; j < layout->joint_count(); ++j) {
      p.SetValues(j, {v.data() + layout->offset(j), static_cast<size_t>(layout->size(j))});
    }
    return p;
  }
};

// The frame contains the ellipse (when its bounding box can stay out of the
// singularity), its corners keep kMaxFrameCorner from it, the wider axis keeps
// its margin wherever the corner allows, and the narrower gets the rest.
TEST(BodyBehavior, FrameContainsTheEllipseWithCornersAwayFromTheSingularity) {
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> axis(Deg(5), Deg(175)), margin(Deg(1), Deg(60));
  const double c = BodyBehavior::kMaxFrameCorner;
  for (int i = 0; i < 10000; ++i) {
    const SwingEllipse e{axis(rng), axis(rng)};
    const double m = margin(rng);
    SCOPED_TRACE("seed 52 case " + std::to_string(i) + ": rx " + std::to_string(e.rx) + " ry " +
                 std::to_string(e.ry) + " margin " + std::to_string(m));
    const Eigen::Vector2d h = BodyBehavior::FrameHalves(e, m);
    EXPECT_LE(h.norm(), c * (1 + 1e-15));
    if (std::hypot(e.rx, e.ry) >= c) {
      EXPECT_NEAR(h.x() / h.y(), e.rx / e.ry, 1e-12);  // cut, axes scaled alike
      EXPECT_NEAR(h.norm(), c, 1e-12);
      continue;
    }
    EXPECT_GE(h.x(), e.rx);
    EXPECT_GE(h.y(), e.ry);
    EXPECT_LE(h.x(), e.rx + m);
    EXPECT_LE(h.y(), e.ry + m);
    const bool x_wider = e.rx >= e.ry;
    const double wide_margin = x_wider ? h.x() - e.rx : h.y() - e.ry;
    const double narrow_margin = x_wider ? h.y() - e.ry : h.x() - e.rx;
    if (std::hypot(e.rx + m, e.ry + m) <= c) {
      EXPECT_DOUBLE_EQ(h.x(), e.rx + m);  // room for the full margin: given on both axes
      EXPECT_DOUBLE_EQ(h.y(), e.ry + m);
    } else {
      EXPECT_NEAR(h.norm(), c, 1e-12);  // as much as the corner allows
      // The narrower axis gives up its margin first: the wider keeps all of
      // its margin unless the narrower one's is gone.
      if (narrow_margin > 1e-12) {
        EXPECT_NEAR(wide_margin, m, 1e-12);
      }
    }
  }
  // The default arm's (100, 110) deg ellipse: y keeps its 20 deg, x gets 9.5
  // deg of its 20, so the corners sit at 170 deg.
  const Eigen::Vector2d arm = BodyBehavior::FrameHalves(DefaultLimits(LimbKind::kRightArm).base_swing, Deg(20));
  EXPECT_NEAR(arm.norm(), c, 1e-12);
  EXPECT_NEAR(arm.y(), Deg(130), 1e-12);
  EXPECT_GT(arm.x() - Deg(100), Deg(9.5));
}

TEST(BodyBehavior, StartsWithFourFrameKeysHoldingTheNeutralPosture) {
  std::mt19937_64 rng(51);
  const auto layout = BodyLayout();
  const Posture neutral = RandomPosture(layout, rng);
  const BodyBehavior b(kShoulder, neutral);
  EXPECT_EQ(b.KeyCount(), kFrameVertexCount);
  EXPECT_EQ(b.Keys(), (std::vector<KeyId>{0, 1, 2, 3}));
  for (KeyId k = 0; k < kFrameVertexCount; ++k) {
    EXPECT_TRUE(BodyBehavior::IsFrameKey(k));
    EXPECT_EQ(b.KeyPosture(k).values(), neutral.values());
    // Outside the valid ellipse.
    EXPECT_GT(EllipseValue(kShoulder, b.Swing(k)), 1.0);
  }
  BehaviorSample sample = b.MakeSample();
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector2d s = RandomSwingInEllipse(rng, kShoulder);
    ASSERT_EQ(b.Evaluate(s, nullptr, &sample), BehaviorStatus::kOk);
    EXPECT_EQ(sample.posture.values(), neutral.values());  // equal keys blend exactly
    EXPECT_EQ(sample.search.initial, b.default_search().initial);
  }
}

TEST(BodyBehavior, ReproducesEachKeyPostureExactlyAtItsSwing) {
  for (uint64_t seed = 52; seed < 56; ++seed) {
    std::mt19937_64 rng(seed);
    const BodyBehavior b = RandomBehavior(rng, 40, seed % 2 == 0 ? 1.0 : 0.7);
    BehaviorSample sample = b.MakeSample();
    BehaviorCursor cursor;
    for (KeyId k : b.Keys()) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", key " + std::to_string(k));
      ASSERT_EQ(b.Evaluate(b.Swing(k), &cursor, &sample), BehaviorStatus::kOk);
      EXPECT_EQ(sample.posture.values(), b.KeyPosture(k).values());
      EXPECT_EQ(sample.posture.mask(), b.KeyPosture(k).mask());
      const auto it = std::find(sample.keys.begin(), sample.keys.end(), k);
      ASSERT_NE(it, sample.keys.end());
      EXPECT_EQ(sample.weights[it - sample.keys.begin()], 1.0);
    }
  }
}

// Altitudes bound the gradient of a barycentric blend: with values in
// [-1, 1] it is at most 2 / (smallest altitude).
double SmallestAltitude(const SwingTriangulation& tri, int t) {
  const std::array<VertexId, 3> v = tri.Triangle(t);
  const Eigen::Vector2d a = tri.Position(v[0]), b = tri.Position(v[1]), c = tri.Position(v[2]);
  const double twice_area = std::abs(Orient2d(a, b, c));
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return twice_area / longest;
}

TEST(BodyBehavior, IsContinuousAcrossRandomEdges) {
  for (uint64_t seed = 60; seed < 64; ++seed) {
    std::mt19937_64 rng(seed);
    const BodyBehavior b = RandomBehavior(rng, 60);
    const SwingTriangulation& tri = b.triangulation();
    BehaviorSample plus = b.MakeSample(), minus = b.MakeSample(), on = b.MakeSample();
    std::uniform_int_distribution<int> pick_t(0, tri.TriangleCount() - 1), pick_i(0, 2);
    std::uniform_real_distribution<double> lambda(0.05, 0.95);
    int tested = 0;
    for (int trial = 0; trial < 400; ++trial) {
      const int t = pick_t(rng), i = pick_i(rng);
      const int n = tri.Neighbor(t, i);
      if (n < 0) continue;  // the frame boundary
      const std::array<VertexId, 3> v = tri.Triangle(t);
      const Eigen::Vector2d a = tri.Position(v[(i + 1) % 3]), c = tri.Position(v[(i + 2) % 3]);
      const Eigen::Vector2d p = a + lambda(rng) * (c - a);
      const Eigen::Vector2d normal = Eigen::Vector2d(-(c - a).y(), (c - a).x()).normalized();
      const double h = 1e-9;
      SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
      ASSERT_EQ(b.Evaluate(p + h * normal, nullptr, &plus), BehaviorStatus::kOk);
      ASSERT_EQ(b.Evaluate(p - h * normal, nullptr, &minus), BehaviorStatus::kOk);
      ASSERT_EQ(b.Evaluate(p, nullptr, &on), BehaviorStatus::kOk);
      // The two sides really lie in the two triangles of the edge.
      EXPECT_NE(plus.keys, minus.keys);
      const double gradient = 2.0 / std::min(SmallestAltitude(tri, t), SmallestAltitude(tri, n));
      const double tolerance = 2.0 * h * gradient + 1e-13;
      EXPECT_LE(MaxAbsDiff(plus.posture, minus.posture), tolerance);
      EXPECT_LE(MaxAbsDiff(plus.posture, on.posture), tolerance);
      ++tested;
    }
    EXPECT_GT(tested, 200);
  }
}

TEST(BodyBehavior, WeightsAreBarycentricInsideTheValidRange) {
  std::mt19937_64 rng(65);
  const BodyBehavior b = RandomBehavior(rng, 100);
  BehaviorSample sample = b.MakeSample();
  BehaviorCursor cursor;
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE("seed 65, trial " + std::to_string(trial));
    const Eigen::Vector2d s = RandomSwingInEllipse(rng, kShoulder);
    ASSERT_EQ(b.Evaluate(s, &cursor, &sample), BehaviorStatus::kOk);
    EXPECT_NEAR(sample.weights.sum(), 1.0, 1e-15);
    Eigen::Vector2d reproduced = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(sample.weights[k], 0.0);
      EXPECT_LE(sample.weights[k], 1.0);
      ASSERT_TRUE(b.HasKey(sample.keys[k]));
      reproduced += sample.weights[k] * b.Swing(sample.keys[k]);
    }
    EXPECT_LE((reproduced - s).norm(), 1e-12);
    EXPECT_EQ(sample.swing, s);
  }
}

TEST(BodyBehavior, BlendsLinearPosturesExactly) {
  // Barycentric blending has linear precision: keys sampled from a linear
  // field (frame keys included) give that field everywhere.
  std::mt19937_64 rng(66);
  const auto layout = BodyLayout();
  LinearField field{Eigen::MatrixXd::Random(layout->value_count(), 2),
                    Eigen::VectorXd::Random(layout->value_count())};
  BodyBehavior b(kShoulder, RandomPosture(layout, rng));
  for (KeyId k = 0; k < kFrameVertexCount; ++k) {
    ASSERT_EQ(b.SetPosture(k, field.At(layout, b.Swing(k))), BehaviorEditStatus::kOk);
  }
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d s = RandomSwingInEllipse(rng, kShoulder);
    ASSERT_EQ(b.AddKey(s, field.At(layout, s)).status, BehaviorEditStatus::kOk);
  }
  BehaviorSample sample = b.MakeSample();
  for (int trial = 0; trial < 500; ++trial) {
    // Past the ellipse, up to the frame's narrower half (109.5 of 100 deg on x).
    const Eigen::Vector2d s = RandomSwingInEllipse(rng, kShoulder, 1.09);
    ASSERT_EQ(b.Evaluate(s, nullptr, &sample), BehaviorStatus::kOk);
    EXPECT_LE(MaxAbsDiff(sample.posture, field.At(layout, s)), 1e-12) << "seed 66, trial " << trial;
  }
}

TEST(BodyBehavior, RenormalizesMaskedJointsOverTheKeysThatSetThem) {
  for (uint64_t seed = 67; seed < 70; ++seed) {
    std::mt19937_64 rng(seed);
    const BodyBehavior b = RandomBehavior(rng, 30, 0.5);
    BehaviorSample sample = b.MakeSample();
    const PostureLayout& layout = *b.layout();
    for (int trial = 0; trial < 300; ++trial) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
      ASSERT_EQ(b.Evaluate(RandomSwingInEllipse(rng, kShoulder), nullptr, &sample),
                BehaviorStatus::kOk);
      for (int j = 0; j < layout.joint_count(); ++j) {
        double total = 0;
        for (int k = 0; k < 3; ++k) {
          if (b.KeyPosture(sample.keys[k]).is_set(j)) total += sample.weights[k];
        }
        ASSERT_EQ(sample.posture.is_set(j), total > 0) << "joint " << layout.name(j);
        for (int i = 0; i < layout.size(j) && total > 0; ++i) {
          double expected = 0;
          for (int k = 0; k < 3; ++k) {
            const Posture& key = b.KeyPosture(sample.keys[k]);
            if (key.is_set(j)) expected += sample.weights[k] / total * key.values(j)[i];
          }
          EXPECT_NEAR(sample.posture.values(j)[i], expected, 1e-14) << "joint " << layout.name(j);
        }
      }
    }
  }
}

TEST(BodyBehavior, JointsNoKeySetsStayAtTheInitialPostureAfterInterp) {
  // Keys control the spine only; the frame keys (from a spine-only neutral)
  // too. The head comes from p_init through interp(p_init, p_B, u).
  std::mt19937_64 rng(70);
  const auto layout = BodyLayout();
  const int spine = layout->Find("spine2"), head = layout->Find("head");
  Posture neutral(layout);
  neutral.SetBall(spine, Eigen::Vector2d(0, 0), 0);
  BodyBehavior b(kShoulder, neutral);
  for (int i = 0; i < 10; ++i) {
    Posture key(layout);
    key.SetBall(spine, Eigen::Vector2d(0.1 * i, -0.05 * i), 0.02 * i);
    ASSERT_EQ(b.AddKey(RandomSwingInEllipse(rng, kShoulder), key).status, BehaviorEditStatus::kOk);
  }
  const Posture init = RandomPosture(layout, rng);
  BehaviorSample sample = b.MakeSample();
  Posture out(layout);
  for (int trial = 0; trial < 100; ++trial) {
    ASSERT_EQ(b.Evaluate(RandomSwingInEllipse(rng, kShoulder), nullptr, &sample),
              BehaviorStatus::kOk);
    EXPECT_EQ(sample.posture.set_count(), 1);
    EXPECT_TRUE(sample.posture.is_set(spine));
    ASSERT_EQ(InterpBehavior(init, sample.posture, 0.7, &out), PostureStatus::kOk);
    EXPECT_EQ(out.swing(head), init.swing(head));
    EXPECT_EQ(out.twist(head), init.twist(head));
    EXPECT_NEAR(out.twist(spine), 0.3 * init.twist(spine) + 0.7 * sample.posture.twist(spine),
                1e-15);
  }
}

TEST(BodyBehavior, InterpolatesSwivelParamsOfExtendedBehaviors) {
  std::mt19937_64 rng(71);
  const auto layout = BodyLayout();
  SwivelSearch search = DefaultSearch(LimbKind::kRightArm);
  search.step = Deg(3);
  search.max_tests = 33;
  BodyBehavior b(kShoulder, RandomPosture(layout, rng), search);
  // Swivel params linear in s on every key: the blend reproduces the line.
  const auto params = [](const Eigen::Vector2d& s) {
    const double initial = Deg(30) + 0.4 * s.x() - 0.2 * s.y();
    return SwivelParams{initial, initial - Deg(40) + 0.1 * s.y(), initial + Deg(60) + 0.1 * s.x()};
  };
  for (KeyId k = 0; k < kFrameVertexCount; ++k) {
    ASSERT_EQ(b.SetSwivel(k, params(b.Swing(k))), BehaviorEditStatus::kOk);
  }
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d s = RandomSwingInEllipse(rng, kShoulder);
    ASSERT_EQ(b.AddKey(s, RandomPosture(layout, rng), params(s)).status, BehaviorEditStatus::kOk);
  }
  BehaviorSample sample = b.MakeSample();
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector2d s = RandomSwingInEllipse(rng, kShoulder);
    ASSERT_EQ(b.Evaluate(s, nullptr, &sample), BehaviorStatus::kOk);
    const SwivelParams expected = params(s);
    EXPECT_NEAR(sample.search.initial, expected.initial, 1e-12) << "trial " << trial;
    EXPECT_NEAR(sample.search.min, expected.min, 1e-12);
    EXPECT_NEAR(sample.search.max, expected.max, 1e-12);
    EXPECT_LE(sample.search.min, sample.search.initial);
    EXPECT_LE(sample.search.initial, sample.search.max);
    // What behaviors do not blend comes from the default search.
    EXPECT_EQ(sample.search.step, Deg(3));
    EXPECT_EQ(sample.search.max_tests, 33);
  }
}

TEST(BodyBehavior, KeysWithoutSwivelParamsUseTheDefaultSearch) {
  std::mt19937_64 rng(72);
  const auto layout = BodyLayout();
  const SwivelSearch search = DefaultSearch(LimbKind::kRightArm);
  BodyBehavior b(kShoulder, RandomPosture(layout, rng), search);
  const Eigen::Vector2d s_own(0.3, 0.2), s_plain(-0.4, 0.5);
  const KeyId own = b.AddKey(s_own, RandomPosture(layout, rng), {Deg(80), Deg(10), Deg(120)}).key;
  const KeyId plain = b.AddKey(s_plain, RandomPosture(layout, rng)).key;
  EXPECT_TRUE(b.HasSwivel(own));
  EXPECT_FALSE(b.HasSwivel(plain));
  BehaviorSample sample = b.MakeSample();
  ASSERT_EQ(b.Evaluate(s_own, nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_EQ(sample.search.initial, Deg(80));
  EXPECT_EQ(sample.search.min, Deg(10));
  ASSERT_EQ(b.Evaluate(s_plain, nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_EQ(sample.search.initial, search.initial);
  EXPECT_EQ(sample.search.max, search.max);
  // Halfway between them the initial angle is halfway between theirs when
  // both lie on one edge; in general it lies between the extremes.
  ASSERT_EQ(b.Evaluate(0.5 * (s_own + s_plain), nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_GE(sample.search.initial, search.initial - 1e-12);
  EXPECT_LE(sample.search.initial, Deg(80) + 1e-12);
  ASSERT_EQ(b.ClearSwivel(own), BehaviorEditStatus::kOk);
  EXPECT_FALSE(b.HasSwivel(own));
  ASSERT_EQ(b.Evaluate(s_own, nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_EQ(sample.search.initial, search.initial);
}

TEST(BodyBehavior, EvaluatesEveryKeyExactlyThroughRandomEdits) {
  // A model of what the keys should be, checked after each edit.
  std::mt19937_64 rng(73);
  const auto layout = BodyLayout();
  BodyBehavior b(kShoulder, RandomPosture(layout, rng));
  std::map<KeyId, std::pair<Eigen::Vector2d, Posture>> model;
  for (KeyId k = 0; k < kFrameVertexCount; ++k) model[k] = {b.Swing(k), b.KeyPosture(k)};
  BehaviorSample sample = b.MakeSample();
  BehaviorCursor cursor;  // kept across edits: a stale cursor must still work
  std::uniform_int_distribution<int> op(0, 9);
  for (int step = 0; step < 300; ++step) {
    SCOPED_TRACE("seed 73, step " + std::to_string(step));
    std::vector<KeyId> user;
    for (const auto& [k, unused] : model) {
      if (!BodyBehavior::IsFrameKey(k)) user.push_back(k);
    }
    const int o = op(rng);
    const auto pick = [&](const std::vector<KeyId>& from) {
      return from[std::uniform_int_distribution<size_t>(0, from.size() - 1)(rng)];
    };
    if (o <= 3 || user.empty()) {
      const Eigen::Vector2d s = RandomSwingInEllipse(rng, kShoulder);
      const Posture p = RandomPosture(layout, rng, 0.8);
      const AddKeyResult r = b.AddKey(s, p);
      ASSERT_EQ(r.status, BehaviorEditStatus::kOk);
      EXPECT_EQ(model.count(r.key), 0u);  // ids are never reissued
      model[r.key] = {s, p};
    } else if (o <= 5) {
      const KeyId k = pick(user);
      ASSERT_EQ(b.RemoveKey(k), BehaviorEditStatus::kOk);
      EXPECT_FALSE(b.HasKey(k));
      model.erase(k);
    } else if (o <= 7) {
      const KeyId k = pick(user);
      const Eigen::Vector2d s = RandomSwingInEllipse(rng, kShoulder);
      ASSERT_EQ(b.MoveKey(k, s), BehaviorEditStatus::kOk);
      model[k].first = s;
    } else {
      std::vector<KeyId> all;
      for (const auto& [k, unused] : model) all.push_back(k);
      const KeyId k = pick(all);  // frame keys included
      const Posture p = RandomPosture(layout, rng);
      ASSERT_EQ(b.SetPosture(k, p), BehaviorEditStatus::kOk);
      model[k].second = p;
    }
    ASSERT_EQ(b.KeyCount(), static_cast<int>(model.size()));
    for (const auto& [k, key] : model) {
      ASSERT_TRUE(b.HasKey(k));
      EXPECT_EQ(b.Swing(k), key.first);
      ASSERT_EQ(b.Evaluate(key.first, &cursor, &sample), BehaviorStatus::kOk);
      EXPECT_EQ(sample.posture.values(), key.second.values()) << "key " << k;
      EXPECT_EQ(sample.posture.mask(), key.second.mask()) << "key " << k;
    }
  }
}

TEST(BodyBehavior, MovedAndRemovedKeysNoLongerShapeTheirOldSwing) {
  std::mt19937_64 rng(74);
  const auto layout = BodyLayout();
  Posture neutral(layout), special(layout);
  neutral.SetHinge(layout->Find("l_knee"), 0.0);
  special.SetHinge(layout->Find("l_knee"), 1.0);
  BodyBehavior b(kShoulder, neutral);
  const Eigen::Vector2d s0(0.2, -0.3), s1(-0.5, 0.4);
  const KeyId k = b.AddKey(s0, special).key;
  BehaviorSample sample = b.MakeSample();
  const int knee = layout->Find("l_knee");
  ASSERT_EQ(b.Evaluate(s0, nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_EQ(sample.posture.hinge(knee), 1.0);
  ASSERT_EQ(b.MoveKey(k, s1), BehaviorEditStatus::kOk);
  ASSERT_EQ(b.Evaluate(s1, nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_EQ(sample.posture.hinge(knee), 1.0);
  ASSERT_EQ(b.Evaluate(s0, nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_LT(sample.posture.hinge(knee), 1.0);
  ASSERT_EQ(b.RemoveKey(k), BehaviorEditStatus::kOk);
  ASSERT_EQ(b.Evaluate(s1, nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_EQ(sample.posture.hinge(knee), 0.0);
}

TEST(BodyBehavior, FrameKeysCanBeEditedButNotMovedOrRemoved) {
  std::mt19937_64 rng(75);
  const auto layout = BodyLayout();
  BodyBehavior b(kShoulder, RandomPosture(layout, rng));
  const Posture corner = RandomPosture(layout, rng);
  ASSERT_EQ(b.SetPosture(2, corner), BehaviorEditStatus::kOk);
  BehaviorSample sample = b.MakeSample();
  ASSERT_EQ(b.Evaluate(b.Swing(2), nullptr, &sample), BehaviorStatus::kOk);
  EXPECT_EQ(sample.posture.values(), corner.values());
  EXPECT_EQ(b.RemoveKey(1), BehaviorEditStatus::kFrameKey);
  EXPECT_EQ(b.MoveKey(3, Eigen::Vector2d(0.1, 0.1)), BehaviorEditStatus::kFrameKey);
  EXPECT_EQ(b.KeyCount(), kFrameVertexCount);
  ASSERT_EQ(b.SetSwivel(0, {Deg(10), Deg(0), Deg(20)}), BehaviorEditStatus::kOk);
  EXPECT_TRUE(b.HasSwivel(0));
}

TEST(BodyBehavior, RefusesBadEditsAndChangesNothing) {
  std::mt19937_64 rng(76);
  const auto layout = BodyLayout();
  BodyBehavior b(kShoulder, RandomPosture(layout, rng));
  const Posture p = RandomPosture(layout, rng);
  const KeyId k = b.AddKey(Eigen::Vector2d(0.1, 0.2), p).key;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  const AddKeyResult dup = b.AddKey(Eigen::Vector2d(0.1, 0.2), RandomPosture(layout, rng));
  EXPECT_EQ(dup.status, BehaviorEditStatus::kDuplicate);
  EXPECT_EQ(dup.key, k);
  EXPECT_EQ(b.AddKey(Eigen::Vector2d(10, 0), p).status, BehaviorEditStatus::kOutsideFrame);
  EXPECT_EQ(b.AddKey(Eigen::Vector2d(nan, 0), p).status, BehaviorEditStatus::kInvalidInput);
  Posture bad = p;
  bad.SetHinge(layout->Find("l_knee"), nan);
  EXPECT_EQ(b.AddKey(Eigen::Vector2d(0.3, 0), bad).status, BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.SetPosture(k, bad), BehaviorEditStatus::kInvalidInput);
  const auto other_layout = BodyLayout();  // equal but not the same layout
  EXPECT_EQ(b.AddKey(Eigen::Vector2d(0.3, 0), Posture(other_layout)).status,
            BehaviorEditStatus::kLayoutMismatch);
  EXPECT_EQ(b.SetPosture(k, Posture(other_layout)), BehaviorEditStatus::kLayoutMismatch);
  EXPECT_EQ(b.AddKey(Eigen::Vector2d(0.3, 0), p, {Deg(0), Deg(10), Deg(20)}).status,
            BehaviorEditStatus::kInvalidInput);  // initial below min
  EXPECT_EQ(b.SetSwivel(k, {Deg(30), Deg(40), Deg(20)}), BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.RemoveKey(999), BehaviorEditStatus::kUnknownKey);
  EXPECT_EQ(b.MoveKey(999, Eigen::Vector2d(0, 0)), BehaviorEditStatus::kUnknownKey);
  EXPECT_EQ(b.SetPosture(999, p), BehaviorEditStatus::kUnknownKey);
  EXPECT_EQ(b.SetSwivel(-3, {}), BehaviorEditStatus::kUnknownKey);
  EXPECT_EQ(b.MoveKey(k, Eigen::Vector2d(0, 10)), BehaviorEditStatus::kOutsideFrame);

  EXPECT_EQ(b.KeyCount(), kFrameVertexCount + 1);
  EXPECT_EQ(b.Swing(k), Eigen::Vector2d(0.1, 0.2));
  EXPECT_EQ(b.KeyPosture(k).values(), p.values());
  EXPECT_FALSE(b.HasSwivel(k));
}

TEST(BodyBehavior, ClampsSwingsOutsideTheFrameAndRejectsNaN) {
  std::mt19937_64 rng(77);
  const BodyBehavior b = RandomBehavior(rng, 20);
  const double hx = b.triangulation().half_x(), hy = b.triangulation().half_y();
  BehaviorSample sample = b.MakeSample(), clamped = b.MakeSample();
  for (const Eigen::Vector2d& s : {Eigen::Vector2d(10, 0.3), Eigen::Vector2d(-0.2, -7),
                                   Eigen::Vector2d(5, 5)}) {
    ASSERT_EQ(b.Evaluate(s, nullptr, &sample), BehaviorStatus::kClamped);
    const Eigen::Vector2d q(std::clamp(s.x(), -hx, hx), std::clamp(s.y(), -hy, hy));
    EXPECT_EQ(sample.swing, q);
    ASSERT_EQ(b.Evaluate(q, nullptr, &clamped), BehaviorStatus::kOk);
    EXPECT_EQ(sample.posture.values(), clamped.posture.values());
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& s : {Eigen::Vector2d(nan, 0), Eigen::Vector2d(0, inf)}) {
    ASSERT_EQ(b.Evaluate(s, nullptr, &sample), BehaviorStatus::kInvalidInput);
    EXPECT_EQ(sample.posture.values(), b.neutral().values());
    EXPECT_EQ(sample.search.initial, b.default_search().initial);
    EXPECT_TRUE(sample.posture.values().allFinite());
  }
}

TEST(BodyBehavior, CursorsOnlyChangeWhereTheWalkStarts) {
  std::mt19937_64 rng(78);
  const BodyBehavior b = RandomBehavior(rng, 200);
  BehaviorSample with = b.MakeSample(), without = b.MakeSample();
  BehaviorCursor cursor;
  BehaviorCursor garbage[3] = {{-5}, {1 << 30}, {3}};
  double steps = 0;
  const int n = 2000;
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    // A slowly moving query: a Lissajous path inside the ellipse.
    const double t = 0.01 * i;
    s = Eigen::Vector2d(0.9 * kShoulder.rx * std::sin(1.3 * t), 0.9 * kShoulder.ry * std::cos(t));
    ASSERT_EQ(b.Evaluate(s, &cursor, &with), BehaviorStatus::kOk);
    ASSERT_EQ(b.Evaluate(s, nullptr, &without), BehaviorStatus::kOk);
    EXPECT_LE(MaxAbsDiff(with.posture, without.posture), 1e-15) << "i " << i;
    steps += with.steps;
    BehaviorCursor& g = garbage[i % 3];
    ASSERT_EQ(b.Evaluate(s, &g, &without), BehaviorStatus::kOk);
    EXPECT_LE(MaxAbsDiff(with.posture, without.posture), 1e-15) << "i " << i;
  }
  // Coherent queries walk only a few triangles from the last one.
  EXPECT_LE(steps / n, 3.0);
}

TEST(TargetSwing, GivesTheSwingThatTurnsZOntoTheTarget) {
  std::mt19937_64 rng(79);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d target(g(rng), g(rng), g(rng));
    Eigen::Vector2d s;
    double d = 0;
    ASSERT_TRUE(TargetSwing(target, &s, &d));
    EXPECT_NEAR(d, target.norm(), 1e-15 * d);
    EXPECT_LE(s.norm(), kPi);
    const Eigen::Vector3d axis(s.x(), s.y(), 0);
    const Eigen::Vector3d z_turned =
        s.norm() > 0 ? Eigen::AngleAxisd(s.norm(), axis.normalized()) * Eigen::Vector3d::UnitZ()
                     : Eigen::Vector3d::UnitZ();
    EXPECT_LE((z_turned - target / d).norm(), 1e-14) << "seed 79, trial " << trial;
  }
  Eigen::Vector2d s(7, 7);
  double d = 7;
  ASSERT_TRUE(TargetSwing(Eigen::Vector3d(0, 0, 2), &s, &d));
  EXPECT_EQ(s, Eigen::Vector2d::Zero());
  ASSERT_TRUE(TargetSwing(Eigen::Vector3d(0, 0, -2), &s, &d));
  EXPECT_EQ(s, Eigen::Vector2d(kPi, 0));
  s = Eigen::Vector2d(7, 7);
  EXPECT_FALSE(TargetSwing(Eigen::Vector3d::Zero(), &s, &d));
  EXPECT_FALSE(TargetSwing(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 1), &s, &d));
  EXPECT_EQ(s, Eigen::Vector2d(7, 7));
}

// ----------------------------------------------------------------- two arms

TEST(MergeArmPostures, BlendsSharedJointsByHandednessAndCopiesTheRest) {
  const auto layout = BodyLayout();
  const int spine = layout->Find("spine1"), l_sh = layout->Find("l_shoulder"),
            r_sh = layout->Find("r_shoulder"), head = layout->Find("head");
  Posture left(layout), right(layout), out(layout);
  left.SetBall(spine, Eigen::Vector2d(0.2, 0.0), 0.1);
  left.SetBall(l_sh, Eigen::Vector2d(0.5, 0.5), 0.5);
  right.SetBall(spine, Eigen::Vector2d(-0.2, 0.4), -0.1);
  right.SetBall(r_sh, Eigen::Vector2d(0.7, 0.1), 0.3);
  for (double w : {0.5, 0.8, 0.2, 0.0, 1.0}) {
    SCOPED_TRACE("right weight " + std::to_string(w));
    ASSERT_EQ(MergeArmPostures(left, right, w, &out), PostureStatus::kOk);
    EXPECT_NEAR(out.swing(spine).x(), (1 - w) * 0.2 + w * -0.2, 1e-15);
    EXPECT_NEAR(out.swing(spine).y(), w * 0.4, 1e-15);
    EXPECT_NEAR(out.twist(spine), (1 - w) * 0.1 + w * -0.1, 1e-15);
    EXPECT_EQ(out.swing(l_sh), Eigen::Vector2d(0.5, 0.5));  // only the left sets it
    EXPECT_EQ(out.swing(r_sh), Eigen::Vector2d(0.7, 0.1));  // only the right sets it
    EXPECT_FALSE(out.is_set(head));                          // neither
    EXPECT_EQ(out.set_count(), 3);
  }
  ASSERT_EQ(MergeArmPostures(left, right, kAmbidextrous, &out), PostureStatus::kOk);
  EXPECT_NEAR(out.swing(spine).x(), 0.0, 1e-15);  // the plain average
  EXPECT_EQ(MergeArmPostures(left, right, std::numeric_limits<double>::quiet_NaN(), &out),
            PostureStatus::kInvalidInput);
  EXPECT_NEAR(out.swing(spine).y(), 0.2, 1e-15);  // NaN: the average
}

TEST(EvaluateTwoArms, EvaluatesEachArmOnItsOwnSwingThenMerges) {
  std::mt19937_64 rng(80);
  const auto layout = BodyLayout();
  const int spine = layout->Find("spine3"), l_sh = layout->Find("l_shoulder"),
            r_sh = layout->Find("r_shoulder");
  // Each behavior's keys set the spine and that side's shoulder.
  const auto side_posture = [&](int shoulder) {
    Posture p(layout);
    std::uniform_real_distribution<double> u(-1, 1);
    p.SetBall(spine, Eigen::Vector2d(u(rng), u(rng)), u(rng));
    p.SetBall(shoulder, Eigen::Vector2d(u(rng), u(rng)), u(rng));
    return p;
  };
  const SwingEllipse left_range = DefaultLimits(LimbKind::kLeftArm).base_swing;
  BodyBehavior left(left_range, side_posture(l_sh), DefaultSearch(LimbKind::kLeftArm));
  BodyBehavior right(kShoulder, side_posture(r_sh));
  for (int i = 0; i < 20; ++i) {
    ASSERT_EQ(left.AddKey(RandomSwingInEllipse(rng, left_range), side_posture(l_sh)).status,
              BehaviorEditStatus::kOk);
    ASSERT_EQ(right.AddKey(RandomSwingInEllipse(rng, kShoulder), side_posture(r_sh)).status,
              BehaviorEditStatus::kOk);
  }
  TwoArmSample sample = MakeTwoArmSample(left, right);
  TwoArmCursor cursor;
  BehaviorSample alone = left.MakeSample();
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed 80, trial " + std::to_string(trial));
    const Eigen::Vector2d sl = RandomSwingInEllipse(rng, left_range);
    const Eigen::Vector2d sr = RandomSwingInEllipse(rng, kShoulder);
    const double w = std::uniform_real_distribution<double>(0, 1)(rng);
    ASSERT_EQ(EvaluateTwoArms(left, sl, right, sr, w, &cursor, &sample), BehaviorStatus::kOk);
    // Each side is its behavior evaluated alone.
    ASSERT_EQ(left.Evaluate(sl, nullptr, &alone), BehaviorStatus::kOk);
    EXPECT_LE(MaxAbsDiff(sample.left.posture, alone.posture), 1e-15);
    ASSERT_EQ(right.Evaluate(sr, nullptr, &alone), BehaviorStatus::kOk);
    EXPECT_LE(MaxAbsDiff(sample.right.posture, alone.posture), 1e-15);
    // The merge: shoulders copied, spine blended by handedness.
    const Posture& m = sample.posture;
    EXPECT_EQ(m.swing(l_sh), sample.left.posture.swing(l_sh));
    EXPECT_EQ(m.swing(r_sh), sample.right.posture.swing(r_sh));
    EXPECT_NEAR(m.twist(spine),
                (1 - w) * sample.left.posture.twist(spine) + w * sample.right.posture.twist(spine),
                1e-15);
    EXPECT_EQ(m.set_count(), 3);
    // Each arm keeps its own swivel search.
    EXPECT_EQ(sample.left.search.initial, DefaultSearch(LimbKind::kLeftArm).initial);
  }
  // The worse status of the two.
  ASSERT_EQ(EvaluateTwoArms(left, Eigen::Vector2d(9, 0), right, Eigen::Vector2d(0, 0), 0.5,
                            &cursor, &sample),
            BehaviorStatus::kClamped);
  ASSERT_EQ(EvaluateTwoArms(left, Eigen::Vector2d(9, 0), right,
                            Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0), 0.5,
                            &cursor, &sample),
            BehaviorStatus::kInvalidInput);
  EXPECT_TRUE(sample.posture.values().allFinite());
}

// TargetSwing takes its norms by scaling, not from squares: a target a hair
// off -z keeps its swing within pi, and one of components ~1e-158 keeps its
// direction (fuzz inputs corpus/ik_swing_twist/crash-target-swing-*).
TEST(TargetSwing, TinyComponentsKeepTheSwingWithinPiAndOnTheDirection) {
  const Eigen::Vector3d targets[] = {
      {1e-160, 0, -1}, {0, -3e-170, -2}, {8.85e-159, 8.85e-159, 8.85e-159},
      {-1e-300, 2e-300, 5e-301}, {1e200, -3e199, 2e200}, {4e-155, 0, -1e-150}};
  for (const Eigen::Vector3d& target : targets) {
    SCOPED_TRACE(::testing::Message() << target.transpose());
    Eigen::Vector2d swing;
    double distance = 0;
    ASSERT_TRUE(TargetSwing(target, &swing, &distance));
    EXPECT_LE(std::hypot(swing.x(), swing.y()), kPi * (1 + 1e-15));
    const double big = target.cwiseAbs().maxCoeff();
    const Eigen::Vector3d dir = (target / big).normalized();
    EXPECT_NEAR(distance / (big * (target / big).norm()), 1.0, 1e-15);
    EXPECT_LT((SwingQuat(swing) * Eigen::Vector3d::UnitZ() - dir).norm(), 1e-12);
  }
}

std::shared_ptr<const PostureLayout> SpineLayout() {
  return PostureLayout::Create({{"pelvis", JointType::kRootTranslation}, {"spine", JointType::kBall}});
}

Posture SpinePosture(const std::shared_ptr<const PostureLayout>& layout, double value) {
  Posture p(layout);
  p.SetValues(0, std::vector<double>{0, value, 0});
  p.SetValues(1, std::vector<double>{0.1, 0.2, 0.3});
  return p;
}

// Keys whose blend could overflow are refused: swivel params such as
// (min -DBL_MAX, max DBL_MAX) or values ~1e308 would blend into a NaN search
// initial or a non-finite posture. Keys at kMaxSwivelParam and kMaxKeyValue
// are accepted and every blend of them is finite (fuzz inputs
// corpus/ik_behavior/crash-huge-swivel-params, crash-huge-key-values).
TEST(BodyBehavior, RefusesSwivelParamsAndValuesWhoseBlendWouldOverflow) {
  const auto layout = SpineLayout();
  const SwingEllipse range = DefaultLimits(LimbKind::kRightArm).base_swing;
  BodyBehavior b(range, SpinePosture(layout, 0));
  const double big = std::numeric_limits<double>::max();
  const Eigen::Vector2d swing(0.2, 0.3);
  EXPECT_EQ(b.AddKey(swing, SpinePosture(layout, 0.1), SwivelParams{0, -big, big}).status,
            BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.AddKey(swing, SpinePosture(layout, 1e300)).status, BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.SetSwivel(0, SwivelParams{0, -2e6, 1}), BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.SetPosture(1, SpinePosture(layout, -1e151)), BehaviorEditStatus::kInvalidInput);
  EXPECT_EQ(b.KeyCount(), kFrameVertexCount);  // nothing was added

  // At the bounds, every blend stays finite.
  for (KeyId corner = 0; corner < kFrameVertexCount; ++corner) {
    const double sign = corner % 2 == 0 ? 1.0 : -1.0;
    ASSERT_EQ(b.SetPosture(corner, SpinePosture(layout, sign * kMaxKeyValue)), BehaviorEditStatus::kOk);
    ASSERT_EQ(b.SetSwivel(corner, SwivelParams{0, -kMaxSwivelParam, kMaxSwivelParam}),
              BehaviorEditStatus::kOk);
  }
  const AddKeyResult added =
      b.AddKey(swing, SpinePosture(layout, kMaxKeyValue), SwivelParams{kMaxSwivelParam, 0, kMaxSwivelParam});
  ASSERT_EQ(added.status, BehaviorEditStatus::kOk);
  BehaviorSample sample = b.MakeSample();
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.1, 0.25), Eigen::Vector2d(-1.5, 1.7), swing}) {
    SCOPED_TRACE(::testing::Message() << q.transpose());
    ASSERT_EQ(b.Evaluate(q, nullptr, &sample), BehaviorStatus::kOk);
    EXPECT_TRUE(sample.posture.AllFinite());
    EXPECT_TRUE(std::isfinite(sample.search.initial) && std::isfinite(sample.search.min) &&
                std::isfinite(sample.search.max));
    EXPECT_LE(sample.search.min, sample.search.initial);
    EXPECT_LE(sample.search.initial, sample.search.max);
  }
}

// A target a hair off -z, its x or y a subnormal fraction of the rest:
// angle / sin(angle) would be pi / 1e-320, which overflows. The swing is a
// finite one of length pi.
TEST(TargetSwing, SubnormalOffsetFromMinusZGivesASwingOfPi) {
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0, 1e-320, -1), Eigen::Vector3d(-4e-321, 0, -1.7e308),
        Eigen::Vector3d(1e-320, 1e-320, -2)}) {
    SCOPED_TRACE(::testing::Message() << "target " << target.transpose());
    Eigen::Vector2d swing;
    double distance = 0;
    ASSERT_TRUE(TargetSwing(target, &swing, &distance));
    EXPECT_TRUE(swing.allFinite()) << swing.transpose();
    EXPECT_NEAR(swing.norm(), kPi, 1e-12);
    EXPECT_LE(swing.norm(), kPi);
  }
  // Ordinary targets keep their swing.
  Eigen::Vector2d swing;
  double distance = 0;
  ASSERT_TRUE(TargetSwing(Eigen::Vector3d(0, 1, 0), &swing, &distance));
  EXPECT_EQ(swing, Eigen::Vector2d(-0.5 * kPi, 0));
}

// Cursors that locate one swing in the two triangles beside an edge agree
// relative to the located keys' values, not absolutely. s = 0 lies on the
// edge between a key at y = 5e-62 (value 0) and one at y = -3e-31 (value
// 3.5e72): one triangle weights the far key 1.5e-31 (its exact barycentric
// weight), the other 0 (Locate's orientations are exact only to a tolerance
// of the triangle's area), so the outputs, 0 and 5.3e41, differ by a 1.5e-31
// fraction of the keys' values. The frame and edits are those of
// corpus/ik_behavior/crash-cursor-jump-huge-key-values.
TEST(BodyBehavior, CursorsAgreeRelativeToTheLocatedKeysValues) {
  const std::shared_ptr<const PostureLayout> layout =
      PostureLayout::Create({{"pelvis.translation", JointType::kRootTranslation}});
  Posture neutral(layout);
  const double zero[3] = {0, 0, 0};
  neutral.SetValues(0, zero);
  BodyBehavior b(SwingEllipse{0x1.b333333333333p+0, 0x1.e666666666666p+0}, neutral,
                 DefaultSearch(LimbKind::kRightArm), 0x1.12ae6d3f94fp-6);
  Posture near_key(layout), far_key(layout), side_key(layout);
  const double big[3] = {3.5e72, -2e70, 1};
  const double side[3] = {0.5, 0.25, -1};
  near_key.SetValues(0, zero);
  far_key.SetValues(0, big);
  side_key.SetValues(0, side);
  const Eigen::Vector2d near_swing(0, 0x1.333333333p-204), far_swing(0, -0x1.9p-102);
  // The fuzz input's edits, in order: a key at s itself, added first and removed.
  const AddKeyResult at_s = b.AddKey(Eigen::Vector2d::Zero(), near_key);
  ASSERT_EQ(at_s.status, BehaviorEditStatus::kOk);
  ASSERT_EQ(b.AddKey(near_swing, near_key).status, BehaviorEditStatus::kOk);
  ASSERT_EQ(b.AddKey(far_swing, far_key).status, BehaviorEditStatus::kOk);
  ASSERT_EQ(b.RemoveKey(at_s.key), BehaviorEditStatus::kOk);
  ASSERT_EQ(b.AddKey(Eigen::Vector2d(-0x1.535b4d03b4f6ep+0, 0x1.921fb54442d18p+0), side_key).status,
            BehaviorEditStatus::kOk);
  const Eigen::Vector2d s(0, 0);
  BehaviorSample sample = b.MakeSample();
  std::vector<Posture> results;
  std::vector<double> far_weights;
  for (int start = -1; start < b.triangulation().TriangleCount(); ++start) {
    BehaviorCursor cursor;
    cursor.triangle = start;
    ASSERT_EQ(b.Evaluate(s, &cursor, &sample), BehaviorStatus::kOk);
    double far_weight = 0;
    double scale = 0;
    for (int k = 0; k < 3; ++k) {
      const Posture& key = b.KeyPosture(sample.keys[static_cast<size_t>(k)]);
      for (double v : key.values(0)) scale = std::max(scale, std::abs(v));
      if (b.Swing(sample.keys[static_cast<size_t>(k)]) == far_swing) {
        far_weight = sample.weights[k];
      }
    }
    // The blend of its own weights, to 1e-9 of the located keys' values.
    EXPECT_NEAR(sample.posture.values(0)[0], far_weight * big[0], 1e-9 * scale) << start;
    results.push_back(sample.posture);
    far_weights.push_back(far_weight);
  }
  const double keys_scale = 3.5e72;
  for (size_t i = 1; i < results.size(); ++i) {
    for (size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(results[i].values(0)[c], results[0].values(0)[c], 1e-9 * keys_scale)
          << "cursor " << i << ", far weights " << far_weights[i] << " and " << far_weights[0];
    }
  }
}

}  // namespace
}  // namespace reach
