#include "ply_check.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <vector>

#include "reach/scene/load_error.h"

namespace reach::ply {
namespace {

constexpr size_t kMaxHeader = 64 * 1024;

struct Property {
  bool list = false;
  std::string count_type;  // list only
  std::string type;        // a scalar's type, or a list's item type
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

struct Layout {
  bool ascii = true;
  bool big_endian = false;
  std::vector<Element> elements;
  size_t body = 0;    // offset of the first byte after end_header's line
  int body_line = 0;  // its line
};

// Bytes of each type; 0 for a name that is not a type.
int TypeSize(std::string_view t) {
  static const std::map<std::string_view, int> kSizes = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},  {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = kSizes.find(t);
  return it == kSizes.end() ? 0 : it->second;
}

bool IsFloatType(std::string_view t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; }
bool IsSignedType(std::string_view t) {
  return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
}

std::vector<std::string_view> Words(std::string_view l) {
  std::vector<std::string_view> words;
  for (size_t i = 0; i < l.size();) {
    while (i < l.size() && (l[i] == ' ' || l[i] == '\t')) ++i;
    size_t j = i;
    while (j < l.size() && l[j] != ' ' && l[j] != '\t') ++j;
    if (j > i) words.push_back(l.substr(i, j - i));
    i = j;
  }
  return words;
}

bool IsCount(std::string_view w) {
  return !w.empty() && w.size() <= 18 && std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Layout ReadHeader(std::string_view bytes, const std::string& path) {
  const std::string_view head = bytes.substr(0, std::min(bytes.size(), kMaxHeader));
  Layout layout;
  size_t pos = 0;
  for (int line = 1; pos < head.size(); ++line) {
    const size_t end = head.find('\n', pos);
    if (end == std::string_view::npos) break;
    std::string_view l = head.substr(pos, end - pos);
    pos = end + 1;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    const std::vector<std::string_view> words = Words(l);
    auto fail = [&](const std::string& why) {
      throw LoadError(path, line, "PLY header: " + why + ", got '" + std::string(l.substr(0, 80)) + "'");
    };
    if (line == 1) {
      if (words.size() != 1 || words[0] != "ply") fail("expected 'ply'");
    } else if (words.empty() || words[0] == "comment" || words[0] == "obj_info") {
    } else if (words[0] == "format") {
      if (words.size() != 3 || (words[1] != "ascii" && words[1] != "binary_little_endian" &&
                                words[1] != "binary_big_endian"))
        fail("expected 'format ascii|binary_little_endian|binary_big_endian VERSION'");
      layout.ascii = words[1] == "ascii";
      layout.big_endian = words[1] == "binary_big_endian";
    } else if (words[0] == "element") {
      if (words.size() != 3 || !IsCount(words[2])) fail("expected 'element NAME COUNT'");
      layout.elements.push_back({std::string(words[1]), std::strtoull(std::string(words[2]).c_str(), nullptr, 10), {}});
    } else if (words[0] == "property") {
      if (layout.elements.empty()) fail("a property before any element");
      const bool list = words.size() == 5 && words[1] == "list" && TypeSize(words[2]) != 0 && TypeSize(words[3]) != 0;
      if (!list && (words.size() != 3 || TypeSize(words[1]) == 0))
        fail("expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
      if (list && IsFloatType(words[2])) fail("a list's count type must be an integer type");
      layout.elements.back().properties.push_back(
          list ? Property{true, std::string(words[2]), std::string(words[3])} : Property{false, "", std::string(words[1])});
    } else if (words[0] == "end_header") {
      layout.body = pos;
      layout.body_line = line + 1;
      return layout;
    } else {
      fail("expected comment, obj_info, format, element, property or end_header");
    }
  }
  throw LoadError(path, 0, "PLY header: no end_header in its first " + std::to_string(head.size()) + " bytes");
}

std::string Instance(const Element& e, uint64_t i) { return e.name + " " + std::to_string(i); }

// One instance a line, numbers only (strtod's whole token), each list's
// count an integer followed by that many numbers, nothing left over.
void CheckAsciiBody(std::string_view bytes, const Layout& layout, const std::string& path) {
  size_t pos = layout.body;
  int line = layout.body_line - 1;
  for (const Element& e : layout.elements) {
    if (e.properties.empty()) continue;
    for (uint64_t i = 0; i < e.count; ++i) {
      std::vector<std::string_view> words;
      std::string_view l;
      while (words.empty()) {
        if (pos >= bytes.size())
          throw LoadError(path, line, "PLY: the file ends after " + std::to_string(i) + " of its " +
                                          std::to_string(e.count) + " " + e.name + " elements");
        size_t end = bytes.find('\n', pos);
        if (end == std::string_view::npos) end = bytes.size();
        l = bytes.substr(pos, end - pos);
        pos = end + 1;
        ++line;
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        words = Words(l);
      }
      auto fail = [&](const std::string& why) {
        throw LoadError(path, line, "PLY " + Instance(e, i) + ": " + why + ", got '" + std::string(l.substr(0, 80)) + "'");
      };
      size_t w = 0;
      auto number = [&]() {
        if (w >= words.size()) fail("fewer values than its properties");
        const std::string token(words[w++]);
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end != token.c_str() + token.size()) fail("'" + token.substr(0, 40) + "' is not a number");
        return v;
      };
      for (const Property& p : e.properties) {
        if (!p.list) {
          number();
          continue;
        }
        const double n = number();
        if (!(n >= 0 && n <= 1e9) || n != static_cast<double>(static_cast<uint64_t>(n)))
          fail("a list count must be a whole number >= 0");
        if (n == 0 && e.name == "face") fail("a face of no vertices");
        for (uint64_t k = 0; k < static_cast<uint64_t>(n); ++k) number();
      }
      if (w != words.size()) fail("more values than its properties");
    }
  }
}

// Each instance's properties within the file; list counts are read in the
// file's byte order.
void CheckBinaryBody(std::string_view bytes, const Layout& layout, const std::string& path) {
  size_t pos = layout.body;
  for (const Element& e : layout.elements) {
    if (e.properties.empty()) continue;
    for (uint64_t i = 0; i < e.count; ++i) {
      auto fail = [&](const std::string& why) {
        throw LoadError(path, 0, "PLY " + Instance(e, i) + " at byte " + std::to_string(pos) + ": " + why);
      };
      for (const Property& p : e.properties) {
        const size_t item = static_cast<size_t>(TypeSize(p.type));
        if (!p.list) {
          if (bytes.size() - pos < item) fail("the file ends within it");
          pos += item;
          continue;
        }
        const size_t size = static_cast<size_t>(TypeSize(p.count_type));
        if (bytes.size() - pos < size) fail("the file ends within it");
        uint8_t raw[4] = {};
        std::memcpy(raw, bytes.data() + pos, size);
        if (layout.big_endian) std::reverse(raw, raw + size);
        uint64_t n = 0;
        for (size_t k = size; k-- > 0;) n = (n << 8) | raw[k];
        if (IsSignedType(p.count_type) && (raw[size - 1] & 0x80) != 0) fail("a negative list count");
        if (n == 0 && e.name == "face") fail("a face of no vertices");
        pos += size;
        if ((bytes.size() - pos) / item < n) fail("the file ends within its list of " + std::to_string(n));
        pos += static_cast<size_t>(n) * item;
      }
    }
  }
}

}  // namespace

bool LooksLikePly(std::string_view bytes) {
  return bytes.size() >= 3 && std::tolower(static_cast<unsigned char>(bytes[0])) == 'p' &&
         std::tolower(static_cast<unsigned char>(bytes[1])) == 'l' &&
         std::tolower(static_cast<unsigned char>(bytes[2])) == 'y';
}

void CheckPly(std::string_view bytes, const std::string& path) {
  const Layout layout = ReadHeader(bytes, path);
  if (layout.ascii) {
    CheckAsciiBody(bytes, layout, path);
  } else {
    CheckBinaryBody(bytes, layout, path);
  }
}

}  // namespace reach::ply
