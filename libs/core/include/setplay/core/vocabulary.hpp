// The language's vocabularies, each written once: play modes, action and condition
// shapes, field profiles with the geometry of every named region and the league's
// physical constants. Parser, validator, printer, JSON, the preview engine and (through
// GET /api/profiles) the browser all read these tables; nobody keeps a copy.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <span>
#include <string_view>
#include <vector>

#include "setplay/core/model.hpp"
#include "setplay/support/enum_names.hpp"

namespace setplay {

// ------------------------------------------------------------------------ play modes
// The rcss coach-language play modes, in the order the 2D simulator lists them. The text
// and the files write their names; the preview's world holds the enum.
enum class PlayMode : std::uint8_t {
  bko, time_over, play_on,
  ko_our, ko_our_after, ko_opp, ko_opp_after,
  ki_our, ki_our_after, ki_opp, ki_opp_after,
  fk_our, fk_our_after, fk_opp, fk_opp_after,
  ifk_our, ifk_our_after, ifk_opp, ifk_opp_after,
  ck_our, ck_our_after, ck_opp, ck_opp_after,
  gk_our, gk_our_after, gk_opp, gk_opp_after,
  gc_our, gc_opp, ag_our, ag_opp,
};
std::string_view play_mode_name(PlayMode mode);
std::optional<PlayMode> parse_play_mode(std::string_view name);
std::span<const std::string_view> play_modes();  // the names, in the enum's order
bool is_play_mode(std::string_view name);

// Whose a play mode is and whether its kick has been taken: read from the table, where
// each layer used to test the name's letters.
enum class ModeSide : std::uint8_t { none, our, opp };  // none: bko, time_over, play_on
struct PlayModeInfo {
  std::string_view name;
  ModeSide side = ModeSide::none;
  bool after = false;  // ko_our_after, ...: the kick has been taken
};
PlayModeInfo play_mode_info(PlayMode mode);
// A name not in the table (rcssserver's own, "") is nobody's.
PlayModeInfo play_mode_info(std::string_view name);
// Ours or theirs before its kick: ck_our, gc_opp, ... (not ko_our_after).
inline bool is_restart_of(PlayMode mode, ModeSide side) {
  const PlayModeInfo info = play_mode_info(mode);
  return info.side == side && !info.after;
}
inline bool is_restart_of(std::string_view mode, ModeSide side) {
  const PlayModeInfo info = play_mode_info(mode);
  return info.side == side && !info.after;
}

// ----------------------------------------------------------------------------- shapes
// What an argument's value is, so that a form knows which control to show.
enum class ArgumentValue : std::uint8_t {
  players, region, count, word, play_mode, conditions, condition, comparison,
  number, objects, actions,
};
inline constexpr auto kArgumentValueNames = enum_names<ArgumentValue>(
    {{ArgumentValue::players, "players"}, {ArgumentValue::region, "region"}, {ArgumentValue::count, "count"},
     {ArgumentValue::word, "word"}, {ArgumentValue::play_mode, "playMode"}, {ArgumentValue::conditions, "conditions"},
     {ArgumentValue::condition, "condition"}, {ArgumentValue::comparison, "comparison"},
     {ArgumentValue::number, "number"}, {ArgumentValue::objects, "objects"}, {ArgumentValue::actions, "actions"}});
static_assert(kArgumentValueNames.in_order());
inline std::string_view argument_value_name(ArgumentValue value) { return kArgumentValueNames.name(value); }

// One argument an action or a condition takes: how the text writes it, where the JSON form
// keeps it and which model field it fills (the enums below list them).
template <class Argument>
struct ArgumentInfo {
  Argument argument;
  std::string_view name;         // API name: region players ... toPlayers toRegion ...
  std::string_view keyword;      // text `:keyword` without the colon; empty: positional
  std::string_view json_key;     // a comparison's: "subject" (with "op" and "value")
  ArgumentValue value;
  std::string_view placeholder;  // in summaries: R L T N PLAY_MODE C ...
  // In messages: a keyword one's is what the parser says it read ("after the region"); a
  // positional one's is what a missing-argument message asks for ("a number").
  std::string_view what;
};

// One argument of a shape. `either`: at most one of a shape's `either` arguments is given,
// and exactly one when they are required (bto takes :region or :players; an extension
// :players or :region or neither). A required list (seq's actions) may still be written
// empty: the validator, not the syntax, asks for one.
template <class Argument>
struct ShapeParameter {
  Argument argument;
  bool required;
  bool either = false;
};

// One argument an action takes: how the text writes it, where the JSON form keeps it and
// which model field it fills. Parser, JSON decoder, validator, the test generator and
// (through GET /api/profiles) the browser's action forms read these rows. The order is the
// order the parser lists keywords in its messages.
enum class ActionArgument : std::uint8_t {
  region,   // :region R        -> Action::region   JSON "region"
  players,  // :players L       -> Action::players  JSON "players"
  type,     // :type T          -> Action::type     JSON "type"
  objects,  // :object O        -> Action::objects  JSON "objects"
  y,        // :y D             -> Action::value    JSON "value"
  value,    // N (no keyword)   -> Action::value    JSON "value"
  actions,  // A A ... (no keyword) -> Action::actions JSON "actions"
};
inline constexpr std::size_t kActionArgumentCount = 7;

using ActionArgumentInfo = ArgumentInfo<ActionArgument>;
std::span<const ActionArgumentInfo> action_arguments();  // in enum order
const ActionArgumentInfo& action_argument(ActionArgument argument);

using ActionParameter = ShapeParameter<ActionArgument>;

struct ActionShape {
  ActionKind kind;
  std::string_view name;
  std::array<ActionParameter, 3> slots;  // the first `count`, in the order summaries list them
  std::uint8_t count;
  bool with_ball;  // performed by the ball owner (pass, shot, dribble, ...): it kicks

