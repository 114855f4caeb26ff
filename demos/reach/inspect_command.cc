#include "inspect_command.h"

#include <ostream>
#include <string>

#include "command.h"
#include "options.h"
#include "reach/scene/load_error.h"
#include "reach/scene/rig_inspect.h"

namespace reach::cli {
namespace {

constexpr std::string_view kUsage = R"(usage: reach inspect ASSET [options]

Prints what ReachIK makes of the rig in ASSET (glTF, FBX, Collada, .X, BVH,
... anything assimp reads): the skeleton tree with each bone's length; the
size, and the scale and up axis that make it a standing human in metres;
the forward direction its hips give; the limbs guessed from the joint
names and why (or what is missing); the roles behaviors name (pelvis,
spine, chest, clavicles, neck, head) and where behaviors' spine and neck
values go on this rig; how its rest pose and first frame stand and what the
default initial posture does with them; and the <limb> and <alias> XML to
paste into a scene's <character> to fix a wrong guess.

Options (as the scene's <character> attributes):
  --scale S          file units to metres (default 1)
  --up y|z           the file's up axis (default y)
  --forward X,Y,Z    the character's forward in model space (default 0,0,1)
  -h, --help         show this help

Exit status: 0 when the report was printed; 1 when the file cannot be
imported as a character (the message says what assimp found and why); 2 for
a bad option.
)";

bool ParseVector(std::string_view text, Eigen::Vector3d* v) {
  for (int k = 0; k < 3; ++k) {
    const size_t comma = text.find(',');
    if ((k < 2) != (comma != std::string_view::npos)) return false;
    if (!ParseFinite(text.substr(0, comma), &(*v)[k])) return false;
    text = k < 2 ? text.substr(comma + 1) : std::string_view();
  }
  return v->norm() > 0;
}

}  // namespace

int RunInspect(std::span<const std::string_view> args, std::istream&, std::ostream& out, std::ostream& err) {
  OptionReader r(args);
  std::string asset;
  RigInspectOptions options;
  bool help = false;
  while (r.Next()) {
    const std::string_view name = r.name();
    std::string_view v;
    if (r.positional()) {
      if (!asset.empty()) {
        r.Fail("unexpected argument '" + std::string(name) + "' (one asset)");
        break;
      }
      asset = name;
    } else if (name == "-h" || name == "--help") {
      if (!r.Flag()) break;
      help = true;
    } else if (name == "--scale") {
      if (!r.Value(&v)) break;
      if (!ParseFinite(v, &options.scale) || !(options.scale > 0)) {
        r.Fail("option --scale: '" + std::string(v) + "' is not a number > 0");
        break;
      }
    } else if (name == "--up") {
      if (!r.Value(&v)) break;
      if (v != "y" && v != "z") {
        r.Fail("option --up: '" + std::string(v) + "' is not y or z");
        break;
      }
      options.up = v == "y" ? UpAxis::kY : UpAxis::kZ;
    } else if (name == "--forward") {
      if (!r.Value(&v)) break;
      if (!ParseVector(v, &options.forward) || std::abs(options.forward.y()) > 1e-9) {
        r.Fail("option --forward: '" + std::string(v) + "' is not X,Y,Z with Y = 0 (a horizontal direction)");
        break;
      }
    } else {
      r.Fail("unknown option " + std::string(name));
      break;
    }
  }
  if (r.error().empty() && !help && asset.empty()) r.Fail("which asset? (reach inspect ASSET)");
  if (!r.error().empty()) {
    err << "reach inspect: " << r.error() << "\n(see reach inspect --help)\n";
    return kExitUsage;
  }
  if (help) {
    out << kUsage;
    return out.flush() ? kExitOk : kExitFailure;
  }
  try {
    out << InspectRig(asset, options);
  } catch (const LoadError& e) {
    err << "reach inspect: " << e.what() << '\n';
    return kExitFailure;
  }
  return out.flush() ? kExitOk : kExitFailure;
}

}  // namespace reach::cli
