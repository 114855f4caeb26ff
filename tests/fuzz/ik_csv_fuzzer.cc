// libFuzzer target: `reach ik` (demos/reach/ik_command.cc, ik_csv.cc) on
// arbitrary text. The input's first line is the command line (arguments
// split on spaces), the rest is what the command reads on stdin. Checks:
//   - RunIk returns 0 (every row answered) or 2 (bad option or header, and
//     then nothing on stdout); never 1 (the streams are strings);
//   - with 0, stdout is the output header and exactly one row per non-blank
//     input line after the header, each a known status, eight finite
//     numbers and a test count in [0, max_tests];
//   - every line ParseIkRow accepts has a finite position, a finite swivel
//     and a unit quaternion; FormatNumber round-trips every double exactly.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "command.h"
#include "fuzz_input.h"
#include "ik_command.h"
#include "ik_csv.h"
#include "reach/ik/math.h"
#include "reach/ik/solve.h"

namespace reach::fuzz {
namespace {

std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

bool KnownStatus(std::string_view s) {
  for (int i = 0; i <= static_cast<int>(LimbStatus::kInvalidInput); ++i) {
    if (s == ToString(static_cast<LimbStatus>(i))) return true;
  }
  return false;
}

bool ParseDouble(std::string_view s, double* v) {
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), *v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

void CheckOutputRow(std::string_view row, int max_tests) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = row.find(',', start);
    fields.push_back(row.substr(start, comma == std::string_view::npos ? row.npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  FUZZ_CHECK(fields.size() == 10, "output row has %zu fields: %.*s", fields.size(),
             static_cast<int>(row.size()), row.data());
  FUZZ_CHECK(KnownStatus(fields[0]), "unknown status '%.*s'", static_cast<int>(fields[0].size()),
             fields[0].data());
  for (size_t i = 1; i < 9; ++i) {
    double v = 0;
    FUZZ_CHECK(ParseDouble(fields[i], &v) && std::isfinite(v), "field %zu '%.*s' not finite", i,
               static_cast<int>(fields[i].size()), fields[i].data());
  }
  int tests = -1;
  const std::from_chars_result r =
      std::from_chars(fields[9].data(), fields[9].data() + fields[9].size(), tests);
  FUZZ_CHECK(r.ec == std::errc() && tests >= 0 && tests <= max_tests,
             "tests '%.*s' (max %d)", static_cast<int>(fields[9].size()), fields[9].data(),
             max_tests);
}

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach;
  using namespace reach::cli;
  using namespace reach::fuzz;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const size_t nl = text.find('\n');
  const std::string_view command = text.substr(0, nl);
  const std::string_view body = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);

  std::vector<std::string_view> args;
  for (size_t start = 0; start < command.size();) {
    const size_t space = command.find(' ', start);
    const size_t end = space == std::string_view::npos ? command.size() : space;
    if (end > start) args.push_back(command.substr(start, end - start));
    start = end + 1;
  }
  // --help prints the usage only; a search bound above ~1000 makes an input
  // slow without testing anything new (the search costs max_tests solves).
  IkConfig config;
  std::string error;
  const bool args_ok = ParseIkArgs(args, &config, &error);
  if (args_ok && (config.help || config.search.max_tests > 1000)) return 0;

  std::istringstream in{std::string(body)};
  std::ostringstream out, err;
  const int code = RunIk(args, in, out, err);
  const std::string output = out.str();
  FUZZ_CHECK(code == kExitOk || code == kExitUsage, "exit code %d", code);
  if (!args_ok) FUZZ_CHECK(code == kExitUsage, "bad options ('%s') gave %d", error.c_str(), code);
  if (code == kExitUsage) {
    FUZZ_CHECK(output.empty(), "exit 2 with output");
    FUZZ_CHECK(!err.str().empty(), "exit 2 without a diagnostic");
    return 0;
  }

  // One output row per non-blank input line after the header.
  const std::vector<std::string_view> lines = SplitLines(body);
  size_t i = 0;
  while (i < lines.size() && IsBlankLine(lines[i])) ++i;
  FUZZ_CHECK(i < lines.size(), "exit 0 without a header");
  std::string why;
  FUZZ_CHECK(ParseIkHeader(lines[i], &why), "exit 0 with a bad header: %s", why.c_str());
  size_t rows = 0;
  for (++i; i < lines.size(); ++i) {
    if (IsBlankLine(lines[i])) continue;
    ++rows;
    IkRow row;
    if (ParseIkRow(lines[i], &row, &why)) {
      FUZZ_CHECK(IsFinite(row.goal.position), "parsed a non-finite position");
      FUZZ_CHECK(!row.swivel || std::isfinite(*row.swivel), "parsed a non-finite swivel");
      if (row.goal.has_orientation) {
        FUZZ_CHECK(std::abs(row.goal.orientation.norm() - 1) <= 1e-15,
                   "parsed quaternion norm %.17g", row.goal.orientation.norm());
      }
      const double x = row.goal.position.x();
      double back = 0;
      const std::string printed = FormatNumber(x);
      FUZZ_CHECK(ParseDouble(printed, &back) && back == x, "'%s' does not read back as %.17g",
                 printed.c_str(), x);
    }
  }
  const std::vector<std::string_view> out_lines = SplitLines(output);
  FUZZ_CHECK(!out_lines.empty() && out_lines[0] == kIkOutputHeader, "no output header");
  FUZZ_CHECK(out_lines.size() == rows + 1, "%zu output rows for %zu input rows",
             out_lines.size() - 1, rows);
  for (size_t k = 1; k < out_lines.size(); ++k) CheckOutputRow(out_lines[k], config.search.max_tests);
  return 0;
}
