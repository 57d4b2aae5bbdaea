// The JSON form of the model (docs/json.md, docs/setplay.schema.json).
// Kept apart from the model: only code that speaks JSON includes nlohmann.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <cstddef>
#include <string>
#include <string_view>

#include "setplay/core/diagnostics.hpp"
#include "setplay/core/model.hpp"
#include "setplay/support/result.hpp"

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

// Strict decoding: an unknown field, a wrong type or a bad enum value is a Failure whose
// `where` is the JSON pointer of the field ("/setplays/0/steps/2/waitTime") and whose
// message says what is wrong with it.

// Nesting bounds (docs/json.md). The decoder recurses once per JSON object and refuses
// more than kMaxJsonObjectDepth objects nested in each other, the same bound as the text
// parser's ParseLimits::max_depth; a valid document never needs more than twice as many
// brackets, so parse_json_text refuses text nested deeper than kMaxJsonTextDepth.
inline constexpr std::size_t kMaxJsonObjectDepth = 256;
inline constexpr std::size_t kMaxJsonTextDepth = 2 * kMaxJsonObjectDepth + 2;

// Parses JSON text without ever building a tree deeper than `max_depth` brackets and
// without throwing: too deep, a number that does not fit a double (`1e999`) or bad
// syntax is a Failure (`where`: the path of the value, when there is one).
Result<nlohmann::json> parse_json_text(std::string_view text,
                                       std::size_t max_depth = kMaxJsonTextDepth);

// The node the JSON describes, or a Failure. Defined for Document, Setplay, Step,
// Transition, Directive, Participant, Action, Condition, Region, Point and PlayerRef.
template <class Node>
Result<Node> from_json(const nlohmann::json& json);
template <> Result<Document> from_json<Document>(const nlohmann::json& json);
template <> Result<Setplay> from_json<Setplay>(const nlohmann::json& json);
template <> Result<Step> from_json<Step>(const nlohmann::json& json);
template <> Result<Transition> from_json<Transition>(const nlohmann::json& json);
template <> Result<Directive> from_json<Directive>(const nlohmann::json& json);
template <> Result<Participant> from_json<Participant>(const nlohmann::json& json);
template <> Result<Action> from_json<Action>(const nlohmann::json& json);
template <> Result<Condition> from_json<Condition>(const nlohmann::json& json);
template <> Result<Region> from_json<Region>(const nlohmann::json& json);
template <> Result<Point> from_json<Point>(const nlohmann::json& json);
template <> Result<PlayerRef> from_json<PlayerRef>(const nlohmann::json& json);

}  // namespace setplay
