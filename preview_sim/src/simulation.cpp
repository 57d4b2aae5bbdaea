// The step machine (thesis sections 4.2-4.5), the run loop and the trace.
#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "assignment.hpp"

namespace setplay::preview {
namespace {
constexpr double kPi = 3.14159265358979323846;

std::string team_name(Team team) { return team == Team::our ? "our" : "opp"; }
}  // namespace

Simulation::Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
                       const PreviewOptions& options, TraceSink sink)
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

Agent* Simulation::find_agent(Team team, std::uint32_t number) {
  for (Agent& agent : agents_)
    if (agent.team == team && agent.number == number) return &agent;
  return nullptr;
}

Agent* Simulation::find_role(std::string_view role) {
  for (Agent& agent : agents_)
    if (agent.team == Team::our && agent.role == role) return &agent;
  return nullptr;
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
    agent.home = agent.position = {p.x, p.y};
    agent.heading = kPi;  // facing our goal
    agent.body = world_->add_player(agent.home);
    agents_.push_back(std::move(agent));
  }
  ball_position_ = scenario_.ball;
  world_->set_ball(ball_position_, {0, 0});

  // ---- participants: explicit players bind directly; roles by distance.
  std::vector<std::string> roles;
  auto add_role = [&](const std::string& role) {
    if (std::find(roles.begin(), roles.end(), role) == roles.end()) roles.push_back(role);
  };
  std::vector<Agent*> bound;
  for (const PlayerRef& ref : setplay_.players) {
    if (ref.is_role()) {
      add_role(ref.role);
    } else if (ref.team == Team::our && ref.number != 0) {
      Agent* agent = find_agent(Team::our, ref.number);
      if (!agent) {
        error = "the setplay names our player " + std::to_string(ref.number) + ", who is not in the scenario";
        return false;
      }
      bound.push_back(agent);
    }
  }
  for (const Step& step : setplay_.steps)  // roles used but not declared still need players
    for (const Participant& participant : step.participants)
      if (participant.player.is_role()) add_role(participant.player.role);
  for (const Step& step : setplay_.steps)
    if (step.lead_player && step.lead_player->is_role()) add_role(step.lead_player->role);

  std::vector<Agent*> free_players;
  for (Agent& agent : agents_)
    if (agent.team == Team::our && std::find(bound.begin(), bound.end(), &agent) == bound.end() &&
        agent.number != scenario_.goalkeeper.value_or(0))
      free_players.push_back(&agent);
  if (roles.size() > free_players.size()) {
    error = "the setplay has " + std::to_string(roles.size()) + " roles but the scenario has only " +
            std::to_string(free_players.size()) + " free players of ours" +
            (scenario_.goalkeeper ? " besides the goalkeeper" : "");
    return false;
  }

  const Step& first = find_step(0) ? *find_step(0) : setplay_.steps.front();
  std::vector<std::string> positioned;
  std::vector<Vec2> targets;
  for (const std::string& role : roles) {
    for (const Participant& participant : first.participants) {
      if (participant.player.is_role() && participant.player.role == role && participant.at) {
        positioned.push_back(role);
        targets.push_back(centre(resolve_region(*participant.at), ball_position_));
        break;
      }
    }
  }
  std::vector<std::vector<double>> cost(positioned.size(), std::vector<double>(free_players.size()));
  std::vector<std::size_t> order(positioned.size());
  for (std::size_t r = 0; r < positioned.size(); ++r) order[r] = r;
  if (options_.assignment == Assignment::greedy) {
    // CAMBADA's priority: the position nearest the ball first (declaration order on ties).
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return distance(targets[a], ball_position_) < distance(targets[b], ball_position_);
    });
  }
  for (std::size_t r = 0; r < positioned.size(); ++r)
    for (std::size_t p = 0; p < free_players.size(); ++p)
      cost[r][p] = distance(free_players[p]->position, targets[order[r]]);
  const std::vector<std::size_t> chosen =
      options_.assignment == Assignment::greedy ? assign_greedy(cost) : assign_optimal(cost);
  std::vector<bool> taken(free_players.size(), false);
  for (std::size_t r = 0; r < chosen.size(); ++r) {
    free_players[chosen[r]]->role = positioned[order[r]];
    taken[chosen[r]] = true;
  }
  // Roles without a place in step 0: the nearest remaining player to the ball.
  for (const std::string& role : roles) {
    if (std::find(positioned.begin(), positioned.end(), role) != positioned.end()) continue;
    std::size_t best = free_players.size();
    for (std::size_t p = 0; p < free_players.size(); ++p)
      if (!taken[p] && (best == free_players.size() ||
                        distance(free_players[p]->position, ball_position_) <
                            distance(free_players[best]->position, ball_position_)))
        best = p;
    free_players[best]->role = role;
    taken[best] = true;
  }
  for (const std::string& role : roles) roles_.emplace_back(role, find_role(role)->number);
  for (Agent* agent : bound)
    if (agent->role.empty()) agent->role = "player " + std::to_string(agent->number);
  refresh();
  return true;
}

