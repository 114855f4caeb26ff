#include "xml_util.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "reach/scene/scene_xml.h"

namespace reach::xml {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

std::string Quote(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

bool Bound::Contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Bound::Describe() const {
  const bool has_lo = lo > -1e299, has_hi = hi < 1e299;
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + FormatNumber(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + FormatNumber(hi);
  return "finite";
}

std::string FormatNumber(double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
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
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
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
  if (!v) FailAt(name, Tag() + " '" + name + "': expected a number, got " + Quote(*s));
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
                       FormatNumber(x));
  return v;
}

std::optional<std::vector<double>> Element::NumberList(const char* name, int multiple) {
  std::optional<std::string> s = String(name);
  if (!s) return std::nullopt;
  std::optional<std::vector<double>> v = ParseNumbers(*s);
  if (!v || v->empty() || v->size() % static_cast<size_t>(multiple) != 0)
    FailAt(name, Tag() + " '" + name + "': expected a non-empty list of numbers in groups of " +
                     std::to_string(multiple) + ", got " + Quote(*s));
  return v;
}

std::optional<std::pair<std::string, std::string>> Element::Path(const char* name) {
  std::optional<std::string> raw = Name(name);
  if (!raw) return std::nullopt;
  const std::string expanded = ExpandVariables(*raw, context_->variables, where(name));
  const std::string resolved = ResolvePath(expanded, context_->file);
  if (context_->check_files) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(resolved, ec))
      FailAt(name, Tag() + " '" + name + "': file not found: " + resolved);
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

const tinyxml2::XMLElement* ParseRoot(tinyxml2::XMLDocument* doc, std::string_view xml,
                                      const std::string& file, const char* root_tag) {
  if (doc->Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    // ErrorStr repeats the id and the line: keep only its detail after them.
    std::string detail = doc->ErrorStr();
    const size_t at = detail.find("Line number=");
    const size_t colon = at == std::string::npos ? std::string::npos : detail.find(": ", at);
    detail = colon == std::string::npos ? std::string() : ": " + detail.substr(colon + 2);
    throw LoadError(file, doc->ErrorLineNum(),
                    std::string("malformed XML (") + doc->ErrorName() + ")" + detail);
  }
  const tinyxml2::XMLElement* root = doc->RootElement();
  if (root == nullptr) throw LoadError(file, 1, std::string("expected a <") + root_tag + "> element");
  if (std::string_view(root->Name()) != root_tag)
    throw LoadError(file, root->GetLineNum(),
                    std::string("expected the root element <") + root_tag + ">, got <" +
                        root->Name() + ">");
  return root;
}

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path, 0, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write the file");
}

}  // namespace reach::xml
