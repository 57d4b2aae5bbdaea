// The diagnostic codes (docs/diagnostics.md): one row per code, its severity and title.
// Every emitter names its code through diagnostic_code("E214"), which refuses at compile
// time a code that has no row; the docs test checks each row against its `### CODE —
// title` heading. A retired code keeps its row and is never emitted again.
#pragma once

#include <string_view>

#include "setplay/core/diagnostics.hpp"

namespace setplay {

struct DiagnosticCode {
  const char* code;
  Severity severity;  // E codes are errors, W codes warnings (a target may promote one)
  const char* title;
  bool retired = false;
};

inline constexpr DiagnosticCode kDiagnosticCodes[] = {
    {"E101", Severity::error, "unexpected character"},
    {"E102", Severity::error, "NUL byte"},
    {"E103", Severity::error, "invalid UTF-8"},
    {"E104", Severity::error, "input too large"},
    {"E105", Severity::error, "nesting too deep"},
    {"E106", Severity::error, "unclosed parenthesis at the end of the file"},
    {"E107", Severity::error, "`)` without a matching `(`"},
    {"E110", Severity::error, "expected something else here"},
    {"E111", Severity::error, "no setplay in the file"},
    {"E112", Severity::error, "unknown field"},
    {"E113", Severity::error, "field given twice"},
    {"E114", Severity::error, "not an unsigned integer"},
    {"E115", Severity::error, "not a number"},
    {"E116", Severity::error, "not a name"},
    {"E117", Severity::error, "unknown action"},
    {"E118", Severity::error, "unknown condition"},
    {"E119", Severity::error, "not a point or region"},
    {"E120", Severity::error, "not a player"},
    {"E121", Severity::error, "not `true` or `false`"},
    {"E122", Severity::error, "not a transition"},
    {"E123", Severity::error, "not a step"},
    {"E124", Severity::error, "not a directive"},
    {"E125", Severity::error, "not a parameter"},
    {"E126", Severity::error, "bad comparison"},
    {"E127", Severity::error, "missing or conflicting argument"},
    {"E199", Severity::error, "too many problems"},
    {"W199", Severity::warning, "too many warnings"},
    {"E198", Severity::error, "more findings not shown"},
    {"W198", Severity::warning, "more warnings not shown"},
    {"W101", Severity::warning, "unknown action kept as an extension"},
    {"W102", Severity::warning, "unknown condition kept as an extension"},
    {"W103", Severity::warning, "step id above 65535", true},
    {"W104", Severity::warning, "`:invertable`"},
    {"W105", Severity::warning, "`:directives` without `(list ...)`"},
    {"W106", Severity::warning, "space before the `)` closing a rec/triang point list"},
    {"E201", Severity::error, "role is not declared"},
    {"E202", Severity::error, "player declared twice"},
    {"W203", Severity::warning, "role name is a prefix of another role"},
    {"E204", Severity::error, "player number out of range"},
    {"W205", Severity::warning, "player number beyond the profile's team size"},
    {"E206", Severity::error, "an opponent takes part, leads, or is given a directive"},
    {"E210", Severity::error, "lead player is not a participant of its step"},
    {"W211", Severity::warning, "step without `:leadPlayer`"},
    {"E212", Severity::error, "no step 0"},
    {"E213", Severity::error, "step id defined twice"},
    {"E214", Severity::error, "nextStep to a step that does not exist"},
    {"W215", Severity::warning, "step cannot be reached from step 0"},
    {"W216", Severity::warning, "step has no transition"},
    {"W217", Severity::warning, "the setplay can never finish"},
    {"E218", Severity::error, "waitTime greater than a non-zero abortTime"},
    {"E219", Severity::error, "a player takes part in a step twice"},
    {"E220", Severity::error, "parameter is not declared"},
    {"E221", Severity::error, "parameter declared twice"},
    {"E222", Severity::error, "parameter used as the wrong type"},
    {"W223", Severity::warning, "point parameter used as a region"},
    {"W224", Severity::warning, "variable without a value and without a parameter"},
    {"E230", Severity::error, "unknown named region"},
    {"W231", Severity::warning, "SPlanner region alias"},
    {"E232", Severity::error, "unknown play mode"},
    {"E240", Severity::error, "rec without exactly two points"},
    {"E241", Severity::error, "triang without exactly three points"},
    {"E242", Severity::error, "arc radius_small larger than radius_large"},
    {"E243", Severity::error, "negative arc radius"},
    {"E244", Severity::error, "arc angle_span outside [-360, 360]"},
    {"W245", Severity::warning, "point outside the field"},
    {"W246", Severity::warning, "region without area"},
    {"E250", Severity::error, "ppos :min greater than :max"},
    {"E251", Severity::error, "`not` with other than one operand"},
    {"E252", Severity::error, "empty `and` / `or`"},
    {"E253", Severity::error, "unknown comparison subject"},
    {"W254", Severity::warning, "pass type not normal, fast or slow"},
    {"E255", Severity::error, "action or condition missing an argument"},
    {"W256", Severity::warning, "ppos :min larger than the players it lists"},
    {"W257", Severity::warning, "pass longer than the league's longest sensible pass"},
    {"E260", Severity::error, "unknown profile"},
    {"W261", Severity::warning, "setplay name used twice in one file"},
    {"W262", Severity::warning, "setplay id used twice in one file"},
    {"E263", Severity::error, "nested too deeply"},
    {"W270", Severity::warning, "step id above 65535"},
    {"W271", Severity::warning, "`clear`"},
    {"W301", Severity::warning, "point parameter (ptVar)"},
    {"W302", Severity::warning, "`attentionTo` with a list of objects"},
    {"W303", Severity::warning, "constant condition `(true)` / `(false)`"},
    {"W304", Severity::warning, "setplay without `:id`"},
    {"W305", Severity::warning, "`;` comment"},
    {"W306", Severity::warning, "role in step 0's condition"},
    {"W307", Severity::warning, "`(pt :player R)` in an action's region"},
    {"W308", Severity::warning, "another player's position tested beyond 20 m of the lead"},
    {"W309", Severity::warning, "a second player within 2 m of the ball in step 0"},
    {"W310", Severity::warning, "`canShoot` of a player outside their penalty box"},
    {"W311", Severity::warning, "step 0 without a play mode"},
    {"W312", Severity::warning, "invertible one-sided set piece without a ball test"},
    {"W313", Severity::warning, "setplays of different profiles in one file"},
    {"W314", Severity::warning, "step 0 in the opponents' play mode"},
    {"E399", Severity::error, "the export's own output would not load"},
};

// `code` if the table has it and it is not retired; otherwise no constant expression, so
// the emitter does not compile.
consteval const char* diagnostic_code(const char* code) {
  for (const DiagnosticCode& row : kDiagnosticCodes)
    if (std::string_view(row.code) == code && !row.retired) return row.code;
  throw "not a code of kDiagnosticCodes (setplay/core/diagnostic_codes.hpp)";
}

// The row of a code, or nullptr.
constexpr const DiagnosticCode* find_diagnostic_code(std::string_view code) {
  for (const DiagnosticCode& row : kDiagnosticCodes)
    if (row.code == code) return &row;
  return nullptr;
}

}  // namespace setplay