void Simulation::refresh() {
  for (Agent& agent : agents_) {
    agent.position = world_->player_position(agent.body);
    agent.velocity = world_->player_velocity(agent.body);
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
    JsonLine line = event("goal");
    line.field("team", ours ? "our" : "opp").field("our_goals", our_goals_).field("opp_goals", opp_goals_).end_object();
    emit(line);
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
    JsonLine line = event("ball_out");
    line.field("x", spot.x).field("y", spot.y).field("playMode", mode).end_object();
    emit(line);
    world_->set_ball(spot, {0, 0});
  }
  ball_event_since_finish_ = true;
  refresh();
}

std::uint32_t Simulation::lead_number() const { return lead_; }

void Simulation::enter_step(std::uint32_t id) {
  const Step* step = find_step(id);
  current_ = step;
  aiming_.reset();
  entered_at_ = cycle_;
  summary_.steps_visited.push_back(id);
  if (step->lead_player) {
    auto found = resolve_players({*step->lead_player});
    if (!found.empty()) lead_ = found.front()->number;
  } else if (owner_ && owner_->team == Team::our) {
    lead_ = owner_->number;  // no lead named: the ball owner leads, else the last lead
  }
  // The directives belonged to the transition that led here.
  for (Agent& agent : agents_) {
    agent.actions.clear();
    agent.state = ActionState{};
    agent.forbidden.clear();
  }
  JsonLine line = event("step_entered");
  line.field("step", id).field("lead", lead_).end_object();
  emit(line);
}

void Simulation::write_report(JsonLine& line, const ConditionReport& report) {
  line.begin_object().field("cond", report.name).field("value", report.value);
  if (!report.operands.empty()) {
    line.key("operands").begin_array();
    for (const ConditionReport& operand : report.operands) write_report(line, operand);
    line.end_array();
  }
  line.end_object();
}

void Simulation::apply_directives(const std::vector<Directive>& directives) {
  for (const Directive& directive : directives) {
    for (Agent* agent : resolve_players(directive.players)) {
      if (agent->team != Team::our) continue;
      if (directive.forbid) {
        for (const Action& action : directive.actions) agent->forbidden.push_back(action);
      } else {
        give_actions(*agent, directive.actions);
      }
    }
  }
}

