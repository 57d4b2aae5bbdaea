// One skill per action kind, the default behaviour of players without a directive, and
// the opponents' behaviours.
#include "skills.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "helios_places.hpp"
#include "referee.hpp"
#include "trace_writer.hpp"
#include "world_state.hpp"

namespace setplay::preview {
namespace {

bool is_one_shot(ActionKind kind) {
  return kind == ActionKind::bto || kind == ActionKind::shoot || kind == ActionKind::clear;
}

bool is_forbidden(const Agent& agent, ActionKind kind, std::string_view name) {
  for (const Action& f : agent.forbidden)
    if (f.kind == kind && (kind != ActionKind::extension || f.name == name)) return true;
  return false;
}

// ---------------------------------------------------------------- shared behaviours

Vec2 step_position(const WorldState& world, const Agent& agent) {
  // Participants take their place in the step being reached, else in the current one,
  // as the robot's own executor believes them.
  const Region* place = agent.executor ? agent.executor->place() : nullptr;
  if (place) return centre(world.resolve_region(*place), agent.position);
  return agent.home;
}

Command go_to_ball(const WorldState& world, const Agent& agent) {
  Command command;
  // Run to where the ball will be when we can get there.
  const double dt = world.dt();
  const auto path = world.predict_ball(static_cast<int>(std::ceil(3.0 / dt)));
  const double run = world.player_speed() * dt;
  Vec2 target = path.back();
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (distance(agent.position, path[k]) - world.profile().kickable_distance * 0.5 <= run * static_cast<double>(k)) {
      target = path[k];
      break;
    }
  }
  command.velocity = velocity_towards(agent.position, target, world.player_speed(), dt);
  command.face = world.ball_position;
  return command;
}

Command hold_ball(const WorldState& world, const Agent& agent) {
  if (!world.can_reach_ball(agent)) return go_to_ball(world, agent);
  const FieldProfile& profile = world.profile();
  Command command;
  command.trap = true;
  command.keep_ball = true;
  // Shield: keep the ball on the side away from the nearest opponent.
  const Agent* nearest = nullptr;
  for (const Agent& other : world.agents)
    if (other.team != agent.team &&
        (!nearest || distance(other.position, agent.position) < distance(nearest->position, agent.position)))
      nearest = &other;
  Vec2 side = from_angle(agent.heading);
  if (nearest && distance(nearest->position, agent.position) < 5 * profile.kickable_distance + 2)
    side = normalized(agent.position - nearest->position);
  const double reach = profile.player_radius + profile.ball_radius + 0.02;
  // Never over a line: a keeper on its line shielding from a striker once put the ball in
  // its own goal. Near a line the part of the shield across it is dropped (the ball stays
  // away from the opponent, along the line); with nothing left, it goes the field's side.
  const Vec2 at = agent.position + side * reach;
  if (std::fabs(at.x) > profile.length / 2) side.x = 0;
  if (std::fabs(at.y) > profile.width / 2) side.y = 0;
  side = length(side) > 0.3 ? normalized(side) : normalized(Vec2{0, 0} - agent.position);
  command.carry_offset = side * reach;
  return command;
}

Command kick_to(const WorldState& world, const Agent& agent, Vec2 target, double speed) {
  Command command;
  if (!world.can_reach_ball(agent)) return go_to_ball(world, agent);
  command.kick = normalized(target - world.ball_position) * std::min(speed, world.profile().ball_speed_max);
  command.face = target;
  return command;
}

Command intercept(const WorldState& world, const Agent& agent, bool stay_on_path) {
  if (world.can_reach_ball(agent)) return hold_ball(world, agent);
  const double slow = 0.02 * world.profile().ball_speed_max;
  if (!stay_on_path || length(world.ball_velocity) < slow) return go_to_ball(world, agent);
  // receiveBall: step onto the ball's line, nearest point, and let it come.
  const auto path = world.predict_ball(static_cast<int>(std::ceil(3.0 / world.dt())));
  Command command;
  const Vec2 target = closest_on_segment(agent.position, path.front(), path.back());
  command.velocity = velocity_towards(agent.position, target, world.player_speed(), world.dt());
  command.face = world.ball_position;
  return command;
}

Command default_behaviour(const WorldState& world, Agent& agent) {
  Command command;
  const double ball_speed_max = world.profile().ball_speed_max;
  const double idle_trap_speed = 0.35 * ball_speed_max;
  // A ball rolling away from the player (a pass it made or a pass past it to a mate)
  // is left alone; only a ball at rest or coming towards it is kept.
  const bool rolling_away = world.ball_free && length(world.ball_velocity) > 0.02 * ball_speed_max &&
                            dot(world.ball_velocity, world.ball_position - agent.position) > 0;
  // The player a pass was kicked to stops it however fast it comes, as a real one does with
  // a kick (a step entered on its arrival has cleared its intercept).
  const bool passed_to = agent.team == Team::our && world.pass_to == agent.number;
  if (world.owner == &agent && (passed_to || (length(world.ball_velocity) <= idle_trap_speed && !rolling_away)) &&
      !is_forbidden(agent, ActionKind::hold, "hold"))
    return hold_ball(world, agent);
  const Vec2 spot = agent.role.empty() ? agent.home : step_position(world, agent);
  command.velocity = velocity_towards(agent.position, spot, world.player_speed(), world.dt());
  command.face = world.ball_position;
  agent.move_target = spot;
  return command;
}

// Cycles until `agent` can have the ball on its path if nobody touches it: a cycle to turn
// and start, then its top speed (rcss: 1.05 m a cycle, about 2 cycles to reach it), as
// helios-base's interception tables count; INT_MAX when not within the path's 3 s.
int reach_cycles(const WorldState& world, const Agent& agent, const std::vector<Vec2>& path) {
  const double reach = world.profile().kickable_distance;
  const double run = world.player_speed() * world.dt();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double travel = run * std::max(0.0, static_cast<double>(k) - 1.0);
    if (distance(agent.position, path[k]) - reach <= travel) return static_cast<int>(k);
  }
  return std::numeric_limits<int>::max();
}

