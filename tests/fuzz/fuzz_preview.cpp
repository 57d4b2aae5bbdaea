// A preview run on a fuzzed scenario. The first input byte picks a setplay of the library
// (setplays/*.setplay, in name order) and the run's options; the rest is the scenario.
// The time limit is capped so that each execution stays short.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzz_support.hpp"
#include "setplay/preview/preview.hpp"
#include "setplay/core/setplay.hpp"

namespace {

constexpr std::uint32_t kMaxCycles = 40;

std::vector<setplay::Setplay> load_library() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(SETPLAY_SOURCE_DIR "/setplays"))
    if (entry.path().extension() == ".setplay") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<setplay::Setplay> library;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    setplay::ParseResult parsed = setplay::parse(text.str());
    setplay::fuzz::check(!setplay::has_errors(parsed.diagnostics) && !parsed.document.setplays.empty(),
                         "a library setplay does not parse", file.string());
    library.push_back(std::move(parsed.document.setplays.front()));
  }
  setplay::fuzz::check(!library.empty(), "no setplays found under " SETPLAY_SOURCE_DIR "/setplays");
  return library;
}

const std::vector<setplay::Setplay>& library() {
  static const std::vector<setplay::Setplay> setplays = load_library();
  return setplays;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t choice = data[0];
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  setplay::Result<setplay::preview::Scenario> decoded = setplay::preview::parse_scenario(text);
  if (!decoded) return 0;
  const setplay::preview::Scenario scenario = std::move(decoded).value();

  const auto& setplays = library();
  const setplay::Setplay& chosen = setplays[(choice & 0x0f) % setplays.size()];
  setplay::preview::PreviewOptions options;
  options.time_limit = std::min(scenario.time_limit, kMaxCycles);
  options.assignment = (choice & 0x10) ? setplay::preview::Assignment::greedy : setplay::preview::Assignment::optimal;
  options.frames = (choice & 0x20) == 0;

  bool saw_summary = false;
  std::uint32_t frames = 0;
  std::string last_frame;
  auto check_line = [](const std::string& line) {
    // Every trace line is one JSON object (docs/preview.md), whatever the scenario held.
    const auto parsed = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    setplay::fuzz::check(parsed.is_object(), "a trace line is not a JSON object", line);
  };
  const auto summary = setplay::preview::run_preview(chosen, scenario, options, [&](const std::string& line) {
    // Parsing every frame would take most of the time: every 8th and the last one are
    // parsed (a NaN position, say, stays in later frames), the other lines all.
    if (line.starts_with(R"({"type":"frame")")) {
      if (frames++ % 8 == 0) check_line(line);
      last_frame = line;
      return true;
    }
    check_line(line);
    if (line.starts_with(R"({"type":"summary")")) saw_summary = true;
    return true;
  });
  if (!last_frame.empty()) check_line(last_frame);
  setplay::fuzz::check(saw_summary, "the run sent no summary line");
  setplay::fuzz::check(summary.cycles <= kMaxCycles + 1, "the run went past its time limit");
  return 0;
}
