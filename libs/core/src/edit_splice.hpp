// Private to libs/core/: turns "this setplay became that one" into the smallest splices of
// its text. Both trees are compared node by node (equality ignores spans); where only
// child nodes differ the comparison descends, and where a node's own fields differ that
// node is reprinted by the printer over its span, re-indented to its place. One element
// added to or removed from a list is inserted or cut without touching its siblings.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/core/model.hpp"
#include "setplay/support/text_patch.hpp"

namespace setplay::edit_detail {

using Splice = text_patch::Splice;

// The splices that turn `text` (whose parse holds `before`) into text that parses to
// `after`, in source order and disjoint. `roles_as_declarations`: the prefix-role rule
// of `after`.
std::vector<Splice> diff_setplay(std::string_view text, const Setplay& before,
                                 const Setplay& after, bool roles_as_declarations);

// The printer's text for a node at `offset` of `text`: every line after the first shifted
// by the indentation of the line the node starts on.
std::string reindent(std::string_view fragment, std::string_view text, std::uint32_t offset);

}  // namespace setplay::edit_detail
