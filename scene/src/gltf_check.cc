#include "gltf_check.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reach/scene/load_error.h"

namespace reach::gltf {
namespace {

constexpr size_t kNone = std::string_view::npos;

// A JSON value's bytes: [begin, end) of the text.
struct Span {
  size_t begin = kNone, end = kNone;
  bool found() const { return begin != kNone; }
};

// Just enough of JSON to find the members and items of the few lists the
// skins need, without recursion (the nesting has no limit). It takes every
// text assimp's JSON reader (rapidjson) takes, and more: what it cannot
// read, assimp refuses.
class Json {
 public:
  explicit Json(std::string_view text) : t_(text) {}

  size_t SkipSpace(size_t i) const {
    while (i < t_.size() && (t_[i] == ' ' || t_[i] == '\t' || t_[i] == '\n' || t_[i] == '\r')) ++i;
    return i;
  }

  // The end of the string starting at i (a '"'), its text decoded into
  // `out` (escapes of code points past ASCII become '?'); kNone if it has
  // no end.
  size_t String(size_t i, std::string* out) const {
    if (i >= t_.size() || t_[i] != '"') return kNone;
    for (++i; i < t_.size(); ++i) {
      const char c = t_[i];
      if (c == '"') return i + 1;
      if (c != '\\') {
        if (out != nullptr) out->push_back(c);
        continue;
      }
      if (++i >= t_.size()) return kNone;
      char e = t_[i];
      if (e == 'u') {
        unsigned code = 0;
        for (int k = 0; k < 4; ++k) {
          if (++i >= t_.size()) return kNone;
          const char h = t_[i];
          const char lower = static_cast<char>(h | ' ');
          const int digit = h >= '0' && h <= '9'           ? h - '0'
                            : lower >= 'a' && lower <= 'f' ? lower - 'a' + 10
                                                           : -1;
          if (digit < 0) return kNone;
          code = code * 16 + static_cast<unsigned>(digit);
        }
        e = code < 0x80 ? static_cast<char>(code) : '?';
      } else if (e == 'n') {
        e = '\n';
      } else if (e == 't') {
        e = '\t';
      } else if (e == 'r') {
        e = '\r';
      } else if (e == 'b') {
        e = '\b';
      } else if (e == 'f') {
        e = '\f';
      }
      if (out != nullptr) out->push_back(e);
    }
    return kNone;
  }

  // The value starting at i (after space): its span, or not found.
  Span Value(size_t i) const {
    i = SkipSpace(i);
    if (i >= t_.size()) return {};
    const size_t begin = i;
    if (t_[i] == '"') {
      const size_t end = String(i, nullptr);
      return end == kNone ? Span{} : Span{begin, end};
    }
    if (t_[i] != '{' && t_[i] != '[') {
      while (i < t_.size() && std::strchr(",]}: \t\r\n\"{[", t_[i]) == nullptr) ++i;
      return i > begin ? Span{begin, i} : Span{};
    }
    std::vector<char> open;  // the brackets to close, innermost last
    while (i < t_.size()) {
      const char c = t_[i];
      if (c == '"') {
        i = String(i, nullptr);
        if (i == kNone) return {};
        continue;
      }
      if (c == '{' || c == '[') open.push_back(c == '{' ? '}' : ']');
      if (c == '}' || c == ']') {
        if (open.empty() || open.back() != c) return {};
        open.pop_back();
        if (open.empty()) return {begin, i + 1};
      }
      ++i;
    }
    return {};
  }

  // An object's members in order (key decoded, value span); false if the
  // span is not an object.
  bool Members(Span object, std::vector<std::pair<std::string, Span>>* out) const {
    out->clear();
    if (!object.found() || t_[object.begin] != '{') return false;
    size_t i = SkipSpace(object.begin + 1);
    if (i < t_.size() && t_[i] == '}') return true;
    while (i < t_.size()) {
      std::string key;
      i = String(i, &key);
      if (i == kNone) return false;
      i = SkipSpace(i);
      if (i >= t_.size() || t_[i] != ':') return false;
      const Span value = Value(i + 1);
      if (!value.found()) return false;
      out->emplace_back(std::move(key), value);
      i = SkipSpace(value.end);
      if (i < t_.size() && t_[i] == '}') return true;
      if (i >= t_.size() || t_[i] != ',') return false;
      i = SkipSpace(i + 1);
    }
    return false;
  }

