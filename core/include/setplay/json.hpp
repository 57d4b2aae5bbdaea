// The JSON form of the model (docs/json.md, docs/setplay.schema.json).
// Kept apart from the model: only code that speaks JSON includes nlohmann.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <cstddef>
#include <string>
#include <string_view>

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

// Nesting bounds (docs/json.md). The decoder recurses once per JSON object and refuses
// more than kMaxJsonObjectDepth objects nested in each other, the same bound as the text
// parser's ParseLimits::max_depth; a valid document never needs more than twice as many
// brackets, so parse_json_text refuses text nested deeper than kMaxJsonTextDepth.
inline constexpr std::size_t kMaxJsonObjectDepth = 256;
inline constexpr std::size_t kMaxJsonTextDepth = 2 * kMaxJsonObjectDepth + 2;

// Parses JSON text into `json` without ever building a tree deeper than `max_depth`
// brackets and without throwing: too deep, a number that does not fit a double (`1e999`)
// or bad syntax fill `error` (the path of the value, when there is one) and return false.
bool parse_json_text(std::string_view text, nlohmann::json& json, JsonDecodeError& error,
                     std::size_t max_depth = kMaxJsonTextDepth);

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
