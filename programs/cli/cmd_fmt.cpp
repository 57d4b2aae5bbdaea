// setplay fmt FILE...: print in the canonical form; -w rewrites, --check only tells.
#include <algorithm>
#include <iostream>

#include "command.hpp"
#include "io.hpp"
#include "source_file.hpp"

namespace setplay::cli {
namespace {

struct FormatOptions {
  std::vector<std::string> files;
  bool write = false;
  bool check = false;
  bool strict = false;
};

int run_format(const FormatOptions& options) {
  if (options.write && options.check) {
    std::cerr << "setplay fmt: -w and --check exclude each other\n";
    return exit_usage;
  }
  if (options.write && std::find(options.files.begin(), options.files.end(), "-") != options.files.end()) {
    std::cerr << "setplay fmt: -w cannot rewrite stdin\n";
    return exit_usage;
  }
  int status = exit_ok;
  for (const auto& path : options.files) {
    auto file = load_source(path, std::cerr);
    if (!file) {
      status = exit_findings;
      continue;
    }
    if (has_errors(file->parsed.diagnostics)) {
      // A file that does not parse is never rewritten: formatting it would lose text.
      print_diagnostics(std::cerr, file->name, file->text, file->parsed.diagnostics);
      status = exit_findings;
      continue;
    }
    const PrintOptions print_options{.keep_comments = !options.strict};
    const std::string formatted = print(file->parsed.document, print_options);
    if (!reads_back(file->parsed.document, formatted, print_options)) {
      // Never hand out text the next run could not read: that would lose the file.
      std::cerr << file->name << ": error: the formatted text would not read back as the same "
                                 "setplay; left unchanged (please report this as a bug)\n";
      status = exit_findings;
      continue;
    }
    if (options.check) {
      if (formatted != file->text) {
        std::cerr << file->name << ": not in canonical form\n";
        status = exit_findings;
      }
    } else if (options.write) {
      if (formatted != file->text) {
        if (const Result<void> written = write_file_atomically(path, formatted); !written) {
          std::cerr << "setplay fmt: " << written.error().message << '\n';
          status = exit_findings;
        }
      }
    } else {
      std::cout << formatted;
    }
  }
  return status;
}

const CommandRegistration registration{{
    "fmt", "print setplay files in the canonical form, comments kept (export writes what the FC Portugal library loads)", 20,
    [](CLI::App& app) {
      auto options = std::make_shared<FormatOptions>();
      app.add_option("files", options->files, "setplay files ('-' reads stdin)")->required();
      app.add_flag("-w,--write", options->write, "rewrite the files in place (atomically)");
      app.add_flag("--check", options->check, "exit 1 when a file is not in canonical form");
      app.add_flag("--strict", options->strict, "drop ';' comments, which the old library cannot read");
      app.footer("Exit status: 0 success, 1 parse errors or (with --check) unformatted files, 2 usage.");
      return [options] { return run_format(*options); };
    }}};

}  // namespace
}  // namespace setplay::cli
