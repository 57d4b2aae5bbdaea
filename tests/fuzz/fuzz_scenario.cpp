// The preview's scenario decoder (preview_sim/include/preview_sim/preview.hpp): any text.
// What decodes must be written back by scenario_to_json as text that decodes to the same
// scenario (compared through a second write, since Scenario has no equality).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "preview_sim/preview.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  setplay::preview::Scenario scenario;
  std::string error;
  if (!setplay::preview::parse_scenario(text, scenario, error)) return 0;

  const std::string written = setplay::preview::scenario_to_json(scenario);
  setplay::preview::Scenario again;
  setplay::fuzz::check(setplay::preview::parse_scenario(written, again, error),
                       "scenario_to_json output does not decode", written + "\n" + error);
  setplay::fuzz::check(setplay::preview::scenario_to_json(again) == written, "scenario round trip changed it",
                       written);
  return 0;
}
