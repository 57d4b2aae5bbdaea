// One robot's execution of a setplay (thesis sections 4.2-4.5): its belief of the
// team's step and lead, its role, and its directives, kept in step with the team only
// through the team messages. Rules and API: docs/engine.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/exec/messages.hpp"
#include "setplay/support/enum_names.hpp"
#include "setplay/exec/semantics.hpp"
#include "setplay/exec/world.hpp"
#include "setplay/core/model.hpp"
#include "setplay/support/result.hpp"

namespace setplay::exec {

// ----------------------------------------------------------------------------- channel
struct Heard {
  std::string text;
  std::uint32_t sender = 0;
};

// One robot's end of the team's message channel: one-way broadcasts that may be
// delayed, reordered, duplicated or lost. The executor sends only the thesis forms.
class TeamChannel {
 public:
  virtual ~TeamChannel() = default;
  virtual void send(std::string_view text) = 0;  // to every team mate
  virtual std::optional<Heard> receive() = 0;    // the next message heard, if any
};

// ----------------------------------------------------------------------------- participants
// (Assignment, SelectionOptions and Start are in semantics.hpp.)
// Every role the setplay uses: declared ones first (in :players order), then those only
// named in steps' participants and lead players.
std::vector<std::string> setplay_roles(const Setplay& setplay);

// The initiator's choice of participants (docs/preview.md, "Participants"): explicit
// players bind directly, roles go by distance to their step-0 positions. Our players are
// the world's, in its order. A Failure saying why when the setplay cannot be staffed.
Result<RoleTable> select_participants(const Setplay& setplay, const WorldView& world,
                                      const SelectionOptions& options);

// Who starts the setplay now, each with its staffing, as `semantics` has it: thesis,
// step 0's lead player (else the first role's) with select_participants' staffing;
// fcportugal, every ball owner of ours, each with its own (docs/preview.md, "Two
// semantics"). Empty: nobody may start yet.
Result<std::vector<Start>> starts(const Setplay& setplay, const WorldView& world, const SelectionOptions& options,
                                  const Semantics& semantics);
// The thesis' staffing and its starter (the row of `thesis`).
Result<std::vector<Start>> thesis_starts(const Setplay& setplay, const WorldView& world,
                                         const SelectionOptions& options);
// The library's: the lead role to the starter, the others in order to the nearest team
// mate it knows (never the goalie), else to player 1 (the row of `fcportugal`).
RoleTable fcportugal_staffing(const Setplay& setplay, const WorldView& world, std::uint32_t starter,
                              const SelectionOptions& options, double sight);

// The S message of a staffing, and back (nullopt: it does not fit the setplay).
TeamMessage start_message(const Setplay& setplay, const RoleTable& roles);
std::optional<RoleTable> roles_from_start(const Setplay& setplay, const TeamMessage& start);

// ----------------------------------------------------------------------------- executor
enum class Phase : std::uint8_t {
  outside,   // no S message heard: no setplay
  waiting,   // S heard, step 0 not entered yet
  running,   // in a step (maybe awaiting the next)
  finished,  // a finish transition fired (or was heard of)
  aborted    // abortCond, abortTime, an abort transition, or the lead's `<step> -1`
};
inline constexpr auto kPhaseNames = enum_names<Phase>({{Phase::outside, "outside"}, {Phase::waiting, "waiting"},
                                                      {Phase::running, "running"}, {Phase::finished, "finished"},
                                                      {Phase::aborted, "aborted"}});
static_assert(kPhaseNames.in_order());
inline std::string_view phase_name(Phase phase) { return kPhaseNames.name(phase); }

// Why a robot's setplay ended, for statistics (setplay eval) and the trace's `abort` event.
enum class EndCause : std::uint8_t {
  none,              // not ended
  finished,          // a finish transition fired (or was heard of)
  abort_condition,   // the setplay's abortCond held
  abort_time,        // the step outlived its abortTime
  abort_transition,  // the lead took an abort transition
  lead_ended,        // the lead's `<step> -1` was heard and the robot judged it an abort
  missing_step,      // a nextStep names a step the setplay does not have
  agent_crash        // the robot dereferenced a team mate's position it does not know
                     // (fcportugal semantics: the library segfaults, the robot stops)
};
inline constexpr auto kEndCauseNames = enum_names<EndCause>({{EndCause::none, "none"},
                                                            {EndCause::finished, "finished"},
                                                            {EndCause::abort_condition, "abortCond"},
                                                            {EndCause::abort_time, "abortTime"},
                                                            {EndCause::abort_transition, "abortTransition"},
                                                            {EndCause::lead_ended, "leadEnded"},
                                                            {EndCause::missing_step, "missingStep"},
                                                            {EndCause::agent_crash, "agentCrash"}});
static_assert(kEndCauseNames.in_order());
inline std::string_view end_cause_name(EndCause cause) { return kEndCauseNames.name(cause); }

// What the robot must do now.
struct Directives {
  std::vector<Action> actions;    // a `do`: carry them out in order
  std::vector<Action> forbidden;  // a `dont`: these kinds not, until the next step
  std::uint64_t actions_serial = 0;    // changes whenever `actions` are given anew
  std::uint64_t forbidden_serial = 0;  // changes whenever `forbidden` changes
};

// What happened inside an update, for a trace or a log.
struct ExecEvent {
  enum class Kind : std::uint8_t {
    sent,              // text (a first send)
    resent,            // text (the re-send rule)
    heard,             // text, sender: changed this robot's belief
    ignored,           // text, sender, reason: duplicate, stale, other setplay, not a message
    step_entered,      // step, lead
    transition_fired,  // step, transition, next, report (if the transition has a condition)
    finished,          // step, reason
    aborted,           // reason; `leads`: this robot was the lead and ended the setplay
    unsupported_condition  // text: the condition's name
  } kind = Kind::sent;
  std::uint32_t step = 0, next = 0, lead = 0, sender = 0;
  TransitionKind transition = TransitionKind::next_step;
  EndCause cause = EndCause::none;  // finished, aborted
  bool leads = false;
  std::string text, reason;
  std::optional<ConditionReport> report;
};

// A condition this robot evaluated by the rules of its last `update` (abortCond, the
// awaited step's condition, the current step's transitions), with the value of every
// node of its tree: why a step was or was not entered, why a transition did not fire.
struct EvaluatedCondition {
  enum class Source : std::uint8_t {
    abort_condition,  // the setplay's abortCond
    step_condition,   // the condition of `step`, the step awaited
    transition        // the condition of transition `transition` of `step`, the current step
  } source = Source::abort_condition;
  std::uint32_t step = 0;
  std::uint32_t transition = 0;  // index in the step's :transitions
  ConditionReport report;        // and/or/not evaluate every operand here
};

struct ExecutorOptions {
  // Re-sends of an unacknowledged message: the first `resend_every` cycles after the send,
  // then twice as far apart each time, at most `resend_at_most` cycles apart.
  std::uint32_t resend_every = 1;
  std::uint32_t resend_at_most = 8;
  std::uint32_t end_resends = 10;  // how often `<step> -1` is re-sent
  // Also report copies of what the robot already knows (re-sends, duplicates, late
  // messages) as `ignored` events; off, only odd messages are reported.
  bool report_copies = false;
  // Keep every condition the rules evaluate, with its sub-conditions (evaluated()); off,
  // and/or stop at the first operand that decides, as a team's agent wants.
  bool record_conditions = false;
  // How this robot judges its world (semantics.hpp).
  SemanticsKind semantics = SemanticsKind::thesis;
  // This executor runs the setplay's mirrored copy: it starts with `S-<id>` and follows
  // only that.
  bool inverted = false;
};

class Executor {
 public:
  // `number` 0 is a coach: it can start and lead, but is no player.
  Executor(const Setplay& setplay, std::uint32_t number, TeamChannel& channel, ExecutorOptions options = {});

