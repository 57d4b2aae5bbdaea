// The terminal editor's keys, one table (issue 26): the setplay panes and the preview
// dispatch their character keys through action_for(), the `?` sheet and the field's
// status-line hint are written from it, docs/tui.md's sheet is checked against it, and
// the actions it shares with the browser (programs/web/src/keymap.js, SHARED) have the browser's
// key (programs/tui/tests/keys_test.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::tui {

enum class KeyMode : std::uint8_t { panes, preview };

enum class Action : std::uint8_t {
  help, quit, undo, redo, save, external_editor, preview, live, previous_step, next_step,
  focus_field, focus_inspector, focus_problems, focus_text, library, add_step, remove_step,
  add_participant, remove_participant, add_transition, remove_selected, add_directive,
  previous_setplay, next_setplay, choose_setplay, renumber, mirror,
  play_pause, cycle_forward, cycle_back, faster, slower, close_preview,
};

// One bound action: its keys (characters; Ctrl-X as 0x18), its name (the browser's name
// for a shared action), how the sheet and the hint write its keys, and what it does.
struct KeyRow {
  KeyMode mode;
  Action action;
  std::u32string keys;
  std::string_view name;
  std::string_view label;
  std::string_view what;
};

std::span<const KeyRow> key_rows();
std::optional<Action> action_for(KeyMode mode, char32_t key);
const KeyRow& row_of(Action action);
// The `?` sheet, line by line (docs/tui.md shows it as the editor draws it).
std::vector<std::string> key_sheet();
// The status line's hint for the field pane: the most used first (80 columns cut the end).
std::string field_hint();

}  // namespace setplay::tui