// A helios-base defender's spot in its zone, where no measured place says (their player 1
// when it is not their keeper): its own spot brought into their penalty area, a third of
// the way on to the goal, drawn kHeliosPull of the way to the ball in play.
constexpr double kHeliosPull = 0.15;
Vec2 helios_zone(const WorldState& world, const Agent& agent, bool in_play) {
  const PenaltyArea area = their_penalty_area(world.profile());
  const Vec2 in_area{std::clamp(agent.home.x, area.min_x, area.goal_line - 1.0),
                     std::clamp(agent.home.y, -area.half_width, area.half_width)};
  const Vec2 zone = in_area + (world.their_goal() - in_area) * (1.0 / 3);
  return in_play ? zone + (world.ball_position - zone) * kHeliosPull : zone;
}

// Where helios-base places the defender for the ball at `ball`: its measured place for its
// rcss number (helios_places.hpp), on this profile's field; else its zone.
Vec2 helios_spot(const WorldState& world, const Agent& agent, bool in_play, Vec2 ball) {
  const FieldProfile& profile = world.profile();
  const Vec2 scale{105.0 / profile.length, 68.0 / profile.width};  // to rcssserver's field and back
  const bool measured = agent.rcss_number >= 2 || (agent.rcss_number == 1 && agent.behaviour == OpponentBehaviour::keeper);
  if (measured)
    if (const auto place = helios_place(in_play ? HeliosSituation::play_on : HeliosSituation::set_piece,
                                        agent.rcss_number, {ball.x * scale.x, ball.y * scale.y}))
      return {place->x / scale.x, place->y / scale.y};
  return helios_zone(world, agent, in_play);
}

