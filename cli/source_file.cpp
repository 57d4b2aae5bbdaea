#include "source_file.hpp"

#include <algorithm>
#include <ostream>

#include "io.hpp"

namespace setplay::cli {

std::optional<SourceFile> load_source(const std::string& path, std::ostream& errors) {
  std::string error;
  auto text = read_input(path, error);
  if (!text) {
    errors << "setplay: " << error << '\n';
    return std::nullopt;
  }
  SourceFile file{display_name(path), std::move(*text), {}};
  file.parsed = parse(file.text);
  return file;
}

void print_diagnostics(std::ostream& out, const std::string& name, const std::string& text,
                       Diagnostics diagnostics) {
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.span.begin < b.span.begin; });
  const SourceMap source(text);
  for (const auto& diagnostic : diagnostics) out << format_diagnostic(diagnostic, name, source) << '\n';
}

CLI::Option* add_profile_option(CLI::App& app, std::string& profile) {
  std::vector<std::string> names;
  for (const auto& known : field_profiles()) names.emplace_back(known.name);
  return app.add_option("--profile", profile, "field profile for named regions and geometry")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
}

}  // namespace setplay::cli
