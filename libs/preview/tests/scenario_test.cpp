// Scenario files: what they say, the errors that name the field, the default scenario.
#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;

TEST(Scenario, ReadsEveryField) {
  const Result<Scenario> decoded = parse_scenario(R"({
    "profile": "rcss2d", "playMode": "ck_our", "ball": {"x": 52, "y": 34},
    "ourPlayers": [{"number": 10, "x": 52, "y": 34}, {"number": 7, "x": 40, "y": 25}],
    "opponents": [{"number": 1, "x": 50, "y": 0, "behaviour": "keeper"}, {"number": 4, "x": 40, "y": 20}],
    "seed": 42, "noise": {"kickDirectionDeg": 2.5, "kickSpeedFraction": 0.05}, "timeLimit": 300,
    "score": {"our": 1, "opp": 2},
    "parameters": {"N": 3, "P": [1, 2], "Q": {"x": 3, "y": 4}, "R": {"region": "rec", "points": [{"point": "xy", "x": 0, "y": 0}, {"point": "xy", "x": 10, "y": 10}]},
                   "Box": {"region": "named", "name": "their_penalty_box"},
                   "Fan": {"region": "arc", "center": {"point": "xy", "x": 0, "y": 0}, "radiusSmall": 0, "radiusLarge": 5,
                           "angleBegin": 0, "angleSpan": 90}}
  })");
  ASSERT_TRUE(decoded) << describe(decoded.error());
  const Scenario& s = *decoded;
  EXPECT_EQ(s.play_mode, "ck_our");
  EXPECT_EQ(s.ball, (Vec2{52, 34}));
  ASSERT_EQ(s.our_players.size(), 2u);
  EXPECT_EQ(s.our_players[1].number, 7u);
  ASSERT_EQ(s.opponents.size(), 2u);
  EXPECT_EQ(s.opponents[0].behaviour, OpponentBehaviour::keeper);
  EXPECT_EQ(s.opponents[1].behaviour, OpponentBehaviour::static_);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.noise.direction_deg_stddev, 2.5);
  EXPECT_EQ(s.time_limit, 300u);
  EXPECT_EQ(s.our_goals, 1);
  EXPECT_EQ(s.parameters.at("N").kind, ParameterValue::Kind::number);
  EXPECT_EQ(s.parameters.at("P").point, (Vec2{1, 2}));
  EXPECT_EQ(s.parameters.at("Q").point, (Vec2{3, 4}));
  EXPECT_EQ(s.parameters.at("R").kind, ParameterValue::Kind::region);
  EXPECT_TRUE(std::holds_alternative<RegionNamed>(s.parameters.at("Box").region->value));
  EXPECT_TRUE(std::holds_alternative<Arc>(s.parameters.at("Fan").region->value));
}

TEST(Scenario, WritesWhatItReads) {
  const Result<Scenario> decoded = parse_scenario(R"({"ball": [1, 2], "ourPlayers": [{"number": 3, "x": 4, "y": 5}],
    "opponents": [{"number": 6, "x": 7, "y": 8, "behaviour": "press_ball"}],
    "parameters": {"R": {"region": "triang", "points": [{"point": "xy", "x": 0, "y": 0},
      {"point": "xy", "x": 1, "y": 0}, {"point": "ball"}]}, "N": 2}})");
  ASSERT_TRUE(decoded) << describe(decoded.error());
  const Scenario& s = *decoded;
  const Result<Scenario> read_back = parse_scenario(scenario_to_json(s));
  ASSERT_TRUE(read_back) << describe(read_back.error());
  const Scenario& again = *read_back;
  EXPECT_EQ(scenario_to_json(again), scenario_to_json(s));
  EXPECT_EQ(again.opponents.at(0).behaviour, OpponentBehaviour::press_ball);
}

struct BadScenario {
  const char* json;
  const char* message_start;
};

class BadScenarios : public ::testing::TestWithParam<BadScenario> {};

