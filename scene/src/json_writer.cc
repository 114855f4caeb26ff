#include "json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "reach/ik/assert.h"

namespace reach::json {

void Writer::Separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (first_.empty()) return;
  if (!first_.back()) out_ += ',';
  first_.back() = false;
}

void Writer::Open(char bracket) {
  Separate();
  out_ += bracket;
  first_.push_back(true);
}

void Writer::Close(char bracket) {
  REACH_ASSERT(!first_.empty() && !after_key_, "json::Writer: close without an open container");
  first_.pop_back();
  out_ += bracket;
}

void Writer::Key(std::string_view key) {
  REACH_ASSERT(!after_key_, "json::Writer: two keys in a row");
  String(key);
  out_ += ':';
  after_key_ = true;
}

void Writer::String(std::string_view value) {
  Separate();
  out_ += '"';
  for (const char c : value) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out_ += '\\';
      out_ += c;
    } else if (u < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", u);
      out_ += escaped;
    } else {
      out_ += c;  // UTF-8 passes through
    }
  }
  out_ += '"';
}

void Writer::Number(double value) {
  REACH_ASSERT(std::isfinite(value), "json::Writer: a number must be finite");
  Separate();
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, value);
  out_.append(buf, r.ptr);
}

void Writer::Int(long long value) {
  Separate();
  out_ += std::to_string(value);
}

void Writer::Bool(bool value) {
  Separate();
  out_ += value ? "true" : "false";
}

std::string EncodeUri(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                            c == '-' || c == '.' || c == '_' || c == '~';
    if (unreserved) {
      out += c;
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", static_cast<unsigned char>(c));
      out += escaped;
    }
  }
  return out;
}

}  // namespace reach::json
