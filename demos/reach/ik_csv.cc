#include "ik_csv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

#include "reach/ik/math.h"

namespace reach::cli {
namespace {

constexpr std::array<std::string_view, kIkInputFields> kInputColumns = {
    "x", "y", "z", "qw", "qx", "qy", "qz", "swivel"};

// Splits on ',' into exactly `out.size()` fields; returns the number of
// fields found (which may be larger than out.size(): the extra ones are not
// stored).
template <size_t N>
int SplitFields(std::string_view line, std::array<std::string_view, N>* out) {
  int count = 0;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const std::string_view field =
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                           : comma - start);
    if (count < static_cast<int>(N)) (*out)[static_cast<size_t>(count)] = Trim(field);
    ++count;
    if (comma == std::string_view::npos) return count;
    start = comma + 1;
  }
}

std::string Quoted(std::string_view text) {
  std::string s = "'";
  s.append(text);
  s += "'";
  return s;
}

}  // namespace

std::string_view Trim(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const size_t last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::string_view StripCarriageReturn(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

bool IsBlankLine(std::string_view line) { return Trim(StripCarriageReturn(line)).empty(); }

bool ParseNumber(std::string_view text, double* value, std::string* error) {
  text = Trim(text);
  if (text.empty()) {
    *error = "empty number";
    return false;
  }
  // from_chars takes no '+'; a sign after it ("+-1") is still an error.
  const bool plus = text.front() == '+';
  std::string_view digits = plus ? text.substr(1) : text;
  double parsed = 0;
  const char* const end = digits.data() + digits.size();
  const std::from_chars_result r = std::from_chars(digits.data(), end, parsed);
  if (r.ec == std::errc::result_out_of_range) {
    *error = Quoted(text) + " is out of the range of a double";
    return false;
  }
  if (r.ec != std::errc() || r.ptr != end || (plus && digits.front() == '-')) {
    *error = Quoted(text) + " is not a number";
    return false;
  }
  if (!std::isfinite(parsed)) {
    *error = Quoted(text) + " is not finite";
    return false;
  }
  *value = parsed;
  return true;
}

bool ParseAngle(std::string_view text, double* radians, std::string* error) {
  text = Trim(text);
  constexpr std::string_view kDeg = "deg";
  const bool degrees = text.size() >= kDeg.size() && text.substr(text.size() - kDeg.size()) == kDeg;
  if (degrees) text.remove_suffix(kDeg.size());
  double value = 0;
  if (!ParseNumber(text, &value, error)) return false;
  *radians = degrees ? Deg(value) : value;
  return true;
}

bool ParseIkHeader(std::string_view line, std::string* error) {
  line = StripCarriageReturn(line);
  // A UTF-8 byte order mark, as some spreadsheet programs write.
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (line.substr(0, kBom.size()) == kBom) line.remove_prefix(kBom.size());
  std::array<std::string_view, kIkInputFields> fields;
  const int count = SplitFields(line, &fields);
  if (count != kIkInputFields) {
    *error = "header has " + std::to_string(count) + " fields, expected " +
             std::to_string(kIkInputFields) + ": " + std::string(kIkInputHeader);
    return false;
  }
  for (size_t i = 0; i < fields.size(); ++i) {
    if (fields[i] != kInputColumns[i]) {
      *error = "header field " + std::to_string(i + 1) + " is " + Quoted(fields[i]) +
               ", expected " + Quoted(kInputColumns[i]) + " (header " +
               std::string(kIkInputHeader) + ")";
      return false;
    }
  }
  return true;
}

bool ParseIkRow(std::string_view line, IkRow* row, std::string* error) {
  std::array<std::string_view, kIkInputFields> fields;
  const int count = SplitFields(StripCarriageReturn(line), &fields);
  if (count != kIkInputFields) {
    *error = std::to_string(count) + " fields, expected " + std::to_string(kIkInputFields);
    return false;
  }
  std::array<double, kIkInputFields> values{};
  std::array<bool, kIkInputFields> given{};
  for (size_t i = 0; i < fields.size(); ++i) {
    given[i] = !fields[i].empty();
    if (!given[i]) continue;
    std::string why;
    if (!ParseNumber(fields[i], &values[i], &why)) {
      *error = "column " + std::string(kInputColumns[i]) + ": " + why;
      return false;
    }
  }
  for (size_t i = 0; i < 3; ++i) {
    if (!given[i]) {
      *error = "column " + std::string(kInputColumns[i]) + " is empty";
      return false;
    }
  }
  const int quaternion_given = given[3] + given[4] + given[5] + given[6];
  if (quaternion_given != 0 && quaternion_given != 4) {
    *error = "partial quaternion: give all of qw,qx,qy,qz or none";
    return false;
  }

  row->goal = LimbGoal{};
  row->goal.position = Eigen::Vector3d(values[0], values[1], values[2]);
  row->goal.has_orientation = quaternion_given == 4;
  if (row->goal.has_orientation) {
    Eigen::Quaterniond q(values[3], values[4], values[5], values[6]);
    const double norm = q.norm();
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      *error = "quaternion norm " + FormatNumber(norm) + " is not 1 (tolerance " +
               FormatNumber(kQuaternionNormTolerance) + ")";
      return false;
    }
    q.coeffs() /= norm;
    row->goal.orientation = q;
  }
  row->swivel.reset();
  if (given[7]) row->swivel = values[7];
  return true;
}

std::string FormatNumber(double value) {
  std::array<char, 32> buffer{};
  const std::to_chars_result r =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), r.ptr);
}

std::string FormatIkRow(const LimbSolution& solution) {
  std::string row = ToString(solution.status);
  for (int i = 0; i < 7; ++i) {
    row += ',';
    row += FormatNumber(solution.config[i]);
  }
  row += ',';
  row += FormatNumber(solution.swivel);
  row += ',';
  row += std::to_string(solution.tests);
  return row;
}

std::string FormatInvalidRow() {
  LimbSolution invalid;
  invalid.status = LimbStatus::kInvalidInput;
  return FormatIkRow(invalid);
}

}  // namespace reach::cli
