// ${name} variables and path resolution for scene files.
#include <algorithm>
#include <filesystem>

#include "reach/scene/scene_limits.h"
#include "reach/scene/resources.h"
#include "reach/scene/scene_xml.h"
#include "xml_util.h"

namespace reach {

std::map<std::string, std::string> DefaultVariables(const std::string& file) {
  std::map<std::string, std::string> v;
  v["resources"] = ResourcesDir();
  v["assimp_models"] = AssimpModelsDir();
  std::filesystem::path dir = std::filesystem::path(file).parent_path();
  if (dir.empty()) dir = ".";
  v["scene_dir"] = std::filesystem::absolute(dir).lexically_normal().string();
  return v;
}

namespace xml {

std::string ExpandVariables(std::string_view text, const std::map<std::string, std::string>& variables,
                            const std::map<std::string, int>& depths, const SourceLocation& where,
                            int* depth) {
  std::string out;
  *depth = 0;
  auto quoted = [&] {
    return "'" + std::string(text.substr(0, 80)) + (text.size() > 80 ? "...'" : "'");
  };
  size_t i = 0;
  while (i < text.size()) {
    if (text[i] != '$') {
      out += text[i++];
    } else if (i + 1 < text.size() && text[i + 1] == '$') {
      out += '$';
      i += 2;
    } else {
      if (i + 1 >= text.size() || text[i + 1] != '{')
        ThrowAt(where, "a '$' must start a variable as in ${name}, or be doubled ($$) for a '$' (in " +
                           quoted() + ")");
      const size_t close = text.find('}', i + 2);
      if (close == std::string_view::npos)
        ThrowAt(where, "unterminated ${ in " + quoted() + "; expected '}'");
      const std::string name(text.substr(i + 2, close - i - 2));
      const auto it = variables.find(name);
      if (it == variables.end()) {
        std::string known;
        for (const auto& [k, value] : variables) {
          if (known.size() > 300) {
            known += ", ...";
            break;
          }
          known += (known.empty() ? "" : ", ") + k;
        }
        ThrowAt(where, "unknown variable ${" + name.substr(0, 80) + "}; defined: " + known);
      }
      const auto d = depths.find(name);
      *depth = std::max(*depth, 1 + (d == depths.end() ? 0 : d->second));
      if (out.size() + it->second.size() > kMaxExpandedLength) break;
      out += it->second;
      i = close + 1;
    }
    if (out.size() > kMaxExpandedLength) break;
  }
  if (out.size() > kMaxExpandedLength || i < text.size())
    ThrowAt(where, quoted() + " expands to more than " + std::to_string(kMaxExpandedLength) +
                       " characters (the longest path a file system takes)");
  return out;
}

}  // namespace xml

std::string ExpandVariables(std::string_view text,
                            const std::map<std::string, std::string>& variables,
                            const SourceLocation& where) {
  int depth = 0;
  return xml::ExpandVariables(text, variables, {}, where, &depth);
}

std::string ResolvePath(const std::string& path, const std::string& relative_to_file) {
  std::filesystem::path p(path);
  if (p.is_relative()) {
    std::filesystem::path dir = std::filesystem::path(relative_to_file).parent_path();
    p = dir / p;
  }
  return std::filesystem::absolute(p).lexically_normal().string();
}

}  // namespace reach
