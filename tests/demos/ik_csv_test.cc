#include "ik_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "reach/ik/math.h"

namespace reach::cli {
namespace {

TEST(IkCsvNumber, ParsesDecimalAndExponentForms) {
  std::string error;
  double v = 0;
  EXPECT_TRUE(ParseNumber("0.25", &v, &error));
  EXPECT_EQ(v, 0.25);
  EXPECT_TRUE(ParseNumber("  -1.5e-3\t", &v, &error));
  EXPECT_EQ(v, -1.5e-3);
  EXPECT_TRUE(ParseNumber("+2", &v, &error));
  EXPECT_EQ(v, 2.0);
  EXPECT_TRUE(ParseNumber("7", &v, &error));
  EXPECT_EQ(v, 7.0);
  EXPECT_TRUE(ParseNumber(".5", &v, &error));
  EXPECT_EQ(v, 0.5);
}

TEST(IkCsvNumber, RejectsTextThatIsNotAFiniteNumber) {
  for (const char* bad : {"", "  ", "abc", "1.5x", "1,5", "--1", "+-1", "++1", "+", "0x10",
                          "1e400", "1 2"}) {
    std::string error;
    double v = 42;
    EXPECT_FALSE(ParseNumber(bad, &v, &error)) << "'" << bad << "'";
    EXPECT_FALSE(error.empty()) << "'" << bad << "'";
    EXPECT_EQ(v, 42) << "'" << bad << "' must leave the value alone";
  }
  for (const char* not_finite : {"nan", "NaN", "-nan", "inf", "-inf", "infinity"}) {
    std::string error;
    double v = 0;
    EXPECT_FALSE(ParseNumber(not_finite, &v, &error)) << not_finite;
    EXPECT_NE(error.find("not finite"), std::string::npos) << error;
  }
}

TEST(IkCsvNumber, FormatReadsBackBitIdentical) {
  const uint64_t seed = 20260101;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<uint64_t> bits;
  for (int i = 0; i < 20000; ++i) {
    double x = 0;
    do {
      const uint64_t b = bits(rng);
      std::memcpy(&x, &b, sizeof x);
    } while (!std::isfinite(x));
    const std::string text = FormatNumber(x);
    double back = 0;
    std::string error;
    ASSERT_TRUE(ParseNumber(text, &back, &error)) << "seed " << seed << " case " << i << ": "
                                                  << text << ": " << error;
    EXPECT_EQ(std::memcmp(&x, &back, sizeof x), 0)
        << "seed " << seed << " case " << i << ": " << text;
  }
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(-2), "-2");
}

TEST(IkCsvAngle, TakesRadiansOrADegreeSuffix) {
  std::string error;
  double a = 0;
  EXPECT_TRUE(ParseAngle("0.5", &a, &error));
  EXPECT_EQ(a, 0.5);
  EXPECT_TRUE(ParseAngle("30deg", &a, &error));
  EXPECT_DOUBLE_EQ(a, Deg(30));
  EXPECT_TRUE(ParseAngle("-15 deg", &a, &error));
  EXPECT_DOUBLE_EQ(a, Deg(-15));
  EXPECT_FALSE(ParseAngle("deg", &a, &error));
  EXPECT_FALSE(ParseAngle("30 degrees", &a, &error));
  EXPECT_FALSE(ParseAngle("nandeg", &a, &error));
}

TEST(IkCsvHeader, AcceptsTheExactColumnsWithSpacesCrlfAndBom) {
  std::string error;
  EXPECT_TRUE(ParseIkHeader("x,y,z,qw,qx,qy,qz,swivel", &error)) << error;
  EXPECT_TRUE(ParseIkHeader(" x , y,z ,qw,qx,qy,qz,\tswivel \r", &error)) << error;
  EXPECT_TRUE(ParseIkHeader("\xEF\xBB\xBFx,y,z,qw,qx,qy,qz,swivel", &error)) << error;
}

TEST(IkCsvHeader, NamesTheWrongField) {
  std::string error;
  EXPECT_FALSE(ParseIkHeader("x,y,z,qx,qw,qy,qz,swivel", &error));
  EXPECT_NE(error.find("field 4 is 'qx', expected 'qw'"), std::string::npos) << error;
  EXPECT_FALSE(ParseIkHeader("x,y,z,qw,qx,qy,qz", &error));
  EXPECT_NE(error.find("7 fields"), std::string::npos) << error;
  EXPECT_FALSE(ParseIkHeader("X,y,z,qw,qx,qy,qz,swivel", &error));  // case matters
  EXPECT_FALSE(ParseIkHeader("x,y,z,qw,qx,qy,qz,swivel,", &error));
  EXPECT_FALSE(ParseIkHeader("", &error));
}

TEST(IkCsvRow, ParsesAPoseGoalWithASwivel) {
  IkRow row;
  std::string error;
  ASSERT_TRUE(ParseIkRow("0.1, -0.2 ,0.3,1,0,0,0,0.5\r", &row, &error)) << error;
  EXPECT_EQ(row.goal.position, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_TRUE(row.goal.has_orientation);
  EXPECT_EQ(row.goal.orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_FALSE(row.goal.for_effector);
  ASSERT_TRUE(row.swivel.has_value());
  EXPECT_EQ(*row.swivel, 0.5);
}

TEST(IkCsvRow, EmptyQuaternionIsPositionOnlyAndEmptySwivelSearches) {
  IkRow row;
  row.swivel = 1.0;
  std::string error;
  ASSERT_TRUE(ParseIkRow("0.1,0.2,0.3,,,,,", &row, &error)) << error;
  EXPECT_FALSE(row.goal.has_orientation);
  EXPECT_FALSE(row.swivel.has_value());
  ASSERT_TRUE(ParseIkRow("0.1,0.2,0.3, , ,\t, , ", &row, &error)) << error;
  EXPECT_FALSE(row.goal.has_orientation);
}

TEST(IkCsvRow, NormalizesANearlyUnitQuaternion) {
  IkRow row;
  std::string error;
  ASSERT_TRUE(ParseIkRow("0,0,0.4,0.7071,0,0.7071,0,", &row, &error)) << error;
  EXPECT_TRUE(IsUnit(row.goal.orientation));
  EXPECT_NEAR(row.goal.orientation.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(row.goal.orientation.y(), std::sqrt(0.5), 1e-15);
  // Within kQuaternionNormTolerance of unit on either side.
  ASSERT_TRUE(ParseIkRow("0,0,0.4,0.9995,0,0,0,", &row, &error)) << error;
  EXPECT_EQ(row.goal.orientation.w(), 1.0);
  ASSERT_TRUE(ParseIkRow("0,0,0.4,-1.0009,0,0,0,", &row, &error)) << error;
  EXPECT_EQ(row.goal.orientation.w(), -1.0);
}

// One test per reason a row is malformed; the message names it.
TEST(IkCsvRow, RejectsEachMalformedRowWithItsReason) {
  struct Case {
    const char* line;
    const char* reason;
  };
  const Case cases[] = {
      {"0.1,0.2,0.3,1,0,0,0", "7 fields, expected 8"},
      {"0.1,0.2,0.3,1,0,0,0,0,9", "9 fields, expected 8"},
      {"", "1 fields, expected 8"},
      {"abc,0.2,0.3,1,0,0,0,0", "column x: 'abc' is not a number"},
      {"0.1,0.2,0.3,1,0,0,0,0.5rad", "column swivel: '0.5rad' is not a number"},
      {"0.1,nan,0.3,1,0,0,0,0", "column y: 'nan' is not finite"},
      {"0.1,0.2,0.3,1,0,0,0,-inf", "column swivel: '-inf' is not finite"},
      {"0.1,0.2,,1,0,0,0,0", "column z is empty"},
      {"0.1,0.2,0.3,1,,0,0,0", "partial quaternion"},
      {"0.1,0.2,0.3,,,,1,", "partial quaternion"},
      {"0.1,0.2,0.3,2,0,0,0,", "quaternion norm 2 is not 1"},
      {"0.1,0.2,0.3,0,0,0,0,", "quaternion norm 0 is not 1"},
      {"0.1,0.2,0.3,0.998,0,0,0,", "quaternion norm 0.998 is not 1"},
  };
  for (const Case& c : cases) {
    IkRow row;
    std::string error;
    EXPECT_FALSE(ParseIkRow(c.line, &row, &error)) << c.line;
    EXPECT_NE(error.find(c.reason), std::string::npos)
        << "line '" << c.line << "' gave '" << error << "', expected '" << c.reason << "'";
  }
}

TEST(IkCsvRow, BlankLinesAreRecognized) {
  EXPECT_TRUE(IsBlankLine(""));
  EXPECT_TRUE(IsBlankLine("  \t "));
  EXPECT_TRUE(IsBlankLine("\r"));
  EXPECT_FALSE(IsBlankLine(","));
  EXPECT_FALSE(IsBlankLine(" x"));
}

TEST(IkCsvOutput, RowHasStatusSevenJointsSwivelAndTests) {
  LimbSolution s;
  s.status = LimbStatus::kJointLimit;
  s.config << 0.1, -0.2, 0.3, 1.5, 0, 1e-20, -0.0;
  s.swivel = 0.5235987755982988;
  s.tests = 17;
  EXPECT_EQ(FormatIkRow(s), "joint_limit,0.1,-0.2,0.3,1.5,0,1e-20,-0,0.5235987755982988,17");
  EXPECT_EQ(FormatInvalidRow(), "invalid_input,0,0,0,0,0,0,0,0,0");
}

}  // namespace
}  // namespace reach::cli
