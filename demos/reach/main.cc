// `reach <command> [options]`: the ReachIK command-line program. Each command
// is a Command (command.h) in its own file; add new ones to kCommands.
#include <array>
#include <iostream>
#include <span>
#include <string_view>
#include <vector>

#include "command.h"
#include "ik_command.h"
#ifdef REACH_WITH_RENDER
#include "inspect_command.h"
#include "run_command.h"
#include "swing_plane_command.h"
#endif

namespace reach::cli {
namespace {

constexpr std::array kCommands = {
#ifdef REACH_WITH_RENDER
    Command{"run", "play and render a scene: video, report, frames, summary (default scene)",
            &RunRun},
    Command{"swing-plane", "a behavior's swing plane beside the posture it gives (Figure 8)",
            &RunSwingPlane},
    Command{"figure10", "the paper's Figure 10: three behaviors reaching the same targets",
            &RunFigure10},
    Command{"figure11", "the paper's Figure 11: collision-avoiding reach around the body",
            &RunFigure11},
    Command{"two-arms", "both hands reaching at once around a table", &RunTwoArms},
    Command{"inspect", "an asset's rig as ReachIK sees it: tree, scale, limbs, roles, stance, XML",
            &RunInspect},
#endif
    Command{"ik", "solve limb IK goals read as CSV on stdin (reach ik --help)", &RunIk},
};

void PrintUsage(std::ostream& out) {
  out << "usage: reach <command> [options]\n"
         "       reach <command> --help\n\n"
         "Commands:\n";
  for (const Command& command : kCommands) {
    out << "  " << command.name;
    for (size_t i = command.name.size(); i < 13; ++i) out << ' ';
    out << command.summary << '\n';
  }
}

int Main(std::span<const std::string_view> args) {
  if (args.empty()) {
    PrintUsage(std::cerr);
    return kExitUsage;
  }
  const std::string_view name = args.front();
  if (name == "-h" || name == "--help" || name == "help") {
    PrintUsage(std::cout);
    return std::cout.flush() ? kExitOk : kExitFailure;
  }
  for (const Command& command : kCommands) {
    if (command.name == name) return command.run(args.subspan(1), std::cin, std::cout, std::cerr);
  }
  std::cerr << "reach: unknown command '" << name << "'\n";
  PrintUsage(std::cerr);
  return kExitUsage;
}

}  // namespace
}  // namespace reach::cli

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  return reach::cli::Main(args);
}
