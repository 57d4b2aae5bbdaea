// `setplay`: the command-line face of the editor. Each subcommand lives in cmd_*.cpp.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <new>

#include "command.hpp"
#include "io.hpp"

namespace setplay::cli {
std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}
}  // namespace setplay::cli

namespace {

int run_command_line(int argc, char** argv) {
  using namespace setplay::cli;
  auto& commands = command_registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const Command& a, const Command& b) { return a.order < b.order; });
  // The summary names every command, from the registry, so it cannot fall behind.
  std::string summary = "setplay: design RoboCup Setplays (";
  for (std::size_t i = 0; i < commands.size(); ++i)
    summary += (i == 0 ? "" : i + 1 == commands.size() ? " and " : ", ") + commands[i].name;
  summary += ")";
  CLI::App app{summary, "setplay"};
  app.set_version_flag("--version", std::string("setplay ") + SETPLAY_VERSION);
  app.require_subcommand(0, 1);
  app.fallthrough(false);

  std::function<int()> run;
  // When the first argument names a command, only that one defines its options: the
  // others' (eleven commands, their validators and help texts) were a good part of a
  // small check's start-up. Help, version and anything else see every command.
  const auto named = [&](const Command& command) { return argc > 1 && command.name == argv[1]; };
  const bool only_named = std::any_of(commands.begin(), commands.end(), named);
  for (auto& command : commands) {
    if (only_named && !named(command)) continue;
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    sub->set_version_flag("--version", std::string("setplay ") + SETPLAY_VERSION);
    auto action = std::make_shared<std::function<int()>>(command.define(*sub));
    sub->callback([action, &run] { run = *action; });
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_usage;
  }
  if (!run) {
    std::cout << app.help();
    return argc > 1 ? exit_usage : exit_ok;
  }
  return run();
}

// Running out of memory (a hostile file under `ulimit -v`, say) is a finding about the
// machine, not a crash: one line and exit 1. write(2), not a stream: nothing is allocated.
[[noreturn]] void out_of_memory() {
  static const char message[] = "setplay: out of memory; the output above is incomplete\n";
  std::cout.clear();  // stdout's error state aside, what it holds must still go first
  std::cout.flush();
  [[maybe_unused]] const auto written = ::write(2, message, sizeof message - 1);
  std::_Exit(setplay::cli::exit_findings);
}

}  // namespace

// Every command's output goes through stdout; it counts only once it is flushed.
int main(int argc, char** argv) {
  // A std::bad_alloc that meets a noexcept frame never reaches the catch below.
  std::set_terminate([] {
    if (const std::exception_ptr failure = std::current_exception()) {
      try {
        std::rethrow_exception(failure);
      } catch (const std::bad_alloc&) {
        out_of_memory();
      } catch (...) {
      }
    }
    std::abort();
  });
  int status = 0;
  try {
    status = run_command_line(argc, argv);
  } catch (const std::bad_alloc&) {
    out_of_memory();
  }
  return setplay::cli::flush_stdout() ? status : setplay::cli::exit_findings;
}
