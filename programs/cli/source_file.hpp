// A setplay file as the subcommands see it: its name, its text, what parsing found.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "io.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::cli {

struct SourceFile {
  std::string name;  // as diagnostics show it
  std::string text;
  ParseResult parsed;
};

// Reads and parses `path` ("-" for stdin). On a read failure prints why and returns nullopt.
std::optional<SourceFile> load_source(const std::string& path, std::ostream& errors);

// A file's bytes only, for `check`, which parses a setplay at a time.
struct SourceText {
  std::string name;  // as diagnostics show it
  InputBytes bytes;
  std::string_view text() const { return bytes.view(); }
};
std::optional<SourceText> load_text(const std::string& path, std::ostream& errors);

// Prints each diagnostic as FILE:LINE:COL: severity: message [code], in source order.
void print_diagnostics(std::ostream& out, const std::string& name, const std::string& text,
                       const Diagnostics& diagnostics);

// Writes diagnostics as they come, in the order given, in large pieces: a generated 5 MB
// file has 33,000 findings, and writing them line by line cost a fifth of a check.
class DiagnosticWriter {
 public:
  DiagnosticWriter(std::ostream& out, std::string name, std::string_view text);
  ~DiagnosticWriter();  // writes what is left
  DiagnosticWriter(const DiagnosticWriter&) = delete;
  DiagnosticWriter& operator=(const DiagnosticWriter&) = delete;
  void add(const Diagnostic& diagnostic);

 private:
  void flush();
  std::ostream& out_;
  std::string name_;
  SourceMap source_;
  std::uint32_t line_hint_ = 0;  // the line of the last finding written
  std::string report_;  // written out every 1 MiB: 4 M findings must not become 1 GB of text
};

// The setplay a command works on: the file's only one, or the one named by `name`.
// Otherwise prints why and returns nullptr with `status` set (exit_usage when the file
// holds several and none was named).
const Setplay* choose_setplay(const SourceFile& file, const std::string& name, int& status,
                              std::ostream& errors);

// Adds `--profile` limited to the names in core's profile table; empty means "choose".
CLI::Option* add_profile_option(CLI::App& app, std::string& profile);

// The profile a command uses for a file, and why (docs/profiles.md): `--profile` when
// given; else the "profile" of the scenario beside the file (NAME.scenario.json); else
// the one its coordinates fit (infer_profile).
struct ProfileChoice {
  std::string name;
  std::string source;  // "option", "scenario" or "coordinates"
};
ProfileChoice choose_profile(const SourceFile& file, const std::string& path, const std::string& option);
// The first two of those: nullopt when the coordinates decide.
std::optional<ProfileChoice> given_profile(const std::string& path, const std::string& option);
// The set piece's ball of the scenario beside the file, by the same rule (for the
// FC Portugal agent's rules L and O).
std::optional<Vec2> scenario_ball(const std::string& path);

}  // namespace setplay::cli
