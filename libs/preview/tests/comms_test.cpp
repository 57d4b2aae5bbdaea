// The team messages over the simulated channel (docs/preview.md, "Team messages"): the
// scenario's comms settings, lost and delayed messages in the trace, and outcomes that
// follow the executors' rules when messages go missing (loss 0.3 and 1 on the thesis corner).
#include <fstream>
#include <set>
#include <sstream>

#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;
using nlohmann::json;

std::string library_file(const std::string& name) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Scenario corner_scenario(double loss, std::uint32_t delay = 0, std::uint64_t seed = 1) {
  Scenario s = decoded_scenario(library_file("thesis_corner.scenario.json"));
  s.comms = Comms{loss, delay, 1};
  s.seed = seed;
  return s;
}

std::vector<json> parsed(const Trace& t) {
  std::vector<json> out;
  for (const std::string& line : t.lines) out.push_back(json::parse(line));
  return out;
}

TEST(CommsScenario, DecodesChecksAndWritesBack) {
  const Scenario s = decoded_scenario(R"({"comms": {"loss": 0.3, "delayCycles": 2, "perCycle": 1}})");
  ASSERT_TRUE(s.comms);
  EXPECT_EQ(s.comms->loss, 0.3);
  EXPECT_EQ(s.comms->delay_cycles, 2u);
  EXPECT_EQ(s.comms->per_cycle, 1u);
  const Scenario back = decoded_scenario(scenario_to_json(s));
  ASSERT_TRUE(back.comms);
  EXPECT_EQ(back.comms->delay_cycles, 2u);
  const auto where = [](std::string_view text) {
    const Result<Scenario> refused = parse_scenario(text);
    return refused ? std::string("(decoded)") : refused.error().where;
  };
  EXPECT_EQ(where(R"({"comms": {"loss": 1.5}})"), "/comms/loss");
  EXPECT_EQ(where(R"({"comms": {"lag": 1}})"), "/comms/lag");
  EXPECT_EQ(where(R"({"comms": {"delayCycles": -1}})"), "/comms/delayCycles");
  EXPECT_EQ(default_comms("rcss2d").per_cycle, 1u);
  EXPECT_EQ(default_comms("msl").per_cycle, 0u);
  EXPECT_EQ(default_comms("msl").loss, 0.0);
}

// The rule: a robot learns of a transition only by hearing it. Every robot but the one
// that fired it starts awaiting the next step in a cycle in which it heard "<s> <n>".
void expect_transitions_learnt_by_message(const std::vector<json>& lines, const std::string& what) {
  std::map<std::uint32_t, std::optional<std::uint32_t>> awaited;  // by player
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const json& line = lines[i];
    if (line["type"] != "event" || line["event"] != "belief") continue;
    const std::uint32_t player = line["player"];
    const json& belief = line["belief"];
    std::optional<std::uint32_t> now;
    if (!belief["awaited"].is_null()) now = belief["awaited"].get<std::uint32_t>();
    const bool newly = now && *now > 0 && awaited[player] != now;
    awaited[player] = now;
    if (!newly) continue;
    bool fired = false, heard = false;
    for (std::size_t k = 0; k < i; ++k) {
      const json& e = lines[k];
      if (e["type"] != "event" || e["cycle"] != line["cycle"]) continue;
      if (e["event"] == "message" && e["sender"] == player && e["text"].get<std::string>().ends_with(" " + std::to_string(*now)))
        fired = true;
      if (e["event"] == "message_heard" && e["player"] == player && !e.contains("ignored") &&
          e["text"].get<std::string>().ends_with(" " + std::to_string(*now)))
        heard = true;
    }
    EXPECT_TRUE(fired || heard) << what << ": player " << player << " awaits step " << *now << " at cycle "
                                << line["cycle"] << " without having heard it";
  }
}