void Simulation::fire(const Transition& transition, const ConditionReport& report) {
  const std::uint32_t from = current_->id;
  JsonLine line = event("transition_fired");
  line.field("step", from);
  switch (transition.kind) {
    case TransitionKind::next_step: line.field("kind", "nextStep").field("nextStep", transition.next_step); break;
    case TransitionKind::finish: line.field("kind", "finish"); break;
    case TransitionKind::abort: line.field("kind", "abort"); break;
  }
  line.key("condition");
  if (transition.condition) write_report(line, report);
  else line.null();
  line.end_object();
  emit(line);

  const bool next = transition.kind == TransitionKind::next_step;
  message(std::to_string(from) + " " + (next ? std::to_string(transition.next_step) : "-1"), lead_);
  apply_directives(transition.directives);
  if (next) {
    if (!find_step(transition.next_step)) {
      end_run(Outcome::aborted, "step " + std::to_string(from) + " leads to step " +
                                    std::to_string(transition.next_step) + ", which does not exist");
      return;
    }
    aiming_ = transition.next_step;
  } else if (transition.kind == TransitionKind::finish) {
    finishing_ = true;
    finish_cycle_ = cycle_;
    ball_event_since_finish_ = false;
    summary_.outcome = Outcome::finished;
    summary_.reason = "step " + std::to_string(from) + " finished";
  } else {
    end_run(Outcome::aborted, "step " + std::to_string(from) + " took its abort transition");
  }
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

void Simulation::end_run(Outcome outcome, std::string reason) {
  if (ended_) return;
  ended_ = true;
  summary_.outcome = outcome;
  summary_.reason = std::move(reason);
  if (outcome == Outcome::aborted) {
    JsonLine line = event("abort");
    line.field("reason", summary_.reason).end_object();
    emit(line);
    // Only an abort after the start leaves a step to report (the thesis: "<step> -1").
    if (current_ && (messages_.empty() || messages_.back().find(" -1") == std::string::npos))
      message(std::to_string(current_->id) + " -1", lead_);
  }
}

void Simulation::message(std::string text, std::uint32_t sender) {
  messages_.push_back(text);
  JsonLine line = event("message");
  line.field("text", text).field("sender", sender).end_object();
  emit(line);
}

JsonLine Simulation::event(std::string_view name) {
  event_names_.emplace_back(name);
  JsonLine line;
  line.begin_object().field("type", "event").field("cycle", cycle_).field("event", name);
  return line;
}

void Simulation::emit(JsonLine& line) {
  if (stopped_) return;
  if (sink_ && !sink_(line.str())) stopped_ = true;
}

void Simulation::emit_header() {
  JsonLine line;
  line.begin_object().field("type", "header").field("profile", profile_.name).field("setplay", setplay_.name);
  if (setplay_.id) line.field("setplayId", *setplay_.id);
  line.key("roles").begin_object();
  for (const auto& [role, number] : roles_) line.field(role, number);
  line.end_object();
  line.key("field").begin_object().field("length", profile_.length).field("width", profile_.width)
      .field("goalWidth", profile_.goal_width).end_object();
  line.field("cycleSeconds", profile_.cycle_seconds)
      .field("playerRadius", profile_.player_radius)
      .field("ballRadius", profile_.ball_radius)
      .field("seed", static_cast<std::int64_t>(scenario_.seed))
      .field("assignment", options_.assignment == Assignment::greedy ? "greedy" : "optimal")
      .field("playMode", play_mode_)
      .field("timeLimit", scenario_.time_limit)
      .end_object();
  emit(line);
}

void Simulation::emit_frame() {
  JsonLine line;
  line.begin_object().field("type", "frame").field("cycle", cycle_);
  line.key("ball").begin_object().field("x", ball_position_.x).field("y", ball_position_.y)
      .field("vx", ball_velocity_.x).field("vy", ball_velocity_.y).end_object();
  line.key("players").begin_array();
  for (const Agent& agent : agents_) {
    line.begin_object().field("team", team_name(agent.team)).field("number", agent.number);
    if (!agent.role.empty() && agent.team == Team::our) line.field("role", agent.role);
    line.field("x", agent.position.x).field("y", agent.position.y)
        .field("heading", agent.heading * 180.0 / kPi, 1).end_object();
  }
  line.end_array();
  line.key("step");
  if (current_) line.value(current_->id);
  else line.null();
  line.field("lead", lead_).field("playMode", play_mode_).end_object();
  emit(line);
}

PreviewSummary Simulation::run() {
  summary_.roles = roles_;
  const Step& first = find_step(0) ? *find_step(0) : setplay_.steps.front();
  if (first.lead_player) {
    auto found = resolve_players({*first.lead_player});
    if (!found.empty()) lead_ = found.front()->number;
  }
  if (lead_ == 0 && !roles_.empty()) lead_ = roles_.front().second;
  emit_header();
  // The start: "S<id> <participants>", in the order the setplay declares its players.
  std::string start = "S" + std::to_string(setplay_.id.value_or(0));
  for (const PlayerRef& ref : setplay_.players) {
    auto found = resolve_players({ref});
    for (const Agent* agent : found)
      if (agent->team == Team::our) start += " " + std::to_string(agent->number);
  }
  message(start, lead_);
  aiming_ = first.id;

  while (!stopped_) {
    if (!finishing_) {
      if (setplay_.abort_condition && evaluate(*setplay_.abort_condition)) {
        end_run(Outcome::aborted, "abortCond holds");
      }
      if (!ended_ && aiming_) {
        const Step* target = find_step(*aiming_);
        if (!target->condition || evaluate(*target->condition)) enter_step(*aiming_);
      }
      if (!ended_ && current_) {
        const std::uint32_t in_step = cycle_ - entered_at_;
        if (current_->abort_time > 0 && in_step >= current_->abort_time) {
          end_run(Outcome::aborted, "step " + std::to_string(current_->id) + " outlived its abortTime of " +
                                        std::to_string(current_->abort_time) + " cycles");
        } else if (!aiming_ && in_step >= current_->wait_time) {
          for (const Transition& transition : current_->transitions) {
            ConditionReport report;
            if (!transition.condition || evaluate(*transition.condition, &report)) {
              fire(transition, report);
              break;
            }
          }
        }
      }
    } else if (follow_through_over()) {
      ended_ = true;
    }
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
  if (!stopped_) {
    JsonLine line;
    line.begin_object().field("type", "summary").field("outcome", outcome_name(summary_.outcome))
        .field("reason", summary_.reason).field("cycles", summary_.cycles);
    line.key("steps_visited").begin_array();
    for (std::uint32_t id : summary_.steps_visited) line.value(id);
    line.end_array();
    line.key("roles").begin_object();
    for (const auto& [role, number] : roles_) line.field(role, number);
    line.end_object();
    line.key("messages").begin_array();
    for (const std::string& text : messages_) line.value(text);
    line.end_array();
    line.end_object();
    emit(line);
  }
  return summary_;
}

}  // namespace setplay::preview
