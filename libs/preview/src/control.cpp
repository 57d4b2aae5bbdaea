#include "control.hpp"

#include <algorithm>
#include <cmath>

#include "referee.hpp"
#include "skills.hpp"
#include "trace_writer.hpp"
#include "world_state.hpp"

namespace setplay::preview {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

void carry_out(WorldState& world, Referee& referee, TraceWriter& trace, Agent& agent, const Command& command) {
  const FieldProfile& profile = world.profile();
  const double max_speed = world.player_speed();
  Vec2 velocity = command.velocity;
  const double speed = length(velocity);
  if (speed > max_speed) velocity = velocity * (max_speed / speed);
  // A player gets to the velocity it wants over cycles (rcss: a dash pushes 0.6 m a cycle
  // each cycle, and a player keeps 0.4 of its speed when it stops pushing).
  if (profile.player_accel_max > 0) {
    const Vec2 change = velocity - agent.velocity;
    const double most = profile.player_accel_max * world.dt() + (1 - profile.player_decay) * length(agent.velocity);
    if (length(change) > most) velocity = agent.velocity + change * (most / length(change));
  }
  if (agent.team == Team::our && world.opponents_restart()) velocity = referee.keep_off_ball(agent, velocity);
  world.world->set_player_velocity(agent.body, velocity);

  // Heading: what the skill looks at, else where it runs, else the ball.
  std::optional<Vec2> face = agent.attention ? agent.attention : command.face;
  if (length(velocity) > 0.1 * max_speed && !agent.attention && !command.kick) {
    agent.heading = std::atan2(velocity.y, velocity.x);
  } else if (face && distance(*face, agent.position) > 1e-6) {
    const Vec2 d = *face - agent.position;
    agent.heading = std::atan2(d.y, d.x);
  }

  // The ball: only its owner kicks or keeps it; a tackle takes it from an opponent.
  if (agent.beaten_until > world.cycle) return;
  Agent*& owner = world.owner;
  const bool tackle = command.tackle && owner && owner->team != agent.team &&
                      distance(agent.position, world.ball_position) <= world.tackle_reach();
  if (owner != &agent && !tackle) return;
  if (tackle) {
    TraceEvent e = trace.event(TraceEventKind::tackle);
    e.player = agent.number;
    e.from = owner->number;
    trace.emit(e);
    owner->beaten_until = world.cycle + static_cast<std::uint32_t>(std::ceil(1.0 / world.dt()));
    owner = &agent;
  }
  if (command.kick) {
    referee.note_kick(agent);
    referee.restart_play();
    const KickNoise& noise = world.scenario().noise;
    Vec2 kick = *command.kick;
    double kick_speed = length(kick);
    double angle = std::atan2(kick.y, kick.x);
    if (noise.direction_deg_stddev > 0) angle += world.random.gaussian() * noise.direction_deg_stddev * kPi / 180.0;
    if (noise.speed_fraction_stddev > 0)
      kick_speed *= std::max(0.0, 1.0 + world.random.gaussian() * noise.speed_fraction_stddev);
    kick_speed = std::min(kick_speed, profile.ball_speed_max);
    kick = from_angle(angle) * kick_speed;
    world.world->set_ball_velocity(kick);
    world.ball_velocity = kick;
    world.kicked_at = world.cycle;
    world.pass_to = agent.team == Team::our ? command.kick_receiver : std::nullopt;
    world.last_touch = agent.team;
    owner = nullptr;  // released: nobody keeps it this cycle
    // As in rcss, a kicker cannot control its own kick at once: 0.2 s without a touch.
    world.ball_free = true;
    agent.kicked_until = world.cycle + 1 + static_cast<std::uint32_t>(std::ceil(0.2 / world.dt()));
    TraceEvent e = trace.event(command.kick_event.value_or(TraceEventKind::kick));
    e.player = agent.number;
    e.to = command.kick_receiver;
    if (!command.kick_target.empty()) e.target = command.kick_target;
    e.speed = std::round(kick_speed * 100) / 100;  // as the trace prints it (cm/s)
    trace.emit(e);
    if (command.kick_event == TraceEventKind::shot) world.shot = ShotInFlight{agent.team, agent.number};
    return;
  }
  if (command.trap || command.keep_ball) {
    // Before the kick of a set piece the ball is dead at its spot: holding it does not
    // move it; a dribble does, and that touch restarts play.
    if (is_set_piece(world.play_mode)) {
      if (!command.dribble) {
        world.world->set_ball_velocity({0, 0});
        world.ball_velocity = {0, 0};
        return;
      }
      referee.restart_play();
    }
    world.pass_to.reset();
    const Vec2 offset = command.carry_offset.value_or(
        from_angle(agent.heading) * (profile.player_radius + profile.ball_radius + 0.02));
    // At the feet and moving with the player, so that both arrive together.
    world.ball_free = false;
    world.world->set_ball(agent.position + offset, velocity);
    world.ball_position = agent.position + offset;
    world.ball_velocity = velocity;
    world.last_touch = agent.team;
  }
}

// Their keeper, inside their penalty area, reaches as far as its catch (rcss's catchable area).
double reach_of(const WorldState& world, const Agent& agent) {
  const FieldProfile& profile = world.profile();
  if (agent.team != Team::opp || agent.behaviour != OpponentBehaviour::keeper || profile.keeper_catch_distance <= 0)
    return profile.kickable_distance;
  const bool in_area = their_penalty_area(profile).holds(agent.position);
  return in_area ? std::max(profile.kickable_distance, profile.keeper_catch_distance) : profile.kickable_distance;
}

void catch_passing_ball(WorldState& world, Vec2 before) {
  const FieldProfile& profile = world.profile();
  const double reach = profile.kickable_distance;
  const Vec2 after = world.world->ball_position();
  if (distance(before, after) < reach) return;
  const Agent* catcher = nullptr;
  double earliest = 2;
  Vec2 where;
  bool in_hands = false;
  for (const Agent& agent : world.agents) {
    const bool wants = agent.team == Team::opp ||
                       (!agent.actions.empty() && !agent.state.done &&
                        (agent.actions.front().kind == ActionKind::intercept ||
                         agent.actions.front().kind == ActionKind::receiveBall ||
                         agent.actions.front().kind == ActionKind::tackle));
    if (!wants || (agent.team == Team::our && world.opponents_restart())) continue;
    const Vec2 p = world.world->player_position(agent.body);
    const Vec2 q = closest_on_segment(p, before, after);
    const double t = distance(before, q) / distance(before, after);
    if (distance(p, q) <= reach_of(world, agent) && t < earliest && t > 0) {
      earliest = t;
      catcher = &agent;
      // A keeper's catch beyond its kickable distance puts the ball, stopped, in its hands.
      in_hands = distance(p, q) > reach;
      where = in_hands ? p + normalized(q - p) * (profile.player_radius + profile.ball_radius) : q;
    }
  }
  if (catcher) world.world->set_ball(where, in_hands ? Vec2{0, 0} : world.world->ball_velocity());
}

}  // namespace setplay::preview
