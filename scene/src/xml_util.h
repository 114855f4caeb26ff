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
  std::map<std::string, int> variable_depths;  // the file's own variables' (ExpandVariables)
  bool check_files = true;
};

// A value's range: finite ends, each inclusive or exclusive, and the unit
// the message gives with it (scene_limits.h has the limits).
struct Bound {
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  const char* unit = "";  // "m", "s", "degrees", ...; empty: none
  static Bound Closed(double lo, double hi, const char* unit = "") { return {lo, hi, false, false, unit}; }
  static Bound OpenClosed(double lo, double hi, const char* unit = "") { return {lo, hi, true, false, unit}; }
  static Bound Open(double lo, double hi, const char* unit = "") { return {lo, hi, true, true, unit}; }
  static Bound Symmetric(double max, const char* unit = "") { return Closed(-max, max, unit); }
  bool Contains(double v) const;  // false for NaN and infinities
  std::string Describe() const;   // "in (0, 100000] m"
};

// Shortest decimal text that reads back to the same double.
std::string FormatNumber(double v);
// For people: whole numbers in full (100000 rather than 1e+05), others as
// FormatNumber.
std::string FormatReadable(double v);
std::string FormatNumbers(std::span<const double> values);
template <int N>
std::string FormatVector(const Eigen::Matrix<double, N, 1>& v) {
  return FormatNumbers(std::span<const double>(v.data(), static_cast<size_t>(N)));
}

// Strict parsing: the whole text is one number (surrounding spaces allowed).
// Text beyond the range of a double reads as +-inf (or 0 when too small),
// and "nan" and "inf" as themselves: a Bound rejects them with its range.
// Numbers are separated by spaces or commas.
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

  std::optional<double> Number(const char* name, const Bound& bound);
  double RequireNumber(const char* name, const Bound& bound);
  std::optional<int> Integer(const char* name, int lo, int hi);
  std::optional<bool> Bool(const char* name);
  // Exactly `count` numbers, each within `bound`.
  std::optional<std::vector<double>> Numbers(const char* name, int count, const Bound& bound);
  // Any positive multiple of `multiple` numbers, each within `bound`.
  std::optional<std::vector<double>> NumberList(const char* name, int multiple, const Bound& bound);
  template <int N>
  std::optional<Eigen::Matrix<double, N, 1>> Vector(const char* name, const Bound& bound) {
    std::optional<std::vector<double>> v = Numbers(name, N, bound);
    if (!v) return std::nullopt;
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = (*v)[static_cast<size_t>(i)];
    return out;
  }
  template <int N>
  Eigen::Matrix<double, N, 1> RequireVector(const char* name, const Bound& bound) {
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

// Scene and behavior text as tinyxml2 reads it: UTF-8 (a BOM dropped) or
// UTF-16 with a BOM or starting with '<' (converted), line ends LF (CRLF
// and CR-only files too, so that lines count right). LoadError, naming the
// encoding, for UTF-32, malformed UTF-16 and text with NUL bytes.
struct DecodedText {
  std::string text;
  std::string encoding;  // "UTF-8", "UTF-16LE", "UTF-16BE"
};
DecodedText DecodeText(std::string_view bytes, const std::string& file);

// The file's root element, which must be <root_tag>, and the only element
// at the top. Syntax errors are LoadErrors at tinyxml2's line, naming the
// encoding when it is not UTF-8.
const tinyxml2::XMLElement* ParseRoot(tinyxml2::XMLDocument* doc, const DecodedText& xml,
                                      const std::string& file, const char* root_tag);

// Why `path` cannot be read as a file: "no such file", "is a directory",
// "is not a regular file (a device, FIFO or socket)"; empty when it is a
// regular file.
std::string FileProblem(const std::string& path);

// The file's bytes; LoadError(path, 0, ...) saying why when it cannot be
// read (FileProblem, the system's error, larger than `max_bytes`).
std::string ReadTextFile(const std::string& path, size_t max_bytes);
void WriteTextFile(const std::string& path, const std::string& text);  // std::runtime_error

// ${name} expansion (scene_xml.h ExpandVariables) that also reports the
// depth of the value: 1 + the deepest variable it uses (`depths`: each
// variable's; those not in it count 0).
std::string ExpandVariables(std::string_view text, const std::map<std::string, std::string>& variables,
                            const std::map<std::string, int>& depths, const SourceLocation& where,
                            int* depth);

}  // namespace reach::xml
