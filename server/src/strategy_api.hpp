// The formation editor's routes (docs/api.md, "Strategy files"): POST /api/strategy/edit,
// the strategy side of the edit engine over JSON, and POST /api/strategy/targets, the
// positionings' targets and the coach's assignment for a ball position, from team/.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

namespace setplay::server {

nlohmann::json strategy_edit_route(const nlohmann::json& request);
nlohmann::json strategy_targets_route(const nlohmann::json& request);
// What GET /api/library says of a strategy file: {"profile": {"name", "source": "strategy"},
// "formations": [names]}, or {"error": message} when it does not decode.
nlohmann::json strategy_listing_facts(std::string_view text);

}  // namespace setplay::server
