// setplay::exec's WorldView over librcsc's world model, as one snapshot a cycle.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "setplay/exec/world.hpp"

namespace rcsc {
class WorldModel;
}

namespace setplay::helios {

// A player whose position librcsc last saw (or heard) more than this many cycles ago is
// not in the view: it is unknown, not at a stale spot or at the origin.
inline constexpr int kMaxPositionAge = 30;
// Opponents whose number librcsc does not know (beyond 20 m the server gives none) are
// in the view as numbers 12, 13, ...: no setplay names those.
inline constexpr std::uint32_t kFirstUnnamedOpponent = 12;

// rcss play modes (librcsc's GameMode, from our side) as core's names: the side that
// kicks decides `_our`/`_opp`; fouls, back passes and faults give the free kick to the
// other side; what core has no name for reads as play_on.
std::string core_play_mode(const rcsc::WorldModel& wm);

class RcscView final : public exec::WorldView {
 public:
  // `time`: the agent's own cycle count (monotonic, also while rcss's clock stands).
  RcscView(const rcsc::WorldModel& wm, std::uint32_t time);

  const FieldProfile& profile() const override { return profile_; }
  Vec2 ball() const override { return ball_; }
  Vec2 ball_velocity() const override { return ball_velocity_; }
  std::span<const exec::PlayerState> players() const override { return players_; }
  std::optional<exec::PlayerId> ball_owner() const override { return owner_; }
  std::string_view play_mode() const override { return play_mode_; }
  std::uint32_t time() const override { return time_; }
  exec::Score score() const override { return score_; }
  const ParameterValue* parameter(std::string_view) const override { return nullptr; }

  const exec::PlayerState* find(Team team, std::uint32_t number) const;

 private:
  const FieldProfile& profile_;
  Vec2 ball_, ball_velocity_;
  std::vector<exec::PlayerState> players_;
  std::optional<exec::PlayerId> owner_;
  std::string play_mode_;
  std::uint32_t time_ = 0;
  exec::Score score_;
};

}  // namespace setplay::helios
