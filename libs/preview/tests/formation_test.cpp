// Formations in the preview (docs/formations.md): the backup-striker rule in time, play
// after the setplay under the formations, set-piece roles in the trace, the scenario's
// strategy file, and determinism.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "formation_players.hpp"
#include "setplay/preview/measures.hpp"
#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;
namespace fs = std::filesystem;

const fs::path library_dir = fs::path(SETPLAY_SOURCE_DIR) / "setplays";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::shared_ptr<const team::Strategy> msl_strategy() {
  auto strategy = default_strategy("msl");
  EXPECT_NE(strategy, nullptr);
  return strategy;
}

Scenario library_scenario(const std::string& name) {
  SCOPED_TRACE(name);
  return decoded_scenario(read_text(library_dir / (name + ".scenario.json")));
}

Setplay library_setplay(const std::string& name) { return parse_one(read_text(library_dir / (name + ".setplay"))); }

TEST(Formation, TheProfilesDefaultStrategiesAreTheShippedFiles) {
  auto msl = default_strategy("msl");
  ASSERT_NE(msl, nullptr);
  auto from_file = decode_strategy_text(read_text(library_dir / "cambada_2008.strategy.json"));
  ASSERT_TRUE(from_file.ok()) << from_file.error().message;
  EXPECT_EQ(*msl, *from_file);
  auto rcss = default_strategy("rcss2d");
  ASSERT_NE(rcss, nullptr);
  EXPECT_EQ(rcss->our_formation().positionings.size(), 10u);
  EXPECT_EQ(default_strategy("nosuch"), nullptr);
}

TEST(Formation, TheBackupStrikerStepsInAfterTheBallStaysBehindTheStrikerForTwoSeconds) {
  // Ball at (1, 0); robot 2 at (1.5, 0) is nearest: the striker, with the ball behind
  // it (nearer our goal). Robot 3 is the supporter nearest the ball, robot 4 farther.
  Scenario scenario = scenario_with({{1, -8.5, 0}, {2, 1.5, 0}, {3, -1, 1}, {4, -5, -3}}, {}, {1, 0});
  scenario.profile = "msl";
  scenario.goalkeeper = 1;
  Harness h(scenario);
  const auto strategy = msl_strategy();
  std::vector<std::string> lines;
  std::uint32_t cycle = 0;
  TraceWriter trace([&](const TraceRecord&, const std::string& line) { lines.push_back(line); return true; }, cycle);
  FormationPlayers players(h.sim().world(), trace, *strategy, Comms{}, 1);
  const int backup_after = static_cast<int>(std::lround(2.0 / 0.04));  // 50 cycles
  for (int k = 1; k <= backup_after + 5; ++k) {
    players.update(true);  // the world stands still: only time passes
    EXPECT_EQ(h.our(1).team_role, "goalie");
    EXPECT_EQ(h.our(2).team_role, "striker") << k;
    EXPECT_EQ(h.our(4).team_role, "supporter") << k;
    EXPECT_EQ(h.our(3).team_role, k < backup_after ? "supporter" : "backupStriker") << "cycle " << k;
  }
  // A role change is an event.
  int changes = 0;
  for (const std::string& line : lines)
    if (line.find("\"role_changed\"") != std::string::npos && line.find("\"kind\":\"backupStriker\"") != std::string::npos)
      ++changes;
  EXPECT_EQ(changes, 1);
  // The ball in front of the striker again: the clock starts over.
  h.sim().world().world->set_ball({2.5, 0}, {0, 0});
  h.sim().refresh();
  players.update(true);
  EXPECT_EQ(h.our(3).team_role, "supporter");
  h.sim().world().world->set_ball({1.2, 0}, {0, 0});
  h.sim().refresh();
  for (int k = 1; k < backup_after; ++k) {
    players.update(true);
    EXPECT_EQ(h.our(3).team_role, "supporter") << k;
  }
  players.update(true);
  EXPECT_EQ(h.our(3).team_role, "backupStriker");
}

