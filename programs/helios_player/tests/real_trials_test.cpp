// Real trials (make test-rcss): the library's rcss2d plays in a real rcssserver, our
// players against helios-base opponents, through eval::rcss::run_trial, with every
// trial's files kept and read back here.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "setplay/eval/cases.hpp"
#include "setplay/eval/rcss.hpp"
#include "setplay/eval/rcss_trace.hpp"
#include "setplay/eval/variations.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::eval::rcss {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Play {
  Document document;
  ScenarioFile scenario;
};

Play load(const std::string& name, const std::string& scenario_name) {
  Play play;
  play.document = parse(read(fs::path(SETPLAY_SOURCE_DIR) / "setplays" / (name + ".setplay"))).document;
  auto scenario = parse_scenario_file(read(fs::path(SETPLAY_SOURCE_DIR) / "setplays" / scenario_name));
  EXPECT_TRUE(scenario) << scenario_name;
  if (scenario) play.scenario = std::move(*scenario);
  // Against helios-base: their keeper in goal and two defenders in front of it (a line
  // for the offside rule), as well as the scenario's opponents. From the set piece on,
  // helios-base places them as it defends set pieces.
  auto& opponents = play.scenario.scenario.opponents;
  opponents.insert(opponents.begin(), {1, 50.5, 0, preview::OpponentBehaviour::keeper, 0});
  opponents.push_back({2, 42, -14, preview::OpponentBehaviour::static_, 0});
  opponents.push_back({3, 42, 14, preview::OpponentBehaviour::static_, 0});
  play.scenario.scenario.goalkeeper = 1;
  return play;
}

// What one trial left: its result and our players' logs, event by event.
struct Kept {
  TrialResult result;
  fs::path dir;
  std::vector<nlohmann::json> events;  // every player's, in file order
  std::vector<nlohmann::json> of(const std::string& event) const {
    std::vector<nlohmann::json> out;
    for (const auto& e : events)
      if (e.value("event", "") == event) out.push_back(e);
    return out;
  }
};

class RealTrials : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* player = std::getenv("SETPLAY_HELIOS_PLAYER");
    ASSERT_NE(player, nullptr) << "SETPLAY_HELIOS_PLAYER: the path of setplay-helios-player (ctest sets it)";
    auto stack = find_stack(player);
    ASSERT_TRUE(stack) << stack.error().message;
    options_.stack = *stack;
    options_.work_dir = fs::path(::testing::TempDir()) / ("rcss-" + std::to_string(getpid()));
    options_.keep_rcg = options_.work_dir / "kept";
    options_.max_cycles = 250;
  }
  void TearDown() override {
    stop_all();
    // A failed test's trials stay, for their logs.
    if (!HasFailure()) {
      std::error_code ec;
      fs::remove_all(options_.work_dir, ec);
    }
  }

  Kept run(const Play& play, std::uint64_t trial) {
    const EvalCase c{"test", "test", &play.document.setplays.front(), play.scenario.scenario, play.scenario.variations};
    Kept kept;
    kept.result = run_trial(options_, c, play.scenario.scenario.seed, trial, 0);
    kept.dir = *options_.keep_rcg / ("trial-" + std::to_string(trial));
    std::vector<fs::path> logs;
    for (const auto& entry : fs::directory_iterator(kept.dir))
      if (entry.path().extension() == ".jsonl" && entry.path().filename().string().starts_with("our-"))
        logs.push_back(entry.path());  // our players' own logs (events.jsonl is the trial's copy)
    std::sort(logs.begin(), logs.end());
    for (const fs::path& log : logs) {
      std::istringstream lines(read(log));
      for (std::string line; std::getline(lines, line);) kept.events.push_back(nlohmann::json::parse(line));
    }
    return kept;
  }

  Options options_;
};

