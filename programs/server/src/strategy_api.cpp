// POST /api/strategy/edit and POST /api/strategy/targets (docs/api.md): the command is
// decoded strictly here and carried out by team (strategy_edit.hpp); targets and assignments are
// libs/team/'s functions, never recomputed by the browser.
#include "strategy_api.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "api_error.hpp"
#include "library_store.hpp"
#include "patch_json.hpp"
#include "setplay/team/strategy_edit.hpp"
#include "setplay/team/strategy.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay::server {

using nlohmann::json;

namespace {

ApiError bad_field(const std::string& pointer, const std::string& what) {
  return ApiError(400, pointer.substr(1) + " " + what, {{"path", pointer}});
}

double finite(const json& object, const char* field, const std::string& at) {
  auto it = object.find(field);
  if (it == object.end() || !it->is_number() || !std::isfinite(it->get<double>()))
    throw bad_field(at + "/" + field, "must be a finite number");
  return it->get<double>();
}

std::uint32_t index_field(const json& command, const char* field) {
  auto it = command.find(field);
  if (it == command.end() || !it->is_number_unsigned() ||
      it->get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
    throw bad_field(std::string("/command/") + field, "must be an unsigned integer");
  return it->get<std::uint32_t>();
}

std::string formation_field(const json& command) {
  auto it = command.find("formation");
  if (it == command.end() || !it->is_string() || it->get<std::string>().empty())
    throw bad_field("/command/formation", "must be a formation's name");
  return it->get<std::string>();
}

void only_fields(const json& command, std::initializer_list<const char*> fields) {
  for (const auto& [key, value] : command.items()) {
    bool known = key == "type";
    for (const char* f : fields) known = known || key == f;
    if (!known) throw bad_field("/command/" + key, "is not a field of this command");
  }
}

team::PositioningAddress positioning_address(const json& command) {
  return {formation_field(command), index_field(command, "positioning")};
}

team::Bound bound(const json& corner, std::size_t i) {
  const std::string at = "/command/corner/" + std::to_string(i);
  if (!corner[i].is_string()) throw bad_field(at, "must be \"min\" or \"max\"");
  const std::string b = corner[i].get<std::string>();
  if (b == "min") return team::Bound::min;
  if (b == "max") return team::Bound::max;
  throw bad_field(at, "must be \"min\" or \"max\"");
}

team::StrategyCommand decode_strategy_command(const json& command) {
  if (!command.is_object()) throw ApiError(400, "field \"command\" must be an object", {{"path", "/command"}});
  auto type = command.find("type");
  if (type == command.end() || !type->is_string())
    throw ApiError(400, "command.type must be a string naming the command", {{"path", "/command/type"}});
  const std::string name = type->get<std::string>();
  if (name == "setHome" || name == "setAttraction") {
    only_fields(command, {"formation", "positioning", "x", "y"});
    const auto at = positioning_address(command);
    const double x = finite(command, "x", "/command"), y = finite(command, "y", "/command");
    if (name == "setHome") return team::SetHome{at, x, y};
    return team::SetAttraction{at, x, y};
  }
  if (name == "setRegionCorner") {
    only_fields(command, {"formation", "positioning", "corner", "x", "y"});
    const auto at = positioning_address(command);
    auto corner = command.find("corner");
    if (corner == command.end() || !corner->is_array() || corner->size() != 2)
      throw bad_field("/command/corner", "must be [xBound, yBound], each \"min\" or \"max\"");
    return team::SetRegionCorner{at, bound(*corner, 0), bound(*corner, 1), finite(command, "x", "/command"),
                                          finite(command, "y", "/command")};
  }
  if (name == "movePriority") {
    only_fields(command, {"formation", "from", "to"});
    return team::MovePriority{formation_field(command), index_field(command, "from"), index_field(command, "to")};
  }
  throw ApiError(400, "command.type \"" + name +
                          "\" is not a strategy command (setHome, setRegionCorner, setAttraction, movePriority)",
                 {{"path", "/command/type"}});
}

// The strategy of the request's "text"; a text that does not decode is 422 at its field.
team::Strategy decoded_strategy(const std::string& text) {
  auto strategy = team::decode_strategy(text, profile_names());
  // "strategy /our: ..." at a field, "strategy: not JSON: ..." for the whole text.
  if (!strategy) {
    const Failure& failure = strategy.error();
    throw ApiError(422, (failure.where.empty() ? "strategy: " : "strategy ") + describe(failure), {{"path", failure.where}});
  }
  return std::move(strategy).value();
}

team::Vec point_field(const json& value, const std::string& at) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number() ||
      !std::isfinite(value[0].get<double>()) || !std::isfinite(value[1].get<double>()))
    throw bad_field(at, "must be [x, y], two finite numbers (metres)");
  return {value[0].get<double>(), value[1].get<double>()};
}

