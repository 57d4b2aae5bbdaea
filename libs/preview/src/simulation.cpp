// The run loop: the executors decide, the skills act, the world moves, the referee
// judges, the trace records (docs/preview.md).
#include "simulation.hpp"

#include "control.hpp"

namespace setplay::preview {
namespace {

Scenario with_options(Scenario scenario, const PreviewOptions& options) {
  if (options.time_limit) scenario.time_limit = *options.time_limit;
  if (options.seed) scenario.seed = *options.seed;
  return scenario;
}

}  // namespace

Simulation::Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
                       const PreviewOptions& options, TraceRecordSink sink)
    : setplay_(setplay),
      scenario_(with_options(scenario, options)),
      options_(options),
      world_(scenario_, profile, options.seed.value_or(scenario.seed)),
      trace_(std::move(sink), world_.cycle, options.lines) {}

Simulation::Simulation(const Setplay& setplay, const Scenario& scenario, const FieldProfile& profile,
                       const PreviewOptions& options, TraceSink sink)
    : Simulation(setplay, scenario, profile, options,
                 TraceRecordSink([line_sink = std::move(sink)](const TraceRecord&, const std::string& line) {
                   return !line_sink || line_sink(line);
                 })) {}

Result<void> Simulation::setup() {
  if (setplay_.steps.empty()) return Failure{"setplay `" + setplay_.name + "` has no steps"};
  for (const Parameter& parameter : setplay_.parameters) {
    auto it = scenario_.parameters.find(parameter.name);
    if (it == scenario_.parameters.end())
      return Failure{"parameter `" + parameter.name + "` has no value: give it in the scenario's \"parameters\""};
    const auto kind = it->second.kind;
    const bool numeric = parameter.type == ParamType::integer || parameter.type == ParamType::decimal;
    if (numeric != (kind == ParameterValue::Kind::number) ||
        (parameter.type == ParamType::point && kind != ParameterValue::Kind::point))
      return Failure{"parameter `" + parameter.name + "` is " + std::string(param_type_name(parameter.type)) +
                     " but the scenario gives it a " +
                     (kind == ParameterValue::Kind::number ? "number" : kind == ParameterValue::Kind::point ? "point" : "region")};
  }
  if (auto placed = world_.place(); !placed) return placed;

  // ---- participants: the initiator's choice (setplay::exec), which its S message tells.
  world_.semantics = options_.semantics;
  if (auto found = find_starts(); !found) return found;

  // ---- one executor per robot of ours, on the simulated channel
  exec::ExecutorOptions executor_options;
  executor_options.record_conditions = options_.frames;  // only frames carry the conditions' truth
  executor_options.semantics = options_.semantics;
  executor_options.inverted = options_.inverted;
  const Comms comms = scenario_.comms.value_or(default_comms(world_.profile().name));
  executors_.join(comms, scenario_.seed, executor_options);
  world_.refresh();
  if (scenario_.strategy)
    formation_ = std::make_unique<FormationPlayers>(world_, trace_, *scenario_.strategy, comms, scenario_.seed);
  return {};
}

Result<void> Simulation::find_starts() {
  exec::SelectionOptions selection;
  selection.assignment = options_.assignment;
  selection.goalkeeper = scenario_.goalkeeper;
  auto found = exec::starts(setplay_, world_.view(), selection, exec::semantics_of(options_.semantics));
  if (!found) return found.error();
  starts_ = std::move(*found);
  if (starts_.empty()) return {};  // nobody may start yet (fcportugal: no owner of ours)
  world_.roles = starts_.front().roles;
  // (The library may name player 1 even when the scenario has none: no robot takes it.)
  for (const auto& [role, number] : world_.roles)
    if (Agent* agent = world_.find_agent(Team::our, number)) agent->role = role;
  for (const PlayerRef& ref : setplay_.players)
    if (!ref.is_role() && ref.team == Team::our && ref.number != 0) {
      Agent* agent = world_.find_agent(Team::our, ref.number);
      if (agent && agent->role.empty()) agent->role = "player " + std::to_string(agent->number);
    }
  return {};
}

void Simulation::start_if_possible() {
  if (progress_.started) return;
  if (starts_.empty() && !find_starts()) return;
  if (starts_.empty()) return;
  executors_.start(starts_);
  starts_.clear();
}

bool Simulation::evaluate(const Condition& condition, ConditionReport* report) {
  std::vector<std::string> unsupported;
  const bool value = world_.situation().evaluate(condition, report, &unsupported);
  for (const std::string& name : unsupported) trace_.unsupported_condition(name);
  return value;
}

