// `setplay tui`: the full-screen terminal editor (docs/tui.md). The command supplies
// what belongs to the CLI (the atomic writer, the profile rule); this layer does the rest.
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "setplay/exec/semantics.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay/support/result.hpp"

namespace setplay::tui {

// The field a file is shown on, and what chose it (docs/profiles.md): "option",
// "scenario" or "coordinates".
struct ProfileChoice {
  std::string name;
  std::string source;
};

struct TuiOptions {
  std::string path;     // a .setplay file or a library folder
  bool ascii = false;   // --ascii; also when the locale is not UTF-8
  std::string profile;  // --profile
  exec::SemanticsKind semantics = exec::SemanticsKind::thesis;  // --semantics: the preview's
  std::function<Result<std::string>(const std::string& path)> read_file;
  std::function<Result<void>(const std::string& path, std::string_view text)> write_atomically;
  std::function<ProfileChoice(const ParseResult& parsed, const std::string& path, const std::string& option)>
      choose_profile;
};

// Runs the editor on the terminal until the user quits; 0 then. A path that cannot be
// opened, or no terminal, gives a message on `errors` and 1, before the screen changes.
int run_tui(const TuiOptions& options, std::ostream& errors);

}  // namespace setplay::tui
