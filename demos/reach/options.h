// Command-line option reading shared by the rendering commands (`reach run`,
// the figure demos, `reach swing-plane`): "--name value" and "--name=value",
// flags, positional arguments, and the value parsers with messages that say
// what was expected.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace reach::cli {

class OptionReader {
 public:
  explicit OptionReader(std::span<const std::string_view> args) : args_(args) {}

  // Advances to the next argument; false at the end.
  bool Next();
  // The current argument's option name ("--size" of "--size=640x480"), or
  // the positional argument itself.
  std::string_view name() const { return name_; }
  bool positional() const { return !name_.starts_with("-") || name_ == "-"; }
  // The option's value (after '=' or the next argument). False, with
  // error() set, when there is none.
  bool Value(std::string_view* value);
  // A flag: false, with error() set, when given a value ("--quiet=1").
  bool Flag();
  const std::string& error() const { return error_; }
  void Fail(std::string message) { error_ = std::move(message); }

 private:
  std::span<const std::string_view> args_;
  size_t next_ = 0;
  std::string_view name_;
  std::optional<std::string_view> inline_value_;
  std::string error_;
};

// "640x480": both > 0 and at most 8192.
bool ParseSize(std::string_view text, int* width, int* height);
// A decimal integer in [min, max].
bool ParseIntIn(std::string_view text, int min, int max, int* value);
// A finite number.
bool ParseFinite(std::string_view text, double* value);

}  // namespace reach::cli