  // The initiator: takes the staffing (select_participants) and sends `S<id> <players>`.
  void start(const RoleTable& roles, const WorldView& world);
  // Reads the channel only (a host that delivers messages sent in the same cycle).
  void listen(const WorldView& world);
  // One cycle: reads the channel, then the rules: abortCond, step entry, abortTime,
  // the lead's transition, the re-send rule.
  void update(const WorldView& world);

  std::uint32_t number() const { return number_; }
  Phase phase() const { return phase_; }
  bool active() const { return phase_ == Phase::waiting || phase_ == Phase::running; }
  std::optional<std::uint32_t> step() const;  // the step believed entered
  std::optional<std::uint32_t> awaited() const { return awaited_; }
  std::uint32_t lead() const { return lead_; }
  bool leads() const { return active() && lead_ == number_; }
  const std::string& role() const { return role_; }  // empty: not a participant
  const RoleTable& roles() const { return roles_; }
  std::size_t steps_entered() const { return visited_.size(); }
  const std::string& end_reason() const { return end_reason_; }
  EndCause end_cause() const { return end_cause_; }
  bool crashed() const { return end_cause_ == EndCause::agent_crash; }  // stopped for good
  const Directives& directives() const { return directives_; }
  // Where to stand while no directive says otherwise: this robot's `at` in the awaited
  // step, else in the current one; nullptr if neither places it.
  const Region* place() const;