constexpr double kHeliosNearEnough = 0.7;  // m: the least it stops short of its place

// helios-base's rule for going to the ball: when it is its team's first to it and not 3
// cycles behind our first, or within 3 cycles of it; else it goes to its place for where
// the ball will be when the first player reaches it.
Command helios_defender(WorldState& world, Agent& agent) {
  const double speed = world.player_speed(), dt = world.dt();
  Command command;
  command.face = world.ball_position;
  const bool our_restart = is_set_piece(world.play_mode) && !world.opponents_restart();
  const bool theirs_have_it = world.owner && world.owner->team == Team::opp;
  // A kick is seen late (the profile's kick_seen_after_cycles): until then it goes on as
  // before the kick.
  const auto seen_after = static_cast<std::uint32_t>(world.profile().kick_seen_after_cycles);
  const bool kick_unseen = world.kicked_at && world.cycle < *world.kicked_at + seen_after;
  Vec2 ball = world.ball_position;
  if (!our_restart && !theirs_have_it && !kick_unseen) {
    if (world.ball_cycles_at != world.cycle) {  // the players have not moved since: once a cycle
      world.ball_path = world.predict_ball(static_cast<int>(std::ceil(3.0 / dt)));
      world.ball_cycles_by_agent.clear();
      for (const Agent& other : world.agents) world.ball_cycles_by_agent.push_back(reach_cycles(world, other, world.ball_path));
      world.ball_cycles_at = world.cycle;
    }
    const auto cycles_to_ball = [&](const Agent& a) { return world.ball_cycles_by_agent[static_cast<std::size_t>(&a - world.agents.data())]; };
    const int mine = cycles_to_ball(agent);
    int mates = std::numeric_limits<int>::max(), ours = std::numeric_limits<int>::max();
    for (const Agent& other : world.agents) {
      if (&other == &agent || other.crashed || other.beaten_until > world.cycle) continue;
      int& first = other.team == Team::opp ? mates : ours;
      first = std::min(first, cycles_to_ball(other));
    }
    constexpr int never = std::numeric_limits<int>::max();
    const bool ahead_of_ours = ours == never || mine < ours + 3;  // (no overflow past `never`)
    if (mine != never && (mine <= 3 || (mine <= mates && ahead_of_ours))) return go_to_ball(world, agent);
    // helios-base's formation takes the ball where the first player will reach it.
    const int first = std::min({mine, mates, ours});
    if (!world.ball_path.empty()) {
      const std::size_t last = world.ball_path.size() - 1;
      ball = world.ball_path[first == never ? last : std::min(static_cast<std::size_t>(first), last)];
    }
  }
  // It follows no attacker, and stops short of its place: nearer than a tenth of its
  // distance to the ball is near enough (as the real trials show, docs/calibration.md).
  const Vec2 spot = helios_spot(world, agent, !our_restart, ball);
  const double near_enough = std::max(kHeliosNearEnough, 0.1 * distance(agent.position, world.ball_position));
  if (distance(agent.position, spot) > near_enough) command.velocity = velocity_towards(agent.position, spot, speed, dt);
  return command;
}

