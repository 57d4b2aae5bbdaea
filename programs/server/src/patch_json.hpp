// A text patch as every edit route answers it (docs/api.md): {"from", "to", "text"}; the
// setplay, scenario and strategy edits all reply with one patch and its undo.
#pragma once

#include <nlohmann/json.hpp>

#include "setplay/support/text_patch.hpp"

namespace setplay::server {

inline nlohmann::json patch_json(const text_patch::Patch& patch) {
  return {{"from", patch.begin}, {"to", patch.end}, {"text", patch.replacement}};
}

}  // namespace setplay::server
