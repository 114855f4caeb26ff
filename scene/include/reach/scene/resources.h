// Where the module's data files are at run time, so that an installed
// program or library needs no source tree.
#pragma once

#include <string>

namespace reach {

// The shipped resources (behaviors, scenes, meshes, goals), first found of:
//   $REACH_RESOURCES_DIR, when set and not empty (taken as it is);
//   share/reachik/resources of the installation this program belongs to
//     (<prefix>/bin/.. ), or this library when it is a shared one;
//   the source tree's resources/ of the build this was compiled in.
// When none exists: where the installation would have it, so that a
// missing file's message says where it was looked for.
std::string ResourcesDir();

// The assimp-testmodels package (the default character, the CMU BVH):
// $REACH_ASSIMP_MODELS_DIR when set and not empty, else Debian's
// /usr/share/assimp/models.
std::string AssimpModelsDir();

}  // namespace reach