  // A list's items in order; false if the span is not a list.
  bool Items(Span list, std::vector<Span>* out) const {
    out->clear();
    if (!list.found() || t_[list.begin] != '[') return false;
    size_t i = SkipSpace(list.begin + 1);
    if (i < t_.size() && t_[i] == ']') return true;
    while (i < t_.size()) {
      const Span item = Value(i);
      if (!item.found()) return false;
      out->push_back(item);
      i = SkipSpace(item.end);
      if (i < t_.size() && t_[i] == ']') return true;
      if (i >= t_.size() || t_[i] != ',') return false;
      i = SkipSpace(i + 1);
    }
    return false;
  }

  std::string_view Text(Span s) const { return t_.substr(s.begin, s.end - s.begin); }

  // The value of an object's first member named `key` (rapidjson's
  // FindMember takes the first), or not found.
  static Span First(const std::vector<std::pair<std::string, Span>>& members, std::string_view key) {
    for (const auto& [k, v] : members)
      if (k == key) return v;
    return {};
  }

  // A whole number of at most 32 bits, as rapidjson's IsUint.
  std::optional<uint32_t> Uint(Span s) const {
    if (!s.found()) return std::nullopt;
    const std::string_view v = Text(s);
    if (v.empty() || v.size() > 10 || !std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    const uint64_t n = std::stoull(std::string(v));
    if (n > 0xffffffffu) return std::nullopt;
    return static_cast<uint32_t>(n);
  }

 private:
  std::string_view t_;
};

// The file's top-level lists the completion reads or extends.
struct Lists {
  std::vector<std::pair<std::string, Span>> top;
  Span skins, accessors, buffer_views, buffers;
};

std::string Base64(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k)
      v = v << 8 | (k < n ? static_cast<uint8_t>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out.push_back(k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=');
  }
  return out;
}

// `count` identity matrices, column-major little-endian floats.
std::string IdentityMatrices(size_t count) {
  std::string m(64, '\0');
  const float one = 1.0f;
  uint32_t bits = 0;
  std::memcpy(&bits, &one, sizeof bits);
  for (int d = 0; d < 4; ++d)
    for (int b = 0; b < 4; ++b) m[static_cast<size_t>(d * 20 + b)] = static_cast<char>(bits >> (8 * b));
  std::string out;
  out.reserve(64 * count);
  for (size_t k = 0; k < count; ++k) out += m;
  return out;
}

// "skin 2 ('arm')": how messages name a skin.
std::string SkinName(const Json& json, Span skin, size_t index) {
  std::vector<std::pair<std::string, Span>> members;
  std::string name;
  if (json.Members(skin, &members)) {
    const Span n = Json::First(members, "name");
    if (n.found()) json.String(n.begin, &name);
  }
  return "skin " + std::to_string(index) + (name.empty() ? "" : " ('" + name.substr(0, 60) + "')");
}

// Refuses matrices assimp would read past or misread: accessor `index` must
// be a MAT4 of floats holding at least `joints` matrices. One the file does
// not have is left to assimp, which refuses it.
void CheckMatrices(const Json& json, const Lists& lists, uint32_t index, size_t joints, const std::string& skin,
                   const std::string& path) {
  std::vector<Span> accessors;
  std::vector<std::pair<std::string, Span>> accessor;
  if (!json.Items(lists.accessors, &accessors) || index >= accessors.size() ||
      !json.Members(accessors[index], &accessor))
    return;
  std::string type;
  const Span type_span = Json::First(accessor, "type");
  if (type_span.found()) json.String(type_span.begin, &type);
  const std::optional<uint32_t> component = json.Uint(Json::First(accessor, "componentType"));
  const std::optional<uint32_t> count = json.Uint(Json::First(accessor, "count"));
  const std::string what = "glTF " + skin + ": its inverseBindMatrices, accessor " + std::to_string(index) + ", ";
  if (type != "MAT4" || component != 5126u)
    throw LoadError(path, 0, what + "is not a MAT4 of floats (type '" + type.substr(0, 20) + "', componentType " +
                                 (component ? std::to_string(*component) : "none") + ")");
  if (count && *count < joints)
    throw LoadError(path, 0, what + "holds " + std::to_string(*count) + " matrices for the skin's " +
                                 std::to_string(joints) + " joints");
}

// Where a new item goes at the end of `list` (a text to insert at an offset),
// and the item's index.
std::pair<size_t, std::string> Append(const Json& json, Span list, const std::string& item, size_t* index) {
  std::vector<Span> items;
  json.Items(list, &items);
  *index = items.size();
  return {list.end - 1, (items.empty() ? "" : ",") + item};
}

std::optional<std::string> CompleteJson(std::string_view text, const std::string& path) {
  const Json json(text);
  size_t start = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") start = 3;
  Lists lists;
  const Span top = json.Value(start);
  if (!json.Members(top, &lists.top)) return std::nullopt;
  lists.skins = Json::First(lists.top, "skins");
  lists.accessors = Json::First(lists.top, "accessors");
  lists.buffer_views = Json::First(lists.top, "bufferViews");
  lists.buffers = Json::First(lists.top, "buffers");
  std::vector<Span> skins;
  if (!json.Items(lists.skins, &skins)) return std::nullopt;  // assimp reads no skins then
  std::vector<size_t> incomplete;  // the skins' '{' offsets
  size_t most_joints = 1;
  for (size_t s = 0; s < skins.size(); ++s) {
    std::vector<std::pair<std::string, Span>> members;
    if (!json.Members(skins[s], &members)) continue;  // assimp refuses a skin that is not an object
    std::vector<Span> joints;
    json.Items(Json::First(members, "joints"), &joints);
    const std::optional<uint32_t> matrices = json.Uint(Json::First(members, "inverseBindMatrices"));
    if (matrices) {
      CheckMatrices(json, lists, *matrices, joints.size(), SkinName(json, skins[s], s), path);
      continue;
    }
    for (const auto& [key, list] : {std::pair{"accessors", lists.accessors},
                                    std::pair{"bufferViews", lists.buffer_views}, std::pair{"buffers", lists.buffers}})
      if (list.found() && text[list.begin] != '[')
        throw LoadError(path, 0, "glTF " + SkinName(json, skins[s], s) +
                                     " has no inverseBindMatrices, and its identity matrices cannot be added: the "
                                     "file's \"" + key + "\" is not a list");
    incomplete.push_back(skins[s].begin);
    most_joints = std::max(most_joints, joints.size());
  }
  if (incomplete.empty()) return std::nullopt;

  // One buffer of identity matrices, its view, and an accessor the skins share.
  std::vector<std::pair<size_t, std::string>> inserts;  // offset, text
  std::string fresh;  // the lists the file does not have, after its '{'
  const size_t bytes = 64 * most_joints;
  auto add = [&](const char* key, Span list, const std::string& item) {
    size_t index = 0;
    if (list.found()) {
      inserts.push_back(Append(json, list, item, &index));
    } else {
      fresh += "\"" + std::string(key) + "\":[" + item + "],";
    }
    return index;
  };
  const size_t buffer = add("buffers", lists.buffers,
                            "{\"byteLength\":" + std::to_string(bytes) +
                                ",\"uri\":\"data:application/octet-stream;base64," +
                                Base64(IdentityMatrices(most_joints)) + "\"}");
  const size_t view =
      add("bufferViews", lists.buffer_views,
          "{\"buffer\":" + std::to_string(buffer) + ",\"byteOffset\":0,\"byteLength\":" + std::to_string(bytes) + "}");
  const size_t accessor = add("accessors", lists.accessors,
                              "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":5126,\"count\":" +
                                  std::to_string(most_joints) + ",\"type\":\"MAT4\"}");
  // First in the skin: rapidjson's FindMember takes the first of a name.
  for (const size_t skin : incomplete)
    inserts.emplace_back(skin + 1, "\"inverseBindMatrices\":" + std::to_string(accessor) + ",");
  // Last to first, so that each offset still points where it did.
  std::sort(inserts.begin(), inserts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out(text);
  for (const auto& [at, insert] : inserts) out.insert(at, insert);
  out.insert(top.begin + 1, fresh);
  return out;
}

uint32_t U32(std::string_view b, size_t at) {
  uint32_t v = 0;
  for (size_t k = 0; k < 4; ++k) v |= static_cast<uint32_t>(static_cast<uint8_t>(b[at + k])) << (8 * k);
  return v;
}

void PutU32(std::string* b, size_t at, uint32_t v) {
  for (size_t k = 0; k < 4; ++k) (*b)[at + k] = static_cast<char>(v >> (8 * k));
}

// The chunk lengths of a GLB as assimp reads them: version 1, its scene
// (JSON) after a 20-byte header; version 2, the JSON chunk after the
// header, then, when the header's total length reaches past its padding,
// the BIN chunk, whose bytes assimp allocates before reading them.
void CheckGlb(std::string_view bytes, const std::string& path) {
  if (bytes.size() < 20 || bytes.substr(0, 4) != "glTF") return;  // assimp refuses it
  const uint32_t version = U32(bytes, 4);
  const uint64_t json = U32(bytes, 12), after_header = bytes.size() - 20;
  auto refuse = [&](const char* chunk, uint64_t length, uint64_t has) {
    throw LoadError(path, 0, "GLB: its " + std::string(chunk) + " declares " + std::to_string(length) +
                                 " bytes, more than the " + std::to_string(has) + " bytes the file has for it");
  };
  if (version == 1 || version == 2) {
    if (json > after_header) refuse(version == 1 ? "scene" : "JSON chunk", json, after_header);
  }
  if (version == 1) {  // assimp allocates the header's length less the scene's end for the body
    const uint64_t total = U32(bytes, 8), scene_end = 20 + (json + 3) / 4 * 4;
    if (total < scene_end || total > bytes.size())
      throw LoadError(path, 0, "GLB 1: its header's length " + std::to_string(total) +
                                   " is not between the end of its scene (" + std::to_string(scene_end) +
                                   ") and the file's " + std::to_string(bytes.size()) + " bytes");
  }
  if (version != 2) return;
  const uint64_t bin_header = 20 + (json + 3) / 4 * 4, body = bin_header + 8;
  if (U32(bytes, 8) < body || bytes.size() < body) return;  // no BIN chunk, or assimp cannot read its header
  const uint64_t bin = U32(bytes, static_cast<size_t>(bin_header));
  if (bin > bytes.size() - body) refuse("BIN chunk", bin, bytes.size() - body);
}

// A GLB 2: header, then the JSON chunk, then any others (the BIN chunk).
std::optional<std::string> CompleteGlb(std::string_view bytes, const std::string& path) {
  if (bytes.size() < 20 || bytes.substr(0, 4) != "glTF" || U32(bytes, 4) != 2 || bytes.substr(16, 4) != "JSON")
    return std::nullopt;
  const size_t length = U32(bytes, 12);
  if (length > bytes.size() - 20) return std::nullopt;
  std::optional<std::string> json = CompleteJson(bytes.substr(20, length), path);
  if (!json) return std::nullopt;
  json->resize((json->size() + 3) / 4 * 4, ' ');
  std::string out(bytes.substr(0, 20));
  PutU32(&out, 12, static_cast<uint32_t>(json->size()));
  out += *json;
  // assimp steps over the JSON chunk's padding to the next chunk.
  out += bytes.substr(std::min(bytes.size(), 20 + (length + 3) / 4 * 4));
  if (out.size() > 0xffffffffu)
    throw LoadError(path, 0, "GLB: the skins' identity matrices would take the file past 4 GiB");
  PutU32(&out, 8, static_cast<uint32_t>(out.size()));
  return out;
}

}  // namespace

std::optional<std::string> CompleteSkins(std::string_view bytes, bool binary, const std::string& path) {
  if (!binary) return CompleteJson(bytes, path);
  CheckGlb(bytes, path);
  return CompleteGlb(bytes, path);
}

}  // namespace reach::gltf
