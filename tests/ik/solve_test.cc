#include "reach/ik/solve.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "reach/ik/limb.h"
#include "reach/ik/math.h"
#include "reach/ik/swivel_search.h"

namespace reach {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr LimbKind kKinds[] = {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                               LimbKind::kLeftLeg};

bool IsArm(LimbKind k) { return k == LimbKind::kRightArm || k == LimbKind::kLeftArm; }

// The CLI's default lengths.
Limb TestLimb(LimbKind k) { return IsArm(k) ? MakeLimb(k, 0.30, 0.26) : MakeLimb(k, 0.44, 0.42); }

// Every field of a solution is a finite number and the status a known one.
void ExpectAllFinite(const LimbSolution& s, const std::string& what) {
  EXPECT_TRUE(s.config.allFinite()) << what;
  EXPECT_TRUE(std::isfinite(s.swivel)) << what;
  EXPECT_TRUE(std::isfinite(s.margin)) << what;
  EXPECT_LE(static_cast<int>(s.status), static_cast<int>(LimbStatus::kInvalidInput)) << what;
  EXPECT_LE(static_cast<int>(s.joint), static_cast<int>(LimbJoint::kEndSwing)) << what;
}

// A uniform point of the ellipse e shrunk by `scale`.
Eigen::Vector2d RandomSwingIn(std::mt19937_64& rng, const SwingEllipse& e, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector2d s;
  do {
    s = Eigen::Vector2d(u(rng), u(rng));
  } while (s.squaredNorm() > 1.0);
  return scale * Eigen::Vector2d(s.x() * e.rx, s.y() * e.ry);
}

// Uniform in [lo, hi] shrunk by 1% at each end.
double RandomIn(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo));
  return u(rng);
}

// A configuration strictly within `l`, with the flexion at least
// `min_flexion` so that the swivel is well defined.
LimbConfig RandomConfig(std::mt19937_64& rng, const LimbLimits& l, double min_flexion) {
  LimbConfig c;
  const Eigen::Vector2d base = RandomSwingIn(rng, l.base_swing, 0.98);
  const Eigen::Vector2d end = RandomSwingIn(rng, l.end_swing, 0.98);
  c << base.x(), base.y(), RandomIn(rng, l.base_twist.min, l.base_twist.max),
      RandomIn(rng, std::max(l.mid_flexion.min, min_flexion), l.mid_flexion.max),
      RandomIn(rng, l.mid_twist.min, l.mid_twist.max), end.x(), end.y();
  return c;
}

LimbGoal GoalOf(const LimbPose& p, bool effector) {
  LimbGoal g;
  g.position = effector ? p.effector : p.end;
  g.orientation = p.end_rotation;
  g.for_effector = effector;
  return g;
}

// ---------------------------------------------------------------------------
// The paper's formulas written out on their own, sharing nothing with the
// library: a quaternion is (w, x, y, z), q(a) is the rotation of angle |a|
// about a ("Base Twist"), a point p is rotated as q p q^-1.
struct PaperQuat {
  double w, x, y, z;
};
PaperQuat Mul(const PaperQuat& a, const PaperQuat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
PaperQuat Inverse(const PaperQuat& q) { return {q.w, -q.x, -q.y, -q.z}; }
PaperQuat Q(double ax, double ay, double az) {
  const double n = std::sqrt(ax * ax + ay * ay + az * az);
  if (n == 0) return {1, 0, 0, 0};
  const double s = std::sin(n / 2) / n;
  return {std::cos(n / 2), ax * s, ay * s, az * s};
}
Eigen::Vector3d Rotate(const PaperQuat& q, const Eigen::Vector3d& p) {
  const PaperQuat r = Mul(Mul(q, {0, p.x(), p.y(), p.z()}), Inverse(q));
  return {r.x, r.y, r.z};
}
Eigen::Quaterniond ToEigen(const PaperQuat& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
PaperQuat FromEigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

struct PaperPose {
  Eigen::Vector3d mid, end;
  PaperQuat end_rotation;
};
PaperPose PaperForwardKinematics(double d1, double d2, const LimbConfig& v) {
  const PaperQuat base = Mul(Q(v[0], v[1], 0), Q(0, 0, v[2]));
  const PaperQuat flexed = Mul(base, Q(0, v[3], 0));
  PaperPose p;
  p.mid = Rotate(base, {0, 0, d1});
  p.end = p.mid + Rotate(flexed, {0, 0, d2});
  p.end_rotation = Mul(Mul(flexed, Q(0, 0, v[4])), Q(v[5], v[6], 0));
  return p;
}

// The orbit frame of eq. 1 ("Swivel Angle"); mirrored limbs project +y and
// take v = n x u (limb.h).
void PaperOrbitFrame(const Eigen::Vector3d& e, bool mirrored, Eigen::Vector3d* n,
                     Eigen::Vector3d* u, Eigen::Vector3d* v) {
  const Eigen::Vector3d y = mirrored ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(0, -1, 0);
  *n = e / e.norm();
  const Eigen::Vector3d p = y - y.dot(*n) * *n;
  *u = p / p.norm();
  *v = mirrored ? n->cross(*u) : u->cross(*n);
}

// Paper eqs. 1-6, literally.
LimbConfig PaperSolve(double d1, double d2, bool mirrored, const Eigen::Vector3d& e,
                      const PaperQuat& qe, double phi) {
  Eigen::Vector3d n, u, v;
  PaperOrbitFrame(e, mirrored, &n, &u, &v);
  const double le = e.norm();
  const double v3 = kPi - std::acos((d1 * d1 + d2 * d2 - le * le) / (2 * d1 * d2));  // eq. 2
  // (acos arguments clamped to [-1, 1] only against rounding.)
  const double cos_alpha = (d1 * d1 + le * le - d2 * d2) / (2 * d1 * le);
  const double alpha = std::acos(std::clamp(cos_alpha, -1.0, 1.0));
  const Eigen::Vector3d c = n * d1 * std::cos(alpha);
  const double r = d1 * std::sin(alpha);
  const Eigen::Vector3d m = c + r * (u * std::cos(phi) + v * std::sin(phi));  // eq. 1
  const Eigen::Vector3d z(0, 0, 1);
  const Eigen::Vector3d axis = z.cross(m);
  const Eigen::Vector3d s = axis / axis.norm() * std::acos(std::min(1.0, z.dot(m) / d1));  // eq. 3
  const double v0 = s.x(), v1 = s.y();
  const Eigen::Vector3d f = Rotate(Q(0, v3, 0), {0, 0, d2}) + Eigen::Vector3d(0, 0, d1);
  const Eigen::Vector3d g = Rotate(Inverse(Q(v0, v1, 0)), e);
  const double v2 = std::atan2(f.x() * g.y() - f.y() * g.x(), f.x() * g.x() + f.y() * g.y());  // eq. 4
  const PaperQuat q = Mul(Inverse(Mul(Mul(Q(v0, v1, 0), Q(0, 0, v2)), Q(0, v3, 0))), qe);
  const double v4 = 2 * std::atan2(q.z, q.w);  // eq. 5
  const double beta =
      std::atan2(std::sqrt(q.x * q.x + q.y * q.y), std::sqrt(q.z * q.z + q.w * q.w));
  const double k = 2 * beta / std::sin(beta);
  const double v5 = k * (std::cos(v4 / 2) * q.x + std::sin(v4 / 2) * q.y);  // eq. 6
  const double v6 = k * (-std::sin(v4 / 2) * q.x + std::cos(v4 / 2) * q.y);
  LimbConfig out;
  out << v0, v1, v2, v3, v4, v5, v6;
  return out;
}

// The inverse of eq. 1 in the same terms.
double PaperSwivel(const Eigen::Vector3d& e, const Eigen::Vector3d& m, bool mirrored) {
  Eigen::Vector3d n, u, v;
  PaperOrbitFrame(e, mirrored, &n, &u, &v);
  const Eigen::Vector3d w = m - m.dot(n) * n;
  return std::atan2(w.dot(v), w.dot(u));
}

double JointDistance(const LimbConfig& a, const LimbConfig& b) {
  LimbConfig d = a - b;
  d[2] = WrapAngle(d[2]);
  d[4] = WrapAngle(d[4]);
  return d.cwiseAbs().maxCoeff();
}

TEST(ForwardKinematics, MatchesThePaperFormulas) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    for (int i = 0; i < 2000; ++i) {
      LimbConfig c;
      for (int j = 0; j < 7; ++j) c[j] = u(rng);
      const LimbPose lib = ForwardKinematics(limb, c);
      const PaperPose paper = PaperForwardKinematics(limb.upper, limb.lower, c);
      EXPECT_LE((lib.mid - paper.mid).norm(), 1e-14) << ToString(k) << " seed 41 case " << i;
      EXPECT_LE((lib.end - paper.end).norm(), 1e-14) << ToString(k) << " seed 41 case " << i;
      EXPECT_LE(lib.end_rotation.angularDistance(ToEigen(paper.end_rotation)), 1e-13)
          << ToString(k) << " seed 41 case " << i;
    }
  }
}

TEST(LimbSolve, AgreesWithThePaperFormulas) {
  const std::uint64_t seed = 42;
  std::mt19937_64 rng(seed);
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    const bool mirrored = IsMirrored(k);
    for (int i = 0; i < 5000; ++i) {
      const LimbConfig c = RandomConfig(rng, limb.limits, Deg(10));
      const PaperPose p = PaperForwardKinematics(limb.upper, limb.lower, c);
      const double phi = PaperSwivel(p.end, p.mid, mirrored);
      LimbGoal goal;
      goal.position = p.end;
      goal.orientation = ToEigen(p.end_rotation).normalized();
      const LimbSolution lib = Solve(limb, goal, phi);
      const LimbConfig paper =
          PaperSolve(limb.upper, limb.lower, mirrored, p.end, FromEigen(goal.orientation), phi);
      const std::string where =
          std::string(ToString(k)) + " seed " + std::to_string(seed) + " case " + std::to_string(i);
      ASSERT_EQ(lib.status, LimbStatus::kReached) << where;
      EXPECT_LE(JointDistance(lib.config, paper), 1e-9) << where;
      EXPECT_LE(JointDistance(lib.config, c), 1e-9) << where;
      // And the paper's own FK of the library's answer lands on the goal.
      const PaperPose back = PaperForwardKinematics(limb.upper, limb.lower, lib.config);
      EXPECT_LE((back.mid - p.mid).norm(), 1e-12) << where;
      EXPECT_LE((back.end - p.end).norm(), 1e-12) << where;
      EXPECT_LE(ToEigen(back.end_rotation).angularDistance(goal.orientation), 1e-12) << where;
    }
  }
}

