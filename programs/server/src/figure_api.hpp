// The playbook figure of `setplay render` as a route: JSON in, SVG text out.
#pragma once

#include <nlohmann/json.hpp>

namespace setplay::server {

// {text, setplay?: index, step?: id, profile?, zoom?, width?} -> {svg, setplay, steps}.
// Parse errors are a 422 with diagnostics, a missing setplay or step a 422 that names it.
nlohmann::json render_route(const nlohmann::json& request);

}  // namespace setplay::server
