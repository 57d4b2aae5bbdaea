// The preview under the two semantics (docs/preview.md, "Two semantics"): the trace names
// its semantics, the FC Portugal agent's rival starts and crashes, its bto aim, a library
// play that finishes under the thesis and never under the agent, and the executors'
// end messages over a lossy channel.
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;
using nlohmann::json;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
std::string fixture(const std::string& name) {
  return read_text(std::string(SETPLAY_SOURCE_DIR) + "/libs/preview/tests/fixtures/" + name);
}

PreviewOptions under(exec::SemanticsKind semantics) {
  PreviewOptions options;
  options.semantics = semantics;
  return options;
}
constexpr auto kThesis = exec::SemanticsKind::thesis;
constexpr auto kLibrary = exec::SemanticsKind::fcportugal;

json header(const Trace& t) { return json::parse(t.lines.front()); }

// The S messages sent, by sender.
std::map<std::uint32_t, std::string> starts_sent(const Trace& t) {
  std::map<std::uint32_t, std::string> out;
  for (const json& e : t.events("message"))
    if (e["text"].get<std::string>().starts_with("S")) out[e["sender"]] = e["text"];
  return out;
}

TEST(PreviewSemantics, TheTraceHeaderNamesItAndDecodesBack) {
  const Setplay corner = parse_one(thesis_corner());
  const Scenario scenario = default_scenario(corner, *find_profile("rcss2d"));
  for (const auto kind : {kThesis, kLibrary}) {
    const Trace t = run(corner, scenario, under(kind));
    const std::string name(exec::semantics_of(kind).name);
    EXPECT_EQ(header(t)["semantics"], name);
    const auto decoded = decode_trace_record(t.lines.front());
    ASSERT_TRUE(decoded) << decoded.error().message;
    EXPECT_EQ(std::get<TraceHeader>(*decoded).semantics, name);
  }
  // An older trace without the field is the thesis'.
  json old = header(run(corner, scenario));
  old.erase("semantics");
  const auto decoded = decode_trace_record(old.dump());
  ASSERT_TRUE(decoded) << decoded.error().message;
  EXPECT_EQ(std::get<TraceHeader>(*decoded).semantics, "thesis");
}

TEST(PreviewSemantics, TheFivedpoKickerAt34FinishesUnderTheThesisAndNeverUnderTheAgent) {
  // A copy of the library play before issue 22 fixed it (fixtures/README.md).
  const Setplay play = parse_one(fixture("fivedpo_free_kick.setplay"));
  const Scenario scenario = decoded_scenario(fixture("fivedpo_free_kick.scenario.json"));
  EXPECT_EQ(run(play, scenario, under(kThesis)).summary.outcome, Outcome::finished);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    PreviewOptions options = under(kLibrary);
    options.seed = seed;
    const Trace t = run(play, scenario, options);
    EXPECT_NE(t.summary.outcome, Outcome::finished) << "seed " << seed << ": " << t.summary.reason;
    for (const json& e : t.events("transition_fired")) EXPECT_NE(e["kind"], "finish") << e.dump();
  }
}

// kicker takes the ball; receiver's place is 2 m from it.
const char* kShortPass = R"((setplay :name shortPass :id 4
 :players (list (playerRole :roleName kicker) (playerRole :roleName receiver))
 :steps (seq
  (step :id 0 :abortTime 40 :condition (playm fk_our) :leadPlayer kicker
   :participants (list (at kicker (pt :x -0.5 :y 0)) (at receiver (pt :x 2 :y 0)))
   :transitions (list (finish :directives (list (do :players (list kicker) :actions (list (bto :players (list receiver))))))))))
)";

TEST(PreviewSemantics, ASecondRoleTwoMetresFromTheBallStartsARivalSetplay) {
  const Setplay play = parse_one(kShortPass);
  Scenario scenario = scenario_with({{1, -50, 0}, {7, -0.5, 0}, {8, 2, 0}}, {}, {0, 0});
  scenario.play_mode = "fk_our";
  const auto library = starts_sent(run(play, scenario, under(kLibrary)));
  EXPECT_EQ(library, (std::map<std::uint32_t, std::string>{{7, "S4 7 8"}, {8, "S4 8 7"}}));
  const auto thesis = starts_sent(run(play, scenario, under(kThesis)));
  EXPECT_EQ(thesis, (std::map<std::uint32_t, std::string>{{7, "S4 7 8"}}));
}

// The CAMBADA Toucher's shape: a dribble towards the replacer's position.
const char* kDribbleToMate = R"((setplay :name toucher :id 2
 :players (list (playerRole :roleName toucher) (playerRole :roleName replacer))
 :steps (seq
  (step :id 0 :leadPlayer toucher
   :participants (list (at toucher (pt :x 0 :y 0)) (at replacer (pt :x 30 :y 0)))
   :transitions (list (nextStep :id 1
     :directives (list (do :players (list toucher) :actions (list (dribble :region (pt :player replacer))))))))
  (step :id 1 :abortTime 50 :condition (bowner :players (list replacer)) :leadPlayer replacer
   :participants (list toucher replacer))))
)";