// FK -> Solve at the true swivel -> the same pose and joint values, on every
// limb, with end-joint goals and (every other case) effector goals.
TEST(LimbSolve, RoundTripsRandomReachablePoses) {
  const std::uint64_t seed = 43;
  std::mt19937_64 rng(seed);
  constexpr int kCases = 100000;
  for (LimbKind k : kKinds) {
    Limb limb = TestLimb(k);
    limb.end_offset = IsArm(k) ? Eigen::Vector3d(0.01, -0.02, 0.08)
                               : Eigen::Vector3d(-0.12, 0.0, 0.06);  // palm / sole
    int failures = 0;
    double worst_position = 0, worst_angle = 0, worst_joint = 0;
    for (int i = 0; i < kCases && failures < 10; ++i) {
      const LimbConfig c = RandomConfig(rng, limb.limits, Deg(5));
      const LimbPose p = ForwardKinematics(limb, c);
      double phi = 0;
      ASSERT_TRUE(SwivelOf(limb, c, &phi)) << ToString(k) << " seed " << seed << " case " << i;
      const LimbSolution s = Solve(limb, GoalOf(p, i % 2 == 1), phi);
      const LimbPose q = ForwardKinematics(limb, s.config);
      const double position = std::max({(q.mid - p.mid).norm(), (q.end - p.end).norm(),
                                        (q.effector - p.effector).norm()});
      const double angle = q.end_rotation.angularDistance(p.end_rotation);
      const double joint = JointDistance(s.config, c);
      worst_position = std::max(worst_position, position);
      worst_angle = std::max(worst_angle, angle);
      worst_joint = std::max(worst_joint, joint);
      if (s.status != LimbStatus::kReached || position > 1e-9 || angle > 1e-9 || joint > 1e-9 ||
          std::abs(s.swivel - phi) != 0 || s.tests != 1) {
        ++failures;
        ADD_FAILURE() << ToString(k) << " seed " << seed << " case " << i << ": "
                      << ToString(s.status) << " position " << position << " angle " << angle
                      << " joint " << joint << "\n  config " << c.transpose() << "\n  solved "
                      << s.config.transpose();
      }
    }
    EXPECT_EQ(failures, 0) << ToString(k);
    // %g, not std::to_string's %f: the worst errors are ~1e-16 and printed
    // as "0.000000" by it.
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", worst_position);
    RecordProperty(std::string(ToString(k)) + "_worst_position_m", text);
    std::snprintf(text, sizeof text, "%.3g", worst_angle);
    RecordProperty(std::string(ToString(k)) + "_worst_angle_rad", text);
  }
}

// Twist ranges are arcs (limits.h TwistInRange): a range across pi, such as
// [150, 210] deg, holds the twists on both sides of the cut, and Solve gives
// each twist as its alias within the range, so a pose whose twists lie in
// such ranges solves back to the same numbers, beyond pi or below -pi.
TEST(LimbSolve, RoundTripsTwistsInRangesAcrossPi) {
  const std::uint64_t seed = 47;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  constexpr int kCases = 20000;
  int beyond_pi = 0;
  for (LimbKind k : kKinds) {
    Limb limb = TestLimb(k);
    int failures = 0;
    for (int i = 0; i < kCases && failures < 10; ++i) {
      // Ranges 0.3 to 2 rad wide about +-pi, each crossing it.
      auto across = [&] {
        const double w = 0.3 + 1.7 * u(rng);
        const double mid = (u(rng) < 0.5 ? kPi : -kPi) + (u(rng) - 0.5) * 0.9 * w;
        return Range{mid - 0.5 * w, mid + 0.5 * w};
      };
      limb.limits.base_twist = across();
      limb.limits.mid_twist = across();
      const LimbConfig c = RandomConfig(rng, limb.limits, Deg(5));
      beyond_pi += (std::abs(c[2]) > kPi) + (std::abs(c[4]) > kPi);
      const LimbPose p = ForwardKinematics(limb, c);
      double phi = 0;
      ASSERT_TRUE(SwivelOf(limb, c, &phi)) << ToString(k) << " seed " << seed << " case " << i;
      const LimbSolution s = Solve(limb, GoalOf(p, false), phi);
      const double joint = JointDistance(s.config, c);
      if (s.status != LimbStatus::kReached || joint > 1e-9) {
        ++failures;
        ADD_FAILURE() << ToString(k) << " seed " << seed << " case " << i << ": "
                      << ToString(s.status) << " " << ToString(s.joint) << " joint " << joint
                      << "\n  config " << c.transpose() << "\n  solved " << s.config.transpose();
      }
    }
    EXPECT_EQ(failures, 0) << ToString(k);
  }
  EXPECT_GT(beyond_pi, kCases);  // about half of the twists lie past the cut
}

// Position-only goals leave the end swing and the mid twist neutral.
TEST(LimbSolve, RoundTripsPositionOnlyGoals) {
  const std::uint64_t seed = 44;
  std::mt19937_64 rng(seed);
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    for (int i = 0; i < 10000; ++i) {
      LimbConfig c = RandomConfig(rng, limb.limits, Deg(5));
      c[4] = c[5] = c[6] = 0;
      const LimbPose p = ForwardKinematics(limb, c);
      double phi = 0;
      ASSERT_TRUE(SwivelOf(limb, c, &phi));
      LimbGoal goal;
      goal.position = p.end;
      goal.orientation = Eigen::Quaterniond(0.3, 0.1, 0.2, 0.4);  // ignored (not unit)
      goal.has_orientation = false;
      const LimbSolution s = Solve(limb, goal, phi);
      const std::string where =
          std::string(ToString(k)) + " seed " + std::to_string(seed) + " case " + std::to_string(i);
      ASSERT_EQ(s.status, LimbStatus::kReached) << where;
      EXPECT_LE(JointDistance(s.config, c), 1e-9) << where;
      EXPECT_EQ(s.config[4], 0.0);
      EXPECT_EQ(s.config[5], 0.0);
      EXPECT_EQ(s.config[6], 0.0);
    }
  }
}

// A position-only effector goal: the effector is a point fixed in the mid
// frame after flexion; its swivel is measured about the base-effector axis.
TEST(LimbSolve, RoundTripsPositionOnlyEffectorGoals) {
  const std::uint64_t seed = 45;
  std::mt19937_64 rng(seed);
  for (LimbKind k : kKinds) {
    Limb limb = TestLimb(k);
    limb.end_offset = IsArm(k) ? Eigen::Vector3d(0.01, -0.02, 0.08)
                               : Eigen::Vector3d(-0.12, 0.03, 0.06);
    // The distance to the effector goes as cos(v3 + gamma); Solve takes the
    // branch v3 + gamma in [0, pi], which is eq. 2's when the offset is zero.
    const Eigen::Vector3d w = Eigen::Vector3d(0, 0, limb.lower) + limb.end_offset;
    const double gamma = std::atan2(w.x(), w.z());
    for (int i = 0; i < 10000; ++i) {
      LimbConfig c = RandomConfig(rng, limb.limits, std::max(Deg(5), Deg(5) - gamma));
      c[4] = c[5] = c[6] = 0;
      const LimbPose p = ForwardKinematics(limb, c);
      double phi = 0;
      ASSERT_TRUE(SwivelFromMid(limb, p.effector, p.mid, &phi));
      LimbGoal goal;
      goal.position = p.effector;
      goal.has_orientation = false;
      goal.for_effector = true;
      const LimbSolution s = Solve(limb, goal, phi, {.check_limits = false});
      const std::string where =
          std::string(ToString(k)) + " seed " + std::to_string(seed) + " case " + std::to_string(i);
      ASSERT_EQ(s.status, LimbStatus::kReached) << where;
      const LimbPose q = ForwardKinematics(limb, s.config);
      EXPECT_LE((q.effector - p.effector).norm(), 1e-12) << where;
      EXPECT_LE((q.mid - p.mid).norm(), 1e-12) << where;
      EXPECT_LE(JointDistance(s.config, c), 1e-9) << where;
    }
  }
}

TEST(LimbSolve, ReturnsTheSwivelItWasGiven) {
  std::mt19937_64 rng(46);
  std::uniform_real_distribution<double> swivel(-kPi + 1e-6, kPi);
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    for (int i = 0; i < 2000; ++i) {
      const LimbConfig c = RandomConfig(rng, limb.limits, Deg(10));
      const LimbPose p = ForwardKinematics(limb, c);
      const double phi = swivel(rng);
      const LimbSolution s = Solve(limb, GoalOf(p, false), phi, {.check_limits = false});
      ASSERT_EQ(s.status, LimbStatus::kReached);
      double back = 0;
      ASSERT_TRUE(SwivelOf(limb, s.config, &back));
      EXPECT_LE(std::abs(WrapAngle(back - phi)), 1e-10) << ToString(k) << " seed 46 case " << i;
      const LimbPose q = ForwardKinematics(limb, s.config);
      EXPECT_LE((q.end - p.end).norm(), 1e-12);
      EXPECT_LE(q.end_rotation.angularDistance(p.end_rotation), 1e-12);
    }
  }
}

// The swivel convention (limb.h, DESIGN.md): 0 is the mid joint toward the
// projection of -y (+y for left limbs); positive turns it outward.
TEST(LimbSolve, SwivelZeroIsDownForArmsAndOutwardForLegs) {
  const Eigen::Vector3d up(0, 1, 0), forward(0, 0, 1), left(1, 0, 0);
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    const Eigen::Matrix3d axes = CanonicalAxes(k);
    // Arms reach forward at shoulder height, legs straight down a bit bent.
    const Eigen::Vector3d goal_body = IsArm(k) ? Eigen::Vector3d(0, 0, 0.4)
                                               : Eigen::Vector3d(0, -0.7, 0);
    LimbGoal goal;
    goal.position = axes.transpose() * goal_body;
    goal.has_orientation = false;
    const SolveOptions no_limits{.check_limits = false};
    const LimbPose at0 = ForwardKinematics(limb, Solve(limb, goal, 0.0, no_limits).config);
    const LimbPose at90 = ForwardKinematics(limb, Solve(limb, goal, kPi / 2, no_limits).config);
    const Eigen::Vector3d m0 = axes * at0.mid, m90 = axes * at90.mid;
    const double outward = (k == LimbKind::kRightArm || k == LimbKind::kRightLeg) ? -1.0 : 1.0;
    SCOPED_TRACE(ToString(k));
    if (IsArm(k)) {
      EXPECT_LT(m0.dot(up), -0.1);                 // elbow down
      EXPECT_GT(outward * m90.dot(left), 0.1);     // elbow out to the side
    } else {
      EXPECT_GT(outward * m0.dot(left), 0.1);      // knee out to the side
      EXPECT_GT(m90.dot(forward), 0.1);            // knee forward
    }
  }
}

