// The table of export formats, from file_formats.def.
#include <array>
#include <cstring>

#include "reach/scene/recorder.h"

namespace reach {

#define REACH_FILE_FORMAT(format) extern const FileFormat format;
#include "file_formats.def"
#undef REACH_FILE_FORMAT

namespace {

#define REACH_FILE_FORMAT(format) &format,
constexpr std::array kFormats = {
#include "file_formats.def"
};
#undef REACH_FILE_FORMAT

}  // namespace

std::span<const FileFormat* const> FileFormats() { return kFormats; }

const FileFormat* FindFileFormat(std::string_view name) {
  for (const FileFormat* f : kFormats)
    if (name == f->name) return f;
  return nullptr;
}

}  // namespace reach
