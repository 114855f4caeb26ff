// `reach inspect ASSET`: what ReachIK makes of an asset's rig (the skeleton
// tree, the scale, up and forward guess, the limbs and roles guessed and
// why, where behaviors' values go, the stance, and the <limb>/<alias> XML
// to fix a wrong guess). Exit codes: 0 printed; 1 the file cannot be
// imported as a character (the message says why); 2 a bad option.
#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace reach::cli {

int RunInspect(std::span<const std::string_view> args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace reach::cli