// The same swivel gives mirror-image elbows and knees for mirror-image goals.
TEST(LimbSolve, MirroredLimbsGiveMirrorImagePoses) {
  const Eigen::Matrix3d mirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();  // body x -> -x
  const Eigen::Matrix3d reflect_y = Eigen::Vector3d(1, -1, 1).asDiagonal();
  const std::pair<LimbKind, LimbKind> pairs[] = {{LimbKind::kRightArm, LimbKind::kLeftArm},
                                                 {LimbKind::kRightLeg, LimbKind::kLeftLeg}};
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> swivel(Deg(-15), Deg(130));
  for (const auto& [right_kind, left_kind] : pairs) {
    const Limb right = TestLimb(right_kind);
    const Limb left = TestLimb(left_kind);
    const Eigen::Matrix3d ar = CanonicalAxes(right_kind), al = CanonicalAxes(left_kind);
    for (int i = 0; i < 2000; ++i) {
      const LimbConfig c = RandomConfig(rng, right.limits, Deg(10));
      const LimbPose p = ForwardKinematics(right, c);
      // The right goal in the body, mirrored, in the left limb's frame. An
      // orientation is a frame: mirror its axes, then flip its y axis so it
      // stays right-handed like every canonical frame.
      const Eigen::Vector3d goal_body = ar * p.end;
      const Eigen::Matrix3d frame_body = ar * p.end_rotation.toRotationMatrix();
      LimbGoal rg = GoalOf(p, false);
      LimbGoal lg;
      lg.position = al.transpose() * (mirror * goal_body);
      lg.orientation = Eigen::Quaterniond(al.transpose() * mirror * frame_body * reflect_y);
      const double phi = swivel(rng);
      const LimbSolution rs = Solve(right, rg, phi);
      const LimbSolution ls = Solve(left, lg, phi);
      const std::string where = std::string(ToString(right_kind)) + " seed 47 case " +
                                std::to_string(i);
      ASSERT_EQ(rs.status == LimbStatus::kReached || rs.status == LimbStatus::kJointLimit, true)
          << where;
      EXPECT_EQ(rs.status, ls.status) << where;
      EXPECT_EQ(rs.joint, ls.joint) << where;
      const Eigen::Vector3d rm = ar * ForwardKinematics(right, rs.config).mid;
      const Eigen::Vector3d lm = al * ForwardKinematics(left, ls.config).mid;
      EXPECT_LE((lm - mirror * rm).norm(), 1e-12) << where;
      // In joint space the mirror is (-v0, v1, -v2, v3, -v4, -v5, v6).
      const Eigen::Matrix<double, 7, 1> sign =
          (Eigen::Matrix<double, 7, 1>() << -1, 1, -1, 1, -1, -1, 1).finished();
      EXPECT_LE(JointDistance(ls.config, sign.cwiseProduct(rs.config)), 1e-10) << where;
    }
  }
}

// ---------------------------------------------------------------------------
// One test per status.

TEST(LimbSolve, ReportsReached) {
  const Limb limb = TestLimb(LimbKind::kRightArm);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.3, -0.2, 0.25);
  goal.has_orientation = false;
  const LimbSolution s = Solve(limb, goal, Deg(30));
  EXPECT_EQ(s.status, LimbStatus::kReached);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(s.joint, LimbJoint::kNone);
  EXPECT_EQ(s.margin, 0.0);
  EXPECT_EQ(s.tests, 1);
  EXPECT_EQ(s.swivel, Deg(30));
  EXPECT_LE((ForwardKinematics(limb, s.config).end - goal.position).norm(), 1e-14);
  EXPECT_STREQ(ToString(s.status), "reached");
}

TEST(LimbSolve, ReportsUnreachableFarWithTheDistance) {
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    const double reach = limb.upper + limb.lower;
    LimbGoal goal;
    goal.position = Eigen::Vector3d(0.3, -0.5, 0.8).normalized() * (reach + 0.123);
    const LimbSolution s = Solve(limb, goal, 0.5);
    EXPECT_EQ(s.status, LimbStatus::kUnreachableFar) << ToString(k);
    EXPECT_NEAR(s.margin, 0.123, 1e-15);
    EXPECT_EQ(s.config, LimbConfig::Zero());
    ExpectAllFinite(s, ToString(k));
  }
  EXPECT_STREQ(ToString(LimbStatus::kUnreachableFar), "unreachable_far");
}

TEST(LimbSolve, ReportsUnreachableNearWithTheDistance) {
  for (LimbKind k : kKinds) {
    Limb limb = TestLimb(k);
    limb.lower = limb.upper - 0.1;  // |upper - lower| = 0.1
    LimbGoal goal;
    goal.position = Eigen::Vector3d(0.3, -0.5, 0.8).normalized() * 0.07;
    const LimbSolution s = Solve(limb, goal, 0.5);
    EXPECT_EQ(s.status, LimbStatus::kUnreachableNear) << ToString(k);
    EXPECT_NEAR(s.margin, 0.03, 1e-15);
    EXPECT_EQ(s.config, LimbConfig::Zero());
  }
  EXPECT_STREQ(ToString(LimbStatus::kUnreachableNear), "unreachable_near");
}

TEST(LimbSolve, SolvesTheExactReachBounds) {
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    const Eigen::Vector3d n = Eigen::Vector3d(0.6, -0.48, 0.64);
    LimbGoal goal;
    goal.position = n * (limb.upper + limb.lower);
    goal.has_orientation = false;
    const SolveOptions no_limits{.check_limits = false};
    // Fully extended: r = 0, the swivel only turns the limb about itself.
    for (double phi : {-2.0, 0.0, 1.0}) {
      const LimbSolution s = Solve(limb, goal, phi, no_limits);
      ASSERT_EQ(s.status, LimbStatus::kReached) << ToString(k);
      // |e| is d1 + d2 only to rounding, and v3 goes as its square root.
      EXPECT_LE(s.config[3], 1e-7);
      EXPECT_LE((ForwardKinematics(limb, s.config).end - goal.position).norm(), 1e-14);
    }
    // Folded flat (v3 = pi): just past the flexion limit.
    goal.position = n * (limb.upper - limb.lower);
    const LimbSolution folded = Solve(limb, goal, 0.3, no_limits);
    ASSERT_EQ(folded.status, LimbStatus::kReached) << ToString(k);
    EXPECT_NEAR(folded.config[3], kPi, 1e-7);  // square root of rounding again
    EXPECT_LE((ForwardKinematics(limb, folded.config).end - goal.position).norm(), 1e-14);
    EXPECT_EQ(Solve(limb, goal, 0.3).status, LimbStatus::kJointLimit);
  }
}

TEST(LimbSolve, ReportsDegenerateAtTheBaseAndOnTheYAxis) {
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    const std::vector<Eigen::Vector3d> degenerate = {
        {0, 0, 0},       {0, 0.4, 0}, {0, -0.4, 0}, {1e-12, 0.4, -1e-12},
        {0, 1e-12, 0},  // at the base (and unreachable near, but degenerate first)
    };
    for (const Eigen::Vector3d& p : degenerate) {
      LimbGoal goal;
      goal.position = p;
      const LimbSolution s = Solve(limb, goal, 0.2, {.closest_if_unreachable = true});
      EXPECT_EQ(s.status, LimbStatus::kDegenerate) << ToString(k) << " " << p.transpose();
      EXPECT_EQ(s.config, LimbConfig::Zero());
      ExpectAllFinite(s, ToString(k));
    }
    // Close to the axis but clear of the tolerance: solved.
    LimbGoal goal;
    goal.position = Eigen::Vector3d(1e-6, 0.4, 0);
    EXPECT_NE(Solve(limb, goal, 0.2, {.check_limits = false}).status, LimbStatus::kDegenerate);
  }
  EXPECT_STREQ(ToString(LimbStatus::kDegenerate), "degenerate");
}

TEST(LimbSolve, ReportsInvalidInputAndNeverNaN) {
  const Limb good_limb = TestLimb(LimbKind::kRightArm);
  LimbGoal good_goal;
  good_goal.position = Eigen::Vector3d(0.3, -0.2, 0.25);
  good_goal.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  ASSERT_NE(Solve(good_limb, good_goal, 0.5).status, LimbStatus::kInvalidInput);

  struct Case {
    std::string name;
    std::function<void(Limb&, LimbGoal&, double&)> spoil;
  };
  std::vector<Case> cases;
  for (double bad : {kNaN, kInf, -kInf}) {
    const std::string b = std::to_string(bad);
    for (int i = 0; i < 3; ++i) {
      cases.push_back({"position[" + std::to_string(i) + "]=" + b,
                       [=](Limb&, LimbGoal& g, double&) { g.position[i] = bad; }});
      cases.push_back({"end_offset[" + std::to_string(i) + "]=" + b,
                       [=](Limb& l, LimbGoal&, double&) { l.end_offset[i] = bad; }});
    }
    for (int i = 0; i < 4; ++i) {
      cases.push_back({"orientation[" + std::to_string(i) + "]=" + b,
                       [=](Limb&, LimbGoal& g, double&) { g.orientation.coeffs()[i] = bad; }});
    }
    cases.push_back({"swivel=" + b, [=](Limb&, LimbGoal&, double& s) { s = bad; }});
    cases.push_back({"upper=" + b, [=](Limb& l, LimbGoal&, double&) { l.upper = bad; }});
    cases.push_back({"lower=" + b, [=](Limb& l, LimbGoal&, double&) { l.lower = bad; }});
  }
  for (double bad : {0.0, -0.0, -0.3}) {
    const std::string b = std::to_string(bad);
    cases.push_back({"upper=" + b, [=](Limb& l, LimbGoal&, double&) { l.upper = bad; }});
    cases.push_back({"lower=" + b, [=](Limb& l, LimbGoal&, double&) { l.lower = bad; }});
  }
  for (double scale : {0.0, 0.5, 1.0 + 2e-6, 1.0 - 2e-6, 2.0}) {
    cases.push_back({"orientation*" + std::to_string(scale), [=](Limb&, LimbGoal& g, double&) {
                       g.orientation.coeffs() *= scale;
                     }});
  }
  cases.push_back({"effector goal, NaN offset", [](Limb& l, LimbGoal& g, double&) {
                     g.for_effector = true;
                     l.end_offset.x() = kNaN;
                   }});
  cases.push_back({"bad limits: rx = 0", [](Limb& l, LimbGoal&, double&) {
                     l.limits.base_swing.rx = 0;
                   }});
  cases.push_back({"bad limits: min > max", [](Limb& l, LimbGoal&, double&) {
                     l.limits.mid_twist = {0.5, -0.5};
                   }});
  cases.push_back({"bad limits: NaN", [](Limb& l, LimbGoal&, double&) {
                     l.limits.mid_flexion.max = kNaN;
                   }});
  cases.push_back({"NaN swivel and goal at the base (invalid comes first)",
                   [](Limb&, LimbGoal& g, double& s) {
                     s = kNaN;
                     g.position.setZero();
                   }});

  for (const Case& c : cases) {
    for (bool closest : {false, true}) {
      Limb limb = good_limb;
      LimbGoal goal = good_goal;
      double swivel = 0.5;
      c.spoil(limb, goal, swivel);
      const LimbSolution s = Solve(limb, goal, swivel, {.closest_if_unreachable = closest});
      EXPECT_EQ(s.status, LimbStatus::kInvalidInput) << c.name;
      EXPECT_EQ(s.config, LimbConfig::Zero()) << c.name;
      EXPECT_EQ(s.joint, LimbJoint::kNone) << c.name;
      ExpectAllFinite(s, c.name);
    }
  }
  // Quaternions are checked with IsUnit's tolerance: 1e-7 off is accepted.
  LimbGoal nearly = good_goal;
  nearly.orientation.coeffs() *= 1.0 + 1e-7;
  EXPECT_NE(Solve(good_limb, nearly, 0.5).status, LimbStatus::kInvalidInput);
  // A position-only goal does not read (or check) its orientation.
  LimbGoal position_only = good_goal;
  position_only.has_orientation = false;
  position_only.orientation.coeffs().setConstant(kNaN);
  EXPECT_NE(Solve(good_limb, position_only, 0.5).status, LimbStatus::kInvalidInput);
  // Limits are only checked (and so only validated) when asked for.
  Limb no_limits = good_limb;
  no_limits.limits = LimbLimits{};
  EXPECT_EQ(Solve(no_limits, good_goal, 0.5, {.check_limits = false}).status,
            LimbStatus::kReached);
  EXPECT_STREQ(ToString(LimbStatus::kInvalidInput), "invalid_input");
}

