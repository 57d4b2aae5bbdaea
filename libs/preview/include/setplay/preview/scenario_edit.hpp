// Edits of a preview scenario's JSON text (docs/preview.md), the scenario side of the edit
// engine (libs/core/include/setplay/core/edit.hpp): the browser's dragged ball and opponents are
// commands whose result is one text patch. Only the changed numbers are rewritten; every
// other byte of the text (its layout, the fields this code does not know) stays. Undo is
// the inverse patch. Errors are values (a Failure).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "setplay/preview/preview.hpp"
#include "setplay/core/edit.hpp"

namespace setplay::preview {

// Puts the ball at (x, y), metres.
struct MoveScenarioBall {
  double x = 0, y = 0;
};
// Puts opponent `index` (its position in "opponents", 0-based) at (x, y).
struct MoveScenarioOpponent {
  std::uint32_t index = 0;
  double x = 0, y = 0;
};
// Appends an opponent at (x, y) with the next free number and `behaviour`.
struct AddScenarioOpponent {
  double x = 0, y = 0;
  OpponentBehaviour behaviour = OpponentBehaviour::mark_nearest;
};
// Removes opponent `index` (its text and the separator before or after it).
struct RemoveScenarioOpponent {
  std::uint32_t index = 0;
};

using ScenarioCommand =
    std::variant<MoveScenarioBall, MoveScenarioOpponent, AddScenarioOpponent, RemoveScenarioOpponent>;

// The command's name as the server's JSON spells it ("moveBall" ...).
std::string_view scenario_command_name(const ScenarioCommand& command);

// A command that applied. A refused one is a Failure that says what and where.
struct ScenarioEdit {
  edit::Patch patch;   // empty when the command changes nothing
  edit::Patch undo;    // turns the new text back into the old, byte for byte
  Scenario scenario;   // the new text decoded (the edit checks it reads back)
};

// The text of a scenario that only names its field: {"profile": P}. What it leaves out the
// preview takes from the setplay (default_scenario); the editor's edits add to it.
std::string empty_scenario_text(std::string_view profile);

// Applies `command` to a scenario's JSON text. The text must decode as a scenario
// (parse_scenario); the result must decode too, to the scenario the command describes.
Result<ScenarioEdit> apply_scenario_edit(std::string_view json_text, const ScenarioCommand& command);

}  // namespace setplay::preview
