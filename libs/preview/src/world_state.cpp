#include "world_state.hpp"

#include "referee.hpp"

namespace setplay::preview {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

WorldState::WorldState(const Scenario& scenario, const FieldProfile& profile, std::uint64_t seed)
    : random(seed), scenario_(scenario), profile_(profile) {
  our_goals = scenario_.our_goals;
  opp_goals = scenario_.opp_goals;
  // The scenario's name (checked when it was read); none: play on.
  play_mode = parse_play_mode(scenario_.play_mode).value_or(PlayMode::play_on);
}

const ParameterValue* WorldState::View::parameter(std::string_view name) const {
  auto it = state_.scenario_.parameters.find(std::string(name));
  return it == state_.scenario_.parameters.end() ? nullptr : &it->second;
}

Result<void> WorldState::place() {
  world = std::make_unique<World>(world_config_for(profile_));
  for (const ScenarioPlayer& p : scenario_.our_players) {
    if (find_agent(Team::our, p.number))
      return Failure{"our player " + std::to_string(p.number) + " appears twice in the scenario"};
    Agent agent;
    agent.team = Team::our;
    agent.number = p.number;
    agent.home = agent.position = {p.x, p.y};
    agent.body = world->add_player(agent.home);
    agents.push_back(std::move(agent));
  }
  for (const ScenarioOpponent& p : scenario_.opponents) {
    if (find_agent(Team::opp, p.number))
      return Failure{"opponent " + std::to_string(p.number) + " appears twice in the scenario"};
    Agent agent;
    agent.team = Team::opp;
    agent.number = p.number;
    agent.behaviour = p.behaviour;
    agent.reaction_cycles = p.reaction_cycles;
    agent.home = agent.position = {p.x, p.y};
    agent.heading = kPi;  // facing our goal
    agent.body = world->add_player(agent.home);
    agents.push_back(std::move(agent));
  }
  // rcssserver numbers the opponents as real trials connect them: keepers first.
  std::uint32_t next_number = 1;
  for (Agent& agent : agents)
    if (agent.team == Team::opp && agent.behaviour == OpponentBehaviour::keeper) agent.rcss_number = next_number++;
  for (Agent& agent : agents)
    if (agent.team == Team::opp && !agent.rcss_number) agent.rcss_number = next_number++;
  ball_position = scenario_.ball;
  world->set_ball(ball_position, {0, 0});
  refresh();
  return {};
}

void WorldState::refresh() {
  states_.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    Agent& agent = agents[i];
    agent.position = world->player_position(agent.body);
    agent.velocity = world->player_velocity(agent.body);
    states_[i] = {agent.team, agent.number, agent.position, agent.velocity};
  }
  ball_position = world->ball_position();
  ball_velocity = world->ball_velocity();
  // The owner: the player nearest the ball, if the ball is within its kicking reach.
  owner = nullptr;
  double best = profile_.kickable_distance;
  for (Agent& agent : agents) {
    if (agent.beaten_until > cycle || agent.kicked_until > cycle) continue;
    if (agent.team == Team::our && opponents_restart()) continue;
    const double d = distance(agent.position, ball_position);
    if (d <= best && (!owner || d < distance(owner->position, ball_position))) {
      owner = &agent;
      best = d;
    }
  }
}

Agent* WorldState::find_agent(Team team, std::uint32_t number) {
  for (Agent& agent : agents)
    if (agent.team == team && agent.number == number) return &agent;
  return nullptr;
}

Agent* WorldState::find_role(std::string_view role) {
  const auto number = exec::number_of(roles, role);
  return number ? find_agent(Team::our, *number) : nullptr;
}

std::vector<Agent*> WorldState::resolve_players(const std::vector<PlayerRef>& refs) {
  std::vector<Agent*> result;
  for (const exec::PlayerState* state : situation().resolve_players(refs))
    result.push_back(&agents[static_cast<std::size_t>(state - states_.data())]);
  return result;
}

std::vector<Vec2> WorldState::predict_ball(int cycles) const {
  std::vector<Vec2> path;
  path.reserve(static_cast<std::size_t>(cycles) + 1);
  Vec2 p = ball_position, v = ball_velocity * dt();
  path.push_back(p);
  for (int k = 0; k < cycles; ++k) {
    v = v * profile_.ball_decay;
    p = p + v;
    path.push_back(p);
  }
  return path;
}

void give_actions(Agent& agent, std::vector<Action> actions) {
  agent.actions.clear();
  agent.state = ActionState{};
  if (actions.empty()) return;
  if (actions.size() == 1) {
    agent.actions.push_back(std::move(actions.front()));
  } else {  // several actions in one `do`: performed in order, like a seq
    Action sequence;
    sequence.kind = ActionKind::seq;
    sequence.name = "seq";
    sequence.actions = std::move(actions);
    agent.actions.push_back(std::move(sequence));
  }
}

bool WorldState::opponents_restart() const { return is_opponents_restart(play_mode); }

}  // namespace setplay::preview
