// The step machine (thesis sections 4.2-4.5), the run loop and the trace.
#include "simulation.hpp"

#include <algorithm>
#include <cmath>


namespace setplay::preview {
namespace {
constexpr double kPi = 3.14159265358979323846;

}  // namespace

Simulation::Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
                       const PreviewOptions& options, TraceRecordSink sink)
    : setplay_(setplay),
      scenario_(scenario),
      profile_(profile),
      options_(options),
      sink_(std::move(sink)),
      random_(options.seed.value_or(scenario.seed)) {
  if (options_.time_limit) scenario_.time_limit = *options_.time_limit;
  if (options_.seed) scenario_.seed = *options_.seed;
  our_goals_ = scenario_.our_goals;
  opp_goals_ = scenario_.opp_goals;
  play_mode_ = scenario_.play_mode.empty() ? "play_on" : scenario_.play_mode;
}

Simulation::Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
                       const PreviewOptions& options, TraceSink sink)
    : Simulation(setplay, scenario, profile, options,
                 TraceRecordSink([line_sink = std::move(sink)](const TraceRecord&, const std::string& line) {
                   return !line_sink || line_sink(line);
                 })) {}

Agent* Simulation::find_agent(Team team, std::uint32_t number) {
  for (Agent& agent : agents_)
    if (agent.team == team && agent.number == number) return &agent;
  return nullptr;
}

Agent* Simulation::find_role(std::string_view role) {
  const auto number = exec::number_of(roles_, role);
  return number ? find_agent(Team::our, *number) : nullptr;
}

const Step* Simulation::find_step(std::uint32_t id) const {
  for (const Step& step : setplay_.steps)
    if (step.id == id) return &step;
  return nullptr;
}

bool Simulation::setup(std::string& error) {
  if (setplay_.steps.empty()) {
    error = "setplay `" + setplay_.name + "` has no steps";
    return false;
  }
  for (const Parameter& parameter : setplay_.parameters) {
    auto it = scenario_.parameters.find(parameter.name);
    if (it == scenario_.parameters.end()) {
      error = "parameter `" + parameter.name + "` has no value: give it in the scenario's \"parameters\"";
      return false;
    }
    const auto kind = it->second.kind;
    const bool numeric = parameter.type == ParamType::integer || parameter.type == ParamType::decimal;
    if (numeric != (kind == ParameterValue::Kind::number) ||
        (parameter.type == ParamType::point && kind != ParameterValue::Kind::point)) {
      error = "parameter `" + parameter.name + "` is " + std::string(param_type_name(parameter.type)) +
              " but the scenario gives it a " +
              (kind == ParameterValue::Kind::number ? "number" : kind == ParameterValue::Kind::point ? "point" : "region");
      return false;
    }
  }
  WorldConfig config = world_config_for(profile_);
  world_ = std::make_unique<World>(config);
  for (const ScenarioPlayer& p : scenario_.our_players) {
    if (find_agent(Team::our, p.number)) {
      error = "our player " + std::to_string(p.number) + " appears twice in the scenario";
      return false;
    }
    Agent agent;
    agent.team = Team::our;
    agent.number = p.number;
    agent.home = agent.position = {p.x, p.y};
    agent.body = world_->add_player(agent.home);
    agents_.push_back(std::move(agent));
  }
  for (const ScenarioOpponent& p : scenario_.opponents) {
    if (find_agent(Team::opp, p.number)) {
      error = "opponent " + std::to_string(p.number) + " appears twice in the scenario";
      return false;
    }
    Agent agent;
    agent.team = Team::opp;
    agent.number = p.number;
    agent.behaviour = p.behaviour;
    agent.reaction_cycles = p.reaction_cycles;
    agent.home = agent.position = {p.x, p.y};
    agent.heading = kPi;  // facing our goal
    agent.body = world_->add_player(agent.home);
    agents_.push_back(std::move(agent));
  }
  ball_position_ = scenario_.ball;
  world_->set_ball(ball_position_, {0, 0});

  refresh();

  // ---- participants: the initiator's choice (setplay::exec), which its S message tells.
  exec::SelectionOptions selection;
  selection.assignment = options_.assignment;
  selection.goalkeeper = scenario_.goalkeeper;
  auto roles = exec::select_participants(setplay_, view_, selection, error);
  if (!roles) return false;
  roles_ = std::move(*roles);
  for (const auto& [role, number] : roles_) find_agent(Team::our, number)->role = role;
  for (const PlayerRef& ref : setplay_.players)
    if (!ref.is_role() && ref.team == Team::our && ref.number != 0) {
      Agent* agent = find_agent(Team::our, ref.number);
      if (agent->role.empty()) agent->role = "player " + std::to_string(agent->number);
    }

  // ---- one executor per robot of ours, on the simulated channel
  const Comms comms = scenario_.comms.value_or(default_comms(profile_.name));
  channel_ = std::make_unique<SimulatedChannel>(comms, scenario_.seed);
  for (Agent& agent : agents_) {
    if (agent.team != Team::our) continue;
    executors_.push_back(
        std::make_unique<exec::Executor>(setplay_, agent.number, channel_->join(agent.number), executor_options()));
    agent.executor = executors_.back().get();
  }
  refresh();
  return true;
}

