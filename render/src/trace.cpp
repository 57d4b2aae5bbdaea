// Reads the preview engine's JSON Lines trace: one JSON object a line; frames carry
// `cycle`, `ball` and `players`, the summary carries `outcome`. Other lines are skipped.
#include <nlohmann/json.hpp>

#include "render/svg.hpp"

namespace setplay::render {
namespace {

bool read_vec(const nlohmann::json& object, Vec2& out) {
  if (!object.is_object()) return false;
  const auto x = object.find("x");
  const auto y = object.find("y");
  if (x == object.end() || y == object.end() || !x->is_number() || !y->is_number()) return false;
  out = {x->get<double>(), y->get<double>()};
  return true;
}

std::string line_error(std::size_t line, std::string_view message) {
  return "line " + std::to_string(line) + ": " + std::string(message);
}

bool read_frame(const nlohmann::json& line, std::size_t line_number, TraceFrame& frame,
                std::string& error) {
  const auto& cycle = line["cycle"];
  if (!cycle.is_number_unsigned() && !cycle.is_number_integer()) {
    error = line_error(line_number, "`cycle` is not an integer");
    return false;
  }
  frame.cycle = cycle.get<std::uint32_t>();
  if (!read_vec(line["ball"], frame.ball)) {
    error = line_error(line_number, "frame without `ball` {x, y}");
    return false;
  }
  const auto players = line.find("players");
  if (players == line.end() || !players->is_array()) {
    error = line_error(line_number, "frame without a `players` list");
    return false;
  }
  for (const auto& entry : *players) {
    TracePlayer player;
    if (!read_vec(entry, player.position)) {
      error = line_error(line_number, "player without x, y");
      return false;
    }
    if (const auto team = entry.find("team"); team != entry.end() && team->is_string())
      player.team = team->get<std::string>() == "opp" ? Team::opp : Team::our;
    if (const auto number = entry.find("number");
        number != entry.end() && number->is_number_integer() && number->get<std::int64_t>() >= 0)
      player.number = number->get<std::uint32_t>();
    if (const auto role = entry.find("role"); role != entry.end() && role->is_string())
      player.role = role->get<std::string>();
    frame.players.push_back(std::move(player));
  }
  if (const auto step = line.find("step");
      step != line.end() && step->is_number_integer() && step->get<std::int64_t>() >= 0)
    frame.step = step->get<std::uint32_t>();
  return true;
}

}  // namespace

bool parse_trace(std::string_view jsonl, Trace& trace, std::string& error) {
  trace = {};
  std::size_t line_number = 0;
  std::size_t begin = 0;
  while (begin < jsonl.size()) {
    std::size_t end = jsonl.find('\n', begin);
    if (end == std::string_view::npos) end = jsonl.size();
    std::string_view text = jsonl.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.remove_suffix(1);
    if (text.empty()) continue;
    const auto line = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (line.is_discarded() || !line.is_object()) {
      error = line_error(line_number, "not a JSON object");
      return false;
    }
    if (line.contains("cycle") && line.contains("ball")) {
      TraceFrame frame;
      if (!read_frame(line, line_number, frame, error)) return false;
      trace.frames.push_back(std::move(frame));
    } else if (const auto outcome = line.find("outcome");
               outcome != line.end() && outcome->is_string()) {
      trace.outcome = outcome->get<std::string>();
    }
  }
  return true;
}

}  // namespace setplay::render
