// The step machine: timing of waitTime and abortTime, transition order, abortCond,
// lead players, team messages, and the thesis corner end to end.
#include <functional>

#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;

using Messages = std::vector<std::string>;

Scenario two_players() { return scenario_with({{2, 0, 0}, {3, 10, 0}}, {}, {0.3, 0}); }

// A setplay with roles a (at 0,0) and b (at 10,0) and the given steps.
Setplay with_steps(const std::string& steps, const std::string& header = "") {
  return parse_one("(setplay :name t :id 3 " + header +
                   " :players (list (playerRole :roleName a) (playerRole :roleName b)) :steps (seq " + steps + "))");
}

const char* kStep0 = "(step :id 0 :participants (list (at a (pt :x 0 :y 0)) (at b (pt :x 10 :y 0))) :leadPlayer a ";

std::uint32_t cycle_of(const Trace& t, const std::string& event) {
  const auto events = t.events(event);
  return events.empty() ? 9999 : events.front()["cycle"].get<std::uint32_t>();
}

TEST(ThesisCorner, RunsToTheShotWithTheThesisMessages) {
  const Setplay corner = parse_one(thesis_corner());
  const Trace t = run(corner, default_scenario(corner, default_profile()));
  ASSERT_EQ(t.summary.outcome, Outcome::finished) << t.summary.reason;
  const auto& roles = t.summary.roles;
  ASSERT_EQ(roles.size(), 3u);
  const std::string cornerP = std::to_string(roles[0].second), receiver = std::to_string(roles[1].second),
                    shooter = std::to_string(roles[2].second);
  EXPECT_EQ(t.summary.messages, (Messages{"S0 " + cornerP + " " + receiver + " " + shooter, "0 1", "1 2", "-1 1"}));
  EXPECT_EQ(t.summary.steps_visited, (std::vector<std::uint32_t>{0, 1, 2}));
  // The lead player changes with the step, and each message comes from the lead.
  const auto entered = t.events("step_entered");
  ASSERT_EQ(entered.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(entered[i]["lead"].get<std::uint32_t>(), roles[i].second);
  const auto messages = t.events("message");
  EXPECT_EQ(messages[1]["sender"].get<std::uint32_t>(), roles[0].second);
  EXPECT_EQ(messages[2]["sender"].get<std::uint32_t>(), roles[1].second);
  EXPECT_EQ(messages[3]["sender"].get<std::uint32_t>(), roles[2].second);
  // waitTime 15 of step 0: the first pass goes at cycle 15.
  EXPECT_EQ(cycle_of(t, "pass"), 15u);
  EXPECT_EQ(t.events("goal").size(), 1u);
  // The header and the summary frame the trace; a frame per cycle in between. The default
  // scenario has the profile's default strategy: after the setplay (45 cycles) play goes
  // on under the formation to the time limit, and the summary stays the setplay's.
  EXPECT_NE(t.lines.front().find("\"type\":\"header\""), std::string::npos);
  EXPECT_NE(t.lines.back().find("\"type\":\"summary\""), std::string::npos);
  EXPECT_EQ(t.summary.cycles, 45u);
  int frames = 0, striker_after = 0;
  for (const auto& line : t.lines) {
    if (line.find("\"type\":\"frame\"") == std::string::npos) continue;
    const auto frame = nlohmann::json::parse(line);
    ++frames;
    if (frame["cycle"].get<std::uint32_t>() > t.summary.cycles)
      for (const auto& player : frame["players"]) striker_after += player.value("teamRole", "") == "striker";
  }
  EXPECT_EQ(frames, 601);
  EXPECT_EQ(striker_after, 600 - 45);  // one striker of ours in every frame after the setplay
  // Without the strategy the run ends with the setplay, a frame per cycle.
  Scenario alone = default_scenario(corner, default_profile());
  alone.strategy.reset();
  const Trace u = run(corner, alone);
  EXPECT_EQ(u.summary.cycles, 45u);
  EXPECT_EQ(u.text().find("teamRole"), std::string::npos);
  frames = 0;
  for (const auto& line : u.lines) frames += line.find("\"type\":\"frame\"") != std::string::npos;
  EXPECT_EQ(frames, 46);
}

TEST(Engine, TransitionsWaitForWaitTime) {
  const Trace t = run(with_steps(std::string(kStep0) + ":waitTime 7 :transitions (list (finish)))"), two_players());
  EXPECT_EQ(t.summary.outcome, Outcome::finished);
  EXPECT_EQ(cycle_of(t, "transition_fired"), 7u);
}

TEST(Engine, AbortTimeEndsAStepThatCannotProgress) {
  const Trace t = run(with_steps(std::string(kStep0) + ":abortTime 12 :transitions (list (finish :condition (false))))"),
                      two_players());
  EXPECT_EQ(t.summary.outcome, Outcome::aborted);
  EXPECT_EQ(cycle_of(t, "abort"), 12u);
  EXPECT_NE(t.summary.reason.find("abortTime"), std::string::npos) << t.summary.reason;
  EXPECT_EQ(t.summary.messages, (Messages{"S3 2 3", "-1 -1"}));
}

TEST(Engine, AbortTimeZeroMeansNoTimeout) {
  Scenario s = two_players();
  s.time_limit = 40;
  const Trace t = run(with_steps(std::string(kStep0) + ":abortTime 0 :transitions (list (finish :condition (false))))"), s);
  EXPECT_EQ(t.summary.outcome, Outcome::timeout);
  EXPECT_EQ(t.summary.cycles, 40u);
}

TEST(Engine, TheFirstTransitionThatHoldsFires) {
  const std::string steps = std::string(kStep0) +
                            ":transitions (list (nextStep :id 1 :condition (false)) (nextStep :id 2) (nextStep :id 1)))"
                            "(step :id 1 :leadPlayer a :transitions (list (abort)))"
                            "(step :id 2 :leadPlayer b :transitions (list (finish)))";
  const Trace t = run(with_steps(steps), two_players());
  EXPECT_EQ(t.summary.outcome, Outcome::finished);
  EXPECT_EQ(t.summary.steps_visited, (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(t.summary.messages, (Messages{"S3 2 3", "0 2", "-1 1"}));
  const auto fired = t.events("transition_fired");
  ASSERT_EQ(fired.size(), 2u);
  EXPECT_EQ(fired[0]["nextStep"], 2);
  EXPECT_EQ(t.events("step_entered")[1]["lead"], 3);  // b leads step 2
}

TEST(Engine, FiredTransitionsReportEverySubCondition) {
  const std::string steps = std::string(kStep0) +
                            ":transitions (list (finish :condition (or (false) (and (true) (not (false)))))))";
  const Trace t = run(with_steps(steps), two_players());
  const auto fired = t.events("transition_fired");
  ASSERT_EQ(fired.size(), 1u);
  const auto& c = fired[0]["condition"];
  EXPECT_EQ(c["cond"], "or");
  EXPECT_EQ(c["value"], true);
  ASSERT_EQ(c["operands"].size(), 2u);
  EXPECT_EQ(c["operands"][0]["value"], false);
  EXPECT_EQ(c["operands"][1]["cond"], "and");
  EXPECT_EQ(c["operands"][1]["operands"][1]["operands"][0]["cond"], "false");
}

TEST(Engine, AbortTransitionAborts) {
  const Trace t = run(with_steps(std::string(kStep0) + ":transitions (list (abort)))"), two_players());
  EXPECT_EQ(t.summary.outcome, Outcome::aborted);
  EXPECT_EQ(t.summary.messages.back(), "-1 -1");
}

TEST(Engine, AbortConditionIsCheckedEveryCycle) {
  const Trace t = run(with_steps(std::string(kStep0) + ":transitions (list (finish :condition (false))))",
                                 ":abortCond (time > 5)"),
                      two_players());
  EXPECT_EQ(t.summary.outcome, Outcome::aborted);
  EXPECT_EQ(t.summary.reason, "abortCond holds");
  EXPECT_EQ(cycle_of(t, "abort"), 6u);
}

TEST(Engine, AStepIsEnteredOnlyWhenItsConditionHolds) {
  const std::string steps = std::string(kStep0) + ":transitions (list (nextStep :id 1)))"
                                                  "(step :id 1 :condition (time >= 20) :leadPlayer b :transitions (list (finish)))";
  const Trace t = run(with_steps(steps), two_players());
  const auto entered = t.events("step_entered");
  ASSERT_EQ(entered.size(), 2u);
  EXPECT_EQ(entered[1]["cycle"], 20);
  EXPECT_EQ(t.summary.outcome, Outcome::finished);
}

TEST(Engine, TheCurrentStepsAbortTimeRunsWhileTheNextIsAwaited) {
  const std::string steps = std::string(kStep0) + ":abortTime 10 :transitions (list (nextStep :id 1)))"
                                                  "(step :id 1 :condition (false) :leadPlayer b :transitions (list (finish)))";
  const Trace t = run(with_steps(steps), two_players());
  EXPECT_EQ(t.summary.outcome, Outcome::aborted);
  EXPECT_EQ(cycle_of(t, "abort"), 10u);
  EXPECT_EQ(t.summary.steps_visited, (std::vector<std::uint32_t>{0}));
}

TEST(Engine, DirectivesCarryTheBallToTheNextStepsCondition) {
  // Step 1 needs b to own the ball: the pass of the transition brings it there.
  const std::string steps = std::string(kStep0) +
                            ":waitTime 2 :transitions (list (nextStep :id 1 :directives (list "
                            "(do :players a :actions (bto :players b)) (do :players b :actions (receiveBall))))))"
                            "(step :id 1 :condition (bowner :players b) :leadPlayer b :transitions (list (finish)))";
  Scenario onside = two_players();  // two of theirs deep: b is onside when a passes
  onside.opponents = {{1, 50, 30}, {2, 50, -30}};
  const Trace t = run(with_steps(steps), onside);
  EXPECT_EQ(t.summary.outcome, Outcome::finished) << t.summary.reason;
  EXPECT_GT(cycle_of(t, "step_entered") + 1, 0u);
  EXPECT_GT(t.events("step_entered")[1]["cycle"].get<int>(), 2);
}

TEST(Engine, DontForbidsAnAction) {
  const std::string steps = std::string(kStep0) +
                            ":abortTime 20 :transitions (list (nextStep :id 1 :directives (list "
                            "(do :players a :actions (bto :players b)) (dont :players a :actions (bto :players b))))))"
                            "(step :id 1 :condition (bowner :players b) :leadPlayer b :transitions (list (finish)))";
  const Trace t = run(with_steps(steps), two_players());
  EXPECT_TRUE(t.events("pass").empty());
  EXPECT_EQ(t.summary.outcome, Outcome::aborted);
}

TEST(Engine, UnsupportedActionsAreReportedNotIgnored) {
  const std::string steps = std::string(kStep0) +
                            ":transitions (list (nextStep :id 1 :directives (list (do :players a :actions (juggle))))))"
                            "(step :id 1 :condition (time > 3) :leadPlayer a :transitions (list (finish)))";
  const Trace t = run(with_steps(steps), two_players());
  const auto reported = t.events("unsupported_action");
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0]["text"], "unsupported action juggle by player 2");
}

TEST(Engine, ExplicitPlayersSendTheirNumbers) {
  const Setplay s = parse_one(R"((setplay :name e :players (list (player :team our :number 3) (playerRole :roleName a))
 :steps (seq (step :id 0 :participants (list (at a (pt :x 0 :y 0))) :leadPlayer (player :team our :number 3)
   :transitions (list (finish)))))
)");
  const Trace t = run(s, two_players());
  EXPECT_EQ(t.summary.messages, (Messages{"S0 3 2", "-1 1"}));
  EXPECT_EQ(t.events("message")[0]["sender"], 3);
}

