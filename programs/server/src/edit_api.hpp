// The edit engine's routes as plain functions, JSON in and JSON out (docs/api.md):
// POST /api/edit applies one command, POST /api/template writes a new file's text.
#pragma once

#include <nlohmann/json.hpp>

#include "setplay/core/edit.hpp"

namespace setplay::server {

// The command object of a request, strictly: an unknown type or field is ApiError 400.
edit::Command decode_command(const nlohmann::json& command);

nlohmann::json edit_route(const nlohmann::json& request);
nlohmann::json template_route(const nlohmann::json& request);

}  // namespace setplay::server