Command opponent_behaviour(WorldState& world, Agent& agent) {
  if (agent.beaten_until > world.cycle) return Command{};  // beaten by a tackle: a moment to recover
  // An opponent with the ball keeps it: the setplay has lost it.
  if (world.owner == &agent) return hold_ball(world, agent);
  const FieldProfile& profile = world.profile();
  const double speed = world.player_speed(), dt = world.dt();
  Command command;
  command.face = world.ball_position;
  // Until its reaction delay has passed it keeps its place.
  switch (world.cycle < agent.reaction_cycles ? OpponentBehaviour::static_ : agent.behaviour) {
    case OpponentBehaviour::static_:
      command.velocity = velocity_towards(agent.position, agent.home, speed, dt);
      break;
    case OpponentBehaviour::mark_nearest: {
      const Agent* nearest = nullptr;
      for (const Agent& other : world.agents)
        if (other.team == Team::our &&
            (!nearest || distance(other.position, agent.position) < distance(nearest->position, agent.position)))
          nearest = &other;
      if (nearest) {
        const Vec2 spot = nearest->position +
                          normalized(world.their_goal() - nearest->position) * (2 * profile.kickable_distance);
        command.velocity = velocity_towards(agent.position, spot, speed, dt);
      }
      break;
    }
    case OpponentBehaviour::press_ball: command = go_to_ball(world, agent); break;
    case OpponentBehaviour::helios: command = helios_defender(world, agent); break;
    case OpponentBehaviour::keeper: {
      // On the line from the goal centre to the ball, inside the goal area; onto the
      // ball's path when a shot is coming.
      const Vec2 goal = world.their_goal();
      const Vec2 ball = world.ball_position, v = world.ball_velocity;
      if (v.x > 0.2 * profile.ball_speed_max) {
        const double t = (goal.x - ball.x) / v.x;
        const double y = ball.y + v.y * t;
        if (t > 0 && std::fabs(y) <= profile.goal_width) {
          command = intercept(world, agent, true);
          break;
        }
      }
      const double depth = std::min(profile.goal_area_length * 0.5, distance(ball, goal) / 2);
      const Vec2 spot = goal + normalized(ball - goal) * depth;
      command.velocity = velocity_towards(agent.position, spot, speed, dt);
      break;
    }
  }
  return command;
}

// A note about the action (no receiver, nothing to mark, unsupported): once per action.
void report_once(SkillCall& call, TraceEventKind event) {
  if (call.state.reported) return;
  call.state.reported = true;
  const Action& action = call.action;
  TraceEvent e = call.trace.event(event);
  e.player = call.agent.number;
  e.action = action.name.empty() ? std::string(action_shape(action.kind).name) : action.name;
  if (action.kind == ActionKind::htype && action.value) e.value = call.world.resolve_number(*action.value);
  if (event == TraceEventKind::unsupported_action)
    e.text = "unsupported action " + action.name + " by player " + std::to_string(call.agent.number);
  call.trace.emit(e);
}

// Actions without an end of their own (hold, mark, ...) count as done after 1 s, which
// is what lets a seq move on.
void done_after_a_second(SkillCall& call) {
  if (call.state.cycles >= static_cast<std::uint32_t>(std::ceil(1.0 / call.world.dt()))) call.state.done = true;
}

// Close enough to a place to count as there.
double arrival_distance(const WorldState& world) {
  return std::max(world.profile().player_radius, 0.5 * world.profile().kickable_distance);
}

Shape region_of(const SkillCall& call) {
  return call.action.region ? call.world.resolve_region(**call.action.region) : Shape{};
}

Command face_ball_and_go(const SkillCall& call, Vec2 spot) {
  Command command;
  command.velocity = velocity_towards(call.agent.position, spot, call.world.player_speed(), call.world.dt());
  command.face = call.world.ball_position;
  return command;
}

// ---------------------------------------------------------------- one skill per kind

Command position(SkillCall& call) {
  const Shape shape = region_of(call);
  const Vec2 target = centre(shape, call.agent.position);
  Command command;
  command.velocity = velocity_towards(call.agent.position, target, call.world.player_speed(), call.world.dt());
  if (distance(call.agent.position, target) <= arrival_distance(call.world) ||
      (shape.kind != Shape::Kind::point && contains(shape, call.agent.position, 0)))
    call.state.done = true;
  return command;
}

