// The profiles' default strategies (docs/formations.md), compiled in from setplays/.
#pragma once

#include <string_view>

namespace setplay::preview {

// The strategy file's text for a profile; empty for a profile without one.
std::string_view default_strategy_text(std::string_view profile);

}  // namespace setplay::preview
