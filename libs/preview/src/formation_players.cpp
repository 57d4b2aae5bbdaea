// Formation play (formation_players.hpp, docs/formations.md).
#include "formation_players.hpp"

#include <algorithm>
#include <cmath>

#include "referee.hpp"
#include "trace_writer.hpp"
#include "world_state.hpp"

namespace setplay::preview {
namespace {

team::Vec to_team(Vec2 v) { return {v.x, v.y}; }
Vec2 from_team(team::Vec v) { return {v.x, v.y}; }

// Which behaviour a setplay participant's action is, in the paper's terms (Table 7).
std::string behaviour_of_action(const Agent& agent) {
  if (agent.actions.empty() || agent.state.done) return "moveToAbs";
  switch (agent.actions.front().kind) {
    case ActionKind::bto:
    case ActionKind::shoot:
    case ActionKind::clear: return "kick";
    case ActionKind::dribble: return "dribble";
    case ActionKind::intercept:
    case ActionKind::receiveBall:
    case ActionKind::tackle: return "catchBall";
    case ActionKind::hold: return "hold";
    default: return "moveToAbs";
  }
}

// Our set piece before its kick: the opponents keep their distance.
bool our_restart(const WorldState& world) {
  return is_restart_of(world.play_mode, ModeSide::our);
}

}  // namespace

FormationPlayers::FormationPlayers(WorldState& world, TraceWriter& trace, const team::Strategy& strategy,
                                   const Comms& comms, std::uint64_t seed)
    : world_(world), trace_(trace), strategy_(strategy), loss_(comms.loss), random_(seed ^ 0x9e3779b97f4a7c15ull) {
  const double dt = world.dt();
  coach_cycles_ = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(strategy.timing.coach_period / dt)));
  backup_cycles_ = static_cast<std::uint32_t>(std::lround(strategy.timing.backup_striker_after / dt));
  robots_.resize(world.agents.size());
  const auto& keeper = world.scenario().goalkeeper;
  for (std::size_t i = 0; i < world.agents.size(); ++i) {
    const Agent& agent = world.agents[i];
    Robot& robot = robots_[i];
    robot.ours = agent.team == Team::our;
    if (robot.ours) {
      ours_.push_back(i);
      robot.goalie = keeper && *keeper == agent.number;
      for (const auto& [role, number] : world.roles)
        if (number == agent.number) robot.participant = true;
      if (!agent.role.empty()) robot.participant = true;  // named by number in the setplay
    } else {
      robot.goalie = agent.behaviour == OpponentBehaviour::keeper;
      // Someone chose this opponent's behaviour (the editor's "+ Opponent" marks): keep it.
      robot.own_behaviour = agent.behaviour == OpponentBehaviour::mark_nearest ||
                            agent.behaviour == OpponentBehaviour::press_ball ||
                            agent.behaviour == OpponentBehaviour::helios;
    }
  }
  for (std::size_t i : ours_) robots_[i].heard.resize(ours_.size());
}

std::size_t FormationPlayers::index_of(const Agent& agent) const {
  return static_cast<std::size_t>(&agent - world_.agents.data());
}

bool FormationPlayers::controls(const Agent& agent) const { return robots_[index_of(agent)].controlled; }

void FormationPlayers::hear_team_mates() {
  // Every robot of ours tells its position every cycle; each copy is lost with the
  // channel's probability, and the listener keeps what it heard last.
  for (std::size_t listener = 0; listener < ours_.size(); ++listener) {
    Robot& robot = robots_[ours_[listener]];
    for (std::size_t speaker = 0; speaker < ours_.size(); ++speaker) {
      const Vec2 truth = world_.agents[ours_[speaker]].position;
      if (speaker == listener || first_update_ || loss_ <= 0 || random_.uniform() >= loss_) robot.heard[speaker] = truth;
    }
  }
}

Vec2 FormationPlayers::target_of(std::size_t index) const {
  const Robot& robot = robots_[index];
  const team::Formation& formation = robot.ours ? strategy_.our_formation() : strategy_.opponent_formation();
  const auto& positioning = formation.positionings[static_cast<std::size_t>(robot.positioning)];
  return from_team(team::target_of(positioning, to_team(world_.ball_position),
                                   robot.ours ? team::Side::ours : team::Side::theirs));
}

