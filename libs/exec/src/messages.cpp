// The team messages' text forms, libsetplay's: "S0 10 7 11", "S-6 2 3", "1 2", "2 -1",
// "-1 1", "-1 -1".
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
      if (message.inverted) text += '-';
      text += std::to_string(message.setplay_id);
      for (std::uint32_t number : message.players) {
        text += ' ';
        text += std::to_string(number);
      }
      return text;
    }
    case TeamMessage::Kind::transition:
      return std::to_string(message.step) + " " + std::to_string(message.next);
    case TeamMessage::Kind::waiting: return std::to_string(message.step) + " -1";
    case TeamMessage::Kind::end: return message.finished ? "-1 1" : "-1 -1";
  }
  return {};
}

std::optional<TeamMessage> decode_message(std::string_view text) {
  std::vector<long long> values;
  TeamMessage message;
  if (!text.empty() && text.front() == 'S') {
    std::string_view rest = text.substr(1);
    // The inverted copy's id is negative in the library: `S-6 ...` (never `S- 6`).
    if (!rest.empty() && rest.front() == '-') {
      message.inverted = true;
      rest.remove_prefix(1);
    }
    if (rest.empty() || rest.front() == ' ' || rest.front() == '-' || !integers(rest, values) || values.empty())
      return std::nullopt;
    for (long long v : values)
      if (v < 0 || v > kMaxNumber) return std::nullopt;
    message.kind = TeamMessage::Kind::start;
    message.setplay_id = static_cast<std::uint32_t>(values[0]);
    for (std::size_t i = 1; i < values.size(); ++i) message.players.push_back(static_cast<std::uint32_t>(values[i]));
    return message;
  }
  if (!integers(text, values) || values.size() != 2) return std::nullopt;
  if (values[0] == -1) {  // the end: -1 1 finished, -1 -1 aborted
    if (values[1] != 1 && values[1] != -1) return std::nullopt;
    message.kind = TeamMessage::Kind::end;
    message.finished = values[1] == 1;
    return message;
  }
  if (values[0] < 0 || values[0] > kMaxNumber || values[1] < -1 || values[1] > kMaxNumber) return std::nullopt;
  message.step = static_cast<std::uint32_t>(values[0]);
  if (values[1] == -1) {
    message.kind = TeamMessage::Kind::waiting;
  } else {
    message.kind = TeamMessage::Kind::transition;
    message.next = static_cast<std::uint32_t>(values[1]);
  }
  return message;
}

}  // namespace setplay::exec
