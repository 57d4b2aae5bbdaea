// A skill's Command carried out on the world: the run (speed limit, the distance at the
// opponents' restart), the heading, and the ball: kicks with the scenario's noise,
// keeping it at the feet, tackles; and the catch of a ball that passed within reach.
#pragma once

#include "geometry.hpp"

namespace setplay::preview {

class WorldState;
class TraceWriter;
class Referee;
struct Agent;
struct Command;

void carry_out(WorldState& world, Referee& referee, TraceWriter& trace, Agent& agent, const Command& command);

// A cycle of ball travel can be longer than a player's reach: a player who is trying to
// get the ball (and any opponent) catches it if it passed within reach on the way, the
// earliest along the path first. `before`: the ball's position before the cycle.
void catch_passing_ball(WorldState& world, Vec2 before);

}  // namespace setplay::preview
