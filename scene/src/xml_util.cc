#include "xml_util.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "reach/scene/scene_limits.h"
#include "reach/scene/scene_xml.h"

namespace reach::xml {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

// Quoted for a message, cut at 80 characters.
std::string Quote(std::string_view s) {
  if (s.size() > 80) return "'" + std::string(s.substr(0, 77)) + "...'";
  return "'" + std::string(s) + "'";
}

}  // namespace

bool Bound::Contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Bound::Describe() const {
  std::string s = std::string("in ") + (lo_open ? "(" : "[") + FormatReadable(lo) + ", " + FormatReadable(hi) +
                  (hi_open ? ")" : "]");
  if (*unit != '\0') s += std::string(" ") + unit;
  return s;
}

std::string FormatNumber(double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

std::string FormatReadable(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  return FormatNumber(v);
}

std::string FormatNumbers(std::span<const double> values) {
  std::string s;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) s += ' ';
    s += FormatNumber(values[i]);
  }
  return s;
}

std::optional<double> ParseNumber(std::string_view text) {
  text = Trim(text);
  if (text.empty()) return std::nullopt;
  // from_chars takes no leading '+'; accept it as people write it.
  if (text.front() == '+') text.remove_prefix(1);
  double v = 0;
  const std::from_chars_result r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ptr != text.data() + text.size()) return std::nullopt;
  if (r.ec == std::errc::result_out_of_range) {
    // A well-formed number beyond a double: strtod says which way (HUGE_VAL
    // or about 0), so that the message can give the range it is outside.
    const std::string copy(text);
    return std::strtod(copy.c_str(), nullptr);
  }
  if (r.ec != std::errc()) return std::nullopt;
  return v;
}

std::optional<std::vector<double>> ParseNumbers(std::string_view text) {
  std::vector<double> out;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (IsSpace(text[i]) || text[i] == ',')) ++i;
    if (i >= text.size()) break;
    size_t j = i;
    while (j < text.size() && !IsSpace(text[j]) && text[j] != ',') ++j;
    std::optional<double> v = ParseNumber(text.substr(i, j - i));
    if (!v) return std::nullopt;
    out.push_back(*v);
    i = j;
  }
  return out;
}

Element::Element(const tinyxml2::XMLElement* element, const FileContext* context)
    : element_(element), context_(context) {}

std::string Element::Tag() const { return std::string("<") + tag() + ">"; }

SourceLocation Element::where(const char* attribute) const {
  for (const tinyxml2::XMLAttribute* a = element_->FirstAttribute(); a != nullptr; a = a->Next())
    if (std::string_view(a->Name()) == attribute) return {context_->file, a->GetLineNum()};
  return where();
}

void Element::Fail(const std::string& message) const { ThrowAt(where(), message); }

void Element::FailAt(const char* attribute, const std::string& message) const {
  ThrowAt(where(attribute), message);
}

bool Element::Has(const char* name) {
  if (std::find(known_.begin(), known_.end(), name) == known_.end()) known_.emplace_back(name);
  return element_->Attribute(name) != nullptr;
}

std::optional<std::string> Element::String(const char* name) {
  if (!Has(name)) return std::nullopt;
  return std::string(element_->Attribute(name));
}

std::string Element::RequireString(const char* name) {
  std::optional<std::string> s = String(name);
  if (!s) Fail(Tag() + " needs '" + name + "'");
  return *s;
}

std::optional<std::string> Element::Name(const char* name) {
  std::optional<std::string> s = String(name);
  if (s && Trim(*s).empty()) FailAt(name, Tag() + " '" + name + "' must not be empty");
  return s;
}

std::string Element::RequireName(const char* name) {
  if (!Has(name)) Fail(Tag() + " needs '" + name + "'");
  return *Name(name);
}

