#include "on_air.hpp"

#include <charconv>
#include <cstdint>
#include <vector>

#include "setplay/exec/messages.hpp"

namespace setplay::helios {
namespace {

std::optional<char> number_char(std::uint32_t n) {
  if (n >= 1 && n <= 9) return static_cast<char>('0' + n);
  if (n == 10) return 'a';
  if (n == 11) return 'b';
  return std::nullopt;
}

std::optional<std::uint32_t> char_number(char c) {
  if (c >= '1' && c <= '9') return static_cast<std::uint32_t>(c - '0');
  if (c == 'a') return 10;
  if (c == 'b') return 11;
  return std::nullopt;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<std::string> to_air(std::string_view text) {
  std::string air;
  if (!text.empty() && text.front() == 'S') {
    // "S<id> <n1> <n2> ...": the id right-aligned in 3 characters, a character a player.
    const std::string_view rest = text.substr(1);
    const auto space = rest.find(' ');
    const std::string_view id = rest.substr(0, space);
    if (id.empty() || id.size() > 3) return std::nullopt;
    air = "S" + std::string(3 - id.size(), ' ') + std::string(id);
    std::string_view players = space == std::string_view::npos ? std::string_view{} : rest.substr(space + 1);
    while (!players.empty()) {
      const auto next = players.find(' ');
      const std::string_view word = players.substr(0, next);
      std::uint32_t n = 0;
      const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
      if (ec != std::errc{} || end != word.data() + word.size()) return std::nullopt;
      const auto c = number_char(n);
      if (!c) return std::nullopt;
      air += *c;
      players = next == std::string_view::npos ? std::string_view{} : players.substr(next + 1);
    }
  } else {
    air = std::string(text);
  }
  if (air.size() > kAirLength) return std::nullopt;
  air.resize(kAirLength, ' ');
  return air;
}

std::optional<std::string> from_air(std::string_view air) {
  if (air.size() != kAirLength) return std::nullopt;
  std::string text;
  if (air.front() == 'S') {
    const std::string_view id = trim(air.substr(1, 3));
    if (id.empty()) return std::nullopt;
    // The start's own shape is checked here, not by the executor's decoder: an inverted
    // setplay's negative id (the FC Portugal agent's `S -6b7`) is the executor's to judge.
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(id.data(), id.data() + id.size(), value);
    if (ec != std::errc{} || end != id.data() + id.size()) return std::nullopt;
    text = "S" + std::string(id);
    for (const char c : trim(air.substr(4))) {
      const auto n = char_number(c);
      if (!n) return std::nullopt;
      text += ' ' + std::to_string(*n);
    }
    return text;
  }
  text = std::string(trim(air));
  if (!exec::decode_message(text)) return std::nullopt;
  return text;
}

}  // namespace setplay::helios
