// Reading and writing scene and behavior XML (docs/scene_format.md). Reading
// checks everything that can be checked without the assets: unknown
// elements and attributes, types, ranges, duplicates, references between
// elements, unknown variables and files that do not exist. Each failure is a
// LoadError at the offending line. Joint names are checked against the
// skeletons by LoadScene (scene.h).
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "reach/scene/behavior_desc.h"
#include "reach/scene/scene_desc.h"

namespace reach {

// Variables for ${name} in paths. Predefined (and overridable here):
//   resources      the shipped resources (ResourcesDir(), resources.h)
//   assimp_models  the assimp-testmodels package (AssimpModelsDir())
//   scene_dir      the directory of the file being read
// A relative path (after expansion) is relative to the file's directory.
struct XmlReadOptions {
  std::map<std::string, std::string> variables;
  bool check_files = true;  // LoadError for referenced files that do not exist
  // Wall time BuildScene may take, s; 0: no limit. Checked before each
  // character and each asset import (an import itself is not interrupted):
  // past it, a LoadError at that element saying how far the load got. A
  // scene's own content loads fast within scene_limits.h; this bounds what
  // the files it names cost (assimp reads some formats for seconds).
  double max_load_seconds = 0;
};

// The predefined variables for a file at `file` (scene_dir from its path).
std::map<std::string, std::string> DefaultVariables(const std::string& file);

// Expands ${name} in `text` with `variables`; "$$" is a '$'. An unknown
// name, a lone '$', or a result longer than kMaxExpandedLength
// (scene_limits.h) is a LoadError at `where`.
std::string ExpandVariables(std::string_view text,
                            const std::map<std::string, std::string>& variables,
                            const SourceLocation& where);

// `path` made absolute against the directory of `relative_to_file` (when
// relative), normalized lexically.
std::string ResolvePath(const std::string& path, const std::string& relative_to_file);

SceneDesc ReadSceneFile(const std::string& path, const XmlReadOptions& options = {});
// `file` names the text in messages and is the base of relative paths.
SceneDesc ReadScene(std::string_view xml, const std::string& file,
                    const XmlReadOptions& options = {});

BehaviorDesc ReadBehaviorFile(const std::string& path, const XmlReadOptions& options = {});
BehaviorDesc ReadBehavior(std::string_view xml, const std::string& file,
                          const XmlReadOptions& options = {});

// Writing: numbers in their shortest form that reads back to the same
// double, so that read(write(x)) == x. Throws std::runtime_error when the
// file cannot be written.
std::string WriteScene(const SceneDesc& scene);
void SaveScene(const SceneDesc& scene, const std::string& path);
std::string WriteBehavior(const BehaviorDesc& behavior);
void SaveBehavior(const BehaviorDesc& behavior, const std::string& path);

}  // namespace reach
