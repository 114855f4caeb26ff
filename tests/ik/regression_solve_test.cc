// Regressions of the analytical solve (paper eqs. 1-6) found by the ik_solve
// fuzzer: each test is the plain-unit form of one committed input,
// tests/fuzz/corpus/ik_solve/crash-<what>, plus a seeded property test of the
// input class it stands for.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "reach/ik/limb.h"
#include "reach/ik/math.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"

namespace reach {
namespace {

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

// corpus/ik_solve/crash-tiny-end-offset-fk-miss: a position-only effector goal
// at full reach with an end offset of 4e-296. The effector flexion came from
// acos of the law of cosines, ~sqrt(eps) off next to full reach, while the
// angle at the base came from the goal distance's triangle: the two disagreed
// and FK missed by 1.2e-9 (joint_limit).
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

// corpus/ik_solve/crash-effector-fk-miss-6.5e-9: the same acos with an end
// offset of 0.178: reached, but FK 6.5e-9 off.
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

// corpus/ik_solve/crash-effector-huge-offset-fk-miss: the class of the CI
// run's unsaved "FK misses the goal by 1.61 (scale 5.96e+08)", found again
// by the pre-fix fuzzer: bones of 1.5 m, an end offset of 6e8 m, a
// position-only effector goal. The acos was off by more than the bones
// could make up: FK 0.76 m off (reached).
TEST(LimbSolve, EffectorGoalWithAHugeEndOffsetLandsOnTheGoal) {
  Limb limb = MakeLimb(LimbKind::kLeftArm, 1.5137254901960784, 1.5137254901960784);
  limb.end_offset = Eigen::Vector3d(-595821443.51370239, 0.10274509803921567, 0.10274509803921567);
  LimbGoal goal;
  goal.position = Eigen::Vector3d(-547450248.44743919, 128222070.98188743, -197130714.33866385);
  goal.has_orientation = false;
  goal.for_effector = true;
  const LimbSolution sol = Solve(limb, goal, -3.1415925614259539, {.check_limits = false});
  EXPECT_EQ(sol.status, LimbStatus::kReached);
  // 1e-14 of upper + lower + |end offset| (the fuzzer allows 1e-9 of it).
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

// corpus/ik_solve/crash-full-reach-fk-miss: a goal at full reach on -z, so the
// base swing is ~pi. m's distance from the z axis (5e-159) was taken as the
// root of a subnormal square, 4e-8 off, and scaled the swing angle by that:
// FK 6.7e-8 off the goal.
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

// corpus/ik_solve/crash-fk-miss-0.03-joint-limit: a right leg with the upper
// bone along -z (the goal at a right angle, swivel 0). The swing quaternion's
// 1 + m_z cancelled to rounding noise (2e-16 for a true 1e-32), so the
// quaternion used by eqs. 4-6 was turned ~2 rad away from the axis-angle
// (v0, v1) FK uses: FK 0.031 off the goal, the orientation 0.98 rad off.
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

// corpus/ik_solve/crash-end-orientation-off-by-pi: a left arm folded (upper
// 0.001, lower 0.5, goal at 0.499 on +z), so the upper bone points along -z:
// the same cancellation made the swing quaternion ~identity where FK swings
// by pi, and the end orientation came out pi off.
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

// corpus/ik_solve/crash-tiny-upper-bone-fk-miss: a right leg with an upper
// bone of 1.04e-13 against a lower one of 0.04, an oriented effector goal at
// full reach. The triangle's factors A = d1 + d2 - L and C = L + d1 - d2 are
// only as large as the tiny bone but carry the rounding of the long sides, so
// the flexion came out 0.039 rad and the angle at the base, taken from the
// triangle of the goal distance, disagreed with it by ~eps / d1: the lower
// bone pointed off the goal ray and FK missed by 3.4e-8 (joint_limit).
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
  EXPECT_LE(miss.position, 1e-14 * 0.109);  // the fuzzer allows 1e-9 of upper + lower + offset
  EXPECT_LE(miss.angle, 1e-12);
}

// corpus/ik_solve/crash-tiny-upper-fk-miss-1.6e-9: upper 1.16e-8 against
// lower 1.0, the goal halfway between the fold and full reach: the same
// disagreement, FK 1.6e-9 off (reached).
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

// corpus/ik_solve/crash-fk-miss-1.5e-9-joint-limit (the seeded 30 s run on
// 68e1f46): upper 3.26e-9 against lower 0.361, near full reach: FK 1.5e-9
// off (joint_limit).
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

// corpus/ik_solve/crash-subnormal-swing-axis-fk-miss (the 10-minute
// run after the fix above): a goal at full reach on -z whose x and y are
// subnormal (3e-320, 2.7e-318), so m = n and its x-y part is subnormal too.
// Its norm kept only a few bits: the swing axis (ax, ay) came out ~1e-6 off
// unit and (v0, v1) swung by that much more or less than pi: FK 6.4e-7 off.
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

// corpus/ik_solve/crash-far-margin-overflow (the 120 s run after these fixes):
// a goal of -1.66e308 on each axis is 2.9e308 m out of reach, beyond the
// double range: the unreachable margin came out Inf. It saturates at DBL_MAX.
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

// corpus/ik_solve/crash-swivelof-near-base-at-the-fold (and -2, the right
// arm): bones 1.9e-9 apart, the goal 1.9e-9 from the base at the fold. Solve's
// configuration has the swivel asked for (FK in long double gives 7e-8), but
// FK's end, mid + lower bone, cancels to 1.9e-9 with an error ~eps: n was off
// by 1.9e-7 rad and the mid's part normal to n, 0.74 m along n, by 1.4e-7 m
// against its r = 3.1e-4: SwivelOf gave 4.3e-4 rad. It takes the limb plane
// from the configuration now; what is left is n's turn of u, ~|de| / |e| over
// n's distance from y (0.19): 1e-6.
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
// over the end's distance from y, of the swivel asked for (the fuzzer's
// bound without its sqrt(eps) / r term).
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

// corpus/ik_solve/crash-intervals-effector-on-the-bone-axis-at-full-reach: a
// right leg with an end offset of -2.7e-108 in x, so the effector point lies
// on the lower bone's axis, and a position-only effector goal at full reach.
// Eq. 4's f = (wx cos v3 + wz sin v3, wy) was (0, 0) there, and the base twist
// came out 0 at every swivel: reached at 0.52, outside the intervals
// ([1.047, 2.531], the plain limb's, whose twist follows the swivel). f now
// takes the plain limb's limiting (1, 0), and the solution is the plain
// limb's.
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

// corpus/ik_solve/crash-near-unit-orientation-offset-fk-miss: an oriented
// effector goal whose orientation has |q|^2 = 1 - 5.8e-8, unit within
// kUnitTolerance, and a palm of 0.28 m. The end joint's goal was position -
// q * end_offset with Eigen's q * v, which takes q as unit and stretched the
// offset by ~5.8e-8: FK's effector (on the normalized orientation) missed by
// 3.2e-8.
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
