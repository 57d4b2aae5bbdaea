// The team messages' text forms (thesis section 4.5): "S0 10 7 11", "1 2", "2 -1".
#include "setplay/exec/messages.hpp"

#include <charconv>

namespace setplay::exec {
namespace {

// The space-separated tokens of a message; false if a token is not an integer.
bool integers(std::string_view text, std::vector<long long>& out) {
  std::size_t at = 0;
  while (at < text.size()) {
    while (at < text.size() && text[at] == ' ') ++at;
    if (at == text.size()) break;
    std::size_t end = at;
    while (end < text.size() && text[end] != ' ') ++end;
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(text.data() + at, text.data() + end, value);
    if (ec != std::errc() || ptr != text.data() + end) return false;
    out.push_back(value);
    at = end;
  }
  return true;
}

constexpr long long kMaxNumber = 0xffffffffll;

}  // namespace

std::string encode_message(const TeamMessage& message) {
  switch (message.kind) {
    case TeamMessage::Kind::start: {
      std::string text(1, 'S');
      text += std::to_string(message.setplay_id);
      for (std::uint32_t number : message.players) {
        text += ' ';
        text += std::to_string(number);
      }
      return text;
    }
    case TeamMessage::Kind::transition:
      return std::to_string(message.step) + " " + std::to_string(message.next);
    case TeamMessage::Kind::end: return std::to_string(message.step) + " -1";
  }
  return {};
}

std::optional<TeamMessage> decode_message(std::string_view text) {
  std::vector<long long> values;
  TeamMessage message;
  if (!text.empty() && text.front() == 'S') {
    if (!integers(text.substr(1), values) || values.empty() || text.size() < 2 || text[1] == ' ') return std::nullopt;
    for (long long v : values)
      if (v < 0 || v > kMaxNumber) return std::nullopt;
    message.kind = TeamMessage::Kind::start;
    message.setplay_id = static_cast<std::uint32_t>(values[0]);
    for (std::size_t i = 1; i < values.size(); ++i) message.players.push_back(static_cast<std::uint32_t>(values[i]));
    return message;
  }
  if (!integers(text, values) || values.size() != 2 || values[0] < 0 || values[0] > kMaxNumber ||
      values[1] < -1 || values[1] > kMaxNumber)
    return std::nullopt;
  message.step = static_cast<std::uint32_t>(values[0]);
  if (values[1] == -1) {
    message.kind = TeamMessage::Kind::end;
  } else {
    message.kind = TeamMessage::Kind::transition;
    message.next = static_cast<std::uint32_t>(values[1]);
  }
  return message;
}

}  // namespace setplay::exec
