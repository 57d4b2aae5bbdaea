// The formation editor's routes (docs/api.md, "Strategy files"): POST /api/strategy/edit,
// the strategy side of the edit engine over JSON, and POST /api/strategy/targets, the
// positionings' targets and the coach's assignment for a ball position, from libs/team/.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "setplay/preview/preview.hpp"

namespace setplay::server {

class LibraryStore;

nlohmann::json strategy_edit_route(const nlohmann::json& request);
nlohmann::json strategy_targets_route(const nlohmann::json& request);
// What GET /api/library says of a strategy file: {"profile": {"name", "source": "strategy"},
// "formations": [names]}, or {"error": message} when it does not decode.
nlohmann::json strategy_listing_facts(std::string_view text);
// A scenario's "strategy" in a preview or eval request: a file of the library
// (NAME.strategy.json, no folders: a request never reads outside the library), decoded
// and checked against the scenario's profile into scenario.strategy. Nothing to do
// without one; throws ApiError (400 bad name, 404 missing, 422 bad file or profile).
void attach_library_strategy(preview::Scenario& scenario, const LibraryStore& library);

}  // namespace setplay::server