void Simulation::refresh() {
  states_.resize(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& agent = agents_[i];
    agent.position = world_->player_position(agent.body);
    agent.velocity = world_->player_velocity(agent.body);
    states_[i] = {agent.team, agent.number, agent.position, agent.velocity};
  }
  ball_position_ = world_->ball_position();
  ball_velocity_ = world_->ball_velocity();
  // The owner: the player nearest the ball, if the ball is within its kicking reach.
  owner_ = nullptr;
  double best = profile_.kickable_distance;
  for (Agent& agent : agents_) {
    if (agent.beaten_until > cycle_ || agent.kicked_until > cycle_) continue;
    if (agent.team == Team::our && opponents_restart()) continue;
    const double d = distance(agent.position, ball_position_);
    if (d <= best && (!owner_ || d < distance(owner_->position, ball_position_))) {
      owner_ = &agent;
      best = d;
    }
  }
  note_ball_loss();
}

// The moment an opponent first owns the ball while the setplay runs: how it was lost
// (setplay eval counts it as the trial's failure cause, docs/eval.md).
void Simulation::note_ball_loss() {
  const Agent* previous = previous_owner_;
  previous_owner_ = owner_;
  if (!owner_ || owner_->team != Team::opp || (previous && previous->team == Team::opp)) return;
  if (!started_ || ended_ || finishing_) return;
  TraceEvent e = event("ball_lost");
  e.player = owner_->number;
  if (owner_->behaviour == OpponentBehaviour::keeper) e.kind = "keeper";
  else if (previous && previous->team == Team::our) e.kind = "tackle";
  else e.kind = "interception";
  if (previous) e.from = previous->number;
  e.x = ball_position_.x;
  e.y = ball_position_.y;
  emit(e);
}

void Simulation::give_actions(Agent& agent, std::vector<Action> actions) {
  agent.actions.clear();
  agent.state = ActionState{};
  if (actions.empty()) return;
  if (actions.size() == 1) {
    agent.actions.push_back(std::move(actions.front()));
  } else {  // several actions in one `do`: performed in order, like a seq
    Action sequence;
    sequence.kind = ActionKind::seq;
    sequence.name = "seq";
    sequence.actions = std::move(actions);
    agent.actions.push_back(std::move(sequence));
  }
}

void Simulation::advance() {
  std::vector<Command> commands;
  commands.reserve(agents_.size());
  for (Agent& agent : agents_) commands.push_back(decide(agent));
  for (std::size_t i = 0; i < agents_.size(); ++i) apply(agents_[i], commands[i]);
  const Vec2 ball_before = world_->ball_position();
  world_->step();
  ++cycle_;
  catch_passing_ball(ball_before);
  refresh();
  check_ball_out();
}

