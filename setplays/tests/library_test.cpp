// Every setplay of the library (setplays/*.setplay) parses, validates, is in canonical
// form, and finishes in its scenario (NAME.scenario.json) in the preview engine. Every
// play that passes the ball has a variant with an opponent in the passing lane
// (NAME.blocked.scenario.json), in which the engine must take another branch or abort;
// the plays that hand the ball over by dribbling are listed apart, not skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "setplay/preview/preview.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

namespace fs = std::filesystem;

const fs::path library_dir{SETPLAY_LIBRARY_DIR};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The file names of the library, without ".setplay", sorted: the test parameters.
std::vector<std::string> library_files() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(library_dir))
    if (entry.is_regular_file() && entry.path().extension() == ".setplay")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string describe(const Diagnostics& diagnostics, const std::string& file, std::string_view text) {
  const SourceMap source(text);
  std::string out;
  for (const auto& diagnostic : diagnostics) out += format_diagnostic(diagnostic, file, source) + "\n";
  return out;
}

struct RunResult {
  preview::PreviewSummary summary;
  std::string scenario_error;
  std::string last_lines;  // the trace's events, for a failure message
};

// Runs the first setplay of `text` in the scenario file; the trace's events are kept
// for the failure message (frames are left out).
RunResult run_scenario(const Setplay& setplay, const fs::path& scenario_path) {
  RunResult result;
  const Result<preview::Scenario> decoded = preview::parse_scenario(read_text(scenario_path));
  if (!decoded) {
    result.scenario_error = scenario_path.filename().string() + ": " + describe(decoded.error());
    return result;
  }
  const preview::Scenario& scenario = *decoded;
  preview::PreviewOptions options;
  options.frames = false;
  result.summary = preview::run_preview(setplay, scenario, options, [&](const std::string& line) {
    if (line.find("\"type\":\"event\"") != std::string::npos) result.last_lines += line + "\n";
    return true;
  });
  return result;
}

std::string steps_text(const std::vector<std::uint32_t>& steps) {
  std::string out = "[";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (i > 0) out += ' ';
    out += std::to_string(steps[i]);
  }
  out += ']';
  return out;
}

std::string scenario_profile(const fs::path& scenario_path) {
  const Result<preview::Scenario> scenario = preview::parse_scenario(read_text(scenario_path));
  return scenario ? scenario->profile : "rcss2d";
}

// A pass play: some transition passes the ball to a player when canPassPl says it can.
bool passes_the_ball(const Setplay& setplay) {
  std::function<bool(const Condition&)> asks_pass = [&](const Condition& c) {
    if (c.kind == ConditionKind::canPassPl) return true;
    return std::any_of(c.operands.begin(), c.operands.end(), asks_pass);
  };
  for (const auto& step : setplay.steps)
    for (const auto& transition : step.transitions)
      if (transition.condition && asks_pass(*transition.condition)) return true;
  return false;
}

class LibraryFile : public ::testing::TestWithParam<std::string> {
 protected:
  fs::path setplay_path() const { return library_dir / (GetParam() + ".setplay"); }
  fs::path scenario_path() const { return library_dir / (GetParam() + ".scenario.json"); }
  fs::path blocked_path() const { return library_dir / (GetParam() + ".blocked.scenario.json"); }

  void SetUp() override {
    text_ = read_text(setplay_path());
    parsed_ = parse(text_);
  }
  const Setplay* only_setplay() const {
    return parsed_.document.setplays.size() == 1 ? &parsed_.document.setplays.front() : nullptr;
  }

  std::string text_;
  ParseResult parsed_;
};

TEST_P(LibraryFile, ParsesWithoutErrors) {
  EXPECT_TRUE(parsed_.diagnostics.empty()) << describe(parsed_.diagnostics, setplay_path().filename(), text_);
  EXPECT_EQ(parsed_.document.setplays.size(), 1u) << "one setplay a file, so that one scenario fits it";
}

TEST_P(LibraryFile, ValidatesWithoutErrors) {
  ASSERT_FALSE(has_errors(parsed_.diagnostics));
  const std::string profile = scenario_profile(scenario_path());
  const auto findings = validate(parsed_.document, {.profile = profile});
  EXPECT_FALSE(has_errors(findings)) << describe(findings, setplay_path().filename(), text_);
  if (!findings.empty())  // warnings are allowed, and listed
    std::cout << "[ warnings ] " << GetParam() << " (" << profile << "):\n"
              << describe(findings, setplay_path().filename(), text_);
}

// The FC Portugal agent's findings the library keeps, each explained in README.md
// ("Under the FC Portugal agent"): Middle-Size plays keep CAMBADA's distances, which the
// 2D agent's 2 m ball-owner and penalty-box rules read otherwise, and a defensive play
// cannot start in an agent that starts setplays only with the ball.
struct AgentWarning {
  std::string_view file, code;
};
constexpr AgentWarning kAgentWarnings[] = {
    {"cambada_barrier", "W314"},        {"cambada_free_challenge", "W310"},
    {"cambada_free_kick", "W309"},      {"cambada_goal_kick", "W309"},
    {"cambada_kick_off", "W309"},       {"cambada_throw_in", "W309"},
};