Command pass_ball(SkillCall& call) {
  WorldState& world = call.world;
  Agent& agent = call.agent;
  const Action& action = call.action;
  if (call.state.kicked) return call.hand_over(default_behaviour(world, agent));
  if (!world.can_reach_ball(agent)) return call.hand_over(go_to_ball(world, agent));
  const Vec2 ball = world.ball_position;
  const std::string type = action.type.value_or("normal");
  Command command;
  if (!action.players.empty()) {
    Agent* receiver = nullptr;
    const bool leads_receiver = exec::semantics_of(world.semantics).pass_leads_receiver;
    for (Agent* candidate : world.resolve_players(action.players)) {
      if (candidate == &agent) continue;
      if (!receiver) receiver = candidate;
      if (!leads_receiver) break;  // the library: the first receiver, no lane test
      const double d = distance(ball, candidate->position);
      if (d <= world.profile().max_pass_distance &&
          world.lane_free(ball, candidate->position, world.pass_speed(d, type))) {
        receiver = candidate;
        break;
      }
    }
    if (!receiver) {
      report_once(call, TraceEventKind::no_receiver);
      return call.hand_over(hold_ball(world, agent));
    }
    // Lead the receiver: aim where it is going, as far as it gets while the ball travels.
    Vec2 target = receiver->position;
    if (!leads_receiver) {
      target.x += 0.5;  // the library's aim: where the receiver is, half a metre on
    } else if (receiver->move_target) {
      const double d = distance(ball, receiver->position);
      const double travel = d / std::max(1e-6, world.pass_speed(d, type) * 0.6);
      const double run =
          std::min(world.player_speed() * travel, distance(receiver->position, *receiver->move_target));
      target = receiver->position + normalized(*receiver->move_target - receiver->position) * run;
    }
    command = kick_to(world, agent, target, world.pass_speed(distance(ball, target), type));
    command.kick_event = TraceEventKind::pass;
    command.kick_receiver = receiver->number;
    command.kick_target = "player " + std::to_string(receiver->number);
  } else {
    const Vec2 target = centre(region_of(call), ball);
    command = kick_to(world, agent, target, world.pass_speed(distance(ball, target), type));
    command.kick_event = TraceEventKind::pass;
    command.kick_target = "region";
  }
  call.state.kicked = call.state.done = true;
  return command;
}

Command dribble(SkillCall& call) {
  const WorldState& world = call.world;
  const Agent& agent = call.agent;
  const FieldProfile& profile = world.profile();
  const Shape shape = region_of(call);
  if (contains(shape, agent.position, arrival_distance(world))) call.state.done = true;
  if (!world.can_reach_ball(agent)) return call.hand_over(go_to_ball(world, agent));
  const Vec2 target = centre(shape, agent.position);
  const Vec2 direction = normalized(target - agent.position);
  Command command;
  command.velocity = velocity_towards(agent.position, target, 0.7 * world.player_speed(), world.dt());
  command.trap = true;
  command.keep_ball = true;
  command.dribble = true;
  command.carry_offset = direction * (profile.player_radius + profile.ball_radius + 0.05);
  command.face = target;
  return command;
}

// With no free lane to the goal, the point of the mouth farthest from every opponent's
// reach (the corner away from the keeper), not the keeper's hands in the middle.
Vec2 least_covered_goal_point(const WorldState& world, Vec2 from) {
  const FieldProfile& profile = world.profile();
  const double half = profile.goal_width / 2 - 2 * profile.ball_radius;
  Vec2 best = world.their_goal();
  double best_clearance = -1;
  for (int i = 0; i <= 14; ++i) {  // from the centre outwards: ties go to the middle
    const int k = (i + 1) / 2 * (i % 2 == 1 ? 1 : -1);
    const Vec2 g{profile.length / 2, half * k / 7.0};
    double clearance = std::numeric_limits<double>::infinity();
    for (const Agent& other : world.agents)
      if (other.team == Team::opp) clearance = std::min(clearance, distance_to_segment(other.position, from, g));
    if (clearance > best_clearance + 1e-9) best = g, best_clearance = clearance;
  }
  return best;
}

