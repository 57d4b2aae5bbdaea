// The preview engine's public face: run a setplay in a small simulated world and
// receive its trace line by line. No Box2D here; the physics stays inside libs/preview/.
// Semantics, scenario format and trace format: docs/preview.md.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "setplay/exec/executor.hpp"
#include "setplay/core/model.hpp"
#include "setplay/core/resolve.hpp"
#include "setplay/support/enum_names.hpp"
#include "setplay/support/result.hpp"
#include "setplay/team/strategy.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay::preview {

// ----------------------------------------------------------------------------- scenario
// helios: a defender as helios-base plays one (docs/preview.md, "Opponents"); the others
// are simple adversaries of the preview's own.
enum class OpponentBehaviour : std::uint8_t { static_, mark_nearest, press_ball, keeper, helios };
inline constexpr auto kBehaviourNames = enum_names<OpponentBehaviour>({{OpponentBehaviour::static_, "static"},
                                                                       {OpponentBehaviour::mark_nearest, "mark_nearest"},
                                                                       {OpponentBehaviour::press_ball, "press_ball"},
                                                                       {OpponentBehaviour::keeper, "keeper"},
                                                                       {OpponentBehaviour::helios, "helios"}});
static_assert(kBehaviourNames.in_order());
inline std::string_view behaviour_name(OpponentBehaviour behaviour) { return kBehaviourNames.name(behaviour); }

struct ScenarioPlayer {
  std::uint32_t number = 0;
  double x = 0, y = 0;  // metres, profile coordinates (x towards the opponent goal)
};

struct ScenarioOpponent {
  std::uint32_t number = 0;
  double x = 0, y = 0;
  OpponentBehaviour behaviour = OpponentBehaviour::static_;
  // Cycles before it starts its behaviour (static until then). Set by setplay eval's
  // variations (docs/eval.md); not a scenario file field.
  std::uint32_t reaction_cycles = 0;
};

// A value for a setplay parameter (core's setplay/core/resolve.hpp).
using setplay::ParameterValue;

// The simulated team channel (docs/preview.md, "Team messages"): each message reaches
// each team mate with probability 1 - loss, `delay_cycles` after it was sent; at most
// `per_cycle` messages a cycle go out (0: no limit), first sends before re-sends.
struct Comms {
  double loss = 0;
  std::uint32_t delay_cycles = 0;
  std::uint32_t per_cycle = 0;
};
// The league's defaults: rcss2d one message a cycle (thesis 4.6.3), msl no limit (CAMBADA's
// shared RTDB); no loss and no delay in either, so that a preview shows the setplay itself.
Comms default_comms(std::string_view profile);

struct KickNoise {
  double direction_deg_stddev = 0;   // Gaussian error added to every kick's direction
  double speed_fraction_stddev = 0;  // Gaussian relative error of every kick's speed
};

struct Scenario {
  std::string profile = "rcss2d";  // a field profile name (vocabulary.hpp)
  std::string play_mode;           // initial play mode; empty: play_on
  Vec2 ball;
  std::vector<ScenarioPlayer> our_players;
  std::vector<ScenarioOpponent> opponents;
  std::uint64_t seed = 1;
  KickNoise noise;
  std::uint32_t time_limit = 600;  // cycles of the profile; the run ends as timeout after it
  int our_goals = 0, opp_goals = 0;  // the score at the start (for goal_diff conditions)
  std::map<std::string, ParameterValue> parameters;  // by parameter name
  // Our keeper's number: never given a role unless the setplay names that player.
  std::optional<std::uint32_t> goalkeeper;
  std::optional<Comms> comms;  // none: default_comms(profile)
  // "strategy": a strategy file (docs/formations.md), as written: relative to the
  // scenario file. load_strategy reads it into `strategy`.
  std::string strategy_file;
  // With a strategy, our players outside the setplay and the opponents follow its
  // formations, and play goes on after the setplay to the time limit (docs/preview.md).
  // None: they hold their places or keep their behaviours, as before.
  std::shared_ptr<const team::Strategy> strategy;
};

// Reads the scenario's `strategy_file` (relative to the folder of `scenario_path`; "-" or
// "" for a scenario from stdin: the working folder), decodes it against core's profiles
// and checks that it is for the scenario's profile. Nothing to do without a file. A
// Failure is at "/strategy" (unreadable, another profile) or, when the file does not
// decode, at the file with the field's pointer in the message: describe() prints either.
Result<void> load_strategy(Scenario& scenario, const std::string& scenario_path);
// A strategy's text decoded against core's profile table (the server's and editors' way).
Result<team::Strategy> decode_strategy_text(std::string_view json_text);
// The profile's default strategy, compiled into the program from setplays/
// (msl: cambada_2008, rcss2d: rcss2d_442).
std::shared_ptr<const team::Strategy> default_strategy(std::string_view profile);

