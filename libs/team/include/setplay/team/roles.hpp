// Roles (docs/formations.md, CAMBADA's seed 000, sections 4.2-4.3 and 5.2): the open-play
// roles each robot picks every cycle, and the set-piece roles given by distance to the
// ball. Pure functions on values, like strategy.hpp.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "setplay/team/strategy.hpp"
#include "setplay/support/enum_names.hpp"

namespace setplay::team {

enum class OpenPlayRole { goalie, striker, supporter, backup_striker };
inline constexpr auto kOpenPlayRoleNames =
    enum_names<OpenPlayRole>({{OpenPlayRole::goalie, "goalie"}, {OpenPlayRole::striker, "striker"},
                              {OpenPlayRole::supporter, "supporter"}, {OpenPlayRole::backup_striker, "backupStriker"}});
static_assert(kOpenPlayRoleNames.in_order());
inline std::string_view open_play_role_name(OpenPlayRole role) { return kOpenPlayRoleNames.name(role); }

enum class SetPieceRole { toucher, replacer, receiver, barrier, parking };
inline constexpr auto kSetPieceRoleNames =
    enum_names<SetPieceRole>({{SetPieceRole::toucher, "toucher"}, {SetPieceRole::replacer, "replacer"},
                              {SetPieceRole::receiver, "receiver"}, {SetPieceRole::barrier, "barrier"},
                              {SetPieceRole::parking, "parking"}});
static_assert(kSetPieceRoleNames.in_order());
inline std::string_view set_piece_role_name(SetPieceRole role) { return kSetPieceRoleNames.name(role); }
// The set-piece role a setplay role's name stands for ("replacer", "receiverLeft",
// "RoleBarrier" ...; case does not matter), if any.
std::optional<SetPieceRole> set_piece_role_of(std::string_view role_name);

// A set-piece role to give, and to how many robots (1: an exclusive role).
struct SetPieceSlot {
  SetPieceRole role;
  int count = 1;
};

// The robots sorted by their distance to the ball, the lower uniform number first when
// two are as far; the goalie left out. The paper's rule: each role in the order given
// takes the nearest robots left, as many as its count (an exclusive role goes to the
// nearest, and a robot that sees a lower number take it gives way).
// result[i] = index into `slots` robot i takes, or -1.
std::vector<int> assign_set_piece_roles(std::span<const SetPieceSlot> slots, Vec ball, std::span<const Robot> robots);

}  // namespace setplay::team
