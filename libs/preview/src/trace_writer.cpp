#include "trace_writer.hpp"

#include <algorithm>

#include "world_state.hpp"

namespace setplay::preview {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TraceEvent TraceWriter::event(TraceEventKind kind) {
  TraceEvent e;
  e.cycle = cycle_;
  e.event = kind;
  return e;
}

void TraceWriter::emit(const TraceRecord& record) {
  if (stopped_ || !sink_) return;
  if (!sink_(record, lines_ ? encode_trace_record(record) : std::string())) stopped_ = true;
}

void TraceWriter::message(std::string text, std::uint32_t sender) {
  messages_.push_back(text);
  TraceEvent e = event(TraceEventKind::message);
  e.text = std::move(text);
  e.sender = sender;
  emit(e);
}

void TraceWriter::unsupported_condition(const std::string& name) {
  if (std::find(unsupported_conditions_.begin(), unsupported_conditions_.end(), name) !=
      unsupported_conditions_.end())
    return;
  unsupported_conditions_.push_back(name);
  TraceEvent e = event(TraceEventKind::unsupported_condition);
  e.condition_name = name;
  emit(e);
}

TraceBelief TraceWriter::belief_of(const exec::Executor& executor) {
  TraceBelief belief;
  belief.step = executor.step();
  belief.awaited = executor.awaited();
  belief.lead = executor.lead();
  belief.role = executor.role();
  belief.phase = std::string(exec::phase_name(executor.phase()));
  return belief;
}

void TraceWriter::frame(const WorldState& world, std::optional<std::uint32_t> team_step, std::uint32_t team_lead,
                        const exec::Executor* lead) {
  TraceFrame& f = frame_;
  f.cycle = world.cycle;
  f.ball = world.ball_position;
  f.ball_velocity = world.ball_velocity;
  f.players.resize(world.agents.size());
  for (std::size_t i = 0; i < world.agents.size(); ++i) {
    const Agent& agent = world.agents[i];
    TracePlayer& p = f.players[i];
    p.team = agent.team;
    p.number = agent.number;
    if (agent.team == Team::our) p.role = agent.role;
    else p.role.clear();
    p.position = agent.position;
    p.heading_deg = agent.heading * 180.0 / kPi;
    if (agent.executor && agent.executor->phase() != exec::Phase::outside) p.belief = belief_of(*agent.executor);
    else p.belief.reset();
    p.team_role = agent.team_role;
    p.positioning = agent.positioning;
    p.behaviour = agent.formation_behaviour;
    p.target = agent.formation_target;
  }
  f.step = team_step;
  f.lead = team_lead;
  f.play_mode = std::string(play_mode_name(world.play_mode));
  // What the lead player's executor evaluated this cycle: why the team does what it does.
  f.conditions.clear();
  if (lead) condition_truths(lead->evaluated(), f.conditions);
  if (stopped_ || !sink_) return;
  TraceRecord record(std::move(frame_));
  if (!sink_(record, lines_ ? encode_trace_record(record) : std::string())) stopped_ = true;
  frame_ = std::move(std::get<TraceFrame>(record));
}

}  // namespace setplay::preview
