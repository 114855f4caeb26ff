#include "options.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace reach::cli {

bool OptionReader::Next() {
  if (next_ >= args_.size()) return false;
  name_ = args_[next_++];
  inline_value_.reset();
  if (const size_t eq = name_.find('='); name_.starts_with("--") && eq != std::string_view::npos) {
    inline_value_ = name_.substr(eq + 1);
    name_ = name_.substr(0, eq);
  }
  return true;
}

bool OptionReader::Value(std::string_view* value) {
  if (inline_value_) {
    *value = *inline_value_;
    return true;
  }
  if (next_ < args_.size()) {
    *value = args_[next_++];
    return true;
  }
  error_ = "option " + std::string(name_) + " needs a value";
  return false;
}

bool OptionReader::Flag() {
  if (!inline_value_) return true;
  error_ = "option " + std::string(name_) + " takes no value";
  return false;
}

bool ParseIntIn(std::string_view text, int min, int max, int* value) {
  int v = 0;
  const char* const end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || v < min || v > max) return false;
  *value = v;
  return true;
}

bool ParseSize(std::string_view text, int* width, int* height) {
  const size_t x = text.find('x');
  if (x == std::string_view::npos) return false;
  int w = 0, h = 0;
  if (!ParseIntIn(text.substr(0, x), 1, 8192, &w) || !ParseIntIn(text.substr(x + 1), 1, 8192, &h)) {
    return false;
  }
  *width = w;
  *height = h;
  return true;
}

bool ParseFinite(std::string_view text, double* value) {
  double v = 0;
  const char* const end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

}  // namespace reach::cli
