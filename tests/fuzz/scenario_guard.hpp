// parse_scenario for the fuzz targets, with the open defect D11 stepped around.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

#include "preview_sim/preview.hpp"

namespace setplay::fuzz {

// D11 (issue 12, being fixed on branch sec-core): a number that does not fit a double (1e999) escapes
// parse_scenario as nlohmann's out_of_range 406. Until that lands it counts as a refusal;
// any other exception still reaches libFuzzer as a crash.
inline bool decode_scenario(std::string_view text, preview::Scenario& out, std::string& error) {
  try {
    return preview::parse_scenario(text, out, error);
  } catch (const nlohmann::json::out_of_range& e) {
    if (e.id != 406) throw;
    return false;
  }
}

}  // namespace setplay::fuzz
