// setplay export --to fcportugal FILE: the text a target program loads, or located
// errors that say what it cannot express and how to rewrite it.
#include <iostream>

#include "command.hpp"
#include "io.hpp"
#include "source_file.hpp"

namespace setplay::cli {
namespace {

struct ExportOptions {
  std::string file;
  std::string to = "fcportugal";
  std::string output;
  std::string profile;  // empty: choose_profile()
};

int run_export(const ExportOptions& options) {
  auto file = load_source(options.file, std::cerr);
  if (!file) return exit_findings;
  Diagnostics parse_errors;
  for (const Diagnostic& d : file->parsed.diagnostics)
    if (d.severity == Severity::error) parse_errors.push_back(d);
  if (!parse_errors.empty()) {
    print_diagnostics(std::cerr, file->name, file->text, parse_errors);
    return exit_findings;
  }
  const Target target = *find_target(options.to);
  const ProfileChoice profile = choose_profile(*file, options.file, options.profile);
  // `--profile P` exports the plays of P; otherwise a file mixing profiles is refused.
  const ExportResult exported = export_document(file->parsed.document,
                                                {.target = target,
                                                 .profile = profile.name,
                                                 .only_profile = profile.source == "option",
                                                 .ball = scenario_ball(options.file)});
  // Refusals and rewrites are about the input, so they are located in it.
  print_diagnostics(std::cerr, file->name, file->text, exported.diagnostics);
  if (!exported.ok()) {
    std::cerr << "setplay export: " << file->name << " cannot be exported for " << options.to
              << "; nothing written\n";
    return exit_findings;
  }
  return write_output(options.output, exported.text, "export") ? exit_ok : exit_findings;
}

const CommandRegistration registration{{
    "export", "write a setplay file that the FC Portugal library and SPlanner load", 25,
    [](CLI::App& app) {
      auto options = std::make_shared<ExportOptions>();
      app.add_option("--to", options->to, "the program that will load the file")
          ->check(CLI::IsMember({"fcportugal"}))
          ->capture_default_str();
      app.add_option("-o,--output", options->output, "write here instead of stdout (atomically)");
      add_profile_option(app, options->profile);
      app.add_option("file", options->file, "setplay file ('-' reads stdin)")->required();
      app.footer(
          "Drops ';' comments, gives every setplay a unique :id and writes the spelling the\n"
          "library reads. Refuses, with located errors, what the library cannot express and\n"
          "what kills its agent; warns of what its agent plays otherwise than meant. A file\n"
          "mixing profiles is refused; --profile P writes the plays of P and names the rest.\n"
          "Exit status: 0 written, 1 refused or invalid input, 2 usage.");
      return [options] { return run_export(*options); };
    }}};

}  // namespace
}  // namespace setplay::cli
