// The typed trace: every line the engine writes decodes to its record and encodes back to
// the same bytes; records sent to a record sink are the ones the line sink sees; bad
// lines are refused with the field named.
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <set>
#include <variant>

#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;

std::string library_file(const std::string& name) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The blocked corner with its blocker standing still: the preview's `static` adversary,
// which the referee keeps 9.15 m off the ball, on the lane still. (helios-base's defender,
// the library file's, leaves the lane for its zone, as in rcssserver: docs/calibration.md.)
Scenario with_static_opponents(Scenario scenario) {
  for (ScenarioOpponent& o : scenario.opponents)
    if (o.behaviour != OpponentBehaviour::keeper) o.behaviour = OpponentBehaviour::static_;
  return scenario;
}

TEST(TypedTrace, EveryLineRoundTripsThroughTheDecoderAndTheEncoder) {
  const Setplay corner = parse_one(library_file("thesis_corner.setplay"));
  std::set<std::string> kinds;
  std::size_t lines = 0, frames_with_conditions = 0;
  for (const char* file : {"thesis_corner.scenario.json", "thesis_corner.blocked.scenario.json"}) {
    Scenario scenario = with_static_opponents(decoded_scenario(library_file(file)));
    scenario.comms = Comms{0.3, 1, 1};
    run_preview_records(corner, scenario, {}, [&](const TraceRecord& record, const std::string& line) {
      ++lines;
      EXPECT_EQ(encode_trace_record(record), line);
      const auto decoded = decode_trace_record(line);
      EXPECT_TRUE(decoded) << decoded.error().message << "\n" << line;
      if (decoded) {
        EXPECT_EQ(decoded->index(), record.index());
        EXPECT_EQ(encode_trace_record(*decoded), line);
        if (const auto* e = std::get_if<TraceEvent>(&*decoded)) kinds.insert(std::string(trace_event_name(e->event)));
        if (const auto* f = std::get_if<TraceFrame>(&*decoded); f && !f->conditions.empty()) ++frames_with_conditions;
      }
      return true;
    });
  }
  EXPECT_GT(lines, 50u);
  EXPECT_GT(frames_with_conditions, 20u);
  for (const char* kind : {"message", "message_resent", "message_heard", "message_lost", "belief", "step_entered",
                           "transition_fired", "pass", "play_mode", "abort"})
    EXPECT_TRUE(kinds.count(kind)) << kind;
}

// Frames carry the truth of what the lead's executor evaluated: in the blocked corner a
// static opponent stands in the lane, so step 0's only transition is false from its waitTime
// (15) to its abortTime (70); in the open corner it holds in the cycle it fires.
TEST(TypedTrace, FramesCarryTheTruthOfEveryConditionTheLeadEvaluated) {
  const Setplay corner = parse_one(library_file("thesis_corner.setplay"));
  for (const char* file : {"thesis_corner.blocked.scenario.json", "thesis_corner.scenario.json"}) {
    SCOPED_TRACE(file);
    const bool blocked = std::string(file).find("blocked") != std::string::npos;
    Scenario scenario = with_static_opponents(decoded_scenario(library_file(file)));
    std::map<std::uint32_t, std::map<std::string, bool>> truth;  // cycle -> path -> value
    std::optional<std::uint32_t> fired_at;
    const PreviewSummary summary = run_preview_records(corner, scenario, {}, [&](const TraceRecord& record, const std::string&) {
      if (const auto* f = std::get_if<TraceFrame>(&record)) {
        EXPECT_TRUE(std::is_sorted(f->conditions.begin(), f->conditions.end(),
                                   [](const TraceTruth& a, const TraceTruth& b) { return a.path < b.path; }));
        for (const TraceTruth& t : f->conditions) truth[f->cycle][t.path] = t.value;
      }
      if (const auto* e = std::get_if<TraceEvent>(&record); e && e->event == TraceEventKind::transition_fired && !fired_at)
        fired_at = e->cycle;
      return true;
    });
    EXPECT_EQ(truth[0], (std::map<std::string, bool>{{"step0", true}}));  // entered at once
    for (std::uint32_t cycle = 1; cycle < 15; ++cycle) EXPECT_TRUE(truth[cycle].empty()) << cycle;
    if (blocked) {
      EXPECT_EQ(summary.outcome, Outcome::aborted);
      EXPECT_FALSE(fired_at);
      for (std::uint32_t cycle = 15; cycle < 70; ++cycle)
        EXPECT_EQ(truth[cycle], (std::map<std::string, bool>{{"step0.t0", false}})) << cycle;
    } else {
      EXPECT_EQ(summary.outcome, Outcome::finished);
      ASSERT_TRUE(fired_at);
      EXPECT_EQ(truth[*fired_at]["step0.t0"], true);
      // Then step 1 is awaited: its and-condition, node by node, until the receiver has the ball.
      const auto& next = truth[*fired_at + 1];
      EXPECT_TRUE(next.count("step1") && next.count("step1.0") && next.count("step1.1"));
      EXPECT_FALSE(next.at("step1"));
    }
  }
}

TEST(TypedTrace, BadLinesNameTheField) {
  const auto message = [](std::string_view line) {
    const auto record = decode_trace_record(line);
    return record ? std::string("(decoded)") : record.error().message;
  };
  EXPECT_EQ(message("[1]"), "not a JSON object");
  EXPECT_EQ(message(R"({"type":"frame","cycle":-1})"), "cycle: expected a whole number");
  EXPECT_EQ(message(R"({"type":"summary","outcome":"won"})"), "outcome: expected finished, aborted, timeout or error");
  EXPECT_EQ(message(R"({"type":"event","cycle":1,"event":"belief","belief":{"step":"x"}})"), "step: expected a whole number");
  const std::string frame = R"({"type":"frame","cycle":1,"ball":{"x":0,"y":0},"players":[],"step":0,"conditions":)";
  EXPECT_EQ(message(frame + R"({"step0.t0":1}})"), "conditions.step0.t0: expected true or false");
  EXPECT_EQ(message(frame + R"({"step0.x":true}})"), "conditions.step0.x: expected a condition path (abortCond, stepN or stepN.tK, then .K per operand)");
  EXPECT_EQ(message(frame + R"([true]})"), "conditions: expected an object of condition path: true or false");
  const auto good = decode_trace_record(frame + R"({"step0.t0.1":false,"abortCond":true,"step0.t0":false}})");
  ASSERT_TRUE(good) << good.error().message;
  EXPECT_EQ(std::get<TraceFrame>(*good).conditions,
            (std::vector<TraceTruth>{{"abortCond", true}, {"step0.t0", false}, {"step0.t0.1", false}}));
  EXPECT_EQ(message(R"({"type":"gossip"})"), "type: expected header, frame, event or summary");
}

}  // namespace
}  // namespace setplay::preview
