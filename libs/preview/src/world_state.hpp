// The simulated match as everything else reads it: the agents, the ball, its owner, the
// play mode, the clock and the score, over the Box2D World; and the world view the
// executors see. State and queries only: the rules that change it are the referee's
// (referee.hpp), the skills' (skills.hpp) and control's (control.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "geometry.hpp"
#include "setplay/preview/preview.hpp"
#include "setplay/support/random.hpp"
#include "setplay/exec/executor.hpp"
#include "world.hpp"

namespace setplay::preview {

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
  std::uint32_t reaction_cycles = 0;  // opponents: static until this cycle (setplay eval's variations)
  // Opponents: the number rcssserver gives it in a real trial (keepers first, then the
  // scenario's order), by which helios-base places it (helios_places.hpp).
  std::uint32_t rcss_number = 0;
  std::uint32_t kicked_until = 0;  // has just kicked: cannot touch the ball before this cycle
  bool crashed = false;  // its agent died (fcportugal semantics, agentCrash): it stands still
  // Under a strategy (formation_players.hpp): what the frames show of its formation play.
  std::string team_role, positioning, formation_behaviour;
  std::optional<Vec2> formation_target;
};

// Gives an agent a `do` directive's actions from now on; several are performed in
// order, as one seq.
void give_actions(Agent& agent, std::vector<Action> actions);

// A shot on its way, from its kick to its end (the trace's shot_ended event).
struct ShotInFlight {
  Team team = Team::our;
  std::uint32_t shooter = 0;
};

class WorldState {
 public:
  // `scenario` outlives the state (the Simulation owns its copy); kick noise draws from
  // `seed`.
  WorldState(const Scenario& scenario, const FieldProfile& profile, std::uint64_t seed);
  WorldState(const WorldState&) = delete;
  WorldState& operator=(const WorldState&) = delete;

  // Places the scenario's players and the ball in a new World; a Failure when a number
  // appears twice.
  Result<void> place();
  // Re-reads positions from the World and recomputes the ball owner.
  void refresh();

  const FieldProfile& profile() const { return profile_; }
  const Scenario& scenario() const { return scenario_; }
  double dt() const { return profile_.cycle_seconds; }
  double player_speed() const { return profile_.player_speed_max; }
  Vec2 own_goal() const { return {-profile_.length / 2, 0}; }
  Vec2 their_goal() const { return {profile_.length / 2, 0}; }
  // A tackle reaches round the opponent who shields the ball.
  double tackle_reach() const { return profile_.kickable_distance + 2 * profile_.player_radius; }

  Agent* find_agent(Team team, std::uint32_t number);
  Agent* find_role(std::string_view role);
  std::vector<Agent*> resolve_players(const std::vector<PlayerRef>& refs);

  // Points, regions, numbers and judgements on the team's staffing (the initiator's):
  // core's resolution and setplay::exec's judgement, one implementation.
  exec::Situation situation() const { return exec::Situation(view_, roles); }
  const exec::WorldView& view() const { return view_; }
  Vec2 resolve_point(const Point& point) const { return setplay::resolve_point(point, situation()); }
  Shape resolve_region(const Region& region) const { return setplay::resolve_region(region, situation()); }
  double resolve_number(const Number& number) const { return setplay::resolve_number(number, situation()); }
  double pass_speed(double distance, std::string_view type) const { return situation().pass_speed(distance, type); }
  bool lane_free(Vec2 from, Vec2 to, double speed, bool to_receiver = true) const {
    return situation().lane_free(from, to, speed, to_receiver);
  }
  std::optional<Vec2> open_goal_point(Vec2 from) const { return situation().open_goal_point(from); }
  double offside_line_x() const { return situation().offside_line_x(); }

  // The ball's path if nobody touches it, `cycles` cycles ahead (the first is now).
  std::vector<Vec2> predict_ball(int cycles) const;
  bool can_reach_ball(const Agent& agent) const { return owner == &agent; }
  // The opponents' set piece before its kick: our players keep off the ball.
  bool opponents_restart() const;

  std::unique_ptr<World> world;
  Random random;                // kick noise
  std::vector<Agent> agents;    // ours first (scenario order), then the opponents
  Agent* owner = nullptr;
  Vec2 ball_position, ball_velocity;
  PlayMode play_mode = PlayMode::play_on;
  Team last_touch = Team::our;
  bool ball_free = false;  // kicked and not kept since: rolling on its own
  std::uint32_t cycle = 0;
  int our_goals = 0, opp_goals = 0;
  std::optional<ShotInFlight> shot;  // set by a shot's kick, cleared when it ends
  std::optional<std::uint32_t> kicked_at;  // the cycle of the last kick (the opponents read it late)
  std::optional<std::uint32_t> pass_to;    // our player the last kick was a pass to, until it is kept
  // The ball's path for 3 s and each agent's cycles to it (skills.cpp, reach_cycles),
  // worked out once a cycle for all the helios-base defenders that ask.
  std::vector<Vec2> ball_path;
  std::vector<int> ball_cycles_by_agent;
  std::optional<std::uint32_t> ball_cycles_at;
  exec::RoleTable roles;  // the initiator's staffing
  exec::SemanticsKind semantics = exec::SemanticsKind::thesis;  // how the robots judge (the skills' bto)

 private:
  // The world as the executors see it.
  class View final : public exec::WorldView {
   public:
    explicit View(const WorldState& state) : state_(state) {}
    const FieldProfile& profile() const override { return state_.profile_; }
    Vec2 ball() const override { return state_.ball_position; }
    Vec2 ball_velocity() const override { return state_.ball_velocity; }
    std::span<const exec::PlayerState> players() const override { return state_.states_; }
    std::optional<exec::PlayerId> ball_owner() const override {
      if (!state_.owner) return std::nullopt;
      return exec::PlayerId{state_.owner->team, state_.owner->number};
    }
    std::string_view play_mode() const override { return play_mode_name(state_.play_mode); }
    std::uint32_t time() const override { return state_.cycle; }
    exec::Score score() const override { return {state_.our_goals, state_.opp_goals}; }
    const ParameterValue* parameter(std::string_view name) const override;

   private:
    const WorldState& state_;
  };

  const Scenario& scenario_;
  const FieldProfile& profile_;
  View view_{*this};
  std::vector<exec::PlayerState> states_;  // agents' positions, refreshed every cycle
};

}  // namespace setplay::preview