// The participants (role -> number) from the starter's `started` event.
std::map<std::string, int> roles_of(const Kept& kept) {
  std::map<std::string, int> roles;
  const auto started = kept.of("started");
  if (!started.empty())
    for (const auto& [role, number] : started.front()["roles"].items()) roles[role] = number.get<int>();
  return roles;
}

// Every message a participant said was heard on the air by each other participant.
void expect_messages_heard(const Kept& kept) {
  const auto roles = roles_of(kept);
  std::set<int> participants;
  for (const auto& [role, number] : roles) participants.insert(number);
  std::map<std::pair<int, std::string>, bool> heard;  // (listener, text)
  for (const auto& e : kept.of("air"))
    if (e.contains("text")) heard[{e.value("player", 0), e.value("text", "")}] = true;
  bool start_said = false;
  for (const auto& e : kept.of("said")) {
    const int speaker = e.value("player", 0);
    const std::string text = e.value("text", "");
    if (!participants.count(speaker)) continue;
    start_said = start_said || text.starts_with("S");
    // The ends (`<s> -1`) go out after the setplay is over for the speaker: the
    // others may have left already; every start and step message must be heard.
    if (text.ends_with(" -1")) continue;
    for (int listener : participants) {
      if (listener == speaker) continue;
      const bool got = heard[std::make_pair(listener, text)];
      EXPECT_TRUE(got) << "player " << listener << " never heard <" << text << "> of player " << speaker;
    }
  }
  EXPECT_TRUE(start_said) << "no start message was said";
}

TEST_F(RealTrials, theThesisCornerStartsIsHeardAndEndsWithItsPlayersAlive) {
  const Play play = load("thesis_corner", "thesis_corner.scenario.json");
  const Kept kept = run(play, 0);
  // An error trial is a process that died, a wait that timed out, or a play not started.
  ASSERT_NE(kept.result.outcome, preview::Outcome::error) << trial_json(kept.result).dump();
  EXPECT_TRUE(fs::exists(kept.dir / "trial.rcg"));
  EXPECT_TRUE(fs::exists(kept.dir / "result.json"));
  const auto roles = roles_of(kept);
  ASSERT_EQ(roles.size(), 3u) << "the corner has three roles";
  EXPECT_FALSE(std::any_of(roles.begin(), roles.end(), [](const auto& r) { return r.second == 1; }))
      << "the goalie is never given a role";
  expect_messages_heard(kept);
  EXPECT_FALSE(kept.result.steps_reached.empty());
}

TEST_F(RealTrials, theFivedpoFreeKickStartsIsHeardAndEndsWithItsPlayersAlive) {
  const Play play = load("fivedpo_free_kick", "fivedpo_free_kick.scenario.json");
  const Kept kept = run(play, 0);
  ASSERT_NE(kept.result.outcome, preview::Outcome::error) << trial_json(kept.result).dump();
  EXPECT_EQ(roles_of(kept).size(), 3u);
  expect_messages_heard(kept);
  EXPECT_FALSE(kept.result.steps_reached.empty());
}