  // The events since the last call, oldest first.
  std::vector<ExecEvent> take_events();
  // The conditions the rules of the last `update` evaluated, in the order they were
  // evaluated (with ExecutorOptions::record_conditions; else empty). Messages heard are
  // judged on conditions too; those evaluations are not listed.
  const std::vector<EvaluatedCondition>& evaluated() const { return evaluated_; }

 private:
  void drain(const WorldView& world);
  void handle(const Heard& heard, const WorldView& world);
  void enter(std::uint32_t id, const WorldView& world);
  void fire(const Transition& transition, ConditionReport report, const WorldView& world);
  void follow(const Transition* transition, const WorldView& world);  // a transition heard of
  void apply_directives(const std::vector<Directive>& directives, const Situation& situation);
  void end(Phase phase, EndCause cause, std::string reason, const WorldView& world);
  void record_end(Phase phase, EndCause cause, std::string reason, bool leading);
  void clear_directives();
  void crash(std::string reason);
  void check_directive_places(const WorldView& world);
  Situation situation(const WorldView& world) const;
  void send(const TeamMessage& message, std::uint32_t now);
  void resend_if_due(std::uint32_t now);
  const Transition* heard_transition(std::uint32_t from, std::uint32_t next, const WorldView& world);
  bool evaluate(const Condition& condition, const WorldView& world, ConditionReport* report = nullptr);
  // A rule's evaluation: recorded in evaluated_ when the options ask for it.
  bool evaluate_rule(const Condition& condition, const WorldView& world, EvaluatedCondition::Source source,
                     std::uint32_t step, std::uint32_t transition = 0);
  void ignore(const Heard& heard, std::string reason, bool copy = false);

  const Setplay& setplay_;
  std::uint32_t number_;
  TeamChannel& channel_;
  ExecutorOptions options_;
  const Semantics& semantics_;

  Phase phase_ = Phase::outside;
  RoleTable roles_;
  std::string role_;
  const Step* current_ = nullptr;
  std::optional<std::uint32_t> awaited_;
  std::uint32_t entered_at_ = 0;
  std::uint32_t lead_ = 0;
  std::vector<std::uint32_t> visited_;
  std::string end_reason_;
  EndCause end_cause_ = EndCause::none;
  Directives directives_;

  // The re-send rule: the last message sent, until acknowledged.
  std::optional<TeamMessage> last_sent_;
  std::uint32_t last_sent_at_ = 0;
  std::uint32_t resend_gap_ = 1;  // cycles until the next re-send
  std::uint32_t end_resends_left_ = 0;

  std::vector<ExecEvent> events_;
  std::vector<EvaluatedCondition> evaluated_;  // the last update's (record_conditions)
  std::vector<std::string> unsupported_;  // extension conditions reported once each
};

}  // namespace setplay::exec
