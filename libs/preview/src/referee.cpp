#include "referee.hpp"

#include <algorithm>
#include <cmath>

#include "trace_writer.hpp"
#include "world_state.hpp"

namespace setplay::preview {

std::optional<BallExit> Referee::check_ball_out() {
  const FieldProfile& profile = world_.profile();
  const double hl = profile.length / 2, hw = profile.width / 2;
  const Vec2 b = world_.ball_position;
  // As in rcss: out only when wholly beyond the line, so a ball placed on the line (a
  // corner or kick-in spot) is in play and an exit is reported once.
  const double r = profile.ball_radius;
  if (std::fabs(b.x) <= hl + r && std::fabs(b.y) <= hw + r) return std::nullopt;
  BallExit exit;
  exit.their_end = b.x > hl;
  exit.at = {std::clamp(b.x, -hl, hl), std::clamp(b.y, -hw, hw)};
  if (std::fabs(b.x) > hl && std::fabs(b.y) <= profile.goal_width / 2) {
    const bool ours = b.x > 0;
    exit.kind = BallExit::Kind::goal;
    (ours ? world_.our_goals : world_.opp_goals) += 1;
    world_.play_mode = ours ? PlayMode::ko_opp : PlayMode::ko_our;
    TraceEvent e = trace_.event(TraceEventKind::goal);
    e.team = ours ? "our" : "opp";
    e.our_goals = world_.our_goals;
    e.opp_goals = world_.opp_goals;
    trace_.emit(e);
    world_.world->set_ball({0, 0}, {0, 0});
  } else {
    const Team last = world_.last_touch;
    PlayMode mode;
    exit.kind = std::fabs(b.y) > hw ? BallExit::Kind::touch_line : BallExit::Kind::goal_line;
    if (std::fabs(b.y) > hw) {
      mode = last == Team::our ? PlayMode::ki_opp : PlayMode::ki_our;
    } else if (b.x > 0) {
      mode = last == Team::our ? PlayMode::gk_opp : PlayMode::ck_our;
    } else {
      mode = last == Team::our ? PlayMode::ck_opp : PlayMode::gk_our;
    }
    world_.play_mode = mode;
    const Vec2 spot{std::clamp(b.x, -hl, hl), std::clamp(b.y, -hw, hw)};
    TraceEvent e = trace_.event(TraceEventKind::ball_out);
    e.x = spot.x;
    e.y = spot.y;
    e.play_mode = std::string(play_mode_name(mode));
    trace_.emit(e);
    world_.world->set_ball(spot, {0, 0});
  }
  world_.refresh();
  return exit;
}

void Referee::restart_play() {
  if (!is_set_piece(world_.play_mode)) return;
  world_.play_mode = PlayMode::play_on;
  TraceEvent e = trace_.event(TraceEventKind::play_mode);
  e.play_mode = std::string(play_mode_name(world_.play_mode));
  trace_.emit(e);
}

Vec2 Referee::keep_off_ball(const Agent& agent, Vec2 velocity) const {
  const double keep = world_.profile().center_circle_radius;
  const Vec2 ball = world_.ball_position;
  const double speed = world_.player_speed(), dt = world_.dt();
  const Vec2 out = agent.position - ball;
  const double d = length(out);
  const Vec2 radial = d > 1e-9 ? out * (1.0 / d) : Vec2{-1, 0};
  if (d < keep) return radial * speed;  // inside: leave by the shortest way
  const Vec2 next = agent.position + velocity * dt;
  if (distance(next, ball) >= keep) return velocity;
  // On the edge: drop the inward part and go round the circle.
  const double inward = dot(velocity, radial);
  if (inward >= 0) return velocity;
  const Vec2 round = velocity - radial * inward;
  if (length(round) >= 0.3 * length(velocity)) return round;
  // Heading straight through the ball: go round it on one side at full pace.
  const Vec2 side{-radial.y, radial.x};
  return side * (dot(round, side) < 0 ? -length(velocity) : length(velocity));
}

void Referee::note_kick(const Agent& kicker) {
  // As rcssserver: a marked player's kick (a touch to stop the ball, a pass, a shot).
  if (kicker.team == Team::our &&
      std::find(offside_marked_.begin(), offside_marked_.end(), kicker.number) != offside_marked_.end()) {
    offside_by_ = kicker.number;
    return;
  }
  offside_marked_.clear();
  const PlayMode mode = world_.play_mode;
  if (!world_.profile().offside || kicker.team != Team::our || mode == PlayMode::gk_our || mode == PlayMode::ki_our ||
      mode == PlayMode::ck_our)
    return;
  double first = 0, second = 0;  // their two players nearest their goal line, the halfway line at least
  for (const Agent& agent : world_.agents) {
    if (agent.team != Team::opp || agent.position.x <= second) continue;
    second = agent.position.x;
    if (second > first) std::swap(first, second);
  }
  offside_line_ = std::max(second, world_.ball_position.x);
  for (const Agent& agent : world_.agents)
    if (agent.team == Team::our && &agent != &kicker && agent.position.x > offside_line_)
      offside_marked_.push_back(agent.number);
}

bool Referee::check_offside() {
  const Agent* offender = offside_by_ ? world_.find_agent(Team::our, *offside_by_) : nullptr;
  offside_by_.reset();
  if (!offender) {
    if (world_.play_mode != PlayMode::play_on) offside_marked_.clear();  // a stop clears the marks
    return false;
  }
  offside_marked_.clear();
  world_.shot.reset();  // an offside kick is no shot
  const FieldProfile& profile = world_.profile();
  const Vec2 spot{std::min(offside_line_, profile.length / 2 - 1),
                  std::clamp(offender->position.y, -profile.width / 2 + 1, profile.width / 2 - 1)};
  world_.play_mode = PlayMode::fk_opp;
  TraceEvent e = trace_.event(TraceEventKind::offside);
  e.player = offender->number;
  e.x = spot.x;
  e.y = spot.y;
  e.play_mode = std::string(play_mode_name(world_.play_mode));
  trace_.emit(e);
  world_.world->set_ball(spot, {0, 0});
  world_.refresh();
  return true;
}

bool Referee::clear_opponents_from_ball() {
  if (!is_set_piece(world_.play_mode) || world_.opponents_restart()) return false;
  const FieldProfile& profile = world_.profile();
  const Vec2 ball = world_.ball_position;
  const double clear = profile.center_circle_radius + profile.player_radius;
  const auto off_field = [&](Vec2 p) { return std::fabs(p.x) > profile.length / 2 || std::fabs(p.y) > profile.width / 2; };
  bool moved = false;
  for (Agent& agent : world_.agents) {
    if (agent.team != Team::opp) continue;
    const Vec2 out = agent.position - ball;
    const double d = length(out);
    if (d >= clear) continue;
    const Vec2 radial = d > 1e-9 ? out * (1.0 / d) : normalized(Vec2{0, 0} - ball);
    Vec2 spot = ball + radial * (clear + 1e-3);
    if (off_field(spot)) spot = ball - radial * (clear + 1e-3);
    world_.world->place_player(agent.body, spot);
    moved = true;
  }
  if (moved) world_.refresh();
  return moved;
}

}  // namespace setplay::preview
