// ${name} variables and path resolution for scene files.
#include <filesystem>

#include "reach/scene/resources.h"
#include "reach/scene/scene_xml.h"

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

std::string ExpandVariables(std::string_view text,
                            const std::map<std::string, std::string>& variables,
                            const SourceLocation& where) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    if (text[i] != '$') {
      out += text[i++];
      continue;
    }
    if (i + 1 >= text.size() || text[i + 1] != '{')
      ThrowAt(where, "a '$' must start a variable as in ${name} (in '" + std::string(text) + "')");
    const size_t close = text.find('}', i + 2);
    if (close == std::string_view::npos)
      ThrowAt(where, "unterminated ${ in '" + std::string(text) + "'; expected '}'");
    const std::string name(text.substr(i + 2, close - i - 2));
    const auto it = variables.find(name);
    if (it == variables.end()) {
      std::string known;
      for (const auto& [k, value] : variables) known += (known.empty() ? "" : ", ") + k;
      ThrowAt(where, "unknown variable ${" + name + "}; defined: " + known);
    }
    out += it->second;
    i = close + 1;
  }
  return out;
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
