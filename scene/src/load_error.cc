#include "reach/scene/load_error.h"

#include <utility>

namespace reach {
namespace {

std::string Format(const std::string& file, int line, const std::string& message) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  return s + ": " + message;
}

}  // namespace

LoadError::LoadError(std::string file, int line, std::string message)
    : std::runtime_error(Format(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

void ThrowAt(const SourceLocation& where, std::string message) {
  throw LoadError(where.file, where.line, std::move(message));
}

}  // namespace reach
