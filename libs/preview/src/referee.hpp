// The referee and the play-mode rules (docs/preview.md, "Play modes"): the ball out of
// the field or in a goal, the play mode that follows, play on at the first touch of a
// set piece, and our players kept off the ball at the opponents' restart.
#pragma once

#include <optional>
#include <cstdint>
#include <string_view>
#include <vector>

#include "geometry.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay::preview {

class WorldState;
class TraceWriter;
struct Agent;

// Anything but play_on: a set piece whose kick (or dribble) restarts play.
inline bool is_set_piece(PlayMode mode) { return mode != PlayMode::play_on; }
// The opponents' set piece (ck_opp, ki_opp, ...).
inline bool is_opponents_restart(PlayMode mode) { return is_restart_of(mode, ModeSide::opp); }

// How the ball left the field (Referee::check_ball_out).
struct BallExit {
  enum class Kind { goal, goal_line, touch_line } kind = Kind::touch_line;
  bool their_end = false;  // beyond x = +length/2 (their goal line), else ours or a touch line
  Vec2 at;                 // where it crossed, on the line
};

class Referee {
 public:
  Referee(WorldState& world, TraceWriter& trace) : world_(world), trace_(trace) {}

  // After the cycle's physics: a ball wholly beyond a line is a goal, a kick-in, a corner
  // or a goal kick, placed for it. How it went out, if it did.
  std::optional<BallExit> check_ball_out();
  // A set piece's kick or dribble: the play mode becomes play_on.
  void restart_play();
  // At the opponents' restart, the velocity that keeps `agent` outside the distance
  // (rcss' 9.15 m; the centre circle's radius in every league).
  Vec2 keep_off_ball(const Agent& agent, Vec2 velocity) const;
  // At our restart, every opponent inside the distance (plus its radius) is placed on the
  // circle's edge, nearest its spot, each cycle until the kick: rcssserver's referee does
  // this to the defending side (Referee::clearPlayersFromBall). A spot off the field goes
  // to the far side of the ball. Whether any was moved.
  bool clear_opponents_from_ball();
  // rcssserver's offside (when the profile has it): at a kick of ours, but for a goal
  // kick's, a kick-in's or a corner's, our players (the kicker aside) beyond the ball and
  // their second-last player (the halfway line at least) are marked; a kick of theirs or a
  // stop clears the marks, and a marked player's own kick is offside.
  void note_kick(const Agent& kicker);
  // After the cycle: a marked player kicked. Their free kick at the line where he stood
  // (event `offside`). Whether it was called.
  bool check_offside();

 private:
  WorldState& world_;
  TraceWriter& trace_;
  std::vector<std::uint32_t> offside_marked_;  // our players' numbers
  double offside_line_ = 0;
  std::optional<std::uint32_t> offside_by_;  // the marked player who kicked
};

}  // namespace setplay::preview
