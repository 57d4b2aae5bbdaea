// Reads the preview engine's JSON Lines trace through the engine's own decoder
// (setplay/preview/preview.hpp): frames give the paths, the summary the outcome.
#include <variant>

#include "setplay/preview/preview.hpp"
#include "setplay/render/svg.hpp"

namespace setplay::render {

Result<Trace> parse_trace(std::string_view jsonl) {
  Trace trace;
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
    const auto record = preview::decode_trace_record(text);
    if (!record) return Failure{"line " + std::to_string(line_number) + ": " + record.error().message, {}};
    if (const auto* frame = std::get_if<preview::TraceFrame>(&*record)) {
      TraceFrame drawn;
      drawn.cycle = frame->cycle;
      drawn.ball = frame->ball;
      drawn.step = frame->step;
      for (const preview::TracePlayer& player : frame->players)
        drawn.players.push_back({player.team, player.number, player.role, player.position});
      trace.frames.push_back(std::move(drawn));
    } else if (const auto* summary = std::get_if<preview::PreviewSummary>(&*record)) {
      trace.outcome = std::string(preview::outcome_name(summary->outcome));
    }
  }
  return trace;
}

}  // namespace setplay::render
