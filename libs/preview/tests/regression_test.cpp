// Engine defects found while writing the setplay library, each pinned by a test that
// failed before its fix.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;

Scenario msl(std::vector<ScenarioPlayer> ours, std::vector<ScenarioOpponent> opponents, Vec2 ball) {
  Scenario s = scenario_with(std::move(ours), std::move(opponents), ball);
  s.profile = "msl";
  return s;
}

std::string library_file(const std::string& name) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Scenario library_scenario(const std::string& name) {
  SCOPED_TRACE(name);
  return decoded_scenario(library_file(name));
}

// ---- 1. a kicker does not trap its own slow pass
TEST(Regression, ThrowInWithASlowPassInsteadOfTheDribbleFinishes) {
  std::string text = library_file("cambada_throw_in.setplay");
  const std::string dribble = "(dribble :region (pt :x 4.77 :y 5.08))";  // to the Replacer's spot
  const std::size_t at = text.find(dribble);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, dribble.size(), "(bto :players (list replacer) :type slow)");
  const Trace t = run(parse_one(text), library_scenario("cambada_throw_in.scenario.json"));
  EXPECT_EQ(t.summary.outcome, Outcome::finished) << t.summary.reason;
  EXPECT_EQ(t.summary.steps_visited, (std::vector<std::uint32_t>{0, 1, 2}));
  // The pass leaves the kicker: a few cycles on, the ball rolls on, away from its feet.
  const auto passes = t.events("pass");
  ASSERT_FALSE(passes.empty());
  const std::uint32_t kicker = passes[0]["player"], kicked = passes[0]["cycle"];
  for (const std::string& line : t.lines) {
    const nlohmann::json frame = nlohmann::json::parse(line);
    if (frame["type"] != "frame" || frame["cycle"] != kicked + 3) continue;
    const Vec2 ball{frame["ball"]["x"], frame["ball"]["y"]};
    for (const auto& player : frame["players"])
      if (player["team"] == "our" && player["number"] == kicker) {
        EXPECT_GT(distance(ball, Vec2{player["x"], player["y"]}), 0.25 + 0.3);
      }
    EXPECT_GT(length(Vec2{frame["ball"]["vx"], frame["ball"]["vy"]}), 0.5);
  }
}

TEST(Regression, KickerLetsItsSlowPassRollToTheReceiver) {
  Harness h(msl({{2, 0, 0}, {3, 1.7, 0}}, {}, {0.3, 0}));
  h.give(2, "(bto :players (list (player :team our :number 3)) :type slow)");
  h.advance(60);
  ASSERT_EQ(h.count_events("pass"), 1);
  EXPECT_GT(distance(h.sim().ball(), h.our(2).position), 1.0);
  ASSERT_NE(h.sim().ball_owner(), nullptr);
  EXPECT_EQ(h.sim().ball_owner()->number, 3u);
}

TEST(Regression, AKickerCannotTouchTheBallAtOnce) {
  Harness h(msl({{2, 0, 0}, {3, 1.7, 0}}, {}, {0.3, 0}));
  h.give(2, "(bto :players (list (player :team our :number 3)) :type slow)");
  h.advance(2);  // the kick goes in the first cycle
  ASSERT_EQ(h.count_events("pass"), 1);
  const Agent* owner = h.sim().ball_owner();
  EXPECT_TRUE(owner == nullptr || owner->number != 2u);
}

// ---- 2. a ball on the line at a set piece is placed and in play
TEST(Regression, ThesisCornerHasNoBallOutBeforeTheCorner) {
  const Trace t = run(parse_one(library_file("thesis_corner.setplay")), library_scenario("thesis_corner.scenario.json"));
  EXPECT_EQ(t.summary.outcome, Outcome::finished) << t.summary.reason;
  EXPECT_TRUE(t.events("ball_out").empty());
}

TEST(Regression, HoldingTheCornerBallDoesNotPushItOut) {
  Scenario s = scenario_with({{2, 52, 34}}, {}, {52, 34});
  s.play_mode = "ck_our";
  Harness h(s);
  h.give(2, "(hold)");
  h.advance(15);
  EXPECT_EQ(h.count_events("ball_out"), 0);
  EXPECT_EQ(h.sim().play_mode(), PlayMode::ck_our);
  EXPECT_NEAR(h.sim().ball().x, 52, 1e-6);
  EXPECT_NEAR(h.sim().ball().y, 34, 1e-6);
}

TEST(Regression, ABallOnTheLineIsInPlay) {
  Harness h(scenario_with({{2, 0, 0}}, {}, {10, 34.05}));  // less than a ball radius beyond
  h.advance(3);
  EXPECT_EQ(h.count_events("ball_out"), 0);
  EXPECT_EQ(h.sim().play_mode(), PlayMode::play_on);
}

TEST(Regression, BallOutFiresOncePerExit) {
  Harness h(scenario_with({{2, 0, 30}}, {}, {0.4, 30}));
  h.give(2, "(bto :region (pt :x 0.4 :y 50) :type fast)");
  h.advance(40);
  EXPECT_EQ(h.count_events("ball_out"), 1);
  EXPECT_EQ(h.sim().play_mode(), PlayMode::ki_opp);
}

// ---- 3. the opponents' set piece: our players keep off the ball
TEST(Regression, BarrierFinishesWhenAPlayerStartsBeyondTheBall) {
  const Trace t = run(parse_one(library_file("cambada_barrier.setplay")),
                      library_scenario("cambada_barrier.regression.scenario.json"));
  EXPECT_EQ(t.summary.outcome, Outcome::finished) << t.summary.reason;
}

