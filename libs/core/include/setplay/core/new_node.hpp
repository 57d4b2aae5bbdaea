// A new action or condition of a kind, as every editor makes it when the user picks one:
// its required arguments filled in from the kind's row (vocabulary.hpp) and the setplay,
// so that the browser, the terminal and the edit engine make the same node and none of
// them keeps its own defaults (docs/editing.md, "New nodes").
#pragma once

#include <optional>
#include <string_view>

#include "setplay/core/model.hpp"

namespace setplay {

// `name` is an action's text head (`bto`); nullopt for a name that is no action. The
// players are the setplay's first role (else our player 1); of a one-of group a player is
// taken before an object and an object before a region (a new bto passes to the first
// role, a new attentionTo watches the ball); a region is the point (0, 0), a number 0 and
// a seq's one action `(hold)`.
std::optional<Action> new_action(std::string_view name, const Setplay& setplay);

// `name` is a condition's JSON `cond` (`canPassPl`, `compare`); an unknown identifier is
// a team extension without arguments; nullopt for anything else. A second list of players
// (`:to`) is the second role when there is one; a region is the named `field`, a play mode
// `play_on`, `and`/`or` two `(true)`, `not` one and a comparison `(time > 0)`.
std::optional<Condition> new_condition(std::string_view name, const Setplay& setplay);

}  // namespace setplay
