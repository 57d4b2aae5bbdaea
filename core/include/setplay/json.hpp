// The JSON form of the model (docs/json.md, docs/setplay.schema.json).
// Kept apart from the model: only code that speaks JSON includes nlohmann.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "setplay/diagnostics.hpp"
#include "setplay/model.hpp"

namespace setplay {

nlohmann::json to_json(const Document& document);
nlohmann::json to_json(const Setplay& setplay);
nlohmann::json to_json(const Diagnostic& diagnostic, const SourceMap& source);
// Single nodes, for an editor that changes one node and asks for its text.
nlohmann::json to_json(const Step& step);
nlohmann::json to_json(const Transition& transition);
nlohmann::json to_json(const Directive& directive);
nlohmann::json to_json(const Participant& participant);
nlohmann::json to_json(const Action& action);
nlohmann::json to_json(const Condition& condition);
nlohmann::json to_json(const Region& region);
nlohmann::json to_json(const Point& point);
nlohmann::json to_json(const PlayerRef& player);

// Strict decoding: an unknown field, a wrong type or a bad enum value is an error whose
// message names the JSON path of the field ("/setplays/0/steps/2/waitTime: ...").
struct JsonDecodeError {
  std::string path;
  std::string message;
};

// Returns false and fills `error` when the JSON is not a valid document.
bool from_json(const nlohmann::json& json, Document& document, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Setplay& setplay, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Step& step, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Transition& transition, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Directive& directive, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Participant& participant, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Action& action, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Condition& condition, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Region& region, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, Point& point, JsonDecodeError& error);
bool from_json(const nlohmann::json& json, PlayerRef& player, JsonDecodeError& error);

}  // namespace setplay