  std::span<const ActionParameter> arguments() const { return {slots.data(), count}; }
  const ActionParameter* find(ActionArgument argument) const {
    for (const ActionParameter& p : arguments())
      if (p.argument == argument) return &p;
    return nullptr;
  }
  bool takes(ActionArgument argument) const { return find(argument) != nullptr; }
};
std::span<const ActionShape> action_shapes();  // every known action, extension excluded
const ActionShape* find_action(std::string_view name);
const ActionShape& action_shape(ActionKind kind);  // extension: the shape it may take
std::string action_summary(const ActionShape& shape);  // ":region R | :players L [:type T]"
bool has_argument(const Action& action, ActionArgument argument);

// One argument a condition takes: how the text writes it, where the JSON form keeps it
// and which model field it fills. Parser, JSON decoder, printer, validator and (through
// GET /api/profiles) the browser's condition forms read these rows.
enum class ConditionArgument : std::uint8_t {
  players,     // :players L                 -> Condition::players     JSON "players"
  from,        // :from L                    -> Condition::players     JSON "players"
  to_players,  // :to L                      -> Condition::to_players  JSON "to"
  to_region,   // :to R                      -> Condition::region      JSON "region"
  region,      // :region R                  -> Condition::region      JSON "region"
  min,         // :min N                     -> Condition::min         JSON "min"
  max,         // :max N                     -> Condition::max         JSON "max"
  type,        // :type T                    -> Condition::type        JSON "type"
  play_mode,   // PLAY_MODE (no keyword)     -> Condition::play_mode   JSON "playMode"
  operands,    // C C ... (no keyword)       -> Condition::operands    JSON "operands"
  operand,     // C, exactly one             -> Condition::operands    JSON "operands"
  comparison,  // SUBJECT OP N, as the head  -> subject, op, operand   JSON "subject" "op" "value"
};
inline constexpr std::size_t kConditionArgumentCount = 12;


using ConditionArgumentInfo = ArgumentInfo<ConditionArgument>;
std::span<const ConditionArgumentInfo> condition_arguments();  // in enum order
const ConditionArgumentInfo& condition_argument(ConditionArgument argument);

using ConditionParameter = ShapeParameter<ConditionArgument>;

struct ConditionShape {
  ConditionKind kind;
  std::string_view name;  // the text head; for compare: empty (the head is the subject)
  std::array<ConditionParameter, 4> slots;  // the first `count`, in printing order
  std::uint8_t count;