TEST(Formation, DuringTheSetplayTheOthersAreSupportersAtTheirTargetsClearOfTheBall) {
  Scenario scenario = library_scenario("cambada_free_kick");
  scenario.strategy = msl_strategy();
  PreviewOptions options;
  options.time_limit = 400;
  const Trace trace = run(library_setplay("cambada_free_kick"), scenario, options);
  EXPECT_EQ(trace.summary.outcome, Outcome::finished) << trace.summary.reason;
  bool saw_supporter = false, saw_opponent_target = false, saw_open_play_striker = false;
  std::uint32_t last_cycle = 0;
  for (const std::string& line : trace.lines) {
    auto record = decode_trace_record(line);
    ASSERT_TRUE(record) << record.error().message;
    const auto* frame = std::get_if<TraceFrame>(&*record);
    if (!frame) continue;
    last_cycle = frame->cycle;
    for (const TracePlayer& p : frame->players) {
      if (p.team == Team::our && p.number == 4 && frame->cycle <= trace.summary.cycles && frame->cycle > 0) {
        // Robot 4 is in no role of the setplay: a supporter with a positioning.
        EXPECT_EQ(p.team_role, "supporter") << frame->cycle;
        EXPECT_FALSE(p.positioning.empty());
        ASSERT_TRUE(p.target);
        if (frame->play_mode != "play_on") {
          // The target was chosen a cycle before this frame's ball (which may have rolled a little).
          EXPECT_GE(distance(*p.target, frame->ball), 2.0 - 0.05);
        }
        saw_supporter = true;
      }
      if (p.team == Team::our && p.number == 2 && frame->cycle > 0 && frame->cycle < 10) {
        EXPECT_EQ(p.team_role, "toucher");
      }
      if (p.team == Team::opp && p.number != 1 && p.target) saw_opponent_target = true;
      if (p.team == Team::opp && p.number == 1 && frame->cycle > 0) {
        EXPECT_EQ(p.team_role, "goalie");
      }
      if (p.team == Team::our && frame->cycle > trace.summary.cycles && p.team_role == "striker") saw_open_play_striker = true;
    }
  }
  EXPECT_TRUE(saw_supporter);
  EXPECT_TRUE(saw_opponent_target);
  EXPECT_TRUE(saw_open_play_striker);
  // Play goes on to the time limit; the summary stays the setplay's.
  EXPECT_EQ(last_cycle, 400u);
  EXPECT_LT(trace.summary.cycles, 400u);
  EXPECT_FALSE(trace.events("role_changed").empty());
}

TEST(Formation, TheSetPieceRolesTheSetplayNamesAreReportedAsThePaperAssignsThem) {
  Scenario scenario = library_scenario("cambada_free_kick");
  scenario.strategy = msl_strategy();
  PreviewOptions options;
  options.time_limit = 50;
  const Trace trace = run(library_setplay("cambada_free_kick"), scenario, options);
  const auto events = trace.events("set_piece_role");
  ASSERT_EQ(events.size(), 2u);
  // Ball (4.5, -2.5): robot 2 (4.06, -2.74) is nearest, the toucher; robot 3 next.
  EXPECT_EQ(events[0]["player"], 2);
  EXPECT_EQ(events[0]["kind"], "toucher");
  EXPECT_EQ(events[1]["player"], 3);
  EXPECT_EQ(events[1]["kind"], "replacer");
  EXPECT_NE(events[1]["text"].get<std::string>().find("replacer=3"), std::string::npos);
}

TEST(Formation, WithoutAStrategyNothingChanges) {
  Scenario scenario = library_scenario("cambada_free_kick");
  const Trace plain = run(library_setplay("cambada_free_kick"), scenario);
  EXPECT_TRUE(plain.events("role_changed").empty());
  EXPECT_TRUE(plain.events("set_piece_role").empty());
  EXPECT_EQ(plain.text().find("teamRole"), std::string::npos);
  const auto last_frame = decode_trace_record(plain.lines[plain.lines.size() - 2]);
  ASSERT_TRUE(last_frame) << last_frame.error().message;
  EXPECT_EQ(plain.summary.cycles, std::get<TraceFrame>(*last_frame).cycle);
}

