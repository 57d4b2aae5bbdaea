// The skills: each action kind the library plays use, carried out with helios-base's
// behaviours (docs/rcss.md, "Skills"). One function per kind in a table.
#pragma once

#include <vector>

#include "setplay/exec/world.hpp"
#include "setplay/core/model.hpp"

namespace rcsc {
class PlayerAgent;
}

namespace setplay::helios {

enum class SkillResult { running, done, unsupported };

struct SkillState {
  bool kicked = false;  // a kick of this action went out (the pass or shot is on its way)
  int cycles = 0;       // cycles spent on this action
};

// One cycle of `action` for the agent; `unsupported` for a kind this player cannot do
// (the caller reports it once and goes on with the next action).
SkillResult perform(const Action& action, rcsc::PlayerAgent* agent, const exec::Situation& situation,
                    SkillState& state);
// Go to a point with helios-base's stamina care (Strategy::get_normal_dash_power).
void go_to(rcsc::PlayerAgent* agent, Vec2 target);
// Keeps the ball at the feet: Body_HoldBall2008 in play; in a set piece a kick would
// be the set piece's kick, so only faces the ball there.
void keep_ball(rcsc::PlayerAgent* agent);
// Faces the ball and scans the field with the neck (to learn teammates' numbers).
void look_around(rcsc::PlayerAgent* agent);
// A directive's actions with every seq's actions in its place.
std::vector<Action> flatten(const std::vector<Action>& actions);

}  // namespace setplay::helios