TEST(Regression, OurPlayersGoRoundTheOpponentsSetPieceBall) {
  Scenario s = msl({{4, 0.5, 3.5}}, {{2, -1.6, 2.8, OpponentBehaviour::static_}}, {-2, 2.5});
  s.play_mode = "fk_opp";
  Harness h(s);
  const double keep = h.sim().profile().center_circle_radius;
  h.give(4, "(pos :region (pt :x -4.8 :y 1.5))");
  double closest = 1e9;
  for (int i = 0; i < 300; ++i) {
    h.advance(1);
    closest = std::min(closest, distance(h.our(4).position, h.sim().ball()));
    const Agent* owner = h.sim().ball_owner();
    EXPECT_TRUE(owner == nullptr || owner->team == Team::opp);
  }
  EXPECT_GT(closest, keep - 0.1);
  EXPECT_NEAR(h.sim().ball().x, -2, 1e-6);
  EXPECT_NEAR(h.sim().ball().y, 2.5, 1e-6);
  EXPECT_LT(distance(h.our(4).position, Vec2{-4.8, 1.5}), 0.5);
  EXPECT_EQ(h.sim().play_mode(), PlayMode::fk_opp);
}

TEST(Regression, OurPlayerInsideTheDistanceStepsBack) {
  Scenario s = msl({{4, -2.5, 2.5}}, {}, {-2, 2.5});
  s.play_mode = "ki_opp";
  Harness h(s);
  h.advance(60);
  EXPECT_GT(distance(h.our(4).position, h.sim().ball()), h.sim().profile().center_circle_radius - 0.1);
}

// ---- 4. the pass lane: the receiver's own spot is the receiver's
TEST(Regression, CornerKickPassesPastAnOpponentNearTheReplacer) {
  const Trace t = run(parse_one(library_file("cambada_corner_kick.setplay")),
                      library_scenario("cambada_corner_kick.regression.scenario.json"));
  EXPECT_EQ(t.summary.outcome, Outcome::finished) << t.summary.reason;
  EXPECT_EQ(t.events("pass").size(), 1u);
}

const char* kPass = "(canPassPl :from (player :team our :number 2) :to (player :team our :number 3))";

TEST(Regression, AnOpponentBesideTheReceiverDoesNotBlockThePass) {
  Harness h(scenario_with({{2, 0, 0}, {3, 20, 0}}, {{2, 20.8, 0.5, OpponentBehaviour::static_}}, {0.5, 0}));
  EXPECT_TRUE(h.holds(kPass));
}

TEST(Regression, AnOpponentInTheLaneStillBlocksThePass) {
  Harness h(scenario_with({{2, 0, 0}, {3, 20, 0}}, {{2, 10, 0.3, OpponentBehaviour::static_}}, {0.5, 0}));
  EXPECT_FALSE(h.holds(kPass));
}

// ---- 5. the goalkeeper takes no role
TEST(Regression, TheGoalkeeperIsNotGivenARole) {
  const Setplay s = parse_one(
      "(setplay :name t :players (list (playerRole :roleName back)) :steps (seq (step :id 0 "
      ":participants (list (at back (pt :x -50 :y 0))) :leadPlayer back :transitions (list (finish)))))");
  Scenario scenario = scenario_with({{1, -52, 0}, {5, 0, 0}}, {}, {0, 0});
  scenario.goalkeeper = 1;
  const Trace t = run(s, scenario);
  ASSERT_EQ(t.summary.roles.size(), 1u);
  EXPECT_EQ(t.summary.roles[0].second, 5u);
  scenario.goalkeeper.reset();
  EXPECT_EQ(run(s, scenario).summary.roles[0].second, 1u);
}

TEST(Regression, TheGoalkeeperFieldIsReadAndChecked) {
  const Scenario s = decoded_scenario(R"({"ourPlayers": [{"number": 1, "x": -50, "y": 0}], "goalkeeper": 1})");
  ASSERT_TRUE(s.goalkeeper.has_value());
  EXPECT_EQ(*s.goalkeeper, 1u);
  const Scenario again = decoded_scenario(scenario_to_json(s));
  EXPECT_EQ(again.goalkeeper, s.goalkeeper);
  const auto absent = parse_scenario(R"({"ourPlayers": [{"number": 1, "x": -50, "y": 0}], "goalkeeper": 7})");
  ASSERT_FALSE(absent);
  EXPECT_EQ(describe(absent.error()), "/goalkeeper: our player 7 is not in ourPlayers");
  const auto wrong = parse_scenario(R"({"goalkeeper": "one"})");
  ASSERT_FALSE(wrong);
  EXPECT_EQ(wrong.error().where, "/goalkeeper") << describe(wrong.error());
}

// ---- 6. a dribble by the taker restarts play
TEST(Regression, ADribbleSwitchesASetPieceToPlayOn) {
  Scenario s = scenario_with({{2, 0, 0}}, {}, {0.4, 0});
  s.play_mode = "fk_our";
  Harness h(s);
  h.give(2, "(dribble :region (pt :x 10 :y 0))");
  h.advance(5);
  EXPECT_EQ(h.sim().play_mode(), PlayMode::play_on);
  EXPECT_EQ(h.count_events("play_mode"), 1);
}

}  // namespace
}  // namespace setplay::preview
