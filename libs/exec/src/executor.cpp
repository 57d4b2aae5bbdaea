// One robot's step machine (docs/engine.md): the rules of docs/preview.md, "Steps,
// transitions and timing", applied to what this robot sees and hears.
#include "setplay/exec/executor.hpp"

#include <algorithm>

namespace setplay::exec {

namespace {
const Step* find_step(const Setplay& setplay, std::uint32_t id) {
  for (const Step& step : setplay.steps)
    if (step.id == id) return &step;
  return nullptr;
}

std::uint32_t first_step_id(const Setplay& setplay) {
  if (find_step(setplay, 0)) return 0;
  return setplay.steps.empty() ? 0 : setplay.steps.front().id;
}

// The step a message announces as the next (the one whose lead answers it).
std::optional<std::uint32_t> announced_step(const TeamMessage& message, const Setplay& setplay) {
  switch (message.kind) {
    case TeamMessage::Kind::start: return first_step_id(setplay);
    case TeamMessage::Kind::transition: return message.next;
    case TeamMessage::Kind::waiting:
    case TeamMessage::Kind::end: return std::nullopt;
  }
  return std::nullopt;
}
}  // namespace

Executor::Executor(const Setplay& setplay, std::uint32_t number, TeamChannel& channel, ExecutorOptions options)
    : setplay_(setplay),
      number_(number),
      channel_(channel),
      options_(options),
      semantics_(semantics_of(options.semantics)) {}

Situation Executor::situation(const WorldView& world) const { return Situation(world, roles_, semantics_, number_); }

std::optional<std::uint32_t> Executor::step() const {
  if (!current_) return std::nullopt;
  return current_->id;
}

std::vector<ExecEvent> Executor::take_events() {
  std::vector<ExecEvent> out;
  out.swap(events_);
  return out;
}

const Region* Executor::place() const {
  if (role_.empty() || phase_ == Phase::outside) return nullptr;
  const Step* awaited = awaited_ ? find_step(setplay_, *awaited_) : nullptr;
  for (const Step* s : {awaited ? awaited : current_, current_}) {
    if (!s) continue;
    for (const Participant& participant : s->participants) {
      if (!participant.at) continue;
      const PlayerRef& ref = participant.player;
      const bool me = ref.is_role() ? ref.role == role_ : ref.team == Team::our && ref.number == number_;
      if (me) return &*participant.at;
    }
  }
  return nullptr;
}

bool Executor::evaluate(const Condition& condition, const WorldView& world, ConditionReport* report) {
  std::vector<std::string> unsupported;
  const Situation seen = situation(world);
  const bool value = seen.evaluate(condition, report, &unsupported);
  for (std::string& name : unsupported) {
    if (std::find(unsupported_.begin(), unsupported_.end(), name) != unsupported_.end()) continue;
    unsupported_.push_back(name);
    ExecEvent event;
    event.kind = ExecEvent::Kind::unsupported_condition;
    event.text = std::move(name);
    events_.push_back(std::move(event));
  }
  if (seen.crash()) {
    crash(seen.crash_reason());
    return false;
  }
  return value;
}

bool Executor::evaluate_rule(const Condition& condition, const WorldView& world,
                             EvaluatedCondition::Source source, std::uint32_t step, std::uint32_t transition) {
  if (!options_.record_conditions) return evaluate(condition, world);
  EvaluatedCondition& record = evaluated_.emplace_back();
  record.source = source;
  record.step = step;
  record.transition = transition;
  return evaluate(condition, world, &record.report);
}

void Executor::start(const RoleTable& roles, const WorldView& world) {
  roles_ = roles;
  role_.clear();
  for (const auto& [role, number] : roles_)
    if (number == number_) role_ = role;
  for (const PlayerRef& ref : setplay_.players)
    if (!ref.is_role() && ref.team == Team::our && ref.number == number_ && number_ != 0)
      role_ = "player " + std::to_string(number_);
  phase_ = Phase::waiting;
  awaited_ = first_step_id(setplay_);
  // Until step 0 is entered, its lead player leads (else the first role): the initiator.
  lead_ = number_;
  TeamMessage message = start_message(setplay_, roles_);
  message.inverted = options_.inverted;
  send(message, world.time());
}

void Executor::send(const TeamMessage& message, std::uint32_t now) {
  const std::string text = encode_message(message);
  channel_.send(text);
  last_sent_ = message;
  last_sent_at_ = now;
  resend_gap_ = std::max<std::uint32_t>(options_.resend_every, 1);
  end_resends_left_ = message.kind == TeamMessage::Kind::end ? options_.end_resends : 0;
  ExecEvent event;
  event.kind = ExecEvent::Kind::sent;
  event.text = text;
  event.sender = number_;
  events_.push_back(std::move(event));
}

void Executor::resend_if_due(std::uint32_t now) {
  // The re-send rule: the last message goes out again (1, 2, 4, 8, 8, ... cycles apart) until
  // it is acknowledged (the lead of the step it announced is heard from) or superseded
  // by this robot's next message; `<step> -1` goes out `end_resends` more times.
  if (!last_sent_ || now < last_sent_at_ + resend_gap_) return;
  if (!active() && last_sent_->kind != TeamMessage::Kind::end) return;
  if (last_sent_->kind == TeamMessage::Kind::end) {
    if (end_resends_left_ == 0) return;
    --end_resends_left_;
  }
  const std::string text = encode_message(*last_sent_);
  channel_.send(text);
  last_sent_at_ = now;
  resend_gap_ = std::min(resend_gap_ * 2, std::max(options_.resend_at_most, resend_gap_));
  ExecEvent event;
  event.kind = ExecEvent::Kind::resent;
  event.text = text;
  event.sender = number_;
  events_.push_back(std::move(event));
}

void Executor::ignore(const Heard& heard, std::string reason, bool copy) {
  if (copy && !options_.report_copies) return;
  ExecEvent event;
  event.kind = ExecEvent::Kind::ignored;
  event.text = heard.text;
  event.sender = heard.sender;
  event.reason = std::move(reason);
  events_.push_back(std::move(event));
}

void Executor::drain(const WorldView& world) {
  while (auto heard = channel_.receive()) {
    handle(*heard, world);
    if (crashed()) return;  // a dead robot hears nothing more
  }
}

void Executor::listen(const WorldView& world) {
  if (!crashed()) drain(world);
}

void Executor::handle(const Heard& heard, const WorldView& world) {
  if (heard.sender == number_) return;  // our own broadcast
  const auto message = decode_message(heard.text);
  if (!message) return ignore(heard, "not a team message");
  // Acknowledgement: the lead of the step this robot announced has spoken.
  if (last_sent_ && message->kind != TeamMessage::Kind::start && last_sent_->kind != TeamMessage::Kind::end) {
    const auto announced = announced_step(*last_sent_, setplay_);
    if ((announced && message->kind != TeamMessage::Kind::end && message->step == *announced) ||
        message->kind == TeamMessage::Kind::end)
      last_sent_.reset();
  }
  auto heard_event = [&] {
    ExecEvent event;
    event.kind = ExecEvent::Kind::heard;
    event.text = heard.text;
    event.sender = heard.sender;
    events_.push_back(std::move(event));
  };

  if (message->kind == TeamMessage::Kind::start) {
    if (message->setplay_id != setplay_.id.value_or(0) || message->inverted != options_.inverted)
      return ignore(heard, "another setplay");
    if (phase_ != Phase::outside) return ignore(heard, "already started", true);
    const auto roles = roles_from_start(setplay_, *message);
    if (!roles) return ignore(heard, "does not fit the setplay's players");
    roles_ = *roles;
    role_.clear();
    for (const auto& [role, number] : roles_)
      if (number == number_) role_ = role;
    for (const PlayerRef& ref : setplay_.players)
      if (!ref.is_role() && ref.team == Team::our && ref.number == number_) role_ = "player " + std::to_string(number_);
    phase_ = Phase::waiting;
    awaited_ = first_step_id(setplay_);
    lead_ = heard.sender;
    heard_event();
    return;
  }
  if (phase_ == Phase::outside) return ignore(heard, "no S message heard");
  if (!active()) return ignore(heard, "the setplay is over for this robot", true);

  const std::uint32_t s = message->step;
  const bool in_s = current_ && current_->id == s;
  const bool visited = std::find(visited_.begin(), visited_.end(), s) != visited_.end();
  if (message->kind == TeamMessage::Kind::transition) {
    const std::uint32_t n = message->next;
    const bool applies = in_s && awaited_ != n;
    const bool missed_entry = !in_s && awaited_ == s;
    if (!applies && !missed_entry) {
      if (in_s || awaited_ == n) return ignore(heard, "already known", true);
      if (visited) return ignore(heard, "about a step this robot has left", true);
      if (current_ && current_->id == n) return ignore(heard, "already known", true);
    }
    if (!in_s) enter(s, world);  // the lead is further on: catch up
    lead_ = heard.sender;
    heard_event();
    const Transition* transition = heard_transition(s, n, world);
    if (crashed()) return;  // judging it killed the robot
    follow(transition, world);
    awaited_ = n;
    return;
  }
  if (message->kind == TeamMessage::Kind::waiting) {
    // `<s> -1`: the lead is in step s and has not chosen the next step yet. A robot that
    // awaits s learns that the lead got there; anyone else already knows as much.
    if (in_s) return ignore(heard, "already known", true);
    if (visited) return ignore(heard, "about a step this robot has left", true);
    if (awaited_ != s) return ignore(heard, "about a step this robot does not await");
    heard_event();
    enter(s, world);
    lead_ = heard.sender;
    return;
  }
  // `-1 1` / `-1 -1`: the lead ended the setplay, finished or aborted. A robot that is
  // behind first enters the step it awaits (the lead got there).
  heard_event();
  if (awaited_ && find_step(setplay_, *awaited_)) enter(*awaited_, world);
  lead_ = heard.sender;
  const std::string ended =
      current_ ? "the lead ended step " + std::to_string(current_->id) : std::string("the lead ended the setplay");
  if (!message->finished) return end(Phase::aborted, EndCause::lead_ended, ended, world);
  // Finished: the robot carries out its share of that step's finish (e.g. the shot).
  const Transition* finish = nullptr;
  if (current_) {
    for (const Transition& transition : current_->transitions) {
      if (transition.kind != TransitionKind::finish) continue;
      if (!finish) finish = &transition;
      if (!transition.condition || evaluate(*transition.condition, world)) {
        finish = &transition;
        break;
      }
      if (crashed()) return;
    }
  }
  if (finish) apply_directives(finish->directives, situation(world));
  end(Phase::finished, EndCause::finished,
      current_ ? "step " + std::to_string(current_->id) + " finished" : std::string("the lead finished the setplay"),
      world);
}

const Transition* Executor::heard_transition(std::uint32_t from, std::uint32_t next, const WorldView& world) {
  // The transition the lead fired: of those that fit the message, the first whose
  // condition holds on this robot's view, else the first that fits.
  const Step* step = find_step(setplay_, from);
  if (!step) return nullptr;
  const Transition* fallback = nullptr;
  for (const Transition& transition : step->transitions) {
    const bool fits = transition.kind == TransitionKind::next_step && transition.next_step == next;
    if (!fits) continue;
    if (!fallback) fallback = &transition;
    if (!transition.condition || evaluate(*transition.condition, world)) return &transition;
  }
  return fallback;
}

void Executor::follow(const Transition* transition, const WorldView& world) {
  if (transition) apply_directives(transition->directives, Situation(world, roles_));
}

void Executor::enter(std::uint32_t id, const WorldView& world) {
  const Step* step = find_step(setplay_, id);
  if (!step) return;
  current_ = step;
  awaited_.reset();
  entered_at_ = world.time();
  visited_.push_back(id);
  phase_ = Phase::running;
  const Situation situation(world, roles_);
  if (step->lead_player) {
    const auto found = situation.resolve_players({*step->lead_player});
    if (!found.empty()) lead_ = found.front()->number;
  } else if (const auto owner = world.ball_owner(); owner && owner->team == Team::our) {
    lead_ = owner->number;  // no lead named: the ball owner leads, else the last lead
  }
  clear_directives();  // they belonged to the transition that led here
  ExecEvent event;
  event.kind = ExecEvent::Kind::step_entered;
  event.step = id;
  event.lead = lead_;
  events_.push_back(std::move(event));
}

void Executor::apply_directives(const std::vector<Directive>& directives, const Situation& situation) {
  for (const Directive& directive : directives) {
    for (const PlayerState* player : situation.resolve_players(directive.players)) {
      if (player->team != Team::our || player->number != number_) continue;
      if (directive.forbid) {
        for (const Action& action : directive.actions) directives_.forbidden.push_back(action);
        ++directives_.forbidden_serial;
      } else {
        directives_.actions = directive.actions;
        ++directives_.actions_serial;
      }
    }
  }
}

void Executor::fire(const Transition& transition, ConditionReport report, const WorldView& world) {
  const std::uint32_t from = current_->id;
  ExecEvent event;
  event.kind = ExecEvent::Kind::transition_fired;
  event.step = from;
  event.transition = transition.kind;
  event.next = transition.next_step;
  if (transition.condition) event.report = std::move(report);
  events_.push_back(std::move(event));

  const bool next = transition.kind == TransitionKind::next_step;
  TeamMessage message;
  message.kind = next ? TeamMessage::Kind::transition : TeamMessage::Kind::end;
  message.step = next ? from : 0;
  message.next = next ? transition.next_step : 0;
  message.finished = transition.kind == TransitionKind::finish;
  send(message, world.time());
  apply_directives(transition.directives, Situation(world, roles_));
  if (next) {
    if (!find_step(setplay_, transition.next_step)) {
      end(Phase::aborted, EndCause::missing_step, "step " + std::to_string(from) + " leads to step " + std::to_string(transition.next_step) +
                              ", which does not exist", world);
      return;
    }
    awaited_ = transition.next_step;
  } else if (transition.kind == TransitionKind::finish) {
    end(Phase::finished, EndCause::finished, "step " + std::to_string(from) + " finished", world);
  } else {
    end(Phase::aborted, EndCause::abort_transition, "step " + std::to_string(from) + " took its abort transition", world);
  }
}

void Executor::clear_directives() {
  directives_.actions.clear();
  directives_.forbidden.clear();
  ++directives_.actions_serial;
  ++directives_.forbidden_serial;
}

void Executor::record_end(Phase phase, EndCause cause, std::string reason, bool leading) {
  phase_ = phase;
  end_cause_ = cause;
  end_reason_ = reason;
  ExecEvent event;
  event.kind = phase == Phase::finished ? ExecEvent::Kind::finished : ExecEvent::Kind::aborted;
  event.step = current_ ? current_->id : 0;
  event.reason = std::move(reason);
  event.cause = cause;
  event.leads = leading;
  events_.push_back(std::move(event));
  if (phase == Phase::aborted) clear_directives();
}

void Executor::end(Phase phase, EndCause cause, std::string reason, const WorldView& world) {
  const bool leading = leads();
  record_end(phase, cause, std::move(reason), leading);
  // Only the lead announces an abort, and only one after the start leaves a step to report.
  if (phase == Phase::aborted && leading && current_ && (!last_sent_ || last_sent_->kind != TeamMessage::Kind::end)) {
    TeamMessage message;
    message.kind = TeamMessage::Kind::end;
    message.finished = false;
    send(message, world.time());
  }
}

void Executor::crash(std::string reason) {
  // The library dereferences a position its integration does not have: the process dies.
  // Nothing more is sent, heard or done; the robot stands where it is.
  if (crashed()) return;
  last_sent_.reset();
  record_end(Phase::aborted, EndCause::agent_crash, std::move(reason), false);
}

void Executor::check_directive_places(const WorldView& world) {
  // The library checks a directive's region every cycle (is it accomplished?): a region
  // on a team mate's position it does not know kills it.
  if (!semantics_.unknown_position_crashes || directives_.actions.empty()) return;
  const Situation seen = situation(world);
  auto check = [&](auto&& self, const Action& action) -> void {
    if (action.region) (void)resolve_region(**action.region, seen);
    for (const Action& sub : action.actions) self(self, sub);
  };
  for (const Action& action : directives_.actions) check(check, action);
  if (seen.crash()) crash(seen.crash_reason());
}

void Executor::update(const WorldView& world) {
  if (crashed()) return;
  evaluated_.clear();
  drain(world);
  if (crashed()) return;
  if (active()) check_directive_places(world);
  if (crashed()) return;
  const std::uint32_t now = world.time();
  using Source = EvaluatedCondition::Source;
  if (active()) {
    if (setplay_.abort_condition && evaluate_rule(*setplay_.abort_condition, world, Source::abort_condition, 0))
      end(Phase::aborted, EndCause::abort_condition, "abortCond holds", world);
    if (active() && awaited_) {
      const Step* target = find_step(setplay_, *awaited_);
      if (target && (!target->condition || evaluate_rule(*target->condition, world, Source::step_condition, target->id)))
        enter(*awaited_, world);
    }
    if (active() && current_) {
      const std::uint32_t in_step = now - entered_at_;
      if (current_->abort_time > 0 && in_step >= current_->abort_time) {
        end(Phase::aborted, EndCause::abort_time, "step " + std::to_string(current_->id) + " outlived its abortTime of " +
                                std::to_string(current_->abort_time) + " cycles", world);
      } else if (leads() && !awaited_ && in_step >= current_->wait_time) {
        for (std::size_t i = 0; i < current_->transitions.size(); ++i) {
          const Transition& transition = current_->transitions[i];
          ConditionReport report;
          bool holds = !transition.condition;
          if (transition.condition && options_.record_conditions) {
            // The recorded evaluation is the one that fires: the condition is evaluated once.
            holds = evaluate_rule(*transition.condition, world, Source::transition, current_->id,
                                  static_cast<std::uint32_t>(i));
            report = evaluated_.back().report;
          } else if (transition.condition) {
            holds = evaluate(*transition.condition, world, &report);
          }
          if (!active()) break;  // the evaluation killed the robot
          if (holds) {
            fire(transition, std::move(report), world);
            break;
          }
        }
      }
    }
  }
  resend_if_due(now);
}

}  // namespace setplay::exec
