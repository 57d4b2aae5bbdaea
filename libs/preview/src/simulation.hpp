// The preview engine's inside, coordinated: the world state (world_state.hpp), the
// executors of our robots (team_executors.hpp), the referee (referee.hpp), the skills
// (skills.hpp, carried out by control.hpp) and the trace writer (trace_writer.hpp).
// Public to the tests (they include src/), not to the rest of the project, which sees
// setplay/preview/preview.hpp only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "formation_players.hpp"
#include "setplay/preview/preview.hpp"
#include "referee.hpp"
#include "skills.hpp"
#include "team_executors.hpp"
#include "trace_writer.hpp"
#include "world_state.hpp"

namespace setplay::preview {

std::string print_plain(double value);  // 52, -29.5: for messages

using exec::ConditionReport;

class Simulation {
 public:
  Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
             const PreviewOptions& options, TraceSink sink);
  Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
             const PreviewOptions& options, TraceRecordSink sink);

  // Assigns roles and places everything; a Failure (why) when the run is impossible.
  Result<void> setup();
  PreviewSummary run();

  // ---- for the tests: the world, a directive given by hand, one cycle of world only
  WorldState& world() { return world_; }
  const FieldProfile& profile() const { return world_.profile(); }
  Agent* find_agent(Team team, std::uint32_t number) { return world_.find_agent(team, number); }
  Vec2 ball() const { return world_.ball_position; }
  Vec2 ball_velocity() const { return world_.ball_velocity; }
  Agent* ball_owner() { return world_.owner; }
  PlayMode play_mode() const { return world_.play_mode; }
  double offside_line_x() const { return world_.offside_line_x(); }
  void refresh() { world_.refresh(); }
  void give_actions(Agent& agent, std::vector<Action> actions) { preview::give_actions(agent, std::move(actions)); }
  // On the team's staffing (the initiator's); extension conditions are reported once.
  bool evaluate(const Condition& condition, ConditionReport* report = nullptr);
  // One cycle of world only: skills, physics, ball out; no executors, no trace frame.
  void advance();

 private:
  // Who starts now (exec::starts, as the semantics has it); adopts the first's staffing.
  Result<void> find_starts();
  void start_if_possible();
  void emit_header();
  bool follow_through_over() const;
  bool watch_possession(std::uint32_t end_cycle);
  void note_body_touches();
  void judge_shot(const Agent* owner, const std::optional<BallExit>& exit);
  // A ball slower than this share of the profile's top speed has come to rest.
  static constexpr double kBallAtRest = 0.05;
  void note_ball_loss();
  void note_foul();

  const Setplay& setplay_;
  Scenario scenario_;
  PreviewOptions options_;
  WorldState world_;
  TraceWriter trace_;
  Referee referee_{world_, trace_};
  RunProgress progress_;
  TeamExecutors executors_{setplay_, world_, trace_, progress_};
  std::vector<Command> commands_;  // one per agent, reused every cycle
  const Agent* previous_owner_ = nullptr;  // last cycle's, for the ball_lost event
  std::unique_ptr<FormationPlayers> formation_;  // with a strategy only
  std::vector<exec::Start> starts_;  // found, not yet started
  bool possession_told_ = false;     // the `possession` event was sent
};

}  // namespace setplay::preview