TEST_P(BadScenarios, NameTheField) {
  const Result<Scenario> s = parse_scenario(GetParam().json);
  ASSERT_FALSE(s);
  const std::string error = describe(s.error());
  EXPECT_EQ(error.rfind(GetParam().message_start, 0), 0u) << error;
}

INSTANTIATE_TEST_SUITE_P(
    Errors, BadScenarios,
    ::testing::Values(
        BadScenario{R"({"opponents": [{"number": 1, "x": 0, "y": 0}, {"number": 2, "x": 0, "y": 0, "behaviour": "chase"}]})",
                    "/opponents/1/behaviour: expected one of static, mark_nearest, press_ball, keeper"},
        BadScenario{R"({"ourPlayer": []})", "/ourPlayer: unknown field"},
        BadScenario{R"({"ourPlayers": [{"x": 0, "y": 0}]})", "/ourPlayers/0/number: missing"},
        BadScenario{R"({"ourPlayers": [{"number": 2, "x": 0, "y": 0}, {"number": 2, "x": 1, "y": 0}]})",
                    "/ourPlayers/1/number: 2 appears twice"},
        BadScenario{R"({"ourPlayers": [{"number": -3, "x": 0, "y": 0}]})", "/ourPlayers/0/number: expected a non-negative integer"},
        BadScenario{R"({"ourPlayers": [{"number": 3, "x": "left", "y": 0}]})", "/ourPlayers/0/x: expected a number"},
        BadScenario{R"({"ourPlayers": [{"number": 3, "x": 300, "y": 0}]})", "/ourPlayers/0/x: 300 is off the pitch"},
        BadScenario{R"({"ball": [1]})", "/ball: expected [x, y]"},
        BadScenario{R"({"playMode": "corner"})", "/playMode: `corner` is not a play mode"},
        BadScenario{R"({"profile": "spl"})", "/profile: unknown field profile `spl`"},
        BadScenario{R"({"timeLimit": 0})", "/timeLimit: expected at least 1 cycle"},
        BadScenario{R"({"timeLimit": 5000000})", "/timeLimit: 5000000 is too large"},
        BadScenario{R"({"noise": {"kickDirectionDeg": -1}})", "/noise/kickDirectionDeg: expected a standard deviation"},
        // Regions are core's JSON form, and core's decoder names the place inside them.
        BadScenario{R"({"parameters": {"R": {"rec": [[0, 0], [1, 1]]}}})", "/parameters/R/region: "},
        BadScenario{R"({"parameters": {"R": {"region": "rec", "points": [{"point": "xy", "x": 0, "y": "a"},
                       {"point": "xy", "x": 1, "y": 1}]}}})", "/parameters/R/points/0/y: "},
        BadScenario{R"({"parameters": {"R": {"region": "circle"}}})", "/parameters/R/region: unknown region kind"},
        BadScenario{R"({"parameters": {"a/b": {"region": "circle"}}})", "/parameters/a~1b/region: "},
        BadScenario{R"({"parameters": {"R": "box"}})", "/parameters/R: expected a number, a point or a region"},
        BadScenario{R"({"seed": 1.5})", "/seed: expected a non-negative integer"},
        BadScenario{R"([1, 2])", "expected a scenario object"},
        BadScenario{R"({"ball": )", "scenario is not valid JSON: parse error"},
        // Numbers that fit no double were an uncaught exception (rc 134 in the CLI).
        BadScenario{R"({"ball": {"x": 1e999, "y": 0}})", "/ball/x: the number 1e999 does not fit"},
        BadScenario{R"({"ourPlayers": [{"number": 2, "x": 0, "y": -1e400}]})",
                    "/ourPlayers/0/y: the number -1e400 does not fit"},
        BadScenario{R"({"ball": [0, 1e999]})", "/ball/1: the number 1e999 does not fit"}));

