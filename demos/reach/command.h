// A subcommand of the `reach` program (`reach ik`, later `reach run`, ...).
// main.cc lists them; each lives in its own <name>_command.cc.
#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace reach::cli {

// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // could not finish (I/O error)
inline constexpr int kExitUsage = 2;    // bad option, malformed header, ...

// Runs a command on the arguments after its name, reading `in` and writing
// results to `out` and diagnostics to `err`. Returns the exit code.
using CommandFunction = int (*)(std::span<const std::string_view> args, std::istream& in,
                                std::ostream& out, std::ostream& err);

struct Command {
  std::string_view name;     // as typed: "ik"
  std::string_view summary;  // one line for `reach --help`
  CommandFunction run = nullptr;
};

}  // namespace reach::cli
