// How a figure draws an action: one table for the playbook figures and the terminal's
// field (render's layout), and the browser (GET /api/profiles, `actions[].arrow`), so
// that `clear`, `oline`, `intercept`, `receiveBall` ... look the same everywhere (issue 26).
#pragma once

#include <cstdint>
#include <string_view>

#include "setplay/core/model.hpp"
#include "setplay/support/enum_names.hpp"

namespace setplay {

enum class ArrowStyle : std::uint8_t {
  none,     // not drawn (marking, holding, a line only the opponents decide)
  pass,     // the ball goes; the player stays
  run,      // the player goes there
  dribble,  // the player goes there with the ball
  shot,     // the ball goes into the opponent goal
};

enum class ArrowTo : std::uint8_t {
  none,
  target,  // the action's players (a pass to them) or its region's centre
  ball,    // where the transition's pass sends the ball, else where the ball is
  goal,    // the opponent goal's centre
};

struct ActionArrow {
  ActionKind kind;
  ArrowStyle style;
  ArrowTo to;
};

// The row of `kind` (an extension: not drawn). A run or a dribble moves the player: the
// next action of its directive starts where it ended.
const ActionArrow& action_arrow(ActionKind kind);
inline constexpr auto kArrowStyleNames =
    enum_names<ArrowStyle>({{ArrowStyle::none, "none"}, {ArrowStyle::pass, "pass"}, {ArrowStyle::run, "run"},
                            {ArrowStyle::dribble, "dribble"}, {ArrowStyle::shot, "shot"}});
static_assert(kArrowStyleNames.in_order());
inline constexpr auto kArrowToNames = enum_names<ArrowTo>(
    {{ArrowTo::none, "none"}, {ArrowTo::target, "target"}, {ArrowTo::ball, "ball"}, {ArrowTo::goal, "goal"}});
static_assert(kArrowToNames.in_order());
inline std::string_view arrow_style_name(ArrowStyle style) { return kArrowStyleNames.name(style); }
inline std::string_view arrow_to_name(ArrowTo to) { return kArrowToNames.name(to); }
constexpr bool moves_player(ArrowStyle style) { return style == ArrowStyle::run || style == ArrowStyle::dribble; }

}  // namespace setplay
