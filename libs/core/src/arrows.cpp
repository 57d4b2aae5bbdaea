#include "setplay/core/arrows.hpp"

#include <array>

namespace setplay {
namespace {

using S = ArrowStyle;
using T = ArrowTo;
constexpr std::array<ActionArrow, 19> kArrows = {{
    {ActionKind::pos, S::run, T::target},
    {ActionKind::bto, S::pass, T::target},
    {ActionKind::mark, S::none, T::none},
    {ActionKind::markl, S::none, T::none},
    {ActionKind::markGoal, S::none, T::none},
    {ActionKind::oline, S::run, T::target},
    {ActionKind::clear, S::pass, T::target},
    {ActionKind::hold, S::none, T::none},
    {ActionKind::dribble, S::dribble, T::target},
    {ActionKind::shoot, S::shot, T::goal},
    {ActionKind::tackle, S::none, T::none},
    {ActionKind::intercept, S::run, T::ball},
    {ActionKind::receiveBall, S::run, T::ball},
    {ActionKind::stop, S::none, T::none},
    {ActionKind::attentionTo, S::none, T::none},
    {ActionKind::htype, S::none, T::none},
    {ActionKind::seq, S::none, T::none},  // its actions are drawn one by one
    // The offside line is where the opponents' last defender is: no place of its own.
    {ActionKind::moveToOffSideLine, S::none, T::none},
    {ActionKind::extension, S::none, T::none},
}};

// The table is in ActionKind's order, every kind once.
constexpr bool in_order() {
  for (std::size_t i = 0; i < kArrows.size(); ++i)
    if (static_cast<std::size_t>(kArrows[i].kind) != i) return false;
  return static_cast<std::size_t>(ActionKind::extension) + 1 == kArrows.size();
}
static_assert(in_order(), "kArrows: one row per ActionKind, in its order");

}  // namespace

const ActionArrow& action_arrow(ActionKind kind) { return kArrows[static_cast<std::size_t>(kind)]; }

}  // namespace setplay
