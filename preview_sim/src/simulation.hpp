// The preview engine's inside: agents in a World, the setplay's step machine, condition
// evaluation and one skill per action. Public to the tests (they include src/), not to
// the rest of the project, which sees preview_sim/preview.hpp only.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "channel.hpp"
#include "geometry.hpp"
#include "json_line.hpp"
#include "setplay/exec/executor.hpp"
#include "preview_sim/preview.hpp"
#include "setplay/random.hpp"
#include "world.hpp"

namespace setplay::preview {

std::string print_plain(double value);  // 52, -29.5: for messages

// Progress through an action: what "done" needs and what seq has got through.
struct ActionState {
  std::size_t seq_index = 0;
  std::uint32_t cycles = 0;  // cycles the current (sub-)action has run
  bool kicked = false;       // a with-ball action has released the ball
  bool reported = false;     // an unsupported or noted action has been reported
  bool done = false;
  std::vector<ActionState> sub;  // seq: one per sub-action
};

struct Agent {
  Team team = Team::our;
  std::uint32_t number = 0;
  int body = -1;                 // index in the World
  std::string role;              // our participants only
  OpponentBehaviour behaviour = OpponentBehaviour::static_;
  std::uint32_t reaction_cycles = 0;  // opponents: static until this cycle
  Vec2 home;                     // where the scenario put it
  Vec2 position, velocity;       // refreshed from the World every cycle
  double heading = 0;            // radians
  std::optional<Vec2> attention; // a point to face (attentionTo)
  std::optional<Vec2> move_target;  // where its current skill is taking it
  // The directive being carried out (`do` actions, performed in order), and what
  // `dont` forbids until the next step is entered.
  std::vector<Action> actions;
  ActionState state;
  std::vector<Action> forbidden;
  // Our players: the robot's own executor (its belief and directives), and the
  // directive serials last taken from it.
  exec::Executor* executor = nullptr;
  std::uint64_t actions_serial = 0, forbidden_serial = 0;
  std::uint32_t beaten_until = 0;  // tackled: cannot control the ball before this cycle
  std::uint32_t kicked_until = 0;  // has just kicked: cannot touch the ball before this cycle
};

// What a skill wants this cycle.
struct Command {
  Vec2 velocity{0, 0};
  std::optional<Vec2> kick;     // ball velocity to give, if the agent can reach the ball
  bool trap = false;            // stop the ball and keep it at the feet
  bool keep_ball = false;       // carry the ball along (dribble, hold)
  bool dribble = false;         // keep_ball that moves the ball on: a touch that restarts play
  bool tackle = false;          // take the ball from an opponent within reach
  std::optional<Vec2> carry_offset;  // where, relative to the agent, the ball is kept
  std::optional<Vec2> face;     // a point to face
  std::string kick_event;       // "pass" or "shot" or "clear", for the trace
  std::string kick_target;      // a readable target for the trace
  std::optional<std::uint32_t> kick_receiver;
};

using exec::ConditionReport;

class Simulation {
 public:
  Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
             const PreviewOptions& options, TraceSink sink);
  Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
             const PreviewOptions& options, TraceRecordSink sink);

  // Assigns roles and places everything; false with `error` when the run is impossible.
  bool setup(std::string& error);
  PreviewSummary run();

  // ---- the world as the conditions and the skills see it (also used by the tests)
  const FieldProfile& profile() const { return profile_; }
  std::vector<Agent>& agents() { return agents_; }
  Agent* find_agent(Team team, std::uint32_t number);
  Agent* find_role(std::string_view role);
  std::vector<Agent*> resolve_players(const std::vector<PlayerRef>& refs);
  Vec2 ball() const { return ball_position_; }
  Vec2 ball_velocity() const { return ball_velocity_; }
  Agent* ball_owner() { return owner_; }
  const std::string& play_mode() const { return play_mode_; }
  std::uint32_t cycle() const { return cycle_; }
  double dt() const { return profile_.cycle_seconds; }
  double player_speed() const { return profile_.player_speed_max; }

  Vec2 resolve_point(const Point& point);
  Shape resolve_region(const Region& region);
  double resolve_number(const Number& number);
  // On the team's staffing (the initiator's); extension conditions are reported once.
  bool evaluate(const Condition& condition, ConditionReport* report = nullptr);
  const exec::WorldView& view() const { return view_; }
  exec::Situation situation() const { return exec::Situation(view_, roles_); }

  // Give an agent a `do` directive's actions now (the tests drive skills with it).
  void give_actions(Agent& agent, std::vector<Action> actions);
  // One cycle of world only: skills, physics, ball out; no step machine, no trace frame.
  void advance();
  void refresh();  // re-read positions from the World and recompute the ball owner

  // ---- pass and shot judgement
  double pass_speed(double distance, std::string_view type) const;  // m/s at the kick
  // True when no opponent can reach the ball's path from `from` to `to` before the ball,
  // for a kick of `speed` m/s. With `to_receiver`, a mate stands at `to`: the last
  // kickable distance of the path is its own, and it wins any point it reaches first.
  bool lane_free(Vec2 from, Vec2 to, double speed, bool to_receiver = true) const;
  std::optional<Vec2> open_goal_point(Vec2 from) const;  // the most open point of their goal
  double shoot_range() const { return profile_.max_pass_distance; }
  // A tackle reaches round the opponent who shields the ball.
  double tackle_reach() const { return profile_.kickable_distance + 2 * profile_.player_radius; }
  double offside_line_x() const;

  std::vector<std::string>& messages() { return messages_; }
  const std::vector<std::string>& trace_events() const { return event_names_; }

 private:
  // the executors, one per robot of ours (docs/preview.md, "Steps, transitions and timing")
  void run_executors();
  exec::ExecutorOptions executor_options() const;
  void take_events(exec::Executor& executor);
  void report_losses(const std::vector<SimulatedChannel::Loss>& losses);
  void sync_agents();
  void end_run(Outcome outcome, std::string reason, exec::EndCause cause = exec::EndCause::none);
  void note_ball_loss();
  const Step* find_step(std::uint32_t id) const;
  bool follow_through_over();
  void report_unsupported(const std::string& name);

  // skills
  Command decide(Agent& agent);
  Command perform(Agent& agent, const Action& action, ActionState& state);
  Command default_behaviour(Agent& agent);
  Command opponent_behaviour(Agent& agent);
  Command go_to_ball(Agent& agent);
  Command hold_ball(Agent& agent);
  Command kick_to(Agent& agent, Vec2 target, double speed);
  Command intercept(Agent& agent, bool stay_on_path);
  bool is_forbidden(const Agent& agent, ActionKind kind, std::string_view name) const;
  bool action_done(Agent& agent, const Action& action, ActionState& state, const Command& command);
  Vec2 own_goal() const { return {-profile_.length / 2, 0}; }
  Vec2 their_goal() const { return {profile_.length / 2, 0}; }
  Vec2 step_position(const Agent& agent);
  std::vector<Vec2> predict_ball(int cycles) const;
  bool can_reach_ball(const Agent& agent) const;
  void apply(Agent& agent, const Command& command);
  void switch_to_play_on();
  // The opponents' set piece before its kick: our players keep off the ball.
  bool opponents_restart() const;
  Vec2 keep_off_ball(const Agent& agent, Vec2 velocity) const;  // the taker's first touch of a set piece
  void check_ball_out();
  void catch_passing_ball(Vec2 ball_before);

  // trace
  void emit(const TraceRecord& record);
  TraceEvent event(std::string_view name);
  void emit_frame();
  void emit_header();
  void message(std::string text, std::uint32_t sender);
  static TraceBelief belief_of(const exec::Executor& executor);
  void report_once(Agent& agent, ActionState& state, std::string_view event_name, const Action& action);


  const Setplay& setplay_;
  Scenario scenario_;
  const FieldProfile& profile_;
  PreviewOptions options_;
  TraceRecordSink sink_;
  TraceFrame frame_;  // reused: its vectors keep their capacity
  std::unique_ptr<World> world_;
  Random random_;
  std::vector<Agent> agents_;  // ours first (scenario order), then the opponents
  Agent* owner_ = nullptr;
  const Agent* previous_owner_ = nullptr;  // last cycle's, for the ball_lost event
  Vec2 ball_position_, ball_velocity_;
  std::string play_mode_ = "play_on";
  Team last_touch_ = Team::our;
  bool ball_free_ = false;  // kicked and not kept since: rolling on its own
  std::uint32_t cycle_ = 0;
  int our_goals_ = 0, opp_goals_ = 0;
  exec::RoleTable roles_;  // the initiator's staffing

  // The world as the executors see it.
  class View final : public exec::WorldView {
   public:
    explicit View(const Simulation& simulation) : simulation_(simulation) {}
    const FieldProfile& profile() const override { return simulation_.profile_; }
    Vec2 ball() const override { return simulation_.ball_position_; }
    Vec2 ball_velocity() const override { return simulation_.ball_velocity_; }
    std::span<const exec::PlayerState> players() const override { return simulation_.states_; }
    std::optional<exec::PlayerId> ball_owner() const override {
      if (!simulation_.owner_) return std::nullopt;
      return exec::PlayerId{simulation_.owner_->team, simulation_.owner_->number};
    }
    std::string_view play_mode() const override { return simulation_.play_mode_; }
    std::uint32_t time() const override { return simulation_.cycle_; }
    exec::Score score() const override { return {simulation_.our_goals_, simulation_.opp_goals_}; }
    const ParameterValue* parameter(std::string_view name) const override {
      auto it = simulation_.scenario_.parameters.find(std::string(name));
      return it == simulation_.scenario_.parameters.end() ? nullptr : &it->second;
    }

   private:
    const Simulation& simulation_;
  };
  View view_{*this};
  std::vector<exec::PlayerState> states_;  // agents_' positions, refreshed every cycle
  std::unique_ptr<SimulatedChannel> channel_;
  std::vector<std::unique_ptr<exec::Executor>> executors_;  // ours in agent order, then a coach if needed

  // the team's step, as the furthest-advanced executor believes it
  std::optional<std::uint32_t> team_step_;
  std::uint32_t team_lead_ = 0;
  std::size_t team_progress_ = 0;  // steps entered
  bool started_ = false;
  bool finishing_ = false;                   // a finish fired: its directives play out
  std::uint32_t finish_cycle_ = 0;
  bool ended_ = false;
  bool stopped_ = false;                     // the sink said stop
  bool ball_event_since_finish_ = false;
  PreviewSummary summary_;
  std::vector<std::string> messages_;
  std::vector<std::string> event_names_;
  std::vector<std::string> unsupported_conditions_;  // reported once each
};

}  // namespace setplay::preview
