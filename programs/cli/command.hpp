// Subcommands register themselves: each programs/cli/cmd_*.cpp defines one and adds it with a
// static CommandRegistration, so adding a command touches only its own file and its line
// in programs/cli/CMakeLists.txt (sources are listed, not globbed); `--help` lists it by itself.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace setplay::cli {

// Exit codes every command keeps: 0 success, 1 findings or failure, 2 usage.
inline constexpr int exit_ok = 0;
inline constexpr int exit_findings = 1;
inline constexpr int exit_usage = 2;

struct Command {
  std::string name;
  std::string description;
  int order = 100;  // position in --help
  // Adds options to `app` and returns the function that runs the command.
  std::function<std::function<int()>(CLI::App& app)> define;
};

std::vector<Command>& command_registry();

struct CommandRegistration {
  explicit CommandRegistration(Command command) {
    command_registry().push_back(std::move(command));
  }
};

}  // namespace setplay::cli
