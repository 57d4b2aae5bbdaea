// A real trial's game log and logs as the preview's trace (rcss_trace.hpp). The logs
// here are written by hand in rcssserver's text form (version 6); the real ones, from a
// real rcssserver, are read by programs/helios_player/tests (make test-rcss).
#include "setplay/eval/rcss_trace.hpp"

#include <fstream>
#include <string>
#include <variant>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace setplay::eval::rcss {
namespace {
namespace fs = std::filesystem;

// Two players of ours, one of theirs and a slot no client holds (state 0, listed too); `time` the server's.
std::string show(int time, double bx, double by, double our1x, double their1x) {
  return "(show " + std::to_string(time) + " (pm 5) (tm setplay helios 0 0) ((b) " + std::to_string(bx) + " " +
         std::to_string(by) + " 0.5 0) ((l 1) 0 0x9 " + std::to_string(our1x) +
         " 1 0 0 90 0 (v h 90) (s 8000 1 1) (c 0 0 0 0 0 0 0 0 0 0 0)) ((l 2) 0 0x1 -10 5 0 0 -45 0 (v h 90) (s 8000 "
         "1 1) (c 0 0 0 0 0 0 0 0 0 0 0)) ((r 1) 0 0x9 " +
         std::to_string(their1x) +
         " 0 0 0 180 0 (v h 90) (s 8000 1 1) (c 0 0 0 0 0 0 0 0 0 0 0)) ((r 2) 0 0 -30 -37 0 0 0 0 (v h 90) (s 8000 1 "
         "1) (c 0 0 0 0 0 0 0 0 0 0 0)))\n";
}

TEST(Rcg, ShowLinesBecomeFramesWithTheBallAndEveryPlayer) {
  const std::string log = "ULG6\n(server_param (goal_width 14.02))\n(playmode 0 corner_kick_l)\n" + show(10, 52, 34, 51, 40) +
                          show(11, 50, 33, 50.5, 41);
  auto game = read_rcg(log, "t.rcg");
  ASSERT_TRUE(game) << game.error().message;
  EXPECT_EQ(game->version, 6);
  ASSERT_EQ(game->frames.size(), 2u);
  EXPECT_EQ(game->frames[1].time, 11);
  EXPECT_DOUBLE_EQ(game->frames[1].ball.x, 50);
  ASSERT_EQ(game->frames[0].players.size(), 3u);
  EXPECT_EQ(game->frames[0].players[0].side, 'l');
  EXPECT_TRUE(game->frames[0].players[0].goalie);
  EXPECT_FALSE(game->frames[0].players[1].goalie);
  EXPECT_EQ(game->frames[0].players[2].side, 'r');
  EXPECT_DOUBLE_EQ(game->frames[0].players[2].position.x, 40);
  ASSERT_EQ(game->play_modes.size(), 1u);
  EXPECT_EQ(game->play_modes[0].mode, "corner_kick_l");
}

TEST(Rcg, WhatIsNotAGameLogIsNamedWithItsLineAndColumn) {
  auto not_log = read_rcg("hello\n", "x.rcg");
  ASSERT_FALSE(not_log);
  EXPECT_EQ(not_log.error().message.rfind("x.rcg:1:1: not a text game log", 0), 0u) << not_log.error().message;
  auto json_log = read_rcg("[{\"version\":\"1\"}]\n", "j.rcg");
  ASSERT_FALSE(json_log);
  EXPECT_NE(json_log.error().message.find("game_log_version=6"), std::string::npos);
  auto old = read_rcg("ULG3\n", "o.rcg");
  ASSERT_FALSE(old);
  EXPECT_NE(old.error().message.find("o.rcg:1:4: game log version 3"), std::string::npos) << old.error().message;
  auto cut = read_rcg("ULG6\n" + show(1, 0, 0, 0, 0) + "(show 2 ((b) 1 2\n", "c.rcg");
  ASSERT_FALSE(cut);
  EXPECT_EQ(cut.error().message.rfind("c.rcg:3:", 0), 0u) << cut.error().message;
  EXPECT_NE(cut.error().message.find("not an s-expression"), std::string::npos);
  auto short_ball = read_rcg("ULG6\n(show 2 ((b) 1 2))\n", "b.rcg");
  ASSERT_FALSE(short_ball);
  EXPECT_EQ(short_ball.error().message, "b.rcg:2:1: a ball or player with too few numbers");
  EXPECT_FALSE(read_rcg("", "e.rcg"));
}

TEST(Rcg, ALogPastItsBoundsIsRefusedNotRead) {
  std::string log = "ULG6\n";
  const std::string line = "(show 1 ((b) 0 0 0 0))\n";
  log.reserve(log.size() + line.size() * (kMaxRcgFrames + 1));
  for (std::size_t k = 0; k <= kMaxRcgFrames; ++k) log += line;
  auto game = read_rcg(log, "big.rcg");
  ASSERT_FALSE(game);
  EXPECT_NE(game.error().message.find("more than 72000 cycles"), std::string::npos) << game.error().message;
}

class TrialFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("setplay-rcss-trace-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  fs::path dir_;
};

TEST_F(TrialFolder, ATrialBecomesTheTraceThePreviewPlayerReadsInTheScenariosNumbers) {
  // rcss numbers 1, 2 are the scenario's 1 and 10; the opponent's 1 is its 5.
  write("roster.json", R"({"version":1,"startTime":11,"playMode":"ck_our","setplay":"simpleCorner","setplayId":0,)"
                       R"("seed":7,"trial":3,"timeLimit":300,"ours":[1,10],"theirs":[5]})" "\n");
  write("trial.rcg", "ULG6\n(playmode 0 corner_kick_l)\n" + show(10, 52, 34, 51, 40) + show(11, 52, 34, 51, 40) +
                         show(12, 50, 33, 50.5, 41) + "(playmode 12 play_on)\n(team 13 setplay helios 1 0)\n" +
                         show(13, 45, 30, 50, 42) + show(14, 44, 30, 50, 42));
  write("events.jsonl",
        R"({"cycle":40,"player":2,"event":"started","setplay":"simpleCorner","roles":{"cornerP":2},"trialCycle":1})" "\n"
        R"({"cycle":40,"player":2,"event":"sent","text":"S0 2","trialCycle":1})" "\n"
        R"({"cycle":40,"player":2,"event":"step","step":0,"lead":2,"trialCycle":1})" "\n"
        R"({"cycle":41,"player":1,"event":"heard","text":"S0 2","sender":2,"trialCycle":2})" "\n"
        R"({"cycle":41,"player":2,"event":"air","air":"9S  02","trialCycle":2})" "\n"
        R"({"cycle":42,"player":2,"event":"transition","step":0,"kind":"finish","trialCycle":2})" "\n"
        R"({"event":"end","trialCycle":2})" "\n");
  write("result.json", R"({"trial":3,"outcome":"finished","cycles":2,"ourGoals":1,"stepsReached":[0]})" "\n");

  auto records = trial_trace(dir_);
  ASSERT_TRUE(records) << records.error().message;
  const auto& header = std::get<preview::TraceHeader>(records->front());
  EXPECT_EQ(header.engine, "rcssserver");
  EXPECT_EQ(header.setplay, "simpleCorner");
  EXPECT_EQ(header.trial, 3u);
  ASSERT_EQ(header.roles.size(), 1u);
  EXPECT_EQ(header.roles[0], (std::pair<std::string, std::uint32_t>{"cornerP", 10}));
  std::vector<preview::TraceFrame> frames;
  std::vector<preview::TraceEvent> events;
  for (const auto& r : *records) {
    if (const auto* f = std::get_if<preview::TraceFrame>(&r)) frames.push_back(*f);
    if (const auto* e = std::get_if<preview::TraceEvent>(&r)) events.push_back(*e);
  }
  // Frames from the start time to the trial's last cycle: times 11, 12, 13.
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_DOUBLE_EQ(frames[1].ball.x, 50);
  EXPECT_EQ(frames[0].play_mode, "ck_our");
  EXPECT_EQ(frames[2].play_mode, "play_on");
  ASSERT_EQ(frames[1].players.size(), 3u);
  EXPECT_EQ(frames[1].players[1].number, 10u);
  EXPECT_EQ(frames[1].players[1].role, "cornerP");
  EXPECT_EQ(frames[1].players[2].team, Team::opp);
  EXPECT_EQ(frames[1].players[2].number, 5u);
  EXPECT_EQ(frames[1].step, 0u);
  EXPECT_EQ(frames[1].lead, 10u);
  std::vector<std::string> names;
  for (const auto& e : events) names.push_back(std::string(preview::trace_event_name(e.event)) + "@" + std::to_string(e.cycle));
  EXPECT_EQ(names, (std::vector<std::string>{"started@1", "message@1", "step_entered@1", "message_heard@2",
                                             "transition_fired@2", "play_mode@2", "goal@2"}));
  EXPECT_EQ(events[3].sender, 10u);
  EXPECT_EQ(events[3].player, 1u);
  EXPECT_EQ(events[6].team, "our");
  const auto& summary = std::get<preview::PreviewSummary>(records->back());
  EXPECT_EQ(summary.outcome, preview::Outcome::finished);
  EXPECT_EQ(summary.steps_visited, std::vector<std::uint32_t>{0});
  EXPECT_EQ(summary.messages, std::vector<std::string>{"S0 2"});
  // What the player reads: each record encodes and decodes as a preview's does.
  for (const auto& r : *records) {
    auto back = preview::decode_trace_record(preview::encode_trace_record(r));
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(preview::encode_trace_record(*back), preview::encode_trace_record(r));
  }
}

TEST_F(TrialFolder, AFolderThatIsNoTrialSaysWhatIsMissing) {
  auto none = trial_trace(dir_);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("roster.json: cannot read"), std::string::npos) << none.error().message;
  write("roster.json", R"({"version":2})");
  auto wrong = trial_trace(dir_);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("not a trial's roster (version 1)"), std::string::npos);
  write("roster.json", R"({"version":1,"startTime":99,"ours":[1],"theirs":[]})");
  write("trial.rcg", "ULG6\n" + show(10, 0, 0, 0, 0));
  write("result.json", R"({"outcome":"timeout"})");
  write("events.jsonl", "");
  auto early = trial_trace(dir_);
  ASSERT_FALSE(early);
  EXPECT_NE(early.error().message.find("no cycle at or after the trial's start (time 99)"), std::string::npos);
  // A field of the wrong kind is a message, not an exception.
  write("roster.json", R"({"version":1,"startTime":"soon","ours":[1],"theirs":[]})");
  auto wrong_kind = trial_trace(dir_);
  ASSERT_FALSE(wrong_kind);
  EXPECT_NE(wrong_kind.error().message.find("a field of the wrong kind"), std::string::npos) << wrong_kind.error().message;
}

}  // namespace
}  // namespace setplay::eval::rcss