TEST(Engine, TimeLimitEndsTheRunAsTimeout) {
  Scenario s = two_players();
  s.time_limit = 25;
  const Trace t = run(with_steps(std::string(kStep0) + ":transitions (list (finish :condition (false))))"), s);
  EXPECT_EQ(t.summary.outcome, Outcome::timeout);
  EXPECT_EQ(t.summary.cycles, 25u);
  PreviewOptions shorter;
  shorter.time_limit = 5;
  EXPECT_EQ(run(with_steps(std::string(kStep0) + ":transitions (list (finish :condition (false))))"), s, shorter).summary.cycles,
            5u);
}

TEST(Engine, ASinkThatSaysStopStopsTheRun) {
  const Setplay corner = parse_one(thesis_corner());
  int lines = 0;
  const PreviewSummary summary = run_preview(corner, default_scenario(corner, default_profile()), {},
                                             [&](const std::string&) { return ++lines < 4; });
  EXPECT_EQ(lines, 4);
  EXPECT_TRUE(summary.stopped_by_sink);
  EXPECT_EQ(summary.outcome, Outcome::aborted);
}

TEST(Engine, ImpossibleRunsAreErrorsWithReasons) {
  const Trace none = run(parse_one("(setplay :name empty :steps (seq))"), two_players());
  EXPECT_EQ(none.summary.outcome, Outcome::error);
  EXPECT_NE(none.summary.reason.find("no steps"), std::string::npos);
  PreviewOptions options;
  options.profile_override = "nosuchleague";
  const Trace profile = run(with_steps(std::string(kStep0) + ")"), two_players(), options);
  EXPECT_EQ(profile.summary.outcome, Outcome::error);
  EXPECT_NE(profile.lines.back().find("\"outcome\":\"error\""), std::string::npos);
}