Command shoot(SkillCall& call) {
  WorldState& world = call.world;
  if (call.state.kicked) return call.hand_over(default_behaviour(world, call.agent));
  if (!world.can_reach_ball(call.agent)) return call.hand_over(go_to_ball(world, call.agent));
  const Vec2 target = world.open_goal_point(world.ball_position)
                          .value_or(least_covered_goal_point(world, world.ball_position));
  Command command = kick_to(world, call.agent, target, world.profile().ball_speed_max);
  command.kick_event = TraceEventKind::shot;
  command.kick_target = "goal";
  call.state.kicked = call.state.done = true;
  return command;
}

Command clear_ball(SkillCall& call) {
  WorldState& world = call.world;
  if (call.state.kicked) return call.hand_over(default_behaviour(world, call.agent));
  if (!world.can_reach_ball(call.agent)) return call.hand_over(go_to_ball(world, call.agent));
  const Vec2 ball = world.ball_position;
  // Without a region: away from our goal, upfield along the ball's own lane.
  const Vec2 target = call.action.region ? centre(region_of(call), ball)
                                         : Vec2{world.profile().length / 2, ball.y * 0.5};
  Command command = kick_to(world, call.agent, target, world.profile().ball_speed_max);
  command.kick_event = TraceEventKind::clear;
  command.kick_target = call.action.region ? "region" : "upfield";
  call.state.kicked = call.state.done = true;
  return command;
}

Command hold(SkillCall& call) {
  Command command = hold_ball(call.world, call.agent);
  done_after_a_second(call);
  return command;
}

Command intercept_ball(SkillCall& call) {
  // The receiver of a pass sees the kick late and turns before it runs, as the defenders
  // (docs/calibration.md): it waits those cycles, facing the ball.
  const WorldState& world = call.world;
  const auto late = static_cast<std::uint32_t>(world.profile().kick_seen_after_cycles + world.profile().turn_cycles);
  if (world.kicked_at && world.cycle < *world.kicked_at + late && !world.can_reach_ball(call.agent)) {
    Command wait;
    wait.face = world.ball_position;
    return wait;
  }
  Command command = intercept(call.world, call.agent, false);
  if (call.world.can_reach_ball(call.agent)) call.state.done = true;
  return command;
}

Command receive_ball(SkillCall& call) {
  Command command = intercept(call.world, call.agent, true);
  if (call.world.can_reach_ball(call.agent)) call.state.done = true;
  return command;
}

Command stop(SkillCall& call) {
  Command command;
  if (call.world.can_reach_ball(call.agent)) command.trap = command.keep_ball = true;
  done_after_a_second(call);
  return command;
}

Command mark(SkillCall& call) {
  WorldState& world = call.world;
  const Agent& agent = call.agent;
  const Agent* target = nullptr;
  for (Agent* candidate : world.resolve_players(call.action.players))
    if (candidate->team != agent.team &&
        (!target || distance(candidate->position, agent.position) < distance(target->position, agent.position)))
      target = candidate;
  if (!target) {
    report_once(call, TraceEventKind::nothing_to_mark);
    return Command{};
  }
  // Between the opponent and our goal, close enough to reach a pass first.
  const Vec2 spot = target->position +
                    normalized(world.own_goal() - target->position) * (2 * world.profile().kickable_distance);
  Command command = face_ball_and_go(call, spot);
  done_after_a_second(call);
  return command;
}

Command mark_lane(SkillCall& call) {
  WorldState& world = call.world;
  const Agent& agent = call.agent;
  Vec2 spot = agent.position;
  if (call.action.region) {
    // Guard the region on the ball's way to our goal.
    spot = closest_on_segment(centre(region_of(call), agent.position), world.ball_position, world.own_goal());
  } else {
    const Agent* target = nullptr;
    for (Agent* candidate : world.resolve_players(call.action.players))
      if (candidate->team != agent.team) {
        target = candidate;
        break;
      }
    if (target) spot = world.ball_position + (target->position - world.ball_position) * 0.6;  // in the passing lane
    else report_once(call, TraceEventKind::nothing_to_mark);
  }
  Command command = face_ball_and_go(call, spot);
  done_after_a_second(call);
  return command;
}

