// Participant selection (the initiator's) and its S message (docs/preview.md, "Participants").
#include <algorithm>

#include "setplay/exec/assignment.hpp"
#include "setplay/exec/executor.hpp"

namespace setplay::exec {

std::vector<std::string> setplay_roles(const Setplay& setplay) {
  std::vector<std::string> roles;
  auto add = [&](const std::string& role) {
    if (std::find(roles.begin(), roles.end(), role) == roles.end()) roles.push_back(role);
  };
  for (const PlayerRef& ref : setplay.players)
    if (ref.is_role()) add(ref.role);
  for (const Step& step : setplay.steps)  // roles used but not declared still need players
    for (const Participant& participant : step.participants)
      if (participant.player.is_role()) add(participant.player.role);
  for (const Step& step : setplay.steps)
    if (step.lead_player && step.lead_player->is_role()) add(step.lead_player->role);
  return roles;
}

namespace {
const Step& first_step(const Setplay& setplay) {
  for (const Step& step : setplay.steps)
    if (step.id == 0) return step;
  return setplay.steps.front();
}
}  // namespace

Result<RoleTable> select_participants(const Setplay& setplay, const WorldView& world,
                                      const SelectionOptions& options) {
  const RoleTable none;
  const Situation situation(world, none);
  std::vector<std::uint32_t> bound;
  for (const PlayerRef& ref : setplay.players) {
    if (ref.is_role() || ref.team != Team::our || ref.number == 0) continue;
    if (!situation.find(Team::our, ref.number)) {
      return Failure{"the setplay names our player " + std::to_string(ref.number) + ", who is not in the scenario", {}};
    }
    bound.push_back(ref.number);
  }
  const std::vector<std::string> roles = setplay_roles(setplay);
  std::vector<const PlayerState*> free_players;
  for (const PlayerState& player : world.players())
    if (player.team == Team::our && std::find(bound.begin(), bound.end(), player.number) == bound.end() &&
        player.number != options.goalkeeper.value_or(0))
      free_players.push_back(&player);
  if (roles.size() > free_players.size()) {
    return Failure{"the setplay has " + std::to_string(roles.size()) + " roles but the scenario has only " +
                       std::to_string(free_players.size()) + " free players of ours" +
                       (options.goalkeeper ? " besides the goalkeeper" : ""),
                   {}};
  }
  if (setplay.steps.empty()) {
    return Failure{"setplay `" + setplay.name + "` has no steps", {}};
  }

  const Vec2 ball = world.ball();
  const Step& first = first_step(setplay);
  std::vector<std::string> positioned;
  std::vector<Vec2> targets;
  for (const std::string& role : roles) {
    for (const Participant& participant : first.participants) {
      if (participant.player.is_role() && participant.player.role == role && participant.at) {
        positioned.push_back(role);
        targets.push_back(centre(resolve_region(*participant.at, situation), ball));
        break;
      }
    }
  }
  std::vector<std::vector<double>> cost(positioned.size(), std::vector<double>(free_players.size()));
  std::vector<std::size_t> order(positioned.size());
  for (std::size_t r = 0; r < positioned.size(); ++r) order[r] = r;
  if (options.assignment == Assignment::greedy) {
    // CAMBADA's priority: the position nearest the ball first (declaration order on ties).
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return distance(targets[a], ball) < distance(targets[b], ball);
    });
  }
  for (std::size_t r = 0; r < positioned.size(); ++r)
    for (std::size_t p = 0; p < free_players.size(); ++p)
      cost[r][p] = distance(free_players[p]->position, targets[order[r]]);
  const std::vector<std::size_t> chosen =
      options.assignment == Assignment::greedy ? assign_greedy(cost) : assign_optimal(cost);
  std::vector<std::string> given(free_players.size());
  for (std::size_t r = 0; r < chosen.size(); ++r) given[chosen[r]] = positioned[order[r]];
  // Roles without a place in step 0: the nearest remaining player to the ball.
  for (const std::string& role : roles) {
    if (std::find(positioned.begin(), positioned.end(), role) != positioned.end()) continue;
    std::size_t best = free_players.size();
    for (std::size_t p = 0; p < free_players.size(); ++p)
      if (given[p].empty() && (best == free_players.size() || distance(free_players[p]->position, ball) <
                                                                  distance(free_players[best]->position, ball)))
        best = p;
    given[best] = role;
  }
  RoleTable table;
  for (const std::string& role : roles)
    for (std::size_t p = 0; p < free_players.size(); ++p)
      if (given[p] == role) table.emplace_back(role, free_players[p]->number);
  return table;
}

Result<std::vector<Start>> starts(const Setplay& setplay, const WorldView& world, const SelectionOptions& options,
                                  const Semantics& semantics) {
  return semantics.starts(setplay, world, options);
}