// A deep document is refused while it is read, before any tree is built that deep.
TEST(Scenario, DeepNestingIsRefusedCleanly) {
  const std::string deep = "{\"parameters\": " + std::string(20000, '[') + std::string(20000, ']') + "}";
  const Result<Scenario> s = parse_scenario(deep);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().where.rfind("/parameters/0/0", 0), 0u) << s.error().where.substr(0, 200);
  const std::string error = describe(s.error());
  EXPECT_EQ(error.rfind("/parameters/0/0", 0), 0u) << error.substr(0, 200);
  EXPECT_NE(error.find("nested deeper than"), std::string::npos) << error.substr(0, 200);
}

TEST(Scenario, TooManyPlayersForTheLeague) {
  std::string players;
  for (int n = 1; n <= 6; ++n) players += std::string(n > 1 ? "," : "") + "{\"number\": " + std::to_string(n) + ", \"x\": 0, \"y\": 0}";
  const FieldProfile* msl = find_profile("msl");
  ASSERT_NE(msl, nullptr);
  const Result<Scenario> s = parse_scenario("{\"profile\": \"msl\", \"ourPlayers\": [" + players + "]}");
  EXPECT_EQ(s.ok(), msl->players_per_team >= 6) << (s ? "" : describe(s.error()));
}

TEST(Scenario, DefaultPutsTheRolesOnTheirStepZeroPlaces) {
  const Setplay corner = parse_one(thesis_corner());
  const Scenario s = default_scenario(corner, default_profile());
  EXPECT_EQ(s.play_mode, "ck_our");
  ASSERT_EQ(s.our_players.size(), 3u);
  EXPECT_EQ(s.our_players[0].x, 52);
  EXPECT_EQ(s.our_players[0].y, 34);
  EXPECT_EQ(s.ball, (Vec2{52, 34}));  // at the lead player, cornerP
  EXPECT_EQ(s.our_players[2].x, 36);
  EXPECT_TRUE(s.opponents.empty());
}

TEST(Scenario, DefaultCarriesTheProfilesDefaultStrategy) {
  const Setplay corner = parse_one(thesis_corner());
  for (const FieldProfile& profile : field_profiles()) {
    const Scenario s = default_scenario(corner, profile);
    ASSERT_NE(s.strategy, nullptr) << profile.name;
    EXPECT_EQ(s.strategy, default_strategy(profile.name)) << profile.name;
    EXPECT_EQ(s.strategy->profile, profile.name);
    EXPECT_TRUE(s.strategy_file.empty());  // compiled in, no file
  }
  EXPECT_EQ(default_scenario(corner, *find_profile("msl")).strategy->our_formation().name, "cambada_2008");
  EXPECT_EQ(default_scenario(corner, *find_profile("rcss2d")).strategy->our_formation().name, "442");
  // A scenario file that names no strategy has none.
  const Scenario parsed = decoded_scenario(R"({"profile": "msl", "ourPlayers": [{"number": 2, "x": 0, "y": 0}]})");
  EXPECT_EQ(parsed.strategy, nullptr);
}

TEST(Scenario, MissingParameterStopsTheRunWithItsName) {
  const Setplay setplay = parse_one(R"((setplay :name p :parameters (list (decimal :name Depth))
 :players (list (playerRole :roleName a))
 :steps (seq (step :id 0 :participants (list (at a (pt :x Depth :y 0))) :leadPlayer a :transitions (list (finish)))))
)");
  Scenario s = scenario_with({{2, 0, 0}}, {}, {0, 0});
  const Trace t = run(setplay, s);
  EXPECT_EQ(t.summary.outcome, Outcome::error);
  EXPECT_NE(t.summary.reason.find("`Depth`"), std::string::npos) << t.summary.reason;
  // The default scenario gives every parameter a value, so it runs.
  const Trace d = run(setplay, default_scenario(setplay, default_profile()));
  EXPECT_EQ(d.summary.outcome, Outcome::finished) << d.summary.reason;
}

}  // namespace
}  // namespace setplay::preview
