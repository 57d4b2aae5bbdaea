// Scenario-side edits: the exact patch on hand-laid-out texts, undo byte for byte, and
// errors as values.
#include "setplay/preview/scenario_edit.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>


namespace setplay::preview {
namespace {

std::string edited(const std::string& text, const Result<ScenarioEdit>& r) { return edit::apply_patch(text, r->patch); }

const std::string kScenario =
    "{\n"
    "  \"profile\": \"rcss2d\",\n"
    "  \"ball\": { \"x\": 52,   \"y\": 34 },\n"
    "  \"opponents\": [\n"
    "    {\"number\": 1, \"x\": 40, \"y\": 20, \"behaviour\": \"static\"},\n"
    "    {\"number\": 4, \"x\": 30, \"y\": -2}\n"
    "  ],\n"
    "  \"seed\": 7\n"
    "}\n";

TEST(ScenarioEdit, MovingTheBallRewritesOnlyItsTwoNumbers) {
  const auto r = apply_scenario_edit(kScenario, MoveScenarioBall{50.5, -3});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->patch.replacement, "50.5,   \"y\": -3");
  std::string want = kScenario;
  want.replace(want.find("52,   \"y\": 34"), 13, "50.5,   \"y\": -3");
  EXPECT_EQ(edited(kScenario, r), want);
  EXPECT_DOUBLE_EQ(r->scenario.ball.x, 50.5);
  EXPECT_EQ(r->scenario.seed, 7u);
  EXPECT_EQ(edit::apply_patch(edited(kScenario, r), r->undo), kScenario);
}

TEST(ScenarioEdit, OneChangedCoordinateIsOneNumber) {
  const auto r = apply_scenario_edit(kScenario, MoveScenarioOpponent{1, 30, 5.25});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->patch.replacement, "5.25");
  EXPECT_NE(edited(kScenario, r).find("{\"number\": 4, \"x\": 30, \"y\": 5.25}"), std::string::npos);
  EXPECT_EQ(edit::apply_patch(edited(kScenario, r), r->undo), kScenario);
  const auto same = apply_scenario_edit(kScenario, MoveScenarioOpponent{1, 30, -2});
  ASSERT_TRUE(same.ok());
  EXPECT_TRUE(same->patch.empty());
}

TEST(ScenarioEdit, AnOpponentIsAddedAfterTheLastWithTheNextNumber) {
  const auto r = apply_scenario_edit(kScenario, AddScenarioOpponent{10, 1, OpponentBehaviour::mark_nearest});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->patch.replacement,
            ",\n    {\"number\": 5, \"x\": 10, \"y\": 1, \"behaviour\": \"mark_nearest\"}");
  ASSERT_EQ(r->scenario.opponents.size(), 3u);
  EXPECT_EQ(r->scenario.opponents[2].number, 5u);
  EXPECT_EQ(edit::apply_patch(edited(kScenario, r), r->undo), kScenario);
}

TEST(ScenarioEdit, ABallAndOpponentsAreAddedToAScenarioWithout) {
  const std::string bare = "{\"profile\": \"msl\"}";
  const auto ball = apply_scenario_edit(bare, MoveScenarioBall{1, 2});
  ASSERT_TRUE(ball.ok()) << ball.error().message;
  EXPECT_EQ(edited(bare, ball), "{\"profile\": \"msl\", \"ball\": {\"x\": 1, \"y\": 2}}");
  const auto opp = apply_scenario_edit(bare, AddScenarioOpponent{3, 4, OpponentBehaviour::static_});
  ASSERT_TRUE(opp.ok()) << opp.error().message;
  EXPECT_EQ(edited(bare, opp),
            "{\"profile\": \"msl\", \"opponents\": [{\"number\": 1, \"x\": 3, \"y\": 4, \"behaviour\": \"static\"}]}");
  const std::string empty = "{\"opponents\": [ ]}";
  const auto first = apply_scenario_edit(empty, AddScenarioOpponent{3, 4, OpponentBehaviour::static_});
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_EQ(edited(empty, first), "{\"opponents\": [{\"number\": 1, \"x\": 3, \"y\": 4, \"behaviour\": \"static\"}]}");
}

TEST(ScenarioEdit, RemovingAnOpponentTakesOneSeparator) {
  auto r = apply_scenario_edit(kScenario, RemoveScenarioOpponent{0});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_NE(edited(kScenario, r).find("[\n    {\"number\": 4"), std::string::npos);
  EXPECT_EQ(edit::apply_patch(edited(kScenario, r), r->undo), kScenario);
  r = apply_scenario_edit(kScenario, RemoveScenarioOpponent{1});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_NE(edited(kScenario, r).find("\"static\"}\n  ],"), std::string::npos);
  ASSERT_EQ(r->scenario.opponents.size(), 1u);
}

TEST(ScenarioEdit, PointsWrittenAsPairsMoveToo) {
  const std::string pair = "{\"ball\": [1, 2]}";
  const auto r = apply_scenario_edit(pair, MoveScenarioBall{3, 2});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(edited(pair, r), "{\"ball\": [3, 2]}");
}

TEST(ScenarioEdit, ErrorsAreValuesAndNothingChanges) {
  EXPECT_FALSE(apply_scenario_edit("{\"ball\": ", MoveScenarioBall{1, 1}).ok());
  const auto unknown = apply_scenario_edit(kScenario, MoveScenarioOpponent{5, 1, 1});
  EXPECT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("opponent 5 does not exist"), std::string::npos);
  const auto outside = apply_scenario_edit(kScenario, MoveScenarioBall{500, 0});
  EXPECT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("ball"), std::string::npos) << outside.error().message;
  EXPECT_FALSE(apply_scenario_edit(kScenario, MoveScenarioBall{std::nan(""), 0}).ok());
}

TEST(ScenarioEdit, EveryLibraryScenarioTakesEachCommandAndUndoes) {
  for (const char* name : {"cambada_corner_kick.scenario.json", "thesis_corner.blocked.scenario.json"}) {
    std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + name);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    ASSERT_FALSE(text.empty()) << name;
    const Result<Scenario> decoded = parse_scenario(text);
    ASSERT_TRUE(decoded) << describe(decoded.error());
    const Scenario& s = *decoded;
    const std::vector<ScenarioCommand> commands = {
        MoveScenarioBall{s.ball.x + 0.5, s.ball.y - 0.5}, AddScenarioOpponent{0, 0, OpponentBehaviour::press_ball}};
    for (const auto& command : commands) {
      const auto r = apply_scenario_edit(text, command);
      ASSERT_TRUE(r.ok()) << name << ": " << r.error().message;
      const std::string after = edited(text, r);
      EXPECT_EQ(text.substr(0, r->patch.begin), after.substr(0, r->patch.begin)) << name;
      EXPECT_EQ(text.substr(r->patch.end), after.substr(r->patch.begin + r->patch.replacement.size())) << name;
      EXPECT_EQ(edit::apply_patch(after, r->undo), text) << name;
    }
  }
}

}  // namespace
}  // namespace setplay::preview