void Simulation::catch_passing_ball(Vec2 before) {
  // A cycle of ball travel can be longer than a player's reach: a player who is trying
  // to get the ball (and any opponent) catches it if it passed within reach on the way,
  // the earliest along the path first.
  const Vec2 after = world_->ball_position();
  if (distance(before, after) < profile_.kickable_distance) return;
  const Agent* catcher = nullptr;
  double earliest = 2;
  Vec2 where;
  for (Agent& agent : agents_) {
    const bool wants = agent.team == Team::opp ||
                       (!agent.actions.empty() && !agent.state.done &&
                        (agent.actions.front().kind == ActionKind::intercept ||
                         agent.actions.front().kind == ActionKind::receiveBall ||
                         agent.actions.front().kind == ActionKind::tackle));
    if (!wants || (agent.team == Team::our && opponents_restart())) continue;
    const Vec2 p = world_->player_position(agent.body);
    const Vec2 q = closest_on_segment(p, before, after);
    const double t = distance(before, q) / distance(before, after);
    if (distance(p, q) <= profile_.kickable_distance && t < earliest && t > 0) {
      earliest = t;
      catcher = &agent;
      where = q;
    }
  }
  if (catcher) world_->set_ball(where, world_->ball_velocity());
}

void Simulation::check_ball_out() {
  const double hl = profile_.length / 2, hw = profile_.width / 2;
  const Vec2 b = ball_position_;
  // As in rcss: out only when wholly beyond the line, so a ball placed on the line (a
  // corner or kick-in spot) is in play and an exit is reported once.
  const double r = profile_.ball_radius;
  if (std::fabs(b.x) <= hl + r && std::fabs(b.y) <= hw + r) return;
  if (std::fabs(b.x) > hl && std::fabs(b.y) <= profile_.goal_width / 2) {
    const bool ours = b.x > 0;
    (ours ? our_goals_ : opp_goals_) += 1;
    play_mode_ = ours ? "ko_opp" : "ko_our";
    TraceEvent e = event("goal");
    e.team = ours ? "our" : "opp";
    e.our_goals = our_goals_;
    e.opp_goals = opp_goals_;
    emit(e);
    world_->set_ball({0, 0}, {0, 0});
  } else {
    std::string mode;
    if (std::fabs(b.y) > hw) {
      mode = last_touch_ == Team::our ? "ki_opp" : "ki_our";
    } else if (b.x > 0) {
      mode = last_touch_ == Team::our ? "gk_opp" : "ck_our";
    } else {
      mode = last_touch_ == Team::our ? "ck_opp" : "gk_our";
    }
    play_mode_ = mode;
    const Vec2 spot{std::clamp(b.x, -hl, hl), std::clamp(b.y, -hw, hw)};
    TraceEvent e = event("ball_out");
    e.x = spot.x;
    e.y = spot.y;
    e.play_mode = mode;
    emit(e);
    world_->set_ball(spot, {0, 0});
  }
  ball_event_since_finish_ = true;
  refresh();
}

bool Simulation::follow_through_over() {
  // A finish's directives (the shot) play out, for at most 3 s, until the ball rests,
  // leaves the field or is caught.
  if (static_cast<double>(cycle_ - finish_cycle_) * dt() >= 3.0) return true;
  for (const Agent& agent : agents_)
    if (!agent.actions.empty() && !agent.state.done) return false;
  if (ball_event_since_finish_) return true;
  if (owner_ && owner_->team == Team::opp) return true;
  return length(ball_velocity_) < 0.05 * profile_.ball_speed_max;
}

void Simulation::end_run(Outcome outcome, std::string reason, exec::EndCause cause) {
  if (ended_) return;
  ended_ = true;
  summary_.outcome = outcome;
  summary_.reason = std::move(reason);
  if (outcome == Outcome::aborted) {
    TraceEvent e = event("abort");
    e.reason = summary_.reason;
    if (cause != exec::EndCause::none) e.kind = std::string(exec::end_cause_name(cause));
    e.x = ball_position_.x;  // where the ball was when it ended (setplay eval's heat map)
    e.y = ball_position_.y;
    emit(e);
  }
}

void Simulation::message(std::string text, std::uint32_t sender) {
  messages_.push_back(text);
  TraceEvent e = event("message");
  e.text = std::move(text);
  e.sender = sender;
  emit(e);
}

TraceEvent Simulation::event(std::string_view name) {
  event_names_.emplace_back(name);
  TraceEvent e;
  e.cycle = cycle_;
  e.event = std::string(name);
  return e;
}

void Simulation::emit(const TraceRecord& record) {
  if (stopped_ || !sink_) return;
  if (!sink_(record, options_.lines ? encode_trace_record(record) : std::string())) stopped_ = true;
}