// Garbage of every kind: whatever the status, no field is ever NaN.
TEST(LimbSolve, NeverOutputsNaN) {
  const std::uint64_t seed = 48;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  const double scales[] = {0.0, 1e-300, 1e-12, 1e-3, 0.3, 1.0, 1e3, 1e150, 1e300, kInf};
  for (int i = 0; i < 20000; ++i) {
    Limb limb = TestLimb(kKinds[i % 4]);
    limb.upper = std::abs(u(rng)) * scales[pick(rng)];
    limb.lower = std::abs(u(rng)) * scales[pick(rng)];
    if (i % 3 == 0) limb.end_offset = Eigen::Vector3d(u(rng), u(rng), u(rng)) * scales[pick(rng)];
    LimbGoal goal;
    goal.position = Eigen::Vector3d(u(rng), u(rng), u(rng)) * scales[pick(rng)];
    if (i % 7 == 0) goal.position[i % 3] = 0;
    goal.orientation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng));
    if (i % 2 == 0) goal.orientation.normalize();
    goal.has_orientation = i % 5 != 0;
    goal.for_effector = i % 4 == 1;
    const double swivel = u(rng) * scales[pick(rng)];
    SolveOptions options;
    options.check_limits = i % 6 != 0;
    options.closest_if_unreachable = i % 2 == 1;
    const LimbSolution s = Solve(limb, goal, swivel, options);
    ExpectAllFinite(s, "seed " + std::to_string(seed) + " case " + std::to_string(i));
  }
}

// The solve works in units of the limb length: scaling the whole problem
// scales the margins and leaves the joint values alone, far beyond the range
// where the squares of metres would overflow or underflow.
TEST(LimbSolve, IsScaleInvariant) {
  Limb limb = TestLimb(LimbKind::kLeftArm);
  limb.end_offset = Eigen::Vector3d(0.01, 0.02, 0.07);
  LimbConfig c;
  c << 0.3, -0.4, 0.2, 1.1, -0.3, 0.2, 0.1;
  const LimbPose p = ForwardKinematics(limb, c);
  for (bool effector : {false, true}) {
    for (bool orientation : {true, false}) {
      LimbGoal goal = GoalOf(p, effector);
      goal.has_orientation = orientation;
      const LimbSolution ref = Solve(limb, goal, 0.4, {.check_limits = false});
      ASSERT_EQ(ref.status, LimbStatus::kReached);
      LimbGoal far = goal;
      far.position *= 3;
      const LimbSolution ref_far = Solve(limb, far, 0.4);
      ASSERT_EQ(ref_far.status, LimbStatus::kUnreachableFar);
      for (double k : {1e-200, 1e-100, 1e-3, 1e3, 1e100, 1e200}) {
        Limb scaled = limb;
        scaled.upper *= k;
        scaled.lower *= k;
        scaled.end_offset *= k;
        LimbGoal g = goal;
        g.position *= k;
        const LimbSolution s = Solve(scaled, g, 0.4, {.check_limits = false});
        SCOPED_TRACE(k);
        ASSERT_EQ(s.status, LimbStatus::kReached);
        EXPECT_LE(JointDistance(s.config, ref.config), 1e-12);
        far.position = goal.position * 3 * k;
        const LimbSolution sf = Solve(scaled, far, 0.4);
        EXPECT_EQ(sf.status, LimbStatus::kUnreachableFar);
        EXPECT_NEAR(sf.margin / k, ref_far.margin, 1e-12);
      }
    }
  }
  // Out of the representable range: a status, not a wrong pose.
  Limb huge = limb;
  huge.upper = huge.lower = 1e305;
  LimbGoal g;
  g.position = Eigen::Vector3d(1e305, 1e305, 0);
  EXPECT_EQ(Solve(huge, g, 0.0).status, LimbStatus::kInvalidInput);
}

// Build a pose that breaks exactly one joint, solve for it at its own swivel,
// and check the joint and the margin.
TEST(LimbSolve, ReportsEachViolatedJointWithItsMargin) {
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    const LimbLimits& l = limb.limits;
    LimbConfig inside;
    inside << 0.2 * l.base_swing.rx, -0.3 * l.base_swing.ry,
        0.5 * (l.base_twist.min + l.base_twist.max), Deg(60),
        0.5 * (l.mid_twist.min + l.mid_twist.max), 0.2 * l.end_swing.rx, 0.3 * l.end_swing.ry;
    ASSERT_TRUE(CheckLimits(l, inside).ok());
    struct Case {
      LimbJoint joint;
      std::function<void(LimbConfig&)> spoil;
      double margin;
    };
    const Case cases[] = {
        {LimbJoint::kBaseSwing, [&](LimbConfig& c) { c[0] = 1.08 * l.base_swing.rx; c[1] = 0; },
         0.08 * l.base_swing.rx},
        {LimbJoint::kBaseTwist, [&](LimbConfig& c) { c[2] = l.base_twist.max + 0.1; }, 0.1},
        {LimbJoint::kBaseTwist, [&](LimbConfig& c) { c[2] = l.base_twist.min - 0.05; }, 0.05},
        {LimbJoint::kMidFlexion, [&](LimbConfig& c) { c[3] = l.mid_flexion.max + Deg(4); },
         Deg(4)},
        {LimbJoint::kMidTwist, [&](LimbConfig& c) { c[4] = l.mid_twist.max + 0.2; }, 0.2},
        {LimbJoint::kMidTwist, [&](LimbConfig& c) { c[4] = l.mid_twist.min - 0.1; }, 0.1},
        {LimbJoint::kEndSwing, [&](LimbConfig& c) { c[5] = 0; c[6] = -1.25 * l.end_swing.ry; },
         0.25 * l.end_swing.ry},
    };
    for (const Case& c : cases) {
      LimbConfig config = inside;
      c.spoil(config);
      const LimbPose p = ForwardKinematics(limb, config);
      double phi = 0;
      ASSERT_TRUE(SwivelOf(limb, config, &phi));
      const LimbSolution s = Solve(limb, GoalOf(p, false), phi);
      SCOPED_TRACE(std::string(ToString(k)) + " " + ToString(c.joint));
      EXPECT_EQ(s.status, LimbStatus::kJointLimit);
      EXPECT_EQ(s.joint, c.joint);
      EXPECT_NEAR(s.margin, c.margin, 1e-9);
      // The pose that was tested comes back, and without the check it is reached.
      EXPECT_LE(JointDistance(s.config, config), 1e-9);
      EXPECT_EQ(Solve(limb, GoalOf(p, false), phi, {.check_limits = false}).status,
                LimbStatus::kReached);
    }
  }
  EXPECT_STREQ(ToString(LimbStatus::kJointLimit), "joint_limit");
  EXPECT_STREQ(ToString(LimbStatus::kCollision), "collision");
}

TEST(LimbSolve, ClosestPoseModeExtendsTowardFarGoals) {
  for (LimbKind k : kKinds) {
    const Limb limb = TestLimb(k);
    const double reach = limb.upper + limb.lower;
    const Eigen::Vector3d n = Eigen::Vector3d(0.5, -0.3, 0.8).normalized();
    LimbGoal goal;
    goal.position = n * (reach + 0.2);
    goal.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
    const LimbSolution s = Solve(limb, goal, 0.7, {.closest_if_unreachable = true});
    SCOPED_TRACE(ToString(k));
    EXPECT_EQ(s.status, LimbStatus::kUnreachableFar);
    EXPECT_NEAR(s.margin, 0.2, 1e-15);
    ExpectAllFinite(s, ToString(k));
    EXPECT_EQ(s.config[3], 0.0);  // fully extended
    const LimbPose p = ForwardKinematics(limb, s.config);
    EXPECT_LE((p.end - n * reach).norm(), 1e-14);
    EXPECT_LE((p.mid - n * limb.upper).norm(), 1e-14);
    EXPECT_LE(p.end_rotation.angularDistance(goal.orientation), 1e-14);  // still oriented
    // Continuous with the bent limb just inside reach at the same swivel.
    goal.position = n * reach * (1 - 1e-10);
    const LimbSolution inside = Solve(limb, goal, 0.7, {.check_limits = false});
    ASSERT_EQ(inside.status, LimbStatus::kReached);
    EXPECT_LE(JointDistance(inside.config, s.config), 1e-4);
  }
}

TEST(LimbSolve, ClosestPoseModeFoldsTowardNearGoals) {
  for (LimbKind k : kKinds) {
    Limb limb = TestLimb(k);
    limb.lower = limb.upper - 0.1;
    const Eigen::Vector3d n = Eigen::Vector3d(0.5, -0.3, 0.8).normalized();
    LimbGoal goal;
    goal.position = n * 0.04;
    goal.has_orientation = false;
    const double phi = 0.9;
    const LimbSolution s = Solve(limb, goal, phi, {.closest_if_unreachable = true});
    SCOPED_TRACE(ToString(k));
    EXPECT_EQ(s.status, LimbStatus::kUnreachableNear);
    EXPECT_NEAR(s.margin, 0.06, 1e-15);
    ExpectAllFinite(s, ToString(k));
    const double fold = limb.limits.mid_flexion.max;
    EXPECT_NEAR(s.config[3], fold, 1e-12);  // folded to the flexion limit
    const LimbPose p = ForwardKinematics(limb, s.config);
    // Pointing at the goal, at the distance that flexion gives, at the swivel.
    const double d = std::sqrt(limb.upper * limb.upper + limb.lower * limb.lower +
                               2 * limb.upper * limb.lower * std::cos(fold));
    EXPECT_LE((p.end - n * d).norm(), 1e-14);
    double back = 0;
    ASSERT_TRUE(SwivelOf(limb, s.config, &back));
    EXPECT_NEAR(back, phi, 1e-12);
  }
}

