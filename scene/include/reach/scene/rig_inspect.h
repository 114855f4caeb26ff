// What the scene layer makes of an asset's rig, as `reach inspect ASSET`
// prints it: the file's joints, meshes and animation; its size and the
// scale and up axis that would make it a standing human in metres; the
// skeleton tree with the limbs and roles guessed and why; where behaviors'
// spine, neck and clavicle values go (retarget.h); how the rest pose and
// the first frame stand and what the default initial posture does with
// them (stance.h); and the <limb> and <alias> XML that fixes a wrong guess.
#pragma once

#include <string>

#include <Eigen/Core>

#include "reach/scene/scene_desc.h"

namespace reach {

struct RigInspectOptions {
  double scale = 1;                                    // file units to m, as <character scale>
  UpAxis up = UpAxis::kY;                              // as <character up>
  Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();  // as <character forward>
};

// The report, lines of text. Throws LoadError when the file cannot be
// imported as a character (ImportCharacter's message, with its hint).
std::string InspectRig(const std::string& path, const RigInspectOptions& options = {});

}  // namespace reach
