// The one error type of load time (scenes, behaviors, assets): it names the
// file, the line (0 when the problem is not at a line: a file that cannot be
// opened, an asset assimp rejects) and what was expected, as in
//   "scenes/table.xml:42: <reach> needs 'target'".
// Nothing the scene layer loads is half-applied: a function that throws
// leaves its outputs untouched.
#pragma once

#include <stdexcept>
#include <string>

namespace reach {

class LoadError : public std::runtime_error {
 public:
  LoadError(std::string file, int line, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  // The message without the "file:line: " prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string message_;
};

// Where a piece of scene data came from: the file and line it was read at,
// so that checks made after parsing (joint names against a skeleton) can
// still point at the line. Not part of the value: two locations always
// compare equal, so that a scene saved and loaded again equals the original.
struct SourceLocation {
  std::string file;
  int line = 0;
  friend bool operator==(const SourceLocation&, const SourceLocation&) { return true; }
};

// LoadError at `where`.
[[noreturn]] void ThrowAt(const SourceLocation& where, std::string message);

}  // namespace reach
