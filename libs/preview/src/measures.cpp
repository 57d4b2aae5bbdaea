// The coordination measures of a trace (setplay/preview/measures.hpp, docs/formations.md).
#include "setplay/preview/measures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include <cstdio>

#include "setplay/team/roles.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay::preview {
namespace {

// The paper's three classes of game state (Table 2).
const char* state_class(const std::string& play_mode) {
  switch (play_mode_info(play_mode).side) {
    case ModeSide::our: return "setPieceFor";
    case ModeSide::opp: return "setPieceAgainst";
    case ModeSide::none: break;
  }
  return "openPlay";
}

double percent(std::uint64_t part, std::uint64_t whole) {
  return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

std::string fixed(double value, int digits = 1) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

double mean_metres(std::uint64_t millimetres, std::uint64_t samples) {
  return samples == 0 ? 0.0 : static_cast<double>(millimetres) / 1000.0 / static_cast<double>(samples);
}

double minutes(const Measures& m) { return static_cast<double>(m.robot_cycles) * m.cycle_seconds / 60.0; }

}  // namespace

void Measures::add(const Measures& o) {
  if (cycle_seconds == 0) cycle_seconds = o.cycle_seconds;
  cycles += o.cycles;
  robot_cycles += o.robot_cycles;
  for (const auto& [role, n] : o.role_cycles) role_cycles[role] += n;
  for (const auto& [state, roles] : o.role_cycles_by_state)
    for (const auto& [role, n] : roles) role_cycles_by_state[state][role] += n;
  for (const auto& [behaviour, n] : o.behaviour_cycles) behaviour_cycles[behaviour] += n;
  for (const auto& [behaviour, n] : o.striker_behaviour_cycles) striker_behaviour_cycles[behaviour] += n;
  role_changes += o.role_changes;
  positioning_changes += o.positioning_changes;
  inconsistent_cycles += o.inconsistent_cycles;
  target_distance_mm += o.target_distance_mm;
  target_samples += o.target_samples;
  ball_distance_mm += o.ball_distance_mm;
  ball_samples += o.ball_samples;
  engaged_cycles += o.engaged_cycles;
}

namespace {

std::uint64_t millimetres(double metres) { return static_cast<std::uint64_t>(std::llround(metres * 1000)); }

// A robot's role for the measures: its formation role (teamRole); without a strategy, a
// participant's set-piece role by the name of its setplay role (CAMBADA's Toucher,
// Replacer, ...; a supporter by name), else "setplay". Empty: not counted (a bystander,
// a goalie).
std::string measured_role(const TracePlayer& p) {
  if (!p.team_role.empty()) return p.team_role == "goalie" ? std::string() : p.team_role;
  if (p.role.empty()) return {};
  const auto role = team::set_piece_role_of(p.role);
  if (role) return std::string(team::set_piece_role_name(*role));
  // CAMBADA's setplays name their RoleSupporter so (supporter, supporterLeft, ...).
  std::string lower(p.role.size(), ' ');
  std::transform(p.role.begin(), p.role.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find("supporter") != std::string::npos ? "supporter" : "setplay";
}

}  // namespace

void MeasuresCollector::add(const TraceRecord& record) {
  if (const auto* header = std::get_if<TraceHeader>(&record)) {
    measures_.cycle_seconds = header->cycle_seconds;
    ball_reach_ = header->player_radius + header->ball_radius + 0.05;
    return;
  }
  const auto* frame = std::get_if<TraceFrame>(&record);
  if (!frame) return;
  ++measures_.cycles;
  const char* state = state_class(frame->play_mode);
  int strikers = 0;
  std::optional<double> nearest;
  for (const TracePlayer& p : frame->players) {
    if (p.team != Team::our) continue;
    const std::string team_role = measured_role(p);
    if (team_role.empty()) continue;
    const double to_ball = distance(p.position, frame->ball);
    if (!nearest || to_ball < *nearest) nearest = to_ball;
    ++measures_.robot_cycles;
    ++measures_.role_cycles[team_role];
    ++measures_.role_cycles_by_state[state][team_role];
    if (!p.behaviour.empty()) {
      ++measures_.behaviour_cycles[p.behaviour];
      if (team_role == "striker") ++measures_.striker_behaviour_cycles[p.behaviour];
    }
    if (team_role == "striker") ++strikers;
    if (team_role == "supporter" && p.target) {
      measures_.target_distance_mm += millimetres(distance(p.position, *p.target));
      ++measures_.target_samples;
    }
    auto [role, first] = last_role_.try_emplace(p.number, team_role);
    if (!first && role->second != team_role) {
      ++measures_.role_changes;
      role->second = team_role;
    }
    auto [positioning, new_robot] = last_positioning_.try_emplace(p.number, p.positioning);
    if (!new_robot && positioning->second != p.positioning) {
      if (!positioning->second.empty() && !p.positioning.empty()) ++measures_.positioning_changes;
      positioning->second = p.positioning;
    }
  }
  if (strikers >= 2) ++measures_.inconsistent_cycles;
  if (nearest) {
    measures_.ball_distance_mm += millimetres(*nearest);
    ++measures_.ball_samples;
    if (*nearest <= ball_reach_) ++measures_.engaged_cycles;
  }
}

std::string measures_text(const Measures& m) {
  std::string out;
  const double seconds = static_cast<double>(m.cycles) * m.cycle_seconds;
  out += "measures over " + fixed(seconds) + " s of play, " + fixed(static_cast<double>(m.robot_cycles) * m.cycle_seconds) +
         " robot-seconds of our field robots (seed 000, Tables 5-8)\n";
  // Each value right-aligned under its column's heading, so the table reads as one.
  const auto cell = [](const std::string& value, std::size_t width) {
    return std::string(value.size() < width ? width - value.size() : 0, ' ') + value;
  };
  const auto name_cell = [](std::string name) {
    name.resize(std::max<std::size_t>(16, name.size() + 1), ' ');
    return name;
  };
  constexpr const char* kStates[] = {"openPlay", "setPieceFor", "setPieceAgainst"};
  out += "\nrole            % time";
  for (const char* state : kStates) out += "  " + std::string(state);
  out += "\n";
  for (const auto& [role, cycles] : m.role_cycles) {
    std::string line = name_cell(role) + cell(fixed(percent(cycles, m.robot_cycles)), 6);
    for (const char* state : kStates) {
      std::uint64_t in_state = 0, total = 0;
      if (auto it = m.role_cycles_by_state.find(state); it != m.role_cycles_by_state.end()) {
        for (const auto& [r, c] : it->second) total += c;
        if (auto r = it->second.find(role); r != it->second.end()) in_state = r->second;
      }
      line += "  " + cell(total ? fixed(percent(in_state, total)) : std::string("-"), std::string_view(state).size());
    }
    out += line + "\n";
  }
  std::uint64_t striker_cycles = m.role_cycles.count("striker") ? m.role_cycles.at("striker") : 0;
  out += "\nbehaviour       % time (any role)  % time (striker)\n";
  for (const auto& [behaviour, cycles] : m.behaviour_cycles) {
    const auto as_striker = m.striker_behaviour_cycles.count(behaviour) ? m.striker_behaviour_cycles.at(behaviour) : 0;
    out += name_cell(behaviour) + cell(fixed(percent(cycles, m.robot_cycles)), 17) + "  " +
           cell(fixed(percent(as_striker, striker_cycles)), 16) + "\n";
  }
  // The figures right-aligned in one column, their units after them.
  const auto figure = [&](const char* what, const std::string& value, const std::string& unit) {
    out += what;
    out += std::string(34 - std::string_view(what).size(), ' ') + cell(value, 8) + unit + "\n";
  };
  const double robot_minutes = minutes(m);
  out += "\n";
  figure("role changes per minute", fixed(robot_minutes > 0 ? static_cast<double>(m.role_changes) / robot_minutes : 0, 2), "");
  figure("positioning changes per minute",
         fixed(robot_minutes > 0 ? static_cast<double>(m.positioning_changes) / robot_minutes : 0, 2), "");
  figure("striker inconsistency", fixed(static_cast<double>(m.inconsistent_cycles) * m.cycle_seconds, 2),
         " s (" + fixed(percent(m.inconsistent_cycles, m.cycles), 2) + " % of the time)");
  figure("mean distance to target", fixed(mean_metres(m.target_distance_mm, m.target_samples), 2), " m");
  out += "\nball (Table 8)\n";
  figure("mean nearest distance to ball", fixed(mean_metres(m.ball_distance_mm, m.ball_samples), 2), " m");
  figure("time with ball engaged", fixed(percent(m.engaged_cycles, m.ball_samples), 2), " %");
  return out;
}

std::string measures_json(const Measures& m) {
  nlohmann::json j;
  j["seconds"] = static_cast<double>(m.cycles) * m.cycle_seconds;
  j["robotSeconds"] = static_cast<double>(m.robot_cycles) * m.cycle_seconds;
  j["rolePercent"] = nlohmann::json::object();
  for (const auto& [role, cycles] : m.role_cycles) j["rolePercent"][role] = percent(cycles, m.robot_cycles);
  j["rolePercentByState"] = nlohmann::json::object();
  for (const auto& [state, roles] : m.role_cycles_by_state) {
    std::uint64_t total = 0;
    for (const auto& [role, cycles] : roles) total += cycles;
    for (const auto& [role, cycles] : roles) j["rolePercentByState"][state][role] = percent(cycles, total);
  }
  const std::uint64_t striker_cycles = m.role_cycles.count("striker") ? m.role_cycles.at("striker") : 0;
  j["behaviourPercent"] = nlohmann::json::object();
  j["strikerBehaviourPercent"] = nlohmann::json::object();
  for (const auto& [behaviour, cycles] : m.behaviour_cycles) j["behaviourPercent"][behaviour] = percent(cycles, m.robot_cycles);
  for (const auto& [behaviour, cycles] : m.striker_behaviour_cycles)
    j["strikerBehaviourPercent"][behaviour] = percent(cycles, striker_cycles);
  const double robot_minutes = minutes(m);
  j["roleChangesPerMinute"] = robot_minutes > 0 ? static_cast<double>(m.role_changes) / robot_minutes : 0.0;
  j["positioningChangesPerMinute"] = robot_minutes > 0 ? static_cast<double>(m.positioning_changes) / robot_minutes : 0.0;
  j["strikerInconsistencySeconds"] = static_cast<double>(m.inconsistent_cycles) * m.cycle_seconds;
  j["strikerInconsistencyPercent"] = percent(m.inconsistent_cycles, m.cycles);
  j["meanDistanceToTarget"] = mean_metres(m.target_distance_mm, m.target_samples);
  j["meanNearestDistanceToBall"] = mean_metres(m.ball_distance_mm, m.ball_samples);
  j["ballEngagedPercent"] = percent(m.engaged_cycles, m.ball_samples);
  return j.dump();
}

}  // namespace setplay::preview