Result<std::vector<Start>> thesis_starts(const Setplay& setplay, const WorldView& world,
                                         const SelectionOptions& options) {
  auto roles = select_participants(setplay, world, options);
  if (!roles) return roles.error();
  // Step 0's lead player, else the first role's player; a coach (0) when that is no
  // player of ours.
  const Step& first = first_step(setplay);
  std::uint32_t number = 0;
  if (first.lead_player) {
    const auto found = Situation(world, *roles).resolve_players({*first.lead_player});
    if (!found.empty()) number = found.front()->number;
  }
  if (number == 0 && !roles->empty()) number = roles->front().second;
  return std::vector<Start>{{number, std::move(*roles)}};
}

RoleTable fcportugal_staffing(const Setplay& setplay, const WorldView& world, std::uint32_t starter,
                              const SelectionOptions& options, double sight) {
  const std::vector<std::string> roles = setplay_roles(setplay);
  const Step& first = first_step(setplay);
  std::string lead_role;
  if (first.lead_player) {
    if (first.lead_player->is_role()) lead_role = first.lead_player->role;
  } else if (!roles.empty()) {
    lead_role = roles.front();
  }
  std::vector<std::uint32_t> taken{starter};
  for (const PlayerRef& ref : setplay.players)
    if (!ref.is_role() && ref.team == Team::our && ref.number != 0) taken.push_back(ref.number);
  // The library's goalie is player 1 unless the scenario says otherwise; it never gets a
  // role by choice, only as the fallback below.
  const std::uint32_t goalie = options.goalkeeper.value_or(1);
  constexpr std::uint32_t kFallback = 1;  // the library's answer when it knows no mate
  const PlayerState* self = nullptr;
  for (const PlayerState& player : world.players())
    if (player.team == Team::our && player.number == starter) self = &player;
  RoleTable table;
  if (!lead_role.empty()) table.emplace_back(lead_role, starter);
  const Vec2 ball = world.ball();
  for (const std::string& role : roles) {
    if (role == lead_role) continue;
    Vec2 target = ball;
    for (const Participant& participant : first.participants)
      if (participant.player.is_role() && participant.player.role == role && participant.at) {
        target = centre(resolve_region(*participant.at, Situation(world, table)), ball);
        break;
      }
    const PlayerState* best = nullptr;
    for (const PlayerState& player : world.players()) {
      if (player.team != Team::our || player.number == goalie ||
          std::find(taken.begin(), taken.end(), player.number) != taken.end())
        continue;
      if (self && distance(self->position, player.position) > sight) continue;  // no number seen
      if (!best || distance(player.position, target) < distance(best->position, target)) best = &player;
    }
    const std::uint32_t number = best ? best->number : kFallback;
    if (best) taken.push_back(number);
    table.emplace_back(role, number);
  }
  // In the setplay's role order, as select_participants gives it.
  RoleTable ordered;
  for (const std::string& role : roles)
    if (const auto number = number_of(table, role)) ordered.emplace_back(role, *number);
  return ordered;
}

TeamMessage start_message(const Setplay& setplay, const RoleTable& roles) {
  TeamMessage message;
  message.kind = TeamMessage::Kind::start;
  message.setplay_id = setplay.id.value_or(0);
  // The setplay's :players in order (the thesis' form), then roles it only uses in steps.
  std::vector<std::string> named;
  for (const PlayerRef& ref : setplay.players) {
    if (ref.is_role()) {
      if (std::find(named.begin(), named.end(), ref.role) != named.end()) continue;
      named.push_back(ref.role);
      if (const auto number = number_of(roles, ref.role)) message.players.push_back(*number);
    } else if (ref.team == Team::our && ref.number != 0) {
      message.players.push_back(ref.number);
    }
  }
  for (const auto& [role, number] : roles)
    if (std::find(named.begin(), named.end(), role) == named.end()) message.players.push_back(number);
  return message;
}

std::optional<RoleTable> roles_from_start(const Setplay& setplay, const TeamMessage& start) {
  if (start.kind != TeamMessage::Kind::start || start.setplay_id != setplay.id.value_or(0)) return std::nullopt;
  const std::vector<std::string> roles = setplay_roles(setplay);
  RoleTable table;
  std::size_t at = 0;
  std::vector<std::string> named;
  for (const PlayerRef& ref : setplay.players) {
    if (ref.is_role()) {
      if (std::find(named.begin(), named.end(), ref.role) != named.end()) continue;
      named.push_back(ref.role);
      if (at >= start.players.size()) return std::nullopt;
      table.emplace_back(ref.role, start.players[at++]);
    } else if (ref.team == Team::our && ref.number != 0) {
      if (at >= start.players.size() || start.players[at++] != ref.number) return std::nullopt;
    }
  }
  for (const std::string& role : roles) {
    if (std::find(named.begin(), named.end(), role) != named.end()) continue;
    if (at >= start.players.size()) return std::nullopt;
    table.emplace_back(role, start.players[at++]);
  }
  if (at != start.players.size()) return std::nullopt;
  // In the setplay's role order, as select_participants gives it.
  RoleTable ordered;
  for (const std::string& role : roles)
    if (const auto number = number_of(table, role)) ordered.emplace_back(role, *number);
  return ordered;
}

}  // namespace setplay::exec
