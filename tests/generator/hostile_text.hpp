// The hostile text of issue 23, shared by the tests of core, the CLI and the server (and
// written the same way by tools/bench/hostile_steps.sh): one setplay whose `steps` steps each
// go to a step that does not exist. Its steps name the player `role`, declared only
// when it is `a`. Each E214 once listed every step id: output and memory grew with the
// square of the steps.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace setplay::hostile {

inline std::string missing_next_steps(std::size_t steps, std::string_view role = "a") {
  std::string text = "(setplay :name hostile :id 1 :players (list (playerRole :roleName a)) :steps (seq";
  for (std::size_t i = 0; i < steps; ++i)
    text += "\n (step :id " + std::to_string(i) + " :waitTime 0 :abortTime 10 :participants (list (at " +
            std::string(role) + " (pt :x 0 :y 0))) :leadPlayer " + std::string(role) +
            " :transitions (list (nextStep :id " + std::to_string(steps + i) + ")))";
  return text + "))\n";
}

}  // namespace setplay::hostile