void Simulation::advance() {
  commands_.clear();
  if (formation_) formation_->update(progress_.ended);
  for (Agent& agent : world_.agents)
    commands_.push_back(agent.crashed                                 ? Command{}
                        : formation_ && formation_->controls(agent) ? formation_->command(agent)
                                                                      : decide(world_, trace_, agent));
  for (std::size_t i = 0; i < world_.agents.size(); ++i)
    carry_out(world_, referee_, trace_, world_.agents[i], commands_[i]);
  const Vec2 ball_before = world_.world->ball_position();
  world_.world->step();
  ++world_.cycle;
  note_body_touches();
  catch_passing_ball(world_, ball_before);
  world_.refresh();
  referee_.clear_opponents_from_ball();
  if (referee_.check_offside()) note_foul();
  note_ball_loss();
  const Agent* owner = world_.owner;  // before a ball out puts the ball on its spot
  const std::optional<BallExit> exit = referee_.check_ball_out();
  if (exit) progress_.ball_event_since_finish = true;
  judge_shot(owner, exit);
}

// As rcssserver: a loose ball that ends a cycle inside a player's body has touched it,
// and for offside a touch is a kick. A pass that runs into a receiver who stood offside
// is called before the receiver can play it (the ball passes through bodies here: it
// collides with nothing in the physics world).
void Simulation::note_body_touches() {
  if (!world_.ball_free) return;
  const FieldProfile& profile = world_.profile();
  const Vec2 ball = world_.world->ball_position();
  for (const Agent& agent : world_.agents)
    if (distance(world_.world->player_position(agent.body), ball) < profile.player_radius + profile.ball_radius)
      referee_.note_kick(agent);
}

// A shot on its way ends when someone has the ball, it leaves the field (a goal, wide of
// the posts, over a touch line) or it comes to rest: the trace's shot_ended event.
void Simulation::judge_shot(const Agent* owner, const std::optional<BallExit>& exit) {
  if (!world_.shot) return;
  const ShotInFlight shot = *world_.shot;
  const bool at_their_goal = shot.team == Team::our;  // the end it was shot at
  const char* kind = nullptr;
  Vec2 at = world_.ball_position;
  // A ball beyond a line is out, whoever stands near it; a mate near a ball rushing past
  // does not stop it, one that has trapped it does.
  if (exit) owner = nullptr;
  if (owner && owner->team == shot.team && world_.ball_free) owner = nullptr;
  if (exit) {
    at = exit->at;
    if (exit->kind == BallExit::Kind::goal) kind = "goal";
    else if (exit->kind == BallExit::Kind::goal_line && exit->their_end == at_their_goal) kind = "wide";
    else kind = "out";
  } else if (owner) {
    const bool keeper = owner->team == Team::opp
                            ? owner->behaviour == OpponentBehaviour::keeper
                            : owner->team_role == "goalie" || (scenario_.goalkeeper && *scenario_.goalkeeper == owner->number);
    kind = owner->team == shot.team ? "recovered" : keeper ? "saved" : "blocked";
  } else if (length(world_.ball_velocity) < kBallAtRest * world_.profile().ball_speed_max) {
    kind = "short";
  }
  if (!kind) return;
  world_.shot.reset();
  TraceEvent e = trace_.event(TraceEventKind::shot_ended);
  e.kind = kind;
  e.team = shot.team == Team::our ? "our" : "opp";
  e.from = shot.shooter;
  if (owner) e.player = owner->number;
  e.x = at.x;
  e.y = at.y;
  trace_.emit(e);
}

// The moment an opponent first owns the ball while the setplay runs, and how (setplay
// eval counts it as the trial's failure cause, docs/eval.md).
void Simulation::note_ball_loss() {
  const Agent* previous = previous_owner_;
  const Agent* owner = world_.owner;
  previous_owner_ = owner;
  if (!owner || owner->team != Team::opp || (previous && previous->team == Team::opp)) return;
  if (!progress_.started || progress_.ended || progress_.finishing) return;
  TraceEvent e = trace_.event(TraceEventKind::ball_lost);
  e.player = owner->number;
  if (owner->behaviour == OpponentBehaviour::keeper) e.kind = "keeper";
  else if (previous && previous->team == Team::our) e.kind = "tackle";
  else e.kind = "interception";
  if (previous) e.from = previous->number;
  e.x = world_.ball_position.x;
  e.y = world_.ball_position.y;
  trace_.emit(e);
}

