// The team messages as libsetplay writes and reads them (docs/engine.md, "The messages"):
// `S<id> <players...>` starts a setplay with its participants (`S-<id>`: its inverted
// copy), `<step> <next>` announces a transition, `<step> -1` says "in step s, no next
// step chosen yet", and `-1 1` / `-1 -1` end the setplay (finished / aborted).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::exec {

struct TeamMessage {
  enum class Kind : std::uint8_t { start, transition, waiting, end } kind = Kind::start;
  std::uint32_t setplay_id = 0;          // start
  bool inverted = false;                 // start: the mirrored copy (`S-<id>`)
  std::vector<std::uint32_t> players;    // start: numbers in the setplay's role order
  std::uint32_t step = 0;                // transition, waiting: the step the lead is in
  std::uint32_t next = 0;                // transition: the step awaited next
  bool finished = false;                 // end: `-1 1` (finished), else `-1 -1` (aborted)
  bool operator==(const TeamMessage&) const = default;
};

std::string encode_message(const TeamMessage& message);  // "S0 10 7 11", "1 2", "2 -1", "-1 1"
// nullopt for anything that is not one of the four forms (a robot ignores it). The
// thesis's old end form `<s> -1` reads as `waiting`, as the library reads it.
std::optional<TeamMessage> decode_message(std::string_view text);

}  // namespace setplay::exec