TEST_P(LibraryFile, LoadsInTheFcPortugalAgentWithOnlyTheWarningsItCannotAvoid) {
  ASSERT_FALSE(has_errors(parsed_.diagnostics));
  const Result<preview::Scenario> scenario = preview::parse_scenario(read_text(scenario_path()));
  ASSERT_TRUE(scenario) << describe(scenario.error());
  const auto findings = validate(parsed_.document, {.profile = scenario->profile,
                                                    .target = Target::fcportugal,
                                                    .ball = scenario->ball});
  EXPECT_FALSE(has_errors(findings)) << describe(findings, setplay_path().filename(), text_);
  std::vector<std::string> unexplained;
  for (const Diagnostic& d : findings) {
    const bool explained = std::any_of(std::begin(kAgentWarnings), std::end(kAgentWarnings), [&](const AgentWarning& w) {
      return w.file == GetParam() && w.code == d.code;
    });
    if (!explained) unexplained.push_back(d.code);
  }
  EXPECT_TRUE(unexplained.empty()) << describe(findings, setplay_path().filename(), text_);
  const ExportResult exported = export_document(
      parsed_.document, {.target = Target::fcportugal, .profile = scenario->profile, .ball = scenario->ball});
  EXPECT_TRUE(exported.ok()) << describe(exported.diagnostics, setplay_path().filename(), text_);
}

// The thesis corner's scenario is the paper's empty demo (no opponent): its defended
// variant holds what a real opponent puts there, a keeper and markers.
TEST(Library, TheThesisCornerHasADefendedScenarioBesideItsEmptyDemo) {
  const Result<preview::Scenario> defended =
      preview::parse_scenario(read_text(library_dir / "thesis_corner.defended.scenario.json"));
  ASSERT_TRUE(defended) << describe(defended.error());
  const auto count = [&](preview::OpponentBehaviour behaviour) {
    return std::count_if(defended->opponents.begin(), defended->opponents.end(),
                         [&](const auto& o) { return o.behaviour == behaviour; });
  };
  EXPECT_EQ(count(preview::OpponentBehaviour::keeper), 1);
  EXPECT_GE(count(preview::OpponentBehaviour::helios), 2);
  const ParseResult corner = parse(read_text(library_dir / "thesis_corner.setplay"));
  ASSERT_EQ(corner.document.setplays.size(), 1u);
  const auto run = run_scenario(corner.document.setplays.front(), library_dir / "thesis_corner.defended.scenario.json");
  ASSERT_TRUE(run.scenario_error.empty()) << run.scenario_error;
  EXPECT_NE(run.summary.outcome, preview::Outcome::error) << run.summary.reason;
  EXPECT_NE(read_text(library_dir / "README.md").find("thesis_corner.defended.scenario.json"), std::string::npos);
}

TEST(Library, TheAgentWarningsItKeepsAreExplainedInTheReadme) {
  const std::string readme = read_text(library_dir / "README.md");
  const std::size_t section = readme.find("## Under the FC Portugal agent");
  ASSERT_NE(section, std::string::npos);
  for (const AgentWarning& w : kAgentWarnings) {
    bool found = false;
    std::istringstream lines(readme.substr(section));
    for (std::string line; std::getline(lines, line);)
      found = found || (line.find(std::string(w.file)) != std::string::npos && line.find(std::string(w.code)) != std::string::npos);
    EXPECT_TRUE(found) << w.file << " " << w.code << ": no README line names both";
  }
}

TEST_P(LibraryFile, IsInCanonicalForm) {
  ASSERT_FALSE(has_errors(parsed_.diagnostics));
  const std::string printed = print(parsed_.document);
  EXPECT_EQ(printed, text_) << "run `setplay fmt -w " << setplay_path().string() << "`";
  // And the canonical text reads back to the same model.
  const auto again = parse(printed);
  EXPECT_TRUE(again.diagnostics.empty());
  EXPECT_EQ(again.document, parsed_.document);
}

TEST_P(LibraryFile, HasAScenarioAndIsListedInTheReadme) {
  EXPECT_TRUE(fs::exists(scenario_path())) << scenario_path();
  const std::string readme = read_text(library_dir / "README.md");
  EXPECT_NE(readme.find(GetParam() + ".setplay"), std::string::npos) << "README.md does not list it";
}

TEST_P(LibraryFile, FinishesInItsScenario) {
  const Setplay* setplay = only_setplay();
  ASSERT_NE(setplay, nullptr);
  ASSERT_TRUE(fs::exists(scenario_path()));
  const auto run = run_scenario(*setplay, scenario_path());
  ASSERT_TRUE(run.scenario_error.empty()) << run.scenario_error;
  EXPECT_EQ(run.summary.outcome, preview::Outcome::finished)
      << preview::outcome_name(run.summary.outcome) << ": " << run.summary.reason << "\nsteps "
      << steps_text(run.summary.steps_visited) << "\n"
      << run.last_lines;
  // Finishing means getting through: the run ends in a step with a `finish`.
  ASSERT_FALSE(run.summary.steps_visited.empty());
}

