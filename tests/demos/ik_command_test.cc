#include "ik_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "command.h"
#include "ik_csv.h"
#include "reach/ik/math.h"
#include "support/random.h"

namespace reach::cli {
namespace {

using testing::Uniform;

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

RunResult RunIkOn(std::vector<std::string_view> args, const std::string& input) {
  std::istringstream in(input);
  std::ostringstream out, err;
  RunResult r;
  r.exit_code = RunIk(args, in, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// An output row read back.
struct OutRow {
  std::string status;
  LimbConfig config = LimbConfig::Zero();
  double swivel = 0;
  int tests = -1;
};

OutRow ParseOutRow(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) f.push_back(field);
  OutRow row;
  EXPECT_EQ(f.size(), 10u) << line;
  if (f.size() != 10) return row;
  row.status = f[0];
  std::string error;
  for (int i = 0; i < 7; ++i) {
    EXPECT_TRUE(ParseNumber(f[static_cast<size_t>(i) + 1], &row.config[i], &error)) << line;
  }
  EXPECT_TRUE(ParseNumber(f[8], &row.swivel, &error)) << line;
  row.tests = std::stoi(f[9]);
  return row;
}

std::string GoalLine(const Eigen::Vector3d& p, const Eigen::Quaterniond* q, const double* swivel) {
  std::string line = FormatNumber(p.x()) + "," + FormatNumber(p.y()) + "," + FormatNumber(p.z());
  if (q != nullptr) {
    line += "," + FormatNumber(q->w()) + "," + FormatNumber(q->x()) + "," + FormatNumber(q->y()) +
            "," + FormatNumber(q->z());
  } else {
    line += ",,,,";
  }
  line += ",";
  if (swivel != nullptr) line += FormatNumber(*swivel);
  return line + "\n";
}

// A configuration inside 90% of every limit, the arm never straight.
LimbConfig RandomConfigWithinLimits(std::mt19937_64& rng, const LimbLimits& l) {
  auto swing = [&](const SwingEllipse& e) {
    const double r = 0.9 * std::sqrt(Uniform(rng, 0, 1));
    const double a = Uniform(rng, -kPi, kPi);
    return Eigen::Vector2d(e.rx * r * std::cos(a), e.ry * r * std::sin(a));
  };
  auto range = [&](const Range& g, double floor) {
    const double mid = 0.5 * (g.min + g.max), half = 0.45 * (g.max - g.min);
    return Uniform(rng, std::max(mid - half, floor), mid + half);
  };
  const Eigen::Vector2d base = swing(l.base_swing), end = swing(l.end_swing);
  LimbConfig v;
  v << base.x(), base.y(), range(l.base_twist, -10), range(l.mid_flexion, 0.2),
      range(l.mid_twist, -10), end.x(), end.y();
  return v;
}

TEST(IkArgs, DefaultsAreTheRightArmWithItsSearch) {
  IkConfig config;
  std::string error;
  ASSERT_TRUE(ParseIkArgs({}, &config, &error)) << error;
  EXPECT_EQ(config.limb.kind, LimbKind::kRightArm);
  EXPECT_EQ(config.limb.upper, kDefaultArmUpper);
  EXPECT_EQ(config.limb.lower, kDefaultArmLower);
  const SwivelSearch d = DefaultSearch(LimbKind::kRightArm);
  EXPECT_EQ(config.search.initial, d.initial);
  EXPECT_EQ(config.search.min, d.min);
  EXPECT_EQ(config.search.max, d.max);
  EXPECT_EQ(config.search.max_tests, d.max_tests);
  EXPECT_TRUE(config.check_limits);
  EXPECT_FALSE(config.closest);
  EXPECT_FALSE(config.help);
}

TEST(IkArgs, OptionsOverrideTheLimbDefaultsInAnyOrder) {
  IkConfig config;
  std::string error;
  const std::vector<std::string_view> args = {
      "--initial", "10deg", "--limb=left-leg", "--upper", "0.5", "--lower=0.45", "--min=-0.1",
      "--max",     "2",     "--step",          "0.01",    "--growth", "0", "--max-tests",
      "12",        "--no-intervals", "--no-limits", "--closest"};
  ASSERT_TRUE(ParseIkArgs(args, &config, &error)) << error;
  EXPECT_EQ(config.limb.kind, LimbKind::kLeftLeg);
  EXPECT_EQ(config.limb.upper, 0.5);
  EXPECT_EQ(config.limb.lower, 0.45);
  EXPECT_DOUBLE_EQ(config.search.initial, Deg(10));
  EXPECT_EQ(config.search.min, -0.1);
  EXPECT_EQ(config.search.max, 2.0);
  EXPECT_EQ(config.search.step, 0.01);
  EXPECT_EQ(config.search.growth, 0.0);
  EXPECT_EQ(config.search.max_tests, 12);
  EXPECT_FALSE(config.search.use_limit_intervals);
  EXPECT_FALSE(config.check_limits);
  EXPECT_TRUE(config.closest);
  // The limits are the left leg's.
  const LimbLimits want = DefaultLimits(LimbKind::kLeftLeg);
  EXPECT_EQ(config.limb.limits.mid_flexion.max, want.mid_flexion.max);
  EXPECT_EQ(config.limb.limits.base_swing.rx, want.base_swing.rx);
}

TEST(IkArgs, LegsGetLegLengths) {
  IkConfig config;
  std::string error;
  ASSERT_TRUE(ParseIkArgs(std::vector<std::string_view>{"--limb", "right-leg"}, &config, &error));
  EXPECT_EQ(config.limb.upper, kDefaultLegUpper);
  EXPECT_EQ(config.limb.lower, kDefaultLegLower);
}

TEST(IkArgs, RejectsEachBadOptionWithItsReason) {
  struct Case {
    std::vector<std::string_view> args;
    const char* reason;
  };
  const Case cases[] = {
      {{"--frobnicate"}, "unknown option --frobnicate"},
      {{"goals.csv"}, "unexpected argument 'goals.csv'"},
      {{"--limb"}, "option --limb needs a value"},
      {{"--limb", "tail"}, "'tail' is not one of right-arm"},
      {{"--upper", "0"}, "--upper: length must be > 0"},
      {{"--lower", "-1"}, "--lower: length must be > 0"},
      {{"--upper", "inf"}, "--upper: 'inf' is not finite"},
      {{"--upper", "long"}, "--upper: 'long' is not a number"},
      {{"--initial", "nan"}, "--initial: 'nan' is not finite"},
      {{"--max-tests", "0"}, "--max-tests: '0' is not an integer >= 1"},
      {{"--max-tests", "2.5"}, "--max-tests: '2.5' is not an integer >= 1"},
      {{"--step", "0"}, "--step: must be > 0"},
      {{"--growth", "-1deg"}, "--growth: must be >= 0"},
      {{"--min", "1", "--max", "0"}, "search range is empty"},
      {{"--initial", "200deg"}, "is outside the search range"},
      {{"--no-limits=yes"}, "option --no-limits takes no value"},
  };
  for (const Case& c : cases) {
    IkConfig config;
    std::string error;
    EXPECT_FALSE(ParseIkArgs(c.args, &config, &error)) << c.reason;
    EXPECT_NE(error.find(c.reason), std::string::npos)
        << "got '" << error << "', expected '" << c.reason << "'";
  }
}

TEST(IkCommand, HelpPrintsUsageAndExitsZero) {
  const RunResult r = RunIkOn({"--help"}, "");
  EXPECT_EQ(r.exit_code, kExitOk);
  EXPECT_EQ(r.out, IkUsage());
  EXPECT_TRUE(r.err.empty());
}

TEST(IkCommand, BadOptionOrHeaderExitsTwoWithNothingOnStdout) {
  for (const auto& [args, input] :
       std::vector<std::pair<std::vector<std::string_view>, std::string>>{
           {{"--bogus"}, "x,y,z,qw,qx,qy,qz,swivel\n"},
           {{}, "x,y,z,qw,qx,qy,qz\n0,0,0.4,1,0,0,0\n"},
           {{}, ""},
           {{}, "\n  \n"}}) {
    const RunResult r = RunIkOn(args, input);
    EXPECT_EQ(r.exit_code, kExitUsage) << input;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("reach ik: "), std::string::npos) << r.err;
  }
}

TEST(IkCommand, MalformedRowIsAnsweredAndTheNextRowsAreSolved) {
  const RunResult r = RunIkOn({}, "x,y,z,qw,qx,qy,qz,swivel\n"
                            "0.2,-0.3,0.3,,,,,\n"
                            "0.2,-0.3,oops,,,,,\n"
                            "\n"
                            "0.2,-0.3,0.3,,,,,0.5\n");
  EXPECT_EQ(r.exit_code, kExitOk);
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 4u) << r.out;
  EXPECT_EQ(lines[0], kIkOutputHeader);
  EXPECT_EQ(ParseOutRow(lines[1]).status, "reached") << lines[1];
  EXPECT_EQ(lines[2], FormatInvalidRow());
  EXPECT_EQ(ParseOutRow(lines[3]).status, "reached") << lines[3];
  EXPECT_EQ(r.err, "reach ik: line 3: column z: 'oops' is not a number\n");
}

// Random configurations within limits -> FK -> CSV -> reach ik -> FK of the
// answer: the same end pose, at the given swivel or one the search found.
TEST(IkCommand, RoundTripsRandomPoseGoalsThroughCsv) {
  const uint64_t seed = 7001;
  std::mt19937_64 rng(seed);
  IkConfig config;
  std::string error;
  ASSERT_TRUE(ParseIkArgs({}, &config, &error)) << error;
  const Limb& limb = config.limb;

  struct Goal {
    LimbPose pose;
    bool has_swivel = false;
    double swivel = 0;
  };
  std::vector<Goal> goals;
  std::string input = std::string(kIkInputHeader) + "\n";
  while (goals.size() < 200) {
    const LimbConfig v = RandomConfigWithinLimits(rng, limb.limits);
    Goal g;
    g.pose = ForwardKinematics(limb, v);
    if (!SwivelOf(limb, v, &g.swivel)) continue;
    g.has_swivel = goals.size() % 2 == 0;  // every other row searches
    input += GoalLine(g.pose.end, &g.pose.end_rotation, g.has_swivel ? &g.swivel : nullptr);
    goals.push_back(g);
  }
  const RunResult r = RunIkOn({}, input);
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), goals.size() + 1);
  int searched_reached = 0;
  for (size_t i = 0; i < goals.size(); ++i) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " row " + std::to_string(i + 1) + ": " +
                 lines[i + 1]);
    const OutRow row = ParseOutRow(lines[i + 1]);
    const Goal& g = goals[i];
    if (g.has_swivel) {
      // The pose was made within limits at this swivel: it must be reached there.
      ASSERT_EQ(row.status, "reached");
      EXPECT_EQ(row.swivel, g.swivel);
      EXPECT_EQ(row.tests, 1);
    } else {
      // The search may fail when the swivel that made the pose is outside
      // its range; then the status says a joint limit blocked it.
      ASSERT_TRUE(row.status == "reached" || row.status == "joint_limit") << row.status;
      EXPECT_GE(row.tests, 1);
      EXPECT_LE(row.tests, config.search.max_tests);
      if (row.status != "reached") continue;
      ++searched_reached;
      EXPECT_GE(row.swivel, config.search.min);
      EXPECT_LE(row.swivel, config.search.max);
    }
    EXPECT_TRUE(CheckLimits(limb.limits, row.config).ok());
    const LimbPose got = ForwardKinematics(limb, row.config);
    EXPECT_LT((got.end - g.pose.end).norm(), 1e-9);
    EXPECT_LT(got.end_rotation.angularDistance(g.pose.end_rotation), 1e-9);
  }
  EXPECT_GT(searched_reached, 0);
}

