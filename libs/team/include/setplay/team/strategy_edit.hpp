// Edits of a strategy file's JSON text (docs/formations.md), the formation editor's side
// of the edit engine (libs/core/include/setplay/core/edit.hpp), on support's text-patch kit: a dragged home, region corner or
// attraction handle, and a reordered priority, are commands whose result is one text
// patch. Only the changed values are rewritten; every other byte (the layout, the other
// formations) stays. Undo is the inverse patch. Errors are values (a Failure) and carry
// the JSON Pointer of the field they are about.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "setplay/support/result.hpp"
#include "setplay/support/text_patch.hpp"

namespace setplay::team {

// A positioning: its formation (by name) and its index in `positionings`.
struct PositioningAddress {
  std::string formation;
  std::uint32_t positioning = 0;
};

// The home position to (x, y), metres.
struct SetHome {
  PositioningAddress at;
  double x = 0, y = 0;
};
// Which bound of the region each coordinate of a dragged corner sets.
enum class Bound { min, max };
// One corner of the region to (x, y): x sets the `corner_x` bound's x, y the `corner_y`
// bound's y (the corner at max x, min y is {max, min}).
struct SetRegionCorner {
  PositioningAddress at;
  Bound corner_x = Bound::min, corner_y = Bound::min;
  double x = 0, y = 0;
};
// The attraction to (ax, ay), each in [0, 1].
struct SetAttraction {
  PositioningAddress at;
  double x = 0, y = 0;
};
// The priority entry at index `from` moved to index `to` (the others keep their order).
struct MovePriority {
  std::string formation;
  std::uint32_t from = 0, to = 0;
};

using StrategyCommand = std::variant<SetHome, SetRegionCorner, SetAttraction, MovePriority>;

// The command's name as the server's JSON spells it ("setHome" ...).
std::string_view strategy_command_name(const StrategyCommand& command);

// A command that applied. A refused one is a Failure: what went wrong, and where the
// JSON Pointer of the field (empty: the whole text or the command); the callers name the
// command ("setAttraction: " + describe(failure)).
struct StrategyEdit {
  text_patch::Patch patch;  // empty when the command changes nothing
  text_patch::Patch undo;   // turns the new text back into the old, byte for byte
};

// The grid a dragged or keyed value goes to (docs/formations.md): `metres` for a home, a
// region's corner and the ball (0.1 m on a field under 50 m long, else 0.5 m: round
// numbers in the file at a useful precision), `attraction` for an attraction. One rule
// for both editors: the terminal snaps with snap_to_grid, the browser reads these numbers
// from GET /api/profiles (each profile's "formationGrid") and applies the same rule.
struct FormationGrid {
  double metres = 0.5;
  double attraction = 0.05;
};
FormationGrid formation_grid(double field_length);

// `value` to the grid `step` at two decimals at most, then within [lo, hi], in that order,
// so that a bound off the grid (a corner at 3.25) is reached rather than passed.
double snap_to_grid(double value, double step, double lo, double hi);

// Applies `command` to a strategy file's text. The text must decode as a strategy
// (decode_strategy); so must the result, with the values the command sets.
Result<StrategyEdit> apply_strategy_edit(std::string_view json_text, const StrategyCommand& command);

}  // namespace setplay::team
