// The CSV formats of `reach ik`, as functions that can be tested without the
// program (tests/demos/ik_csv_test.cc).
//
// Input, one goal per row, after the header line
//   x,y,z,qw,qx,qy,qz,swivel
// x, y, z: goal position in the limb's canonical base frame (limb.h), m.
// qw..qz:  orientation of the end joint frame in that frame. All four empty
//          means a position-only goal. A quaternion whose norm is within
//          kQuaternionNormTolerance of 1 is normalized (values printed with a
//          few digits); farther from unit is invalid input.
// swivel:  rad, the limb's own convention (solve.h). Empty runs the swivel
//          search; a number solves at exactly that angle.
// Fields may be surrounded by spaces or tabs; a trailing \r (CRLF files) and a
// UTF-8 byte order mark before the header are ignored. Numbers are decimal
// (std::from_chars general format, an optional leading '+'); nan and inf are
// rejected. A blank line (empty or only spaces) is skipped and gives no row.
//
// Output, one row per goal row, after the header line
//   status,v0,v1,v2,v3,v4,v5,v6,swivel,tests
// status: ToString(LimbStatus); v0..v6 and swivel in rad; tests: validity
// tests spent. Numbers are the shortest text that reads back to the same
// double (std::to_chars).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "reach/ik/solve.h"

namespace reach::cli {

inline constexpr std::string_view kIkInputHeader = "x,y,z,qw,qx,qy,qz,swivel";
inline constexpr std::string_view kIkOutputHeader = "status,v0,v1,v2,v3,v4,v5,v6,swivel,tests";
inline constexpr int kIkInputFields = 8;
// Accepted | |q| - 1 | before normalizing. Four printed decimals give ~1e-4.
inline constexpr double kQuaternionNormTolerance = 1e-3;

// One parsed goal row.
struct IkRow {
  LimbGoal goal;
  std::optional<double> swivel;  // rad; empty: search
};

// Strips spaces and tabs at both ends.
std::string_view Trim(std::string_view text);

// Strips one trailing '\r' (a CRLF line read with std::getline).
std::string_view StripCarriageReturn(std::string_view line);

// True for an empty line or one of spaces and tabs only (after a trailing \r).
bool IsBlankLine(std::string_view line);

// Parses a finite decimal number, the whole of `text` after trimming.
// On failure returns false and sets *error to what was wrong.
bool ParseNumber(std::string_view text, double* value, std::string* error);

// An angle for a command-line option: a number in rad, or a number followed
// by "deg" ("30deg", "-15 deg"), converted to rad.
bool ParseAngle(std::string_view text, double* radians, std::string* error);

// Checks the input header (kIkInputHeader, field by field after trimming).
bool ParseIkHeader(std::string_view line, std::string* error);

// Parses one goal row. On failure returns false, leaves *row unspecified and
// sets *error to what was wrong (naming the column).
bool ParseIkRow(std::string_view line, IkRow* row, std::string* error);

// One output row (without the newline).
std::string FormatIkRow(const LimbSolution& solution);

// The row written for a malformed input row: status invalid_input, zeros.
std::string FormatInvalidRow();

// Shortest round-trip text of a double.
std::string FormatNumber(double value);

}  // namespace reach::cli