Command mark_goal(SkillCall& call) {
  const WorldState& world = call.world;
  const Vec2 goal = world.own_goal(), ball = world.ball_position;
  const double depth = std::min(world.profile().goal_area_length, distance(ball, goal) / 2);
  Command command = face_ball_and_go(call, goal + normalized(ball - goal) * depth);
  done_after_a_second(call);
  return command;
}

Command offside_line(SkillCall& call) {
  // Hold the (offside) line at the region: its centre's x, our own y kept inside it.
  const Agent& agent = call.agent;
  const Shape shape = region_of(call);
  const Vec2 c = centre(shape, agent.position);
  const Vec2 spot = nearest_point(shape, Vec2{c.x, agent.position.y});
  Command command = face_ball_and_go(call, Vec2{c.x, spot.y});
  done_after_a_second(call);
  return command;
}

Command tackle(SkillCall& call) {
  WorldState& world = call.world;
  const Agent& agent = call.agent;
  const Agent* owner = world.owner;
  if (owner == &agent) {
    call.state.done = true;
    return call.hand_over(hold_ball(world, agent));
  }
  Command command = go_to_ball(world, agent);
  // Against the listed opponents (any, if the list names none of them).
  const auto targets = world.resolve_players(call.action.players);
  const bool listed = targets.empty() || std::find(targets.begin(), targets.end(), owner) != targets.end();
  if (owner && owner->team != agent.team && listed &&
      distance(agent.position, world.ball_position) <= world.tackle_reach()) {
    const FieldProfile& profile = world.profile();
    command.trap = command.keep_ball = command.tackle = true;
    command.carry_offset =
        normalized(agent.position - owner->position) * (profile.player_radius + profile.ball_radius + 0.02);
  }
  return command;
}

Command attention_to(SkillCall& call) {
  WorldState& world = call.world;
  Agent& agent = call.agent;
  const Action& action = call.action;
  Vec2 look = world.ball_position;
  if (!action.objects.empty()) {
    const AttentionObject& object = action.objects.front();
    switch (object.kind) {
      case AttentionObject::Kind::ball: look = world.ball_position; break;
      case AttentionObject::Kind::opp_goal: look = world.their_goal(); break;
      case AttentionObject::Kind::own_goal: look = world.own_goal(); break;
      case AttentionObject::Kind::player: {
        auto found = world.resolve_players({object.player});
        if (!found.empty()) look = found.front()->position;
        break;
      }
    }
  } else if (action.region) {
    look = centre(region_of(call), agent.position);
  }
  agent.attention = look;
  Command command;
  command.face = look;
  if (world.can_reach_ball(agent)) command.trap = command.keep_ball = true;
  done_after_a_second(call);
  return command;
}

Command move_to_offside_line(SkillCall& call) {
  const WorldState& world = call.world;
  const Agent& agent = call.agent;
  const double y = call.action.value ? world.resolve_number(*call.action.value) : agent.position.y;
  // Just onside: half a player behind the line.
  const Vec2 spot{world.offside_line_x() - 2 * world.profile().player_radius, y};
  Command command = face_ball_and_go(call, spot);
  if (distance(agent.position, spot) <= arrival_distance(world)) call.state.done = true;
  return command;
}