// The referee gave them the ball (offside) while the setplay ran: eval counts it as the
// ball lost by a foul, as it counts rcssserver's free kicks to them.
void Simulation::note_foul() {
  if (!progress_.started || progress_.ended || progress_.finishing) return;
  TraceEvent e = trace_.event(TraceEventKind::ball_lost);
  e.kind = "foul";
  e.x = world_.ball_position.x;
  e.y = world_.ball_position.y;
  trace_.emit(e);
}

bool Simulation::follow_through_over() const {
  // A finish's directives play out, for at most 3 s, until the ball rests, leaves the
  // field or is caught; a shot plays on to its end, however long it rolls.
  if (world_.shot) return false;
  if (static_cast<double>(world_.cycle - progress_.finish_cycle) * world_.dt() >= 3.0) return true;
  for (const Agent& agent : world_.agents)
    if (!agent.actions.empty() && !agent.state.done) return false;
  if (progress_.ball_event_since_finish) return true;
  if (world_.owner && world_.owner->team == Team::opp) return true;
  return length(world_.ball_velocity) < kBallAtRest * world_.profile().ball_speed_max;
}

// After the setplay: is it known yet whether our team kept the ball? Emits the
// `possession` event once, when it is.
bool Simulation::watch_possession(std::uint32_t end_cycle) {
  if (possession_told_) return true;
  const char* kind = nullptr;
  if ((world_.owner && world_.owner->team == Team::opp) || is_opponents_restart(world_.play_mode)) kind = "lost";
  else if (world_.shot) return false;  // its end decides
  else if (world_.cycle - end_cycle >= options_.possession_cycles) kind = "kept";
  if (!kind) return false;
  possession_told_ = true;
  TraceEvent e = trace_.event(TraceEventKind::possession);
  e.kind = kind;
  e.x = world_.ball_position.x;
  e.y = world_.ball_position.y;
  trace_.emit(e);
  return true;
}

void Simulation::emit_header() {
  const FieldProfile& profile = world_.profile();
  TraceHeader h;
  set_field(h, profile);
  h.setplay = setplay_.name;
  h.setplay_id = setplay_.id;
  h.roles = world_.roles;
  h.seed = scenario_.seed;
  h.assignment = options_.assignment == Assignment::greedy ? "greedy" : "optimal";
  h.semantics = std::string(exec::semantics_of(options_.semantics).name);
  h.play_mode = std::string(play_mode_name(world_.play_mode));
  h.time_limit = scenario_.time_limit;
  trace_.emit(h);
}

PreviewSummary Simulation::run() {
  PreviewSummary& summary = progress_.summary;
  summary.roles = world_.roles;
  emit_header();
  start_if_possible();
  commands_.reserve(world_.agents.size());

  // With a strategy, play goes on under the formations after the setplay, to the time
  // limit; the summary stays the setplay's (its outcome, its end cycle).
  const bool play_on = formation_ && options_.play_on_after_end;
  std::uint32_t end_cycle = 0;
  while (!trace_.stopped()) {
    if (!progress_.ended) {
      const bool was_finishing = progress_.finishing;
      start_if_possible();  // fcportugal: once one of ours owns the ball
      executors_.run_cycle();
      if (was_finishing && !progress_.ended && follow_through_over()) progress_.ended = true;
      if (!progress_.ended && world_.cycle >= scenario_.time_limit) {
        progress_.ended = true;
        if (!progress_.finishing) {
          summary.outcome = Outcome::timeout;
          summary.reason = "the time limit of " + std::to_string(scenario_.time_limit) + " cycles passed";
        }
      }
      end_cycle = world_.cycle;
    }
    if (options_.frames)
      trace_.frame(world_, executors_.team_step(), executors_.team_lead(),
                   executors_.executor_of(executors_.team_lead()));
    const bool watching = progress_.ended && options_.possession_cycles > 0 && !watch_possession(end_cycle);
    if (progress_.ended && !watching && !(play_on && world_.cycle < scenario_.time_limit)) break;
    advance();
  }

  summary.cycles = play_on || options_.possession_cycles > 0 ? end_cycle : world_.cycle;
  summary.messages = trace_.messages();
  summary.stopped_by_sink = trace_.stopped();
  if (trace_.stopped() && !progress_.ended) {
    summary.outcome = Outcome::aborted;
    summary.reason = "the trace's reader went away";
  }
  if (!trace_.stopped()) trace_.emit(summary);
  return summary;
}

}  // namespace setplay::preview