std::optional<double> Element::Number(const char* name, const Bound& bound) {
  std::optional<std::string> s = String(name);
  if (!s) return std::nullopt;
  std::optional<double> v = ParseNumber(*s);
  if (!v)
    FailAt(name, Tag() + " '" + name + "': expected a number " + bound.Describe() + ", got " + Quote(*s));
  if (!bound.Contains(*v))
    FailAt(name, Tag() + " '" + name + "' must be " + bound.Describe() + ", got " + Quote(*s));
  return v;
}

double Element::RequireNumber(const char* name, const Bound& bound) {
  if (!Has(name)) Fail(Tag() + " needs '" + name + "'");
  return *Number(name, bound);
}

std::optional<int> Element::Integer(const char* name, int lo, int hi) {
  std::optional<std::string> s = String(name);
  if (!s) return std::nullopt;
  const std::string_view t = Trim(*s);
  int v = 0;
  const std::from_chars_result r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    FailAt(name, Tag() + " '" + name + "': expected an integer, got " + Quote(*s));
  if (v < lo || v > hi)
    FailAt(name, Tag() + " '" + name + "' must be in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got " + Quote(*s));
  return v;
}

std::optional<bool> Element::Bool(const char* name) {
  std::optional<std::string> s = String(name);
  if (!s) return std::nullopt;
  if (*s == "true") return true;
  if (*s == "false") return false;
  FailAt(name, Tag() + " '" + name + "': expected 'true' or 'false', got " + Quote(*s));
}

namespace {

// The first value outside `bound`, as written in `text`.
std::string OffendingValue(std::string_view text, const Bound& bound) {
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (IsSpace(text[i]) || text[i] == ',')) ++i;
    size_t j = i;
    while (j < text.size() && !IsSpace(text[j]) && text[j] != ',') ++j;
    const std::optional<double> v = ParseNumber(text.substr(i, j - i));
    if (j > i && v && !bound.Contains(*v)) return std::string(text.substr(i, j - i));
    i = j;
  }
  return {};
}

}  // namespace

std::optional<std::vector<double>> Element::Numbers(const char* name, int count,
                                                    const Bound& bound) {
  std::optional<std::string> s = String(name);
  if (!s) return std::nullopt;
  std::optional<std::vector<double>> v = ParseNumbers(*s);
  const std::string expected = count == 1 ? "1 number" : std::to_string(count) + " numbers";
  if (!v) FailAt(name, Tag() + " '" + name + "': expected " + expected + ", got " + Quote(*s));
  if (static_cast<int>(v->size()) != count)
    FailAt(name, Tag() + " '" + name + "': expected " + expected + ", got " +
                     std::to_string(v->size()) + " in " + Quote(*s));
  for (double x : *v)
    if (!bound.Contains(x))
      FailAt(name, Tag() + " '" + name + "': each value must be " + bound.Describe() + ", got " +
                       Quote(OffendingValue(*s, bound)));
  return v;
}

std::optional<std::vector<double>> Element::NumberList(const char* name, int multiple,
                                                       const Bound& bound) {
  std::optional<std::string> s = String(name);
  if (!s) return std::nullopt;
  std::optional<std::vector<double>> v = ParseNumbers(*s);
  if (!v || v->empty() || v->size() % static_cast<size_t>(multiple) != 0)
    FailAt(name, Tag() + " '" + name + "': expected a non-empty list of numbers in groups of " +
                     std::to_string(multiple) + ", got " + Quote(s->substr(0, 200)));
  for (double x : *v)
    if (!bound.Contains(x))
      FailAt(name, Tag() + " '" + name + "': each value must be " + bound.Describe() + ", got " +
                       Quote(OffendingValue(*s, bound)));
  return v;
}