TEST(Formation, AnOpponentGivenAMovingBehaviourKeepsItUnderTheStrategy) {
  // The editor's "+ Opponent" marks (mark_nearest): a default scenario plays the profile's
  // strategy, and that must not take away the behaviour the user chose. A static opponent
  // (the file's default) plays the formation.
  Scenario scenario = library_scenario("cambada_free_kick");
  scenario.strategy = msl_strategy();
  ASSERT_GE(scenario.opponents.size(), 3u);
  ASSERT_EQ(scenario.opponents[1].behaviour, OpponentBehaviour::static_);
  scenario.opponents[2].behaviour = OpponentBehaviour::mark_nearest;
  const std::uint32_t follower = scenario.opponents[1].number, marker = scenario.opponents[2].number;
  PreviewOptions options;
  options.time_limit = 300;
  const Trace trace = run(library_setplay("cambada_free_kick"), scenario, options);
  bool follower_had_positioning = false;
  for (const std::string& line : trace.lines) {
    auto record = decode_trace_record(line);
    ASSERT_TRUE(record) << record.error().message;
    const auto* frame = std::get_if<TraceFrame>(&*record);
    if (!frame || frame->cycle == 0) continue;
    for (const TracePlayer& p : frame->players) {
      if (p.team != Team::opp) continue;
      if (p.number == marker) {
        EXPECT_TRUE(p.positioning.empty()) << frame->cycle;
        EXPECT_TRUE(p.team_role.empty()) << frame->cycle;
        EXPECT_FALSE(p.target) << frame->cycle;
      }
      if (p.number == follower && !p.positioning.empty()) follower_had_positioning = true;
    }
  }
  EXPECT_TRUE(follower_had_positioning);
  for (const auto& e : trace.events("role_changed")) EXPECT_FALSE(e["team"] == "opp" && e["player"] == marker);
}

TEST(Formation, TracesWithFormationsAreDeterministic) {
  Scenario scenario = library_scenario("cambada_free_kick");
  scenario.strategy = msl_strategy();
  scenario.comms = Comms{0.3, 0, 0};  // beliefs that differ: message loss draws too
  PreviewOptions options;
  options.time_limit = 600;
  const Trace first = run(library_setplay("cambada_free_kick"), scenario, options);
  const Trace second = run(library_setplay("cambada_free_kick"), scenario, options);
  EXPECT_EQ(first.text(), second.text());
  options.seed = 2;
  const Trace other = run(library_setplay("cambada_free_kick"), scenario, options);
  EXPECT_NE(first.text(), other.text());
}

TEST(Formation, TheScenarioNamesItsStrategyFileRelativeToItself) {
  const fs::path dir = fs::temp_directory_path() / ("formation_test_" + std::to_string(::getpid()));
  fs::create_directories(dir / "plays");
  fs::copy_file(library_dir / "cambada_2008.strategy.json", dir / "team.strategy.json", fs::copy_options::overwrite_existing);
  Scenario scenario = decoded_scenario(R"({"profile": "msl", "strategy": "../team.strategy.json"})");
  EXPECT_EQ(scenario.strategy_file, "../team.strategy.json");
  EXPECT_EQ(nlohmann::json::parse(scenario_to_json(scenario))["strategy"], "../team.strategy.json");
  ASSERT_TRUE(load_strategy(scenario, (dir / "plays" / "x.scenario.json").string()).ok());
  ASSERT_NE(scenario.strategy, nullptr);
  EXPECT_EQ(scenario.strategy->our_formation().name, "cambada_2008");

  Scenario wrong_profile = decoded_scenario(R"({"profile": "rcss2d", "strategy": "team.strategy.json"})");
  auto refused = load_strategy(wrong_profile, (dir / "x.scenario.json").string());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("is for the msl profile"), std::string::npos);

  Scenario missing = decoded_scenario(R"({"profile": "msl", "strategy": "none.strategy.json"})");
  auto unread = load_strategy(missing, (dir / "x.scenario.json").string());
  ASSERT_FALSE(unread.ok());
  EXPECT_EQ(unread.error().where, "/strategy");

  std::ofstream(dir / "bad.strategy.json") << R"({"profile": "msl", "formations": {}, "our": "a", "opponents": "a"})";
  Scenario bad = decoded_scenario(R"({"profile": "msl", "strategy": "bad.strategy.json"})");
  auto undecoded = load_strategy(bad, (dir / "x.scenario.json").string());
  ASSERT_FALSE(undecoded.ok());
  EXPECT_EQ(undecoded.error().where, (dir / "bad.strategy.json").string());
  EXPECT_EQ(describe(undecoded.error()), (dir / "bad.strategy.json").string() + ": /formations: needs at least one formation");

  const auto not_a_name = parse_scenario(R"({"profile": "msl", "strategy": 3})");
  ASSERT_FALSE(not_a_name);
  EXPECT_EQ(not_a_name.error().where, "/strategy");
  fs::remove_all(dir);
}

