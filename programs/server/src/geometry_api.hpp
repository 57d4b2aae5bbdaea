// The geometry the browser's field view draws, resolved by core (setplay/core/resolve.hpp) and
// sent with the parse and edit replies, so that the browser resolves nothing itself.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "setplay/core/setplay.hpp"

namespace setplay::server {

// The request's optional "ball": {"x": X, "y": Y} in metres (the editor's scenario ball);
// absent or null: unknown. Anything else is ApiError 400.
std::optional<Vec2> checked_ball(const nlohmann::json& request);

// {"setplays": [{"steps": [{"participants": [...], "regions": {PATH: SHAPE}}]}]}
// (docs/api.md, "The field's geometry").
nlohmann::json geometry_json(const Document& document, const std::string& profile, std::optional<Vec2> ball);

}  // namespace setplay::server