std::optional<std::pair<std::string, std::string>> Element::Path(const char* name) {
  std::optional<std::string> raw = Name(name);
  if (!raw) return std::nullopt;
  int depth = 0;
  std::string expanded;
  try {
    expanded = ExpandVariables(*raw, context_->variables, context_->variable_depths, where(name), &depth);
  } catch (const LoadError& e) {
    FailAt(name, Tag() + " '" + name + "': " + e.message());
  }
  const std::string resolved = ResolvePath(expanded, context_->file);
  if (context_->check_files) {
    const std::string problem = FileProblem(resolved);
    if (!problem.empty()) FailAt(name, Tag() + " '" + name + "': " + problem);
  }
  return std::make_pair(*raw, resolved);
}

void Element::CheckAttributes() const {
  for (const tinyxml2::XMLAttribute* a = element_->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (std::find(known_.begin(), known_.end(), a->Name()) != known_.end()) continue;
    std::string expected;
    for (size_t i = 0; i < known_.size(); ++i) expected += (i == 0 ? "" : ", ") + known_[i];
    ThrowAt({context_->file, a->GetLineNum()},
            "unknown attribute '" + std::string(a->Name()) + "' on " + Tag() +
                (known_.empty() ? "; it takes no attributes" : "; expected one of: " + expected));
  }
}

std::vector<Element> Element::Children(std::initializer_list<const char*> allowed) const {
  std::vector<Element> out;
  for (const tinyxml2::XMLNode* n = element_->FirstChild(); n != nullptr; n = n->NextSibling()) {
    if (n->ToComment() != nullptr || n->ToDeclaration() != nullptr) continue;
    if (const tinyxml2::XMLText* text = n->ToText()) {
      if (!Trim(text->Value()).empty())
        ThrowAt({context_->file, n->GetLineNum()},
                "unexpected text " + Quote(Trim(text->Value()).substr(0, 40)) + " in " + Tag() +
                    "; values go in attributes");
      continue;
    }
    const tinyxml2::XMLElement* e = n->ToElement();
    if (e == nullptr) {
      ThrowAt({context_->file, n->GetLineNum()}, "unexpected content in " + Tag());
    }
    bool ok = false;
    for (const char* a : allowed) ok = ok || std::string_view(e->Name()) == a;
    if (!ok) {
      std::string expected;
      bool first = true;
      for (const char* a : allowed) {
        expected += (first ? "<" : ", <") + std::string(a) + ">";
        first = false;
      }
      ThrowAt({context_->file, e->GetLineNum()},
              "unknown element <" + std::string(e->Name()) + "> in " + Tag() +
                  (allowed.size() == 0 ? "; it takes no child elements"
                                       : "; expected one of: " + expected));
    }
    out.emplace_back(e, context_);
  }
  return out;
}

