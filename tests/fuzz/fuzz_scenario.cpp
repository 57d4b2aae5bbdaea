// The preview's scenario decoder (libs/preview/include/setplay/preview/preview.hpp): any text.
// What decodes must be written back by scenario_to_json as text that decodes to the same
// scenario (compared through a second write, since Scenario has no equality).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "setplay/preview/preview.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const setplay::Result<setplay::preview::Scenario> scenario = setplay::preview::parse_scenario(text);
  if (!scenario) return 0;

  const std::string written = setplay::preview::scenario_to_json(*scenario);
  const setplay::Result<setplay::preview::Scenario> again = setplay::preview::parse_scenario(written);
  setplay::fuzz::check(again.ok(), "scenario_to_json output does not decode",
                       written + "\n" + (again ? "" : again.error().message));
  setplay::fuzz::check(again && setplay::preview::scenario_to_json(*again) == written, "scenario round trip changed it",
                       written);
  return 0;
}