  std::span<const ConditionParameter> arguments() const { return {slots.data(), count}; }
  const ConditionParameter* find(ConditionArgument argument) const {
    for (const ConditionParameter& p : arguments())
      if (p.argument == argument) return &p;
    return nullptr;
  }
  bool takes(ConditionArgument argument) const { return find(argument) != nullptr; }
  std::string_view json_name() const { return name.empty() ? std::string_view("compare") : name; }
};
std::span<const ConditionShape> condition_shapes();  // every known condition, extension excluded
const ConditionShape* find_condition(std::string_view name);  // a text head; subjects find compare
const ConditionShape* find_condition_json(std::string_view cond);  // a JSON "cond" value
const ConditionShape& condition_shape(ConditionKind kind);  // extension: its optional fields
std::string condition_summary(const ConditionShape& shape);  // ":players L [:min N] ... :region R"
// Whether the node carries the argument (comparison: always, for a compare).
bool has_argument(const Condition& condition, ConditionArgument argument);

std::span<const std::string_view> compare_subjects();  // time our_goals opp_goals goal_diff
std::span<const std::string_view> compare_ops();       // "<", "<=", "==", "!=", ">=", ">"
std::string_view compare_op_text(CompareOp op);
std::optional<CompareOp> parse_compare_op(std::string_view text);

std::span<const std::string_view> pass_types();  // normal fast slow
inline constexpr auto kParamTypeNames = enum_names<ParamType>({{ParamType::integer, "integer"},
                                                              {ParamType::decimal, "decimal"},
                                                              {ParamType::region, "region"},
                                                              {ParamType::point, "point"}});
static_assert(kParamTypeNames.in_order());
inline std::string_view param_type_name(ParamType type) { return kParamTypeNames.name(type); }

// --------------------------------------------------------------------- field profiles
struct Vec2 {
  double x = 0, y = 0;
  bool operator==(const Vec2&) const = default;
};

// The geometry of a named region: a convex polygon in metres (rectangles have 4
// corners, slices 3), in the profile's coordinates: x towards the opponent goal.
struct NamedRegionGeometry {
  std::string_view name;
  std::vector<Vec2> polygon;
  bool outside = false;  // `outside`: the complement of the field
};

// Names some files use for which another name is the right one (SPlanner's
// opp_penalty_box is the library's their_penalty_box).
struct RegionAlias {
  std::string_view alias;
  std::string_view canonical;
};

// A league: field size, named regions, and the physics the preview engine simulates.
struct FieldProfile {
  std::string_view name;         // rcss2d, msl
  std::string_view description;
  double length = 0, width = 0;  // metres, x in [-length/2, length/2]
  double goal_width = 0, penalty_area_length = 0, penalty_area_width = 0;
  double goal_area_length = 0, goal_area_width = 0, center_circle_radius = 0;
  double cycle_seconds = 0;       // one simulation cycle (waitTime, abortTime count these)
  double player_speed_max = 0;    // m/s
  double player_radius = 0;       // m
  // How fast a player changes its velocity in a cycle: player_accel_max·cycle (m/s) plus
  // the share (1 - player_decay) of its speed that it sheds on its own (rcss: a full dash,
  // and the 0.4 a cycle its speed keeps). 0: at once (msl, not measured).
  double player_accel_max = 0;    // m/s²
  double player_decay = 0;
  // Their keeper takes a passing ball this far from its centre inside its penalty area
  // (rcss: the catchable area, 1.2 m by 1.0 m, reaches sqrt(1.2² + 0.5²)); 0: its
  // kickable distance.
  double keeper_catch_distance = 0;  // m
  bool offside = false;  // the referee calls offside (rcss2d: rcssserver's rule; msl has none)
  // A kick is seen this many cycles late by every player (rcss2d: the ball's new velocity
  // takes two sightings), and a player turns this many cycles before it runs to the ball
  // it was passed (rcss2d: a turn is a cycle's command). 0: at once (msl, not measured).
  int kick_seen_after_cycles = 0;
  int turn_cycles = 0;
  double ball_speed_max = 0;      // m/s
  double ball_decay = 0;          // speed factor per cycle
  double ball_radius = 0;         // m
  double kickable_distance = 0;   // m from the player's centre to the ball's
  double max_pass_distance = 0;   // m
  // The speed a pass still has at its receiver, by bto's :type (m/s): the kick's speed is
  // worked out from it and the decay. The preview's passes, the lane tests and our
  // helios-base player's kicks all take it from here.
  double pass_arrival_slow = 0, pass_arrival_normal = 0, pass_arrival_fast = 0;
  int players_per_team = 11;
  std::vector<NamedRegionGeometry> named_regions;
  std::vector<RegionAlias> aliases;
};

std::span<const FieldProfile> field_profiles();
// Their names in table order, and the same joined by ", " for messages.
std::span<const std::string_view> profile_names();
const std::string& profile_names_text();
const FieldProfile* find_profile(std::string_view name);
const FieldProfile& default_profile();  // rcss2d
const NamedRegionGeometry* find_named_region(const FieldProfile& profile, std::string_view name);

}  // namespace setplay
