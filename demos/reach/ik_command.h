// `reach ik`: solves limb IK goals read as CSV on stdin, one solution per
// goal on stdout (formats in ik_csv.h).
//
// Angles are radians everywhere: the swivel column in and out, and the angle
// options. An angle option may also be written in degrees with a "deg"
// suffix: --initial 30deg.
//
// Exit codes: 0 when every row was answered (an unreachable goal and a
// malformed row are answers: a status row, the latter with a diagnostic on
// stderr naming its line); 2 for a bad option or a malformed or missing
// header (nothing is written to stdout); 1 when stdout cannot be written.
#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

#include "ik_csv.h"
#include "reach/ik/limb.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"

namespace reach::cli {

// Default segment lengths when --upper/--lower are not given, m.
inline constexpr double kDefaultArmUpper = 0.30;
inline constexpr double kDefaultArmLower = 0.26;
inline constexpr double kDefaultLegUpper = 0.44;
inline constexpr double kDefaultLegLower = 0.42;

// Everything the command line decides.
struct IkConfig {
  Limb limb;            // --limb, --upper, --lower (default limits of the kind)
  SwivelSearch search;  // DefaultSearch(kind) with --initial ... --no-intervals
  bool check_limits = true;  // false: --no-limits
  bool closest = false;      // --closest: closest pose for unreachable goals
  bool help = false;         // --help: print IkUsage() and exit 0
};

// Parses the arguments after "ik". On failure returns false and sets *error
// to a message naming the option and what was wrong.
bool ParseIkArgs(std::span<const std::string_view> args, IkConfig* config, std::string* error);

// Solves one parsed row. With a swivel: Solve at it. Without: the swivel
// search; with check_limits off every swivel is valid (there is no
// predicate), so the search's answer is the solve at search.initial. In
// closest mode an unreachable goal also gets the closest pose (at the row's
// swivel, or at search.initial).
LimbSolution SolveIkRow(const IkConfig& config, const IkRow& row);

// The text of `reach ik --help`, with each limb's defaults.
std::string IkUsage();

// The command: see the file comment.
int RunIk(std::span<const std::string_view> args, std::istream& in, std::ostream& out,
          std::ostream& err);

}  // namespace reach::cli