void FormationPlayers::assign_positionings() {
  // The coach sees the truth. Ours: the robots the formation moves (not the setplay's).
  for (const bool ours : {true, false}) {
    std::vector<team::Robot> team_robots;
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (robots_[i].ours != ours) continue;
      if (ours && !robots_[i].controlled) continue;
      if (robots_[i].own_behaviour) continue;
      const Agent& agent = world_.agents[i];
      team_robots.push_back({static_cast<int>(agent.number), to_team(agent.position), robots_[i].goalie});
      indices.push_back(i);
    }
    const team::Formation& formation = ours ? strategy_.our_formation() : strategy_.opponent_formation();
    const auto assignment = team::assign_positionings(formation, to_team(world_.ball_position), team_robots,
                                                      ours ? team::Side::ours : team::Side::theirs);
    for (std::size_t k = 0; k < indices.size(); ++k) robots_[indices[k]].positioning = assignment[k];
  }
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if ((robots_[i].ours && !robots_[i].controlled) || robots_[i].own_behaviour) robots_[i].positioning = -1;
}

void FormationPlayers::choose_roles(bool setplay_over) {
  const Vec2 ball = world_.ball_position;
  auto nearer = [&](Vec2 a, std::uint32_t na, Vec2 b, std::uint32_t nb) {
    const double da = distance(a, ball), db = distance(b, ball);
    return da < db || (da == db && na < nb);
  };
  // Ours: each robot by what it has heard; open play only once the setplay is over
  // (during it the others keep out of its way as supporters).
  for (std::size_t self = 0; self < ours_.size(); ++self) {
    Robot& robot = robots_[ours_[self]];
    if (!robot.controlled) continue;
    if (robot.goalie) {
      robot.role = team::OpenPlayRole::goalie;
      continue;
    }
    if (!setplay_over) {
      robot.role = team::OpenPlayRole::supporter;
      continue;
    }
    std::size_t striker = ours_.size();
    for (std::size_t k = 0; k < ours_.size(); ++k) {
      if (robots_[ours_[k]].goalie) continue;
      if (striker == ours_.size() || nearer(robot.heard[k], world_.agents[ours_[k]].number, robot.heard[striker],
                                            world_.agents[ours_[striker]].number))
        striker = k;
    }
    const std::uint32_t striker_number = world_.agents[ours_[striker]].number;
    if (striker_number != robot.believed_striker) robot.behind_cycles = 0;
    robot.believed_striker = striker_number;
    if (striker == self) {
      robot.role = team::OpenPlayRole::striker;
      robot.behind_cycles = 0;
      continue;
    }
    // Behind: nearer our own goal (-x) than the striker.
    robot.behind_cycles = ball.x < robot.heard[striker].x ? robot.behind_cycles + 1 : 0;
    robot.role = team::OpenPlayRole::supporter;
    if (robot.behind_cycles >= backup_cycles_) {
      bool nearest_supporter = true;
      for (std::size_t k = 0; k < ours_.size(); ++k)
        if (k != striker && k != self && !robots_[ours_[k]].goalie &&
            nearer(robot.heard[k], world_.agents[ours_[k]].number, robot.heard[self], world_.agents[ours_[self]].number))
          nearest_supporter = false;
      if (nearest_supporter) robot.role = team::OpenPlayRole::backup_striker;
    }
  }
  // Theirs: one consistent view (we model no beliefs of theirs); behind is nearer +x.
  std::size_t striker = robots_.size();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i].ours || robots_[i].goalie || robots_[i].own_behaviour) continue;
    const Agent& a = world_.agents[i];
    if (striker == robots_.size() || nearer(a.position, a.number, world_.agents[striker].position, world_.agents[striker].number))
      striker = i;
  }
  std::size_t backup = robots_.size();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& robot = robots_[i];
    if (robot.ours) continue;
    robot.controlled = !robot.goalie && !robot.own_behaviour;  // their keeper keeps its keeper behaviour
    if (robot.own_behaviour) continue;
    if (robot.goalie) {
      robot.role = team::OpenPlayRole::goalie;
      continue;
    }
    const std::uint32_t striker_number = world_.agents[striker].number;
    if (striker_number != robot.believed_striker) robot.behind_cycles = 0;
    robot.believed_striker = striker_number;
    if (i == striker) {
      robot.role = team::OpenPlayRole::striker;
      robot.behind_cycles = 0;
      continue;
    }
    robot.behind_cycles = ball.x > world_.agents[striker].position.x ? robot.behind_cycles + 1 : 0;
    robot.role = team::OpenPlayRole::supporter;
    if (robot.behind_cycles >= backup_cycles_ &&
        (backup == robots_.size() || nearer(world_.agents[i].position, world_.agents[i].number,
                                            world_.agents[backup].position, world_.agents[backup].number)))
      backup = i;
  }
  if (backup != robots_.size()) robots_[backup].role = team::OpenPlayRole::backup_striker;
}

