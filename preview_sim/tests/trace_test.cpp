// The typed trace: every line the engine writes decodes to its record and encodes back to
// the same bytes; records sent to a record sink are the ones the line sink sees; bad
// lines are refused with the field named.
#include <fstream>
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

TEST(TypedTrace, EveryLineRoundTripsThroughTheDecoderAndTheEncoder) {
  const Setplay corner = parse_one(library_file("thesis_corner.setplay"));
  std::set<std::string> kinds;
  std::size_t lines = 0;
  for (const char* file : {"thesis_corner.scenario.json", "thesis_corner.blocked.scenario.json"}) {
    Scenario scenario;
    std::string error;
    ASSERT_TRUE(parse_scenario(library_file(file), scenario, error)) << error;
    scenario.comms = Comms{0.3, 1, 1};
    run_preview_records(corner, scenario, {}, [&](const TraceRecord& record, const std::string& line) {
      ++lines;
      EXPECT_EQ(encode_trace_record(record), line);
      std::string problem;
      const auto decoded = decode_trace_record(line, problem);
      EXPECT_TRUE(decoded) << problem << "\n" << line;
      if (decoded) {
        EXPECT_EQ(decoded->index(), record.index());
        EXPECT_EQ(encode_trace_record(*decoded), line);
        if (const auto* e = std::get_if<TraceEvent>(&*decoded)) kinds.insert(e->event);
      }
      return true;
    });
  }
  EXPECT_GT(lines, 50u);
  for (const char* kind : {"message", "message_resent", "message_heard", "message_lost", "belief", "step_entered",
                           "transition_fired", "pass", "play_mode", "abort"})
    EXPECT_TRUE(kinds.count(kind)) << kind;
}

TEST(TypedTrace, BadLinesNameTheField) {
  std::string error;
  EXPECT_FALSE(decode_trace_record("[1]", error));
  EXPECT_EQ(error, "not a JSON object");
  EXPECT_FALSE(decode_trace_record(R"({"type":"frame","cycle":-1})", error));
  EXPECT_EQ(error, "cycle: expected a whole number");
  EXPECT_FALSE(decode_trace_record(R"({"type":"summary","outcome":"won"})", error));
  EXPECT_EQ(error, "outcome: expected finished, aborted, timeout or error");
  EXPECT_FALSE(decode_trace_record(R"({"type":"event","cycle":1,"event":"belief","belief":{"step":"x"}})", error));
  EXPECT_EQ(error, "step: expected a whole number");
  EXPECT_FALSE(decode_trace_record(R"({"type":"gossip"})", error));
  EXPECT_EQ(error, "type: expected header, frame, event or summary");
}

}  // namespace
}  // namespace setplay::preview