TEST(LimbSolve, PlacesTheEffectorForEffectorGoals) {
  std::mt19937_64 rng(49);
  Limb limb = TestLimb(LimbKind::kRightArm);
  limb.end_offset = Eigen::Vector3d(0.02, -0.01, 0.09);
  for (int i = 0; i < 2000; ++i) {
    const LimbConfig c = RandomConfig(rng, limb.limits, Deg(10));
    const LimbPose p = ForwardKinematics(limb, c);
    const LimbSolution s = Solve(limb, GoalOf(p, true), Deg(40), {.check_limits = false});
    ASSERT_EQ(s.status, LimbStatus::kReached) << "seed 49 case " << i;
    const LimbPose q = ForwardKinematics(limb, s.config);
    EXPECT_LE((q.effector - p.effector).norm(), 1e-13) << "seed 49 case " << i;
    EXPECT_LE(q.end_rotation.angularDistance(p.end_rotation), 1e-13) << "seed 49 case " << i;
  }
}

// Position-only effector goals are out of reach by the effector's own reach:
// |(0,0,d1) + R_y(v3) w| over v3, w = (0,0,lower) + end_offset.
TEST(LimbSolve, EffectorReachUsesTheEffectorLink) {
  Limb limb = TestLimb(LimbKind::kRightArm);
  limb.end_offset = Eigen::Vector3d(0.03, 0.04, 0.06);
  const Eigen::Vector3d w = Eigen::Vector3d(0, 0, limb.lower) + limb.end_offset;
  const double rho = std::hypot(w.x(), w.z());
  const double reach_max = std::hypot(limb.upper + rho, w.y());
  const double reach_min = std::hypot(limb.upper - rho, w.y());
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.4, 0.9).normalized();
  LimbGoal goal;
  goal.has_orientation = false;
  goal.for_effector = true;
  goal.position = n * (reach_max + 0.05);
  LimbSolution s = Solve(limb, goal, 0.3, {.closest_if_unreachable = true});
  EXPECT_EQ(s.status, LimbStatus::kUnreachableFar);
  EXPECT_NEAR(s.margin, 0.05, 1e-14);
  // The closest pose puts the effector at its full reach toward the goal.
  EXPECT_LE((ForwardKinematics(limb, s.config).effector - n * reach_max).norm(), 1e-13);
  goal.position = n * (reach_max - 1e-6);
  s = Solve(limb, goal, 0.3, {.check_limits = false});
  EXPECT_EQ(s.status, LimbStatus::kReached);
  EXPECT_LE((ForwardKinematics(limb, s.config).effector - goal.position).norm(), 1e-13);
  goal.position = n * (reach_min - 0.01);
  s = Solve(limb, goal, 0.3);
  EXPECT_EQ(s.status, LimbStatus::kUnreachableNear);
  EXPECT_NEAR(s.margin, 0.01, 1e-14);
}

TEST(SwivelFromMid, InvertsEquation1AndRefusesDegenerateFrames) {
  const Limb limb = TestLimb(LimbKind::kRightArm);
  double phi = 123.0;
  EXPECT_FALSE(SwivelFromMid(limb, {0, 0, 0}, {0, 0, 0.3}, &phi));
  EXPECT_FALSE(SwivelFromMid(limb, {0, 0.5, 0}, {0.3, 0, 0}, &phi));
  EXPECT_FALSE(SwivelFromMid(limb, {0, 0, 0.5}, {0, 0, 0.3}, &phi));  // mid on the axis
  EXPECT_FALSE(SwivelFromMid(limb, {kNaN, 0, 0.5}, {0, 0, 0.3}, &phi));
  EXPECT_EQ(phi, 123.0);
  // End along z: u = -y and v = u x n = -x.
  ASSERT_TRUE(SwivelFromMid(limb, {0, 0, 0.5}, {0, -0.1, 0.2}, &phi));
  EXPECT_NEAR(phi, 0.0, 1e-15);
  ASSERT_TRUE(SwivelFromMid(limb, {0, 0, 0.5}, {-0.1, 0, 0.2}, &phi));
  EXPECT_NEAR(phi, kPi / 2, 1e-15);
  // Mirrored: u = +y, v = n x u = -x as well.
  const Limb left = TestLimb(LimbKind::kLeftArm);
  ASSERT_TRUE(SwivelFromMid(left, {0, 0, 0.5}, {0, 0.1, 0.2}, &phi));
  EXPECT_NEAR(phi, 0.0, 1e-15);
  ASSERT_TRUE(SwivelFromMid(left, {0, 0, 0.5}, {-0.1, 0, 0.2}, &phi));
  EXPECT_NEAR(phi, kPi / 2, 1e-15);
  // A straight limb has no swivel.
  EXPECT_FALSE(SwivelOf(limb, LimbConfig::Zero(), &phi));
}

// ---------------------------------------------------------------------------
// SolveWithWrist: position-only goals with the wrist held at given values.

TEST(SolveWithWrist, RoundTripsRandomPosesWithTheirWrists) {
  std::mt19937_64 rng(74);
  for (LimbKind kind : kKinds) {
    Limb limb = TestLimb(kind);
    limb.end_offset = Eigen::Vector3d(0.015, -0.01, 0.085);
    for (int i = 0; i < 2000; ++i) {
      const LimbConfig c = RandomConfig(rng, limb.limits, Deg(15));
      const LimbPose p = ForwardKinematics(limb, c);
      const Eigen::Vector3d wrist(c[4], c[5], c[6]);
      double swivel = 0;
      ASSERT_TRUE(SwivelFromMid(LimbWithWrist(limb, wrist), p.effector, p.mid, &swivel));
      LimbGoal goal;
      goal.position = p.effector;
      goal.has_orientation = false;
      const LimbSolution s = SolveWithWrist(limb, goal, wrist, swivel);
      ASSERT_EQ(s.status, LimbStatus::kReached) << ToString(kind) << " seed 74 case " << i;
      const LimbPose q = ForwardKinematics(limb, s.config);
      EXPECT_LE((q.effector - p.effector).norm(), 1e-12) << ToString(kind) << " seed 74 case " << i;
      EXPECT_LE((q.mid - p.mid).norm(), 1e-9) << ToString(kind) << " seed 74 case " << i;
      EXPECT_LE(q.end_rotation.angularDistance(p.end_rotation), 1e-9)
          << ToString(kind) << " seed 74 case " << i;
      EXPECT_EQ(s.config.tail<3>(), c.tail<3>());
    }
  }
}

TEST(SolveWithWrist, ZeroWristIsThePositionOnlySolve) {
  std::mt19937_64 rng(75);
  Limb limb = TestLimb(LimbKind::kRightArm);
  limb.end_offset = Eigen::Vector3d(0, -0.02, 0.09);
  for (int i = 0; i < 500; ++i) {
    const LimbPose p = ForwardKinematics(limb, RandomConfig(rng, limb.limits, Deg(20)));
    LimbGoal goal;
    goal.position = p.effector;
    goal.has_orientation = false;
    goal.for_effector = true;
    const double swivel = RandomIn(rng, Deg(-15), Deg(130));
    const LimbSolution a = SolveWithWrist(limb, goal, Eigen::Vector3d::Zero(), swivel);
    const LimbSolution b = Solve(limb, goal, swivel);
    ASSERT_EQ(a.status, b.status) << "seed 75 case " << i;
    EXPECT_EQ(a.config, b.config) << "seed 75 case " << i;
  }
}

TEST(SolveWithWrist, ChecksTheWristsLimitsAndRefusesNaN) {
  Limb limb = TestLimb(LimbKind::kRightArm);
  limb.end_offset = Eigen::Vector3d(0, 0, 0.08);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.15, -0.2, 0.35);
  goal.has_orientation = false;
  const Eigen::Vector3d bent(0, 1.5 * limb.limits.end_swing.rx, 0);
  const LimbSolution s = SolveWithWrist(limb, goal, bent, Deg(30));
  EXPECT_EQ(s.status, LimbStatus::kJointLimit);
  EXPECT_EQ(s.joint, LimbJoint::kEndSwing);
  EXPECT_LE((ForwardKinematics(limb, s.config).effector - goal.position).norm(), 1e-12);
  const LimbSolution bad = SolveWithWrist(limb, goal, Eigen::Vector3d(kNaN, 0, 0), Deg(30));
  EXPECT_EQ(bad.status, LimbStatus::kInvalidInput);
  ExpectAllFinite(bad, "NaN wrist");
}
// Lengths lost in the others' sum are refused: a bone 1e-47 of the other
// (lost in upper + lower) would give a pose pointing away from the goal, an
// end offset of 2e37 on a 0.56 m leg one 2.5e37 off it
// (corpus/ik_solve/crash-tiny-bone-wrong-side, crash-huge-end-offset).
TEST(Solve, RefusesBonesAndOffsetsLostInTheOtherLengths) {
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0, 0, 6.28);
  Limb leg = MakeLimb(LimbKind::kRightLeg, 8.3e-48, 6.28);
  EXPECT_EQ(Solve(leg, goal, 0).status, LimbStatus::kInvalidInput);
  leg = MakeLimb(LimbKind::kRightLeg, 1.4e131, 2.2e-308);
  goal.position = Eigen::Vector3d(0, 0, 1e131);
  EXPECT_EQ(Solve(leg, goal, 0).status, LimbStatus::kInvalidInput);

  leg = MakeLimb(LimbKind::kRightLeg, 0.30, 0.26);
  leg.end_offset = Eigen::Vector3d(0, 0, 2e37);
  goal.position = Eigen::Vector3d(0.1, -0.3, 0.2);
  goal.for_effector = true;
  EXPECT_EQ(Solve(leg, goal, 0).status, LimbStatus::kInvalidInput);
  EXPECT_EQ(SolveWithSearch(leg, goal, DefaultSearch(LimbKind::kRightLeg)).status,
            LimbStatus::kInvalidInput);
  // Within the bound a lopsided limb still solves exactly.
  leg = MakeLimb(LimbKind::kRightLeg, 1.0, 1e-11);
  goal = LimbGoal{};
  goal.position = Eigen::Vector3d(0.3, -0.9, 0.1).normalized() * (1.0 + 0.5e-11);
  const LimbSolution sol = Solve(leg, goal, 0, SolveOptions{.check_limits = false});
  ASSERT_EQ(sol.status, LimbStatus::kReached);
  EXPECT_LT((ForwardKinematics(leg, sol.config).end - goal.position).norm(), 1e-12);
}

// How far FK of a solution is from the goal: the point the goal places (end
// joint or effector), and the end orientation (0 for position-only goals).
struct Miss {
  double position = 0;
  double angle = 0;
};

Miss MissOf(const Limb& limb, const LimbGoal& goal, const LimbSolution& sol) {
  const LimbPose pose = ForwardKinematics(limb, sol.config);
  Miss m;
  m.position = ((goal.for_effector ? pose.effector : pose.end) - goal.position).norm();
  if (goal.has_orientation) {
    m.angle = pose.end_rotation.normalized().angularDistance(goal.orientation);
  }
  return m;
}