// The blocked corner's opponent stands 7.8 m from the ball, in the lane to the receiver.
// rcssserver's referee places every opponent outside 9.15 m of the ball each cycle of our
// set piece (what the preview does too, docs/calibration.md), and helios-base then moves
// it as it defends: the lane is not blocked for long, so the real play finishes as the
// open one does, where the old preview said 0 %.
TEST_F(RealTrials, theRefereeKeepsOpponentsOutsideTheDistanceUntilTheKick) {
  const Play blocked = load("thesis_corner", "thesis_corner.blocked.scenario.json");
  const Kept kept = run(blocked, 2);
  ASSERT_NE(kept.result.outcome, preview::Outcome::error) << trial_json(kept.result).dump();
  const auto game = read_rcg_file(kept.dir / "trial.rcg");
  ASSERT_TRUE(game) << game.error().message;
  std::size_t corner_frames = 0, first_play_on = game->frames.size(), set_up = game->frames.size();
  for (std::size_t m = 0; m < game->play_modes.size(); ++m) {
    const std::size_t end = m + 1 < game->play_modes.size() ? game->play_modes[m + 1].frame : game->frames.size();
    if (game->play_modes[m].mode == "play_on" && first_play_on == game->frames.size()) first_play_on = game->play_modes[m].frame;
    if (game->play_modes[m].mode != "corner_kick_l") continue;
    set_up = std::min(set_up, game->play_modes[m].frame + 2);
    // The trainer moves the players at the set piece's first two cycles; from then on the
    // referee has had its turn.
    for (std::size_t f = game->play_modes[m].frame + 2; f < end; ++f) {
      const RcgFrame& frame = game->frames[f];
      for (const RcgPlayer& p : frame.players) {
        if (p.side != 'r') continue;
        EXPECT_GE(distance(p.position, frame.ball), 9.15) << "cycle " << frame.time << ": opponent " << p.unum;
      }
      ++corner_frames;
    }
  }
  EXPECT_GT(corner_frames, 0u) << "the corner lasted no cycle after its set-up";
  ASSERT_LT(first_play_on, game->frames.size()) << "the corner was never taken";
  // helios-base then moves its field players as it defends: each goes somewhere from where
  // the referee left it. (Their keeper may hold its spot in goal when the play is short.)
  ASSERT_LT(set_up, game->frames.size());
  for (const RcgPlayer& p : game->frames[set_up].players) {
    if (p.side != 'r' || p.unum == 1) continue;
    double farthest = 0;
    for (std::size_t f = set_up; f < game->frames.size(); ++f)
      for (const RcgPlayer& q : game->frames[f].players)
        if (q.side == 'r' && q.unum == p.unum) farthest = std::max(farthest, distance(p.position, q.position));
    EXPECT_GT(farthest, 0.5) << "opponent " << p.unum << " never moved";
  }
}

// The starter reads the case base to choose and writes the try when the play has ended,
// as in a game: one try of the corner, a failure when it did not finish.
TEST_F(RealTrials, theStarterRecordsItsTryInTheCaseBase) {
  const Play play = load("thesis_corner", "thesis_corner.scenario.json");
  const fs::path cbr = options_.work_dir / "cbr.conf";
  fs::create_directories(options_.work_dir);
  std::ofstream(cbr) << "";
  options_.cbr_file = cbr;
  const Kept kept = run(play, 4);
  ASSERT_NE(kept.result.outcome, preview::Outcome::error) << trial_json(kept.result).dump();
  const auto started = kept.of("started");
  ASSERT_EQ(started.size(), 1u);
  const int starter = started.front().value("player", 0);
  // The starter's own end of the play, if it came before the trial ended.
  std::optional<bool> failed;
  for (const auto& e : kept.events)
    if (e.value("player", 0) == starter && (e.value("event", "") == "finished" || e.value("event", "") == "aborted")) {
      failed = e.value("event", "") == "aborted";
      break;
    }
  const auto base = parse_case_base(read(cbr));
  ASSERT_TRUE(base) << cbr << ":" << base.error().where << ": " << base.error().message;
  const double tries = weighted_tries(*base, "simpleCorner", features_at(*find_profile("rcss2d"),
                                                                          play.scenario.scenario.ball, "ck_our", "any"));
  if (!failed) {
    EXPECT_EQ(tries, 0) << "nothing recorded before the play ended";
    std::cout << "the trial ended before the starter's play did: nothing to record\n";
    return;
  }
  std::cout << "the starter's play " << (*failed ? "aborted" : "finished") << "; cbr.conf:\n" << read(cbr);
  EXPECT_GT(tries, 0) << "the try is in the case base: " << read(cbr);
  const std::string text = read(cbr);
  EXPECT_NE(text.find(":setplayName simpleCorner"), std::string::npos) << text;
  EXPECT_NE(text.find(":numTries 1 :numFail " + std::string(*failed ? "1" : "0")), std::string::npos) << text;
}

}  // namespace
}  // namespace setplay::eval::rcss