void FormationPlayers::describe(bool setplay_over) {
  // What the frames show, and an event when a robot's role changes.
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Agent& agent = world_.agents[i];
    const Robot& robot = robots_[i];
    std::string role;
    if (robot.ours && robot.participant && !setplay_over) {
      auto piece = team::set_piece_role_of(agent.role);
      if (piece) role = std::string(team::set_piece_role_name(*piece));
      else if (play_mode_info(world_.play_mode).side == ModeSide::opp) role = "barrier";
      else role = "setplay";
      agent.formation_behaviour = behaviour_of_action(agent);
    } else if (!robot.own_behaviour) {
      role = std::string(team::open_play_role_name(robot.role));
      if (!robot.controlled) agent.formation_behaviour = "goalieDefend";  // their keeper, on its own behaviour
    }
    agent.positioning.clear();
    if (robot.positioning >= 0) {
      const team::Formation& formation = robot.ours ? strategy_.our_formation() : strategy_.opponent_formation();
      agent.positioning = formation.positionings[static_cast<std::size_t>(robot.positioning)].name;
    }
    if (!robot.controlled) agent.formation_target.reset();
    if (role != agent.team_role) {
      const bool first = agent.team_role.empty();
      agent.team_role = role;
      if (!first && !role.empty()) {
        TraceEvent e = trace_.event(TraceEventKind::role_changed);
        e.team = robot.ours ? "our" : "opp";
        e.player = agent.number;
        e.kind = role;
        if (!agent.positioning.empty()) e.target = agent.positioning;
        trace_.emit(e);
      }
    }
  }
}

void FormationPlayers::report_set_piece_roles() {
  // Where the setplay names set-piece roles, the paper's assignment of them (by distance
  // to the ball, the lower number first on a tie) beside the setplay's own staffing.
  std::vector<team::SetPieceSlot> slots;
  for (team::SetPieceRole kind : {team::SetPieceRole::toucher, team::SetPieceRole::replacer, team::SetPieceRole::receiver,
                                  team::SetPieceRole::barrier, team::SetPieceRole::parking}) {
    int count = 0;
    for (const auto& [role, number] : world_.roles)
      if (team::set_piece_role_of(role) == kind) ++count;
    if (count > 0) slots.push_back({kind, count});
  }
  if (slots.empty()) return;
  std::vector<team::Robot> team_robots;
  for (std::size_t i : ours_)
    team_robots.push_back({static_cast<int>(world_.agents[i].number), to_team(world_.agents[i].position), robots_[i].goalie});
  const auto chosen = team::assign_set_piece_roles(slots, to_team(world_.ball_position), team_robots);
  for (std::size_t k = 0; k < ours_.size(); ++k) {
    if (chosen[k] < 0) continue;
    const team::SetPieceRole kind = slots[static_cast<std::size_t>(chosen[k])].role;
    TraceEvent e = trace_.event(TraceEventKind::set_piece_role);
    e.player = world_.agents[ours_[k]].number;
    e.kind = std::string(team::set_piece_role_name(kind));
    std::string staffed;
    for (const auto& [role, number] : world_.roles)
      if (team::set_piece_role_of(role) == kind) staffed += (staffed.empty() ? "" : " ") + role + "=" + std::to_string(number);
    e.text = "the setplay's staffing: " + staffed;
    trace_.emit(e);
  }
}

void FormationPlayers::update(bool setplay_over) {
  for (std::size_t i : ours_) robots_[i].controlled = setplay_over || !robots_[i].participant;
  if (first_update_) report_set_piece_roles();
  hear_team_mates();
  const bool coach = first_update_ || world_.cycle % coach_cycles_ == 0;
  choose_roles(setplay_over);
  if (coach) assign_positionings();
  first_update_ = false;
  describe(setplay_over);
}

