// Set-piece roles by distance to the ball, ties by the lower uniform number.
#include <gtest/gtest.h>

#include "setplay/team/roles.hpp"

namespace setplay::team {
namespace {

TEST(SetPieceRoles, TheNearestTakesTheExclusiveRoleAndTheLowerNumberWinsATie) {
  const SetPieceSlot slots[] = {{SetPieceRole::toucher, 1}, {SetPieceRole::replacer, 1}};
  // Robots 6 and 2 are both 1 m from the ball: 2 is the toucher, 6 the replacer; 4 is
  // farther and keeps no role; the goalie 1, nearest of all, takes none.
  const std::vector<Robot> robots{{6, {1, 0}, false}, {4, {3, 0}, false}, {2, {0, 1}, false}, {1, {0, 0.5}, true}};
  EXPECT_EQ(assign_set_piece_roles(slots, {0, 0}, robots), (std::vector<int>{1, -1, 0, -1}));
  // The same robots in another order: the same choice.
  const std::vector<Robot> reversed{robots.rbegin(), robots.rend()};
  EXPECT_EQ(assign_set_piece_roles(slots, {0, 0}, reversed), (std::vector<int>{-1, 0, -1, 1}));
}

TEST(SetPieceRoles, ARoleWithACountTakesThatManyOfTheNearestLeft) {
  const SetPieceSlot slots[] = {{SetPieceRole::barrier, 3}, {SetPieceRole::parking, 5}};
  const std::vector<Robot> robots{{2, {4, 0}, false}, {3, {1, 0}, false}, {4, {2, 0}, false}, {5, {-2, 0}, false},
                                  {7, {0, 2}, false}};
  // Distances 4, 1, 2, 2, 2: robot 3, then 4 and 5 (the tie with 7 goes to the lower numbers).
  EXPECT_EQ(assign_set_piece_roles(slots, {0, 0}, robots), (std::vector<int>{1, 0, 0, 0, 1}));
}

TEST(SetPieceRoles, SetplayRoleNamesStandForTheirSetPieceRole) {
  EXPECT_EQ(set_piece_role_of("replacer"), SetPieceRole::replacer);
  EXPECT_EQ(set_piece_role_of("receiverLeft"), SetPieceRole::receiver);
  EXPECT_EQ(set_piece_role_of("RoleBarrier"), SetPieceRole::barrier);
  EXPECT_EQ(set_piece_role_of("Toucher"), SetPieceRole::toucher);
  EXPECT_EQ(set_piece_role_of("shooter"), std::nullopt);
  EXPECT_EQ(open_play_role_name(OpenPlayRole::backup_striker), "backupStriker");
}

}  // namespace
}  // namespace setplay::team
