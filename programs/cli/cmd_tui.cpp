// `setplay tui [FILE|DIR] [--ascii] [--profile P] [--semantics thesis|fcportugal]`: the full-screen terminal editor
// (docs/tui.md). The CLI lends it its reader, its atomic writer and its profile rule.
#include <iostream>

#include "command.hpp"
#include "io.hpp"
#include "source_file.hpp"
#include "setplay/tui/tui.hpp"

namespace setplay::cli {
namespace {

struct TuiArguments {
  std::string path = ".";
  bool ascii = false;
  std::string profile;
  std::string semantics = "thesis";
};

int run_tui_command(const TuiArguments& args) {
  tui::TuiOptions options;
  options.path = args.path;
  options.ascii = args.ascii;
  options.profile = args.profile;
  options.semantics = *exec::semantics_named(args.semantics);  // checked by the option
  options.read_file = [](const std::string& path) { return read_input(path); };
  options.write_atomically = [](const std::string& path, std::string_view text) {
    return write_file_atomically(path, text);
  };
  options.choose_profile = [](const ParseResult& parsed, const std::string& path, const std::string& option) {
    SourceFile file{display_name(path), {}, parsed};
    const ProfileChoice choice = choose_profile(file, path.empty() ? "-" : path, option);
    return tui::ProfileChoice{choice.name, choice.source};
  };
  return tui::run_tui(options, std::cerr);
}

const CommandRegistration registration{{
    "tui", "edit setplays in a full-screen terminal editor (a file, or a library folder)", 55,
    [](CLI::App& app) {
      auto args = std::make_shared<TuiArguments>();
      app.add_option("path", args->path, "a .setplay file, or a folder of them (library mode); default: .");
      app.add_flag("--ascii", args->ascii, "draw with ASCII only (also when the locale is not UTF-8)");
      add_profile_option(app, args->profile);
      app.add_option("--semantics", args->semantics,
                     "how the preview's robots judge the world: thesis or fcportugal (docs/preview.md)")
          ->check(CLI::IsMember(exec::semantics_names()))
          ->capture_default_str();
      app.footer("Keys: ? in the editor shows them all (docs/tui.md). NO_COLOR turns colours off.\n"
                 "Exit status: 0 after quitting, 1 when the path cannot be opened or there is no terminal.");
      return [args] { return run_tui_command(*args); };
    }}};

}  // namespace
}  // namespace setplay::cli