namespace {

int LineAt(std::string_view text, size_t end) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

void AppendUtf8(uint32_t c, std::string* out) {
  if (c < 0x80) {
    *out += static_cast<char>(c);
  } else if (c < 0x800) {
    *out += static_cast<char>(0xC0 | (c >> 6));
    *out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    *out += static_cast<char>(0xE0 | (c >> 12));
    *out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    *out += static_cast<char>(0xF0 | (c >> 18));
    *out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    *out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// UTF-16 (after its BOM, if any) to UTF-8.
std::string FromUtf16(std::string_view bytes, bool big_endian, const std::string& file,
                      const std::string& encoding) {
  if (bytes.size() % 2 != 0)
    throw LoadError(file, 0, "the file is " + encoding + " but has an odd number of bytes (" +
                                 std::to_string(bytes.size()) + "): it is cut short or not " + encoding);
  std::string out;
  out.reserve(bytes.size() / 2);
  auto unit = [&](size_t i) {
    const auto b0 = static_cast<uint8_t>(bytes[i]), b1 = static_cast<uint8_t>(bytes[i + 1]);
    return static_cast<uint32_t>(big_endian ? (b0 << 8) | b1 : (b1 << 8) | b0);
  };
  for (size_t i = 0; i < bytes.size(); i += 2) {
    uint32_t c = unit(i);
    if (c >= 0xD800 && c <= 0xDBFF && i + 2 < bytes.size() && unit(i + 2) >= 0xDC00 && unit(i + 2) <= 0xDFFF) {
      c = 0x10000 + ((c - 0xD800) << 10) + (unit(i + 2) - 0xDC00);
      i += 2;
    } else if (c >= 0xD800 && c <= 0xDFFF) {
      throw LoadError(file, LineAt(out, out.size()),
                      "the file is " + encoding + " and has an unpaired surrogate (0x" +
                          [&] { char b[8]; std::snprintf(b, sizeof b, "%04X", c); return std::string(b); }() +
                          "): it is not valid " + encoding);
    }
    AppendUtf8(c, &out);
  }
  return out;
}

}  // namespace

DecodedText DecodeText(std::string_view bytes, const std::string& file) {
  auto starts = [&](std::string_view prefix) { return bytes.substr(0, prefix.size()) == prefix; };
  using namespace std::string_view_literals;
  if (starts("\xFF\xFE\0\0"sv) || starts("\0\0\xFE\xFF"sv) || starts("<\0\0\0"sv) || starts("\0\0\0<"sv))
    throw LoadError(file, 0, std::string("the file is UTF-32 (") +
                                 (bytes[0] == '\0' ? "big" : "little") +
                                 "-endian), which is not read; save it as UTF-8 or UTF-16");
  DecodedText d;
  std::string raw;
  if (starts("\xFF\xFE"sv) || starts("<\0"sv)) {
    d.encoding = "UTF-16LE";
    raw = FromUtf16(bytes.substr(starts("\xFF\xFE"sv) ? 2 : 0), false, file, d.encoding);
  } else if (starts("\xFE\xFF"sv) || starts("\0<"sv)) {
    d.encoding = "UTF-16BE";
    raw = FromUtf16(bytes.substr(starts("\xFE\xFF"sv) ? 2 : 0), true, file, d.encoding);
  } else {
    d.encoding = "UTF-8";
    raw.assign(bytes.substr(starts("\xEF\xBB\xBF"sv) ? 3 : 0));
  }
  // Line ends to LF (XML 1.0 section 2.11): tinyxml2 counts '\n' only.
  d.text.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (c == '\0')
      throw LoadError(file, LineAt(d.text, d.text.size()),
                      "a NUL byte: this is not a text file in UTF-8 or UTF-16 (read as " + d.encoding + ")");
    if (c == '\r') {
      d.text += '\n';
      if (i + 1 < raw.size() && raw[i + 1] == '\n') ++i;
    } else {
      d.text += c;
    }
  }
  return d;
}

namespace {

// Refuses an element of more than kMaxAttributes attributes before
// tinyxml2 parses it (its duplicate check is quadratic in their number).
// One pass over the markup: comments, CDATA, declarations and quoted values
// are skipped, '=' in a tag counted.
void CheckAttributeCounts(std::string_view text, const std::string& file) {
  int line = 1;
  auto skip_to = [&](size_t from, std::string_view end) {
    const size_t at = text.find(end, from);
    const size_t stop = at == std::string_view::npos ? text.size() : at + end.size();
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(from),
                                        text.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    return stop;
  };
  for (size_t i = 0; i < text.size();) {
    const std::string_view rest = text.substr(i);
    if (text[i] == '\n') ++line;
    if (text[i] != '<') {
      ++i;
    } else if (rest.rfind("<!--", 0) == 0) {
      i = skip_to(i + 4, "-->");
    } else if (rest.rfind("<![CDATA[", 0) == 0) {
      i = skip_to(i + 9, "]]>");
    } else if (rest.rfind("<?", 0) == 0) {
      i = skip_to(i + 2, "?>");
    } else if (rest.rfind("<!", 0) == 0) {
      i = skip_to(i + 2, ">");
    } else {
      const int tag_line = line;
      int attributes = 0;
      char quote = 0;
      size_t j = i + 1;
      for (; j < text.size(); ++j) {
        const char c = text[j];
        if (c == '\n') ++line;
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '=') {
          ++attributes;
        } else if (c == '>') {
          break;
        }
      }
      if (attributes > kMaxAttributes) {
        const size_t name_end = text.find_first_of(" \t\r\n/>", i + 1);
        throw LoadError(file, tag_line,
                        "<" + std::string(text.substr(i + 1, std::min<size_t>(name_end - i - 1, 40))) + "> has " +
                            std::to_string(attributes) + " attributes; an element takes at most " +
                            std::to_string(kMaxAttributes));
      }
      i = j + 1;
    }
  }
}

}  // namespace