TEST(Measures, CountRoleTimeChangesInconsistencyAndDistanceToTarget) {
  MeasuresCollector collector;
  TraceHeader header;
  header.cycle_seconds = 0.5;
  collector.add(header);
  auto player = [](std::uint32_t number, std::string role, Vec2 at, std::optional<Vec2> target = std::nullopt) {
    TracePlayer p;
    p.number = number;
    p.team_role = std::move(role);
    p.position = at;
    p.target = target;
    p.behaviour = p.team_role == "striker" ? "move" : "moveToAbs";
    p.positioning = "p" + std::to_string(number);
    return p;
  };
  // Four frames: robot 2 striker throughout, robot 3 supporter 3 m from its target but
  // striker too in the third frame (an inconsistency), the goalie left out.
  for (int k = 0; k < 4; ++k) {
    TraceFrame f;
    f.cycle = static_cast<std::uint32_t>(k);
    f.play_mode = k == 0 ? "fk_our" : "play_on";
    f.players.push_back(player(1, "goalie", {-8, 0}));
    f.players.push_back(player(2, "striker", {0, 0}));
    f.players.push_back(k == 2 ? player(3, "striker", {1, 0}) : player(3, "supporter", {1, 0}, Vec2{4, 0}));
    collector.add(f);
  }
  const Measures& m = collector.measures();
  EXPECT_EQ(m.cycles, 4u);
  EXPECT_EQ(m.robot_cycles, 8u);
  EXPECT_EQ(m.role_cycles.at("striker"), 5u);
  EXPECT_EQ(m.role_cycles.at("supporter"), 3u);
  EXPECT_EQ(m.role_cycles_by_state.at("setPieceFor").at("supporter"), 1u);
  EXPECT_EQ(m.role_changes, 2u);  // 3: supporter -> striker -> supporter
  EXPECT_EQ(m.inconsistent_cycles, 1u);
  EXPECT_EQ(m.target_distance_mm, 3000 * m.target_samples);
  EXPECT_EQ(m.striker_behaviour_cycles.at("move"), 5u);
  // 8 robot-cycles of 0.5 s: 4 s; 2 changes in 1/15 min: 30 a minute.
  EXPECT_NE(measures_text(m).find("role changes per minute              30.00"), std::string::npos) << measures_text(m);
  const auto j = nlohmann::json::parse(measures_json(m));
  EXPECT_DOUBLE_EQ(j["strikerInconsistencySeconds"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["rolePercent"]["striker"].get<double>(), 62.5);
  // Both tables' rows end where their heading does: the values stand under their columns.
  std::istringstream text(measures_text(m));
  std::string heading;
  int rows = 0;
  for (std::string line; std::getline(text, line);) {
    if (line.rfind("role   ", 0) == 0 || line.rfind("behaviour   ", 0) == 0) {
      heading = line;
      continue;
    }
    if (line.empty()) heading.clear();
    if (heading.empty()) continue;
    EXPECT_EQ(line.size(), heading.size()) << "\n" << heading << "\n" << line;
    ++rows;
  }
  EXPECT_GE(rows, 3);
}

}  // namespace
}  // namespace setplay::preview