Command FormationPlayers::to_ball(Agent& agent, const Robot& robot) {
  Command command;
  command.face = world_.ball_position;
  const FieldProfile& profile = world_.profile();
  const double dt = world_.dt(), speed = world_.player_speed();
  const Vec2 attack = robot.ours ? world_.their_goal() : world_.own_goal();
  if (world_.owner == &agent) {
    const Vec2 to_goal = attack - world_.ball_position;
    if (length(to_goal) < std::min(0.4 * profile.length, 20.0) && !world_.opponents_restart()) {
      command.kick = normalized(to_goal) * profile.ball_speed_max;
      command.kick_event = TraceEventKind::shot;
      command.kick_target = robot.ours ? "their goal" : "our goal";
      agent.formation_behaviour = "kick";
      return command;
    }
    command.keep_ball = true;
    command.dribble = true;
    command.carry_offset = normalized(to_goal) * (profile.player_radius + profile.ball_radius + 0.02);
    command.velocity = normalized(to_goal) * (0.5 * speed);
    agent.formation_behaviour = "dribble";
    return command;
  }
  if (!robot.ours && our_restart(world_)) {
    // Our set piece: theirs stands on the line to its goal, as near as allowed.
    const Vec2 own = world_.their_goal();
    const Vec2 spot = world_.ball_position + normalized(own - world_.ball_position) * (profile.center_circle_radius + 0.5);
    command.velocity = velocity_towards(agent.position, spot, speed, dt);
    agent.formation_target = spot;
    agent.formation_behaviour = "moveToAbs";
    return command;
  }
  if (world_.owner && world_.owner->team != agent.team) command.tackle = true;
  // Run to where the ball will be when it can be reached (2 s ahead at most).
  const auto path = world_.predict_ball(static_cast<int>(std::ceil(2.0 / dt)));
  Vec2 target = path.back();
  for (std::size_t k = 0; k < path.size(); ++k)
    if (distance(agent.position, path[k]) - 0.5 * profile.kickable_distance <= speed * dt * static_cast<double>(k)) {
      target = path[k];
      break;
    }
  command.velocity = velocity_towards(agent.position, target, speed, dt);
  agent.formation_behaviour = "move";
  return command;
}

Command FormationPlayers::command(Agent& agent) {
  const std::size_t index = index_of(agent);
  const Robot& robot = robots_[index];
  const FieldProfile& profile = world_.profile();
  const double dt = world_.dt(), speed = world_.player_speed();
  agent.formation_target.reset();
  if (robot.role == team::OpenPlayRole::goalie) {
    // Our goalie: on the line from the goal centre to the ball, inside the goal area.
    const Vec2 goal = robot.ours ? world_.own_goal() : world_.their_goal();
    const double depth = std::min(profile.goal_area_length * 0.5, distance(world_.ball_position, goal) / 2);
    const Vec2 spot = goal + normalized(world_.ball_position - goal) * depth;
    Command command;
    command.velocity = velocity_towards(agent.position, spot, speed, dt);
    command.face = world_.ball_position;
    agent.formation_target = spot;
    agent.formation_behaviour = "goalieDefend";
    return command;
  }
  if (robot.role == team::OpenPlayRole::striker || robot.role == team::OpenPlayRole::backup_striker)
    return to_ball(agent, robot);
  Command command;
  command.face = world_.ball_position;
  Vec2 target = robot.positioning >= 0 ? target_of(index) : agent.home;
  if (robot.ours && robot.participant == false && world_.play_mode != PlayMode::play_on) {
    // During our setplay the others keep clear of the ball (the set-piece distance).
    const double clearance = profile.center_circle_radius;
    const Vec2 away = target - world_.ball_position;
    if (length(away) < clearance)
      target = world_.ball_position + (length(away) > 1e-9 ? normalized(away) : normalized(world_.own_goal() - world_.ball_position)) * clearance;
  }
  command.velocity = velocity_towards(agent.position, target, speed, dt);
  agent.formation_target = target;
  agent.move_target = target;
  agent.formation_behaviour = "moveToAbs";
  return command;
}

}  // namespace setplay::preview
