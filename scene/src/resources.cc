#include "reach/scene/resources.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace reach {
namespace {

namespace fs = std::filesystem;

std::string FromEnvironment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::string(value) : std::string();
}

// The directory of the running program, or empty.
fs::path ProgramDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// The directory of the file holding this code: the shared library, or the
// program when it is linked in statically.
fs::path LibraryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&ResourcesDir), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const fs::path file = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : file.parent_path();
}

bool IsDirectory(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

}  // namespace

std::string ResourcesDir() {
  const std::string env = FromEnvironment("REACH_RESOURCES_DIR");
  if (!env.empty()) return env;
  const fs::path program = ProgramDir();
  const fs::path installed = (program / REACH_BIN_TO_RESOURCES).lexically_normal();
  if (!program.empty() && IsDirectory(installed)) return installed.string();
  const fs::path library = LibraryDir();
  const fs::path beside_library = (library / REACH_LIB_TO_RESOURCES).lexically_normal();
  if (!library.empty() && IsDirectory(beside_library)) return beside_library.string();
  if (IsDirectory(REACH_BUILD_TREE_RESOURCES)) return REACH_BUILD_TREE_RESOURCES;
  return installed.string();
}

std::string AssimpModelsDir() {
  const std::string env = FromEnvironment("REACH_ASSIMP_MODELS_DIR");
  return env.empty() ? std::string("/usr/share/assimp/models") : env;
}

}  // namespace reach