// Strict: an unknown field, a wrong type or a bad value is a Failure whose `where` is the
// field's JSON Pointer ("/opponents/1/behaviour", message "expected one of static,
// mark_nearest, press_ball, keeper"); describe() (setplay/core/json.hpp) joins the two.
// Fields left out keep the defaults above.
Result<Scenario> parse_scenario(std::string_view json_text);
// The same from JSON already parsed (the server's request body), without a dump and re-parse.
Result<Scenario> decode_scenario(const nlohmann::json& scenario);
std::string scenario_to_json(const Scenario& scenario);  // parse_scenario reads it back

// Our players at the step-0 positions, the ball at the lead player, the play mode that
// step 0's condition asks for, no opponents, and the profile's default strategy (none for
// a profile without one).
Scenario default_scenario(const Setplay& setplay, const FieldProfile& profile);

// ----------------------------------------------------------------------------- running
using Assignment = exec::Assignment;  // optimal (Hungarian method) or greedy (CAMBADA)

struct PreviewOptions {
  std::string profile_override;        // non-empty: replaces Scenario::profile
  std::optional<std::uint64_t> seed;   // replaces Scenario::seed
  Assignment assignment = Assignment::optimal;
  std::optional<std::uint32_t> time_limit;  // replaces Scenario::time_limit
  bool frames = true;                  // false: events and summary only (faster)
  bool lines = true;                   // false: records reach a record sink unencoded (empty line)
  // With a strategy: after the setplay ends, play goes on under the formations to the
  // time limit (false: the run stops with the setplay, as without a strategy).
  bool play_on_after_end = true;
  // How the robots judge the world and who starts (setplay::exec's semantics.hpp,
  // docs/preview.md "Two semantics").
  exec::SemanticsKind semantics = exec::SemanticsKind::thesis;
  // Run the setplay's mirrored copy (`S-<id>`): setplay eval's candidate, given mirrored.
  bool inverted = false;
  // Above 0: after the setplay ends the run goes on (strategy or not) until what came of
  // it is known, and a `possession` event says it: `lost` once an opponent owns the ball
  // or a restart is theirs, `kept` after this many cycles without either (a shot still
  // on its way is watched to its end first). setplay eval's result (docs/eval.md).
  std::uint32_t possession_cycles = 0;
};

enum class Outcome : std::uint8_t {
  finished,  // a `finish` transition fired
  aborted,   // abortCond, an abortTime, an `abort` transition, or the sink stopped the run
  timeout,   // the time limit passed first
  error      // the setplay or scenario cannot be run (no steps, unknown profile, ...)
};
inline constexpr auto kOutcomeNames = enum_names<Outcome>(
    {{Outcome::finished, "finished"}, {Outcome::aborted, "aborted"}, {Outcome::timeout, "timeout"}, {Outcome::error, "error"}});
static_assert(kOutcomeNames.in_order());
inline std::string_view outcome_name(Outcome outcome) { return kOutcomeNames.name(outcome); }

struct PreviewSummary {
  Outcome outcome = Outcome::error;
  std::string reason;                     // why it ended, for people
  std::uint32_t cycles = 0;               // cycles simulated
  std::vector<std::uint32_t> steps_visited;  // step ids in the order they were entered
  std::vector<std::pair<std::string, std::uint32_t>> roles;  // role -> our player number
  std::vector<std::string> messages;      // team messages, e.g. "S0 10 7 11", "0 1", "1 -1"
  bool stopped_by_sink = false;           // the sink returned false
};

// ----------------------------------------------------------------------------- the trace
// The trace's records as types (docs/preview.md, "The trace"), with one encoder and one
// decoder: the engine, the server's SSE stream, `setplay preview --format summary` and
// `setplay render --trace` all go through them.

// One robot's belief: the step it believes entered, the step it awaits, its lead, role
// and phase (setplay::exec's).
struct TraceBelief {
  std::optional<std::uint32_t> step, awaited;
  std::uint32_t lead = 0;
  std::string role;
  std::string phase;  // outside | waiting | running | finished | aborted
  bool operator==(const TraceBelief&) const = default;
};

struct TraceHeader {
  std::string profile, setplay;
  std::optional<std::uint32_t> setplay_id;
  std::vector<std::pair<std::string, std::uint32_t>> roles;  // role -> our number
  double length = 0, width = 0, goal_width = 0;
  double cycle_seconds = 0, player_radius = 0, ball_radius = 0;
  std::uint64_t seed = 0;
  std::string assignment;  // optimal | greedy
  std::string semantics = "thesis";  // thesis | fcportugal (an older trace has none: thesis)
  std::string play_mode;
  std::uint32_t time_limit = 0;
  // Who made the trace: this engine, or a real game turned into the same records
  // (rcssserver: `setplay preview --engine rcssserver`, docs/rcss.md). Written only when
  // not "preview", so a preview trace reads as it always did.
  std::string engine = "preview";
  std::optional<std::uint64_t> trial;  // a real trial's number in its evaluation
};

// The header's field: the profile's name, size, cycle and radii.
void set_field(TraceHeader& header, const FieldProfile& profile);