Command sequence(SkillCall& call) {
  const Action& action = call.action;
  ActionState& state = call.state;
  if (state.sub.size() != action.actions.size()) state.sub.assign(action.actions.size(), ActionState{});
  while (state.seq_index < action.actions.size() && state.sub[state.seq_index].done) ++state.seq_index;
  if (action.actions.empty()) {
    state.done = true;
    return call.hand_over(default_behaviour(call.world, call.agent));
  }
  if (state.seq_index >= action.actions.size()) {
    state.done = true;
    const std::size_t last = action.actions.size() - 1;
    return call.hand_over(perform(call.world, call.trace, call.agent, action.actions[last], state.sub[last]));
  }
  const Action& current = action.actions[state.seq_index];
  if (is_forbidden(call.agent, current.kind, current.name)) {
    state.sub[state.seq_index].done = true;  // skipped: a `dont` forbids it
    return call.hand_over(default_behaviour(call.world, call.agent));
  }
  return perform(call.world, call.trace, call.agent, current, state.sub[state.seq_index]);
}

Command hand_type(SkillCall& call) {
  report_once(call, TraceEventKind::htype);
  call.state.done = true;
  return call.hand_over(default_behaviour(call.world, call.agent));
}

Command unsupported(SkillCall& call) {
  report_once(call, TraceEventKind::unsupported_action);
  call.state.done = true;
  return call.hand_over(default_behaviour(call.world, call.agent));
}

// ---------------------------------------------------------------- the table

struct SkillEntry {
  ActionKind kind;
  Skill skill;
};

constexpr SkillEntry kSkills[] = {
    {ActionKind::pos, position},
    {ActionKind::bto, pass_ball},
    {ActionKind::mark, mark},
    {ActionKind::markl, mark_lane},
    {ActionKind::markGoal, mark_goal},
    {ActionKind::oline, offside_line},
    {ActionKind::clear, clear_ball},
    {ActionKind::hold, hold},
    {ActionKind::dribble, dribble},
    {ActionKind::shoot, shoot},
    {ActionKind::tackle, tackle},
    {ActionKind::intercept, intercept_ball},
    {ActionKind::receiveBall, receive_ball},
    {ActionKind::stop, stop},
    {ActionKind::attentionTo, attention_to},
    {ActionKind::htype, hand_type},
    {ActionKind::seq, sequence},
    {ActionKind::moveToOffSideLine, move_to_offside_line},
    {ActionKind::extension, unsupported},
};

constexpr std::array<Skill, kActionKindCount> build_skill_table() {
  std::array<Skill, kActionKindCount> table{};
  for (const SkillEntry& entry : kSkills) table[static_cast<std::size_t>(entry.kind)] = entry.skill;
  return table;
}

constexpr std::array<Skill, kActionKindCount> kSkillTable = build_skill_table();

constexpr bool every_kind_has_one_skill() {
  if (std::size(kSkills) != kActionKindCount) return false;  // a kind twice, or one missing
  for (Skill skill : kSkillTable)
    if (skill == nullptr) return false;
  return true;
}
static_assert(every_kind_has_one_skill(), "every ActionKind needs exactly one entry in kSkills");

}  // namespace

Skill skill_for(ActionKind kind) {
  const auto index = static_cast<std::size_t>(kind);
  return index < kSkillTable.size() ? kSkillTable[index] : nullptr;
}

Command perform(WorldState& world, TraceWriter& trace, Agent& agent, const Action& action, ActionState& state) {
  ++state.cycles;
  SkillCall call{world, trace, agent, action, state};
  Command command = skill_for(action.kind)(call);
  if (call.own_command && (command.velocity.x != 0 || command.velocity.y != 0)) {
    const double speed = length(command.velocity);
    agent.move_target = agent.position + command.velocity * (speed > 0 ? world.dt() : 0);
  }
  return command;
}

Command decide(WorldState& world, TraceWriter& trace, Agent& agent) {
  agent.attention.reset();
  if (agent.team == Team::opp) return opponent_behaviour(world, agent);
  if (agent.actions.empty()) return default_behaviour(world, agent);
  const Action& action = agent.actions.front();
  if (is_forbidden(agent, action.kind, action.name)) return default_behaviour(world, agent);
  if (agent.state.done && is_one_shot(action.kind)) return default_behaviour(world, agent);
  return perform(world, trace, agent, action, agent.state);
}

}  // namespace setplay::preview
