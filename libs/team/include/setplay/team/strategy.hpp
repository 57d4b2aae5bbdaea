// The rest of the team (docs/formations.md, CAMBADA's seed 000, sections 4-5): a strategy
// file of formations, each a set of strategic positionings, the target of a positioning
// for a ball position and the coach's priority assignment of positionings to robots.
// Pure functions on values: no Box2D, no I/O, no core; the preview, the server and the
// editors share them.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/support/result.hpp"

namespace setplay::team {

// Metres, in the coordinates of the side that plays the formation (its own goal at -x).
struct Vec {
  double x = 0, y = 0;
  bool operator==(const Vec&) const = default;
};

struct Rect {
  Vec min, max;  // min <= max on both axes
  bool operator==(const Rect&) const = default;
};

struct Positioning {
  std::string name;
  Vec home;        // the target when the ball is at the centre spot
  Rect region;     // the target is clipped to it
  Vec attraction;  // per axis, in [0, 1]: how far the target follows the ball
  bool operator==(const Positioning&) const = default;
};

struct Formation {
  std::string name;
  std::vector<Positioning> positionings;  // in the file's order
  std::vector<int> priority;              // indices into positionings, most important first
  bool operator==(const Formation&) const = default;
};

struct Timing {
  double coach_period = 1.0;          // s between two positioning assignments
  double backup_striker_after = 2.0;  // s of the ball behind the striker
  bool operator==(const Timing&) const = default;
};

struct Strategy {
  std::string profile;                // a profile name of core's table (rcss2d, msl)
  std::vector<Formation> formations;  // in the file's order
  int our = 0;                        // index into formations
  int opponents = 0;                  // index into formations
  Timing timing;
  const Formation& our_formation() const { return formations[static_cast<std::size_t>(our)]; }
  const Formation& opponent_formation() const { return formations[static_cast<std::size_t>(opponents)]; }
  const Formation* find(std::string_view name) const;
  bool operator==(const Strategy&) const = default;
};

// One robot as the coach sees it: its uniform number (ties go to the lower), where it is
// and whether it is the goalie (who takes no part in the assignment).
struct Robot {
  int number = 0;
  Vec position;
  bool goalie = false;
};

// Strict: an unknown field, a missing one, a wrong type, a repeated key or name, a
// priority that is not a permutation, an attraction outside [0, 1] or a region whose min
// exceeds its max is a Failure whose `where` is the JSON Pointer of the field (empty for
// the whole text) and whose message says why; describe() gives "/our: no formation ...".
// `known_profiles`, when not empty, is the list `profile` must
// be in (the caller passes core's table; this layer does not know it).
Result<Strategy> decode_strategy(std::string_view json_text);
Result<Strategy> decode_strategy(std::string_view json_text, std::span<const std::string_view> known_profiles);

// The file's text of a strategy (two-space indented, fields in the documented order);
// decode_strategy(encode_strategy(s)) == s.
std::string encode_strategy(const Strategy& strategy);

// target = clip(home + attraction * ball, region), per axis.
Vec target_of(const Positioning& positioning, Vec ball);

// CAMBADA's Fig. 4: positionings in priority order, each to the free field robot nearest
// its target (ties: the lower uniform number) until no robot is free.
// assignment[i] = index into formation.positionings robot i takes, or -1 (none left, goalie).
std::vector<int> assign_positionings(const Formation& formation, Vec ball, std::span<const Robot> robots);

// The opponents play their formation turned half a circle: (x, y) -> (-x, -y), the ball
// they read too. These give targets and assignments in the field's coordinates.
constexpr Vec half_turn(Vec v) { return {-v.x, -v.y}; }
enum class Side { ours, theirs };
Vec target_of(const Positioning& positioning, Vec ball, Side side);
std::vector<int> assign_positionings(const Formation& formation, Vec ball, std::span<const Robot> robots, Side side);

}  // namespace setplay::team
