// The trace writer: stamps events with the cycle, gives every record to the sink with its
// encoded line, and remembers that the sink said stop (docs/preview.md, "The trace").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/preview/preview.hpp"

namespace setplay::preview {

class WorldState;

class TraceWriter {
 public:
  // `lines` false: records reach the sink with an empty line (PreviewOptions::lines).
  TraceWriter(TraceRecordSink sink, const std::uint32_t& cycle, bool lines = true)
      : sink_(std::move(sink)), cycle_(cycle), lines_(lines) {}

  // A new event of this cycle; its name is kept for trace_events().
  TraceEvent event(TraceEventKind kind);
  void emit(const TraceRecord& record);
  // A team message sent: kept for the summary, and an event.
  void message(std::string text, std::uint32_t sender);
  // An extension condition: one event per name and run.
  void unsupported_condition(const std::string& name);
  // The world of this cycle as a frame record, with the truth of what the lead's executor
  // evaluated; the frame's vectors keep their capacity.
  void frame(const WorldState& world, std::optional<std::uint32_t> team_step, std::uint32_t team_lead,
             const exec::Executor* lead);

  bool stopped() const { return stopped_; }
  const std::vector<std::string>& messages() const { return messages_; }

  static TraceBelief belief_of(const exec::Executor& executor);

 private:
  TraceRecordSink sink_;
  const std::uint32_t& cycle_;
  bool lines_ = true;
  bool stopped_ = false;
  TraceFrame frame_;
  std::vector<std::string> messages_;
  std::vector<std::string> unsupported_conditions_;
};

}  // namespace setplay::preview
