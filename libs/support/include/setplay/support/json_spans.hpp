// JSON text with the byte span of every value, for edits that rewrite only what changed:
// the scenario edits (setplay/preview/scenario_edit.hpp) and the strategy edits
// (team's strategy_edit.hpp) read a text that their strict decoder has already accepted, find the
// values a command changes, and splice new text over exactly those bytes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "setplay/support/text_patch.hpp"

namespace setplay::json_spans {

struct Span {
  std::uint32_t begin = 0, end = 0;
};

struct Member;

struct Node {
  char kind = 0;  // '{' object, '[' array, '"' string, '0' number, 'l' literal
  Span span;
  // A struct, not std::pair<std::string, Node>: a pair of the incomplete Node does not
  // compile with clang's libstdc++ checks (clang-14, clang-16); a vector of an
  // incomplete type is allowed.
  std::vector<Member> members;
  std::vector<Node> elements;

  const Node* member(std::string_view key) const;
};

struct Member {
  std::string key;  // raw key text (escapes as written)
  Node value;
};

inline const Node* Node::member(std::string_view key) const {
  for (const auto& [name, value] : members)
    if (name == key) return &value;
  return nullptr;
}

// The tree of `text`, which a strict decoder accepted first (this reader checks only the
// structure it walks); nullopt when it is not one JSON value or nests deeper than 600.
std::optional<Node> scan(std::string_view text);

// Splices of one edit never overlap; text_patch::merge makes them one patch.
using text_patch::Splice;

// The blanks a member or element of `container` starts with (its indentation), so that
// an inserted one lines up with its siblings; a single space when it has none.
std::string leading_blanks(std::string_view text, const Node& container);

// Appends `item` (a member `"key": value` of an object, or an element of an array).
Splice append_item(std::string_view text, const Node& container, const std::string& item);

}  // namespace setplay::json_spans