struct TracePlayer {
  Team team = Team::our;
  std::uint32_t number = 0;
  std::string role;            // our participants only
  Vec2 position;
  double heading_deg = 0;      // counter-clockwise from +x
  std::optional<TraceBelief> belief;  // robots of ours that follow the setplay
  // Under a strategy (docs/formations.md): the robot's own open-play or set-piece role
  // (goalie, striker, supporter, backupStriker; toucher ... for setplay roles), its
  // positioning and target, and the behaviour it runs (move, moveToAbs, dribble, kick,
  // catchBall, goalieDefend, setplay). Empty without a strategy.
  std::string team_role, positioning, behaviour;
  std::optional<Vec2> target;
};

// The truth of one condition node that the lead player's executor evaluated in a frame's
// cycle (docs/preview.md, "The trace"), addressed by its path in the setplay: `abortCond`,
// `step1` (step 1's own condition, while step 1 is awaited), `step0.t2` (the condition of
// transition 2 of step 0); `.k` appended: the k-th operand of that and/or/not node.
struct TraceTruth {
  std::string path;
  bool value = false;
  bool operator==(const TraceTruth&) const = default;
};
// The truths of an executor's evaluations (Executor::evaluated()), every node of each
// tree, put into `out` sorted by path (the order a JSON object decodes in).
void condition_truths(const std::vector<exec::EvaluatedCondition>& evaluated, std::vector<TraceTruth>& out);

struct TraceFrame {
  std::uint32_t cycle = 0;
  Vec2 ball, ball_velocity;    // m, m/s
  std::vector<TracePlayer> players;
  std::optional<std::uint32_t> step;  // the team's step (none before step 0)
  std::uint32_t lead = 0;
  std::string play_mode;
  std::vector<TraceTruth> conditions;  // sorted by path; none: nothing evaluated (or an older trace)
};

// An event: `event` names its kind; the fields that kind has are set (docs/preview.md).
// Every event a trace holds, the preview's and a real trial's (docs/preview.md, "The
// trace"), written by its name in one table (trace_event_name): the emitters, the decoder,
// the CLI's log and GET /api/profiles' "traceEvents" read it.
enum class TraceEventKind : std::uint8_t {
  message, message_lost, message_heard, message_resent, belief,   // the team channel
  step_entered, transition_fired, abort,                          // the step machine
  unsupported_condition, unsupported_action, no_receiver, nothing_to_mark, htype,  // notes
  pass, shot, clear, kick, shot_ended, ball_lost, possession, tackle,  // the ball
  goal, ball_out, play_mode, offside,                             // the referee
  role_changed, set_piece_role,                                   // under a strategy
  started, finished, aborted, not_started,                        // a real trial's players
};
std::string_view trace_event_name(TraceEventKind kind);
std::optional<TraceEventKind> parse_trace_event(std::string_view name);
std::span<const std::string_view> trace_event_names();  // in the enum's order
// A robot's own hearing, belief or re-send: per robot and per cycle, the trace's detail,
// which the team's story leaves out (the CLI's and the terminal's logs, the browser's
// timeline; /api/profiles exports it).
constexpr bool is_robot_detail(TraceEventKind kind) {
  return kind == TraceEventKind::message_heard || kind == TraceEventKind::message_resent ||
         kind == TraceEventKind::belief;
}

struct TraceEvent {
  std::uint32_t cycle = 0;
  TraceEventKind event = TraceEventKind::message;
  std::optional<std::string> text, kind, target, reason, play_mode, team, action, ignored;
  std::optional<std::uint32_t> sender, step, next_step, lead, player, to, from;
  std::optional<double> speed, x, y, value;
  std::optional<int> our_goals, opp_goals;
  std::optional<exec::ConditionReport> condition;  // transition_fired (none: null)
  std::optional<std::string> condition_name;       // unsupported_condition
  std::optional<TraceBelief> belief;               // belief
};

// The last record is the summary (PreviewSummary above).
using TraceRecord = std::variant<TraceHeader, TraceFrame, TraceEvent, PreviewSummary>;
std::string_view trace_record_type(const TraceRecord& record);  // "header", "frame", "event", "summary"
std::string encode_trace_record(const TraceRecord& record);     // one JSON object, no newline
// The record of one trace line; for anything else a Failure whose message names the field.
Result<TraceRecord> decode_trace_record(std::string_view json_line);

// Each trace line (one JSON object, no newline) goes to `sink` as soon as it is made;
// a sink returning false stops the run (the summary line is then not sent).
using TraceSink = std::function<bool(const std::string& json_line)>;

PreviewSummary run_preview(const Setplay& setplay, const Scenario& scenario,
                           const PreviewOptions& options, const TraceSink& sink);

// The same run, each record given as its type and its encoded line.
using TraceRecordSink = std::function<bool(const TraceRecord& record, const std::string& json_line)>;
PreviewSummary run_preview_records(const Setplay& setplay, const Scenario& scenario,
                                   const PreviewOptions& options, const TraceRecordSink& sink);

}  // namespace setplay::preview
