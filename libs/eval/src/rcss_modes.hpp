// rcssserver's play mode names beside core's, from our side (we are the left team): the
// one table the trainer sets a scenario's mode by and the game log is read back by.
// Private to eval's real trials.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "setplay/core/vocabulary.hpp"

namespace setplay::eval::rcss {

inline constexpr std::pair<std::string_view, std::string_view> kPlayModes[] = {  // {core, rcss}
    {"play_on", "play_on"},       {"ck_our", "corner_kick_l"}, {"ck_opp", "corner_kick_r"},
    {"fk_our", "free_kick_l"},    {"fk_opp", "free_kick_r"},   {"ki_our", "kick_in_l"},
    {"ki_opp", "kick_in_r"},      {"gk_our", "goal_kick_l"},   {"gk_opp", "goal_kick_r"},
    {"ko_our", "kick_off_l"},     {"ko_opp", "kick_off_r"},    {"ifk_our", "indirect_free_kick_l"},
    {"ifk_opp", "indirect_free_kick_r"}};

// The rcss mode a trial starts in: one of our set pieces, or play on (also for no mode);
// empty for anything else (a trial plays our set pieces only).
inline std::string rcss_mode(std::string_view core) {
  if (core.empty()) return "play_on";
  if (core != "play_on" && !is_restart_of(core, ModeSide::our)) return {};
  for (const auto& [ours, rcss] : kPlayModes)
    if (ours == core) return std::string(rcss);
  return {};
}

// Core's name of an rcss mode; rcss's own where core has none (goal_l, ...).
inline std::string core_mode(std::string_view rcss) {
  for (const auto& [core, theirs] : kPlayModes)
    if (theirs == rcss) return std::string(core);
  return std::string(rcss);
}

}  // namespace setplay::eval::rcss
