// Every shot ends in a shot_ended event that says how (docs/preview.md, "The trace"), and
// after a setplay the possession watch says whether the ball stayed ours.
#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;

constexpr OpponentBehaviour kStatic = OpponentBehaviour::static_;
constexpr OpponentBehaviour kKeeper = OpponentBehaviour::keeper;

Scenario msl(std::vector<ScenarioPlayer> ours, std::vector<ScenarioOpponent> opponents, Vec2 ball) {
  Scenario s = scenario_with(std::move(ours), std::move(opponents), ball);
  s.profile = "msl";
  return s;
}

// The one shot_ended event of the harness' trace (a failure when there is not exactly one).
nlohmann::json shot_end(const Harness& h) {
  std::vector<nlohmann::json> ends;
  for (const std::string& line : h.lines)
    if (auto j = nlohmann::json::parse(line); j["type"] == "event" && j["event"] == "shot_ended") ends.push_back(j);
  EXPECT_EQ(ends.size(), 1u) << "shot_ended events";
  return ends.empty() ? nlohmann::json::object() : ends.front();
}

TEST(Shots, AnMslShotAtAnEmptyGoalEndsInAGoalEvent) {
  Harness h(msl({{3, 5, 0}}, {}, {5.4, 0}));
  h.give(3, "(shoot)");
  h.advance(60);
  EXPECT_EQ(h.count_events("goal"), 1);
  const auto end = shot_end(h);
  EXPECT_EQ(end["kind"], "goal");
  EXPECT_EQ(end["team"], "our");
  EXPECT_EQ(end["from"], 3);
  EXPECT_EQ(end["x"], 9);
}

TEST(Shots, AShotAtAKeeperInTheWayEndsInASave) {
  // The keeper covers the goal from 1 m in front of it; a shot from 5 m cannot pass him.
  Harness h(msl({{3, 4, 0}}, {{1, 8.2, 0, kKeeper}}, {4.4, 0}));
  h.give(3, "(shoot)");
  h.advance(60);
  EXPECT_EQ(h.count_events("goal"), 0);
  const auto end = shot_end(h);
  EXPECT_EQ(end["kind"], "saved");
  EXPECT_EQ(end["player"], 1);
}

TEST(Shots, AShotStoppedByAFieldPlayerEndsBlocked) {
  Harness h(msl({{3, 4, 0}}, {{5, 5.5, 0, kStatic}}, {4.4, 0}));
  h.give(3, "(shoot)");
  h.advance(60);
  const auto end = shot_end(h);
  EXPECT_EQ(end["kind"], "blocked");
  EXPECT_EQ(end["player"], 5);
}

// A keeper on its line with the ball shields it from the striker, on the field's side: it
// once put the ball in its own goal (a "save" followed by our goal).
TEST(Shots, AKeeperHoldingTheBallOnItsLineKeepsItOutOfTheGoal) {
  Harness h(msl({{3, 7.8, 0}}, {{1, 8.9, 0, kKeeper}}, {8.55, 0}));
  h.sim().refresh();
  ASSERT_EQ(h.sim().ball_owner(), &h.opp(1));
  h.advance(20);
  EXPECT_EQ(h.count_events("goal"), 0);
  EXPECT_LT(h.sim().ball().x, 9);
  EXPECT_EQ(h.sim().ball_owner(), &h.opp(1));
}

// The shot's kick, then the ball sent elsewhere by hand: where it goes decides the end.
nlohmann::json end_of_shot_sent(Vec2 velocity) {
  Harness h(msl({{3, 5, 0}}, {}, {5.4, 0}));
  h.give(3, "(shoot)");
  h.advance(1);
  EXPECT_EQ(h.count_events("shot"), 1);
  h.sim().world().world->set_ball(h.sim().ball(), velocity);
  h.sim().refresh();
  h.advance(200);
  return shot_end(h);
}

