// One skill per action kind, the default behaviour of players without a directive, and
// the opponents' behaviours. A skill returns a Command; apply() carries it out.
#include <algorithm>
#include <cmath>
#include <limits>

#include "simulation.hpp"

namespace setplay::preview {
namespace {
constexpr double kPi = 3.14159265358979323846;

bool is_one_shot(ActionKind kind) {
  return kind == ActionKind::bto || kind == ActionKind::shoot || kind == ActionKind::clear;
}

bool is_set_piece(const std::string& mode) { return mode != "play_on"; }
}  // namespace

std::vector<Vec2> Simulation::predict_ball(int cycles) const {
  std::vector<Vec2> path;
  path.reserve(static_cast<std::size_t>(cycles) + 1);
  Vec2 p = ball_position_, v = ball_velocity_ * dt();
  path.push_back(p);
  for (int k = 0; k < cycles; ++k) {
    v = v * profile_.ball_decay;
    p = p + v;
    path.push_back(p);
  }
  return path;
}

bool Simulation::can_reach_ball(const Agent& agent) const { return owner_ == &agent; }

bool Simulation::is_forbidden(const Agent& agent, ActionKind kind, std::string_view name) const {
  for (const Action& f : agent.forbidden)
    if (f.kind == kind && (kind != ActionKind::extension || f.name == name)) return true;
  return false;
}

Vec2 Simulation::step_position(const Agent& agent) {
  // Participants take their place in the step being reached, else in the current one,
  // as the robot's own executor believes them.
  const Region* place = agent.executor ? agent.executor->place() : nullptr;
  if (place) return centre(resolve_region(*place), agent.position);
  return agent.home;
}

Command Simulation::go_to_ball(Agent& agent) {
  Command command;
  // Run to where the ball will be when we can get there.
  const auto path = predict_ball(static_cast<int>(std::ceil(3.0 / dt())));
  const double run = player_speed() * dt();
  Vec2 target = path.back();
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (distance(agent.position, path[k]) - profile_.kickable_distance * 0.5 <= run * static_cast<double>(k)) {
      target = path[k];
      break;
    }
  }
  command.velocity = velocity_towards(agent.position, target, player_speed(), dt());
  command.face = ball_position_;
  return command;
}

Command Simulation::hold_ball(Agent& agent) {
  if (!can_reach_ball(agent)) return go_to_ball(agent);
  Command command;
  command.trap = true;
  command.keep_ball = true;
  // Shield: keep the ball on the side away from the nearest opponent.
  const Agent* nearest = nullptr;
  for (const Agent& other : agents_)
    if (other.team != agent.team &&
        (!nearest || distance(other.position, agent.position) < distance(nearest->position, agent.position)))
      nearest = &other;
  Vec2 side = from_angle(agent.heading);
  if (nearest && distance(nearest->position, agent.position) < 5 * profile_.kickable_distance + 2)
    side = normalized(agent.position - nearest->position);
  command.carry_offset = side * (profile_.player_radius + profile_.ball_radius + 0.02);
  return command;
}

Command Simulation::kick_to(Agent& agent, Vec2 target, double speed) {
  Command command;
  if (!can_reach_ball(agent)) return go_to_ball(agent);
  command.kick = normalized(target - ball_position_) * std::min(speed, profile_.ball_speed_max);
  command.face = target;
  return command;
}

Command Simulation::intercept(Agent& agent, bool stay_on_path) {
  if (can_reach_ball(agent)) return hold_ball(agent);
  const double slow = 0.02 * profile_.ball_speed_max;
  if (!stay_on_path || length(ball_velocity_) < slow) return go_to_ball(agent);
  // receiveBall: step onto the ball's line, nearest point, and let it come.
  const auto path = predict_ball(static_cast<int>(std::ceil(3.0 / dt())));
  Command command;
  const Vec2 target = closest_on_segment(agent.position, path.front(), path.back());
  command.velocity = velocity_towards(agent.position, target, player_speed(), dt());
  command.face = ball_position_;
  return command;
}

