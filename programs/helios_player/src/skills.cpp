#include "skills.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <rcsc/common/server_param.h>
#include <rcsc/geom/vector_2d.h>
#include <rcsc/math_util.h>
#include <rcsc/game_mode.h>
#include <rcsc/player/player_agent.h>

#include "basic_actions/body_dribble2008.h"
#include "basic_actions/body_go_to_point.h"
#include "basic_actions/body_hold_ball2008.h"
#include "basic_actions/body_intercept2018.h"
#include "basic_actions/body_smart_kick.h"
#include "basic_actions/body_turn_to_ball.h"
#include "basic_actions/neck_turn_to_ball_or_scan.h"
#include "basic_actions/neck_scan_field.h"
#include "basic_actions/neck_turn_to_point.h"
#include "strategy.h"

namespace setplay::helios {
namespace {

rcsc::Vector2D vec(Vec2 v) { return {v.x, v.y}; }
Vec2 our(const rcsc::Vector2D& v) { return {v.x, v.y}; }

void look_at_ball(rcsc::PlayerAgent* agent) { agent->setNeckAction(new Neck_TurnToBallOrScan(0)); }

void hold(rcsc::PlayerAgent* agent) {
  if (agent->world().gameMode().type() == rcsc::GameMode::PlayOn) Body_HoldBall2008().execute(agent);
  else Body_TurnToBall().execute(agent);
}

// The ball is rolling (faster than this, metres a cycle): a pass is on its way.
constexpr double kRolling = 0.3;

// Kicks the ball to `target` so that it arrives with `end_speed` m/cycle (at most the
// server's maximum at the kick), in up to 3 kicks (Body_SmartKick).
bool kick_to(rcsc::PlayerAgent* agent, Vec2 target, double end_speed) {
  const rcsc::WorldModel& wm = agent->world();
  const rcsc::ServerParam& sp = rcsc::ServerParam::i();
  const double d = wm.ball().pos().dist(vec(target));
  double first = rcsc::calc_first_term_geom_series_last(end_speed, d, sp.ballDecay());
  first = std::min(first, sp.ballSpeedMax());
  const bool kicked = Body_SmartKick(vec(target), first, first * 0.96, 3).execute(agent);
  look_at_ball(agent);
  return kicked;
}

// Runs to the ball and takes it (helios-base's interception).
void get_ball(rcsc::PlayerAgent* agent) {
  Body_Intercept2018().execute(agent);
  look_at_ball(agent);
}

// A kick action (pass, shot): at the ball, kick; done once the ball has left us after
// our kick; before, go and get it.
SkillResult kick_action(rcsc::PlayerAgent* agent, SkillState& state, Vec2 target, double end_speed) {
  const rcsc::WorldModel& wm = agent->world();
  if (wm.self().isKickable()) {
    state.kicked = kick_to(agent, target, end_speed) || state.kicked;
    return SkillResult::running;
  }
  if (state.kicked) return SkillResult::done;
  get_ball(agent);
  return SkillResult::running;
}

// The receiver's spot: the first of the action's players that the situation knows.
std::optional<Vec2> receiver_spot(const Action& action, const exec::Situation& situation) {
  for (const exec::PlayerState* p : situation.resolve_players(action.players)) return p->position;
  return std::nullopt;
}

// Waits for the ball (facing it) until it rolls towards us, then takes it; done when it
// is at our feet (then held).
SkillResult receive(rcsc::PlayerAgent* agent, bool chase_still_ball) {
  const rcsc::WorldModel& wm = agent->world();
  if (wm.self().isKickable()) {
    hold(agent);
    look_at_ball(agent);
    return SkillResult::done;
  }
  const bool rolling = wm.ball().vel().r() > kRolling;
  const rcsc::PlayerObject* mate = wm.teammatesFromBall().empty() ? nullptr : wm.teammatesFromBall().front();
  const bool nearest = !mate || wm.ball().distFromSelf() <= mate->distFromBall();
  if (rolling || (chase_still_ball && nearest)) get_ball(agent);
  else {
    Body_TurnToBall().execute(agent);
    look_at_ball(agent);
  }
  return SkillResult::running;
}

using Skill = std::function<SkillResult(const Action&, rcsc::PlayerAgent*, const exec::Situation&, SkillState&)>;

const std::map<ActionKind, Skill>& skill_table() {
  static const std::map<ActionKind, Skill> table = {
      {ActionKind::bto,
       [](const Action& a, rcsc::PlayerAgent* agent, const exec::Situation& s, SkillState& state) {
         const auto spot = receiver_spot(a, s);
         if (!spot) return SkillResult::unsupported;  // nobody it knows to pass to
         // A pass that arrives at the receiver's spot at the profile's speed for its type
         // (rcss2d: about a metre a cycle), as the preview's and the lane test's passes.
         const double end_speed = s.pass_arrival_speed(a.type.value_or("normal")) * s.world().profile().cycle_seconds;
         return kick_action(agent, state, *spot, end_speed);
       }},
      {ActionKind::shoot,
       [](const Action&, rcsc::PlayerAgent* agent, const exec::Situation& s, SkillState& state) {
         const Vec2 from = s.world().ball();
         const Vec2 goal = s.open_goal_point(from).value_or(Vec2{s.world().profile().length / 2, 0});
         return kick_action(agent, state, goal, rcsc::ServerParam::i().ballSpeedMax());
       }},
      {ActionKind::dribble,
       [](const Action& a, rcsc::PlayerAgent* agent, const exec::Situation& s, SkillState&) {
         const rcsc::WorldModel& wm = agent->world();
         const Vec2 me = our(wm.self().pos());
         const Vec2 target = a.region ? centre(resolve_region(**a.region, s), me) : me;
         if (distance(our(wm.ball().pos()), target) < 1.5) {
           if (wm.self().isKickable()) hold(agent);
           else get_ball(agent);
           look_at_ball(agent);
           return wm.self().isKickable() ? SkillResult::done : SkillResult::running;
         }
         if (wm.self().isKickable())
           Body_Dribble2008(vec(target), 1.0, rcsc::ServerParam::i().maxDashPower(), 2).execute(agent);
         else get_ball(agent);
         look_at_ball(agent);
         return SkillResult::running;
       }},
      {ActionKind::pos,
       [](const Action& a, rcsc::PlayerAgent* agent, const exec::Situation& s, SkillState&) {
         const Vec2 me = our(agent->world().self().pos());
         const Vec2 target = a.region ? centre(resolve_region(**a.region, s), me) : me;
         if (distance(me, target) < 0.5) return SkillResult::done;
         go_to(agent, target);
         return SkillResult::running;
       }},
      {ActionKind::intercept,
       [](const Action&, rcsc::PlayerAgent* agent, const exec::Situation&, SkillState&) {
         return receive(agent, true);
       }},
      {ActionKind::receiveBall,
       [](const Action&, rcsc::PlayerAgent* agent, const exec::Situation&, SkillState&) {
         return receive(agent, false);
       }},
      {ActionKind::hold,
       [](const Action&, rcsc::PlayerAgent* agent, const exec::Situation&, SkillState&) {
         // Keeps the ball (or faces it) until the next directive.
         if (agent->world().self().isKickable()) hold(agent);
         else Body_TurnToBall().execute(agent);
         look_at_ball(agent);
         return SkillResult::running;
       }},
      {ActionKind::attentionTo,
       [](const Action& a, rcsc::PlayerAgent* agent, const exec::Situation& s, SkillState&) {
         // Only the neck: the body goes on with the next action.
         const rcsc::ServerParam& sp = rcsc::ServerParam::i();
         for (const auto& object : a.objects) {
           std::optional<Vec2> point;
           switch (object.kind) {
             case AttentionObject::Kind::ball: point = s.world().ball(); break;
             case AttentionObject::Kind::opp_goal: point = Vec2{sp.pitchHalfLength(), 0}; break;
             case AttentionObject::Kind::own_goal: point = Vec2{-sp.pitchHalfLength(), 0}; break;
             case AttentionObject::Kind::player: point = s.player_position(object.player); break;
           }
           if (point) {
             agent->setNeckAction(new Neck_TurnToPoint(vec(*point)));
             break;
           }
         }
         return SkillResult::done;
       }},
  };
  return table;
}

}  // namespace

SkillResult perform(const Action& action, rcsc::PlayerAgent* agent, const exec::Situation& situation,
                    SkillState& state) {
  const auto& table = skill_table();
  const auto skill = table.find(action.kind);
  if (skill == table.end()) return SkillResult::unsupported;
  ++state.cycles;
  return skill->second(action, agent, situation, state);
}

void keep_ball(rcsc::PlayerAgent* agent) {
  hold(agent);
  look_at_ball(agent);
}

void look_around(rcsc::PlayerAgent* agent) {
  Body_TurnToBall().execute(agent);
  agent->setNeckAction(new Neck_ScanField());
}

void go_to(rcsc::PlayerAgent* agent, Vec2 target) {
  const rcsc::WorldModel& wm = agent->world();
  if (!Body_GoToPoint(vec(target), 0.5, Strategy::get_normal_dash_power(wm)).execute(agent))
    Body_TurnToBall().execute(agent);
  look_at_ball(agent);
}

std::vector<Action> flatten(const std::vector<Action>& actions) {
  std::vector<Action> out;
  for (const Action& a : actions) {
    if (a.kind == ActionKind::seq) {
      for (Action& inner : flatten(a.actions)) out.push_back(std::move(inner));
    } else {
      out.push_back(a);
    }
  }
  return out;
}

}  // namespace setplay::helios