// A position-only effector goal at full reach with an end offset of 4e-296.
// Next to full reach an acos of the law of cosines is ~sqrt(eps) off: the
// effector flexion and the angle at the base must come from one triangle,
// or FK misses the goal by ~1e-9 (corpus/ik_solve/crash-tiny-end-offset-fk-miss).
TEST(LimbSolve, TinyEndOffsetEffectorGoalAtFullReachLandsOnTheGoal) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  limb.end_offset = Eigen::Vector3d(7.2911220141239639e-304, 5.6008897575375819e-308,
                                    3.9142709371415789e-296);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(-0.48591461536958469, -1.3877787807814457e-17,
                                  -0.27836484435041081);
  goal.has_orientation = false;
  goal.for_effector = true;
  const LimbSolution sol = Solve(limb, goal, -3.1253324961480402);
  EXPECT_EQ(sol.status, LimbStatus::kJointLimit);
  EXPECT_LE(MissOf(limb, goal, sol).position, 1e-14);
}

// The same with an end offset of 0.178, where the acos would leave FK
// 6.5e-9 off (corpus/ik_solve/crash-effector-fk-miss-6.5e-9).
TEST(LimbSolve, EffectorGoalAtFullReachLandsOnTheGoal) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  limb.end_offset = Eigen::Vector3d(0, 0, 0.17803494939069148);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(4.0452340742852088e-275, 0.14300795380941658,
                                  -0.7240471750303048);
  goal.has_orientation = false;
  goal.for_effector = true;
  const LimbSolution sol = Solve(limb, goal, 2.7966334602544434, {.check_limits = false});
  EXPECT_EQ(sol.status, LimbStatus::kReached);
  EXPECT_LE(MissOf(limb, goal, sol).position, 1e-14);
}

// Bones of 1.5 m, an end offset of 6e8 m, a position-only effector goal: an
// acos of the law of cosines would be off by more than the bones can make
// up; the effector lands on the goal
// (corpus/ik_solve/crash-effector-huge-offset-fk-miss).
TEST(LimbSolve, EffectorGoalWithAHugeEndOffsetLandsOnTheGoal) {
  Limb limb = MakeLimb(LimbKind::kLeftArm, 1.5137254901960784, 1.5137254901960784);
  limb.end_offset = Eigen::Vector3d(-595821443.51370239, 0.10274509803921567, 0.10274509803921567);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(-547450248.44743919, 128222070.98188743, -197130714.33866385);
  goal.has_orientation = false;
  goal.for_effector = true;
  const LimbSolution sol = Solve(limb, goal, -3.1415925614259539, {.check_limits = false});
  EXPECT_EQ(sol.status, LimbStatus::kReached);
  // 1e-14 of upper + lower + |end offset| (the ik_solve fuzzer allows 1e-9 of it).
  EXPECT_LE(MissOf(limb, goal, sol).position, 1e-14 * 5.96e8);
}

// The class of both: position-only effector goals within 1e-16..1e-4 of the
// effector's longest or shortest reach, at random offsets, directions and
// swivels.
TEST(LimbSolve, EffectorGoalsNextToTheReachBoundsLandOnTheGoal) {
  const std::uint64_t seed = 2101;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-16.0, -4.0);
  int failures = 0;
  for (int i = 0; i < 20000 && failures < 10; ++i) {
    Limb limb = MakeLimb(static_cast<LimbKind>(i % 4), 0.3, 0.26);
    // Negligible, tiny (as against a limb of 6e8 m, the CI run's "FK misses
    // the goal by 1.61 (scale 5.96e+08)") or palm-sized offsets.
    const double sizes[] = {1e-200, 1e-9, 0.2};
    const double size = sizes[i % 3];
    limb.end_offset = size * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    // The effector's reach bounds: |(0,0,upper) + R_y(v3) w| at v3 + gamma = 0, pi.
    const Eigen::Vector3d w = Eigen::Vector3d(0, 0, limb.lower) + limb.end_offset;
    const double rho = std::hypot(w.x(), w.z());
    const bool far = i % 2 == 0;
    const double bound = std::hypot(limb.upper + (far ? rho : -rho), w.y());
    Eigen::Vector3d dir(unit(rng), unit(rng), unit(rng));
    if (std::hypot(dir.x(), dir.z()) < 0.1) dir.x() = 0.5;  // off the degenerate y axis
    LimbGoal goal;
    goal.position = dir.normalized() * bound * (1.0 + (far ? -1 : 1) * std::pow(10.0, exponent(rng)));
    goal.has_orientation = false;
    goal.for_effector = true;
    const double swivel = kPi * unit(rng);
    const LimbSolution sol = Solve(limb, goal, swivel, {.check_limits = false});
    const Miss miss = MissOf(limb, goal, sol);
    if (sol.status != LimbStatus::kReached || miss.position > 1e-14) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << ToString(sol.status)
                    << " miss " << miss.position << " offset " << limb.end_offset.transpose()
                    << " goal " << goal.position.transpose() << " swivel " << swivel;
    }
  }
  EXPECT_EQ(failures, 0);
}

// A goal at full reach on -z, so the base swing is ~pi. m's distance from
// the z axis (5e-159) taken as the root of a subnormal square is 4e-8 off
// and would scale the swing angle by that: FK must land on the goal
// (corpus/ik_solve/crash-full-reach-fk-miss).
TEST(LimbSolve, FullReachGoalOnMinusZLandsOnTheGoal) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  limb.end_offset = Eigen::Vector3d(0, -0.013333333333333336, 0);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0, -3.0590604449528442e-159, -0.56000000000000005);
  const LimbSolution sol = Solve(limb, goal, 3.1415916535897934);
  EXPECT_EQ(sol.status, LimbStatus::kJointLimit);
  const Miss miss = MissOf(limb, goal, sol);
  EXPECT_LE(miss.position, 1e-14);
  EXPECT_LE(miss.angle, 1e-12);
}

// A right leg with the upper bone along -z (the goal at a right angle,
// swivel 0). A swing quaternion built from 1 + m_z cancels to rounding noise
// there (2e-16 for a true 1e-32), ~2 rad away from the axis-angle (v0, v1)
// FK uses: eqs. 4-6 must use the swing FK uses, so that FK lands on the goal
// with its orientation (corpus/ik_solve/crash-fk-miss-0.03-joint-limit).
TEST(LimbSolve, UpperBoneAlongMinusZLandsOnTheGoal) {
  Limb limb = MakeLimb(LimbKind::kRightLeg, 0.3, 0.26);
  limb.limits.base_swing = {1.0471975511965976, 1.9198621771937625};
  limb.limits.base_twist = {0, 0.78539816339744828};
  limb.limits.mid_flexion = {0, 3.9373904727253572};
  LimbGoal goal;
  goal.position = Eigen::Vector3d(1.2000613082130733e-16, 0.26000000000000001,
                                  -0.30000000000000004);
  goal.orientation = Eigen::Quaterniond(0.70710678118654746, -0.70710678118654757,
                                        1.1102230246251565e-16, -5.5511151231257827e-17);
  ASSERT_TRUE(IsUnit(goal.orientation));
  const LimbSolution sol = Solve(limb, goal, 0);
  EXPECT_EQ(sol.status, LimbStatus::kJointLimit);
  const Miss miss = MissOf(limb, goal, sol);
  EXPECT_LE(miss.position, 1e-14);
  EXPECT_LE(miss.angle, 1e-12);
}

// A left arm folded (upper 0.001, lower 0.5, goal at 0.499 on +z), so the
// upper bone points along -z: the same cancellation would make the swing
// quaternion ~identity where FK swings by pi, the end orientation pi off
// (corpus/ik_solve/crash-end-orientation-off-by-pi).
TEST(LimbSolve, FoldedLimbAlongZKeepsTheEndOrientation) {
  const Limb limb = MakeLimb(LimbKind::kLeftArm, 0.001, 0.5);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(-1.2246467991473531e-19, 7.498798913309288e-33, 0.499);
  goal.orientation = Eigen::Quaterniond(0.077579752025402779, -0.30240037838370504,
                                        0.95001862783266988, 3.5750238964720171e-09);
  ASSERT_TRUE(IsUnit(goal.orientation));
  const LimbSolution sol = Solve(limb, goal, -2.3534379307362717e-185, {.check_limits = false});
  EXPECT_EQ(sol.status, LimbStatus::kReached);
  const Miss miss = MissOf(limb, goal, sol);
  EXPECT_LE(miss.position, 1e-14);
  EXPECT_LE(miss.angle, 1e-12);
}

// The class of the last three: oriented goals whose solution swings the upper
// bone to within 1e-300..1e-2 rad of -z (base swing ~pi), at random twists,
// flexions and end orientations. The goal is FK of such a configuration and
// is solved at its own swivel.
TEST(LimbSolve, BaseSwingNextToPiLandsOnTheGoal) {
  const std::uint64_t seed = 2102;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-300.0, -2.0);
  int failures = 0;
  for (int i = 0; i < 20000 && failures < 10; ++i) {
    const Limb limb = MakeLimb(static_cast<LimbKind>(i % 4), 0.3, 0.26);
    LimbConfig c;
    const double axis = kPi * unit(rng);
    const double swing = kPi - (i % 5 == 0 ? 0.0 : std::pow(10.0, exponent(rng)));
    c[0] = swing * std::cos(axis);
    c[1] = swing * std::sin(axis);
    c[2] = kPi * unit(rng);
    c[3] = i % 7 == 0 ? 0.0 : 0.5 * kPi * (1.0 + unit(rng));  // straight to folded
    c[4] = kPi * unit(rng);
    c[5] = 0.5 * unit(rng);
    c[6] = 0.5 * unit(rng);
    const LimbPose p = ForwardKinematics(limb, c);
    double swivel = 0;
    if (!SwivelOf(limb, c, &swivel)) swivel = 0;  // straight: any swivel
    LimbGoal goal;
    goal.position = p.end;
    goal.orientation = p.end_rotation.normalized();
    const LimbSolution sol = Solve(limb, goal, swivel, {.check_limits = false});
    if (sol.status == LimbStatus::kDegenerate) continue;  // the goal on the y axis
    const Miss miss = MissOf(limb, goal, sol);
    if (sol.status != LimbStatus::kReached || miss.position > 1e-12 || miss.angle > 1e-9) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << ToString(sol.status)
                    << " miss " << miss.position << " angle " << miss.angle << "\n  config "
                    << c.transpose() << "\n  solved " << sol.config.transpose();
    }
  }
  EXPECT_EQ(failures, 0);
}

// A right leg with an upper bone of 1.04e-13 against a lower one of 0.04,
// an oriented effector goal at full reach. The triangle's factors A = d1 +
// d2 - L and C = L + d1 - d2 are only as large as the tiny bone but carry
// the rounding of the long sides: the flexion and the angle at the base
// must agree to within that, or the lower bone points off the goal ray and
// FK misses by ~eps / d1 (corpus/ik_solve/crash-tiny-upper-bone-fk-miss).
TEST(LimbSolve, TinyUpperBoneAtFullReachLandsOnTheGoal) {
  Limb limb = MakeLimb(LimbKind::kRightLeg, 1.0387856152602488e-13, 0.04);
  limb.end_offset = Eigen::Vector3d(0.04, 0.04, 0.04);
  limb.limits.base_swing = {0.04, 1.9198621771937625};
  limb.limits.base_twist = {0.04, 0.04};
  limb.limits.mid_flexion = {0.04, 0.04};
  limb.limits.end_swing = {0.04, 0.78539816339744828};
  LimbGoal goal;
  goal.position = Eigen::Vector3d(-0.045727442661076118, 0.033201188793470504,
                                  0.07448605403006732);
  goal.orientation = Eigen::Quaterniond(0.64647021875924093, 0.04458803673413908,
                                        -0.76158730533479513, 0.0085404678127037892);
  goal.for_effector = true;
  ASSERT_TRUE(IsUnit(goal.orientation));
  const LimbSolution sol = Solve(limb, goal, -kPi);
  EXPECT_EQ(sol.status, LimbStatus::kJointLimit);
  const Miss miss = MissOf(limb, goal, sol);
  EXPECT_LE(miss.position, 1e-14 * 0.109);  // the ik_solve fuzzer allows 1e-9 of upper + lower + offset
  EXPECT_LE(miss.angle, 1e-12);
}

