#include "ik_command.h"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <istream>
#include <optional>
#include <ostream>
#include <system_error>

#include "command.h"
#include "reach/ik/assert.h"
#include "reach/ik/math.h"

namespace reach::cli {
namespace {

constexpr std::string_view kUsage = R"(usage: reach ik [options] < goals.csv > solutions.csv

Solves 7-DOF limb IK (Kallmann's analytical swing-and-twist solver) for each
goal row of a CSV read on stdin, writing one solution row per goal on stdout.

Input header, then one goal per row:
  x,y,z,qw,qx,qy,qz,swivel
  x,y,z     goal position in the limb's canonical base frame, metres
            (right arm: z = body right, y = up, x = forward; see --limb)
  qw..qz    orientation of the end joint (wrist, ankle) frame in that frame;
            leave all four empty for a position-only goal. Normalized when
            within 1e-3 of unit, otherwise the row is invalid.
  swivel    radians; empty runs the swivel search, a number solves at it
Spaces around fields and CRLF line ends are accepted; blank lines are
skipped and give no output row.

Output header, then one row per goal:
  status,v0,v1,v2,v3,v4,v5,v6,swivel,tests
  status    reached, unreachable_far, unreachable_near, degenerate,
            joint_limit, collision or invalid_input
  v0..v6    joint values, radians: base swing (v0,v1), base twist v2, mid
            flexion v3, mid twist v4, end swing (v5,v6); zero unless the pose
            was reached, hit a joint limit, or is a closest pose (--closest)
  swivel    radians, the swivel angle used
  tests     validity tests spent (1 for a fixed swivel)
Numbers are printed with full (round-trip) precision.

A malformed row gets an invalid_input row and a diagnostic on stderr naming
its line; the rows after it are still solved.

Options:
  --limb KIND       right-arm (default), left-arm, right-leg, left-leg
  --upper L         upper segment length, metres (default below)
  --lower L         lower segment length, metres (default below)
  --no-limits       ignore joint limits
  --closest         for unreachable goals, also give the closest pose (the
                    limb pointing at the goal); the status stays unreachable_*
Swivel search (rows with an empty swivel), defaults below:
  --initial A       preferred swivel angle
  --min A           lower end of the search range
  --max A           upper end of the search range
  --step A          first increment, > 0
  --growth A        added to the increment after each pair of tries, >= 0
  --max-tests N     bound on the validity tests per goal, >= 1
  --no-intervals    step through the range without skipping the swivel
                    intervals where the limits cannot hold (same answers)
Angles A are radians, or degrees with a 'deg' suffix: --initial 30deg.
Options take their value as the next argument or after '=' (--limb=left-arm).
  -h, --help        show this help

Defaults:
{defaults}

Exit status: 0 when every row was answered (unreachable goals and malformed
rows included); 2 for a bad option or a malformed header; 1 when the output
cannot be written.
)";

// Field values as given on the command line; applied once --limb is known.
struct RawArgs {
  LimbKind kind = LimbKind::kRightArm;
  std::optional<double> upper, lower;
  std::optional<double> initial, min, max, step, growth;
  std::optional<int> max_tests;
  bool no_intervals = false;
};

bool ParseLimbKind(std::string_view text, LimbKind* kind) {
  for (LimbKind k : {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                     LimbKind::kLeftLeg}) {
    if (text == ToString(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

bool ParseInt(std::string_view text, int* value) {
  const char* const end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, *value);
  return r.ec == std::errc() && r.ptr == end && !text.empty();
}

bool IsLeg(LimbKind kind) { return kind == LimbKind::kRightLeg || kind == LimbKind::kLeftLeg; }

std::string Degrees(double radians) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6gdeg", ToDeg(radians));
  return text;
}

// The defaults of one limb, as the options that would set them.
std::string DefaultsLine(LimbKind kind) {
  IkConfig config;
  std::string error;
  const std::string_view limb = ToString(kind);
  const std::string_view args[] = {"--limb", limb};
  const bool ok = ParseIkArgs(args, &config, &error);
  REACH_ASSERT(ok, "the defaults must parse");
  const SwivelSearch& s = config.search;
  char head[96];
  std::snprintf(head, sizeof head, "  %-10s --upper %g --lower %g", std::string(limb).c_str(),
                config.limb.upper, config.limb.lower);
  return head + std::string(" --initial ") + Degrees(s.initial) + " --min " + Degrees(s.min) +
         " --max " + Degrees(s.max) + "\n             --step " + Degrees(s.step) +
         " --growth " + Degrees(s.growth) + " --max-tests " + std::to_string(s.max_tests) +
         (s.use_limit_intervals ? "" : " --no-intervals") + "\n";
}

}  // namespace

std::string IkUsage() {
  std::string defaults;
  for (LimbKind kind : {LimbKind::kRightArm, LimbKind::kLeftArm, LimbKind::kRightLeg,
                        LimbKind::kLeftLeg}) {
    defaults += DefaultsLine(kind);
  }
  std::string usage(kUsage);
  constexpr std::string_view kSlot = "{defaults}\n";
  usage.replace(usage.find(kSlot), kSlot.size(), defaults);
  return usage;
}

// Reads the value of one of the options that take one into `raw`.
bool ReadIkValue(std::string_view name, const std::string& option, std::string_view value,
                 RawArgs* raw, std::string* error) {
  std::string why;
  if (name == "--limb") {
    if (!ParseLimbKind(value, &raw->kind)) {
      *error = "option --limb: '" + std::string(value) +
               "' is not one of right-arm, left-arm, right-leg, left-leg";
      return false;
    }
  } else if (name == "--upper" || name == "--lower") {
    double length = 0;
    if (!ParseNumber(value, &length, &why)) {
      *error = "option " + option + ": " + why;
      return false;
    }
    if (!(length > 0)) {
      *error = "option " + option + ": length must be > 0, got " + FormatNumber(length);
      return false;
    }
    (name == "--upper" ? raw->upper : raw->lower) = length;
  } else if (name == "--max-tests") {
    int n = 0;
    if (!ParseInt(value, &n) || n < 1) {
      *error = "option --max-tests: '" + std::string(value) + "' is not an integer >= 1";
      return false;
    }
    raw->max_tests = n;
  } else {
    double angle = 0;
    if (!ParseAngle(value, &angle, &why)) {
      *error = "option " + option + ": " + why;
      return false;
    }
    if (name == "--initial") raw->initial = angle;
    if (name == "--min") raw->min = angle;
    if (name == "--max") raw->max = angle;
    if (name == "--step") raw->step = angle;
    if (name == "--growth") raw->growth = angle;
  }
  return true;
}

// The limb and the search `raw` asks for, checked as SolveWithSearch takes them.
bool MakeIkConfig(const RawArgs& raw, IkConfig* config, std::string* error) {
  const bool leg = IsLeg(raw.kind);
  config->limb = MakeLimb(raw.kind, raw.upper.value_or(leg ? kDefaultLegUpper : kDefaultArmUpper),
                          raw.lower.value_or(leg ? kDefaultLegLower : kDefaultArmLower));
  SwivelSearch& s = config->search;
  s = DefaultSearch(raw.kind);
  s.initial = raw.initial.value_or(s.initial);
  s.min = raw.min.value_or(s.min);
  s.max = raw.max.value_or(s.max);
  s.step = raw.step.value_or(s.step);
  s.growth = raw.growth.value_or(s.growth);
  s.max_tests = raw.max_tests.value_or(s.max_tests);
  s.use_limit_intervals = s.use_limit_intervals && !raw.no_intervals;

  if (!(s.min <= s.max)) {
    *error = "search range is empty: --min " + FormatNumber(s.min) + " > --max " +
             FormatNumber(s.max) + " (rad)";
    return false;
  }
  if (!(s.min <= s.initial && s.initial <= s.max)) {
    *error = "--initial " + FormatNumber(s.initial) + " is outside the search range [" +
             FormatNumber(s.min) + ", " + FormatNumber(s.max) + "] (rad)";
    return false;
  }
  if (!(s.step > 0)) {
    *error = "option --step: must be > 0, got " + FormatNumber(s.step);
    return false;
  }
  if (!(s.growth >= 0)) {
    *error = "option --growth: must be >= 0, got " + FormatNumber(s.growth);
    return false;
  }
  return true;
}

bool ParseIkArgs(std::span<const std::string_view> args, IkConfig* config, std::string* error) {
  RawArgs raw;
  *config = IkConfig{};
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view name = args[i];
    std::optional<std::string_view> inline_value;
    if (const size_t eq = name.find('='); name.starts_with("--") && eq != std::string_view::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const std::string option(name);

    // Flags.
    auto flag = [&](bool* target) {
      if (inline_value) {
        *error = "option " + option + " takes no value";
        return false;
      }
      *target = true;
      return true;
    };
    if (name == "-h" || name == "--help") {
      if (!flag(&config->help)) return false;
      continue;
    }
    if (name == "--no-limits") {
      bool no_limits = false;
      if (!flag(&no_limits)) return false;
      config->check_limits = false;
      continue;
    }
    if (name == "--closest") {
      if (!flag(&config->closest)) return false;
      continue;
    }
    if (name == "--no-intervals") {
      if (!flag(&raw.no_intervals)) return false;
      continue;
    }

    // Options with a value.
    const bool known = name == "--limb" || name == "--upper" || name == "--lower" ||
                       name == "--initial" || name == "--min" || name == "--max" ||
                       name == "--step" || name == "--growth" || name == "--max-tests";
    if (!known) {
      *error = name.starts_with("-") ? "unknown option " + option
                                     : "unexpected argument '" + option + "'";
      return false;
    }
    std::string_view value;
    if (inline_value) {
      value = *inline_value;
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      *error = "option " + option + " needs a value";
      return false;
    }

    if (!ReadIkValue(name, option, value, &raw, error)) return false;
  }
  return MakeIkConfig(raw, config, error);
}

LimbSolution SolveIkRow(const IkConfig& config, const IkRow& row) {
  SolveOptions options;
  options.check_limits = config.check_limits;
  options.closest_if_unreachable = config.closest;
  if (row.swivel) return Solve(config.limb, row.goal, *row.swivel, options);
  // Without limits and without a predicate every swivel is valid, so the
  // search stops at its first try: the solve at search.initial. Like the
  // search, a goal without a pose to test (unreachable, ...) spent no test.
  if (!config.check_limits) {
    LimbSolution solved = Solve(config.limb, row.goal, config.search.initial, options);
    solved.tests = solved.ok() ? 1 : 0;
    return solved;
  }

  LimbSolution searched = SolveWithSearch(config.limb, row.goal, config.search);
  const bool unreachable = searched.status == LimbStatus::kUnreachableFar ||
                           searched.status == LimbStatus::kUnreachableNear;
  if (config.closest && unreachable) {
    // The search gives no pose for an unreachable goal; the closest pose
    // depends on the swivel only, so take the preferred one.
    const int tests = searched.tests;
    searched = Solve(config.limb, row.goal, config.search.initial, options);
    searched.tests = tests;
  }
  return searched;
}

int RunIk(std::span<const std::string_view> args, std::istream& in, std::ostream& out,
          std::ostream& err) {
  IkConfig config;
  std::string error;
  if (!ParseIkArgs(args, &config, &error)) {
    err << "reach ik: " << error << "\n(see reach ik --help)\n";
    return kExitUsage;
  }
  if (config.help) {
    out << IkUsage();
    return out.flush() ? kExitOk : kExitFailure;
  }

  std::string line;
  long line_number = 0;
  bool have_header = false;
  while (!have_header && std::getline(in, line)) {
    ++line_number;
    if (IsBlankLine(line)) continue;
    if (!ParseIkHeader(line, &error)) {
      err << "reach ik: line " << line_number << ": " << error << '\n';
      return kExitUsage;
    }
    have_header = true;
  }
  if (!have_header) {
    err << "reach ik: no input: expected the header " << kIkInputHeader << '\n';
    return kExitUsage;
  }

  out << kIkOutputHeader << '\n';
  IkRow row;
  while (std::getline(in, line)) {
    ++line_number;
    if (IsBlankLine(line)) continue;
    if (!ParseIkRow(line, &row, &error)) {
      err << "reach ik: line " << line_number << ": " << error << '\n';
      out << FormatInvalidRow() << '\n';
      continue;
    }
    out << FormatIkRow(SolveIkRow(config, row)) << '\n';
  }
  if (in.bad()) {
    err << "reach ik: error reading the input at line " << line_number + 1 << '\n';
    return kExitFailure;
  }
  if (!out.flush()) {
    err << "reach ik: cannot write the output\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace reach::cli
