// PLY files read as their header says, before assimp reads them: assimp's
// parser loops for ever on a malformed property line, and its triangulation
// aborts the process (an ai_assert that Debian's build keeps) on a face of
// no vertices, ASCII or binary. Each is a LoadError instead.
#pragma once

#include <string>
#include <string_view>

namespace reach::ply {

// Whether `bytes` start as assimp takes a PLY: "ply" in any case (a binary
// STL whose header starts so is read as a PLY too, and refused).
bool LooksLikePly(std::string_view bytes);

// The whole file `bytes`: a header of well-formed lines ending in
// end_header within its first 64 KiB, then every element instance with
// each of its properties (ASCII: one instance a line, numbers only), list
// counts that are counts, and no face of zero vertices. LoadError of file
// `path` otherwise, at the header's or the ASCII body's line (binary: line
// 0, the message gives the byte offset).
void CheckPly(std::string_view bytes, const std::string& path);

}  // namespace reach::ply