// Upper 1.16e-8 against lower 1.0, the goal halfway between the fold and
// full reach: the same agreement, FK on the goal
// (corpus/ik_solve/crash-tiny-upper-fk-miss-1.6e-9).
TEST(LimbSolve, TinyUpperBoneInsideTheReachLandsOnTheGoal) {
  const Limb limb = MakeLimb(LimbKind::kLeftArm, 1.1641532185403987e-08, 0.99997579376212686);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.79815979870297804, 0.17606519182806349,
                                  0.57610204917838692);
  goal.orientation = Eigen::Quaterniond(-0.23946779006097849, 0.35437897316220185,
                                        0.78339124152932182, -0.45096439282826101);
  ASSERT_TRUE(IsUnit(goal.orientation));
  const LimbSolution sol = Solve(limb, goal, 2.8585217256526582e-314,
                                 {.check_limits = false, .closest_if_unreachable = true});
  EXPECT_EQ(sol.status, LimbStatus::kReached);
  const Miss miss = MissOf(limb, goal, sol);
  EXPECT_LE(miss.position, 1e-14);
  EXPECT_LE(miss.angle, 1e-12);
}

// Upper 3.26e-9 against lower 0.361, near full reach (joint_limit): FK
// lands on the goal (corpus/ik_solve/crash-fk-miss-1.5e-9-joint-limit).
TEST(LimbSolve, TinyUpperBoneNearFullReachLandsOnTheGoal) {
  const Limb limb = MakeLimb(LimbKind::kLeftArm, 3.2596290119131163e-09, 0.36078439707886062);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(-0.34570466620994333, 2.3247161612072487e-10,
                                  -0.1032166010638455);
  goal.orientation = Eigen::Quaterniond(0.17103121842520411, -0.57245402707083815,
                                        -0.22955621944390261, -0.76834149395239171);
  ASSERT_TRUE(IsUnit(goal.orientation));
  const LimbSolution sol = Solve(limb, goal, 0);
  EXPECT_EQ(sol.status, LimbStatus::kJointLimit);
  const Miss miss = MissOf(limb, goal, sol);
  EXPECT_LE(miss.position, 1e-14 * 0.361);
  EXPECT_LE(miss.angle, 1e-12);
}

// The class of the three: an upper bone 1e-12..1e-6 of the lower one, goals
// that FK of a random configuration places (oriented, position-only, or for
// the effector with its orientation), or at exactly full reach or the fold,
// solved at a random swivel.
TEST(LimbSolve, TinyUpperBoneLandsOnTheGoal) {
  const std::uint64_t seed = 2103;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-12.0, -6.0);
  int failures = 0;
  for (int i = 0; i < 20000 && failures < 10; ++i) {
    const double lower = 0.05 + std::abs(unit(rng));
    Limb limb = MakeLimb(static_cast<LimbKind>(i % 4), lower * std::pow(10.0, exponent(rng)),
                         lower);
    if (i % 3 == 2) limb.end_offset = 0.1 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    LimbConfig c;
    for (int j = 0; j < 7; ++j) c[j] = kPi * unit(rng);
    c[3] = 0.5 * kPi * (1.0 + unit(rng));  // straight to folded
    const LimbPose p = ForwardKinematics(limb, c);
    LimbGoal goal;
    goal.position = p.end;
    goal.orientation = p.end_rotation.normalized();
    const int kind = i % 5;
    if (kind == 1) goal.has_orientation = false;
    if (kind == 2) {
      goal.position = p.effector;
      goal.for_effector = true;
    }
    if (kind >= 3) {  // at full reach or the fold
      const double bound = kind == 3 ? limb.upper + limb.lower : limb.lower - limb.upper;
      goal.position = p.end.normalized() * bound;
    }
    const double swivel = kPi * unit(rng);
    const LimbSolution sol = Solve(limb, goal, swivel, {.check_limits = false});
    if (sol.status == LimbStatus::kDegenerate) continue;  // the goal on the y axis
    const Miss miss = MissOf(limb, goal, sol);
    const double scale = limb.upper + limb.lower + limb.end_offset.norm();
    if (sol.status != LimbStatus::kReached || miss.position > 1e-14 * scale ||
        miss.angle > 1e-9) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << ToString(sol.status)
                    << " miss " << miss.position << " angle " << miss.angle << " upper "
                    << limb.upper << " lower " << limb.lower << "\n  config " << c.transpose()
                    << "\n  solved " << sol.config.transpose();
    }
  }
  EXPECT_EQ(failures, 0);
}

// A goal at full reach on -z whose x and y are subnormal (3e-320,
// 2.7e-318), so m = n and its x-y part is subnormal too. A norm of that part
// keeps only a few bits (a swing axis ~1e-6 off unit, (v0, v1) that much off
// pi); FK must land on the goal (corpus/ik_solve/crash-subnormal-swing-axis-fk-miss).
TEST(LimbSolve, FullReachGoalOnMinusZWithSubnormalXYLandsOnTheGoal) {
  const Limb limb = MakeLimb(LimbKind::kLeftArm, 0.3, 0.26);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(3.0459147066112849e-320, 2.7198412616689791e-318,
                                  -0.56000000000000005);
  const LimbSolution sol = Solve(limb, goal, 0);
  EXPECT_EQ(sol.status, LimbStatus::kJointLimit);
  const Miss miss = MissOf(limb, goal, sol);
  EXPECT_LE(miss.position, 1e-14);
  EXPECT_LE(miss.angle, 1e-12);
}

// Its class: goals at full reach on -z or +z whose x and y are each
// 1e-323..1e-140 of the limb (or zero), at random proportions, orientations
// and swivels.
TEST(LimbSolve, FullReachGoalsNextToTheZAxisLandOnTheGoal) {
  const std::uint64_t seed = 2104;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-323.0, -140.0);
  int failures = 0;
  for (int i = 0; i < 20000 && failures < 10; ++i) {
    const double upper = 0.05 + std::abs(unit(rng)), lower = 0.05 + std::abs(unit(rng));
    const Limb limb = MakeLimb(static_cast<LimbKind>(i % 4), upper, lower);
    const double reach = upper + lower;
    LimbGoal goal;
    goal.position = Eigen::Vector3d(i % 7 == 0 ? 0.0 : unit(rng) * std::pow(10.0, exponent(rng)),
                                    unit(rng) * std::pow(10.0, exponent(rng)),
                                    (i % 3 == 0 ? 1.0 : -1.0) * reach);
    goal.position.head<2>() *= reach;
    goal.orientation = Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng));
    if (goal.orientation.norm() < 0.1) goal.orientation = Eigen::Quaterniond::Identity();
    goal.orientation.normalize();
    const double swivel = kPi * unit(rng);
    const LimbSolution sol = Solve(limb, goal, swivel, {.check_limits = false});
    const Miss miss = MissOf(limb, goal, sol);
    if (sol.status != LimbStatus::kReached || miss.position > 1e-14 * reach ||
        miss.angle > 1e-9) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << ToString(sol.status)
                    << " miss " << miss.position << " angle " << miss.angle << " goal "
                    << goal.position.transpose() << " upper " << upper << " lower " << lower
                    << " swivel " << swivel;
    }
  }
  EXPECT_EQ(failures, 0);
}

// A goal of -1.66e308 on each axis is 2.9e308 m out of reach, beyond the
// double range: the unreachable margin saturates at DBL_MAX
// (corpus/ik_solve/crash-far-margin-overflow).
TEST(LimbSolve, FarMarginOfAGoalNearTheDoubleRangeIsFinite) {
  const Limb limb = MakeLimb(LimbKind::kLeftLeg, 1.968627450980392, 0.36718702092002775);
  LimbGoal goal;
  goal.position = Eigen::Vector3d::Constant(-1.6621328048980969e+308);
  goal.has_orientation = false;
  const LimbSolution sol = Solve(limb, goal, 0.0);
  EXPECT_EQ(sol.status, LimbStatus::kUnreachableFar);
  EXPECT_EQ(sol.margin, std::numeric_limits<double>::max());
  EXPECT_TRUE(sol.config.isZero(0.0));
}

// Bones 1.9e-9 apart, the goal 1.9e-9 from the base at the fold. Solve's
// configuration has the swivel asked for (FK in long double gives 7e-8),
// but FK's end, mid + lower bone, cancels to 1.9e-9 with an error ~eps, so
// an n taken from it is 1.9e-7 rad off. SwivelOf takes the limb plane from
// the configuration: what is left is n's turn of u, ~|de| / |e| over n's
// distance from y (0.19): 1e-6
// (corpus/ik_solve/crash-swivelof-near-base-at-the-fold, -2 the right arm).
TEST(LimbSolve, SwivelOfAGoalNearTheBaseAtTheFoldIsTheSwivelAskedFor) {
  const struct {
    LimbKind kind;
    Eigen::Vector3d goal;
  } cases[] = {
      {LimbKind::kLeftArm, {-3.5707121282839578e-10, -1.8280993137471697e-09, 0}},
      {LimbKind::kRightArm, {1.1677121474785605e-09, -1.4511703182551049e-09, 0}},
  };
  for (const auto& c : cases) {
    Limb limb = MakeLimb(c.kind, 0.3, 0.26);
    limb.upper = 0.73725490009813921;
    limb.lower = 0.73725490196078436;
    LimbGoal goal;
    goal.position = c.goal;
    const LimbSolution sol = Solve(limb, goal, 0);
    ASSERT_EQ(sol.status, LimbStatus::kJointLimit) << ToString(c.kind);
    EXPECT_LE(MissOf(limb, goal, sol).position, 1e-15) << ToString(c.kind);
    double phi = 1;
    ASSERT_TRUE(SwivelOf(limb, sol.config, &phi)) << ToString(c.kind);
    EXPECT_LE(std::abs(phi), 1e-5) << ToString(c.kind);
  }
}

