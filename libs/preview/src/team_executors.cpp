#include "team_executors.hpp"

#include <algorithm>

#include "trace_writer.hpp"
#include "world_state.hpp"

namespace setplay::preview {

void RunProgress::end(Outcome outcome, std::string reason, TraceWriter& trace, exec::EndCause cause,
                      std::optional<Vec2> ball) {
  if (ended) return;
  ended = true;
  summary.outcome = outcome;
  summary.reason = std::move(reason);
  if (outcome == Outcome::aborted) {
    TraceEvent e = trace.event(TraceEventKind::abort);
    e.reason = summary.reason;
    if (cause != exec::EndCause::none) e.kind = std::string(exec::end_cause_name(cause));
    if (ball) e.x = ball->x, e.y = ball->y;
    trace.emit(e);
  }
}

TeamExecutors::TeamExecutors(const Setplay& setplay, WorldState& world, TraceWriter& trace, RunProgress& progress)
    : setplay_(setplay), world_(world), trace_(trace), progress_(progress) {}

void TeamExecutors::join(const Comms& comms, std::uint64_t seed, exec::ExecutorOptions options) {
  options_ = options;
  channel_ = std::make_unique<SimulatedChannel>(comms, seed);
  for (Agent& agent : world_.agents) {
    if (agent.team != Team::our) continue;
    executors_.push_back(
        std::make_unique<exec::Executor>(setplay_, agent.number, channel_->join(agent.number), options_));
    agent.executor = executors_.back().get();
  }
}

const exec::Executor* TeamExecutors::executor_of(std::uint32_t number) const {
  for (const auto& executor : executors_)
    if (executor->number() == number) return executor.get();
  return nullptr;
}

void TeamExecutors::start(const std::vector<exec::Start>& starts) {
  if (starts.empty()) return;
  team_lead_ = starts.front().starter;
  for (const exec::Start& one : starts) {
    exec::Executor* starter = nullptr;
    if (Agent* agent = world_.find_agent(Team::our, one.starter)) starter = agent->executor;
    if (!starter) {  // a coach: no robot
      executors_.push_back(
          std::make_unique<exec::Executor>(setplay_, one.starter, channel_->join(one.starter), options_));
      starter = executors_.back().get();
    }
    starter->start(one.roles, world_.view());
    take_events(*starter);
  }
  progress_.started = true;
  report_losses(channel_->dispatch(world_.cycle));
  listen_all();
  sync_agents();
}

void TeamExecutors::run_cycle() {
  // Messages due now are heard first; each robot then applies its rules to the world of
  // this cycle; what they sent goes out at the end of the cycle and, without delay, is
  // heard at once (so that a directive is carried out from the cycle it was given in).
  channel_->deliver(world_.cycle);
  for (auto& executor : executors_) {
    executor->update(world_.view());
    take_events(*executor);
    if (trace_.stopped()) return;
  }
  report_losses(channel_->dispatch(world_.cycle));
  listen_all();
  sync_agents();
  // Every robot has left the setplay, none of them as its lead: it is over.
  if (!progress_.ended && !progress_.finishing && progress_.started &&
      std::none_of(executors_.begin(), executors_.end(), [](const auto& e) { return e->active(); })) {
    std::string reason = "no player of ours follows the setplay any more";
    exec::EndCause cause = exec::EndCause::none;
    for (const auto& executor : executors_)
      if (!executor->end_reason().empty()) {
        reason = executor->end_reason();
        cause = executor->end_cause();
      }
    progress_.end(Outcome::aborted, reason, trace_, cause, world_.ball_position);
  }
}

void TeamExecutors::listen_all() {
  for (auto& executor : executors_) {
    executor->listen(world_.view());
    take_events(*executor);
  }
}

void TeamExecutors::take_events(exec::Executor& executor) {
  using Kind = exec::ExecEvent::Kind;
  bool belief_changed = false;
  for (exec::ExecEvent& e : executor.take_events()) {
    switch (e.kind) {
      case Kind::sent: trace_.message(e.text, e.sender); break;
      case Kind::resent: {
        TraceEvent t = trace_.event(TraceEventKind::message_resent);
        t.text = e.text;
        t.sender = e.sender;
        trace_.emit(t);
        break;
      }
      case Kind::heard:
      case Kind::ignored: {
        // Copies of what a robot already knows (the re-sends) are not worth a line each.
        if (e.kind == Kind::ignored && (e.reason == "already started" || e.reason == "already known" ||
                                        e.reason == "about a step this robot has left" ||
                                        e.reason == "the setplay is over for this robot"))
          break;
        TraceEvent t = trace_.event(TraceEventKind::message_heard);
        t.text = e.text;
        t.sender = e.sender;
        t.player = executor.number();
        if (e.kind == Kind::ignored) t.ignored = e.reason;
        trace_.emit(t);
        belief_changed = belief_changed || e.kind == Kind::heard;
        break;
      }
      case Kind::step_entered:
        belief_changed = true;
        // The team's step: the furthest a robot has got (the others catch up by messages).
        if (executor.steps_entered() > team_progress_) {
          team_progress_ = executor.steps_entered();
          team_step_ = e.step;
          team_lead_ = e.lead;
          progress_.summary.steps_visited.push_back(e.step);
          TraceEvent t = trace_.event(TraceEventKind::step_entered);
          t.step = e.step;
          t.lead = e.lead;
          trace_.emit(t);
        }
        break;
      case Kind::transition_fired: {
        TraceEvent t = trace_.event(TraceEventKind::transition_fired);
        t.step = e.step;
        switch (e.transition) {
          case TransitionKind::next_step:
            t.kind = "nextStep";
            t.next_step = e.next;
            break;
          case TransitionKind::finish: t.kind = "finish"; break;
          case TransitionKind::abort: t.kind = "abort"; break;
        }
        t.condition = std::move(e.report);
        trace_.emit(t);
        break;
      }
      case Kind::finished:
        belief_changed = true;
        if (e.leads && !progress_.finishing && !progress_.ended) {
          // The finish's directives (the shot) still play out.
          progress_.finishing = true;
          progress_.finish_cycle = world_.cycle;
          progress_.ball_event_since_finish = false;
          progress_.summary.outcome = Outcome::finished;
          progress_.summary.reason = e.reason;
        }
        break;
      case Kind::aborted:
        belief_changed = true;
        if (e.cause == exec::EndCause::agent_crash) {
          // The robot's agent died: it stops where it is, and the trial ends.
          if (Agent* agent = world_.find_agent(Team::our, executor.number())) agent->crashed = true;
          if (!progress_.finishing) progress_.end(Outcome::aborted, e.reason, trace_, e.cause, world_.ball_position);
        } else if (e.leads && !progress_.finishing)
          progress_.end(Outcome::aborted, e.reason, trace_, e.cause, world_.ball_position);
        break;
      case Kind::unsupported_condition: trace_.unsupported_condition(e.text); break;
    }
    if (trace_.stopped()) return;
  }
  if (belief_changed && executor.number() != 0) {
    TraceEvent t = trace_.event(TraceEventKind::belief);
    t.player = executor.number();
    t.belief = TraceWriter::belief_of(executor);
    trace_.emit(t);
  }
}

void TeamExecutors::report_losses(const std::vector<SimulatedChannel::Loss>& losses) {
  for (const SimulatedChannel::Loss& loss : losses) {
    TraceEvent t = trace_.event(TraceEventKind::message_lost);
    t.text = loss.text;
    t.sender = loss.sender;
    t.player = loss.listener;  // none: nobody heard it (the channel was full)
    t.reason = loss.reason;
    trace_.emit(t);
  }
}

void TeamExecutors::sync_agents() {
  // Each robot of ours does what its own executor tells it.
  for (Agent& agent : world_.agents) {
    if (!agent.executor) continue;
    const exec::Executor& executor = *agent.executor;
    agent.role = executor.role();
    const exec::Directives& directives = executor.directives();
    if (directives.actions_serial != agent.actions_serial) {
      agent.actions_serial = directives.actions_serial;
      give_actions(agent, directives.actions);
    }
    if (directives.forbidden_serial != agent.forbidden_serial) {
      agent.forbidden_serial = directives.forbidden_serial;
      agent.forbidden = directives.forbidden;
    }
  }
}

}  // namespace setplay::preview