Command Simulation::perform(Agent& agent, const Action& action, ActionState& state) {
  ++state.cycles;
  const auto continuous_done = [&] {
    // Actions without an end of their own (hold, mark, ...) count as done after 1 s,
    // which is what lets a seq move on.
    if (state.cycles >= static_cast<std::uint32_t>(std::ceil(1.0 / dt()))) state.done = true;
  };
  const double arrive = std::max(profile_.player_radius, 0.5 * profile_.kickable_distance);
  Command command;
  switch (action.kind) {
    case ActionKind::pos: {
      const Shape shape = action.region ? resolve_region(**action.region) : Shape{};
      const Vec2 target = centre(shape, agent.position);
      command.velocity = velocity_towards(agent.position, target, player_speed(), dt());
      if (distance(agent.position, target) <= arrive ||
          (shape.kind != Shape::Kind::point && contains(shape, agent.position, 0)))
        state.done = true;
      break;
    }
    case ActionKind::bto: {
      if (state.kicked) return default_behaviour(agent);
      if (!can_reach_ball(agent)) return go_to_ball(agent);
      const std::string type = action.type.value_or("normal");
      if (!action.players.empty()) {
        Agent* receiver = nullptr;
        for (Agent* candidate : resolve_players(action.players)) {
          if (candidate == &agent) continue;
          if (!receiver) receiver = candidate;
          const double d = distance(ball_position_, candidate->position);
          if (d <= profile_.max_pass_distance && lane_free(ball_position_, candidate->position, pass_speed(d, type))) {
            receiver = candidate;
            break;
          }
        }
        if (!receiver) {
          report_once(agent, state, "no_receiver", action);
          return hold_ball(agent);
        }
        // Lead the receiver: aim where it is going, as far as it gets while the ball travels.
        Vec2 target = receiver->position;
        if (receiver->move_target) {
          const double d = distance(ball_position_, receiver->position);
          const double travel = d / std::max(1e-6, pass_speed(d, type) * 0.6);
          const double run = std::min(player_speed() * travel, distance(receiver->position, *receiver->move_target));
          target = receiver->position + normalized(*receiver->move_target - receiver->position) * run;
        }
        command = kick_to(agent, target, pass_speed(distance(ball_position_, target), type));
        command.kick_event = "pass";
        command.kick_receiver = receiver->number;
        command.kick_target = "player " + std::to_string(receiver->number);
      } else {
        const Shape shape = action.region ? resolve_region(**action.region) : Shape{};
        const Vec2 target = centre(shape, ball_position_);
        command = kick_to(agent, target, pass_speed(distance(ball_position_, target), type));
        command.kick_event = "pass";
        command.kick_target = "region";
      }
      state.kicked = state.done = true;
      break;
    }
    case ActionKind::dribble: {
      const Shape shape = action.region ? resolve_region(**action.region) : Shape{};
      if (contains(shape, agent.position, arrive)) state.done = true;
      if (!can_reach_ball(agent)) return go_to_ball(agent);
      const Vec2 target = centre(shape, agent.position);
      const Vec2 direction = normalized(target - agent.position);
      command.velocity = velocity_towards(agent.position, target, 0.7 * player_speed(), dt());
      command.trap = true;
      command.keep_ball = true;
      command.dribble = true;
      command.carry_offset = direction * (profile_.player_radius + profile_.ball_radius + 0.05);
      command.face = target;
      break;
    }
    case ActionKind::shoot: {
      if (state.kicked) return default_behaviour(agent);
      if (!can_reach_ball(agent)) return go_to_ball(agent);
      const Vec2 target = open_goal_point(ball_position_).value_or(their_goal());
      command = kick_to(agent, target, profile_.ball_speed_max);
      command.kick_event = "shot";
      command.kick_target = "goal";
      state.kicked = state.done = true;
      break;
    }
    case ActionKind::clear: {
      if (state.kicked) return default_behaviour(agent);
      if (!can_reach_ball(agent)) return go_to_ball(agent);
      Vec2 target;
      if (action.region) {
        target = centre(resolve_region(**action.region), ball_position_);
      } else {  // away from our goal, upfield along the ball's own lane
        target = {profile_.length / 2, ball_position_.y * 0.5};
      }
      command = kick_to(agent, target, profile_.ball_speed_max);
      command.kick_event = "clear";
      command.kick_target = action.region ? "region" : "upfield";
      state.kicked = state.done = true;
      break;
    }
    case ActionKind::hold:
      command = hold_ball(agent);
      continuous_done();
      break;
    case ActionKind::intercept:
    case ActionKind::receiveBall:
      command = intercept(agent, action.kind == ActionKind::receiveBall);
      if (can_reach_ball(agent)) state.done = true;
      break;
    case ActionKind::stop:
      command.velocity = {0, 0};
      if (can_reach_ball(agent)) command.trap = command.keep_ball = true;
      continuous_done();
      break;
    case ActionKind::mark: {
      const Agent* target = nullptr;
      for (Agent* candidate : resolve_players(action.players))
        if (candidate->team != agent.team &&
            (!target || distance(candidate->position, agent.position) < distance(target->position, agent.position)))
          target = candidate;
      if (!target) {
        report_once(agent, state, "nothing_to_mark", action);
        command.velocity = {0, 0};
        break;
      }
      // Between the opponent and our goal, close enough to reach a pass first.
      const Vec2 spot = target->position + normalized(own_goal() - target->position) * (2 * profile_.kickable_distance);
      command.velocity = velocity_towards(agent.position, spot, player_speed(), dt());
      command.face = ball_position_;
      continuous_done();
      break;
    }
    case ActionKind::markl: {
      Vec2 spot = agent.position;
      if (action.region) {
        // Guard the region on the ball's way to our goal.
        spot = closest_on_segment(centre(resolve_region(**action.region), agent.position), ball_position_, own_goal());
      } else {
        const Agent* target = nullptr;
        for (Agent* candidate : resolve_players(action.players))
          if (candidate->team != agent.team) { target = candidate; break; }
        if (target) spot = ball_position_ + (target->position - ball_position_) * 0.6;  // in the passing lane
        else report_once(agent, state, "nothing_to_mark", action);
      }
      command.velocity = velocity_towards(agent.position, spot, player_speed(), dt());
      command.face = ball_position_;
      continuous_done();
      break;
    }
    case ActionKind::markGoal: {
      const double depth = std::min(profile_.goal_area_length, distance(ball_position_, own_goal()) / 2);
      const Vec2 spot = own_goal() + normalized(ball_position_ - own_goal()) * depth;
      command.velocity = velocity_towards(agent.position, spot, player_speed(), dt());
      command.face = ball_position_;
      continuous_done();
      break;
    }
    case ActionKind::oline: {
      // Hold the (offside) line at the region: its centre's x, our own y kept inside it.
      const Shape shape = action.region ? resolve_region(**action.region) : Shape{};
      const Vec2 c = centre(shape, agent.position);
      const Vec2 spot = nearest_point(shape, Vec2{c.x, agent.position.y});
      command.velocity = velocity_towards(agent.position, Vec2{c.x, spot.y}, player_speed(), dt());
      command.face = ball_position_;
      continuous_done();
      break;
    }
    case ActionKind::tackle: {
      if (owner_ == &agent) {
        state.done = true;
        return hold_ball(agent);
      }
      command = go_to_ball(agent);
      // Against the listed opponents (any, if the list names none of them).
      const auto targets = resolve_players(action.players);
      const bool listed = targets.empty() || std::find(targets.begin(), targets.end(), owner_) != targets.end();
      if (owner_ && owner_->team != agent.team && listed &&
          distance(agent.position, ball_position_) <= tackle_reach()) {
        command.trap = command.keep_ball = command.tackle = true;
        command.carry_offset = normalized(agent.position - owner_->position) * (profile_.player_radius + profile_.ball_radius + 0.02);
      }
      break;
    }
    case ActionKind::attentionTo: {
      Vec2 look = ball_position_;
      if (!action.objects.empty()) {
        const AttentionObject& object = action.objects.front();
        switch (object.kind) {
          case AttentionObject::Kind::ball: look = ball_position_; break;
          case AttentionObject::Kind::opp_goal: look = their_goal(); break;
          case AttentionObject::Kind::own_goal: look = own_goal(); break;
          case AttentionObject::Kind::player: {
            auto found = resolve_players({object.player});
            if (!found.empty()) look = found.front()->position;
            break;
          }
        }
      } else if (action.region) {
        look = centre(resolve_region(**action.region), agent.position);
      }
      agent.attention = look;
      command.face = look;
      command.velocity = {0, 0};
      if (can_reach_ball(agent)) command.trap = command.keep_ball = true;
      continuous_done();
      break;
    }
    case ActionKind::moveToOffSideLine: {
      const double y = action.value ? resolve_number(*action.value) : agent.position.y;
      // Just onside: half a player behind the line.
      const Vec2 spot{offside_line_x() - 2 * profile_.player_radius, y};
      command.velocity = velocity_towards(agent.position, spot, player_speed(), dt());
      command.face = ball_position_;
      if (distance(agent.position, spot) <= arrive) state.done = true;
      break;
    }
    case ActionKind::seq: {
      if (state.sub.size() != action.actions.size()) state.sub.assign(action.actions.size(), ActionState{});
      while (state.seq_index < action.actions.size() && state.sub[state.seq_index].done) ++state.seq_index;
      if (action.actions.empty()) {
        state.done = true;
        return default_behaviour(agent);
      }
      if (state.seq_index >= action.actions.size()) {
        state.done = true;
        const std::size_t last = action.actions.size() - 1;
        return perform(agent, action.actions[last], state.sub[last]);
      }
      const Action& current = action.actions[state.seq_index];
      if (is_forbidden(agent, current.kind, current.name)) {
        state.sub[state.seq_index].done = true;  // skipped: a `dont` forbids it
        return default_behaviour(agent);
      }
      command = perform(agent, current, state.sub[state.seq_index]);
      break;
    }
    case ActionKind::htype:
      report_once(agent, state, "htype", action);
      state.done = true;
      return default_behaviour(agent);
    case ActionKind::extension:
      report_once(agent, state, "unsupported_action", action);
      state.done = true;
      return default_behaviour(agent);
  }
  if (command.velocity.x != 0 || command.velocity.y != 0) {
    const double l = length(command.velocity);
    agent.move_target = agent.position + command.velocity * (l > 0 ? dt() : 0);
  }
  return command;
}