// Its class: goals 1e-12..1e-6 (upper + lower) from the base at the fold, the
// bones that far apart, at random directions off the y axis and swivels.
// Solve puts the mid joint within r of the axis, r as small as the rounding
// of the fold allows; SwivelOf is within n's turn of u, 8 eps (upper + lower)
// over the end's distance from y, of the swivel asked for (the ik_solve
// fuzzer's bound without its sqrt(eps) / r term).
TEST(LimbSolve, SwivelOfGoalsNearTheBaseAtTheFoldIsTheSwivelAskedFor) {
  const std::uint64_t seed = 2105;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-12.0, -6.0);
  const double eps = std::numeric_limits<double>::epsilon();
  int failures = 0, checked = 0;
  for (int i = 0; i < 20000 && failures < 10; ++i) {
    const double upper = 0.05 + std::abs(unit(rng));
    const double gap = std::pow(10.0, exponent(rng));
    const double lower = upper * (1 + (i % 2 == 0 ? gap : -gap));
    const Limb limb = MakeLimb(static_cast<LimbKind>(i % 4), upper, lower);
    const double reach = upper + lower;
    Eigen::Vector3d dir(unit(rng), unit(rng), unit(rng));
    if (std::hypot(dir.x(), dir.z()) < 0.05) continue;
    LimbGoal goal;
    goal.position = dir.normalized() * std::abs(upper - lower);
    const double swivel = kPi * unit(rng);
    const LimbSolution sol = Solve(limb, goal, swivel, {.check_limits = false});
    if (sol.status != LimbStatus::kReached) continue;
    const LimbPose pose = ForwardKinematics(limb, sol.config);
    const Eigen::Vector3d n = pose.end.normalized();
    const double r = (pose.mid - pose.mid.dot(n) * n).norm();
    double phi = 0;
    if (!(r > 1e-6 * reach) || !SwivelOf(limb, sol.config, &phi)) continue;
    ++checked;
    const double axis = std::hypot(pose.end.x(), pose.end.z());
    const double d = std::abs(WrapAngle(phi - swivel));
    if (d > 1e-12 + 8 * eps * reach / axis) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": SwivelOf " << phi << " for "
                    << swivel << " (r " << r << ", axis " << axis << ") goal "
                    << goal.position.transpose() << " upper " << upper << " lower " << lower;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_EQ(failures, 0);
}

// The largest joint difference of two configurations, twists wrapped.
double ConfigDistance(const LimbConfig& a, const LimbConfig& b) {
  double d = 0;
  for (int i = 0; i < 7; ++i) d = std::max(d, std::abs(WrapAngle(a[i] - b[i])));
  return d;
}

// A right leg with an end offset of -2.7e-108 in x, so the effector point
// lies on the lower bone's axis, and a position-only effector goal at full
// reach. Eq. 4's f = (wx cos v3 + wz sin v3, wy) is (0, 0) there: it takes
// the plain limb's limiting (1, 0), so the base twist follows the swivel and
// the solution and its intervals ([1.047, 2.531]) are the plain limb's
// (corpus/ik_solve/crash-intervals-effector-on-the-bone-axis-at-full-reach).
TEST(LimbSolve, EffectorOnTheLowerBoneAxisAtFullReachSolvesAsThePlainLimb) {
  Limb limb = MakeLimb(LimbKind::kRightLeg, 0.3, 0.26);
  limb.end_offset = Eigen::Vector3d(-2.7249887192247843e-108, 0, 0);
  const Limb plain = MakeLimb(LimbKind::kRightLeg, 0.3, 0.26);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(0.32331615074619047, 0.32331615074619047,
                                  0.32331615074619047);
  goal.has_orientation = false;
  goal.for_effector = true;
  SwivelSearch search = DefaultSearch(limb.kind);
  search.initial = 1.5707963267948966;
  search.min = 0.52359877559829882;
  search.max = 2.6179938779914944;
  search.step = 0.034906585039886591;
  SwivelIntervalSet set;
  ASSERT_EQ(ComputeSwivelIntervals(limb, goal, search, &set), LimbStatus::kReached);
  for (int k = 0; k <= 24; ++k) {
    const double phi = search.min + (search.max - search.min) * k / 24;
    const LimbSolution sol = Solve(limb, goal, phi);
    const LimbSolution want = Solve(plain, goal, phi);
    EXPECT_EQ(sol.status, want.status) << "swivel " << phi;
    EXPECT_LE(ConfigDistance(sol.config, want.config), 1e-12) << "swivel " << phi;
    if (sol.status == LimbStatus::kReached) {
      EXPECT_TRUE(set.Contains(phi)) << "swivel " << phi;
    }
  }
}

// The class: end offsets along the lower bone's axis (none, or up to 0.2 m
// either way) with a part in the flexion plane normal to it of 0 to 1e-100,
// goals at full reach (to a few ulps) at random directions and swivels. The
// solution is that of the plain limb with the lower bone as long as the
// effector link, and the intervals contain every swivel Solve reaches. (A
// part along y is left out: at full reach it turns eq. 4's f to (0, wy), a
// different base twist from the plain limb's, rightly.)
TEST(LimbSolve, EffectorsOnTheLowerBoneAxisAtFullReachSolveAsThePlainLimb) {
  const std::uint64_t seed = 2106;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> ulps(-4, 4);
  const double eps = std::numeric_limits<double>::epsilon();
  int failures = 0, reached = 0;
  for (int i = 0; i < 4000 && failures < 100000; ++i) {
    const LimbKind kind = static_cast<LimbKind>(i % 4);
    Limb limb = MakeLimb(kind, 0.3, 0.26);
    const double along = i % 3 == 0 ? 0.0 : 0.2 * unit(rng);
    const double normal = i % 5 == 0 ? 0.0 : 1e-100 * unit(rng);
    limb.end_offset = Eigen::Vector3d(normal, 0, along);
    const Limb plain = MakeLimb(kind, limb.upper, limb.lower + along);
    Eigen::Vector3d dir(unit(rng), unit(rng), unit(rng));
    if (std::hypot(dir.x(), dir.z()) < 0.1) dir.x() = 0.5;  // off the degenerate y axis
    LimbGoal goal;
    goal.position = dir.normalized() * (plain.upper + plain.lower) * (1.0 + ulps(rng) * eps);
    goal.has_orientation = false;
    goal.for_effector = true;
    const SwivelSearch search = DefaultSearch(kind);
    SwivelIntervalSet set;
    const LimbStatus status = ComputeSwivelIntervals(limb, goal, search, &set);
    for (int k = 0; k < 4; ++k) {
      const double phi = search.min + (search.max - search.min) * (0.5 + 0.5 * unit(rng));
      const LimbSolution sol = Solve(limb, goal, phi);
      const LimbSolution want = Solve(plain, goal, phi);
      const double d = ConfigDistance(sol.config, want.config);
      const bool missed = sol.status == LimbStatus::kReached &&
                          !(status == LimbStatus::kReached && set.Contains(phi));
      reached += sol.status == LimbStatus::kReached;
      if (d > 1e-6 || missed) {
        ++failures;
        ADD_FAILURE() << "seed " << seed << " case " << i << ": " << ToString(sol.status)
                      << " (plain " << ToString(want.status) << ") config off by " << d
                      << (missed ? ", not in the intervals" : "") << " offset "
                      << limb.end_offset.transpose() << " goal " << goal.position.transpose()
                      << " kind " << ToString(kind) << " swivel " << phi;
      }
    }
  }
  EXPECT_GT(reached, 100);
  EXPECT_EQ(failures, 0);
}

// An oriented effector goal whose orientation has |q|^2 = 1 - 5.8e-8, unit
// within kUnitTolerance, and a palm of 0.28 m. Eigen's q * v takes q as unit
// and would stretch the end offset by ~5.8e-8: the end joint's goal is
// position - q * end_offset with q normalized, as FK's effector is
// (corpus/ik_solve/crash-near-unit-orientation-offset-fk-miss).
TEST(LimbSolve, NearUnitOrientationWithAnEndOffsetLandsTheEffectorOnTheGoal) {
  Limb limb = MakeLimb(LimbKind::kRightArm, 0.3, 0.26);
  limb.end_offset = Eigen::Vector3d(-0.19378661392111951, 9.4677001326163264e-306, 0.2);
  LimbGoal goal;
  goal.position =
      Eigen::Vector3d(0.39195741905885789, 0.39195741905885789, 0.07961635067360795);
  goal.orientation = Eigen::Quaterniond(0, 3.2114266979681025e-322, -0.99999997112900019,
                                        1.7800590868057611e-307);
  goal.has_orientation = true;
  goal.for_effector = true;
  ASSERT_TRUE(IsUnit(goal.orientation));
  const LimbSolution sol = Solve(limb, goal, -2.3535810106820319e-185, {.check_limits = false});
  EXPECT_EQ(sol.status, LimbStatus::kReached);
  const Miss miss = MissOf(limb, goal, sol);
  EXPECT_LE(miss.position, 1e-14);
  EXPECT_LE(miss.angle, 1e-12);
}

// The class: oriented effector goals placed by FK of random configurations,
// with the orientation scaled by 1 + d, |d| < kUnitTolerance, and end offsets
// up to 0.2 m a side. Solve (and the intervals, which place the end joint
// the same way) take the orientation normalized: the effector lands on the
// goal, and every swivel Solve reaches within limits is in the intervals.
TEST(LimbSolve, NearUnitOrientationsWithEndOffsetsLandTheEffectorOnTheGoal) {
  const std::uint64_t seed = 3307;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int failures = 0, in_limits = 0;
  for (int i = 0; i < 4000 && failures < 10; ++i) {
    const LimbKind kind = static_cast<LimbKind>(i % 4);
    Limb limb = MakeLimb(kind, 0.3, 0.26);
    limb.end_offset = 0.2 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    LimbConfig c;
    for (int j = 0; j < 7; ++j) c[j] = 1.2 * unit(rng);
    c[3] = 0.1 + 1.4 * (0.5 + 0.5 * unit(rng));  // bent: away from the fold and full reach
    const LimbPose pose = ForwardKinematics(limb, c);
    LimbGoal goal;
    goal.position = pose.effector;
    const double d = 0.99 * kUnitTolerance * unit(rng);
    goal.orientation = Eigen::Quaterniond(pose.end_rotation.normalized().coeffs() * (1.0 + d));
    goal.has_orientation = true;
    goal.for_effector = true;
    const double swivel = kPi * unit(rng);
    const LimbSolution sol = Solve(limb, goal, swivel, {.check_limits = false});
    const Miss miss = MissOf(limb, goal, sol);
    bool missed_interval = false;
    if (Solve(limb, goal, swivel).status == LimbStatus::kReached) {
      ++in_limits;
      SwivelSearch search = DefaultSearch(kind);
      search.min = swivel - 0.1;
      search.max = swivel + 0.1;
      search.initial = swivel;
      SwivelIntervalSet set;
      missed_interval = ComputeSwivelIntervals(limb, goal, search, &set) != LimbStatus::kReached ||
                        !set.Contains(swivel);
    }
    if (sol.status != LimbStatus::kReached || miss.position > 1e-13 || missed_interval) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << ToString(sol.status)
                    << " miss " << miss.position << (missed_interval ? ", not in the intervals" : "")
                    << " |q| - 1 = " << d << " offset " << limb.end_offset.transpose()
                    << " goal " << goal.position.transpose() << " swivel " << swivel;
    }
  }
  EXPECT_GT(in_limits, 20);
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace reach
