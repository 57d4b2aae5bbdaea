// The preview against rcssserver (docs/calibration.md): every situation of
// libs/eval/calibration/situations.json, run in the preview with the trials and seed of the
// real ones in rcss_rates.json, must come within 10 percentage points of the real success
// rate and fail most often for the same cause whenever the real trials failed often enough
// (10 % of them) for a most common cause to mean something. A situation the calibration has
// not reached yet names its gap and why (`knownGap`); it may not grow.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "setplay/eval/eval.hpp"
#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::eval {
namespace {

namespace fs = std::filesystem;
const fs::path source_dir = SETPLAY_SOURCE_DIR;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The cause that failed the most trials, summed over steps and details ("" when none did).
std::string most_common_cause(const std::map<std::string, std::uint64_t>& by_cause) {
  std::string best;
  std::uint64_t most = 0;
  for (const auto& [cause, trials] : by_cause)
    if (trials > most) best = cause, most = trials;
  return best;
}

std::map<std::string, std::uint64_t> causes_of(const PlayResult& play) {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [key, trials] : play.failures) out[key.cause] += trials;
  return out;
}

std::map<std::string, std::uint64_t> causes_of(const nlohmann::json& real) {
  std::map<std::string, std::uint64_t> out;
  for (const auto& f : real.at("failures")) out[f.at("cause").get<std::string>()] += f.at("trials").get<std::uint64_t>();
  return out;
}

constexpr double kTargetPoints = 10;         // the calibration's target
constexpr double kCauseShareOfTrials = 0.1;  // below it, no most common cause to compare

TEST(Calibration, ThePreviewIsWithinTenPointsOfRcssserverInEverySituation) {
  const auto manifest = nlohmann::json::parse(read(source_dir / "libs/eval/calibration/situations.json"));
  const auto data = nlohmann::json::parse(read(source_dir / "libs/eval/calibration/rcss_rates.json"));
  ASSERT_EQ(data.at("version"), 1);
  std::map<std::string, nlohmann::json> real;
  for (const auto& s : data.at("situations")) real[s.at("name").get<std::string>()] = s;
  for (const auto& situation : manifest.at("situations")) {
    const std::string name = situation.at("name");
    SCOPED_TRACE(name);
    ASSERT_TRUE(real.count(name)) << "no real figures: run tools/scripts/record-calibration.sh --only " << name;
    const nlohmann::json& measured = real[name].at("real");
    ASSERT_EQ(real[name].at("scenario"), situation.at("scenario")) << "recorded under another scenario";
    const ParseResult parsed = parse(read(source_dir / situation.at("setplay").get<std::string>()));
    ASSERT_FALSE(parsed.document.setplays.empty());
    const Result<ScenarioFile> scenario = parse_scenario_file(read(source_dir / situation.at("scenario").get<std::string>()));
    ASSERT_TRUE(scenario) << describe(scenario.error());
    EvalCase c{name, name, &parsed.document.setplays.front(), scenario->scenario, scenario->variations};
    EvalOptions options;
    options.trials = measured.at("trials").get<std::uint64_t>();
    options.seed = measured.at("seed").get<std::uint64_t>();
    options.jobs = 2;
    const auto result = evaluate({c}, options);
    ASSERT_TRUE(result);
    const PlayResult& preview = result->plays.front();

    const double real_rate = measured.at("successRate").get<double>();
    const double preview_rate = success_rate(preview);
    const double points = std::abs(preview_rate - real_rate) * 100;
    const auto gap = situation.find("knownGap");
    const auto real_causes = causes_of(measured);
    if (gap != situation.end() && gap->contains("points")) {
      // Not there yet: no worse than when it was written down (a point of slack for the
      // rounding of the figure).
      EXPECT_LE(points, gap->at("points").get<double>() + 1) << gap->at("why").get<std::string>();
      EXPECT_GT(points, kTargetPoints) << "within the target now: drop its knownGap";
      continue;
    }
    EXPECT_LE(points, kTargetPoints) << "preview " << preview.finished << "/" << preview.trials << ", rcssserver "
                                     << measured.at("finished") << "/" << measured.at("trials");
    if (gap != situation.end()) {
      // The rate is there, the reason is not yet: the preview's most common failure is the
      // one written down, not rcssserver's.
      EXPECT_EQ(most_common_cause(causes_of(preview)), gap->at("cause").get<std::string>()) << gap->at("why").get<std::string>();
      EXPECT_NE(most_common_cause(causes_of(preview)), most_common_cause(real_causes))
          << "the same cause as rcssserver's now: drop its knownGap";
      continue;
    }

    std::uint64_t real_failed = 0;
    for (const auto& [cause, trials] : real_causes) real_failed += trials;
    if (static_cast<double>(real_failed) >= kCauseShareOfTrials * static_cast<double>(options.trials)) {
      EXPECT_EQ(most_common_cause(causes_of(preview)), most_common_cause(real_causes))
          << "rcssserver's trials failed " << real_failed << " times";
    }
  }
}

// The data says where it came from, so that a reader can run it again.
TEST(Calibration, TheRealFiguresNameTheirCommandAndTheStackTheyRanOn) {
  const auto data = nlohmann::json::parse(read(source_dir / "libs/eval/calibration/rcss_rates.json"));
  EXPECT_NE(data.at("command").get<std::string>().find("tools/scripts/record-calibration.sh"), std::string::npos);
  for (const char* key : {"rcssserver", "librcsc", "heliosBase", "setplayCommit", "recorded"})
    EXPECT_FALSE(data.at(key).get<std::string>().empty()) << key;
  EXPECT_TRUE(fs::exists(source_dir / "tools/scripts/record-calibration.sh"));
  for (const auto& s : data.at("situations")) {
    EXPECT_GE(s.at("real").at("trials").get<std::uint64_t>(), 200u) << s.at("name");
    EXPECT_GT(s.at("trialsPerMinute").get<double>(), 0) << s.at("name");
  }
}

}  // namespace
}  // namespace setplay::eval
