#include "setplay/tui/preview_player.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace setplay::tui {
namespace {

using preview::TraceEvent;
using preview::TraceEventKind;

std::string number(std::optional<std::uint32_t> value) { return std::to_string(value.value_or(0)); }

// The log's line for an event; an event without its own words lists its fields as the
// trace writes them.
std::string describe_event(const TraceEvent& e) {
  using K = TraceEventKind;
  std::string out;
  switch (e.event) {
    case K::message: return "message <" + e.text.value_or("") + "> from " + number(e.sender);
    case K::step_entered: return "entered step " + number(e.step) + ", lead " + number(e.lead);
    case K::transition_fired:
      out = "step " + number(e.step) + " fired " + e.kind.value_or("");
      if (e.next_step) out += " " + std::to_string(*e.next_step);
      if (e.condition) out += " (" + e.condition->name + ")";
      return out;
    case K::pass:
    case K::shot:
    case K::clear:
    case K::kick:
      out = std::string(preview::trace_event_name(e.event)) + " by " + number(e.player);
      if (e.to) out += " to " + std::to_string(*e.to);
      else if (e.target) out += " to " + *e.target;
      return out;
    case K::shot_ended: return "shot ended: " + e.kind.value_or("");
    case K::abort: return "abort: " + e.reason.value_or("");
    case K::goal:
      return "goal " + e.team.value_or("") + " " + std::to_string(e.our_goals.value_or(0)) + ":" +
             std::to_string(e.opp_goals.value_or(0));
    case K::play_mode: return "play mode " + e.play_mode.value_or("");
    case K::role_changed:  // under a strategy (docs/formations.md)
      return e.team.value_or("") + " " + number(e.player) + " is " + e.kind.value_or("");
    default: break;
  }
  out = preview::trace_event_name(e.event);
  const auto line = nlohmann::json::parse(preview::encode_trace_record(e));
  for (auto it = line.begin(); it != line.end(); ++it)
    if (it.key() != "type" && it.key() != "cycle" && it.key() != "event") out += " " + it.key() + "=" + it.value().dump();
  return out;
}

}  // namespace

PreviewRun record_preview(const Setplay& setplay, const preview::Scenario& scenario,
                          const preview::PreviewOptions& options) {
  PreviewRun run;
  preview::PreviewOptions with_frames = options;
  with_frames.frames = true;
  // The engine's typed records, as eval reads them: no JSON between the engine and the log.
  const auto take = [&](const preview::TraceRecord& record, const std::string&) {
    if (const auto* header = std::get_if<preview::TraceHeader>(&record)) {
      run.cycle_seconds = header->cycle_seconds;
      run.header = header->setplay + " on " + header->profile + ", seed " + std::to_string(header->seed) + ", roles";
      auto roles = header->roles;  // by name, as the log has always listed them
      std::sort(roles.begin(), roles.end());
      for (const auto& [role, our_number] : roles) run.header += " " + role + "=" + std::to_string(our_number);
    } else if (const auto* f = std::get_if<preview::TraceFrame>(&record)) {
      PreviewFrame frame;
      frame.cycle = f->cycle;
      frame.ball = f->ball;
      for (const preview::TracePlayer& player : f->players)
        frame.players.push_back({player.team, player.number, player.role, player.position, player.team_role});
      frame.step = f->step;
      frame.lead = f->lead;
      frame.play_mode = f->play_mode;
      run.frames.push_back(std::move(frame));
    } else if (const auto* e = std::get_if<TraceEvent>(&record)) {
      // Each robot's belief, and the hearings and re-sends of the team channel, are per
      // robot and per cycle: the log keeps the team's events and the messages sent.
      if (!preview::is_robot_detail(e->event))
        run.events.push_back({e->cycle, describe_event(*e), e->event == TraceEventKind::message});
    }
    return true;
  };
  const preview::PreviewSummary summary = preview::run_preview_records(setplay, scenario, with_frames, take);
  if (summary.outcome == preview::Outcome::error) run.error = summary.reason;
  run.outcome = std::string(preview::outcome_name(summary.outcome)) + " (" + summary.reason + ") after " +
                std::to_string(summary.cycles) + " cycles";
  run.outcome_cycle = summary.cycles;
  return run;
}

}  // namespace setplay::tui
