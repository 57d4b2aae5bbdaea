// POST /api/scenario/edit: the scenario side of the edit engine over JSON (docs/api.md).
// The browser's dragged ball and opponents are commands on the scenario's JSON text.
#pragma once

#include <nlohmann/json.hpp>

namespace setplay::server {

nlohmann::json scenario_edit_route(const nlohmann::json& request);

}  // namespace setplay::server
