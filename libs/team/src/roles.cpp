// Set-piece roles by distance to the ball (CAMBADA's section 5.2).
#include "setplay/team/roles.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <string>

namespace setplay::team {

std::optional<SetPieceRole> set_piece_role_of(std::string_view role_name) {
  std::string lower;
  for (char c : role_name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.rfind("role", 0) == 0) lower.erase(0, 4);
  for (const auto& [role, name] : kSetPieceRoleNames)
    if (lower.rfind(name, 0) == 0) return role;
  return std::nullopt;
}

std::vector<int> assign_set_piece_roles(std::span<const SetPieceSlot> slots, Vec ball, std::span<const Robot> robots) {
  std::vector<std::size_t> order;
  for (std::size_t r = 0; r < robots.size(); ++r)
    if (!robots[r].goalie) order.push_back(r);
  auto distance_squared = [&](std::size_t r) {
    const double dx = robots[r].position.x - ball.x, dy = robots[r].position.y - ball.y;
    return dx * dx + dy * dy;
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double da = distance_squared(a), db = distance_squared(b);
    if (da != db) return da < db;
    return robots[a].number < robots[b].number;
  });
  std::vector<int> result(robots.size(), -1);
  std::size_t next = 0;
  for (std::size_t s = 0; s < slots.size(); ++s)
    for (int k = 0; k < slots[s].count && next < order.size(); ++k) result[order[next++]] = static_cast<int>(s);
  return result;
}

}  // namespace setplay::team
