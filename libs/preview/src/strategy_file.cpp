// A scenario's strategy file (docs/preview.md, docs/formations.md): read relative to the
// scenario, decoded against core's profiles; and the profiles' compiled-in defaults.
#include <filesystem>
#include <mutex>

#include "default_strategies.hpp"
#include "setplay/preview/preview.hpp"
#include "setplay/support/files.hpp"

namespace setplay::preview {

Result<team::Strategy> decode_strategy_text(std::string_view json_text) {
  return team::decode_strategy(json_text, profile_names());
}

Result<void> load_strategy(Scenario& scenario, const std::string& scenario_path) {
  if (scenario.strategy_file.empty()) return {};
  namespace fs = std::filesystem;
  const fs::path folder = scenario_path.empty() || scenario_path == "-" ? fs::path(".") : fs::path(scenario_path).parent_path();
  const fs::path file = fs::path(scenario.strategy_file).is_absolute() ? fs::path(scenario.strategy_file)
                                                                      : folder / scenario.strategy_file;
  // A strategy file is a few KB; 16 MiB is far past any, and bounds what a scenario names.
  Result<std::string> text = support::read_file(file, std::size_t{16} << 20);
  if (!text) {
    if (text.error().message.find(": cannot read: ") == std::string::npos)
      return Failure{text.error().message, "/strategy"};
    return Failure{"cannot read the strategy file " + file.string(), "/strategy"};
  }
  Result<team::Strategy> strategy = decode_strategy_text(*text);
  // About the strategy file (where: the file), its field's pointer in the message.
  if (!strategy) return Failure{describe(strategy.error()), file.string()};
  if (strategy->profile != scenario.profile)
    return Failure{file.string() + " is for the " + strategy->profile + " profile, the scenario for " + scenario.profile,
                   "/strategy"};
  scenario.strategy = std::make_shared<const team::Strategy>(std::move(*strategy));
  return {};
}

std::shared_ptr<const team::Strategy> default_strategy(std::string_view profile) {
  // Decoded once per profile; the shipped files are tested to decode (team_tests).
  static std::mutex mutex;
  static std::vector<std::pair<std::string, std::shared_ptr<const team::Strategy>>> cache;
  const std::lock_guard lock(mutex);
  for (const auto& [name, strategy] : cache)
    if (name == profile) return strategy;
  std::shared_ptr<const team::Strategy> decoded;
  if (const std::string_view text = default_strategy_text(profile); !text.empty())
    if (Result<team::Strategy> strategy = decode_strategy_text(text); strategy)
      decoded = std::make_shared<const team::Strategy>(std::move(*strategy));
  cache.emplace_back(std::string(profile), decoded);
  return decoded;
}

}  // namespace setplay::preview
