// Checked reading of tinyxml2 elements: every attribute an element accepts is
// asked for by name (so that the rest are unknown and reported), numbers are
// parsed strictly, and each failure is a LoadError at the element's or the
// attribute's line saying what was expected.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tinyxml2.h>

#include <Eigen/Core>

#include "reach/scene/behavior_desc.h"
#include "reach/scene/load_error.h"

namespace reach::xml {

// What one file being read needs: its name for messages and relative paths,
// the variables of ${name}, whether referenced files must exist.
struct FileContext {
  std::string file;
  std::map<std::string, std::string> variables;
  bool check_files = true;
};

// An inclusive or exclusive numeric bound for a value's check.
struct Bound {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;
  static Bound Any() { return {}; }
  static Bound Positive() { return {0, 1e300, true, false}; }
  static Bound NonNegative() { return {0, 1e300, false, false}; }
  static Bound Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Bound OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
  bool Contains(double v) const;
  std::string Describe() const;  // "> 0", "in [0, 1]", ...
};

// Shortest decimal text that reads back to the same double.
std::string FormatNumber(double v);
std::string FormatNumbers(std::span<const double> values);
template <int N>
std::string FormatVector(const Eigen::Matrix<double, N, 1>& v) {
  return FormatNumbers(std::span<const double>(v.data(), static_cast<size_t>(N)));
}

// Strict parsing: the whole text is one finite number (surrounding spaces
// allowed). Numbers are separated by spaces or commas.
std::optional<double> ParseNumber(std::string_view text);
std::optional<std::vector<double>> ParseNumbers(std::string_view text);

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

class Element {
 public:
  Element(const tinyxml2::XMLElement* element, const FileContext* context);

  const char* tag() const { return element_->Name(); }
  std::string Tag() const;  // "<box>"
  int line() const { return element_->GetLineNum(); }
  SourceLocation where() const { return {context_->file, line()}; }
  SourceLocation where(const char* attribute) const;  // the attribute's line, or the element's
  const FileContext& context() const { return *context_; }
  const tinyxml2::XMLElement* raw() const { return element_; }

  [[noreturn]] void Fail(const std::string& message) const;
  [[noreturn]] void FailAt(const char* attribute, const std::string& message) const;

  bool Has(const char* name);  // also declares the attribute as known
  std::optional<std::string> String(const char* name);
  std::string RequireString(const char* name);
  // A non-empty string.
  std::optional<std::string> Name(const char* name);
  std::string RequireName(const char* name);

  std::optional<double> Number(const char* name, const Bound& bound = Bound::Any());
  double RequireNumber(const char* name, const Bound& bound = Bound::Any());
  std::optional<int> Integer(const char* name, int lo, int hi);
  std::optional<bool> Bool(const char* name);
  // Exactly `count` numbers, each within `bound`.
  std::optional<std::vector<double>> Numbers(const char* name, int count,
                                             const Bound& bound = Bound::Any());
  // Any positive multiple of `multiple` numbers.
  std::optional<std::vector<double>> NumberList(const char* name, int multiple);
  template <int N>
  std::optional<Eigen::Matrix<double, N, 1>> Vector(const char* name,
                                                    const Bound& bound = Bound::Any()) {
    std::optional<std::vector<double>> v = Numbers(name, N, bound);
    if (!v) return std::nullopt;
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = (*v)[static_cast<size_t>(i)];
    return out;
  }
  template <int N>
  Eigen::Matrix<double, N, 1> RequireVector(const char* name, const Bound& bound = Bound::Any()) {
    if (!Has(name)) Fail(Tag() + " needs '" + name + "'");
    return *Vector<N>(name, bound);
  }

  template <typename E, size_t K>
  std::optional<E> Enum(const char* name, const EnumName<E> (&names)[K]) {
    std::optional<std::string> s = String(name);
    if (!s) return std::nullopt;
    for (const EnumName<E>& n : names)
      if (*s == n.name) return n.value;
    std::string expected;
    for (size_t i = 0; i < K; ++i) expected += (i == 0 ? "'" : ", '") + std::string(names[i].name) + "'";
    FailAt(name, Tag() + " '" + name + "' must be one of " + expected + ", got '" + *s + "'");
  }

  // A path attribute: variables expanded, made absolute against the file's
  // directory, and (with check_files) the file must exist. Returns the raw
  // text (for the data) and the resolved path.
  std::optional<std::pair<std::string, std::string>> Path(const char* name);

  // Reports attributes that no call above asked for.
  void CheckAttributes() const;

  // Child elements, each of a tag in `allowed` (else a LoadError listing
  // them); text content other than whitespace is an error too.
  std::vector<Element> Children(std::initializer_list<const char*> allowed) const;
  // No children and no text allowed.
  void CheckEmpty() const { (void)Children({}); }

 private:
  const tinyxml2::XMLElement* element_;
  const FileContext* context_;
  std::vector<std::string> known_;
};

// The file's root element, which must be <root_tag>. Syntax errors are
// LoadErrors at tinyxml2's line.
const tinyxml2::XMLElement* ParseRoot(tinyxml2::XMLDocument* doc, std::string_view xml,
                                      const std::string& file, const char* root_tag);

std::string ReadTextFile(const std::string& path);  // LoadError(path, 0, ...) when unreadable
void WriteTextFile(const std::string& path, const std::string& text);  // std::runtime_error

}  // namespace reach::xml