void Simulation::emit_header() {
  TraceHeader h;
  h.profile = profile_.name;
  h.setplay = setplay_.name;
  h.setplay_id = setplay_.id;
  h.roles = roles_;
  h.length = profile_.length;
  h.width = profile_.width;
  h.goal_width = profile_.goal_width;
  h.cycle_seconds = profile_.cycle_seconds;
  h.player_radius = profile_.player_radius;
  h.ball_radius = profile_.ball_radius;
  h.seed = scenario_.seed;
  h.assignment = options_.assignment == Assignment::greedy ? "greedy" : "optimal";
  h.play_mode = play_mode_;
  h.time_limit = scenario_.time_limit;
  emit(h);
}

void Simulation::emit_frame() {
  TraceFrame& f = frame_;
  f.cycle = cycle_;
  f.ball = ball_position_;
  f.ball_velocity = ball_velocity_;
  f.players.resize(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const Agent& agent = agents_[i];
    TracePlayer& p = f.players[i];
    p.team = agent.team;
    p.number = agent.number;
    if (agent.team == Team::our) p.role = agent.role;
    else p.role.clear();
    p.position = agent.position;
    p.heading_deg = agent.heading * 180.0 / kPi;
    if (agent.executor && agent.executor->phase() != exec::Phase::outside) p.belief = belief_of(*agent.executor);
    else p.belief.reset();
  }
  f.step = team_step_;
  f.lead = team_lead_;
  f.play_mode = play_mode_;
  // What the lead player's executor evaluated this cycle: why the team does what it does.
  f.conditions.clear();
  for (const auto& executor : executors_)
    if (executor->number() == team_lead_) {
      condition_truths(executor->evaluated(), f.conditions);
      break;
    }
  if (stopped_ || !sink_) return;
  TraceRecord record(std::move(frame_));
  if (!sink_(record, options_.lines ? encode_trace_record(record) : std::string())) stopped_ = true;
  frame_ = std::move(std::get<TraceFrame>(record));
}

exec::ExecutorOptions Simulation::executor_options() const {
  exec::ExecutorOptions options;
  options.record_conditions = options_.frames;  // only frames carry the conditions' truth
  return options;
}

void Simulation::run_executors() {
  // Messages due now are heard first; each robot then applies its rules to the world of
  // this cycle; what they sent goes out at the end of the cycle and, without delay, is
  // heard at once (so that a directive is carried out from the cycle it was given in).
  channel_->deliver(cycle_);
  for (auto& executor : executors_) {
    executor->update(view_);
    take_events(*executor);
    if (stopped_) return;
  }
  report_losses(channel_->dispatch(cycle_));
  for (auto& executor : executors_) {
    executor->listen(view_);
    take_events(*executor);
  }
  sync_agents();
  // Every robot has left the setplay, none of them as its lead: it is over.
  if (!ended_ && !finishing_ && started_ &&
      std::none_of(executors_.begin(), executors_.end(), [](const auto& e) { return e->active(); })) {
    std::string reason = "no player of ours follows the setplay any more";
    exec::EndCause cause = exec::EndCause::none;
    for (const auto& executor : executors_)
      if (!executor->end_reason().empty()) {
        reason = executor->end_reason();
        cause = executor->end_cause();
      }
    end_run(Outcome::aborted, reason, cause);
  }
}

