// setplay check FILE...: syntax and reference checks with located diagnostics.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "setplay/core/json.hpp"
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

// A folder stands for the `.setplay` files directly in it, in name order (a library
// folder: `setplay check --target fcportugal setplays/`).
std::vector<std::string> expand_folders(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code error;
    if (path == "-" || !std::filesystem::is_directory(path, error)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> inside;
    for (const auto& entry : std::filesystem::directory_iterator(path, error))
      if (entry.path().extension() == ".setplay" && entry.is_regular_file(error)) inside.push_back(entry.path().string());
    std::sort(inside.begin(), inside.end());
    if (inside.empty()) files.push_back(path);  // read_input says what it is
    files.insert(files.end(), inside.begin(), inside.end());
  }
  return files;
}

int run_check(const CheckOptions& options) {
  int errors = 0, warnings = 0;
  bool unreadable = false;
  nlohmann::json report = {{"files", nlohmann::json::array()}};
  std::unique_ptr<SourceFile> previous;  // freed while the next file is read
  const Target target = *find_target(options.target);
  for (const auto& path : expand_folders(options.files)) {
    const std::optional<ProfileChoice> given = given_profile(path, options.profile);
    const FieldProfile* given_field = given ? find_profile(given->name) : nullptr;
    // fcportugal's comment finding lies between setplays and counts all of them: that
    // check takes the whole model.
    const bool streamed = target == Target::none && (!given || given_field != nullptr);
    std::optional<SourceText> bytes;  // streamed: the text only
    std::optional<SourceFile> file;   // else the text and its model
    if (streamed) bytes = load_text(path, std::cerr);
    else file = load_source(path, std::cerr);
    if (!bytes && !file) {
      unreadable = true;
      continue;
    }
    const std::string& name = bytes ? bytes->name : file->name;
    const std::string_view text = bytes ? bytes->text() : std::string_view(file->text);
    // The validator's findings are written as each setplay's batch comes, merged with the
    // parser's in source order (the parser's first at one place): a large file's findings
    // are never all held.
    const bool as_json = options.format == "json";
    std::optional<SourceMap> json_source;
    std::optional<DiagnosticWriter> writer;
    nlohmann::json entries = nlohmann::json::array();
    if (as_json) json_source.emplace(text);
    else writer.emplace(std::cout, name, text);
    FindingCap cap;  // every finding counts; the first kMaxFindingsShown are written
    const auto write = [&](const Diagnostic& d) {
      if (as_json) entries.push_back(to_json(d, *json_source));
      else writer->add(d);
    };
    const FindingEmitter emit = [&](const Diagnostic& d) {
      (d.severity == Severity::error ? errors : warnings)++;
      if (cap.admit(d)) write(d);
    };
    if (streamed) {
      check_each(text, given_field, emit);
    } else {
      Diagnostics syntax = std::move(file->parsed.diagnostics);  // in source order
      apply_target(syntax, target);
      std::size_t next_syntax = 0;
      const std::string profile =
          given ? given->name : std::string(infer_profile(file->parsed.document).name);
      const std::optional<Vec2> ball = target == Target::none ? std::nullopt : scenario_ball(path);
      validate(file->parsed.document, {.profile = profile, .target = target, .ball = ball}, [&](Diagnostics& batch) {
        for (const Diagnostic& d : batch) {
          while (next_syntax < syntax.size() && syntax[next_syntax].span.begin <= d.span.begin)
            emit(syntax[next_syntax++]);
          emit(d);
        }
      });
      while (next_syntax < syntax.size()) emit(syntax[next_syntax++]);
    }
    if (auto more = cap.summary(static_cast<std::uint32_t>(text.size()))) write(*more);
    writer.reset();  // written before the next file's
    if (as_json) report["files"].push_back({{"file", name}, {"diagnostics", std::move(entries)}});
    if (file) previous = std::make_unique<SourceFile>(std::move(*file));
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
      app.add_option("files", options->files,
                     "setplay files ('-' reads stdin; a folder: the .setplay files in it)")
          ->required();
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
