// Private to libs/core/: how findings name things, shared by the validator and the agent's
// rules (agent_checks.cpp), so that both bound a name alike (issue 23) and say the same.
#pragma once

#include <string>
#include <string_view>

#include "setplay/core/model.hpp"
#include "text_rules.hpp"

namespace setplay::finding_text {

// A name as the messages show it: cut after 64 bytes (at a character's start), so that a
// finding stays short whatever the file holds (issue 23), as the parser's `quoted` does.
inline std::string shown(std::string_view name) {
  constexpr std::size_t kShown = 64;
  if (name.size() <= kShown) return std::string(name);
  std::size_t cut = kShown;
  while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
  return text_rules::concat(name.substr(0, cut), "...");
}

inline std::string quoted(std::string_view name) { return text_rules::concat("`", shown(name), "`"); }

inline std::string player_text(const PlayerRef& player) {
  if (player.is_role()) return quoted(player.role);
  return text_rules::concat("(player :team ", player.team == Team::our ? "our" : "opp", " :number ",
                            std::to_string(player.number), ")");
}

// The same role, or the same explicit player.
inline bool same_player(const PlayerRef& a, const PlayerRef& b) {
  if (a.is_role() || b.is_role()) return a.role == b.role;
  return a.team == b.team && a.number == b.number;
}

// A node built without a span (C++ or JSON input) takes its nearest located parent's.
inline Span most_specific(Span node, Span outer) { return node.empty() ? outer : node; }

}  // namespace setplay::finding_text