Command Simulation::default_behaviour(Agent& agent) {
  Command command;
  const double idle_trap_speed = 0.35 * profile_.ball_speed_max;
  // A ball rolling away from the player (a pass it made or a pass past it to a mate)
  // is left alone; only a ball at rest or coming towards it is kept.
  const bool rolling_away = ball_free_ && length(ball_velocity_) > 0.02 * profile_.ball_speed_max &&
                            dot(ball_velocity_, ball_position_ - agent.position) > 0;
  if (owner_ == &agent && length(ball_velocity_) <= idle_trap_speed && !rolling_away &&
      !is_forbidden(agent, ActionKind::hold, "hold"))
    return hold_ball(agent);
  const Vec2 spot = agent.role.empty() ? agent.home : step_position(agent);
  command.velocity = velocity_towards(agent.position, spot, player_speed(), dt());
  command.face = ball_position_;
  agent.move_target = spot;
  return command;
}

Command Simulation::opponent_behaviour(Agent& agent) {
  if (agent.beaten_until > cycle_) return Command{};  // beaten by a tackle: a moment to recover
  if (owner_ == &agent) {  // an opponent with the ball keeps it: the setplay has lost it
    Command command = hold_ball(agent);
    return command;
  }
  Command command;
  command.face = ball_position_;
  // Until its reaction delay has passed (setplay eval's variations) it keeps its place.
  const OpponentBehaviour behaviour = cycle_ < agent.reaction_cycles ? OpponentBehaviour::static_ : agent.behaviour;
  switch (behaviour) {
    case OpponentBehaviour::static_:
      command.velocity = velocity_towards(agent.position, agent.home, player_speed(), dt());
      break;
    case OpponentBehaviour::mark_nearest: {
      const Agent* nearest = nullptr;
      for (const Agent& other : agents_)
        if (other.team == Team::our &&
            (!nearest || distance(other.position, agent.position) < distance(nearest->position, agent.position)))
          nearest = &other;
      if (nearest) {
        const Vec2 spot = nearest->position + normalized(their_goal() - nearest->position) * (2 * profile_.kickable_distance);
        command.velocity = velocity_towards(agent.position, spot, player_speed(), dt());
      }
      break;
    }
    case OpponentBehaviour::press_ball: command = go_to_ball(agent); break;
    case OpponentBehaviour::keeper: {
      // On the line from the goal centre to the ball, inside the goal area; onto the
      // ball's path when a shot is coming.
      const Vec2 goal = their_goal();
      const Vec2 v = ball_velocity_;
      if (v.x > 0.2 * profile_.ball_speed_max) {
        const double t = (goal.x - ball_position_.x) / v.x;
        const double y = ball_position_.y + v.y * t;
        if (t > 0 && std::fabs(y) <= profile_.goal_width) {
          command = intercept(agent, true);
          break;
        }
      }
      const double depth = std::min(profile_.goal_area_length * 0.5, distance(ball_position_, goal) / 2);
      const Vec2 spot = goal + normalized(ball_position_ - goal) * depth;
      command.velocity = velocity_towards(agent.position, spot, player_speed(), dt());
      break;
    }
  }
  return command;
}

