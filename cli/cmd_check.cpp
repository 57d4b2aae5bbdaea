// setplay check FILE...: syntax and reference checks with located diagnostics.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "setplay/json.hpp"
#include "setplay/support/memory.hpp"
#include "source_file.hpp"

namespace setplay::cli {
namespace {

struct CheckOptions {
  std::vector<std::string> files;
  std::string profile;  // empty: choose_profile()
  std::string format = "text";
  std::string target = "none";
};

int run_check(const CheckOptions& options) {
  int errors = 0, warnings = 0;
  bool unreadable = false;
  nlohmann::json report = {{"files", nlohmann::json::array()}};
  std::unique_ptr<SourceFile> previous;  // freed while the next file is read
  for (const auto& path : options.files) {
    auto file = load_source(path, std::cerr);
    if (!file) {
      unreadable = true;
      continue;
    }
    const Target target = *find_target(options.target);
    Diagnostics diagnostics = std::move(file->parsed.diagnostics);
    apply_target(diagnostics, target);
    Diagnostics findings =
        validate(file->parsed.document,
                 {.profile = choose_profile(*file, path, options.profile).name, .target = target});
    diagnostics.insert(diagnostics.end(), std::make_move_iterator(findings.begin()),
                       std::make_move_iterator(findings.end()));
    for (const auto& d : diagnostics) (d.severity == Severity::error ? errors : warnings)++;
    if (options.format == "json") {
      const SourceMap source(file->text);
      nlohmann::json entries = nlohmann::json::array();
      for (const auto& d : diagnostics) entries.push_back(to_json(d, source));
      report["files"].push_back({{"file", file->name}, {"diagnostics", entries}});
    } else {
      print_diagnostics(std::cout, file->name, file->text, std::move(diagnostics));
    }
    previous = std::make_unique<SourceFile>(std::move(*file));
  }
  // The last model goes with the process: freeing it node by node costs as much as a
  // tenth of the whole check of a large file.
  if (previous) support::keep_until_exit(std::move(previous));
  if (options.format == "json") {
    report["errors"] = errors;
    report["warnings"] = warnings;
    std::cout << report.dump(2) << '\n';
  } else if (errors + warnings > 0) {
    std::cout.flush();  // the findings come before their count, also when both go to one terminal
    std::cerr << errors << " error(s), " << warnings << " warning(s)\n";
  }
  return errors > 0 || unreadable ? exit_findings : exit_ok;
}

const CommandRegistration registration{{
    "check", "check setplay files: syntax, references, geometry", 10,
    [](CLI::App& app) {
      auto options = std::make_shared<CheckOptions>();
      app.add_option("files", options->files, "setplay files ('-' reads stdin)")->required();
      add_profile_option(app, options->profile);
      app.add_option("--format", options->format, "output format")
          ->check(CLI::IsMember({"text", "json"}))
          ->capture_default_str();
      app.add_option("--target", options->target,
                     "also report, as errors, what this program refuses to load")
          ->check(CLI::IsMember({"none", "fcportugal"}))
          ->capture_default_str();
      app.footer("Exit status: 0 clean or warnings only, 1 errors, 2 usage.");
      return [options] { return run_check(*options); };
    }}};

}  // namespace
}  // namespace setplay::cli