TEST(Shots, AShotPastThePostEndsWide) {
  const auto end = end_of_shot_sent({8, 4});
  EXPECT_EQ(end["kind"], "wide");
  EXPECT_EQ(end["x"], 9);
  EXPECT_GT(end["y"].get<double>(), 1);
}

TEST(Shots, AShotOverATouchLineEndsOut) { EXPECT_EQ(end_of_shot_sent({1, 8})["kind"], "out"); }

TEST(Shots, AShotThatDiesInTheFieldEndsShort) { EXPECT_EQ(end_of_shot_sent({0.5, 0})["kind"], "short"); }

// A long msl shot rolls for more than the 3 s of a finish's follow-through: the run goes
// on to its end (it once stopped at 3 s with the ball rolling and no event).
TEST(Shots, AFinishingShotPlaysOnToItsEndPastThreeSeconds) {
  const Setplay setplay = parse_one(R"((setplay :name longShot :players (list (playerRole :roleName s))
    :steps (seq (step :id 0 :participants (list (at s (pt :x -8 :y 0))) :leadPlayer s
      :transitions (list (finish :directives (list (do :players s :actions (shoot)))))))))");
  Scenario s = msl({{2, -8, 0}}, {}, {-7.6, 0});
  const Trace trace = run(setplay, s);
  ASSERT_EQ(trace.summary.outcome, Outcome::finished) << trace.summary.reason;
  const auto ends = trace.events("shot_ended");
  ASSERT_EQ(ends.size(), 1u) << trace.text();
  EXPECT_EQ(ends[0]["kind"], "goal");
  EXPECT_GT(trace.summary.cycles, 75u);  // 3 s of msl
  EXPECT_EQ(trace.summary.cycles, ends[0]["cycle"].get<std::uint32_t>());
}

const char* kHoldAndFinish = R"((setplay :name keep :players (list (playerRole :roleName k))
    :steps (seq (step :id 0 :participants (list (at k (pt :x 0 :y 0))) :leadPlayer k
      :transitions (list (finish))))))";

TEST(Possession, TheBallKeptForTheWatchIsKept) {
  PreviewOptions options;
  options.possession_cycles = 30;
  const Trace trace = run(parse_one(kHoldAndFinish), scenario_with({{2, 0, 0}}, {}, {0.3, 0}), options);
  const auto told = trace.events("possession");
  ASSERT_EQ(told.size(), 1u) << trace.text();
  EXPECT_EQ(told[0]["kind"], "kept");
  EXPECT_EQ(told[0]["cycle"], trace.summary.cycles + 30);
  EXPECT_EQ(trace.summary.outcome, Outcome::finished);
}

TEST(Possession, AnOpponentWhoGetsTheBallAfterTheSetplayMakesItLost) {
  // The setplay ends with a pass into an opponent's feet.
  const Setplay setplay = parse_one(R"((setplay :name giveAway :players (list (playerRole :roleName k))
    :steps (seq (step :id 0 :participants (list (at k (pt :x 0 :y 0))) :leadPlayer k
      :transitions (list (finish :directives (list (do :players k :actions (bto :region (pt :x 10 :y 0))))))))))");
  PreviewOptions options;
  options.possession_cycles = 100;
  Scenario s = scenario_with({{2, 0, 0}}, {{4, 10, 0, kStatic}}, {0.3, 0});
  const Trace trace = run(setplay, s, options);
  const auto told = trace.events("possession");
  ASSERT_EQ(told.size(), 1u) << trace.text();
  EXPECT_EQ(told[0]["kind"], "lost");
  EXPECT_LT(told[0]["cycle"].get<std::uint32_t>(), trace.summary.cycles + 100);
}

TEST(Possession, WithoutTheOptionNothingIsWatched) {
  const Trace trace = run(parse_one(kHoldAndFinish), scenario_with({{2, 0, 0}}, {}, {0.3, 0}));
  EXPECT_TRUE(trace.events("possession").empty());
}

}  // namespace
}  // namespace setplay::preview