Command Simulation::decide(Agent& agent) {
  agent.attention.reset();
  if (agent.team == Team::opp) return opponent_behaviour(agent);
  if (agent.actions.empty()) return default_behaviour(agent);
  const Action& action = agent.actions.front();
  if (is_forbidden(agent, action.kind, action.name)) return default_behaviour(agent);
  if (agent.state.done && is_one_shot(action.kind)) return default_behaviour(agent);
  return perform(agent, action, agent.state);
}

void Simulation::report_once(Agent& agent, ActionState& state, std::string_view event_name, const Action& action) {
  if (state.reported) return;
  state.reported = true;
  TraceEvent e = event(event_name);
  e.player = agent.number;
  e.action = action.name.empty() ? std::string(action_shape(action.kind).name) : action.name;
  if (action.kind == ActionKind::htype && action.value) e.value = resolve_number(*action.value);
  if (event_name == "unsupported_action")
    e.text = "unsupported action " + action.name + " by player " + std::to_string(agent.number);
  emit(e);
}

void Simulation::switch_to_play_on() {
  if (!is_set_piece(play_mode_)) return;
  play_mode_ = "play_on";
  TraceEvent e = event("play_mode");
  e.play_mode = play_mode_;
  emit(e);
}

bool Simulation::opponents_restart() const {
  return play_mode_.size() > 4 && play_mode_.compare(play_mode_.size() - 4, 4, "_opp") == 0;
}