TEST(Engine, TheMslProfileRunsTheSameMachine) {
  const Setplay s = parse_one(R"((setplay :name small :players (list (playerRole :roleName a) (playerRole :roleName b))
 :steps (seq (step :id 0 :participants (list (at a (pt :x 0 :y 0)) (at b (pt :x 4 :y 0))) :leadPlayer a :waitTime 25
   :transitions (list (nextStep :id 1 :condition (canPassPl :from a :to b)
     :directives (list (do :players a :actions (bto :players b)) (do :players b :actions (intercept))))))
  (step :id 1 :condition (bowner :players b) :leadPlayer b :transitions (list (finish)))))
)");
  const Trace t = run(s, default_scenario(s, *find_profile("msl")));
  EXPECT_EQ(t.summary.outcome, Outcome::finished) << t.summary.reason;
  EXPECT_EQ(cycle_of(t, "pass"), 25u);  // 25 cycles of 40 ms = 1 s
  EXPECT_NE(t.lines.front().find("\"profile\":\"msl\""), std::string::npos);
}

// ---- determinism
std::size_t trace_hash(const Trace& t) { return std::hash<std::string>{}(t.text()); }

Scenario noisy_eleven(std::uint64_t seed) {
  Scenario s = default_scenario(parse_one(thesis_corner()), default_profile());
  s.seed = seed;
  s.noise = {3.0, 0.1};
  s.our_players.push_back({1, -50, 0});
  s.opponents = {{1, 51, 0, OpponentBehaviour::keeper}, {2, 42, 22, OpponentBehaviour::mark_nearest},
                 {3, 38, 5, OpponentBehaviour::press_ball}, {4, 30, -10, OpponentBehaviour::static_}};
  return s;
}

TEST(Determinism, SameInputsGiveTheSameBytes) {
  const Setplay corner = parse_one(thesis_corner());
  const Trace a = run(corner, noisy_eleven(7));
  const Trace b = run(corner, noisy_eleven(7));
  EXPECT_EQ(trace_hash(a), trace_hash(b));
  EXPECT_EQ(a.text(), b.text());
}

TEST(Determinism, TheSeedChangesTheKicks) {
  const Setplay corner = parse_one(thesis_corner());
  const Trace a = run(corner, noisy_eleven(7));
  PreviewOptions reseeded;
  reseeded.seed = 8;
  const Trace b = run(corner, noisy_eleven(7), reseeded);
  EXPECT_NE(a.text(), b.text());
  EXPECT_NE(b.lines.front().find("\"seed\":8"), std::string::npos);
}

}  // namespace
}  // namespace setplay::preview