TEST(IkCommand, PositionOnlyGoalsKeepTheWristNeutral) {
  const RunResult r = RunIkOn({}, "x,y,z,qw,qx,qy,qz,swivel\n0.15,-0.25,0.35,,,,,\n0.15,-0.25,0.35,,,,,0.3\n");
  ASSERT_EQ(r.exit_code, kExitOk);
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 3u);
  IkConfig config;
  std::string error;
  ASSERT_TRUE(ParseIkArgs({}, &config, &error));
  for (size_t i = 1; i < lines.size(); ++i) {
    const OutRow row = ParseOutRow(lines[i]);
    ASSERT_EQ(row.status, "reached") << lines[i];
    EXPECT_EQ(row.config[4], 0.0);
    EXPECT_EQ(row.config[5], 0.0);
    EXPECT_EQ(row.config[6], 0.0);
    const LimbPose got = ForwardKinematics(config.limb, row.config);
    EXPECT_LT((got.end - Eigen::Vector3d(0.15, -0.25, 0.35)).norm(), 1e-9) << lines[i];
  }
  EXPECT_EQ(ParseOutRow(lines[2]).swivel, 0.3);
}

TEST(IkCommand, ClosestModeGivesTheExtendedArmTowardAFarGoal) {
  const Eigen::Vector3d goal(0.3, -0.4, 0.8);  // 0.94 m away; the arm is 0.56 m
  const std::string input = "x,y,z,qw,qx,qy,qz,swivel\n" + GoalLine(goal, nullptr, nullptr);
  const RunResult plain = RunIkOn({}, input);
  const RunResult closest = RunIkOn({"--closest"}, input);
  ASSERT_EQ(plain.exit_code, kExitOk);
  ASSERT_EQ(closest.exit_code, kExitOk);
  const OutRow p = ParseOutRow(Lines(plain.out).at(1));
  const OutRow c = ParseOutRow(Lines(closest.out).at(1));
  EXPECT_EQ(p.status, "unreachable_far");
  EXPECT_EQ(c.status, "unreachable_far");
  EXPECT_EQ(p.config, LimbConfig::Zero());
  IkConfig config;
  std::string error;
  ASSERT_TRUE(ParseIkArgs({}, &config, &error));
  const LimbPose pose = ForwardKinematics(config.limb, c.config);
  const double reach = config.limb.upper + config.limb.lower;
  EXPECT_NEAR(pose.end.norm(), reach, 1e-9) << Lines(closest.out).at(1);
  EXPECT_LT((pose.end.normalized() - goal.normalized()).norm(), 1e-9) << Lines(closest.out).at(1);
}

TEST(IkCommand, WithoutLimitsTheSearchAnswersAtTheInitialSwivel) {
  // Straight ahead and folded tight: mid flexion beyond a human elbow's limit.
  const std::string input = "x,y,z,qw,qx,qy,qz,swivel\n0.05,0,0.02,,,,,\n";
  IkConfig config;
  std::string error;
  ASSERT_TRUE(ParseIkArgs({}, &config, &error));
  const RunResult limited = RunIkOn({}, input);
  const RunResult free = RunIkOn({"--no-limits"}, input);
  const OutRow l = ParseOutRow(Lines(limited.out).at(1));
  const OutRow f = ParseOutRow(Lines(free.out).at(1));
  EXPECT_EQ(l.status, "joint_limit") << Lines(limited.out).at(1);
  EXPECT_EQ(f.status, "reached") << Lines(free.out).at(1);
  EXPECT_EQ(f.swivel, config.search.initial);
  EXPECT_EQ(f.tests, 1);
}

}  // namespace
}  // namespace reach::cli