Vec2 Simulation::keep_off_ball(const Agent& agent, Vec2 velocity) const {
  // rcss: 9.15 m from the ball at the opponents' restart; the centre circle's radius is
  // that distance in every league (2 m in MSL).
  const double keep = profile_.center_circle_radius;
  const Vec2 out = agent.position - ball_position_;
  const double d = length(out);
  const Vec2 radial = d > 1e-9 ? out * (1.0 / d) : Vec2{-1, 0};
  if (d < keep) return radial * player_speed();  // inside: leave by the shortest way
  const Vec2 next = agent.position + velocity * dt();
  if (distance(next, ball_position_) >= keep) return velocity;
  // On the edge: drop the inward part and go round the circle.
  const double inward = dot(velocity, radial);
  if (inward >= 0) return velocity;
  const Vec2 round = velocity - radial * inward;
  if (length(round) >= 0.3 * length(velocity)) return round;
  // Heading straight through the ball: go round it on one side at full pace.
  const Vec2 side{-radial.y, radial.x};
  return side * (dot(round, side) < 0 ? -length(velocity) : length(velocity));
}

void Simulation::apply(Agent& agent, const Command& command) {
  Vec2 velocity = command.velocity;
  const double speed = length(velocity);
  if (speed > player_speed()) velocity = velocity * (player_speed() / speed);
  if (agent.team == Team::our && opponents_restart()) velocity = keep_off_ball(agent, velocity);
  world_->set_player_velocity(agent.body, velocity);

  // Heading: what the skill looks at, else where it runs, else the ball.
  std::optional<Vec2> face = agent.attention ? agent.attention : command.face;
  if (length(velocity) > 0.1 * player_speed() && !agent.attention && !command.kick) {
    agent.heading = std::atan2(velocity.y, velocity.x);
  } else if (face && distance(*face, agent.position) > 1e-6) {
    const Vec2 d = *face - agent.position;
    agent.heading = std::atan2(d.y, d.x);
  }

  // The ball: only its owner kicks or keeps it; a tackle takes it from an opponent.
  if (agent.beaten_until > cycle_) return;
  const bool tackle = command.tackle && owner_ && owner_->team != agent.team &&
                      distance(agent.position, ball_position_) <= tackle_reach();
  if (owner_ != &agent && !tackle) return;
  if (tackle) {
    TraceEvent e = event("tackle");
    e.player = agent.number;
    e.from = owner_->number;
    emit(e);
    owner_->beaten_until = cycle_ + static_cast<std::uint32_t>(std::ceil(1.0 / dt()));
    owner_ = &agent;
  }
  if (command.kick) {
    switch_to_play_on();
    Vec2 kick = *command.kick;
    double kick_speed = length(kick);
    double angle = std::atan2(kick.y, kick.x);
    if (scenario_.noise.direction_deg_stddev > 0)
      angle += random_.gaussian() * scenario_.noise.direction_deg_stddev * kPi / 180.0;
    if (scenario_.noise.speed_fraction_stddev > 0)
      kick_speed *= std::max(0.0, 1.0 + random_.gaussian() * scenario_.noise.speed_fraction_stddev);
    kick_speed = std::min(kick_speed, profile_.ball_speed_max);
    kick = from_angle(angle) * kick_speed;
    world_->set_ball_velocity(kick);
    ball_velocity_ = kick;
    last_touch_ = agent.team;
    owner_ = nullptr;  // released: nobody keeps it this cycle
    // As in rcss, a kicker cannot control its own kick at once: 0.2 s without a touch.
    ball_free_ = true;
    agent.kicked_until = cycle_ + 1 + static_cast<std::uint32_t>(std::ceil(0.2 / dt()));
    TraceEvent e = event(command.kick_event.empty() ? "kick" : command.kick_event);
    e.player = agent.number;
    e.to = command.kick_receiver;
    if (!command.kick_target.empty()) e.target = command.kick_target;
    e.speed = std::round(kick_speed * 100) / 100;  // as the trace prints it (cm/s)
    emit(e);
    return;
  }
  if (command.trap || command.keep_ball) {
    // Before the kick of a set piece the ball is dead at its spot: holding it does not
    // move it; a dribble does, and that touch restarts play.
    if (is_set_piece(play_mode_)) {
      if (!command.dribble) {
        world_->set_ball_velocity({0, 0});
        ball_velocity_ = {0, 0};
        return;
      }
      switch_to_play_on();
    }
    const Vec2 offset = command.carry_offset.value_or(
        from_angle(agent.heading) * (profile_.player_radius + profile_.ball_radius + 0.02));
    // At the feet and moving with the player, so that both arrive together.
    ball_free_ = false;
    world_->set_ball(agent.position + offset, velocity);
    ball_position_ = agent.position + offset;
    ball_velocity_ = velocity;
    last_touch_ = agent.team;
  }
}

}  // namespace setplay::preview
