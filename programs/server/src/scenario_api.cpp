// POST /api/scenario/edit (docs/api.md): decodes the command strictly and hands it to
// preview's scenario edits; the answer is the patch, its inverse and the new text.
#include "scenario_api.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>

#include "api_error.hpp"
#include "language_api.hpp"
#include "patch_json.hpp"
#include "setplay/preview/scenario_edit.hpp"

namespace setplay::server {

using nlohmann::json;

namespace {

ApiError bad_field(const std::string& field, const std::string& what) {
  return ApiError(400, "command." + field + " " + what, {{"path", "/command/" + field}});
}

double coordinate(const json& command, const char* field) {
  auto it = command.find(field);
  if (it == command.end() || !it->is_number() || !std::isfinite(it->get<double>()))
    throw bad_field(field, "must be a finite number");
  return it->get<double>();
}

std::uint32_t opponent_index(const json& command) {
  auto it = command.find("index");
  if (it == command.end() || !it->is_number_unsigned() ||
      it->get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
    throw bad_field("index", "must be an unsigned integer");
  return it->get<std::uint32_t>();
}

preview::OpponentBehaviour behaviour(const json& command) {
  auto it = command.find("behaviour");
  if (it == command.end() || it->is_null()) return preview::OpponentBehaviour::mark_nearest;
  if (it->is_string())
    if (auto b = preview::kBehaviourNames.parse(it->get<std::string>())) return *b;
  throw bad_field("behaviour", "must be one of " + preview::kBehaviourNames.list());
}

void only_fields(const json& command, std::initializer_list<const char*> fields) {
  for (const auto& [key, value] : command.items()) {
    bool known = key == "type";
    for (const char* f : fields) known = known || key == f;
    if (!known) throw bad_field(key, "is not a field of this command");
  }
}

preview::ScenarioCommand decode_scenario_command(const json& command) {
  if (!command.is_object()) throw ApiError(400, "field \"command\" must be an object");
  auto type = command.find("type");
  if (type == command.end() || !type->is_string())
    throw ApiError(400, "command.type must be a string naming the command", {{"path", "/command/type"}});
  const std::string name = type->get<std::string>();
  if (name == "moveBall") {
    only_fields(command, {"x", "y"});
    return preview::MoveScenarioBall{coordinate(command, "x"), coordinate(command, "y")};
  }
  if (name == "moveOpponent") {
    only_fields(command, {"index", "x", "y"});
    return preview::MoveScenarioOpponent{opponent_index(command), coordinate(command, "x"), coordinate(command, "y")};
  }
  if (name == "addOpponent") {
    only_fields(command, {"x", "y", "behaviour"});
    return preview::AddScenarioOpponent{coordinate(command, "x"), coordinate(command, "y"), behaviour(command)};
  }
  if (name == "removeOpponent") {
    only_fields(command, {"index"});
    return preview::RemoveScenarioOpponent{opponent_index(command)};
  }
  throw ApiError(400, "command.type \"" + name + "\" is not a scenario command (moveBall, moveOpponent, addOpponent, removeOpponent)",
                 {{"path", "/command/type"}});
}

}  // namespace

json scenario_edit_route(const json& request) {
  auto command_it = request.find("command");
  if (command_it == request.end()) throw ApiError(400, "missing field \"command\"");
  const preview::ScenarioCommand command = decode_scenario_command(*command_it);
  // Without a scenario text the edit starts from the one that only names the field:
  // the preview fills in the rest from the setplay (default_scenario).
  std::string text;
  if (auto it = request.find("scenario"); it != request.end() && !it->is_null()) {
    if (!it->is_string()) throw ApiError(400, "field \"scenario\" must be the scenario's JSON text");
    text = it->get<std::string>();
  } else {
    text = preview::empty_scenario_text(checked_profile(request));
  }
  const Result<preview::ScenarioEdit> result = preview::apply_scenario_edit(text, command);
  if (!result)
    throw ApiError(422, result.error().message, {{"command", std::string(preview::scenario_command_name(command))}});
  return {{"changed", !result->patch.empty()},
          {"base", text},
          {"patch", patch_json(result->patch)},
          {"undo", patch_json(result->undo)},
          {"text", edit::apply_patch(text, result->patch)},
          {"scenario", json::parse(preview::scenario_to_json(result->scenario))}};
}

}  // namespace setplay::server
