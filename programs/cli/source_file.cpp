#include "source_file.hpp"

#include <algorithm>
#include <filesystem>
#include <ostream>

#include "command.hpp"
#include "io.hpp"
#include "setplay/preview/preview.hpp"
#include "setplay/support/memory.hpp"

namespace setplay::cli {

namespace {

// The text, a batch of tokens and the model in one huge-page heap: a 5 MB file is read
// and checked without thousands of page faults. Reserving is virtual; untouched pages
// cost nothing. A small file is not worth it: every huge page touched is 2 MiB the
// kernel zeroes.
void reserve_heap_for(const std::string& path) {
  std::error_code size_error;
  const std::uintmax_t size = path == "-" ? 0 : std::filesystem::file_size(path, size_error);
  if (!size_error && size >= (1u << 20) && size <= kMaxInputBytes)
    support::reserve_heap(static_cast<std::size_t>(size) * 24 + (16u << 20));
}

}  // namespace

std::optional<SourceText> load_text(const std::string& path, std::ostream& errors) {
  reserve_heap_for(path);
  Result<InputBytes> bytes = read_input_bytes(path);
  if (!bytes) {
    errors << "setplay: " << bytes.error().message << '\n';
    return std::nullopt;
  }
  return SourceText{display_name(path), std::move(bytes).value()};
}

std::optional<SourceFile> load_source(const std::string& path, std::ostream& errors) {
  reserve_heap_for(path);
  Result<std::string> text = read_input(path);
  if (!text) {
    errors << "setplay: " << text.error().message << '\n';
    return std::nullopt;
  }
  SourceFile file{display_name(path), std::move(text).value(), {}};
  file.parsed = parse(file.text);
  return file;
}

void print_diagnostics(std::ostream& out, const std::string& name, const std::string& text,
                       const Diagnostics& diagnostics) {
  // Sorted by reference: moving the findings about cost as much as writing them.
  std::vector<const Diagnostic*> order;
  order.reserve(diagnostics.size());
  for (const Diagnostic& diagnostic : diagnostics) order.push_back(&diagnostic);
  std::stable_sort(order.begin(), order.end(),
                   [](const Diagnostic* a, const Diagnostic* b) { return a->span.begin < b->span.begin; });
  DiagnosticWriter writer(out, name, text);
  for (const Diagnostic* diagnostic : order) writer.add(*diagnostic);
}

namespace {
// Large enough that writes are few, small enough to stay in cache: fresh memory is
// expensive here (see reserve_heap_for).
constexpr std::size_t kReportChunk = 64u << 10;
}

DiagnosticWriter::DiagnosticWriter(std::ostream& out, std::string name, std::string_view text)
    : out_(out), name_(std::move(name)), source_(text) {
  report_.reserve(kReportChunk + 4096);
}

DiagnosticWriter::~DiagnosticWriter() { flush(); }

void DiagnosticWriter::add(const Diagnostic& diagnostic) {
  append_diagnostic(report_, diagnostic, name_, source_, &line_hint_);
  report_ += '\n';
  if (report_.size() >= kReportChunk) flush();
}

void DiagnosticWriter::flush() {
  out_.write(report_.data(), static_cast<std::streamsize>(report_.size()));
  report_.clear();
}

const Setplay* choose_setplay(const SourceFile& file, const std::string& name, int& status,
                              std::ostream& errors) {
  const auto& setplays = file.parsed.document.setplays;
  // The first few names and how many more: a file of a million setplays is one line.
  const auto list_names = [&] {
    constexpr std::size_t kListed = 20;
    for (std::size_t i = 0; i < setplays.size() && i < kListed; ++i) errors << ' ' << setplays[i].name;
    if (setplays.size() > kListed) errors << " and " << setplays.size() - kListed << " more";
  };
  status = exit_findings;
  if (setplays.empty()) {
    errors << file.name << ": holds no setplay\n";
    return nullptr;
  }
  if (name.empty()) {
    if (setplays.size() == 1) return &setplays.front();
    errors << file.name << " holds " << setplays.size() << " setplays; choose one with --setplay:";
    list_names();
    errors << '\n';
    status = exit_usage;
    return nullptr;
  }
  for (const auto& setplay : setplays)
    if (setplay.name == name) return &setplay;
  errors << file.name << ": no setplay named `" << name << "` (there are:";
  list_names();
  errors << ")\n";
  return nullptr;
}

CLI::Option* add_profile_option(CLI::App& app, std::string& profile) {
  const std::vector<std::string> names(profile_names().begin(), profile_names().end());
  return app.add_option("--profile", profile,
                        "field profile for named regions and geometry (default: the sibling "
                        "scenario's, else the one the coordinates fit)")
      ->check(CLI::IsMember(names));
}

namespace {
// NAME.scenario.json beside NAME.setplay, read as the preview reads it; nullopt when there
// is none or it does not decode.
std::optional<preview::Scenario> sibling_scenario(const std::string& path) {
  if (path == "-") return std::nullopt;
  std::filesystem::path scenario(path);
  if (scenario.extension() != ".setplay") return std::nullopt;
  scenario.replace_extension(".scenario.json");
  const auto text = read_input(scenario.string());
  if (!text) return std::nullopt;
  Result<preview::Scenario> decoded = preview::parse_scenario(*text);
  if (!decoded) return std::nullopt;
  return std::move(*decoded);
}
}  // namespace

std::optional<ProfileChoice> given_profile(const std::string& path, const std::string& option) {
  if (!option.empty()) return ProfileChoice{option, "option"};
  // A scenario that names no known field decides nothing.
  if (const auto scenario = sibling_scenario(path); scenario && find_profile(scenario->profile) != nullptr)
    return ProfileChoice{scenario->profile, "scenario"};
  return std::nullopt;
}

std::optional<Vec2> scenario_ball(const std::string& path) {
  if (const auto scenario = sibling_scenario(path)) return scenario->ball;
  return std::nullopt;
}

ProfileChoice choose_profile(const SourceFile& file, const std::string& path, const std::string& option) {
  if (auto given = given_profile(path, option)) return *std::move(given);
  return {std::string(infer_profile(file.parsed.document).name), "coordinates"};
}

}  // namespace setplay::cli
