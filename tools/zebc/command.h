// The zebc subcommands. Each lives in its own file (cmd_*.cpp) and registers
// itself with a static `CommandRegistration`, so adding a subcommand touches
// no other file.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace zebc::driver {

// Exit codes shared by every subcommand (docs/architecture.md, "Exit codes").
inline constexpr int kExitOk = 0;
inline constexpr int kExitInputErrors = 1;
inline constexpr int kExitUsage = 2;  // usage or I/O failure

using CommandFn = std::function<int(std::span<const std::string> args)>;

struct Command {
  std::string name;
  std::string summary;
  CommandFn run;
};

// All registered commands, sorted by name.
const std::vector<Command>& commands();

struct CommandRegistration {
  CommandRegistration(std::string name, std::string summary, CommandFn run);
};

}  // namespace zebc::driver