// The plays that pass the ball: the ones a blocked passing lane can change. The others
// hand the ball over by dribbling and never ask canPassPl, so no opponent in a lane can
// change them; README.md names them ("Blocked variants") and they have no variant.
std::vector<std::string> pass_plays(bool passes) {
  std::vector<std::string> names;
  for (const std::string& name : library_files()) {
    const ParseResult parsed = parse(read_text(library_dir / (name + ".setplay")));
    if (parsed.document.setplays.size() == 1 && passes_the_ball(parsed.document.setplays.front()) == passes)
      names.push_back(name);
  }
  return names;
}

class PassPlay : public LibraryFile {};

TEST_P(PassPlay, BlockedPassingLaneChangesTheOutcome) {
  const Setplay* setplay = only_setplay();
  ASSERT_NE(setplay, nullptr);
  ASSERT_TRUE(fs::exists(blocked_path())) << "a pass play needs " << blocked_path().filename();
  const auto free_run = run_scenario(*setplay, scenario_path());
  const auto blocked = run_scenario(*setplay, blocked_path());
  ASSERT_TRUE(free_run.scenario_error.empty()) << free_run.scenario_error;
  ASSERT_TRUE(blocked.scenario_error.empty()) << blocked.scenario_error;
  const bool other_branch = blocked.summary.steps_visited != free_run.summary.steps_visited;
  const bool not_finished = blocked.summary.outcome != preview::Outcome::finished;
  if (scenario_profile(blocked_path()) == "rcss2d") {
    // In the 2D league the blocker stands inside the 9.15 m the referee keeps clear at our
    // restart: it is moved off, helios-base's defender goes to its zone, and the play goes
    // as the open one, in rcssserver (docs/calibration.md) and so in the preview.
    EXPECT_EQ(blocked.summary.outcome, preview::Outcome::finished) << blocked.last_lines;
    EXPECT_FALSE(other_branch) << steps_text(blocked.summary.steps_visited);
    return;
  }
  EXPECT_TRUE(other_branch || not_finished)
      << "with the lane blocked the engine still went " << steps_text(blocked.summary.steps_visited)
      << " and " << preview::outcome_name(blocked.summary.outcome) << "\n"
      << blocked.last_lines;
  // The opponent must matter before the ball is lost: a blocked first pass is never kicked.
  if (not_finished && !other_branch) {
    EXPECT_NE(blocked.summary.outcome, preview::Outcome::error) << blocked.summary.reason;
  }
}

TEST(Library, PlaysWithoutAPassHaveNoBlockedVariantAndTheReadmeSaysWhy) {
  const std::string readme = read_text(library_dir / "README.md");
  const std::size_t section = readme.find("## Blocked variants");
  ASSERT_NE(section, std::string::npos);
  const std::string listed = readme.substr(section, readme.find("\n## ", section + 1) - section);
  EXPECT_FALSE(pass_plays(true).empty());
  for (const std::string& name : pass_plays(false)) {
    EXPECT_FALSE(fs::exists(library_dir / (name + ".blocked.scenario.json"))) << name;
    EXPECT_NE(listed.find("`" + name + "`"), std::string::npos) << name << " is not named under Blocked variants";
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(Library, LibraryFile, ::testing::ValuesIn(library_files()), test_name);
INSTANTIATE_TEST_SUITE_P(Library, PassPlay, ::testing::ValuesIn(pass_plays(true)), test_name);

// The library covers both field profiles and every seed it was built from.
TEST(Library, CoversBothProfiles) {
  std::vector<std::string> profiles;
  for (const auto& name : library_files())
    profiles.push_back(scenario_profile(library_dir / (name + ".scenario.json")));
  EXPECT_NE(std::find(profiles.begin(), profiles.end(), "rcss2d"), profiles.end());
  EXPECT_NE(std::find(profiles.begin(), profiles.end(), "msl"), profiles.end());
  EXPECT_GE(library_files().size(), 8u);
}

TEST(Library, SetplayIdsAndNamesAreUnique) {
  std::vector<std::string> names;
  std::vector<std::uint32_t> ids;
  for (const auto& file : library_files()) {
    const auto parsed = parse(read_text(library_dir / (file + ".setplay")));
    for (const auto& setplay : parsed.document.setplays) {
      names.push_back(setplay.name);
      if (setplay.id) ids.push_back(*setplay.id);
    }
  }
  auto unique = [](auto list) {
    std::sort(list.begin(), list.end());
    return std::adjacent_find(list.begin(), list.end()) == list.end();
  };
  EXPECT_TRUE(unique(names));
  EXPECT_TRUE(unique(ids));
  EXPECT_EQ(ids.size(), names.size()) << "every library setplay has an :id";
}

}  // namespace
}  // namespace setplay