TEST(PreviewSemantics, ADribbleTargetOnAMateOutOfTheLeadsSightEndsInAgentCrash) {
  const Setplay play = parse_one(kDribbleToMate);
  const Scenario scenario = scenario_with({{1, -50, 0}, {2, 0, 0}, {3, 30, 0}}, {}, {0.5, 0});
  const Trace t = run(play, scenario, under(kLibrary));
  EXPECT_EQ(t.summary.outcome, Outcome::aborted);
  const auto aborts = t.events("abort");
  ASSERT_EQ(aborts.size(), 1u);
  EXPECT_EQ(aborts[0]["kind"], "agentCrash");
  EXPECT_NE(aborts[0]["reason"].get<std::string>().find("player 2"), std::string::npos) << aborts[0].dump();
  // The staffing was the library's: the toucher knows nobody within 20 m, so the
  // replacer is player 1, 50 m away.
  EXPECT_EQ(header(t)["roles"], (json{{"replacer", 1}, {"toucher", 2}}));
  // The thesis dribbles on.
  const Trace thesis = run(play, scenario, under(kThesis));
  EXPECT_TRUE(thesis.events("abort").empty() || thesis.events("abort")[0]["kind"] != "agentCrash");
}

TEST(PreviewSemantics, TheCrashedRobotStandsStill) {
  const Setplay play = parse_one(kDribbleToMate);
  Scenario scenario = scenario_with({{1, -50, 0}, {2, 0, 0}, {3, 30, 0}}, {}, {0.5, 0});
  scenario.strategy = default_strategy("rcss2d");  // play goes on after the setplay
  scenario.time_limit = 60;
  const Trace t = run(play, scenario, under(kLibrary));
  std::optional<Vec2> first;
  int frames_after = 0;
  const std::uint32_t crashed_at = t.events("abort").at(0)["cycle"];
  for (const std::string& line : t.lines) {
    const json j = json::parse(line);
    if (j["type"] != "frame" || j["cycle"].get<std::uint32_t>() <= crashed_at + 1) continue;
    for (const json& p : j["players"])
      if (p["team"] == "our" && p["number"] == 2) {
        const Vec2 at{p["x"].get<double>(), p["y"].get<double>()};
        if (!first) first = at;
        EXPECT_LT(distance(at, *first), 0.3) << "cycle " << j["cycle"];
        ++frames_after;
      }
  }
  EXPECT_GT(frames_after, 20);
}

TEST(PreviewSemantics, TheAgentsPassAimsHalfAMetrePastTheReceiverNotAlongItsRun) {
  double aim_error[2];
  int i = 0;
  for (const auto kind : {kThesis, kLibrary}) {
    Harness h(scenario_with({{7, 0, 0}, {9, 8, 0}}, {}, {0.3, 0}));
    h.sim().world().semantics = kind;
    h.give(9, "(pos :region (pt :x 8 :y 12))");  // the receiver runs across
    h.advance(3);
    const Vec2 receiver = h.our(9).position;
    const Vec2 ball = h.sim().ball();
    h.give(7, "(bto :players (list (player :team our :number 9)))");
    h.advance(1);
    const Vec2 v = h.sim().ball_velocity();
    const Vec2 aim = receiver + Vec2{0.5, 0} - ball;
    aim_error[i++] = std::fabs(std::atan2(v.y, v.x) - std::atan2(aim.y, aim.x));
  }
  // The thesis leads the receiver (by its run while the ball travels: 0.02 rad here); the
  // library kicks at where it is, + 0.5 m in x.
  EXPECT_GT(aim_error[0], 0.01) << aim_error[0];
  EXPECT_LT(aim_error[1], aim_error[0] / 4) << aim_error[1];
}

TEST(PreviewSemantics, OverALossyChannelEveryRobotThatHearsTheEndAgreesWithTheLead) {
  const Setplay corner = parse_one(read_text(std::string(SETPLAY_SOURCE_DIR) + "/setplays/thesis_corner.setplay"));
  int ends_heard = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Scenario s = decoded_scenario(read_text(std::string(SETPLAY_SOURCE_DIR) + "/setplays/thesis_corner.scenario.json"));
    s.comms = Comms{0.3, 0, 1};
    s.seed = seed;
    const Trace t = run(corner, s);
    const std::string expected_end = t.summary.outcome == Outcome::finished ? "-1 1" : "-1 -1";
    const std::string expected_phase = t.summary.outcome == Outcome::finished ? "finished" : "aborted";
    std::set<std::uint32_t> heard_end;
    for (const std::string& line : t.lines) {
      const json e = json::parse(line);
      if (e["type"] != "event") continue;
      if (e["event"] == "message" && e["text"].get<std::string>().starts_with("-1")) {
        EXPECT_EQ(e["text"], expected_end) << "seed " << seed;
      }
      if (e["event"] == "message_heard" && !e.contains("ignored") && e["text"].get<std::string>().starts_with("-1")) {
        EXPECT_EQ(e["text"], expected_end) << "seed " << seed;
        heard_end.insert(e["player"].get<std::uint32_t>());
        ++ends_heard;
      }
      // The belief a robot takes from the end is the lead's outcome.
      if (e["event"] == "belief" && heard_end.count(e["player"].get<std::uint32_t>())) {
        EXPECT_EQ(e["belief"]["phase"], expected_phase) << "seed " << seed << ": " << e.dump();
      }
    }
  }
  EXPECT_GT(ends_heard, 20);
}

}  // namespace
}  // namespace setplay::preview