const std::string& text_field(const json& request) {
  auto it = request.find("text");
  if (it == request.end() || !it->is_string()) throw bad_field("/text", "must be the strategy file's text");
  return it->get_ref<const std::string&>();
}

}  // namespace

json strategy_edit_route(const json& request) {
  for (const auto& [key, value] : request.items())
    if (key != "text" && key != "command") throw bad_field("/" + key, "is not a field of this request");
  const std::string& text = text_field(request);
  auto command_it = request.find("command");
  if (command_it == request.end()) throw ApiError(400, "missing field \"command\"", {{"path", "/command"}});
  const team::StrategyCommand command = decode_strategy_command(*command_it);
  decoded_strategy(text);  // the profile is checked against core's table too
  const Result<team::StrategyEdit> result = team::apply_strategy_edit(text, command);
  if (!result) {
    const std::string name(team::strategy_command_name(command));
    throw ApiError(422, name + ": " + describe(result.error()), {{"path", result.error().where}, {"command", name}});
  }
  return {{"changed", !result->patch.empty()},
          {"patch", patch_json(result->patch)},
          {"undo", patch_json(result->undo)},
          {"text", text_patch::apply_patch(text, result->patch)}};
}

json strategy_targets_route(const json& request) {
  for (const auto& [key, value] : request.items())
    if (key != "text" && key != "ball" && key != "formation" && key != "side" && key != "robots")
      throw bad_field("/" + key, "is not a field of this request");
  const std::string& text = text_field(request);
  auto ball_it = request.find("ball");
  if (ball_it == request.end()) throw ApiError(400, "missing field \"ball\"", {{"path", "/ball"}});
  const team::Vec ball = point_field(*ball_it, "/ball");
  team::Side side = team::Side::ours;
  if (auto it = request.find("side"); it != request.end()) {
    if (*it == "theirs") side = team::Side::theirs;
    else if (*it != "ours") throw bad_field("/side", "must be \"ours\" or \"theirs\"");
  }
  const team::Strategy strategy = decoded_strategy(text);
  const team::Formation* formation = &strategy.our_formation();
  if (side == team::Side::theirs) formation = &strategy.opponent_formation();
  if (auto it = request.find("formation"); it != request.end()) {
    if (!it->is_string()) throw bad_field("/formation", "must be a formation's name");
    formation = strategy.find(it->get<std::string>());
    if (formation == nullptr) throw ApiError(404, "no formation named \"" + it->get<std::string>() + "\"", {{"path", "/formation"}});
  }
  // The robots the coach assigns: as given, or one per positioning standing at its home
  // (uniform numbers from 2: number 1 is the goalie, who takes no part).
  std::vector<team::Robot> robots;
  if (auto it = request.find("robots"); it != request.end()) {
    if (!it->is_array() || it->size() > 64) throw bad_field("/robots", "must be a list of at most 64 robots");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& r = (*it)[i];
      const std::string at = "/robots/" + std::to_string(i);
      if (!r.is_object()) throw bad_field(at, "must be {number, x, y[, goalie]}");
      for (const auto& [key, value] : r.items())
        if (key != "number" && key != "x" && key != "y" && key != "goalie") throw bad_field(at + "/" + key, "is not a field of a robot");
      auto number = r.find("number");
      if (number == r.end() || !number->is_number_unsigned() || number->get<std::uint64_t>() > 99)
        throw bad_field(at + "/number", "must be a uniform number 0-99");
      auto goalie = r.find("goalie");
      if (goalie != r.end() && !goalie->is_boolean()) throw bad_field(at + "/goalie", "must be true or false");
      robots.push_back({number->get<int>(), {finite(r, "x", at), finite(r, "y", at)}, goalie != r.end() && goalie->get<bool>()});
    }
  } else {
    for (std::size_t i = 0; i < formation->positionings.size(); ++i) {
      team::Vec home = formation->positionings[i].home;
      if (side == team::Side::theirs) home = team::half_turn(home);
      robots.push_back({static_cast<int>(i) + 2, home, false});
    }
  }
  // The positionings as decoded (what the editor draws) and their targets for the ball.
  auto pair = [](team::Vec v) { return json::array({v.x, v.y}); };
  json targets = json::array(), positionings = json::array();
  for (const team::Positioning& p : formation->positionings) {
    const team::Vec t = team::target_of(p, ball, side);
    targets.push_back({{"name", p.name}, {"x", t.x}, {"y", t.y}});
    positionings.push_back({{"name", p.name}, {"home", pair(p.home)},
                            {"region", {{"min", pair(p.region.min)}, {"max", pair(p.region.max)}}},
                            {"attraction", pair(p.attraction)}});
  }
  json formations = json::array();
  for (const team::Formation& f : strategy.formations) formations.push_back(f.name);
  json priority = json::array();
  for (int index : formation->priority) priority.push_back(formation->positionings[static_cast<std::size_t>(index)].name);
  json robots_json = json::array();
  const std::vector<int> assignment = team::assign_positionings(*formation, ball, robots, side);
  for (std::size_t i = 0; i < robots.size(); ++i)
    robots_json.push_back({{"number", robots[i].number}, {"x", robots[i].position.x}, {"y", robots[i].position.y},
                           {"goalie", robots[i].goalie}, {"positioning", assignment[i]}});
  return {{"profile", strategy.profile},     {"formations", formations}, {"formation", formation->name},
          {"positionings", positionings},   {"targets", targets},       {"priority", priority},
          {"robots", robots_json}};
}

