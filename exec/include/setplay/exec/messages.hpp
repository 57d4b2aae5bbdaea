// The team messages of thesis section 4.3/4.5, as text: `S<id> <players...>` starts a
// setplay with its participants, `<step> <next>` announces a transition, `<step> -1`
// the end of the setplay from that step.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::exec {

struct TeamMessage {
  enum class Kind : std::uint8_t { start, transition, end } kind = Kind::start;
  std::uint32_t setplay_id = 0;          // start
  std::vector<std::uint32_t> players;    // start: numbers in the setplay's role order
  std::uint32_t step = 0;                // transition, end: the step it leaves
  std::uint32_t next = 0;                // transition: the step awaited next
  bool operator==(const TeamMessage&) const = default;
};

std::string encode_message(const TeamMessage& message);  // "S0 10 7 11", "1 2", "2 -1"
// nullopt for anything that is not one of the three forms (a robot ignores it).
std::optional<TeamMessage> decode_message(std::string_view text);

}  // namespace setplay::exec
