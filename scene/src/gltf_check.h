// glTF and GLB files checked and completed before assimp reads them.
//
// GLB chunks: assimp's reader allocates what a GLB header's JSON and BIN
// chunks declare before reading them (gigabytes for a flipped bit), so
// their lengths are held against the file's size.
//
// Skins: a skin without
// `inverseBindMatrices` means identity matrices (the glTF 2.0 specification), but
// assimp's glTF 2 reader dereferences a null pointer for it (a crash), and
// reads past the matrices of an accessor holding fewer than the skin's
// joints. The first is completed, the second is a LoadError.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace reach::gltf {

// The file `bytes`, a glTF (JSON) or, with `binary`, a GLB (1 or 2) whose
// chunk lengths are first checked (LoadError of `path` at line 0 naming the
// chunk, its length and the bytes the file has for it), with every skin
// that has no `inverseBindMatrices` (or one that is not an accessor index)
// given an accessor of identity matrices: a data: URI buffer of
// max(1, joints) float MAT4s, its buffer view and accessor, appended to
// the file's lists. Empty when no skin needs it, or when the bytes are not
// a JSON object or a GLB 2 with a JSON chunk (assimp then refuses them).
// LoadError of `path` at line 0 for a skin that cannot be completed (the
// file's "accessors", "bufferViews" or "buffers" is not a list) or whose
// matrices are not a MAT4 float accessor of at least its joint count, the
// message naming the skin by index (and name).
std::optional<std::string> CompleteSkins(std::string_view bytes, bool binary, const std::string& path);

}  // namespace reach::gltf