json strategy_listing_facts(std::string_view text) {
  const auto strategy = team::decode_strategy(text, profile_names());
  if (!strategy) {
    return {{"error", describe(strategy.error())}};
  }
  json formations = json::array();
  for (const team::Formation& f : strategy->formations) formations.push_back(f.name);
  return {{"profile", {{"name", strategy->profile}, {"source", "strategy"}}}, {"formations", formations}};
}

void attach_library_strategy(preview::Scenario& scenario, const LibraryStore& library) {
  const std::string& file = scenario.strategy_file;
  if (file.empty()) return;
  constexpr std::string_view suffix = ".strategy.json";
  const auto name = library_name(file);
  if (file.find_first_of("/\\") != std::string::npos || file.size() <= suffix.size() ||
      file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0 || !name || !is_strategy_name(*name)) {
    throw ApiError(400, "scenario: /strategy: \"" + file + "\" is not a strategy file of the library (NAME.strategy.json)",
                   {{"path", "/strategy"}});
  }
  auto found = library.read(*name);
  if (!found) throw ApiError(404, "scenario: /strategy: no library file " + file, {{"path", "/strategy"}});
  Result<team::Strategy> strategy = preview::decode_strategy_text(found->text);
  if (!strategy) {
    throw ApiError(422, "scenario: " + file + ": " + describe(strategy.error()), {{"path", strategy.error().where}});
  }
  if (strategy->profile != scenario.profile) {
    throw ApiError(422, "scenario: /strategy: " + file + " is for the " + strategy->profile + " profile, the scenario for " +
                            scenario.profile,
                   {{"path", "/strategy"}});
  }
  scenario.strategy = std::make_shared<const team::Strategy>(std::move(*strategy));
}

}  // namespace setplay::server