void Simulation::take_events(exec::Executor& executor) {
  using Kind = exec::ExecEvent::Kind;
  bool belief_changed = false;
  for (exec::ExecEvent& e : executor.take_events()) {
    switch (e.kind) {
      case Kind::sent: message(e.text, e.sender); break;
      case Kind::resent: {
        TraceEvent t = event("message_resent");
        t.text = e.text;
        t.sender = e.sender;
        emit(t);
        break;
      }
      case Kind::heard:
      case Kind::ignored: {
        // Copies of what a robot already knows (the re-sends) are not worth a line each.
        if (e.kind == Kind::ignored && (e.reason == "already started" || e.reason == "already known" ||
                                        e.reason == "about a step this robot has left" ||
                                        e.reason == "the setplay is over for this robot"))
          break;
        TraceEvent t = event("message_heard");
        t.text = e.text;
        t.sender = e.sender;
        t.player = executor.number();
        if (e.kind == Kind::ignored) t.ignored = e.reason;
        emit(t);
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
          summary_.steps_visited.push_back(e.step);
          TraceEvent t = event("step_entered");
          t.step = e.step;
          t.lead = e.lead;
          emit(t);
        }
        break;
      case Kind::transition_fired: {
        TraceEvent t = event("transition_fired");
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
        emit(t);
        break;
      }
      case Kind::finished:
        belief_changed = true;
        if (e.leads && !finishing_ && !ended_) {
          // The finish's directives (the shot) still play out.
          finishing_ = true;
          finish_cycle_ = cycle_;
          ball_event_since_finish_ = false;
          summary_.outcome = Outcome::finished;
          summary_.reason = e.reason;
        }
        break;
      case Kind::aborted:
        belief_changed = true;
        if (e.leads && !finishing_) end_run(Outcome::aborted, e.reason, e.cause);
        break;
      case Kind::unsupported_condition: report_unsupported(e.text); break;
    }
    if (stopped_) return;
  }
  if (belief_changed && executor.number() != 0) {
    TraceEvent t = event("belief");
    t.player = executor.number();
    t.belief = belief_of(executor);
    emit(t);
  }
}

TraceBelief Simulation::belief_of(const exec::Executor& executor) {
  TraceBelief belief;
  belief.step = executor.step();
  belief.awaited = executor.awaited();
  belief.lead = executor.lead();
  belief.role = executor.role();
  belief.phase = std::string(exec::phase_name(executor.phase()));
  return belief;
}

void Simulation::report_losses(const std::vector<SimulatedChannel::Loss>& losses) {
  for (const SimulatedChannel::Loss& loss : losses) {
    TraceEvent t = event("message_lost");
    t.text = loss.text;
    t.sender = loss.sender;
    t.player = loss.listener;  // none: nobody heard it (the channel was full)
    t.reason = loss.reason;
    emit(t);
  }
}

void Simulation::sync_agents() {
  // Each robot of ours does what its own executor tells it.
  for (Agent& agent : agents_) {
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

PreviewSummary Simulation::run() {
  summary_.roles = roles_;
  // The initiator: step 0's lead player, else the first role's player; a coach (no
  // robot) when that is no player of ours.
  const Step& first = find_step(0) ? *find_step(0) : setplay_.steps.front();
  std::uint32_t initiator = 0;
  if (first.lead_player) {
    auto found = resolve_players({*first.lead_player});
    if (!found.empty()) initiator = found.front()->number;
  }
  if (initiator == 0 && !roles_.empty()) initiator = roles_.front().second;
  exec::Executor* starter = nullptr;
  if (Agent* agent = find_agent(Team::our, initiator)) starter = agent->executor;
  if (!starter) {
    executors_.push_back(
        std::make_unique<exec::Executor>(setplay_, initiator, channel_->join(initiator), executor_options()));
    starter = executors_.back().get();
  }
  team_lead_ = initiator;
  emit_header();
  starter->start(roles_, view_);
  take_events(*starter);
  started_ = true;
  report_losses(channel_->dispatch(cycle_));
  for (auto& executor : executors_) {
    executor->listen(view_);
    take_events(*executor);
  }
  sync_agents();

  while (!stopped_) {
    const bool was_finishing = finishing_;
    run_executors();
    if (was_finishing && !ended_ && follow_through_over()) ended_ = true;
    if (!ended_ && cycle_ >= scenario_.time_limit) {
      if (finishing_) {
        ended_ = true;
      } else {
        ended_ = true;
        summary_.outcome = Outcome::timeout;
        summary_.reason = "the time limit of " + std::to_string(scenario_.time_limit) + " cycles passed";
      }
    }
    if (options_.frames) emit_frame();
    if (ended_) break;
    advance();
  }

  summary_.cycles = cycle_;
  summary_.messages = messages_;
  summary_.stopped_by_sink = stopped_;
  if (stopped_ && !ended_) {
    summary_.outcome = Outcome::aborted;
    summary_.reason = "the trace's reader went away";
  }
  if (!stopped_) emit(summary_);
  return summary_;
}

}  // namespace setplay::preview