const tinyxml2::XMLElement* ParseRoot(tinyxml2::XMLDocument* doc, const DecodedText& xml,
                                      const std::string& file, const char* root_tag) {
  const std::string expected = std::string("<") + root_tag + ">";
  if (Trim(xml.text).empty())
    throw LoadError(file, 1, "the file is empty; expected a " + expected + " element");
  CheckAttributeCounts(xml.text, file);
  if (doc->Parse(xml.text.data(), xml.text.size()) != tinyxml2::XML_SUCCESS) {
    // ErrorStr repeats the id and the line: keep only its detail after them.
    std::string detail = doc->ErrorStr();
    const size_t at = detail.find("Line number=");
    const size_t colon = at == std::string::npos ? std::string::npos : detail.find(": ", at);
    detail = colon == std::string::npos ? std::string() : ": " + detail.substr(colon + 2);
    if (detail.size() > 200) detail = detail.substr(0, 197) + "...";
    const std::string encoding = xml.encoding == "UTF-8" ? "" : " (the file is " + xml.encoding + ", read converted to UTF-8)";
    throw LoadError(file, std::max(1, doc->ErrorLineNum()),
                    std::string("malformed XML (") + doc->ErrorName() + ")" + detail + encoding);
  }
  const tinyxml2::XMLElement* root = doc->RootElement();
  if (root == nullptr)
    throw LoadError(file, 1, "the file has no element (only comments or declarations); expected a " + expected +
                                 " element");
  if (std::string_view(root->Name()) != root_tag)
    throw LoadError(file, root->GetLineNum(),
                    "expected the root element " + expected + ", got <" + std::string(root->Name()) + ">");
  if (const tinyxml2::XMLElement* second = root->NextSiblingElement())
    throw LoadError(file, second->GetLineNum(),
                    "a second root element <" + std::string(second->Name()) + "> after the " + expected +
                        " of line " + std::to_string(root->GetLineNum()) +
                        "; a file has one root element");
  return root;
}

std::string FileProblem(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (st.type() == std::filesystem::file_type::not_found || (ec && !std::filesystem::exists(st)))
    return "file not found: " + path;
  if (std::filesystem::is_directory(st)) return path + " is a directory, not a file";
  if (!std::filesystem::is_regular_file(st))
    return path + " is not a regular file (a device, FIFO or socket)";
  if (::access(path.c_str(), R_OK) != 0)
    return path + " cannot be read: " + std::generic_category().message(errno);
  return {};
}

std::string ReadTextFile(const std::string& path, size_t max_bytes) {
  const std::string problem = FileProblem(path);
  if (!problem.empty()) throw LoadError(path, 0, problem);
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw LoadError(path, 0, "the file has " + std::to_string(size) + " bytes; at most " +
                                 std::to_string(max_bytes) + " are read");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path, 0, "cannot open the file: " + std::generic_category().message(errno));
  std::string out;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    out.append(buffer, static_cast<size_t>(in.gcount()));
    if (out.size() > max_bytes)
      throw LoadError(path, 0, "the file has more than " + std::to_string(max_bytes) + " bytes");
  }
  if (in.bad()) throw LoadError(path, 0, "cannot read the file: " + std::generic_category().message(errno));
  return out;
}

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write the file");
}

}  // namespace reach::xml
