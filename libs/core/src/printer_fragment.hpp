// Private to libs/core/: fragment prints for the edit engine. A fragment knows its setplay:
// where some role name is a prefix of another, the old library needs every role written
// `(playerRole :roleName X)`, spliced text included (print() of a lone node cannot know).
#pragma once

#include <string>

#include "setplay/core/model.hpp"

namespace setplay::fragment {

bool some_role_is_prefix_of_another(const Setplay& setplay);

// Each at indentation 0; the caller shifts continuation lines to the node's place.
std::string print(const Step& step, bool roles_as_declarations);
std::string print(const Transition& transition, bool roles_as_declarations);
std::string print(const Directive& directive, bool roles_as_declarations);
std::string print(const Participant& participant, bool roles_as_declarations);
std::string print(const Action& action, bool roles_as_declarations);
std::string print(const Condition& condition, bool roles_as_declarations);
std::string print(const Region& region, bool roles_as_declarations);
std::string print(const Point& point, bool roles_as_declarations);
std::string print(const PlayerRef& player, bool roles_as_declarations);
// A role as the setplay's :players list declares it: always `(playerRole :roleName X)`.
std::string print_declaration(const PlayerRef& player);
// A setplay without the comments written before it (those lie outside its span).
std::string print_setplay_body(const Setplay& setplay);

}  // namespace setplay::fragment
