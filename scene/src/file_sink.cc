#include "file_sink.h"

#include <filesystem>

namespace reach::sink {

void FileSink::Begin(const Scene&, int) {
  if (target_.attribute.empty()) return;
  const std::filesystem::path parent = std::filesystem::path(target_.path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw std::runtime_error(Label() + "cannot create the directory " + parent.string() + ": " + ec.message());
}

std::string FileSink::Label() const {
  return target_.attribute.empty() ? std::string() : "<output " + target_.attribute + "=\"" + target_.path + "\">: ";
}

std::string FileSink::PathOf(const std::string& name, int count) const {
  return CharacterPath(target_.path, name, count);
}

std::string FileSink::Shown(const std::string& path) const {
  return target_.attribute.empty() ? std::filesystem::path(path).filename().string() : path;
}

}  // namespace reach::sink
