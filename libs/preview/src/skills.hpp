// The skills: one function per action kind, in a table keyed by the kind, plus the
// default behaviour of players without a directive and the opponents' behaviours. A
// skill returns a Command; control.hpp carries it out.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "geometry.hpp"
#include "setplay/core/model.hpp"
#include "setplay/preview/preview.hpp"  // TraceEventKind

namespace setplay::preview {

class WorldState;
class TraceWriter;
struct Agent;
struct ActionState;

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
  std::optional<TraceEventKind> kick_event;  // pass, shot or clear, for the trace (none: kick)
  std::string kick_target;      // a readable target for the trace
  std::optional<std::uint32_t> kick_receiver;
};

// One skill's call: the world, the trace (for notes such as no_receiver), and the agent
// performing one action.
struct SkillCall {
  WorldState& world;
  TraceWriter& trace;
  Agent& agent;
  const Action& action;
  ActionState& state;
  // A command of the skill's own is where the agent is heading, and perform() records
  // it as the agent's move_target (a passer leads its receiver by it). One handed over
  // to another behaviour (going to the ball, the default) leaves move_target alone.
  bool own_command = true;
  Command hand_over(Command command) {
    own_command = false;
    return command;
  }
};

using Skill = Command (*)(SkillCall& call);

// Every kind of the model, `extension` last.
inline constexpr std::size_t kActionKindCount = static_cast<std::size_t>(ActionKind::extension) + 1;
// The skill of an action kind; the table is complete (checked when it is built).
Skill skill_for(ActionKind kind);

// What an agent does this cycle: its directive's action, unless forbidden or done, else
// the default behaviour; the opponents' behaviour for theirs.
Command decide(WorldState& world, TraceWriter& trace, Agent& agent);
// One action, one cycle (seq performs its current sub-action through this).
Command perform(WorldState& world, TraceWriter& trace, Agent& agent, const Action& action, ActionState& state);

}  // namespace setplay::preview
