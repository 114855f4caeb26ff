// A small JSON writer for the files the scene layer exports: objects and
// arrays opened and closed in order, commas placed, strings escaped.
// Numbers are written so that they read back as the same double.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace reach::json {

class Writer {
 public:
  void BeginObject() { Open('{'); }
  void EndObject() { Close('}'); }
  void BeginArray() { Open('['); }
  void EndArray() { Close(']'); }
  // The key of the next value; only inside an object.
  void Key(std::string_view key);
  void String(std::string_view value);
  void Number(double value);  // finite
  void Int(long long value);
  void Bool(bool value);

  // Key and value in one call.
  void Field(std::string_view key, std::string_view value) { Key(key), String(value); }
  void Field(std::string_view key, const char* value) { Key(key), String(value); }
  void Field(std::string_view key, double value) { Key(key), Number(value); }
  void Field(std::string_view key, int value) { Key(key), Int(value); }
  void Field(std::string_view key, size_t value) { Key(key), Int(static_cast<long long>(value)); }
  void Field(std::string_view key, bool value) { Key(key), Bool(value); }

  const std::string& text() const { return out_; }

 private:
  void Open(char bracket);
  void Close(char bracket);
  void Separate();  // a comma before every value but the first of its container

  std::string out_;
  std::vector<bool> first_;  // per open container: no value written yet
  bool after_key_ = false;
};

// `text` with every byte that is not an unreserved URI character
// (A-Z a-z 0-9 - . _ ~) percent-encoded: a file name as a relative URI.
std::string EncodeUri(std::string_view text);

}  // namespace reach::json