TEST(CommsLoss, ThirtyPercentLossShowsInTheTraceAndTheRulesHold) {
  const Setplay corner = parse_one(library_file("thesis_corner.setplay"));
  int runs_with_losses = 0, finished = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Trace t = run(corner, corner_scenario(0.3, 0, seed));
    const auto lines = parsed(t);
    const std::string what = "seed " + std::to_string(seed);
    int lost = 0;
    std::set<std::string> sent;
    for (const json& line : lines) {
      if (line["type"] != "event") continue;
      if (line["event"] == "message" || line["event"] == "message_resent") sent.insert(line["text"]);
      if (line["event"] == "message_lost") {
        ++lost;
        EXPECT_TRUE(sent.count(line["text"])) << what << ": lost before it was sent: " << line.dump();
        EXPECT_TRUE(line["reason"] == "lost" || line["reason"] == "channel full") << line.dump();
      }
    }
    runs_with_losses += lost > 0;
    expect_transitions_learnt_by_message(lines, what);
    // The outcome follows from the rules: a finish is the shooter's, an abort names its rule.
    if (t.summary.outcome == Outcome::finished) {
      ++finished;
      EXPECT_EQ(t.summary.reason, "step 2 finished") << what;
      EXPECT_EQ(t.summary.steps_visited, (std::vector<std::uint32_t>{0, 1, 2})) << what;
    } else {
      EXPECT_EQ(t.summary.outcome, Outcome::aborted) << what;
      EXPECT_NE(t.summary.reason.find("abortTime"), std::string::npos) << what << ": " << t.summary.reason;
    }
  }
  EXPECT_EQ(runs_with_losses, 20);
  // The lead's re-sends make up for most losses.
  EXPECT_GE(finished, 15);
}

TEST(CommsLoss, WhenEveryMessageIsLostNobodyJoinsAndTheLeadGivesUpAtTheAbortTime) {
  const Setplay corner = parse_one(library_file("thesis_corner.setplay"));
  const Trace t = run(corner, corner_scenario(1.0));
  EXPECT_EQ(t.summary.outcome, Outcome::aborted);
  EXPECT_NE(t.summary.reason.find("outlived its abortTime of 70 cycles"), std::string::npos) << t.summary.reason;
  const std::uint32_t cornerP = t.summary.roles.at(0).second;
  int heard = 0, lost = 0;
  for (const json& line : parsed(t)) {
    if (line["type"] == "event" && line["event"] == "message_heard") ++heard;
    if (line["type"] == "event" && line["event"] == "message_lost") ++lost;
    if (line["type"] == "event" && line["event"] == "belief") {
      EXPECT_EQ(line["player"], cornerP) << line.dump();
    }
    if (line["type"] == "frame")
      for (const json& player : line["players"])
        if (player["team"] == "our" && player["number"] != cornerP) {
          EXPECT_FALSE(player.contains("belief"));
        }
  }
  EXPECT_EQ(heard, 0);
  EXPECT_GT(lost, 10);
}

TEST(CommsDelay, MessagesAreHeardTheirDelayLater) {
  const Setplay corner = parse_one(library_file("thesis_corner.setplay"));
  const Trace t = run(corner, corner_scenario(0, 3));
  std::map<std::string, std::uint32_t> sent_at;
  int checked = 0;
  for (const json& line : parsed(t)) {
    if (line["type"] != "event") continue;
    if (line["event"] == "message") sent_at[line["text"]] = line["cycle"];
    if (line["event"] == "message_heard" && !line.contains("ignored") && sent_at.count(line["text"])) {
      EXPECT_GE(line["cycle"].get<std::uint32_t>(), sent_at[line["text"]] + 3) << line.dump();
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(CommsBelief, FramesCarryEveryRobotsBelief) {
  const Setplay corner = parse_one(library_file("thesis_corner.setplay"));
  const Trace t = run(corner, corner_scenario(0));
  bool seen = false;
  for (const json& line : parsed(t)) {
    if (line["type"] != "frame" || line["step"].is_null()) continue;
    for (const json& player : line["players"]) {
      if (player["team"] != "our" || !player.contains("role")) continue;
      ASSERT_TRUE(player.contains("belief")) << player.dump();
      // No loss, no delay: everyone believes what the lead believes.
      EXPECT_EQ(player["belief"]["step"], line["step"]) << line.dump();
      EXPECT_EQ(player["belief"]["lead"], line["lead"]) << line.dump();
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace setplay::preview
